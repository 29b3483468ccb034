"""Raster map: the fine clearance field (for DWA) and the route grid (for ACO and A*).

The paper's "raster method". Two rasters share one construction:

- :class:`ClearanceField`: a fine grid (``map.field_cell_m``, default 0.1 m) holding,
  at each cell centre, the exact distance to the nearest static obstacle (computed
  from the shapes, not from a rasterised mask) and a distance to the road
  boundary (from a capped Euclidean distance transform of the off-road mask).
  Values are capped. A lookup at any point returns a *lower bound* on the true
  clearance of that point: ``d(c) - |p - c|`` for the nearest centre ``c``
  (the distance function is 1-Lipschitz).
- :class:`RouteGrid`: a coarse *graded costmap* (``map.route_cell_m``), Nav2's
  inflation layer read for the paper's raster: a cell is lethal (blocked) only
  where the ego's footprint would touch -- its centre closer than ``lethal_m``
  (half the ego's width plus the hard minimum clearance) to an obstacle or the
  road boundary -- and beyond that it carries a cost that decays with the
  clearance until ``comfort_m`` (half width + the paper's puffing radius + the
  route margin, the old hard inflation), where it is 0. Moving into a cell costs
  its move length times ``1 + cost``; ACO (eqs 1 and 3) and A* both read
  :meth:`RouteGrid.move_costs`, so they prefer wide gaps and still find narrow ones.
  With a :class:`~sumo_acodwa.planning.lanes.LaneMap` the move also pays the
  lane term of :func:`~sumo_acodwa.planning.lanes.lane_cost` for its heading
  (against the lane, off the route), trapezoid rule as the clearance cost.

Cells are indexed ``(row, col) = (iy, ix)``; world points are ``(x, y)`` [m].
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, cast

import numpy as np

from sumo_acodwa.errors import InputError
from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.geometry import ShapeSet
from sumo_acodwa.jit import kernel

if TYPE_CHECKING:  # pragma: no cover
    from sumo_acodwa.planning.lanes import LaneMap

# 8-neighbourhood as (drow, dcol); the first four are the axis moves.
MOVES = np.array([(0, 1), (1, 0), (0, -1), (-1, 0), (1, 1), (1, -1), (-1, -1), (-1, 1)], int)
MOVE_LEN = np.hypot(MOVES[:, 0], MOVES[:, 1])
MOVE_HEADING = np.arctan2(MOVES[:, 0], MOVES[:, 1])   # ENU heading [rad] of each move: (row, col) = (y, x)
_MOVE_TABLE = np.full((3, 3), -1, int)
for _k, (_dr, _dc) in enumerate(MOVES):
    _MOVE_TABLE[_dr + 1, _dc + 1] = _k
_MOVES = MOVES.astype(np.int64)   # the kernels' copies (frozen into the compiled code)
_MOVE_TABLE = _MOVE_TABLE.astype(np.int64)


def move_index(dr: np.ndarray, dc: np.ndarray) -> np.ndarray:
    """Index into MOVES of unit steps ``(dr, dc)`` (-1 for (0, 0))."""
    return _MOVE_TABLE[np.asarray(dr) + 1, np.asarray(dc) + 1]


@dataclass(frozen=True)
class GridSpec:
    """A regular grid: lower-left corner ``(x0, y0)`` [m], square cell [m], ``ny`` rows x ``nx`` cols."""

    x0: float
    y0: float
    cell: float
    nx: int
    ny: int

    @staticmethod
    def covering(xmin: float, ymin: float, xmax: float, ymax: float, cell: float) -> "GridSpec":
        nx = max(1, int(math.ceil((xmax - xmin) / cell)))
        ny = max(1, int(math.ceil((ymax - ymin) / cell)))
        return GridSpec(float(xmin), float(ymin), float(cell), nx, ny)

    @property
    def shape(self) -> tuple[int, int]:
        return (self.ny, self.nx)

    def centres(self) -> tuple[np.ndarray, np.ndarray]:
        """x of every column and y of every row, cell centres [m]."""
        return (self.x0 + (np.arange(self.nx) + 0.5) * self.cell,
                self.y0 + (np.arange(self.ny) + 0.5) * self.cell)

    def to_cell(self, xy: np.ndarray) -> np.ndarray:
        """World points ``(..., 2)`` to integer ``(row, col)`` ``(..., 2)`` (not clipped)."""
        xy = np.asarray(xy, float)
        col = np.floor((xy[..., 0] - self.x0) / self.cell).astype(int)
        row = np.floor((xy[..., 1] - self.y0) / self.cell).astype(int)
        return np.stack([row, col], axis=-1)

    def to_world(self, rc: np.ndarray) -> np.ndarray:
        """Cell ``(row, col)`` ``(..., 2)`` to its centre ``(x, y)`` [m]."""
        rc = np.asarray(rc, float)
        return np.stack([self.x0 + (rc[..., 1] + 0.5) * self.cell,
                         self.y0 + (rc[..., 0] + 0.5) * self.cell], axis=-1)

    def inside(self, rc: np.ndarray) -> np.ndarray:
        rc = np.asarray(rc)
        return (rc[..., 0] >= 0) & (rc[..., 0] < self.ny) & (rc[..., 1] >= 0) & (rc[..., 1] < self.nx)

    def window(self, xmin: float, ymin: float, xmax: float, ymax: float) -> tuple[slice, slice]:
        """Row and column slices of the cells whose centres may lie in a box."""
        c0 = max(0, int(math.floor((xmin - self.x0) / self.cell)))
        c1 = min(self.nx, int(math.ceil((xmax - self.x0) / self.cell)) + 1)
        r0 = max(0, int(math.floor((ymin - self.y0) / self.cell)))
        r1 = min(self.ny, int(math.ceil((ymax - self.y0) / self.cell)) + 1)
        return slice(r0, max(r0, r1)), slice(c0, max(c0, c1))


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


# ----------------------------------------------------------------------------- tiles of the fine field

#: the fine field is stored in square tiles of TILE x TILE cells; only the tiles holding a cell centre of
#: the drivable area are allocated (a 2 km route's corridor, not its bounding box)
TILE_SHIFT = 5
TILE = 1 << TILE_SHIFT
TILE_MASK = TILE - 1
TILE_CELLS = TILE * TILE


def tile_counts(spec: GridSpec) -> tuple[int, int]:
    """Tiles ``(rows, cols)`` of the tile index covering ``spec``."""
    return (spec.ny + TILE_MASK) >> TILE_SHIFT, (spec.nx + TILE_MASK) >> TILE_SHIFT


@kernel
def tile_cell(tiles: np.ndarray, nx: int, r: int, c: int) -> int:
    """Index into a tiled field's flat storage of cell ``(r, c)`` (in the field): its tile's slot (0, the
    shared zero tile, when the tile is off the drivable area) times the tile's cells, plus the offset."""
    ntx = (nx + TILE_MASK) >> TILE_SHIFT
    return (tiles[(r >> TILE_SHIFT) * ntx + (c >> TILE_SHIFT)] * TILE_CELLS
            + ((r & TILE_MASK) << TILE_SHIFT) + (c & TILE_MASK))


def tile_cells(tiles: np.ndarray, nx: int, r: np.ndarray, c: np.ndarray) -> np.ndarray:
    """:func:`tile_cell` of arrays of rows and columns (numpy)."""
    r = np.asarray(r, np.int64)
    c = np.asarray(c, np.int64)
    ntx = (nx + TILE_MASK) >> TILE_SHIFT
    return (tiles.reshape(-1)[(r >> TILE_SHIFT) * ntx + (c >> TILE_SHIFT)].astype(np.int64) * TILE_CELLS
            + ((r & TILE_MASK) << TILE_SHIFT) + (c & TILE_MASK))


@dataclass(frozen=True, eq=False)
class TiledArray:
    """A ``(ny, nx)`` array of ``spec`` stored in tiles of ``TILE x TILE`` cells: ``tiles (nty, ntx)`` gives
    each tile its slot in ``data (slots, TILE, TILE)``, 0 for the shared tile every unallocated tile reads
    (it holds ``fill``). What the planners' per-cell arrays along a route use instead of the bounding box."""

    spec: GridSpec
    tiles: np.ndarray   # (nty, ntx) int64
    data: np.ndarray    # (slots, TILE, TILE)

    @staticmethod
    def of_tiles(spec: GridSpec, keep: np.ndarray, dtype, fill) -> "TiledArray":
        """Tiles where ``keep (nty, ntx)`` bool holds (slots in row-major order), every cell ``fill``."""
        keep = np.asarray(keep, bool)
        tiles = np.zeros(keep.shape, np.int64)
        tiles[keep] = np.arange(1, int(keep.sum()) + 1)
        return TiledArray(spec, tiles, np.full((1 + int(keep.sum()), TILE, TILE), fill, dtype))

    @staticmethod
    def of_dense(a: np.ndarray, spec: GridSpec, fill=0) -> "TiledArray":
        """A dense ``(ny, nx)`` array, every tile allocated."""
        a = np.asarray(a)
        nty, ntx = tile_counts(spec)
        t = TiledArray.of_tiles(spec, np.ones((nty, ntx), bool), a.dtype, fill)
        pad = np.full((nty * TILE, ntx * TILE), fill, a.dtype)
        pad[:spec.ny, :spec.nx] = a
        t.data[1:] = pad.reshape(nty, TILE, ntx, TILE).transpose(0, 2, 1, 3).reshape(-1, TILE, TILE)
        return t

    @property
    def cells_allocated(self) -> int:
        return int(self.data.size)

    @property
    def flat(self) -> np.ndarray:
        return self.data.reshape(-1)

    @property
    def geometry(self) -> np.ndarray:
        """``(x0, y0, cell, nx, ny, tile slots...)`` as floats: what the kernels read."""
        s = self.spec
        return np.concatenate([[s.x0, s.y0, s.cell, s.nx, s.ny], self.tiles.reshape(-1)]).astype(float)

    def index(self, r: np.ndarray, c: np.ndarray) -> np.ndarray:
        """Flat indices into :attr:`flat` of in-grid cells ``(r, c)``."""
        return tile_cells(self.tiles, self.spec.nx, r, c)

    def at(self, r: np.ndarray, c: np.ndarray) -> np.ndarray:
        return self.flat[self.index(r, c)]

    def cells(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(rows, cols, flat index)`` of every cell of the allocated tiles that lies in the grid."""
        slots = self.tiles.reshape(-1)
        tid = np.flatnonzero(slots)
        ntx = self.tiles.shape[1]
        i, j = np.divmod(np.arange(TILE_CELLS), TILE)
        r = ((tid // ntx)[:, None] << TILE_SHIFT) + i[None, :]
        c = ((tid % ntx)[:, None] << TILE_SHIFT) + j[None, :]
        k = slots[tid][:, None] * TILE_CELLS + np.arange(TILE_CELLS)[None, :]
        ok = (r < self.spec.ny) & (c < self.spec.nx)
        return r[ok], c[ok], k[ok]

    def dense(self) -> np.ndarray:
        """The whole ``(ny, nx)`` array (tests and small grids)."""
        out = np.full(self.spec.shape, self.data[0, 0, 0] if len(self.data) else 0, self.data.dtype)
        r, c, k = self.cells()
        out[r, c] = self.flat[k]
        return out


@kernel
def _mark_tiles(rows, c0, c1, tiles, ntx):
    """Give every tile a span touches a slot (1, 2, ... in row-major order of first touch); the count."""
    n = 1
    for k in range(len(rows)):
        tr = rows[k] >> TILE_SHIFT
        for tc in range(c0[k] >> TILE_SHIFT, ((c1[k] - 1) >> TILE_SHIFT) + 1):
            if tiles[tr * ntx + tc] == 0:
                tiles[tr * ntx + tc] = n
                n += 1
    return n


@kernel
def _fill_spans(rows, c0, c1, tiles, nx, flat):
    for k in range(len(rows)):
        for c in range(c0[k], c1[k]):
            flat[tile_cell(tiles, nx, rows[k], c)] = 1


def tiled_mask(area: DrivableArea, spec: GridSpec) -> tuple[np.ndarray, np.ndarray]:
    """The area's raster (:meth:`DrivableArea.rasterise`) in tiles: ``(tiles (nty, ntx) int64, mask
    (slots, TILE, TILE) uint8)``; slot 0 is the zero tile every tile without an on-road centre points to."""
    rows, c0, c1 = area.spans(spec.x0, spec.y0, spec.cell, spec.nx, spec.ny)
    nty, ntx = tile_counts(spec)
    tiles = np.zeros(nty * ntx, np.int64)
    n = _mark_tiles(rows, c0, c1, tiles, ntx) if len(rows) else 1
    mask = np.zeros((n, TILE, TILE), np.uint8)
    if len(rows):
        _fill_spans(rows, c0, c1, tiles, spec.nx, mask.reshape(-1))
    return tiles.reshape(nty, ntx), mask


@kernel
def _tiled_edt(mask, tiles, nx, ny, big, out):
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
    nty = (ny + TILE_MASK) >> TILE_SHIFT
    ntx = (nx + TILE_MASK) >> TILE_SHIFT
    g = np.zeros(out.shape[0], np.int64)     # per cell: the vertical distance to off-road, capped at big
    b2 = big * big
    for tc in range(ntx):
        for j in range(TILE):
            c = (tc << TILE_SHIFT) + j
            if c >= nx:
                break
            for down in (True, False):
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
    # each row of each run of allocated tiles: the lower envelope of the parabolas (c - q)^2 + f(q),
    # f = g^2 on the road and 0 off it, over the run's columns and the off-road column either side
    # (a tile off the road; no farther column can be nearer), evaluated at the run's road cells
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
            lo = max((ta << TILE_SHIFT) - 1, 0)              # the off-road column left of the run
            hi = min(tc << TILE_SHIFT, nx - 1)               # ... right of it (or the field's last)
            for i in range(TILE):
                r = (tr << TILE_SHIFT) + i
                if r >= ny:
                    break
                n = hi - lo + 1
                for q in range(lo, hi + 1):
                    kq = tile_cell(tiles, nx, r, q)
                    fq[q - lo] = g[kq] * g[kq] if mask[kq] else 0
                m = 0
                v[0], z[0], z[1] = 0, -np.inf, np.inf
                for q in range(1, n):
                    sx = _crossing(fq, v[m], q, lo)
                    while sx <= z[m]:                        # z[0] = -inf ends it
                        m -= 1
                        sx = _crossing(fq, v[m], q, lo)
                    m += 1
                    v[m], z[m], z[m + 1] = q, sx, np.inf
                m = 0
                for q in range(n):
                    c = q + lo
                    while z[m + 1] < c:
                        m += 1
                    if c < (ta << TILE_SHIFT) or c >= (tc << TILE_SHIFT):
                        continue                             # outside the run: not written
                    k = tile_cell(tiles, nx, r, c)
                    if mask[k] == 0:
                        continue
                    d = c - (v[m] + lo)
                    best = min(d * d + fq[v[m]], b2)
                    out[k] = min(math.sqrt(best), float(big))


@kernel
def _crossing(fq, p, q, lo):
    """Where the parabolas of the domain's columns ``p < q`` cross (a column of the field)."""
    a, b = p + lo, q + lo
    return ((fq[q] + b * b) - (fq[p] + a * a)) / (2.0 * (b - a))


@kernel
def _zero_border(flat, tiles, nx, ny):
    """The field's outermost rows and columns read 0 (so lookups off the field are blocked)."""
    for c in range(nx):
        flat[tile_cell(tiles, nx, 0, c)] = 0.0
        flat[tile_cell(tiles, nx, ny - 1, c)] = 0.0
    for r in range(ny):
        flat[tile_cell(tiles, nx, r, 0)] = 0.0
        flat[tile_cell(tiles, nx, r, nx - 1)] = 0.0


def zero_border(a: np.ndarray, tiles: np.ndarray, spec: GridSpec) -> None:
    """Set the border cells of a tiled field array to 0 in place (the zero tile stays 0)."""
    _zero_border(a.reshape(-1), tiles.reshape(-1), spec.nx, spec.ny)


def _edge_field(area: DrivableArea, spec: GridSpec, cap_m: float) -> tuple[np.ndarray, np.ndarray]:
    """Distance [m] from each cell centre to the road edge (0 off the road), capped by the EDT; in tiles:
    ``(tiles, edge (slots, TILE, TILE))``.

    The on-road mask is the area's scanline raster (:meth:`DrivableArea.rasterise`); the
    distance is scipy's capped EDT of it, computed only on the tiles that hold road.

    The field's outermost rows and columns count as off the road: lookups beyond the field read them
    (:meth:`ClearanceField.lookup`), so where the planning box cuts a road the edge field falls to 0
    at the box as it does at a road edge. The field stays 1-Lipschitz, which the lookups' lower bounds
    (and the Hybrid A*'s disc test) rely on: were the border zeroed after the distance transform, a road
    running on across it would read its full width a cell inside the box, and a car whose axis lies
    there would pass the disc test with its body beyond the box.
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
    # distance to the nearest off-road centre, less half a cell: the road edge lies between
    edge = edt * cell_m - 0.5 * cell_m
    return tiles, np.where(mask != 0, np.maximum(edge, 0.0), 0.0)


def _tile_windows(tiles: np.ndarray, rs: slice, cs: slice):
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


def _tile_dense(a: np.ndarray, spec: GridSpec) -> tuple[np.ndarray, np.ndarray]:
    """A dense ``(ny, nx)`` array as tiles, every tile allocated: ``(tiles, (1 + nty * ntx, TILE, TILE))``."""
    nty, ntx = tile_counts(spec)
    tiles = np.arange(1, 1 + nty * ntx, dtype=np.int64).reshape(nty, ntx)
    out = np.zeros((1 + nty * ntx, TILE, TILE), np.float64)
    pad = np.zeros((nty * TILE, ntx * TILE))
    pad[:spec.ny, :spec.nx] = a
    out[1:] = pad.reshape(nty, TILE, ntx, TILE).transpose(0, 2, 1, 3).reshape(-1, TILE, TILE)
    return tiles, out


@dataclass(frozen=True)
class ClearanceField:
    """Distance [m] from each fine cell centre to static obstacles and the road boundary (capped).

    The arrays are stored in tiles of ``TILE x TILE`` cells, ``(slots, TILE, TILE)``: ``tiles (nty, ntx)``
    gives each tile of the grid its slot, 0 for the shared zero tile (no cell centre of the drivable
    area in it: everything there reads 0, blocked). So a field along a 2 km route holds the road's
    cells, not its bounding box's. :meth:`dense` and :meth:`window` give ordinary ``(rows, cols)``
    arrays; given ``(ny, nx)`` arrays and no ``tiles`` the field tiles them itself (every tile kept).
    """

    spec: GridSpec
    dist: np.ndarray      # (slots, TILE, TILE) float, min of the two below
    obstacle: np.ndarray  # (slots, TILE, TILE) float, exact distance to the nearest static obstacle (capped)
    cap_m: float
    edge: np.ndarray | None = None   # (slots, TILE, TILE) float, distance to the road edge (capped), None: not kept
    tiles: np.ndarray | None = None  # (nty, ntx) int64: each tile's slot (0: the zero tile)

    def __post_init__(self) -> None:
        if self.tiles is None:   # dense (ny, nx) arrays: tile them, every tile allocated
            for name in ("dist", "obstacle", "edge"):
                a = getattr(self, name)
                if a is not None:
                    t, v = _tile_dense(np.asarray(a, np.float64), self.spec)
                    object.__setattr__(self, name, v)
            object.__setattr__(self, "tiles", t)

    @property
    def cells_allocated(self) -> int:
        """Cells [-] held per array (the allocated tiles', the zero tile's included)."""
        return int(self.dist.size)

    def with_values(self, dist: np.ndarray, obstacle: np.ndarray, edge: np.ndarray | None) -> "ClearanceField":
        """A field on the same grid and tiles with other values (arrays in this field's tiled layout)."""
        return ClearanceField(self.spec, dist, obstacle, self.cap_m, edge, self.tiles)

    def edge_only(self) -> "ClearanceField":
        """The same field with the road edge alone (obstacles removed), for exact refinements:
        obstacles are then measured exactly and only the edge comes from the raster."""
        e = self.dist if self.edge is None else self.edge
        return self.with_values(e, e, e)

    def window(self, rs: slice, cs: slice, which: str = "dist") -> np.ndarray:
        """``(rows, cols)`` array of the cells in the row and column slices (within the field) of one of
        the arrays (``"dist"``, ``"obstacle"``, ``"edge"``)."""
        a = getattr(self, which)
        out = np.zeros((max(rs.stop - rs.start, 0), max(cs.stop - cs.start, 0)))
        if out.size:
            for slot, tr, tc, wr, wc in _tile_windows(self.tile_slots, rs, cs):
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
        """Indices into the flat arrays (:attr:`flat`) of cells ``(r, c)`` (in the field)."""
        return tile_cells(self.tile_slots, self.spec.nx, r, c)

    @staticmethod
    def build(area: DrivableArea, obstacles: ShapeSet, cell_m: float, cap_m: float,
              bbox: tuple[float, float, float, float] | None = None, cache: dict | None = None) -> "ClearanceField":
        """Field over ``bbox`` (default: the drivable area's bounds) at ``cell_m``.

        Only the tiles holding a centre of the drivable area are computed and stored; the values
        there are those of the whole box's raster and EDT, bit for bit.
        ``cache`` (a dict the caller keeps) holds the road-edge field and each obstacle's
        distance patch, so rebuilding after a few obstacles changed recomputes only theirs.
        """
        if bbox is None:
            bbox = area.bounds()
        xmin, ymin, xmax, ymax = bbox
        spec = GridSpec.covering(xmin - cell_m, ymin - cell_m, xmax + cell_m, ymax + cell_m, cell_m)
        cache = {} if cache is None else cache
        if cache.get("key") != (spec, cap_m, id(area)):
            cache.clear()
            tiles, edge = _edge_field(area, spec, cap_m)
            cache.update(key=(spec, cap_m, id(area)), tiles=tiles, edge=edge, patches={})
        patches: dict = cache["patches"]
        tiles = cache["tiles"]
        xs, ys = spec.centres()
        obst = np.full(cache["edge"].shape, cap_m, dtype=np.float64)
        obst[0] = 0.0                      # the zero tile: off the area, blocked
        used = set()
        for k in range(obstacles.n):
            one = obstacles.subset(np.array([k]))
            key = (one.verts.tobytes(), one.disc_c.tobytes(), one.disc_r.tobytes())
            used.add(key)
            if key not in patches:
                cx, cy = obstacles.centre[k]
                reach = obstacles.radius[k] + cap_m
                rs, cs = spec.window(cx - reach, cy - reach, cx + reach, cy + reach)
                patch = None
                if rs.stop > rs.start and cs.stop > cs.start and any(True for _ in _tile_windows(tiles, rs, cs)):
                    gx, gy = np.meshgrid(xs[cs], ys[rs])
                    pts = np.stack([gx.ravel(), gy.ravel()], -1)
                    patch = (rs, cs, one.distance_to_points(pts)[:, 0].reshape(gx.shape))
                patches[key] = patch
            if patches[key] is not None:
                rs, cs, d = patches[key]
                for slot, tr, tc, wr, wc in _tile_windows(tiles, rs, cs):
                    np.minimum(obst[slot, tr, tc], d[wr, wc], out=obst[slot, tr, tc])
        for key in [k for k in patches if k not in used]:   # obstacles that have gone
            del patches[key]
        edge = np.minimum(cache["edge"], cap_m)
        zero_border(edge, tiles, spec)     # the border reads 0, so lookups off the field are blocked
        dist = np.minimum(obst, edge)
        return ClearanceField(spec, dist, np.minimum(obst, cap_m), float(cap_m), edge, tiles)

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
        _lookup_many(self.flat, self.tiles_flat, s.x0, s.y0, 1.0 / s.cell, s.cell, s.nx, s.ny, x.reshape(-1),
                     y.reshape(-1), out.reshape(-1))
        return out

    @property
    def flat(self) -> np.ndarray:
        """``dist`` as one C-contiguous row (what the kernels read, see :func:`field_lookup`)."""
        return _flat_view(self.dist)

    @property
    def edge_flat(self) -> np.ndarray:
        """The road-edge field alone (``edge``, or ``dist`` when it is not kept) as one row."""
        return _flat_view(self.dist if self.edge is None else self.edge)

    @property
    def tiles_flat(self) -> np.ndarray:
        """The tile index as one C-contiguous int64 row (the kernels' ``tiles``)."""
        return np.ascontiguousarray(self.tiles, np.int64).reshape(-1)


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
def _lookup_many(flat, tiles, x0, y0, inv, cell, nx, ny, xs, ys, out):
    for i in range(len(xs)):
        out[i] = field_lookup(flat, tiles, x0, y0, inv, cell, nx, ny, xs[i], ys[i])


@dataclass(frozen=True)
class RouteGrid:
    """Coarse costmap for the global planners.

    ``blocked (ny, nx)`` bool: lethal cells; ``cost (ny, nx)`` float >= 0: the extra cost
    factor of entering a cell (0 = free space); ``clearance (ny, nx)``: the clearance
    lower bound [m] at each cell centre the grid was built from (inf for grids given
    directly). ``inflation_m`` is the lethal distance (kept under its old name).

    ``lanes``: a lane map on this grid's spec (None: no lane term); ``wrong_way_cost`` and
    ``off_route_cost`` [per metre] weigh it (:func:`~sumo_acodwa.planning.lanes.lane_cost`);
    ``body_half_m``, ``body_cost``: half the car's width [m] and the weight of its body over an oncoming
    lane (``planner.lane_body_cost``; 0: none).
    """

    spec: GridSpec
    blocked: np.ndarray
    inflation_m: float
    cost: np.ndarray | None = None
    clearance: np.ndarray | None = None
    comfort_m: float = 0.0
    lanes: "LaneMap | None" = None
    wrong_way_cost: float = 0.0
    off_route_cost: float = 0.0
    body_half_m: float = 0.0
    body_cost: float = 0.0

    def __post_init__(self) -> None:
        if self.cost is None:
            object.__setattr__(self, "cost", np.zeros(self.blocked.shape))
        if self.clearance is None:
            object.__setattr__(self, "clearance", np.where(self.blocked, 0.0, np.inf))
        if self.lanes is not None:   # the slack only when the body term is charged
            object.__setattr__(self, "lanes", self.lanes.resample(self.spec, self.body_half_m > 0.0 and self.body_cost > 0.0))

    def lane_costs(self) -> np.ndarray | None:
        """``(ny, nx, 8)`` float: the lane term [per cell length] of leaving or entering each cell by
        move ``MOVES[k]`` (its heading :data:`MOVE_HEADING`), or None without a lane map.
        (Allocates the whole array; the planners read :meth:`lane_move_cost` of the cells they need.)"""
        if self.lanes is None:
            return None
        return np.stack([self.lane_move_cost(slice(None), slice(None), k) for k in range(len(MOVES))], -1)

    def lane_move_cost(self, rows: np.ndarray | slice, cols: np.ndarray | slice, k: np.ndarray | int) -> np.ndarray:
        """:meth:`lane_costs` at cells ``(rows, cols)`` (index arrays or slices) for moves ``k``, without
        the whole array (0 without a lane map)."""
        if self.lanes is None:
            return np.zeros(np.broadcast(np.empty(0) if isinstance(rows, slice) else rows, np.asarray(k)).shape)
        return self._lane_rate(rows, cols, MOVE_HEADING[k])

    def _lane_rate(self, rows: np.ndarray | slice, cols: np.ndarray | slice, heading: np.ndarray | float) -> np.ndarray:
        """:func:`~sumo_acodwa.planning.lanes.lane_cost` at cells ``(rows, cols)`` for ``heading``: with
        ``body_half_m`` the car's body over an oncoming lane, looked up only at the cells whose centre is
        within that of its lane's edge."""
        from sumo_acodwa.planning.lanes import lane_cost
        ln = self.lanes
        assert ln is not None
        d, r = ln.direction[rows, cols], ln.on_route[rows, cols]
        if ln.slack is None or self.body_half_m <= 0.0 or self.body_cost <= 0.0:
            return lane_cost(d, r, heading, self.wrong_way_cost, self.off_route_cost)
        sl = ln.slack[rows, cols]
        near = sl < self.body_half_m
        h = np.broadcast_to(np.asarray(heading, float), np.shape(d))
        opp = np.zeros(np.shape(d), bool)
        if near.any():
            xs, ys = self.spec.centres()
            cx, cy = xs[cols], ys[rows]
            if isinstance(rows, slice):      # the block of rows x cols: the rows' y down the first axis
                cy = cy[:, None]
            px, py = np.broadcast_to(cx, np.shape(d))[near], np.broadcast_to(cy, np.shape(d))[near]
            opp[near] = ln.sides_opposed(np.stack([px, py], -1), h[near], self.body_half_m)
        return lane_cost(d, r, h, self.wrong_way_cost, self.off_route_cost, sl, self.body_half_m, opp, self.body_cost)

    @staticmethod
    def from_field(field: ClearanceField, cell_m: float, inflation_m: float, comfort_m: float | None = None,
                   cost_scale: float = 0.0, lanes: "LaneMap | None" = None, wrong_way_cost: float = 0.0,
                   off_route_cost: float = 0.0, edge_comfort_m: float | None = None,
                   body_half_m: float = 0.0, body_cost: float = 0.0) -> "RouteGrid":
        """Lethal where the clearance at the coarse cell centre is below ``inflation_m``.

        Between ``inflation_m`` and ``comfort_m`` the cost falls linearly-squared from
        ``cost_scale`` to 0: ``cost_scale * ((comfort - d) / (comfort - lethal))^2``
        (steep near the footprint, flat towards free space, as Nav2's exponential
        decay but reaching 0 at a finite distance). ``lanes`` (any grid; resampled to
        this one's cell centres) adds the lane term weighted by ``wrong_way_cost`` and
        ``off_route_cost`` [per metre], and with ``body_half_m`` (half the car's width) and ``body_cost``
        the car's body over an oncoming lane (:mod:`~sumo_acodwa.planning.lanes`). ``edge_comfort_m``: the
        road edge's cost reaches 0 already there (obstacles keep ``comfort_m``): on a road with lanes the
        car keeps to its lane's centre, which a 3.2 m lane puts 1.6 m from the edge, instead of being
        pushed towards the centre line.
        """
        f = field.spec
        spec = GridSpec.covering(f.x0, f.y0, f.x0 + f.nx * f.cell, f.y0 + f.ny * f.cell, cell_m)
        xs, ys = spec.centres()
        comfort = inflation_m if comfort_m is None else max(float(comfort_m), inflation_m)
        clear = np.empty(spec.shape)
        blocked = np.empty(spec.shape, bool)
        cost = np.zeros(spec.shape)
        graded = cost_scale > 0 and comfort > inflation_m
        f_obst = f_edge = None
        if graded and edge_comfort_m is not None and field.edge is not None:
            f_obst = field.with_values(field.obstacle, field.obstacle, field.obstacle)
            f_edge = field.with_values(field.edge, field.edge, field.edge)
            stretch = (comfort - inflation_m) / max(float(edge_comfort_m) - inflation_m, 1e-6)
        step = max(1, (1 << 18) // spec.nx)   # rows at a time: no box-sized temporaries beyond the grid's own
        for r0 in range(0, spec.ny, step):
            rows = slice(r0, r0 + step)
            gx, gy = np.meshgrid(xs, ys[rows])
            c = field.lookup_xy(gx, gy)
            clear[rows] = c
            b = c < inflation_m
            blocked[rows] = b
            if graded:
                d = c
                if f_obst is not None and f_edge is not None:
                    # obstacles: cost to comfort; the road edge: to edge_comfort (the larger cost counts)
                    d_obst = f_obst.lookup_xy(gx, gy)
                    d_edge = f_edge.lookup_xy(gx, gy)
                    d = np.minimum(d_obst, inflation_m + (d_edge - inflation_m) * stretch)
                u = np.clip((comfort - d) / (comfort - inflation_m), 0.0, 1.0)
                cost[rows] = np.where(b, 0.0, cost_scale * u * u)
        return RouteGrid(spec, blocked, float(inflation_m), cost, clear, float(comfort), lanes,
                         float(wrong_way_cost), float(off_route_cost), float(body_half_m), float(body_cost))

    @staticmethod
    def from_array(blocked: np.ndarray, cell_m: float = 1.0, x0: float = 0.0, y0: float = 0.0,
                   cost: np.ndarray | None = None) -> "RouteGrid":
        """A grid given directly (tests, benchmarks): row 0 is at ``y0``."""
        b = np.asarray(blocked, bool)
        c = None if cost is None else np.asarray(cost, float)
        return RouteGrid(GridSpec(x0, y0, cell_m, b.shape[1], b.shape[0]), b, 0.0, c)

    def move_costs(self) -> np.ndarray:
        """``(ny, nx, 8)`` float: the cost [cells] of move ``MOVES[k]`` out of each cell.

        ``MOVE_LEN[k] * (1 + mean of the two cells' costs)`` (the trapezoid rule along
        the move), ``inf`` where the move is not allowed (:meth:`neighbour_table`).
        Without costs this is the move length, so the optimum is the shortest path.
        With a lane map, the mean of the two cells' lane terms for the move's heading
        (:meth:`lane_costs`) joins the cells' costs.
        """
        ny, nx = self.blocked.shape
        free = np.pad(~self.blocked, 1, constant_values=False)
        c = np.pad(np.asarray(self.cost, float), 1, constant_values=0.0)
        out = np.full((ny, nx, 8), np.inf)
        here = c[1:1 + ny, 1:1 + nx]
        for k, (dr, dc) in enumerate(MOVES):   # one move at a time: no (ny, nx, 8) temporaries
            ok = free[1 + dr:1 + dr + ny, 1 + dc:1 + dc + nx]      # as neighbour_table()
            if dr != 0 and dc != 0:
                ok = ok & free[1 + dr:1 + dr + ny, 1:1 + nx] & free[1:1 + ny, 1 + dc:1 + dc + nx]
            ok = ok & ~self.blocked
            tgt = c[1 + dr:1 + dr + ny, 1 + dc:1 + dc + nx]
            extra = here + tgt
            if self.lanes is not None:
                lk = self.lane_move_cost(slice(None), slice(None), k)
                lt = np.zeros((ny, nx))         # the target cell's lane term, 0 beyond the grid
                lt[max(0, -dr):ny - max(0, dr), max(0, -dc):nx - max(0, dc)] = \
                    lk[max(0, dr):ny + min(0, dr), max(0, dc):nx + min(0, dc)]
                extra = extra + lk + lt
            out[..., k] = np.where(ok, MOVE_LEN[k] * (1.0 + 0.5 * extra), np.inf)
        return out

    def path_cost(self, path: np.ndarray) -> float:
        """Cost [cells] of a legal cell path ``(N, 2)`` under :meth:`move_costs` (its length without costs)."""
        p = np.asarray(path, int).reshape(-1, 2)
        if len(p) < 2:
            return 0.0
        d = np.diff(p, axis=0)
        k = move_index(d[:, 0], d[:, 1])
        cost = cast(np.ndarray, self.cost)   # set in __post_init__
        a = cost[p[:-1, 0], p[:-1, 1]]
        b = cost[p[1:, 0], p[1:, 1]]
        if self.lanes is not None:
            a = a + self.lane_move_cost(p[:-1, 0], p[:-1, 1], k)
            b = b + self.lane_move_cost(p[1:, 0], p[1:, 1], k)
        return float(np.sum(MOVE_LEN[k] * (1.0 + 0.5 * (a + b))))

    def segment_lane_cost(self, a: tuple[int, int], b: tuple[int, int]) -> float:
        """The lane term [cells] of the straight segment between two cell centres: its length times the
        mean lane term of its heading at the samples :meth:`line_of_sight` checks (0 without a lane map)."""
        if self.lanes is None:
            return 0.0
        (r0, c0), (r1, c1) = a, b
        length = math.hypot(r1 - r0, c1 - c0)
        if length == 0.0:
            return 0.0
        n = int(length * 20) + 2
        t = np.linspace(0.0, 1.0, n)
        rows = np.clip(np.floor(r0 + (r1 - r0) * t + 0.5).astype(int), 0, self.spec.ny - 1)
        cols = np.clip(np.floor(c0 + (c1 - c0) * t + 0.5).astype(int), 0, self.spec.nx - 1)
        rate = self._lane_rate(rows, cols, math.atan2(r1 - r0, c1 - c0))
        return float(length * rate.mean())

    def path_lane_costs(self, path: np.ndarray) -> np.ndarray:
        """Cumulative lane term [cells] along a legal cell path ``(N, 2)`` (``(N,)``, starting at 0)."""
        p = np.asarray(path, int).reshape(-1, 2)
        if self.lanes is None or len(p) < 2:
            return np.zeros(len(p))
        d = np.diff(p, axis=0)
        k = move_index(d[:, 0], d[:, 1])
        step = MOVE_LEN[k] * 0.5 * (self.lane_move_cost(p[:-1, 0], p[:-1, 1], k)
                                    + self.lane_move_cost(p[1:, 0], p[1:, 1], k))
        return np.concatenate([[0.0], np.cumsum(step)])

    @property
    def free(self) -> np.ndarray:
        return ~self.blocked

    def is_free(self, rc: tuple[int, int]) -> bool:
        r, c = rc
        return bool(0 <= r < self.spec.ny and 0 <= c < self.spec.nx and not self.blocked[r, c])

    def neighbour_table(self) -> np.ndarray:
        """``(ny, nx, 8)`` bool: move ``MOVES[k]`` from the cell is allowed.

        The target must be free and inside; a diagonal move needs both side cells
        free (no corner cutting).
        """
        ny, nx = self.blocked.shape
        free = np.pad(~self.blocked, 1, constant_values=False)
        ok = np.zeros((ny, nx, 8), bool)
        for k, (dr, dc) in enumerate(MOVES):
            tgt = free[1 + dr:1 + dr + ny, 1 + dc:1 + dc + nx]
            if dr != 0 and dc != 0:
                tgt = tgt & free[1 + dr:1 + dr + ny, 1:1 + nx] & free[1:1 + ny, 1 + dc:1 + dc + nx]
            ok[..., k] = tgt
        ok &= ~self.blocked[..., None]
        return ok

    def nearest_free(self, rc: tuple[int, int], max_radius_cells: int) -> tuple[int, int] | None:
        """The free cell nearest to ``rc`` (Euclidean, ties by row-major order), within a radius."""
        r, c = rc
        if self.is_free(rc):
            return (int(r), int(c))
        rs = slice(max(0, r - max_radius_cells), min(self.spec.ny, r + max_radius_cells + 1))
        cs = slice(max(0, c - max_radius_cells), min(self.spec.nx, c + max_radius_cells + 1))
        sub = ~self.blocked[rs, cs]
        if not sub.any():
            return None
        rr, cc = np.nonzero(sub)
        rr = rr + rs.start
        cc = cc + cs.start
        d = (rr - r) ** 2 + (cc - c) ** 2
        k = int(np.argmin(d))
        if d[k] > max_radius_cells ** 2:
            return None
        return (int(rr[k]), int(cc[k]))

    def line_of_sight(self, a: tuple[int, int], b: tuple[int, int], ignore_start: bool = False) -> bool:
        """True when the straight segment between two cell centres crosses only free cells.

        The segment is sampled every 0.05 cell and every sample's cell is checked
        (a blocked corner clipped by less than that may be missed; the grid is
        already inflated by the puffing radius plus the ego's half width).
        """
        (r0, c0), (r1, c1) = a, b
        n = int(math.hypot(r1 - r0, c1 - c0) * 20) + 2
        t = np.linspace(0.0, 1.0, n)
        rows = np.floor(r0 + (r1 - r0) * t + 0.5).astype(int)
        cols = np.floor(c0 + (c1 - c0) * t + 0.5).astype(int)
        if rows.min() < 0 or cols.min() < 0 or rows.max() >= self.spec.ny or cols.max() >= self.spec.nx:
            return False
        hit = self.blocked[rows, cols]
        if ignore_start:  # a start inside the inflation: only what comes after leaving it counts
            free = np.flatnonzero(~hit)
            hit = hit[free[0]:] if len(free) else hit[:0]
        return not bool(hit.any())


def path_length_cells(path: np.ndarray) -> float:
    """Length of a cell path ``(N, 2)`` in cells (1 per axis move, sqrt 2 per diagonal)."""
    p = np.asarray(path, float)
    if len(p) < 2:
        return 0.0
    return float(np.sum(np.hypot(*np.diff(p, axis=0).T)))


def _move_costs_flat(grid: RouteGrid, move_costs: np.ndarray | None) -> np.ndarray:
    mc = grid.move_costs() if move_costs is None else move_costs
    return np.ascontiguousarray(mc, np.float64).reshape(-1, 8)


def _flat(path: np.ndarray, nx: int) -> np.ndarray:
    """Flat cell indices of an 8-connected cell path (each step a unit move)."""
    p = np.asarray(path, np.int64).reshape(-1, 2)
    if len(p) > 1 and np.abs(np.diff(p, axis=0)).max() > 1:
        raise InputError("not an 8-connected cell path: a step moves more than one cell")
    return p[:, 0] * nx + p[:, 1]


def _unflat(cells: np.ndarray, nx: int) -> np.ndarray:
    return np.stack([cells // nx, cells % nx], -1).astype(int)


@kernel
def _prefix_costs(cells: np.ndarray, mc: np.ndarray, nx: int) -> np.ndarray:
    """Cost of the path up to each of its cells (mc[i, k]: move k out of cell i)."""
    n = len(cells)
    pre = np.zeros(n)
    for i in range(1, n):
        a, b = cells[i - 1], cells[i]
        k = _MOVE_TABLE[b // nx - a // nx + 1, b % nx - a % nx + 1]
        pre[i] = pre[i - 1] + (mc[a, k] if k >= 0 else 0.0)   # k < 0: the cell repeated
    return pre


@kernel
def _remove_loops_flat(cells: np.ndarray, mc: np.ndarray, nx: int, last: np.ndarray) -> np.ndarray:
    """remove_loops on flat cell indices; ``last (N,)``: -1 everywhere (left so on return)."""
    n = len(cells)
    for i in range(n):
        last[cells[i]] = i
    pre = _prefix_costs(cells, mc, nx)
    out = np.empty(n, np.int64)
    out[0] = cells[0]
    m = 1
    i = 0
    while i < n - 1:
        c = cells[i]
        if last[c] > i:          # a repeated cell: jump to its last occurrence (drops a loop)
            i = last[c]
            continue
        best = i + 1
        r, q = c // nx, c % nx
        for k in range(8):
            step = mc[c, k]
            if not step < np.inf:
                continue
            j = last[(r + _MOVES[k, 0]) * nx + q + _MOVES[k, 1]]
            if j > best and step <= pre[j] - pre[i]:
                best = j
        i = best
        out[m] = cells[i]
        m += 1
    for i in range(n):
        last[cells[i]] = -1
    return out[:m]


def remove_loops(path: np.ndarray, grid: RouteGrid, move_costs: np.ndarray | None = None) -> np.ndarray:
    """Shortcut a cell path: from each cell jump to the furthest later cell that is a legal move
    no dearer than the stretch of path it replaces.

    Removes revisits and detours of one cell; the result is still a legal 8-connected
    path (free cells, no corner cutting) and never dearer under :meth:`RouteGrid.path_cost`
    (without costs: never longer). ``move_costs``: ``grid.move_costs()`` if the caller has it.
    """
    path = np.asarray(path, int).reshape(-1, 2)
    if len(path) < 3:
        return path
    nx = grid.spec.nx
    mc = _move_costs_flat(grid, move_costs)
    return _unflat(_remove_loops_flat(_flat(path, nx), mc, nx, np.full(mc.shape[0], -1, np.int64)), nx)


@kernel
def _sight_cost(a: int, b: int, blocked: np.ndarray, cost: np.ndarray, nx: int, ny: int) -> float:
    """Cost of the straight segment between two cell centres, sampled as RouteGrid.line_of_sight
    samples it: ``length * (1 + mean sample cost)``; inf when a sample is blocked or outside."""
    r0, c0, r1, c1 = a // nx, a % nx, b // nx, b % nx
    length = math.hypot(r1 - r0, c1 - c0)
    n = int(length * 20) + 2
    step = 1.0 / (n - 1)           # the same samples as np.linspace(0, 1, n)
    total = 0.0
    for i in range(n):
        t = 1.0 if i == n - 1 else i * step
        r = int(math.floor(r0 + (r1 - r0) * t + 0.5))
        c = int(math.floor(c0 + (c1 - c0) * t + 0.5))
        if r < 0 or c < 0 or r >= ny or c >= nx or blocked[r * nx + c]:
            return np.inf
        total += cost[r * nx + c]
    return length * (1.0 + total / n)


@kernel
def _prune_flat(cells: np.ndarray, blocked: np.ndarray, cost: np.ndarray, nx: int, ny: int) -> np.ndarray:
    n = len(cells)
    pre = np.zeros(n)   # the cell path's cost, any step length (trapezoid rule)
    for i in range(1, n):
        a, b = cells[i - 1], cells[i]
        pre[i] = pre[i - 1] + math.hypot(b // nx - a // nx, b % nx - a % nx) * (1.0 + 0.5 * (cost[a] + cost[b]))
    keep = np.empty(n, np.int64)
    keep[0] = 0
    m = 1
    anchor = 0
    for j in range(2, n):
        if not _sight_cost(cells[anchor], cells[j], blocked, cost, nx, ny) <= pre[j] - pre[anchor] + 1e-9:
            anchor = j - 1
            keep[m] = anchor
            m += 1
    keep[m] = n - 1
    return keep[:m + 1]


def prune_line_of_sight(path: np.ndarray, grid: RouteGrid) -> np.ndarray:
    """Waypoints by string pulling: keep a cell only where the line from the last kept one breaks
    (a blocked sample, as :meth:`RouteGrid.line_of_sight` samples it) or would be dearer than the
    cells it replaces (its length times 1 + the mean cost of its samples; without costs the
    straight line is never dearer, so only sight counts).

    With a lane map the line must also pay no more lane term than the cells it replaces
    (:meth:`RouteGrid.segment_lane_cost`), so a pulled string does not cut a corner across
    the oncoming lane that the cell path kept to its own.
    """
    path = np.asarray(path, int)
    if len(path) <= 2:
        return path
    ny, nx = grid.blocked.shape
    keep = _prune_flat(path[:, 0].astype(np.int64) * nx + path[:, 1], np.ascontiguousarray(grid.blocked).reshape(-1),
                       np.ascontiguousarray(grid.cost, np.float64).reshape(-1), nx, ny)
    if grid.lanes is None:
        return path[keep]
    pre = grid.path_lane_costs(path)
    out = [int(keep[0])]
    for a_i, b_i in zip(keep[:-1], keep[1:]):
        anchor = int(a_i)
        for j in range(anchor + 2, int(b_i) + 1):
            a, b = tuple(path[anchor]), tuple(path[j])
            if grid.segment_lane_cost(a, b) > pre[j] - pre[anchor] + 1e-9 or not grid.line_of_sight(a, b):
                anchor = j - 1
                out.append(anchor)
        out.append(int(b_i))
    return path[np.unique(out)]


@kernel
def _octile_line(a: int, b: int, kind: int, mc: np.ndarray, nx: int, out: np.ndarray, m: int) -> tuple:
    """One of the canonical shortest 8-connected cell lines from a to b: ``kind`` 0 diagonal
    moves first, 1 axis moves first, 2 evenly interleaved. Returns (its cost or inf if a move
    is illegal, m); with ``m >= 0`` writes its cells after ``a`` into ``out[m:]`` and returns
    the new end."""
    dr, dc = b // nx - a // nx, b % nx - a % nx
    sr = (dr > 0) - (dr < 0)
    sc = (dc > 0) - (dc < 0)
    nd = min(abs(dr), abs(dc))
    ns = max(abs(dr), abs(dc)) - nd
    n = nd + ns
    kd = _MOVE_TABLE[sr + 1, sc + 1]
    ka = _MOVE_TABLE[sr + 1, 1] if abs(dr) > abs(dc) else _MOVE_TABLE[1, sc + 1]
    cost = 0.0
    cur = a
    for t in range(1, n + 1):
        if kind == 0:
            diag = t <= nd
        elif kind == 1:
            diag = t > ns
        else:   # the t-th step is diagonal where t / n of the way reaches the next diagonal
            diag = (t * nd) // n - ((t - 1) * nd) // n > 0
        k = kd if diag else ka
        step = mc[cur, k]
        if not step < np.inf:
            return np.inf, m
        cost += step
        cur += _MOVES[k, 0] * nx + _MOVES[k, 1]
        if m >= 0:
            out[m] = cur
            m += 1
    return cost, m


@kernel
def _taut_flat(cells: np.ndarray, mc: np.ndarray, nx: int) -> np.ndarray:
    n = len(cells)
    pre = _prefix_costs(cells, mc, nx)
    out = np.empty(n, np.int64)   # a line is never more cells than the path stretch it replaces
    out[0] = cells[0]
    m = 1
    anchor = 0
    best_kind = -1                # -1: the path's own move to anchor + 1
    j = 2
    while j <= n:
        found = -1
        if j < n:
            a, b = cells[anchor], cells[j]
            dr, dc = abs(b // nx - a // nx), abs(b % nx - a % nx)
            kinds = 3 if (dr != 0 and dc != 0 and dr != dc) else 2
            best = np.inf
            for kind in range(kinds):   # the cheapest legal line (the first on a tie) ...
                c, _ = _octile_line(a, b, np.int64(kind), mc, nx, out, np.int64(-1))
                if c < best - 1e-9:
                    best, found = c, kind
            if not best <= pre[j] - pre[anchor] + 1e-9:   # ... if no dearer than the path
                found = -1
        if found >= 0:
            best_kind = found
            j += 1
            continue
        if best_kind < 0:
            out[m] = cells[anchor + 1]
            m += 1
        else:
            _, m = _octile_line(cells[anchor], cells[j - 1], np.int64(best_kind), mc, nx, out, np.int64(m))
        anchor = j - 1
        if anchor >= n - 1:
            break
        best_kind = -1
        j = anchor + 2
    return out[:m]


def taut_path(path: np.ndarray, grid: RouteGrid, move_costs: np.ndarray | None = None) -> np.ndarray:
    """Local search on a legal cell path: replace sub-paths by shortest octile lines.

    Greedy string pulling on the grid: from an anchor cell, extend to later cells
    while the cheapest of the canonical shortest 8-connected lines to them (diagonal
    first, axis first, interleaved) is legal and no dearer than the path between;
    the result stays a legal grid path and is never dearer under
    :meth:`RouteGrid.path_cost` (without costs: never longer).
    ``move_costs``: ``grid.move_costs()`` if the caller has it.
    """
    path = np.asarray(path, int).reshape(-1, 2)
    if len(path) < 3:
        return path
    nx = grid.spec.nx
    mc = _move_costs_flat(grid, move_costs)
    cells = _flat(path, nx)
    res = _taut_flat(cells, mc, nx)
    pre = _prefix_costs(cells, mc, nx)
    if _prefix_costs(res, mc, nx)[-1] > pre[-1] + 1e-9:  # cannot happen; keep the safer one
        return path
    return _unflat(res, nx)
