"""Progress of a batch: a one-line bar on a terminal, plain lines otherwise.

This is user interface, so it writes to the stream it is given (the CLI's
stderr) rather than through logging.
"""

from __future__ import annotations

import time
from typing import Any, TextIO


def _hms(seconds: float) -> str:
    s = int(round(max(seconds, 0.0)))
    return f"{s // 3600}:{s % 3600 // 60:02d}:{s % 60:02d}"


class Progress:
    """Counts finished runs; draws ``[#####-----] 5/12 ok 4 failed 1 timeout 0 ETA 0:01:10``."""

    def __init__(self, total: int, stream: TextIO | None, width: int = 28) -> None:
        self.total = total
        self.stream = stream
        self.tty = bool(stream is not None and getattr(stream, "isatty", lambda: False)())
        self.width = width
        self.counts = {"ok": 0, "failed": 0, "timeout": 0}
        self.t0 = time.monotonic()

    @property
    def done(self) -> int:
        return sum(self.counts.values())

    def eta_s(self) -> float | None:
        if not self.done:
            return None
        rate = self.done / max(time.monotonic() - self.t0, 1e-9)
        return (self.total - self.done) / rate

    def _status(self) -> str:
        eta = self.eta_s()
        c = self.counts
        return (f"{self.done}/{self.total} done, {c['failed']} failed, {c['timeout']} timeout, "
                f"elapsed {_hms(time.monotonic() - self.t0)}, ETA {_hms(eta) if eta is not None else '?'}")

    def start(self, skipped: int) -> None:
        if self.stream is None:
            return
        if skipped:
            self._line(f"{skipped} runs already finished (skipped)")
        if self.total == 0:
            self._line("nothing to run")
        elif self.tty:
            self._draw()
        else:
            self._line(f"{self.total} runs to do")

    def update(self, label: str, result: dict[str, Any]) -> None:
        status = result.get("status", "failed")
        self.counts[status] = self.counts.get(status, 0) + 1
        if self.stream is None:
            return
        if self.tty:
            if status != "ok":
                self._line(f"{status}: {label}: {result.get('error', '')}", clear=True)
            self._draw()
        else:
            s = result.get("summary") or {}
            what = s.get("end_reason", "") if status == "ok" else f"{status}: {result.get('error', '')}"
            self._line(f"[{self.done}/{self.total}] {label}: {what} ({float(result.get('run_wall_s') or 0):.1f} s); "
                       + self._status())

    def finish(self) -> None:
        if self.stream is not None and self.tty:
            self.stream.write("\n")
            self.stream.flush()

    def _draw(self) -> None:
        n = int(self.width * self.done / self.total) if self.total else self.width
        bar = "#" * n + "-" * (self.width - n)
        self.stream.write(f"\r[{bar}] {self._status()}\x1b[K")  # type: ignore[union-attr]
        self.stream.flush()  # type: ignore[union-attr]

    def _line(self, text: str, clear: bool = False) -> None:
        prefix = "\r\x1b[K" if (clear and self.tty) else ""
        self.stream.write(prefix + text + "\n")  # type: ignore[union-attr]
        self.stream.flush()  # type: ignore[union-attr]
