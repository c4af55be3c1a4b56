"""General serial legs at one configuration: their wrench systems' scale and their compliances.

A general leg (:attr:`~parastiff.kinematics.limb.Limb.general`: offset Cardan axes, a slide
off the joint centres, any chain of revolute and prismatic joints) transmits the wrenches
reciprocal to its passive joints' twists (:func:`~parastiff.screws.split_wrench_batch`).

- Six freedoms and one actuated joint: one wrench w, scaled so that its reciprocal
  product with the actuator's twist t_a is one, w . t_a = 1: the wrench a unit actuator
  force [N] puts on the platform, its force part pointing from A to B (tension
  positive). With k the actuator's stiffness, the leg's components in series at the
  length |A B| (a stated axial stiffness used as it is; a rod's E A / |A B|), the leg
  contributes K_i = k w w^T: a platform twist D stretches the actuator by w^T D. The
  leg's force reported is its slide's force, f = k w^T D [N].
- Fewer freedoms: the leg also transmits constraint wrenches; then the whole wrench
  system loads the leg's rod from A to B, and C_i is the rod's Euler-Bernoulli energy
  under it (axial, torsion and bending: :func:`~parastiff.stiffness.compliance.limb_compliances`),
  which does not depend on the basis of the wrench system.

A is the point nearest the base joint's axes, B the platform joint's centre (its
closure point, or the point nearest its axes): :func:`.joints.group_point`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from ..errors import InvalidInputError, ModelTopologyError
from ..stiffness import LimbSet, limb_compliances
from ..stiffness.legs import series_compliance

if TYPE_CHECKING:
    from .limb_batch import LimbBatch

Matrix = NDArray[np.float64]


def scale_on_actuator(actuation: Matrix, actuator_twists: Matrix, axes: Matrix) -> Matrix:
    """Scale g actuation wrenches (g x 6) so that |w . t_a| = 1 for their actuator twists t_a (g x 6), force part along ``axes`` (A -> B, g x 3)."""
    product = (actuation * actuator_twists).sum(axis=1)
    sign = np.where((actuation[:, :3] * axes).sum(axis=1) * product < 0.0, -1.0, 1.0)
    return actuation * (sign / np.abs(product))[:, None]


def general_limb_set(
    batch: LimbBatch,
    wrench_systems: Matrix,
    constraint_count: int,
    base_points: Matrix,
    platform_points: Matrix,
    reference_point: Matrix,
    rod_starts: Matrix | None = None,
) -> LimbSet:
    """The :class:`~parastiff.stiffness.LimbSet` of a batch of general legs: J_i (g x 6 x n) [constraints first] and C_i.

    Raises:
        ModelTopologyError: a leg transmits no wrench (its joints leave the platform every freedom).
        InvalidInputError: a leg with constraint wrenches is not one uniform rod (its bending needs a section).

    """
    g, _, n = wrench_systems.shape
    names = batch.names
    if n == 0:
        raise ModelTopologyError(
            f"limb {names[0]} ({batch.types[0]}) transmits no wrench: its joints leave the platform all six freedoms and none is actuated"
        )
    if rod_starts is not None:
        return _crank_limb_set(batch, wrench_systems, constraint_count, rod_starts, platform_points)
    axis = platform_points - base_points
    lengths = np.sqrt((axis * axis).sum(axis=1))
    if constraint_count == 0:
        compliance = np.array([[[series_compliance(limb.leg, float(length))]] for limb, length in zip(batch.limbs, lengths, strict=True)])
        return LimbSet(
            batch.indices,
            names,
            batch.types,
            wrench_systems,
            compliance,
            base_points,
            platform_points,
            batch.actuated,
            lengths=lengths,
            line_wrenches=True,  # f_i is the slide's force
            legs=tuple(limb.leg for limb in batch.limbs),
        )
    rods = tuple(limb.rod for limb in batch.limbs)
    for limb, rod in zip(batch.limbs, rods, strict=True):
        if rod is None:
            raise InvalidInputError(
                f"limb {limb.name} ({limb.type}) transmits {constraint_count} constraint wrench"
                f"{'es' if constraint_count > 1 else ''} besides its axial one: their compliance is the bending and torsion of "
                "one uniform rod, so give the leg a material and a section (not components or a direct stiffness)"
            )
    c = limb_compliances(wrench_systems, base_points, platform_points, reference_point, rods, names)  # type: ignore[arg-type]
    return LimbSet(batch.indices, names, batch.types, wrench_systems, c, base_points, platform_points, batch.actuated, lengths=lengths)


def _crank_limb_set(
    batch: LimbBatch, wrench_systems: Matrix, constraint_count: int, rod_starts: Matrix, platform_points: Matrix
) -> LimbSet:
    """Legs driven by a revolute (R-S-S): C = 1/k_theta + c_rod(|S B|) |w_F|^2 [rad/(N m)] on the actuation wrench of a unit torque.

    The rod from the joint before the platform joint (S) to B carries the force w_F per unit
    torque, so it adds its axial compliance times |w_F|^2 to the motor's 1/k_theta. The strain
    energy is reported per leg (no breakdown by component: the components do not carry the
    actuator's unit).
    """
    if constraint_count:
        raise InvalidInputError(
            f"limb {batch.names[0]} ({batch.types[0]}) is driven by a revolute and transmits {constraint_count} constraint wrench(es): "
            "a crank-driven leg is analysed with six freedoms (a rod with a ball or a U at each end)"
        )
    axis = platform_points - rod_starts
    lengths = np.sqrt((axis * axis).sum(axis=1))
    force = wrench_systems[:, :3, 0]
    per_force = (force * force).sum(axis=1)  # |w_F|^2 [1/m^2]
    compliance = np.array(
        [
            [[1.0 / float(limb.actuator_stiffness) + series_compliance(limb.leg, float(length)) * float(f2)]]  # type: ignore[arg-type]
            for limb, length, f2 in zip(batch.limbs, lengths, per_force, strict=True)
        ]
    )
    return LimbSet(
        batch.indices, batch.names, batch.types, wrench_systems, compliance, rod_starts, platform_points, batch.actuated, lengths=lengths
    )
