"""The ``parastiff`` command: a thin shell over the public API.

Every error parastiff raises on purpose, and running out of memory, is printed
as one line on stderr and the command exits with status 2; no traceback. Every warning parastiff emits
(:class:`~parastiff.errors.ParastiffWarning`) is printed as one line too,
``parastiff: warning: <message>``.

Start-up is kept short: building the parser imports neither numpy nor Pinocchio
(each subcommand imports what it needs inside its ``run``), so ``parastiff --help``
and ``parastiff models`` answer before those would have loaded.
"""

from __future__ import annotations

import argparse
import contextlib
import sys
import warnings
from collections.abc import Iterator, Sequence
from typing import Any

from ..errors import ParastiffError, ParastiffWarning
from . import commands
from .argparser import EXIT_ERROR, Parser


def build_parser() -> argparse.ArgumentParser:
    """The argument parser with every subcommand."""
    parser = Parser(prog="parastiff", description="Elastostatic stiffness of US/UPS parallel manipulators.")
    parser.add_argument("--version", action="version", version=f"parastiff {commands.version()}")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=Parser)
    for module in commands.MODULES:
        module.add_parser(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the CLI with ``argv`` (default: ``sys.argv[1:]``); return the exit status."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        with _warnings_as_lines():
            return int(args.handler(args) or 0)
    except ParastiffError as exc:
        sys.stderr.write(f"parastiff: error: {exc}\n")
        return EXIT_ERROR
    except MemoryError as exc:  # a request too large for this machine is the user's to resize, not a crash
        sys.stderr.write(f"parastiff: error: out of memory ({' '.join(str(exc).split())[:160] or 'no details'}); ask for fewer poses\n")
        return EXIT_ERROR
    except KeyboardInterrupt:
        sys.stderr.write("parastiff: interrupted\n")
        return 130
    except BrokenPipeError:  # the reader (e.g. `head`) closed the pipe: not an error of ours
        sys.stderr.close()
        return 0


NUMPY_FLOATING_POINT_WARNINGS = (
    r"(overflow|underflow|invalid value|divide by zero) encountered",
    r"Mean of empty slice",
    r"Degrees of freedom <= 0",
    r"All-NaN (slice|axis) encountered",
)
"""The messages of numpy's RuntimeWarnings about floating-point results (numpy's errstate and nan-functions)."""


@contextlib.contextmanager
def _warnings_as_lines() -> Iterator[None]:
    """Print each ParastiffWarning as one line on stderr (other warnings as Python prints them).

    numpy's floating-point warnings (an overflow under an absurd load, a NaN in a
    reduction) never reach the user: the numbers they concern are reported as such
    (``null`` with a status in JSON, "not finite" in text), so the warning adds only noise.
    """
    with warnings.catch_warnings():
        warnings.simplefilter("default", ParastiffWarning)
        for message in NUMPY_FLOATING_POINT_WARNINGS:
            warnings.filterwarnings("ignore", message=message, category=RuntimeWarning)
        original = warnings.showwarning

        def show(message: Any, category: type[Warning], filename: str, lineno: int, file: Any = None, line: str | None = None) -> None:
            if issubclass(category, ParastiffWarning):
                sys.stderr.write(f"parastiff: warning: {' '.join(str(message).split())}\n")
            else:
                original(message, category, filename, lineno, file, line)

        warnings.showwarning = show
        yield


def run() -> None:
    """Console-script entry point."""
    raise SystemExit(main())
