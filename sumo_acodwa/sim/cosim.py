"""The co-simulation step loop: SUMO -> scene -> controller -> scene (moveToXY) -> metrics.

:func:`run_scenario` runs one scenario to its end and writes, in the output
directory: ``config.toml`` (the resolved parameters, first), ``steps.csv``
(one flushed row per control step), ``summary.csv`` (one row) and
``trajectory.png``. A run ends at the goal (the ego is removed there), on a
collision by the project's exact geometry (the ego is stopped), when stuck
(no progress for ``run.stuck_time_s``), at SUMO's end time, or when SUMO
fails; whatever has been written stays.
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from sumo_acodwa.config import Config, save_config
from sumo_acodwa.errors import EgoNotFoundError, GoalError, InputError, OutputError, SimulationError, SumoAcodwaError
from sumo_acodwa.metrics.plot import plot_run
from sumo_acodwa.metrics.records import STEP_COLUMNS, RowWriter, RunStats, write_summary
from sumo_acodwa.planning.controller import Controller, planning_bbox
from sumo_acodwa.scenario.files import Scenario, read_scenario
from sumo_acodwa.sim import backend as be
from sumo_acodwa.sim.rules import Rules
from sumo_acodwa.sim.scene import Scene, drivable_area, exact_clearance, read_net

log = logging.getLogger(__name__)


@dataclass
class RunOptions:
    """How to run one scenario (everything the CLI's run command takes)."""

    scenario: Path
    out_dir: Path | None = None
    ego_id: str = "ego"
    goal: tuple[float, float] | None = None
    seed: int = 42
    gui: bool = False
    output_prefix: str = ""
    sumo_args: list[str] = field(default_factory=list)
    plot: bool = True
    traci: bool = False


@dataclass
class RunResult:
    summary: dict[str, Any]
    out_dir: Path
    exit_code: int
    error: str = ""


def default_out_dir(scn_name: str, cfg: Config, seed: int) -> Path:
    planner = cfg.planner.local_planner
    if planner == "dwa":
        planner = f"dwa-{cfg.dwa.weights}"
    if cfg.planner.global_planner != "aco":
        planner += f"-{cfg.planner.global_planner}"
    return Path("runs") / f"{scn_name}-{planner}-{seed}"


def prepare_out_dir(path: Path) -> None:
    """Create the output directory and prove it is writable (bad input: exit 2)."""
    try:
        path.mkdir(parents=True, exist_ok=True)
        probe = path / ".write-test"
        probe.write_text("ok")
        probe.unlink()
    except OSError as exc:
        raise InputError(f"output directory {path} is not writable: {exc.strerror or exc}") from None


def route_end(conn: Any, net: Any, ego: str) -> tuple[float, float]:
    """The end of the ego's route on ``net`` (sumolib): 1 m before the end of its last edge, on the
    ego's lane index."""
    edges = conn.vehicle.getRoute(ego)
    lanes = net.getEdge(edges[-1]).getLanes()
    idx = min(max(int(conn.vehicle.getLaneIndex(ego)), 0), len(lanes) - 1)
    shape = np.asarray(lanes[idx].getShape(), float)
    d = shape[-1] - shape[-2]
    return tuple(shape[-1] - d / max(np.hypot(*d), 1e-9))  # type: ignore[return-value]


def wait_for_ego(b: be.Backend, scn: Scenario, ego: str) -> None:
    """Step SUMO until the ego is in the simulation (an error if it never comes)."""
    limit = scn.ego.depart_s + 60.0
    while ego not in b.conn.vehicle.getIDList():
        if b.conn.simulation.getTime() > limit or b.conn.simulation.getMinExpectedNumber() == 0:
            raise EgoNotFoundError(f"vehicle {ego!r} never entered the simulation (depart {scn.ego.depart_s:g} s)")
        be.step(b)


def start_pose(scn: Scenario, scene: Scene) -> tuple[float, float, float]:
    """The ego's start: its ``start`` param (X,Y[,SUMO angle]), else where SUMO put it; yaw ENU [rad]."""
    start = scn.ego.point_param("start", 2)
    if start is None:
        return scene.ego_pose()
    yaw = math.radians(90.0 - start[2]) if len(start) == 3 else scene.ego_pose()[2]
    return start[0], start[1], yaw


def run_scenario(opts: RunOptions, cfg: Config) -> RunResult:
    """Run one scenario end to end; raises InputError for bad input before anything runs."""
    scn = read_scenario(opts.scenario, opts.ego_id)
    out = opts.out_dir or default_out_dir(scn.name, cfg, opts.seed)
    prepare_out_dir(out)
    pre = opts.output_prefix
    save_config(cfg, out / f"{pre}config.toml",
                header=f"sumo_acodwa run of {scn.cfg}\nseed {opts.seed}; every parameter, resolved")
    args = ["-c", str(scn.cfg), *be.SUMO_DEFAULTS, "--seed", str(opts.seed)]
    if pre:
        args += ["--output-prefix", pre]
    args += list(opts.sumo_args)
    b = be.start(args, opts.gui, opts.traci)
    try:
        return _run(b, scn, opts, cfg, out)
    finally:
        b.close()


def _run(b: be.Backend, scn: Scenario, opts: RunOptions, cfg: Config, out: Path) -> RunResult:
    conn = b.conn
    pre = opts.output_prefix
    wall0 = time.perf_counter()
    wait_for_ego(b, scn, opts.ego_id)
    dt = float(conn.simulation.getDeltaT())
    net = read_net(scn.net)
    area = drivable_area(scn.net, net)
    scene = Scene(b, opts.ego_id, area, cfg.run.context_radius_m)
    # rules hook: the route as SUMO has it now (moveToXY off the lanes may replace it later)
    rules = Rules(conn, net, opts.ego_id, conn.vehicle.getRoute(opts.ego_id), cfg, scene.length)
    sx, sy, syaw = start_pose(scn, scene)
    if not bool(area.contains(np.array([[sx, sy]]))[0]):
        raise GoalError(f"start ({sx:.2f}, {sy:.2f}) of {opts.ego_id!r} is off the drivable area")
    goal = opts.goal or scn.ego.point_param("goal", 2)
    if goal is None:
        goal = route_end(conn, net, opts.ego_id)
    goal = (float(goal[0]), float(goal[1]))
    v = float(conn.vehicle.getSpeed(opts.ego_id))
    w = acc = 0.0
    scene.place(sx, sy, syaw, v)
    be.step(b)
    scene.update_static()

    ctrl = Controller(cfg, np.random.default_rng(opts.seed))
    ro = rules.update(conn.simulation.getTime() - dt, *scene.ego_pose(), v)   # rules hook
    snap = scene.snapshot(conn.simulation.getTime() - dt, v, w, acc, goal, dt, ro.speed_limit_mps, ro.virtual)
    red_violations, speed_excess = 0, -math.inf   # rules hook: measured over the steps
    ctrl.prepare(snap)  # GoalError / NoPathError: bad input, nothing has run yet
    bbox = planning_bbox(area.bounds(), (sx, sy), goal, cfg.map.area_margin_m)

    stats = RunStats()
    stats.start_at(snap.ego.x, snap.ego.y)
    xy = [(snap.ego.x, snap.ego.y)]
    speeds = [v]
    writer = RowWriter(out / f"{pre}steps.csv", STEP_COLUMNS)
    reason, error = "end_time", ""
    best_d = math.hypot(goal[0] - snap.ego.x, goal[1] - snap.ego.y)
    best_t = snap.time_s
    end_s = scn.end_s if scn.end_s is not None else math.inf
    if cfg.run.max_sim_time_s > 0:
        end_s = min(end_s, snap.time_s + cfg.run.max_sim_time_s)
    t = snap.time_s
    try:
        while True:
            d_goal = math.hypot(goal[0] - snap.ego.x, goal[1] - snap.ego.y)
            if d_goal <= cfg.planner.goal_tolerance_m:
                reason = "goal"
                scene.remove_ego()
                break
            if t + dt > end_s + 1e-9:
                reason = "end_time"
                break
            t0 = time.perf_counter()
            cmd = ctrl.step(snap)
            compute_ms = 1e3 * (time.perf_counter() - t0)
            scene.command(cmd)
            be.step(b)
            scene.update_static()
            t = conn.simulation.getTime() - dt   # FCD's label for the state after the step
            acc = (cmd.v - v) / dt
            v, w = cmd.v, cmd.w
            ro = rules.update(t, *scene.ego_pose(), v)   # rules hook
            snap = scene.snapshot(t, v, w, acc, goal, dt, ro.speed_limit_mps, ro.virtual)
            red_violations += ro.red_crossings
            speed_excess = max(speed_excess, v - ro.lane_limit_mps)
            e = snap.ego
            clear, hits = exact_clearance(snap.static, snap.moving, (e.x, e.y, e.yaw), e.length, e.width)
            sumo_hits = scene.sumo_collisions()
            tr = cmd.trace
            stats.add(e.x, e.y, clear, compute_ms, tr.dense, bool(tr.extra.get("adapted")), v, bool(sumo_hits),
                      tr.replanned)
            xy.append((e.x, e.y))
            speeds.append(v)
            writer.write(dict(
                time_s=t, x_m=e.x, y_m=e.y, yaw_rad=e.yaw, speed_mps=v, yaw_rate_radps=w,
                w_heading=tr.weights[0], w_clearance=tr.weights[1], w_speed=tr.weights[2], dense=tr.dense,
                n_obstacles=snap.static.n + snap.moving.n, min_clearance_m=clear, compute_ms=compute_ms,
                cmd_x_m=cmd.x, cmd_y_m=cmd.y, cmd_yaw_rad=cmd.yaw, n_sensed=tr.n_sensed, gap_m=tr.gap_m,
                gap_passable=tr.gap_passable, reward=tr.reward, adapted=bool(tr.extra.get("adapted")),
                n_candidates=tr.n_candidates, n_admissible=tr.n_admissible, braking=tr.braking,
                oscillation=tr.oscillation, replanned=tr.replanned, n_moving=snap.moving.n,
                collision=";".join(hits), sumo_collision=";".join(sumo_hits),
                target_x_m=tr.target[0], target_y_m=tr.target[1],
                dist_to_goal_m=math.hypot(goal[0] - e.x, goal[1] - e.y)))
            if hits:
                reason = "collision"
                log.warning("collision at t=%.1f s with %s", t, ", ".join(hits))
                scene.place(e.x, e.y, e.yaw, 0.0)   # the ego stops where it is ...
                be.step(b)                         # ... and the move is applied: libsumo keeps a move
                v = 0.0                            # still pending at close into the next simulation
                break
            d_now = math.hypot(goal[0] - e.x, goal[1] - e.y)
            if d_now < best_d - cfg.run.stuck_progress_m:
                best_d, best_t = d_now, t
            elif t - best_t >= cfg.run.stuck_time_s:
                reason = "stuck"
                break
    except (SimulationError, OutputError, EgoNotFoundError) as exc:
        reason, error = "error", str(exc)
    finally:
        writer.close()

    s = stats.summary()
    summary = dict(
        scenario=scn.name, planner=cfg.planner.local_planner, global_planner=cfg.planner.global_planner,
        weights=cfg.dwa.weights, seed=opts.seed, reached_goal=reason == "goal", collision=reason == "collision",
        stuck=reason == "stuck", end_reason=reason, sim_time_s=stats.steps * dt,
        oscillations=ctrl.guard.events,
        route_length_m=ctrl.first_route.length_m if ctrl.first_route else math.nan,
        aco_best_iteration=ctrl.first_route.best_iteration if ctrl.first_route else 0,
        wall_time_s=time.perf_counter() - wall0, red_light_violations=red_violations,
        speed_excess_max_mps=max(speed_excess, 0.0) if math.isfinite(speed_excess) else math.nan, **s)
    try:
        write_summary(out / f"{pre}summary.csv", summary)
    except OutputError as exc:
        error = error or str(exc)
        reason = "error"
    if opts.plot:
        try:
            title = (f"{scn.name}: {cfg.planner.local_planner}"
                     + (f" ({cfg.dwa.weights} weights)" if cfg.planner.local_planner == "dwa" else "")
                     + f", {cfg.planner.global_planner} route, seed {opts.seed} -- {reason}, {stats.steps} steps")
            plot_run(out / f"{pre}trajectory.png", area, scene.static(), np.asarray(xy), np.asarray(speeds),
                     ctrl.first_route.waypoints if ctrl.first_route else None, (sx, sy), goal, title, bbox)
        except (OSError, ValueError) as exc:
            log.warning("trajectory.png not written: %s", exc)
    code = 0 if reason == "goal" else 1
    return RunResult(summary, out, code, error)


__all__ = ["RunOptions", "RunResult", "run_scenario", "SumoAcodwaError"]
