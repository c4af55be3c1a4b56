"""Batched stiffness analysis: N platform poses per call, no Python loop per pose.

    >>> import numpy as np, parastiff
    >>> mech = parastiff.load("paper_6sps")
    >>> poses = np.tile([0.0, 0.0, 0.43, 0.0, 0.0, 0.0], (1000, 1))
    >>> res = mech.analyze_many(poses, [0, 0, -1, 0, 0, 0])
    >>> res.vwi[res.ok]                                # [1/J]

Layers: :mod:`.geometry` (the plain arrays of a mechanism), :mod:`.closure`
(rotations, free coordinates), :mod:`.kernel_numpy` (vectorised reference),
:mod:`.kernel_numba` (fused compiled kernel), :mod:`.analyze` (validation,
chunking, exact singularity decisions).
"""

from __future__ import annotations

from . import status
from .analyze import BACKENDS, analyze_many, as_poses, evaluate
from .geometry import BatchGeometry
from .results import BatchResult

__all__ = ["BACKENDS", "BatchGeometry", "BatchResult", "analyze_many", "as_poses", "evaluate", "status"]
