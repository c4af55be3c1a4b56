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

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from numpy.typing import NDArray

from ..spatial import cross

Rows = NDArray[np.float64]


def _dot(a: Rows, b: Rows) -> NDArray[np.float64]:
    return (a * b).sum(axis=1)


_BRANCHES = np.array([[[1.0]], [[-1.0]]])
"""The two signs of gamma, broadcasting over (limb, component)."""


@dataclass(frozen=True)
class TwoAxisSolver:
    """Subproblem 2 for a stack of limbs, with everything that depends only on the limb precomputed.

    Build it with :meth:`of` from the axes ``a1``, ``a2`` (n x 3, unit, intersecting)
    and the unit vectors ``p`` (n x 3) they turn. With n = a1 x a2 and the
    projections x = a1.q, y = a2.q, z = n.q, u = (a1 x n).q (one matrix product for
    all limbs), alpha and beta are affine in x and gamma^2 is quadratic in x:

        alpha = A0 + A1 x,  beta = B0 + B1 x,  gamma^2 = G0 + G1 x + G2 x^2,
        t1 = atan2(beta z + gamma u, x (alpha - x) + beta y + gamma z),
        t2 = atan2(N0 + N1 x + gamma w2.n, M0 + M1 x + gamma p_perp.n),

    with M, N the coefficients of c.p_perp and c.(a2 x p_perp) for
    c = alpha a1 + beta a2 + gamma n. So the four arguments of the two atan2 and
    gamma^2 are one product of per-limb coefficients with the features
    (1, x, y, z, u, x^2, xy, xz), plus gamma times a second such product. Of the
    two signs of gamma, the one of n.p brings c nearest to p (|t2| smallest) and
    the one of n.q brings c nearest to q (|t1| smallest); where they agree that
    branch is the one nearest to (0, 0), and only where they do not are both
    branches computed and compared.
    """

    axis1: Rows
    axis2: Rows
    projections: NDArray[np.float64]  # n x 4 x 3: rows a1, a2, n, a1 x n
    polynomial: NDArray[np.float64]  # n x 5 x 8: Re t1, Im t1, Re t2, Im t2, gamma^2 on the features
    gamma_factor: NDArray[np.float64]  # n x 4 x 8: what multiplies gamma in the first four
    home_branch: NDArray[np.float64]  # sign of n.p (+1 where n.p = 0)
    valid: NDArray[np.bool_]

    @classmethod
    def of(cls, axis1: Rows, axis2: Rows, p: Rows) -> TwoAxisSolver:
        """Precompute the per-limb constants."""
        c12 = _dot(axis1, axis2)
        denominator = c12 * c12 - 1.0
        valid = np.abs(denominator) > 1e-12
        denominator = np.where(valid, denominator, 1.0)
        normal = cross(axis1, axis2)
        normal_sq = np.maximum(_dot(normal, normal), 1e-300)
        a2p = _dot(axis2, p)
        p_perp = p - axis2 * a2p[:, None]
        w2 = cross(axis2, p_perp)
        a0, a1 = c12 * a2p / denominator, -1.0 / denominator
        b0, b1 = -a2p / denominator, c12 / denominator
        wa, wb, wg = _dot(axis1, w2), _dot(axis2, w2), _dot(normal, w2)
        pa, pb, pg = _dot(axis1, p_perp), _dot(axis2, p_perp), _dot(normal, p_perp)
        n = axis1.shape[0]
        polynomial = np.zeros((n, 5, 8))  # features: 1, x, y, z, u, x^2, xy, xz
        polynomial[:, 0, 1], polynomial[:, 0, 2], polynomial[:, 0, 5], polynomial[:, 0, 6] = a0, b0, a1 - 1.0, b1
        polynomial[:, 1, 3], polynomial[:, 1, 7] = b0, b1
        polynomial[:, 2, 0], polynomial[:, 2, 1] = a0 * pa + b0 * pb, a1 * pa + b1 * pb
        polynomial[:, 3, 0], polynomial[:, 3, 1] = a0 * wa + b0 * wb, a1 * wa + b1 * wb
        polynomial[:, 4, 0] = (1.0 - a0 * a0 - b0 * b0 - 2.0 * c12 * a0 * b0) / normal_sq
        polynomial[:, 4, 1] = -2.0 * (a0 * a1 + b0 * b1 + c12 * (a0 * b1 + a1 * b0)) / normal_sq
        polynomial[:, 4, 5] = -(a1 * a1 + b1 * b1 + 2.0 * c12 * a1 * b1) / normal_sq
        gamma_factor = np.zeros((n, 4, 8))
        gamma_factor[:, 0, 3], gamma_factor[:, 1, 4], gamma_factor[:, 2, 0], gamma_factor[:, 3, 0] = 1.0, 1.0, pg, wg
        projections = np.stack([axis1, axis2, normal, cross(axis1, normal)], axis=1)
        home_branch = np.where(_dot(normal, p) < 0.0, -1.0, 1.0)
        return cls(
            axis1=axis1,
            axis2=axis2,
            projections=projections,
            polynomial=polynomial,
            gamma_factor=gamma_factor,
            home_branch=home_branch,
            valid=valid,
        )

    @cached_property
    def stacked(self) -> _StackedSolver | None:
        """The same constants as two dense matrices, for a stack of at most :data:`STACKED_LIMIT` limbs (else None)."""
        if self.axis1.shape[0] > STACKED_LIMIT:
            return None
        return _StackedSolver.of(self.projections, self.polynomial, self.gamma_factor, self.home_branch, self.valid)

    def solve_pair(self, q: Rows) -> tuple[NDArray[np.float64], NDArray[np.bool_], bool]:
        """:meth:`solve` as (t1; t2) stacked (2 x n) [rad], the mask, and whether every limb is reached."""
        if self.stacked is None:
            t1, t2, ok = self.solve_per_limb(q)
            return np.stack([t1, t2]), ok, bool(ok.all())
        return self.solve_projected(self.stacked.project(q))

    def solve_projected(self, projected: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.bool_], bool]:
        """:meth:`solve_pair` from the projections x, y, z, u (4 x n) of the unit targets (a stack of at most :data:`STACKED_LIMIT`)."""
        assert self.stacked is not None
        angles, gamma_sq, smallest = self.stacked.angles(projected)
        ok = gamma_sq > -1e-12
        if not self.stacked.all_valid:
            ok &= self.valid
        return angles, ok, self.stacked.all_valid and smallest > -1e-12

    def solve(self, q: Rows) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.bool_]]:
        """Angles (t1, t2) [rad] turning each p onto the unit rows of ``q``.

        Of the two solutions the one nearest to (0, 0) is returned; the mask is
        False where q cannot be reached (or the axes are parallel).
        """
        if self.stacked is not None:
            angles, ok, _ = self.solve_pair(q)
            return angles[0], angles[1], ok
        return self.solve_per_limb(q)

    def solve_per_limb(self, q: Rows) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.bool_]]:
        """:meth:`solve` by the per-limb polynomials (any stack size; the reference of the dense products)."""
        projected = (self.projections @ q[:, :, None])[:, :, 0]  # x, y, z, u
        features = np.concatenate([np.ones((q.shape[0], 1)), projected, projected[:, :1] * projected[:, :3]], axis=1)[:, :, None]
        values = (self.polynomial @ features)[:, :, 0]
        gamma_sq = values[:, 4]
        ok = self.valid & (gamma_sq > -1e-12)
        gamma = np.sqrt(np.maximum(gamma_sq, 0.0))
        factor = (self.gamma_factor @ features)[:, :, 0]
        if (projected[:, 2] * self.home_branch >= 0.0).all():  # one branch: nearest to p and to q at once
            parts = values[:, :4] + (gamma * self.home_branch)[:, None] * factor
            angles = np.arctan2(parts[:, 1::2], parts[:, 0::2])
            return angles[:, 0], angles[:, 1], ok
        parts = values[:, :4] + _BRANCHES * (gamma[:, None] * factor)  # 2 x n x 4: both signs of gamma
        angles = np.arctan2(parts[:, :, 1::2], parts[:, :, 0::2])
        later = (angles[1] * angles[1]).sum(axis=1) < (angles[0] * angles[0]).sum(axis=1)
        chosen = np.where(later[:, None], angles[1], angles[0])
        return chosen[:, 0], chosen[:, 1], ok


STACKED_LIMIT = 16
"""Largest stack solved with the dense matrices of :class:`_StackedSolver` (their size grows as n^2)."""

_ONE = np.ones(1)


@dataclass(frozen=True)
class _StackedSolver:
    """:class:`TwoAxisSolver` for a small stack of n limbs as two dense products (few numpy calls per pose).

    ``projection`` (4n x 3n) maps the stacked unit targets q (limb-major) to the
    projections x, y, z, u, one row of n each (quantity-major); ``evaluation``
    (10n x (1 + 7n)) maps the features (1; x; y; z; u; x^2; xy; xz) of all limbs to
    ten rows of n: Im t1, Im t2, Re t1, Re t2 (the atan2 arguments without gamma),
    gamma^2, the four factors of gamma times the home branch's sign, and z times
    that sign. The per-limb polynomials are those of :class:`TwoAxisSolver`;
    their zero coefficients add nothing, so the numbers differ from the per-limb
    evaluation by rounding only.
    """

    n: int
    projection: NDArray[np.float64]
    evaluation: NDArray[np.float64]
    home_branch: NDArray[np.float64]
    all_valid: bool

    @classmethod
    def of(
        cls,
        projections: NDArray[np.float64],
        polynomial: NDArray[np.float64],
        gamma_factor: NDArray[np.float64],
        home_branch: NDArray[np.float64],
        valid: NDArray[np.bool_],
    ) -> _StackedSolver:
        """The dense matrices of the per-limb constants (n x 4 x 3, n x 5 x 8, n x 4 x 8)."""
        n = projections.shape[0]
        limb = np.arange(n)
        blocks = np.zeros((4, n, n, 3))  # row k n + i, column 3 i' + j: limb i's block where i' = i
        blocks[:, limb, limb, :] = projections.transpose(1, 0, 2)
        projection = blocks.reshape(4 * n, 3 * n)
        # output rows (blocks of n): Im t1, Im t2, Re t1, Re t2, gamma^2 from the polynomial; then gamma's factors.
        ones = np.ones(n)
        rows = [(polynomial, 1, ones), (polynomial, 3, ones), (polynomial, 0, ones), (polynomial, 2, ones), (polynomial, 4, ones)]
        rows += [
            (gamma_factor, 1, home_branch),
            (gamma_factor, 3, home_branch),
            (gamma_factor, 0, home_branch),
            (gamma_factor, 2, home_branch),
        ]
        constant = np.zeros((10, n))
        features = np.zeros((10, n, 7, n))  # row block n + i, column 1 + f n + i' (feature f + 1 of limb i where i' = i)
        for block, (table, row, sign) in enumerate(rows):
            constant[block] = table[:, row, 0] * sign
            features[block, limb, :, limb] = table[:, row, 1:8] * sign[:, None]
        features[9, limb, 2, limb] = home_branch  # z times the home branch's sign
        evaluation = np.hstack([constant.reshape(10 * n, 1), features.reshape(10 * n, 7 * n)])
        return cls(n, projection, evaluation, home_branch, bool(valid.all()))

    def project(self, q: Rows) -> NDArray[np.float64]:
        """x, y, z, u (4 x n) of the unit rows of ``q`` (n x 3)."""
        return (self.projection @ q.ravel()).reshape(4, self.n)

    def angles(self, projected: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64], float]:
        """(t1; t2) (2 x n) [rad] nearest to (0, 0) from the projections (4 x n), gamma^2 (n; < 0: unreachable) and its least value."""
        features = np.concatenate((_ONE, projected.ravel(), (projected[:3] * projected[0]).ravel()))
        values = (self.evaluation @ features).reshape(10, self.n)
        gamma_sq = values[4]
        smallest = min(gamma_sq.tolist())  # small stacks: a list's min costs less than a numpy reduction
        gamma = np.sqrt(gamma_sq if smallest >= 0.0 else np.maximum(gamma_sq, 0.0))
        if min(values[9].tolist()) >= 0.0:  # one branch: nearest to p and to q at once
            parts = values[:4] + gamma * values[5:9]
            return np.arctan2(parts[:2], parts[2:]), gamma_sq, smallest
        parts = values[:4] + _BRANCHES * (gamma * (values[5:9] * self.home_branch))  # 2 x 4 x n: both signs of gamma
        angles = np.arctan2(parts[:, :2], parts[:, 2:])
        later = (angles[1] * angles[1]).sum(axis=0) < (angles[0] * angles[0]).sum(axis=0)
        return np.where(later, angles[1], angles[0]), gamma_sq, smallest


@dataclass(frozen=True)
class OneLimbSolver:
    """:class:`TwoAxisSolver` for one limb on Python floats (a few dozen flops: numpy's cost per call would dominate).

    The coefficients are the limb's row of the per-limb polynomials, without their
    structural zeros: with x, y, z, u the projections of the unit target and
    alpha = A0 + A1 x, beta = B0 + B1 x,

        Re t1 = x (alpha - x) + beta y + gamma z,   Im t1 = beta z + gamma u,
        Re t2 = M0 + M1 x + gamma p_perp.n,         Im t2 = N0 + N1 x + gamma w2.n,
        gamma^2 = G0 + G1 x + G2 x^2,

    the branch of gamma chosen as by :meth:`TwoAxisSolver.solve` (nearest to (0, 0)).
    So the angles equal the stacked solver's to rounding.
    """

    projections: tuple[tuple[float, float, float], ...]  # a1, a2, n, a1 x n
    terms: tuple[float, ...]  # Re t1: x, y, x^2, xy; Im t1: z, xz; Re t2: 1, x; Im t2: 1, x; gamma^2: 1, x, x^2
    gamma_terms: tuple[float, float]  # p_perp.n, w2.n
    home_branch: float
    valid: bool

    @classmethod
    def of(cls, solver: TwoAxisSolver, row: int) -> OneLimbSolver:
        """The constants of limb ``row`` of ``solver``."""
        p, g = solver.polynomial[row], solver.gamma_factor[row]
        terms = (p[0, 1], p[0, 2], p[0, 5], p[0, 6], p[1, 3], p[1, 7], p[2, 0], p[2, 1], p[3, 0], p[3, 1], p[4, 0], p[4, 1], p[4, 5])
        return cls(
            projections=tuple(tuple(axis) for axis in solver.projections[row].tolist()),
            terms=tuple(float(t) for t in terms),
            gamma_terms=(float(g[2, 0]), float(g[3, 0])),
            home_branch=float(solver.home_branch[row]),
            valid=bool(solver.valid[row]),
        )

    def solve(self, q: tuple[float, float, float]) -> tuple[float, float, bool]:
        """Angles (t1, t2) [rad] turning the limb's p onto the unit vector ``q``, nearest to (0, 0), and whether q is reached."""
        q0, q1, q2 = q
        (x0, x1, x2), (y0, y1, y2), (z0, z1, z2), (u0, u1, u2) = self.projections
        x, y, z, u = x0 * q0 + x1 * q1 + x2 * q2, y0 * q0 + y1 * q1 + y2 * q2, z0 * q0 + z1 * q1 + z2 * q2, u0 * q0 + u1 * q1 + u2 * q2
        rx, ry, rxx, rxy, iz, ixz, m0, m1, n0, n1, g0, g1, g2 = self.terms
        gamma_sq = g0 + x * (g1 + g2 * x)
        gamma = math.sqrt(gamma_sq) if gamma_sq > 0.0 else 0.0
        re1, im1 = x * (rx + rxx * x) + y * (ry + rxy * x), z * (iz + ixz * x)
        re2, im2 = m0 + m1 * x, n0 + n1 * x
        pg, wg = self.gamma_terms
        reached = self.valid and gamma_sq > -1e-12
        sign = self.home_branch
        if z * sign >= 0.0:  # one branch: nearest to p and to q at once
            g = gamma * sign
            return math.atan2(im1 + g * u, re1 + g * z), math.atan2(im2 + g * wg, re2 + g * pg), reached
        t1, t2 = math.atan2(im1 + gamma * u, re1 + gamma * z), math.atan2(im2 + gamma * wg, re2 + gamma * pg)
        s1, s2 = math.atan2(im1 - gamma * u, re1 - gamma * z), math.atan2(im2 - gamma * wg, re2 - gamma * pg)
        if s1 * s1 + s2 * s2 < t1 * t1 + t2 * t2:
            return s1, s2, reached
        return t1, t2, reached
