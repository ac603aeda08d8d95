"""A small progress bar on stderr (no dependency): redrawn in place on a terminal, a line per 10 % elsewhere."""

from __future__ import annotations

import sys
import time
from typing import TextIO


class Progress:
    """``Progress(total, "name")``; ``set(done)`` / ``update(delta)``; ``close()``. ``total`` in bytes
    (``unit="B"``) or as a fraction (``total=1.0``, for job progress)."""

    def __init__(
        self, total: float, label: str, *, unit: str = "B", stream: TextIO | None = None, enabled: bool = True
    ) -> None:
        self.total = float(total)
        self.label = label
        self.unit = unit
        self.stream = stream or sys.stderr
        self.enabled = enabled
        self.done = 0.0
        self.message = ""
        self._tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self._last_draw = 0.0
        self._last_decile = -1
        self._started = time.monotonic()

    def update(self, delta: float) -> None:
        self.set(self.done + delta)

    def set(self, done: float, message: str | None = None) -> None:
        self.done = min(float(done), self.total) if self.total > 0 else float(done)
        if message is not None:
            self.message = message
        self._draw()

    def _text(self) -> str:
        fraction = self.done / self.total if self.total > 0 else 1.0
        width = 24
        filled = round(fraction * width)
        bar = "#" * filled + "-" * (width - filled)
        if self.unit == "B":
            elapsed = max(time.monotonic() - self._started, 1e-9)
            amount = f"{self.done / 2**20:.1f}/{self.total / 2**20:.1f} MiB {self.done / 2**20 / elapsed:.1f} MiB/s"
        else:
            amount = self.message
        return f"{self.label} [{bar}] {fraction * 100:5.1f}% {amount}"

    def _draw(self, *, final: bool = False) -> None:
        if not self.enabled:
            return
        now = time.monotonic()
        fraction = self.done / self.total if self.total > 0 else 1.0
        if self._tty:
            if final or now - self._last_draw > 0.1:
                self.stream.write("\r\033[K" + self._text())
                self.stream.flush()
                self._last_draw = now
        else:
            decile = int(fraction * 10)
            if decile != self._last_decile or final:
                self.stream.write(self._text() + "\n")
                self.stream.flush()
                self._last_decile = decile

    def close(self) -> None:
        if self.enabled and self._tty:
            self._draw(final=True)
            self.stream.write("\n")
            self.stream.flush()
