"""The raster: a regular grid of square cells, and arrays on it stored in tiles.

:class:`GridSpec` places a grid in the world (lower-left corner, cell size, rows and
columns). The fine fields along a route hold only the tiles of ``TILE x TILE`` cells
that contain a cell centre of the drivable area (:func:`tiled_mask`), all others
reading one shared tile: a 2 km route's corridor, not its bounding box.
:class:`TiledArray` is such an array; :func:`tile_cell` and :func:`tile_cells` index
its flat storage (compiled and numpy).

Cells are indexed ``(row, col) = (iy, ix)``; world points are ``(x, y)`` [m].
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.jit import kernel


@dataclass(frozen=True)
class GridSpec:
    """A regular grid: lower-left corner ``(x0, y0)`` [m], square cell [m], ``ny`` rows x ``nx`` cols."""

    x0: float
    y0: float
    cell: float
    nx: int
    ny: int

    @staticmethod
    def covering(xmin: float, ymin: float, xmax: float, ymax: float, cell: float) -> GridSpec:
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


# ----------------------------------------------------------------------------- tiles

#: the fine fields are stored in square tiles of TILE x TILE cells; only the tiles holding a cell centre of
#: the drivable area are allocated (a 2 km route's corridor, not its bounding box)
TILE_SHIFT = 5
TILE = 1 << TILE_SHIFT
TILE_MASK = TILE - 1
TILE_CELLS = TILE * TILE


def row_blocks(spec: GridSpec) -> Iterator[tuple[slice, np.ndarray, np.ndarray]]:
    """``(rows, x, y)``: the cell centres of the grid, a block of rows at a time (``x``, ``y`` of shape
    ``(rows, nx)``), so that a pass over a box-sized grid allocates no box-sized temporaries."""
    xs, ys = spec.centres()
    step = max(1, (1 << 18) // max(spec.nx, 1))
    for r0 in range(0, spec.ny, step):
        rows = slice(r0, r0 + step)
        gx, gy = np.meshgrid(xs, ys[rows])
        yield rows, gx, gy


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
    def of_tiles(spec: GridSpec, keep: np.ndarray, dtype: npt.DTypeLike, fill: float | bool) -> TiledArray:
        """Tiles where ``keep (nty, ntx)`` bool holds (slots in row-major order), every cell ``fill``."""
        keep = np.asarray(keep, bool)
        tiles = np.zeros(keep.shape, np.int64)
        tiles[keep] = np.arange(1, int(keep.sum()) + 1)
        return TiledArray(spec, tiles, np.full((1 + int(keep.sum()), TILE, TILE), fill, dtype))

    @staticmethod
    def of_dense(a: np.ndarray, spec: GridSpec, fill: float | bool = 0) -> TiledArray:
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
def _mark_tiles(rows: np.ndarray, c0: np.ndarray, c1: np.ndarray, tiles: np.ndarray, ntx: int) -> int:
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
def _fill_spans(rows: np.ndarray, c0: np.ndarray, c1: np.ndarray, tiles: np.ndarray, nx: int, flat: np.ndarray) -> None:
    """Set the cells of the spans (row ``rows[k]``, columns ``c0[k] <= c < c1[k]``) to 1 in the tiled ``flat``."""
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
def _zero_border(flat: np.ndarray, tiles: np.ndarray, nx: int, ny: int) -> None:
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
