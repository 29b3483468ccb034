"""Start and goal checked against the car's body, not its centre.

:func:`check_start` refuses (:class:`~sumo_acodwa.errors.GoalError`, exit code 2) a start pose whose
rectangle overlaps a static obstacle or leaves the drivable area. :func:`fit_goal` finds, for a goal
point, the nearest centre within the goal tolerance where the rectangle fits with the hard minimum
clearance, at the lane's heading there or any heading (every 10 degrees); the goal itself when it
fits there, a refusal when it fits nowhere.

The measure is exact: the obstacles' distance to the rectangle (``ShapeSet.rect_distance``) and the
distance of the rectangle's boundary points (0.1 m apart) to the drivable area's edge, negative
beyond it; no raster. :func:`fit_goal` reads the boundary points' distances (the costly part) only
where they decide: not for a pose an obstacle already rules out, nor for one whose centre lies
farther inside the area than half the rectangle's diagonal plus the clearance (every boundary
point is then inside by at least the clearance), nor beyond the first pose that fits, and at first
only every eighth of them and the corners (one of them too near the edge rules the pose out); the
pose it returns and its message are those of measuring every pose.
"""

from __future__ import annotations

import logging
import math
from dataclasses import replace

import numpy as np
import shapely

from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.errors import GoalError
from sumo_acodwa.geometry import ShapeSet
from sumo_acodwa.planning.footprint_clearance import footprint_points
from sumo_acodwa.planning.lanes import LaneMap
from sumo_acodwa.planning.world import Snapshot

log = logging.getLogger(__name__)

#: a start's body may stand this far beyond the area's edge [m] (the edge of a lane SUMO put the car on)
START_EDGE_SLACK_M = 0.02
#: the candidate centres of a goal lie on rings this far apart, and this far apart along each ring [m]
GOAL_STEP_M = 0.1
GOAL_HEADINGS = 36
#: :func:`fit_goal` measures the boundary points of this many poses at a time, in order, up to the first
#: that fits
GOAL_POSE_BLOCK = 64
#: :func:`fit_goal` first measures every this many-th boundary point (and the corners) of a pose: one of
#: them too near the edge rules the pose out, the others then measure all of them
SPARSE_EVERY = 8
#: a centre this much [m] beyond half the diagonal plus the clearance inside the area needs no boundary
#: points (far above the distances' rounding)
CERTAIN_M = 1e-9


def _local(area: DrivableArea, xy: tuple[float, float], reach: float) -> shapely.Geometry:
    x, y = xy
    return area.clip((x - reach, y - reach, x + reach, y + reach)).geom


def body_clearance(area: shapely.Geometry, static: ShapeSet, poses: np.ndarray, length_m: float,
                   width_m: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """For rectangles at ``poses (N, 3)``: ``(clearance, edge, obstacle)`` [m], each ``(N,)``: the
    rectangle's distance to the area's edge (negative: its farthest boundary point beyond the edge by
    that much), to the nearest static obstacle (0 on contact; inf without any), and the least of both.
    ``area``: a shapely geometry (the drivable area, or its part near the poses)."""
    poses = np.asarray(poses, float).reshape(-1, 3)
    edge = _edge_clearance(area, poses, length_m, width_m)
    obst = _obstacle_clearance(static, poses, length_m, width_m)
    return np.minimum(edge, obst), edge, obst


def _edge_clearance(area: shapely.Geometry, poses: np.ndarray, length_m: float, width_m: float,
                    every: int = 1) -> np.ndarray:
    """``(N,)``: :func:`body_clearance`'s ``edge`` of the rectangles at ``poses (N, 3)``; with ``every`` > 1
    the least of it over every ``every``-th of their boundary points and the corners only (never below
    the edge of all of them: each point's distance is the same either way)."""
    fp, _ = footprint_points(length_m, width_m, 0.1)
    if every > 1:
        fp = fp[_sparse_points(len(fp), length_m, every)]
    c, s = np.cos(poses[:, 2])[:, None], np.sin(poses[:, 2])[:, None]
    px = poses[:, 0, None] + c * fp[:, 0] - s * fp[:, 1]
    py = poses[:, 1, None] + s * fp[:, 0] + c * fp[:, 1]
    inside = shapely.contains_xy(area, px, py)
    d = shapely.distance(area.boundary, shapely.points(px, py))
    return np.asarray(np.where(inside, d, -d).min(axis=1), float)


def _sparse_points(n: int, length_m: float, every: int) -> np.ndarray:
    """Indices of every ``every``-th of :func:`footprint_points`' ``n`` points and of its four corners
    (the first and last of each long side, as it orders them)."""
    nl = max(1, int(math.ceil(length_m / 0.1)))
    return np.unique(np.concatenate([np.arange(0, n, every), [0, nl, nl + 1, 2 * nl + 1]]))


def _obstacle_clearance(static: ShapeSet, poses: np.ndarray, length_m: float, width_m: float) -> np.ndarray:
    """``(N,)``: :func:`body_clearance`'s ``obstacle`` of the rectangles at ``poses (N, 3)``."""
    if not static.n:
        return np.full(len(poses), np.inf)
    return np.asarray(static.rect_distance(poses, length_m, width_m).min(axis=1), float)


def _first_fit(local: shapely.Geometry, static: ShapeSet, P: np.ndarray, centre_edge: np.ndarray, length_m: float,
               width_m: float, clearance_m: float) -> int:
    """The first of the poses ``P (N, 3)`` whose rectangle keeps ``clearance_m`` (:func:`body_clearance`'s
    least clearance at least that), -1 for none. ``centre_edge (N,)``: each centre's distance to the
    area's edge (the centres inside the area). The boundary points are measured only for the poses the
    obstacles leave and whose centre is not deep enough inside to decide (module doc), a block of
    :data:`GOAL_POSE_BLOCK` at a time, in order."""
    obst_ok = _obstacle_clearance(static, P, length_m, width_m) >= clearance_m
    deep = centre_edge - 0.5 * math.hypot(length_m, width_m) >= clearance_m + CERTAIN_M
    sure = np.flatnonzero(obst_ok & deep)
    stop = int(sure[0]) if len(sure) else len(P)         # the first pose that fits without measuring
    todo = np.flatnonzero(obst_ok[:stop] & ~deep[:stop])
    for b in range(0, len(todo), GOAL_POSE_BLOCK):
        idx = todo[b:b + GOAL_POSE_BLOCK]
        # a pose one of whose sparse points is nearer the edge than the clearance (or beyond it) cannot fit
        idx = idx[_edge_clearance(local, P[idx], length_m, width_m, SPARSE_EVERY) >= clearance_m]
        if not len(idx):
            continue
        fits = np.flatnonzero(_edge_clearance(local, P[idx], length_m, width_m) >= clearance_m)
        if len(fits):
            return int(idx[fits[0]])
    return stop if stop < len(P) else -1


def check_start(area: DrivableArea, static: ShapeSet, pose: tuple[float, float, float], length_m: float,
                width_m: float) -> None:
    """Raise GoalError when the car's rectangle at the start ``pose`` (x, y, ENU yaw) overlaps a static
    obstacle or leaves the drivable area (by more than :data:`START_EDGE_SLACK_M`), saying which and
    where."""
    x, y, yaw = pose
    where = f"start ({x:.2f}, {y:.2f}, heading {math.degrees(yaw) % 360.0:.0f} deg ENU)"
    local = _local(area, (x, y), math.hypot(length_m, width_m) + 1.0)
    _, edge, _ = body_clearance(local, static, np.array([pose]), length_m, width_m)
    if static.n:
        d = static.rect_distance(np.array([pose], float), length_m, width_m)[0]
        hit = [str(static.ids[k]) for k in np.flatnonzero(d <= 0.0)]
        if hit:
            raise GoalError(f"{where}: the car's body ({length_m:.1f} x {width_m:.1f} m) overlaps obstacle "
                            f"{', '.join(hit[:3])}{' ...' if len(hit) > 3 else ''}")
    if edge[0] < -START_EDGE_SLACK_M:
        raise GoalError(f"{where}: the car's body ({length_m:.1f} x {width_m:.1f} m) stands up to "
                        f"{-edge[0]:.2f} m beyond the drivable area's edge")


def fit_goal(area: DrivableArea, static: ShapeSet, goal: tuple[float, float], length_m: float, width_m: float,
             tolerance_m: float, clearance_m: float,
             lanes: LaneMap | None = None) -> tuple[tuple[float, float], float, str]:
    """The goal the car can reach: ``((x, y), heading [rad], why)`` -- ``goal`` itself when the car's
    rectangle fits there (keeps ``clearance_m`` from the obstacles and the area's edge) at the lane's
    heading or any other, else the nearest centre within ``tolerance_m`` where it fits (``why`` says
    what did not fit at the goal; empty when the goal fits). Raises GoalError when it fits nowhere
    within the tolerance."""
    gx, gy = float(goal[0]), float(goal[1])
    hl = 0.5 * math.hypot(length_m, width_m)
    local = _local(area, (gx, gy), tolerance_m + hl + clearance_m + 1.0)
    base = np.arange(GOAL_HEADINGS) * (2.0 * math.pi / GOAL_HEADINGS)
    first = None

    def headings(x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """(K, H) headings to try at each centre: the lane's (if any) first, then every 10 degrees."""
        h = np.broadcast_to(base, (len(x), len(base)))
        if lanes is None:
            return h
        d, _ = lanes.cells_at(np.stack([x, y], -1))
        lane = np.where(np.isfinite(d), d, base[0])
        return np.concatenate([lane[:, None], h], axis=1)

    for r in np.arange(0.0, tolerance_m + 1e-9, GOAL_STEP_M):
        n = 1 if r == 0.0 else max(6, int(math.ceil(2.0 * math.pi * r / GOAL_STEP_M)))
        a = np.arange(n) * (2.0 * math.pi / n)
        x, y = gx + r * np.cos(a), gy + r * np.sin(a)
        # a centre nearer than half the width plus the clearance to the edge or an obstacle cannot fit
        keep = shapely.contains_xy(local, x, y)
        d_edge = shapely.distance(local.boundary, shapely.points(x, y))
        keep &= d_edge >= 0.5 * width_m + clearance_m
        if static.n:
            keep &= static.distance_to_points(np.stack([x, y], -1)).min(axis=1) >= 0.5 * width_m + clearance_m
        if not keep.any():
            if first is None:
                first = "its centre is closer than half the car's width to the road edge or an obstacle"
            continue
        x, y, d_edge = x[keep], y[keep], d_edge[keep]
        H = headings(x, y)
        P = np.stack([np.repeat(x, H.shape[1]), np.repeat(y, H.shape[1]), H.reshape(-1)], -1)
        k = _first_fit(local, static, P, np.repeat(d_edge, H.shape[1]), length_m, width_m, clearance_m)
        if k >= 0:
            if r == 0.0:
                return (gx, gy), float(P[k, 2]), ""
            return (float(P[k, 0]), float(P[k, 1])), float(P[k, 2]), first or ""
        if first is None:   # what did not fit at the first centres tried: every pose measured
            cl, edge, obst = body_clearance(local, static, P, length_m, width_m)
            k = int(np.argmax(cl))
            first = (f"at best the body keeps {cl[k]:.2f} m from the "
                     + ("road edge" if edge[k] <= obst[k] else "nearest obstacle"))
    raise GoalError(f"goal ({gx:.2f}, {gy:.2f}): the car's body ({length_m:.1f} x {width_m:.1f} m) fits nowhere "
                    f"within the goal tolerance {tolerance_m:.1f} m keeping map.min_clearance_m = {clearance_m:.2f} m"
                    + (f" ({first} at the goal)" if first else ""))


def fit_endpoints(snap: Snapshot, goal_tolerance_m: float, min_clearance_m: float) -> Snapshot:
    """The run's endpoints checked before the first plan: GoalError for a goal off the drivable area or
    inside an obstacle, or a start where the car's body overlaps an obstacle or leaves the road
    (:func:`check_start`); a goal where the body does not fit moves to the nearest spot within the goal
    tolerance where it fits with the hard minimum clearance, said in one line (:func:`fit_goal`). The
    snapshot with that goal."""
    gx, gy = snap.goal
    if not bool(snap.area.contains(np.array([[gx, gy]]))[0]):
        raise GoalError(f"goal ({gx:.2f}, {gy:.2f}) is off the drivable area")
    if snap.static.n:
        d = snap.static.distance_to_points(np.array([[gx, gy]]))[0]
        k = int(np.argmin(d))
        if d[k] <= 0.0:
            raise GoalError(f"goal ({gx:.2f}, {gy:.2f}) is inside obstacle {snap.static.ids[k]}")
    ego = snap.ego
    check_start(snap.area, snap.static, (ego.x, ego.y, ego.yaw), ego.length, ego.width)
    goal, _, why = fit_goal(snap.area, snap.static, snap.goal, ego.length, ego.width, goal_tolerance_m,
                            min_clearance_m, snap.lanes)
    if not why:
        return snap
    log.warning("goal (%.2f, %.2f): the car's body does not fit there (%s); driving to (%.2f, %.2f), "
                "%.2f m from it, the nearest spot within the goal tolerance where it fits", *snap.goal,
                why, *goal, math.dist(goal, snap.goal))
    return replace(snap, goal=goal)
