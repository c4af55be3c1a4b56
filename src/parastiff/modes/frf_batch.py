"""The dynamic compliance of N poses at once: the worst translational compliance over a band (the map and design index ``frf_peak``).

At every pose G(w) = (K - w^2 M + j w C)^-1 as :func:`parastiff.modes.frf.frequency_response`
builds it (K unloaded, M the closed-loop mass matrix with the payload, C = sum c_i w_i w_i^T
on the legs' lines), here through the batches: K and M from
:meth:`~parastiff.Mechanism.frequencies_many` (compiled where numba is), C from the legs' lines
at every pose. The index is

    peak = max over the band of sigma_max(G_tt(w))   [m/N]

the largest singular value of the translational block (the largest displacement a unit
force of any direction at P causes, the moment free), taken over the band's logarithmic grid
and every undamped natural frequency inside it. A resonance of damping ratio zeta peaks
within a relative O(zeta^2) of its natural frequency's value (a 1-DOF peak is
1 / (2 zeta sqrt(1 - zeta^2) k), its value at w_n 1 / (2 zeta k)), so a band sampled this way
misses no resonance. A band of one frequency gives sigma_max(G_tt) at that frequency.

Limits: two-force legs (those of ``frequencies_many``); a model without damping is refused (its
peaks are unbounded).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from ..batch.kernels.status import OK
from ..errors import InvalidInputError

if TYPE_CHECKING:
    from ..kinematics.mechanism import Mechanism
    from ..payload import Payload

Array = NDArray[np.float64]

CHUNK = 1000
"""Poses whose frequency responses are solved together (bounds the complex temporaries to ~40 MB)."""


def leg_damping_of(mech: Mechanism, damping: float | None) -> Array:
    """Every leg's axial damping [N s/m]: ``damping`` for every leg, else the model's (:func:`.frf.leg_dampings`).

    Raises:
        InvalidInputError: a negative or non-finite damping, or no leg damped.

    """
    from .frf import leg_dampings

    c = leg_dampings(mech, damping)
    if not (c > 0.0).any():
        raise InvalidInputError(
            f"{mech.name}: no leg is damped, so the compliance peaks are unbounded: give the legs <damping axial=...> "
            "in the model (or damping = ... in its sidecar), or --damping C [N s/m]"
        )
    return c


def _refuse_joint_damping(mech: Mechanism) -> None:
    """The batch takes the legs' axial damping only: refuse a model that damps a leg's revolute joint."""
    from .frf import revolute_damping

    damped = np.flatnonzero(revolute_damping(mech))
    if damped.size:
        model = mech.model
        joint = next(j for j in range(1, model.njoints) if model.joints[j].idx_v == int(damped[0]))
        raise InvalidInputError(
            f"{mech.name}: joint {model.names[joint]} has <dynamics damping>: frf_peak takes the legs' "
            "axial damping only; use parastiff frf at a pose (it adds the revolute joints' damping)"
        )


def damping_matrices(mech: Mechanism, poses: Array, leg_damping: Array) -> Array:
    """C = sum_i c_i w_i w_i^T at every pose (N x 6 x 6 [N s/m, N s, N m s]), w_i the unit line of leg i about P."""
    from ..batch.kernels.rotations import rpy_matrices

    start = mech.closed_form
    rotation = rpy_matrices(np.ascontiguousarray(poses[:, 3:]))
    tips = poses[:, None, :3] + np.einsum("nij,lj->nli", rotation, start.local_points)
    axis = tips - start.base_points[None]
    s = axis / np.linalg.norm(axis, axis=2)[:, :, None]
    lines = np.concatenate([s, np.cross(tips - poses[:, None, :3], s)], axis=2)  # N x n x 6
    return np.asarray(np.einsum("nli,l,nlj->nij", lines, leg_damping, lines), dtype=np.float64)


def compliance_peaks(
    mech: Mechanism, poses: Array, frequencies: Array, damping: float | None = None, payload: Payload | None = None
) -> tuple[Array, NDArray[np.int8]]:
    """Max over ``frequencies`` [Hz] (and the natural frequencies among them) of sigma_max(G_tt) [m/N] at N poses, and the statuses.

    ``damping`` [N s/m] overrides every leg's (None: the model's). NaN where a pose is not
    analysed (its status: unreachable, singular).

    Raises:
        InvalidInputError: legs the batched frequencies do not take, no damping, bad frequencies.

    """
    f = np.asarray(frequencies, dtype=np.float64).ravel()
    if f.size == 0 or not np.isfinite(f).all() or (f <= 0.0).any():
        raise InvalidInputError("the band's frequencies must be finite and > 0 [Hz]")
    c = leg_damping_of(mech, damping)
    _refuse_joint_damping(mech)
    modes = mech.frequencies_many(poses, payload=payload)
    status = np.array(modes.status)
    peaks = np.full(status.shape[0], np.nan)
    good = np.flatnonzero(status == OK)
    for start in range(0, good.size, CHUNK):
        rows = good[start : start + CHUNK]
        completed = np.asarray(modes.poses)[rows]
        k = np.asarray(modes.stiffness_matrices)[rows]
        m = np.asarray(modes.mass_matrices)[rows]
        damp = damping_matrices(mech, completed, c)
        natural = np.asarray(modes.frequencies)[rows]
        inside = (natural >= f.min()) & (natural <= f.max())
        grid = np.concatenate([np.broadcast_to(f, (rows.size, f.size)), np.where(inside, natural, f[0])], axis=1)  # N x (F + 6)
        omega = 2.0 * np.pi * grid
        dynamic = k[:, None] - (omega**2)[:, :, None, None] * m[:, None] + 1j * omega[:, :, None, None] * damp[:, None]
        compliance = np.linalg.inv(dynamic)
        sigma = np.linalg.svd(compliance[:, :, :3, :3], compute_uv=False)[:, :, 0]
        peaks[rows] = sigma.max(axis=1)
    return peaks, status
