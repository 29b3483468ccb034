"""The controller: a world snapshot in, a command out.

``Controller(cfg, rng).step(snapshot)`` runs, every control period:

1. the raster map (clearance field and route grid), rebuilt when the static
   obstacles change (``snapshot.static_version``);
2. the global route (ACO by default, or A*), planned at the first step and
   replanned when new obstacles block its rest or the ego strays from it;
3. the local planner: the DWA over the dynamic window, with fixed weights
   (``dwa``) or weights adapted by the ant colony in dense areas (``aco-dwa``);
4. exact-geometry verification of the best candidates; maximum braking when
   nothing admissible passes.
"""

from __future__ import annotations

import logging
import math
from dataclasses import replace

import numpy as np

from sumo_acodwa.config import Config, weight_set
from sumo_acodwa.errors import GoalError, NoPathError
from sumo_acodwa.geometry import ShapeSet
from sumo_acodwa.planning import dwa
from sumo_acodwa.planning.astar import reachable
from sumo_acodwa.planning.grid import ClearanceField, RouteGrid
from sumo_acodwa.planning.recovery import BACKUP, TRACK, Recovery
from sumo_acodwa.planning.route import (Route, arc_lengths, drivable_route, narrowest_gap, plan_route, reverse_lead,
                                        snap_free)
from sumo_acodwa.planning.weights import WeightAdapter, sense
from sumo_acodwa.planning.world import Command, Snapshot, StepTrace

log = logging.getLogger(__name__)


def rect_dims(shapes: ShapeSet) -> np.ndarray:
    """(yaw, length, width) ``(n, 3)`` of each obstacle: exact for rectangles, a bounding square otherwise."""
    out = np.zeros((shapes.n, 3))
    out[:, 1] = out[:, 2] = 2.0 * shapes.radius
    for p, k in enumerate(shapes.part_owner):
        v = shapes.verts[p]
        if np.sum(shapes.part_owner == k) == 1 and len(np.unique(v.round(9), axis=0)) == 4:
            fl, rl, rr = v[0], v[1], v[2]
            out[k] = (math.atan2(fl[1] - rl[1], fl[0] - rl[0]), math.dist(fl, rl), math.dist(rl, rr))
    return out


def planning_bbox(area_bounds: tuple[float, float, float, float], start: tuple[float, float],
                  goal: tuple[float, float], margin: float) -> tuple[float, float, float, float]:
    """The drivable area's bounds cut to start and goal plus a margin [m]."""
    x0 = max(area_bounds[0], min(start[0], goal[0]) - margin)
    y0 = max(area_bounds[1], min(start[1], goal[1]) - margin)
    x1 = min(area_bounds[2], max(start[0], goal[0]) + margin)
    y1 = min(area_bounds[3], max(start[1], goal[1]) + margin)
    return x0, y0, x1, y1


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
        self.route: Route | None = None
        self.first_route: Route | None = None
        self.routes_planned = 0
        self._static_version: int | None = None
        self._blocked_at_plan: np.ndarray | None = None   # the route grid's lethal cells when the route was planned
        self._grid_unresolved: str | None = None   # why the route raster alone found no way (see _check_passage)
        self._bbox: tuple[float, float, float, float] | None = plan_box
        self._field_cache: dict = {}   # road edge and per-obstacle patches, reused across rebuilds
        self._s = 0.0
        self._veh = None
        self.guard = dwa.OscillationGuard(cfg.dwa)
        self.last_evaluation: tuple[dwa.Evaluation, np.ndarray] | None = None
        self.adapter: WeightAdapter | None = None
        self.recovery = Recovery(cfg.recovery)
        self._grid_route: Route | None = None

    # -- map and route -------------------------------------------------------
    def _vehicle(self, snap: Snapshot):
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
    def plan_box(self) -> tuple[float, float, float, float] | None:
        """The planning area in force (set at the first map)."""
        return self._bbox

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
        self._build_map(snap)
        self._check_passage(snap)
        self.adapter = WeightAdapter(self.cfg.adapt, veh, self.cfg.map.puff_radius_m, self.fixed,
                                     self.cfg.dwa.dist_threshold_m)
        self._plan(snap)
        assert self.route is not None
        return self.route

    def _check_passage(self, snap: Snapshot) -> None:
        """Bad input when no way keeps the hard minimum clearance: say where the narrowest gap of the
        best way is and what it leaves (a gap a car cannot pass is a property of the field).

        The coarse route raster (0.5 m cells) cannot resolve a gap within about a cell of the
        minimum; where it finds no way but the fine field's narrowest gap still leaves the minimum,
        the route comes from the Hybrid A* alone (``self._grid_unresolved``) instead of a refusal."""
        assert self.grid is not None and self._veh is not None
        self._grid_unresolved = None
        try:
            s = snap_free(self.grid, (snap.ego.x, snap.ego.y), 5.0, "start", (snap.ego.x, snap.ego.y), snap.goal)
            g = snap_free(self.grid, snap.goal, 5.0, "goal", (snap.ego.x, snap.ego.y), snap.goal)
            if reachable(self.grid, s, g):
                return
        except NoPathError:
            pass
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

    def _build_map(self, snap: Snapshot) -> None:
        m = self.cfg.map
        cap = max(self.cfg.dwa.clearance_cap_m, self.comfort_m) + 2 * m.field_cell_m
        if self._bbox is None:  # the planning area is fixed by the start and the goal
            self._bbox = planning_bbox(snap.area.bounds(), (snap.ego.x, snap.ego.y), snap.goal, m.area_margin_m)
        self.field = ClearanceField.build(snap.area, snap.static, m.field_cell_m, cap, self._bbox, self._field_cache)
        pl = self.cfg.planner
        # on a road with lanes, the road edge costs only within the distance threshold of the car's side
        edge_comfort = None if snap.lanes is None else 0.5 * self._veh.width_m + self.cfg.dwa.dist_threshold_m
        self.grid = RouteGrid.from_field(self.field, m.route_cell_m, self.inflation_m, self.comfort_m, m.cost_scale,
                                         snap.lanes, pl.wrong_way_cost, pl.off_route_cost, edge_comfort)
        self._static_version = snap.static_version

    def _plan(self, snap: Snapshot, reverse: bool = False) -> None:
        """The grid route (ACO or A*), made drivable by the Hybrid A* refinement (``planner.refine``);
        ``planner.global_planner = "hybrid-astar"`` plans with the Hybrid A* alone."""
        assert self.grid is not None
        pl = self.cfg.planner
        ego = snap.ego
        grid_route = None
        if pl.global_planner != "hybrid-astar":
            try:
                grid_route = plan_route(self.grid, (ego.x, ego.y), snap.goal, pl.global_planner, self.cfg.aco,
                                        self.rng)
            except NoPathError:
                if self._grid_unresolved is None:
                    raise
        route = grid_route
        if pl.refine == "hybrid" or grid_route is None:
            try:
                route = self._drivable(snap, grid_route, reverse)
            except NoPathError as exc:
                if grid_route is None:
                    if self._grid_unresolved is not None:   # the gap is wide enough, the car cannot line up
                        raise NoPathError((ego.x, ego.y), snap.goal, self._grid_unresolved
                                          + "; no kinematic path through it for the turning radius") from exc
                    raise
                log.info("no drivable path along the grid route (%s); following its waypoints", exc)
        assert route is not None
        self.route, self._grid_route = route, grid_route
        self._blocked_at_plan = self.grid.blocked.copy()
        self.routes_planned += 1
        if self.first_route is None:
            self.first_route = self.route
        self._s = 0.0

    def _drivable(self, snap: Snapshot, grid_route: Route | None, reverse: bool) -> Route:
        """Hybrid A* from the ego's pose and heading: in the grid route's corridor first, then (the
        corridor may cut off the only way to line up with a gap) guided by it but unbounded."""
        cfg, ego = self.cfg, snap.ego
        assert self.field is not None
        veh = self._vehicle(snap)
        pose = (ego.x, ego.y, ego.yaw)
        near = snap.static.subset(snap.static.near((ego.x, ego.y), 10.0)) if snap.static.n else snap.static
        c_now = float(dwa.exact_static_clearance(self.field, near, np.array([pose]), ego.length, ego.width)[0])
        # a car already closer than the margin (creeping) may keep what it has
        margin = min(cfg.map.min_clearance_m, max(0.0, c_now - 0.02))
        hcfg = cfg.hybrid
        if snap.lanes is not None:
            # on a road with lanes the clearance cost ends at the distance threshold: a car centred in
            # a 3.2 m lane (0.7 m to the edge) is not pushed onto the centre line
            hcfg = replace(hcfg, clearance_reach_m=min(hcfg.clearance_reach_m,
                                                       max(cfg.dwa.dist_threshold_m - margin, 0.0)))

        def plan(route: Route | None, corridor_m: float) -> Route:
            return drivable_route(route, self.field, snap.static, pose, snap.goal, ego.length, ego.width, veh,
                                  hcfg, margin, corridor_m, cfg.planner.goal_tolerance_m, reverse,
                                  lanes=snap.lanes, wrong_way_cost=cfg.planner.wrong_way_cost,
                                  off_route_cost=cfg.planner.off_route_cost)

        if grid_route is None:
            return plan(None, math.inf)
        try:
            return plan(grid_route, cfg.planner.refine_corridor_m)
        except NoPathError as exc:
            log.info("no drivable path in the grid route's corridor (%s); Hybrid A* guided by it", exc)
        # the corridor may cut off the only way to line up with a gap: unbounded, still guided
        return plan(grid_route, math.inf)

    def _replan(self, snap: Snapshot) -> bool:
        """Plan again from where the ego is; keep the old route when no route is found from
        there (the ego may sit inside the inflated raster; the local planner still works)."""
        old, s_old = self.route, self._s
        try:
            self._plan(snap)
        except NoPathError as exc:
            log.info("replanning failed, keeping the route: %s", exc)
            self.route, self._s = old, s_old
            return False
        return True

    def _route_blocked(self) -> bool:
        """Whether the rest of the route (beyond the ego's cell) now crosses a blocked cell."""
        assert self.route is not None and self.grid is not None
        step = 0.5 * self.grid.spec.cell
        s = np.arange(self._s + 2.0 * self.grid.spec.cell, self.route.length_m - step, step)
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
        cfg = self.cfg
        if self.route is None:
            self.prepare(snap)
        veh = self._vehicle(snap)
        ego = snap.ego
        replanned = False
        if snap.static_version != self._static_version:
            self._build_map(snap)
            if self._route_blocked():
                replanned = self._replan(snap)
        assert self.route is not None and self.field is not None and self.adapter is not None
        s, dev = self.route.project((ego.x, ego.y), self._s)
        if dev > cfg.planner.replan_deviation_m and self._replan(snap):
            replanned = True
            s, dev = self.route.project((ego.x, ego.y), None)
        self._s = max(self._s, s)
        target = self._target(ego)

        moving = snap.moving.subset(snap.moving.near((ego.x, ego.y), ego.v * cfg.dwa.predict_time_s + 60.0)) \
            if snap.moving.n else snap.moving
        traffic = moving     # what the weight colony senses: vehicles, not the rules' stop lines
        if snap.virtual.n:   # rules hook: stop lines are standing obstacles to the local planner
            moving = moving.concat(snap.virtual) if moving.n else snap.virtual
        if self._recover(snap, traffic):
            replanned = True
        if self.recovery.state in (BACKUP, TRACK):
            cmd = self._backup_step(snap, moving, replanned)
            if cmd is not None:
                return cmd
        mdims = rect_dims(moving)
        L, W = ego.length, ego.width
        fp, sp = dwa.footprint_points(L, W, cfg.dwa.footprint_spacing_m)
        here = np.array([[[ego.x, ego.y, ego.yaw]]])
        # static obstacles the rollouts can reach, measured exactly where the raster bound is in doubt
        reach = abs(ego.v) * cfg.dwa.predict_time_s + ego.length + cfg.dwa.clearance_cap_m + 5.0
        near_static = snap.static.subset(snap.static.near((ego.x, ego.y), reach)) if snap.static.n else snap.static
        c_now = float(dwa.exact_static_clearance(self.field, near_static, here[0], L, W)[0])
        if moving.n:
            c_now = min(c_now, float(dwa.moving_clearance(moving, mdims, here, np.zeros(1), L, W,
                                                          cfg.dwa.clearance_cap_m)[0, 0]))
        v_cap = self._corner_speed_cap(ego.v)
        v_cap = min(v_cap, snap.speed_limit_mps)   # rules hook: the lane's speed limit
        if cfg.dwa.approach_decel_mps2 > 0:
            dg = max(0.0, math.hypot(snap.goal[0] - ego.x, snap.goal[1] - ego.y) - cfg.planner.goal_tolerance_m)
            v_cap = min(v_cap, math.sqrt(2.0 * cfg.dwa.approach_decel_mps2 * dg) + 1.0)
        ev = dwa.evaluate(ego.x, ego.y, ego.yaw, ego.v, ego.w, L, W, self.field, moving, mdims, target,
                          snap.dt, veh, cfg.dwa, cfg.dwa.heading_time_s, c_now,
                          v_cap if math.isfinite(v_cap) else None, min_clearance=cfg.map.min_clearance_m,
                          obstacles=near_static)
        allowed = self.guard.allowed(ev.w)
        if not (ev.admissible & allowed).any():
            allowed = np.ones_like(allowed)
        ev = ev.restricted(ev.admissible & allowed)

        if cfg.planner.local_planner == "aco-dwa":
            everything = snap.static.concat(traffic) if traffic.n else snap.static
            sensed = sense(ego.x, ego.y, ego.yaw, everything, cfg.adapt)
            ad = self.adapter.adapt(ev, sensed, ego.x, ego.y, ego.accel, self.rng,
                                    self.route.polyline(self._s, self._s + cfg.adapt.sensor_range_m + 5.0))
            weights = ad.weights
        else:
            ad = None
            weights = np.asarray(self.fixed)

        self.last_evaluation = (ev, np.asarray(weights))   # for analysis (G over the window)
        k = self._select(ev, weights, snap, moving, veh)
        braking = k < 0
        if braking:
            v, w = self._emergency(ev, snap, moving, mdims, veh)
        else:
            v, w = float(ev.v[k]), float(ev.w[k])
        x, y, yaw = dwa.arc_pose(ego.x, ego.y, ego.yaw, v, w, snap.dt)
        osc = self.guard.record(w, self._s)
        tau_levels, tau_max = self.adapter.summary()
        trace = StepTrace(
            dense=bool(ad.dense) if ad else False,
            n_sensed=ad.n_sensed if ad else 0,
            weights=tuple(float(x_) for x_ in weights),  # type: ignore[arg-type]
            gap_m=ad.gap_m if ad else math.nan,
            gap_passable=ad.gap_passable if ad else False,
            reward=ad.reward if ad else 0.0,
            tau_best_levels=tau_levels, tau_max=tau_max,
            n_candidates=len(ev.v), n_admissible=int(ev.admissible.sum()),
            braking=braking, oscillation=osc, replanned=replanned, target=target,
            extra={"adapted": bool(ad.adapted) if ad else False, "route_s_m": self._s, "route_dev_m": dev,
                   "recovery": self.recovery.state},
        )
        return Command(v, w, x, y, yaw, trace)

    # -- recovery --------------------------------------------------------------
    def _recover(self, snap: Snapshot, traffic: ShapeSet) -> bool:
        """Advance the recovery state machine (planning/recovery.py); True when it replanned."""
        rec, ego = self.recovery, snap.ego
        rec.end_wait(snap.time_s)
        held = bool(snap.virtual.n) and bool(snap.virtual.near((ego.x, ego.y), ego.length + 10.0).any())
        if not rec.stalled(snap.time_s, self._s, ego.v, held):
            return False
        if traffic.n and traffic.near((ego.x, ego.y), rec.cfg.wait_near_m + ego.length).any() \
                and rec.start_wait(snap.time_s, snap.dt):
            log.info("t=%.1f s: stalled with traffic near: waiting", snap.time_s)
            return False
        if not rec.attempt():
            rec.reason = rec.reason or "no progress"
            log.info("t=%.1f s: recovery gave up after %d attempts (%s)", snap.time_s, rec.attempts, rec.reason)
            return False
        try:
            route = self._drivable(snap, self._grid_route, reverse=True)
        except NoPathError as exc:
            # too close for the planner's conservative start check (it nearly touches): back up
            # straight, if that is free by exact geometry, and try again from there
            back = self._straight_backup(snap, traffic)
            if back is None:
                rec.reason = f"no drivable path from the stalled pose, reverse allowed, nor room to back up ({exc})"
                rec.resume(snap.time_s)
                return False
            log.info("t=%.1f s: recovery attempt %d: backing up straight (%s)", snap.time_s, rec.attempts, exc)
            rec.start_backup(back)
            return False
        back, rest = reverse_lead(route)
        self.route, self._s = (rest if rest is not None else route), 0.0
        self.routes_planned += 1
        log.info("t=%.1f s: recovery attempt %d: replanned from the pose (%.1f m in reverse first)",
                 snap.time_s, rec.attempts, float(arc_lengths(back)[-1]) if len(back) else 0.0)
        # the manoeuvre: the reverse poses, then the first recovery.track_m of the forward ones
        poses, dirs = back, -np.ones(len(back))
        if rest is not None and rest.poses is not None and rec.cfg.track_m > 0:
            fwd = rest.poses[arc_lengths(rest.poses) <= rec.cfg.track_m]
            poses = fwd if len(back) < 2 else np.vstack([back, fwd[1:]])
            dirs = np.ones(len(fwd)) if len(back) < 2 else np.concatenate([-np.ones(len(back)), np.ones(len(fwd) - 1)])
        if len(poses) > 1:
            rec.start_backup(poses, dirs)
        else:
            rec.resume(snap.time_s)
        return True

    def _straight_backup(self, snap: Snapshot, traffic: ShapeSet, length_m: float = 1.5) -> np.ndarray | None:
        """Poses ``(K, 3)`` of backing up straight by up to ``length_m`` where no pose overlaps a static
        obstacle, leaves the drivable area or gets closer to the obstacles than the car is now; None
        when not even 0.3 m is free."""
        ego = snap.ego
        d = np.arange(0.0, length_m + 1e-9, 0.1)
        poses = np.stack([ego.x - d * math.cos(ego.yaw), ego.y - d * math.sin(ego.yaw), np.full_like(d, ego.yaw)], -1)
        near = snap.static.subset(snap.static.near((ego.x, ego.y), length_m + ego.length)) if snap.static.n \
            else snap.static
        assert self.field is not None
        clear = dwa.exact_static_clearance(self.field, near, poses, ego.length, ego.width)
        ok = (clear > 0.0) & (clear >= clear[0] - 1e-3)
        if traffic.n:
            ok &= ~traffic.rect_overlaps(poses, ego.length + 1.0, ego.width + 1.0).any(axis=1)
        k = int(np.argmin(ok)) if not ok.all() else len(ok)
        return poses[:k] if k >= 4 else None

    def _backup_step(self, snap: Snapshot, moving: ShapeSet, replanned: bool) -> Command | None:
        """One step of the recovery manoeuvre along the recovery route's poses (free of static
        obstacles by construction). A moving vehicle predicted (constant velocity) to come within
        0.5 m of the manoeuvre's next 3 s ends it: None, and the local planner, which has the
        rules for moving obstacles, takes over (SUMO's traffic does not see the ego)."""
        rec, ego, dt = self.recovery, snap.ego, snap.dt
        if moving.n:
            t = np.arange(1, 13) * 0.25
            if moving.rect_overlaps(rec.ahead(t), ego.length + 1.0, ego.width + 1.0, t=t).any():
                log.info("t=%.1f s: traffic near the recovery manoeuvre: the local planner takes over", snap.time_s)
                rec.resume(snap.time_s)
                return None
        x, y, yaw, last = rec.backup_pose(dt)
        sign = rec.direction()
        state = rec.state
        if last:
            rec.resume(snap.time_s)
        d = math.hypot(x - ego.x, y - ego.y)
        dyaw = (yaw - ego.yaw + math.pi) % (2 * math.pi) - math.pi
        trace = StepTrace(weights=tuple(float(x_) for x_ in self.fixed), replanned=replanned,  # type: ignore[arg-type]
                          target=(x, y), extra={"route_s_m": self._s, "route_dev_m": 0.0, "recovery": state})
        return Command(sign * d / dt, dyaw / dt, x, y, yaw, trace)

    def _corner_speed_cap(self, v: float) -> float:
        """Speed [m/s] from which the car can still brake, at ``corner_decel_mps2``, to the
        speed each bend ahead allows: ``w_max * corner_turn_m / turn``, with ``turn`` the route's
        heading change within ``corner_turn_m`` after the bend's start (turning it at the
        yaw-rate limit within that distance). A sharp corner of the grid route is one vertex; a
        drivable route's bend of radius R is spread over many, and the cap is then w_max * R.

        Not in the paper: without it the car enters a sharp turn at 50 km/h, cannot
        follow it (turning radius v / w_max = 14 m) and ends up against the road edge,
        where a car that cannot reverse is stuck (measured on paper_3_fast).
        """
        cfg = self.cfg.dwa
        veh = self._veh
        assert self.route is not None and veh is not None
        if cfg.corner_decel_mps2 <= 0 or len(self.route.waypoints) < 3:
            return math.inf
        wp, cum = self.route.waypoints, self.route.cum
        a, b = wp[1:-1] - wp[:-2], wp[2:] - wp[1:-1]
        turn = np.arctan2(a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0], np.sum(a * b, axis=1))   # signed
        s_v = cum[1:-1]
        reach = self._s + v * v / (2 * cfg.corner_decel_mps2) + 10.0
        ahead = np.flatnonzero((s_v > self._s - 1.0) & (s_v <= reach) & (np.abs(turn) >= 1e-3))
        if len(ahead) == 0:
            return math.inf
        # the net heading change over the window: a drivable route's small alternating steering
        # corrections cancel instead of adding up to a sharp corner
        ct = np.concatenate([[0.0], np.cumsum(turn)])
        end = np.searchsorted(s_v, s_v[ahead] + cfg.corner_turn_m, side="left")
        window_turn = np.maximum(np.abs(ct[end] - ct[ahead]), 1e-3)
        v_corner = veh.w_max_radps * cfg.corner_turn_m / window_turn
        d = np.maximum(0.0, s_v[ahead] - self._s)
        return float(np.min(np.sqrt(v_corner * v_corner + 2.0 * cfg.corner_decel_mps2 * d)))

    def _target(self, ego) -> tuple[float, float]:
        """The look-ahead point: the route point ``max(lookahead_min, v * lookahead_time)`` ahead,
        pulled back along the route until the route grid shows a line of sight to it
        (so at a sharp turn the car aims at the corner, not across the obstacle)."""
        assert self.route is not None and self.grid is not None
        cfg = self.cfg.dwa
        la = max(cfg.lookahead_min_m, ego.v * cfg.lookahead_time_s)
        s_t = min(self._s + la, self.route.length_m)
        if not cfg.lookahead_visible:
            return self.route.point_at(s_t)
        here = tuple(int(v) for v in self.grid.spec.to_cell(np.array([ego.x, ego.y])))
        step = max(self.grid.spec.cell, 0.5)
        while s_t > self._s + 2.0:
            p = self.route.point_at(s_t)
            cell = tuple(int(v) for v in self.grid.spec.to_cell(np.array(p)))
            if self.grid.line_of_sight(here, cell, ignore_start=True):
                return p
            s_t -= step
        return self.route.point_at(max(s_t, self._s + 2.0))

    def _emergency(self, ev: dwa.Evaluation, snap: Snapshot, moving: ShapeSet, mdims: np.ndarray,
                   veh) -> tuple[float, float]:
        """Nothing admissible: brake at the full deceleration, steering along the arc that
        keeps clear of every obstacle longest (the current arc when it never touches).

        Against static obstacles the current arc is the one the last admissible command
        proved free; against a car driving at the ego, braking straight does not help
        and steering away can.
        """
        ego = snap.ego
        vb, wb = dwa.braking_command(ego.v, ego.w, veh, snap.dt)
        if ego.v < 1e-3:
            return vb, wb
        curv = np.unique(np.concatenate([[ego.w / ego.v], np.unique(ev.w) / ego.v]))
        fp, sp = dwa.footprint_points(ego.length, ego.width, self.cfg.dwa.footprint_spacing_m)
        poses = dwa.braking_rollouts(ego.x, ego.y, ego.yaw, ego.v, curv, ev.t, veh)
        clear = dwa.static_clearance(self.field, poses, ego.length, ego.width, fp, sp, 0.0, 0.0)
        if moving.n:
            clear = np.minimum(clear, dwa.moving_clearance(moving, mdims, poses, ev.t, ego.length, ego.width,
                                                           self.cfg.dwa.clearance_cap_m))
        bad = clear <= 0.0
        t_hit = np.where(bad.any(axis=1), ev.t[np.argmax(bad, axis=1)], np.inf)
        cur = int(np.argmin(np.abs(curv - ego.w / ego.v)))
        best = cur if t_hit[cur] >= t_hit.max() else int(np.argmax(t_hit))
        w = float(curv[best] * vb)
        lo = max(-veh.w_max_radps, ego.w - veh.dw_max_radps2 * snap.dt)
        hi = min(veh.w_max_radps, ego.w + veh.dw_max_radps2 * snap.dt)
        return vb, min(max(w, lo), hi)

    def _select(self, ev: dwa.Evaluation, weights: np.ndarray, snap: Snapshot, moving: ShapeSet, veh) -> int:
        """The best admissible candidate that exact geometry confirms, or -1."""
        if not ev.admissible.any():
            return -1
        g = ev.scores(weights)
        order = np.argsort(-g, kind="stable")[: self.cfg.dwa.verify_candidates]
        order = order[np.isfinite(g[order])]
        ego = snap.ego
        # as far as any candidate can get before it could stop, plus the car's own length
        v_hi = float(ev.v[order].max()) if len(order) else ego.v
        stop = max(v_hi / veh.brake_decel_mps2, veh.w_max_radps / veh.brake_yaw_decel_radps2)
        reach = v_hi * (snap.dt + 0.5 * stop + ev.t[0]) + ego.length + 2.0
        static = snap.static.subset(snap.static.near((ego.x, ego.y), reach)) if snap.static.n else snap.static
        for batch in (order[:1], order[1:]):
            if len(batch) == 0:
                continue
            ok = self._verify(ev, batch, snap, static, moving, veh)
            if ok.any():
                return int(batch[np.argmax(ok)])
        return -1

    def _verify(self, ev: dwa.Evaluation, idx: np.ndarray, snap: Snapshot, static: ShapeSet,
                moving: ShapeSet, veh) -> np.ndarray:
        """Exact check of candidates ``idx``: no overlap with any obstacle up to the stopping time."""
        need = snap.dt + 0.5 * dwa.stop_time(ev.v[idx], ev.w[idx], veh)           # (K,)
        t = np.unique(np.concatenate([[snap.dt], ev.t[ev.t <= float(need.max()) + ev.t[0]]]))
        e = snap.ego
        poses = dwa.rollout_poses(e.x, e.y, e.yaw, ev.v[idx], ev.w[idx], t)       # (K, T, 3)
        relevant = t[None, :] <= need[:, None] + ev.t[0] + 1e-9
        flat = poses.reshape(-1, 3)
        tt = np.broadcast_to(t, poses.shape[:2]).reshape(-1)
        hit = np.zeros(len(flat), bool)
        if static.n:
            hit |= static.rect_overlaps(flat, e.length, e.width).any(axis=1)
        if moving.n:
            hit |= moving.rect_overlaps(flat, e.length, e.width, t=tt).any(axis=1)
        hit = hit.reshape(poses.shape[:2]) & relevant
        return ~hit.any(axis=1)

