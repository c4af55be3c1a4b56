"""One module per subcommand; each has ``add_parser(subparsers)`` that sets ``handler``.

A command module imports numpy, Pinocchio (the kinematics layer) and the
optional layers inside its ``run``, never at module level, so that building the
parser, hence ``parastiff --help``, starts without them (``tests/test_startup.py``
checks).
"""

from __future__ import annotations

from . import analyze, build, check, curve, design, frf, import_, info, inspect, map, models, modes, sweep, validate, view


def version() -> str:
    """The installed parastiff version."""
    from ... import __version__

    return __version__


MODULES = [analyze, info, check, import_, build, models, modes, frf, map, curve, sweep, design, view, inspect, validate]
