"""Which fields a car can pass: Hybrid A* with a comfortable and a minimum clearance.

:func:`classify_passage` is the oracle of the scenario generator and of the
tests: ``"comfortable"`` when a kinematically drivable path keeps
``comfortable_m`` on every side of the ego's rectangle, ``"tight"`` when one
keeps only ``minimum_m``, ``"blocked"`` when not even that.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from sumo_acodwa.config import HybridConfig, VehicleConfig
from sumo_acodwa.errors import InputError, NoPathError
from sumo_acodwa.geometry import DrivableArea, ShapeSet
from sumo_acodwa.planning.controller import planning_bbox
from sumo_acodwa.planning.grid import ClearanceField
from sumo_acodwa.planning.hybrid_astar import HybridPath, hybrid_astar

KINDS = ("comfortable", "tight", "blocked")


@dataclass(frozen=True)
class Passage:
    """The verdict: ``kind`` in KINDS, the path found (None when blocked), the margin it keeps [m]."""

    kind: str
    path: HybridPath | None
    margin_m: float
    detail: str = ""


def passage_field(area: DrivableArea, static: ShapeSet, start_xy: tuple[float, float], goal_xy: tuple[float, float],
                  cell_m: float = 0.1, area_margin_m: float = 30.0, cap_m: float = 3.0) -> ClearanceField:
    """The clearance field over the planning bbox, as the controller builds it."""
    bbox = planning_bbox(area.bounds(), start_xy, goal_xy, area_margin_m)
    return ClearanceField.build(area, static, cell_m, cap_m, bbox)


def classify_passage(area: DrivableArea, static: ShapeSet, start_pose: tuple[float, float, float],
                     goal_xy: tuple[float, float], length_m: float = 4.5, width_m: float = 1.8,
                     veh: VehicleConfig | None = None, comfortable_m: float = 0.4, minimum_m: float = 0.2,
                     reverse: bool = False, field_cell_m: float = 0.1, cfg: HybridConfig | None = None,
                     goal_tolerance_m: float = 2.0, area_margin_m: float = 30.0,
                     field: ClearanceField | None = None) -> Passage:
    """Classify the passage from ``start_pose`` (x, y, ENU yaw) to ``goal_xy`` for a rectangle.

    Builds the clearance field over the planning bbox (``area_margin_m`` around start and
    goal, cell ``field_cell_m``) unless ``field`` is given, then runs :func:`hybrid_astar` with
    ``comfortable_m`` and, if that fails, with ``minimum_m`` (not again when they are equal:
    a caller that only needs "comfortable or not" saves the second search).
    """
    if not 0.0 <= minimum_m <= comfortable_m:
        raise InputError(f"classify_passage: need 0 <= minimum_m ({minimum_m}) <= comfortable_m ({comfortable_m})")
    veh = veh or VehicleConfig()
    cfg = cfg or HybridConfig()
    if field is None:
        outer = math.hypot(0.25 * width_m, 0.5 * width_m)     # axis discs of Footprint.of: step <= width / 2
        cap = comfortable_m + outer + cfg.clearance_reach_m + 0.5
        field = passage_field(area, static, (start_pose[0], start_pose[1]), goal_xy, field_cell_m,
                              area_margin_m, cap)
    details = []
    tries = (("comfortable", comfortable_m),) if minimum_m == comfortable_m else (
        ("comfortable", comfortable_m), ("tight", minimum_m))
    for kind, margin in tries:
        try:
            path = hybrid_astar(field, start_pose, goal_xy, length_m, width_m, veh, cfg, obstacles=static,
                                margin_m=margin, reverse=reverse, goal_tolerance_m=goal_tolerance_m)
        except NoPathError as exc:
            details.append(f"{margin:.2f} m: {exc.detail}")
            continue
        return Passage(kind, path, margin, "; ".join(details))
    return Passage("blocked", None, minimum_m, "; ".join(details))
