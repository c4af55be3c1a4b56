"""Reciprocal screw systems computed numerically (plain numpy).

A twist is (v; w): the velocity of the platform reference point and the angular
velocity; a wrench is (F; M) with M about the same point. A wrench is reciprocal to
a twist when it does no work on it, F.v + M.w = 0. All in base-frame axes.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

Matrix = NDArray[np.float64]

RANK_TOLERANCE = 1e-9
"""Singular values below this times the largest one count as zero."""


def twist_rank(twists: Matrix, tolerance: float = RANK_TOLERANCE) -> int:
    """Rank of a 6 x m set of twists (columns)."""
    if twists.shape[1] == 0:
        return 0
    s = np.linalg.svd(twists, compute_uv=False)
    return int(np.sum(s > tolerance * max(s[0], 1e-300)))


def reciprocal_wrenches(twists: Matrix, tolerance: float = RANK_TOLERANCE) -> Matrix:
    """Orthonormal basis (6 x k) of the wrenches reciprocal to every column of ``twists``.

    The reciprocity condition W^T T = 0 is a plain null space once a twist is read
    as (v; w) and a wrench as (F; M); the basis is the null space of T^T.
    """
    if twists.shape[1] == 0:
        return np.eye(6)
    _, s, vt = np.linalg.svd(twists.T, full_matrices=True)
    rank = int(np.sum(s > tolerance * max(s[0], 1e-300)))
    return vt[rank:].T.copy()


def complement_in(space: Matrix, subspace: Matrix, tolerance: float = RANK_TOLERANCE) -> Matrix:
    """Orthonormal basis of the part of ``space`` (6 x k) not in ``subspace`` (6 x c)."""
    if subspace.shape[1] == 0:
        return space
    projected = space - subspace @ (subspace.T @ space)
    u, s, _ = np.linalg.svd(projected, full_matrices=False)
    rank = int(np.sum(s > tolerance * max(s[0] if s.size else 0.0, 1e-300)))
    return u[:, :rank].copy()


def normalise_line_wrench(wrench: NDArray[np.float64], direction: NDArray[np.float64]) -> NDArray[np.float64]:
    """Scale a wrench so that its force part is a unit vector with positive ``direction`` component."""
    force = wrench[:3]
    norm = float(np.linalg.norm(force))
    scaled = wrench / norm
    if float(scaled[:3] @ direction) < 0.0:
        scaled = -scaled
    return scaled


def move_twist_reference(twists: Matrix, from_point: NDArray[np.float64], to_point: NDArray[np.float64]) -> Matrix:
    """Twists about ``from_point`` re-expressed about ``to_point``: v' = v + w x (to - from)."""
    r = to_point - from_point
    moved = twists.copy()
    moved[:3] += np.cross(twists[3:].T, r).T
    return moved


def rotation_twists_about(point: NDArray[np.float64], reference: NDArray[np.float64]) -> Matrix:
    """The three twists (6 x 3) of a spherical joint at ``point``, about ``reference``."""
    w = np.eye(3)
    v = np.cross(w, reference - point)
    return np.vstack([v.T, w])
