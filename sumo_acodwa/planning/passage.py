"""Which fields a car can pass: Hybrid A* with a comfortable and a minimum clearance.

:func:`classify_passage` is the oracle of the scenario generator and of the
tests: ``"comfortable"`` when a kinematically drivable path keeps
``comfortable_m`` on every side of the ego's rectangle, ``"tight"`` when one
keeps only ``minimum_m``, ``"blocked"`` when not even that.

``road_margin_m`` judges the obstacles relative to the road: the path keeps the
margin from every obstacle and only ``min(margin, road_margin_m)`` from the road
edge (:func:`relieve_road`). A generator that measured the empty road's own margin
(:func:`road_margin`) thus asks of a field that its obstacles leave the passage
the road leaves, no narrower.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from sumo_acodwa.config import HybridConfig, VehicleConfig
from sumo_acodwa.drivable import DrivableArea, planning_bbox
from sumo_acodwa.errors import InputError, NoPathError
from sumo_acodwa.geometry import ShapeSet
from sumo_acodwa.planning.clearance_field import ClearanceField
from sumo_acodwa.planning.hybrid_astar import HybridPath, hybrid_astar
from sumo_acodwa.planning.raster import zero_border

KINDS = ("comfortable", "tight", "blocked")


@dataclass(frozen=True)
class Passage:
    """The verdict: ``kind`` in KINDS, the path found (None when blocked), the margin it keeps [m]."""

    kind: str
    path: HybridPath | None
    margin_m: float
    detail: str = ""


def passage_field(area: DrivableArea, static: ShapeSet, start_xy: tuple[float, float], goal_xy: tuple[float, float],
                  cell_m: float = 0.1, area_margin_m: float = 30.0, cap_m: float = 3.0,
                  plan_box: tuple[float, float, float, float] | None = None,
                  cache: dict | None = None) -> ClearanceField:
    """The clearance field over the planning box, as the controller builds it: ``plan_box`` when
    given (a run on a route's corridor plans on the corridor's bounds), else the area's bounds cut
    to start and goal plus ``area_margin_m``. ``cache``: :meth:`ClearanceField.build`'s (a caller
    classifying many fields on one road keeps the road-edge field)."""
    bbox = plan_box or planning_bbox(area.bounds(), start_xy, goal_xy, area_margin_m)
    return ClearanceField.build(area, static, cell_m, cap_m, bbox, cache)


def relieve_road(field: ClearanceField, relief_m: float) -> ClearanceField:
    """The field with the road edge ``relief_m`` farther away on the road (off-road cells and the
    border stay 0; obstacles unchanged): a path keeping ``m`` on it keeps ``m`` from the obstacles and
    ``m - relief_m`` from the road edge. The shift keeps the edge field 1-Lipschitz, so the lookups'
    bounds hold (the boundary-point test is weaker by under 1 cm for relief <= 0.4 m)."""
    if relief_m < 0 or not math.isfinite(relief_m):
        raise InputError(f"relieve_road: relief {relief_m} m must be finite and >= 0")
    if relief_m == 0.0:
        return field
    if field.edge is None:
        raise InputError("relieve_road: the field keeps no separate road-edge part")
    edge = np.where(field.edge > 0.0, np.minimum(field.edge + relief_m, field.cap_m), 0.0)
    zero_border(edge, field.tile_slots, field.spec)
    return field.with_values(np.minimum(field.obstacle_slots(), edge), field.obstacle, edge)


def road_margin(area: DrivableArea, start_pose: tuple[float, float, float], goal_xy: tuple[float, float],
                margins: tuple[float, ...] = (0.4, 0.3, 0.2), **kw: Any) -> Passage:
    """The empty road's own margin: the first of ``margins`` (largest first) at which
    :func:`classify_passage` finds a path with no obstacles; ``kind`` "blocked" when none does
    (``margin_m`` is then the last tried). ``kw`` go to :func:`classify_passage`."""
    if not margins or any(b > a for a, b in zip(margins, margins[1:])):
        raise InputError(f"road_margin: margins {margins} must be non-empty and decreasing")
    empty = ShapeSet.from_shapes([])
    details: list[str] = []
    for m in margins:
        ps = classify_passage(area, empty, start_pose, goal_xy, comfortable_m=m, minimum_m=m, **kw)
        if ps.path is not None:
            return Passage("comfortable" if m >= margins[0] else "tight", ps.path, m, "; ".join(details))
        details.append(ps.detail)
    return Passage("blocked", None, margins[-1], "; ".join(details))


def classify_passage(area: DrivableArea, static: ShapeSet, start_pose: tuple[float, float, float],
                     goal_xy: tuple[float, float], length_m: float = 4.5, width_m: float = 1.8,
                     veh: VehicleConfig | None = None, comfortable_m: float = 0.4, minimum_m: float = 0.2,
                     reverse: bool = False, field_cell_m: float = 0.1, cfg: HybridConfig | None = None,
                     goal_tolerance_m: float = 2.0, area_margin_m: float = 30.0,
                     field: ClearanceField | None = None,
                     plan_box: tuple[float, float, float, float] | None = None,
                     field_cache: dict | None = None, road_margin_m: float | None = None) -> Passage:
    """Classify the passage from ``start_pose`` (x, y, ENU yaw) to ``goal_xy`` for a rectangle.

    Builds the clearance field over the planning bbox (``area_margin_m`` around start and
    goal, cell ``field_cell_m``; ``plan_box``: this box instead, as a run on a route's corridor
    plans; ``field_cache``: the field's cache) unless ``field`` is given, then runs :func:`hybrid_astar` with
    ``comfortable_m`` and, if that fails, with ``minimum_m`` (not again when they are equal:
    a caller that only needs "comfortable or not" saves the second search). ``road_margin_m``: each
    try keeps its margin from the obstacles but only ``min(margin, road_margin_m)`` from the road
    edge (:func:`relieve_road`); None: the margin from both.
    """
    if not 0.0 <= minimum_m <= comfortable_m:
        raise InputError(f"classify_passage: need 0 <= minimum_m ({minimum_m}) <= comfortable_m ({comfortable_m})")
    veh = veh or VehicleConfig()
    cfg = cfg or HybridConfig()
    if field is None:
        outer = math.hypot(0.25 * width_m, 0.5 * width_m)     # axis discs of Footprint.of: step <= width / 2
        cap = comfortable_m + outer + cfg.clearance_reach_m + 0.5
        field = passage_field(area, static, (start_pose[0], start_pose[1]), goal_xy, field_cell_m,
                              area_margin_m, cap, plan_box, field_cache)
    details = []
    tries = (("comfortable", comfortable_m),) if minimum_m == comfortable_m else (
        ("comfortable", comfortable_m), ("tight", minimum_m))
    if road_margin_m is not None and road_margin_m < 0:
        raise InputError(f"classify_passage: road_margin_m ({road_margin_m}) must be >= 0")
    for kind, margin in tries:
        relief = 0.0 if road_margin_m is None else max(margin - road_margin_m, 0.0)
        try:
            path = hybrid_astar(relieve_road(field, relief), start_pose, goal_xy, length_m, width_m, veh, cfg,
                                obstacles=static, margin_m=margin, reverse=reverse, goal_tolerance_m=goal_tolerance_m)
        except NoPathError as exc:
            details.append(f"{margin:.2f} m: {exc.detail}")
            continue
        return Passage(kind, path, margin, "; ".join(details))
    return Passage("blocked", None, minimum_m, "; ".join(details))
