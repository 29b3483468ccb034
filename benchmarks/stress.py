"""Safety under stress: ACO-DWA on many generated fields in SUMO (run by hand; a subset runs in the tests).

Fields from `generate` on the corridor, cycling through the densities (sparse, dense,
very_dense, and two numeric ones), every fourth with moving traffic in the free lanes.
Each run is its own process with a wall-time limit. Reports the success rate, collisions
by the project's exact geometry, and runs that did not end (timeouts).

    python benchmarks/stress.py --fields 200 --workers 2 [--global-planner astar] [--out DIR]
"""

from __future__ import annotations

import argparse
import csv
import json
import subprocess
import sys
import tempfile
import time
from collections import Counter
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

DENSITIES = ["sparse", "dense", "very_dense", "10", "20"]


def field_spec(k: int) -> dict:
    return {"seed": 1000 + k, "density": DENSITIES[k % len(DENSITIES)], "moving": 600.0 if k % 4 == 3 else 0.0}


def run_one(spec: dict, root: Path, global_planner: str, limit_s: float) -> dict:
    from sumo_acodwa.scenario.generate import generate_scenario
    d = root / f"f{spec['seed']}"
    row = dict(spec)
    try:
        cfg = generate_scenario("corridor", spec["density"], spec["seed"], d / "scenario", moving_vph=spec["moving"])
    except Exception as exc:  # noqa: BLE001 - recorded, the stress run goes on
        return {**row, "status": "no-field", "error": str(exc)}
    t0 = time.perf_counter()
    try:
        r = subprocess.run([sys.executable, "-m", "sumo_acodwa", "run", str(cfg), "--out", str(d / "run"), "--no-plot",
                            "--global-planner", global_planner, "--seed", str(spec["seed"])],
                           capture_output=True, text=True, timeout=limit_s)
    except subprocess.TimeoutExpired:
        return {**row, "status": "timeout", "wall_s": limit_s}
    row["wall_s"] = time.perf_counter() - t0
    summ = d / "run" / "summary.csv"
    if not summ.exists():
        return {**row, "status": "failed", "error": r.stderr.strip()[-300:]}
    with open(summ) as fh:
        s = next(csv.DictReader(fh))
    return {**row, "status": "ok", "end_reason": s["end_reason"], "collision": s["collision"] == "1",
            "steps": int(s["steps"]), "min_clearance_m": float(s["min_clearance_m"] or "nan"),
            "sumo_collisions": int(s["sumo_collisions"]), "exit": r.returncode}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fields", type=int, default=200)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--global-planner", default="astar", choices=("aco", "astar"))
    ap.add_argument("--limit-s", type=float, default=600.0, help="wall-time limit per run [s]")
    ap.add_argument("--out", help="keep the fields and runs here (default: a temporary directory)")
    ap.add_argument("--json", help="write every row to this file")
    a = ap.parse_args()
    root = Path(a.out) if a.out else Path(tempfile.mkdtemp(prefix="stress-"))
    t0 = time.perf_counter()
    with ThreadPoolExecutor(a.workers) as ex:   # each run is its own process
        rows = list(ex.map(lambda k: run_one(field_spec(k), root, a.global_planner, a.limit_s), range(a.fields)))
    ran = [r for r in rows if r["status"] == "ok"]
    reasons = Counter(r["end_reason"] for r in ran)
    print(f"{a.fields} generated corridor fields (densities {', '.join(DENSITIES)}; every 4th with 600 veh/h of "
          f"moving traffic), ACO-DWA, {a.global_planner} route, {time.perf_counter() - t0:.0f} s on {a.workers} workers")
    print(f"  fields generated and run: {len(ran)}; not generated (no passage in 200 draws): "
          f"{sum(r['status'] == 'no-field' for r in rows)}; runs that did not end within {a.limit_s:.0f} s: "
          f"{sum(r['status'] == 'timeout' for r in rows)}; failed: {sum(r['status'] == 'failed' for r in rows)}")
    print(f"  end reasons: {dict(reasons)}; success rate {reasons['goal'] / max(len(ran), 1):.1%}")
    print(f"  collisions (exact geometry): {sum(r['collision'] for r in ran)}; runs with SUMO-reported collisions: "
          f"{sum(r['sumo_collisions'] > 0 for r in ran)}; smallest clearance "
          f"{min((r['min_clearance_m'] for r in ran), default=float('nan')):.2f} m")
    for dens in DENSITIES:
        sub = [r for r in ran if r["density"] == dens]
        if sub:
            print(f"    {dens:>10s}: {sum(r['end_reason'] == 'goal' for r in sub)}/{len(sub)} reached")
    mov = [r for r in ran if r["moving"] > 0]
    print(f"    with moving traffic: {sum(r['end_reason'] == 'goal' for r in mov)}/{len(mov)} reached, "
          f"{sum(r['collision'] for r in mov)} collisions")
    if a.json:
        Path(a.json).write_text(json.dumps(rows, indent=1))


if __name__ == "__main__":
    main()
