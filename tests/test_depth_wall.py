"""The wall beyond a pass's depth (planning/oncoming.py ``GapKeeper._depth_wall``, ``divide_across``): in a pass
through the inner oncoming lane of two, a car coming in the outer one (which the gap decision leaves out) gets a
wall between the two, and the car swinging out is held out of the outer lane."""

from __future__ import annotations

import math

import numpy as np
import pytest
from test_oncoming import HW, LANE_W, L, car, street_lanes, swerve_route, two_lane_street

from sumo_acodwa.config import TrafficConfig
from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.geometry import ShapeSet
from sumo_acodwa.planning.lanes import LaneMap
from sumo_acodwa.planning.oncoming import WALL_DEPTH_M, GapKeeper, divide_across, pass_depth, stretches
from sumo_acodwa.planning.raster import GridSpec
from sumo_acodwa.planning.route import Route
from sumo_acodwa.planning.world import EgoState, Snapshot

CFG = TrafficConfig(gap_acceptance=True)
AREA = DrivableArea.from_lanes([([(0.0, 0.0), (200.0, 0.0)], 4.0 * LANE_W)])


def test_the_divide_is_found_from_the_own_lane_and_from_over_the_centre_line():
    lanes, route = two_lane_street(), swerve_route()
    # at x = 20 the route runs in its own lane (y = -1.6), at x = 75 over the centre line (y = 1.2): the divide is
    # y = 0 from both, the oncoming lanes to its left
    u, sign = divide_across(route, lanes, np.array([20.0, 75.0]))
    assert u == pytest.approx([1.6, -1.2], abs=0.1) and list(sign) == [1.0, 1.0]
    # a route in the westbound lane: the lanes against it (eastbound) lie to its left as well, 1.6 m off
    x = np.arange(199.5, -0.1, -0.5)
    back = Route(np.column_stack([x, np.full(len(x), 1.6)]), np.zeros((0, 2)), 200.0, "back")
    u, sign = divide_across(back, lanes, np.array([100.0]))
    assert u == pytest.approx([1.6], abs=0.1) and list(sign) == [1.0]
    # a lane map with no lane against the route's way: no divide
    one_way = LaneMap.from_lanes([([(0.0, -1.6), (200.0, -1.6)], LANE_W, True)],
                                 GridSpec.covering(-1.0, -4.0, 201.0, 4.0, 0.25))
    u, sign = divide_across(route, one_way, np.array([20.0]))
    assert np.isnan(u[0]) and sign[0] == 0.0


def keeper_in_pass(lanes, route, moving: ShapeSet) -> tuple[GapKeeper, float, Snapshot]:
    st = stretches(route, lanes, HW - 0.3, 0.0, 200.0, 12.0)[0]
    keeper = GapKeeper(CFG)
    s_ego = st.s_in + 2.0
    assert keeper.hold(route, lanes, moving, s_ego, 5.0, L, HW, 13.89) is None   # committed: already in it
    assert keeper.passing(s_ego, L)
    x, y = route.point_at(s_ego)
    snap = Snapshot(0.0, EgoState(x, y, 0.2, 5.0), ShapeSet.empty(), moving, AREA, (190.0, -1.6), lanes=lanes)
    return keeper, s_ego, snap


def test_a_car_in_the_outer_oncoming_lane_gets_a_wall_beyond_the_passs_depth():
    lanes, route = two_lane_street(), swerve_route()
    st = stretches(route, lanes, HW - 0.3, 0.0, 200.0, 12.0)[0]
    depth = pass_depth(st, route, lanes, 0.9)
    assert depth == pytest.approx(2.1, abs=0.15)
    outer = ShapeSet.from_shapes([car("outer", st.s_out + 40.0, 4.8, 13.9)])
    keeper, s_ego, snap = keeper_in_pass(lanes, route, outer)
    wall = keeper._depth_wall(snap, route, s_ego)
    assert keeper.outer == {"outer"} and len(wall) >= 10
    # the near face lane_margin_m beyond the depth from the divide (y = 0), all along the pass, ahead of the ego
    # (on the route's ramps the pieces lie along its heading, tilted: within 0.2 m there)
    faces = np.array([r.cy - 0.5 * WALL_DEPTH_M for r in wall])
    xs = np.array([r.cx for r in wall])
    flat = (xs > 62.0) & (xs < 88.0)
    assert flat.sum() >= 8
    assert faces[flat] == pytest.approx(np.full(flat.sum(), depth + CFG.lane_margin_m), abs=0.1)
    assert faces == pytest.approx(np.full(len(wall), depth + CFG.lane_margin_m), abs=0.2)
    assert xs.min() < snap.ego.x - 0.5 * L and xs.max() > snap.ego.x + 20.0
    assert all(r.kind == "virtual" and r.id == "depth:outer" and r.vx == 0.0 for r in wall)
    # in the snapshot the local planner is given
    walled = keeper._with_depth_wall(snap, route, s_ego)
    assert walled.virtual.n == len(wall)

    # a car in the inner lane (the pass's own: the decision counted it), one going the ego's way, one standing, one
    # gone by the ego's rear: no wall
    for other in (car("inner", st.s_out + 40.0, 1.6, 13.9), car("same", st.s_out + 40.0, 4.8, 13.9, yaw=0.0),
                  car("standing", st.s_out + 40.0, 4.8, 0.0), car("gone", snap.ego.x - 12.0, 4.8, 13.9)):
        k, s, sn = keeper_in_pass(lanes, route, ShapeSet.from_shapes([other]))
        assert k._depth_wall(sn, route, s) == [] and not k.outer, other.id
    # held before the stretch (not in a pass): no wall
    held = GapKeeper(CFG)
    onc = ShapeSet.from_shapes([car("outer", st.s_out + 40.0, 4.8, 13.9), car("inner", st.s_out + 30.0, 1.6, 13.9)])
    assert held.hold(route, lanes, onc, st.s_in - 20.0, 5.0, L, HW, 13.89) is not None
    sn = Snapshot(0.0, EgoState(*route.point_at(st.s_in - 20.0), 0.0, 5.0), ShapeSet.empty(), onc, AREA, (190.0, -1.6),
                  lanes=lanes)
    assert held._depth_wall(sn, route, st.s_in - 20.0) == []
    # off: never
    off = GapKeeper(TrafficConfig(gap_acceptance=True, depth_wall=False))
    off.current, off._pull_out = keeper.current, keeper._pull_out
    assert off._depth_wall(snap, route, s_ego) == []


def test_on_a_street_of_one_lane_each_way_the_oncoming_car_is_the_passs_own():
    """One lane each way: the oncoming car drives in the lane the pass enters, the decision counted it, no wall."""
    lanes, route = street_lanes(), swerve_route()
    st = stretches(route, lanes, HW - 0.3, 0.0, 200.0, 12.0)[0]
    keeper, s_ego, snap = keeper_in_pass(lanes, route, ShapeSet.from_shapes([car("onc", st.s_out + 40.0, 1.6, 13.9)]))
    assert keeper._depth_wall(snap, route, s_ego) == [] and math.isfinite(keeper._depth)
