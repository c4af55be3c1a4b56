"""Undamped natural frequencies and mode shapes of the platform on its legs (plain numpy).

K phi = omega^2 M_x phi with K the stiffness and M_x the mass matrix about the same
point in the same axes (twists (dp; dtheta), base axes). With M_x = L L^T (Cholesky),
A = L^-1 K L^-T is symmetric; its eigenpairs (lambda, psi) give omega^2 = lambda and
phi = L^-T psi, which is mass-normalised: phi^T M_x phi = psi^T psi = 1. Modes are
numbered from the lowest. Every function takes one 6 x 6 pair or a stack (N x 6 x 6).

- Frequencies f = sqrt(lambda) / (2 pi) [Hz].
- Modal effective mass of mode r in direction j: (phi_r^T M_x e_j)^2 (the participation
  factor squared, phi mass-normalised) [kg for translations, kg m^2 for rotations];
  over the six modes they sum to the diagonal of M_x.
- A leg's share of a mode's strain energy: U_i / sum_k U_k with
  U_i = (J_i^T phi)^T C_i^-1 (J_i^T phi) / 2 (for a two-force leg k_i ($_i^T phi)^2 / 2).

Sources: the generalized symmetric eigenproblem of structural dynamics (Géradin and
Rixen, "Mechanical Vibrations", 3rd ed., 2015, ch. 2 and 5: mass normalisation,
effective modal masses); its use for hexapods on elastic struts (Preumont, "Vibration
Control of Active Structures", 4th ed., 2018, ch. 14; Dehaeze, stewart-simscape).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..errors import SingularConfigurationError, warn_renamed
from ..readonly import read_only

Matrix = NDArray[np.float64]

MOTION_NAMES = ("x translation", "y translation", "z translation", "roll", "pitch", "yaw")
"""What each twist coordinate of a mode shape is called (roll, pitch, yaw: about base x, y, z)."""

DOMINANT_SHARE = 0.2
"""A coordinate is named in a mode's motion when its share of the scaled shape's squared norm is at least this."""

REPEATED = 1e-9
"""Relative difference of two omega^2 below which they count as one repeated frequency (a symmetric pose's pairs
agree to about 1e-15; LAPACK then picks the pair's basis by the last digits of its arithmetic)."""

AXIS_SHARE = 1e-6
"""An axis whose M-projection onto a repeated mode's plane is below this share of the largest gives none of its shapes."""


@dataclass(frozen=True)
class ModalResult:
    """Six undamped modes at one configuration (SI, base axes, about the platform reference point).

    Attributes:
        frequencies: f_r [Hz], ascending.
        angular_frequencies: omega_r [rad/s].
        mode_shapes: phi_r as rows (6 x 6; row r = (dp [m]; dtheta [rad]) per sqrt(kg)),
            phi_r^T M_x phi_r = 1.
        effective_masses: (phi_r^T M_x e_j)^2, row r, column j [kg; kg m^2].
        leg_energy: share of each leg in each mode's strain energy (6 x n, rows sum to 1).
        dominant_motions: the motion of each mode named, e.g. "x translation + pitch".
        stiffness, mass: the K and M_x solved (6 x 6).
        limb_names: the legs of ``leg_energy``'s columns.

    """

    frequencies: Matrix
    angular_frequencies: Matrix
    mode_shapes: Matrix
    effective_masses: Matrix
    leg_energy: Matrix
    dominant_motions: tuple[str, ...]
    stiffness_matrix: Matrix
    mass_matrix: Matrix
    limb_names: tuple[str, ...]

    @property
    def stiffness(self) -> Matrix:
        """Deprecated name of :attr:`stiffness_matrix` (one release)."""
        warn_renamed("ModalResult.stiffness", "stiffness_matrix")
        return self.stiffness_matrix

    @property
    def mass(self) -> Matrix:
        """Deprecated name of :attr:`mass_matrix` (one release)."""
        warn_renamed("ModalResult.mass", "mass_matrix")
        return self.mass_matrix

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready mapping (SI)."""
        return {
            "frequencies": self.frequencies.tolist(),
            "angular_frequencies": self.angular_frequencies.tolist(),
            "mode_shapes": self.mode_shapes.tolist(),
            "effective_masses": self.effective_masses.tolist(),
            "dominant_motions": list(self.dominant_motions),
            "leg_energy": {name: self.leg_energy[:, i].tolist() for i, name in enumerate(self.limb_names)},
            "mass_matrix": self.mass_matrix.tolist(),
            "stiffness_matrix": self.stiffness_matrix.tolist(),
        }


def generalized_modes(stiffness: Matrix, mass: Matrix, canonical: bool = True) -> tuple[Matrix, Matrix]:
    """omega^2 (ascending, ... x 6) and mass-normalised shapes (... x 6 x 6, column r = phi_r) of K phi = omega^2 M phi.

    Shapes are signed so that their largest component (rotations scaled by nothing) is positive;
    repeated frequencies get shapes from the coordinate axes (:func:`canonical_repeated_modes`)
    unless ``canonical`` is False (a caller that reads only the frequencies).

    Raises:
        SingularConfigurationError: M is not positive definite (its Cholesky factor does not exist).

    """
    k = 0.5 * (stiffness + np.swapaxes(stiffness, -1, -2))
    m = 0.5 * (mass + np.swapaxes(mass, -1, -2))
    try:
        lower = np.linalg.cholesky(m)
    except np.linalg.LinAlgError:
        raise SingularConfigurationError("the mass matrix M_x is not positive definite") from None
    eye = np.broadcast_to(np.eye(6), m.shape)
    inverse = np.linalg.solve(lower, eye)  # L^-1
    a = inverse @ k @ np.swapaxes(inverse, -1, -2)
    values, vectors = np.linalg.eigh(0.5 * (a + np.swapaxes(a, -1, -2)))
    shapes = np.swapaxes(inverse, -1, -2) @ vectors
    index = np.argmax(np.abs(shapes), axis=-2)[..., None, :]
    sign = np.sign(np.take_along_axis(shapes, index, axis=-2))
    shapes = shapes * np.where(sign == 0.0, 1.0, sign)
    return values, canonical_repeated_modes(values, shapes, m) if canonical else shapes


def canonical_repeated_modes(omega_squared: Matrix, shapes: Matrix, mass: Matrix) -> Matrix:
    """Mode shapes with a basis fixed by the coordinates wherever frequencies repeat (... x 6 x 6, columns phi_r).

    At a symmetric pose two (or three) modes share one frequency and any M-orthonormal basis of
    their plane is as good: LAPACK's choice follows the last digits of its arithmetic, which
    differ between CPUs. Within each group of omega^2 equal to ``REPEATED`` relative, the
    shapes are replaced by the M-orthogonal projections of the coordinate axes e_x, e_y, e_z,
    e_rx, e_ry, e_rz, taken in that order and Gram-Schmidt orthonormalised (an axis whose
    projection is below ``AXIS_SHARE`` of the largest is passed over), each signed so that
    phi^T M e_j > 0 for the axis e_j it comes from. A group's plane is well determined (its
    frequency is apart from the others), so the result is the same on every machine.
    """
    values = np.asarray(omega_squared, dtype=np.float64).reshape(-1, 6)
    out = np.array(shapes, dtype=np.float64, copy=True)
    flat = out.reshape(-1, 6, 6)
    masses = np.broadcast_to(np.asarray(mass, dtype=np.float64), out.shape).reshape(-1, 6, 6)
    scale = np.maximum(np.abs(values[:, 1:]), np.abs(values[:, :-1]))
    repeated = np.abs(np.diff(values, axis=1)) <= REPEATED * scale  # repeated[n, r]: modes r and r + 1 share a frequency
    for n in np.flatnonzero(repeated.any(axis=1)):
        r = 0
        while r < 5:
            end = r
            while end < 5 and repeated[n, end]:
                end += 1
            if end > r:  # modes r ... end share one frequency
                flat[n, :, r : end + 1] = _axis_basis(flat[n, :, r : end + 1], masses[n])
            r = end + 1
    return out


def _axis_basis(group: Matrix, mass: Matrix) -> Matrix:
    """The M-orthonormal basis of the span of ``group`` (6 x g, M-orthonormal columns) made from the coordinate axes in order."""
    coefficients = group.T @ mass  # column j: the coordinates of e_j's M-projection in the group's basis (g x 6)
    largest = float(np.abs(coefficients).max())
    chosen: list[Matrix] = []
    for j in range(6):
        if len(chosen) == group.shape[1]:
            break
        a = coefficients[:, j].copy()
        for q in chosen:
            a -= (q @ a) * q
        norm = float(np.linalg.norm(a))
        if norm > AXIS_SHARE * largest:
            chosen.append(a / norm)
    if len(chosen) < group.shape[1]:  # cannot happen for a basis of rank g; keep LAPACK's then
        return group
    return group @ np.column_stack(chosen)


def frequencies_hz(omega_squared: Matrix) -> Matrix:
    """F = sqrt(omega^2) / (2 pi) [Hz]; NaN where omega^2 < 0 (an unstable load)."""
    with np.errstate(invalid="ignore"):  # the square root of a negative number is NaN; + 0.0 turns -0.0 into 0.0
        return np.sqrt(np.add(omega_squared, 0.0)) / (2.0 * np.pi)


def effective_masses(shapes: Matrix, mass: Matrix) -> Matrix:
    """(phi_r^T M e_j)^2 for mass-normalised columns phi_r of ``shapes``: row r, column j."""
    return np.asarray(np.swapaxes(shapes, -1, -2) @ mass, dtype=np.float64) ** 2


def dominant_motion(shape: Matrix, length: float) -> str:
    """Name the coordinates of a mode shape (dp; dtheta) that dominate it, rotations scaled by ``length`` [m]."""
    scaled = np.asarray(shape, dtype=np.float64) * np.concatenate([np.ones(3), np.full(3, length)])
    share = scaled**2 / max(float(scaled @ scaled), 1e-300)
    order = [int(j) for j in np.argsort(-share) if share[j] >= DOMINANT_SHARE]
    return " + ".join(MOTION_NAMES[j] for j in order)


def leg_energy_shares(shapes: Matrix, wrench_systems: list[Matrix], compliances: list[Matrix]) -> Matrix:
    """Each leg's share in each mode's strain energy (6 x n): U_i = (J_i^T phi)^T C_i^-1 (J_i^T phi) / 2, normalised per mode.

    ``wrench_systems`` are the legs' J_i (6 x n_i) and ``compliances`` their C_i (n_i x n_i), in leg order.
    """
    energies = np.zeros((shapes.shape[1], len(wrench_systems)))
    for i, (j, c) in enumerate(zip(wrench_systems, compliances, strict=True)):
        strain = j.T @ shapes  # n_i x 6
        energies[:, i] = 0.5 * np.einsum("ir,ir->r", strain, np.linalg.solve(c, strain))
    total = energies.sum(axis=1, keepdims=True)
    return energies / np.where(total > 0.0, total, 1.0)


def modal_result(
    stiffness: Matrix,
    mass: Matrix,
    wrench_systems: list[Matrix],
    compliances: list[Matrix],
    limb_names: tuple[str, ...],
    length: float,
) -> ModalResult:
    """The six modes of K and M_x (6 x 6 each) with the legs' energy shares; ``length`` [m] scales rotations in the names."""
    omega_squared, shapes = generalized_modes(stiffness, mass)
    frequencies = frequencies_hz(omega_squared)
    return ModalResult(
        frequencies=read_only(frequencies),
        angular_frequencies=read_only(2.0 * np.pi * frequencies),
        mode_shapes=read_only(shapes.T),
        effective_masses=read_only(effective_masses(shapes, mass)),
        leg_energy=read_only(leg_energy_shares(shapes, wrench_systems, compliances)),
        dominant_motions=tuple(dominant_motion(shapes[:, r], length) for r in range(6)),
        stiffness_matrix=read_only(stiffness),
        mass_matrix=read_only(mass),
        limb_names=limb_names,
    )
