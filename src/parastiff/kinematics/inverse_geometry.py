"""Closed-form starts for the loop-closure solver (plain numpy, all limbs at once).

For a limb whose base joint is a U (or an S with its spin joint left at zero) and
whose prismatic joint slides along A->B, the joint coordinates that turn the unit
vector p (A->B at the zero configuration) onto the wanted direction q solve
Paden-Kahan subproblem 2 (Murray, Li and Sastry, "A Mathematical Introduction to
Robotic Manipulation", 1994, section 3.2):

    exp(a1 t1) exp(a2 t2) p = q,   with   c = exp(a2 t2) p = exp(-a1 t1) q
    c = alpha a1 + beta a2 +/- gamma (a1 x a2),
    alpha = ((a1.a2)(a2.p) - a1.q) / ((a1.a2)^2 - 1),
    beta  = ((a1.a2)(a1.q) - a2.p) / ((a1.a2)^2 - 1),
    gamma^2 = (1 - alpha^2 - beta^2 - 2 alpha beta (a1.a2)) / |a1 x a2|^2.

Subproblem 1 then gives each angle. Since p and the axes are fixed per limb, the
angles reduce to dot products with per-limb constants:

    t2 = atan2(c.(a2 x p_perp), c.p_perp),  p_perp = p - a2 (a2.p)
    t1 = atan2(c.(q x a1), c.q - (a1.q)^2).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..spatial import cross

Rows = NDArray[np.float64]


def _dot(a: Rows, b: Rows) -> NDArray[np.float64]:
    return (a * b).sum(axis=1)


@dataclass(frozen=True)
class TwoAxisSolver:
    """Subproblem 2 for a stack of limbs, with everything that depends only on the limb precomputed.

    Build it with :meth:`of` from the axes ``a1``, ``a2`` (n x 3, unit, intersecting)
    and the unit vectors ``p`` (n x 3) they turn.
    """

    axis1: Rows
    axis2: Rows
    normal: Rows
    c12: NDArray[np.float64]
    a2p: NDArray[np.float64]
    denominator: NDArray[np.float64]
    normal_sq: NDArray[np.float64]
    # c.w2 and c.p_perp are linear in (alpha, beta, gamma): their coefficients
    w2_coefficients: Rows
    pp_coefficients: Rows
    valid: NDArray[np.bool_]

    @classmethod
    def of(cls, axis1: Rows, axis2: Rows, p: Rows) -> TwoAxisSolver:
        """Precompute the per-limb constants."""
        c12 = _dot(axis1, axis2)
        denominator = c12 * c12 - 1.0
        valid = np.abs(denominator) > 1e-12
        normal = cross(axis1, axis2)
        a2p = _dot(axis2, p)
        p_perp = p - axis2 * a2p[:, None]
        w2 = cross(axis2, p_perp)
        basis = (axis1, axis2, normal)
        return cls(
            axis1=axis1,
            axis2=axis2,
            normal=normal,
            c12=c12,
            a2p=a2p,
            denominator=np.where(valid, denominator, 1.0),
            normal_sq=np.maximum(_dot(normal, normal), 1e-300),
            w2_coefficients=np.stack([_dot(v, w2) for v in basis], axis=1),
            pp_coefficients=np.stack([_dot(v, p_perp) for v in basis], axis=1),
            valid=valid,
        )

    def solve(self, q: Rows) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.bool_]]:
        """Angles (t1, t2) [rad] turning each p onto the unit rows of ``q``.

        Of the two solutions the one nearest to (0, 0) is returned; the mask is
        False where q cannot be reached (or the axes are parallel).
        """
        a1q = _dot(self.axis1, q)
        alpha = (self.c12 * self.a2p - a1q) / self.denominator
        beta = (self.c12 * a1q - self.a2p) / self.denominator
        gamma_sq = (1.0 - alpha * alpha - beta * beta - 2.0 * alpha * beta * self.c12) / self.normal_sq
        ok = self.valid & (gamma_sq > -1e-12)
        gamma = np.sqrt(np.maximum(gamma_sq, 0.0))
        m = cross(q, self.axis1)
        a2q, nq = _dot(self.axis2, q), _dot(self.normal, q)
        a2m, nm = _dot(self.axis2, m), _dot(self.normal, m)
        wa, wb, wg = self.w2_coefficients.T
        pa, pb, pg = self.pp_coefficients.T
        best_t1 = best_t2 = np.zeros(0)
        for k, g in enumerate((gamma, -gamma)):
            t2 = np.arctan2(alpha * wa + beta * wb + g * wg, alpha * pa + beta * pb + g * pg)
            t1 = np.arctan2(beta * a2m + g * nm, alpha * a1q + beta * a2q + g * nq - a1q * a1q)
            if k == 0:
                best_t1, best_t2 = t1, t2
            else:
                nearer = t1 * t1 + t2 * t2 < best_t1 * best_t1 + best_t2 * best_t2
                best_t1 = np.where(nearer, t1, best_t1)
                best_t2 = np.where(nearer, t2, best_t2)
        return best_t1, best_t2, ok
