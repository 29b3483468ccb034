"""The process of one study run: ``python -m sumo_acodwa.study.child WORK_DIR/task.json``.

libsumo holds one simulation per process, so every run is a fresh interpreter
(what multiprocessing's "spawn" start method does, without its restriction
that daemonic Dask workers may not have children). The run writes into its
private work directory; when it is done the process writes ``result.json``
(atomically) and renames the work directory to ``runs/<run_id>/``. A run dir
therefore holds either a finished run or nothing of the current attempt.

The process exits by itself when its parent (the batch, or a Dask worker)
dies, so an interrupted or killed batch leaves no orphan writing into the
study directory.

Test-only hook: the environment variable ``SUMO_ACODWA_STUDY_TEST_HOOK`` =
``RUN_ID:ACTION[,RUN_ID:ACTION...]`` with ACTION ``raise`` (an exception before
the run), ``hang`` (sleep forever), ``sleep=SECONDS`` (then run normally) or
``crash`` (SIGKILL itself). It exists for tests/test_study.py; nothing else
sets it.
"""

from __future__ import annotations

import json
import logging
import os
import signal
import sys
import threading
import time
import traceback
from pathlib import Path
from typing import Any

TEST_HOOK_ENV = "SUMO_ACODWA_STUDY_TEST_HOOK"
PARENT_POLL_S = 0.2
"""How often the run checks that its parent is alive [s]."""


def write_json_atomic(path: Path, data: dict[str, Any]) -> None:
    from sumo_acodwa.metrics.records import write_text_atomic
    write_text_atomic(path, json.dumps(data, indent=1, default=str))


def publish(work: Path, final: Path) -> None:
    """Move a finished attempt's directory to ``final``, replacing an older attempt's."""
    trash = None
    if final.exists():
        trash = final.with_name(f".old-{final.name}-{work.name}")
        os.rename(final, trash)
    os.rename(work, final)
    if trash is not None:
        import shutil
        shutil.rmtree(trash, ignore_errors=True)


def _watch_parent(parent_pid: int) -> None:
    def watch() -> None:
        while True:
            if os.getppid() != parent_pid:
                os._exit(70)
            time.sleep(PARENT_POLL_S)
    if os.getppid() != parent_pid:
        os._exit(70)
    threading.Thread(target=watch, name="parent-watch", daemon=True).start()


def _test_hook(run_id: str) -> None:
    """Test-only behaviour for one run id (see the module docstring)."""
    spec = os.environ.get(TEST_HOOK_ENV, "")
    for item in filter(None, (s.strip() for s in spec.split(","))):
        rid, _, action = item.partition(":")
        if rid != run_id:
            continue
        if action == "raise":
            raise RuntimeError(f"test hook: run {run_id} raises")
        if action == "hang":
            while True:
                time.sleep(3600)
        if action.startswith("sleep="):
            time.sleep(float(action.partition("=")[2]))
        if action == "crash":
            os.kill(os.getpid(), signal.SIGKILL)


def run_task(task: dict[str, Any], work: Path) -> dict[str, Any]:
    """Run one scenario in this process; never raises (a failure is a result)."""
    from sumo_acodwa.config import Config
    from sumo_acodwa.sim.cosim import RunOptions, run_scenario
    try:
        _test_hook(task["run_id"])
        cfg = Config().with_overrides(task["overrides"])
        opts = RunOptions(Path(task["scenario"]), work, seed=int(task["seed"]), plot=bool(task["plot"]))
        res = run_scenario(opts, cfg)
        status = "failed" if res.summary.get("end_reason") == "error" else "ok"
        return {"status": status, "error": res.error, "exit_code": res.exit_code, "summary": res.summary}
    except Exception as exc:  # noqa: BLE001 - any failure of the run is its result
        (work / "error.txt").write_text(traceback.format_exc(), encoding="utf-8")
        return {"status": "failed", "error": f"{type(exc).__name__}: {exc}",
                "exit_code": int(getattr(exc, "exit_code", 3)), "summary": {}}


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    task_path = Path(argv[0])
    task = json.loads(task_path.read_text(encoding="utf-8"))
    _watch_parent(int(task["parent_pid"]))
    logging.basicConfig(level=logging.WARNING, format="%(levelname)s %(name)s: %(message)s")
    work = task_path.parent
    result = run_task(task, work)
    result["attempt"] = task["attempt"]
    write_json_atomic(work / "result.json", result)
    publish(work, Path(task["run_dir"]))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
