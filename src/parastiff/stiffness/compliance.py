"""Limb compliance from strain energy and Castigliano's second theorem (plain numpy).

A limb transmits to the platform a wrench w = J f, with J the limb's 6 x n wrench
system (unit screws about the platform reference point P) and f the n wrench
magnitudes. The rod from A to B then stores the strain energy U(f); Castigliano's
theorem gives the deformation along each screw, delta = dU/df = C f, with the
compliance C = d^2 U / df^2 (paper eqs. 2-5). For a US/UPS limb J is the single
line wrench (s; b x s), the rod is in pure tension or compression and
C = L / (E A) (eq. 5); the bending and torsion terms below only enter for limb
models whose wrench systems hold moments or transverse forces.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..errors import InvalidInputError
from ..spatial import cross
from .legs import LegModel, Segment

Matrix = NDArray[np.float64]

BENDING_NEGLIGIBLE = 1e-9
"""Relative size below which transverse forces and moments at the rod count as zero."""


@dataclass(frozen=True)
class RodElasticity:
    """Elastic data of a straight rod of uniform section.

    Attributes:
        young: Young's modulus E [Pa].
        area: cross-section area A [m^2].
        shear: shear modulus G [Pa], or None when unknown.
        second_moment: second moment of area I [m^4], or None.
        torsion_constant: torsion constant J [m^4], or None.

    """

    young: float
    area: float
    shear: float | None = None
    second_moment: float | None = None
    torsion_constant: float | None = None


def rod_of(leg: LegModel) -> RodElasticity | None:
    """The rod of a leg that is one segment spanning it (the paper's uniform rod), else None."""
    parts = leg.components
    if len(parts) != 1 or not isinstance(parts[0], Segment) or not parts[0].variable:
        return None
    c = parts[0]
    return RodElasticity(c.young, c.area, c.shear, c.second_moment, c.torsion_constant)


def axial_compliance(length: float, young: float, area: float) -> float:
    """C = L / (E A) [m/N] of a two-force rod (paper eq. 5)."""
    return length / (young * area)


def axial_strain_energy(force: float, length: float, young: float, area: float) -> float:
    """U = f^2 L / (2 E A) [J] of a two-force rod under axial force f [N] (paper eq. 2)."""
    return force * force * length / (2.0 * young * area)


def limb_compliances(
    wrench_systems: Matrix,
    base_points: Matrix,
    platform_points: Matrix,
    reference_point: NDArray[np.float64],
    rods: tuple[RodElasticity, ...],
    names: tuple[str, ...],
) -> Matrix:
    """Compliances C = d^2 U / df^2 (g x n x n, SI) of g rods from A to B under w = J f.

    The wrench J f acts at the platform joint B of each rod; the rod's internal
    load is that wrench carried along it, so U(f) is the Euler-Bernoulli energy of
    a rod loaded at its tip: axial N^2 L/(2EA), torsion T^2 L/(2GJ) and bending
    integral of |M(t)|^2/(2EI) over the length. For the line wrench of a US/UPS
    limb only the axial term is non-zero and C = L/(EA) (eq. 5).

    Args:
        wrench_systems: g x 6 x n unit screws (F; M about ``reference_point``).
        base_points: A, g x 3 [m].
        platform_points: B, g x 3 [m].
        reference_point: P [m].
        rods: elastic data of each rod.
        names: limb names for error messages.

    """
    axis = platform_points - base_points
    length = np.sqrt((axis * axis).sum(axis=1))
    e = axis / length[:, None]
    young = np.array([r.young for r in rods])
    area = np.array([r.area for r in rods])
    axial_factor = length / (young * area)
    if wrench_systems.shape[2] == 1:
        # One screw per limb: a line wrench along A->B through B is pure tension or
        # compression, C = axial^2 L / (E A); anything else takes the general path.
        force = wrench_systems[:, :3, 0]
        axial = (e * force).sum(axis=1)
        transverse = force - e * axial[:, None]
        moment_at_b = wrench_systems[:, 3:, 0] + cross(reference_point - platform_points, force)
        scale = np.maximum(np.abs(wrench_systems[:, :, 0]).max(axis=1), 1e-300)
        off_axis = np.maximum(np.abs(transverse).max(axis=1), np.abs(moment_at_b).max(axis=1) / length)
        if bool((off_axis <= BENDING_NEGLIGIBLE * scale).all()):
            return (axial * axial * axial_factor)[:, None, None]
    forces = wrench_systems[:, :3, :]  # g x 3 x n
    lever_arm = reference_point - platform_points  # P - B
    moments_at_b = wrench_systems[:, 3:, :] + cross(lever_arm[:, None, :], forces.transpose(0, 2, 1)).transpose(0, 2, 1)
    axial_n = np.einsum("gi,gin->gn", e, forces)
    compliance = axial_n[:, :, None] * axial_n[:, None, :] * axial_factor[:, None, None]
    scale_n = np.maximum(np.abs(wrench_systems).max(axis=(1, 2)), 1e-300)
    torsion = np.einsum("gi,gin->gn", e, moments_at_b)
    transverse_n = forces - e[:, :, None] * axial_n[:, None, :]
    bending = moments_at_b - e[:, :, None] * torsion[:, None, :]
    twisted = np.abs(torsion).max(axis=1, initial=0.0) > BENDING_NEGLIGIBLE * scale_n * length
    bent = (np.abs(transverse_n).max(axis=(1, 2), initial=0.0) > BENDING_NEGLIGIBLE * scale_n) | (
        np.abs(bending).max(axis=(1, 2), initial=0.0) > BENDING_NEGLIGIBLE * scale_n * length
    )
    for g in np.flatnonzero(twisted | bent):
        compliance[g] += _torsion_and_bending(
            rods[g], names[g], float(length[g]), e[g], torsion[g], transverse_n[g], bending[g], bool(twisted[g]), bool(bent[g])
        )
    return 0.5 * (compliance + compliance.transpose(0, 2, 1))


def _torsion_and_bending(rod, name, length, e, torsion, transverse, bending, twisted, bent):
    n = torsion.shape[0]
    extra = np.zeros((n, n))
    if twisted:
        if rod.shear is None or rod.torsion_constant is None:
            raise InvalidInputError(f"limb {name}: its wrench system twists the rod; give the shear modulus and a diameter")
        extra += np.outer(torsion, torsion) * (length / (rod.shear * rod.torsion_constant))
    if bent:
        if rod.second_moment is None:
            raise InvalidInputError(f"limb {name}: its wrench system bends the rod; give a diameter so that I is known")
        lever = cross(e, transverse.T).T  # the moment grows as t * (e x V) along the rod
        ei = rod.young * rod.second_moment
        extra += (
            length * bending.T @ bending + 0.5 * length**2 * (bending.T @ lever + lever.T @ bending) + length**3 / 3.0 * lever.T @ lever
        ) / ei
    return extra


def limb_compliance(
    wrench_system: Matrix,
    base_point: NDArray[np.float64],
    platform_point: NDArray[np.float64],
    reference_point: NDArray[np.float64],
    rod: RodElasticity,
    name: str = "limb",
) -> Matrix:
    """Compliance (n x n) of one rod; see :func:`limb_compliances`."""
    return limb_compliances(wrench_system[None], base_point[None], platform_point[None], reference_point, (rod,), (name,))[0]
