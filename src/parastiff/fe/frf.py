"""The FE check of the compliance FRF: modal superposition on OpenSees's eigenvectors of the same platform and legs.

The FE model is the modal check's with massless legs (:func:`parastiff.fe.modal.fe_modes`:
Truss legs of E A = k_i L_i, the platform's and the payload's rigid body as lumped masses
tied to a master node at P), so its six eigenvectors at the master node are a complete basis
of the platform's motion. With M that rigid body's own spatial inertia about P, N = Phi^T M Phi
(the identity for mass-normalised, M-orthogonal shapes; OpenSees's dense solver does not make a
repeated pair's shapes M-orthogonal, so N is kept whole) and Phi^T K Phi = N Omega^2 (K phi_r =
omega_r^2 M phi_r), the compliance with the legs' damping C = sum c_i w_i w_i^T
(:func:`parastiff.modes.frf.damping_matrix`, the same as the analytic FRF's) is

    G(w) = Phi (N Omega^2 - w^2 N + j w Phi^T C Phi)^-1 Phi^T,

exact for any C since the basis is complete (no modal truncation, no assumption of
proportional damping), and it reads K only through the FE model's eigenpairs. The analytic side is :func:`parastiff.modes.frf.frequency_response`
with ``leg_inertia=False``: the two agree to the FE eigen solve's rounding.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..modes.body_inertia import configuration_bodies
from ..modes.frf import damping_matrix, frequency_response
from .modal import fe_modes

if TYPE_CHECKING:
    from ..kinematics.configuration import Configuration
    from ..payload import Payload

Matrix = NDArray[np.float64]


def rigid_spatial_inertia(mass: float, centre: ArrayLike, inertia: ArrayLike, point: ArrayLike) -> Matrix:
    """A rigid body's spatial inertia about ``point`` in base axes (6 x 6: [[m I, -m [r]x], [m [r]x, I_c - m [r]x^2]], r = c - point)."""
    r = np.asarray(centre, dtype=np.float64) - np.asarray(point, dtype=np.float64)
    skew = np.array([[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]])
    out = np.zeros((6, 6))
    out[:3, :3] = mass * np.eye(3)
    out[:3, 3:] = -mass * skew
    out[3:, :3] = mass * skew
    out[3:, 3:] = np.asarray(inertia, dtype=np.float64) - mass * skew @ skew
    return out


def fe_compliance(
    cfg: Configuration,
    frequencies: ArrayLike,
    leg_damping: ArrayLike | None = None,
    payload: Payload | None = None,
    damping: Matrix | None = None,
) -> NDArray[np.complex128]:
    """G at ``frequencies`` [Hz] (F x 6 x 6) by modal superposition on the FE model's eigenvectors (module docstring).

    ``damping``: C (6 x 6) instead of the legs' axial damping (the analytic FRF's whole C, its joints' included).

    Raises:
        FEAnalysisError: the eigen solve fails.
        InvalidInputError: a bad damping (:func:`parastiff.modes.frf.damping_matrix`).

    """
    modes = fe_modes(cfg, payload, leg_masses=False, shapes=True)
    assert modes.shapes is not None
    body, _ = configuration_bodies(cfg, payload)
    m = rigid_spatial_inertia(body.mass, body.centre, body.inertia, cfg.reference_point)
    phi = modes.shapes / np.sqrt(np.einsum("ir,ij,jr->r", modes.shapes, m, modes.shapes))[None, :]
    gram = phi.T @ m @ phi
    c = damping_matrix(cfg, leg_damping) if damping is None else np.asarray(damping, dtype=np.float64)
    modal_damping = phi.T @ c @ phi
    omega_r = 2.0 * np.pi * modes.frequencies
    modal_stiffness = gram * (omega_r**2)[None, :]
    modal_stiffness = 0.5 * (modal_stiffness + modal_stiffness.T)
    omega = 2.0 * np.pi * np.asarray(frequencies, dtype=np.float64).ravel()
    dynamic = modal_stiffness[None] - (omega**2)[:, None, None] * gram[None] + 1j * omega[:, None, None] * modal_damping[None]
    return np.asarray(phi[None] @ np.linalg.inv(dynamic) @ phi.T[None], dtype=np.complex128)


@dataclass(frozen=True)
class FRFComparison:
    """The analytic compliance FRF (massless legs) against the FE model's modal superposition.

    Attributes:
        frequencies: f [Hz].
        analytic, fe: G(2 pi f) (F x 6 x 6, complex, SI).
        error: max over f of |G_FE - G| / max |G| (the largest entry of that frequency's G).

    """

    frequencies: NDArray[np.float64]
    analytic: NDArray[np.complex128]
    fe: NDArray[np.complex128]

    @property
    def error(self) -> float:
        """The largest relative difference over the frequencies."""
        scale = np.abs(self.analytic).max(axis=(1, 2))
        return float((np.abs(self.fe - self.analytic).max(axis=(1, 2)) / scale).max())

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready: the frequencies and the error."""
        return {"frequencies": self.frequencies.tolist(), "max_relative_error": self.error}


def compare_frf(
    cfg: Configuration, frequencies: ArrayLike, leg_damping: ArrayLike | None = None, payload: Payload | None = None
) -> FRFComparison:
    """The analytic FRF with massless legs against :func:`fe_compliance` at ``frequencies`` [Hz]."""
    f = np.asarray(frequencies, dtype=np.float64).ravel()
    response = frequency_response(cfg, f, leg_damping, payload, leg_inertia=False)
    return FRFComparison(f, response.compliance, fe_compliance(cfg, f, leg_damping, payload, np.asarray(response.damping)))
