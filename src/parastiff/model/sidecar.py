"""The extension's content read from a TOML sidecar, for a URDF someone else wrote.

The schema (documented in docs/model-format.md; every key is checked, unknown
keys are refused with the accepted ones named)::

    unit = "m"                  # or "mm": the URDF's lengths and this file's positions are millimetres
                                # (section and material values stay SI)
    axis_tolerance = 2e-6       # [m] joint axes that miss each other by less still meet
                                # (default: 1e-5 x the largest joint-origin distance)

    [assembly]                  # joint values [rad, m] the loops are assembled from (default 0)
    Revolute_1 = 0.0

    [platform]
    link = "platform"
    xyz = [0.0, 0.0, 0.0]       # the reference point of D and W in the platform frame
    create = true               # the URDF has no platform link: create it ...
    home_xyz = [0.0, 0.0, 0.4]  # ... on a floating joint, at this pose in the base frame
    home_rpy = [0.0, 0.0, 0.0]

    [[closure]]
    name = "leg1_s"
    type = "spherical"          # default; or "fixed" (a weld of two frames)
    link1 = "leg1_rod"
    xyz1 = [0.0, 0.0, 0.45]
    link2 = "platform"
    xyz2 = [0.15, 0.0, 0.0]     # optional: where link1's point sits in the assembly configuration
    # rpy1 = [...], rpy2 = [...] for a fixed closure (optional likewise)

    [[limb]]
    name = "leg1"
    closure = "leg1_s"          # or carries_platform = true
    young = 2.1e11              # exactly one description: material + section (this one), ...
    shear = 8.0e10
    diameter = 0.06             # or area = 2.83e-3
    # stiffness = "20 N/um"     # ... a direct axial stiffness, or components in series:
    # [[limb.component]]
    # kind = "segment"          # segment | spring | joint (docs/model-format.md lists their keys)

Numbers of limb data may be quantity strings such as "20 N/um" or "210 GPa" (:mod:`.quantities`).
"""

from __future__ import annotations

import math
import tomllib
from pathlib import Path
from typing import Any

from ..errors import InvalidInputError, ModelFormatError
from ..stiffness.legs import Component
from ..validation import quoted
from .limb_data import (
    ACTUATOR_KEYS,
    COMPONENT_KINDS,
    CONE_KEYS,
    actuator,
    choose_form,
    component,
    components_leg,
    cones,
    direct_leg,
    leg_damping,
)
from .limits import AREA_RANGE, DIAMETER_RANGE, MAX_LENGTH, MODULUS_RANGE, STRENGTH_RANGE, check_toml_depth, read_model_text, shown_path
from .quantities import parse_quantity
from .spec import (
    CLOSURE_TYPES,
    LENGTH_UNITS,
    ClosureSpec,
    LimbSpec,
    MaterialSpec,
    ModelExtension,
    PlatformSpec,
    Point,
    SectionSpec,
)

TOP_KEYS = ("unit", "axis_tolerance", "assembly", "platform", "closure", "limb")
PLATFORM_KEYS = ("link", "xyz", "create", "home_xyz", "home_rpy")
CLOSURE_KEYS = ("name", "type", "link1", "xyz1", "rpy1", "link2", "xyz2", "rpy2")
LIMB_KEYS = (
    "name",
    "closure",
    "carries_platform",
    "young",
    "shear",
    "yield_strength",
    "diameter",
    "area",
    "stiffness",
    "component",
    *CONE_KEYS,
    *ACTUATOR_KEYS,
    "damping",
)


def read_sidecar(path: Path, platform_required: bool = True) -> ModelExtension:
    """Read a TOML sidecar file into a :class:`ModelExtension`.

    ``platform_required`` False: for a file that names its platform itself (SDF,
    MJCF), ``[platform]`` may be left out (its link is then "").
    """
    source = shown_path(path)
    text = read_model_text(path, "sidecar")
    check_toml_depth(text, source)
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ModelFormatError(f"{source}: malformed TOML: {quoted(str(exc), 160)[1:-1]}") from exc
    return extension_from_mapping(data, source, platform_required)


def extension_from_mapping(data: dict[str, Any], source: str, platform_required: bool = True) -> ModelExtension:
    """Build a :class:`ModelExtension` from the parsed sidecar mapping."""
    _known(data, TOP_KEYS, source, "the top level")
    unit = data.get("unit", "m")
    if unit not in LENGTH_UNITS:
        raise ModelFormatError(f"{source}: unit = {quoted(unit)}: expected one of {', '.join(repr(u) for u in LENGTH_UNITS)}")
    tolerance = data.get("axis_tolerance")
    if tolerance is not None:
        tolerance = _positive(tolerance, source, "axis_tolerance", "axis_tolerance [m]")
    platform = data.get("platform")
    if platform is None and not platform_required:
        platform = {"link": ""}
    if not isinstance(platform, dict) or "link" not in platform:
        raise ModelFormatError(f'{source}: missing table [platform] with key link = "..."')
    _known(platform, PLATFORM_KEYS, source, "[platform]")
    create = platform.get("create", False)
    if not isinstance(create, bool):
        raise ModelFormatError(f"{source}: [platform] create = {quoted(create)}: expected true or false")
    for key in ("home_xyz", "home_rpy"):
        if key in platform and not create:
            raise ModelFormatError(f"{source}: [platform] {key} is only read with create = true")
    closures = tuple(_closure(c, i, source) for i, c in enumerate(_tables(data, "closure", source)))
    limbs = tuple(_limb(c, i, source) for i, c in enumerate(_tables(data, "limb", source)))
    return ModelExtension(
        closures=closures,
        limbs=limbs,
        platform=PlatformSpec(
            link=_text(platform["link"], source, "[platform] link") if platform["link"] or platform_required else "",
            point=_point(platform.get("xyz", [0, 0, 0]), source, "[platform] xyz"),
            create=create,
            home_xyz=_point(platform.get("home_xyz", [0, 0, 0]), source, "[platform] home_xyz"),
            home_rpy=_point(platform.get("home_rpy", [0, 0, 0]), source, "[platform] home_rpy"),
        ),
        unit=unit,
        axis_tolerance=tolerance,
        assembly=_assembly(data.get("assembly", {}), source),
        source_format="sidecar",
        sidecar=source,
    )


def _known(table: dict[str, Any], keys: tuple[str, ...], source: str, where: str) -> None:
    unknown = [k for k in table if k not in keys]
    if unknown:
        raise ModelFormatError(f"{source}: {where}: unknown key {quoted(unknown[0], 40, chr(39))}; keys read there: {', '.join(keys)}")


def _tables(data: dict[str, Any], key: str, source: str) -> list[dict[str, Any]]:
    items = data.get(key, [])
    if not isinstance(items, list) or not all(isinstance(i, dict) for i in items):
        raise ModelFormatError(f"{source}: '{key}' must be an array of tables [[{key}]]")
    return items


def _assembly(table: Any, source: str) -> tuple[tuple[str, float], ...]:
    if not isinstance(table, dict):
        raise ModelFormatError(f"{source}: [assembly] must be a table of joint = value [rad or m]")
    return tuple((str(k), _bounded(v, source, "[assembly]", k, -MAX_LENGTH, MAX_LENGTH, "rad or m")) for k, v in table.items())


def _closure(table: dict[str, Any], index: int, source: str) -> ClosureSpec:
    where = f"[[closure]] #{index + 1}"
    if "name" in table:
        where = f"[[closure]] name = {quoted(table['name'], 40)}"
    _known(table, CLOSURE_KEYS, source, where)
    for key in ("name", "link1", "link2"):
        if key not in table:
            raise ModelFormatError(f"{source}: {where}: missing key '{key}'")
    kind = table.get("type", "spherical")
    if kind not in CLOSURE_TYPES:
        raise ModelFormatError(f"{source}: {where}: type = {quoted(kind)}, expected one of {', '.join(repr(t) for t in CLOSURE_TYPES)}")
    if kind == "spherical" and ("rpy1" in table or "rpy2" in table):
        raise ModelFormatError(f'{source}: {where}: rpy1 and rpy2 are read only with type = "fixed"')
    return ClosureSpec(
        name=_text(table["name"], source, f"{where} name"),
        type=kind,
        link1=_text(table["link1"], source, f"{where} link1"),
        point1=_point(table.get("xyz1", [0, 0, 0]), source, f"{where} xyz1"),
        link2=_text(table["link2"], source, f"{where} link2"),
        point2=_point(table["xyz2"], source, f"{where} xyz2") if "xyz2" in table else None,
        rpy1=_point(table["rpy1"], source, f"{where} rpy1") if "rpy1" in table else None,
        rpy2=_point(table["rpy2"], source, f"{where} rpy2") if "rpy2" in table else None,
        where=where,
    )


ROD_KEYS = ("young", "shear", "yield_strength", "diameter", "area")
TOML_FORMS = {
    "stiffness": "a direct stiffness (stiffness = ... [N/m])",
    "material": "material + section (young, shear, diameter or area)",
    "components": "a component list ([[limb.component]] tables)",
}
"""How the sidecar writes each of a limb's three descriptions, for messages."""


def _limb(table: dict[str, Any], index: int, source: str) -> LimbSpec:
    where = f"[[limb]] #{index + 1}"
    if "name" not in table:
        raise ModelFormatError(f"{source}: {where}: missing key 'name'")
    where = f"[[limb]] name = {quoted(table['name'], 40)}"
    _known(table, LIMB_KEYS, source, where)
    carries = table.get("carries_platform", False)
    if not isinstance(carries, bool):
        raise ModelFormatError(f"{source}: {where}: carries_platform = {quoted(carries)}: expected true or false")
    closure = table.get("closure")
    if carries == (closure is not None):
        raise ModelFormatError(f"{source}: {where}: give exactly one of 'closure' or carries_platform = true")
    material = section = None
    leg = None
    try:
        form = choose_form(
            {"stiffness": "stiffness" in table, "material": any(k in table for k in ROD_KEYS), "components": "component" in table},
            TOML_FORMS,
        )
        if form == "stiffness":
            leg = direct_leg(table["stiffness"], "stiffness")
        elif form == "components":
            leg = components_leg([_component(c, i) for i, c in enumerate(_component_tables(table["component"]))])
        else:
            material, section = _rod(table, source, where)
    except InvalidInputError as exc:
        raise ModelFormatError(f"{source}: {where}: {exc}") from exc
    try:
        ranges: dict[str, Any] = {**cones(table), **actuator(table)}
        if table.get("damping") is not None:
            ranges["damping"] = leg_damping(table["damping"], "damping")
    except InvalidInputError as exc:
        raise ModelFormatError(f"{source}: {where}: {exc}") from exc
    try:
        return LimbSpec(
            name=_text(table["name"], source, f"{where} name"),
            closure=None if closure is None else _text(closure, source, f"{where} closure"),
            carries_platform=carries,
            material=material,
            section=section,
            where=where,
            leg=leg,  # type: ignore[arg-type]  # None: the rod of material and section
            form=form,
            **ranges,
        )
    except InvalidInputError as exc:
        raise ModelFormatError(f"{source}: {exc}") from exc


def _rod(table: dict[str, Any], source: str, where: str) -> tuple[MaterialSpec, SectionSpec]:
    if "young" not in table:
        raise ModelFormatError(f"{source}: {where}: missing key 'young' [Pa]")
    if ("diameter" in table) == ("area" in table):
        raise ModelFormatError(f"{source}: {where}: give exactly one of 'diameter' [m] or 'area' [m^2]")

    def value(key: str, dimension: str, bounds: tuple[float, float], unit: str) -> float:
        raw = table[key]
        if isinstance(raw, str):
            raw = parse_quantity(raw, dimension, f"key '{key}'")
        return _bounded(raw, source, where, key, *bounds, unit)

    material = MaterialSpec(
        young=value("young", "modulus", MODULUS_RANGE, "Pa"),
        shear=None if table.get("shear") is None else value("shear", "modulus", MODULUS_RANGE, "Pa"),
        yield_strength=None if table.get("yield_strength") is None else value("yield_strength", "stress", STRENGTH_RANGE, "Pa"),
    )
    if "diameter" in table:
        section = SectionSpec.solid_circle(value("diameter", "length", DIAMETER_RANGE, "m"))
    else:
        section = SectionSpec(area=value("area", "area", AREA_RANGE, "m^2"))
    return material, section


def _component_tables(items: Any) -> list[dict[str, Any]]:
    if not isinstance(items, list) or not items or not all(isinstance(i, dict) for i in items):
        raise InvalidInputError("'component' must be a non-empty array of tables [[limb.component]]")
    return items


def _component(table: dict[str, Any], index: int) -> Component:
    what = f"[[limb.component]] #{index + 1}"
    if isinstance(table.get("name"), str):
        what += f" name = {quoted(table['name'], 40)}"
    kind = table.get("kind")
    if kind is None:
        raise InvalidInputError(f"{what}: missing key 'kind' ({', '.join(COMPONENT_KINDS)})")
    return component(kind, {k: v for k, v in table.items() if k != "kind"}, what)


def _text(value: Any, source: str, where: str) -> str:
    if not isinstance(value, str) or not value.strip():
        raise ModelFormatError(f"{source}: {where} must be a non-empty string, got {quoted(value)}")
    return value.strip()


def _float(value: Any, source: str, where: str, key: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ModelFormatError(f"{source}: {where}: key '{key}' must be a number, got {quoted(value)}")
    if isinstance(value, int) and abs(value) > 2**1023:  # float() would overflow
        raise ModelFormatError(f"{source}: {where}: key '{key}' is out of range, got {quoted(value)}")
    number = float(value)
    if not math.isfinite(number):
        raise ModelFormatError(f"{source}: {where}: key '{key}' must be finite, got {quoted(value)}")
    return number


def _bounded(value: Any, source: str, where: str, key: str, low: float, high: float, unit: str) -> float:
    """A number in [low, high]; a non-positive one, where ``low`` is positive, is left for the records to refuse."""
    number = _float(value, source, where, key)
    if (number > 0 or low <= 0) and not low <= number <= high:
        raise ModelFormatError(f"{source}: {where}: key '{key}' must be between {low:g} and {high:g} [{unit}], got {quoted(value)}")
    return number


def _positive(value: Any, source: str, key: str, what: str) -> float:
    number = _float(value, source, "the top level", key)
    if not 0 < number <= MAX_LENGTH:
        raise ModelFormatError(f"{source}: {what} must be positive and at most {MAX_LENGTH:g}, got {quoted(value)}")
    return number


def _point(value: Any, source: str, where: str) -> Point:
    if not isinstance(value, list) or len(value) != 3 or not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value):
        raise ModelFormatError(f"{source}: {where} must be a list of three numbers, got {quoted(value)}")
    if not all(isinstance(v, float) or abs(v) <= MAX_LENGTH for v in value) or not all(
        math.isfinite(v) and abs(v) <= MAX_LENGTH for v in map(float, value)
    ):
        raise ModelFormatError(f"{source}: {where} must be finite numbers of at most {MAX_LENGTH:g} in size, got {quoted(value)}")
    return (float(value[0]), float(value[1]), float(value[2]))
