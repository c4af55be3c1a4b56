"""The extension's content read from a TOML sidecar, for a URDF without extension elements.

Layout (SI units)::

    [platform]
    link = "platform"
    xyz = [0.0, 0.0, 0.0]

    [[closure]]
    name = "leg1_s"          # type = "spherical" is the default
    link1 = "leg1_rod"
    xyz1 = [0.0, 0.0, 0.45]
    link2 = "platform"
    xyz2 = [0.15, 0.0, 0.0]

    [[limb]]
    name = "leg1"
    closure = "leg1_s"       # or carries_platform = true
    young = 2.1e11
    shear = 8.0e10
    diameter = 0.06          # or area = 2.83e-3
"""

from __future__ import annotations

import math
import tomllib
from pathlib import Path
from typing import Any

from ..errors import InvalidInputError, ModelFormatError
from .spec import CLOSURE_TYPES, ClosureSpec, LimbSpec, MaterialSpec, ModelExtension, PlatformSpec, Point, SectionSpec


def read_sidecar(path: Path) -> ModelExtension:
    """Read a TOML sidecar file into a :class:`ModelExtension`."""
    source = str(path)
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise ModelFormatError(f"{source}: cannot read sidecar: {exc.strerror}") from exc
    except tomllib.TOMLDecodeError as exc:
        raise ModelFormatError(f"{source}: malformed TOML: {exc}") from exc
    return extension_from_mapping(data, source)


def extension_from_mapping(data: dict[str, Any], source: str) -> ModelExtension:
    """Build a :class:`ModelExtension` from the parsed sidecar mapping."""
    platform = data.get("platform")
    if not isinstance(platform, dict) or "link" not in platform:
        raise ModelFormatError(f'{source}: missing table [platform] with key link = "..."')
    closures = tuple(_closure(c, i, source) for i, c in enumerate(_tables(data, "closure", source)))
    limbs = tuple(_limb(c, i, source) for i, c in enumerate(_tables(data, "limb", source)))
    return ModelExtension(
        closures=closures,
        limbs=limbs,
        platform=PlatformSpec(link=str(platform["link"]), point=_point(platform.get("xyz", [0, 0, 0]), source, "[platform] xyz")),
    )


def _tables(data: dict[str, Any], key: str, source: str) -> list[dict[str, Any]]:
    items = data.get(key, [])
    if not isinstance(items, list) or not all(isinstance(i, dict) for i in items):
        raise ModelFormatError(f"{source}: '{key}' must be an array of tables [[{key}]]")
    return items


def _closure(table: dict[str, Any], index: int, source: str) -> ClosureSpec:
    where = f"[[closure]] #{index + 1}"
    for key in ("name", "link1", "link2"):
        if key not in table:
            raise ModelFormatError(f"{source}: {where}: missing key '{key}'")
    kind = str(table.get("type", "spherical"))
    if kind not in CLOSURE_TYPES:
        raise ModelFormatError(f"{source}: {where}: key 'type' is {kind!r}, expected one of {', '.join(CLOSURE_TYPES)}")
    return ClosureSpec(
        name=str(table["name"]),
        type=kind,
        link1=str(table["link1"]),
        point1=_point(table.get("xyz1", [0, 0, 0]), source, f"{where} xyz1"),
        link2=str(table["link2"]),
        point2=_point(table.get("xyz2", [0, 0, 0]), source, f"{where} xyz2"),
    )


def _limb(table: dict[str, Any], index: int, source: str) -> LimbSpec:
    where = f"[[limb]] #{index + 1}"
    if "name" not in table:
        raise ModelFormatError(f"{source}: {where}: missing key 'name'")
    where = f'[[limb]] name = "{table["name"]}"'
    carries = bool(table.get("carries_platform", False))
    closure = table.get("closure")
    if carries == (closure is not None):
        raise ModelFormatError(f"{source}: {where}: give exactly one of 'closure' or carries_platform = true")
    if "young" not in table:
        raise ModelFormatError(f"{source}: {where}: missing key 'young' [Pa]")
    if ("diameter" in table) == ("area" in table):
        raise ModelFormatError(f"{source}: {where}: give exactly one of 'diameter' [m] or 'area' [m^2]")
    try:
        material = MaterialSpec(
            young=_float(table["young"], source, where, "young"), shear=_optional_float(table.get("shear"), source, where)
        )
        if "diameter" in table:
            section = SectionSpec.solid_circle(_float(table["diameter"], source, where, "diameter"))
        else:
            section = SectionSpec(area=_float(table["area"], source, where, "area"))
    except InvalidInputError as exc:
        raise ModelFormatError(f"{source}: {where}: {exc}") from exc
    return LimbSpec(
        name=str(table["name"]),
        closure=None if closure is None else str(closure),
        carries_platform=carries,
        material=material,
        section=section,
    )


def _float(value: Any, source: str, where: str, key: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ModelFormatError(f"{source}: {where}: key '{key}' must be a number, got {value!r}")
    return float(value)


def _optional_float(value: Any, source: str, where: str) -> float | None:
    return None if value is None else _float(value, source, where, "shear")


def _point(value: Any, source: str, where: str) -> Point:
    if not isinstance(value, list) or len(value) != 3 or not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value):
        raise ModelFormatError(f"{source}: {where} must be a list of three numbers [m], got {value!r}")
    if not all(math.isfinite(v) for v in value):
        raise ModelFormatError(f"{source}: {where} must be finite, got {value!r}")
    return (float(value[0]), float(value[1]), float(value[2]))
