"""Batched stiffness analysis: N platform poses per call, no Python loop per pose.

    >>> import numpy as np, parastiff
    >>> mech = parastiff.load("paper_6sps")
    >>> poses = np.tile([0.0, 0.0, 0.43, 0.0, 0.0, 0.0], (1000, 1))
    >>> res = mech.analyze_many(poses, [0, 0, -1, 0, 0, 0])
    >>> res.vwi[res.ok]                                # [1/J]

Layers: :mod:`.geometry` (the plain arrays of a mechanism), :mod:`.closure`
(rotations, free coordinates), :mod:`.kernels.numpy_reference` (vectorised reference),
:mod:`.kernels.numba_backend` (fused compiled kernel), :mod:`.analyze` (validation,
chunking, exact singularity decisions).
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

from ..errors import warn_renamed
from .geometry import BatchGeometry
from .kernels import status

if TYPE_CHECKING:
    from .analyze import BACKENDS, analyze_many, as_poses, evaluate
    from .results import StiffnessBatchResult
else:
    _LAZY = {
        "BACKENDS": ".analyze",
        "analyze_many": ".analyze",
        "as_poses": ".analyze",
        "evaluate": ".analyze",
        "StiffnessBatchResult": ".results",
    }

    def __getattr__(name: str) -> Any:
        """The analysis' names, imported on first use: the single-pose path needs only the closure and geometry."""
        if name in _LAZY:
            value = getattr(importlib.import_module(_LAZY[name], __name__), name)
            globals()[name] = value
            return value
        if name == "BatchResult":  # the old name, for one release
            warn_renamed(f"{__name__}.BatchResult", "StiffnessBatchResult")
            return __getattr__("StiffnessBatchResult")
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


__all__ = ["BACKENDS", "BatchGeometry", "StiffnessBatchResult", "analyze_many", "as_poses", "evaluate", "status"]
