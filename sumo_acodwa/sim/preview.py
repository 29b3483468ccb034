"""A picture of a scenario before running it: the field as SUMO loads it, start, goal, A* route."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from sumo_acodwa.config import Config
from sumo_acodwa.errors import NoPathError
from sumo_acodwa.metrics.plot import plot_run
from sumo_acodwa.planning.controller import Controller, planning_bbox
from sumo_acodwa.scenario.files import read_scenario
from sumo_acodwa.sim import backend as be
from sumo_acodwa.sim.scene import Scene, drivable_area


def preview(scenario: Path, png: Path, ego_id: str = "ego", settle_s: float = 1.0) -> dict:
    """Load the scenario in SUMO, let parked vehicles settle, draw it; returns obstacle counts by kind."""
    scn = read_scenario(scenario, ego_id)
    b = be.start(["-c", str(scn.cfg), *be.SUMO_DEFAULTS])
    try:
        c = b.conn
        while ego_id not in c.vehicle.getIDList():
            be.step(b)
        for _ in range(int(round(settle_s / c.simulation.getDeltaT()))):
            be.step(b)
        area = drivable_area(str(scn.net))
        scene = Scene(b, ego_id, area, 60.0)
        start = scn.ego.point_param("start", 2)
        sx, sy, syaw = (start[0], start[1], math.radians(90.0 - start[2])) if start and len(start) == 3 else scene.ego_pose()
        goal = scn.ego.point_param("goal", 2) or (sx, sy)
        static = scene.static()
        cfg = Config().with_overrides({"planner.global_planner": "astar"})
        ctrl = Controller(cfg, np.random.default_rng(0))
        snap = scene.snapshot(0.0, 0.0, 0.0, 0.0, (goal[0], goal[1]), 0.1)
        from dataclasses import replace
        snap = replace(snap, ego=replace(snap.ego, x=sx, y=sy, yaw=syaw))
        route = None
        try:
            route = ctrl.prepare(snap).waypoints
        except NoPathError:
            pass
        counts = {k: static.kinds.count(k) for k in ("vehicle", "poi", "polygon")}
        title = (f"{scn.name}: {counts['vehicle']} stopped/parked vehicles, {counts['poi']} POIs, "
                 f"{counts['polygon']} polygons" + ("" if route is not None else " -- NO PASSAGE"))
        bbox = planning_bbox(area.bounds(), (sx, sy), (goal[0], goal[1]), cfg.map.area_margin_m)
        plot_run(png, area, static, np.array([[sx, sy]]), np.zeros(1), route, (sx, sy), (goal[0], goal[1]),
                 title, bbox)
        return counts
    finally:
        b.close()
