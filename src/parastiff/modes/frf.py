"""The dynamic compliance of a configuration: G(w) = (K - w^2 M + j w C)^-1 about the platform reference point.

K is the paper's stiffness (unloaded), M the platform's mass matrix on its legs
(:mod:`.mass_matrix`, payload included), both about P in base axes, and C the legs' viscous
damping on the same wrench systems as K (plus the URDF ``<dynamics damping>`` of the legs'
revolute joints through their rates, :func:`joint_damping_matrix`): a leg of one wrench w_i (a line wrench, or a
general leg's actuation wrench of a unit actuator force) with axial damping c_i [N s/m]
along its actuator contributes C_i = c_i w_i w_i^T, as its stiffness contributes
k_i w_i w_i^T. G maps a harmonic wrench F e^{j w t} (N; N m) at P to the platform's
displacement (m; rad): its real part in phase, its imaginary part in quadrature.

Modal figures: the undamped natural frequencies f_r = sqrt(eig(K, M)) / 2 pi (those of
``parastiff modes``), and the damping ratios of the modal approximation,
zeta_r = phi_r^T C phi_r / (2 w_r) with phi_r mass-normalised (exact when C is diagonal in
the modes, as for proportional damping).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import InvalidInputError
from ..readonly import read_only
from .mass_matrix import mass_matrix
from .modal import frequencies_hz, generalized_modes

if TYPE_CHECKING:
    from ..kinematics.configuration import Configuration
    from ..kinematics.mechanism import Mechanism
    from ..payload import Payload

Matrix = NDArray[np.float64]
Vector = NDArray[np.float64]


@dataclass(frozen=True, repr=False)
class FrequencyResponse:
    """The compliance FRF of one configuration (SI, base axes, about P).

    Attributes:
        frequencies: f [Hz] (F).
        compliance: G(2 pi f) (F x 6 x 6, complex) [m/N, rad/N, m/(N m), rad/(N m)].
        natural_frequencies: the undamped f_r [Hz], ascending (6).
        damping_ratios: zeta_r of the modal approximation (6).
        stiffness, mass, damping: K, M, C (6 x 6).
        leg_damping: every leg's c_i [N s/m].

    """

    frequencies: Vector
    compliance: NDArray[np.complex128]
    natural_frequencies: Vector
    damping_ratios: Vector
    stiffness: Matrix
    mass: Matrix
    damping: Matrix
    leg_damping: Vector

    def __repr__(self) -> str:
        """One line: the band and the natural frequencies."""
        f = self.frequencies
        return (
            f"FrequencyResponse({f.size} frequencies {float(f[0]):.4g} to {float(f[-1]):.4g} Hz, "
            f"modes {', '.join(f'{x:.4g}' for x in self.natural_frequencies)} Hz)"
        )

    def _repr_png_(self) -> bytes | None:
        """The Bode plots of the diagonal (``parastiff frf --out``'s PNG); None without matplotlib."""
        from ..display.views import png_view

        return png_view("frf_png", self, "compliance FRF about P")

    def as_dict(self) -> dict[str, Any]:
        """The JSON of ``parastiff frf --json``: a stable interface."""
        return {
            "frequencies": self.frequencies.tolist(),
            "compliance_re": self.compliance.real.tolist(),
            "compliance_im": self.compliance.imag.tolist(),
            "modes": {"frequencies": self.natural_frequencies.tolist(), "damping_ratios": self.damping_ratios.tolist()},
            "leg_damping": self.leg_damping.tolist(),
        }


def model_damping(cfg: Configuration) -> Vector:
    """Every leg's axial damping as the model gives it [N s/m] (``<damping axial>``, a sidecar's ``damping``; 0 where none)."""
    return leg_dampings(cfg.mechanism, None)


def leg_dampings(mech: Mechanism, leg_damping: ArrayLike | None) -> Vector:
    """Every leg's axial damping [N s/m]: ``leg_damping`` (one number for every leg, or one a leg), None: the model's.

    Raises:
        InvalidInputError: a negative or non-finite damping, or a count that is not the legs'.

    """
    n = len(mech.limbs)
    if leg_damping is None:
        return np.array([0.0 if limb.damping is None else float(limb.damping) for limb in mech.limbs])
    value = np.asarray(leg_damping, dtype=np.float64)
    c = np.array(np.broadcast_to(value, (n,))) if value.ndim == 0 else value
    if c.shape != (n,) or not np.isfinite(c).all() or (c < 0.0).any():
        raise InvalidInputError(
            f"leg damping must be {n} finite numbers >= 0 [N s/m] (or one for every leg), got {value.ravel()[:8].tolist()}"
        )
    return c


def damping_matrix(cfg: Configuration, leg_damping: ArrayLike | None = None) -> Matrix:
    """C = sum_i c_i w_i w_i^T (6 x 6) for every leg's axial damping c_i [N s/m] (one number: every leg's; None: the model's).

    A leg that transmits several wrenches (flexure joints) is damped along its strut, the line
    A_i B_i (its joints' bending and torsion damping is not modelled).

    Raises:
        InvalidInputError: a negative or non-finite damping, or a count that is not the legs'.

    """
    c = leg_dampings(cfg.mechanism, leg_damping)
    out = np.zeros((6, 6))
    for limb_set in cfg.limb_sets:
        if limb_set.wrench_systems.shape[2] == 1:
            w = limb_set.wrench_systems[:, :, 0]
        else:  # a leg of several wrenches (flexure joints): its damper acts along its strut, the line A_i B_i
            w = strut_lines(cfg, limb_set.indices)
        out += (w.T * c[list(limb_set.indices)]) @ w
    return 0.5 * (out + out.T)


def strut_lines(cfg: Configuration, indices: Sequence[int]) -> Matrix:
    """The unit line wrenches along A_i -> B_i about P of the legs ``indices`` (m x 6: (s; (B - P) x s)): where a strut's damper and actuator act."""
    p = np.asarray(cfg.reference_point, dtype=np.float64)
    rows = []
    for i in indices:
        a, b = np.asarray(cfg.limbs[i].base_point), np.asarray(cfg.limbs[i].platform_point)
        s = (b - a) / np.linalg.norm(b - a)
        rows.append(np.concatenate([s, np.cross(b - p, s)]))
    return np.array(rows)


def frequency_response(
    cfg: Configuration,
    frequencies: ArrayLike,
    leg_damping: ArrayLike | None = None,
    payload: Payload | None = None,
    leg_inertia: bool = True,
    modal_damping: ArrayLike | None = None,
) -> FrequencyResponse:
    """G at ``frequencies`` [Hz] with every leg's axial damping ``leg_damping`` [N s/m] (None: the model's; module docstring).

    ``leg_inertia=False`` takes the legs massless (M the platform's and the payload's alone).
    ``modal_damping``: damping ratios added to the modes (one for all, or six, ascending
    frequency): C += M Phi diag(2 zeta_r omega_r) Phi^T M with Phi mass-normalised, which adds
    exactly zeta_r to mode r's ratio (the structure's own damping, beside the legs').

    Raises:
        InvalidInputError: frequencies not finite and >= 0, or a bad damping (:func:`damping_matrix`).

    """
    f = np.asarray(frequencies, dtype=np.float64).ravel()
    if f.size == 0 or not np.isfinite(f).all() or (f < 0.0).any():
        raise InvalidInputError("frequencies must be finite numbers >= 0 [Hz]")
    k = cfg.stiffness_matrix
    inertia = mass_matrix(cfg, payload, leg_inertia)
    m = inertia.matrix
    c = damping_matrix(cfg, leg_damping)
    if inertia.joint_rates is not None:
        c = c + joint_damping_matrix(cfg, inertia.joint_rates)
    if modal_damping is not None:
        c = c + modal_damping_matrix(k, m, modal_damping)
    omega = 2.0 * np.pi * f
    dynamic = k[None] - (omega**2)[:, None, None] * m[None] + 1j * omega[:, None, None] * c[None]
    compliance = np.asarray(np.linalg.solve(dynamic, np.broadcast_to(np.eye(6, dtype=np.complex128), dynamic.shape)), dtype=np.complex128)
    squared, shapes = generalized_modes(k, m)
    natural = frequencies_hz(squared)
    modal_c = np.einsum("ir,ij,jr->r", shapes, c, shapes)
    with np.errstate(divide="ignore", invalid="ignore"):
        ratios = np.where(squared > 0.0, modal_c / (2.0 * np.sqrt(np.abs(squared))), np.nan)
    damping_each = leg_dampings(cfg.mechanism, leg_damping)
    return FrequencyResponse(
        read_only(f),
        compliance,
        read_only(natural),
        read_only(ratios),
        read_only(k),
        read_only(m),
        read_only(c),
        read_only(np.array(damping_each)),
    )


def revolute_damping(mech: Mechanism) -> NDArray[np.float64]:
    """The URDF ``<dynamics damping>`` of every tree velocity that is a leg's revolute joint [N m s/rad] (nv; 0 elsewhere).

    A leg's prismatic actuator's damping is its axial damping (:func:`model_damping`), not counted here.
    """
    from ..conventions import REVOLUTE_KINDS

    model = mech.model
    out = np.zeros(model.nv)
    for limb in mech.limbs:
        for j in limb.joint_ids:
            if model.joints[j].shortname() in REVOLUTE_KINDS:
                out[model.joints[j].idx_v] = float(model.damping[model.joints[j].idx_v])
    return out


def joint_damping_matrix(cfg: Configuration, joint_rates: Matrix) -> Matrix:
    """C_q = V^T D V (6 x 6): the legs' revolute joints' viscous damping D through the joint rates V per platform twist.

    V is :attr:`.mass_matrix.MassMatrix.joint_rates` (an idle freedom, an SPS leg's spin,
    follows the platform at least kinetic energy, as M_x takes it). Zero when no revolute
    joint is damped.
    """
    d = revolute_damping(cfg.mechanism)
    if not d.any():
        return np.zeros((6, 6))
    v = np.asarray(joint_rates, dtype=np.float64)
    out = v.T @ (d[:, None] * v)
    return np.asarray(0.5 * (out + out.T), dtype=np.float64)


def modal_damping_matrix(k: Matrix, m: Matrix, ratios: ArrayLike) -> Matrix:
    """M Phi diag(2 zeta_r omega_r) Phi^T M (6 x 6): the damping whose modal ratios are ``ratios`` (one, or six by ascending frequency).

    Raises:
        InvalidInputError: ratios that are not one or six finite numbers >= 0.

    """
    zeta = np.asarray(ratios, dtype=np.float64).ravel()
    if zeta.size == 1:
        zeta = np.full(6, zeta[0])
    if zeta.size != 6 or not np.isfinite(zeta).all() or (zeta < 0.0).any():
        raise InvalidInputError(f"modal damping ratios must be one or six finite numbers >= 0, got {zeta[:8].tolist()}")
    squared, shapes = generalized_modes(k, m)
    omega = np.sqrt(np.maximum(squared, 0.0))
    mp = m @ shapes
    out = (mp * (2.0 * zeta * omega)[None, :]) @ mp.T
    return np.asarray(0.5 * (out + out.T), dtype=np.float64)


def log_frequencies(start: float, stop: float, count: int) -> Vector:
    """``count`` frequencies from ``start`` to ``stop`` [Hz], logarithmically spaced (both > 0)."""
    if not (np.isfinite(start) and np.isfinite(stop) and 0.0 < start <= stop) or count < 1:
        raise InvalidInputError(f"--freq needs 0 < F0 <= F1 and N >= 1, got {start:g}:{stop:g}:{count}")
    return np.geomspace(start, stop, count)
