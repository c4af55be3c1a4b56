"""What C and C++ code prints during a call, kept off the terminal and handed back as text.

Pinocchio's URDF reader (urdfdom, through console_bridge) writes its diagnostics
straight to file descriptor 2, not through Python's ``sys.stderr``; replacing
``sys.stderr`` (as pytest does) does not catch them. :func:`captured_native_output`
redirects the descriptors themselves (``os.dup2``) into a temporary file for the
duration of a ``with`` block and restores them on the way out, whatever ends the
block (an exception, KeyboardInterrupt included)::

    with captured_native_output() as out:
        model = pin.buildModelFromXML(text)
    if out.text:
        reason = native_error_summary(out.text)

The redirect is process-wide: it is not thread-safe, and whatever any thread of
the process writes to descriptors 1 and 2 during the block is captured too (and
kept off the terminal). Blocks nest. Standard library only.
"""

from __future__ import annotations

import contextlib
import ctypes
import os
import re
import sys
import tempfile
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field

__all__ = ["DEFAULT_LIMIT", "NativeOutput", "captured_native_output", "native_error_summary"]

DEFAULT_LIMIT = 64 * 1024
"""Bytes of captured output kept: the last 64 KiB (the start of a longer output is dropped)."""

_ANSI = re.compile(r"\x1b\[[0-9;?]*[ -/]*[@-~]")


@dataclass
class NativeOutput:
    """The output captured by :func:`captured_native_output` (filled when the block ends).

    Attributes:
        data: the captured bytes (the last ``limit`` of them).
        total: how many bytes were written in all [bytes].
        limit: the most bytes kept.
        fds: the file descriptors that were redirected.

    """

    data: bytes = b""
    total: int = 0
    limit: int = DEFAULT_LIMIT
    fds: tuple[int, ...] = field(default=(1, 2))

    @property
    def text(self) -> str:
        """The captured bytes decoded as UTF-8 (undecodable bytes replaced by U+FFFD)."""
        return self.data.decode("utf-8", errors="replace")

    @property
    def truncated(self) -> bool:
        """Whether more was written than kept (the text then lacks its start)."""
        return self.total > len(self.data)

    def lines(self) -> list[str]:
        """The text's non-empty lines, ANSI colour codes and trailing blanks removed."""
        return [line.rstrip() for line in _ANSI.sub("", self.text).splitlines() if line.strip()]


def _flush_python_streams() -> None:
    for stream in (sys.stdout, sys.stderr, sys.__stdout__, sys.__stderr__):
        with contextlib.suppress(Exception):  # a closed, detached or odd replacement stream
            if stream is not None:
                stream.flush()


def _flush_c_streams() -> None:
    """``fflush(NULL)``: push out what C's stdio (and C++ iostreams synced with it) still buffers."""
    with contextlib.suppress(Exception):  # no C library reachable this way (e.g. Windows)
        ctypes.CDLL(None).fflush(None)


@contextlib.contextmanager
def captured_native_output(limit: int = DEFAULT_LIMIT, fds: Sequence[int] = (1, 2)) -> Iterator[NativeOutput]:
    """Capture everything written to the file descriptors ``fds`` (stdout and stderr) inside the block.

    Python's and C's buffered streams are flushed before the redirect (so earlier
    output goes where it was going) and before the restore (so output of the block
    stays in the capture). The sink is a temporary file, never a pipe: a pipe fills
    up and blocks the writer. The descriptors are restored on any exit from the
    block; a descriptor that was closed before is closed again.

    Args:
        limit: the most bytes kept (the last ones) [bytes], > 0.
        fds: the descriptors to redirect.

    Yields:
        a :class:`NativeOutput`, filled when the block ends.

    Not thread-safe: the redirect is process-wide (see the module docstring).

    """
    if limit <= 0:
        raise ValueError(f"limit must be a positive number of bytes, got {limit!r}")
    out = NativeOutput(limit=limit, fds=tuple(fds))
    _flush_python_streams()
    _flush_c_streams()
    with tempfile.TemporaryFile() as sink:
        saved: dict[int, int | None] = {}
        try:
            for fd in out.fds:
                try:
                    saved[fd] = os.dup(fd)
                except OSError:  # not open: it is closed again on the way out
                    saved[fd] = None
                os.dup2(sink.fileno(), fd)
            yield out
        finally:
            _flush_python_streams()
            _flush_c_streams()
            for fd, copy in saved.items():
                if copy is None:
                    with contextlib.suppress(OSError):
                        os.close(fd)
                else:
                    os.dup2(copy, fd)
                    os.close(copy)
            out.total = os.fstat(sink.fileno()).st_size
            sink.seek(max(0, out.total - limit))
            out.data = sink.read(limit)


def native_error_summary(text: str, limit: int = 200) -> str:
    """One short line saying why, from captured C/C++ diagnostics (e.g. urdfdom's).

    The lines that mention an error (``Error:``/``error``, any case) are kept, with
    their ``Error:`` prefix and ANSI colour codes removed and repeats dropped, and
    joined with "; "; when no line mentions one, the last non-empty line is used.
    The result has its whitespace collapsed and is cut to ``limit`` characters
    (ending in "..."); it is empty when ``text`` is.
    """
    lines = [" ".join(line.split()) for line in _ANSI.sub("", text).splitlines()]
    lines = [line for line in lines if line]
    if not lines:
        return ""
    chosen = [re.sub(r"^\W*error\s*:\s*", "", line, flags=re.IGNORECASE) or line for line in lines if "error" in line.lower()]
    unique = list(dict.fromkeys(chosen)) or [lines[-1]]
    summary = "; ".join(unique)
    return summary if len(summary) <= limit else summary[: max(0, limit - 3)] + "..."
