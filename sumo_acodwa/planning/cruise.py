"""Cruising: the cheap control step of an ego with nothing near its route ahead.

Most of a city ego's steps are plain lane following with no obstacle in reach, where the
dynamic window's evaluation (every candidate rolled out against the clearance field and the
predicted traffic) decides nothing the route does not already say. :class:`Cruise` takes
those steps itself, in three parts:

1. **the corridor check** (:meth:`Cruise.corridor_clear`): the goal is farther than the reach
   below (the stop at the goal, where the DWA's rollouts meet what lies beyond it, such as a dead
   end, is the full controller's), and the car's body placed on the route
   from where it is to as far as it could drive within ``dwa.predict_time_s`` (accelerating,
   capped at ``vehicle.v_max_mps``) plus ``cruise.margin_m`` keeps, by exact geometry,
   ``dwa.dist_threshold_m + cruise.lateral_margin_m`` from every static obstacle,
   ``map.min_clearance_m + cruise.edge_margin_m`` from the road edge (a car in a 3 m lane has
   about 0.6 m to its edges; the route keeps the lane), and ``dwa.dist_threshold_m +
   cruise.moving_margin_m`` from every moving obstacle (the rules' stop lines and the gap
   keeper's hold among them) at every time of its prediction over that horizon and a second
   more, on the stretch of the corridor the car could still occupy then (from where full
   braking would stop it on: a vehicle following it does not take the car off the cruise, one
   that would reach it braking does). Anything that could come into the DWA's reach therefore fails the check
   ``cruise.margin_m`` before it does, and the full controller takes the step;
2. **the pure-pursuit law**: the arc through the follower's look-ahead point (curvature
   ``2 sin(alpha) / L``, planning/pursuit.py) at the follower's speed cap (bends, passages,
   the goal, the lane's limit), the speed and yaw rate moved towards them within one period of
   the dynamic window (eq 6);
3. **the safety check**: that command's arc keeps the DWA's threshold (``dwa.dist_threshold_m``,
   or as the DWA does when the car is already closer, no closer than now, down to
   ``map.min_clearance_m``) from every static obstacle and the road edge, and
   ``dwa.dist_threshold_m`` from every predicted moving obstacle, by exact geometry, up to one
   period plus half its stopping time (the samples of eq 5's admissibility); else the full
   controller takes the step.

The controller (planning/controller.py) asks for a cruise step only when no recovery
manoeuvre is in command, no pass through the oncoming lane is under way and the ego is within
``cruise.max_deviation_m`` of its route; the corridor check also wants the car's heading within
``cruise.max_heading_error_rad`` of the route's (turning onto the route, the DWA's heading term
takes a tighter line than pursuit of the look-ahead point). ``cruise.enabled = false`` turns it off.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from sumo_acodwa.config import Config, CruiseConfig, DWAConfig
from sumo_acodwa.geometry import ShapeSet
from sumo_acodwa.planning import dwa
from sumo_acodwa.planning.control import ControlInput, ControlResult
from sumo_acodwa.planning.footprint_clearance import exact_static_clearance
from sumo_acodwa.planning.world import empty_row

#: spacing of the body poses along the route's corridor [m]
CORRIDOR_STEP_M = 1.0
#: spacing of the moving obstacles' predicted times [s]
PREDICT_STEP_S = 0.5
#: the moving obstacles are predicted this much beyond ``dwa.predict_time_s`` [s]
PREDICT_EXTRA_S = 1.0
#: the value of steps.csv's ``recovery`` column on a cruise step
CRUISE = "cruise"
#: why a step asked for was not cruised (:attr:`Cruise.declined`): the goal in reach, the heading off the
#: route's, a static obstacle, the road edge, a moving obstacle (a vehicle) or a stop line of the rules
#: (a virtual obstacle) in the corridor, or the command's arc failed the safety check
DECLINED = ("goal", "heading", "static", "edge", "vehicle", "stop line", "unsafe")


@dataclass(frozen=True)
class CruiseRecord:
    """One cruise step: the curvature pursued [1/m] (one candidate, admissible)."""

    kappa: float
    dense: bool = False
    adapted: bool = False

    def row(self) -> dict[str, Any]:
        return empty_row() | dict(n_candidates=1, n_admissible=1)


class Cruise:
    """The cruise step (module doc)."""

    def __init__(self, cfg: CruiseConfig, dwa_cfg: DWAConfig, min_clearance_m: float) -> None:
        self.cfg = cfg
        self.dwa = dwa_cfg
        self.min_clearance_m = min_clearance_m
        self.steps = 0          # cruise steps taken
        self.declined = dict.fromkeys(DECLINED, 0)   # steps asked for and not cruised, by why (DECLINED)
        self._why = ""

    def reach_m(self, v0: float, inp: ControlInput) -> float:
        """How far ahead of the car's centre the corridor reaches [m]: what the car covers in the DWA's
        horizon accelerating from ``v0`` (capped at its top speed), half its length, the margin."""
        veh, T = inp.veh, self.dwa.predict_time_s
        t_up = max(0.0, min(T, (veh.v_max_mps - v0) / veh.accel_mps2))
        d = v0 * t_up + 0.5 * veh.accel_mps2 * t_up * t_up + max(v0 + veh.accel_mps2 * t_up, 0.0) * (T - t_up)
        return d + 0.5 * inp.snap.ego.length + self.cfg.margin_m

    def corridor_clear(self, inp: ControlInput) -> bool:
        """Whether the route's corridor ahead is clear of static and moving obstacles (module doc, 1)."""
        self._why = self._corridor(inp)
        return not self._why

    def _corridor(self, inp: ControlInput) -> str:
        """:meth:`corridor_clear`: "" when clear, else why not (:data:`DECLINED`)."""
        ego, route = inp.snap.ego, inp.route
        reach = self.reach_m(max(ego.v, 0.0), inp)
        if inp.route_s + reach >= route.length_m:
            return "goal"         # the goal in reach: the stop there is the full controller's
        s = np.arange(inp.route_s, inp.route_s + reach + 1e-9, CORRIDOR_STEP_M)
        pts = route.points_at(s)
        ahead = route.points_at(s + 0.5)
        behind = route.points_at(s - 0.5)
        yaw = np.arctan2(ahead[:, 1] - behind[:, 1], ahead[:, 0] - behind[:, 0])
        poses = np.column_stack([pts, yaw])
        if abs(math.remainder(ego.yaw - float(yaw[0]), math.tau)) > self.cfg.max_heading_error_rad:
            return "heading"      # still turning onto the route (a start, a lane change): the DWA's
        L, W = ego.length, ego.width
        static = inp.snap.static
        if static.n:
            static = static.subset(static.near((ego.x, ego.y), reach + L))
        if static.n and float(static.rect_distance(poses, L, W).min()) < \
                self.dwa.dist_threshold_m + self.cfg.lateral_margin_m:
            return "static"
        if float(exact_static_clearance(inp.field, ShapeSet.empty(), poses, L, W).min()) < \
                self.min_clearance_m + self.cfg.edge_margin_m:
            return "edge"
        if not inp.moving.n:
            return ""
        t = np.arange(0.0, self.dwa.predict_time_s + PREDICT_EXTRA_S + 1e-9, PREDICT_STEP_S)
        # at time t the car is at least as far as full braking takes it: the corridor behind that
        # (a vehicle following it) is no longer its own
        b = inp.veh.brake_decel_mps2
        tb = np.minimum(t, max(ego.v, 0.0) / b)
        own = s[:, None] >= inp.route_s + max(ego.v, 0.0) * tb[None, :] - 0.5 * b * tb[None, :] ** 2 - 1e-9
        k, j = np.nonzero(own)
        d = inp.moving.rect_distance(poses[k], L, W, t=t[j])
        if d.min(initial=math.inf) >= self.dwa.dist_threshold_m + self.cfg.moving_margin_m:
            return ""
        nearest = int(np.argmin(d.reshape(len(k), -1).min(axis=0)))
        return "stop line" if inp.moving.kinds[nearest] == "virtual" else "vehicle"

    def command(self, inp: ControlInput) -> tuple[float, float, float]:
        """The pure-pursuit command (module doc, 2): (v, w, curvature pursued)."""
        ego, veh, dt = inp.snap.ego, inp.veh, inp.snap.dt
        dx, dy = inp.target[0] - ego.x, inp.target[1] - ego.y
        ld = max(math.hypot(dx, dy), 1e-6)
        kappa = 2.0 * math.sin(math.atan2(dy, dx) - ego.yaw) / ld
        win = dwa.dynamic_window(ego.v, ego.w, veh, dt)
        v_want = min(veh.v_max_mps, inp.v_cap) if math.isfinite(inp.v_cap) else veh.v_max_mps
        v = min(max(v_want, win.v_lo), win.v_hi)
        w = min(max(kappa * v, win.w_lo), win.w_hi)
        return v, w, kappa

    def safe(self, inp: ControlInput, v: float, w: float) -> bool:
        """Whether the arc of ``(v, w)`` keeps ``dwa.dist_threshold_m`` from everything up to one period
        plus half its stopping time (module doc, 3)."""
        ego, veh, dt = inp.snap.ego, inp.veh, inp.snap.dt
        horizon = dt + 0.5 * float(dwa.stop_time(np.array([v]), np.array([w]), veh)[0])
        t = np.unique(np.concatenate([np.arange(dt, horizon + 1e-9, 0.25 * PREDICT_STEP_S), [horizon]]))
        poses = dwa.rollout_poses(ego.x, ego.y, ego.yaw, np.array([v]), np.array([w]), t)[0]   # (T, 3)
        thr = self.dwa.dist_threshold_m
        here = np.array([[ego.x, ego.y, ego.yaw]])
        c = exact_static_clearance(inp.field, inp.near_static, np.vstack([here, poses]), ego.length, ego.width)
        if float(c[1:].min()) < min(thr, max(float(c[0]) - 0.02, self.min_clearance_m)):
            return False
        return not inp.moving.n or float(inp.moving.rect_distance(poses, ego.length, ego.width, t=t).min()) >= thr

    def step(self, inp: ControlInput) -> ControlResult | None:
        """The cruise step's command, or None when the full controller must take the step."""
        if not self.corridor_clear(inp):
            self.declined[self._why] += 1
            return None
        v, w, kappa = self.command(inp)
        if not self.safe(inp, v, w):
            self.declined["unsafe"] += 1
            return None
        self.steps += 1
        return ControlResult(v, w, False, CruiseRecord(kappa))


def cruise(cfg: Config) -> Cruise | None:
    """The cruise step of ``cruise.*`` (None with ``cruise.enabled = false``)."""
    return Cruise(cfg.cruise, cfg.dwa, cfg.map.min_clearance_m) if cfg.cruise.enabled else None
