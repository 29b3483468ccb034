"""One ``python -m sumo_acodwa run`` in its own process, for the benchmarks that drive many fields."""

from __future__ import annotations

import csv
import subprocess
import sys
import time
from pathlib import Path


def run_cli(cfg: Path, out: Path, planner: str, seed: int, limit_s: float, extra: tuple[str, ...] = (),
            env: dict | None = None, cwd: str | None = None, python: str | None = None) -> tuple[dict, dict | None]:
    """Run one scenario with one local planner; ``(row, summary)``: the row has ``wall_s``,
    ``exit``, ``message`` and, unless the run ended with a summary, ``status`` (timeout, refused:
    exit 2, failed); ``summary`` is summary.csv's row as strings, or None."""
    t0 = time.perf_counter()
    try:
        r = subprocess.run([python or sys.executable, "-m", "sumo_acodwa", "run", str(cfg), "--planner", planner,
                            "--out", str(out), "--seed", str(seed), *extra],
                           capture_output=True, text=True, timeout=limit_s, env=env, cwd=cwd)
    except subprocess.TimeoutExpired:
        return {"status": "timeout", "wall_s": limit_s, "exit": ""}, None
    row = {"wall_s": round(time.perf_counter() - t0, 1), "exit": r.returncode}
    err = [ln for ln in r.stderr.strip().splitlines() if ln.startswith(("error", "internal error"))]
    row["message"] = (err[-1] if err else "")[:300]
    summ = out / "summary.csv"
    if r.returncode == 2 or not summ.exists():
        row.update(status="refused" if r.returncode == 2 else "failed",
                   message=row["message"] or r.stderr.strip()[-300:])
        return row, None
    with open(summ, encoding="utf-8") as fh:
        return {**row, "status": "ran"}, next(csv.DictReader(fh))
