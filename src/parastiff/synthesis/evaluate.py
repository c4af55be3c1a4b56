"""One candidate over the workspace: the objective's worst case, every constraint's, and the margins an optimiser reads.

"Worst case" is the minimum over the workspace (and over an index's columns: legs, joints)
for a maximised index or a ``min`` bound, the maximum for a minimised one or a ``max``
bound. Besides the spec's [[constraint]] tables every candidate must keep

- its legs inside their strokes at every pose: min_length <= |A_i B_i| <= max_length, the
  template's own limits (no [[constraint]] needed);
- every joint inside its cone, where the template gives one (``joint_angle`` against the
  base and platform cones);
- every pose reachable and regular with every limit on (the batch's status: a U joint's
  revolute limits, a singular pose).

The first two are smooth margins (the optimiser's constraints); the last is checked as is.
Margins are scaled: an index's by its bound (or by the objective's size), a length's by the
stroke, an angle's in radians.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..batch import analyze_many
from ..batch.kernels import numba_backend
from ..batch.kernels.status import NAMES, OK
from ..workspace.map_indices import MAP_INDICES, MapLoad, stiffness_stack
from .candidates import Candidate
from .spec import Constraint, DesignSpec

Array = NDArray[np.float64]

BOUND_TOLERANCE = 1e-7
"""A bound counts as met within this fraction of its size (the optimiser's constraint tolerance)."""

FAILED_MARGIN = -1.0

EIGENVALUE_BLOCKS = {"min_translational_stiffness": slice(0, 3), "min_rotational_stiffness": slice(3, 6)}
"""The indices that are a block's eigenvalues (their columns, ascending), and the block of K."""
"""The margin of every constraint of a candidate that is not a mechanism (a scaled violation)."""


@dataclass(frozen=True)
class Bound:
    """One bound of a constraint at a candidate: its worst value over the workspace and the pose where it is."""

    index: str
    kind: str  # "min" or "max"
    bound: float
    value: float
    pose: int

    @property
    def met(self) -> bool:
        """Whether the worst value keeps the bound, within :data:`BOUND_TOLERANCE` of the bound's size."""
        slack = BOUND_TOLERANCE * max(abs(self.bound), 1e-300)
        return self.value >= self.bound - slack if self.kind == "min" else self.value <= self.bound + slack


@dataclass(frozen=True)
class Evaluation:
    """A candidate evaluated over the workspace.

    Attributes:
        candidate: what was evaluated.
        objective: the objective index's worst case (its unit), NaN for a failed candidate.
        worst_pose: the workspace pose where it is (row of the offsets), -1 when failed.
        samples: the objective's every column at every pose (N m), for the epigraph (the worst
            leg changing is then no kink; two eigenvalues crossing still is one).
        bounds: every constraint bound's worst case (the spec's, then strokes and cones).
        margins: the scaled margins the optimiser keeps >= 0 (every pose, every column).
        unreachable: why a workspace pose is unreachable or singular with every limit on, or None.
        blocks: for an objective that is a block's smallest eigenvalue, that block of K at every
            pose (N x 3 x 3 [SI]), so that the search differentiates each eigenvalue along its
            own eigenvector (:meth:`.optimize.Problem.jacobians`); else None.

    """

    candidate: Candidate
    objective: float
    worst_pose: int
    samples: Array
    bounds: tuple[Bound, ...] = ()
    margins: Array = field(default_factory=lambda: np.zeros(0))
    unreachable: str | None = None
    blocks: Array | None = None

    @property
    def failure(self) -> str | None:
        """Why the candidate is infeasible (the first reason), or None."""
        if self.candidate.failure is not None:
            return self.candidate.failure
        for b in self.bounds:
            if not b.met:
                sign = ">=" if b.kind == "min" else "<="
                return f"{b.index} {sign} {b.bound:g} is not met: {b.value:.6g} at workspace pose {b.pose}"
        return self.unreachable


@dataclass
class Memo:
    """What one evaluation computes once: every index's values, and what several indices share (K, :attr:`MapLoad.shared`)."""

    values: dict[str, Array] = field(default_factory=dict)
    shared: dict[str, object] = field(default_factory=dict)
    load: MapLoad | None = None
    """What every index of the evaluation is evaluated under (made by the first, :func:`map_load`)."""


def map_load(candidate: Candidate, spec: DesignSpec, memo: Memo | None) -> MapLoad:
    """The spec's wrench, payload, band and damping on the candidate's relaxed record, sharing ``memo``'s results; one per memo and record."""
    if memo is not None and memo.load is not None and memo.load.geometry is candidate.relaxed:
        return memo.load
    load = MapLoad(spec.wrench, None, spec.payload, candidate.relaxed, None if memo is None else memo.shared, spec.band, spec.damping)
    if memo is not None:
        memo.load = load
    return load


def index_values(candidate: Candidate, index: str, poses: Array, spec: DesignSpec, memo: Memo | None = None) -> Array:
    """An index at every pose on the candidate's relaxed record: N x m values (m = 1 for a one-column index).

    ``memo`` keeps the values of one evaluation (an index bounded twice is evaluated once).
    """
    if memo is not None and index in memo.values:
        return memo.values[index]
    assert candidate.mechanism is not None
    values, _ = MAP_INDICES[index].evaluate(candidate.mechanism, poses, map_load(candidate, spec, memo))
    values = np.asarray(values, dtype=np.float64)
    out = values[:, None] if values.ndim == 1 else values
    if memo is not None:
        memo.values[index] = out
    return out


def worst(values: Array, kind: str) -> tuple[float, int]:
    """The worst value of N x m ``values`` for a ``kind`` ("max": the smallest is worst) and its pose; NaN counts as worst.

    One pass over the values in row order: numpy's argmin and argmax return the first
    occurrence of the extreme and stop at the first NaN, so the row is the first pose that
    holds the worst value (or a NaN), as the pose-by-pose extremes would give.
    """
    flat = values.ravel()
    at = int(np.argmin(flat) if kind == "max" else np.argmax(flat))
    return float(flat[at]), at // values.shape[1]


def evaluate(candidate: Candidate, spec: DesignSpec, objective_scale: float = 1.0, memo: Memo | None = None) -> Evaluation:
    """The objective, the bounds and the margins of ``candidate`` over the spec's workspace (module docstring).

    ``memo`` receives every index's values (a caller that reads more of them reuses those).
    """
    n_poses, columns = spec.offsets.shape[0], 1
    if candidate.mechanism is None or candidate.relaxed is None:
        return Evaluation(candidate, float("nan"), -1, np.full(n_poses * columns, np.nan))
    poses = candidate.poses(spec.offsets)
    name, sense = spec.objective
    memo = Memo() if memo is None else memo
    unreachable = _unreachable(candidate, poses, spec, memo)
    values = index_values(candidate, name, poses, spec, memo)
    objective, pose = worst(values, sense)
    samples = values.ravel()
    bounds: list[Bound] = []
    margins: list[Array] = []
    for c in spec.constraints:
        _bound_margins(
            c, index_values(candidate, c.index, poses, spec, memo), objective_scale if c.index == name else None, bounds, margins
        )
    _stroke_margins(candidate, poses, spec, bounds, margins, memo)
    _cone_margins(candidate, poses, spec, bounds, margins, memo)
    blocks = None
    if name in EIGENVALUE_BLOCKS:
        k, _ = stiffness_stack(candidate.relaxed, poses, map_load(candidate, spec, memo))
        part = EIGENVALUE_BLOCKS[name]
        blocks = k[:, part, part]
    return Evaluation(
        candidate,
        objective,
        pose,
        samples,
        tuple(bounds),
        np.concatenate(margins) if margins else np.zeros(0),
        unreachable,
        blocks,
    )


@functools.cache
def margin_kernels() -> Any:
    """:mod:`parastiff.batch.kernels.compiled_margins` where numba is installed, else None (the numpy path below, its reference); looked up once."""
    if not numba_backend.available():
        return None
    from ..batch.kernels import compiled_margins

    return compiled_margins


def _bound_margins(c: Constraint, values: Array, scale: float | None, bounds: list[Bound], margins: list[Array]) -> None:
    kernels = margin_kernels() if values.size else None
    for kind, bound in (("min", c.min), ("max", c.max)):
        if bound is None:
            continue
        size = max(abs(bound), scale or 0.0, 1e-300)
        if kernels is not None:  # one pass: the numpy lines below, element by element
            values = np.ascontiguousarray(values)
            margin = np.empty(values.size)
            at = kernels.bound_margins(values, float(bound), float(size), kind == "min", FAILED_MARGIN, margin)
            bounds.append(Bound(c.index, kind, bound, float(values.ravel()[at]), at // values.shape[1]))
            margins.append(margin)
            continue
        value, pose = worst(values, "max" if kind == "min" else "min")
        bounds.append(Bound(c.index, kind, bound, value, pose))
        margin = (np.subtract(values, bound) if kind == "min" else np.subtract(bound, values)).ravel()
        margin /= size
        finite = math.isfinite(margin.sum())  # a sum is finite where every term is
        margins.append(margin if finite else np.nan_to_num(margin, nan=FAILED_MARGIN))


def _stroke_margins(candidate: Candidate, poses: Array, spec: DesignSpec, bounds: list[Bound], margins: list[Array], memo: Memo) -> None:
    mech = candidate.mechanism
    assert mech is not None
    record = mech.batch_geometry
    moving = ~np.asarray(record.fixed_length)
    if not moving.any():
        return
    lengths = index_values(candidate, "leg_length", poses, spec, memo)
    low, high = np.asarray(record.min_length), np.asarray(record.max_length)
    if not moving.all():
        lengths, low, high = lengths[:, moving], low[moving], high[moving]
    stroke = np.maximum(high - low, 1e-9)
    kernels = margin_kernels() if lengths.size else None
    for kind, limit in (("min", low), ("max", high)):
        if kernels is not None:
            lengths = np.ascontiguousarray(lengths)
            margin: Array = np.empty(lengths.shape)
            at = kernels.column_margins(lengths, np.ascontiguousarray(limit, dtype=np.float64), stroke, kind == "min", False, margin)
        else:
            margin = np.subtract(lengths, limit) if kind == "min" else np.subtract(limit, lengths)
            margin /= stroke
            at = int(np.argmin(margin))
        row, col = divmod(at, margin.shape[1])
        bounds.append(Bound("leg_length", kind, float(limit[col]), float(lengths[row, col]), int(row)))
        margins.append(margin.ravel())


def _cone_margins(candidate: Candidate, poses: Array, spec: DesignSpec, bounds: list[Bound], margins: list[Array], memo: Memo) -> None:
    mech = candidate.mechanism
    assert mech is not None
    ranges = mech.batch_geometry.joint_ranges
    if ranges is None:
        return
    cones = np.degrees(np.concatenate([np.asarray(ranges.base_cone), np.asarray(ranges.platform_cone)]))
    limited = np.isfinite(cones)
    if not limited.any():
        return
    angles = index_values(candidate, "joint_angle", poses, spec, memo)
    if not limited.all():
        angles, cones = angles[:, limited], cones[limited]
    kernels = margin_kernels() if angles.size else None
    if kernels is not None:
        angles = np.ascontiguousarray(angles)
        margin: Array = np.empty(angles.shape)
        at = kernels.column_margins(angles, np.ascontiguousarray(cones), np.full(cones.shape, kernels.DEGREE), False, True, margin)
    else:
        margin = np.subtract(cones, angles)
        np.radians(margin, out=margin)
        at = int(np.argmin(margin))
    row, col = divmod(at, margin.shape[1])
    bounds.append(Bound("joint_angle", "max", float(cones[col]), float(angles[row, col]), int(row)))
    margins.append(margin.ravel())


def _unreachable(candidate: Candidate, poses: Array, spec: DesignSpec, memo: Memo) -> str | None:
    """Why a pose is unreachable or singular with every limit on, or None.

    Where every pose is reachable, K of this batch is the relaxed record's (the limits decide
    the status, not K: tests), so the indices read it from ``memo`` instead of a second batch;
    ``f1`` reads the batch itself (:class:`~parastiff.workspace.map_indices.MapLoad`).
    """
    mech = candidate.mechanism
    assert mech is not None
    limited = analyze_many(mech.batch_geometry, poses, spec.wrench, stiffness=True)
    memo.shared.setdefault("batch", limited)
    status = np.asarray(limited.status)
    bad = np.flatnonzero(status != OK)
    if bad.size == 0:
        memo.shared.setdefault("stiffness", (np.asarray(limited.stiffness_matrix), status))
        return None
    first = int(bad[0])
    return f"workspace pose {first} is {NAMES.get(int(status[first]), 'not analysed')} with the template's limits ({bad.size} of {len(status)} poses)"
