"""Local planners: the snapshot and the route follower's output in, scored candidates out.

Every local planner scores the candidates of the dynamic window the controller has
evaluated (:class:`~sumo_acodwa.planning.dwa.Evaluation`: arcs, admissibility, the DWA's
heading/clearance/speed terms); the safety filter (:mod:`sumo_acodwa.planning.safety`)
then takes the best-scored candidate that exact geometry confirms, or brakes. A new
local planner is a class with :meth:`LocalPlanner.score` in a file of its own and one
line in :mod:`sumo_acodwa.registry`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np

from sumo_acodwa.config import Config
from sumo_acodwa.geometry import ShapeSet
from sumo_acodwa.planning import dwa
from sumo_acodwa.planning.route import Route
from sumo_acodwa.planning.weights import Adaptation, WeightAdapter, sense
from sumo_acodwa.planning.world import Snapshot


@dataclass(frozen=True)
class LocalInput:
    """What a local planner sees at one step.

    ``ev``: the dynamic window's candidates (restricted to the admissible ones the oscillation guard
    allows); ``traffic``: the moving vehicles near the ego (not the rules' stop lines);
    ``route``/``route_s``: the route and the ego's arc length on it [m]; ``target``: the route
    follower's look-ahead point; ``fixed``: the configured weight set; ``adapter``: the weight
    colony; ``veh``: the vehicle limits for the ego's size."""

    snap: Snapshot
    ev: dwa.Evaluation
    traffic: ShapeSet
    route: Route
    route_s: float
    target: tuple[float, float]
    fixed: np.ndarray
    adapter: WeightAdapter
    rng: np.random.Generator
    cfg: Config
    veh: Any


@dataclass(frozen=True)
class Scored:
    """A local planner's answer: one score per candidate of ``ev`` (higher is better; -inf or nan:
    never chosen), the (heading, clearance, speed) weights for the step's record, and the colony's
    adaptation when there was one."""

    scores: np.ndarray
    weights: tuple[float, float, float]
    adaptation: Adaptation | None = None


class LocalPlanner(Protocol):
    """Scores the candidates of one step (module doc)."""

    def score(self, inp: LocalInput) -> Scored: ...


class FixedWeightDWA:
    """``dwa``: the classic DWA, the objective G with the configured weight set at every step."""

    def __init__(self, cfg: Config) -> None:
        self.cfg = cfg

    def score(self, inp: LocalInput) -> Scored:
        w = np.asarray(inp.fixed)
        return Scored(inp.ev.scores(w), tuple(float(x) for x in w))  # type: ignore[arg-type]


class ColonyWeightDWA:
    """``aco-dwa``: the DWA with weights the ant colony adapts in dense areas (planning/weights.py),
    the colony a weight provider on top of DWA's score matrix."""

    def __init__(self, cfg: Config) -> None:
        self.cfg = cfg

    def score(self, inp: LocalInput) -> Scored:
        ego, snap, cfg = inp.snap.ego, inp.snap, inp.cfg
        everything = snap.static.concat(inp.traffic) if inp.traffic.n else snap.static
        sensed = sense(ego.x, ego.y, ego.yaw, everything, cfg.adapt)
        ad = inp.adapter.adapt(inp.ev, sensed, ego.x, ego.y, ego.accel, inp.rng,
                               inp.route.polyline(inp.route_s, inp.route_s + cfg.adapt.sensor_range_m + 5.0))
        w = np.asarray(ad.weights)
        return Scored(inp.ev.scores(w), tuple(float(x) for x in w), ad)  # type: ignore[arg-type]
