"""Where moving obstacles will be: along their lanes, or on a straight line.

A vehicle on a curved street follows its lane, not the tangent it has now: on an arc of
radius ``R`` the tangent leaves the lane by about ``d^2 / (2 R)`` after ``d`` metres (a lane
width after 2 s at 14 m/s on ``R = 150 m``), which puts an oncoming car's straight-line
prediction in the ego's lane. :class:`PathPrediction` holds, per obstacle of a
:class:`~sumo_acodwa.geometry.ShapeSet`, a polyline ahead (the lane centreline(s) along the
vehicle's route, ENU [m]) with its speed and acceleration, and gives for any time offsets
the obstacle's rigid motion: the displacement of its centre and its change of yaw (a car on
an arc turns; its footprint rotates about its centre).

The motion along a path:

- distance ``s(t)`` from the speed ``v`` and acceleration ``a``, the speed clamped to
  ``[0, v_max]`` (a braking car stops and stays, an accelerating one cruises at ``v_max``),
  the acceleration held for ``accel_s`` at most and the speed then kept (a driver's
  acceleration is a reaction that changes within a second: SUMO's drivers braking at their
  limit for the ego accelerate again soon after, and an oncoming car predicted to brake to a
  stop is one the ego would drive around, into its path);
- an obstacle with a ``chord`` (a vehicle's length) is placed as SUMO places a vehicle: its
  front on the path, its rear ``chord`` metres behind along the path, its yaw the direction
  from rear to front, its centre half way (on a tight junction turn that centre lies well
  inside the lane's curve, and so does SUMO's); one without a chord has its centre on the
  path and the path's heading, interpolated linearly between the polyline's vertices (each
  the circular mean of its two segments), so a sampled arc turns smoothly;
- the obstacle keeps its lateral offset from that pose and its yaw offset (a car between
  lanes stays between them);
- beyond the path's ends the path goes on straight along its end segments.

Obstacles without a path move at constant velocity (parked cars: zero; POIs). numpy and
compiled kernels; no SUMO (sim/scene.py reads the lanes).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np

from sumo_acodwa.jit import kernel

#: how far along a path [m] its start the obstacle's centre is searched (a path that comes back near
#: its start, a U-turn, must not catch the projection)
PROJECT_SEARCH_M = 30.0
#: an obstacle whose yaw differs more than this [rad] from its path's heading does not follow the path
#: (an automated car passing through the oncoming lane, which SUMO reports on that lane): it keeps its
#: velocity
MAX_YAW_OFF_RAD = math.radians(60.0)


def travel(t: np.ndarray, speed: np.ndarray, accel: np.ndarray, v_max: np.ndarray,
           accel_s: np.ndarray | float = math.inf) -> np.ndarray:
    """Distance [m] driven after ``t (T,)`` [s] from ``speed (m,)`` [m/s] at ``accel (m,)`` [m/s^2]
    for ``accel_s`` [s] at most (then at the speed reached), the speed held in ``[0, v_max (m,)]``,
    ``(m, T)``. ``v_max`` below the speed is read as the speed (a car does not brake to a limit it
    already exceeds unless ``accel`` says so)."""
    t = np.asarray(t, float)[None, :]
    v = np.maximum(np.asarray(speed, float), 0.0)[:, None]
    a = np.asarray(accel, float)[:, None]
    vm = np.maximum(np.asarray(v_max, float)[:, None], v)
    # how long the speed changes: until it reaches its bound (0 braking, v_max accelerating), or accel_s
    with np.errstate(divide="ignore", invalid="ignore"):
        t_b = np.where(a < 0.0, v / -a, np.where(a > 0.0, (vm - v) / a, np.inf))
    t_b = np.minimum(t_b, np.reshape(accel_s, (-1, 1)))
    tc = np.minimum(t, t_b)
    s = v * tc + 0.5 * a * tc * tc
    v_end = np.clip(v + a * np.where(np.isfinite(t_b), t_b, 0.0), 0.0, vm)    # (t_b is infinite only at a = 0)
    return s + v_end * (t - tc)


@dataclass(frozen=True)
class PathPrediction:
    """Paths ahead of ``n`` obstacles (``has`` false: none, constant velocity).

    Attributes: ``has (n,)``; ``pts (n, N, 2)`` the polylines padded by repeating the last point;
    ``s (n, N)`` arc length along each from its first point [m]; ``head (n, N)`` the heading at
    each point [rad] (unwrapped); ``npts (n,)`` the points of each before the padding;
    ``chord (n,)`` [m] (module doc; 0: none); ``s0 (n,)`` the arc position of the obstacle's
    centre, or with a chord of its front, and ``lat (n,)`` the centre's signed offset (left
    positive) [m]; ``speed``, ``accel``, ``v_max (n,)`` [m/s, m/s^2, m/s] and ``accel_s (n,)``
    how long the acceleration holds [s]; ``base (n, 3)`` the pose the path gives now (centre
    [m], yaw [rad]).
    """

    has: np.ndarray
    pts: np.ndarray
    s: np.ndarray
    head: np.ndarray
    npts: np.ndarray
    chord: np.ndarray
    s0: np.ndarray
    lat: np.ndarray
    speed: np.ndarray
    accel: np.ndarray
    accel_s: np.ndarray
    v_max: np.ndarray
    base: np.ndarray

    @property
    def n(self) -> int:
        return len(self.has)

    @staticmethod
    def none(n: int) -> PathPrediction:
        """``n`` obstacles without a path."""
        z = np.zeros(n)
        return PathPrediction(np.zeros(n, bool), np.zeros((n, 2, 2)), np.zeros((n, 2)), np.zeros((n, 2)),
                              np.full(n, 2, np.int64), z, z.copy(), z.copy(), z.copy(), z.copy(), z.copy(),
                              z.copy(), np.zeros((n, 3)))

    @staticmethod
    def build(centres: np.ndarray, paths: Sequence[np.ndarray | None], speed: Sequence[float],
              accel: Sequence[float], v_max: Sequence[float], yaws: Sequence[float] | None = None,
              chords: Sequence[float] | None = None,
              accel_s: float | Sequence[float] = math.inf) -> PathPrediction:
        """Paths for obstacles with centres ``(n, 2)`` now: ``paths[k]`` a polyline ``(N_k, 2)`` [m]
        that passes by the centre within its first :data:`PROJECT_SEARCH_M` metres (None, or fewer
        than two distinct points: constant velocity), with the speed, acceleration (held ``accel_s`` [s]
        at most: one for all or one per obstacle) and top speed; ``yaws`` [rad]: the obstacles' yaw now (one more than
        :data:`MAX_YAW_OFF_RAD` off its path's heading keeps its velocity); ``chords`` (with ``yaws``):
        the vehicles' lengths [m]."""
        centres = np.asarray(centres, float).reshape(-1, 2)
        n = len(centres)
        chord = np.zeros(n) if chords is None else np.asarray(chords, float).reshape(n)
        yaw = np.zeros(n) if yaws is None else np.asarray(yaws, float).reshape(n)
        raw = [np.zeros((0, 2)) if p is None else np.asarray(p, float).reshape(-1, 2) for p in paths]
        if len(raw) != n:
            raise ValueError(f"{len(raw)} paths for {n} obstacles")
        offs = np.r_[0, np.cumsum([len(p) for p in raw])].astype(np.int64)
        N = max([2] + [len(p) for p in raw])
        pts, s, head = np.zeros((n, N, 2)), np.zeros((n, N)), np.zeros((n, N))
        npts, has = np.full(n, 2, np.int64), np.zeros(n, bool)
        s0, lat = np.zeros(n), np.zeros(n)
        ref = centres.copy()       # the point projected on the path: the centre, or with a chord the front
        ref += 0.5 * chord[:, None] * np.stack([np.cos(yaw), np.sin(yaw)], -1)
        flat = np.concatenate(raw) if n else np.zeros((0, 2))
        _prepare(np.ascontiguousarray(flat, np.float64), offs, np.ascontiguousarray(centres), ref, chord,
                 PROJECT_SEARCH_M, pts, s, head, npts, has, s0, lat)
        base = _offset_pose(pts, s, head, npts, s0[:, None], chord, lat)[:, 0]
        if yaws is not None:
            has &= np.abs((yaw - base[:, 2] + np.pi) % (2.0 * np.pi) - np.pi) <= MAX_YAW_OFF_RAD
        return PathPrediction(has, pts, s, head, npts, chord, s0, lat, np.asarray(speed, float).reshape(n),
                              np.asarray(accel, float).reshape(n),
                              np.broadcast_to(np.asarray(accel_s, float), (n,)).copy(),
                              np.asarray(v_max, float).reshape(n), base)

    def subset(self, idx: np.ndarray) -> PathPrediction:
        """The rows ``idx`` (indices)."""
        idx = np.asarray(idx, int)
        return PathPrediction(self.has[idx], self.pts[idx], self.s[idx], self.head[idx], self.npts[idx],
                              self.chord[idx], self.s0[idx],
                              self.lat[idx], self.speed[idx], self.accel[idx], self.accel_s[idx],
                              self.v_max[idx], self.base[idx])

    def braking(self, decel_mps2: float) -> PathPrediction:
        """The same paths with every obstacle braking at ``decel_mps2`` [m/s^2] from now until it stands
        (the stop a follower keeps room for: :func:`~sumo_acodwa.planning.dwa.leader_stops`)."""
        return replace(self, accel=np.full(self.n, -abs(float(decel_mps2))), accel_s=np.full(self.n, math.inf))

    def concat(self, other: PathPrediction) -> PathPrediction:
        """Both in one, ``other``'s rows after these (polylines padded to one length)."""
        N = max(self.pts.shape[1], other.pts.shape[1])

        def pad(a: np.ndarray) -> np.ndarray:
            extra = N - a.shape[1]
            return a if extra == 0 else np.concatenate([a, np.repeat(a[:, -1:], extra, axis=1)], axis=1)

        return PathPrediction(
            np.concatenate([self.has, other.has]), np.concatenate([pad(self.pts), pad(other.pts)]),
            np.concatenate([pad(self.s), pad(other.s)]), np.concatenate([pad(self.head), pad(other.head)]),
            np.concatenate([self.npts, other.npts]),
            *(np.concatenate([getattr(self, f), getattr(other, f)])
              for f in ("chord", "s0", "lat", "speed", "accel", "accel_s", "v_max", "base")))

    def motion(self, t: np.ndarray) -> np.ndarray:
        """Rigid motion of the obstacles with a path after ``t (T,)`` [s]: ``(m, T, 3)`` the centre's
        displacement [m] and the yaw change [rad] (rows in the order of ``np.flatnonzero(has)``);
        exactly zero at ``t = 0``."""
        t = np.asarray(t, float).reshape(-1)
        rows = np.flatnonzero(self.has)
        m, T = len(rows), len(t)
        out = np.zeros((m, T, 3))
        if m == 0 or T == 0:
            return out
        ds = travel(t, self.speed[rows], self.accel[rows], self.v_max[rows], self.accel_s[rows])    # (m, T)
        pose = _offset_pose(self.pts[rows], self.s[rows], self.head[rows], self.npts[rows],
                            self.s0[rows, None] + ds, self.chord[rows], self.lat[rows])
        out = pose - self.base[rows, None, :]
        out[..., 2] = (out[..., 2] + np.pi) % (2.0 * np.pi) - np.pi
        return out


def _offset_pose(pts: np.ndarray, s: np.ndarray, head: np.ndarray, npts: np.ndarray, q: np.ndarray,
                 chord: np.ndarray, lat: np.ndarray) -> np.ndarray:
    """:func:`_chord_pose` at ``q (m, T)`` with the centre moved ``lat (m,)`` [m] to the left: ``(m, T, 3)``."""
    p, h = _chord_pose(pts, s, head, npts, q, chord)
    out = np.empty(q.shape + (3,))
    out[..., 0] = p[..., 0] - lat[:, None] * np.sin(h)
    out[..., 1] = p[..., 1] + lat[:, None] * np.cos(h)
    out[..., 2] = h
    return out


def _chord_pose(pts: np.ndarray, s: np.ndarray, head: np.ndarray, npts: np.ndarray, q: np.ndarray,
                chord: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The pose at arc positions ``q (m, T)`` of paths ``(m, N, ...)`` of ``npts (m,)`` points each:
    centre ``(m, T, 2)`` and yaw ``(m, T)`` [rad]; rows with ``chord (m,)`` above 0 from front (at ``q``)
    and rear on the path, the others on the path (module doc)."""
    out = np.empty(q.shape + (3,))
    _poses(np.ascontiguousarray(pts, np.float64), np.ascontiguousarray(s, np.float64),
           np.ascontiguousarray(head, np.float64), np.ascontiguousarray(npts, np.int64),
           np.ascontiguousarray(chord, np.float64), np.ascontiguousarray(q, np.float64), out)
    return out[..., :2], out[..., 2]


@kernel
def _along(pts: np.ndarray, s: np.ndarray, head: np.ndarray, n: int, r: int, q: float) -> tuple[float, float, float]:
    """Position and heading at arc position ``q`` on path ``r`` of ``n`` points: linear between its
    vertices, straight on along the end segments beyond either end."""
    i = 0
    if q >= s[r, n - 1]:
        i = n - 2
    elif q > s[r, 0]:
        lo, hi = 0, n - 2
        while lo < hi:
            mid = (lo + hi + 1) // 2
            if s[r, mid] <= q:
                lo = mid
            else:
                hi = mid - 1
        i = lo
    u = (q - s[r, i]) / max(s[r, i + 1] - s[r, i], 1e-12)
    x = pts[r, i, 0] + u * (pts[r, i + 1, 0] - pts[r, i, 0])
    y = pts[r, i, 1] + u * (pts[r, i + 1, 1] - pts[r, i, 1])
    uh = min(max(u, 0.0), 1.0)
    return x, y, head[r, i] + uh * (head[r, i + 1] - head[r, i])


@kernel
def _poses(pts: np.ndarray, s: np.ndarray, head: np.ndarray, npts: np.ndarray, chord: np.ndarray, q: np.ndarray,
           out: np.ndarray) -> None:
    """:func:`_chord_pose` into ``out (m, T, 3)``."""
    for r in range(q.shape[0]):
        n = npts[r]
        for j in range(q.shape[1]):
            x, y, h = _along(pts, s, head, n, r, q[r, j])
            if chord[r] > 0.0:
                xb, yb, _ = _along(pts, s, head, n, r, q[r, j] - chord[r])
                h = math.atan2(y - yb, x - xb)
                x, y = 0.5 * (x + xb), 0.5 * (y + yb)
            out[r, j, 0] = x
            out[r, j, 1] = y
            out[r, j, 2] = h


@kernel
def _prepare(flat: np.ndarray, offs: np.ndarray, centres: np.ndarray, ref: np.ndarray, chord: np.ndarray,
             search_m: float, pts: np.ndarray, s: np.ndarray, head: np.ndarray, npts: np.ndarray, has: np.ndarray,
             s0: np.ndarray, lat: np.ndarray) -> None:
    """:meth:`PathPrediction.build`'s rows: path ``k`` is ``flat[offs[k]:offs[k + 1]]``; repeated points
    dropped, the rest padded into ``pts``, ``s``, ``head`` (:class:`PathPrediction`); ``ref (n, 2)``
    projected on it (segments starting within ``search_m``; the end segments extended) gives ``s0``,
    and the centre's offset from the pose there ``lat``; ``has`` where two distinct points remain."""
    N = pts.shape[1]
    for k in range(offs.shape[0] - 1):
        m = 0
        for i in range(offs[k], offs[k + 1]):
            if m == 0 or math.hypot(flat[i, 0] - pts[k, m - 1, 0], flat[i, 1] - pts[k, m - 1, 1]) > 1e-6:
                pts[k, m, 0], pts[k, m, 1] = flat[i, 0], flat[i, 1]
                m += 1
        if m < 2:
            continue
        has[k] = True
        npts[k] = m
        prev = 0.0
        for i in range(m - 1):     # segment headings, unwrapped along the path, into head[i] for now
            h = math.atan2(pts[k, i + 1, 1] - pts[k, i, 1], pts[k, i + 1, 0] - pts[k, i, 0])
            if i > 0:
                h += 2.0 * math.pi * round((prev - h) / (2.0 * math.pi))
            head[k, i], prev = h, h
            s[k, i + 1] = s[k, i] + math.hypot(pts[k, i + 1, 0] - pts[k, i, 0], pts[k, i + 1, 1] - pts[k, i, 1])
        last = head[k, m - 2]
        for i in range(m - 2, 0, -1):   # each vertex: the mean of the segments that meet there
            head[k, i] = 0.5 * (head[k, i - 1] + head[k, i])
        head[k, m - 1] = last
        for i in range(m, N):
            pts[k, i, 0], pts[k, i, 1], s[k, i], head[k, i] = pts[k, m - 1, 0], pts[k, m - 1, 1], s[k, m - 1], last
        best, best_q, best_side = np.inf, 0.0, 0.0
        for i in range(m - 1):
            if s[k, i] > search_m:
                break
            ax, ay = pts[k, i, 0], pts[k, i, 1]
            bx, by = pts[k, i + 1, 0] - ax, pts[k, i + 1, 1] - ay
            L = max(math.hypot(bx, by), 1e-12)
            u = ((ref[k, 0] - ax) * bx + (ref[k, 1] - ay) * by) / L
            if i > 0:
                u = max(u, 0.0)
            if i < m - 2:
                u = min(u, L)
            d = math.hypot(ref[k, 0] - (ax + u * bx / L), ref[k, 1] - (ay + u * by / L))
            if d < best:
                best, best_q = d, s[k, i] + u
                best_side = (bx * (ref[k, 1] - ay) - by * (ref[k, 0] - ax)) / L
        s0[k] = best_q
        if chord[k] <= 0.0:
            lat[k] = best_side
            continue
        x, y, _ = _along(pts, s, head, m, k, best_q)
        xb, yb, _ = _along(pts, s, head, m, k, best_q - chord[k])
        h = math.atan2(y - yb, x - xb)
        lat[k] = math.cos(h) * (centres[k, 1] - 0.5 * (y + yb)) - math.sin(h) * (centres[k, 0] - 0.5 * (x + xb))
