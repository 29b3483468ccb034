"""The local controller seam: the snapshot, the route and the costmap in, a command out.

Nav2's ``nav2_core::Controller::computeVelocityCommands(pose, velocity, goal_checker, path,
goal)`` is the model: a controller is given the world of one control step
(:class:`ControlInput`) and returns a speed and yaw rate with a typed record of its own
(:class:`ControlResult`, its record a :class:`~sumo_acodwa.planning.world.ControlRecord`); how it generates and scores trajectories is its own business.
The controller (planning/controller.py) runs it after the route follower and the gap keeper,
and only while no recovery manoeuvre is in command.

Three implementations ship, named in :mod:`sumo_acodwa.registry`:

- the dynamic window approach (:mod:`~sumo_acodwa.planning.dwa_control`), whose scorers are
  the classic fixed weight set (``dwa``) and the weights the ant colony adapts (``aco-dwa``);
- pure pursuit (:mod:`~sumo_acodwa.planning.pursuit`);
- model-predictive path integral control (:mod:`~sumo_acodwa.planning.mppi`).

Every one of them ends in the same safety rule: what it sends must be free of every obstacle
by exact geometry up to the car's stopping time (:mod:`~sumo_acodwa.planning.safety`), else
it brakes.

A new controller is a file with a class that has :meth:`LocalController.compute`, one line in
the registry (``LOCAL_PLANNERS``: its name, ``module:factory``, a one-line description) and,
when it has parameters, a config section (docs/algorithm.md, "Adding a local controller").
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np

from sumo_acodwa.config import VehicleConfig
from sumo_acodwa.geometry import ShapeSet
from sumo_acodwa.planning.clearance_field import ClearanceField
from sumo_acodwa.planning.route import Route
from sumo_acodwa.planning.world import ControlRecord, Snapshot


@dataclass(frozen=True)
class ControlInput:
    """What a local controller sees at one control step.

    ``snap``: the world (its ``virtual`` obstacles hold the rules' stop lines and the gap keeper's
    hold, its ``speed_limit_mps`` the lane's limit); ``moving``: the vehicles near the ego and those
    stop lines, the obstacles to predict, with ``moving_dims`` (yaw, length, width) ``(n, 3)`` of
    each; ``traffic``: the vehicles alone; ``field``: the clearance field of the static obstacles
    (the costmap's static layer, exact near the car through ``near_static``); ``route``/``route_s``:
    the route to follow and the ego's arc length on it [m]; ``target``: the route follower's
    look-ahead point; ``v_cap``: the speed cap of the route ahead and the rules [m/s] (inf: none);
    ``passing``: the gap keeper has found the time to finish a pass through the oncoming lane;
    ``veh``: the vehicle limits for the ego's size; ``rng``: the run's random stream; ``keep_lane``: the gap
    keeper sees no pass through the oncoming lane within its look, so the car keeps to its own lanes
    (the DWA's escape from moving obstacles does not go into an oncoming lane: dwa._escape_road)."""

    snap: Snapshot
    moving: ShapeSet
    moving_dims: np.ndarray
    traffic: ShapeSet
    near_static: ShapeSet
    field: ClearanceField
    route: Route
    route_s: float
    target: tuple[float, float]
    v_cap: float
    passing: bool
    veh: VehicleConfig
    rng: np.random.Generator
    keep_lane: bool = False


@dataclass(frozen=True)
class ControlResult:
    """The command of one step: speed [m/s] and yaw rate [rad/s], held for one control period;
    ``braking``: no candidate passed the safety check and the car brakes at its limit."""

    v: float
    w: float
    braking: bool
    record: ControlRecord


class LocalController(Protocol):
    """Turns one step's world and route into a command (module doc). ``oscillations``: how many
    times it has caught itself alternating turn directions (0 for a controller without the guard)."""

    oscillations: int

    def compute(self, inp: ControlInput) -> ControlResult: ...
