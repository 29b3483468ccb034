"""The route grid (for ACO and A*): a coarse graded costmap on the clearance field.

:class:`RouteGrid` (``map.route_cell_m``) is Nav2's inflation layer read for the paper's
raster: a cell is lethal (blocked) only where the ego's footprint would touch -- its centre
closer than ``lethal_m`` (half the ego's width plus the hard minimum clearance) to an obstacle
or the road boundary -- and beyond that it carries a cost that decays with the clearance until
``comfort_m`` (half width + the paper's puffing radius + the route margin), where it is 0.
Moving into a cell costs its move length times ``1 + cost``; ACO (eqs 1 and 3) and A* both read
:meth:`RouteGrid.move_costs`, so they prefer wide gaps and still find narrow ones. With a
:class:`~sumo_acodwa.planning.lanes.LaneMap` the move also pays the lane term of
:func:`~sumo_acodwa.planning.lanes.lane_cost` for its heading (against the lane, off the
route, on a route lane's last stretch where it does not lead on to the route's next edge:
:data:`~sumo_acodwa.planning.lanes.ROUTE_END`), trapezoid rule as the clearance cost.

The 8-neighbourhood moves (:data:`MOVES`, their lengths and headings) are the grid's; the
operations on cell paths are :mod:`~sumo_acodwa.planning.paths`'.

Cells are indexed ``(row, col) = (iy, ix)``; world points are ``(x, y)`` [m].
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import cast

import numpy as np

from sumo_acodwa.planning.clearance_field import ClearanceField
from sumo_acodwa.planning.lanes import LaneMap, lane_cost
from sumo_acodwa.planning.raster import TILE, GridSpec, TiledArray, row_blocks, tile_counts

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
class RouteGrid:
    """Coarse costmap for the global planners.

    ``blocked (ny, nx)`` bool: lethal cells; ``cost (ny, nx)`` float >= 0: the extra cost
    factor of entering a cell (0 = free space); ``clearance (ny, nx)``: the clearance
    lower bound [m] at each cell centre the grid was built from (inf for grids given
    directly), or None for a grid built from a field (``source``), which reads it there when asked
    (:meth:`clearances`: only the search for the narrowest gap of a refused route does, and the
    grid does not keep a box-sized array for it). ``inflation_m`` is the lethal distance (kept
    under its old name).

    ``cost`` is held in tiles of ``TILE x TILE`` cells, only those with a cell whose cost is not 0 (a
    corridor's box is mostly off the road, blocked at cost 0, or free and far from anything): reading
    ``cost`` gives the dense float64 array, its values as given (allocated at each read; :meth:`cost_at`
    reads cells).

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
    lanes: LaneMap | None = None
    wrong_way_cost: float = 0.0
    off_route_cost: float = 0.0
    body_half_m: float = 0.0
    body_cost: float = 0.0
    source: ClearanceField | None = None   # the fine field the grid was built from (its clearance's)

    def __post_init__(self) -> None:
        if self.cost is None:
            object.__setattr__(self, "cost", np.zeros(self.blocked.shape))
        if self.clearance is None and self.source is None:
            object.__setattr__(self, "clearance", np.where(self.blocked, 0.0, np.inf))
        if self.lanes is not None:   # the slack only when the body term is charged
            object.__setattr__(self, "lanes", self.lanes.resample(self.spec, self.body_half_m > 0.0 and self.body_cost > 0.0))

    def clearances(self) -> np.ndarray:
        """``(ny, nx)``: the clearance lower bound [m] at each cell centre (``clearance``, or read from
        ``source`` as :meth:`from_field` read it, the same values)."""
        if self.clearance is not None:
            return self.clearance
        assert self.source is not None
        out = np.empty(self.spec.shape)
        for rows, gx, gy in row_blocks(self.spec):
            out[rows] = self.source.lookup_xy(gx, gy)
        return out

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
        ln = self.lanes
        assert ln is not None
        body = ln.slack is not None and self.body_half_m > 0.0 and self.body_cost > 0.0
        d, r, sl = ln.values(rows, cols, body)
        if sl is None:
            return lane_cost(d, r, heading, self.wrong_way_cost, self.off_route_cost)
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
                   cost_scale: float = 0.0, lanes: LaneMap | None = None, wrong_way_cost: float = 0.0,
                   off_route_cost: float = 0.0, edge_comfort_m: float | None = None,
                   body_half_m: float = 0.0, body_cost: float = 0.0) -> RouteGrid:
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
        comfort = inflation_m if comfort_m is None else max(float(comfort_m), inflation_m)
        blocked = np.empty(spec.shape, bool)
        cost = np.zeros(spec.shape)
        graded = cost_scale > 0 and comfort > inflation_m
        f_obst = f_edge = None
        if graded and edge_comfort_m is not None and field.edge is not None:
            f_obst, f_edge = field.part("obstacle"), field.part("edge")
            stretch = (comfort - inflation_m) / max(float(edge_comfort_m) - inflation_m, 1e-6)
        for rows, gx, gy in row_blocks(spec):
            c = field.lookup_xy(gx, gy)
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
        return RouteGrid(spec, blocked, float(inflation_m), cost, None, float(comfort), lanes,
                         float(wrong_way_cost), float(off_route_cost), float(body_half_m), float(body_cost), field)

    @staticmethod
    def from_array(blocked: np.ndarray, cell_m: float = 1.0, x0: float = 0.0, y0: float = 0.0,
                   cost: np.ndarray | None = None) -> RouteGrid:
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
        free_rc = np.nonzero(~self.blocked) if self.lanes is not None else None
        for k, (dr, dc) in enumerate(MOVES):   # one move at a time: no (ny, nx, 8) temporaries
            ok = free[1 + dr:1 + dr + ny, 1 + dc:1 + dc + nx]      # as neighbour_table()
            if dr != 0 and dc != 0:
                ok = ok & free[1 + dr:1 + dr + ny, 1:1 + nx] & free[1:1 + ny, 1 + dc:1 + dc + nx]
            ok = ok & ~self.blocked
            tgt = c[1 + dr:1 + dr + ny, 1 + dc:1 + dc + nx]
            extra = here + tgt
            if self.lanes is not None:
                # the lane term at the free cells only: a move is allowed only between two of them
                assert free_rc is not None
                lk = np.zeros((ny, nx))
                lk[free_rc] = self.lane_move_cost(free_rc[0], free_rc[1], k)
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
        a = self.cost_at(p[:-1, 0], p[:-1, 1])
        b = self.cost_at(p[1:, 0], p[1:, 1])
        if self.lanes is not None:
            a = a + self.lane_move_cost(p[:-1, 0], p[:-1, 1], k)
            b = b + self.lane_move_cost(p[1:, 0], p[1:, 1], k)
        return float(np.sum(MOVE_LEN[k] * (1.0 + 0.5 * (a + b))))

    def segment_lane_cost(self, a: tuple[int, int], b: tuple[int, int]) -> float:
        """The lane term [cells] of the straight segment between two cell centres: its length times the
        mean lane term of its heading at the samples :meth:`line_of_sight` checks (0 without a lane map;
        :meth:`sight_lane_costs` of the one segment)."""
        return float(self.sight_lane_costs(a, np.array([b]))[0][0])

    def sight_lane_costs(self, a: tuple[int, int], ends: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """For the straight segments from cell centre ``a`` to each of ``ends (J, 2)``: their lane terms
        [cells] (each segment's length times the mean lane term of its heading at the samples
        :meth:`line_of_sight` checks, 0 without a lane map) and whether each has line of sight
        (:meth:`line_of_sight`), each ``(J,)``, read in one pass over all their samples."""
        ends = np.asarray(ends, int).reshape(-1, 2)
        if not len(ends):
            return np.zeros(0), np.zeros(0, bool)
        r0, c0 = int(a[0]), int(a[1])
        d = ends - np.array([r0, c0])
        lengths = [math.hypot(dr, dc) for dr, dc in d.tolist()]
        counts = np.array([int(length * 20) + 2 for length in lengths])
        # np.linspace(0, 1, n) of each segment, as it computes it: i * (1 / (n - 1)), the last 1 exactly
        seg = np.repeat(np.arange(len(counts)), counts)
        starts = np.concatenate([[0], np.cumsum(counts)[:-1]])
        i = np.arange(len(seg), dtype=float) - starts[seg]
        t = i * (1.0 / (counts - 1.0))[seg]
        t[starts + counts - 1] = 1.0
        rows = np.floor(r0 + d[seg, 0].astype(float) * t + 0.5).astype(int)
        cols = np.floor(c0 + d[seg, 1].astype(float) * t + 0.5).astype(int)
        ny, nx = self.spec.ny, self.spec.nx
        inside = (rows >= 0) & (cols >= 0) & (rows < ny) & (cols < nx)
        rc, cc = np.clip(rows, 0, ny - 1), np.clip(cols, 0, nx - 1)
        sight = ~np.logical_or.reduceat(self.blocked[rc, cc] | ~inside, starts)
        cost = np.zeros(len(counts))
        if self.lanes is not None:
            heading = np.array([math.atan2(dr, dc) for dr, dc in d.tolist()])
            # a segment's samples fall in runs of one cell (20 a cell length): the rate (a function of the cell
            # and the heading) read once a run, then repeated to every sample of it
            head = np.ones(len(seg), bool)
            head[1:] = (rc[1:] != rc[:-1]) | (cc[1:] != cc[:-1]) | (seg[1:] != seg[:-1])
            at = np.flatnonzero(head)
            rate = np.repeat(self._lane_rate(rc[at], cc[at], heading[seg[at]]), np.diff(np.append(at, len(seg))))
            for k, (o, n) in enumerate(zip(starts.tolist(), counts.tolist())):
                if lengths[k] > 0.0:
                    cost[k] = float(lengths[k] * rate[o:o + n].mean())
        return cost, sight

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

    def cost_at(self, rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
        """``cost`` at in-grid cells ``(rows, cols)`` (index arrays), without the dense array."""
        t = cast(TiledArray, self._cost_tiles)   # type: ignore[attr-defined]   # set by the cost setter
        return t.at(np.asarray(rows), np.asarray(cols))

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


def _get_cost(self: RouteGrid) -> np.ndarray | None:
    t = self._cost_tiles    # type: ignore[attr-defined]
    return None if t is None else t.dense()


def _set_cost(self: RouteGrid, value: np.ndarray | None) -> None:
    """Store ``cost`` in the tiles that hold a value other than 0 (by its bits: -0.0 is kept)."""
    if value is None:
        object.__setattr__(self, "_cost_tiles", None)
        return
    a = np.asarray(value, float)
    spec = self.spec
    if a.shape != spec.shape:
        raise ValueError(f"route grid cost {a.shape} does not match the grid {spec.shape}")
    nty, ntx = tile_counts(spec)
    pad = np.zeros((nty * TILE, ntx * TILE))
    pad[:spec.ny, :spec.nx] = a
    blocks = pad.reshape(nty, TILE, ntx, TILE).transpose(0, 2, 1, 3)
    keep = (blocks.view(np.int64) != 0).any(axis=(2, 3))
    t = TiledArray.of_tiles(spec, keep, np.float64, 0.0)
    t.data[1:] = blocks[keep]
    object.__setattr__(self, "_cost_tiles", t)


# ``cost`` is a dataclass field (the constructor's argument) held through this property's tiles
RouteGrid.cost = property(_get_cost, _set_cost)   # type: ignore[assignment]
