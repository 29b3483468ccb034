"""Success rate, control steps and path length against obstacle density, per planner.

    python -m sumo_acodwa batch scenarios/studies/density.toml --out studies/density
    python analysis/density_sweep.py studies/density [--out docs/figures]

ACO-DWA, classic DWA with each fixed weight set, and A* route + classic DWA, on generated
corridor fields (20 layouts per density in density.toml, 10 in density10.toml). Means with 95 % confidence intervals (Wilson
for the success rate; t intervals for steps and path length, over the runs that reached
the goal), and paired comparisons of ACO-DWA against each on the layouts both finished.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import PLANNER_COLOURS, PLANNER_LABELS, ROOT, fnum, reached, stat, study_rows, success  # noqa: E402
from paper_table5 import ci, paired  # noqa: E402

from sumo_acodwa.scenario.generate import DENSITIES as PER_1000M2  # noqa: E402  obstacles per 1000 m^2 of field
from sumo_acodwa.study.spec import DENSITY_NAMES as DENSITIES  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("study_dir", nargs="?", default="studies/density")
    ap.add_argument("--out", default=str(ROOT / "docs" / "figures"))
    a = ap.parse_args()
    rows = study_rows(Path(a.study_dir))
    planners = [p for p in PLANNER_LABELS if any(r["planner"] == p for r in rows)]
    dens = [d for d in DENSITIES if any(r["density"] == d for r in rows)]
    lines = ["| density | planner | runs | success | collisions | steps (reached) | path length [m] | min clearance [m] |",
             "|---|---|---|---|---|---|---|---|"]
    series = {p: {"succ": [], "steps": [], "path": []} for p in planners}
    for d in dens:
        for p in planners:
            rr = [r for r in rows if r["density"] == d and r["planner"] == p]
            ok = [r for r in rr if reached(r)]
            sr = success(rr)
            st = stat([fnum(r, "steps") for r in ok])
            pl = stat([fnum(r, "path_length_m") for r in ok])
            mc = stat([fnum(r, "min_clearance_m") for r in rr])
            coll = sum(r["collision"] in ("1", "True") for r in rr)
            series[p]["succ"].append(sr)
            series[p]["steps"].append(st)
            series[p]["path"].append(pl)
            lines.append(f"| {d} ({PER_1000M2[d]:g} per 1000 m2) | {PLANNER_LABELS[p]} | {len(rr)} | "
                         f"{sr[0]:.0%} [{sr[1]:.0%}, {sr[2]:.0%}] | {coll} | {ci(*st, d=0)} | {ci(*pl, d=1)} | "
                         f"{ci(*mc, d=2)} |")
    lines += ["", "ACO-DWA against each, paired by layout, on the layouts both reached (negative = ACO-DWA less):",
              "", "| density | against | steps | path length | min clearance | pairs |", "|---|---|---|---|---|---|"]
    for d in dens:
        sub = [r for r in rows if r["density"] == d]
        for p in planners:
            if p == "aco-dwa":
                continue
            s, pl, mc = (paired(sub, "aco-dwa", p, k) for k in ("steps", "path_length_m", "min_clearance_m"))
            lines.append(f"| {d} | {PLANNER_LABELS[p]} | {ci(*s[:3])} % | {ci(*pl[:3])} % | {ci(*mc[:3])} % | {s[3]} |")
    text = "\n".join(lines) + "\n"
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    (ROOT / "docs" / "tables").mkdir(parents=True, exist_ok=True)
    (ROOT / "docs" / "tables" / "density_sweep.md").write_text(text)
    print(text)

    x = np.array([PER_1000M2[d] for d in dens], float)
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.6))
    for k, (key, ylabel, scale) in enumerate((("succ", "success rate [%]", 100.0),
                                              ("steps", "control steps to the goal [0.1 s]", 1.0),
                                              ("path", "path length [m]", 1.0))):
        ax = axes[k]
        for j, p in enumerate(planners):
            vals = np.array(series[p][key], float) * scale
            off = (j - len(planners) / 2) * 0.25
            yerr = np.abs(np.vstack([vals[:, 0] - vals[:, 1], vals[:, 2] - vals[:, 0]]))
            ax.errorbar(x + off, vals[:, 0], yerr=np.nan_to_num(yerr), marker="o", ms=4, capsize=3,
                        color=PLANNER_COLOURS[p], label=PLANNER_LABELS[p])
        if key != "succ":   # intervals of a handful of runs would swamp the axis: clip the view to the means
            means = np.array([v[0] for p in planners for v in series[p][key]], float) * scale
            means = means[np.isfinite(means)]
            if len(means):
                ax.set_ylim(0.8 * means.min(), 1.25 * means.max())
        ax.set_xlabel("obstacle density [obstacles per 1000 m2 of field]")
        ax.set_ylabel(ylabel)
        ax.set_xticks(x)
        ax.set_xticklabels([f"{d}\n{PER_1000M2[d]:g}" for d in dens])
        ax.grid(alpha=0.3)
    axes[0].set_ylim(0, 105)
    n_layouts = len({r["scenario"] for r in rows if r.get("density") == dens[0]}) if dens else 0
    axes[1].set_title(f"generated corridor fields, {n_layouts} layouts per density, 95 % CIs\n"
                      "(steps and path length over the runs that reached the goal)", fontsize=10)
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=3, fontsize=8, frameon=False)
    fig.tight_layout(rect=(0, 0.12, 1, 1))
    path = out / "density_sweep.png"
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
