"""A car held before a pass waits no farther than ``traffic.wait_back_max_m`` before the blockage, however early the
route leaves its lane for it (planning/oncoming.py ``GapKeeper._wait_line``), aimed along its own lane meanwhile."""

from __future__ import annotations

import math

import numpy as np
import pytest
from test_oncoming import HW, L, car, street_lanes

from sumo_acodwa.config import TrafficConfig
from sumo_acodwa.geometry import Rect, ShapeSet
from sumo_acodwa.planning.oncoming import BLOCKAGE_REACH_M, HOLD_BACK_M, GapKeeper, blockage_start, stretches
from sumo_acodwa.planning.route import Route

CFG = TrafficConfig(gap_acceptance=True)


def early_route(x_lean: float = 30.0, x_out: float = 70.0, x_back: float = 100.0) -> Route:
    """Along the eastbound lane (y = -1.6), leaning towards the centre line from ``x_lean`` (a long diagonal) into the
    westbound lane by ``x_out`` (y = +1.2), back by ``x_back + 10``."""
    x = np.arange(0.0, 200.0, 0.5)
    up = np.clip((x - x_lean) / (x_out - x_lean), 0.0, 1.0)
    down = np.clip(((x_back + 10.0) - x) / 10.0, 0.0, 1.0)
    y = -1.6 + 2.8 * np.minimum(up, down)
    return Route(np.column_stack([x, y]), np.zeros((0, 2)), 200.0, "early")


def test_a_route_leaving_its_lane_early_holds_the_car_near_the_blockage_aimed_along_its_lane():
    lanes, route = street_lanes(), early_route()
    parked = ShapeSet.from_shapes([Rect(x, -1.6, 0.0, L, 1.8, id=f"p{x:.0f}", kind="vehicle") for x in (75.0, 81.0, 87.0)])
    oncoming = ShapeSet.from_shapes([car("onc", 140.0, 1.6, 13.9)])
    st = stretches(route, lanes, HW - 0.3, 0.0, 200.0, 12.0)[0]
    s_block = blockage_start(route, st, parked, HW + BLOCKAGE_REACH_M)
    assert route.point_at(s_block)[0] == pytest.approx(72.75, abs=0.6)   # the first parked car's rear
    ego_s = 20.0
    pose = (*route.point_at(ego_s), 0.0)
    keeper = GapKeeper(CFG)
    line = keeper.hold(route, lanes, oncoming, ego_s, 5.0, L, HW, 13.89, pose=pose, static=parked)
    assert line is not None and keeper.decision is not None and keeper.decision.wait
    # the route leaves its lane's centre about 33 m before the row (a side within 0.6 m of the line at x ~ 39):
    # held there the car would wait 35 m back; the line stands wait_back_max_m before the row instead
    assert keeper._pull_out - HOLD_BACK_M < s_block - 25.0
    assert keeper.hold_s() == pytest.approx(s_block - CFG.wait_back_max_m, abs=0.01)
    assert line.cx == pytest.approx(route.point_at(s_block - CFG.wait_back_max_m)[0], abs=0.01)
    # its look-ahead point lies in its own lane (the route there leans 1.7 m towards the centre line)
    keeper._straighten = None
    from sumo_acodwa.drivable import DrivableArea
    from sumo_acodwa.planning.world import EgoState, Snapshot
    snap = Snapshot(0.0, EgoState(*pose, 5.0), parked, oncoming, DrivableArea.from_lanes([([(0.0, 0.0), (200.0, 0.0)], 6.4)]),
                    (190.0, -1.6), lanes=lanes)
    tx, ty = keeper._held_target(snap, route, ego_s, route.point_at(ego_s + 30.0))
    assert ty == pytest.approx(-1.6, abs=0.35) and tx > pose[0]
    # 0: the line at the route's pull-out, as without the cap
    off = GapKeeper(TrafficConfig(gap_acceptance=True, wait_back_max_m=0.0))
    off.hold(route, lanes, oncoming, ego_s, 5.0, L, HW, 13.89, pose=pose, static=parked)
    assert off.hold_s() == pytest.approx(off._pull_out - HOLD_BACK_M)
    # a route that leaves its lane late (a 10 m ramp from 8 m before the row) keeps the usual line
    x = np.arange(0.0, 200.0, 0.5)
    late = Route(np.column_stack([x, -1.6 + 2.8 * np.minimum(np.clip((x - 65.0) / 10.0, 0.0, 1.0),
                                                            np.clip((110.0 - x) / 10.0, 0.0, 1.0))]),
                 np.zeros((0, 2)), 200.0, "late")
    k = GapKeeper(CFG)
    k.hold(late, lanes, oncoming, 35.0, 5.0, L, HW, 13.89, pose=(*late.point_at(35.0), 0.0), static=parked)
    assert math.isfinite(k.hold_s()) and k.hold_s() == pytest.approx(k._pull_out - HOLD_BACK_M)
