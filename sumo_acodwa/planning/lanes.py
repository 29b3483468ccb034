"""Lanes and their travel directions as a raster: the cost of driving against a lane or off the route.

A free-space planner on the drivable area sees a two-way road as one wide
strip: on real networks its routes used the oncoming lane (and even the
opposite carriageway), which meets SUMO traffic head on. :class:`LaneMap`
holds, per cell of a :class:`~sumo_acodwa.planning.raster.GridSpec`:

- ``direction``: the travel direction of the lane the cell centre lies on (ENU
  [rad]; NaN where no lane: junctions, off-road); a centre covered by several
  lanes takes the lane whose centreline is nearest;
- ``on_route``: the lane's state on the ego's route (uint8): :data:`OFF_ROUTE` (0), the lane is not of
  a route edge; :data:`ON_ROUTE` (1), it is; :data:`ROUTE_END` (2), it is, but it does not lead on to the
  route's next edge, and the cell lies on its last stretch before the junction;
- ``slack``: how far [m] the cell centre lies inside that lane's edge (half its
  width less the distance to its centreline).

:func:`lane_cost` turns that into an extra cost per metre of a motion with
heading ``h`` (added to the route grid's move costs and to the Hybrid A*'s arcs):
``wrong_way_cost`` where ``cos(h - d) < WRONG_WAY_COS`` (driving against the
lane: allowed, to pass an obstacle, but dear), plus ``off_route_cost`` on lane
cells that are not on the route's edges (so the route keeps to the ego's SUMO
route over an equally short parallel street), plus ``wrong_way_cost`` again on
:data:`ROUTE_END` cells, whatever the heading: before a junction the route keeps
to a lane connected to the route's next edge, as SUMO's strategic lane choice
does, and enters the junction only from such a lane (a lane change there costs a
few metres of those cells, a run along the unconnected lane all of its stretch;
``off_route_cost`` is too cheap to pay for the S-curve of a lane change). Only
the last stretch is marked (``sim/scene.py``), so a lane that does not lead on
still serves to pass a parked car farther from the junction. Junction cells cost nothing: a
turn through a junction has no single lane direction. A crossing move (heading
perpendicular to the lane) costs nothing, so only the distance driven against a
lane is paid.

The car has a body: with ``half_width`` (half the car's width [m]) a centre closer
than that to its lane's edge puts the body over the edge. Where a side of the car
(the point ``half_width`` left or right of the centre) then lies on a lane against
the heading -- the oncoming lane of a two-way street -- the motion pays
``body_cost`` (``planner.lane_body_cost``; 2.0 by default, 0 off) times the share of
the car's width over the edge, ``clamp((half_width - slack) / width, 0, 1)``: 0
for a car inside its lane, 0.5 with its centre on the centre line. A side over a
lane of the same direction (a lane change) or off the road pays nothing. Without
it a centre anywhere in the lane costs alike, and a route the start pose does not
pin may run along the centre line, half the car in the oncoming lane.

Built from plain data (:meth:`LaneMap.from_lanes`), so the planning core needs
no SUMO; ``sim/scene.py`` reads the lanes from a SUMO network.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field, replace

import numpy as np

from sumo_acodwa.errors import InputError
from sumo_acodwa.jit import kernel
from sumo_acodwa.planning.raster import (
    TILE,
    TILE_MASK,
    TILE_SHIFT,
    GridSpec,
    TiledArray,
    row_blocks,
    tile_cell,
    tile_cells,
    tile_counts,
)

#: a motion counts as against the lane when cos(heading - lane direction) is below this [-]
#: (more than ~107 deg off the lane's direction; a lane change at 45 deg is not)
WRONG_WAY_COS = -0.3

#: the lane states of :attr:`LaneMap.on_route`: not a lane of the route's edges; one of them; one of them
#: on its last stretch before a junction, where it does not lead on to the route's next edge
OFF_ROUTE, ON_ROUTE, ROUTE_END = 0, 1, 2

#: ``(centreline (K, 2) [m], width [m], on the route)``, or with a fourth item ``end_m`` [m]: the lane (on
#: the route) does not lead on to the route's next edge, and its last ``end_m`` metres are :data:`ROUTE_END`
Lane = (tuple[Sequence[Sequence[float]] | np.ndarray, float, bool]
        | tuple[Sequence[Sequence[float]] | np.ndarray, float, bool, float])


def lane_cost(direction: np.ndarray, on_route: np.ndarray, heading: np.ndarray | float,
              wrong_way_cost: float, off_route_cost: float, slack: np.ndarray | None = None,
              half_width: float = 0.0, side_opposed: np.ndarray | None = None, body_cost: float = 0.0) -> np.ndarray:
    """Extra cost [per metre] of moving with ``heading`` [rad] over cells of lane ``direction`` (NaN: no lane).

    ``wrong_way_cost`` where ``cos(heading - direction) < WRONG_WAY_COS``, plus
    ``off_route_cost`` on lane cells not ``on_route`` (:data:`OFF_ROUTE`), plus ``wrong_way_cost`` on
    :data:`ROUTE_END` cells (``on_route`` a bool array has none); 0 off the lanes; with ``slack``,
    ``half_width`` > 0 and ``side_opposed`` (a side of the car on a lane against ``heading``,
    :meth:`LaneMap.sides_opposed`), plus :func:`body_share` x ``body_cost`` there (module doc).
    Broadcasts.
    """
    d = np.asarray(direction, float)
    lane = np.isfinite(d)
    with np.errstate(invalid="ignore"):
        wrong = lane & (np.cos(np.asarray(heading, float) - d) < WRONG_WAY_COS)
    state = np.asarray(on_route)
    out = np.where(wrong, float(wrong_way_cost), 0.0) + np.where(lane & (state == OFF_ROUTE), float(off_route_cost), 0.0)
    if state.dtype != bool:
        out = out + np.where(lane & (state == ROUTE_END), float(wrong_way_cost), 0.0)
    if slack is not None and half_width > 0.0 and side_opposed is not None and body_cost > 0.0:
        out = out + float(body_cost) * np.where(lane & np.asarray(side_opposed, bool),
                                                body_share(slack, half_width), 0.0)
    return out


def body_share(slack: np.ndarray, half_width: float) -> np.ndarray:
    """The share [0, 1] of a car's width (``2 half_width``) over its lane's edge, its centre ``slack`` [m]
    inside it (NaN: no lane, 0)."""
    with np.errstate(invalid="ignore"):
        share = np.clip((half_width - np.asarray(slack, float)) / (2.0 * half_width), 0.0, 1.0)
    return np.where(np.isfinite(share), share, 0.0)


@dataclass(frozen=True, eq=False)
class LaneMap:
    """Per-cell lane direction [rad, ENU; NaN: no lane], route state (uint8: :data:`OFF_ROUTE`,
    :data:`ON_ROUTE`, :data:`ROUTE_END`; a bool array given reads as the first two) and slack [m; NaN:
    no lane, or none given: no body term] of a grid.

    ``direction`` is held as :attr:`dir_codes` (uint16, uint32 beyond 65,534 headings; 0: no lane) into
    :attr:`headings` (float64; ``headings[0]`` NaN): a lane cell's direction is one of its lane segments'
    headings, so a map of a few hundred segments stores 2 bytes a cell instead of 8 and reads the float64
    values it was given, bit for bit. ``direction`` gives the float64 array (allocated at each read).

    Dense ``(ny, nx)`` arrays, or (``tiles`` given, as :meth:`from_lanes` builds it) tiles of
    ``TILE x TILE`` cells as the clearance field keeps them: ``direction`` and ``on_route`` are then
    ``(slots, TILE, TILE)``, ``tiles (nty, ntx)`` each tile's slot, 0 for the shared tile without a lane
    (NaN, False). So the lanes along a 2 km route cost their own cells, not the bounding box's.
    Read it through :meth:`cells_at` (any layout), or :meth:`dense`.

    ``unconnected``: the route's lanes that do not lead on to the route's next edge, by the ids of the
    network the map was read from (lane id -> that edge; ``sim/scene.py``), for a caller that asks which
    lanes the map marks; the planners read the cells (:data:`ROUTE_END`), not this. The run's count of
    junction entries from such a lane (``unconnected_entries``) is ``sim/watch.py``'s, from the network.
    """

    spec: GridSpec
    direction: np.ndarray
    on_route: np.ndarray
    tiles: np.ndarray | None = None
    slack: np.ndarray | None = None
    unconnected: Mapping[str, str] = field(default_factory=dict)

    def __post_init__(self) -> None:
        d = self.direction            # the given values (encoded by the setter), as float64
        r = np.asarray(self.on_route)
        if r.dtype != np.uint8 or r.max(initial=0) > ROUTE_END:
            r = np.clip(np.asarray(r, np.int64), OFF_ROUTE, ROUTE_END).astype(np.uint8)
        if self.tiles is None:
            want: tuple = self.spec.shape
        else:
            t = np.asarray(self.tiles, np.int64)
            if t.shape != tile_counts(self.spec):
                raise InputError(f"lane map tile index {t.shape} does not match the grid's {tile_counts(self.spec)}")
            object.__setattr__(self, "tiles", t)
            want = (max(int(t.max(initial=0)) + 1, 1), TILE, TILE)
        if d.shape != want or r.shape != want:
            raise InputError(f"lane map arrays {d.shape} / {r.shape} do not match the grid {want}")
        object.__setattr__(self, "on_route", np.where(np.isfinite(d), r, np.uint8(OFF_ROUTE)))
        if self.slack is not None:
            k = np.asarray(self.slack, np.float32)   # metres to a few micrometres: half the memory
            if k.shape != want:
                raise InputError(f"lane map slack {k.shape} does not match the grid {want}")
            object.__setattr__(self, "slack", np.where(np.isfinite(d), k, np.float32(np.nan)))

    @property
    def cells_allocated(self) -> int:
        """Cells [-] held per array."""
        return int(self.dir_codes.size)

    @property
    def dir_codes(self) -> np.ndarray:
        """The directions' codes into :attr:`headings` (the shape of ``direction``; 0: no lane)."""
        return self._dir_codes    # type: ignore[attr-defined]   # set by the direction setter

    @property
    def headings(self) -> np.ndarray:
        """``(H + 1,)`` float64: NaN, then the distinct directions [rad] the map holds (by their bits)."""
        return self._headings     # type: ignore[attr-defined]

    def _dir(self, k: np.ndarray | tuple) -> np.ndarray:
        """The directions [rad] of the cells ``k`` indexes (a flat index into a tiled map, an index of a dense one)."""
        codes = self.dir_codes.reshape(-1) if self.tiles is not None and not isinstance(k, tuple) else self.dir_codes
        return self.headings[codes[k]]

    # -- construction --------------------------------------------------------
    @staticmethod
    def from_lanes(lanes: Iterable[Lane], spec: GridSpec, keep: np.ndarray | None = None,
                   unconnected: Mapping[str, str] | None = None, end_margin_m: float = 0.0) -> LaneMap:
        """Rasterise lanes ``[(centreline (K, 2), width_m, on_route[, end_m]), ...]`` at the cell centres of
        ``spec``.

        A centre is on a lane when it lies within half the width of one of the
        centreline's segments (a rectangle per segment, flat ends, as SUMO draws
        lanes) or of an inner joint (the round joint of a bend). It takes the
        direction of the nearest such segment (of any lane), its state, and its slack: that lane's half
        width less the distance to the segment. A lane on the route with ``end_m`` > 0 is
        :data:`ROUTE_END` over its last ``end_m`` metres along the centreline (a vertex is put where that
        stretch begins), :data:`ON_ROUTE` before; so are the :data:`ON_ROUTE` cells of other lanes within
        ``end_margin_m`` [m] of that stretch (beside it: its ends stay flat), so that a car whose centre
        keeps out of them keeps its body (half its width up to ``end_margin_m``) out of the lane too.

        The map is tiled: only tiles holding a lane cell are allocated, and with ``keep (nty, ntx)``
        bool (e.g. the tiles of the drivable area, :func:`~sumo_acodwa.planning.raster.tiled_mask`) only
        those of them; cells elsewhere read no lane. The values are those of a dense raster, cell for cell.
        ``unconnected``: the map's :attr:`unconnected`.
        """
        nty, ntx = tile_counts(spec)
        tiles = np.zeros((nty, ntx), np.int64)
        cap, n = 16, 1
        best = np.full((cap, TILE, TILE), np.inf)
        direction = np.full((cap, TILE, TILE), np.nan)
        on_route = np.zeros((cap, TILE, TILE), np.uint8)
        slack = np.full((cap, TILE, TILE), np.nan, np.float32)
        xs, ys = spec.centres()
        ends: list[tuple[np.ndarray, np.ndarray, float, tuple[bool, bool]]] = []
        for lane in lanes:
            pts, hw, states = _lane_segments(lane)
            for i in range(len(pts) - 1):
                a, b = pts[i], pts[i + 1]
                if states[i] == ROUTE_END and end_margin_m > 0.0:   # no round joint where the stretch begins
                    ends.append((a, b, hw + float(end_margin_m), (i > 0 and states[i - 1] == ROUTE_END,
                                                                  i < len(pts) - 2)))
                lo, hi = np.minimum(a, b) - hw, np.maximum(a, b) + hw
                rs, cs = spec.window(lo[0], lo[1], hi[0], hi[1])
                if rs.stop <= rs.start or cs.stop <= cs.start:
                    continue
                tr0, tr1 = rs.start >> TILE_SHIFT, (rs.stop - 1) >> TILE_SHIFT
                tc0, tc1 = cs.start >> TILE_SHIFT, (cs.stop - 1) >> TILE_SHIFT
                if keep is not None and not keep[tr0:tr1 + 1, tc0:tc1 + 1].any():
                    continue
                joints = (i > 0, i < len(pts) - 2)
                whole = None if keep is not None else _segment_cells(xs[cs], ys[rs], a, b, hw, joints)
                heading = math.atan2(b[1] - a[1], b[0] - a[0])
                for tr in range(tr0, tr1 + 1):
                    r0, r1 = max(rs.start, tr << TILE_SHIFT), min(rs.stop, (tr + 1) << TILE_SHIFT)
                    wr = slice(r0 - rs.start, r1 - rs.start)
                    for tcol in range(tc0, tc1 + 1):
                        if keep is not None and not keep[tr, tcol]:
                            continue
                        c0, c1 = max(cs.start, tcol << TILE_SHIFT), min(cs.stop, (tcol + 1) << TILE_SHIFT)
                        wc = slice(c0 - cs.start, c1 - cs.start)
                        if whole is None:   # only the kept tiles' cells (a long diagonal's box is large)
                            dist_w, ins = _segment_cells(xs[c0:c1], ys[r0:r1], a, b, hw, joints)
                        else:
                            dist_w, ins = whole[0][wr, wc], whole[1][wr, wc]
                        if not ins.any():
                            continue
                        slot = int(tiles[tr, tcol])
                        if slot == 0:        # the first lane cell of this tile
                            if n >= cap:
                                cap *= 2
                                best = _grown(best, cap, np.inf)
                                direction = _grown(direction, cap, np.nan)
                                on_route = _grown(on_route, cap, OFF_ROUTE)
                                slack = _grown(slack, cap, np.nan)
                            slot, n = n, n + 1
                            tiles[tr, tcol] = slot
                        ir = slice(r0 & TILE_MASK, (r0 & TILE_MASK) + (r1 - r0))
                        ic = slice(c0 & TILE_MASK, (c0 & TILE_MASK) + (c1 - c0))
                        sub = best[slot, ir, ic]
                        dd = dist_w
                        win = ins & (dd < sub)
                        if not win.any():
                            continue
                        sub[win] = dd[win]
                        direction[slot, ir, ic][win] = heading
                        on_route[slot, ir, ic][win] = states[i]
                        slack[slot, ir, ic][win] = hw - dd[win]
        for a, b, reach, joints in ends:
            _mark_beside(spec, tiles, on_route, a, b, reach, joints)
        return LaneMap(spec, direction[:n].copy(), on_route[:n].copy(), tiles, slack[:n].copy(),
                       dict(unconnected or {}))

    @staticmethod
    def covering(lanes: Iterable[Lane], bbox: tuple[float, float, float, float], cell_m: float) -> LaneMap:
        """:meth:`from_lanes` over a grid of ``cell_m`` [m] covering ``bbox`` (xmin, ymin, xmax, ymax)."""
        if not cell_m > 0:
            raise InputError(f"lane map cell must be > 0 m, got {cell_m}")
        return LaneMap.from_lanes(lanes, GridSpec.covering(*bbox, cell_m))

    # -- queries -------------------------------------------------------------
    def dense(self) -> tuple[np.ndarray, np.ndarray]:
        """``(direction, on_route)`` as ``(ny, nx)`` arrays (allocates the bounding box of a tiled map)."""
        if self.tiles is None:
            return self.direction, self.on_route
        d = TiledArray(self.spec, self.tiles, self.direction).dense()
        r = TiledArray(self.spec, self.tiles, self.on_route).dense()
        return d, r

    @property
    def lane(self) -> np.ndarray:
        """``(ny, nx)`` bool: the cell centre lies on a lane."""
        if self.tiles is None:
            return self.dir_codes != 0
        return TiledArray(self.spec, self.tiles, self.dir_codes != 0).dense()

    @property
    def lane_share(self) -> float:
        """The share [-] of the grid's cells on a lane (without allocating the box)."""
        return float(np.count_nonzero(self.dir_codes[1:] if self.tiles is not None else self.dir_codes)
                     / max(self.spec.nx * self.spec.ny, 1))

    def cells_at(self, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Lane direction and route state at world points ``(..., 2)`` (the cell holding each; NaN/:data:`OFF_ROUTE`
        outside)."""
        d, r, _ = self._at(np.asarray(xy, float), False)
        return d, r

    def slack_at(self, xy: np.ndarray) -> np.ndarray:
        """The slack [m] at world points ``(..., 2)`` (NaN off the lanes, outside, or in a map without it)."""
        return self._at(np.asarray(xy, float), True)[2]

    def _cells(self, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray | tuple]:
        """The cells holding world points ``xy (..., 2)``: whether each lies on the grid, and the index the
        arrays are read at (``(rows, cols)`` of a dense map, flat of a tiled one; cell 0 for a point off it)."""
        rc = self.spec.to_cell(xy)
        ok = self.spec.inside(rc)
        r = np.where(ok, rc[..., 0], 0)
        c = np.where(ok, rc[..., 1], 0)
        return ok, ((r, c) if self.tiles is None else tile_cells(self.tiles, self.spec.nx, r, c))

    def _at(self, xy: np.ndarray, want_slack: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        ok, k = self._cells(xy)
        none = np.full(ok.shape, np.nan)
        if self.tiles is None:
            d, rr = self._dir(k), self.on_route[k]
            sl = self.slack[k] if want_slack and self.slack is not None else none
        else:
            d, rr = self._dir(k), self.on_route.reshape(-1)[k]
            sl = self.slack.reshape(-1)[k] if want_slack and self.slack is not None else none
        return np.where(ok, d, np.nan), np.where(ok, rr, np.uint8(OFF_ROUTE)), np.where(ok, sl, np.nan)

    def cost_at(self, xy: np.ndarray, heading: np.ndarray | float, wrong_way_cost: float,
                off_route_cost: float, half_width: float = 0.0, body_cost: float = 0.0) -> np.ndarray:
        """:func:`lane_cost` [per metre] of moving with ``heading`` at world points ``(..., 2)`` (with
        ``half_width`` and ``body_cost`` > 0: of a car that wide, its body over an oncoming lane included)."""
        xy = np.asarray(xy, float)
        body = half_width > 0.0 and body_cost > 0.0
        d, r, sl = self._at(xy, body)
        opp = self.sides_opposed(xy, heading, half_width) if body else None
        return lane_cost(d, r, heading, wrong_way_cost, off_route_cost, sl, half_width, opp, body_cost)

    def sides_opposed(self, xy: np.ndarray, heading: np.ndarray | float, half_width: float) -> np.ndarray:
        """Whether a car at ``xy (..., 2)`` heading ``heading`` has a side (``half_width`` [m] left or right
        of its centre) on a lane against that heading (bool; False off the lanes): the cell holding each side's
        point as :meth:`cells_at` finds it, its direction ``d`` against the heading where ``cos(h - d) <
        WRONG_WAY_COS``, read in one compiled pass (:func:`_sides_opposed`; the escape's lane bar of every DWA
        window and the gap keeper's stretches ask it for thousands of points a step)."""
        xy = np.asarray(xy, float)
        shape = xy.shape[:-1]
        h = np.ascontiguousarray(np.broadcast_to(np.asarray(heading, float), shape)).reshape(-1)
        sp = self.spec
        tiles = self.tiles.reshape(-1) if self.tiles is not None else _NO_TILES
        opp = _sides_opposed(np.ascontiguousarray(xy.reshape(-1, 2)), np.cos(h), np.sin(h), float(half_width),
                             float(sp.x0), float(sp.y0), float(sp.cell), int(sp.nx), int(sp.ny), tiles,
                             self.tiles is not None, self.dir_codes.reshape(-1), self._heading_cos_sin(),
                             WRONG_WAY_COS)
        return opp.reshape(shape)

    def _heading_cos_sin(self) -> np.ndarray:
        """``(H + 1, 2)``: the cosine and sine of each of :attr:`headings` (NaN for code 0), made once a map."""
        cs = self.__dict__.get("_cos_sin")
        if cs is None:
            cs = np.ascontiguousarray(np.column_stack([np.cos(self.headings), np.sin(self.headings)]))
            object.__setattr__(self, "_cos_sin", cs)
        return cs

    def directions_at(self, xy: np.ndarray) -> np.ndarray:
        """The lane direction [rad] at world points ``xy (..., 2)`` (the cell holding each; NaN off the
        lanes or the grid): :meth:`cells_at`'s direction, read in one compiled pass (the same values)."""
        xy = np.asarray(xy, float)
        flat = np.ascontiguousarray(xy.reshape(-1, 2))
        sp = self.spec
        tiles = self.tiles.reshape(-1) if self.tiles is not None else _NO_TILES
        out = _directions_at(flat, float(sp.x0), float(sp.y0), float(sp.cell), int(sp.nx), int(sp.ny),
                             tiles, self.tiles is not None, self.dir_codes.reshape(-1), self.headings)
        return out.reshape(xy.shape[:-1])

    def wrong_way(self, xy: np.ndarray, heading: np.ndarray | float) -> np.ndarray:
        """Whether moving with ``heading`` at points ``(..., 2)`` is against the lane there (bool; the route
        state plays no part)."""
        d = self.directions_at(xy)
        with np.errstate(invalid="ignore"):
            return np.isfinite(d) & (np.cos(np.asarray(heading, float) - d) < WRONG_WAY_COS)

    def resample(self, spec: GridSpec, slack: bool = True) -> LaneMap:
        """The map at the cell centres of another grid (the cell of this one holding each centre); with
        ``slack`` False without the slack (a planner that does not charge the body). A tiled map gives a
        tiled one (the tiles of ``spec`` holding a lane cell: the route grid's lanes cost the corridor's
        cells, not its box's), a dense one a dense one; the values are the same cell for cell."""
        if spec == self.spec:
            return self if slack or self.slack is None else replace(self, slack=None)
        want_slack = slack and self.slack is not None
        if self.tiles is None:
            d = np.empty(spec.shape)
            r = np.empty(spec.shape, np.uint8)
            sl = np.empty(spec.shape, np.float32) if want_slack else None
            for rows, gx, gy in row_blocks(spec):
                d[rows], r[rows], k = self._at(np.stack([gx, gy], -1), sl is not None)
                if sl is not None:
                    sl[rows] = k
            return LaneMap(spec, d, r, slack=sl, unconnected=self.unconnected)
        return self._resample_tiled(spec, want_slack)

    def _resample_tiled(self, spec: GridSpec, want_slack: bool) -> LaneMap:
        """:meth:`resample` of a tiled map: one row of tiles at a time, a tile kept where a centre is on a lane."""
        xs, ys = spec.centres()
        nty, ntx = tile_counts(spec)
        tiles = np.zeros((nty, ntx), np.int64)
        ds, rs, ks = [np.full((TILE, TILE), np.nan)], [np.zeros((TILE, TILE), np.uint8)], \
            [np.full((TILE, TILE), np.nan, np.float32)]
        for tr in range(nty):
            r0 = tr << TILE_SHIFT
            gx, gy = np.meshgrid(xs, ys[r0:r0 + TILE])
            d, r, k = self._at(np.stack([gx, gy], -1), want_slack)
            on = np.zeros(ntx * TILE, bool)          # the columns with a centre on a lane, by tile
            on[:spec.nx] = np.isfinite(d).any(axis=0)
            for tc in np.flatnonzero(on.reshape(ntx, TILE).any(axis=1)):
                c0 = int(tc) << TILE_SHIFT
                td = np.full((TILE, TILE), np.nan)
                tk = np.full((TILE, TILE), np.nan, np.float32)
                t_r = np.zeros((TILE, TILE), np.uint8)
                h, w = d.shape[0], min(TILE, spec.nx - c0)
                td[:h, :w], t_r[:h, :w], tk[:h, :w] = d[:, c0:c0 + w], r[:, c0:c0 + w], k[:, c0:c0 + w]
                tiles[tr, tc] = len(ds)
                ds.append(td)
                rs.append(t_r)
                ks.append(tk)
        return LaneMap(spec, np.stack(ds), np.stack(rs), tiles, np.stack(ks) if want_slack else None,
                       unconnected=self.unconnected)

    def values(self, rows: np.ndarray | slice, cols: np.ndarray | slice,
               want_slack: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
        """``(direction, on_route, slack or None)`` at cells ``(rows, cols)`` as ``array[rows, cols]`` of the
        dense arrays reads them (index arrays broadcast together, or slices: the block), in any layout."""
        if self.tiles is None:
            return (self.headings[self.dir_codes[rows, cols]], self.on_route[rows, cols],
                    self.slack[rows, cols] if want_slack and self.slack is not None else None)
        ny, nx = self.spec.shape
        r = np.arange(ny)[rows] if isinstance(rows, slice) else np.asarray(rows)
        c = np.arange(nx)[cols] if isinstance(cols, slice) else np.asarray(cols)
        if isinstance(rows, slice) and isinstance(cols, slice):
            r = r[:, None]
        elif isinstance(rows, slice) or isinstance(cols, slice):
            raise InputError("LaneMap.values: rows and cols must both be slices or both index arrays")
        k = tile_cells(self.tiles, nx, *np.broadcast_arrays(r, c))
        sl = self.slack.reshape(-1)[k] if want_slack and self.slack is not None else None
        return self._dir(k), self.on_route.reshape(-1)[k], sl

    def flat(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """``(direction (N,), on_route (N,) uint8, slack (N,), geometry (x0, y0, cell, nx, ny, tile
        slots...))`` for the numba kernels, tiled (a dense map is tiled here, every tile kept); the
        slack is NaN throughout in a map without it."""
        slack = self.slack if self.slack is not None else np.full(self.dir_codes.shape, np.nan, np.float32)
        if self.tiles is None:
            d = TiledArray.of_dense(self.direction, self.spec, np.nan)
            r = TiledArray.of_dense(self.on_route, self.spec, 0)
            k = TiledArray.of_dense(slack, self.spec, np.nan)
            return (np.ascontiguousarray(d.flat), np.ascontiguousarray(r.flat), np.ascontiguousarray(k.flat),
                    d.geometry)
        t = TiledArray(self.spec, self.tiles, self.dir_codes)
        return (self.headings[self.dir_codes.reshape(-1)],
                np.ascontiguousarray(self.on_route.reshape(-1)),
                np.ascontiguousarray(slack.reshape(-1)), t.geometry)


#: the tile index :func:`_directions_at` is given for a dense map
_NO_TILES = np.zeros(1, np.int64)


@kernel
def _flat_cell(x: float, y: float, x0: float, y0: float, cell: float, nx: int, ny: int, tiles: np.ndarray,
               tiled: bool) -> int:
    """The index into a lane map's flat arrays of the cell holding ``(x, y)``, -1 off the grid: the cell as
    ``GridSpec.to_cell`` finds it (the floor of the offset over the cell), its index as
    :func:`~sumo_acodwa.planning.raster.tile_cells` gives it (``tiled``) or the dense array's."""
    fc = np.floor((x - x0) / cell)
    fr = np.floor((y - y0) / cell)
    if not (fc >= 0.0 and fr >= 0.0 and fc < nx and fr < ny):
        return -1
    c, r = int(fc), int(fr)
    if not tiled:
        return r * nx + c
    return tile_cell(tiles, nx, r, c)


@kernel
def _directions_at(xy: np.ndarray, x0: float, y0: float, cell: float, nx: int, ny: int, tiles: np.ndarray,
                   tiled: bool, codes: np.ndarray, headings: np.ndarray) -> np.ndarray:
    """:meth:`LaneMap.directions_at` of points ``xy (N, 2)`` (:func:`_flat_cell`); NaN off the grid."""
    out = np.empty(xy.shape[0])
    for i in range(xy.shape[0]):
        k = _flat_cell(xy[i, 0], xy[i, 1], x0, y0, cell, nx, ny, tiles, tiled)
        out[i] = np.nan if k < 0 else headings[codes[k]]
    return out


@kernel
def _sides_opposed(xy: np.ndarray, cos_h: np.ndarray, sin_h: np.ndarray, half: float, x0: float, y0: float,
                   cell: float, nx: int, ny: int, tiles: np.ndarray, tiled: bool, codes: np.ndarray,
                   cos_sin: np.ndarray, wrong_cos: float) -> np.ndarray:
    """:meth:`LaneMap.sides_opposed` of points ``xy (N, 2)`` with their headings' cosines and sines: each
    side's point (``half`` left and right) read as :func:`_directions_at` reads it, against the heading
    where ``cos(h - d) < wrong_cos``, as ``cos h cos d + sin h sin d`` (``d``'s from the map's table)."""
    out = np.zeros(xy.shape[0], np.bool_)
    for i in range(xy.shape[0]):
        ch, sh = cos_h[i], sin_h[i]
        for side in (1.0, -1.0):
            k = _flat_cell(xy[i, 0] - side * sh * half, xy[i, 1] + side * ch * half, x0, y0, cell, nx, ny,
                           tiles, tiled)
            if k < 0:
                continue
            code = codes[k]
            if code != 0 and ch * cos_sin[code, 0] + sh * cos_sin[code, 1] < wrong_cos:
                out[i] = True
                break
    return out


def _get_direction(self: LaneMap) -> np.ndarray:
    return self.headings[self.dir_codes]


def _set_direction(self: LaneMap, value: np.ndarray) -> None:
    """Store ``direction`` as codes into a table of its distinct values (by their bits: -0.0 stays -0.0)."""
    d = np.asarray(value, float)
    finite = np.isfinite(d)
    bits, inverse = np.unique(d[finite].view(np.int64), return_inverse=True)
    codes = np.zeros(d.shape, np.uint16 if len(bits) < np.iinfo(np.uint16).max else np.uint32)
    codes[finite] = inverse.reshape(-1) + 1
    object.__setattr__(self, "_dir_codes", codes)
    object.__setattr__(self, "_headings", np.concatenate([[np.nan], bits.view(np.float64)]))
    self.__dict__.pop("_cos_sin", None)      # LaneMap._heading_cos_sin's table of the headings before


# ``direction`` is a dataclass field (the constructor's argument) held through this property's codes
LaneMap.direction = property(_get_direction, _set_direction)   # type: ignore[assignment]


def wrong_way_length_m(lanes: LaneMap, poses: np.ndarray) -> float:
    """Length [m] of a path of poses ``(N, 3)`` (x, y, heading) driven against the lanes.

    Each step counts with the state at its start: the heading of the car (reverse
    motion included) against the lane at the step's start point.
    """
    p = np.asarray(poses, float).reshape(-1, 3)
    if len(p) < 2:
        return 0.0
    step = np.hypot(*np.diff(p[:, :2], axis=0).T)
    return float(np.sum(step[lanes.wrong_way(p[:-1, :2], p[:-1, 2])]))


def _lane_segments(lane: Lane) -> tuple[np.ndarray, float, list[int]]:
    """A :data:`Lane` checked: its centreline without repeated points, half its width [m] and its
    segments' states (:func:`_segment_states`)."""
    try:
        centreline, width, route, *rest = lane
        if len(rest) > 1:
            raise ValueError
        end_m = float(rest[0]) if rest else 0.0
        pts = np.asarray(centreline, float).reshape(-1, 2)
        hw = 0.5 * float(width)
    except (TypeError, ValueError):
        raise InputError("lanes: a list of (centreline points (K, 2), width_m, on_route[, end_m])") from None
    if not (hw > 0 and np.isfinite(pts).all() and end_m >= 0.0):
        raise InputError(f"lane width must be > 0, points finite and end_m >= 0, got width {2 * hw}, end_m {end_m}")
    keep_pts = np.r_[True, np.any(np.abs(np.diff(pts, axis=0)) > 1e-9, axis=1)] if len(pts) else np.zeros(0, bool)
    pts, states = _segment_states(pts[keep_pts], bool(route), end_m)
    return pts, hw, states


def _segment_states(pts: np.ndarray, route: bool, end_m: float) -> tuple[np.ndarray, list[int]]:
    """The centreline ``pts (K, 2)`` (with a vertex where its last ``end_m`` [m] begin, unless one is
    there) and each segment's state: :data:`OFF_ROUTE` off the route, else :data:`ROUTE_END` on that
    last stretch and :data:`ON_ROUTE` before it."""
    n = max(len(pts) - 1, 0)
    if not route:
        return pts, [OFF_ROUTE] * n
    if end_m <= 0.0 or n == 0:
        return pts, [ON_ROUTE] * n
    s = np.r_[0.0, np.cumsum(np.hypot(*np.diff(pts, axis=0).T))]
    s0 = s[-1] - end_m
    i = int(np.searchsorted(s, s0, side="right")) - 1    # the segment holding s0 (-1: before the start)
    if 0 <= i < n and s0 - s[i] > 1e-6 and s[i + 1] - s0 > 1e-6:
        p = pts[i] + (pts[i + 1] - pts[i]) * ((s0 - s[i]) / (s[i + 1] - s[i]))
        pts = np.insert(pts, i + 1, p, axis=0)
        s = np.insert(s, i + 1, s0)
    return pts, [ROUTE_END if s[j] >= s0 - 1e-6 else ON_ROUTE for j in range(len(pts) - 1)]


def _grown(a: np.ndarray, n: int, fill: float) -> np.ndarray:
    """``a`` grown to ``n`` rows, the new ones ``fill``."""
    out = np.full((n,) + a.shape[1:], fill, a.dtype)
    out[:len(a)] = a
    return out


def _mark_beside(spec: GridSpec, tiles: np.ndarray, on_route: np.ndarray, a: np.ndarray, b: np.ndarray,
                 reach: float, joints: tuple[bool, bool]) -> None:
    """Set the :data:`ON_ROUTE` cells within ``reach`` [m] of the segment a-b (:func:`_segment_cells`) to
    :data:`ROUTE_END`, in the allocated tiles of a tiled ``on_route (slots, TILE, TILE)``."""
    lo, hi = np.minimum(a, b) - reach, np.maximum(a, b) + reach
    rs, cs = spec.window(lo[0], lo[1], hi[0], hi[1])
    if rs.stop <= rs.start or cs.stop <= cs.start:
        return
    xs, ys = spec.centres()
    for tr in range(rs.start >> TILE_SHIFT, ((rs.stop - 1) >> TILE_SHIFT) + 1):
        r0, r1 = max(rs.start, tr << TILE_SHIFT), min(rs.stop, (tr + 1) << TILE_SHIFT)
        for tcol in range(cs.start >> TILE_SHIFT, ((cs.stop - 1) >> TILE_SHIFT) + 1):
            slot = int(tiles[tr, tcol])
            if slot == 0:
                continue
            c0, c1 = max(cs.start, tcol << TILE_SHIFT), min(cs.stop, (tcol + 1) << TILE_SHIFT)
            _, ins = _segment_cells(xs[c0:c1], ys[r0:r1], a, b, reach, joints)
            sub = on_route[slot, r0 & TILE_MASK:(r0 & TILE_MASK) + (r1 - r0), c0 & TILE_MASK:(c0 & TILE_MASK) + (c1 - c0)]
            sub[ins & (sub == ON_ROUTE)] = ROUTE_END


def _segment_cells(xs: np.ndarray, ys: np.ndarray, a: np.ndarray, b: np.ndarray, hw: float,
                   joints: tuple[bool, bool]) -> tuple[np.ndarray, np.ndarray]:
    """``(distance to the segment a-b, on it)`` ``(len(ys), len(xs))`` of the cell centres: within ``hw``
    of the segment's rectangle (flat ends), or of its inner joints (``joints``: at a, at b)."""
    gx, gy = np.meshgrid(xs, ys)
    ab = b - a
    L = float(np.hypot(*ab))
    u = ab / L
    t = (gx - a[0]) * u[0] + (gy - a[1]) * u[1]
    tc = np.clip(t, 0.0, L)
    dist = np.hypot(gx - a[0] - tc * u[0], gy - a[1] - tc * u[1])
    inside = (t >= 0.0) & (t <= L) & (dist <= hw)
    # round joints: the disc at an inner vertex (a bend's outer corner)
    if joints[0]:
        inside |= np.hypot(gx - a[0], gy - a[1]) <= hw
    if joints[1]:
        inside |= np.hypot(gx - b[0], gy - b[1]) <= hw
    return dist, inside
