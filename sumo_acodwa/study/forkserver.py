"""The warm-up of the fork server a study's runs are forked from: what its preload import does.

A run started as a fresh interpreter spends about 1.3 s of its 3.4 s (a dense corridor on
this project's 2-core machine) before its first control step: importing numpy, scipy,
numba and libsumo and the planners, and loading the compiled kernels from numba's cache.
The engines (:class:`sumo_acodwa.study.engines.ForkServer`) start multiprocessing's
``forkserver`` with this module as its preload, so that the server pays that once: it
imports everything, drives a few seconds of the study's first runs (one per planner set-up,
outputs thrown away; a fleet study's with nobody automated, :func:`_no_agents`) so that every
kernel those planners use is loaded, and then forks one
child per run (:func:`sumo_acodwa.study.child.run_forked`). Each child is still a process
of its own, a copy of the warmed-up one: a run that crashes, hangs or is killed takes
nothing else with it, and its state starts from the same point as every other run's.
``python benchmarks/forkserver.py`` measures forked against fresh runs side by side.

Imported with the environment variable ``SUMO_ACODWA_PRELOAD`` = ``{"dir": DIR, "log":
LOG}`` (JSON), the import reads (and deletes) the warm-up tasks of ``DIR/warm.json``, sends
what it and SUMO print to LOG, leaves the terminal's session (a Ctrl-C is the batch's to
handle), warms up, and writes ``DIR/ready`` (or ``DIR/error``, the reason); the engine waits
for either, then removes DIR.
Imported without it (anywhere else) it does nothing but define :func:`warm_tasks`.
"""

from __future__ import annotations

import contextlib
import json
import os
import shutil
import sys
import tempfile
import threading
import traceback
from pathlib import Path
from typing import Any

PRELOAD_MODULE = __name__
PRELOAD_ENV = "SUMO_ACODWA_PRELOAD"
"""The environment variable that makes this module's import the fork server's warm-up."""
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
                    "seed": t["seed"], "plot": False, "automate": _no_agents(t.get("automate") or {})})
        if len(out) >= MAX_WARM:
            break
    return out


def _no_agents(automate: dict[str, float]) -> dict[str, float]:
    """A fleet run's warm-up automates nobody (share 0): it imports and starts SUMO as the runs do,
    and leaves no thread behind (a fleet agent's replanning worker outlives the run, and a process
    with threads cannot fork), so the server forks; the runs load the kernels themselves."""
    return {k: 0.0 for k in automate}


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


def preload(spec: str) -> None:
    """The fork server's warm-up (see the module docstring); never raises."""
    cfg = json.loads(spec)
    out = Path(cfg["dir"])
    try:
        log = os.open(cfg["log"], os.O_WRONLY | os.O_CREAT | os.O_APPEND, 0o644)
        os.dup2(log, 1)
        os.dup2(log, 2)
        os.close(log)
        os.setsid()
        os.chdir(Path(cfg["log"]).parent)
        import sumo_acodwa.sim.cosim  # noqa: F401 - the imports every run needs
        import sumo_acodwa.study.child  # noqa: F401
        warm = json.loads((out / "warm.json").read_text(encoding="utf-8"))
        (out / "warm.json").unlink()
        _warm_up(warm)
        from sumo_acodwa.jit import stop_helpers
        stop_helpers()                     # the kernels' helper threads the warm-up started
        if threading.active_count() != 1:  # forking a process with threads is not safe
            raise RuntimeError(f"{threading.active_count()} threads after the warm-up; cannot fork")
        (out / "ready").write_text(str(os.getpid()), encoding="utf-8")
    except BaseException as exc:  # noqa: BLE001 - the engine then starts fresh interpreters
        traceback.print_exc()
        with contextlib.suppress(OSError):
            (out / "error").write_text(f"{type(exc).__name__}: {exc}", encoding="utf-8")
    finally:
        sys.stdout.flush()
        sys.stderr.flush()


if os.environ.get(PRELOAD_ENV):
    preload(os.environ.pop(PRELOAD_ENV))
