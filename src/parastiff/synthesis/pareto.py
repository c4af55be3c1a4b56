"""Two or three objectives at once: pymoo's NSGA-II over the candidates, its front as CSV and PNG (extra ``pareto``).

Each objective is its index's worst case over the workspace, taken the way the index is
best (:attr:`~parastiff.workspace.map_indices.MapIndex.best`: a maximised one's smallest
value over the poses). A candidate's constraint is the smallest of its scaled margins
(:mod:`.evaluate`: the spec's bounds, the strokes, the cones) and whether every pose is
reachable with every limit on; NSGA-II ranks infeasible candidates after feasible ones
(pymoo's constraint domination). The front reported is the non-dominated feasible set of
the last population, with every objective recomputed in its index's unit. The run is
reproducible: pymoo's generator is seeded with the spec's seed, and on a Dask cluster
(``--scheduler``) each generation's candidates are tasks gathered in the population's order.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..errors import ClusterError, OptionalDependencyError
from ..workspace.map_indices import MAP_INDICES
from .candidates import CandidateCache
from .evaluate import Memo, evaluate, index_values, worst
from .spec import DesignSpec

Array = NDArray[np.float64]

FAILED = 1e300
"""The objective value (to minimise) of a candidate that is not a mechanism."""


@dataclass(frozen=True)
class ParetoPoint:
    """A design of the front: its variables and its objectives' worst cases (their units)."""

    variables: dict[str, float]
    objectives: dict[str, float]


@dataclass(frozen=True)
class ParetoResult:
    """The front and how it was found.

    Attributes:
        status: "pareto", or "infeasible: ..." when no candidate of the last population is feasible.
        objectives: the indices, in the spec's order, and "max" or "min" for each.
        front: the non-dominated feasible designs, sorted by the first objective.
        evaluations: distinct candidates rendered and evaluated.
        generations, population: NSGA-II's.

    """

    status: str
    objectives: tuple[tuple[str, str], ...]
    front: tuple[ParetoPoint, ...]
    evaluations: int
    generations: int
    population: int

    @property
    def optimal(self) -> bool:
        return self.status == "pareto"

    def as_dict(self) -> dict[str, Any]:
        """The JSON of ``parastiff design --json`` for a Pareto spec."""
        return {
            "status": self.status,
            "objectives": [{"index": name, "sense": sense} for name, sense in self.objectives],
            "front": [{"variables": p.variables, "objectives": p.objectives} for p in self.front],
            "evaluations": self.evaluations,
            "generations": self.generations,
            "population": self.population,
        }


def objective_values(spec: DesignSpec, cache: CandidateCache, values: dict[str, float]) -> tuple[Array, float, str | None]:
    """(each objective's worst case in its unit, the constraint (<= 0 feasible), why infeasible) of one candidate."""
    candidate = cache.candidate(values)
    memo = Memo()
    e = evaluate(candidate, spec, memo=memo)
    if candidate.mechanism is None:
        return np.full(len(spec.pareto), np.nan), 1.0, candidate.failure
    poses = candidate.poses(spec.offsets)
    worsts = np.array([worst(index_values(candidate, name, poses, spec, memo), MAP_INDICES[name].best)[0] for name in spec.pareto])
    violation = -float(e.margins.min()) if e.margins.size else -1.0
    if e.unreachable is not None or not np.isfinite(worsts).all():
        violation = max(violation, 1.0)
    return worsts, violation, e.failure


_WORKER_CACHES: dict[tuple[object, ...], CandidateCache] = {}
"""A worker process's candidate caches, by template, fixed arguments and variables (its traced template kept between tasks)."""

WORKER_CACHES = 4
"""Specs a worker keeps a cache for."""


def worker_cache(spec: DesignSpec) -> CandidateCache:
    """The cache of this process for ``spec``'s candidates (made on its first task: xacro traced once per worker)."""
    key = (str(spec.template), tuple(sorted(spec.args.items())), tuple(v.name for v in spec.variables))
    if key not in _WORKER_CACHES:
        while len(_WORKER_CACHES) >= WORKER_CACHES:
            _WORKER_CACHES.pop(next(iter(_WORKER_CACHES)))
        _WORKER_CACHES[key] = CandidateCache(spec, size=64)
    return _WORKER_CACHES[key]


def remote_objectives(spec: DesignSpec, points: list[dict[str, float]]) -> list[tuple[Array, float, str | None]]:
    """:func:`objective_values` of some candidates, in order, on this process's cache: a task a Dask worker runs."""
    cache = worker_cache(spec)
    return [objective_values(spec, cache, values) for values in points]


TASKS_PER_SLOT = 2
"""A generation's candidates cut into this many tasks per worker thread (a task ~0.5 s: Dask's ~1 ms a task is then nothing)."""


def in_order_chunks(points: list[dict[str, float]], tasks: int) -> list[list[dict[str, float]]]:
    """``points`` cut into at most ``tasks`` consecutive runs of near-equal size (their concatenation is ``points``)."""
    tasks = max(1, min(tasks, len(points)))
    size, extra = divmod(len(points), tasks)
    bounds = [0]
    for k in range(tasks):
        bounds.append(bounds[-1] + size + (1 if k < extra else 0))
    return [points[a:b] for a, b in zip(bounds[:-1], bounds[1:], strict=True)]


def connect_with_workers(distributed: Any, scheduler: str) -> Any:
    """A client of ``scheduler`` (``distributed``: :mod:`parastiff.workspace.distributed`) once a worker is there.

    Raises:
        ClusterError: the scheduler cannot be reached, or no worker joins it within ``NO_WORKER_TIMEOUT`` seconds.

    """
    client = distributed.connect(scheduler)
    try:
        client.wait_for_workers(1, timeout=distributed.NO_WORKER_TIMEOUT)
    except TimeoutError:
        client.close()
        raise ClusterError(
            f"no Dask worker at {str(scheduler)[:80]!r} for {distributed.NO_WORKER_TIMEOUT:g} s (a design's candidates need one)"
        ) from None
    return client


def pareto_front(spec: DesignSpec, progress: Callable[[int, int | None], None] | None = None, scheduler: str | None = None) -> ParetoResult:
    """NSGA-II over the spec's variables (module docstring); each generation's candidates on Dask when ``scheduler`` is given.

    On Dask a generation's candidates are cut into consecutive runs, :data:`TASKS_PER_SLOT` a
    worker thread (:func:`remote_objectives`: the worker renders and evaluates them, its cache
    and traced template kept between tasks), the spec sent to every worker once, the results
    gathered in the population's order, so the front is the local run's.

    Raises:
        OptionalDependencyError: pymoo (``pip install parastiff[pareto]``) or dask.distributed is not installed.
        ClusterError: the scheduler cannot be reached, or has no worker for
            :data:`~parastiff.workspace.distributed.NO_WORKER_TIMEOUT` seconds.

    """
    try:
        from pymoo.algorithms.moo.nsga2 import NSGA2
        from pymoo.core.problem import Problem
        from pymoo.optimize import minimize
    except ImportError:
        raise OptionalDependencyError("a Pareto design needs pymoo: pip install parastiff[pareto]") from None
    cache = CandidateCache(spec)
    senses = np.array([1.0 if MAP_INDICES[n].best == "max" else -1.0 for n in spec.pareto])
    lower, upper = spec.lower, spec.upper

    def values_of(x: Array) -> dict[str, float]:
        return dict(zip(spec.names, (float(v) for v in x), strict=True))

    class Designs(Problem):
        def __init__(self) -> None:
            super().__init__(n_var=len(spec.names), n_obj=len(spec.pareto), n_ieq_constr=1, xl=lower, xu=upper)

        def _evaluate(self, x: Array, out: dict[str, Any], *args: Any, **kwargs: Any) -> None:
            f, g = np.empty((x.shape[0], len(spec.pareto))), np.empty((x.shape[0], 1))
            points = [values_of(point) for point in x]
            if client is None:
                outcomes = [objective_values(spec, cache, v) for v in points]
            else:
                chunks = in_order_chunks(points, TASKS_PER_SLOT * max(1, sum(client.nthreads().values())))
                tasks = client.map(remote_objectives, [shared_spec] * len(chunks), chunks, pure=False)
                outcomes = [outcome for part in client.gather(tasks) for outcome in part]
                counted[0] += len(points)
            evaluated.update(  # the front is of the last population, every member evaluated in some generation: not again
                (tuple(point.values()), outcome) for point, outcome in zip(points, outcomes, strict=True)
            )
            for row, (worsts, violation, _) in enumerate(outcomes):
                f[row] = np.where(np.isfinite(worsts), -senses * worsts, FAILED)  # pymoo minimises
                g[row, 0] = violation
            out["F"], out["G"] = f, g
            if progress is not None:
                progress(cache.renders + counted[0], spec.population * spec.generations)

    counted = [0]
    evaluated: dict[tuple[float, ...], tuple[Array, float, str | None]] = {}
    client = None
    shared_spec: Any = None
    if scheduler is not None:
        from ..workspace import distributed

        client = connect_with_workers(distributed, scheduler)
        shared_spec = client.scatter(spec, broadcast=True)
    try:
        result = minimize(Designs(), NSGA2(pop_size=spec.population), ("n_gen", spec.generations), seed=spec.seed, verbose=False)
    finally:
        if client is not None:
            client.close()
    points: list[ParetoPoint] = []
    xs = np.atleast_2d(result.X) if result.X is not None else np.zeros((0, len(spec.names)))
    for x in xs:
        chosen = values_of(x)
        known = evaluated.get(tuple(chosen.values()))
        worsts, violation, _ = known if known is not None else objective_values(spec, cache, chosen)
        if violation <= 0.0:
            points.append(ParetoPoint(values_of(x), dict(zip(spec.pareto, (float(v) for v in worsts), strict=True))))
    points.sort(key=lambda p: p.objectives[spec.pareto[0]])
    objectives = tuple((name, MAP_INDICES[name].best) for name in spec.pareto)
    status = "pareto" if points else "infeasible: no candidate of the last population keeps every bound"
    return ParetoResult(status, objectives, tuple(points), cache.renders + counted[0], spec.generations, spec.population)


def write_front(folder: Path, result: ParetoResult, names: tuple[str, ...]) -> list[Path]:
    """``front.csv`` and ``front.png`` in ``folder`` (made if missing), both or neither."""
    from ..files import make_folder, write_together

    make_folder(folder)
    payloads: dict[Path, str | bytes] = {folder / "front.csv": front_csv(result, names), folder / "front.png": front_png(result)}
    return write_together(payloads)


def front_csv(result: ParetoResult, names: tuple[str, ...]) -> str:
    """One row a design of the front: its variables, then its objectives."""
    header = [*names, *(name for name, _ in result.objectives)]
    rows = [",".join(header)]
    for p in result.front:
        rows.append(",".join(repr(float(v)) for v in [*(p.variables[n] for n in names), *(p.objectives[o] for o, _ in result.objectives)]))
    return "\n".join(rows) + "\n"


def front_png(result: ParetoResult) -> bytes:
    """The front in the first two objectives (the third, if any, as colour)."""
    from ..workspace.plot import _pyplot, figure_png

    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(5.6, 4.2), dpi=120)
    (a, sa), (b, sb) = result.objectives[:2]
    xs = [p.objectives[a] for p in result.front]
    ys = [p.objectives[b] for p in result.front]
    if len(result.objectives) == 3:
        c = result.objectives[2][0]
        art = ax.scatter(xs, ys, c=[p.objectives[c] for p in result.front], cmap="viridis", s=14)
        fig.colorbar(art, ax=ax, label=f"{c} [{MAP_INDICES[c].unit}]")
    else:
        ax.plot(xs, ys, "o", color="#1f5fa8", markersize=4)
    ax.set_xlabel(f"worst {a} [{MAP_INDICES[a].unit}] ({'maximised' if sa == 'max' else 'minimised'})")
    ax.set_ylabel(f"worst {b} [{MAP_INDICES[b].unit}] ({'maximised' if sb == 'max' else 'minimised'})")
    ax.grid(True, linewidth=0.3)
    ax.set_title(f"Pareto front: {len(result.front)} designs, {result.evaluations} candidates", fontsize=8)
    fig.tight_layout()
    return figure_png(plt, fig)
