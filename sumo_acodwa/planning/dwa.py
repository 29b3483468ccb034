"""Dynamic window approach (paper eqs 4-8, Table 1), all rollouts at once.

One control step:

1. :func:`dynamic_window`: ``U_s`` (eq 4) intersected with ``U_d`` (eq 6): speeds
   reachable within one control period ``dt`` from the current ``(v, w)``.
2. :func:`sample_candidates`: the window sampled at the Table 1 resolutions.
3. :func:`rollout_poses`: constant ``(v, w)`` unicycle arcs in closed form,
   sampled every ``sample_dt_s`` (finer at speed: at most ``max_sample_spacing_m``
   between samples) over ``predict_time_s``.
4. :func:`static_clearance` (planning/footprint_clearance.py) and :func:`moving_clearance`: a lower bound on the
   clearance of the ego's *rectangle* at every sample: boundary points of the
   footprint looked up in the clearance field (static obstacles, road edge);
   moving obstacles predicted to each sample time (along their paths ahead, else at
   constant velocity: :meth:`ShapeSet.motion <sumo_acodwa.geometry.ShapeSet.motion>`).
5. :func:`admissibility`: eq 5. A candidate is admissible when, braking at the
   limits after one control period, the car stops (along the same arc) before
   the first sample whose clearance falls under the threshold, and short of where each
   leader would stand if it braked now (:func:`leader_stops`, the car-following rule).
6. :func:`objective_terms` and :func:`normalise_terms`: eq 8's heading,
   clearance and speed terms, each normalised to [0, 1] over the admissible set.

:func:`evaluate` runs steps 1-6 for one ego state. The DWA controller's scorer
(planning/dwa_control.py) combines the terms with its weights; the safety filter (planning/safety.py) checks the
best candidates against exact geometry and falls back to maximum braking when nothing
is admissible; :class:`OscillationGuard` guards against oscillation.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, replace

import numpy as np

from sumo_acodwa.config import DWAConfig, VehicleConfig
from sumo_acodwa.geometry import Rect, ShapeSet, standing_rects
from sumo_acodwa.jit import inline_kernel, kernel
from sumo_acodwa.planning.clearance_field import ClearanceField
from sumo_acodwa.planning.footprint_clearance import (  # noqa: F401  (re-exported)
    FINE_SPACING_M,
    centreline_cover,
    exact_static_clearance,
    footprint_points,
    static_clearance,
)
from sumo_acodwa.planning.lanes import LaneMap
from sumo_acodwa.planning.world import EgoState


@dataclass(frozen=True)
class Window:
    """The dynamic window ``U_s & U_d``: speed [m/s] and yaw-rate [rad/s] bounds."""

    v_lo: float
    v_hi: float
    w_lo: float
    w_hi: float


def dynamic_window(v: float, w: float, veh: VehicleConfig, dt: float) -> Window:
    """Eq 4 (``0 <= v <= v_max``, ``|w| <= w_max``) intersected with eq 6 (one period of accel)."""
    v_lo = max(0.0, v - veh.decel_mps2 * dt)
    v_hi = min(veh.v_max_mps, v + veh.accel_mps2 * dt)
    w_lo = max(-veh.w_max_radps, w - veh.dw_max_radps2 * dt)
    w_hi = min(veh.w_max_radps, w + veh.dw_max_radps2 * dt)
    if v_hi < v_lo:  # v above v_max (e.g. SUMO start speed): brake towards it
        v_hi = v_lo
    if w_hi < w_lo:
        w_hi = w_lo = min(max(w, -veh.w_max_radps), veh.w_max_radps)
    return Window(v_lo, v_hi, w_lo, w_hi)


def _axis(lo: float, hi: float, res: float) -> np.ndarray:
    n = int(math.floor((hi - lo) / res + 1e-9)) + 1
    vals = lo + res * np.arange(n)
    if hi - vals[-1] > 1e-9:
        vals = np.append(vals, hi)
    return vals


def sample_candidates(win: Window, dwa: DWAConfig, veh: VehicleConfig) -> tuple[np.ndarray, np.ndarray]:
    """The window sampled at the Table 1 resolutions, both edges included; ``(C,)`` v and w."""
    vs = _axis(win.v_lo, win.v_hi, dwa.v_res_mps)
    ws = _axis(win.w_lo, win.w_hi, dwa.w_res_radps)
    if win.w_lo < 0.0 < win.w_hi and not np.any(np.abs(ws) < 1e-12):
        ws = np.sort(np.append(ws, 0.0))  # always offer driving straight
    V, W = np.meshgrid(vs, ws, indexing="ij")
    v, w = V.ravel(), W.ravel()
    if veh.curvature_limit:
        ok = np.abs(w) <= v * math.tan(veh.max_steer_rad) / veh.wheelbase_m + 1e-12
        if ok.any():
            v, w = v[ok], w[ok]
    return v, w


def sample_times(win: Window, dwa: DWAConfig, radius: float, dt_control: float) -> np.ndarray:
    """Rollout sample times ``(S,)`` in (0, predict_time].

    Spaced so that no footprint point moves more than ``max_sample_spacing_m``
    between samples (speed plus yaw rate times the footprint's half diagonal
    ``radius``), and at most ``sample_dt_s`` apart; the control period itself is
    always a sample, so the pose actually commanded is checked.
    """
    rate = win.v_hi + max(abs(win.w_lo), abs(win.w_hi)) * radius
    dt = dwa.sample_dt_s
    if rate > 1e-9:
        dt = min(dt, dwa.max_sample_spacing_m / rate)
    n = max(1, int(math.ceil(dwa.predict_time_s / dt - 1e-9)))
    t = np.linspace(dwa.predict_time_s / n, dwa.predict_time_s, n)
    if dt_control < dwa.predict_time_s and not np.any(np.abs(t - dt_control) < 1e-9):
        t = np.sort(np.append(t, dt_control))
    return t


def rollout_poses(x: float, y: float, yaw: float, v: np.ndarray, w: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Closed-form unicycle arcs: poses ``(C, S, 3)`` after ``t (S,)`` at constant ``(v, w) (C,)``.

    The chord after time t has length ``v t sinc(w t / 2)`` and direction
    ``yaw + w t / 2`` (exact, and continuous at w = 0): :func:`arc_poses` of the arcs.
    """
    return rollouts(x, y, yaw, v, w, t)[0]


def rollouts(x: float, y: float, yaw: float, v: np.ndarray, w: np.ndarray,
             t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`rollout_poses` and the cos and sin of each pose's yaw ``(C, S)``, with the trigonometry
    done once per distinct yaw rate (the window's candidates share a few dozen): the values of
    :func:`arc_poses`, bit for bit."""
    v, t = np.ascontiguousarray(v, np.float64), np.ascontiguousarray(t, np.float64)
    uw, inv = np.unique(w, return_inverse=True)
    turn = uw[:, None] * t[None, :]                     # (U, S), U distinct yaw rates
    mid = yaw + 0.5 * turn
    heading = yaw + turn
    poses = np.empty((len(v), len(t), 3))
    cos_yaw, sin_yaw = np.empty((len(v), len(t))), np.empty((len(v), len(t)))
    _arcs(x, y, v, inv.astype(np.int64), t, np.sinc(turn / (2.0 * np.pi)), np.cos(mid), np.sin(mid), heading,
          np.cos(heading), np.sin(heading), poses, cos_yaw, sin_yaw)
    return poses, cos_yaw, sin_yaw


@kernel
def _arcs(x: float, y: float, v: np.ndarray, iw: np.ndarray, t: np.ndarray, sinc: np.ndarray, cos_mid: np.ndarray,
          sin_mid: np.ndarray, heading: np.ndarray, cos_h: np.ndarray, sin_h: np.ndarray, poses: np.ndarray,
          cos_yaw: np.ndarray, sin_yaw: np.ndarray) -> None:
    """The rollout poses from the per-yaw-rate tables ``(U, S)``; ``iw (C,)`` each candidate's row."""
    for c in range(v.shape[0]):
        u = iw[c]
        for s in range(t.shape[0]):
            chord = (v[c] * t[s]) * sinc[u, s]
            poses[c, s, 0] = x + chord * cos_mid[u, s]
            poses[c, s, 1] = y + chord * sin_mid[u, s]
            poses[c, s, 2] = heading[u, s]
            cos_yaw[c, s] = cos_h[u, s]
            sin_yaw[c, s] = sin_h[u, s]


def arc_poses(x: float, y: float, yaw: float, length: np.ndarray, turn: np.ndarray) -> np.ndarray:
    """Poses ``(..., 3)`` at the end of circular arcs from ``(x, y, yaw)`` of a given path
    length [m] and heading change [rad]: the chord is ``length sinc(turn / 2)`` long, at
    ``yaw + turn / 2``."""
    chord = length * np.sinc(turn / (2.0 * np.pi))
    mid = yaw + 0.5 * turn
    out = np.empty(np.shape(turn) + (3,))
    out[..., 0] = x + chord * np.cos(mid)
    out[..., 1] = y + chord * np.sin(mid)
    out[..., 2] = yaw + turn
    return out


def disc_cover(length: float, width: float) -> tuple[np.ndarray, float]:
    """Discs along the long axis that cover a rectangle: centre offsets ``(n,)`` and radius [m]."""
    n = max(1, int(math.ceil(length / width)) + 1)
    step = length / n
    offs = -0.5 * length + step * (np.arange(n) + 0.5)
    return offs, math.hypot(0.5 * step, 0.5 * width)


def moving_clearance(moving: ShapeSet, moving_dims: np.ndarray, poses: np.ndarray, t: np.ndarray,
                     length: float, width: float, cap: float) -> np.ndarray:
    """Lower bound [m] on the clearance to moving obstacles at each pose ``(C, S)``.

    Each moving obstacle is a rectangle ``moving_dims (K, 3)`` = (yaw, length,
    width) centred on ``moving.centre``, moved to each sample time as
    :meth:`ShapeSet.motion` says (along its path ahead, turning with it, or at its velocity).
    Both it and the ego are covered by discs along their long axes
    (conservative by a few decimetres at the sides). Pairs farther apart
    than ``cap`` plus both bounding radii are skipped.
    """
    C, S = poses.shape[:2]
    out = np.full((C, S), cap)
    if moving.n == 0:
        return out
    e_off, e_r = disc_cover(length, width)
    e_R = math.hypot(0.5 * length, 0.5 * width)
    covers = []
    for k in range(moving.n):
        yaw_k, len_k, wid_k = moving_dims[k]
        if wid_k > len_k:   # cover along the longer side (a stop line across the road is 1 m x 15 m)
            yaw_k, len_k, wid_k = yaw_k + 0.5 * math.pi, wid_k, len_k
        o_off, o_r = disc_cover(len_k, wid_k)
        covers.append((o_off, o_r, math.hypot(0.5 * len_k, 0.5 * wid_k), math.cos(yaw_k), math.sin(yaw_k)))
    n_max = max(len(c[0]) for c in covers)
    o_offs = np.zeros((moving.n, n_max))
    o_n = np.zeros(moving.n, np.int64)
    o_par = np.zeros((moving.n, 4))     # o_r, o_R, cos and sin of the covering axis
    for k, (o_off, o_r, o_R, c_k, s_k) in enumerate(covers):
        o_offs[k, :len(o_off)], o_n[k] = o_off, len(o_off)
        o_par[k] = (o_r, o_R, c_k, s_k)
    if moving.on_paths:
        mo = moving.motion(t)                                                   # (K, S, 3)
        cen = moving.centre[:, None, :] + mo[..., :2]
        dc, ds = np.cos(mo[..., 2]), np.sin(mo[..., 2])
        axc = o_par[:, 2:3] * dc - o_par[:, 3:4] * ds
        axs = o_par[:, 3:4] * dc + o_par[:, 2:3] * ds
        _moving_pairs_posed(np.ascontiguousarray(poses, np.float64), np.ascontiguousarray(cen), axc, axs, o_offs,
                            o_n, np.ascontiguousarray(o_par[:, :2]), np.ascontiguousarray(e_off, np.float64),
                            e_r, e_R, float(cap), out)
        return out
    _moving_pairs(np.ascontiguousarray(poses, np.float64), np.ascontiguousarray(t, np.float64),
                  np.ascontiguousarray(moving.centre, np.float64), np.ascontiguousarray(moving.vel, np.float64),
                  o_offs, o_n, o_par, np.ascontiguousarray(e_off, np.float64), e_r, e_R, float(cap), out)
    return out


@kernel
def _covers_distance(x: float, y: float, cy: float, sy: float, e_off: np.ndarray, ckx: float, cky: float,
                     ok_c: float, ok_s: float, o_offs: np.ndarray, k: int, n: int) -> float:
    """The least distance between the disc centres of the ego's cover (at ``(x, y)``, axis ``(cy, sy)``,
    offsets ``e_off``) and obstacle ``k``'s (at ``(ckx, cky)``, axis ``(ok_c, ok_s)``, its first ``n``
    offsets of ``o_offs``): the discs' radii are the caller's to subtract."""
    d = np.inf
    for i in range(e_off.shape[0]):
        ex = x + cy * e_off[i]
        ey = y + sy * e_off[i]
        for j in range(n):
            d = min(d, math.hypot(ex - (ckx + ok_c * o_offs[k, j]), ey - (cky + ok_s * o_offs[k, j])))
    return d


@inline_kernel
def _sample_box(poses: np.ndarray, s: int) -> tuple[float, float, float, float]:
    """The box ``x0, y0, x1, y1`` [m] of every candidate's pose at sample ``s`` of ``poses (C, S, 3)``."""
    x0, y0 = np.inf, np.inf
    x1, y1 = -np.inf, -np.inf
    for c in range(poses.shape[0]):
        x0, x1 = min(x0, poses[c, s, 0]), max(x1, poses[c, s, 0])
        y0, y1 = min(y0, poses[c, s, 1]), max(y1, poses[c, s, 1])
    return x0, y0, x1, y1


@kernel
def _moving_pairs(poses: np.ndarray, t: np.ndarray, centre: np.ndarray, vel: np.ndarray, o_offs: np.ndarray,
                  o_n: np.ndarray, o_par: np.ndarray, e_off: np.ndarray, e_r: float, e_R: float, cap: float,
                  out: np.ndarray) -> None:
    """moving_clearance's pairs: each pose ``(C, S, 3)`` against each obstacle at the sample's time,
    the disc covers' distance where the bounding circles come within ``cap``, into ``out``. An obstacle
    that at a sample lies beyond that on one axis from the box of all candidates' poses then (at 100
    egos most of the hundred an ego sees) is passed over for all of them at once: each pose lies in the
    box, so the pose's own test (the first below) would pass it over too."""
    C, S = out.shape
    near = np.empty(centre.shape[0], np.int64)
    for s in range(S):
        x0, y0, x1, y1 = _sample_box(poses, s)
        n = 0
        for k in range(centre.shape[0]):
            ckx = centre[k, 0] + t[s] * vel[k, 0]
            cky = centre[k, 1] + t[s] * vel[k, 1]
            if max(x0 - ckx, ckx - x1, y0 - cky, cky - y1) - e_R - o_par[k, 1] > cap + 1e-6:
                continue
            near[n] = k
            n += 1
        for c in range(C if n else 0):
            x, y = poses[c, s, 0], poses[c, s, 1]
            trig = False
            cy, sy = 0.0, 0.0
            for q in range(n):
                k = near[q]
                ckx = centre[k, 0] + t[s] * vel[k, 0]
                cky = centre[k, 1] + t[s] * vel[k, 1]
                o_r, o_R, ok_c, ok_s = o_par[k, 0], o_par[k, 1], o_par[k, 2], o_par[k, 3]
                # far on one axis (hypot is never below it; the margin covers its rounding), or far
                if max(abs(x - ckx), abs(y - cky)) - e_R - o_R > cap + 1e-6 or \
                        not math.hypot(x - ckx, y - cky) - e_R - o_R < cap:
                    continue
                if not trig:
                    cy, sy, trig = math.cos(poses[c, s, 2]), math.sin(poses[c, s, 2]), True
                d = _covers_distance(x, y, cy, sy, e_off, ckx, cky, ok_c, ok_s, o_offs, k, o_n[k])
                out[c, s] = min(out[c, s], d - e_r - o_r)


@kernel
def _moving_pairs_posed(poses: np.ndarray, cen: np.ndarray, axc: np.ndarray, axs: np.ndarray, o_offs: np.ndarray,
                        o_n: np.ndarray, o_rR: np.ndarray, e_off: np.ndarray, e_r: float, e_R: float, cap: float,
                        out: np.ndarray) -> None:
    """:func:`_moving_pairs` with each obstacle's centre ``cen (K, S, 2)`` and covering axis (cos
    ``axc``, sin ``axs``, ``(K, S)``) given at every sample."""
    C, S = out.shape
    near = np.empty(cen.shape[0], np.int64)
    for s in range(S):
        x0, y0, x1, y1 = _sample_box(poses, s)
        n = 0
        for k in range(cen.shape[0]):
            ckx, cky = cen[k, s, 0], cen[k, s, 1]
            if max(x0 - ckx, ckx - x1, y0 - cky, cky - y1) - e_R - o_rR[k, 1] > cap + 1e-6:
                continue
            near[n] = k
            n += 1
        for c in range(C if n else 0):
            x, y = poses[c, s, 0], poses[c, s, 1]
            trig = False
            cy, sy = 0.0, 0.0
            for q in range(n):
                k = near[q]
                ckx, cky = cen[k, s, 0], cen[k, s, 1]
                o_r, o_R, ok_c, ok_s = o_rR[k, 0], o_rR[k, 1], axc[k, s], axs[k, s]
                if max(abs(x - ckx), abs(y - cky)) - e_R - o_R > cap + 1e-6 or \
                        not math.hypot(x - ckx, y - cky) - e_R - o_R < cap:
                    continue
                if not trig:
                    cy, sy, trig = math.cos(poses[c, s, 2]), math.sin(poses[c, s, 2]), True
                d = _covers_distance(x, y, cy, sy, e_off, ckx, cky, ok_c, ok_s, o_offs, k, o_n[k])
                out[c, s] = min(out[c, s], d - e_r - o_r)


def stop_time(v: np.ndarray, w: np.ndarray, veh: VehicleConfig) -> np.ndarray:
    """Time [s] to brake both speed and yaw rate to zero at their limits, together."""
    return np.maximum(v / veh.brake_decel_mps2, np.abs(w) / veh.brake_yaw_decel_radps2)


def clearance_thresholds(v: np.ndarray, threshold: float, minimum: float, creep_mps: float) -> np.ndarray:
    """The clearance [m] each candidate must keep, ``(C,)``: ``minimum`` at or below the creep
    speed, ``threshold`` (Table 1's distance threshold) from twice the creep speed on, linear
    between. A driver squeezes through a narrow gap at walking pace, not at speed; with
    ``creep_mps = 0`` every candidate keeps ``threshold``.
    """
    v = np.abs(np.asarray(v, float))
    lo = min(minimum, threshold)
    if creep_mps <= 0.0:
        return np.full(v.shape, threshold)
    u = np.clip((v - creep_mps) / creep_mps, 0.0, 1.0)
    return lo + (threshold - lo) * u


def admissibility(clear: np.ndarray, t: np.ndarray, v: np.ndarray, w: np.ndarray, threshold: float | np.ndarray,
                  dt: float, veh: VehicleConfig) -> tuple[np.ndarray, np.ndarray]:
    """Eq 5 with a reaction period: ``(t_free (C,), admissible (C,))``.

    ``t_free`` is the time of the last sample before the first one whose
    clearance is under ``threshold`` (inf when none is). Driving one period at
    ``(v, w)`` and then braking proportionally (the path stays on the arc) covers
    the arc up to time ``dt + stop_time / 2``; the candidate is admissible when
    that is no later than ``t_free`` -- for pure translation this is
    ``v dt + v^2 / (2 b) <= dist(v, w)``, eq 5 plus the reaction distance.
    """
    bad = clear < np.reshape(threshold, (-1, 1))
    first = np.where(bad.any(axis=1), bad.argmax(axis=1), -1)
    t_prev = np.concatenate([[0.0], t])
    t_free = np.where(first >= 0, t_prev[np.maximum(first, 0)], np.inf)
    need = dt + 0.5 * stop_time(v, w, veh)
    return t_free, need <= t_free + 1e-12


def wrap_angle(a: np.ndarray | float) -> np.ndarray:
    return (np.asarray(a) + np.pi) % (2.0 * np.pi) - np.pi


def objective_terms(poses: np.ndarray, t: np.ndarray, clear: np.ndarray, v: np.ndarray, t_free: np.ndarray,
                    target: tuple[float, float], heading_time_s: float, dwa: DWAConfig,
                    w: np.ndarray | None = None) -> np.ndarray:
    """Eq 8's raw terms ``(C, 3)``: heading, dist, speed.

    heading = pi - |angle between the heading at ``heading_time_s`` and the bearing
    from that pose to the target| [rad]. dist, by ``dwa.dist_term``:
    ``"free-distance"`` (default, Fox et al.'s DWA): the arc length driven before
    the clearance first falls under the threshold, ``v * t_free``, capped at
    ``dist_cap_m`` (the cap when nothing is hit within the horizon; 0 for standing
    still, which has no arc: scoring it the cap made standing the best choice in
    front of every gap, the local minimum at v = 0 where the car stood with
    hundreds of admissible candidates that made progress). With the yaw rates ``w`` and
    ``dwa.dist_curvature_tol`` > 0, the distance belongs to the arc's curvature, as in Fox et al.,
    not to its horizon (:func:`curvature_free_distance`);
    ``"clearance"``: the smallest clearance along the rollout, capped at
    ``clearance_cap_m``. speed = v [m/s].
    """
    k = int(np.clip(np.searchsorted(t, heading_time_s - 1e-9), 0, len(t) - 1))
    ph = poses[:, k]
    bearing = np.arctan2(target[1] - ph[:, 1], target[0] - ph[:, 0])
    heading = np.pi - np.abs(wrap_angle(bearing - ph[:, 2]))
    if dwa.dist_term == "clearance":
        dist = np.clip(clear.min(axis=1), 0.0, dwa.clearance_cap_m)
    else:
        dist = np.where(np.isfinite(t_free), np.minimum(np.abs(v) * np.where(np.isfinite(t_free), t_free, 0.0),
                                                        dwa.dist_cap_m), dwa.dist_cap_m)
        if w is not None and dwa.dist_curvature_tol > 0.0:
            dist = curvature_free_distance(dist, v, w, t_free, float(t[-1]), dwa.dist_curvature_tol, dwa.dist_cap_m)
        dist = np.where(np.abs(v) < 1e-9, 0.0, dist)
    return np.stack([heading, dist, v], axis=1)


def curvature_free_distance(dist: np.ndarray, v: np.ndarray, w: np.ndarray, t_free: np.ndarray, horizon_s: float,
                            tol: float, cap: float) -> np.ndarray:
    """The free distances ``dist (C,)`` with each forward arc that stays clear through its horizon given
    the least free distance of the hit forward arcs whose curvature ``w / v`` lies within ``tol`` [1/m]
    of its own, but no less than its own reach ``v * horizon_s`` and no more than ``cap`` [m].

    Arcs of one curvature run along one path whatever their speed; a slow one merely ends its
    horizon sooner. Scoring the cap for it, and ``v * t_free`` for a faster arc of that path that
    reaches the obstacle (``tol`` 0, the default), makes the slowest arcs short of an obstacle the best
    by the whole of the dist term: beside a van, a car swinging out round it creeps at 1-2 m/s with
    every arc admissible. An arc with no hit arc of its curvature keeps the cap."""
    fwd = v > 1e-9
    hit = fwd & np.isfinite(t_free)
    free = fwd & ~np.isfinite(t_free)
    if not hit.any() or not free.any():
        return dist
    kap = np.where(fwd, w / np.where(fwd, v, 1.0), 0.0)
    order = np.argsort(kap[hit], kind="stable")
    kh = kap[hit][order]
    dh = np.append((v * np.where(hit, t_free, 0.0))[hit][order], np.inf)    # the inf: an index past the end
    fi = np.flatnonzero(free)
    lo = np.searchsorted(kh, kap[fi] - tol, side="left")
    hi = np.searchsorted(kh, kap[fi] + tol, side="right")
    # the least over each [lo, hi): the even entries of reduceat over the interleaved bounds
    least = np.minimum.reduceat(dh, np.stack([lo, hi], axis=1).ravel())[::2]
    near = hi > lo
    out = dist.copy()
    out[fi[near]] = np.clip(np.maximum(least[near], v[fi[near]] * horizon_s), None, cap)
    return out


def normalise_terms(raw: np.ndarray, admissible: np.ndarray, mode: str = "minmax",
                    floors: tuple[float, float, float] = (0.0, 0.0, 0.0)) -> np.ndarray:
    """Each term scaled into [0, 1] over the admissible candidates.

    ``"minmax"`` (default) maps ``[min, min + max(range, floor)]`` of the
    admissible values onto [0, 1]: the full range when it is physically
    meaningful, but a spread smaller than the term's floor (e.g. clearances
    that differ by centimetres) is not blown up to the full range -- pure
    min-max normalisation (floors 0) stalls the car in front of obstacles,
    where standing still wins the clearance term 1 to 0. ``"max"`` divides each term by its admissible maximum.
    Terms are >= 0.
    """
    out = np.zeros_like(raw)
    if not admissible.any():
        return out
    hi = raw[admissible].max(axis=0)
    if mode == "max":
        ok = hi > 1e-12
        out[:, ok] = np.clip(raw[:, ok] / hi[ok], 0.0, None)
        return out
    lo = raw[admissible].min(axis=0)
    span = np.maximum(hi - lo, np.asarray(floors, float))
    ok = span > 1e-12
    out[:, ok] = np.clip((raw[:, ok] - lo[ok]) / span[ok], 0.0, 1.0)
    return out


@dataclass(frozen=True)
class Evaluation:
    """Every candidate of one step, scored and ready for any weight vector."""

    v: np.ndarray            # (C,)
    w: np.ndarray            # (C,)
    t: np.ndarray            # (S,)
    poses: np.ndarray        # (C, S, 3)
    clear: np.ndarray        # (C, S) clearance lower bound [m]
    admissible: np.ndarray   # (C,)
    t_free: np.ndarray       # (C,)
    raw: np.ndarray          # (C, 3)
    terms: np.ndarray        # (C, 3) normalised
    threshold: float         # Table 1's distance threshold in force this step [m]
    window: Window
    normalisation: str = "minmax"
    floors: tuple[float, float, float] = (0.0, 0.0, 0.0)
    thresholds: np.ndarray | None = None   # (C,) clearance each candidate keeps (creeping) [m]

    def restricted(self, admissible: np.ndarray) -> Evaluation:
        """The same candidates with a smaller admissible set (terms normalised over it)."""
        if np.array_equal(admissible, self.admissible):
            return self
        return replace(self, admissible=admissible,
                       terms=normalise_terms(self.raw, admissible, self.normalisation, self.floors))

    def scores(self, weights: np.ndarray) -> np.ndarray:
        """G for weight vectors ``(3,)`` -> ``(C,)`` or ``(A, 3)`` -> ``(C, A)``; -inf if inadmissible."""
        g = self.terms @ np.asarray(weights, float).T
        mask = self.admissible if g.ndim == 1 else self.admissible[:, None]
        return np.where(mask, g, -np.inf)


def evaluate(ego: EgoState, field: ClearanceField, moving: ShapeSet, moving_dims: np.ndarray,
             target: tuple[float, float], dt: float, veh: VehicleConfig, dwa: DWAConfig, heading_time_s: float,
             current_clearance: float, v_cap: float | None = None, refine: str = "auto",
             min_clearance: float | None = None, obstacles: ShapeSet | None = None,
             lanes: LaneMap | None = None, keep_lane: bool = False) -> Evaluation:
    """Score every candidate of the dynamic window (the vectorised hot path).

    ``ego``: the pose, speed, yaw rate and footprint the window starts from; ``moving``,
    ``moving_dims``: the moving obstacles and their (yaw, length, width) ``(n, 3)``;
    ``current_clearance``: the ego's clearance now [m]; ``v_cap``: a speed cap [m/s] on the
    window; ``obstacles``: the static obstacles for the exact refinement (``refine="auto"``); ``lanes``: the
    lanes' directions, for the escape from moving obstacles (:func:`_escape_moving`; None: not lane-aware);
    ``keep_lane``: no pass through the oncoming lane is near, so an oncoming lane is no way for that escape
    to go even without a lane of the car's direction beside it (:func:`_escape_road`).

    Each candidate keeps :func:`clearance_thresholds` of its speed: the distance threshold
    at speed, down to ``min_clearance`` (default: the threshold, no creeping) when creeping.
    """
    x, y, yaw, v0, w0, length, width = ego.x, ego.y, ego.yaw, ego.v, ego.w, ego.length, ego.width
    win = dynamic_window(v0, w0, veh, dt)
    if v_cap is not None and v_cap < win.v_hi:
        win = Window(win.v_lo, max(win.v_lo, v_cap), win.w_lo, win.w_hi)
    v, w = sample_candidates(win, dwa, veh)
    t = sample_times(win, dwa, math.hypot(0.5 * length, 0.5 * width), dt)
    poses, cos_yaw, sin_yaw = rollouts(x, y, yaw, v, w, t)
    fp, sp = footprint_points(length, width, dwa.footprint_spacing_m)
    # already closer than the threshold: do not get closer than now (less a margin)
    threshold = min(dwa.dist_threshold_m, max(current_clearance - 0.02, 0.0))
    # creeping keeps the hard minimum; a car already under it (the samples are a few decimetres
    # apart) may not get closer at all: allowing 5 mm a step let a creeping car (0.03 m/s) drift
    # from 0.33 m onto a cone in 10 s; standing (or backing up in recovery) stays possible
    lo = threshold if min_clearance is None else min(min_clearance, threshold,
                                                     max(current_clearance - 1e-4, 0.0))
    thr = clearance_thresholds(v, threshold, lo, dwa.creep_speed_mps)[:, None]     # (C, 1)
    # exact per-candidate minima are needed below the cap of the clearance term, else only near the threshold
    exact_below = dwa.clearance_cap_m if dwa.dist_term == "clearance" else thr
    # the samples that decide eq 5: up to one control period plus half the stopping time
    relevant = t[None, :] <= (dt + 0.5 * stop_time(v, w, veh))[:, None] + t[0] + 1e-9
    clear = static_clearance(field, poses, length, width, fp, sp, thr, exact_below, refine,
                             obstacles if refine == "auto" else None, relevant, (cos_yaw, sin_yaw))
    gaps = None
    if dwa.rear_gap_decel_mps2 > 0.0 and moving.n:
        # vehicles coming from behind its way: gap acceptance instead of their prediction through the ego
        rear = rear_traffic(moving, moving_dims, ego)
        if rear.any():
            gaps = rear_gaps(moving.subset(rear), moving_dims[rear], ego, poses, t, v, dwa)
            moving, moving_dims = moving.subset(~rear), moving_dims[~rear]
    clear, held = _moving_clearance(moving, moving_dims, poses, t, clear, length, width, dwa)
    t_free, adm = admissibility(clear, t, v, w, thr[:, 0], dt, veh)
    adm &= _room_for_leaders(moving, moving_dims, ego, poses, t, clear, v, w, thr[:, 0], dt, veh, dwa)
    if gaps is not None:
        adm = _gap_accepted(adm, gaps)
    if held is not None:
        adm = _escape_moving(adm, held[0], held[1], thr, lo, _escape_road(ego, lanes, poses, keep_lane))
    if dwa.escape_inside and not adm.any() and win.v_lo <= 0.0 and current_clearance < dwa.dist_threshold_m:
        adm = escape_inside(ego, field, obstacles, moving, moving_dims, poses, held, relevant, dwa.clearance_cap_m,
                            dwa.dist_threshold_m)
    raw = objective_terms(poses, t, clear, v, t_free, target, heading_time_s, dwa, w)
    floors = (dwa.floor_heading_rad, dwa.floor_dist_m, dwa.floor_speed_mps)
    return Evaluation(v, w, t, poses, clear, adm, t_free, raw, normalise_terms(raw, adm, dwa.normalisation, floors),
                      threshold, win, dwa.normalisation, floors, thr[:, 0])


def _moving_clearance(moving: ShapeSet, moving_dims: np.ndarray, poses: np.ndarray, t: np.ndarray,
                      clear: np.ndarray, length: float, width: float,
                      dwa: DWAConfig) -> tuple[np.ndarray, tuple[np.ndarray, np.ndarray] | None]:
    """The static clearance ``clear (C, S)`` lowered by the moving obstacles', and the clearance to
    the ones in motion over the rollout and its end pose held ``dwa.moving_hold_s`` longer with its
    sample times (``(C, S + H)``, ``(S + H,)``; None without obstacles in motion)."""
    if moving.n:
        standing = np.hypot(moving.vel[:, 0], moving.vel[:, 1]) < 0.1
        if standing.any():
            # standing ones (a car waiting, a stop line) only need eq 5's braking check
            st = np.flatnonzero(standing)
            clear = np.minimum(clear, moving_clearance(moving.subset(standing), moving_dims[st], poses, t,
                                                       length, width, dwa.clearance_cap_m))
            moving, moving_dims = moving.subset(~standing), moving_dims[np.flatnonzero(~standing)]
    if not moving.n:
        return clear, None
    # moving obstacles over the rollout and, because a car that stops short is still hit,
    # at its final pose held for dwa.moving_hold_s more (one pass over both)
    hold_t = t[-1] + np.arange(1, int(math.ceil(dwa.moving_hold_s / 0.25)) + 1) * 0.25
    all_t = np.concatenate([t, hold_t])
    held = np.concatenate([poses, np.repeat(poses[:, -1:, :], len(hold_t), axis=1)], axis=1)
    clear_held = moving_clearance(moving, moving_dims, held, all_t, length, width, dwa.clearance_cap_m)
    return np.minimum(clear, clear_held[:, :len(t)]), (clear_held, all_t)


#: a moving vehicle whose heading [rad] is at most this far from the ego's, its centre ahead of the ego's,
#: is a leader (:func:`leader_stops`); crossing and oncoming vehicles are not: their stops do not bound
#: the ego's, and an oncoming car's stop in the lane the ego passes a parked car through would hold the
#: ego back for a car that does not brake
LEADER_YAW_RAD = math.radians(60.0)
#: a vehicle slower than this [m/s] stands: eq 5 already checks it where it is (:func:`_moving_clearance`)
STANDING_MPS = 0.1


def leader_stops(moving: ShapeSet, moving_dims: np.ndarray, ego: EgoState,
                 decel_mps2: float) -> tuple[ShapeSet, np.ndarray] | None:
    """Where the vehicles ahead of the ego going its way (:data:`LEADER_YAW_RAD`) would stand if they
    braked now at ``decel_mps2`` [m/s^2]: standing rectangles and their (yaw, length, width) ``(K, 3)``
    (None without such a vehicle).

    A leader is predicted at its speed (:mod:`sumo_acodwa.prediction`), and a follower that keeps clear
    of that prediction alone may follow it at the distance threshold at any speed: when the leader
    then brakes at its limit, the follower, braking as hard one control period later, closes the gap
    by its speed times that period and runs into it. The car-following rule (Krauss; SUMO's safe
    speed) keeps the room to stop behind the leader's stop: eq 5 with these rectangles as standing
    obstacles. A leader on a path stops along it (:meth:`PathPrediction.braking
    <sumo_acodwa.prediction.PathPrediction.braking>`), one without a path straight on.
    """
    if moving.n == 0:
        return None
    speed = np.hypot(moving.vel[:, 0], moving.vel[:, 1])
    head = np.arctan2(moving.vel[:, 1], moving.vel[:, 0])
    ahead = (moving.centre[:, 0] - ego.x) * math.cos(ego.yaw) + (moving.centre[:, 1] - ego.y) * math.sin(ego.yaw)
    sel = np.flatnonzero((speed >= STANDING_MPS) & (ahead > 0.0)
                         & (np.abs(wrap_angle(head - ego.yaw)) <= LEADER_YAW_RAD))
    if len(sel) == 0:
        return None
    sub, dims, v = moving.subset(sel), moving_dims[sel], speed[sel]
    d = np.abs(float(decel_mps2))
    mo = np.zeros((len(sel), 3))
    mo[:, :2] = sub.vel * (0.5 * v / d)[:, None]          # straight on: v^2 / (2 d) along the velocity
    if sub.paths is not None and sub.paths.has.any():
        braked = sub.paths.braking(d)
        mo[braked.has] = braked.motion(np.array([float(v.max()) / d + 1.0]))[:, 0]
    yaw = dims[:, 0] + mo[:, 2]
    rects = [Rect(float(c[0] + m[0]), float(c[1] + m[1]), float(y), float(dm[1]), float(dm[2]),
                  id=f"stop:{i}", kind="vehicle")
             for c, m, y, dm, i in zip(sub.centre, mo, yaw, dims, sub.ids)]
    return ShapeSet.from_shapes(rects), np.stack([yaw, dims[:, 1], dims[:, 2]], -1)


def _room_for_leaders(moving: ShapeSet, moving_dims: np.ndarray, ego: EgoState, poses: np.ndarray, t: np.ndarray,
                      clear: np.ndarray, v: np.ndarray, w: np.ndarray, thr: np.ndarray, dt: float,
                      veh: VehicleConfig, dwa: DWAConfig) -> np.ndarray:
    """``(C,)``: the candidates that, braking after one period (eq 5), stop short of every leader's stop
    (:func:`leader_stops`, the leaders braking at the ego's own limit ``veh.decel_mps2``) by their
    threshold ``thr (C,)``; ``clear (C, S)`` the clearance to everything else."""
    stops = leader_stops(moving, moving_dims, ego, veh.decel_mps2)
    if stops is None:
        return np.ones(len(v), bool)
    ghosts, dims = stops
    c = np.minimum(clear, moving_clearance(ghosts, dims, poses, t, ego.length, ego.width, dwa.clearance_cap_m))
    return admissibility(c, t, v, w, thr, dt, veh)[1]


#: the lane a vehicle from behind drives in (:func:`rear_gaps`): its width plus this either side [m] (a 3.2 m
#: lane for a 1.8 m car: SUMO's drivers brake for the ego's body over their lane, not only in their way)
REAR_SIDE_M = 0.7
#: the spacing [m] of the points along a vehicle's predicted path in :func:`rear_gaps`
REAR_PATH_STEP_M = 1.0


def rear_traffic(moving: ShapeSet, moving_dims: np.ndarray, ego: EgoState) -> np.ndarray:
    """``(K,)`` bool: the vehicles coming from behind the ego its way: in motion (:data:`STANDING_MPS`),
    heading within :data:`LEADER_YAW_RAD` of the ego's, their front behind the ego's rear along the ego's
    heading (a vehicle beside the ego is none: it is predicted as every other)."""
    if moving.n == 0:
        return np.zeros(0, bool)
    speed = np.hypot(moving.vel[:, 0], moving.vel[:, 1])
    head = np.arctan2(moving.vel[:, 1], moving.vel[:, 0])
    fx = moving.centre[:, 0] + 0.5 * moving_dims[:, 1] * np.cos(head)
    fy = moving.centre[:, 1] + 0.5 * moving_dims[:, 1] * np.sin(head)
    front = (fx - ego.x) * math.cos(ego.yaw) + (fy - ego.y) * math.sin(ego.yaw)
    return (speed >= STANDING_MPS) & (np.abs(wrap_angle(head - ego.yaw)) <= LEADER_YAW_RAD) \
        & (front < -0.5 * ego.length)


def rear_gaps(rear: ShapeSet, rear_dims: np.ndarray, ego: EgoState, poses: np.ndarray, t: np.ndarray,
              v: np.ndarray, dwa: DWAConfig) -> np.ndarray:
    """``(C,)`` bool: the candidates the vehicles coming from behind (:func:`rear_traffic`) accept in front
    of them.

    Each vehicle is predicted along its path (or straight on) at its speed ``v_f``; its lane is the strip
    ``w/2 +`` :data:`REAR_SIDE_M` either side of its centre's path. A candidate that puts a point of the
    body into that lane ahead of the vehicle's rear (at the first sample that does: it enters the lane in
    front of the vehicle) is accepted when the gap ``g`` from the vehicle's front to that point then holds
    what the vehicle needs to stay behind the ego braking comfortably, MOBIL's safety criterion for the new
    follower and SUMO's Krauss safe gap: ``g >= v_f tau + (v_f^2 - v_e^2) / (2 b) + m`` (at least ``m``),
    ``v_e`` the candidate's speed along the vehicle's path, ``b = dwa.rear_gap_decel_mps2``, ``tau =
    dwa.rear_gap_reaction_s``, ``m = dwa.rear_gap_margin_m``.

    A car with part of its body over that lane already (a lane change begun before the vehicle came into
    sight) is also accepted on candidates that go no deeper into it over the whole rollout: without the
    gap it stays or pulls back, and the vehicle passes. A car with its centre in that lane is in front of the vehicle in its
    lane: the vehicle sets no condition, it is its driver's to keep the distance, as SUMO's drivers do
    behind a leader."""
    C = poses.shape[0]
    ok = np.ones(C, bool)
    if rear.n == 0:
        return ok
    b = dwa.rear_gap_decel_mps2
    speed = np.hypot(rear.vel[:, 0], rear.vel[:, 1])
    far = speed * dwa.rear_gap_reaction_s + speed * speed / (2.0 * b) + dwa.rear_gap_margin_m
    dtp = REAR_PATH_STEP_M / float(speed.max())
    t_end = float(t[-1]) + float(np.max((far + rear_dims[:, 1] + ego.length) / speed)) + dtp
    tau = np.arange(0.0, t_end + dtp, dtp)
    path = rear.centre[:, None, :] + rear.motion(tau)[..., :2]                  # (K, M, 2)
    fp = np.ascontiguousarray(footprint_points(ego.length, ego.width, 1.0)[0], np.float64)
    here = np.array([[[ego.x, ego.y, ego.yaw]]])
    poses, t, v = (np.ascontiguousarray(a, np.float64) for a in (poses, t, v))
    m = dwa.rear_gap_margin_m
    for k in range(rear.n):
        vk = float(speed[k])
        args = (np.ascontiguousarray(path[k]), dtp, vk, float(rear_dims[k, 1]), 0.5 * float(rear_dims[k, 2])
                + REAR_SIDE_M, fp)
        now = np.full((4, 1), np.nan)
        _rear_gap_kernel(here, np.zeros(1), np.zeros(1), *args, now)
        if now[3, 0] > 0.0:
            continue          # its centre in the lane: in front of it, its driver keeps the distance
        out = np.full((4, C), np.nan)
        _rear_gap_kernel(poses, t, v, *args, out)
        gap, ve, depth = out[0], out[1], out[2]
        enters = np.isfinite(gap)
        need = np.maximum(m, vk * dwa.rear_gap_reaction_s + (vk * vk - ve * ve) / (2.0 * b) + m)
        fine = ~enters | (np.where(enters, gap, 0.0) >= need)
        if np.isfinite(now[2, 0]):    # partly in its lane already: or no deeper
            fine |= np.where(np.isfinite(depth), depth, 0.0) <= now[2, 0] + 1e-3
        ok &= fine
    return ok


#: :func:`_rear_gap_kernel` bounds its path's segments in blocks of this many [-]
REAR_BLOCK = 8


@kernel
def _rear_gap_kernel(poses: np.ndarray, t: np.ndarray, v: np.ndarray, path: np.ndarray, dtp: float, vk: float,
                     lk: float, half: float, fp: np.ndarray, out: np.ndarray) -> None:
    """:func:`rear_gaps` for one vehicle on its path ``path (M, 2)`` (its centre every ``dtp`` seconds at
    speed ``vk``, length ``lk``; ``half`` the lane's half width). Per candidate ``c`` into ``out[:, c]``
    (nan where none): at the first sample whose body points ``fp (F, 2)`` lie in the lane ahead of the
    vehicle's rear, the gap from its front [m] (row 0) and the candidate's speed along the path (row 1);
    the deepest any point lies inside the lane's edge over all samples (row 2); 1 where the pose's centre
    lies in the lane at the first sample (row 3).

    A sample's lane is that of the path's segment nearest the pose's centre (:func:`_nearest_segment`).
    A pose whose centre lies farther from that segment's line than the lane's half width and the body's
    reach has no point in the lane and is passed over."""
    C, S = poses.shape[0], poses.shape[1]
    nb = (path.shape[0] - 1 + REAR_BLOCK - 1) // REAR_BLOCK
    circles = np.empty((max(nb, 1), 3))
    _segment_blocks(path, circles)
    reach = 0.0                          # the body points' farthest from its centre [m]
    for j in range(fp.shape[0]):
        reach = max(reach, math.hypot(fp[j, 0], fp[j, 1]))
    for c in range(C):
        prev = -1                        # the segment nearest the sample before (-1: none yet)
        for s in range(S):
            x, y, yaw = poses[c, s, 0], poses[c, s, 1], poses[c, s, 2]
            bi = _nearest_segment(path, circles, nb, x, y, prev)
            if bi < 0:
                continue
            prev = bi
            dx, dy = path[bi + 1, 0] - path[bi, 0], path[bi + 1, 1] - path[bi, 1]
            seg = math.hypot(dx, dy)
            ux, uy = dx / seg, dy / seg
            ox, oy = path[bi, 0], path[bi, 1]
            lat = -(x - ox) * uy + (y - oy) * ux
            if s == 0 and abs(lat) < half:
                out[3, c] = 1.0
            if abs(lat) > half + reach + 1e-9:
                continue                 # no body point in the lane
            cy, sy = math.cos(yaw), math.sin(yaw)
            g, deep = np.inf, -np.inf
            for j in range(fp.shape[0]):
                px = x + cy * fp[j, 0] - sy * fp[j, 1]
                py = y + sy * fp[j, 0] + cy * fp[j, 1]
                inside = half - abs(-(px - ox) * uy + (py - oy) * ux)
                if inside <= 0.0:
                    continue
                along = (px - ox) * ux + (py - oy) * uy
                gj = vk * ((bi + along / seg) * dtp - t[s]) - 0.5 * lk    # from the vehicle's front [m]
                if gj >= -lk:     # (behind its rear the ego follows it)
                    g = min(g, gj)
                    deep = max(deep, inside)
            if np.isfinite(g):
                if np.isnan(out[0, c]):
                    out[0, c] = g
                    out[1, c] = max(0.0, v[c] * (cy * ux + sy * uy))
                if np.isnan(out[2, c]) or deep > out[2, c]:
                    out[2, c] = deep


@inline_kernel
def _segment_blocks(path: np.ndarray, out: np.ndarray) -> None:
    """The bounding circle of each block of :data:`REAR_BLOCK` segments of ``path (M, 2)`` into ``out (B,
    3)``: centre [m] (its points' box centre) and radius [m], padded for rounding."""
    nseg = path.shape[0] - 1
    for b in range((nseg + REAR_BLOCK - 1) // REAR_BLOCK):
        lo, hi = b * REAR_BLOCK, min(b * REAR_BLOCK + REAR_BLOCK, nseg)
        x0, x1, y0, y1 = path[lo, 0], path[lo, 0], path[lo, 1], path[lo, 1]
        for m in range(lo, hi + 1):
            x0, x1 = min(x0, path[m, 0]), max(x1, path[m, 0])
            y0, y1 = min(y0, path[m, 1]), max(y1, path[m, 1])
        bx, by, r = 0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.0
        for m in range(lo, hi + 1):
            r = max(r, math.hypot(path[m, 0] - bx, path[m, 1] - by))
        out[b, 0], out[b, 1], out[b, 2] = bx, by, r * (1.0 + 1e-9) + 1e-9


@inline_kernel
def _nearest_segment(path: np.ndarray, circles: np.ndarray, nb: int, x: float, y: float, prev: int) -> int:
    """The segment of ``path (M, 2)`` nearest ``(x, y)`` (the first of them in a tie; segments shorter
    than 1e-6 m left out; -1: none). The search starts from segment ``prev`` (the one nearest a
    rollout's sample before: it moves little between samples; -1: none) and passes over a block of
    :data:`REAR_BLOCK` segments whose bounding circle (``circles (nb, 3)``, :func:`_segment_blocks`)
    lies farther than the best so far: the segment a scan of them all finds (at 30 egos it reads one
    segment in 50-70)."""
    nseg = path.shape[0] - 1
    best, bi = np.inf, -1
    if prev >= 0:
        dx, dy = path[prev + 1, 0] - path[prev, 0], path[prev + 1, 1] - path[prev, 1]
        u = min(max(((x - path[prev, 0]) * dx + (y - path[prev, 1]) * dy) / (dx * dx + dy * dy), 0.0), 1.0)
        best, bi = (x - path[prev, 0] - u * dx) ** 2 + (y - path[prev, 1] - u * dy) ** 2, prev
    for b in range(nb):
        if bi >= 0:
            far = math.sqrt(best) * (1.0 + 1e-9) + 1e-9 + circles[b, 2]
            if (x - circles[b, 0]) ** 2 + (y - circles[b, 1]) ** 2 > far * far:
                continue                 # every segment of the block farther than the best
        for m in range(b * REAR_BLOCK, min(b * REAR_BLOCK + REAR_BLOCK, nseg)):
            dx, dy = path[m + 1, 0] - path[m, 0], path[m + 1, 1] - path[m, 1]
            l2 = dx * dx + dy * dy
            if l2 < 1e-12:
                continue
            u = min(max(((x - path[m, 0]) * dx + (y - path[m, 1]) * dy) / l2, 0.0), 1.0)
            d = (x - path[m, 0] - u * dx) ** 2 + (y - path[m, 1] - u * dy) ** 2
            if d < best or (d == best and m < bi):
                best, bi = d, m
    return bi


def _gap_accepted(adm: np.ndarray, accepted: np.ndarray) -> np.ndarray:
    """Eq 5's admissible set ``adm (C,)`` restricted to the candidates the vehicles from behind accept
    (:func:`rear_gaps`). When none is (a vehicle came into sight as the car pulled out past a parked car,
    too late to stop short of its lane), none is admissible: the car brakes (planning/safety.py), as a
    driver does who sees a car coming in the mirror, rather than cutting in at that car's hard braking."""
    return adm & accepted


def _escape_road(ego: EgoState, lanes: LaneMap | None, poses: np.ndarray, keep_lane: bool = False) -> np.ndarray | None:
    """``(C, S)``, under zero where a rollout's pose is no way for an escape (:func:`_escape_moving`) to go:
    a side over a lane against its heading (an oncoming lane: the car would meet its traffic head on, and
    the gap keeper, planning/oncoming.py, decides when it may go there; the caller leaves ``lanes`` out in a
    pass it has allowed). It applies to a car in its own lanes with another of its direction beside it
    (:func:`_own_lane_beside`), and with ``keep_lane`` (the caller's: no pass through the oncoming lane near)
    to a car with its centre in its own lanes, for which a side counts as over only where it lies deeper
    over such a lane than the car's sides are now (:func:`_own_half_width`). None where it does not apply.

    With ``keep_lane`` on a street of one lane each way: a car back in its lane after a pass at 9 m/s, still
    turned 0.12 rad towards the kerb, its left side 2 cm over the centre line, had no arc admissible but the
    window's sharpest one towards the centre line (braking on those turning less met the kerb, and those
    between met the oncoming car at 2.7 s), which the constant-curvature rollout carries across the oncoming
    lane before the oncoming car got there: it found that arc "clear", swung back over the centre line and
    the oncoming car braked at its limit (field 86184). With the bar, no arc clears both, and the escape
    keeps those that put the contact off longest: the gentle ones.

    The road's edge is no bar: an arc that swerves round a car driving at the ego leaves a narrow road
    within the horizon, and the car steers back along the road later (with the edge in the hit test the
    escape kept the arc straight into an oncoming car on an 8 m road: tests/test_cruise.py)."""
    if lanes is None:
        return None
    half = 0.5 * ego.width
    if keep_lane:
        half = _own_half_width(ego, lanes)   # a car a few cm over the centre line: no deeper than now
        if half <= 0.0:
            return None
    elif not _own_lane_beside(ego, lanes):
        return None
    opp = lanes.sides_opposed(poses[..., :2], poses[..., 2], half)
    return np.where(opp, -1.0, np.inf) if opp.any() else None


#: how far beside the ego's centre [m] :func:`_own_lane_beside` looks for a lane of its direction (a lane's width)
BESIDE_M = 3.2


def _in_own_lanes(ego: EgoState, lanes: LaneMap, half_width: float | None = None) -> bool:
    """Whether no side of the car (``half_width`` from its axis, default half its width), at its front, middle
    and rear, is over a lane against its heading."""
    u = np.array([math.cos(ego.yaw), math.sin(ego.yaw)])
    ends = np.array([ego.x, ego.y]) + np.outer([0.5 * ego.length, 0.0, -0.5 * ego.length], u)
    half = 0.5 * ego.width if half_width is None else half_width
    return not bool(lanes.sides_opposed(ends, ego.yaw, half).any())


#: the step [m] in which :func:`_own_half_width` reads how far the car is over an oncoming lane
OWN_HALF_STEP_M = 0.05


def _own_half_width(ego: EgoState, lanes: LaneMap) -> float:
    """Half the car's width [m] where it is wholly in its own lanes; else the largest distance from its axis,
    in steps of :data:`OWN_HALF_STEP_M` less a step, at which its sides (front, middle, rear) are not over a
    lane against its heading (0 when even its axis is): the bar of :func:`_escape_road` then keeps the car
    from going deeper, not from where it is."""
    half = 0.5 * ego.width
    if _in_own_lanes(ego, lanes, half):
        return half
    for h in np.arange(half - OWN_HALF_STEP_M, 0.0, -OWN_HALF_STEP_M):
        if _in_own_lanes(ego, lanes, float(h)):
            return float(h) - OWN_HALF_STEP_M
    return 0.0


def _own_lane_beside(ego: EgoState, lanes: LaneMap) -> bool:
    """Whether the car, no corner of it over a lane against its heading, has a lane of its own direction
    :data:`BESIDE_M` to its left or right (a street of two lanes or more each way: an escape has a lane of
    its own to go to). On a street of one lane each way the oncoming lane is the only way round a parked
    row, which the gap keeper times; barring it there left a car that had pulled out to pass standing
    200 s with its nose over the centre line (field 89022)."""
    if not _in_own_lanes(ego, lanes):
        return False
    c, s = math.cos(ego.yaw), math.sin(ego.yaw)
    here, n = np.array([ego.x, ego.y]), np.array([-s, c])
    d, _ = lanes.cells_at(np.stack([here + BESIDE_M * n, here - BESIDE_M * n]))
    with np.errstate(invalid="ignore"):
        return bool((np.isfinite(d) & (np.cos(d - ego.yaw) > math.cos(LEADER_YAW_RAD))).any())


def _escape_moving(adm: np.ndarray, clear_held: np.ndarray, all_t: np.ndarray, thr: np.ndarray,
                   lo: float, clear_static: np.ndarray | None = None) -> np.ndarray:
    """Eq 5's admissible set ``adm (C,)`` restricted for the obstacles in motion (``clear_held``,
    ``all_t`` of :func:`_moving_clearance`; ``thr (C, 1)`` each candidate's threshold, ``lo`` the
    hard minimum): braking does not keep a car that drives at the ego away.

    An escape is a way the car can drive: with ``clear_static (C, S)`` (under zero where the rollout's pose
    is no way to go, :func:`_escape_road`; the end pose's over the hold) a candidate whose arc runs from the
    own lanes into an oncoming lane within the horizon is hit there as by a vehicle. Without it,
    a car pulling out past a parked car, whose every arc crosses the centre line within the horizon,
    found "clear" only the arcs that cross the oncoming lanes before the oncoming car comes and end
    beyond the kerb, and took them step after step into the oncoming lanes (traffic field 89029)."""
    hit = clear_held < thr
    worst_static = np.zeros(len(adm))
    if clear_static is not None:
        H = clear_held.shape[1] - clear_static.shape[1]
        st = np.concatenate([clear_static, np.repeat(clear_static[:, -1:], H, axis=1)], axis=1)
        hit |= st < 0.0
        worst_static = st.min(axis=1)
    t_hit = np.where(hit.any(axis=1), all_t[np.argmax(hit, axis=1)], np.inf)
    # the least clearance to the moving obstacles over the rollout and the held end pose
    worst = clear_held.min(axis=1)
    if (adm & np.isinf(t_hit)).any():
        # some candidates stay clear of every moving obstacle's predicted path over the whole
        # horizon (and on the road): only those
        return adm & np.isinf(t_hit)
    if (adm & (worst >= lo) & (worst_static >= 0.0)).any():
        # none keeps the threshold, some keep the hard minimum: those, closer but no contact
        # (a car creeping across a lane into an approaching car's path at 0.05 m/s kept its
        # contact as late as standing did, and standing kept 0.38 m: dynamic, 2026-12-15)
        return adm & (worst >= lo) & (worst_static >= 0.0)
    if adm.any():
        # no escape within one window: keep the candidates that put the contact off longest
        # (they turn away most), so the next windows can turn further
        return adm & (t_hit >= t_hit[adm].max() - 0.25)
    return adm


#: the escape's tolerance [m]: a sample's clearance may lie this much under the one before it (rounding of
#: the exact distances; a car driving along an obstacle keeps its clearance)
ESCAPE_TOL_M = 1e-3


def escape_inside(ego: EgoState, field: ClearanceField, obstacles: ShapeSet | None, moving: ShapeSet,
                  moving_dims: np.ndarray, poses: np.ndarray, held: tuple[np.ndarray, np.ndarray] | None,
                  relevant: np.ndarray, cap: float, threshold: float) -> np.ndarray:
    """``(C,)``: the candidates that get a car out that stands (or can stand within the control period)
    inside the distance threshold with no admissible candidate, standing still included: a robot inside
    its inflation, as Nav2's DWB meets it. The disc covers of :func:`moving_clearance` are conservative by
    about 0.16 m a side for a 1.8 m car, so two cars 0.12 m apart read less than zero, and so does every
    candidate: eq 5 admits none, the car would stand for good, and the queue behind it with it.

    Admitted are the candidates that move and bring the car nearer to nothing up to their stopping time
    (``relevant (C, S)``, eq 5's samples): the exact clearance to the static obstacles and to the vehicles
    standing (``moving`` slower than :data:`STANDING_MPS`, as rectangles) never under the sample before it
    (less :data:`ESCAPE_TOL_M`) nor under what the car has where it stands, and above zero (no contact),
    nor the exact distance to any one of them within ``cap`` (nor to the road's edge within the distance
    ``threshold``) under what it is now; and the
    clearance to the vehicles in motion over the rollout and its held end pose (``held`` of
    :func:`_moving_clearance`, up to ``cap``) at no sample time under what standing still would keep
    then (a neighbour backing away at 1 m/s, predicted at the car, once let it creep 2 cm nearer). The
    car drives along or away from what it nearly touches until eq 5 admits candidates again; without
    such a candidate none is admissible (it brakes; the recovery takes over)."""
    C, S = poses.shape[:2]
    out = np.hypot(poses[:, -1, 0] - ego.x, poses[:, -1, 1] - ego.y) > 1e-6     # it moves
    near = obstacles if obstacles is not None else ShapeSet.empty()
    still = np.hypot(moving.vel[:, 0], moving.vel[:, 1]) < STANDING_MPS
    if moving.n and still.any():
        rects = standing_rects(moving.subset(still), moving_dims[np.flatnonzero(still)], prefix="still:")
        near = near.concat(rects) if near.n else rects
    # up to each candidate's stopping time (at least its first sample)
    rel = relevant.copy()
    rel[:, 0] = True
    rows, cols = np.nonzero(rel & out[:, None])
    clear = np.full((C, S + 1), np.nan)      # nan: not looked at (after the stopping time, or standing)
    here = np.array([[ego.x, ego.y, ego.yaw]])
    clear[:, 0] = exact_static_clearance(field, near, here, ego.length, ego.width)[0]
    if len(rows):
        clear[rows, cols + 1] = exact_static_clearance(field, near, poses[rows, cols], ego.length, ego.width)
    # the samples looked at are each candidate's first ones: consecutive; each keeps the one before it
    # (less the tolerance) and what the car has now (less 0.1 mm: the tolerance, taken every step,
    # would let a car drift nearer by a millimetre a step)
    ok = (np.diff(clear, axis=1) >= -ESCAPE_TOL_M) & (clear[:, 1:] >= clear[:, :1] - 1e-4) | np.isnan(clear[:, 1:])
    out &= ok.all(axis=1) & (np.where(np.isnan(clear), 1.0, clear).min(axis=1) > 0.0)
    if near.n and out.any():
        # nor nearer to any one of them within ``cap`` (the least clearance alone let a car escaping
        # from 0.14 m close up on the car ahead, which then had no room to back up)
        d_now = near.rect_distance(here, ego.length, ego.width)[0]
        sel = np.flatnonzero(d_now < cap)
        keep = out[rows]
        if len(sel) and keep.any():
            r, c = rows[keep], cols[keep]
            d = near.subset(sel).rect_distance(poses[r, c], ego.length, ego.width)         # (P, m) exact
            out[np.unique(r[(d < d_now[sel] - 1e-4).any(axis=1)])] = False
    if out.any():
        # and the road's edge inside the threshold (a car the recovery had backed 0.3 m off a kerb drove
        # back onto it; farther off, the edge's raster bound wiggles by centimetres along a straight edge)
        edge = exact_static_clearance(field, ShapeSet.empty(), here, ego.length, ego.width)[0]
        keep = out[rows]
        if edge < threshold and keep.any():
            r, c = rows[keep], cols[keep]
            e = exact_static_clearance(field, ShapeSet.empty(), poses[r, c], ego.length, ego.width)
            out[np.unique(r[e < edge - 1e-4])] = False
    if held is not None and out.any():
        clear_held, all_t = held
        stay = moving_clearance(moving.subset(~still), moving_dims[np.flatnonzero(~still)],
                                np.repeat(here[:, None, :], len(all_t), axis=1), all_t, ego.length, ego.width, cap)
        # at every sample time at least as far from each of them as standing still would be
        out &= (clear_held >= stay - ESCAPE_TOL_M).all(axis=1)
    return out


def braking_command(v: float, w: float, veh: VehicleConfig, dt: float) -> tuple[float, float]:
    """The strongest braking that stays on the current arc: ``(v, w)`` scaled down together.

    Both reach zero after ``stop_time(v, w)`` (speed at ``brake_decel_mps2`` or
    yaw rate at ``brake_yaw_decel_radps2``, whichever takes longer), so the car
    follows the arc that the last admissible command proved free -- the
    braking that eq 5's admissibility assumed. Going straight, this is
    braking at the full ``brake_decel_mps2``.
    """
    T = float(stop_time(np.array(v), np.array(w), veh))
    if T <= dt:
        return 0.0, 0.0
    k = 1.0 - dt / T
    return max(0.0, v * k), w * k


def braking_rollouts(x: float, y: float, yaw: float, v0: float, curvatures: np.ndarray, t: np.ndarray,
                     veh: VehicleConfig) -> np.ndarray:
    """Poses ``(K, S, 3)`` of emergency stops: full braking from ``v0`` along arcs of the given curvatures."""
    b = veh.brake_decel_mps2
    tt = np.minimum(t, v0 / b)
    s = v0 * tt - 0.5 * b * tt * tt                              # (S,) distance travelled
    return arc_poses(x, y, yaw, np.broadcast_to(s, (len(curvatures), len(s))), curvatures[:, None] * s[None, :])


def steering_stops(x: float, y: float, yaw: float, v0: float, w0: float, curvatures: np.ndarray, t: np.ndarray,
                   veh: VehicleConfig, step_s: float = 0.02) -> np.ndarray:
    """Poses ``(K, S, 3)`` at times ``t (S,)`` of emergency stops that steer: full braking from ``v0``
    while the yaw rate moves from ``w0`` towards ``curvature * v`` at ``dw_max_radps2`` (and within
    ``w_max_radps``), for each target curvature ``(K,)``.

    A constant-curvature arc from a car turning hard keeps turning however it brakes; the car can
    straighten or steer back within a few tenths of a second, and these stops say where that takes it
    (Euler steps of ``step_s`` at the midpoint heading; the target ``w0 / v0`` is the current arc).
    """
    b = veh.brake_decel_mps2
    k = np.asarray(curvatures, np.float64)
    t = np.asarray(t, np.float64)
    n = max(1, int(math.ceil(float(t.max()) / step_s - 1e-9)))
    h = float(t.max()) / n
    px = np.full(len(k), x)
    py = np.full(len(k), y)
    pa = np.full(len(k), yaw)
    w = np.full(len(k), w0)
    dw = veh.dw_max_radps2 * h
    grid = np.empty((n + 1, len(k), 3))
    grid[0, :, 0], grid[0, :, 1], grid[0, :, 2] = px, py, pa
    for i in range(n):
        v_a = max(0.0, v0 - b * i * h)
        v_b = max(0.0, v0 - b * (i + 1) * h)
        want = np.clip(k * v_b, -veh.w_max_radps, veh.w_max_radps)
        w_b = w + np.clip(want - w, -dw, dw)
        if v_b <= 0.0:
            w_b = np.zeros_like(w_b)
        mid = pa + 0.25 * (w + w_b) * h
        ds = 0.5 * (v_a + v_b) * h
        px = px + ds * np.cos(mid)
        py = py + ds * np.sin(mid)
        pa = pa + 0.5 * (w + w_b) * h
        w = w_b
        grid[i + 1, :, 0], grid[i + 1, :, 1], grid[i + 1, :, 2] = px, py, pa
    # the samples at t, linear between the steps' poses
    f = t / h
    i0 = np.minimum(np.floor(f).astype(np.int64), n - 1)
    a = (f - i0)[None, :, None]
    g = np.transpose(grid, (1, 0, 2))                            # (K, n+1, 3)
    return g[:, i0] * (1.0 - a) + g[:, i0 + 1] * a


def arc_pose(x: float, y: float, yaw: float, v: float, w: float, t: float) -> tuple[float, float, float]:
    """The pose after ``t`` seconds at constant ``(v, w)``."""
    p = rollout_poses(x, y, yaw, np.array([v]), np.array([w]), np.array([t]))[0, 0]
    return float(p[0]), float(p[1]), float(p[2])


class OscillationGuard:
    """Detects yaw-rate sign alternation without progress and holds one turning direction.

    When the last ``osc_window`` commands changed the sign of ``w`` at least
    ``osc_sign_changes`` times while the progress along the route grew by less
    than ``osc_progress_m``, the guard forbids turning the other way for
    ``osc_commit_steps`` steps.
    """

    def __init__(self, cfg: DWAConfig) -> None:
        self.cfg = cfg
        self.signs: deque[int] = deque(maxlen=cfg.osc_window)
        self.progress: deque[float] = deque(maxlen=cfg.osc_window)
        self.commit_sign = 0
        self.commit_left = 0
        self.events = 0

    def allowed(self, w: np.ndarray) -> np.ndarray:
        if self.commit_left <= 0 or self.commit_sign == 0:
            return np.ones(len(w), bool)
        return w * self.commit_sign >= -1e-12

    def record(self, w: float, progress_m: float) -> bool:
        """Log a command; returns True when an oscillation was just detected."""
        if self.commit_left > 0:
            self.commit_left -= 1
        s = 0 if abs(w) < 1e-3 else (1 if w > 0 else -1)
        self.signs.append(s)
        self.progress.append(progress_m)
        if self.commit_left > 0 or len(self.signs) < self.cfg.osc_window:
            return False
        nz = [x for x in self.signs if x != 0]
        changes = sum(1 for a, b in zip(nz, nz[1:]) if a != b)
        if changes >= self.cfg.osc_sign_changes and self.progress[-1] - self.progress[0] < self.cfg.osc_progress_m:
            self.events += 1
            self.commit_sign = s if s != 0 else (nz[-1] if nz else 1)
            self.commit_left = self.cfg.osc_commit_steps
            self.signs.clear()
            self.progress.clear()
            return True
        return False
