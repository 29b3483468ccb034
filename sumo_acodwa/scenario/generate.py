"""Dense-field scenario generation: ``python -m sumo_acodwa generate``.

``generate_scenario(network, density, seed, out_dir, ..., from_edge, to_edge)``
writes a self-contained scenario -- ``<name>.sumocfg``, ``<name>.rou.xml``,
``<name>.add.xml`` and a copy of the network -- with the ego, its ``start`` and
``goal`` params, and a field of parked vehicles, stopped vehicles (standing on
their lane), cones (POIs) and barriers (polygons).

Two kinds of field:

- a **box field** on the project's ``corridor`` and ``plaza`` (:data:`LAYOUTS`):
  obstacle centres drawn in a box, parked cars in explicit parkingArea spaces;
- a **route field** on any network (``--net FILE --from EDGE --to EDGE``, and the
  project's ``grid`` with its fixed route :data:`ROUTES`): the passenger route from
  the first to the last edge (``net.getShortestPath``); the ego departs at the start
  of the first edge, its goal lies 5 m before the end of the last one; obstacles
  stand on the route's passenger lanes (parked cars in an ``onRoad="true"``
  parkingArea, stopped cars at a lane stop, cones and barriers within the lane),
  wholly on their lane (never on a junction) and at least :data:`ROUTE_CLEAR_M` from
  the start and the goal.

**Density** is obstacles per 1000 m^2 of drivable area of the field
(:func:`field_area_m2`): the road where obstacles may stand -- for a box field the
drivable area inside the layout's ``region`` box, for a route field the union of
the route's passenger lanes -- less the clear zones around the start and the goal.
A wide plaza and a 4-lane road thus get proportionally more obstacles than a narrow
one. The names (:data:`DENSITIES`) are 3, 6.5 and 12 per 1000 m^2, chosen so the
corridor keeps its former counts (11, 25, 45 on its 180 m x 21 m field).

Unless ``allow_blocked``, the field is redrawn until
:func:`~sumo_acodwa.planning.passage.classify_passage` finds it "comfortable": a
kinematic Hybrid A* path of the 4.5 x 1.8 m ego (turning radius 4.94 m, no
reversing) from the start pose that keeps 0.4 m on every side, on the drivable area
and the planning box the run itself plans on (for a route field the route's corridor,
:func:`~sumo_acodwa.sim.scene.drivable_area` with ``route_edges``, and its bounds).
A route field is judged against the empty road: its obstacles must keep 0.4 m from
the path, the road edge the margin the empty road itself allows (the first of
:data:`ROAD_MARGINS_M` 0.4, 0.3, 0.2 m at which the route without obstacles has a path;
a route that has none even at 0.2 m, the run's hard minimum, is refused). With
``moving_vph`` a route field gets background flows (:func:`background_routes`: the
oncoming carriageway and roads crossing the route's junctions, never the route's own
lanes, which carry the obstacles), ``moving_vph`` vehicles per hour each. The ego departs
where its ``start`` param puts it (departPos = the front bumper's lane position,
departPosLat = the start's offset from the lane centre), so SUMO's first step
and the co-simulation's placement agree. The same arguments give byte-identical
files (no timestamps, fixed number formatting, the network copied in).
"""

from __future__ import annotations

import argparse
import logging
import math
import shutil
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any
from xml.sax.saxutils import escape

import numpy as np

from sumo_acodwa.config import Config
from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.errors import InputError, NoPathError, ScenarioError
from sumo_acodwa.geometry import Disc, Polygon, Rect, Shape, ShapeSet

if TYPE_CHECKING:
    from shapely.geometry.base import BaseGeometry

log = logging.getLogger(__name__)

DENSITIES = {"sparse": 3.0, "dense": 6.5, "very_dense": 12.0}   # obstacles per 1000 m^2 of field
CAR_L, CAR_W = 4.5, 1.8
KIND_P = {"parked": 0.25, "stopped": 0.30, "cone": 0.25, "barrier": 0.20}
MAX_TRIES = 200
COMFORTABLE_M = 0.4   # clearance [m] a generated field leaves the ego on every side, without reversing
ROUTE_CLEAR_M = 15.0  # route fields: no obstacle footprint within this of the start or the goal [m]
ROUTE_DEPART_POS_M = CAR_L + 1.0   # route fields: the ego's front bumper on its first lane [m]
ROUTE_GOAL_BEFORE_END_M = 5.0      # route fields: the goal this far before the end of the last lane [m]
END_GAP_M = 0.5       # route fields: an obstacle keeps this from either end of its lane [m]
#: route fields: a placement must leave a gap this wide [m] on one side, within the road
#: (the ego's width + 2 x COMFORTABLE_M + 0.2); the classifier is still the judge of the whole field
SIDE_GAP_M = CAR_W + 2 * COMFORTABLE_M + 0.2
#: route fields: margins [m] tried on the empty road, largest first; the last is the run's hard
#: minimum (map.min_clearance_m). A field's obstacles must keep COMFORTABLE_M from the path, the road
#: edge the first of these the empty road allows (docs/real-networks.md, "The passage guarantee")
ROAD_MARGINS_M = (COMFORTABLE_M, 0.3, 0.2)
OBSTACLE_MIN_GAP_M = 0.5   # minGap of the obstacle cars: SUMO inserts them bumper to bumper at 1 m


@dataclass(frozen=True)
class Layout:
    """Where a box field, the start and the goal lie on a network."""

    start: tuple[float, float, float]      # x, y, SUMO angle [deg]
    goal: tuple[float, float]
    field: tuple[float, float, float, float]   # xmin, ymin, xmax, ymax of obstacle centres
    region: tuple[float, float, float, float]  # the box whose drivable area the density refers to
    traffic_edge: str | None = None         # edge that carries moving traffic, if any
    obstacle_ymax: float | None = None      # with moving traffic: keep obstacles below this y
    clear_start_m: float = 10.0             # no obstacle centre within this + its radius of the start
    clear_goal_m: float = 8.0               # ... of the goal


LAYOUTS = {
    # 4 eastbound lanes y in [-14, 0], 2 westbound y in [0, 7]; the field is x in [30, 210] across
    # the whole road: 180 m x 21 m = 3780 m^2 (11 / 25 / 45 obstacles sparse / dense / very_dense)
    "corridor": Layout((10.0, -7.0, 90.0), (230.0, -7.0), (30.0, -13.2, 210.0, 6.2), (30.0, -14.0, 210.0, 7.0),
                       "west", 0.0),
    # the paper's 10x10 raster with 5 m cells; start and target of its Table 3. The ego starts facing
    # east: facing the goal (51 deg) its rear corner stands 0.18 m from the plaza edge, under the
    # 0.4 m every generated field must leave the car on every side. The field is the whole square
    # less the clear discs around start and goal (2153 m^2)
    "plaza": Layout((12.5, 2.5, 90.0), (32.5, 47.5), (1.5, 1.5, 48.5, 48.5), (0.0, 0.0, 50.0, 50.0)),
}

#: networks whose field follows a route (from edge, to edge): the grid's turns left at B0 and
#: right at the signalised B1, so the field covers two junctions' approaches and exits
ROUTES = {"grid": ("A0B0", "B1C1")}


def networks_dir() -> Path:
    here = Path(__file__).resolve().parents[2] / "networks"
    return here if here.is_dir() else Path.cwd() / "networks"


def resolve_network(network: str, is_file: bool = False) -> tuple[Path, str]:
    """A network name in networks/ (corridor, plaza, grid) or a network file -> (path, name).

    ``is_file`` (``--net``): ``network`` is a file path, never a name."""
    p = Path(network)
    looks_like_file = is_file or p.exists() or "/" in network or network.endswith((".xml", ".gz"))
    if looks_like_file:
        if not p.is_file():
            raise InputError(f"network file not found: {p}")
        return p, p.name.split(".")[0] or "net"
    cand = networks_dir() / network / f"{network}.net.xml"
    if not cand.exists():
        known = sorted(d.name for d in networks_dir().iterdir() if d.is_dir()) if networks_dir().is_dir() else []
        raise InputError(f"unknown network {network!r} (known: {', '.join(known)}; or give a .net.xml)")
    return cand, network


def density_per_1000m2(density: str | float) -> float:
    """A density name (:data:`DENSITIES`) or a number: obstacles per 1000 m^2 of field."""
    if isinstance(density, (int, float)) and not isinstance(density, bool):
        val = float(density)
    elif str(density) in DENSITIES:
        return DENSITIES[str(density)]
    else:
        try:
            val = float(density)
        except ValueError:
            raise InputError(f"density {density!r}: use sparse, dense, very_dense or obstacles per 1000 m^2") from None
    if not (0.0 <= val <= 200.0) or math.isnan(val):
        raise InputError(f"density {density!r}: must be between 0 and 200 obstacles per 1000 m^2")
    return val


def obstacle_count(per_1000m2: float, area_m2: float) -> int:
    """Obstacles of a field of ``area_m2`` at ``per_1000m2``."""
    return int(round(per_1000m2 * area_m2 / 1000.0))


def field_area_m2(area: DrivableArea, lay: Layout) -> float:
    """The box field's area the density refers to [m^2]: the drivable area in ``lay.region``
    less the clear discs around the start and the goal."""
    import shapely
    region = area.clip(lay.region).geom
    clear = shapely.union_all([shapely.Point(lay.start[:2]).buffer(lay.clear_start_m, quad_segs=16),
                               shapely.Point(lay.goal).buffer(lay.clear_goal_m, quad_segs=16)])
    return float(region.difference(clear).area)


# ----------------------------------------------------------------------------- route fields


@dataclass(frozen=True)
class Slot:
    """A passenger lane of the route that obstacles may stand on."""

    lane_id: str
    edge_id: str
    index: int
    shape: tuple[tuple[float, float], ...]
    length_m: float     # SUMO's lane length (positions are in it)
    factor: float       # geometric length / SUMO length
    width_m: float

    def point(self, pos: float) -> tuple[float, float]:
        """The lane centre at SUMO lane position ``pos``."""
        import sumolib
        x, y = sumolib.geomhelper.positionAtShapeOffset(self.shape, min(max(pos, 0.0), self.length_m) * self.factor)
        return float(x), float(y)

    def heading(self, pos: float) -> float:
        """ENU heading [rad] of the lane at ``pos`` (over +-0.5 m)."""
        ax, ay = self.point(pos - 0.5)
        bx, by = self.point(pos + 0.5)
        return math.atan2(by - ay, bx - ax)

    def vehicle(self, end: float) -> tuple[float, float, float]:
        """Centre and ENU yaw of a CAR_L car whose front bumper stands at ``end``, as SUMO
        places it: the yaw is the chord from the back to the front bumper, the centre half a
        length behind the front along it (sim.scene.front_to_centre)."""
        fx, fy = self.point(end)
        bx, by = self.point(end - CAR_L)
        yaw = math.atan2(fy - by, fx - bx)
        return fx - 0.5 * CAR_L * math.cos(yaw), fy - 0.5 * CAR_L * math.sin(yaw), yaw


@dataclass(frozen=True)
class RouteLayout:
    """A route field: the route, the ego's departure, the goal, the lanes and the field's area."""

    edges: tuple[str, ...]
    length_m: float
    start: tuple[float, float, float]      # centre x, y, SUMO angle [deg]
    goal: tuple[float, float]
    ego_lane: Slot
    depart_pos: float                       # the ego's front bumper [m] on ego_lane
    slots: tuple[Slot, ...]
    area_m2: float                          # the field the density refers to


#: background traffic of a route field: at most this many crossing routes, each at most this long [m]
MAX_CROSSING_FLOWS = 2
MAX_FLOW_LENGTH_M = 600.0


def background_routes(net: Any, route: list[Any]) -> list[list[str]]:
    """Background traffic of a route field (``--moving``): routes that use none of the route's edges
    (its lanes carry the obstacles): the oncoming carriageway (from the edge opposite the route's
    last edge to the one opposite its first, when both exist), and up to MAX_CROSSING_FLOWS routes
    through the route's junctions (signalised first), from an edge entering the junction to an edge
    leaving it, neither on the route nor opposite one of its edges. Deterministic: edges in id order."""
    on = {e.getID() for e in route}

    def opposite(e: Any) -> Any | None:
        cand = [o for o in e.getToNode().getOutgoing() if o.getToNode() == e.getFromNode() and _passenger_lanes(o)]
        return min(cand, key=lambda o: o.getID()) if cand else None

    def path(a: Any, b: Any) -> list[str] | None:
        p, _ = net.getShortestPath(a, b, vClass="passenger")
        if not p or any(e.getID() in on for e in p) or sum(e.getLength() for e in p) > MAX_FLOW_LENGTH_M:
            return None
        return [e.getID() for e in p]

    out: list[list[str]] = []
    back = {o.getID() for e in route if (o := opposite(e)) is not None}
    oa, ob = opposite(route[-1]), opposite(route[0])
    if oa is not None and ob is not None and (p := path(oa, ob)):
        out.append(p)
    nodes = []
    for e in route[:-1]:
        n = e.getToNode()
        if n not in nodes:
            nodes.append(n)
    nodes.sort(key=lambda n: 0 if n.getType().startswith("traffic_light") else 1)   # stable: route order within
    crossing = 0
    for n in nodes:
        if crossing >= MAX_CROSSING_FLOWS:
            break
        ins = sorted((e for e in n.getIncoming() if e.getID() not in on and e.getID() not in back
                      and e.getFunction() != "internal" and _passenger_lanes(e)), key=lambda e: e.getID())
        outs = sorted((e for e in n.getOutgoing() if e.getID() not in on and e.getID() not in back
                       and e.getFunction() != "internal" and _passenger_lanes(e)), key=lambda e: e.getID())
        done = False
        for a in ins:
            for b in outs:
                if b.getToNode() == a.getFromNode():
                    continue          # a U-turn, not a crossing
                if (p := path(a, b)) and p not in out:
                    out.append(p)
                    crossing += 1
                    done = True
                    break
            if done:
                break
    return out


def _slot(lane: Any) -> Slot:
    import sumolib
    shape = tuple((float(x), float(y)) for x, y, *_ in lane.getShape())
    L = float(lane.getLength())
    geo = float(sumolib.geomhelper.polyLength(shape))
    return Slot(lane.getID(), lane.getEdge().getID(), lane.getIndex(), shape, L, geo / L if L > 0 else 1.0,
                float(lane.getWidth()))


def _passenger_lanes(edge: Any) -> list[Any]:
    return [ln for ln in edge.getLanes() if ln.allows("passenger")]


def find_route(net: Any, net_path: Path, from_edge: str, to_edge: str) -> list[Any]:
    """The passenger route (sumolib edges) from ``from_edge`` to ``to_edge``; InputError naming the
    problem for an unknown edge, an edge without a passenger lane or no route."""
    ends = []
    for eid, opt in ((from_edge, "--from"), (to_edge, "--to")):
        if not net.hasEdge(eid) or net.getEdge(eid).getFunction() == "internal":
            raise InputError(f"{opt} {eid!r}: no such edge in network {net_path}")
        e = net.getEdge(eid)
        if not _passenger_lanes(e):
            raise InputError(f"{opt} {eid!r}: the edge has no lane a passenger car may use")
        ends.append(e)
    path, _ = net.getShortestPath(ends[0], ends[1], vClass="passenger")
    if not path:
        raise InputError(f"no passenger route from edge {from_edge!r} to edge {to_edge!r} in network {net_path}")
    return list(path)


def route_layout(net: Any, route: list[Any]) -> RouteLayout:
    """The ego's departure at the start of the first edge (on a lane that continues along the
    route, its front bumper at ROUTE_DEPART_POS_M), the goal ROUTE_GOAL_BEFORE_END_M before the
    end of the last edge's rightmost passenger lane, the route's lanes and the field's area."""
    import shapely

    from sumo_acodwa.drivable import lane_polygon
    first, last = route[0], route[-1]
    lanes0 = _passenger_lanes(first)
    if len(route) > 1:
        onward = [ln for ln in lanes0 if any(c.getTo() == route[1] for c in ln.getOutgoing())]
        lanes0 = onward or lanes0
    ego = _slot(lanes0[0])
    if ego.length_m < CAR_L + 0.1:
        raise InputError(f"--from {first.getID()!r}: the edge is {ego.length_m:.1f} m long, too short for the "
                         f"{CAR_L} m ego to depart on")
    depart = min(ROUTE_DEPART_POS_M, ego.length_m)
    sx, sy, syaw = ego.vehicle(depart)
    goal_lane = _slot(_passenger_lanes(last)[0])
    gx, gy = goal_lane.point(max(goal_lane.length_m - ROUTE_GOAL_BEFORE_END_M, 0.5 * goal_lane.length_m))
    length = float(sum(e.getLength() for e in route))
    if length < 2 * ROUTE_CLEAR_M + 10.0:
        raise InputError(f"the route {first.getID()} -> {last.getID()} is {length:.0f} m long; a field needs "
                         f"more than {2 * ROUTE_CLEAR_M + 10.0:.0f} m (clear {ROUTE_CLEAR_M:.0f} m at either end)")
    seen: set[str] = set()
    slots = []
    for e in route:
        if e.getID() in seen:
            continue
        seen.add(e.getID())
        slots += [_slot(ln) for ln in _passenger_lanes(e)]
    lanes = shapely.union_all([lane_polygon(s.shape, s.width_m) for s in slots])
    clear = shapely.union_all([shapely.Point(sx, sy).buffer(ROUTE_CLEAR_M, quad_segs=16),
                               shapely.Point(gx, gy).buffer(ROUTE_CLEAR_M, quad_segs=16)])
    area = float(lanes.difference(clear).area)
    ang = (90.0 - math.degrees(syaw)) % 360.0
    return RouteLayout(tuple(e.getID() for e in route), length, (round(sx, 2), round(sy, 2), round(ang, 2)),
                       (round(gx, 2), round(gy, 2)), ego, depart, tuple(slots), area)


@dataclass(frozen=True)
class Obstacle:
    kind: str
    x: float
    y: float
    yaw: float
    size: float   # barrier length / cone radius
    lane: str = ""       # route fields: the lane a parked or stopped car stands on
    end: float = 0.0     # route fields: its front bumper's lane position [m]


def _on_lane(net: Any, x: float, y: float) -> tuple[float, float, float] | None:
    """A stopped vehicle stands on the lane centre: the centre and heading nearest to (x, y)."""
    import sumolib
    lane, pos = _nearest_lane(net, x, y)
    if lane is None:
        return None
    shape = lane.getShape()
    L = lane.getLength()
    pos = min(max(pos, CAR_L / 2 + 0.1), L - CAR_L / 2)
    cx, cy = sumolib.geomhelper.positionAtShapeOffset(shape, pos)
    ang = sumolib.geomhelper.rotationAtShapeOffset(shape, pos)   # radians, ENU
    return float(cx), float(cy), float(ang)


def _draw(rng: np.random.Generator, n: int, lay: Layout, area: DrivableArea, net: Any,
          keep_traffic_lanes: bool) -> list[Obstacle]:
    kinds = list(KIND_P)
    p = np.array([KIND_P[k] for k in kinds])
    out: list[Obstacle] = []
    placed: list[tuple[float, float, float]] = []
    xmin, ymin, xmax, ymax = lay.field
    if keep_traffic_lanes and lay.obstacle_ymax is not None:
        ymax = min(ymax, lay.obstacle_ymax - 1.0)
    sx, sy, _ = lay.start
    gx, gy = lay.goal
    guard = 0
    while len(out) < n and guard < 50 * max(n, 1):
        guard += 1
        kind = kinds[int(rng.choice(len(kinds), p=p))]
        x, y = float(rng.uniform(xmin, xmax)), float(rng.uniform(ymin, ymax))
        if kind == "stopped":
            snapped = _on_lane(net, x, y)
            if snapped is None:
                continue
            x, y, yaw = snapped
            r, size = math.hypot(CAR_L, CAR_W) / 2, CAR_L
        elif kind == "parked":
            yaw = float(rng.choice([0.0, 0.0, math.pi / 4])) + (math.pi if rng.random() < 0.5 else 0.0)
            r, size = math.hypot(CAR_L, CAR_W) / 2, CAR_L
        elif kind == "cone":
            yaw, size = 0.0, 0.3
            r = size
        else:
            yaw, size = float(rng.uniform(0, math.pi)), float(rng.uniform(2.0, 4.0))
            r = size / 2
        if math.hypot(x - sx, y - sy) < lay.clear_start_m + r or math.hypot(x - gx, y - gy) < lay.clear_goal_m + r:
            continue
        if any(math.hypot(x - px, y - py) < r + pr + 0.4 for px, py, pr in placed):
            continue
        if not bool(area.contains(np.array([[x, y]]))[0]):
            continue
        out.append(Obstacle(kind, round(x, 2), round(y, 2), round(yaw, 4), round(size, 2)))
        placed.append((x, y, r))
    return out


def _side_gap_ok(road: BaseGeometry, slot: Slot, pos: float, lat: float, half_w: float) -> bool:
    """Whether the road (a shapely geometry) leaves SIDE_GAP_M on at least one side of an obstacle
    that spans ``lat +- half_w`` across ``slot`` at ``pos``: a cheap test that keeps hopeless
    placements (a car filling a one-lane road) out of the draws."""
    import shapely
    cx, cy = slot.point(pos)
    h = slot.heading(pos)
    nx, ny = -math.sin(h), math.cos(h)
    reach = 3.0 * SIDE_GAP_M + half_w + abs(lat)
    line = shapely.LineString([(cx - reach * nx, cy - reach * ny), (cx + reach * nx, cy + reach * ny)])
    cut = road.intersection(line)
    pieces = getattr(cut, "geoms", [cut])
    for piece in pieces:
        if piece.is_empty or piece.geom_type != "LineString":
            continue
        offs = sorted(((px - cx) * nx + (py - cy) * ny) for px, py in piece.coords[:2])
        lo, hi = offs[0], offs[-1]
        if lo - 1e-6 <= lat <= hi + 1e-6:
            return (lat - half_w) - lo >= SIDE_GAP_M or hi - (lat + half_w) >= SIDE_GAP_M
    return False


def _draw_route(rng: np.random.Generator, n: int, lay: RouteLayout, road: BaseGeometry) -> list[Obstacle]:
    """``n`` obstacles on the route's lanes: wholly on their lane, END_GAP_M from its ends (no
    junction), their footprint ROUTE_CLEAR_M from start and goal, 0.4 m apart, cars on one lane
    at least a car length + 1 m apart (SUMO inserts them all)."""
    kinds = list(KIND_P)
    p = np.array([KIND_P[k] for k in kinds])
    w = np.array([max(s.length_m - CAR_L - 2 * END_GAP_M, 0.0) for s in lay.slots])
    if w.sum() <= 0:
        return []
    w = w / w.sum()
    out: list[Obstacle] = []
    placed: list[tuple[float, float, float]] = []
    ends: dict[str, list[float]] = {}
    sx, sy, _ = lay.start
    gx, gy = lay.goal
    guard = 0
    while len(out) < n and guard < 50 * max(n, 1):
        guard += 1
        kind = kinds[int(rng.choice(len(kinds), p=p))]
        s = lay.slots[int(rng.choice(len(lay.slots), p=w))]
        along = float(rng.uniform(0.0, 1.0))
        if kind in ("parked", "stopped"):
            lo, hi = CAR_L + END_GAP_M, s.length_m - END_GAP_M
            end = round(lo + along * (hi - lo), 2)
            x, y, yaw = s.vehicle(end)
            r, size, lat, half_w, pos = math.hypot(CAR_L, CAR_W) / 2, CAR_L, 0.0, 0.5 * CAR_W, end - 0.5 * CAR_L
            if any(abs(end - e) < CAR_L + 2 * OBSTACLE_MIN_GAP_M for e in ends.get(s.lane_id, ())):
                continue
        else:
            if kind == "cone":
                size = 0.3
                half_along = size
            else:
                size = float(rng.uniform(2.0, 4.0))
                rel = float(rng.uniform(-0.5, 0.5))     # roughly along the lane: a lane closure's side
            half_w = size if kind == "cone" else 0.5 * size * abs(math.sin(rel)) + 0.3 * math.cos(rel)
            if kind == "barrier":
                half_along = 0.5 * size * abs(math.cos(rel)) + 0.3 * abs(math.sin(rel))
            lo, hi = half_along + END_GAP_M, s.length_m - half_along - END_GAP_M
            if hi <= lo:
                continue
            pos = lo + along * (hi - lo)
            room = max(0.5 * s.width_m - half_w, 0.0)
            lat = float(rng.uniform(-room, room))
            cx, cy = s.point(pos)
            h = s.heading(pos)
            x, y = cx - lat * math.sin(h), cy + lat * math.cos(h)
            yaw = 0.0 if kind == "cone" else h + rel
            r = size if kind == "cone" else 0.5 * size
            end = 0.0
        if math.hypot(x - sx, y - sy) < ROUTE_CLEAR_M + r or math.hypot(x - gx, y - gy) < ROUTE_CLEAR_M + r:
            continue
        if any(math.hypot(x - px, y - py) < r + pr + 0.4 for px, py, pr in placed):
            continue
        if not _side_gap_ok(road, s, pos, lat, half_w):
            continue
        yaw = (yaw + math.pi) % (2 * math.pi) - math.pi
        if kind in ("parked", "stopped"):
            ends.setdefault(s.lane_id, []).append(end)
            out.append(Obstacle(kind, round(x, 2), round(y, 2), round(yaw, 4), size, s.lane_id, end))
        else:
            out.append(Obstacle(kind, round(x, 2), round(y, 2), round(yaw, 4), round(size, 2)))
        placed.append((x, y, r))
    return out


def _shapes(obs: list[Obstacle]) -> ShapeSet:
    shapes: list[Shape] = []
    for k, o in enumerate(obs):
        if o.kind in ("parked", "stopped"):
            shapes.append(Rect(o.x, o.y, o.yaw, CAR_L, CAR_W, id=f"{o.kind}_{k}"))
        elif o.kind == "cone":
            shapes.append(Disc(o.x, o.y, o.size, id=f"cone_{k}"))
        else:
            shapes.append(Polygon(_barrier_points(o), id=f"barrier_{k}"))
    return ShapeSet.from_shapes(shapes)


def _barrier_points(o: Obstacle) -> tuple[tuple[float, float], ...]:
    c, s = math.cos(o.yaw), math.sin(o.yaw)
    hl, hw = 0.5 * o.size, 0.3
    return tuple((round(o.x + c * a - s * b, 2), round(o.y + s * a + c * b, 2))
                 for a, b in ((hl, hw), (-hl, hw), (-hl, -hw), (hl, -hw)))


def generate_scenario(network: str, density: str | float, seed: int, out_dir: Path | str,
                      allow_blocked: bool = False, moving_vph: float = 0.0, max_draws: int = MAX_TRIES,
                      from_edge: str | None = None, to_edge: str | None = None, net_is_file: bool = False) -> Path:
    """Write a dense-field scenario; return its .sumocfg.

    ``network``: a name in networks/ or a network file (``net_is_file``: always a file). With
    ``from_edge`` and ``to_edge`` (or on a network of :data:`ROUTES`, or a file without them: its
    longest passenger edge) the field follows the route between them; else the box field of
    :data:`LAYOUTS`. Raises InputError (exit 2) for bad input, NoPathError if no draw of
    ``max_draws`` is comfortable."""
    if (from_edge is None) != (to_edge is None):
        raise InputError("give both --from and --to (the route's first and last edge), or neither")
    if max_draws < 1:
        raise InputError(f"max draws {max_draws}: must be at least 1")
    if not 0.0 <= moving_vph < 1e6:
        raise InputError(f"--moving {moving_vph:g}: must be a flow of 0 or more vehicles per hour")
    net_path, net_name = resolve_network(network, net_is_file)
    per1000 = density_per_1000m2(density)
    net = _read(net_path)
    out = Path(out_dir)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(f"output directory {out} cannot be created: {exc.strerror}") from None
    name = f"{net_name}_{str(density).replace('.', 'p')}_s{seed}"
    lay = LAYOUTS.get(net_name) if from_edge is None and not net_is_file else None
    if lay is None:
        if from_edge is None:
            from_edge, to_edge = ROUTES.get(net_name) or (_longest_edge(net, net_path),) * 2
        return _generate_route(net, net_path, name, find_route(net, net_path, from_edge, str(to_edge)), per1000,
                               density, seed, out, allow_blocked, max_draws, moving_vph)
    return _generate_box(net, net_path, net_name, name, lay, per1000, density, seed, out, allow_blocked,
                         moving_vph, max_draws)


def _read(net_path: Path) -> Any:
    """The network with internal lanes; a one-line InputError if it cannot be read."""
    from sumo_acodwa.sim.scene import read_net
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            net = read_net(net_path)
    except ScenarioError as exc:
        raise ScenarioError(" ".join(str(exc).split())) from None
    if not net.getEdges(withInternal=False):
        raise ScenarioError(f"net file {net_path} has no edges: not a SUMO network")
    return net


def _longest_edge(net: Any, net_path: Path) -> str:
    edges = [e for e in net.getEdges(withInternal=False) if _passenger_lanes(e)]
    if not edges:
        raise ScenarioError(f"net file {net_path} has no edge for passenger cars")
    return max(edges, key=lambda e: (e.getLength(), e.getID())).getID()


def _classify(area: DrivableArea, obs: list[Obstacle], start: tuple[float, float, float], goal: tuple[float, float],
              cfg: Config, plan_box: tuple[float, float, float, float] | None = None,
              cache: dict | None = None, road_margin_m: float | None = None) -> bool:
    from sumo_acodwa.planning.passage import classify_passage
    start_pose = (start[0], start[1], math.radians(90.0 - start[2]))
    try:
        return classify_passage(
            area, _shapes(obs), start_pose, goal, CAR_L, CAR_W, cfg.vehicle, COMFORTABLE_M, COMFORTABLE_M,
            reverse=False, field_cell_m=cfg.map.field_cell_m, cfg=cfg.hybrid,
            goal_tolerance_m=cfg.planner.goal_tolerance_m, area_margin_m=cfg.map.area_margin_m,
            plan_box=plan_box, field_cache=cache, road_margin_m=road_margin_m).kind == "comfortable"
    except RuntimeError as exc:
        # hybrid_astar's exact check found the path it returned under the margin: that path is not
        # comfortable, so the draw is not (counted as a failed draw; see the log)
        log.warning("classify_passage: %s; the draw counts as not comfortable", exc)
        return False


def _road_margin(area: DrivableArea, lay: RouteLayout, cfg: Config, plan_box: tuple[float, float, float, float] | None,
                 cache: dict) -> float:
    """The empty route's own margin from the road edge: the first of ROAD_MARGINS_M at which a
    forward Hybrid A* path exists without obstacles; a NoPathError (exit 2) when not even the
    last (the run's hard minimum ``map.min_clearance_m``) does."""
    from sumo_acodwa.planning.passage import road_margin
    s = lay.start
    ps = road_margin(area, (s[0], s[1], math.radians(90.0 - s[2])), lay.goal, ROAD_MARGINS_M,
                     length_m=CAR_L, width_m=CAR_W, veh=cfg.vehicle, reverse=False,
                     field_cell_m=cfg.map.field_cell_m, cfg=cfg.hybrid, goal_tolerance_m=cfg.planner.goal_tolerance_m,
                     area_margin_m=cfg.map.area_margin_m, plan_box=plan_box, field_cache=cache)
    if ps.path is None:
        raise NoPathError(lay.start[:2], lay.goal, f"the route {lay.edges[0]} -> {lay.edges[-1]} itself, without "
                          f"obstacles, leaves the ego no path keeping {ROAD_MARGINS_M[-1]} m from the road edge "
                          "without reversing (a U-turn or a corner too sharp); choose other edges")
    if ps.margin_m < COMFORTABLE_M:
        log.warning("the route %s -> %s keeps only %.2f m from the road edge even without obstacles: the field's "
                    "obstacles must leave %.2f m from themselves and %.2f m from the road", lay.edges[0],
                    lay.edges[-1], ps.margin_m, COMFORTABLE_M, ps.margin_m)
    return ps.margin_m


def _no_draw(start: tuple[float, ...], goal: tuple[float, float], n: int, max_draws: int, seed: int) -> NoPathError:
    return NoPathError(start[:2], goal, f"no passable field of {n} obstacles in {max_draws} draws "
                       f"(seed {seed}); lower the density or use --allow-blocked")


def _generate_box(net: Any, net_path: Path, net_name: str, name: str, lay: Layout, per1000: float, density: str | float,
                  seed: int,
                  out: Path, allow_blocked: bool, moving_vph: float, max_draws: int) -> Path:
    import sumolib

    from sumo_acodwa.sim.scene import drivable_area
    net = sumolib.net.readNet(str(net_path))   # as before route fields: no internal lanes, same draws
    if moving_vph > 0 and (lay.traffic_edge is None or not net.hasEdge(lay.traffic_edge)):
        raise InputError(f"network {net_name!r} has no edge for moving traffic next to the field")
    area = drivable_area(str(net_path))
    n = obstacle_count(per1000, field_area_m2(area, lay))
    rng = np.random.default_rng(seed)
    cfg = Config()
    obs: list[Obstacle] = []
    for attempt in range(max_draws):
        obs = _draw(rng, n, lay, area, net, moving_vph > 0)
        if allow_blocked or _classify(area, obs, lay.start, lay.goal, cfg):
            break
    else:
        raise _no_draw(lay.start, lay.goal, n, max_draws, seed)
    shutil.copyfile(net_path, out / f"{name}.net.xml")
    (out / f"{name}.rou.xml").write_text(_routes_xml(net, obs, lay, name, moving_vph), encoding="utf-8")
    (out / f"{name}.add.xml").write_text(_additional_xml(net, obs, name), encoding="utf-8")
    cfg_path = out / f"{name}.sumocfg"
    cfg_path.write_text(_cfg_xml(name), encoding="utf-8")
    log.info("generated %s: %d obstacles (%s) after %d draws", cfg_path, len(obs), density, attempt + 1)
    return cfg_path


def _generate_route(net: Any, net_path: Path, name: str, route: list[Any], per1000: float, density: str | float, seed: int,
                    out: Path,
                    allow_blocked: bool, max_draws: int, moving_vph: float = 0.0) -> Path:
    from sumo_acodwa.sim.scene import drivable_area
    lay = route_layout(net, route)
    cfg = Config()
    area = drivable_area(str(net_path), net, route_edges=list(lay.edges), margin_m=cfg.map.area_margin_m)
    n = obstacle_count(per1000, lay.area_m2)
    box = area.bounds()     # the run plans on the corridor's bounds (sim/cosim.py)
    cache: dict = {}
    road_m = COMFORTABLE_M
    if not allow_blocked:
        road_m = _road_margin(area, lay, cfg, box, cache)
    rng = np.random.default_rng(seed)
    obs: list[Obstacle] = []
    for attempt in range(max_draws):
        obs = _draw_route(rng, n, lay, area.geom)
        if allow_blocked or _classify(area, obs, lay.start, lay.goal, cfg, box, cache, road_m):
            break
    else:
        raise _no_draw(lay.start, lay.goal, n, max_draws, seed)
    gz = net_path.read_bytes()[:2] == b"\x1f\x8b"
    net_file = f"{name}.net.xml" + (".gz" if gz else "")
    shutil.copyfile(net_path, out / net_file)
    head = (f"{name}: generated by sumo_acodwa generate on {escape(net_path.name)}, route {escape(lay.edges[0])} -> "
            f"{escape(lay.edges[-1])} ({len(lay.edges)} edges, {lay.length_m:.0f} m), {len(obs)} obstacles "
            f"({per1000:g} per 1000 m2 of {lay.area_m2:.0f} m2 of route lanes) from the seed").replace("--", "- -")
    flows = background_routes(net, route) if moving_vph > 0 else []
    if moving_vph > 0 and not flows:
        raise InputError(f"--moving: the route {lay.edges[0]} -> {lay.edges[-1]} has no oncoming lanes and no "
                         "crossing roads for background traffic")
    (out / f"{name}.rou.xml").write_text(_route_routes_xml(obs, lay, head, flows, moving_vph), encoding="utf-8")
    (out / f"{name}.add.xml").write_text(_route_additional_xml(obs, head), encoding="utf-8")
    cfg_path = out / f"{name}.sumocfg"
    cfg_path.write_text(_cfg_xml(name, net_file), encoding="utf-8")
    log.info("generated %s: %d obstacles (%s) after %d draws", cfg_path, len(obs), density, attempt + 1)
    return cfg_path


# ----------------------------------------------------------------------------- XML


def _nearest_lane(net: Any, x: float, y: float) -> tuple[Any | None, float]:
    """The passenger lane whose centreline is nearest to (x, y), and the lane position there.

    Searched within 10 m, then (for wide lanes such as the plaza's 50 m one, whose
    centreline may be far from a point on it) within 10 m beyond the widest lane's half width.
    """
    lanes: list = []
    for radius in (10.0, 10.0 + 0.5 * _widest_lane(net)):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")   # sumolib: "rtree not available, brute-force fallback"
            lanes = net.getNeighboringLanes(x, y, radius, includeJunctions=False)
        lanes = [(l, d) for l, d in lanes if l.allows("passenger")]
        if lanes:
            break
    if not lanes:
        return None, 0.0
    lane, _ = min(lanes, key=lambda ld: (ld[1], ld[0].getID()))
    pos, _ = lane.getClosestLanePosAndDist((x, y))
    return lane, float(pos)


def _stand(net: Any, o: Obstacle) -> tuple[Any, float] | None:
    """The lane a parked or stopped vehicle belongs to and the lane position of its front
    bumper (its stop's end), or None off every lane."""
    lane, pos = _nearest_lane(net, o.x, o.y)
    if lane is None:
        return None
    return lane, min(max(pos + CAR_L / 2, CAR_L + 0.1), lane.getLength())


def _widest_lane(net: Any) -> float:
    return max((l.getWidth() for e in net.getEdges() for l in e.getLanes()), default=0.0)


def _depart_at(lane: Any, centre_pos: float, x: float, y: float) -> tuple[float, float]:
    """departPos (the front bumper's lane position) and departPosLat (left of the lane centre
    positive) that put the ego's centre at (x, y) on ``lane``, ``centre_pos`` being its lane position."""
    import sumolib
    L = lane.getLength()
    pos = min(max(centre_pos, 0.0), L)
    cx, cy = sumolib.geomhelper.positionAtShapeOffset(lane.getShape(), pos)
    ang = sumolib.geomhelper.rotationAtShapeOffset(lane.getShape(), pos)   # ENU radians
    lat = -math.sin(ang) * (x - cx) + math.cos(ang) * (y - cy)
    return min(max(pos + CAR_L / 2, CAR_L), L), lat


def _routes_xml(net: Any, obs: list[Obstacle], lay: Layout, name: str, moving_vph: float) -> str:
    sx, sy, sa = lay.start
    ego_lane, ego_pos = _nearest_lane(net, sx, sy)
    if ego_lane is None:
        raise ScenarioError(f"no lane near the start ({sx}, {sy})")
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f"<!-- {name}: generated by sumo_acodwa generate (obstacles from the seed) -->",
             "<routes>",
             '    <vType id="ego_type" length="4.5" width="1.8" maxSpeed="13.89" accel="2.5" decel="4.5" '
             'vClass="passenger" color="0,200,0"/>',
             '    <vType id="obstacle_car" length="4.5" width="1.8" vClass="passenger" color="0,120,255"/>',
             '    <vType id="traffic_car" length="4.5" width="1.8" vClass="passenger" color="200,200,200" '
             'lcStrategic="-1"/>']
    stands = {k: st for k, o in enumerate(obs) if o.kind in ("parked", "stopped") and (st := _stand(net, o))}
    edges = sorted({ego_lane.getEdge().getID()} | {l.getEdge().getID() for o in obs
                                                    for l in [_nearest_lane(net, o.x, o.y)[0]] if l is not None})
    for e in edges:
        lines.append(f'    <route id="r_{e}" edges="{e}"/>')
    ego_depart, ego_lat = _depart_at(ego_lane, ego_pos, sx, sy)
    lines.append(f'    <vehicle id="ego" type="ego_type" route="r_{ego_lane.getEdge().getID()}" depart="0.00" '
                 f'departLane="{ego_lane.getIndex()}" departPos="{ego_depart:.2f}" departPosLat="{ego_lat:.2f}" '
                 'departSpeed="2.78">\n'
                 f'        <param key="start" value="{sx:.2f},{sy:.2f},{sa:.2f}"/>\n'
                 f'        <param key="goal" value="{lay.goal[0]:.2f},{lay.goal[1]:.2f}"/>\n'
                 '    </vehicle>')
    for k, (lane, end) in stands.items():
        vid = f"{obs[k].kind}_{k}"
        if obs[k].kind == "stopped":
            # standing on its lane from the first step: its stop ends at its front bumper
            stop = f'<stop lane="{lane.getID()}" startPos="{end - CAR_L:.2f}" endPos="{end:.2f}" duration="100000"/>'
        else:
            stop = f'<stop parkingArea="pa_{vid}" duration="100000"/>'
        lines.append(f'    <vehicle id="{vid}" type="obstacle_car" route="r_{lane.getEdge().getID()}" '
                     f'depart="0.00" departLane="{lane.getIndex()}" departPos="{end:.2f}" departSpeed="0.00">\n'
                     f'        {stop}\n    </vehicle>')
    if moving_vph > 0 and lay.traffic_edge:
        lines.append(f'    <route id="r_traffic" edges="{lay.traffic_edge}"/>')
        lines.append(f'    <flow id="traffic" type="traffic_car" route="r_traffic" begin="0" end="100000" '
                     f'vehsPerHour="{moving_vph:.1f}" departLane="random" departSpeed="max"/>')
    lines.append("</routes>")
    return "\n".join(lines) + "\n"


def _additional_xml(net: Any, obs: list[Obstacle], name: str) -> str:
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f"<!-- {name}: parked vehicles stand in their parkingArea's explicit space (front bumper x,y; "
             "vehicle angle = 180 - space angle); cones are POIs (width = diameter); barriers are polygons -->",
             "<additional>"]
    for k, o in enumerate(obs):
        if o.kind == "parked":
            st = _stand(net, o)
            if st is None:
                continue
            lane, end = st
            fx = o.x + 0.5 * CAR_L * math.cos(o.yaw)
            fy = o.y + 0.5 * CAR_L * math.sin(o.yaw)
            nav = (90.0 - math.degrees(o.yaw)) % 360.0
            space_angle = (180.0 - nav) % 360.0
            lines.append(f'    <parkingArea id="pa_{o.kind}_{k}" lane="{lane.getID()}" startPos="{end - CAR_L:.2f}" '
                         f'endPos="{end:.2f}" roadsideCapacity="0">')
            lines.append(f'        <space x="{fx:.2f}" y="{fy:.2f}" angle="{space_angle:.2f}"/>')
            lines.append("    </parkingArea>")
        elif o.kind in ("cone", "barrier"):
            lines.append(_shape_xml(k, o))
    lines.append("</additional>")
    return "\n".join(lines) + "\n"


def _route_routes_xml(obs: list[Obstacle], lay: RouteLayout, head: str, flows: list[list[str]] | None = None,
                      moving_vph: float = 0.0) -> str:
    ego = lay.ego_lane
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', f"<!-- {head} -->", "<routes>",
             '    <vType id="ego_type" length="4.5" width="1.8" maxSpeed="13.89" accel="2.5" decel="4.5" '
             'vClass="passenger" color="0,200,0"/>',
             f'    <vType id="obstacle_car" length="4.5" width="1.8" minGap="{OBSTACLE_MIN_GAP_M:.2f}" '
             'vClass="passenger" color="0,120,255"/>',
             f'    <route id="r_ego" edges="{escape(" ".join(lay.edges))}"/>']
    edges = sorted({o.lane.rsplit("_", 1)[0] for o in obs if o.lane})
    lines += [f'    <route id="r_{escape(e)}" edges="{escape(e)}"/>' for e in edges]
    sx, sy, sa = lay.start
    lines.append(f'    <vehicle id="ego" type="ego_type" route="r_ego" depart="0.00" departLane="{ego.index}" '
                 f'departPos="{lay.depart_pos:.2f}" departPosLat="0.00" departSpeed="2.78">\n'
                 f'        <param key="start" value="{sx:.2f},{sy:.2f},{sa:.2f}"/>\n'
                 f'        <param key="goal" value="{lay.goal[0]:.2f},{lay.goal[1]:.2f}"/>\n'
                 '    </vehicle>')
    for k, o in enumerate(obs):
        if not o.lane:
            continue
        vid = f"{o.kind}_{k}"
        edge, idx = o.lane.rsplit("_", 1)
        if o.kind == "stopped":   # standing on its lane from the first step: the stop ends at its front bumper
            stop = (f'<stop lane="{escape(o.lane)}" startPos="{o.end - CAR_L:.2f}" endPos="{o.end:.2f}" '
                    'duration="100000"/>')
        else:                     # parked on the road: an onRoad parkingArea's single lot, at its endPos
            stop = f'<stop parkingArea="pa_{vid}" duration="100000"/>'
        lines.append(f'    <vehicle id="{vid}" type="obstacle_car" route="r_{escape(edge)}" depart="0.00" '
                     f'departLane="{idx}" departPos="{o.end:.2f}" departSpeed="0.00">\n        {stop}\n    </vehicle>')
    if flows:
        lines.append('    <vType id="traffic_car" length="4.5" width="1.8" vClass="passenger" color="200,200,200"/>')
    for i, edges in enumerate(flows or [], 1):
        lines.append(f'    <flow id="traffic_{i}" type="traffic_car" begin="0" end="300" vehsPerHour="{moving_vph:.1f}" '
                     f'departLane="best" departSpeed="max">\n        <route edges="{escape(" ".join(edges))}"/>\n'
                     '    </flow>')
    lines.append("</routes>")
    return "\n".join(lines) + "\n"


def _route_additional_xml(obs: list[Obstacle], head: str) -> str:
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f"<!-- {head}. Parked cars stand ON their lane (onRoad parkingArea, one lot at endPos); cones are "
             "POIs (width = diameter); barriers are polygons -->", "<additional>"]
    for k, o in enumerate(obs):
        if o.kind == "parked":
            lines.append(f'    <parkingArea id="pa_parked_{k}" lane="{escape(o.lane)}" '
                         f'startPos="{o.end - CAR_L - OBSTACLE_MIN_GAP_M:.2f}" endPos="{o.end:.2f}" '
                         'roadsideCapacity="1" onRoad="true"/>')
        elif o.kind in ("cone", "barrier"):
            lines.append(_shape_xml(k, o))
    lines.append("</additional>")
    return "\n".join(lines) + "\n"


def _shape_xml(k: int, o: Obstacle) -> str:
    """The additional-file line of a cone (a POI, width = diameter) or a barrier (a filled polygon)."""
    if o.kind == "cone":
        return (f'    <poi id="cone_{k}" type="cone" x="{o.x:.2f}" y="{o.y:.2f}" color="orange" '
                f'width="{2 * o.size:.2f}" height="{2 * o.size:.2f}"/>')
    pts = _barrier_points(o)
    shape = " ".join(f"{x:.2f},{y:.2f}" for x, y in pts + pts[:1])
    return f'    <poly id="barrier_{k}" type="barrier" shape="{shape}" fill="1" color="red"/>'


def _cfg_xml(name: str, net_file: str | None = None) -> str:
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<configuration>
    <input>
        <net-file value="{escape(net_file or name + '.net.xml')}"/>
        <route-files value="{name}.rou.xml"/>
        <additional-files value="{name}.add.xml"/>
    </input>
    <time>
        <begin value="0"/>
        <end value="300"/>
        <step-length value="0.1"/>
    </time>
    <processing>
        <time-to-teleport value="-1"/>
    </processing>
</configuration>
"""


def generate_cli(args: argparse.Namespace) -> int:
    """``generate`` on a dense-field network (``--network street`` is scenario/street.py's)."""
    if (args.network is None) == (args.net is None):
        raise InputError("generate: give the network once: --network NAME_OR_FILE or --net FILE")
    if args.density is None:
        raise InputError("generate: --density is required (sparse, dense, very_dense or obstacles per 1000 m^2)")
    path = generate_scenario(args.net or args.network, args.density, args.seed, Path(args.out), args.allow_blocked,
                             args.moving, args.max_draws, args.from_edge, args.to_edge, net_is_file=args.net is not None)
    print(f"wrote {path}")
    return 0
