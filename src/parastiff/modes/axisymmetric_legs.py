"""Legs whose reflected mass has a closed form: bodies axisymmetric about the leg's line.

Two kinds of two-force leg qualify. In both, at home, every revolute axis passes through the
base joint's centre A, the prismatic joint (if any) slides along the leg, and every body with
mass or inertia sits beyond the joints that turn the leg, its centre of mass on the leg's line
and its inertia axisymmetric about it:

- a **free spin** (an S joint at the base: two turning revolutes and one idle one along the
  leg, angle zero): the spin is condensed (each body's axial angular rate is free, so the
  energy is least with it zero);
- a **Cardan joint** (U: a first axis a1 fixed in the base, a second one across it and across
  the leg, no spin): the axial angular rate follows from the two axes,
  w . u = (a1 . u) / |a1 x u| (a2 . v_B) / L, a2 = (a1 x u) / |a1 x u| the second axis.

The bodies then move by the leg's direction u and length L alone. The tip's velocity is
v_B = L' u + L w x u, so the transverse angular velocity is u x v_B / L and a body with centre at
distance d from A along the leg has speed^2 d'^2 + d^2 |w_t|^2. So

    M_B = m_s u u^T + m_t (I - u u^T) + I_a (a1 . u)^2 / (L^2 |a1 x u|^4) (a1 x u)(a1 x u)^T,

m_s the mass beyond the prismatic joint, m_t L^2 = sum_k (m_k d_k^2 + I_t,k) with
d_k = d_k,home + s for a body beyond it and d_k,home for the others (s = L - L_home the
stretch), I_t,k and I_a,k the body's transverse and axial moments about its centre, and
I_a = sum_k I_a,k for a Cardan joint, 0 for a free spin. A constant-length leg (its stretch
virtual) has m_s = 0 and d_k = d_k,home.

:func:`closed_form_table` gives every leg's row for the compiled frequencies
(:mod:`parastiff.batch.kernels.compiled_modes`), which take these legs by the formula and
the others by their products of exponentials; the tests compare the two on the same legs
and against the numpy path of :mod:`parastiff.modes.batch`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

if TYPE_CHECKING:
    from .batch import LegChain

Array = NDArray[np.float64]

CLOSED_COLUMNS = 9
"""A leg's row: qualifies (1.0 or 0.0), m_s [kg], c0 [kg m^2], c1 [kg m], c2 [kg] with
m_t L^2 = c0 + c1 s + c2 s^2, I_a [kg m^2] (0 for a free spin) and the Cardan's first axis a1 (3)."""

SHAPE_TOLERANCE = 1e-12
"""Relative size of what may miss the shape: an axis's direction, a point's distance from a line
over the leg's length, an inertia's non-axisymmetric part over its norm (rounding only)."""


def closed_form_table(legs: tuple[LegChain, ...], base_points: Array, home_directions: Array, home_lengths: Array) -> Array:
    """Every leg's row (n x :data:`CLOSED_COLUMNS`): the closed form's constants, or zeros for a leg that does not qualify.

    ``base_points``: A_i [m]; ``home_directions``: the unit A_i -> B_i at home; ``home_lengths`` [m].
    """
    table = np.zeros((len(legs), CLOSED_COLUMNS))
    for i, leg in enumerate(legs):
        row = closed_form_row(leg, np.asarray(base_points[i]), np.asarray(home_directions[i]), float(home_lengths[i]))
        if row is not None:
            table[i] = row
    return table


def closed_form_row(leg: LegChain, a: Array, u: Array, length: float) -> Array | None:
    """One leg's row of :func:`closed_form_table`, or None where the leg does not qualify (module docstring)."""
    joints = len(leg.revolute)
    columns = joints + leg.virtual_stretch
    spins = [k for k in range(joints) if leg.revolute[k] and leg.source[k] == 3]
    if columns == 4 and len(spins) == 1 and _along(leg.axes[spins[0]], u):  # a free spin
        turned, cardan = spins[0], None
    elif columns == 3 and not spins and joints >= 2 and leg.revolute[0] and leg.revolute[1]:  # a Cardan joint
        a1, a2 = np.asarray(leg.axes[0]), np.asarray(leg.axes[1])
        if abs(float(a1 @ a2)) > SHAPE_TOLERANCE or abs(float(a2 @ u)) > SHAPE_TOLERANCE:
            return None
        turned, cardan = 1, a1
    else:
        return None
    slide = joints  # the first joint beyond which bodies slide with the stretch (none: past the last)
    for k in range(joints):
        if leg.revolute[k]:
            if _off_line(leg.points[k], a, leg.axes[k], length):
                return None
        elif not _along(leg.axes[k], u):
            return None
        else:
            slide = min(slide, k)
    sliding_mass, c0, c1, c2, axial_total = 0.0, 0.0, 0.0, 0.0, 0.0
    projector = np.eye(3) - np.outer(u, u)
    for k in range(joints):
        mass, inertia = float(leg.masses[k]), np.asarray(leg.inertias[k])
        if mass == 0.0 and not inertia.any():
            continue
        if k < turned or _off_line(leg.centres[k], a, u, length):  # it must turn with the leg
            return None
        axial = float(u @ inertia @ u)
        transverse = 0.5 * (float(np.trace(inertia)) - axial)
        shape = axial * np.outer(u, u) + transverse * projector
        if np.linalg.norm(inertia - shape) > SHAPE_TOLERANCE * max(float(np.linalg.norm(inertia)), 1e-300):
            return None
        d = float((np.asarray(leg.centres[k]) - a) @ u)
        c0 += mass * d * d + transverse
        axial_total += axial
        if k >= slide:
            sliding_mass += mass
            c1 += 2.0 * mass * d
            c2 += mass
    if cardan is None:
        return np.array([1.0, sliding_mass, c0, c1, c2, 0.0, 0.0, 0.0, 0.0])
    return np.array([1.0, sliding_mass, c0, c1, c2, axial_total, *cardan])


def _along(axis: Array, u: Array) -> bool:
    return bool(np.linalg.norm(np.cross(axis, u)) <= SHAPE_TOLERANCE)


def _off_line(point: Array, a: Array, direction: Array, length: float) -> bool:
    """Whether ``point`` is off the line through ``a`` along the unit ``direction`` by more than the tolerance of ``length``."""
    return bool(np.linalg.norm(np.cross(np.asarray(point) - a, direction)) > SHAPE_TOLERANCE * length)
