"""The plain-array description of a mechanism that the batched path evaluates.

A US/UPS limb i is fully described, for the stiffness of the platform, by its base
joint centre A_i (base frame) [m], its platform joint centre b_i in the platform
reference frame [m], its axial compliance C_i(L) = alpha_i + beta_i L (its components
in series: L / (E_i A_i) for a uniform rod) and the lengths |A_i B_i| it allows [m]:
the stroke [min, max] of an actuated (UPS/SPS) limb, or the fixed home length of a
US/SS limb, and above the length its fixed segments take. ``BatchGeometry`` holds exactly those
arrays, so it pickles cheaply (for a Dask worker) and needs no Pinocchio. It is the
one plain-array record of a mechanism: the kinematics builds it once
(:func:`parastiff.kinematics.record.mechanism_record`, ``Mechanism.batch_geometry``) and
every fast path reads it (``analyze_many``, the loaded and modal batches, design
sweeps, the inspector's reach); nothing here reads a ``Mechanism``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from itertools import combinations
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..conventions import LENGTH_TOLERANCE, MAX_CONDITION, POSE_COORDINATES
from ..errors import warn_renamed
from .crank_legs import CrankLegs
from .flexure import FlexureLegs
from .joint_ranges import JointRanges
from .kernels.rotations import rpy_matrices, rpy_rate_matrices
from .offset_cardans import OffsetCardans

Array = NDArray[np.float64]


@dataclass(frozen=True, eq=False)
class BatchGeometry:
    """Limb anchors, elastic factors and length limits of one mechanism (SI, read-only).

    Attributes:
        name: model name (for messages).
        base_points: A_i, n x 3, base frame [m].
        platform_points: b_i, n x 3, platform reference frame [m].
        factors: n x 3, (n_i, a_i, b_i): the limb stiffness is k_i = n_i / (a_i + b_i L_i) [N/m],
            the inverse of its components' compliance in series C_i = alpha_i + beta_i L_i
            (eq. 6 generalised; E_i A_i / L_i to the bit for a uniform rod;
            :func:`~parastiff.stiffness.legs.stiffness_factors`).
        min_length, max_length: allowed |A_i B_i|, n [m]; equal (the home length) for a
            limb of fixed length.
        segment_floor: n [m]; a length at or below it leaves a variable segment no length
            (:func:`~parastiff.stiffness.legs.segment_floor`): the pose is unreachable.
        fixed_length: n booleans, True for a US/SS limb (no actuated joint).
        characteristic_length: l [m] scaling rotations in the condition number.
        home_pose: [x, y, z, roll, pitch, yaw] of the model's zero configuration [m, rad].
        mobility: degrees of freedom of the platform.
        length_tolerance: accepted violation of a length limit [m] (as the single-pose path).
        max_condition: scaled condition number of K at and above which a pose is singular.
        flexure: the bending and torsion data of legs with flexure joints (:mod:`.flexure`),
            None when every limb is a two-force member.
        joint_ranges: the joints' angular ranges (:mod:`.joint_ranges`), None when none binds:
            a pose whose joints leave them is unreachable.
        offset: the offset-Cardan legs (:mod:`.offset_cardans`), None when every leg's axes meet;
            their length limits here are 0 and inf (their joints are checked on their coordinates).
        cranks: the crank-driven legs (R-S-S, :mod:`.crank_legs`), None without any; likewise.

    """

    name: str
    base_points: Array
    platform_points: Array
    factors: Array
    min_length: Array
    max_length: Array
    fixed_length: NDArray[np.bool_]
    characteristic_length: float
    home_pose: Array
    mobility: int
    segment_floor: Array | None = None
    length_tolerance: float = LENGTH_TOLERANCE
    max_condition: float = MAX_CONDITION
    limb_names: tuple[str, ...] = field(default=())
    solved_by_default: tuple[str, ...] | None = field(default=None)
    flexure: FlexureLegs | None = field(default=None)
    joint_ranges: JointRanges | None = field(default=None)
    offset: OffsetCardans | None = field(default=None)
    cranks: CrankLegs | None = field(default=None)

    @classmethod
    def from_mechanism(cls, mech: Any) -> BatchGeometry:
        """The record a loaded mechanism built (``mech.batch_geometry``); this name is kept for one release."""
        warn_renamed("BatchGeometry.from_mechanism(mech)", "mech.batch_geometry")
        geometry: BatchGeometry = mech.batch_geometry
        return geometry

    def stiffnesses(self, lengths: Array) -> Array:
        """k_i = n_i / (a_i + b_i L_i) [N/m] at leg lengths ``lengths`` [m] (any shape ending in n)."""
        f = self.factors
        return f[:, 0] / (f[:, 1] + f[:, 2] * lengths)

    def lower_bounds(self) -> Array:
        """The smallest |A_i B_i| a pose may need [m]: the stroke's minimum less the tolerance, and above the segment floor.

        A length below it (``length < bound``) makes the pose unreachable.
        """
        low = self.min_length - self.length_tolerance
        if self.segment_floor is None:
            return low
        return np.maximum(low, np.nextafter(self.segment_floor, np.inf))

    @property
    def n_limbs(self) -> int:
        """Number of limbs."""
        return int(self.base_points.shape[0])

    @property
    def default_solved(self) -> tuple[str, ...]:
        """Pose coordinates solved by default: none for 6 DOF, else the 6 - mobility best conditioned.

        See :func:`best_conditioned_coordinates`: (x, y, z) for the 3-DOF spherical
        mechanism (its orientation is given, its position follows from the
        fixed-length limbs), z for a 5-DOF mechanism with one vertical US limb.
        """
        if self.solved_by_default is not None:
            return self.solved_by_default
        return best_conditioned_coordinates(self)


def best_conditioned_coordinates(geometry: BatchGeometry) -> tuple[str, ...]:
    """The 6 - mobility pose coordinates that the fixed-length limbs determine best at home.

    The fixed-length limbs' length Jacobian at the home pose has rows
    dL_i = s_i . dp + (R b_i x s_i) . E d(rpy); with rotation columns scaled by the
    characteristic length l (so that every column is in metres per metre), the
    subset of columns whose smallest singular value is largest is the set of
    coordinates to solve (ties go to the earlier coordinates).
    """
    count = 6 - geometry.mobility
    if count <= 0:
        return ()
    fixed = np.flatnonzero(geometry.fixed_length)
    home = geometry.home_pose
    rotation = rpy_matrices(home[None, 3:])[0]
    rotated = geometry.platform_points[fixed] @ rotation.T
    legs = home[:3] + rotated - geometry.base_points[fixed]
    s = legs / np.sqrt((legs * legs).sum(axis=1))[:, None]
    jacobian = np.hstack([s, np.cross(rotated, s) @ rpy_rate_matrices(home[None, 3:])[0] * geometry.characteristic_length])
    best, best_value = POSE_COORDINATES[:count], -1.0
    for columns in combinations(range(6), count):
        value = float(np.linalg.svd(jacobian[:, list(columns)], compute_uv=False).min())
        if value > best_value * (1.0 + 1e-9):
            best, best_value = tuple(POSE_COORDINATES[c] for c in columns), value
    return best
