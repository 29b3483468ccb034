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
(:attr:`Replanner.waited_s`), which a car driving in real time, ``latency_steps`` control
periods later, would not. ``latency_steps = 0``: the job runs inside the requesting step (the
old, blocking behaviour).

A job that needs more than ``latency_steps`` periods of computation is adopted later, when a
planner with ``budget_us`` of computation per control period would have finished it: the
planners count their work as they go (:func:`meter`: Hybrid A* expansions, the colony's ant
moves, the heuristic's cells), which is the same on every machine, and :data:`WORK_US` turns
the counts into microseconds of this machine's single core. The adoption step is
``asked + max(latency_steps, ceil(work / budget_us))``. While the job is still running, the
control loop waits only when the work counted so far would allow adoption at this step; once the
count passes this step's share it drives on (the car follows the old route, or holds still). So a
long search (a recovery's Hybrid A* through a field that has no way, 20 s before this) no
longer stops the loop: the car stands for as many control periods as the search needs, and a
control step waits at most about one period's budget for the worker.
"""

from __future__ import annotations

import logging
import math
import threading
import time
from collections.abc import Callable
from concurrent.futures import Future, ThreadPoolExecutor, wait
from dataclasses import dataclass
from typing import Any

import numpy as np

from sumo_acodwa.jit import one_thread, one_thread_held

log = logging.getLogger(__name__)

#: the work counters (:func:`meter`): Hybrid A* expansions, ant moves of the colony, heuristic cells
EXPANSIONS, ANT_MOVES, HEURISTIC_CELLS = 0, 1, 2
#: microseconds of one unit of each counter on one core of the reference machine (the 2-core
#: machine of docs/results.md: 65 us per expansion over the recovery searches of fresh fields 2728-2748,
#: 0.04-0.05 us per ant move of the Table 2 colony on corridor_dense, about 1 us per heuristic cell)
WORK_US = np.array([65.0, 0.045, 1.0])

_local = threading.local()


def meter() -> np.ndarray:
    """The work counters (int64, one per :data:`WORK_US` entry) of the planning job running in
    this thread; the planners add to them as they compute. Outside a job: this thread's scratch counters."""
    m = getattr(_local, "meter", None)
    if m is None:
        m = _local.meter = np.zeros(len(WORK_US), np.int64)
    return m


def working() -> bool:
    """A replanning job is computing now, in some thread of this process (this one included: its
    work is metered, :func:`meter`). A job computes inside :func:`~sumo_acodwa.jit.one_thread`, so
    the kernels then keep to one thread (:func:`~sumo_acodwa.jit.kernel_parts`): the job's work is
    counted as one thread walks it, and beside it the worker has the other core; a kernel thread
    there would slow the job, which the loop then waits for (:meth:`Replanner.pace`)."""
    return one_thread_held()


def work_us(counts: np.ndarray) -> float:
    """The computation the counters stand for [us]."""
    return float(np.dot(counts, WORK_US))


@dataclass
class Job:
    """A requested planning job."""

    kind: str              # what the controller does with the result ("route" or "recovery")
    asked_step: int        # the control step that asked for it
    due_step: int          # the control step that adopts it (its earliest until then: later when its work needs more)
    future: Future
    info: dict             # the controller's own data, e.g. the pose the job plans from
    counts: np.ndarray     # its work counters (:func:`meter`), written by the worker as it computes


def _timed(fn: Callable[[], Any], counts: np.ndarray) -> tuple[Any, float, float, BaseException | None]:
    """fn's result, wall and thread CPU time [s], and its error (handed to the control loop at
    adoption); the planners count fn's work into ``counts`` (:func:`meter`)."""
    before = getattr(_local, "meter", None)
    _local.meter = counts
    t0, c0 = time.perf_counter(), time.thread_time()
    try:
        with one_thread():
            out, exc = fn(), None
    except Exception as e:  # noqa: BLE001 - re-raised in the control loop
        out, exc = None, e
    finally:
        _local.meter = before
    return out, time.perf_counter() - t0, time.thread_time() - c0, exc


class Replanner:
    """One planning job at a time, run in a worker thread and adopted ``latency_steps`` later, or
    when ``budget_us`` of computation per control step would have finished it (0: no such limit,
    the loop waits at ``latency_steps`` for however long the job takes)."""

    def __init__(self, latency_steps: int, budget_us: float = 0.0) -> None:
        self.latency_steps = int(latency_steps)
        self.budget_us = float(budget_us)
        self.pending: Job | None = None
        self.waited_s = 0.0         # how long the control loop waited for the worker (the caller resets it) [s]
        self.last_work_us = 0.0     # the last adopted job's work (:func:`work_us`) [us]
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
        counts = np.zeros(len(WORK_US), np.int64)
        if self.latency_steps <= 0:
            fut.set_result(_timed(job, counts))
        else:
            if self._pool is None:
                self._pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix="replan")
            fut = self._pool.submit(_timed, job, counts)
        self.pending = Job(kind, step, step + self.latency_steps, fut, info, counts)
        return True

    def _steps_of(self, work: float) -> int:
        """Control steps a job of ``work`` [us] takes at the budget."""
        return math.ceil(work / self.budget_us - 1e-9) if self.budget_us > 0 else 0

    def _paced(self) -> bool:
        return self.budget_us > 0 and self.latency_steps > 0

    def pace(self, step: int) -> None:
        """Wait (into :attr:`waited_s`) until the pending job has finished or counted more than
        ``step``'s share of work, ``(step - asked) * budget_us``: the simulation, faster than real
        time, keeps pace with the planner, about one budget per step (more where the machine is
        slower than :data:`WORK_US` says, or a phase is counted only after it ran). Not cut short
        before the earliest adoption step either: a worker left behind there is waited for all at
        once at that step (measured: 370 ms against 150)."""
        job = self.pending
        if job is None or not self._paced():
            return
        t0 = time.perf_counter()
        allowed = (step - job.asked_step) * self.budget_us
        while not job.future.done() and work_us(job.counts) <= allowed:
            wait([job.future], timeout=0.0005)
        self.waited_s += time.perf_counter() - t0

    def due(self, step: int, kind: str) -> Job | None:
        """The pending job of ``kind`` if ``step`` is its adoption step (it is then no longer pending).

        With a budget, the adoption step depends on the job's work: :meth:`pace`, then it is
        adopted when it is done and its whole work fits into ``step - asked`` steps."""
        job = self.pending
        if job is None or job.kind != kind or step < job.due_step:
            return None
        if self._paced():
            self.pace(step)
            # still running, its work already exceeds this step's share: the final work does too
            if not job.future.done() or job.asked_step + self._steps_of(work_us(job.counts)) > step:
                return None
        self.pending = None
        job.due_step = step
        return job

    def result(self, job: Job) -> Any:
        """The job's plan, waiting for the worker if it is still computing; re-raises its error."""
        t0 = time.perf_counter()
        value, self.last_job_s, self.last_job_cpu_s, exc = job.future.result()
        self.waited_s += time.perf_counter() - t0
        self.last_work_us = work_us(job.counts)
        log.debug("%s job of step %d adopted at %d: work %.0f us %s, %.3f s CPU", job.kind, job.asked_step,
                  job.due_step, self.last_work_us, job.counts.tolist(), self.last_job_cpu_s)
        if exc is not None:
            raise exc
        return value

    def close(self) -> None:
        """Wait for a running job and end the worker thread."""
        if self._pool is not None:
            self._pool.shutdown(wait=True)
            self._pool = None
        self.pending = None
