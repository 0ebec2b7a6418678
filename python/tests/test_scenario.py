"""cellfly.Scenario and cellfly.load_scenario against the scenario files and the loader's
messages (the command's stderr on the same input)."""

import json
import math

import numpy as np
import pytest

import cellfly
from conftest import BUNDLED, SCENARIOS, run_cli


def planar_only(doc):
    # A lon/lat scenario's arrays are the metres it is planned in (its projection), not the
    # file's degrees; the geodetic tests cover those.
    if doc.get("coordinates") == "lonlat":
        pytest.skip("lon/lat scenario: the arrays are projected metres")


def test_load_scenario_reads_the_file(bundled):
    doc = json.loads(bundled.read_text())
    planar_only(doc)
    sc = cellfly.load_scenario(bundled)
    assert len(sc) == len(doc["stations"])
    assert sc.stations.shape == (len(doc["stations"]), 2)
    assert sc.stations.dtype == np.float64
    assert sc.radii.shape == (len(doc["stations"]),)
    assert sc.radii.dtype == np.float64
    first = doc["stations"][0]
    if isinstance(first, dict):
        assert sc.stations[0].tolist() == [first["x"], first["y"]]
        assert sc.ids[0] == first.get("id", "g0")
    assert sc.start.tolist() == doc["start"]
    assert sc.goal.tolist() == doc["goal"]
    assert sc.name == doc.get("name", "")


def test_scenario_from_arrays_equals_the_loaded_one(bundled):
    planar_only(json.loads(bundled.read_text()))
    loaded = cellfly.load_scenario(bundled)
    built = cellfly.Scenario(loaded.stations, radii=loaded.radii, start=loaded.start, goal=loaded.goal,
                             uav=loaded.uav, name=loaded.name, ids=loaded.ids)
    assert built.to_dict() == loaded.to_dict()
    assert json.loads(built.to_json()) == loaded.to_dict()


def test_one_radius_for_every_station():
    sc = cellfly.Scenario([[0, 0], [800, 0], [800, 900]], radius=500, start=(0, 0), goal=(800, 0))
    assert sc.radii.tolist() == [500.0, 500.0, 500.0]
    assert sc.ids == ["g0", "g1", "g2"]
    assert sc.uav["speed"] == 30.0  # the default cruise speed (core::UavParams)


def test_link_budget_radius_by_hand():
    # dmax = sqrt(gamma0 / s_min - (H - Hg)^2) (docs/math.md): 10^(60/10) - (100 - 0)^2 = 1e6 - 1e4.
    sc = cellfly.Scenario([[0, 0]], link={"snr_ref_db": 80, "snr_min_db": 20, "uav_altitude": 100, "gbs_height": 0},
                          start=(0, 0), goal=(1, 0))
    assert sc.radii[0] == pytest.approx(math.sqrt(1e6 - 1e4), rel=1e-15)


def test_without_start_and_goal():
    sc = cellfly.Scenario(np.array([[0.0, 0.0], [800.0, 0.0]]), radius=500)
    assert sc.start is None and sc.goal is None
    with pytest.raises(ValueError, match="no start and goal"):
        cellfly.plan(sc)


@pytest.mark.parametrize("kwargs, message", [
    ({"stations": [[0, 0], [1, 2, 3]]}, "Scenario: stations must be an array of numbers"),
    ({"stations": [0, 0]}, "Scenario: stations must be an (L, 2) array of x, y, got shape (2,)"),
    ({"stations": [[0, 0], [math.nan, 1]], "radius": 500}, "Scenario: stations[1] is not finite"),
    ({"stations": [[0, 0]]}, "Scenario: no coverage radius for stations[0]: give \"radius\", \"radii\" or \"link\""),
    ({"stations": [[0, 0]], "radius": math.inf}, "Scenario: radius is not finite"),
    ({"stations": [[0, 0]], "radii": [1, 2]}, "Scenario: radii has 2 entries for 1 stations"),
    ({"stations": [[0, 0]], "radius": 5, "start": (0, 0)}, "Scenario: give both start and goal, or neither"),
    ({"stations": [[0, 0]], "radius": 5, "start": (0, 0, 0), "goal": (1, 1)},
     "Scenario: start must be a point (x, y), got shape (3,)"),
    ({"stations": [[0, 0]], "radius": 5, "uav": {"speed": 80}},
     "Scenario: uav.speed (80) exceeds uav.max_speed (70)"),
    ({"stations": [[0, 0]], "radius": 5, "ids": ["a", "b"]}, "Scenario: ids has 2 entries for 1 stations"),
])
def test_bad_arrays_raise_scenario_error(kwargs, message):
    with pytest.raises(cellfly.ScenarioError) as e:
        cellfly.Scenario(**kwargs)
    assert str(e.value) == message
    assert isinstance(e.value, ValueError)


def test_the_loader_messages_of_the_file_format():
    # The same checks as a scenario file's: the message after "Scenario: " is the one a file gets.
    with pytest.raises(cellfly.ScenarioError) as e:
        cellfly.Scenario([[0, 0]], radius=-1, start=(0, 0), goal=(0, 0))
    assert str(e.value).startswith("Scenario: radius must be")


@pytest.mark.parametrize("text", [
    "",
    "stations: 3",
    '{"stations": [[0, 0]], "radius": -5, "start": [0, 0], "goal": [0, 0]}',
    '{"stations": [[0, 0]], "radius": NaN, "start": [0, 0], "goal": [0, 0]}',
    '{"stations": [[0, 0]], "radius": 5, "start": [0, 0]}',
    '{"stations": [{"x": 0, "y": 0, "id": "a"}, {"x": 1, "y": 0, "id": "a"}], "radius": 5, "start": [0, 0], "goal": [0, 0]}',
])
def test_load_scenario_errors_are_the_commands(tmp_path, text):
    path = tmp_path / "bad.json"
    path.write_text(text)
    proc = run_cli("plan", path, expect=2)
    with pytest.raises(cellfly.ScenarioError) as e:
        cellfly.load_scenario(path)
    assert "cellfly: error: " + str(e.value) == proc.stderr.strip()


def test_missing_file(tmp_path):
    with pytest.raises(cellfly.ScenarioError, match="no such file"):
        cellfly.load_scenario(tmp_path / "none.json")
