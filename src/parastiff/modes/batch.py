"""The natural frequencies of N poses without a Python loop per pose (and without Pinocchio in the loop).

``frequencies_many(mech, poses, payload=None)`` builds the same M_x as
:mod:`.mass_matrix`, from the same URDF inertials, with the kinematics of the legs
as arrays over the poses:

- K for every pose from :func:`parastiff.batch.analyze_many` (two-force legs);
- every leg's joint coordinates from the closed form (the base joint's two angles by
  subproblem 2, an S joint's spin at zero, the prismatic one the change of length:
  the same q as the single-pose path); the legs' joints as products of exponentials
  of their home screws (axes and points read once from Pinocchio at q = 0);
- each body's spatial inertia carried from home by its placement, and its velocity
  as a linear map of the leg's joint rates z: T_leg = z^T M_z z / 2;
- the leg's reflected mass at its platform joint, v_B = J_B z (a constant-length leg
  gets the virtual stretch column s, massless): M_B = the Schur complement of M_z in
  the coordinates (v_B, the idle freedoms of J_B's null space), the same
  condensation as the single-pose path's, leg by leg (the legs' idle freedoms are
  independent, so the global Schur complement is the sum of the legs');
- M_x = M_platform(R) + sum_i G_i^T M_B,i G_i with G_i = [I, -[b_i]x] (v_B = v + w x b_i).

Then K phi = omega^2 M_x phi for the stack (:func:`parastiff.stiffness_matrix.modal.generalized_modes`).
Limits: a floating platform, two-force legs, loops the closed form closes (every
built-in model but the hanging one); K unloaded (a payload adds its mass).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, fields, replace
from functools import cached_property
from typing import TYPE_CHECKING, Any

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike, NDArray

from ..batch.analyze import analyze_many
from ..batch.kernels import numba_backend
from ..batch.kernels.rotations import rpy_matrices
from ..batch.kernels.status import OK, SINGULAR
from ..batch.results import StiffnessBatchResult
from ..conventions import TWO_FORCE_TYPES
from ..errors import InvalidInputError, renamed_names
from ..readonly import freeze, read_only
from ..spatial import cross
from .mass_matrix import INERTIA_TOLERANCE
from .modal import frequencies_hz, generalized_modes

if TYPE_CHECKING:
    from ..batch.two_axis import TwoAxisSolver
    from ..kinematics.mechanism import Mechanism
    from ..payload import Payload

Array = NDArray[np.float64]


@dataclass(frozen=True)
class LegChain:
    """One leg's joints and bodies at the home configuration (world axes, SI).

    Attributes:
        revolute: per joint, True for revolute, False for prismatic.
        axes: unit axis (revolute) or direction (prismatic) of each joint (m x 3).
        points: a point of each revolute axis (m x 3) [m].
        source: where each joint's coordinate comes from: 0 the closed form's first
            angle, 1 its second, 2 the change of length, 3 zero (an S joint's spin).
        masses, centres, inertias: each joint's body: mass [kg], centre of mass [m],
            inertia about it [kg m^2] (m, m x 3, m x 3 x 3).
        virtual_stretch: a constant-length leg (its stretch a massless extra coordinate).

    """

    revolute: NDArray[np.bool_]
    axes: Array
    points: Array
    source: NDArray[np.intp]
    masses: Array
    centres: Array
    inertias: Array
    virtual_stretch: bool


@dataclass(frozen=True)
class BatchInertia:
    """What the batched M_x needs of a mechanism, read once from its Pinocchio model.

    Attributes:
        legs: one :class:`LegChain` per limb, in limb order.
        platform_mass, platform_centre, platform_inertia: the platform body in the
            platform frame [kg, m, kg m^2 about its centre of mass].
        solver: subproblem 2 of the legs' base joints (the closed form's).
        home_lengths: |A_i B_i| at q = 0 [m].
        base_points, local_points: A_i in the base frame and B_i in the platform frame (n x 3) [m].
        home_directions: the unit A_i -> B_i at home (n x 3).

    """

    legs: tuple[LegChain, ...]
    platform_mass: float
    platform_centre: Array
    platform_inertia: Array
    solver: TwoAxisSolver
    home_lengths: Array
    base_points: Array
    local_points: Array
    home_directions: Array

    @cached_property
    def platform_moments(self) -> tuple[float, Array, Array]:
        """The platform body's mass [kg], first moment m c [kg m] and second moment about P [kg m^2], platform frame (read-only)."""
        first = self.platform_mass * self.platform_centre
        skew = _skew(self.platform_centre[None])[0]
        second = np.array(self.platform_inertia) + self.platform_mass * skew.T @ skew
        return float(self.platform_mass), read_only(first), read_only(second)

    @cached_property
    def kernel_tables(self) -> tuple[Any, ...] | None:
        """The legs as :func:`parastiff.batch.kernels.compiled_modes.frequencies` takes them, or None for a leg it does not.

        (base points, platform points, home lengths, the solver's projections, polynomial,
        gamma factor and home branch, the chain table, joint counts, virtual-stretch flags, and
        the closed form of the legs that have one: :mod:`.axisymmetric_legs`).
        """
        from ..batch.kernels.compiled_modes import JOINT_COLUMNS, MAX_JOINTS
        from .axisymmetric_legs import closed_form_table

        n = len(self.legs)
        chains = np.zeros((n, MAX_JOINTS, JOINT_COLUMNS))
        counts = np.zeros(n, dtype=np.int64)
        for i, leg in enumerate(self.legs):
            m = len(leg.revolute)
            if m + leg.virtual_stretch not in (3, 4):
                return None
            counts[i] = m
            for k in range(m):
                chains[i, k] = np.concatenate(
                    [
                        [float(leg.revolute[k])],
                        leg.axes[k],
                        leg.points[k],
                        [float(leg.source[k]), leg.masses[k]],
                        leg.centres[k],
                        leg.inertias[k].ravel(),
                    ]
                )
        solver = self.solver
        return tuple(
            np.ascontiguousarray(a)
            for a in (
                self.base_points, self.local_points, self.home_lengths, solver.projections, solver.polynomial,
                solver.gamma_factor, solver.home_branch, chains, counts,
                np.array([leg.virtual_stretch for leg in self.legs], dtype=np.bool_),
                closed_form_table(self.legs, self.base_points, self.home_directions, self.home_lengths),
            )
        )  # fmt: skip

    @classmethod
    def of(cls, mech: Mechanism) -> BatchInertia:
        """Read the legs' screws and inertials at q = 0.

        Raises:
            InvalidInputError: the platform hangs from a limb, or a limb is not a two-force leg closed by a spherical closure.

        """
        if mech.free_flyer_id is None:
            raise InvalidInputError(
                f"{mech.name}: frequencies_many needs a platform on a floating joint; this one hangs from a limb "
                "(use mech.at(pose).modes() per pose)"
            )
        model = mech.model
        data = model.createData()
        q0 = pin.neutral(model)
        pin.computeJointJacobians(model, data, q0)
        start = mech.closed_form
        legs = []
        for i, limb in enumerate(mech.limbs):
            if limb.type not in TWO_FORCE_TYPES or not limb.spherical_closure or limb.flexure:
                raise InvalidInputError(
                    f"{mech.name}: frequencies_many needs two-force legs closed by spherical joints; limb {limb.name} "
                    f"is {limb.type} (use mech.at(pose).modes() per pose)"
                )
            legs.append(_leg_chain(model, data, limb.joint_ids, start, i, limb.actuated_joint_id is None))
        ff = mech.free_flyer_id
        frame = model.frames[mech.platform_frame_id]
        body = frame.placement.actInv(model.inertias[ff]) if frame.parentJoint == ff else pin.Inertia.Zero()
        return cls(
            legs=tuple(legs),
            platform_mass=float(body.mass),
            platform_centre=np.array(body.lever),
            platform_inertia=np.array(body.inertia),
            solver=start.solver,
            home_lengths=np.array(start.home_lengths),
            base_points=np.array(start.base_points, dtype=np.float64),
            local_points=np.array(start.local_points, dtype=np.float64),
            home_directions=_home_directions(mech),
        )


def _home_directions(mech: Mechanism) -> Array:
    """The unit A_i -> B_i at the record's home pose (n x 3)."""
    record = mech.batch_geometry
    home = np.asarray(record.home_pose, dtype=np.float64)
    tips = home[:3] + np.asarray(record.platform_points) @ rpy_matrices(np.ascontiguousarray(home[None, 3:]))[0].T
    legs = tips - np.asarray(record.base_points)
    return legs / np.linalg.norm(legs, axis=1)[:, None]


def _leg_chain(model: pin.Model, data: pin.Data, joints: tuple[int, ...], start: Any, row: int, virtual: bool) -> LegChain:
    revolute, axes, points, source, masses, centres, inertias = [], [], [], [], [], [], []
    for j in joints:
        twist = data.J[:, model.joints[j].idx_v]
        w = twist[3:]
        is_revolute = bool(np.linalg.norm(w) > 0.5)
        revolute.append(is_revolute)
        axes.append(w if is_revolute else twist[:3])
        points.append(np.cross(w, twist[:3]) if is_revolute else np.zeros(3))  # v_O = c x w: c = w x v_O (|w| = 1)
        iq = model.joints[j].idx_q
        if iq == start.q_index1[row]:
            source.append(0)
        elif iq == start.q_index2[row]:
            source.append(1)
        elif not is_revolute:
            source.append(2)
        else:
            source.append(3)
        body = data.oMi[j].act(model.inertias[j])
        masses.append(float(body.mass))
        centres.append(np.array(body.lever))
        inertias.append(np.array(body.inertia))
    return LegChain(
        np.array(revolute), np.array(axes), np.array(points), np.array(source, dtype=np.intp),
        np.array(masses), np.array(centres), np.array(inertias), virtual,
    )  # fmt: skip


@dataclass(frozen=True, eq=False)
class FrequencyBatchResult:
    """The natural frequencies of N poses (SI).

    Attributes:
        poses: the N x 6 poses, solved coordinates filled in [m, rad].
        status: N codes of :mod:`parastiff.batch.kernels.status` (0 ok, 1 unreachable, 2 singular K).
        frequencies: N x 6 [Hz], ascending; NaN where status is not ok.
        mass_matrices: M_x, N x 6 x 6 (base axes, about the platform reference point); NaN where unreachable.
        stiffness_matrices: the unloaded K the frequencies come from, N x 6 x 6 [SI]; NaN where unreachable.

    """

    poses: Array
    status: NDArray[np.int8]
    frequencies: Array
    mass_matrices: Array
    stiffness_matrices: Array | None = None

    @property
    def ok(self) -> NDArray[np.bool_]:
        """Poses analysed (status OK)."""
        return self.status == OK

    @property
    def first(self) -> Array:
        """f1 [Hz] of every pose (NaN where status is not ok)."""
        return self.frequencies[:, 0]

    def __len__(self) -> int:
        """Number of poses."""
        return int(self.status.shape[0])


def frequencies_many(
    mech: Mechanism,
    poses: ArrayLike,
    payload: Payload | None = None,
    *,
    solve: Sequence[str] | None = None,
    backend: str = "auto",
) -> FrequencyBatchResult:
    """The six natural frequencies [Hz] of N poses (N x 6 ``[x, y, z, roll, pitch, yaw]`` [m, rad]) with ``payload``.

    Agrees with ``mech.at(pose).modes(payload=payload)`` to rounding (tests: 1e-10). ``solve``
    and ``backend`` are :func:`parastiff.batch.analyze_many`'s.

    Raises:
        InvalidInputError: bad poses, a hanging platform, or limbs that are not two-force legs.
        SingularConfigurationError: never; a pose whose M_x is not positive definite has status singular.

    """
    _ = mech.batch_inertia  # legs the batch does not take are refused before any pose is analysed
    stiff = analyze_many(mech, poses, np.zeros(6), stiffness=True, solve=solve, backend=backend)
    return frequencies_of_batch(mech, stiff, payload, backend=backend)


def frequencies_of_batch(
    mech: Mechanism, stiff: StiffnessBatchResult, payload: Payload | None = None, *, backend: str = "auto"
) -> FrequencyBatchResult:
    """:func:`frequencies_many` of the poses of ``stiff``, a batch of ``mech``'s own record with its K (``stiffness=True``).

    For a caller that has the batch already (a design's evaluation): its statuses and K are
    those :func:`frequencies_many` computes (neither depends on the batch's wrench).

    Raises:
        InvalidInputError: a batch without K, or legs that are not two-force legs.

    """
    inertia = mech.batch_inertia
    stiffness = stiff.stiffness_matrix
    if stiffness is None:
        raise InvalidInputError("frequencies_of_batch needs the batch's stiffness matrices (analyze_many(..., stiffness=True))")
    status = np.array(stiff.status)
    good = np.flatnonzero(status == OK)
    n = len(status)
    if good.size and backend != "numpy" and numba_backend.available() and inertia.kernel_tables is not None:
        from ..batch.kernels.compiled_modes import frequencies as compiled

        every = good.size == n
        omega_squared, m_x, singular = compiled(_reachable_inputs(mech, stiff.poses, stiffness, good, n, payload), good.size)
        if every:
            masses = m_x
        else:
            masses = np.full((n, 6, 6), np.nan)
            masses[good] = m_x
        if every and not singular.any():  # omega^2 is NaN exactly where a pose is singular
            frequencies = frequencies_hz(omega_squared)
        else:
            status[good[singular]] = SINGULAR
            frequencies = np.full((n, 6), np.nan)
            frequencies[good[~singular]] = frequencies_hz(omega_squared[~singular])
        return _frequency_result(stiff.poses, stiffness, status, frequencies, masses)
    frequencies = np.full((n, 6), np.nan)
    masses = np.full((n, 6, 6), np.nan)
    if good.size:
        m_x = batch_mass_matrices(mech, inertia, np.asarray(stiff.poses)[good], payload)
        masses[good] = m_x
        scale = np.concatenate([np.ones(3), np.full(3, 1.0 / mech.characteristic_length)])
        lowest = np.linalg.eigvalsh(m_x * np.outer(scale, scale))
        regular = lowest[:, 0] > INERTIA_TOLERANCE * lowest[:, -1]
        status[good[~regular]] = SINGULAR
        keep = good[regular]
        if keep.size:
            omega_squared, _ = generalized_modes(np.asarray(stiffness)[keep], masses[keep], canonical=False)  # frequencies only
            frequencies[keep] = frequencies_hz(omega_squared)
    return _frequency_result(stiff.poses, stiffness, status, frequencies, masses)


def first_frequencies_of_batch(
    mech: Mechanism, stiff: StiffnessBatchResult, payload: Payload | None = None, *, backend: str = "auto"
) -> tuple[Array, NDArray[np.int8]]:
    """f1 [Hz] (N; NaN where the status is not ok) and the N statuses of :func:`frequencies_of_batch`, f1 alone.

    Compiled, the smallest omega^2 comes by Laguerre's iteration instead of all six by QL
    (:func:`parastiff.batch.kernels.compiled_indices.tridiagonal_lowest`; the two agree to
    rounding: tests); the numpy path is :func:`frequencies_of_batch`'s.
    """
    inertia = mech.batch_inertia
    status = np.array(stiff.status)
    stiffness = stiff.stiffness_matrix
    if stiffness is None or backend == "numpy" or not numba_backend.available() or inertia.kernel_tables is None:
        result = frequencies_of_batch(mech, stiff, payload, backend=backend)
        return np.asarray(result.frequencies[:, 0]), np.asarray(result.status)
    from ..batch.kernels.compiled_modes import frequencies

    reachable = status == OK
    if reachable.all() and reachable.size:  # the common case: no rows to pick out and scatter back
        omega_squared, _, singular = frequencies(compiled_inputs(mech, stiff.poses, stiffness, payload), len(status), True)
        status[singular] = SINGULAR
        return frequencies_hz(omega_squared[:, 0]), status  # NaN where singular
    good = np.flatnonzero(reachable)
    first = np.full(len(status), np.nan)
    if good.size:
        inputs = _reachable_inputs(mech, stiff.poses, stiffness, good, len(status), payload)
        omega_squared, _, singular = frequencies(inputs, good.size, True)
        status[good[singular]] = SINGULAR
        first[good] = frequencies_hz(omega_squared[:, 0])  # NaN where singular
    return first, status


def _frequency_result(poses: Array, stiffness: Array, status: NDArray[np.int8], frequencies: Array, masses: Array) -> FrequencyBatchResult:
    for owned in (frequencies, masses):  # made here: frozen as they are, not copied
        owned.setflags(write=False)
    return FrequencyBatchResult(read_only(poses), freeze(status), read_only(frequencies), read_only(masses), read_only(stiffness))


def _reachable_inputs(
    mech: Mechanism, poses: Array, stiffness: Array, good: NDArray[np.intp], n: int, payload: Payload | None
) -> tuple[Any, ...]:
    """:func:`compiled_inputs` of the ``good`` rows of ``n`` poses and their K (no copies when every pose is good, the common case)."""
    if good.size == n:
        return compiled_inputs(mech, poses, stiffness, payload)
    return compiled_inputs(mech, np.asarray(poses)[good], np.asarray(stiffness)[good], payload)


def compiled_inputs(
    mech: Mechanism, poses: ArrayLike, stiffness: ArrayLike, payload: Payload | None = None, *, closed_forms: bool = True
) -> tuple[Any, ...]:
    """What :func:`parastiff.batch.kernels.compiled_modes.frequencies` takes for reachable, completed ``poses`` (N x 6) and their K.

    ``closed_forms``: the legs that have one take their reflected mass from
    :mod:`.axisymmetric_legs` (False: every leg by its chain, the general path, as a check).
    """
    inertia = mech.batch_inertia
    tables = inertia.kernel_tables
    assert tables is not None
    if not closed_forms:
        tables = (*tables[:-1], np.zeros_like(tables[-1]))
    mass, first, second = _platform_moments(inertia, payload)
    return (
        np.ascontiguousarray(poses, dtype=np.float64),
        np.ascontiguousarray(stiffness, dtype=np.float64),
        *tables,
        mass,
        np.array(first, dtype=np.float64),  # writable copies: numba compiles read-only arrays as another type
        np.array(second, dtype=np.float64),
        float(mech.characteristic_length),
    )


def batch_mass_matrices(mech: Mechanism, inertia: BatchInertia, poses: Array, payload: Payload | None) -> Array:
    """M_x (N x 6 x 6) at completed, reachable ``poses`` (N x 6)."""
    n_pose = poses.shape[0]
    rotation = rpy_matrices(poses[:, 3:])
    position = poses[:, :3]
    start = mech.closed_form
    tips = position[:, None, :] + np.einsum("nij,lj->nli", rotation, start.local_points)  # N x n x 3
    legs = tips - start.base_points[None]
    lengths = np.sqrt((legs * legs).sum(axis=2))
    axes = legs / lengths[:, :, None]
    n_limb = len(inertia.legs)
    tiled = _tile(inertia.solver, n_pose)
    t1, t2, _ = tiled.solve(axes.reshape(-1, 3))
    angles = np.stack([t1.reshape(n_pose, n_limb), t2.reshape(n_pose, n_limb), lengths - inertia.home_lengths], axis=2)
    total = _platform_inertia(inertia, rotation, payload)
    for i, leg in enumerate(inertia.legs):
        reflected = _reflected_leg_mass(leg, angles[:, i], tips[:, i], axes[:, i])  # N x 3 x 3
        g = np.zeros((n_pose, 3, 6))
        g[:, :, :3] = np.eye(3)
        g[:, :, 3:] = -_skew(tips[:, i] - position)
        total += np.swapaxes(g, 1, 2) @ reflected @ g
    return 0.5 * (total + np.swapaxes(total, 1, 2))


def _tile(solver: TwoAxisSolver, times: int) -> TwoAxisSolver:
    """The solver's per-limb rows repeated for ``times`` poses (pose-major)."""
    return replace(
        solver, **{f.name: np.tile(getattr(solver, f.name), (times,) + (1,) * (getattr(solver, f.name).ndim - 1)) for f in fields(solver)}
    )


def _platform_moments(inertia: BatchInertia, payload: Payload | None) -> tuple[float, Array, Array]:
    """The platform's (and payload's) mass [kg], first moment m c [kg m] and second moment about P [kg m^2], platform frame."""
    mass, first, second = inertia.platform_moments
    if payload is not None:
        c = np.asarray(payload.centre_of_mass)
        sc = _skew(c[None])[0]
        mass, first, second = mass + payload.mass, first + payload.mass * c, second + np.asarray(payload.inertia) + payload.mass * sc.T @ sc
    return float(mass), first, second


def _platform_inertia(inertia: BatchInertia, rotation: Array, payload: Payload | None) -> Array:
    """The platform body's (and payload's) spatial inertia about P in base axes (N x 6 x 6)."""
    mass, first, second = _platform_moments(inertia, payload)
    h = rotation @ first  # N x 3: m c in base axes
    out = np.zeros((rotation.shape[0], 6, 6))
    out[:, :3, :3] = mass * np.eye(3)
    out[:, :3, 3:] = -_skew(h)
    out[:, 3:, :3] = _skew(h)
    out[:, 3:, 3:] = rotation @ second @ np.swapaxes(rotation, 1, 2)
    return out


def _reflected_leg_mass(leg: LegChain, angles: Array, tip: Array, axis: Array) -> Array:
    """M_B (N x 3 x 3): the leg's kinetic energy (v_B^T M_B v_B / 2) with its idle freedoms condensed."""
    n_pose, m = angles.shape[0], len(leg.revolute)
    columns = m + (1 if leg.virtual_stretch else 0)
    rot = np.broadcast_to(np.eye(3), (n_pose, 3, 3)).copy()
    shift = np.zeros((n_pose, 3))
    w_cols, v_cols = [], []  # per joint, its spatial axis: w (N x 3) and a point or direction
    j_omega = np.zeros((n_pose, 3, columns))
    j_tip = np.zeros((n_pose, 3, columns))
    m_z = np.zeros((n_pose, columns, columns))
    for k in range(m):
        value = np.zeros(n_pose) if leg.source[k] == 3 else angles[:, leg.source[k]]
        if leg.revolute[k]:
            w = rot @ leg.axes[k]
            point = (rot @ leg.points[k]) + shift
            w_cols.append(w)
            v_cols.append(point)
            turn = _rodrigues(leg.axes[k], value)
            # x -> R (c + E (x - c)) + t: R' = R E, t' = t + R (c - E c)
            turned = rot @ turn
            shift = shift + rot @ leg.points[k] - turned @ leg.points[k]
            rot = turned
            j_omega[:, :, k] = w
            j_tip[:, :, k] = cross(w, tip - point)
        else:
            u = rot @ leg.axes[k]
            w_cols.append(np.zeros((n_pose, 3)))
            v_cols.append(u)
            shift = shift + u * value[:, None]
            j_tip[:, :, k] = u
        centre = rot @ leg.centres[k] + shift
        j_v = np.zeros((n_pose, 3, columns))
        for c in range(k + 1):
            j_v[:, :, c] = cross(w_cols[c], centre - v_cols[c]) if leg.revolute[c] else v_cols[c]
        body = rot @ leg.inertias[k] @ np.swapaxes(rot, 1, 2)
        jw = j_omega.copy()
        jw[:, :, k + 1 :] = 0.0
        m_z += leg.masses[k] * np.swapaxes(j_v, 1, 2) @ j_v + np.swapaxes(jw, 1, 2) @ body @ jw
    if leg.virtual_stretch:
        j_tip[:, :, m] = axis
    u, singular, vt = np.linalg.svd(j_tip)
    particular = np.swapaxes(vt[:, :3], 1, 2) / singular[:, None, :] @ np.swapaxes(u, 1, 2)  # columns x 3
    basis = np.concatenate([particular, np.swapaxes(vt[:, 3:], 1, 2)], axis=2)
    h = np.swapaxes(basis, 1, 2) @ m_z @ basis
    h = 0.5 * (h + np.swapaxes(h, 1, 2))
    if columns == 3:
        return h
    values, vectors = np.linalg.eigh(h[:, 3:, 3:])
    scale = np.maximum(np.abs(np.linalg.eigvalsh(h)).max(axis=1), 1e-300)
    keep = values > INERTIA_TOLERANCE * scale[:, None]
    inverse = np.where(keep, 1.0 / np.where(keep, values, 1.0), 0.0)
    projected = h[:, :3, 3:] @ vectors
    return h[:, :3, :3] - (projected * inverse[:, None, :]) @ np.swapaxes(projected, 1, 2)


def _rodrigues(axis: Array, angle: Array) -> Array:
    """exp([a]x t) for one unit axis and N angles (N x 3 x 3)."""
    k = _skew(axis[None])[0]
    s, c = np.sin(angle)[:, None, None], np.cos(angle)[:, None, None]
    return np.eye(3) + s * k + (1.0 - c) * (k @ k)


def _skew(v: Array) -> Array:
    """[v]x of N vectors (N x 3 x 3)."""
    out = np.zeros(v.shape[:-1] + (3, 3))
    out[..., 0, 1], out[..., 0, 2], out[..., 1, 2] = -v[..., 2], v[..., 1], -v[..., 0]
    out[..., 1, 0], out[..., 2, 0], out[..., 2, 1] = v[..., 2], -v[..., 1], v[..., 0]
    return out


if not TYPE_CHECKING:  # the old names, for one release
    __getattr__ = renamed_names(__name__, {"FrequencyBatch": "FrequencyBatchResult"}, globals())
