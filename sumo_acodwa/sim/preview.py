"""A picture of a scenario before running it: the field as SUMO loads it, start, goal, A* route."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np

from sumo_acodwa.config import Config
from sumo_acodwa.errors import NoPathError
from sumo_acodwa.metrics.plot import plot_run
from sumo_acodwa.planning.controller import Controller, planning_bbox
from sumo_acodwa.planning.route import Route
from sumo_acodwa.scenario.files import read_scenario
from sumo_acodwa.sim import backend as be
from sumo_acodwa.sim.cosim import start_pose, wait_for_ego
from sumo_acodwa.sim.scene import Scene, drivable_area

PREVIEW_CONFIG = Config().with_overrides({"planner.global_planner": "astar"})


def astar_route(scene: Scene, start: tuple[float, float, float], goal: tuple[float, float]) -> Route:
    """The A* route the controller plans from ``start`` on the field as SUMO placed it (NoPathError if none)."""
    snap = scene.snapshot(0.0, 0.0, 0.0, 0.0, goal, 0.1)
    snap = replace(snap, ego=replace(snap.ego, x=start[0], y=start[1], yaw=start[2]))
    return Controller(PREVIEW_CONFIG, np.random.default_rng(0)).prepare(snap)


def preview(scenario: Path, png: Path, ego_id: str = "ego", settle_s: float = 1.0) -> dict:
    """Load the scenario in SUMO, let parked vehicles settle, draw it; returns obstacle counts by kind."""
    scn = read_scenario(scenario, ego_id)
    b = be.start(["-c", str(scn.cfg), *be.SUMO_DEFAULTS])
    try:
        c = b.conn
        wait_for_ego(b, scn, ego_id)
        for _ in range(int(round(settle_s / c.simulation.getDeltaT()))):
            be.step(b)
        area = drivable_area(str(scn.net))
        scene = Scene(b, ego_id, area, 60.0)
        sx, sy, syaw = start_pose(scn, scene)
        goal = scn.ego.point_param("goal", 2) or (sx, sy)
        goal = (goal[0], goal[1])
        static = scene.static()
        route = None
        try:
            route = astar_route(scene, (sx, sy, syaw), goal).waypoints
        except NoPathError:
            pass
        counts = {k: static.kinds.count(k) for k in ("vehicle", "poi", "polygon")}
        title = (f"{scn.name}: {counts['vehicle']} stopped/parked vehicles, {counts['poi']} POIs, "
                 f"{counts['polygon']} polygons" + ("" if route is not None else " -- NO PASSAGE"))
        bbox = planning_bbox(area.bounds(), (sx, sy), goal, PREVIEW_CONFIG.map.area_margin_m)
        plot_run(png, area, static, np.array([[sx, sy]]), np.zeros(1), route, (sx, sy), goal, title, bbox)
        return counts
    finally:
        b.close()
