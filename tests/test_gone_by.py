"""``traffic.gone_by``: an oncoming car counts as gone by only if its rear will have passed the ego's front before
the ego's body comes within ``traffic.gone_by_margin_m`` of the oncoming lane, and until it has the keeper keeps
the body that far off the lane with a standing wall along the divide (planning/oncoming.py)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from test_oncoming import HW, L, car, street_lanes, swerve_route

from sumo_acodwa.config import TrafficConfig
from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.geometry import ShapeSet
from sumo_acodwa.planning.clearance_field import ClearanceField
from sumo_acodwa.planning.oncoming import (
    WALL_KEEP_M,
    GapKeeper,
    decide,
    pass_speeds,
    stretches,
    swing_time,
    time_to_cover,
)
from sumo_acodwa.planning.world import EgoState, Snapshot

# the swing's times below are worked out for a pass from a stand at 2 m/s^2 up to 6 m/s (the defaults are 2.5 and 8)
CFG = TrafficConfig(gap_acceptance=True, gone_by=True, pass_speed_mps=6.0, pass_accel_mps2=2.0)
LANES, ROUTE = street_lanes(), swerve_route()   # the route leaves y = -1.6 at x = 50, y = 1.2 from x = 60
V = 13.9                                       # the oncoming car's speed [m/s]
R = math.hypot(0.5 * L, 0.9)                   # how far its rear lies behind its centre, as the keeper reads it [m]


def test_the_swing_reaches_the_margin_where_the_route_brings_a_side_within_it():
    """The route climbs 0.28 m per metre from x = 50; a side 0.9 + 0.4 m from the centre reaches the divide (y = 0)
    with the front at about x = 51.1-51.8 (0.5 m samples, 0.25 m lane cells). From a stand at x = 45, accelerating
    at 2 m/s^2, the centre covers the 4.5 m to there in sqrt(2 * 4.5 / 2) = 2.1 s."""
    st = stretches(ROUTE, LANES, HW - 0.3, 0.0, 200.0, 12.0)[0]
    s_way = np.arange(45.0, st.s_out + 0.5 * L, 0.5)
    t_sw, front = swing_time(ROUTE, LANES, s_way, pass_speeds(s_way, st, 0.0, 13.89, CFG), 0.0, L, HW, CFG)
    assert 51.0 <= front <= 52.0
    assert t_sw == pytest.approx(time_to_cover(np.full(int(round((front - 0.5 * L - 45.0) / 0.5)), 6.0), 0.5, 0.0,
                                               2.0))
    assert t_sw == pytest.approx(2.1, abs=0.15)
    # standing with the body within the margin already: no time at all
    assert swing_time(ROUTE, LANES, np.arange(50.0, 60.0, 0.5), np.full(20, 6.0), 0.0, L, HW, CFG)[0] == 0.0


def test_a_car_whose_rear_passes_the_front_before_the_swing_reaches_the_margin_is_gone_by_one_a_second_later_not():
    """The ego stands at x = 45 (front 47.25); its body reaches the margin about 2.1 s on, its front then at about
    51.75 m. A car at 13.9 m/s with its centre at x = 75 has its rear (2.4 m behind the centre) at 77.4 - 29.5 = 47.9
    m by then, past that front less GONE_BY_LEAD_M (1 m): gone by, the ego may go, and the car is named for the
    wall. A second later (the car 13.9 m farther up the road, its rear at 61.8 m then) it is beside the ego when
    the body nears its lane: wait. Without gone_by the car at 75 m holds the ego too (its rear is ahead of the
    ego's rear), and so does it when the ego stands with its body already within the margin."""
    st = stretches(ROUTE, LANES, HW - 0.3, 0.0, 200.0, 12.0)[0]
    go = decide(st, ROUTE, ShapeSet.from_shapes([car("by", 75.0, 1.6, V)]), 45.0, 0.0, L, 13.89, CFG, lanes=LANES,
                half_width=HW, gone_by=True)
    assert not go.wait and go.gone == ("by",)
    later = decide(st, ROUTE, ShapeSet.from_shapes([car("by", 75.0 + V, 1.6, V)]), 45.0, 0.0, L, 13.89, CFG,
                   lanes=LANES, half_width=HW, gone_by=True)
    assert later.wait and later.blocker == "by" and later.gone == ()
    assert decide(st, ROUTE, ShapeSet.from_shapes([car("by", 75.0, 1.6, V)]), 45.0, 0.0, L, 13.89, CFG, lanes=LANES,
                  half_width=HW).wait
    # the ego 4.5 m on, the route's body within the margin where it stands: the car at 75 m now counts
    near = decide(st, ROUTE, ShapeSet.from_shapes([car("by", 75.0, 1.6, V)]), 49.5, 0.0, L, 13.89, CFG, lanes=LANES,
                  half_width=HW, gone_by=True)
    assert near.wait and near.gone == ()


def test_the_wall_keeps_the_body_off_the_oncoming_lane_until_the_car_has_passed_the_front():
    """The keeper let the ego go past car "by": while its rear is ahead of the ego's front, :meth:`GapKeeper.step`
    puts standing pieces along the divide (y = 0), their near face ``WALL_KEEP_M - gone_by_margin_m`` (0.6 - 0.4 =
    0.2 m) into the oncoming lane, the local planner keeping dist_threshold (0.5 m) to them at
    speed, from behind the ego to beyond its front, and aims the car along its own lane (y = -1.6). Once the car's
    rear is behind the ego's front the wall is gone and the keeper forgets the car."""
    area = DrivableArea.from_lanes([([(0.0, 0.0), (200.0, 0.0)], 6.4)])
    field = ClearanceField.build(area, ShapeSet.empty(), 0.1, 3.2)
    ego = EgoState(45.0, -1.6, 0.0, 2.0, 0.0, 0.0, L, 1.8)
    keeper = GapKeeper(CFG)
    keeper.gone = {"by"}

    def step(x_car: float) -> tuple[Snapshot, tuple[float, float]]:
        snap = Snapshot(0.0, ego, ShapeSet.empty(), ShapeSet.from_shapes([car("by", x_car, 1.6, V)]), area,
                        (190.0, -1.6), lanes=LANES)
        return keeper.step(snap, ROUTE, 45.0, (60.0, 1.2), field, 1.4)

    out, target = step(55.0)
    wall = out.virtual
    assert wall.n >= 6 and all(i == "gone:by" for i in wall.ids)
    # its near face (the pieces are 0.4 m deep, centred 0.2 m beyond it) 0.2 m beyond the divide, within the
    # lane map's 0.25 m cells and the tilt of the pieces on the route's ramp
    face = wall.centre[:, 1] - 0.2
    assert np.allclose(face, WALL_KEEP_M - CFG.gone_by_margin_m, atol=0.1)
    xs = wall.centre[:, 0]
    assert xs.min() < 45.0 - 0.5 * L and xs.max() > 45.0 + 0.5 * L + 6.0
    assert target[1] == pytest.approx(-1.6, abs=0.3) and target[0] > 45.0 + 0.5 * L
    assert keeper.gone == {"by"}
    # the car's rear 0.5 m behind the ego's front: no wall, the car forgotten
    out, _ = step(45.0 + 0.5 * L - 0.5 - R)
    assert out.virtual.n == 0 and keeper.gone == set()


def test_a_car_let_go_past_counts_no_more_but_the_pass_waits_for_it_to_pass_the_front():
    """A car let go past for this stretch (``let_go``) is not counted again: the wall keeps the body off its lane
    until it has passed the ego's front. Asked again without ``gone_by`` (the body turned out behind it, or its
    timing changed while the ego rolls), the car counted until its rear passed the ego's rear and the decision
    flipped to wait. Where its rear is still ahead of the front the pass is timed later by the time it needs to
    pass the front: 10 m ahead of a standing ego's front at 13.9 m/s, 0.72 s (asked without gone_by, no swing
    time to take it from), so a next car that leaves the pass just its time plus the margin holds it."""
    st = stretches(ROUTE, LANES, HW - 0.3, 0.0, 200.0, 12.0)[0]
    front = 45.0 + 0.5 * L
    beside = ShapeSet.from_shapes([car("by", front - 0.5 - R, 1.6, V)])   # its rear 0.5 m behind the front
    assert decide(st, ROUTE, beside, 45.0, 0.0, L, 13.89, CFG, lanes=LANES, half_width=HW).wait
    assert not decide(st, ROUTE, beside, 45.0, 0.0, L, 13.89, CFG, lanes=LANES, half_width=HW,
                      let_go=frozenset({"by"})).wait
    # (the ego 15 m farther back, the car on the straight before the route's ramp, its arc length its x)
    ahead = ShapeSet.from_shapes([car("by", 30.0 + 0.5 * L + 10.0 - R, 1.6, V)])
    free = decide(st, ROUTE, ShapeSet.empty(), 30.0, 0.0, L, 13.89, CFG, lanes=LANES, half_width=HW)
    late = decide(st, ROUTE, ahead, 30.0, 0.0, L, 13.89, CFG, lanes=LANES, half_width=HW, let_go=frozenset({"by"}))
    assert not late.wait and late.t_clear == pytest.approx(free.t_clear + 10.0 / V, abs=1e-6)
