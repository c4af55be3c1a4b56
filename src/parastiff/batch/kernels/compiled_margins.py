"""The numba kernels of a design's margins (extra ``fast``): each bound's scaled margins and its worst case in one pass.

The same operations, element by element, as the numpy path of
:mod:`parastiff.synthesis.evaluate` (its reference; the tests compare the two bit for bit):
a margin is (value - bound) / size for a lower bound and (bound - value) / size for an upper
one; a stroke's (length - limit) / stroke per leg; a cone's (cone - angle) in degrees times
pi / 180 (numpy's ``radians``). numpy does each of them as a pass of its own over arrays of
1000 to 12 000 numbers (one to two ns a number a pass), this in one.
"""

from __future__ import annotations

import numba
import numpy as np

LARGEST = 1.7976931348623157e308
"""The largest finite float64: numpy's nan_to_num maps infinity to it."""

DEGREE = np.pi / 180.0
"""numpy's ``radians`` factor (deg2rad is x * (pi / 180))."""


@numba.njit(cache=True, nogil=True, error_model="numpy")
def bound_margins(values, bound, size, lower, failed, out):  # pragma: no cover - compiled
    """The margins of every value (N x m, C order) into ``out`` (N m) and the flat index of the worst value.

    ``lower``: a lower bound (worst: the smallest value) or an upper one (the largest); the
    first NaN is the worst. A NaN margin becomes ``failed`` and an infinite one the largest
    float of its sign, as numpy's nan_to_num (which leaves finite ones alone).
    """
    flat = values.ravel()
    worst, best, unknown = 0, flat[0], False
    for i in range(flat.size):
        v = flat[i]
        m = (v - bound) / size if lower else (bound - v) / size
        if m != m:
            m = failed
        elif m == np.inf:
            m = LARGEST
        elif m == -np.inf:
            m = -LARGEST
        out[i] = m
        if not unknown:
            if v != v:
                worst, unknown = i, True
            elif (v < best) if lower else (v > best):
                worst, best = i, v
    return worst


@numba.njit(cache=True, nogil=True, error_model="numpy")
def column_margins(values, limit, scale, lower, multiply, out):  # pragma: no cover - compiled
    """Column by column (N x n into ``out``): (value - limit) or, not ``lower``, (limit - value), over ``scale`` or times it (``multiply``).

    A stroke's margins divide by the stroke; a cone's multiply the degrees by
    :data:`DEGREE`. Returns the flat index of the smallest margin (the first NaN).
    """
    worst, best, unknown = 0, np.inf, False
    for r in range(values.shape[0]):
        for c in range(values.shape[1]):
            difference = values[r, c] - limit[c] if lower else limit[c] - values[r, c]
            m = difference * scale[c] if multiply else difference / scale[c]
            out[r, c] = m
            if not unknown:
                if m != m:
                    worst, unknown = r * values.shape[1] + c, True
                elif m < best or (r == 0 and c == 0):
                    worst, best = r * values.shape[1] + c, m
    return worst
