"""Loading a US/UPS URDF (with its extension or a TOML sidecar) into a Mechanism."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pinocchio as pin

from ..errors import AssemblyError, InvalidInputError, LimbTypeError, ModelTopologyError
from ..model import ModelExtension
from ..model.spec import DEFAULT_AXIS_TOLERANCE, ClosureSpec, LimbSpec
from ..spatial import cross, norm
from ..stiffness.legs import Segment
from ..validation import listed, quoted
from .closure_gap import closure_angles, closure_gaps
from .joints import JointGroup, group_joints, group_point, joint_axis, joint_kind
from .limb import SUPPORTED_TYPES, Limb, actuated_joint, infer_limb_type
from .mechanism import Mechanism
from .urdf_model import build_pinocchio_model

ASSEMBLY_TOLERANCE = 1e-6
"""Largest gap [m] between the two points of a closure (and angle [rad] between a weld's frames) at the zero configuration."""

PLATFORM_FRAME = "parastiff_platform_reference"

SHORTEST_LIMB = 1e-9
"""Shortest limb [m] at the home pose: a limb of zero length has no direction, so no wrench."""

LONGEST_LIMB = 20.0
"""Longest limb [m] believed: a longer one means the file is in millimetres."""


def load_normalized(text: str, extension: ModelExtension, source: str, name: str) -> Mechanism:
    """Build a :class:`Mechanism` from a URDF text in parastiff's normalised form and its extension.

    Normalised: every joint a 1-DOF revolute or prismatic joint (or the platform's
    floating joint), SI units, the loops assembled at q = 0 and every closure's
    offsets explicit; :mod:`parastiff.importing` makes any supported description so.

    Raises:
        ModelFormatError: Pinocchio cannot read the URDF.
        ModelTopologyError: the tree, closures or limbs do not form a US/UPS manipulator
            (an :class:`AssemblyError` when the loops are open at q = 0).

    """
    mech = _assemble(build_pinocchio_model(text, source), extension, source, name)
    mech.urdf_text = text
    return mech


def _assemble(model: pin.Model, extension: ModelExtension, source: str, name: str) -> Mechanism:
    def body(link: str, where: str, key: str) -> pin.Frame:
        if not model.existBodyName(link):
            links = [f.name for f in model.frames if f.type == pin.FrameType.BODY]
            raise ModelTopologyError(extension.missing_link(source, where, key, link, links))
        return model.frames[model.getBodyId(link)]

    platform_body = body(extension.platform.link, "[platform]" if extension.sidecar is not None else "<platform>", "link")
    platform_joint = platform_body.parentJoint
    ref_placement = platform_body.placement * pin.SE3(np.eye(3), np.array(extension.platform.point))
    platform_frame = model.addFrame(pin.Frame(PLATFORM_FRAME, platform_joint, ref_placement, pin.FrameType.OP_FRAME), False)

    _check_limb_names(extension, source)
    assembled = model.createData()
    pin.framesForwardKinematics(model, assembled, pin.neutral(model))
    constraint_models = pin.StdVec_RigidConstraintModel()
    closure_order = {}
    for closure in extension.closures:
        where = closure.label
        link1 = body(closure.link1, where, "link1")
        link2 = body(closure.link2, where, "link2")
        if link2.parentJoint != platform_joint:
            raise ModelTopologyError(
                f"{source}: {where}: link2 {_name(closure.link2)} is not rigidly attached to the platform link {_name(extension.platform.link)}"
            )
        placement1, placement2 = _closure_placements(model, assembled, closure, link1, link2)
        kind = pin.ContactType.CONTACT_6D if closure.type == "fixed" else pin.ContactType.CONTACT_3D
        cm = pin.RigidConstraintModel(kind, model, link1.parentJoint, placement1, link2.parentJoint, placement2, pin.ReferenceFrame.LOCAL)
        cm.name = closure.name
        closure_order[closure.name] = len(constraint_models)
        constraint_models.append(cm)

    data = model.createData()
    q0 = pin.neutral(model)
    pin.forwardKinematics(model, data, q0)
    free_flyers = [j for j in range(1, model.njoints) if model.joints[j].shortname() == "JointModelFreeFlyer"]

    tolerance = axis_tolerance(model, data, extension)
    limbs = []
    used_joints: dict[int, str] = {}
    for spec in extension.limbs:
        limb, end_frame_spec, rod_start = _limb(model, data, spec, extension, closure_order, platform_joint, free_flyers, source, tolerance)
        for j in limb.joint_ids:
            if j in used_joints:
                raise ModelTopologyError(
                    f"{source}: joint {_name(model.names[j])} is on the paths of both limbs {_name(used_joints[j])} and {_name(spec.name)}"
                )
            used_joints[j] = spec.name
        limb = _with_end_frame(model, limb, end_frame_spec)
        if rod_start is not None:
            frame = model.addFrame(
                pin.Frame(
                    f"parastiff_{limb.name}_rod_start", rod_start[0], pin.SE3(np.eye(3), np.asarray(rod_start[1])), pin.FrameType.OP_FRAME
                ),
                False,
            )
            limb = _replace(limb, rod_start_frame_id=frame)
        limbs.append(limb)
    unused = set(closure_order) - {s.closure for s in extension.limbs}
    if unused:
        raise ModelTopologyError(
            f"{source}: closures {listed(sorted(unused))} close no limb; every <loop_closure> needs a <limb closure=...>"
        )

    carriers = [limb for limb in limbs if limb.carries_platform]
    if platform_joint in free_flyers:
        if carriers:
            raise ModelTopologyError(
                f"{source}: the platform is on a floating joint, so no limb may carry it (limb {_name(carriers[0].name)})"
            )
        layout = "floating"
    elif len(carriers) == 1 and platform_joint in carriers[0].joint_ids:
        layout = "hanging"
    else:
        raise ModelTopologyError(
            f"{source}: the platform link {_name(extension.platform.link)} must sit on a floating joint under the base, "
            'or at the end of exactly one limb with carries_platform="true"'
        )
    stray = set(range(1, model.njoints)) - set(used_joints) - set(free_flyers if layout == "floating" else [])
    if stray:
        raise ModelTopologyError(f"{source}: joints {listed(model.names[j] for j in sorted(stray))} belong to no limb")

    data = model.createData()  # every frame is added by now: one data for the closures' check and the home geometry
    gaps = closure_gaps(model, data, constraint_models, q0)
    angles = closure_angles(model, data, constraint_models, q0)
    open_closures = {
        extension.closures[i].name: float(g)
        for i, (g, a) in enumerate(zip(gaps, angles, strict=True))
        if g > ASSEMBLY_TOLERANCE or a > ASSEMBLY_TOLERANCE
    }
    if open_closures:
        entries = [
            f"closure {_name(extension.closures[i].name)[1:-1]}: its two points are {g:.6g} m apart"
            + (f" and its frames {a:.3g} rad" if a > ASSEMBLY_TOLERANCE else "")
            for i, (g, a) in enumerate(zip(gaps, angles, strict=True))
            if g > ASSEMBLY_TOLERANCE or a > ASSEMBLY_TOLERANCE
        ]
        gaps_listed = "; ".join(entries[:2]) + (f"; and {len(entries) - 2} more closures" if len(entries) > 2 else "")
        raise AssemblyError(
            f"{source}: {gaps_listed} at the zero configuration (at most {ASSEMBLY_TOLERANCE:g} m); the URDF must be assembled at q = 0",
            gaps=open_closures,
        )
    pin.framesForwardKinematics(model, data, q0)
    home = data.oMf[platform_frame]
    limbs = [_with_home_geometry(limb, data, home) for limb in limbs]
    too_short = [limb for limb in limbs if not limb.home_length > SHORTEST_LIMB]  # the first in the file, not the shortest:
    if too_short:  # a symmetric model's legs are equal to the last digit
        shortest = too_short[0]
        raise ModelTopologyError(
            f"{source}: limb {_name(shortest.name)[1:-1]} is {shortest.home_length:.3g} m long at the home pose: "
            f"its base and platform joints must be at least {SHORTEST_LIMB:g} m apart"
        )
    too_long = [limb for limb in limbs if limb.home_length > LONGEST_LIMB]
    if too_long:
        longest = too_long[0]
        raise ModelTopologyError(
            f"{source}: limb {_name(longest.name)[1:-1]} is {longest.home_length:.4g} m long: is the model written in millimetres? "
            'then add unit = "mm" to its sidecar (lengths must be in metres)'
        )
    for limb in limbs:
        try:
            limb.leg.segment_lengths(limb.home_length, _name(limb.name)[1:-1])
        except InvalidInputError as exc:
            raise ModelTopologyError(f"{source}: {exc} at the home pose") from exc
        _check_section(limb, extension, source)
    return Mechanism(
        name=name,
        source=source,
        model=model,
        extension=extension,
        constraint_models=constraint_models,
        platform_frame_id=platform_frame,
        free_flyer_id=platform_joint if layout == "floating" else None,
        limbs=tuple(limbs),
    )


def _check_limb_names(extension: ModelExtension, source: str) -> None:
    names = [s.name for s in extension.limbs]
    if not names:
        raise ModelTopologyError(f"{source}: no <limb> elements; a mechanism needs at least one limb")
    dup = {n for n in names if names.count(n) > 1}
    if dup:
        raise ModelTopologyError(f"{source}: limb names must be unique, repeated: {listed(sorted(dup))}")
    closures = [c.name for c in extension.closures]
    for spec in extension.limbs:
        if spec.closure is not None and spec.closure not in closures:
            raise ModelTopologyError(f"{extension.defined_in(spec.label, source)}: {spec.closure_reference(extension.closures)}")
    used = [s.closure for s in extension.limbs if s.closure is not None]
    dup = {c for c in used if used.count(c) > 1}
    if dup:
        raise ModelTopologyError(f"{source}: closures {listed(sorted(dup))} close more than one limb")


def _closure_placements(
    model: pin.Model, assembled: pin.Data, closure: ClosureSpec, link1: pin.Frame, link2: pin.Frame
) -> tuple[pin.SE3, pin.SE3]:
    """The closure's two frames in their joints' frames; offsets left out are those of the assembly (q = 0)."""
    rotation1 = pin.rpy.rpyToMatrix(*closure.rpy1) if closure.rpy1 is not None else np.eye(3)
    placement1 = link1.placement * pin.SE3(rotation1, np.array(closure.point1))
    if closure.point2 is None or (closure.type == "fixed" and closure.rpy2 is None):
        o_m_1 = assembled.oMf[model.getBodyId(closure.link1)] * pin.SE3(rotation1, np.array(closure.point1))
        where_2 = assembled.oMf[model.getBodyId(closure.link2)].actInv(o_m_1)  # link1's frame seen from link2 at q = 0
        rotation2 = pin.rpy.rpyToMatrix(*closure.rpy2) if closure.rpy2 is not None else where_2.rotation
        point2 = where_2.translation if closure.point2 is None else np.array(closure.point2)
        if closure.type == "spherical":
            rotation2 = np.eye(3)
    else:
        rotation2 = pin.rpy.rpyToMatrix(*closure.rpy2) if closure.rpy2 is not None else np.eye(3)
        point2 = np.array(closure.point2)
    return placement1, link2.placement * pin.SE3(rotation2, point2)


def axis_tolerance(model: pin.Model, data: pin.Data, extension: ModelExtension) -> float:
    """Distance [m] within which joint axes meet: the extension's, or 1e-5 x the largest joint-origin distance from the base origin."""
    if extension.axis_tolerance is not None:
        return float(extension.axis_tolerance)
    reach = max((norm(data.oMi[j].translation) for j in range(1, model.njoints)), default=0.0)
    return DEFAULT_AXIS_TOLERANCE * max(reach, 1e-3)


def _limb(model, data, spec: LimbSpec, extension, closure_order, platform_joint, free_flyers, source, tolerance):
    fixed_end = False
    if spec.closure is not None:
        closure = extension.closure(spec.closure)
        end_body = model.frames[model.getBodyId(closure.link1)]
        end_point = np.array(closure.point1)
        fixed_end = closure.type == "fixed"
    else:
        end_body = model.frames[model.getBodyId(extension.platform.link)]
        end_point = None
    where = f"limb {_name(spec.name)[1:-1]}"
    path = []
    j = end_body.parentJoint
    while j != 0:
        path.append(j)
        j = model.parents[j]
    path.reverse()
    if spec.closure is not None and platform_joint in path:
        raise ModelTopologyError(f"{source}: {where}: its closure link {_name(end_body.name)} lies beyond the platform in the tree")
    for j in path:
        if j in free_flyers:
            raise ModelTopologyError(f"{source}: {where}: the floating joint {_name(model.names[j])} is on its path from the base")
        if joint_kind(model, j) is None:
            short = model.joints[j].shortname()
            hint = " (URDF 'continuous' loads with two coordinates: use 'revolute' with wide limits)" if "Unbounded" in short else ""
            raise ModelTopologyError(
                f"{source}: {where}: joint {_name(model.names[j])} is a {short}; limbs take 1-DOF revolute and prismatic joints{hint}"
            )
    if not path:
        raise ModelTopologyError(f"{source}: {where}: link {_name(end_body.name)} has no joints between it and the base")
    try:
        axes = [joint_axis(model, data, j) for j in path]
    except ModelTopologyError as exc:
        raise ModelTopologyError(f"{source}: {where}: {exc}") from exc
    groups = group_joints(axes, tolerance)
    limb_type = infer_limb_type(_name(spec.name)[1:-1], groups, closed_by_sphere=spec.closure is not None and not fixed_end)
    if (
        limb_type in ("UPS", "SPS")
        and _slide_misses(model, data, groups, end_body, end_point, spec.closure is None or fixed_end) > tolerance
    ):
        limb_type = "-".join(limb_type)  # a slide off the line of its joint centres: a general leg, "U-P-S"
    general = limb_type not in SUPPORTED_TYPES
    if not general and groups[0].kind not in ("U", "S"):
        raise ModelTopologyError(f"{source}: {where}: its first joint must be a U or S joint at the base")
    if spec.closure is None or fixed_end:  # the tip joint is in the tree: B is its centre, on the limb's last joint
        tip = groups[-1]
        if not general and (tip.kind != "S" or tip.centre is None):
            raise LimbTypeError(f"{source}: {where}: its last joints must form an S joint (found {tip.kind})")
        last = path[-1]
        end_joint, end_local = last, data.oMi[last].actInv(group_point(tip))
    else:
        end_joint, end_local = end_body.parentJoint, end_body.placement.act(end_point)
    actuator = actuated_joint(_name(spec.name)[1:-1], groups, spec.actuated, general)
    rod_start = None
    if actuator is not None and joint_kind(model, actuator) == "R":
        if not general:
            raise LimbTypeError(
                f"{source}: {where}: actuated = {_name(spec.actuated or '')}: a {limb_type} limb is driven by its prismatic joint"
            )
        tip_in_tree = spec.closure is None or fixed_end
        before = groups[-2] if tip_in_tree and len(groups) >= 2 else (groups[-1] if not tip_in_tree else None)
        if before is None or before.centre is None:
            raise LimbTypeError(
                f"{source}: {where}: its joints form {limb_type}, driven by the revolute {_name(model.names[actuator])}: "
                "a crank-driven leg needs a U or S joint before its platform joint (its rod runs between the two)"
            )
        if spec.actuator_stiffness is None:
            raise ModelTopologyError(
                f"{source}: {where}: its actuated joint {_name(model.names[actuator])} is a revolute (a crank): "
                'give the actuator\'s stiffness, actuator_stiffness = "... Nm/rad" (the motor and gearbox), besides the rod'
            )
        last = before.joint_ids[-1]
        rod_start = (last, data.oMi[last].actInv(before.centre))
    cones = [
        end for end, cone in (("base_cone", spec.base_cone), ("platform_cone", spec.platform_cone)) if cone is not None and cone < np.pi
    ]
    if general and cones:
        raise LimbTypeError(
            f"{source}: {where}: its joints form {limb_type}, a general leg: its {cones[0]} is not checked (a cone is the range of a "
            "U or S joint about the leg); limit its revolute joints in the URDF instead"
        )
    if general and spec.leg.has_flexure:
        raise LimbTypeError(
            f"{source}: {where}: its joints form {limb_type}, a general leg, and its leg has flexure joints; "
            "a leg with rotational joint stiffness needs joint axes that meet (U or S joints)"
        )
    limb = Limb(
        name=spec.name,
        type=limb_type,
        groups=tuple(groups),
        closure_index=None if spec.closure is None else closure_order[spec.closure],
        end_frame_id=-1,
        base_point=np.asarray(group_point(groups[0]), dtype=np.float64).copy(),
        platform_point_local=np.zeros(3),
        home_length=0.0,
        leg=spec.leg,
        fixed_closure=fixed_end,
        base_cone=spec.base_cone,
        platform_cone=spec.platform_cone,
        actuator=actuator,
        actuator_stiffness=spec.actuator_stiffness,
        damping=spec.damping if spec.damping is not None else _joint_damping(model, actuator),
    )
    return limb, (end_joint, end_local), rod_start


def _joint_damping(model: pin.Model, actuator: int | None) -> float | None:
    """The URDF ``<dynamics damping>`` [N s/m] of a leg's prismatic actuator, where the file gives one (> 0), else None.

    A limb's own ``<damping axial>`` (or its sidecar's ``damping``) comes first; a revolute
    joint's damping (a crank's, a passive joint's) is not read.
    """
    if actuator is None or joint_kind(model, actuator) != "P":
        return None
    value = float(model.damping[model.joints[actuator].idx_v])
    return value if value > 0.0 else None


def _check_section(limb: Limb, extension: ModelExtension, source: str) -> None:
    """Refuse a segment whose area is larger than the square of its leg's home length (a section in millimetres, read as metres).

    Raises:
        ModelTopologyError: naming the file that gives the section, the limb and the segment.

    """
    for component in limb.leg.components:
        if isinstance(component, Segment) and component.area > limb.home_length**2:
            label = next((spec.label for spec in extension.limbs if spec.name == limb.name), f"limb {limb.name}")
            across = 2.0 * np.sqrt(component.area / np.pi)
            raise ModelTopologyError(
                f"{extension.defined_in(label, source)}: {label}: its section of {component.area:.4g} m^2 (a rod {across:.4g} m across) "
                f"is larger than its leg, {limb.home_length:.4g} m long: is the section in millimetres? give it with its unit "
                '(e.g. diameter = "40 mm"; plain numbers are metres)'
            )


def _slide_misses(model: pin.Model, data: pin.Data, groups: list[JointGroup], end_body: pin.Frame, end_point, tip_in_tree: bool) -> float:
    """How far [m] the slide's axis passes from the leg's two joint centres at q = 0 (a two-force leg needs it through both)."""
    slide = next(j for g in groups for j in g.joints if j.kind == "P")
    a = np.asarray(groups[0].centre)
    if tip_in_tree:
        b = np.asarray(groups[-1].centre)
    else:
        b = (data.oMi[end_body.parentJoint] * end_body.placement).act(np.asarray(end_point, dtype=np.float64))
    u = slide.direction
    return max(norm(cross(point - slide.point, u)) for point in (a, b))


def _with_end_frame(model: pin.Model, limb: Limb, end: tuple[int, np.ndarray]) -> Limb:
    joint, local = end
    frame = model.addFrame(
        pin.Frame(f"parastiff_{limb.name}_platform_joint", joint, pin.SE3(np.eye(3), np.asarray(local)), pin.FrameType.OP_FRAME), False
    )
    return _replace(limb, end_frame_id=frame)


def _with_home_geometry(limb: Limb, data: pin.Data, home: pin.SE3) -> Limb:
    b = data.oMf[limb.end_frame_id].translation
    return _replace(
        limb,
        platform_point_local=home.actInv(b).copy(),
        home_length=norm(b - limb.base_point),
    )


def _name(name: str) -> str:
    """A name from the file, quoted and cut for a message."""
    return quoted(name, 40, "'")


def _replace(limb: Limb, **changes: object) -> Limb:
    return replace(limb, **changes)  # type: ignore[arg-type]


__all__ = ["JointGroup", "load_normalized"]
