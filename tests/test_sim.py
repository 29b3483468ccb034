"""The co-simulation against real SUMO (libsumo): goal, geometry truth, FCD agreement, bad input."""

from __future__ import annotations

import csv
import math
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from dataclasses import replace
from pathlib import Path

import pytest

from sumo_acodwa.config import Config
from sumo_acodwa.sim.cosim import RunOptions, run_scenario
from sumo_acodwa.sim.scene import centre_to_front, front_to_centre

pytestmark = pytest.mark.sumo

ROOT = Path(__file__).resolve().parents[1]
SCEN = ROOT / "scenarios"
FAST = Config().with_overrides({"planner.global_planner": "astar"})


def rows(path: Path) -> list[dict]:
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def cli(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "sumo_acodwa", *args], capture_output=True, text=True,
                          cwd=cwd or ROOT, timeout=600)


def copy_scenario(name: str, dst: Path) -> Path:
    """A copy of a shipped scenario whose network reference still resolves."""
    src = SCEN / name
    d = dst / name
    shutil.copytree(src, d)
    cfg = d / f"{name}.sumocfg"
    cfg.write_text(cfg.read_text().replace("../../networks", str(ROOT / "networks")))
    return cfg


def test_conversions_round_trip():
    for yaw in (-3.0, -1.0, 0.0, 0.5, 2.9):
        fx, fy, ang = centre_to_front(10.0, -3.0, yaw, 4.5)
        cx, cy, yaw2 = front_to_centre(fx, fy, ang, 4.5)
        assert (cx, cy) == pytest.approx((10.0, -3.0), abs=1e-12)
        assert math.cos(yaw2 - yaw) == pytest.approx(1.0)
    assert centre_to_front(0, 0, 0.0, 4.0) == pytest.approx((2.0, 0.0, 90.0))      # ENU east = SUMO 90 deg
    assert centre_to_front(0, 0, math.pi / 2, 4.0) == pytest.approx((0.0, 2.0, 0.0))  # north = 0 deg


def test_ego_crosses_a_mixed_field_without_collision(tmp_path):
    # corridor_sparse: parked and stopped vehicles, cones (POIs) and barriers (polygons)
    res = run_scenario(RunOptions(SCEN / "corridor_sparse" / "corridor_sparse.sumocfg", tmp_path / "o", plot=True), FAST)
    s = res.summary
    assert res.exit_code == 0 and s["end_reason"] == "goal" and s["reached_goal"]
    assert not s["collision"]
    assert s["min_clearance_m"] > 0.3
    steps = rows(tmp_path / "o" / "steps.csv")
    assert len(steps) == s["steps"] and all(r["collision"] == "" for r in steps)
    assert int(steps[0]["n_obstacles"]) >= 10
    last = steps[-1]
    assert math.hypot(float(last["x_m"]) - 230.0, float(last["y_m"]) + 7.0) <= 2.0 + 1.5
    for f in ("summary.csv", "config.toml", "trajectory.png"):
        assert (tmp_path / "o" / f).stat().st_size > 100


def test_goal_defaults_to_the_end_of_the_egos_route(tmp_path):
    cfg = copy_scenario("corridor_sparse", tmp_path)
    rou = cfg.parent / "corridor_sparse.rou.xml"
    text = rou.read_text()
    assert '<param key="goal"' in text
    rou.write_text("\n".join(line for line in text.splitlines() if '<param key="goal"' not in line) + "\n")
    res = run_scenario(RunOptions(cfg, tmp_path / "o", plot=False), FAST)
    assert res.summary["end_reason"] == "goal"
    last = rows(tmp_path / "o" / "steps.csv")[-1]
    # route "east", departLane 1: east_1 ends in a dead end (x 250 m, y -8.75 m): 1 m plus half the
    # ego's 4.5 m before it
    assert math.hypot(float(last["x_m"]) - 246.75, float(last["y_m"]) + 8.75) <= 2.0 + 1.5


def test_fcd_positions_equal_commanded_poses(tmp_path):
    fcd = tmp_path / "fcd.xml"
    out = tmp_path / "o"
    r = cli("run", str(SCEN / "paper_3" / "paper_3.sumocfg"), "--global-planner", "astar", "--out", str(out),
            "--no-plot", "--", "--fcd-output", str(fcd))
    assert r.returncode == 0, r.stderr
    cmd = {round(float(x["time_s"]), 3): x for x in rows(out / "steps.csv")}
    n = 0
    for ts in ET.parse(fcd).getroot().iter("timestep"):
        t = round(float(ts.get("time")), 3)
        for v in ts.iter("vehicle"):
            if v.get("id") != "ego" or t not in cmd:
                continue
            cx, cy, yaw = front_to_centre(float(v.get("x")), float(v.get("y")), float(v.get("angle")), 4.5)
            c = cmd[t]
            assert math.hypot(cx - float(c["cmd_x_m"]), cy - float(c["cmd_y_m"])) < 0.01
            assert abs(float(v.get("speed")) - float(c["speed_mps"])) < 0.01
            n += 1
    assert n >= 0.9 * len(cmd) and n > 50


def test_colliding_command_is_detected(tmp_path, monkeypatch):
    from sumo_acodwa.planning import controller as C
    orig = C.Controller.step

    def into_the_block(self, snap):
        cmd = orig(self, snap)
        if snap.time_s >= 1.0:   # jump onto barrier_1 (15..20 x 15..20 in paper_3)
            return replace(cmd, x=17.5, y=17.5)
        return cmd

    monkeypatch.setattr(C.Controller, "step", into_the_block)
    res = run_scenario(RunOptions(SCEN / "paper_3" / "paper_3.sumocfg", tmp_path / "o", plot=False), FAST)
    assert res.exit_code == 1 and res.summary["collision"] and res.summary["end_reason"] == "collision"
    last = rows(tmp_path / "o" / "steps.csv")[-1]
    assert last["collision"] == "barrier_1"
    assert float(last["min_clearance_m"]) == 0.0
    assert res.summary["sumo_collisions"] == 0   # SUMO never sees polygons: the project's check is the truth


def test_same_seed_same_steps(tmp_path):
    def run(k):
        res = run_scenario(RunOptions(SCEN / "paper_4" / "paper_4.sumocfg", tmp_path / f"o{k}", seed=7, plot=False),
                           Config())
        return [{c: v for c, v in r.items() if c != "compute_ms"} for r in rows(tmp_path / f"o{k}" / "steps.csv")], res
    a, ra = run(1)
    b, rb = run(2)
    assert a == b and len(a) > 50
    assert ra.summary["aco_best_iteration"] == rb.summary["aco_best_iteration"]


def test_run_seeds_style_invocation(tmp_path):
    # tools/runSeeds.py calls APP -c CFG --seed N --output-prefix N.
    r = cli("run", "-c", str(SCEN / "paper_3" / "paper_3.sumocfg"), "--seed", "3", "--output-prefix", "3.",
            "--global-planner", "astar", "--no-plot", "--out", str(tmp_path / "o"))
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "o" / "3.steps.csv").exists() and (tmp_path / "o" / "3.summary.csv").exists()
    assert rows(tmp_path / "o" / "3.summary.csv")[0]["seed"] == "3"
