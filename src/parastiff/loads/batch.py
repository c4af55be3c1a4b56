"""The loaded batch from a mechanism: its masses from the URDF's inertials (Pinocchio), then :mod:`..loads.batch_arrays`.

:func:`analyze_many_loaded` is the batched twin of :func:`.pose.analyze_loaded`'s first-order
quantities (the leg forces of the linear statics, K_T at the commanded pose, the legs'
margins); :mod:`..loads.batch_arrays` says how each pose is evaluated and how the leg masses enter.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike, NDArray

from ..errors import InvalidInputError, renamed_argument_default
from ..payload import Payload, gravity_vector
from ..readonly import read_only
from .batch_arrays import LoadedBatchResult, LoadedGeometry, evaluate_loaded
from .buckling_curve import padded_coefficients
from .pose import buckling_curves
from .statics import loaded_model
from .strength import yield_force

if TYPE_CHECKING:
    from ..kinematics.mechanism import Mechanism

Array = NDArray[np.float64]

OFF_AXIS_TOLERANCE = 1e-9
"""A leg link's centre of mass may lie this far [m] (times the leg length) off the leg axis."""


def loaded_geometry(mech: Mechanism, gravity: ArrayLike | None = None, payload: Payload | None = None) -> LoadedGeometry:
    """Extract the arrays at the home configuration (masses from the URDF's inertials, Pinocchio).

    Raises:
        InvalidInputError: a leg link's centre of mass is off its leg axis (the closed-form
            statics needs them on it; use ``analyze_loaded`` pose by pose), or a general leg.

    """
    geometry = mech.batch_geometry
    general = [
        *(geometry.offset.names if geometry.offset is not None else ()),
        *(geometry.cranks.names if geometry.cranks is not None else ()),
    ]
    if general:
        raise InvalidInputError(
            f"{mech.name}: the loaded batch needs two-force legs; limbs {', '.join(general[:3])}"
            f"{f' and {len(general) - 3} more' if len(general) > 3 else ''} are general legs (offset Cardans or cranks: "
            "analyze_many takes them; the loads take ideal joints)"
        )
    model = loaded_model(mech.model, mech.platform_frame_id, payload)
    data = model.createData()
    cfg = mech.home()
    pin.forwardKinematics(model, data, np.array(cfg.q))
    platform_joint = model.frames[mech.platform_frame_id].parentJoint
    inertia = model.inertias[platform_joint]
    rotation, position = cfg.pose.rotation, np.array(cfg.reference_point)
    centre = rotation.T @ (data.oMi[platform_joint].act(inertia.lever) - position)
    q, m = _leg_masses(mech, model, data, cfg, platform_joint)
    curves = buckling_curves(mech)
    strengths = [yield_force(limb.leg) for limb in mech.limbs]
    return LoadedGeometry(
        geometry=geometry,
        gravity=read_only(gravity_vector(gravity)),
        platform_mass=float(inertia.mass),
        platform_centre=read_only(centre),
        leg_first_moment=read_only(q),
        leg_mass=read_only(m),
        buckling=read_only(padded_coefficients(curves)),
        buckling_low=read_only([np.nan if c is None else c.low for c in curves]),
        buckling_high=read_only([np.nan if c is None else c.high for c in curves]),
        yield_forces=read_only([np.nan if f is None else f for f in strengths]),
    )


def _leg_masses(mech: Mechanism, model: pin.Model, data: pin.Data, cfg: object, platform_joint: int) -> tuple[Array, Array]:
    """(q_i, m_i) of every leg from its links' inertias at the home configuration (module docstring)."""
    n = len(mech.limbs)
    q, m = np.zeros(n), np.zeros(n)
    for i, (limb, lk) in enumerate(zip(mech.limbs, cfg.limbs, strict=True)):  # type: ignore[attr-defined]
        a, b = np.asarray(lk.base_point), np.asarray(lk.platform_point)
        length = float(np.linalg.norm(b - a))
        s = (b - a) / length
        joint = model.frames[limb.end_frame_id].parentJoint
        path = []
        while joint > 0:
            path.append(joint)
            joint = model.parents[joint]
        actuated = limb.actuated_joint_id
        above = set()
        if actuated is not None:
            above = {j for j in path if j == actuated or _descends(model, j, actuated)}
        for j in path:
            if j == platform_joint:
                continue  # the platform's own body (a carrier limb's path ends in it)
            body = model.inertias[j]
            if body.mass == 0.0:
                continue
            offset = data.oMi[j].act(body.lever) - a
            along = float(offset @ s)
            if np.linalg.norm(offset - along * s) > OFF_AXIS_TOLERANCE * max(length, 1.0):
                raise InvalidInputError(
                    f"{mech.name}: a link of limb {limb.name} has its centre of mass off the leg axis; the loaded batch "
                    "needs them on it: use analyze_loaded pose by pose"
                )
            if j in above:
                q[i] -= body.mass * (length - along)
                m[i] += body.mass
            else:
                q[i] += body.mass * along
    return q, m


def _descends(model: pin.Model, joint: int, ancestor: int) -> bool:
    while joint > 0:
        joint = model.parents[joint]
        if joint == ancestor:
            return True
    return False


def analyze_many_loaded(
    mech: Mechanism | LoadedGeometry,
    poses: ArrayLike,
    wrench: ArrayLike = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    *,
    gravity: ArrayLike | bool | None = True,
    payload: Payload | None = None,
    stiffness: bool | None = None,
    solve: Sequence[str] | None = None,
    chunk_size: int = 1 << 20,
) -> LoadedBatchResult:
    """K_T, leg forces (gravity + wrench) and safety factors of N poses (:mod:`..loads.batch_arrays`).

    Args:
        mech: a :class:`~parastiff.Mechanism`, or its :func:`loaded_geometry` (gravity and payload then ignored).
        poses: N x 6 ``[x, y, z, roll, pitch, yaw]`` [m, rad].
        wrench: W = (F [N]; M [N m]) at the reference point, base axes, fixed in the base.
        gravity: True (9.81 m/s^2 along -z), a vector [m/s^2], or None/False (weightless).
        payload: carried by the platform.
        stiffness: also return K_T (N x 6 x 6, 288 bytes a pose); False: ``tangent_stiffness`` is None. Not given: True in
            this release, with a DeprecationWarning; False in the next, as :func:`parastiff.batch.analyze_many`.
        solve: pose coordinates solved from the fixed-length limbs (as ``analyze_many``).
        chunk_size: poses per kernel call.

    Raises:
        OptionalDependencyError: numba is not installed (this path has no numpy backend).
        InvalidInputError: bad poses, wrench or options; a leg link off its axis.

    """
    if stiffness is None:
        renamed_argument_default("analyze_many_loaded(stiffness=...)", True, False)
        stiffness = True
    if isinstance(mech, LoadedGeometry):
        loaded = mech
    else:
        weightless = gravity is None or gravity is False
        g = np.zeros(3) if weightless else (None if gravity is True else gravity)
        loaded = loaded_geometry(mech, g, payload)
    return evaluate_loaded(loaded, poses, wrench, stiffness=stiffness, solve=solve, chunk_size=chunk_size)


__all__ = ["analyze_many_loaded", "loaded_geometry"]
