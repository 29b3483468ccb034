"""A picture of a scenario before running it: the field as SUMO loads it, start, goal, A* route.

The start and goal are the run's own (:func:`~sumo_acodwa.sim.cosim.start_pose`, the goal
param, else the ego's route end), and the field is drawn once every vehicle on its way to a
stop (a parkingArea space, a breakdown) has arrived there.
"""

from __future__ import annotations

import contextlib
import math
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from sumo_acodwa.config import Config
from sumo_acodwa.drivable import DrivableArea, planning_bbox
from sumo_acodwa.errors import NoPathError
from sumo_acodwa.geometry import ShapeSet
from sumo_acodwa.metrics.plot import plot_run
from sumo_acodwa.planning.controller import Controller
from sumo_acodwa.planning.route import Route
from sumo_acodwa.scenario.files import read_scenario
from sumo_acodwa.sim import backend as be
from sumo_acodwa.sim.cosim import route_end, start_pose, wait_for_ego
from sumo_acodwa.sim.scene import Scene, drivable_area, read_net

PREVIEW_CONFIG = Config().with_overrides({"planner.global_planner": "astar"})
SETTLE_MAX_S = 60.0   # longest wait for vehicles to reach their stops [s]


@dataclass
class PreviewInfo:
    """What preview drew."""

    scenario: str
    counts: dict[str, int]               # static obstacles by kind: vehicle, poi, polygon
    start: tuple[float, float, float]    # centre x, y [m], ENU yaw [rad]
    goal: tuple[float, float]
    goal_source: str                     # "--goal", "goal param" or "route end"
    route_length_m: float                # nan when there is no passage
    settled_s: float                     # simulated time waited for stops to be reached [s]
    unsettled: int                       # vehicles still on their way to a stop after SETTLE_MAX_S
    off_road: list[str]                  # stopped/parked vehicles entirely off the drivable area


def astar_route(scene: Scene, start: tuple[float, float, float], goal: tuple[float, float],
                plan_box: tuple[float, float, float, float] | None = None) -> Route:
    """The A* route the controller plans from ``start`` on the field as SUMO placed it (NoPathError if none);
    ``plan_box`` as the run passes it (the route corridor's bounds; None: start and goal's box)."""
    snap = scene.snapshot(0.0, 0.0, 0.0, 0.0, goal, 0.1)
    snap = replace(snap, ego=replace(snap.ego, x=start[0], y=start[1], yaw=start[2]))
    return Controller(PREVIEW_CONFIG, np.random.default_rng(0), plan_box).prepare(snap)


def _on_the_way(c: Any, ego_id: str) -> int:
    """Vehicles (not the ego) that have a stop ahead and are not stopped yet."""
    n = 0
    for vid in c.vehicle.getIDList():
        if vid != ego_id and not c.vehicle.getStopState(vid) & 1 and c.vehicle.getStops(vid, 1):
            n += 1
    return n


def preview(scenario: Path, png: Path, ego_id: str = "ego", settle_s: float = 0.2,
            goal: tuple[float, float] | None = None) -> PreviewInfo:
    """Load the scenario in SUMO, hold the ego, step until the vehicles heading for a stop stand
    there (at least ``settle_s``, at most :data:`SETTLE_MAX_S`), draw it to ``png``."""
    scn = read_scenario(scenario, ego_id)
    b = be.start(["-c", str(scn.cfg), *be.SUMO_DEFAULTS], hide_collisions_of=ego_id)
    try:
        c = b.conn
        wait_for_ego(b, scn, ego_id)
        net = read_net(scn.net)
        route_edges = list(c.vehicle.getRoute(ego_id))
        area = drivable_area(scn.net, net)
        first = Scene(b, ego_id, area, 60.0)
        sx, sy, syaw = start_pose(scn, first)      # before the ego could move
        source = "--goal" if goal else "goal param"
        point = goal or scn.ego.point_param("goal", 2)
        if point is None:
            point, source = route_end(c, net, ego_id), "route end"
        goal = (float(point[0]), float(point[1]))
        # as the run plans (sim/cosim.py _run): in the corridor of the ego's SUMO route when start
        # and goal lie in it, else on the whole network
        corridor = drivable_area(scn.net, net, route_edges=route_edges, margin_m=PREVIEW_CONFIG.map.area_margin_m)
        plan_box = None
        if bool(corridor.contains(np.array([goal, (sx, sy)])).all()):
            area, plan_box = corridor, corridor.bounds()
        c.vehicle.setSpeedMode(ego_id, 0)          # the ego waits where it is while the field settles
        c.vehicle.setSpeed(ego_id, 0.0)
        t0 = c.simulation.getTime()
        while True:
            waited = c.simulation.getTime() - t0
            if waited >= settle_s - 1e-9 and (_on_the_way(c, ego_id) == 0 or waited >= SETTLE_MAX_S - 1e-9):
                break
            be.step(b)
        unsettled = _on_the_way(c, ego_id)
        scene = Scene(b, ego_id, area, 60.0)
        static = scene.static()
        route = None
        with contextlib.suppress(NoPathError):
            route = astar_route(scene, (sx, sy, syaw), goal, plan_box)
        counts = {k: static.kinds.count(k) for k in ("vehicle", "poi", "polygon")}
        off_road = off_road_vehicles(area, static)
        title = (f"{scn.name}: {counts['vehicle']} stopped/parked vehicles, {counts['poi']} POIs, "
                 f"{counts['polygon']} polygons; goal = {source}" + ("" if route is not None else " -- NO PASSAGE"))
        bbox = plan_box or planning_bbox(area.bounds(), (sx, sy), goal, PREVIEW_CONFIG.map.area_margin_m)
        plot_run(png, area, static, np.array([[sx, sy]]), np.zeros(1),
                 [route.waypoints] if route is not None else None, (sx, sy), goal, title, bbox)
        return PreviewInfo(scn.name, counts, (sx, sy, syaw), goal, source,
                           route.length_m if route is not None else math.nan, c.simulation.getTime() - t0,
                           unsettled, off_road)
    finally:
        b.close()


def off_road_vehicles(area: DrivableArea, static: ShapeSet) -> list[str]:
    """Ids of the static vehicles no corner (nor the centre) of which is on the drivable area."""
    out = []
    for i, kind in enumerate(static.kinds):
        if kind != "vehicle":
            continue
        pts = np.vstack([static.verts[static.part_owner == i].reshape(-1, 2), static.centre[i:i + 1]])
        if not area.contains(pts).any():
            out.append(static.ids[i])
    return out


def preview_sentence(info: PreviewInfo, png: Path) -> str:
    """What the preview shows, in words."""
    c = info.counts
    sx, sy, syaw = info.start
    text = (f"wrote {png}: {info.scenario} has {c['vehicle']} stopped or parked vehicles, {c['poi']} POIs and "
            f"{c['polygon']} polygons as obstacles; the ego starts at ({sx:.2f}, {sy:.2f}) heading "
            f"{(90.0 - math.degrees(syaw)) % 360.0:.1f} deg (SUMO angle) and drives to ({info.goal[0]:.2f}, "
            f"{info.goal[1]:.2f}) ({info.goal_source}); ")
    text += (f"an A* route of {info.route_length_m:.1f} m passes." if math.isfinite(info.route_length_m)
             else "there is NO passage for the ego (run would exit 2).")
    if info.settled_s > 0.25:
        text += f" Drawn after {info.settled_s:.1f} s, when the vehicles heading for stops had reached them."
    if info.unsettled:
        text += f" {info.unsettled} vehicles were still on their way to a stop after {SETTLE_MAX_S:g} s."
    if info.off_road:
        text += (f" {len(info.off_road)} of the stopped/parked vehicles stand off the road ({', '.join(info.off_road[:4])}"
                 f"{', ...' if len(info.off_road) > 4 else ''}): a roadsideCapacity parkingArea or a parking=\"true\" "
                 "stop puts cars beside the lanes, where they are no obstacles (docs/own-scenario.md).")
    return text
