"""Closure, stiffness and solve for a chunk of poses in plain, vectorised numpy.

For every pose (x, y, z, roll, pitch, yaw) and limb i (paper eqs. 5-17):

    B_i = p + R b_i,   L_i = |B_i - A_i|,   s_i = (B_i - A_i) / L_i,
    $_i = (s_i; (R b_i) x s_i),   k_i = n_i / (a_i + b_i L_i) = 1 / C_i   (E_i A_i / L_i for a uniform rod),
    K = sum_i k_i $_i $_i^T,   D = K^-1 W,   VWI = 1 / (W^T D),   f_i = k_i $_i^T D.

Everything is computed on the scaled matrix K' = S K S, S = diag(1, 1, 1, 1/l,
1/l, 1/l), whose condition number decides singularity as in the single-pose path
(:func:`parastiff.stiffness.assembly.scaled_condition_number`). This module is
the reference implementation and the fallback when numba is not installed; it
decides singularity exactly, from the eigenvalues of K'.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ..crank_legs import crank_lines
from ..flexure import bending_torsion_stiffness
from ..geometry import BatchGeometry
from ..offset_cardans import offset_lines
from .rotations import rpy_matrices
from .status import OK, SINGULAR, UNREACHABLE

Array = NDArray[np.float64]


def limb_lines(geometry: BatchGeometry, poses: Array) -> tuple[Array, Array, Array]:
    """Unit line wrenches $_i (N x n x 6, about the reference point, base axes), lengths L_i and B_i - A_i."""
    rotated = np.einsum("nij,lj->nli", rpy_matrices(poses[:, 3:]), geometry.platform_points)
    legs = poses[:, None, :3] + rotated - geometry.base_points
    lengths = np.linalg.norm(legs, axis=2)
    s = legs / lengths[..., None]
    return np.concatenate([s, np.cross(rotated, s)], axis=2), lengths, legs


def reachable(geometry: BatchGeometry, lengths: Array) -> NDArray[np.bool_]:
    """Whether every limb length lies within its limits (within the length tolerance) and leaves every variable segment a length."""
    tol = geometry.length_tolerance
    return np.all((lengths >= geometry.lower_bounds()) & (lengths <= geometry.max_length + tol), axis=1)


def evaluate_numpy(
    geometry: BatchGeometry,
    poses: Array,
    wrench: Array,
    want_stiffness: bool = False,
    want_forces: bool = False,
) -> dict[str, Array]:
    """Evaluate a chunk of N completed poses; see the module docstring.

    Returns a dict with ``status`` (N, int8), ``vwi`` (N) [1/J], ``deflection``
    (N x 6) [m, rad], ``condition_number`` (N, scaled, dimensionless) and, on
    request, ``stiffness`` (N x 6 x 6) [N/m, N; N, N m/rad] and ``forces`` (N x n)
    [N, tension positive]. Entries of poses that are not OK are NaN (K is kept
    for singular poses).
    """
    n_pose = poses.shape[0]
    lines, lengths, legs = limb_lines(geometry, poses)
    offset_reached: NDArray[np.bool_] = np.ones(n_pose, dtype=bool)
    if geometry.offset is not None:  # offset Cardans: their closed form and wrench (:mod:`..offset_cardans`)
        rows = geometry.offset.rows
        rotated = legs[:, rows] + geometry.base_points[rows] - poses[:, None, :3]
        with np.errstate(all="ignore"):  # an unreachable pose's NaN is masked below
            offset, offset_lengths, reached = offset_lines(
                geometry.offset, geometry.base_points[rows], legs[:, rows] + geometry.base_points[rows], rotated, geometry.length_tolerance
            )
        finite: NDArray[np.bool_] = np.asarray(np.isfinite(offset).all(axis=2))
        lines[:, rows] = np.where(finite[..., None], offset, 0.0)  # a leg singularity leaves K singular
        lengths[:, rows] = offset_lengths
        offset_reached = np.asarray((reached | ~finite).all(axis=1) & np.isfinite(offset_lengths).all(axis=1))
    crank_k = None
    if geometry.cranks is not None:  # cranks: their closed form, unit rod lines and k through the crank (:mod:`..crank_legs`)
        rows = geometry.cranks.rows
        rotated = legs[:, rows] + geometry.base_points[rows] - poses[:, None, :3]
        with np.errstate(all="ignore"):  # an unreachable pose's NaN is masked below
            crank, crank_k, rod_lengths, reached = crank_lines(
                geometry.cranks, legs[:, rows] + geometry.base_points[rows], rotated, geometry.length_tolerance
            )
        drawn: NDArray[np.bool_] = np.asarray(np.isfinite(crank).all(axis=2))
        lines[:, rows] = np.where(drawn[..., None], crank, 0.0)
        lengths[:, rows] = rod_lengths
        offset_reached &= np.asarray(reached.all(axis=1))
    scale = np.array([1.0, 1.0, 1.0, *([1.0 / geometry.characteristic_length] * 3)])
    k_limb = geometry.stiffnesses(lengths)
    if crank_k is not None and geometry.cranks is not None:
        k_limb[:, geometry.cranks.rows] = np.where(np.isfinite(crank_k), crank_k, 0.0)
    scaled_lines = lines * scale
    k_scaled = np.einsum("nl,nla,nlb->nab", k_limb, scaled_lines, scaled_lines)
    if geometry.flexure is not None:  # legs that carry moments: their bending and torsion stiffness
        rotated = legs + geometry.base_points - poses[:, None, :3]
        k_scaled += bending_torsion_stiffness(geometry.flexure, legs, rotated) * np.outer(scale, scale)
    k_scaled = 0.5 * (k_scaled + np.swapaxes(k_scaled, 1, 2))
    status = np.where(reachable(geometry, lengths) & offset_reached, OK, UNREACHABLE).astype(np.int8)
    condition = np.full(n_pose, np.nan)
    vwi = np.full(n_pose, np.nan)
    deflection = np.full((n_pose, 6), np.nan)
    ok = status == OK
    if ok.any():
        eig, vec = np.linalg.eigh(k_scaled[ok])
        magnitude = np.abs(eig)
        cond = magnitude.max(axis=1) / np.maximum(magnitude.min(axis=1), 1e-300)
        condition[ok] = cond
        good = cond < geometry.max_condition
        idx = np.flatnonzero(ok)
        status[idx[~good]] = SINGULAR
        idx, eig, vec = idx[good], eig[good], vec[good]
        w_scaled = wrench * scale
        d_scaled = np.einsum("nij,nj,nkj,k->ni", vec, 1.0 / eig, vec, w_scaled)
        deflection[idx] = d_scaled * scale
        work = d_scaled @ w_scaled
        with np.errstate(divide="ignore"):
            vwi[idx] = np.where(work > 0, 1.0 / np.where(work > 0, work, 1.0), np.inf)
    out = {"status": status, "vwi": vwi, "deflection": deflection, "condition_number": condition}
    if want_stiffness:
        stiffness = k_scaled / np.outer(scale, scale)
        stiffness[status == UNREACHABLE] = np.nan
        out["stiffness"] = stiffness
    if want_forces:
        forces = np.full((n_pose, geometry.n_limbs), np.nan)
        good = status == OK
        forces[good] = k_limb[good] * np.einsum("nla,na->nl", lines[good], deflection[good])
        out["forces"] = forces
    return out
