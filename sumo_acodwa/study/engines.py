"""Engines that run a study's runs: local processes, or Dask.

Every run is its own process (:mod:`sumo_acodwa.study.child`) watched by a
:class:`RunProcess`, which kills it at the study's time limit (status
``timeout``) and turns a death without a result (a crash, SIGKILL) into status
``failed``. :class:`LocalEngine` keeps ``workers`` such processes going from
the batch process; :class:`DaskEngine` submits one task per run, and each task
(:func:`execute_run`) starts and watches the run's process on its Dask worker,
so a crashing SUMO never takes the worker down and time limits work the same.
Both yield ``(task, result)`` pairs as runs finish.
"""

from __future__ import annotations

import logging
import os
import signal
import subprocess
import sys
import time
import uuid
from collections import deque
from pathlib import Path
from typing import IO, Any, Iterable, Iterator

from sumo_acodwa.errors import InputError
from sumo_acodwa.study.child import publish, write_json_atomic
from sumo_acodwa.study.results import read_run_dir

log = logging.getLogger(__name__)

POLL_S = 0.05
"""How often the engines look at their run processes [s]."""
WORK_PREFIX = ".work-"


def _child_env() -> dict[str, str]:
    """This environment, with the package importable even when it is not installed."""
    env = dict(os.environ)
    root = str(Path(__file__).resolve().parents[2])
    env["PYTHONPATH"] = root + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
    return env


def new_attempt() -> str:
    return uuid.uuid4().hex[:10]


def failed(error: str, **extra: Any) -> dict[str, Any]:
    """The result of a run that produced none of its own (it could not start, was lost or killed)."""
    return {"status": "failed", "error": error, "exit_code": "", "summary": {}, **extra}


class RunProcess:
    """One run's process: start it, poll it, kill it; its result when it ends."""

    def __init__(self, task: dict[str, Any]) -> None:
        # A fresh attempt token per execution: Dask may execute one task twice (a lost worker).
        self.task = dict(task, attempt=new_attempt())
        self.run_dir = Path(task["run_dir"])
        self.work = self.run_dir.with_name(f"{WORK_PREFIX}{task['run_id']}-{self.task['attempt']}")
        self.proc: subprocess.Popen | None = None
        self.t0 = 0.0
        self._log: IO[bytes] | None = None

    def start(self) -> None:
        import json
        self.work.mkdir(parents=True, exist_ok=False)
        task = dict(self.task, parent_pid=os.getpid())
        (self.work / "task.json").write_text(json.dumps(task, indent=1), encoding="utf-8")
        self._log = open(self.work / "child.log", "wb")
        self.t0 = time.monotonic()
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "sumo_acodwa.study.child", str(self.work / "task.json")],
            stdin=subprocess.DEVNULL, stdout=self._log, stderr=subprocess.STDOUT,
            start_new_session=True,  # a Ctrl-C on the batch's terminal is the batch's to handle
            cwd=str(self.work), env=_child_env())

    @property
    def elapsed_s(self) -> float:
        return time.monotonic() - self.t0

    def poll(self) -> dict[str, Any] | None:
        """The result if the run has ended (or was just killed at its time limit), else None."""
        if self.proc is None:
            raise RuntimeError("RunProcess.poll before start")
        rc = self.proc.poll()
        if rc is None:
            if self.elapsed_s <= float(self.task["timeout_s"]):
                return None
            self.kill()
            res = self._published()
            if res is not None:  # it finished just as the limit struck
                return res
            return self._record("timeout", f"time limit of {float(self.task['timeout_s']):g} s exceeded")
        res = self._published()
        if res is not None:
            return res
        if rc < 0:
            try:
                why = f"run process killed by signal {signal.Signals(-rc).name}"
            except ValueError:
                why = f"run process killed by signal {-rc}"
        else:
            why = f"run process exited with code {rc} without a result"
        return self._record("failed", why + self._log_tail())

    def kill(self) -> None:
        if self.proc is None or self.proc.poll() is not None:
            self._close_log()
            return
        try:
            os.killpg(self.proc.pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            self.proc.kill()
        self.proc.wait()
        self._close_log()

    def _close_log(self) -> None:
        if self._log is not None:
            self._log.close()
            self._log = None

    def _published(self) -> dict[str, Any] | None:
        res = read_run_dir(self.run_dir)
        if (res is None or res.get("attempt") != self.task["attempt"]) and self.work.is_dir():
            done = read_run_dir(self.work)  # ended between writing result.json and publishing it
            if done is not None and done.get("attempt") == self.task["attempt"] and "recovered" not in done:
                try:
                    publish(self.work, self.run_dir)
                    res = done
                except OSError:
                    pass
        if res is not None and res.get("attempt") == self.task["attempt"]:
            self._close_log()
            res["run_wall_s"] = self.elapsed_s
            return res
        return None

    def _log_tail(self, n: int = 3) -> str:
        try:
            lines = (self.work / "child.log").read_text(encoding="utf-8", errors="replace").splitlines()
        except OSError:
            return ""
        tail = [s for s in lines if s.strip()][-n:]
        return (": " + " | ".join(tail)) if tail else ""

    def _record(self, status: str, error: str) -> dict[str, Any]:
        """A result the run could not write itself; its partial outputs go to the run dir."""
        self._close_log()
        res = dict(failed(error, attempt=self.task["attempt"]), status=status)
        if self.work.exists():
            try:
                write_json_atomic(self.work / "result.json", res)
                publish(self.work, self.run_dir)
            except OSError as exc:
                log.warning("run %s: could not keep its outputs: %s", self.task["run_id"], exc)
        res["run_wall_s"] = self.elapsed_s
        return res


def execute_run(task: dict[str, Any]) -> dict[str, Any]:
    """Run one task to its end in a child process (blocking); the Dask task."""
    rp = RunProcess(task)
    try:
        rp.start()
    except OSError as exc:
        return failed(f"cannot start the run process: {exc}")
    try:
        while True:
            res = rp.poll()
            if res is not None:
                return res
            time.sleep(POLL_S)
    finally:
        rp.kill()


class LocalEngine:
    """Up to ``workers`` run processes at a time, started from this process."""

    name = "local"

    def __init__(self, workers: int) -> None:
        self.workers = max(1, int(workers))
        self.active: list[RunProcess] = []

    def run(self, tasks: Iterable[dict[str, Any]]) -> Iterator[tuple[dict[str, Any], dict[str, Any]]]:
        pending = deque(tasks)
        while pending or self.active:
            while pending and len(self.active) < self.workers:
                rp = RunProcess(pending.popleft())
                try:
                    rp.start()
                except OSError as exc:
                    yield rp.task, failed(f"cannot start the run process: {exc}")
                    continue
                self.active.append(rp)
            for rp in list(self.active):
                res = rp.poll()
                if res is not None:
                    self.active.remove(rp)
                    yield rp.task, res
            time.sleep(POLL_S)

    def close(self) -> None:
        """Kill the runs still going (an interrupted batch); they are run again on resume."""
        for rp in self.active:
            rp.kill()
        self.active.clear()


class DaskEngine:
    """One Dask task per run, on a LocalCluster (``workers`` processes) or at ``scheduler``."""

    name = "dask"

    def __init__(self, workers: int, scheduler: str | None = None) -> None:
        from dask.distributed import Client, LocalCluster
        if not logging.getLogger().isEnabledFor(logging.INFO):  # the CLI without --debug
            logging.getLogger("distributed").setLevel(logging.WARNING)
        self.cluster = None
        if scheduler:
            try:
                self.client = Client(scheduler, timeout="15s")
            except (OSError, TimeoutError, ValueError) as exc:
                raise InputError(f"cannot connect to the Dask scheduler {scheduler}: {exc}") from None
        else:
            self.cluster = LocalCluster(n_workers=max(1, int(workers)), threads_per_worker=1, processes=True,
                                        dashboard_address=None, silence_logs=logging.ERROR)
            self.client = Client(self.cluster)
        self._futures: list[Any] = []

    def run(self, tasks: Iterable[dict[str, Any]]) -> Iterator[tuple[dict[str, Any], dict[str, Any]]]:
        from dask.distributed import as_completed
        by_key: dict[str, dict[str, Any]] = {}
        for t in tasks:
            key = f"run-{t['run_id']}-{new_attempt()}"
            by_key[key] = t
            self._futures.append(self.client.submit(execute_run, t, key=key, pure=False))
        for fut in as_completed(self._futures):
            t = by_key[fut.key]
            try:
                res = fut.result()
            except Exception as exc:  # noqa: BLE001 - a lost worker (KilledWorker) or a task error
                res = failed(f"Dask task failed: {type(exc).__name__}: {exc}")
            yield t, res

    def close(self) -> None:
        try:
            if self._futures:
                self.client.cancel(self._futures)
            self.client.close()
        finally:
            if self.cluster is not None:
                self.cluster.close()


def make_engine(name: str, workers: int, scheduler: str | None) -> LocalEngine | DaskEngine:
    if name == "local":
        if scheduler:
            raise InputError("--scheduler needs --engine dask")
        return LocalEngine(workers)
    if name == "dask":
        try:
            import dask.distributed  # noqa: F401
        except ImportError:
            raise InputError("--engine dask needs dask[distributed] (pip install -e \".[dask]\")") from None
        return DaskEngine(workers, scheduler)
    raise InputError(f"unknown engine {name!r} (local or dask)")
