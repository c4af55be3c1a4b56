"""The geometry and elastic data the FE model is built from, taken from a configuration (plain numpy)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from ..errors import InvalidInputError
from ..stiffness.compliance import RodElasticity, rod_of
from ..stiffness.legs import LegModel

if TYPE_CHECKING:
    from ..kinematics import Configuration

Vector = NDArray[np.float64]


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

    """

    name: str
    type: str
    base_point: Vector
    platform_point: Vector
    leg: LegModel
    base_rotations: int = 3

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

        Raises:
            InvalidInputError: a general leg (joint axes that miss each other): its revolutes
                about skew axes would be penalty springs in OpenSees, whose error is far above
                the rounding this check is for.

        """
        general = [f"{limb.name} ({limb.type})" for limb in cfg.mechanism.limbs if limb.general]
        if general:
            raise InvalidInputError(
                f"{cfg.mechanism.name}: the FE cross-check models legs whose joint axes meet; limbs {', '.join(general[:3])}"
                f"{f' and {len(general) - 3} more' if len(general) > 3 else ''} are general legs"
            )
        limbs = tuple(
            LimbGeometry(
                limb.name,
                limb.type,
                np.array(kin.base_point, dtype=float),
                np.array(kin.platform_point, dtype=float),
                limb.leg,
                len(limb.groups[0].joints),
            )
            for limb, kin in zip(cfg.mechanism.limbs, cfg.limbs, strict=True)
        )
        return cls(np.array(cfg.reference_point, dtype=float), np.array(cfg.pose.rotation, dtype=float), limbs)

    @property
    def size(self) -> float:
        """A length scale of the mechanism [m]: the largest distance of a joint centre from P."""
        points = [limb.platform_point for limb in self.limbs] + [limb.base_point for limb in self.limbs]
        return max(float(np.linalg.norm(p - self.reference_point)) for p in points)


def perpendicular(axis: Vector) -> Vector:
    """A unit vector perpendicular to ``axis`` (the vecxz of a beam's geometric transformation)."""
    helper = np.array([0.0, 0.0, 1.0]) if abs(axis[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    v = np.cross(axis, helper)
    return v / np.linalg.norm(v)
