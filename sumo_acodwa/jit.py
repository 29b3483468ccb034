"""Compiled kernels: one decorator for the package's numba hot loops, and the threads they spread over.

``@kernel`` is ``numba.njit(cache=True, nogil=True)`` (a planner in a worker thread does
not hold up the control loop): the machine code is written next to
the source (or, for a read-only install, to numba's user-wide cache directory,
``NUMBA_CACHE_DIR`` if set), so the processes of a study load it instead of
each compiling it again. When no cache location is writable, the kernel is
compiled in memory, silently (each process then pays the compilation once). A cold cache is
filled before a run starts, on every core, by :mod:`sumo_acodwa.warmup`.

:func:`in_threads` spreads a kernel's independent parts over :func:`threads` threads (the
colony's ants, the DWA's candidates), each part the same computation as in one thread; while a
thread of the process is inside :func:`one_thread` (a replanning job computing), every kernel keeps
to one.

The bottom floor: this module imports nothing of the package but its errors, so geometry, the
planners, the SUMO side and the replanning worker all import it, and it imports none of them.
"""

from __future__ import annotations

import contextlib
import os
import sys
import threading
from collections.abc import Callable, Iterator
from concurrent.futures import ThreadPoolExecutor

import numba

from sumo_acodwa.errors import InputError

#: the module numba's BLAS probe imports (with all of ``scipy.linalg``)
_BLAS_PROBE = "scipy.linalg.cython_blas"


def _numpy_support_without_blas_probe() -> None:
    """Load numba's numpy implementations (which its first dispatch in a process would load) without
    their BLAS probe, which imports the whole of ``scipy.linalg`` (0.15-0.19 s and 13-16 MB of a
    run's start-up, measured on corridor_dense) to decide one thing: whether numba's
    ``np.convolve``/``np.correlate`` call BLAS or a plain loop. The kernels here use neither, nor
    any BLAS. Not done when ``scipy.linalg`` is already imported (the probe then costs nothing).
    numba's ``np.dot`` and ``np.linalg`` import scipy when a function using them compiles, so
    they work as before in this process; only ``np.convolve``/``np.correlate`` in numba code
    compiled here take the loop."""
    if "numba.np.arraymath" in sys.modules or _BLAS_PROBE in sys.modules:
        return
    sys.modules[_BLAS_PROBE] = None      # type: ignore[assignment]  # the import fails at once, parents unloaded
    try:
        import numba.np.arraymath  # noqa: F401
    except ImportError:                  # another numba: its first dispatch does what it does
        pass
    finally:
        if sys.modules.get(_BLAS_PROBE, False) is None:
            del sys.modules[_BLAS_PROBE]


_numpy_support_without_blas_probe()


def kernel(fn: Callable) -> Callable:
    """``numba.njit(cache=True, nogil=True)``, or without the cache when there is nowhere to keep it."""
    try:
        return numba.njit(cache=True, nogil=True)(fn)
    except RuntimeError:   # numba: "cannot cache function ...: no locator available"
        return numba.njit(nogil=True)(fn)


def inline_kernel(fn: Callable) -> Callable:
    """:func:`kernel` that numba also inlines into the kernels calling it (its IR in theirs): a helper
    called at every sample of a loop, which as a call would take and drop a reference to each array
    it is passed (numba's atomic reference counts)."""
    try:
        return numba.njit(cache=True, nogil=True, inline="always")(fn)
    except RuntimeError:   # numba: "cannot cache function ...: no locator available"
        return numba.njit(nogil=True, inline="always")(fn)


#: the environment variables that choose :func:`threads`, the first set wins
THREAD_VARIABLES = ("SUMO_ACODWA_THREADS", "SUMO_ACODWA_ACO_THREADS")


def threads() -> int:
    """Threads a blocking planner spreads its hot loop over: ``SUMO_ACODWA_THREADS`` if set (or
    its older name ``SUMO_ACODWA_ACO_THREADS``), else the cores this process may use, at most 4."""
    for name in THREAD_VARIABLES:
        env = os.environ.get(name, "").strip()
        if env:
            try:
                return max(1, int(env))
            except ValueError:
                raise InputError(f"{name}={env!r}: give a whole number of threads") from None
    try:
        cores = len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        cores = os.cpu_count() or 1
    return max(1, min(4, cores))


_one_thread = [0]              # the threads of this process inside one_thread() now
_one_thread_lock = threading.Lock()


@contextlib.contextmanager
def one_thread() -> Iterator[None]:
    """While any thread of this process is inside, every kernel keeps its parts to one thread
    (:func:`kernel_parts`). A replanning job holds it while it computes
    (:func:`~sumo_acodwa.planning.replan.working`): its work is counted as one thread walks it, and
    beside it the worker has the other core."""
    with _one_thread_lock:
        _one_thread[0] += 1
    try:
        yield
    finally:
        with _one_thread_lock:
            _one_thread[0] -= 1


def one_thread_held() -> bool:
    """Some thread of this process (this one included) is inside :func:`one_thread`."""
    return _one_thread[0] > 0


def kernel_parts(most: int, asked: int | None = None) -> int:
    """How many threads a kernel's independent parts go to: ``asked`` (default :func:`threads`), at
    most ``most``; one while a thread of this process is inside :func:`one_thread`."""
    if one_thread_held():
        return 1
    return max(1, min(threads() if asked is None else max(1, int(asked)), int(most)))


_pool: tuple[int, ThreadPoolExecutor] | None = None   # (workers, pool)
_pool_lock = threading.Lock()


def _helpers(n: int) -> ThreadPoolExecutor:
    """The process's pool of at least ``n`` helper threads, made on first use (and in a forked child:
    :func:`_forget_pool`)."""
    global _pool
    with _pool_lock:
        if _pool is None or _pool[0] < n:
            if _pool is not None:
                _pool[1].shutdown(wait=False)      # a larger one replaces it
            _pool = (n, ThreadPoolExecutor(n, thread_name_prefix="kernel"))
        return _pool[1]


def stop_helpers() -> None:
    """End the helper threads (they are made again when needed): a process about to fork children
    has only its own thread (the study's fork server)."""
    global _pool
    with _pool_lock:
        if _pool is not None:
            _pool[1].shutdown(wait=True)
        _pool = None


def _forget_pool() -> None:
    """In a forked child: the parent's pool (its threads stay in the parent) and its lock (which a
    parent's thread may have held) are not this process's."""
    global _pool, _pool_lock
    _pool, _pool_lock = None, threading.Lock()


if hasattr(os, "register_at_fork"):    # no fork, no child to mind (Windows)
    os.register_at_fork(after_in_child=_forget_pool)


def in_threads(fn: Callable[[int], object], parts: int) -> None:
    """``fn(j)`` for ``j`` in ``range(parts)`` at once: 0 in this thread, the others in helper
    threads (a kernel in ``fn`` runs without the GIL); returns when all have, raising the first error."""
    if parts <= 1:
        fn(0)
        return
    futures = [_helpers(parts - 1).submit(fn, j) for j in range(1, parts)]
    try:
        fn(0)
    finally:
        errors = [f.exception() for f in futures]
    for e in errors:
        if e is not None:
            raise e
