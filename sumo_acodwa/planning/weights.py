"""ACO adaptation of the DWA weights (paper eqs 9-12, steps 3-6): the paper's contribution.

Per control step:

- step 3, :func:`sense`: obstacles within ``sensor_range_m`` in the forward
  half-plane; ``D_i`` is the distance from the ego's centre to the closest
  point of obstacle i, ``theta_i`` that point's azimuth relative to the yaw.
- step 4: the area is dense when their count ``M >= dense_threshold``;
  otherwise the fixed classic weights are used.
- eq 9, :func:`gaps`: ``D_ij = sqrt(D_i^2 + D_j^2 - 2 D_i D_j cos(theta_i - theta_j))``,
  the distance between the two closest points (law of cosines; the paper
  drops the 2). The segment between them is the gap.
- eq 10, :func:`passing_number`: the width the car needs,
  ``D_s = W + 2 r_puff + a theta_max / w_rmax + b u_amax / a_long``.
- eq 11, :func:`passable`: ``sigma * D_ij >= D_s``.
- eq 12, :func:`deposit`: the pheromone a gap earns, with
  ``D_max, D_min`` the largest and smallest ``D_ij`` over the sensed pairs.
- :class:`WeightAdapter`: a pheromone table ``tau[3, L]`` over ``L`` discrete
  levels of (l, m, n), persistent across steps. Each dense step a small
  colony picks a level per weight by eq 1 (``p ~ tau^alpha``), each ant's
  normalised weights select the argmax of eq 8 over the already scored
  candidates (every iteration in one compiled kernel, :func:`_colony`), and
  the ant earns eq 12's deposit for the first gap its trajectory crosses --
  zero if that gap fails eq 11 or the trajectory comes under the distance
  threshold. When no ant earns anything,
  the fixed weights stay.

Three refinements of the reading in ALGORITHM.md section 5 (the paper leaves
the reward, the pheromone-to-weight map and the fallback open); each is an
``AdaptConfig`` switch, measured on 29 passable kinematic fields (seeds
100-129, A* route) against classic DWA (29/29 reached):

- ``gate`` (the reward): an ant earns eq 12's deposit only if its choice keeps
  up with the choice of the fixed weights -- its raw heading term at most
  ``gate_heading_rad`` lower and (``gate_free``) its time before the distance
  threshold at least as long (or the whole horizon). Reason: eq 12 alone
  rewards any trajectory through a narrow passable gap, and the weights that
  win it (low heading, high dist or speed weight) steered the car, which cannot
  reverse, into pockets behind the gap where it stalled. Measured: 13/29
  reached without, 28/29 with.
- ``weights_from="pheromone"`` (pheromone to weights): the step's weights are
  each weight's levels averaged with eq 1's probabilities, not the best ant's.
  Reason: the table persists across steps but the best ant of a ten-ant colony
  jumps between levels from one step to the next; the colony's expectation
  moves only as fast as the pheromone does.
- ``final_gate`` (the fallback): the step's weights are used only if their own
  choice passes the same gate, else the fixed weights. Reason: the expected
  weights are not any ant's, so no gate has checked them. With both: 29/29.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from sumo_acodwa.config import AdaptConfig, VehicleConfig
from sumo_acodwa.geometry import ShapeSet
from sumo_acodwa.jit import kernel
from sumo_acodwa.planning.dwa import Evaluation, wrap_angle


@dataclass(frozen=True)
class Sensed:
    """Obstacles the sensor sees this step, nearest first."""

    points: np.ndarray   # (M, 2) closest point of each obstacle [m]
    dist: np.ndarray     # (M,) D_i [m]
    theta: np.ndarray    # (M,) azimuth relative to the ego's yaw [rad]
    index: np.ndarray    # (M,) obstacle index in the set sensed

    @property
    def count(self) -> int:
        return len(self.dist)


def sense(x: float, y: float, yaw: float, obstacles: ShapeSet, cfg: AdaptConfig) -> Sensed:
    """Step 3: obstacles within range in the forward half-plane (at most ``max_sensed``)."""
    pts, d = obstacles.closest_points((x, y), cfg.sensor_range_m)   # inf beyond the range
    near = np.flatnonzero(d <= cfg.sensor_range_m)
    pts, d = pts[near], d[near]
    theta = wrap_angle(np.arctan2(pts[:, 1] - y, pts[:, 0] - x) - yaw)
    keep = np.abs(theta) <= 0.5 * np.pi
    order = np.flatnonzero(keep)[np.argsort(d[keep], kind="stable")][: cfg.max_sensed]
    return Sensed(pts[order], d[order], np.asarray(theta)[order], near[order])


def gaps(s: Sensed) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Eq 9 over every pair: ``(pairs (P, 2), D_ij (P,), segments (P, 2, 2))``."""
    i, j = np.triu_indices(s.count, k=1)
    dij = np.sqrt(np.maximum(s.dist[i] ** 2 + s.dist[j] ** 2
                             - 2.0 * s.dist[i] * s.dist[j] * np.cos(s.theta[i] - s.theta[j]), 0.0))
    segs = np.stack([s.points[i], s.points[j]], axis=1)
    return np.stack([i, j], -1), dij, segs


def passing_number(theta_max: float, accel: float, veh: VehicleConfig, puff_radius: float,
                   cfg: AdaptConfig) -> float:
    """Eq 10 read as the width [m] the car needs at its manoeuvre state.

    ``W + 2 r_puff`` (the footprint and its inflation) plus
    ``a * theta_max / w_rmax`` (grows with the azimuth spread of the obstacles,
    shrinks with the yaw-rate limit) plus ``b * u_amax / a_long`` (grows with the
    speed limit, shrinks with the current longitudinal acceleration, floored
    at half the acceleration limit).
    """
    a_long = max(abs(accel), 0.5 * veh.accel_mps2)
    return (veh.width_m + 2.0 * puff_radius + cfg.a_coef_mps * theta_max / veh.w_max_radps
            + cfg.b_coef_mps * veh.v_max_mps / a_long)


def passable(dij: np.ndarray, d_s: float, sigma: float) -> np.ndarray:
    """Eq 11: the gap reduced by sigma is at least the width the car needs."""
    return sigma * np.asarray(dij) >= d_s


def deposit(dij: np.ndarray, d_min: float, d_max: float, cfg: AdaptConfig) -> np.ndarray:
    """Eq 12: pheromone earned by passing a gap ``D_ij``, clipped to ``[0, reward_max]``.

    ``delta = D_max - D_min``; for ``delta > epsilon`` the deposit is
    ``(sigma D_max - D_ij) / (D_ij - sigma D_min)`` (narrow passable gaps earn
    most: the car threads the cluster instead of detouring round it), else
    ``(D_ij - sigma D_max) / (D_ij - sigma D_min)``. The pole at
    ``D_ij = sigma D_min`` is guarded by the clip.
    """
    dij = np.asarray(dij, float)
    sg = cfg.sigma
    den = dij - sg * d_min
    num = sg * d_max - dij if d_max - d_min > cfg.epsilon_m else dij - sg * d_max
    safe = np.abs(den) > 1e-9
    val = np.where(safe, num / np.where(safe, den, 1.0), cfg.reward_max)
    return np.clip(val, 0.0, cfg.reward_max)


@kernel
def _crossing_scan(path: np.ndarray, segs: np.ndarray, first: np.ndarray, at: np.ndarray,
                   crossed: np.ndarray) -> None:
    """Segment against segment, pair by pair: for each polyline ``a`` of ``path (A, S, 2)`` the
    first gap segment of ``segs (P, 2, 2)`` it crosses (smallest ``segment index + t``, the first
    on a tie) into ``first[a]`` and its polyline segment into ``at[a]`` (-1 where none), and
    ``crossed[j]`` set for every gap any polyline crosses."""
    A, S, P = path.shape[0], path.shape[1], segs.shape[0]
    for a in range(A):
        best = np.inf
        bi = -1
        bj = -1
        for i in range(S - 1):
            px, py = path[a, i, 0], path[a, i, 1]
            rx, ry = path[a, i + 1, 0] - px, path[a, i + 1, 1] - py
            for j in range(P):
                qx, qy = segs[j, 0, 0], segs[j, 0, 1]
                sx, sy = segs[j, 1, 0] - qx, segs[j, 1, 1] - qy
                rxs = rx * sy - ry * sx
                if not abs(rxs) > 1e-12:
                    continue
                qpx, qpy = qx - px, qy - py
                tt = (qpx * sy - qpy * sx) / rxs
                uu = (qpx * ry - qpy * rx) / rxs
                if tt >= 0 and tt <= 1 and uu >= 0 and uu <= 1:
                    crossed[j] = True
                    key = i + tt
                    if key < best:
                        best, bi, bj = key, i, j
        first[a] = bj
        at[a] = bi


def first_crossing(path: np.ndarray, segs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """For polylines ``(A, S, 2)``: the first gap segment each crosses and the polyline
    segment where it does, ``(gap (A,), at (A,))``; -1 where none is crossed."""
    A, S = path.shape[:2]
    if len(segs) == 0 or S < 2:
        return np.full(A, -1), np.full(A, -1)
    gap, at = np.empty(A, np.int64), np.empty(A, np.int64)
    _crossing_scan(np.ascontiguousarray(path, float), np.ascontiguousarray(segs, float), gap, at,
                   np.zeros(len(segs), np.bool_))
    return gap, at


def _segments_cross(poly: np.ndarray, segs: np.ndarray) -> np.ndarray:
    """(P,) bool: the gap segments that the polyline ``(R, 2)`` crosses."""
    if len(segs) == 0 or len(poly) < 2:
        return np.zeros(len(segs), bool)
    crossed = np.zeros(len(segs), np.bool_)
    _crossing_scan(np.ascontiguousarray(poly, float)[None], np.ascontiguousarray(segs, float), np.empty(1, np.int64),
                   np.empty(1, np.int64), crossed)
    return crossed


@kernel
def _reward_and_deposit(tau: np.ndarray, pick: np.ndarray, chosen: np.ndarray, x: float, y: float,
                        poses: np.ndarray, segs: np.ndarray, t_line: np.ndarray, t_free: np.ndarray,
                        heading: np.ndarray, reward_gap: np.ndarray, heading_needed: float, free_needed: float,
                        keep: float, tau_min: float, tau_max: float) -> tuple[int, float, int]:
    """One iteration of the weight colony after its draws: each ant's reward (eq 12's deposit of
    the first gap its chosen trajectory ``chosen[a]`` crosses, if the trajectory keeps the distance
    threshold, ``t_free``, until it is through and keeps up with the fixed weights' choice: raw
    heading term at least ``heading_needed``, free time at least ``free_needed``), then the
    pheromone ``tau (3, L)``: evaporation (x ``keep``), every ant's reward on its levels
    ``pick (A, 3)`` in ant order, the clip to ``[tau_min, tau_max]``. Returns the first ant with
    the largest reward, that reward and its gap (-1: none). A trajectory's line runs from ``(x, y)``
    through its rollout's positions ``poses (C, S, 3)``."""
    A = len(chosen)
    n_t = len(t_line)
    S = poses.shape[1]
    line = np.empty((1, S + 1, 2))
    line[0, 0, 0], line[0, 0, 1] = x, y
    gap = np.empty(1, np.int64)
    at = np.empty(1, np.int64)
    crossed = np.zeros(len(segs), np.bool_)
    r = np.zeros(A)
    gaps_a = np.full(A, -1, np.int64)
    for a in range(A):
        c = chosen[a]
        if len(segs) > 0 and S >= 1:
            for i in range(S):
                line[0, i + 1, 0], line[0, i + 1, 1] = poses[c, i, 0], poses[c, i, 1]
            _crossing_scan(line, segs, gap, at, crossed)
        else:
            gap[0] = -1
            at[0] = -1
        gaps_a[a] = gap[0]
        rew = reward_gap[gap[0]] if gap[0] >= 0 else 0.0
        through = t_line[min(at[0] + 1, n_t - 1)]
        if not t_free[c] >= through:
            rew = 0.0
        if not (heading[c] >= heading_needed and t_free[c] >= free_needed):
            rew = 0.0
        r[a] = rew
    for k in range(3):
        for j in range(tau.shape[1]):
            tau[k, j] *= keep
    for a in range(A):
        for k in range(3):
            tau[k, pick[a, k]] += r[a]
    for k in range(3):
        for j in range(tau.shape[1]):
            tau[k, j] = min(max(tau[k, j], tau_min), tau_max)
    best = 0
    for a in range(A):
        if r[a] > r[best]:
            best = a
    return best, r[best], gaps_a[best]


@kernel
def _colony(tau: np.ndarray, noise: np.ndarray, levels: np.ndarray, alpha: float, terms: np.ndarray,
            admissible: np.ndarray, x: float, y: float, poses: np.ndarray, segs: np.ndarray, t_line: np.ndarray,
            t_free: np.ndarray, heading: np.ndarray, reward_gap: np.ndarray, heading_needed: float,
            free_needed: float, keep: float, tau_min: float, tau_max: float, best_w: np.ndarray) -> tuple[float, int]:
    """The weight colony's iterations (``noise (K, A, 3, L)``: Gumbel draws), updating ``tau (3, L)``:
    each ant picks a level per weight by eq 1 (``argmax alpha log tau + noise``: a draw with
    probabilities ``tau^alpha / sum``), normalises its weights (step 6), chooses the admissible
    candidate of largest ``terms @ w`` (eq 8; the first on a tie), and earns its reward
    (:func:`_reward_and_deposit`). The best reward over the iterations (the first on a tie; -1 if
    none), its gap, and its weights into ``best_w``."""
    K, A, L = noise.shape[0], noise.shape[1], noise.shape[3]
    C = terms.shape[0]
    logits = np.empty((3, L))
    pick = np.empty((A, 3), np.int64)
    w = np.empty((A, 3))
    chosen = np.empty(A, np.int64)
    best_r, best_gap = -1.0, -1
    for it in range(K):
        for k in range(3):
            for j in range(L):
                logits[k, j] = alpha * math.log(tau[k, j])
        for a in range(A):
            for k in range(3):
                jb, vb = 0, logits[k, 0] + noise[it, a, k, 0]
                for j in range(1, L):
                    val = logits[k, j] + noise[it, a, k, j]
                    if val > vb:
                        jb, vb = j, val
                pick[a, k] = jb
                w[a, k] = levels[jb]
            tot = w[a, 0] + w[a, 1] + w[a, 2]
            for k in range(3):
                w[a, k] /= tot
            cb, gb = 0, -np.inf
            for c in range(C):
                if admissible[c]:
                    g = terms[c, 0] * w[a, 0] + terms[c, 1] * w[a, 1] + terms[c, 2] * w[a, 2]
                    if g > gb:
                        cb, gb = c, g
            chosen[a] = cb
        a_best, r_a, gap_a = _reward_and_deposit(tau, pick, chosen, x, y, poses, segs, t_line, t_free, heading,
                                                 reward_gap, heading_needed, free_needed, keep, tau_min, tau_max)
        if r_a > best_r:
            best_r, best_gap = r_a, gap_a
            for k in range(3):
                best_w[k] = w[a_best, k]
    return best_r, best_gap


@dataclass(frozen=True)
class Adaptation:
    """The outcome of one adaptation step."""

    weights: np.ndarray        # (3,) normalised l, m, n used this step
    dense: bool
    n_sensed: int
    gap_m: float               # D_ij of the gap the chosen trajectory crosses (nan if none)
    gap_passable: bool
    reward: float
    adapted: bool              # False when the fixed weights were kept


class WeightAdapter:
    """Pheromone table over weight levels, persistent across control steps."""

    def __init__(self, cfg: AdaptConfig, veh: VehicleConfig, puff_radius: float,
                 fixed: tuple[float, float, float], dist_threshold: float) -> None:
        self.cfg = cfg
        self.veh = veh
        self.puff = puff_radius
        self.fixed = np.asarray(fixed, float) / float(sum(fixed))
        self.dist_threshold = dist_threshold
        self.levels = np.asarray(cfg.levels, float)
        self.tau = np.full((3, len(self.levels)), cfg.tau0)

    def summary(self) -> tuple[tuple[float, float, float], float]:
        """The level with the most pheromone for each weight, and the largest tau."""
        best = self.levels[np.argmax(self.tau, axis=1)]
        return (float(best[0]), float(best[1]), float(best[2])), float(self.tau.max())

    def adapt(self, ev: Evaluation, sensed: Sensed, x: float, y: float, accel: float,
              rng: np.random.Generator, route_ahead: np.ndarray | None = None) -> Adaptation:
        """One dense-area step. ``route_ahead (R, 2)``: the global route's polyline ahead of the
        ego; with ``route_gaps_only`` only the gaps it passes through earn pheromone."""
        cfg = self.cfg
        dense = sensed.count >= cfg.dense_threshold
        if not dense or not ev.admissible.any():
            return Adaptation(self.fixed, dense, sensed.count, math.nan, False, 0.0, False)
        pairs, dij, segs = gaps(sensed)
        if len(dij) == 0:
            return Adaptation(self.fixed, dense, sensed.count, math.nan, False, 0.0, False)
        ok_gap, reward_gap = self._gap_rewards(sensed, dij, segs, accel, route_ahead)
        k_fixed = int(np.argmax(ev.scores(self.fixed)))
        best_r, best_w, best_gap = self._search(ev, x, y, segs, reward_gap, k_fixed, rng)
        if best_r <= 0.0:
            return Adaptation(self.fixed, True, sensed.count,
                              float(dij[best_gap]) if best_gap >= 0 else math.nan,
                              bool(ok_gap[best_gap]) if best_gap >= 0 else False, 0.0, False)
        weights = np.asarray(best_w)
        if cfg.weights_from == "pheromone":
            weights = self.expected_weights()
        if cfg.final_gate:
            k = int(np.argmax(ev.scores(weights)))
            if not self._keeps_up(ev, np.array([k]), k_fixed)[0]:
                return Adaptation(self.fixed, True, sensed.count, float(dij[best_gap]),
                                  bool(ok_gap[best_gap]), best_r, False)
        return Adaptation(weights, True, sensed.count, float(dij[best_gap]),
                          bool(ok_gap[best_gap]), best_r, True)

    def _gap_rewards(self, sensed: Sensed, dij: np.ndarray, segs: np.ndarray, accel: float,
                     route_ahead: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
        """Which gaps ``(P,)`` are passable (eqs 10-11) and the pheromone each earns (eq 12; 0 for an
        impassable one, and with ``route_gaps_only`` for one the route ahead does not go through)."""
        cfg = self.cfg
        d_s = passing_number(float(np.max(np.abs(sensed.theta))), accel, self.veh, self.puff, cfg)
        ok_gap = passable(dij, d_s, cfg.sigma)
        reward_gap = np.where(ok_gap, deposit(dij, float(dij.min()), float(dij.max()), cfg), 0.0)
        if cfg.route_gaps_only and route_ahead is not None and len(route_ahead) >= 2:
            # the passable gaps the global route goes through: a narrow gap off the route
            # often leads into a pocket between obstacles (measured on the kinematic fields)
            on_route = _segments_cross(route_ahead, segs)
            reward_gap = np.where(on_route, reward_gap, 0.0)
        return ok_gap, reward_gap

    def _search(self, ev: Evaluation, x: float, y: float, segs: np.ndarray, reward_gap: np.ndarray,
                k_fixed: int, rng: np.random.Generator) -> tuple[float, np.ndarray, int]:
        """The colony's iterations over the weight levels (eq 1, step 6, eq 12's deposit), updating
        the pheromone: the best reward, its weights and the gap its trajectory crosses (-1: none)."""
        cfg = self.cfg
        t_line = np.concatenate([[0.0], ev.t])   # time at each polyline vertex
        free_needed = min(ev.t_free[k_fixed], float(ev.t[-1])) if cfg.gate and cfg.gate_free else -np.inf
        heading_needed = ev.raw[k_fixed, 0] - cfg.gate_heading_rad if cfg.gate else -np.inf
        # the same draws as one call per iteration
        noise = rng.gumbel(size=(cfg.iterations, cfg.ants, 3, len(self.levels)))
        best_w = np.empty(3)
        best_r, best_gap = _colony(self.tau, noise, self.levels, cfg.alpha, np.ascontiguousarray(ev.terms, float),
                                   np.ascontiguousarray(ev.admissible, np.bool_), x, y,
                                   np.ascontiguousarray(ev.poses, float),
                                   np.ascontiguousarray(segs, float), t_line, np.ascontiguousarray(ev.t_free, float),
                                   np.ascontiguousarray(ev.raw[:, 0], float), reward_gap, heading_needed, free_needed,
                                   1.0 - cfg.rho, cfg.tau_min, cfg.tau_max, best_w)
        return best_r, (best_w if best_r > -1.0 else self.fixed), best_gap

    def expected_weights(self) -> np.ndarray:
        """The colony's weights: each weight's levels averaged with eq 1's probabilities
        ``tau^alpha / sum tau^alpha``, then normalised (step 6)."""
        p = self.tau ** self.cfg.alpha
        p = p / p.sum(axis=1, keepdims=True)
        w = p @ self.levels
        return w / w.sum()

    def _keeps_up(self, ev: Evaluation, idx: np.ndarray, k_fixed: int) -> np.ndarray:
        """(len(idx),) bool: candidates whose heading term (raw, rad) is at most
        ``gate_heading_rad`` below the fixed weights' choice and (``gate_free``) that keep the
        distance threshold at least as long as it does (or over the whole horizon)."""
        cfg = self.cfg
        ok = ev.raw[idx, 0] >= ev.raw[k_fixed, 0] - cfg.gate_heading_rad
        if cfg.gate_free:
            ok &= ev.t_free[idx] >= min(ev.t_free[k_fixed], float(ev.t[-1]))
        return ok
