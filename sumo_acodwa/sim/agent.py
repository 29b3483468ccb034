"""One ego driven by the planner inside a loop the user owns: :class:`EgoAgent`.

::

    import libsumo
    from sumo_acodwa import EgoAgent

    libsumo.start(["sumo", "-c", "my.sumocfg"])
    agent = EgoAgent(libsumo, "ego", goal=(230.0, -7.0))
    while not agent.done:
        agent.step()              # read the surroundings, plan, moveToXY
        libsumo.simulationStep()  # the user steps SUMO
    print(agent.end_reason, agent.summary())

``conn`` is the ``libsumo`` module, the ``traci`` module or a labelled traci
connection (``traci.getConnection(label)``). Each :meth:`EgoAgent.step` does
what one iteration of ``run``'s loop does for one ego: the first call after
the vehicle has entered prepares the scene and places the ego on its start
pose; the next one plans the route; every later one records the step the
simulation just made (a ``steps.csv`` row when ``steps_csv`` is given, through
the writer ``run`` uses), ends the episode at the goal, on a contact by exact
geometry, when stuck or at ``end_time_s``, and otherwise writes the next
command back with ``moveToXY``. The agent keeps the ego's own speed, yaw rate
and acceleration.

At its end the agent cleans up: the context subscription is removed, the CSV
closed; at the goal the vehicle is removed (``run.at_goal = "remove"``) or
handed back to SUMO's driver (``"release"``); after a contact it stands still
where it is, and when stuck it leaves the network, is handed back to SUMO's driver
or stands still (``run.on_stuck`` "remove", "release" or "hold"). A vehicle that leaves (removed by the user's
script or by SUMO, teleported, or arrived) ends the agent with ``end_reason ==
"vehicle left"`` and says how in :attr:`EgoAgent.end_detail`;
call :meth:`EgoAgent.step` (or :meth:`EgoAgent.close`) after removing a
vehicle yourself, before the next ``simulationStep()``: SUMO fails a step
that has a subscription on a vehicle it no longer knows.

Several agents on one connection share one reading of the static world
(:class:`SharedWorld`: the network, POIs and polygons, drivable areas, and for
egos on one route the lane map and the costmap's road-edge field), the
footprint hold's lane index, and once per simulation step the vehicles on the
lanes and edges the rules and the footprint hold look at
(:class:`~sumo_acodwa.sim.scene.StepReads`); each sees the other egos as
moving vehicles through its context subscription.
:class:`~sumo_acodwa.sim.fleet.Fleet` makes and ends the agents of every
automated vehicle as it departs and leaves.
"""

from __future__ import annotations

import logging
import math
import sys
import time
from collections.abc import Callable, Container, Mapping, Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from sumo_acodwa.config import Config, VehicleConfig
from sumo_acodwa.drivable import DrivableArea, planning_bbox
from sumo_acodwa.errors import EgoNotFoundError, GoalError, NoPathError, OutputError, ScenarioError
from sumo_acodwa.metrics.records import STEP_COLUMNS, RowWriter, RunStats
from sumo_acodwa.metrics.run_log import RunLog, Track
from sumo_acodwa.planning.clearance_field import EdgeTiles
from sumo_acodwa.planning.controller import Controller
from sumo_acodwa.planning.episode import COLLISION, GAP_WAIT, STUCK, Termination, exact_clearance, step_row
from sumo_acodwa.planning.lanes import LaneMap
from sumo_acodwa.planning.world import Command, Snapshot
from sumo_acodwa.scenario.files import find_vehicle, parse_point
from sumo_acodwa.sim import backend as be
from sumo_acodwa.sim.footprint import FootprintLeader, HoldBoard
from sumo_acodwa.sim.rows import VehicleRows
from sumo_acodwa.sim.rules import Rules
from sumo_acodwa.sim.scene import (
    CMD_GET_VEHICLE_VARIABLE,
    PATH_AHEAD_S,
    PATH_MIN_M,
    LanePaths,
    Scene,
    StepReads,
    drivable_area,
    lane_map,
    moves_pending,
    read_net,
    route_centreline,
)
from sumo_acodwa.sim.view import PREFIX as DRAWN_PREFIX
from sumo_acodwa.sim.view import GuiView
from sumo_acodwa.sim.watch import Watch
from sumo_acodwa.warmup import ensure_compiled

log = logging.getLogger(__name__)

#: ``end_reason`` of an agent whose vehicle is no longer in the simulation
VEHICLE_LEFT = "vehicle left"
#: the vehicle param that marks a vehicle for the planner (``run`` without ``--ego``)
AUTOMATED_PARAM = "acodwa"
#: ``end_reason`` of an agent whose vehicle did not enter within ``enter_timeout_s`` (EgoNotFoundError)
NEVER_ENTERED = "never entered"


def backend_of(conn: Any) -> be.Backend:
    """The :class:`~sumo_acodwa.sim.backend.Backend` of a libsumo/traci module or traci connection."""
    if isinstance(conn, be.Backend):
        return conn
    if getattr(conn, "__name__", "") == "libsumo":
        return be.Backend(conn, conn.TraCIException, "libsumo")
    import traci
    return be.Backend(conn, (traci.TraCIException, traci.exceptions.FatalTraCIError), "traci")


class SharedWorld:
    """What every ego on one SUMO connection reads once: the network (sumolib), the drivable areas
    (per route corridor), the POIs and polygons (:meth:`Scene.fixed`), and per planning area and
    box the lane map and the costmap's road-edge field (egos on one route, as a flow's vehicles,
    build them once: :meth:`lanes`, :meth:`edge_field`); and per simulation step the vehicles on
    lanes and edges (:attr:`reads`) and the moving vehicles' paths along their lanes (:attr:`paths`);
    the footprint holds of all its egos (:attr:`holds`)."""

    def __init__(self, net_file: str | Path) -> None:
        self.net_file = Path(net_file)
        self.net = read_net(self.net_file)
        self._areas: dict[tuple, DrivableArea] = {}
        self.fixed: list | None = None   # POIs and polygons, read by the first Scene
        self.egos: set[str] = set()      # the vehicles the planner drives here (FootprintLeader leaves them alone)
        self._bounds: tuple[float, float, float, float] | None = None
        self._lanes: dict[tuple, LaneMap | None] = {}
        self._edges: dict[tuple, dict] = {}
        self.reads: StepReads | None = None   # the vehicles on lanes and edges, read once per step for all egos
        self.holds: HoldBoard | None = None   # what every ego's footprint hold wants of SUMO's vehicles
        self.paths: LanePaths | None = None   # the vehicles' paths along their lanes, made once per step for all egos
        self.rows = VehicleRows()   # the moving vehicles' rows, made once per step for the egos that see them alike
        self.ways: dict[str, np.ndarray] = {}  # the way each ego published at its last step (Scene.peer_ways)
        self.t_seen = -math.inf   # SUMO's latest time an ego here was set up or stepped at (shared_world)

    def road_bounds(self) -> tuple[float, float, float, float]:
        """x0, y0, x1, y1 [m] of every lane's (at its width) and junction's shape: no drivable point lies
        outside (SUMO's own network bounds hold the node positions only, not the lanes' extent)."""
        if self._bounds is None:
            pts, pad = [], 0.0
            for e in self.net.getEdges(withInternal=True):
                for lane in e.getLanes():
                    pts.extend(lane.getShape())
                    pad = max(pad, 0.5 * float(lane.getWidth()))
            for j in self.net.getNodes():
                pts.extend(j.getShape() or [j.getCoord()[:2]])
            a = np.asarray(pts, float)[:, :2]
            self._bounds = (float(a[:, 0].min() - pad), float(a[:, 1].min() - pad),
                            float(a[:, 0].max() + pad), float(a[:, 1].max() + pad))
        return self._bounds

    def area(self, route_edges: list[str] | None, margin_m: float, every_edge: bool = False) -> DrivableArea:
        key = (tuple(route_edges) if route_edges is not None else None, margin_m, every_edge)
        if key not in self._areas:
            self._areas[key] = drivable_area(self.net_file, self.net, route_edges=route_edges, margin_m=margin_m,
                                             every_edge=every_edge)
        return self._areas[key]


    def lanes(self, route_edges: list[str], area: DrivableArea, plan_box: tuple[float, float, float, float] | None,
              start: tuple[float, float], goal: tuple[float, float], cfg: Config) -> LaneMap | None:
        """:func:`run_lane_map` of these arguments, made once (the map depends on the route's edges,
        the area and the box; start and goal only where there is no box)."""
        key = (tuple(route_edges), id(area), plan_box if plan_box is not None else (start, goal),
               cfg.map.area_margin_m, cfg.planner.wrong_way_cost > 0.0 or cfg.planner.off_route_cost > 0.0)
        if key not in self._lanes:
            self._lanes[key] = run_lane_map(self.net, route_edges, area, plan_box, start, goal, cfg)
        return self._lanes[key]

    def edge_field(self, area: DrivableArea, plan_box: tuple[float, float, float, float] | None) -> dict | None:
        """The dict the costmaps of the egos planning on ``area`` and ``plan_box`` share their road-edge
        field through (:meth:`~sumo_acodwa.planning.costmap.Costmap.share`); None without a box (each
        ego's box is then its own start and goal's)."""
        if plan_box is None:
            return None
        return self._edges.setdefault((id(area), plan_box), {})


_WORLDS: dict[int, tuple[Any, tuple, SharedWorld]] = {}

#: when no route joins start and goal in the route's corridor (at start-up, or when a replan finds
#: the map no longer joins them), every street within this many times ``map.area_margin_m`` of the
#: route is tried (``EgoAgent._widen``), once per run
WIDEN = 4.0


def shared_world(b: be.Backend, net_file: str | Path | None = None) -> SharedWorld:
    """The :class:`SharedWorld` of this connection (made on first use; a new one for a new
    simulation: another network, other POIs and polygons, or SUMO's time earlier than the latest an
    ego of the world was stepped at, which is another simulation on the same connection, as libsumo's
    ``close`` and ``start`` again in one process make: its egos, their ways and holds, and the layers
    keyed by the ids of objects of the last one, are not this one's)."""
    c = b.conn
    if net_file is None:
        try:
            net_file = c.simulation.getOption("net-file")
        except b.error as exc:
            raise ScenarioError(f"SUMO does not name its net-file ({exc}); pass net_file=") from None
    key = (str(Path(net_file).resolve()), tuple(c.poi.getIDList()),
           tuple(p for p in c.polygon.getIDList() if not p.startswith(DRAWN_PREFIX)))
    now = float(c.simulation.getTime())
    hit = _WORLDS.get(id(c))
    if hit is not None and hit[0] is c and hit[1] == key and now >= hit[2].t_seen:
        hit[2].t_seen = now
        return hit[2]
    world = SharedWorld(net_file)
    world.t_seen = now
    _WORLDS[id(c)] = (c, key, world)
    return world


def context_radius(cfg: Config) -> float:
    """The radius [m] of the ego's context subscription: ``run.context_radius_m``, and with the gap keeper
    on as far as its sight (``traffic.sight_m``: an oncoming car is seen before the ego commits to a pass)."""
    r = cfg.run.context_radius_m
    return max(r, cfg.traffic.sight_m) if cfg.traffic.gap_acceptance else r


def route_end(conn: Any, net: Any, ego: str) -> tuple[float, float]:
    """The end of the ego's route on ``net`` (sumolib): 1 m before the end of its last edge, on the
    ego's lane index (or the nearest lane of that edge its vClass may use); where the edge ends in
    a dead end (no edge goes on), 1 m plus half the vehicle's length before it, so that the whole
    vehicle stands on the road there."""
    edges = conn.vehicle.getRoute(ego)
    edge = net.getEdge(edges[-1])
    lanes = edge.getLanes()
    idx = min(max(int(conn.vehicle.getLaneIndex(ego)), 0), len(lanes) - 1)
    vclass = conn.vehicle.getVehicleClass(ego)
    allowed = [i for i, ln in enumerate(lanes) if ln.allows(vclass)]
    if allowed and idx not in allowed:    # e.g. lane 0 a sidewalk: the nearest lane the vehicle may use
        idx = min(allowed, key=lambda i: abs(i - idx))
    shape = np.asarray(lanes[idx].getShape(), float)
    d = shape[-1] - shape[-2]
    back = 1.0 if edge.getOutgoing() else 1.0 + 0.5 * float(conn.vehicle.getLength(ego))
    return tuple(shape[-1] - back * d / max(np.hypot(*d), 1e-9))


def run_lane_map(net: Any, route_edges: list[str], area: Any, plan_box: tuple[float, float, float, float] | None,
                 start: tuple[float, float], goal: tuple[float, float], cfg: Config) -> LaneMap | None:
    """The lane map of the run's planning box (the controller's: ``plan_box``, else the area's bounds cut
    to start and goal plus ``map.area_margin_m``), grown by a metre; None when both lane costs are 0."""
    if cfg.planner.wrong_way_cost <= 0.0 and cfg.planner.off_route_cost <= 0.0:
        return None
    x0, y0, x1, y1 = plan_box or planning_bbox(area.bounds(), start, goal, cfg.map.area_margin_m)
    t0 = time.perf_counter()
    lanes = lane_map(net, route_edges, (x0 - 1.0, y0 - 1.0, x1 + 1.0, y1 + 1.0), area=area)   # the area's tiles only
    log.info("lane map %d x %d cells (%.0f%% on lanes) in %.2f s", lanes.spec.nx, lanes.spec.ny,
             100.0 * lanes.lane_share, time.perf_counter() - t0)
    return lanes


def resize_ego(conn: Any, ego: str, cfg: Config) -> None:
    """Give the SUMO vehicle ``vehicle.length_m`` / ``vehicle.width_m`` where the config sets them to
    other than their defaults (``setLength`` / ``setWidth``), so the size the config records is the
    one that ran, in SUMO and in the planner alike; at their defaults the vType's size stays."""
    veh, dflt = cfg.vehicle, VehicleConfig()
    if veh.length_m != dflt.length_m:
        conn.vehicle.setLength(ego, float(veh.length_m))
    if veh.width_m != dflt.width_m:
        conn.vehicle.setWidth(ego, float(veh.width_m))


class EgoAgent:
    """The planner driving one SUMO vehicle, one :meth:`step` per simulation step (module doc)."""

    def __init__(self, conn: Any, ego_id: str, goal: Sequence[float] | None = None,
                 config: Config | Mapping[str, Any] | None = None, seed: int = 42, *,
                 start: tuple[float, float, float] | None = None,
                 end_time_s: float = math.inf, steps_csv: str | Path | None = None, scenario: str = "",
                 net_file: str | Path | None = None, draw: bool = False, enter_timeout_s: float = 60.0,
                 steps_writer: RowWriter | None = None) -> None:
        """``config``: a :class:`~sumo_acodwa.config.Config`, or a mapping of dotted overrides of the
        defaults (``{"dwa.predict_time_s": 2.5}``; ConfigError for an unknown key or a bad value).
        ``goal`` (x, y) [m]: default the vehicle's ``goal`` param, else its route end; one outside the
        network's bounds raises GoalError here. ``start``
        (x, y, ENU yaw [rad], nan = SUMO's): default the ``start`` param (X,Y[,SUMO angle]), else
        where SUMO puts the vehicle. ``end_time_s``: the episode ends there (``run.max_sim_time_s``
        applies as well). ``steps_csv``: write one row per step there (columns: docs/outputs.md).
        ``scenario``: the summary's scenario name (default the .sumocfg's stem). ``net_file``:
        default SUMO's own ``net-file`` option. ``draw``: draw the route and the chosen trajectory
        as SUMO polygons and colour the ego by state (sim/view.py; ``run --gui`` does).
        ``enter_timeout_s``: simulated seconds :meth:`step` waits for the vehicle past its depart time
        (from the scenario's route files; for a vehicle they do not define, from the first step) before
        it raises :class:`~sumo_acodwa.errors.EgoNotFoundError` (also as soon as SUMO expects no more
        vehicles).
        ``steps_writer``: a writer several agents share (a :class:`Fleet`'s long ``steps.csv``, whose
        ``ego_id`` column says whose row it is); the agent writes into it and leaves it open."""
        self.b = backend_of(conn)
        self.conn = self.b.conn
        self.ego_id = ego_id
        self.cfg = config if isinstance(config, Config) else Config().with_overrides(dict(config or {}))
        self.seed = seed
        self._goal_arg = None if goal is None else (float(goal[0]), float(goal[1]))
        if self._goal_arg is not None:
            self._check_goal_on_network(self._goal_arg, net_file)
        self._start_arg = start
        self.end_time_s = end_time_s
        self._steps_csv = Path(steps_csv) if steps_csv is not None else None
        self._net_file = net_file
        self.scenario = scenario or self._scenario_name()
        self.done = False
        self.end_reason = ""
        self.error = ""
        self.standing: tuple[float, float, float] | None = None   # the pose an ended vehicle is held at
        self.goal: tuple[float, float] | None = None
        self.start: tuple[float, float, float] | None = None
        self._settle_left = 0
        self.area: DrivableArea | None = None
        self._plan_box: tuple[float, float, float, float] | None = None
        self._widened = False         # the area grew beyond the route's corridor (once per run)
        self.scene: Scene | None = None
        self.ctrl: Controller | None = None
        self.rules: Rules | None = None
        self.footprint: FootprintLeader | None = None
        self.watch: Watch | None = None
        self.snap: Snapshot | None = None
        self.last_row: dict[str, Any] | None = None
        self.log = RunLog()            # the summary's statistics and the plot's track
        #: the road-edge tiles its static layer shares with other egos' on the network (a Fleet's: Costmap.share)
        self.edge_tiles: EdgeTiles | None = None
        self._phase = "waiting"      # waiting -> placed -> driving
        self._writer: RowWriter | None = None
        self._shared_writer = steps_writer
        self._route_end: tuple[float, float] | None = None
        self.end_detail = ""          # how the vehicle left ("arrived", "removed", ...), or "released" at the goal
        #: the ids of the vehicles in the simulation now (a Fleet reads them once per step for all its agents)
        self.present_ids: Callable[[], Container[str]] | None = None
        self._subscribed = False
        self._wall = 0.0
        self._v = self._w = self._acc = 0.0
        self._cmd: Command | None = None
        self.dt_s = math.nan          # SUMO's step length [s], read when the vehicle enters
        self.view = GuiView(self.conn, self.b.error, ego_id, self.cfg.dwa.predict_time_s) if draw else None
        self._compute_ms = 0.0
        self.term: Termination | None = None   # the episode's end rule, from the first snapshot on
        self.enter_timeout_s = float(enter_timeout_s)
        self._enter_by: float | None = None    # the simulation time [s] the vehicle must have entered by
        self._depart_s: float | None = None    # its depart time [s] in the route files (None: not there)
        # on a cold numba cache the kernels compile now, before the caller's loop steps (sumo_acodwa.warmup)
        ensure_compiled(say=lambda line: print(line, file=sys.stderr, flush=True))

    def _check_goal_on_network(self, goal: tuple[float, float], net_file: str | Path | None) -> None:
        """GoalError for a goal outside the network's bounds (or not finite). Whether it lies on the
        drivable area and clear of obstacles is known once the vehicle has entered (the step that
        plans the first route raises GoalError then)."""
        x, y = goal
        if not (math.isfinite(x) and math.isfinite(y)):
            raise GoalError(f"goal ({x}, {y}) of {self.ego_id!r} is not a finite position")
        x0, y0, x1, y1 = shared_world(self.b, net_file).road_bounds()
        if not (x0 <= x <= x1 and y0 <= y <= y1):
            raise GoalError(f"goal ({x:.2f}, {y:.2f}) is off the drivable area: outside the network's bounds "
                            f"x {x0:.1f}..{x1:.1f}, y {y0:.1f}..{y1:.1f}")

    @property
    def waiting(self) -> bool:
        """Whether the vehicle has not entered the simulation yet."""
        return self._phase == "waiting" and not self.done

    @property
    def driving(self) -> bool:
        """Whether the agent has planned its first route and drives (not yet done)."""
        return self._phase == "driving" and not self.done

    # -- the episode ------------------------------------------------------------
    def step(self) -> None:
        """One control step (module doc); once :attr:`done`, only holds a vehicle that ended standing
        (:attr:`standing`) where it stopped."""
        if self.done:
            self.keep_standing()
            return
        if self._phase == "waiting" and not self._present():
            self._await_entry()
            return
        wall0 = time.perf_counter()
        try:
            if self._phase == "waiting":
                self._setup()
            elif not self._present():
                self.end_detail = self._how_left()
                self._finish(VEHICLE_LEFT)
            elif self._phase == "placed":
                if not self._settling():
                    self._begin()
                    self._act()
            else:
                self._observe()
                if not self.done:
                    self._act()
        except (OutputError, EgoNotFoundError) as exc:
            self.abort(str(exc))
        except BaseException:
            self.close()
            raise
        finally:
            self._wall += time.perf_counter() - wall0

    def _present(self) -> bool:
        """Whether the vehicle is in the simulation (departed, not yet gone); asked through the id
        list, not a failing query: traci prints every failed command."""
        ids = self.present_ids() if self.present_ids is not None else self.conn.vehicle.getIDList()
        return self.ego_id in ids

    def _how_left(self) -> str:
        """How the vehicle left in the step SUMO has just made: ``teleported``, ``collision`` (removed
        by SUMO's collision action), ``arrived`` (SUMO lists it as arrived, and it was last seen
        within its length + 5 m of its route's end), else ``removed`` (by a script, which SUMO lists
        as arrived too, or in a way SUMO does not list)."""
        sim, vid = self.conn.simulation, self.ego_id
        try:
            if vid in sim.getStartingTeleportIDList():
                return "teleported"
            if vid in sim.getCollidingVehiclesIDList():
                return "collision"
            if vid in sim.getArrivedIDList() and self._route_end is not None and self.snap is not None:
                e = self.snap.ego
                if math.hypot(e.x - self._route_end[0], e.y - self._route_end[1]) < e.length + 5.0:
                    return "arrived"
        except self.b.error:
            pass
        return "removed"

    def _await_entry(self) -> None:
        """The vehicle has not entered yet: end the agent (:data:`NEVER_ENTERED`) and raise
        EgoNotFoundError once ``enter_timeout_s`` has passed since its depart time, or SUMO will
        insert no more vehicles (a mistyped id would otherwise keep the caller's loop waiting)."""
        c = self.conn
        now = float(c.simulation.getTime())
        if self._enter_by is None:
            self._depart_s = self._depart_time()
            self._enter_by = (now if self._depart_s is None else self._depart_s) + self.enter_timeout_s
        # SUMO's count leaves out the vehicles of route files it has not read yet (it reads ahead by
        # --route-steps): trusted only once the vehicle's own depart time has come
        none_left = ((self._depart_s is None or now >= self._depart_s)
                     and c.simulation.getMinExpectedNumber() == 0)
        if not (none_left or now > self._enter_by):
            return
        where = (f"depart {self._depart_s:g} s" if self._depart_s is not None
                 else "the scenario's route files do not define it")
        why = "SUMO expects no more vehicles" if none_left else f"waited until t={now:g} s"
        self.end_reason = NEVER_ENTERED
        self.error = f"vehicle {self.ego_id!r} never entered the simulation ({where}; {why})"
        self.close()
        raise EgoNotFoundError(self.error)

    def _depart_time(self) -> float | None:
        """The vehicle's depart time [s] from the route and additional files SUMO loaded (None if they do
        not define it, or cannot be read)."""
        try:
            files = [f for opt in ("route-files", "additional-files")
                     for f in self.conn.simulation.getOption(opt).split(",") if f.strip()]
            for f in files:
                spec = find_vehicle(Path(f.strip()), self.ego_id)
                if spec is not None:
                    return spec.depart_s
        except ScenarioError:
            pass
        except self.b.error:
            pass
        return None

    def _setup(self) -> None:
        """The vehicle has entered: its goal, the drivable area, the scene, the rules, the lane map;
        the ego is placed on its start pose (applied by the next simulation step)."""
        c, cfg, ego = self.conn, self.cfg, self.ego_id
        self.dt_s = float(c.simulation.getDeltaT())
        world = shared_world(self.b, self._net_file)
        net = world.net
        route_edges = list(c.vehicle.getRoute(ego))
        goal = self._goal_arg or self._point("goal", 2)
        self._route_end = route_end(c, net, ego)
        if goal is None:
            goal = self._route_end
        goal = (float(goal[0]), float(goal[1]))
        # the planning area follows the ego's SUMO route (its edges, their neighbours, a margin), so a
        # long city route costs in proportion to its length; the whole network if start or goal lie off it
        area = world.area(route_edges, cfg.map.area_margin_m)
        plan_box: tuple[float, float, float, float] | None = area.bounds()
        start = self._start_arg
        if start is None:
            p = self._point("start", 2)
            start = None if p is None else (p[0], p[1], math.radians(90.0 - p[2]) if len(p) == 3 else math.nan)
        sx, sy, syaw = start or (math.nan, math.nan, math.nan)
        if not bool(area.contains(np.array([goal]))[0]) or (math.isfinite(sx) and
                                                            not bool(area.contains(np.array([[sx, sy]]))[0])):
            log.info("start or goal off the route's corridor: planning on the whole network")
            area, plan_box = world.area(None, cfg.map.area_margin_m), None
        resize_ego(c, ego, cfg)
        if world.paths is None:
            world.paths = LanePaths(c, self.b.error)
        scene = Scene(self.b, ego, area, context_radius(cfg), fixed=world.fixed, paths=world.paths, rows=world.rows)
        world.fixed = scene.fixed
        self._subscribed = True
        self.scene = scene
        self.watch = Watch(scene, net)     # interaction with the traffic, per step (sim/watch.py)
        world.egos.add(ego)
        scene.peers = world.egos     # the other egos are this planner's too (recovery's yield rule)
        scene.peer_ways = world.ways   # and they are predicted along the ways they publish
        if world.reads is None:
            world.reads = StepReads(c)
        world.reads.clear()   # an earlier simulation on this connection may have ended at this very time
        if cfg.run.traffic_sees_footprint:
            if world.holds is None:
                world.holds = HoldBoard(c, self.b.error)
            self.footprint = FootprintLeader(c, self.b.error, ego, net, scene.length, scene.width, world.egos,
                                             cfg.vehicle.brake_decel_mps2, world.reads, world.holds)
        # rules hook: the route as SUMO has it now (moveToXY off the lanes may replace it later)
        self.rules = Rules(c, net, ego, route_edges, cfg, scene.length, world.reads)
        if not (math.isfinite(sx) and math.isfinite(syaw)):
            px, py, pyaw = scene.ego_pose()
            sx, sy = (sx, sy) if math.isfinite(sx) else (px, py)
            syaw = syaw if math.isfinite(syaw) else pyaw
        if not bool(area.contains(np.array([[sx, sy]]))[0]):
            raise GoalError(f"start ({sx:.2f}, {sy:.2f}) of {ego!r} is off the drivable area")
        gap_m = math.hypot(goal[0] - sx, goal[1] - sy)
        if gap_m <= cfg.planner.goal_tolerance_m:
            raise GoalError(f"goal ({goal[0]:.2f}, {goal[1]:.2f}) is {gap_m:.2f} m from the start ({sx:.2f}, {sy:.2f}) "
                            f"of {ego!r}, within planner.goal_tolerance_m = {cfg.planner.goal_tolerance_m:g} m: "
                            "nothing to drive; give a goal farther away")
        scene.lanes = world.lanes(route_edges, area, plan_box, (sx, sy), goal, cfg)
        scene.route_path = route_centreline(net, route_edges, c.vehicle.getLaneID(ego))
        self.goal, self.start, self.area, self._plan_box = goal, (sx, sy, syaw), area, plan_box
        self._world, self._route_edges = world, route_edges
        self._v = float(c.vehicle.getSpeed(ego))
        self._w = self._acc = 0.0
        scene.place(sx, sy, syaw, self._v)
        self._settle_left = cfg.run.settle_steps
        self._phase = "placed"

    def _can_widen(self) -> bool:
        """Whether the planning area is still the route's corridor (not yet widened, not the whole network)."""
        return self._plan_box is not None and not self._widened

    def _widen(self, what: str, why: str) -> None:
        """Plan on every street within ``WIDEN`` x ``map.area_margin_m`` of the route, all of its box:
        the way around what blocks the route may run along a parallel street the corridor (the route's
        edges, their neighbours, a margin) leaves out. The scene's area grows (stopped vehicles it
        called off-road are judged again) and the lane map with it. ``what``, ``why``: what the log
        says happened, and the planner's reason (a NoPathError's message)."""
        scene = self.scene
        assert scene is not None and self.start is not None and self.goal is not None
        self._widened = True
        margin_m = WIDEN * self.cfg.map.area_margin_m
        log.info("%s: %s (%s); planning on every street within %.0f m of the route", self.ego_id, what,
                 why.split(": ", 1)[-1], margin_m)
        area = self._world.area(self._route_edges, margin_m, every_edge=True)
        scene.set_area(area)
        self.area, self._plan_box = area, area.bounds()
        scene.lanes = self._world.lanes(self._route_edges, area, self._plan_box, (self.start[0], self.start[1]),
                                        self.goal, self.cfg)

    def _widen_during_run(self, snap: Snapshot, ctrl: Controller) -> None:
        """The controller found its map no longer joins the ego and the goal (vehicles stopped across
        the route's corridor since it was planned: ``Controller.no_passage``): widen once
        (:meth:`_widen`); the controller rebuilds its map on the new box from the next snapshot and
        replans on it. Counted in this step's compute time (a one-off: the area, the lane map)."""
        why, ctrl.no_passage = ctrl.no_passage, None
        if not self._can_widen():
            return
        self._widen(f"t={snap.time_s:.1f} s: no passage within the route's corridor any more", str(why))
        assert self._plan_box is not None
        ctrl.set_plan_box(self._plan_box)
        assert self.area is not None
        shared = self._world.edge_field(self.area, self._plan_box)
        if shared is not None:
            ctrl.costmap.share(shared, self.edge_tiles)

    def _point(self, key: str, n: int) -> tuple[float, ...] | None:
        raw = self.conn.vehicle.getParameter(self.ego_id, key)
        return parse_point(raw, key, n, self.ego_id, "its SUMO params") if raw else None

    def _scenario_name(self) -> str:
        try:
            return Path(self.conn.simulation.getOption("configuration-file")).stem
        except Exception:  # noqa: BLE001 - a name only
            return ""

    def _dt(self) -> float:
        return self.dt_s

    def _settling(self) -> bool:
        """Apply the last step's stop events; while they still change the static world (parked
        vehicles move from their depart position into their space a step after their stop
        begins), hold the ego at its start, at most ``run.settle_steps`` steps: the first route is
        then planned on the field as it stays, not on where a parked car stood for 0.1 s."""
        scene = self.scene
        assert scene is not None and self.start is not None
        if not scene.update_static() or self._settle_left <= 0:
            return False
        self._settle_left -= 1
        scene.place(*self.start, self._v)
        return True

    def _begin(self) -> None:
        """The first snapshot after the placement (the static world settled): the controller plans
        the route."""
        scene, c, dt = self.scene, self.conn, self._dt()
        assert scene is not None and self.rules is not None and self.goal is not None
        t = c.simulation.getTime() - dt
        ro = self.rules.update(t, *scene.ego_pose(), self._v)   # rules hook
        # the route's corridor; then every street within WIDEN x its margin of the route (not the whole
        # network: a city's would cost the city's map)
        while True:
            self.ctrl = Controller(self.cfg, np.random.default_rng(self.seed), self._plan_box)
            assert self.area is not None
            shared = self._world.edge_field(self.area, self._plan_box)
            if shared is not None:
                self.ctrl.costmap.share(shared, self.edge_tiles)
            snap = scene.snapshot(t, self._v, self._w, self._acc, self.goal, dt, ro.speed_limit_mps, ro.virtual)
            try:
                self.ctrl.prepare(snap)  # GoalError / NoPathError: bad input, nothing has run yet
                break
            except NoPathError as exc:
                if not self._can_widen():
                    raise
                self._widen("no passage within the route's corridor", str(exc))
        if self.ctrl.goal is not None and tuple(self.ctrl.goal) != tuple(self.goal):
            self.goal = self.ctrl.goal   # the nearest spot where the car's body fits (prepare said so)
            snap = replace(snap, goal=self.goal)
        self.snap = snap
        self.log.begin(snap, self._v, self.ctrl.route.waypoints if self.ctrl.route is not None else None)
        if self._steps_csv is not None:
            self._writer = RowWriter(self._steps_csv, STEP_COLUMNS)
        self.term = Termination.of(self.cfg, snap, self.end_time_s)
        self._phase = "driving"

    def _publish(self, ctrl: Any) -> None:
        """Tell the other egos of this simulation the way this one will drive (its route ahead,
        ``Controller.published_path``): they predict it along that, not along the lane SUMO maps it on
        (moveToXY puts a car turning in a junction on whichever internal lane lies nearest, a U-turn's among
        them: in a Berlin junction an agent predicted another, put on a U-turn's lanes, turning away, and the
        two touched)."""
        world = getattr(self, "_world", None)
        publish = getattr(ctrl, "published_path", None)
        if world is None or publish is None or len(world.egos) < 2:
            return
        way = publish(PATH_MIN_M + PATH_AHEAD_S * self.cfg.vehicle.v_max_mps)
        if way is None:
            world.ways.pop(self.ego_id, None)
        else:
            world.ways[self.ego_id] = way

    def _act(self) -> None:
        """The goal and the end time, else the next command (moveToXY)."""
        snap, ctrl, scene = self.snap, self.ctrl, self.scene
        assert snap is not None and ctrl is not None and scene is not None and self.term is not None
        reason = self.term.before_command(snap)
        if reason:
            self._finish(reason)
            return
        t0 = time.perf_counter()
        cmd = ctrl.step(snap)
        self._publish(ctrl)
        if ctrl.no_passage is not None:
            self._widen_during_run(snap, ctrl)
        self._compute_ms = 1e3 * (time.perf_counter() - t0)
        scene.command(cmd)
        if self.footprint is not None:
            self.footprint.update(cmd.x, cmd.y, cmd.yaw, cmd.v)
        self._cmd = cmd
        if self.view is not None:
            self.view.update(ctrl.route.waypoints if ctrl.route is not None else None,
                             cmd.trace.route_s_m, snap.ego, cmd)

    def _observe(self) -> None:
        """The step SUMO has just made: the snapshot, the row, a contact or being stuck."""
        scene, ctrl, rules, cmd, goal = self.scene, self.ctrl, self.rules, self._cmd, self.goal
        assert scene is not None and ctrl is not None and rules is not None and cmd is not None and goal is not None
        dt = self._dt()
        scene.update_static()
        now = float(self.conn.simulation.getTime())
        self._world.t_seen = max(self._world.t_seen, now)   # this simulation's (shared_world)
        t = now - dt   # FCD's label for the state after the step
        self._acc = (cmd.v - self._v) / dt
        self._v, self._w = cmd.v, cmd.w
        v = self._v
        ro = rules.update(t, *scene.ego_pose(), v)   # rules hook
        snap = scene.snapshot(t, v, self._w, self._acc, goal, dt, ro.speed_limit_mps, ro.virtual)
        self.snap = snap
        self.log.rules(ro.red_crossings, v, ro.lane_limit_mps)
        e = snap.ego
        clear, hits = exact_clearance(snap.static, snap.moving, (e.x, e.y, e.yaw), e.length, e.width)
        sumo_hits = scene.sumo_collisions()
        row = step_row(snap, cmd, self._compute_ms, clear, hits, sumo_hits, ro.holds, self._lane_id())
        self.log.record(snap, cmd, clear, self._compute_ms, bool(sumo_hits),
                        ctrl.route.waypoints if ctrl.route is not None else None, row)
        if self.watch is not None:    # interaction hook: standoffs, hard brakers, junction entries
            seen = self.watch.observe(e.x, e.y, e.yaw, row["lane"])
            self.log.meet(seen.standoff, seen.hard_brakers, seen.entry, t, dt)
        self.last_row = row
        row["ego_id"] = self.ego_id
        if self._writer is not None:
            self._writer.write(row)
        elif self._shared_writer is not None:
            self._shared_writer.write(row)
        if hits:
            log.warning("%s: collision at t=%.1f s with %s", self.ego_id, t, ", ".join(hits))
        assert self.term is not None
        reason = self.term.after_step(snap, hits, ro.holds, ctrl.recovery.state, ctrl.progress,
                                      cmd.trace.wait)
        if reason:
            self._finish(reason)

    def _lane_id(self) -> str:
        """The lane SUMO has the ego on ("" between lanes or inside a junction it has not mapped)."""
        try:
            return str(self.conn.vehicle.getLaneID(self.ego_id))
        except self.b.error:
            return ""

    # -- the end ----------------------------------------------------------------
    def _finish(self, reason: str) -> None:
        """End the episode: at the goal the vehicle is removed (or handed back to SUMO:
        ``run.at_goal``); stuck (or out of gap-wait time) it is removed, handed back to SUMO or
        stops where it is (``run.on_stuck``; ``end_detail`` "removed" or "released" for the first
        two), and after a contact it stops where it is (applied by the next simulation step); then
        :meth:`close`."""
        self.end_reason = reason
        scene, snap = self.scene, self.snap
        if scene is not None and reason == "goal" and self.cfg.run.at_goal == "release":
            self._unsubscribe()
            self.hand_back()
            self.end_detail = "released"
        elif scene is not None and reason == "goal":
            self._subscribed = False
            scene.remove_ego()          # its subscription with it
        on_stuck = self.cfg.run.on_stuck if reason in (STUCK, GAP_WAIT) and scene is not None else "hold"
        if on_stuck == "remove":
            assert scene is not None
            self._subscribed = False
            scene.remove_ego()
            self.end_detail = "removed"
        elif on_stuck == "release":
            self._unsubscribe()
            self.hand_back()
            self.end_detail = "released"
        if (reason in ("goal", VEHICLE_LEFT) or on_stuck != "hold") and hasattr(self, "_world"):
            self._world.egos.discard(self.ego_id)   # gone, or SUMO's again: other egos' footprints may hold it
            self._world.ways.pop(self.ego_id, None)
        elif scene is not None and reason != VEHICLE_LEFT:
            self._unsubscribe()
            if reason in (COLLISION, STUCK) and snap is not None:
                self.stand_still()
        self.close()

    def stand_still(self) -> None:
        """Stop the vehicle where it is and hold it there (:meth:`keep_standing`)."""
        if self.scene is None or self.snap is None:
            return
        e = self.snap.ego
        self.standing = (e.x, e.y, e.yaw)
        self.scene.place(e.x, e.y, e.yaw, 0.0)
        self._v = 0.0

    @property
    def pending_move(self) -> bool:
        """The agent's last move waits for the next simulation step: step once before closing SUMO
        (:func:`~sumo_acodwa.sim.scene.moves_pending`)."""
        return moves_pending(self.conn, self.ego_id)

    def keep_standing(self) -> None:
        """Hold a vehicle that ended standing at its pose, once per simulation step: SUMO keeps a
        ``moveToXY``'d car's heading only for the step it was moved, then turns it to its lane's
        direction about its front bumper (on real_berlin_mixed an agent ended stuck at 34 deg to its
        lane swung its rear 42 deg into the agent behind it). Ends when SUMO no longer has the vehicle."""
        if self.standing is None or self.scene is None:
            return
        try:
            self.scene.place(*self.standing, 0.0)
        except self.b.error:
            self.standing = None    # removed or arrived: nothing to hold

    def abort(self, error: str) -> None:
        """End the episode with ``end_reason`` "error" (SUMO failed, a file cannot be written, ...)."""
        if self.done:
            return
        self.end_reason, self.error = "error", error
        self.close()

    def hand_back(self) -> None:
        """Give the vehicle back to SUMO's driver: its own speed, SUMO's safe speed and lane-change
        modes (SUMO's defaults 31 and 1621); it drives on along its route from where it stands."""
        try:
            self.conn.vehicle.setSpeed(self.ego_id, -1.0)
            self.conn.vehicle.setSpeedMode(self.ego_id, 31)
            self.conn.vehicle.setLaneChangeMode(self.ego_id, 1621)
        except self.b.error:
            log.debug("handing %s back to SUMO failed", self.ego_id, exc_info=True)

    def _unsubscribe(self) -> None:
        if self._subscribed and self.scene is not None:
            self._subscribed = False
            try:
                self.conn.vehicle.unsubscribeContext(self.ego_id, CMD_GET_VEHICLE_VARIABLE,
                                                     self.scene.context_radius_m)
            except self.b.error:
                log.debug("unsubscribing %s failed", self.ego_id, exc_info=True)

    def close(self) -> None:
        """Release the vehicle: remove the subscription, close the CSV, forget its last command unless that
        move is still pending (:attr:`pending_move`: the caller steps once more, and the backend's close forgets
        it); :attr:`done` from now on (``end_reason`` "closed" unless the episode had ended)."""
        self._unsubscribe()
        if self.scene is not None and not self.pending_move:
            self.scene.forget_command()
        if self.footprint is not None:
            self.footprint.release()
        if self.view is not None:
            self.view.clear()
        if self._writer is not None:
            self._writer.close()
            self._writer = None
        if not self.end_reason:
            self.end_reason = "closed"
        self.done = True

    # -- results ----------------------------------------------------------------
    @property
    def stats(self) -> RunStats:
        """The run's statistics so far (:class:`~sumo_acodwa.metrics.records.RunStats`)."""
        return self.log.stats

    @property
    def track(self) -> Track:
        """What the agent drove, for the trajectory plot."""
        return self.log.track

    def summary(self) -> dict[str, Any]:
        """The episode so far, with the keys of a ``summary.csv`` row (docs/outputs.md)."""
        return self.log.summary(self.cfg, self.ctrl, scenario=self.scenario, ego=self.ego_id, seed=self.seed,
                                reason=self.end_reason, dt_s=self.dt_s, wall_s=self._wall, end_detail=self.end_detail)
