"""Per-step records and the run summary, written as flat, unit-suffixed CSV.

Rows are written and flushed one at a time (``os.fsync`` is left to the OS):
a crash mid-run leaves every completed step on disk, and a row is never half
written by this process (each is one ``write`` of a whole line).
"""

from __future__ import annotations

import contextlib
import csv
import io
import math
import os
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from sumo_acodwa.errors import OutputError

STEP_COLUMNS = [
    "time_s", "x_m", "y_m", "yaw_rad", "speed_mps", "yaw_rate_radps",
    "w_heading", "w_clearance", "w_speed", "dense", "n_obstacles", "min_clearance_m", "compute_ms",
    "cmd_x_m", "cmd_y_m", "cmd_yaw_rad", "n_sensed", "gap_m", "gap_passable", "reward", "adapted",
    "n_candidates", "n_admissible", "braking", "oscillation", "replanned", "n_moving",
    "collision", "sumo_collision", "target_x_m", "target_y_m", "dist_to_goal_m", "recovery",
    "rule_holds", "replan_wait_ms", "wait", "lane", "wrong_way", "in_oncoming",
]

SUMMARY_COLUMNS = [
    "scenario", "planner", "global_planner", "weights", "seed", "reached_goal", "collision", "stuck",
    "end_reason", "steps", "sim_time_s", "path_length_m", "min_clearance_m", "mean_clearance_m",
    "oscillations", "mean_compute_ms", "p95_compute_ms", "route_length_m", "aco_best_iteration",
    "sumo_collisions", "replans", "replan_total_ms", "dense_fraction", "adapted_fraction", "mean_speed_mps",
    "wall_time_s", "red_light_violations", "speed_excess_max_mps", "recoveries", "recovery_detail", "ego",
    "end_detail", "wrong_way_m", "in_oncoming_s", "gap_wait_s", "queue_wait_s", "standoff_s", "standoffs", "max_standoff_s",
    "hard_brakers", "unconnected_entries",
]

# Summary columns that measure time on this machine (they differ between repeats of a run).
TIMING_SUMMARY_COLUMNS = ("wall_time_s", "mean_compute_ms", "p95_compute_ms", "replan_total_ms")


def _fmt(v: Any) -> str:
    if isinstance(v, bool):
        return "1" if v else "0"
    if isinstance(v, float):
        if math.isnan(v):
            return ""
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(round(v, 9))
    return str(v)


def csv_line(values: Iterable[Any]) -> str:
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerow([_fmt(v) for v in values])
    return buf.getvalue()


class RowWriter:
    """A CSV file written one flushed row at a time (its folder is made if missing)."""

    def __init__(self, path: Path, columns: list[str]) -> None:
        self.path = Path(path)
        self.columns = columns
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            self._fh = open(self.path, "w", encoding="utf-8", newline="")  # noqa: SIM115 - held across rows; close() closes it
            self._write(csv_line(columns))
        except OSError as exc:
            raise OutputError(f"cannot write {self.path}: {exc.strerror or exc}") from None

    def _write(self, line: str) -> None:
        self._fh.write(line)
        self._fh.flush()

    def write(self, row: dict[str, Any]) -> None:
        try:
            self._write(csv_line(row.get(c, "") for c in self.columns))
        except OSError as exc:
            raise OutputError(f"cannot write {self.path}: {exc.strerror or exc}") from None

    def close(self) -> None:
        with contextlib.suppress(OSError):
            self._fh.close()


def write_text_atomic(path: Path, text: str) -> None:
    """Write a file whole or not at all: a synced temporary file renamed over ``path``
    (raises OSError; the temporary file does not stay behind)."""
    tmp = Path(str(path) + ".tmp")
    try:
        with open(tmp, "w", encoding="utf-8", newline="") as fh:
            fh.write(text)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except OSError:
        with contextlib.suppress(OSError):
            tmp.unlink()
        raise


def write_summaries(path: Path, rows: list[dict[str, Any]]) -> None:
    """The summary, one row per ego, written atomically (never half a row)."""
    text = csv_line(SUMMARY_COLUMNS) + "".join(csv_line(r.get(c, "") for c in SUMMARY_COLUMNS) for r in rows)
    try:
        write_text_atomic(path, text)
    except OSError as exc:
        raise OutputError(f"cannot write {path}: {exc.strerror or exc}") from None


@dataclass
class RunStats:
    """Accumulates what the summary needs, step by step."""

    steps: int = 0
    path_length_m: float = 0.0
    min_clearance_m: float = math.inf
    clear_sum: float = 0.0
    clear_n: int = 0
    dense: int = 0
    adapted: int = 0
    speed_sum: float = 0.0
    sumo_collisions: int = 0
    replans: int = 0

    def __post_init__(self) -> None:
        self.compute_ms: list[float] = []   # control steps without a replan
        self.replan_ms: list[float] = []    # steps that replanned the global route (blocking)
        self._last: tuple[float, float] | None = None

    def add(self, x: float, y: float, clearance: float, compute_ms: float, dense: bool, adapted: bool,
            speed: float, sumo_collision: bool, replanned: bool) -> None:
        self.steps += 1
        if self._last is not None:
            self.path_length_m += math.hypot(x - self._last[0], y - self._last[1])
        self._last = (x, y)
        if math.isfinite(clearance):
            self.min_clearance_m = min(self.min_clearance_m, clearance)
            self.clear_sum += clearance
            self.clear_n += 1
        (self.replan_ms if replanned else self.compute_ms).append(compute_ms)
        self.dense += dense
        self.adapted += adapted
        self.speed_sum += speed
        self.sumo_collisions += sumo_collision
        self.replans += replanned

    def start_at(self, x: float, y: float) -> None:
        self._last = (x, y)

    def summary(self) -> dict[str, Any]:
        """The per-run numbers; compute times of the control step exclude the steps that replanned
        (a blocking route search is counted in ``replans`` and ``replan_total_ms``)."""
        n = max(self.steps, 1)
        cm = np.asarray(self.compute_ms) if self.compute_ms else np.array([math.nan])
        return dict(
            steps=self.steps, path_length_m=self.path_length_m,
            min_clearance_m=self.min_clearance_m if math.isfinite(self.min_clearance_m) else math.nan,
            mean_clearance_m=self.clear_sum / self.clear_n if self.clear_n else math.nan,
            mean_compute_ms=float(np.mean(cm)), p95_compute_ms=float(np.percentile(cm, 95)),
            replan_total_ms=float(sum(self.replan_ms)),
            dense_fraction=self.dense / n, adapted_fraction=self.adapted / n,
            mean_speed_mps=self.speed_sum / n, sumo_collisions=self.sumo_collisions, replans=self.replans,
        )
