"""The range of each free pose coordinate with the others held: the sliders' bounds.

Along coordinate c through a pose p, the poses p + t e_c are analysed in one batch
(:func:`parastiff.batch.analyze_many`, closed-form closure) over a search span
(:data:`SEARCH_SPAN`) sampled :data:`SAMPLES` times; the reachable range is the
run of regular samples (status ok) holding p, and each of its two ends is then
refined by a second batch of :data:`REFINE` samples between the last regular
sample and the first one past it. The ends are regular poses, within
span / (SAMPLES - 1) / (REFINE - 1) of the true limit (0.19 mm, 0.5 mrad for the
paper model). When p itself is not regular the range is [p_c, p_c].
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from ..batch import analyze_many
from ..batch.geometry import BatchGeometry
from ..batch.kernels.rotations import rpy_matrices
from ..batch.kernels.status import OK
from ..conventions import POSE_COORDINATES, POSE_UNITS

SAMPLES = 161
"""Samples of the first search along one coordinate."""
REFINE = 25
"""Samples between the last regular and the first irregular sample at each end."""
ANGLE_SPAN = 0.5 * np.pi
"""Half-width of the search in roll, pitch and yaw [rad] (beyond, the roll-pitch-yaw chart itself degenerates)."""


def search_span(geometry: BatchGeometry, coordinate: str) -> float:
    """Half-width of the search [m or rad]: the longest limb length allowed for positions, :data:`ANGLE_SPAN` for angles.

    A general leg's length has no limit of its own (its joints' limits bind instead): for it
    twice its length at home stands in.
    """
    if POSE_UNITS[coordinate] == "rad":
        return float(ANGLE_SPAN)
    limits = np.asarray(geometry.max_length, dtype=float)
    if np.isfinite(limits).all():
        return float(np.max(limits))
    home = np.asarray(geometry.home_pose, dtype=float)
    legs = home[:3] + geometry.platform_points @ rpy_matrices(home[None, 3:])[0].T - geometry.base_points
    lengths = np.sqrt((legs * legs).sum(axis=1))
    return float(np.max(np.where(np.isfinite(limits), limits, 2.0 * lengths)))


def coordinate_ranges(
    geometry: BatchGeometry, pose: Sequence[float], wrench: Sequence[float], coordinates: Sequence[str]
) -> dict[str, tuple[float, float]]:
    """Reachable [low, high] of every coordinate in ``coordinates`` through ``pose`` [m, rad] (see the module docstring)."""
    p = np.asarray(pose, dtype=float)
    spans = {c: search_span(geometry, c) for c in coordinates}
    lines = [_line(p, c, p[POSE_COORDINATES.index(c)] - spans[c], p[POSE_COORDINATES.index(c)] + spans[c], SAMPLES) for c in coordinates]
    ok = _regular(geometry, np.concatenate(lines) if lines else np.empty((0, 6)), wrench).reshape(len(coordinates), SAMPLES)
    ends: list[tuple[str, int, float, float]] = []  # (coordinate, side, last regular value, first irregular value)
    found: dict[str, list[float]] = {}
    for row, c in enumerate(coordinates):
        i = POSE_COORDINATES.index(c)
        values = lines[row][:, i]
        centre = int(np.argmin(np.abs(values - p[i])))
        if not ok[row, centre]:
            found[c] = [float(p[i]), float(p[i])]
            continue
        low, high = centre, centre
        while low > 0 and ok[row, low - 1]:
            low -= 1
        while high < SAMPLES - 1 and ok[row, high + 1]:
            high += 1
        found[c] = [float(min(values[low], p[i])), float(max(values[high], p[i]))]
        if low > 0:
            ends.append((c, 0, float(values[low]), float(values[low - 1])))
        if high < SAMPLES - 1:
            ends.append((c, 1, float(values[high]), float(values[high + 1])))
    if ends:
        refined = [_line(p, c, inside, outside, REFINE) for c, _, inside, outside in ends]
        ok_end = _regular(geometry, np.concatenate(refined), wrench).reshape(len(ends), REFINE)
        for (c, side, _, _), line, flags in zip(ends, refined, ok_end, strict=True):
            last = int(np.argmin(flags)) - 1 if not flags.all() else REFINE - 1  # the first sample is regular
            value = float(line[max(last, 0), POSE_COORDINATES.index(c)])
            found[c][side] = min(value, found[c][1]) if side == 0 else max(value, found[c][0])
    return {c: (found[c][0], found[c][1]) for c in coordinates}


def _line(pose: NDArray[np.float64], coordinate: str, start: float, stop: float, samples: int) -> NDArray[np.float64]:
    out = np.tile(pose, (samples, 1))
    out[:, POSE_COORDINATES.index(coordinate)] = np.linspace(start, stop, samples)
    return out


def _regular(geometry: BatchGeometry, poses: NDArray[np.float64], wrench: Sequence[float]) -> NDArray[np.bool_]:
    if len(poses) == 0:
        return np.zeros(0, dtype=bool)
    return np.asarray(analyze_many(geometry, poses, np.asarray(wrench, dtype=float)).status == OK)
