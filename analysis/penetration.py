"""Travel time and time loss against the automated share, for automated, human and all vehicles.

    python -m sumo_acodwa batch scenarios/studies/penetration.toml --workers 2
    python analysis/penetration.py studies/penetration [--out docs/figures/penetration.png]
                                   [--table docs/tables/penetration.md]

Reads a study with ``[automate]`` (its summary.csv and every run's traffic.csv, SUMO's tripinfo):
per share and vehicle class, the mean over each run's trips (parked cars aside; a trip unfinished
at the end counted until then, so a lower bound where not all finished), then the mean over the runs
(the seeds) with a Student-t 95 % interval, as the study report's "Traffic by automated share"
table (:func:`sumo_acodwa.study.report.traffic_by_share`). Draws two panels (travel time =
tripinfo ``duration``, and ``timeLoss``) against the share in %, and writes the table as markdown.
Exit code 2 with a one-line message when the folder is no such study.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from sumo_acodwa.errors import StudyError  # noqa: E402
from sumo_acodwa.study.report import CLASSES, _traffic_markdown, load_runs, load_traffic, traffic_by_share  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
COLOURS = {"automated": "#d62728", "human": "#1f77b4", "all": "#444444"}
LABELS = {"automated": "automated (ACO-DWA)", "human": "human (SUMO's driver)", "all": "all vehicles"}
PANELS = (("duration_s", "travel time [s]"), ("time_loss_s", "time loss [s]"))


def rows_of(study_dir: Path) -> list[dict[str, Any]]:
    """The traffic-by-share rows of a penetration study (StudyError when it has no traffic)."""
    runs = load_runs(study_dir)
    tr = load_traffic(study_dir)
    if tr is None or not (runs["automate_vtype"].fillna("") != "").any():
        raise StudyError(f"{study_dir}: no run wrote traffic.csv (a study with [automate] writes them)")
    return traffic_by_share(study_dir, runs, tr)


def draw(rows: list[dict[str, Any]], out: Path) -> None:
    """The two panels against the share [%]; one line per vehicle class, 95 % intervals as bars."""
    fig, axes = plt.subplots(1, 2, figsize=(10.5, 4.2), sharex=True)
    shares = sorted({r["share"] for r in rows})
    for ax, (col, label) in zip(axes, PANELS):
        for i, cls in enumerate(CLASSES):
            pts = [r for r in rows if r["vehicle_class"] == cls and r[f"{col}_mean"] == r[f"{col}_mean"]]
            xs = [100 * r["share"] + (i - 1) * 1.2 for r in pts]
            ys = [r[f"{col}_mean"] for r in pts]
            lo = [m - r[f"{col}_ci_lo"] if not math.isnan(r[f"{col}_ci_lo"]) else 0.0 for m, r in zip(ys, pts)]
            hi = [r[f"{col}_ci_hi"] - m if not math.isnan(r[f"{col}_ci_hi"]) else 0.0 for m, r in zip(ys, pts)]
            ax.errorbar(xs, ys, yerr=[lo, hi], marker="o", capsize=4, color=COLOURS[cls], label=LABELS[cls])
        done = {r["share"]: r for r in rows if r["vehicle_class"] == "all"}   # below all finished: lower bounds
        ax.set_xticks([100 * s for s in shares])
        ax.set_xticklabels([f"{100 * s:g}\n{done[s]['finished_per_run']:.3g}/{done[s]['trips_per_run']:.3g}"
                            for s in shares], fontsize=8)
        ax.set_xlabel(f"automated share of vType {rows[0]['automate_vtype']!r} [%]\n"
                      "(below it: trips finished / started per run)")
        ax.set_ylabel(f"{label}, mean per run")
        ax.grid(alpha=0.3)
    runs = max(r["runs"] for r in rows)
    axes[0].legend(fontsize=8)
    fig.suptitle(f"{rows[0]['scenario']}: trips (SUMO tripinfo; unfinished ones counted to the end), mean over "
                 f"{runs} seeds with 95 % t intervals", fontsize=10)
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("study_dir", nargs="?", default="studies/penetration")
    ap.add_argument("--out", default=str(ROOT / "docs" / "figures" / "penetration.png"), help="the PNG")
    ap.add_argument("--table", help="also write the table as markdown to this file")
    a = ap.parse_args(argv)
    try:
        rows = rows_of(Path(a.study_dir))
    except StudyError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    draw(rows, Path(a.out))
    text = "\n".join(_traffic_markdown(rows)[1:]) + "\n"
    if a.table:
        Path(a.table).write_text(text, encoding="utf-8")
    print(text)
    print(f"figure written: {a.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
