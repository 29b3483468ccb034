"""Global planners behind one signature, and the planner server that runs them.

A global planner has ``plan(PlanRequest) -> Plan``: given the snapshot, the costmap's layers
and the car, a drivable route to the goal, and the state it would warm-start from next time
(opaque to everyone else: the colony's pheromone). Three are named in
:mod:`sumo_acodwa.registry`:

- ``aco`` and ``astar``: a route on the route grid (:class:`ColonySearch`, the paper's eqs 1-3;
  :class:`AStarSearch`), refined into a drivable route by the Hybrid A* in its corridor
  (``planner.refine``, :class:`Refiner`);
- ``hybrid-astar``: the Hybrid A* alone, its heuristic guided by the grid A* route.

The :class:`PlannerServer` (Nav2's planner server) plans the first route in the control
thread and replans off it (planning/replan.py: the job runs in a worker thread, its result is
adopted ``planner.replan_latency_steps`` steps later), and says when the map does not join
the ego and the goal.
"""

from __future__ import annotations

import contextlib
import logging
import math
import weakref
from collections.abc import Callable, MutableMapping
from dataclasses import dataclass, replace
from typing import Any, Protocol

import numpy as np

from sumo_acodwa.config import ACOConfig, Config, HybridConfig, PlannerConfig, VehicleConfig
from sumo_acodwa.errors import NoPathError, SearchLimitError
from sumo_acodwa.planning import dwa
from sumo_acodwa.planning.aco import Pheromone, aco_route, trail_tau
from sumo_acodwa.planning.astar import astar, reachable
from sumo_acodwa.planning.clearance_field import ClearanceField, obstacle_keys
from sumo_acodwa.planning.paths import path_length_cells
from sumo_acodwa.planning.replan import Job, Replanner
from sumo_acodwa.planning.route import CellPath, Route, drivable_route, narrowest_gap, plan_route, snap_free
from sumo_acodwa.planning.route_grid import RouteGrid
from sumo_acodwa.planning.world import Snapshot

log = logging.getLogger(__name__)


# -- grid searches ------------------------------------------------------------------
class AStarSearch:
    """A* on the route grid (the optimal path for its costs)."""

    name = "astar"

    def cells(self, grid: RouteGrid, s: tuple[int, int], g: tuple[int, int], rng: np.random.Generator,
              warm: Pheromone | None) -> CellPath:
        return CellPath(astar(grid, s, g)[0])


class ColonySearch:
    """The ant colony on the route grid (planning/aco.py), warm-started from ``warm`` (the pheromone
    of the last route, on a grid of the same shape). Where the goal is reachable but no random walk
    found it (a city route of a kilometre and more on the 0.5 m grid), the colony runs again on a
    pheromone trail laid along A*'s path."""

    name = "aco"

    def __init__(self, cfg: ACOConfig) -> None:
        self.cfg = cfg

    def cells(self, grid: RouteGrid, s: tuple[int, int], g: tuple[int, int], rng: np.random.Generator,
              warm: Pheromone | None) -> CellPath:
        if warm is not None and tuple(warm.shape) != grid.blocked.shape:
            warm = None    # laid on the map before the area grew
        mc = grid.move_costs()
        try:
            res = aco_route(grid, s, g, self.cfg, rng, tau_init=warm, move_costs=mc)
        except NoPathError as exc:
            if "no ant reached" not in str(exc):
                raise
            a_cells, _ = astar(grid, s, g)
            log.warning("no ant reached the goal %.0f m away in %d iterations: the colony again on a "
                        "pheromone trail along the A* route", path_length_cells(a_cells) * grid.spec.cell,
                        self.cfg.iterations)
            res = aco_route(grid, s, g, self.cfg, rng, tau_init=trail_tau(grid, a_cells, self.cfg), move_costs=mc)
        return CellPath(res.path, res.best_iteration, res.best_per_iteration * grid.spec.cell, res.tau, mc)


# -- the planners' one signature ------------------------------------------------------
@dataclass(frozen=True)
class PlanRequest:
    """What a global planner gets: the snapshot (the ego's pose is the start), the costmap's static
    layer ``field`` and route grid ``grid``, the car, a random stream, whether reverse arcs are
    allowed, its own warm-start state from its last plan, and ``unresolved``: why the route raster
    finds no way where the fine field does (then only the Hybrid A* can find it), else None."""

    snap: Snapshot
    field: ClearanceField
    grid: RouteGrid
    veh: VehicleConfig
    rng: np.random.Generator
    reverse: bool = False
    warm: Any = None
    unresolved: str | None = None


@dataclass(frozen=True)
class Plan:
    """A global planner's answer: the route to follow, the grid route it was refined from (None for the
    Hybrid A* alone), and the state to warm-start the next plan from."""

    route: Route
    grid_route: Route | None = None
    warm: Any = None


class GlobalPlanner(Protocol):
    def plan(self, req: PlanRequest) -> Plan: ...


class Refiner:
    """The Hybrid A* from the ego's pose and heading (planning/hybrid_astar.py), for the car's
    rectangle and turning radius: along a grid route (in its corridor first, then unbounded and
    guided by it: the corridor may cut off the only way to line up with a gap), or guided by the grid
    A* route alone (the 2D heuristic alone sends the search into every pocket of a dense field)."""

    def __init__(self, hybrid: HybridConfig, planner: PlannerConfig, min_clearance_m: float,
                 dist_threshold_m: float) -> None:
        """``hybrid``, ``planner``: the sections; ``min_clearance_m``: the map's hard minimum;
        ``dist_threshold_m``: the DWA's threshold (on a road with lanes the clearance cost ends there)."""
        self.hybrid = hybrid
        self.planner = planner
        self.min_clearance_m = min_clearance_m
        self.dist_threshold_m = dist_threshold_m

    @classmethod
    def of(cls, cfg: Config) -> Refiner:
        """A refiner with ``cfg``'s sections."""
        return cls(cfg.hybrid, cfg.planner, cfg.map.min_clearance_m, cfg.dwa.dist_threshold_m)

    def drivable(self, req: PlanRequest, grid_route: Route | None) -> Route:
        """A drivable route for ``req`` along ``grid_route`` (None: guided by the grid A* route)."""
        snap, field, veh = req.snap, req.field, req.veh
        ego = snap.ego
        pose = (ego.x, ego.y, ego.yaw)
        near = snap.static.subset(snap.static.near((ego.x, ego.y), 10.0)) if snap.static.n else snap.static
        c_now = float(dwa.exact_static_clearance(field, near, np.array([pose]), ego.length, ego.width)[0])
        # a car already closer than the margin (creeping) may keep what it has
        margin = min(self.min_clearance_m, max(0.0, c_now - 0.02))
        hcfg, pl = self.hybrid, self.planner
        if snap.lanes is not None:
            # on a road with lanes the clearance cost ends at the distance threshold: a car centred in
            # a 3.2 m lane (0.7 m to the edge) is not pushed onto the centre line
            hcfg = replace(hcfg, clearance_reach_m=min(hcfg.clearance_reach_m,
                                                       max(self.dist_threshold_m - margin, 0.0)))
            if hcfg.lane_clearance_floor:
                # at the margin a metre costs at least the most the lane term charges one (wrong way, and
                # half the body over the line with the centre on it): the term's step at the centre line
                # then never buys a shallower pass, or a shorter swing round a van's corner, with the
                # clearance the local planner needs at speed
                hcfg = replace(hcfg, clearance_weight=max(hcfg.clearance_weight,
                                                          pl.wrong_way_cost + 0.5 * pl.lane_body_cost))

        def plan(route: Route | None, corridor_m: float, guide: np.ndarray | None = None) -> Route:
            return drivable_route(route, field, snap.static, pose, snap.goal, ego.length, ego.width, veh,
                                  hcfg, margin, corridor_m, pl.goal_tolerance_m, req.reverse,
                                  lanes=snap.lanes, wrong_way_cost=pl.wrong_way_cost,
                                  off_route_cost=pl.off_route_cost, lane_body_cost=pl.lane_body_cost, guide=guide)

        if grid_route is None:
            guide = None
            if req.unresolved is None:
                with contextlib.suppress(NoPathError):   # no grid route: the Hybrid A* unguided
                    guide = plan_route(req.grid, (ego.x, ego.y), snap.goal, AStarSearch(), req.rng).waypoints
            return plan(None, math.inf, guide)
        try:
            return plan(grid_route, pl.refine_corridor_m)
        except NoPathError as exc:
            log.info("no drivable path in the grid route's corridor (%s); Hybrid A* guided by it", exc)
        return plan(grid_route, math.inf)

    def alone(self, req: PlanRequest) -> Route:
        """The Hybrid A* without a grid route; where the raster could not resolve the gap, a failure says
        that the gap is wide enough but the car cannot line up with it."""
        try:
            return self.drivable(req, None)
        except NoPathError as exc:
            if req.unresolved is not None and not isinstance(exc, SearchLimitError):
                ego = req.snap.ego
                raise NoPathError((ego.x, ego.y), req.snap.goal, req.unresolved
                                  + "; no kinematic path through it for the turning radius") from exc
            raise


class GridPlanner:
    """A route on the route grid by ``search``, refined by the Hybrid A* (``planner.refine = "hybrid"``)
    or followed by its waypoints; the Hybrid A* alone where the raster cannot resolve a gap."""

    def __init__(self, search: Any, refiner: Refiner, refine: str) -> None:
        self.search = search
        self.refiner = refiner
        self.refine = refine

    def plan(self, req: PlanRequest) -> Plan:
        ego = req.snap.ego
        grid_route = None
        try:
            grid_route = plan_route(req.grid, (ego.x, ego.y), req.snap.goal, self.search, req.rng, warm=req.warm)
        except NoPathError:
            if req.unresolved is None:
                raise
        if grid_route is None:
            return Plan(self.refiner.alone(req))
        route = grid_route
        if self.refine == "hybrid":
            try:
                route = self.refiner.drivable(req, grid_route)
            except NoPathError as exc:
                route = self._unrefined(req, grid_route, exc)
        return Plan(route, grid_route, grid_route.tau)

    @staticmethod
    def _unrefined(req: PlanRequest, grid_route: Route, exc: NoPathError) -> Route:
        """The route followed where the Hybrid A* finds no way along ``grid_route``. The grid route has no
        heading: where it starts more than 90 deg off the car's (:data:`LANE_ROUTE_TURN_RAD`; the car cannot
        turn on the spot, a goal behind it), the centre line of the ego's route in the network
        (:func:`lane_route`), driven from the car's pose as a car drives it; else, or without such a line
        (free space, the car or the goal off it), the grid route's waypoints, which keep round the
        obstacles the lanes' centres run through."""
        snap = req.snap
        ego = snap.ego
        who = f"{snap.ego_id}: " if snap.ego_id else ""
        turn = start_turn(grid_route, ego.yaw)
        if turn > LANE_ROUTE_TURN_RAD and snap.route_path is not None:
            lanes = lane_route(snap.route_path, (ego.x, ego.y, ego.yaw), snap.goal, grid_route)
            if lanes is not None:
                log.warning("%sno drivable path along the grid route (%s), which starts %.2f rad off the car's "
                            "heading; following the route's lanes (%.1f m)", who, exc, turn, lanes.length_m)
                return lanes
        # a start behind the car, with no lanes to follow instead, is worth a warning
        log.log(logging.WARNING if turn > LANE_ROUTE_TURN_RAD else logging.INFO,
                "%sno drivable path along the grid route (%s); following its waypoints (they start %.2f rad off the "
                "car's heading)", who, exc, turn)
        return grid_route


#: how far [m] the ego's centre and the goal may lie from the route's centre line for :func:`lane_route`
#: to follow it: a car in any lane of a three-lane edge whose centre line is its outer lane's
LANE_ROUTE_REACH_M = 8.0
#: an unrefined grid route that starts more than this off the car's heading [rad] (:func:`start_turn`)
#: is not followed where the route's lanes can be: it starts behind the car
LANE_ROUTE_TURN_RAD = 0.5 * math.pi
#: the start direction of a route (:func:`start_turn`): towards its point this far along [m]
START_LEG_M = 5.0


def start_turn(route: Route, yaw: float) -> float:
    """How far [rad] the direction from ``route``'s start to its point :data:`START_LEG_M` along (its
    end if shorter) lies off the heading ``yaw``; 0 for a route without length."""
    if route.length_m <= 1e-9:
        return 0.0
    (x0, y0), (x1, y1) = route.points_at(np.array([0.0, min(START_LEG_M, route.length_m)]))
    return abs(math.remainder(math.atan2(y1 - y0, x1 - x0) - yaw, math.tau))


def lane_route(path: np.ndarray, pose: tuple[float, float, float], goal: tuple[float, float],
               grid_route: Route, reach_m: float = LANE_ROUTE_REACH_M) -> Route | None:
    """A route along ``path`` (the centre line of the ego's route in the network, in driving order:
    the snapshot's ``route_path``) from the car's pose to the goal: from the car's centre to the
    line's first point beyond its projection, the line's points on to the goal's projection, the
    goal. The car's projection is the nearest point of a segment heading within 90 deg of the car's
    heading (on a street it drives back along the other way, its own lane, not the one beside), the
    goal's the nearest beyond it, each within ``reach_m``; None where either lies farther (the car off
    its route, a goal not on it). The route's planner name is ``grid_route``'s with ``+lanes``."""
    x, y, yaw = pose
    a, b = path[:-1], path[1:]
    ab = b - a
    seg = np.hypot(ab[:, 0], ab[:, 1])
    if len(seg) == 0:
        return None
    cum = np.concatenate([[0.0], np.cumsum(seg)])

    def project(p: tuple[float, float], ok: np.ndarray) -> tuple[float, float]:
        t = np.clip(((p[0] - a[:, 0]) * ab[:, 0] + (p[1] - a[:, 1]) * ab[:, 1]) / np.maximum(seg * seg, 1e-12), 0.0, 1.0)
        d = np.hypot(a[:, 0] + t * ab[:, 0] - p[0], a[:, 1] + t * ab[:, 1] - p[1])
        d = np.where(ok, d, np.inf)
        k = int(np.argmin(d))
        return float(cum[k] + t[k] * seg[k]), float(d[k])

    along = ab[:, 0] * math.cos(yaw) + ab[:, 1] * math.sin(yaw) > 0.0
    s0, d0 = project((x, y), along & (seg > 1e-9))
    if d0 > reach_m:
        return None
    s1, d1 = project(goal, cum[1:] > s0 + 1.0)
    if d1 > reach_m or s1 <= s0:
        return None
    inner = path[(cum > s0 + 1.0) & (cum < s1 - 0.5)]
    pts = np.vstack([np.array([[x, y]]), inner, np.asarray(goal, float)[None]])
    return Route(pts, np.zeros((0, 2), np.int64), grid_route.grid_length_m, f"{grid_route.planner}+lanes",
                 grid_route.best_iteration, grid_route.curve, tau=grid_route.tau)


class HybridPlanner:
    """The Hybrid A* alone, guided by the grid A* route."""

    def __init__(self, refiner: Refiner) -> None:
        self.refiner = refiner

    def plan(self, req: PlanRequest) -> Plan:
        return Plan(self.refiner.alone(req))


def colony_planner(cfg: Config) -> GridPlanner:
    """``aco``: the colony on the route grid (``aco.*``), refined (``planner.refine``)."""
    return GridPlanner(ColonySearch(cfg.aco), Refiner.of(cfg), cfg.planner.refine)


def astar_planner(cfg: Config) -> GridPlanner:
    """``astar``: A* on the route grid, refined (``planner.refine``)."""
    return GridPlanner(AStarSearch(), Refiner.of(cfg), cfg.planner.refine)


def hybrid_planner(cfg: Config) -> HybridPlanner:
    """``hybrid-astar``: the Hybrid A* alone."""
    return HybridPlanner(Refiner.of(cfg))


# -- a first plan shared -----------------------------------------------------------------
@dataclass(eq=False)
class SharedPlan:
    """A first plan and what it was planned on (:func:`first_plan`): the layers (held weakly: the key
    names them by ``id``, an entry is good only while they are the same objects) and the random
    stream's state after it. The egos that adopted it hold it; it leaves the table with the last."""

    plan: Plan
    layers: tuple[weakref.ref, ...]
    rng_after: dict

    def fits(self, layers: tuple[Any, ...]) -> bool:
        return len(layers) == len(self.layers) and all(r() is o for r, o in zip(self.layers, layers))


def first_plan(server: PlannerServer, req: PlanRequest, cfg: Config,
               plans: MutableMapping[tuple, SharedPlan] | None) -> tuple[Plan, SharedPlan | None]:
    """The first plan of an ego, ``server.plan(req)``, or the one another ego made of exactly this
    problem: the same route grid and static layer (the costmap shares those objects between egos in
    the same static world, :meth:`~sumo_acodwa.planning.costmap.Costmap.share`), the same lane map,
    static obstacles (in order), ego state, goal, route centre line, car, configuration, passage
    finding and random stream's state. The colony is seeded: its draws are a function of that state, and every input
    of the planner is in the key, so the shared plan is the one this ego would have planned; its
    stream is then set to where planning would have left it. (A flow's vehicles departing at one
    place to one goal plan once.) The plan's arrays are made read-only: the egos share them.
    ``plans``: the table (:meth:`~sumo_acodwa.planning.costmap.Costmap.shared_plans`; None: plan).
    Returns the plan and the entry the ego holds (None without a table)."""
    if plans is None:
        return server.plan(req), None
    snap = req.snap
    layers = (req.grid, req.field) + ((snap.lanes,) if snap.lanes is not None else ())
    key = (tuple(id(o) for o in layers), tuple(obstacle_keys(snap.static)), snap.ego, snap.goal, req.veh,
           req.reverse, server.unresolved, cfg, repr(req.rng.bit_generator.state),
           None if snap.route_path is None else snap.route_path.tobytes())
    hit = plans.get(key)
    if hit is not None and hit.fits(layers):
        req.rng.bit_generator.state = hit.rng_after
        log.info("first route shared with an ego that planned the same problem")
        return hit.plan, hit
    plan = server.plan(req)
    _freeze(plan)
    entry = SharedPlan(plan, tuple(weakref.ref(o) for o in layers), dict(req.rng.bit_generator.state))
    plans[key] = entry
    return plan, entry


def _freeze(plan: Plan) -> None:
    """Make the arrays of a plan's routes and warm start read-only (egos share them)."""
    for route in (plan.route, plan.grid_route):
        if route is None:
            continue
        for a in (route.waypoints, route.cells, route.curve, route.poses, route.directions, route.cum):
            if isinstance(a, np.ndarray):
                a.setflags(write=False)
    warm = plan.warm
    if isinstance(warm, Pheromone):
        warm.cells.setflags(write=False)
        warm.values.setflags(write=False)


# -- the planner server ------------------------------------------------------------------
class PlannerServer:
    """Plans, replans off the control loop and keeps the warm start (module doc)."""

    def __init__(self, cfg: PlannerConfig, planner: GlobalPlanner, refiner: Refiner, min_clearance_m: float) -> None:
        """``cfg``: the ``planner`` section; ``planner``: the global planner; ``refiner``: the Hybrid A*
        for the recovery's plans; ``min_clearance_m``: the map's hard minimum (the passage check)."""
        self.planner = planner
        self.refiner = refiner
        self.replanner = Replanner(cfg.replan_latency_steps, 1000.0 * cfg.replan_budget_ms)
        self.min_clearance_m = min_clearance_m
        self.warm: Any = None                  # the planner's state from the route followed
        self.grid_route: Route | None = None   # the grid route of the route followed
        #: why the route raster alone found no way where the fine field does (:meth:`check_passage`)
        self.unresolved: str | None = None

    @classmethod
    def of(cls, cfg: Config, planner: GlobalPlanner) -> PlannerServer:
        """A server for ``planner`` with ``cfg``'s sections."""
        return cls(cfg.planner, planner, Refiner.of(cfg), cfg.map.min_clearance_m)

    @property
    def busy(self) -> bool:
        return self.replanner.busy

    def joined(self, snap: Snapshot, grid: RouteGrid) -> bool:
        """Whether the route grid joins the ego's cell (or a free one within 5 m) and the goal's."""
        here = (snap.ego.x, snap.ego.y)
        try:
            s = snap_free(grid, here, 5.0, "start", here, snap.goal)
            g = snap_free(grid, snap.goal, 5.0, "goal", here, snap.goal)
        except NoPathError:
            return False
        return reachable(grid, s, g)

    def check_passage(self, snap: Snapshot, field: ClearanceField, grid: RouteGrid, veh: VehicleConfig) -> None:
        """Bad input (NoPathError) when no way keeps the hard minimum clearance: say where the narrowest
        gap of the best way is and what it leaves (a gap a car cannot pass is a property of the field).

        The coarse route raster (0.5 m cells) cannot resolve a gap within about a cell of the
        minimum; where it finds no way but the fine field's narrowest gap still leaves the minimum,
        the route comes from the Hybrid A* alone (``self.unresolved``) instead of a refusal."""
        self.unresolved = None
        if self.joined(snap, grid):
            return
        gap = narrowest_gap(grid, (snap.ego.x, snap.ego.y), snap.goal, fine=field)
        need = self.min_clearance_m
        if gap is None:
            detail = "start and goal are not joined by the drivable area"
        else:
            (x, y), centre = gap          # the fine field's clearance at the gap's middle
            side = centre - 0.5 * veh.width_m
            room = (f"leaves about {side:.2f} m either side of the car" if side > 0.005 else
                    "is narrower than the car")
            detail = (f"the narrowest gap of the best way, at ({x:.1f}, {y:.1f}), {room} "
                      f"({veh.width_m:.1f} m wide); passing needs map.min_clearance_m = {need:.2f} m")
            if side >= need - 0.005:
                self.unresolved = detail
                log.info("the route raster finds no way, the fine field does (%s): Hybrid A* route", detail)
                return
        raise NoPathError((snap.ego.x, snap.ego.y), snap.goal, detail)

    def plan(self, req: PlanRequest) -> Plan:
        """A plan in the control thread, with the server's warm start and passage finding."""
        return self.planner.plan(replace(req, warm=self.warm, unresolved=self.unresolved))

    def adopt(self, plan: Plan) -> None:
        """The plan is the one followed: keep its warm start."""
        self.grid_route, self.warm = plan.grid_route, plan.warm

    def request(self, step: int, kind: str, job: Callable[[], Any], snap: Snapshot, grid: RouteGrid) -> bool:
        """Hand ``job`` to the replan worker (``kind`` "route" or "recovery"); False while one is pending."""
        return self.replanner.request(step, kind, job, pose=(snap.ego.x, snap.ego.y, snap.ego.yaw),
                                      static_version=snap.static_version, grid=grid)

    def request_route(self, step: int, req: PlanRequest) -> bool:
        """Ask for a new route from the request's pose, off the control loop; False while one is pending."""
        if self.replanner.busy:
            return False
        job_req = replace(req, warm=self.warm, unresolved=self.unresolved)
        return self.request(step, "route", lambda: self.planner.plan(job_req), req.snap, req.grid)

    def due(self, step: int, kind: str) -> Job | None:
        return self.replanner.due(step, kind)

    def result(self, job: Job) -> Any:
        return self.replanner.result(job)
