"""The package's compiled kernels: which of them numba's cache lacks, and compiling those before a
run starts, on every core.

numba compiles a kernel for the argument types of its first call and writes the machine code to
its cache (:mod:`sumo_acodwa.jit`); a later process loads it in a fraction of a second.
On a new install, after a change of the code, or on another kind of CPU, the cache holds nothing
that fits, and the first run compiles everything it calls: corridor_dense's run took 49-60 s
instead of 3.6 s (2-core machine), with control steps of 1.4-2.6 s wherever a kernel was first called.

:func:`ensure_compiled` compiles, before the run, every kernel for the argument types recorded in
:mod:`sumo_acodwa.kernel_signatures` (those the runs, tests and benchmarks call them with), into
numba's cache, which the run then loads: one share of whole modules per process
(:func:`shares`), on :func:`~sumo_acodwa.jit.threads` processes. ``run`` does it before
SUMO starts, ``batch`` before its local workers do, an ``EgoAgent`` when it is made. A call with types the record lacks still compiles on
that call, as before. ``python -m sumo_acodwa.warmup --record`` writes the record anew from the
cache (after running what should be in it); ``python -m sumo_acodwa.warmup`` compiles what is
missing and says how long it took.
"""

from __future__ import annotations

import argparse
import contextlib
import fcntl
import importlib
import inspect
import json
import logging
import os
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

log = logging.getLogger(__name__)

#: the modules that define kernels (numba dispatchers), in the package's import order
MODULES = (
    "sumo_acodwa.prediction",
    "sumo_acodwa.geometry",
    "sumo_acodwa.planning.raster",
    "sumo_acodwa.planning.lanes",
    "sumo_acodwa.planning.clearance_field",
    "sumo_acodwa.planning.paths",
    "sumo_acodwa.planning.astar",
    "sumo_acodwa.planning.aco",
    "sumo_acodwa.planning.analytic",
    "sumo_acodwa.planning.hybrid_kernels",
    "sumo_acodwa.planning.footprint_clearance",
    "sumo_acodwa.planning.dwa",
    "sumo_acodwa.planning.weights",
    "sumo_acodwa.sim.footprint",
)

#: the record's file (written by :func:`record`)
RECORD = Path(__file__).with_name("kernel_signatures.py")


def dispatchers() -> dict[str, Any]:
    """Every kernel of :data:`MODULES` by its qualified name, ``module.function``."""
    from numba.core.dispatcher import Dispatcher
    out: dict[str, Any] = {}
    for name in MODULES:
        mod = importlib.import_module(name)
        for attr, d in vars(mod).items():
            if isinstance(d, Dispatcher) and d.py_func.__module__ == name:
                out[f"{name}.{attr}"] = d
    return out


def _type_names() -> dict[str, Any]:
    """The names a recorded signature is written in (``repr`` of numba's types)."""
    from numba.core import types
    names: dict[str, Any] = {"Array": types.Array, "Tuple": types.Tuple, "UniTuple": types.UniTuple}
    for t in vars(types).values():
        if isinstance(t, types.Type) and not isinstance(t, types.Literal):
            names.setdefault(str(t), t)
    return names


def parse(sig: str, names: dict[str, Any] | None = None) -> tuple:
    """A recorded signature (the ``repr`` of a tuple of numba types) as that tuple."""
    value = eval(sig, {"__builtins__": {}}, names if names is not None else _type_names())  # noqa: S307 - our own record
    if not isinstance(value, tuple):
        raise ValueError(f"not a tuple of numba types: {sig!r}")
    return value


def _cache_of(d: Any) -> Any | None:
    """The dispatcher's numba file cache, or None (compiled in memory: nothing to keep)."""
    from numba.core.caching import Cache
    cache = getattr(d, "_cache", None)
    return cache if isinstance(cache, Cache) else None


def cached(d: Any) -> set[str] | None:
    """The argument types numba's cache holds machine code of ``d`` for, fit for this code on this
    CPU, as recorded (the ``repr`` of their tuple); None when ``d`` has no file cache. Reads numba's
    cache index (``Cache._cache_file``, ``Cache._index_key``: numba 0.68's layout); None too where
    another numba has another."""
    cache = _cache_of(d)
    if cache is None:
        return None
    try:
        want = cache._index_key((), d.targetctx.codegen())[1:]        # (CPU and its features, code hashes)
        return {repr(tuple(key[0])) for key in cache._cache_file._load_index() if tuple(key[1:]) == tuple(want)}
    except Exception as exc:  # noqa: BLE001 - another numba: nothing known, nothing compiled ahead
        log.debug("numba cache index not readable: %s", exc)
        return None


def missing() -> dict[str, list[str]]:
    """The recorded signatures (:data:`RECORD`) numba's cache lacks, by kernel; kernels without a
    file cache are left out (compiling them ahead would not outlive the process)."""
    from sumo_acodwa.kernel_signatures import SIGNATURES
    out: dict[str, list[str]] = {}
    for qual, d in dispatchers().items():
        have = cached(d)
        if have is None:
            continue
        lack = [s for s in SIGNATURES.get(qual, ()) if s not in have]
        if lack:
            out[qual] = lack
    return out


def compile_kernels(todo: dict[str, list[str]], errors: list[str] | None = None,
                    done: Callable[[str], None] | None = None) -> dict[str, float]:
    """Compile each kernel for each of its signatures in this process (numba writes the cache); the
    seconds each kernel took. A signature that does not compile (a record older than the code) is
    skipped, with a line in ``errors`` if given, else raised. ``done`` is called with each kernel's
    name when it is compiled."""
    ds, names = dispatchers(), _type_names()
    took: dict[str, float] = {}
    for qual, sigs in todo.items():
        t0 = time.perf_counter()
        for s in sigs:
            try:
                ds[qual].compile(parse(s, names))
            except Exception as exc:
                if errors is None:
                    raise
                errors.append(f"{qual}: {type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''}")
        took[qual] = time.perf_counter() - t0
        if done is not None:
            done(qual)
    return took


#: the compile time assumed for a kernel the record has no time of [s]
DEFAULT_COMPILE_S = 0.5


def shares(todo: dict[str, list[str]], parts: int, cost: dict[str, float] | None = None) -> list[dict[str, list[str]]]:
    """``todo`` in at most ``parts`` shares of whole modules, of about equal compile time: the
    modules by the recorded times of their kernels (``cost``, seconds; :data:`DEFAULT_COMPILE_S`
    where it has none), longest first, each to the share with the least so far. A kernel compiles
    the kernels it calls along with it unless they are in the cache already, and those are mostly
    of its own module; one process per module also never writes one kernel's cache index from two
    processes at once. Each share keeps ``todo``'s order (the callees' modules first)."""
    cost = cost or {}
    groups: dict[str, float] = {}
    for qual in todo:
        mod = qual.rsplit(".", 1)[0]
        groups[mod] = groups.get(mod, 0.0) + cost.get(qual, DEFAULT_COMPILE_S)
    owner: dict[str, int] = {}
    load = [0.0] * max(1, parts)
    for mod in sorted(groups, key=lambda m: (-groups[m], m)):
        owner[mod] = k = load.index(min(load))
        load[k] += groups[mod]
    out: list[dict[str, list[str]]] = [{} for _ in load]
    for qual, sigs in todo.items():
        out[owner[qual.rsplit(".", 1)[0]]][qual] = sigs
    return [s for s in out if s]


_ensured = [False]      # this process (or the one it was forked from) has checked the cache already


def ensure_compiled(processes: int | None = None, say: Callable[[str], None] | None = None) -> float:
    """Compile the recorded kernels numba's cache lacks, one share per process (default
    :func:`~sumo_acodwa.jit.threads`), and wait for them; the seconds it took (0.0 when
    nothing was missing, and on every call after the first in a process: the cache only grows).
    ``say`` gets one line before and one after. Never raises: what could not be compiled ahead
    compiles when the run calls it."""
    if _ensured[0]:
        return 0.0
    _ensured[0] = True
    try:
        if not missing():
            return 0.0
        with _machine_lock():                # two runs started together: the second waits, then loads
            todo = missing()
            return _compile(todo, processes, say) if todo else 0.0
    except Exception as exc:  # noqa: BLE001 - an unreadable record or cache: the kernels compile when called
        log.debug("kernels not compiled ahead: %s", exc)
        return 0.0


@contextlib.contextmanager
def _machine_lock() -> Iterator[None]:
    """One compiling process tree on this machine at a time (a lock file in the temporary folder;
    none where it cannot be opened)."""
    try:
        f = open(Path(tempfile.gettempdir()) / "sumo_acodwa-kernels.lock", "a")  # noqa: SIM115 - the with below closes it; open's OSError alone means no lock
    except OSError:
        yield
        return
    with f:
        fcntl.flock(f, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(f, fcntl.LOCK_UN)


def _compile(todo: dict[str, list[str]], processes: int | None, say: Callable[[str], None] | None) -> float:
    from sumo_acodwa.jit import threads
    from sumo_acodwa.kernel_signatures import COMPILE_S
    parts = shares(todo, processes if processes is not None else threads(), COMPILE_S)
    n_sigs = sum(len(v) for v in todo.values())
    if say is not None:
        say(f"note: compiling {len(todo)} of the planner's kernels for this machine ({n_sigs} signatures "
            f"numba's cache lacks: a new install, changed code or another CPU), on {len(parts)} "
            f"process{'es' if len(parts) > 1 else ''}; once, later runs load them")
    t0 = time.perf_counter()
    procs = [subprocess.Popen([sys.executable, "-m", "sumo_acodwa.warmup", "--only", ",".join(p)],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True) for p in parts]
    progress = _Progress(len(todo), t0, say)
    readers = [threading.Thread(target=progress.read, args=(p.stdout,), daemon=True) for p in procs]
    for r in readers:
        r.start()
    errors = [(p.stderr.read() if p.stderr is not None else "").strip() for p in procs]
    for p, r in zip(procs, readers):
        p.wait()
        r.join()
    dt = time.perf_counter() - t0
    failed = [e.splitlines()[-1] for p, e in zip(procs, errors) if p.returncode != 0 and e]
    if say is not None:
        say(f"note: compiled in {dt:.0f} s" + (f"; not all ({failed[0]}): the rest compiles when called"
                                               if failed else ""))
    return dt


#: the compile says how far it is each time another this share of the kernels is done
PROGRESS_STEP = 0.25
#: how a compiling process names a kernel it has compiled, one a line on its stdout
DONE_MARK = "compiled: "


class _Progress:
    """Counts the kernels the compiling processes report (one name a line on their stdout) and says
    ``note: compiled k of N kernels (t s)`` each time another :data:`PROGRESS_STEP` of them is done."""

    def __init__(self, total: int, t0: float, say: Callable[[str], None] | None) -> None:
        self.total, self.t0, self.say = total, t0, say
        self.count = 0
        self._next = PROGRESS_STEP
        self._lock = threading.Lock()

    def read(self, stream: Any) -> None:
        for line in stream:
            if not line.startswith(DONE_MARK):   # numba's own lines (NUMBA_DEBUG_CACHE=1 ...)
                continue
            with self._lock:
                self.count += 1
                if self.say is not None and self.count < self.total and self.count >= self._next * self.total:
                    while self._next * self.total <= self.count:
                        self._next += PROGRESS_STEP
                    self.say(f"note: compiled {self.count} of {self.total} kernels "
                             f"({time.perf_counter() - self.t0:.0f} s)")


def record(path: Path = RECORD) -> int:
    """Write :data:`RECORD` from numba's cache and the record so far: every signature either holds
    for each kernel (the cache's on any CPU), but those with literal types (compiled inside a
    calling kernel, never called from Python) and those whose number of arguments the kernel no
    longer takes; then each kernel's compile time, measured on an empty cache in a helper process
    (for :func:`shares`). How many signatures."""
    from numba.core import types
    try:
        from sumo_acodwa.kernel_signatures import COMPILE_S, SIGNATURES
    except ImportError:
        COMPILE_S, SIGNATURES = {}, {}
    names = _type_names()
    sigs: dict[str, list[str]] = {}
    for qual, d in dispatchers().items():
        cache = _cache_of(d)
        index = cache._cache_file._load_index() if cache is not None else {}
        n_args = len(inspect.signature(d.py_func).parameters)
        sigs[qual] = sorted({repr(tuple(key[0])) for key in index
                             if not any(isinstance(t, types.Literal) for t in key[0])}
                            | {s for s in SIGNATURES.get(qual, ()) if len(parse(s, names)) == n_args})
    _write_record(path, sigs, COMPILE_S)
    with tempfile.TemporaryDirectory() as cache_dir:
        out = subprocess.run([sys.executable, "-m", "sumo_acodwa.warmup", "--time-all"], capture_output=True,
                             text=True, check=True, env=dict(os.environ, NUMBA_CACHE_DIR=cache_dir))
    _write_record(path, sigs, json.loads(out.stdout.strip().splitlines()[-1]))
    return sum(len(v) for v in sigs.values())


def _write_record(path: Path, sigs: dict[str, list[str]], seconds: dict[str, float]) -> None:
    lines = ['"""The argument types each compiled kernel is called with, and how long it takes to compile',
             "(2-core machine), for compiling them ahead of a run (:mod:`sumo_acodwa.warmup`). Written by",
             "``python -m sumo_acodwa.warmup --record`` from numba's cache after the tests, the shipped",
             'scenarios and the benchmarks ran; do not edit by hand."""',
             "", "SIGNATURES: dict[str, tuple[str, ...]] = {"]
    for qual, ss in sigs.items():
        lines.append(f"    {qual!r}: (")
        lines += [f"        {s!r}," for s in ss]
        lines.append("    ),")
    lines += ["}", "", "#: seconds to compile each kernel's signatures (an empty cache, the kernels in the order above)",
              "COMPILE_S: dict[str, float] = {"]
    lines += [f"    {q!r}: {round(float(s), 2)}," for q, s in seconds.items() if q in sigs]
    lines.append("}")
    path.write_text("\n".join(lines) + "\n")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m sumo_acodwa.warmup", description=__doc__.split("\n\n")[0])
    ap.add_argument("--record", action="store_true", help=f"write {RECORD.name} from numba's cache")
    ap.add_argument("--only", help="compile these kernels' missing signatures in this process (comma-separated)")
    ap.add_argument("--quiet", action="store_true", help="print nothing when nothing is missing")
    ap.add_argument("--time-all", action="store_true", help="compile every recorded kernel here, one after another, "
                    "and print the seconds each took as JSON (on an empty cache: NUMBA_CACHE_DIR)")
    a = ap.parse_args(argv)
    if a.time_all:
        from sumo_acodwa.kernel_signatures import SIGNATURES
        print(json.dumps(compile_kernels({q: list(s) for q, s in SIGNATURES.items() if s})))
        return 0
    if a.record:
        print(f"{record()} signatures written to {RECORD}")
        return 0
    if a.only is not None:
        todo = missing()
        errors: list[str] = []
        compile_kernels({q: todo[q] for q in a.only.split(",") if q in todo}, errors,
                        done=lambda q: print(f"{DONE_MARK}{q}", flush=True))   # the parent counts them (_Progress)
        for e in errors:
            print(e, file=sys.stderr)
        return 1 if errors else 0
    dt = ensure_compiled(say=lambda line: print(line, flush=True))
    if not dt and not a.quiet:
        print("every recorded kernel is in numba's cache")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
