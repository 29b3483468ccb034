"""Passable fields: planners against the Hybrid A* oracle on generated fields of every kind (run by hand).

Fields from ``generate_scenario(..., allow_blocked=True)`` on the corridor and the plaza,
cycling through the densities (sparse to very dense), every fourth corridor field with
moving traffic in the westbound lanes, and the corridor fields two after those closed by a gate
across the whole road with one gap (:func:`add_gate`; ego width + 2 x 0.1 to 0.55 m), so that
tight and blocked fields occur at all (the generator's own draws are nearly always
comfortable). Each field is classified by
:func:`~sumo_acodwa.planning.passage.classify_passage` on the field *as SUMO loads it*
(its own process: libsumo, the ego placed at its start, one step, the stopped and parked
vehicles, POIs and polygons of the Scene) into "comfortable" (a kinematic path, no
reversing, 0.4 m on every side), "tight" (only with >= 0.2 m) or "blocked". Then every
planner runs it in SUMO (``python -m sumo_acodwa run``, its own process, a wall-time limit)
and summary.csv is read.

What must be shown (issue 11): reached >= 98 % on comfortable fields, 0 contacts by exact
geometry, on tight fields reached or refused (exit 2), on blocked fields exit 2, and the
driven path no longer than 1.15 x the Hybrid A* path.

    python benchmarks/passable.py --fields 200 --workers 2 --planners aco-dwa,dwa --out DIR

Writes ``DIR/rows.jsonl`` as runs end, then ``DIR/runs.csv`` (one row per field x planner) and
``DIR/table.md`` (with the per-step compute times over every run's steps.csv: issue 14's p99 and
max, with and without replans); prints the table. ``--report`` rebuilds the last two from rows.jsonl (a run cut short).
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import subprocess
import sys
import tempfile
import time
from collections import defaultdict
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))   # runlib beside this file

DENSITIES = ["sparse", "dense", "very_dense", "10", "20"]
NETWORKS = ["corridor", "plaza"]
KINDS = ("comfortable", "tight", "blocked")
COMFORTABLE_M, MINIMUM_M = 0.4, 0.2
ROW_COLUMNS = ["network", "density", "seed", "moving_vph", "pinch_margin_m", "gate_gap_m", "kind", "oracle_margin_m", "oracle_length_m",
               "oracle_s", "planner", "status", "exit", "end_reason", "collision", "sumo_collisions",
               "min_clearance_m", "path_length_m", "path_ratio", "steps", "sim_time_s", "wall_s", "message",
               "scenario"]


PINCH_MARGINS_M = (0.1, 0.3, 0.55, 0.25, 0.45)   # the gate's gap = ego width + 2 x this, cycled


def field_spec(k: int) -> dict:
    """Field k: networks alternate, densities cycle over each network's fields, every 4th corridor
    field carries 600 veh/h of moving traffic, and the corridor fields between those get a gate
    across the whole road (see :func:`add_gate`) whose gap leaves the ego a margin from
    :data:`PINCH_MARGINS_M` per side -- so that some fields are tight or blocked."""
    net = NETWORKS[k % 2]
    j = k // 2
    moving = 600.0 if net == "corridor" and j % 4 == 3 else 0.0
    pinch = PINCH_MARGINS_M[(j // 4) % len(PINCH_MARGINS_M)] if net == "corridor" and j % 4 == 1 else None
    return {"network": net, "density": DENSITIES[j % len(DENSITIES)], "seed": 2000 + k, "moving_vph": moving,
            "pinch_margin_m": pinch}


EGO_WIDTH_M = 1.8
CORRIDOR_Y_M = (-14.0, 7.0)      # the corridor network's road edges (six 3.5 m lanes)


def add_gate(add_file: Path, seed: int, margin_m: float, thickness_m: float = 0.5) -> dict:
    """Close the corridor with two barrier polygons across the whole road at a random x in the
    field's middle, leaving one gap of ego width + 2 x ``margin_m`` at a random lateral position
    in the eastbound carriageway. The oracle then classifies the field as it is."""
    import numpy as np
    rng = np.random.default_rng(10_000 + seed)
    x0 = float(rng.uniform(90.0, 150.0))
    gap = EGO_WIDTH_M + 2.0 * margin_m
    yc = float(rng.uniform(-12.0, -2.0))
    lo, hi = CORRIDOR_Y_M
    polys = []
    for k, (ya, yb) in enumerate(((lo - 0.5, yc - gap / 2), (yc + gap / 2, hi + 0.5))):
        pts = [(x0, ya), (x0 + thickness_m, ya), (x0 + thickness_m, yb), (x0, yb), (x0, ya)]
        shape = " ".join(f"{x:.3f},{y:.3f}" for x, y in pts)
        polys.append(f'    <poly id="gate_{k}" type="barrier" shape="{shape}" fill="1" color="red"/>')
    text = add_file.read_text(encoding="utf-8")
    add_file.write_text(text.replace("</additional>", "\n".join(polys) + "\n</additional>"), encoding="utf-8")
    return {"gate_x_m": round(x0, 3), "gate_gap_m": round(gap, 3), "gate_y_m": round(yc, 3)}


# ----------------------------------------------------------------------------- oracle (own process)

def classify_scenario(cfg_path: Path, ego_id: str = "ego") -> dict:
    """The oracle's verdict on the field as SUMO loads it (run in a fresh process: libsumo)."""
    import numpy as np

    from sumo_acodwa.config import Config
    from sumo_acodwa.planning.passage import classify_passage
    from sumo_acodwa.scenario.files import read_scenario
    from sumo_acodwa.sim import backend as be
    from sumo_acodwa.sim.cosim import start_pose, wait_for_ego
    from sumo_acodwa.sim.scene import Scene, drivable_area, read_net

    cfg = Config()
    scn = read_scenario(cfg_path, ego_id)
    b = be.start(["-c", str(scn.cfg), *be.SUMO_DEFAULTS])
    try:
        wait_for_ego(b, scn, ego_id)
        area = drivable_area(scn.net, read_net(scn.net))
        scene = Scene(b, ego_id, area, cfg.run.context_radius_m)
        sx, sy, syaw = start_pose(scn, scene)
        scene.place(sx, sy, syaw, 0.0)      # as the run does: placed, stepped until the stop events
        for _ in range(1 + cfg.run.settle_steps):   # (parked cars moving into their spaces) settle
            be.step(b)
            if not scene.update_static():
                break
            scene.place(sx, sy, syaw, 0.0)
        static = scene.static()
        goal = scn.ego.point_param("goal", 2)
        goal = (float(goal[0]), float(goal[1]))
    finally:
        b.close()
    t0 = time.perf_counter()
    p = classify_passage(area, static, (sx, sy, syaw), goal, scene.length, scene.width, cfg.vehicle,
                         COMFORTABLE_M, MINIMUM_M, reverse=False, field_cell_m=cfg.map.field_cell_m,
                         cfg=cfg.hybrid, goal_tolerance_m=cfg.planner.goal_tolerance_m,
                         area_margin_m=cfg.map.area_margin_m)
    return {"kind": p.kind, "oracle_margin_m": p.margin_m,
            "oracle_length_m": p.path.length_m if p.path is not None else math.nan,
            "oracle_s": time.perf_counter() - t0, "n_static": int(static.n), "detail": p.detail[-300:],
            "start": [sx, sy, syaw], "goal": list(goal), "n_checked": int(np.size(static.ids))}


# ----------------------------------------------------------------------------- one field

def run_planner(cfg_path: Path, out: Path, planner: str, seed: int, limit_s: float) -> dict:
    """One run in its own process; the row read from its summary.csv and its exit code."""
    from runlib import run_cli
    row, s = run_cli(cfg_path, out, planner, seed, limit_s, ("--no-plot",))
    if s is None:
        return row
    return {**row, "end_reason": s["end_reason"], "collision": int(s["collision"] == "1"),
            "sumo_collisions": int(s["sumo_collisions"] or 0),
            "min_clearance_m": float(s["min_clearance_m"] or "nan"),
            "path_length_m": float(s["path_length_m"] or "nan"), "steps": int(s["steps"]),
            "sim_time_s": float(s["sim_time_s"] or "nan")}


def run_field(spec: dict, root: Path, planners: list[str], limit_s: float) -> list[dict]:
    from sumo_acodwa.scenario.generate import generate_scenario
    d = root / f"{spec['network']}_{spec['density']}_s{spec['seed']}"
    base = dict(spec)
    try:
        cfg = generate_scenario(spec["network"], spec["density"], spec["seed"], d / "scenario",
                                allow_blocked=True, moving_vph=spec["moving_vph"])
    except Exception as exc:  # noqa: BLE001 - recorded, the benchmark goes on
        return [{**base, "planner": p, "status": "no-field", "kind": "", "message": str(exc)[:300]} for p in planners]
    base["scenario"] = str(cfg)
    if spec.get("pinch_margin_m") is not None:
        base.update(add_gate(next(Path(cfg).parent.glob("*.add.xml")), spec["seed"], spec["pinch_margin_m"]))
    here = Path(__file__).resolve().parents[1]
    r = subprocess.run([sys.executable, str(Path(__file__).resolve()), "--classify", str(cfg)],
                       capture_output=True, text=True, timeout=limit_s, cwd=str(here))
    try:
        verdict = json.loads(r.stdout.strip().splitlines()[-1])
    except (IndexError, json.JSONDecodeError):
        return [{**base, "planner": p, "status": "no-oracle", "kind": "", "message": r.stderr.strip()[-300:]}
                for p in planners]
    (d / "oracle.json").write_text(json.dumps(verdict, indent=1))
    base.update({k: verdict[k] for k in ("kind", "oracle_margin_m", "oracle_length_m", "oracle_s")})
    rows = []
    for p in planners:
        row = {**base, "planner": p, **run_planner(cfg, d / f"run-{p}", p, spec["seed"], limit_s)}
        if row.get("path_length_m") is not None and row.get("end_reason") == "goal" \
                and math.isfinite(base["oracle_length_m"]):
            row["path_ratio"] = row["path_length_m"] / base["oracle_length_m"]
        rows.append(row)
        with open(root / "rows.jsonl", "a", encoding="utf-8") as fh:   # one line per run as it ends
            fh.write(json.dumps(row) + "\n")
        print(f"  {spec['network']:8s} {spec['density']:>10s} s{spec['seed']} {base['kind']:11s} {p:7s} "
              f"{row['status']}/{row.get('end_reason', '')} exit {row.get('exit')} {row.get('wall_s', '')} s",
              flush=True)
    return rows


# ----------------------------------------------------------------------------- report

def _pct(a: int, b: int) -> str:
    return f"{a}/{b} ({100.0 * a / b:.0f} %)" if b else "-"


def table(rows: list[dict]) -> str:
    """Markdown: one line per network x density x planner."""
    groups: dict[tuple, list[dict]] = defaultdict(list)
    for r in rows:
        groups[(r["network"], r["density"], r["planner"])].append(r)
    head = ("| network | density | planner | fields c/t/b | comfortable: reached | contacts | tight: reached / "
            "exit 2 / other | blocked: exit 2 / other | driven / HA* (median, max) |")
    lines = [head, "|" + "---|" * 9]
    order = {d: i for i, d in enumerate(DENSITIES)}
    for (net, dens, pl), rs in sorted(groups.items(), key=lambda kv: (kv[0][0], order.get(kv[0][1], 99), kv[0][2])):
        by = {k: [r for r in rs if r.get("kind") == k] for k in KINDS}
        reached = lambda sub: sum(r.get("end_reason") == "goal" for r in sub)  # noqa: E731
        refused = lambda sub: sum(r.get("exit") == 2 for r in sub)  # noqa: E731
        t = by["tight"]
        b = by["blocked"]
        ratios = sorted(r["path_ratio"] for r in rs if isinstance(r.get("path_ratio"), float))
        rt = f"{ratios[len(ratios) // 2]:.2f}, {ratios[-1]:.2f}" if ratios else "-"
        lines.append(
            f"| {net} | {dens} | {pl} | {len(by['comfortable'])}/{len(t)}/{len(b)} | "
            f"{_pct(reached(by['comfortable']), len(by['comfortable']))} | "
            f"{sum(int(r.get('collision') or 0) for r in rs)} | "
            f"{reached(t)} / {refused(t)} / {len(t) - reached(t) - refused(t)} | "
            f"{refused(b)} / {len(b) - refused(b)} | {rt} |")
    tot: dict[str, list[dict]] = defaultdict(list)
    for r in rows:
        tot[r["planner"]].append(r)
    lines.append("")
    for pl, rs in tot.items():
        c = [r for r in rs if r.get("kind") == "comfortable"]
        ratios = [r["path_ratio"] for r in rs if isinstance(r.get("path_ratio"), float)]
        lines.append(f"- **{pl}**: comfortable reached {_pct(sum(r.get('end_reason') == 'goal' for r in c), len(c))}; "
                     f"contacts {sum(int(r.get('collision') or 0) for r in rs)}; runs with SUMO-reported collisions "
                     f"{sum(int(r.get('sumo_collisions') or 0) > 0 for r in rs)}; timeouts "
                     f"{sum(r.get('status') == 'timeout' for r in rs)}; driven <= 1.15 x HA* on "
                     f"{sum(x <= 1.15 for x in ratios)}/{len(ratios)} reached runs")
    return "\n".join(lines) + "\n"


def failures(rows: list[dict]) -> str:
    out = []
    for r in rows:
        bad = (r.get("kind") == "comfortable" and r.get("end_reason") != "goal") or int(r.get("collision") or 0) \
            or (r.get("kind") == "blocked" and r.get("exit") != 2) \
            or (r.get("kind") == "tight" and r.get("end_reason") != "goal" and r.get("exit") != 2)
        if bad:
            out.append(f"- {r['network']} {r['density']} seed {r['seed']} ({r.get('kind')}) {r['planner']}: "
                       f"{r.get('status')} {r.get('end_reason', '')} exit {r.get('exit')} {r.get('message', '')}")
    return "\n".join(out) + ("\n" if out else "")


def step_times(root: Path) -> str:
    """Per-step compute [ms] over every run's steps.csv (the first step, which plans the first route, left
    out): all steps; the steps with no replan pending or taken; and the step's own compute, without the
    time it waited for the replan worker (``replan_wait_ms``; issue 14's p99 <= 30 ms, max <= 100 ms)."""
    import numpy as np
    by: dict[str, dict[str, list]] = defaultdict(lambda: defaultdict(list))
    for f in sorted(root.glob("*/run-*/steps.csv")):
        with open(f, newline="", encoding="utf-8") as fh:
            rows = list(csv.DictReader(fh))[1:]
        if not rows or "replan_wait_ms" not in rows[0]:
            continue
        c = np.array([float(r["compute_ms"]) for r in rows])
        wt = np.array([float(r["replan_wait_ms"] or 0.0) for r in rows])
        quiet = (wt == 0.0) & np.array([r["replanned"] in ("0", "False", "") for r in rows])
        d = by[f.parent.name.removeprefix("run-")]
        d["all steps"].append(c)
        d["steps without a replan"].append(c[quiet])
        d["own compute (less the wait for the worker)"].append(c - wt)
        d["wait for the replan worker, steps with one"].append(wt[wt > 0.0])
    if not by:
        return ""
    out = ["| planner | steps | n | p50 ms | p99 ms | max ms |", "|---|---|---|---|---|---|"]
    for planner, d in sorted(by.items()):
        for what, parts in d.items():
            v = np.concatenate(parts)
            if len(v):
                out.append(f"| {planner} | {what} | {len(v)} | {np.percentile(v, 50):.2f} | {np.percentile(v, 99):.2f} "
                           f"| {v.max():.1f} |")
    return "\nPer-step compute (steps.csv):\n\n" + "\n".join(out) + "\n"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fields", type=int, default=200)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--planners", default="aco-dwa,dwa", help="comma-separated local planners")
    ap.add_argument("--first", type=int, default=0, help="index of the first field (fields first .. first+N-1)")
    ap.add_argument("--only", help="comma-separated field indices instead of --first/--fields")
    ap.add_argument("--limit-s", type=float, default=600.0, help="wall-time limit per run [s]")
    ap.add_argument("--out", help="keep the fields, runs, runs.csv and table.md here (default: a temporary directory)")
    ap.add_argument("--report", action="store_true",
                    help="only write runs.csv and table.md again from the rows.jsonl already in --out")
    ap.add_argument("--classify", help=argparse.SUPPRESS)   # internal: the oracle for one scenario, as JSON
    a = ap.parse_args()
    if a.classify:
        print(json.dumps(classify_scenario(Path(a.classify))))
        return
    planners = [p.strip() for p in a.planners.split(",") if p.strip()]
    root = Path(a.out) if a.out else Path(tempfile.mkdtemp(prefix="passable-"))
    root.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    if a.report:
        with open(root / "rows.jsonl", encoding="utf-8") as fh:
            rows = [json.loads(ln) for ln in fh if ln.strip()]
        a.fields = len({(r["network"], r["seed"]) for r in rows})
        planners = sorted({r["planner"] for r in rows})
    else:
        with ThreadPoolExecutor(a.workers) as ex:   # each classification and run is its own process
            ks = [int(k) for k in a.only.split(",")] if a.only else range(a.first, a.first + a.fields)
            a.fields = len(ks)
            per_field = list(ex.map(lambda k: run_field(field_spec(k), root, planners, a.limit_s), ks))
        rows = [r for rs in per_field for r in rs]
    with open(root / "runs.csv", "w", newline="", encoding="utf-8") as fh:
        w = csv.DictWriter(fh, ROW_COLUMNS, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    text = (f"{a.fields} generated fields (corridor and plaza; densities {', '.join(DENSITIES)}; every 4th corridor "
            f"field with 600 veh/h moving, every other 4th a gate leaving ego width + 2 x {'/'.join(map(str, PINCH_MARGINS_M))} m), classified by Hybrid A* ({COMFORTABLE_M} / {MINIMUM_M} m, no reverse), "
            f"planners {', '.join(planners)}; {time.perf_counter() - t0:.0f} s on {a.workers} workers\n\n"
            + table(rows) + "\nFailures:\n" + (failures(rows) or "none\n") + step_times(root))
    (root / "table.md").write_text(text, encoding="utf-8")
    print(text)
    print(f"rows in {root / 'runs.csv'}")


if __name__ == "__main__":
    main()
