"""A foreign URDF (and its sidecar) turned into a normalised parastiff URDF: SI, assembled at q = 0, closures explicit.

The steps, in order (each reported as one note):

1. elements that play no part in stiffness are dropped, ``continuous`` joints are
   read as revolute, and what urdfdom would refuse is filled in (:mod:`.urdf_tree`);
2. a model in millimetres is rewritten in metres (sidecar ``unit = "mm"``);
3. a platform link is created when the sidecar asks for one;
4. the closures' offsets the file leaves out are taken from the assembly
   configuration (the sidecar's ``[assembly]`` joint values, else zero), and loops
   still open there are closed by Newton's method (:mod:`.assembly`);
5. the assembled joint values are moved into the joints' origins, so that the
   normalised file is assembled at q = 0, and the extension is written into it
   with every offset explicit.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from xml.etree.ElementTree import Element, SubElement, tostring

import numpy as np
import pinocchio as pin

from ..errors import AssemblyError, ModelFormatError, ModelTopologyError
from ..kinematics.closure_gap import closure_angles, closure_gaps
from ..kinematics.urdf_model import build_pinocchio_model
from ..model import ModelExtension
from ..model.limb_data import limb_elements
from ..model.spec import LENGTH_UNITS, ClosureSpec, Point
from ..model.xml_extension import EXTENSION_TAGS
from ..spatial import matrix_to_rpy
from ..validation import listed, quoted
from .assembly import ASSEMBLED, ASSEMBLY_ITERATIONS, assemble
from .urdf_tree import (
    add_platform,
    bake_joint_values,
    drop_foreign_elements,
    read_continuous_as_revolute,
    repair_for_urdfdom,
    scale_lengths,
)

GAP_TOLERANCE = 1e-6
"""Closure gap [m] (and weld angle [rad]) at the assembly configuration above which the loops are solved."""


@dataclass(frozen=True)
class NormalizedModel:
    """A description ready for the loader.

    Attributes:
        text: the normalised URDF (tree + extension elements, SI, assembled at q = 0).
        extension: the extension it holds.
        notes: one line per change made to the author's description.
        assembly_residual: the largest closure residual [m] at the assembly
            configuration before it was solved (0 when the file was assembled).

    """

    text: str
    extension: ModelExtension
    notes: tuple[str, ...]
    assembly_residual: float


def normalize(robot: Element, extension: ModelExtension, source: str) -> NormalizedModel:
    """Normalise the ``<robot>`` element (changed in place) with its ``extension``; see the module docstring."""
    notes: list[str] = []
    notes += drop_foreign_elements(robot, keep=EXTENSION_TAGS)
    notes += read_continuous_as_revolute(robot)
    notes += repair_for_urdfdom(robot)
    for element in [el for el in robot if isinstance(el.tag, str) and el.tag in EXTENSION_TAGS]:
        robot.remove(element)
    if extension.unit != "m":
        factor = LENGTH_UNITS[extension.unit]
        scale_lengths(robot, factor)
        extension = _scaled_extension(extension, factor)
        notes.append(f"lengths read in {extension.unit}: converted to metres")
    if extension.platform.create:
        try:
            notes += add_platform(robot, extension.platform.link, extension.platform.home_xyz, extension.platform.home_rpy)
        except ModelTopologyError as exc:
            raise ModelTopologyError(f"{source}: {exc}") from exc
    model = build_pinocchio_model(tostring(robot, encoding="unicode"), source)
    notes += _check_sidecar_scale(model, extension, source)
    start = _assembly_start(model, extension, source)
    closures, constraint_models = _closures_at(model, extension, start, source)
    gaps = _gaps(model, constraint_models, start)
    residual = float(max(gaps.values(), default=0.0))
    q = start
    if residual > GAP_TOLERANCE:
        # The platform stays where the file (or the sidecar's home pose) puts it when the legs can close the loops
        # on their own; only when they cannot does it move too.
        floating = tuple(j for j in range(1, model.njoints) if model.joints[j].shortname() == "JointModelFreeFlyer")
        solved = assemble(model, constraint_models, start, held=floating)
        if not solved.converged and floating:
            solved = assemble(model, constraint_models, start)
        if not solved.converged:
            # Every closure in file order with its gap where the iteration started: those numbers are the file's,
            # the same on every machine. Where a Newton iteration that did not converge ended depends on the last
            # digits of its arithmetic, which differ between CPUs, so it stays out of the message (the error's
            # ``gaps`` holds it as data).
            after = _gaps(model, constraint_models, solved.q)
            entries = [f"{name[:40]} {_gap_text(gaps[name])}" for name in gaps]
            raise AssemblyError(
                f"{source}: the loops cannot be assembled: {ASSEMBLY_ITERATIONS} Newton steps did not close them "
                f"(closure gaps [m or rad] at the assembly configuration: {'; '.join(entries)}); "
                "check the closures' links and points, or give joint values in [assembly]",
                gaps=after,
            )
        q = solved.q
        notes.append(
            f"assembled the loops from the author's configuration (largest gap {residual:.3g} -> below {ASSEMBLED:g})"
        )  # where the converged iteration ended is rounding, different on every CPU: the bound it met is what is said
    if np.any(q != pin.neutral(model)):
        bake_joint_values(robot, _joint_values(model, q))
    extension = replace(extension, closures=closures, unit="m", assembly=(), platform=replace(extension.platform, create=False))
    for element in extension_elements(extension):
        robot.append(element)
    return NormalizedModel(tostring(robot, encoding="unicode"), extension, tuple(notes), residual)


def _scaled_extension(extension: ModelExtension, factor: float) -> ModelExtension:
    def scaled(p: Point) -> Point:
        return (p[0] * factor, p[1] * factor, p[2] * factor)

    closures = tuple(replace(c, point1=scaled(c.point1), point2=None if c.point2 is None else scaled(c.point2)) for c in extension.closures)
    platform = replace(extension.platform, point=scaled(extension.platform.point), home_xyz=scaled(extension.platform.home_xyz))
    tolerance = None if extension.axis_tolerance is None else extension.axis_tolerance * factor
    assembly = tuple((name, value) for name, value in extension.assembly)  # prismatic values are scaled where they are used
    return replace(extension, closures=closures, platform=platform, axis_tolerance=tolerance, assembly=assembly)


def _assembly_start(model: pin.Model, extension: ModelExtension, source: str) -> np.ndarray:
    q = pin.neutral(model)
    factor = LENGTH_UNITS.get(extension.unit, 1.0)
    for name, value in extension.assembly:
        if not model.existJointName(name):
            known = listed(model.names[j] for j in range(1, model.njoints))
            raise ModelFormatError(
                f"{source}: [assembly] {quoted(name, 40)[1:-1]} = {value:g}: no joint {quoted(name, 40, chr(39))}; joints: {known}"
            )
        joint = model.joints[model.getJointId(name)]
        if joint.nq != 1:
            raise ModelFormatError(f"{source}: [assembly] {quoted(name, 40)[1:-1]}: only 1-DOF joints take a value")
        prismatic = joint.shortname().startswith("JointModelP")
        q[joint.idx_q] = value * (factor if prismatic else 1.0)
    return q


SIDECAR_SCALE = 20.0
"""A sidecar point farther than this times the URDF's reach (and than 1 m) from its link is taken as a unit slip."""

SMALLEST_REACH = 2e-3
"""A model whose joints all lie within this [m] of its base after ``unit = "mm"`` is most likely in metres already."""


def _check_sidecar_scale(model: pin.Model, extension: ModelExtension, source: str) -> list[str]:
    """Refuse sidecar points far beyond the URDF's size (a sidecar in millimetres); warn of a URDF made tiny by ``unit``.

    Raises:
        ModelTopologyError: naming the sidecar, the entry and the key.

    """
    data = model.createData()
    pin.forwardKinematics(model, data, pin.neutral(model))
    reach = max((float(np.linalg.norm(data.oMi[j].translation)) for j in range(1, model.njoints)), default=0.0)
    notes = []
    if extension.sidecar is not None and extension.unit != "m" and reach < SMALLEST_REACH:
        notes.append(
            f'unit = "{extension.unit}" in {extension.sidecar} scales the URDF too: its joints now lie within {reach:.3g} m of its base; '
            "if the URDF is in metres already, give the sidecar's positions in metres and leave unit out"
        )
    if extension.sidecar is None:
        return notes
    limit = max(SIDECAR_SCALE * reach, 1.0)
    entries = [
        (c.label, key, point) for c in extension.closures for key, point in (("xyz1", c.point1), ("xyz2", c.point2)) if point is not None
    ]
    entries.append(("[platform]", "xyz", extension.platform.point))
    for where, key, point in entries:
        distance = float(np.linalg.norm(point))
        if where.startswith("[") and distance > limit:
            raise ModelTopologyError(
                f"{extension.sidecar}: {where}: {key} is {distance:.4g} m from its link's origin, while the joints of {source} lie "
                f"within {reach:.3g} m of its base: is the sidecar written in millimetres? Its positions are in the URDF's unit "
                '(metres; unit = "mm" would read the URDF in millimetres too)'
            )
    return notes


def _closures_at(model: pin.Model, extension: ModelExtension, q: np.ndarray, source: str) -> tuple[tuple[ClosureSpec, ...], object]:
    """The closures with every offset explicit (left-out ones from the configuration ``q``), and their constraint models."""
    data = model.createData()
    pin.framesForwardKinematics(model, data, q)
    links = [f.name for f in model.frames if f.type == pin.FrameType.BODY]
    closures = []
    constraint_models = pin.StdVec_RigidConstraintModel()
    for closure in extension.closures:
        for end, link in (("link1", closure.link1), ("link2", closure.link2)):
            if not model.existBodyName(link):
                raise ModelTopologyError(extension.missing_link(source, closure.label, end, link, links))
        frame1 = model.frames[model.getBodyId(closure.link1)]
        frame2 = model.frames[model.getBodyId(closure.link2)]
        rotation1 = pin.rpy.rpyToMatrix(*closure.rpy1) if closure.rpy1 is not None else np.eye(3)
        local1 = pin.SE3(rotation1, np.array(closure.point1))
        seen = data.oMf[model.getBodyId(closure.link2)].actInv(data.oMf[model.getBodyId(closure.link1)] * local1)
        point2 = np.array(closure.point2) if closure.point2 is not None else seen.translation
        if closure.type == "fixed":
            rotation2 = pin.rpy.rpyToMatrix(*closure.rpy2) if closure.rpy2 is not None else seen.rotation
            local2 = pin.SE3(rotation2, point2)
            rpy1: Point | None = _point(matrix_to_rpy(rotation1))
            rpy2: Point | None = _point(matrix_to_rpy(rotation2))
            kind = pin.ContactType.CONTACT_6D
        else:
            local2 = pin.SE3(np.eye(3), point2)
            rpy1 = rpy2 = None
            kind = pin.ContactType.CONTACT_3D
        cm = pin.RigidConstraintModel(
            kind,
            model,
            frame1.parentJoint,
            frame1.placement * local1,
            frame2.parentJoint,
            frame2.placement * local2,
            pin.ReferenceFrame.LOCAL,
        )
        cm.name = closure.name
        constraint_models.append(cm)
        closures.append(
            replace(
                closure, point2=_point(point2), rpy1=None if rpy1 is None else _point(rpy1), rpy2=None if rpy2 is None else _point(rpy2)
            )
        )
    return tuple(closures), constraint_models


def _gaps(model: pin.Model, constraint_models: object, q: np.ndarray) -> dict[str, float]:
    """Each closure's gap at ``q``: the distance of its points [m], or for a weld the larger of that and its angle [rad]."""
    data = model.createData()
    distances = closure_gaps(model, data, constraint_models, q)
    angles = closure_angles(model, data, constraint_models, q)
    names = [cm.name for cm in constraint_models]  # type: ignore[attr-defined]
    return {name: float(max(d, a)) for name, d, a in zip(names, distances, angles, strict=True)}


def _gap_text(gap: float) -> str:
    """A closure's gap as the message prints it: ``closed`` below the tolerance (where only rounding is left), else 4 digits."""
    return "closed" if gap <= GAP_TOLERANCE else f"{gap:.4g}"


def _joint_values(model: pin.Model, q: np.ndarray) -> dict[str, np.ndarray]:
    return {model.names[j]: q[model.joints[j].idx_q : model.joints[j].idx_q + model.joints[j].nq] for j in range(1, model.njoints)}


def _point(values: object) -> Point:
    x, y, z = (float(v) for v in values)  # type: ignore[attr-defined]
    return (x, y, z)


def _format(values: Point) -> str:
    return " ".join(f"{v:.17g}" for v in values)


def extension_elements(extension: ModelExtension) -> list[Element]:
    """The parastiff extension elements (``<loop_closure>``, ``<limb>``, ``<platform>``, ``<joint_axes>``) of ``extension``."""
    out = []
    for closure in extension.closures:
        el = Element("loop_closure", {"name": closure.name, "type": closure.type})
        for tag, link, point, rpy in (
            ("link1", closure.link1, closure.point1, closure.rpy1),
            ("link2", closure.link2, closure.point2, closure.rpy2),
        ):
            end = SubElement(el, tag, {"link": link})
            if point is not None:
                end.set("xyz", _format(point))
            if rpy is not None and closure.type == "fixed":
                end.set("rpy", _format(rpy))
        out.append(el)
    for limb in extension.limbs:
        el = Element("limb", {"name": limb.name})
        if limb.carries_platform:
            el.set("carries_platform", "true")
        else:
            el.set("closure", str(limb.closure))
        for cone, angle in (("base_cone", limb.base_cone), ("platform_cone", limb.platform_cone)):
            if angle is not None:
                el.set(cone, f"{angle:.17g}")  # rad
        if limb.actuated is not None:
            el.set("actuated", limb.actuated)
        if limb.actuator_stiffness is not None:
            el.set("actuator_stiffness", f"{limb.actuator_stiffness:.17g}")  # N m/rad
        el.extend(limb_elements(limb))
        if limb.damping is not None:
            SubElement(el, "damping", {"axial": f"{limb.damping:.17g}"})  # N s/m
        out.append(el)
    out.append(Element("platform", {"link": extension.platform.link, "xyz": _format(extension.platform.point)}))
    if extension.axis_tolerance is not None and math.isfinite(extension.axis_tolerance):
        out.append(Element("joint_axes", {"tolerance": f"{extension.axis_tolerance:.17g}"}))
    return out
