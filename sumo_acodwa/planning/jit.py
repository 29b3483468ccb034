"""Compiled kernels: one decorator for the planners' numba hot loops.

``@kernel`` is ``numba.njit(cache=True, nogil=True)`` (a planner in a worker thread does
not hold up the control loop): the machine code is written next to
the source (or, for a read-only install, to numba's user-wide cache directory,
``NUMBA_CACHE_DIR`` if set), so the processes of a study load it instead of
each compiling it again. When no cache location is writable, the kernel is
compiled in memory, silently (each process then pays the compilation once).
"""

from __future__ import annotations

from typing import Callable

import numba


def kernel(fn: Callable) -> Callable:
    """``numba.njit(cache=True, nogil=True)``, or without the cache when there is nowhere to keep it."""
    try:
        return numba.njit(cache=True, nogil=True)(fn)
    except RuntimeError:   # numba: "cannot cache function ...: no locator available"
        return numba.njit(nogil=True)(fn)
