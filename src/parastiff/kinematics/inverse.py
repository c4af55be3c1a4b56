"""The inverse closure: a platform pose in, a closed-loop :class:`Configuration` out.

Coordinates left out of a partial pose are solved first from the fixed-length
limbs (Newton on leg lengths, :func:`parastiff.batch.closure.solve_leg_lengths`);
every leg length is checked against its stroke or fixed length; the closed form
(:mod:`.closed_form`) gives q; one Pinocchio forward-kinematics and Jacobian pass
(in :class:`Configuration`) confirms the closure, and Newton on Pinocchio's
constraint residuals (:mod:`.refine`) finishes the job where the closed form does
not apply.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from ..batch.closure import solve_leg_lengths
from ..batch.joint_ranges import first_outside, within
from ..conventions import CLOSURE_TOLERANCE, LENGTH_TOLERANCE, POSE_COORDINATES
from ..errors import ClosureFailedError, InconsistentPoseError, InvalidInputError, UnreachablePoseError
from ..spatial import Pose, pose_features
from .configuration import Configuration
from .refine import newton_partial, newton_refine

if TYPE_CHECKING:
    from .mechanism import Mechanism

Array = NDArray[np.float64]

CLOSED_FORM_ACCEPTED = 0.01 * CLOSURE_TOLERANCE
"""Largest closed-form residual [m] kept without a Newton refinement."""

_ONES = np.ones(3)


def solve_at_pose(mech: Mechanism, values: Array, given: NDArray[np.bool_] | None) -> Configuration:
    """Close every loop of ``mech`` at a platform pose; see :meth:`Mechanism.at`.

    Args:
        mech: the mechanism.
        values: ``[x, y, z, roll, pitch, yaw]`` [m, rad] (finite).
        given: which of them the caller gave (None: all six); the others are solved.

    """
    full = given is None or bool(given.all())
    if not full and mech.has_general_legs:
        assert given is not None
        return _partial_pose_of_general_legs(mech, values, given)
    if not full:
        assert given is not None
        values = complete_pose(mech, values, given)
    x, y, z, roll, pitch, yaw = pose_values = values.tolist()
    pose = Pose((x, y, z), (roll, pitch, yaw))
    features = pose_features(pose_values)
    rotation, position = features[4:].reshape(3, 3), features[1:4]
    start = mech.closed_form
    targets, legs, projected = start.pose_geometry(features)
    lengths = np.sqrt((legs * legs) @ _ONES)
    check_limb_lengths(mech, lengths, full_pose_given=full)
    q = start.joint_coordinates(rotation, position, legs, lengths, projected)
    cfg = Configuration(mech, q, pose, copy=False)
    if cfg.pose_gap(targets, features) >= CLOSED_FORM_ACCEPTED:
        if mech.has_general_legs:
            cfg = Configuration(mech, close_general_legs(mech, q, rotation, position), pose)
        else:
            cfg = Configuration(mech, newton_refine(mech, q, rotation, position), pose)
    check_joint_ranges(mech, cfg.q, rotation, legs, lengths)
    if mech.has_general_legs:
        check_general_joint_limits(mech, cfg.q)
    return cfg


def _partial_pose_of_general_legs(mech: Mechanism, values: Array, given: NDArray[np.bool_]) -> Configuration:
    """A partial pose of a mechanism with general legs: Newton on the joints and the pose coordinates not given, from home."""
    if mech.free_flyer_id is None:
        raise InvalidInputError(
            f"{mech.name}: a partial pose of a platform carried by a limb with general legs is not solved; give all six coordinates"
        )
    q, pose = newton_partial(mech, pin.neutral(mech.model), values, given)
    cfg = Configuration(mech, q, Pose(tuple(pose[:3].tolist()), tuple(pose[3:].tolist())))
    check_general_joint_limits(mech, cfg.q)
    return cfg


CONTINUATION_STEPS = (4, 16)
"""Pose steps from home tried in turn when Newton's method does not close general legs from the closed-form start."""


def close_general_legs(mech: Mechanism, q: Array, rotation: Array, position: Array) -> Array:
    """Newton on the closures from ``q``; failing that, along a path of poses from home (each step starting where the last closed).

    The path runs straight in position and along the geodesic in rotation (R_home exp(s log(R_home^T R)), s from 0 to 1).

    Raises:
        UnreachablePoseError: no path closes the loops (InconsistentPoseError for a mechanism of fewer than six DOF).

    """
    try:
        return newton_refine(mech, q, rotation, position)
    except ClosureFailedError as first:
        failure = first
    home = mech.home_pose
    home_rotation, home_position = home.rotation, np.asarray(home.position, dtype=np.float64)
    turn = pin.log3(home_rotation.T @ rotation)
    floating = mech.closed_form.floating
    for steps in CONTINUATION_STEPS:
        current = pin.neutral(mech.model)
        try:
            for s in np.linspace(0.0, 1.0, steps + 1)[1:]:
                step_rotation, step_position = home_rotation @ pin.exp3(s * turn), home_position + s * (position - home_position)
                if floating is not None:
                    current[floating.q_start : floating.q_start + 7] = floating.coordinates(step_rotation, step_position)
                current = newton_refine(mech, current, step_rotation, step_position)
        except ClosureFailedError as exc:
            failure = exc
            continue
        return current
    if mech.mobility < 6:
        raise InconsistentPoseError(
            f"{mech.name} has {mech.mobility} DOF and this pose violates its legs' constraints (closure residual {failure.residual:.3g} m); "
            "give only the coordinates the mechanism can move in and let the rest be solved"
        )
    raise UnreachablePoseError(
        f"{mech.name}: no configuration of its legs reaches this pose: the closures stay {failure.residual:.3g} m open "
        "after Newton's method from the closed form's start and along a path from home"
    ) from failure


def check_general_joint_limits(mech: Mechanism, q: Array) -> None:
    """Raise when a joint of a general leg is outside its URDF limits at ``q`` (a slide outside its stroke, a revolute outside its range).

    Raises:
        UnreachablePoseError: naming the limb, the joint and its coordinate.

    """
    limits = mech.general_joint_limits
    if not limits:
        return
    index, low, high = (np.array([r[k] for r in limits]) for k in (2, 4, 5))
    values = np.asarray(q)[index.astype(np.intp)]
    outside = (values < low - LENGTH_TOLERANCE) | (values > high + LENGTH_TOLERANCE)
    if not outside.any():
        return
    k = int(np.flatnonzero(outside)[0])
    limb_name, joint_name, _, kind, lower, upper = limits[k]
    value = float(values[k])
    if kind == "P":
        raise UnreachablePoseError(
            f"{mech.name}: limb {limb_name}'s prismatic joint {joint_name} would be at {value:.6g} m, outside its stroke [{lower:.6g}, {upper:.6g}] m",
            limb=limb_name,
        )
    raise UnreachablePoseError(
        f"{mech.name}: limb {limb_name}'s joint {joint_name} would be at {math.degrees(value):.4g} deg, "
        f"outside its range [{math.degrees(lower):.4g}, {math.degrees(upper):.4g}] deg",
        limb=limb_name,
    )


def check_joint_ranges(mech: Mechanism, q: Array, rotation: Array, legs: Array, lengths: Array) -> None:
    """Raise when a joint leaves its angular range: a cone or a base joint's limits (as the batch), then any limited revolute of a U or S.

    ``legs`` are the vectors A_i -> B_i (n x 3, base frame) [m] and ``lengths`` their norms,
    ``rotation`` the platform's R. A quick test of every joint first (a few small products);
    the angles are computed only for a pose it flags.

    Raises:
        UnreachablePoseError: naming the limb, the joint and its angle.

    """
    ranges, quick = mech.joint_ranges, mech.joint_range_check
    if ranges is not None and (quick is None or quick.outside_one(rotation, legs, lengths)):
        why = first_outside(ranges, rotation, legs / lengths[:, None])
        if why is not None:
            raise UnreachablePoseError(f"{mech.name}: {why}")
    revolutes = mech.limited_revolutes
    if not revolutes:
        return
    index, low, high = (np.array([r[k] for r in revolutes]) for k in (2, 3, 4))
    inside = within(np.asarray(q)[index.astype(np.intp)], low, high)
    if inside.all():
        return
    limb_name, joint_name, at, lower, upper = revolutes[int(np.flatnonzero(~inside)[0])]
    angle = float(q[at])
    raise UnreachablePoseError(
        f"{mech.name}: limb {limb_name}'s joint {joint_name} would be at {math.degrees(angle):.4g} deg, "
        f"outside its range [{math.degrees(lower):.4g}, {math.degrees(upper):.4g}] deg"
    )


def check_limb_lengths(mech: Mechanism, lengths: Array, full_pose_given: bool) -> None:
    """Raise when a leg length |A_i B_i| [m] leaves its stroke or its fixed length, or leaves a variable segment no length.

    Raises:
        InconsistentPoseError: a full pose given to a mechanism with fewer than six
            DOF violates a fixed-length limb.
        UnreachablePoseError: otherwise, naming the limb, the length and its limits.

    """
    low, high = mech.length_limits
    middle, half_width = mech.length_band
    if (np.abs(lengths - middle) - half_width).max() <= 0.0:  # every |L_i - middle_i| <= half_width_i, exactly
        if mech.segment_floor_clear:
            return
        short = lengths <= mech.segment_floor
        if short.any():
            i = int(np.flatnonzero(short)[0])
            limb, length = mech.limbs[i], float(lengths[i])
            variable = limb.leg.variable_segment
            left = f"its segment {variable.name!r} no length" if variable is not None else "no room for them"
            raise UnreachablePoseError(
                f"limb {limb.name} would need length {length:.6g} m at this pose, which leaves {left} "
                f"(its fixed segments are {limb.leg.fixed_length:.6g} m long)",
                limb=limb.name,
                length=length,
            )
        return
    i = int(np.flatnonzero((lengths < low - LENGTH_TOLERANCE) | (lengths > high + LENGTH_TOLERANCE))[0])
    limb, length = mech.limbs[i], float(lengths[i])
    if mech.strokes[i] is None:
        if full_pose_given and mech.mobility < 6:
            raise InconsistentPoseError(
                f"limb {limb.name} ({limb.type}) would need length {length:.6g} m at this pose, "
                f"but its length is fixed at {limb.home_length:.6g} m; "
                "give only the coordinates the mechanism can move in and let the rest be solved",
                limb=limb.name,
                length=length,
                fixed_length=limb.home_length,
            )
        raise UnreachablePoseError(
            f"limb {limb.name} ({limb.type}) would need length {length:.6g} m at this pose, "
            f"but its length is fixed at {limb.home_length:.6g} m",
            limb=limb.name,
            length=length,
            stroke=(limb.home_length, limb.home_length),
        )
    low_i, high_i = float(low[i]), float(high[i])
    raise UnreachablePoseError(
        f"limb {limb.name} ({limb.type}) would need length {length:.6g} m, outside its stroke [{low_i:.6g}, {high_i:.6g}] m",
        limb=limb.name,
        length=length,
        stroke=(low_i, high_i),
    )


def complete_pose(mech: Mechanism, values: Array, given: NDArray[np.bool_]) -> Array:
    """Solve the pose coordinates not given so that every US limb keeps its length [m, rad].

    Raises:
        InvalidInputError: fewer coordinates given than the mechanism has DOF.

    """
    fixed = np.array([i for i, limb in enumerate(mech.limbs) if not limb.actuated], dtype=np.intp)
    free = np.flatnonzero(~given)
    if len(free) > len(fixed):
        raise InvalidInputError(
            f"{mech.name} has {mech.mobility} DOF: give at least {6 - len(fixed)} of the pose coordinates "
            f"{', '.join(POSE_COORDINATES)} ({int(given.sum())} given)"
        )
    start = mech.closed_form
    solved, _ = solve_leg_lengths(start.base_points[fixed], start.local_points[fixed], start.home_lengths[fixed], values[None], free)
    if not np.all(np.isfinite(solved)):
        names = ", ".join(POSE_COORDINATES[i] for i in free)
        raise UnreachablePoseError(f"{mech.name}: no {names} keeps the fixed-length limbs at their lengths with the coordinates given")
    return solved[0]
