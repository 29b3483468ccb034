"""Kinematic Hybrid A* for the ego's rectangle (Dolgov, Thrun, Montemerlo, Diebel 2008/2010).

A* over continuous poses ``(x, y, heading)`` whose closed set is a lattice of
``xy_cell_m`` x ``xy_cell_m`` x ``heading_bins`` cells. Steps:

1. :func:`cost_to_go_grid`: the 2D obstacle-aware heuristic, a Dijkstra from the
   goal disc over a coarse grid whose cells are blocked only where no point can
   hold a disc of ``width / 2 + margin`` (a necessary condition for the centre of
   a car that keeps the margin). A start whose cell the goal never reaches is
   refused before any search (that is what makes blocked fields fast).
2. :func:`~sumo_acodwa.planning.hybrid_kernels.search` (numba): motion primitives are arcs of ``step_m`` at
   ``steer_samples`` curvatures in ``[-1/R, 1/R]``, forward and (optionally)
   reverse, ``R = wheelbase / tan(max_steer)``; the reference point is the
   rectangle's centre, tangent to its heading (the project's unicycle model).
   Every arc is checked at samples no footprint point moves more than
   ``sample_spacing_m`` between, by ``pose_free`` (the bounds are described in
   :mod:`~sumo_acodwa.planning.hybrid_kernels`). Every ``analytic_every``
   expansions (and at every one near the goal) the shortest Dubins /
   Reeds-Shepp curve to the goal (:mod:`~sumo_acodwa.planning.analytic`) is
   tried; a free one ends the search.
3. :func:`hybrid_astar` rebuilds the path at the check samples and verifies
   it (:func:`path_clearance`): exact geometry to the obstacles (``ShapeSet.rect_distance``),
   and to the road edge the bound the search's pose test decides on
   (:func:`~sumo_acodwa.planning.hybrid_kernels.footprint_bound` on the field's exact
   road-edge distances, never above the true clearance): ``min_clearance_m``.
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass
from typing import TypeAlias

import numpy as np
import numpy.typing as npt

from sumo_acodwa.config import HybridConfig, VehicleConfig
from sumo_acodwa.errors import InputError, NoPathError, SearchLimitError
from sumo_acodwa.geometry import ShapeSet
from sumo_acodwa.planning.analytic import advance
from sumo_acodwa.planning.clearance_field import ClearanceField
from sumo_acodwa.planning.footprint_clearance import footprint_points
from sumo_acodwa.planning.hybrid_kernels import (
    _coarse_any,
    _mark_disc_tiles,
    _stamp,
    dijkstra,
    hold_lipschitz,
    path_bounds,
    pose_free,
    search,
)
from sumo_acodwa.planning.lanes import WRONG_WAY_COS, LaneMap, lane_cost
from sumo_acodwa.planning.raster import TILE, TILE_SHIFT, GridSpec, TiledArray, tile_counts
from sumo_acodwa.planning.replan import HEURISTIC_CELLS, meter

log = logging.getLogger(__name__)

#: where a search may go (:func:`corridor_mask`): a mask over the field's grid (uint8 tiles or a dense bool
#: array), or (points (K, 2), max_distance_m) around a polyline; None: anywhere
Corridor: TypeAlias = "TiledArray | np.ndarray | tuple[npt.ArrayLike, float] | None"

_LOOKUP_SLACK_M = 0.2   # true clearance - lower bound, at most (two half-diagonals of 0.1 m: 0.14 m)


@dataclass(frozen=True)
class HybridPath:
    """A drivable path of the ego's centre."""

    poses: np.ndarray        # (N, 3) centre x, y [m], ENU yaw [rad], start to goal
    direction: np.ndarray    # (N,) +1 forward / -1 reverse: the motion into each pose (the first repeats the second)
    length_m: float          # driven length (reverse counted positive) [m]
    min_clearance_m: float   # exact (obstacles) / road-edge field, over every pose of ``poses``
    expansions: int
    time_s: float

    @property
    def cusps(self) -> int:
        """Changes of driving direction."""
        return int(np.count_nonzero(np.diff(self.direction) != 0))


def turning_radius(veh: VehicleConfig) -> float:
    """R = wheelbase / tan(max_steer) [m]."""
    return veh.wheelbase_m / math.tan(veh.max_steer_rad)


@dataclass(frozen=True)
class Footprint:
    """The numbers ``pose_free`` needs for a rectangle and a margin."""

    offs: np.ndarray       # (n,) axis points [m] from the centre
    outer: float           # discs of this radius at the axis points cover the rectangle [m]
    inner: float           # ... and of this radius lie inside it [m]
    rho: float             # no obstacle inside the rectangle when min d_k > rho [m]
    boundary: np.ndarray   # (F, 2) body-frame boundary points
    boundary_thr: float    # boundary points must read at least this [m]
    margin: float
    half_diag: float
    half_step: float       # half the axis points' spacing [m]
    spacing: float         # the boundary points' spacing [m]

    @staticmethod
    def of(length: float, width: float, margin: float) -> Footprint:
        n = max(1, int(math.ceil(2.0 * length / width)))
        step = length / n
        offs = -0.5 * length + step * (np.arange(n) + 0.5)
        hw = 0.5 * width
        fp, sp = footprint_points(length, width, 0.1)
        return Footprint(offs, math.hypot(0.5 * step, hw), min(hw, 0.5 * step),
                         math.hypot(0.5 * step, max(hw - margin, 0.0)), np.ascontiguousarray(fp),
                         math.sqrt(margin * margin + 0.25 * sp * sp), float(margin),
                         math.hypot(0.5 * length, hw), 0.5 * step, sp)



def _tiles_over(fine: GridSpec, tiles: np.ndarray, coarse: GridSpec) -> np.ndarray:
    """``(nty, ntx)`` bool over ``coarse``'s tile index: the coarse tiles an allocated tile (``tiles``, the
    tile index of ``fine``, same origin) overlaps."""
    ctr, ctc = tile_counts(coarse)
    keep = np.zeros((ctr, ctc), bool)
    tr, tc = np.nonzero(tiles)
    if len(tr) == 0:
        return keep
    span = TILE * fine.cell
    r0 = np.clip(np.floor(tr * span / coarse.cell).astype(np.int64), 0, coarse.ny - 1) >> TILE_SHIFT
    r1 = np.clip(np.floor(((tr + 1) * span) / coarse.cell).astype(np.int64), 0, coarse.ny - 1) >> TILE_SHIFT
    c0 = np.clip(np.floor(tc * span / coarse.cell).astype(np.int64), 0, coarse.nx - 1) >> TILE_SHIFT
    c1 = np.clip(np.floor(((tc + 1) * span) / coarse.cell).astype(np.int64), 0, coarse.nx - 1) >> TILE_SHIFT
    for i in range(int((r1 - r0).max()) + 1):
        for j in range(int((c1 - c0).max()) + 1):
            ok = (r0 + i <= r1) & (c0 + j <= c1)
            keep[(r0 + i)[ok], (c0 + j)[ok]] = True
    return keep


def cost_to_go_grid(field: ClearanceField, goal_xy: tuple[float, float], clearance_m: float, cell_m: float,
                    goal_tolerance_m: float, corridor: TiledArray | np.ndarray | None = None,
                    lane_rate: tuple | None = None) -> tuple[GridSpec, TiledArray]:
    """The 2D heuristic: Dijkstra cost-to-go [m] to the goal disc on a coarse grid, inf unreached; in
    tiles (:class:`~sumo_acodwa.planning.raster.TiledArray`, ``.dense()`` for the ``(ny, nx)`` array).

    A coarse cell is blocked only when no point of it can have clearance ``clearance_m``
    (its centre's field value plus the lookup slack and its half diagonal falls short),
    or (with a corridor mask over the fine grid) when none of its fine cells is in the corridor.
    ``lane_rate``: ``(lanes, wrong_way_cost, off_route_cost, reverse_penalty or None)``: each move
    also pays the lane term of the car driving it (:func:`lane_move_factors`).

    Only the coarse tiles that meet the field's allocated tiles (and the corridor's) are held: a coarse
    centre elsewhere reads at most 0 on the field, so it is blocked whenever ``clearance_m`` exceeds the
    slack and the half diagonal (any car); otherwise every tile is held.
    """
    f = field.spec
    spec = GridSpec.covering(f.x0, f.y0, f.x0 + f.nx * f.cell, f.y0 + f.ny * f.cell, cell_m)
    mask = None if corridor is None else corridor_mask(field, corridor)
    nty, ntx = tile_counts(spec)
    if clearance_m > _LOOKUP_SLACK_M + math.sqrt(0.5) * cell_m:
        keep = _tiles_over(f, field.tile_slots, spec)
        if mask is not None:
            keep &= _tiles_over(f, mask.tiles, spec)
    else:
        keep = np.ones((nty, ntx), bool)
    grc = spec.to_cell(np.asarray(goal_xy, float))
    goal_inside = bool(spec.inside(grc))
    if goal_inside:
        keep[grc[0] >> TILE_SHIFT, grc[1] >> TILE_SHIFT] = True
    free_t = TiledArray.of_tiles(spec, keep, bool, False)
    rows, cols, k = free_t.cells()
    xs, ys = spec.centres()
    cx, cy = xs[cols], ys[rows]
    up = field.lookup_xy(cx, cy) + _LOOKUP_SLACK_M + math.sqrt(0.5) * cell_m
    free = up >= clearance_m
    if mask is not None:
        any_in = np.zeros(free_t.flat.shape, np.uint8)
        crow = np.clip(((np.arange(f.ny) + 0.5) * f.cell // cell_m).astype(np.int64), 0, spec.ny - 1)
        ccol = np.clip(((np.arange(f.nx) + 0.5) * f.cell // cell_m).astype(np.int64), 0, spec.nx - 1)
        _coarse_any(mask.flat, mask.tiles.reshape(-1), f.nx, f.ny, crow, ccol, free_t.tiles.reshape(-1), spec.nx,
                    any_in)
        free &= any_in[k] != 0
    near = np.hypot(cx - goal_xy[0], cy - goal_xy[1]) <= max(goal_tolerance_m, 0.5 * cell_m)
    fl = free_t.flat
    fl[k] = free
    sel = near & free
    order = np.argsort(rows[sel].astype(np.int64) * spec.nx + cols[sel], kind="stable")   # row-major as before
    seeds = (rows[sel].astype(np.int64) * spec.nx + cols[sel])[order]
    h = TiledArray(spec, free_t.tiles, np.full(free_t.data.shape, np.inf))
    if len(seeds) == 0:   # the goal cell itself, so the heuristic exists
        if not goal_inside:
            return spec, h
        seeds = np.array([int(grc[0]) * spec.nx + int(grc[1])], np.int64)
        fl[free_t.index(grc[0], grc[1])] = True
    if lane_rate is None:
        rate = np.ones((9, 1))
    else:
        lanes, wrong, off, rev = lane_rate
        rate = lane_move_factors(spec, lanes, wrong, off, rev, cells=(rows, cols, k), n=fl.shape[0])
    meter()[HEURISTIC_CELLS] += fl.shape[0]   # counted before the search: the loop need not wait through it
    d = dijkstra(fl, free_t.geometry, seeds, float(cell_m), rate)
    return spec, TiledArray(spec, free_t.tiles, d.reshape(free_t.data.shape))


def lane_move_factors(spec: GridSpec, lanes: LaneMap, wrong_way_cost: float, off_route_cost: float,
                      reverse_penalty: float | None, cells: tuple | None = None, n: int | None = None) -> np.ndarray:
    """The heuristic's cost factor ``(9, ny * nx)`` of each of the 8 moves at each cell of ``spec``:
    ``1 +`` the lane term of driving forward in the move's direction, or (``reverse_penalty`` not
    None) ``reverse_penalty * (1 +`` the lane term of the car heading the other way) if less.
    ``cells``: ``(rows, cols, index)`` -- only these cells, written at ``index`` of ``(9, n)``
    (a tiled grid's layout; the other columns 1).

    On ``corridor_dense``, whose ACO route passes a block on the oncoming lane, this term is what keeps
    the search fast: without it the heuristic sends the search into every pocket of the own lane
    short of the block, with it the search expands a small fraction of those nodes.
    """
    if cells is None:
        xs, ys = spec.centres()
        gx, gy = np.meshgrid(xs, ys)
        idx = np.arange(spec.ny * spec.nx)
        n = spec.ny * spec.nx
    else:
        rows, cols, idx = cells
        xs, ys = spec.centres()
        gx, gy = xs[cols], ys[rows]
    ldir, lroute = lanes.cells_at(np.stack([gx, gy], -1))
    ldir, lroute = ldir.reshape(-1), lroute.reshape(-1)
    out = np.ones((9, int(n))) if n is not None else np.ones((9, len(idx)))
    for dr in (-1, 0, 1):
        for dc in (-1, 0, 1):
            if dr == 0 and dc == 0:
                continue
            th = math.atan2(dr, dc)
            fwd = 1.0 + lane_cost(ldir, lroute, th, wrong_way_cost, off_route_cost)
            if reverse_penalty is not None:
                back = lane_cost(ldir, lroute, th + math.pi, wrong_way_cost, off_route_cost)
                fwd = np.minimum(fwd, reverse_penalty * (1.0 + back))
            out[(dr + 1) * 3 + (dc + 1), idx] = fwd
    return out


def corridor_mask(field: ClearanceField, corridor: Corridor) -> TiledArray | None:
    """A mask (uint8, 1 inside) over the field's grid from ``corridor``: None, a ``(ny, nx)`` bool array, a
    :class:`~sumo_acodwa.planning.raster.TiledArray`, or ``(points (K, 2), max_distance_m)`` -- the cells
    whose centres lie within that distance (plus half a cell) of the centre of a cell the polyline through
    the points passes (sampled every half cell), as a Euclidean distance transform of those cells has it.

    The polyline's mask is stamped, a disc around each cell it passes, into tiles of the field's grid
    allocated only where a disc reaches: a 2 km route costs its corridor, not its bounding box."""
    if corridor is None:
        return None
    s = field.spec
    if isinstance(corridor, TiledArray):
        if corridor.spec != s:
            raise InputError(f"corridor mask of grid {corridor.spec} does not match the field's {s}")
        return corridor
    if isinstance(corridor, np.ndarray) and corridor.dtype == bool:
        if corridor.shape != s.shape:
            raise InputError(f"corridor mask of shape {corridor.shape} does not match the field's {s.shape}")
        return TiledArray.of_dense(corridor.astype(np.uint8), s)
    try:
        pts, reach = corridor
        pts = np.asarray(pts, float).reshape(-1, 2)
        reach = float(reach)
    except (TypeError, ValueError):
        raise InputError("corridor: a boolean mask over the field or (points (K, 2), max_distance_m)") from None
    pieces = [pts[:1]]
    for a, b in zip(pts[:-1], pts[1:]):
        n = max(1, int(math.ceil(np.hypot(*(b - a)) / (0.5 * s.cell))))
        pieces.append(a + (b - a) * (np.arange(1, n + 1) / n)[:, None])
    dense = np.concatenate(pieces)
    rc = s.to_cell(dense)
    rc = rc[s.inside(rc)]
    nty, ntx = tile_counts(s)
    if len(rc) == 0:
        return TiledArray.of_tiles(s, np.zeros((nty, ntx), bool), np.uint8, 0)
    seq = rc.astype(np.int64)
    seq = seq[np.concatenate([[True], np.any(seq[1:] != seq[:-1], axis=1)])]   # the cells passed, in order
    key = np.unique(seq[:, 0] * s.nx + seq[:, 1])
    sr, sc = key // s.nx, key % s.nx
    thr = reach + 0.5 * s.cell
    R = max(0, int(math.floor(thr / s.cell)) + 1)
    dr, dc = np.meshgrid(np.arange(-R, R + 1), np.arange(-R, R + 1), indexing="ij")
    disc = np.sqrt((dr * dr + dc * dc).astype(np.float64)) * s.cell <= thr   # as the EDT's distance is compared
    keep = np.zeros(nty * ntx, bool)
    _mark_disc_tiles(sr, sc, R, s.nx, s.ny, ntx, keep)
    out = TiledArray.of_tiles(s, keep.reshape(nty, ntx), np.uint8, 0)
    tiles = out.tiles.reshape(-1)
    # a cell passed next to the one before it adds only the part of its disc that one's does not hold
    # (the crescent of that step); the others their whole disc: the same union, a few times R cells each
    step = seq[1:] - seq[:-1]
    near = np.concatenate([[False], np.abs(step).max(axis=1) <= 1])
    whole = seq[~near]
    _stamp(whole[:, 0], whole[:, 1], dr[disc].astype(np.int64), dc[disc].astype(np.int64), tiles, s.nx, s.ny,
           out.flat)
    moved = seq[near]
    mv = step[near[1:]]
    pad = np.pad(disc, 1)
    for mr, mc in {(int(a), int(b)) for a, b in mv}:
        # the offsets o of the disc with o + (mr, mc) off it: not in the disc of the cell before
        fresh = disc & ~pad[1 + mr:1 + mr + disc.shape[0], 1 + mc:1 + mc + disc.shape[1]]
        at = moved[(mv[:, 0] == mr) & (mv[:, 1] == mc)]
        _stamp(np.ascontiguousarray(at[:, 0]), np.ascontiguousarray(at[:, 1]), dr[fresh].astype(np.int64),
               dc[fresh].astype(np.int64), tiles, s.nx, s.ny, out.flat)
    return out


def guide_cost_to_go(spec: GridSpec, guide: np.ndarray, rate: np.ndarray | None = None) -> np.ndarray:
    """The distance to the guide plus the guide's cost from there to its end, at every cell centre
    ``(ny, nx)`` [m], "there" being the nearest point of the guide.

    ``rate (K - 1,)``: an extra cost per metre of each guide segment (the lane term along it), so
    the along-guide part is the guide's cost, not only its length.

    The nearest point, not the cheapest: with the cheapest point over all segments the heuristic of a
    pose beside a dear stretch (the oncoming lane) is that of a later segment reached straight
    across, and the search floods the whole corridor before it accepts the stretch (on
    ``corridor_dense`` it expands tens of times the nodes the nearest point does, and its path
    pays more lane term).
    """
    xs, ys = spec.centres()
    gx, gy = np.meshgrid(xs, ys)
    return guide_cost_at(np.stack([gx.ravel(), gy.ravel()], -1), guide, rate).reshape(spec.shape)


def guide_cost_at(p: np.ndarray, guide: np.ndarray, rate: np.ndarray | None = None) -> np.ndarray:
    """:func:`guide_cost_to_go` at points ``p (N, 2)`` -> ``(N,)`` [m]."""
    g = np.asarray(guide, float).reshape(-1, 2)
    p = np.asarray(p, float).reshape(-1, 2)
    if len(g) == 1:
        return np.hypot(p[:, 0] - g[0, 0], p[:, 1] - g[0, 1])
    a, b = g[:-1], g[1:]
    seg = b - a
    L = np.hypot(seg[:, 0], seg[:, 1])
    C = L if rate is None else L * (1.0 + np.asarray(rate, float))
    rest = np.concatenate([np.cumsum(C[::-1])[::-1][1:], [0.0]])    # cost after each segment's end
    near = np.full(len(p), np.inf)
    best = np.full(len(p), np.inf)
    for i in range(len(a)):
        if L[i] < 1e-12:
            continue
        t = np.clip(((p - a[i]) @ seg[i]) / float(seg[i] @ seg[i]), 0.0, 1.0)
        q = a[i] + t[:, None] * seg[i]
        d = np.hypot(*(p - q).T)
        closer = d < near
        near = np.where(closer, d, near)
        best = np.where(closer, d + (1.0 - t) * C[i] + rest[i], best)
    return best


def _sample_path(nodes: np.ndarray, parents: np.ndarray, end: int, ctypes: np.ndarray, clens: np.ndarray,
                 analytic: bool, step: float, ds: float, R: float) -> tuple[np.ndarray, np.ndarray]:
    chain = []
    k = end
    while k >= 0:
        chain.append(k)
        k = int(parents[k])
    chain.reverse()
    poses = [tuple(nodes[chain[0], :3])]
    dirs = [1.0]
    n_sub = max(1, int(math.ceil(step / ds)))

    def add(kind: int, length: float, r: float, m: int) -> None:
        x, y, th = poses[-1]
        for i in range(1, m + 1):
            poses.append(advance(x, y, th, kind, length * i / m, r))
            dirs.append(1.0 if length >= 0 else -1.0)

    for j in chain[1:]:
        kap, d = nodes[j, 4], nodes[j, 5]
        kind = 0 if abs(kap) < 1e-12 else (1 if kap > 0 else -1)
        add(kind, d * step, R if kind == 0 else 1.0 / abs(kap), n_sub)
    if analytic:
        for kind, ln in zip(ctypes, clens):
            if ln != 0.0:
                add(int(kind), float(ln), R, max(1, int(math.ceil(abs(ln) / ds))))
    P = np.asarray(poses, float)
    D = np.asarray(dirs, float)
    if len(D) > 1:
        D[0] = D[1]
    return P, D


def path_clearance(field: ClearanceField, poses: np.ndarray, length_m: float, width_m: float,
                   obstacles: ShapeSet | None) -> np.ndarray:
    """Clearance [m] of the rectangle at each pose ``(N,)``: exact to the obstacles (``rect_distance``),
    and the road-edge field (``field.edge``, or the whole field without obstacles) by the bound the
    search's pose test decides on (:func:`~sumo_acodwa.planning.hybrid_kernels.footprint_bound`): a
    pose the search accepts reads at least its margin here. The field's cell values are never above the
    true distances (exact at the centres), so neither is this bound above the rectangle's true distance."""
    fpr = Footprint.of(length_m, width_m, 0.0)
    base = field.edge if (obstacles is not None and field.edge is not None) else field.dist_slots()
    s = field.spec
    g = np.concatenate([[s.x0, s.y0, s.cell, s.nx, s.ny], field.tiles_flat]).astype(float)
    P = np.ascontiguousarray(np.asarray(poses, float).reshape(-1, 3))
    edge = np.empty(len(P))
    path_bounds(np.ascontiguousarray(base.reshape(-1)), g, fpr.offs, fpr.outer, fpr.half_step, 0.5 * width_m,
                fpr.boundary, fpr.spacing, P, edge)
    if obstacles is None or obstacles.n == 0:
        return edge
    out = edge.copy()
    reach = math.hypot(0.5 * length_m, 0.5 * width_m) + field.cap_m
    for i0 in range(0, len(poses), 256):
        P = poses[i0:i0 + 256]
        lo, hi = P[:, :2].min(axis=0), P[:, :2].max(axis=0)
        mid = 0.5 * (lo + hi)
        near = obstacles.near(mid, reach + 0.5 * float(np.hypot(*(hi - lo))))
        if near.any():
            d = obstacles.subset(near).rect_distance(P, length_m, width_m).min(axis=1)
            out[i0:i0 + 256] = np.minimum(out[i0:i0 + 256], d)
    return out


def held_clearance(clear: np.ndarray, spacing_m: float) -> np.ndarray:
    """A lower bound on the clearance at each of a path's samples ``(N,)`` from lower bounds at them
    (``clear``, :func:`path_clearance`), no footprint point moving more than ``spacing_m`` from one
    sample to the next: the clearance is 1-Lipschitz in that move, so a sample holds at least its
    neighbour's bound less ``spacing_m`` per sample between them. That is how the search proves the
    samples of an arc it skips (:func:`~sumo_acodwa.planning.hybrid_kernels._arc_free`); the field's
    bound there can read up to a cell's diagonal less than at the sample that proved them."""
    held = np.array(clear, float)
    hold_lipschitz(held, float(spacing_m))
    return held


#: lane samples per metre of arc are one per this [m] (the lane map's cell is 0.25-0.5 m)
LANE_SAMPLE_M = 0.25


def lane_kernel_args(lanes: LaneMap | None, wrong_way_cost: float, off_route_cost: float,
                     half_width: float = 0.0, body_cost: float = 0.0) -> tuple:
    """The lane raster as ``search`` reads it: (use, direction (N,), on_route (N,), grid (5,),
    (wrong_way_cost, off_route_cost, WRONG_WAY_COS, sample spacing [m], half the car's width [m],
    body_cost), slack (N,)); a dummy when unused. ``half_width`` and ``body_cost`` > 0: the car's body
    over an oncoming lane pays (:func:`~sumo_acodwa.planning.lanes.lane_cost`)."""
    w = np.array([float(wrong_way_cost), float(off_route_cost), WRONG_WAY_COS, LANE_SAMPLE_M,
                  float(half_width) if body_cost > 0.0 else 0.0, float(body_cost)])
    if lanes is None or (wrong_way_cost <= 0.0 and off_route_cost <= 0.0):
        return (False, np.full(1, np.nan), np.zeros(1, np.uint8), np.array([0.0, 0.0, 1.0, 1.0, 1.0]), w,
                np.full(1, np.nan, np.float32))
    d, r, k, lg = lanes.flat()
    return (True, d, r, lg, w, k)


def guide_lane_rates(guide: np.ndarray, lanes: LaneMap, wrong_way_cost: float, off_route_cost: float) -> np.ndarray:
    """The mean lane term [per metre] of each segment of a guide polyline ``(K, 2)`` -> ``(K - 1,)``,
    sampled every :data:`LANE_SAMPLE_M` with the segment's heading."""
    g = np.asarray(guide, float).reshape(-1, 2)
    out = np.zeros(max(len(g) - 1, 0))
    for i, (a, b) in enumerate(zip(g[:-1], g[1:])):
        L = float(np.hypot(*(b - a)))
        if L < 1e-12:
            continue
        t = (np.arange(max(1, int(math.ceil(L / LANE_SAMPLE_M)))) + 0.5) / max(1, int(math.ceil(L / LANE_SAMPLE_M)))
        pts = a + (b - a) * t[:, None]
        out[i] = float(lanes.cost_at(pts, math.atan2(b[1] - a[1], b[0] - a[0]), wrong_way_cost,
                                     off_route_cost).mean())
    return out


def exact_buckets(field: ClearanceField, obstacles: ShapeSet | None, bucket_m: float = 2.0) -> tuple:
    """The static obstacles' convex parts and discs in a bucket grid over the field, for ``_exact_clear``.

    Returns ``(verts (P, V, 2), nverts (P,), discs (D, 3), grid (5,), bucket starts, items)``; an item
    ``>= 0`` is a part, ``< 0`` the disc ``-item - 1``.
    """
    s = field.spec
    nbx = max(1, int(math.ceil(s.nx * s.cell / bucket_m)))
    nby = max(1, int(math.ceil(s.ny * s.cell / bucket_m)))
    bg = np.array([s.x0, s.y0, bucket_m, nbx, nby], float)
    if obstacles is None or obstacles.n == 0:
        return (np.zeros((0, 3, 2)), np.zeros(0, np.int64), np.zeros((0, 3)), bg,
                np.zeros(nbx * nby + 1, np.int64), np.zeros(0, np.int64))
    verts = np.ascontiguousarray(obstacles.verts, float)
    discs = np.ascontiguousarray(np.column_stack([obstacles.disc_c, obstacles.disc_r]).reshape(-1, 3), float)
    lo = np.concatenate([verts.min(axis=1), discs[:, :2] - discs[:, 2:]]) if len(verts) else discs[:, :2] - discs[:, 2:]
    hi = np.concatenate([verts.max(axis=1), discs[:, :2] + discs[:, 2:]]) if len(verts) else discs[:, :2] + discs[:, 2:]
    ids = np.concatenate([np.arange(len(verts)), -np.arange(len(discs)) - 1]).astype(np.int64)
    c0 = np.clip(np.floor((lo[:, 0] - s.x0) / bucket_m).astype(int), 0, nbx - 1)
    c1 = np.clip(np.floor((hi[:, 0] - s.x0) / bucket_m).astype(int), 0, nbx - 1)
    r0 = np.clip(np.floor((lo[:, 1] - s.y0) / bucket_m).astype(int), 0, nby - 1)
    r1 = np.clip(np.floor((hi[:, 1] - s.y0) / bucket_m).astype(int), 0, nby - 1)
    keys, items = [], []
    for i in range(len(ids)):
        rr, cc = np.meshgrid(np.arange(r0[i], r1[i] + 1), np.arange(c0[i], c1[i] + 1), indexing="ij")
        keys.append((rr * nbx + cc).ravel())
        items.append(np.full(rr.size, ids[i]))
    k = np.concatenate(keys)
    it = np.concatenate(items)
    order = np.argsort(k, kind="stable")
    k, it = k[order], it[order]
    start = np.searchsorted(k, np.arange(nbx * nby + 1)).astype(np.int64)
    return (verts, np.full(len(verts), verts.shape[1], np.int64), discs, bg, start, it.astype(np.int64))


def hybrid_astar(field: ClearanceField, start: tuple[float, float, float],
                 goal: tuple[float, float] | tuple[float, float, float], length_m: float, width_m: float,
                 veh: VehicleConfig, cfg: HybridConfig, obstacles: ShapeSet | None = None,
                 margin_m: float | None = None, reverse: bool | None = None, goal_tolerance_m: float = 2.0,
                 corridor: Corridor = None, guide: np.ndarray | None = None, max_time_s: float | None = None,
                 lanes: LaneMap | None = None, wrong_way_cost: float = 0.0, off_route_cost: float = 0.0,
                 lane_body_cost: float = 0.0) -> HybridPath:
    """A drivable path of the rectangle ``length_m x width_m`` from ``start`` (x, y, yaw) to ``goal``.

    ``goal`` (x, y): reached when the centre is within ``goal_tolerance_m``; (x, y, yaw): the
    analytic curve ends in that pose, a primitive within the tolerance and
    ``cfg.goal_heading_tol_rad``. ``margin_m`` (default ``cfg.margin_m``): the clearance kept
    everywhere; ``reverse`` (default ``cfg.reverse``). ``corridor``: a bool mask over the
    field's grid, or ``(points (K, 2), max_distance_m)``; no pose leaves it. ``guide`` ``(K, 2)``: a
    polyline whose along-distance to its end (plus the distance to it) joins the heuristic.
    ``obstacles``: the field's static obstacles, for the exact clearance of the result.
    ``lanes``: a lane map (any grid); each arc then pays
    :func:`~sumo_acodwa.planning.lanes.lane_cost` of the car's heading (reverse arcs too) per
    metre, weighted by ``wrong_way_cost`` and ``off_route_cost`` (and ``lane_body_cost``: the body over an
    oncoming lane); None: no lane term.
    Raises :class:`~sumo_acodwa.errors.NoPathError` when the search space is exhausted, its
    :class:`~sumo_acodwa.errors.SearchLimitError` when the expansion or time limit stops it first.
    """
    t0 = time.perf_counter()
    margin = cfg.margin_m if margin_m is None else float(margin_m)
    rev = cfg.reverse if reverse is None else bool(reverse)
    limit = max_time_s if max_time_s is not None else cfg.max_time_s
    if margin < 0 or goal_tolerance_m < 0 or length_m <= 0 or width_m <= 0:
        raise InputError("hybrid_astar: margin, goal tolerance and the footprint must not be negative")
    sx, sy, syaw = (float(v) for v in start)
    has_heading = len(goal) == 3
    gx, gy = float(goal[0]), float(goal[1])
    gth = float(goal[2]) if len(goal) == 3 else 0.0
    R = turning_radius(veh)
    fpr = Footprint.of(length_m, width_m, margin)
    flat = np.ascontiguousarray(field.dist_slots().reshape(-1))   # in the tile index of g, the road edge's
    s = field.spec
    g = np.concatenate([[s.x0, s.y0, s.cell, s.nx, s.ny], field.tiles_flat]).astype(float)   # + the tile index
    # the clearance cost's reach: samples farther than this beyond the margin cost nothing
    reach = (max(cfg.clearance_reach_m, 0.0) if cfg.clearance_weight > 0.0 else 0.0) + 1e-9
    fpa = (fpr.offs, np.array([fpr.outer, fpr.inner, fpr.rho, fpr.boundary_thr, fpr.margin,
                               0.5 * length_m, 0.5 * width_m, cfg.sample_spacing_m, reach]))
    edge = field.edge if obstacles is not None else None
    use_exact = edge is not None
    eflat = np.ascontiguousarray(edge.reshape(-1)) if edge is not None else flat
    ex = exact_buckets(field, obstacles if use_exact else None)
    xb = (use_exact, eflat, ex)
    mask = corridor_mask(field, corridor)
    use_mask = mask is not None
    mk = (mask.flat, mask.geometry) if mask is not None else (np.zeros(1, np.uint8), np.zeros(6))
    ok, lb0 = pose_free(flat, g, fpr.offs, fpr.outer, fpr.inner, fpr.rho, fpr.boundary, fpr.boundary_thr,
                         margin, sx, sy, syaw, use_exact, eflat, ex, 0.5 * length_m, 0.5 * width_m)
    if not ok:
        raise NoPathError((sx, sy), (gx, gy), f"the start pose keeps less than the margin {margin:.2f} m")
    if math.hypot(gx - sx, gy - sy) <= goal_tolerance_m and (
            not has_heading or abs((syaw - gth + math.pi) % (2 * math.pi) - math.pi) <= cfg.goal_heading_tol_rad):
        here = np.array([[sx, sy, syaw]])
        mc = float(path_clearance(field, here, length_m, width_m, obstacles)[0])
        return HybridPath(here, np.ones(1), 0.0, mc, 0, time.perf_counter() - t0)
    use_lanes = lanes is not None and (wrong_way_cost > 0.0 or off_route_cost > 0.0)
    lane_rate = (lanes, wrong_way_cost, off_route_cost, cfg.reverse_penalty if rev else None) if use_lanes else None
    hspec, h = cost_to_go_grid(field, (gx, gy), 0.5 * width_m + margin, cfg.heuristic_cell_m,
                               goal_tolerance_m, mask, lane_rate)
    if guide is not None:
        rate = guide_lane_rates(guide, lanes, wrong_way_cost, off_route_cost) if lanes is not None else None
        hr, hc, hk = h.cells()
        fin = np.isfinite(h.flat[hk])
        hr, hc, hk = hr[fin], hc[fin], hk[fin]
        xs, ys = hspec.centres()
        h.flat[hk] = np.maximum(h.flat[hk], guide_cost_at(np.stack([xs[hc], ys[hr]], -1), guide, rate))
    hg = h.geometry
    rc = hspec.to_cell(np.array([sx, sy]))
    if not hspec.inside(rc) or not np.isfinite(h.at(rc[0], rc[1])):
        raise NoPathError((sx, sy), (gx, gy), f"no corridor {width_m / 2 + margin:.2f} m either side of the "
                          "centre reaches the goal")
    n = cfg.steer_samples
    kappas = np.linspace(-1.0 / R, 1.0 / R, n)
    if n % 2 == 1:
        kappas[n // 2] = 0.0
    kappas = kappas[np.argsort(np.abs(kappas), kind="stable")]
    ds = cfg.sample_spacing_m / (1.0 + fpr.half_diag / R)
    par = np.array([cfg.step_m, ds, cfg.reverse_penalty, cfg.direction_change_penalty_m, cfg.steer_penalty,
                    cfg.steer_change_penalty, cfg.clearance_weight, cfg.clearance_reach_m, cfg.heuristic_weight,
                    cfg.analytic_every, cfg.analytic_near_m, 1.0 if rev else 0.0])
    lat_spec = GridSpec.covering(s.x0, s.y0, s.x0 + s.nx * s.cell, s.y0 + s.ny * s.cell, cfg.xy_cell_m)
    lat = np.array([lat_spec.x0, lat_spec.y0, lat_spec.cell, lat_spec.nx, lat_spec.ny, cfg.heading_bins], float)
    lb = lane_kernel_args(lanes, wrong_way_cost, off_route_cost, 0.5 * width_m, lane_body_cost)
    status, end, expansions, nodes, parents, ctypes, clens = search(
        flat, g, fpa, np.ascontiguousarray(fpr.boundary), mk, use_mask, h.flat, hg, np.array([sx, sy, syaw]), np.array([gx, gy, gth]), has_heading, float(goal_tolerance_m),
        cfg.goal_heading_tol_rad, R, kappas, np.array([1.0, -1.0]), par, lat, cfg.max_expansions,
        float(limit or 0.0), xb, lb, meter())
    if status <= 0:
        why = "search space exhausted" if status == 0 else "expansion or time limit reached"
        err = NoPathError if status == 0 else SearchLimitError
        raise err((sx, sy), (gx, gy), f"hybrid A* ({why} after {expansions} expansions, "
                  f"margin {margin:.2f} m, reverse {'on' if rev else 'off'})")
    poses, dirs = _sample_path(nodes, parents, int(end), ctypes, clens, status == 2, cfg.step_m, ds, R)
    clear = held_clearance(path_clearance(field, poses, length_m, width_m, obstacles), cfg.sample_spacing_m)
    mc = float(clear.min())
    # the search holds the margin at the samples, by the bound path_clearance reads or (samples it
    # skipped) by a sample before them, as held_clearance does; no footprint point moves more than
    # cfg.sample_spacing_m between two of them, and the clearance can dip by half that move between
    # (runs show dips of about a millimetre); more than that would be a bug in the bounds, not a user error
    if mc < margin - 0.5 * cfg.sample_spacing_m - 1e-6:
        raise RuntimeError(f"hybrid A* path keeps only {mc:.3f} m < margin {margin:.3f} m")
    steps = np.hypot(*np.diff(poses[:, :2], axis=0).T)
    return HybridPath(poses, dirs, float(steps.sum()), mc, int(expansions), time.perf_counter() - t0)
