"""Global route: grid planning (ACO or A*), waypoints, and look-ahead targets.

:func:`plan_route` snaps start and goal to free cells of the route grid, runs
the selected planner, shortcuts the cell path (loop removal), prunes it into
line-of-sight waypoints, and returns a :class:`Route` whose polyline the local
planner follows through a look-ahead point.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field

import numpy as np

from sumo_acodwa.config import ACOConfig, HybridConfig, VehicleConfig
from sumo_acodwa.errors import NoPathError
from sumo_acodwa.geometry import ShapeSet
from sumo_acodwa.planning.aco import aco_route
from sumo_acodwa.planning.astar import astar
from sumo_acodwa.planning.grid import ClearanceField, RouteGrid, path_length_cells, prune_line_of_sight, remove_loops
from sumo_acodwa.planning.hybrid_astar import hybrid_astar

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
        s = min(max(s, 0.0), self.length_m)
        k = int(np.clip(np.searchsorted(self.cum, s, side="right") - 1, 0, len(self.cum) - 2))
        if len(self.cum) < 2:
            return float(self.waypoints[0, 0]), float(self.waypoints[0, 1])
        seg = self.cum[k + 1] - self.cum[k]
        u = 0.0 if seg <= 0 else (s - self.cum[k]) / seg
        p = self.waypoints[k] + u * (self.waypoints[k + 1] - self.waypoints[k])
        return float(p[0]), float(p[1])


def snap_free(grid: RouteGrid, xy: tuple[float, float], radius_m: float, what: str,
              start: tuple[float, float], goal: tuple[float, float]) -> tuple[int, int]:
    """The free route cell nearest to a world point, within ``radius_m``."""
    rc = tuple(int(v) for v in grid.spec.to_cell(np.asarray(xy, float)))
    r = grid.nearest_free(rc, max(1, int(math.ceil(radius_m / grid.spec.cell))))
    if r is None:
        raise NoPathError(start, goal, f"no free cell within {radius_m:.1f} m of the {what}")
    return r


def plan_route(grid: RouteGrid, start_xy: tuple[float, float], goal_xy: tuple[float, float],
               planner: str, aco_cfg: ACOConfig, rng: np.random.Generator, snap_radius_m: float = 5.0) -> Route:
    """Plan on the grid from the start position to the goal; raise NoPathError if none exists."""
    s = snap_free(grid, start_xy, snap_radius_m, "start", start_xy, goal_xy)
    g = snap_free(grid, goal_xy, snap_radius_m, "goal", start_xy, goal_xy)
    best_it, curve = 0, np.zeros(0)
    try:
        if planner == "astar":
            cells, _ = astar(grid, s, g)
        elif planner == "aco":
            res = aco_route(grid, s, g, aco_cfg, rng)
            cells, best_it = res.path, res.best_iteration
            curve = res.best_per_iteration * grid.spec.cell
        else:
            raise ValueError(f"unknown global planner {planner!r}")
    except NoPathError as exc:
        raise NoPathError(start_xy, goal_xy, str(exc).split(": ", 1)[-1]) from None
    cells = remove_loops(cells, grid)
    pruned = prune_line_of_sight(cells, grid)
    mid = grid.spec.to_world(pruned)
    pts = np.vstack([np.asarray(start_xy, float)[None], mid[1:-1] if len(mid) > 2 else np.zeros((0, 2)),
                     np.asarray(goal_xy, float)[None]])
    length = path_length_cells(cells) * grid.spec.cell
    log.info("%s route: %d cells, %.1f m, %d waypoints", planner, len(cells), length, len(pts))
    return Route(pts, cells, length, planner, best_it, curve)


def drivable_route(route: Route | None, field: ClearanceField, static: ShapeSet, start_pose: tuple[float, float, float],
                   goal_xy: tuple[float, float], length_m: float, width_m: float, veh: VehicleConfig,
                   hcfg: HybridConfig, margin_m: float, corridor_m: float, goal_tolerance_m: float,
                   reverse: bool = False, spacing_m: float = 0.5) -> Route:
    """A route the car can follow: Hybrid A* for the ego's rectangle from its pose *and heading*.

    With a grid ``route`` (ACO or A*) the search stays within ``corridor_m`` of it and is guided
    by it, so the colony still chooses the gaps and the refinement only makes the way through
    them drivable (turning radius, footprint, ``margin_m``); without one it is the Hybrid A*
    global planner. The result ends within half the goal tolerance; its waypoints are the
    path's centres about ``spacing_m`` apart, then the goal. Raises NoPathError.
    """
    corridor = guide = None
    if route is not None:
        guide = route.waypoints
        corridor = (route.waypoints, corridor_m)
    path = hybrid_astar(field, start_pose, goal_xy, length_m, width_m, veh, hcfg, obstacles=static,
                        margin_m=margin_m, reverse=reverse, goal_tolerance_m=0.5 * goal_tolerance_m,
                        corridor=corridor, guide=guide)
    p = path.poses
    step = np.hypot(*np.diff(p[:, :2], axis=0).T) if len(p) > 1 else np.zeros(0)
    s = np.concatenate([[0.0], np.cumsum(step)])
    keep = np.unique(np.concatenate([np.searchsorted(s, np.arange(0.0, s[-1], spacing_m)), [len(p) - 1]]))
    # keep the cusps (direction changes) exactly
    cusp = np.flatnonzero(np.diff(path.direction) != 0)
    keep = np.unique(np.concatenate([keep, cusp, cusp + 1]))
    pts = p[keep, :2]
    if math.hypot(pts[-1, 0] - goal_xy[0], pts[-1, 1] - goal_xy[1]) > 1e-6:
        pts = np.vstack([pts, np.asarray(goal_xy, float)[None]])
    if route is None:
        return Route(pts, np.zeros((0, 2), int), path.length_m, "hybrid-astar", poses=p)
    return Route(pts, route.cells, route.grid_length_m, f"{route.planner}+hybrid", route.best_iteration,
                 route.curve, poses=p)
