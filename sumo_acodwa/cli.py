"""Command line: ``python -m sumo_acodwa run|batch|generate|preview|report|params``. Parsing only.

``sumo-acodwa-run`` (:func:`run_main`) is ``run`` as a SUMO-like binary: it takes the
same arguments as ``run`` and writes into the current folder unless ``--out`` is
given, so SUMO's ``tools/runSeeds.py -a sumo-acodwa-run`` can drive it.

Exit codes: 0 success (for ``run``: the goal was reached), 1 the run ended
otherwise (collision, stuck, end time) or failed mid-way, 2 bad input (one line
on stderr naming the problem), 3 an internal error (a bug; ``--debug`` shows
the traceback).
"""

from __future__ import annotations

import argparse
import contextlib
import difflib
import functools
import logging
import re
import subprocess
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Any, NoReturn

from sumo_acodwa.errors import ConfigError, InputError, SumoAcodwaError

if TYPE_CHECKING:
    from sumo_acodwa.config import Config

log = logging.getLogger("sumo_acodwa")


class _Parser(argparse.ArgumentParser):
    """argparse with one-line errors (exit code 2)."""

    def error(self, message: str) -> None:  # type: ignore[override]
        raise InputError(f"{self.prog}: {message}")


def parse_value(raw: str) -> Any:
    """A --set value: TOML syntax (numbers, true/false, [lists], "strings"), else a bare string."""
    from sumo_acodwa.config import tomllib
    try:
        return tomllib.loads(f"v = {raw}")["v"]
    except tomllib.TOMLDecodeError:
        return raw


def parse_sets(items: list[str]) -> dict[str, Any]:
    out = {}
    for item in items:
        key, eq, val = item.partition("=")
        if not eq or not key.strip():
            raise ConfigError(f"--set {item!r}: expected KEY=VALUE, e.g. dwa.predict_time_s=2.0")
        out[key.strip()] = parse_value(val.strip())
    return out


def build_config(config_file: str | None, sets: dict[str, Any], **direct: Any) -> Config:
    from sumo_acodwa.config import Config, load_config
    cfg = load_config(config_file) if config_file else Config()
    over = {k: v for k, v in direct.items() if v is not None}
    over.update(sets)
    return cfg.with_overrides(over) if over else cfg


def _parse_xy(raw: str | None, what: str) -> tuple[float, float] | None:
    if raw is None:
        return None
    try:
        x, y = (float(v) for v in raw.split(","))
    except ValueError:
        raise InputError(f"{what} {raw!r}: expected X,Y in metres, e.g. 230,-7") from None
    if not all(abs(v) < 1e12 for v in (x, y)):
        raise InputError(f"{what} {raw!r}: not a finite position")
    return (x, y)


SEED_MAX = 2**31 - 1   # SUMO's --seed is a C int; numpy's generator refuses negative seeds


def check_seed(seed: int, what: str = "--seed") -> int:
    if not 0 <= seed <= SEED_MAX:
        raise InputError(f"{what} {seed}: must be an integer in 0..{SEED_MAX}")
    return seed


def _add_planner_options(p: argparse.ArgumentParser) -> None:
    from sumo_acodwa import registry
    from sumo_acodwa.config import WEIGHT_SETS
    p.add_argument("--planner", choices=registry.LOCAL_NAMES,
                   help=f"local planner (default aco-dwa). {registry.help_text(registry.LOCAL_PLANNERS)}")
    p.add_argument("--weights", choices=tuple(WEIGHT_SETS), metavar="NAME",
                   help="the fixed (heading, clearance, speed) weight set. dwa: the weights of every step. aco-dwa: "
                        "the weights where the area is not dense or the colony's weights fail its gate, and the "
                        "gate's reference "
                        f"(default 'default'; one of {', '.join(WEIGHT_SETS)})")
    p.add_argument("--global-planner", choices=registry.GLOBAL_NAMES,
                   help=f"global planner (default aco). {registry.help_text(registry.GLOBAL_PLANNERS)}")
    p.add_argument("--config", help="TOML file with any parameters")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override one parameter, e.g. --set dwa.predict_time_s=2.0 (repeatable)")


def make_parser() -> argparse.ArgumentParser:
    ap = _Parser(prog="sumo_acodwa", description="ACO route + ACO-adapted DWA for a self-driving ego in SUMO.")
    ap.add_argument("--debug", action="store_true", help="log more and show tracebacks of internal errors")
    ap.add_argument("--version", action="store_true", help="print the version (and SUMO's) and exit")
    sub = ap.add_subparsers(dest="command", parser_class=_Parser)

    r = sub.add_parser("run", help="drive the ego through one scenario",
                       description="Run one scenario. Unknown options, and anything after --, go to SUMO; "
                                   "relative SUMO output paths (--fcd-output fcd.xml ...) land in --out.")
    add_run_arguments(r)
    return _finish_parser(ap, sub)


def add_run_arguments(r: argparse.ArgumentParser, default_out: str = "runs/<scenario>-<planner>-<seed>/") -> None:
    """The arguments of ``run`` (and of ``sumo-acodwa-run``)."""
    r.add_argument("scenario", nargs="?", help="the .sumocfg (or give it with -c)")
    r.add_argument("-c", "--configuration-file", dest="cfg_opt", help="the .sumocfg (as SUMO's own -c)")
    _add_planner_options(r)
    r.add_argument("--seed", type=int, default=42, help="SUMO's --seed and the planner's random generator (default 42)")
    r.add_argument("--out", help=f"output directory (default {default_out}; other parameters that differ "
                                 "from the defaults add a short hash)")
    r.add_argument("--force", action="store_true", help="overwrite a finished run (a folder with summary.csv)")
    r.add_argument("--output-prefix", default="", help="prefix of every output file (as SUMO's own)")
    r.add_argument("--goal", help="goal X,Y in SUMO metres (default: the ego's goal param, else its route end)")
    r.add_argument("--ego", default="", help="id of the ego vehicle, or several: a,b,c (one agent each; default "
                                           "every vehicle with <param key=\"acodwa\" value=\"1\"/> on itself or its "
                                           "vType, else ego)")
    r.add_argument("--automate", action="append", default=[], metavar="TYPE[=SHARE]",
                   help="hand this share (default 1; 0.25 or 25%%) of the vehicles of vType TYPE to the planner as "
                        "they depart, chosen by --seed (repeatable; a fleet run: docs/outputs.md)")
    r.add_argument("--gui", action="store_true", help="run sumo-gui through traci")
    r.add_argument("--traci", action="store_true", help="run SUMO as a separate process through traci (not libsumo)")
    r.add_argument("--no-plot", action="store_true", help="do not write trajectory.png")
    r.add_argument("--sumo-warnings", action="store_true",
                   help="show SUMO's lane-based collision warnings about the ego (hidden by default: they are "
                        "not contacts, see README)")


def _finish_parser(ap: argparse.ArgumentParser, sub: Any) -> argparse.ArgumentParser:
    g = sub.add_parser("generate", help="write a dense-field scenario")
    g.add_argument("--network", help="network name in networks/ (corridor, plaza, grid) or a .net.xml; street: "
                                     "a two-way street built for the scenario (--lanes, --curved, --moving, "
                                     "--following, --mix)")
    g.add_argument("--net", help="any SUMO network file (.net.xml or .net.xml.gz); the field follows the route "
                                 "--from EDGE --to EDGE (without them: along the network's longest passenger "
                                 "edge, the ego driving it from its start to its end)")
    g.add_argument("--from", dest="from_edge", metavar="EDGE", help="first edge of the ego's route (the ego departs "
                                                                   "at its start)")
    g.add_argument("--to", dest="to_edge", metavar="EDGE", help="last edge of the ego's route (the goal lies near "
                                                               "its end)")
    g.add_argument("--density", help="sparse, dense, very_dense (3, 6.5, 12), or obstacles per 1000 m^2 of the "
                                     "field's road (required, except for --network street)")
    g.add_argument("--seed", type=int, required=True, help="seed of the field's random draw (0..2^31-1): the same "
                                                           "seed and options write the same scenario")
    g.add_argument("--out", required=True, help="directory to write the scenario into")
    g.add_argument("--allow-blocked", action="store_true", help="do not insist on a passage")
    g.add_argument("--moving", type=float, default=0.0, help="moving traffic: on the corridor veh/h per free "
                                                             "lane; with --net veh/h on each background route "
                                                             "(oncoming, crossing); street: oncoming veh/h "
                                                             "(default 0)")
    g.add_argument("--lanes", type=int, default=1, help="street: lanes each way, 1 or 2 (default 1)")
    g.add_argument("--curved", action="store_true", help="street: one gentle arc (radius 150-300 m from the seed)")
    g.add_argument("--following", type=float, default=0.0, help="street: veh/h behind the ego in its direction "
                                                                "(default 0)")
    g.add_argument("--mix", default="parked,stopped,van,cones", help="street: obstacle kinds to draw from "
                                                                     "(default parked,stopped,van,cones)")
    g.add_argument("--bottlenecks", type=int, help="street: number of obstacle groups (default 2-4 from the seed)")
    g.add_argument("--max-draws", type=int, default=200, metavar="N",
                   help="fields drawn before giving up on a comfortable one (default 200)")

    b = sub.add_parser("batch", help="run a study (sweep) from a TOML file")
    b.add_argument("study", help="study .toml")
    b.add_argument("--out", help="study directory (default: the study file's [study].out, else studies/<name>)")
    b.add_argument("--engine", choices=("local", "dask"), default="local",
                   help="where the runs go: local processes (default) or Dask (a LocalCluster, or --scheduler)")
    b.add_argument("--workers", type=int, help="worker processes (default: the number of cores)")
    b.add_argument("--scheduler", help="Dask scheduler address tcp://HOST:PORT (default: a LocalCluster)")
    b.add_argument("--retry-failed", action="store_true", help="run failed and timed-out runs again")
    b.add_argument("--fresh-interpreters", action="store_true",
                   help="start every run in a fresh Python interpreter (slower: each run pays the start-up) instead of "
                        "forking it from one warmed-up process")

    pv = sub.add_parser("preview", help="draw a scenario (field, start, goal, A* route) to a PNG")
    pv.add_argument("scenario")
    pv.add_argument("--out", required=True, help="PNG file to write")
    pv.add_argument("--ego", default="ego", help="id of the vehicle whose start, goal and route are drawn "
                                                 "(default ego)")
    pv.add_argument("--goal", help="goal X,Y in SUMO metres (default as run: the ego's goal param, else its route end)")

    rep = sub.add_parser("report", help="tables and plots of a study directory")
    rep.add_argument("study_dir")

    sub.add_parser("params", help="list every parameter with its default, valid range and meaning")
    return ap


def version_text() -> str:
    """``sumo_acodwa 0.1.0 (Eclipse SUMO 1.28.0)``."""
    from sumo_acodwa import __version__
    return f"sumo_acodwa {__version__} (Eclipse SUMO {sumo_version()})"


def sumo_version() -> str:
    try:
        from importlib.metadata import PackageNotFoundError, version
        return version("eclipse-sumo")
    except PackageNotFoundError:
        from sumo_acodwa.sim.backend import sumo_binary
        out = subprocess.run([sumo_binary(False), "--version"], capture_output=True, text=True, timeout=30).stdout
        m = re.search(r"Version (\S+)", out)
        return m.group(1) if m else "unknown"


@functools.lru_cache(maxsize=1)
def sumo_option_names() -> frozenset[str]:
    """Every option SUMO knows (``--name`` and ``-x``), from ``sumo --help``."""
    from sumo_acodwa.sim.backend import sumo_binary
    try:
        text = subprocess.run([sumo_binary(False), "--help"], capture_output=True, text=True, timeout=60).stdout
    except (OSError, subprocess.SubprocessError):
        return frozenset()
    pairs = re.findall(r"(?m)^\s+(?:(-[A-Za-z]), )?(--[A-Za-z0-9.\-]+)", text)
    return frozenset(n for pair in pairs for n in pair if n)


def check_unknown_options(unknown: list[str], parser: argparse.ArgumentParser) -> None:
    """Refuse a near-miss of one of the plugin's own options before SUMO sees it (SUMO would only
    say 'No option with the name ... exists'); SUMO's own options pass."""
    ours = sorted({o for a in parser._actions for o in a.option_strings if o.startswith("--")} | {"--debug"})
    for tok in unknown:
        if not re.match(r"^--?[A-Za-z]", tok):
            continue
        name = tok.split("=", 1)[0]
        if name in sumo_option_names():
            continue
        close = difflib.get_close_matches(name if name.startswith("--") else "-" + name, ours, n=1, cutoff=0.75)
        if close:
            raise InputError(f"unknown option {name}: did you mean {close[0]}? (SUMO has no {name} either)")


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    passthrough: list[str] = []
    if "--" in argv:
        k = argv.index("--")
        argv, passthrough = argv[:k], argv[k + 1:]
    argv = join_negative_values(argv)
    debug = "--debug" in argv
    argv = [a for a in argv if a != "--debug"]   # a global option, accepted after the subcommand too
    logging.basicConfig(level=logging.INFO if debug else logging.WARNING, format="%(levelname)s %(name)s: %(message)s")
    try:
        return _command(argv, passthrough)
    except SumoAcodwaError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return exc.exit_code
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except Exception as exc:  # noqa: BLE001 - last line of defence: one line, not a traceback
        if debug:
            raise
        print(f"internal error: {type(exc).__name__}: {exc} (run with --debug for the traceback)", file=sys.stderr)
        return 3


def _command(argv: list[str], passthrough: list[str]) -> int:
    """Parse ``argv`` (``passthrough``: the arguments after ``--``, for SUMO) and run the command; its
    exit code."""
    if "--version" in argv or argv == ["-V"]:
        print(version_text())
        return 0
    ap = make_parser()
    args, unknown = ap.parse_known_args(argv)
    if args.version:
        print(version_text())
        return 0
    if args.command is None:
        ap.print_help()
        return 2
    if unknown and args.command != "run":
        _refuse_unknown(ap, args.command, unknown)
    if args.command == "run":
        check_unknown_options(unknown, _subparser(ap, "run"))
        return _cmd_run(args, unknown + passthrough)
    if args.command == "params":
        from sumo_acodwa.paramdoc import params_text
        sys.stdout.write(params_text())
        return 0
    if args.command == "generate":
        return _cmd_generate(args)
    if args.command == "batch":
        from sumo_acodwa.study.runner import batch_cli
        return batch_cli(args)
    if args.command == "preview":
        return _cmd_preview(args)
    if args.command == "report":
        from sumo_acodwa.study.report import report_cli
        return report_cli(args)
    return 2


def _refuse_unknown(ap: argparse.ArgumentParser, command: str, unknown: list[str]) -> NoReturn:
    """Raise the InputError naming the options ``command`` does not take, with the closest of its own."""
    sub = _subparser(ap, command)
    hint = ""
    ours = [o for a in sub._actions for o in a.option_strings if o.startswith("--")]
    close = difflib.get_close_matches(unknown[0].split("=")[0], ours, n=1, cutoff=0.75)
    if close:
        hint = f" (did you mean {close[0]}?)"
    raise InputError(f"unknown option(s) for {command}: {' '.join(unknown)}{hint}")


def _generate_street(args: argparse.Namespace) -> int:
    from sumo_acodwa.scenario.street import generate_street
    path = generate_street(args.seed, Path(args.out), args.lanes, args.curved, args.moving, args.following,
                           tuple(k.strip() for k in args.mix.split(",") if k.strip()), args.bottlenecks,
                           args.allow_blocked, args.max_draws)
    print(f"wrote {path}")
    return 0


def _cmd_generate(args: argparse.Namespace) -> int:
    from sumo_acodwa.scenario.generate import generate_cli
    check_seed(args.seed)
    out = Path(args.out)
    created = [p for p in (out, *out.parents) if not p.exists()]
    try:
        code = _generate_street(args) if args.network == "street" and args.net is None else generate_cli(args)
    except BaseException:
        _remove_folders(created)   # a refused generate leaves no empty folder behind
        raise
    if args.net and args.from_edge is None:
        print("note: no --from/--to: the field follows the network's longest passenger edge")
    return code


def _cmd_preview(args: argparse.Namespace) -> int:
    from sumo_acodwa.sim.preview import preview, preview_sentence
    png = Path(args.out)
    goal = _parse_xy(args.goal, "--goal")
    if png.suffix.lower() != ".png":
        raise InputError(f"preview --out {png}: the picture is a PNG; give a file name ending in .png, "
                         f"e.g. {png.with_suffix('.png')}")
    created = _prepare_file(png, "preview --out")
    try:
        info = preview(Path(args.scenario), png, args.ego, goal=goal)
    except (SumoAcodwaError, OSError) as exc:
        _remove_folders(created)
        if isinstance(exc, OSError):
            raise InputError(f"preview --out {png}: cannot be written: {exc.strerror or exc}") from None
        raise
    print(preview_sentence(info, png))
    return 0


#: options whose value is X,Y in SUMO metres, often negative (``--goal -10,-3.5``)
_XY_OPTIONS = ("--goal",)
_NUMBERS = re.compile(r"^-[0-9.]+(,\s*-?[0-9.]+)*$")


def join_negative_values(argv: list[str]) -> list[str]:
    """``--goal -10,-3.5`` as ``--goal=-10,-3.5``: argparse takes a value starting with ``-`` that is
    not a plain number (``-10,-3.5`` is not) for an option and says "expected one argument"."""
    out: list[str] = []
    i = 0
    while i < len(argv):
        if argv[i] in _XY_OPTIONS and i + 1 < len(argv) and _NUMBERS.match(argv[i + 1]):
            out.append(f"{argv[i]}={argv[i + 1]}")
            i += 2
            continue
        out.append(argv[i])
        i += 1
    return out


def _subparser(ap: argparse.ArgumentParser, name: str) -> argparse.ArgumentParser:
    for a in ap._actions:
        if isinstance(a, argparse._SubParsersAction):
            return a.choices[name]
    raise KeyError(name)


def _prepare_file(path: Path, what: str) -> list[Path]:
    """Create the folder of an output file and prove the file writable; bad input (exit 2) if that
    cannot be done. Returns the folders it created, deepest first (:func:`_remove_folders`)."""
    if path.is_dir():
        raise InputError(f"{what} {path} is a folder; give a file name, e.g. {path / 'field.png'}")
    created = [p for p in path.parents if not p.exists()]
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        _remove_folders(created)
        raise InputError(f"{what} {path}: folder {path.parent} cannot be created: {exc.strerror or exc}") from None
    probe = path.parent / f".{path.name}.write-test"
    try:
        if path.exists():
            with open(path, "ab"):   # appending nothing: the file stays as it is
                pass
        else:
            probe.write_bytes(b"")
            probe.unlink()
    except OSError as exc:
        _remove_folders(created)
        raise InputError(f"{what} {path} cannot be written: {exc.strerror or exc}") from None
    return created


def _remove_folders(folders: list[Path]) -> None:
    """Remove the folders a refused command created, deepest first, where they are still empty."""
    for d in folders:
        with contextlib.suppress(OSError):
            d.rmdir()


def run_main(argv: list[str] | None = None) -> int:
    """``sumo-acodwa-run``: ``run`` as a SUMO-like binary (default output folder: the current one)."""
    argv = list(sys.argv[1:] if argv is None else argv)
    head = argv[:argv.index("--")] if "--" in argv else argv
    if any(a in ("-h", "--help") for a in head):
        r = _Parser(prog="sumo-acodwa-run", description="python -m sumo_acodwa run, as a SUMO-like binary: "
                    "outputs go into the current folder (with --output-prefix) unless --out is given; unknown "
                    "options go to SUMO, so tools/runSeeds.py -a sumo-acodwa-run drives it.")
        add_run_arguments(r, default_out="the current folder")
        r.print_help()
        return 0
    if "--version" in head:
        return main(["--version"])
    if not any(a == "--out" or a.startswith("--out=") for a in head):
        argv = ["--out", "."] + argv
    return main(["run", *argv])


def _is_terminal(stream: Any) -> bool:
    """Whether ``stream`` is a terminal (asked before SUMO starts: the run's stderr filter makes it a pipe)."""
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError):
        return False


def sumo_collision_words(steps: int, hidden: int) -> str:
    """What SUMO's own collision check said about the ego, and what to make of it: the contacts by
    exact geometry are the check; SUMO's lane-based one flags the cars a moveToXY'd ego passes beside."""
    if not steps and not hidden:
        return "SUMO's lane-based collision check flagged nothing"
    text = (f"SUMO's lane-based collision check flagged the ego in {steps} step(s): not contacts, nothing to act on "
            "(SUMO places a moveToXY'd car on one lane and flags the cars it passes beside; the exact-geometry "
            "contacts are the check, README 'Collisions')")
    if hidden:
        text += f"; {hidden} SUMO warning line(s) about it hidden, --sumo-warnings shows them"
    return text


def _print_fleet(res: Any) -> int:
    """A fleet run's report: how many egos ended how, and their contacts."""
    from collections import Counter
    ends = Counter(s["end_reason"] for s in res.summaries)
    contacts = sum(int(s["collision"]) for s in res.summaries)
    print(f"fleet: {len(res.summaries)} automated vehicles: "
          + (", ".join(f"{n} {r}" for r, n in ends.most_common()) or "none departed")
          + f"; contacts (exact geometry): {contacts}")
    print(f"  outputs in {res.out_dir}/ (steps.csv, summary.csv, traffic.csv; columns: docs/outputs.md)")
    if res.error:
        print(f"error: {res.error}", file=sys.stderr)
    return res.exit_code


def _cmd_run(args: argparse.Namespace, sumo_args: list[str]) -> int:
    from sumo_acodwa.sim.cosim import RunOptions, fleet_run, planner_label, run_scenario
    from sumo_acodwa.sim.fleet import parse_automate
    check_seed(args.seed)
    cfg_path = args.scenario or args.cfg_opt
    if args.scenario and args.cfg_opt:
        raise InputError("give the scenario once: as an argument or with -c, not both")
    if not cfg_path:
        raise InputError("run: no scenario given (python -m sumo_acodwa run SCENARIO.sumocfg)")
    cfg = build_config(args.config, parse_sets(args.set), **{
        "planner.local_planner": args.planner, "dwa.weights": args.weights,
        "planner.global_planner": args.global_planner})
    opts = RunOptions(Path(cfg_path), out_dir=Path(args.out) if args.out else None, ego_id=args.ego,
                      goal=_parse_xy(args.goal, "--goal"), seed=args.seed, gui=args.gui,
                      output_prefix=args.output_prefix, sumo_args=sumo_args, plot=not args.no_plot,
                      traci=args.traci, force=args.force, sumo_warnings=args.sumo_warnings,
                      progress=_is_terminal(sys.stderr), automate=parse_automate(args.automate))
    res = run_scenario(opts, cfg)
    if fleet_run(opts):
        return _print_fleet(res)
    for s in res.summaries or [res.summary]:
        who = f" ego {s['ego']}" if len(res.summaries) > 1 else ""
        print(f"{s['scenario']}{who}: {planner_label(cfg)}, seed {s['seed']}: {s['end_reason']} "
              f"after {s['steps']} steps ({s['sim_time_s']:.1f} s simulated)")
        print(f"  path {s['path_length_m']:.1f} m, route {s['route_length_m']:.1f} m, min clearance "
              f"{s['min_clearance_m']:.2f} m")
        sumo_words = sumo_collision_words(s["sumo_collisions"], res.hidden_sumo_warnings)
        print(f"  contacts (exact geometry): {int(s['collision'])}; {sumo_words}")
        replans = (f"; {s['replans']} route replans, {s['replan_total_ms']:.0f} ms in all" if s['replans']
                   else "; no route replans")
        print(f"  compute per control step {s['mean_compute_ms']:.1f} ms mean, p95 {s['p95_compute_ms']:.1f} ms"
              f" (steps without a replan){replans}")
    print(f"  outputs in {res.out_dir}/ (columns: docs/outputs.md)")
    if res.error:
        print(f"error: {res.error}", file=sys.stderr)
    return res.exit_code
