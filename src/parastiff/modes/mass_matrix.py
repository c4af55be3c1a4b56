"""The platform's mass matrix M_x on its legs, from Pinocchio's joint-space mass matrix.

The kinetic energy of the tree is T = v^T M(q) v / 2 with M(q) the joint-space mass
matrix (``pin.crba``: the platform, the payload and every leg link). The loops allow
only the joint velocities v with J_c v = 0 (J_c the closures' Jacobian,
:func:`~..kinematics.refine.closure_residuals`). For the natural frequencies every leg is
elastic along its axis, so

- an actuated leg's prismatic joint is left free: it is the coordinate of the leg's
  elastic stretch (the actuator is locked, the leg stretches), and the bodies after
  it (the rod) slide with the platform joint along the leg, while the bodies before
  it (the tube) only turn with the leg about its base joint;
- a leg of constant length (US, SS) gets a virtual axial coordinate e_i: its closure
  reads p1 + e_i s_i = p2, a column s_i in its rows of J_c with no mass, so every
  body of such a leg turns with the leg about its base joint and the stretch itself
  carries no mass.

The velocities that respect the closures, v = N y (N the null space of [J_c | E]),
move the platform by the twist t = J_P v = B y (J_P the platform frame's Jacobian,
base axes, about the reference point). Where a leg has idle freedoms (an SPS leg
spins about its own axis) N has more than six columns; with y = B^+ t + Z z
(Z the null space of B) the idle coordinates z carry kinetic energy but no strain
energy, so for any non-zero frequency they follow the platform at least kinetic
energy: they are condensed out by the Schur complement

    H = N^T M N in the coordinates (t, z),   M_x = H_tt - H_tz H_zz^+ H_zt

(H_zz^+ a pseudo-inverse: a massless leg's spin has no inertia). T = t^T M_x t / 2
with t = (v_P; omega) in base axes about the platform reference point, the same
twist as K's. Nothing here is a formula for a leg's inertia: the legs enter through
their URDF inertials and the closed-loop kinematics only.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from ..conventions import TWO_FORCE_TYPES
from ..errors import InvalidInputError, SingularConfigurationError
from ..loads.statics import loaded_model
from ..readonly import read_only

if TYPE_CHECKING:
    from ..kinematics.configuration import Configuration
    from ..kinematics.limb import Limb
    from ..kinematics.mechanism import Mechanism
    from ..payload import Payload

Matrix = NDArray[np.float64]

RANK_TOLERANCE = 1e-10
"""Singular values below this times the largest count as zero (closure null space)."""

INERTIA_TOLERANCE = 1e-12
"""Eigenvalues of an inertia below this times the largest kinetic-energy scale count as zero."""


@dataclass(frozen=True)
class LimbMass:
    """What a limb's mass moves with, for the report (SI).

    Attributes:
        name: the limb.
        turning: mass [kg] of its bodies before the stretch coordinate (they turn with
            the leg about the base joint: the tube, joint crosses).
        sliding: mass [kg] of its bodies after it (they slide with the platform joint
            along the leg: the rod); zero for a leg of constant length, whose stretch is virtual.
        virtual_stretch: whether the stretch is the virtual coordinate of a leg of constant length.

    """

    name: str
    turning: float
    sliding: float
    virtual_stretch: bool


@dataclass(frozen=True)
class MassMatrix:
    """M_x at one configuration (SI, base axes, about the platform reference point).

    Attributes:
        matrix: M_x (6 x 6) [kg, kg m; kg m, kg m^2], t^T M_x t / 2 the kinetic energy
            of the platform twist t = (v [m/s]; omega [rad/s]).
        platform_mass: the platform body's mass with the payload [kg].
        limbs: what each limb's mass moves with.
        closure_freedoms: dimension of the closure-respecting velocities (6 plus the idle freedoms).
        idle_freedoms: how many were condensed (an SPS leg's spin: one each).
        joint_rates: the tree's joint velocities per unit platform twist (nv x 6), the idle
            freedoms following it at least kinetic energy (as M_x takes them); None when not kept.

    """

    matrix: Matrix
    platform_mass: float
    limbs: tuple[LimbMass, ...]
    closure_freedoms: int
    idle_freedoms: int
    joint_rates: Matrix | None = None

    @property
    def leg_mass(self) -> float:
        """Every limb's mass [kg]."""
        return float(sum(limb.turning + limb.sliding for limb in self.limbs))


def mass_matrix(cfg: Configuration, payload: Payload | None = None, leg_inertia: bool = True) -> MassMatrix:
    """M_x of the platform with ``payload`` on its elastic legs at ``cfg`` (see the module docstring).

    ``leg_inertia=False`` takes the legs as massless (the platform and payload alone).

    Raises:
        InvalidInputError: a leg of constant length whose platform joint is in the tree (no virtual stretch for it).
        SingularConfigurationError: the legs' stretches do not move the platform in all six directions,
            or M_x is not positive definite (the message names the platform links without mass or inertia).

    """
    mech = cfg.mechanism
    model = loaded_model(mech.model, mech.platform_frame_id, payload)
    if not leg_inertia:
        platform_joint = model.frames[mech.platform_frame_id].parentJoint
        for limb in mech.limbs:
            for j in limb.joint_ids:
                if j != platform_joint:
                    model.inertias[j] = pin.Inertia.Zero()
    data = model.createData()
    q = np.array(cfg.q)
    joint_mass = pin.crba(model, data, q)
    closures = mech.closure_jacobian(q, model, data)
    stretch = _virtual_stretch_columns(mech, cfg, closures.shape[0])
    constraint = np.hstack([closures, stretch])
    platform = pin.getFrameJacobian(model, data, mech.platform_frame_id, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
    platform = np.hstack([platform, np.zeros((6, stretch.shape[1]))])
    n_all = constraint.shape[1]
    free = _null_space(constraint) if constraint.shape[0] else np.eye(n_all)
    moves = platform @ free
    u, singular, vt = np.linalg.svd(moves)
    if singular.size < 6 or singular[5] <= RANK_TOLERANCE * singular[0]:
        raise SingularConfigurationError(
            f"{mech.name}: the legs' stretches do not move the platform in all six directions at this pose "
            f"(rank {int((singular > RANK_TOLERANCE * singular[0]).sum())} of 6)"
        )
    particular = vt[:6].T @ (u.T / singular[:, None])  # B^+ (d x 6)
    idle = vt[6:].T  # Z (d x (d - 6))
    full = np.zeros((n_all, n_all))
    full[: model.nv, : model.nv] = joint_mass
    h = free.T @ full @ free
    basis = np.hstack([particular, idle])
    h = basis.T @ h @ basis
    h = 0.5 * (h + h.T)
    m_x = schur_complement(h, 6)
    following = idle @ idle_response(h, 6)  # the idle coordinates per unit twist, at least kinetic energy
    record = MassMatrix(
        matrix=read_only(m_x),
        platform_mass=float(model.inertias[model.frames[mech.platform_frame_id].parentJoint].mass),
        limbs=tuple(_limb_mass(model, limb) for limb in mech.limbs),
        closure_freedoms=int(free.shape[1]),
        idle_freedoms=int(idle.shape[1]),
        joint_rates=read_only((free @ (particular + following))[: model.nv]),
    )
    require_positive_definite(mech, model, record, cfg.mechanism.characteristic_length)
    return record


def schur_complement(h: Matrix, k: int) -> Matrix:
    """H_aa - H_ab H_bb^+ H_ba of the symmetric positive semi-definite ``h``, a = the first ``k`` coordinates.

    The pseudo-inverse drops eigenvalues of H_bb below :data:`INERTIA_TOLERANCE` times
    the largest |eigenvalue| of ``h`` (idle freedoms without inertia, massless legs).
    """
    a, b, c = h[:k, :k], h[:k, k:], h[k:, k:]
    if c.shape[0] == 0:
        return 0.5 * (a + a.T)
    values, vectors = np.linalg.eigh(c)
    scale = max(float(np.abs(np.linalg.eigvalsh(h)).max()), 1e-300)
    keep = values > INERTIA_TOLERANCE * scale
    projected = b @ vectors[:, keep]
    out = a - (projected / values[keep]) @ projected.T
    return 0.5 * (out + out.T)


def idle_response(h: Matrix, k: int) -> Matrix:
    """-H_bb^+ H_ba: the coordinates b per unit of the first ``k`` at least kinetic energy (the pseudo-inverse of :func:`schur_complement`)."""
    b, c = h[:k, k:], h[k:, k:]
    if c.shape[0] == 0:
        return np.zeros((0, k))
    values, vectors = np.linalg.eigh(c)
    scale = max(float(np.abs(np.linalg.eigvalsh(h)).max()), 1e-300)
    keep = values > INERTIA_TOLERANCE * scale
    return np.asarray(-(vectors[:, keep] / values[keep]) @ (vectors[:, keep].T @ b.T), dtype=np.float64)


def require_positive_definite(mech: Mechanism, model: pin.Model, record: MassMatrix, length: float) -> None:
    """Refuse an M_x that is not positive definite, naming the platform links without mass or inertia."""
    scale = np.concatenate([np.ones(3), np.full(3, 1.0 / length)])
    values = np.linalg.eigvalsh(record.matrix * np.outer(scale, scale))
    if values.size and values[-1] > 0.0 and values[0] > INERTIA_TOLERANCE * values[-1]:
        return
    joint = model.frames[mech.platform_frame_id].parentJoint
    inertia = model.inertias[joint]
    links = [f.name for f in model.frames if f.type == pin.FrameType.BODY and f.parentJoint == joint]
    moments = np.linalg.eigvalsh(inertia.inertia) if inertia.mass > 0.0 else np.zeros(3)
    missing = "mass" if inertia.mass <= 0.0 else "rotational inertia"
    raise SingularConfigurationError(
        f"{mech.name}: the mass matrix M_x is not positive definite (scaled eigenvalues {values[0]:.3g} to {values[-1]:.3g}): "
        f"links {', '.join(links)} carry no {missing} (mass {inertia.mass:.4g} kg, principal moments "
        f"{', '.join(f'{v:.3g}' for v in moments)} kg m^2) and the legs ({record.leg_mass:.4g} kg) do not make up for it; "
        "give the platform link an <inertial> or carry a payload (--payload m,cx,cy,cz,Ixx,Iyy,Izz,...)"
    )


def _null_space(matrix: Matrix) -> Matrix:
    """Orthonormal columns spanning the null space of ``matrix``."""
    _, singular, vt = np.linalg.svd(matrix)
    largest = float(singular[0]) if singular.size else 0.0
    rank = int((singular > RANK_TOLERANCE * largest).sum()) if largest > 0.0 else 0
    return np.ascontiguousarray(vt[rank:].T)


def _virtual_stretch_columns(mech: Mechanism, cfg: Configuration, rows: int) -> Matrix:
    """One column per leg of constant length: its unit axis s_i in its closure's first three rows."""
    starts, row = [], 0
    for cm in mech.constraint_models:
        starts.append(row)
        row += 6 if cm.type == pin.ContactType.CONTACT_6D else 3
    columns = []
    for limb, kin in zip(mech.limbs, cfg.limbs, strict=True):
        if limb.actuated or limb.type not in TWO_FORCE_TYPES:
            continue
        if limb.closure_index is None or not limb.spherical_closure:
            raise InvalidInputError(
                f"{mech.name}: limb {limb.name} ({limb.type}) has a constant length and its platform joint in the tree; "
                "its elastic stretch has no coordinate (give it a prismatic joint, or close it with a spherical closure)"
            )
        axis = kin.platform_point - kin.base_point
        column = np.zeros(rows)
        column[starts[limb.closure_index] : starts[limb.closure_index] + 3] = axis / np.linalg.norm(axis)
        columns.append(column)
    return np.array(columns).T if columns else np.zeros((rows, 0))


def _limb_mass(model: pin.Model, limb: Limb) -> LimbMass:
    """The masses of a limb's bodies before and after its stretch coordinate."""
    joints = limb.joint_ids
    split = joints.index(limb.actuated_joint_id) if limb.actuated_joint_id is not None else len(joints)
    turning = sum(model.inertias[j].mass for j in joints[:split])
    sliding = sum(model.inertias[j].mass for j in joints[split:] if not limb.carries_platform or j != joints[-1])
    return LimbMass(limb.name, float(turning), float(sliding), limb.actuated_joint_id is None)
