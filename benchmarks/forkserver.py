"""How a study's runs start: fresh interpreters against runs forked from a warmed-up process.

    python benchmarks/forkserver.py                  # 8 runs, 2 workers, 3 rounds of each start
    python benchmarks/forkserver.py --runs 8 --workers 2 --rounds 3 --starts fresh,forked
    python benchmarks/forkserver.py --against /tmp/other-checkout   # also fork with another version

A small study (paper_3, ACO-DWA and classic DWA, A* route, at most 20 s simulated, no plots)
runs into fresh directories once per start and round, each batch a ``python -m sumo_acodwa
batch`` of its own (as a user runs it; no fork server or loaded module carries over), the starts in a rotated order each round
(the machine is shared). ``forked`` is the engines' default: the runs are forked from the fork
server once it has warmed up, and start as fresh interpreters until then. ``--against TREE``
adds ``forked@against``: the same with the package of TREE (another checkout, which must
record ``startup_s`` as this one does), measured side by side in the same rounds.

Per batch: the wall time; each run's start-up (from the engine starting the run to the run
entering ``run_scenario``: the result's ``startup_s``), for the forked and the fresh runs
apart; each run's wall time as the engine saw it; the peak resident and proportional set size
of the run processes (sampled every 0.2 s; PSS counts a page that a forked run shares with its
server once, divided among the sharers). Printed: the medians over the rounds (over all runs
of all rounds for the per-run columns).
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parents[1]

STUDY = """
[study]
name = "bench-forkserver"
seed = 21
repeats = {repeats}
timeout_s = 300
plot = false
scenarios = ["{scen}/paper_3/paper_3.sumocfg"]

[overrides]
"run.max_sim_time_s" = 20
"planner.global_planner" = "astar"

[[planners]]
name = "aco-dwa"
local_planner = "aco-dwa"

[[planners]]
name = "dwa"
local_planner = "dwa"
weights = "default"
"""


class Sampler(threading.Thread):
    """Peak RSS and PSS [MB] of the run processes (those working in a ``.work-`` directory) under ``pid``."""

    def __init__(self, pid: int) -> None:
        super().__init__(daemon=True)
        self.pid = pid
        self.stop = threading.Event()
        self.rss: dict[int, float] = {}
        self.pss: dict[int, float] = {}

    def run(self) -> None:
        import psutil
        try:
            top = psutil.Process(self.pid)
        except psutil.Error:
            return
        while not self.stop.is_set():
            try:
                procs = top.children(recursive=True)
            except psutil.Error:
                return
            for p in procs:
                try:
                    if f"{os.sep}.work-" not in p.cwd():
                        continue
                    m = p.memory_full_info()
                except psutil.Error:
                    continue
                self.rss[p.pid] = max(self.rss.get(p.pid, 0.0), m.rss / 2**20)
                self.pss[p.pid] = max(self.pss.get(p.pid, 0.0), m.pss / 2**20)
            self.stop.wait(0.2)


def one_batch(start: str, tree: Path, study: Path, out: Path, workers: int) -> dict[str, Any]:
    """``python -m sumo_acodwa batch`` of ``study`` into ``out``, with the package of ``tree``."""
    cmd = [sys.executable, "-m", "sumo_acodwa", "batch", str(study), "--out", str(out), "--workers", str(workers)]
    env = dict(os.environ, PYTHONPATH=str(tree))
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd + (["--fresh-interpreters"] if start == "fresh" else []), env=env, cwd=str(tree),
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    sampler = Sampler(proc.pid)
    sampler.start()
    _, err = proc.communicate()
    wall = time.perf_counter() - t0
    sampler.stop.set()
    sampler.join()
    if proc.returncode != 0:
        raise SystemExit(f"{start} ({tree}): the batch failed (exit code {proc.returncode}):\n{err[-2000:]}")
    forked: list[float] = []
    fresh: list[float] = []
    for d in (out / "runs").iterdir():
        task = json.loads((d / "task.json").read_text(encoding="utf-8"))
        result = json.loads((d / "result.json").read_text(encoding="utf-8"))
        (fresh if task["parent_pid"] == proc.pid else forked).append(float(result["startup_s"]))
    with open(out / "summary.csv", newline="", encoding="utf-8") as fh:
        run_wall = [float(r["run_wall_s"]) for r in csv.DictReader(fh)]
    return {"wall_s": wall, "forked_startup_s": forked, "fresh_startup_s": fresh, "run_wall_s": run_wall,
            "peak_rss_mb": max(sampler.rss.values(), default=float("nan")),
            "peak_pss_mb": max(sampler.pss.values(), default=float("nan"))}


def _med(xs: list[float]) -> str:
    return f"{statistics.median(xs):7.2f}" if xs else "      -"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=int, default=8, help="runs per batch (a multiple of 2)")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--starts", default="fresh,forked",
                    help="comma-separated start methods: fresh (a new interpreter per run), forked")
    ap.add_argument("--against", type=Path, metavar="TREE",
                    help="also fork the runs with the package in TREE (a checkout of another version)")
    args = ap.parse_args(argv)
    starts = [s.strip() for s in args.starts.split(",") if s.strip()]
    if args.runs < 2 or args.runs % 2 or not starts or set(starts) - {"fresh", "forked"}:
        print("forkserver.py: --runs must be an even number >= 2 and --starts a list of fresh, forked",
              file=sys.stderr)
        return 2
    if args.against is not None and not (args.against / "sumo_acodwa" / "study" / "engines.py").is_file():
        print(f"forkserver.py: --against {args.against}: no sumo_acodwa package there", file=sys.stderr)
        return 2
    trees = {s: REPO for s in starts}
    if args.against is not None:
        trees["forked@against"] = args.against.resolve()
    tmp = Path(tempfile.mkdtemp(prefix="bench-forkserver-"))
    study = tmp / "study.toml"
    study.write_text(STUDY.format(repeats=args.runs // 2, scen=(REPO / "scenarios").as_posix()), encoding="utf-8")
    got: dict[str, list[dict[str, Any]]] = {s: [] for s in trees}
    names = list(trees)
    print(f"load average before: {os.getloadavg()[0]:.2f}")
    for rnd in range(args.rounds):
        for name in names[rnd % len(names):] + names[:rnd % len(names)]:
            start = name.partition("@")[0]
            r = one_batch(start, trees[name], study, tmp / f"{name.replace('@', '-')}-{rnd}", args.workers)
            got[name].append(r)
            print(f"round {rnd} {name:15s} batch {r['wall_s']:6.1f} s;  {len(r['forked_startup_s'])} forked,"
                  f" start-up {_med(r['forked_startup_s'])} s;  {len(r['fresh_startup_s'])} fresh,"
                  f" start-up {_med(r['fresh_startup_s'])} s;  peak RSS {r['peak_rss_mb']:.0f} MB,"
                  f" PSS {r['peak_pss_mb']:.0f} MB", flush=True)
    print(f"load average after: {os.getloadavg()[0]:.2f}")
    print(f"median of {args.rounds} rounds ({args.runs} runs, {args.workers} workers):")
    print("start            batch_s  forked_startup_s  fresh_startup_s  run_wall_s  peak_rss_mb  peak_pss_mb")
    for name, rs in got.items():
        print(f"{name:15s} {statistics.median(r['wall_s'] for r in rs):7.1f}"
              f"  {_med([x for r in rs for x in r['forked_startup_s']]):>16s}"
              f"  {_med([x for r in rs for x in r['fresh_startup_s']]):>15s}"
              f"  {_med([x for r in rs for x in r['run_wall_s']]):>10s}"
              f"  {statistics.median(r['peak_rss_mb'] for r in rs):11.0f}"
              f"  {statistics.median(r['peak_pss_mb'] for r in rs):11.0f}")
    if args.against is not None:
        print(f"forked@against: {args.against}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
