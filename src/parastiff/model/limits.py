"""The limits a model file must keep, checked where it enters, before any parser or Pinocchio sees it.

A file over a limit is refused with a one-line :class:`~parastiff.errors.ModelFormatError`
naming the limit, so that a damaged or hostile file fails fast instead of
exhausting memory, the stack or the time of the parsers behind (urdfdom takes
quadratic time in the attributes of an element; ``tomllib`` recurses once per
nesting level). docs/reliability.md lists them.
"""

from __future__ import annotations

import errno
import os
import re
import stat
from pathlib import Path

from ..errors import ModelFormatError
from ..validation import quoted

MAX_FILE_BYTES = 64 * 1024**2
"""Largest model file or sidecar read [bytes] (64 MiB)."""

MAX_ATTRIBUTES = 1000
"""Most attributes on one XML element."""

MAX_ATTRIBUTE_CHARS = 1024**2
"""Longest XML attribute value [characters] (1 Mi)."""

MAX_XML_DEPTH = 100
"""Deepest element nesting of a URDF (``<robot>`` is level 1; a URDF needs about 6)."""

MAX_TOML_DEPTH = 32
"""Deepest nesting of arrays and inline tables in a TOML sidecar (a sidecar needs 2)."""

MAX_LENGTH = 1e6
"""Largest coordinate, length or joint value a model file may give, in its own unit (m or mm)."""

MODULUS_RANGE = (1.0, 1e15)
"""Accepted Young's and shear moduli [Pa]."""

STRENGTH_RANGE = (1.0, 1e12)
"""Accepted yield strengths [Pa]."""

DIAMETER_RANGE = (1e-9, 1e6)
"""Accepted rod diameters [m]."""

AREA_RANGE = (1e-18, 1e12)
"""Accepted rod section areas [m^2]."""

SECOND_MOMENT_RANGE = (1e-36, 1e24)
"""Accepted second moments of area and torsion constants [m^4]."""

SEGMENT_LENGTH_RANGE = (1e-9, 1e6)
"""Accepted fixed lengths of a leg segment [m]."""

STIFFNESS_RANGE = (1e-3, 1e18)
"""Accepted axial and shear stiffnesses of springs, joints and whole legs [N/m]."""

ROTATIONAL_STIFFNESS_RANGE = (1e-9, 1e15)
"""Accepted bending and torsion stiffnesses of joints [N m/rad]."""


def require_regular_file(path: Path, what: str) -> None:
    """Refuse, before anything opens it, a ``path`` that exists and is not a regular file.

    Opening a FIFO blocks until a writer comes, and a device may never end; a missing file is
    left to the reader, which names it.

    Raises:
        ModelFormatError: ``path`` is a FIFO, a device, a socket or a folder.

    """
    try:
        info = os.stat(path)
    except OSError:
        return
    if not stat.S_ISREG(info.st_mode):
        kinds = (
            (stat.S_ISFIFO, "a FIFO"),
            (stat.S_ISDIR, "a folder"),
            (stat.S_ISCHR, "a character device"),
            (stat.S_ISBLK, "a block device"),
            (stat.S_ISSOCK, "a socket"),
        )
        kind = next((name for test, name in kinds if test(info.st_mode)), "not a file")
        raise ModelFormatError(f"{shown_path(path)}: cannot read {what}: it is {kind}, not a regular file")


def read_model_text(path: Path, what: str) -> str:
    """The text of a model file or sidecar, checked: readable, at most :data:`MAX_FILE_BYTES`, UTF-8.

    ``what`` names the file in messages ("model file", "sidecar").

    Raises:
        ModelFormatError: the file cannot be read (its name is too long, it is
            missing, a folder...), is too large, or is not UTF-8 (the message gives
            the offset of the first bad byte).

    """
    source = shown_path(path)
    require_regular_file(path, what)
    try:
        with open(path, "rb") as stream:
            data = stream.read(MAX_FILE_BYTES + 1)
    except OSError as exc:
        reason = "file name too long" if exc.errno == errno.ENAMETOOLONG else (exc.strerror or type(exc).__name__)
        raise ModelFormatError(f"{source}: cannot read {what}: {reason}") from None
    if len(data) > MAX_FILE_BYTES:
        raise ModelFormatError(f"{source}: {what} larger than {MAX_FILE_BYTES // 1024**2} MiB (the limit of a model file)")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ModelFormatError(
            f"{source}: {what} is not UTF-8 text (byte {exc.start}: {quoted(exc.object[exc.start : exc.start + 4])})"
        ) from None


def shown_path(path: str | Path, limit: int = 120) -> str:
    """A file name for a message: as given, or its head and tail when longer than ``limit`` characters."""
    text = str(path)
    if len(text) <= limit:
        return text
    return f"{text[: limit // 2]}...{text[-limit // 2 :]} ({len(text)} characters)"


_TOML_TOKEN = re.compile(r'"""|\'\'\'|\\[^\n]|["\'#\[\]{}\n=]')


def check_toml_depth(text: str, source: str) -> None:
    """Refuse TOML whose arrays and inline tables nest deeper than :data:`MAX_TOML_DEPTH` (before ``tomllib`` recurses).

    Table headers (``[a]``, ``[[a]]``) do not nest and are not counted; brackets in
    strings and comments are skipped.
    """
    depth = 0
    string: str | None = None  # the open string's delimiter
    comment = False
    value = False  # after '=' on this line (or inside a value): brackets open arrays
    for match in _TOML_TOKEN.finditer(text):
        token = match.group()
        if comment:
            if token == "\n":
                comment = False
                value = depth > 0
            continue
        if string is not None:
            if token == string or (token == "\n" and len(string) == 1) or (string == "'" and token == "\\'"):
                string = None  # closed (a backslash escapes nothing in a literal string)
            continue
        if token in ('"', "'", '"""', "'''"):
            string = token
        elif token == "#":
            comment = True
        elif token == "\n":
            value = depth > 0
        elif token == "=":
            value = True
        elif token in "[{" and value:
            depth += 1
            if depth > MAX_TOML_DEPTH:
                line = text.count("\n", 0, match.start()) + 1
                raise ModelFormatError(
                    f"{source}: line {line}: arrays and inline tables nested deeper than {MAX_TOML_DEPTH} levels (the limit of a sidecar)"
                )
        elif token in "]}" and value:
            depth = max(depth - 1, 0)


__all__ = [
    "AREA_RANGE",
    "DIAMETER_RANGE",
    "MAX_ATTRIBUTES",
    "MAX_ATTRIBUTE_CHARS",
    "MAX_FILE_BYTES",
    "MAX_LENGTH",
    "MAX_TOML_DEPTH",
    "MAX_XML_DEPTH",
    "MODULUS_RANGE",
    "ROTATIONAL_STIFFNESS_RANGE",
    "SECOND_MOMENT_RANGE",
    "SEGMENT_LENGTH_RANGE",
    "STIFFNESS_RANGE",
    "check_toml_depth",
    "read_model_text",
    "shown_path",
]
