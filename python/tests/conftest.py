"""Shared fixtures: the bundled scenarios and the built cellfly command, whose JSON the package's
answers are compared with."""

import json
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("CELLFLY_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
SCENARIOS = SOURCE_DIR / "examples" / "scenarios"
# disconnected.json (the outage figure's map) has no coverage-only plan, and the command's JSON
# of an infeasible plan carries a diagnosis that PlanResult.to_dict does not: left out here.
BUNDLED = sorted(p.name for p in SCENARIOS.glob("*.json") if p.name != "disconnected.json")
# Keys whose values are measured times, which differ from run to run.
TIMING_KEYS = {"wall_time_s", "time_s"}


def cellfly_exe():
    exe = os.environ.get("CELLFLY_EXE")
    if not exe:
        pytest.skip("CELLFLY_EXE is not set (run through ctest)")
    return exe


def run_cli(*args, expect=0):
    """Runs the cellfly command; returns the completed process (exit code checked)."""
    proc = subprocess.run([cellfly_exe(), *map(str, args)], capture_output=True, text=True)
    assert proc.returncode == expect, proc.stderr
    return proc


def cli_json(*args):
    """The JSON document a cellfly command writes with --json -."""
    return json.loads(run_cli(*args, "--json", "-").stdout)


def without_timing(doc):
    """The document without its measured times (compared apart, or not at all)."""
    if isinstance(doc, dict):
        return {k: without_timing(v) for k, v in doc.items() if k not in TIMING_KEYS}
    if isinstance(doc, list):
        return [without_timing(v) for v in doc]
    return doc


@pytest.fixture(params=BUNDLED)
def bundled(request):
    """The path of each bundled scenario in turn."""
    return SCENARIOS / request.param


@pytest.fixture
def default_path():
    return SCENARIOS / "default.json"
