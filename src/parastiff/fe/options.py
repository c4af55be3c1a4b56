"""What the FE model holds: limb elements, platform model and joint compliance (frozen records, SI)."""

from __future__ import annotations

from dataclasses import dataclass, field

from ..errors import InvalidInputError
from ..validation import positive_number

ELEMENT_KINDS = ("beam", "truss")
"""Limb element families: ``beam`` = 3-D elastic beam-columns with end releases, ``truss`` = axial bars."""


@dataclass(frozen=True)
class RigidPlatform:
    """The platform as one rigid body: every platform joint node is a ``rigidLink('beam')`` slave of the reference node."""

    kind: str = field(default="rigid", init=False)


@dataclass(frozen=True)
class ShellPlatform:
    """The platform as an elastic plate of ``thickness`` [m] meshed with ShellMITC4 quadrilaterals.

    The plate is the polygon through the platform joint centres (the paper's
    semi-regular hexagon), in their plane. The wrench enters through a rigid hub of
    radius ``hub_radius`` [m] about the reference point (a tool flange), tied to the
    plate's inner ring by ``rigidLink('beam')``. Each joint is fastened to the plate
    over a rigid pad of radius ``pad_radius`` [m] (its housing): every plate node
    within that distance of the joint centre is a ``rigidLink('beam')`` slave of the
    joint node. (A point force on a Reissner-Mindlin plate has no finite deflection,
    so without pads the result would grow without bound as the mesh is refined.)

    Attributes:
        thickness: plate thickness h [m].
        young: Young's modulus [Pa] (default steel, 210 GPa as Table 1).
        poisson: Poisson's ratio [-] (default 0.3125 = E / 2G - 1 with Table 1's G).
        hub_radius: radius of the rigid loading hub [m].
        pad_radius: radius of the rigid joint pads [m].
        rings: element rows from the hub to the rim.
        divisions: elements along each polygon side.

    """

    thickness: float
    young: float = 210e9
    poisson: float = 210e9 / (2 * 80e9) - 1.0
    hub_radius: float = 0.02
    pad_radius: float = 0.02
    rings: int = 8
    divisions: int = 6
    kind: str = field(default="shell", init=False)

    def __post_init__(self) -> None:
        positive_number(self.thickness, "shell platform thickness")
        positive_number(self.young, "shell platform Young's modulus")
        positive_number(self.hub_radius, "shell platform hub radius")
        positive_number(self.pad_radius, "shell platform joint pad radius")
        if not 0.0 <= self.poisson < 0.5:
            raise InvalidInputError(f"shell platform Poisson's ratio must be in [0, 0.5), got {self.poisson}")
        if self.rings < 1 or self.divisions < 1:
            raise InvalidInputError(f"shell platform mesh needs rings >= 1 and divisions >= 1, got {self.rings}, {self.divisions}")


@dataclass(frozen=True)
class FramePlatform:
    """The platform as a frame of solid round steel beams of ``diameter`` [m].

    Spokes run from the reference point to every platform joint centre and a rim
    joins consecutive joint centres; all connections are rigid.

    Attributes:
        diameter: beam diameter [m].
        young: Young's modulus [Pa].
        shear: shear modulus [Pa].

    """

    diameter: float
    young: float = 210e9
    shear: float = 80e9
    kind: str = field(default="frame", init=False)

    def __post_init__(self) -> None:
        positive_number(self.diameter, "frame platform beam diameter")
        positive_number(self.young, "frame platform Young's modulus")
        positive_number(self.shear, "frame platform shear modulus")


Platform = RigidPlatform | ShellPlatform | FramePlatform


@dataclass(frozen=True)
class FEOptions:
    """Options of the FE model of a configuration.

    Attributes:
        element: "beam" (elasticBeamColumn, moments released at the platform end, the
            base node free to rotate: both joints ideal) or "truss" (one Truss bar a limb).
        elements_per_limb: beam elements along each limb (beam only).
        platform: :class:`RigidPlatform` (the analytic model's assumption),
            :class:`ShellPlatform` or :class:`FramePlatform`.
        joint_stiffness: translational stiffness k_j [N/m] of every joint (isotropic),
            or None for ideal joints. Each limb then has two springs in series with its
            rod; for a two-force rod only their axial parts work, adding 2/k_j [m/N]
            to the limb compliance.

    """

    element: str = "beam"
    elements_per_limb: int = 1
    platform: Platform = field(default_factory=RigidPlatform)
    joint_stiffness: float | None = None

    def __post_init__(self) -> None:
        if self.element not in ELEMENT_KINDS:
            raise InvalidInputError(f"FE limb element {self.element!r} is unknown; use one of {', '.join(ELEMENT_KINDS)}")
        if self.elements_per_limb < 1:
            raise InvalidInputError(f"elements per limb must be >= 1, got {self.elements_per_limb}")
        if self.element == "truss" and self.elements_per_limb != 1:
            raise InvalidInputError(
                "a truss limb is one bar (collinear bars leave their middle nodes unrestrained); use element='beam' to subdivide"
            )
        if self.joint_stiffness is not None:
            positive_number(self.joint_stiffness, "joint stiffness")

    @property
    def ideal(self) -> bool:
        """Whether the model makes the analytic model's assumptions (rigid platform, ideal joints)."""
        return isinstance(self.platform, RigidPlatform) and self.joint_stiffness is None

    def describe(self) -> str:
        """One line naming the model's parts."""
        limb = f"{self.element}" + (f" x{self.elements_per_limb}" if self.elements_per_limb > 1 else "")
        if isinstance(self.platform, ShellPlatform):
            plat = f"shell plate h={self.platform.thickness * 1e3:g} mm"
        elif isinstance(self.platform, FramePlatform):
            plat = f"beam frame d={self.platform.diameter * 1e3:g} mm"
        else:
            plat = "rigid platform"
        joints = "ideal joints" if self.joint_stiffness is None else f"joints k_j={self.joint_stiffness:.3g} N/m"
        return f"limbs: {limb}; {plat}; {joints}"
