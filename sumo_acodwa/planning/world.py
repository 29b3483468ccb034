"""Plain data objects the planner consumes and produces (no SUMO types).

A :class:`Snapshot` is what the scene (SUMO adapter, or the kinematic loop)
hands the controller every control period; a :class:`Command` is what comes
back. Poses are geometric centres with ENU yaw [rad]; speeds in m/s and rad/s.
"""

from __future__ import annotations

import math
from collections.abc import Set as AbstractSet
from dataclasses import dataclass, field
from typing import Any, Protocol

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

    ``peers``: the ids of the vehicles of ``moving`` that other egos drive with this planner
    (a fleet's agents): they run the same rules, so two of them that block each other can
    agree who goes first (planning/recovery.py, :func:`~sumo_acodwa.planning.recovery.yield_to_peer`);
    ``ego_id``: the ego's own id (the order's last tie-breaker).

    ``passing``: the peers that go through the junction the ego comes to next, at about the time it does,
    on a way the network lets both use at once (two right turns from opposite approaches, say): each
    keeps its own way, so the cruise's corridor check leaves them to its safety check
    (planning/cruise.py; sim/fleet_junction.py decides).

    ``route_path`` (optional): the centre line ``(N, 2)`` [m] of the lanes the ego's route in the network
    drives, in driving order (SUMO's route: the start lane, the lanes its connections lead to and the
    junctions' internal lanes between them). Where the Hybrid A* finds no way along the grid route, the
    route planners follow it instead (planning/planners.py, :func:`~sumo_acodwa.planning.planners.lane_route`).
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
    peers: AbstractSet[str] = frozenset()
    ego_id: str = ""
    passing: AbstractSet[str] = frozenset()
    route_path: np.ndarray | None = None


#: the steps.csv columns a controller's record fills (docs/outputs.md); a controller without a
#: notion of one leaves it at its default (``nan``, 0 or False)
RECORD_COLUMNS = ("w_heading", "w_clearance", "w_speed", "dense", "n_sensed", "gap_m", "gap_passable",
                  "reward", "adapted", "n_candidates", "n_admissible", "oscillation")


class ControlRecord(Protocol):
    """A controller's own account of one step: ``row()`` gives its steps.csv columns
    (:data:`RECORD_COLUMNS`; any it has no notion of keep :func:`empty_row`'s value); ``dense`` and
    ``adapted``: whether the weight colony saw a dense area and changed the weights (False for a
    controller without the colony)."""

    @property
    def dense(self) -> bool: ...

    @property
    def adapted(self) -> bool: ...

    def row(self) -> dict[str, Any]: ...


def empty_row() -> dict[str, Any]:
    """:data:`RECORD_COLUMNS` at their defaults: a step no controller commanded (the recovery manoeuvre)."""
    return dict(w_heading=math.nan, w_clearance=math.nan, w_speed=math.nan, dense=False, n_sensed=0, gap_m=math.nan,
                gap_passable=False, reward=0.0, adapted=False, n_candidates=0, n_admissible=0, oscillation=False)


@dataclass(frozen=True)
class StepTrace:
    """What one control step decided and why (logged per step, steps.csv).

    ``control``: the local controller's own record (:class:`ControlRecord`), None on a step the
    recovery manoeuvre commanded; ``braking``: no candidate passed the safety check; ``target``: the
    point the step aimed at; ``route_s_m``/``route_dev_m``: the ego's progress along the route and
    its distance from it [m]; ``recovery``: the recovery state (planning/recovery.py); ``wait``: why
    the ego waits (``gap:<vehicle>`` for a gap in the oncoming traffic, ``gap_abort:<vehicle>`` while it
    backs out of a pass that vehicle made it abort, planning/oncoming.py) or "";
    ``replan_wait_ms``: how long the step waited for the replan worker."""

    control: ControlRecord | None = None
    braking: bool = False
    replanned: bool = False
    target: tuple[float, float] = (float("nan"), float("nan"))
    route_s_m: float = 0.0
    route_dev_m: float = 0.0
    recovery: str = ""
    wait: str = ""
    replan_wait_ms: float = 0.0

    @property
    def dense(self) -> bool:
        """Whether the weight colony saw a dense area at this step."""
        return bool(self.control is not None and self.control.dense)

    @property
    def adapted(self) -> bool:
        """Whether the weight colony changed the weights at this step."""
        return bool(self.control is not None and self.control.adapted)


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
