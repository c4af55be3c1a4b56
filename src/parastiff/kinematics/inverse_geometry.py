"""Closed-form starts for the loop-closure solver (plain numpy).

For a limb whose base joint is a U (or an S with its spin joint left at zero) and
whose prismatic joint slides along A->B, the joint coordinates that put the
platform joint centre at B follow from Paden-Kahan subproblems 1 and 2 (Murray,
Li and Sastry, "A Mathematical Introduction to Robotic Manipulation", 1994,
section 3.2) on the joint axes at the zero configuration.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

Vector = NDArray[np.float64]


def rotation_angle_onto(axis: Vector, u: Vector, v: Vector) -> float:
    """Subproblem 1: the angle [rad] about unit ``axis`` that turns ``u`` towards ``v``."""
    up = u - axis * (axis @ u)
    vp = v - axis * (axis @ v)
    return float(np.arctan2(axis @ np.cross(up, vp), up @ vp))


def two_axis_angles(axis1: Vector, axis2: Vector, p: Vector, q: Vector) -> tuple[float, float] | None:
    """Subproblem 2: angles (t1, t2) [rad] with exp(axis1 t1) exp(axis2 t2) p = q.

    ``p`` and ``q`` are unit vectors, the axes unit vectors through one point.
    Returns the solution nearest to (0, 0), or None when q cannot be reached.
    """
    c12 = float(axis1 @ axis2)
    denominator = c12 * c12 - 1.0
    if abs(denominator) < 1e-12:
        return None
    alpha = (c12 * (axis2 @ p) - axis1 @ q) / denominator
    beta = (c12 * (axis1 @ q) - axis2 @ p) / denominator
    normal = np.cross(axis1, axis2)
    gamma_sq = (1.0 - alpha * alpha - beta * beta - 2.0 * alpha * beta * c12) / float(normal @ normal)
    if gamma_sq < -1e-12:
        return None
    gamma = float(np.sqrt(max(gamma_sq, 0.0)))
    best: tuple[float, float] | None = None
    for sign in (1.0, -1.0):
        c = alpha * axis1 + beta * axis2 + sign * gamma * normal
        t2 = rotation_angle_onto(axis2, p, c)
        t1 = rotation_angle_onto(axis1, c, q)
        if best is None or t1 * t1 + t2 * t2 < best[0] ** 2 + best[1] ** 2:
            best = (t1, t2)
    return best
