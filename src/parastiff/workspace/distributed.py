"""Running sweep tasks on a Dask cluster (dask.distributed), a bounded number in flight."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from ..batch import BatchGeometry
from ..errors import OptionalDependencyError
from .grid import WorkspaceGrid

IN_FLIGHT_PER_THREAD = 2
"""Tasks submitted ahead per worker thread: results are tiny, inputs are built on the worker."""


def _distributed() -> Any:
    try:
        import distributed
    except ImportError as exc:
        raise OptionalDependencyError(
            "running a sweep on a Dask cluster needs dask.distributed: pip install parastiff[distributed]"
        ) from exc
    return distributed


def _task(geometry: BatchGeometry, grid: WorkspaceGrid, start: int, stop: int, wrench: np.ndarray, backend: str) -> Any:
    from .sweep import chunk_stats

    # Worker threads already run in parallel: the serial kernel avoids oversubscription.
    return chunk_stats(geometry, grid, start, stop, wrench, parallel=False, backend=backend)


def run_tasks(
    scheduler: str | Any,
    geometries: Sequence[BatchGeometry],
    grid: WorkspaceGrid,
    tasks: Sequence[tuple[int, int, int]],
    wrench: np.ndarray,
    backend: str,
    progress: Callable[[int, int], Any] | None,
    total: int,
) -> dict[int, list[Any]]:
    """Run (design index, start, stop) tasks on the cluster; returns each design's chunk statistics."""
    distributed = _distributed()
    own = not isinstance(scheduler, distributed.Client)
    client: Any = distributed.Client(scheduler) if own else scheduler
    try:
        threads = max(sum(client.nthreads().values()), 1)
        geoms = client.scatter(list(geometries), broadcast=True)
        grid_future = client.scatter(grid, broadcast=True)
        window = IN_FLIGHT_PER_THREAD * threads
        parts: dict[int, list[Any]] = {k: [] for k in range(len(geometries))}
        pending = iter(tasks)
        meta: dict[Any, tuple[int, int]] = {}

        def submit_next(queue: Any) -> None:
            task = next(pending, None)
            if task is None:
                return
            k, start, stop = task
            future = client.submit(_task, geoms[k], grid_future, start, stop, wrench, backend, pure=False)
            meta[future] = (k, stop - start)
            queue.add(future)

        queue = distributed.as_completed([])
        for _ in range(window):
            submit_next(queue)
        done = 0
        for future in queue:
            k, n = meta.pop(future)
            parts[k].append(future.result())
            future.release()
            done += n
            if progress is not None:
                progress(done, total)
            submit_next(queue)
        return parts
    finally:
        if own:
            client.close()
