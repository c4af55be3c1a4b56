"""Views a higher layer lends a lower one: ``Configuration.show`` is drawn by the viewer, which the kinematics below it cannot import.

The package's ``__init__`` registers the viewer's functions here by name; a method that needs one
asks :func:`view` for it. Registration is by import path, resolved on first use, so nothing of the
viewer (nor meshcat) is imported before a scene is asked for.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from typing import Any

_REGISTERED: dict[str, str] = {}


def register(name: str, path: str) -> None:
    """Let ``name`` stand for the function at ``path`` ("package.module:function")."""
    _REGISTERED[name] = path


def view(name: str) -> Callable[..., Any]:
    """The function registered as ``name``.

    Raises:
        LookupError: nothing registered under ``name``.

    """
    if name not in _REGISTERED:
        raise LookupError(f"no view {name!r} is registered (import parastiff registers them)")
    module, _, function = _REGISTERED[name].partition(":")
    found: Callable[..., Any] = getattr(importlib.import_module(module), function)
    return found


def png_view(name: str, *args: Any) -> bytes | None:
    """The PNG the view registered as ``name`` draws of ``args``, or None without matplotlib (a ``_repr_png_``'s answer)."""
    try:
        png: bytes = view(name)(*args)
    except ImportError:
        return None
    return png
