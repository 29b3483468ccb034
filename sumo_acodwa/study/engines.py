"""Engines that run a study's runs: local processes, or Dask.

Every run is its own process (:mod:`sumo_acodwa.study.child`), forked from a
warmed-up :class:`ForkServer` (multiprocessing's ``forkserver`` start method,
preloaded with the warm-up of :mod:`sumo_acodwa.study.forkserver`; one per
engine, or per Dask worker) or, with ``fork=False``, where fork is missing,
when the server cannot start, or in a daemonic Dask worker (which may not
start children; the LocalCluster's workers are not daemonic, remote ones are
unless started with ``DASK_DISTRIBUTED__WORKER__DAEMON=False``), a fresh
interpreter. It is watched by a
:class:`RunProcess`, which kills it at the study's time limit (status
``timeout``) and turns a death without a result (a crash, SIGKILL) into status
``failed``. :class:`LocalEngine` keeps ``workers`` such processes going from
the batch process; :class:`DaskEngine` submits one task per run, and each task
(:func:`execute_run`) starts and watches the run's process on its Dask worker,
so a crashing SUMO never takes the worker down and time limits work the same.
Both yield ``(task, result)`` pairs as runs finish.
"""

from __future__ import annotations

import contextlib
import json
import logging
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
import uuid
from collections import deque
from collections.abc import Iterable, Iterator
from pathlib import Path
from typing import IO, Any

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


def fork_available() -> bool:
    """Runs can be forked from a warmed-up process here: Linux (Windows has no fork; macOS's is not
    safe once some system libraries are loaded)."""
    return hasattr(os, "fork") and sys.platform.startswith("linux")


def server_log(task: dict[str, Any]) -> Path:
    """Where a fork server of this task's study writes what it prints: ``<study>/forkserver.log``."""
    return Path(task["run_dir"]).parent.parent / "forkserver.log"


_MP_LOCK = threading.Lock()
"""Starting and stopping this process's multiprocessing fork server (there is one per process)."""
_OWNER: list[ForkServer | None] = [None]
"""The ForkServer that started the running server: the one that stops it."""


def _mp_server_pid() -> int | None:
    """The pid of this process's multiprocessing fork server, if it started one (a private attribute:
    multiprocessing tells it nowhere else)."""
    import multiprocessing.forkserver as mpfs
    return mpfs._forkserver._forkserver_pid  # type: ignore[attr-defined]


def _stop_mp_server() -> None:
    """Stop this process's multiprocessing fork server, if any (SIGKILL: it may be warming up, and it
    exits only once every child it forked has; a run whose server dies exits by itself)."""
    import multiprocessing.forkserver as mpfs
    pid = _mp_server_pid()
    if pid is None:
        return
    with contextlib.suppress(ProcessLookupError):
        os.kill(pid, signal.SIGKILL)
    try:
        mpfs._forkserver._stop()  # type: ignore[attr-defined]  # close its pipe, reap it, forget it
    except ChildProcessError:
        mpfs._forkserver._forkserver_pid = None  # type: ignore[attr-defined]


class ForkServer:
    """This process's :mod:`multiprocessing` fork server, warmed up for a study (thread-safe).

    multiprocessing's ``forkserver`` start method keeps one server per process, which imports the
    modules given to ``set_forkserver_preload`` and then forks a child per ``Process.start()``.
    This class starts it (stopping one that is running) with :mod:`sumo_acodwa.study.forkserver`
    preloaded, whose import does the warm-up and leaves a file ``ready`` (or ``error``) in this
    server's temporary directory, and stops it on :meth:`close`. Its output goes to ``log_path``."""

    READY_TIMEOUT_S = 300.0
    """How long the warm-up may take before the runs start as fresh interpreters instead [s]."""
    FORK_TIMEOUT_S = 30.0
    """How long a warm server may take to fork a run before it is stopped [s]."""

    def __init__(self, warm: list[dict[str, Any]], log_path: Path) -> None:
        import multiprocessing
        import multiprocessing.forkserver as mpfs

        from sumo_acodwa.study.forkserver import PRELOAD_ENV, PRELOAD_MODULE
        self.ctx = multiprocessing.get_context("forkserver")
        self.dir = Path(tempfile.mkdtemp(prefix="sumo_acodwa-forkserver-"))
        self.log_path = log_path
        self.ready: bool | None = None
        self.error = ""
        self.stuck = False
        self._told = False
        self._runs: list[ForkedProcess] = []
        self._lock = threading.Lock()
        saved = {k: os.environ.get(k) for k in (PRELOAD_ENV, "PYTHONPATH")}
        with _MP_LOCK:
            try:
                (self.dir / "warm.json").write_text(json.dumps(warm), encoding="utf-8")
                _stop_mp_server()
                self.ctx.set_forkserver_preload([PRELOAD_MODULE])
                # The server is started with this environment: what to warm up, and the package
                # importable (multiprocessing gives the server none of this process's sys.path).
                os.environ[PRELOAD_ENV] = json.dumps({"dir": str(self.dir), "log": str(log_path)})
                os.environ["PYTHONPATH"] = _child_env()["PYTHONPATH"]
                mpfs.ensure_running()
                _OWNER[0] = self
            except OSError:
                shutil.rmtree(self.dir, ignore_errors=True)
                raise
            finally:
                for k, v in saved.items():
                    if v is None:
                        os.environ.pop(k, None)
                    else:
                        os.environ[k] = v
            self.pid = int(_mp_server_pid() or 0)
        self.t0 = time.monotonic()

    def _state(self, wait_s: float) -> bool | None:
        """The warm-up's outcome, waiting up to ``wait_s`` for it (None: not done yet)."""
        t_end = time.monotonic() + wait_s
        while self.ready is None:
            if (self.dir / "ready").exists():
                self.ready = True
            elif (self.dir / "error").exists():
                self.ready = False
                self.error = (self.dir / "error").read_text(encoding="utf-8", errors="replace").strip()
            elif _gone(self.pid):
                self.ready, self.error = False, "exited while warming up"
            elif time.monotonic() - self.t0 > self.READY_TIMEOUT_S:
                self.ready, self.error = False, f"did not warm up within {self.READY_TIMEOUT_S:g} s"
            elif time.monotonic() < t_end:
                time.sleep(0.02)
            else:
                break
            if self.ready is not None:   # its files have been read (a Dask worker's server is never closed)
                shutil.rmtree(self.dir, ignore_errors=True)
        return self.ready

    def usable(self, wait_s: float = 0.0) -> bool:
        """Warm and serving (waiting up to ``wait_s`` for the warm-up). While it warms up, runs start
        as fresh interpreters; when the warm-up fails or takes longer than READY_TIMEOUT_S, the
        server is stopped and that is said once."""
        with self._lock:
            state = self._state(wait_s)
            if state is None:
                return False
            if state and self.alive:
                return True
            if not self._told:
                self._told = True
                why = "died" if state else self.error
                log.warning("runs start as fresh interpreters: the fork server %s (see %s)", why, self.log_path)
                if not state:  # it has no runs yet
                    self._stop()
        return False

    @property
    def alive(self) -> bool:
        return bool(self.ready) and not self.stuck and not _gone(self.pid)

    def spawn(self, task_path: Path, log_path: Path, cwd: Path) -> ForkedProcess | None:
        """Fork one run process (None when the server is gone, or this process may not have children:
        a daemonic Dask worker)."""
        from sumo_acodwa.study.child import run_forked
        if not self.alive:
            return None
        proc = self.ctx.Process(target=run_forked, name=f"run-{cwd.name}",
                                args=(str(task_path), str(log_path), str(cwd), dict(os.environ)))
        # A stuck server would block start() for good: it is killed, start() fails, the run starts
        # fresh (and a child forked in that moment exits at once, its server gone).
        guard = threading.Timer(self.FORK_TIMEOUT_S, self._kill_stuck)
        guard.start()
        try:
            proc.start()
        except (OSError, EOFError, AssertionError) as exc:
            log.debug("the fork server did not fork: %r", exc)
            return None
        finally:
            guard.cancel()
        run = ForkedProcess(self, proc)
        with self._lock:
            self._runs = [r for r in self._runs if r.poll() is None] + [run]
        return run

    @property
    def busy(self) -> bool:
        """Some run it forked has not ended yet."""
        with self._lock:
            return any(r.poll() is None for r in self._runs)

    def _kill_stuck(self) -> None:
        self.stuck = True
        log.warning("the fork server did not fork within %g s; stopping it", self.FORK_TIMEOUT_S)
        with contextlib.suppress(ProcessLookupError):
            os.kill(self.pid, signal.SIGKILL)

    def _stop(self) -> None:
        with _MP_LOCK:
            if _OWNER[0] is self:   # (multiprocessing starts it again when a fork finds it dead)
                _stop_mp_server()
                _OWNER[0] = None
        shutil.rmtree(self.dir, ignore_errors=True)

    def close(self) -> None:
        """Stop the server; runs it still has exit by themselves."""
        with self._lock:
            self._stop()


def _gone(pid: int) -> bool:
    """The process has ended (a zombie that nobody reaps counts as ended)."""
    try:
        with open(f"/proc/{pid}/stat", encoding="ascii", errors="replace") as fh:
            return fh.read().rpartition(")")[2].split()[0] in ("Z", "X")
    except (OSError, IndexError):
        return True


class ForkedProcess:
    """A run process forked by a :class:`ForkServer`, with the part of Popen's interface RunProcess uses."""

    LOST_RC = 70
    """The exit code of a run whose server died before it (the run then exits by itself)."""

    def __init__(self, server: ForkServer, proc: Any) -> None:
        self.server = server
        self.proc = proc
        self.pid = int(proc.pid)

    def poll(self) -> int | None:
        rc: int | None = self.proc.exitcode
        # multiprocessing reads the exit code from the server; a dead server gives 255 at once,
        # while the run, no longer anyone's child, is still ending
        if rc == 255 and _gone(self.server.pid):
            return self.LOST_RC if _gone(self.pid) else None
        return rc

    def wait(self) -> int:
        while (rc := self.poll()) is None:
            time.sleep(0.01)
        return rc

    def kill(self) -> None:
        with contextlib.suppress(ProcessLookupError):
            os.kill(self.pid, signal.SIGKILL)


def start_server(tasks: list[dict[str, Any]]) -> ForkServer | None:
    """A fork server for these tasks, warming up in the background (None, said in the log, when it cannot start)."""
    from sumo_acodwa.study.forkserver import warm_tasks
    try:
        return ForkServer(warm_tasks(tasks), server_log(tasks[0]))
    except OSError as exc:
        log.warning("runs start as fresh interpreters: cannot start the fork server: %s", exc)
        return None


def new_attempt() -> str:
    return uuid.uuid4().hex[:10]


def failed(error: str, **extra: Any) -> dict[str, Any]:
    """The result of a run that produced none of its own (it could not start, was lost or killed)."""
    return {"status": "failed", "error": error, "exit_code": "", "summary": {}, **extra}


class RunProcess:
    """One run's process: start it, poll it, kill it; its result when it ends."""

    def __init__(self, task: dict[str, Any], server: ForkServer | None = None) -> None:
        # A fresh attempt token per execution: Dask may execute one task twice (a lost worker).
        self.task = dict(task, attempt=new_attempt())
        self.run_dir = Path(task["run_dir"])
        self.work = self.run_dir.with_name(f"{WORK_PREFIX}{task['run_id']}-{self.task['attempt']}")
        self.server = server
        self.proc: subprocess.Popen | ForkedProcess | None = None
        self.t0 = 0.0
        self._log: IO[bytes] | None = None

    def start(self) -> None:
        self.work.mkdir(parents=True, exist_ok=False)
        self.t0 = self.task["submitted_s"] = time.monotonic()   # the run's startup_s counts from here
        if self.server is not None and self.server.alive:
            task = dict(self.task, parent_pid=self.server.pid)
            (self.work / "task.json").write_text(json.dumps(task, indent=1), encoding="utf-8")
            self.proc = self.server.spawn(self.work / "task.json", self.work / "child.log", self.work)
            if self.proc is not None:
                return
            log.warning("run %s: the fork server is gone; starting a fresh interpreter", self.task["run_id"])
        task = dict(self.task, parent_pid=os.getpid())
        (self.work / "task.json").write_text(json.dumps(task, indent=1), encoding="utf-8")
        self._log = open(self.work / "child.log", "wb")  # noqa: SIM115 - the child's stdout until it ends; _close_log closes it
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


_WORKER_SERVER: list[ForkServer | None] = [None]
_WORKER_LOCK = threading.Lock()


def _worker_server(task: dict[str, Any]) -> ForkServer | None:
    """This (Dask worker) process's fork server, started and warmed up with its first task; a task of
    another study replaces it once it has no runs (its memory back, its log in that study)."""
    with _WORKER_LOCK:
        server = _WORKER_SERVER[0]
        stale = server is not None and server.log_path != server_log(task) and not server.busy
        if server is None or (server.ready and not server.alive) or stale:
            if server is not None:
                server.close()
            _WORKER_SERVER[0] = server = start_server([task])
        return server


def execute_run(task: dict[str, Any], fork: bool = False) -> dict[str, Any]:
    """Run one task to its end in a child process (blocking); the Dask task."""
    import multiprocessing
    # a daemonic process may not start multiprocessing children: such workers start fresh interpreters
    fork = fork and fork_available() and not multiprocessing.current_process().daemon
    server = _worker_server(task) if fork else None
    rp = RunProcess(task, server if server is not None and server.usable() else None)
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
    warm_wait_s = 0.0
    """How long a run waits for the fork server's warm-up before it starts as a fresh interpreter [s]."""

    def __init__(self, workers: int, fork: bool = True) -> None:
        self.workers = max(1, int(workers))
        self.fork = fork and fork_available()
        self.active: list[RunProcess] = []
        self.server: ForkServer | None = None

    def run(self, tasks: Iterable[dict[str, Any]]) -> Iterator[tuple[dict[str, Any], dict[str, Any]]]:
        pending = deque(tasks)
        if self.fork and pending and self.server is None:
            self.server = start_server(list(pending))
        while pending or self.active:
            while pending and len(self.active) < self.workers:
                server = self.server if self.server is not None and self.server.usable(self.warm_wait_s) else None
                rp = RunProcess(pending.popleft(), server)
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
        if self.server is not None:
            self.server.close()
            self.server = None


class DaskEngine:
    """One Dask task per run, on a LocalCluster (``workers`` processes) or at ``scheduler``."""

    name = "dask"

    def __init__(self, workers: int, scheduler: str | None = None, fork: bool = True) -> None:
        from dask.distributed import Client, LocalCluster
        self.fork = fork
        if not logging.getLogger().isEnabledFor(logging.INFO):  # the CLI without --debug
            logging.getLogger("distributed").setLevel(logging.WARNING)
        self.cluster = None
        if scheduler:
            try:
                self.client = Client(scheduler, timeout="15s")
            except (OSError, TimeoutError, ValueError) as exc:
                raise InputError(f"cannot connect to the Dask scheduler {scheduler}: {exc}") from None
        else:
            import dask
            with dask.config.set({"distributed.worker.daemon": False}):  # so that they may fork runs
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
            self._futures.append(self.client.submit(execute_run, t, self.fork, key=key, pure=False))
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


def make_engine(name: str, workers: int, scheduler: str | None, fork: bool = True) -> LocalEngine | DaskEngine:
    """``fork``: fork each run from a warmed-up process (where possible), else a fresh interpreter per run."""
    if name == "local":
        if scheduler:
            raise InputError("--scheduler needs --engine dask")
        return LocalEngine(workers, fork)
    if name == "dask":
        try:
            import dask.distributed  # noqa: F401
        except ImportError:
            raise InputError("--engine dask needs dask[distributed] (pip install -e \".[dask]\")") from None
        return DaskEngine(workers, scheduler, fork)
    raise InputError(f"unknown engine {name!r} (local or dask)")
