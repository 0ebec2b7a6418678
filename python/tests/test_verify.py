"""cellfly.verify and cellfly.check against `cellfly verify --json -` and `cellfly check --json -`,
and check on a path worked out by hand."""

import csv
import json
import warnings

import numpy as np
import pytest

import cellfly
from conftest import SOURCE_DIR, cli_json, run_cli, without_timing

TRAJECTORIES = SOURCE_DIR / "examples" / "trajectories"


def test_verify_equals_the_command(bundled):
    sc = cellfly.load_scenario(bundled)
    report = cellfly.verify(sc)
    doc = cli_json("verify", bundled)
    assert report["verdict"] == doc["verdict"]
    assert report["planner_length"] == doc["planner_length"]
    assert [s["sequence"] for s in report["sequences"]] == [s["sequence"] for s in doc["sequences"]]
    assert without_timing(report) == without_timing(doc)


@pytest.mark.parametrize("method", ["visibility", "global", "method1", "method2"])
def test_verify_another_method(default_path, method):
    sc = cellfly.load_scenario(default_path)
    report = cellfly.verify(sc, method)
    assert report["method"] == method
    assert without_timing(report) == without_timing(cli_json("verify", default_path, "--method", method))


def test_verify_fewer_sequences_and_options(default_path):
    sc = cellfly.load_scenario(default_path)
    one = cellfly.verify(sc, sequences=1)
    assert len(one["sequences"]) == 1
    assert without_timing(one) == without_timing(cli_json("verify", default_path, "--sequences", "1"))
    own = cellfly.verify(sc, optimum_floor=False)
    assert without_timing(own) == without_timing(cli_json("verify", default_path, "--no-optimum-floor"))
    with pytest.raises(ValueError, match="unknown method parameter"):
        cellfly.verify(sc, floor=False)


@pytest.mark.parametrize("name", ["hole_hand_drawn.json", "hole_hand_drawn.csv"])
def test_check_equals_the_command(name):
    scenario = SOURCE_DIR / "examples" / "scenarios" / "hole.json"
    path = TRAJECTORIES / name
    doc = cli_json("check", scenario, path)
    if name.endswith(".json"):
        given = json.loads(path.read_text())
        waypoints = given["waypoints"]
        sequence = given.get("sequence")
        times = given.get("times")
    else:
        lines = [line for line in path.read_text().splitlines() if line.strip() and not line.startswith("#")]
        rows = list(csv.DictReader(lines))
        waypoints = [[float(r["x"]), float(r["y"])] for r in rows]
        sequence = None
        times = [float(r["t"]) for r in rows] if "t" in rows[0] else None
    got = cellfly.check(cellfly.load_scenario(scenario), waypoints, sequence=sequence, times=times)
    assert got["feasible"] == doc["feasible"]
    assert got["length"] == doc["length"]
    assert got["trajectory"] == ""
    doc["trajectory"] = ""
    assert without_timing(got) == without_timing(doc)


def test_check_sequence_by_index_or_id(default_path):
    sc = cellfly.load_scenario(default_path)
    p = cellfly.plan(sc)
    by_index = cellfly.check(sc, p.waypoints, sequence=p.sequence)
    by_id = cellfly.check(sc, p.waypoints, sequence=p.sequence_ids)
    assert without_timing(by_index) == without_timing(by_id)
    assert by_index["feasible"]
    assert by_index["sequence_optimum"]["length"] <= p.length * (1 + 1e-9)
    with pytest.raises(ValueError, match=r'sequence\[0\]: no station with id "nowhere"'):
        cellfly.check(sc, p.waypoints, sequence=["nowhere"])


def test_check_by_hand():
    # Stations of radius 500 at A (0, 0), C (700, 700), B (1400, 0) (tests/verify/check_trajectory_test.cpp):
    # the straight line leaves the coverage on (500, 900), 400 m; the optimum turns at the lens
    # corners (400, 300) and (1000, 300): 500 + 600 + 500 = 1600 m.
    sc = cellfly.Scenario([[0, 0], [700, 700], [1400, 0]], radius=500)
    c = cellfly.check(sc, [[0, 0], [1400, 0]])
    assert not c["feasible"]
    assert c["length"] == 1400.0
    assert c["uncovered_length"] == pytest.approx(400.0, abs=1e-9)
    assert c["first_uncovered"] == pytest.approx([500.0, 0.0], abs=1e-9)
    assert c["optimum"]["length"] == pytest.approx(1600.0, abs=1e-9)
    assert c["gap"] == pytest.approx((1400 - 1600) / 1600, abs=1e-12)
    detour = cellfly.check(sc, [[0, 0], [400, 300], [1000, 300], [1400, 0]])
    assert detour["feasible"]
    assert detour["length"] == pytest.approx(1600.0, abs=1e-9)
    assert [leg["station"] for leg in detour["legs"]] == ["g0", "g1", "g2"]


@pytest.mark.parametrize("waypoints, message", [
    ([[0, 0]], "a trajectory needs at least 2 waypoints"),
    ([[0, 0], [np.nan, 0]], "finite"),
    ([0, 0, 1], "waypoints must be an (n, 2) array of x, y"),
])
def test_check_bad_waypoints(waypoints, message):
    sc = cellfly.Scenario([[0, 0]], radius=500)
    with pytest.raises(ValueError) as e:
        cellfly.check(sc, waypoints)
    assert message in str(e.value)


def test_check_warnings_are_python_warnings():
    sc = cellfly.Scenario([[0, 0], [800, 0]], radius=500)
    # 800 m in 10 s is 80 m/s, above the default Vmax of 70 m/s: check says so, and so does Python.
    with pytest.warns(UserWarning, match="the times need 80 m/s, above the UAV's max_speed 70 m/s"):
        c = cellfly.check(sc, [[0, 0], [800, 0]], times=[0.0, 10.0])
    assert c["duration_s"] == 10.0
    assert c["max_speed"] == pytest.approx(80.0)
    assert len(c["warnings"]) == 1
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        quiet = cellfly.check(sc, [[0, 0], [800, 0]], times=[0.0, 20.0])
    assert quiet["warnings"] == []
