"""The closed form of one tip S joint (the hanging layout's carrier) on Python floats.

:class:`~parastiff.kinematics.closed_form.TipSpheres` solves the tree S joints at
the platform end of limbs for a stack of limbs with numpy; for the single tip of
the hanging layout its two dozen calls on 3-vectors cost more than their
arithmetic. This is the same closed form written on floats:

    M = (exp(a1 t1) exp(a2 t2))^T R R_home^T = exp(-a2 t2) exp(-a1 t1) R R_home^T,

with (t1, t2) the carrier's base-joint angles, only M c3 and M u are needed:
(f1, f2) turn c3 onto M c3 (subproblem 2, :class:`~..batch.two_axis.OneLimbSolver`) and
f3 = atan2(c3.(u x t), u.t) with t = exp(-c2 f2) exp(-c1 f1) M u (subproblem 1).
Each turn of a vector about a unit axis is Rodrigues' formula,
exp([a]x t) v = v cos t + (a x v) sin t + a (a.v)(1 - cos t).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..batch.two_axis import OneLimbSolver, TwoAxisSolver

Vec = tuple[float, float, float]


def _vec(v: NDArray[np.float64]) -> Vec:
    x, y, z = v.tolist()
    return (x, y, z)


def _turn(axis: Vec, cos: float, sin: float, v: Vec) -> Vec:
    """exp([a]x t) v for the unit ``axis`` a and cos t, sin t (Rodrigues)."""
    ax, ay, az = axis
    vx, vy, vz = v
    d = (ax * vx + ay * vy + az * vz) * (1.0 - cos)
    return (
        vx * cos + (ay * vz - az * vy) * sin + ax * d,
        vy * cos + (az * vx - ax * vz) * sin + ay * d,
        vz * cos + (ax * vy - ay * vx) * sin + az * d,
    )


@dataclass(frozen=True)
class SingleTip:
    """One limb's tip S joint (axes c1, c2, c3 at the zero configuration) on a carrier turned by (a1, a2).

    Attributes:
        row: the limb's row in :class:`~parastiff.kinematics.closed_form.ClosedFormStart`.
        q_index: the three joints' indices in q.
        carrier: a1, a2, the carrier's two base-joint axes.
        probes: R_home^T c3 and R_home^T u, what R acts on.
        turns: c1, c2, to turn back by (f1, f2).
        sides: c3 x u and u, the two components f3 is the angle of.
        solver: subproblem 2 for (c1, c2) turning c3.

    """

    row: int
    q_index: tuple[int, int, int]
    carrier: tuple[Vec, Vec]
    probes: tuple[Vec, Vec]
    turns: tuple[Vec, Vec]
    sides: tuple[Vec, Vec]
    solver: OneLimbSolver

    @classmethod
    def of(
        cls,
        row: int,
        q_index: NDArray[np.intp],
        carrier: tuple[NDArray[np.float64], NDArray[np.float64]],
        axes: NDArray[np.float64],
        reference: NDArray[np.float64],
        sides: NDArray[np.float64],
        home_rotation_transpose: NDArray[np.float64],
        solver: TwoAxisSolver,
    ) -> SingleTip:
        """The floats of one tip: its axes c1, c2, c3 (3 x 3, rows), the unit u normal to c3, sides (2 x 3), ``solver`` of one limb."""
        i, j, k = q_index.tolist()
        return cls(
            row=row,
            q_index=(i, j, k),
            carrier=(_vec(carrier[0]), _vec(carrier[1])),
            probes=(_vec(home_rotation_transpose @ axes[2]), _vec(home_rotation_transpose @ reference)),
            turns=(_vec(axes[0]), _vec(axes[1])),
            sides=(_vec(sides[0]), _vec(sides[1])),
            solver=OneLimbSolver.of(solver, 0),
        )

    def angles(self, t1: float, t2: float, rotation: list[float]) -> tuple[float, float, float, bool]:
        """f1, f2, f3 [rad] of the tip for the carrier's base angles (t1, t2) [rad] and the platform's R (9 floats, row by row).

        Also whether the tip is reached (its subproblem 2 has a solution).
        """
        r00, r01, r02, r10, r11, r12, r20, r21, r22 = rotation
        a1, a2 = self.carrier
        cos1, sin1, cos2, sin2 = math.cos(t1), -math.sin(t1), math.cos(t2), -math.sin(t2)
        (x, y, z), (ux, uy, uz) = self.probes
        world = (r00 * x + r01 * y + r02 * z, r10 * x + r11 * y + r12 * z, r20 * x + r21 * y + r22 * z)
        target = _turn(a2, cos2, sin2, _turn(a1, cos1, sin1, world))  # M c3
        world = (r00 * ux + r01 * uy + r02 * uz, r10 * ux + r11 * uy + r12 * uz, r20 * ux + r21 * uy + r22 * uz)
        turned = _turn(a2, cos2, sin2, _turn(a1, cos1, sin1, world))  # M u
        f1, f2, reached = self.solver.solve(target)
        c1, c2 = self.turns
        tx, ty, tz = _turn(c2, math.cos(f2), -math.sin(f2), _turn(c1, math.cos(f1), -math.sin(f1), turned))
        (sx, sy, sz), (ux, uy, uz) = self.sides
        return f1, f2, math.atan2(sx * tx + sy * ty + sz * tz, ux * tx + uy * ty + uz * tz), reached
