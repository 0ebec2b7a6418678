"""The examples of examples/python run headless and say what the command says."""

import os
import re
import subprocess
import sys

import pytest

from conftest import SCENARIOS, SOURCE_DIR, cli_json

EXAMPLES = SOURCE_DIR / "examples" / "python"


def run_example(name, out):
    env = dict(os.environ, MPLBACKEND="Agg")
    proc = subprocess.run([sys.executable, str(EXAMPLES / name), str(out)], capture_output=True, text=True, env=env)
    assert proc.returncode == 0, proc.stderr
    return proc.stdout


def assert_png(path):
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert path.stat().st_size > 10_000  # a drawing, not an empty canvas


def test_plan_and_draw(tmp_path):
    out = run_example("plan_and_draw.py", tmp_path)
    assert_png(tmp_path / "plan_and_draw.png")
    for label, method in [("paper", "paper"), ("Method I", "method1")]:
        length = float(re.search(rf"^{label}: ([0-9.]+) m", out, re.M).group(1))
        assert length == pytest.approx(cli_json("plan", SCENARIOS / "default.json", "--method", method)["length"],
                                       abs=1e-6)


def test_campaign_gaps(tmp_path):
    out = run_example("campaign_gaps.py", tmp_path)
    assert_png(tmp_path / "campaign_gaps.png")
    assert (tmp_path / "campaign" / "results.csv").is_file()
    assert re.search(r"^paper: \d+ feasible instances, median gap", out, re.M)


def test_check_hand_drawn(tmp_path):
    out = run_example("check_hand_drawn.py", tmp_path)
    assert_png(tmp_path / "check_hand_drawn.png")
    assert re.search(r"^round the hole: feasible True", out, re.M)
    assert re.search(r"^short cut: feasible False", out, re.M)
