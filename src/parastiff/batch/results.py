"""The record a batched analysis returns (SI, read-only arrays)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from .status import OK, SINGULAR, UNREACHABLE

Array = NDArray[np.float64]


@dataclass(frozen=True, eq=False)
class BatchResult:
    """Stiffness of N poses under one wrench.

    Attributes:
        poses: N x 6 poses analysed [m, rad], with solved coordinates filled in.
        wrench: W = (F [N]; M [N m]) at the platform reference point, base-frame axes.
        status: N codes of :mod:`parastiff.batch.status` (0 ok, 1 unreachable, 2 singular).
        vwi: 1 / (W^T K^-1 W) [1/J] (eq. 17); NaN where status is not ok.
        deflection: D = K^-1 W = (dp [m]; dtheta [rad]), N x 6 (eq. 12); NaN where not ok.
        condition_number: scaled condition number of K (see
            :func:`~parastiff.stiffness.assembly.scaled_condition_number`); with the
            numba kernel an upper bound tr(K') tr(K'^-1) except where it was settled exactly.
        stiffness: K, N x 6 x 6 [N/m, N; N, N m/rad] (eq. 11), or None unless asked
            for; NaN for unreachable poses.
        forces: axial limb forces f_i = k_i $_i^T D, N x n [N], tension positive
            (eq. 13), or None unless asked for.
        backend: "numba" or "numpy".

    """

    poses: Array
    wrench: Array
    status: NDArray[np.int8]
    vwi: Array
    deflection: Array
    condition_number: Array
    stiffness: Array | None
    forces: Array | None
    backend: str

    @property
    def ok(self) -> NDArray[np.bool_]:
        """Mask of reachable, regular poses."""
        return self.status == OK

    @property
    def unreachable(self) -> NDArray[np.bool_]:
        """Mask of poses out of reach (stroke limits, fixed lengths, unsolved coordinates)."""
        return self.status == UNREACHABLE

    @property
    def singular(self) -> NDArray[np.bool_]:
        """Mask of reachable poses where K is singular or too ill-conditioned."""
        return self.status == SINGULAR

    @property
    def invalid(self) -> NDArray[np.bool_]:
        """Mask of poses without a result (unreachable or singular)."""
        return self.status != OK

    def __len__(self) -> int:
        """Number of poses."""
        return int(self.status.shape[0])
