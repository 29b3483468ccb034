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
from typing import TYPE_CHECKING

import numpy as np

from sumo_acodwa.geometry import DrivableArea, ShapeSet

if TYPE_CHECKING:  # pragma: no cover
    from sumo_acodwa.planning.lanes import LaneMap

# 8-neighbourhood as (drow, dcol); the first four are the axis moves.
MOVES = np.array([(0, 1), (1, 0), (0, -1), (-1, 0), (1, 1), (1, -1), (-1, -1), (-1, 1)], int)
MOVE_LEN = np.hypot(MOVES[:, 0], MOVES[:, 1])
MOVE_HEADING = np.arctan2(MOVES[:, 0], MOVES[:, 1])   # ENU heading [rad] of each move: (row, col) = (y, x)
_MOVE_TABLE = np.full((3, 3), -1, int)
for _k, (_dr, _dc) in enumerate(MOVES):
    _MOVE_TABLE[_dr + 1, _dc + 1] = _k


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

    Exact up to ``cap_cells``; larger distances are returned as ``cap_cells + 1``.
    Separable brute force over the cap band (two passes of ``O(cap)`` array operations).
    """
    ny, nx = blocked.shape
    big = cap_cells + 1
    # vertical distance to the nearest blocked cell in the same column: two scans
    g = np.empty((ny, nx), np.int32)
    run = np.full(nx, big, np.int32)
    for i in range(ny):
        run = np.where(blocked[i], 0, np.minimum(run + 1, big))
        g[i] = run
    run = np.full(nx, big, np.int32)
    for i in range(ny - 1, -1, -1):
        run = np.where(blocked[i], 0, np.minimum(run + 1, big))
        np.minimum(g[i], run, out=g[i])
    g2 = g.astype(np.float64) ** 2
    d2 = g2.copy()
    for k in range(1, cap_cells + 1):
        if k >= nx:
            break
        kk = float(k * k)
        np.minimum(d2[:, :-k], g2[:, k:] + kk, out=d2[:, :-k])
        np.minimum(d2[:, k:], g2[:, :-k] + kk, out=d2[:, k:])
    return np.minimum(np.sqrt(d2), big)


def _edge_field(area: DrivableArea, spec: GridSpec, cap_m: float) -> np.ndarray:
    """Distance [m] from each cell centre to the road edge (0 off the road), capped by the EDT.

    The on-road mask is the area's scanline raster (:meth:`DrivableArea.rasterise`).
    """
    cell_m = spec.cell
    inside = area.rasterise(spec.x0, spec.y0, cell_m, spec.nx, spec.ny)
    cap_cells = int(math.ceil(cap_m / cell_m))
    # distance to the nearest off-road centre, less half a cell: the road edge lies between
    edge = capped_edt(~inside, cap_cells) * cell_m - 0.5 * cell_m
    return np.where(inside, np.maximum(edge, 0.0), 0.0)


@dataclass(frozen=True)
class ClearanceField:
    """Distance [m] from each fine cell centre to static obstacles and the road boundary (capped)."""

    spec: GridSpec
    dist: np.ndarray      # (ny, nx) float, min of the two below
    obstacle: np.ndarray  # (ny, nx) float, exact distance to the nearest static obstacle (capped)
    cap_m: float
    edge: np.ndarray | None = None   # (ny, nx) float, distance to the road edge (capped), None: not kept

    def edge_only(self) -> "ClearanceField":
        """The same field with the road edge alone (obstacles removed), for exact refinements:
        obstacles are then measured exactly and only the edge comes from the raster."""
        e = self.dist if self.edge is None else self.edge
        return ClearanceField(self.spec, e, e, self.cap_m, e)

    @staticmethod
    def build(area: DrivableArea, obstacles: ShapeSet, cell_m: float, cap_m: float,
              bbox: tuple[float, float, float, float] | None = None, cache: dict | None = None) -> "ClearanceField":
        """Field over ``bbox`` (default: the drivable area's bounds) at ``cell_m``.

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
            cache.update(key=(spec, cap_m, id(area)), edge=_edge_field(area, spec, cap_m), patches={})
        patches: dict = cache["patches"]
        xs, ys = spec.centres()
        obst = np.full(spec.shape, cap_m, dtype=np.float64)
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
                if rs.stop > rs.start and cs.stop > cs.start:
                    gx, gy = np.meshgrid(xs[cs], ys[rs])
                    pts = np.stack([gx.ravel(), gy.ravel()], -1)
                    patch = (rs, cs, one.distance_to_points(pts)[:, 0].reshape(gx.shape))
                patches[key] = patch
            if patches[key] is not None:
                rs, cs, d = patches[key]
                np.minimum(obst[rs, cs], d, out=obst[rs, cs])
        for key in [k for k in patches if k not in used]:   # obstacles that have gone
            del patches[key]
        edge = np.minimum(cache["edge"], cap_m)
        edge[0, :] = edge[-1, :] = 0.0  # the border reads 0, so lookups off the field are blocked
        edge[:, 0] = edge[:, -1] = 0.0
        dist = np.minimum(obst, edge)
        return ClearanceField(spec, dist, np.minimum(obst, cap_m), float(cap_m), edge)

    def lookup(self, xy: np.ndarray) -> np.ndarray:
        """Lower bound [m] on the clearance of points ``(..., 2)``: ``d(c) - |p - c|``.

        ``c`` is the centre of the cell holding ``p``; points outside the field
        read the border cells, which are 0.
        """
        return self.lookup_xy(xy[..., 0], xy[..., 1])

    def lookup_xy(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """:meth:`lookup` with the coordinates in two arrays."""
        s = self.spec
        inv = 1.0 / s.cell
        fx = (x - s.x0) * inv
        fy = (y - s.y0) * inv
        ci = np.floor(fx).astype(np.intp)
        ri = np.floor(fy).astype(np.intp)
        np.clip(ci, 0, s.nx - 1, out=ci)
        np.clip(ri, 0, s.ny - 1, out=ri)
        dx = fx - ci - 0.5
        dy = fy - ri - 0.5
        return self._flat[ri * s.nx + ci] - np.sqrt(dx * dx + dy * dy) * s.cell

    @property
    def _flat(self) -> np.ndarray:
        return self.dist.reshape(-1)


@dataclass(frozen=True)
class RouteGrid:
    """Coarse costmap for the global planners.

    ``blocked (ny, nx)`` bool: lethal cells; ``cost (ny, nx)`` float >= 0: the extra cost
    factor of entering a cell (0 = free space); ``clearance (ny, nx)``: the clearance
    lower bound [m] at each cell centre the grid was built from (inf for grids given
    directly). ``inflation_m`` is the lethal distance (kept under its old name).

    ``lanes``: a lane map on this grid's spec (None: no lane term); ``wrong_way_cost`` and
    ``off_route_cost`` [per metre] weigh it (:func:`~sumo_acodwa.planning.lanes.lane_cost`).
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

    def __post_init__(self) -> None:
        if self.cost is None:
            object.__setattr__(self, "cost", np.zeros(self.blocked.shape))
        if self.clearance is None:
            object.__setattr__(self, "clearance", np.where(self.blocked, 0.0, np.inf))
        if self.lanes is not None:
            object.__setattr__(self, "lanes", self.lanes.resample(self.spec))

    def lane_costs(self) -> np.ndarray | None:
        """``(ny, nx, 8)`` float: the lane term [per cell length] of leaving or entering each cell by
        move ``MOVES[k]`` (its heading :data:`MOVE_HEADING`), or None without a lane map."""
        if self.lanes is None:
            return None
        cached = self.__dict__.get("_lane_costs")
        if cached is None:
            from sumo_acodwa.planning.lanes import lane_cost
            ln = self.lanes
            cached = lane_cost(ln.direction[..., None], ln.on_route[..., None], MOVE_HEADING,
                               self.wrong_way_cost, self.off_route_cost)
            object.__setattr__(self, "_lane_costs", cached)
        return cached

    @staticmethod
    def from_field(field: ClearanceField, cell_m: float, inflation_m: float, comfort_m: float | None = None,
                   cost_scale: float = 0.0, lanes: "LaneMap | None" = None, wrong_way_cost: float = 0.0,
                   off_route_cost: float = 0.0) -> "RouteGrid":
        """Lethal where the clearance at the coarse cell centre is below ``inflation_m``.

        Between ``inflation_m`` and ``comfort_m`` the cost falls linearly-squared from
        ``cost_scale`` to 0: ``cost_scale * ((comfort - d) / (comfort - lethal))^2``
        (steep near the footprint, flat towards free space, as Nav2's exponential
        decay but reaching 0 at a finite distance). ``lanes`` (any grid; resampled to
        this one's cell centres) adds the lane term weighted by ``wrong_way_cost`` and
        ``off_route_cost`` [per metre].
        """
        f = field.spec
        spec = GridSpec.covering(f.x0, f.y0, f.x0 + f.nx * f.cell, f.y0 + f.ny * f.cell, cell_m)
        xs, ys = spec.centres()
        gx, gy = np.meshgrid(xs, ys)
        clear = field.lookup(np.stack([gx, gy], -1))
        blocked = clear < inflation_m
        comfort = inflation_m if comfort_m is None else max(float(comfort_m), inflation_m)
        if cost_scale > 0 and comfort > inflation_m:
            u = np.clip((comfort - clear) / (comfort - inflation_m), 0.0, 1.0)
            cost = np.where(blocked, 0.0, cost_scale * u * u)
        else:
            cost = np.zeros(blocked.shape)
        return RouteGrid(spec, blocked, float(inflation_m), cost, clear, float(comfort), lanes,
                         float(wrong_way_cost), float(off_route_cost))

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
        ok = self.neighbour_table()
        c = np.pad(np.asarray(self.cost, float), 1, constant_values=0.0)
        lc = self.lane_costs()
        lp = None if lc is None else np.pad(lc, ((1, 1), (1, 1), (0, 0)), constant_values=0.0)
        out = np.full((ny, nx, 8), np.inf)
        here = c[1:1 + ny, 1:1 + nx]
        for k, (dr, dc) in enumerate(MOVES):
            tgt = c[1 + dr:1 + dr + ny, 1 + dc:1 + dc + nx]
            extra = here + tgt
            if lp is not None:
                extra = extra + lc[..., k] + lp[1 + dr:1 + dr + ny, 1 + dc:1 + dc + nx, k]
            out[..., k] = np.where(ok[..., k], MOVE_LEN[k] * (1.0 + 0.5 * extra), np.inf)
        return out

    def path_cost(self, path: np.ndarray) -> float:
        """Cost [cells] of a legal cell path ``(N, 2)`` under :meth:`move_costs` (its length without costs)."""
        p = np.asarray(path, int).reshape(-1, 2)
        if len(p) < 2:
            return 0.0
        d = np.diff(p, axis=0)
        k = move_index(d[:, 0], d[:, 1])
        a = self.cost[p[:-1, 0], p[:-1, 1]]
        b = self.cost[p[1:, 0], p[1:, 1]]
        lc = self.lane_costs()
        if lc is not None:
            a = a + lc[p[:-1, 0], p[:-1, 1], k]
            b = b + lc[p[1:, 0], p[1:, 1], k]
        return float(np.sum(MOVE_LEN[k] * (1.0 + 0.5 * (a + b))))

    def segment_lane_cost(self, a: tuple[int, int], b: tuple[int, int]) -> float:
        """The lane term [cells] of the straight segment between two cell centres: its length times the
        mean lane term of its heading at the samples :meth:`line_of_sight` checks (0 without a lane map)."""
        if self.lanes is None:
            return 0.0
        from sumo_acodwa.planning.lanes import lane_cost
        (r0, c0), (r1, c1) = a, b
        length = math.hypot(r1 - r0, c1 - c0)
        if length == 0.0:
            return 0.0
        n = int(length * 20) + 2
        t = np.linspace(0.0, 1.0, n)
        rows = np.clip(np.floor(r0 + (r1 - r0) * t + 0.5).astype(int), 0, self.spec.ny - 1)
        cols = np.clip(np.floor(c0 + (c1 - c0) * t + 0.5).astype(int), 0, self.spec.nx - 1)
        ln = self.lanes
        rate = lane_cost(ln.direction[rows, cols], ln.on_route[rows, cols], math.atan2(r1 - r0, c1 - c0),
                         self.wrong_way_cost, self.off_route_cost)
        return float(length * rate.mean())

    def path_lane_costs(self, path: np.ndarray) -> np.ndarray:
        """Cumulative lane term [cells] along a legal cell path ``(N, 2)`` (``(N,)``, starting at 0)."""
        p = np.asarray(path, int).reshape(-1, 2)
        lc = self.lane_costs()
        if lc is None or len(p) < 2:
            return np.zeros(len(p))
        d = np.diff(p, axis=0)
        k = move_index(d[:, 0], d[:, 1])
        step = MOVE_LEN[k] * 0.5 * (lc[p[:-1, 0], p[:-1, 1], k] + lc[p[1:, 0], p[1:, 1], k])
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


def remove_loops(path: np.ndarray, grid: RouteGrid) -> np.ndarray:
    """Shortcut a cell path: from each cell jump to the furthest later cell that is a legal move.

    Removes revisits and detours of one cell; the result is still a legal
    8-connected path (free cells, no corner cutting) and never longer.
    """
    path = [tuple(map(int, p)) for p in np.asarray(path)]
    if len(path) < 3:
        return np.asarray(path, int).reshape(-1, 2)
    table = grid.neighbour_table()
    last = {}
    for i, p in enumerate(path):
        last[p] = i
    out = [path[0]]
    i = 0
    while i < len(path) - 1:
        r, c = path[i]
        best = i + 1
        # a repeated cell: jump to its last occurrence
        if last[path[i]] > i:
            i = last[path[i]]
            continue
        for k, (dr, dc) in enumerate(MOVES):
            q = (r + int(dr), c + int(dc))
            j = last.get(q, -1)
            if j > best and table[r, c, k]:
                best = j
        i = best
        out.append(path[i])
    return np.asarray(out, int)


def prune_line_of_sight(path: np.ndarray, grid: RouteGrid) -> np.ndarray:
    """Waypoints by string pulling: keep a cell only where the line from the last kept one breaks.

    With a lane map the line must also pay no more lane term than the cells it replaces
    (:meth:`RouteGrid.segment_lane_cost`), so a pulled string does not cut a corner across
    the oncoming lane that the cell path kept to its own.
    """
    path = np.asarray(path, int)
    if len(path) <= 2:
        return path
    lanes = grid.lanes is not None
    pre = grid.path_lane_costs(path) if lanes else None
    keep = [0]
    anchor = 0
    for j in range(2, len(path)):
        a, b = tuple(path[anchor]), tuple(path[j])
        if not grid.line_of_sight(a, b) or (lanes and grid.segment_lane_cost(a, b) > pre[j] - pre[anchor] + 1e-9):
            anchor = j - 1
            keep.append(anchor)
    keep.append(len(path) - 1)
    return path[keep]


def _octile_lines(a: tuple[int, int], b: tuple[int, int]) -> list[np.ndarray]:
    """The three canonical shortest 8-connected cell lines from a to b (diagonal first,
    axis first, evenly interleaved), each ``(n, 2)`` including both ends."""
    dr, dc = b[0] - a[0], b[1] - a[1]
    sr, sc = int(np.sign(dr)), int(np.sign(dc))
    nd = min(abs(dr), abs(dc))
    ns = max(abs(dr), abs(dc)) - nd
    diag = (sr, sc)
    axis = (sr, 0) if abs(dr) > abs(dc) else (0, sc)
    n = nd + ns
    orders = [[diag] * nd + [axis] * ns, [axis] * ns + [diag] * nd]
    if nd and ns:
        # interleave: the k-th diagonal goes where k/nd of the way is reached
        k = np.floor((np.arange(1, n + 1) * nd) / n).astype(int)
        is_diag = np.diff(np.r_[0, k]) > 0
        orders.append([diag if d else axis for d in is_diag])
    lines = []
    for steps in orders:
        s = np.asarray(steps, int).reshape(-1, 2)
        lines.append(np.vstack([np.asarray(a, int)[None], np.asarray(a, int) + np.cumsum(s, axis=0)]))
    return lines


def _legal_line(line: np.ndarray, grid: RouteGrid, table: np.ndarray) -> bool:
    if len(line) < 2:
        return True
    if not grid.spec.inside(line).all():
        return False
    d = np.diff(line, axis=0)
    k = move_index(d[:, 0], d[:, 1])
    return bool(np.all(table[line[:-1, 0], line[:-1, 1], k]))


def taut_path(path: np.ndarray, grid: RouteGrid) -> np.ndarray:
    """Local search on a legal cell path: replace sub-paths by shortest octile lines.

    Greedy string pulling on the grid: from an anchor cell, extend to later
    cells while one of the canonical shortest 8-connected lines to them is
    legal; the result stays a legal grid path and is never longer.
    """
    path = np.asarray(path, int)
    if len(path) < 3:
        return path
    table = grid.neighbour_table()
    out = [path[:1]]
    anchor = 0
    best_line = path[0:2]
    j = 2
    while j <= len(path):
        found = None
        if j < len(path):
            for line in _octile_lines(tuple(path[anchor]), tuple(path[j])):
                if _legal_line(line, grid, table):
                    found = line
                    break
        if found is not None:
            best_line = found
            j += 1
            continue
        out.append(best_line[1:])
        anchor = j - 1
        if anchor >= len(path) - 1:
            break
        best_line = path[anchor:anchor + 2]
        j = anchor + 2
    res = np.vstack(out)
    if path_length_cells(res) > path_length_cells(path) + 1e-9:  # cannot happen; keep the safer one
        return path
    return res
