"""Overall stiffness, deflection, limb forces, strain energy and VWI (plain numpy).

Implements the paper's eqs. (7)-(17) for limbs with any number of screws:
K = sum_i J_i K_i J_i^T with K_i = C_i^-1 (11), D = K^-1 W (12),
f_i = K_i J_i^T D (13), U_i = f_i^T C_i f_i / 2 (2), VWI = 1 / (W^T K^-1 W) (17).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import SingularConfigurationError
from ..validation import finite_vector
from .results import LimbResult, StiffnessResult, read_only

Matrix = NDArray[np.float64]

MAX_CONDITION = 1e10
"""Largest scaled condition number of K accepted before a pose counts as singular."""


@dataclass(frozen=True)
class LimbStiffnessInput:
    """What the stiffness layer needs of one limb at one configuration (SI).

    Attributes:
        name, type: for the report.
        wrench_system: J_i, 6 x n_i unit screws about the platform reference point.
        compliance: C_i, n_i x n_i (eq. 5).
        base_point, platform_point: A_i and B_i in the base frame [m].
        actuated: whether the limb holds the actuated joint.
    """

    name: str
    type: str
    wrench_system: Matrix
    compliance: Matrix
    base_point: NDArray[np.float64]
    platform_point: NDArray[np.float64]
    actuated: bool

    @property
    def length(self) -> float:
        """|B - A| [m]."""
        return float(np.linalg.norm(self.platform_point - self.base_point))


def stiffness_matrix(wrench_systems: Sequence[Matrix], compliances: Sequence[Matrix]) -> Matrix:
    """K = sum_i J_i C_i^-1 J_i^T (eq. 11), symmetrised against rounding."""
    k = np.zeros((6, 6))
    for j, c in zip(wrench_systems, compliances, strict=True):
        k += j @ np.linalg.solve(c, j.T)
    return 0.5 * (k + k.T)


def scaled_condition_number(k: Matrix, characteristic_length: float) -> float:
    """Condition number of S K S, S = diag(1, 1, 1, 1/l, 1/l, 1/l).

    K mixes N/m, N and N m/rad; scaling rotations by a characteristic length l of
    the mechanism [m] makes the number independent of the unit of length.
    """
    s = np.array([1.0, 1.0, 1.0, 1.0 / characteristic_length, 1.0 / characteristic_length, 1.0 / characteristic_length])
    return float(np.linalg.cond(k * np.outer(s, s)))


def analyze_limbs(
    limbs: Sequence[LimbStiffnessInput],
    wrench: ArrayLike,
    characteristic_length: float,
    max_condition: float = MAX_CONDITION,
) -> StiffnessResult:
    """Stiffness matrix and the response to ``wrench`` = (F [N]; M [N m]).

    Raises:
        SingularConfigurationError: when the scaled condition number of K exceeds
            ``max_condition``; K is never inverted silently at a singular pose.
    """
    w = finite_vector(wrench, 6, "wrench")
    k = stiffness_matrix([limb.wrench_system for limb in limbs], [limb.compliance for limb in limbs])
    condition = scaled_condition_number(k, characteristic_length)
    if not condition < max_condition:
        raise SingularConfigurationError(
            f"stiffness matrix is ill-conditioned (scaled condition number {condition:.3g} > {max_condition:.0e}): the pose is singular or too close to it"
        )
    d = np.linalg.solve(k, w)
    results = []
    for limb in limbs:
        magnitudes = np.linalg.solve(limb.compliance, limb.wrench_system.T @ d)
        axis = (limb.platform_point - limb.base_point) / limb.length
        force = float(axis @ (limb.wrench_system[:3] @ magnitudes))
        results.append(
            LimbResult(
                name=limb.name,
                type=limb.type,
                length=limb.length,
                force=force,
                wrench_magnitudes=read_only(magnitudes),
                strain_energy=float(0.5 * magnitudes @ limb.compliance @ magnitudes),
                base_point=read_only(limb.base_point),
                platform_point=read_only(limb.platform_point),
                compliance=read_only(limb.compliance),
                actuated=limb.actuated,
            )
        )
    work = float(w @ d)
    return StiffnessResult(
        stiffness_matrix=read_only(k),
        wrench=read_only(w),
        deflection=read_only(d),
        limbs=tuple(results),
        strain_energy_total=float(sum(r.strain_energy for r in results)),
        vwi=1.0 / work if work > 0 else float("inf"),
        condition_number=condition,
        characteristic_length=characteristic_length,
    )
