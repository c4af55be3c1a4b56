"""The first of tied extremes: a grid's worst or best point chosen the same way on every machine.

On a mirror-symmetric grid the smallest VWI comes in pairs equal to a few ulp, and which of
the two is smaller follows the last digits of the arithmetic (the numba and numpy backends,
or two CPUs, differ there). Values within ``TIED`` of the extreme count as tied and the first
of them in flat (grid) order is taken.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

TIED = 1e-12
"""Relative difference from the extreme below which a value counts as tied with it."""


def first_extreme(values: ArrayLike, largest: bool = False) -> int:
    """Flat index of the first value tied with the smallest (or ``largest``) finite one of ``values``; -1 when none is finite."""
    flat = np.asarray(values, dtype=np.float64).ravel()
    finite = np.isfinite(flat)
    if not finite.any():
        return -1
    extreme = float(flat[finite].max() if largest else flat[finite].min())
    tied = finite & (np.abs(flat - extreme) <= TIED * abs(extreme))
    return int(np.flatnonzero(tied)[0])
