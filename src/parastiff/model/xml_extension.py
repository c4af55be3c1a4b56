"""Hardened reading of a URDF and of parastiff's extension elements in it.

The XML is parsed with ``defusedxml``: entity declarations, external entities and
network access are refused, so an entity bomb or an XXE payload fails fast with a
:class:`~parastiff.errors.ModelFormatError` instead of being expanded. The parse is
incremental and stops at the first element past a limit of :mod:`.limits` (nesting
depth, attributes per element, attribute length); the numbers urdfdom and Pinocchio
will read (origins, axes, limits, inertias) are checked finite and in range, so
that nothing is handed on that would overflow or make a joint axis undefined.
"""

from __future__ import annotations

import math
from typing import Any
from xml.etree.ElementTree import Element, ParseError, TreeBuilder

import defusedxml
import defusedxml.ElementTree as SafeET

from ..errors import InvalidInputError, ModelFormatError
from ..stiffness.legs import Component, LegModel
from ..validation import quoted
from .limb_data import COMPONENT_KINDS, actuator, choose_form, component, components_leg, cones, direct_leg, leg_damping
from .limits import (
    AREA_RANGE,
    DIAMETER_RANGE,
    MAX_ATTRIBUTE_CHARS,
    MAX_ATTRIBUTES,
    MAX_LENGTH,
    MAX_XML_DEPTH,
    MODULUS_RANGE,
    STRENGTH_RANGE,
)
from .quantities import parse_quantity
from .spec import (
    CLOSURE_TYPES,
    ClosureSpec,
    LimbSpec,
    MaterialSpec,
    ModelExtension,
    PlatformSpec,
    Point,
    SectionSpec,
)


def parse_xml(text: str, source: str) -> Element:
    """Parse XML text safely and within the size limits, and return its root element.

    No entity declarations, external entities or network access; the parse stops
    at the first element nested too deep, with too many attributes or too long a
    value (:mod:`.limits`). URDF, SDF and MJCF files all go through it.

    Raises:
        ModelFormatError: malformed XML, any entity declaration, or a limit passed.

    """
    return _parse_within_limits(text, source)


def parse_urdf_xml(text: str, source: str) -> Element:
    """Parse URDF text safely and return the ``<robot>`` element.

    Raises:
        ModelFormatError: malformed XML, any entity declaration, or a root that is
            not ``<robot>``.

    """
    return checked_urdf_root(parse_xml(text, source), source)


def checked_urdf_root(root: Element, source: str) -> Element:
    """``root`` when it is a ``<robot>`` whose numbers pass :func:`check_urdf_numbers`.

    For a tree already parsed (a replayed template's text, whose markup passed :func:`parse_xml`).

    Raises:
        ModelFormatError: another root element, or a number that is not finite or too large.

    """
    if root.tag != "robot":
        raise ModelFormatError(f"{source}: the root element must be <robot>, found <{quoted(root.tag, 40)[1:-1]}>")
    check_urdf_numbers(root, source)
    return root


def _parse_within_limits(text: str, source: str) -> Element:
    """The root element; the parse stops at the first element past a limit."""
    builder = _LimitedTreeBuilder(source)
    try:
        parser = SafeET.DefusedXMLParser(target=builder, forbid_dtd=False, forbid_entities=True, forbid_external=True)
        parser.feed(text)
        root = parser.close()
    except defusedxml.EntitiesForbidden as exc:
        raise ModelFormatError(f"{source}: entity declarations are not allowed in a model file ({quoted(str(exc), 120)[1:-1]})") from exc
    except defusedxml.DefusedXmlException as exc:
        raise ModelFormatError(f"{source}: refused unsafe XML construct ({quoted(str(exc), 120)[1:-1]})") from exc
    except ParseError as exc:
        raise ModelFormatError(f"{source}: malformed XML: {quoted(str(exc), 160)[1:-1]}") from exc
    if not isinstance(root, Element):
        raise ModelFormatError(f"{source}: malformed XML: no element found")
    return root


class _LimitedTreeBuilder:
    """An ElementTree target that refuses an element nested too deep, with too many attributes or too long a value."""

    def __init__(self, source: str) -> None:
        self.source = source
        self.depth = 0
        self.builder = TreeBuilder()

    def start(self, tag: str, attrib: dict[str, str]) -> Element:
        self.depth += 1
        if self.depth > MAX_XML_DEPTH or len(attrib) > MAX_ATTRIBUTES or max(map(len, attrib.values()), default=0) > MAX_ATTRIBUTE_CHARS:
            self._refuse(tag, attrib)
        return self.builder.start(tag, attrib)

    def _refuse(self, tag: str, attrib: dict[str, str]) -> None:
        where = f"<{quoted(tag, 40)[1:-1]}>"
        if self.depth > MAX_XML_DEPTH:
            raise ModelFormatError(
                f"{self.source}: elements nested deeper than {MAX_XML_DEPTH} levels (the limit of a model file) at {where}"
            )
        if len(attrib) > MAX_ATTRIBUTES:
            raise ModelFormatError(
                f"{self.source}: {where} has {len(attrib)} attributes, more than {MAX_ATTRIBUTES} (the limit of a model file)"
            )
        for name, value in attrib.items():
            if len(value) > MAX_ATTRIBUTE_CHARS:
                raise ModelFormatError(
                    f"{self.source}: {where}: attribute {quoted(name, 40)[1:-1]} is {len(value)} characters long, "
                    f"more than {MAX_ATTRIBUTE_CHARS} (the limit of a model file)"
                )

    def end(self, tag: str) -> Element:
        self.depth -= 1
        return self.builder.end(tag)

    def data(self, data: str) -> None:
        self.builder.data(data)

    def close(self) -> Element:
        return self.builder.close()


_URDF_NUMBERS: dict[str, tuple[tuple[str, int, float], ...]] = {
    "origin": (("xyz", 3, MAX_LENGTH), ("rpy", 3, MAX_LENGTH)),
    "axis": (("xyz", 3, MAX_LENGTH),),
    "limit": (("lower", 1, math.inf), ("upper", 1, math.inf), ("effort", 1, math.inf), ("velocity", 1, math.inf)),
    "mass": (("value", 1, math.inf),),
    "inertia": tuple((key, 1, math.inf) for key in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")),
    "box": (("size", 3, MAX_LENGTH),),
    "cylinder": (("radius", 1, MAX_LENGTH), ("length", 1, MAX_LENGTH)),
    "sphere": (("radius", 1, MAX_LENGTH),),
}
"""URDF element -> (attribute, count, largest size) of the numbers it holds that urdfdom reads (infinite: any finite number)."""

_LARGEST_FLOAT = 1.7976931348623157e308
"""The largest finite float64: a bound that only infinity and NaN fail."""

SMALLEST_AXIS = 1e-9
"""Shortest joint axis vector accepted (urdfdom and Pinocchio normalise it)."""


def check_urdf_numbers(robot: Element, source: str) -> None:
    """Refuse URDF numbers that parse but are not finite, too large, or a joint axis of zero length.

    Text that is not a number is left to urdfdom, which refuses it with its own message.
    """
    for element in robot.iter():
        spec = _URDF_NUMBERS.get(element.tag) if isinstance(element.tag, str) else None
        if spec is None:
            continue
        for attribute, count, size in spec:
            largest = size if size < math.inf else _LARGEST_FLOAT
            text = element.get(attribute)
            if text is None:
                continue
            try:
                values = [float(part) for part in text.split()]
            except ValueError:
                continue
            if not all(-largest <= v <= largest for v in values):  # NaN and infinity fail both comparisons
                bound = " and at most 1e+06 in size (the file's unit)" if largest == MAX_LENGTH else ""
                raise ModelFormatError(f"{source}: <{element.tag} {attribute}={quoted(text)}>: the numbers must be finite{bound}")
            if element.tag == "axis" and len(values) == count and math.hypot(*values) < SMALLEST_AXIS:
                raise ModelFormatError(f"{source}: <{element.tag} {attribute}={quoted(text)}>: a joint axis must have a non-zero direction")


EXTENSION_TAGS = ("loop_closure", "limb", "platform", "joint_axes")


def has_extension(robot: Element) -> bool:
    """True when ``<robot>`` holds any parastiff extension element."""
    return any(robot.find(tag) is not None for tag in EXTENSION_TAGS)


def read_extension(robot: Element, source: str) -> ModelExtension:
    """Read ``<loop_closure>``, ``<limb>``, ``<platform>`` and ``<joint_axes>`` under ``<robot>``."""
    closures = tuple(_read_closure(el, source) for el in robot.findall("loop_closure"))
    limbs = tuple(_read_limb(el, source) for el in robot.findall("limb"))
    platforms = robot.findall("platform")
    if len(platforms) != 1:
        raise ModelFormatError(f"{source}: expected exactly one <platform link=... xyz=...> element, found {len(platforms)}")
    platform_el = platforms[0]
    platform = PlatformSpec(
        link=_required(platform_el, "link", source, "<platform>"),
        point=_xyz(platform_el, source, "<platform>"),
    )
    tolerance = None
    axes = robot.findall("joint_axes")
    if len(axes) > 1:
        raise ModelFormatError(f"{source}: expected at most one <joint_axes tolerance=...> element, found {len(axes)}")
    if axes:
        tolerance = _number(axes[0], "tolerance", source, "<joint_axes>", required=True)
        if tolerance is None or not tolerance > 0 or tolerance == float("inf"):
            raise ModelFormatError(f"{source}: <joint_axes>: attribute 'tolerance' must be a positive distance [m], got {tolerance!r}")
        if tolerance > MAX_LENGTH:
            raise ModelFormatError(f"{source}: <joint_axes>: attribute 'tolerance' must be at most {MAX_LENGTH:g} [m], got {tolerance!r}")
    return ModelExtension(closures=closures, limbs=limbs, platform=platform, axis_tolerance=tolerance)


def _read_closure(el: Element, source: str) -> ClosureSpec:
    name = _required(el, "name", source, "<loop_closure>")
    where = f"<loop_closure name={quoted(name, 40)}>"
    kind = el.get("type", "spherical")
    if kind not in CLOSURE_TYPES:
        raise ModelFormatError(f"{source}: {where}: attribute 'type' is {quoted(kind)}, expected one of {', '.join(CLOSURE_TYPES)}")
    ends = []
    for tag in ("link1", "link2"):
        child = el.find(tag)
        if child is None:
            raise ModelFormatError(f"{source}: {where}: missing child element <{tag} link=... xyz=...>")
        if kind == "spherical" and child.get("rpy") is not None:
            raise ModelFormatError(f"{source}: {where} <{tag}>: attribute 'rpy' is read only with type=\"fixed\"")
        given = tag == "link1" or child.get("xyz") is not None
        xyz = _xyz(child, source, f"{where} <{tag}>") if given else None
        rpy = _xyz(child, source, f"{where} <{tag}>", "rpy") if child.get("rpy") is not None else None
        ends.append((_required(child, "link", source, f"{where} <{tag}>"), xyz, rpy))
    point1 = ends[0][1]
    assert point1 is not None
    return ClosureSpec(
        name=name,
        type=kind,
        link1=ends[0][0],
        point1=point1,
        link2=ends[1][0],
        point2=ends[1][1],
        rpy1=ends[0][2],
        rpy2=ends[1][2],
        where=where,
    )


def _read_limb(el: Element, source: str) -> LimbSpec:
    name = _required(el, "name", source, "<limb>")
    where = f"<limb name={quoted(name, 40)}>"
    carries = el.get("carries_platform", "false").strip().lower()
    if carries not in ("true", "false"):
        raise ModelFormatError(f"{source}: {where}: attribute 'carries_platform' must be true or false, got {quoted(carries)}")
    closure = el.get("closure")
    if carries == "true" and closure is not None:
        raise ModelFormatError(f"{source}: {where}: a limb that carries the platform has no 'closure' attribute")
    if carries == "false" and closure is None:
        raise ModelFormatError(f"{source}: {where}: missing attribute 'closure' (or carries_platform=\"true\")")
    children = [child for child in el if isinstance(child.tag, str)]
    unknown = [child.tag for child in children if child.tag not in LIMB_CHILDREN]
    if unknown:
        raise ModelFormatError(
            f"{source}: {where}: unknown child element <{quoted(unknown[0], 40)[1:-1]}>; a limb holds {', '.join(f'<{t}>' for t in LIMB_CHILDREN)}"
        )
    damping = _damping(el, source, where)
    children = [child for child in children if child.tag != "damping"]
    material = section = None
    leg = None
    try:
        form = choose_form(
            {
                "stiffness": el.find("stiffness") is not None,
                "material": el.find("material") is not None or el.find("section") is not None,
                "components": any(child.tag in COMPONENT_KINDS for child in children),
            },
            XML_FORMS,
        )
        if form == "stiffness":
            leg = _direct(el, children, source, where)
        elif form == "components":
            leg = components_leg([_component(child, where) for child in children])
        else:
            material, section = _rod(el, source, where)
    except InvalidInputError as exc:
        raise ModelFormatError(f"{source}: {where}: {exc}") from exc
    try:
        ranges: dict[str, Any] = {**cones(el.attrib, "attribute "), **actuator(el.attrib, "attribute ")}
        if damping is not None:
            ranges["damping"] = damping
    except InvalidInputError as exc:
        raise ModelFormatError(f"{source}: {where}: {exc}") from exc
    try:
        return LimbSpec(
            name=name,
            closure=closure,
            carries_platform=carries == "true",
            material=material,
            section=section,
            where=where,
            leg=leg,  # type: ignore[arg-type]  # None: the rod of material and section
            form=form,
            **ranges,
        )
    except InvalidInputError as exc:
        raise ModelFormatError(f"{source}: {exc}") from exc


LIMB_CHILDREN = ("material", "section", "stiffness", *COMPONENT_KINDS, "damping")
"""The child elements a ``<limb>`` may hold."""

XML_FORMS = {
    "stiffness": '<stiffness axial="..."/> [N/m]',
    "material": "<material> + <section>",
    "components": "components in series (<segment>, <spring>, <joint>)",
}
"""How the URDF extension writes each of a limb's three descriptions, for messages."""


def _damping(el: Element, source: str, where: str) -> float | None:
    """The leg's axial damping of ``<damping axial="..."/>`` [N s/m], or None without one."""
    elements = el.findall("damping")
    if not elements:
        return None
    if len(elements) > 1 or set(elements[0].attrib) != {"axial"}:
        raise ModelFormatError(f'{source}: {where}: a limb holds at most one <damping axial="..."/> [N s/m], its one attribute axial')
    try:
        return leg_damping(elements[0].get("axial"), "<damping> axial")
    except InvalidInputError as exc:
        raise ModelFormatError(f"{source}: {where}: {exc}") from exc


def _direct(el: Element, children: list[Element], source: str, where: str) -> LegModel:
    elements = el.findall("stiffness")
    if len(elements) > 1 or len(children) != 1:
        raise ModelFormatError(
            f'{source}: {where}: a limb given by its stiffness holds exactly one <stiffness axial="..."/> and nothing else'
        )
    stiffness = elements[0]
    unknown = [a for a in stiffness.attrib if a != "axial"]
    if unknown or stiffness.get("axial") is None:
        raise ModelFormatError(f'{source}: {where} <stiffness>: give the one attribute axial="..." [N/m]')
    return direct_leg(stiffness.get("axial"), "<stiffness>")


def _component(child: Element, where: str) -> Component:
    name = child.get("name")
    what = f"<{child.tag}" + (f" name={quoted(name, 40)}>" if name is not None else ">")
    return component(child.tag, dict(child.attrib), what)


def _rod(el: Element, source: str, where: str) -> tuple[MaterialSpec, SectionSpec]:
    material_el = el.find("material")
    section_el = el.find("section")
    if material_el is None:
        raise ModelFormatError(f'{source}: {where}: missing child element <material young="..." shear="..."/>')
    if section_el is None:
        raise ModelFormatError(f'{source}: {where}: missing child element <section diameter="..."/> or <section area="..."/>')
    young = _number(material_el, "young", source, f"{where} <material>", required=True, bounds=MODULUS_RANGE, dimension="modulus")
    shear = _number(material_el, "shear", source, f"{where} <material>", required=False, bounds=MODULUS_RANGE, dimension="modulus")
    strength = _number(
        material_el, "yield_strength", source, f"{where} <material>", required=False, bounds=STRENGTH_RANGE, dimension="stress"
    )
    material = MaterialSpec(young=young, shear=shear, yield_strength=strength)  # type: ignore[arg-type]
    return material, _section(section_el, source, f"{where} <section>")


def _section(el: Element, source: str, where: str) -> SectionSpec:
    diameter = _number(el, "diameter", source, where, required=False, bounds=DIAMETER_RANGE, dimension="length")
    area = _number(el, "area", source, where, required=False, bounds=AREA_RANGE, dimension="area")
    if (diameter is None) == (area is None):
        raise ModelFormatError(f"{source}: {where}: give exactly one of the attributes 'diameter' [m] or 'area' [m^2]")
    if diameter is not None:
        return SectionSpec.solid_circle(diameter)
    assert area is not None
    return SectionSpec(area=area)


def _required(el: Element, attribute: str, source: str, where: str) -> str:
    value = el.get(attribute)
    if value is None or not value.strip():
        raise ModelFormatError(f"{source}: {where}: missing attribute '{attribute}'")
    return value.strip()


def _number(
    el: Element,
    attribute: str,
    source: str,
    where: str,
    *,
    required: bool,
    bounds: tuple[float, float] | None = None,
    dimension: str | None = None,
) -> float | None:
    """An attribute's number; with ``dimension`` (a key of :data:`.quantities.UNITS`) also a quantity such as "210 GPa"."""
    text = el.get(attribute)
    if text is None:
        if required:
            raise ModelFormatError(f"{source}: {where}: missing attribute '{attribute}' (a positive number, SI)")
        return None
    try:
        number = float(text) if dimension is None else parse_quantity(text, dimension, f"attribute '{attribute}'")
    except ValueError as exc:
        if isinstance(exc, InvalidInputError):
            raise ModelFormatError(f"{source}: {where}: {exc}") from exc
        raise ModelFormatError(f"{source}: {where}: attribute '{attribute}' must be a number, got {quoted(text)}") from exc
    if (
        bounds is not None and math.isfinite(number) and number > 0 and not bounds[0] <= number <= bounds[1]
    ):  # the records refuse the others
        raise ModelFormatError(
            f"{source}: {where}: attribute '{attribute}' must be between {bounds[0]:g} and {bounds[1]:g} (SI), got {quoted(text)}"
        )
    return number


def _xyz(el: Element, source: str, where: str, attribute: str = "xyz") -> Point:
    text = el.get(attribute, "0 0 0")
    parts = text.split()
    try:
        values = [float(p) for p in parts]
    except ValueError:
        values = []
    if len(values) != 3 or not all(math.isfinite(v) and abs(v) <= MAX_LENGTH for v in values):
        unit = "[m]" if attribute == "xyz" else "[rad]"
        raise ModelFormatError(
            f"{source}: {where}: attribute '{attribute}' must be three finite numbers {unit} of at most {MAX_LENGTH:g} in size, got {quoted(text)}"
        )
    return (values[0], values[1], values[2])
