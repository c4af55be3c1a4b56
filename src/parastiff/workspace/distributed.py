"""Running sweep tasks on a Dask cluster (dask.distributed), a bounded number in flight, surviving lost workers.

Faults and what becomes of them:

- a worker dies (killed, out of memory): the scheduler reruns its tasks elsewhere
  (up to ``distributed.scheduler.allowed-failures`` times); a task it then gives up
  on (``KilledWorker``) or a future lost with the connection is submitted again, up
  to ``RESUBMISSIONS`` times;
- a task raises: Dask reruns it ``TASK_RETRIES`` times, then its error is raised here;
- no worker left for ``NO_WORKER_TIMEOUT``, the scheduler out of reach at the start
  (``CONNECT_TIMEOUT``) or lost later: :class:`~parastiff.errors.ClusterError`, one line.

Each task carries its design's geometry and the grid description (a few kB, no
scattered data that a dead worker could take with it) and returns four numbers; the
results are reduced in task order, so the sweep gives the local loop's numbers bit
for bit.
"""

from __future__ import annotations

import contextlib
import threading
import time
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from ..batch import BatchGeometry
from ..errors import ClusterError, OptionalDependencyError, ParastiffError
from .grid import WorkspaceGrid
from .tasks import ChunkStats, SweepTask, chunk_stats

IN_FLIGHT_PER_THREAD = 2
"""Tasks submitted ahead per worker thread: results are tiny, inputs are built on the worker."""
CONNECT_TIMEOUT = 10.0
"""Seconds to reach the scheduler when the sweep connects to an address [s]."""
CONNECT_GRACE = 5.0
"""Seconds beyond ``CONNECT_TIMEOUT`` after which a connection attempt that has not returned is given up [s]."""
NO_WORKER_TIMEOUT = 30.0
"""Seconds with no worker in the cluster (or the scheduler unreachable) before the sweep fails [s]."""
CLIENT_GONE = frozenset({"closing", "closed", "failed"})
"""``distributed.Client.status`` values of a client that lost its scheduler for good (it retries for its reconnect timeout first)."""
TASK_RETRIES = 2
"""Dask's reruns of a task that raised (``client.submit(..., retries=)``)."""
RESUBMISSIONS = 5
"""Submissions again of a task whose future was lost (its workers kept dying, the connection dropped)."""
POLL = 0.5
"""Seconds between checks of the cluster while no task finishes [s]."""
TICK = 0.005
"""Seconds between looks at the futures in flight [s] (a task of 2^19 poses takes ~50 ms)."""


def _distributed() -> Any:
    try:
        import distributed
    except ImportError as exc:
        raise OptionalDependencyError(
            "running a sweep on a Dask cluster needs dask.distributed: pip install parastiff[distributed]"
        ) from exc
    return distributed


def _first_line(exc: BaseException) -> str:
    text = str(exc).strip().splitlines()
    return text[0][:160] if text else type(exc).__name__


def connect(scheduler: str) -> Any:
    """A ``distributed.Client`` of the scheduler at ``scheduler``, or :class:`ClusterError` after ``CONNECT_TIMEOUT`` seconds.

    Dask's own timeout covers a TCP connection that fails; a peer that accepts the
    connection and never answers in Dask's protocol (an HTTP server, say) would hold
    the call for ever, so it runs in a daemon thread with a hard deadline.
    """
    distributed = _distributed()
    outcome: dict[str, Any] = {}

    def attempt() -> None:
        try:
            outcome["client"] = distributed.Client(scheduler, timeout=CONNECT_TIMEOUT, set_as_default=False)
        except Exception as exc:  # reported below, in the caller's thread
            outcome["error"] = exc

    thread = threading.Thread(target=attempt, name="parastiff-dask-connect", daemon=True)
    thread.start()
    thread.join(CONNECT_TIMEOUT + CONNECT_GRACE)
    if "client" in outcome:
        return outcome["client"]
    cause = _first_line(outcome["error"]) if "error" in outcome else "no answer in Dask's protocol"
    raise ClusterError(
        f"scheduler: cannot reach the Dask scheduler at {str(scheduler)[:80]!r} within {CONNECT_TIMEOUT:g} s ({cause})"
    ) from None


class _Runner:
    """The submission loop of one sweep on one client (state: the tasks' results, futures in flight, attempts)."""

    def __init__(self, client: Any, geometries: Sequence[BatchGeometry], grid: WorkspaceGrid, wrench: np.ndarray, backend: str) -> None:
        self.distributed = _distributed()
        self.client, self.geometries, self.grid, self.wrench, self.backend = client, geometries, grid, wrench, backend
        self.in_flight: dict[Any, int] = {}
        self.attempts: dict[int, int] = {}
        self.lost = (self.distributed.KilledWorker, self.distributed.client.FutureCancelledError, OSError, TimeoutError)
        self.address = str(getattr(getattr(client, "scheduler", None), "address", "its address"))

    def submit(self, index: int, task: SweepTask) -> None:
        self.attempts[index] = self.attempts.get(index, 0) + 1
        # Worker threads already run in parallel: the serial kernel avoids oversubscription.
        future = self.client.submit(
            chunk_stats,
            self.geometries[task.design],
            self.grid,
            task.start,
            task.stop,
            self.wrench,
            parallel=False,
            backend=self.backend,
            pure=False,
            retries=TASK_RETRIES,
        )
        self.in_flight[future] = index

    def result(self, future: Any, index: int, task: SweepTask) -> ChunkStats | None:
        """The task's statistics; None when its future was lost and it was submitted again."""
        try:
            stats = future.result()
        except self.lost as exc:
            if self.attempts[index] > RESUBMISSIONS:
                raise ClusterError(
                    f"sweep task {index} (design {task.design}, poses {task.start}..{task.stop - 1}) lost "
                    f"{self.attempts[index]} times on the Dask cluster at {self.address}: {_first_line(exc)}"
                ) from None
            self.submit(index, task)
            return None
        finally:
            future.release()
        return stats

    def threads(self) -> int:
        """Worker threads in the cluster now (0 when the scheduler cannot be asked)."""
        try:
            return sum(self.client.nthreads().values())
        except Exception:  # noqa: BLE001 - a client whose scheduler is gone fails in several ways (OSError, AttributeError on None)
            return 0

    def workers(self) -> int | None:
        """Number of workers the scheduler knows, None when it cannot be asked."""
        try:
            return len(self.client.nthreads())
        except Exception:  # noqa: BLE001 - CommClosedError is an OSError; a lost scheduler can also leave None where info was
            return None

    def wait(self) -> set[Any]:
        """Futures finished (or failed, or lost) within ``POLL`` seconds; empty when none.

        Polls ``future.done()`` every ``TICK`` seconds rather than calling
        ``distributed.wait``, which needs the client to be the process's default.
        """
        deadline = time.monotonic() + POLL
        while True:
            done = {f for f in self.in_flight if f.done()}
            if done or time.monotonic() > deadline:
                return done
            time.sleep(TICK)


def run_tasks(
    scheduler: str | Any,
    geometries: Sequence[BatchGeometry],
    grid: WorkspaceGrid,
    tasks: Sequence[SweepTask],
    wrench: np.ndarray,
    backend: str,
    progress: Callable[[int, int], Any] | None,
    total: int,
) -> dict[int, list[ChunkStats]]:
    """Run the tasks on the cluster; returns each design's chunk statistics in task order.

    Raises:
        ClusterError: the scheduler cannot be reached, no worker is left for
            ``NO_WORKER_TIMEOUT`` seconds, or a task was lost more than ``RESUBMISSIONS`` times.

    """
    distributed = _distributed()
    own = not isinstance(scheduler, distributed.Client)
    client: Any = connect(scheduler) if own else scheduler
    try:
        return _run_all(client, geometries, grid, tasks, wrench, backend, progress, total)
    except ParastiffError:
        raise
    except Exception as exc:  # noqa: BLE001 - the cluster failed under the client (a scheduler killed mid-sweep): one line
        address = str(getattr(getattr(client, "scheduler", None), "address", "its address"))
        raise ClusterError(f"the Dask cluster at {address} failed during the sweep: {type(exc).__name__}: {_first_line(exc)}") from None
    finally:
        if own:
            with contextlib.suppress(Exception):  # closing a client whose scheduler is gone may fail too
                client.close()


def _run_all(
    client: Any,
    geometries: Sequence[BatchGeometry],
    grid: WorkspaceGrid,
    tasks: Sequence[SweepTask],
    wrench: np.ndarray,
    backend: str,
    progress: Callable[[int, int], Any] | None,
    total: int,
) -> dict[int, list[ChunkStats]]:
    """:func:`run_tasks` on a connected client."""
    runner = _Runner(client, geometries, grid, wrench, backend)
    window = IN_FLIGHT_PER_THREAD * max(runner.threads(), 1)
    results: list[ChunkStats | None] = [None] * len(tasks)
    queued = iter(range(len(tasks)))
    done = poses_done = 0
    last_worker = time.monotonic()

    def gone() -> bool:
        return str(getattr(client, "status", "running")) in CLIENT_GONE

    def lost() -> ClusterError:
        return ClusterError(
            f"lost the connection to the Dask scheduler at {runner.address}: the client gave up reconnecting "
            f"({len(tasks) - done} of {len(tasks)} sweep tasks unfinished)"
        )

    while done < len(tasks):
        try:
            while len(runner.in_flight) < window and (index := next(queued, None)) is not None:
                runner.submit(index, tasks[index])
            finished = runner.wait()
            for future in finished:
                index = runner.in_flight.pop(future)
                stats = runner.result(future, index, tasks[index])
                if stats is not None:
                    results[index] = stats
                    done += 1
                    poses_done += tasks[index].size
                    if progress is not None:
                        progress(poses_done, total)
        except ParastiffError:
            raise
        except Exception:  # noqa: BLE001 - a client that gave up on its scheduler refuses a submit or a result ("Client is closed")
            if gone():
                raise lost() from None
            raise
        if not finished and gone():
            raise lost()
        workers = None if finished else runner.workers()
        if finished or workers:
            last_worker = time.monotonic()
        elif time.monotonic() - last_worker > NO_WORKER_TIMEOUT:
            fault = "no Dask worker left" if workers == 0 else "lost the connection to the Dask scheduler"
            raise ClusterError(
                f"{fault} at {runner.address} for {NO_WORKER_TIMEOUT:g} s ({len(tasks) - done} of {len(tasks)} sweep tasks unfinished)"
            )
    parts: dict[int, list[ChunkStats]] = {k: [] for k in range(len(geometries))}
    for task, stats in zip(tasks, results, strict=True):
        assert stats is not None
        parts[task.design].append(stats)
    return parts
