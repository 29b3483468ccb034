"""Study files: parse, validate every key, and expand into runs.

A study is a TOML file::

    [study]
    name = "example"        # default: the file's stem
    out = "results/example" # optional, relative to this file (default: studies/<name>)
    seed = 7                # the study seed
    repeats = 3             # seeds per scenario x planner ("seeds" is a synonym)
    timeout_s = 300         # per run (default 600)
    plot = true             # write each run's trajectory.png (default true)

    # Scenarios: a list (in [study] or at the top level) of paths and generate
    # tables, or [[scenarios]] tables as here.
    [[scenarios]]
    file = "../paper_3/paper_3.sumocfg"      # relative to this file; a bare string also works

    [[scenarios]]
    network = "corridor"                     # generated (scenario.generate)
    density = ["sparse", "dense"]            # names or obstacles per 100 m
    seeds = [1, 2]                           # or seed_range = [1, 5] (inclusive)

    [[planners]]
    name = "aco-dwa"
    local_planner = "aco-dwa"                # a local planner of registry.py: aco-dwa | dwa | ...
    global_planner = "astar"                 # optional: aco | astar | hybrid-astar
    weights = "default"                      # optional: a fixed weight set
    overrides = { "dwa.predict_time_s" = 2.5 }

    [overrides]                              # applied to every run (planners' own win)
    "run.max_sim_time_s" = 60

    [automate]                               # optional: a penetration-rate axis
    vtype = "commuter"                       # a vType of every scenario's route or additional files
    shares = [0, 0.1, 0.25, 0.5, 1.0]        # fractions of its vehicles the planner drives

Expansion is scenarios x planners x seeds, and x shares with ``[automate]``: each run is then a
fleet run (``run --automate VTYPE=SHARE``, :mod:`sumo_acodwa.sim.fleet`) whose vehicles of
``vtype`` are automated when their share pick is below the share; share 0 automates none of
them and still writes the traffic outputs (traffic.csv from SUMO's tripinfo), the baseline. The k-th seed of the study is
``study_seed * 1000 + k`` (SUMO's ``--seed`` and the planner's generator), the
same for every scenario and planner so that runs pair up. A run's id is a hash
of its scenario (path relative to the study, or the generate spec), its
resolved parameter overrides and its seed: renaming a planner keeps its runs.

Every problem raises :class:`~sumo_acodwa.errors.StudyError` naming the file
and the key, e.g. ``study.toml: planners[1].wieghts: unknown key``, before
anything runs.
"""

from __future__ import annotations

import hashlib
import json
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from sumo_acodwa import registry
from sumo_acodwa.config import WEIGHT_SETS, Config, toml_value, tomllib
from sumo_acodwa.errors import ConfigError, ScenarioError, StudyError

SEED_STRIDE = 1000
"""Run seed = study seed * SEED_STRIDE + seed index; so at most this many seeds per combination."""
MAX_STUDY_SEED = (2**31 - 1) // SEED_STRIDE - 1
"""SUMO's --seed is a 32-bit int."""
DENSITY_NAMES = ("sparse", "dense", "very_dense")
LOCAL_PLANNERS = registry.LOCAL_NAMES
GLOBAL_PLANNERS = registry.GLOBAL_NAMES

_STUDY_KEYS = {"name", "out", "seed", "timeout_s", "repeats", "seeds", "plot", "description", "scenarios"}
_TOP_KEYS = {"study", "scenarios", "planners", "overrides", "automate"}
_AUTOMATE_KEYS = {"vtype", "shares"}
_PLANNER_KEYS = {"name", "local_planner", "weights", "global_planner", "overrides"}
_FILE_KEYS = {"file"}
_GEN_KEYS = {"network", "density", "seeds", "seed_range", "allow_blocked"}
# Config keys a planner sets with its own fields, not through overrides.
_PLANNER_FIELDS = {"planner.local_planner": "local_planner", "dwa.weights": "weights",
                   "planner.global_planner": "global_planner"}


@dataclass(frozen=True)
class PlannerSetup:
    """One named planner set-up of a study."""

    name: str
    local_planner: str
    weights: str | None = None
    global_planner: str | None = None
    overrides: Mapping[str, Any] = field(default_factory=dict)

    def config_overrides(self) -> dict[str, Any]:
        out = dict(self.overrides)
        out["planner.local_planner"] = self.local_planner
        if self.weights is not None:
            out["dwa.weights"] = self.weights
        if self.global_planner is not None:
            out["planner.global_planner"] = self.global_planner
        return out


@dataclass(frozen=True)
class ScenarioSource:
    """A scenario file, or one generated layout (network, density, layout seed)."""

    key: str
    """Stable name: the path relative to the study file, or ``gen:NETWORK/DENSITY/SEED``."""
    file: Path | None = None
    """The .sumocfg (absolute); for generated ones known only after generation."""
    network: str | None = None
    density: str | float | None = None
    layout_seed: int | None = None
    allow_blocked: bool = False

    @property
    def generated(self) -> bool:
        return self.network is not None

    @property
    def dir_name(self) -> str:
        """Folder of a generated layout inside the study directory's scenarios/."""
        net = Path(str(self.network)).name.removesuffix(".net.xml")
        return f"{net}-{self.density}-{self.layout_seed}" + ("-blocked" if self.allow_blocked else "")


@dataclass(frozen=True)
class RunSpec:
    """One run of a study: a scenario, a planner set-up and a seed."""

    run_id: str
    source: ScenarioSource
    planner: PlannerSetup
    overrides: Mapping[str, Any]
    """Every config override of this run (study-wide, then the planner's)."""
    seed_index: int
    seed: int
    automate: Mapping[str, float] = field(default_factory=dict)
    """{vType: share} of a fleet run (the study's ``[automate]``); empty: a run of the scenario's egos."""

    @property
    def share(self) -> float | None:
        """The automated share of this run (None without ``[automate]``)."""
        return next(iter(self.automate.values())) if self.automate else None

    def label(self) -> str:
        share = f" / {next(iter(self.automate))} {self.share:g}" if self.automate else ""
        return f"{self.source.key} / {self.planner.name}{share} / seed {self.seed}"


@dataclass(frozen=True)
class AutomateAxis:
    """The study's ``[automate]`` table: one vType and the shares of it the planner drives."""

    vtype: str
    shares: tuple[float, ...]


@dataclass
class Study:
    path: Path
    name: str
    out: Path | None
    seed: int
    timeout_s: float
    repeats: int
    plot: bool
    description: str
    overrides: dict[str, Any]
    scenarios: list[ScenarioSource]
    planners: list[PlannerSetup]
    runs: list[RunSpec]
    automate: AutomateAxis | None = None


class _Ctx:
    """Error messages that start with the file and the key path."""

    def __init__(self, path: Path) -> None:
        self.path = path

    def error(self, where: str, msg: str) -> StudyError:
        return StudyError(f"{self.path}: {where}: {msg}" if where else f"{self.path}: {msg}")

    def table(self, value: Any, where: str) -> Mapping[str, Any]:
        if not isinstance(value, Mapping):
            raise self.error(where, f"must be a table, not {_tname(value)}")
        return value

    def keys(self, table: Mapping[str, Any], allowed: set[str], where: str) -> None:
        for k in table:
            if k not in allowed:
                raise self.error(_join(where, k), f"unknown key (known: {', '.join(sorted(allowed))})")

    def string(self, value: Any, where: str, choices: tuple[str, ...] | None = None) -> str:
        if not isinstance(value, str) or not value:
            raise self.error(where, f"must be a non-empty string, not {value!r}")
        if choices and value not in choices:
            raise self.error(where, f"{value!r} is not one of {', '.join(choices)}")
        return value

    def integer(self, value: Any, where: str, lo: int, hi: int) -> int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.error(where, f"must be an integer, not {value!r}")
        if not lo <= value <= hi:
            raise self.error(where, f"{value} is out of range [{lo}, {hi}]")
        return value


def _tname(v: Any) -> str:
    return {str: "a string", int: "an integer", float: "a number", bool: "a boolean", list: "a list"}.get(
        type(v), type(v).__name__)


def _join(where: str, key: str) -> str:
    return f"{where}.{key}" if where else key


def flatten_overrides(table: Mapping[str, Any], prefix: str = "") -> dict[str, Any]:
    """``{"dwa": {"predict_time_s": 2}}`` and ``{"dwa.predict_time_s": 2}`` alike -> dotted keys."""
    out: dict[str, Any] = {}
    for k, v in table.items():
        key = f"{prefix}.{k}" if prefix else str(k)
        if isinstance(v, Mapping):
            out.update(flatten_overrides(v, key))
        else:
            out[key] = v
    return out


def _check_overrides(ctx: _Ctx, raw: Any, where: str) -> dict[str, Any]:
    flat = flatten_overrides(ctx.table(raw, where))
    for key, value in flat.items():
        try:
            Config().with_overrides({key: value})
        except ConfigError as exc:
            raise ctx.error(_join(where, key), str(exc)) from None
    return flat


def load_study(path: str | Path) -> Study:
    """Read, validate and expand a study file (raises StudyError naming the bad key)."""
    p = Path(path)
    ctx = _Ctx(p)
    try:
        data = tomllib.loads(p.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise StudyError(f"study file not found: {p}") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise StudyError(f"study file {p} cannot be read: {exc}") from None
    except tomllib.TOMLDecodeError as exc:
        raise StudyError(f"{p}: not valid TOML: {exc}") from None
    return parse_study(data, p, ctx)


def parse_study(data: Mapping[str, Any], path: Path, ctx: _Ctx | None = None) -> Study:
    ctx = ctx or _Ctx(path)
    base = path.resolve().parent
    ctx.keys(data, _TOP_KEYS, "")
    st = ctx.table(data.get("study", {}), "study")
    ctx.keys(st, _STUDY_KEYS, "study")

    name = ctx.string(st.get("name", path.stem), "study.name")
    if any(c in name for c in "/\\") or name in (".", ".."):
        raise ctx.error("study.name", f"{name!r} must not contain a path separator")
    out = Path(ctx.string(st["out"], "study.out")) if "out" in st else None
    if out is not None and not out.is_absolute():
        out = (base / out).resolve()
    seed = ctx.integer(st.get("seed", 1), "study.seed", 0, MAX_STUDY_SEED)
    if "repeats" in st and "seeds" in st:
        raise ctx.error("study.seeds", "give either study.repeats or study.seeds (a synonym), not both")
    rkey = "study.seeds" if "seeds" in st else "study.repeats"
    repeats = ctx.integer(st.get("seeds", st.get("repeats", 1)), rkey, 1, SEED_STRIDE)
    timeout = st.get("timeout_s", 600.0)
    if isinstance(timeout, bool) or not isinstance(timeout, (int, float)) or not math.isfinite(timeout) or timeout <= 0:
        raise ctx.error("study.timeout_s", f"{timeout!r}: must be a number > 0 (seconds)")
    plot = st.get("plot", True)
    if not isinstance(plot, bool):
        raise ctx.error("study.plot", f"{plot!r}: must be true or false")
    desc = st.get("description", "")
    if not isinstance(desc, str):
        raise ctx.error("study.description", "must be a string")

    if "scenarios" in st and "scenarios" in data:
        raise ctx.error("scenarios", "given both at the top level and in [study]")
    scen_where = "study.scenarios" if "scenarios" in st else "scenarios"
    axis = _parse_automate(ctx, data["automate"]) if "automate" in data else None
    scenarios = _parse_scenarios(ctx, st.get("scenarios", data.get("scenarios")), scen_where, base,
                                 fleet=axis is not None)
    if axis is not None:
        _check_vtype(ctx, axis, scenarios)
    overrides = _check_overrides(ctx, data.get("overrides", {}), "overrides")
    planners = _parse_planners(ctx, data.get("planners"))

    merged_of: list[dict[str, Any]] = []   # every override of each planner's runs
    for pi, pl in enumerate(planners):
        merged_of.append({**overrides, **pl.config_overrides()})
        try:
            Config().with_overrides(merged_of[pi])
        except ConfigError as exc:
            raise ctx.error(f"planners[{pi}]", f"with the study's [overrides]: {exc}") from None
    runs = _expand(ctx, scenarios, planners, merged_of, axis, seed, repeats)
    return Study(path, name, out, seed, float(timeout), repeats, plot, desc, overrides, scenarios, planners, runs,
                 axis)


def _expand(ctx: _Ctx, scenarios: list[ScenarioSource], planners: list[PlannerSetup],
            merged_of: list[dict[str, Any]], axis: AutomateAxis | None, seed: int, repeats: int) -> list[RunSpec]:
    """scenarios x planners x shares x seeds; an error if two set-ups give the same runs."""
    runs: list[RunSpec] = []
    seen: dict[str, str] = {}
    automations: list[dict[str, float]] = [{axis.vtype: x} for x in axis.shares] if axis else [{}]
    for src in scenarios:
        for pi, (pl, merged) in enumerate(zip(planners, merged_of)):
            for auto in automations:
                for k in range(repeats):
                    s = seed * SEED_STRIDE + k
                    rid = run_id(src, merged, s, auto)
                    if rid in seen:
                        raise ctx.error(f"planners[{pi}]",
                                        f"runs the same set-up as {seen[rid]} (every run would be twice)")
                    seen[rid] = f"planner {pl.name!r}"
                    runs.append(RunSpec(rid, src, pl, merged, k, s, auto))
    return runs


def run_id(src: ScenarioSource, overrides: Mapping[str, Any], seed: int,
           automate: Mapping[str, float] | None = None) -> str:
    """Stable 12-hex-digit hash of what a run depends on (``automate`` only when given, so the runs
    of a study without ``[automate]`` keep their ids)."""
    if src.generated:
        scen: Any = {"network": src.network, "density": src.density, "seed": src.layout_seed,
                     "allow_blocked": src.allow_blocked}
    else:
        scen = src.key
    what: dict[str, Any] = {"scenario": scen, "overrides": dict(sorted(overrides.items())), "seed": seed}
    if automate:
        what["automate"] = dict(sorted(automate.items()))
    blob = json.dumps(what, sort_keys=True, separators=(",", ":"), default=list)
    return hashlib.sha256(blob.encode()).hexdigest()[:12]


def _parse_automate(ctx: _Ctx, raw: Any) -> AutomateAxis:
    tbl = ctx.table(raw, "automate")
    ctx.keys(tbl, _AUTOMATE_KEYS, "automate")
    if "vtype" not in tbl:
        raise ctx.error("automate.vtype", "missing (the id of the vType whose vehicles the planner drives)")
    vtype = ctx.string(tbl["vtype"], "automate.vtype")
    raw_shares = tbl.get("shares")
    if raw_shares is None:
        raise ctx.error("automate.shares", "missing (fractions of the vType's vehicles, e.g. [0, 0.25, 1.0])")
    if not isinstance(raw_shares, list) or not raw_shares:
        raise ctx.error("automate.shares", f"must be a non-empty list of fractions in [0, 1], not {raw_shares!r}")
    shares: list[float] = []
    for j, x in enumerate(raw_shares):
        if isinstance(x, bool) or not isinstance(x, (int, float)) or not 0.0 <= x <= 1.0:
            raise ctx.error(f"automate.shares[{j}]", f"{x!r}: must be a fraction in [0, 1] (0.25 = 25 %)")
        if float(x) in shares:
            raise ctx.error(f"automate.shares[{j}]", f"{x!r} is listed twice")
        shares.append(float(x))
    return AutomateAxis(vtype, tuple(shares))


def _check_vtype(ctx: _Ctx, axis: AutomateAxis, scenarios: list[ScenarioSource]) -> None:
    """Every scenario file defines the vType (generated scenarios are checked once written)."""
    from sumo_acodwa.scenario.files import fleet_sources
    for src in scenarios:
        if src.file is None:
            continue
        types = fleet_sources(src.file)[1]
        if axis.vtype not in types:
            raise ctx.error("automate.vtype", f"{axis.vtype!r} is no vType of scenario {src.key} "
                                              f"(its vTypes: {', '.join(sorted(types))})")


def _parse_scenarios(ctx: _Ctx, raw: Any, where: str, base: Path, fleet: bool = False) -> list[ScenarioSource]:
    """``fleet``: the runs automate a vType (``[automate]``): a scenario file needs no ego."""
    if raw is None:
        raise ctx.error("", "no scenarios (give scenarios = [\"path/to.sumocfg\", ...] or [[scenarios]] tables)")
    if not isinstance(raw, list) or not raw:
        raise ctx.error(where, "must be a non-empty list")
    out: list[ScenarioSource] = []
    for i, item in enumerate(raw):
        w = f"{where}[{i}]"
        if isinstance(item, str):
            out.append(_file_source(ctx, item, w, base, fleet))
            continue
        tbl = ctx.table(item, w)
        if "file" in tbl:
            ctx.keys(tbl, _FILE_KEYS, w)
            out.append(_file_source(ctx, tbl["file"], f"{w}.file", base, fleet))
        elif "network" in tbl:
            ctx.keys(tbl, _GEN_KEYS, w)
            out.extend(_gen_sources(ctx, tbl, w, base))
        else:
            ctx.keys(tbl, _FILE_KEYS | _GEN_KEYS, w)
            raise ctx.error(w, "needs file = \"...sumocfg\" or network = \"...\" (a generated scenario)")
    keys = [s.key for s in out]
    for i, k in enumerate(keys):
        if k in keys[:i]:
            raise ctx.error(f"{where}[{i}]", f"scenario {k!r} is listed twice")
    return out


def _file_source(ctx: _Ctx, raw: Any, where: str, base: Path, fleet: bool = False) -> ScenarioSource:
    from sumo_acodwa.scenario.files import read_scenario
    rel = ctx.string(raw, where)
    p = Path(rel)
    full = (p if p.is_absolute() else base / p).resolve()
    if not full.is_file():
        raise ctx.error(where, f"scenario file not found: {rel} (looked for {full})")
    try:
        read_scenario(full, None if fleet else "ego")
    except ScenarioError as exc:
        raise ctx.error(where, str(exc)) from None
    key = p.as_posix() if p.is_absolute() else Path(rel).as_posix()
    return ScenarioSource(key=key, file=full)


def _density(ctx: _Ctx, v: Any, where: str) -> str | float:
    if isinstance(v, str):
        return ctx.string(v, where, DENSITY_NAMES)
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v <= 0:
        raise ctx.error(where, f"{v!r}: must be one of {', '.join(DENSITY_NAMES)} or a number > 0 (obstacles per 100 m)")
    return float(v) if isinstance(v, float) else int(v)


def _gen_sources(ctx: _Ctx, tbl: Mapping[str, Any], where: str, base: Path) -> list[ScenarioSource]:
    network = ctx.string(tbl["network"], f"{where}.network")
    if network.endswith(".xml"):
        npath = (base / network).resolve()
        if not npath.is_file():
            raise ctx.error(f"{where}.network", f"network file not found: {network}")
        network = str(npath)
    if "density" not in tbl:
        raise ctx.error(f"{where}.density", "missing (sparse, dense, very_dense or obstacles per 100 m, or a list)")
    draw = tbl["density"]
    dlist = draw if isinstance(draw, list) else [draw]
    if not dlist:
        raise ctx.error(f"{where}.density", "must not be empty")
    dens = [_density(ctx, d, f"{where}.density[{j}]" if isinstance(draw, list) else f"{where}.density")
            for j, d in enumerate(dlist)]
    if "seeds" in tbl and "seed_range" in tbl:
        raise ctx.error(f"{where}.seed_range", "give seeds or seed_range, not both")
    if "seed_range" in tbl:
        sr = tbl["seed_range"]
        if not (isinstance(sr, list) and len(sr) == 2):
            raise ctx.error(f"{where}.seed_range", "must be [first, last] (inclusive)")
        a = ctx.integer(sr[0], f"{where}.seed_range[0]", 0, 2**31 - 1)
        b = ctx.integer(sr[1], f"{where}.seed_range[1]", a, min(a + 9999, 2**31 - 1))
        seeds = list(range(a, b + 1))
    elif "seeds" in tbl:
        raw = tbl["seeds"]
        if not isinstance(raw, list) or not raw:
            raise ctx.error(f"{where}.seeds", "must be a non-empty list of integers")
        seeds = [ctx.integer(s, f"{where}.seeds[{j}]", 0, 2**31 - 1) for j, s in enumerate(raw)]
    else:
        raise ctx.error(f"{where}.seeds", "missing: give the layout seeds, seeds = [1, 2] or seed_range = [1, 5]")
    blocked = tbl.get("allow_blocked", False)
    if not isinstance(blocked, bool):
        raise ctx.error(f"{where}.allow_blocked", "must be true or false")
    net_name = Path(tbl["network"]).as_posix()
    return [ScenarioSource(key=f"gen:{net_name}/{d}/{s}" + ("/blocked" if blocked else ""), network=network,
                           density=d, layout_seed=s, allow_blocked=blocked)
            for d in dens for s in seeds]


def _parse_planners(ctx: _Ctx, raw: Any) -> list[PlannerSetup]:
    if raw is None:
        raise ctx.error("", "no planners (give [[planners]] tables with name and local_planner)")
    if not isinstance(raw, list) or not raw:
        raise ctx.error("planners", "must be a non-empty list of tables ([[planners]])")
    out: list[PlannerSetup] = []
    for i, item in enumerate(raw):
        w = f"planners[{i}]"
        tbl = ctx.table(item, w)
        ctx.keys(tbl, _PLANNER_KEYS, w)
        if "name" not in tbl:
            raise ctx.error(f"{w}.name", "missing")
        name = ctx.string(tbl["name"], f"{w}.name")
        if name in [p.name for p in out]:
            raise ctx.error(f"{w}.name", f"{name!r} is used by an earlier planner")
        if "local_planner" not in tbl:
            raise ctx.error(f"{w}.local_planner", f"missing ({' or '.join(LOCAL_PLANNERS)})")
        local = ctx.string(tbl["local_planner"], f"{w}.local_planner", LOCAL_PLANNERS)
        weights = ctx.string(tbl["weights"], f"{w}.weights", tuple(WEIGHT_SETS)) if "weights" in tbl else None
        glob = (ctx.string(tbl["global_planner"], f"{w}.global_planner", GLOBAL_PLANNERS)
                if "global_planner" in tbl else None)
        over = _check_overrides(ctx, tbl.get("overrides", {}), f"{w}.overrides")
        for key, fname in _PLANNER_FIELDS.items():
            if key in over:
                raise ctx.error(f"{w}.overrides.{key}", f"set it with {w}.{fname}")
        out.append(PlannerSetup(name, local, weights, glob, over))
    return out


# --- the resolved study, written to DIR/study.toml ---------------------------------------------

def resolved_toml(study: Study, out_dir: Path) -> str:
    """The expanded study: every planner, scenario and run with its id, seed and overrides."""
    shares = f"{len(study.automate.shares)} shares x " if study.automate is not None else ""
    lines = [f"# Resolved study {study.name!r}, written by sumo_acodwa batch from {study.path.resolve()}",
             f"# {len(study.runs)} runs = {len(study.scenarios)} scenarios x {len(study.planners)} planners x "
             f"{shares}{study.repeats} seeds; run seed = study seed * {SEED_STRIDE} + seed index", "",
             "[study]"]
    for k, v in (("name", study.name), ("source", str(study.path.resolve())), ("out", str(out_dir.resolve())),
                 ("seed", study.seed), ("repeats", study.repeats), ("timeout_s", study.timeout_s),
                 ("plot", study.plot), ("description", study.description), ("runs", len(study.runs))):
        lines.append(f"{k} = {toml_value(v)}")
    lines += ["", "[overrides]"] + [f"{json.dumps(k)} = {toml_value(v)}" for k, v in study.overrides.items()]
    if study.automate is not None:
        lines += ["", "[automate]", f"vtype = {toml_value(study.automate.vtype)}",
                  f"shares = {toml_value(list(study.automate.shares))}"]
    for p in study.planners:
        lines += ["", "[[planners]]", f"name = {toml_value(p.name)}", f"local_planner = {toml_value(p.local_planner)}"]
        if p.weights is not None:
            lines.append(f"weights = {toml_value(p.weights)}")
        if p.global_planner is not None:
            lines.append(f"global_planner = {toml_value(p.global_planner)}")
        lines.append(f"overrides = {toml_value(dict(p.overrides))}")
    for s in study.scenarios:
        lines += ["", "[[scenarios]]", f"key = {toml_value(s.key)}"]
        if s.file is not None:
            lines.append(f"file = {toml_value(str(s.file))}")
        if s.generated:
            lines += [f"network = {toml_value(s.network)}", f"density = {toml_value(s.density)}",
                      f"layout_seed = {toml_value(s.layout_seed)}", f"allow_blocked = {toml_value(s.allow_blocked)}"]
    for r in study.runs:
        lines += ["", "[[runs]]", f"run_id = {toml_value(r.run_id)}", f"scenario = {toml_value(r.source.key)}",
                  f"planner = {toml_value(r.planner.name)}", f"seed_index = {r.seed_index}", f"seed = {r.seed}",
                  f"overrides = {toml_value(dict(sorted(r.overrides.items())))}"]
        if r.automate:
            lines.append(f"automate = {toml_value(dict(r.automate))}")
    return "\n".join(lines) + "\n"
