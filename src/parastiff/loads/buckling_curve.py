"""A leg's buckling load as a function of its length over its stroke, P_cr(L), evaluated the same way everywhere.

The single-pose and the batched loaded analyses both evaluate this curve, so that
they agree to rounding. With the curve f(L) = L^2 P_cr(L) [N m^2]:

- a uniform segment between ideal joints (Euler): f = pi^2 E I, a constant, exact;
- any other column (a stepped tube + rod, flexure end springs): the Chebyshev
  interpolant of degree :data:`DEGREE` of :func:`.strength.buckling_load` (the FE
  column of :mod:`.buckling`) on the stroke [L_min, L_max], whose error is checked
  at the midpoints between the nodes when it is built (measured 2e-10 relative on the
  machining hexapod's leg, below the FE column's own 1e-9);
- a leg whose bending is unknown: no curve (None).

f varies slowly with L (f is constant for a uniform column and close to it for a
stepped one), hence the interpolation of f rather than of P_cr.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from numpy.polynomial import chebyshev
from numpy.typing import NDArray

from ..errors import InvalidInputError
from ..stiffness.legs import LegModel
from .strength import buckling_load, column

DEGREE = 16
"""Degree of the Chebyshev interpolant of a column without a closed form."""

CHECK_TOLERANCE = 1e-8
"""Largest relative error of the interpolant at the check points (else it is refused)."""


@dataclass(frozen=True, eq=False)
class BucklingCurve:
    """P_cr(L) = f(L) / L^2 on [low, high] [m], f a Chebyshev series in x = (2 L - low - high) / (high - low).

    Attributes:
        low, high: the leg lengths the curve covers [m] (equal for a leg of fixed length).
        coefficients: Chebyshev coefficients of f [N m^2] (one for a closed form).

    """

    low: float
    high: float
    coefficients: NDArray[np.float64]

    def __call__(self, length: float) -> float:
        """P_cr [N] at ``length`` [m] (within [low, high])."""
        c = self.coefficients
        if c.size == 1:
            return float(c[0]) / length**2
        x = (2.0 * length - self.low - self.high) / (self.high - self.low)
        return float(chebyshev.chebval(x, c)) / length**2


def _closed_form(leg: LegModel, length: float) -> float | None:
    """pi^2 E I [N m^2] when the leg is one uniform segment between ideal joints, else None."""
    pieces = column(leg, length)
    if pieces is None:
        return None
    base, platform = leg.joint("base"), leg.joint("platform")
    if (base is not None and base.bending is not None) or (platform is not None and platform.bending is not None):
        return None
    finite = [p for p in pieces if p[0] > 0.0]
    if len(finite) == 1 and math.isfinite(finite[0][1]):
        return math.pi**2 * finite[0][1]
    return None


def buckling_curve(leg: LegModel, low: float, high: float, name: str = "leg") -> BucklingCurve | None:
    """The curve of ``leg`` over lengths [low, high] [m], or None when its bending is unknown (built once per leg and range).

    Raises:
        InvalidInputError: the interpolant misses the FE column by more than :data:`CHECK_TOLERANCE`,
            or the fixed segments are longer than ``low``.

    """
    try:
        return _curve(leg, float(low), float(high))
    except InvalidInputError as exc:
        raise InvalidInputError(f"limb {name}: {exc}") from None


@lru_cache(maxsize=256)
def _curve(leg: LegModel, low: float, high: float) -> BucklingCurve | None:
    name = "leg"
    if column(leg, high, name) is None:
        return None
    constant = _closed_form(leg, high)
    if constant is not None:
        return BucklingCurve(low, high, np.array([constant]))
    if high <= low:
        value = buckling_load(leg, high, name)
        assert value is not None
        return BucklingCurve(low, high, np.array([value * high**2]))

    def f(x: NDArray[np.float64]) -> NDArray[np.float64]:
        lengths = 0.5 * (low + high) + 0.5 * (high - low) * x
        return np.array([buckling_load(leg, float(length), name) * length**2 for length in lengths])

    nodes = np.cos(math.pi * (np.arange(DEGREE + 1) + 0.5) / (DEGREE + 1))
    coefficients = chebyshev.chebfit(nodes, f(nodes), DEGREE)
    between = np.cos(math.pi * np.arange(1, DEGREE + 1) / (DEGREE + 1))
    exact = f(between)
    error = float(np.abs(chebyshev.chebval(between, coefficients) / exact - 1.0).max())
    if error > CHECK_TOLERANCE:
        raise InvalidInputError(
            f"its buckling load varies too fast over the stroke [{low:.6g}, {high:.6g}] m to interpolate "
            f"(error {error:.2g}); use a shorter stroke"
        )
    return BucklingCurve(low, high, np.asarray(coefficients, dtype=np.float64))


def padded_coefficients(curves: list[BucklingCurve | None]) -> NDArray[np.float64]:
    """N x (DEGREE + 1) coefficients, zero-padded; a row of NaN for a leg without a curve (the batched kernels read it)."""
    out = np.zeros((len(curves), DEGREE + 1))
    for i, curve in enumerate(curves):
        if curve is None:
            out[i] = np.nan
        else:
            out[i, : curve.coefficients.size] = curve.coefficients
    return out
