"""The replanner: a job is adopted at a fixed latency, or later when its counted work needs more
control steps at the budget; the control loop does not wait for a job whose work already
exceeds the step's share, and the adoption step does not depend on how fast the worker runs."""

from __future__ import annotations

import threading
import time

import numpy as np
import pytest

from sumo_acodwa.config import Config
from sumo_acodwa.planning import replan
from sumo_acodwa.planning.aco import aco_route
from sumo_acodwa.planning.replan import EXPANSIONS, WORK_US, Replanner, meter, work_us
from sumo_acodwa.planning.route_grid import RouteGrid


def _job(units: int, chunks: int = 10, pause_s: float = 0.0, gate: threading.Event | None = None):
    """A job that counts ``units`` expansions in ``chunks`` steps (pausing between them) and
    returns them; with ``gate``, it stops before its last chunk until the gate opens."""
    def run():
        for i in range(chunks):
            if gate is not None and i == chunks - 1:
                assert gate.wait(10.0)
            meter()[EXPANSIONS] += units // chunks
            time.sleep(pause_s)
        return units
    return run


def _adoption_step(rp: Replanner, first: int, last: int = 10_000) -> int:
    for step in range(first, last):
        job = rp.due(step, "route")
        if job is not None:
            assert rp.result(job) is not None
            return step
    raise AssertionError("never adopted")


def test_short_job_is_adopted_at_the_fixed_latency():
    rp = Replanner(10, budget_us=50_000.0)
    assert rp.request(3, "route", _job(100))          # 100 expansions = 6.5 ms of work
    assert not rp.request(4, "route", _job(100))      # one job at a time
    assert rp.due(12, "route") is None and rp.due(13, "recovery") is None
    assert _adoption_step(rp, 13) == 13
    assert rp.last_work_us == pytest.approx(100 * WORK_US[EXPANSIONS])
    rp.close()


@pytest.mark.parametrize("pause_s", [0.0, 0.02])
def test_long_job_is_adopted_when_the_budget_would_have_finished_it(pause_s):
    """5000 expansions = 325 ms of work at 50 ms per step: 7 steps, whether the worker needs 0 or 0.2 s."""
    rp = Replanner(2, budget_us=50_000.0)
    assert rp.request(0, "route", _job(5000, pause_s=pause_s))
    steps = int(np.ceil(work_us(np.array([5000, 0, 0])) / 50_000.0))
    assert steps == 7
    assert _adoption_step(rp, 0) == steps
    rp.close()


def test_loop_does_not_wait_for_a_job_whose_work_exceeds_the_step():
    """The worker has counted 9 of its 10 chunks (2.9 s of work) and is held: steps 2 .. 59 return
    at once (the work counted so far needs more steps); when it finishes, it is adopted at the step
    its whole work needs."""
    gate = threading.Event()
    rp = Replanner(2, budget_us=50_000.0)
    assert rp.request(0, "route", _job(50_000, gate=gate))
    while work_us(rp.pending.counts) < 9 * 5000 * WORK_US[EXPANSIONS]:
        time.sleep(0.001)
    for step in range(2, 59):
        assert rp.due(step, "route") is None
    assert not rp.pending.future.done()
    gate.set()
    assert _adoption_step(rp, 59) == int(np.ceil(50_000 * WORK_US[EXPANSIONS] / 50_000.0))
    rp.close()


def test_without_a_budget_the_loop_waits_at_the_latency():
    rp = Replanner(2, budget_us=0.0)
    assert rp.request(0, "route", _job(50_000, pause_s=0.01))
    assert _adoption_step(rp, 0) == 2
    rp.close()


def test_the_colony_counts_its_ant_moves():
    """aco_route adds its ants' moves to the running job's meter (here the test thread's own)."""
    grid = RouteGrid.from_array(np.zeros((20, 30), bool))
    m = meter()
    m[:] = 0
    cfg = Config().aco
    aco_route(grid, (10, 2), (10, 27), cfg, np.random.default_rng(1))
    # every ant that arrives walks at least the 25 moves between start and goal in each iteration
    assert m[replan.ANT_MOVES] >= cfg.ants * cfg.iterations * 25
    assert m[EXPANSIONS] == 0
