"""Hybrid A* (planning/hybrid_astar.py) and the passage classifier, on constructed fields."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sumo_acodwa.config import Config, HybridConfig
from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.errors import NoPathError
from sumo_acodwa.geometry import Rect, ShapeSet
from sumo_acodwa.kinematic import random_field
from sumo_acodwa.planning.analytic import advance, shortest_curve
from sumo_acodwa.planning.clearance_field import ClearanceField
from sumo_acodwa.planning.hybrid_astar import hybrid_astar, turning_radius
from sumo_acodwa.planning.passage import classify_passage

CFG = Config()
VEH = CFG.vehicle
L, W = 4.5, 1.8


def wall_field(gap: float, yc: float = 1.3):
    """A 60 x 12 m road with a 1 m thick wall across it at x = 30, one gap of ``gap`` m centred at ``yc``."""
    area = DrivableArea.box(0, -6, 60, 6)
    lo, hi = yc - gap / 2, yc + gap / 2
    walls = ShapeSet.from_shapes([Rect(30, (-6 + lo) / 2 - 1, 0, 1.0, lo + 6 + 2),
                                  Rect(30, (hi + 6) / 2 + 1, 0, 1.0, 6 - hi + 2)])
    return area, walls


def build(area, static, cap=3.0):
    return ClearanceField.build(area, static, 0.1, cap)


def exact_clearance(path, static, area):
    """Independent check: SAT overlap and exact distance to every obstacle at every pose, and the
    footprint's corners on the drivable area."""
    d = static.rect_distance(path.poses, L, W).min(axis=1)
    over = static.rect_overlaps(path.poses, L, W).any(axis=1)
    c, s = np.cos(path.poses[:, 2]), np.sin(path.poses[:, 2])
    corners = np.concatenate([np.stack([path.poses[:, 0] + c * a - s * b, path.poses[:, 1] + s * a + c * b], -1)
                              for a in (L / 2, -L / 2) for b in (W / 2, -W / 2)])
    return d, over, area.contains(corners)


def curvature(poses):
    """|heading change| / chord between consecutive poses [1/m]."""
    ds = np.hypot(*np.diff(poses[:, :2], axis=0).T)
    dth = np.abs((np.diff(poses[:, 2]) + np.pi) % (2 * np.pi) - np.pi)
    ok = ds > 1e-9
    return dth[ok] / ds[ok]


def test_turning_radius_default_is_a_passenger_cars():
    assert VEH.max_steer_rad == 0.5
    assert turning_radius(VEH) == pytest.approx(2.7 / math.tan(0.5)) and 4.9 < turning_radius(VEH) < 5.0


def test_analytic_curves_end_in_the_goal_and_reverse_is_never_longer():
    rng = np.random.default_rng(1)
    for _ in range(200):
        gx, gy = rng.uniform(-20, 20, 2)
        gth = rng.uniform(-np.pi, np.pi)
        for rev in (False, True):
            ok, types, lens = shortest_curve(1.0, 2.0, 0.3, gx, gy, gth, 4.94, rev)
            assert ok
            if not rev:
                assert (lens >= -1e-12).all()
                dub = np.abs(lens).sum()
            x, y, th = 1.0, 2.0, 0.3
            for k, ln in zip(types, lens):
                x, y, th = advance(x, y, th, int(k), float(ln), 4.94)
            assert (x, y) == pytest.approx((gx, gy), abs=1e-5)
            assert (th - gth + np.pi) % (2 * np.pi) - np.pi == pytest.approx(0.0, abs=1e-5)
        assert np.abs(lens).sum() <= dub + 1e-9


@pytest.mark.parametrize("seed", [0, 3])
def test_paths_keep_the_margin_by_exact_geometry_and_the_turning_radius(seed):
    f = random_field(seed, 14, CFG)
    field = build(f.area, f.static)
    for margin in (0.2, 0.4):
        p = hybrid_astar(field, f.start, f.goal, L, W, VEH, CFG.hybrid, f.static, margin_m=margin)
        d, over, on_road = exact_clearance(p, f.static, f.area)
        assert not over.any() and d.min() >= margin - 1e-9
        assert on_road.all()
        assert p.min_clearance_m >= margin and p.min_clearance_m <= d.min() + 1e-9
        assert curvature(p.poses).max() <= 1.0 / turning_radius(VEH) + 1e-3
        assert np.hypot(*np.diff(p.poses[:, :2], axis=0).T).max() <= 0.5
        assert math.hypot(p.poses[-1, 0] - f.goal[0], p.poses[-1, 1] - f.goal[1]) <= 2.0
        assert tuple(p.poses[0]) == pytest.approx(f.start)
        assert (p.direction == 1).all()


@pytest.mark.parametrize("margin", [0.2, 0.4])
def test_one_gap_found_when_the_car_fits_refused_when_not(margin):
    need = W + 2 * margin
    area, walls = wall_field(need + 0.12)
    p = hybrid_astar(build(area, walls), (5, 0, 0), (55, 0), L, W, VEH, CFG.hybrid, walls, margin_m=margin)
    d, over, _ = exact_clearance(p, walls, area)
    assert not over.any() and d.min() >= margin
    crossing = np.abs(p.poses[:, 0] - 30) < 0.5
    assert crossing.any() and np.abs(p.poses[crossing, 1] - 1.3).max() < 0.06 + 1e-9   # through the gap
    area, walls = wall_field(need - 0.02)
    with pytest.raises(NoPathError, match="hybrid A"):
        hybrid_astar(build(area, walls), (5, 0, 0), (55, 0), L, W, VEH, CFG.hybrid, walls, margin_m=margin)


def test_goal_behind_in_a_narrow_dead_end_needs_reverse():
    """A 6 m wide dead end: no forward U-turn fits (2R + W > 11 m); the goal lies behind the car."""
    area = DrivableArea.box(0, -3, 30, 3)
    static = ShapeSet.empty()
    field = build(area, static)
    p = hybrid_astar(field, (22, 0, 0), (6, 0), L, W, VEH, CFG.hybrid, static, margin_m=0.2, reverse=True)
    assert (p.direction == -1).sum() > 0.8 * len(p.direction)
    assert p.min_clearance_m >= 0.2 and curvature(p.poses).max() <= 1 / turning_radius(VEH) + 1e-3
    with pytest.raises(NoPathError):
        hybrid_astar(field, (22, 0, 0), (6, 0), L, W, VEH, CFG.hybrid, static, margin_m=0.2, reverse=False)


def test_goal_heading_is_reached_exactly_by_the_analytic_curve():
    area = DrivableArea.box(0, -20, 60, 20)
    static = ShapeSet.from_shapes([Rect(25, 0, 0.3, 4.5, 1.8)])
    p = hybrid_astar(build(area, static), (5, 0, 0), (45, 8, math.pi / 2), L, W, VEH, CFG.hybrid, static)
    assert tuple(p.poses[-1]) == pytest.approx((45, 8, math.pi / 2), abs=1e-6)


def test_classify_passage_comfortable_tight_blocked():
    kinds = []
    for gap in (W + 0.8 + 0.2, W + 0.4 + 0.2, W + 0.4 - 0.05):
        area, walls = wall_field(gap)
        ps = classify_passage(area, walls, (5, 0, 0), (55, 0))
        kinds.append(ps.kind)
        if ps.path is not None:
            assert ps.path.min_clearance_m >= ps.margin_m
    assert kinds == ["comfortable", "tight", "blocked"]


def test_same_input_same_output():
    f = random_field(5, 16, CFG)
    field = build(f.area, f.static)
    a = hybrid_astar(field, f.start, f.goal, L, W, VEH, CFG.hybrid, f.static)
    b = hybrid_astar(field, f.start, f.goal, L, W, VEH, CFG.hybrid, f.static)
    assert np.array_equal(a.poses, b.poses) and a.expansions == b.expansions and a.length_m == b.length_m


def test_a_time_limit_stops_the_search_and_none_leaves_it_alone():
    """``max_time_s``: the search reads the clock every 512 expansions and gives up past the limit
    (the same field without one is solved, in more than 512 expansions)."""
    f = random_field(5, 16, CFG)
    field = build(f.area, f.static)
    free = hybrid_astar(field, f.start, f.goal, L, W, VEH, CFG.hybrid, f.static)
    assert free.expansions > 512
    with pytest.raises(NoPathError, match="expansion or time limit reached after 512 expansions"):
        hybrid_astar(field, f.start, f.goal, L, W, VEH, CFG.hybrid, f.static, max_time_s=1e-9)


def test_corridor_restricts_the_search():
    """Two gaps; a corridor along the far one makes the planner take it."""
    area = DrivableArea.box(0, -6, 60, 6)
    walls = ShapeSet.from_shapes([Rect(30, -5.0, 0, 1.0, 2.0), Rect(30, 0.0, 0, 1.0, 2.0), Rect(30, 5.0, 0, 1.0, 2.0)])
    field = build(area, walls)   # gaps at y = -2.5 and y = 2.5, 3.0 m wide
    guide = np.array([[5, 0], [20, 2.5], [40, 2.5], [55, 0]])
    p = hybrid_astar(field, (5, 0, 0), (55, 0), L, W, VEH, CFG.hybrid, walls, corridor=(guide, 2.0), guide=guide)
    assert p.poses[np.argmin(np.abs(p.poses[:, 0] - 30)), 1] == pytest.approx(2.5, abs=0.4)
    # the guide alone is a heuristic, not a bound: the path takes one of the two gaps
    p = hybrid_astar(field, (5, 0, 0), (55, 0), L, W, VEH, CFG.hybrid, walls, guide=guide)
    assert abs(abs(p.poses[np.argmin(np.abs(p.poses[:, 0] - 30)), 1]) - 2.5) < 0.4
    with pytest.raises(NoPathError):   # a corridor through the wall itself holds no path
        hybrid_astar(field, (5, 0, 0), (55, 0), L, W, VEH, CFG.hybrid, walls,
                     corridor=(np.array([[5, 0], [55, 0]]), 1.0))


def test_start_inside_the_margin_is_refused():
    area = DrivableArea.box(0, -6, 60, 6)
    static = ShapeSet.from_shapes([Rect(10, 1.2, 0, 4.5, 0.5)])
    with pytest.raises(NoPathError, match="start pose keeps less"):
        hybrid_astar(build(area, static), (10, 0, 0), (50, 0), L, W, VEH, HybridConfig(), static, margin_m=0.4)


@pytest.mark.sumo
@pytest.mark.parametrize("density,seed", [("dense", 3), ("very_dense", 1)])
def test_generated_scenario_is_comfortable_and_the_ego_departs_at_its_start(density, seed, tmp_path, capfd):
    from sumo_acodwa.scenario.files import read_scenario
    from sumo_acodwa.scenario.generate import generate_scenario
    from sumo_acodwa.sim import backend as be
    from sumo_acodwa.sim.cosim import start_pose
    from sumo_acodwa.sim.scene import Scene, drivable_area

    cfg_path = generate_scenario("corridor", density, seed, tmp_path / "g")
    scn = read_scenario(cfg_path)
    b = be.start(["-c", str(scn.cfg), *be.SUMO_DEFAULTS])
    try:
        be.step(b)                                   # the ego departs in the first step
        scene = Scene(b, "ego", drivable_area(str(scn.net)), 60.0)
        x, y, yaw = scene.ego_pose()
        start = start_pose(scn, scene)
        assert (x, y) == pytest.approx(start[:2], abs=0.1) and yaw == pytest.approx(start[2], abs=1e-3)
        scene.place(*start, 2.78)                    # what the co-simulation does next: no jump
        be.step(b)
        for _ in range(5):
            be.step(b)
        static = scene.static()
        goal = tuple(scn.ego.point_param("goal", 2))[:2]
    finally:
        b.close()
    assert "moved by TraCI" not in capfd.readouterr().err
    ps = classify_passage(scene.area, static, start, goal)   # the field as SUMO placed it
    assert ps.kind == "comfortable" and ps.path.min_clearance_m >= 0.4
    d = static.rect_distance(ps.path.poses, L, W).min()
    assert d >= 0.4


@pytest.mark.parametrize("gap_top", [-1.5, -2.6])
def test_a_planning_box_that_cuts_the_road_is_a_wall_to_the_body_not_only_the_centre(gap_top):
    """The field's box cuts a 20 m wide road at y = 0 (the road goes on beyond it, as where a run plans
    on a box around start and goal of a whole network); a block leaves a way between its top
    ``gap_top`` and the box. 1.5 m is narrower than the car: refused, not a path with the body
    beyond the box (the start-up crash of issue 27: "path keeps only -0.9 m < margin"); 2.6 m: a
    path whose every corner stays 0.2 m inside the box."""
    area = DrivableArea.box(0, -10, 60, 10)
    static = ShapeSet.from_shapes([Rect(30, (gap_top - 10) / 2, 0, 4.5, gap_top + 10)])
    f = ClearanceField.build(area, static, 0.1, 3.0, bbox=(0, -10, 60, 0))
    top = f.spec.y0 + f.spec.ny * f.spec.cell                       # the field's upper border [m]
    # the road-edge part falls to 0 at the box as at a road edge, 1-Lipschitz in y
    e = f.dense("edge")[:, 300]
    assert e[-1] == 0.0 and np.all(np.abs(np.diff(e)) <= f.spec.cell + 1e-9)
    if gap_top == -1.5:
        with pytest.raises(NoPathError, match="search space exhausted"):
            hybrid_astar(f, (5, -1.5, 0.0), (55, -1.5), L, W, VEH, CFG.hybrid, obstacles=static, margin_m=0.2)
        return
    p = hybrid_astar(f, (5, -1.3, 0.0), (55, -1.3), L, W, VEH, CFG.hybrid, obstacles=static, margin_m=0.2)
    d, over, on_road = exact_clearance(p, static, area)
    assert d.min() >= 0.2 - 1e-6 and not over.any() and on_road.all()
    c, s = np.cos(p.poses[:, 2]), np.sin(p.poses[:, 2])
    ys = np.concatenate([p.poses[:, 1] + s * a + c * b for a in (L / 2, -L / 2) for b in (W / 2, -W / 2)])
    assert ys.max() <= top - 0.2 + 0.1 and p.min_clearance_m >= 0.2 - 0.05
