"""The Hybrid A* global planner (``planner.global_planner = "hybrid-astar"``) on the project's main
scenario, in SUMO: it gets through, and where a search stops at its limit it says so (exit 1), not
"no passage" (exit 2, which only a field proven blocked gets)."""

from __future__ import annotations

import itertools
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from sumo_acodwa import EgoAgent
from sumo_acodwa.config import Config
from sumo_acodwa.planning.hybrid_astar import path_clearance
from sumo_acodwa.sim import backend as be

pytestmark = pytest.mark.sumo

ROOT = Path(__file__).resolve().parent.parent
DENSE = ROOT / "scenarios" / "corridor_dense" / "corridor_dense.sumocfg"


def start_sumo(cfg_path):
    """SUMO as its own process, through traci (each test its own: a libsumo session after another in
    this process has crashed SUMO in its first steps)."""
    import sumolib
    import traci
    label = f"{__name__}-{next(_labels)}"
    traci.start([sumolib.checkBinary("sumo"), "-c", str(cfg_path), *be.SUMO_DEFAULTS], label=label)
    return traci.getConnection(label)


_labels = itertools.count()


def end_agent(agent: EgoAgent, conn) -> None:
    """End an agent left mid-run before its session closes (remove its vehicle, one step: "vehicle
    left"), so its threads and subscriptions are gone when its session closes."""
    if not agent.done and agent.ego_id in conn.vehicle.getIDList():
        conn.vehicle.remove(agent.ego_id)
        agent.step()

def test_hybrid_astar_plans_the_dense_corridor_guided_by_the_grid_route():
    conn = start_sumo(DENSE)
    agent = None
    try:
        cfg = Config().with_overrides({"planner.global_planner": "hybrid-astar"})
        agent = EgoAgent(conn, "ego", config=cfg)
        for _ in range(200):
            agent.step()
            if agent.ctrl is not None and agent.ctrl.route is not None:
                break
            conn.simulationStep()
        ctrl = agent.ctrl
        assert ctrl is not None and ctrl.route is not None
        r = ctrl.route
        assert r.planner == "hybrid-astar" and len(r.cells) == 0 and r.poses is not None
        gx, gy = agent.snap.goal
        # from the start, 220 m through the field, to within half the goal tolerance of the goal
        assert math.hypot(r.poses[-1, 0] - gx, r.poses[-1, 1] - gy) <= 0.5 * cfg.planner.goal_tolerance_m
        assert 220.0 < r.length_m < 240.0
        # the kinematic path keeps the hard minimum from every obstacle and the road edge, exactly
        snap = agent.snap
        c = path_clearance(ctrl.field, r.poses, snap.ego.length, snap.ego.width, snap.static)
        assert c.min() >= cfg.map.min_clearance_m - 0.05
        # and turns no tighter than the car can
        ds = np.hypot(*np.diff(r.poses[:, :2], axis=0).T)
        dth = np.abs((np.diff(r.poses[:, 2]) + np.pi) % (2 * np.pi) - np.pi)
        R = cfg.vehicle.wheelbase_m / math.tan(cfg.vehicle.max_steer_rad)
        assert (dth[ds > 1e-9] / ds[ds > 1e-9]).max() <= 1.001 / R     # chord, not arc: 0.1 % slack
    finally:
        if agent is not None:
            end_agent(agent, conn)
        conn.close()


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
