"""Starting and stopping SUMO: libsumo by default, traci (sumo-gui) on request.

One code path serves both: the connection object (the ``libsumo`` or ``traci``
module) is passed to everything downstream, with the backend's own exception
class (libsumo's TraCIException is not traci's).
"""

from __future__ import annotations

import logging
import os
import re
import tempfile
from dataclasses import dataclass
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


@dataclass
class Backend:
    """A running SUMO: ``conn`` is the libsumo or traci module, ``error`` its exception class."""

    conn: Any
    error: type[BaseException]
    name: str

    def close(self) -> None:
        try:
            self.conn.close()
        except Exception:  # noqa: BLE001 - closing a dead SUMO must not mask the real error
            log.debug("closing SUMO failed", exc_info=True)


def sumo_binary(gui: bool) -> str:
    """The sumo or sumo-gui binary of the installed eclipse-sumo."""
    import sumolib
    return sumolib.checkBinary("sumo-gui" if gui else "sumo")


def start(args: list[str], gui: bool = False, use_traci: bool = False) -> Backend:
    """Start SUMO with ``args`` (without the binary).

    libsumo in this process by default; traci and a separate SUMO process when
    ``use_traci`` (or ``gui``: sumo-gui needs traci).
    """
    cmd = [sumo_binary(gui)] + args
    if gui or use_traci:
        return _start_traci(cmd, "sumo-gui" if gui else "sumo")
    import libsumo
    messages = _capture_stderr(lambda: libsumo.start(cmd), libsumo.TraCIException)
    if messages is not None:
        raise SumoStartError(f"SUMO could not load the scenario: {messages}")
    return Backend(libsumo, libsumo.TraCIException, "libsumo")


def _start_traci(cmd: list[str], what: str) -> Backend:
    """SUMO as a child process on a free port; its error text, if it quits, in one line."""
    import subprocess

    import traci
    from sumolib.miscutils import getFreeSocketPort
    port = getFreeSocketPort()
    err = tempfile.TemporaryFile()
    try:
        proc = subprocess.Popen(cmd + ["--remote-port", str(port)], stdout=subprocess.DEVNULL, stderr=err)
    except OSError as exc:
        raise SumoStartError(f"{what} could not start: {exc}") from None
    try:
        traci.init(port, numRetries=60, proc=proc)
    except (traci.TraCIException, traci.exceptions.FatalTraCIError) as exc:
        proc.wait(timeout=30)
        err.seek(0)
        text = err.read().decode("utf-8", "replace")
        raise SumoStartError(f"SUMO could not load the scenario: {_first_error(text) or exc}") from None
    backend = Backend(traci, (traci.TraCIException, traci.exceptions.FatalTraCIError), "traci")
    backend.process = proc  # type: ignore[attr-defined]
    return backend


def _capture_stderr(fn, exc_type) -> str | None:
    """Run ``fn`` with the process's stderr captured; on ``exc_type`` return SUMO's error text."""
    fd = 2
    saved = os.dup(fd)
    with tempfile.TemporaryFile() as tmp:
        os.dup2(tmp.fileno(), fd)
        failed = None
        try:
            fn()
        except exc_type as exc:  # type: ignore[misc]
            failed = str(exc)
        finally:
            os.dup2(saved, fd)
            os.close(saved)
        tmp.seek(0)
        text = tmp.read().decode("utf-8", "replace")
    if failed is None:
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
    except backend.error as exc:  # type: ignore[misc]
        raise SimulationError(f"SUMO stopped during the run: {exc}") from None
