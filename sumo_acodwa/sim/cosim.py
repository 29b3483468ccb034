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

import hashlib
import json
import logging
import math
import re
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from sumo_acodwa.config import Config
from sumo_acodwa.errors import EgoNotFoundError, GoalError, InputError, OutputError, SimulationError, SumoAcodwaError
from sumo_acodwa.metrics.plot import plot_run
from sumo_acodwa.metrics.records import STEP_COLUMNS, RowWriter, RunStats, write_summary, write_text_atomic
from sumo_acodwa.paramdoc import differences, documented_toml
from sumo_acodwa.planning.controller import Controller, planning_bbox
from sumo_acodwa.planning.lanes import LaneMap
from sumo_acodwa.scenario.files import Scenario, read_scenario
from sumo_acodwa.sim import backend as be
from sumo_acodwa.sim.rules import Rules
from sumo_acodwa.sim.scene import Scene, drivable_area, exact_clearance, lane_map, read_net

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
    force: bool = False            # overwrite a finished run (one with summary.csv)
    sumo_warnings: bool = False    # show SUMO's lane-based collision warnings about the ego


@dataclass
class RunResult:
    summary: dict[str, Any]
    out_dir: Path
    exit_code: int
    error: str = ""
    hidden_sumo_warnings: int = 0  # SUMO lane-based collision warnings about the ego not shown


# The parts of the configuration the folder name spells out; any other difference is a hash.
_NAMED = ("planner.local_planner", "planner.global_planner", "dwa.weights")


def default_out_dir(scn_name: str, cfg: Config, seed: int, extra: dict[str, Any] | None = None) -> Path:
    """``runs/<scenario>-<planner>[-<weights>][-<global planner>][-<hash>]-<seed>``.

    The weight set is named for ``dwa`` always and for ``aco-dwa`` (its fallback) when
    not the default; the global planner when not ``aco``. Every other parameter that
    differs from the defaults, and ``extra`` (goal, ego, SUMO options), goes into an
    8-digit hash, so runs that differ never share a folder.
    """
    planner = cfg.planner.local_planner
    if planner == "dwa" or cfg.dwa.weights != "default":
        planner += f"-{cfg.dwa.weights}"
    if cfg.planner.global_planner != "aco":
        planner += f"-{cfg.planner.global_planner}"
    rest = {k: v for k, v in differences(cfg).items() if k not in _NAMED}
    rest.update({k: v for k, v in (extra or {}).items() if v})
    if rest:
        blob = json.dumps(sorted((k, repr(v)) for k, v in rest.items()))
        planner += "-" + hashlib.sha1(blob.encode()).hexdigest()[:8]
    return Path("runs") / f"{scn_name}-{planner}-{seed}"


def prepare_out_dir(path: Path, prefix: str = "", force: bool = False) -> list[Path]:
    """Create the output folder (and the folder an ``--output-prefix`` like ``sub/3.`` names) and
    prove it writable; refuse a folder that holds a finished run unless ``force`` (bad input: exit 2).
    Returns the folders it created, deepest first (to remove them if SUMO does not start)."""
    if path.exists() and not path.is_dir():
        raise InputError(f"output folder {path} is a file, not a folder; give --out a folder")
    done = path / f"{prefix}summary.csv"
    if done.exists() and not force:
        raise InputError(f"{done} exists: {path} holds a finished run; add --force to overwrite it, "
                         "or give another --out")
    target = (path / f"{prefix}x").parent
    created = [p for p in (target, *target.parents) if not p.exists()]
    try:
        target.mkdir(parents=True, exist_ok=True)
        probe = target / ".write-test"
        probe.write_text("ok")
        probe.unlink()
    except OSError as exc:
        raise InputError(f"output directory {path} is not writable: {exc.strerror or exc}") from None
    return created


# SUMO options that name an output file (sumo --help: every *-output, *.output, netstate-dump, logs)
_OUTPUT_OPTION = re.compile(r"^(--[a-z0-9.-]*(-output|\.output)|--netstate-dump|--log|-l|--message-log|--error-log)$")


def place_sumo_outputs(args: list[str], out: Path, prefix: str = "") -> list[str]:
    """``args`` with every relative SUMO output path moved into ``out`` (SUMO would write it into
    the current folder); SUMO's ``--output-prefix`` then applies to the file name as usual. The
    folder each output lands in is created (SUMO does not create folders)."""
    res: list[str] = []
    i = 0
    while i < len(args):
        name, eq, val = args[i].partition("=")
        if _OUTPUT_OPTION.match(name) and (eq or i + 1 < len(args)):
            raw = val if eq else args[i + 1]
            placed = raw if raw.lower() in ("nul", "/dev/null") or Path(raw).is_absolute() else str(out / raw)
            final = Path(placed).parent / f"{prefix}{Path(placed).name}"
            if placed != raw or prefix:
                try:
                    final.parent.mkdir(parents=True, exist_ok=True)
                except OSError as exc:
                    raise InputError(f"{name} {raw}: folder {final.parent} cannot be created: "
                                     f"{exc.strerror or exc}") from None
            res += [f"{name}={placed}"] if eq else [name, placed]
            i += 1 if eq else 2
            continue
        res.append(args[i])
        i += 1
    return res


def planner_label(cfg: Config) -> str:
    """``aco-dwa (aco route)``, ``dwa with weights fig1_high (astar route)``: what drove the ego."""
    p = cfg.planner.local_planner
    if p == "dwa":
        p += f" with weights {cfg.dwa.weights}"
    elif cfg.dwa.weights != "default":
        p += f" (fallback weights {cfg.dwa.weights})"
    return f"{p} ({cfg.planner.global_planner} route)"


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


def start_pose_param(scn: Scenario) -> tuple[float, float, float] | None:
    """The ego's ``start`` param (X,Y[,SUMO angle]) as x, y [m] and ENU yaw [rad] (nan if no angle)."""
    start = scn.ego.point_param("start", 2)
    if start is None:
        return None
    return start[0], start[1], math.radians(90.0 - start[2]) if len(start) == 3 else math.nan


def start_pose(scn: Scenario, scene: Scene) -> tuple[float, float, float]:
    """The ego's start: its ``start`` param (X,Y[,SUMO angle]), else where SUMO put it; yaw ENU [rad]."""
    start = scn.ego.point_param("start", 2)
    if start is None:
        return scene.ego_pose()
    yaw = math.radians(90.0 - start[2]) if len(start) == 3 else scene.ego_pose()[2]
    return start[0], start[1], yaw


def run_scenario(opts: RunOptions, cfg: Config) -> RunResult:
    """Run one scenario end to end; raises InputError for bad input before anything runs.

    ``config.toml`` is written once SUMO has started; if SUMO refuses the scenario,
    or the run is refused before its first step, the folders and files this call
    created are removed again (no half folder that looks like a run)."""
    scn = read_scenario(opts.scenario, opts.ego_id)
    extra = {"goal": opts.goal, "ego": opts.ego_id if opts.ego_id != "ego" else None, "sumo": opts.sumo_args}
    out = opts.out_dir or default_out_dir(scn.name, cfg, opts.seed, extra)
    pre = opts.output_prefix
    created = prepare_out_dir(out, pre, opts.force)
    written: list[Path] = []
    try:
        args = ["-c", str(scn.cfg), *be.SUMO_DEFAULTS, "--seed", str(opts.seed)]
        if pre:
            args += ["--output-prefix", pre]
        args += place_sumo_outputs(list(opts.sumo_args), out, pre)
        b = be.start(args, opts.gui, opts.traci, hide_collisions_of=None if opts.sumo_warnings else opts.ego_id)
    except InputError:
        _remove(written, created)
        raise
    try:
        old = out / f"{pre}summary.csv"
        if old.exists():   # --force: the old run's summary must not outlive it
            old.unlink()
        written.append(out / f"{pre}config.toml")
        try:
            write_text_atomic(written[-1], documented_toml(
                cfg, header=f"sumo_acodwa run of {scn.cfg}\nseed {opts.seed}; every parameter, resolved "
                            "(the comment above each says what it is; python -m sumo_acodwa params lists them)"))
        except OSError as exc:
            raise OutputError(f"cannot write {written[-1]}: {exc.strerror or exc}") from None
        res = _run(b, scn, opts, cfg, out)
    except InputError:
        if not (out / f"{pre}steps.csv").exists():
            _remove(written, created)
        raise
    finally:
        b.close()
    res.hidden_sumo_warnings = b.hidden_warnings
    return res


def run_lane_map(net: Any, route_edges: list[str], area: Any, plan_box: tuple[float, float, float, float] | None,
                 start: tuple[float, float], goal: tuple[float, float], cfg: Config) -> LaneMap | None:
    """The lane map of the run's planning box (the controller's: ``plan_box``, else the area's bounds cut
    to start and goal plus ``map.area_margin_m``), grown by a metre; None when both lane costs are 0."""
    if cfg.planner.wrong_way_cost <= 0.0 and cfg.planner.off_route_cost <= 0.0:
        return None
    x0, y0, x1, y1 = plan_box or planning_bbox(area.bounds(), start, goal, cfg.map.area_margin_m)
    t0 = time.perf_counter()
    lanes = lane_map(net, route_edges, (x0 - 1.0, y0 - 1.0, x1 + 1.0, y1 + 1.0))
    log.info("lane map %d x %d cells (%.0f%% on lanes) in %.2f s", lanes.spec.nx, lanes.spec.ny,
             100.0 * float(lanes.lane.mean()), time.perf_counter() - t0)
    return lanes


def _remove(files: list[Path], folders: list[Path]) -> None:
    """Remove what a refused run created: its files, then its folders if empty (deepest first)."""
    for f in files:
        try:
            f.unlink()
        except OSError:
            pass
    for d in folders:
        try:
            d.rmdir()
        except OSError:
            pass


def _run(b: be.Backend, scn: Scenario, opts: RunOptions, cfg: Config, out: Path) -> RunResult:
    conn = b.conn
    pre = opts.output_prefix
    wall0 = time.perf_counter()
    wait_for_ego(b, scn, opts.ego_id)
    dt = float(conn.simulation.getDeltaT())
    net = read_net(scn.net)
    route_edges = list(conn.vehicle.getRoute(opts.ego_id))
    goal = opts.goal or scn.ego.point_param("goal", 2)
    if goal is None:
        goal = route_end(conn, net, opts.ego_id)
    goal = (float(goal[0]), float(goal[1]))
    # the planning area follows the ego's SUMO route (its edges, their neighbours, a margin), so a
    # long city route costs in proportion to its length; the whole network if start or goal lie off it
    area = drivable_area(scn.net, net, route_edges=route_edges, margin_m=cfg.map.area_margin_m)
    plan_box: tuple[float, float, float, float] | None = area.bounds()
    sx, sy, syaw = start_pose_param(scn) or (math.nan, math.nan, math.nan)
    if not bool(area.contains(np.array([goal]))[0]) or (math.isfinite(sx) and
                                                        not bool(area.contains(np.array([[sx, sy]]))[0])):
        log.info("start or goal off the route's corridor: planning on the whole network")
        area, plan_box = drivable_area(scn.net, net), None
    scene = Scene(b, opts.ego_id, area, cfg.run.context_radius_m)
    # rules hook: the route as SUMO has it now (moveToXY off the lanes may replace it later)
    rules = Rules(conn, net, opts.ego_id, route_edges, cfg, scene.length)
    sx, sy, syaw = start_pose(scn, scene)
    if not bool(area.contains(np.array([[sx, sy]]))[0]):
        raise GoalError(f"start ({sx:.2f}, {sy:.2f}) of {opts.ego_id!r} is off the drivable area")
    scene.lanes = run_lane_map(net, route_edges, area, plan_box, (sx, sy), goal, cfg)
    v = float(conn.vehicle.getSpeed(opts.ego_id))
    w = acc = 0.0
    scene.place(sx, sy, syaw, v)
    be.step(b)
    scene.update_static()

    ctrl = Controller(cfg, np.random.default_rng(opts.seed), plan_box)
    ro = rules.update(conn.simulation.getTime() - dt, *scene.ego_pose(), v)   # rules hook
    snap = scene.snapshot(conn.simulation.getTime() - dt, v, w, acc, goal, dt, ro.speed_limit_mps, ro.virtual)
    red_violations, speed_excess = 0, -math.inf   # rules hook: measured over the steps
    ctrl.prepare(snap)  # GoalError / NoPathError: bad input, nothing has run yet
    bbox = ctrl.plan_box

    stats = RunStats()
    stats.start_at(snap.ego.x, snap.ego.y)
    routes = [ctrl.route.waypoints] if ctrl.route is not None else []   # every route, for the plot
    tracks: dict[str, list] = {}                                           # moving vehicles' centres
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
            if tr.replanned and ctrl.route is not None:
                routes.append(ctrl.route.waypoints)
            for vid, c in zip(snap.moving.ids, snap.moving.centre):
                tracks.setdefault(vid, []).append(c)
            writer.write(dict(
                time_s=t, x_m=e.x, y_m=e.y, yaw_rad=e.yaw, speed_mps=v, yaw_rate_radps=w,
                w_heading=tr.weights[0], w_clearance=tr.weights[1], w_speed=tr.weights[2], dense=tr.dense,
                n_obstacles=snap.static.n + snap.moving.n, min_clearance_m=clear, compute_ms=compute_ms,
                cmd_x_m=cmd.x, cmd_y_m=cmd.y, cmd_yaw_rad=cmd.yaw, n_sensed=tr.n_sensed, gap_m=tr.gap_m,
                gap_passable=tr.gap_passable, reward=tr.reward, adapted=bool(tr.extra.get("adapted")),
                n_candidates=tr.n_candidates, n_admissible=tr.n_admissible, braking=tr.braking,
                oscillation=tr.oscillation, replanned=tr.replanned, n_moving=snap.moving.n,
                collision=";".join(hits), sumo_collision=";".join(sumo_hits),
                target_x_m=tr.target[0], target_y_m=tr.target[1], recovery=tr.extra.get("recovery", ""), rule_holds=";".join(ro.holds),
                dist_to_goal_m=math.hypot(goal[0] - e.x, goal[1] - e.y)))
            if hits:
                reason = "collision"
                log.warning("collision at t=%.1f s with %s", t, ", ".join(hits))
                scene.place(e.x, e.y, e.yaw, 0.0)   # the ego stops where it is ...
                be.step(b)                         # ... and the move is applied: libsumo keeps a move
                v = 0.0                            # still pending at close into the next simulation
                break
            d_now = math.hypot(goal[0] - e.x, goal[1] - e.y)
            if d_now < best_d - cfg.run.stuck_progress_m or ro.holds:
                # waiting at a red light or for a car with priority is not being stuck
                best_d, best_t = min(best_d, d_now), t
            elif t - best_t >= cfg.run.stuck_time_s or ctrl.recovery.state == "gave_up":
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
        oscillations=ctrl.guard.events, recoveries=ctrl.recovery.attempts,
        recovery_detail=(f"{ctrl.recovery.state}: {ctrl.recovery.reason}" if ctrl.recovery.reason
                         else ctrl.recovery.state),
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
            title = (f"{scn.name}: {planner_label(cfg)}, seed {opts.seed} -- {reason}, {stats.steps} steps"
                     + (f", {len(routes) - 1} replans" if len(routes) > 1 else ""))
            plot_run(out / f"{pre}trajectory.png", area, scene.static(), np.asarray(xy), np.asarray(speeds),
                     routes, (sx, sy), goal, title, bbox,
                     tracks={k: np.asarray(t) for k, t in tracks.items()})
        except (OSError, ValueError) as exc:
            log.warning("trajectory.png not written: %s", exc)
    code = 0 if reason == "goal" else 1
    return RunResult(summary, out, code, error)


__all__ = ["RunOptions", "RunResult", "run_scenario", "SumoAcodwaError"]
