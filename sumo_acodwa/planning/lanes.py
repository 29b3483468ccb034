"""Lanes and their travel directions as a raster: the cost of driving against a lane or off the route.

A free-space planner on the drivable area sees a two-way road as one wide
strip: on real networks its routes used the oncoming lane (and even the
opposite carriageway), which meets SUMO traffic head on. :class:`LaneMap`
holds, per cell of a :class:`~sumo_acodwa.planning.grid.GridSpec`:

- ``direction``: the travel direction of the lane the cell centre lies on (ENU
  [rad]; NaN where no lane: junctions, off-road); a centre covered by several
  lanes takes the lane whose centreline is nearest;
- ``on_route``: the lane belongs to one of the ego's route edges.

:func:`lane_cost` turns that into an extra cost per metre of a motion with
heading ``h`` (added to the route grid's move costs and to the Hybrid A*'s arcs):
``wrong_way_cost`` where ``cos(h - d) < WRONG_WAY_COS`` (driving against the
lane: allowed, to pass an obstacle, but dear), plus ``off_route_cost`` on lane
cells that are not on the route's edges (so the route keeps to the ego's SUMO
route over an equally short parallel street). Junction cells cost nothing: a
turn through a junction has no single lane direction. A crossing move (heading
perpendicular to the lane) costs nothing, so changing lanes is free and only the
distance driven against a lane is paid.

Built from plain data (:meth:`LaneMap.from_lanes`), so the planning core needs
no SUMO; ``sim/scene.py`` reads the lanes from a SUMO network.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Iterable, Sequence

import numpy as np

from sumo_acodwa.errors import InputError
from sumo_acodwa.planning.grid import GridSpec

#: a motion counts as against the lane when cos(heading - lane direction) is below this [-]
#: (more than ~107 deg off the lane's direction; a lane change at 45 deg is not)
WRONG_WAY_COS = -0.3

Lane = tuple[Sequence[Sequence[float]] | np.ndarray, float, bool]   # (centreline (K, 2) [m], width [m], on the route)


def lane_cost(direction: np.ndarray, on_route: np.ndarray, heading: np.ndarray | float,
              wrong_way_cost: float, off_route_cost: float) -> np.ndarray:
    """Extra cost [per metre] of moving with ``heading`` [rad] over cells of lane ``direction`` (NaN: no lane).

    ``wrong_way_cost`` where ``cos(heading - direction) < WRONG_WAY_COS``, plus
    ``off_route_cost`` on lane cells not ``on_route``; 0 off the lanes. Broadcasts.
    """
    d = np.asarray(direction, float)
    lane = np.isfinite(d)
    with np.errstate(invalid="ignore"):
        wrong = lane & (np.cos(np.asarray(heading, float) - d) < WRONG_WAY_COS)
    return np.where(wrong, float(wrong_way_cost), 0.0) + np.where(lane & ~np.asarray(on_route, bool),
                                                                  float(off_route_cost), 0.0)


@dataclass(frozen=True, eq=False)
class LaneMap:
    """Per-cell lane direction ``(ny, nx)`` [rad, ENU; NaN: no lane] and route flag ``(ny, nx)`` bool."""

    spec: GridSpec
    direction: np.ndarray
    on_route: np.ndarray

    def __post_init__(self) -> None:
        d = np.asarray(self.direction, float)
        r = np.asarray(self.on_route, bool)
        if d.shape != self.spec.shape or r.shape != self.spec.shape:
            raise InputError(f"lane map arrays {d.shape} / {r.shape} do not match the grid {self.spec.shape}")
        object.__setattr__(self, "direction", d)
        object.__setattr__(self, "on_route", r & np.isfinite(d))

    # -- construction --------------------------------------------------------
    @staticmethod
    def from_lanes(lanes: Iterable[Lane], spec: GridSpec) -> "LaneMap":
        """Rasterise lanes ``[(centreline (K, 2), width_m, on_route), ...]`` at the cell centres of ``spec``.

        A centre is on a lane when it lies within half the width of one of the
        centreline's segments (a rectangle per segment, flat ends, as SUMO draws
        lanes) or of an inner joint (the round joint of a bend). It takes the
        direction of the nearest such segment (of any lane).
        """
        best = np.full(spec.shape, np.inf)
        direction = np.full(spec.shape, np.nan)
        on_route = np.zeros(spec.shape, bool)
        xs, ys = spec.centres()
        for lane in lanes:
            try:
                centreline, width, route = lane
                pts = np.asarray(centreline, float).reshape(-1, 2)
                hw = 0.5 * float(width)
            except (TypeError, ValueError):
                raise InputError("lanes: a list of (centreline points (K, 2), width_m, on_route)") from None
            if not (hw > 0 and np.isfinite(pts).all()):
                raise InputError(f"lane width must be > 0 and points finite, got width {2 * hw}")
            keep = np.r_[True, np.any(np.abs(np.diff(pts, axis=0)) > 1e-9, axis=1)] if len(pts) else np.zeros(0, bool)
            pts = pts[keep]
            for i in range(len(pts) - 1):
                a, b = pts[i], pts[i + 1]
                lo, hi = np.minimum(a, b) - hw, np.maximum(a, b) + hw
                rs, cs = spec.window(lo[0], lo[1], hi[0], hi[1])
                if rs.stop <= rs.start or cs.stop <= cs.start:
                    continue
                gx, gy = np.meshgrid(xs[cs], ys[rs])
                ab = b - a
                L = float(np.hypot(*ab))
                u = ab / L
                t = (gx - a[0]) * u[0] + (gy - a[1]) * u[1]
                tc = np.clip(t, 0.0, L)
                dist = np.hypot(gx - a[0] - tc * u[0], gy - a[1] - tc * u[1])
                inside = (t >= 0.0) & (t <= L) & (dist <= hw)
                # round joints: the disc at an inner vertex (a bend's outer corner)
                if i > 0:
                    inside |= np.hypot(gx - a[0], gy - a[1]) <= hw
                if i < len(pts) - 2:
                    inside |= np.hypot(gx - b[0], gy - b[1]) <= hw
                sub = best[rs, cs]
                win = inside & (dist < sub)
                if not win.any():
                    continue
                sub[win] = dist[win]
                direction[rs, cs][win] = math.atan2(ab[1], ab[0])
                on_route[rs, cs][win] = bool(route)
        return LaneMap(spec, direction, on_route)

    @staticmethod
    def covering(lanes: Iterable[Lane], bbox: tuple[float, float, float, float], cell_m: float) -> "LaneMap":
        """:meth:`from_lanes` over a grid of ``cell_m`` [m] covering ``bbox`` (xmin, ymin, xmax, ymax)."""
        if not cell_m > 0:
            raise InputError(f"lane map cell must be > 0 m, got {cell_m}")
        return LaneMap.from_lanes(lanes, GridSpec.covering(*bbox, cell_m))

    # -- queries -------------------------------------------------------------
    @property
    def lane(self) -> np.ndarray:
        """``(ny, nx)`` bool: the cell centre lies on a lane."""
        return np.isfinite(self.direction)

    def cells_at(self, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Lane direction and route flag at world points ``(..., 2)`` (the cell holding each; NaN/False outside)."""
        rc = self.spec.to_cell(np.asarray(xy, float))
        ok = self.spec.inside(rc)
        r = np.where(ok, rc[..., 0], 0)
        c = np.where(ok, rc[..., 1], 0)
        return np.where(ok, self.direction[r, c], np.nan), np.where(ok, self.on_route[r, c], False)

    def cost_at(self, xy: np.ndarray, heading: np.ndarray | float, wrong_way_cost: float,
                off_route_cost: float) -> np.ndarray:
        """:func:`lane_cost` [per metre] of moving with ``heading`` at world points ``(..., 2)``."""
        d, r = self.cells_at(xy)
        return lane_cost(d, r, heading, wrong_way_cost, off_route_cost)

    def wrong_way(self, xy: np.ndarray, heading: np.ndarray | float) -> np.ndarray:
        """Whether moving with ``heading`` at points ``(..., 2)`` is against the lane there (bool)."""
        return self.cost_at(xy, heading, 1.0, 0.0) > 0.5

    def resample(self, spec: GridSpec) -> "LaneMap":
        """The map at the cell centres of another grid (the cell of this one holding each centre)."""
        if spec == self.spec:
            return self
        xs, ys = spec.centres()
        gx, gy = np.meshgrid(xs, ys)
        d, r = self.cells_at(np.stack([gx, gy], -1))
        return LaneMap(spec, d, r)

    def flat(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(direction (N,), on_route (N,) uint8, grid (x0, y0, cell, nx, ny))`` for the numba kernels."""
        s = self.spec
        return (np.ascontiguousarray(self.direction.reshape(-1)),
                np.ascontiguousarray(self.on_route.reshape(-1).astype(np.uint8)),
                np.array([s.x0, s.y0, s.cell, s.nx, s.ny], float))


def wrong_way_length_m(lanes: LaneMap, poses: np.ndarray) -> float:
    """Length [m] of a path of poses ``(N, 3)`` (x, y, heading) driven against the lanes.

    Each step counts with the state at its start: the heading of the car (reverse
    motion included) against the lane at the step's start point.
    """
    p = np.asarray(poses, float).reshape(-1, 3)
    if len(p) < 2:
        return 0.0
    step = np.hypot(*np.diff(p[:, :2], axis=0).T)
    return float(np.sum(step[lanes.wrong_way(p[:-1, :2], p[:-1, 2])]))
