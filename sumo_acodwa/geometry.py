"""Shapes and exact geometry, vectorised over many poses and many obstacles.

Obstacles are oriented rectangles (vehicles), polygons (SUMO polygons, convex
or not, filled or open) and discs (POIs). A :class:`ShapeSet` stores them as
*convex parts* (every polygon is split into convex pieces, an open polyline
into segments, a rectangle is one part) padded to a common vertex count, plus
discs, so one set of array operations handles all of them.

The ego is an oriented rectangle. Against every obstacle this module gives:

- exact overlap: the separating-axis test (rectangle against each convex
  part) and the rectangle-disc box distance;
- exact distance: the minimum over vertex-to-edge distances both ways
  (zero where the shapes overlap).

Units: metres and radians; yaw is ENU (0 = +x, counter-clockwise); a pose is
the geometric centre. Moving obstacles carry a velocity [m/s] and can be
evaluated at a time offset ``t`` [s]: at constant velocity, or, for the obstacles with a
path ahead (:class:`~sumo_acodwa.prediction.PathPrediction`, a vehicle along its lanes),
moved and turned rigidly about their centres as the path says.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field, replace

import numpy as np

from sumo_acodwa.jit import kernel
from sumo_acodwa.prediction import PathPrediction

_EPS = 1e-12


# ----------------------------------------------------------------------------- shapes


@dataclass(frozen=True)
class Rect:
    """Oriented rectangle: centre [m], yaw [rad, ENU], length along yaw, width [m]."""

    cx: float
    cy: float
    yaw: float
    length: float
    width: float
    vx: float = 0.0
    vy: float = 0.0
    id: str = ""
    kind: str = "vehicle"


@dataclass(frozen=True)
class Polygon:
    """Polygon from (x, y) points [m]; ``filled=False`` is an open polyline (a wall)."""

    points: tuple[tuple[float, float], ...]
    filled: bool = True
    vx: float = 0.0
    vy: float = 0.0
    id: str = ""
    kind: str = "polygon"


@dataclass(frozen=True)
class Disc:
    """Disc: centre and radius [m] (SUMO POIs)."""

    cx: float
    cy: float
    radius: float
    vx: float = 0.0
    vy: float = 0.0
    id: str = ""
    kind: str = "poi"


Shape = Rect | Polygon | Disc


def rect_corners(x: np.ndarray | float, y: np.ndarray | float, yaw: np.ndarray | float,
                 length: np.ndarray | float, width: np.ndarray | float) -> np.ndarray:
    """Corners of oriented rectangles, counter-clockwise, shape ``(..., 4, 2)`` (a length and width
    each, or one for all)."""
    x, y, yaw = np.broadcast_arrays(np.asarray(x, float), np.asarray(y, float), np.asarray(yaw, float))
    c, s = np.cos(yaw), np.sin(yaw)
    lx = (0.5 * np.asarray(length, float))[..., None] * np.array([1.0, -1.0, -1.0, 1.0])
    ly = (0.5 * np.asarray(width, float))[..., None] * np.array([1.0, 1.0, -1.0, -1.0])
    # front-left, rear-left, rear-right, front-right: counter-clockwise
    px = x[..., None] + c[..., None] * lx - s[..., None] * ly
    py = y[..., None] + s[..., None] * lx + c[..., None] * ly
    return np.stack([px, py], axis=-1)


def _signed_area(pts: np.ndarray) -> float:
    x, y = pts[:, 0], pts[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def _clean_ring(points: Sequence[Sequence[float]] | np.ndarray) -> np.ndarray:
    pts = np.asarray(points, float).reshape(-1, 2)
    if len(pts) > 1 and np.allclose(pts[0], pts[-1]):
        pts = pts[:-1]
    keep = [0]
    for i in range(1, len(pts)):
        if not np.allclose(pts[i], pts[keep[-1]]):
            keep.append(i)
    return pts[keep]


def _is_convex(ccw: np.ndarray) -> bool:
    a = ccw
    b = np.roll(ccw, -1, axis=0)
    c = np.roll(ccw, -2, axis=0)
    cross = (b[:, 0] - a[:, 0]) * (c[:, 1] - b[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - b[:, 0])
    return bool(np.all(cross >= -1e-12))


def triangulate(points: Sequence[Sequence[float]] | np.ndarray) -> list[np.ndarray]:
    """Split a simple polygon into convex parts (itself if convex, else ear-clipped triangles)."""
    pts = _clean_ring(points)
    if len(pts) < 3:
        return [pts]
    if _signed_area(pts) < 0:
        pts = pts[::-1]
    if _is_convex(pts):
        return [pts]
    idx = list(range(len(pts)))
    tris: list[np.ndarray] = []
    guard = 0
    while len(idx) > 3 and guard < 10 * len(pts) ** 2:
        guard += 1
        n = len(idx)
        for k in range(n):
            i0, i1, i2 = idx[k - 1], idx[k], idx[(k + 1) % n]
            a, b, c = pts[i0], pts[i1], pts[i2]
            cross = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
            if cross <= 1e-12:
                continue
            tri = np.array([a, b, c])
            others = [pts[j] for j in idx if j not in (i0, i1, i2)]
            if others and np.any(_points_in_convex(np.array(others), tri) & ~_on_vertices(np.array(others), tri)):
                continue
            tris.append(tri)
            idx.pop(k)
            break
        else:  # degenerate (collinear or self-touching) remainder: fan it
            break
    if len(idx) >= 3:
        rest = pts[idx]
        tris.extend(np.array([rest[0], rest[i], rest[i + 1]]) for i in range(1, len(rest) - 1))
    return tris


def _on_vertices(p: np.ndarray, poly: np.ndarray) -> np.ndarray:
    return np.any(np.all(np.isclose(p[:, None, :], poly[None, :, :]), axis=-1), axis=1)


def _points_in_convex(p: np.ndarray, poly: np.ndarray) -> np.ndarray:
    a = poly
    b = np.roll(poly, -1, axis=0)
    cross = ((b[:, 0] - a[:, 0])[None] * (p[:, 1:2] - a[None, :, 1])
             - (b[:, 1] - a[:, 1])[None] * (p[:, 0:1] - a[None, :, 0]))
    return np.all(cross >= -1e-12, axis=1)


# ----------------------------------------------------------------------------- shape set


_EMPTY: ShapeSet | None = None   # ShapeSet.empty()'s


@dataclass(frozen=True)
class ShapeSet:
    """Obstacles as convex parts and discs, with a velocity per obstacle.

    Attributes (``n`` obstacles, ``P`` convex parts of ``V`` vertices, ``D`` discs):
    ``verts (P, V, 2)`` counter-clockwise, padded by repeating the last vertex;
    ``part_owner (P,)`` and ``disc_owner (D,)`` map parts to obstacles;
    ``vel (n, 2)`` [m/s]; ``centre (n, 2)`` and ``radius (n,)`` a bounding circle;
    ``paths``: the obstacles' paths ahead (None: every obstacle at constant velocity).
    """

    ids: tuple[str, ...]
    kinds: tuple[str, ...]
    vel: np.ndarray
    verts: np.ndarray
    part_owner: np.ndarray
    part_area: np.ndarray
    disc_c: np.ndarray
    disc_r: np.ndarray
    disc_owner: np.ndarray
    centre: np.ndarray
    radius: np.ndarray
    _edge_ok: np.ndarray = field(repr=False)
    paths: PathPrediction | None = field(default=None, repr=False)

    # -- construction --------------------------------------------------------
    @staticmethod
    def empty() -> ShapeSet:
        """The set of no obstacles (one instance: its arrays are all of size 0)."""
        global _EMPTY
        if _EMPTY is None:
            _EMPTY = ShapeSet.from_shapes([])
        return _EMPTY

    @staticmethod
    def from_shapes(shapes: Iterable[Shape]) -> ShapeSet:
        """Build from :class:`Rect`, :class:`Polygon` and :class:`Disc` objects (only rectangles, the
        vehicles of a scene: :meth:`from_rects`, the same set without a loop per shape)."""
        shapes = list(shapes)
        if shapes and all(type(s) is Rect for s in shapes):
            return ShapeSet.from_rects(shapes)      # type: ignore[arg-type]
        ids: list[str] = []
        kinds: list[str] = []
        vel: list[tuple[float, float]] = []
        parts: list[np.ndarray] = []
        owner: list[int] = []
        dc: list[tuple[float, float]] = []
        dr: list[float] = []
        downer: list[int] = []
        centre: list[np.ndarray] = []
        radius: list[float] = []
        for k, s in enumerate(shapes):
            ids.append(s.id or f"obstacle_{k}")
            kinds.append(s.kind)
            vel.append((float(s.vx), float(s.vy)))
            if isinstance(s, Disc):
                dc.append((float(s.cx), float(s.cy)))
                dr.append(float(s.radius))
                downer.append(k)
                centre.append(np.array([s.cx, s.cy], float))
                radius.append(float(s.radius))
                continue
            if isinstance(s, Rect):
                pieces = [rect_corners(s.cx, s.cy, s.yaw, s.length, s.width)]
            elif isinstance(s, Polygon):
                ring = _clean_ring(s.points)
                if s.filled and len(ring) >= 3:
                    pieces = triangulate(ring)
                else:
                    pts = np.asarray(s.points, float).reshape(-1, 2)
                    pieces = [pts] if len(pts) == 1 else [pts[i:i + 2] for i in range(len(pts) - 1)]
            else:  # pragma: no cover
                raise TypeError(f"unknown shape {type(s).__name__}")
            allpts = np.concatenate(pieces)
            c = 0.5 * (allpts.min(axis=0) + allpts.max(axis=0))
            centre.append(c)
            radius.append(float(np.max(np.hypot(*(allpts - c).T))))
            for piece in pieces:
                parts.append(piece)
                owner.append(k)
        V = max((len(p) for p in parts), default=3)
        V = max(V, 3)
        verts = np.zeros((len(parts), V, 2))
        area = np.zeros(len(parts))
        for i, p in enumerate(parts):
            if len(p) >= 3 and _signed_area(p) < 0:
                p = p[::-1]
            verts[i, : len(p)] = p
            verts[i, len(p):] = p[-1]
            area[i] = abs(_signed_area(p)) if len(p) >= 3 else 0.0
        e = np.roll(verts, -1, axis=1) - verts
        edge_ok = np.hypot(e[..., 0], e[..., 1]) > 1e-9
        return ShapeSet(
            ids=tuple(ids), kinds=tuple(kinds),
            vel=np.asarray(vel, float).reshape(-1, 2),
            verts=verts, part_owner=np.asarray(owner, int), part_area=area,
            disc_c=np.asarray(dc, float).reshape(-1, 2), disc_r=np.asarray(dr, float),
            disc_owner=np.asarray(downer, int),
            centre=np.asarray(centre, float).reshape(-1, 2), radius=np.asarray(radius, float),
            _edge_ok=edge_ok,
        )

    @staticmethod
    def from_rects(rects: Sequence[Rect]) -> ShapeSet:
        """:meth:`from_shapes` of rectangles only, in arrays: each one convex part of its four
        corners (:func:`rect_corners`' order, reversed where its length or width is negative), its
        bounding circle about the corners' box centre."""
        n = len(rects)
        a = np.array([(r.cx, r.cy, r.yaw, r.length, r.width, r.vx, r.vy) for r in rects], float).reshape(n, 7)
        verts = rect_corners(a[:, 0], a[:, 1], a[:, 2], a[:, 3], a[:, 4])
        centre = 0.5 * (verts.min(axis=1) + verts.max(axis=1))
        radius = np.max(np.hypot(verts[..., 0] - centre[:, None, 0], verts[..., 1] - centre[:, None, 1]), axis=1)
        def signed_area() -> np.ndarray:
            x, y = verts[..., 0], verts[..., 1]
            return 0.5 * np.sum(x * np.roll(y, -1, axis=1) - np.roll(x, -1, axis=1) * y, axis=1)

        flip = signed_area() < 0
        verts[flip] = verts[flip, ::-1]
        area = signed_area()
        e = np.roll(verts, -1, axis=1) - verts
        return ShapeSet(
            ids=tuple(r.id or f"obstacle_{k}" for k, r in enumerate(rects)), kinds=tuple(r.kind for r in rects),
            vel=a[:, 5:7].copy(), verts=verts, part_owner=np.arange(n), part_area=np.abs(area),
            disc_c=np.zeros((0, 2)), disc_r=np.zeros(0), disc_owner=np.zeros(0, int),
            centre=centre, radius=radius, _edge_ok=np.hypot(e[..., 0], e[..., 1]) > 1e-9,
        )

    @property
    def n(self) -> int:
        return len(self.ids)

    @property
    def moving(self) -> np.ndarray:
        """(n,) bool: obstacles with a non-zero velocity."""
        return np.hypot(self.vel[:, 0], self.vel[:, 1]) > 1e-6

    def subset(self, mask: np.ndarray) -> ShapeSet:
        """The obstacles where ``mask`` (n,) is true (or the given indices)."""
        idx = np.flatnonzero(mask) if np.asarray(mask).dtype == bool else np.asarray(mask, int)
        remap = -np.ones(self.n, int)
        remap[idx] = np.arange(len(idx))
        pk = remap[self.part_owner] >= 0 if len(self.part_owner) else np.zeros(0, bool)
        dk = remap[self.disc_owner] >= 0 if len(self.disc_owner) else np.zeros(0, bool)
        return ShapeSet(
            ids=tuple(self.ids[i] for i in idx), kinds=tuple(self.kinds[i] for i in idx),
            vel=self.vel[idx], verts=self.verts[pk], part_owner=remap[self.part_owner[pk]],
            part_area=self.part_area[pk], disc_c=self.disc_c[dk], disc_r=self.disc_r[dk],
            disc_owner=remap[self.disc_owner[dk]], centre=self.centre[idx], radius=self.radius[idx],
            _edge_ok=self._edge_ok[pk], paths=None if self.paths is None else self.paths.subset(idx),
        )

    def concat(self, other: ShapeSet) -> ShapeSet:
        """Both sets in one (the other's obstacles numbered after this one's)."""
        V = max(self.verts.shape[1], other.verts.shape[1])

        def pad(v: np.ndarray, ok: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
            if v.shape[1] == V:
                return v, ok
            extra = V - v.shape[1]
            v2 = np.concatenate([v, np.repeat(v[:, -1:], extra, axis=1)], axis=1)
            e = np.roll(v2, -1, axis=1) - v2
            return v2, np.hypot(e[..., 0], e[..., 1]) > 1e-9

        va, oka = pad(self.verts, self._edge_ok)
        vb, okb = pad(other.verts, other._edge_ok)
        return ShapeSet(
            ids=self.ids + other.ids, kinds=self.kinds + other.kinds,
            vel=np.concatenate([self.vel, other.vel]),
            verts=np.concatenate([va, vb]),
            part_owner=np.concatenate([self.part_owner, other.part_owner + self.n]).astype(int),
            part_area=np.concatenate([self.part_area, other.part_area]),
            disc_c=np.concatenate([self.disc_c, other.disc_c]),
            disc_r=np.concatenate([self.disc_r, other.disc_r]),
            disc_owner=np.concatenate([self.disc_owner, other.disc_owner + self.n]).astype(int),
            centre=np.concatenate([self.centre, other.centre]),
            radius=np.concatenate([self.radius, other.radius]),
            _edge_ok=np.concatenate([oka, okb]),
            paths=None if self.paths is None and other.paths is None else
            (self.paths or PathPrediction.none(self.n)).concat(other.paths or PathPrediction.none(other.n)),
        )

    def near(self, point: Sequence[float], reach_m: float) -> np.ndarray:
        """(n,) bool: obstacles whose bounding circle comes within ``reach_m`` of ``point``."""
        d = np.hypot(self.centre[:, 0] - point[0], self.centre[:, 1] - point[1]) - self.radius
        return d <= reach_m

    # -- queries -------------------------------------------------------------
    def with_paths(self, paths: PathPrediction) -> ShapeSet:
        """The set with paths ahead (one row per obstacle)."""
        if paths.n != self.n:
            raise ValueError(f"{paths.n} paths for {self.n} obstacles")
        return replace(self, paths=paths)

    @property
    def on_paths(self) -> bool:
        """Whether some obstacle moves along a path (else all at constant velocity)."""
        return self.paths is not None and bool(self.paths.has.any())

    def motion(self, t: np.ndarray) -> np.ndarray:
        """Each obstacle's rigid motion after ``t (T,)`` [s], ``(n, T, 3)``: the displacement of its
        centre [m] and its yaw change [rad] (constant velocity: ``vel * t`` and 0)."""
        t = np.asarray(t, float).reshape(-1)
        out = np.zeros((self.n, len(t), 3))
        out[..., :2] = t[None, :, None] * self.vel[:, None, :]
        if self.on_paths:
            assert self.paths is not None
            out[self.paths.has] = self.paths.motion(t)
        return out

    def _posed(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Part vertices ``(U, P, V, 2)`` and disc centres ``(U, D, 2)`` at the distinct times of ``t``
        (each obstacle moved and turned about its centre by :meth:`motion`), and each time's row ``(K,)``."""
        assert self.paths is not None
        has = self.paths.has
        tu, iu = np.unique(np.asarray(t, float), return_inverse=True)
        mo = self.motion(tu)                                              # (n, U, 3)
        c, s = np.cos(mo[..., 2]), np.sin(mo[..., 2])

        def move(p: np.ndarray, owner: np.ndarray) -> np.ndarray:
            """Points ``(Q, M, 2)`` of obstacles ``owner (Q,)`` at each time: ``(U, Q, M, 2)``."""
            rel = (p - self.centre[owner][:, None, :])[None]                        # (1, Q, M, 2)
            cu, su = c[owner].T[:, :, None], s[owner].T[:, :, None]                 # (U, Q, 1)
            base = self.centre[owner][None] + mo[owner, :, :2].transpose(1, 0, 2)   # (U, Q, 2)
            out = np.empty((len(tu),) + p.shape)
            out[..., 0] = base[:, :, None, 0] + cu * rel[..., 0] - su * rel[..., 1]
            out[..., 1] = base[:, :, None, 1] + su * rel[..., 0] + cu * rel[..., 1]
            still = ~has[owner]                     # at constant velocity: shifted only, as without paths
            out[:, still] = p[still][None] + mo[owner[still], :, None, :2].transpose(1, 0, 2, 3)
            return out

        return move(self.verts, self.part_owner), move(self.disc_c[:, None], self.disc_owner)[:, :, 0], iu

    def _discs_at(self, t: np.ndarray | None) -> np.ndarray:
        if t is None:
            return self.disc_c
        if self.on_paths:
            _, discs, iu = self._posed(t)
            return discs[iu]
        return self.disc_c[None] + np.asarray(t, float)[:, None, None] * self.vel[self.disc_owner][None]

    def distance_to_points(self, points: np.ndarray) -> np.ndarray:
        """Exact distance from points ``(Q, 2)`` to each obstacle, ``(Q, n)``; 0 inside."""
        points = np.asarray(points, float).reshape(-1, 2)
        out = np.full((len(points), self.n), np.inf)
        if len(self.verts):
            d = _points_parts_distance(points, self.verts, self.part_area)
            _min_into(out, d, self.part_owner)
        if len(self.disc_c):
            dd = np.hypot(points[:, None, 0] - self.disc_c[None, :, 0],
                          points[:, None, 1] - self.disc_c[None, :, 1]) - self.disc_r[None]
            _min_into(out, np.maximum(dd, 0.0), self.disc_owner)
        return out

    def closest_points(self, point: Sequence[float], reach_m: float = math.inf) -> tuple[np.ndarray, np.ndarray]:
        """For one point: the closest point on each obstacle ``(n, 2)`` and its distance ``(n,)``
        (the point itself and 0 inside). With ``reach_m``, only the obstacles :meth:`near` it are
        measured; the others keep ``inf`` and the point ``(0, 0)``."""
        best_p = np.zeros((self.n, 2))
        best_d = np.full(self.n, np.inf)
        f, i = np.float64, np.int64
        _closest_points(float(point[0]), float(point[1]), float(reach_m), np.asarray(self.centre, f),
                        np.asarray(self.radius, f), np.asarray(self.verts, f), np.asarray(self.part_owner, i),
                        np.asarray(self.part_area, f), np.asarray(self.disc_c, f), np.asarray(self.disc_r, f),
                        np.asarray(self.disc_owner, i), best_p, best_d)
        return best_p, best_d

    def rect_distance(self, poses: np.ndarray, length: float, width: float,
                      t: np.ndarray | None = None) -> np.ndarray:
        """Exact distance from ego rectangles at ``poses (K, 3)`` to each obstacle, ``(K, n)``.

        Zero where they overlap. ``t (K,)``: time offset of each pose, for moving obstacles.
        """
        poses = np.atleast_2d(np.asarray(poses, float))
        K = len(poses)
        out = np.full((K, self.n), np.inf)
        if self.n == 0:
            return out
        if len(self.verts):
            _min_into(out, self._parts_kernel(poses, length, width, t, True), self.part_owner)
        if len(self.disc_c):
            dd = _rect_discs_signed(poses, length, width, self._discs_at(t), self.disc_r)
            _min_into(out, np.maximum(dd, 0.0), self.disc_owner)
        return out

    def rect_overlaps(self, poses: np.ndarray, length: float, width: float,
                      t: np.ndarray | None = None) -> np.ndarray:
        """Exact overlap of ego rectangles at ``poses (K, 3)`` with each obstacle, ``(K, n)`` bool."""
        poses = np.atleast_2d(np.asarray(poses, float))
        free = np.ones((len(poses), self.n))  # 0 where some part overlaps
        if self.n == 0:
            return free < 0.5
        if len(self.verts):
            _min_into(free, self._parts_kernel(poses, length, width, t, False), self.part_owner)
        if len(self.disc_c):
            dd = _rect_discs_signed(poses, length, width, self._discs_at(t), self.disc_r)
            _min_into(free, (dd >= 0.0).astype(float), self.disc_owner)
        return free < 0.5

    def _parts_kernel(self, poses: np.ndarray, length: float, width: float, t: np.ndarray | None,
                      distance: bool) -> np.ndarray:
        """``(K, P)``: each rectangle's exact distance to each convex part (0 where they overlap), or,
        ``distance=False``, 0 where they overlap and 1 where not (:func:`rect_part_distance`)."""
        if t is not None and self.on_paths:
            verts_u, _, iu = self._posed(np.broadcast_to(np.asarray(t, float), (len(poses),)))
            out = np.empty((len(poses), len(self.verts)))
            _rect_parts_posed(np.ascontiguousarray(poses[:, :3]), float(length), float(width),
                              np.ascontiguousarray(verts_u, np.float64), np.ascontiguousarray(self._edge_ok),
                              np.ascontiguousarray(iu, np.int64), distance, out)
            return out
        shift = self.vel[self.part_owner] if t is not None else np.zeros((len(self.verts), 2))
        tt = np.zeros(len(poses)) if t is None else np.broadcast_to(np.asarray(t, float), (len(poses),))
        out = np.empty((len(poses), len(self.verts)))
        _rect_parts(np.ascontiguousarray(poses[:, :3]), float(length), float(width),
                    np.ascontiguousarray(self.verts, np.float64), np.ascontiguousarray(self._edge_ok),
                    np.ascontiguousarray(shift, np.float64), np.ascontiguousarray(tt), distance, out)
        return out

    def bounds(self) -> tuple[float, float, float, float] | None:
        """(xmin, ymin, xmax, ymax) of all obstacles, or None when empty."""
        if self.n == 0:
            return None
        pts = [self.verts.reshape(-1, 2)]
        if len(self.disc_c):
            pts += [self.disc_c - self.disc_r[:, None], self.disc_c + self.disc_r[:, None]]
        allp = np.concatenate(pts)
        return (float(allp[:, 0].min()), float(allp[:, 1].min()),
                float(allp[:, 0].max()), float(allp[:, 1].max()))


def standing_rects(shapes: ShapeSet, dims: np.ndarray, grow_side: np.ndarray | float = 0.0,
                   prefix: str = "") -> ShapeSet:
    """Each obstacle of ``shapes`` as a standing rectangle: its centre, ``dims (n, 3)`` (yaw, length,
    width; :func:`rect_dims`) grown by ``grow_side`` [m] a side (one for all, or ``(n,)``), its id after
    ``prefix``."""
    side = np.broadcast_to(np.asarray(grow_side, float), (shapes.n,))
    return ShapeSet.from_shapes([Rect(float(c[0]), float(c[1]), float(d[0]), float(d[1]) + 2.0 * g,
                                      float(d[2]) + 2.0 * g, id=f"{prefix}{i}")
                                 for i, c, d, g in zip(shapes.ids, shapes.centre, dims, side)])


def rect_dims(shapes: ShapeSet) -> np.ndarray:
    """(yaw, length, width) ``(n, 3)`` of each obstacle: exact for rectangles, a bounding square otherwise."""
    out = np.zeros((shapes.n, 3))
    out[:, 1] = out[:, 2] = 2.0 * shapes.radius
    owner = shapes.part_owner
    if not len(owner):
        return out
    # the obstacles of one part with four distinct vertices (rounded to 1e-9 m), in arrays
    v = shapes.verts.round(9)
    same = np.all(v[:, :, None, :] == v[:, None, :, :], axis=-1)                   # (P, V, V)
    distinct = (~np.tril(same, -1).any(axis=2)).sum(axis=1)                        # (P,)
    one = np.bincount(owner, minlength=shapes.n)[owner] == 1
    for p in np.flatnonzero(one & (distinct == 4)):
        fl, rl, rr = shapes.verts[p, 0].tolist(), shapes.verts[p, 1].tolist(), shapes.verts[p, 2].tolist()
        out[owner[p]] = (math.atan2(fl[1] - rl[1], fl[0] - rl[0]), math.dist(fl, rl), math.dist(rl, rr))
    return out


def _min_into(out: np.ndarray, d: np.ndarray, owner: np.ndarray) -> None:
    """out[:, owner[j]] = min(out[:, owner[j]], d[:, j]) for every column j."""
    if d.shape[1] == 0:
        return
    if len(np.unique(owner)) == len(owner):
        out[:, owner] = np.minimum(out[:, owner], d)
        return
    order = np.argsort(owner, kind="stable")
    o = owner[order]
    starts = np.flatnonzero(np.r_[True, o[1:] != o[:-1]])
    red = np.minimum.reduceat(d[:, order], starts, axis=1)
    cols = o[starts]
    out[:, cols] = np.minimum(out[:, cols], red)


def _points_parts_distance(points: np.ndarray, verts: np.ndarray, area: np.ndarray) -> np.ndarray:
    """(Q, P): distance from each point to each convex part (0 inside one of positive area)."""
    out = np.empty((len(points), len(verts)))
    _points_parts_kernel(np.ascontiguousarray(points, np.float64), np.ascontiguousarray(verts, np.float64),
                         np.ascontiguousarray(area, np.float64), out)
    return out


@kernel
def _points_parts_kernel(points: np.ndarray, verts: np.ndarray, area: np.ndarray, out: np.ndarray) -> None:
    """:func:`_points_parts_distance` into ``out (Q, P)``: the smallest :func:`_seg_distance` over
    the part's edges; inside (every edge's cross product at least -1e-12) and of area over
    1e-12, 0."""
    V = verts.shape[1]
    for j in range(verts.shape[0]):
        for q in range(points.shape[0]):
            px, py = points[q, 0], points[q, 1]
            best = np.inf
            inside = area[j] > 1e-12
            for v in range(V):
                ax, ay = verts[j, v, 0], verts[j, v, 1]
                bx, by = verts[j, (v + 1) % V, 0], verts[j, (v + 1) % V, 1]
                best = min(best, _seg_distance(px, py, ax, ay, bx, by))
                if (bx - ax) * (py - ay) - (by - ay) * (px - ax) < -1e-12:
                    inside = False
            out[q, j] = 0.0 if inside else best


@kernel
def _closest_points(px: float, py: float, reach: float, centre: np.ndarray, radius: np.ndarray, verts: np.ndarray,
                    part_owner: np.ndarray, part_area: np.ndarray, disc_c: np.ndarray, disc_r: np.ndarray,
                    disc_owner: np.ndarray, best_p: np.ndarray, best_d: np.ndarray) -> None:
    """ShapeSet.closest_points: for each obstacle whose bounding circle comes within ``reach`` of
    ``(px, py)``, its closest point into ``best_p (n, 2)`` and distance into ``best_d (n,)``
    (``inf`` on entry). Parts first, then discs, each in order; a later one replaces an earlier
    only if strictly closer. Within a part, the first closest edge; a point inside a part of
    positive area (boundary included) is its own closest point."""
    n = centre.shape[0]
    near = np.empty(n, np.bool_)
    for o in range(n):
        near[o] = math.hypot(centre[o, 0] - px, centre[o, 1] - py) - radius[o] <= reach
    V = verts.shape[1]
    for i in range(verts.shape[0]):
        o = part_owner[i]
        if not near[o]:
            continue
        qx, qy, dq, inside = 0.0, 0.0, np.inf, part_area[i] > 1e-12
        for v in range(V):
            ax, ay = verts[i, v, 0], verts[i, v, 1]
            bx, by = verts[i, (v + 1) % V, 0], verts[i, (v + 1) % V, 1]
            abx, aby = bx - ax, by - ay
            t = min(max(((px - ax) * abx + (py - ay) * aby) / max(abx * abx + aby * aby, _EPS), 0.0), 1.0)
            cx, cy = ax + t * abx, ay + t * aby
            d = math.hypot(cx - px, cy - py)
            if d < dq:
                qx, qy, dq = cx, cy, d
            if abx * (py - ay) - aby * (px - ax) < -1e-12:
                inside = False
        if inside:
            qx, qy, dq = px, py, 0.0
        if dq < best_d[o]:
            best_d[o], best_p[o, 0], best_p[o, 1] = dq, qx, qy
    for i in range(disc_c.shape[0]):
        o = disc_owner[i]
        if not near[o]:
            continue
        vx, vy = px - disc_c[i, 0], py - disc_c[i, 1]
        r = math.hypot(vx, vy)
        if r > disc_r[i]:
            m = max(r, _EPS)
            qx, qy = disc_c[i, 0] + vx / m * disc_r[i], disc_c[i, 1] + vy / m * disc_r[i]
        else:
            qx, qy = px, py
        dd = max(r - disc_r[i], 0.0)
        if dd < best_d[o]:
            best_d[o], best_p[o, 0], best_p[o, 1] = dd, qx, qy


@kernel
def _seg_distance(px: float, py: float, ax: float, ay: float, bx: float, by: float) -> float:
    """Distance from point ``p`` to segment ``a``-``b`` (to ``p``'s projection on it, clamped to its ends)."""
    abx = bx - ax
    aby = by - ay
    apx = px - ax
    apy = py - ay
    denom = max(abx * abx + aby * aby, _EPS)
    u = min(max((apx * abx + apy * aby) / denom, 0.0), 1.0)
    dx = apx - u * abx
    dy = apy - u * aby
    return math.sqrt(dx * dx + dy * dy)


@kernel
def rect_corners_into(x: float, y: float, c: float, s: float, hl: float, hw: float, R: np.ndarray) -> None:
    """The corners of one rectangle (as :func:`rect_corners`) into ``R (4, 2)``; ``c``, ``s``: cos and
    sin of its yaw, ``hl``, ``hw``: half its length and width."""
    for i in range(4):
        lx = hl if i == 0 or i == 3 else -hl
        ly = hw if i < 2 else -hw
        R[i, 0] = x + c * lx - s * ly
        R[i, 1] = y + s * lx + c * ly


@kernel
def rect_part_distance(R: np.ndarray, c: float, s: float, P: np.ndarray, ok: np.ndarray, dx: float,
                       dy: float, distance: bool) -> float:
    """One rectangle ``R (4, 2)`` (corners counter-clockwise, yaw with cos ``c`` and sin ``s``) against
    one convex part ``P (V, 2)`` moved by ``(dx, dy)``; ``ok (V,)``: its edges of non-zero length.

    Separating axes (the rectangle's two, the part's edge normals; shapes that only touch do not
    overlap): 0 where they overlap; elsewhere, with ``distance``, the exact distance (the smallest
    vertex-edge distance both ways), without, 1.
    """
    V = P.shape[0]
    for a in range(2):   # the rectangle's own axes
        ax = c if a == 0 else -s
        ay = s if a == 0 else c
        rmin, rmax, pmin, pmax = _projections(R, P, dx, dy, ax, ay)
        if pmax <= rmin + 1e-12 or pmin >= rmax - 1e-12:
            return _separated(R, P, dx, dy, distance)
    for v in range(V):   # the part's edge normals
        if not ok[v]:
            continue
        w = v + 1 if v + 1 < V else 0
        nx = (P[w, 1] + dy) - (P[v, 1] + dy)
        ny = -((P[w, 0] + dx) - (P[v, 0] + dx))
        h = max(math.hypot(nx, ny), _EPS)
        nx, ny = nx / h, ny / h
        rmin, rmax, pmin, pmax = _projections(R, P, dx, dy, nx, ny)
        if rmax <= pmin + 1e-12 or rmin >= pmax - 1e-12:
            return _separated(R, P, dx, dy, distance)
    return 0.0


@kernel
def _projections(R: np.ndarray, P: np.ndarray, dx: float, dy: float, ax: float,
                 ay: float) -> tuple[float, float, float, float]:
    """The extents of rectangle ``R`` and part ``P`` moved by ``(dx, dy)`` on the axis ``(ax, ay)``:
    ``(rmin, rmax, pmin, pmax)``."""
    rmin, rmax = np.inf, -np.inf
    for i in range(4):
        r = R[i, 0] * ax + R[i, 1] * ay
        rmin, rmax = min(rmin, r), max(rmax, r)
    pmin, pmax = np.inf, -np.inf
    for v in range(P.shape[0]):
        p = (P[v, 0] + dx) * ax + (P[v, 1] + dy) * ay
        pmin, pmax = min(pmin, p), max(pmax, p)
    return rmin, rmax, pmin, pmax


@kernel
def _separated(R: np.ndarray, P: np.ndarray, dx: float, dy: float, distance: bool) -> float:
    """The distance of a rectangle and a part that do not overlap (1 without ``distance``)."""
    if not distance:
        return 1.0
    V = P.shape[0]
    d = np.inf
    for v in range(V):
        w = v + 1 if v + 1 < V else 0
        ax, ay = P[v, 0] + dx, P[v, 1] + dy
        bx, by = P[w, 0] + dx, P[w, 1] + dy
        for i in range(4):
            j = i + 1 if i < 3 else 0
            d = min(d, _seg_distance(R[i, 0], R[i, 1], ax, ay, bx, by))             # corner to part edge
            d = min(d, _seg_distance(ax, ay, R[i, 0], R[i, 1], R[j, 0], R[j, 1]))   # part vertex to side
    return d


@kernel
def _rect_parts(poses: np.ndarray, length: float, width: float, verts: np.ndarray, edge_ok: np.ndarray, shift: np.ndarray,
                t: np.ndarray, distance: bool, out: np.ndarray) -> None:
    """:func:`rect_part_distance` of every pose ``(K, 3)`` against every part, parts moved by
    ``t[k] * shift[p]``, into ``out (K, P)``."""
    R = np.empty((4, 2))
    hl, hw = 0.5 * length, 0.5 * width
    for k in range(poses.shape[0]):
        c, s = math.cos(poses[k, 2]), math.sin(poses[k, 2])
        rect_corners_into(poses[k, 0], poses[k, 1], c, s, hl, hw, R)
        for p in range(verts.shape[0]):
            out[k, p] = rect_part_distance(R, c, s, verts[p], edge_ok[p], t[k] * shift[p, 0],
                                           t[k] * shift[p, 1], distance)


@kernel
def _rect_parts_posed(poses: np.ndarray, length: float, width: float, verts_u: np.ndarray, edge_ok: np.ndarray,
                      iu: np.ndarray, distance: bool, out: np.ndarray) -> None:
    """:func:`rect_part_distance` of every pose ``(K, 3)`` against every part as it stands at the
    pose's time, ``verts_u[iu[k]] (P, V, 2)``, into ``out (K, P)``."""
    R = np.empty((4, 2))
    hl, hw = 0.5 * length, 0.5 * width
    for k in range(poses.shape[0]):
        c, s = math.cos(poses[k, 2]), math.sin(poses[k, 2])
        rect_corners_into(poses[k, 0], poses[k, 1], c, s, hl, hw, R)
        vk = verts_u[iu[k]]
        for p in range(vk.shape[0]):
            out[k, p] = rect_part_distance(R, c, s, vk[p], edge_ok[p], 0.0, 0.0, distance)


def _rect_discs_signed(poses: np.ndarray, length: float, width: float,
                       centres: np.ndarray, radii: np.ndarray) -> np.ndarray:
    """Signed distance (negative = overlap) from rectangles to discs, ``(K, D)``; ``centres (D, 2)``
    or, one set per pose, ``(K, D, 2)``."""
    c3 = np.ascontiguousarray(centres[None] if centres.ndim == 2 else centres, np.float64)
    out = np.empty((len(poses), c3.shape[1]))
    _rect_discs(np.ascontiguousarray(poses[:, :3], np.float64), 0.5 * length, 0.5 * width, c3,
                np.ascontiguousarray(radii, np.float64), out)
    return out


@kernel
def rect_disc_signed(x: float, y: float, c: float, s: float, hl: float, hw: float, cx: float, cy: float,
                     r: float) -> float:
    """Signed distance (negative = overlap) from one rectangle (centre, cos and sin of its yaw, half
    length and width) to one disc."""
    dx = cx - x
    dy = cy - y
    lx = abs(c * dx + s * dy) - hl
    ly = abs(-s * dx + c * dy) - hw
    outside = math.hypot(max(lx, 0.0), max(ly, 0.0))
    inside = min(max(lx, ly), 0.0)
    return outside + inside - r


@kernel
def _rect_discs(poses: np.ndarray, hl: float, hw: float, centres: np.ndarray, radii: np.ndarray, out: np.ndarray) -> None:
    """:func:`rect_disc_signed` of every pose ``(K, 3)`` against every disc (``centres (1 or K, D, 2)``), into ``out (K, D)``."""
    for k in range(poses.shape[0]):
        c, s = math.cos(poses[k, 2]), math.sin(poses[k, 2])
        ck = centres[k if centres.shape[0] > 1 else 0]
        for j in range(ck.shape[0]):
            out[k, j] = rect_disc_signed(poses[k, 0], poses[k, 1], c, s, hl, hw, ck[j, 0], ck[j, 1], radii[j])
