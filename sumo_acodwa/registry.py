"""The one list of planners: config validation, the CLI's choices and ``--help``, the study
file's planner names, the controller and the report's comparison take their names from here.

A local planner is a class ``Name(cfg)`` with ``score(LocalInput) -> Scored``
(:class:`sumo_acodwa.planning.local.LocalPlanner`), named here by ``module:class`` so this
module imports nothing (config.py reads it). A new one is one file and one line below.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class PlannerSpec:
    """A planner's name, where it lives (``module:attribute``; "" for a planner the controller
    runs itself) and its one-line description."""

    name: str
    target: str
    doc: str


LOCAL_PLANNERS: dict[str, PlannerSpec] = {p.name: p for p in (
    PlannerSpec("aco-dwa", "sumo_acodwa.planning.local:ColonyWeightDWA",
                "DWA with weights adapted by the ant colony in dense areas (the paper's)"),
    PlannerSpec("dwa", "sumo_acodwa.planning.local:FixedWeightDWA", "classic DWA with a fixed weight set"),
    PlannerSpec("pure-pursuit", "sumo_acodwa.planning.pursuit:PurePursuit",
                "pure pursuit of the route's look-ahead point, through the same safety filter"),
)}

#: global planners: ``target`` "grid" for a planner on the route grid (planning/route.py ``plan_route``
#: runs it, the Hybrid A* refines its route), "" for the Hybrid A* alone
GLOBAL_PLANNERS: dict[str, PlannerSpec] = {p.name: p for p in (
    PlannerSpec("aco", "grid", "the ant colony on the route grid (the paper's)"),
    PlannerSpec("astar", "grid", "A* on the route grid"),
    PlannerSpec("hybrid-astar", "", "Hybrid A* alone, for the car's rectangle and turning radius"),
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
    """A new local planner ``name`` for ``cfg`` (KeyError for an unknown name: config validates names)."""
    return resolve(LOCAL_PLANNERS[name])(cfg)


def grid_planner(name: str) -> bool:
    """Whether global planner ``name`` plans on the route grid (else: the Hybrid A* alone)."""
    return GLOBAL_PLANNERS[name].target == "grid"


def help_text(specs: dict[str, PlannerSpec]) -> str:
    """``name: description; ...`` for ``--help``."""
    return "; ".join(f"{p.name}: {p.doc}" for p in specs.values())
