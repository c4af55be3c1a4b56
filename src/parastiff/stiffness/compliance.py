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


def axial_compliance(length: float, young: float, area: float) -> float:
    """C = L / (E A) [m/N] of a two-force rod (paper eq. 5)."""
    return length / (young * area)


def axial_strain_energy(force: float, length: float, young: float, area: float) -> float:
    """U = f^2 L / (2 E A) [J] of a two-force rod under axial force f [N] (paper eq. 2)."""
    return force * force * length / (2.0 * young * area)


def limb_compliance(
    wrench_system: Matrix,
    base_point: NDArray[np.float64],
    platform_point: NDArray[np.float64],
    reference_point: NDArray[np.float64],
    rod: RodElasticity,
    name: str = "limb",
) -> Matrix:
    """Compliance C = d^2 U / df^2 [n x n, SI] of a rod from A to B under w = J f.

    The wrench J f acts at the platform joint B of the rod; the rod's internal
    load is that wrench carried along it, so U(f) is the Euler-Bernoulli energy of
    a rod loaded at its tip: axial N^2 L/(2EA), torsion T^2 L/(2GJ) and bending
    integral of |M(t)|^2/(2EI) over the length.

    Args:
        wrench_system: 6 x n unit screws (F; M about ``reference_point``) [-, m].
        base_point: A, the base joint centre [m].
        platform_point: B, the platform joint centre [m].
        reference_point: P, the platform reference point [m].
        rod: elastic data of the rod.
        name: limb name for error messages.
    """
    axis = platform_point - base_point
    length = float(np.linalg.norm(axis))
    e = axis / length
    forces = wrench_system[:3]
    moments_at_b = wrench_system[3:] + np.cross(reference_point - platform_point, forces.T).T
    axial = e @ forces
    torsion = e @ moments_at_b
    transverse = forces - np.outer(e, axial)
    bending = moments_at_b - np.outer(e, torsion)
    compliance = np.outer(axial, axial) * (length / (rod.young * rod.area))

    scale = max(float(np.abs(wrench_system).max()), 1e-300)
    has_bending = float(np.abs(transverse).max()) > BENDING_NEGLIGIBLE * scale or float(np.abs(bending).max()) > BENDING_NEGLIGIBLE * scale * length
    has_torsion = float(np.abs(torsion).max()) > BENDING_NEGLIGIBLE * scale * length
    if has_torsion:
        if rod.shear is None or rod.torsion_constant is None:
            raise InvalidInputError(f"limb {name}: its wrench system twists the rod; give the shear modulus and a diameter")
        compliance += np.outer(torsion, torsion) * (length / (rod.shear * rod.torsion_constant))
    if has_bending:
        if rod.second_moment is None:
            raise InvalidInputError(f"limb {name}: its wrench system bends the rod; give a diameter so that I is known")
        lever = np.cross(e, transverse.T).T  # the moment grows as t * (e x V) along the rod
        ei = rod.young * rod.second_moment
        compliance += (
            length * bending.T @ bending
            + 0.5 * length**2 * (bending.T @ lever + lever.T @ bending)
            + length**3 / 3.0 * lever.T @ lever
        ) / ei
    return 0.5 * (compliance + compliance.T)
