"""The safety filter every local controller's command goes through.

A local controller (:mod:`sumo_acodwa.planning.control`) scores candidate commands (the DWA
and pure pursuit: the dynamic window's); :func:`select` takes the best-scored ones that exact geometry confirms free
(:func:`verify`: no overlap with any obstacle up to the stopping time), and when none is,
the caller brakes with :func:`emergency` (full deceleration along the arc that stays clear
longest).
"""

from __future__ import annotations

import math

import numpy as np

from sumo_acodwa.config import DWAConfig, VehicleConfig
from sumo_acodwa.geometry import ShapeSet
from sumo_acodwa.planning import dwa, oncoming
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

    The arcs are the window's curvatures, held while braking. A car turning hard has only
    arcs that keep turning that way (the window spans one period's yaw acceleration), and
    braking along any of them can carry it across the oncoming lanes. So where a vehicle comes
    towards the car (:func:`_oncoming`) and every arc touches something, or the free one stops
    over the oncoming lanes, the car also weighs stops that steer while braking
    (:func:`dwa.steering_stops`, to every curvature it can take) and takes the one that touches
    nothing and ends least deep over the oncoming lanes (:func:`_steered_stop`). With nothing coming, a car stopping over the centre line
    in a pass blocks no one, and steering it back would only bring it nearer the parked cars it
    passes; and behind a braking leader the steering stops, which take every vehicle at its speed,
    would steer round it where the window's arcs brake for it (an automated vehicle queued behind
    another came within 0.11 m of it: tests/test_fleet_queue.py).
    """
    ego = snap.ego
    vb, wb = dwa.braking_command(ego.v, ego.w, veh, snap.dt)
    if ego.v < 1e-3:
        return vb, wb
    curv = np.unique(np.concatenate([[ego.w / ego.v], np.unique(ev.w) / ego.v]))
    poses = dwa.braking_rollouts(ego.x, ego.y, ego.yaw, ego.v, curv, ev.t, veh)
    t_hit = _first_touch(poses, ev.t, snap, moving, mdims, field, cfg)
    cur = int(np.argmin(np.abs(curv - ego.w / ego.v)))
    best = cur if t_hit[cur] >= t_hit.max() else int(np.argmax(t_hit))
    k_best = float(curv[best])
    if snap.lanes is not None:
        if np.isinf(t_hit[best]):
            best = _own_lane_stop(snap, poses, t_hit, curv, best)
            k_best = float(curv[best])
        end = poses[best, -1]
        free = bool(np.isinf(t_hit[best]))
        if _oncoming(moving, ego.yaw) and (not free or snap.lanes.sides_opposed(end[:2], end[2], 0.5 * ego.width)):
            k_best = _steered_stop(snap, veh, ev.t, moving, field, k_best, free)
    w = float(k_best * vb)
    lo = max(-veh.w_max_radps, ego.w - veh.dw_max_radps2 * snap.dt)
    hi = min(veh.w_max_radps, ego.w + veh.dw_max_radps2 * snap.dt)
    return vb, min(max(w, lo), hi)


#: a moving vehicle heading more than this [rad] off the ego's heading comes towards it (the steering stops' trigger)
ONCOMING_YAW_RAD = math.radians(120.0)


def _oncoming(moving: ShapeSet, yaw: float) -> bool:
    """Whether a vehicle of ``moving`` drives towards a car heading ``yaw``: more than :data:`ONCOMING_YAW_RAD`
    off its heading, at more than 0.1 m/s."""
    if not moving.n:
        return False
    v = moving.vel
    speed = np.hypot(v[:, 0], v[:, 1])
    along = v[:, 0] * math.cos(yaw) + v[:, 1] * math.sin(yaw)
    return bool(((speed > 0.1) & (along < math.cos(ONCOMING_YAW_RAD) * speed)).any())


#: target curvatures of the steering stops, as fractions of the largest the car can take
STEER_FRACTIONS = np.linspace(-1.0, 1.0, 17)
#: a stop no deeper than this [m] over the oncoming lanes counts as in the car's own lanes
OWN_LANE_SLACK_M = 0.05


def _first_touch(poses: np.ndarray, t: np.ndarray, snap: Snapshot, moving: ShapeSet, mdims: np.ndarray,
                 field: ClearanceField, cfg: DWAConfig) -> np.ndarray:
    """The time [s] each braking rollout ``poses (K, S, 3)`` at ``t (S,)`` first touches an obstacle (inf: never)."""
    ego = snap.ego
    fp, sp = dwa.footprint_points(ego.length, ego.width, cfg.footprint_spacing_m)
    clear = dwa.static_clearance(field, poses, ego.length, ego.width, fp, sp, 0.0, 0.0)
    if moving.n:
        clear = np.minimum(clear, dwa.moving_clearance(moving, mdims, poses, t, ego.length, ego.width,
                                                       cfg.clearance_cap_m))
    bad = clear <= 0.0
    return np.where(bad.any(axis=1), t[np.argmax(bad, axis=1)], np.inf)


def _steered_stop(snap: Snapshot, veh: VehicleConfig, t: np.ndarray, moving: ShapeSet, field: ClearanceField,
                  k_arc: float, arc_free: bool) -> float:
    """The target curvature of the steering stop to brake along instead of the arc of curvature ``k_arc``
    (``arc_free``: that arc touches nothing): among the stops that touch nothing, the one whose body ends least
    deep over the oncoming lanes (within :data:`OWN_LANE_SLACK_M`, the one nearest ``k_arc``), if it ends less
    deep than the arc's; ``k_arc`` when none does better."""
    assert snap.lanes is not None
    ego = snap.ego
    if veh.curvature_limit:
        k_max = math.tan(veh.max_steer_rad) / veh.wheelbase_m
    else:
        k_max = veh.w_max_radps / max(ego.v, 1e-3)
    k = np.append(STEER_FRACTIONS * k_max, k_arc)
    stop = float(dwa.stop_time(np.array(ego.v), np.array(ego.w), veh))
    if stop > t[-1]:
        t = np.append(t, stop)            # to the stand, where the depth over the oncoming lanes is read
    poses = dwa.steering_stops(ego.x, ego.y, ego.yaw, ego.v, ego.w, k, t, veh)
    free = ~_touches(poses, t, snap, moving, field)
    if not free[:-1].any():
        return k_arc
    depth = _depth_over(snap, poses[:, -1])
    depth = np.where(depth <= OWN_LANE_SLACK_M, 0.0, depth)
    arc_depth = depth[-1] if arc_free else math.inf
    cand = np.flatnonzero(free[:-1])
    least = float(depth[cand].min())
    if least >= arc_depth:
        return k_arc
    pick = cand[depth[cand] <= least + 1e-9]
    return float(k[pick[np.argmin(np.abs(k[pick] - k_arc))]])


#: the steering stops keep this much [m] more than contact from every obstacle (exact geometry)
STOP_MARGIN_M = 0.1
#: spacing [m] of the points round the body at which the steering stops read the clearance field
EDGE_SPACING_M = 0.2


def _touches(poses: np.ndarray, t: np.ndarray, snap: Snapshot, moving: ShapeSet, field: ClearanceField) -> np.ndarray:
    """Whether each stop ``poses (K, S, 3)`` at ``t (S,)`` comes within :data:`STOP_MARGIN_M` of a static
    obstacle, of the road's edge, or of a moving obstacle where it is predicted at that time: exact rectangles,
    as :func:`verify`'s, and the clearance field at points :data:`EDGE_SPACING_M` apart round the body (a line
    of the road edge through the body passes that close to one of them)."""
    ego = snap.ego
    flat = poses.reshape(-1, 3)
    tt = np.broadcast_to(t, poses.shape[:2]).reshape(-1)
    L, W = ego.length + 2.0 * STOP_MARGIN_M, ego.width + 2.0 * STOP_MARGIN_M
    reach = float(np.hypot(flat[:, 0] - ego.x, flat[:, 1] - ego.y).max()) + ego.length + 2.0
    static = snap.static.subset(snap.static.near((ego.x, ego.y), reach)) if snap.static.n else snap.static
    hit = np.zeros(len(flat), bool)
    if static.n:
        hit |= static.rect_overlaps(flat, L, W).any(axis=1)
    if moving.n:
        hit |= moving.rect_overlaps(flat, L, W, t=tt).any(axis=1)
    fp, _ = dwa.footprint_points(ego.length, ego.width, EDGE_SPACING_M)
    c, s = np.cos(flat[:, 2])[:, None], np.sin(flat[:, 2])[:, None]
    px = flat[:, 0:1] + c * fp[None, :, 0] - s * fp[None, :, 1]
    py = flat[:, 1:2] + s * fp[None, :, 0] + c * fp[None, :, 1]
    hit |= field.lookup_xy(px, py).min(axis=1) < STOP_MARGIN_M
    return np.asarray(hit.reshape(poses.shape[:2]).any(axis=1))


def _depth_over(snap: Snapshot, end: np.ndarray) -> np.ndarray:
    """How deep [m] the car's body at poses ``end (K, 3)`` lies over lanes against its direction: the deepest of
    its corners and side midpoints (:func:`oncoming.depth_beyond_divide` of each point, with the direction of
    the lane under the car now, turned round where that lane runs against the car's heading)."""
    assert snap.lanes is not None
    ego = snap.ego
    d, _ = snap.lanes.cells_at(np.array([[ego.x, ego.y]]))
    heading = float(d[0]) if np.isfinite(d[0]) else ego.yaw
    if math.cos(heading - ego.yaw) < 0.0:
        heading += math.pi   # its centre over the oncoming lane already: the direction it drives is the other one
    hl, hw = 0.5 * ego.length, 0.5 * ego.width
    a = np.array([[hl, hw], [hl, -hw], [0.0, hw], [0.0, -hw], [-hl, hw], [-hl, -hw]])      # (P, 2) body frame
    c, s = np.cos(end[:, 2]), np.sin(end[:, 2])
    px = end[:, None, 0] + c[:, None] * a[None, :, 0] - s[:, None] * a[None, :, 1]
    py = end[:, None, 1] + s[:, None] * a[None, :, 0] + c[:, None] * a[None, :, 1]
    pts = np.stack([px, py], -1).reshape(-1, 2)
    _, deep = oncoming.depth_beyond_divide(snap.lanes, pts, np.full(len(pts), heading), 0.0)
    return np.nan_to_num(deep, nan=0.0).reshape(len(end), -1).max(axis=1)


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
