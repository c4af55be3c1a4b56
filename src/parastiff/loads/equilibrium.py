"""The exact static equilibrium of a platform on its legs with locked actuators (plain numpy).

The actuators hold the leg lengths L0_i of the unloaded commanded pose; each leg is
a linear spring along its axis, t_i = (L_i - L0_i) / C_i (C_i its axial compliance
at the commanded length [m/N]; for a uniform rod t = E A (L - L0) / L0). For an
applied wrench W (about the current reference point P, base axes, fixed in the
base) and optionally a weight F at a point fixed in the platform, the pose x = (R, P)
solves

    r(x) = sum_i t_i(x) $_i(x) - W - W_F(x) = 0

by Newton's method with the tangent stiffness K_T of :mod:`.tangent`
(P <- P + dp, R <- exp([dtheta]x) R). The result is the platform's finite
displacement from the commanded pose and the leg forces there.

Offset Cardans and cranks (:mod:`.general_legs`) resist by their own strain energy at their
balls, not by a stretch of |A B|; they add their wrenches and tangents to r and K_T, and their
forces to t (a slide's, a rod's).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..errors import EquilibriumError
from ..spatial import matrix_to_rotation_vector, rotation_vector_to_matrix
from .general_legs import GeneralLegs
from .tangent import elastic_stiffness, geometric_stiffness, load_stiffness

Matrix = NDArray[np.float64]
Vector = NDArray[np.float64]

MAX_ITERATIONS = 50
RESIDUAL_TOLERANCE = 1e-12
"""Newton stops when |r| is below this times the load's size (|W| + |F|, N and N m/m) ..."""

STEP_TOLERANCE = 1e-13
"""... or when its step is below this (m, and rad times the legs' size): rounding then bounds |r|."""


@dataclass(frozen=True)
class Legs:
    """Two-force legs held at their commanded lengths.

    Attributes:
        base_points: A_i, n x 3, base frame [m].
        platform_points_local: B_i, n x 3, platform frame about P [m].
        rest_lengths: L0_i [m].
        compliances: C_i [m/N].
        general: the offset Cardans and cranks among them (:mod:`.general_legs`), which
            resist by their own energy instead of a stretch of |A B|; None when every leg is a two-force leg.

    """

    base_points: Matrix
    platform_points_local: Matrix
    rest_lengths: Vector
    compliances: Vector
    general: GeneralLegs | None = None

    @property
    def two_force_rows(self) -> NDArray[np.intp]:
        """The rows of the two-force legs."""
        rows = np.arange(self.rest_lengths.size)
        return rows if self.general is None else np.setdiff1d(rows, self.general.rows)

    def platform_points(self, rotation: Matrix, position: Vector) -> Matrix:
        """B_i in the base frame [m] for the platform at (R, P)."""
        return self.platform_points_local @ rotation.T + position

    def tensions(self, rotation: Matrix, position: Vector) -> Vector:
        """t_i = (L_i - L0_i) / C_i [N]."""
        lengths = np.linalg.norm(self.platform_points(rotation, position) - self.base_points, axis=1)
        return (lengths - self.rest_lengths) / self.compliances


@dataclass(frozen=True)
class PointLoads:
    """Forces F_j [N] (m x 3, base axes, fixed in direction) at points fixed in the platform (m x 3 [m], platform frame about P).

    A weight at a centre of mass, or a leg's weight reaction at its platform joint.
    """

    forces: Matrix
    local_points: Matrix

    def wrench(self, rotation: Matrix) -> Vector:
        """Their wrench (F; M about P) with the platform at ``rotation``."""
        levers = self.local_points @ rotation.T
        return np.concatenate([self.forces.sum(axis=0), np.cross(levers, self.forces).sum(axis=0)])

    def stiffness(self, rotation: Matrix) -> Matrix:
        """Sum of :func:`.tangent.load_stiffness` over the loads."""
        levers = self.local_points @ rotation.T
        return sum((load_stiffness(f, r) for f, r in zip(self.forces, levers, strict=True)), np.zeros((6, 6)))


@dataclass(frozen=True)
class Equilibrium:
    """The platform's loaded pose and what it carries.

    Attributes:
        rotation, position: R and P at equilibrium.
        displacement: (P - P0; theta) with exp([theta]x) = R R0^T [m, rad].
        tensions: leg forces t_i [N] (positive in tension).
        tangent_stiffness: K_T at equilibrium (6 x 6, SI).
        iterations: Newton steps taken.

    """

    rotation: Matrix
    position: Vector
    displacement: Vector
    tensions: Vector
    tangent_stiffness: Matrix
    iterations: int


def residual_and_tangent(
    legs: Legs, rotation: Matrix, position: Vector, wrench: Vector, weight: PointLoads | None
) -> tuple[Vector, Matrix, Vector]:
    """(r, K_T, t) at the pose (R, P): r = sum t $ - W - W_F [N, N m]."""
    rows = legs.two_force_rows
    tips = legs.platform_points(rotation, position)[rows]
    base = legs.base_points[rows]
    axis = tips - base
    lengths = np.linalg.norm(axis, axis=1)
    s = axis / lengths[:, None]
    t = np.zeros(legs.rest_lengths.size)
    t[rows] = (lengths - legs.rest_lengths[rows]) / legs.compliances[rows]
    lines = np.hstack([s, np.cross(tips - position, s)])
    r = lines.T @ t[rows] - wrench
    k = elastic_stiffness(base, tips, position, 1.0 / legs.compliances[rows]) + geometric_stiffness(base, tips, position, t[rows])
    if legs.general is not None:
        forces, resisted, tangent = legs.general.resistance(rotation, position)
        t[legs.general.rows] = forces
        r, k = r + resisted, k + tangent
    if weight is not None:
        r = r - weight.wrench(rotation)
        k = k - weight.stiffness(rotation)
    return r, k, t


def _named(
    name: str, legs: Legs, rotation: Matrix, position: Vector, wrench: Vector, weight: PointLoads | None
) -> tuple[Vector, Matrix, Vector]:
    """:func:`residual_and_tangent`, a general leg's refusal prefixed with the mechanism's name."""
    try:
        return residual_and_tangent(legs, rotation, position, wrench, weight)
    except EquilibriumError as exc:
        if legs.general is None:
            raise
        raise EquilibriumError(f"{name}: {exc}", residual=exc.residual) from None


def solve_equilibrium(
    legs: Legs,
    rotation: Matrix,
    position: Vector,
    wrench: Vector,
    weight: PointLoads | None = None,
    name: str = "mechanism",
    start: tuple[Matrix, Vector] | None = None,
) -> Equilibrium:
    """Newton to the equilibrium under ``wrench`` (and ``weight``); displacements from the commanded pose (R0, P0).

    Newton starts at the commanded pose, or at ``start`` = (R, P) (a nearby equilibrium, when
    following a load path).

    Raises:
        EquilibriumError: Newton does not converge, or K_T turns singular on the way
            (snap-through or a load beyond the limit point).

    """
    r0, p0 = np.array(rotation, dtype=np.float64), np.array(position, dtype=np.float64)
    rot, pos = (r0.copy(), p0.copy()) if start is None else (np.array(start[0], dtype=np.float64), np.array(start[1], dtype=np.float64))
    scale = float(np.linalg.norm(wrench)) + (0.0 if weight is None else float(np.linalg.norm(weight.forces)))
    if not np.isfinite(scale):
        raise EquilibriumError(f"{name}: the load is too large to evaluate in floating point (its norm overflows)", residual=np.inf)
    scale = max(scale, 1e-300)
    residual = np.inf
    size = max(float(np.abs(legs.platform_points_local).max()), float(legs.rest_lengths.max()))
    iterations = 0
    for iterations in range(MAX_ITERATIONS + 1):
        r, k, _ = _named(name, legs, rot, pos, wrench, weight)
        residual = float(np.linalg.norm(r))
        if not np.isfinite(residual):
            raise EquilibriumError(f"{name}: the path left the range of floating point (a residual of {residual})", residual=residual)
        if residual <= RESIDUAL_TOLERANCE * scale or (legs.general is not None and residual <= legs.general.rounding_floor):
            break
        if iterations == MAX_ITERATIONS:
            raise EquilibriumError(
                f"{name}: no equilibrium found under this load (residual {residual:.3g} of {scale:.3g} after {MAX_ITERATIONS} Newton steps)",
                residual=residual,
            )
        try:
            step = np.linalg.solve(k, -r)
        except np.linalg.LinAlgError:
            raise EquilibriumError(f"{name}: the tangent stiffness is singular on the way to equilibrium", residual=residual) from None
        pos = pos + step[:3]
        rot = rotation_vector_to_matrix(step[3:]) @ rot
        if np.abs(step[:3]).max() <= STEP_TOLERANCE * size and np.abs(step[3:]).max() <= STEP_TOLERANCE:
            break
    r, k, t = _named(name, legs, rot, pos, wrench, weight)
    if np.linalg.cond(k) > 1e14:
        raise EquilibriumError(f"{name}: the tangent stiffness is singular at the equilibrium (a limit point)", residual=residual)
    return Equilibrium(rot, pos, np.concatenate([pos - p0, matrix_to_rotation_vector(rot @ r0.T)]), t, k, iterations)
