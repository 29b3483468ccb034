"""Cruising: the cheap control step of an ego in plain lane following.

Most of a city ego's steps are lane following with nothing in reach but the car ahead in its lane,
the traffic in the next lane and the rules' stop lines, where the dynamic window's evaluation (every
candidate rolled out against the clearance field and the predicted traffic) decides nothing the
route and a car-following law do not already say. :class:`Cruise` takes those steps itself, in
three parts:

1. **the corridor check** (:meth:`Cruise.corridor_clear`): the goal is farther than the reach
   below (the stop at the goal, where the DWA's rollouts meet what lies beyond it, such as a dead
   end, is the full controller's), and the car's body placed on the route
   from where it is to as far as it could drive within ``dwa.predict_time_s`` (accelerating,
   capped at ``vehicle.v_max_mps``) plus ``cruise.margin_m`` keeps, by exact geometry,
   ``dwa.dist_threshold_m + cruise.lateral_margin_m`` from every static obstacle,
   ``map.min_clearance_m + cruise.edge_margin_m`` from the road edge where the car can get to
   before it could stop (:meth:`Cruise.stop_reach_m`: one period and full braking at
   ``vehicle.brake_decel_mps2``, half its length, ``cruise.margin_m``; a car in a 3 m lane has
   about 0.6 m to its edges, the route keeps the lane, and a tight spot farther on is the full
   controller's when it comes that near, the follower's bend and passage caps slowing the car for
   it meanwhile), and ``dwa.dist_threshold_m +
   cruise.moving_margin_m`` from every moving obstacle (the rules' stop lines and the gap
   keeper's hold among them) at every time of its prediction over that horizon and a second
   more, on the stretch of the corridor the car could still occupy then (from where full
   braking would stop it on: a vehicle following it does not take the car off the cruise, one
   that would reach it braking does), **except leaders and the traffic beside**
   (:meth:`Cruise.leaders`, with ``cruise.follow``): a *leader* has, at every predicted time, its
   rear ahead of the car's front, and is at some time in the lane (its centre within the car's
   width of the route; a stop line: standing across the lane), heading the route's way while in it
   (out of it: merging in from the next lane, changing lanes or turning off, ahead of the car); a
   vehicle following the car in its lane that does not catch up with it at its speed is exempt too
   (its distance is its own to keep); *beside* is a vehicle that at every
   predicted time is out of the lane heading the route's way or the opposite way (the next lane's
   traffic, either direction) and keeps ``dwa.dist_threshold_m + cruise.side_margin_m`` from the
   corridor, or, keeping its lane (its centre at no predicted time nearer the route than now less
   :data:`SIDE_KEEP_M`: not closing in), ``dwa.dist_threshold_m`` beyond the car's own distance
   from the route (an oncoming car in its lane of a narrow street); *clear of the car* is a
   vehicle that at every predicted time keeps ``dwa.dist_threshold_m + cruise.moving_margin_m`` from the stretch of the corridor the car can occupy at that time (from
   where full braking stops it to where accelerating takes it within that time, plus half its
   length and ``cruise.margin_m``): one crossing the lane, or turning off it, ahead of the car
   before the car can get there; a vehicle crossing the lane ahead, or turning into it, that is not
   clear of the car is a leader but for its heading (its rear ahead of the car's front at every
   predicted time, in the lane at some time, at no time in it heading within 26 degrees of the
   opposite way), followed at its speed along the route (about 0 crossing). Anything else in reach
   -- an oncoming vehicle in or near the lane, one cutting in beside or behind the car's front, one
   standing beside the lane too close to the corridor, a car backing up -- fails the check
   ``cruise.margin_m`` before it comes into the DWA's reach, and the full controller takes the step;
2. **the speed**: the follower's speed cap (bends, passages, the goal, the lane's limit) and, behind
   leaders, the car-following law on the gap ``s`` from the car's front to each leader's rear
   along the route less ``dwa.dist_threshold_m``, the leader's speed along the route ``v_l`` (0
   for a stop line): IDM's interaction term (Treiber, Hennecke and Helbing 2000), the acceleration
   ``a (1 - (s*/s)^2)`` with ``s* = s0 + v T + v (v - v_l) / (2 sqrt(a b))`` (``s0 =
   cruise.follow_gap_m``, ``cruise.stop_gap_m`` before a stop line, ``T = cruise.follow_headway_s``, ``a = vehicle.accel_mps2``, ``b =
   cruise.follow_decel_mps2``), braking at most ``b``, and never above the safe speed (Krauss;
   SUMO's default car following): the speed from which, after one period and braking at
   ``vehicle.brake_decel_mps2``, the car stops within ``s`` plus the leader's own stopping
   distance braking at ``cruise.leader_decel_mps2``. A leader whose safe speed needs harder
   braking than ``b`` hands the step to the full controller. The speed and yaw rate then move
   towards the speed and the pure-pursuit arc through the follower's look-ahead point (curvature
   ``2 sin(alpha) / L``, planning/pursuit.py) within one period of the dynamic window (eq 6);
3. **the safety check**: that command's arc keeps the DWA's threshold (``dwa.dist_threshold_m``,
   or as the DWA does when the car is already closer, no closer than now, down to
   ``map.min_clearance_m``) from every static obstacle and the road edge, and
   ``dwa.dist_threshold_m`` from every predicted moving obstacle (leaders and the traffic beside
   included), by exact geometry, up to one period plus half its stopping time (the samples of eq
   5's admissibility). Where pure pursuit of the look-ahead point fails it (at a corner its arc
   cuts the inside edge: the look-ahead point lies round the bend), the pursuit of route points
   nearer along the route (:data:`NEARER` of the look-ahead point's distance, no nearer than
   :data:`NEARER_MIN_M`), a tighter tracking of the route's own curve, each with the same check;
   the first that passes is commanded, else the full controller takes the step.

The controller (planning/controller.py) asks for a cruise step only when no recovery
manoeuvre is in command, no pass through the oncoming lane is under way or waited for, and the ego
is within ``cruise.max_deviation_m`` of its route; the corridor check also wants the car's heading
within ``cruise.max_heading_error_rad`` of the route's (turning onto the route, the DWA's heading
term takes a tighter line than pursuit of the look-ahead point). ``cruise.enabled = false`` turns it
off; ``cruise.follow = false`` leaves only the empty corridor to it.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

import numpy as np

from sumo_acodwa.config import Config, CruiseConfig, DWAConfig
from sumo_acodwa.geometry import ShapeSet
from sumo_acodwa.planning import dwa
from sumo_acodwa.planning.control import ControlInput, ControlResult
from sumo_acodwa.planning.footprint_clearance import exact_static_clearance
from sumo_acodwa.planning.oncoming import along_route
from sumo_acodwa.planning.recovery import STILL_MPS
from sumo_acodwa.planning.world import empty_row

#: spacing of the body poses along the route's corridor [m]
CORRIDOR_STEP_M = 1.0
#: spacing of the moving obstacles' predicted times [s]
PREDICT_STEP_S = 0.5
#: the moving obstacles are predicted this much beyond ``dwa.predict_time_s`` [s]
PREDICT_EXTRA_S = 1.0
#: where pursuit of the look-ahead point fails the safety check (at a corner its arc cuts the inside
#: edge), the route points pursued instead: at these fractions of the look-ahead point's distance [-]
NEARER = (0.5, 0.25)
#: and no nearer than this [m]
NEARER_MIN_M = 3.0
#: a vehicle beside the lane keeps its lane: its centre at no predicted time nearer the route than now less this [m]
SIDE_KEEP_M = 0.1
#: the value of steps.csv's ``recovery`` column on a cruise step
CRUISE = "cruise"
#: a leader heads the route's way: the cosine of its heading against the route's tangent, at every
#: predicted time, at least this [-] (about 26 degrees)
LEADER_COS = 0.9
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
        self.followed = 0       # of them, steps behind a leader (module doc, 2)
        self.nearer = 0         # of them, steps pursuing a nearer route point (module doc, 3)
        self.declined = dict.fromkeys(DECLINED, 0)   # steps asked for and not cruised, by why (DECLINED)
        self._why = ""
        self._v_follow = math.inf   # the car-following speed of the step's leaders (inf: none) [m/s]

    def reach_m(self, v0: float, inp: ControlInput, t: np.ndarray | float | None = None) -> Any:
        """How far ahead of the car's centre the corridor reaches [m]: what the car covers in the DWA's
        horizon accelerating from ``v0`` (capped at its top speed), half its length, the margin.
        ``t`` [s]: the same within each of these times instead of the horizon (an array for an array)."""
        veh = inp.veh
        T = np.asarray(self.dwa.predict_time_s if t is None else t, float)
        t_up = np.clip((veh.v_max_mps - v0) / veh.accel_mps2, 0.0, T)
        d = v0 * t_up + 0.5 * veh.accel_mps2 * t_up * t_up + np.maximum(v0 + veh.accel_mps2 * t_up, 0.0) * (T - t_up)
        out = d + 0.5 * inp.snap.ego.length + self.cfg.margin_m
        return float(out) if out.ndim == 0 else out

    def stop_reach_m(self, v0: float, inp: ControlInput) -> float:
        """How far ahead of the car's centre it can still get before it stops [m]: one period at ``v0`` and
        full braking (``vehicle.brake_decel_mps2``, eq 5's), half its length, ``cruise.margin_m``."""
        return v0 * inp.snap.dt + 0.5 * v0 * v0 / inp.veh.brake_decel_mps2 + 0.5 * inp.snap.ego.length + self.cfg.margin_m

    def corridor_clear(self, inp: ControlInput) -> bool:
        """Whether the route's corridor ahead is clear of static and moving obstacles (module doc, 1)."""
        self._v_follow = math.inf
        self._why = self._corridor(inp)
        return not self._why

    def _corridor(self, inp: ControlInput) -> str:
        """:meth:`corridor_clear`: "" when clear, else why not (:data:`DECLINED`)."""
        ego, route = inp.snap.ego, inp.route
        reach = self.reach_m(max(ego.v, 0.0), inp)
        if inp.route_s + reach >= route.length_m:
            return "goal"         # the goal in reach: the stop there is the full controller's
        s = np.arange(inp.route_s, inp.route_s + reach + 1e-9, CORRIDOR_STEP_M)
        pts, ahead, behind = np.split(route.points_at(np.concatenate([s, s + 0.5, s - 0.5])), 3)   # one read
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
        # the road edge only where the car can still get to before it could stop: beyond, the route's narrow
        # spots are the full controller's once they come that near (a bend's cap slows the car for them)
        k_edge = int(np.searchsorted(s, inp.route_s + self.stop_reach_m(max(ego.v, 0.0), inp), side="right"))
        if float(exact_static_clearance(inp.field, ShapeSet.empty(), poses[:max(k_edge, 1)], L, W).min()) < \
                self.min_clearance_m + self.cfg.edge_margin_m:
            return "edge"
        if not inp.moving.n:
            return ""
        s, poses = self._before_stop_line(inp, s, pts, poses)
        t = np.arange(0.0, self.dwa.predict_time_s + PREDICT_EXTRA_S + 1e-9, PREDICT_STEP_S)
        # at time t the car is at least as far as full braking takes it: the corridor behind that
        # (a vehicle following it) is no longer its own
        b = inp.veh.brake_decel_mps2
        tb = np.minimum(t, max(ego.v, 0.0) / b)
        own = s[:, None] >= inp.route_s + max(ego.v, 0.0) * tb[None, :] - 0.5 * b * tb[None, :] ** 2 - 1e-9
        k, j = np.nonzero(own)
        mv, limit = inp.moving, self.dwa.dist_threshold_m + self.cfg.moving_margin_m
        # exact distances only of the obstacles whose bounding circle comes within the limit of the car's
        # at some pose and time (the circles' gap bounds the bodies' from below)
        mo = mv.motion(t)                                                            # (n, T, 3)
        at = mv.centre[:, None, :] + mo[..., :2]
        gap = np.hypot(poses[k, None, 0] - at[:, j, 0].T, poses[k, None, 1] - at[:, j, 1].T) - mv.radius[None]
        cand = np.flatnonzero((gap < limit + 0.5 * math.hypot(L, W)).any(axis=0))
        d = np.full(mv.n, math.inf)
        d_env = np.full(mv.n, math.inf)   # the same, only where the car can have got to by then
        if len(cand):
            pair = mv.subset(cand).rect_distance(poses[k], L, W, t=t[j])              # (pairs, m)
            d[cand] = pair.min(axis=0)
            env = s[k] <= inp.route_s + self.reach_m(max(ego.v, 0.0), inp, t[j]) + 1e-9
            if env.any():
                d_env[cand] = pair[env].min(axis=0)
        near = d < limit
        if inp.snap.passing:     # peers on ways through the junction the network lets both use: the safety check's
            near &= np.array([i not in inp.snap.passing for i in mv.ids], bool)
        if not near.any():
            return ""
        if self.cfg.follow:
            v = self.follow_speed(inp, np.flatnonzero(near), d[near], t, reach, mo[near], d_env[near])
            if v is not None:
                self._v_follow = v
                return ""
        nearest = int(np.argmin(d))
        return "stop line" if inp.moving.kinds[nearest] == "virtual" else "vehicle"

    @staticmethod
    def _before_stop_line(inp: ControlInput, s: np.ndarray, pts: np.ndarray,
                          poses: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The corridor's arc positions ``s (K,)`` and poses ``(K, 3)`` up to the first standing virtual
        obstacle the route runs through (``pts (K, 2)``, the route's points at ``s``, within half the car's
        width of its body: a stop line, a yield line, a gap hold): the car stops before it, so a vehicle
        beyond it (one with right of way crossing the junction the car yields at) is none of the car's, while
        one that comes towards the car over it meets the corridor before it. The pose at the line itself
        stays, so the line is a leader to follow."""
        mv = inp.moving
        line = np.array([k == "virtual" for k in mv.kinds], bool) & ~np.hypot(mv.vel[:, 0], mv.vel[:, 1]).astype(bool)
        if not line.any():
            return s, poses
        hit = np.flatnonzero((mv.subset(np.flatnonzero(line)).distance_to_points(pts) <= 0.5 * inp.snap.ego.width)
                             .any(axis=1))
        if not len(hit):
            return s, poses
        return s[:hit[0] + 1], poses[:hit[0] + 1]

    def leaders(self, inp: ControlInput, idx: np.ndarray, d: np.ndarray, t: np.ndarray, reach: float,
                motion: np.ndarray | None = None, d_env: np.ndarray | None = None,
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
        """When every obstacle ``idx`` of ``inp.moving`` (``d``: its distance from the corridor over the
        horizon [m]) is a leader or passes beside (module doc, 2), the gap from the car's front to each
        leader's rear along the route [m], its speed along the route [m/s], now, and whether it is a
        vehicle (else a stop line); else None.

        A leader: at every time ``t`` of its prediction, its rear ahead of the car's front now (along
        the route, its body's extent along the route's tangent); at some time in the lane (its centre
        within the car's width of the route; a stop line, which may span the road, where the route
        passes within half the car's width of its body); and, a vehicle, while in the lane heading the
        route's way within :data:`LEADER_COS` (one out of it: changing lanes or turning off ahead of the
        car, or still in the next lane merging in ahead). Beside: a vehicle that at every
        time is out of the lane heading the route's way or its opposite within :data:`LEADER_COS` (in
        the next lane, either way), and keeps ``dwa.dist_threshold_m + cruise.side_margin_m`` from the
        corridor; or a vehicle following the car (:meth:`_followers`), whose distance is its own to keep.
        Clear of the car: a vehicle that is neither but keeps ``dwa.dist_threshold_m +
        cruise.moving_margin_m`` at every time of its prediction from the stretch of the corridor the car
        can occupy then (``d_env``: that distance [m]; the stretch from where full braking stops the car
        to where accelerating takes it, :meth:`reach_m` at that time: a car crossing the lane, or turning
        across it, ahead of the car before the car can get there, or after it has passed). With
        ``d_env``, a vehicle neither clear nor beside that is a leader but for its heading in the lane
        (crossing it or turning into it ahead, at any heading but within :data:`LEADER_COS` of the
        opposite one) is a leader too: its speed along the route is that of its heading projected on it
        (about 0 for one crossing), so the law stops the car before it.
        ``motion``: their :meth:`~sumo_acodwa.geometry.ShapeSet.motion` at ``t`` when known."""
        ego, route, mv = inp.snap.ego, inp.route, inp.moving
        sub = mv.subset(idx)
        dims = inp.moving_dims[idx]                                              # (m, 3) yaw, length, width
        mo = sub.motion(t) if motion is None else motion                         # (m, T, 3)
        xy = sub.centre[:, None, :] + mo[..., :2]
        yaw = dims[:, None, 0] + mo[..., 2]
        s1 = inp.route_s + reach + float(np.hypot(*sub.vel.T).max(initial=0.0)) * float(t[-1]) + \
            float(dims[:, 1].max()) + 1.0
        s_k, d_k, cos_k = (a.reshape(len(idx), len(t)) for a in
                           along_route(route, xy.reshape(-1, 2), yaw.reshape(-1), inp.route_s, s1))
        sin_k = np.sqrt(np.maximum(1.0 - cos_k ** 2, 0.0))
        half = 0.5 * dims[:, None, 1] * np.abs(cos_k) + 0.5 * dims[:, None, 2] * sin_k   # along the route
        gap = s_k - half - (inp.route_s + 0.5 * ego.length)
        vehicle = np.array([kd != "virtual" for kd in sub.kinds])
        inside = np.asarray(d_k <= ego.width)
        virtual = np.flatnonzero(~vehicle)
        if len(virtual):       # a stop line spans the road: in the lane where the route crosses its body
            on = sub.subset(virtual).distance_to_points(route.points_at(s_k[virtual, 0]))
            inside[virtual] = (np.diagonal(on) <= 0.5 * ego.width)[:, None]
        ever_inside = np.asarray(inside.any(axis=1))
        ahead = (gap > 0.0) & (s_k < min(s1, route.length_m) - 1e-6) & ever_inside[:, None]
        lead = ahead & (~vehicle[:, None] | (cos_k >= LEADER_COS) | ~inside)
        # its speed along the route now: along its body's heading, projected on the route's tangent
        speed = (sub.vel[:, 0] * np.cos(dims[:, 0]) + sub.vel[:, 1] * np.sin(dims[:, 0])) * cos_k[:, 0]
        forward = ~vehicle | (speed >= -STILL_MPS)                          # (a car backing towards it is none)
        lead_k = lead.all(axis=1) & forward
        # beside: out of the lane at every time, either way along it, side_margin_m beyond the threshold from the
        # corridor; one that keeps its distance from the route (its lane: at no time nearer than now less
        # SIDE_KEEP_M) only the threshold beyond the car's own distance from the route
        keeps = (d_k >= d_k[:, :1] - SIDE_KEEP_M).all(axis=1)
        dev = math.hypot(*(np.array([ego.x, ego.y]) - route.points_at(np.array([inp.route_s]))[0]))
        side = vehicle & (~inside & (np.abs(cos_k) >= LEADER_COS)).all(axis=1) & \
            ((d >= self.dwa.dist_threshold_m + self.cfg.side_margin_m) | (keeps & (d >= self.dwa.dist_threshold_m + dev)))
        if not (lead_k | side).all():
            side |= vehicle & self._followers(inp, sub, dims, xy, t)
            if d_env is not None:
                side |= vehicle & (d_env >= self.dwa.dist_threshold_m + self.cfg.moving_margin_m)
                # crossing or turning in the lane ahead where the car can be by then: followed as the
                # obstacle it is along the lane (its speed along the route), not oncoming while in it
                lead_k |= ~side & vehicle & (ahead & ((cos_k > -LEADER_COS) | ~inside)).all(axis=1) & forward
            if not (lead_k | side).all():
                return None
        return gap[lead_k, 0], np.where(vehicle, np.maximum(speed, 0.0), 0.0)[lead_k], vehicle[lead_k]

    @staticmethod
    def _followers(inp: ControlInput, sub: ShapeSet, dims: np.ndarray, xy: np.ndarray, t: np.ndarray) -> np.ndarray:
        """``(m,)``: which obstacles of ``sub`` (``dims (m, 3)``, predicted centres ``xy (m, T, 2)`` at
        ``t``) follow the car: now behind it in its lane (centre within the car's width of its axis)
        heading its way within :data:`LEADER_COS`, and at every time of their prediction with their
        front behind the car's rear as the car drives on at its speed, straight (one that catches up
        is none)."""
        ego = inp.snap.ego
        u = np.array([math.cos(ego.yaw), math.sin(ego.yaw)])
        here = np.array([ego.x, ego.y])[None, None, :] + max(ego.v, 0.0) * t[None, :, None] * u[None, None, :]
        rel = xy - here
        lon = rel @ u
        lat = rel @ np.array([-u[1], u[0]])
        c = np.cos(dims[:, 0] - ego.yaw)
        front = lon + 0.5 * dims[:, None, 1] * np.abs(c)[:, None] + 0.5 * dims[:, None, 2] * \
            np.sqrt(np.maximum(1.0 - c ** 2, 0.0))[:, None]
        return (np.abs(lat[:, 0]) <= ego.width) & (c >= LEADER_COS) & (front < -0.5 * ego.length).all(axis=1)

    def follow_speed(self, inp: ControlInput, idx: np.ndarray, d: np.ndarray, t: np.ndarray,
                     reach: float, motion: np.ndarray | None = None, d_env: np.ndarray | None = None,
                     ) -> float | None:
        """The speed for the next period behind the leaders among the obstacles ``idx`` of ``inp.moving``
        (``d``: their distances from the corridor; module doc, 2; inf: none, all pass beside), or None
        when one is neither a leader nor beside (:meth:`leaders`), a leader moving is already within
        ``dwa.dist_threshold_m``, or one needs harder braking than ``cruise.follow_decel_mps2`` for the
        safe speed."""
        lead = self.leaders(inp, idx, d, t, reach, motion, d_env)
        if lead is None:
            return None
        gap, v_l, vehicle = lead
        if not len(gap):
            return math.inf
        ego, veh, dt, c = inp.snap.ego, inp.veh, inp.snap.dt, self.cfg
        v = max(ego.v, 0.0)
        s = gap - self.dwa.dist_threshold_m       # the gap the law sees: the DWA's threshold is kept
        if float(s.min()) <= 0.0:                 # stopped there already (by the DWA): stand, else the DWA's
            return 0.0 if v <= c.follow_decel_mps2 * dt else None
        # IDM's interaction term (Treiber et al. 2000): the desired gap s0 + v T + v dv / (2 sqrt(a b))
        a, b = veh.accel_mps2, c.follow_decel_mps2
        s0 = np.where(vehicle, c.follow_gap_m, c.stop_gap_m)
        s_star = s0 + np.maximum(0.0, v * c.follow_headway_s + v * (v - v_l) / (2.0 * math.sqrt(a * b)))
        acc = max(float((a * (1.0 - (s_star / s) ** 2)).min()), -b)
        # the safe speed (Krauss): after one period at it and braking at the car's brake_decel, the car
        # stops behind where the leader stops braking at leader_decel from now
        be, bl = veh.brake_decel_mps2, c.leader_decel_mps2
        v_safe = float((be * (-dt + np.sqrt(dt * dt + (2.0 * s + v_l * v_l / bl) / be))).min())
        if v_safe < v - b * dt - 1e-9:
            return None
        return max(min(v + acc * dt, v_safe), 0.0)

    def command(self, inp: ControlInput, target: tuple[float, float] | None = None) -> tuple[float, float, float]:
        """The command (module doc, 2): (v, w, curvature pursued); behind leaders, the speed of
        :meth:`follow_speed` found by the last :meth:`corridor_clear`. ``target``: the point pursued
        (default the follower's look-ahead point)."""
        ego, veh, dt = inp.snap.ego, inp.veh, inp.snap.dt
        tx, ty = inp.target if target is None else target
        dx, dy = tx - ego.x, ty - ego.y
        ld = max(math.hypot(dx, dy), 1e-6)
        kappa = 2.0 * math.sin(math.atan2(dy, dx) - ego.yaw) / ld
        win = dwa.dynamic_window(ego.v, ego.w, veh, dt)
        v_want = min(veh.v_max_mps, inp.v_cap) if math.isfinite(inp.v_cap) else veh.v_max_mps
        v_want = min(v_want, self._v_follow)    # behind leaders: the car-following law's
        v = min(max(v_want, win.v_lo), win.v_hi)
        w = min(max(kappa * v, win.w_lo), win.w_hi)
        return v, w, kappa

    def _nearer(self, inp: ControlInput) -> Iterator[tuple[float, float, float]]:
        """The commands pursuing route points nearer than the look-ahead point (module doc, 3): at
        :data:`NEARER` of its distance ahead along the route, no nearer than :data:`NEARER_MIN_M`."""
        ego = inp.snap.ego
        ld = math.hypot(inp.target[0] - ego.x, inp.target[1] - ego.y)
        for f in NEARER:
            la = max(f * ld, NEARER_MIN_M)
            if la >= ld:
                return
            yield self.command(inp, inp.route.point_at(inp.route_s + la))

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
            cmd = next((c for c in self._nearer(inp) if self.safe(inp, c[0], c[1])), None)
            if cmd is None:
                self.declined["unsafe"] += 1
                return None
            v, w, kappa = cmd
            self.nearer += 1
        self.steps += 1
        self.followed += math.isfinite(self._v_follow)
        return ControlResult(v, w, False, CruiseRecord(kappa))


def cruise(cfg: Config) -> Cruise | None:
    """The cruise step of ``cruise.*`` (None with ``cruise.enabled = false``)."""
    return Cruise(cfg.cruise, cfg.dwa, cfg.map.min_clearance_m) if cfg.cruise.enabled else None
