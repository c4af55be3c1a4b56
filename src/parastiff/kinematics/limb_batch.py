"""Limbs of equal structure stacked, so that their kinematics run as one batch of array operations."""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from ..conventions import TWO_FORCE_TYPES
from ..readonly import freeze, read_only
from ..spatial import cross
from ..stiffness.two_force import TwoForceLimbs
from .limb import Limb


@dataclass(frozen=True)
class LimbBatch:
    """Limbs with the same joint structure (same joint-group kinds, actuated joint, closure).

    Attributes:
        indices: positions of the limbs in the mechanism's limb order.
        velocity_columns: g x n_joints indices of the limbs' joints in Pinocchio's v.
        actuated_column: index of the actuated joint among a limb's joints, or None.
        closed: whether the limbs end in a spherical loop closure (else their platform
            S joint is in the tree: they carry the platform or are welded to it).
        limbs: the limbs themselves, and their names, types, actuation flags and
            base joint centres (g x 3 [m]), gathered once.
        two_force: whether the limbs are two-force members (US, UPS, SS, SPS: ideal
            U or S joints at both ends), whose wrench system is the line wrench
            through their joint centres.
        flexure: whether their joints have rotational stiffness (flexures): they
            carry moments, and their wrench systems and compliances come from
            :mod:`parastiff.kinematics.flexure_limbs`.

    """

    indices: tuple[int, ...]
    velocity_columns: NDArray[np.intp]
    actuated_column: int | None
    closed: bool
    limbs: tuple[Limb, ...]
    names: tuple[str, ...]
    types: tuple[str, ...]
    actuated: tuple[bool, ...]
    base_points: NDArray[np.float64]
    two_force: bool
    flexure: bool = False

    @property
    def general(self) -> bool:
        """Whether the limbs are general serial legs (:attr:`~parastiff.kinematics.limb.Limb.general`)."""
        return self.limbs[0].general


FLOAT_SPHERES = 3
"""Most S joints whose gimbal measures are computed on Python floats (about as fast as numpy at six)."""


@dataclass(frozen=True)
class RevoluteSpheres:
    """Every S joint made of three revolute joints, for the gimbal-lock check at each pose.

    The unit axes w1, w2, w3 of three revolute joints in series lose rank when
    det(w1, w2, w3) = 0. Written with the axes a1, a2, a3 at the zero configuration
    (product of exponentials), det(w1, w2, w3) = det(a1, a2, exp(a2 t2) a3): the
    rotations before the joint and the first joint's own leave it alone, so it
    depends on the middle angle t2 only,

        det = a1.(a2 x a3) cos t2 + a1.(a2 x (a2 x a3)) sin t2.

    Attributes:
        middle_q: k indices of the middle joints' coordinates in q.
        cos_factor, sin_factor: the two constants of each S joint (k).
        limb_names: the limb of each.
        joint_names: the three joint names of each, comma-separated.

    """

    middle_q: NDArray[np.intp]
    cos_factor: NDArray[np.float64]
    sin_factor: NDArray[np.float64]
    limb_names: tuple[str, ...]
    joint_names: tuple[str, ...]

    def measures(self, q: NDArray[np.float64]) -> NDArray[np.float64]:
        """|det(w1, w2, w3)| of every S joint at the joint coordinates ``q``: |r cos(t2 - phi)| with r, phi the polar form of (cos, sin factors)."""
        return np.abs(self._amplitude * np.cos(q[self.middle_q] - self._phase))

    def least_measure(self, q: NDArray[np.float64]) -> float:
        """The least of :meth:`measures`; on Python floats for up to :data:`FLOAT_SPHERES` S joints (cheaper than numpy's calls)."""
        if len(self._terms) > FLOAT_SPHERES:
            return min(self.measures(q).tolist())  # a list's min costs less than a numpy reduction
        least = math.inf
        for i, r, phi in self._terms:
            least = min(least, abs(r * math.cos(q[i] - phi)))
        return least

    @cached_property
    def _terms(self) -> list[tuple[int, float, float]]:
        """(index in q, r, phi) of every S joint, as Python numbers."""
        return list(zip(self.middle_q.tolist(), self._amplitude.tolist(), self._phase.tolist(), strict=True))

    @cached_property
    def _amplitude(self) -> NDArray[np.float64]:
        return np.hypot(self.cos_factor, self.sin_factor)

    @cached_property
    def _phase(self) -> NDArray[np.float64]:
        return np.arctan2(self.sin_factor, self.cos_factor)


def two_force_limbs(
    limbs: tuple[Limb, ...], batches: tuple[LimbBatch, ...], columns: tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]
) -> TwoForceLimbs | None:
    """Gather the two-force limbs of ``batches`` (None when there is none); ``columns`` of every limb (:func:`.record.limb_columns`)."""
    indices = sorted(i for batch in batches if batch.two_force for i in batch.indices)
    if not indices:
        return None
    members = [limbs[i] for i in indices]
    return TwoForceLimbs(
        indices=tuple(indices),
        names=tuple(limb.name for limb in members),
        types=tuple(limb.type for limb in members),
        actuated=tuple(limb.actuated for limb in members),
        base_points=read_only(columns[0][indices]),
        factors=read_only(columns[2][indices]),
        legs=tuple(limb.leg for limb in members),
    )


def revolute_spheres(model: pin.Model, limbs: tuple[Limb, ...]) -> RevoluteSpheres | None:
    """Every S joint of ``limbs`` that is made of three revolute joints (None when there is none)."""
    middle, cos_factor, sin_factor, owners, names = [], [], [], [], []
    for limb in limbs:
        for group in limb.groups:
            if group.kind == "S":
                a1, a2, a3 = (joint.direction for joint in group.joints)
                normal = cross(a2, a3)
                middle.append(model.joints[group.joint_ids[1]].idx_q)
                cos_factor.append(float(a1 @ normal))
                sin_factor.append(float(a1 @ cross(a2, normal)))
                owners.append(limb.name)
                names.append(", ".join(j.name for j in group.joints))
    if not middle:
        return None
    return RevoluteSpheres(
        freeze(np.array(middle, dtype=np.intp)), read_only(cos_factor), read_only(sin_factor), tuple(owners), tuple(names)
    )


def batch_limbs(model: pin.Model, limbs: tuple[Limb, ...]) -> tuple[LimbBatch, ...]:
    """Group ``limbs`` into batches of identical structure, in order of first appearance."""
    keys: dict[tuple, list[int]] = {}
    for i, limb in enumerate(limbs):
        actuated = None if limb.actuated_joint_id is None else limb.joint_ids.index(limb.actuated_joint_id)
        structure = tuple((g.kind, len(g.joints)) for g in limb.groups)
        keys.setdefault((structure, actuated, limb.spherical_closure, limb.flexure), []).append(i)
    batches = []
    for (_, actuated, closed, flexure), indices in keys.items():
        columns = np.array([[model.joints[j].idx_v for j in limbs[i].joint_ids] for i in indices], dtype=np.intp)
        members = tuple(limbs[i] for i in indices)
        batches.append(
            LimbBatch(
                indices=tuple(indices),
                velocity_columns=columns,
                actuated_column=actuated,
                closed=closed,
                limbs=members,
                names=tuple(limb.name for limb in members),
                types=tuple(limb.type for limb in members),
                actuated=tuple(limb.actuated for limb in members),
                base_points=np.array([limb.base_point for limb in members]),
                two_force=members[0].type in TWO_FORCE_TYPES and not flexure,
                flexure=flexure,
            )
        )
    return tuple(batches)
