"""The route follower: progress, look-ahead target and the speed caps of the route ahead."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sumo_acodwa.config import Config
from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.geometry import Rect, ShapeSet
from sumo_acodwa.planning.clearance_field import ClearanceField
from sumo_acodwa.planning.follower import RouteFollower, route_follower
from sumo_acodwa.planning.route import Route
from sumo_acodwa.planning.route_grid import RouteGrid
from sumo_acodwa.planning.world import EgoState


def _route(*pts) -> Route:
    return Route(np.array(pts, float), np.zeros((0, 2), int), 0.0, "test")


def _follower(route: Route, cfg: Config | None = None) -> RouteFollower:
    fol = route_follower(cfg or Config())
    fol.follow(route)
    return fol


def test_progress_never_goes_back_and_restarts_with_a_new_route():
    fol = _follower(_route((0, 0), (100, 0)))
    s, dev = fol.project((20.0, 1.5))
    assert (s, dev) == pytest.approx((20.0, 1.5))
    fol.advance(s)
    fol.advance(fol.project((12.0, 0.0))[0])      # the car backed up: progress stays
    assert fol.s == pytest.approx(20.0)
    fol.follow(_route((20, 0), (20, 50)))
    assert fol.s == 0.0 and fol.project((21.0, 10.0)) == pytest.approx((10.0, 1.0))


def test_corner_cap_brakes_to_the_bend_speed():
    cfg = Config()
    d = cfg.follower
    veh = cfg.vehicle
    fol = _follower(_route((0, 0), (50, 0), (50, 50)), cfg)
    fol.advance(20.0)
    # a right angle at s = 50: the bend allows w_max * corner_turn_m / (pi / 2), 30 m ahead
    v_bend = veh.w_max_radps * d.corner_turn_m / (math.pi / 2)
    assert fol.corner_speed_cap(14.0, veh) == pytest.approx(math.sqrt(v_bend ** 2 + 2 * d.corner_decel_mps2 * 30.0))
    # slow enough that the bend is beyond the braking distance + 10 m: no cap
    assert fol.corner_speed_cap(5.0, veh) == math.inf
    assert _follower(_route((0, 0), (100, 0), (200, 0)), cfg).corner_speed_cap(14.0, veh) == math.inf


def test_corner_cap_holds_the_lateral_acceleration_on_gentle_bends():
    """On a bend of radius 20 m the yaw-rate limit alone allowed w_max * R = 20 m/s, 20 m/s^2
    sideways; the cap is sqrt(a_lat * R) (field 2726: a 12 m/s chicane the DWA could not follow)."""
    cfg = Config()
    d, veh = cfg.follower, cfg.vehicle
    R = 20.0
    phi = np.linspace(0.0, math.pi / 2, 80)
    bend = np.stack([R * np.sin(phi), R * (1 - np.cos(phi))], -1) + [30.0, 0.0]
    fol = _follower(Route(np.vstack([[0.0, 0.0], bend]), np.zeros((0, 2), int), 0.0, "test"), cfg)
    v_lat = math.sqrt(d.corner_lateral_accel_mps2 * R)
    assert v_lat < veh.w_max_radps * R
    # at the bend's start (s = 30, 10 m ahead of the car) the cap is the braking curve down to v_lat
    fol.advance(20.0)
    assert fol.corner_speed_cap(14.0, veh) == pytest.approx(math.sqrt(v_lat ** 2 + 2 * d.corner_decel_mps2 * 10.0),
                                                            rel=0.03)
    off = Config().with_overrides({"follower.corner_lateral_accel_mps2": 0.0})
    fol_off = _follower(fol.route, off)
    fol_off.advance(20.0)
    assert fol_off.corner_speed_cap(14.0, veh) > 17.0


def test_goal_cap_and_its_switch():
    cfg = Config()
    fol = _follower(_route((0, 0), (100, 0)), cfg)
    ego = EgoState(60.0, 0.0, 0.0, 10.0)
    dg = 40.0 - cfg.planner.goal_tolerance_m
    assert fol.goal_speed_cap(ego, (100.0, 0.0)) == pytest.approx(math.sqrt(2 * cfg.follower.approach_decel_mps2 * dg) + 1)
    off = Config().with_overrides({"follower.approach_decel_mps2": 0.0})
    assert _follower(_route((0, 0), (100, 0)), off).goal_speed_cap(ego, (100.0, 0.0)) == math.inf


def _gate_field():
    """A 60 m road 12 m wide with a 2.6 m gate at x = 30 (0.4 m either side of a 1.8 m car)."""
    area = DrivableArea.box(0, -6, 60, 6)
    static = ShapeSet.from_shapes([Rect(30, 3.65, 0, 1.0, 4.7), Rect(30, -3.65, 0, 1.0, 4.7)])
    return ClearanceField.build(area, static, 0.1, 3.2)


def test_passage_cap_reaches_creep_speed_in_the_gate():
    cfg = Config()
    f, d, veh = cfg.follower, cfg.dwa, cfg.vehicle
    field = _gate_field()
    fol = _follower(_route((0, 0), (60, 0)), cfg)
    fol.advance(30.0)                      # in the gate: 0.4 m either side < dist_threshold_m
    assert fol.passage_speed_cap(10.0, veh, field) == pytest.approx(d.creep_speed_mps)
    fol = _follower(_route((0, 0), (60, 0)), cfg)
    fol.advance(10.0)
    cap = fol.passage_speed_cap(10.0, veh, field)
    # the route point has less than 0.5 m to spare from x = 29.5 - 0.52 (1.4 m from the gate's
    # corner), but the passage across the route is narrow only in the gate itself: from x = 29.5,
    # 19.5 m ahead
    assert cap == pytest.approx(math.sqrt(d.creep_speed_mps ** 2 + 2 * f.passage_decel_mps2 * 19.5))
    assert fol.passage_speed_cap(d.creep_speed_mps, veh, field) == math.inf   # already creeping
    # the combined cap is the least of the three
    ego = EgoState(10.0, 0.0, 0.0, 10.0)
    assert fol.speed_cap(ego, (60.0, 0.0), veh, field) == pytest.approx(
        min(cap, fol.corner_speed_cap(10.0, veh), fol.goal_speed_cap(ego, (60.0, 0.0))))


def test_passage_width_and_no_cap_beside_a_single_obstacle():
    from sumo_acodwa.planning.follower import passage_width
    cfg = Config()
    veh = cfg.vehicle
    field = _gate_field()
    width = passage_width(_route((0, 0), (60, 0)), np.array([10.0, 30.0]), field, 3.0)
    assert width[0] == pytest.approx(6.0)             # open road: searched 3 m either side
    assert width[1] == pytest.approx(2.6, abs=0.21)   # the gate's 2.6 m, on a 0.1 m lattice
    # a route passing 0.3 m beside one block, the road open on its other side: not a passage
    one = ClearanceField.build(DrivableArea.box(0, -6, 60, 6), ShapeSet.from_shapes([Rect(30, 2.2, 0, 1.0, 2.6)]),
                               0.1, 3.2)
    fol = _follower(_route((0, 0), (60, 0)), cfg)
    fol.advance(20.0)
    assert float(one.lookup(np.array([[30.0, 0.0]]))[0]) - 0.5 * veh.width_m < cfg.dwa.dist_threshold_m
    assert fol.passage_speed_cap(10.0, veh, one) == math.inf


def test_target_is_the_look_ahead_point_pulled_back_behind_a_wall():
    cfg = Config()
    area = DrivableArea.box(0, -10, 60, 40)
    wall = ShapeSet.from_shapes([Rect(35, 5.0, 0, 10.0, 10.0)])     # the inside of the bend, x 30..40, y 0..10
    field = ClearanceField.build(area, wall, 0.1, 3.2)
    grid = RouteGrid.from_field(field, 0.5, 0.9 + cfg.map.min_clearance_m)
    ego = EgoState(20.0, -3.0, 0.0, 10.0)
    fol = _follower(_route((0, -3), (43, -3), (43, 40)), cfg)
    fol.advance(20.0)
    la = max(cfg.follower.lookahead_min_m, 10.0 * cfg.follower.lookahead_time_s)    # 15 m: (35, -3), in sight
    assert fol.target(ego, grid, field) == pytest.approx((20.0 + la, -3.0))
    ego = EgoState(35.0, -3.0, 0.0, 10.0)
    fol.advance(35.0)                          # 15 m ahead is (43, 4): behind the wall's corner
    tx, ty = fol.target(ego, grid, field)
    assert tx == pytest.approx(43.0) and -3.0 <= ty < 4.0
    blind = Config().with_overrides({"follower.lookahead_visible": False})
    fol_b = _follower(_route((0, -3), (43, -3), (43, 40)), blind)
    fol_b.advance(35.0)
    assert fol_b.target(ego, grid, field) == pytest.approx((43.0, 4.0))
