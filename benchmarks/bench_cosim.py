"""Wall time per simulation step: the co-simulation against plain SUMO, in one run (by hand).

Both on the same scenario (default: the shipped corridor_dense): the co-simulation (ACO-DWA),
then plain SUMO through libsumo for the same number of steps, with the run's SUMO options and
seed and the ego driven by SUMO's own model. Each in its own process (libsumo holds one
simulation per process). Plain SUMO's figure is one ``simulationStep`` timed alone, over all
steps and over the steps with the ego still in the network (under SUMO's model it reaches the
end of its route after about half the steps); the co-simulation's SUMO step is timed the same
way inside the run (``backend.step`` wrapped), beside the agent's own step (TraCI reads, the
scene, the controller, the commands; the first step's route included). On corridor_dense (15
vehicles, 14 of them parked or stopped) a SUMO step is a few tens of microseconds: the figure
is small because the simulation is, not because nothing is timed.

With ``--baseline`` (a checkout of the code before a change, e.g. ``git worktree add /tmp/base
ffd62c1``) the co-simulation also runs with the baseline's code, one after the other in this
session, and issue 14's targets are printed beside both figures: the controller step (item 3:
mean <= 3 ms) and the whole run (item 4: <= 4 s wall), with the process's peak memory (at most
1.2x the baseline's). The machine is shared: ``--rounds`` repeats both, alternating which runs first, and keeps each
one's best; the medians of the whole run's figures follow the table.

    python benchmarks/bench_cosim.py [scenario.sumocfg] [--global-planner aco|astar]
                                     [--baseline /tmp/base] [--rounds 2]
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
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

# plain SUMO: the same scenario with the co-simulation's SUMO options and seed, the ego driven by
# SUMO's own model; each simulationStep timed alone, and whether the ego was in the simulation
# (it leaves the network at the end of its route, after which SUMO steps only the other vehicles)
PLAIN = r"""
import json, sys, time, libsumo
from sumo_acodwa.sim.backend import SUMO_DEFAULTS
cfg, n, seed = sys.argv[1], int(sys.argv[2]), sys.argv[3]
libsumo.start(["sumo", "-c", cfg, *SUMO_DEFAULTS, "--seed", seed])
step_s, ego = [], []
for _ in range(n):
    t0 = time.perf_counter()
    libsumo.simulationStep()
    step_s.append(time.perf_counter() - t0)
    ego.append("ego" in libsumo.vehicle.getIDList())
libsumo.close()
print(json.dumps({"steps": n, "step_s": step_s, "ego": ego}))
"""

# the CLI in this process, then its peak resident memory (libsumo runs in-process, so SUMO's counts)
# and the time of SUMO's own simulation steps inside the run (backend.step wrapped)
RUN = r"""
import resource, sys, time
from sumo_acodwa.sim import backend
from sumo_acodwa.cli import main
_step, _spent = backend.step, [0.0, 0]
def _timed_step(b):
    t0 = time.perf_counter()
    try:
        _step(b)
    finally:
        _spent[0] += time.perf_counter() - t0
        _spent[1] += 1
backend.step = _timed_step
try:
    rc = main(sys.argv[1:])
finally:
    print("PEAK_RSS_KB", resource.getrusage(resource.RUSAGE_SELF).ru_maxrss, file=sys.stderr)
    print("SUMO_STEPS", _spent[1], _spent[0], file=sys.stderr)
sys.exit(rc)
"""


def cosim(code: Path, scenario: str, planner: str, plot: bool) -> dict:
    """One co-simulation run with ``code`` first on the path: per-step compute, wall times, peak RSS."""
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "run"
        args = ["run", scenario, "--out", str(out), "--global-planner", planner] + ([] if plot else ["--no-plot"])
        env = dict(os.environ, PYTHONPATH=str(code))
        t0 = time.perf_counter()
        r = subprocess.run([sys.executable, "-c", RUN, *args], capture_output=True, text=True, env=env, cwd=str(code))
        total = time.perf_counter() - t0
        if r.returncode not in (0, 1):
            sys.exit(f"co-simulation with {code} failed: {r.stderr.strip()[-2000:]}")
        with open(out / "steps.csv") as fh:
            rows = list(csv.DictReader(fh))
        with open(out / "summary.csv") as fh:
            summary = next(csv.DictReader(fh))
    peak = [int(line.split()[1]) for line in r.stderr.splitlines() if line.startswith("PEAK_RSS_KB")]
    sumo = [line.split()[1:] for line in r.stderr.splitlines() if line.startswith("SUMO_STEPS")]
    sumo_ms = 1e3 * float(sumo[0][1]) / max(int(sumo[0][0]), 1) if sumo else float("nan")
    ms = sorted(float(x["compute_ms"]) for x in rows[1:])     # the first step plans the route
    return {"steps": len(rows), "ctrl_ms": statistics.fmean(ms), "p95_ms": ms[int(0.95 * (len(ms) - 1))],
            "first_ms": float(rows[0]["compute_ms"]), "loop_s": float(summary["wall_time_s"]), "process_s": total,
            "rss_mb": peak[0] / 1024 if peak else float("nan"), "reached": summary["reached_goal"], "sumo_ms": sumo_ms,
            "min_clear": float(summary["min_clearance_m"])}


def best(runs: list[dict]) -> dict:
    """Each figure's best over the rounds (the least disturbed by the other work on the machine)."""
    out = dict(runs[0])
    for k in ("ctrl_ms", "p95_ms", "first_ms", "loop_s", "process_s", "rss_mb", "sumo_ms"):
        out[k] = min(r[k] for r in runs)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenario", nargs="?", default=str(ROOT / "scenarios/corridor_dense/corridor_dense.sumocfg"))
    ap.add_argument("--global-planner", default="aco", choices=("aco", "astar"))
    ap.add_argument("--baseline", type=Path, help="a checkout of the baseline (git worktree add /tmp/base ffd62c1)")
    ap.add_argument("--rounds", type=int, default=1, help="runs of each code, alternating; the best figure counts")
    ap.add_argument("--plot", action="store_true", help="write trajectory.png as a default run does")
    a = ap.parse_args()
    scenario = str(Path(a.scenario).resolve())
    new_runs, base_runs = [], []
    for k in range(a.rounds):
        # alternating which runs first, so that a drift of the machine's speed favours neither
        order = [(ROOT, new_runs)] + ([(a.baseline.resolve(), base_runs)] if a.baseline is not None else [])
        for code, runs in (order if k % 2 == 0 else order[::-1]):
            runs.append(cosim(code, scenario, a.global_planner, a.plot))
    new = best(new_runs)
    base = best(base_runs) if base_runs else None
    n = new["steps"]
    plain = json.loads(subprocess.run([sys.executable, "-c", PLAIN, scenario, str(n), "42"], capture_output=True,
                                      text=True, check=True, env=dict(os.environ, PYTHONPATH=str(ROOT))).stdout)
    step_ms = [1e3 * x for x in plain["step_s"]]
    with_ego = [x for x, e in zip(step_ms, plain["ego"]) if e]
    plain_ms = statistics.fmean(step_ms)
    plain_ego_ms = statistics.fmean(with_ego) if with_ego else float("nan")
    agent_ms = 1e3 * new["loop_s"] / n        # the agent's step: observe (TraCI, scene), controller, act
    cosim_ms = agent_ms + new["sumo_ms"]      # and SUMO's step
    print(f"scenario {Path(a.scenario).name}, {n} steps of 0.1 s, global planner {a.global_planner}"
          + (f", best of {a.rounds} rounds" if a.rounds > 1 else ""))
    print("  plain SUMO (libsumo, the run's options and seed, SUMO drives the ego), one simulationStep:")
    print(f"    mean over the {n} steps:                 {plain_ms:8.3f} ms/step (median {statistics.median(step_ms):.3f})")
    print(f"    mean over the {len(with_ego)} steps with the ego in:     {plain_ego_ms:8.3f} ms/step "
          f"(the ego leaves the network at the end of its route; the rest step only parked/stopped cars)")
    print(f"  co-simulation, SUMO's simulationStep:        {new['sumo_ms']:8.3f} ms/step (the ego placed by moveToXY)")
    print(f"  co-simulation, controller only:              {new['ctrl_ms']:8.3f} ms/step")
    print(f"  co-simulation, agent step (TraCI reads, scene, controller, commands): {agent_ms:8.3f} ms/step "
          f"({new['loop_s']:.1f} s; process wall time {new['process_s']:.1f} s)")
    print(f"  co-simulation per step (agent + SUMO step):  {cosim_ms:8.3f} ms/step")
    print(f"  ratio co-simulation / plain SUMO (with the ego in): {cosim_ms / plain_ego_ms:.0f}x per step "
          f"(SUMO's step on this 15-vehicle scenario is tens of microseconds; the controller dominates)")
    if base is None:
        return
    print(f"  issue 14 targets, this code ({ROOT}) beside the baseline ({a.baseline}):")
    print(f"  {'':52s} {'this code':>10s} {'baseline':>10s} {'ratio':>7s} {'target':>14s}")

    def row(name: str, key: str, fmt: str, target: str) -> None:
        r = new[key] / base[key] if base[key] else float("nan")
        print(f"  {name:52s} {format(new[key], fmt):>10s} {format(base[key], fmt):>10s} {r:6.2f}x {target:>14s}")
    row("item 3: controller step, mean [ms] (first step left out)", "ctrl_ms", ".2f", "<= 3 ms")
    row("item 3: controller step, p95 [ms]", "p95_ms", ".2f", "")
    row("first step (map, route) [ms]", "first_ms", ".0f", "")
    row("SUMO's simulationStep inside the run [ms]", "sumo_ms", ".3f", "")
    row("item 4: whole run, the control loop's wall time [s]", "loop_s", ".2f", "")
    row("item 4: whole run, process wall time [s]", "process_s", ".2f", "<= 4 s")
    row("peak resident memory of the run [MB]", "rss_mb", ".0f", "<= 1.2x base")
    if a.rounds > 1:
        def med(runs: list[dict], key: str) -> float:
            return statistics.median(r[key] for r in runs)
        print(f"  medians of the {a.rounds} rounds (this code / baseline): process wall "
              f"{med(new_runs, 'process_s'):.2f} / {med(base_runs, 'process_s'):.2f} s, control loop "
              f"{med(new_runs, 'loop_s'):.2f} / {med(base_runs, 'loop_s'):.2f} s, controller step "
              f"{med(new_runs, 'ctrl_ms'):.2f} / {med(base_runs, 'ctrl_ms'):.2f} ms")
    print(f"  steps {new['steps']} / {base['steps']}, reached goal {new['reached']} / {base['reached']}, "
          f"min clearance {new['min_clear']:.4f} / {base['min_clear']:.4f} m (this code / baseline)")


if __name__ == "__main__":
    main()
