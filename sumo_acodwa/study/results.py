"""The study's summary.csv: one row per run, appended whole, compacted atomically.

Rows are appended by the batch process only, each as ONE ``os.write`` of a
whole line on an ``O_APPEND`` descriptor, then ``fsync``: a killed batch never
leaves half a row. A retried run appends a second row; the last row of a run
id wins, and :func:`compact` rewrites the file (temporary file +
``os.replace``) with one row per run in the study's order. A trailing line
without its newline (which this module never writes) is ignored on reading.
"""

from __future__ import annotations

import csv
import io
import json
import os
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

from sumo_acodwa.config import Config
from sumo_acodwa.metrics.records import SUMMARY_COLUMNS, TIMING_SUMMARY_COLUMNS, csv_line, write_text_atomic
from sumo_acodwa.study.spec import RunSpec

STATUSES = ("ok", "failed", "timeout")
STUDY_COLUMNS = [
    "run_id", "status", "error", "scenario", "network", "density", "layout_seed", "planner",
    "local_planner", "global_planner", "weights", "automate_vtype", "share", "overrides", "seed_index", "seed",
    "exit_code",
]
FLEET_COLUMNS = ["agents", "agents_reached_goal", "agents_contacts"]
"""A fleet run's agents (``[automate]`` studies; empty otherwise): made, reached their goal, touched something."""
_FROM_RUN = [c for c in SUMMARY_COLUMNS if c not in ("planner", "global_planner", "weights", "seed")]
# The run's own "scenario" is its name (the .sumocfg stem); the study's "scenario" is its key.
COLUMNS = (STUDY_COLUMNS + ["scenario_name" if c == "scenario" else c for c in _FROM_RUN] + FLEET_COLUMNS
           + ["run_wall_s"])
TRAFFIC_RUN_COLUMNS = ["run_id", "scenario", "planner", "automate_vtype", "share", "seed_index", "seed"]
"""The study-level traffic.csv: these columns of the run, then the run's traffic.csv row (sim/cosim.py)."""
TIMING_COLUMNS = (*TIMING_SUMMARY_COLUMNS, "run_wall_s")
"""Columns that measure time on this machine: they differ between repeated runs of one study."""


def make_row(run: RunSpec, result: Mapping[str, Any]) -> dict[str, Any]:
    """One summary.csv row from a run and its result (status, error, exit_code, summary, run_wall_s)."""
    src = run.source
    cfg = Config().with_overrides(run.overrides)
    row: dict[str, Any] = dict(
        run_id=run.run_id, status=result.get("status", "failed"), error=_one_line(result.get("error", "")),
        scenario=src.key, network=src.network or "", density="" if src.density is None else src.density,
        layout_seed="" if src.layout_seed is None else src.layout_seed, planner=run.planner.name,
        local_planner=cfg.planner.local_planner, global_planner=cfg.planner.global_planner,
        weights=cfg.dwa.weights, automate_vtype=next(iter(run.automate), ""),
        share="" if run.share is None else run.share,
        overrides=json.dumps(dict(sorted(run.overrides.items())), sort_keys=True, separators=(",", ":")),
        seed_index=run.seed_index, seed=run.seed, exit_code=result.get("exit_code", ""),
        run_wall_s=result.get("run_wall_s", ""))
    summary = result.get("summary") or {}
    for c in _FROM_RUN:
        row["scenario_name" if c == "scenario" else c] = summary.get(c, "")
    fleet = result.get("fleet") or {}
    for c in FLEET_COLUMNS:
        row[c] = fleet.get(c, "")
    if not row["scenario_name"]:
        row["scenario_name"] = Path(src.key).stem if not src.generated else src.dir_name
    return row


def _one_line(text: Any) -> str:
    s = " | ".join(line.strip() for line in str(text or "").splitlines() if line.strip())
    return s[:2000]


def read_rows(path: Path) -> list[dict[str, str]]:
    """Every complete row of a summary.csv (none if it does not exist)."""
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        return []
    if text and not text.endswith("\n"):
        text = text[: text.rfind("\n") + 1]  # a torn last line: drop it
    rows = list(csv.DictReader(io.StringIO(text)))
    return [r for r in rows if r.get("run_id") and r.get("status") in STATUSES]


def latest_rows(path: Path) -> dict[str, dict[str, str]]:
    """run_id -> its last row."""
    return {r["run_id"]: r for r in read_rows(path)}


def append_row(path: Path, row: Mapping[str, Any]) -> None:
    """Append one row with a single write and fsync (the header first if the file is new or empty)."""
    fd = os.open(path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
    try:
        line = csv_line(row.get(c, "") for c in COLUMNS)
        if os.fstat(fd).st_size == 0:
            line = csv_line(COLUMNS) + line
        data = line.encode("utf-8")
        n = os.write(fd, data)
        if n != len(data):  # pragma: no cover - a regular file takes the whole write or raises
            raise OSError(f"short write to {path}")
        os.fsync(fd)
    finally:
        os.close(fd)


def compact(path: Path, order: Iterable[str]) -> None:
    """Rewrite summary.csv atomically: one row per run (the last), in ``order``, then any others."""
    latest = latest_rows(path)
    if not latest and not path.exists():
        return
    ids = [i for i in order if i in latest]
    ids += [i for i in latest if i not in set(ids)]
    write_text_atomic(path, csv_line(COLUMNS) + "".join(csv_line(latest[i].get(c, "") for c in COLUMNS) for i in ids))


def read_run_dir(run_dir: Path) -> dict[str, Any] | None:
    """A finished run's result from its own directory, or None.

    ``result.json`` (written last by the run process, or by the batch for a
    timeout/crash) is the record; failing that, a complete ``summary.csv``
    (written atomically by the run itself) counts as a finished run.
    """
    try:
        res = json.loads((run_dir / "result.json").read_text(encoding="utf-8"))
        if isinstance(res, dict) and res.get("status") in STATUSES:
            return res
    except (OSError, ValueError):
        pass
    try:
        rows = list(csv.DictReader(io.StringIO((run_dir / "summary.csv").read_text(encoding="utf-8"))))
    except OSError:
        return None
    if len(rows) != 1 or any(rows[0].get(c) is None for c in SUMMARY_COLUMNS):
        return None
    summ = rows[0]
    status = "failed" if summ.get("end_reason") == "error" else "ok"
    return {"status": status, "error": "" if status == "ok" else "SUMO failed mid-run (recovered from summary.csv)",
            "exit_code": 0 if summ.get("end_reason") == "goal" else 1, "summary": summ, "recovered": True}


def gather_traffic(study_dir: Path) -> Path | None:
    """``DIR/traffic.csv``: every vehicle of every ok run's ``traffic.csv``, one row each, after the
    run's TRAFFIC_RUN_COLUMNS (written atomically); None when no run wrote traffic."""
    from sumo_acodwa.sim.cosim import TRAFFIC_COLUMNS
    d = Path(study_dir)
    rows = [r for r in latest_rows(d / "summary.csv").values() if r["status"] == "ok"]
    lines: list[str] = []
    for r in rows:
        try:
            text = (d / "runs" / r["run_id"] / "traffic.csv").read_text(encoding="utf-8")
        except OSError:
            continue
        head = [r.get(c, "") for c in TRAFFIC_RUN_COLUMNS]
        lines += [csv_line(head + [t.get(c, "") for c in TRAFFIC_COLUMNS]) for t in csv.DictReader(io.StringIO(text))]
    if not lines and not any((d / "runs" / r["run_id"] / "traffic.csv").is_file() for r in rows):
        return None
    out = d / "traffic.csv"
    write_text_atomic(out, csv_line(TRAFFIC_RUN_COLUMNS + TRAFFIC_COLUMNS) + "".join(lines))
    return out
