"""A closed-loop configuration: joint coordinates, frames, limb Jacobians, wrench systems."""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING, Any

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike, NDArray

from ..conventions import MAX_CONDITION
from ..errors import InvalidInputError, SingularConfigurationError, UnknownNameError
from ..readonly import freeze
from ..screws import normalise_line_wrenches, spherical_joint_twists, split_wrench_batch, twist_rank
from ..spatial import Pose, cross
from ..stiffness import LimbSet, StiffnessResult, analyze_limb_sets, limb_compliances, stiffness_matrix
from ..stiffness.assembly import unloaded_result
from ..stiffness.reference_point import PLATFORM_REFERENCE_POINT, ReferencePoint, move_result, move_wrench
from ..validation import finite_vector
from .closure_gap import closure_gaps
from .flexure_limbs import flexure_limb_sets
from .general_limbs import general_limb_set, scale_on_actuator
from .joints import JointAxis, joint_axis
from .limb_batch import LimbBatch

if TYPE_CHECKING:
    from ..loads.pose import LoadCurve, LoadedResult
    from ..modes.mass_matrix import MassMatrix
    from ..modes.pose import ModesResult
    from ..payload import Payload
    from .limb import Limb
    from .mechanism import Mechanism

Matrix = NDArray[np.float64]

_PLACEMENT_ORDER = np.array([[4, 5, 6, 1], [7, 8, 9, 2], [10, 11, 12, 3]])
"""Where [R | p] (3 x 4) sits in the pose features (1, p, R)."""

GIMBAL_LOCK_TOLERANCE = 1e-6
"""Smallest |det(w1, w2, w3)| of the unit axes of an S joint accepted."""


@dataclass(frozen=True)
class LimbKinematics:
    """One limb at a configuration, in base-frame axes about the platform reference point.

    Attributes:
        base_point: A [m].
        platform_point: B [m].
        twists: 6 x m twists the limb allows the platform, (v; w): its joints, then
            the three rotations of its spherical closure.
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


@dataclass(frozen=True)
class _BatchKinematics:
    """Wrench systems of one :class:`LimbBatch` (stacked, g limbs), computed from the joint twists."""

    batch: LimbBatch
    base_points: Matrix  # g x 3
    platform_points: Matrix  # g x 3
    twists: Matrix  # g x 6 x m
    constraint: Matrix  # g x 6 x c
    actuation: Matrix  # g x 6 x a
    rod_starts: Matrix | None = None  # g x 3: where the rod of a crank-driven leg starts (else None)

    @property
    def wrench_systems(self) -> Matrix:
        return np.concatenate([self.constraint, self.actuation], axis=2)


class Configuration:
    """A mechanism with all its loops closed at one platform pose.

    Making one runs Pinocchio's forward kinematics once at ``q``
    (``forwardKinematics``) and places and reads the frames it needs once
    (``updateFramePlacement``): the platform reference frame and every limb's
    platform joint centre (the other frames of ``mechanism.data`` are left as they
    were). The wrench systems
    follow from those arrays: in closed form, (s_i; b_i x s_i), for the limbs whose
    joints make them two-force members (US, UPS, SS, SPS), and as the reciprocal
    screws of the joint twists otherwise (:attr:`limbs`, which every limb type has
    and the tests compare with the closed form). The joint twists come from one
    ``computeJointJacobians`` pass, run when something first needs them.

    Attributes:
        mechanism: the :class:`~parastiff.Mechanism`.
        q: Pinocchio joint coordinates (read-only).
        pose: the platform pose.
        reference_point: the platform reference point in the base frame [m].

    """

    def __init__(self, mechanism: Mechanism, q: ArrayLike, pose: Pose, *, copy: bool = True) -> None:
        """Close the configuration of joint coordinates ``q``; ``copy=False`` takes a new float64 ``q`` nobody else holds as it is."""
        self.mechanism = mechanism
        q_array = freeze(np.array(q, dtype=np.float64, copy=True) if copy else q)  # type: ignore[arg-type]
        self.q = q_array
        self.pose = pose
        model, data = mechanism.model, mechanism.data
        pin.forwardKinematics(model, data, q_array)
        place = pin.updateFramePlacement
        platform = place(model, data, mechanism.platform_frame_id).homogeneous  # a new 4 x 4 array
        self.reference_point = platform[:3, 3]
        self._platform_axes = platform[:3, :3]
        self._platform_placement = platform[:3] if mechanism.free_flyer_id is None else None
        self._platform_points = freeze(np.array([place(model, data, i).translation for i in mechanism.end_frame_ids]))
        rods = mechanism.rod_start_frames
        self._rod_starts = {i: place(model, data, frame).translation.copy() for i, frame in rods} if rods else None

    def pose_gap(self, targets: Matrix, features: Matrix) -> float:
        """Largest gap [m] between the limbs' platform joint centres and ``targets`` (n x 3).

        For a floating platform this is every closure's residual (the platform frame is
        placed exactly); for a platform hanging from a limb it also measures how far
        the platform's pose is from the wanted one, ``features`` = (1, p, R)
        (:func:`~parastiff.spatial.pose_features`).
        """
        gap = float(np.abs(self._platform_points - targets).max())
        if self._platform_placement is not None:
            placement = (self._platform_placement - features.take(_PLACEMENT_ORDER)).ravel().tolist()
            gap = max(gap, max(placement), -min(placement))  # twelve numbers: lists cost less than numpy's abs and max
        return gap

    def frame_placement(self, frame: str) -> pin.SE3:
        """Placement of a Pinocchio frame (a URDF link or joint name) in the base frame."""
        model = self.mechanism.model
        if not model.existFrame(frame):
            raise UnknownNameError("frame", frame, [f.name for f in model.frames])
        data = model.createData()
        pin.framesForwardKinematics(model, data, self.q)
        return data.oMf[model.getFrameId(frame)].copy()

    @cached_property
    def _joint_twists_at_origin(self) -> Matrix:
        """(v_O; w) of every joint at ``q``, about the base origin (6 x nv), from one Jacobian pass."""
        mech = self.mechanism
        pin.computeJointJacobians(mech.model, mech.data, self.q)
        return mech.data.J.copy()

    @cached_property
    def _joint_twists(self) -> Matrix:
        """Every joint's twist about the platform reference point P: v_P = v_O + w x P (6 x nv)."""
        twists = self._joint_twists_at_origin.copy()
        twists[:3] += cross(twists[3:].T, self.reference_point).T
        return twists

    def joint_axes(self, limb: Limb) -> tuple[JointAxis, ...]:
        """The lines of the limb's joints at ``q`` (base frame): direction and a point of each, base end first."""
        model = self.mechanism.model
        data = model.createData()
        pin.forwardKinematics(model, data, self.q)
        return tuple(joint_axis(model, data, j) for j in limb.joint_ids)

    def limb_jacobian(self, limb: Limb) -> Matrix:
        """Twist Jacobian (6 x n_joints) of the limb's platform joint centre B with respect to its own joints.

        Base-frame axes, reference point moved to the platform reference point.
        """
        model = self.mechanism.model
        columns = [model.joints[j].idx_v for j in limb.joint_ids]
        return self._joint_twists[:, columns].copy()

    @cached_property
    def _batches(self) -> tuple[_BatchKinematics, ...]:
        mech = self.mechanism
        p = self.reference_point
        self._check_gimbal_lock()
        out = []
        for batch in mech.limb_batches:
            jac = self._joint_twists[:, batch.velocity_columns].transpose(1, 0, 2)
            b = self._platform_points[list(batch.indices)]
            a = batch.base_points
            twists = np.concatenate([jac, spherical_joint_twists(b, p)], axis=2) if batch.closed else jac
            constraint, actuation, regular = split_wrench_batch(twists, batch.actuated_column)
            if not regular.all():
                bad = [n for n, ok in zip(batch.names, regular, strict=True) if not ok]
                raise SingularConfigurationError(
                    f"limbs {', '.join(bad)}: the wrench system changes at this pose (a singularity of the limb)", limbs=bad
                )
            axis = b - a
            rod_starts = None
            if batch.limbs[0].revolute_actuator:  # a crank: tension along its rod
                assert self._rod_starts is not None
                rod_starts = np.array([self._rod_starts[i] for i in batch.indices])
                axis = b - rod_starts
            if batch.general:  # the actuation wrench of a unit actuator force (or torque): w . t_a = 1
                if actuation.shape[2] == 1 and batch.actuated_column is not None:
                    actuation = scale_on_actuator(actuation[:, :, 0], twists[:, :, batch.actuated_column], axis)[:, :, None]
            else:
                if constraint.shape[2] == 1:
                    constraint = normalise_line_wrenches(constraint[:, :, 0], axis)[:, :, None]
                if actuation.shape[2] == 1:
                    actuation = normalise_line_wrenches(actuation[:, :, 0], axis)[:, :, None]
            out.append(_BatchKinematics(batch, a, b, twists, constraint, actuation, rod_starts))
        return tuple(out)

    @cached_property
    def limbs(self) -> tuple[LimbKinematics, ...]:
        """Every limb's kinematics and wrench systems at this configuration, from its joint twists.

        Raises:
            SingularConfigurationError: a U or S joint modelled by revolute joints is
                at gimbal lock, or a limb's wrench system changes (limb singularity).

        """
        found: dict[int, LimbKinematics] = {}
        for bk in self._batches:
            for g, i in enumerate(bk.batch.indices):
                found[i] = LimbKinematics(bk.base_points[g], bk.platform_points[g], bk.twists[g], bk.constraint[g], bk.actuation[g])
        return tuple(found[i] for i in range(len(self.mechanism.limbs)))

    @property
    def mobility(self) -> int:
        """6 minus the rank of all the limbs' constraint wrenches at this configuration."""
        wrenches = np.concatenate([bk.constraint.transpose(1, 0, 2).reshape(6, -1) for bk in self._batches], axis=1)
        return 6 - twist_rank(wrenches)

    @cached_property
    def limb_sets(self) -> tuple[LimbSet, ...]:
        """What the stiffness layer needs of every limb (wrench systems, compliances), batched.

        Two-force limbs (US, UPS, SS, SPS) form one set with their line wrenches
        (s_i; b_i x s_i) and compliances L_i/(E_i A_i) in closed form (eqs. 5, 8);
        the other limbs' wrench systems come from their joint twists, those with
        flexure joints from their remaining ideal freedoms, with C_i = J_i^T C_tip J_i
        (:mod:`parastiff.kinematics.flexure_limbs`).

        Raises:
            SingularConfigurationError: gimbal lock of an S joint made of revolute
                joints, or a limb singularity.

        """
        mech = self.mechanism
        self._check_gimbal_lock()
        out = []
        if mech.two_force_limbs is not None:
            out.append(mech.two_force_limbs.limb_set(self._two_force_platform_points, self.reference_point))
        for bk in self._batches if mech.needs_joint_twists else ():
            batch = bk.batch
            if batch.two_force:
                continue
            if batch.flexure:
                out.extend(flexure_limb_sets(batch, bk.twists, bk.base_points, bk.platform_points, self.reference_point))
                continue
            j = bk.wrench_systems
            if batch.general:
                out.append(
                    general_limb_set(
                        batch, j, bk.constraint.shape[2], bk.base_points, bk.platform_points, self.reference_point, bk.rod_starts
                    )
                )
                continue
            rods = tuple(limb.rod for limb in batch.limbs)
            for limb, rod in zip(batch.limbs, rods, strict=True):
                if rod is None:
                    raise InvalidInputError(
                        f"limb {limb.name} ({limb.type}): a leg of several components needs a two-force limb (US, UPS, SS, SPS)"
                    )
            c = limb_compliances(j, bk.base_points, bk.platform_points, self.reference_point, rods, batch.names)  # type: ignore[arg-type]
            out.append(LimbSet(batch.indices, batch.names, batch.types, j, c, bk.base_points, bk.platform_points, batch.actuated))
        return tuple(out)

    @property
    def _two_force_platform_points(self) -> Matrix:
        rows = self.mechanism.two_force_rows
        return self._platform_points if rows is None else freeze(self._platform_points[rows])

    @property
    def stiffness_matrix(self) -> Matrix:
        """K (6 x 6) about the platform reference point, base-frame axes (eq. 11)."""
        return stiffness_matrix(self.limb_sets)

    def link_names(self) -> tuple[str, ...]:
        """The links of the model (Pinocchio body frames), in the model's order."""
        model = self.mechanism.model
        return tuple(frame.name for frame in model.frames if frame.type == pin.FrameType.BODY)

    def reference(self, about: str | ArrayLike | ReferencePoint | None = None, what: str = "about") -> ReferencePoint:
        """The point ``about`` names, as a :class:`~parastiff.stiffness.ReferencePoint` at this configuration.

        ``about`` is None (the platform reference point P), three numbers (a point
        q of the platform frame [m]: Q = P + R q), the name of a link of the model
        (its origin), or a ReferencePoint (returned as it is). ``what`` names the
        argument in errors.

        Raises:
            InvalidInputError: not three finite numbers, or no link of that name (the message lists links).

        """
        if isinstance(about, ReferencePoint):
            return about
        origin, rotation = self.reference_point, self._platform_axes
        if about is None:
            return ReferencePoint.of(PLATFORM_REFERENCE_POINT, origin, rotation, local=np.zeros(3))
        if isinstance(about, str):
            links = self.link_names()
            if about not in links:
                shown = ", ".join(links[:8]) + (f", ... ({len(links)} links)" if len(links) > 8 else "")
                raise InvalidInputError(f"{what}: no link {about[:80]!r} in {self.mechanism.name}; links: {shown}")
            return ReferencePoint.of(f"link {about}", origin, rotation, position=self.frame_placement(about).translation)
        return ReferencePoint.of(
            "platform-frame point", origin, rotation, local=finite_vector(about, 3, f"{what} (x, y, z [m] in the platform frame)")
        )

    def analyze(
        self, wrench: ArrayLike, max_condition: float = MAX_CONDITION, about: str | ArrayLike | ReferencePoint | None = None
    ) -> StiffnessResult:
        """Deflection, limb forces, strain energies and VWI under ``wrench`` = (F [N]; M [N m]).

        The wrench acts on the platform, in base-frame axes, with its moment about
        the platform reference point P; or, with ``about`` (see :meth:`reference`),
        about that point Q, and K, D and the result then are about Q: the analysis
        runs about P on W_P = T^-T W_Q and is moved to Q by the congruence
        K_Q = T^T K_P T (:func:`~parastiff.stiffness.move_result`). The singularity
        check is made on K_P.

        Raises:
            InvalidInputError: the wrench is not six finite numbers, or a bad ``about``.
            SingularConfigurationError: K is ill-conditioned or a limb is singular.

        """
        if about is None:
            return self._analyze(wrench, max_condition)
        point = self.reference(about)
        w = finite_vector(wrench, 6, "wrench")
        return move_result(self._analyze(move_wrench(w, -point.offset), max_condition), point, w)

    def _analyze(self, wrench: ArrayLike, max_condition: float) -> StiffnessResult:
        """:meth:`analyze` about the platform reference point."""
        mech = self.mechanism
        try:
            if mech.two_force_limbs is not None and not mech.needs_joint_twists:
                self._check_gimbal_lock()
                return mech.two_force_limbs.analyze(
                    self._two_force_platform_points, self.reference_point, wrench, mech.characteristic_length, max_condition
                )
            return analyze_limb_sets(self.limb_sets, wrench, mech.characteristic_length, max_condition)
        except SingularConfigurationError as exc:
            if exc.condition is None or mech.design_rank >= 6:
                raise
            raise SingularConfigurationError(
                f"{mech.name}: the design is singular everywhere: {mech.singular_design_message} (check the limbs' joint centres)",
                condition=exc.condition,
                limit=exc.limit,
            ) from exc

    def unloaded_result(self) -> StiffnessResult:
        """K at this configuration with no load (W = D = 0), even when K is singular: for drawing the mechanism as it is."""
        return unloaded_result(self.limb_sets, self.mechanism.characteristic_length)

    def analyze_loaded(
        self,
        wrench: ArrayLike,
        gravity: ArrayLike | bool | None = None,
        payload: Payload | None = None,
        about: str | ArrayLike | ReferencePoint | None = None,
    ) -> LoadedResult:
        """The response to ``wrench`` with gravity and a payload: static load, sag, exact equilibrium, K_T (about P or ``about``).

        See :func:`parastiff.loads.pose.analyze_loaded`.
        """
        from ..loads.pose import analyze_loaded

        return analyze_loaded(self, wrench, gravity=gravity, payload=payload, about=about)

    def load_deflection_curve(
        self, wrench: ArrayLike, scales: ArrayLike, gravity: ArrayLike | bool | None = None, payload: Payload | None = None
    ) -> LoadCurve:
        """Linear and exact deflection under lambda ``wrench`` for each lambda of ``scales``; see :mod:`..loads.pose`."""
        from ..loads.pose import load_deflection_curve

        return load_deflection_curve(self, wrench, scales, gravity=gravity, payload=payload)

    def mass_matrix(self, payload: Payload | None = None, leg_inertia: bool = True) -> MassMatrix:
        """M_x of the platform (and ``payload``) on its legs (massless with ``leg_inertia=False``), about P in base axes; see :mod:`..modes.mass_matrix`."""
        from ..modes.mass_matrix import mass_matrix

        return mass_matrix(self, payload, leg_inertia)

    def modes(self, payload: Payload | None = None, gravity: ArrayLike | bool | None = None, leg_inertia: bool = True) -> ModesResult:
        """The six natural frequencies [Hz] and mode shapes on the elastic legs; see :mod:`..modes.pose`."""
        from ..modes.pose import configuration_modes

        return configuration_modes(self, payload=payload, gravity=gravity, leg_inertia=leg_inertia)

    def show(self, wrench: ArrayLike | None = None, live: bool = False, **options: Any) -> Any:
        """The 3-D scene of this configuration for a notebook cell, under ``wrench`` [N, N m] (None: unloaded).

        Offline by default: the static scene embedded in the cell's output (limbs coloured by
        tension and compression, force arrows), so that a saved notebook still shows it with no
        server; ``live=True``: Meshcat's own cell on a running server. Needs the ``viewer`` extra.
        Returns a :class:`parastiff.viewer.notebook.NotebookView` (``.html``, ``.page``, ``.save(path)``).
        """
        from ..display.views import view

        return view("configuration")(self, wrench, live, **options)

    def _repr_html_(self) -> str | None:
        """The unloaded scene, embedded offline (:meth:`show`); None without the viewer extra (the plain repr then)."""
        from ..display.views import view

        html: str | None = view("configuration_html")(self)
        return html

    def limb_lengths(self) -> NDArray[np.float64]:
        """|A_i B_i| of every limb [m]."""
        legs = self._platform_points - self.mechanism.closed_form.base_points
        return np.sqrt((legs * legs).sum(axis=1))

    def closure_residual(self) -> float:
        """Largest distance [m] between the two points of any closure."""
        mech = self.mechanism
        gaps = closure_gaps(mech.model, mech.data, mech.constraint_models, self.q)
        return float(gaps.max()) if gaps.size else 0.0

    def _check_gimbal_lock(self) -> None:
        """Raise when an S joint made of three revolute joints has lost rank (gimbal lock).

        The measure is |det(w1, w2, w3)| of the joint's unit axes (a function of its
        middle angle, :class:`~parastiff.kinematics.limb_batch.RevoluteSpheres`). The
        two axes of a U joint keep the angle the model gives them (checked at load),
        so only S joints need a look at every pose.
        """
        spheres = self.mechanism.revolute_spheres
        if spheres is None:
            return
        if spheres.least_measure(self.q) >= GIMBAL_LOCK_TOLERANCE:
            return
        measure = spheres.measures(self.q)
        locked = np.flatnonzero(measure < GIMBAL_LOCK_TOLERANCE)  # the first in the file: several may lock at once
        k = int(locked[0]) if locked.size else int(np.argmin(measure))
        raise SingularConfigurationError(
            f"limb {spheres.limb_names[k]}: its S joint ({spheres.joint_names[k]}) has lost rank "
            f"at this pose (gimbal lock of the revolute joints modelling it, measure below {GIMBAL_LOCK_TOLERANCE:g})",
            limbs=(spheres.limb_names[k],),
        )
