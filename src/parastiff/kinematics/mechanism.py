"""A loaded US/UPS mechanism: Pinocchio model, closures and limbs."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from functools import cached_property
from numbers import Real
from typing import TYPE_CHECKING, Any

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike, NDArray

from ..batch import BatchGeometry
from ..batch.joint_ranges import JointRanges, OnePoseCheck, algebraic
from ..conventions import LENGTH_TOLERANCE, POSE_COORDINATES
from ..errors import InvalidInputError, ParastiffError, UnknownNameError
from ..model import ModelExtension
from ..readonly import read_only
from ..screws import twist_rank
from ..spatial import Pose, norm
from ..stiffness.legs import leg_component_record, segment_floor
from ..stiffness.two_force import TwoForceLimbs
from ..validation import finite_vector
from .closed_form import ClosedFormStart, FloatingPlatform
from .configuration import Configuration
from .forward import solve_forward
from .inverse import solve_at_pose
from .joints import revolute_limits_bind
from .limb import Limb
from .limb_batch import LimbBatch, RevoluteSpheres, batch_limbs, revolute_spheres, two_force_limbs
from .record import crank_legs, joint_ranges, limb_columns, mechanism_record, offset_cardans
from .refine import closure_residuals

if TYPE_CHECKING:
    from ..batch import StiffnessBatchResult
    from ..batch.offset_cardans import LegConstants
    from ..loads.batch_arrays import LoadedBatchResult
    from ..modes.batch import BatchInertia, FrequencyBatchResult
    from ..payload import Payload

Array = NDArray[np.float64]

DESIGN_RANK_POSES = 20
"""Random reachable poses (besides home) at which :attr:`Mechanism.design_rank` looks."""
DESIGN_RANK_SPREAD = np.array([0.03, 0.03, 0.03, 0.15, 0.15, 0.15])
"""Half-ranges [m, rad] of those poses around home."""


@dataclass(eq=False, repr=False)
class Mechanism:
    """A US/UPS parallel manipulator loaded from a model file.

    Build one with :func:`parastiff.load`. ``mech.at(pose)`` closes the loops at a
    platform pose and returns a :class:`~parastiff.Configuration`.

    Attributes:
        name: model name.
        source: where the model came from.
        model: the Pinocchio model (with parastiff's frames added).
        extension: closures, limbs and platform reference as read from the file.
        constraint_models: the loop closures as Pinocchio 3-D point constraints.
        platform_frame_id: Pinocchio frame of the platform reference point.
        free_flyer_id: joint index of the platform's floating joint, or None when the
            platform hangs from the end of a limb.
        limbs: the limbs, in file order.
        urdf_text: the URDF the model was built from (normalised), for readers of
            its visual geometry.
        data: Pinocchio data used as scratch space by :meth:`at` and by each new
            :class:`~parastiff.Configuration` (which copies what it needs out of it):
            a Mechanism is not thread-safe; use one per thread.
        length_limits: the smallest and largest |A_i B_i| of every limb [m] (equal for
            a fixed-length limb); ``length_band`` the same as centre and half-width
            (the tolerance included) for a one-step check.
        segment_floor: per limb, the largest |A_i B_i| [m] at which its fixed segments
            leave its variable segment no length (or are longer than the leg):
            a pose needs every length above it (:func:`~parastiff.stiffness.legs.segment_floor`).
        segment_floor_clear: whether every limb's floor lies more than 1e-9 m below its
            length band, so that a length within the band is above it.

    """

    name: str
    source: str
    model: pin.Model
    extension: ModelExtension
    constraint_models: Any
    platform_frame_id: int
    free_flyer_id: int | None
    limbs: tuple[Limb, ...]
    urdf_text: str | None = field(default=None, repr=False)
    data: pin.Data = field(init=False, repr=False)
    limb_batches: tuple[LimbBatch, ...] = field(init=False, repr=False)
    two_force_limbs: TwoForceLimbs | None = field(init=False, repr=False)
    two_force_rows: NDArray[np.intp] | None = field(init=False, repr=False)
    needs_joint_twists: bool = field(init=False, repr=False)
    has_general_legs: bool = field(init=False, repr=False)
    rod_start_frames: tuple[tuple[int, int], ...] = field(init=False, repr=False)
    revolute_spheres: RevoluteSpheres | None = field(init=False, repr=False)
    end_frame_ids: tuple[int, ...] = field(init=False, repr=False)
    strokes: tuple[list[float] | None, ...] = field(init=False, repr=False)
    length_limits: tuple[Array, Array] = field(init=False, repr=False)
    length_band: tuple[Array, Array] = field(init=False, repr=False)
    segment_floor: Array = field(init=False, repr=False)
    segment_floor_clear: bool = field(init=False, repr=False)
    closed_form: ClosedFormStart = field(init=False, repr=False)
    limb_columns: tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]] = field(init=False, repr=False)
    constraint_datas: Any = field(init=False, repr=False)
    home_pose: Pose = field(init=False)
    characteristic_length: float = field(init=False)
    _mobility: int | None = field(init=False, default=None, repr=False)

    def __post_init__(self) -> None:
        self.data = self.model.createData()
        self.constraint_datas = pin.StdVec_RigidConstraintData()
        for cm in self.constraint_models:
            self.constraint_datas.append(cm.createData())
        pin.framesForwardKinematics(self.model, self.data, pin.neutral(self.model))
        home = self.data.oMf[self.platform_frame_id]
        self.home_pose = Pose.from_matrix(home.rotation, home.translation)
        self.limb_batches = batch_limbs(self.model, self.limbs)
        self.limb_columns = limb_columns(self.limbs)
        self.two_force_limbs = two_force_limbs(self.limbs, self.limb_batches, self.limb_columns)
        self.two_force_rows = _rows(self.two_force_limbs, len(self.limbs))
        self.needs_joint_twists = not all(batch.two_force for batch in self.limb_batches)
        self.has_general_legs = any(limb.general for limb in self.limbs)
        self.rod_start_frames = tuple(
            (i, limb.rod_start_frame_id) for i, limb in enumerate(self.limbs) if limb.rod_start_frame_id is not None
        )
        self.revolute_spheres = revolute_spheres(self.model, self.limbs)
        self.end_frame_ids = tuple(limb.end_frame_id for limb in self.limbs)
        self.strokes = tuple(self._stroke_of(limb) for limb in self.limbs)
        low = np.array([limb.home_length if s is None else s[0] for limb, s in zip(self.limbs, self.strokes, strict=True)])
        high = np.array([limb.home_length if s is None else s[1] for limb, s in zip(self.limbs, self.strokes, strict=True)])
        self.length_limits = (low, high)
        general = np.array([limb.general for limb in self.limbs])
        # A general leg's |A B| follows no stroke of its own: its joints' limits are checked on q (:attr:`general_joint_limits`).
        self.length_band = (np.where(general, 0.0, 0.5 * (low + high)), np.where(general, np.inf, 0.5 * (high - low) + LENGTH_TOLERANCE))
        self.segment_floor = read_only([segment_floor(limb.leg) for limb in self.limbs])
        self.segment_floor_clear = bool((self.segment_floor < self.length_band[0] - self.length_band[1] - 1e-9).all())
        self.closed_form = ClosedFormStart.of(
            self.model, self.limbs, home.rotation.copy(), home.translation.copy(), self._floating(), self.limb_columns[:2]
        )
        radii = [norm(limb.platform_point_local) for limb in self.limbs]
        self.characteristic_length = max(float(np.mean(radii)), 1e-3)

    def _floating(self) -> FloatingPlatform | None:
        ff = self.free_flyer_id
        if ff is None:
            return None
        frame = self.model.frames[self.platform_frame_id]
        return FloatingPlatform.of(self.model.joints[ff].idx_q, self.model.jointPlacements[ff].inverse(), frame.placement.inverse())

    @property
    def layout(self) -> str:
        """Either "floating" (platform on a floating joint) or "hanging" (carried by one limb)."""
        return "floating" if self.free_flyer_id is not None else "hanging"

    @property
    def limb_names(self) -> tuple[str, ...]:
        """Limb names in file order."""
        return tuple(limb.name for limb in self.limbs)

    def limb(self, name: str) -> Limb:
        """The limb called ``name``."""
        for limb in self.limbs:
            if limb.name == name:
                return limb
        raise UnknownNameError("limb", name, self.limb_names)

    @property
    def mobility(self) -> int:
        """Degrees of freedom of the platform: 6 minus the rank of the constraint wrenches at home."""
        if self._mobility is None:
            self._mobility = self.home().mobility
        return self._mobility

    def home(self) -> Configuration:
        """The configuration of the model's zero joint coordinates."""
        return Configuration(self, pin.neutral(self.model), self.home_pose)

    def at(self, pose: Pose | ArrayLike | Mapping[str, float]) -> Configuration:
        """Close every loop at a platform pose.

        Args:
            pose: a :class:`Pose`, six numbers ``[x, y, z, roll, pitch, yaw]`` [m, rad]
                (URDF roll-pitch-yaw of the platform frame, position of the platform
                reference point in the base frame), or a mapping of some of those
                names to values for a mechanism with fewer than six DOF (the others
                are solved, starting from the home pose).

        Raises:
            UnreachablePoseError: a limb's stroke or fixed length does not allow the pose.
            InconsistentPoseError: a full pose violates the constraints of a
                mechanism with fewer than six DOF.
            ClosureFailedError: the residual stayed above 1e-10 m.

        """
        values, given = _pose_request(pose, self.home_pose)
        return solve_at_pose(self, values, given)

    def forward(self, actuator_lengths: Mapping[str, float] | Sequence[float], initial: Pose | ArrayLike | None = None) -> Configuration:
        """Forward kinematics: actuator lengths |A_i B_i| [m] in, closed configuration out.

        Args:
            actuator_lengths: one length per actuated limb, in limb order, or a
                mapping of actuated limb names to lengths.
            initial: where the Newton iteration starts (default: the home pose).

        """
        start = self.home_pose if initial is None else (initial if isinstance(initial, Pose) else Pose.from_vector(initial))
        return solve_forward(self, actuator_lengths, start)

    @cached_property
    def design_rank(self) -> int:
        """Largest rank of all the limbs' wrench systems together, at home and at 20 random reachable poses.

        Below 6 the design itself is singular (e.g. six legs whose lines span rank 3):
        no pose of it has a finite stiffness, whatever the pose.
        """
        return self.design_ranks[1]

    @cached_property
    def design_ranks(self) -> tuple[int | None, int]:
        """The rank of all the limbs' wrench systems together at home, and the largest of it and 20 random poses'.

        The first is None when the limbs have no wrench system at home (a leg singular there);
        the second is :attr:`design_rank`.
        """
        rng = np.random.default_rng(0)
        home = self.home_pose.as_vector()
        configurations = [self.home()]
        for _ in range(400):
            if len(configurations) > DESIGN_RANK_POSES:
                break
            try:
                configurations.append(self.at(home + rng.uniform(-1.0, 1.0, 6) * DESIGN_RANK_SPREAD) if self.mobility == 6 else self.home())
            except ParastiffError:
                continue
        ranks: list[int | None] = []
        for cfg in configurations:
            try:
                wrenches = np.concatenate([s.wrench_systems.transpose(1, 0, 2).reshape(6, -1) for s in cfg.limb_sets], axis=1)
            except ParastiffError:
                ranks.append(None)
                continue
            ranks.append(twist_rank(wrenches))
        found = [r for r in ranks if r is not None]
        return ranks[0], max(found, default=0)

    @property
    def singular_design_message(self) -> str:
        """Why the design is singular everywhere, in one phrase (for :attr:`design_rank` < 6)."""
        home, largest = self.design_ranks
        at_home = f"rank {home} at home and " if home is not None else ""
        return (
            f"the limbs' wrench systems together have {at_home}at most rank {largest} < 6 over home and {DESIGN_RANK_POSES} "
            "random poses, so no pose has a finite stiffness"
        )

    @cached_property
    def limited_revolutes(self) -> tuple[tuple[str, str, int, float, float], ...]:
        """(limb, joint, q index, lower, upper [rad]) of every revolute of a U or S joint whose URDF limits bind (below pi in magnitude).

        Those the :attr:`joint_ranges` check already (a Cardan joint's two revolutes) are left out.
        """
        ranges, start = self.joint_ranges, self.closed_form
        covered: set[int] = set()
        if ranges is not None:
            for i in range(len(self.limbs)):
                for k, column in enumerate((start.q_index1, start.q_index2)):
                    if np.isfinite(ranges.angle_low[i, k]) or np.isfinite(ranges.angle_high[i, k]):
                        covered.add(int(column[i]))
        out = []
        for limb in self.limbs:
            for group in limb.groups:
                if group.kind not in ("U", "S"):
                    continue
                for joint in group.joints:
                    if joint.kind != "R":
                        continue
                    index = self.model.joints[joint.joint_id].idx_q
                    low, high = float(self.model.lowerPositionLimit[index]), float(self.model.upperPositionLimit[index])
                    if revolute_limits_bind(low, high) and int(index) not in covered:  # a range of a whole turn does not bind
                        out.append((limb.name, joint.name, int(index), low, high))
        return tuple(out)

    @cached_property
    def general_joint_limits(self) -> tuple[tuple[str, str, int, str, float, float], ...]:
        """(limb, joint, q index, "R" or "P", lower, upper [rad or m]) of every joint of a general leg whose URDF limits bind.

        A prismatic joint's limits always bind (its stroke); a revolute's when they are less than a whole turn apart.
        """
        out = []
        for limb in self.limbs:
            if not limb.general:
                continue
            for group in limb.groups:
                for joint in group.joints:
                    index = int(self.model.joints[joint.joint_id].idx_q)
                    low, high = float(self.model.lowerPositionLimit[index]), float(self.model.upperPositionLimit[index])
                    if joint.kind == "R" and not revolute_limits_bind(low, high):
                        continue
                    out.append((limb.name, joint.name, index, joint.kind, low, high))
        return tuple(out)

    @cached_property
    def joint_range_check(self) -> OnePoseCheck | None:
        """The quick one-pose test of :attr:`joint_ranges` (None without ranges, or with limits past 90 deg: then the angles are checked)."""
        ranges = self.joint_ranges
        if ranges is None or (ranges.angles and not algebraic(ranges)):
            return None
        base_points, platform_points, _ = self.limb_columns
        return OnePoseCheck.of(ranges, base_points, platform_points)

    @cached_property
    def joint_ranges(self) -> JointRanges | None:
        """The joints' angular ranges (cones and the base joints' revolute limits), None when none binds; see :mod:`.record`."""
        return joint_ranges(self)

    @cached_property
    def batch_geometry(self) -> BatchGeometry:
        """The plain-array record every fast path reads (built once; :mod:`.record`)."""
        return mechanism_record(self)

    def general_leg_constants(self, analysis: str, instead: str) -> tuple[LegConstants | None, LegConstants | None]:
        """The closed-form constants of the offset Cardans and the cranks (:func:`.record.offset_cardans`, ``crank_legs``).

        Raises:
            InvalidInputError: another general leg; the message says that ``analysis`` takes
                ideal legs, offset Cardans and cranks, and ``instead`` what to do.

        """
        return offset_cardans(self, analysis, instead), crank_legs(self)

    def analyze_many(self, poses: ArrayLike, wrench: ArrayLike, **options: Any) -> StiffnessBatchResult:
        """Batched analysis of N poses (N x 6); see :func:`parastiff.batch.analyze_many`."""
        from ..batch.analyze import analyze_many

        return analyze_many(self.batch_geometry, poses, wrench, **options)

    def analyze_many_loaded(
        self, poses: ArrayLike, wrench: ArrayLike = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0), **options: Any
    ) -> LoadedBatchResult:
        """Loaded batch of N poses (N x 6): K_T, leg forces and safety factors; see :func:`..loads.batch.analyze_many_loaded`."""
        from ..loads.batch import analyze_many_loaded

        return analyze_many_loaded(self, poses, wrench, **options)

    @cached_property
    def batch_inertia(self) -> BatchInertia:
        """The legs' screws and inertials the batched natural frequencies need (read once; see :mod:`..modes.batch`)."""
        from ..modes.batch import BatchInertia

        return BatchInertia.of(self)

    def frequencies_many(self, poses: ArrayLike, payload: Payload | None = None, **options: Any) -> FrequencyBatchResult:
        """The six natural frequencies [Hz] of N poses (N x 6) in one call; see :func:`..modes.batch.frequencies_many`."""
        from ..modes.batch import frequencies_many

        return frequencies_many(self, poses, payload, **options)

    def __repr__(self) -> str:
        """One line: name, mobility and the limbs' types."""
        return f"Mechanism({self.name!r}, mobility={self.mobility}, limbs={'/'.join(limb.type for limb in self.limbs)})"

    def _repr_html_(self) -> str:
        """The limbs, their types, actuation and home lengths, as an HTML table."""
        from ..display.tables import block, table

        rows = [
            [
                limb.name,
                limb.type,
                "yes" if limb.actuated else "no",
                limb.home_length,
                "" if (s := self.stroke(limb.name)) is None else f"{s[0]:.4g} to {s[1]:.4g}",
            ]
            for limb in self.limbs
        ]
        summary = table(
            ["", "value"], [["name", self.name], ["mobility", self.mobility], ["layout", self.layout], ["source", self.source]], "mechanism"
        )
        return block(f"Mechanism {self.name}", summary, table(["limb", "type", "actuated", "home length [m]", "stroke [m]"], rows, "limbs"))

    def info(self) -> dict[str, Any]:
        """Summary of the mechanism: limbs, types, joints, mobility (JSON-ready).

        ``home_outside_strokes`` lists the limbs whose slide cannot be at its zero coordinate (the
        home pose is out of their stroke). Per limb, ``general`` says whether it is a general leg (analysed from its joint twists,
        ``actuator_range`` its actuated joint's limits [m or rad]), ``axis_miss`` [m] the largest distance by which the revolute axes of one of
        its U or S joints miss each other in the file, and ``axis_tolerance`` [m] the distance
        within which they were taken to meet (the joint analysed as ideal).
        """
        return {
            "name": self.name,
            "source": self.source,
            "layout": self.layout,
            "mobility": self.mobility,
            "platform_link": self.extension.platform.link,
            "platform_point": list(self.extension.platform.point),
            "home_pose": self.home_pose.as_vector().tolist(),
            "limbs": [
                {
                    "name": limb.name,
                    "type": limb.type,
                    "joints": [
                        {"name": self.model.names[j], "role": g.kind, "actuated": j == limb.actuated_joint_id}
                        for g in limb.groups
                        for j in g.joint_ids
                    ],
                    "closure": None if limb.closure_index is None else self.extension.closures[limb.closure_index].name,
                    "home_length": limb.home_length,
                    "stroke": self.stroke(limb.name),
                    "area": None if limb.rod is None else limb.rod.area,
                    "young": None if limb.rod is None else limb.rod.young,
                    "leg": [leg_component_record(c) for c in limb.leg.components],
                    "general": limb.general,
                    "actuator_range": self.actuator_range(limb.name) if limb.general else None,
                    "axis_miss": max((g.miss for g in limb.groups), default=0.0),
                    "axis_tolerance": max((g.tolerance for g in limb.groups), default=0.0),
                }
                for limb in self.limbs
            ],
            "home_outside_strokes": list(self.home_outside_strokes),
            "design_rank": self.design_rank,
            "design_rank_home": self.design_ranks[0],
            "singular_design": self.design_rank < 6,
            "singular_design_message": self.singular_design_message if self.design_rank < 6 else None,
        }

    @cached_property
    def home_outside_strokes(self) -> tuple[str, ...]:
        """The limbs whose actuated slide's limits exclude its zero coordinate: the model's home pose is out of their stroke."""
        out = []
        for limb in self.limbs:
            j = limb.actuated_joint_id
            if j is None or limb.revolute_actuator:
                continue
            iq = self.model.joints[j].idx_q
            if self.model.lowerPositionLimit[iq] > LENGTH_TOLERANCE or self.model.upperPositionLimit[iq] < -LENGTH_TOLERANCE:
                out.append(limb.name)
        return tuple(out)

    def closure_jacobian(self, q: ArrayLike, model: pin.Model | None = None, data: pin.Data | None = None) -> NDArray[np.float64]:
        """J_c, the closures' Jacobian at ``q`` over all of v (base axes; 3 rows per point closure, 6 per weld).

        On ``model`` and ``data`` when given: a copy of this mechanism's model with other
        inertias (a payload), as the loaded and modal analyses build; ``data`` then holds
        the forward kinematics and joint Jacobians at ``q`` (:func:`.refine.closure_residuals`).
        """
        model = self.model if model is None else model
        data = model.createData() if data is None else data
        constraint_datas = pin.StdVec_RigidConstraintData()
        for cm in self.constraint_models:
            constraint_datas.append(cm.createData())
        _, jacobian = closure_residuals(
            model, data, self.constraint_models, constraint_datas, np.asarray(q, dtype=np.float64), jacobian=True
        )
        assert jacobian is not None
        return jacobian

    def actuator_range(self, limb_name: str) -> list[float] | None:
        """[lower, upper] of the limb's actuated joint coordinate [m or rad] from the model's limits, or None without one."""
        j = self.limb(limb_name).actuated_joint_id
        if j is None:
            return None
        iq = self.model.joints[j].idx_q
        return [float(self.model.lowerPositionLimit[iq]), float(self.model.upperPositionLimit[iq])]

    def stroke(self, limb_name: str) -> list[float] | None:
        """[min, max] length |A B| [m] that the limb's prismatic limits allow, or None (US).

        For a general leg (:attr:`~.limb.Limb.general`) this is the home |A B| plus its slide's
        limits, the stroke it would have if the slide ran along A B: its limits are checked on
        the joint coordinates (:attr:`general_joint_limits`, :meth:`actuator_range`).
        """
        stroke = self.strokes[self.limbs.index(self.limb(limb_name))]
        return None if stroke is None else list(stroke)

    def _stroke_of(self, limb: Limb) -> list[float] | None:
        j = limb.actuated_joint_id
        if j is None or limb.revolute_actuator:  # a crank's rod keeps its length
            return None
        iq = self.model.joints[j].idx_q
        return [limb.home_length + float(self.model.lowerPositionLimit[iq]), limb.home_length + float(self.model.upperPositionLimit[iq])]


def _rows(limbs: TwoForceLimbs | None, count: int) -> NDArray[np.intp] | None:
    """The two-force limbs' rows among ``count`` limbs, or None when they are all of them (or none)."""
    if limbs is None or len(limbs.indices) == count:
        return None
    return np.array(limbs.indices, dtype=np.intp)


def _pose_request(pose: Pose | ArrayLike | Mapping[str, float], home: Pose) -> tuple[Array, NDArray[np.bool_] | None]:
    """The six pose values [m, rad] and which were given (None: all six).

    Accepted: a :class:`Pose`; six real numbers in a flat sequence or 1-D array; a
    mapping of some coordinate names to real numbers. Anything else (a 2 x 3 array,
    strings, booleans, None) is refused rather than reshaped or converted.
    """
    if isinstance(pose, Pose):
        return pose.as_vector(), None
    if isinstance(pose, Mapping):
        unknown = [k for k in pose if k not in POSE_COORDINATES]
        if unknown:
            raise InvalidInputError(
                f"unknown pose coordinates {', '.join(repr(k) for k in unknown)[:80]}; use {', '.join(POSE_COORDINATES)}"
            )
        values = home.as_vector()
        given = np.zeros(6, dtype=bool)
        for k, v in pose.items():
            if not _is_real(v):
                raise InvalidInputError(f"pose coordinate {k} must be a real number [m or rad], got {v!r:.80}")
            i = POSE_COORDINATES.index(k)
            values[i] = finite_vector([v], 1, f"pose coordinate {k}")[0]
            given[i] = True
        return values, given
    if isinstance(pose, np.ndarray):
        flat = pose.ndim == 1 and pose.dtype.kind in "iuf"
    else:
        flat = isinstance(pose, Sequence) and not isinstance(pose, str | bytes) and all(_is_real(v) for v in pose)
    if not flat:
        shown = f"an array of shape {pose.shape} and type {pose.dtype}" if isinstance(pose, np.ndarray) else f"{pose!r:.80}"
        raise InvalidInputError(
            "pose must be a Pose, a mapping of coordinate names to numbers, or six real numbers in a flat sequence "
            f"[x, y, z, roll, pitch, yaw] [m, rad], got {shown}"
        )
    return finite_vector(pose, 6, "pose"), None


def _is_real(value: object) -> bool:
    """Whether ``value`` is a real number (Python or numpy), not a bool."""
    return isinstance(value, Real | np.floating | np.integer) and not isinstance(value, bool | np.bool_)
