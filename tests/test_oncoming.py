"""Gap acceptance before a pass through the oncoming lane (planning/oncoming.py), and its run in SUMO."""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np
import pytest

from sumo_acodwa.config import Config, TrafficConfig
from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.geometry import Rect, ShapeSet
from sumo_acodwa.planning.episode import GAP_WAIT, Termination
from sumo_acodwa.planning.lanes import LaneMap
from sumo_acodwa.planning.oncoming import (
    HOLD_BACK_M,
    HOLD_DEPTH_M,
    STAND_MARGIN_M,
    STAND_SIDE_M,
    STRAIGHTEN_GAP_M,
    SWING_RUN_M,
    GapKeeper,
    along_route,
    decide,
    depth_beyond_divide,
    free_width,
    narrow_parts,
    pass_depth,
    pass_speeds,
    stretches,
    time_to_cover,
)
from sumo_acodwa.planning.raster import GridSpec
from sumo_acodwa.planning.route import Route
from sumo_acodwa.planning.world import EgoState, Snapshot

DATA = Path(__file__).resolve().parent / "data" / "oncoming"
LANE_W, HW, L = 3.2, 0.9, 4.5
CFG = TrafficConfig(gap_acceptance=True)


def street_lanes(length: float = 200.0) -> LaneMap:
    """Eastbound lane (the ego's) centred on y = -1.6, westbound on y = +1.6."""
    lanes = [([(0.0, -1.6), (length, -1.6)], LANE_W, True), ([(length, 1.6), (0.0, 1.6)], LANE_W, False)]
    return LaneMap.from_lanes(lanes, GridSpec.covering(-1.0, -4.0, length + 1.0, 4.0, 0.25))


def swerve_route(x_out: float = 60.0, x_back: float = 90.0, y_pass: float = 1.2) -> Route:
    """A route along the eastbound lane that swings into the westbound one between ``x_out`` and
    ``x_back`` (10 m ramps either side)."""
    x = np.arange(0.0, 200.0, 0.5)
    up = np.clip((x - (x_out - 10.0)) / 10.0, 0.0, 1.0)
    down = np.clip(((x_back + 10.0) - x) / 10.0, 0.0, 1.0)
    y = -1.6 + (y_pass + 1.6) * np.minimum(up, down)
    return Route(np.column_stack([x, y]), np.zeros((0, 2)), 200.0, "test")


def car(vid: str, x: float, y: float, speed: float, yaw: float = math.pi) -> Rect:
    return Rect(x, y, yaw, L, 1.8, speed * math.cos(yaw), speed * math.sin(yaw), id=vid, kind="vehicle")


def test_stretches_cover_the_swerve_and_merge_close_runs():
    lanes, route = street_lanes(), swerve_route()
    found = stretches(route, lanes, HW, 0.0, 200.0, merge_gap_m=12.0)
    assert len(found) == 1
    st = found[0]
    # the body's side reaches the centre line once the centre is 0.7 m above the lane centre (y = -0.9)
    assert 50.0 + 10.0 * 0.7 / 2.8 - 1.0 < st.s_in < 55.0
    assert 95.0 < st.s_out < 100.0 - 10.0 * 0.7 / 2.8 + 1.0
    assert stretches(route, lanes, HW, 120.0, 200.0, 12.0) == []
    # two swerves 8 m apart are one pass; 30 m apart, two
    two = Route(np.vstack([swerve_route(40, 50).waypoints[:150], swerve_route(88, 100).waypoints[150:]]),
                np.zeros((0, 2)), 200.0, "test")
    assert len(stretches(two, lanes, HW, 0.0, 200.0, merge_gap_m=40.0)) == 1
    assert len(stretches(two, lanes, HW, 0.0, 200.0, merge_gap_m=5.0)) == 2


def test_time_to_cover_accelerates_to_the_cap():
    # 40 m from a stand at 2 m/s^2 to 6 m/s: 3 s and 9 m, then 31 m at 6 m/s
    t = time_to_cover(np.full(80, 6.0), 0.5, 0.0, 2.0)
    assert t == pytest.approx(3.0 + 31.0 / 6.0, abs=0.1)
    # a creep: 0.5 s to 1 m/s over 0.25 m, 9.75 m at 1 m/s (the first sample is timed at its mean speed)
    assert time_to_cover(np.full(20, 1.0), 0.5, 0.0, 2.0) == pytest.approx(10.25, abs=0.3)
    assert time_to_cover(np.zeros(0), 0.5, 3.0, 2.0) == 0.0


def test_an_oncoming_car_too_near_makes_the_ego_wait_a_far_one_does_not():
    route = swerve_route()
    st = stretches(route, street_lanes(), HW, 0.0, 200.0, 12.0)[0]
    ego_s = st.s_in - 5.0
    none = decide(st, route, ShapeSet.empty(), ego_s, 0.0, L, 13.89, CFG)
    assert not none.wait and none.t_clear == pytest.approx(time_to_cover(
        np.full(len(np.arange(ego_s, st.s_out + 0.5 * L, 0.5)), CFG.pass_speed_mps), 0.5, 0.0, CFG.pass_accel_mps2))
    near = decide(st, route, ShapeSet.from_shapes([car("near", st.s_out + 60.0, 1.6, 13.9)]), ego_s, 0.0, L, 13.89, CFG)
    assert near.wait and near.blocker == "near" and near.t_blocker < near.t_clear
    far = decide(st, route, ShapeSet.from_shapes([car("far", st.s_out + 230.0, 1.6, 13.9)]), ego_s, 0.0, L, 13.89, CFG)
    assert not far.wait and far.t_blocker > far.t_clear + CFG.gap_margin_s
    # a car with the ego (behind it, or ahead in its lane) is not oncoming; a car already behind the ego is gone
    same = ShapeSet.from_shapes([car("behind", ego_s - 20.0, -1.6, 13.9, 0.0), car("passed", ego_s - 10.0, 1.6, 13.9)])
    assert not decide(st, route, same, ego_s, 0.0, L, 13.89, CFG).wait
    # a car standing in the oncoming lane within the stretch (a queue) blocks it
    queue = ShapeSet.from_shapes([car("queued", 0.5 * (st.s_in + st.s_out), 1.6, 0.0)])
    assert decide(st, route, queue, ego_s, 0.0, L, 13.89, CFG).blocker == "queued"


def test_a_car_a_pass_was_aborted_for_closes_the_gap_until_it_has_gone_by():
    """A car the ego aborted a pass for, braked by the ego's body and driving on at 3 m/s 90 m off, is timed
    far off at that speed (the gap looks open); held for (``hold_for``), it closes the gap until its rear has
    passed the ego's rear (field 77012: the ego went again, turned out, and stood 110 s over the line)."""
    route = swerve_route()
    st = stretches(route, street_lanes(), HW, 0.0, 200.0, 12.0)[0]
    ego_s = st.s_in - 5.0
    slow = ShapeSet.from_shapes([car("onc", st.s_out + 90.0, 1.6, 3.0)])
    assert not decide(st, route, slow, ego_s, 0.0, L, 13.89, CFG).wait
    held = decide(st, route, slow, ego_s, 0.0, L, 13.89, CFG, hold_for=frozenset({"onc"}))
    assert held.wait and held.blocker == "onc"
    # once its rear is behind the ego's rear it no longer counts, held for or not
    passed = ShapeSet.from_shapes([car("onc", ego_s - 10.0, 1.6, 13.9)])
    assert not decide(st, route, passed, ego_s, 0.0, L, 13.89, CFG, hold_for=frozenset({"onc"})).wait


def two_lane_street(length: float = 200.0) -> LaneMap:
    """Two eastbound lanes (the ego's) centred on y = -1.6 and -4.8, two westbound on +1.6 and +4.8."""
    lanes = [([(0.0, y), (length, y)], LANE_W, True) for y in (-1.6, -4.8)]
    lanes += [([(length, y), (0.0, y)], LANE_W, False) for y in (1.6, 4.8)]
    return LaneMap.from_lanes(lanes, GridSpec.covering(-1.0, -7.0, length + 1.0, 7.0, 0.25))


def test_depth_beyond_the_divide_of_the_pass_and_of_each_oncoming_lane():
    lanes = two_lane_street()
    # the ego's body, centred 1.2 m over the centre line, reaches 2.1 m into the westbound lanes; in its lane, 0
    near, deep = depth_beyond_divide(lanes, np.array([[50.0, 1.2], [50.0, -1.6]]), np.zeros(2), HW)
    assert deep == pytest.approx([2.1, 0.0], abs=0.15) and near[1] == 0.0
    # a westbound car keeps 0.7 m from the divide in the inner lane, 3.9 m in the outer; over the line, 0
    near, _ = depth_beyond_divide(lanes, np.array([[80.0, 1.6], [80.0, 4.8], [80.0, 0.3]]), np.zeros(3), HW)
    assert near == pytest.approx([0.7, 3.9, 0.0], abs=0.15)
    # off the lanes: nothing to say
    assert np.isnan(depth_beyond_divide(lanes, np.array([[80.0, 30.0]]), np.zeros(1), HW)[0][0])


def test_only_a_car_in_an_oncoming_lane_the_pass_enters_closes_the_gap():
    """Two lanes each way, a pass 1.2 m over the centre line (into the inner westbound lane): a car
    coming in the outer westbound lane does not make the ego wait, the same car in the inner one does."""
    lanes, route = two_lane_street(), swerve_route()
    st = stretches(route, lanes, HW, 0.0, 200.0, 12.0)[0]
    ego_s = st.s_in - 5.0
    assert pass_depth(st, route, lanes, HW) == pytest.approx(2.1, abs=0.15)
    for y, waits in ((4.8, False), (1.6, True)):
        cars = ShapeSet.from_shapes([car("oncoming", st.s_out + 60.0, y, 13.9)])
        dec = decide(st, route, cars, ego_s, 0.0, L, 13.89, CFG, lanes=lanes, half_width=HW)
        assert dec.wait is waits, y
        # without the lane map every car on the street counts
        assert decide(st, route, cars, ego_s, 0.0, L, 13.89, CFG).wait
    # a car in the outer lane drifting towards the inner one, within the margin of the pass's depth, counts
    cars = ShapeSet.from_shapes([car("drifting", st.s_out + 60.0, 2.1 + HW + 0.5 * CFG.lane_margin_m, 13.9)])
    assert decide(st, route, cars, ego_s, 0.0, L, 13.89, CFG, lanes=lanes, half_width=HW).wait
    # a pass that takes the body into the outer oncoming lane too waits for a car there
    deep_route = swerve_route(y_pass=4.0)
    st = stretches(deep_route, lanes, HW, 0.0, 200.0, 12.0)[0]
    cars = ShapeSet.from_shapes([car("outer", st.s_out + 60.0, 4.8, 13.9)])
    assert decide(st, deep_route, cars, st.s_in - 5.0, 0.0, L, 13.89, CFG, lanes=lanes, half_width=HW).wait


def test_the_pass_is_timed_slow_beside_a_van_and_at_speed_beside_parked_cars():
    """A 2.1 m van 0.32 m left of the lane's centre leaves a car centred in the free width 0.8 m either
    side: the pass is timed at ``pass_narrow_mps`` beside it, braking for it; a parked car at the kerb
    leaves 1.4 m: at ``pass_speed_mps``. Only the first of a row's narrow parts is slow."""
    lanes, route = street_lanes(), swerve_route()
    st = stretches(route, lanes, HW, 0.0, 200.0, 12.0)[0]
    van = ShapeSet.from_shapes([Rect(st.s_in + 8.0, -1.28, 0.0, 6.0, 2.1, 0.0, 0.0, id="van", kind="vehicle")])
    parked = ShapeSet.from_shapes([Rect(st.s_in + 8.0, -2.25, 0.0, 4.5, 1.8, 0.0, 0.0, id="p", kind="vehicle")])
    at = np.array([st.s_in + 8.0])
    assert 0.5 * (free_width(route, lanes, van, at)[0] - 2 * HW) == pytest.approx(0.815, abs=0.1)
    assert 0.5 * (free_width(route, lanes, parked, at)[0] - 2 * HW) == pytest.approx(1.375, abs=0.1)
    (a, b), = narrow_parts(route, lanes, van, st, L, 2 * HW, CFG.pass_narrow_m)
    assert a == pytest.approx(st.s_in + 5.0, abs=0.6) and b == pytest.approx(st.s_in + 11.0, abs=0.6)
    assert narrow_parts(route, lanes, parked, st, L, 2 * HW, CFG.pass_narrow_m) == []
    # from a stand 5 m before the stretch: the pass speed in the open, down to 2 m/s beside the van, braking at
    # pass_accel_mps2
    ego_s = st.s_in - 5.0
    s = np.arange(ego_s, st.s_out + 0.5 * L, 0.5)
    v = pass_speeds(s, st, 0.0, 13.89, CFG, [(a, b)])
    assert CFG.pass_narrow_mps == 2.0 and v[(s >= a) & (s <= b)] == pytest.approx(2.0)
    assert CFG.pass_speed_mps == 8.0 and v[s > b + 0.5] == pytest.approx(8.0)
    k = np.searchsorted(s, a - 4.0)
    assert v[k] == pytest.approx(math.sqrt(2.0 ** 2 + 2 * CFG.pass_accel_mps2 * (a - s[k])), abs=1e-6)
    slow = decide(st, route, ShapeSet.empty(), ego_s, 0.0, L, 13.89, CFG, narrow=[(a, b)])
    fast = decide(st, route, ShapeSet.empty(), ego_s, 0.0, L, 13.89, CFG)
    assert slow.t_clear == pytest.approx(time_to_cover(v, 0.5, 0.0, CFG.pass_accel_mps2))
    # 6.5 m at 2 m/s instead of at 8 m/s, the braking before and the acceleration after: about 3 s longer
    assert 2.0 < slow.t_clear - fast.t_clear < 4.5
    # a row: narrow parts 4 m apart are one row, timed slow beside its first car only
    row = ShapeSet.from_shapes([Rect(st.s_in + 8.0 + 10.0 * i, -1.28, 0.0, 6.0, 2.1, 0.0, 0.0, id=f"v{i}",
                                     kind="vehicle") for i in range(3)])
    assert len(narrow_parts(route, lanes, row, st, L, 2 * HW, CFG.pass_narrow_m)) == 1


def test_a_hole_in_the_lane_map_along_the_divide_is_road():
    """On a curve the lane map leaves cells along the divide that neither lane's polygon covers (field 75030:
    0.2-0.3 m at a few lane positions); the free width across the route is the road's all the same, so a
    parked car at the kerb is no narrow part (cut at the hole the free width read one lane's width, 3.0 m, and
    the pass was timed at ``pass_narrow_mps`` there). A median 1 m wide is no hole: the free width stops at it."""
    route = swerve_route()
    st = stretches(route, street_lanes(), HW, 0.0, 200.0, 12.0)[0]
    spec = GridSpec.covering(-1.0, -4.0, 201.0, 4.0, 0.25)

    def split(gap: float) -> LaneMap:   # the two lanes, ``gap`` [m] apart at the divide
        w = LANE_W - 0.5 * gap
        return LaneMap.from_lanes([([(0.0, -0.5 * (gap + w)), (200.0, -0.5 * (gap + w))], w, True),
                                   ([(200.0, 0.5 * (gap + w)), (0.0, 0.5 * (gap + w))], w, False)], spec)
    seam, median = split(0.3), split(1.0)
    mid = np.array([0.0, 0.0])
    assert not np.isfinite(seam.cells_at(mid[None])[0][0]) and not np.isfinite(median.cells_at(mid[None])[0][0])
    parked = ShapeSet.from_shapes([Rect(st.s_in + 8.0, -2.25, 0.0, 4.5, 1.8, 0.0, 0.0, id="p", kind="vehicle")])
    at = np.array([st.s_in + 8.0])
    # from the parked car's side (1.35 m right of the divide) to the far edge of the oncoming lane
    assert free_width(route, seam, parked, at)[0] == pytest.approx(1.35 + 0.15 + (LANE_W - 0.15), abs=0.15)
    assert narrow_parts(route, seam, parked, st, L, 2 * HW, CFG.pass_narrow_m) == []
    assert free_width(route, median, parked, at)[0] == pytest.approx(LANE_W - 0.5, abs=0.15)


def test_an_oncoming_car_beyond_the_routes_end_counts():
    """The route ends at the goal; an oncoming car beyond it, on the road that goes on, is measured along
    the line of the route's last tangent: 150 m past the pass's end (50 m beyond the route's end) it
    makes the ego wait, as it would 50 m before the end (measured from the route's last point alone it
    lay 50 m off the street and did not count). One beside the line but off the road does not count."""
    lanes, route = street_lanes(), swerve_route()
    st = stretches(route, lanes, HW, 0.0, 200.0, 12.0)[0]
    ego_s = st.s_in - 5.0
    assert st.s_out + 150.0 > route.length_m + 45.0
    beyond = decide(st, route, ShapeSet.from_shapes([car("beyond", st.s_out + 150.0, 1.6, 13.9)]), ego_s, 0.0, L,
                    13.89, CFG)
    assert beyond.wait and beyond.blocker == "beyond"
    # its time: (150 m less the half car, the exit buffer and its way to a stop) at 13.9 m/s, less its half length
    room = CFG.exit_buffer_m + 13.9 ** 2 / (2.0 * CFG.oncoming_decel_mps2)
    r = float(ShapeSet.from_shapes([car("x", 0.0, 0.0, 0.0)]).radius[0])
    assert beyond.t_blocker == pytest.approx((150.0 - 0.5 * L - r - room) / 13.9, abs=0.1)
    aside = decide(st, route, ShapeSet.from_shapes([car("aside", st.s_out + 150.0, 40.0, 13.9)]), ego_s, 0.0, L,
                   13.89, CFG)
    assert not aside.wait
    # beyond the street's end the oncoming lane comes in alone (an approach, no lane of the ego's way beside it):
    # the lane test that leaves out a car in an outer oncoming lane does not leave it out
    spec = GridSpec.covering(-1.0, -4.0, 301.0, 4.0, 0.25)
    approach = LaneMap.from_lanes([([(0.0, -1.6), (200.0, -1.6)], LANE_W, True),
                                   ([(300.0, 1.6), (0.0, 1.6)], LANE_W, False)], spec)
    seen = decide(st, route, ShapeSet.from_shapes([car("beyond", st.s_out + 150.0, 1.6, 13.9)]), ego_s, 0.0, L,
                  13.89, CFG, lanes=approach, half_width=HW)
    assert seen.wait and seen.blocker == "beyond"



def test_the_swing_out_behind_a_parked_row_is_timed_slow_from_a_stand():
    """From its wait the local planner swings out behind a parked row at the kerb at about 2 m/s until it is
    lined up beside the first car (field 89014: 7.5 m in 4 s): the keeper times the 15 m before the row's
    first obstacle and 1 m past it at ``pass_narrow_mps`` from the usual wait (its centre SWING_RUN_M
    before the swing-out's end), from farther back at the speed that takes the same time over the longer
    run (a car already faster at its own speed, up to the pass speed), then accelerates to the pass speed;
    the parked row itself is not narrow."""
    lanes, route = street_lanes(), swerve_route(y_pass=0.8)   # beside the row 2.15 m off the car (centre to side)
    st = stretches(route, lanes, HW, 0.0, 200.0, 12.0)[0]
    first = st.s_in + 8.0
    parked = ShapeSet.from_shapes([Rect(first + 2.25, -2.25, 0.0, 4.5, 1.8, 0.0, 0.0, id="p", kind="vehicle")])
    keeper = GapKeeper(CFG)
    swing = keeper.swing_out(route, parked, st, st.s_in - 5.0, HW)
    assert swing is not None and swing[1] == pytest.approx(first + 1.0, abs=0.3)
    assert swing[0] == pytest.approx(swing[1] - 16.0)
    assert keeper.swing_out(route, parked, st, first + 0.5, HW) is None          # past it: lined up beside it
    ego_s = swing[1] - SWING_RUN_M   # the usual wait
    s = np.arange(ego_s, st.s_out + 0.5 * L, 0.5)
    v = pass_speeds(s, st, 0.0, 13.89, CFG, (), swing)
    assert v[s <= swing[1]] == pytest.approx(2.0)
    assert v[s > swing[1] + 12.0] == pytest.approx(CFG.pass_speed_mps)
    assert pass_speeds(s, st, 4.0, 13.89, CFG, (), swing)[s <= swing[1]] == pytest.approx(4.0)
    slow = decide(st, route, ShapeSet.empty(), ego_s, 0.0, L, 13.89, CFG, swing=swing)
    fast = decide(st, route, ShapeSet.empty(), ego_s, 0.0, L, 13.89, CFG)
    # the 10 m to the car's side at 2 m/s (5 s) instead of accelerating to 8 m/s (2.8 s), and slower up to speed after
    assert 2.0 < slow.t_clear - fast.t_clear < 4.0
    # from 14 m back (a car waiting farther back, as on the curved streets): the swing-out at 2.8 m/s, in 5 s too
    # (only for a car wholly in its own lane, ``run_up``: one turned out after an abort creeps on, timed at 2 m/s)
    back = swing[1] - 14.0
    s = np.arange(back, st.s_out + 0.5 * L, 0.5)
    assert pass_speeds(s, st, 0.0, 13.89, CFG, (), swing, run_up=True)[s <= swing[1]] == pytest.approx(2.0 * 14.0 / SWING_RUN_M)
    assert pass_speeds(s, st, 0.0, 13.89, CFG, (), swing)[s <= swing[1]] == pytest.approx(2.0)
    # from farther back than the swing-out's start, its run in it: 16 m, at most 3.2 m/s
    s = np.arange(swing[0] - 20.0, st.s_out + 0.5 * L, 0.5)
    v = pass_speeds(s, st, 0.0, 13.89, CFG, (), swing, run_up=True)
    assert v[(s >= swing[0]) & (s <= swing[1])] == pytest.approx(2.0 * 16.0 / SWING_RUN_M)
    assert pass_speeds(np.arange(ego_s, st.s_out, 0.5), st, 0.0, 13.89, CFG, (), swing, run_up=True)[0] == 2.0
    far = decide(st, route, ShapeSet.empty(), back, 0.0, L, 13.89, CFG, swing=swing, run_up=True)
    assert far.t_clear < slow.t_clear + 4.0 / 6.0 + 1.0   # about the 4 m more at the pass speed, not at 2 m/s
    assert far.t_clear > decide(st, route, ShapeSet.empty(), back, 0.0, L, 13.89, CFG).t_clear + 1.0
    assert decide(st, route, ShapeSet.empty(), back, 0.0, L, 13.89, CFG, swing=swing).t_clear > far.t_clear + 1.5
    # the keeper lets a car standing there in its own lane run up, and times it so
    keeper = GapKeeper(CFG)
    keeper.hold(route, lanes, ShapeSet.empty(), back, 0.0, L, HW, 13.89, pose=(back, -1.6, 0.0), static=parked)
    assert keeper.decision is not None and keeper.decision.t_clear < far.t_clear + 0.5
    assert keeper.decision.t_clear < decide(st, route, ShapeSet.empty(), back, 0.0, L, 13.89, CFG, swing=swing).t_clear - 1.0



def test_stretches_are_read_on_a_fixed_grid_whatever_the_window_start():
    """The route ahead is sampled at fixed arc lengths: read from windows starting 0.1-0.4 m apart (the ego
    moves on between steps) the same stretches come out, to the sample (read from the window's start, the
    sample phase moved with the ego and a borderline merge flipped: a 22 m pass read 125 m 2 s later)."""
    lanes, route = street_lanes(), swerve_route()
    ref = stretches(route, lanes, HW, 10.0, 200.0, 12.0)
    for s0 in (10.1, 10.25, 10.4):
        assert stretches(route, lanes, HW, s0, 200.0, 12.0) == ref
    assert all(abs(v / 0.5 - round(v / 0.5)) < 1e-9 for st in ref for v in (st.s_in, st.s_out))


def test_beyond_sight_an_unseen_car_is_assumed():
    route = swerve_route()
    st = stretches(route, street_lanes(), HW, 0.0, 200.0, 12.0)[0]
    ego_s = st.s_in - 5.0
    assert not decide(st, route, ShapeSet.empty(), ego_s, 0.0, L, 13.89, CFG, sight_m=250.0).wait
    short = decide(st, route, ShapeSet.empty(), ego_s, 0.0, L, 13.89, CFG, sight_m=80.0)
    assert short.wait and short.blocker == "unseen"


def test_a_car_on_a_curve_is_measured_along_the_road():
    """On an arc of radius 60 m, an oncoming car 70 m round the bend is 70 m away along the road; on a
    straight line from its heading it would drift off the ego's street and not count at all."""
    R, s = 60.0, np.arange(0.0, 150.0, 0.5)
    centre = np.column_stack([R * np.sin(s / R), R - R * np.cos(s / R)])   # the route, bending left
    route = Route(centre, np.zeros((0, 2)), 150.0, "test")
    s_car = 100.0
    xy = np.array([[R * np.sin(s_car / R) - 3.2 * np.sin(s_car / R), R - (R - 3.2) * np.cos(s_car / R)]])
    yaw = np.array([s_car / R + math.pi])      # driving back along the arc
    sk, dk, ck = along_route(route, xy, yaw, 0.0, 150.0)
    assert sk[0] == pytest.approx(s_car, abs=0.6) and dk[0] == pytest.approx(3.2, abs=0.05) and ck[0] < -0.99


def test_the_keeper_holds_before_the_stretch_then_lets_go_for_good():
    lanes, route = street_lanes(), swerve_route()
    st = stretches(route, lanes, HW - 0.3, 0.0, 200.0, 12.0)[0]
    keeper = GapKeeper(CFG)
    oncoming = ShapeSet.from_shapes([car("onc", st.s_out + 40.0, 1.6, 13.9)])
    line = keeper.hold(route, lanes, oncoming, st.s_in - 20.0, 5.0, L, HW, 13.89)
    assert line is not None and line.kind == "virtual" and line.id == "gap:onc"
    # where the route starts to leave its lane's centre (a side within 0.6 m of the centre line: y = -1.5,
    # x = 50.4), less HOLD_BACK_M
    assert line.cx == pytest.approx(50.0 + 10.0 * 0.1 / 2.8 - HOLD_BACK_M, abs=0.6)
    assert keeper.speed_cap(st.s_in - 20.0, L) < math.sqrt(2.0 * CFG.wait_decel_mps2 * 20.0)
    # the way clear: no hold, and once too close to stop gently the ego is committed to the pass
    assert keeper.hold(route, lanes, ShapeSet.empty(), st.s_in - 20.0, 5.0, L, HW, 13.89) is None
    assert keeper.hold(route, lanes, ShapeSet.empty(), st.s_in - 3.0, 5.0, L, HW, 13.89) is None
    assert keeper.hold(route, lanes, oncoming, st.s_in - 2.5, 5.0, L, HW, 13.89) is None
    assert keeper.passing(st.s_in + 1.0, L)
    # a stretch with nothing beside it (a route drifting along the centre line) is no pass; one beside a
    # parked car is
    parked = ShapeSet.from_shapes([Rect(75.0, -1.6, 0.0, L, 1.8, id="parked", kind="vehicle")])
    far = ShapeSet.from_shapes([Rect(150.0, -1.6, 0.0, L, 1.8, id="far", kind="vehicle")])
    assert GapKeeper(CFG).hold(route, lanes, oncoming, st.s_in - 20.0, 5.0, L, HW, 13.89, static=far) is None
    assert GapKeeper(CFG).hold(route, lanes, oncoming, st.s_in - 20.0, 5.0, L, HW, 13.89, static=parked) is not None
    # without a lane map (free space, the paper's fields) there is nothing to keep; off, nothing
    assert GapKeeper(CFG).hold(route, None, oncoming, st.s_in - 20.0, 5.0, L, HW, 13.89) is None
    assert GapKeeper(TrafficConfig(gap_acceptance=False)).hold(route, lanes, oncoming, st.s_in - 20.0, 5.0, L, HW,
                                                               13.89) is None


def test_two_passes_without_room_to_stand_between_them_are_one():
    """Between two passes the car must be able to stand wholly in its own lane (its length, HOLD_BACK_M and
    STAND_MARGIN_M with both sides off the centre line), or it would wait with its nose over the line."""
    lanes = street_lanes()
    # back in lane (y = -1.6) for 20 m between the two swerves: room to stand, two passes
    roomy = Route(np.vstack([swerve_route(40, 50).waypoints[:150], swerve_route(100, 110).waypoints[150:]]),
                  np.zeros((0, 2)), 200.0, "test")
    kw = dict(merge_gap_m=5.0, stand_m=L + HOLD_BACK_M + STAND_MARGIN_M, centre_half_width=HW + STAND_SIDE_M)
    assert len(stretches(roomy, lanes, HW - 0.3, 0.0, 200.0, **kw)) == 2
    # between the swerves the route only comes back to y = -0.8 (a side 0.1 m over the line): one pass
    x = np.arange(0.0, 200.0, 0.5)
    y = np.where((x > 40) & (x < 110), np.where((x > 62) & (x < 88), -0.8, 1.2), -1.6)
    shallow = Route(np.column_stack([x, np.convolve(y, np.ones(9) / 9, mode="same")]), np.zeros((0, 2)), 200.0, "t")
    assert len(stretches(shallow, lanes, HW - 0.3, 0.0, 190.0, merge_gap_m=5.0)) == 2
    assert len(stretches(shallow, lanes, HW - 0.3, 0.0, 190.0, **kw)) == 1


def test_a_car_back_from_a_pass_with_its_side_over_the_line_straightens_before_the_next_wait():
    """Coming out of one pass with a side still over the centre line, the ego held for the next pass is not
    stopped at the usual wait line (it would stand there turned, in the oncoming lane, and hold the oncoming
    car) nor committed to the next pass: the line stands STRAIGHTEN_GAP_M before the blockage, the car is
    slowed for it, aims at its own lane and waits there."""
    lanes, route = street_lanes(), swerve_route(100, 130)
    parked = ShapeSet.from_shapes([Rect(115.0, -1.6, 0.0, L, 1.8, id="parked", kind="vehicle")])
    oncoming = ShapeSet.from_shapes([car("onc", 180.0, 1.6, 13.9)])
    keeper = GapKeeper(CFG)
    s_ego, v = 70.0, 12.0                       # 20 m before the pass's wait point, at 12 m/s
    usual = GapKeeper(CFG).hold(route, lanes, oncoming, s_ego, v, L, HW, 13.89, pose=(s_ego, -1.6, 0.0),
                                static=parked)
    assert usual is not None
    line = keeper.hold(route, lanes, oncoming, s_ego, v, L, HW, 13.89, pose=(s_ego, -0.4, 0.0), static=parked)
    assert keeper.decision is not None and keeper.decision.wait and line is not None
    # the parked car's rear at x = 112.75, the line's middle STRAIGHTEN_GAP_M and half its depth before it
    assert line.cx == pytest.approx(112.75 - STRAIGHTEN_GAP_M - 0.5 * HOLD_DEPTH_M, abs=0.3) and line.cx > usual.cx
    # slowed to stop before that line at wait_decel_mps2 (a metre short of it)
    d = line.cx - (s_ego + 0.5 * L) - 0.5 * HOLD_DEPTH_M - 1.0
    assert keeper.speed_cap(s_ego, L) == pytest.approx(math.sqrt(2.0 * CFG.wait_decel_mps2 * d), abs=0.2)
    # a rear corner still over (turned back towards its lane) keeps that line
    pose = (s_ego + 5.0, -1.0, -0.2)
    line = keeper.hold(route, lanes, oncoming, s_ego + 5.0, 8.0, L, HW, 13.89, pose=pose, static=parked)
    assert line is not None and line.cx == pytest.approx(112.75 - STRAIGHTEN_GAP_M - 0.5 * HOLD_DEPTH_M, abs=0.3)
    # wholly back in its lane it keeps that line (it waits there, straight)
    s1 = s_ego + 10.0
    again = keeper.hold(route, lanes, oncoming, s1, 6.0, L, HW, 13.89, pose=(s1, -1.6, 0.0), static=parked)
    assert again is not None and again.cx == pytest.approx(line.cx)
    # too fast to stop before that line at wait_decel_mps2: with a rear corner over (centre and front in its
    # lane) it is in the pass; with its side well over it gets no line (it would stand in the oncoming lane)
    # but stays held, its speed capped for the wait point
    late = GapKeeper(CFG)
    s2, v2 = 85.0, 13.0                         # before the stretch, 28 m to a stop at wait_decel_mps2
    pose = (s2, -1.0, -0.2)
    assert late.hold(route, lanes, oncoming, s2, v2, L, HW, 13.89, pose=pose, static=parked) is None
    assert late.wait_reason() == ""
    over = GapKeeper(CFG)
    assert over.hold(route, lanes, oncoming, s2, v2, L, HW, 13.89, pose=(s2, -0.4, 0.0), static=parked) is None
    assert over.wait_reason() == "gap:onc" and over.speed_cap(s2, L) < v2


def test_a_car_pulling_out_into_a_gap_is_not_stopped_halfway_when_a_car_appears():
    """Let into a pass, the ego pulling out (its front over the centre line, its centre not yet) is committed:
    a car appearing then would otherwise flip the gap to a wait and stand the ego across the line."""
    lanes, route = street_lanes(), swerve_route()
    parked = ShapeSet.from_shapes([Rect(75.0, -1.6, 0.0, L, 1.8, id="parked", kind="vehicle")])
    keeper = GapKeeper(CFG)
    st = stretches(route, lanes, HW - 0.3, 0.0, 200.0, 12.0)[0]
    s0 = st.s_in - 12.0
    assert keeper.hold(route, lanes, ShapeSet.empty(), s0, 1.0, L, HW, 13.89, pose=(s0, -1.6, 0.0),
                       static=parked) is None
    assert keeper.decision is not None and not keeper.decision.wait          # the gap is there: go
    near = ShapeSet.from_shapes([car("onc", st.s_out + 15.0, 1.6, 13.9)])    # now a car comes
    s1 = st.s_in - 8.0                                                       # turned out 0.35 rad at y = -1.0
    pose = (s1, -1.0, 0.35)
    assert keeper.hold(route, lanes, near, s1, 1.5, L, HW, 13.89, pose=pose, static=parked) is None
    assert keeper.decision is None and keeper.wait_reason() == ""
    # the same car seen by a keeper that had not let it go holds it (it stands in its lane)
    fresh = GapKeeper(CFG)
    assert fresh.hold(route, lanes, near, s0, 1.0, L, HW, 13.89, pose=(s0, -1.6, 0.0), static=parked) is not None


def test_a_gap_wait_is_progress_until_its_limit():
    cfg = Config().with_overrides({"traffic.gap_acceptance": True, "traffic.gap_wait_max_s": 2.0,
                                   "run.stuck_time_s": 1.0})
    area = DrivableArea.from_lanes([([(0.0, 0.0), (100.0, 0.0)], 6.0)])

    def snap(t: float) -> Snapshot:
        return Snapshot(t, EgoState(10.0, 0.0, 0.0), ShapeSet.empty(), ShapeSet.empty(), area, (90.0, 0.0))

    term = Termination.of(cfg, snap(0.0))
    reasons = [term.after_step(snap(0.1 * k), (), wait="gap:onc") for k in range(1, 25)]
    assert reasons[:20] == [""] * 20 and reasons[20] == GAP_WAIT     # 2.0 s of waits, then the end
    term = Termination.of(cfg, snap(0.0))
    assert [term.after_step(snap(0.1 * k), ()) for k in range(1, 12)][-1] == "stuck"   # without: stuck after 1 s


@pytest.mark.sumo
def test_sumo_waits_behind_parked_cars_for_the_oncoming_car_then_passes(tmp_path):
    """The ego meets an oncoming car at a row of parked cars: it holds back with its whole body in its own
    lane while the car passes, then passes in the gap behind it and reaches the goal (no contact). Without
    gap acceptance it squeezes past the oncoming car (measured: 2.3 m between the two centres)."""
    from sumo_acodwa.sim.cosim import RunOptions, run_scenario

    out = tmp_path / "street"
    res = run_scenario(RunOptions(DATA / "street.sumocfg", out, plot=False),
                       Config().with_overrides({"traffic.gap_acceptance": True}))
    assert res.summary["end_reason"] == "goal" and not res.summary["collision"]
    with open(out / "steps.csv", newline="") as fh:
        steps = list(csv.DictReader(fh))
    waits = [r for r in steps if r["wait"]]
    assert waits and {r["wait"] for r in waits} == {"gap:onc.0"}
    assert 5.0 <= 0.1 * len(waits) <= 20.0            # measured 10.3 s: until onc.0 has gone by
    for r in waits:
        x, y, yaw = float(r["x_m"]), float(r["y_m"]), float(r["yaw_rad"])
        assert x < 70.5 - 0.5 * L                      # behind the first parked car
        corners_y = y + np.array([1, 1, -1, -1]) * 0.5 * L * math.sin(yaw) + np.array([1, -1, 1, -1]) * HW * math.cos(yaw)
        assert corners_y.max() <= 0.0                  # the whole body in the own lane (the centre line at y = 0)
    # it slows towards the wait point as to a stop line (measured: 6.0 m/s down to 0.54 m/s when onc.0 went by)
    assert min(float(r["speed_mps"]) for r in waits) < 1.0
    moved_after = [r for r in steps if float(r["time_s"]) > float(waits[-1]["time_s"]) and float(r["y_m"]) > 0.0]
    assert moved_after                                  # the pass through the oncoming lane came after the wait
    # the outputs say where it drove: never over the oncoming lane while it waited, over it in the pass,
    # on SUMO's lanes throughout, and the summary adds the time and distance up
    assert all(r["in_oncoming"] == "0" and r["wrong_way"] == "0" for r in waits)
    over = [r for r in steps if r["in_oncoming"] == "1"]
    assert over and all(float(r["time_s"]) > float(waits[-1]["time_s"]) for r in over)
    assert res.summary["in_oncoming_s"] == pytest.approx(0.1 * len(over))
    assert 0.0 < res.summary["wrong_way_m"] < 80.0
    assert res.summary["gap_wait_s"] == pytest.approx(0.1 * len(waits))
    lanes = [r["lane"] for r in steps]
    assert set(lanes) - {""} <= {"east_0", "west_0"} and lanes.count("east_0") > 0.6 * len(lanes)
    # SUMO maps the ego onto the oncoming lane where its centre is over it: the pass, our lane map agrees
    west = [r for r in steps if r["lane"] == "west_0"]
    assert west and sum(r["in_oncoming"] == "1" for r in west) >= 0.95 * len(west)


def test_the_defaults_keep_to_the_own_lane_and_free_lanes_turns_both_off():
    """By default the gap keeper is on and the route keeps the body out of the oncoming lane except beside a
    blockage; examples/free_lanes.toml is a config `run --config` reads that turns both off."""
    from sumo_acodwa.config import load_config

    cfg = load_config(Path(__file__).resolve().parents[1] / "examples" / "free_lanes.toml")
    assert not cfg.traffic.gap_acceptance and cfg.planner.lane_body_cost == 0.0
    assert Config().traffic.gap_acceptance and Config().planner.lane_body_cost == 2.0


def test_a_car_held_far_before_the_line_aims_along_its_route_not_at_the_line():
    """Held for a pass 40 m on, the car aims at its route's own look-ahead point: aimed at the line, it cut
    the route's lane change round cones in its lane and met the cones' taper head on (field 79005); within
    the look-ahead of the line it aims at the line. (The route leaves its lane 22 m before the parked car, so the
    keeper's default line would stand ``traffic.wait_back_max_m`` before the car, the car aimed along its own lane:
    tests/test_wait_near.py; here the line at the route's pull-out.)"""
    from sumo_acodwa.planning.clearance_field import ClearanceField
    lanes, route = street_lanes(), swerve_route()
    area = DrivableArea.from_lanes([([(0.0, -1.6), (200.0, -1.6)], LANE_W), ([(200.0, 1.6), (0.0, 1.6)], LANE_W)])
    field = ClearanceField.build(area, ShapeSet.empty(), 0.1, 3.2)
    st = stretches(route, lanes, HW - 0.3, 0.0, 200.0, 12.0)[0]
    oncoming = ShapeSet.from_shapes([car("onc", st.s_out + 40.0, 1.6, 13.9)])
    keeper = GapKeeper(TrafficConfig(gap_acceptance=True, wait_back_max_m=0.0))
    s_ego = st.s_in - 40.0
    ego = EgoState(s_ego, -1.6, 0.0, 5.0, 0.0)
    parked = ShapeSet.from_shapes([Rect(75.0, -1.6, 0.0, L, 1.8, id="parked", kind="vehicle")])
    snap = Snapshot(0.0, ego, parked, oncoming, area, (190.0, -1.6), lanes=lanes)
    ahead = route.point_at(s_ego + 10.0)
    _, target = keeper.step(snap, route, s_ego, ahead, field, 0.5)
    assert keeper.decision is not None and keeper.decision.wait
    assert keeper.hold_s() - 1.0 > s_ego + 10.0            # the line lies beyond the look-ahead point
    assert target == pytest.approx(ahead)
    # the look-ahead point beyond the line: the line's point instead
    line_s = keeper.hold_s()
    _, target = keeper.step(snap, route, s_ego, route.point_at(line_s + 5.0), field, 0.5)
    assert keeper.decision.wait and keeper.hold_s() == pytest.approx(line_s)
    assert target == pytest.approx(route.point_at(line_s - 1.0))
