"""Load-dependent stiffness of two-force legs: K_T = K_e + K_g - G (plain numpy).

Leg i, from its base joint A_i to its platform joint B_i, has unit vector s_i,
length L_i, lever b_i = B_i - P about the platform reference point P, and carries
the axial force t_i (positive in tension). Its line wrench on the platform is
$_i = (s_i; b_i x s_i), and equilibrium with the applied wrench W (about P, base
axes) reads sum_i t_i $_i = W. For a small platform twist D = (dp; dtheta), with
rotations R <- exp([dtheta]x) R, the platform joint moves by dB = dp - [b]x dtheta,
so ds = Pi dB / L with Pi = I - s s^T, db = -[b]x dtheta, and

    d(t $) = dt $ + t (ds; db x s + b x ds)

The first term is the elastic part (dt = k $^T D, k = 1/C the leg's axial
stiffness: K_e = sum_i k_i $_i $_i^T, the paper's eq. 11); the second the
geometric part, per leg (the form of Griffis and Duffy 1993, "Global stiffness
modeling of a class of simple compliant couplings", Mech. Mach. Theory 28(2))

    K_g,i = t_i [ Pi/L           -Pi [b]x / L
                  [b]x Pi / L     [s]x [b]x - [b]x Pi [b]x / L ]

whose only asymmetric piece is t_i [s]x [b]x in the rotation block, with skew part
-t_i [b x s]x / 2: summed, -[M]x / 2 with M = sum_i t_i b_i x s_i the moment of the
load about P. A pure force at P leaves K_T symmetric; a moment does not (the
stiffness of a loaded spatial mechanism is not symmetric in general: Howard, Zefran
and Kumar 1998, "On the 6 x 6 Cartesian stiffness matrix for three-dimensional
motions", Mech. Mach. Theory 33(4)).

A weight F applied at a point r = c - P fixed in the platform turns with it: its
moment about P changes by dM = [F]x [r]x dtheta, so the load's own stiffness
G = [[0, 0], [0, [F]x [r]x]] enters as K_T = K_e + K_g - G (an external wrench
fixed in base axes and applied at P has none).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ..spatial import skew
from ..stiffness.reference_point import load_stiffness as load_stiffness  # G moves a reference point too; defined there

Matrix = NDArray[np.float64]
Vector = NDArray[np.float64]


def elastic_stiffness(base_points: Matrix, platform_points: Matrix, reference_point: Vector, stiffness: Vector) -> Matrix:
    """K_e = sum_i k_i $_i $_i^T [N/m, N, N m/rad] of n two-force legs (A, B: n x 3 [m]; k: n [N/m])."""
    axis = platform_points - base_points
    s = axis / np.linalg.norm(axis, axis=1)[:, None]
    wrenches = np.hstack([s, np.cross(platform_points - reference_point, s)])
    return (wrenches.T * stiffness) @ wrenches


def geometric_stiffness(base_points: Matrix, platform_points: Matrix, reference_point: Vector, tensions: Vector) -> Matrix:
    """K_g = sum_i t_i d$_i/dD (6 x 6) of n two-force legs carrying axial forces ``tensions`` [N] (module docstring)."""
    k = np.zeros((6, 6))
    for a, b_point, t in zip(base_points, platform_points, tensions, strict=True):
        axis = b_point - a
        length = float(np.linalg.norm(axis))
        s = axis / length
        project = np.eye(3) - np.outer(s, s)
        b = skew(b_point - reference_point)
        k[:3, :3] += t * project / length
        k[:3, 3:] -= t * project @ b / length
        k[3:, :3] += t * b @ project / length
        k[3:, 3:] += t * (skew(s) @ b - b @ project @ b / length)
    return k


def symmetric_part(k: Matrix) -> Matrix:
    """(K + K^T) / 2."""
    return 0.5 * (k + k.T)


def asymmetry(k: Matrix) -> float:
    """|K - K^T| / |K + K^T| (Frobenius norms): 0 for a symmetric K."""
    total = float(np.linalg.norm(k + k.T))
    return float(np.linalg.norm(k - k.T)) / total if total > 0.0 else 0.0
