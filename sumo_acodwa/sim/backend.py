"""Starting and stopping SUMO: libsumo by default, traci (sumo-gui) on request.

One code path serves both: the connection object (the ``libsumo`` or ``traci``
module) is passed to everything downstream, with the backend's own exception
class (libsumo's TraCIException is not traci's).
"""

from __future__ import annotations

import contextlib
import io
import logging
import os
import re
import sys
import tempfile
import threading
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from sumo_acodwa.errors import InputError, SimulationError

log = logging.getLogger(__name__)

# options the co-simulation needs (issue 3 / SUMO_NOTES): only physical overlap counts
# as a SUMO collision, and the remote-controlled ego's hard braking is not a warning
SUMO_DEFAULTS = [
    "--no-step-log", "true",
    "--collision.action", "warn",
    "--collision.mingap-factor", "0",
    "--collision.check-junctions", "true",
    "--emergencydecel.warning-threshold", "1000",
]


class SumoStartError(InputError):
    """SUMO refused the scenario or an option (exit code 2)."""


def lane_collision_warning(ego_id: str | list[str] | set[str]) -> Callable[[str], bool]:
    """A predicate: is this stderr line SUMO's lane-based collision warning about ``ego_id`` (or any
    of a list of egos; a set is read as the line comes, so a fleet's egos are added as they depart)?

    SUMO checks collisions along lanes; for an ego placed by moveToXY it reports
    vehicles the ego passes beside as collisions (SUMO_NOTES, "Collisions"). The
    project's exact geometry is the truth; these warnings are noise by default.
    """
    pat = re.compile(r"^Warning: .*collision with (vehicle|person) '[^']*'")
    if isinstance(ego_id, set):
        live = ego_id
        return lambda line: bool(pat.match(line)) and any(n in live for n in re.findall(r"'([^']*)'", line))
    egos = [f"'{e}'" for e in ([ego_id] if isinstance(ego_id, str) else ego_id)]
    return lambda line: bool(pat.match(line)) and any(e in line for e in egos)


class StderrPump:
    """Copies SUMO's stderr lines from ``read_fd`` to ``dest_fd`` in a thread, dropping the lines
    ``drop`` matches (counted in ``dropped``). With ``hold``, lines are kept back (in ``held``)
    until :meth:`release`: a SUMO that fails to start is reported in one line, not its whole text."""

    def __init__(self, read_fd: int, dest_fd: int, drop: Callable[[str], bool] | None, hold: bool = False) -> None:
        self.read_fd, self.dest_fd, self.drop = read_fd, dest_fd, drop
        self.dropped = 0
        self.held: list[str] = []
        self._hold = hold
        self._lock = threading.Lock()
        self._thread = threading.Thread(target=self._pump, name="sumo-stderr", daemon=True)
        self._thread.start()

    def _emit(self, line: str) -> None:
        if self.drop is not None and self.drop(line):
            self.dropped += 1
            return
        with contextlib.suppress(OSError):
            os.write(self.dest_fd, line.encode("utf-8", "replace"))

    def _pump(self) -> None:
        with open(self.read_fd, encoding="utf-8", errors="replace", closefd=True) as fh:
            for line in fh:
                with self._lock:
                    if self._hold:
                        self.held.append(line)
                    else:
                        self._emit(line)

    def release(self) -> None:
        """Pass on what was held, and every later line."""
        with self._lock:
            self._hold = False
            for line in self.held:
                self._emit(line)
            self.held = []

    def join(self, timeout_s: float = 5.0) -> None:
        self._thread.join(timeout_s)


class _FilteredStderr:
    """This process's stderr (fd 2, where libsumo writes) through a :class:`StderrPump`."""

    def __init__(self, drop: Callable[[str], bool]) -> None:
        sys.stderr.flush()
        self.saved = os.dup(2)
        r, w = os.pipe()
        os.dup2(w, 2)
        os.close(w)
        self.pump = StderrPump(r, self.saved, drop)

    def restore(self) -> None:
        sys.stderr.flush()
        os.dup2(self.saved, 2)     # the pipe's last write end closes: the pump reads to its end
        self.pump.join()
        os.close(self.saved)


#: called with the connection after every :meth:`Backend.close` (sim/scene.py forgets its scenes' last commands
#: there: :func:`~sumo_acodwa.sim.scene.forget_commands`); registered by the modules that keep state per connection,
#: so that this module imports none of them
_ON_CLOSE: list[Callable[[Any], None]] = []


def on_close(hook: Callable[[Any], None]) -> Callable[[Any], None]:
    """Register ``hook(conn)`` to run after every :meth:`Backend.close`; returns it."""
    if hook not in _ON_CLOSE:
        _ON_CLOSE.append(hook)
    return hook


@dataclass
class Backend:
    """A running SUMO: ``conn`` is the libsumo or traci module, ``error`` its exception class."""

    conn: Any
    error: type[BaseException] | tuple[type[BaseException], ...]
    name: str
    _filter: Any = field(default=None, repr=False)   # _FilteredStderr (libsumo) or StderrPump (traci)
    _closed: bool = field(default=False, repr=False)

    @property
    def hidden_warnings(self) -> int:
        """SUMO lane-based collision warnings about the ego that were not shown."""
        f = self._filter
        return 0 if f is None else (f.pump.dropped if isinstance(f, _FilteredStderr) else f.dropped)

    def close(self) -> None:
        if self._closed:
            return
        self._closed = True
        try:
            self.conn.close()
        except Exception:  # noqa: BLE001 - closing a dead SUMO must not mask the real error
            log.debug("closing SUMO failed", exc_info=True)
        for hook in _ON_CLOSE:
            hook(self.conn)
        if isinstance(self._filter, _FilteredStderr):
            self._filter.restore()
        elif isinstance(self._filter, StderrPump):
            proc = getattr(self, "process", None)
            if proc is not None:
                try:
                    proc.wait(timeout=10)
                except Exception:  # noqa: BLE001
                    log.debug("SUMO did not exit", exc_info=True)
            self._filter.join()


def sumo_binary(gui: bool) -> str:
    """The sumo or sumo-gui binary of the installed eclipse-sumo."""
    import sumolib
    return sumolib.checkBinary("sumo-gui" if gui else "sumo")


def start(args: list[str], gui: bool = False, use_traci: bool = False,
          hide_collisions_of: str | list[str] | set[str] | None = None) -> Backend:
    """Start SUMO with ``args`` (without the binary).

    libsumo in this process by default; traci and a separate SUMO process when
    ``use_traci`` (or ``gui``: sumo-gui needs traci). With ``hide_collisions_of``
    (the ego's id), SUMO's lane-based collision warnings about that vehicle are
    not shown (counted in ``Backend.hidden_warnings``); every other line is.
    """
    drop = lane_collision_warning(hide_collisions_of) if hide_collisions_of or isinstance(hide_collisions_of, set) else None
    if gui:
        check_display()
    cmd = [sumo_binary(gui)] + args
    if gui or use_traci:
        return _start_traci(cmd, "sumo-gui" if gui else "sumo", drop)
    import libsumo
    messages = _capture_stderr(lambda: libsumo.start(cmd), libsumo.TraCIException, fold_network=drop is not None)
    if messages is not None:
        raise SumoStartError(f"SUMO could not load the scenario: {messages}")
    return Backend(libsumo, libsumo.TraCIException, "libsumo", _FilteredStderr(drop) if drop else None)


def check_display() -> None:
    """sumo-gui needs a display; without one it quits before TraCI can say why."""
    if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        raise SumoStartError("--gui needs a display, and DISPLAY is not set (sumo-gui cannot open a window); "
                             "run without --gui, or under xvfb-run")


def _start_traci(cmd: list[str], what: str, drop: Callable[[str], bool] | None = None) -> Backend:
    """SUMO as a child process on a free port; its error text, if it quits, in one line.

    SUMO's stderr goes through a :class:`StderrPump`: held back until TraCI is
    connected (so a failure is one line), then passed on with ``drop``'s lines removed.
    """
    import subprocess

    import traci
    from sumolib.miscutils import getFreeSocketPort
    port = getFreeSocketPort()
    try:
        proc = subprocess.Popen(cmd + ["--remote-port", str(port)], stdout=subprocess.DEVNULL,
                                stderr=subprocess.PIPE)
    except OSError as exc:
        raise SumoStartError(f"{what} could not start: {exc}") from None
    assert proc.stderr is not None   # stderr=PIPE
    pump = StderrPump(os.dup(proc.stderr.fileno()), 2, drop, hold=True)
    proc.stderr.close()
    try:
        with contextlib.redirect_stdout(io.StringIO()):   # traci prints " Retrying in 1 seconds"
            traci.init(port, numRetries=60, proc=proc)
    except (traci.TraCIException, traci.exceptions.FatalTraCIError) as exc:
        proc.wait(timeout=30)
        pump.join()
        text = "".join(pump.held)
        raise SumoStartError(f"{what} could not load the scenario: {_first_error(text) or _last_line(text) or exc}") \
            from None
    pump.release()
    backend = Backend(traci, (traci.TraCIException, traci.exceptions.FatalTraCIError), "traci", pump)
    backend.process = proc  # type: ignore[attr-defined]
    return backend


def _last_line(text: str) -> str:
    """The last non-empty line (sumo-gui's 'FXApp::openDisplay: unable to open display :0' has no 'Error:')."""
    lines = [x.strip() for x in text.splitlines() if x.strip()]
    return lines[-1] if lines else ""


#: SUMO's load-time warnings about the network's own traffic-light programs (OSM imports have them by
#: the dozen): facts of the source network, not of the run
NETWORK_TLS_WARNING = re.compile(r"^Warning: .*(tlLogic|traffic light)", re.I)


def fold_network_warnings(text: str) -> str:
    """``text`` with SUMO's warnings about the network's traffic-light programs folded into one line."""
    lines = text.splitlines(keepends=True)
    tls = [x for x in lines if NETWORK_TLS_WARNING.match(x)]
    if len(tls) < 2:
        return text
    kept = [x for x in lines if not NETWORK_TLS_WARNING.match(x)]
    first = tls[0].strip()[len("Warning: "):]
    return "".join(kept) + (f"note: SUMO warned {len(tls)} times about the network's own traffic-light programs "
                            f"(first: {first}): a property of the network file, not of this run; "
                            "--sumo-warnings shows them all\n")


def _capture_stderr(fn: Callable[[], object], exc_type: type[BaseException], fold_network: bool = False) -> str | None:
    """Run ``fn`` with the process's stderr captured; on ``exc_type`` return SUMO's error text. With
    ``fold_network``, its warnings about the network's traffic-light programs are one line."""
    fd = 2
    saved = os.dup(fd)
    with tempfile.TemporaryFile() as tmp:
        os.dup2(tmp.fileno(), fd)
        failed = None
        try:
            fn()
        except exc_type as exc:
            failed = str(exc)
        finally:
            os.dup2(saved, fd)
            os.close(saved)
        tmp.seek(0)
        text = tmp.read().decode("utf-8", "replace")
    if failed is None:
        if fold_network:
            text = fold_network_warnings(text)
        if text.strip():
            os.write(fd, text.encode())  # warnings: pass them on
        return None
    return _first_error(text) or failed


def _first_error(text: str) -> str:
    """SUMO's first 'Error:' message with its file/line details, on one line."""
    lines = text.splitlines()
    for i, line in enumerate(lines):
        if line.startswith("Error:"):
            detail = [line[len("Error:"):].strip()]
            for nxt in lines[i + 1:i + 3]:
                if nxt.startswith(" "):
                    detail.append(nxt.strip())
                else:
                    break
            return re.sub(r"\s+", " ", " ".join(detail)).strip()
    return ""


def step(backend: Backend) -> None:
    """One simulation step; SUMO failing or vanishing becomes a SimulationError."""
    try:
        backend.conn.simulationStep()
    except backend.error as exc:
        raise SimulationError(f"SUMO stopped during the run: {exc}") from None
