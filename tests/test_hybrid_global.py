"""The Hybrid A* global planner (``planner.global_planner = "hybrid-astar"``) on the project's main
scenario, in SUMO: it gets through, and where a search stops at its limit it says so (exit 1), not
"no passage" (exit 2, which only a field proven blocked gets)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

pytestmark = pytest.mark.sumo

ROOT = Path(__file__).resolve().parent.parent
DENSE = ROOT / "scenarios" / "corridor_dense" / "corridor_dense.sumocfg"


def test_a_search_stopped_at_its_limit_is_not_bad_input(tmp_path):
    r = subprocess.run([sys.executable, "-m", "sumo_acodwa", "run", str(DENSE), "--global-planner", "hybrid-astar",
                        "--set", "hybrid.max_expansions=300", "--out", str(tmp_path / "o"), "--no-plot"],
                       capture_output=True, text=True, cwd=ROOT, timeout=300)
    lines = [x for x in r.stderr.splitlines() if x.strip() and not x.startswith("note:")]
    assert r.returncode == 1, (r.returncode, r.stderr[-1500:])
    assert len(lines) == 1 and "Traceback" not in r.stderr, r.stderr
    assert "within the planner's limits" in lines[0] and "not proven blocked" in lines[0]
    assert "no passage" not in lines[0] and "expansion or time limit reached after 301 expansions" in lines[0]
    assert not (tmp_path / "o").exists()     # refused before its first step: no half folder
