"""Traffic rules for the ego on a SUMO network: speed limits, traffic lights, right of way.

The ego is placed by ``moveToXY(keepRoute=2)`` every step, so SUMO's own bookkeeping for it
cannot be trusted: off its lane SUMO maps it onto whatever lane is nearest and even replaces its
route (measured with libsumo 1.28: an ego moved onto the far side of a crossroads got the route
``N2C C2E``, and ``vehicle.getNextTLS`` then reports nothing or the wrong signal). So
:class:`Rules` maps the ego onto the lanes of the route it had when it entered the network itself
(nearest passenger lane among the next few route segments, monotone along the route) and reads
only the network's static data (sumolib) and the live signal states, link foes and the other
vehicles (SUMO) from SUMO.

Each :meth:`Rules.update` gives a :class:`RuleOutput`:

- ``speed_limit_mps``: the limit of the lane the ego is on, lowered ahead of every slower route
  segment to ``sqrt(v_next^2 + 2 a d)`` (``rules.limit_decel_mps2``), so the ego is at the lower
  limit when its front enters the slower lane, and before a stop line held at red or yellow to
  ``sqrt(2 a d)`` (``rules.yellow_decel_mps2``), so the ego does not speed up towards it;
- ``virtual``: stop lines -- thin standing rectangles across the road at the end of the incoming
  lanes, ``rules.stop_line_offset_m`` before the real line -- at red, at yellow when the ego can
  still stop braking at most ``rules.yellow_decel_mps2`` (decided once: a car already stopping
  for the light keeps stopping while it can stop at all), and before a junction where a vehicle
  with right of way (SUMO's ``lane.getFoes``) is predicted, along its own lanes at its current
  speed, to be in the conflict area while the ego would be (with ``rules.yield_gap_s`` either side;
  a standing foe only while it stands in the area itself);
- measurements that do not depend on the rules being obeyed: the limit of the lane the ego is on
  and the stop lines its front crossed at red.

A link of the ego whose signal's active program never shows it green (``G``/``g`` in no phase:
a network cut that dropped the phases of removed links, or a game's one-phase programs that
wait for a player to switch them) would hold the ego forever. Such links are left out of the
signal's decision and measurement (a warning names them once per program); when every link the
ego may use is one, the junction is taken as unsignalised: the links' own right of way
(``O`` / ``o``, signal off) and the yield rule decide.

With ``rules.enabled = false`` the output carries no cap and no stop lines, but the measurements.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from shapely.geometry import LineString, Point

from sumo_acodwa.config import Config
from sumo_acodwa.errors import ScenarioError
from sumo_acodwa.geometry import Rect, ShapeSet
from sumo_acodwa.sim.scene import StepReads

log = logging.getLogger(__name__)

STOP_LINE_DEPTH_M = 1.0      # [m] depth of a virtual stop line along the road
STOP_LINE_MARGIN_M = 0.5     # [m] a stop line reaches this far beyond the road's outer lanes
MIN_CONFLICT_AREA_M2 = 0.1   # [m^2] smaller overlaps of two junction lanes are touching, not crossing
STANDING_MPS = 0.1           # [m/s] a foe slower than this is taken as standing
RED = "rRu"                  # signal letters that mean stop (u: red-yellow)
YELLOW = "yY"
MAJOR = "MGO"                # letters of a link with right of way (O: signal off, major road)
GREEN = "Gg"
VEHICLE_CLASS = "passenger"


@dataclass(frozen=True)
class RuleOutput:
    """What the rules decide at one step, and what they measure.

    ``speed_limit_mps``: cap for the planner [m/s] (inf when the rules are off);
    ``virtual``: stop lines, standing obstacles (empty when the rules are off);
    ``lane_id`` / ``lane_limit_mps``: the route lane the ego's centre is mapped onto and its limit;
    ``red_crossings``: stop lines the ego's front crossed at red since the last update;
    ``holds``: why each stop line stands (``red:C``, ``yellow:C``, ``yield:C:foe``).
    """

    speed_limit_mps: float
    virtual: ShapeSet
    lane_id: str
    lane_limit_mps: float
    red_crossings: int = 0
    holds: tuple[str, ...] = ()


@dataclass
class _Segment:
    """A piece of the route: one edge (``junction`` False) or the internal lanes between two."""

    lanes: list                   # sumolib lanes a passenger car may use
    shapes: list[np.ndarray]
    length_m: float               # representative length along the route [m]
    limit_mps: float              # lowest limit over its lanes [m/s]
    start_m: float = 0.0          # route coordinate of its start [m]
    junction: bool = False
    geo: _Polylines | None = None


@dataclass
class _FoePath:
    """A link with right of way over the ego's that crosses it: where, on which lanes."""

    from_lane: str                # the lane foes come from (incoming, or internal waiting lane)
    from_edge: str
    to_edge: str
    chain: list[str]              # internal lanes of the link, in order
    chain_offset: dict[str, float]
    f_in: float                   # conflict area along the foe's chain [m]
    f_out: float
    e_in: float                   # conflict area along the ego's chain [m]
    e_out: float
    tls_index: int = -1
    feeders: tuple[str, ...] | None = None   # the edges foes reach it over within feeders_reach_m
    feeders_reach_m: float = math.nan


@dataclass
class _Junction:
    """The junction between route edges ``i`` and ``i + 1``."""

    seg: int                      # its segment index
    node: str
    conns: list                   # sumolib connections edge i -> edge i+1 (passenger lanes)
    tls: str
    stop_rect: tuple[float, float, float, float, float]   # cx, cy, yaw, depth, width at offset 0
    stop_point: np.ndarray
    stop_dir: np.ndarray
    foes: list[_FoePath] | None = None
    committed: bool = False       # went at yellow: no stop line until the next green
    stopping: bool = False        # held at red or yellow: stays held at yellow unless it cannot stop at all
    prev_d_m: float = math.inf


class _Polylines:
    """Several polylines (a segment's lanes) stacked, for one vectorised projection per step."""

    def __init__(self, shapes: list[np.ndarray]) -> None:
        a, d, owner, first, last, cum = [], [], [], [], [], []
        self.lengths = np.zeros(len(shapes))
        for k, sh in enumerate(shapes):
            sh = np.asarray(sh, float).reshape(-1, 2)
            if len(sh) == 1:
                sh = np.vstack([sh, sh])
            seg = np.diff(sh, axis=0)
            ln = np.hypot(seg[:, 0], seg[:, 1])
            keep = ln > 1e-9
            if not keep.any():   # a point: one zero-length piece
                keep[0] = True
            c = np.concatenate([[0.0], np.cumsum(ln)])[:-1]
            a.append(sh[:-1][keep]); d.append(seg[keep]); cum.append(c[keep])
            n = int(keep.sum())
            owner.append(np.full(n, k))
            f = np.zeros(n, bool); f[0] = True
            la = np.zeros(n, bool); la[-1] = True
            first.append(f); last.append(la)
            self.lengths[k] = float(ln.sum())
        self.a = np.concatenate(a); self.d = np.concatenate(d); self.cum = np.concatenate(cum)
        self.owner = np.concatenate(owner)
        self.len2 = np.maximum(np.einsum("ij,ij->i", self.d, self.d), 1e-18)
        self.seglen = np.sqrt(self.len2)
        self.lo = np.where(np.concatenate(first), -np.inf, 0.0)    # the first piece extends backwards ...
        self.hi = np.where(np.concatenate(last), np.inf, 1.0)      # ... the last one forwards
        self.n = len(shapes)

    def project(self, p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Arc position [m] of ``p``'s projection onto each polyline (extended beyond its ends)
        and the distance [m] to it, each ``(n,)``."""
        t = np.clip(np.einsum("ij,ij->i", p - self.a, self.d) / self.len2, self.lo, self.hi)
        q = self.a + t[:, None] * self.d
        dist = np.hypot(q[:, 0] - p[0], q[:, 1] - p[1])
        best_d = np.full(self.n, np.inf)
        np.minimum.at(best_d, self.owner, dist)
        hit = dist <= best_d[self.owner]
        pos = np.zeros(self.n)
        pos[self.owner[hit]] = (self.cum + t * self.seglen)[hit]
        return pos, best_d


def _length(shape: np.ndarray) -> float:
    return float(np.hypot(*np.diff(shape, axis=0).T).sum()) if len(shape) > 1 else 0.0


def stop_line(jn: _Junction, offset_m: float, reason: str) -> Rect:
    """The virtual stop line of junction ``jn``, ``offset_m`` [m] before its real line, named ``stop:REASON``
    (the rules' lines, and a fleet's yield lines, sim/fleet_junction.py)."""
    cx, cy, yaw, depth, width = jn.stop_rect
    shift = 0.5 * depth - offset_m
    # the rectangle's length runs across the road: the planner covers obstacles by discs
    # along their length axis, each as wide as the obstacle (dwa.disc_cover)
    return Rect(cx + shift * math.cos(yaw), cy + shift * math.sin(yaw), yaw + 0.5 * math.pi, width, depth,
                0.0, 0.0, id=f"stop:{reason}", kind="virtual")


def relevant_links(jn: _Junction, from_lane: str) -> list:
    """The links of junction ``jn`` from the lane ``from_lane``, or all of them when none is."""
    return [c for c in jn.conns if c.getFromLane().getID() == from_lane] or list(jn.conns)


def travel_time_s(dist_m: float, v0: float, accel: float, v_max: float) -> float:
    """Time [s] to cover ``dist_m`` from speed ``v0`` accelerating at ``accel`` up to ``v_max``."""
    if dist_m <= 0:
        return 0.0
    v0 = min(max(v0, 0.0), v_max)
    d_acc = (v_max * v_max - v0 * v0) / (2 * accel)
    if dist_m <= d_acc:
        return (-v0 + math.sqrt(v0 * v0 + 2 * accel * dist_m)) / accel
    return (v_max - v0) / accel + (dist_m - d_acc) / v_max


class Rules:
    """Speed limits, signals and right of way along the ego's route (see the module docstring).

    ``conn`` is the libsumo/traci connection, ``net`` the sumolib network read with internal lanes
    (:func:`sumo_acodwa.sim.scene.read_net`), ``route_edges`` the ego's route as SUMO had it when
    the ego entered (before the first moveToXY). ``reads``: the vehicles on lanes and edges as the
    agents of this connection share them per step (:class:`~sumo_acodwa.sim.scene.StepReads`; its
    own when None).
    """

    def __init__(self, conn: Any, net: Any, ego_id: str, route_edges: list[str] | tuple[str, ...],
                 cfg: Config | None = None, ego_length_m: float = 4.5, reads: StepReads | None = None) -> None:
        self.c = conn
        self.reads = reads if reads is not None else StepReads(conn)
        self.net = net
        self.ego_id = ego_id
        self.cfg = cfg or Config()
        self.rc = self.cfg.rules
        self.length = ego_length_m
        self.dt = float(conn.simulation.getDeltaT())
        edges = [e for e in route_edges if not e.startswith(":")]
        if not edges:
            raise ScenarioError(f"ego {ego_id!r} has an empty route")
        self.route_edges = edges
        self.segments: list[_Segment] = []
        self.junctions: dict[int, _Junction] = {}
        self._build(edges)
        self.k: int | None = None        # current segment (monotone)
        self.red_crossings = 0
        self._greens: dict[tuple[str, str], set[int]] = {}   # (tls, program) -> link indices ever green

    # -- the route's lanes -----------------------------------------------------
    def _build(self, edges: list[str]) -> None:
        try:
            objs = [self.net.getEdge(e) for e in edges]
        except KeyError as exc:
            raise ScenarioError(f"route edge {exc} of {self.ego_id!r} is not in the network") from None
        s = 0.0
        for i, e in enumerate(objs):
            lanes = [ln for ln in e.getLanes() if ln.allows(VEHICLE_CLASS)] or list(e.getLanes())
            self._add_segment(lanes, False, s)
            s += self.segments[-1].length_m
            if i + 1 == len(objs):
                break
            conns = [c for c in e.getOutgoing().get(objs[i + 1], []) if c.getFromLane().allows(VEHICLE_CLASS)]
            if not conns:
                raise ScenarioError(f"route of {self.ego_id!r}: no connection from {e.getID()} to {objs[i + 1].getID()}")
            via = [self._chain(c) for c in conns]
            vlanes = [ln for ch in via for ln in ch]
            if vlanes:
                self._add_segment(vlanes, True, s, length=float(np.mean([sum(ln.getLength() for ln in ch) or 0.0
                                                                          for ch in via])))
            else:   # a network without internal lanes: a zero-length junction
                self.segments.append(_Segment([], [], 0.0, math.inf, s, True))
            seg = len(self.segments) - 1
            self.junctions[seg] = self._junction(seg, e, objs[i + 1], conns)
            s += self.segments[-1].length_m

    def _add_segment(self, lanes: list, junction: bool, start: float, length: float | None = None) -> None:
        shapes = [np.asarray(ln.getShape(), float) for ln in lanes]
        rep = length if length is not None else float(np.mean([_length(sh) for sh in shapes]))
        self.segments.append(_Segment(lanes, shapes, rep, min(ln.getSpeed() for ln in lanes), start, junction,
                                      _Polylines(shapes)))

    def _chain(self, conn_: Any) -> list:
        """The internal lanes a connection drives through (a left turn may have two)."""
        out = []
        vid = conn_.getViaLaneID()
        seen = set()
        while vid and vid.startswith(":") and vid not in seen:
            seen.add(vid)
            lane = self.net.getLane(vid)
            out.append(lane)
            nxt = lane.getOutgoing()
            vid = nxt[0].getToLane().getID() if nxt else ""
        return out

    def _junction(self, seg: int, e_in: Any, e_out: Any, conns: list) -> _Junction:
        ends = np.array([ln.getShape()[-1] for ln in e_in.getLanes()], float)
        dirs = []
        for ln in e_in.getLanes():
            sh = np.asarray(ln.getShape(), float)
            d = sh[-1] - sh[-2]
            dirs.append(d / max(float(np.hypot(*d)), 1e-9))
        u = np.mean(dirs, axis=0)
        u /= max(float(np.hypot(*u)), 1e-9)
        n = np.array([-u[1], u[0]])                        # left of travel
        p0 = ends.mean(axis=0)
        lat = [(float(np.dot(ln.getShape()[-1] - p0, n)), 0.5 * ln.getWidth()) for ln in e_in.getLanes()]
        # the reverse edge's lanes start at the same junction border: the line closes the whole road
        back = [e for e in e_in.getToNode().getOutgoing() if e.getToNode() == e_in.getFromNode()]
        for e in back:
            for ln in e.getLanes():
                q = np.asarray(ln.getShape()[0], float)
                if abs(float(np.dot(q - p0, u))) < 5.0:
                    lat.append((float(np.dot(q - p0, n)), 0.5 * ln.getWidth()))
        lo = min(a - w for a, w in lat) - STOP_LINE_MARGIN_M
        hi = max(a + w for a, w in lat) + STOP_LINE_MARGIN_M
        centre = p0 + n * 0.5 * (lo + hi)
        tls = conns[0].getTLSID() or ""
        return _Junction(seg, e_in.getToNode().getID(), conns, tls,
                         (float(centre[0]), float(centre[1]), math.atan2(u[1], u[0]), STOP_LINE_DEPTH_M, hi - lo),
                         p0, u)

    # -- mapping the ego ---------------------------------------------------------
    def _locate(self, cx: float, cy: float) -> tuple[int, int]:
        """(segment, lane) nearest to the ego's centre, searching forward from the current segment."""
        p = np.array([cx, cy])
        rng = range(len(self.segments)) if self.k is None else range(self.k, min(self.k + 4, len(self.segments)))
        best = (math.inf, self.k or 0, 0)
        for j in rng:
            geo = self.segments[j].geo
            if geo is None:
                continue
            s, d = geo.project(p)
            L = geo.lengths
            beyond = (s < -0.5) | (s > L + 0.5)   # beside the extension of the lane, not beside the lane
            d = d + np.where(beyond, np.minimum(np.abs(s), np.abs(s - L)), 0.0)
            li = int(np.argmin(d))
            if d[li] < best[0] - 1e-6:
                best = (float(d[li]), j, li)
        return best[1], best[2]

    def _front_s(self, k: int, li: int, fx: float, fy: float) -> float:
        """Route coordinate [m] of the ego's front."""
        seg = self.segments[k]
        if seg.geo is None:
            return seg.start_m
        pos = float(seg.geo.project(np.array([fx, fy]))[0][li])
        L = float(seg.geo.lengths[li])
        return seg.start_m + pos * (seg.length_m / L if L > 1e-6 else 1.0)

    # -- one step ----------------------------------------------------------------
    def update(self, time_s: float, x: float, y: float, yaw: float, v: float) -> RuleOutput:
        """The rules at the ego's centre pose ``(x, y, yaw)`` [m, rad] and speed ``v`` [m/s]."""
        self.reads.sync()
        k, li = self._locate(x, y)
        self.k = k if self.k is None else max(self.k, k)
        if self.k != k:   # stayed on the later segment: use its nearest lane
            k = self.k
            p = np.array([x, y])
            geo = self.segments[k].geo
            li = int(np.argmin(geo.project(p)[1])) if geo is not None else 0
        seg = self.segments[k]
        lane = seg.lanes[li] if seg.lanes else None
        lane_limit = float(lane.getSpeed()) if lane is not None else math.inf
        fx, fy = x + 0.5 * self.length * math.cos(yaw), y + 0.5 * self.length * math.sin(yaw)
        s_front = self._front_s(k, li, fx, fy)

        cap = lane_limit
        a = self.rc.limit_decel_mps2
        for j in range(k + 1, len(self.segments)):
            d = self.segments[j].start_m - s_front
            if d > self.rc.lookahead_m:
                break
            lim = self.segments[j].limit_mps
            if math.isfinite(lim):
                d_eff = max(0.0, d - v * self.dt - 0.5)
                cap = min(cap, math.sqrt(lim * lim + 2.0 * a * d_eff))

        holds: list[str] = []
        lines: list[Rect] = []
        crossed = 0
        for jseg, jn in self.junctions.items():
            d_stop = self.segments[jseg].start_m - s_front
            if jseg < k or d_stop > self.rc.lookahead_m:
                jn.prev_d_m = d_stop
                continue
            from_lane = lane.getID() if (lane is not None and not seg.junction and jseg == k + 1) else ""
            reason = self._junction_rule(jn, d_stop, v, from_lane, lane_limit)
            if jn.tls and jn.prev_d_m > 0.0 >= d_stop and self._tls_letter(jn, from_lane, "measure") in tuple(RED):
                crossed += 1
                log.info("t=%.1f s: the ego crossed the stop line of %s at red", time_s, jn.node)
            jn.prev_d_m = d_stop
            if reason and d_stop > 0.0:
                holds.append(reason)
                lines.append(stop_line(jn, self.rc.stop_line_offset_m, reason))
                if reason.startswith(("red:", "yellow:")):   # approach a held signal braking gently
                    d_line = max(d_stop - self.rc.stop_line_offset_m, 0.0)
                    cap = min(cap, math.sqrt(2.0 * self.rc.yellow_decel_mps2 * d_line))
        self.red_crossings += crossed
        if not self.rc.enabled:
            return RuleOutput(math.inf, ShapeSet.empty(), lane.getID() if lane else "", lane_limit, crossed, ())
        return RuleOutput(cap, ShapeSet.from_shapes(lines), lane.getID() if lane else "", lane_limit, crossed,
                          tuple(holds))

    # -- signals -----------------------------------------------------------------
    def _ever_green(self, tls: str) -> set[int]:
        """Link indices the active program of ``tls`` shows green in some phase (cached per
        program); warns once per program about the ego's links it never shows green."""
        prog = self.c.trafficlight.getProgram(tls)
        key = (tls, prog)
        if key not in self._greens:
            logic = next((lg for lg in self.c.trafficlight.getAllProgramLogics(tls) if lg.programID == prog), None)
            # "online": a state set through TraCI, not a program; then (and without phases) trust the live state
            if prog == "online" or logic is None or not logic.phases:
                self._greens[key] = set(range(10_000))
            else:
                self._greens[key] = {i for ph in logic.phases for i, x in enumerate(ph.state) if x in GREEN}
            never = sorted({c.getTLLinkIndex() for jn in self.junctions.values() if jn.tls == tls for c in jn.conns
                            if c.getTLLinkIndex() >= 0} - self._greens[key])
            if never:
                log.warning("traffic light %s, program %s, never shows green for link(s) %s of the ego's route: "
                            "those links are taken as unsignalised", tls, prog, ", ".join(map(str, never)))
        return self._greens[key]

    def _signalised(self, jn: _Junction, from_lane: str) -> list:
        """The links the ego may use here whose signal ever shows them green."""
        green = self._ever_green(jn.tls)
        return [c for c in relevant_links(jn, from_lane) if c.getTLLinkIndex() in green]

    def _tls_letter(self, jn: _Junction, from_lane: str, mode: str) -> str:
        """The signal letter for the ego: for deciding the most restrictive of the links it may
        use; for measuring the link of its lane (all of them red when it has none). Links never
        green are left out; ``""`` when none is left (the junction is taken as unsignalised)."""
        conns = self._signalised(jn, from_lane)
        if not conns:
            return ""
        state = self.c.trafficlight.getRedYellowGreenState(jn.tls)
        letters = [state[c.getTLLinkIndex()] for c in conns if 0 <= c.getTLLinkIndex() < len(state)]
        if not letters:
            return "O"
        if mode == "measure" and not from_lane:
            return "r" if all(x in RED for x in letters) else "G"
        for cls in (RED, YELLOW, "gso", "GO"):
            for x in letters:
                if x in cls:
                    return x
        return letters[0]

    def _junction_rule(self, jn: _Junction, d_stop: float, v: float, from_lane: str, lane_limit: float) -> str:
        """Why the ego must stop before this junction now ('' = it may go)."""
        if d_stop <= 0.0:
            return ""
        d = d_stop - self.rc.stop_line_offset_m
        x = self._tls_letter(jn, from_lane, "decide") if jn.tls else ""
        if x:
            if x in "Gg" or x in "Oo":
                jn.committed = jn.stopping = False
            if x in RED and not jn.committed:
                jn.stopping = True
                return f"red:{jn.node}"
            if x in YELLOW and not jn.committed:
                # stop or go is decided once: a car already stopping for this light keeps stopping
                # while it can stop at all (the vehicle's full deceleration), so it does not drive
                # on towards the line until a comfortable stop is out of reach and then go at red
                limit = self.cfg.vehicle.decel_mps2 if jn.stopping else self.rc.yellow_decel_mps2
                if d > 0 and v * v / (2.0 * d) <= limit:
                    jn.stopping = True
                    return f"yellow:{jn.node}"
                jn.committed = True   # too close to stop: go
                return ""
            if x in "GO" or jn.committed:
                return ""
        else:
            if all(c.getState() in MAJOR for c in relevant_links(jn, from_lane)):
                return ""
        return self._yield_rule(jn, d_stop, v, from_lane, lane_limit)

    # -- right of way --------------------------------------------------------------
    def _foe_paths(self, jn: _Junction) -> list[_FoePath]:
        if jn.foes is not None:
            return jn.foes
        jn.foes = []
        ego_chains = []
        for c in jn.conns:
            ch = self._chain(c)
            if ch:
                ego_chains.append((c, ch, LineString(np.concatenate([np.asarray(ln.getShape(), float) for ln in ch]))))
        seen: set[tuple[str, str]] = set()
        for c, ch, line in ego_chains:
            try:
                foe_lanes = set(self.c.lane.getFoes(c.getFromLane().getID(), c.getToLane().getID()))
            except Exception:  # noqa: BLE001 - TraCIException of either backend: no such link
                continue
            ego_poly = line.buffer(0.5 * ch[0].getWidth(), cap_style="flat")
            for fl in sorted(foe_lanes):
                lane = self.net.getLane(fl)
                if fl.startswith(":"):
                    links = [(fl, [lane] + self._chain_from_internal(lane))]
                else:
                    links = [(fl, self._chain(fc)) for fc in lane.getOutgoing()]
                for from_id, fch in links:
                    if not fch:
                        continue
                    key = (from_id, fch[-1].getID())
                    if key in seen:
                        continue
                    fline = LineString(np.concatenate([np.asarray(ln.getShape(), float) for ln in fch]))
                    area = ego_poly.intersection(fline.buffer(0.5 * fch[0].getWidth(), cap_style="flat"))
                    if area.area < MIN_CONFLICT_AREA_M2:
                        continue
                    seen.add(key)
                    jn.foes.append(self._conflict(fl, lane, fch, line, fline, area))
        log.debug("junction %s: %d foe paths with right of way", jn.node, len(jn.foes))
        return jn.foes

    @staticmethod
    def _conflict(fl: str, lane: Any, fch: list, line: LineString, fline: LineString, area: Any) -> _FoePath:
        """The foe path from lane ``fl`` (sumolib ``lane``) along the lanes ``fch`` (centreline ``fline``)
        whose conflict ``area`` (a shapely polygon or multipolygon) with the ego's link (centreline
        ``line``) is given: where that area lies along either centreline, each foe lane's offset along
        the chain, where the chain leads, and its traffic-light link index (-1: none)."""
        pts = np.asarray(area.exterior.coords if area.geom_type == "Polygon"
                         else np.concatenate([np.asarray(g.exterior.coords) for g in area.geoms]))
        ep = [line.project(Point(float(q[0]), float(q[1]))) for q in pts]
        fp = [fline.project(Point(float(q[0]), float(q[1]))) for q in pts]
        offs, acc = {}, 0.0
        for ln in fch:
            offs[ln.getID()] = acc
            acc += _length(np.asarray(ln.getShape(), float))
        last = fch[-1].getOutgoing()
        to_edge = last[0].getToLane().getEdge().getID() if last else ""
        fc_tls = -1
        if not fl.startswith(":"):
            for fc in lane.getOutgoing():
                if fc.getViaLaneID() == fch[0].getID():
                    fc_tls = fc.getTLLinkIndex() if fc.getTLSID() else -1
        return _FoePath(fl, lane.getEdge().getID(), to_edge, [ln.getID() for ln in fch], offs,
                        min(fp), max(fp), min(ep), max(ep), fc_tls)

    def _chain_from_internal(self, lane: Any) -> list:
        out, seen = [], {lane.getID()}
        nxt = lane.getOutgoing()
        while nxt:
            to = nxt[0].getToLane()
            if not to.getID().startswith(":") or to.getID() in seen:
                break
            seen.add(to.getID())
            out.append(to)
            nxt = to.getOutgoing()
        return out

    def _foe_front(self, vid: str, fp: _FoePath) -> float | None:
        """Distance [m] the foe's front still has to the start of its link's chain (negative inside)."""
        lane = self.c.vehicle.getLaneID(vid)
        if lane in fp.chain_offset:
            return -(fp.chain_offset[lane] + float(self.c.vehicle.getLanePosition(vid)))
        if fp.from_lane.startswith(":"):
            return None
        route = self.c.vehicle.getRoute(vid)
        ri = int(self.c.vehicle.getRouteIndex(vid))
        rest = list(route[max(ri, 0):])
        if fp.from_edge not in rest:
            return None
        i = rest.index(fp.from_edge)
        if i + 1 >= len(rest) or (fp.to_edge and rest[i + 1] != fp.to_edge):
            return None
        fl = self.net.getLane(fp.from_lane)
        d = float(self.c.vehicle.getDrivingDistance(vid, fp.from_edge, fl.getLength(), fl.getIndex()))
        if d < -1e6 or d > 1e6:
            return None
        return d

    def _foe_candidates(self, fp: _FoePath, reach_m: float) -> set[str]:
        """Vehicles on the foe lane's chain, on its edge and on the edges before it within ``reach_m``
        (:meth:`_feeders`), read through the shared per-step reads."""
        ids: set[str] = set()
        for ln in fp.chain:
            ids.update(self.reads.lane_ids(ln))
        if fp.from_lane.startswith(":"):
            ids.update(self.reads.lane_ids(fp.from_lane))
            return ids
        for e in self._feeders(fp, reach_m):
            ids.update(self.reads.edge_ids(e))
        return ids

    def _feeders(self, fp: _FoePath, reach_m: float) -> tuple[str, ...]:
        """The foe lane's edge and the edges before it within ``reach_m`` (depth first from it, each
        edge once, an edge's incoming edges while the way so far is shorter than ``reach_m``): the
        network's, found once per foe path."""
        if fp.feeders is not None and fp.feeders_reach_m == reach_m:
            return fp.feeders
        frontier = [(self.net.getEdge(fp.from_edge), 0.0)]
        seen: dict[str, None] = {}
        while frontier:
            e, dist = frontier.pop()
            if e.getID() in seen:
                continue
            seen[e.getID()] = None
            dist += e.getLength()
            if dist < reach_m:
                frontier.extend((pe, dist) for pe in e.getIncoming())
        fp.feeders, fp.feeders_reach_m = tuple(seen), reach_m
        return fp.feeders

    def _yield_rule(self, jn: _Junction, d_stop: float, v: float, from_lane: str, lane_limit: float) -> str:
        """'yield:NODE:FOE' when a foe with right of way is predicted in the conflict area while the
        ego would be (gap ``yield_gap_s`` either side) and the ego can still stop before the line."""
        veh = self.cfg.vehicle
        d = d_stop - self.rc.stop_line_offset_m
        if v * v / (2.0 * veh.brake_decel_mps2) > d + 0.5:
            return ""   # cannot stop before the line any more: the local planner handles the foe
        v_max = min(veh.v_max_mps, max(lane_limit, 1.0), max(self.segments[jn.seg].limit_mps, 1.0))
        m = self.rc.conflict_margin_m
        H = self.rc.foe_horizon_s
        if travel_time_s(d_stop - m, v, veh.accel_mps2, v_max) > H + self.rc.yield_gap_s:
            return ""   # the ego cannot be at the conflict area within the foes' horizon
        tls_state = self.c.trafficlight.getRedYellowGreenState(jn.tls) if jn.tls else ""
        for fp in self._foe_paths(jn):
            if tls_state and 0 <= fp.tls_index < len(tls_state) and tls_state[fp.tls_index] not in "GgOo":
                continue   # that foe has red
            for vid in self._foe_candidates(fp, H * 20.0):
                if vid == self.ego_id:
                    continue
                d0 = self._foe_front(vid, fp)
                if d0 is None:
                    continue
                vf = float(self.c.vehicle.getSpeed(vid))
                Lf = float(self.c.vehicle.getLength(vid))
                front = -d0                               # along the foe's chain
                if front - Lf > fp.f_out + m:
                    continue                              # has passed
                if vf < STANDING_MPS:
                    # a standing foe holds the ego only while its body is in the conflict area: one
                    # waiting short of it (even within the margin) is not entering now, and when it
                    # starts it is predicted from its speed (else a foe waiting for a gap of its own,
                    # or for the ego, just before the ego's path holds the ego forever)
                    if front < fp.f_in:
                        continue
                    t_in, t_out = 0.0, math.inf           # stands in it
                else:
                    t_in = max(0.0, (fp.f_in - m - front) / vf)
                    t_out = (fp.f_out + m + Lf - front) / vf
                if t_in > H:
                    continue
                te_in = travel_time_s(d_stop + fp.e_in - m, v, veh.accel_mps2, v_max)
                te_out = travel_time_s(d_stop + fp.e_out + m + self.length, v, veh.accel_mps2, v_max)
                g = self.rc.yield_gap_s
                if t_in - g < te_out and t_out + g > te_in:
                    return f"yield:{jn.node}:{vid}"
        return ""


__all__ = ["Rules", "RuleOutput", "travel_time_s"]
