"""The optional dependency of the viewer, imported only when a scene is sent."""

from __future__ import annotations

from types import ModuleType

from ..errors import OptionalDependencyError

INSTALL_HINT = "pip install parastiff[viewer]"


def import_meshcat() -> ModuleType:
    """Return the ``meshcat`` module, or raise :class:`OptionalDependencyError` with the install hint."""
    try:
        import meshcat
        import meshcat.animation
        import meshcat.commands
        import meshcat.geometry
    except ImportError as exc:
        message = f"the viewer needs meshcat, which is not importable here ({exc}); install it with: {INSTALL_HINT}"
        raise OptionalDependencyError(message) from exc
    return meshcat
