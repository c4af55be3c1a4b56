"""A closed-loop configuration: joint coordinates, frames, limb Jacobians, wrench systems."""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike, NDArray

from ..errors import SingularConfigurationError
from ..screws import complement_in, move_twist_reference, normalise_line_wrench, reciprocal_wrenches, rotation_twists_about, twist_rank
from ..spatial import Pose
from ..stiffness import LimbStiffnessInput, StiffnessResult, analyze_limbs, limb_compliance, stiffness_matrix
from ..stiffness.assembly import MAX_CONDITION

if TYPE_CHECKING:
    from .limb import Limb
    from .mechanism import Mechanism

Matrix = NDArray[np.float64]


@dataclass(frozen=True)
class LimbKinematics:
    """One limb at a configuration, in base-frame axes about the platform reference point.

    Attributes:
        base_point: A [m].
        platform_point: B [m].
        twists: 6 x m twists the limb allows the platform, (v; w) (its joints and
            its spherical closure).
        constraint_wrenches: 6 x c wrenches reciprocal to every twist.
        actuation_wrenches: 6 x a wrenches reciprocal to the passive twists but not
            to the actuated one.
    """

    base_point: NDArray[np.float64]
    platform_point: NDArray[np.float64]
    twists: Matrix
    constraint_wrenches: Matrix
    actuation_wrenches: Matrix

    @property
    def wrench_system(self) -> Matrix:
        """J_i = [constraint | actuation] (6 x n_i), the paper's eq. (8)."""
        return np.hstack([self.constraint_wrenches, self.actuation_wrenches])

    @property
    def length(self) -> float:
        """|B - A| [m]."""
        return float(np.linalg.norm(self.platform_point - self.base_point))


class Configuration:
    """A mechanism with all its loops closed at one platform pose.

    Attributes:
        mechanism: the :class:`~parastiff.Mechanism`.
        q: Pinocchio joint coordinates (read-only).
        pose: the platform pose.
    """

    def __init__(self, mechanism: Mechanism, q: ArrayLike, pose: Pose) -> None:
        self.mechanism = mechanism
        q_array = np.array(q, dtype=np.float64, copy=True)
        q_array.setflags(write=False)
        self.q = q_array
        self.pose = pose
        model, data = mechanism.model, mechanism.model.createData()
        pin.computeJointJacobians(model, data, self.q)
        pin.updateFramePlacements(model, data)
        self._data = data

    @property
    def reference_point(self) -> NDArray[np.float64]:
        """The platform reference point in the base frame [m]."""
        return self._data.oMf[self.mechanism.platform_frame_id].translation.copy()

    def frame_placement(self, frame: str) -> pin.SE3:
        """Placement of a Pinocchio frame (a URDF link or joint name) in the base frame."""
        model = self.mechanism.model
        if not model.existFrame(frame):
            raise KeyError(f"no frame {frame!r}")
        return self._data.oMf[model.getFrameId(frame)].copy()

    def limb_jacobian(self, limb: Limb) -> Matrix:
        """6 x n_joints twist Jacobian of the limb's platform joint centre B with respect to
        its own joints, base-frame axes, reference point moved to the platform reference point."""
        model = self.mechanism.model
        full = pin.getFrameJacobian(model, self._data, limb.end_frame_id, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
        columns = [model.joints[j].idx_v for j in limb.joint_ids]
        b = self._data.oMf[limb.end_frame_id].translation
        return move_twist_reference(full[:, columns], b, self.reference_point)

    @cached_property
    def limbs(self) -> tuple[LimbKinematics, ...]:
        """Every limb's kinematics and wrench systems at this configuration."""
        return tuple(self._limb_kinematics(limb) for limb in self.mechanism.limbs)

    def _limb_kinematics(self, limb: Limb) -> LimbKinematics:
        p = self.reference_point
        b = self._data.oMf[limb.end_frame_id].translation.copy()
        joint_twists = self.limb_jacobian(limb)
        twists = joint_twists if limb.closure_index is None else np.hstack([joint_twists, rotation_twists_about(b, p)])
        self._check_groups(limb, joint_twists)
        actuated = limb.actuated_joint_id
        constraint = reciprocal_wrenches(twists)
        if actuated is None:
            actuation = np.zeros((6, 0))
        else:
            k = list(limb.joint_ids).index(actuated)
            passive = np.delete(twists, k, axis=1)
            actuation = complement_in(reciprocal_wrenches(passive), constraint)
        axis = (b - limb.base_point) / np.linalg.norm(b - limb.base_point)
        if constraint.shape[1] == 1:
            constraint = normalise_line_wrench(constraint[:, 0], axis)[:, None]
        if actuation.shape[1] == 1:
            actuation = normalise_line_wrench(actuation[:, 0], axis)[:, None]
        return LimbKinematics(limb.base_point.copy(), b, twists, constraint, actuation)

    def _check_groups(self, limb: Limb, joint_twists: Matrix) -> None:
        offset = 0
        for group in limb.groups:
            n = len(group.joints)
            if group.kind in ("U", "S") and twist_rank(joint_twists[:, offset : offset + n]) < n:
                raise SingularConfigurationError(
                    f"limb {limb.name}: its {group.kind} joint ({', '.join(j.name for j in group.joints)}) has lost rank "
                    f"at this pose (gimbal lock of the revolute joints modelling it)"
                )
            offset += n

    @property
    def mobility(self) -> int:
        """6 minus the rank of all the limbs' constraint wrenches at this configuration."""
        wrenches = np.hstack([limb.constraint_wrenches for limb in self.limbs])
        return 6 - twist_rank(wrenches)

    @cached_property
    def stiffness_inputs(self) -> tuple[LimbStiffnessInput, ...]:
        """What the stiffness layer needs of every limb (wrench systems, compliances)."""
        p = self.reference_point
        out = []
        for limb, kin in zip(self.mechanism.limbs, self.limbs, strict=True):
            j = kin.wrench_system
            c = limb_compliance(j, kin.base_point, kin.platform_point, p, limb.rod, limb.name)
            out.append(LimbStiffnessInput(limb.name, limb.type, j, c, kin.base_point, kin.platform_point, limb.actuated))
        return tuple(out)

    @property
    def stiffness_matrix(self) -> Matrix:
        """K (6 x 6) about the platform reference point, base-frame axes (eq. 11)."""
        inputs = self.stiffness_inputs
        return stiffness_matrix([i.wrench_system for i in inputs], [i.compliance for i in inputs])

    def analyze(self, wrench: ArrayLike, max_condition: float = MAX_CONDITION) -> StiffnessResult:
        """Deflection, limb forces, strain energies and VWI under ``wrench`` = (F [N]; M [N m]).

        The wrench acts on the platform at its reference point, in base-frame axes.
        """
        return analyze_limbs(self.stiffness_inputs, wrench, self.mechanism.characteristic_length, max_condition)

    def limb_lengths(self) -> NDArray[np.float64]:
        """|A_i B_i| of every limb [m]."""
        return np.array([kin.length for kin in self.limbs])

    def closure_residual(self) -> float:
        """Largest distance [m] between the two points of any closure."""
        mech = self.mechanism
        data = mech.model.createData()
        pin.forwardKinematics(mech.model, data, self.q)
        worst = 0.0
        for cm in mech.constraint_models:
            p1 = data.oMi[cm.joint1_id].act(cm.joint1_placement.translation)
            p2 = data.oMi[cm.joint2_id].act(cm.joint2_placement.translation)
            worst = max(worst, float(np.linalg.norm(p1 - p2)))
        return worst
