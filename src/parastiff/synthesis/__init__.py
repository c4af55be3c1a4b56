"""Design synthesis: which robot to build (``parastiff design SPEC.toml``, ``parastiff.design(spec)``).

- :mod:`.spec` the spec's keys and their checks;
- :mod:`.candidates` a candidate: the template rendered by xacro at its arguments (once each) and loaded;
- :mod:`.evaluate` a candidate over the workspace: worst cases, bounds, the optimiser's margins;
- :mod:`.optimize` the epigraph search with SLSQP or trust-constr and several starts;
- :mod:`.pareto` two or three objectives with pymoo's NSGA-II, the front as CSV and PNG;
- :mod:`.result` what is returned and printed; :mod:`.outputs` the files of ``-o DIR``.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import InvalidInputError
from .candidates import CandidateCache
from .optimize import Problem, Run, feasible, starts
from .pareto import ParetoResult, pareto_front
from .result import DesignResult
from .spec import DesignSpec, read_spec

__all__ = ["DesignResult", "DesignSpec", "ParetoResult", "design", "read_spec"]


def design(
    spec: DesignSpec | str | Path | Mapping[str, Any],
    seed: int | None = None,
    progress: Callable[[int, int | None], None] | None = None,
    scheduler: str | None = None,
) -> DesignResult | ParetoResult:
    """Search the spec's variables for the best worst case of its objective under its constraints.

    With ``[objective] pareto`` the search is NSGA-II's and the result its front (:mod:`.pareto`).

    Args:
        spec: a :class:`DesignSpec`, a TOML file's path or a mapping of its keys.
        seed: overrides the spec's ``[optimizer] seed`` (the random starts).
        progress: called with the candidates evaluated so far and their total (NSGA-II's population x
            generations; None for a gradient search).
        scheduler: a Dask scheduler's address: a Pareto spec's populations are evaluated there.

    Raises:
        InvalidInputError: a bad spec, a first start that is not a mechanism (its one line),
            or a scheduler with a single objective (its search evaluates locally).
        ClusterError: the scheduler cannot be reached.

    """
    chosen = spec if isinstance(spec, DesignSpec) else read_spec(spec, seed)
    if seed is not None and isinstance(spec, DesignSpec):
        from dataclasses import replace

        chosen = replace(chosen, seed=seed)
    if chosen.pareto:
        return pareto_front(chosen, progress, scheduler)
    if scheduler is not None:
        raise InvalidInputError(
            "--scheduler evaluates a Pareto spec's populations on Dask; a single objective's gradient search runs here "
            "(its candidates come one or two at a time)"
        )
    cache = CandidateCache(chosen)
    problem = Problem(chosen, cache, progress)
    points = starts(chosen, problem)
    initial = problem.at(points[0])
    if initial.candidate.failure is not None:
        raise InvalidInputError(f"the first start {problem.variables(points[0])} is not a mechanism: {initial.candidate.failure}")
    size = abs(initial.objective)
    problem.scale = size if np.isfinite(size) and size > 0.0 else 1.0
    runs = [problem.run(p) for p in points]
    best = _best(runs, chosen.objective[1])
    e = best.evaluation
    if not feasible(e):
        status = f"infeasible: {e.failure}"
    elif not best.success:
        status = f"not converged: {best.message}"
    else:
        status = "optimal"
    return DesignResult(
        status=status,
        variables=problem.variables(best.end),
        objective=e.objective,
        objective_index=chosen.objective[0],
        sense=chosen.objective[1],
        evaluation=e,
        initial_variables=problem.variables(points[0]),
        initial=initial,
        evaluations=cache.renders,
        history=best.history,
        starts=len(runs),
    )


def _best(runs: list[Run], sense: str) -> Run:
    """The feasible run with the best worst case (else the first): maximising, the largest."""
    good = [r for r in runs if feasible(r.evaluation) and np.isfinite(r.evaluation.objective)]
    if not good:
        return runs[0]
    return max(good, key=lambda r: r.evaluation.objective if sense == "max" else -r.evaluation.objective)
