"""What the model-file extension says: closures, limbs and the platform reference.

These records are what the XML elements (``<loop_closure>``, ``<limb>``,
``<platform>``) and the TOML sidecar both parse into. SI units throughout.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ..errors import InvalidInputError
from ..stiffness.legs import LegModel
from ..validation import listed, quoted

Point = tuple[float, float, float]

CLOSURE_TYPES = ("spherical", "fixed")
"""spherical: a 3-D point constraint (the limb's platform S joint); fixed: a 6-D weld of two frames
(the loop cut where a CAD export bolts the leg's last link to the platform)."""

LENGTH_UNITS = {"m": 1.0, "mm": 1e-3}
"""Units a model file's lengths may be written in, and their size in metres."""

DEFAULT_AXIS_TOLERANCE = 1e-5
"""Joint axes meet when they miss each other by at most this times the largest joint-origin distance from the base origin."""


@dataclass(frozen=True)
class ClosureSpec:
    """A loop closure: ``point1`` in ``link1``'s frame coincides with ``point2`` in ``link2``'s [m].

    A ``fixed`` closure also makes the frames ``rpy1`` (in link1) and ``rpy2`` (in
    link2) coincide [rad]. ``point2`` None (and, for a fixed closure, the four
    offsets None) means: as the two links sit in the assembly configuration.
    ``where`` names the closure as its file wrote it, for messages.
    """

    name: str
    type: str
    link1: str
    point1: Point
    link2: str
    point2: Point | None
    rpy1: Point | None = None
    rpy2: Point | None = None
    where: str = ""

    @property
    def label(self) -> str:
        """How the file that defined the closure names it."""
        return self.where or f'<loop_closure name="{self.name}">'


@dataclass(frozen=True)
class MaterialSpec:
    """Isotropic elastic material: Young's modulus, shear modulus and, optionally, yield strength [Pa]."""

    young: float
    shear: float | None = None
    yield_strength: float | None = None

    def __post_init__(self) -> None:
        _require_positive(self.young, "<material> young")
        if self.shear is not None:
            _require_positive(self.shear, "<material> shear")
        if self.yield_strength is not None:
            _require_positive(self.yield_strength, "<material> yield_strength")


@dataclass(frozen=True)
class SectionSpec:
    """Rod cross-section: area [m^2], second moment [m^4], torsion constant [m^4].

    Only the area enters the axial compliance of a US/UPS limb; the moments, known
    for a solid circular section, are kept for limb models with bending.
    """

    area: float
    second_moment: float | None = None
    torsion_constant: float | None = None
    diameter: float | None = None

    def __post_init__(self) -> None:
        _require_positive(self.area, "<section> area")

    @classmethod
    def solid_circle(cls, diameter: float) -> SectionSpec:
        """Solid circular section of ``diameter`` [m]: A = pi d^2/4, I = pi d^4/64, J = pi d^4/32."""
        _require_positive(diameter, "<section> diameter")
        return cls(
            area=math.pi * diameter**2 / 4.0,
            second_moment=math.pi * diameter**4 / 64.0,
            torsion_constant=math.pi * diameter**4 / 32.0,
            diameter=diameter,
        )


@dataclass(frozen=True)
class LimbSpec:
    """A limb: closed by ``closure``, or carrying the platform at the end of its tree path.

    Attributes:
        material, section: the uniform rod of a limb described by material + section
            (``form`` "material"), else None.
        where: names the limb as its file wrote it, for messages.
        leg: the leg's components in series (:class:`~parastiff.stiffness.legs.LegModel`);
            left out, the uniform rod of ``material`` and ``section``.
        form: how the file described it: "stiffness" (direct axial stiffness),
            "material" (material + section) or "components".
        base_cone, platform_cone: the angular range of the joint at that end [rad], the largest
            angle between the leg and the joint's neutral axis (the leg's direction at home);
            None: unlimited (:mod:`parastiff.batch.joint_ranges`).
        actuated: the name of the limb's actuated joint, or None (its one prismatic joint;
            without one, a lone revolute at the base, a crank).
        actuator_stiffness: a revolute actuator's stiffness [N m/rad] (a crank's motor and
            gearbox), in series with the leg's rod through the transmission; None for a slide.
        damping: the leg's axial viscous damping [N s/m] along its actuator (the dynamic
            compliance's C, :mod:`parastiff.modes.frf`), or None (none given: undamped).

    """

    name: str
    closure: str | None
    carries_platform: bool
    material: MaterialSpec | None
    section: SectionSpec | None
    where: str = ""
    leg: LegModel = None  # type: ignore[assignment]  # filled in by __post_init__ when left out
    form: str = "material"
    base_cone: float | None = None
    platform_cone: float | None = None
    actuated: str | None = None
    actuator_stiffness: float | None = None
    damping: float | None = None

    def __post_init__(self) -> None:
        for end in ("base_cone", "platform_cone"):
            value = getattr(self, end)
            if value is not None and not 0.0 < value <= math.pi:
                raise InvalidInputError(f"{self.label}: {end} must be an angle in (0, 180] deg, got {value:.6g} rad")
        if self.leg is None:
            if self.material is None or self.section is None:
                raise InvalidInputError(f"{self.label}: give a leg model, or a material and a section")
            leg = LegModel.uniform_rod(
                young=self.material.young,
                area=self.section.area,
                shear=self.material.shear,
                second_moment=self.section.second_moment,
                torsion_constant=self.section.torsion_constant,
                diameter=self.section.diameter,
                yield_strength=self.material.yield_strength,
            )
            object.__setattr__(self, "leg", leg)

    @property
    def label(self) -> str:
        """How the file that defined the limb names it."""
        return self.where or f'<limb name="{self.name}">'

    def closure_reference(self, closures: tuple[ClosureSpec, ...]) -> str:
        """The phrase naming this limb's closure attribute, in the file's own words, and what would be accepted."""
        from difflib import get_close_matches

        near = get_close_matches(str(self.closure), [c.name for c in closures], n=3, cutoff=0.6)
        names = f"nearest: {', '.join(near)}" if near else "closures: " + (listed(c.name for c in closures) or "none")
        if self.where.startswith("[[limb]]"):
            return f"{self.label}: closure = {quoted(self.closure, 40, chr(39))} is not a [[closure]] ({names})"
        return f"{self.label}: attribute closure names {quoted(self.closure, 40, chr(39))}, which is not a <loop_closure>; {names}"


@dataclass(frozen=True)
class PlatformSpec:
    """The platform link and the reference point of D and W in its frame [m].

    With ``create`` the model file has no platform link: one named ``link`` is
    added on a floating joint under the base, at ``home_xyz`` [m] / ``home_rpy``
    [rad] in the base frame.
    """

    link: str
    point: Point = (0.0, 0.0, 0.0)
    create: bool = False
    home_xyz: Point = (0.0, 0.0, 0.0)
    home_rpy: Point = (0.0, 0.0, 0.0)


@dataclass(frozen=True)
class ModelExtension:
    """Everything the extension adds to a plain URDF tree.

    Attributes:
        closures, limbs, platform: as the elements (or sidecar tables) say.
        unit: the length unit the URDF and the extension are written in ("m" or "mm").
        axis_tolerance: largest distance [m, in the file's unit] by which joint axes may
            miss each other and still meet, or None for the default
            (:data:`DEFAULT_AXIS_TOLERANCE` x the largest joint-origin distance).
        assembly: joint name -> value [rad or m] of the configuration the loops are
            assembled from (the others 0).
        source_format: "urdf" (extension elements) or "sidecar", for messages.
        sidecar: the sidecar file the tables came from (as messages show it), or None.

    """

    closures: tuple[ClosureSpec, ...]
    limbs: tuple[LimbSpec, ...]
    platform: PlatformSpec
    unit: str = "m"
    axis_tolerance: float | None = None
    assembly: tuple[tuple[str, float], ...] = ()
    source_format: str = "urdf"
    sidecar: str | None = None

    def defined_in(self, where: str, model_source: str) -> str:
        """The file an entry named ``where`` (its label) was written in: the sidecar for its tables, else the model."""
        return self.sidecar if self.sidecar is not None and where.startswith("[") else model_source

    def missing_link(self, model_source: str, where: str, key: str, link: str, links: Sequence[str]) -> str:
        """The message for ``key`` of the entry ``where`` naming ``link``, which the model (``links``) does not have.

        It names the file that holds the mistake (the sidecar for its tables), the entry and its key, and the
        links nearest the name (or the model's first links when none is near).
        """
        file, text = self.missing_link_parts(model_source, where, key, link, links)
        return f"{file}: {text}"

    def missing_link_parts(self, model_source: str, where: str, key: str, link: str, links: Sequence[str]) -> tuple[str, str]:
        """:meth:`missing_link` as (the file that holds the mistake, the rest of the message)."""
        from difflib import get_close_matches

        near = get_close_matches(link, list(links), n=3, cutoff=0.6)
        names = f"nearest: {', '.join(near)}" if near else f"links: {listed(links)}"
        shown = quoted(link, 40, "'")
        if self.sidecar is not None and where.startswith("["):
            return self.sidecar, f"{where}: {key} = {shown} is not a link of {model_source}; {names}"
        return model_source, f"{where} {key} names link {shown}, which is not in the URDF; {names}"

    def closure(self, name: str) -> ClosureSpec:
        """Return the closure called ``name``."""
        for closure in self.closures:
            if closure.name == name:
                return closure
        raise KeyError(name)


def _require_positive(value: float, what: str) -> None:
    if not (isinstance(value, (int, float)) and np.isfinite(value) and value > 0):
        raise InvalidInputError(f"{what} must be a positive finite number [SI], got {quoted(value)}")
