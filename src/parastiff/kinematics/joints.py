"""Joint axes read off a Pinocchio model, and their grouping into U, S and P joints."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from ..conventions import PRISMATIC_KINDS, REVOLUTE_KINDS
from ..errors import ModelTopologyError
from ..spatial import norm


@dataclass(frozen=True)
class JointAxis:
    """One 1-DOF joint of a limb at the model's zero configuration (base frame).

    Attributes:
        joint_id: Pinocchio joint index.
        name: joint name.
        kind: "R" (revolute) or "P" (prismatic).
        direction: unit axis direction.
        point: a point of the axis line [m] (the joint origin).

    """

    joint_id: int
    name: str
    kind: str
    direction: NDArray[np.float64]
    point: NDArray[np.float64]


@dataclass(frozen=True)
class JointGroup:
    """Consecutive joints acting as one: "U" (2 R), "S" (3 R), "R" (1 R), "P", or "nR" (other R runs).

    Attributes:
        kind: the group's letter(s).
        joints: its joints, base to tip.
        centre: the point its axes meet at [m] (U and S), else None.
        miss: for a run of 2 or 3 revolute joints, how far the axes miss each other [m]:
            twice the largest distance from their least-squares point to an axis (for
            two axes, the length of their common perpendicular).
        tolerance: the distance [m] within which the axes counted as meeting.

    """

    kind: str
    joints: tuple[JointAxis, ...]
    centre: NDArray[np.float64] | None
    miss: float = 0.0
    tolerance: float = 0.0

    @property
    def joint_ids(self) -> tuple[int, ...]:
        """Pinocchio joint indices of the group."""
        return tuple(j.joint_id for j in self.joints)


def revolute_limits_bind(lower: float, upper: float) -> bool:
    """Whether a revolute joint's limits [rad] restrict it: one of them inside (-pi, pi), and less than a whole turn apart."""
    return (lower > -np.pi or upper < np.pi) and upper - lower < 2.0 * np.pi


def joint_kind(model: pin.Model, joint_id: int) -> str | None:
    """Return "R", "P" or None for a joint that is neither a 1-DOF revolute nor prismatic joint."""
    short = model.joints[joint_id].shortname()
    if short in REVOLUTE_KINDS:
        return "R"
    if short in PRISMATIC_KINDS:
        return "P"
    return None


def joint_axis(model: pin.Model, data: pin.Data, joint_id: int) -> JointAxis:
    """The axis of a 1-DOF joint at the configuration held in ``data`` (after forward kinematics)."""
    motion = model.joints[joint_id]
    short = motion.shortname()
    kind = "R" if short in REVOLUTE_KINDS else "P" if short in PRISMATIC_KINDS else None
    assert kind is not None
    placement = data.oMi[joint_id]
    # The joint's motion subspace in its own frame, from a unit velocity.
    local = _local_axis(motion, short)
    direction = placement.rotation @ local
    translation = placement.translation
    size = norm(direction)
    if not (math.isfinite(size) and size > 0.0 and np.isfinite(translation).all()):
        raise ModelTopologyError(
            f"joint {model.names[joint_id][:40]!r}: its axis direction {np.round(local, 6).tolist()} or origin is zero or not finite"
        )
    return JointAxis(joint_id, model.names[joint_id], kind, direction / size, translation.copy())


_UNIT_AXES = {"X": (1.0, 0.0, 0.0), "Y": (0.0, 1.0, 0.0), "Z": (0.0, 0.0, 1.0)}


def _local_axis(joint: pin.JointModel, short: str) -> NDArray[np.float64]:
    if short.endswith("Unaligned"):
        return np.asarray(joint.extract().axis, dtype=np.float64).copy()
    return np.array(_UNIT_AXES[short[-1]])


def common_point(axes: tuple[JointAxis, ...]) -> tuple[NDArray[np.float64], float]:
    """Least-squares point nearest to every axis line, and its largest distance to one [m]."""
    a = np.zeros((3, 3))
    b = np.zeros(3)
    projectors = []
    for axis in axes:
        p = np.eye(3) - np.outer(axis.direction, axis.direction)
        projectors.append(p)
        a += p
        b += p @ axis.point
    point = np.asarray(np.linalg.lstsq(a, b, rcond=None)[0], dtype=np.float64)
    distance = max(norm(p @ (point - axis.point)) for p, axis in zip(projectors, axes, strict=True))
    return point, distance


def group_point(group: JointGroup) -> NDArray[np.float64]:
    """The point [m] that stands for a joint group.

    The centre of a U or S, else the least-squares point of a run of revolute axes that miss
    each other (of one axis: its origin), or a slide's origin.
    """
    if group.centre is not None:
        return group.centre
    if len(group.joints) == 1:
        return group.joints[0].point
    return common_point(group.joints)[0]


def group_joints(axes: list[JointAxis], tolerance: float) -> list[JointGroup]:
    """Group a base-to-tip list of joint axes: runs of revolute joints become U or S.

    Two or three consecutive revolute joints with independent axes form a U or an S
    when their axes miss each other by at most ``tolerance`` [m] (twice the largest
    distance from their least-squares point to an axis); the joint centre is then
    that least-squares point.
    """
    groups: list[JointGroup] = []
    run: list[JointAxis] = []

    def close_run() -> None:
        if not run:
            return
        groups.extend(_revolute_groups(tuple(run), tolerance))
        run.clear()

    for axis in axes:
        if axis.kind == "R":
            run.append(axis)
        else:
            close_run()
            groups.append(JointGroup("P", (axis,), None))
    close_run()
    return groups


def _revolute_groups(run: tuple[JointAxis, ...], tolerance: float) -> list[JointGroup]:
    """A run of revolute joints as joint groups.

    A run of two or three is one U or S when its axes meet, else one "2R" or "3R" group (an
    offset Cardan, a ball of offset axes); a longer run is cut, from the base, into S and U
    joints where consecutive axes meet and lone R joints elsewhere (a crank, then a ball and
    a ball: R, S, S).
    """
    if len(run) == 1:
        return [JointGroup("R", run, None)]
    if len(run) in (2, 3):
        return [_meeting_group(run, tolerance) or _offset_group(run, tolerance)]
    groups: list[JointGroup] = []
    start = 0
    while start < len(run):
        for size in (3, 2):
            group = _meeting_group(run[start : start + size], tolerance) if start + size <= len(run) else None
            if group is not None:
                break
        else:
            group = JointGroup("R", run[start : start + 1], None)
        groups.append(group)
        start += len(group.joints)
    return groups


def _meeting_group(run: tuple[JointAxis, ...], tolerance: float) -> JointGroup | None:
    """A U (two joints) or S (three) when the axes of ``run`` are independent and meet within ``tolerance`` [m], else None."""
    centre, distance = common_point(run)
    distance *= 2.0
    directions = np.array([a.direction for a in run])
    if distance <= tolerance and np.linalg.matrix_rank(directions, tol=1e-6) == len(run):
        return JointGroup("U" if len(run) == 2 else "S", run, centre, distance, tolerance)
    return None


def _offset_group(run: tuple[JointAxis, ...], tolerance: float) -> JointGroup:
    """A run of two or three revolutes whose axes miss each other: "2R" or "3R", with the miss (inf for dependent axes)."""
    _, distance = common_point(run)
    directions = np.array([a.direction for a in run])
    independent = np.linalg.matrix_rank(directions, tol=1e-6) == len(run)
    return JointGroup(f"{len(run)}R", run, None, 2.0 * distance if independent else float("inf"), tolerance)
