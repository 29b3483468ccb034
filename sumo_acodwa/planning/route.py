"""Global route: the route on the grid, its waypoints, the drivable route, and look-ahead targets.

:func:`plan_route` snaps start and goal to free cells of the route grid, runs a grid search
(the colony or A*: planning/planners.py), shortcuts the cell path (loop removal), prunes it
into line-of-sight waypoints, and returns a :class:`Route` whose polyline the local
controller follows through a look-ahead point; :func:`drivable_route` refines it with the
Hybrid A* for the car's rectangle and turning radius.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from sumo_acodwa.config import HybridConfig, VehicleConfig
from sumo_acodwa.errors import NoPathError
from sumo_acodwa.geometry import ShapeSet
from sumo_acodwa.planning.aco import Pheromone
from sumo_acodwa.planning.clearance_field import ClearanceField
from sumo_acodwa.planning.hybrid_astar import hybrid_astar
from sumo_acodwa.planning.lanes import LaneMap
from sumo_acodwa.planning.paths import path_length_cells, prune_line_of_sight, remove_loops
from sumo_acodwa.planning.route_grid import MOVES, RouteGrid

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Route:
    """A route in world coordinates [m]."""

    waypoints: np.ndarray            # (W, 2) from the start position to the goal
    cells: np.ndarray                # (N, 2) grid path (row, col)
    grid_length_m: float             # length of the grid path [m]
    planner: str
    best_iteration: int = 0          # ACO: iteration of the best path (0 for A*)
    curve: np.ndarray = field(default_factory=lambda: np.zeros(0))  # ACO best length per iteration [m]
    poses: np.ndarray | None = None  # (P, 3) the drivable path (x, y, yaw) when refined by Hybrid A*
    directions: np.ndarray | None = None  # (P,) +1 / -1: forward or reverse motion into each pose
    tau: Pheromone | None = None     # ACO: the colony's final pheromone, for a warm-started replan
    cum: np.ndarray = field(init=False)

    def __post_init__(self) -> None:
        seg = np.hypot(*np.diff(self.waypoints, axis=0).T) if len(self.waypoints) > 1 else np.zeros(0)
        object.__setattr__(self, "cum", np.concatenate([[0.0], np.cumsum(seg)]))

    @property
    def length_m(self) -> float:
        """Length of the waypoint polyline [m]."""
        return float(self.cum[-1])

    def project(self, xy: tuple[float, float], s_hint: float | None = None, window_m: float = 30.0) -> tuple[float, float]:
        """Arc length of the nearest route point and the distance to it [m].

        With ``s_hint``, only the part within ``window_m`` around it is searched,
        so progress cannot jump to a far part of a route that passes close by.
        """
        a, b = self.waypoints[:-1], self.waypoints[1:]
        if len(a) == 0:
            return 0.0, float(np.hypot(xy[0] - self.waypoints[0, 0], xy[1] - self.waypoints[0, 1]))
        ab = b - a
        L2 = np.maximum(np.sum(ab * ab, axis=1), 1e-12)
        p = np.asarray(xy, float)
        t = np.clip(np.sum((p - a) * ab, axis=1) / L2, 0.0, 1.0)
        q = a + t[:, None] * ab
        d = np.hypot(q[:, 0] - p[0], q[:, 1] - p[1])
        s = self.cum[:-1] + t * np.sqrt(L2)
        if s_hint is not None:
            far = (s < s_hint - window_m) | (s > s_hint + window_m)
            if not far.all():
                d = np.where(far, np.inf, d)
        k = int(np.argmin(d))
        return float(s[k]), float(d[k])

    def polyline(self, s0: float, s1: float) -> np.ndarray:
        """The route between arc lengths ``s0`` and ``s1`` as points ``(R, 2)``."""
        inner = self.waypoints[(self.cum > s0) & (self.cum < s1)]
        return np.vstack([np.array(self.point_at(s0))[None], inner, np.array(self.point_at(s1))[None]])

    def point_at(self, s: float) -> tuple[float, float]:
        """The route point at arc length ``s`` (clipped to the ends)."""
        p = self.points_at(np.array([s], float))[0]
        return float(p[0]), float(p[1])

    def points_at(self, s: np.ndarray) -> np.ndarray:
        """The route points ``(N, 2)`` at arc lengths ``s`` (clipped to the ends)."""
        s = np.clip(np.asarray(s, float), 0.0, self.length_m)
        if len(self.cum) < 2:
            return np.repeat(self.waypoints[:1].astype(float), len(s), axis=0)
        k = np.clip(np.searchsorted(self.cum, s, side="right") - 1, 0, len(self.cum) - 2)
        seg = self.cum[k + 1] - self.cum[k]
        u = np.where(seg > 0, (s - self.cum[k]) / np.where(seg > 0, seg, 1.0), 0.0)
        return self.waypoints[k] + u[:, None] * (self.waypoints[k + 1] - self.waypoints[k])


def snap_free(grid: RouteGrid, xy: tuple[float, float], radius_m: float, what: str,
              start: tuple[float, float], goal: tuple[float, float]) -> tuple[int, int]:
    """The free route cell nearest to a world point, within ``radius_m``."""
    i, j = (int(v) for v in grid.spec.to_cell(np.asarray(xy, float)))
    rc = (i, j)
    r = grid.nearest_free(rc, max(1, int(math.ceil(radius_m / grid.spec.cell))))
    if r is None:
        raise NoPathError(start, goal, f"no free cell within {radius_m:.1f} m of the {what}")
    return r


@dataclass(frozen=True)
class CellPath:
    """A grid search's answer: the cell path ``(N, 2)`` from start to goal, and for the colony the
    iteration that found it, the best length per iteration [m] and the pheromone it ended with;
    ``move_costs``: the grid's :meth:`~RouteGrid.move_costs` if the search computed them (:func:`plan_route`
    reads them for the loop removal instead of computing them again; not kept beyond it)."""

    cells: np.ndarray
    best_iteration: int = 0
    best_per_iteration_m: np.ndarray = field(default_factory=lambda: np.zeros(0))
    tau: Pheromone | None = None
    move_costs: np.ndarray | None = None


class GridSearch(Protocol):
    """A search on the route grid between two free cells (planning/planners.py holds the colony's and
    A*'s); ``warm``: the state the search left with its last path (None: cold), which it may ignore."""

    name: str

    def cells(self, grid: RouteGrid, s: tuple[int, int], g: tuple[int, int], rng: np.random.Generator,
              warm: Pheromone | None) -> CellPath: ...


def plan_route(grid: RouteGrid, start_xy: tuple[float, float], goal_xy: tuple[float, float], search: GridSearch,
               rng: np.random.Generator, snap_radius_m: float = 5.0, warm: Pheromone | None = None) -> Route:
    """Plan on the grid from the start position to the goal with ``search``; raise NoPathError if none
    exists. The cell path is cut of loops and pruned into line-of-sight waypoints."""
    s = snap_free(grid, start_xy, snap_radius_m, "start", start_xy, goal_xy)
    g = snap_free(grid, goal_xy, snap_radius_m, "goal", start_xy, goal_xy)
    try:
        found = search.cells(grid, s, g, rng, warm)
    except NoPathError as exc:
        raise NoPathError(start_xy, goal_xy, str(exc).split(": ", 1)[-1]) from None
    cells = remove_loops(found.cells, grid, found.move_costs)
    pruned = prune_line_of_sight(cells, grid)
    mid = grid.spec.to_world(pruned)
    pts = np.vstack([np.asarray(start_xy, float)[None], mid[1:-1] if len(mid) > 2 else np.zeros((0, 2)),
                     np.asarray(goal_xy, float)[None]])
    length = path_length_cells(cells) * grid.spec.cell
    log.info("%s route: %d cells, %.1f m, %d waypoints", search.name, len(cells), length, len(pts))
    return Route(pts, cells, length, search.name, found.best_iteration, found.best_per_iteration_m, tau=found.tau)


def drivable_route(route: Route | None, field: ClearanceField, static: ShapeSet, start_pose: tuple[float, float, float],
                   goal_xy: tuple[float, float], length_m: float, width_m: float, veh: VehicleConfig,
                   hcfg: HybridConfig, margin_m: float, corridor_m: float, goal_tolerance_m: float,
                   reverse: bool = False, spacing_m: float = 0.5, lanes: LaneMap | None = None,
                   wrong_way_cost: float = 0.0, off_route_cost: float = 0.0, lane_body_cost: float = 0.0,
                   guide: np.ndarray | None = None) -> Route:
    """A route the car can follow: Hybrid A* for the ego's rectangle from its pose *and heading*.

    With a grid ``route`` (ACO or A*) the search stays within ``corridor_m`` of it (unbounded
    for ``inf``) and is guided by it, so the colony still chooses the gaps and the refinement
    only makes the way through them drivable (turning radius, footprint, ``margin_m``); without
    one it is the Hybrid A* global planner, whose heuristic ``guide`` (a polyline ``(K, 2)``, e.g. the
    grid A* route) joins without bounding the search. The result ends within half the goal tolerance; its
    waypoints are the path's centres about ``spacing_m`` apart, then the goal. ``lanes``,
    ``wrong_way_cost``, ``off_route_cost``, ``lane_body_cost``: the lane term of the arcs (:func:`hybrid_astar`).
    Raises NoPathError (SearchLimitError at the search's limit).
    """
    guide = guide if route is None else route.waypoints
    corridor = None if route is None or not math.isfinite(corridor_m) else (route.waypoints, corridor_m)
    path = hybrid_astar(field, start_pose, goal_xy, length_m, width_m, veh, hcfg, obstacles=static,
                        margin_m=margin_m, reverse=reverse, goal_tolerance_m=0.5 * goal_tolerance_m,
                        corridor=corridor, guide=guide, lanes=lanes, wrong_way_cost=wrong_way_cost,
                        off_route_cost=off_route_cost, lane_body_cost=lane_body_cost)
    p = path.poses
    pts = _waypoints(p, path.direction, goal_xy, spacing_m)
    if route is None:
        return Route(pts, np.zeros((0, 2), int), path.length_m, "hybrid-astar", poses=p, directions=path.direction)
    # a grid route's cells and lengths stay: the colony's result is what the run reports
    return Route(pts, route.cells, route.grid_length_m, f"{route.planner}+hybrid", route.best_iteration,
                 route.curve, poses=p, directions=path.direction)


def reverse_lead(route: Route) -> tuple[np.ndarray, Route | None]:
    """Split a drivable route that starts in reverse: the reverse poses ``(R, 3)`` (start included)
    and the rest of the route from the cusp on (None when the route never turns forward)."""
    if route.poses is None or route.directions is None or len(route.poses) < 2 or route.directions[1] > 0:
        return np.zeros((0, 3)), route
    fwd = np.flatnonzero(route.directions[1:] > 0)
    cusp = int(fwd[0]) if len(fwd) else len(route.poses) - 1   # index of the last reverse pose
    back = route.poses[:cusp + 1]
    if not len(fwd):
        return back, None
    rest = route.poses[cusp:]
    d = route.directions[cusp:].copy()
    d[0] = 1
    # the forward rest as waypoints, ending at the goal as the route did
    pts = _waypoints(rest, d, tuple(route.waypoints[-1]), 0.5)
    return back, Route(pts, route.cells, route.grid_length_m, route.planner, route.best_iteration, route.curve,
                       poses=rest, directions=d)


def arc_lengths(poses: np.ndarray) -> np.ndarray:
    """Cumulative distance [m] along the centres of poses ``(P, >= 2)``, starting at 0."""
    step = np.hypot(*np.diff(poses[:, :2], axis=0).T) if len(poses) > 1 else np.zeros(0)
    return np.concatenate([[0.0], np.cumsum(step)])


def _waypoints(poses: np.ndarray, directions: np.ndarray, goal_xy: tuple[float, float], spacing_m: float) -> np.ndarray:
    """A path's centres about ``spacing_m`` apart, its cusps (direction changes) kept exactly, then the goal."""
    s = arc_lengths(poses)
    keep = np.unique(np.concatenate([np.searchsorted(s, np.arange(0.0, s[-1], spacing_m)), [len(poses) - 1]]))
    cusp = np.flatnonzero(np.diff(directions) != 0)
    keep = np.unique(np.concatenate([keep, cusp, cusp + 1]))
    pts = poses[keep, :2]
    if math.hypot(pts[-1, 0] - goal_xy[0], pts[-1, 1] - goal_xy[1]) > 1e-6:
        pts = np.vstack([pts, np.asarray(goal_xy, float)[None]])
    return pts


def narrowest_gap(grid: RouteGrid, start_xy: tuple[float, float], goal_xy: tuple[float, float],
                  radius_m: float = 5.0, fine: ClearanceField | None = None,
                  fine_window_m: float = 2.5) -> tuple[tuple[float, float], float] | None:
    """Where the best way from start to goal is narrowest: ``((x, y), clearance of the centre [m])``.

    The widest path's bottleneck (max over paths of the min clearance along them), found by
    bisection on the clearance: the largest ``c`` for which the cells with clearance >= c join
    start and goal (8-connected labelling). None when start and goal are not even joined
    through cells of any positive clearance. With ``fine`` (the controller's fine clearance
    field) the bottleneck is found again on it, between the coarse way's points
    ``fine_window_m`` before and after the coarse gap: a coarse cell's centre may miss a gap's
    middle by most of a cell, and the fine field's clearance is the one a car would have.
    """
    cl = grid.clearances()
    clear = np.where(np.isfinite(cl), cl, 1e9)
    s = grid.spec.to_cell(np.asarray(start_xy, float))
    g = grid.spec.to_cell(np.asarray(goal_xy, float))
    if not (grid.spec.inside(s) and grid.spec.inside(g)):
        return None
    r = max(1, int(math.ceil(radius_m / grid.spec.cell)))
    found = _widest(clear, tuple(s), tuple(g), r)
    if found is None:
        return None
    (k_cell, c, path) = found
    x, y = grid.spec.to_world(path[k_cell])
    if fine is None:
        return (float(x), float(y)), c
    n = max(1, int(math.ceil(fine_window_m / grid.spec.cell)))
    pa = grid.spec.to_world(path[max(0, k_cell - n)])
    pb = grid.spec.to_world(path[min(len(path) - 1, k_cell + n)])
    lo = np.minimum(pa, pb) - 1.0
    hi = np.maximum(pa, pb) + 1.0
    rs, cs = fine.spec.window(float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1]))
    sub = fine.window(rs, cs)
    off = np.array([rs.start, cs.start])
    fa = fine.spec.to_cell(pa) - off
    fb = fine.spec.to_cell(pb) - off
    rf = max(1, int(math.ceil(0.5 * grid.spec.cell / fine.spec.cell)))
    local = _widest(np.asarray(sub, float), tuple(fa), tuple(fb), rf)
    if local is None:
        return (float(x), float(y)), c
    k, cf, lpath = local
    fx, fy = fine.spec.to_world(lpath[k] + off)
    return (float(fx), float(fy)), cf


def _widest(clear: np.ndarray, s: tuple[int, int], g: tuple[int, int],
            r: int) -> tuple[int, float, np.ndarray] | None:
    """The widest way's bottleneck on a clearance raster between cells near ``s`` and ``g``
    (within ``r``): ``(index of the gap on the way, its clearance, the way's cells)``, None when
    no positive clearance joins them. The gap is where the way leaves, for the last time, the
    start's side of the cells wider than the bottleneck."""
    from scipy import ndimage
    eight = np.ones((3, 3), bool)
    ny, nx = clear.shape

    def near(c: tuple[int, int]) -> tuple[slice, slice]:
        return slice(max(0, c[0] - r), min(ny, c[0] + r + 1)), slice(max(0, c[1] - r), min(nx, c[1] + r + 1))

    def joined(c: float) -> bool:
        lab, _ = ndimage.label(clear >= c, structure=eight)
        ws, wg = lab[near(s)], lab[near(g)]
        return len(np.intersect1d(ws[ws > 0], wg[wg > 0])) > 0

    levels = np.unique(clear[(clear > 0) & (clear < 1e9)])
    if len(levels) == 0 or not joined(float(levels[0])):
        return None
    lo, hi = 0, len(levels) - 1          # joined(levels[lo]) holds
    while lo < hi:
        mid = (lo + hi + 1) // 2
        if joined(float(levels[mid])):
            lo = mid
        else:
            hi = mid - 1
    c = float(levels[lo])
    path = _bfs_path(clear >= c, s, g, r)
    if path is None:
        return None
    wider, _ = ndimage.label(clear > c, structure=eight)
    own = wider[path[:, 0], path[:, 1]]
    side = own[0]
    k = 0 if side == 0 else int(np.flatnonzero(own == side).max()) + 1
    k = min(k, len(path) - 1)
    return k, float(clear[path[k, 0], path[k, 1]]), path


def _bfs_path(mask: np.ndarray, s: tuple[int, int], g: tuple[int, int], r: int) -> np.ndarray | None:
    """A shortest 8-connected cell path within ``mask`` from a cell within ``r`` of ``s`` to one
    within ``r`` of ``g`` (nearest ones first), or None."""
    from collections import deque
    ny, nx = mask.shape

    def near(c: tuple[int, int]) -> list[tuple[int, int]]:
        out = [(i, j) for i in range(max(0, c[0] - r), min(ny, c[0] + r + 1))
               for j in range(max(0, c[1] - r), min(nx, c[1] + r + 1)) if mask[i, j]]
        return sorted(out, key=lambda q: (q[0] - c[0]) ** 2 + (q[1] - c[1]) ** 2)

    starts, goals = near(s), set(near(g))
    if not starts or not goals:
        return None
    parent: dict[tuple[int, int], tuple[int, int] | None] = {starts[0]: None}
    queue = deque([starts[0]])
    while queue:
        cur = queue.popleft()
        if cur in goals:
            out = [cur]
            while (prev := parent[out[-1]]) is not None:
                out.append(prev)
            return np.asarray(out[::-1], int)
        for dr, dc in MOVES:
            q = (cur[0] + int(dr), cur[1] + int(dc))
            if 0 <= q[0] < ny and 0 <= q[1] < nx and mask[q] and q not in parent:
                parent[q] = cur
                queue.append(q)
    return None
