"""Stiffness indices of a configuration, from K (6 x 6, or a stack ... x 6 x 6).

K maps the twist D = (dp [m]; dtheta [rad]) of the platform reference point to the
wrench W = (F [N]; M [N m]), base-frame axes; its blocks are
K = [[K_tt [N/m], K_tr [N]], [K_rt [N], K_rr [N m/rad]]] and C = K^-1 is the
compliance with blocks C_tt [m/N], C_tr [1/N], C_rr [rad/(N m)].

Every function accepts a single K or a stack (the ``stiffness`` of
:func:`parastiff.batch.analyze_many`) and returns one value per matrix.

Units, and the caveat of the paper's introduction: an eigenvalue of the whole K
mixes N/m with N m/rad, so the determinant, the eigenvalues and the condition
number of K change with the unit of length (or with the point about which K is
taken) and cannot be compared between mechanisms of different size. The VWI
(eq. 17) and the directional stiffnesses below have one unit each; the condition
number is given raw and scaled by a characteristic length l (rotations measured
as l * dtheta), which makes it independent of the unit of length.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import InvalidInputError
from .assembly import scaled_condition_number

Array = NDArray[np.floating[Any]]

NORMALISED_WRENCH: Array = np.full(6, 1.0 / np.sqrt(6.0))
"""The paper's normalised wrench [1, 1, 1, 1, 1, 1]/sqrt(6) (Figure 7b, d): 0.4082 N
along each axis and 0.4082 N m about each (SI here; the paper computes in N and mm)."""
VERTICAL_WRENCH: Array = np.array([0.0, 0.0, -1.0, 0.0, 0.0, 0.0])
"""The paper's vertical unit load W = [0, 0, -1, 0, 0, 0] (Figure 7a, c) [N]."""


def _stack(k: ArrayLike) -> Array:
    array = np.asarray(k, dtype=np.float64)
    if array.shape[-2:] != (6, 6):
        raise InvalidInputError(f"a stiffness matrix must be 6 x 6 (or a stack ... x 6 x 6), got shape {array.shape}")
    return array


def _unit(v: ArrayLike, size: int, what: str) -> Array:
    u = np.asarray(v, dtype=np.float64)
    if u.shape[-1] != size:
        raise InvalidInputError(f"{what} must have {size} components, got shape {u.shape}")
    norm = np.linalg.norm(u, axis=-1, keepdims=True)
    if not np.all(np.isfinite(u)) or np.any(norm == 0):
        raise InvalidInputError(f"{what} must be a finite non-zero vector")
    return u / norm


def compliance(k: ArrayLike) -> Array:
    """C = K^-1 [m/N, 1/N; 1/N, rad/(N m)]."""
    return np.linalg.inv(_stack(k))


def vwi(k: ArrayLike, wrench: ArrayLike = NORMALISED_WRENCH) -> Array:
    """Virtual work index VWI = 1 / (W^T K^-1 W) [1/J] (paper eq. 17).

    The reciprocal of the virtual work that W [N, N m] does on the deflection it
    causes; a stiffer platform for that load has a larger VWI. The paper works in
    N and mm (unit of work 1 mJ): its numbers are this value times 1e-3 for the
    same wrench in N and N m.
    """
    kk = _stack(k)
    w = np.asarray(wrench, dtype=np.float64)
    d = np.linalg.solve(kk, np.broadcast_to(w, kk.shape[:-1])[..., None])[..., 0]
    return 1.0 / np.einsum("...i,...i->...", np.broadcast_to(w, d.shape), d)


def translational_stiffness(k: ArrayLike, direction: ArrayLike) -> Array:
    """k_t(u) = 1 / (u^T C_tt u) [N/m]: force along unit u, no moment, rotation free.

    The force per metre of the reference point's displacement along u; equal to
    the VWI of the wrench (u; 0).
    """
    u = _unit(direction, 3, "direction")
    c = compliance(k)[..., :3, :3]
    return 1.0 / np.einsum("...i,...ij,...j->...", u, c, u)


def rotational_stiffness(k: ArrayLike, axis: ArrayLike) -> Array:
    """k_r(u) = 1 / (u^T C_rr u) [N m/rad]: moment about unit u, no force, translation free."""
    u = _unit(axis, 3, "axis")
    c = compliance(k)[..., 3:, 3:]
    return 1.0 / np.einsum("...i,...ij,...j->...", u, c, u)


def block_eigenvalues(k: ArrayLike) -> tuple[Array, Array]:
    """Eigenvalues (ascending) of K_tt [N/m] and of K_rr [N m/rad].

    The stiffness with the other motion blocked: u^T K_tt u is the force along u
    per metre of translation along u when the platform is held against rotating.
    """
    kk = _stack(k)
    return np.linalg.eigvalsh(kk[..., :3, :3]), np.linalg.eigvalsh(kk[..., 3:, 3:])


@dataclass(frozen=True)
class StiffnessRange:
    """Smallest and largest directional stiffness of translation [N/m] and rotation [N m/rad].

    Attributes:
        translation_min, translation_max: 1/lambda_max(C_tt), 1/lambda_min(C_tt) [N/m].
        rotation_min, rotation_max: 1/lambda_max(C_rr), 1/lambda_min(C_rr) [N m/rad].

    """

    translation_min: Array
    translation_max: Array
    rotation_min: Array
    rotation_max: Array


def stiffness_range(k: ArrayLike) -> StiffnessRange:
    """Extremes of :func:`translational_stiffness` and :func:`rotational_stiffness` over all directions."""
    c = compliance(k)
    ct, cr = np.linalg.eigvalsh(c[..., :3, :3]), np.linalg.eigvalsh(c[..., 3:, 3:])
    return StiffnessRange(1.0 / ct[..., -1], 1.0 / ct[..., 0], 1.0 / cr[..., -1], 1.0 / cr[..., 0])


def determinant(k: ArrayLike) -> Array:
    """Determinant of K [(N/m)^3 (N m/rad)^3 = N^6/rad^3].

    Unit caveat: it is the product of eigenvalues that mix N/m and N m/rad. It
    happens not to change with the unit of length, but it scales with the sixth
    power of the unit of force and says nothing about the weakest direction.
    """
    return np.linalg.det(_stack(k))


def condition_number(k: ArrayLike, characteristic_length: float | None = None) -> Array:
    """2-norm condition number of K, raw or scaled (dimensionless).

    Raw (``characteristic_length`` None): sigma_max / sigma_min of K in SI. It
    changes with the unit of length: the same K written in N/mm and N mm/rad has a
    different value. Scaled: of S K S with S = diag(1, 1, 1, 1/l, 1/l, 1/l) [l in
    m], the number the single-pose path compares with ``MAX_CONDITION``; it is the
    same in any unit of length once l is converted with it.
    """
    kk = _stack(k)
    if characteristic_length is None:
        return np.linalg.cond(kk)
    if kk.ndim == 2:
        return np.asarray(scaled_condition_number(kk, characteristic_length))
    s = np.array([1.0, 1.0, 1.0, *([1.0 / characteristic_length] * 3)])
    return np.linalg.cond(kk * np.outer(s, s))


@dataclass(frozen=True)
class Ellipsoid:
    """{C x : |x| = 1}: the deflections a unit load can cause, as semi-axes and directions.

    Attributes:
        semi_axes: lengths, ascending (..., 3) [m/N for translation, rad/(N m) for rotation].
        axes: unit directions as columns (..., 3, 3), base-frame axes; column j goes with semi_axes[..., j].
        unit: unit of the semi-axes.

    """

    semi_axes: Array
    axes: Array
    unit: str


def compliance_ellipsoids(k: ArrayLike) -> tuple[Ellipsoid, Ellipsoid]:
    """Translation and rotation compliance ellipsoids.

    Translation: dp = C_tt F over all forces |F| = 1 N with no moment (the
    rotation that comes with it is not shown); semi-axes are the eigenvalues of
    C_tt [m/N] along its eigenvectors. Rotation: dtheta = C_rr M over |M| = 1 N m
    with no force [rad/(N m)]. The longest semi-axis is the most compliant
    direction, 1 / its length the smallest directional stiffness.
    """
    c = compliance(k)
    et, vt = np.linalg.eigh(c[..., :3, :3])
    er, vr = np.linalg.eigh(c[..., 3:, 3:])
    return Ellipsoid(et, vt, "m/N"), Ellipsoid(er, vr, "rad/(N m)")


@dataclass(frozen=True)
class StiffnessIndices:
    """Every index of one K, in SI (see the functions of the same names).

    Attributes:
        vwi: VWI of the wrench given to :func:`summary` [1/J].
        vwi_normalised: VWI of :data:`NORMALISED_WRENCH` [1/J].
        translation_eigenvalues, rotation_eigenvalues: of K_tt [N/m] and K_rr [N m/rad].
        range: extremes of the directional stiffnesses.
        determinant: det K [N^6/rad^3].
        condition_number_raw: cond(K) in SI (unit-dependent).
        condition_number_scaled: cond(S K S) with l = ``characteristic_length`` [m].
        translation_ellipsoid, rotation_ellipsoid: compliance ellipsoids.

    """

    vwi: float
    vwi_normalised: float
    translation_eigenvalues: Array
    rotation_eigenvalues: Array
    range: StiffnessRange
    determinant: float
    condition_number_raw: float
    condition_number_scaled: float
    characteristic_length: float
    translation_ellipsoid: Ellipsoid
    rotation_ellipsoid: Ellipsoid


def summary(k: ArrayLike, wrench: ArrayLike = VERTICAL_WRENCH, characteristic_length: float = 1.0) -> StiffnessIndices:
    """All indices of one 6 x 6 K; ``characteristic_length`` [m] is ``mech.characteristic_length``."""
    kk = _stack(k)
    if kk.ndim != 2:
        raise InvalidInputError("summary takes one 6 x 6 matrix; call the index functions on a stack")
    t_eig, r_eig = block_eigenvalues(kk)
    t_ell, r_ell = compliance_ellipsoids(kk)
    return StiffnessIndices(
        vwi=float(vwi(kk, wrench)),
        vwi_normalised=float(vwi(kk, NORMALISED_WRENCH)),
        translation_eigenvalues=t_eig,
        rotation_eigenvalues=r_eig,
        range=stiffness_range(kk),
        determinant=float(determinant(kk)),
        condition_number_raw=float(condition_number(kk)),
        condition_number_scaled=float(condition_number(kk, characteristic_length)),
        characteristic_length=characteristic_length,
        translation_ellipsoid=t_ell,
        rotation_ellipsoid=r_ell,
    )


__all__ = [
    "NORMALISED_WRENCH",
    "VERTICAL_WRENCH",
    "Ellipsoid",
    "StiffnessIndices",
    "StiffnessRange",
    "block_eigenvalues",
    "compliance",
    "compliance_ellipsoids",
    "condition_number",
    "determinant",
    "rotational_stiffness",
    "stiffness_range",
    "summary",
    "translational_stiffness",
    "vwi",
]
