"""The Hybrid A*'s clearance bound against exact geometry: the road-edge field's values, the bound the
search's pose test decides on and the path's final check reads (``footprint_bound`` via
``path_clearance``), on random roads with narrow off-road wedges, random obstacles and random poses.
The exact reference is the rectangle's distance to the segments of the road's boundary (numpy, below)."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import shapely
from shapely.geometry import LineString

from sumo_acodwa.config import Config
from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.geometry import Disc, Rect, ShapeSet
from sumo_acodwa.planning.clearance_field import ClearanceField
from sumo_acodwa.planning.hybrid_astar import (
    Footprint,
    exact_buckets,
    held_clearance,
    hybrid_astar,
    path_clearance,
)
from sumo_acodwa.planning.hybrid_kernels import pose_free
from sumo_acodwa.planning.lanes import LaneMap
from sumo_acodwa.planning.raster import GridSpec

L, W = 4.5, 1.8
CELL, CAP = 0.1, 3.0


def _pt_seg(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    e = b - a
    L2 = (e * e).sum(-1)
    t = np.clip(((p - a) * e).sum(-1) / np.where(L2 < 1e-18, 1.0, L2), 0.0, 1.0)
    d = p - a - t[..., None] * e
    return np.sqrt((d * d).sum(-1))


def _crosses(a0, a1, b0, b1) -> np.ndarray:
    def cr(o, p, q):
        return (p[..., 0] - o[..., 0]) * (q[..., 1] - o[..., 1]) - (p[..., 1] - o[..., 1]) * (q[..., 0] - o[..., 0])
    return (cr(b0, b1, a0) * cr(b0, b1, a1) <= 0) & (cr(a0, a1, b0) * cr(a0, a1, b1) <= 0)


def corners(pose) -> np.ndarray:
    x, y, th = pose
    c, s = math.cos(th), math.sin(th)
    body = np.array([[L / 2, W / 2], [-L / 2, W / 2], [-L / 2, -W / 2], [L / 2, -W / 2]])
    return np.stack([x + c * body[:, 0] - s * body[:, 1], y + s * body[:, 0] + c * body[:, 1]], -1)


def exact_edge_clearance(pose, seg: np.ndarray, inside) -> float:
    """The rectangle's distance to the road edge (``seg (E, 4)``, every boundary segment): the least
    segment-to-segment distance between its sides and the edge's segments, 0 where one crosses a side,
    and 0 unless its centre is on the road (``inside``): then the rectangle lies on the road."""
    if not inside(pose[:2]):
        return 0.0
    r = corners(pose)
    a0, a1 = r[:, None], np.roll(r, -1, axis=0)[:, None]
    b0, b1 = seg[None, :, :2], seg[None, :, 2:]
    d = np.minimum(np.minimum(_pt_seg(a0, b0, b1), _pt_seg(a1, b0, b1)),
                   np.minimum(_pt_seg(b0, a0, a1), _pt_seg(b1, a0, a1)))
    return float(np.where(_crosses(a0, a1, b0, b1), 0.0, d).min())


def random_road(rng) -> DrivableArea:
    """Two to four strips 3-7 m wide; strips that meet at a few degrees leave narrow off-road wedges."""
    parts = []
    base = rng.uniform(-0.3, 0.3)
    for k in range(rng.integers(2, 5)):
        ang = base + (rng.uniform(2, 12) * math.pi / 180) * rng.choice([-1, 1]) * (k > 0) + rng.uniform(-0.02, 0.02)
        x0, y0 = rng.uniform(0, 6), rng.uniform(-1.5, 1.5)
        line = LineString([(x0, y0), (x0 + 40 * math.cos(ang), y0 + 40 * math.sin(ang))])
        parts.append(line.buffer(rng.uniform(1.5, 3.5), cap_style="flat"))
    return DrivableArea(shapely.union_all(parts))


def boundary_segments(area: DrivableArea, f: ClearanceField) -> np.ndarray:
    """The road edge the field keeps: the area's boundary within the box of its inner cells (shapely)."""
    s = f.spec
    inner = shapely.box(s.x0 + s.cell, s.y0 + s.cell, s.x0 + (s.nx - 1) * s.cell, s.y0 + (s.ny - 1) * s.cell)
    geom = area.geom.intersection(inner)
    out = []
    for poly in getattr(geom, "geoms", [geom]):
        for ring in (poly.exterior, *poly.interiors):
            c = np.asarray(ring.coords)[:, :2]
            out.append(np.concatenate([c[:-1], c[1:]], axis=1))
    return np.concatenate(out)


def test_the_field_and_both_bounds_never_exceed_the_exact_distance_and_the_search_meets_its_check():
    """On 6 random roads with obstacles: every on-road cell value is at most the exact distance of its
    centre to the road edge (and is it, to 1e-9); at 1500 random poses the bound ``path_clearance``
    reads (the edge part alone and with the obstacles) is at most the exact clearance; and every pose
    ``pose_free`` accepts at a random margin reads at least that margin in ``path_clearance`` and keeps
    it exactly."""
    rng = np.random.default_rng(27)
    worst_edge, worst_bound, accepted = -1.0, -1.0, 0
    for _ in range(6):
        area = random_road(rng)
        obstacles = ShapeSet.from_shapes(
            [Rect(*rng.uniform((8, -3), (36, 3)), rng.uniform(-0.5, 0.5), 4.4, 1.8) for _ in range(2)]
            + [Disc(*rng.uniform((8, -3), (36, 3)), 0.3) for _ in range(2)])
        f = ClearanceField.build(area, obstacles, CELL, CAP)
        s = f.spec
        seg = boundary_segments(area, f)
        inner = shapely.box(s.x0 + s.cell, s.y0 + s.cell, s.x0 + (s.nx - 1) * s.cell, s.y0 + (s.ny - 1) * s.cell)
        road = area.geom.intersection(inner)
        shapely.prepare(road)

        def inside(xy, road=road):
            return bool(shapely.contains_xy(road, float(xy[0]), float(xy[1])))

        # the field's values at the on-road centres
        e = f.dense("edge")
        xs, ys = s.centres()
        rr, cc = np.nonzero(e > 0.0)
        pick = rng.choice(len(rr), 400, replace=False)
        pts = np.stack([xs[cc[pick]], ys[rr[pick]]], -1)
        exact_pt = np.minimum(_pt_seg(pts[:, None], seg[None, :, :2], seg[None, :, 2:]).min(axis=1), CAP)
        worst_edge = max(worst_edge, float((e[rr[pick], cc[pick]] - exact_pt).max()))
        # poses near the road edge and the obstacles: where the bounds decide
        poses = np.column_stack([rng.uniform(6, 34, 250), rng.uniform(-4, 6, 250), rng.uniform(-0.6, 0.6, 250)])
        g = np.concatenate([[s.x0, s.y0, s.cell, s.nx, s.ny], f.tiles_flat]).astype(float)
        flat, eflat = np.ascontiguousarray(f.dist_slots().reshape(-1)), f.edge_flat   # both in g's tile index
        ex = exact_buckets(f, obstacles)
        edge_only = ClearanceField(s, f.edge, f.edge, f.cap_m, f.edge, f.tiles)
        edge_b = path_clearance(edge_only, poses, L, W, None)
        full_b = path_clearance(f, poses, L, W, obstacles)
        obst_exact = obstacles.rect_distance(poses, L, W).min(axis=1)
        for i, pose in enumerate(poses):
            ee = exact_edge_clearance(pose, seg, inside)
            if edge_b[i] > 0.0:
                worst_bound = max(worst_bound, edge_b[i] - ee)
            if full_b[i] > 0.0:
                worst_bound = max(worst_bound, full_b[i] - min(ee, obst_exact[i]))
            margin = float(rng.uniform(0.05, 0.5))
            fp = Footprint.of(L, W, margin)
            ok, _ = pose_free(flat, g, fp.offs, fp.outer, fp.inner, fp.rho, fp.boundary, fp.boundary_thr, margin,
                              *pose, True, eflat, ex, 0.5 * L, 0.5 * W)
            if ok:
                accepted += 1
                assert full_b[i] >= margin - 1e-9, (pose, margin, full_b[i])
                assert min(ee, obst_exact[i]) >= margin - 1e-9, (pose, margin, ee, obst_exact[i])
    assert worst_edge <= 1e-9, worst_edge
    assert worst_bound <= 1e-9, worst_bound
    assert accepted >= 100          # the acceptance was tested, not only the refusals


def load_case(path: Path):
    """A Hybrid A* call captured from a run (the planning box's road, the obstacles, the lane map and the
    call's arguments) and the field built from them."""
    z = np.load(path)
    area = DrivableArea(shapely.from_wkb(z["area_wkb"].tobytes()))
    obstacles = ShapeSet(ids=tuple(z["obs_ids"]), kinds=tuple(z["obs_kinds"]), vel=z["obs_vel"], verts=z["obs_verts"],
                         part_owner=z["obs_part_owner"], part_area=z["obs_part_area"], disc_c=z["obs_disc_c"],
                         disc_r=z["obs_disc_r"], disc_owner=z["obs_disc_owner"], centre=z["obs_centre"],
                         radius=z["obs_radius"], _edge_ok=z["obs_edge_ok"])
    x0, y0, cell, nx, ny = z["lanes_spec"]
    lanes = LaneMap(GridSpec(float(x0), float(y0), float(cell), int(nx), int(ny)), z["lanes_direction"],
                    z["lanes_on_route"], z["lanes_tiles"])
    field = ClearanceField.build(area, obstacles, float(z["cell"]), float(z["cap"]), tuple(z["bbox"]))
    return z, area, obstacles, lanes, field


def test_the_recovery_search_of_the_berlin_fleet_run_finds_a_path_that_keeps_its_margin():
    """Issue 29's error, captured: ``run scenarios/real_berlin_mixed --automate commuter=0.5 --seed 29001``,
    commuter.6's recovery plan at t = 198.1 s (margin 0.150 m, reverse on, the lane map). The search's
    pose test accepted pose 3038 of its path on the axis discs' bound (0.151 m) and the final check read
    the boundary points' (0.099 m; the exact clearance there is 0.276 m): "hybrid A* path keeps only
    0.099 m < margin 0.150 m", an internal error. Both now read one bound: a path whose every pose
    keeps the margin by the check and, at the 200 poses nearest it, by exact geometry (the obstacles,
    and the road edge's segments), where the bound is never above the exact value."""
    z, area, obstacles, lanes, field = load_case(Path(__file__).parent / "data" / "hybrid_bound"
                                                 / "berlin_commuter6_recovery.npz")
    cfg = Config()
    hyb = dataclasses.replace(cfg.hybrid, clearance_reach_m=float(z["clearance_reach"]))
    L_, W_ = (float(v) for v in z["size"])
    margin = float(z["margin"])
    p = hybrid_astar(field, tuple(z["start"]), tuple(z["goal"]), L_, W_, cfg.vehicle, hyb, obstacles=obstacles,
                     margin_m=margin, reverse=bool(z["reverse"]), goal_tolerance_m=float(z["goal_tolerance"]),
                     guide=z["guide"], lanes=lanes, wrong_way_cost=float(z["wrong_way"]),
                     off_route_cost=float(z["off_route"]), lane_body_cost=float(z["lane_body"]))
    assert np.hypot(*(p.poses[-1, :2] - z["goal"])) <= float(z["goal_tolerance"]) + 1e-6
    check = path_clearance(field, p.poses, L_, W_, obstacles)
    held = held_clearance(check, hyb.sample_spacing_m)
    assert held.min() >= margin - 1e-9 and p.min_clearance_m == held.min()
    seg = boundary_segments(area, field)
    s = field.spec
    road = area.geom.intersection(shapely.box(s.x0 + s.cell, s.y0 + s.cell, s.x0 + (s.nx - 1) * s.cell,
                                              s.y0 + (s.ny - 1) * s.cell))
    shapely.prepare(road)
    near = np.argsort(check)[:200]          # the poses nearest the margin by the bound, exactly
    edge = np.array([exact_edge_clearance(p.poses[i], seg, lambda xy: shapely.contains_xy(road, *xy))
                     for i in near])
    assert edge.min() >= margin and obstacles.rect_distance(p.poses, L_, W_).min() >= margin - 1e-9
    assert (check[near] <= np.minimum(edge, obstacles.rect_distance(p.poses[near], L_, W_).min(axis=1)) + 1e-9).all()
