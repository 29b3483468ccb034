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
  ``[0, v_max]`` (a braking car stops and stays, an accelerating one cruises at ``v_max``);
- an obstacle with a ``chord`` (a vehicle's length) is placed as SUMO places a vehicle: its
  front on the path, its rear ``chord`` metres behind along the path, its yaw the direction
  from rear to front, its centre half way (on a tight junction turn that centre lies well
  inside the lane's curve, and so does SUMO's); one without a chord has its centre on the
  path and the path's heading, interpolated linearly between the polyline's vertices (each
  the circular mean of its two segments), so a sampled arc turns smoothly;
- the obstacle keeps its lateral offset from that pose and its yaw offset (a car between
  lanes stays between them);
- beyond the path's ends the path goes on straight along its end segments.

Obstacles without a path move at constant velocity (parked cars: zero; POIs). Pure numpy.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

#: how far along a path [m] its start the obstacle's centre is searched (a path that comes back near
#: its start, a U-turn, must not catch the projection)
PROJECT_SEARCH_M = 30.0


def travel(t: np.ndarray, speed: np.ndarray, accel: np.ndarray, v_max: np.ndarray) -> np.ndarray:
    """Distance [m] driven after ``t (T,)`` [s] from ``speed (m,)`` [m/s] at ``accel (m,)`` [m/s^2],
    the speed held in ``[0, v_max (m,)]``, ``(m, T)``. ``v_max`` below the speed is read as the speed
    (a car does not brake to a limit it already exceeds unless ``accel`` says so)."""
    t = np.asarray(t, float)[None, :]
    v = np.maximum(np.asarray(speed, float), 0.0)[:, None]
    a = np.asarray(accel, float)[:, None]
    vm = np.maximum(np.asarray(v_max, float)[:, None], v)
    # the time the speed reaches its bound (0 when braking, v_max when accelerating)
    with np.errstate(divide="ignore", invalid="ignore"):
        t_b = np.where(a < 0.0, v / -a, np.where(a > 0.0, (vm - v) / a, np.inf))
    tc = np.minimum(t, t_b)
    s = v * tc + 0.5 * a * tc * tc
    v_end = np.where(a < 0.0, 0.0, np.where(a > 0.0, vm, v))
    return s + v_end * (t - tc)


def _headings(pts: np.ndarray) -> np.ndarray:
    """Heading [rad] at each vertex of a polyline ``(N, 2)``, unwrapped along it: the circular mean of
    the two segments that meet there (the end vertices: their one segment's)."""
    seg = np.diff(pts, axis=0)
    h = np.unwrap(np.arctan2(seg[:, 1], seg[:, 0]))
    out = np.empty(len(pts))
    out[0], out[-1] = h[0], h[-1]
    out[1:-1] = 0.5 * (h[:-1] + h[1:])
    return out


def _clean_path(path: np.ndarray) -> np.ndarray:
    """The polyline without repeated points; at least two points."""
    p = np.asarray(path, float).reshape(-1, 2)
    if len(p) > 1:
        keep = np.r_[True, np.hypot(*np.diff(p, axis=0).T) > 1e-6]
        p = p[keep]
    return p


@dataclass(frozen=True)
class PathPrediction:
    """Paths ahead of ``n`` obstacles (``has`` false: none, constant velocity).

    Attributes: ``has (n,)``; ``pts (n, N, 2)`` the polylines padded by repeating the last point;
    ``s (n, N)`` arc length along each from its first point [m]; ``head (n, N)`` the heading at
    each point [rad] (unwrapped); ``chord (n,)`` [m] (module doc; 0: none); ``s0 (n,)`` the arc
    position of the obstacle's centre, or with a chord of its front, and ``lat (n,)`` the centre's
    signed offset (left positive) [m]; ``speed``, ``accel``, ``v_max (n,)`` [m/s, m/s^2, m/s].
    """

    has: np.ndarray
    pts: np.ndarray
    s: np.ndarray
    head: np.ndarray
    chord: np.ndarray
    s0: np.ndarray
    lat: np.ndarray
    speed: np.ndarray
    accel: np.ndarray
    v_max: np.ndarray

    @property
    def n(self) -> int:
        return len(self.has)

    @staticmethod
    def none(n: int) -> "PathPrediction":
        """``n`` obstacles without a path."""
        z = np.zeros(n)
        return PathPrediction(np.zeros(n, bool), np.zeros((n, 2, 2)), np.zeros((n, 2)), np.zeros((n, 2)),
                              z, z.copy(), z.copy(), z.copy(), z.copy(), z.copy())

    @staticmethod
    def build(centres: np.ndarray, paths: Sequence[np.ndarray | None], speed: Sequence[float],
              accel: Sequence[float], v_max: Sequence[float], yaws: Sequence[float] | None = None,
              chords: Sequence[float] | None = None) -> "PathPrediction":
        """Paths for obstacles with centres ``(n, 2)`` now: ``paths[k]`` a polyline ``(N_k, 2)`` [m]
        that passes by the centre within its first :data:`PROJECT_SEARCH_M` metres (None, or fewer
        than two distinct points: constant velocity), with the speed, acceleration and top speed;
        ``chords`` (with ``yaws`` [rad], the obstacles' yaw now): the vehicles' lengths [m]."""
        centres = np.asarray(centres, float).reshape(-1, 2)
        n = len(centres)
        chord = np.zeros(n) if chords is None else np.asarray(chords, float).reshape(n)
        yaw = np.zeros(n) if yaws is None else np.asarray(yaws, float).reshape(n)
        clean = [None if p is None else _clean_path(p) for p in paths]
        clean = [p if p is not None and len(p) >= 2 else None for p in clean]
        N = max([2] + [len(p) for p in clean if p is not None])
        out = PathPrediction.none(n)
        pts, s, head = np.zeros((n, N, 2)), np.zeros((n, N)), np.zeros((n, N))
        has, s0, lat = out.has.copy(), out.s0.copy(), out.lat.copy()
        for k, p in enumerate(clean):
            if p is None:
                continue
            sk = np.r_[0.0, np.cumsum(np.hypot(*np.diff(p, axis=0).T))]
            hk = _headings(p)
            m = len(p)
            pts[k, :m], pts[k, m:] = p, p[-1]
            s[k, :m], s[k, m:] = sk, sk[-1]
            head[k, :m], head[k, m:] = hk, hk[-1]
            has[k] = True
            if chord[k] <= 0.0:
                s0[k], lat[k] = _project(p, sk, centres[k])
                continue
            front = centres[k] + 0.5 * chord[k] * np.array([np.cos(yaw[k]), np.sin(yaw[k])])
            s0[k], _ = _project(p, sk, front)
            mid, h = _chord_pose(pts[k:k + 1], s[k:k + 1], head[k:k + 1], np.array([[s0[k]]]), chord[k:k + 1])
            d = centres[k] - mid[0, 0]
            lat[k] = float(np.cos(h[0, 0]) * d[1] - np.sin(h[0, 0]) * d[0])
        return PathPrediction(has, pts, s, head, chord, s0, lat, np.asarray(speed, float).reshape(n),
                              np.asarray(accel, float).reshape(n), np.asarray(v_max, float).reshape(n))

    def subset(self, idx: np.ndarray) -> "PathPrediction":
        """The rows ``idx`` (indices)."""
        idx = np.asarray(idx, int)
        return PathPrediction(self.has[idx], self.pts[idx], self.s[idx], self.head[idx], self.chord[idx], self.s0[idx],
                              self.lat[idx], self.speed[idx], self.accel[idx], self.v_max[idx])

    def concat(self, other: "PathPrediction") -> "PathPrediction":
        """Both in one, ``other``'s rows after these (polylines padded to one length)."""
        N = max(self.pts.shape[1], other.pts.shape[1])

        def pad(a: np.ndarray) -> np.ndarray:
            extra = N - a.shape[1]
            return a if extra == 0 else np.concatenate([a, np.repeat(a[:, -1:], extra, axis=1)], axis=1)

        return PathPrediction(
            np.concatenate([self.has, other.has]), np.concatenate([pad(self.pts), pad(other.pts)]),
            np.concatenate([pad(self.s), pad(other.s)]), np.concatenate([pad(self.head), pad(other.head)]),
            *(np.concatenate([getattr(self, f), getattr(other, f)])
              for f in ("chord", "s0", "lat", "speed", "accel", "v_max")))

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
        pts, s, head, chord = self.pts[rows], self.s[rows], self.head[rows], self.chord[rows]
        s0, lat = self.s0[rows], self.lat[rows]
        ds = travel(t, self.speed[rows], self.accel[rows], self.v_max[rows])        # (m, T)
        p1, h1 = _chord_pose(pts, s, head, s0[:, None] + ds, chord)
        p0, h0 = _chord_pose(pts, s, head, s0[:, None], chord)
        out[..., 0] = (p1[..., 0] - lat[:, None] * np.sin(h1)) - (p0[..., 0] - lat[:, None] * np.sin(h0))
        out[..., 1] = (p1[..., 1] + lat[:, None] * np.cos(h1)) - (p0[..., 1] + lat[:, None] * np.cos(h0))
        out[..., 2] = (h1 - h0 + np.pi) % (2.0 * np.pi) - np.pi
        return out


def _chord_pose(pts: np.ndarray, s: np.ndarray, head: np.ndarray, q: np.ndarray,
                chord: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The pose at arc positions ``q (m, T)`` of paths ``(m, N, ...)``: centre ``(m, T, 2)`` and yaw
    ``(m, T)`` [rad]; rows with ``chord (m,)`` above 0 from front (at ``q``) and rear on the path, the
    others on the path (module doc)."""
    x, y, h = _along(pts, s, head, q)
    on = chord > 0.0
    if on.any():
        xb, yb, _ = _along(pts, s, head, q - chord[:, None])
        cx, cy = 0.5 * (x + xb), 0.5 * (y + yb)
        hc = np.arctan2(y - yb, x - xb)
        x, y, h = (np.where(on[:, None], a, b) for a, b in ((cx, x), (cy, y), (hc, h)))
    return np.stack([x, y], -1), h


def _project(p: np.ndarray, s: np.ndarray, c: np.ndarray) -> tuple[float, float]:
    """Arc position [m] and signed lateral offset (left positive) [m] of point ``c`` on polyline ``p``
    (segments starting within :data:`PROJECT_SEARCH_M` of its start; before the start or past the end,
    on the end segments' extensions)."""
    a, b = p[:-1], p[1:]
    ab = b - a
    L = np.maximum(np.hypot(ab[:, 0], ab[:, 1]), 1e-12)
    u = ((c[0] - a[:, 0]) * ab[:, 0] + (c[1] - a[:, 1]) * ab[:, 1]) / L
    lo = np.where(np.arange(len(a)) == 0, -np.inf, 0.0)
    hi = np.where(np.arange(len(a)) == len(a) - 1, np.inf, L)
    uc = np.clip(u, lo, hi)
    fx, fy = a[:, 0] + uc * ab[:, 0] / L, a[:, 1] + uc * ab[:, 1] / L
    d = np.hypot(c[0] - fx, c[1] - fy)
    d = np.where(s[:-1] <= PROJECT_SEARCH_M, d, np.inf)
    i = int(np.argmin(d))
    side = (ab[i, 0] * (c[1] - a[i, 1]) - ab[i, 1] * (c[0] - a[i, 0])) / L[i]
    return float(s[i] + uc[i]), float(side)


def _along(pts: np.ndarray, s: np.ndarray, head: np.ndarray, q: np.ndarray) -> tuple[np.ndarray, ...]:
    """Position and heading at arc positions ``q (m, T)`` on the padded polylines ``(m, N, ...)``:
    linear between vertices, straight on along the end segments beyond either end."""
    m, N = s.shape
    # one sorted array over all rows: row r's arc lengths offset by r * (the longest path + 1)
    stride = float(s[:, -1].max()) + 1.0
    off = np.arange(m)[:, None] * stride
    qc = np.clip(q, 0.0, s[:, -1:])
    last = np.array([int(np.searchsorted(r, r[-1], "left")) for r in s])     # index of each path's end
    seg = np.searchsorted((s + off).ravel(), (qc + off).ravel(), "right").reshape(q.shape) - 1 \
        - np.arange(m)[:, None] * N
    seg = np.clip(seg, 0, np.maximum(last - 1, 0)[:, None])
    r = np.arange(m)[:, None]
    sa, sb = s[r, seg], s[r, seg + 1]
    pa, pb = pts[r, seg], pts[r, seg + 1]
    span = np.maximum(sb - sa, 1e-12)
    u = (q - sa) / span                          # beyond the ends: <0 or >1, extrapolated on the segment
    x = pa[..., 0] + u * (pb[..., 0] - pa[..., 0])
    y = pa[..., 1] + u * (pb[..., 1] - pa[..., 1])
    uh = np.clip(u, 0.0, 1.0)
    h = head[r, seg] + uh * (head[r, seg + 1] - head[r, seg])
    return x, y, h
