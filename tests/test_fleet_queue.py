"""Automated vehicles in a queue (issue 29 item 3), against real SUMO: behind a car that stops, each keeps
the room to stop behind the one ahead of it if that one brakes at its limit, so none touches another."""

from __future__ import annotations

import itertools
import math
from pathlib import Path

import numpy as np
import pytest

from sumo_acodwa import Fleet
from sumo_acodwa.config import Config
from sumo_acodwa.geometry import Rect, ShapeSet
from sumo_acodwa.sim import backend as be
from sumo_acodwa.sim.scene import front_to_centre

QUEUE = Path(__file__).resolve().parent / "data" / "fleet" / "queue.sumocfg"


def _rects(c) -> dict[str, Rect]:
    """Every vehicle in the simulation as SUMO has it now (centre pose from the front bumper)."""
    out = {}
    for vid in c.vehicle.getIDList():
        fx, fy = c.vehicle.getPosition(vid)
        L = float(c.vehicle.getLength(vid))
        cx, cy, yaw = front_to_centre(fx, fy, c.vehicle.getAngle(vid), L)
        out[vid] = Rect(cx, cy, yaw, L, float(c.vehicle.getWidth(vid)), id=vid)
    return out


@pytest.mark.sumo
def test_automated_vehicles_queued_behind_a_stopping_car_do_not_touch(tmp_path):
    """queue.sumocfg: three automated vehicles follow a car at 10 m/s that brakes to a stop where the
    street is shut (a parked car opposite), stands 4 s and drives on. Each brakes behind the one ahead,
    all reach their goals, and after every step the automated vehicles' rectangles (exact geometry) keep
    more than 0.3 m apart (measured 0.75 m; predicting each leader at its speed alone, the third came
    within 0.012 m of the second at 2.9 m/s and ended stuck), and more than ``map.min_clearance_m``
    (0.2 m) from the car: the first, steering out to pass it while the parked car shuts the oncoming
    lane, creeps up to it at under 0.4 m/s, where the planner may keep only that much (measured 0.24
    m; 0.35 m when the agents behind it were predicted at their speed while braking). What
    SUMO reports of an automated vehicle's speed is the speed it commanded, but 0 while it backs up: the
    other agents see that one reverse (sim/scene.py reads its scene's command)."""
    import libsumo as c
    import sumolib
    c.start([sumolib.checkBinary("sumo"), "-c", str(QUEUE), *be.SUMO_DEFAULTS, "--seed", "42"])
    try:
        fleet = Fleet(c, steps_csv=tmp_path / "steps.csv")
        gap: dict[tuple[str, str], float] = {}
        slowest = math.inf
        checked = reversing_seen = 0
        while not fleet.done and c.simulation.getTime() < 60.0:
            fleet.step()
            live = [a for a in fleet.active.values() if a.last_row is not None and a.snap is not None]
            for a in live:
                v = float(a.last_row["speed_mps"])
                assert c.vehicle.getSpeed(a.ego_id) == pytest.approx(max(v, 0.0), abs=1e-9)
                checked += 1
                for b in live:              # SUMO says 0 for one backing up; the other agents see it reverse
                    if v < 0.0 and b is not a and a.ego_id in b.snap.moving.ids:
                        k = b.snap.moving.ids.index(a.ego_id)
                        yaw = float(a.last_row["yaw_rad"])
                        along = b.snap.moving.vel[k] @ np.array([math.cos(yaw), math.sin(yaw)])
                        assert along == pytest.approx(v, abs=1e-6)
                        reversing_seen += 1
            c.simulationStep()
            rects = _rects(c)
            queue = sorted(v for v in rects if v != "block")
            for u, w in itertools.combinations(queue, 2):
                other = ShapeSet.from_shapes([rects[w]])
                r = rects[u]
                d = float(other.rect_distance(np.array([[r.cx, r.cy, r.yaw]]), r.length, r.width)[0, 0])
                gap[(u, w)] = min(gap.get((u, w), math.inf), d)
            if "auto.2" in rects:
                slowest = min(slowest, float(c.vehicle.getSpeed("auto.2")))
        fleet.close()
    finally:
        c.close()
    assert {a.ego_id: a.end_reason for a in fleet.agents} == {"auto.0": "goal", "auto.1": "goal", "auto.2": "goal"}
    assert checked > 300 and reversing_seen > 0
    assert slowest < 0.5                               # the last one did queue: it stood (or all but)
    agents = {k: d for k, d in gap.items() if "lead" not in k}
    assert min(agents.values()) > 0.3, sorted(agents.items(), key=lambda kv: kv[1])[:3]
    to_car = {k: d for k, d in gap.items() if "lead" in k}
    assert min(to_car.values()) > Config().map.min_clearance_m, sorted(to_car.items(), key=lambda kv: kv[1])[:3]
