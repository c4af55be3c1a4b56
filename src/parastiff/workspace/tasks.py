"""The unit of work of a design sweep: a task (one design, one chunk of grid indices) and the function it runs.

Both the local loop (:mod:`.sweep`) and the Dask runner (:mod:`.distributed`)
import this module; neither imports the other's internals. A task carries only a
design index and a flat-index range; its inputs are the design's
:class:`~parastiff.batch.BatchGeometry` and the grid description, and it returns
a :class:`ChunkStats` of four numbers, so that its memory is bounded by the chunk
size (about 250 bytes a pose) whatever the grid size.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..batch import BatchGeometry, evaluate
from ..batch.closure import solve_free_coordinates
from ..batch.kernels.status import OK
from .extremes import TIED, first_extreme
from .grid import WorkspaceGrid


@dataclass(frozen=True)
class SweepTask:
    """Design number ``design`` (an index into the sweep's geometries) over the grid's flat indices start..stop-1."""

    design: int
    start: int
    stop: int

    @property
    def size(self) -> int:
        """Number of poses of the task."""
        return self.stop - self.start


def sweep_tasks(designs: int, grid: WorkspaceGrid, chunk_size: int) -> list[SweepTask]:
    """The tasks of a sweep of ``designs`` designs over ``grid``: every design times every chunk of ``chunk_size`` poses."""
    return [SweepTask(k, start, stop) for k in range(designs) for start, stop in grid.chunks(chunk_size)]


@dataclass(frozen=True)
class ChunkStats:
    """Reduction of one chunk: the smallest VWI [1/J], its flat index, the sum [1/J] and count of VWI over OK poses, and the poses evaluated."""

    worst: float
    worst_index: int
    total: float
    count: int
    evaluated: int

    @staticmethod
    def combine(parts: Sequence[ChunkStats]) -> ChunkStats:
        """Reduce several chunks' statistics into one."""
        smallest = min(p.worst for p in parts)
        tied = [p for p in parts if p.worst <= smallest + TIED * abs(smallest)]  # a symmetric grid's pairs: the first by index
        worst = min(tied, key=lambda p: p.worst_index if p.worst_index >= 0 else np.iinfo(np.int64).max)
        return ChunkStats(
            worst.worst, worst.worst_index, sum(p.total for p in parts), sum(p.count for p in parts), sum(p.evaluated for p in parts)
        )


def chunk_stats(
    geometry: BatchGeometry,
    grid: WorkspaceGrid,
    start: int,
    stop: int,
    wrench: NDArray[np.float64],
    parallel: bool = True,
    backend: str = "auto",
) -> ChunkStats:
    """Evaluate poses start..stop-1 of ``grid`` under ``wrench`` [N, N m] and reduce them (what a task runs)."""
    poses, converged = solve_free_coordinates(geometry, grid.poses(start, stop), geometry.default_solved)
    out = evaluate(geometry, poses, wrench, backend=backend, parallel=parallel)
    ok = (out["status"] == OK) & converged
    vwi = out["vwi"]
    if not ok.any():
        return ChunkStats(float("inf"), -1, 0.0, 0, stop - start)
    masked = np.where(ok, vwi, np.inf)
    i = first_extreme(np.where(ok, vwi, np.nan))
    if i < 0:  # no finite VWI (a zero wrench: infinite everywhere): the first pose with a result
        i = int(np.flatnonzero(ok)[0])
    return ChunkStats(float(masked[i]), start + i, float(vwi[ok].sum()), int(ok.sum()), stop - start)
