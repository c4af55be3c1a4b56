"""The command-line interface (``parastiff``)."""

from .main import main

__all__ = ["main"]
