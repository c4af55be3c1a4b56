"""The gradient-based search: the worst case through an epigraph, SciPy's SLSQP or trust-constr, several starts.

The worst case over the workspace is not smooth (the worst pose changes), so the search
is over z = (u, tau) with u the variables scaled to [0, 1] and tau a bound on the
objective (scaled by its size at the first start): maximising, it maximises tau subject
to I_p(u) >= tau at every workspace pose p (minimising, tau >= I_p(u)), and to every margin
of :mod:`.evaluate` >= 0. At a solution tau is the worst case; the result reports the
worst case recomputed at the returned variables, not tau.

Gradients are forward differences through the candidates (:data:`STEP` of each range: a
new template rendering per variable), every pose and margin at once; they agree with
central differences to ~1e-6 (tests/test_design.py). An objective of a block's eigenvalues
is differenced along each eigenvector of the base point (d lambda = v^T dK v), so that two
eigenvalues crossing at the optimum (a translational stiffness made isotropic) leave each
column's derivative its own instead of a kink the sorted values would straddle. Starts: the spec's [initial] (or the
middle of the ranges), then points drawn from a generator seeded with the spec's seed.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import minimize

from .candidates import CandidateCache
from .evaluate import FAILED_MARGIN, Evaluation, evaluate
from .spec import DesignSpec

Array = NDArray[np.float64]

STEP = 1e-6
"""Forward-difference step, a fraction of each variable's range: the template's numbers are
written in full precision, so rounding is ~1e-16 / STEP = 1e-10 of a derivative and
truncation ~STEP of it."""


@dataclass
class Run:
    """One start: where it began, where it ended, and its worst case after every iteration."""

    start: Array
    end: Array
    evaluation: Evaluation
    success: bool
    message: str
    history: list[float] = field(default_factory=list)


class Problem:
    """The spec's search over scaled variables u in [0, 1]^n (module docstring)."""

    def __init__(self, spec: DesignSpec, cache: CandidateCache, progress: Callable[[int, int | None], None] | None = None) -> None:
        self.spec = spec
        self.cache = cache
        self.progress = progress
        self.scale = 1.0
        self.margin_count: int | None = None
        self.sample_count: int | None = None
        self._evaluations: dict[bytes, Evaluation] = {}

    def variables(self, u: Array) -> dict[str, float]:
        """The variables (the template's units) at scaled ``u``."""
        values = self.spec.lower + np.clip(u, 0.0, 1.0) * (self.spec.upper - self.spec.lower)
        return dict(zip(self.spec.names, (float(v) for v in values), strict=True))

    def scaled(self, values: dict[str, float]) -> Array:
        """The scaled u of ``values``."""
        return (np.array([values[n] for n in self.spec.names]) - self.spec.lower) / (self.spec.upper - self.spec.lower)

    def at(self, u: Array) -> Evaluation:
        """The evaluation at ``u`` (each u once)."""
        key = np.asarray(u, dtype=np.float64).tobytes()
        if key not in self._evaluations:
            self._evaluations[key] = evaluate(self.cache.candidate(self.variables(u)), self.spec, self.scale)
            if self.progress is not None:
                self.progress(self.cache.renders, None)
            if self.margin_count is None and self._evaluations[key].candidate.mechanism is not None:
                self.margin_count = self._evaluations[key].margins.size
                self.sample_count = self._evaluations[key].samples.size
        return self._evaluations[key]

    def samples(self, u: Array) -> Array:
        """The objective at every pose over its scale; a failed candidate's as far from good as :data:`FAILED_MARGIN`."""
        sense = 1.0 if self.spec.objective[1] == "max" else -1.0
        e = self.at(u)
        if e.candidate.mechanism is None:
            return np.full(self.sample_count or 1, sense * FAILED_MARGIN * 1e3)
        return np.nan_to_num(e.samples / self.scale, nan=sense * FAILED_MARGIN * 1e3)

    def margins(self, u: Array) -> Array:
        """The scaled margins (>= 0 wanted); a failed candidate's all :data:`FAILED_MARGIN`."""
        e = self.at(u)
        if e.candidate.mechanism is None:
            return np.full(self.margin_count or 0, FAILED_MARGIN)
        return e.margins

    def jacobians(self, u: Array) -> tuple[Array, Array]:
        """Forward differences of :meth:`samples` and :meth:`margins` at ``u`` (N x n, M x n).

        An objective of eigenvalues is differenced along its eigenvectors at ``u``:
        d lambda_k = v_k^T dK v_k, which stays the derivative of each eigenvalue where two
        cross (sorting them would swap the columns between the two evaluations).
        """
        s0, m0 = self.samples(u), self.margins(u)
        js, jm = np.zeros((s0.size, u.size)), np.zeros((m0.size, u.size))
        base = self.at(u).blocks
        if base is not None and not np.isfinite(base).all():
            base = None
        vectors = None if base is None else np.linalg.eigh(base)[1]
        for j in range(u.size):
            h = STEP if u[j] + STEP <= 1.0 else -STEP
            moved = u.copy()
            moved[j] += h
            blocks = self.at(moved).blocks
            if vectors is not None and blocks is not None and base is not None and np.isfinite(blocks).all():
                change = np.einsum("nik,nij,njk->nk", vectors, blocks - base, vectors)  # v_k^T dK v_k
                js[:, j] = change.ravel() / (h * self.scale)
            else:
                js[:, j] = (self.samples(moved) - s0) / h
            jm[:, j] = (self.margins(moved) - m0) / h
        return js, jm

    def run(self, start: Array) -> Run:
        """One start of the epigraph search."""
        n = start.size
        sense = self.spec.objective[1]
        first = self.samples(start)
        tau0 = float(first.min() if sense == "max" else first.max())
        z0 = np.concatenate([start, [tau0]])
        sign = -1.0 if sense == "max" else 1.0  # minimise sign * tau

        def objective(z: Array) -> tuple[float, Array]:
            grad = np.zeros(n + 1)
            grad[n] = sign
            return sign * float(z[n]), grad

        def epigraph(z: Array) -> Array:
            s = self.samples(z[:n])
            return (s - z[n]) if sense == "max" else (z[n] - s)

        def epigraph_jac(z: Array) -> Array:
            js, _ = self.jacobians(z[:n])
            tau = np.full((js.shape[0], 1), -1.0 if sense == "max" else 1.0)
            return np.hstack([js if sense == "max" else -js, tau])

        def margins(z: Array) -> Array:
            return self.margins(z[:n])

        def margins_jac(z: Array) -> Array:
            _, jm = self.jacobians(z[:n])
            return np.hstack([jm, np.zeros((jm.shape[0], 1))])

        constraints = [{"type": "ineq", "fun": epigraph, "jac": epigraph_jac}]
        if self.margins(start).size:
            constraints.append({"type": "ineq", "fun": margins, "jac": margins_jac})
        history: list[float] = []

        def record(z: Array, *_: object) -> bool:
            history.append(self.at(np.clip(z[:n], 0.0, 1.0)).objective)
            return False

        bounds = [(0.0, 1.0)] * n + [(None, None)]
        options: dict[str, object] = {"maxiter": self.spec.max_iterations}
        if self.spec.method == "slsqp":
            options["ftol"] = 1e-8
        result = minimize(
            objective,
            z0,
            jac=True,
            method="SLSQP" if self.spec.method == "slsqp" else "trust-constr",
            bounds=bounds,
            constraints=constraints,
            options=options,
            callback=record,
        )
        end = np.clip(np.asarray(result.x[:n], dtype=np.float64), 0.0, 1.0)
        return Run(start, end, self.at(end), bool(result.success), str(result.message), history)


def starts(spec: DesignSpec, problem: Problem) -> list[Array]:
    """The starting points (scaled): [initial] or the middle, then seeded random points."""
    values = {v.name: spec.initial.get(v.name, 0.5 * (v.lower + v.upper)) for v in spec.variables}
    first = problem.scaled(values)
    rng = np.random.default_rng(spec.seed)
    return [first] + [rng.uniform(0.0, 1.0, size=first.size) for _ in range(spec.starts - 1)]


def feasible(e: Evaluation) -> bool:
    """Whether the candidate is a mechanism, keeps every bound (within :data:`.evaluate.BOUND_TOLERANCE`) and reaches every pose."""
    return e.failure is None
