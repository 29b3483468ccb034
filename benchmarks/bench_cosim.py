"""Wall time per simulation step: the co-simulation against plain SUMO, in one run (by hand).

Both on the same scenario (default: the shipped corridor_dense): first plain SUMO through
libsumo with the ego driven by SUMO's own model, then the co-simulation (ACO-DWA) for the
same number of steps. Each in its own process (libsumo holds one simulation per process).

    python benchmarks/bench_cosim.py [scenario.sumocfg] [--global-planner aco|astar]
"""

from __future__ import annotations

import argparse
import csv
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

PLAIN = r"""
import json, sys, time, libsumo
cfg, n = sys.argv[1], int(sys.argv[2])
libsumo.start(["sumo", "-c", cfg, "--no-step-log", "true", "--seed", "42"])
t0 = time.perf_counter()
for _ in range(n):
    libsumo.simulationStep()
    libsumo.vehicle.getPosition("ego") if "ego" in libsumo.vehicle.getIDList() else None
dt = time.perf_counter() - t0
libsumo.close()
print(json.dumps({"steps": n, "seconds": dt}))
"""


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenario", nargs="?", default=str(ROOT / "scenarios/corridor_dense/corridor_dense.sumocfg"))
    ap.add_argument("--global-planner", default="aco", choices=("aco", "astar"))
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "run"
        t0 = time.perf_counter()
        r = subprocess.run([sys.executable, "-m", "sumo_acodwa", "run", a.scenario, "--out", str(out), "--no-plot",
                            "--global-planner", a.global_planner], capture_output=True, text=True)
        total = time.perf_counter() - t0
        if r.returncode not in (0, 1):
            sys.exit(f"co-simulation failed: {r.stderr.strip()}")
        rows = list(csv.DictReader(open(out / "steps.csv")))
        summary = next(csv.DictReader(open(out / "summary.csv")))
        n = len(rows)
        plain = json.loads(subprocess.run([sys.executable, "-c", PLAIN, a.scenario, str(n)], capture_output=True,
                                          text=True, check=True).stdout)
    ctrl_ms = sum(float(x["compute_ms"]) for x in rows) / n
    loop_s = float(summary["wall_time_s"])
    plain_ms = 1e3 * plain["seconds"] / n
    print(f"scenario {Path(a.scenario).name}, {n} steps of 0.1 s, global planner {a.global_planner}")
    print(f"  plain SUMO (libsumo, SUMO drives the ego):   {plain_ms:8.3f} ms/step")
    print(f"  co-simulation, controller only:              {ctrl_ms:8.3f} ms/step")
    print(f"  co-simulation, whole run incl. start-up:     {1e3 * loop_s / n:8.3f} ms/step "
          f"({loop_s:.1f} s; process wall time {total:.1f} s)")
    print(f"  ratio co-simulation / plain SUMO: {1e3 * loop_s / n / plain_ms:.1f}x whole run, "
          f"{(ctrl_ms + plain_ms) / plain_ms:.1f}x per step without start-up (target <= 5x)")


if __name__ == "__main__":
    main()
