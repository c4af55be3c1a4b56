"""What a design run returns and prints (``parastiff design --json``: a stable interface)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .evaluate import Bound, Evaluation

ACTIVE = 1e-4
"""A bound is active when its worst value is within this fraction of the bound (or of 1 for a zero bound)."""


def _number(value: float) -> float | None:
    return float(value) if np.isfinite(value) else None


def bound_dict(b: Bound) -> dict[str, Any]:
    """One bound as JSON: index, value, min/max, active, met."""
    active = abs(b.value - b.bound) <= ACTIVE * max(abs(b.bound), 1.0) if np.isfinite(b.value) else False
    return {
        "index": b.index,
        "value": _number(b.value),
        "min": b.bound if b.kind == "min" else None,
        "max": b.bound if b.kind == "max" else None,
        "active": bool(active),
        "met": bool(b.met),
        "pose": b.pose,
    }


@dataclass(frozen=True)
class DesignResult:
    """The chosen design and how it was found.

    Attributes:
        status: "optimal", or why not (the optimiser's message, or the constraint not met).
        variables: the chosen variables {name: value} (the template's units).
        objective: the objective's worst case recomputed at ``variables`` (its unit).
        objective_index, sense: the index and "max" or "min".
        evaluation: the chosen candidate over the workspace.
        initial_variables, initial: the first start and its evaluation.
        evaluations: distinct candidates rendered and evaluated.
        history: the worst case after every iteration of the chosen start.
        starts: how many starts were run.

    """

    status: str
    variables: dict[str, float]
    objective: float
    objective_index: str
    sense: str
    evaluation: Evaluation
    initial_variables: dict[str, float]
    initial: Evaluation
    evaluations: int
    history: list[float] = field(default_factory=list)
    starts: int = 1

    @property
    def optimal(self) -> bool:
        return self.status == "optimal"

    def as_dict(self) -> dict[str, Any]:
        """The JSON of ``parastiff design --json``."""
        return {
            "status": self.status,
            "variables": self.variables,
            "objective": {
                "index": self.objective_index,
                "sense": self.sense,
                "value": _number(self.objective),
                "pose": self.evaluation.worst_pose,
            },
            "constraints": [bound_dict(b) for b in self.evaluation.bounds],
            "evaluations": self.evaluations,
            "starts": self.starts,
            "initial": {"variables": self.initial_variables, "objective": _number(self.initial.objective)},
            "history": [_number(v) for v in self.history],
        }
