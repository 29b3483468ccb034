"""The one list of planners: config validation, the CLI's choices and ``--help``, the study
file's planner names, the controller and the report's comparison take their names from here.

A local planner is a controller (:class:`sumo_acodwa.planning.control.LocalController`: ``compute(ControlInput)
-> ControlResult``) made by a factory ``make(cfg: Config)`` that hands it its config sections, named here
by ``module:factory`` so this module imports nothing (config.py reads it). A new one is one file and
one line below.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class PlannerSpec:
    """A planner's name, its factory (``module:attribute``), its one-line description, and for a
    global planner whether it plans on the route grid."""

    name: str
    target: str
    doc: str
    grid: bool = True


LOCAL_PLANNERS: dict[str, PlannerSpec] = {p.name: p for p in (
    PlannerSpec("aco-dwa", "sumo_acodwa.planning.dwa_control:colony_dwa",
                "DWA with weights adapted by the ant colony in dense areas (the paper's)"),
    PlannerSpec("dwa", "sumo_acodwa.planning.dwa_control:fixed_dwa", "classic DWA with a fixed weight set"),
    PlannerSpec("pure-pursuit", "sumo_acodwa.planning.pursuit:pure_pursuit",
                "pure pursuit of the route's look-ahead point, through the same safety filter"),
    PlannerSpec("mppi", "sumo_acodwa.planning.mppi:mppi",
                "model-predictive path integral control (Nav2's MPPI), through the same safety filter"),
)}

#: global planners (planning/planners.py: ``plan(PlanRequest) -> Plan``), each made by a factory
#: ``make(cfg: Config)``; ``grid``: whether it plans on the route grid (its failure there means the
#: raster does not join start and goal)
GLOBAL_PLANNERS: dict[str, PlannerSpec] = {p.name: p for p in (
    PlannerSpec("aco", "sumo_acodwa.planning.planners:colony_planner", "the ant colony on the route grid (the paper's)"),
    PlannerSpec("astar", "sumo_acodwa.planning.planners:astar_planner", "A* on the route grid"),
    PlannerSpec("hybrid-astar", "sumo_acodwa.planning.planners:hybrid_planner",
                "Hybrid A* alone, for the car's rectangle and turning radius", grid=False),
)}

#: the paper's comparison (study report): the proposed local planner against its baseline
PROPOSED, BASELINE = "aco-dwa", "dwa"

LOCAL_NAMES = tuple(LOCAL_PLANNERS)
GLOBAL_NAMES = tuple(GLOBAL_PLANNERS)


def resolve(spec: PlannerSpec) -> Any:
    """The class or function a spec names."""
    mod, _, attr = spec.target.partition(":")
    return getattr(importlib.import_module(mod), attr)


def local_planner(name: str, cfg: Any) -> Any:
    """A new local controller ``name`` for ``cfg`` (KeyError for an unknown name: config validates names)."""
    return resolve(LOCAL_PLANNERS[name])(cfg)


def global_planner(name: str, cfg: Any) -> Any:
    """A new global planner ``name`` for ``cfg`` (KeyError for an unknown name: config validates names)."""
    return resolve(GLOBAL_PLANNERS[name])(cfg)


def grid_planner(name: str) -> bool:
    """Whether global planner ``name`` plans on the route grid (else: the Hybrid A* alone)."""
    return GLOBAL_PLANNERS[name].grid


def help_text(specs: dict[str, PlannerSpec]) -> str:
    """``name: description; ...`` for ``--help``."""
    return "; ".join(f"{p.name}: {p.doc}" for p in specs.values())
