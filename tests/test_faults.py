"""Faults: SUMO dying mid-run and the output disk filling up end the run clearly, keeping every row."""

from __future__ import annotations

import csv
import errno
import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from sumo_acodwa.config import Config
from sumo_acodwa.errors import OutputError
from sumo_acodwa.metrics import records
from sumo_acodwa.sim import backend as be
from sumo_acodwa.sim import cosim
from sumo_acodwa.sim.cosim import RunOptions, run_scenario

pytestmark = pytest.mark.sumo

ROOT = Path(__file__).resolve().parents[1]
PAPER3 = ROOT / "scenarios" / "paper_3" / "paper_3.sumocfg"
FAST = Config().with_overrides({"planner.global_planner": "astar"})


def read_rows(path: Path) -> list[dict]:
    with open(path, newline="") as fh:
        text = fh.read()
    assert text.endswith("\n"), "a half-written last row"
    rows = list(csv.DictReader(text.splitlines()))
    assert all(len(r) == len(records.STEP_COLUMNS) and None not in r.values() for r in rows)
    return rows


def test_sumo_killed_mid_run(tmp_path, monkeypatch):
    """A real SUMO process (traci backend) killed with SIGKILL after 40 steps."""
    real_step = be.step
    calls = {"n": 0}

    def step_then_die(b):
        calls["n"] += 1
        if calls["n"] == 40:
            os.kill(b.process.pid, signal.SIGKILL)
            b.process.wait()
        real_step(b)

    monkeypatch.setattr(cosim.be, "step", step_then_die)
    res = run_scenario(RunOptions(PAPER3, tmp_path / "o", traci=True, plot=False), FAST)
    assert res.exit_code == 1
    assert res.summary["end_reason"] == "error"
    assert "SUMO stopped during the run" in res.error
    rows = read_rows(tmp_path / "o" / "steps.csv")
    assert len(rows) == res.summary["steps"] >= 30          # every completed step is on disk
    times = [float(r["time_s"]) for r in rows]
    assert times == sorted(times) and all(abs(b - a - 0.1) < 1e-6 for a, b in zip(times, times[1:]))
    assert (tmp_path / "o" / "summary.csv").exists()


def test_disk_full_mid_run(tmp_path, monkeypatch):
    """Writes start failing with ENOSPC after 25 rows: the run ends with a clear error, the rows stay."""
    state = {"rows": 0}
    real_write = records.RowWriter._write

    def write_until_full(self, line):
        if self.path.name == "steps.csv":
            state["rows"] += 1
            if state["rows"] > 26:  # header + 25 rows
                raise OSError(errno.ENOSPC, "No space left on device")
        real_write(self, line)

    def summary_full(path, rows):
        raise OutputError(f"cannot write {path}: No space left on device")

    monkeypatch.setattr(records.RowWriter, "_write", write_until_full)
    monkeypatch.setattr(cosim, "write_summaries", summary_full)
    res = run_scenario(RunOptions(PAPER3, tmp_path / "o", plot=False), FAST)
    assert res.exit_code == 1 and res.summary["end_reason"] == "error"
    assert "No space left on device" in res.error
    rows = read_rows(tmp_path / "o" / "steps.csv")
    assert len(rows) == 25


@pytest.mark.skipif(not Path("/dev/full").exists(), reason="needs /dev/full")
def test_full_device_through_the_cli(tmp_path):
    out = tmp_path / "o"
    out.mkdir()
    os.symlink("/dev/full", out / "steps.csv")
    r = subprocess.run([sys.executable, "-m", "sumo_acodwa", "run", str(PAPER3), "--out", str(out),
                        "--global-planner", "astar"], capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert r.returncode == 1
    lines = [x for x in r.stderr.splitlines() if x.strip() and not x.startswith("Warning")]
    assert len(lines) == 1 and "No space left on device" in lines[0] and "Traceback" not in r.stderr
    assert (out / "config.toml").stat().st_size > 100      # what was written before stays
