"""Replanning off the control loop: a planning job in a worker thread, adopted at a fixed step.

A replan (the ACO route and its Hybrid A* refinement, 0.1-1 s of computation) used to run
inside the control step that asked for it, so that step blocked for up to 1.6 s, 15 control
periods. Here the controller hands the job to one worker thread and keeps driving (following the
old route, or holding the stalled car still) and adopts the result exactly
``latency_steps`` control steps after the request: a fixed latency, not "when it is ready", so the
run does not depend on how fast the machine is (same seed, same steps). The job must be a pure
function of what it was given at the request (the snapshot, the map, a random generator of its
own).

The planners' compiled kernels run without the GIL (numba ``nogil``), so the worker and the
control loop compute at the same time on two cores. When the simulation runs faster than real
time, the worker may not have finished when its step comes; the control loop then waits for it
(:attr:`Replanner.last_wait_s`), which a car driving in real time, ``latency_steps`` control
periods later, would not. ``latency_steps = 0``: the job runs inside the requesting step (the
old, blocking behaviour).
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass
from typing import Any

log = logging.getLogger(__name__)


@dataclass
class Job:
    """A requested planning job."""

    kind: str              # what the controller does with the result ("route" or "recovery")
    asked_step: int        # the control step that asked for it
    due_step: int          # the control step that adopts it
    future: Future
    info: dict             # the controller's own data, e.g. the pose the job plans from


def _timed(fn: Callable[[], Any]) -> tuple[Any, float, float, BaseException | None]:
    """fn's result, wall and thread CPU time [s], and its error (handed to the control loop at adoption)."""
    t0, c0 = time.perf_counter(), time.thread_time()
    try:
        out, exc = fn(), None
    except Exception as e:  # noqa: BLE001 - re-raised in the control loop
        out, exc = None, e
    return out, time.perf_counter() - t0, time.thread_time() - c0, exc


class Replanner:
    """One planning job at a time, run in a worker thread and adopted ``latency_steps`` later."""

    def __init__(self, latency_steps: int) -> None:
        self.latency_steps = int(latency_steps)
        self.pending: Job | None = None
        self.last_wait_s = 0.0      # how long the last adoption waited for the worker [s]
        self.last_job_s = 0.0       # how long the last job computed [s]
        self.last_job_cpu_s = 0.0   # ... in CPU time of the worker thread [s]
        self._pool: ThreadPoolExecutor | None = None

    @property
    def busy(self) -> bool:
        return self.pending is not None

    def request(self, step: int, kind: str, job: Callable[[], Any], **info: Any) -> bool:
        """Start ``job`` (no arguments; returns the plan or raises) for adoption at
        ``step + latency_steps``; False (nothing started) while another job is pending."""
        if self.pending is not None:
            return False
        fut: Future = Future()
        if self.latency_steps <= 0:
            fut.set_result(_timed(job))
        else:
            if self._pool is None:
                self._pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix="replan")
            fut = self._pool.submit(_timed, job)
        self.pending = Job(kind, step, step + self.latency_steps, fut, info)
        return True

    def due(self, step: int, kind: str) -> Job | None:
        """The pending job of ``kind`` if ``step`` is its adoption step (it is then no longer pending)."""
        if self.pending is None or self.pending.kind != kind or step < self.pending.due_step:
            return None
        job, self.pending = self.pending, None
        return job

    def result(self, job: Job) -> Any:
        """The job's plan, waiting for the worker if it is still computing; re-raises its error."""
        t0 = time.perf_counter()
        value, self.last_job_s, self.last_job_cpu_s, exc = job.future.result()
        self.last_wait_s = time.perf_counter() - t0
        if exc is not None:
            raise exc
        return value

    def close(self) -> None:
        """Wait for a running job and end the worker thread."""
        if self._pool is not None:
            self._pool.shutdown(wait=True)
            self._pool = None
        self.pending = None
