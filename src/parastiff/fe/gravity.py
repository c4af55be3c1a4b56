"""The FE cross-check of the gravity statics: legs with their own weight, a linear static OpenSees model.

A model independent of the Pinocchio statics (:mod:`..loads.statics`): the
commanded configuration's joint centres and rigid bodies
(:func:`..modes.body_inertia.configuration_bodies`: per leg the body that turns
about the base joint, the tube, and the one that slides with the platform joint, the
rod; each with the mass and centre of mass of the URDF's ``<inertial>`` elements).

- A leg is a line of stiff ``elasticBeamColumn`` elements along its axis A -> B, with
  nodes at the feet of its bodies' centres of mass on the axis (a centre off the axis
  hangs from its foot by a stiff arm) carrying their weights m g as nodal loads.
- The base joint: the leg's first node A is fixed in translation and free in rotation
  (the U or S joint), and a ``zeroLength`` rotational spring to a fixed node holds one
  rotation: the U joint's locked direction u1 x u2, or, for an S joint, the leg's spin
  about its own axis s (free in the mechanism, an idle freedom). With the centres of
  mass on the axis every load on the leg passes through the axis, so neither spring
  carries a moment: the moment it holds is reported (``spin_moment``) and is rounding.
- The actuator: for a leg with a prismatic joint the line is cut at the leg's middle
  into a tube side and a rod side joined by a ``zeroLength`` element: the leg's axial
  stiffness 1 / C along s, stiff across and in rotation (the prismatic joint locked).
  Its axial force is the actuator force.
- The platform joint: a ``zeroLength`` element in the three translations only (the S
  joint: rotations free) from the leg's end to the platform's node at B, stiff (the
  axial stiffness 1 / C instead for a leg without an actuator). Its force on the
  platform is the joint reaction; its part along -s the leg's axial force t.
- The platform: stiff beams from the reference point P to every platform joint, to the
  platform body's centre of mass and to the payload's, carrying the platform's and the
  payload's weight as nodal loads there.

Linear static analysis, one step. "Stiff" is :data:`STIFFNESS_RATIO` times the stiffest
leg's axial stiffness (rotations times the characteristic length squared).

Tolerance. Each leg is a body held at two points with its spin restrained, and six of
them carry the platform: where the rigid statics are determinate (Pinocchio's closure
system has full rank, ``StaticLoad.statically_determinate``), equilibrium on the
undeformed geometry alone fixes every force, whatever the stiffnesses; a linear analysis
uses that geometry. So the stiffness ratio R does not enter the forces in exact
arithmetic, only their rounding: a force read from a stiff element is its stiffness
times a small relative displacement, which loses about R digits' worth, c R eps. The
measured error grows linearly in R (R = 1e2 to 1e8 on the built-in models) with c up to
4e3 (stewart_6_3, whose platform joints carry two legs each; 20 to 230 elsewhere), so
R = 100 (the platform and the joints a hundred times stiffer than the stiffest leg) gives
at most 9e-11, and :data:`GRAVITY_TOLERANCE` = 1e-9 is ten times that. Where the rigid
statics are indeterminate the split follows the elastic model of each side (the FE's
compliance sits in the actuator, the analytic Menabrea split weighs the platform-joint
forces), so there is no common answer to compare: the check refuses such a pose.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from ..errors import FEAnalysisError, InvalidInputError
from ..loads.statics import StaticLoad, axial_compliance, solve_gravity_statics
from ..modes.body_inertia import RigidBody, configuration_bodies
from ..payload import gravity_vector
from .builder import DomainBuilder
from .engine import opensees
from .geometry import perpendicular

if TYPE_CHECKING:
    from numpy.typing import ArrayLike

    from ..kinematics.configuration import Configuration
    from ..payload import Payload

Vector = NDArray[np.float64]
Matrix = NDArray[np.float64]

STIFFNESS_RATIO = 1e2
"""The stiff parts (beams, joint springs, spin restraints) over the stiffest leg's axial stiffness."""

COINCIDENT = 1e-9
"""Points closer than this times the characteristic length share a node."""

GRAVITY_TOLERANCE = 1e-9
"""Largest relative force error the FE gravity check accepts (module docstring: ten times the worst c R eps measured)."""


@dataclass(frozen=True)
class FEGravity:
    """The FE model's forces under gravity (SI, base axes; tension positive).

    Attributes:
        joint_reactions: force each leg's platform joint applies to the platform (n x 3) [N].
        limb_tensions: t_i = -(reaction . s_i), the leg's axial force at its platform joint [N].
        actuator_forces: the axial force of each actuator's element [N] (NaN: no actuator).
        spin_moments: the moment each base spin restraint carries [N m] (zero in exact arithmetic).
        transverse_reactions: |the reaction's part across the leg| [N].

    """

    joint_reactions: Matrix
    limb_tensions: Vector
    actuator_forces: Vector
    spin_moments: Vector
    transverse_reactions: Vector


class _Model:
    """Node and element bookkeeping of the gravity model on a :class:`DomainBuilder`."""

    def __init__(self, builder: DomainBuilder, stiff: float, turn: float, tolerance: float) -> None:
        self.b = builder
        self.ops = builder.ops
        self.stiff = stiff
        self.turn = turn
        self.tolerance = tolerance
        self.loads: dict[int, Vector] = {}

    def beam(self, i: int, j: int, a: Vector, b: Vector) -> None:
        """A stiff beam from node i at ``a`` to node j at ``b`` (EA = stiff L, EI = GJ = stiff L^3, like the nonlinear model's)."""
        length = float(np.linalg.norm(b - a))
        transform = self.b.linear_transform(perpendicular((b - a) / length))
        ea, ei = self.stiff * length, self.stiff * length**3
        self.ops.element("elasticBeamColumn", self.b.element_tag(), i, j, ea, 1.0, 1.0, ei, ei, ei, transform)

    def line(self, points: list[Vector]) -> list[int]:
        """Nodes along ``points`` joined by stiff beams, consecutive coincident points sharing a node."""
        nodes = [self.b.node(points[0])]
        for previous, point in zip(points, points[1:], strict=False):
            if np.linalg.norm(point - previous) <= self.tolerance:
                nodes.append(nodes[-1])
                continue
            nodes.append(self.b.node(point))
            self.beam(nodes[-2], nodes[-1], previous, point)
        return nodes

    def hang(self, node: int, at: Vector, body: RigidBody, gravity: Vector) -> None:
        """``body``'s weight on ``node`` (at ``at``), through a stiff arm when its centre of mass lies elsewhere."""
        if body.mass <= 0.0:
            return
        if np.linalg.norm(body.centre - at) > self.tolerance:
            arm = self.b.node(body.centre)
            self.beam(node, arm, at, body.centre)
            node = arm
        self.loads[node] = self.loads.get(node, np.zeros(3)) + body.mass * gravity

    def springs(self, i: int, j: int, axis: Vector, stiffness: dict[int, float]) -> int:
        """A zeroLength element from node i to j, local x along ``axis``: direction -> stiffness [N/m or N m/rad]."""
        tag = self.b.element_tag()
        dirs = sorted(stiffness)
        mats = [self.b.elastic_material(stiffness[d]) for d in dirs]
        y = perpendicular(axis)
        self.ops.element("zeroLength", tag, i, j, "-mat", *mats, "-dir", *dirs, "-orient", *axis.tolist(), *y.tolist())
        return tag


def fe_gravity(cfg: Configuration, gravity: ArrayLike | None = None, payload: Payload | None = None) -> FEGravity:
    """The FE model of the module docstring at ``cfg`` under ``gravity`` [m/s^2] (default 9.81 along -z) with ``payload``.

    Raises:
        FEAnalysisError: the linear solve fails.

    """
    ops = opensees()
    builder = DomainBuilder(ops)
    g = gravity_vector(gravity)
    mech = cfg.mechanism
    platform_body, limb_bodies = configuration_bodies(cfg)
    base = np.array([lk.base_point for lk in cfg.limbs], dtype=np.float64)
    tips = np.array([lk.platform_point for lk in cfg.limbs], dtype=np.float64)
    lengths = np.linalg.norm(tips - base, axis=1)
    axes = (tips - base) / lengths[:, None]
    leg_stiffness = np.array([1.0 / axial_compliance(limb, float(length)) for limb, length in zip(mech.limbs, lengths, strict=True)])
    size = mech.characteristic_length
    stiff = STIFFNESS_RATIO * float(leg_stiffness.max())
    model = _Model(builder, stiff, stiff * size**2, COINCIDENT * size)

    # The platform: P's node and a stiff beam to every other point of it.
    centre = np.array(cfg.reference_point, dtype=np.float64)
    master = builder.node(centre)
    platform_nodes: list[tuple[Vector, int]] = [(centre, master)]

    def platform_node(point: Vector) -> int:
        for known, node in platform_nodes:
            if np.linalg.norm(point - known) <= model.tolerance:
                return node
        node = builder.node(point)
        model.beam(master, node, centre, point)
        platform_nodes.append((point, node))
        return node

    model.hang(platform_node(platform_body.centre), platform_body.centre, platform_body, g)
    if payload is not None:
        placement = cfg.frame_placement(mech.model.frames[mech.platform_frame_id].name)
        at = placement.rotation @ payload.centre_of_mass + placement.translation
        model.loads[platform_node(at)] = model.loads.get(platform_node(at), np.zeros(3)) + payload.mass * g

    tops: list[tuple[int, int]] = []
    actuators: list[int | None] = []
    spins: list[int] = []
    for i, (limb, bodies) in enumerate(zip(mech.limbs, limb_bodies, strict=True)):
        a, b, s = base[i], tips[i], axes[i]
        ground = builder.node(a)
        ops.fix(ground, 1, 1, 1, 1, 1, 1)

        def foot(body: RigidBody, empty: Vector, a: Vector = a, s: Vector = s) -> Vector:
            return empty if body.mass <= 0.0 else a + float((body.centre - a) @ s) * s

        tube, rod = foot(bodies.turning, a), foot(bodies.sliding, b)
        spin = s if bodies.locked_spin is None else np.asarray(bodies.locked_spin, dtype=np.float64)
        if limb.actuated:
            middle = 0.5 * (a + b)
            lower = model.line([a, tube, middle])
            upper = model.line([middle, rod, b])
            actuators.append(
                model.springs(lower[-1], upper[0], s, {1: leg_stiffness[i], 2: stiff, 3: stiff} | dict.fromkeys((4, 5, 6), model.turn))
            )
            end, axial = upper[-1], stiff
            model.hang(lower[1], tube, bodies.turning, g)
            model.hang(upper[1], rod, bodies.sliding, g)
        else:
            lower = model.line([a, tube, rod, b])
            actuators.append(None)
            end, axial = lower[-1], leg_stiffness[i]
            model.hang(lower[1], tube, bodies.turning, g)
            model.hang(lower[2], rod, bodies.sliding, g)
        ops.fix(lower[0], 1, 1, 1, 0, 0, 0)  # the base joint's centre: rotations free
        spins.append(model.springs(ground, lower[0], spin, {4: model.turn}))
        joint = platform_node(b)
        tops.append((model.springs(end, joint, s, {1: axial, 2: stiff, 3: stiff}), joint))

    ops.timeSeries("Linear", 1)
    ops.pattern("Plain", 1, 1)
    for node, force in model.loads.items():
        ops.load(node, *force.tolist(), 0.0, 0.0, 0.0)
    ops.system("FullGeneral")
    ops.numberer("Plain")
    ops.constraints("Plain")
    ops.integrator("LoadControl", 1.0)
    ops.algorithm("Linear")
    ops.analysis("Static")
    if ops.analyze(1) != 0:
        ops.wipe()
        raise FEAnalysisError("the FE gravity model's linear solve failed")
    # zeroLength "force": the element's resisting forces at node i then node j (global axes); the force it
    # applies to node j is minus its resisting force there.
    reactions = np.array([-np.array(ops.eleResponse(tag, "force")[6:9]) for tag, _ in tops])
    tensions = -(reactions * axes).sum(axis=1)
    actuator = np.array(
        [np.nan if tag is None else float(np.array(ops.eleResponse(tag, "force")[6:9]) @ axes[i]) for i, tag in enumerate(actuators)]
    )
    moments = np.array([float(np.linalg.norm(ops.eleResponse(tag, "force")[9:12])) for tag in spins])
    ops.wipe()
    transverse = np.linalg.norm(reactions + tensions[:, None] * axes, axis=1)
    return FEGravity(reactions, tensions, actuator, moments, transverse)


@dataclass(frozen=True)
class GravityComparison:
    """The Pinocchio gravity statics against the FE model with the legs' weight.

    Errors are relative to the largest leg force of the analytic side (the largest |joint
    reaction| or |actuator force|), so that a small transverse reaction is not divided by itself.

    Attributes:
        model: the mechanism's name.
        pose: the pose (x, y, z [m]; roll, pitch, yaw [rad]).
        analytic: the Pinocchio statics.
        fe: the FE model's forces.
        scale: the force the errors are relative to [N].

    """

    model: str
    pose: Vector
    analytic: StaticLoad
    fe: FEGravity
    scale: float

    def _error(self, a: Vector, b: Vector) -> float:
        diff = np.nan_to_num(np.asarray(a) - np.asarray(b), nan=0.0)
        return float(np.abs(diff).max(initial=0.0)) / self.scale

    @property
    def tension_error(self) -> float:
        """Max |t_FE - t| / scale: the legs' axial forces at their platform joints."""
        return self._error(self.fe.limb_tensions, self.analytic.limb_tensions)

    @property
    def actuator_error(self) -> float:
        """Max |tau_FE - tau| / scale: the actuator forces (legs with an actuator)."""
        both = ~np.isnan(self.analytic.actuator_forces)
        if not np.array_equal(both, ~np.isnan(self.fe.actuator_forces)):
            return float("inf")
        return self._error(self.fe.actuator_forces[both], self.analytic.actuator_forces[both])

    @property
    def reaction_error(self) -> float:
        """Max |F_FE - F| / scale over the platform joints' reaction vectors (transverse parts included)."""
        return self._error(self.fe.joint_reactions, self.analytic.joint_reactions)

    @property
    def transverse_error(self) -> float:
        """Max ||F_perp,FE| - |F_perp|| / scale."""
        return self._error(self.fe.transverse_reactions, self.analytic.transverse_reactions)

    @property
    def max_error(self) -> float:
        """The largest of the four errors."""
        return max(self.tension_error, self.actuator_error, self.reaction_error, self.transverse_error)

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready mapping (SI; errors as fractions)."""
        a, f = self.analytic, self.fe

        def forces(v: Vector) -> list[float | None]:
            return [None if np.isnan(x) else float(x) for x in v]

        return {
            "model": self.model,
            "pose": self.pose.tolist(),
            "gravity": a.gravity.tolist(),
            "moving_mass": a.moving_mass,
            "analytic": {
                "limb_tensions": a.limb_tensions.tolist(),
                "actuator_forces": forces(a.actuator_forces),
                "joint_reactions": a.joint_reactions.tolist(),
                "transverse_reactions": a.transverse_reactions.tolist(),
            },
            "fe": {
                "limb_tensions": f.limb_tensions.tolist(),
                "actuator_forces": forces(f.actuator_forces),
                "joint_reactions": f.joint_reactions.tolist(),
                "transverse_reactions": f.transverse_reactions.tolist(),
                "spin_restraint_moments": f.spin_moments.tolist(),
            },
            "force_scale": self.scale,
            "tension_error": self.tension_error,
            "actuator_error": self.actuator_error,
            "reaction_error": self.reaction_error,
            "transverse_error": self.transverse_error,
            "max_error": self.max_error,
            "stiffness_ratio": STIFFNESS_RATIO,
            "tolerance": GRAVITY_TOLERANCE,
        }


def compare_gravity(cfg: Configuration, gravity: ArrayLike | None = None, payload: Payload | None = None) -> GravityComparison:
    """The Pinocchio statics and the FE model with self-weight at ``cfg``, side by side.

    Raises:
        InvalidInputError: the rigid statics are indeterminate at this pose (module docstring).
        EquilibriumError: no static equilibrium with the actuators locked.
        FEAnalysisError: the FE solve fails.

    """
    analytic = solve_gravity_statics(cfg, gravity, payload)
    if not analytic.statically_determinate:
        raise InvalidInputError(
            f"{cfg.mechanism.name}: the rigid statics are indeterminate at this pose (the elastic split decides): "
            "the FE gravity check compares determinate poses only; choose another --pose"
        )
    fe = fe_gravity(cfg, gravity, payload)
    scale = max(float(np.abs(analytic.joint_reactions).max()), float(np.nanmax(np.abs(analytic.actuator_forces), initial=0.0)), 1e-300)
    return GravityComparison(cfg.mechanism.name, cfg.pose.as_vector(), analytic, fe, scale)
