"""SUMO's traffic brakes for the ego's whole body, not only for the lane its front bumper maps to.

SUMO places a ``moveToXY``'d vehicle on one lane (the one its front bumper maps to) and its
car-following model sees it only there. An ego that stands or squeezes diagonally across the
centre line, front in its own lane and rear 1-2 m over the line, is invisible to the oncoming
cars whose lane its rear covers: they drive into it at full speed (docs/results.md sections 0
and 4: without this, every contact with traffic in the passable-field benchmark is of this kind). A driver
would see a car standing across their lane and stop.

:class:`FootprintLeader` gives SUMO's drivers that sight: every step it samples the ego's
rectangle (its outline every 0.5 m and its centre), maps each point to the lane SUMO
finds for it (``simulation.convertRoad``'s answer; :class:`LaneLocator` computes it on the normal
lanes, where SUMO's own search costs half a millisecond a point on a city network; a point SUMO
would be asked about is left out when no vehicle other than the egos is on a lane near it or leading
into one, as it can hold nobody), and keeps the
points that lie inside the band a vehicle driving on that lane's centre sweeps (half a car's width
plus :data:`BAND_MARGIN_M` from the centre line). On every such lane, a vehicle behind the nearest covered point (on the
lane itself, or on a lane leading into it) gets the speed from which it can still stop before
that point at its own deceleration, less its minimum gap and :data:`HOLD_EXTRA_M`:
``setSpeed(sqrt(2 b (gap - minGap - 3 m)))``, the gap less the ego's own way to a stop where it
drives against that lane, towards the vehicle (SUMO takes it for a leader driving away from them).
SUMO's speed mode still bounds the command by the
vehicle's own car-following and deceleration, so it only ever slows the car
down, never harder than the car can brake. The hold is released (``setSpeed(-1)``) as soon as
the ego's body leaves that lane.

SUMO's lane change is a jump sideways within one step, checked only against the vehicles SUMO has
on the target lane: a car standing beside an ego whose body reaches into the car's neighbour lane
(a queue across two lanes, an ego pulling out) jumped into it (the penetration study at 100 %).
A vehicle on a neighbour lane of a lane the body covers but SUMO does not have the ego on, alongside
the covered stretch (within :data:`KEEP_LANE_M`), therefore keeps its lane (lane change mode 0) until
it is no longer alongside; its own mode is then given back. A vehicle on the lane SUMO has the ego
on is kept only while its jump would land it in the covered stretch itself
(:meth:`FootprintLeader._beside_body`). ``run.traffic_sees_footprint = false`` switches it off (a
vehicle the user's script commands by ``setSpeed`` would otherwise lose its speed).
"""

from __future__ import annotations

import contextlib
import math
from typing import Any

import numpy as np

from sumo_acodwa.jit import kernel
from sumo_acodwa.sim.scene import StepReads

#: a point of the ego counts as in a lane when it is within half a car's width plus this of the
#: lane's centre line (where a car driving on that lane sweeps) [m]
BAND_MARGIN_M = 0.3
#: the held vehicle stops this much further from the ego's body than its own minimum gap, as a
#: driver keeps clear of a car manoeuvring across their lane (room for it to pull out) [m]
HOLD_EXTRA_M = 3.0
#: width assumed for the vehicles on a lane when the band is computed [m]
CAR_WIDTH_M = 1.8
#: a vehicle on another lane of an edge whose lane the ego's body covers keeps its lane while its
#: front or rear is alongside the covered stretch or within this of it [m]
KEEP_LANE_M = 5.0
#: a vehicle on the lane SUMO has the ego on keeps that lane while its front, one step on at its
#: speed plus this, has reached the stretch of a neighbour lane the body covers and its rear is not
#: past that stretch [m]
OWN_LANE_KEEP_M = 1.0
#: the lane change mode of a vehicle kept in its lane: no lane change of its own (SUMO's bits 0-9 off)
LANE_CHANGE_MODE_KEEP = 0
#: spacing of the sampled points along the ego's outline [m]
SAMPLE_SPACING_M = 0.5
#: :class:`LaneLocator` indexes the lanes this much beyond the band, so that a point it calls far
#: (no lane within the band and this) is far for SUMO too, whatever the rounding [m]
LOCATOR_SLACK_M = 0.1


def footprint_points(x: float, y: float, yaw: float, length: float, width: float,
                     spacing_m: float = SAMPLE_SPACING_M) -> np.ndarray:
    """Points (k, 2) along the outline of the ego's rectangle at a centre pose, at most
    ``spacing_m`` apart (the corners included), and its centre."""
    nl, nw = max(1, math.ceil(length / spacing_m)), max(1, math.ceil(width / spacing_m))
    u = np.linspace(-0.5, 0.5, nl + 1)[:-1] * length        # along the length, corners included
    v = np.linspace(-0.5, 0.5, nw + 1)[:-1] * width
    hl, hw = 0.5 * length, 0.5 * width
    lx = np.concatenate([u, np.full(nw, hl), -u, np.full(nw, -hl), [0.0]])
    ly = np.concatenate([np.full(nl, -hw), v, np.full(nl, hw), -v, [0.0]])
    c, s = math.cos(yaw), math.sin(yaw)
    return np.stack([x + lx * c - ly * s, y + lx * s + ly * c], axis=1)


#: side of the cells of :class:`LaneLocator`'s index [m]
LOCATOR_CELL_M = 10.0
#: SUMO's POSITION_EPS: a lane's geometry factor divides by at least this shape length [m]
_POSITION_EPS = 0.1
#: what :meth:`LaneLocator.locate` says of a point: no lane within reach, the answer computed
#: here, or SUMO must be asked (an internal lane is as near as the nearest)
FAR, HERE, ASK = 0, 1, 2
#: an internal lane this close to as near as the nearest lane may be SUMO's answer (a tie where
#: a lane ends where the next begins, which rounding decides) [m]
TIE_M = 1e-6


class LaneLocator:
    """``simulation.convertRoad(x, y, False, vclass)`` for the points near the road, computed here
    where that gives SUMO's answer.

    SUMO's answer is the lane ``vclass`` may use whose shape is nearest the point, and the lane
    position of the nearest point of that shape. SUMO searches every lane within 1000 m for it: on
    a city network such as the shipped Berlin one, at a call per sampled point each step, that is a
    large share of a run's time, more the larger the network. Only points within ``reach`` of some lane matter
    (:meth:`FootprintLeader.covered` drops the others), so an index of the lanes by cells of
    :data:`LOCATOR_CELL_M` (each lane in the cells its box grown by ``reach`` touches) holds every
    lane that can be the answer. The distances and offsets follow SUMO's formulas
    (``PositionVector::nearest_offset_to_point2D``, ``distance2D``, ``positionAtOffset``,
    ``MSLane::interpolateGeometryPosToLanePos``).

    Where the nearest lane is an internal (junction) lane, or an internal lane is as near, SUMO is
    asked (:data:`ASK`): SUMO does not return some internal lanes a point lies on (measured on the
    shipped Berlin network: 177 of its 445 internal lanes, among them lanes that overlap others
    exactly, where SUMO's choice follows its objects' order in memory). On the normal lanes the
    lane is SUMO's and the lane position within a few units of the last place of SUMO's (a
    different order of the same operations): tests/test_footprint.py compares them on the shipped
    real networks."""

    def __init__(self, net: Any, reach: float, vclass: str = "passenger") -> None:
        lanes = [ln for e in net.getEdges(withInternal=True) for ln in e.getLanes() if ln.allows(vclass)]
        self.edges = [ln.getEdge().getID() for ln in lanes]
        self.index = np.array([ln.getIndex() for ln in lanes], np.int64)
        self.internal = np.array([ln.getEdge().getFunction() == "internal" for ln in lanes], np.bool_)
        shapes = [np.asarray(ln.getShape3D(), float).reshape(-1, 3) for ln in lanes]
        n = np.array([len(sh) for sh in shapes], np.int64)
        self.start = np.concatenate([[0], np.cumsum(n)]).astype(np.int64)
        self.pts = np.concatenate(shapes) if shapes else np.zeros((0, 3))
        self.length = np.array([ln.getLength() for ln in lanes], float)
        self.reach = float(reach)
        # MSLane::myLengthGeometryFactor: the shape's length (3D, summed in order) over the lane's
        shape_len = np.array([_length_3d(sh) for sh in shapes])
        self.factor = np.maximum(_POSITION_EPS, shape_len) / np.where(self.length > 0, self.length, 1.0)
        # the index: lane k in every cell its box grown by reach touches, in the network's order
        self.cell = LOCATOR_CELL_M
        self.x0 = self.y0 = 0.0
        self.nx = self.ny = 1
        c0 = c1 = np.zeros((0, 2), np.int64)
        if lanes:
            lo = np.array([sh[:, :2].min(axis=0) for sh in shapes]) - reach
            hi = np.array([sh[:, :2].max(axis=0) for sh in shapes]) + reach
            self.x0, self.y0 = float(lo[:, 0].min()), float(lo[:, 1].min())
            c0 = np.floor((lo - (self.x0, self.y0)) / self.cell).astype(np.int64)
            c1 = np.floor((hi - (self.x0, self.y0)) / self.cell).astype(np.int64)
            self.nx, self.ny = int(c1[:, 0].max()) + 1, int(c1[:, 1].max()) + 1
        cells = [np.add.outer(np.arange(a[1], b[1] + 1) * self.nx, np.arange(a[0], b[0] + 1)).ravel()
                 for a, b in zip(c0, c1)]
        counts = np.zeros(self.nx * self.ny + 1, np.int64)
        for cs in cells:
            counts[cs + 1] += 1
        self.cell_start = np.cumsum(counts)
        self.cell_lanes = np.empty(self.cell_start[-1], np.int64)
        fill = self.cell_start[:-1].copy()
        for k, cs in enumerate(cells):
            self.cell_lanes[fill[cs]] = k
            fill[cs] += 1

    def locate(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """For each point ``(k, 2)``: what is known (:data:`FAR`, :data:`HERE`, :data:`ASK`); for
        :data:`HERE` the lane (its number: :attr:`edges`, :attr:`index`), its lane position [m] and
        the point ``(k, 2)`` SUMO's ``convert2D`` gives for it (NaN where SUMO would refuse that
        position)."""
        pts = np.ascontiguousarray(points, float).reshape(-1, 2)
        status = np.empty(len(pts), np.int64)
        lane = np.empty(len(pts), np.int64)
        pos = np.empty(len(pts))
        at = np.empty((len(pts), 2))
        _locate(pts, self.pts, self.start, self.factor, self.length, self.internal, self.cell_start, self.cell_lanes,
                self.x0, self.y0, self.cell, self.nx, self.ny, self.reach, status, lane, pos, at)
        return status, lane, pos, at

    def candidates(self, x: float, y: float) -> np.ndarray:
        """The numbers of the lanes whose shape passes within ``reach`` of the point ``(x, y)`` (SUMO's
        formulas, as :meth:`locate`'s): every lane SUMO's ``convertRoad`` can answer with a lane
        position whose point lies within the band."""
        out = np.empty(len(self.length), np.int64)
        n = _lanes_within(float(x), float(y), self.pts, self.start, self.cell_start, self.cell_lanes, self.x0,
                          self.y0, self.cell, self.nx, self.ny, self.reach, out)
        return out[:n]

    def lane_id(self, k: int) -> str:
        """SUMO's id of lane number ``k``."""
        return f"{self.edges[k]}_{int(self.index[k])}"


_LOCATORS: dict[tuple[int, float], tuple[Any, LaneLocator]] = {}


def shared_locator(net: Any, reach: float) -> LaneLocator:
    """The :class:`LaneLocator` of a sumolib network and reach, made once per process (it reads only
    the network: every ego on it shares one)."""
    key = (id(net), float(reach))
    hit = _LOCATORS.get(key)
    if hit is None or hit[0] is not net:
        hit = _LOCATORS[key] = (net, LaneLocator(net, reach))
    return hit[1]


def _length_3d(sh: np.ndarray) -> float:
    """PositionVector::length(): the 3D lengths of the segments added first to last."""
    t = 0.0
    for a, b in zip(sh[:-1].tolist(), sh[1:].tolist()):
        dx, dy, dz = a[0] - b[0], a[1] - b[1], a[2] - b[2]
        t += math.sqrt(dx * dx + dy * dy + dz * dz)
    return t


@kernel
def _locate(points: np.ndarray, pts: np.ndarray, start: np.ndarray, factor: np.ndarray, length: np.ndarray,
            internal: np.ndarray, cell_start: np.ndarray, cell_lanes: np.ndarray, x0: float, y0: float, cell: float,
            nx: int, ny: int, reach: float, status: np.ndarray, lane_out: np.ndarray, pos_out: np.ndarray,
            at_out: np.ndarray) -> None:
    """:meth:`LaneLocator.locate`: SUMO's formulas step by step (see the class)."""
    for k in range(points.shape[0]):
        px, py = points[k, 0], points[k, 1]
        status[k], lane_out[k], pos_out[k], at_out[k, 0], at_out[k, 1] = FAR, -1, 0.0, np.nan, np.nan
        cx, cy = int(math.floor((px - x0) / cell)), int(math.floor((py - y0) / cell))
        if cx < 0 or cy < 0 or cx >= nx or cy >= ny:
            continue
        c = cy * nx + cx
        best, best_d, best_off, near_internal = -1, np.inf, 0.0, np.inf
        for j in range(cell_start[c], cell_start[c + 1]):
            ln = cell_lanes[j]
            a, b = start[ln], start[ln + 1]
            if b - a < 2:
                continue
            off = _nearest_offset(pts, a, b, px, py)
            qx, qy = _at_offset_2d(pts, a, b, off)
            d = math.sqrt((px - qx) * (px - qx) + (py - qy) * (py - qy))
            if internal[ln]:
                near_internal = min(near_internal, d)
            if d < best_d:
                best, best_d, best_off = ln, d, off
        if best < 0 or best_d > reach:
            continue                 # SUMO's lanes are among these: its nearest is no nearer
        if near_internal <= best_d + TIE_M:
            status[k] = ASK
            continue
        p = best_off / factor[best]                      # interpolateGeometryPosToLanePos
        status[k], lane_out[k], pos_out[k] = HERE, best, p
        if 0.0 <= p <= length[best]:                     # else convert2D refuses it ("Position on lane invalid")
            at_out[k, 0], at_out[k, 1] = _at_offset_3d(pts, start[best], start[best + 1], p * factor[best])


@kernel
def _lanes_within(px: float, py: float, pts: np.ndarray, start: np.ndarray, cell_start: np.ndarray,
                  cell_lanes: np.ndarray, x0: float, y0: float, cell: float, nx: int, ny: int, reach: float,
                  out: np.ndarray) -> int:
    """:meth:`LaneLocator.candidates` into ``out``; how many."""
    cx, cy = int(math.floor((px - x0) / cell)), int(math.floor((py - y0) / cell))
    if cx < 0 or cy < 0 or cx >= nx or cy >= ny:
        return 0
    c = cy * nx + cx
    n = 0
    for j in range(cell_start[c], cell_start[c + 1]):
        ln = cell_lanes[j]
        a, b = start[ln], start[ln + 1]
        if b - a < 2:
            continue
        qx, qy = _at_offset_2d(pts, a, b, _nearest_offset(pts, a, b, px, py))
        if math.sqrt((px - qx) * (px - qx) + (py - qy) * (py - qy)) <= reach:
            out[n] = ln
            n += 1
    return n


@kernel
def _nearest_offset(pts: np.ndarray, a: int, b: int, px: float, py: float) -> float:
    """PositionVector::nearest_offset_to_point2D(p, perpendicular=false) of the shape pts[a:b]."""
    min_d = 1.7976931348623157e308
    nearest = -1.0
    seen = 0.0
    for i in range(a, b - 1):
        x1, y1, x2, y2 = pts[i, 0], pts[i, 1], pts[i + 1, 0], pts[i + 1, 1]
        seg = math.sqrt((x1 - x2) * (x1 - x2) + (y1 - y2) * (y1 - y2))
        if seg == 0.0:
            pos = 0.0
        else:
            u = ((px - x1) * (x2 - x1) + (py - y1) * (y2 - y1)) / (seg * seg)
            pos = 0.0 if u < 0.0 else (seg if u > 1.0 else u * seg)
        if pos == 0.0:
            qx, qy = x1, y1
        else:
            qx, qy = x1 + (x2 - x1) * (pos / seg), y1 + (y2 - y1) * (pos / seg)
        d = math.sqrt((px - qx) * (px - qx) + (py - qy) * (py - qy))
        if d < min_d:
            nearest = pos + seen
            min_d = d
        seen += seg
    return nearest


@kernel
def _at_offset_2d(pts: np.ndarray, a: int, b: int, pos: float) -> tuple[float, float]:
    """PositionVector::positionAtOffset2D(pos) of the shape pts[a:b] (x, y)."""
    seen = 0.0
    for i in range(a, b - 1):
        x1, y1, x2, y2 = pts[i, 0], pts[i, 1], pts[i + 1, 0], pts[i + 1, 1]
        nxt = math.sqrt((x1 - x2) * (x1 - x2) + (y1 - y2) * (y1 - y2))
        if seen + nxt > pos:
            q = pos - seen
            if q == 0.0:
                return x1, y1
            return x1 + (x2 - x1) * (q / nxt), y1 + (y2 - y1) * (q / nxt)
        seen += nxt
    return pts[b - 1, 0], pts[b - 1, 1]


@kernel
def _at_offset_3d(pts: np.ndarray, a: int, b: int, pos: float) -> tuple[float, float]:
    """PositionVector::positionAtOffset(pos) of the shape pts[a:b] (x, y; lengths in 3D)."""
    seen = 0.0
    for i in range(a, b - 1):
        dx, dy, dz = pts[i, 0] - pts[i + 1, 0], pts[i, 1] - pts[i + 1, 1], pts[i, 2] - pts[i + 1, 2]
        nxt = math.sqrt(dx * dx + dy * dy + dz * dz)
        if seen + nxt > pos:
            q = pos - seen
            if q == 0.0:
                return pts[i, 0], pts[i, 1]
            return pts[i, 0] + (pts[i + 1, 0] - pts[i, 0]) * (q / nxt), pts[i, 1] + (pts[i + 1, 1] - pts[i, 1]) * (q / nxt)
        seen += nxt
    return pts[b - 1, 0], pts[b - 1, 1]


class HoldBoard:
    """What the footprint holds of every ego on one connection want of SUMO's vehicles: a vehicle is
    held to the least speed any ego wants of it and kept in its lane while any ego keeps it, and is
    given back (``setSpeed(-1)``, its own lane change mode) only when none does. Each ego writing
    SUMO's speed itself, one ego's release, later in the same step, undid another's hold: a car
    pulled away into an agent standing across its lane (the penetration study at 100 %)."""

    def __init__(self, conn: Any, error: Any) -> None:
        self.c, self.error = conn, error
        self.speeds: dict[str, dict[str, float]] = {}          # vehicle -> ego -> the speed it wants [m/s]
        self.keeps: dict[str, tuple[int, set[str]]] = {}       # vehicle -> (its own lane change mode, the egos)
        self._time = -math.inf                                  # SUMO's time at the last write [s]

    def _sync(self) -> None:
        """Forget every hold when SUMO's time has gone back: a new simulation on this connection (the
        board lives as long as its :class:`~sumo_acodwa.sim.agent.SharedWorld`, which outlives a
        simulation of the same network), whose vehicles may carry the ids of the held ones."""
        now = float(self.c.simulation.getTime())
        if now < self._time:
            self.speeds.clear()
            self.keeps.clear()
        self._time = now

    def hold(self, ego: str, vid: str, v: float) -> None:
        self._sync()
        self.speeds.setdefault(vid, {})[ego] = v
        self._speed(vid)

    def release(self, ego: str, vid: str) -> None:
        want = self.speeds.get(vid)
        if want is not None and want.pop(ego, None) is not None:
            if not want:
                del self.speeds[vid]
            self._speed(vid)

    def keep(self, ego: str, vid: str) -> None:
        self._sync()
        if vid in self.keeps:
            self.keeps[vid][1].add(ego)
            return
        with contextlib.suppress(self.error):   # the vehicle has left
            self.keeps[vid] = (int(self.c.vehicle.getLaneChangeMode(vid)), {ego})
            self.c.vehicle.setLaneChangeMode(vid, LANE_CHANGE_MODE_KEEP)

    def free(self, ego: str, vid: str) -> None:
        got = self.keeps.get(vid)
        if got is None:
            return
        got[1].discard(ego)
        if not got[1]:
            del self.keeps[vid]
            with contextlib.suppress(self.error):
                self.c.vehicle.setLaneChangeMode(vid, got[0])

    def _speed(self, vid: str) -> None:
        want = self.speeds.get(vid)
        with contextlib.suppress(self.error):   # the vehicle has left
            self.c.vehicle.setSpeed(vid, min(want.values()) if want else -1.0)


class FootprintLeader:
    """Holds the SUMO vehicles that would drive into the ego's body on a lane SUMO does not put
    it on (module doc); one per ego, :meth:`update` once per step after the ego's command."""

    def __init__(self, conn: Any, error: Any, ego_id: str, net: Any, length: float, width: float,
                 egos: set[str] | None = None, ego_decel_mps2: float = 4.5, reads: StepReads | None = None,
                 board: HoldBoard | None = None) -> None:
        """``net``: the sumolib network (lanes leading into a lane); ``egos``: the vehicles the
        planner drives (never held: their speed is the planner's); ``ego_decel_mps2``: the ego's
        braking, for the way it still covers towards the held vehicles (:meth:`update`); ``reads``:
        the vehicles on lanes as the agents of this connection share them per step (its own when None);
        ``board``: the holds of every ego of this connection (its own when None)."""
        self.c, self.error, self.ego_id, self.net = conn, error, ego_id, net
        self.reads = reads if reads is not None else StepReads(conn)
        self.board = board if board is not None else HoldBoard(conn, error)
        self._feeding: dict[str, tuple[str, ...]] = {}   # lane -> it and the lanes leading into it
        self.length, self.width = length, width
        self.ego_decel_mps2 = float(ego_decel_mps2)
        self.egos = egos if egos is not None else {ego_id}
        self.dt_s = float(conn.simulation.getDeltaT())
        self.held: dict[str, float] = {}   # vehicle id -> the speed it is held to [m/s]
        self.kept: set[str] = set()        # the vehicles this ego keeps in their lanes
        self._beside: set[str] = set()     # the vehicles beside the body at the last :meth:`wanted`
        self._lanes_of: dict[str, int] = {}
        self.locator: LaneLocator | None = None   # the network's shared one, from the first step on
        self.events = 0                      # steps in which some vehicle was held
        self.asked = 0                       # points SUMO was asked about (convertRoad)

    def covered(self, x: float, y: float, yaw: float, occupied_only: bool = False) -> dict[str, float]:
        """Lane id -> the lane position [m] of the first point of the ego's body in that lane's band
        (:meth:`spans`' first)."""
        return {lane: lo for lane, (lo, _) in self.spans(x, y, yaw, occupied_only).items()}

    def spans(self, x: float, y: float, yaw: float, occupied_only: bool = False) -> dict[str, tuple[float, float]]:
        """Lane id -> the lane positions [m] of the first and the last point of the ego's body in that
        lane's band.

        ``occupied_only``: the lanes a vehicle the ego may hold could be behind; a point SUMO would be
        asked about is left out when no lane that may be its answer (:meth:`LaneLocator.candidates`)
        nor a lane leading into one carries a vehicle other than the egos (SUMO's search costs half a
        millisecond a point; such a point holds nobody whatever SUMO answers)."""
        out: dict[str, tuple[float, float]] = {}
        band = 0.5 * CAR_WIDTH_M + BAND_MARGIN_M
        pts = footprint_points(x, y, yaw, self.length, self.width)
        if self.locator is None:
            self.locator = shared_locator(self.net, band + LOCATOR_SLACK_M)
        status, lanes, poss, ats = self.locator.locate(pts)
        for (px, py), st, k, pos, (cx, cy) in zip(pts.tolist(), status.tolist(), lanes.tolist(), poss.tolist(),
                                                  ats.tolist()):
            if st == FAR:
                continue
            if st == ASK and occupied_only and not self._occupied(px, py):
                continue
            if st == HERE:
                if math.isnan(cx):
                    continue
                edge, idx = self.locator.edges[k], int(self.locator.index[k])
            else:
                self.asked += 1
                try:
                    edge, pos, idx = self.c.simulation.convertRoad(float(px), float(py), False, "passenger")
                    cx, cy = self.c.simulation.convert2D(edge, pos, idx)
                except self.error:
                    continue
            if math.hypot(px - cx, py - cy) > band:
                continue
            lane = f"{edge}_{idx}"
            lo, hi = out.get(lane, (math.inf, -math.inf))
            out[lane] = (min(lo, float(pos)), max(hi, float(pos)))
        return out

    def _occupied(self, x: float, y: float) -> bool:
        """Whether a vehicle other than the egos is on a lane that may be SUMO's answer for the point
        ``(x, y)`` or on a lane leading into one (:meth:`covered`)."""
        assert self.locator is not None
        for k in self.locator.candidates(x, y).tolist():
            for ln in self._feeding_lanes(self.locator.lane_id(k)):
                if any(vid not in self.egos for vid in self.reads.lane_ids(ln)):
                    return True
        return False

    def _incoming(self, lane: str) -> list:
        try:
            return list(self.net.getLane(lane).getIncoming())
        except Exception:  # noqa: BLE001 - an internal lane sumolib does not know
            return []

    def _feeding_lanes(self, lane: str) -> tuple[str, ...]:
        """``lane`` and the lanes leading into it (:meth:`_behind` looks on them), per lane once."""
        got = self._feeding.get(lane)
        if got is None:
            got = self._feeding[lane] = (lane, *(up.getID() for up in self._incoming(lane)))
        return got

    def _behind(self, lane: str, pos: float) -> list[tuple[str, float]]:
        """The vehicles behind ``pos`` on ``lane`` and on the lanes leading into it: (id, gap [m]
        from their front bumper to ``pos``)."""
        found = []
        for vid in self.reads.lane_ids(lane):
            p = float(self.c.vehicle.getLanePosition(vid))
            if p < pos:
                found.append((vid, pos - p))
        for up in self._incoming(lane):
            up_len = float(up.getLength())
            for vid in self.reads.lane_ids(up.getID()):
                found.append((vid, pos + up_len - float(self.c.vehicle.getLanePosition(vid))))
        return found

    def update(self, x: float, y: float, yaw: float, v: float = 0.0) -> int:
        """Hold the vehicles that would reach the ego's body at the centre pose (x, y, yaw) [m, rad]
        (where the ego stands after the next simulation step), release the others; how many are held.
        A vehicle is held only while the hold binds (it would otherwise be faster than the speed
        from which it stops before the ego's body within the next step).

        ``v``: the ego's speed [m/s]. Where it drives against a covered lane, towards the vehicles
        behind its body there, its way until it can stop (one step, then braking at
        ``ego_decel_mps2``) comes off their room: both brake, as a driver does for a car coming
        at them in their own lane. SUMO itself takes a ``moveToXY``'d ego on its lane for a leader
        driving the lane's way at ``v``, away from them (stress field 1199: the ego drove against
        the oncoming lane its route used, the car braked only for where the ego was, and hit it
        when the ego had stopped in front of it)."""
        want, beside, board = self.wanted(x, y, yaw, v), self._beside, self.board
        for vid in list(self.held):
            if vid not in want:
                board.release(self.ego_id, vid)
                del self.held[vid]
        for vid, v in want.items():
            board.hold(self.ego_id, vid, v)
            self.held[vid] = v
        for vid in self.kept - beside:
            board.free(self.ego_id, vid)
        for vid in beside - self.kept:
            board.keep(self.ego_id, vid)
        self.kept = beside
        self.events += bool(want)
        return len(want)

    def wanted(self, x: float, y: float, yaw: float, v: float = 0.0, occupied_only: bool = True) -> dict[str, float]:
        """The vehicles :meth:`update` holds at this pose and speed, with the speed [m/s] each is held
        to (nothing is set); ``occupied_only`` as :meth:`covered`'s (the same holds either way)."""
        veh = self.c.vehicle
        self.reads.sync()
        want: dict[str, float] = {}
        spans = self.spans(x, y, yaw, occupied_only)
        ways = {lane: self._ego_way(lane, pos, yaw, v) for lane, (pos, _) in spans.items()}
        self._beside = self._beside_body(spans, ways)
        for lane, (pos, _) in spans.items():
            ego_way = ways[lane]
            for vid, gap in self._behind(lane, pos):
                if vid in self.egos:
                    continue
                free = gap - float(veh.getMinGap(vid)) - HOLD_EXTRA_M - ego_way
                v_safe = math.sqrt(2.0 * float(veh.getDecel(vid)) * max(free, 0.0))
                if v_safe < float(veh.getSpeed(vid)) + float(veh.getAccel(vid)) * self.dt_s:
                    want[vid] = min(want.get(vid, math.inf), v_safe)
        return want

    def _beside_body(self, spans: dict[str, tuple[float, float]],
                     ego_way: dict[str, float] | None = None) -> set[str]:
        """The vehicles (not egos) on a neighbour lane of a lane the ego's body covers (``spans``,
        :meth:`spans`) other than the one SUMO has the ego on, alongside the covered stretch within
        :data:`KEEP_LANE_M`: SUMO's lane change is one step's jump sideways, safe only against the
        vehicles it has on the target lane, and the ego it has on one lane alone. A car on the lane
        SUMO has the ego on is kept only while the jump would land it in the covered stretch itself
        (its front, one step on at its speed and :data:`OWN_LANE_KEEP_M` more, reaches the stretch and
        its rear is not past it: in the penetration study at 100 %, seed 29000, such a car jumped from
        the agent's SUMO lane into the neighbour lane its body covered): kept whenever it was within
        :data:`KEEP_LANE_M`, a car beside a straddling agent and the agents behind it waited for each
        other at the junction (the study at 50 %: 1 of 7 agents reached the goal against 7 of 7).

        Either way the reach grows by the way the car needs to stop at its deceleration and, where the
        ego drives against the covered lane (``ego_way``, :meth:`_ego_way`), the ego's own way to a stop:
        a jump that lands the car in front of the body closer than both can stop is a jump into it
        (tests/test_stress.py field 3: an oncoming car at 11 m/s behind an ego SUMO had on west_0 jumped
        to west_1 14 m before the body's stretch there, the ego driving at it at 6 m/s, and hit it).
        A standing car's reach grows by the ego's way alone."""
        ego_way = ego_way or {}
        out: set[str] = set()
        try:
            own = str(self.c.vehicle.getLaneID(self.ego_id))
        except self.error:
            own = ""
        for lane, (lo, hi) in spans.items():
            if lane == own:
                continue
            way = ego_way.get(lane, 0.0)
            edge, _, idx = lane.rpartition("_")
            for k in (int(idx) - 1, int(idx) + 1):
                if not 0 <= k < self._lane_count(edge):
                    continue
                beside = f"{edge}_{k}"
                for vid in self.reads.lane_ids(beside):
                    if vid in self.egos or vid in out:
                        continue
                    with contextlib.suppress(self.error):
                        front = float(self.c.vehicle.getLanePosition(vid))
                        rear = front - float(self.c.vehicle.getLength(vid))
                        v_car = float(self.c.vehicle.getSpeed(vid))
                        brake = v_car * v_car / (2.0 * float(self.c.vehicle.getDecel(vid))) if v_car > 0.0 else 0.0
                        stop = brake + way
                        if beside == own:     # only while a jump would land it in the body, or too close to stop
                            reach = v_car * self.dt_s + OWN_LANE_KEEP_M + stop
                            if front + reach >= lo and rear <= hi:
                                out.add(vid)
                        elif front >= lo - KEEP_LANE_M - stop and rear <= hi + KEEP_LANE_M:
                            out.add(vid)
        return out

    def _lane_count(self, edge: str) -> int:
        n = self._lanes_of.get(edge)
        if n is None:
            try:
                n = int(self.c.edge.getLaneNumber(edge))
            except self.error:
                n = 0
            self._lanes_of[edge] = n
        return n

    def _ego_way(self, lane: str, pos: float, yaw: float, v: float) -> float:
        """The ego's way [m] to a stop (one step, then braking at ``ego_decel_mps2``) towards the
        vehicles behind ``pos`` on ``lane``: 0 unless it drives against that lane."""
        closing = self._closing(lane, pos, yaw, v)
        return closing * self.dt_s + closing * closing / (2.0 * self.ego_decel_mps2)

    def _closing(self, lane: str, pos: float, yaw: float, v: float) -> float:
        """How fast [m/s] the ego drives against ``lane``'s direction at ``pos`` (0 along it)."""
        if v <= 0.0:
            return 0.0
        try:
            heading = math.radians(90.0 - float(self.c.lane.getAngle(lane, pos)))   # SUMO's degrees -> ENU
        except self.error:
            return 0.0
        return max(0.0, -v * math.cos(yaw - heading))

    def release(self) -> None:
        """Give every held vehicle back to SUMO's own driving."""
        for vid in self.held:
            self.board.release(self.ego_id, vid)
        self.held.clear()
        for vid in self.kept:
            self.board.free(self.ego_id, vid)
        self.kept = set()
