"""The kernels' threads: how many, the pool that runs the parts, and a forked child's own pool."""

from __future__ import annotations

import multiprocessing
import os
import threading
import time

import pytest

from sumo_acodwa import jit
from sumo_acodwa.errors import InputError


def test_threads_come_from_the_environment_or_the_cores(monkeypatch):
    monkeypatch.delenv("SUMO_ACODWA_THREADS", raising=False)
    monkeypatch.delenv("SUMO_ACODWA_ACO_THREADS", raising=False)
    assert jit.threads() == max(1, min(4, len(os.sched_getaffinity(0))))
    monkeypatch.setenv("SUMO_ACODWA_ACO_THREADS", "3")        # the older name still counts
    assert jit.threads() == 3
    monkeypatch.setenv("SUMO_ACODWA_THREADS", "6")            # ... after the new one
    assert jit.threads() == 6
    monkeypatch.setenv("SUMO_ACODWA_THREADS", "0")
    assert jit.threads() == 1
    monkeypatch.setenv("SUMO_ACODWA_THREADS", "two")
    with pytest.raises(InputError, match="SUMO_ACODWA_THREADS='two': give a whole number of threads"):
        jit.threads()


def test_parts_run_at_once_and_an_error_comes_after_every_part_ended():
    names, lock = {}, threading.Lock()
    gate = threading.Barrier(3, timeout=10)      # passes only when the three parts run at the same time

    def part(j: int) -> None:
        gate.wait()
        with lock:
            names[j] = threading.current_thread().name

    jit.in_threads(part, 3)
    assert sorted(names) == [0, 1, 2] and names[0] == threading.current_thread().name
    assert len(set(names.values())) == 3

    ended = []

    def failing(j: int) -> None:
        if j == 2:
            raise ValueError("part 2 failed")
        time.sleep(0.2)
        ended.append(j)

    with pytest.raises(ValueError, match="part 2 failed"):
        jit.in_threads(failing, 3)
    assert sorted(ended) == [0, 1]


def _child(q) -> None:
    out = []
    jit.in_threads(lambda j: out.append(j), 2)
    q.put(sorted(out))


def test_a_forked_child_runs_its_parts_in_its_own_pool():
    jit.in_threads(lambda j: None, 2)           # the parent's pool exists, with its helper thread
    ctx = multiprocessing.get_context("fork")
    q = ctx.Queue()
    p = ctx.Process(target=_child, args=(q,))
    p.start()
    p.join(60)
    if p.is_alive():                            # waiting for a helper that stayed in the parent
        p.kill()
        p.join()
    assert p.exitcode == 0 and q.get(timeout=5) == [0, 1]


_NO_BLAS_PROBE = r"""
import sys
import numpy as np
from sumo_acodwa import jit
from sumo_acodwa.planning import astar
blocked = np.zeros((20, 30), bool)
blocked[:, 15] = True
blocked[10, 15] = False                               # one gap in the wall
assert astar._joined4(blocked.reshape(-1), 20, 30, 2 * 30 + 2, 17 * 30 + 27)    # a compiled kernel ran
blocked[10, 15] = True
assert not astar._joined4(blocked.reshape(-1), 20, 30, 2 * 30 + 2, 17 * 30 + 27)
print("linalg before", "scipy.linalg" in sys.modules)
import numba
@numba.njit
def f(a, b):
    return np.dot(a, b), np.convolve(a, b)
a, b = np.arange(5.0), np.linspace(1.0, 2.0, 5)
d, c = f(a, b)
assert d == np.dot(a, b) and np.allclose(c, np.convolve(a, b)), (d, c)
import scipy.linalg
assert abs(scipy.linalg.det(np.eye(3) * 2.0) - 8.0) < 1e-12
print("linalg after", "scipy.linalg" in sys.modules)
"""


def test_the_kernels_load_without_scipy_linalg_and_numba_blas_still_works():
    """numba's first dispatch would import all of scipy.linalg for its BLAS probe; the kernels load
    without it, and numba's np.dot (BLAS, through scipy), np.convolve and scipy.linalg itself still
    work afterwards in the same process."""
    import subprocess
    import sys
    out = subprocess.run([sys.executable, "-c", _NO_BLAS_PROBE], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split("\n")[:2] == ["linalg before False", "linalg after True"], out.stdout
