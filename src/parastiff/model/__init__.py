"""Reading a description: parastiff's model-file extension (URDF elements or a TOML sidecar) and the built-in models.

The records and readers are imported on first use of their names (PEP 562), so
``import parastiff`` (which needs :mod:`.builtin`) stays cheap.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from .sidecar import read_sidecar
    from .spec import ClosureSpec, LimbSpec, MaterialSpec, ModelExtension, PlatformSpec, SectionSpec
    from .xml_extension import checked_urdf_root, has_extension, parse_urdf_xml, read_extension
else:
    _LAZY = {
        "read_sidecar": ".sidecar",
        "ClosureSpec": ".spec",
        "LimbSpec": ".spec",
        "MaterialSpec": ".spec",
        "ModelExtension": ".spec",
        "PlatformSpec": ".spec",
        "SectionSpec": ".spec",
        "checked_urdf_root": ".xml_extension",
        "has_extension": ".xml_extension",
        "parse_urdf_xml": ".xml_extension",
        "read_extension": ".xml_extension",
    }

    def __getattr__(name: str) -> Any:
        """Import a record or reader on first use and cache it in the package."""
        if name in _LAZY:
            value = getattr(importlib.import_module(_LAZY[name], __name__), name)
            globals()[name] = value
            return value
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


__all__ = [
    "ClosureSpec",
    "LimbSpec",
    "MaterialSpec",
    "ModelExtension",
    "PlatformSpec",
    "SectionSpec",
    "checked_urdf_root",
    "has_extension",
    "parse_urdf_xml",
    "read_extension",
    "read_sidecar",
]
