"""The closed-form inverse closure: platform pose in, every tree joint coordinate out (plain arrays).

For a limb whose base joint is a U (or an S with its spin joint left at zero) and
whose prismatic joint slides along A->B, the two base-joint angles turn the home
direction of A->B onto the wanted one (Paden-Kahan subproblem 2, see
:mod:`..batch.two_axis`) and the prismatic coordinate is the change of length.
The platform's floating joint is set from the pose directly; in the hanging
layout the carrier limb's tree S joint has its own closed form (:class:`TipSpheres`;
on Python floats for a single tip, :mod:`.single_tip`).
Limbs of another structure get a start that Newton's method finishes
(:mod:`.refine`).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from ..batch.two_axis import TwoAxisSolver
from ..errors import ModelTopologyError
from ..spatial import cross
from .single_tip import SingleTip

if TYPE_CHECKING:
    from .joints import JointAxis
    from .limb import Limb

Array = NDArray[np.float64]


_EYE = np.eye(3)


@dataclass(frozen=True)
class FixedAxes:
    """Rotations about k fixed unit axes by angles that change from pose to pose, all at once.

    exp([a]x t) = I + sin t [a]x + (1 - cos t) [a]x^2 (Rodrigues; equal to Pinocchio's
    ``exp3(a t)`` to rounding), with [a]x and [a]x^2 computed once per axis.
    """

    skew: Array  # k x 3 x 3
    skew_squared: Array  # k x 3 x 3
    axial: Array  # I + [a]x^2 = a a^T, k x 3 x 3

    @classmethod
    def of(cls, axes: Array) -> FixedAxes:
        """The constants of unit ``axes`` (k x 3)."""
        skew = np.zeros((axes.shape[0], 3, 3))
        skew[:, 0, 1], skew[:, 0, 2], skew[:, 1, 2] = -axes[:, 2], axes[:, 1], -axes[:, 0]
        skew -= skew.transpose(0, 2, 1)
        squared = skew @ skew
        return cls(skew, squared, _EYE + squared)

    def rotations(self, angles: Array) -> Array:
        """exp([a_i]x t_i) = (I + [a]x^2) + sin t [a]x - cos t [a]x^2 (k x 3 x 3) for the angles t_i [rad] (k)."""
        return self.axial + np.sin(angles)[:, None, None] * self.skew - np.cos(angles)[:, None, None] * self.skew_squared


@dataclass(frozen=True)
class TipSpheres:
    """Closed form of the S joints in the tree at the platform end of limbs (the carrier, welded limbs).

    With a limb's base-joint angles known, the three revolute joints of its tip S
    must produce M = exp(c1 f1) exp(c2 f2) exp(c3 f3) (axes at the zero
    configuration). Since exp(c3 f3) c3 = c3, (f1, f2) solve subproblem 2 for
    c3 -> M c3, and f3 is the angle about c3 of (exp(c1 f1) exp(c2 f2))^T M
    (subproblem 1): f3 = atan2(c3.(u x t), u.t) with t = (exp(c1 f1) exp(c2 f2))^T M u,
    for all such limbs at once.

    Attributes:
        rows: the limbs' rows in :class:`ClosedFormStart`.
        axes: c1, c2, c3 of each (k x 3 x 3, rows) at the zero configuration.
        q_index: the three joints' indices in q (k x 3); ``q_index_pair`` those of f1 (k) then f2 (k).
        solver: subproblem 2 for (c1, c2) turning c3.
        reference: a unit vector normal to c3 per limb (k x 3), to measure f3 from.
        turns: c1 then c2 of every limb (2k axes), to turn by (f1, f2).
        probes: c3 and u of each limb as columns (k x 3 x 2), the vectors M acts on.
        sides: c3 x u and u of each limb as rows (k x 2 x 3), the two components f3 is the angle of.

    """

    rows: NDArray[np.intp]
    axes: Array
    q_index: NDArray[np.intp]
    q_index_pair: NDArray[np.intp]
    solver: TwoAxisSolver
    reference: Array
    turns: FixedAxes
    probes: Array
    sides: Array

    @classmethod
    def of(cls, model: pin.Model, limbs: tuple[Limb, ...]) -> TipSpheres | None:
        """The tip S joints of ``limbs`` whose platform S is in the tree (None when there is none)."""
        rows = [row for row, limb in enumerate(limbs) if limb.tip_in_tree and limb.groups[-1].kind == "S"]
        if not rows:
            return None
        axes = np.array([[j.direction for j in limbs[row].groups[-1].joints] for row in rows])
        c1, c2, c3 = axes[:, 0], axes[:, 1], axes[:, 2]
        u = c1 - c3 * (c1 * c3).sum(axis=1)[:, None]
        small = (u * u).sum(axis=1) < 1e-12
        u[small] = (c2 - c3 * (c2 * c3).sum(axis=1)[:, None])[small]
        u /= np.sqrt((u * u).sum(axis=1))[:, None]
        q_index = np.array([[model.joints[j.joint_id].idx_q for j in limbs[row].groups[-1].joints] for row in rows], dtype=np.intp)
        return cls(
            rows=np.array(rows, dtype=np.intp),
            axes=axes,
            q_index=q_index,
            q_index_pair=np.concatenate([q_index[:, 0], q_index[:, 1]]),
            solver=TwoAxisSolver.of(c1, c2, c3),
            reference=u,
            turns=FixedAxes.of(np.concatenate([c1, c2])),
            probes=np.stack([c3, u], axis=2),
            sides=np.stack([cross(c3, u), u], axis=1),
        )

    def angles(self, m: Array) -> tuple[Array, Array, NDArray[np.bool_], bool]:
        """f1, f2 (2 x k) and f3 (k) [rad] with exp(c1 f1) exp(c2 f2) exp(c3 f3) = m (k x 3 x 3), nearest to zero.

        Also a reachability mask (k) and whether every limb is reached.
        """
        k = len(self.rows)
        probed = m @ self.probes  # M c3 and M u, k x 3 x 2
        f, ok, every = self.solver.solve_pair(probed[:, :, 0])
        turn = self.turns.rotations(-f.ravel())  # exp(-c1 f1), exp(-c2 f2): the transposes
        sides = self.sides @ (turn[k:] @ (turn[:k] @ probed[:, :, 1:]))  # (c3 x u; u) . t, k x 2 x 1
        return f, np.arctan2(sides[:, 0, 0], sides[:, 1, 0]), ok, every


@dataclass(frozen=True)
class FloatingPlatform:
    """How the platform's floating joint coordinates follow from the platform pose.

    The joint's placement in the base is ``parent * exp(q)``; the reference frame
    sits at ``frame`` in the joint's frame, so the joint frame wanted for a pose
    (R, p) is parent^-1 (R, p) frame^-1, written as 7 coordinates (xyz, quaternion).

    Attributes:
        q_start: index of the joint's first coordinate in q.
        parent_inverse: inverse of the joint's placement in its parent (an SE3).
        frame_inverse: inverse of the reference frame's placement in the joint (an SE3).
        offset: when both are pure translations and the frame sits at the joint, the
            parent's (the joint frame is then (R, p + offset), the same numbers); else None.

    """

    q_start: int
    parent_inverse: pin.SE3
    frame_inverse: pin.SE3
    offset: Array | None = None

    @classmethod
    def of(cls, q_start: int, parent_inverse: pin.SE3, frame_inverse: pin.SE3) -> FloatingPlatform:
        """The joint's data, with :attr:`offset` found."""
        translation_only = frame_inverse.isIdentity() and np.array_equal(parent_inverse.rotation, np.eye(3))
        return cls(q_start, parent_inverse, frame_inverse, parent_inverse.translation.copy() if translation_only else None)

    def coordinates(self, rotation: Array, position: Array) -> Array:
        """The 7 coordinates (x, y, z [m], quaternion x, y, z, w) of the floating joint."""
        if self.offset is not None:
            return pin.SE3ToXYZQUAT(pin.SE3(rotation, position + self.offset))
        return pin.SE3ToXYZQUAT(self.parent_inverse * pin.SE3(rotation, position) * self.frame_inverse)


@dataclass(frozen=True)
class ClosedFormStart:
    """Per-limb data of the closed-form inverse closure, stacked (one row per limb).

    Attributes:
        neutral: Pinocchio's neutral configuration (copied for every pose).
        base_points: A_i [m].
        local_points: b_i, the platform joint centres in the platform reference frame [m].
        home_lengths: |A_i B_i| at the zero configuration [m].
        solver: subproblem 2 for the two base-joint axes that turn each limb.
        q_index1, q_index2: their indices in q.
        slides: rows whose limb has a prismatic joint, and ``q_index_prismatic`` its index in q.
        floating: the platform's floating joint, or None in the hanging layout.
        tips: closed form of the tree S joints at the platform end (carrier, welded limbs), or None.
        home_rotation_transpose: R_home^T of the platform frame at the zero configuration.
        q_index_angles: ``q_index1`` then ``q_index2``, where (t1; t2) go.
        tip_turns: the two base-joint axes of the limbs in ``tips`` (first axes, then second ones), or None.
        single_tip: ``tips`` on Python floats when there is one tip (the hanging layout), else None.
        pose_map: (10 n x 13) maps :func:`~parastiff.spatial.pose_features` z = (1, p, R) to B_i and
            A_i -> B_i (each n x 3, row by row) and to the solver's projections of A_i -> B_i
            (4 x n), all affine in (p, R); None for a stack too large for the dense solver.

    """

    neutral: Array
    base_points: Array
    local_points: Array
    home_lengths: Array
    solver: TwoAxisSolver
    q_index1: NDArray[np.intp]
    q_index2: NDArray[np.intp]
    slides: NDArray[np.intp]
    q_index_prismatic: NDArray[np.intp]
    floating: FloatingPlatform | None
    tips: TipSpheres | None
    home_rotation_transpose: Array
    q_index_angles: NDArray[np.intp]
    tip_turns: FixedAxes | None
    single_tip: SingleTip | None
    pose_map: Array | None

    @property
    def all_slide(self) -> bool:
        """Whether every limb has a prismatic joint."""
        return len(self.slides) == len(self.home_lengths)

    @cached_property
    def slide_home_lengths(self) -> Array:
        """|A_i B_i| at the zero configuration of the limbs with a prismatic joint [m]."""
        return self.home_lengths[self.slides]

    @classmethod
    def of(
        cls,
        model: pin.Model,
        limbs: tuple[Limb, ...],
        home_rotation: Array,
        home_position: Array,
        floating: FloatingPlatform | None,
        points: tuple[Array, Array],
    ) -> ClosedFormStart:
        """Stack the closed-form data of ``limbs`` (of a model whose platform is at home at q = 0); ``points`` their A_i and b_i (n x 3 [m])."""
        rows: dict[str, list] = {k: [] for k in ("d", "x1", "x2", "i1", "i2", "ip")}
        for limb in limbs:
            home_dir = (home_rotation @ limb.platform_point_local + home_position - limb.base_point) / limb.home_length
            first, second = _pointing_joints(limb, home_dir)
            prismatic = limb.actuated_joint_id
            rows["d"].append(home_dir)
            rows["x1"].append(first.direction)
            rows["x2"].append(second.direction)
            rows["i1"].append(model.joints[first.joint_id].idx_q)
            rows["i2"].append(model.joints[second.joint_id].idx_q)
            rows["ip"].append(-1 if prismatic is None else model.joints[prismatic].idx_q)
        prismatic_index = np.array(rows["ip"], dtype=np.intp)
        slides = np.flatnonzero(prismatic_index >= 0)
        axis1, axis2 = np.array(rows["x1"]), np.array(rows["x2"])
        tips = TipSpheres.of(model, limbs)
        base_points, local_points = points
        solver = TwoAxisSolver.of(axis1, axis2, np.array(rows["d"]))
        home_rotation_transpose = np.ascontiguousarray(home_rotation.T)
        single_tip = None
        if tips is not None and len(tips.rows) == 1:
            row = int(tips.rows[0])
            single_tip = SingleTip.of(
                row,
                tips.q_index[0],
                (axis1[row], axis2[row]),
                tips.axes[0],
                tips.reference[0],
                tips.sides[0],
                home_rotation_transpose,
                tips.solver,
            )
        return cls(
            neutral=pin.neutral(model),
            base_points=base_points,
            local_points=local_points,
            home_lengths=np.array([limb.home_length for limb in limbs]),
            solver=solver,
            q_index1=np.array(rows["i1"], dtype=np.intp),
            q_index2=np.array(rows["i2"], dtype=np.intp),
            slides=slides,
            q_index_prismatic=prismatic_index[slides],
            floating=floating,
            tips=tips,
            home_rotation_transpose=home_rotation_transpose,
            q_index_angles=np.array(rows["i1"] + rows["i2"], dtype=np.intp),
            tip_turns=None if tips is None else FixedAxes.of(np.concatenate([axis1[tips.rows], axis2[tips.rows]])),
            single_tip=single_tip,
            pose_map=None if solver.stacked is None else _pose_map(base_points, local_points, solver.stacked.projection),
        )

    def pose_geometry(self, features: Array) -> tuple[Array, Array, Array | None]:
        """B_i = p + R b_i and A_i -> B_i (n x 3) [m] of the pose z = (1, p, R) (:func:`~parastiff.spatial.pose_features`).

        The third array is the solver's projections of A_i -> B_i (4 x n) [m], or None
        when :attr:`pose_map` is (a large stack).
        """
        n = len(self.home_lengths)
        if self.pose_map is None:
            rotation, position = features[4:].reshape(3, 3), features[1:4]
            targets = self.platform_points(rotation, position)
            return targets, targets - self.base_points, None
        mapped = self.pose_map @ features
        return mapped[: 3 * n].reshape(n, 3), mapped[3 * n : 6 * n].reshape(n, 3), mapped[6 * n :].reshape(4, n)

    def platform_points(self, rotation: Array, position: Array) -> Array:
        """B_i = p + R b_i for every limb (n x 3) [m]."""
        return position + self.local_points @ rotation.T

    def joint_coordinates(self, rotation: Array, position: Array, legs: Array, lengths: Array, projected: Array | None = None) -> Array:
        """Joint coordinates q of every limb's closed form (the platform's floating joint set directly).

        ``legs`` are the vectors A_i -> B_i wanted (n x 3) [m], ``lengths`` their norms [m],
        ``projected`` their projections for the solver (4 x n, from :meth:`pose_geometry`) when known.
        """
        q = self.neutral.copy()
        if self.floating is not None:
            start = self.floating.q_start
            q[start : start + 7] = self.floating.coordinates(rotation, position)
        if projected is None:
            angles, ok, every = self.solver.solve_pair(legs / lengths[:, None])
        else:
            angles, ok, every = self.solver.solve_projected(projected / lengths)
        if every:
            q[self.q_index_angles] = angles.ravel()
        else:
            q[self.q_index1[ok]] = angles[0, ok]
            q[self.q_index2[ok]] = angles[1, ok]
        q[self.q_index_prismatic] = (lengths if self.all_slide else lengths[self.slides]) - self.slide_home_lengths
        if self.single_tip is not None:
            self._set_single_tip(q, self.single_tip, angles, every or bool(ok[self.single_tip.row]), rotation)
            return q
        tips, tip_turns = self.tips, self.tip_turns
        if tips is not None and tip_turns is not None:
            rows = tips.rows
            k = len(rows)
            turn = tip_turns.rotations(angles[:, rows].ravel())
            wanted = (turn[:k] @ turn[k:]).transpose(0, 2, 1) @ (rotation @ self.home_rotation_transpose)
            f, f3, reached, reached_every = tips.angles(wanted)
            if every and reached_every:
                q[tips.q_index_pair] = f.ravel()
                q[tips.q_index[:, 2]] = f3
            else:
                good = reached & ok[rows]
                q[tips.q_index[good]] = np.stack([f[0], f[1], f3], axis=1)[good]
        return q

    @staticmethod
    def _set_single_tip(q: Array, tip: SingleTip, angles: Array, carrier_reached: bool, rotation: Array) -> None:
        """Write the tip's three angles [rad] into ``q`` (left at zero when the carrier or the tip is not reached)."""
        t1, t2 = angles[:, tip.row].tolist()
        f1, f2, f3, reached = tip.angles(t1, t2, rotation.ravel().tolist())
        if reached and carrier_reached:
            i, j, k = tip.q_index
            q[i], q[j], q[k] = f1, f2, f3


def _pointing_joints(limb: Limb, home_dir: Array) -> tuple[JointAxis, JointAxis]:
    """The two revolute joints that turn the limb's direction A -> B in the closed form.

    Those of a U; the two of an S least aligned with the limb (its spin stays at zero);
    for a general leg, its first two revolutes of independent axes, which only start
    Newton's method (a leg with one revolute names it twice: its start is rough).
    """
    base = limb.groups[0]
    if base.kind == "U":
        return base.joints[0], base.joints[1]
    if base.kind == "S":
        chosen = sorted(int(i) for i in np.argsort([abs(j.direction @ home_dir) for j in base.joints])[:2])
        return base.joints[chosen[0]], base.joints[chosen[1]]
    revolutes = [j for g in limb.groups for j in g.joints if j.kind == "R"]
    for k, first in enumerate(revolutes):
        for second in revolutes[k + 1 :]:
            if np.linalg.norm(np.cross(first.direction, second.direction)) > 1e-6:
                return first, second
    if not revolutes:
        raise ModelTopologyError(f"limb {limb.name}: a leg needs at least one revolute joint in the tree")
    return revolutes[0], revolutes[0]


def _pose_map(base_points: Array, local_points: Array, projection: Array) -> Array:
    """The matrix of :attr:`ClosedFormStart.pose_map`: rows of B_i, of A_i -> B_i, then ``projection`` of A_i -> B_i."""
    n = base_points.shape[0]
    targets = np.zeros((n, 3, 13))
    for j in range(3):
        targets[:, j, 1 + j] = 1.0  # p_j
        targets[:, j, 4 + 3 * j : 7 + 3 * j] = local_points  # sum_l R_jl b_il
    legs = targets.copy()
    legs[:, :, 0] = -base_points
    leg_rows = legs.reshape(3 * n, 13)
    return np.concatenate([targets.reshape(3 * n, 13), leg_rows, projection @ leg_rows])
