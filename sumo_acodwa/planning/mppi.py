"""``mppi``: model-predictive path integral control as a local controller (planning/control.py).

Nav2's MPPI controller (``nav2_mppi_controller``) is the model. Every step:

1. :func:`sample_sequences`: ``mppi.samples`` sequences of (v, w) over ``mppi.horizon_steps``
   steps of ``mppi.model_dt_s``, Gaussian noise (correlated from step to step,
   ``mppi.noise_correlation``: a car explores swerves, not jitter that the rate limits flatten)
   around the last step's optimal sequence shifted by one step (the warm start), then made
   feasible step by step: speed in ``[0, min(v_max, v_cap)]`` within one step's acceleration and
   braking of the last, yaw rate within ``w_max``, the curvature limit and one step's ``dw_max``
   (the limits of planning/dwa.py's dynamic window, at every step of the horizon). Four
   sequences are not random: the warm start itself, braking at the limit, and the pure-pursuit
   arc to the route follower's look-ahead point at full acceleration and at the speed of now.
2. :func:`rollout_sequences`: the unicycle's exact arcs step by step, all sequences at once.
3. The critics, each a small function of the rollouts with a weight in ``[mppi]``: the route
   (:func:`path_critic`, :func:`progress_critic`, :func:`heading_critic`), the static layer of
   the costmap (:func:`obstacle_critic` on the clearance field), the moving obstacles with their
   prediction (along their lanes), each end pose held as the DWA's ``dwa.moving_hold_s``
   (:func:`moving_critic`), the speed cap (:func:`speed_critic`) and
   the change of the controls (:func:`smooth_critic`). A pose under the lethal clearance costs
   ``mppi.collision_cost`` (:func:`collision_critic`).
4. :func:`softmax_weights` with temperature ``mppi.temperature``: the new optimal sequence is the
   weighted mean of the sequences (a convex combination: it keeps the linear limits); its first
   control is the command MPPI wants.

The lethal clearance beside the car is the DWA's (``dwa.clearance_thresholds``): the hard
``map.min_clearance_m`` at creeping speed, ``dwa.dist_threshold_m`` at speed, and from every
few steps of a sequence the car must be able to stop clear of the static layer along the arc
it drives (:func:`stopping_poses`, eq 5 along the sequence), so that the sequences MPPI
prefers are the ones the safety rule admits at each step. The rule knows constant arcs only:
without the stop a sequence that steers late round a blockage is free for MPPI, the rule then
admits only the sharpest arcs away from it, and the car can spiral across the road. To the
moving obstacles the lethal clearance is the hard minimum at every speed: their disc covers are
conservative by decimetres at the sides, and with the threshold of speed the cars in the next
lane make the route lethal, so the car stands at every pass. The
static clearance of a pose is read at points along the car's long axis, less half its width:
exact at the sides, where the car passes obstacles, and conservative by half the width beyond
the bumpers.

The command then goes through the DWA's safety rule unchanged: of the dynamic window's
admissible candidates (:func:`~sumo_acodwa.planning.dwa_control.window`, eq 5 with the moving
obstacles' prediction) the one nearest MPPI's command (a slower one preferred to a faster one)
that exact geometry confirms (:func:`~sumo_acodwa.planning.dwa_control.safe_command`), or
braking at the limit when none is.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from sumo_acodwa.config import Config, DWAConfig, MPPIConfig, VehicleConfig
from sumo_acodwa.planning import dwa
from sumo_acodwa.planning.control import ControlInput, ControlResult
from sumo_acodwa.planning.dwa_control import safe_command, window
from sumo_acodwa.planning.world import empty_row

#: spacing of the route points the path critics measure against [m]
ROUTE_SPACING_M = 0.5
#: spacing of the long-axis points the static clearance is read at [m]
AXIS_SPACING_M = 0.5
#: the path critics read every this many steps of the rollouts
PATH_STRIDE = 3
#: spacing of the held end pose's samples against the moving obstacles [s]
HOLD_SPACING_S = 0.25


@dataclass(frozen=True)
class MPPIRecord:
    """One MPPI step: the sequences sampled and how many of them stay clear of the lethal
    clearance (``n_admissible``), the command MPPI wanted (before the safety rule) and the
    lowest cost."""

    n_candidates: int
    n_admissible: int
    v_opt: float
    w_opt: float
    cost_min: float
    dense: bool = False
    adapted: bool = False

    def row(self) -> dict[str, Any]:
        return empty_row() | dict(n_candidates=self.n_candidates, n_admissible=self.n_admissible)


# ----------------------------------------------------------------------------- sampling and rollouts


def correlated_noise(rng: np.random.Generator, k: int, t: int, std: float, rho: float) -> np.ndarray:
    """``(k, t)`` Gaussian noise of standard deviation ``std``, an AR(1) process in time with
    correlation ``rho`` from one step to the next."""
    xi = rng.standard_normal((k, t)) * std
    out = np.empty_like(xi)
    out[:, 0] = xi[:, 0]
    gain = math.sqrt(max(0.0, 1.0 - rho * rho))
    for j in range(1, t):
        out[:, j] = rho * out[:, j - 1] + gain * xi[:, j]
    return out


def feasible(v_raw: np.ndarray, w_raw: np.ndarray, v0: float, w0: float, veh: VehicleConfig, dt: float,
             v_top: float) -> tuple[np.ndarray, np.ndarray]:
    """Sequences ``(K, T)`` made drivable step by step from the ego's ``(v0, w0)``: the speed in
    ``[0, v_top]`` within one step's acceleration and braking (braking at the limit when above
    ``v_top``), the yaw rate within ``w_max`` and the curvature limit and one step's ``dw_max``
    (the rate limit wins where they conflict, as the car cannot do otherwise)."""
    K, T = v_raw.shape
    v, w = np.empty((K, T)), np.empty((K, T))
    vp, wp = np.full(K, float(v0)), np.full(K, float(w0))
    k_curv = math.tan(veh.max_steer_rad) / veh.wheelbase_m if veh.curvature_limit else math.inf
    for j in range(T):
        lo = np.maximum(0.0, vp - veh.decel_mps2 * dt)
        hi = np.maximum(np.minimum(v_top, vp + veh.accel_mps2 * dt), lo)
        vj = np.minimum(np.maximum(v_raw[:, j], lo), hi)
        w_cap = np.minimum(veh.w_max_radps, k_curv * vj)
        wj = np.clip(w_raw[:, j], -w_cap, w_cap)
        w_lo = np.maximum(-veh.w_max_radps, wp - veh.dw_max_radps2 * dt)
        w_hi = np.maximum(np.minimum(veh.w_max_radps, wp + veh.dw_max_radps2 * dt), w_lo)
        wj = np.minimum(np.maximum(wj, w_lo), w_hi)
        v[:, j], w[:, j] = vj, wj
        vp, wp = vj, wj
    return v, w


def pursuit_curvature(inp: ControlInput) -> float:
    """Curvature [1/m] of the arc from the ego through the look-ahead point (pure pursuit)."""
    ego = inp.snap.ego
    dx, dy = inp.target[0] - ego.x, inp.target[1] - ego.y
    return 2.0 * math.sin(math.atan2(dy, dx) - ego.yaw) / max(math.hypot(dx, dy), 1e-6)


def sample_sequences(u: np.ndarray, inp: ControlInput, cfg: MPPIConfig, v_top: float) -> tuple[np.ndarray, np.ndarray]:
    """``cfg.samples`` feasible sequences ``(K, T)`` of v and w around the warm start ``u (T, 2)``
    (module doc, step 1). The first four are not random: ``u`` itself, braking at the limit, and
    the pure-pursuit arc to the look-ahead point at full acceleration to the cap and at the
    speed of now. Around a standing warm start the noisy speeds clip at 0 and rarely exceed
    a walking pace, so without the pursuit arcs the mean never left 0 (kinematic field 1: the car
    stood in front of a gap with most of its sequences free)."""
    K, T = cfg.samples, cfg.horizon_steps
    rho = cfg.noise_correlation
    v_raw = u[None, :, 0] + correlated_noise(inp.rng, K, T, cfg.v_std_mps, rho)
    w_raw = u[None, :, 1] + correlated_noise(inp.rng, K, T, cfg.w_std_radps, rho)
    ego, veh, dt = inp.snap.ego, inp.veh, cfg.model_dt_s
    kappa = pursuit_curvature(inp)
    fast = np.minimum(v_top, ego.v + veh.accel_mps2 * dt * np.arange(1, T + 1))
    fixed = [(u[:, 0], u[:, 1]), (np.zeros(T), np.zeros(T)), (fast, kappa * fast),
             (np.full(T, min(ego.v, v_top)), np.full(T, kappa * min(ego.v, v_top)))]
    for i, (vs, ws) in enumerate(fixed[:K]):
        v_raw[i], w_raw[i] = vs, ws
    return feasible(v_raw, w_raw, ego.v, ego.w, veh, dt, v_top)


def rollout_sequences(x: float, y: float, yaw: float, v: np.ndarray, w: np.ndarray, dt: float) -> np.ndarray:
    """Poses ``(K, T, 3)`` after each step of the sequences ``(K, T)``, each step an exact arc
    (chord ``v dt sinc(w dt / 2)`` at the step's mean heading)."""
    turn = w * dt
    heading = yaw + np.cumsum(turn, axis=1)
    mid = heading - 0.5 * turn
    chord = v * dt * np.sinc(turn / (2.0 * np.pi))
    poses = np.empty(v.shape + (3,))
    poses[..., 0] = x + np.cumsum(chord * np.cos(mid), axis=1)
    poses[..., 1] = y + np.cumsum(chord * np.sin(mid), axis=1)
    poses[..., 2] = heading
    return poses


# ----------------------------------------------------------------------------- critics


@dataclass(frozen=True)
class RouteAhead:
    """The route ahead of the ego as points ``(P, 2)`` every :data:`ROUTE_SPACING_M`, their arc
    lengths ``(P,)`` [m] and tangent headings ``(P,)`` [rad]."""

    points: np.ndarray
    s: np.ndarray
    heading: np.ndarray

    @staticmethod
    def of(inp: ControlInput, reach_m: float) -> RouteAhead:
        route = inp.route
        s0 = max(0.0, inp.route_s - 2.0)
        s1 = min(route.length_m, inp.route_s + reach_m)
        s = np.append(np.arange(s0, s1, ROUTE_SPACING_M), s1)
        pts = route.points_at(s)
        d = np.diff(pts, axis=0)
        if len(d) == 0:
            head = np.zeros(len(s))
        else:
            head = np.arctan2(d[:, 1], d[:, 0])
            head = np.append(head, head[-1])
        return RouteAhead(pts, s, head)

    def nearest(self, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Distance [m] of points ``(..., 2)`` to the nearest route point, and that point's index."""
        d2 = (xy[..., None, 0] - self.points[:, 0]) ** 2 + (xy[..., None, 1] - self.points[:, 1]) ** 2
        k = np.argmin(d2, axis=-1)
        return np.sqrt(np.take_along_axis(d2, k[..., None], axis=-1)[..., 0]), k


def path_critic(dist: np.ndarray) -> np.ndarray:
    """Mean distance [m] of the poses from the route ``dist (K, S)`` (Nav2's PathAlignCritic)."""
    return dist.mean(axis=1)


def progress_critic(route: RouteAhead, k_end: np.ndarray, route_s: float, scale_m: float) -> np.ndarray:
    """Minus the progress along the route of each rollout's last pose, per ``scale_m``
    (Nav2's PathFollowCritic: the farther along the route, the cheaper)."""
    return -(route.s[k_end] - route_s) / scale_m


def heading_critic(poses: np.ndarray, target: tuple[float, float], k: int) -> np.ndarray:
    """Angle [rad] between the heading of pose ``k`` of each rollout and its bearing to the
    look-ahead point (Nav2's PathAngleCritic); 0 within 1 m of it."""
    p = poses[:, k]
    dx, dy = target[0] - p[:, 0], target[1] - p[:, 1]
    ang = np.abs(dwa.wrap_angle(np.arctan2(dy, dx) - p[:, 2]))
    return np.where(np.hypot(dx, dy) > 1.0, ang, 0.0)


def falloff(clear: np.ndarray, lethal: np.ndarray, reach_m: float) -> np.ndarray:
    """A pose's obstacle cost from its clearance ``clear (K, T)`` [m]: 1 at the lethal clearance
    ``lethal (K, T)``, falling linearly to 0 at ``reach_m``; averaged over each rollout."""
    span = np.maximum(reach_m - lethal, 1e-6)
    return np.clip((reach_m - clear) / span, 0.0, 1.0).mean(axis=1)


def axis_clearance(inp: ControlInput, poses: np.ndarray) -> np.ndarray:
    """Clearance [m] of the car's sides to the static layer at each pose ``(K, T)``: the field at
    points on the long axis, less half the width (a lower bound: the band round the axis covers the
    car, beyond the bumpers by half the width)."""
    ego = inp.snap.ego
    n = max(2, int(math.ceil(ego.length / AXIS_SPACING_M)) + 1)
    offs = np.linspace(-0.5 * ego.length, 0.5 * ego.length, n)
    c, s = np.cos(poses[..., 2]), np.sin(poses[..., 2])
    d = inp.field.lookup_xy(poses[..., 0, None] + c[..., None] * offs, poses[..., 1, None] + s[..., None] * offs)
    return d.min(axis=-1) - 0.5 * ego.width


def stopping_poses(poses: np.ndarray, v: np.ndarray, w: np.ndarray, veh: VehicleConfig, dt: float) -> np.ndarray:
    """Where the car stands ``(K, S, 2, 3)`` if, from each pose ``(K, S, 3)`` at ``(v, w) (K, S)``, it
    drove one more control period and then braked at ``vehicle.brake_decel_mps2`` along the same
    arc (eq 5's stop), and halfway there."""
    length = v * dt + v * v / (2.0 * veh.brake_decel_mps2)
    kappa = np.where(v > 1e-6, w / np.maximum(v, 1e-6), 0.0)
    s = length[..., None] * np.array([0.5, 1.0])                        # (K, S, 2)
    turn = kappa[..., None] * s
    chord = s * np.sinc(turn / (2.0 * np.pi))
    mid = poses[..., 2, None] + 0.5 * turn
    out = np.empty(s.shape + (3,))
    out[..., 0] = poses[..., 0, None] + chord * np.cos(mid)
    out[..., 1] = poses[..., 1, None] + chord * np.sin(mid)
    out[..., 2] = poses[..., 2, None] + turn
    return out


def obstacle_critic(clear: np.ndarray, lethal: np.ndarray, reach_m: float) -> np.ndarray:
    """The static layer's cost of each rollout (Nav2's CostCritic on the inflation layer)."""
    return falloff(clear, lethal, reach_m)


def moving_critic(clear: np.ndarray, lethal: np.ndarray, reach_m: float) -> np.ndarray:
    """The moving obstacles' cost of each rollout, their predicted clearance ``clear (K, T)``
    (Nav2's ObstaclesCritic, here with the obstacles' motion)."""
    return falloff(clear, lethal, reach_m)


def speed_critic(v: np.ndarray, v_top: float) -> np.ndarray:
    """Mean squared shortfall of the speed below the cap ``v_top``, as a share of it: standing costs
    1 whatever the cap (per ``v_max`` a car capped to creep past an obstacle found standing free)."""
    return (((v_top - v) / max(v_top, 0.1)) ** 2).mean(axis=1)


def smooth_critic(v: np.ndarray, w: np.ndarray, v0: float, w0: float, dv_step: float, dw_step: float) -> np.ndarray:
    """Mean squared change of the controls per step, per one step's limits (from the ego's now)."""
    dv = np.diff(v, axis=1, prepend=v0) / dv_step
    dw = np.diff(w, axis=1, prepend=w0) / dw_step
    return (dv * dv + dw * dw).mean(axis=1)


def collision_critic(clear: np.ndarray, lethal: np.ndarray | float) -> tuple[np.ndarray, np.ndarray]:
    """For each rollout: 1 when a pose is under the lethal clearance, else 0 (Nav2's fixed
    collision cost); and whether it keeps it. With every sequence lethal the route's critics
    choose among them and the safety rule decides what is sent."""
    bad = clear < lethal
    hit = np.asarray(bad.any(axis=1))
    return hit.astype(float), np.logical_not(hit)


def held_rollouts(poses: np.ndarray, lethal: np.ndarray, dt: float, min_clearance_m: float,
                  hold_s: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The rollouts ``(K, T, 3)`` with each end pose held ``hold_s`` longer (every
    :data:`HOLD_SPACING_S`), their sample times ``(T + H,)`` and lethal clearances ``(K, T + H)``
    (the held pose stands: ``min_clearance_m``). As the DWA's ``dwa.moving_hold_s``: a car that
    stops at the end of its horizon in the path of an oncoming one is still hit."""
    T = poses.shape[1]
    hold = dt * T + HOLD_SPACING_S * np.arange(1, int(math.ceil(hold_s / HOLD_SPACING_S - 1e-9)) + 1)
    t = np.concatenate([dt * np.arange(1, T + 1), hold])
    held = np.concatenate([poses, np.repeat(poses[:, -1:, :], len(hold), axis=1)], axis=1)
    standing = min(min_clearance_m, float(lethal.min(initial=min_clearance_m)))
    lethal = np.concatenate([lethal, np.full((len(poses), len(hold)), standing)], axis=1)
    return held, t, lethal


def softmax_weights(costs: np.ndarray, temperature: float) -> np.ndarray:
    """``exp(-(c - min c) / lambda)``, normalised to sum 1."""
    z = np.exp(-(costs - costs.min()) / temperature)
    return z / z.sum()


# ----------------------------------------------------------------------------- the controller


class MPPIController:
    """MPPI through the DWA's safety rule (module doc). Keeps the optimal sequence between steps
    (the warm start); a step after a gap (the recovery manoeuvre was in command) starts afresh."""

    oscillations = 0

    def __init__(self, cfg: MPPIConfig, dwa_cfg: DWAConfig, min_clearance_m: float, pass_moving_hold_s: float) -> None:
        self.cfg = cfg
        self.dwa_cfg = dwa_cfg
        self.min_clearance_m = min_clearance_m
        self.pass_moving_hold_s = pass_moving_hold_s
        self.u: np.ndarray | None = None       # (T, 2) the last optimal sequence
        self.last_time_s = -math.inf

    def warm_start(self, inp: ControlInput) -> np.ndarray:
        """The last optimal sequence shifted by the control period, or the ego's (v, w) held."""
        snap, T = inp.snap, self.cfg.horizon_steps
        fresh = self.u is None or snap.time_s - self.last_time_s > 1.5 * snap.dt + 1e-9
        if fresh or self.u is None:
            return np.tile([snap.ego.v, snap.ego.w], (T, 1)).astype(float)
        n = min(T, max(1, int(round(snap.dt / self.cfg.model_dt_s))))
        return np.concatenate([self.u[n:], np.repeat(self.u[-1:], n, axis=0)])

    def costs(self, inp: ControlInput, v: np.ndarray, w: np.ndarray, poses: np.ndarray,
              v_top: float) -> tuple[np.ndarray, np.ndarray]:
        """Each sequence's weighted cost and whether it keeps the lethal clearance throughout."""
        cfg, dcfg, veh, ego = self.cfg, self.dwa_cfg, inp.veh, inp.snap.ego
        dt, T = cfg.model_dt_s, cfg.horizon_steps
        horizon_m = veh.v_max_mps * T * dt
        route = RouteAhead.of(inp, max(v_top, ego.v) * T * dt + 10.0)
        dist, k = route.nearest(poses[:, PATH_STRIDE - 1::PATH_STRIDE, :2])
        _, k_end = route.nearest(poses[:, -1, :2])
        lethal = dwa.clearance_thresholds(v, dcfg.dist_threshold_m, self.min_clearance_m, dcfg.creep_speed_mps)
        clear = axis_clearance(inp, poses)
        col, free = collision_critic(clear, lethal)
        # eq 5 along the sequence: from every few steps the car can still stop clear of the static layer
        j = slice(0, None, PATH_STRIDE)
        stops = stopping_poses(poses[:, j], v[:, j], w[:, j], veh, inp.snap.dt)
        scol, sfree = collision_critic(axis_clearance(inp, stops).reshape(len(v), -1), self.min_clearance_m)
        col, free = np.maximum(col, scol), free & sfree
        cost = (cfg.path_weight * path_critic(dist)
                + cfg.progress_weight * progress_critic(route, k_end, inp.route_s, horizon_m)
                + cfg.heading_weight * heading_critic(poses, inp.target,
                                                      min(T - 1, max(0, int(round(dcfg.heading_time_s / dt)) - 1)))
                + cfg.obstacle_weight * obstacle_critic(clear, lethal, cfg.obstacle_reach_m)
                + cfg.speed_weight * speed_critic(v, v_top)
                + cfg.smooth_weight * smooth_critic(v, w, ego.v, ego.w, (veh.accel_mps2 + veh.decel_mps2) * dt,
                                                    2.0 * veh.dw_max_radps2 * dt))
        if inp.moving.n:
            held, t, held_lethal = held_rollouts(poses, np.full_like(lethal, self.min_clearance_m), dt, self.min_clearance_m,
                                                 self.pass_moving_hold_s if inp.passing else dcfg.moving_hold_s)
            mclear = dwa.moving_clearance(inp.moving, inp.moving_dims, held, t, ego.length, ego.width,
                                          cfg.obstacle_reach_m + 1.0)
            mcol, mfree = collision_critic(mclear, held_lethal)
            cost = cost + cfg.moving_weight * moving_critic(mclear, held_lethal, cfg.obstacle_reach_m)
            col, free = np.maximum(col, mcol), free & mfree
        return cost + cfg.collision_cost * col, free

    def optimise(self, inp: ControlInput) -> tuple[np.ndarray, int, float]:
        """One MPPI iteration (module doc, steps 1-4): the new optimal sequence ``(T, 2)``, how many
        sequences keep the lethal clearance, and the lowest cost."""
        ego, veh = inp.snap.ego, inp.veh
        v_top = min(veh.v_max_mps, inp.v_cap) if math.isfinite(inp.v_cap) else veh.v_max_mps
        v, w = sample_sequences(self.warm_start(inp), inp, self.cfg, v_top)
        poses = rollout_sequences(ego.x, ego.y, ego.yaw, v, w, self.cfg.model_dt_s)
        cost, free = self.costs(inp, v, w, poses, v_top)
        wts = softmax_weights(cost, self.cfg.temperature)
        return np.stack([wts @ v, wts @ w], axis=1), int(free.sum()), float(cost.min())

    def compute(self, inp: ControlInput) -> ControlResult:
        u, n_free, c_min = self.optimise(inp)
        self.u, self.last_time_s = u, inp.snap.time_s
        v_opt, w_opt = float(u[0, 0]), float(u[0, 1])
        ev = window(inp, self.dwa_cfg, self.min_clearance_m, self.pass_moving_hold_s)
        v, w, braking = safe_command(ev, nearest_scores(ev, v_opt, w_opt, inp.veh, inp.snap.dt), inp, self.dwa_cfg)
        return ControlResult(v, w, braking, MPPIRecord(self.cfg.samples, n_free, v_opt, w_opt, c_min))


def nearest_scores(ev: dwa.Evaluation, v_opt: float, w_opt: float, veh: VehicleConfig, dt: float) -> np.ndarray:
    """The window's candidates scored by closeness to MPPI's command (higher is closer; -inf:
    inadmissible), each difference per one control period's limits, a faster speed counted
    twice: where MPPI's command is not admissible the car keeps its steering and slows."""
    dv = np.asarray(ev.v, float) - v_opt
    dw = np.asarray(ev.w, float) - w_opt
    cost = np.abs(dw) / max(2.0 * veh.dw_max_radps2 * dt, 1e-9) + \
        np.where(dv > 0.0, 2.0, 1.0) * np.abs(dv) / max((veh.accel_mps2 + veh.decel_mps2) * dt, 1e-9)
    return np.where(ev.admissible, -cost, -np.inf)


def mppi(cfg: Config) -> MPPIController:
    """``mppi``: sampling and critics of ``mppi.*``, the safety rule's window of ``dwa.*``."""
    return MPPIController(cfg.mppi, cfg.dwa, cfg.map.min_clearance_m, cfg.traffic.pass_moving_hold_s)
