"""A closed loop without SUMO: seeded dense fields and kinematic integration of commands.

Used to compare planners on many fields quickly, for property tests and for
the planning benchmarks. The ego follows each command exactly (the pose after
one control period is the commanded one), which is also what ``moveToXY`` does
in SUMO. Collisions and clearances are measured with exact geometry, and the
episode ends by SUMO's rules (planning/episode.py): the same goal, contact,
stuck and end-time tests, the same ``run.*`` parameters, the same step rows.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from sumo_acodwa.config import Config
from sumo_acodwa.drivable import DrivableArea, planning_bbox
from sumo_acodwa.errors import NoPathError
from sumo_acodwa.geometry import Disc, Polygon, Rect, Shape, ShapeSet
from sumo_acodwa.metrics.records import STEP_COLUMNS, RowWriter
from sumo_acodwa.planning.astar import astar
from sumo_acodwa.planning.clearance_field import ClearanceField
from sumo_acodwa.planning.controller import Controller
from sumo_acodwa.planning.episode import GOAL, STUCK, Termination, exact_clearance, step_row
from sumo_acodwa.planning.route_grid import RouteGrid
from sumo_acodwa.planning.world import EgoState, Snapshot


@dataclass(frozen=True)
class Field:
    """A test field: drivable area, static obstacles, start pose, goal, ego footprint."""

    area: DrivableArea
    static: ShapeSet
    start: tuple[float, float, float]
    goal: tuple[float, float]
    seed: int
    n_obstacles: int
    moving: tuple[Rect, ...] = ()


def passable(area: DrivableArea, static: ShapeSet, start: tuple[float, float], goal: tuple[float, float],
             cfg: Config, width: float = 1.8) -> bool:
    """Whether A* finds a route on the inflated raster the controller would build."""
    m = cfg.map
    infl = m.puff_radius_m + 0.5 * width + m.route_margin_m
    cap = max(cfg.dwa.clearance_cap_m, infl) + 2 * m.field_cell_m
    bbox = planning_bbox(area.bounds(), start, goal, m.area_margin_m)
    field = ClearanceField.build(area, static, m.field_cell_m, cap, bbox)
    grid = RouteGrid.from_field(field, m.route_cell_m, infl)
    s = grid.nearest_free(tuple(grid.spec.to_cell(np.array(start))), 10)
    g = grid.nearest_free(tuple(grid.spec.to_cell(np.array(goal))), 10)
    if s is None or g is None:
        return False
    try:
        astar(grid, s, g)
    except NoPathError:
        return False
    return True


def random_field(seed: int, n_obstacles: int, cfg: Config | None = None, length: float = 90.0,
                 width: float = 14.0, n_moving: int = 0, max_tries: int = 200) -> Field:
    """A seeded dense field on a straight road ``length x width`` [m] that A* proves passable.

    Obstacles (parked cars, cones, barriers) are placed in the middle 60% of the
    road; start and goal zones stay clear. Fields that A* finds blocked are
    redrawn (from the same seed's generator), up to ``max_tries`` times.
    """
    cfg = cfg or Config()
    rng = np.random.default_rng(seed)
    area = DrivableArea.box(0.0, -0.5 * width, length, 0.5 * width)
    start = (6.0, 0.0, 0.0)
    goal = (length - 6.0, 0.0)
    for _ in range(max_tries):
        shapes: list[Shape] = []
        for k in range(n_obstacles):
            kind = rng.choice(3, p=[0.5, 0.3, 0.2])
            x = rng.uniform(0.2 * length, 0.8 * length)
            y = rng.uniform(-0.5 * width + 0.5, 0.5 * width - 0.5)
            if kind == 0:
                yaw = rng.normal(0.0, 0.25) + (math.pi if rng.random() < 0.5 else 0.0)
                shapes.append(Rect(x, y, yaw, 4.5, 1.8, id=f"car_{k}", kind="vehicle"))
            elif kind == 1:
                shapes.append(Disc(x, y, 0.3, id=f"cone_{k}", kind="poi"))
            else:
                yaw = rng.uniform(0, math.pi)
                L = rng.uniform(2.0, 4.0)
                c, s = math.cos(yaw), math.sin(yaw)
                hl, hw = 0.5 * L, 0.25
                pts = tuple((x + c * a - s * b, y + s * a + c * b) for a, b in ((hl, hw), (-hl, hw), (-hl, -hw), (hl, -hw)))
                shapes.append(Polygon(pts, id=f"barrier_{k}", kind="polygon"))
        static = ShapeSet.from_shapes(shapes)
        if passable(area, static, start[:2], goal, cfg):
            moving = []
            for k in range(n_moving):
                y = rng.uniform(-0.5 * width + 1.5, 0.5 * width - 1.5)
                x = rng.uniform(0.3 * length, length)
                v = rng.uniform(2.0, 6.0)
                moving.append(Rect(x, y, math.pi, 4.5, 1.8, vx=-v, id=f"mover_{k}", kind="vehicle"))
            return Field(area, static, start, goal, seed, n_obstacles, tuple(moving))
    raise NoPathError(start[:2], goal, f"no passable field drawn in {max_tries} tries (seed {seed})")


@dataclass
class LoopResult:
    """Metrics of one closed-loop run; ``end_reason`` is :class:`~sumo_acodwa.planning.episode.Termination`'s."""

    reached: bool
    collision: bool
    collisions: int               # steps in contact (the episode ends at the first: 0 or 1)
    steps: int
    path_length_m: float
    min_clearance_m: float
    mean_compute_ms: float
    oscillations: int
    stuck: bool
    route_length_m: float
    poses: np.ndarray
    end_reason: str = ""


def field_snapshot(field: Field, time_s: float, ego: EgoState, dt: float) -> Snapshot:
    """The field at ``time_s`` [s]: the moving obstacles advanced at their constant velocities."""
    moving = ShapeSet.from_shapes([replace(m, cx=m.cx + m.vx * time_s, cy=m.cy + m.vy * time_s)
                                   for m in field.moving])
    return Snapshot(time_s, ego, field.static, moving, field.area, field.goal, dt)


def run_closed_loop(field: Field, cfg: Config, seed: int = 0, max_steps: int = 1500, dt: float = 0.1,
                    steps_csv: str | Path | None = None) -> LoopResult:
    """Drive the controller on a field with kinematic integration; measure with exact geometry.

    The episode is SUMO's (:class:`~sumo_acodwa.planning.episode.Termination`): it ends at the
    goal, at the first contact, when stuck (``run.stuck_time_s`` without ``run.stuck_progress_m``
    of progress) or after ``max_steps`` commands. ``steps_csv``: one row per step there, through
    the writer and with the columns of ``run``'s steps.csv."""
    ctrl = Controller(cfg, np.random.default_rng(seed))
    L, W = cfg.vehicle.length_m, cfg.vehicle.width_m
    x, y, yaw = field.start
    snap = field_snapshot(field, 0.0, EgoState(x, y, yaw, 0.0, 0.0, 0.0, L, W), dt)
    term = Termination.of(cfg, snap, end_time_s=max_steps * dt)
    writer = RowWriter(Path(steps_csv), STEP_COLUMNS) if steps_csv is not None else None
    poses = [(x, y, yaw)]
    min_clear = math.inf
    collisions = steps = 0
    t_ms: list[float] = []
    try:
        while not term.before_command(snap):
            t0 = time.perf_counter()
            cmd = ctrl.step(snap)
            t_ms.append(1e3 * (time.perf_counter() - t0))
            steps += 1
            ego = EgoState(cmd.x, cmd.y, cmd.yaw, cmd.v, cmd.w, (cmd.v - snap.ego.v) / dt, L, W)
            snap = field_snapshot(field, steps * dt, ego, dt)
            poses.append((cmd.x, cmd.y, cmd.yaw))
            clear, hits = exact_clearance(snap.static, snap.moving, (cmd.x, cmd.y, cmd.yaw), L, W)
            min_clear = min(min_clear, clear)
            collisions += bool(hits)
            if writer is not None:
                writer.write(step_row(snap, cmd, t_ms[-1], clear, hits))
            if term.after_step(snap, hits, (), ctrl.recovery.state, ctrl.progress):
                break
    finally:
        if writer is not None:
            writer.close()
    p = np.asarray(poses)
    return LoopResult(
        reached=term.reason == GOAL, collision=collisions > 0, collisions=collisions, steps=steps,
        path_length_m=float(np.sum(np.hypot(*np.diff(p[:, :2], axis=0).T))),
        min_clearance_m=min_clear, mean_compute_ms=float(np.mean(t_ms)) if t_ms else math.nan,
        oscillations=ctrl.oscillations, stuck=term.reason == STUCK,
        route_length_m=ctrl.route.length_m if ctrl.route else math.nan, poses=p, end_reason=term.reason,
    )
