"""Limbs of equal structure stacked, so that their kinematics run as one batch of array operations."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from .limb import Limb


@dataclass(frozen=True)
class LimbBatch:
    """Limbs with the same joint structure (same joint-group kinds, actuated joint, closure).

    Attributes:
        indices: positions of the limbs in the mechanism's limb order.
        velocity_columns: g x n_joints indices of the limbs' joints in Pinocchio's v.
        actuated_column: index of the actuated joint among a limb's joints, or None.
        closed: whether the limbs end in a spherical loop closure (else they carry
            the platform).
        revolute_groups: (offset, size) of each U or S joint among a limb's joints.
        limbs: the limbs themselves, and their names, types, actuation flags and
            base joint centres (g x 3 [m]), gathered once.

    """

    indices: tuple[int, ...]
    velocity_columns: NDArray[np.intp]
    actuated_column: int | None
    closed: bool
    revolute_groups: tuple[tuple[int, int], ...]
    limbs: tuple[Limb, ...]
    names: tuple[str, ...]
    types: tuple[str, ...]
    actuated: tuple[bool, ...]
    base_points: NDArray[np.float64]


def batch_limbs(model: pin.Model, limbs: tuple[Limb, ...]) -> tuple[LimbBatch, ...]:
    """Group ``limbs`` into batches of identical structure, in order of first appearance."""
    keys: dict[tuple, list[int]] = {}
    for i, limb in enumerate(limbs):
        actuated = None if limb.actuated_joint_id is None else limb.joint_ids.index(limb.actuated_joint_id)
        structure = tuple((g.kind, len(g.joints)) for g in limb.groups)
        keys.setdefault((structure, actuated, limb.closure_index is not None), []).append(i)
    batches = []
    for (structure, actuated, closed), indices in keys.items():
        groups, offset = [], 0
        for kind, size in structure:
            if kind in ("U", "S"):
                groups.append((offset, size))
            offset += size
        columns = np.array([[model.joints[j].idx_v for j in limbs[i].joint_ids] for i in indices], dtype=np.intp)
        members = tuple(limbs[i] for i in indices)
        batches.append(
            LimbBatch(
                indices=tuple(indices),
                velocity_columns=columns,
                actuated_column=actuated,
                closed=closed,
                revolute_groups=tuple(groups),
                limbs=members,
                names=tuple(limb.name for limb in members),
                types=tuple(limb.type for limb in members),
                actuated=tuple(limb.actuated for limb in members),
                base_points=np.array([limb.base_point for limb in members]),
            )
        )
    return tuple(batches)
