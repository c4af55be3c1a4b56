"""The record a batched analysis returns (SI, read-only arrays)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from ..errors import renamed_names, warn_renamed
from .kernels.status import OK, SINGULAR, UNREACHABLE

Array = NDArray[np.float64]


@dataclass(frozen=True, eq=False, repr=False)
class StiffnessBatchResult:
    """Stiffness of N poses under one wrench.

    Attributes:
        poses: N x 6 poses analysed [m, rad], with solved coordinates filled in; when
            nothing was solved and the input was already a C-contiguous float64 array,
            a read-only view of the caller's array (no copy).
        wrench: W = (F [N]; M [N m]) at the platform reference point, base-frame axes.
        status: N codes of :mod:`parastiff.batch.kernels.status` (0 ok, 1 unreachable, 2 singular).
        vwi: 1 / (W^T K^-1 W) [1/J] (eq. 17); NaN where status is not ok.
        deflection: D = K^-1 W = (dp [m]; dtheta [rad]), N x 6 (eq. 12); NaN where not ok.
        condition_number: scaled condition number of K (see
            :func:`~parastiff.stiffness.assembly.scaled_condition_number`); with the
            numba kernel an upper bound tr(K') tr(K'^-1) except where it was settled exactly.
        stiffness_matrix: K, N x 6 x 6 [N/m, N; N, N m/rad] (eq. 11), or None unless asked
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
    stiffness_matrix: Array | None
    forces: Array | None
    backend: str

    @property
    def stiffness(self) -> Array | None:
        """Deprecated name of :attr:`stiffness_matrix` (one release)."""
        warn_renamed("StiffnessBatchResult.stiffness", "stiffness_matrix")
        return self.stiffness_matrix

    @property
    def ok(self) -> NDArray[np.bool_]:
        """Mask of reachable, regular poses."""
        return self.status == OK

    def __repr__(self) -> str:
        """One line: how many poses, how many analysed, the VWI's range."""
        from ..display.tables import short_repr

        vwi = self.vwi[self.ok]
        return short_repr(
            "StiffnessBatchResult",
            poses=len(self.status),
            ok=int(self.ok.sum()),
            vwi_min=float(vwi.min()) if vwi.size else float("nan"),
            vwi_max=float(vwi.max()) if vwi.size else float("nan"),
            backend=self.backend,
        )

    def _repr_html_(self) -> str:
        """The status counts and a summary of every index over the analysed poses, as HTML tables."""
        from ..display.tables import block, table
        from .kernels.status import NAMES

        codes, counts = np.unique(np.asarray(self.status), return_counts=True)
        status = table(["status", "poses"], ([NAMES.get(int(c), f"code {int(c)}"), int(n)] for c, n in zip(codes, counts, strict=True)),
                       f"{len(self.status)} poses ({self.backend})")  # fmt: skip
        rows = []
        for name, values in (("VWI [1/J]", self.vwi), ("condition number [1]", self.condition_number)):
            good = np.asarray(values)[self.ok]
            rows.append([name, *(float(f(good)) if good.size else float("nan") for f in (np.min, np.median, np.max))])
        summary = table(["index", "min", "median", "max"], rows, "over the analysed poses")
        return block("StiffnessBatchResult", status, summary)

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


def empty_outputs(n_pose: int, n_limb: int, stiffness: bool = False, forces: bool = False) -> dict[str, NDArray[Any]]:
    """Uninitialised per-pose arrays of a result, filled by the kernels.

    Keys and shapes: ``status`` (N, int8), ``vwi`` (N), ``deflection`` (N x 6),
    ``condition_number`` (N) and, when asked for, ``stiffness`` (N x 6 x 6) and
    ``forces`` (N x n). Slices of them along the first axis stay C-contiguous, so
    a kernel can write a chunk of poses straight into its place.
    """
    out: dict[str, NDArray[Any]] = {
        "status": np.empty(n_pose, dtype=np.int8),
        "vwi": np.empty(n_pose),
        "deflection": np.empty((n_pose, 6)),
        "condition_number": np.empty(n_pose),
    }
    if stiffness:
        out["stiffness"] = np.empty((n_pose, 6, 6))
    if forces:
        out["forces"] = np.empty((n_pose, n_limb))
    return out


if not TYPE_CHECKING:  # the old names, for one release
    __getattr__ = renamed_names(__name__, {"BatchResult": "StiffnessBatchResult"}, globals())
