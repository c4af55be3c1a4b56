"""Offset-Cardan legs in the batch: the closed form of a Cardan whose two axes miss each other, a slide and a ball.

A leg of two revolutes (axes a1 through p1, fixed, and a2 through p2, turned by the
first), a slide along u (perpendicular to a2) and a spherical joint at B, written at the
zero configuration (product of exponentials, base frame). For a wanted B (B = p + R b):

- the first angle: a rotation about a2 keeps the component along a2, and the slide moves
  across a2, so the target seen from link 1, X(t1) = R(a1, -t1)(B - p1) + p1 - p2, must
  have a2 . X = a2 . (B0 - p2): alpha cos t1 + beta sin t1 = gamma, two roots (the one
  nearest zero is taken; none when |gamma| > sqrt(alpha^2 + beta^2): unreachable);
- the slide: |X|^2 = |c + d u|^2 with c = B0 - p2, the root that is zero at home;
- the second angle: the one turning c + d u onto X about a2 (subproblem 1).

The leg transmits one wrench, a force through B along the line that meets both revolute
axes, s ~ (a1 x (B - p1)) x (a2' x (B - p2')), scaled so that its reciprocal product with
the slide's twist is 1: f = s / |s . u'| (its force part along A -> B), the wrench
(f; (B - P) x f) of a unit actuator force, and K_i = k_i f f^T as in
:mod:`parastiff.kinematics.general_limbs`, k_i the leg's components at |A B|. Plain numpy
(the reference and the fallback); the compiled kernel is :mod:`.kernels.compiled_offset`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]

(O_A1, O_P1, O_A2, O_P2, O_U, O_B0) = (0, 3, 6, 9, 12, 15)
"""Columns of a leg's constants in :attr:`OffsetCardans.table`: a1, p1, a2, p2, u, B0 (three each, base frame at home)."""
(O_LO1, O_HI1, O_LO2, O_HI2, O_DLO, O_DHI) = range(18, 24)
"""The two angles' limits [rad] (+-inf where none binds) and the slide's [m]."""
N_OFFSET = 24


@dataclass(frozen=True, eq=False)
class LegConstants:
    """The constants of a mechanism's general legs of one kind, for the batch (read-only).

    Attributes:
        rows: their rows among the mechanism's limbs (m).
        table: m x k constants (for offset Cardans the columns named above, :data:`N_OFFSET`; for
            cranks those of :mod:`.crank_legs`), SI.
        names: their limb names.

    """

    rows: NDArray[np.intp]
    table: Array
    names: tuple[str, ...]


OffsetCardans = LegConstants
"""The offset-Cardan legs' constants (columns ``O_*``)."""


def _rotate(axes: Array, angles: Array, v: Array) -> Array:
    """R(a, t) v by Rodrigues' formula, broadcast over leading dimensions (a, v: ... x 3; t: ...)."""
    c, s = np.cos(angles)[..., None], np.sin(angles)[..., None]
    return v * c + np.cross(axes, v) * s + axes * (axes * v).sum(axis=-1, keepdims=True) * (1.0 - c)


def _dot(a: Array, b: Array) -> Array:
    return (a * b).sum(axis=-1)


def offset_joints(legs: OffsetCardans, targets: Array, tolerance: float) -> tuple[Array, Array, Array, NDArray[np.bool_]]:
    """The two angles t1, t2 [rad], the slide d [m] (each ... x m) that put the legs' balls at ``targets`` (... x m x 3 [m]), and a reach mask.

    The mask is False where no root exists or a joint is outside its limits by more than
    ``tolerance`` [m or rad].
    """
    t = legs.table
    a1, p1, a2, p2, u, b0 = (t[:, k : k + 3] for k in (O_A1, O_P1, O_A2, O_P2, O_U, O_B0))
    v = targets - p1
    a12 = _dot(a2, a1)
    a1v = _dot(a1, v)
    alpha = _dot(a2, v) - a12 * a1v
    beta = -_dot(a2, np.cross(a1, v))
    gamma = _dot(a2, b0 - p1) - a12 * a1v
    rho = np.hypot(alpha, beta)
    ratio = gamma / np.where(rho > 0, rho, 1.0)
    solvable = (np.abs(ratio) <= 1.0) & (rho > 0)
    phi, spread = np.arctan2(beta, alpha), np.arccos(np.clip(ratio, -1.0, 1.0))
    roots = np.stack([phi + spread, phi - spread])
    roots = np.arctan2(np.sin(roots), np.cos(roots))  # wrapped to (-pi, pi]
    t1 = np.where(np.abs(roots[0]) <= np.abs(roots[1]), roots[0], roots[1])
    x = _rotate(np.broadcast_to(a1, v.shape), -t1, v) + p1 - p2
    c = b0 - p2
    cu = _dot(c, u)
    discriminant = cu * cu - _dot(c, c) + _dot(x, x)
    solvable &= discriminant >= 0.0
    d = -cu + np.where(cu >= 0.0, 1.0, -1.0) * np.sqrt(np.maximum(discriminant, 0.0))
    y = c + d[..., None] * u
    y_perp = y - a2 * _dot(a2, y)[..., None]
    x_perp = x - a2 * _dot(a2, x)[..., None]
    t2 = np.arctan2(_dot(a2, np.cross(y_perp, x_perp)), _dot(y_perp, x_perp))
    tol = tolerance
    inside = (t1 >= t[:, O_LO1] - tol) & (t1 <= t[:, O_HI1] + tol) & (t2 >= t[:, O_LO2] - tol) & (t2 <= t[:, O_HI2] + tol)
    inside &= (d >= t[:, O_DLO] - tol) & (d <= t[:, O_DHI] + tol)
    return t1, t2, d, solvable & inside


def offset_slides(legs: OffsetCardans, t1: Array, t2: Array) -> Array:
    """The slides' directions u' = R(a1, t1) R(a2, t2) u (... x m x 3) at the angles t1, t2 [rad]."""
    t = legs.table
    a1, a2, u = (t[:, k : k + 3] for k in (O_A1, O_A2, O_U))
    shape = (*np.shape(t1), 3)
    return _rotate(np.broadcast_to(a1, shape), t1, _rotate(np.broadcast_to(a2, shape), t2, np.broadcast_to(u, shape)))


def offset_forces(legs: OffsetCardans, base_points: Array, targets: Array, t1: Array, t2: Array) -> Array:
    """The force f [1] (... x m x 3) a unit slide force puts through each ball, pointing from A (``base_points``, m x 3) to B."""
    t = legs.table
    a1, p1, a2, p2 = (t[:, k : k + 3] for k in (O_A1, O_P1, O_A2, O_P2))
    v = targets - p1
    a1b = np.broadcast_to(a1, v.shape)
    a2_now = _rotate(a1b, t1, np.broadcast_to(a2, v.shape))
    p2_now = _rotate(a1b, t1, np.broadcast_to(p2 - p1, v.shape)) + p1
    u_now = offset_slides(legs, t1, t2)
    s = np.cross(np.cross(a1, v), np.cross(a2_now, targets - p2_now))
    axis = targets - base_points
    s = s * np.where(_dot(s, axis) < 0.0, -1.0, 1.0)[..., None]
    return s / np.abs(_dot(s, u_now))[..., None]


def offset_lines(
    legs: OffsetCardans, base_points: Array, targets: Array, levers: Array, tolerance: float
) -> tuple[Array, Array, NDArray[np.bool_]]:
    """The scaled wrenches (f; r x f) (N x m x 6), |A B| (N x m) [m] and a reachability mask (N x m) of the offset legs.

    Args:
        legs: the legs' constants.
        base_points: their A (m x 3) [m].
        targets: B = p + R b of every pose (N x m x 3) [m].
        levers: r = B - P (N x m x 3) [m].
        tolerance: accepted violation of a joint limit [m or rad].

    """
    t1, t2, _, reached = offset_joints(legs, targets, tolerance)
    f = offset_forces(legs, base_points, targets, t1, t2)
    axis = targets - base_points
    lengths = np.sqrt(_dot(axis, axis))
    return np.concatenate([f, np.cross(levers, f)], axis=-1), lengths, reached
