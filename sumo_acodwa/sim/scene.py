"""SUMO state -> world snapshot, and command -> moveToXY: the SUMO boundary.

SUMO gives a vehicle's FRONT BUMPER position and its navigational angle in
degrees (0 = north, clockwise); the planner works with centre poses and ENU
yaw in radians. :func:`front_to_centre` and :func:`centre_to_front` are the
only places that convert.

Obstacles:

- stopped and parked vehicles (``getStopState & 1``) are static; the set is
  updated on SUMO's stop-starting / stop-ending / arrival events, and its
  version number changes with it (the controller rebuilds its map then);
- POIs (discs: radius = width / 2, else the ``radius`` param, else 0.5 m) and
  polygons are static, read once;
- every other vehicle near the ego (the other automated vehicles of a fleet among
  them) comes through a context subscription of radius ``run.context_radius_m``
  with position, angle, speed, size, lane, lane position, acceleration and allowed
  speed (in a fleet the subscription gives the ids alone and one subscription for all egos
  the variables: :class:`StepVehicles`), and is predicted along its lanes (:class:`LanePaths`: its lane's shape
  from where it is, then the lanes SUMO's driver will take, internal junction
  lanes included) at its speed (its acceleration for :data:`ACCEL_HOLD_S`), its
  speed held within ``[0, allowed speed]``, front and rear on the path as SUMO
  puts them (:class:`~sumo_acodwa.prediction.PathPrediction`); a vehicle off the
  lanes (a moveToXY'd car off the road) at constant velocity, and so is an automated
  vehicle that another scene of the simulation commanded backwards (SUMO reports it at
  speed 0; :data:`_COMMANDED` has the signed speed); an automated vehicle that another scene
  commanded to brake harder than :data:`COMMANDED_BRAKE_MPS2` is predicted to keep braking at its
  commanded rate until it stops (its planner brakes until a window admits a trajectory, not as
  SUMO's driver does); an automated vehicle that another scene
  put off every lane is missing from SUMO's context results and is read by its own
  variables (:data:`_COMMANDED`);
- the drivable area (:func:`drivable_area`) is the union of the network's lanes
  that allow passenger cars, their internal lanes and junction shapes, closed
  against SUMO's rounding slivers, optionally restricted to a corridor around
  the ego's route;
- a stopped vehicle whose footprint lies (all but a sliver) off that area (``parking="true"``
  stops and roadside parkingArea spaces stand beside the lane) is no obstacle
  to a car on the road: it is ignored, and a warning at load time says how many.
"""

from __future__ import annotations

import contextlib
import logging
import math
from collections.abc import Collection, Iterable, Iterator, Mapping, Sequence
from collections.abc import Set as AbstractSet
from pathlib import Path
from typing import Any, NamedTuple, TypeAlias

import numpy as np
import shapely
from shapely.geometry import Polygon as ShapelyPolygon
from shapely.geometry.base import BaseGeometry

from sumo_acodwa.drivable import DEFAULT_CLOSING_M, DrivableArea, lane_polygon
from sumo_acodwa.errors import EgoNotFoundError, ScenarioError
from sumo_acodwa.geometry import Disc, Polygon, Rect, ShapeSet
from sumo_acodwa.planning.episode import exact_clearance  # noqa: F401 - its home was here (tests, callers)
from sumo_acodwa.planning.lanes import Lane, LaneMap
from sumo_acodwa.planning.raster import GridSpec, tiled_mask
from sumo_acodwa.planning.world import Command, EgoState, Snapshot
from sumo_acodwa.sim.backend import Backend, on_close
from sumo_acodwa.sim.rows import RowInput, VehicleRows
from sumo_acodwa.sim.view import PREFIX as DRAWN_PREFIX

#: sumolib ships no type information: a network read by :func:`read_net` (``sumolib.net.Net``) and its
#: edges, nodes and lanes (``sumolib.net.edge.Edge``, ``.node.Node``, ``.lane.Lane``)
SumoNet: TypeAlias = Any
SumoEdge: TypeAlias = Any
SumoNode: TypeAlias = Any
SumoLane: TypeAlias = Any
#: a connection to a running SUMO: the libsumo or traci module (:attr:`Backend.conn`), untyped too
Connection: TypeAlias = Any

log = logging.getLogger(__name__)

# traci/libsumo variable ids (traci.constants)
VAR_SPEED, VAR_POSITION, VAR_ANGLE, VAR_LENGTH, VAR_WIDTH = 0x40, 0x42, 0x43, 0x44, 0x4D
VAR_LANE_ID, VAR_LANEPOSITION, VAR_ACCELERATION, VAR_ALLOWED_SPEED = 0x51, 0x56, 0x72, 0xB7
#: the variables of the context subscription for the vehicles around the ego
CONTEXT_VARS = [VAR_POSITION, VAR_ANGLE, VAR_SPEED, VAR_LENGTH, VAR_WIDTH, VAR_LANE_ID, VAR_LANEPOSITION,
                VAR_ACCELERATION, VAR_ALLOWED_SPEED]
CMD_GET_VEHICLE_VARIABLE = 0xA4
#: a context subscription of this variable alone gives the ids of the vehicles in range and no value
TRACI_ID_LIST = 0x00
SPEED_MODE_NO_CHECKS = 32
LANE_CHANGE_MODE_NONE = 0
KEEP_ROUTE_EXACT_OFFROAD = 2
DEFAULT_POI_RADIUS_M = 0.5


def front_to_centre(fx: float, fy: float, angle_deg: float, length: float) -> tuple[float, float, float]:
    """SUMO front-bumper position and navigational degrees -> centre and ENU yaw [rad]."""
    yaw = math.radians(90.0 - angle_deg)
    yaw = (yaw + math.pi) % (2 * math.pi) - math.pi
    return fx - 0.5 * length * math.cos(yaw), fy - 0.5 * length * math.sin(yaw), yaw


def centre_to_front(cx: float, cy: float, yaw: float, length: float) -> tuple[float, float, float]:
    """Centre and ENU yaw [rad] -> SUMO front-bumper position and navigational degrees."""
    return cx + 0.5 * length * math.cos(yaw), cy + 0.5 * length * math.sin(yaw), (90.0 - math.degrees(yaw)) % 360.0


def read_net(net_path: str | Path) -> SumoNet:
    """The network (sumolib, internal lanes included); ScenarioError if it cannot be read."""
    import sumolib
    try:
        return sumolib.net.readNet(str(net_path), withInternal=True)
    except Exception as exc:  # noqa: BLE001 - sumolib raises many kinds
        raise ScenarioError(f"net file {net_path} cannot be read: {exc}") from None


#: default half width [m] of the planning corridor around the ego's route lanes
DEFAULT_CORRIDOR_MARGIN_M = 30.0
#: a stopped vehicle is an obstacle when at least this share of its footprint is on the drivable area [-].
#: SUMO puts parking="true" stops and roadside parkingArea spaces wholly beside the lane (share 0,
#: checked with libsumo 1.28); a car standing 0.8 m of its 1.8 m into a lane (share 0.44) is an
#: obstacle any driver must avoid, so only vehicles all but a sliver off the road are ignored.
ON_ROAD_SHARE = 0.1
_FOOTPRINT_SAMPLES = (16, 8)  # sample points along x across the footprint for the on-road share


def _passenger_lanes(edges: Iterable[SumoEdge]) -> list[SumoLane]:
    """The lanes of ``edges`` that allow passenger cars."""
    return [ln for e in edges for ln in e.getLanes() if ln.allows("passenger")]


def _junction_polygon(node: SumoNode, walking: dict[str, list[BaseGeometry]]) -> BaseGeometry | None:
    """A junction's shape less its walking areas (pedestrian corners), or None without a shape."""
    pts = node.getShape() or []
    if len(pts) < 3:
        return None
    poly = shapely.make_valid(ShapelyPolygon([p[:2] for p in pts]))
    corners = [w for w in walking.get(node.getID(), ()) if not w.is_empty]
    return poly.difference(shapely.union_all(corners)) if corners else poly


def _network_pieces(net: SumoNet, edges: Iterable[SumoEdge], nodes: Collection[SumoNode]) -> list[BaseGeometry]:
    """Lane polygons of the passenger lanes of ``edges``, of the internal lanes of ``nodes`` and the
    junction shapes of ``nodes`` (less walking areas)."""
    node_ids = {n.getID() for n in nodes}
    walking: dict[str, list[BaseGeometry]] = {}
    internal = []
    for e in net.getEdges(withInternal=True):
        f = e.getFunction()
        if f not in ("internal", "walkingarea") or e.getFromNode().getID() not in node_ids:
            continue
        if f == "internal":
            internal.append(e)
        else:
            for ln in e.getLanes():
                shape = ln.getShape()
                if len(shape) >= 3:
                    walking.setdefault(e.getFromNode().getID(), []).append(
                        shapely.make_valid(ShapelyPolygon([p[:2] for p in shape])))
    pieces = [lane_polygon(ln.getShape(), ln.getWidth()) for ln in _passenger_lanes(list(edges) + internal)]
    pieces += [p for p in (_junction_polygon(n, walking) for n in nodes) if p is not None]
    return [p for p in pieces if not p.is_empty]


def _route_edge_objects(net: SumoNet, net_path: str | Path, route_edges: Iterable[str]) -> list[SumoEdge]:
    """The net's edges of the route ``route_edges`` (ids; internal ones skipped); ScenarioError if one is
    not in the net or none is left."""
    out = []
    for eid in route_edges:
        if eid.startswith(":"):
            continue
        if not net.hasEdge(eid):
            raise ScenarioError(f"route edge {eid!r} is not in net file {net_path}")
        out.append(net.getEdge(eid))
    if not out:
        raise ScenarioError(f"the route has no edge of net file {net_path}")
    return out


def route_corridor(net: SumoNet, edges: Iterable[str | SumoEdge], margin_m: float = DEFAULT_CORRIDOR_MARGIN_M) -> BaseGeometry:
    """The lane centrelines of the route ``edges`` (ids or sumolib edges) and of the internal lanes that
    join consecutive edges, buffered by ``margin_m`` [m]: the region a planner of this route needs."""
    if margin_m <= 0:
        raise ScenarioError(f"corridor margin must be > 0 m, got {margin_m}")
    es = [net.getEdge(e) if isinstance(e, str) else e for e in edges]
    lines = [ln.getShape() for e in es for ln in e.getLanes()]
    for a, b in zip(es, es[1:]):
        for c in a.getOutgoing().get(b, []):
            via = c.getViaLaneID()
            try:
                if via:
                    lines.append(net.getLane(via).getShape())
            except (KeyError, ValueError):  # a net read without internal lanes
                pass
    geoms = [shapely.LineString([p[:2] for p in s]) if len(s) > 1 else shapely.Point(s[0][:2]) for s in lines if s]
    return shapely.union_all(geoms).buffer(margin_m, quad_segs=8)


def drivable_area(net_path: str | Path, net: SumoNet | None = None, route_edges: Iterable[str] | None = None,
                  margin_m: float = DEFAULT_CORRIDOR_MARGIN_M,
                  closing_m: float = DEFAULT_CLOSING_M, every_edge: bool = False) -> DrivableArea:
    """The road a passenger car may use, closed where SUMO means it closed.

    The union of the lanes that allow passenger cars, their internal lanes and the shapes
    of the junctions they touch (less the junctions' walking areas), closed by a disc of
    ``closing_m`` [m] so the slivers SUMO's 0.01 m rounding leaves between adjacent lanes
    vanish. ``net`` is the file's network when the caller has already read it
    (:func:`read_net`). With ``route_edges`` (the ego's route, edge ids) only the route's
    edges, the edges sharing a junction with them, their internal lanes and junctions are
    used, clipped to :func:`route_corridor` of ``margin_m``: memory in proportion to the
    route's length, not the network's size. ``every_edge``: every edge that reaches the corridor
    is used, not only the route's neighbours (a detour along a parallel street).
    """
    if net is None:
        net = read_net(net_path)
    if route_edges is None:
        edges = [e for e in net.getEdges(withInternal=False) if _passenger_lanes([e])]
        corridor = None
    else:
        route = _route_edge_objects(net, net_path, route_edges)
        hubs = {n.getID(): n for e in route for n in (e.getFromNode(), e.getToNode())}
        by_id = {e.getID(): e for n in hubs.values() for e in (*n.getIncoming(), *n.getOutgoing())}
        by_id.update((e.getID(), e) for e in route)
        corridor = route_corridor(net, route, margin_m)
        if every_edge:
            lines = [shapely.LineString([p[:2] for p in e.getShape()]) for e in net.getEdges(withInternal=False)]
            by_id.update((e.getID(), e) for e, hit in zip(net.getEdges(withInternal=False),
                                                          shapely.intersects(corridor, lines)) if hit)
        edges = [e for e in by_id.values() if e.getFunction() == "" and _passenger_lanes([e])]
    nodes = {n.getID(): n for e in edges for n in (e.getFromNode(), e.getToNode())}
    pieces = _network_pieces(net, edges, nodes.values())
    if not pieces:
        raise ScenarioError(f"net file {net_path} has no lane a passenger car may use")
    area = DrivableArea(shapely.union_all(pieces)).close(closing_m)
    if corridor is not None:
        area = area.clip(corridor)
    return area


#: cell of the lane map SUMO runs plan with [m]: half the default route cell, so the route grid's
#: centres (0.5 m) each read the lane their centre lies on, and the Hybrid A* sees lane boundaries to 0.25 m
DEFAULT_LANE_CELL_M = 0.25


#: how far ahead [s at the lane's speed limit] a lane that does not lead on to the route's next edge is
#: marked before its junction (:data:`~sumo_acodwa.planning.lanes.ROUTE_END`): SUMO's LC2013 lane-change
#: model plans a strategic change ``LOOK_FORWARD`` = 10 s at its look-ahead speed before the lane's end
#: (``lcStrategic`` 1; twice that for a change to the left), 139 m at 50 km/h
STRATEGIC_LOOK_AHEAD_S = 10.0
#: how far [m] the ROUTE_END stretch reaches beside itself into the route's other lanes: a car up to 2 m
#: wide whose centre keeps out of it keeps its body (and the front bumper, by which SUMO puts it on a
#: lane) out of the lane that does not lead on, also where it turns towards the junction's exit
ROUTE_END_MARGIN_M = 1.0


def lane_map(net: SumoNet, route_edges: Iterable[str] | None, bbox: tuple[float, float, float, float] | GridSpec,
             cell_m: float = DEFAULT_LANE_CELL_M, area: DrivableArea | None = None,
             look_ahead_s: float = STRATEGIC_LOOK_AHEAD_S) -> LaneMap:
    """The lanes' travel directions over ``bbox`` (xmin, ymin, xmax, ymax) [m] at ``cell_m``, or over a
    given :class:`GridSpec`: every passenger lane of a normal edge of ``net`` (sumolib) that reaches the
    box, the lanes of ``route_edges`` (edge ids in route order; internal ones ignored) flagged as the
    route's; of those, a lane without a connection to the route's next edge
    (:func:`route_lane_ends`) is :data:`~sumo_acodwa.planning.lanes.ROUTE_END` over its last
    ``look_ahead_s`` x its speed limit (at most its length), the route's cells within
    :data:`ROUTE_END_MARGIN_M` beside that stretch too, and the map's ``unconnected`` names it.

    Internal lanes are not drawn: junctions are cells without a direction (no lane term there).
    The map is tiled (:meth:`LaneMap.from_lanes`); with ``area`` (the run's drivable area) only the
    tiles holding a cell centre of it are kept -- the planners read the lanes only where the car can
    be -- so a 2 km route's map costs its corridor, not its bounding box (nor every street in it).
    """
    spec = bbox if isinstance(bbox, GridSpec) else GridSpec.covering(*bbox, cell_m)
    keep = None if area is None else tiled_mask(area, spec)[0] != 0
    x0, y0 = spec.x0, spec.y0
    x1, y1 = x0 + spec.nx * spec.cell, y0 + spec.ny * spec.cell
    order = [e for e in (route_edges or ()) if not e.startswith(":")]
    route = set(order)
    ends = route_lane_ends(net, order)
    lanes: list[Lane] = []
    for e in net.getEdges(withInternal=False):
        if e.getFunction() != "":
            continue
        on = e.getID() in route
        for ln in e.getLanes():
            if not ln.allows("passenger"):
                continue
            pts = np.asarray(ln.getShape(), float)[:, :2]
            hw = 0.5 * float(ln.getWidth())
            lo, hi = pts.min(axis=0) - hw, pts.max(axis=0) + hw
            if hi[0] < x0 or hi[1] < y0 or lo[0] > x1 or lo[1] > y1 or len(pts) < 2:
                continue
            if on and ln.getID() in ends:
                lanes.append((pts, 2.0 * hw, on, look_ahead_s * float(ln.getSpeed())))
            else:
                lanes.append((pts, 2.0 * hw, on))
    return LaneMap.from_lanes(lanes, spec, keep, unconnected=ends, end_margin_m=ROUTE_END_MARGIN_M)


def route_centreline(net: SumoNet, route_edges: Sequence[str], start_lane: str = "") -> np.ndarray | None:
    """The centre line ``(N, 2)`` [m] of the lanes a SUMO vehicle on ``route_edges`` (edge ids in order;
    internal ones ignored) drives, in driving order: from ``start_lane`` (its lane now; else the first
    edge's lane that leads on), on each edge the lane the connection from the lane before leads to where
    that lane leads on to the route's next edge (else the one nearest it by index that does, the lane
    change SUMO's driver would make), and the junctions' internal lanes of each connection, a
    connection's chain of internal lanes followed to the next edge. None where no passenger lane of an
    edge leads on to the next (a cut network) or an edge is not in ``net`` (sumolib, read with its
    internal lanes: :func:`read_net`)."""
    order = [e for e in route_edges if not e.startswith(":")]
    if not order or not all(net.hasEdge(e) for e in order):
        return None
    pts: list[np.ndarray] = []
    prev: Any = None    # the lane the last connection led to
    for i, eid in enumerate(order):
        lanes = [ln for ln in net.getEdge(eid).getLanes() if ln.allows("passenger")]
        nxt = net.getEdge(order[i + 1]) if i + 1 < len(order) else None
        leads = [ln for ln in lanes if nxt is None or any(c.getToLane().getEdge() is nxt
                                                          and c.getToLane().allows("passenger")
                                                          for c in ln.getOutgoing())]
        if not leads:
            return None
        want = prev if prev is not None else next((ln for ln in lanes if ln.getID() == start_lane), None)
        if want is not None and want in leads:
            lane = want
        else:
            at = want.getIndex() if want is not None else leads[0].getIndex()
            lane = min(leads, key=lambda ln: abs(ln.getIndex() - at))
        shape = np.asarray(lane.getShape(), float)[:, :2]
        if want is not None and lane is not want and want in lanes and len(shape) > 1:
            # the change from the lane entered: from its start across to the lane's next point
            shape = np.vstack([np.asarray(want.getShape(), dtype=float)[:1, :2], shape[1:]])
        pts.append(shape)
        if nxt is None:
            break
        conns = [c for c in lane.getOutgoing() if c.getToLane().getEdge() is nxt and c.getToLane().allows("passenger")]
        conn = min(conns, key=lambda c: abs(c.getToLane().getIndex() - lane.getIndex()))
        via = conn.getViaLaneID()
        for _ in range(8):    # a connection's internal lanes (an internal junction splits one in two)
            if not via:
                break
            try:
                inner = net.getLane(via)
            except (KeyError, ValueError):    # a net read without internal lanes
                break
            pts.append(np.asarray(inner.getShape(), float)[:, :2])
            on = [c for c in inner.getOutgoing() if c.getToLane().getID().startswith(":")]
            via = on[0].getToLane().getID() if on else ""
        prev = conn.getToLane()
    path = np.vstack(pts)
    keep = np.ones(len(path), bool)
    keep[1:] = np.hypot(*np.diff(path, axis=0).T) > 1e-6    # the shapes' shared end points once
    return path[keep]


def route_lane_ends(net: SumoNet, route_edges: Sequence[str]) -> dict[str, str]:
    """The passenger lanes of the route's edges (``route_edges``: ids in order, no internal ones) that
    have no connection (sumolib ``lane.getOutgoing()``) to the route's next edge while another passenger
    lane of their edge has one: lane id -> that next edge. An edge none of whose lanes leads on (a cut
    network) marks none; the last edge has no next one."""
    out: dict[str, str] = {}
    for a, b in zip(route_edges, route_edges[1:]):
        if a == b or not (net.hasEdge(a) and net.hasEdge(b)):
            continue
        lanes = [ln for ln in net.getEdge(a).getLanes() if ln.allows("passenger")]
        leads = {ln.getID(): any(c.getToLane().getEdge().getID() == b and c.getToLane().allows("passenger")
                                 for c in ln.getOutgoing()) for ln in lanes}
        if any(leads.values()):
            out.update((lid, b) for lid, ok in leads.items() if not ok)
    return out


def on_road_share(area: DrivableArea, rect: Rect) -> float:
    """Share [-] of a rectangle's footprint on the drivable area (from a grid of sample points)."""
    nu, nv = _FOOTPRINT_SAMPLES
    u = (np.arange(nu) + 0.5) / nu - 0.5
    v = (np.arange(nv) + 0.5) / nv - 0.5
    gu, gv = (a.ravel() for a in np.meshgrid(u * rect.length, v * rect.width))
    c, s = math.cos(rect.yaw), math.sin(rect.yaw)
    pts = np.stack([rect.cx + c * gu - s * gv, rect.cy + s * gu + c * gv], -1)
    return float(area.contains(pts).mean())


#: the off-road parked vehicles a warning names (the rest are counted)
OFF_ROAD_NAMED = 5

#: how long [s] a moving vehicle's path along its lanes lasts at its speed (or its allowed speed, if
#: higher): the DWA's rollouts with their end poses held (``dwa.predict_time_s`` plus
#: ``dwa.moving_hold_s`` at the defaults), the safety check and the recovery's look-ahead, with room
#: to spare; beyond its end a vehicle goes on straight
PATH_AHEAD_S = 8.0
#: a path reaches at least this far [m] beyond the vehicle's front (a car standing at a light)
PATH_MIN_M = 30.0
#: a path starts this far [m] behind the vehicle's rear, so its centre lies on the path's first metres
PATH_BACK_M = 5.0
#: how long [s] a vehicle's acceleration is taken to hold, its speed then kept. 0: each vehicle keeps its
#: speed along its lanes. SUMO's drivers brake at their limit for the ego's body and pull away again a
#: moment later: a car pulling away behind the ego, its acceleration held, is predicted into the ego,
#: and one braking, held to a stop, is a car the ego plans to drive around into its path; both made the
#: ego stand aside for cars that were not coming (docs/results.md, section 7)
ACCEL_HOLD_S = 0.0
#: an automated vehicle that another scene of the simulation commanded to decelerate harder than this
#: [m/s^2] in its last step is predicted braking at that rate, held for :data:`PATH_AHEAD_S`, until it
#: stops. Its planner brakes like that while no window admits a trajectory; predicted at its speed it
#: seemed to clear a junction it was stopping in, and the agent that planned to pass behind it ran
#: into its side (benchmarks/fleet.py, 100 egos: auto_54 into auto_17)
COMMANDED_BRAKE_MPS2 = 1.0


class Commanded(NamedTuple):
    """What a scene commanded its vehicle in its last two steps: the simulation times [s] of the
    commands and the speeds [m/s, signed] (newest first), and the centre [m] of the newest."""

    t: float
    v: float
    t_prev: float
    v_prev: float
    x: float
    y: float


#: every scene's last commands (:class:`Commanded`), by connection (``id``) and vehicle: the automated
#: vehicles of a simulation, which SUMO's context subscriptions do not fully report.
#: - SUMO reports a vehicle that moveToXY moves backwards (a recovery backing up) at speed 0, so the
#:   cars behind it, reading SUMO, took it for standing while it backed into them
#:   (tests/test_fleet_queue.py); a scene reads a vehicle commanded to reverse from here.
#: - A vehicle moveToXY puts off every lane (lane "", a car turning wide in a junction, one pulled
#:   beside the road) is in no other vehicle's context subscription results: an agent backed into
#:   another standing 0.45 m behind it that way (tests/test_scene_offlane.py); a scene reads the
#:   commanded vehicles near it that its subscription leaves out by their own variables.
_COMMANDED: dict[int, dict[str, Commanded]] = {}


def _commanded_motion(cmd: Commanded | None, now: float, dt: float) -> tuple[float | None, float | None]:
    """Of a vehicle another scene of this simulation commands (its last :class:`Commanded`, or None):
    the speed [m/s, < 0] when that scene commanded it backwards in the last step, and the deceleration
    [m/s^2, < 0] when its last command brakes harder than :data:`COMMANDED_BRAKE_MPS2`; each None
    otherwise, at SUMO's time ``now`` [s] with step ``dt`` [s]: ``(reversing, braking)``."""
    if cmd is None:
        return None, None
    t, v, t_prev, v_prev = cmd.t, cmd.v, cmd.t_prev, cmd.v_prev
    braking = None
    # its latest change of speed, whether its scene has commanded it in this step yet or not
    if 0.0 < t - t_prev <= dt + 1e-9 and 0.0 <= now - t <= dt + 1e-9:
        a = (v - v_prev) / (t - t_prev)
        if a < -COMMANDED_BRAKE_MPS2 and v_prev > 0.0:
            braking = a
    if not 0.0 < now - t <= dt + 1e-9:      # its scene has commanded it already in this step
        t, v = t_prev, v_prev
    reversing = v if v < 0.0 and 0.0 < now - t <= dt + 1e-9 else None
    return reversing, braking


@on_close
def forget_commands(conn: Connection) -> None:
    """Drop the scenes' last commands on ``conn`` (:data:`_COMMANDED`): its simulation has closed. They are kept
    by connection, and libsumo is one module for every simulation a process runs, so a command of the last
    simulation read at the same time in the next one (a move at t = 0.1 s there) was taken for a move pending
    there, or for a vehicle another scene commands. :meth:`Backend.close <sumo_acodwa.sim.backend.Backend.close>`
    calls it; a script that closes libsumo itself and starts another simulation in the process calls it too."""
    _COMMANDED.pop(id(conn), None)


def moves_pending(conn: Connection, vid: str | None = None) -> bool:
    """Whether a scene on ``conn`` has moved a vehicle (``vid``, or any) by ``moveToXY`` since SUMO's
    last step: the move waits for the next one. libsumo keeps a move still pending when the
    simulation is closed and applies it at the first step of the next simulation the process
    starts, to the vehicle of that id there (SUMO 1.28: that vehicle vanished from the network, the
    first of a flow queued behind a fleet run ended by ``--end``); step once before closing."""
    mine = _COMMANDED.get(id(conn))
    if not mine:
        return False
    try:
        now = float(conn.simulation.getTime())
    except Exception:  # noqa: BLE001 - no simulation running: nothing waits for a step
        return False
    if vid is not None:
        got = mine.get(vid)
        return got is not None and got.t == now
    return any(c.t == now for c in mine.values())


class StepReads:
    """What the agents on one connection read of SUMO in one simulation step, read once for all of them:
    the vehicles on a lane or an edge (``getLastStepVehicleIDs``), as a tuple in SUMO's order.

    Every reader calls :meth:`sync` at the start of its step: the reads are kept while SUMO's time and
    its number of vehicles stay the same (nothing an agent writes between two simulation steps, a
    ``moveToXY`` or ``setSpeed``, changes them before the next step; a vehicle removed within the step,
    by its agent at the goal or by the user's script, leaves SUMO's lanes at once and the count with
    it), and dropped when either has changed."""

    def __init__(self, conn: Connection) -> None:
        self.c = conn
        self.key: tuple[float, int] | None = None
        self._lanes: dict[str, tuple[str, ...]] = {}
        self._edges: dict[str, tuple[str, ...]] = {}

    def sync(self) -> None:
        """Keep the reads while SUMO's time and number of vehicles are the ones they were made at, else
        drop them."""
        key = (float(self.c.simulation.getTime()), int(self.c.vehicle.getIDCount()))
        if key != self.key:
            self.clear()
            self.key = key

    def clear(self) -> None:
        """Drop every read (the next :meth:`sync` reads afresh whatever the time)."""
        self.key = None
        self._lanes.clear()
        self._edges.clear()

    def lane_ids(self, lane: str) -> tuple[str, ...]:
        """``lane.getLastStepVehicleIDs(lane)``."""
        got = self._lanes.get(lane)
        if got is None:
            got = self._lanes[lane] = tuple(self.c.lane.getLastStepVehicleIDs(lane))
        return got

    def edge_ids(self, edge: str) -> tuple[str, ...]:
        """``edge.getLastStepVehicleIDs(edge)``."""
        got = self._edges.get(edge)
        if got is None:
            got = self._edges[edge] = tuple(self.c.edge.getLastStepVehicleIDs(edge))
        return got


class StepVehicles:
    """The context variables (:data:`CONTEXT_VARS`) of every vehicle the scenes of a fleet see, read from
    SUMO once a simulation step for all of them (:class:`~sumo_acodwa.sim.fleet.Fleet`,
    :meth:`Scene.share_vehicles`).

    A scene's own context subscription gives SUMO's vehicles in range (:attr:`Scene.context_radius_m`) with
    their variables: SUMO evaluates each variable of each vehicle for each ego at every step, and the
    results are converted for each ego again (at 100 egos about 100 vehicles each: 55 ms of SUMO's step and
    36 ms of reading a step in ``benchmarks/fleet.py``'s scenario). A scene that shares this subscribes the
    ids alone (the same vehicles in SUMO's order, its set of ids in range: 13 ms and 5 ms a step there) and
    takes each vehicle's variables from here: one context subscription of a junction whose range holds every
    scene's (a vertex ``v`` of the junction's shape, the range ``max |v - e| + r`` over the egos' positions
    ``e`` and ranges ``r``: a vehicle within ``r`` of an ego is within that of the vertex, so of the shape;
    SUMO gathers the vehicles of both the same way), evaluated by SUMO at the same point of its step, read once
    a step. Its range only grows (by :data:`RANGE_GROWTH` when it must), each time re-subscribed at the
    fleet's step's start (:meth:`sync`), before any agent acts in it: the values are the step's end's still.
    A vehicle in a scene's ids that the junction's results miss is read by its own variables. Vehicles are
    not subscribed one by one: SUMO 1.28 fails the next step after ``vehicle.remove`` of a vehicle that has
    a subscription of its own."""

    def __init__(self, conn: Connection, error: type[BaseException] | tuple[type[BaseException], ...]) -> None:
        self.c = conn
        self.error = error
        self._time: float | None = None
        self._vars: Mapping[str, dict[int, Any]] = {}
        self._anchor: tuple[str, float, float] | None = None    # the junction and its shape's first vertex
        self.range_m = 0.0     # the junction's context range now [m] (0: none)
        self.read_alone = 0    # vehicles read by their own variables, the junction's results missing them (tests)

    def _anchor_of(self) -> tuple[str, float, float] | None:
        if self._anchor is None:
            for jid in self.c.junction.getIDList():
                shape = self.c.junction.getShape(jid)
                if not jid.startswith(":") and shape:
                    self._anchor = (jid, float(shape[0][0]), float(shape[0][1]))
                    break
        return self._anchor

    def sync(self, scenes: Sequence[Scene] = ()) -> None:
        """At a new simulation step: the junction's results; with ``scenes`` (those that share this, at the
        fleet's step's start): its range grown where one of their ranges leaves it, and their context
        results read."""
        now = float(self.c.simulation.getTime())
        anchor = self._anchor_of() if scenes else self._anchor
        if anchor is not None and scenes:
            jid, vx, vy = anchor
            need = 0.0
            for sc in scenes:
                with contextlib.suppress(*_errors(self.error)):
                    fx, fy = self.c.vehicle.getPosition(sc.ego_id)
                    need = max(need, math.hypot(fx - vx, fy - vy) + sc.context_radius_m + RANGE_SLACK_M)
            if need > self.range_m:
                if self.range_m > 0.0:
                    self.c.junction.unsubscribeContext(jid, CMD_GET_VEHICLE_VARIABLE, self.range_m)
                self.range_m = RANGE_GROWTH * need
                self.c.junction.subscribeContext(jid, CMD_GET_VEHICLE_VARIABLE, self.range_m, CONTEXT_VARS)
                self._time = None      # its results now (the same step's values)
        if now != self._time:
            self._time = now
            self._vars = (self.c.junction.getContextSubscriptionResults(anchor[0]) or {}) \
                if anchor is not None and self.range_m > 0.0 else {}
        for sc in scenes:
            with contextlib.suppress(*_errors(self.error)):
                sc.context()

    def of(self, ids: Iterable[str]) -> dict[str, dict[int, Any]]:
        """The variables of the vehicles ``ids`` (a scene's ids in range), in their order; one the
        junction's results miss read by its own variables, one SUMO no longer knows left out."""
        self.sync()
        out: dict[str, dict[int, Any]] = {}
        got, get = self._vars, self.c.vehicle
        for vid in ids:
            var = got.get(vid)
            if var is None:
                try:
                    var = context_vars(get, vid)
                except self.error:
                    continue
                self.read_alone += 1
            out[vid] = var
        return out

    def close(self) -> None:
        """End the junction's subscription (SUMO no longer gathers its vehicles)."""
        if self._anchor is not None and self.range_m > 0.0:
            with contextlib.suppress(*_errors(self.error)):
                self.c.junction.unsubscribeContext(self._anchor[0], CMD_GET_VEHICLE_VARIABLE, self.range_m)
        self.range_m, self._time, self._vars = 0.0, None, {}


#: the junction's range [m] is grown to this times what the scenes need when it must grow (re-subscribing
#: makes SUMO gather and evaluate its vehicles once more)
RANGE_GROWTH = 1.25
#: and that holds this much [m] on top of each scene's range (SUMO's boxes of lanes are single precision)
RANGE_SLACK_M = 10.0


def _errors(error: type[BaseException] | tuple[type[BaseException], ...]) -> tuple[type[BaseException], ...]:
    return error if isinstance(error, tuple) else (error,)


def context_vars(vehicle: Any, vid: str, position: tuple[float, float] | None = None) -> dict[int, Any]:
    """Vehicle ``vid``'s :data:`CONTEXT_VARS` read one by one from the vehicle domain ``vehicle``
    (``position``: its position, read already), keyed as a context subscription's results are."""
    return {VAR_POSITION: vehicle.getPosition(vid) if position is None else position,
            VAR_ANGLE: vehicle.getAngle(vid), VAR_SPEED: vehicle.getSpeed(vid), VAR_LENGTH: vehicle.getLength(vid),
            VAR_WIDTH: vehicle.getWidth(vid), VAR_LANE_ID: vehicle.getLaneID(vid),
            VAR_LANEPOSITION: vehicle.getLanePosition(vid), VAR_ACCELERATION: vehicle.getAcceleration(vid),
            VAR_ALLOWED_SPEED: vehicle.getAllowedSpeed(vid)}


class LanePaths:
    """Moving vehicles' paths ahead along their lanes, ENU polylines [m], read from SUMO.

    A vehicle's path is its lane's shape from :data:`PATH_BACK_M` behind its rear on, then the
    lanes of ``vehicle.getNextLinks`` (its best lanes' continuation along its route: each link's
    internal lane, then the lane it leads to). Lane shapes are cached by lane id, a vehicle's
    joined lanes by (vehicle, lane): SUMO is asked again only when a vehicle enters another lane.
    Lane positions are SUMO's (along the lane's length) and scaled to the shape's own length.

    The scenes of one simulation share one (:class:`~sumo_acodwa.sim.agent.SharedWorld`): within a
    simulation step (:meth:`sync`: SUMO's time and number of vehicles) a vehicle's path at its
    lane, position and reach is made once for all of them, and a vehicle's joined lanes are dropped
    at the next step when no scene listed it among its vehicles (:meth:`forget`) in this one.
    """

    def __init__(self, conn: Connection, error: type[BaseException] | tuple[type[BaseException], ...]) -> None:
        self.c = conn
        self.error = error
        self._shapes: dict[str, tuple[np.ndarray, float]] = {}
        self._joined: dict[str, tuple[str, np.ndarray, np.ndarray, float, bool]] = {}
        self._key: tuple[float, int] | None = None
        self._memo: dict[tuple[str, str, float, float, float], np.ndarray | None] = {}
        self._keep: set[str] | None = None     # the vehicles the scenes listed in this step (None: none yet)

    def sync(self) -> tuple[float, int]:
        """At a new simulation step (SUMO's time or number of vehicles changed): drop the last step's
        paths, and the joined lanes of the vehicles no scene listed in it (:meth:`forget`; all of them
        when the time went back: another simulation on this connection, whose ids may be reused).
        The step's key (SUMO's time, its number of vehicles)."""
        key = (float(self.c.simulation.getTime()), int(self.c.vehicle.getIDCount()))
        if key == self._key:
            return key
        rewound = self._key is not None and key[0] < self._key[0]   # another simulation on this connection
        self._key = key
        self._memo.clear()
        if rewound:
            self._joined.clear()
        elif self._keep is not None:
            for vid in [v for v in self._joined if v not in self._keep]:
                del self._joined[vid]
        self._keep = None
        return key

    def _shape(self, lane: str) -> tuple[np.ndarray, float]:
        """A lane's shape ``(N, 2)`` and the scale [-] from SUMO's lane positions to its shape's length."""
        got = self._shapes.get(lane)
        if got is None:
            pts = np.asarray(self.c.lane.getShape(lane), float).reshape(-1, 2)
            geo = float(np.sum(np.hypot(*np.diff(pts, axis=0).T))) if len(pts) > 1 else 0.0
            length = float(self.c.lane.getLength(lane))
            got = self._shapes[lane] = (pts, geo / length if length > 1e-9 else 1.0)
        return got

    def _join(self, vid: str, lane: str, reach_m: float) -> tuple[np.ndarray, np.ndarray, float]:
        """The vehicle's lane and the lanes after it, joined: points ``(N, 2)``, arc lengths ``(N,)``
        from the lane's start [m] and the lane's scale; at least ``reach_m`` [m] of them where the
        route goes on that far."""
        got = self._joined.get(vid)
        if got is not None and got[0] == lane and (got[2][-1] >= reach_m or got[4]):
            return got[1], got[2], got[3]
        pts, scale = self._shape(lane)
        parts = [pts]
        total = float(np.sum(np.hypot(*np.diff(pts, axis=0).T))) if len(pts) > 1 else 0.0
        complete = True     # every lane to the end of the continuation joined
        for link in self._links(vid, lane):
            if total >= reach_m:
                complete = False
                break
            for nxt in link:
                if nxt:
                    p, _ = self._shape(nxt)
                    parts.append(p)
                    total += float(np.sum(np.hypot(*np.diff(np.vstack([parts[-2][-1:], p]), axis=0).T)))
        joined = np.vstack(parts)
        keep = np.r_[True, np.hypot(*np.diff(joined, axis=0).T) > 1e-6]
        joined = joined[keep]
        s = np.r_[0.0, np.cumsum(np.hypot(*np.diff(joined, axis=0).T))]
        self._joined[vid] = (lane, joined, s, scale, complete)
        return joined, s, scale

    def _links(self, vid: str, lane: str) -> Iterator[tuple[str, str]]:
        """(internal lane, lane after it) of each junction the vehicle on ``lane`` will cross, in turn:
        on a normal lane ``vehicle.getNextLinks``; inside a junction (where SUMO lists none) the
        internal lane's own links, then along the vehicle's route the first link of each lane to the
        route's next edge."""
        if not lane.startswith(":"):
            for link in self.c.vehicle.getNextLinks(vid):
                yield str(link[4]), str(link[0])
            return
        cur = lane
        while cur.startswith(":"):          # an internal lane leads on to another (internal junctions) or out
            links = self.c.lane.getLinks(cur)
            if not links:
                return
            via, cur = str(links[0][4]), str(links[0][0])
            yield via, cur
        route = list(self.c.vehicle.getRoute(vid))
        edge = self.c.lane.getEdgeID(cur)
        k = max(int(self.c.vehicle.getRouteIndex(vid)), 0)
        if edge not in route[k:]:
            return
        for nxt_edge in route[route.index(edge, k) + 1:]:
            to = [ln for ln in self.c.lane.getLinks(cur) if self.c.lane.getEdgeID(ln[0]) == nxt_edge]
            if not to:
                return
            via, cur = str(to[0][4]), str(to[0][0])
            yield via, cur

    def path(self, vid: str, lane: str, lane_pos_m: float, length_m: float, ahead_m: float) -> np.ndarray | None:
        """The path ``(N, 2)`` of vehicle ``vid`` whose front is at ``lane_pos_m`` on ``lane``: from
        :data:`PATH_BACK_M` behind its rear to ``ahead_m`` [m] beyond its front (or the route's end);
        None off the lanes."""
        if not lane:
            return None
        key = (vid, lane, lane_pos_m, length_m, ahead_m)
        if key in self._memo:
            return self._memo[key]
        out = self._memo[key] = self._path(vid, lane, lane_pos_m, length_m, ahead_m)
        return out

    def _path(self, vid: str, lane: str, lane_pos_m: float, length_m: float, ahead_m: float) -> np.ndarray | None:
        try:
            pts, s, scale = self._join(vid, lane, self._shape(lane)[1] * lane_pos_m + ahead_m)
        except self.error:
            return None
        if len(pts) < 2:
            return None
        front = scale * lane_pos_m
        q0 = min(max(front - length_m - PATH_BACK_M, 0.0), float(s[-1]))
        q1 = min(front + ahead_m, float(s[-1]))
        inner = (s > q0) & (s < q1)
        q = np.concatenate([[q0], s[inner], [q1]])
        out = np.stack([np.interp(q, s, pts[:, 0]), np.interp(q, s, pts[:, 1])], -1)
        out.flags.writeable = False    # shared by the scenes of this step
        return out

    def forget(self, keep: set[str]) -> None:
        """Keep the joined lanes of the vehicles in ``keep`` beyond this step (those no scene lists
        are dropped at the next :meth:`sync`)."""
        self._keep = set(keep) if self._keep is None else self._keep | keep


class Scene:
    """Reads the world around the ego from SUMO and writes the ego's commands back."""

    def __init__(self, backend: Backend, ego_id: str, area: DrivableArea, context_radius_m: float,
                 fixed: list | None = None, paths: LanePaths | None = None, rows: VehicleRows | None = None) -> None:
        """``fixed``: the POIs and polygons as another scene of this simulation has read them
        (:attr:`fixed`); read from SUMO when None. ``paths``: the vehicles' paths the scenes of this
        simulation share (:class:`LanePaths`); ``rows``: their moving vehicles' rows
        (:class:`~sumo_acodwa.sim.rows.VehicleRows`, made once a step for the scenes that read them
        alike); each a scene's own when None."""
        self.b = backend
        self.c = backend.conn
        self.ego_id = ego_id
        self.area = area
        self.context_radius_m = context_radius_m
        self.length = float(self.c.vehicle.getLength(ego_id))
        self.width = float(self.c.vehicle.getWidth(ego_id))
        self.static_vehicles: dict[str, Rect] = {}
        self.off_road_stopped: set[str] = set()  # stopped vehicles beside the road: not obstacles
        self.static_version = 0
        #: the vehicles other egos of this planner drive (a fleet's agents; the snapshot's ``peers``)
        self.peers: AbstractSet[str] = frozenset()
        #: the ways they publish (:meth:`~sumo_acodwa.sim.agent.EgoAgent._publish`): each is predicted along its own
        self.peer_ways: Mapping[str, np.ndarray] = {}
        #: the agents that yield at a junction this step, by id (a fleet's ``Crossings.lines``,
        #: sim/fleet_junction.py): this scene's own yield line joins its snapshot's virtual obstacles,
        #: another agent's is predicted braking to a stop at its line
        self.yields: Mapping[str, Any] = {}
        #: the peers each agent passes at its next junction on links the network lets both use at once
        #: (``Crossings.passing``; the snapshot's ``passing``)
        self.passing: Mapping[str, AbstractSet[str]] = {}
        self._static_cache: ShapeSet | None = None
        self.lanes: LaneMap | None = None   # the run's lane map, passed into every snapshot
        #: the centre line of the ego's SUMO route (:func:`route_centreline`), passed into every snapshot
        self.route_path: np.ndarray | None = None
        self.fixed = self._read_pois_polygons() if fixed is None else fixed
        for vid in self.c.vehicle.getIDList():
            if vid != ego_id and self.c.vehicle.getStopState(vid) & 1:
                self._add_stopped(vid)
        self._reported_off_road: set[str] = set()
        self._report_off_road()
        self.paths = paths if paths is not None else LanePaths(self.c, self.b.error)
        self.rows = rows if rows is not None else VehicleRows()
        # the commands of an earlier simulation on this connection (later than now: SUMO's time went
        # back), this ego's own among them, would be read as this one's vehicles' (same ids)
        now = float(self.c.simulation.getTime())
        mine = _COMMANDED.get(id(self.c), {})
        for vid in [v for v, cmd in mine.items() if v == ego_id or cmd.t > now]:
            del mine[vid]
        self._context: tuple[float, Mapping[str, dict[int, Any]]] | None = None   # (SUMO's time, results)
        #: the fleet's vehicle variables of the step this scene reads (:meth:`share_vehicles`), or None: its own
        self.vehicles: StepVehicles | None = None
        self.c.vehicle.subscribeContext(ego_id, CMD_GET_VEHICLE_VARIABLE, context_radius_m, CONTEXT_VARS)
        self.c.vehicle.setSpeedMode(ego_id, SPEED_MODE_NO_CHECKS)
        self.c.vehicle.setLaneChangeMode(ego_id, LANE_CHANGE_MODE_NONE)

    # -- reading -------------------------------------------------------------
    def _read_pois_polygons(self) -> list:
        shapes: list = []
        for pid in self.c.poi.getIDList():
            x, y = self.c.poi.getPosition(pid)
            r = 0.5 * float(self.c.poi.getWidth(pid))
            if r <= 0:
                raw = self.c.poi.getParameter(pid, "radius")
                r = float(raw) if raw else DEFAULT_POI_RADIUS_M
            shapes.append(Disc(x, y, r, id=pid, kind="poi"))
        for pid in self.c.polygon.getIDList():
            if pid.startswith(DRAWN_PREFIX):   # the planner's own drawing (sim/view.py)
                continue
            pts = tuple((float(x), float(y)) for x, y in self.c.polygon.getShape(pid))
            shapes.append(Polygon(pts, filled=bool(self.c.polygon.getFilled(pid)), id=pid, kind="polygon"))
        return shapes

    def _vehicle_rect(self, vid: str, vx: float = 0.0, vy: float = 0.0) -> Rect:
        fx, fy = self.c.vehicle.getPosition(vid)
        L = float(self.c.vehicle.getLength(vid))
        cx, cy, yaw = front_to_centre(fx, fy, self.c.vehicle.getAngle(vid), L)
        return Rect(cx, cy, yaw, L, float(self.c.vehicle.getWidth(vid)), vx, vy, id=vid, kind="vehicle")

    def _add_stopped(self, vid: str) -> bool:
        """Record a vehicle that has stopped; True when it is an obstacle (mostly on the drivable area)."""
        rect = self._vehicle_rect(vid)
        if on_road_share(self.area, rect) < ON_ROAD_SHARE:
            self.off_road_stopped.add(vid)
            return self.static_vehicles.pop(vid, None) is not None   # it was one until now
        self.off_road_stopped.discard(vid)
        self.static_vehicles[vid] = rect
        return True

    def _report_off_road(self) -> None:
        """One warning naming the stopped vehicles found off the drivable area since the last one (at
        the start, and when cars reach their parking spaces later, e.g. a step after the ego entered)."""
        new = sorted(self.off_road_stopped - self._reported_off_road)
        if not new:
            return
        self._reported_off_road.update(new)
        more = "" if not self._reported_off_road - set(new) else " more"
        names = ", ".join(new[:OFF_ROAD_NAMED]) + (f" and {len(new) - OFF_ROAD_NAMED} more"
                                                   if len(new) > OFF_ROAD_NAMED else "")
        log.warning("%d%s parked/stopped vehicle(s) stand off the drivable area (less than %.0f%% of the footprint "
                    "on a passenger lane or junction) and are ignored as obstacles: %s (a roadsideCapacity "
                    "parkingArea or a parking=\"true\" stop puts cars beside the lanes; docs/own-scenario.md)",
                    len(new), more, 100 * ON_ROAD_SHARE, names)

    def set_area(self, area: DrivableArea) -> None:
        """Plan on ``area`` from now on: the stopped vehicles are judged on it again (one the old area
        left off-road may stand on the new one)."""
        self.area = area
        for vid in list(self.off_road_stopped):
            self._add_stopped(vid)
        self.static_version += 1
        self._static_cache = None

    def update_static(self) -> bool:
        """Apply SUMO's stop and arrival events of the last step to the static vehicles; whether
        they changed the static world."""
        sim = self.c.simulation
        changed = False
        for vid in sim.getStopStartingVehiclesIDList():
            if vid != self.ego_id:
                changed |= self._add_stopped(vid)
        gone = set(sim.getStopEndingVehiclesIDList()) | set(sim.getArrivedIDList())
        for vid in gone:
            self.off_road_stopped.discard(vid)
            if self.static_vehicles.pop(vid, None) is not None:
                changed = True
        self._report_off_road()
        if changed:
            self.static_version += 1
            self._static_cache = None
        return changed

    def static(self) -> ShapeSet:
        if self._static_cache is None:
            self._static_cache = ShapeSet.from_shapes(list(self.static_vehicles.values()) + self.fixed)
        return self._static_cache

    def context(self) -> Mapping[str, dict[int, Any]]:
        """The ego's context subscription results (the vehicles within ``run.context_radius_m``, their
        :data:`CONTEXT_VARS`), read from SUMO once a simulation step for every reader of this scene (the
        moving vehicles, the watch): SUMO makes them at its step, so they stay the same until the next
        (at 100 egos each read converts about 100 vehicles' variables). Not to be changed by the reader."""
        now = float(self.c.simulation.getTime())
        if self._context is None or self._context[0] != now:
            res = self.c.vehicle.getContextSubscriptionResults(self.ego_id) or {}
            self._context = (now, res if self.vehicles is None else self.vehicles.of(res))
        return self._context[1]

    def share_vehicles(self, vehicles: StepVehicles) -> None:
        """Read the context's variables from ``vehicles`` (the fleet's, :class:`StepVehicles`) from now on:
        the context subscription asks SUMO for the ids in range alone (the same vehicles in the same order,
        their variables the shared subscriptions' values of the same step)."""
        if self.vehicles is vehicles:
            return
        cmd, r = CMD_GET_VEHICLE_VARIABLE, self.context_radius_m
        self.c.vehicle.unsubscribeContext(self.ego_id, cmd, r)   # (a new one of the same range adds its variables)
        self.c.vehicle.subscribeContext(self.ego_id, cmd, r, [TRACI_ID_LIST])
        self.vehicles, self._context = vehicles, None

    def moving(self) -> ShapeSet:
        """Vehicles near the ego that are not stopped, with their velocities and paths ahead.

        A vehicle's row (:class:`~sumo_acodwa.sim.rows.RowInput`) is made from SUMO's values of the step
        and three things other scenes of the simulation change within it: its last command
        (:data:`_COMMANDED`: backing, braking), the way it published (:attr:`peer_ways`) and its yield
        (:attr:`yields`). The fleet's :class:`~sumo_acodwa.sim.rows.VehicleRows` keeps each vehicle's row of the
        step with those three (:meth:`~sumo_acodwa.sim.rows.VehicleRows.row_of`): a scene that finds them
        unchanged takes the row made by an earlier one instead of making it again from the context results
        (at 100 egos each ego sees about 100 vehicles, of which one or two have stepped since the last scene)."""
        res = dict(self.context())
        self.rows.sync(self.paths.sync())
        res.update(self._off_lanes(res))
        mine = _COMMANDED.get(id(self.c), {})
        ways, yields, skip = self.peer_ways, self.yields, self.static_vehicles
        now, dt = float(self.c.simulation.getTime()), float(self.c.simulation.getDeltaT())
        row_of, keep = self.rows.row_of, self.rows.keep
        rows: list[RowInput] = []
        for vid, var in res.items():
            if vid == self.ego_id or vid in skip or vid in self.off_road_stopped:
                continue
            cmd, own, held = mine.get(vid), ways.get(vid), yields.get(vid)
            d_held = None if held is None else held.d_m
            r = row_of(vid, cmd, own, d_held)
            if r is None:
                r = keep(vid, cmd, own, d_held, self._row(vid, var, cmd, own, d_held, now, dt))
            rows.append(r)
        self.paths.forget(set(res))
        return self.rows.shapes(rows)

    def _row(self, vid: str, var: Mapping[int, Any], cmd: Commanded | None, own: np.ndarray | None,
             d_held: float | None, now: float, dt: float) -> RowInput:
        """The row of vehicle ``vid`` from its context variables ``var``, its last command ``cmd`` (another
        scene's, or None), the way it published ``own`` (or None) and the distance to its yield line
        ``d_held`` [m] (or None), at SUMO's time ``now`` [s] with step ``dt`` [s]."""
        fx, fy = var[VAR_POSITION]
        L = float(var[VAR_LENGTH])
        cx, cy, yaw = front_to_centre(fx, fy, var[VAR_ANGLE], L)
        reversing, braking = _commanded_motion(cmd, now, dt)
        v = float(var[VAR_SPEED]) if reversing is None else reversing
        allowed = float(var[VAR_ALLOWED_SPEED])
        ahead = max(v, allowed) * PATH_AHEAD_S + PATH_MIN_M
        # a car backing up goes straight back, not along its lane; another ego along the way it published
        path = None if v < 0.0 else own if own is not None else \
            self.paths.path(vid, str(var[VAR_LANE_ID]), float(var[VAR_LANEPOSITION]), L, ahead)
        accel, hold = (braking, PATH_AHEAD_S) if braking is not None else \
            (float(var[VAR_ACCELERATION]), ACCEL_HOLD_S)
        if d_held is not None and v > 0.0:   # it yields at a junction: it brakes to a stop at its line
            stop = -v * v / (2.0 * max(d_held, 0.1))
            if hold != PATH_AHEAD_S or stop < accel:
                accel, hold = stop, PATH_AHEAD_S
        return RowInput(vid, cx, cy, yaw, L, float(var[VAR_WIDTH]), v, accel, hold, allowed, path)

    def _off_lanes(self, res: dict) -> dict[str, dict[int, Any]]:
        """The vehicles other scenes of this simulation command (:data:`_COMMANDED`) that are within
        ``run.context_radius_m`` of the ego but missing from its context results ``res`` (moveToXY put
        them off the lanes), with the context variables read one by one."""
        mine = _COMMANDED.get(id(self.c))
        if not mine or mine.keys() <= {self.ego_id}:
            return {}
        cx, cy, _ = self.ego_pose()
        reach = self.context_radius_m + 10.0     # the commanded centre is a step old: room for a step's travel
        out: dict[str, dict[int, Any]] = {}
        get = self.c.vehicle
        for vid, cmd in mine.items():
            if vid in res or vid == self.ego_id or math.hypot(cmd.x - cx, cmd.y - cy) > reach:
                continue
            try:
                fx, fy = get.getPosition(vid)
                if math.hypot(fx - cx, fy - cy) > self.context_radius_m + 0.5 * float(get.getLength(vid)):
                    continue
                out[vid] = context_vars(get, vid, (fx, fy))
            except self.b.error:       # it has left the simulation since its scene's last command
                continue
        return out

    def ego_pose(self) -> tuple[float, float, float]:
        """The ego's centre and ENU yaw as SUMO reports them."""
        try:
            fx, fy = self.c.vehicle.getPosition(self.ego_id)
            ang = self.c.vehicle.getAngle(self.ego_id)
        except self.b.error:
            raise EgoNotFoundError(f"the ego {self.ego_id!r} is no longer in the simulation") from None
        if fx < -1e9:  # SUMO's INVALID_DOUBLE: the ego dropped out of the network
            raise EgoNotFoundError(f"the ego {self.ego_id!r} dropped out of the network")
        return front_to_centre(fx, fy, ang, self.length)

    def snapshot(self, time_s: float, v: float, w: float, accel: float, goal: tuple[float, float],
                 dt: float, speed_limit_mps: float = math.inf, virtual: ShapeSet | None = None,
                 lanes: LaneMap | None = None) -> Snapshot:
        """The world now; ``speed_limit_mps`` and ``virtual`` pass the traffic rules' output through,
        ``lanes`` a lane map (default the scene's ``lanes``, :func:`lane_map`)."""
        x, y, yaw = self.ego_pose()
        ego = EgoState(x, y, yaw, v, w, accel, self.length, self.width)
        held = self.yields.get(self.ego_id)
        if held is not None:   # it yields at a junction (sim/fleet_junction.py): its line stands as a stop line
            line = ShapeSet.from_shapes([held.line])
            virtual = virtual.concat(line) if virtual is not None and virtual.n else line
        return Snapshot(time_s, ego, self.static(), self.moving(), self.area, goal, dt, self.static_version,
                        speed_limit_mps, virtual if virtual is not None else ShapeSet.empty(),
                        lanes if lanes is not None else self.lanes, self.peers, self.ego_id,
                        self.passing.get(self.ego_id, frozenset()), self.route_path)

    # -- writing -------------------------------------------------------------
    def place(self, x: float, y: float, yaw: float, v: float) -> None:
        """Put the ego at a centre pose with a speed (takes effect at the next step)."""
        fx, fy, ang = centre_to_front(x, y, yaw, self.length)
        mine = _COMMANDED.setdefault(id(self.c), {})
        last = mine.get(self.ego_id)
        mine[self.ego_id] = Commanded(float(self.c.simulation.getTime()), float(v),
                                      last.t if last else math.nan, last.v if last else 0.0, x, y)
        self.c.vehicle.setSpeed(self.ego_id, max(0.0, v))
        self.c.vehicle.moveToXY(self.ego_id, "", -1, fx, fy, ang, keepRoute=KEEP_ROUTE_EXACT_OFFROAD)

    def command(self, cmd: Command) -> None:
        self.place(cmd.x, cmd.y, cmd.yaw, cmd.v)

    def forget_command(self) -> None:
        """Drop the ego's last command (:data:`_COMMANDED`): its vehicle is removed, or its agent closed with no
        move pending. Kept, a script's next simulation in the same process read it at the same time there, for
        a vehicle of that id (:func:`forget_commands` drops all of a connection's when the backend closes it)."""
        mine = _COMMANDED.get(id(self.c))
        if mine is not None:
            mine.pop(self.ego_id, None)
            if not mine:
                del _COMMANDED[id(self.c)]

    def remove_ego(self) -> None:
        """Remove the ego from SUMO and its context subscription with it (SUMO fails the next
        step on a subscription of a vehicle it no longer knows)."""
        self.forget_command()
        errors = _errors(self.b.error)
        with contextlib.suppress(*errors):
            self.c.vehicle.unsubscribeContext(self.ego_id, CMD_GET_VEHICLE_VARIABLE, self.context_radius_m)
        with contextlib.suppress(*errors):
            self.c.vehicle.remove(self.ego_id)

    def sumo_collisions(self) -> list[str]:
        """Ids of the vehicles SUMO itself reports colliding with the ego in the last step."""
        out = []
        for col in self.c.simulation.getCollisions():
            if self.ego_id in (col.collider, col.victim):
                out.append(col.victim if col.collider == self.ego_id else col.collider)
        return out
