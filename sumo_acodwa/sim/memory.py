"""Giving the C heap's freed pages back to the system between agents' setups.

An agent's first route allocates and frees large temporaries (the colony's move costs, the Hybrid A*
search's arrays). glibc serves later arrays below its dynamic mmap threshold from the heap, between
the freed blocks, and keeps the freed pages resident: at 100 egos of ``benchmarks/fleet.py`` about a
sixth of the peak resident memory was freed heap. ``malloc_trim(0)`` returns every whole free page
of every arena to the system (``madvise``; the blocks stay usable), which costs about a millisecond;
elsewhere than glibc there is nothing to call and :func:`release_freed` does nothing.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import sys
from collections.abc import Callable

_trim: Callable[[int], int] | None = None
_looked = False


def _malloc_trim() -> Callable[[int], int] | None:
    global _trim, _looked
    if not _looked:
        _looked = True
        if sys.platform.startswith("linux"):
            try:
                libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
                fn = libc.malloc_trim
            except (OSError, AttributeError):      # not glibc (musl has no malloc_trim)
                fn = None
            if fn is not None:
                fn.argtypes, fn.restype = [ctypes.c_size_t], ctypes.c_int
                _trim = fn
    return _trim


def release_freed() -> bool:
    """Return the C heap's free pages to the system (glibc's ``malloc_trim(0)``); whether it could."""
    fn = _malloc_trim()
    if fn is None:
        return False
    fn(0)
    return True
