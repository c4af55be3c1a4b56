"""The static load of a closed-loop mechanism under gravity, solved with Pinocchio.

At rest with the actuators locked, the equations of motion of the tree with its
loop closures reduce to

    g(q) = S_a^T tau_a + J_c^T lambda                                   (1)

with g(q) Pinocchio's generalized gravity (``computeGeneralizedGravity``, the
platform's, the payload's and every leg link's weight), S_a selecting the
actuated prismatic joints (tau_a the actuator forces [N]) and J_c the closures'
Jacobian in base axes, rows d(p1 - p2)/dv (so lambda [N] is the force a closure
applies to its first body, the limb, and -lambda the force on the platform).
Passive joints carry no torque. Unknowns tau_a and lambda; (1) is solved by least
squares and its residual checked: a residual means no equilibrium with the
actuators locked (an idle freedom, such as an SPS leg's spin, loaded by an
off-axis centre of mass).

Where (1) has more unknowns than independent equations (closures that constrain
the same motion twice, as the three US limbs meeting at the centre of the
spherical model), rigid statics cannot split the load. The elastic solution is
then taken: of all the solutions of (1), the one that minimises the limbs'
complementary energy sum_i c_i t_i^2 / 2 (t_i the axial force, c_i the limb's
axial compliance [m/N]), which by Menabrea's theorem is the solution of the
elastic model.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike, NDArray

from ..errors import EquilibriumError, InvalidInputError
from ..payload import Payload, gravity_vector
from ..readonly import read_only
from ..stiffness.legs import series_compliance

if TYPE_CHECKING:
    from ..kinematics.configuration import Configuration
    from ..kinematics.limb import Limb
    from ..kinematics.mechanism import Mechanism

Vector = NDArray[np.float64]
Matrix = NDArray[np.float64]

EQUILIBRIUM_TOLERANCE = 1e-9
"""Largest residual of (1), relative to |g(q)|, of a static equilibrium."""

RANK_TOLERANCE = 1e-10
"""Singular values of (1)'s matrix below this times the largest count as zero."""


@dataclass(frozen=True)
class StaticLoad:
    """The static load under gravity at one configuration (SI, base-frame axes).

    Attributes:
        gravity: the gravity vector [m/s^2].
        payload: the payload carried, or None.
        moving_mass: platform, payload and every leg link [kg].
        weight_wrench: the weight of the platform body and the payload as a wrench
            (F [N]; M [N m] about the platform reference point).
        platform_centre_of_mass: where that weight acts (the platform body's and the
            payload's centre of mass), base frame [m].
        equivalent_wrench: sum_i t_i (s_i; b_i x s_i): the wrench the limbs' axial
            forces hold; the weight wrench plus the legs' transverse reactions.
        limb_tensions: axial force t_i [N] each limb carries at its platform joint
            (positive in tension).
        actuator_forces: axial force [N] each actuator holds (positive in tension;
            it differs from t_i by the share of the leg's weight along its axis);
            NaN for a limb without an actuator.
        joint_reactions: force [N] (n x 3) each limb's platform joint applies to the platform.
        transverse_reactions: the part of that force across the leg [N] (from the leg's own weight).
        statically_determinate: False when rigid statics left the split open and the
            elastic solution was taken.

    """

    gravity: Vector
    payload: Payload | None
    moving_mass: float
    weight_wrench: Vector
    platform_centre_of_mass: Vector
    equivalent_wrench: Vector
    limb_tensions: Vector
    actuator_forces: Vector
    joint_reactions: Matrix
    transverse_reactions: Vector
    statically_determinate: bool


def loaded_model(model: pin.Model, platform_frame_id: int, payload: Payload | None) -> pin.Model:
    """A copy of ``model`` whose platform body also carries ``payload`` (the model itself is untouched)."""
    loaded = model.copy()
    if payload is None:
        return loaded
    frame = loaded.frames[platform_frame_id]
    inertia = pin.Inertia(payload.mass, payload.centre_of_mass, payload.inertia)
    joint = frame.parentJoint
    loaded.inertias[joint] = loaded.inertias[joint] + frame.placement.act(inertia)
    return loaded


def solve_gravity_statics(cfg: Configuration, gravity: ArrayLike | None = None, payload: Payload | None = None) -> StaticLoad:
    """Solve (1) at ``cfg`` for ``gravity`` [m/s^2] (default 9.81 along -z) with ``payload``.

    Raises:
        EquilibriumError: (1) has no solution with the actuators locked.
        InvalidInputError: the mechanism has general legs (the split of their forces into an
            actuator's and a weight's part is not modelled).

    """
    mech = cfg.mechanism
    if mech.has_general_legs:
        names = [limb.name for limb in mech.limbs if limb.general]
        raise InvalidInputError(
            f"{mech.name}: gravity on general legs ({', '.join(names[:3])}{f' and {len(names) - 3} more' if len(names) > 3 else ''}) "
            "is not modelled: analyse the load without gravity, or add the weight to the wrench"
        )
    g_vector = gravity_vector(gravity)
    model = loaded_model(mech.model, mech.platform_frame_id, payload)
    model.gravity = pin.Motion(g_vector, np.zeros(3))
    data = model.createData()
    q = np.array(cfg.q)
    generalized = pin.computeGeneralizedGravity(model, data, q)
    closures = mech.closure_jacobian(q, model, data)
    pin.computeJointJacobians(model, data, q)
    actuated = [limb.actuated_joint_id for limb in mech.limbs]
    columns = [model.joints[j].idx_v for j in actuated if j is not None]
    selection = np.zeros((len(columns), model.nv))
    selection[np.arange(len(columns)), columns] = 1.0
    system = np.hstack([selection.T, closures.T])
    solution, null_space = _solve(system, generalized, mech.name)

    limbs = cfg.limbs
    base = np.array([lk.base_point for lk in limbs])
    tips = np.array([lk.platform_point for lk in limbs])
    lengths = np.linalg.norm(tips - base, axis=1)
    axes = (tips - base) / lengths[:, None]
    weight, centre = _weight_wrench(model, data, mech.platform_frame_id, cfg.reference_point, g_vector)
    force_maps = _platform_force_maps(mech, len(columns), system.shape[1])
    tension_map, tension_offset = _tension_map(mech, force_maps, axes, weight)
    statically_determinate = null_space.shape[1] == 0
    if not statically_determinate:
        compliance = np.array([axial_compliance(limb, length) for limb, length in zip(mech.limbs, lengths, strict=True)])
        solution = _least_energy(solution, null_space, tension_map, tension_offset, compliance)
    reactions = _joint_reactions(mech, force_maps, solution, weight)
    tensions = tension_map @ solution + tension_offset
    actuator = np.full(len(mech.limbs), np.nan)
    k = 0
    for i, joint in enumerate(actuated):
        if joint is None:
            continue
        direction = data.J[:3, model.joints[joint].idx_v]
        actuator[i] = -solution[k] * float(np.sign(direction @ axes[i]))
        k += 1
    transverse = reactions - (reactions * axes).sum(axis=1)[:, None] * axes
    lever = tips - cfg.reference_point
    equivalent = np.concatenate([axes.T @ tensions, np.cross(lever, axes).T @ tensions])
    return StaticLoad(
        gravity=read_only(g_vector),
        payload=payload,
        moving_mass=float(sum(model.inertias[j].mass for j in range(1, model.njoints))),
        weight_wrench=read_only(weight),
        platform_centre_of_mass=read_only(centre),
        equivalent_wrench=read_only(equivalent),
        limb_tensions=read_only(tensions),
        actuator_forces=read_only(actuator),
        joint_reactions=read_only(reactions),
        transverse_reactions=read_only(np.linalg.norm(transverse, axis=1)),
        statically_determinate=statically_determinate,
    )


def _solve(system: Matrix, rhs: Vector, name: str) -> tuple[Vector, Matrix]:
    """Least-squares solution of system x = rhs and the null space of ``system`` (columns)."""
    u, singular, vt = np.linalg.svd(system, full_matrices=True)
    largest = float(singular[0]) if singular.size else 0.0
    rank = int((singular > RANK_TOLERANCE * largest).sum()) if largest > 0.0 else 0
    coefficients = (u[:, :rank].T @ rhs) / singular[:rank]
    solution = vt[:rank].T @ coefficients
    residual = float(np.linalg.norm(system @ solution - rhs))
    scale = max(float(np.linalg.norm(rhs)), 1e-300)
    if residual > EQUILIBRIUM_TOLERANCE * scale:
        raise EquilibriumError(
            f"{name}: no static equilibrium with the actuators locked: gravity drives a free joint "
            f"(residual {residual:.3g} of {scale:.3g} in the joint forces)",
            residual=residual,
        )
    return solution, vt[rank:].T


def _weight_wrench(model: pin.Model, data: pin.Data, platform_frame_id: int, point: Vector, gravity: Vector) -> tuple[Vector, Vector]:
    """Weight (F; M about ``point``) of the platform frame's parent body, payload included [N, N m], and its centre of mass [m]."""
    joint = model.frames[platform_frame_id].parentJoint
    inertia = model.inertias[joint]
    placement = data.oMi[joint]
    force = inertia.mass * gravity
    centre = placement.act(inertia.lever)
    return np.concatenate([force, np.cross(centre - point, force)]), centre


def axial_compliance(limb: Limb, length: float) -> float:
    """C [m/N] of the limb's leg at ``length`` [m]: its components in series (:func:`~parastiff.stiffness.legs.series_compliance`)."""
    return series_compliance(limb.leg, length)


def _tension_map(mech: Mechanism, forces: dict[int, Matrix], axes: Matrix, weight: Vector) -> tuple[Matrix, Vector]:
    """(T, t0): the limbs' axial forces at their platform joints, t = T x + t0, from the unknowns x = (tau_a; lambda)."""
    n = len(mech.limbs)
    tension = np.zeros((n, forces[0].shape[1]))
    offset = np.zeros(n)
    carrier = None
    for i, limb in enumerate(mech.limbs):
        if limb.closure_index is None:
            carrier = i
            continue
        tension[i] = -(axes[i] @ forces[i])  # the force on the platform is -t s
    if carrier is not None:
        # The carrying limb's joint holds what the closures leave of the platform body's weight.
        others = sum(forces[i] for i in range(n) if i != carrier)
        tension[carrier] = axes[carrier] @ others
        offset[carrier] = float(axes[carrier] @ weight[:3])
    return tension, offset


def _platform_force_maps(mech: Mechanism, actuators: int, unknowns: int) -> dict[int, Matrix]:
    """For every limb, the 3 x unknowns map from x to the force its closure applies to the platform (zero for the carrier)."""
    maps: dict[int, Matrix] = {}
    row = 0
    by_closure = {limb.closure_index: i for i, limb in enumerate(mech.limbs) if limb.closure_index is not None}
    for c, cm in enumerate(mech.constraint_models):
        size = 6 if cm.type == pin.ContactType.CONTACT_6D else 3
        block = np.zeros((3, unknowns))
        block[:, actuators + row : actuators + row + 3] = -np.eye(3)
        if c in by_closure:
            maps[by_closure[c]] = block
        row += size
    return {i: maps.get(i, np.zeros((3, unknowns))) for i in range(len(mech.limbs))}


def _joint_reactions(mech: Mechanism, forces: dict[int, Matrix], solution: Vector, weight: Vector) -> Matrix:
    """Force [N] (n x 3) each limb's platform joint applies to the platform; the carrier's from the platform body's balance."""
    reactions = np.array([forces[i] @ solution for i in range(len(mech.limbs))])
    for i, limb in enumerate(mech.limbs):
        if limb.closure_index is None:
            reactions[i] = -(weight[:3] + reactions.sum(axis=0) - reactions[i])
    return reactions


def _least_energy(solution: Vector, null_space: Matrix, tension_map: Matrix, offset: Vector, compliance: Vector) -> Vector:
    """The solution x0 + N y of (1) that minimises sum_i c_i t_i^2 / 2 with t = T x + t0."""
    tn = tension_map @ null_space
    weighted = tn.T * compliance
    y = np.linalg.lstsq(weighted @ tn, -weighted @ (tension_map @ solution + offset), rcond=None)[0]
    return solution + null_space @ y
