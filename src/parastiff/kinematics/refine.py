"""Newton's method on Pinocchio's loop-closure residuals, for limbs the closed form does not close.

The residuals are the closures' point gaps and, for welds, the angle between
their frames (and, for a platform hanging from a limb in the tree, the platform
pose error); the Jacobian is
``pin.getConstraintsJacobian`` (and the platform frame's), over every joint
velocity except the platform's floating joint.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from ..conventions import CLOSURE_TOLERANCE
from ..errors import ClosureFailedError

if TYPE_CHECKING:
    from .mechanism import Mechanism

Array = NDArray[np.float64]

MAX_ITERATIONS = 50


def closure_residuals(model: pin.Model, data: pin.Data, cms: Any, cds: Any, q: Array, jacobian: bool) -> tuple[Array, Array | None]:
    """Every closure's residual at ``q`` and, when asked, its Jacobian over all of v (base axes).

    A point closure contributes p1 - p2 [m] (3 rows); a weld also log3(R1 R2^T)
    [rad] (3 more). The Jacobian rows are ``pin.getConstraintsJacobian``'s (LOCAL to
    each closure's first frame) turned into base axes.
    """
    pin.forwardKinematics(model, data, q)
    blocks = []
    for cm, cd in zip(cms, cds, strict=True):
        cm.calc(model, data, cd)
        blocks.append(cd.oMc1.translation - cd.oMc2.translation)
        if cm.type == pin.ContactType.CONTACT_6D:
            blocks.append(pin.log3(cd.oMc1.rotation @ cd.oMc2.rotation.T))
    residual = np.concatenate(blocks) if blocks else np.zeros(0)
    if not jacobian or not len(cms):
        return residual, np.zeros((0, model.nv)) if jacobian else None
    pin.computeJointJacobians(model, data, q)
    jc = pin.getConstraintsJacobian(model, data, cms, cds)
    rows, start = [], 0
    for cm, cd in zip(cms, cds, strict=True):
        size = 6 if cm.type == pin.ContactType.CONTACT_6D else 3
        for block in range(start, start + size, 3):
            rows.append(cd.oMc1.rotation @ jc[block : block + 3])
        start += size
    return residual, np.vstack(rows)


def newton_refine(mech: Mechanism, q: Array, rotation: Array, position: Array) -> Array:
    """Drive the closure residuals [m] (and a hanging platform's pose error) to zero from ``q``.

    Raises:
        ClosureFailedError: the residual is still above 1e-10 m after the iterations.

    """
    model, data = mech.model, mech.data
    cms, cds = mech.constraint_models, mech.constraint_datas
    free_v = _free_velocity_indices(mech)
    hanging = mech.free_flyer_id is None
    target = pin.SE3(rotation, position)
    residual = np.inf
    for _ in range(MAX_ITERATIONS):
        r, _ = closure_residuals(model, data, cms, cds, q, jacobian=False)
        if hanging:
            pin.updateFramePlacement(model, data, mech.platform_frame_id)
            r = np.concatenate([r, -pin.log6(data.oMf[mech.platform_frame_id].actInv(target)).vector])
        residual = float(np.abs(r).max()) if r.size else 0.0
        if residual < 0.01 * CLOSURE_TOLERANCE:
            return q
        _, jac = closure_residuals(model, data, cms, cds, q, jacobian=True)
        assert jac is not None
        if hanging:
            jac = np.vstack([jac, pin.getFrameJacobian(model, data, mech.platform_frame_id, pin.ReferenceFrame.LOCAL)])
        step = np.zeros(model.nv)
        step[free_v] = -np.linalg.lstsq(jac[:, free_v], r, rcond=None)[0]
        q = pin.integrate(model, q, step)
    if residual < CLOSURE_TOLERANCE:
        return q
    raise ClosureFailedError(
        f"{mech.name}: loop closure did not converge (largest residual {residual:.3g} m after {MAX_ITERATIONS} iterations)",
        residual=residual,
        iterations=MAX_ITERATIONS,
    )


def _free_velocity_indices(mech: Mechanism) -> NDArray[np.intp]:
    model = mech.model
    mask = np.ones(model.nv, dtype=bool)
    if mech.free_flyer_id is not None:
        iv = model.joints[mech.free_flyer_id].idx_v
        mask[iv : iv + 6] = False
    return np.flatnonzero(mask)


_FREE_FLYER = pin.Model()
_FREE_FLYER.addJoint(0, pin.JointModelFreeFlyer(), pin.SE3.Identity(), "platform")

POSE_STEP = 1e-7
"""Step [m or rad] of the central differences that map pose-coordinate rates to the floating joint's velocity."""


def newton_partial(mech: Mechanism, q: Array, values: Array, given: NDArray[np.bool_]) -> tuple[Array, Array]:
    """Close the loops with the pose coordinates not ``given`` solved too (a floating platform); returns q and the pose.

    The unknowns are every limb joint and the free pose coordinates [m, rad]; the columns of
    the free coordinates are the floating joint's Jacobian times d(q_platform)/d(pose), by
    central differences of :meth:`~.closed_form.FloatingPlatform.coordinates` (exact to about
    1e-9, enough for Newton's method: the residual it drives to zero is exact).

    Raises:
        ClosureFailedError: the residual is still above 1e-10 m after the iterations.

    """
    from ..spatial import rpy_to_matrix

    floating = mech.closed_form.floating
    assert floating is not None and mech.free_flyer_id is not None
    model, data = mech.model, mech.data
    cms, cds = mech.constraint_models, mech.constraint_datas
    free_v = _free_velocity_indices(mech)
    ff_v = model.joints[mech.free_flyer_id].idx_v
    free_pose = np.flatnonzero(~given)
    start = floating.q_start
    pose = values.copy()

    def platform_q(p: Array) -> Array:
        return floating.coordinates(rpy_to_matrix(p[3:]), p[:3])

    residual = np.inf
    q = q.copy()
    for _ in range(MAX_ITERATIONS):
        q[start : start + 7] = platform_q(pose)
        r, jac = closure_residuals(model, data, cms, cds, q, jacobian=True)
        residual = float(np.abs(r).max()) if r.size else 0.0
        if residual < 0.01 * CLOSURE_TOLERANCE:
            return q, pose
        assert jac is not None
        rates = np.empty((6, len(free_pose)))
        for column, k in enumerate(free_pose):
            up, down = pose.copy(), pose.copy()
            up[k] += POSE_STEP
            down[k] -= POSE_STEP
            rates[:, column] = pin.difference(_FREE_FLYER, platform_q(down), platform_q(up)) / (2.0 * POSE_STEP)
        columns = np.hstack([jac[:, free_v], jac[:, ff_v : ff_v + 6] @ rates])
        step = -np.linalg.lstsq(columns, r, rcond=None)[0]
        joint_step = np.zeros(model.nv)
        joint_step[free_v] = step[: len(free_v)]
        q = pin.integrate(model, q, joint_step)
        pose[free_pose] += step[len(free_v) :]
    if residual < CLOSURE_TOLERANCE:
        q[start : start + 7] = platform_q(pose)
        return q, pose
    raise ClosureFailedError(
        f"{mech.name}: loop closure did not converge (largest residual {residual:.3g} m after {MAX_ITERATIONS} iterations)",
        residual=residual,
        iterations=MAX_ITERATIONS,
    )
