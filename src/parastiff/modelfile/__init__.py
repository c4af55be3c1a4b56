"""Reading parastiff's model-file extension, from URDF elements or a TOML sidecar."""

from .sidecar import read_sidecar
from .spec import ClosureSpec, LimbSpec, MaterialSpec, ModelExtension, PlatformSpec, SectionSpec
from .xml_extension import has_extension, parse_urdf_xml, read_extension

__all__ = [
    "ClosureSpec",
    "LimbSpec",
    "MaterialSpec",
    "ModelExtension",
    "PlatformSpec",
    "SectionSpec",
    "has_extension",
    "parse_urdf_xml",
    "read_extension",
    "read_sidecar",
]
