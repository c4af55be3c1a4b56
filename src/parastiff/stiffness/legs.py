"""The leg as it is built: components in series from the base joint to the platform joint.

A leg is an ordered tuple of components, base end first:

- :class:`Segment`: a straight piece of uniform section (tube, rod, solid bar) with a
  fixed length, or a *variable* one (the piston rod) whose length is whatever the
  leg length leaves after the fixed segments: L_var = L - sum of fixed lengths;
- :class:`Spring`: an axial stiffness (ball screw, nut, bearing, load cell,
  actuator, or a datasheet's whole-leg figure);
- :class:`JointCompliance`: the compliance of the base or platform joint (axial
  and shear stiffness of its body; bending and torsion stiffness for a flexure,
  which take the joint's ideal rotational freedoms away).

Every limb description maps onto one: material + section is one variable segment
that spans the whole leg (the paper's uniform rod, C = L / (E A), eq. 5); a direct
stiffness k is one spring (C = 1/k, whatever the stroke). Along the leg axis the
components are in series, so the axial compliance is the sum of theirs (eq. 5
generalised) and is affine in the leg length: C(L) = alpha + beta L.
SI units: m, N, Pa, N/m, N m/rad.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..errors import InvalidInputError

JOINT_ENDS = ("base", "platform")
"""Where a joint component sits: at the base joint (A) or at the platform joint (B)."""


def _positive(value: float | None, what: str) -> None:
    if value is None:
        return
    if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0.0):
        raise InvalidInputError(f"{what} must be a positive finite number, got {value!r}")


@dataclass(frozen=True)
class Segment:
    """A straight piece of uniform section.

    Attributes:
        name: the component's name in its leg (for tables and messages).
        young: Young's modulus E [Pa].
        area: cross-section area A [m^2].
        shear: shear modulus G [Pa], or None when unknown.
        second_moment: second moment of area I [m^4] (bending), or None.
        torsion_constant: torsion constant J [m^4], or None.
        length: fixed length [m]; None for the variable segment (the rest of the leg).
        outer_diameter: outer diameter [m] when the section is circular (stress, buckling), or None.
        inner_diameter: inner diameter [m] of a tube (0 for a solid bar), or None.
        yield_strength: the material's yield strength sigma_y [Pa] (strength check), or None.

    """

    name: str
    young: float
    area: float
    shear: float | None = None
    second_moment: float | None = None
    torsion_constant: float | None = None
    length: float | None = None
    outer_diameter: float | None = None
    inner_diameter: float | None = None
    yield_strength: float | None = None

    def __post_init__(self) -> None:
        what = f"segment {self.name!r}"
        _positive(self.young, f"{what}: young")
        _positive(self.yield_strength, f"{what}: yield strength")
        _positive(self.area, f"{what}: area")
        _positive(self.shear, f"{what}: shear")
        _positive(self.second_moment, f"{what}: second moment I")
        _positive(self.torsion_constant, f"{what}: torsion constant J")
        _positive(self.length, f"{what}: length")
        _positive(self.outer_diameter, f"{what}: outer diameter")
        if self.inner_diameter is not None:
            if not (math.isfinite(self.inner_diameter) and 0.0 <= self.inner_diameter):
                raise InvalidInputError(f"{what}: inner diameter must be 0 or more, got {self.inner_diameter!r}")
            if self.outer_diameter is not None and self.inner_diameter >= self.outer_diameter:
                raise InvalidInputError(
                    f"{what}: inner diameter {self.inner_diameter!r} m must be smaller than the outer diameter {self.outer_diameter!r} m"
                )

    @property
    def variable(self) -> bool:
        """True for the segment whose length follows the stroke."""
        return self.length is None

    @classmethod
    def tube(
        cls,
        name: str,
        outer_diameter: float,
        inner_diameter: float,
        young: float,
        shear: float | None = None,
        length: float | None = None,
        yield_strength: float | None = None,
    ) -> Segment:
        """Circular tube of outer diameter D and inner diameter d [m] (d = 0: solid bar), E and G [Pa].

        A = pi (D^2 - d^2) / 4, I = pi (D^4 - d^4) / 64, J = pi (D^4 - d^4) / 32.
        """
        _positive(outer_diameter, f"segment {name!r}: outer diameter")
        if not (math.isfinite(inner_diameter) and 0.0 <= inner_diameter < outer_diameter):
            raise InvalidInputError(
                f"segment {name!r}: inner diameter must be 0 or more and below the outer diameter {outer_diameter!r} m, "
                f"got {inner_diameter!r}"
            )
        d4 = outer_diameter**4 - inner_diameter**4
        return cls(
            name=name,
            young=young,
            area=math.pi * (outer_diameter**2 - inner_diameter**2) / 4.0,
            shear=shear,
            second_moment=math.pi * d4 / 64.0,
            torsion_constant=math.pi * d4 / 32.0,
            length=length,
            outer_diameter=outer_diameter,
            inner_diameter=inner_diameter,
            yield_strength=yield_strength,
        )


@dataclass(frozen=True)
class Spring:
    """An axial spring in series with the leg: stiffness ``axial`` [N/m]."""

    name: str
    axial: float

    def __post_init__(self) -> None:
        _positive(self.axial, f"spring {self.name!r}: axial stiffness")


@dataclass(frozen=True)
class JointCompliance:
    """The compliance of the base or platform joint of a leg.

    Attributes:
        name: the component's name in its leg.
        end: "base" (at A) or "platform" (at B).
        axial: stiffness along the leg axis [N/m]; None: rigid.
        shear: stiffness across the leg axis [N/m]; None: rigid.
        bending: rotational stiffness about axes across the leg [N m/rad]; None: the
            joint's ideal rotational freedoms stay free (and its constrained rotations rigid).
        torsion: rotational stiffness about the leg axis [N m/rad]; None: as for bending.

    """

    name: str
    end: str
    axial: float | None = None
    shear: float | None = None
    bending: float | None = None
    torsion: float | None = None

    def __post_init__(self) -> None:
        what = f"joint {self.name!r}"
        if self.end not in JOINT_ENDS:
            raise InvalidInputError(f"{what}: end must be one of base, platform, got {self.end!r}")
        _positive(self.axial, f"{what}: axial stiffness")
        _positive(self.shear, f"{what}: shear stiffness")
        _positive(self.bending, f"{what}: bending stiffness")
        _positive(self.torsion, f"{what}: torsion stiffness")

    @property
    def rotational(self) -> bool:
        """True for a flexure: a bending or torsion stiffness is given."""
        return self.bending is not None or self.torsion is not None


Component = Segment | Spring | JointCompliance


@dataclass(frozen=True)
class LegModel:
    """A leg's components in series, base end first.

    At most one segment is variable; names are unique; at most one joint
    component per end.
    """

    components: tuple[Component, ...]

    def __post_init__(self) -> None:
        if not self.components:
            raise InvalidInputError("a leg needs at least one component")
        names = [c.name for c in self.components]
        repeated = sorted({n for n in names if names.count(n) > 1})
        if repeated:
            raise InvalidInputError(f"leg component names must be unique; repeated: {', '.join(repeated)}")
        variable = [c.name for c in self.components if isinstance(c, Segment) and c.variable]
        if len(variable) > 1:
            raise InvalidInputError(f"a leg has at most one variable segment (the rest of the leg), found {', '.join(variable)}")
        for end in JOINT_ENDS:
            joints = [c.name for c in self.components if isinstance(c, JointCompliance) and c.end == end]
            if len(joints) > 1:
                raise InvalidInputError(f"a leg has at most one joint component at its {end} end, found {', '.join(joints)}")

    @classmethod
    def uniform_rod(
        cls,
        young: float,
        area: float,
        shear: float | None = None,
        second_moment: float | None = None,
        torsion_constant: float | None = None,
        diameter: float | None = None,
        yield_strength: float | None = None,
    ) -> LegModel:
        """The paper's limb: one variable segment "rod" spanning the whole leg (C = L / (E A)); sigma_y [Pa] or None."""
        return cls(
            (
                Segment(
                    "rod",
                    young=young,
                    area=area,
                    shear=shear,
                    second_moment=second_moment,
                    torsion_constant=torsion_constant,
                    outer_diameter=diameter,
                    inner_diameter=None if diameter is None else 0.0,
                    yield_strength=yield_strength,
                ),
            )
        )

    @classmethod
    def direct(cls, axial: float) -> LegModel:
        """A leg given by its axial stiffness [N/m] alone (a datasheet figure): one spring "leg"."""
        return cls((Spring("leg", axial),))

    @property
    def fixed_length(self) -> float:
        """Sum of the fixed segments' lengths [m]."""
        return sum(c.length for c in self.components if isinstance(c, Segment) and c.length is not None)

    @property
    def variable_segment(self) -> Segment | None:
        """The segment whose length follows the stroke, if any."""
        for c in self.components:
            if isinstance(c, Segment) and c.variable:
                return c
        return None

    @property
    def has_flexure(self) -> bool:
        """True when a joint component gives rotational stiffness (the leg then carries moments)."""
        return any(isinstance(c, JointCompliance) and c.rotational for c in self.components)

    def joint(self, end: str) -> JointCompliance | None:
        """The joint component at ``end`` ("base" or "platform"), or None (an ideal joint)."""
        for c in self.components:
            if isinstance(c, JointCompliance) and c.end == end:
                return c
        return None

    def segment_lengths(self, leg_length: float, leg: str = "leg") -> tuple[float, ...]:
        """Length [m] of every segment, in order, at leg length ``leg_length`` [m] (joint centre to joint centre).

        Raises:
            InvalidInputError: when the fixed segments are longer than the leg (the
                variable segment would have no length left, or the segments would overlap).

        """
        fixed = self.fixed_length
        rest = leg_length - fixed
        variable = self.variable_segment
        if rest < 0.0 or (variable is not None and rest <= 0.0):
            raise InvalidInputError(
                f"limb {leg}: its fixed segments are {fixed:.6g} m long, the leg only {leg_length:.6g} m"
                + (f"; segment {variable.name!r} would have no length left" if variable is not None else "")
            )
        return tuple((rest if c.length is None else c.length) for c in self.components if isinstance(c, Segment))

    def axial_affine(self) -> tuple[float, float]:
        """(alpha [m/N], beta [1/N]) with the axial compliance C(L) = alpha + beta L (components in series).

        alpha = sum of 1/k over springs and joints' axial stiffness + sum of l/(E A) over
        fixed segments - (sum of fixed lengths)/(E A) of the variable segment;
        beta = 1/(E A) of the variable segment (0 without one).
        """
        alpha = 0.0
        for c in self.components:
            if isinstance(c, Spring):
                alpha += 1.0 / c.axial
            elif isinstance(c, JointCompliance) and c.axial is not None:
                alpha += 1.0 / c.axial
            elif isinstance(c, Segment) and c.length is not None:
                alpha += c.length / (c.young * c.area)
        variable = self.variable_segment
        if variable is None:
            return alpha, 0.0
        beta = 1.0 / (variable.young * variable.area)
        return alpha - self.fixed_length * beta, beta

    def axial_compliances(self, leg_length: float, leg: str = "leg") -> tuple[float, ...]:
        """Each component's axial compliance [m/N] at leg length ``leg_length`` [m], in order (0 for a rigid one)."""
        lengths = iter(self.segment_lengths(leg_length, leg))
        out: list[float] = []
        for c in self.components:
            if isinstance(c, Segment):
                out.append(next(lengths) / (c.young * c.area))
            elif isinstance(c, Spring):
                out.append(1.0 / c.axial)
            else:
                out.append(0.0 if c.axial is None else 1.0 / c.axial)
        return tuple(out)


def segment_floor(leg: LegModel) -> float:
    """The largest leg length [m] that ``leg`` cannot take: a length L is possible when L > floor.

    With a variable segment the floor is the fixed segments' length (L at or below it
    leaves the variable segment no length); without one it is just below it (the
    fixed segments may fill the leg, not overrun it).
    """
    fixed = leg.fixed_length
    return fixed if leg.variable_segment is not None else math.nextafter(fixed, -math.inf)


def component_kind(c: Component) -> str:
    """The kind of a component: segment, spring or joint."""
    return "segment" if isinstance(c, Segment) else ("spring" if isinstance(c, Spring) else "joint")


def leg_component_record(c: Component) -> dict[str, object]:
    """A JSON-ready mapping of one component (SI; None for what is not given)."""
    record: dict[str, object] = {"kind": component_kind(c), "name": c.name}
    if isinstance(c, Segment):
        record.update(
            length=c.length,
            variable=c.variable,
            young=c.young,
            shear=c.shear,
            area=c.area,
            outer_diameter=c.outer_diameter,
            inner_diameter=c.inner_diameter,
            yield_strength=c.yield_strength,
        )
    elif isinstance(c, Spring):
        record["axial"] = c.axial
    else:
        record.update(end=c.end, axial=c.axial, shear=c.shear, bending=c.bending, torsion=c.torsion)
    return record


def axial_series(legs: tuple[LegModel, ...]) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """(alpha_i, beta_i) of every leg: C_i(L) = alpha_i + beta_i L [m/N] (see :meth:`LegModel.axial_affine`)."""
    pairs = [leg.axial_affine() for leg in legs]
    return tuple(p[0] for p in pairs), tuple(p[1] for p in pairs)


def series_compliance(leg: LegModel, length: float) -> float:
    """C [m/N] of ``leg`` at the length ``length`` [m]: its components in series, (a + b L) / n of :func:`stiffness_factors`.

    The form the batched kernels evaluate (L / (E A) for a uniform rod, paper eq. 5).
    """
    n, a, b = stiffness_factors(leg)
    return (a + b * length) / n


def stiffness_factors(leg: LegModel) -> tuple[float, float, float]:
    """(n, a, b) with the leg's axial stiffness k(L) = n / (a + b L) [N/m], the form the batched kernels evaluate.

    With a variable segment of axial rigidity E A: n = E A [N], b = 1 and
    a = E A alpha [m] (an equivalent extra length of it), so that the paper's uniform
    rod gives n / L = E A / L to the bit; without one: n = 1, a = alpha [m/N], b = 0.
    Equal to 1 / (alpha + beta L) (:meth:`LegModel.axial_affine`) up to rounding.
    """
    variable = leg.variable_segment
    if variable is None:
        return 1.0, leg.axial_affine()[0], 0.0
    rigidity = variable.young * variable.area
    others = 0.0
    for c in leg.components:
        if isinstance(c, Spring):
            others += 1.0 / c.axial
        elif isinstance(c, JointCompliance) and c.axial is not None:
            others += 1.0 / c.axial
        elif isinstance(c, Segment) and c.length is not None:
            others += c.length / (c.young * c.area)
    return rigidity, others * rigidity - leg.fixed_length, 1.0
