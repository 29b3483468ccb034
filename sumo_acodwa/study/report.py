"""``report DIR``: per scenario x planner (x density) statistics and the paper-style comparison.

Reads ``DIR/summary.csv`` (the last row of each run) and writes into ``DIR/report/``:

- ``report.csv``: one row per scenario x density x planner. Rates over the runs with
  status ok (valid results; failed/timeout runs are counted, not averaged): success
  (reached the goal) and collision rates with Wilson 95 % intervals. Means with Student-t
  95 % intervals: control steps and path length over the runs that reached the goal,
  minimum clearance and mean compute time per step over every ok run.
- ``comparison.csv``: each ACO-DWA planner against each classic-DWA planner, on runs that
  both reached the goal, paired by scenario and seed: % fewer steps, % shorter path
  (``100 (dwa - aco) / dwa``, positive = ACO-DWA better) and the change of the minimum
  clearance (``aco - dwa`` [m]); means with t intervals over the pairs.
- ``report.md`` with both tables, and ``steps_vs_density.png``, ``success_vs_density.png``
  (the x axis is the scenario where a study has no generated densities).
- With ``[automate]`` (a penetration-rate study): ``traffic.csv`` in the study directory (every
  vehicle of every ok run, :func:`~sumo_acodwa.study.results.gather_traffic`) and
  ``traffic_by_share.csv``, one row per scenario x planner x share x vehicle class
  (``automated``, ``human``, ``all``; the scenario by its name): SUMO's travel time (tripinfo ``duration``), ``timeLoss`` and
  ``waitingTime`` of the trips (every vehicle but the parked and stopped cars, :func:`parked`; a
  trip still under way at the end counted to the end, as tripinfo's unfinished output has it),
  averaged per run and then over the runs (the seeds) with a Student-t 95 % interval, the trips
  that started and finished per run, and the
  automated agents' outcomes (reached their goal, ended otherwise by reason, contacts); a table
  of it in report.md.
"""

from __future__ import annotations

import argparse
import logging
import math
from pathlib import Path
from typing import TYPE_CHECKING, Any

from sumo_acodwa import registry
from sumo_acodwa.errors import StudyError
from sumo_acodwa.study import results
from sumo_acodwa.study.spec import DENSITY_NAMES
from sumo_acodwa.study.stats import mean_ci, wilson

if TYPE_CHECKING:
    import pandas as pd  # imported where a report is made

log = logging.getLogger(__name__)

GROUP = ["scenario_group", "density"]
MEANS = [  # (column, over which runs, label with unit)
    ("steps", "reached", "control steps to the goal"),
    ("path_length_m", "reached", "path length [m]"),
    ("min_clearance_m", "ok", "minimum clearance [m]"),
    ("mean_compute_ms", "ok", "compute time per step [ms]"),
]


def load_runs(study_dir: Path) -> pd.DataFrame:
    """The study's runs (last row of each) as a DataFrame with numeric columns."""
    import pandas as pd
    path = study_dir / "summary.csv"
    if not path.is_file():
        raise StudyError(f"{study_dir} is not a study directory: {path} not found")
    rows = list(results.latest_rows(path).values())
    if not rows:
        raise StudyError(f"{path} holds no finished runs")
    df = pd.DataFrame(rows, columns=results.COLUMNS)
    for c in ("steps", "path_length_m", "min_clearance_m", "mean_compute_ms", "seed", "sumo_collisions", "agents",
              "agents_reached_goal", "agents_contacts"):
        df[c] = pd.to_numeric(df[c], errors="coerce")
    for c in ("reached_goal", "collision"):
        df[c] = df[c].astype(str).eq("1")
    df["scenario_group"] = [n if n else s for n, s in zip(df["network"], df["scenario_name"])]
    df["density"] = df["density"].fillna("").astype(str)
    return df


def _density_key(d: str) -> tuple[int, float, str]:
    if d == "":
        return (0, 0.0, "")
    if d in DENSITY_NAMES:
        return (1, float(DENSITY_NAMES.index(d)), d)
    try:
        return (2, float(d), d)
    except ValueError:
        return (3, 0.0, d)


def _groups(df: pd.DataFrame) -> list[tuple[str, str]]:
    seen: list[tuple[str, str]] = []
    for g, d in zip(df["scenario_group"], df["density"]):
        if (g, d) not in seen:
            seen.append((g, d))
    first = {g: i for i, (g, _) in reversed(list(enumerate(seen)))}
    # Study order for scenario files; generated ones after them, by network, then density.
    return sorted(seen, key=lambda gd: (gd[1] != "", first[gd[0]], _density_key(gd[1])))


def summarise(df: pd.DataFrame) -> list[dict[str, Any]]:
    """One dict per scenario group x density x planner (see the module docstring)."""
    out = []
    planners = list(dict.fromkeys(df["planner"]))
    for g, d in _groups(df):
        for p in planners:
            sub = df[(df["scenario_group"] == g) & (df["density"] == d) & (df["planner"] == p)]
            if sub.empty:
                continue
            ok = sub[sub["status"] == "ok"]
            reached = ok[ok["reached_goal"]]
            row: dict[str, Any] = dict(
                scenario=g, density=d, planner=p, local_planner=sub["local_planner"].iloc[0],
                global_planner=sub["global_planner"].iloc[0], weights=sub["weights"].iloc[0],
                runs=len(sub), ok_runs=len(ok), failed_runs=int((sub["status"] == "failed").sum()),
                timeout_runs=int((sub["status"] == "timeout").sum()), reached_runs=len(reached))
            for name, col in (("success_rate", "reached_goal"), ("collision_rate", "collision")):
                r, lo, hi = wilson(int(ok[col].sum()), len(ok))
                row.update({name: r, f"{name}_ci_lo": lo, f"{name}_ci_hi": hi})
            for col, over, _ in MEANS:
                m, lo, hi, n = mean_ci((reached if over == "reached" else ok)[col])
                row.update({f"{col}_mean": m, f"{col}_ci_lo": lo, f"{col}_ci_hi": hi, f"{col}_n": n})
            row["sumo_collisions_mean"] = float(ok["sumo_collisions"].mean()) if len(ok) else math.nan
            out.append(row)
    return out


def compare(df: pd.DataFrame) -> list[dict[str, Any]]:
    """ACO-DWA against classic DWA, paired by scenario and seed on runs both reached."""
    out = []
    ok = df[(df["status"] == "ok") & df["reached_goal"]]
    aco = list(dict.fromkeys(df.loc[df["local_planner"] == registry.PROPOSED, "planner"]))
    dwa = list(dict.fromkeys(df.loc[df["local_planner"] == registry.BASELINE, "planner"]))
    for g, d in _groups(df):
        cell = ok[(ok["scenario_group"] == g) & (ok["density"] == d)]
        for a in aco:
            for b in dwa:
                j = cell[cell["planner"] == a].merge(cell[cell["planner"] == b], on=["scenario", "seed"],
                                                     how="inner", suffixes=("_aco", "_dwa"))
                row: dict[str, Any] = dict(scenario=g, density=d, aco_planner=a, dwa_planner=b, pairs=len(j))
                metrics = {
                    "fewer_steps_pct": 100.0 * (j["steps_dwa"] - j["steps_aco"]) / j["steps_dwa"],
                    "shorter_path_pct": 100.0 * (j["path_length_m_dwa"] - j["path_length_m_aco"]) / j["path_length_m_dwa"],
                    "min_clearance_change_m": j["min_clearance_m_aco"] - j["min_clearance_m_dwa"],
                }
                for name, vals in metrics.items():
                    m, lo, hi, _ = mean_ci(vals)
                    row.update({f"{name}_mean": m, f"{name}_ci_lo": lo, f"{name}_ci_hi": hi})
                out.append(row)
    return out


def _write_csv(path: Path, rows: list[dict[str, Any]], columns: list[str]) -> None:
    from sumo_acodwa.metrics.records import csv_line
    path.write_text(csv_line(columns) + "".join(csv_line(r.get(c, "") for c in columns) for r in rows),
                    encoding="utf-8")


def _fmt(m: float, lo: float, hi: float, digits: int = 1, scale: float = 1.0) -> str:
    if m != m:
        return "-"
    s = f"{m * scale:.{digits}f}"
    if lo == lo and hi == hi:
        s += f" [{lo * scale:.{digits}f}, {hi * scale:.{digits}f}]"
    return s


def _study_name(study_dir: Path) -> str:
    from sumo_acodwa.config import tomllib
    try:
        return str(tomllib.loads((study_dir / "study.toml").read_text(encoding="utf-8"))["study"]["name"])
    except (OSError, KeyError, TypeError, ValueError):
        return study_dir.name


def _markdown(study_dir: Path, df: pd.DataFrame, summ: list[dict[str, Any]], comp: list[dict[str, Any]], plots: list[str]) -> str:
    n = len(df)
    st = df["status"].value_counts().to_dict()
    lines = [f"# Study report: {_study_name(study_dir)}", "", f"Study directory: `{study_dir}`", "",
             f"{n} runs: {st.get('ok', 0)} ok, {st.get('failed', 0)} failed, {st.get('timeout', 0)} timeout. "
             "Values are means with 95 % confidence intervals in brackets (Student t; Wilson for rates). "
             "Rates are over the ok runs; steps and path length over the runs that reached the goal; "
             "clearance and compute time over every ok run.", "",
             "## Per scenario and planner", "",
             *(["A study with [automate] runs fleets: the columns of this table are each run's first automated "
                "vehicle's; the traffic table below has every vehicle.", ""]
               if (df["automate_vtype"].fillna("") != "").any() else []),
             "| scenario | density | planner | runs (ok/failed/timeout) | success % | collision % | steps | "
             "path length [m] | min clearance [m] | compute [ms/step] |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in summ:
        lines.append(
            f"| {r['scenario']} | {r['density'] or '-'} | {r['planner']} | {r['ok_runs']}/{r['failed_runs']}/"
            f"{r['timeout_runs']} | {_fmt(r['success_rate'], r['success_rate_ci_lo'], r['success_rate_ci_hi'], 0, 100)} | "
            f"{_fmt(r['collision_rate'], r['collision_rate_ci_lo'], r['collision_rate_ci_hi'], 0, 100)} | "
            f"{_fmt(r['steps_mean'], r['steps_ci_lo'], r['steps_ci_hi'], 1)} | "
            f"{_fmt(r['path_length_m_mean'], r['path_length_m_ci_lo'], r['path_length_m_ci_hi'], 1)} | "
            f"{_fmt(r['min_clearance_m_mean'], r['min_clearance_m_ci_lo'], r['min_clearance_m_ci_hi'], 2)} | "
            f"{_fmt(r['mean_compute_ms_mean'], r['mean_compute_ms_ci_lo'], r['mean_compute_ms_ci_hi'], 1)} |")
    lines += ["", "## ACO-DWA against classic DWA", "",
              "Paired by scenario and seed, on runs both planners finished at the goal. Positive % = ACO-DWA "
              "needs fewer steps / drives a shorter path; clearance change = ACO-DWA minus DWA.", ""]
    if comp:
        lines += ["| scenario | density | ACO-DWA | DWA | pairs | fewer steps % | shorter path % | "
                  "min clearance change [m] |", "|---|---|---|---|---|---|---|---|"]
        for c in comp:
            lines.append(
                f"| {c['scenario']} | {c['density'] or '-'} | {c['aco_planner']} | {c['dwa_planner']} | {c['pairs']} | "
                f"{_fmt(c['fewer_steps_pct_mean'], c['fewer_steps_pct_ci_lo'], c['fewer_steps_pct_ci_hi'], 1)} | "
                f"{_fmt(c['shorter_path_pct_mean'], c['shorter_path_pct_ci_lo'], c['shorter_path_pct_ci_hi'], 1)} | "
                f"{_fmt(c['min_clearance_change_m_mean'], c['min_clearance_change_m_ci_lo'], c['min_clearance_change_m_ci_hi'], 2)} |")
    else:
        lines.append("(The study has no aco-dwa and dwa planners to compare.)")
    if plots:
        lines += ["", "## Plots", ""] + [f"![{p}]({p})" for p in plots]
    return "\n".join(lines) + "\n"


def _plot(summ: list[dict[str, Any]], out: Path) -> list[str]:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    cats = list(dict.fromkeys((r["scenario"], r["density"]) for r in summ))
    has_density = any(d for _, d in cats)
    nets = {g for g, d in cats if d}
    one_net = has_density and len(nets) == 1 and all(d for _, d in cats)
    labels = [d if one_net else (f"{g} {d}" if d else g) for g, d in cats]
    xlabel = (f"obstacle density on {next(iter(nets))} (named level or obstacles per 100 m)" if one_net
              else ("scenario (and obstacle density)" if has_density else "scenario"))
    planners = list(dict.fromkeys(r["planner"] for r in summ))
    written = []
    for fname, key, scale, ylabel, title in (
            ("steps_vs_density.png", "steps", 1.0, "control steps to reach the goal [steps]",
             "Control steps to the goal (runs that reached it), mean and 95 % t interval"),
            ("success_vs_density.png", "success_rate", 100.0, "success rate [%]",
             "Goal reached (ok runs), rate and 95 % Wilson interval")):
        fig, ax = plt.subplots(figsize=(max(6.0, 1.2 * len(cats) + 3), 4.5))
        for i, p in enumerate(planners):
            xs, ys, lo, hi = [], [], [], []
            for j, c in enumerate(cats):
                r = next((r for r in summ if (r["scenario"], r["density"]) == c and r["planner"] == p), None)
                m = r[f"{key}_mean" if key == "steps" else key] if r else math.nan
                if r is None or m != m:
                    continue
                a, b = r[f"{key}_ci_lo"], r[f"{key}_ci_hi"]
                xs.append(j + (i - (len(planners) - 1) / 2) * 0.12)
                ys.append(m * scale)
                lo.append(m * scale - a * scale if a == a else 0.0)
                hi.append(b * scale - m * scale if b == b else 0.0)
            if xs:
                ax.errorbar(xs, ys, yerr=[lo, hi], marker="o", capsize=4, linestyle="-" if one_net else "none",
                            label=p)
        ax.set_xlim(-0.6, len(cats) - 0.4)
        ax.set_xticks(range(len(cats)))
        ax.set_xticklabels(labels, rotation=20 if len(cats) > 4 else 0)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        if key == "success_rate":
            ax.set_ylim(-5, 105)
        ax.set_title(title, fontsize=10)
        ax.grid(alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(title="planner")
        fig.tight_layout()
        fig.savefig(out / fname, dpi=110)
        plt.close(fig)
        written.append(fname)
    return written


SUMMARY_OUT = (["scenario", "density", "planner", "local_planner", "global_planner", "weights", "runs", "ok_runs",
                "failed_runs", "timeout_runs", "reached_runs"]
               + [f"{n}{s}" for n in ("success_rate", "collision_rate") for s in ("", "_ci_lo", "_ci_hi")]
               + [f"{c}{s}" for c, _, _ in MEANS for s in ("_mean", "_ci_lo", "_ci_hi", "_n")]
               + ["sumo_collisions_mean"])
COMPARE_OUT = (["scenario", "density", "aco_planner", "dwa_planner", "pairs"]
               + [f"{n}{s}" for n in ("fewer_steps_pct", "shorter_path_pct", "min_clearance_change_m")
                  for s in ("_mean", "_ci_lo", "_ci_hi")])


# --- traffic by automated share (studies with [automate]) ------------------------------------

CLASSES = ("automated", "human", "all")
TRAFFIC_MEANS = [("duration_s", "travel time [s]"), ("time_loss_s", "time loss [s]"),
                 ("waiting_time_s", "waiting time [s]")]
TRAFFIC_OUT = (["scenario", "planner", "automate_vtype", "share", "vehicle_class", "runs", "trips_per_run",
                "finished_per_run"]
               + [f"{c}{s}" for c, _ in TRAFFIC_MEANS for s in ("_mean", "_ci_lo", "_ci_hi", "_n")]
               + ["agents", "agents_reached_goal", "agents_ended_otherwise", "agents_contacts"])


def load_traffic(study_dir: Path) -> pd.DataFrame | None:
    """The study's traffic.csv (gathered anew from the runs), numeric columns parsed; None when no
    run wrote traffic."""
    import pandas as pd
    path = results.gather_traffic(study_dir)
    if path is None:
        return None
    tr = pd.read_csv(path, dtype={"run_id": str, "scenario": str, "planner": str, "automate_vtype": str,
                                  "id": str, "vtype": str})
    for c in ("automated", "finished"):
        tr[c] = tr[c].astype(str).isin(("1", "True", "true"))
    return tr


PARKED_STOP_FRACTION = 0.9
"""A vehicle that did not finish and stood at its scheduled stops for at least this fraction of its
time is a parked (or stopped) car, not a trip."""


def parked(tr: pd.DataFrame) -> pd.Series:
    """The rows of traffic.csv that are parked or stopped cars (PARKED_STOP_FRACTION)."""
    return ~tr["finished"] & (tr["stop_time_s"].fillna(0.0) >= PARKED_STOP_FRACTION * tr["duration_s"])


def _agent_ends(study_dir: Path, run_ids: list[str]) -> dict[str, int]:
    """How the automated agents of these runs ended: {end_reason: count} (their summary.csv rows)."""
    import csv
    ends: dict[str, int] = {}
    for rid in run_ids:
        try:
            with open(study_dir / "runs" / rid / "summary.csv", newline="", encoding="utf-8") as fh:
                for row in csv.DictReader(fh):
                    ends[row["end_reason"]] = ends.get(row["end_reason"], 0) + 1
        except OSError:
            continue
    return ends


def traffic_by_share(study_dir: Path, runs: pd.DataFrame, tr: pd.DataFrame) -> list[dict[str, Any]]:
    """One dict per scenario x planner x share x vehicle class (see the module docstring). Each run
    counts once: the mean over its trips of the class (every vehicle but the parked ones, a trip
    still under way at the end counted to the end); the interval is over the runs."""
    out = []
    trips = tr[~parked(tr)]
    ok = runs[runs["status"] == "ok"].copy()
    ok["share_f"] = _numeric(ok["share"])
    for (scen, planner, share), cell in ok.groupby(["scenario", "planner", "share_f"], sort=True):
        ids = list(cell["run_id"])
        ends = _agent_ends(study_dir, ids)
        reached = ends.get("goal", 0)
        contacts = int(_numeric(cell["agents_contacts"]).fillna(0).sum())
        for cls in CLASSES:
            per_run: dict[str, list[float]] = {c: [] for c, _ in TRAFFIC_MEANS}
            n_trips, finished = [], []
            for rid in ids:
                v = trips[trips["run_id"] == rid]
                if cls != "all":
                    v = v[v["automated"] == (cls == "automated")]
                n_trips.append(len(v))
                finished.append(int(v["finished"].sum()))
                for c, _ in TRAFFIC_MEANS:
                    if len(v):
                        per_run[c].append(float(v[c].mean()))
            row: dict[str, Any] = dict(
                scenario=cell["scenario_name"].iloc[0] or scen, planner=planner,
                automate_vtype=cell["automate_vtype"].iloc[0], share=float(share), vehicle_class=cls, runs=len(ids),
                trips_per_run=sum(n_trips) / len(ids), finished_per_run=sum(finished) / len(ids), agents=sum(ends.values()), agents_reached_goal=reached,
                agents_ended_otherwise=", ".join(f"{n} {r}" for r, n in sorted(ends.items()) if r != "goal"),
                agents_contacts=contacts)
            for c, _ in TRAFFIC_MEANS:
                m, lo, hi, n = mean_ci(per_run[c])
                row.update({f"{c}_mean": m, f"{c}_ci_lo": lo, f"{c}_ci_hi": hi, f"{c}_n": n})
            out.append(row)
    return out


def _numeric(col: Any) -> Any:
    import pandas as pd
    return pd.to_numeric(col, errors="coerce")


def _traffic_markdown(rows: list[dict[str, Any]]) -> list[str]:
    if not rows:
        return []
    vtype = rows[0]["automate_vtype"]
    lines = ["", f"## Traffic by automated share of vType {vtype!r}", "",
             "SUMO's tripinfo of every vehicle (`traffic.csv`): the mean over a run's trips of each class "
             "(parked and stopped cars are no trips; a trip still under way at the end counts until then, so "
             "where fewer finished than started the means are lower bounds), then the mean over the runs "
             "(seeds) with a 95 % t interval. Trips and finished are per run; agents (all runs of the share): "
             "reached their goal / ended otherwise; contacts by exact geometry.", "",
             "| scenario | planner | share % | class | runs | trips | finished | travel time [s] | "
             "time loss [s] | waiting time [s] | agents reached / other | contacts |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        agents = (f"{r['agents_reached_goal']} / {r['agents'] - r['agents_reached_goal']}"
                  + (f" ({r['agents_ended_otherwise']})" if r["agents_ended_otherwise"] else "")
                  if r["vehicle_class"] == "automated" else "")
        contacts = str(r["agents_contacts"]) if r["vehicle_class"] == "automated" else ""
        lines.append(
            f"| {r['scenario']} | {r['planner']} | {100 * r['share']:g} | {r['vehicle_class']} | {r['runs']} | "
            f"{r['trips_per_run']:.1f} | {r['finished_per_run']:.1f} | "
            + " | ".join(_fmt(r[f"{c}_mean"], r[f"{c}_ci_lo"], r[f"{c}_ci_hi"], 1) for c, _ in TRAFFIC_MEANS)
            + f" | {agents} | {contacts} |")
    return lines


def report(study_dir: str | Path) -> Path:
    """Write DIR/report/ (report.csv, comparison.csv, report.md, plots; with traffic:
    traffic_by_share.csv and DIR/traffic.csv); returns that folder."""
    d = Path(study_dir)
    df = load_runs(d)
    out = d / "report"
    out.mkdir(exist_ok=True)
    summ = summarise(df)
    comp = compare(df)
    _write_csv(out / "report.csv", summ, SUMMARY_OUT)
    _write_csv(out / "comparison.csv", comp, COMPARE_OUT)
    plots = _plot(summ, out)
    text = _markdown(d, df, summ, comp, plots)
    tr = load_traffic(d) if (df["automate_vtype"].fillna("") != "").any() else None
    if tr is not None:
        rows = traffic_by_share(d, df, tr)
        _write_csv(out / "traffic_by_share.csv", rows, TRAFFIC_OUT)
        text += "\n".join(_traffic_markdown(rows)) + "\n"
    (out / "report.md").write_text(text, encoding="utf-8")
    return out


def report_cli(args: argparse.Namespace) -> int:
    out = report(args.study_dir)
    print(f"report written: {out / 'report.md'} (tables: report.csv, comparison.csv; plots: *.png)")
    return 0
