"""A limb's elastic description in a model file, the same for the URDF extension and the TOML sidecar.

A limb gives exactly one of three descriptions (:data:`FORMS`):

- ``stiffness``: its axial stiffness [N/m] (a datasheet figure), one spring;
- ``material``: material + section, the paper's uniform rod (C = L / (E A));
- ``components``: segments, springs and joint compliances in series, base end first.

Each becomes a :class:`~parastiff.stiffness.legs.LegModel`. Component fields have
the same names in both file forms (:data:`COMPONENT_KEYS`); every number may be a
quantity string such as ``"300 N/um"`` (:mod:`.quantities`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any
from xml.etree.ElementTree import Element

from ..errors import InvalidInputError
from ..stiffness.legs import Component, JointCompliance, LegModel, Segment, Spring
from ..validation import quoted
from .limits import (
    AREA_RANGE,
    DIAMETER_RANGE,
    MODULUS_RANGE,
    ROTATIONAL_STIFFNESS_RANGE,
    SECOND_MOMENT_RANGE,
    SEGMENT_LENGTH_RANGE,
    STIFFNESS_RANGE,
    STRENGTH_RANGE,
)
from .quantities import SI_UNIT, parse_quantity
from .spec import LimbSpec

FORMS = ("stiffness", "material", "components")
"""The three ways a limb's elasticity is described."""

COMPONENT_KINDS = ("segment", "spring", "joint")

COMPONENT_KEYS: dict[str, tuple[str, ...]] = {
    "segment": (
        "name",
        "length",
        "variable",
        "young",
        "shear",
        "diameter",
        "outer_diameter",
        "inner_diameter",
        "area",
        "I",
        "J",
        "yield_strength",
    ),
    "spring": ("name", "axial"),
    "joint": ("name", "end", "axial", "shear", "bending", "torsion"),
}
"""Fields read on each kind of component (the XML attributes, the TOML keys besides ``kind``)."""

_FIELDS: dict[str, tuple[str, tuple[float, float]]] = {
    "length": ("length", SEGMENT_LENGTH_RANGE),
    "young": ("modulus", MODULUS_RANGE),
    "yield_strength": ("stress", STRENGTH_RANGE),
    "shear": ("modulus", MODULUS_RANGE),
    "diameter": ("length", DIAMETER_RANGE),
    "outer_diameter": ("length", DIAMETER_RANGE),
    "inner_diameter": ("length", (0.0, DIAMETER_RANGE[1])),
    "area": ("area", AREA_RANGE),
    "I": ("second moment", SECOND_MOMENT_RANGE),
    "J": ("second moment", SECOND_MOMENT_RANGE),
    "axial": ("stiffness", STIFFNESS_RANGE),
    "bending": ("rotational stiffness", ROTATIONAL_STIFFNESS_RANGE),
    "torsion": ("rotational stiffness", ROTATIONAL_STIFFNESS_RANGE),
}
"""Field -> (dimension, accepted range in SI); a joint's ``shear`` is a stiffness (see :func:`number`)."""


def choose_form(given: Mapping[str, bool], written: Mapping[str, str]) -> str:
    """The one description a limb gives; ``written`` says how each is written in this file form.

    Raises:
        InvalidInputError: none or several given (the message lists the three).

    """
    found = [form for form in FORMS if given[form]]
    if len(found) == 1:
        return found[0]
    alternatives = f"{written['stiffness']}, {written['material']}, or {written['components']}"
    if not found:
        raise InvalidInputError(f"no elastic data: give exactly one of {alternatives}")
    both = " and ".join(written[f].split(" (")[0] for f in found)
    raise InvalidInputError(f"gives {both}: give exactly one of {alternatives}")


def number(value: Any, key: str, what: str, dimension: str | None = None) -> float:
    """A field's value [SI] from a number or a quantity string, checked finite and within its range.

    A non-positive value where the range is positive is left for the records to refuse
    (their message says "must be a positive finite number").
    """
    dim, (low, high) = _FIELDS[key]
    dim = dimension or dim
    if dimension == "stiffness":
        low, high = STIFFNESS_RANGE
    value_si = parse_quantity(value, dim, f"{what}: {key}")
    if not math.isfinite(value_si):
        raise InvalidInputError(f"{what}: {key} must be finite, got {quoted(value)}")
    if (value_si > 0 or low <= 0) and not low <= value_si <= high:
        raise InvalidInputError(f"{what}: {key} must be between {low:g} and {high:g} [{SI_UNIT[dim]}], got {quoted(value)}")
    return value_si


CONE_KEYS = ("base_cone", "platform_cone")
"""A limb's joint ranges (cones at its two ends), the same key in both file forms."""


def cones(values: Mapping[str, Any], what: str = "") -> dict[str, float]:
    """The cones [rad] ``values`` gives (a number in rad or an angle quantity), by key; ``what`` prefixes the key in messages.

    Raises:
        InvalidInputError: a value that is not an angle.

    """
    return {key: parse_quantity(values[key], "angle", f"{what}{key}") for key in CONE_KEYS if values.get(key) is not None}


def leg_damping(value: Any, what: str) -> float:
    """A leg's axial viscous damping [N s/m] (a number or e.g. ``"250 Ns/m"``), >= 0.

    Raises:
        InvalidInputError: not a finite damping >= 0.

    """
    damping = parse_quantity(value, "damping", what)
    if not (math.isfinite(damping) and damping >= 0.0):
        raise InvalidInputError(f"{what} must be a finite damping >= 0 [N s/m], got {quoted(value)}")
    return damping


ACTUATOR_KEYS = ("actuated", "actuator_stiffness")
"""A limb's actuated joint (by name) and a revolute actuator's stiffness [N m/rad], the same keys in both file forms."""


def actuator(values: Mapping[str, Any], what: str = "") -> dict[str, Any]:
    """The actuated joint's name and the actuator's rotational stiffness [N m/rad] ``values`` gives, by key.

    Raises:
        InvalidInputError: a name that is not text, a stiffness that is not a positive rotational stiffness.

    """
    out: dict[str, Any] = {}
    if values.get("actuated") is not None:
        name = values["actuated"]
        if not isinstance(name, str) or not name.strip():
            raise InvalidInputError(f"{what}actuated must name a joint of the limb, got {quoted(name)}")
        out["actuated"] = name.strip()
    if values.get("actuator_stiffness") is not None:
        value = parse_quantity(values["actuator_stiffness"], "rotational stiffness", f"{what}actuator_stiffness")
        if not (math.isfinite(value) and value > 0.0):
            raise InvalidInputError(
                f"{what}actuator_stiffness must be a positive finite rotational stiffness [N m/rad], got {quoted(values['actuator_stiffness'])}"
            )
        out["actuator_stiffness"] = value
    return out


def direct_leg(value: Any, what: str) -> LegModel:
    """The leg of a limb given by its axial stiffness [N/m] (a number or e.g. ``"20 N/um"``)."""
    return LegModel.direct(number(value, "axial", what))


def _flag(value: Any, what: str) -> bool:
    if isinstance(value, bool):
        return value
    if isinstance(value, str) and value.strip().lower() in ("true", "false"):
        return value.strip().lower() == "true"
    raise InvalidInputError(f"{what} must be true or false, got {quoted(value)}")


def component(kind: str, fields: Mapping[str, Any], what: str) -> Component:
    """One component from its fields (XML attributes or TOML keys), ``what`` naming it in messages.

    Raises:
        InvalidInputError: an unknown kind or field, a missing or contradictory one,
            a number out of range or of the wrong dimension.

    """
    if kind not in COMPONENT_KINDS:
        raise InvalidInputError(f"{what}: unknown component kind {quoted(kind, 40)}; kinds: {', '.join(COMPONENT_KINDS)}")
    keys = COMPONENT_KEYS[kind]
    unknown = [k for k in fields if k not in keys]
    if unknown:
        raise InvalidInputError(f"{what}: unknown field {quoted(unknown[0], 40, chr(39))}; a {kind} reads {', '.join(keys)}")
    name = fields.get("name")
    if not isinstance(name, str) or not name.strip():
        raise InvalidInputError(f"{what}: missing field 'name' (a non-empty string)")
    name = name.strip()

    def get(key: str, dimension: str | None = None) -> float | None:
        return None if fields.get(key) is None else number(fields[key], key, what, dimension)

    if kind == "spring":
        axial = get("axial")
        if axial is None:
            raise InvalidInputError(f"{what}: missing field 'axial' [N/m]")
        return Spring(name, axial)
    if kind == "joint":
        end = fields.get("end")
        if end not in ("base", "platform"):
            raise InvalidInputError(f"{what}: field 'end' must be base or platform, got {quoted(end)}")
        values = {"axial": get("axial"), "shear": get("shear", "stiffness"), "bending": get("bending"), "torsion": get("torsion")}
        if all(v is None for v in values.values()):
            raise InvalidInputError(f"{what}: give at least one of axial, shear [N/m], bending, torsion [N m/rad]")
        return JointCompliance(name, end, **values)
    return _segment(name, fields, get, what)


def _segment(name: str, fields: Mapping[str, Any], get: Any, what: str) -> Segment:
    variable = _flag(fields.get("variable", False), f"{what}: variable")
    if variable == ("length" in fields):
        raise InvalidInputError(f"{what}: give exactly one of 'length' [m] (a fixed segment) or variable = true (the rest of the leg)")
    young = get("young")
    if young is None:
        raise InvalidInputError(f"{what}: missing field 'young' [Pa]")
    sections = [k for k in ("diameter", "outer_diameter", "area") if k in fields]
    if len(sections) != 1:
        raise InvalidInputError(
            f"{what}: give exactly one section: 'diameter', 'outer_diameter' (and 'inner_diameter'), or 'area' (and 'I', 'J')"
        )
    if "inner_diameter" in fields and sections != ["outer_diameter"]:
        raise InvalidInputError(f"{what}: 'inner_diameter' is read only with 'outer_diameter'")
    if ("I" in fields or "J" in fields) and sections != ["area"]:
        raise InvalidInputError(f"{what}: 'I' and 'J' are read only with 'area' (a circular section gives its own)")
    shear, length, strength = get("shear"), get("length"), get("yield_strength")
    if sections[0] == "area":
        return Segment(
            name,
            young=young,
            area=get("area"),
            shear=shear,
            second_moment=get("I"),
            torsion_constant=get("J"),
            length=length,
            yield_strength=strength,
        )
    outer = get(sections[0])
    inner = get("inner_diameter") if "inner_diameter" in fields else 0.0
    if outer is None or not outer > 0:
        raise InvalidInputError(f"{what}: {sections[0]} must be a positive finite number, got {quoted(fields[sections[0]])}")
    return Segment.tube(name, outer, inner, young, shear=shear, length=length, yield_strength=strength)


def components_leg(components: list[Component]) -> LegModel:
    """The leg of a component list (base end first)."""
    return LegModel(tuple(components))


def limb_elements(spec: LimbSpec) -> list[Element]:
    """The child elements of a ``<limb>`` that describe it as its file did, every number in SI (the normalised URDF)."""
    if spec.form == "material" and spec.material is not None and spec.section is not None:
        material = Element("material", {"young": _si(spec.material.young)})
        if spec.material.shear is not None:
            material.set("shear", _si(spec.material.shear))
        if spec.material.yield_strength is not None:
            material.set("yield_strength", _si(spec.material.yield_strength))
        section = spec.section
        return [
            material,
            Element("section", {"diameter": _si(section.diameter)} if section.diameter is not None else {"area": _si(section.area)}),
        ]
    parts = spec.leg.components
    if spec.form == "stiffness" and len(parts) == 1 and isinstance(parts[0], Spring):
        return [Element("stiffness", {"axial": _si(parts[0].axial)})]
    return [component_element(c) for c in parts]


def _si(value: float) -> str:
    return f"{value:.17g}"


def component_element(c: Component) -> Element:
    """The XML element of one component, every number in SI (what the normalised URDF writes)."""
    if isinstance(c, Spring):
        return Element("spring", {"name": c.name, "axial": _si(c.axial)})
    if isinstance(c, JointCompliance):
        el = Element("joint", {"name": c.name, "end": c.end})
        for key in ("axial", "shear", "bending", "torsion"):
            value = getattr(c, key)
            if value is not None:
                el.set(key, _si(value))
        return el
    el = Element("segment", {"name": c.name})
    if c.length is None:
        el.set("variable", "true")
    else:
        el.set("length", _si(c.length))
    el.set("young", _si(c.young))
    if c.shear is not None:
        el.set("shear", _si(c.shear))
    if c.outer_diameter is not None:
        el.set("outer_diameter", _si(c.outer_diameter))
        el.set("inner_diameter", _si(c.inner_diameter or 0.0))
    else:
        el.set("area", _si(c.area))
        if c.second_moment is not None:
            el.set("I", _si(c.second_moment))
        if c.torsion_constant is not None:
            el.set("J", _si(c.torsion_constant))
    if c.yield_strength is not None:
        el.set("yield_strength", _si(c.yield_strength))
    return el


__all__ = [
    "COMPONENT_KEYS",
    "COMPONENT_KINDS",
    "FORMS",
    "choose_form",
    "component",
    "component_element",
    "direct_leg",
    "limb_elements",
    "number",
]
