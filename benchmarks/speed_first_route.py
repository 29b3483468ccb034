"""Single-ego speed of ``run``: the whole run's CPU time and each Hybrid A* refinement's (the run's first
route among them: its time and expansions), this code beside a baseline checkout, taking turns (run by
hand, not in CI).

Each round runs ``python -m sumo_acodwa run SCENARIO`` in a fresh process for this tree and, with
``--baseline DIR``, for that checkout (its own code: the process's working directory and PYTHONPATH
are DIR), with ``route.hybrid_astar`` wrapped to time each call. Times are CPU seconds (this
process's and its children's: the machine is shared, wall time would time the others too); the peak
RSS is the run's (issue 29: the main job <= 300 MB). Issue 29's single-ego target: corridor_dense's
``run`` <= 4 s warm (numba's cache filled: run once before timing).

    python benchmarks/speed_first_route.py [--baseline /work/main] [--rounds 3]
                                           [--scenario corridor_dense] [-- --set planner.lane_body_cost=0]
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

#: the child: runs the CLI with drivable_route's Hybrid A* timed, then prints one JSON line
CHILD = r"""
import json, resource, sys, time
import sumo_acodwa.planning.route as route
real = route.hybrid_astar
calls = []
def timed(*a, **k):
    t0 = time.process_time()
    try:
        p = real(*a, **k)
    except Exception as exc:
        calls.append({"cpu_s": time.process_time() - t0, "error": type(exc).__name__})
        raise
    calls.append({"cpu_s": time.process_time() - t0, "expansions": p.expansions, "length_m": p.length_m,
                  "min_clearance_m": p.min_clearance_m})
    return p
route.hybrid_astar = timed
from sumo_acodwa.cli import main
code = main(sys.argv[1:])
rss_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0   # SUMO (libsumo) runs in this process
print("\nSPEED " + json.dumps({"code": code, "calls": calls, "rss_mb": rss_mb}))
"""


def one_run(tree: Path, scenario: str, extra: list[str]) -> dict:
    """One ``run`` of ``scenario`` with the code of ``tree``: CPU [s], peak RSS [MB], steps, the calls."""
    cfg = tree / "scenarios" / scenario / f"{scenario}.sumocfg"
    with tempfile.TemporaryDirectory() as out:
        env = dict(os.environ, PYTHONPATH=str(tree))
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        res = subprocess.run([sys.executable, "-c", CHILD, "run", str(cfg), "--out", out, "--no-plot", *extra],
                             cwd=tree, env=env, capture_output=True, text=True)
        wall = time.perf_counter() - t0
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
    line = next((ln for ln in res.stdout.splitlines() if ln.startswith("SPEED ")), None)
    if line is None:
        raise SystemExit(f"{tree}: run failed\n{res.stdout[-2000:]}\n{res.stderr[-2000:]}")
    got = json.loads(line[6:])
    ends = [ln.split(":", 1)[-1].split(",")[-1].strip() for ln in res.stdout.splitlines()
            if " after " in ln and " steps " in ln]
    return {"cpu_s": (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime), "wall_s": wall,
            "rss_mb": got["rss_mb"], "result": "; ".join(ends), "calls": got["calls"]}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--baseline", type=Path, help="a checkout of the code to compare with (e.g. /work/main)")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--scenario", default="corridor_dense")
    args, extra = ap.parse_known_args()
    extra = [a for a in extra if a != "--"]
    trees = {"this": ROOT} | ({"baseline": args.baseline.resolve()} if args.baseline else {})
    for tree in trees.values():            # warm numba's cache: not timed
        one_run(tree, args.scenario, extra)
    runs: dict[str, list[dict]] = {k: [] for k in trees}
    for _ in range(args.rounds):
        for name, tree in trees.items():
            runs[name].append(one_run(tree, args.scenario, extra))
    print(f"{args.scenario}: {args.rounds} rounds, CPU seconds (median, all), peak RSS of the run")
    for name, rs in runs.items():
        first = rs[-1]["calls"][0] if rs[-1]["calls"] else {}
        each = ", ".join(f"{r['cpu_s']:.2f}" for r in rs)
        print(f"  {name:8s} run {statistics.median(r['cpu_s'] for r in rs):5.2f} s "
              f"({each}), RSS {max(r['rss_mb'] for r in rs):.0f} MB; "
              f"first Hybrid A* {statistics.median(r['calls'][0]['cpu_s'] for r in rs if r['calls']):.3f} s, "
              f"{first.get('expansions', '-')} expansions; {len(rs[-1]['calls'])} Hybrid A* call(s); "
              f"{rs[-1]['result']}")


if __name__ == "__main__":
    main()
