"""Clearance of the ego's rectangle (its footprint) to static obstacles along the rollouts: bounds
read from the clearance field (:mod:`~sumo_acodwa.planning.clearance_field`), refined exactly where
they are in doubt.

Per pose, in one compiled pass over each candidate's samples:

1. :func:`centreline_cover`: a few field lookups on the long axis give a bound that is always
   valid (``lb0``) and an upper bound (``ub0``);
2. the boundary points of the footprint (:func:`footprint_points`) a tighter bound where it
   can matter (``static_clearance``'s ``refine``);
3. with the obstacles given, the samples that decide eq 5 and whose bound is under the
   candidate's threshold but whose exact clearance may not be: first a finer boundary bound,
   then, still in doubt, the exact clearance (:func:`exact_static_clearance`: SAT and
   vertex-edge distances to the obstacles, a fine boundary bound to the road edge), left out where
   it cannot lift the finer bound (no obstacles, a field no obstacle reaches:
   :func:`_exact_adds_nothing`).

A bound that is only needed as ``max(value, bound)`` stops reading boundary points once the
smallest value read so far cannot lift it (the bound only falls as points are added), and the
exact distance skips obstacle parts whose bounding circle is farther than the smallest
distance found: both give the values of the full computation, bit for bit.
"""

from __future__ import annotations

import math
from functools import lru_cache, partial

import numpy as np

from sumo_acodwa.geometry import ShapeSet, rect_corners_into, rect_disc_signed, rect_part_distance
from sumo_acodwa.jit import in_threads, kernel, kernel_parts
from sumo_acodwa.planning.clearance_field import ClearanceField, field_lookup

FINE_SPACING_M = 0.1   # boundary-point spacing of the refinement's finer raster bound and of the road edge's [m]
#: the fewest samples (candidates x rollout samples) worth a thread of their own in :func:`static_clearance`
ROWS_SAMPLES_PER_THREAD = 4096

#: a field as the kernels read it: lower-left corner x0, y0 [m], 1 / cell [1/m], cell [m], nx, ny, tile index
Grid = tuple[float, float, float, float, int, int, np.ndarray]
#: the rectangle's half length, half width and half diagonal [m]
Half = tuple[float, float, float]


@lru_cache(maxsize=64)
def footprint_points(length: float, width: float, spacing: float) -> tuple[np.ndarray, float]:
    """Points on the rectangle's boundary ``(F, 2)`` in the body frame, and their spacing [m].

    Corners are included; each side is split evenly so no gap exceeds ``spacing``.
    """
    nl = max(1, int(math.ceil(length / spacing)))
    nw = max(1, int(math.ceil(width / spacing)))
    hl, hw = 0.5 * length, 0.5 * width
    xs = np.linspace(-hl, hl, nl + 1)
    ys = np.linspace(-hw, hw, nw + 1)
    pts = np.concatenate([
        np.stack([xs, np.full_like(xs, hw)], -1),
        np.stack([xs, np.full_like(xs, -hw)], -1),
        np.stack([np.full(nw - 1, hl), ys[1:-1]], -1),
        np.stack([np.full(nw - 1, -hl), ys[1:-1]], -1),
    ])
    pts.setflags(write=False)   # shared by the cache
    return pts, max(length / nl, width / nw)


@lru_cache(maxsize=64)
def centreline_cover(length: float, width: float) -> tuple[np.ndarray, float, float]:
    """Points on the long axis for the cheap clearance bounds: offsets ``(n,)``, outer and inner radius.

    The discs of the outer radius around the points cover the rectangle; the
    rectangle contains the discs of the inner radius. So for field values
    ``d_k`` at the points, ``min d_k - outer <= clearance <= min d_k - inner``.
    ``n`` is chosen to make the two bounds closest (3 for a 4.5 x 1.8 m car).
    """
    best = None
    for n in range(1, 9):
        step = length / n
        outer = math.hypot(0.5 * step, 0.5 * width)
        inner = min(0.5 * width, 0.5 * step)
        if best is None or outer - inner < best[2] - best[3] - 1e-12:
            best = (n, step, outer, inner)
    n, step, outer, inner = best  # type: ignore[misc]
    offs = -0.5 * length + step * (np.arange(n) + 0.5)
    offs.setflags(write=False)   # shared by the cache
    return offs, outer, inner


# ----------------------------------------------------------------------------- the python side


# the kernel's modes: refine="all", "auto", "auto" with the obstacles, and that where the exact clearance
# cannot lift the finer bound (:func:`_exact_adds_nothing`)
_ALL, _AUTO, _REFINE, _REFINE_FINE = 0, 1, 2, 3


def _exact_adds_nothing(field: ClearanceField, obstacles: ShapeSet) -> bool:
    """Without obstacle parts and discs, on a field whose values are its road edge's everywhere (no
    obstacle reaches it), :func:`_exact` gives back the finer boundary bound it starts from, bit for
    bit: it reads the same points of the same values (the road edge's fine bound) and the long axis
    (under the bound already), and nothing else. So the exact step is left out."""
    if obstacles.verts.shape[0] or len(obstacles.disc_r):
        return False
    if field.edge is None or field.edge is field.dist:
        return True
    # ClearanceField.build without an obstacle in reach: dist is the road edge's copy, the obstacle part
    # the zero and the cap tile alone (and dist, the least of the two, the road edge: it is capped)
    return field.obstacle_tiles is not None and field.obstacle.shape[0] <= 2


class _Geometry:
    """What the kernel needs of one field, footprint and obstacle set, as plain arrays."""

    def __init__(self, field: ClearanceField, length: float, width: float, fp: np.ndarray, spacing: float,
                 obstacles: ShapeSet | None) -> None:
        s = field.spec
        box = (float(s.x0), float(s.y0), 1.0 / s.cell, float(s.cell), int(s.nx), int(s.ny))
        self.grid = (*box, field.dist_tiles_flat)     # dist's index (ClearanceField.dist_index)
        self.egrid = (*box, field.tiles_flat)         # the road edge's
        self.flat, self.edge = field.flat, field.edge_flat
        self.cap = float(field.cap_m)
        self.cell_loss = s.cell * 0.7072          # a lookup loses at most a cell's half diagonal
        offs, self.outer, self.inner = centreline_cover(length, width)
        self.offs = np.ascontiguousarray(offs, np.float64)
        self.half = (0.5 * length, 0.5 * width, 0.5 * math.hypot(length, width))
        self.fp, self.q = np.ascontiguousarray(fp, np.float64), 0.25 * spacing * spacing
        ffp, fsp = footprint_points(length, width, FINE_SPACING_M)
        self.ffp, self.fsp, self.fq = np.ascontiguousarray(ffp, np.float64), fsp, 0.25 * fsp * fsp
        ob = ShapeSet.empty() if obstacles is None else obstacles
        self.verts = np.ascontiguousarray(ob.verts, np.float64)
        self.edge_ok = np.ascontiguousarray(ob._edge_ok, np.bool_)
        if len(ob.verts):
            lo, hi = ob.verts.min(axis=1), ob.verts.max(axis=1)
            self.part_c = np.ascontiguousarray(0.5 * (lo + hi))
            self.part_r = np.ascontiguousarray(np.hypot(*(ob.verts - self.part_c[:, None, :]).transpose(2, 0, 1))
                                               .max(axis=1))
        else:
            self.part_c, self.part_r = np.zeros((0, 2)), np.zeros(0)
        self.disc_c = np.ascontiguousarray(ob.disc_c, np.float64).reshape(-1, 2)
        self.disc_r = np.ascontiguousarray(ob.disc_r, np.float64)

    def args(self) -> tuple:
        return (self.flat, self.edge, self.grid, self.egrid, self.cap, self.cell_loss, self.offs, self.outer, self.inner,
                self.half, self.fp, self.q, self.ffp, self.fsp, self.fq, self.verts, self.edge_ok, self.part_c,
                self.part_r, self.disc_c, self.disc_r)


def exact_static_clearance(field: ClearanceField, obstacles: ShapeSet, poses: np.ndarray, length: float,
                           width: float, edge_spacing: float = FINE_SPACING_M) -> np.ndarray:
    """Clearance [m] of the rectangle at ``poses (K, 3)``: exact to the obstacles, and to the road
    edge a lower bound from boundary points ``edge_spacing`` apart on the edge-only raster
    (within ``edge_spacing / 8 + cell / sqrt 2`` of exact). Capped at the field's cap."""
    poses = np.ascontiguousarray(np.asarray(poses, float).reshape(-1, 3))
    fp, sp = footprint_points(length, width, 0.5)
    g = _Geometry(field, length, width, fp, sp, obstacles)
    if edge_spacing != FINE_SPACING_M:
        ffp, fsp = footprint_points(length, width, edge_spacing)
        g.ffp, g.fsp, g.fq = np.ascontiguousarray(ffp, np.float64), fsp, 0.25 * fsp * fsp
    out = np.empty(len(poses))
    _exact_many(poses, np.cos(poses[:, 2]), np.sin(poses[:, 2]), out, *g.args())
    return out


def static_clearance(field: ClearanceField, poses: np.ndarray, length: float, width: float,
                     fp: np.ndarray, spacing: float, threshold: float | np.ndarray,
                     exact_below: float | np.ndarray,
                     refine: str = "auto", obstacles: ShapeSet | None = None,
                     relevant: np.ndarray | None = None,
                     yaw_trig: tuple[np.ndarray, np.ndarray] | None = None) -> np.ndarray:
    """Lower bound [m] on the rectangle's clearance to static obstacles at each pose ``(C, S)``.

    Two bounds: from a few points on the long axis (:func:`centreline_cover`),
    ``lb0 = min d_k - outer``, always valid; and from the boundary points ``fp`` (``spacing``
    apart: the nearest obstacle point lies at least ``sqrt(m^2 - spacing^2 / 4)`` from the
    rectangle, ``m`` the smallest field value at the points), valid only when no obstacle lies
    wholly inside the rectangle, which ``lb0 > 0`` guarantees. The value is ``max(lb0, lb1)``
    where ``lb0 > 0`` and ``lb0`` elsewhere (where ``lb0 <= 0`` the clearance is
    below ``outer - inner``, 0.42 m for a 4.5 x 1.8 m car, so under the 0.5 m
    threshold whichever bound is used). ``refine="all"`` computes the boundary
    bound everywhere (the reference). ``"auto"`` computes it only where it can
    matter -- where ``0 < lb0 < exact_below`` and the sample either could be the
    candidate's minimum (``lb0`` not above the smallest upper bound
    ``min d_k - inner`` along the rollout) or could fall either side of
    ``threshold`` -- which gives the same per-candidate minimum below
    ``exact_below`` and the same admissibility as ``"all"``.

    With ``obstacles`` (``"auto"`` only) the bound is then replaced by the exact clearance where it is
    under the candidate's threshold but the exact value may not be, up to each candidate's first
    sample that is surely under it. The raster bound loses up to ~0.3 m at small clearances (cell
    lookups, boundary-point spacing): a car 0.35 m from a parked car read 0.16 m and stood in front
    of a gap it fits through. Only samples up to the first sure violation can change eq 5's free
    time, and only those within ``relevant (C, S)`` are refined (the caller passes the samples up
    to each candidate's stopping time: they decide admissibility; later ones only lengthen the
    free distance, which the bound keeps conservative). First a finer boundary bound
    (:data:`FINE_SPACING_M`, cheap lookups, valid where the bound in force is positive), then,
    where still in doubt, :func:`exact_static_clearance`.

    ``threshold`` and ``exact_below``: scalars or one per candidate ``(C, 1)``; ``yaw_trig``: cos
    and sin of the poses' yaw ``(C, S)`` if the caller has them.
    """
    poses = np.asarray(poses, float)
    C, S = poses.shape[:2]
    mode = _ALL if refine == "all" else (_REFINE if obstacles is not None else _AUTO)
    if mode == _REFINE and obstacles is not None and _exact_adds_nothing(field, obstacles):
        mode = _REFINE_FINE
    g = _Geometry(field, length, width, fp, spacing, obstacles)
    if yaw_trig is None:
        yaw_trig = (np.cos(poses[..., 2]), np.sin(poses[..., 2]))
    thr = np.ascontiguousarray(np.broadcast_to(np.reshape(threshold, -1) if np.ndim(threshold) else threshold, (C,)),
                               np.float64)
    eb = np.ascontiguousarray(np.broadcast_to(np.reshape(exact_below, -1) if np.ndim(exact_below) else exact_below,
                                              (C,)), np.float64)
    rel = np.ones((C, S), np.bool_) if relevant is None else np.ascontiguousarray(
        np.broadcast_to(relevant, (C, S)), np.bool_)
    out = np.empty((C, S))
    args = (np.ascontiguousarray(poses, np.float64), np.ascontiguousarray(yaw_trig[0], np.float64),
            np.ascontiguousarray(yaw_trig[1], np.float64), thr, eb, rel, mode, out, *g.args())
    # the candidates are independent: every parts-th row in each thread (neighbouring candidates cost alike)
    parts = kernel_parts(C * S // ROWS_SAMPLES_PER_THREAD)
    in_threads(partial(_static_rows_of, args, parts), parts)
    return out


def _static_rows_of(args: tuple, parts: int, j: int) -> None:
    _static_rows(j, parts, *args)


# ----------------------------------------------------------------------------- kernels


@kernel
def _bound_value(m: float, q: float) -> float:
    """The boundary-point bound from the smallest field value ``m`` (negative values pass through)."""
    return math.sqrt(max(m * m - q, 0.0)) if m > 0.0 else m


@kernel
def _centreline(flat: np.ndarray, grid: Grid, x: float, y: float, c: float, s: float, offs: np.ndarray) -> float:
    """The smallest field value at the long-axis points of the rectangle at ``(x, y)``."""
    x0, y0, inv, cell, nx, ny, tiles = grid
    d0 = np.inf
    for k in range(offs.shape[0]):
        d0 = min(d0, field_lookup(flat, tiles, x0, y0, inv, cell, nx, ny, x + c * offs[k], y + s * offs[k]))
    return d0


@kernel
def _boundary_bound(flat: np.ndarray, grid: Grid, x: float, y: float, c: float, s: float, fp: np.ndarray, q: float,
                    floor: float) -> float:
    """``max(floor, bound)`` for the boundary-point bound of the rectangle at ``(x, y)``: stops reading
    points once the smallest value so far gives a bound at or under ``floor`` (it only falls)."""
    x0, y0, inv, cell, nx, ny, tiles = grid
    m = np.inf
    for k in range(fp.shape[0]):
        d = field_lookup(flat, tiles, x0, y0, inv, cell, nx, ny, x + c * fp[k, 0] - s * fp[k, 1], y + s * fp[k, 0] + c * fp[k, 1])
        if d < m:
            m = d
            if _bound_value(m, q) <= floor:
                return floor
    return max(floor, _bound_value(m, q))


@kernel
def _exact(x: float, y: float, c: float, s: float, floor: float, R: np.ndarray, parts: np.ndarray, n_parts: int,
           discs: np.ndarray, n_discs: int, flat: np.ndarray, edge: np.ndarray, grid: Grid, egrid: Grid, cap: float,
           cell_loss: float, offs: np.ndarray, outer: float, inner: float, half: Half, fp: np.ndarray, q: float,
           ffp: np.ndarray, fsp: float, fq: float, verts: np.ndarray, edge_ok: np.ndarray, part_c: np.ndarray,
           part_r: np.ndarray, disc_c: np.ndarray, disc_r: np.ndarray) -> float:
    """``max(floor, exact clearance)`` of the rectangle at ``(x, y)`` (cos ``c``, sin ``s`` of its yaw):
    the smallest of the cap, the exact distances to the parts and discs, and the road edge's fine
    boundary bound; ``R (4, 2)`` scratch for the corners. Only the first ``n_parts`` parts listed in
    ``parts`` and ``n_discs`` discs in ``discs`` are read (the caller leaves out ones beyond the cap
    for every pose it asks about); parts farther than the smallest distance so far (by their
    bounding circles) are skipped, and it stops once that cannot exceed ``floor``."""
    hl, hw, hd = half
    a = cap
    if n_parts:
        rect_corners_into(x, y, c, s, hl, hw, R)
        for i in range(n_parts):
            p = parts[i]
            if math.hypot(part_c[p, 0] - x, part_c[p, 1] - y) - part_r[p] - hd > a + 1e-9:
                continue
            a = min(a, rect_part_distance(R, c, s, verts[p], edge_ok[p], 0.0, 0.0, True))
            if a <= floor:
                return floor
    for i in range(n_discs):
        j = discs[i]
        if math.hypot(disc_c[j, 0] - x, disc_c[j, 1] - y) - disc_r[j] - hd > a + 1e-9:
            continue
        a = min(a, max(rect_disc_signed(x, y, c, s, hl, hw, disc_c[j, 0], disc_c[j, 1], disc_r[j]), 0.0))
        if a <= floor:
            return floor
    # the road edge: the long-axis bound, lifted by the boundary points where positive
    lb0 = _centreline(edge, egrid, x, y, c, s, offs) - outer
    if lb0 > 0.0 and lb0 < a:
        e = _boundary_bound(edge, egrid, x, y, c, s, ffp, fq, max(lb0, floor))
        return max(floor, min(a, e))
    return max(floor, min(a, lb0))


@kernel
def _exact_many(poses: np.ndarray, cs: np.ndarray, sn: np.ndarray, out: np.ndarray, flat: np.ndarray, edge: np.ndarray,
                grid: Grid, egrid: Grid, cap: float, cell_loss: float, offs: np.ndarray, outer: float, inner: float,
                half: Half, fp: np.ndarray, q: float, ffp: np.ndarray, fsp: float, fq: float, verts: np.ndarray,
                edge_ok: np.ndarray, part_c: np.ndarray, part_r: np.ndarray, disc_c: np.ndarray,
                disc_r: np.ndarray) -> None:
    """:func:`_exact` of every pose ``(K, 3)`` (cos ``cs``, sin ``sn`` of its yaw) against every obstacle, into ``out``."""
    R = np.empty((4, 2))
    parts, discs = np.arange(verts.shape[0]), np.arange(disc_c.shape[0])
    for k in range(poses.shape[0]):
        out[k] = _exact(poses[k, 0], poses[k, 1], cs[k], sn[k], -np.inf, R, parts, len(parts), discs, len(discs), flat,
                        edge, grid, egrid, cap, cell_loss, offs, outer, inner, half, fp, q, ffp, fsp, fq, verts, edge_ok,
                        part_c, part_r, disc_c, disc_r)


@kernel
def _within_box(centre: np.ndarray, radius: np.ndarray, x_lo: float, x_hi: float, y_lo: float, y_hi: float, hd: float,
                cap: float, out: np.ndarray) -> int:
    """Write into ``out`` the indices of the bounding circles ``(centre (n, 2), radius (n,))`` whose
    distance from the box ``[x_lo, x_hi] x [y_lo, y_hi]``, less ``hd``, is within ``cap``; how many."""
    n = 0
    for j in range(centre.shape[0]):
        dx = max(x_lo - centre[j, 0], 0.0, centre[j, 0] - x_hi)
        dy = max(y_lo - centre[j, 1], 0.0, centre[j, 1] - y_hi)
        if math.hypot(dx, dy) - radius[j] - hd <= cap + 1e-6:
            out[n] = j
            n += 1
    return n


@kernel
def _static_rows(r0: int, dr: int, poses: np.ndarray, cs: np.ndarray, sn: np.ndarray, thr: np.ndarray,
                 exact_below: np.ndarray, relevant: np.ndarray, mode: int, out: np.ndarray, flat: np.ndarray,
                 edge: np.ndarray, grid: Grid, egrid: Grid, cap: float, cell_loss: float, offs: np.ndarray,
                 outer: float, inner: float, half: Half, fp: np.ndarray, q: float, ffp: np.ndarray, fsp: float, fq: float,
                 verts: np.ndarray, edge_ok: np.ndarray, part_c: np.ndarray, part_r: np.ndarray, disc_c: np.ndarray,
                 disc_r: np.ndarray) -> None:
    """static_clearance, one candidate (row of samples) at a time: rows ``r0, r0 + dr, ...``: the raster
    bounds (:func:`_bounded_row`), then, with the obstacles, the samples in doubt refined
    (:func:`_refine_in_doubt`, :func:`_exact_in_doubt`)."""
    C, S = cs.shape
    px, py = poses[:, :, 0], poses[:, :, 1]
    ub0 = np.empty(S)
    loss = np.empty(S)
    R = np.empty((4, 2))
    loss0 = 0.25 + cell_loss            # what the bound in force may lose: half its point spacing + a lookup's
    loss1 = 0.5 * fsp + cell_loss       # ... after the finer bound
    parts = np.empty(verts.shape[0], np.int64)   # the obstacles one candidate's exact samples can reach
    discs = np.empty(disc_c.shape[0], np.int64)
    for ci in range(r0, C, dr):
        row = out[ci]
        _bounded_row(row, ub0, px[ci], py[ci], cs[ci], sn[ci], thr[ci], exact_below[ci], mode, flat, grid, offs,
                     outer, inner, fp, q)
        if mode != _REFINE and mode != _REFINE_FINE:
            continue
        first = _refine_in_doubt(row, loss, loss0, loss1, px[ci], py[ci], cs[ci], sn[ci], thr[ci], relevant[ci],
                                 flat, grid, ffp, fq)
        if mode == _REFINE_FINE:
            continue
        _exact_in_doubt(row, first, px[ci], py[ci], cs[ci], sn[ci], thr[ci], relevant[ci], R, parts, discs, flat,
                        edge, grid, egrid, cap, cell_loss, offs, outer, inner, half, fp, q, ffp, fsp, fq, verts, edge_ok,
                        part_c, part_r, disc_c, disc_r)


@kernel
def _bounded_row(row: np.ndarray, ub0: np.ndarray, px: np.ndarray, py: np.ndarray, cs: np.ndarray, sn: np.ndarray,
                 t: float, exact_below: float, mode: int, flat: np.ndarray, grid: Grid, offs: np.ndarray,
                 outer: float, inner: float, fp: np.ndarray, q: float) -> None:
    """One candidate's samples (``px``, ``py``, cos ``cs``, sin ``sn`` of the yaw): the long-axis bound
    into ``row`` (the upper bound into ``ub0``), lifted by the boundary-point bound where it can matter
    (:func:`static_clearance`; threshold ``t``) or, in mode ``_ALL``, wherever positive."""
    S = row.shape[0]
    ub_min = np.inf
    for si in range(S):
        d0 = _centreline(flat, grid, px[si], py[si], cs[si], sn[si], offs)
        row[si] = d0 - outer
        ub0[si] = d0 - inner
        ub_min = min(ub_min, ub0[si])
    for si in range(S):
        lb0 = row[si]
        if lb0 <= 0.0:
            continue
        if mode == _ALL or (lb0 < exact_below and (lb0 <= ub_min or (lb0 < t and ub0[si] >= t))):
            row[si] = _boundary_bound(flat, grid, px[si], py[si], cs[si], sn[si], fp, q, lb0)


@kernel
def _refine_in_doubt(row: np.ndarray, loss: np.ndarray, loss0: float, loss1: float, px: np.ndarray, py: np.ndarray,
                     cs: np.ndarray, sn: np.ndarray, t: float, relevant: np.ndarray, flat: np.ndarray, grid: Grid,
                     ffp: np.ndarray, fq: float) -> int:
    """The samples in doubt: under the threshold ``t``, but not surely (the bound may lose ``loss``),
    before the first sure violation and deciding eq 5. Those ``relevant`` get the finer boundary
    bound (``ffp``; their loss then ``loss1``, else ``loss0``); returns the first sample surely under
    ``t`` after that (the row's length if none)."""
    S = row.shape[0]
    first = S
    for si in range(S):
        loss[si] = loss0
        if row[si] < t - loss0:
            first = si
            break
    for si in range(first):
        if row[si] < t and relevant[si] and row[si] > 0.0:
            row[si] = _boundary_bound(flat, grid, px[si], py[si], cs[si], sn[si], ffp, fq, row[si])
            loss[si] = loss1
    for si in range(first):
        if row[si] < t - loss[si]:
            first = si
            break
    return first


@kernel
def _exact_in_doubt(row: np.ndarray, first: int, px: np.ndarray, py: np.ndarray, cs: np.ndarray, sn: np.ndarray,
                    t: float, relevant: np.ndarray, R: np.ndarray, parts: np.ndarray, discs: np.ndarray,
                    flat: np.ndarray, edge: np.ndarray, grid: Grid, egrid: Grid, cap: float, cell_loss: float,
                    offs: np.ndarray,
                    outer: float, inner: float, half: Half, fp: np.ndarray, q: float, ffp: np.ndarray, fsp: float,
                    fq: float, verts: np.ndarray, edge_ok: np.ndarray, part_c: np.ndarray, part_r: np.ndarray,
                    disc_c: np.ndarray, disc_r: np.ndarray) -> None:
    """The samples before ``first`` still under ``t`` and ``relevant``: their exact clearance
    (:func:`_exact`) into ``row``, against the parts and discs within the cap of the box round those
    samples (``parts``, ``discs`` scratch; :func:`_exact` skips the others anyway, by their bounding
    circles: the same values)."""
    x_lo, x_hi, y_lo, y_hi = np.inf, -np.inf, np.inf, -np.inf
    for si in range(first):
        if row[si] < t and relevant[si]:
            x_lo, x_hi = min(x_lo, px[si]), max(x_hi, px[si])
            y_lo, y_hi = min(y_lo, py[si]), max(y_hi, py[si])
    if x_lo > x_hi:
        return
    hd = half[2]
    n_parts = _within_box(part_c, part_r, x_lo, x_hi, y_lo, y_hi, hd, cap, parts)
    n_discs = _within_box(disc_c, disc_r, x_lo, x_hi, y_lo, y_hi, hd, cap, discs)
    for si in range(first):
        if row[si] < t and relevant[si]:
            row[si] = _exact(px[si], py[si], cs[si], sn[si], row[si], R, parts, n_parts, discs, n_discs, flat, edge,
                             grid, egrid, cap, cell_loss, offs, outer, inner, half, fp, q, ffp, fsp, fq, verts, edge_ok,
                             part_c, part_r, disc_c, disc_r)
