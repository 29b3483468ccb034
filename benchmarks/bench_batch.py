"""Batch throughput: runs per hour with 1 worker against N workers, measured in one go.

    python benchmarks/bench_batch.py                 # 1 vs 2 workers, local engine, 12 runs each
    python benchmarks/bench_batch.py --seeds 6 --engine dask --workers 2

The same small study (paper_3 and paper_4, ACO-DWA and classic DWA, A* route, at most 20 s
simulated, no plots) runs into fresh directories, first with 1 worker, then with N (with Dask,
each measurement includes starting its LocalCluster). Each run
is its own process, so on an otherwise idle machine with N cores the ratio should approach N
(the target on 2 cores is >= 1.8x); other load on the machine lowers it, so the 1-minute
load average is printed before and after.
"""

from __future__ import annotations

import argparse
import os
import resource
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from sumo_acodwa.study.runner import run_study  # noqa: E402

STUDY = """
[study]
name = "bench"
seed = 11
repeats = {seeds}
timeout_s = 300
plot = false
scenarios = ["{scen}/paper_3/paper_3.sumocfg", "{scen}/paper_4/paper_4.sumocfg"]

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


def _children_cpu_s() -> float:
    ru = resource.getrusage(resource.RUSAGE_CHILDREN)
    return ru.ru_utime + ru.ru_stime


def measure(study: Path, out: Path, engine: str, workers: int) -> tuple[int, float, float]:
    """(runs, wall time [s], CPU time of the run processes [s]; local engine only, else nan)."""
    c0, t0 = _children_cpu_s(), time.perf_counter()
    res = run_study(study, out=out, engine=engine, workers=workers)
    dt, cpu = time.perf_counter() - t0, _children_cpu_s() - c0
    if not res.all_ok:
        raise SystemExit(f"bench: {workers} worker(s): not every run was ok: {res.counts}")
    return len(res.ran), dt, cpu if engine == "local" else float("nan")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=3, help="seeds per scenario x planner (runs = 4 x seeds; default 3)")
    ap.add_argument("--workers", type=int, default=2, help="the parallel case (default 2)")
    ap.add_argument("--engine", choices=("local", "dask"), default="local")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="bench_batch_") as tmp:
        study = Path(tmp) / "bench.toml"
        study.write_text(STUDY.format(seeds=args.seeds, scen=(REPO / "scenarios").as_posix()), encoding="utf-8")
        print(f"engine {args.engine}, {os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f} before")
        rates, cores = {}, {}
        for w in (1, args.workers):
            n, dt, cpu = measure(study, Path(tmp) / f"w{w}", args.engine, w)
            rates[w], cores[w] = 3600.0 * n / dt, cpu / dt
            got = f"; the runs got {cores[w]:.2f} cores on average" if args.engine == "local" else ""
            print(f"  {w} worker(s): {n} runs in {dt:6.1f} s = {rates[w]:7.0f} runs/hour{got}")
        ratio = rates[args.workers] / rates[1]
        print(f"load average {os.getloadavg()[0]:.2f} after")
        print(f"speed-up {args.workers} vs 1 worker(s): {ratio:.2f}x (target >= {0.9 * args.workers:.1f}x)")
        if args.engine == "local":
            # Runs per CPU-second, N workers against 1: 1.0 = no parallel overhead. Below the target
            # with this near 1.0 means the machine's cores were busy with other work, not batch overhead.
            print(f"  cores obtained {cores[args.workers] / cores[1]:.2f}x; work per core "
                  f"{ratio / (cores[args.workers] / cores[1]):.2f}x of the 1-worker case")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
