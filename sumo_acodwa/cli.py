"""Command line: ``python -m sumo_acodwa run|batch|generate|report``. Parsing only.

Exit codes: 0 success (for ``run``: the goal was reached), 1 the run ended
otherwise (collision, stuck, end time) or failed mid-way, 2 bad input (one line
on stderr naming the problem), 3 an internal error (a bug; ``--debug`` shows
the traceback).
"""

from __future__ import annotations

import argparse
import logging
import sys
from pathlib import Path
from typing import Any

from sumo_acodwa.errors import ConfigError, InputError, SumoAcodwaError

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


def build_config(config_file: str | None, sets: dict[str, Any], **direct: Any):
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


def _add_planner_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--planner", choices=("aco-dwa", "dwa"), help="local planner (default aco-dwa)")
    p.add_argument("--weights", help="fixed weight set of dwa (default, fig1_high, fig2_low_heading, fig3_low_dist_speed, ...)")
    p.add_argument("--global-planner", choices=("aco", "astar"), help="global planner (default aco)")
    p.add_argument("--config", help="TOML file with any parameters")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override one parameter, e.g. --set dwa.predict_time_s=2.0 (repeatable)")


def make_parser() -> argparse.ArgumentParser:
    ap = _Parser(prog="sumo_acodwa", description="ACO route + ACO-adapted DWA for a self-driving ego in SUMO.")
    ap.add_argument("--debug", action="store_true", help="log more and show tracebacks of internal errors")
    sub = ap.add_subparsers(dest="command", parser_class=_Parser)

    r = sub.add_parser("run", help="drive the ego through one scenario",
                       description="Run one scenario. Unknown options, and anything after --, go to SUMO.")
    r.add_argument("scenario", nargs="?", help="the .sumocfg (or give it with -c)")
    r.add_argument("-c", "--configuration-file", dest="cfg_opt", help="the .sumocfg (as SUMO's own -c)")
    _add_planner_options(r)
    r.add_argument("--seed", type=int, default=42, help="SUMO's --seed and the planner's random generator (default 42)")
    r.add_argument("--out", help="output directory (default runs/<scenario>-<planner>-<seed>/)")
    r.add_argument("--output-prefix", default="", help="prefix of every output file (as SUMO's own)")
    r.add_argument("--goal", help="goal X,Y in SUMO metres (default: the ego's goal param, else its route end)")
    r.add_argument("--ego", default="ego", help="id of the ego vehicle (default ego)")
    r.add_argument("--gui", action="store_true", help="run sumo-gui through traci")
    r.add_argument("--traci", action="store_true", help="run SUMO as a separate process through traci (not libsumo)")
    r.add_argument("--no-plot", action="store_true", help="do not write trajectory.png")

    g = sub.add_parser("generate", help="write a dense-field scenario")
    g.add_argument("--network", required=True, help="network name in networks/ (corridor, plaza, grid) or a .net.xml")
    g.add_argument("--density", required=True, help="sparse, dense, very_dense, or obstacles per 100 m of road")
    g.add_argument("--seed", type=int, required=True)
    g.add_argument("--out", required=True, help="directory to write the scenario into")
    g.add_argument("--allow-blocked", action="store_true", help="do not insist on a passage")
    g.add_argument("--moving", type=float, default=0.0, help="moving traffic in veh/h per free lane (default 0)")

    b = sub.add_parser("batch", help="run a study (sweep) from a TOML file")
    b.add_argument("study", help="study .toml")
    b.add_argument("--out", help="study directory (default: the study file's [study].out, else studies/<name>)")
    b.add_argument("--engine", choices=("local", "dask"), default="local")
    b.add_argument("--workers", type=int, help="worker processes (default: the number of cores)")
    b.add_argument("--scheduler", help="Dask scheduler address tcp://HOST:PORT (default: a LocalCluster)")
    b.add_argument("--retry-failed", action="store_true", help="run failed and timed-out runs again")

    pv = sub.add_parser("preview", help="draw a scenario (field, start, goal, A* route) to a PNG")
    pv.add_argument("scenario")
    pv.add_argument("--out", required=True, help="PNG file to write")
    pv.add_argument("--ego", default="ego")

    rep = sub.add_parser("report", help="tables and plots of a study directory")
    rep.add_argument("study_dir")
    return ap


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    passthrough: list[str] = []
    if "--" in argv:
        k = argv.index("--")
        argv, passthrough = argv[:k], argv[k + 1:]
    debug = "--debug" in argv
    logging.basicConfig(level=logging.INFO if debug else logging.WARNING, format="%(levelname)s %(name)s: %(message)s")
    try:
        ap = make_parser()
        args, unknown = ap.parse_known_args(argv)
        if args.command is None:
            ap.print_help()
            return 2
        if unknown and args.command != "run":
            raise InputError(f"unknown option(s) for {args.command}: {' '.join(unknown)}")
        if args.command == "run":
            return _cmd_run(args, unknown + passthrough)
        if args.command == "generate":
            from sumo_acodwa.scenario.generate import generate_cli
            return generate_cli(args)
        if args.command == "batch":
            from sumo_acodwa.study.runner import batch_cli
            return batch_cli(args)
        if args.command == "preview":
            from sumo_acodwa.sim.preview import preview
            counts = preview(Path(args.scenario), Path(args.out), args.ego)
            print(f"wrote {args.out}: {counts}")
            return 0
        if args.command == "report":
            from sumo_acodwa.study.report import report_cli
            return report_cli(args)
        return 2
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


def _cmd_run(args: argparse.Namespace, sumo_args: list[str]) -> int:
    from sumo_acodwa.sim.cosim import RunOptions, run_scenario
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
                      traci=args.traci)
    res = run_scenario(opts, cfg)
    s = res.summary
    print(f"{s['scenario']}: {s['planner']} ({s['global_planner']} route), seed {s['seed']}: {s['end_reason']} "
          f"after {s['steps']} steps ({s['sim_time_s']:.1f} s simulated)")
    print(f"  path {s['path_length_m']:.1f} m, route {s['route_length_m']:.1f} m, min clearance "
          f"{s['min_clearance_m']:.2f} m, collisions: ours {int(s['collision'])}, SUMO's {s['sumo_collisions']}, "
          f"compute {s['mean_compute_ms']:.1f} ms/step (p95 {s['p95_compute_ms']:.1f})")
    print(f"  outputs in {res.out_dir}/")
    if res.error:
        print(f"error: {res.error}", file=sys.stderr)
    return res.exit_code
