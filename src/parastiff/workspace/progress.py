"""A text progress bar for long sweeps (on stderr, rewritten in place)."""

from __future__ import annotations

import sys
import time
from typing import TextIO


class ProgressBar:
    """Callable as ``bar(done, total)``; draws ``[#####.....]  45%  1.8e+07/4.0e+07 poses  3.1 s``.

    Args:
        label: text before the bar.
        stream: where to draw (default stderr).
        width: characters of the bar.
        unit: what is counted ("poses", "candidates").

    """

    def __init__(self, label: str = "", stream: TextIO | None = None, width: int = 30, unit: str = "poses") -> None:
        self.label = label
        self.unit = unit
        self.stream = stream if stream is not None else sys.stderr
        self.width = width
        self.started = time.perf_counter()
        self._finished = False

    def __call__(self, done: int, total: int) -> None:
        """Redraw for ``done`` of ``total``; ends the line when done == total."""
        if self._finished:
            return
        fraction = done / total if total else 1.0
        filled = int(round(fraction * self.width))
        elapsed = time.perf_counter() - self.started
        bar = "#" * filled + "." * (self.width - filled)
        self.stream.write(f"\r{self.label}[{bar}] {100 * fraction:3.0f}%  {done:.3g}/{total:.3g} {self.unit}  {elapsed:.1f} s")
        if done >= total:
            self.stream.write("\n")
            self._finished = True
        self.stream.flush()
