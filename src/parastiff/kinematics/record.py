"""The one plain-array record of a mechanism, built here once and read by every fast path.

:class:`~parastiff.batch.BatchGeometry` holds what the batched paths need of a
mechanism (joint centres, the legs' elastic factors and flexure data, strokes, the
home pose, the mobility and the coordinates solved by default), as plain arrays that
pickle cheaply and need no Pinocchio. The kinematics builds it from a loaded
:class:`~.mechanism.Mechanism` (``Mechanism.batch_geometry``), from the same limb
columns (:func:`limb_columns`) that the single-pose path's two-force limbs and
closed form read, so each array is made once.
"""

from __future__ import annotations

from dataclasses import replace
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from ..batch.crank_legs import CrankLegs
from ..batch.flexure import flexure_legs
from ..batch.geometry import BatchGeometry, best_conditioned_coordinates
from ..batch.joint_ranges import JointRanges
from ..batch.offset_cardans import OffsetCardans
from ..errors import InvalidInputError
from ..readonly import freeze, read_only
from ..spatial import cross
from ..stiffness.legs import series_compliance, stiffness_factors
from .joints import revolute_limits_bind

if TYPE_CHECKING:
    from .limb import Limb
    from .mechanism import Mechanism

Array = NDArray[np.float64]


def limb_columns(limbs: tuple[Limb, ...]) -> tuple[Array, Array, Array]:
    """A_i (base frame) [m], b_i (platform frame) [m] and the factors (n_i, a_i, b_i) of k_i = n_i / (a_i + b_i L_i), n x 3 each, read-only."""
    n = len(limbs)
    return (
        read_only([limb.base_point for limb in limbs], (n, 3)),
        read_only([limb.platform_point_local for limb in limbs], (n, 3)),
        read_only([stiffness_factors(limb.leg) for limb in limbs], (n, 3)),
    )


def mechanism_record(mech: Mechanism) -> BatchGeometry:
    """The plain-array record of ``mech`` (SI).

    Raises:
        InvalidInputError: a general leg (:attr:`~.limb.Limb.general`), or a limb with flexure joints that the batched path does not
            take (:mod:`parastiff.batch.flexure`: a U joint, a segment without I or J, a rigid screw).

    """
    offset, cranks = offset_cardans(mech), crank_legs(mech)
    n = len(mech.limbs)
    if (offset is not None or cranks is not None) and any(limb.flexure for limb in mech.limbs):
        raise InvalidInputError(
            f"{mech.name}: the batched analyses do not take general legs (offset Cardans, cranks) and legs with flexure joints in one mechanism"
        )
    legs = tuple(limb.leg for limb in mech.limbs)
    flexure = flexure_legs(legs, [limb.type for limb in mech.limbs], [limb.home_length for limb in mech.limbs], mech.limb_names)
    lo, hi = np.empty(n), np.empty(n)
    fixed = np.zeros(n, dtype=bool)
    for i, limb in enumerate(mech.limbs):
        stroke = mech.stroke(limb.name)
        if limb.general:  # an offset Cardan's slide is checked on its coordinate (OffsetCardans), not on |A B|
            lo[i], hi[i] = 0.0, np.inf
        elif stroke is None:
            lo[i] = hi[i] = limb.home_length
            fixed[i] = True
        else:
            lo[i], hi[i] = stroke
    base_points, platform_points, factors = mech.limb_columns
    geometry = BatchGeometry(
        name=mech.name,
        base_points=base_points,
        platform_points=platform_points,
        factors=factors,
        min_length=read_only(lo),
        max_length=read_only(hi),
        fixed_length=freeze(fixed),
        characteristic_length=float(mech.characteristic_length),
        home_pose=read_only(mech.home_pose.as_vector()),
        mobility=int(mech.mobility),
        segment_floor=read_only(mech.segment_floor),
        limb_names=mech.limb_names,
        flexure=flexure,
        joint_ranges=mech.joint_ranges,
        offset=offset,
        cranks=cranks,
    )
    return replace(geometry, solved_by_default=best_conditioned_coordinates(geometry))


ORTHOGONAL = 1e-9
"""|cos| of the angles between a base joint's two axes and the leg at home below which they count as orthogonal."""


def joint_ranges(mech: Mechanism) -> JointRanges | None:
    """The angular ranges of ``mech``'s joints (:mod:`parastiff.batch.joint_ranges`), or None when none binds.

    The base joint's two turning revolutes are the closed form's (a U joint's two axes, or
    two of an S joint's three); a URDF limit of pi or more in magnitude does not bind.
    """
    model, start = mech.model, mech.closed_form
    rotation, position = mech.home_pose.rotation, np.asarray(mech.home_pose.position, dtype=np.float64)
    base_points, local_points, _ = mech.limb_columns
    legs = local_points @ rotation.T + position - base_points
    home = legs / np.linalg.norm(legs, axis=1)[:, None]
    n = len(mech.limbs)
    axes = np.zeros((n, 3, 3))
    low, high = np.full((n, 2), -np.inf), np.full((n, 2), np.inf)
    names = []
    by_q = _joint_names(model)
    for i in range(n):
        a1, a2, e = start.solver.axis1[i], start.solver.axis2[i], home[i]
        sign = 1.0 if float(cross(a2, e) @ a1) >= 0.0 else -1.0
        axes[i] = (a1, a2, sign * e)
        pair = (int(start.q_index1[i]), int(start.q_index2[i]))
        names.append(tuple(by_q.get(q, f"q[{q}]") for q in pair))
        if mech.limbs[i].general:
            continue  # a general leg's joints are checked on q (Mechanism.general_joint_limits, OffsetCardans)
        if max(abs(float(a1 @ a2)), abs(float(a1 @ e)), abs(float(a2 @ e))) > ORTHOGONAL:
            continue  # not a Cardan cross across the leg: the single-pose path checks its limits from q
        for k, q in enumerate(pair):
            lower, upper = float(model.lowerPositionLimit[q]), float(model.upperPositionLimit[q])
            if revolute_limits_bind(lower, upper):  # a whole turn, or more, does not bind
                low[i, k], high[i, k] = lower, upper
    ranges = JointRanges(
        limb_names=mech.limb_names,
        home_directions=home,
        home_directions_platform=home @ rotation,
        base_cone=np.array([np.inf if limb.general else _binding(limb.base_cone) for limb in mech.limbs]),
        platform_cone=np.array([np.inf if limb.general else _binding(limb.platform_cone) for limb in mech.limbs]),
        axes=axes,
        angle_low=low,
        angle_high=high,
        angle_names=tuple(names),  # type: ignore[arg-type]
    )
    return ranges if ranges.limited else None


def _binding(cone: float | None) -> float:
    """A cone [rad] as the ranges hold it: inf when there is none or it is the whole sphere (pi, 180 deg)."""
    return np.inf if cone is None or cone >= np.pi else float(cone)


def _joint_names(model: Any) -> dict[int, str]:
    """The name of the joint whose coordinate is q[i], by i (the first such joint)."""
    names: dict[int, str] = {}
    for joint_id in range(1, model.njoints):
        names.setdefault(int(model.joints[joint_id].idx_q), str(model.names[joint_id]))
    return names


AXIS_ACROSS_SLIDE = 1e-9
"""|a2 . u| below which an offset Cardan's second axis counts as perpendicular to its slide (the batch's closed form needs it)."""


def offset_cardans(
    mech: Mechanism, analysis: str = "the batched analyses", instead: str = "analyse it pose by pose (mech.at(pose).analyze(wrench))"
) -> OffsetCardans | None:
    """The constants of ``mech``'s offset-Cardan legs (2R-P-S, the slide across the second axis), None without general legs.

    Raises:
        InvalidInputError: a general leg of another structure (``analysis`` takes ideal legs,
            offset Cardans and cranks; ``instead`` says what to do with the others).

    """
    rows, table, names = [], [], []
    home_rotation, home_position = mech.home_pose.rotation, np.asarray(mech.home_pose.position, dtype=np.float64)
    model = mech.model
    for i, limb in enumerate(mech.limbs):
        if not limb.general or (limb.type == "R-S-S" and limb.revolute_actuator):  # a crank: crank_legs
            continue
        kinds = tuple(g.kind for g in limb.groups)
        if kinds != ("2R", "P") or not limb.spherical_closure:
            raise InvalidInputError(
                f"{mech.name}: {analysis} take legs whose joint axes meet (US, UPS, SS, SPS), offset Cardans "
                f"(2R-P-S) and cranks (R-S-S); limb {limb.name} is {limb.type}: {instead}"
            )
        first, second = limb.groups[0].joints
        slide = limb.groups[1].joints[0]
        if abs(float(second.direction @ slide.direction)) > AXIS_ACROSS_SLIDE:
            raise InvalidInputError(
                f"{mech.name}: limb {limb.name} (2R-P-S): its slide {slide.name} is not perpendicular to the Cardan axis "
                f"{second.name} (cos {float(second.direction @ slide.direction):.3g}); the closed form needs it: {instead}"
            )
        limits = []
        for joint in (first, second, slide):
            iq = model.joints[joint.joint_id].idx_q
            low, high = float(model.lowerPositionLimit[iq]), float(model.upperPositionLimit[iq])
            binds = joint.kind == "P" or revolute_limits_bind(low, high)
            limits += [low, high] if binds else [-np.inf, np.inf]
        b0 = home_rotation @ limb.platform_point_local + home_position
        table.append([*first.direction, *first.point, *second.direction, *second.point, *slide.direction, *b0, *limits])
        rows.append(i)
        names.append(limb.name)
    if not rows:
        return None
    return OffsetCardans(freeze(np.array(rows, dtype=np.intp)), read_only(table), tuple(names))


def crank_legs(mech: Mechanism) -> CrankLegs | None:
    """The constants of ``mech``'s crank-driven legs (R-S-S), None without any (see :mod:`parastiff.batch.crank_legs`)."""
    rows, table, names = [], [], []
    home_rotation, home_position = mech.home_pose.rotation, np.asarray(mech.home_pose.position, dtype=np.float64)
    model = mech.model
    for i, limb in enumerate(mech.limbs):
        if limb.type != "R-S-S" or not limb.revolute_actuator:
            continue
        assert limb.actuator_stiffness is not None  # the loader requires it of a crank
        crank, ball = limb.groups[0].joints[0], limb.groups[1]
        assert ball.centre is not None
        b0 = home_rotation @ limb.platform_point_local + home_position
        rod = float(np.linalg.norm(b0 - ball.centre))
        iq = model.joints[crank.joint_id].idx_q
        low, high = float(model.lowerPositionLimit[iq]), float(model.upperPositionLimit[iq])
        if not revolute_limits_bind(low, high):
            low, high = -np.inf, np.inf
        table.append(
            [
                *crank.direction,
                *crank.point,
                *(ball.centre - crank.point),
                rod,
                low,
                high,
                1.0 / limb.actuator_stiffness,
                series_compliance(limb.leg, rod),
            ]
        )
        rows.append(i)
        names.append(limb.name)
    if not rows:
        return None
    return CrankLegs(freeze(np.array(rows, dtype=np.intp)), read_only(table), tuple(names))
