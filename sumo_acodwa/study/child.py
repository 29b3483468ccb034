"""The process of one study run: ``python -m sumo_acodwa.study.child WORK_DIR/task.json``, or
:func:`run_forked` in a child of the engine's fork server (:mod:`sumo_acodwa.study.forkserver`).

libsumo holds one simulation per process, so every run is a process of its own.
The run writes into its private work directory; when it is done the process
writes ``result.json`` (atomically) and renames the work directory to
``runs/<run_id>/``. A run dir therefore holds either a finished run or nothing
of the current attempt.

The process exits by itself (code 70) when its parent (the batch, a Dask
worker, or the fork server) dies, and a forked one also when the process that
asked for it does, so an interrupted or killed batch leaves no orphan writing
into the study directory.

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
    """Exit (code 70) when the parent process ends; a run forked by multiprocessing's fork server
    (whose parent is that server) also when the process that asked for it ends."""
    import multiprocessing
    client = multiprocessing.parent_process()

    def orphaned() -> bool:
        return os.getppid() != parent_pid or (client is not None and not client.is_alive())

    def watch() -> None:
        while True:
            if orphaned():
                os._exit(70)
            time.sleep(PARENT_POLL_S)
    if orphaned():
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


def fleet_outcome(summaries: list[dict[str, Any]]) -> dict[str, int]:
    """A fleet run's agents: how many, how many reached their goal, how many touched something."""
    return {"agents": len(summaries), "agents_reached_goal": sum(s.get("end_reason") == "goal" for s in summaries),
            "agents_contacts": sum(int(bool(int(s.get("collision") or 0))) for s in summaries)}


def run_task(task: dict[str, Any], work: Path) -> dict[str, Any]:
    """Run one scenario in this process; never raises (a failure is a result)."""
    from sumo_acodwa.config import Config
    from sumo_acodwa.sim.cosim import RunOptions, run_scenario
    try:
        _test_hook(task["run_id"])
        cfg = Config().with_overrides(task["overrides"])
        automate = {str(k): float(v) for k, v in (task.get("automate") or {}).items()}
        opts = RunOptions(Path(task["scenario"]), work, seed=int(task["seed"]), plot=bool(task["plot"]),
                          automate=automate)
        started = time.monotonic()
        res = run_scenario(opts, cfg)
        status = "failed" if res.summary.get("end_reason") == "error" else "ok"
        out = {"status": status, "error": res.error, "exit_code": res.exit_code, "summary": res.summary}
        if automate:
            out["fleet"] = fleet_outcome(res.summaries)
            if not (work / "traffic.csv").is_file():   # the run's point: a run without it is no result
                out["status"] = "failed"
        if "submitted_s" in task:   # the engine's clock (CLOCK_MONOTONIC: one per machine)
            out["startup_s"] = started - float(task["submitted_s"])
        return out
    except Exception as exc:  # noqa: BLE001 - any failure of the run is its result
        (work / "error.txt").write_text(traceback.format_exc(), encoding="utf-8")
        return {"status": "failed", "error": f"{type(exc).__name__}: {exc}",
                "exit_code": int(getattr(exc, "exit_code", 3)), "summary": {}}


def main(argv: list[str] | None = None, parent_pid: int | None = None) -> int:
    """Run the task of ``argv[0]``; exit when ``parent_pid`` (default: the task's ``parent_pid``) ends."""
    argv = sys.argv[1:] if argv is None else argv
    task_path = Path(argv[0])
    task = json.loads(task_path.read_text(encoding="utf-8"))
    _watch_parent(int(task["parent_pid"]) if parent_pid is None else parent_pid)
    logging.basicConfig(level=logging.WARNING, format="%(levelname)s %(name)s: %(message)s")
    work = task_path.parent
    result = run_task(task, work)
    result["attempt"] = task["attempt"]
    write_json_atomic(work / "result.json", result)
    publish(work, Path(task["run_dir"]))
    return 0


def run_forked(task_path: str, log_path: str, cwd: str, env: dict[str, str]) -> None:
    """In a child of multiprocessing's fork server: become the run's process, as a fresh interpreter
    started by the engine would be (its own process group, the engine's environment ``env``, its
    output to ``log_path``, working in ``cwd``); never returns."""
    rc = 1
    try:
        os.setsid()   # as the engines start runs: killpg reaches the run's children
        for sig in (signal.SIGINT, signal.SIGTERM):
            signal.signal(sig, signal.SIG_DFL)
        os.environ.clear()
        os.environ.update(env)
        null = os.open(os.devnull, os.O_RDONLY)
        log = os.open(log_path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
        os.dup2(null, 0)
        os.dup2(log, 1)
        os.dup2(log, 2)
        os.close(null)
        os.close(log)
        os.chdir(cwd)
        rc = main([task_path], parent_pid=os.getppid())
    except SystemExit as exc:
        rc = exc.code if isinstance(exc.code, int) else 1
    except BaseException:  # noqa: BLE001 - the run's log is where its failure is told
        traceback.print_exc()
    finally:
        try:
            sys.stdout.flush()
            sys.stderr.flush()
        finally:
            os._exit(rc)


if __name__ == "__main__":
    raise SystemExit(main())
