"""The controller: a world snapshot in, a command out.

``Controller(cfg, rng).step(snapshot)`` runs, every control period:

1. the raster map (clearance field and route grid), rebuilt when the static
   obstacles change (``snapshot.static_version``);
2. the global route (ACO by default, or A*), planned at the first step and
   replanned when new obstacles block its rest or the ego strays from it; the route
   follower (planning/follower.py) tracks the progress along it and gives the look-ahead
   target and the speed caps of the route ahead;
3. the local planner (planning/local.py, named in planning/registry.py) scores the
   candidates of the DWA's dynamic window: with fixed weights (``dwa``), weights adapted
   by the ant colony in dense areas (``aco-dwa``), or by pure pursuit (``pure-pursuit``);
4. the safety filter (planning/safety.py): exact-geometry verification of the best
   candidates; maximum braking when nothing admissible passes;
5. the recovery (planning/recovery.py) when the car stalls: its manoeuvre replaces 3-4.
"""

from __future__ import annotations

import logging
import math
from dataclasses import replace

import numpy as np

from sumo_acodwa import registry
from sumo_acodwa.config import Config, VehicleConfig, weight_set
from sumo_acodwa.drivable import planning_bbox
from sumo_acodwa.errors import GoalError, NoPathError, SearchLimitError
from sumo_acodwa.geometry import Rect, ShapeSet, rect_dims
from sumo_acodwa.planning import dwa, recovery, safety
from sumo_acodwa.planning.aco import Pheromone
from sumo_acodwa.planning.endpoints import check_start, fit_goal
from sumo_acodwa.planning.astar import reachable
from sumo_acodwa.planning.follower import RouteFollower
from sumo_acodwa.planning.clearance_field import ClearanceField
from sumo_acodwa.planning.route_grid import RouteGrid
from sumo_acodwa.planning.recovery import BACKUP, PLAN, TRACK, Recovery
from sumo_acodwa.planning.replan import Job, Replanner
from sumo_acodwa.planning.route import (Route, arc_lengths, drivable_route, narrowest_gap, plan_route, reverse_lead,
                                        snap_free)
from sumo_acodwa.planning.local import LocalInput, Scored
from sumo_acodwa.planning.oncoming import GapKeeper
from sumo_acodwa.planning.weights import WeightAdapter
from sumo_acodwa.planning.world import Command, Snapshot, StepTrace

log = logging.getLogger(__name__)


class Controller:
    """ACO route + (ACO-adapted) DWA. One instance per run; holds the route and pheromone."""

    def __init__(self, cfg: Config, rng: np.random.Generator,
                 plan_box: tuple[float, float, float, float] | None = None) -> None:
        """``plan_box``: the planning area (xmin, ymin, xmax, ymax) [m]; default the drivable area's
        bounds cut to start and goal plus ``map.area_margin_m`` (the caller that has clipped the area
        to the route's corridor passes its bounds)."""
        self.cfg = cfg
        self.rng = rng
        self.fixed = weight_set(cfg.dwa.weights)
        self.field: ClearanceField | None = None
        self.grid: RouteGrid | None = None
        self.follower = RouteFollower(cfg)   # the route being followed and the progress along it
        self.first_route: Route | None = None
        self.routes_planned = 0
        self._static_version: int | None = None
        self._blocked_at_plan: np.ndarray | None = None   # the route grid's lethal cells when the route was planned
        self._grid_unresolved: str | None = None   # why the route raster alone found no way (see _check_passage)
        #: set when the map no longer joins the ego and the goal (vehicles stopped across the route's
        #: corridor: found on a rebuilt map with the route blocked, or by a failed replan), with why; the
        #: caller may grow the planning area (:meth:`set_plan_box`) and clears it
        self.no_passage: str | None = None
        self._bbox: tuple[float, float, float, float] | None = plan_box
        self._field_cache: dict = {}   # road edge and per-obstacle patches, reused across rebuilds
        self._veh: VehicleConfig | None = None
        self.guard = dwa.OscillationGuard(cfg.dwa)
        self.last_evaluation: tuple[dwa.Evaluation, np.ndarray] | None = None
        self.adapter: WeightAdapter | None = None
        self.recovery = Recovery(cfg.recovery)
        self.gaps = GapKeeper(cfg.traffic)   # waits before a pass through the oncoming lane
        self.local = registry.local_planner(cfg.planner.local_planner, cfg)   # scores the window's candidates
        self._grid_route: Route | None = None
        #: the goal the run drives to, set by prepare: the snapshot's, or the nearest spot within the
        #: goal tolerance where the car's body fits (the caller's later snapshots should carry it)
        self.goal: tuple[float, float] | None = None
        # replans off the control loop
        self.replanner = Replanner(cfg.planner.replan_latency_steps, 1000.0 * cfg.planner.replan_budget_ms)
        self._steps = 0                                                 # control steps so far

    # -- map and route -------------------------------------------------------
    def _vehicle(self, snap: Snapshot) -> VehicleConfig:
        if self._veh is None or self._veh.length_m != snap.ego.length or self._veh.width_m != snap.ego.width:
            self._veh = replace(self.cfg.vehicle, length_m=snap.ego.length, width_m=snap.ego.width)
        return self._veh

    @property
    def inflation_m(self) -> float:
        """The lethal distance of the route grid [m]: half the ego's width plus the hard minimum clearance."""
        assert self._veh is not None
        return 0.5 * self._veh.width_m + self.cfg.map.min_clearance_m

    @property
    def comfort_m(self) -> float:
        """Clearance [m] beyond which the route grid is free of cost: half width + puff radius + route margin
        (the paper's inflation by the puffing radius, once a hard block, now the reach of the cost)."""
        assert self._veh is not None
        return self.cfg.map.puff_radius_m + 0.5 * self._veh.width_m + self.cfg.map.route_margin_m

    @property
    def route(self) -> Route | None:
        """The route being followed (the follower's)."""
        return self.follower.route

    @property
    def progress(self) -> tuple[int, float]:
        """The route being followed (its number: routes planned so far) and the ego's progress along it [m]."""
        return self.routes_planned, self.follower.s

    @property
    def plan_box(self) -> tuple[float, float, float, float] | None:
        """The planning area in force (set at the first map)."""
        return self._bbox

    def set_plan_box(self, plan_box: tuple[float, float, float, float]) -> None:
        """Plan on ``plan_box`` from the next snapshot on (the caller grew the drivable area: the
        snapshot's area and static version change with it). The map is rebuilt on the new box and the
        route, blocked on it, replanned; the colony starts cold (the trail lies on the old grid)."""
        self._bbox = plan_box
        self._field_cache = {}
        self._static_version = None
        self.no_passage = None

    def prepare(self, snap: Snapshot) -> Route:
        """Validate the goal, build the raster map and plan the first route."""
        veh = self._vehicle(snap)
        gx, gy = snap.goal
        if not bool(snap.area.contains(np.array([[gx, gy]]))[0]):
            raise GoalError(f"goal ({gx:.2f}, {gy:.2f}) is off the drivable area")
        if snap.static.n:
            d = snap.static.distance_to_points(np.array([[gx, gy]]))[0]
            k = int(np.argmin(d))
            if d[k] <= 0.0:
                raise GoalError(f"goal ({gx:.2f}, {gy:.2f}) is inside obstacle {snap.static.ids[k]}")
        snap = self._fit_endpoints(snap)
        self._build_map(snap)
        self._check_passage(snap)
        self.adapter = WeightAdapter(self.cfg.adapt, veh, self.cfg.map.puff_radius_m, self.fixed,
                                     self.cfg.dwa.dist_threshold_m)
        self._plan(snap)
        assert self.route is not None
        return self.route

    def _fit_endpoints(self, snap: Snapshot) -> Snapshot:
        """The car's body, not only its centre, at the start (GoalError when it overlaps an obstacle or
        leaves the road) and at the goal (the nearest spot within the goal tolerance where it fits with
        the hard minimum clearance, said in one line; GoalError when none): the snapshot with that goal,
        kept in ``self.goal`` for the run (:mod:`~sumo_acodwa.planning.endpoints`)."""
        ego = snap.ego
        check_start(snap.area, snap.static, (ego.x, ego.y, ego.yaw), ego.length, ego.width)
        goal, _, why = fit_goal(snap.area, snap.static, snap.goal, ego.length, ego.width,
                                self.cfg.planner.goal_tolerance_m, self.cfg.map.min_clearance_m, snap.lanes)
        if why:
            log.warning("goal (%.2f, %.2f): the car's body does not fit there (%s); driving to (%.2f, %.2f), "
                        "%.2f m from it, the nearest spot within the goal tolerance where it fits", *snap.goal,
                        why, *goal, math.dist(goal, snap.goal))
            snap = replace(snap, goal=goal)
        self.goal = goal
        return snap

    def _check_passage(self, snap: Snapshot) -> None:
        """Bad input when no way keeps the hard minimum clearance: say where the narrowest gap of the
        best way is and what it leaves (a gap a car cannot pass is a property of the field).

        The coarse route raster (0.5 m cells) cannot resolve a gap within about a cell of the
        minimum; where it finds no way but the fine field's narrowest gap still leaves the minimum,
        the route comes from the Hybrid A* alone (``self._grid_unresolved``) instead of a refusal."""
        assert self.grid is not None and self._veh is not None
        self._grid_unresolved = None
        if self._joined(snap):
            return
        gap = narrowest_gap(self.grid, (snap.ego.x, snap.ego.y), snap.goal, fine=self.field)
        need = self.cfg.map.min_clearance_m
        if gap is None:
            detail = "start and goal are not joined by the drivable area"
        else:
            (x, y), centre = gap          # the fine field's clearance at the gap's middle
            side = centre - 0.5 * self._veh.width_m
            room = (f"leaves about {side:.2f} m either side of the car" if side > 0.005 else
                    "is narrower than the car")
            detail = (f"the narrowest gap of the best way, at ({x:.1f}, {y:.1f}), {room} "
                      f"({self._veh.width_m:.1f} m wide); passing needs map.min_clearance_m = {need:.2f} m")
            if side >= need - 0.005:
                self._grid_unresolved = detail
                log.info("the route raster finds no way, the fine field does (%s): Hybrid A* route", detail)
                return
        raise NoPathError((snap.ego.x, snap.ego.y), snap.goal, detail)

    def _joined(self, snap: Snapshot) -> bool:
        """Whether the route grid joins the ego's cell (or a free one within 5 m) and the goal's."""
        assert self.grid is not None
        here = (snap.ego.x, snap.ego.y)
        try:
            s = snap_free(self.grid, here, 5.0, "start", here, snap.goal)
            g = snap_free(self.grid, snap.goal, 5.0, "goal", here, snap.goal)
        except NoPathError:
            return False
        return reachable(self.grid, s, g)

    def _field_cap(self) -> float:
        return max(self.cfg.dwa.clearance_cap_m, self.comfort_m) + 2 * self.cfg.map.field_cell_m

    def _build_map(self, snap: Snapshot) -> None:
        m = self.cfg.map
        if self._bbox is None:  # the planning area is fixed by the start and the goal
            self._bbox = planning_bbox(snap.area.bounds(), (snap.ego.x, snap.ego.y), snap.goal, m.area_margin_m)
        self.field = ClearanceField.build(snap.area, snap.static, m.field_cell_m, self._field_cap(), self._bbox,
                                          self._field_cache)
        pl = self.cfg.planner
        # on a road with lanes, the road edge costs only within the distance threshold of the car's side
        edge_comfort = None if snap.lanes is None else 0.5 * self._vehicle(snap).width_m + self.cfg.dwa.dist_threshold_m
        self.grid = RouteGrid.from_field(self.field, m.route_cell_m, self.inflation_m, self.comfort_m, m.cost_scale,
                                         snap.lanes, pl.wrong_way_cost, pl.off_route_cost, edge_comfort,
                                         0.5 * self._vehicle(snap).width_m, pl.lane_body_cost)
        self._static_version = snap.static_version

    def _plan(self, snap: Snapshot, reverse: bool = False) -> None:
        """The grid route (ACO or A*), made drivable by the Hybrid A* refinement (``planner.refine``);
        ``planner.global_planner = "hybrid-astar"`` plans with the Hybrid A* alone."""
        assert self.grid is not None and self.field is not None
        self._adopt(*self._compute_plan(snap, self.field, self.grid, self._vehicle(snap), self.rng, None, reverse),
                    self.grid)

    def _adopt(self, route: Route, grid_route: Route | None, grid: RouteGrid) -> None:
        """Make ``route`` (planned on ``grid``) the one followed."""
        self.follower.follow(route)
        self._grid_route = grid_route
        self._blocked_at_plan = grid.blocked.copy()
        self.routes_planned += 1
        if self.first_route is None:
            self.first_route = route

    def _compute_plan(self, snap: Snapshot, field: ClearanceField, grid: RouteGrid, veh, rng: np.random.Generator,
                      tau: Pheromone | None, reverse: bool) -> tuple[Route, Route | None]:
        """``_plan``'s route and grid route from what it is given (no state written, none read but the
        config and what ``prepare`` fixed: a replan runs this in the worker thread); ``tau``: the
        colony's warm start."""
        pl = self.cfg.planner
        ego = snap.ego
        grid_route = None
        if registry.grid_planner(pl.global_planner):
            try:
                grid_route = plan_route(grid, (ego.x, ego.y), snap.goal, pl.global_planner, self.cfg.aco, rng,
                                        tau_init=tau)
            except NoPathError:
                if self._grid_unresolved is None:
                    raise
        route = grid_route
        if pl.refine == "hybrid" or grid_route is None:
            try:
                route = self._drivable(snap, grid_route, reverse, field, veh, grid)
            except NoPathError as exc:
                if grid_route is None:
                    if self._grid_unresolved is not None and not isinstance(exc, SearchLimitError):
                        # the gap is wide enough, the car cannot line up
                        raise NoPathError((ego.x, ego.y), snap.goal, self._grid_unresolved
                                          + "; no kinematic path through it for the turning radius") from exc
                    raise
                log.info("no drivable path along the grid route (%s); following its waypoints", exc)
        assert route is not None
        return route, grid_route

    def _drivable(self, snap: Snapshot, grid_route: Route | None, reverse: bool,
                  field: ClearanceField | None = None, veh=None, grid: RouteGrid | None = None) -> Route:
        """Hybrid A* from the ego's pose and heading: in the grid route's corridor first, then (the
        corridor may cut off the only way to line up with a gap) guided by it but unbounded.
        ``field``, ``veh``, ``grid``: the map and vehicle to plan with (default the controller's own).

        Without a grid route (the Hybrid A* global planner) the grid A* route on ``grid`` guides the
        heuristic without bounding the search: the 2D heuristic alone sends the search into every
        pocket of a dense field (measured on ``corridor_dense``: 200,000 expansions, the limit,
        without a path; guided, 42,200 and 3 s on a loaded machine)."""
        cfg, ego = self.cfg, snap.ego
        field = self.field if field is None else field
        grid = self.grid if grid is None else grid
        assert field is not None
        veh = self._vehicle(snap) if veh is None else veh
        pose = (ego.x, ego.y, ego.yaw)
        near = snap.static.subset(snap.static.near((ego.x, ego.y), 10.0)) if snap.static.n else snap.static
        c_now = float(dwa.exact_static_clearance(field, near, np.array([pose]), ego.length, ego.width)[0])
        # a car already closer than the margin (creeping) may keep what it has
        margin = min(cfg.map.min_clearance_m, max(0.0, c_now - 0.02))
        hcfg = cfg.hybrid
        if snap.lanes is not None:
            # on a road with lanes the clearance cost ends at the distance threshold: a car centred in
            # a 3.2 m lane (0.7 m to the edge) is not pushed onto the centre line
            hcfg = replace(hcfg, clearance_reach_m=min(hcfg.clearance_reach_m,
                                                       max(cfg.dwa.dist_threshold_m - margin, 0.0)))

        def plan(route: Route | None, corridor_m: float, guide: np.ndarray | None = None) -> Route:
            return drivable_route(route, field, snap.static, pose, snap.goal, ego.length, ego.width, veh,
                                  hcfg, margin, corridor_m, cfg.planner.goal_tolerance_m, reverse,
                                  lanes=snap.lanes, wrong_way_cost=cfg.planner.wrong_way_cost,
                                  off_route_cost=cfg.planner.off_route_cost,
                                  lane_body_cost=cfg.planner.lane_body_cost, guide=guide)

        if grid_route is None:
            guide = None
            if grid is not None and self._grid_unresolved is None:
                try:
                    guide = plan_route(grid, (ego.x, ego.y), snap.goal, "astar", cfg.aco, self.rng).waypoints
                except NoPathError:
                    pass
            return plan(None, math.inf, guide)
        try:
            return plan(grid_route, cfg.planner.refine_corridor_m)
        except NoPathError as exc:
            log.info("no drivable path in the grid route's corridor (%s); Hybrid A* guided by it", exc)
        # the corridor may cut off the only way to line up with a gap: unbounded, still guided
        return plan(grid_route, math.inf)

    def _request(self, snap: Snapshot, kind: str, reverse: bool) -> bool:
        """Ask the replanner for a plan from the ego's pose (``kind`` "route": a new route,
        "recovery": a drivable route with reverse along the grid route); False while one is pending.

        The job gets the map, the snapshot and a random generator spawned from the run's (the
        run's own stream is not consumed); the colony starts from the current grid route's
        pheromone (measured on corridor_dense from the middle of its route: 0.09 s against 0.3 s cold)."""
        if self.replanner.busy:
            return False
        assert self.field is not None and self.grid is not None
        field, grid, veh, grid_route = self.field, self.grid, self._vehicle(snap), self._grid_route
        rng = self.rng.spawn(1)[0]
        tau = grid_route.tau if grid_route is not None else None
        if tau is not None and tuple(tau.shape) != grid.blocked.shape:
            tau = None    # the route was planned on the map before the area grew
        if kind == "recovery":
            standing = self._standing_traffic(snap)
            # the vehicles standing next to the stalled car are obstacles to its way out (a car held nose
            # to nose with it will not move while it is there): the map with them, built by the job on a
            # copy of the field's cache taken now (the control thread goes on using its own)
            cache = dict(self._field_cache, patches=dict(self._field_cache.get("patches", {}))) if standing.n else {}

            def job():
                if not standing.n:
                    return self._drivable(snap, grid_route, True, field, veh, grid)
                s2 = replace(snap, static=snap.static.concat(standing))
                f2 = ClearanceField.build(snap.area, s2.static, self.cfg.map.field_cell_m, self._field_cap(),
                                          self._bbox, cache)
                return self._drivable(s2, grid_route, True, f2, veh, grid)
        else:
            def job():
                return self._compute_plan(snap, field, grid, veh, rng, tau, reverse)
        return self.replanner.request(self._steps, kind, job, pose=(snap.ego.x, snap.ego.y, snap.ego.yaw),
                                      static_version=snap.static_version, grid=grid)

    def _standing_traffic(self, snap: Snapshot) -> ShapeSet:
        """The vehicles standing still (:func:`recovery.standing`) within 15 m of the ego, grown by
        ``recovery.STANDING_SIDE_M`` a side: the way out planned around them keeps its margin beyond
        the distance at which the manoeuvre would hand the car back for them (recovery._traffic_near)."""
        mv, ego = snap.moving, snap.ego
        if not mv.n:
            return mv
        keep = recovery.standing(mv) & mv.near((ego.x, ego.y), 15.0)
        if not keep.any():
            return mv.subset(keep)
        grow = 2.0 * recovery.STANDING_SIDE_M
        rects = [Rect(float(c[0]), float(c[1]), float(d[0]), float(d[1]) + grow, float(d[2]) + grow, id=str(i))
                 for i, c, d in zip(np.asarray(mv.ids)[keep], mv.centre[keep], rect_dims(mv.subset(keep)))]
        return ShapeSet.from_shapes(rects)

    def _replan(self, snap: Snapshot) -> bool:
        """Ask for a route from where the ego is (:meth:`_request`); True when the route changed in
        this step (only with ``planner.replan_latency_steps = 0``: else :meth:`_take_route` adopts it)."""
        if not self._request(snap, "route", False):
            return False
        return self._take_route(snap)

    def _take_route(self, snap: Snapshot) -> bool:
        """Adopt a replanned route whose step has come; keep the old route when none was found
        (the ego may sit inside the inflated raster; the local planner still works). True when
        the route changed."""
        job = self.replanner.due(self._steps, "route")
        if job is None:
            return False
        try:
            route, grid_route = self.replanner.result(job)
            self._adopt(route, grid_route, job.info["grid"])
        except NoPathError as exc:
            log.info("replanning failed, keeping the route: %s", exc)
            if not self._joined(snap):
                self.no_passage = str(exc)
            return False
        if job.info["static_version"] != self._static_version and self._route_blocked():
            self._request(snap, "route", False)   # the map changed while it was planned
        return True

    def _route_blocked(self) -> bool:
        """Whether the rest of the route (beyond the ego's cell) now crosses a blocked cell."""
        assert self.route is not None and self.grid is not None
        step = 0.5 * self.grid.spec.cell
        s = np.arange(self.follower.s + 2.0 * self.grid.spec.cell, self.route.length_m - step, step)
        if len(s) == 0:
            return False
        pts = np.array([self.route.point_at(float(v)) for v in s])
        rc = self.grid.spec.to_cell(pts)
        ok = self.grid.spec.inside(rc)
        blocked = self.grid.blocked
        before = self._blocked_at_plan
        if before is not None and before.shape == blocked.shape:
            # only cells blocked since the route was planned: a drivable route may pass cells the coarse
            # raster already called lethal (it was planned on the exact footprint)
            blocked = blocked & ~before
        return bool((~ok).any() or blocked[rc[ok, 0], rc[ok, 1]].any())

    # -- one control step ----------------------------------------------------
    def step(self, snap: Snapshot) -> Command:
        """One control period: keep the map and route current, then the recovery manoeuvre or the
        local planner and its safety filter. The trace's ``replan_wait_ms``: how long the step
        waited for the replan worker (:meth:`Replanner.pace`)."""
        if self.route is None:
            self.prepare(snap)
        self._steps += 1
        self.replanner.waited_s = 0.0
        self.replanner.pace(self._steps)
        cmd = self._step(snap)
        cmd.trace.extra["replan_wait_ms"] = 1e3 * self.replanner.waited_s
        return cmd

    def _step(self, snap: Snapshot) -> Command:
        veh = self._vehicle(snap)
        ego = snap.ego
        replanned, dev = self._keep_route(snap)
        assert self.field is not None and self.grid is not None and self.adapter is not None
        fol = self.follower
        assert fol.route is not None   # prepare() planned one
        target = fol.target(ego, self.grid, self.field)
        snap = self._gap_hold(snap)
        if self.gaps.decision is not None and self.gaps.decision.wait:
            # held before a pass: aim at the wait point in the own lane, not round the blockage
            target = fol.route.point_at(max(self.gaps.hold_s() - 1.0, fol.s))
        elif self.gaps.current is not None and fol.s >= self.gaps.current.s_in - 2.0 * ego.length:
            target = self._pass_target(ego, target)
        moving, traffic = self._moving(snap)
        if self._recover(snap, traffic):
            replanned = True
        if self.recovery.state in (BACKUP, TRACK, PLAN):
            manoeuvre_step = recovery.hold_step if self.recovery.state == PLAN else recovery.backup_step
            cmd = manoeuvre_step(self.recovery, snap, moving, self.fixed, fol.s, replanned)
            if cmd is not None:
                return cmd
        mdims = rect_dims(moving)
        ev = self._window(snap, moving, mdims, target, veh)
        scored = self.local.score(LocalInput(snap, ev, traffic, fol.route, fol.s, target, np.asarray(self.fixed),
                                             self.adapter, self.rng, self.cfg, veh))
        self.last_evaluation = (ev, np.asarray(scored.weights))   # for analysis (G over the window)
        k = safety.select(ev, scored.scores, snap, moving, veh, self.cfg.dwa.verify_candidates)
        braking = k < 0
        if braking:
            v, w = safety.emergency(ev, snap, moving, mdims, veh, self.field, self.cfg.dwa)
        else:
            v, w = float(ev.v[k]), float(ev.w[k])
        x, y, yaw = dwa.arc_pose(ego.x, ego.y, ego.yaw, v, w, snap.dt)
        osc = self.guard.record(w, fol.s)
        return Command(v, w, x, y, yaw, self._trace(ev, scored, braking, osc, replanned, target, dev))

    def _gap_hold(self, snap: Snapshot) -> Snapshot:
        """The snapshot with the gap keeper's hold (planning/oncoming.py) among its virtual obstacles:
        before a pass through the oncoming lane without a gap in the oncoming traffic, the ego
        stands in its own lane as at a stop line (the recovery then does not count it as stalled)."""
        ego, fol = snap.ego, self.follower
        assert fol.route is not None
        line = self.gaps.hold(fol.route, snap.lanes, snap.moving, fol.s, ego.v, ego.length, 0.5 * ego.width,
                              snap.speed_limit_mps, self.cfg.traffic.sight_m,
                              (ego.x, ego.y, ego.yaw), snap.static)
        if line is None:
            return snap
        held = ShapeSet.from_shapes([line])
        return replace(snap, virtual=snap.virtual.concat(held) if snap.virtual.n else held,
                       speed_limit_mps=min(snap.speed_limit_mps, max(self.gaps.speed_cap(fol.s, ego.length), 1.0)))

    def _pass_target(self, ego, target: tuple[float, float]) -> tuple[float, float]:
        """The look-ahead point during a pass through the oncoming lane: the farthest route point (up to
        the follower's) to which the straight line keeps ``dwa.dist_threshold_m`` beside the car, the point
        shifted across the route by up to 1.5 m where that finds one (a lateral offset from the route, as
        Autoware's avoidance shifts its lane-following path). Aiming past the parked car's corner made the
        DWA cut it and creep by at 0.3 m; the route itself, pulled towards the own lane by the lane costs,
        passes the first parked car's corner with as little as 0.24 m."""
        assert self.field is not None and self.route is not None and self._veh is not None
        need = 0.5 * self._veh.width_m + self.cfg.dwa.dist_threshold_m + 0.05
        s_t, _ = self.route.project(target, self.follower.s)
        u = np.linspace(0.0, 1.0, 24)[1:]
        shifts = np.array([0.0, 0.25, -0.25, 0.5, -0.5, 0.75, -0.75, 1.0, -1.0, 1.5, -1.5])
        while s_t > self.follower.s + 3.0:
            a = np.asarray(self.route.point_at(s_t))
            b = np.asarray(self.route.point_at(s_t + 0.5))
            t = (b - a) / max(float(np.hypot(*(b - a))), 1e-9)
            pts = a[None, :] + shifts[:, None] * np.array([-t[1], t[0]])[None, :]         # (O, 2)
            chords = np.stack([ego.x + u[None, :] * (pts[:, None, 0] - ego.x),
                               ego.y + u[None, :] * (pts[:, None, 1] - ego.y)], -1)      # (O, U, 2)
            ok = self.field.lookup(chords).min(axis=1) >= need
            if ok.any():
                px, py = pts[int(np.argmax(ok))]
                return float(px), float(py)
            s_t -= 0.5
        return self.route.point_at(s_t)

    def _keep_route(self, snap: Snapshot) -> tuple[bool, float]:
        """Adopt a replanned route that is due, rebuild the map when the static obstacles changed
        (replanning when they block the route), replan when the ego strayed from the route, and
        advance the progress. Whether the route changed, and the ego's distance from it [m]."""
        ego = snap.ego
        replanned = self._take_route(snap)
        if snap.static_version != self._static_version:
            self._build_map(snap)
            if self._route_blocked():
                if self._grid_unresolved is None and registry.grid_planner(self.cfg.planner.global_planner) \
                        and not self._joined(snap):
                    # a grid route cannot be found on this map: say so now (the caller may grow the
                    # area) rather than after a replan's search
                    self.no_passage = "the goal is not reachable on the inflated raster"
                else:
                    replanned = self._replan(snap)
        fol = self.follower
        s, dev = fol.project((ego.x, ego.y))
        if dev > self.cfg.planner.replan_deviation_m and self._replan(snap):
            replanned = True
            s, dev = fol.project((ego.x, ego.y), from_progress=False)
        fol.advance(s)
        return replanned, dev

    def _moving(self, snap: Snapshot) -> tuple[ShapeSet, ShapeSet]:
        """The moving obstacles the local planner sees (vehicles near enough to matter, and the
        rules' stop lines as standing obstacles), and the vehicles alone (what the weight colony
        senses and recovery waits for)."""
        ego = snap.ego
        moving = snap.moving.subset(snap.moving.near((ego.x, ego.y), ego.v * self.cfg.dwa.predict_time_s + 60.0)) \
            if snap.moving.n else snap.moving
        traffic = moving
        if snap.virtual.n:   # rules hook: stop lines are standing obstacles to the local planner
            moving = moving.concat(snap.virtual) if moving.n else snap.virtual
        return moving, traffic

    def _window(self, snap: Snapshot, moving: ShapeSet, mdims: np.ndarray, target: tuple[float, float],
                veh) -> dwa.Evaluation:
        """The DWA's evaluation of the dynamic window under the route's speed caps, restricted to the
        admissible candidates the oscillation guard allows (all admissible ones if it allows none)."""
        cfg, ego = self.cfg, snap.ego
        assert self.field is not None
        L, W = ego.length, ego.width
        here = np.array([[[ego.x, ego.y, ego.yaw]]])
        # static obstacles the rollouts can reach, measured exactly where the raster bound is in doubt
        reach = abs(ego.v) * cfg.dwa.predict_time_s + ego.length + cfg.dwa.clearance_cap_m + 5.0
        near_static = snap.static.subset(snap.static.near((ego.x, ego.y), reach)) if snap.static.n else snap.static
        c_now = float(dwa.exact_static_clearance(self.field, near_static, here[0], L, W)[0])
        if moving.n:
            c_now = min(c_now, float(dwa.moving_clearance(moving, mdims, here, np.zeros(1), L, W,
                                                          cfg.dwa.clearance_cap_m)[0, 0]))
        # the route's caps (bends, narrow passages, the goal) and the rules hook: the lane's speed limit
        v_cap = min(self.follower.speed_cap(ego, snap.goal, veh, self.field), snap.speed_limit_mps)
        dcfg = cfg.dwa
        if self.gaps.passing(self.follower.s, ego.length):
            # in a pass the gap keeper has found the time to finish: a rollout's end pose held still for
            # moving_hold_s in the oncoming lane is a stop the car will not make, and holding it made every
            # fast candidate inadmissible against an oncoming car 60 m off, so the car crept in its lane
            dcfg = replace(dcfg, moving_hold_s=min(dcfg.moving_hold_s, cfg.traffic.pass_moving_hold_s))
        ev = dwa.evaluate(ego, self.field, moving, mdims, target, snap.dt, veh, dcfg, cfg.dwa.heading_time_s, c_now,
                          v_cap if math.isfinite(v_cap) else None, min_clearance=cfg.map.min_clearance_m,
                          obstacles=near_static)
        allowed = self.guard.allowed(ev.w)
        if not (ev.admissible & allowed).any():
            allowed = np.ones_like(allowed)
        return ev.restricted(ev.admissible & allowed)

    def _trace(self, ev: dwa.Evaluation, scored: Scored, braking: bool, osc: bool, replanned: bool,
               target: tuple[float, float], dev: float) -> StepTrace:
        """The step's record: the colony's adaptation (when there was one), the window, the decision."""
        assert self.adapter is not None
        ad = scored.adaptation
        tau_levels, tau_max = self.adapter.summary()
        return StepTrace(
            dense=bool(ad.dense) if ad else False,
            n_sensed=ad.n_sensed if ad else 0,
            weights=tuple(float(x_) for x_ in scored.weights),  # type: ignore[arg-type]
            gap_m=ad.gap_m if ad else math.nan,
            gap_passable=ad.gap_passable if ad else False,
            reward=ad.reward if ad else 0.0,
            tau_best_levels=tau_levels, tau_max=tau_max,
            n_candidates=len(ev.v), n_admissible=int(ev.admissible.sum()),
            braking=braking, oscillation=osc, replanned=replanned, target=target,
            extra={"adapted": bool(ad.adapted) if ad else False, "route_s_m": self.follower.s, "route_dev_m": dev,
                   "recovery": self.recovery.state, "wait": self._wait_reason()},
        )

    def _wait_reason(self) -> str:
        """``gap:<vehicle>`` while the gap keeper holds the ego for that oncoming vehicle, else ""."""
        dec = self.gaps.decision
        return f"gap:{dec.blocker or 'oncoming'}" if dec is not None and dec.wait else ""

    # -- recovery --------------------------------------------------------------
    def _recover(self, snap: Snapshot, traffic: ShapeSet) -> bool:
        """Advance the recovery state machine (planning/recovery.py); True when it replanned.

        An attempt asks the replanner for a drivable route from the pose with reverse (the car
        holds still, ``plan``, until it is adopted ``planner.replan_latency_steps`` later)."""
        rec, ego = self.recovery, snap.ego
        job = self.replanner.due(self._steps, "recovery")
        if job is not None:
            return self._start_recovery(snap, traffic, job)
        rec.end_wait(snap.time_s)
        held = bool(snap.virtual.n) and bool(snap.virtual.near((ego.x, ego.y), ego.length + 10.0).any())
        if not rec.stalled(snap.time_s, self.follower.s, ego.v, held):
            return False
        if self._traffic_in_the_way(snap, traffic) and rec.start_wait(snap.time_s, snap.dt):
            log.info("t=%.1f s: stalled with traffic near: waiting", snap.time_s)
            return False
        if self.replanner.busy:     # a route replan is on its way: it may end the stall
            return False
        if not rec.attempt():
            rec.reason = rec.reason or "no progress"
            log.info("t=%.1f s: recovery gave up after %d attempts (%s)", snap.time_s, rec.attempts, rec.reason)
            return False
        self._request(snap, "recovery", True)
        rec.start_plan()
        job = self.replanner.due(self._steps, "recovery")   # latency 0: planned in this step
        return self._start_recovery(snap, traffic, job) if job is not None else False

    def _traffic_in_the_way(self, snap: Snapshot, traffic: ShapeSet) -> bool:
        """Whether waiting may clear the stall: a vehicle *moving* (over 0.5 m/s) within
        ``recovery.wait_near_m`` of the car and within a car's width of the route's next
        ``wait_near_m``. A car passing in a far lane does not block the way, and one standing
        still (it may be waiting for the ego, SUMO's drivers brake for the ego's body:
        sim/footprint.py) will not clear it by waiting: both only delayed the attempt."""
        rec, ego = self.recovery, snap.ego
        if not traffic.n:
            return False
        moving = (np.hypot(traffic.vel[:, 0], traffic.vel[:, 1]) > 0.5) & \
            traffic.near((ego.x, ego.y), rec.cfg.wait_near_m + ego.length)
        route = self.follower.route
        if not moving.any() or route is None:
            return bool(moving.any())
        s0 = self.follower.s
        ahead = route.points_at(np.clip(np.arange(s0 - ego.length, s0 + rec.cfg.wait_near_m + ego.length, 0.5),
                                        0.0, route.length_m))
        c = traffic.centre[moving]
        d = np.min(np.hypot(c[:, None, 0] - ahead[None, :, 0], c[:, None, 1] - ahead[None, :, 1]), axis=1)
        return bool((d - traffic.radius[moving] <= ego.width + 0.5).any())

    def _start_recovery(self, snap: Snapshot, traffic: ShapeSet, job: Job) -> bool:
        """The recovery replan's result: start the manoeuvre (True: the route changed), or back up
        straight, or resume following."""
        rec, ego = self.recovery, snap.ego
        x0, y0, yaw0 = job.info["pose"]
        if rec.state != PLAN or math.hypot(ego.x - x0, ego.y - y0) > 0.05 or abs(ego.yaw - yaw0) > 0.01:
            # the local planner took over meanwhile (traffic): the plan's start is gone
            try:
                self.replanner.result(job)
            except NoPathError:
                pass
            if rec.state == PLAN:
                rec.resume(snap.time_s)
            return False
        try:
            route = self.replanner.result(job)
        except NoPathError as exc:
            # too close for the planner's conservative start check (it nearly touches): back up
            # straight, if that is free by exact geometry, and try again from there
            assert self.field is not None
            back = recovery.straight_backup(snap, self.field, traffic)
            if back is None:
                rec.reason = f"no drivable path from the stalled pose, reverse allowed, nor room to back up ({exc})"
                rec.resume(snap.time_s)
                return False
            log.info("t=%.1f s: recovery attempt %d: backing up straight (%s)", snap.time_s, rec.attempts, exc)
            rec.start_backup(back)
            return False
        back, rest = reverse_lead(route)
        self.follower.follow(rest if rest is not None else route)
        self.routes_planned += 1
        log.info("t=%.1f s: recovery attempt %d: replanned from the pose (%.1f m in reverse first)",
                 snap.time_s, rec.attempts, float(arc_lengths(back)[-1]) if len(back) else 0.0)
        # the manoeuvre: the reverse poses, then the first recovery.track_m of the forward ones
        poses, dirs = recovery.manoeuvre(back, rest.poses if rest is not None else None, rec.cfg.track_m,
                                         rest.directions if rest is not None else None)
        if len(poses) > 1:
            rec.start_backup(poses, dirs)
        else:
            rec.resume(snap.time_s)
        return True
