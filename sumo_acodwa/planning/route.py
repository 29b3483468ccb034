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

from sumo_acodwa.config import ACOConfig
from sumo_acodwa.errors import NoPathError
from sumo_acodwa.planning.aco import aco_route
from sumo_acodwa.planning.astar import astar
from sumo_acodwa.planning.grid import RouteGrid, path_length_cells, prune_line_of_sight, remove_loops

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
