"""The safety filter every local controller's command goes through.

A local controller (:mod:`sumo_acodwa.planning.control`) scores candidate commands (the DWA
and pure pursuit: the dynamic window's); :func:`select` takes the best-scored ones that exact geometry confirms free
(:func:`verify`: no overlap with any obstacle up to the stopping time), and when none is,
the caller brakes with :func:`emergency` (full deceleration along the arc that stays clear
longest).
"""

from __future__ import annotations

import numpy as np

from sumo_acodwa.config import DWAConfig, VehicleConfig
from sumo_acodwa.geometry import ShapeSet
from sumo_acodwa.planning import dwa
from sumo_acodwa.planning.clearance_field import ClearanceField
from sumo_acodwa.planning.world import Snapshot


def select(ev: dwa.Evaluation, scores: np.ndarray, snap: Snapshot, moving: ShapeSet, veh: VehicleConfig,
           verify_candidates: int) -> int:
    """The best-scored admissible candidate (``scores`` per candidate of ``ev``; -inf: excluded)
    that exact geometry confirms, among the ``verify_candidates`` best; -1 if none."""
    if not ev.admissible.any():
        return -1
    g = np.asarray(scores, float)
    order = np.argsort(-g, kind="stable")[:verify_candidates]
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
        ok = verify(ev, batch, snap, static, moving, veh)
        if ok.any():
            return int(batch[np.argmax(ok)])
    return -1


def verify(ev: dwa.Evaluation, idx: np.ndarray, snap: Snapshot, static: ShapeSet, moving: ShapeSet,
           veh: VehicleConfig) -> np.ndarray:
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


def emergency(ev: dwa.Evaluation, snap: Snapshot, moving: ShapeSet, mdims: np.ndarray, veh: VehicleConfig,
              field: ClearanceField, cfg: DWAConfig) -> tuple[float, float]:
    """Nothing admissible: brake at the full deceleration, steering along the arc that
    keeps clear of every obstacle longest (the current arc when it never touches).

    Against static obstacles the current arc is the one the last admissible command
    proved free; against a car driving at the ego, braking straight does not help
    and steering away can. On a road with lanes, among the arcs that touch nothing the car
    prefers one that stops with its whole body in lanes of its own direction: a car stopped
    over the oncoming lane blocks the traffic it is meant to let by.
    """
    ego = snap.ego
    vb, wb = dwa.braking_command(ego.v, ego.w, veh, snap.dt)
    if ego.v < 1e-3:
        return vb, wb
    curv = np.unique(np.concatenate([[ego.w / ego.v], np.unique(ev.w) / ego.v]))
    fp, sp = dwa.footprint_points(ego.length, ego.width, cfg.footprint_spacing_m)
    poses = dwa.braking_rollouts(ego.x, ego.y, ego.yaw, ego.v, curv, ev.t, veh)
    clear = dwa.static_clearance(field, poses, ego.length, ego.width, fp, sp, 0.0, 0.0)
    if moving.n:
        clear = np.minimum(clear, dwa.moving_clearance(moving, mdims, poses, ev.t, ego.length, ego.width,
                                                       cfg.clearance_cap_m))
    bad = clear <= 0.0
    t_hit = np.where(bad.any(axis=1), ev.t[np.argmax(bad, axis=1)], np.inf)
    cur = int(np.argmin(np.abs(curv - ego.w / ego.v)))
    best = cur if t_hit[cur] >= t_hit.max() else int(np.argmax(t_hit))
    if snap.lanes is not None and np.isinf(t_hit[best]):
        best = _own_lane_stop(snap, poses, t_hit, curv, best)
    w = float(curv[best] * vb)
    lo = max(-veh.w_max_radps, ego.w - veh.dw_max_radps2 * snap.dt)
    hi = min(veh.w_max_radps, ego.w + veh.dw_max_radps2 * snap.dt)
    return vb, min(max(w, lo), hi)


def _own_lane_stop(snap: Snapshot, poses: np.ndarray, t_hit: np.ndarray, curv: np.ndarray, best: int) -> int:
    """Among the braking arcs ``poses (K, S, 3)`` that touch nothing (``t_hit`` inf), the one closest in
    curvature to ``best`` whose stopping pose has no side over a lane against its heading; ``best``
    when it has none, or none does."""
    assert snap.lanes is not None
    end = poses[:, -1]
    own = ~snap.lanes.sides_opposed(end[:, :2], end[:, 2], 0.5 * snap.ego.width)
    if own[best]:
        return best
    ok = np.flatnonzero(np.isinf(t_hit) & own)
    return int(ok[np.argmin(np.abs(curv[ok] - curv[best]))]) if len(ok) else best
