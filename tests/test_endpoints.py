"""Start and goal checked against the car's body (planning/endpoints.py, called by Controller.prepare),
on the dense corridor in SUMO (road y in [-14, 7] m; stopped_2 stands at (45, -1.75), 4.5 x 1.8 m)."""

from __future__ import annotations

import logging
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from traci_session import end_agent, start_sumo

from sumo_acodwa import EgoAgent
from sumo_acodwa.config import Config
from sumo_acodwa.planning.endpoints import body_clearance

pytestmark = pytest.mark.sumo

ROOT = Path(__file__).resolve().parent.parent
SRC = ROOT / "scenarios" / "corridor_dense"


def scenario(tmp_path: Path, start: str | None = None, goal: str | None = None) -> Path:
    """corridor_dense with the ego's start (x,y,SUMO angle) and goal params replaced."""
    rou = (SRC / "corridor_dense.rou.xml").read_text()
    if start is not None:
        rou = rou.replace('<param key="start" value="10.00,-7.00,90.00"/>', f'<param key="start" value="{start}"/>')
    if goal is not None:
        rou = rou.replace('<param key="goal" value="230.00,-7.00"/>', f'<param key="goal" value="{goal}"/>')
    (tmp_path / "s.rou.xml").write_text(rou)
    cfg = (SRC / "corridor_dense.sumocfg").read_text()
    cfg = cfg.replace("../../networks/corridor/corridor.net.xml", str(ROOT / "networks/corridor/corridor.net.xml"))
    cfg = cfg.replace("corridor_dense.rou.xml", str(tmp_path / "s.rou.xml"))
    cfg = cfg.replace("corridor_dense.add.xml", str(SRC / "corridor_dense.add.xml"))
    (tmp_path / "s.sumocfg").write_text(cfg)
    return tmp_path / "s.sumocfg"


def refused(cfg: Path, out: Path) -> str:
    r = subprocess.run([sys.executable, "-m", "sumo_acodwa", "run", str(cfg), "--out", str(out), "--no-plot",
                        "--global-planner", "astar"], capture_output=True, text=True, cwd=ROOT, timeout=300)
    # (SUMO's own "Warning: Vehicle 'ego' moved by TraCI ..." of the placement at the start may come first)
    lines = [x for x in r.stderr.splitlines() if x.strip() and not x.startswith(("note:", "Warning:"))]
    assert r.returncode == 2 and len(lines) == 1 and "Traceback" not in r.stderr, (r.returncode, r.stderr[-1500:])
    assert not out.exists()          # refused before the first step: no run folder
    return lines[0]


def test_a_start_inside_a_parked_car_is_refused_naming_it(tmp_path):
    line = refused(scenario(tmp_path, start="44.00,-1.00,90.00"), tmp_path / "o")
    assert line.startswith("error: start (44.00, -1.00, heading 0 deg ENU): the car's body (4.5 x 1.8 m) overlaps "
                           "obstacle stopped_2, barrier_2"), line


def test_a_start_with_the_body_half_off_the_road_is_refused_saying_by_how_much(tmp_path):
    # the centre 0.1 m inside the road's right edge (y = -14), heading east: 0.8 m of the body beyond it
    line = refused(scenario(tmp_path, start="20.00,-13.90,90.00"), tmp_path / "o")
    assert "start (20.00, -13.90, heading 0 deg ENU): the car's body (4.5 x 1.8 m) stands up to " in line, line
    m = float(line.split("stands up to ")[1].split(" m")[0])
    assert m == pytest.approx(0.8, abs=0.02), line


def test_a_goal_at_the_road_edge_moves_to_the_nearest_spot_where_the_body_fits(tmp_path, caplog):
    cfg = Config().with_overrides({"planner.global_planner": "astar"})
    conn = start_sumo(scenario(tmp_path, goal="230.00,-13.90"))
    agent = None
    try:
        agent = EgoAgent(conn, "ego", config=cfg)
        with caplog.at_level(logging.WARNING, logger="sumo_acodwa.planning.controller"):
            for _ in range(200):
                agent.step()
                if agent.ctrl is not None and agent.ctrl.route is not None:
                    break
                conn.simulationStep()
        assert agent.ctrl is not None and agent.ctrl.route is not None
        said = [r.getMessage() for r in caplog.records if "does not fit there" in r.getMessage()]
        assert len(said) == 1 and said[0].startswith("goal (230.00, -13.90): the car's body does not fit there"), said
        # the nearest spot (to the 0.1 m rings it searches): the centre half the width plus the 0.2 m
        # minimum from the edge at y = -14, 1.0 m from the goal
        gx, gy = agent.goal
        assert gy == pytest.approx(-12.9, abs=0.06) and 1.0 <= math.hypot(gx - 230.0, gy + 13.9) <= 1.1 + 1e-6
        assert agent.snap.goal == agent.goal and agent.term is not None
        # the body fits there (exactly: area edge and obstacles), and the route ends at it
        snap = agent.snap
        heading = float(agent.ctrl.route.poses[-1, 2])
        c, _, _ = body_clearance(snap.area.geom, snap.static, np.array([[gx, gy, heading]]), 4.5, 1.8)
        assert c[0] >= 0.2 - 0.06
        end = agent.ctrl.route.poses[-1]
        assert math.hypot(end[0] - gx, end[1] - gy) <= 0.5 * cfg.planner.goal_tolerance_m
    finally:
        if agent is not None:
            end_agent(agent, conn)
        conn.close()
