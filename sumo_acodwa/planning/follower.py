"""Route following: the ego's progress along the route, the look-ahead target, the speed caps.

A :class:`RouteFollower` holds the route being followed and the ego's arc-length progress on
it (never decreasing until a new route is adopted). Each control step it gives the local
planner its look-ahead point (:meth:`RouteFollower.target`) and the speed the route ahead
allows (:meth:`RouteFollower.speed_cap`: bends, narrow passages, the goal). It reads the
controller's map (route grid and fine clearance field) but owns none of it.
"""

from __future__ import annotations

import math

import numpy as np

from sumo_acodwa.config import Config, FollowerConfig, VehicleConfig
from sumo_acodwa.planning.clearance_field import ClearanceField
from sumo_acodwa.planning.route import Route
from sumo_acodwa.planning.route_grid import RouteGrid
from sumo_acodwa.planning.world import EgoState


class RouteFollower:
    """The route being followed and the ego's progress ``s`` [m] along it."""

    def __init__(self, cfg: FollowerConfig, creep_speed_mps: float, dist_threshold_m: float,
                 goal_tolerance_m: float) -> None:
        """``cfg``: the ``follower`` section; ``creep_speed_mps`` and ``dist_threshold_m``: the DWA's (a
        narrow passage is one the DWA passes at creep speed), ``goal_tolerance_m``: the planner's."""
        self.cfg = cfg
        self.creep_speed_mps = creep_speed_mps
        self.dist_threshold_m = dist_threshold_m
        self.goal_tolerance_m = goal_tolerance_m
        self.route: Route | None = None
        self._s = 0.0

    @property
    def s(self) -> float:
        """The ego's arc length along the route [m] (the furthest projection so far)."""
        return self._s

    def follow(self, route: Route) -> None:
        """Follow ``route`` from its start."""
        self.route, self._s = route, 0.0

    def project(self, xy: tuple[float, float], from_progress: bool = True) -> tuple[float, float]:
        """The arc length [m] and distance [m] of ``xy`` on the route, searched from the progress so
        far (``from_progress``) or along the whole route."""
        assert self.route is not None
        return self.route.project(xy, self._s if from_progress else None)

    def advance(self, s: float) -> None:
        """Record progress to ``s`` [m] (progress never goes back)."""
        self._s = max(self._s, s)

    # -- the look-ahead target -------------------------------------------------
    def target(self, ego: EgoState, grid: RouteGrid, field: ClearanceField) -> tuple[float, float]:
        """The look-ahead point: the route point ``max(lookahead_min, v * lookahead_time)`` ahead,
        pulled back along the route until the route grid shows a line of sight to it
        (so at a sharp turn the car aims at the corner, not across the obstacle)."""
        assert self.route is not None
        cfg = self.cfg
        la = max(cfg.lookahead_min_m, ego.v * cfg.lookahead_time_s)
        s_t = min(self._s + la, self.route.length_m)
        if not cfg.lookahead_visible:
            return self.route.point_at(s_t)
        here = _cell(grid, (ego.x, ego.y))
        step = max(grid.spec.cell, 0.5)
        while s_t > self._s + 2.0:
            p = self.route.point_at(s_t)
            cell = _cell(grid, p)
            if grid.line_of_sight(here, cell, ignore_start=True) or fine_sight((ego.x, ego.y), p, grid, field):
                return p
            s_t -= step
        return self.route.point_at(max(s_t, self._s + 2.0))

    # -- speed caps --------------------------------------------------------------
    def speed_cap(self, ego: EgoState, goal: tuple[float, float], veh: VehicleConfig, field: ClearanceField) -> float:
        """The speed [m/s] the route ahead allows (inf: no cap): the least of the corner, passage
        and goal-approach caps."""
        v_cap = min(self.corner_speed_cap(ego.v, veh), self.passage_speed_cap(ego.v, veh, field))
        return min(v_cap, self.goal_speed_cap(ego, goal))

    def corner_speed_cap(self, v: float, veh: VehicleConfig) -> float:
        """Speed [m/s] from which the car can still brake, at ``corner_decel_mps2``, to the
        speed each bend ahead allows: ``w_max * corner_turn_m / turn``, with ``turn`` the route's
        heading change within ``corner_turn_m`` after the bend's start (turning it at the
        yaw-rate limit within that distance). A sharp corner of the grid route is one vertex; a
        drivable route's bend of radius R is spread over many, and the cap is then w_max * R.

        Not in the paper: without it the car enters a sharp turn at 50 km/h, cannot
        follow it (turning radius v / w_max = 14 m) and ends up against the road edge,
        where a car that cannot reverse is stuck (measured on paper_3_fast).
        """
        cfg = self.cfg
        assert self.route is not None
        if cfg.corner_decel_mps2 <= 0 or len(self.route.waypoints) < 3:
            return math.inf
        wp, cum = self.route.waypoints, self.route.cum
        a, b = wp[1:-1] - wp[:-2], wp[2:] - wp[1:-1]
        turn = np.arctan2(a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0], np.sum(a * b, axis=1))   # signed
        s_v = cum[1:-1]
        reach = self._s + v * v / (2 * cfg.corner_decel_mps2) + 10.0
        ahead = np.flatnonzero((s_v > self._s - 1.0) & (s_v <= reach) & (np.abs(turn) >= 1e-3))
        if len(ahead) == 0:
            return math.inf
        # the net heading change over the window: a drivable route's small alternating steering
        # corrections cancel instead of adding up to a sharp corner
        ct = np.concatenate([[0.0], np.cumsum(turn)])
        end = np.searchsorted(s_v, s_v[ahead] + cfg.corner_turn_m, side="left")
        window_turn = np.maximum(np.abs(ct[end] - ct[ahead]), 1e-3)
        v_corner = veh.w_max_radps * cfg.corner_turn_m / window_turn
        if cfg.corner_lateral_accel_mps2 > 0:
            v_corner = np.minimum(v_corner, np.sqrt(cfg.corner_lateral_accel_mps2 * cfg.corner_turn_m / window_turn))
        d = np.maximum(0.0, s_v[ahead] - self._s)
        return float(np.min(np.sqrt(v_corner * v_corner + 2.0 * cfg.corner_decel_mps2 * d)))

    def passage_speed_cap(self, v: float, veh: VehicleConfig, field: ClearanceField) -> float:
        """Speed [m/s] from which the car can still brake, at ``passage_decel_mps2``, to
        ``creep_speed_mps`` where the route ahead runs with less than ``dist_threshold_m`` to spare
        either side (the fine field's clearance at the route point less half the car's width).

        Not in the paper: the DWA sees a narrow gap only within its rollouts and its stopping
        distance; at 50 km/h it found every arc into a 2.3 m gate inadmissible, braked on the
        arc it had and ended beside the gap (measured on generated corridor fields 2222, 2226).
        The trigger is the passage's width across the route, not the route point's clearance
        alone: where the route point has less than ``dist_threshold_m`` to spare, the free
        stretch of the route's normal through it (:func:`passage_width`) decides, so a route
        that merely passes close to one obstacle with room on its other side is not capped
        (capped on the point clearance alone, corridor_very_dense took about twice as long to its goal).
        """
        assert self.route is not None
        a, creep, thr = self.cfg.passage_decel_mps2, self.creep_speed_mps, self.dist_threshold_m
        if a <= 0 or v <= creep:
            return math.inf
        reach = v * v / (2 * a) + 5.0
        s = np.arange(max(self._s, 0.0), min(self._s + reach, self.route.length_m), 0.25)
        if len(s) == 0:
            return math.inf
        pts = self.route.points_at(s)
        side = field.lookup(pts) - 0.5 * veh.width_m
        narrow = side < thr
        if narrow.any():
            k = np.flatnonzero(narrow)
            width = passage_width(self.route, s[k], field, veh.width_m + 2.0 * thr)
            narrow[k] = 0.5 * (width - veh.width_m) < thr
        if not narrow.any():
            return math.inf
        d = s[narrow] - self._s
        return float(np.min(np.sqrt(creep ** 2 + 2.0 * a * d)))

    def goal_speed_cap(self, ego: EgoState, goal: tuple[float, float]) -> float:
        """The goal-approach cap [m/s]: ``sqrt(2 a d) + 1``, ``a`` = ``approach_decel_mps2`` and ``d``
        the distance to the goal tolerance's edge (inf when ``a`` is 0)."""
        a = self.cfg.approach_decel_mps2
        if a <= 0:
            return math.inf
        dg = max(0.0, math.hypot(goal[0] - ego.x, goal[1] - ego.y) - self.goal_tolerance_m)
        return math.sqrt(2.0 * a * dg) + 1.0


def route_follower(cfg: Config) -> RouteFollower:
    """A follower with ``cfg``'s sections."""
    return RouteFollower(cfg.follower, cfg.dwa.creep_speed_mps, cfg.dwa.dist_threshold_m, cfg.planner.goal_tolerance_m)


def passage_width(route: Route, s: np.ndarray, field: ClearanceField, enough_m: float,
                  step_m: float = 0.1) -> np.ndarray:
    """The free width [m] across the route at arc lengths ``s (K,)``: the stretch of the route's
    normal through each point on which the fine field's cells are free (a car centre there would
    not be inside an obstacle or off the road), sampled every ``step_m`` and searched up to
    ``enough_m`` either side (a wider passage reads as ``2 enough_m``); within a sample of the
    true width."""
    pts = route.points_at(s)
    ahead = route.points_at(np.minimum(s + 0.25, route.length_m))
    behind = route.points_at(np.maximum(s - 0.25, 0.0))
    t = ahead - behind
    t /= np.maximum(np.hypot(t[:, 0], t[:, 1]), 1e-9)[:, None]
    n = np.stack([-t[:, 1], t[:, 0]], axis=1)
    off = np.arange(step_m, enough_m + 1e-9, step_m)
    half_diag = 0.5 * math.sqrt(2.0) * field.spec.cell
    width = np.zeros(len(s))
    for sign in (1.0, -1.0):
        q = pts[:, None, :] + sign * off[None, :, None] * n[:, None, :]
        # the lookup is a lower bound (less the point's distance from its cell centre, up to half a
        # cell's diagonal): free where the cell itself is free of obstacles
        free = field.lookup(q.reshape(-1, 2)).reshape(len(s), len(off)) + half_diag > 0.0
        first_blocked = np.where(free.all(axis=1), len(off), np.argmin(free, axis=1))
        last_free = np.where(first_blocked > 0, off[np.maximum(first_blocked - 1, 0)] + 0.5 * step_m, 0.0)
        width += np.where(first_blocked == len(off), enough_m, last_free)
    return width


def _cell(grid: RouteGrid, xy: tuple[float, float]) -> tuple[int, int]:
    """The route cell (row, col) of a world point."""
    r, c = grid.spec.to_cell(np.asarray(xy, float))
    return int(r), int(c)


def fine_sight(a: tuple[float, float], b: tuple[float, float], grid: RouteGrid, field: ClearanceField) -> bool:
    """Line of sight on the fine clearance field (the car's half width + ``map.min_clearance_m``
    all along, less the lookup's half-diagonal bound): the coarse raster cannot see through a
    gap within about a cell of the minimum, and then held the target in front of it."""
    n = max(2, int(math.hypot(b[0] - a[0], b[1] - a[1]) / (0.5 * field.spec.cell)) + 1)
    u = np.linspace(0.0, 1.0, n)[1:]
    pts = np.stack([a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1])], axis=-1)
    need = grid.inflation_m - 0.75 * field.spec.cell
    return bool(np.all(field.lookup(pts) >= need))
