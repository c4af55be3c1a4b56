"""The per-leg constants table every compiled kernel takes (plain numpy: readable without numba).

One row per leg, one column per constant; the stiffness kernel reads the first
:data:`N_LEG` columns, the flexure kernel appends the legs' flexure data
(:data:`~parastiff.batch.flexure.COLUMNS`, from :data:`C_FLEXURE` on), the loaded
kernel its own columns (from :data:`C_Q` on). Built once per call by :func:`leg_table`.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

(C_BX, C_BY, C_BZ, C_AX, C_AY, C_AZ, C_RIG, C_OFF, C_SLOPE, C_LO, C_HI) = range(11)
"""b [m, platform frame], A [m, base frame], n, a, b of k = n / (a + b L) [N, m/m, 1], the allowed lengths [lo, hi] [m]."""
N_LEG = 11

C_FLEXURE = N_LEG
"""First column of the flexure kernel's rows of :data:`~parastiff.batch.flexure.COLUMNS`."""

(C_Q, C_M, C_CHEB_SCALE, C_CHEB_SUM, C_YIELD, C_BUCKLING_KNOWN, C_DEGREE) = range(N_LEG, N_LEG + 7)
"""The loaded kernel's: q [kg m], m [kg], the buckling curve's x = (2 L - C_CHEB_SUM) C_CHEB_SCALE
(its low + high [m] and 1 / (high - low), 0 for a single length [1/m]), F_y [N] (NaN: unknown),
1.0 where the buckling curve is known, its degree."""
N_LOADED_LEG = N_LEG + 7


def leg_table(geometry: Any, width: int = N_LEG) -> NDArray[np.float64]:
    """The first :data:`N_LEG` columns of the legs' table for a :class:`~parastiff.batch.BatchGeometry` (n x ``width``, C-contiguous).

    Columns past :data:`N_LEG` are left for the caller to fill.
    """
    out = np.empty((geometry.n_limbs, width))
    out[:, C_BX : C_BZ + 1] = geometry.platform_points
    out[:, C_AX : C_AZ + 1] = geometry.base_points
    out[:, C_RIG : C_SLOPE + 1] = geometry.factors
    out[:, C_LO] = geometry.lower_bounds()
    out[:, C_HI] = geometry.max_length + geometry.length_tolerance
    return out
