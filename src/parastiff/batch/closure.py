"""Batched closure: rotation matrices of N poses and the solve of coordinates left free.

For a US/UPS limb the loop closes in closed form once the platform pose is known:
B_i = p + R b_i and the limb's joints follow A_i -> B_i, so closing N poses is the
array expression below. Coordinates that are not given are solved by Newton's
method on leg lengths, vectorised over the poses (:func:`solve_leg_lengths`): the
position of a spherical 3-UPS/3-US from its fixed-length limbs, or the whole pose
from actuator lengths (forward kinematics). Plain numpy: the single-pose path
(``Mechanism.at``, ``Mechanism.forward``) uses the same function with N = 1.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ..conventions import POSE_COORDINATES
from .geometry import BatchGeometry
from .kernels.rotations import rpy_matrices, rpy_rate_matrices

Array = NDArray[np.float64]

NEWTON_ITERATIONS = 50
NEWTON_TOLERANCE = 1e-14
"""Largest fixed-length residual [m] at which the Newton iteration stops."""


def solve_leg_lengths(
    anchors: Array,
    local_points: Array,
    targets: Array,
    poses: Array,
    free: NDArray[np.intp],
    tolerance: float = NEWTON_TOLERANCE,
) -> tuple[Array, NDArray[np.bool_]]:
    """Newton's method on leg lengths: solve pose coordinates so that |p + R b_i - a_i| = L_i.

    The one iteration both paths use: completing a partial pose from the
    fixed-length limbs (``Mechanism.at`` and ``analyze_many``) and forward
    kinematics from actuator lengths (``Mechanism.forward``). Poses are
    ``[x, y, z, roll, pitch, yaw]`` [m, rad]; the analytic Jacobian rows are
    dL_i = s_i . dp + (R b_i x s_i) . E d(rpy), with E from
    :func:`rpy_rate_matrices`. Square systems are solved exactly, others in the
    least-squares sense (pseudo-inverse).

    Args:
        anchors: a_i, m x 3 base joint centres [m].
        local_points: b_i, m x 3 platform joint centres in the platform frame [m].
        targets: the lengths L_i wanted, m or N x m [m].
        poses: N x 6 start poses; the coordinates not in ``free`` stay as given.
        free: indices (into the pose vector) of the coordinates to solve.
        tolerance: largest length residual [m] at which a pose counts as solved.

    Returns:
        the N x 6 solved poses (a new array) and a mask of the poses that converged
        to ``tolerance`` within the iteration limit with finite values.

    """
    out = np.array(poses, dtype=np.float64, copy=True)
    lengths_wanted = np.broadcast_to(np.asarray(targets, dtype=np.float64), (out.shape[0], anchors.shape[0]))
    converged = np.zeros(out.shape[0], dtype=bool)
    active = np.arange(out.shape[0])
    for _ in range(NEWTON_ITERATIONS):
        x = out[active]
        rotated = np.einsum("nij,lj->nli", rpy_matrices(x[:, 3:]), local_points)
        legs = x[:, None, :3] + rotated - anchors
        lengths = np.sqrt((legs * legs).sum(axis=2))
        r = lengths - lengths_wanted[active]
        done = np.abs(r).max(axis=1) < tolerance
        converged[active[done]] = True
        keep = ~done
        active, x, r, legs, lengths, rotated = active[keep], x[keep], r[keep], legs[keep], lengths[keep], rotated[keep]
        if active.size == 0:
            break
        s = legs / lengths[..., None]
        jac = np.concatenate([s, np.einsum("nli,nij->nlj", np.cross(rotated, s), rpy_rate_matrices(x[:, 3:]))], axis=2)[:, :, free]
        if jac.shape[1] == jac.shape[2]:
            ok = np.abs(np.linalg.det(jac)) > 1e-300
            step = np.zeros((active.size, free.size))
            step[ok] = np.linalg.solve(jac[ok], r[ok][..., None])[..., 0]
            active, step = active[ok], step[ok]
        else:
            step = np.einsum("nij,nj->ni", np.linalg.pinv(jac), r)
        out[active[:, None], free] -= step
    converged &= np.all(np.isfinite(out), axis=1)
    return out, converged


def solve_free_coordinates(geometry: BatchGeometry, poses: Array, solved: tuple[str, ...]) -> tuple[Array, NDArray[np.bool_]]:
    """Solve the pose coordinates named in ``solved`` so that every fixed-length limb keeps its length.

    Like :meth:`Mechanism.at` with a partial pose, the iteration starts from the
    home pose's values of the solved coordinates (the values in ``poses`` are
    ignored for them); see :func:`solve_leg_lengths`.

    Returns:
        the completed N x 6 poses (``poses`` itself when nothing is solved) and
        a mask of the poses where it converged.

    """
    if not solved:
        return poses, np.ones(poses.shape[0], dtype=bool)  # nothing to solve: no copy of N x 6 poses
    free = np.array([POSE_COORDINATES.index(c) for c in solved], dtype=np.intp)
    fixed = np.flatnonzero(geometry.fixed_length)
    start = np.array(poses, dtype=np.float64, copy=True)
    start[:, free] = geometry.home_pose[free]
    return solve_leg_lengths(geometry.base_points[fixed], geometry.platform_points[fixed], geometry.min_length[fixed], start, free)
