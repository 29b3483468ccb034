"""Cruising behind a leader (planning/cruise.py, module doc 2), against real SUMO: an automated vehicle
behind a slower car SUMO drives takes the cruise step while it follows, at the car-following speed;
at a red light the stop line is a standing leader it stops before."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from sumo_bodies import body_gap

from sumo_acodwa import Fleet
from sumo_acodwa.config import Config
from sumo_acodwa.planning.cruise import CRUISE
from sumo_acodwa.sim import backend as be

DATA = Path(__file__).resolve().parent / "data"
FOLLOW = DATA / "fleet" / "follow.sumocfg"


def _drive(cfg_path: Path, other: str, end_s: float, other_speed: float | None = None) -> tuple:
    """The fleet of ``cfg_path`` (its one agent "auto") until it is done or ``end_s``: the agent, its steps'
    rows, and (time, exact distance to ``other``, the agent's speed) after each step. With ``other_speed``
    SUMO drives ``other`` at that speed, its right of way ignored (speed mode 0)."""
    import libsumo as c
    import sumolib
    c.start([sumolib.checkBinary("sumo"), "-c", str(cfg_path), *be.SUMO_DEFAULTS, "--seed", "42"])
    try:
        fleet = Fleet(c)
        rows, gaps = [], []
        while not fleet.done and c.simulation.getTime() < end_s:
            fleet.step()
            if other_speed is not None and other in c.vehicle.getIDList():
                c.vehicle.setSpeedMode(other, 0)
                c.vehicle.setSpeed(other, other_speed)
            a = fleet.active.get("auto")
            if a is not None and a.last_row is not None:
                rows.append(dict(a.last_row))
            c.simulationStep()
            ids = c.vehicle.getIDList()
            if "auto" in ids and other in ids:
                gaps.append((float(c.simulation.getTime()), body_gap(c, "auto", other),
                             float(c.vehicle.getSpeed("auto"))))
        agent = fleet.agents[0]
        fleet.close()
    finally:
        c.close()
    return agent, rows, gaps


@pytest.mark.sumo
def test_ego_behind_a_slower_car_cruises_following_it():
    """follow.sumocfg: the automated vehicle closes from 8 m/s on a car SUMO drives at 6 m/s 40 m ahead
    (an oncoming car passes in the other lane). It takes most of its steps as cruise steps behind the
    car (``Cruise.followed``; the oncoming car passes beside), settles at the car's speed and IDM's gap, keeps at least ``cruise.follow_gap_m`` from it
    by exact geometry, never brakes harder than ``cruise.follow_decel_mps2`` on a cruise step nor than
    ``vehicle.brake_decel_mps2`` on any, and reaches the end of the street."""
    cfg = Config()
    agent, rows, gaps = _drive(FOLLOW, "lead", 60.0)
    assert agent.ego_id == "auto" and agent.end_reason == "goal"
    cr = agent.ctrl.cruise
    assert cr is not None
    cruised = [r for r in rows if r["recovery"] == CRUISE]
    assert cr.followed >= 100 and len(cruised) >= 0.6 * len(rows), (cr.followed, len(cruised), len(rows), cr.declined)
    assert min(d for _, d, _ in gaps) >= cfg.cruise.follow_gap_m, min(gaps, key=lambda g: g[1])
    # settled behind the car (at 8.5 m, IDM's s0 + v T + the DWA's threshold), until the goal comes in
    # reach (t = 19 s) and the full controller takes the steps
    behind = [(d, v) for t, d, v in gaps if 12.0 <= t <= 18.5]
    assert behind and max(abs(v - 6.0) for _, v in behind) < 0.1
    ideal = cfg.cruise.follow_gap_m + 6.0 * cfg.cruise.follow_headway_s + cfg.dwa.dist_threshold_m
    assert max(abs(d - ideal) for d, _ in behind) < 0.2
    dt = 0.1
    for prev, r in zip(rows, rows[1:]):
        decel = (float(prev["speed_mps"]) - float(r["speed_mps"])) / dt
        limit = cfg.cruise.follow_decel_mps2 if r["recovery"] == CRUISE else cfg.vehicle.brake_decel_mps2
        assert decel <= limit + 1e-6, (r["time_s"], decel, r["recovery"])


@pytest.mark.sumo
def test_red_light_stop_line_is_a_standing_leader():
    """tls.sumocfg with the goal 100 m past the junction (out of the corridor's reach at the line): the
    ego comes at 10 m/s to a light red until t = 15 s. The stop line (the rules' virtual obstacle) is a standing leader: the cruise step brakes for it (IDM towards a standstill
    ``cruise.stop_gap_m`` before it, never harder than ``cruise.follow_decel_mps2``), the car stands
    before the line while it is red and crosses it after green."""
    import libsumo as c
    import sumolib

    from sumo_acodwa import EgoAgent
    cfg = Config()
    c.start([sumolib.checkBinary("sumo"), "-c", str(DATA / "rules" / "tls.sumocfg"), *be.SUMO_DEFAULTS,
             "--seed", "42"])
    try:
        agent = EgoAgent(c, "ego", goal=(100.0, -5.25))
        rows = []
        while not agent.done and c.simulation.getTime() < 40.0:
            agent.step()
            if agent.last_row is not None:
                rows.append(dict(agent.last_row))
            c.simulationStep()
    finally:
        c.close()
    assert agent.end_reason == "goal"
    cr = agent.ctrl.cruise
    assert cr is not None and cr.followed >= 20, (cr.followed, cr.declined)
    stop_x, half = -11.0, 2.25                              # the end of the W2C lanes; half the car
    front = [float(r["x_m"]) + half * math.cos(float(r["yaw_rad"])) for r in rows]
    red = [k for k, r in enumerate(rows) if float(r["time_s"]) < 15.0]
    assert max(front[k] for k in red) < stop_x - cfg.dwa.dist_threshold_m
    # standing about stop_gap_m + the threshold + half the line's depth (0.5 m) before it, as the DWA
    # stands within 3 m of it (tests/test_rules.py)
    assert stop_x - 3.0 < front[red[-1]] < stop_x - 1.5
    standing = [k for k in red if float(rows[k]["time_s"]) >= 13.0]
    assert standing and all(float(rows[k]["speed_mps"]) < 0.1 for k in standing)
    braking = [(float(a["speed_mps"]) - float(b["speed_mps"])) / 0.1 for a, b in zip(rows, rows[1:])
               if b["recovery"] == CRUISE]
    assert max(braking) <= cfg.cruise.follow_decel_mps2 + 1e-6
    assert any(f >= stop_x for f in front)


CROSSING = DATA / "fleet" / "crossing.sumocfg"


@pytest.mark.sumo
@pytest.mark.parametrize("speed", [10.0, 3.0])
def test_car_crossing_the_junction_ahead(speed):
    """crossing.sumocfg: the automated vehicle drives the main road at up to 13.89 m/s while a car SUMO
    drives (right of way ignored: speed mode 0) crosses the junction ahead of it on the minor road at
    ``speed``. At 10 m/s it is through the ego's lane (t = 2 to 3.5 s) while the ego is still 40 to 55 m
    back, where it could not be by then: the car is clear of the ego (planning/cruise.py, module doc 1)
    and every step from the start until the goal comes in reach cruises, none declined for a vehicle,
    at full speed. At 3 m/s it reaches the ego's lane about when the ego could: the steps it is in reach
    of are followed or the DWA's, and the ego keeps ``dwa.dist_threshold_m`` from it by exact geometry;
    both reach the goal without a contact."""
    cfg = Config()
    agent, rows, tracked = _drive(CROSSING, "cross", 40.0, speed)
    gaps = [d for _, d, _ in tracked]
    assert agent.end_reason == "goal" and not any(r["collision"] for r in rows)
    cr = agent.ctrl.cruise
    assert cr is not None and min(gaps) >= cfg.dwa.dist_threshold_m
    if speed == 10.0:
        assert cr.declined["vehicle"] == 0, cr.declined
        before_goal = [r for r in rows if float(r["dist_to_goal_m"]) > 70.0]
        assert len(before_goal) > 60 and all(r["recovery"] == CRUISE for r in before_goal)
        assert min(float(r["speed_mps"]) for r in before_goal) >= 10.0
