"""The numba kernels of the Hybrid A* (:mod:`~sumo_acodwa.planning.hybrid_astar`): the pose check,
the arc check, the 2D heuristic's Dijkstra, the lane term and the search loop.

The pose check ``pose_free`` (the clearance of the rectangle against the field,
a lower bound, against ``margin``): ``n`` points on the long axis give
``min d_k - outer`` (discs covering the rectangle): free if that is above the
margin; blocked if ``min d_k - inner`` (discs inside the rectangle) plus the
lookup error is below it; else the footprint's boundary points (0.1 m apart)
decide, ``sqrt(m^2 - s^2/4) >= margin``, valid because ``min d_k > rho`` rules out
an obstacle wholly inside the rectangle (every interior point farther than the
margin from the boundary lies within ``rho = hypot(step / 2, w / 2 - margin)``
of an axis point). ``benchmarks/bench_hybrid.py`` times it on ``scenarios/corridor_dense``;
it makes a per-heading C-space unnecessary.

Every kernel is a :func:`~sumo_acodwa.jit.kernel` (cached, ``nogil``; the per-sample tests also inlined
into their callers, :func:`_inline`): a planner running
in a worker thread does not hold up the control loop (:mod:`~sumo_acodwa.planning.replan`).
"""

from __future__ import annotations

import heapq
import math
import time
import warnings
from collections.abc import Callable
from typing import TypeAlias

import numba
import numpy as np
from numba import objmode
from numba.core.errors import NumbaWarning

from sumo_acodwa.jit import kernel
from sumo_acodwa.planning.analytic import advance, shortest_curve
from sumo_acodwa.planning.raster import TILE, TILE_CELLS, TILE_MASK, TILE_SHIFT, tile_cell

# ``search`` reads the clock in object mode (taking the GIL for that moment only): at its start and,
# with a time limit, every 512 expansions; numba warns about it at compilation
warnings.filterwarnings("ignore", message="Code running in object mode won't allow parallel", category=NumbaWarning)

#: a tiled array as the kernels read it: its flat values and its geometry (x0, y0, cell, nx, ny, tile slots...,
#: :attr:`~sumo_acodwa.planning.grid.TiledArray.geometry`)
Tiled: TypeAlias = "tuple[np.ndarray, np.ndarray]"
#: the pose check's footprint: the axis points' offsets (n,) and (outer, inner, rho, boundary threshold, margin,
#: half length, half width, sample spacing, clearance reach)
Footprint: TypeAlias = "tuple[np.ndarray, np.ndarray]"
#: the obstacles in a bucket grid (:func:`~sumo_acodwa.planning.hybrid_astar.exact_buckets`): verts (P, V, 2),
#: nverts (P,), discs (D, 3), the bucket grid (5,), bucket starts, items
Buckets: TypeAlias = "tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]"
#: the exact check: (whether it decides, the road-edge field (flat), the obstacles' buckets)
Exact: TypeAlias = "tuple[bool, np.ndarray, Buckets]"
#: the lane raster (:func:`~sumo_acodwa.planning.hybrid_astar.lane_kernel_args`): use, direction (N,),
#: on_route (N,) (the route state, lanes.OFF_ROUTE / ON_ROUTE / ROUTE_END), its grid, the weights, the slack (N,)
Lanes: TypeAlias = "tuple[bool, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]"


def _inline(fn: Callable) -> Callable:
    """A kernel (:func:`~sumo_acodwa.jit.kernel`) that numba also inlines into the kernels calling it, its
    IR in theirs: the pose and lane tests run at every sample of every arc, and as calls each took and
    dropped a reference to each of the dozen arrays it is passed (numba's atomic reference counts: with
    these tests as calls, 60 % of the search's CPU time by ``perf``). Inlined, the first route on
    ``corridor_dense`` takes 0.93 s instead of 1.16, the same search bit for bit. Of the larger kernels only
    :func:`_successor` (one call site, in :func:`search`, about 25 arrays passed at each of the search's
    successors): the search on ``corridor_very_dense`` (``benchmarks/bench_hybrid.py``) takes 10-30 %
    less CPU, the same expansions, its machine code 2.3 MB instead of 2.0. With the arc check inlined
    too, the code grows to 5.7 MB and a run's peak memory by 13 MB."""
    try:
        return numba.njit(cache=True, nogil=True, inline="always")(fn)
    except RuntimeError:   # numba: "cannot cache function ...: no locator available"
        return numba.njit(nogil=True, inline="always")(fn)


@_inline
def _lookup(flat: np.ndarray, g: np.ndarray, px: float, py: float) -> float:
    """Lower bound on the clearance of a point (as ClearanceField.lookup_xy); g = x0, y0, cell, nx, ny and
    then the field's tile index (``ClearanceField.tiles_flat``, as floats)."""
    cell = g[2]
    nx = int(g[3])
    ny = int(g[4])
    fx = (px - g[0]) / cell
    fy = (py - g[1]) / cell
    ci = int(math.floor(fx))
    ri = int(math.floor(fy))
    ci = 0 if ci < 0 else (nx - 1 if ci > nx - 1 else ci)
    ri = 0 if ri < 0 else (ny - 1 if ri > ny - 1 else ri)
    dx = fx - ci - 0.5
    dy = fy - ri - 0.5
    ntx = (nx + TILE_MASK) >> TILE_SHIFT
    k = (int(g[5 + (ri >> TILE_SHIFT) * ntx + (ci >> TILE_SHIFT)]) * TILE_CELLS + ((ri & TILE_MASK) << TILE_SHIFT)
         + (ci & TILE_MASK))
    return flat[k] - math.sqrt(dx * dx + dy * dy) * cell


@kernel
def _seg_dist(px: float, py: float, ax: float, ay: float, bx: float, by: float) -> float:
    ex = bx - ax
    ey = by - ay
    L2 = ex * ex + ey * ey
    t = 0.0 if L2 < 1e-18 else ((px - ax) * ex + (py - ay) * ey) / L2
    t = 0.0 if t < 0.0 else (1.0 if t > 1.0 else t)
    dx = px - ax - t * ex
    dy = py - ay - t * ey
    return math.sqrt(dx * dx + dy * dy)


@kernel
def _rect_part_dist(rc: np.ndarray, c: float, s: float, pv: np.ndarray, nv: int) -> float:
    """Exact distance between a rectangle (corners rc (4, 2), axes cos/sin) and a convex part (pv[:nv]); 0 on overlap."""
    sep = False
    for a in range(2 + nv):
        if a == 0:
            nx_, ny_ = c, s
        elif a == 1:
            nx_, ny_ = -s, c
        else:
            i = a - 2
            j = (i + 1) % nv
            ex = pv[j, 0] - pv[i, 0]
            ey = pv[j, 1] - pv[i, 1]
            ln = math.sqrt(ex * ex + ey * ey)
            if ln < 1e-9:
                continue
            nx_, ny_ = ey / ln, -ex / ln
        rmin, rmax = 1e18, -1e18
        for k in range(4):
            v = rc[k, 0] * nx_ + rc[k, 1] * ny_
            rmin = min(rmin, v)
            rmax = max(rmax, v)
        pmin, pmax = 1e18, -1e18
        for k in range(nv):
            v = pv[k, 0] * nx_ + pv[k, 1] * ny_
            pmin = min(pmin, v)
            pmax = max(pmax, v)
        if pmax <= rmin or pmin >= rmax:
            sep = True
            break
    if not sep:
        return 0.0
    d = 1e18
    for k in range(4):
        for i in range(nv):
            j = (i + 1) % nv
            d = min(d, _seg_dist(rc[k, 0], rc[k, 1], pv[i, 0], pv[i, 1], pv[j, 0], pv[j, 1]))
    for i in range(nv):
        for k in range(4):
            kk = (k + 1) % 4
            d = min(d, _seg_dist(pv[i, 0], pv[i, 1], rc[k, 0], rc[k, 1], rc[kk, 0], rc[kk, 1]))
    return d


@kernel
def _exact_clear(ex: Buckets, x: float, y: float, th: float, hl: float, hw: float, margin: float) -> bool:
    """Whether the rectangle keeps ``margin`` from every obstacle part and disc, exactly (bucket grid ``ex``)."""
    verts, nverts, discs, bg, bstart, bitems = ex
    c = math.cos(th)
    s = math.sin(th)
    rc = np.empty((4, 2))
    for k in range(4):
        a = hl if (k == 0 or k == 3) else -hl
        b = hw if k < 2 else -hw
        rc[k, 0] = x + c * a - s * b
        rc[k, 1] = y + s * a + c * b
    ext = abs(c) * hl + abs(s) * hw + margin
    eyt = abs(s) * hl + abs(c) * hw + margin
    nbx = int(bg[3])
    nby = int(bg[4])
    c0 = max(0, int(math.floor((x - ext - bg[0]) / bg[2])))
    c1 = min(nbx - 1, int(math.floor((x + ext - bg[0]) / bg[2])))
    r0 = max(0, int(math.floor((y - eyt - bg[1]) / bg[2])))
    r1 = min(nby - 1, int(math.floor((y + eyt - bg[1]) / bg[2])))
    for r in range(r0, r1 + 1):
        for cc in range(c0, c1 + 1):
            b = r * nbx + cc
            for q in range(bstart[b], bstart[b + 1]):
                item = bitems[q]
                if item >= 0:
                    if _rect_part_dist(rc, c, s, verts[item], nverts[item]) < margin:
                        return False
                else:
                    dd = discs[-item - 1]
                    dx = dd[0] - x
                    dy = dd[1] - y
                    lx = abs(c * dx + s * dy) - hl
                    ly = abs(-s * dx + c * dy) - hw
                    out = math.hypot(max(lx, 0.0), max(ly, 0.0)) + min(max(lx, ly), 0.0)
                    if out - dd[2] < margin:
                        return False
    return True


@_inline
def _axis_min(flat: np.ndarray, g: np.ndarray, offs: np.ndarray, x: float, y: float, c: float, s: float) -> float:
    """The smallest field value at the points ``offs`` along the car's long axis."""
    D = 1e18
    for k in range(offs.shape[0]):
        D = min(D, _lookup(flat, g, x + c * offs[k], y + s * offs[k]))
    return D


@_inline
def _boundary_clear(flat: np.ndarray, g: np.ndarray, bnd: np.ndarray, bthr: float, x: float, y: float, c: float,
                    s: float) -> bool:
    """Whether every boundary point of the footprint reads at least ``bthr`` on the field."""
    for k in range(bnd.shape[0]):
        bx = bnd[k, 0]
        by = bnd[k, 1]
        if _lookup(flat, g, x + c * bx - s * by, y + s * bx + c * by) < bthr:
            return False
    return True


@kernel
def footprint_bound(flat: np.ndarray, g: np.ndarray, offs: np.ndarray, outer: float, half_step: float, hw: float,
                    bnd: np.ndarray, spacing: float, x: float, y: float, th: float) -> float:
    """The rectangle's clearance on the field (a lower bound on the true one wherever the field's
    cell values are never above the true distance): the better of two bounds. The axis discs':
    ``min d_k - outer``. The boundary points' (``bnd``, ``spacing`` apart): ``sqrt(m^2 - spacing^2 / 4)``
    for their least reading ``m`` (every point of a side lies within ``spacing / 2`` of two of them),
    valid only when ``min d_k > rho = hypot(half_step, hw - bb)`` rules out an obstacle wholly inside
    the rectangle (its points lie deeper than ``bb`` inside, so within ``rho`` of an axis point).
    :func:`pose_free` accepts a pose only when this reaches the margin (its ``rho`` is that of the
    margin, never below this one), and the path's final check
    (:func:`~sumo_acodwa.planning.hybrid_astar.path_clearance`) reads this same bound."""
    c = math.cos(th)
    s = math.sin(th)
    D = _axis_min(flat, g, offs, x, y, c, s)
    lb = D - outer
    m = 1e18
    for k in range(bnd.shape[0]):
        bx = bnd[k, 0]
        by = bnd[k, 1]
        m = min(m, _lookup(flat, g, x + c * bx - s * by, y + s * bx + c * by))
    bb = math.sqrt(max(m * m - 0.25 * spacing * spacing, 0.0)) if m > 0.0 else m
    if D <= math.hypot(half_step, max(hw - bb, 0.0)):
        return lb
    return max(lb, bb)


@_inline
def pose_free(flat: np.ndarray, g: np.ndarray, offs: np.ndarray, outer: float, inner: float, rho: float, bnd: np.ndarray,
              bthr: float, margin: float, x: float, y: float, th: float, use_exact: bool, eflat: np.ndarray, ex: Buckets,
              hl: float, hw: float) -> tuple[bool, float]:
    """(free, lb): whether the rectangle keeps ``margin``, and its axis-disc bound ``lb``.

    The field's part is :func:`footprint_bound` >= ``margin``, tested cheaply: the axis discs first,
    then the boundary points against ``bthr = sqrt(margin^2 + spacing^2 / 4)``, stopping at the first
    point below it. With ``use_exact`` the ambiguous band is decided by the road-edge field ``eflat``
    that way and by exact geometry against the obstacles; else by the boundary points on ``flat``.
    """
    c = math.cos(th)
    s = math.sin(th)
    D = _axis_min(flat, g, offs, x, y, c, s)
    lb = D - outer
    if lb >= margin:
        return True, lb
    if D - inner + 0.2 < margin:
        return False, lb
    if use_exact:
        De = _axis_min(eflat, g, offs, x, y, c, s)
        if De - outer < margin and (De <= rho or not _boundary_clear(eflat, g, bnd, bthr, x, y, c, s)):
            return False, lb
        if not _exact_clear(ex, x, y, th, hl, hw, margin):
            return False, lb
        return True, max(lb, margin)
    if D <= rho or not _boundary_clear(flat, g, bnd, bthr, x, y, c, s):
        return False, lb
    return True, max(lb, margin)


@kernel
def path_bounds(flat: np.ndarray, g: np.ndarray, offs: np.ndarray, outer: float, half_step: float, hw: float,
                bnd: np.ndarray, spacing: float, poses: np.ndarray, out: np.ndarray) -> None:
    """:func:`footprint_bound` at every pose ``(N, 3)`` into ``out (N,)``."""
    for i in range(poses.shape[0]):
        out[i] = footprint_bound(flat, g, offs, outer, half_step, hw, bnd, spacing, poses[i, 0], poses[i, 1],
                                 poses[i, 2])


@kernel
def hold_lipschitz(held: np.ndarray, step: float) -> None:
    """In place: each value at least its neighbour's less ``step`` per place between them (a forward
    and a backward pass)."""
    for i in range(1, held.shape[0]):
        held[i] = max(held[i], held[i - 1] - step)
    for i in range(held.shape[0] - 2, -1, -1):
        held[i] = max(held[i], held[i + 1] - step)


@kernel
def _mark_disc_tiles(sr: np.ndarray, sc: np.ndarray, R: int, nx: int, ny: int, ntx: int, keep: np.ndarray) -> None:
    """Mark (``keep``, flat over the tile index) every tile the box of radius ``R`` cells around a seed meets."""
    for k in range(sr.shape[0]):
        r0 = max(0, sr[k] - R) >> TILE_SHIFT
        r1 = min(ny - 1, sr[k] + R) >> TILE_SHIFT
        c0 = max(0, sc[k] - R) >> TILE_SHIFT
        c1 = min(nx - 1, sc[k] + R) >> TILE_SHIFT
        for tr in range(r0, r1 + 1):
            for tc in range(c0, c1 + 1):
                keep[tr * ntx + tc] = True


@kernel
def _stamp(sr: np.ndarray, sc: np.ndarray, odr: np.ndarray, odc: np.ndarray, tiles: np.ndarray, nx: int, ny: int,
           flat: np.ndarray) -> None:
    """Set (to 1) the cells at offsets ``(odr, odc)`` of every seed ``(sr, sc)`` in a tiled uint8 array."""
    for k in range(sr.shape[0]):
        for q in range(odr.shape[0]):
            r = sr[k] + odr[q]
            c = sc[k] + odc[q]
            if r < 0 or c < 0 or r >= ny or c >= nx:
                continue
            flat[tile_cell(tiles, nx, r, c)] = 1


@kernel
def _coarse_any(mask: np.ndarray, mtiles: np.ndarray, nx: int, ny: int, crow: np.ndarray, ccol: np.ndarray,
                ctiles: np.ndarray, cnx: int, out: np.ndarray) -> None:
    """``out`` (a coarse grid's tiled layout, uint8): 1 at every coarse cell (of an allocated coarse tile)
    holding the centre of a fine cell set in the tiled ``mask`` (fine row r -> coarse row ``crow[r]``)."""
    ntx = (nx + TILE_MASK) >> TILE_SHIFT
    nty = (ny + TILE_MASK) >> TILE_SHIFT
    for tr in range(nty):
        for tc in range(ntx):
            slot = mtiles[tr * ntx + tc]
            if slot == 0:
                continue
            for i in range(TILE):
                r = (tr << TILE_SHIFT) + i
                if r >= ny:
                    break
                for j in range(TILE):
                    c = (tc << TILE_SHIFT) + j
                    if c >= nx:
                        break
                    if mask[slot * TILE_CELLS + (i << TILE_SHIFT) + j] == 0:
                        continue
                    k = tile_cell(ctiles, cnx, crow[r], ccol[c])
                    if k >= TILE_CELLS:       # an allocated coarse tile
                        out[k] = 1


@_inline
def _tiled_index(tg: np.ndarray, r: int, c: int) -> int:
    """Flat index of in-grid cell ``(r, c)`` of a tiled array of geometry ``tg`` (see :func:`_tiled_at`)."""
    ntx = (int(tg[3]) + TILE_MASK) >> TILE_SHIFT
    return (int(tg[5 + (r >> TILE_SHIFT) * ntx + (c >> TILE_SHIFT)]) * TILE_CELLS + ((r & TILE_MASK) << TILE_SHIFT)
            + (c & TILE_MASK))


@kernel
def _tiled_at(a: np.ndarray, tg: np.ndarray, r: int, c: int) -> float:
    """The value of in-grid cell ``(r, c)`` of a tiled array (flat ``a``, geometry ``tg`` = x0, y0, cell, nx,
    ny, tile slots... as :attr:`~sumo_acodwa.planning.raster.TiledArray.geometry`)."""
    ntx = (int(tg[3]) + TILE_MASK) >> TILE_SHIFT
    return a[int(tg[5 + (r >> TILE_SHIFT) * ntx + (c >> TILE_SHIFT)]) * TILE_CELLS + ((r & TILE_MASK) << TILE_SHIFT)
             + (c & TILE_MASK)]


@_inline
def _in_mask(mask: np.ndarray, mg: np.ndarray, x: float, y: float) -> bool:
    """Whether the tiled mask (flat ``mask``, geometry ``mg``) holds the point (False off its grid)."""
    cell = mg[2]
    ci = int(math.floor((x - mg[0]) / cell))
    ri = int(math.floor((y - mg[1]) / cell))
    if ci < 0 or ri < 0 or ci >= int(mg[3]) or ri >= int(mg[4]):
        return False
    return _tiled_at(mask, mg, ri, ci) != 0


@kernel
def _h_at(h: np.ndarray, hg: np.ndarray, x: float, y: float) -> float:
    """The tiled heuristic (flat ``h``, geometry ``hg``) at a point (inf off its grid)."""
    ci = int(math.floor((x - hg[0]) / hg[2]))
    ri = int(math.floor((y - hg[1]) / hg[2]))
    if ci < 0 or ri < 0 or ci >= int(hg[3]) or ri >= int(hg[4]):
        return np.inf
    return _tiled_at(h, hg, ri, ci)


@kernel
def dijkstra(free: np.ndarray, hg: np.ndarray, seeds: np.ndarray, cell: float, rate: np.ndarray) -> np.ndarray:
    """8-connected cost-to-go [m] from the seed cells over the free cells (inf where unreached), on a
    tiled grid: ``free`` and the result flat in its tiled layout, ``hg`` its geometry (x0, y0, cell, nx,
    ny, tile slots...; the unallocated tiles' shared slot 0 is never free). ``seeds``: cells as
    ``row * nx + col``.

    ``rate (9, cells)``: the cost factor (>= 1) of moving out of / into each cell in direction
    ``(dr + 1) * 3 + (dc + 1)`` (row = y, column = x), in the tiled layout; a move pays its length times
    the mean of its two cells' factors. A ``(9, 1)`` array: no factor (1 everywhere)."""
    nx = int(hg[3])
    ny = int(hg[4])
    n = free.shape[0]
    use_rate = rate.shape[1] == n
    dist = np.full(n, np.inf)
    heap = [(0.0, np.int64(0))]
    heap.pop()
    for i in range(seeds.shape[0]):
        sr = seeds[i] // nx
        dist[_tiled_index(hg, sr, seeds[i] - sr * nx)] = 0.0
        heap.append((0.0, np.int64(seeds[i])))
    heapq.heapify(heap)
    diag = math.sqrt(2.0) * cell
    while len(heap) > 0:
        d, kb = heapq.heappop(heap)
        r = kb // nx
        c = kb - r * nx
        k = _tiled_index(hg, r, c)
        if d > dist[k]:
            continue
        for dr in range(-1, 2):
            for dc in range(-1, 2):
                if dr == 0 and dc == 0:
                    continue
                rr = r + dr
                cc = c + dc
                if rr < 0 or cc < 0 or rr >= ny or cc >= nx:
                    continue
                kk = _tiled_index(hg, rr, cc)
                if not free[kk]:
                    continue
                step = diag if dr != 0 and dc != 0 else cell
                if use_rate:   # the car moves from kk to k: direction (-dr, -dc)
                    j = (1 - dr) * 3 + (1 - dc)
                    step *= 0.5 * (rate[j, kk] + rate[j, k])
                nd = d + step
                if nd < dist[kk]:
                    dist[kk] = nd
                    heapq.heappush(heap, (nd, np.int64(rr * nx + cc)))
    return dist


@kernel
def _arc_free(flat: np.ndarray, g: np.ndarray, fpa: Footprint, bnd: np.ndarray, x: float, y: float, th: float, kind: int,
              length: float, R: float, n_sub: int, mask: Tiled, use_mask: bool,
              xb: Exact) -> tuple[bool, float, float, float, float]:
    """Check an arc at ``n_sub`` samples: (free, min axis lb, end x, y, th). ``mask``: (flat tiled
    corridor mask, its geometry), read when ``use_mask``.

    No footprint point moves more than ``spacing = fpa[1][7]`` between two samples, and the
    rectangle's clearance is 1-Lipschitz in that move; so a sample whose bound ``lb`` exceeds
    ``margin + reach + k * spacing`` proves the next ``k`` samples free and beyond the clearance
    cost's reach ``fpa[1][8]`` (their bounds could not change the arc's cost): they are only checked
    against the corridor mask. In the open that skips most samples. The path's final check holds
    them by the same step (:func:`~sumo_acodwa.planning.hybrid_astar.held_clearance`)."""
    offs = fpa[0]
    outer, inner, rho, bthr, margin = fpa[1][0], fpa[1][1], fpa[1][2], fpa[1][3], fpa[1][4]
    hl, hw, spacing, reach = fpa[1][5], fpa[1][6], fpa[1][7], fpa[1][8]
    use_exact, eflat, ex_ = xb
    lbmin = 1e18
    ex, ey, eth = x, y, th
    i = 1
    while i <= n_sub:
        ex, ey, eth = advance(x, y, th, kind, length * i / n_sub, R)
        ok, lb = pose_free(flat, g, offs, outer, inner, rho, bnd, bthr, margin, ex, ey, eth,
                           use_exact, eflat, ex_, hl, hw)
        if not ok:
            return False, lbmin, ex, ey, eth
        if use_mask and not _in_mask(mask[0], mask[1], ex, ey):
            return False, lbmin, ex, ey, eth
        if lb < lbmin:
            lbmin = lb
        spare = (lb - margin - reach) / spacing
        k = int(spare) if spare > 0.0 else 0
        if k > n_sub - i:
            k = n_sub - i
        for j in range(i + 1, i + k + 1):
            ex, ey, eth = advance(x, y, th, kind, length * j / n_sub, R)
            if use_mask and not _in_mask(mask[0], mask[1], ex, ey):
                return False, lbmin, ex, ey, eth
        i += k + 1
    return True, lbmin, ex, ey, eth


@_inline
def _lane_rate(lb: Lanes, x: float, y: float, th: float) -> float:
    """The lane term [per metre] of the car at (x, y) heading ``th`` (lanes.lane_cost: the route state's
    term, its body over an oncoming lane included; 0 off the map)."""
    use, ldir, lroute, lg, lw, lslack = lb
    if not use:
        return 0.0
    ci = int(math.floor((x - lg[0]) / lg[2]))
    ri = int(math.floor((y - lg[1]) / lg[2]))
    if ci < 0 or ri < 0 or ci >= int(lg[3]) or ri >= int(lg[4]):
        return 0.0
    k = _tiled_index(lg, ri, ci)
    d = ldir[k]
    if not math.isfinite(d):
        return 0.0
    rate = 0.0
    if math.cos(th - d) < lw[2]:
        rate += lw[0]
    if lroute[k] == 0:      # lanes.OFF_ROUTE
        rate += lw[1]
    elif lroute[k] == 2:    # lanes.ROUTE_END: a lane that does not lead on, before the junction
        rate += lw[0]
    hw = lw[4]
    sl = lslack[k]
    if hw > 0.0 and sl < hw and (_side_opposed(lg, ldir, lw, x - hw * math.sin(th), y + hw * math.cos(th), th)
                                 or _side_opposed(lg, ldir, lw, x + hw * math.sin(th), y - hw * math.cos(th), th)):
        # the body over the lane's edge onto a lane against the heading: its share of the width (NaN slack: none)
        rate += lw[5] * min((hw - sl) / (2.0 * hw), 1.0)
    return rate


@_inline
def _side_opposed(lg: np.ndarray, ldir: np.ndarray, lw: np.ndarray, x: float, y: float, th: float) -> bool:
    """Whether the point (x, y) lies on a lane against the heading ``th`` (lanes.LaneMap.sides_opposed)."""
    ci = int(math.floor((x - lg[0]) / lg[2]))
    ri = int(math.floor((y - lg[1]) / lg[2]))
    if ci < 0 or ri < 0 or ci >= int(lg[3]) or ri >= int(lg[4]):
        return False
    d = ldir[_tiled_index(lg, ri, ci)]
    return math.isfinite(d) and math.cos(th - d) < lw[2]


@kernel
def _arc_lane(lb: Lanes, x: float, y: float, th: float, kind: int, length: float, R: float, m: int) -> float:
    """Mean lane term [per metre] over ``m`` samples of an arc (the sub-step end points)."""
    tot = 0.0
    for i in range(1, m + 1):
        ex, ey, eth = advance(x, y, th, kind, length * i / m, R)
        tot += _lane_rate(lb, ex, ey, eth)
    return tot / m


@kernel
def _grow(a: np.ndarray, n: int) -> np.ndarray:
    out = np.empty((n,) + a.shape[1:], a.dtype)
    out[:a.shape[0]] = a
    return out


@kernel
def _grow_fill(a: np.ndarray, n: int, v: float) -> np.ndarray:
    out = np.empty(n, a.dtype)
    out[:a.shape[0]] = a
    out[a.shape[0]:] = v
    return out


#: the closed set's lattice is allocated lazily in tiles of LAT_TILE x LAT_TILE position cells (all headings)
LAT_SHIFT = 3
LAT_TILE = 1 << LAT_SHIFT


@kernel
def _analytic_end(flat: np.ndarray, g: np.ndarray, fpa: Footprint, bnd: np.ndarray, mask: Tiled, use_mask: bool,
                  xb: Exact, lb: Lanes, x: float, y: float, th: float, goal: np.ndarray, has_heading: bool, R: float,
                  reverse: bool, ds: float, ctypes: np.ndarray, clens: np.ndarray) -> bool:
    """The analytic expansion from (x, y, th): whether the shortest curve to the goal (to its heading when
    ``has_heading``, else heading from here to it) is free and in the corridor, and, with lanes, pays
    at none of its samples more lane term than the goal point does (the curve costs nothing else, so
    it must not cut across the oncoming lane to the goal); if so, its segments' types and lengths
    are written to ``ctypes`` and ``clens``."""
    gx, gy, gth = goal[0], goal[1], goal[2]
    tgt = gth if has_heading else math.atan2(gy - y, gx - x)
    ok, ty, ln = shortest_curve(x, y, th, gx, gy, tgt, R, reverse)
    if not ok:
        return False
    free = True
    cx, cy, cth = x, y, th
    for sgi in range(3):
        if ln[sgi] == 0.0:
            continue
        m = max(1, int(math.ceil(abs(ln[sgi]) / ds)))
        free, _, cx, cy, cth = _arc_free(flat, g, fpa, bnd, cx, cy, cth, ty[sgi], ln[sgi], R, m,
                                        mask, use_mask, xb)
        if not free:
            break
    if free and lb[0]:
        worst = _lane_rate(lb, gx, gy, cth) + 1e-9
        cx, cy, cth = x, y, th
        for sgi in range(3):
            if ln[sgi] == 0.0 or not free:
                continue
            m = max(1, int(math.ceil(abs(ln[sgi]) / lb[4][3])))
            for i in range(0, m + 1):
                px, py, pth = advance(cx, cy, cth, ty[sgi], ln[sgi] * i / m, R)
                if _lane_rate(lb, px, py, pth) > worst:
                    free = False
                    break
            cx, cy, cth = advance(cx, cy, cth, ty[sgi], ln[sgi], R)
    if free:
        ctypes[:] = ty
        clens[:] = ln
    return free


@kernel
def _lattice_cell(lat: np.ndarray, ltx: int, x: float, y: float, th: float) -> tuple[int, int]:
    """The lattice cell of the pose (x, y, th) (``lat`` as in :func:`search`, ``ltx`` tiles across):
    its tile's number and its key within the tile; tile -1 off the lattice."""
    lx0, ly0, lcell, lnx, lny, lbins = lat[0], lat[1], lat[2], int(lat[3]), int(lat[4]), int(lat[5])
    jx = int(math.floor((x - lx0) / lcell))
    jy = int(math.floor((y - ly0) / lcell))
    if jx < 0 or jy < 0 or jx >= lnx or jy >= lny:
        return -1, 0
    lmask = LAT_TILE - 1
    jt = int(math.floor(((th % (2 * math.pi)) / (2 * math.pi)) * lbins)) % lbins
    return (jy >> LAT_SHIFT) * ltx + (jx >> LAT_SHIFT), (jt << (2 * LAT_SHIFT)) + ((jy & lmask) << LAT_SHIFT) + (jx & lmask)


@kernel
def _room_for_tile(best: np.ndarray, closed: np.ndarray, n_lt: int, lcap: int,
                   per: int) -> tuple[np.ndarray, np.ndarray, int]:
    """``best`` and ``closed`` with room for lattice tile ``n_lt`` (twice the tiles when full, ``per`` keys
    each) and how many tiles they hold."""
    if n_lt >= lcap:
        lcap *= 2
        best = _grow_fill(best, lcap * per, np.inf)
        closed = _grow_fill(closed, lcap * per, np.uint8(0))
    return best, closed, lcap


@kernel
def _arc_cost(par: np.ndarray, lb: Lanes, x: float, y: float, th: float, kind: int, d: float, Rk: float,
              kap: float, kprev: float, turned: bool, kmax: float, n_lane: int) -> float:
    """The cost of the primitive from (x, y, th) in direction ``d`` (1 forward, -1 back) at curvature
    ``kap`` (segment type ``kind``, radius ``Rk``) but its clearance term (:func:`_clearance_cost`):
    its length (times the reverse penalty backwards), the steering and steering-change penalties (from
    ``kprev``), the direction change's (when ``turned``) and the lane term over ``n_lane`` samples
    (``par`` as in :func:`search`). Needs no check of the arc: :func:`_successor` reads it first."""
    step, rev_pen, dir_pen = par[0], par[2], par[3]
    steer_pen, chg_pen = par[4], par[5]
    cost = step * (rev_pen if d < 0 else 1.0)
    cost += step * steer_pen * abs(kap) / kmax + step * chg_pen * abs(kap - kprev) / kmax
    if turned:
        cost += dir_pen
    if lb[0]:
        cost += step * _arc_lane(lb, x, y, th, kind, d * step, Rk, n_lane)
    return cost


@kernel
def _clearance_cost(par: np.ndarray, cost: float, lbmin: float, margin: float) -> float:
    """``cost`` (:func:`_arc_cost`) plus the clearance term of the arc's least bound ``lbmin``: never less
    than ``cost``."""
    step, clear_w, clear_reach = par[0], par[6], par[7]
    if clear_w > 0.0:
        room = lbmin - margin
        if clear_reach > 0.0 and room < clear_reach:
            cost += step * clear_w * (1.0 - max(room, 0.0) / clear_reach)
        elif clear_reach <= 0.0 and room <= 0.0:
            cost += step * clear_w
    return cost


@_inline
def _successor(flat: np.ndarray, g: np.ndarray, fpa: Footprint, bnd: np.ndarray, mask: Tiled, use_mask: bool,
               xb: Exact, lb: Lanes, h: np.ndarray, hg: np.ndarray, par: np.ndarray, lat: np.ndarray, ltx: int,
               tslot: np.ndarray, closed: np.ndarray, best: np.ndarray, per: int, R: float, n_sub: int, n_lane: int,
               x: float, y: float, th: float, gk: float, d: float, kap: float, kprev: float, turned: bool
               ) -> tuple[bool, int, int, float, float, float, float, float]:
    """The primitive from the node at (x, y, th) with cost ``gk`` in direction ``d`` at curvature ``kap``
    (``kprev``, ``turned``: the node's own curvature and whether ``d`` changes its direction; the
    arrays as in :func:`search`): (worth a node, lattice tile, key in it, end x, y, th, heuristic
    there, cost). Not worth one when the arc is not free, ends off the lattice, in a closed cell, where
    the heuristic does not reach, or costs no less than the cell's best."""
    if abs(kap) < 1e-12:
        kind = 0
        Rk = R
    else:
        kind = 1 if kap > 0 else -1
        Rk = 1.0 / abs(kap)
    step = par[0]
    # the checks that need no arc check first (none of them depends on it): the arc's end (as
    # _arc_free reaches it, the same arithmetic), its lattice cell, the heuristic there, and the cost
    # but its clearance term, which only adds; then the arc check and that term
    nx_, ny_, nth = advance(x, y, th, kind, d * step * n_sub / n_sub, Rk)
    jtile, jsub = _lattice_cell(lat, ltx, nx_, ny_, nth)
    if jtile < 0:
        return False, -1, 0, nx_, ny_, nth, np.inf, np.inf
    jslot = tslot[jtile]
    if jslot >= 0 and closed[jslot * per + jsub]:
        return False, -1, 0, nx_, ny_, nth, np.inf, np.inf
    hv = _h_at(h, hg, nx_, ny_)
    if not math.isfinite(hv):
        return False, -1, 0, nx_, ny_, nth, np.inf, np.inf
    cost = _arc_cost(par, lb, x, y, th, kind, d, Rk, kap, kprev, turned, 1.0 / R, n_lane)
    if jslot >= 0 and gk + cost >= best[jslot * per + jsub] - 1e-9:
        return False, -1, 0, nx_, ny_, nth, np.inf, np.inf
    ok, lbmin, ex, ey, eth = _arc_free(flat, g, fpa, bnd, x, y, th, kind, d * step, Rk, n_sub, mask, use_mask, xb)
    if not ok:
        return False, -1, 0, nx_, ny_, nth, np.inf, np.inf
    gn = gk + _clearance_cost(par, cost, lbmin, fpa[1][4])
    if jslot >= 0 and gn >= best[jslot * per + jsub] - 1e-9:
        return False, -1, 0, nx_, ny_, nth, np.inf, np.inf
    return True, jtile, jsub, nx_, ny_, nth, hv, gn


@kernel
def _room_for_node(nodes: np.ndarray, parents: np.ndarray, n_nodes: int) -> tuple[np.ndarray, np.ndarray]:
    """``nodes`` and ``parents`` with room for node ``n_nodes`` (twice the rows when full)."""
    if n_nodes >= nodes.shape[0]:
        nodes = _grow(nodes, 2 * nodes.shape[0])
        parents = _grow(parents, 2 * parents.shape[0])
    return nodes, parents


@kernel
def search(flat: np.ndarray, g: np.ndarray, fpa: Footprint, bnd: np.ndarray, mask: Tiled, use_mask: bool,
           h: np.ndarray, hg: np.ndarray, start: np.ndarray, goal: np.ndarray, has_heading: bool, tol: float,
           head_tol: float, R: float, kappas: np.ndarray, dirs: np.ndarray, par: np.ndarray, lat: np.ndarray,
           max_exp: int, max_time: float, xb: Exact, lb: Lanes, meter: np.ndarray
           ) -> tuple[int, int, int, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The Hybrid A* loop. ``mask``: (flat tiled corridor mask, its geometry); ``h``, ``hg``: the tiled
    heuristic and its geometry (:func:`_tiled_at`). The closed set and the best costs live in tiles of
    the lattice allocated as the search reaches them (its cost is the explored area's, not the box's).
    par = step, ds, rev_pen, dir_pen, steer_pen, steer_chg_pen, clear_w, clear_reach,
    h_weight, analytic_every, analytic_near, reverse; lat = x0, y0, cell, nx, ny, bins; lb = the lane
    raster (use, direction, on_route, grid, (wrong_way_cost, off_route_cost, WRONG_WAY_COS, samples per arc)).

    With lanes, each arc pays its mean lane term times its length (:func:`_arc_cost`), and an analytic
    curve ends the search only if no sample of it pays more lane term than the goal point does
    (:func:`_curve_free`).

    Returns (status, node, expansions, nodes (M, 6) = x, y, th, g, kappa, dir, parents (M,), curve types, lengths):
    status 1 = goal by a primitive, 2 = by the analytic curve, 0 = exhausted, -1 = out of time/expansions.
    ``meter[0]`` counts the expansions as they happen (planning/replan.py's work meter).
    """
    step, ds = par[0], par[1]
    hw_, an_every, an_near, reverse = par[8], int(par[9]), par[10], par[11] > 0.5
    lx0, ly0, lcell, lnx, lny, lbins = lat[0], lat[1], lat[2], int(lat[3]), int(lat[4]), int(lat[5])
    ltx = (lnx + LAT_TILE - 1) >> LAT_SHIFT
    lty = (lny + LAT_TILE - 1) >> LAT_SHIFT
    lmask = LAT_TILE - 1
    per = LAT_TILE * LAT_TILE * lbins        # keys per lattice tile
    tslot = np.full(ltx * lty, -1, np.int64)  # each lattice tile's slot, -1: not reached
    lcap = 16
    best = np.full(lcap * per, np.inf)
    closed = np.zeros(lcap * per, np.uint8)
    n_lt = 0
    ix0 = int(math.floor((start[0] - lx0) / lcell))
    iy0 = int(math.floor((start[1] - ly0) / lcell))
    if 0 <= ix0 < lnx and 0 <= iy0 < lny:
        tslot[(iy0 >> LAT_SHIFT) * ltx + (ix0 >> LAT_SHIFT)] = 0
        n_lt = 1
    cap = 4096
    nodes = np.empty((cap, 6))
    parents = np.empty(cap, np.int64)
    ctypes = np.zeros(3, np.int64)
    clens = np.zeros(3)
    gx, gy, gth = goal[0], goal[1], goal[2]
    nodes[0, 0], nodes[0, 1], nodes[0, 2] = start[0], start[1], start[2]
    nodes[0, 3], nodes[0, 4], nodes[0, 5] = 0.0, 0.0, 1.0
    parents[0] = -1
    n_nodes = 1
    heap = [(0.0, np.int64(0), np.int64(0))]
    counter = 1
    expansions = 0
    n_sub = max(1, int(math.ceil(step / ds)))
    n_lane = max(1, int(math.ceil(step / lb[4][3])))
    t_start = 0.0
    if max_time > 0.0:     # only then: an objmode block is compiled in each process the first time it runs
        with objmode(t_start="float64"):
            t_start = time.perf_counter()
    while len(heap) > 0:
        f, _, k = heapq.heappop(heap)
        x, y, th = nodes[k, 0], nodes[k, 1], nodes[k, 2]
        ix = int(math.floor((x - lx0) / lcell))
        iy = int(math.floor((y - ly0) / lcell))
        it = int(math.floor(((th % (2 * math.pi)) / (2 * math.pi)) * lbins)) % lbins
        key = (tslot[(iy >> LAT_SHIFT) * ltx + (ix >> LAT_SHIFT)] * per
               + (it << (2 * LAT_SHIFT)) + ((iy & lmask) << LAT_SHIFT) + (ix & lmask))
        if closed[key]:
            continue
        closed[key] = 1
        expansions += 1
        meter[0] += 1
        if expansions > max_exp:
            return -1, k, expansions, nodes[:n_nodes], parents[:n_nodes], ctypes, clens
        if max_time > 0.0 and expansions % 512 == 0:
            now = 0.0
            with objmode(now="float64"):
                now = time.perf_counter()
            if now - t_start > max_time:
                return -1, k, expansions, nodes[:n_nodes], parents[:n_nodes], ctypes, clens
        gk = nodes[k, 3]
        # analytic expansion
        dgoal = math.hypot(gx - x, gy - y)
        if (expansions % an_every == 0 or dgoal <= an_near) and _analytic_end(
                flat, g, fpa, bnd, mask, use_mask, xb, lb, x, y, th, goal, has_heading, R, reverse, ds, ctypes, clens):
            return 2, k, expansions, nodes[:n_nodes], parents[:n_nodes], ctypes, clens
        kprev = nodes[k, 4]
        dprev = nodes[k, 5]
        for di in range(dirs.shape[0]):
            d = dirs[di]
            if d < 0 and not reverse:
                continue
            for ki in range(kappas.shape[0]):
                kap = kappas[ki]
                ok, jtile, jsub, nx_, ny_, nth, hv, gn = _successor(
                    flat, g, fpa, bnd, mask, use_mask, xb, lb, h, hg, par, lat, ltx, tslot, closed, best, per, R,
                    n_sub, n_lane, x, y, th, gk, d, kap, kprev, d != dprev and k != 0)
                if not ok:
                    continue
                jslot = tslot[jtile]
                if jslot < 0:     # the first node in this lattice tile
                    best, closed, lcap = _room_for_tile(best, closed, n_lt, lcap, per)
                    jslot = n_lt
                    tslot[jtile] = jslot
                    n_lt += 1
                best[jslot * per + jsub] = gn
                nodes, parents = _room_for_node(nodes, parents, n_nodes)
                j = n_nodes
                n_nodes += 1
                nodes[j, 0], nodes[j, 1], nodes[j, 2] = nx_, ny_, nth
                nodes[j, 3], nodes[j, 4], nodes[j, 5] = gn, kap, d
                parents[j] = k
                dg = math.hypot(gx - nx_, gy - ny_)
                if dg <= tol and (not has_heading
                                  or abs((nth - gth + math.pi) % (2 * math.pi) - math.pi) <= head_tol):
                    return 1, j, expansions, nodes[:n_nodes], parents[:n_nodes], ctypes, clens
                eu = dg - tol if dg > tol else 0.0
                heapq.heappush(heap, (gn + hw_ * max(hv, eu), np.int64(counter), np.int64(j)))
                counter += 1
    return 0, 0, expansions, nodes[:n_nodes], parents[:n_nodes], ctypes, clens
