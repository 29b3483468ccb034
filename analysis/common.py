"""Shared helpers of the analysis scripts: reading a study's results and the scenario fields."""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np

from sumo_acodwa.scenario.files import parse_xml, read_scenario
from sumo_acodwa.study import results
from sumo_acodwa.study.stats import mean_ci, wilson

ROOT = Path(__file__).resolve().parents[1]

PLANNER_LABELS = {
    "aco-dwa": "ACO-DWA (adapted weights)",
    "dwa-default": "classic DWA, default weights",
    "dwa-fig1_high": "classic DWA, Fig. 1 (all weights high)",
    "dwa-fig2_low_heading": "classic DWA, Fig. 2 (low heading weight)",
    "dwa-fig3_low_dist_speed": "classic DWA, Fig. 3 (low dist and speed weights)",
    "astar-dwa": "A* route + classic DWA, default weights",
}
PLANNER_COLOURS = {
    "aco-dwa": "#d62728", "dwa-default": "#1f77b4", "dwa-fig1_high": "#2ca02c",
    "dwa-fig2_low_heading": "#9467bd", "dwa-fig3_low_dist_speed": "#8c564b", "astar-dwa": "#17becf",
}


def study_rows(study_dir: Path) -> list[dict[str, str]]:
    """The study's summary.csv (the last row of each run), ok runs only."""
    path = Path(study_dir) / "summary.csv"
    if not path.exists():
        raise SystemExit(f"{path} not found: run the study's batch command first")
    return [r for r in results.latest_rows(path).values() if r["status"] == "ok"]


def steps_of(study_dir: Path, run_id: str) -> dict[str, np.ndarray]:
    with open(Path(study_dir) / "runs" / run_id / "steps.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    cols = ("time_s", "x_m", "y_m", "speed_mps", "yaw_rate_radps", "min_clearance_m", "dense", "w_heading",
            "w_clearance", "w_speed")
    return {c: np.array([float(r[c]) if r[c] not in ("", "inf") else math.nan for r in rows]) for c in cols}


def polygons_of(cfg: Path) -> list[np.ndarray]:
    """The filled polygons (the paper's blocks) of a scenario's additional files."""
    scn = read_scenario(cfg)
    out = []
    for add in scn.additionals:
        for poly in parse_xml(add, "additional file").iter("poly"):
            pts = [tuple(map(float, p.split(","))) for p in poly.get("shape", "").split()]
            out.append(np.array(pts))
    return out


def fnum(row: dict[str, str], key: str) -> float:
    v = row.get(key, "")
    return float(v) if v not in ("", None) else math.nan


def stat(values: list[float]) -> tuple[float, float, float]:
    """(mean, low, high) of a 95 % t interval over the values that are not nan; nan when none."""
    return mean_ci(values)[:3]


def success(rows: list[dict[str, str]]) -> tuple[float, float, float]:
    return wilson(sum(map(reached, rows)), len(rows))


def reached(r: dict[str, str]) -> bool:
    return r["reached_goal"] in ("1", "True", "true")
