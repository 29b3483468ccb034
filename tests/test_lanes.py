"""Lanes and directions in the route cost (planning/lanes.py, RouteGrid's lane term, the Hybrid A*'s, sim/scene.lane_map).

Plain-data roads (no SUMO) for the planners: a two-way road with a car in the ego's lane, a divided
road, two parallel streets. One SUMO run on tests/data/lanes/twoway (README there) for the closed loop.
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np
import pytest

from sumo_acodwa.config import Config
from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.errors import InputError
from sumo_acodwa.geometry import Rect, ShapeSet
from sumo_acodwa.planning.astar import astar
from sumo_acodwa.planning.clearance_field import ClearanceField
from sumo_acodwa.planning.controller import Controller
from sumo_acodwa.planning.lanes import LaneMap, lane_cost, wrong_way_length_m
from sumo_acodwa.planning.route_grid import MOVE_LEN, MOVES, RouteGrid
from sumo_acodwa.planning.world import EgoState, Snapshot

ASTAR = Config().with_overrides({"planner.global_planner": "astar"})
LANE_W = 3.5
CAR_L = 4.5
DATA = Path(__file__).resolve().parent / "data" / "lanes"


def two_way(length: float = 80.0) -> list:
    """Eastbound lane (the ego's route) at y = -1.75, westbound at y = +1.75."""
    return [([(0.0, -1.75), (length, -1.75)], LANE_W, True), ([(length, 1.75), (0.0, 1.75)], LANE_W, False)]


def area_of(lanes: list, polygons=()) -> DrivableArea:
    return DrivableArea.from_lanes([(p, w) for p, w, _ in lanes], polygons)


def plan(area, static, start, goal, lanes: LaneMap | None, cfg: Config = ASTAR):
    """The controller's first plan: (grid route, drivable route)."""
    snap = Snapshot(0.0, EgoState(*start), static, ShapeSet.empty(), area, goal, lanes=lanes)
    ctrl = Controller(cfg, np.random.default_rng(0))
    ctrl.prepare(snap)
    assert ctrl.server.grid_route is not None and ctrl.route is not None and ctrl.route.poses is not None
    return ctrl.server.grid_route, ctrl.route


def polyline_poses(points: np.ndarray, spacing_m: float = 0.1) -> np.ndarray:
    """Poses (x, y, heading) every ``spacing_m`` along a polyline, heading of each segment."""
    out = []
    for a, b in zip(points[:-1], points[1:]):
        n = max(2, int(np.hypot(*(b - a)) / spacing_m))
        t = np.linspace(0.0, 1.0, n, endpoint=False)[:, None]
        out.append(np.column_stack([a + (b - a) * t, np.full(n, math.atan2(b[1] - a[1], b[0] - a[0]))]))
    return np.vstack(out + [np.r_[points[-1], out[-1][-1, 2]][None]])


def path_length(poses: np.ndarray) -> float:
    return float(np.sum(np.hypot(*np.diff(poses[:, :2], axis=0).T)))


# -- the lane map ------------------------------------------------------------------------------------
def test_lane_map_directions_route_flags_and_cost():
    lanes = two_way(40.0)
    lm = LaneMap.covering(lanes, (-5.0, -4.0, 45.0, 4.0), 0.25)
    d, r = lm.cells_at(np.array([[10.0, -1.75], [10.0, 1.75], [-2.0, 0.0], [10.0, -3.4], [10.0, 3.6]]))
    assert d[0] == pytest.approx(0.0) and d[1] == pytest.approx(math.pi)
    assert np.isnan(d[2:]).tolist() == [True, False, True]   # before the lanes, on one, beside them
    assert r.tolist()[:3] == [True, False, False]
    # the raster's lane cells are the lanes' area (to a cell at the border)
    assert lm.lane.sum() * 0.25 ** 2 == pytest.approx(2 * 40.0 * LANE_W, rel=0.03)
    h = np.array([0.0, math.pi, math.pi / 2, math.radians(100.0), math.radians(110.0)])
    own = lane_cost(np.zeros(5), np.ones(5, bool), h, 2.0, 0.3)
    assert own.tolist() == [0.0, 2.0, 0.0, 0.0, 2.0]          # against: cos < -0.3 (more than ~107 deg off)
    other = lane_cost(np.zeros(5), np.zeros(5, bool), h, 2.0, 0.3)
    assert other == pytest.approx(own + 0.3)                   # off the route's edges
    assert lane_cost(np.full(5, np.nan), np.zeros(5, bool), h, 2.0, 0.3).tolist() == [0.0] * 5   # junction
    with pytest.raises(InputError):
        LaneMap.covering([([(0, 0), (1, 0)], -1.0, True)], (0, 0, 1, 1), 0.5)


def test_without_a_lane_map_move_costs_are_the_plain_grids():
    area = area_of(two_way(30.0))
    static = ShapeSet.from_shapes([Rect(15.0, -1.75, 0.0, CAR_L, 1.8)])
    field = ClearanceField.build(area, static, 0.1, 2.5)
    plain = RouteGrid.from_field(field, 0.5, 1.1, 1.7, 3.0)
    mc = plain.move_costs()
    # the formula as it was: move length times 1 + the mean of the two cells' costs
    ny, nx = plain.blocked.shape
    ok = plain.neighbour_table()
    c = np.pad(plain.cost, 1)
    for k, (dr, dc) in enumerate(MOVES):
        ref = MOVE_LEN[k] * (1.0 + 0.5 * (plain.cost + c[1 + dr:1 + dr + ny, 1 + dc:1 + dc + nx]))
        assert np.array_equal(mc[..., k], np.where(ok[..., k], ref, np.inf))
    assert plain.lane_costs() is None
    lm = LaneMap.covering(two_way(30.0), area.bounds(), 0.25)
    zero = RouteGrid.from_field(field, 0.5, 1.1, 1.7, 3.0, lm, 0.0, 0.0)
    assert np.array_equal(zero.move_costs(), mc)              # zero weights: the same costs
    laned = RouteGrid.from_field(field, 0.5, 1.1, 1.7, 3.0, lm, 2.0, 0.3)
    lmc = laned.move_costs()
    assert np.array_equal(np.isinf(lmc), np.isinf(mc)) and (lmc[np.isfinite(mc)] >= mc[np.isfinite(mc)]).all()
    # path_cost agrees with the move costs: A*'s cost of its path is path_cost of it
    ends = laned.spec.to_cell(np.array([[2.0, -1.75], [28.0, -1.75]]))
    path, cost = astar(laned, tuple(ends[0]), tuple(ends[1]))
    assert laned.path_cost(path) == pytest.approx(cost, rel=1e-12)
    assert cost > plain.path_cost(path) + 2.0 * CAR_L / 0.5   # it pays the lane term beside the car
    assert plain.path_cost(path) == pytest.approx(float(sum(
        mc[a[0], a[1], int(np.flatnonzero((MOVES == b - a).all(axis=1))[0])] for a, b in zip(path[:-1], path[1:]))))


# -- two-way road, car in the ego's lane ----------------------------------------------------------------
def test_two_way_road_passes_a_car_on_the_oncoming_lane_only_beside_it():
    lanes = two_way(80.0)
    area = area_of(lanes)
    lm = LaneMap.covering(lanes, area.bounds(), 0.25)
    car = ShapeSet.from_shapes([Rect(40.0, -1.75, 0.0, CAR_L, 1.8, id="parked")])
    grid_route, route = plan(area, car, (5.0, -1.75, 0.0), (75.0, -1.75), lm)
    wrong_grid = wrong_way_length_m(lm, polyline_poses(grid_route.waypoints))
    wrong = wrong_way_length_m(lm, route.poses)
    assert wrong_grid <= CAR_L + 4.0            # measured 7.6 m: the car plus the inflation at both ends
    assert wrong <= CAR_L + 6.0                 # measured 9.2 m: the car plus room to swing out and back
    assert wrong >= CAR_L                       # it does pass (on the oncoming lane: nowhere else to go)
    assert wrong <= 0.2 * path_length(route.poses)
    p = route.poses
    beside = p[(p[:, 0] > 38.0) & (p[:, 0] < 42.0)]
    assert (beside[:, 1] > 0.2).all()           # beside the car: on the oncoming lane
    assert (p[p[:, 0] > 40.0 + CAR_L / 2 + 8.0, 1] < 0.0).all()   # back in its own lane within 8 m
    assert (p[p[:, 0] < 40.0 - CAR_L / 2 - 6.0, 1] < 0.0).all()   # and in it until 6 m before
    # without the lane map the route cuts across the oncoming lane: far longer on it
    _, free_route = plan(area, car, (5.0, -1.75, 0.0), (75.0, -1.75), None)
    assert wrong_way_length_m(lm, free_route.poses) > 2.0 * wrong


def bend_road() -> list:
    """A two-way road turning left (radius 25 m at the centre line): the ego's lane (the route's) on the
    outside of the bend, the oncoming lane on the inside -- where the shortest way cuts the corner."""
    a = np.linspace(-math.pi / 2, 0.0, 19)
    centre = np.vstack([[(0.0, 0.0)], np.column_stack([20 + 25 * np.cos(a), 25 + 25 * np.sin(a)]), [(45.0, 60.0)]])
    t = np.gradient(centre, axis=0)
    t /= np.hypot(*t.T)[:, None]
    right = np.column_stack([t[:, 1], -t[:, 0]])
    return [(centre + 1.75 * right, LANE_W, True), ((centre - 1.75 * right)[::-1], LANE_W, False)]



def test_the_body_over_the_lane_edge_pays_its_share_of_the_width():
    """A 1.8 m car (half width 0.9 m) heading east beside the oncoming lane: nothing with its centre at
    the lane centre or 0.9 m inside the centre line, a quarter of the wrong-way cost 0.45 m inside it,
    half with the centre on it."""
    lm = LaneMap.covering(two_way(40.0), (-5.0, -4.0, 45.0, 4.0), 0.05)
    y = np.array([-1.75, -0.9, -0.45, -0.025])           # the eastbound lane; its line to the oncoming one at y = 0
    xy = np.stack([np.full(4, 10.0), y], -1)
    assert lm.slack_at(xy) == pytest.approx([1.75, 0.9, 0.45, 0.025], abs=0.03)
    body = lm.cost_at(xy, 0.0, 2.0, 0.0, half_width=0.9, body_cost=2.0)
    assert body == pytest.approx([0.0, 0.0, 0.5, 0.97], abs=0.04)
    assert lm.cost_at(xy, 0.0, 2.0, 0.0).tolist() == [0.0] * 4    # the centre alone: all in the lane
    # the other way the centre is in a lane against it: the full cost, plus the body's share
    assert lm.cost_at(xy, math.pi, 2.0, 0.0, half_width=0.9, body_cost=2.0) == pytest.approx(2.0 + body, abs=1e-9)
    # over a lane of the same direction (two eastbound lanes: a lane change) or the road's edge: nothing
    one_way = LaneMap.covering([([(0.0, -1.75), (40.0, -1.75)], LANE_W, True),
                                ([(0.0, 1.75), (40.0, 1.75)], LANE_W, True)], (-5.0, -4.0, 45.0, 4.0), 0.05)
    assert one_way.cost_at(xy, 0.0, 2.0, 0.0, half_width=0.9, body_cost=2.0).tolist() == [0.0] * 4
    edge = np.array([[10.0, -3.3]])                         # 0.2 m inside the road's edge
    assert one_way.cost_at(edge, 0.0, 2.0, 0.0, half_width=0.9, body_cost=2.0).tolist() == [0.0]


def test_a_route_started_on_the_lane_line_returns_into_its_lane():
    """The ego starts with its centre 0.3 m inside the line to the oncoming lane: with
    ``planner.lane_body_cost`` the drivable route pulls the whole car into its own lane (centre at
    least 0.9 m inside the line) within 30 m (the default, 2.0). Without it (0: the whole lane costs
    alike) it drifts along the line (measured: up to 0.63 m from it, half the car over it)."""
    lanes = two_way(120.0)
    area = area_of(lanes)
    lm = LaneMap.covering(lanes, area.bounds(), 0.25)

    def highest(cfg: Config) -> float:
        _, route = plan(area, ShapeSet.empty(), (5.0, -0.3, 0.0), (115.0, -1.75), lm, cfg)
        p = route.poses[:, :2]
        return float(p[(p[:, 0] > 35.0) & (p[:, 0] < 105.0), 1].max())

    assert highest(ASTAR.with_overrides({"planner.lane_body_cost": 2.0})) <= -0.85
    assert highest(ASTAR.with_overrides({"planner.lane_body_cost": 0.0})) > -0.85


def test_without_an_obstacle_the_route_never_uses_the_oncoming_lane():
    lanes = bend_road()
    area = area_of(lanes)
    lm = LaneMap.covering(lanes, area.bounds(), 0.25)
    start, goal = (5.0, -1.75, 0.0), (46.75, 55.0)
    grid_route, route = plan(area, ShapeSet.empty(), start, goal, lm)
    assert wrong_way_length_m(lm, polyline_poses(grid_route.waypoints)) == 0.0
    # measured 0.07 m: one 0.4 m step whose centre reads a lane-boundary cell of the 0.25 m raster
    assert wrong_way_length_m(lm, route.poses) <= 0.5
    # without the lane map both cut the bend across the oncoming lane (measured 55 m and 29 m)
    free_grid, free_route = plan(area, ShapeSet.empty(), start, goal, None)
    assert wrong_way_length_m(lm, polyline_poses(free_grid.waypoints)) > 20.0
    assert wrong_way_length_m(lm, free_route.poses) > 10.0


# -- divided road ---------------------------------------------------------------------------------
def test_divided_road_never_routes_onto_the_opposite_carriageway():
    """Two one-lane carriageways with a 2 m median, joined by junctions at both ends. The goal lies on
    the opposite carriageway's side of the east junction: straight along that carriageway is shortest."""
    lanes = [([(0.0, -2.75), (80.0, -2.75)], LANE_W, True), ([(80.0, 2.75), (0.0, 2.75)], LANE_W, False)]
    junctions = [[(-25.0, -4.5), (0.0, -4.5), (0.0, 4.5), (-25.0, 4.5)],
                 [(80.0, -4.5), (105.0, -4.5), (105.0, 4.5), (80.0, 4.5)]]
    area = area_of(lanes, junctions)
    assert not area.contains(np.array([[40.0, 0.0]]))[0]       # the median is not drivable
    lm = LaneMap.covering(lanes, area.bounds(), 0.25)
    start, goal = (-15.0, -0.5, 0.0), (97.0, 2.75)
    grid_route, route = plan(area, ShapeSet.empty(), start, goal, lm)
    for poses in (polyline_poses(grid_route.waypoints), route.poses):
        on_road = poses[(poses[:, 0] > 0.5) & (poses[:, 0] < 79.5)]
        assert len(on_road) and (on_road[:, 1] < -1.0).all()    # own carriageway all the way
        assert wrong_way_length_m(lm, poses) == 0.0
    # without the lane map the shortest way is the opposite carriageway
    free_grid, _ = plan(area, ShapeSet.empty(), start, goal, None)
    pts = polyline_poses(free_grid.waypoints)
    assert (pts[(pts[:, 0] > 10.0) & (pts[:, 0] < 70.0), 1] > 1.0).all()


# -- route edges over a parallel street ------------------------------------------------------------------
@pytest.mark.parametrize("route_side", [-1, 1])
def test_route_keeps_to_the_route_edges_over_an_equally_short_parallel_street(route_side):
    """Two one-way eastbound streets at y = -6 and y = +6 between two junctions; the ego's route
    edges are one of them: start and goal lie on the junctions' middle line (mirror-symmetric)."""
    lanes = [([(0.0, 6.0 * s), (60.0, 6.0 * s)], LANE_W, s == route_side) for s in (-1, 1)]
    junctions = [[(-25.0, -8.0), (0.0, -8.0), (0.0, 8.0), (-25.0, 8.0)],
                 [(60.0, -8.0), (85.0, -8.0), (85.0, 8.0), (60.0, 8.0)]]
    area = area_of(lanes, junctions)
    lm = LaneMap.covering(lanes, area.bounds(), 0.25)
    grid_route, route = plan(area, ShapeSet.empty(), (-18.0, 0.0, 0.0), (78.0, 0.0), lm)
    for poses in (polyline_poses(grid_route.waypoints), route.poses):
        street = poses[(poses[:, 0] > 1.0) & (poses[:, 0] < 59.0)]
        assert len(street) and (np.sign(street[:, 1]) == route_side).all()


# -- SUMO: a stopped car in the ego's lane on a two-way street -----------------------------------------
@pytest.mark.sumo
def test_sumo_two_way_street_passes_the_stopped_car_briefly_on_the_oncoming_lane(tmp_path):
    from sumo_acodwa.sim.cosim import RunOptions, run_scenario
    from sumo_acodwa.sim.scene import lane_map, read_net

    out = tmp_path / "twoway"
    res = run_scenario(RunOptions(DATA / "twoway.sumocfg", out, plot=False), ASTAR)
    s = res.summary
    assert s["end_reason"] == "goal" and not s["collision"]
    with open(out / "steps.csv", newline="") as fh:
        steps = list(csv.DictReader(fh))
    poses = np.array([[float(r["x_m"]), float(r["y_m"]), float(r["yaw_rad"])] for r in steps])
    lm = lane_map(read_net(DATA / "twoway.net.xml"), ["AB"], (0.0, -4.0, 200.0, 4.0))
    assert lm.cells_at(np.array([[50.0, 1.75]]))[0][0] == pytest.approx(math.pi)   # BA runs west
    wrong = wrong_way_length_m(lm, poses)
    # measured 28.4 m with the lane map (55.3 m without): 4.5 m of car, the rest swinging out and back in
    # at 13.9 m/s behind a look-ahead point 20 m ahead
    assert CAR_L < wrong < 35.0
    parked_x = 100.0 - CAR_L / 2                               # the stopped car's centre (front at 100 m)
    assert (poses[np.abs(poses[:, 0] - parked_x) > 25.0, 1] < 0.0).all()   # own lane away from it


def test_an_emergency_stop_prefers_to_end_with_the_body_in_the_own_lane():
    """Braking with nothing in the way, a car whose left side is over the oncoming lane steers its
    stopping arc back into its own lane (a car stopped over the centre line blocks the traffic it is to
    let by); without lanes it brakes along its current (straight) arc."""
    from sumo_acodwa.planning import dwa, safety
    from sumo_acodwa.planning.clearance_field import ClearanceField
    from sumo_acodwa.planning.world import EgoState, Snapshot
    cfg = Config()
    lanes = two_way(80.0)
    area = area_of(lanes)
    lm = LaneMap.covering(lanes, area.bounds(), 0.25)
    field = ClearanceField.build(area, ShapeSet.empty(), 0.1, 3.2)
    ego = EgoState(20.0, -0.2, 0.0, 10.0, 0.0)            # the left side 0.7 m over the centre line
    ev = dwa.evaluate(ego, field, ShapeSet.empty(), np.zeros((0, 3)), (40.0, -0.2), 0.1, cfg.vehicle, cfg.dwa,
                      1.0, 3.0)
    for with_lanes in (False, True):
        snap = Snapshot(0.0, ego, ShapeSet.empty(), ShapeSet.empty(), area, (70.0, -1.75),
                        lanes=lm if with_lanes else None)
        v, w = safety.emergency(ev, snap, ShapeSet.empty(), np.zeros((0, 3)), cfg.vehicle, field, cfg.dwa)
        assert v < ego.v
        if not with_lanes:
            assert w == pytest.approx(0.0)
            continue
        assert w < -0.05                                   # to the right, towards its own lane
        # braking on that curvature to a stop leaves no side over the oncoming lane
        stop = dwa.braking_rollouts(ego.x, ego.y, ego.yaw, ego.v, np.array([w / v if v else 0.0]),
                                    np.linspace(0.0, 3.0, 31), cfg.vehicle)[0, -1]
        assert not lm.sides_opposed(stop[None, :2], stop[2], 0.9).any()


def test_directions_are_read_in_one_compiled_pass_with_the_values_of_the_cells():
    """``LaneMap.directions_at`` (the compiled read ``sides_opposed`` uses) gives ``cells_at``'s direction bit
    for bit, on a tiled map and its dense copy, at points on the lanes, beside them, off the grid and on the
    cells' borders; and ``sides_opposed`` stays the test of each side against the lane read there."""
    lanes = two_way(40.0) + [([(20.0, -8.0), (20.0, 8.0)], LANE_W, False)]   # a crossing street
    tiled = LaneMap.covering(lanes, (-5.0, -9.0, 45.0, 9.0), 0.1)
    assert tiled.tiles is not None
    dense = LaneMap(tiled.spec, *tiled.dense())
    assert dense.tiles is None
    rng = np.random.default_rng(3)
    pts = np.column_stack([rng.uniform(-8.0, 48.0, 20000), rng.uniform(-12.0, 12.0, 20000)])
    pts[:2000] = np.round(pts[:2000], 1)           # on the cells' borders
    pts[2000:2010] = [[np.nan, 0.0], [-5.0, -9.0], [45.0, 9.0], [-5.0 - 1e-12, 0.0], [1e9, 0.0],
                      [-1e9, 0.0], [0.0, np.inf], [10.0, -1.75], [20.0, 0.0], [44.9999, 8.9999]]
    for lm in (tiled, dense):
        with np.errstate(invalid="ignore"):          # numpy's cast of the NaN and infinite points' cells
            d_ref, _ = lm.cells_at(pts)
        d = lm.directions_at(pts.reshape(100, 200, 2))
        assert d.shape == (100, 200)
        assert np.array_equal(d.reshape(-1), d_ref, equal_nan=True)
        assert np.isfinite(d_ref).sum() > 3000 and np.isnan(d_ref).sum() > 3000
    h = rng.uniform(-math.pi, math.pi, len(pts))
    n = np.column_stack([-np.sin(h), np.cos(h)]) * 0.9
    ref = np.zeros(len(pts), bool)
    for side in (pts + n, pts - n):
        with np.errstate(invalid="ignore"):
            d_side, _ = tiled.cells_at(side)
            ref |= np.isfinite(d_side) & (np.cos(h - d_side) < -0.3)
    assert np.array_equal(tiled.sides_opposed(pts, h, 0.9), ref) and 1000 < ref.sum() < len(pts) - 1000
