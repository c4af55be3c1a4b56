"""``parastiff build``: regenerate models/ from the xacro templates."""

from __future__ import annotations

import argparse
from pathlib import Path


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the subcommand."""
    p = sub.add_parser("build", help="regenerate the built-in URDF models from the xacro templates")
    p.add_argument("names", nargs="*", help="models to build (default: all)")
    p.add_argument("--out", type=Path, default=None, help="output folder (default: the models/ folder)")
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    """Run the subcommand."""
    from ...model.build import build_models

    for path in build_models(args.names or None, args.out):
        print(f"wrote {path}")
    return 0
