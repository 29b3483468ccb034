"""Compiled kernels: one decorator for the planners' numba hot loops.

``@kernel`` is ``numba.njit(cache=True)``: the machine code is written next to
the source (or, for a read-only install, to numba's user-wide cache directory,
``NUMBA_CACHE_DIR`` if set), so the processes of a study load it instead of
each compiling it again. When no cache location is writable, the kernel is
compiled in memory, silently (each process then pays the compilation once).
"""

from __future__ import annotations

from typing import Callable

import numba


def kernel(fn: Callable) -> Callable:
    """``numba.njit(cache=True)``, or ``numba.njit`` when there is nowhere to cache."""
    try:
        return numba.njit(cache=True)(fn)
    except RuntimeError:   # numba: "cannot cache function ...: no locator available"
        return numba.njit(fn)
