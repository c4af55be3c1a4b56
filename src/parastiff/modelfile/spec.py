"""What the model-file extension says: closures, limbs and the platform reference.

These records are what the XML elements (``<loop_closure>``, ``<limb>``,
``<platform>``) and the TOML sidecar both parse into. SI units throughout.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import InvalidInputError

Point = tuple[float, float, float]

CLOSURE_TYPES = ("spherical",)


@dataclass(frozen=True)
class ClosureSpec:
    """A loop closure: ``point1`` in ``link1``'s frame coincides with ``point2`` in ``link2``'s [m]."""

    name: str
    type: str
    link1: str
    point1: Point
    link2: str
    point2: Point


@dataclass(frozen=True)
class MaterialSpec:
    """Isotropic elastic material: Young's modulus and shear modulus [Pa]."""

    young: float
    shear: float | None = None

    def __post_init__(self) -> None:
        _require_positive(self.young, "<material> young")
        if self.shear is not None:
            _require_positive(self.shear, "<material> shear")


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
    """A limb: closed by ``closure``, or carrying the platform at the end of its tree path."""

    name: str
    closure: str | None
    carries_platform: bool
    material: MaterialSpec
    section: SectionSpec


@dataclass(frozen=True)
class PlatformSpec:
    """The platform link and the reference point of D and W in its frame [m]."""

    link: str
    point: Point = (0.0, 0.0, 0.0)


@dataclass(frozen=True)
class ModelExtension:
    """Everything the extension adds to a plain URDF tree."""

    closures: tuple[ClosureSpec, ...]
    limbs: tuple[LimbSpec, ...]
    platform: PlatformSpec

    def closure(self, name: str) -> ClosureSpec:
        """Return the closure called ``name``."""
        for closure in self.closures:
            if closure.name == name:
                return closure
        raise KeyError(name)


def _require_positive(value: float, what: str) -> None:
    if not (isinstance(value, (int, float)) and np.isfinite(value) and value > 0):
        raise InvalidInputError(f"{what} must be a positive finite number [SI], got {value!r}")
