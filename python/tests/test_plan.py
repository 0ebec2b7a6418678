"""cellfly.plan against `cellfly plan --json -` on the bundled scenarios, and its options and errors."""

import numpy as np
import pytest

import cellfly
from conftest import cli_json, run_cli, without_timing

METHODS = ["paper", "visibility", "global", "method1", "method2"]


@pytest.mark.parametrize("method", METHODS)
def test_plan_equals_the_command(bundled, method):
    sc = cellfly.load_scenario(bundled)
    p = cellfly.plan(sc, method)
    doc = cli_json("plan", bundled, "--method", method)
    assert p.feasible == doc["feasible"]
    assert p.status == doc["status"]
    assert p.method == doc["method"] == method
    assert p.length == doc["length"]
    assert p.time == doc["time"]
    assert p.sequence == doc["sequence"]
    assert p.sequence_ids == doc["sequence_ids"]
    assert p.waypoints.tolist() == doc["waypoints"]
    assert p.handovers == doc["handovers"]
    assert without_timing(p.to_dict()) == without_timing(doc)
    assert p.to_dict().keys() == doc.keys()


def test_arrays_and_their_types(default_path):
    sc = cellfly.load_scenario(default_path)
    p = cellfly.plan(sc)
    assert p.feasible
    n = len(p.sequence) + 1
    assert isinstance(p.waypoints, np.ndarray)
    assert p.waypoints.shape == (n, 2) and p.waypoints.dtype == np.float64
    assert p.radii.shape == (n - 1,) and p.radii.dtype == np.float64
    assert p.radii.tolist() == sc.radii[p.sequence].tolist()
    assert p.waypoints[0].tolist() == sc.start.tolist()
    assert p.waypoints[-1].tolist() == sc.goal.tolist()
    # The length is the polyline's, and no path is shorter than the straight line.
    legs = np.linalg.norm(np.diff(p.waypoints, axis=0), axis=1)
    assert p.length == pytest.approx(legs.sum(), rel=1e-12)
    assert p.length >= np.linalg.norm(sc.goal - sc.start)
    assert p.time == pytest.approx(p.length / sc.uav["speed"], rel=1e-15)
    assert all(isinstance(k, int) for k in p.sequence)


def test_infeasible_plan():
    # Two disjoint disks: start and goal in different components.
    sc = cellfly.Scenario([[0, 0], [3000, 0]], radius=500, start=(0, 0), goal=(3000, 0))
    p = cellfly.plan(sc)
    assert not p.feasible
    assert p.status == "disconnected"
    assert p.length is None and p.time is None
    assert p.to_dict()["reason"] == "disconnected"


@pytest.mark.parametrize("options, flags", [
    ({"branch_and_bound": False}, ["--no-bound"]),
    ({"optimum_floor": False}, ["--no-optimum-floor"]),
    ({"tolerance": 1e-6, "max_iterations": 50}, ["--tolerance", "1e-6", "--max-iterations", "50"]),
])
def test_options_as_the_command_line_flags(default_path, options, flags):
    sc = cellfly.load_scenario(default_path)
    p = cellfly.plan(sc, "paper", **options)
    doc = cli_json("plan", default_path, *flags)
    assert without_timing(p.to_dict()) == without_timing(doc)


def test_method2_quantisation(default_path):
    sc = cellfly.load_scenario(default_path)
    assert cellfly.plan(sc, "method2", quantisation=3).length == cli_json("plan", default_path, "--method", "method2",
                                                                          "--q", "3")["length"]


def test_global_search_option(default_path):
    sc = cellfly.load_scenario(default_path)
    a = cellfly.plan(sc, "global", global_search="corners")
    b = cli_json("plan", default_path, "--method", "global", "--global-search", "corners")
    assert a.length == b["length"] and a.sequence == b["sequence"]


def test_unknown_option_names_the_known_ones(default_path):
    sc = cellfly.load_scenario(default_path)
    with pytest.raises(ValueError) as e:
        cellfly.plan(sc, "paper", tolerence=1e-3)
    assert str(e.value) == ('unknown method parameter "tolerence" (did you mean "tolerance"?) (known: tolerance, '
                            'max_iterations, branch_and_bound, optimum_floor, max_sequences, max_expansions, '
                            'quantisation, global_search, grid, neighbours)')


def test_parameters_are_the_table_of_cellfly_methods():
    rows = cellfly.parameters()
    table = run_cli("methods", "--markdown").stdout
    # The table has a header, a rule, a row per parameter and a "(none)" row for each of the two
    # methods without parameters (visibility, method1).
    assert len(rows) == table.count("\n") - 4
    for r in rows:
        assert "| `%s` | `%s` |" % (r["method"], r["name"]) in table
    q = [r for r in rows if r["name"] == "quantisation"][0]
    assert q["flag"] == "--q" and q["default"] == 8 and q["method"] == "method2"


@pytest.mark.parametrize("options, message", [
    ({"tolerance": -1.0}, "tolerance must be a number > 0, got -1"),
    ({"tolerance": "small"}, "tolerance must be a number > 0, got 'small'"),
    ({"max_iterations": 0}, "max_iterations must be a whole number >= 1, got 0"),
    ({"max_sequences": 2.5}, "max_sequences must be a whole number >= 1, got 2.5"),
    ({"branch_and_bound": 1}, "branch_and_bound must be on or off (true or false), got 1"),
    ({"global_search": "fast"}, 'global_search must be auto, intervals or corners, got "fast"'),
])
def test_bad_option_values(default_path, options, message):
    sc = cellfly.load_scenario(default_path)
    with pytest.raises(ValueError) as e:
        cellfly.plan(sc, "paper", **options)
    assert str(e.value) == message


def test_unknown_method_is_the_commands_message(default_path):
    sc = cellfly.load_scenario(default_path)
    proc = run_cli("plan", default_path, "--method", "fastest", expect=2)
    with pytest.raises(ValueError) as e:
        cellfly.plan(sc, "fastest")
    assert proc.stderr.strip().endswith(str(e.value))


def test_limit_error_is_the_commands_message(default_path):
    sc = cellfly.load_scenario(default_path)
    proc = run_cli("plan", default_path, "--no-bound", "--max-sequences", "1", expect=3)
    with pytest.raises(cellfly.LimitError) as e:
        cellfly.plan(sc, "paper", branch_and_bound=False, max_sequences=1)
    assert "cellfly: error: " + str(e.value) == proc.stderr.strip()
    assert isinstance(e.value, RuntimeError)


def test_methods_are_the_commands():
    names = list(cellfly.methods())
    assert set(METHODS) <= set(names)
    assert all(isinstance(d, str) and d for d in cellfly.methods().values())
    assert "planning method: " + ", ".join(names) in " ".join(run_cli("plan", "--help").stdout.split())
