"""The controller: a world snapshot in, a command out; a sequencer of the planning components.

``Controller(cfg, rng).step(snapshot)`` runs, every control period:

1. the costmap (planning/costmap.py: static, inflation and lane layers), rebuilt when the
   static obstacles change (``snapshot.static_version``);
2. the planner server (planning/planners.py): the global route (the colony by default, A*, or
   the Hybrid A* alone), planned at the first step and replanned off the control loop when new
   obstacles block its rest or the ego strays from it; the route follower
   (planning/follower.py) tracks the progress along it and gives the look-ahead target and
   the speed caps of the route ahead;
3. the gap keeper (planning/oncoming.py): a hold before a pass through the oncoming lane
   without a gap in the oncoming traffic, and the abort of a pass a newly seen oncoming vehicle
   makes impossible to complete (the recovery's manoeuvre backs the car into its own lane);
4. the recovery behaviour (planning/recovery.py) when the car stalls (standing in a queue behind a
   vehicle of the traffic is no stall: planning/queue.py): its manoeuvre's command replaces 5;
5. the local controller (planning/control.py, named in sumo_acodwa/registry.py: the DWA with the
   colony's or fixed weights, pure pursuit, MPPI), which ends in the exact-geometry safety
   filter (planning/safety.py); where nothing but leaders in the lane and the next lane's traffic is
   near the route ahead, the cruise step (planning/cruise.py: pure pursuit at the follower's or a
   car-following law's speed, no window evaluation; ``recovery`` "cruise" in the trace)
   takes its place.
"""

from __future__ import annotations

import logging
import math
from dataclasses import replace

import numpy as np

from sumo_acodwa import registry
from sumo_acodwa.config import Config, VehicleConfig
from sumo_acodwa.errors import NoPathError
from sumo_acodwa.geometry import ShapeSet, rect_dims
from sumo_acodwa.planning import dwa
from sumo_acodwa.planning.clearance_field import ClearanceField
from sumo_acodwa.planning.control import ControlInput, LocalController
from sumo_acodwa.planning.costmap import Costmap
from sumo_acodwa.planning.cruise import CRUISE, cruise
from sumo_acodwa.planning.endpoints import fit_endpoints
from sumo_acodwa.planning.follower import route_follower
from sumo_acodwa.planning.oncoming import GapKeeper
from sumo_acodwa.planning.planners import Plan, PlannerServer, PlanRequest, SharedPlan, first_plan
from sumo_acodwa.planning.queue import queue_leader
from sumo_acodwa.planning.recovery import COMMANDING_STATES, Recovery, RecoveryBehaviour
from sumo_acodwa.planning.route import Route
from sumo_acodwa.planning.route_grid import RouteGrid
from sumo_acodwa.planning.world import Command, Snapshot, StepTrace

log = logging.getLogger(__name__)


class Controller:
    """One ego's planning, from snapshot to command (module doc). One instance per run."""

    def __init__(self, cfg: Config, rng: np.random.Generator,
                 plan_box: tuple[float, float, float, float] | None = None) -> None:
        """``plan_box``: the planning area (xmin, ymin, xmax, ymax) [m]; default the drivable area's
        bounds cut to start and goal plus ``map.area_margin_m`` (the caller that has clipped the area
        to the route's corridor passes its bounds)."""
        self.cfg = cfg
        self.rng = rng
        self.costmap = Costmap.of(cfg, plan_box)
        self.server = PlannerServer.of(cfg, registry.global_planner(cfg.planner.global_planner, cfg))
        self.follower = route_follower(cfg)   # the route being followed and the progress along it
        self.gaps = GapKeeper(cfg.traffic)   # waits before a pass through the oncoming lane
        self.queue_waited_s = 0.0            # time stood in queues (planning/queue.py) [s]
        self.behaviour = RecoveryBehaviour(cfg.recovery, self.server, self.costmap, self._follow_recovery,
                                           cfg.traffic if cfg.traffic.gap_acceptance else None)
        self.local: LocalController = registry.local_planner(cfg.planner.local_planner, cfg)
        self.cruise = cruise(cfg)   # the cheap step with nothing near the route ahead (None: off)
        self.first_route: Route | None = None
        self.routes_planned = 0
        self._blocked_at_plan: np.ndarray | None = None   # the route grid's lethal cells when the route was planned
        #: set when the map no longer joins the ego and the goal (vehicles stopped across the route's
        #: corridor: found on a rebuilt map with the route blocked, or by a failed replan), with why; the
        #: caller may grow the planning area (:meth:`set_plan_box`) and clears it
        self.no_passage: str | None = None
        #: the goal the run drives to, set by prepare: the snapshot's, or the nearest spot within the
        #: goal tolerance where the car's body fits (the caller's later snapshots should carry it)
        self.goal: tuple[float, float] | None = None
        self._veh: VehicleConfig | None = None
        self._steps = 0                                                 # control steps so far
        self._shared_plan: SharedPlan | None = None   # the first plan as other egos may share it (held)

    # -- what the caller reads ---------------------------------------------------
    @property
    def field(self) -> ClearanceField | None:
        """The costmap's static layer."""
        return self.costmap.field

    @property
    def grid(self) -> RouteGrid | None:
        """The costmap's route grid (inflation and lane layers)."""
        return self.costmap.grid

    @property
    def route(self) -> Route | None:
        """The route being followed (the follower's)."""
        return self.follower.route

    @property
    def progress(self) -> tuple[int, float]:
        """The route being followed (its number: routes planned so far) and the ego's progress along it [m]."""
        return self.routes_planned, self.follower.s

    @property
    def recovery(self) -> Recovery:
        """The recovery state (``state``, ``attempts``, ``reason``: planning/recovery.py)."""
        return self.behaviour.rec

    @property
    def oscillations(self) -> int:
        """How often the local controller caught itself alternating turn directions."""
        return self.local.oscillations

    @property
    def plan_box(self) -> tuple[float, float, float, float] | None:
        """The planning area in force (set at the first map)."""
        return self.costmap.box

    def set_plan_box(self, plan_box: tuple[float, float, float, float]) -> None:
        """Plan on ``plan_box`` from the next snapshot on (the caller grew the drivable area: the
        snapshot's area and static version change with it). The map is rebuilt on the new box and the
        route, blocked on it, replanned; the colony starts cold (the trail lies on the old grid)."""
        self.costmap.set_box(plan_box)
        self.no_passage = None

    def published_path(self, ahead_m: float) -> np.ndarray | None:
        """The way this car tells the other agents of a fleet it will drive: its route's points ``(N, 2)``
        every metre from 2 m behind its progress to ``ahead_m`` [m] beyond (None before it has a route).
        They predict it along this rather than along the lane SUMO puts it on (sim/scene.py)."""
        route = self.follower.route
        if route is None or route.length_m <= 0.0:
            return None
        s0 = max(self.follower.s - 2.0, 0.0)
        s1 = min(self.follower.s + ahead_m, route.length_m)
        if s1 - s0 < 1.0:
            return None
        return route.points_at(np.append(np.arange(s0, s1, 1.0), s1))

    def vehicle(self, snap: Snapshot) -> VehicleConfig:
        """The vehicle limits for the snapshot's ego size."""
        if self._veh is None or self._veh.length_m != snap.ego.length or self._veh.width_m != snap.ego.width:
            self._veh = replace(self.cfg.vehicle, length_m=snap.ego.length, width_m=snap.ego.width)
        return self._veh

    # -- the first step ------------------------------------------------------------
    def prepare(self, snap: Snapshot) -> Route:
        """Check the endpoints (planning/endpoints.py: the goal may move to where the car's body fits),
        build the costmap and plan the first route (or take the one an ego sharing the costmap planned
        of the same problem: :func:`~sumo_acodwa.planning.planners.first_plan`)."""
        veh = self.vehicle(snap)
        snap = fit_endpoints(snap, self.cfg.planner.goal_tolerance_m, self.cfg.map.min_clearance_m)
        self.goal = snap.goal
        self.costmap.build(snap, veh)
        assert self.field is not None and self.grid is not None
        self.server.check_passage(snap, self.field, self.grid, veh)
        plan, self._shared_plan = first_plan(self.server, PlanRequest(snap, self.field, self.grid, veh, self.rng),
                                             self.cfg, self.costmap.shared_plans())
        self._adopt(plan, self.grid)
        assert self.route is not None
        return self.route

    def _adopt(self, plan: Plan, grid: RouteGrid) -> None:
        """Make ``plan`` (planned on ``grid``) the one followed."""
        self.follower.follow(plan.route)
        self.server.adopt(plan)
        self._blocked_at_plan = grid.blocked   # a grid's cells are never changed (a rebuild makes a new grid)
        self.routes_planned += 1
        if self.first_route is None:
            self.first_route = plan.route

    def _follow_recovery(self, route: Route) -> None:
        """The recovery's way on is the route followed (its grid route and warm start stay)."""
        self.follower.follow(route)
        self.routes_planned += 1

    # -- one control step ----------------------------------------------------------
    def step(self, snap: Snapshot) -> Command:
        """One control period: keep the map and route current, then the recovery manoeuvre or the
        local controller. The trace's ``replan_wait_ms``: how long the step waited for the replan worker
        (:meth:`Replanner.pace`)."""
        if self.route is None:
            self.prepare(snap)
        self._steps += 1
        rp = self.server.replanner
        rp.waited_s = 0.0
        rp.pace(self._steps)
        cmd = self._step(snap)
        return replace(cmd, trace=replace(cmd.trace, replan_wait_ms=1e3 * rp.waited_s))

    def _step(self, snap: Snapshot) -> Command:
        veh = self.vehicle(snap)
        ego, fol = snap.ego, self.follower
        replanned, dev = self._keep_route(snap, veh)
        assert self.field is not None and self.grid is not None and fol.route is not None
        need = 0.5 * veh.width_m + self.cfg.dwa.dist_threshold_m + 0.05   # the pass's line keeps the threshold
        rec = self.behaviour.rec
        k_max = math.tan(veh.max_steer_rad) / veh.wheelbase_m if veh.curvature_limit else veh.w_max_radps
        snap, target = self.gaps.step(snap, fol.route, fol.s, fol.target(ego, self.grid, self.field), self.field, need,
                                      back_mps=rec.cfg.backup_speed_mps, k_max=k_max,
                                      idle=rec.state not in COMMANDING_STATES)
        back = self.gaps.take_return()
        if back is not None and len(back) > 1 and rec.state not in COMMANDING_STATES:
            # an aborted pass: the recovery's manoeuvre backs the car into its own lane (it yields to traffic)
            log.info("t=%.1f s: pass aborted for %s: backing %.1f m into the own lane", snap.time_s,
                     self.gaps.abort, 0.1 * (len(back) - 1))
            rec.start_backup(back)
        moving, traffic = self._moving(snap)
        wait = self.gaps.wait_reason() or self._queue_wait(snap, traffic)
        cmd = self.behaviour.step(snap, moving, traffic, fol, self._steps, veh, self.rng, replanned,
                                  queued=wait.startswith("queue:"))
        replanned |= self.behaviour.route_changed
        if cmd is not None:
            return replace(cmd, trace=replace(cmd.trace, wait=(self.gaps.abort and self.gaps.wait_reason()) or cmd.trace.wait))
        # static obstacles the rollouts can reach, measured exactly where the raster bound is in doubt
        reach = abs(ego.v) * self.cfg.dwa.predict_time_s + ego.length + self.cfg.dwa.clearance_cap_m + 5.0
        near_static = snap.static.subset(snap.static.near((ego.x, ego.y), reach)) if snap.static.n else snap.static
        # the route's caps (bends, narrow passages, the goal) and the rules hook: the lane's speed limit
        v_cap = min(fol.speed_cap(ego, snap.goal, veh, self.field), snap.speed_limit_mps)
        # no pass through the oncoming lane within the gap keeper's look: the car keeps to its own lanes
        keep_lane = self.cfg.traffic.gap_acceptance and self.gaps.current is None
        inp = ControlInput(snap, moving, rect_dims(moving), traffic, near_static, self.field, fol.route, fol.s,
                           target, v_cap, self.gaps.passing(fol.s, ego.length), veh, self.rng, keep_lane)
        # cruising (planning/cruise.py): nothing near the route ahead but leaders and the next lane's traffic
        res = self.cruise.step(inp) if self.cruise is not None and not inp.passing and not self.gaps.wait_reason() \
            and dev <= self.cfg.cruise.max_deviation_m else None
        state = self.behaviour.state if res is None else CRUISE
        if res is None:
            res = self.local.compute(inp)
        x, y, yaw = dwa.arc_pose(ego.x, ego.y, ego.yaw, res.v, res.w, snap.dt)
        return Command(res.v, res.w, x, y, yaw, StepTrace(res.record, res.braking, replanned, target, fol.s, dev,
                                                          state, wait))

    def _queue_wait(self, snap: Snapshot, traffic: ShapeSet) -> str:
        """``queue:<vehicle>`` while the ego stands in a queue behind that vehicle (planning/queue.py),
        within ``recovery.queue_wait_max_s`` of such waits in all; else ""."""
        rc = self.cfg.recovery
        if self.queue_waited_s >= rc.queue_wait_max_s or self.follower.route is None:
            return ""
        leader = queue_leader(self.follower.route, self.follower.s, snap.ego, traffic, rc.queue_gap_m)
        if not leader:
            return ""
        self.queue_waited_s += snap.dt
        return f"queue:{leader}"

    def _keep_route(self, snap: Snapshot, veh: VehicleConfig) -> tuple[bool, float]:
        """Adopt a replanned route that is due, rebuild the costmap when the static obstacles changed
        (replanning when they block the route), replan when the ego strayed from the route, and
        advance the progress. Whether the route changed, and the ego's distance from it [m]."""
        ego, fol, cm = snap.ego, self.follower, self.costmap
        replanned = self._take_route(snap)
        if cm.stale(snap):
            cm.build(snap, veh)
            assert self.grid is not None and fol.route is not None
            if cm.route_blocked(fol.route, fol.s, self._blocked_at_plan):
                if self.server.unresolved is None and registry.grid_planner(self.cfg.planner.global_planner) \
                        and not self.server.joined(snap, self.grid):
                    # a grid route cannot be found on this map: say so now (the caller may grow the
                    # area) rather than after a replan's search
                    self.no_passage = "the goal is not reachable on the inflated raster"
                else:
                    replanned = self._replan(snap, veh)
        s, dev = fol.project((ego.x, ego.y))
        if dev > self.cfg.planner.replan_deviation_m and self._replan(snap, veh):
            replanned = True
            s, dev = fol.project((ego.x, ego.y), from_progress=False)
        fol.advance(s)
        return replanned, dev

    def _replan(self, snap: Snapshot, veh: VehicleConfig) -> bool:
        """Ask for a route from where the ego is (:meth:`_request`); True when the route changed in this
        step (only with ``planner.replan_latency_steps = 0``: else :meth:`_take_route` adopts it)."""
        if not self._request(snap, veh):
            return False
        return self._take_route(snap)

    def _request(self, snap: Snapshot, veh: VehicleConfig) -> bool:
        """Ask the planner server for a route from where the ego is, on a random stream spawned from the
        run's (the run's own stream is not consumed); False while one is pending."""
        if self.server.busy:
            return False
        assert self.field is not None and self.grid is not None
        return self.server.request_route(self._steps, PlanRequest(snap, self.field, self.grid, veh,
                                                                  self.rng.spawn(1)[0]))

    def _take_route(self, snap: Snapshot) -> bool:
        """Adopt a replanned route whose step has come; keep the old route when none was found
        (the ego may sit inside the inflated raster; the local controller still works). True when
        the route changed."""
        job = self.server.due(self._steps, "route")
        if job is None:
            return False
        try:
            self._adopt(self.server.result(job), job.info["grid"])
        except NoPathError as exc:
            log.info("replanning failed, keeping the route: %s", exc)
            assert self.grid is not None
            if not self.server.joined(snap, self.grid):
                self.no_passage = str(exc)
            return False
        assert self.route is not None
        if job.info["static_version"] != self.costmap.version and \
                self.costmap.route_blocked(self.route, self.follower.s, self._blocked_at_plan):
            self._request(snap, self.vehicle(snap))   # the map changed while it was planned
        return True

    def _moving(self, snap: Snapshot) -> tuple[ShapeSet, ShapeSet]:
        """The moving obstacles the local controller sees (vehicles near enough to matter, and the
        rules' stop lines as standing obstacles), and the vehicles alone (what the weight colony
        senses and recovery waits for)."""
        ego = snap.ego
        moving = snap.moving.subset(snap.moving.near((ego.x, ego.y), ego.v * self.cfg.dwa.predict_time_s + 60.0)) \
            if snap.moving.n else snap.moving
        traffic = moving
        if snap.virtual.n:   # rules hook: stop lines are standing obstacles to the local controller
            moving = moving.concat(snap.virtual) if moving.n else snap.virtual
        return moving, traffic
