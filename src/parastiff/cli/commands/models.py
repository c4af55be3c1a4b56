"""``parastiff models``: list the built-in models."""

from __future__ import annotations

import argparse

from ...model.builtin import builtin_models


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the subcommand."""
    p = sub.add_parser("models", help="list the built-in models")
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    """Run the subcommand."""
    for model in builtin_models():
        print(f"{model.name:<22} {model.description}")
    return 0
