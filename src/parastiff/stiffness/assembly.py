"""Overall stiffness, deflection, limb forces, strain energy and VWI (plain numpy).

Implements the paper's eqs. (7)-(17) for limbs with any number of screws:
K = sum_i J_i K_i J_i^T with K_i = C_i^-1 (11), D = K^-1 W (12),
f_i = K_i J_i^T D (13), U_i = f_i^T C_i f_i / 2 (2), VWI = 1 / (W^T K^-1 W) (17).
Limbs come in stacks (:class:`LimbSet`) of equal wrench-system size, so that a
mechanism of identical limbs is one batch of array operations.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..conventions import MAX_CONDITION
from ..errors import SingularConfigurationError
from ..readonly import freeze, read_only
from ..validation import finite_vector
from .legs import LegModel
from .results import LimbSetResult, StiffnessResult

Matrix = NDArray[np.float64]


@dataclass(frozen=True)
class LimbSet:
    """A stack of g limbs with n-screw wrench systems, at one configuration (SI).

    Attributes:
        indices: position of each limb in the mechanism's limb order.
        names, types: for the report.
        wrench_systems: J_i, g x 6 x n unit screws about the platform reference point.
        compliances: C_i, g x n x n (eq. 5).
        base_points, platform_points: A_i and B_i in the base frame, g x 3 [m].
        actuated: whether each limb holds an actuated joint.
        lengths: |A_i B_i| (g) [m], or None to compute them from the points.
        line_wrenches: True when f_i itself is the leg's force [N]: every J_i is the unit line
            wrench (s_i; b_i x s_i) along A_i -> B_i (two-force limbs), or the wrench of a unit
            force of the leg's slide (general legs: the slide's force is reported).
        legs: the limbs' components in series, for the energy of each component (or None).
        component_compliances: for legs with several screws, every component's share of
            C_i, g x k x n x n (their sum is C_i; :func:`~parastiff.stiffness.flexure_legs.component_compliances`), or None.

    """

    indices: tuple[int, ...]
    names: tuple[str, ...]
    types: tuple[str, ...]
    wrench_systems: Matrix
    compliances: Matrix
    base_points: Matrix
    platform_points: Matrix
    actuated: tuple[bool, ...]
    lengths: Matrix | None = None
    line_wrenches: bool = False
    legs: tuple[LegModel, ...] | None = None
    component_compliances: Matrix | None = None

    def stiffness(self) -> Matrix:
        """sum_i J_i C_i^-1 J_i^T over the stack (eq. 11)."""
        j = self.wrench_systems
        if j.shape[2] == 1:
            j0 = j[:, :, 0]
            return (j0 / self.compliances[:, 0, :]).T @ j0
        return np.einsum("gin,gnm,gjm->ij", j, np.linalg.inv(self.compliances), j)


def stiffness_matrix(limb_sets: Sequence[LimbSet]) -> Matrix:
    """K = sum_i J_i C_i^-1 J_i^T (eq. 11), symmetrised against rounding."""
    k = limb_sets[0].stiffness()
    for s in limb_sets[1:]:
        k = k + s.stiffness()
    return 0.5 * (k + k.T)


@lru_cache(maxsize=64)
def _rotation_scaling(characteristic_length: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """S = diag(1, 1, 1, 1/l, 1/l, 1/l) as a vector, and S_ij = S_i S_j (read-only)."""
    inverse = 1.0 / characteristic_length
    scale = np.array([1.0, 1.0, 1.0, inverse, inverse, inverse])
    return freeze(scale), freeze(np.outer(scale, scale))


def scaled_condition_number(k: NDArray[np.floating], characteristic_length: float) -> float:
    """Condition number of S K S, S = diag(1, 1, 1, 1/l, 1/l, 1/l).

    K mixes N/m, N and N m/rad; scaling rotations by a characteristic length l of
    the mechanism [m] makes the number independent of the unit of length.
    """
    return _condition(np.linalg.eigvalsh(k * _rotation_scaling(characteristic_length)[1]))


try:  # the generalised ufunc np.linalg.eigh calls, without its Python checks: half the time of a 6 x 6 call, the same numbers
    from numpy.linalg import _umath_linalg

    _eigh_lo: Any = _umath_linalg.eigh_lo
except (ImportError, AttributeError):  # pragma: no cover - another numpy layout: the public function
    _eigh_lo = None


def _eigh(a: Matrix) -> tuple[NDArray[np.float64], Matrix]:
    """Eigenvalues (ascending) and eigenvectors of the symmetric float64 matrix ``a`` (its lower triangle), as np.linalg.eigh.

    When the direct call gives NaN (LAPACK did not converge, or ``a`` is not finite)
    np.linalg.eigh runs again, to raise its LinAlgError as before.
    """
    if _eigh_lo is not None:
        eigenvalues, vectors = _eigh_lo(a, signature="d->dd")
        if not np.isnan(eigenvalues[0]):
            return eigenvalues, vectors
    return np.linalg.eigh(a)


def _condition(eigenvalues: NDArray[np.floating]) -> float:
    """Ratio max |lambda| / min |lambda| of a symmetric matrix's eigenvalues, ascending (inf when singular)."""
    smallest, largest = float(eigenvalues[0]), float(eigenvalues[-1])
    if smallest > 0.0:  # positive definite: the usual case
        return largest / smallest
    magnitudes = np.abs(eigenvalues)
    smallest = float(magnitudes.min())
    return float(magnitudes.max()) / smallest if smallest > 0 else float("inf")


def solve_scaled(k: Matrix, w: Matrix, characteristic_length: float, max_condition: float) -> tuple[Matrix, float]:
    """D = K^-1 W [m, rad] and the scaled condition number of K, from one eigendecomposition of S K S.

    D = S V diag(1/lambda) V^T S W with S K S = V diag(lambda) V^T (eq. 12).

    Raises:
        SingularConfigurationError: when the scaled condition number reaches
            ``max_condition``; K is never inverted silently at a singular pose.

    """
    scale, scale_outer = _rotation_scaling(characteristic_length)
    eigenvalues, vectors = _eigh(k * scale_outer)
    condition = _condition(eigenvalues)
    if not condition < max_condition:
        raise SingularConfigurationError(
            f"stiffness matrix is ill-conditioned (scaled condition number {condition:.3g} > {max_condition:.0e}): "
            "the pose is singular or too close to it",
            condition=condition,
            limit=max_condition,
        )
    return scale * (vectors @ ((vectors.T @ (scale * w)) / eigenvalues)), condition


def analyze_limb_sets(
    limb_sets: Sequence[LimbSet],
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
    k = stiffness_matrix(limb_sets)
    d, condition = solve_scaled(k, w, characteristic_length, max_condition)
    return stiffness_result(k, w, d, tuple(_respond(s, d) for s in limb_sets), condition, characteristic_length)


def unloaded_result(limb_sets: Sequence[LimbSet], characteristic_length: float) -> StiffnessResult:
    """K of ``limb_sets`` with no load on it (W = D = 0, every limb force 0), whether or not K is invertible.

    What a drawing of a singular pose or design shows: the mechanism and its legs, no arrows.
    """
    k = stiffness_matrix(limb_sets)
    w, d = np.zeros(6), np.zeros(6)
    condition = scaled_condition_number(k, characteristic_length)
    return stiffness_result(k, w, d, tuple(_respond(s, d) for s in limb_sets), condition, characteristic_length)


def stiffness_result(
    k: Matrix, w: Matrix, d: Matrix, limb_sets: tuple[LimbSetResult, ...], condition: float, characteristic_length: float
) -> StiffnessResult:
    """The :class:`StiffnessResult` of K, W and D = K^-1 W (arrays nobody else holds, made read-only here).

    VWI = 1 / (W^T D) (eq. 17), infinite for a zero wrench; the strain energy is the sum of the limb sets'.
    """
    work = float(w @ d)
    k.setflags(write=False)
    w.setflags(write=False)
    d.setflags(write=False)
    return StiffnessResult.of(
        stiffness_matrix=k,
        wrench=w,
        deflection=d,
        limb_sets=limb_sets,
        strain_energy_total=limb_sets[0].strain_energy_total if len(limb_sets) == 1 else sum(r.strain_energy_total for r in limb_sets),
        vwi=1.0 / work if work > 0 else float("inf"),
        condition_number=condition,
        characteristic_length=characteristic_length,
    )


def _respond(s: LimbSet, d: Matrix) -> LimbSetResult:
    """Wrench magnitudes f_i = C_i^-1 J_i^T D (eqs. 8, 13), forces and energies U_i = f_i^T C_i f_i / 2 (eq. 2)."""
    j, c = s.wrench_systems, s.compliances
    if s.lengths is None:
        axis = s.platform_points - s.base_points
        length = np.sqrt((axis * axis).sum(axis=1))
    else:
        length = s.lengths
    if c.shape[1] == 1:
        compliance = c[:, 0, 0]
        magnitudes = (j[:, :, 0] @ d) / compliance  # delta_i = J_i^T D (eq. 8)
        energy = 0.5 * compliance * magnitudes * magnitudes
        force = magnitudes if s.line_wrenches else ((s.platform_points - s.base_points) * j[:, :3, 0]).sum(axis=1) * magnitudes / length
        magnitudes = magnitudes[:, None]
    else:
        deformation = np.einsum("gin,i->gn", j, d)
        magnitudes = np.linalg.solve(c, deformation[:, :, None])[:, :, 0]
        energy = 0.5 * np.einsum("gn,gnm,gm->g", magnitudes, c, magnitudes)
        force = ((s.platform_points - s.base_points) * np.einsum("gin,gn->gi", j[:, :3, :], magnitudes)).sum(axis=1) / length
    return LimbSetResult(
        indices=s.indices,
        names=s.names,
        types=s.types,
        actuated=s.actuated,
        lengths=read_only(length),
        forces=freeze(force),
        wrench_magnitudes=freeze(magnitudes),
        strain_energies=freeze(energy),
        strain_energy_total=float(energy.sum()),
        base_points=read_only(s.base_points),
        platform_points=read_only(s.platform_points),
        compliances=read_only(c),
        legs=s.legs,
        component_compliances=s.component_compliances,
    )
