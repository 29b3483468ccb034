"""The paper's Table 5 in SUMO: classic DWA beside ACO-DWA for 3, 4 and 5 obstacles.

    python -m sumo_acodwa batch scenarios/studies/paper.toml --out studies/paper
    python analysis/paper_table5.py studies/paper [--out docs/tables]

Columns as in the paper: safety distance (the smallest clearance along the run, exact
geometry), iteration steps (control steps from start to goal), total time (simulated time
to the goal, and the planner's computing time) and total distance (path length); each the
mean over the study's seeds with a 95 % confidence interval, on runs that reached the
goal. The paper's own figures beside ours, and the headline ratios: % fewer steps and %
less time of ACO-DWA against classic DWA, paired by scenario and seed, against the default
fixed set and against the best fixed set of each scenario.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import PLANNER_LABELS, ROOT, fnum, reached, stat, study_rows, success  # noqa: E402

PAPER = {3: (0.246, 339, 17.801, 15.320), 4: (0.213, 350, 18.091, 15.231), 5: (0.177, 407, 17.443, 14.998)}
FIXED = ["dwa-default", "dwa-fig1_high", "dwa-fig2_low_heading", "dwa-fig3_low_dist_speed"]


def ci(m: float, lo: float, hi: float, d: int = 1) -> str:
    if math.isnan(m):
        return "n/a"
    if math.isnan(lo):
        return f"{m:.{d}f}"
    return f"{m:.{d}f} [{lo:.{d}f}, {hi:.{d}f}]"


def value(r: dict, key: str) -> float:
    """A summary value; ``compute_s`` is the planner's total computing time of the run [s]:
    ``mean_compute_ms`` is the mean over the steps without a route replan, the replans' own time
    is ``replan_total_ms`` (0 where the run had none; old summaries without the column count as 0)."""
    if key == "compute_s":
        replans = fnum(r, "replans") if r.get("replans") not in (None, "") else 0.0
        extra = fnum(r, "replan_total_ms") if r.get("replan_total_ms") not in (None, "") else 0.0
        return (fnum(r, "mean_compute_ms") * (fnum(r, "steps") - replans) + extra) / 1e3
    return fnum(r, key)


def paired(rows, a: str, b: str, key: str) -> tuple[float, float, float, int]:
    """Mean % change of ``key`` of planner a against b over runs both reached, paired by scenario+seed."""
    from sumo_acodwa.study.stats import mean_ci
    by = {(r["scenario"], r["seed"], r["planner"]): r for r in rows}
    ch = []
    for (scn, seed, p), r in by.items():
        if p != a or not reached(r):
            continue
        o = by.get((scn, seed, b))
        if o is not None and reached(o) and value(o, key) > 0:
            ch.append(100.0 * (value(r, key) - value(o, key)) / value(o, key))
    m, lo, hi, n = mean_ci(ch)
    return m, lo, hi, n


def best_fixed(sel: list[dict]) -> str:
    """The fixed set that reached the goal most often here, then with the fewest mean steps."""
    def rank(q: str):
        rr = [r for r in sel if r["planner"] == q]
        ok = [fnum(r, "steps") for r in rr if reached(r)]
        return (-len(ok) / max(len(rr), 1), stat(ok)[0] if ok else math.inf)
    return min(FIXED, key=rank)


def table(rows, speed: str) -> tuple[list[str], dict]:
    lines = [f"### Start speed {speed}", "",
             "| obstacles | planner | reached | safety dist [m] | iteration steps | total time [s] | compute [s] | total distance [m] |",
             "|---|---|---|---|---|---|---|---|"]
    heads = {}
    for n in (3, 4, 5):
        name = f"paper_{n}" + ("_fast" if speed == "50 km/h" else "")
        sel = [r for r in rows if Path(r["scenario"]).stem == name]
        if not sel:
            continue
        p = PAPER[n]
        if speed == "10 km/h":
            lines.append(f"| {n} | **paper, improved DWA** | | {p[0]:.3f} | {p[1]} | {p[2]:.3f} | | {p[3]:.3f} |")
        for planner in ["aco-dwa"] + FIXED:
            rr = [r for r in sel if r["planner"] == planner]
            if not rr:
                continue
            ok = [r for r in rr if reached(r)]
            sr = success(rr)
            cells = [ci(*stat([fnum(r, k) for r in ok]), d=d) for k, d in
                     (("min_clearance_m", 3), ("steps", 0), ("sim_time_s", 1))]
            comp = ci(*stat([value(r, "compute_s") for r in ok]), d=2)
            dist = ci(*stat([fnum(r, "path_length_m") for r in ok]), d=1)
            lines.append(f"| {n} | {PLANNER_LABELS[planner]} | {len(ok)}/{len(rr)} ({sr[0]:.0%}) | {cells[0]} | "
                         f"{cells[1]} | {cells[2]} | {comp} | {dist} |")
        # headline: against the default set and against the best fixed set here (fewest mean steps)
        best = best_fixed(sel)
        adapted = stat([fnum(r, "adapted_fraction") * 100 for r in sel if r["planner"] == "aco-dwa"])[0]
        heads[name] = {"adapted": adapted}
        for label, other in (("vs default", "dwa-default"), (f"vs best fixed ({best})", best)):
            heads[name][label] = tuple(paired(sel, "aco-dwa", other, k)
                                       for k in ("steps", "compute_s", "path_length_m", "min_clearance_m"))
    lines.append("")
    return lines, heads


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("study_dir", nargs="?", default="studies/paper")
    ap.add_argument("--out", default=str(ROOT / "docs" / "tables"))
    a = ap.parse_args()
    rows = study_rows(Path(a.study_dir))
    out = ["## Table 5 in SUMO", "",
           "Means over seeds with 95 % confidence intervals, on runs that reached the goal; 'total time' is "
           "simulated time to the goal (0.1 s steps), 'compute' the planner's own computing time. The paper's "
           "row is its improved DWA in its own simulator (units unclear there).", ""]
    heads_all = {}
    for speed in ("10 km/h", "50 km/h"):
        lines, heads = table(rows, speed)
        out += lines
        heads_all.update(heads)
    out += ["## Headline ratios (ACO-DWA against classic DWA, paired by scenario and seed)", "",
            "The paper: iteration steps -20.69 % and running time -16.78 % in its denser case, "
            "'more than 16 %' fewer iterations overall.", "",
            "Steps = control steps to the goal (so also the simulated time, 0.1 s each); compute = the "
            "planner's own computing time; 'adapted' = the share of ACO-DWA's steps where the colony's weights "
            "replaced the fixed ones.", "",
            "| scenario | adapted | against | steps | compute time | path length | min clearance | pairs |",
            "|---|---|---|---|---|---|---|---|"]
    for name, hh in heads_all.items():
        for against, vals in hh.items():
            if against == "adapted":
                continue
            s_, t_, d_, c_ = vals
            out.append(f"| {name} | {hh['adapted']:.0f} % | {against} | {ci(*s_[:3])} % | {ci(*t_[:3])} % | "
                       f"{ci(*d_[:3])} % | {ci(*c_[:3])} % | {s_[3]} |")
    text = "\n".join(out) + "\n"
    Path(a.out).mkdir(parents=True, exist_ok=True)
    (Path(a.out) / "table5.md").write_text(text)
    print(text)


if __name__ == "__main__":
    main()
