"""The emergency stop of a car turning hard: it may steer back while it brakes (planning/safety.py,
dwa.steering_stops), instead of braking along an arc that keeps turning into the oncoming lane.

The case of field 79005 (benchmarks/traffic.py): a lane change for cones at 9 m/s swung the car
towards the centre line; the window (one period's yaw acceleration either side of 0.6 rad/s) held
only arcs turning left, braking along every one of them crossed the oncoming lanes, and the
oncoming car hit the car standing there.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from sumo_acodwa.config import Config
from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.geometry import Rect, ShapeSet
from sumo_acodwa.planning import dwa, safety
from sumo_acodwa.planning.clearance_field import ClearanceField
from sumo_acodwa.planning.lanes import LaneMap
from sumo_acodwa.planning.world import EgoState, Snapshot

LANE_W = 3.2


def _street(length: float = 120.0):
    """Two lanes each way, 3.2 m wide: eastbound at y = -4.8 and -1.6, westbound at 1.6 and 4.8."""
    lanes = [([(0.0, y), (length, y)], LANE_W, True) for y in (-4.8, -1.6)]
    lanes += [([(length, y), (0.0, y)], LANE_W, False) for y in (1.6, 4.8)]
    area = DrivableArea.from_lanes([(p, w) for p, w, _ in lanes])
    return LaneMap.covering(lanes, area.bounds(), 0.25), area


def test_a_steering_stop_to_the_current_curvature_is_the_braking_arc_and_one_to_zero_straightens():
    veh = Config().vehicle
    t = np.linspace(0.1, 3.0, 30)
    x, y, yaw, v, w = 10.0, -2.0, 0.4, 8.4, 0.6
    arc = dwa.braking_rollouts(x, y, yaw, v, np.array([w / v]), t, veh)[0]
    ramp = dwa.steering_stops(x, y, yaw, v, w, np.array([w / v, 0.0]), t, veh)
    assert np.abs(ramp[0] - arc).max() < 2e-3
    # to straight: the yaw rate falls to 0 at dw_max in w / dw_max seconds, turning w^2 / (2 dw_max) more
    assert ramp[1, -1, 2] == pytest.approx(yaw + w * w / (2.0 * veh.dw_max_radps2), abs=0.01)
    stop = v / veh.brake_decel_mps2
    assert np.abs(ramp[1, t >= stop, :2] - ramp[1, -1, :2]).max() < 1e-9          # stands from the stop on


def test_a_car_turning_hard_towards_an_oncoming_car_steers_back_while_it_brakes():
    cfg = Config()
    veh = cfg.vehicle
    lm, area = _street()
    field = ClearanceField.build(area, ShapeSet.empty(), 0.1, 3.2)
    # as on field 79005: changing to the inner of its two lanes at 8.8 m/s, turned 0.3 rad towards the centre
    # line and turning on at 0.45 rad/s; an oncoming car in the inner oncoming lane at 15 m/s, 22 m ahead
    ego = EgoState(38.0, -3.2, 0.30, 8.8, 0.45)
    car = Rect(60.0, 1.6, math.pi, 4.5, 1.8, -15.0, 0.0, id="oncoming")
    moving, mdims = ShapeSet.from_rects([car]), np.array([[math.pi, 4.5, 1.8]])
    ev = dwa.evaluate(ego, field, moving, mdims, (70.0, -1.6), 0.1, veh, cfg.dwa, 1.0, 3.0, lanes=lm)
    snap = Snapshot(0.0, ego, ShapeSet.empty(), moving, area, (110.0, -1.6), lanes=lm)
    # the premise: braking along any of the window's arcs, it touches the oncoming car
    curv = np.unique(np.concatenate([[ego.w / ego.v], np.unique(ev.w) / ego.v]))
    assert curv.min() > 0.0                                    # every arc of the window turns left
    arcs = dwa.braking_rollouts(ego.x, ego.y, ego.yaw, ego.v, curv, ev.t, veh)
    assert safety._touches(arcs, ev.t, snap, moving, field).all()
    v, w = safety.emergency(ev, snap, moving, mdims, veh, field, cfg.dwa)
    assert v < ego.v
    assert w == pytest.approx(ego.w - veh.dw_max_radps2 * snap.dt)   # steering back right as fast as it can
    # the stop it steers to touches nothing, keeping 0.4 m from the oncoming car, and ends wholly in its lanes
    k = safety._steered_stop(snap, veh, ev.t, moving, field, float(curv[0]), False)
    assert k < 0.0
    stop = dwa.steering_stops(ego.x, ego.y, ego.yaw, ego.v, ego.w, np.array([k]), ev.t, veh)
    wide = Rect(car.cx, car.cy, car.yaw, car.length + 0.6, car.width + 0.6, car.vx, car.vy)
    assert not safety._touches(stop, ev.t, snap, ShapeSet.from_rects([wide]), field).any()
    assert safety._depth_over(snap, stop[:, -1])[0] == 0.0
    assert not lm.sides_opposed(stop[0, -1, :2], stop[0, -1, 2], 0.5 * ego.width)
    # without the oncoming car the window's own arcs are free, and the car brakes along the current one
    calm = Snapshot(0.0, ego, ShapeSet.empty(), ShapeSet.empty(), area, (110.0, -1.6), lanes=None)
    ev0 = dwa.evaluate(ego, field, ShapeSet.empty(), np.zeros((0, 3)), (70.0, -1.6), 0.1, veh, cfg.dwa, 1.0, 3.0)
    v0, w0 = safety.emergency(ev0, calm, ShapeSet.empty(), np.zeros((0, 3)), veh, field, cfg.dwa)
    assert w0 == pytest.approx(dwa.braking_command(ego.v, ego.w, veh, 0.1)[0] * ego.w / ego.v, abs=1e-9)


def test_the_depth_over_the_oncoming_lanes_is_read_for_the_car_s_own_direction_even_from_over_the_line():
    """A car with its centre already over the centre line (the lane under it runs against it): a stop back in
    its lanes ends 0 m deep, one in the oncoming lane as deep as its far side lies beyond the line."""
    lm, area = _street()
    for y in (-2.0, 1.0):                                   # centre in its own lane, then over the line
        snap = Snapshot(0.0, EgoState(40.0, y, 0.0, 5.0, 0.0), ShapeSet.empty(), ShapeSet.empty(), area,
                        (110.0, -1.6), lanes=lm)
        depth = safety._depth_over(snap, np.array([[46.0, -1.6, 0.0], [46.0, 1.6, 0.0]]))
        assert depth[0] == pytest.approx(0.0, abs=0.05)
        assert depth[1] == pytest.approx(1.6 + 0.9, abs=0.15)
