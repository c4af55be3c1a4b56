"""Crank-driven legs (R-S-S) in the batch: the crank angle in closed form, the rod's line and its stiffness.

A crank turns about a fixed axis (unit a through c); the ball at its end starts at S0
(home, base frame), so S(t) = c + R(a, t)(S0 - c); a rod of fixed length l joins it to
the platform's ball at B = p + R b. With v = S0 - c split along a and across it (v_perp,
w = a x v_perp, both of length rho) and q = B - c - (a . v) a,

    |S(t) - B|^2 = l^2  <=>  A cos t + B' sin t = C,   A = 2 v_perp . q,  B' = 2 w . q,
                                                      C = rho^2 + |q|^2 - l^2,

two roots (the one nearest zero is taken; none when |C| > sqrt(A^2 + B'^2): unreachable).
The rod carries a force along its unit line e = (B - S) / l; a unit crank torque puts
1/m of it there, m = a . ((B - c) x e) the line's moment about the crank axis. With the
motor's k_theta [N m/rad] and the rod's c_rod [m/N] in series through the crank, the leg
contributes k u u^T on the unit line wrench u = (e; (B - P) x e),

    k = 1 / (m^2 / k_theta + c_rod),

the same K as :mod:`parastiff.kinematics.general_limbs` (w = u / m, C = 1/k_theta + c_rod / m^2)
and the rod's force k u . D. Plain numpy (the reference); compiled in :mod:`.kernels.compiled_offset`.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from .offset_cardans import LegConstants

Array = NDArray[np.float64]

(K_A, K_C, K_V) = (0, 3, 6)
"""Columns of a crank leg's constants in :attr:`CrankLegs.table`: the axis a, a point c on it, v = S0 - c (three each, base frame)."""
(K_ROD, K_LO, K_HI, K_INV_THETA, K_ROD_COMPLIANCE) = range(9, 14)
"""The rod's length l [m], the crank angle's limits [rad] (+-inf where none binds), 1 / k_theta [rad/(N m)], c_rod [m/N]."""
N_CRANK = 14


CrankLegs = LegConstants
"""The crank-driven legs' constants (columns ``K_*``, :data:`N_CRANK` of them)."""


def _dot(a: Array, b: Array) -> Array:
    return (a * b).sum(axis=-1)


def crank_angles(legs: CrankLegs, targets: Array, tolerance: float) -> tuple[Array, Array, NDArray[np.bool_]]:
    """The crank angles t [rad] (... x m) that bring rods of their own length to ``targets`` (... x m x 3 [m]), the crank balls S(t) [m] and a reach mask.

    The mask is False where no root exists or a crank is outside its limits by more than ``tolerance`` [rad].
    """
    t = legs.table
    a, c, v = t[:, K_A : K_A + 3], t[:, K_C : K_C + 3], t[:, K_V : K_V + 3]
    rod = t[:, K_ROD]
    along = _dot(a, v)[:, None] * a
    v_perp = v - along
    w = np.cross(a, v_perp)
    q = targets - c - along
    big_a, big_b = 2.0 * _dot(v_perp, q), 2.0 * _dot(w, q)
    big_c = _dot(v_perp, v_perp) + _dot(q, q) - rod * rod
    rho = np.hypot(big_a, big_b)
    ratio = big_c / np.where(rho > 0, rho, 1.0)
    reached = (np.abs(ratio) <= 1.0) & (rho > 0)
    ratio = np.clip(ratio, -1.0, 1.0)
    root = np.sqrt(1.0 - ratio * ratio)
    sigma = np.where(big_b < 0.0, 1.0, -1.0)  # the root of the larger cosine: nearest zero
    inv_rho = np.where(rho > 0, 1.0 / np.where(rho > 0, rho, 1.0), 0.0)
    cos_t = (big_a * ratio - sigma * big_b * root) * inv_rho
    sin_t = (big_b * ratio + sigma * big_a * root) * inv_rho
    angle = np.arctan2(sin_t, cos_t)
    reached &= (angle >= t[:, K_LO] - tolerance) & (angle <= t[:, K_HI] + tolerance)
    ball = c + along + v_perp * cos_t[..., None] + w * sin_t[..., None]
    return angle, ball, reached


def crank_lines(legs: CrankLegs, targets: Array, levers: Array, tolerance: float) -> tuple[Array, Array, Array, NDArray[np.bool_]]:
    """Unit line wrenches u (N x m x 6), their stiffness k (N x m) [N/m], the rod lengths (N x m) [m] and a reach mask (N x m).

    Args:
        legs: the legs' constants.
        targets: B = p + R b of every pose (N x m x 3) [m].
        levers: r = B - P (N x m x 3) [m].
        tolerance: accepted violation of the crank's limits [rad].

    """
    t = legs.table
    a, c = t[:, K_A : K_A + 3], t[:, K_C : K_C + 3]
    _, ball, reached = crank_angles(legs, targets, tolerance)
    rod_vector = targets - ball
    lengths = np.sqrt(_dot(rod_vector, rod_vector))
    e = rod_vector / lengths[..., None]
    moment = _dot(a, np.cross(targets - c, e))
    k = 1.0 / (moment * moment * t[:, K_INV_THETA] + t[:, K_ROD_COMPLIANCE])
    return np.concatenate([e, np.cross(levers, e)], axis=-1), k, lengths, reached
