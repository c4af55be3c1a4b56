"""The moving bodies of a configuration as plain rigid bodies in base axes, for an independent model (the FE modal check).

Per limb: the bodies before its stretch coordinate merged into one body that turns
about the base joint, the bodies after it into one that slides with the platform
joint (see :mod:`.mass_matrix`); the platform body with the payload; and, for a limb
whose base joint is a U, the direction u1 x u2 about which the U does not turn.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from ..loads.statics import loaded_model

if TYPE_CHECKING:
    from ..kinematics.configuration import Configuration
    from ..payload import Payload

Vector = NDArray[np.float64]


@dataclass(frozen=True)
class RigidBody:
    """mass [kg], centre of mass [m] and inertia about it [kg m^2], base frame and axes."""

    mass: float
    centre: Vector
    inertia: NDArray[np.float64]


@dataclass(frozen=True)
class LimbBodies:
    """One limb's two bodies and its U joint's locked direction (None for an S base joint)."""

    turning: RigidBody
    sliding: RigidBody
    locked_spin: Vector | None


def configuration_bodies(cfg: Configuration, payload: Payload | None = None) -> tuple[RigidBody, tuple[LimbBodies, ...]]:
    """The platform body (with ``payload``) and every limb's bodies at ``cfg``."""
    mech = cfg.mechanism
    model = loaded_model(mech.model, mech.platform_frame_id, payload)
    data = model.createData()
    pin.forwardKinematics(model, data, np.array(cfg.q))
    platform_joint = model.frames[mech.platform_frame_id].parentJoint

    def merged(joints: list[int]) -> RigidBody:
        total = pin.Inertia.Zero()
        for j in joints:
            total = total + data.oMi[j].act(model.inertias[j])
        return RigidBody(float(total.mass), np.array(total.lever), np.array(total.inertia))

    limbs = []
    for limb in mech.limbs:
        joints = [j for j in limb.joint_ids if j != platform_joint]
        split = joints.index(limb.actuated_joint_id) if limb.actuated_joint_id is not None else len(joints)
        locked = None
        if limb.groups[0].kind == "U":
            axes = cfg.limb_jacobian(limb)[3:, :2]  # the U's two joint axes at this configuration
            n = np.cross(axes[:, 0], axes[:, 1])
            locked = n / np.linalg.norm(n)
        limbs.append(LimbBodies(merged(joints[:split]), merged(joints[split:]), locked))
    return merged([platform_joint]), tuple(limbs)
