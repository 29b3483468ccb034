"""Waiting in a queue (planning/queue.py): behind a vehicle of the traffic standing in its way, the ego waits,
and neither the recovery nor the stuck rule takes that for a stall."""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np
import pytest

from sumo_acodwa.config import Config
from sumo_acodwa.geometry import Rect, ShapeSet
from sumo_acodwa.planning.queue import queue_leader
from sumo_acodwa.planning.route import Route
from sumo_acodwa.planning.world import EgoState

DATA = Path(__file__).resolve().parent / "data" / "queue"


def _ego(v: float = 0.0) -> EgoState:
    return EgoState(0.0, 0.0, 0.0, v, 4.5, 1.8)


def _cars(*specs: tuple[str, float, float, float, float]) -> ShapeSet:
    """(id, centre x, centre y, heading, speed) each."""
    return ShapeSet.from_shapes([Rect(x, y, yaw, 4.5, 1.8, v * math.cos(yaw), v * math.sin(yaw), id=i)
                                 for i, x, y, yaw, v in specs])


S0 = 20.0   # the ego (x = 0) on the route from x = -20
ROUTE = Route(np.column_stack([np.arange(-20.0, 200.5, 0.5), np.zeros(441)]), np.zeros((0, 2)), 220.0, "test")


def test_the_standing_car_just_ahead_heading_the_same_way_is_the_queue_leader():
    # rear of "lead" 2.75 m ahead of the ego's front: the queue's leader, the nearer of two
    cars = _cars(("far", 20.0, 0.0, 0.0, 0.0), ("lead", 7.25, 0.0, 0.0, 0.0))
    assert queue_leader(ROUTE, S0, _ego(), cars, 6.0) == "lead"
    assert queue_leader(ROUTE, S0, _ego(), cars, 2.0) == ""                         # beyond the gap
    assert queue_leader(ROUTE, S0, _ego(1.0), cars, 6.0) == ""                      # the ego drives
    assert queue_leader(ROUTE, S0, _ego(), _cars(("lead", 7.25, 0.0, 0.0, 3.0)), 6.0) == ""     # it drives
    assert queue_leader(ROUTE, S0, _ego(), _cars(("lead", 7.25, 0.0, math.pi, 0.0)), 6.0) == ""  # oncoming
    assert queue_leader(ROUTE, S0, _ego(), _cars(("lead", 7.25, 3.2, 0.0, 0.0)), 6.0) == ""     # next lane
    assert queue_leader(ROUTE, S0, _ego(), _cars(("lead", -7.25, 0.0, 0.0, 0.0)), 6.0) == ""    # behind


def _drive(tmp_path: Path, name: str, **sets: object) -> tuple[dict, list[dict]]:
    """stand.sumocfg in a user's loop: ``lead`` stands its first 20 s with its front at x = 108 (beside the
    parked ``block``: the street is shut), by setSpeed 0 (traffic, no stop)."""
    import libsumo
    import sumolib

    from sumo_acodwa.sim import backend as be
    from sumo_acodwa.sim.agent import EgoAgent
    cfg = Config().with_overrides({"planner.global_planner": "astar", "run.stuck_time_s": 5.0,
                                   "recovery.stall_s": 2.0, **sets})
    libsumo.start([sumolib.checkBinary("sumo"), "-c", str(DATA / "stand.sumocfg"), *be.SUMO_DEFAULTS])
    stood = math.nan
    try:
        agent = EgoAgent(libsumo, "ego", config=cfg, steps_csv=tmp_path / f"{name}.csv", end_time_s=60.0)
        while not agent.done:
            t = libsumo.simulation.getTime()
            if "lead" in libsumo.vehicle.getIDList():
                if math.isnan(stood):
                    stood = t
                standing = not math.isnan(stood) and t < stood + STAND_S
                libsumo.vehicle.setSpeed("lead", 0.0 if standing else -1.0)
            agent.step()
            libsumo.simulationStep()
    finally:
        libsumo.close()
    with open(tmp_path / f"{name}.csv", newline="") as fh:
        return {**agent.summary(), "stood": stood}, list(csv.DictReader(fh))


STAND_S = 20.0


@pytest.mark.sumo
def test_the_ego_waits_in_the_queue_behind_a_standing_car_then_drives_on(tmp_path):
    """The car ahead stands 20 s beside a parked car (the street is shut), more than twice the run's stuck
    limit (5 s here); the ego stands behind it (wait "queue:lead"), starts no recovery manoeuvre, and
    reaches its goal once the car drives on. With queue waits allowed 0 s, the same stand is a stall:
    the recovery plans a way out or the run ends stuck."""
    s, steps = _drive(tmp_path, "queue")
    assert s["end_reason"] == "goal" and not s["collision"]
    queued = [r for r in steps if r["wait"] == "queue:lead"]
    assert float(s["queue_wait_s"]) == pytest.approx(0.1 * len(queued), abs=0.05) and float(s["queue_wait_s"]) > 5.0
    assert all(float(r["time_s"]) < s["stood"] + STAND_S + 0.5 for r in queued)
    assert {r["recovery"] for r in steps} <= {"follow", "cruise"}
    s0, steps0 = _drive(tmp_path, "no_queue", **{"recovery.queue_wait_max_s": 0.0})
    assert not any(r["wait"] for r in steps0)
    assert s0["end_reason"] == "stuck" or {r["recovery"] for r in steps0} - {"follow", "cruise"}
