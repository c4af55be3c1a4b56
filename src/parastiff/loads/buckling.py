"""Euler buckling of a leg: its critical axial load from its segments and its end fixity (plain numpy).

A leg in compression between its base joint A and platform joint B buckles as a
column whose ends do not move sideways (the joint centres lie on the line A-B). Its
segments, base end first, give the bending stiffness E I along the length; the
joints give the end fixity: an ideal U or S joint is a pin (no bending moment), a
flexure adds a rotational spring k_b [N m/rad]. The critical load is the lowest
eigenvalue P of

    (K_e + K_s) phi = P K_g phi

with Euler-Bernoulli beam elements (cubic Hermite; K_e the bending stiffness, K_g
the consistent geometric stiffness per unit compressive force, Przemieniecki 1968,
"Theory of Matrix Structural Analysis", ch. 15) and K_s the end springs. For one
uniform pinned segment it is pi^2 E I / L^2 (Euler); tests compare a stepped column
with its transcendental equation. A part of the leg no segment covers is taken as
rigid in bending. A leg known only by its axial stiffness has no buckling load: it
is reported as unknown (None).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from ..errors import InvalidInputError

Matrix = NDArray[np.float64]

ELEMENTS_PER_SEGMENT = 16
"""Beam elements per segment in the coarser of the two meshes. The cubic elements' error in P
falls as h^4 (measured: 2e-6 relative for 16 elements on a pinned column, 1.3e-7 for 32), so
Richardson's extrapolation P = P_2n + (P_2n - P_n) / 15 of the two meshes is used (error
below 1e-9 on the tests' columns)."""

RIGID_FACTOR = 1e6
"""E I of an uncovered (rigid) part: this times the largest segment's E I."""


def _element(ei: float, length: float) -> tuple[Matrix, Matrix]:
    l = length
    k = (
        ei
        / l**3
        * np.array(
            [
                [12, 6 * l, -12, 6 * l],
                [6 * l, 4 * l * l, -6 * l, 2 * l * l],
                [-12, -6 * l, 12, -6 * l],
                [6 * l, 2 * l * l, -6 * l, 4 * l * l],
            ]
        )
    )
    g = (
        1.0
        / (30.0 * l)
        * np.array(
            [[36, 3 * l, -36, 3 * l], [3 * l, 4 * l * l, -3 * l, -l * l], [-36, -3 * l, 36, -3 * l], [3 * l, -l * l, -3 * l, 4 * l * l]]
        )
    )
    return k, g


def critical_load(pieces: Sequence[tuple[float, float]], base_spring: float = 0.0, platform_spring: float = 0.0) -> float:
    """Lowest buckling load [N] of a column of ``pieces`` (length [m], E I [N m^2]), base end first.

    Args:
        pieces: the column's pieces in order, each (length, E I); E I may be ``math.inf`` (rigid).
        base_spring: rotational spring at the base end [N m/rad] (0: pinned; ``math.inf``: clamped).
        platform_spring: the same at the platform end.

    """
    coarse = _critical_load(pieces, base_spring, platform_spring, ELEMENTS_PER_SEGMENT)
    fine = _critical_load(pieces, base_spring, platform_spring, 2 * ELEMENTS_PER_SEGMENT)
    return fine + (fine - coarse) / 15.0


def _critical_load(pieces: Sequence[tuple[float, float]], base_spring: float, platform_spring: float, count: int) -> float:
    finite = [ei for _, ei in pieces if math.isfinite(ei)]
    if not finite:
        raise InvalidInputError("a column needs at least one piece of finite bending stiffness")
    rigid = RIGID_FACTOR * max(finite)
    elements: list[tuple[float, float]] = []
    for length, ei in pieces:
        if length <= 0.0:
            continue
        elements.extend([(length / count, ei if math.isfinite(ei) else rigid)] * count)
    n = 2 * (len(elements) + 1)
    k = np.zeros((n, n))
    g = np.zeros((n, n))
    for e, (length, ei) in enumerate(elements):
        ke, ge = _element(ei, length)
        k[2 * e : 2 * e + 4, 2 * e : 2 * e + 4] += ke
        g[2 * e : 2 * e + 4, 2 * e : 2 * e + 4] += ge
    total = sum(length for length, _ in elements)
    clamp = rigid * 1e3 / total
    k[1, 1] += min(base_spring, clamp)
    k[n - 1, n - 1] += min(platform_spring, clamp)
    free = [i for i in range(n) if i not in (0, n - 2)]  # the ends do not move sideways
    k, g = k[np.ix_(free, free)], g[np.ix_(free, free)]
    inverse = np.linalg.inv(np.linalg.cholesky(k))
    largest = float(np.linalg.eigvalsh(inverse @ g @ inverse.T)[-1])  # 1 / P of the lowest mode
    return 1.0 / largest


def euler_load(young: float, second_moment: float, length: float) -> float:
    """P_cr = pi^2 E I / L^2 [N] of a uniform pinned-pinned column (Euler)."""
    return math.pi**2 * young * second_moment / length**2
