"""Plain data objects the planner consumes and produces (no SUMO types).

A :class:`Snapshot` is what the scene (SUMO adapter, or the kinematic loop)
hands the controller every control period; a :class:`Command` is what comes
back. Poses are geometric centres with ENU yaw [rad]; speeds in m/s and rad/s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.geometry import ShapeSet
from sumo_acodwa.planning.lanes import LaneMap


@dataclass(frozen=True)
class EgoState:
    """The ego: centre pose, speed [m/s], yaw rate [rad/s], acceleration [m/s^2], footprint [m]."""

    x: float
    y: float
    yaw: float
    v: float = 0.0
    w: float = 0.0
    accel: float = 0.0
    length: float = 4.5
    width: float = 1.8

    @property
    def pose(self) -> np.ndarray:
        return np.array([self.x, self.y, self.yaw])


@dataclass(frozen=True)
class Snapshot:
    """The world at one control step.

    ``static`` holds obstacles that do not move (parked and stopped vehicles, POIs,
    polygons); ``moving`` holds driving vehicles with their velocities.
    ``static_version`` must change whenever ``static`` changes (the controller
    rebuilds its raster map and checks its route then). ``dt`` is the control
    period [s] (SUMO's step length).

    Traffic rules (sim/rules.py) reach the planner through two fields:
    ``speed_limit_mps`` caps the speed now (the lane's limit, already lowered ahead
    of a slower lane), and ``virtual`` holds rule obstacles (stop lines at red lights
    and before junctions where the ego must yield): standing, zero velocity, never
    counted as collisions.

    ``lanes`` (optional): the lanes' travel directions and the ego's route edges
    (:class:`~sumo_acodwa.planning.lanes.LaneMap`); the route planners then pay for
    driving against a lane and off the route (``planner.wrong_way_cost``,
    ``planner.off_route_cost``). None: free space, as in the paper.
    """

    time_s: float
    ego: EgoState
    static: ShapeSet
    moving: ShapeSet
    area: DrivableArea
    goal: tuple[float, float]
    dt: float = 0.1
    static_version: int = 0
    speed_limit_mps: float = math.inf
    virtual: ShapeSet = field(default_factory=ShapeSet.empty)
    lanes: LaneMap | None = None


@dataclass(frozen=True)
class StepTrace:
    """What one control step decided and why (logged per step)."""

    dense: bool = False
    n_sensed: int = 0
    weights: tuple[float, float, float] = (0.0, 0.0, 0.0)
    gap_m: float = float("nan")
    gap_passable: bool = False
    reward: float = 0.0
    tau_best_levels: tuple[float, float, float] = (float("nan"),) * 3
    tau_max: float = float("nan")
    n_candidates: int = 0
    n_admissible: int = 0
    braking: bool = False
    oscillation: bool = False
    replanned: bool = False
    target: tuple[float, float] = (float("nan"), float("nan"))
    extra: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class Command:
    """Commanded speed [m/s] and yaw rate [rad/s], and the pose after one control period."""

    v: float
    w: float
    x: float
    y: float
    yaw: float
    trace: StepTrace

    @property
    def pose(self) -> np.ndarray:
        return np.array([self.x, self.y, self.yaw])
