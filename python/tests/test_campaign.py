"""cellfly.campaign against `cellfly campaign`: the same rows and the same results.csv."""

import csv

import numpy as np
import pytest

import cellfly
from conftest import run_cli

METHODS = ["paper", "global", "method1"]


def csv_rows(path):
    """results.csv's rows as dicts of text, without the comment lines and the measured time."""
    lines = [line for line in path.read_text().splitlines() if not line.startswith("#")]
    return [{k: v for k, v in row.items() if k != "time_s"} for row in csv.DictReader(lines)]


def test_campaign_equals_the_command(tmp_path):
    rows = cellfly.campaign(tmp_path / "py", instances=2, stations=[6, 9], methods=METHODS, seed=5, threads=2)
    run_cli("campaign", "--instances", 2, "--stations", "6,9", "--methods", ",".join(METHODS), "--seed", 5,
            "--no-progress", "--out", tmp_path / "cli")
    assert csv_rows(tmp_path / "py" / "results.csv") == csv_rows(tmp_path / "cli" / "results.csv")
    assert (tmp_path / "py" / "summary.json").is_file() and (tmp_path / "py" / "campaign.json").is_file()
    # The rows are the file's.
    written = csv_rows(tmp_path / "py" / "results.csv")
    assert len(rows) == len(written) == 2 * 2 * len(METHODS)
    for row, text in zip(rows, written):
        assert list(row) == cellfly.CAMPAIGN_COLUMNS
        assert str(row["instance"]) == text["instance"] and row["method"] == text["method"]
        assert row["L"] == int(text["L"])
        assert row["feasible"] == (None if text["feasible"] == "" else text["feasible"] == "1")
        assert row["length"] == (None if text["length"] == "" else float(text["length"]))
        assert row["gap"] == (None if text["gap"] == "" else float(text["gap"]))
        assert isinstance(row["time_s"], float)


def test_config_dict_and_layout_keywords(tmp_path):
    config = {"instances": 1, "stations": [5], "methods": ["global"], "layout": {"type": "hex", "radius": 400}}
    rows = cellfly.campaign(tmp_path / "a", config, seed=2)
    run_cli("campaign", "--instances", 1, "--stations", 5, "--methods", "global", "--layout", "hex", "--radius", 400,
            "--seed", 2, "--no-progress", "--out", tmp_path / "b")
    assert csv_rows(tmp_path / "a" / "results.csv") == csv_rows(tmp_path / "b" / "results.csv")
    assert rows[0]["layout"] == "hex"
    again = cellfly.campaign(tmp_path / "c", instances=1, stations=[5], methods=["global"], layout="hex", radius=400,
                             seed=2)
    assert [r["length"] for r in again] == [r["length"] for r in rows]


def test_pandas_takes_the_rows(tmp_path):
    pandas = pytest.importorskip("pandas")
    rows = cellfly.campaign(tmp_path / "out", instances=4, stations=[5], methods=["paper"])
    frame = pandas.DataFrame(rows)
    assert list(frame.columns) == cellfly.CAMPAIGN_COLUMNS and len(frame) == 4
    # The same table as pandas reads it from the CSV the campaign wrote (lengths of infeasible
    # instances are empty there and None in the rows: NaN both ways).
    from_file = pandas.read_csv(tmp_path / "out" / "results.csv", comment="#")
    assert list(from_file["instance"]) == list(frame["instance"])
    assert list(from_file["feasible"].astype(bool)) == list(frame["feasible"].astype(bool))
    assert np.allclose(from_file["length"].astype(float), frame["length"].astype(float), rtol=1e-12, equal_nan=True)


def test_campaign_errors(tmp_path):
    with pytest.raises(ValueError, match="fastest"):
        cellfly.campaign(tmp_path / "x", instances=1, stations=[5], methods=["fastest"])
    with pytest.raises(ValueError, match='unknown key "colour"'):
        cellfly.campaign(tmp_path / "y", {"colour": "red"})
    cellfly.campaign(tmp_path / "z", instances=1, stations=[5], methods=["global"])
    with pytest.raises(ValueError):
        cellfly.campaign(tmp_path / "z", instances=1, stations=[5], methods=["global"])
    with pytest.raises(TypeError, match="unknown keyword arguments: colour"):
        cellfly.campaign(tmp_path / "w", colour="red")
