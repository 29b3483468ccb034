"""A warmed-up process that forks a study's runs: ``python -m sumo_acodwa.study.forkserver LOG WARM.json``.

A run started as a fresh interpreter spends about 1.3 s of its 3.4 s (a dense corridor on
this project's 2-core machine) before its first control step: importing numpy, scipy,
numba and libsumo and the planners, and loading the compiled kernels from numba's cache.
This process pays that once: it imports everything, drives a few seconds of the study's
first runs (one per planner set-up, outputs thrown away) so that every kernel those
planners use is loaded, and then forks one child per run. Each child is still a process
of its own, a copy of the warmed-up one: a run that crashes, hangs or is killed takes
nothing else with it, and its state starts from the same point as every other run's.
The child runs :func:`sumo_acodwa.study.child.main` exactly as a fresh interpreter would.

Protocol (one JSON object per line). The engine writes to this process's stdin
``{"id": N, "task": PATH, "log": PATH, "cwd": PATH}``; this process answers on the pipe it
was given as stdout ``{"ready": PID}`` once warm (or ``{"error": TEXT}`` and exits),
``{"id": N, "pid": PID}`` per fork, and ``{"exit": PID, "rc": RC}`` when a child ends
(RC as :attr:`subprocess.Popen.returncode`: negative for a signal). Everything else it or
SUMO prints goes to LOG. When stdin closes (the batch or the Dask worker is gone) it kills
its children and exits; a child whose server dies exits by itself (``child._watch_parent``).
"""

from __future__ import annotations

import json
import os
import select
import shutil
import signal
import sys
import tempfile
import threading
import traceback
from pathlib import Path
from typing import Any

WARM_SIM_S = 4.0
"""Simulated time a warm-up run drives [s]: long enough for the first plans and control steps."""
MAX_WARM = 4
"""Warm-up runs at most (one per distinct planner set-up, in the study's order)."""


def warm_tasks(tasks: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """The first task of each distinct set of overrides (at most MAX_WARM), cut to WARM_SIM_S."""
    seen: set[str] = set()
    out: list[dict[str, Any]] = []
    for t in tasks:
        key = json.dumps(t["overrides"], sort_keys=True, default=str)
        if key in seen:
            continue
        seen.add(key)
        over = dict(t["overrides"])
        cap = float(over.get("run.max_sim_time_s", 0) or 0)
        over["run.max_sim_time_s"] = min(cap, WARM_SIM_S) if cap > 0 else WARM_SIM_S
        out.append({"run_id": f"warm-{len(out)}", "scenario": t["scenario"], "overrides": over,
                    "seed": t["seed"], "plot": False})
        if len(out) >= MAX_WARM:
            break
    return out


def _send(fd: int, msg: dict[str, Any]) -> None:
    data = (json.dumps(msg) + "\n").encode()
    while data:
        data = data[os.write(fd, data):]


def _warm_up(tasks: list[dict[str, Any]]) -> None:
    from sumo_acodwa.study.child import run_task
    for task in tasks:
        work = Path(tempfile.mkdtemp(prefix="sumo_acodwa-warm-"))
        try:
            res = run_task(task, work)
            if res["status"] != "ok":
                print(f"warm-up run of {task['scenario']}: {res['error']}", file=sys.stderr, flush=True)
        finally:
            shutil.rmtree(work, ignore_errors=True)


def _child(req: dict[str, Any], proto: int) -> None:
    """In the forked child: become the run's process (never returns)."""
    rc = 1
    try:
        os.setsid()  # its own process group, as the engines start runs: killpg reaches its children
        for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGPIPE, signal.SIGCHLD):
            signal.signal(sig, signal.SIG_DFL)
        os.close(proto)
        null = os.open(os.devnull, os.O_RDONLY)
        log = os.open(req["log"], os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
        os.dup2(null, 0)
        os.dup2(log, 1)
        os.dup2(log, 2)
        os.close(null)
        os.close(log)
        os.chdir(req["cwd"])
        from sumo_acodwa.study import child
        rc = child.main([req["task"]])
    except SystemExit as exc:
        rc = exc.code if isinstance(exc.code, int) else 1
    except BaseException:  # noqa: BLE001 - the child's log is where its failure is told
        traceback.print_exc()
    finally:
        try:
            sys.stdout.flush()
            sys.stderr.flush()
        finally:
            os._exit(rc)


def _reap(proto: int, children: set[int]) -> None:
    while children:
        try:
            pid, status = os.waitpid(-1, os.WNOHANG)
        except ChildProcessError:
            children.clear()
            return
        if pid == 0:
            return
        children.discard(pid)
        _send(proto, {"exit": pid, "rc": os.waitstatus_to_exitcode(status)})


def serve(log_path: str, warm_path: str) -> int:
    # The protocol keeps the pipe we were given as stdout; SUMO and Python print to the log.
    proto = os.dup(1)
    log = os.open(log_path, os.O_WRONLY | os.O_CREAT | os.O_APPEND, 0o644)
    os.dup2(log, 1)
    os.dup2(log, 2)
    os.close(log)
    try:
        import sumo_acodwa.sim.cosim  # noqa: F401 - the imports every run needs
        import sumo_acodwa.study.child  # noqa: F401
        warm = json.loads(Path(warm_path).read_text(encoding="utf-8"))
        os.unlink(warm_path)
        _warm_up(warm)
        from sumo_acodwa.jit import stop_helpers
        stop_helpers()                     # the kernels' helper threads the warm-up started
        if threading.active_count() != 1:  # forking a process with threads is not safe
            raise RuntimeError(f"{threading.active_count()} threads after the warm-up; cannot fork")
    except BaseException as exc:  # noqa: BLE001 - the engine then starts fresh interpreters
        traceback.print_exc()
        _send(proto, {"error": f"{type(exc).__name__}: {exc}"})
        return 1
    _send(proto, {"ready": os.getpid()})
    children: set[int] = set()
    buf = b""
    try:
        while True:
            ready, _, _ = select.select([0], [], [], 0.05)
            if ready:
                data = os.read(0, 65536)
                if not data:
                    break
                buf += data
                while b"\n" in buf:
                    line, buf = buf.split(b"\n", 1)
                    req = json.loads(line)
                    pid = os.fork()
                    if pid == 0:
                        _child(req, proto)
                    children.add(pid)
                    _send(proto, {"id": req["id"], "pid": pid})
            _reap(proto, children)
    finally:
        for pid in children:  # the engine is gone: so are its runs
            try:
                os.killpg(pid, signal.SIGKILL)
            except (ProcessLookupError, PermissionError):
                pass
    return 0


if __name__ == "__main__":
    raise SystemExit(serve(sys.argv[1], sys.argv[2]))
