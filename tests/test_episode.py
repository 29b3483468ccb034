"""One episode for SUMO and the kinematic loop (planning/episode.py): the end rule and the step row."""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np
import pytest

from sumo_acodwa.config import Config
from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.geometry import Rect, ShapeSet
from sumo_acodwa.kinematic import Field, run_closed_loop
from sumo_acodwa.metrics.records import STEP_COLUMNS
from sumo_acodwa.planning.dwa_control import DWARecord
from sumo_acodwa.planning.episode import COLLISION, END_TIME, GOAL, STUCK, Termination, exact_clearance, step_row
from sumo_acodwa.planning.recovery import BACKUP, GAVE_UP
from sumo_acodwa.planning.weights import Adaptation
from sumo_acodwa.planning.world import Command, EgoState, Snapshot, StepTrace

ROOT = Path(__file__).resolve().parent.parent
PAPER3 = ROOT / "scenarios" / "paper_3" / "paper_3.sumocfg"


def _snap(t: float, x: float, goal=(100.0, 0.0), dt: float = 0.1) -> Snapshot:
    return Snapshot(t, EgoState(x, 0.0, 0.0, 1.0), ShapeSet.empty(), ShapeSet.empty(),
                    DrivableArea.box(0, -5, 120, 5), goal, dt)


def test_stuck_is_run_stuck_time_without_run_stuck_progress():
    cfg = Config().with_overrides({"run.stuck_time_s": 3.0, "run.stuck_progress_m": 1.0})
    term = Termination.of(cfg, _snap(0.0, 0.0))
    # 0.05 m a step: 1 m of progress every 20 steps (2 s < 3 s) restarts the clock; never stuck
    assert not any(term.after_step(_snap(k * 0.1, 0.05 * k), ()) for k in range(1, 200)) and term.reason == ""
    term = Termination.of(cfg, _snap(0.0, 0.0))
    k_end = next(k for k in range(1, 100) if term.after_step(_snap(k * 0.1, 0.02 * k), ()))
    # 0.02 m a step: 1 m of progress takes 50 steps (5 s) > 3 s: stuck after exactly 30 steps (3 s / 0.1 s)
    assert k_end == 30 and term.reason == STUCK


def test_holds_and_manoeuvres_stop_the_stuck_clock_and_giving_up_ends_at_once():
    cfg = Config().with_overrides({"run.stuck_time_s": 2.0})
    term = Termination.of(cfg, _snap(0.0, 0.0))
    # held by a red light for 5 s: not stuck; then 2 s more without progress: stuck
    assert not any(term.after_step(_snap(k * 0.1, 0.0), (), holds=("red",)) for k in range(1, 51))
    assert next(k for k in range(51, 200) if term.after_step(_snap(k * 0.1, 0.0), ())) == 70
    # 1 s of backing up does not count: 2 s after the start plus 1 s
    term = Termination.of(cfg, _snap(0.0, 0.0))
    assert not any(term.after_step(_snap(k * 0.1, 0.0), (), recovery_state=BACKUP) for k in range(1, 11))
    assert next(k for k in range(11, 200) if term.after_step(_snap(k * 0.1, 0.0), ())) == 30
    term = Termination.of(cfg, _snap(0.0, 0.0))
    assert term.after_step(_snap(0.1, 0.0), (), recovery_state=GAVE_UP) == STUCK
    # at once even while a gap wait or a red light holds the car (both count as progress otherwise)
    term = Termination.of(cfg, _snap(0.0, 0.0))
    assert term.after_step(_snap(0.1, 0.0), (), wait="gap:oncoming.6", recovery_state=GAVE_UP) == STUCK
    term = Termination.of(cfg, _snap(0.0, 0.0))
    assert term.after_step(_snap(0.1, 0.0), (), holds=("red",), recovery_state=GAVE_UP) == STUCK



def test_driving_along_the_route_away_from_the_goal_is_progress():
    """A detour (a street round a block) leads away from the goal: 1 m along the followed route per
    second is progress; a new route's progress counts from where it starts."""
    cfg = Config().with_overrides({"run.stuck_time_s": 3.0, "run.stuck_progress_m": 1.0})
    term = Termination.of(cfg, _snap(0.0, 0.0))
    # x goes back (away from the goal) while the route's progress grows by 0.15 m a step: never stuck
    assert not any(term.after_step(_snap(k * 0.1, -0.15 * k), (), along=(1, 0.15 * k)) for k in range(1, 200))
    # the same without the route's progress: stuck after 3 s
    term = Termination.of(cfg, _snap(0.0, 0.0))
    assert next(k for k in range(1, 200) if term.after_step(_snap(k * 0.1, -0.15 * k), ())) == 30
    # a new route every step restarts its progress: no progress is ever counted, stuck after 3 s
    term = Termination.of(cfg, _snap(0.0, 0.0))
    assert next(k for k in range(1, 200) if term.after_step(_snap(k * 0.1, -0.15 * k), (), along=(k, 5.0))) == 30


def test_goal_end_time_and_contact():
    cfg = Config().with_overrides({"run.max_sim_time_s": 2.0})
    tol = cfg.planner.goal_tolerance_m
    term = Termination.of(cfg, _snap(10.0, 0.0), end_time_s=50.0)
    assert term.before_command(_snap(10.0, 100.0 - tol - 1e-3)) == ""
    assert term.before_command(_snap(10.0, 100.0 - tol + 1e-6)) == GOAL
    term = Termination.of(cfg, _snap(10.0, 0.0), end_time_s=50.0)
    # max_sim_time_s after the first snapshot is earlier than the end time: the 20th command is the last
    assert term.before_command(_snap(10.0 + 1.9, 0.0)) == ""
    assert term.before_command(_snap(10.0 + 2.0, 0.0)) == END_TIME
    term = Termination.of(Config(), _snap(0.0, 0.0), end_time_s=0.5)
    assert [term.before_command(_snap(k * 0.1, 0.0)) for k in range(6)] == [""] * 5 + [END_TIME]
    term = Termination.of(Config(), _snap(0.0, 0.0))
    assert term.after_step(_snap(0.1, 0.0), ["parked_3"]) == COLLISION


def test_exact_clearance_and_the_row():
    static = ShapeSet.from_shapes([Rect(10.0, 0.0, 0.0, 4.5, 1.8, id="car"), Rect(80.0, 0.0, 0.0, 4.5, 1.8, id="far")])
    d, hits = exact_clearance(static, ShapeSet.empty(), (4.0, 0.0, 0.0), 4.5, 1.8)
    assert d == pytest.approx(10.0 - 2.25 - 4.0 - 2.25) and hits == []      # "far" is beyond 50 m
    d, hits = exact_clearance(static, ShapeSet.empty(), (8.0, 0.5, 0.0), 4.5, 1.8)
    assert d <= 0.0 and hits == ["car"]
    snap = _snap(1.5, 8.0)
    ad = Adaptation(np.array([0.1, 0.2, 0.3]), True, 5, 2.4, True, 0.5, True)
    cmd = Command(1.0, 0.1, 8.1, 0.0, 0.01, StepTrace(DWARecord((0.1, 0.2, 0.3), 40, 12, False, ad)))
    row = step_row(snap, cmd, 3.5, d, hits, holds=("red", "yield"))
    assert set(row) == set(STEP_COLUMNS)
    assert (row["time_s"], row["x_m"], row["speed_mps"], row["w_speed"], row["compute_ms"]) == (1.5, 8.0, 1.0, 0.3, 3.5)
    assert row["collision"] == "car" and row["rule_holds"] == "red;yield" and row["adapted"] is True
    assert (row["dense"], row["n_candidates"], row["n_admissible"]) == (True, 40, 12)
    rec = step_row(snap, Command(0.0, 0.0, 8.0, 0.0, 0.0, StepTrace(recovery="backup")), 0.1, d, hits)
    assert rec["recovery"] == "backup" and math.isnan(rec["w_heading"]) and rec["n_candidates"] == 0
    assert row["dist_to_goal_m"] == pytest.approx(92.0)


def test_kinematic_loop_ends_at_the_first_contact_and_writes_run_rows(tmp_path):
    """A car in the ego's way that drives into it (no way out): the episode ends at the first contact,
    with one row per step in run's columns."""
    area = DrivableArea.box(0, -3, 60, 3)
    ram = Rect(40.0, 0.0, math.pi, 4.5, 1.8, vx=-12.0, id="ram")
    f = Field(area, ShapeSet.empty(), (6.0, 0.0, 0.0), (54.0, 0.0), 0, 0, (ram,))
    cfg = Config().with_overrides({"planner.global_planner": "astar"})
    r = run_closed_loop(f, cfg, 0, max_steps=200, steps_csv=tmp_path / "steps.csv")
    rows = list(csv.DictReader((tmp_path / "steps.csv").open()))
    assert list(rows[0]) == STEP_COLUMNS and len(rows) == r.steps
    assert r.end_reason == COLLISION and r.collisions == 1 and rows[-1]["collision"] == "ram"
    assert all(row["collision"] == "" for row in rows[:-1])


@pytest.mark.sumo
def test_sumo_and_kinematic_end_a_blocked_field_alike():
    """The car faces a wall 2 m ahead with its goal behind it and no recovery: in SUMO (EgoAgent) and
    in the kinematic loop on the same field and configuration, the episode ends ``stuck`` after the
    same number of steps, run.stuck_time_s / 0.1 s. (The kinematic loop's old rule, more than 300 steps
    without 0.5 m of progress, could not end it before step 301.)"""
    import libsumo
    import sumolib

    from sumo_acodwa import EgoAgent
    from sumo_acodwa.sim import backend as be

    cfg = Config().with_overrides({"planner.global_planner": "astar", "recovery.enabled": False,
                                   "run.stuck_time_s": 4.0})
    start, goal = (25.0, 44.0, 0.0), (8.0, 44.0)
    wall_x = start[0] + 2.25 + 2.0 + 0.5   # 2 m ahead of the bumper: SUMO departs the ego at 2.78 m/s
    libsumo.start([sumolib.checkBinary("sumo"), "-c", str(PAPER3), *be.SUMO_DEFAULTS, "--seed", "42"])
    try:
        libsumo.polygon.add("wall", [(wall_x - 0.5, 37.0), (wall_x + 0.5, 37.0), (wall_x + 0.5, 50.0),
                                     (wall_x - 0.5, 50.0)], (255, 0, 0, 255), fill=True)
        agent = EgoAgent(libsumo, "ego", goal=goal, config=cfg, start=start)
        while not agent.done and libsumo.simulation.getTime() < 60.0:
            agent.step()
            libsumo.simulationStep()
        snap = agent.ctrl is not None and agent.snap
        assert snap
        field = Field(snap.area, snap.static, start, goal, 0, snap.static.n)
    finally:
        libsumo.close()
    assert "wall" in snap.static.ids
    r = run_closed_loop(field, cfg, agent.seed)
    assert agent.end_reason == r.end_reason == STUCK
    assert agent.stats.steps == r.steps == 40
    # neither came closer to the goal (both crept towards the wall and stopped there), neither touched it
    d0 = math.dist(start[:2], goal)
    assert math.dist(r.poses[-1, :2], goal) >= d0 and float(agent.last_row["dist_to_goal_m"]) >= d0
    assert not r.collision and agent.summary()["collision"] is False
