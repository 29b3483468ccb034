"""Classic DWA against ACO-DWA in a closed loop without SUMO, on seeded dense fields.

Every field is a 90 x 14 m road with parked cars, cones and barriers that A*
proves passable on the inflated raster. Each planner drives each field with
kinematic integration of its commands; collisions and clearances are measured
with exact geometry. Prints one table: success rate, collisions, control steps
to the goal, path length, minimum clearance, compute time; then the steps of
ACO-DWA against each fixed set on the fields both finished.

    python analysis/kinematic_compare.py --fields 30 --obstacles 25 --workers 2
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from concurrent.futures import ProcessPoolExecutor

import numpy as np

from sumo_acodwa.config import Config
from sumo_acodwa.errors import NoPathError
from sumo_acodwa.kinematic import random_field, run_closed_loop

FIXED = ["default", "fig1_high", "fig2_low_heading", "fig3_low_dist_speed"]


def planners() -> list[tuple[str, dict]]:
    out = [(f"dwa:{name}", {"planner.local_planner": "dwa", "dwa.weights": name}) for name in FIXED]
    out.append(("aco-dwa", {"planner.local_planner": "aco-dwa"}))
    return out


def one_field(args: tuple[int, int, str, dict]) -> list[dict]:
    seed, n_obstacles, global_planner, overrides = args
    base = Config().with_overrides({"planner.global_planner": global_planner, **overrides})
    try:
        field = random_field(seed, n_obstacles, base)
    except NoPathError as exc:
        print(f"seed {seed}: skipped, {exc}", file=sys.stderr)
        return []
    rows = []
    for name, over in planners():
        r = run_closed_loop(field, base.with_overrides(over), seed)
        rows.append(dict(planner=name, seed=seed, reached=r.reached, collisions=r.collisions, steps=r.steps,
                         path_length_m=r.path_length_m, min_clearance_m=r.min_clearance_m,
                         compute_ms=r.mean_compute_ms, oscillations=r.oscillations))
    return rows


def summarise(rows: list[dict]) -> str:
    names = [n for n, _ in planners()]
    lines = [f"{'planner':26s} {'success':>9s} {'collisions':>10s} {'steps':>7s} {'path_m':>7s} {'min_clear_m':>11s} {'ms/step':>8s}"]
    for n in names:
        rr = [r for r in rows if r["planner"] == n]
        ok = [r for r in rr if r["reached"]]
        steps = np.mean([r["steps"] for r in ok]) if ok else math.nan
        path = np.mean([r["path_length_m"] for r in ok]) if ok else math.nan
        lines.append(f"{n:26s} {len(ok):4d}/{len(rr):<4d} {sum(r['collisions'] for r in rr):10d} {steps:7.1f} {path:7.1f} "
                     f"{min(r['min_clearance_m'] for r in rr):11.2f} {np.mean([r['compute_ms'] for r in rr]):8.2f}")
    lines.append("")
    lines.append("ACO-DWA control steps against each fixed set, on the fields both reached (negative = fewer):")
    seeds = sorted({r["seed"] for r in rows})
    by = {(r["planner"], r["seed"]): r for r in rows}
    for n in names[:-1]:
        both = [s for s in seeds if by[(n, s)]["reached"] and by[("aco-dwa", s)]["reached"]]
        if not both:
            lines.append(f"  vs {n:24s}: no field reached by both")
            continue
        a = np.mean([by[("aco-dwa", s)]["steps"] for s in both])
        b = np.mean([by[(n, s)]["steps"] for s in both])
        lines.append(f"  vs {n:24s}: {100 * (a - b) / b:+6.1f}% steps ({a:.1f} vs {b:.1f}, {len(both)} fields)")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fields", type=int, default=30)
    ap.add_argument("--obstacles", type=int, default=25)
    ap.add_argument("--first-seed", type=int, default=0)
    ap.add_argument("--global-planner", default="aco", choices=("aco", "astar"))
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="parameter override, e.g. --set adapt.ants=20 (value parsed as JSON)")
    ap.add_argument("--json", help="also write every row to this file")
    a = ap.parse_args(argv)
    overrides = {}
    for kv in a.set:
        k, _, v = kv.partition("=")
        try:
            overrides[k] = json.loads(v)
        except json.JSONDecodeError:
            overrides[k] = v
    jobs = [(s, a.obstacles, a.global_planner, overrides) for s in range(a.first_seed, a.first_seed + a.fields)]
    with ProcessPoolExecutor(a.workers) as ex:
        rows = [r for chunk in ex.map(one_field, jobs) for r in chunk]
    print(f"{a.fields} fields, {a.obstacles} obstacles each, global planner {a.global_planner}, overrides {overrides}")
    print(summarise(rows))
    if a.json:
        with open(a.json, "w") as fh:
            json.dump(rows, fh, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
