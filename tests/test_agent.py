"""The public plugin API: EgoAgent in the user's own libsumo loop (issue 12), against real SUMO."""

from __future__ import annotations

import csv
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from sumo_acodwa import EgoAgent
from sumo_acodwa.config import Config
from sumo_acodwa.geometry import Rect, ShapeSet
from sumo_acodwa.sim import backend as be
from sumo_acodwa.sim.agent import VEHICLE_LEFT
from sumo_acodwa.sim.cosim import RunOptions, run_scenario

pytestmark = pytest.mark.sumo

ROOT = Path(__file__).resolve().parent.parent
TWO = ROOT / "scenarios" / "two_egos" / "two_egos.sumocfg"
PAPER3 = ROOT / "scenarios" / "paper_3" / "paper_3.sumocfg"


def _start(cfg_path: Path, seed: int = 42):
    import libsumo
    import sumolib
    libsumo.start([sumolib.checkBinary("sumo"), "-c", str(cfg_path), *be.SUMO_DEFAULTS, "--seed", str(seed)])
    return libsumo


def _rows(path: Path) -> list[dict[str, str]]:
    return [{k: v for k, v in r.items() if k != "compute_ms"} for r in csv.DictReader(path.open())]


def test_two_agents_cross_one_field_without_contact():
    """ego_a and ego_b cross each other's diagonal through the dense plaza field: both reach their
    goals; after every step, by exact geometry, neither overlaps the other or any static obstacle."""
    c = _start(TWO)
    try:
        agents = [EgoAgent(c, "ego_a"), EgoAgent(c, "ego_b")]
        min_pair, min_static, steps = math.inf, math.inf, 0
        while not all(a.done for a in agents) and c.simulation.getTime() < 100.0:
            for a in agents:
                a.step()
            c.simulationStep()
            live = [a for a in agents if a.snap is not None and not a.done and a.last_row is not None]
            if len(live) == 2:
                e0, e1 = (a.snap.ego for a in live)
                other = ShapeSet.from_shapes([Rect(e1.x, e1.y, e1.yaw, e1.length, e1.width, id="other")])
                min_pair = min(min_pair, float(other.rect_distance(np.array([[e0.x, e0.y, e0.yaw]]),
                                                                    e0.length, e0.width)[0, 0]))
            for a in live:
                e, static = a.snap.ego, a.scene.static()
                d = static.rect_distance(np.array([[e.x, e.y, e.yaw]]), e.length, e.width)[0]
                min_static = min(min_static, float(d.min()))
                steps += 1
        assert [a.end_reason for a in agents] == ["goal", "goal"]
        assert all(a.summary()["reached_goal"] and not a.summary()["collision"] for a in agents)
        # the two were near each other (the test is about something) and never touched
        assert 0.0 < min_pair < 15.0
        assert min_static > 0.0 and steps > 100
        # they share one reading of the static world, and each saw the other as a moving vehicle
        assert agents[0].scene.fixed is agents[1].scene.fixed
        assert "ego_a" in agents[1].track.others and "ego_b" in agents[0].track.others
        # both removed themselves at their goals; SUMO steps on without complaint
        ids = c.vehicle.getIDList()
        assert "ego_a" not in ids and "ego_b" not in ids
        c.simulationStep()
    finally:
        c.close()


def test_vehicle_removed_by_the_user_ends_the_agent_cleanly():
    c = _start(PAPER3)
    try:
        agent = EgoAgent(c, "ego", config=Config().with_overrides({"planner.global_planner": "astar"}))
        for _ in range(15):
            agent.step()
            c.simulationStep()
        assert not agent.done and agent.stats.steps >= 10
        c.vehicle.remove("ego")
        agent.step()
        assert agent.done and agent.end_reason == VEHICLE_LEFT
        assert agent.summary()["end_reason"] == VEHICLE_LEFT and agent.summary()["steps"] == agent.stats.steps
        for _ in range(3):
            c.simulationStep()          # the context subscription is gone: no "Vehicle 'ego' is not known"
            agent.step()                # a done agent does nothing
        assert c.simulation.getTime() > 1.5
    finally:
        c.close()


def test_same_seed_same_rows_through_run_and_through_the_agent(tmp_path):
    cfg = Config().with_overrides({"planner.global_planner": "astar"})
    res = run_scenario(RunOptions(PAPER3, tmp_path / "run", plot=False, seed=7), cfg)
    assert res.summary["end_reason"] == "goal"
    c = _start(PAPER3, seed=7)
    try:
        agent = EgoAgent(c, "ego", config=cfg, seed=7, steps_csv=tmp_path / "agent.csv", end_time_s=300.0)
        while not agent.done:
            agent.step()
            c.simulationStep()
    finally:
        c.close()
    run_rows, agent_rows = _rows(tmp_path / "run" / "steps.csv"), _rows(tmp_path / "agent.csv")
    assert len(run_rows) == res.summary["steps"] > 20
    assert agent_rows == run_rows
    keep = [k for k in res.summary if k not in ("wall_time_s", "mean_compute_ms", "p95_compute_ms", "replan_total_ms")]
    s = agent.summary()
    assert {k: s[k] for k in keep} == {k: res.summary[k] for k in keep}


def test_run_drives_every_marked_ego(tmp_path):
    """run without --ego drives both vehicles marked acodwa=1: one steps file and one summary row each."""
    r = subprocess.run([sys.executable, "-m", "sumo_acodwa", "run", str(TWO), "--out", str(tmp_path / "o"),
                        "--no-plot", "--global-planner", "astar"], capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert r.returncode == 0, r.stderr[-2000:]
    summary = list(csv.DictReader((tmp_path / "o" / "summary.csv").open()))
    assert [s["ego"] for s in summary] == ["ego_a", "ego_b"]
    assert all(s["end_reason"] == "goal" for s in summary)
    for s in summary:
        rows = _rows(tmp_path / "o" / f"steps.{s['ego']}.csv")
        assert len(rows) == int(s["steps"]) and all(row["collision"] == "" for row in rows)
    assert not (tmp_path / "o" / "steps.csv").exists()


def test_own_loop_example_runs():
    r = subprocess.run([sys.executable, str(ROOT / "examples" / "own_loop.py")], capture_output=True, text=True,
                       cwd=ROOT, timeout=120)
    assert r.returncode == 0, r.stderr[-2000:]
    lines = r.stdout.splitlines()
    assert any(x.startswith("ego_a: goal after") for x in lines)
    assert any(x.startswith("ego_b: goal after") for x in lines)
    assert sum("reached_goal=True" in x and "collision=False" in x for x in lines) == 2


def test_draw_puts_route_and_trajectory_into_sumo_and_they_are_no_obstacles():
    """draw=True (run --gui): the route and the chosen arc as SUMO polygons, the ego coloured by state;
    the drawing is never read back as an obstacle, and goes when the agent ends."""
    from sumo_acodwa.sim.agent import shared_world
    from sumo_acodwa.sim.view import PREFIX, STATE_COLOURS
    c = _start(PAPER3)
    try:
        agent = EgoAgent(c, "ego", config=Config().with_overrides({"planner.global_planner": "astar"}), draw=True)
        for _ in range(20):
            agent.step()
            c.simulationStep()
        drawn = sorted(p for p in c.polygon.getIDList() if p.startswith(PREFIX))
        assert drawn == [f"{PREFIX}ego:route", f"{PREFIX}ego:trajectory"]
        route = np.array(c.polygon.getShape(f"{PREFIX}ego:route"))
        arc = np.array(c.polygon.getShape(f"{PREFIX}ego:trajectory"))
        wp = agent.ctrl.route.waypoints
        assert np.allclose(route[-1], wp[-1], atol=0.01)          # the route's rest, to the goal
        e = agent.snap.ego
        assert np.hypot(*(arc[0] - [e.x, e.y])) < 0.01               # the arc starts at the ego ...
        assert 0.5 < np.hypot(*(arc[-1] - arc[0])) < 3.0 * 14.0      # ... and runs the horizon at its speed
        assert tuple(c.vehicle.getColor("ego")) == STATE_COLOURS[agent.view.state]
        # not obstacles: the scene's static set has no drawn id, the shared reading stays the same
        assert not any(i.startswith(PREFIX) for i in agent.scene.static().ids)
        assert shared_world(agent.b).fixed is agent.scene.fixed     # the reading made at the start
        while not agent.done:
            agent.step()
            c.simulationStep()
        assert agent.end_reason == "goal"
        assert not any(p.startswith(PREFIX) for p in c.polygon.getIDList())
    finally:
        c.close()


def test_a_labelled_traci_connection_drives_the_same_rows(tmp_path, capfd):
    """conn = traci.getConnection(label): the same rows as libsumo for the same seed, and a vehicle
    removed mid-run ends the agent without traci printing a failed command."""
    import sumolib
    import traci
    cfg = Config().with_overrides({"planner.global_planner": "astar"})
    traci.start([sumolib.checkBinary("sumo"), "-c", str(PAPER3), *be.SUMO_DEFAULTS, "--seed", "42"],
                label="api-test", stdout=subprocess.DEVNULL)
    conn = traci.getConnection("api-test")
    try:
        agent = EgoAgent(conn, "ego", config=cfg, steps_csv=tmp_path / "traci.csv")
        for _ in range(30):
            agent.step()
            conn.simulationStep()
        conn.vehicle.remove("ego")
        agent.step()
        conn.simulationStep()
        assert agent.end_reason == VEHICLE_LEFT
    finally:
        conn.close()
    c = _start(PAPER3)
    try:
        ref = EgoAgent(c, "ego", config=cfg, steps_csv=tmp_path / "libsumo.csv")
        for _ in range(30):
            ref.step()
            c.simulationStep()
        ref.close()
    finally:
        c.close()
    rows_t, rows_l = _rows(tmp_path / "traci.csv"), _rows(tmp_path / "libsumo.csv")
    assert len(rows_t) >= 25 and rows_t == rows_l
    assert "Error" not in capfd.readouterr().out
