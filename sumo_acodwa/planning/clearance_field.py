"""The fine clearance field (for DWA): the distance to static obstacles and the road edge.

The paper's "raster method", at ``map.field_cell_m`` (default 0.1 m). :class:`ClearanceField`
holds, at each cell centre, the exact distance to the nearest static obstacle (computed from
the shapes, not from a rasterised mask) and the exact distance to the road boundary (to the
nearest segment of the drivable area's rings, :func:`_edge_field`). Values are capped. A lookup at
any point returns a *lower bound* on the true clearance of that point: ``d(c) - |p - c|`` for the
nearest centre ``c`` (the distance function is 1-Lipschitz, and ``d(c)`` is never above it). The
arrays are stored in tiles (:mod:`~sumo_acodwa.planning.raster`).

The clearance of the ego's rectangle along the rollouts, read from this field and refined
exactly, is :mod:`~sumo_acodwa.planning.footprint_clearance`'s.

A fleet's egos hold their road-edge tiles once (:class:`EdgeTiles`): their grids start on one
lattice, and each keeps, of every tile it computes, the copy the pool holds there when it is the same.
"""

from __future__ import annotations

import collections
import math
import threading
import weakref
from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.geometry import ShapeSet, _seg_distance
from sumo_acodwa.jit import kernel
from sumo_acodwa.planning.raster import (
    TILE,
    TILE_CELLS,
    TILE_MASK,
    TILE_SHIFT,
    GridSpec,
    tile_cell,
    tile_cells,
    tile_counts,
    tiled_mask,
)


def capped_edt(blocked: np.ndarray, cap_cells: int) -> np.ndarray:
    """Euclidean distance (in cells) from each cell centre to the nearest blocked centre.

    Exact up to ``cap_cells + 1``; larger distances (and every distance when nothing
    is blocked) are returned as ``cap_cells + 1``. scipy's exact transform (imported here: the
    planners use the tiled transform, :func:`_tiled_edt`, and a run need not import scipy.ndimage).
    """
    from scipy.ndimage import distance_transform_edt
    big = float(cap_cells + 1)
    blocked = np.asarray(blocked, bool)
    if not blocked.any():
        return np.full(blocked.shape, big)
    return np.minimum(distance_transform_edt(~blocked), big)


@kernel
def _tiled_edt(mask: np.ndarray, tiles: np.ndarray, nx: int, ny: int, big: int, out: np.ndarray) -> None:
    """:func:`capped_edt` of the off-road cells, in tiles: ``out`` (slots * TILE^2) gets, at every
    on-road cell of an allocated tile, the distance [cells] to the nearest off-road centre of the field,
    capped at ``big``; 0 elsewhere. Exact (integer squared distances, one sqrt), so equal to scipy's.

    First the vertical distance to off-road of every on-road cell, capped at ``big``: one sweep down
    and one up each column (a tile off the road is off-road throughout; beyond the field is not),
    which gives what stepping out from each cell gave (``t`` = 1, 2, ... until off-road), in time
    linear in the cells. Then, from those, the nearest off-road centre of each cell: along each row,
    the least ``(c - q)^2 + g(q)^2`` over the columns ``q`` (Felzenszwalb and Huttenlocher's lower
    envelope of parabolas, linear too; integer values, so exact), capped at ``big^2``, which is what
    scanning ``q = c -+ 1, 2, ...`` up to ``big`` gave."""
    g = np.zeros(out.shape[0], np.int64)     # per cell: the vertical distance to off-road, capped at big
    _column_distances(mask, tiles, nx, ny, big, g)
    _row_envelopes(mask, tiles, nx, ny, big, g, out)


@kernel
def _column_distances(mask: np.ndarray, tiles: np.ndarray, nx: int, ny: int, big: int, g: np.ndarray) -> None:
    """:func:`_tiled_edt`'s first step: into ``g`` (slots * TILE^2), at every on-road cell, the vertical
    distance [cells] to off-road, capped at ``big``: one sweep down and one up each column."""
    nty = (ny + TILE_MASK) >> TILE_SHIFT
    ntx = (nx + TILE_MASK) >> TILE_SHIFT
    for tc in range(ntx):
        for j in range(TILE):
            c = (tc << TILE_SHIFT) + j
            if c >= nx:
                break
            for down in (True, False):       # (a loop: a bool, not two literal types, to compile and record)
                _sweep_column(mask, tiles, ntx, nty, ny, tc, j, big, down, g)


@kernel
def _sweep_column(mask: np.ndarray, tiles: np.ndarray, ntx: int, nty: int, ny: int, tc: int, j: int, big: int,
                  down: bool, g: np.ndarray) -> None:
    """One sweep (``down`` or up) of column ``j`` of the tile column ``tc``: the rows since the last
    off-road one, capped at ``big``, into ``g`` (going up: the least of both sweeps)."""
    run = big                    # rows since the last off-road one (beyond the field: none)
    for q in range(nty):
        tr = q if down else nty - 1 - q
        slot = tiles[tr * ntx + tc]
        if slot == 0:            # off the road throughout
            run = 0
            continue
        for i0 in range(TILE):
            i = i0 if down else TILE - 1 - i0
            r = (tr << TILE_SHIFT) + i
            if r >= ny:
                continue
            k = slot * TILE_CELLS + (i << TILE_SHIFT) + j
            if mask[k] == 0:
                run = 0
                continue
            run = min(run + 1, big)
            g[k] = run if down else min(g[k], run)


@kernel
def _row_envelopes(mask: np.ndarray, tiles: np.ndarray, nx: int, ny: int, big: int, g: np.ndarray,
                   out: np.ndarray) -> None:
    """:func:`_tiled_edt`'s second step: each row of each run of allocated tiles, :func:`_envelope_row`."""
    nty = (ny + TILE_MASK) >> TILE_SHIFT
    ntx = (nx + TILE_MASK) >> TILE_SHIFT
    v = np.empty(nx + 2, np.int64)           # the envelope's parabolas (their columns)
    z = np.empty(nx + 3)                     # where each takes over
    fq = np.empty(nx + 2, np.int64)          # f at the domain's columns
    for tr in range(nty):
        tc = 0
        while tc < ntx:
            if tiles[tr * ntx + tc] == 0:
                tc += 1
                continue
            ta = tc
            while tc < ntx and tiles[tr * ntx + tc] != 0:
                tc += 1
            for i in range(TILE):
                r = (tr << TILE_SHIFT) + i
                if r >= ny:
                    break
                _envelope_row(mask, tiles, nx, r, ta << TILE_SHIFT, tc << TILE_SHIFT, big, g, v, z, fq, out)


@kernel
def _envelope_row(mask: np.ndarray, tiles: np.ndarray, nx: int, r: int, c0: int, c1: int, big: int, g: np.ndarray,
                  v: np.ndarray, z: np.ndarray, fq: np.ndarray, out: np.ndarray) -> None:
    """Row ``r`` of the run of allocated tiles over columns ``c0 <= c < c1``: the lower envelope of the
    parabolas (c - q)^2 + f(q), f = g^2 on the road and 0 off it, over the run's columns and the off-road
    column either side (a tile off the road; no farther column can be nearer), evaluated at the run's
    road cells, capped at ``big``, into ``out``; ``v``, ``z``, ``fq`` scratch (:func:`_lower_envelope`)."""
    b2 = big * big
    lo = max(c0 - 1, 0)                      # the off-road column left of the run
    hi = min(c1, nx - 1)                     # ... right of it (or the field's last)
    n = hi - lo + 1
    for q in range(lo, hi + 1):
        kq = tile_cell(tiles, nx, r, q)
        fq[q - lo] = g[kq] * g[kq] if mask[kq] else 0
    _lower_envelope(fq, n, lo, v, z)
    m = 0
    for q in range(n):
        c = q + lo
        while z[m + 1] < c:
            m += 1
        if c < c0 or c >= c1:
            continue                         # outside the run: not written
        k = tile_cell(tiles, nx, r, c)
        if mask[k] == 0:
            continue
        d = c - (v[m] + lo)
        best = min(d * d + fq[v[m]], b2)
        out[k] = min(math.sqrt(best), float(big))


@kernel
def _lower_envelope(fq: np.ndarray, n: int, lo: int, v: np.ndarray, z: np.ndarray) -> None:
    """Felzenszwalb and Huttenlocher's lower envelope of the parabolas of the domain's ``n`` columns
    (f at them ``fq``, the first ``lo``): into ``v`` the parabolas on it (their columns, from 0), into ``z``
    where each takes over (``z[0]`` = -inf, after the last inf)."""
    m = 0
    v[0], z[0], z[1] = 0, -np.inf, np.inf
    for q in range(1, n):
        sx = _crossing(fq, v[m], q, lo)
        while sx <= z[m]:                    # z[0] = -inf ends it
            m -= 1
            sx = _crossing(fq, v[m], q, lo)
        m += 1
        v[m], z[m], z[m + 1] = q, sx, np.inf


@kernel
def _crossing(fq: np.ndarray, p: int, q: int, lo: int) -> float:
    """Where the parabolas of the domain's columns ``p < q`` cross (a column of the field)."""
    a, b = p + lo, q + lo
    return ((fq[q] + b * b) - (fq[p] + a * a)) / (2.0 * (b - a))


def ring_segments(area: DrivableArea) -> np.ndarray:
    """Every edge of every ring of the area's polygons (exteriors and holes), ``(E, 4)``: x0, y0, x1, y1 [m]."""
    out = []
    for poly in area.polygons():
        if poly.is_empty:
            continue
        for ring in (poly.exterior, *poly.interiors):
            c = np.asarray(ring.coords, float)[:, :2]
            if len(c) >= 2:
                out.append(np.concatenate([c[:-1], c[1:]], axis=1))
    return np.ascontiguousarray(np.concatenate(out)) if out else np.zeros((0, 4))


@kernel
def _exact_edge(mask: np.ndarray, tiles: np.ndarray, nx: int, ny: int, x0: float, y0: float, cell: float,
                seg: np.ndarray, upper: np.ndarray, bstart: np.ndarray, bitems: np.ndarray, out: np.ndarray) -> None:
    """Into ``out`` (slots * TILE^2), at every on-road cell of an allocated tile, the exact distance [m] from
    its centre to the road edge: the nearest segment of ``seg`` and the box of the field's inner cells
    (its outermost rows and columns are off the road). ``upper``: an upper bound on it at each cell
    (the distance to the nearest off-road centre), which limits the segments each tile visits;
    ``bstart``/``bitems``: the segments in buckets of one tile each (every tile a segment's box meets)."""
    nty = (ny + TILE_MASK) >> TILE_SHIFT
    ntx = (nx + TILE_MASK) >> TILE_SHIFT
    seen = np.zeros(seg.shape[0], np.int64)            # the tile that last listed each segment (+1)
    cand = np.empty(seg.shape[0], np.int64)
    cd = np.empty(seg.shape[0])
    for tr in range(nty):
        for tc in range(ntx):
            slot = tiles[tr * ntx + tc]
            if slot == 0:
                continue
            base = slot * TILE_CELLS
            r = 0.0                                     # the farthest any cell of the tile needs to look
            for k in range(TILE_CELLS):
                if mask[base + k] != 0 and upper[base + k] > r:
                    r = upper[base + k]
            if r <= 0.0:
                continue
            n = _tile_candidates(tr, tc, nty, ntx, x0, y0, cell, r, seg, bstart, bitems, seen, cand, cd)
            by = np.argsort(cd[:n])
            _tile_exact(mask, base, tr, tc, nx, ny, x0, y0, cell, seg, upper, cand[:n][by], cd[:n][by], out)


@kernel
def _tile_candidates(tr: int, tc: int, nty: int, ntx: int, x0: float, y0: float, cell: float, r: float,
                     seg: np.ndarray, bstart: np.ndarray, bitems: np.ndarray, seen: np.ndarray, cand: np.ndarray,
                     cd: np.ndarray) -> int:
    """The segments within ``r`` of tile ``(tr, tc)``: their indices into ``cand`` and their distances to
    the tile's centre into ``cd``; returns how many. ``seen``: each segment's last tile (+1), so a
    segment in several buckets is listed once."""
    span = TILE * cell
    cx = x0 + (tc + 0.5) * span
    cy = y0 + (tr + 0.5) * span
    hd = math.sqrt(0.5) * span                          # the tile's half diagonal
    reach = int(math.ceil(r / span))
    me = tr * ntx + tc + 1
    n = 0
    for qr in range(max(0, tr - reach), min(nty - 1, tr + reach) + 1):
        for qc in range(max(0, tc - reach), min(ntx - 1, tc + reach) + 1):
            b = qr * ntx + qc
            for q in range(bstart[b], bstart[b + 1]):
                i = bitems[q]
                if seen[i] == me:
                    continue
                seen[i] = me
                d = _seg_distance(cx, cy, seg[i, 0], seg[i, 1], seg[i, 2], seg[i, 3])
                if d - hd <= r:
                    cand[n] = i
                    cd[n] = d
                    n += 1
    return n


@kernel
def _tile_exact(mask: np.ndarray, base: int, tr: int, tc: int, nx: int, ny: int, x0: float, y0: float, cell: float,
                seg: np.ndarray, upper: np.ndarray, order: np.ndarray, od: np.ndarray, out: np.ndarray) -> None:
    """The exact distance at each on-road cell of one tile (slot offset ``base``): the least of the box
    of the inner cells, ``upper`` and the candidate segments ``order`` (by their distance ``od`` to the
    tile's centre, so a cell stops at the first one that cannot be nearer)."""
    span = TILE * cell
    cx = x0 + (tc + 0.5) * span
    cy = y0 + (tr + 0.5) * span
    xa, xb = x0 + cell, x0 + (nx - 1) * cell           # the inner cells' box
    ya, yb = y0 + cell, y0 + (ny - 1) * cell
    for i0 in range(TILE):
        row = (tr << TILE_SHIFT) + i0
        if row >= ny:
            break
        py = y0 + (row + 0.5) * cell
        for j0 in range(TILE):
            col = (tc << TILE_SHIFT) + j0
            if col >= nx:
                break
            k = base + (i0 << TILE_SHIFT) + j0
            if mask[k] == 0:
                continue
            px = x0 + (col + 0.5) * cell
            best = min(px - xa, xb - px, py - ya, yb - py, upper[k])
            off = math.sqrt((px - cx) ** 2 + (py - cy) ** 2)
            for m in range(order.shape[0]):
                if od[m] - off >= best:                 # this and every later segment is farther
                    break
                g = order[m]
                d = _seg_distance(px, py, seg[g, 0], seg[g, 1], seg[g, 2], seg[g, 3])
                if d < best:
                    best = d
            out[k] = max(best, 0.0)


def _segment_buckets(seg: np.ndarray, spec: GridSpec) -> tuple[np.ndarray, np.ndarray]:
    """The segments in buckets of one tile each: ``(starts (nty * ntx + 1,), items)``, a segment in every
    tile its bounding box meets."""
    nty, ntx = tile_counts(spec)
    span = TILE * spec.cell
    if len(seg) == 0:
        return np.zeros(nty * ntx + 1, np.int64), np.zeros(0, np.int64)
    lo = np.minimum(seg[:, :2], seg[:, 2:])
    hi = np.maximum(seg[:, :2], seg[:, 2:])
    c0 = np.clip(np.floor((lo[:, 0] - spec.x0) / span).astype(np.int64), 0, ntx - 1)
    c1 = np.clip(np.floor((hi[:, 0] - spec.x0) / span).astype(np.int64), 0, ntx - 1)
    r0 = np.clip(np.floor((lo[:, 1] - spec.y0) / span).astype(np.int64), 0, nty - 1)
    r1 = np.clip(np.floor((hi[:, 1] - spec.y0) / span).astype(np.int64), 0, nty - 1)
    nr, nc = r1 - r0 + 1, c1 - c0 + 1
    cnt = nr * nc
    item = np.repeat(np.arange(len(seg)), cnt)
    j = np.arange(int(cnt.sum())) - np.repeat(np.cumsum(cnt) - cnt, cnt)
    key = (np.repeat(r0, cnt) + j // np.repeat(nc, cnt)) * ntx + np.repeat(c0, cnt) + j % np.repeat(nc, cnt)
    order = np.argsort(key, kind="stable")
    key, item = key[order], item[order]
    return np.searchsorted(key, np.arange(nty * ntx + 1)).astype(np.int64), item.astype(np.int64)


def _edge_field(area: DrivableArea, spec: GridSpec, cap_m: float) -> tuple[np.ndarray, np.ndarray]:
    """Distance [m] from each cell centre to the road edge (0 off the road), exact; in tiles:
    ``(tiles, edge (slots, TILE, TILE))``.

    The on-road mask is the area's scanline raster (:meth:`DrivableArea.rasterise`: a cell is on the
    road when its centre is). At each on-road centre the value is the exact distance to the nearest
    edge of the area's rings (:func:`ring_segments`), so it is never above the true distance: every
    lookup's lower bound, and the Hybrid A*'s disc and boundary tests, hold against the polygon itself.
    A distance transform of the off-road mask (:func:`_tiled_edt`) would read up to half a cell more
    beside a straight edge and more at a narrow off-road wedge, whose tip holds no cell centre. That
    transform (the distance to the nearest off-road centre, an upper bound on the exact one) only
    limits how far each tile looks for segments.

    The field's outermost rows and columns count as off the road, a wall at the inner cells' box:
    lookups beyond the field read them (:meth:`ClearanceField.lookup`), so where the planning box
    cuts a road the edge field falls to 0 at the box as it does at a road edge, and stays the distance
    to a set (1-Lipschitz): were the border zeroed after the fact, a road running on across it would
    read its full width a cell inside the box, and a car whose axis lies there would pass the disc
    test with its body beyond the box.
    """
    cell_m = spec.cell
    tiles, mask = tiled_mask(area, spec)
    ny, nx = spec.ny, spec.nx
    br = np.concatenate([np.zeros(nx, np.int64), np.full(nx, ny - 1), np.arange(ny), np.arange(ny)])
    bc = np.concatenate([np.arange(nx), np.arange(nx), np.zeros(ny, np.int64), np.full(ny, nx - 1)])
    mask.reshape(-1)[tile_cells(tiles, nx, br, bc)] = 0
    big = int(math.ceil(cap_m / cell_m)) + 1
    edt = np.zeros(mask.shape, np.float64)
    _tiled_edt(mask.reshape(-1), tiles.reshape(-1), spec.nx, spec.ny, big, edt.reshape(-1))
    upper = np.minimum(edt * cell_m, cap_m)    # the nearest off-road centre, capped: no nearer segment matters
    seg = ring_segments(area)
    bstart, bitems = _segment_buckets(seg, spec)
    edge = np.zeros(mask.shape, np.float64)
    _exact_edge(mask.reshape(-1), tiles.reshape(-1), nx, ny, spec.x0, spec.y0, cell_m, seg, upper.reshape(-1),
                bstart, bitems, edge.reshape(-1))
    return tiles, edge


def _tile_windows(tiles: np.ndarray, rs: slice, cs: slice) -> Iterator[tuple[int, slice, slice, slice, slice]]:
    """``(slot, tile rows, tile cols, window rows, window cols)`` of every allocated tile a window meets."""
    for tr in range(rs.start >> TILE_SHIFT, ((rs.stop - 1) >> TILE_SHIFT) + 1):
        for tc in range(cs.start >> TILE_SHIFT, ((cs.stop - 1) >> TILE_SHIFT) + 1):
            slot = int(tiles[tr, tc])
            if slot == 0:
                continue
            r0, c0 = max(rs.start, tr << TILE_SHIFT), max(cs.start, tc << TILE_SHIFT)
            r1, c1 = min(rs.stop, (tr + 1) << TILE_SHIFT), min(cs.stop, (tc + 1) << TILE_SHIFT)
            yield (slot, slice(r0 & TILE_MASK, r0 - (tr << TILE_SHIFT) + (r1 - r0)),
                   slice(c0 & TILE_MASK, c0 - (tc << TILE_SHIFT) + (c1 - c0)),
                   slice(r0 - rs.start, r1 - rs.start), slice(c0 - cs.start, c1 - cs.start))


def obstacle_keys(obstacles: ShapeSet) -> list[tuple[bytes, bytes, bytes]]:
    """One key per obstacle of the set, its shape's bytes (vertices, disc centre and radius): equal keys,
    equal shapes (what :meth:`ClearanceField.build`'s per-obstacle patches are cached by)."""
    out = []
    for k in range(obstacles.n):
        one = obstacles.subset(np.array([k]))
        out.append((one.verts.tobytes(), one.disc_c.tobytes(), one.disc_r.tobytes()))
    return out


def _obstacle_part(tiles: np.ndarray, near: list, cap_m: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The obstacle part of a field with its own tile index: ``(obstacle, obstacle_tiles, reached)``,
    ``obstacle`` ``(2 + len(reached), TILE, TILE)`` (slot 0 the zero tile, 0; slot 1 the cap; then the
    tiles of ``tiles``' slots ``reached``, in order, the least of the patches ``near`` ((rows, cols,
    distances) of one obstacle each) and the cap), ``obstacle_tiles`` ``(nty, ntx)``."""
    hit = np.zeros(int(tiles.max()) + 1, bool)
    for rs, cs, _ in near:
        for slot, *_ in _tile_windows(tiles, rs, cs):
            hit[slot] = True
    hit[0] = False
    reached = np.flatnonzero(hit)
    own = np.ones(len(hit), np.int64)             # an on-road tile no obstacle reaches: the cap tile
    own[0] = 0
    own[reached] = 2 + np.arange(len(reached))
    obst = np.full((2 + len(reached), TILE, TILE), cap_m, np.float64)
    obst[0] = 0.0                                 # the zero tile: off the area, blocked
    for rs, cs, d in near:
        for slot, tr, tc, wr, wc in _tile_windows(tiles, rs, cs):
            o = obst[own[slot]]
            np.minimum(o[tr, tc], d[wr, wc], out=o[tr, tc])
    return obst, own[tiles], reached


def _tile_dense(a: np.ndarray, spec: GridSpec) -> tuple[np.ndarray, np.ndarray]:
    """A dense ``(ny, nx)`` array as tiles, every tile allocated: ``(tiles, (1 + nty * ntx, TILE, TILE))``."""
    nty, ntx = tile_counts(spec)
    tiles = np.arange(1, 1 + nty * ntx, dtype=np.int64).reshape(nty, ntx)
    out = np.zeros((1 + nty * ntx, TILE, TILE), np.float64)
    pad = np.zeros((nty * TILE, ntx * TILE))
    pad[:spec.ny, :spec.nx] = a
    out[1:] = pad.reshape(nty, TILE, ntx, TILE).transpose(0, 2, 1, 3).reshape(-1, TILE, TILE)
    return tiles, out


#: how far [m] a shared road-edge tile may differ from the one an ego computes itself and still be shared
#: (:class:`EdgeTiles`): the cell centres of grids with other origins on one lattice differ in their last
#: bits, and so do the distances computed from them (measured: at most a few 1e-13 m)
SHARE_TOL_M = 1e-9
#: the most tiles an :class:`EdgeTiles` holds (its array is reserved, not filled: 8 KiB a tile of address
#: space, memory only for the tiles written)
POOL_MAX_TILES = 1 << 17


class EdgeTiles:
    """The road-edge tiles of many egos' fields on one network, held once: a fleet's egos each plan on
    their own route's corridor and box, whose road-edge fields (:func:`_edge_field`) agree wherever
    their drivable areas do, which along shared streets is most of each.

    The fields built with it (:meth:`ClearanceField.build`'s ``pool``) lie on one lattice of tiles
    (:meth:`covering`: a field's grid starts on a tile corner of the lattice, its box widened to it by
    less than a tile on the low sides), and read their road edge and their ``dist`` from :attr:`data`,
    one array: each field computes its road edge as it would alone, then keeps of every tile the copy
    the pool already holds at that place of the lattice when it equals its own to :data:`SHARE_TOL_M`,
    else adds its own (:meth:`adopt`); a tile goes when the last field reading it has gone. The tiles
    obstacles reach (``dist`` below the road edge) are each field's own, in the same array.

    :attr:`data` is reserved at its full size (``capacity`` tiles, zeros: the pages are the system's
    until written), so the fields' arrays never move; when it is full a field is built on its own
    arrays, as without a pool."""

    def __init__(self, x0: float, y0: float, cell_m: float, capacity: int) -> None:
        self.x0, self.y0, self.cell = float(x0), float(y0), float(cell_m)
        self.span = TILE * self.cell
        self.capacity = int(max(capacity, 2))
        self.data = np.zeros((self.capacity, TILE, TILE), np.float64)   # slot 0: the zero tile
        self._next = 1                       # slots below are in use or on the free list
        self._free: list[int] = []
        self._freed: collections.deque = collections.deque()   # released by finalisers, any thread
        self._refs = np.zeros(self.capacity, np.int32)         # fields' road edges reading each slot
        self._place: dict[int, tuple[int, int]] = {}           # a shared slot's lattice tile
        self._at: dict[tuple[int, int], list[int]] = {}        # lattice tile -> its shared slots
        self._lock = threading.Lock()
        self.shared = 0                      # tiles a field took from the pool instead of adding its own
        self.worst_m = 0.0                   # the largest difference [m] of such a tile from the field's own

    @staticmethod
    def for_bounds(bounds: tuple[float, float, float, float], cell_m: float,
                   max_tiles: int = POOL_MAX_TILES) -> EdgeTiles:
        """A pool for the fields of a network within ``bounds`` (x0, y0, x1, y1) [m]: four tiles for
        each tile of the bounds (variants where areas differ, and obstacle tiles), at most ``max_tiles``."""
        span = TILE * cell_m
        n = (math.ceil((bounds[2] - bounds[0]) / span) + 2) * (math.ceil((bounds[3] - bounds[1]) / span) + 2)
        return EdgeTiles(bounds[0] - span, bounds[1] - span, cell_m, min(4 * n + 64, max_tiles))

    def covering(self, xmin: float, ymin: float, xmax: float, ymax: float) -> GridSpec:
        """:meth:`GridSpec.covering` of the box from the lattice's tile corner at or below its lower-left one."""
        kx = math.floor((xmin - self.x0) / self.span)
        ky = math.floor((ymin - self.y0) / self.span)
        x0, y0 = self.x0 + kx * self.span, self.y0 + ky * self.span
        return GridSpec(x0, y0, self.cell, max(1, math.ceil((xmax - x0) / self.cell)),
                        max(1, math.ceil((ymax - y0) / self.cell)))

    def origin_tile(self, spec: GridSpec) -> tuple[int, int] | None:
        """The lattice tile ``(row, col)`` of ``spec``'s first tile; None when it is not on the lattice."""
        if spec.cell != self.cell:
            return None
        kx, ky = round((spec.x0 - self.x0) / self.span), round((spec.y0 - self.y0) / self.span)
        if abs(self.x0 + kx * self.span - spec.x0) > 1e-6 or abs(self.y0 + ky * self.span - spec.y0) > 1e-6:
            return None
        return ky, kx

    @property
    def tiles_in_use(self) -> int:
        """Slots [-] holding a tile (the zero tile's included)."""
        with self._lock:
            self._drain()
            return self._next - len(self._free)

    def _drain(self) -> None:
        while self._freed:
            kind, slots = self._freed.popleft()
            for s in slots:
                s = int(s)
                if kind == "edge":
                    self._refs[s] -= 1
                    if self._refs[s] > 0:
                        continue
                    at = self._at.get(self._place.pop(s))
                    if at is not None and s in at:
                        at.remove(s)
                self._free.append(s)

    def _alloc(self, n: int) -> np.ndarray | None:
        """``n`` free slots (under the lock), None when the pool has not that many."""
        self._drain()
        if n > len(self._free) + self.capacity - self._next:
            return None
        take = [self._free.pop() for _ in range(min(n, len(self._free)))]
        rest = n - len(take)
        out = np.array(take + list(range(self._next, self._next + rest)), np.int64)
        self._next += rest
        return out

    def adopt(self, spec: GridSpec, tiles: np.ndarray, edge: np.ndarray) -> np.ndarray | None:
        """The road edge ``edge`` (slots of ``tiles``, as :func:`_edge_field` made it on ``spec``) in the
        pool: the tile index of its tiles in :attr:`data` (each the pool's copy where it equals this one to
        :data:`SHARE_TOL_M`, else this one, added); None when ``spec`` is off the lattice or the pool is
        full. The slots are released when the returned index is garbage."""
        org = self.origin_tile(spec)
        if org is None:
            return None
        tr, tc = np.nonzero(tiles)
        own = tiles[tr, tc]
        out = np.zeros_like(tiles)
        with self._lock:
            self._drain()                    # (a slot whose last field has gone is no candidate)
            new = []
            for k in range(len(own)):
                key = (int(tr[k]) + org[0], int(tc[k]) + org[1])
                v = edge[own[k]]
                got, diff = 0, 0.0
                for s in self._at.get(key, ()):
                    diff = float(np.abs(self.data[s] - v).max())
                    if diff <= SHARE_TOL_M:
                        got = s
                        break
                if got:
                    self.shared += 1
                    self.worst_m = max(self.worst_m, diff)
                    self._refs[got] += 1
                    out[tr[k], tc[k]] = got
                else:
                    new.append(k)
            slots = self._alloc(len(new))
            if slots is None:
                for s in out[out > 0]:
                    self._refs[s] -= 1      # nothing was taken: the counts as before
                return None
            for k, s in zip(new, slots):
                key = (int(tr[k]) + org[0], int(tc[k]) + org[1])
                self.data[s] = edge[own[k]]
                self._refs[s] = 1
                self._place[int(s)] = key
                self._at.setdefault(key, []).append(int(s))
                out[tr[k], tc[k]] = s
        weakref.finalize(out, self._freed.append, ("edge", out[out > 0].copy()))
        return out

    def own_tiles(self, n: int) -> np.ndarray | None:
        """``n`` slots of :attr:`data` for one field's own tiles (not shared); None when the pool is full.
        The caller ties them to an object with :meth:`release_with`."""
        with self._lock:
            return self._alloc(n)

    def release_with(self, obj: object, slots: np.ndarray) -> None:
        """Free ``slots`` (of :meth:`own_tiles`) when ``obj`` is garbage."""
        weakref.finalize(obj, self._freed.append, ("own", np.asarray(slots).copy()))


@dataclass(frozen=True)
class ClearanceField:
    """Distance [m] from each fine cell centre to static obstacles and the road boundary (capped).

    The arrays are stored in tiles of ``TILE x TILE`` cells, ``(slots, TILE, TILE)``: ``tiles (nty, ntx)``
    gives each tile of the grid its slot, 0 for the shared zero tile (no cell centre of the drivable
    area in it: everything there reads 0, blocked). So a field along a 2 km route holds the road's
    cells, not its bounding box's. :meth:`dense` and :meth:`window` give ordinary ``(rows, cols)``
    arrays; given ``(ny, nx)`` arrays and no ``tiles`` the field tiles them itself (every tile kept).

    ``edge`` is read through ``tiles``; ``dist`` through ``dist_tiles`` where given, else ``tiles``.
    :meth:`build` gives ``dist`` its own index: ``dist`` differs from the road edge only where an
    obstacle comes within the cap, so its array is the road edge's tiles followed by one tile for
    each tile an obstacle reaches, and ``edge`` is a view of its first part (one array per field,
    not a road-edge array and a copy of it). ``obstacle`` has its own index where
    ``obstacle_tiles`` is given (:meth:`build`'s): slot 0 the zero tile, slot 1 one tile at the cap
    for every on-road tile no obstacle reaches within the cap, the others one tile each where one
    does; a street's parked cars touch a few tiles of its corridor, so the obstacle part holds
    those, not a copy of the whole field. :meth:`part` reads one part as a field,
    :meth:`obstacle_slots` and :meth:`dist_slots` give those parts in ``tiles``' layout.
    """

    spec: GridSpec
    dist: np.ndarray      # (slots, TILE, TILE) float, min of the two below (slots of ``dist_index``)
    obstacle: np.ndarray  # (slots, TILE, TILE) float, exact distance to the nearest static obstacle (capped)
    cap_m: float
    edge: np.ndarray | None = None   # (slots, TILE, TILE) float, distance to the road edge (capped), None: not kept
    tiles: np.ndarray | None = None  # (nty, ntx) int64: each tile's slot (0: the zero tile)
    obstacle_tiles: np.ndarray | None = None   # (nty, ntx) int64: each tile's slot in ``obstacle``; None: ``tiles``
    dist_tiles: np.ndarray | None = None       # (nty, ntx) int64: each tile's slot in ``dist``; None: ``tiles``

    def __post_init__(self) -> None:
        if self.tiles is None:   # dense (ny, nx) arrays: tile them, every tile allocated
            if self.obstacle_tiles is not None or self.dist_tiles is not None:
                raise ValueError("ClearanceField: obstacle_tiles or dist_tiles without tiles")
            for name in ("dist", "obstacle", "edge"):
                a = getattr(self, name)
                if a is not None:
                    t, v = _tile_dense(np.asarray(a, np.float64), self.spec)
                    object.__setattr__(self, name, v)
            object.__setattr__(self, "tiles", t)

    @property
    def cells_allocated(self) -> int:
        """Cells [-] of the grid's allocated tiles (the zero tile's included): what ``edge`` holds of this field."""
        t = self.tile_slots
        return (len(np.unique(t[t > 0])) + 1) * TILE_CELLS

    def with_values(self, dist: np.ndarray, obstacle: np.ndarray, edge: np.ndarray | None) -> ClearanceField:
        """A field on the same grid and tiles with other values (``dist`` and ``edge`` in this field's
        tiled layout, ``tiles``, ``obstacle`` in its obstacle part's: :attr:`obstacle_index`)."""
        return ClearanceField(self.spec, dist, obstacle, self.cap_m, edge, self.tiles, self.obstacle_tiles)

    @property
    def dist_index(self) -> np.ndarray:
        """The tile index of ``dist`` (its own, or ``tiles``)."""
        return self.tile_slots if self.dist_tiles is None else self.dist_tiles

    def dist_slots(self) -> np.ndarray:
        """``dist`` in ``tiles``' layout, ``(slots, TILE, TILE)`` like ``edge`` (allocates it when ``dist``
        has its own index)."""
        if self.dist_tiles is None:
            return self.dist
        return _in_layout(self.dist, self.tile_slots, self.dist_tiles)

    @property
    def obstacle_index(self) -> np.ndarray:
        """The tile index of ``obstacle`` (its own, or ``tiles``)."""
        return self.tile_slots if self.obstacle_tiles is None else self.obstacle_tiles

    def obstacle_slots(self) -> np.ndarray:
        """``obstacle`` in ``tiles``' layout, ``(slots, TILE, TILE)`` like ``dist`` (allocates it when the
        obstacle part has its own index)."""
        if self.obstacle_tiles is None:
            return self.obstacle
        return _in_layout(self.obstacle, self.tile_slots, self.obstacle_tiles)

    def part(self, which: str) -> ClearanceField:
        """A field reading one of the arrays (``"dist"``, ``"obstacle"``, ``"edge"``) as its whole
        value (lookups of the obstacles or the road edge alone)."""
        a = getattr(self, which)
        if a is None:
            raise ValueError(f"ClearanceField.part: the field keeps no {which!r}")
        return ClearanceField(self.spec, a, a, self.cap_m, a, self._index_of(which))

    def _index_of(self, which: str) -> np.ndarray:
        return self.obstacle_index if which == "obstacle" else (self.dist_index if which == "dist" else self.tile_slots)

    def window(self, rs: slice, cs: slice, which: str = "dist") -> np.ndarray:
        """``(rows, cols)`` array of the cells in the row and column slices (within the field) of one of
        the arrays (``"dist"``, ``"obstacle"``, ``"edge"``)."""
        a = getattr(self, which)
        out = np.zeros((max(rs.stop - rs.start, 0), max(cs.stop - cs.start, 0)))
        if out.size:
            for slot, tr, tc, wr, wc in _tile_windows(self._index_of(which), rs, cs):
                out[wr, wc] = a[slot, tr, tc]
        return out

    @property
    def tile_slots(self) -> np.ndarray:
        """``tiles`` as set by the constructor (never None once built)."""
        assert self.tiles is not None
        return self.tiles

    def dense(self, which: str = "dist") -> np.ndarray:
        """The whole ``(ny, nx)`` array of ``which`` (tests and small fields: this allocates the bounding box)."""
        return self.window(slice(0, self.spec.ny), slice(0, self.spec.nx), which)

    def cell_index(self, r: np.ndarray, c: np.ndarray) -> np.ndarray:
        """Indices into the flat ``dist`` (:attr:`flat`) of cells ``(r, c)`` (in the field)."""
        return tile_cells(self.dist_index, self.spec.nx, r, c)

    @staticmethod
    def build(area: DrivableArea, obstacles: ShapeSet, cell_m: float, cap_m: float,
              bbox: tuple[float, float, float, float] | None = None, cache: dict | None = None,
              pool: EdgeTiles | None = None) -> ClearanceField:
        """Field over ``bbox`` (default: the drivable area's bounds) at ``cell_m``.

        Only the tiles holding a centre of the drivable area are computed and stored; the values
        there are those of the whole box's raster and EDT, bit for bit.
        ``cache`` (a dict the caller keeps) holds the road-edge field and each obstacle's
        distance patch, so rebuilding after a few obstacles changed recomputes only theirs.
        ``pool`` (of the same cell): the grid starts on its lattice and the road edge, and the tiles
        obstacles reach, are held in its array (:class:`EdgeTiles`; its road-edge values equal this
        field's own build on that grid to :data:`SHARE_TOL_M`).
        """
        if bbox is None:
            bbox = area.bounds()
        xmin, ymin, xmax, ymax = bbox
        if pool is not None and pool.cell != cell_m:
            pool = None
        if pool is None:
            spec = GridSpec.covering(xmin - cell_m, ymin - cell_m, xmax + cell_m, ymax + cell_m, cell_m)
        else:
            spec = pool.covering(xmin - cell_m, ymin - cell_m, xmax + cell_m, ymax + cell_m)
        cache = {} if cache is None else cache
        field_key = (spec, cap_m, id(area), id(pool))
        if cache.get("key") != field_key:
            cache.clear()
            tiles, edge = _edge_field(area, spec, cap_m)
            held = pool.adopt(spec, tiles, edge) if pool is not None else None
            if held is not None:
                assert pool is not None
                tiles, edge = held, pool.data
            cache.update(key=field_key, tiles=tiles, edge=edge, patches={}, pool=pool if held is not None else None)
        patches: dict = cache["patches"]
        tiles, edge = cache["tiles"], cache["edge"]
        xs, ys = spec.centres()
        near = []                          # the patches of the obstacles that reach an allocated tile
        used = set()
        for k, key in enumerate(obstacle_keys(obstacles)):
            used.add(key)
            if key not in patches:
                cx, cy = obstacles.centre[k]
                reach = obstacles.radius[k] + cap_m
                rs, cs = spec.window(cx - reach, cy - reach, cx + reach, cy + reach)
                patch = None
                if rs.stop > rs.start and cs.stop > cs.start and any(True for _ in _tile_windows(tiles, rs, cs)):
                    gx, gy = np.meshgrid(xs[cs], ys[rs])
                    pts = np.stack([gx.ravel(), gy.ravel()], -1)
                    one = obstacles.subset(np.array([k]))
                    patch = (rs, cs, one.distance_to_points(pts)[:, 0].reshape(gx.shape))
                patches[key] = patch
            if patches[key] is not None:
                near.append(patches[key])
        for key in [k for k in patches if k not in used]:   # obstacles that have gone
            del patches[key]
        obst, obst_tiles, reached = _obstacle_part(tiles, near, cap_m)
        # the road edge as _edge_field made it: at most cap_m (its upper bound is capped) and 0 on the
        # border (the border is off its mask), so it is the field's edge as it is, shared with the cache;
        # where no obstacle reaches, dist is that edge: one array, the road edge's tiles and then the
        # tiles obstacles reach, and the edge (in the cache too) a view of its first part, so that the
        # field and the cache hold one copy of the road edge
        if not len(reached):
            return ClearanceField(spec, edge, obst, float(cap_m), edge, tiles, obst_tiles)
        held_by: EdgeTiles | None = cache.get("pool")
        if held_by is not None:   # the tiles obstacles reach: this field's own, in the pool's array
            slots = held_by.own_tiles(len(reached))
            if slots is not None:
                held_by.data[slots] = np.minimum(obst[2:], edge[reached])
                dist_tiles = tiles.copy()
                hit = np.isin(tiles, reached)
                dist_tiles[hit] = slots[np.searchsorted(reached, tiles[hit])]
                held_by.release_with(dist_tiles, slots)
                return ClearanceField(spec, edge[:], obst, float(cap_m), edge, tiles, obst_tiles, dist_tiles)
            tiles, edge = _own_copy(tiles, edge)   # the pool is full: this field on its own arrays
            cache.update(tiles=tiles, edge=edge, pool=None)
            obst, obst_tiles, reached = _obstacle_part(tiles, near, cap_m)
        n = edge.shape[0]
        both = np.empty((n + len(reached), TILE, TILE), np.float64)
        both[:n] = edge
        np.minimum(obst[2:], edge[reached], out=both[n:])
        own = np.arange(n, dtype=np.int64)
        own[reached] = n + np.arange(len(reached))
        edge = both[:n]
        cache["edge"] = edge
        return ClearanceField(spec, both, obst, float(cap_m), edge, tiles, obst_tiles, own[tiles])

    def lookup(self, xy: np.ndarray) -> np.ndarray:
        """Lower bound [m] on the clearance of points ``(..., 2)``: ``d(c) - |p - c|``.

        ``c`` is the centre of the cell holding ``p``; points outside the field
        read the border cells, which are 0.
        """
        return self.lookup_xy(xy[..., 0], xy[..., 1])

    def lookup_xy(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """:meth:`lookup` with the coordinates in two arrays (broadcast together)."""
        x, y = np.broadcast_arrays(np.asarray(x, np.float64), np.asarray(y, np.float64))
        s = self.spec
        out = np.empty(x.shape)
        _lookup_many(self.flat, self.dist_tiles_flat, s.x0, s.y0, 1.0 / s.cell, s.cell, s.nx, s.ny, x.reshape(-1),
                     y.reshape(-1), out.reshape(-1))
        return out

    @property
    def flat(self) -> np.ndarray:
        """``dist`` as one C-contiguous row (what the kernels read, see :func:`field_lookup`, with
        :attr:`dist_tiles_flat`)."""
        return _flat_view(self.dist)

    @property
    def edge_flat(self) -> np.ndarray:
        """The road-edge field alone (``edge``, or ``dist`` when it is not kept) as one row."""
        return _flat_view(self.dist if self.edge is None else self.edge)

    @property
    def tiles_flat(self) -> np.ndarray:
        """The tile index as one C-contiguous int64 row (the kernels' ``tiles``; ``edge``'s)."""
        return np.ascontiguousarray(self.tiles, np.int64).reshape(-1)

    @property
    def dist_tiles_flat(self) -> np.ndarray:
        """``dist``'s tile index (:attr:`dist_index`) as one C-contiguous int64 row."""
        return np.ascontiguousarray(self.dist_index, np.int64).reshape(-1)


def _in_layout(a: np.ndarray, tiles: np.ndarray, other: np.ndarray) -> np.ndarray:
    """``a`` (read through the index ``other``) in the layout of ``tiles``: slot ``s`` of the result holds
    the tile that has slot ``s`` in ``tiles``. On a pool's index (slots spread over its array) the result
    is the pool's length but zeros (pages never written) except at this field's slots."""
    sm = _slot_map(tiles, other)
    used = np.unique(tiles[tiles > 0])
    if len(sm) <= 2 * len(used) + 64:
        return a[sm]
    out = np.zeros((len(sm), TILE, TILE), a.dtype)
    out[used] = a[sm[used]]
    return out


def _own_copy(tiles: np.ndarray, data: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The tiles of index ``tiles`` in ``data`` (a pool's) as an index and array of their own, in row-major order."""
    on = tiles > 0
    out = np.zeros_like(tiles)
    out[on] = np.arange(1, int(on.sum()) + 1)
    own = np.zeros((int(on.sum()) + 1, TILE, TILE), np.float64)
    own[1:] = data[tiles[on]]
    return out, own


def _slot_map(tiles: np.ndarray, other: np.ndarray) -> np.ndarray:
    """Per slot of ``tiles``, the slot the same tile has in another index ``other`` (0 for the zero tile)."""
    on = tiles > 0
    own = np.zeros(int(tiles.max(initial=0)) + 1, np.int64)
    own[tiles[on]] = other[on]
    return own


def _flat_view(a: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(a, np.float64).reshape(-1)


@kernel
def field_lookup(flat: np.ndarray, tiles: np.ndarray, x0: float, y0: float, inv: float, cell: float, nx: int,
                 ny: int, x: float, y: float) -> float:
    """:meth:`ClearanceField.lookup` of one point in a compiled loop: ``flat`` the field's values as
    one row, ``tiles`` its tile index (:attr:`ClearanceField.tiles_flat`), ``(x0, y0)`` its lower-left
    corner, ``inv = 1 / cell``; ``nx`` by ``ny`` cells."""
    fx = (x - x0) * inv
    fy = (y - y0) * inv
    ci = int(math.floor(fx))
    ri = int(math.floor(fy))
    ci = 0 if ci < 0 else (nx - 1 if ci > nx - 1 else ci)
    ri = 0 if ri < 0 else (ny - 1 if ri > ny - 1 else ri)
    dx = fx - ci - 0.5
    dy = fy - ri - 0.5
    return flat[tile_cell(tiles, nx, ri, ci)] - math.sqrt(dx * dx + dy * dy) * cell


@kernel
def _lookup_many(flat: np.ndarray, tiles: np.ndarray, x0: float, y0: float, inv: float, cell: float, nx: int, ny: int,
                 xs: np.ndarray, ys: np.ndarray, out: np.ndarray) -> None:
    """:func:`field_lookup` of every point ``(xs[i], ys[i])`` into ``out[i]``."""
    for i in range(len(xs)):
        out[i] = field_lookup(flat, tiles, x0, y0, inv, cell, nx, ny, xs[i], ys[i])
