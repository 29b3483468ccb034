"""Shortest obstacle-free curves of bounded curvature: Dubins (forward only) and Reeds-Shepp.

Used by :mod:`sumo_acodwa.planning.hybrid_astar` for its analytic expansion. A
curve is three segments, each a type (+1 left arc, -1 right arc, 0 straight)
and a signed length [m] (negative = driven in reverse), at turning radius ``R``.

- Dubins (L. E. Dubins, 1957): the six words LSL, RSR, LSR, RSL, RLR, LRL.
- Reeds-Shepp (J. A. Reeds and L. A. Shepp, 1990): the CSC and CCC families
  (C|C|C, C|CC, CC|C with their time-flip, reflection and backwards variants),
  formulas as in PythonRobotics' ``reeds_shepp_path_planning``. The four- and
  five-segment families (CCCC, CCSC, CCSCC) are left out: the curve found is
  then not always the shortest, only a feasible one; the search around it
  makes up for the rest.

Every candidate is integrated and kept only if it ends in the goal pose
(1e-6 in the normalised frame), so a slip in a formula can cost optimality
but never feasibility. The reference point is the rectangle's centre, moving
tangent to its heading (the project's unicycle model, as ``moveToXY`` places it).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

_PI = math.pi
_TWO_PI = 2.0 * math.pi


@njit(cache=True)
def _mod2pi(a: float) -> float:
    v = a % _TWO_PI
    return v if v >= 0.0 else v + _TWO_PI


@njit(cache=True)
def _pi2pi(a: float) -> float:
    return (a + _PI) % _TWO_PI - _PI


@njit(cache=True)
def advance(x: float, y: float, th: float, kind: int, s: float, R: float) -> tuple[float, float, float]:
    """The pose after a segment of type ``kind`` and signed length ``s`` [m] from ``(x, y, th)``."""
    if kind == 0:
        return x + s * math.cos(th), y + s * math.sin(th), th
    k = kind / R
    turn = k * s
    half = 0.5 * turn
    chord = s if abs(half) < 1e-12 else s * math.sin(half) / half
    mid = th + half
    return x + chord * math.cos(mid), y + chord * math.sin(mid), th + turn


@njit(cache=True)
def _ends_in(types: np.ndarray, lens: np.ndarray, gx: float, gy: float, gth: float) -> bool:
    """Whether the unit-radius curve from the origin (heading 0) ends in ``(gx, gy, gth)``."""
    x, y, th = 0.0, 0.0, 0.0
    for i in range(3):
        x, y, th = advance(x, y, th, types[i], lens[i], 1.0)
    return abs(x - gx) < 1e-6 and abs(y - gy) < 1e-6 and abs(_pi2pi(th - gth)) < 1e-6


@njit(cache=True)
def _consider(best_t: np.ndarray, best_l: np.ndarray, best: np.ndarray, t0: int, t1: int, t2: int,
              l0: float, l1: float, l2: float, gx: float, gy: float, gth: float, forward_only: bool) -> None:
    if forward_only and (l0 < -1e-12 or l1 < -1e-12 or l2 < -1e-12):
        return
    total = abs(l0) + abs(l1) + abs(l2)
    if total >= best[0]:
        return
    types = np.array([t0, t1, t2], np.int64)
    lens = np.array([l0, l1, l2])
    if not _ends_in(types, lens, gx, gy, gth):
        return
    best[0] = total
    best_t[:] = types
    best_l[:] = lens


@njit(cache=True)
def _dubins_words(gx: float, gy: float, gth: float, bt: np.ndarray, bl: np.ndarray, best: np.ndarray) -> None:
    d = math.hypot(gx, gy)
    theta = _mod2pi(math.atan2(gy, gx))
    a = _mod2pi(-theta)
    b = _mod2pi(gth - theta)
    sa, sb, ca, cb = math.sin(a), math.sin(b), math.cos(a), math.cos(b)
    cab = math.cos(a - b)
    # LSL
    p2 = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sa - sb)
    if p2 >= 0.0:
        tmp = math.atan2(cb - ca, d + sa - sb)
        _consider(bt, bl, best, 1, 0, 1, _mod2pi(-a + tmp), math.sqrt(p2), _mod2pi(b - tmp), gx, gy, gth, True)
    # RSR
    p2 = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sb - sa)
    if p2 >= 0.0:
        tmp = math.atan2(ca - cb, d - sa + sb)
        _consider(bt, bl, best, -1, 0, -1, _mod2pi(a - tmp), math.sqrt(p2), _mod2pi(-b + tmp), gx, gy, gth, True)
    # LSR
    p2 = -2.0 + d * d + 2.0 * cab + 2.0 * d * (sa + sb)
    if p2 >= 0.0:
        p = math.sqrt(p2)
        tmp = math.atan2(-ca - cb, d + sa + sb) - math.atan2(-2.0, p)
        _consider(bt, bl, best, 1, 0, -1, _mod2pi(-a + tmp), p, _mod2pi(-b + tmp), gx, gy, gth, True)
    # RSL
    p2 = d * d - 2.0 + 2.0 * cab - 2.0 * d * (sa + sb)
    if p2 >= 0.0:
        p = math.sqrt(p2)
        tmp = math.atan2(ca + cb, d - sa - sb) - math.atan2(2.0, p)
        _consider(bt, bl, best, -1, 0, 1, _mod2pi(a - tmp), p, _mod2pi(b - tmp), gx, gy, gth, True)
    # RLR
    tmp = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sa - sb)) / 8.0
    if abs(tmp) <= 1.0:
        p = _mod2pi(_TWO_PI - math.acos(tmp))
        t = _mod2pi(a - math.atan2(ca - cb, d - sa + sb) + 0.5 * p)
        _consider(bt, bl, best, -1, 1, -1, t, p, _mod2pi(a - b - t + p), gx, gy, gth, True)
    # LRL
    tmp = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sb - sa)) / 8.0
    if abs(tmp) <= 1.0:
        p = _mod2pi(_TWO_PI - math.acos(tmp))
        t = _mod2pi(-a - math.atan2(ca - cb, d + sa - sb) + 0.5 * p)
        _consider(bt, bl, best, 1, -1, 1, t, p, _mod2pi(b - a - t + p), gx, gy, gth, True)


@njit(cache=True)
def _polar(x: float, y: float) -> tuple[float, float]:
    return math.hypot(x, y), math.atan2(y, x)


@njit(cache=True)
def _rs_base(fam: int, x: float, y: float, phi: float) -> tuple[bool, float, float, float, int, int, int]:
    """One base word of Reeds-Shepp on the unit circle: (ok, t, u, v, types...)."""
    if fam == 0:      # L S L
        u, t = _polar(x - math.sin(phi), y - 1.0 + math.cos(phi))
        if 0.0 <= t <= _PI:
            v = _mod2pi(phi - t)
            if 0.0 <= v <= _PI:
                return True, t, u, v, 1, 0, 1
    elif fam == 1:    # L S R
        u1, t1 = _polar(x + math.sin(phi), y - 1.0 - math.cos(phi))
        u1 = u1 * u1
        if u1 >= 4.0:
            u = math.sqrt(u1 - 4.0)
            t = _mod2pi(t1 + math.atan2(2.0, u))
            v = _mod2pi(t - phi)
            if t >= 0.0 and v >= 0.0:
                return True, t, u, v, 1, 0, -1
    else:
        zeta = x - math.sin(phi)
        eeta = y - 1.0 + math.cos(phi)
        u1, theta = _polar(zeta, eeta)
        if u1 <= 4.0:
            if fam == 2:    # L | R | L
                A = math.acos(0.25 * u1)
                t = _mod2pi(A + theta + 0.5 * _PI)
                u = _mod2pi(_PI - 2.0 * A)
                v = _mod2pi(phi - t - u)
                return True, t, -u, v, 1, -1, 1
            if fam == 3:    # L | R L
                A = math.acos(0.25 * u1)
                t = _mod2pi(A + theta + 0.5 * _PI)
                u = _mod2pi(_PI - 2.0 * A)
                v = _mod2pi(-phi + t + u)
                return True, t, -u, -v, 1, -1, 1
            if fam == 4 and u1 > 1e-12:    # L R | L
                u = math.acos(1.0 - u1 * u1 * 0.125)
                sa = 2.0 * math.sin(u) / u1
                if abs(sa) <= 1.0:
                    A = math.asin(sa)
                    t = _mod2pi(-A + theta + 0.5 * _PI)
                    v = _mod2pi(t - u - phi)
                    return True, t, u, -v, 1, -1, 1
    return False, 0.0, 0.0, 0.0, 0, 0, 0


@njit(cache=True)
def _rs_words(gx: float, gy: float, gth: float, bt: np.ndarray, bl: np.ndarray, best: np.ndarray) -> None:
    for fam in range(5):
        for var in range(8 if fam >= 2 else 4):
            back = var >= 4
            x, y, phi = gx, gy, gth
            if back:   # the curve driven backwards: the goal seen from the end
                x = gx * math.cos(gth) + gy * math.sin(gth)
                y = gx * math.sin(gth) - gy * math.cos(gth)
            flip = (var % 4) in (1, 3)      # time-flip: every length negated
            refl = (var % 4) in (2, 3)      # reflection: left <-> right
            if flip:
                x = -x
            if refl:
                y = -y
            if flip != refl:
                phi = -phi
            ok, t, u, v, a0, a1, a2 = _rs_base(fam, x, y, phi)
            if not ok:
                continue
            s = -1.0 if flip else 1.0
            m = -1 if refl else 1
            if back:
                _consider(bt, bl, best, a2 * m, a1 * m, a0 * m, s * v, s * u, s * t, gx, gy, gth, False)
            else:
                _consider(bt, bl, best, a0 * m, a1 * m, a2 * m, s * t, s * u, s * v, gx, gy, gth, False)


@njit(cache=True)
def shortest_curve(x: float, y: float, th: float, gx: float, gy: float, gth: float, R: float,
                   reverse: bool) -> tuple[bool, np.ndarray, np.ndarray]:
    """The shortest Dubins (``reverse`` False) or Reeds-Shepp curve between two poses.

    Returns ``(found, types (3,), lengths (3,) [m])``; lengths are signed (negative = reverse).
    """
    c, s = math.cos(th), math.sin(th)
    dx, dy = gx - x, gy - y
    lx = (c * dx + s * dy) / R
    ly = (-s * dx + c * dy) / R
    lth = _pi2pi(gth - th)
    bt = np.zeros(3, np.int64)
    bl = np.zeros(3)
    best = np.array([np.inf])
    _dubins_words(lx, ly, lth, bt, bl, best)
    if reverse:
        _rs_words(lx, ly, lth, bt, bl, best)
    return bool(np.isfinite(best[0])), bt, bl * R
