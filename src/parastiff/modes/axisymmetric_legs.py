"""Legs whose reflected mass has a closed form: bodies axisymmetric about the leg's line, beyond a free spin.

A two-force leg qualifies when, at home,

- every revolute axis passes through the base joint's centre A (the leg turns about A);
- exactly one revolute is idle (an S joint's spin, angle zero) and lies along the leg, and
  its prismatic joint, if any, slides along the leg;
- every body with mass or inertia sits beyond the spin, with its centre of mass on the leg's
  line and an inertia axisymmetric about it.

Its bodies then move by the leg's direction u and length L alone: the spin is condensed
(each body's axial angular rate is free, so the energy is least with it zero), the tip's
velocity is v_B = L' u + L w x u, so the transverse angular velocity is w = u x v_B / L, and a
body with centre at distance d from A along the leg has speed^2 d'^2 + d^2 |w|^2. So

    M_B = m_s u u^T + m_t (I - u u^T),   m_t L^2 = sum_k (m_k d_k^2 + I_t,k),

m_s the mass beyond the prismatic joint, d_k = d_k,home + s for a body beyond it and
d_k,home for the others (s = L - L_home the stretch), I_t,k the body's transverse moment
about its centre. A constant-length leg (its stretch virtual) has m_s = 0 and d_k = d_k,home.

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

CLOSED_COLUMNS = 5
"""A leg's row: qualifies (1.0 or 0.0), m_s [kg], and c0 [kg m^2], c1 [kg m], c2 [kg] with m_t L^2 = c0 + c1 s + c2 s^2."""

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
    if joints + leg.virtual_stretch != 4:  # three turning columns and the stretch: one of them the idle spin
        return None
    spins = [k for k in range(joints) if leg.revolute[k] and leg.source[k] == 3]
    if len(spins) != 1 or not _along(leg.axes[spins[0]], u):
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
    sliding_mass, c0, c1, c2 = 0.0, 0.0, 0.0, 0.0
    projector = np.eye(3) - np.outer(u, u)
    for k in range(joints):
        mass, inertia = float(leg.masses[k]), np.asarray(leg.inertias[k])
        if mass == 0.0 and not inertia.any():
            continue
        if k < spins[0] or _off_line(leg.centres[k], a, u, length):
            return None
        axial = float(u @ inertia @ u)
        transverse = 0.5 * (float(np.trace(inertia)) - axial)
        shape = axial * np.outer(u, u) + transverse * projector
        if np.linalg.norm(inertia - shape) > SHAPE_TOLERANCE * max(float(np.linalg.norm(inertia)), 1e-300):
            return None
        d = float((np.asarray(leg.centres[k]) - a) @ u)
        c0 += mass * d * d + transverse
        if k >= slide:
            sliding_mass += mass
            c1 += 2.0 * mass * d
            c2 += mass
    return np.array([1.0, sliding_mass, c0, c1, c2])


def _along(axis: Array, u: Array) -> bool:
    return bool(np.linalg.norm(np.cross(axis, u)) <= SHAPE_TOLERANCE)


def _off_line(point: Array, a: Array, direction: Array, length: float) -> bool:
    """Whether ``point`` is off the line through ``a`` along the unit ``direction`` by more than the tolerance of ``length``."""
    return bool(np.linalg.norm(np.cross(np.asarray(point) - a, direction)) > SHAPE_TOLERANCE * length)
