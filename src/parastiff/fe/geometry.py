"""The geometry and elastic data the FE model is built from, taken from a configuration (plain numpy)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from ..errors import InvalidInputError
from ..kinematics.joints import common_point
from ..stiffness.compliance import RodElasticity, rod_of
from ..stiffness.legs import LegModel, series_compliance

if TYPE_CHECKING:
    from ..kinematics import Configuration
    from ..kinematics.limb import Limb

Vector = NDArray[np.float64]


@dataclass(frozen=True)
class OffsetCardanChain:
    """An offset Cardan (2R-P-S) at the configuration, base frame: the joints' lines and the slide.

    Attributes:
        first_axis, first_point: the base revolute's unit axis and a point of it [m].
        second_axis, second_point: the second revolute's.
        slide: the slide's unit direction, towards the ball.
        stiffness: the slide's stiffness k [N/m] (the leg's components at |A B|, as the analytic model takes it).

    """

    first_axis: Vector
    first_point: Vector
    second_axis: Vector
    second_point: Vector
    slide: Vector
    stiffness: float


@dataclass(frozen=True)
class CrankChain:
    """A crank-driven leg (R-S-S) at the configuration, base frame.

    Attributes:
        axis, point: the crank's unit axis and a point of it [m].
        ball: the crank's ball S, where the rod starts [m].
        servo: the actuator's torsional stiffness k_theta [N m/rad].
        rod_stiffness: the rod's axial stiffness from S to B [N/m].

    """

    axis: Vector
    point: Vector
    ball: Vector
    servo: float
    rod_stiffness: float


@dataclass(frozen=True)
class LimbGeometry:
    """One limb for the FE model.

    Attributes:
        name: limb name.
        type: limb type (US, UPS, SS, SPS).
        base_point: A, base joint centre in the base frame [m].
        platform_point: B, platform joint centre in the base frame [m].
        leg: the leg's components in series from A to B (:attr:`rod`: the uniform rod, when it is one).
        base_rotations: how many rotations the base joint allows (U: 2, S: 3).
        chain: the joints of a general leg (offset Cardan or crank), None for an ideal one.

    """

    name: str
    type: str
    base_point: Vector
    platform_point: Vector
    leg: LegModel
    base_rotations: int = 3
    chain: OffsetCardanChain | CrankChain | None = None

    @property
    def rod(self) -> RodElasticity | None:
        """The uniform rod from A to B when the leg is one (the paper's limb), else None."""
        return rod_of(self.leg)

    @property
    def length(self) -> float:
        """|B - A| [m]."""
        return float(np.linalg.norm(self.platform_point - self.base_point))

    @property
    def axis(self) -> Vector:
        """Unit vector from A to B."""
        return (self.platform_point - self.base_point) / self.length


@dataclass(frozen=True)
class FEGeometry:
    """A configuration as the FE model sees it: points in the base frame [m], platform rotation.

    Attributes:
        reference_point: P, where the wrench acts and the deflection is read [m].
        rotation: platform orientation R (platform frame to base frame).
        limbs: the limbs in the mechanism's order.

    """

    reference_point: Vector
    rotation: NDArray[np.float64]
    limbs: tuple[LimbGeometry, ...]

    @classmethod
    def from_configuration(cls, cfg: Configuration) -> FEGeometry:
        """Read A_i, B_i, P, R and the rods' data from a closed-loop configuration.

        Offset Cardans and cranks carry their joints' lines at the configuration (:attr:`LimbGeometry.chain`).

        Raises:
            InvalidInputError: a general leg other than an offset Cardan (2R-P-S) or a crank (R-S-S).

        """
        limbs = []
        for limb, kin in zip(cfg.mechanism.limbs, cfg.limbs, strict=True):
            base, tip = np.array(kin.base_point, dtype=float), np.array(kin.platform_point, dtype=float)
            chain = _chain(cfg, limb, base, tip) if limb.general else None
            limbs.append(LimbGeometry(limb.name, limb.type, base, tip, limb.leg, len(limb.groups[0].joints), chain))
        return cls(np.array(cfg.reference_point, dtype=float), np.array(cfg.pose.rotation, dtype=float), tuple(limbs))

    @property
    def has_general_legs(self) -> bool:
        """Whether a limb is an offset Cardan or a crank."""
        return any(limb.chain is not None for limb in self.limbs)

    @property
    def size(self) -> float:
        """A length scale of the mechanism [m]: the largest distance of a joint centre from P."""
        points = [limb.platform_point for limb in self.limbs] + [limb.base_point for limb in self.limbs]
        return max(float(np.linalg.norm(p - self.reference_point)) for p in points)


def _chain(cfg: Configuration, limb: Limb, base: Vector, tip: Vector) -> OffsetCardanChain | CrankChain:
    """The joints of a general leg at ``cfg`` for the FE model."""
    kinds = tuple(group.kind for group in limb.groups)
    axes = cfg.joint_axes(limb)
    if limb.type == "R-S-S" and limb.revolute_actuator:
        ball, _ = common_point(axes[1:4])
        servo = limb.actuator_stiffness
        assert servo is not None  # the loader requires it of a crank
        rod = 1.0 / series_compliance(limb.leg, float(np.linalg.norm(tip - ball)))
        return CrankChain(axes[0].direction, axes[0].point, ball, float(servo), rod)
    if kinds[:2] == ("2R", "P") and kinds[2:] in ((), ("S",)):
        first, second, slide = axes[:3]
        direction = slide.direction if slide.direction @ (tip - second.point) >= 0.0 else -slide.direction
        stiffness = 1.0 / series_compliance(limb.leg, float(np.linalg.norm(tip - base)))
        return OffsetCardanChain(first.direction, first.point, second.direction, second.point, direction, stiffness)
    raise InvalidInputError(
        f"{cfg.mechanism.name}: the FE cross-check models legs whose joint axes meet, offset Cardans (2R-P-S) and cranks (R-S-S); "
        f"limb {limb.name} is {limb.type}"
    )


def perpendicular(axis: Vector) -> Vector:
    """A unit vector perpendicular to ``axis`` (the vecxz of a beam's geometric transformation)."""
    helper = np.array([0.0, 0.0, 1.0]) if abs(axis[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    v = np.cross(axis, helper)
    return v / np.linalg.norm(v)
