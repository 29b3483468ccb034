"""The co-simulation step loop: SUMO -> scene -> controller -> scene (moveToXY) -> metrics.

:func:`run_scenario` runs one scenario to its end and writes, in the output
directory: ``config.toml`` (the resolved parameters, first), ``steps.csv``
(one flushed row per control step), ``summary.csv`` (one row) and
``trajectory.png``. A run ends at the goal (the ego is removed there), on a
collision by the project's exact geometry (the ego is stopped), when stuck
(no progress for ``run.stuck_time_s``), at SUMO's end time, or when SUMO
fails; whatever has been written stays.

With a fleet (``--automate TYPE[=SHARE]``, or a ``<flow>`` whose vehicles are marked
``<param key="acodwa" value="1"/>`` on the flow or its vType; sim/fleet.py) every automated
vehicle gets its agent as it departs, the run goes on to the scenario's end (SUMO's end time, or
no vehicle left), and the outputs are long: one ``steps.csv`` with an ``ego_id`` column, one
``summary.csv`` row per agent, ``traffic.csv`` (every vehicle's trip from SUMO's tripinfo output,
``tripinfo.xml`` in the run folder) and no trajectory pictures.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import logging
import math
import os
import re
import sys
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from sumo_acodwa.config import Config
from sumo_acodwa.errors import (
    EgoNotFoundError,
    InputError,
    OutputError,
    ScenarioError,
    SimulationError,
    SumoAcodwaError,
)
from sumo_acodwa.metrics.plot import Painter, run_job
from sumo_acodwa.metrics.records import RowWriter, write_summaries, write_text_atomic
from sumo_acodwa.paramdoc import differences, documented_toml
from sumo_acodwa.scenario.files import EgoSpec, Scenario, automated_vehicles, fleet_sources, read_scenario
from sumo_acodwa.sim import backend as be
from sumo_acodwa.sim.agent import VEHICLE_LEFT, EgoAgent, route_end, run_lane_map  # noqa: F401 - route_end, run_lane_map: API
from sumo_acodwa.sim.fleet import Fleet
from sumo_acodwa.sim.scene import Scene, moves_pending
from sumo_acodwa.sim.status import StatusLine
from sumo_acodwa.warmup import ensure_compiled

log = logging.getLogger(__name__)


@dataclass
class RunOptions:
    """How to run one scenario (everything the CLI's run command takes)."""

    scenario: Path
    out_dir: Path | None = None
    ego_id: str = ""               # one id, several separated by commas (one agent each), or "": the
                                   # vehicles marked <param key="acodwa" value="1"/>, else "ego"
    goal: tuple[float, float] | None = None
    seed: int = 42
    gui: bool = False
    output_prefix: str = ""
    sumo_args: list[str] = field(default_factory=list)
    plot: bool = True
    traci: bool = False
    force: bool = False            # overwrite a finished run (one with summary.csv)
    sumo_warnings: bool = False    # show SUMO's lane-based collision warnings about the ego
    progress: bool = False         # a status line every few simulated seconds on stderr (sim/status.py)
    automate: dict[str, float] = field(default_factory=dict)   # --automate: {vType: share} (a fleet run)


@dataclass
class RunResult:
    summary: dict[str, Any]
    out_dir: Path
    exit_code: int
    error: str = ""
    hidden_sumo_warnings: int = 0  # SUMO lane-based collision warnings about the ego not shown
    summaries: list[dict[str, Any]] = field(default_factory=list)   # one per ego (summary: the first)
    vclass: dict[str, str] = field(default_factory=dict)   # a fleet run: {vType: vClass} of the vehicles seen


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
    digest = folder_hash(cfg, extra)[1]
    if digest:
        planner += "-" + digest
    return Path("runs") / f"{scn_name}-{planner}-{seed}"


def folder_hash(cfg: Config, extra: dict[str, Any] | None = None) -> tuple[dict[str, Any], str]:
    """What the default folder's hash stands for (every parameter that differs from the defaults but
    those the name spells out, and ``extra``'s set values) and the 8-digit hash ("" when nothing does)."""
    rest = {k: v for k, v in differences(cfg).items() if k not in _NAMED}
    rest.update({k: v for k, v in (extra or {}).items() if v})
    if not rest:
        return rest, ""
    blob = json.dumps(sorted((k, repr(v)) for k, v in rest.items()))
    return rest, hashlib.sha1(blob.encode()).hexdigest()[:8]


def hash_note(cfg: Config, extra: dict[str, Any] | None = None) -> str:
    """config.toml's line on the folder hash: which settings differ from the defaults beyond the planner
    names the folder spells out (``--goal``, ``--ego`` or several marked egos, SUMO options, parameters)."""
    rest, digest = folder_hash(cfg, extra)
    if not digest:
        return "folder hash: none (no setting beyond the planner names in the folder differs from the defaults)"

    def show(key: str, value: Any) -> str:
        if key == "goal":
            return f"--goal {value[0]:g},{value[1]:g}"
        if key == "ego":
            return f"egos {value}"
        if key == "sumo":
            return "SUMO options " + " ".join(map(str, value))
        return f"{key} = {value!r}"

    what = "; ".join(show(k, v) for k, v in sorted(rest.items()))
    return f"folder hash {digest} (in the default folder name) stands for what differs from the defaults: {what}"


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
    # the prefix's folder, ".." resolved as the system will (``okout/../sub`` needs okout too)
    target = Path(os.path.normpath(path / f"{prefix}x")).parent
    folders = (Path(os.path.normpath(path)), target)
    created = sorted({p for f in folders for p in (f, *f.parents) if not p.exists()}, key=lambda p: -len(p.parts))
    try:
        for f in folders:
            f.mkdir(parents=True, exist_ok=True)
        # a name of this process's own: runs started side by side into one folder (runSeeds.py --threads)
        # would otherwise remove each other's probe and each report the folder unwritable
        fd, probe = tempfile.mkstemp(prefix=".write-test.", dir=target)
        os.close(fd)
        os.unlink(probe)
    except OSError as exc:
        _remove([], created)    # a refused run leaves no empty folder behind
        what = f"--output-prefix {prefix!r}: " if prefix and target != folders[0] else ""
        blocker = next((p for f in folders for p in (f, *f.parents) if p.exists() and not p.is_dir()), None)
        if blocker is not None:
            raise InputError(f"{what}{blocker} is a file, not a folder") from None
        raise InputError(f"{what}output directory {target} is not writable: {exc.strerror or exc}") from None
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


def wait_for_ego(b: be.Backend, scn: Scenario, ego: str) -> None:
    """Step SUMO until the ego is in the simulation (an error if it never comes)."""
    limit = scn.ego.depart_s + 60.0
    while ego not in b.conn.vehicle.getIDList():
        if b.conn.simulation.getTime() > limit or b.conn.simulation.getMinExpectedNumber() == 0:
            raise EgoNotFoundError(f"vehicle {ego!r} never entered the simulation (depart {scn.ego.depart_s:g} s)")
        be.step(b)


def start_pose_param(scn: Scenario | EgoSpec) -> tuple[float, float, float] | None:
    """The ego's ``start`` param (X,Y[,SUMO angle]) as x, y [m] and ENU yaw [rad] (nan if no angle)."""
    start = (scn.ego if isinstance(scn, Scenario) else scn).point_param("start", 2)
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


def ego_ids(opts: RunOptions) -> list[str]:
    """The egos of a run: ``opts.ego_id`` split at commas; "" means every vehicle of the scenario
    marked ``<param key="acodwa" value="1"/>`` (itself or its vType), else the vehicle ``ego``."""
    if not opts.ego_id.strip():
        try:
            return automated_vehicles(opts.scenario) or ["ego"]
        except ScenarioError:
            return ["ego"]       # read_scenario says what is wrong with the scenario
    ids = [e.strip() for e in opts.ego_id.split(",")]
    if not all(ids) or len(set(ids)) != len(ids):
        raise InputError(f"--ego {opts.ego_id!r}: give distinct vehicle ids separated by commas")
    return ids


def fleet_run(opts: RunOptions) -> bool:
    """Whether the run's egos come from a fleet (sim/fleet.py): ``--automate``, or (without ``--ego``)
    a flow whose vehicles are marked for the planner."""
    if opts.automate:
        return True
    if opts.ego_id.strip():
        return False
    try:
        return bool(fleet_sources(opts.scenario)[0])
    except ScenarioError:
        return False     # read_scenario says what is wrong with the scenario


def run_scenario(opts: RunOptions, cfg: Config) -> RunResult:
    """Run one scenario end to end; raises InputError for bad input before anything runs.

    ``config.toml`` is written once SUMO has started; if SUMO refuses the scenario,
    or the run is refused before its first step, the folders and files this call
    created are removed again (no half folder that looks like a run)."""
    fleet = fleet_run(opts)
    if fleet:
        if opts.ego_id.strip():
            raise InputError("--ego and --automate: a fleet's egos are the vehicles it automates; give one of them")
        if opts.goal is not None:
            raise InputError("--goal names one goal, and a fleet has many egos; give each its goal param")
        scn = read_scenario(opts.scenario, None)
        types = fleet_sources(opts.scenario)[1]
        unknown = sorted(set(opts.automate) - types)
        if unknown:
            raise InputError(f"--automate {unknown[0]}: no vType {unknown[0]!r} in the scenario's route and "
                             f"additional files (vTypes: {', '.join(sorted(types))})")
        ids: list[str] = []
        egos: list[EgoSpec] = []
    else:
        ids = ego_ids(opts)
        scn = read_scenario(opts.scenario, ids[0])
        egos = [scn.ego] + [read_scenario(opts.scenario, e).ego for e in ids[1:]]
    if len(egos) > 1 and opts.goal is not None:
        raise InputError(f"--goal names one goal, and there are {len(egos)} egos; give each its goal param")
    ego_key = ",".join(ids)
    extra = {"goal": opts.goal, "ego": ego_key if ego_key != "ego" else None, "sumo": opts.sumo_args,
             "automate": sorted(opts.automate.items())}
    out = opts.out_dir or default_out_dir(scn.name, cfg, opts.seed, extra)
    pre = opts.output_prefix
    created = prepare_out_dir(out, pre, opts.force)
    # the input is good: on a cold numba cache, compile the kernels now, on every core, not mid-run
    ensure_compiled(say=lambda line: print(line, file=sys.stderr, flush=True))
    written: list[Path] = []
    try:
        args = ["-c", str(scn.cfg), *be.SUMO_DEFAULTS, "--seed", str(opts.seed)]
        if pre:
            args += ["--output-prefix", pre]
        sumo_args = list(opts.sumo_args)
        if fleet and not any(a.split("=")[0] == "--tripinfo-output" for a in sumo_args):
            sumo_args += ["--tripinfo-output", TRIPINFO, "--tripinfo-output.write-unfinished", "true"]
        args += place_sumo_outputs(sumo_args, out, pre)
        hide: list[str] | set[str] = set() if fleet else ids
        b = be.start(args, opts.gui, opts.traci, hide_collisions_of=None if opts.sumo_warnings else hide)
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
                            "(the comment above each says what it is; python -m sumo_acodwa params lists them)\n"
                            + hash_note(cfg, extra)))
        except OSError as exc:
            raise OutputError(f"cannot write {written[-1]}: {exc.strerror or exc}") from None
        res = _run_fleet(b, scn, opts, cfg, out, hide) if fleet else _run(b, scn, egos, opts, cfg, out)
    except InputError:
        if not any((out / f"{pre}steps.{e.id}.csv").exists() for e in egos) and not (out / f"{pre}steps.csv").exists():
            _remove(written, created)
        raise
    finally:
        b.close()
    res.hidden_sumo_warnings = b.hidden_warnings
    if fleet:
        _write_traffic(res, opts, out)
    return res


def _remove(files: list[Path], folders: list[Path]) -> None:
    """Remove what a refused run created: its files, then its folders if empty (deepest first)."""
    for f in files:
        with contextlib.suppress(OSError):
            f.unlink()
    for d in folders:
        with contextlib.suppress(OSError):
            d.rmdir()


def _end_time(b: be.Backend, scn: Scenario) -> float:
    """The run's end [s]: SUMO's own ``--end`` as it started (the .sumocfg's, or one given after ``--``,
    which overrides it), else the .sumocfg's, else none."""
    end = float(b.conn.simulation.getEndTime())   # -1: no end set
    if end >= 0.0:
        return end
    return scn.end_s if scn.end_s is not None else math.inf


def _run(b: be.Backend, scn: Scenario, egos: list[EgoSpec], opts: RunOptions, cfg: Config, out: Path) -> RunResult:
    """The run: every ego's :class:`EgoAgent`, the loop, the summaries and pictures."""
    pre = opts.output_prefix
    multi = len(egos) > 1
    end_s = _end_time(b, scn)
    agents = [EgoAgent(b, e.id, goal=opts.goal or e.point_param("goal", 2), config=cfg, seed=opts.seed,
                       start=start_pose_param(e), end_time_s=end_s, scenario=scn.name, net_file=scn.net,
                       draw=opts.gui, steps_csv=out / (f"{pre}steps.{e.id}.csv" if multi else f"{pre}steps.csv"))
              for e in egos]
    painter = Painter.start() if opts.plot else None   # imports matplotlib beside the run
    try:
        return _loop(b, agents, egos, opts, cfg, out, scn.name, painter)
    finally:
        if painter is not None:
            painter.close()


def _loop(b: be.Backend, agents: list[EgoAgent], egos: list[EgoSpec], opts: RunOptions, cfg: Config, out: Path,
          name: str, painter: Painter | None) -> RunResult:
    """Every ego's agent steps, then SUMO does, until every agent is done; then the summaries and
    (``painter``) the pictures."""
    conn = b.conn
    pre = opts.output_prefix
    multi = len(egos) > 1
    status = StatusLine(enabled=opts.progress)
    try:
        while True:
            for a in agents:
                a.step()
            if all(a.done for a in agents):
                break
            for a, e in zip(agents, egos):
                if a.waiting and (conn.simulation.getTime() > e.depart_s + 60.0
                                  or conn.simulation.getMinExpectedNumber() == 0):
                    raise EgoNotFoundError(f"vehicle {e.id!r} never entered the simulation (depart {e.depart_s:g} s)")
            be.step(b)
            status.update(conn.simulation.getTime(), agents)
        if moves_pending(conn):
            be.step(b)   # the last moves are applied: libsumo keeps a move still pending at close
                         # into the next simulation (sim/scene.py, moves_pending)
    except SimulationError as exc:
        for a in agents:
            a.abort(str(exc))
    finally:
        for a in agents:
            a.close()

    summaries = [a.summary() for a in agents]
    error = next((a.error for a in agents if a.error), "")
    try:
        write_summaries(out / f"{pre}summary.csv", summaries)
    except OutputError as exc:
        error = error or str(exc)
        for s in summaries:
            s["end_reason"] = "error"
    if painter is not None:
        jobs = [_plot_job(a, out / (f"{pre}trajectory.{a.ego_id}.png" if multi else f"{pre}trajectory.png"), cfg,
                          opts, name + (f" {a.ego_id}" if multi else "")) for a in agents]
        painter.draw([j for j in jobs if j is not None])
    code = 0 if all(s["end_reason"] == "goal" for s in summaries) else 1
    return RunResult(summaries[0], out, code, error, summaries=summaries)


#: SUMO's tripinfo output of a fleet run, in the run folder (unless the run names its own)
TRIPINFO = "tripinfo.xml"

#: traffic.csv: one row per vehicle, from SUMO's tripinfo output (docs/outputs.md)
TRAFFIC_COLUMNS = ["id", "vtype", "vclass", "automated", "depart_s", "arrival_s", "finished", "route_length_m",
                   "duration_s", "time_loss_s", "waiting_time_s", "waiting_count", "stop_time_s", "vaporized"]


def _run_fleet(b: be.Backend, scn: Scenario, opts: RunOptions, cfg: Config, out: Path,
               hide: list[str] | set[str]) -> RunResult:
    """A fleet run: agents as automated vehicles depart, until the scenario's end (SUMO's end time,
    or no vehicle left); one long steps.csv, one summary row per agent."""
    pre = opts.output_prefix
    conn = b.conn
    end_s = _end_time(b, scn)
    fleet = Fleet(b, cfg, opts.seed, automate=opts.automate, end_time_s=end_s, steps_csv=out / f"{pre}steps.csv",
                  scenario=scn.name, net_file=scn.net, draw=opts.gui)
    try:
        while True:
            fleet.step()
            if isinstance(hide, set):
                hide.update(fleet.active)
            if fleet.done or conn.simulation.getTime() >= end_s - 1e-9:
                break
            be.step(b)
        if moves_pending(conn):
            be.step(b)   # as _loop: the agents still driving at the end time have moved in this step
    except SimulationError as exc:
        fleet.abort(str(exc))
    finally:
        fleet.close()
    summaries = fleet.summaries()
    error = next((a.error for a in fleet.agents if a.error), "")
    try:
        write_summaries(out / f"{pre}summary.csv", summaries)
    except OutputError as exc:
        error = error or str(exc)
    code = 0 if all(s["end_reason"] == "goal" for s in summaries) and not error else 1
    first = summaries[0] if summaries else {"scenario": scn.name, "ego": "", "end_reason": "no automated vehicle",
                                            "seed": opts.seed, "steps": 0, "sim_time_s": 0.0}
    return RunResult(first, out, code, error, summaries=summaries, vclass=fleet.vclass)


def tripinfo_rows(path: Path, automated: set[str], vclass: dict[str, str] | None = None) -> list[dict[str, Any]]:
    """SUMO's tripinfo output as traffic.csv rows (TRAFFIC_COLUMNS); ``automated``: the fleet's egos;
    ``vclass``: {vType: vClass} (tripinfo does not say)."""
    rows = []
    for el in ET.parse(path).getroot().iter("tripinfo"):
        g = el.get
        arrival = float(g("arrival", "-1"))
        rows.append(dict(
            id=g("id", ""), vtype=g("vType", ""), vclass=(vclass or {}).get(g("vType", ""), ""),
            automated=g("id", "") in automated, depart_s=float(g("depart", "nan")),
            arrival_s=arrival if arrival >= 0 else math.nan, finished=arrival >= 0,
            route_length_m=float(g("routeLength", "nan")), duration_s=float(g("duration", "nan")),
            time_loss_s=float(g("timeLoss", "nan")), waiting_time_s=float(g("waitingTime", "nan")),
            waiting_count=int(float(g("waitingCount", "0"))), stop_time_s=float(g("stopTime", "nan")),
            vaporized=g("vaporized", "")))
    return rows


def _write_traffic(res: RunResult, opts: RunOptions, out: Path) -> None:
    """traffic.csv from the run's tripinfo output (SUMO writes it when it closes)."""
    pre = opts.output_prefix
    a = opts.sumo_args
    named = [x.split("=", 1)[1] if "=" in x else a[i + 1] for i, x in enumerate(a)
             if x.split("=")[0] == "--tripinfo-output" and ("=" in x or i + 1 < len(a))]
    src = Path(named[0]) if named else Path(TRIPINFO)
    src = src if src.is_absolute() else out / src
    src = src.parent / f"{pre}{src.name}"
    try:
        rows = tripinfo_rows(src, {s["ego"] for s in res.summaries}, res.vclass)
        # SUMO's routeLength of a car placed by moveToXY counts the lanes it was mapped to, not the way it
        # drove (901 m for 155 m driven on real_berlin_mixed): an agent's row gets its driven path
        driven = {s["ego"]: s["path_length_m"] for s in res.summaries}
        # an agent that ended stuck and was taken off the network (run.on_stuck = "remove") did not
        # finish its trip, though tripinfo writes it as arrived (vaporized "traci") where it was removed
        gone = {s["ego"] for s in res.summaries if s.get("end_detail") == "removed" and s["end_reason"] != "goal"
                and s["end_reason"] != VEHICLE_LEFT}
        for r in rows:
            if r["id"] in driven:
                r["route_length_m"] = driven[r["id"]]
            if r["id"] in gone:
                r["finished"], r["arrival_s"] = False, math.nan
        w = RowWriter(out / f"{pre}traffic.csv", TRAFFIC_COLUMNS)
        for r in rows:
            w.write(r)
        w.close()
    except (OSError, ET.ParseError) as exc:
        res.error = res.error or f"cannot write traffic.csv from {src}: {exc}"
        res.exit_code = max(res.exit_code, 1)
    except OutputError as exc:
        res.error = res.error or str(exc)
        res.exit_code = max(res.exit_code, 1)


def _plot_job(a: EgoAgent, path: Path, cfg: Config, opts: RunOptions, name: str) -> dict | None:
    """One agent's trajectory.png, as the painter takes it (none for an agent that never planned)."""
    if a.ctrl is None or a.scene is None or a.area is None or a.start is None or a.goal is None:
        return None
    tr = a.track
    title = (f"{name}: {planner_label(cfg)}, seed {opts.seed} -- {a.end_reason}, {a.stats.steps} steps"
             + (f", {len(tr.routes) - 1} replans" if len(tr.routes) > 1 else ""))
    return run_job(path, a.area, a.scene.static(), np.asarray(tr.xy), np.asarray(tr.speeds), tr.routes,
                   a.start[:2], a.goal, title, a.ctrl.plan_box, tracks={k: np.asarray(t) for k, t in tr.others.items()},
                   lanes=a.scene.lanes)


__all__ = ["RunOptions", "RunResult", "run_scenario", "SumoAcodwaError"]
