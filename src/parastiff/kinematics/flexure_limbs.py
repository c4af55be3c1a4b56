"""Limbs with flexure joints at one configuration: their joint twists sorted by joint, wrench systems, compliances.

A limb's twists at a configuration (:class:`~parastiff.kinematics.limb_batch.LimbBatch`
order) are its tree joints base to tip, then, for a limb closed by a spherical
closure, the closure's three rotations about B. The base joint is the first joint
group (U or S), the platform joint the last group when it is in the tree, else the
closure; the actuated prismatic joint is ``actuated_column``. The stiffness layer
(:mod:`parastiff.stiffness.flexure_legs`) takes those twists and the limb's
:class:`~parastiff.stiffness.legs.LegModel` and returns J_i (6 x n_i) and C_i; limbs
of equal n_i form one :class:`~parastiff.stiffness.LimbSet` (eq. 11 with n_i > 1).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from ..stiffness import LimbSet
from ..stiffness.flexure_legs import LegJoints, checked_compliance, component_compliances, wrench_system

if TYPE_CHECKING:
    from .limb import Limb
    from .limb_batch import LimbBatch

Matrix = NDArray[np.float64]


def leg_joints(limb: Limb, twists: Matrix, actuated_column: int | None, closed: bool) -> LegJoints:
    """The limb's twists (6 x m, batch order) sorted into base joint, platform joint and actuated joint."""
    base = len(limb.groups[0].joints)
    platform = twists[:, -3:] if closed else twists[:, twists.shape[1] - len(limb.groups[-1].joints) :]
    actuated = twists[:, [actuated_column]] if actuated_column is not None else np.zeros((6, 0))
    return LegJoints(twists[:, :base], platform, actuated)


IN_SPAN = 1e-9
"""A wrench whose part outside span(J) is below this times its norm is one of the leg's wrenches."""


def leg_aligned(j: Matrix, base_point: Matrix, platform_point: Matrix, reference_point: Matrix) -> Matrix:
    """A basis of span(J) (6 x n) of wrenches aligned with the leg, when there is one; else J itself.

    The candidates, in this order, are the force along the leg, the forces across it
    through B, the moments about the axes across it and about it, and the forces
    across it through A (about P, base-frame axes; x, y across the leg). An
    axisymmetric leg (S joints) always finds n of them in span(J). C_i = J^T C_tip J
    is then near block-diagonal: axial, torsion and the two bending planes no longer
    mix, which keeps the leg's stiffness J C_i^-1 J^T exact to rounding although its
    axial and transverse stiffness differ by orders of magnitude (a flexure's few
    N m/rad against a strut's tens of N/um). K = sum_i J_i C_i^-1 J_i^T does not
    depend on the basis.
    """
    n = j.shape[1]
    if n == 1:
        return j
    e = platform_point - base_point
    e = e / np.linalg.norm(e)
    x = np.cross(e, [1.0, 0.0, 0.0] if abs(e[0]) < 0.9 else [0.0, 1.0, 0.0])
    x /= np.linalg.norm(x)
    y = np.cross(e, x)

    def force(direction: Matrix, point: Matrix) -> Matrix:
        return np.concatenate([direction, np.cross(point - reference_point, direction)])

    zero = np.zeros(3)
    candidates = [force(e, platform_point), force(x, platform_point), force(y, platform_point)]
    candidates += [np.concatenate([zero, d]) for d in (x, y, e)] + [force(x, base_point), force(y, base_point)]
    span, _ = np.linalg.qr(j)
    picked: list[Matrix] = []
    basis = np.zeros((6, 0))
    for c in candidates:
        size = np.linalg.norm(c)
        outside_j = np.linalg.norm(c - span @ (span.T @ c))
        outside_picked = np.linalg.norm(c - basis @ (basis.T @ c))
        if outside_j <= IN_SPAN * size and outside_picked > 1e-6 * size:
            picked.append(c)
            basis, _ = np.linalg.qr(np.column_stack(picked))
            if len(picked) == n:
                return np.column_stack(picked)
    return j


def flexure_limb_sets(
    batch: LimbBatch, twists: Matrix, base_points: Matrix, platform_points: Matrix, reference_point: Matrix
) -> tuple[LimbSet, ...]:
    """The batch's limbs as limb sets of equal wrench-system size: J_i and C_i = J_i^T C_tip J_i.

    Args:
        batch: limbs whose legs have flexure joints.
        twists: g x 6 x m joint twists about P, in batch order.
        base_points: A_i (g x 3) [m].
        platform_points: B_i (g x 3) [m].
        reference_point: P [m].

    """
    by_size: dict[int, list[tuple[int, Matrix, Matrix, Matrix]]] = {}
    for g, limb in enumerate(batch.limbs):
        assert limb.leg is not None
        a, b = base_points[g], platform_points[g]
        joints = leg_joints(limb, twists[g], batch.actuated_column, batch.closed)
        axis = (b - a) / np.linalg.norm(b - a)
        j = leg_aligned(np.hstack(wrench_system(limb.leg, joints, axis, limb.name)), a, b, reference_point)
        _, parts = component_compliances(limb.leg, j, a, b, reference_point, joints, limb.name)
        c = checked_compliance(parts, limb.name)
        by_size.setdefault(j.shape[1], []).append((g, j, c, parts))
    out = []
    for members in by_size.values():
        rows = [g for g, *_ in members]
        same_legs = len({len(m[3]) for m in members}) == 1
        out.append(
            LimbSet(
                tuple(batch.indices[g] for g in rows),
                tuple(batch.names[g] for g in rows),
                tuple(batch.types[g] for g in rows),
                np.array([m[1] for m in members]),
                np.array([m[2] for m in members]),
                base_points[rows],
                platform_points[rows],
                tuple(batch.actuated[g] for g in rows),
                legs=tuple(batch.limbs[g].leg for g in rows),
                component_compliances=np.array([m[3] for m in members]) if same_legs else None,
            )
        )
    return tuple(out)
