"""The model doctor behind ``parastiff check``: every problem of a description in one run, and a sidecar skeleton.

:func:`diagnose` reads the file, repairs what the loader repairs (noting it), and
then looks at the tree on its own (joints that group into U and S joints, open
leg ends, a candidate platform link) and at the extension or sidecar (links and
closures named, assembly, the full load). Each finding is a :class:`Finding`
with the element it is about, what was measured and the fix. When the file has
no extension, :func:`sidecar_skeleton` writes the TOML that would make it
loadable as far as the tree tells.
"""

from __future__ import annotations

import warnings
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from xml.etree.ElementTree import Element, tostring

import numpy as np
import pinocchio as pin

from ..errors import ModelFormatError, ModelRepairWarning, ParastiffError
from ..kinematics.joints import group_joints, joint_axis, joint_kind
from ..kinematics.urdf_model import build_pinocchio_model
from ..model import ModelExtension, has_extension, parse_urdf_xml, read_extension, read_sidecar
from ..model.limits import require_regular_file
from ..model.spec import DEFAULT_AXIS_TOLERANCE
from ..model.xml_extension import EXTENSION_TAGS
from ..validation import listed
from .load import ForeignDescription, default_sidecar, description_text, foreign_reader, is_readable_file, repair_declaration
from .urdf_tree import drop_foreign_elements, read_continuous_as_revolute, repair_for_urdfdom


@dataclass(frozen=True)
class Finding:
    """One thing the doctor found.

    Attributes:
        severity: "problem" (the file does not load because of it) or "note" (repaired on load).
        where: the element, table or joint it is about.
        message: what was measured, and the fix.

    """

    severity: str
    where: str
    message: str


@dataclass(frozen=True)
class LegChain:
    """A chain of joints from the base to a leaf of the tree, as the doctor reads it.

    Attributes:
        end_link: the last link of the chain (an open leg end, or the platform's carrier end).
        end_links: every link rigidly attached to the chain's last joint.
        joints: the joint names, base to tip.
        groups: their grouping into U, S, P and others ("U-P-S", ...).
        base_centre: the first group's centre [m] when it is a U or S, else None.
        tip_centre: the last group's centre [m] when it is an S, else None.
        end_point: the end link's origin at q = 0 [m].
        miss: the largest distance [m] by which a run of 2 or 3 revolute joints misses
            a common point without meeting (0 when every run meets).
        tolerance: the distance [m] within which axes counted as meeting.

    """

    end_link: str
    end_links: tuple[str, ...]
    joints: tuple[str, ...]
    groups: str
    base_centre: np.ndarray | None
    tip_centre: np.ndarray | None
    end_point: np.ndarray
    miss: float = 0.0
    tolerance: float = 0.0


@dataclass(frozen=True)
class Diagnosis:
    """The doctor's report on one description.

    Attributes:
        source: the file.
        findings: every problem and note, in the order found.
        legs: the leg chains read off the tree.
        platform_candidate: the link most likely to be the platform, or None (then it must be created).
        loads: whether the description loads as it is (with its sidecar).
        skeleton: a sidecar that would make it loadable, when it has no extension.

    """

    source: str
    findings: tuple[Finding, ...]
    legs: tuple[LegChain, ...] = ()
    platform_candidate: str | None = None
    loads: bool = False
    skeleton: str | None = field(default=None)

    @property
    def problems(self) -> tuple[Finding, ...]:
        """The findings that stop the file from loading."""
        return tuple(f for f in self.findings if f.severity == "problem")


def diagnose(
    path: str | Path, sidecar: str | Path | None = None, package_dirs: tuple[str, ...] = (), xacro_args: Mapping[str, str] | None = None
) -> Diagnosis:
    """Examine a description (and its sidecar); see the module docstring.

    Raises:
        ModelFormatError: the file cannot be read or parsed at all (nothing else can be said).

    """
    path = Path(path)
    source = str(path)
    require_regular_file(path, "model file")  # a FIFO or a device is unreadable (exit 2), before anything opens it
    if sidecar is not None:
        require_regular_file(Path(sidecar), "sidecar")
    if foreign_reader(path) is not None:
        return _diagnose_foreign(path, sidecar, package_dirs)
    text, repaired = repair_declaration(description_text(path, package_dirs, xacro_args))
    robot = parse_urdf_xml(text, source)
    findings = [Finding("note", "<?xml?>", note) for note in repaired]
    tree = _tree_copy(robot)
    for note in drop_foreign_elements(tree, keep=()) + read_continuous_as_revolute(tree) + repair_for_urdfdom(tree):
        findings.append(Finding("note", "URDF", note))
    try:
        model = build_pinocchio_model(tostring(tree, encoding="unicode"), source)
    except ModelFormatError as exc:
        findings.append(Finding("problem", "URDF", str(exc)))
        return Diagnosis(source, tuple(findings))
    if sidecar is None and not has_extension(robot) and is_readable_file(default_sidecar(path)):
        sidecar = default_sidecar(path)
    extension = None
    if sidecar is not None or has_extension(robot):
        try:
            extension = read_sidecar(Path(sidecar)) if sidecar is not None else read_extension(robot, source)
        except ParastiffError as exc:
            findings.append(Finding("problem", "sidecar" if sidecar is not None else "extension", str(exc)))
    tolerance = extension.axis_tolerance if extension is not None and extension.axis_tolerance is not None else None
    legs, candidate = read_legs(model, tolerance)
    if extension is not None and extension.platform.link:  # the file or sidecar names it: that is the platform
        candidate = extension.platform.link
    findings += [f for leg in legs for f in _leg_findings(leg)]
    not_legs = mechanism_finding(legs)
    if not_legs is not None:
        findings.append(not_legs)
    if extension is None and not_legs is not None:  # no sidecar can make it load: no skeleton
        return Diagnosis(source, tuple(findings), legs, candidate)
    if extension is None:
        if sidecar is None and not has_extension(robot):
            findings.append(
                Finding(
                    "problem",
                    "extension",
                    f"no <loop_closure>/<limb>/<platform> elements and no sidecar (looked for {default_sidecar(path)}); "
                    "the skeleton below is a start: check its closures and fill in the limbs' material",
                )
            )
            misses = [leg.miss for leg in legs if 0.0 < leg.miss < 1e-4]
            if misses:  # read the chains again as the suggested tolerance will group them
                legs, candidate = read_legs(model, suggested_tolerance(max(misses)))
            return Diagnosis(source, tuple(findings), legs, candidate, False, sidecar_skeleton(legs, candidate, max(misses, default=0.0)))
        return Diagnosis(source, tuple(findings), legs, candidate)
    findings += _extension_findings(model, extension, source)
    loaded = False
    try:
        from .load import load_mechanism

        with warnings.catch_warnings():
            warnings.simplefilter("ignore", ModelRepairWarning)
            mech = load_mechanism(path, sidecar=sidecar, package_dirs=package_dirs, xacro_args=xacro_args)
        _ = mech.home().stiffness_matrix  # what keeps the home pose from a stiffness (a leg's data), said as it is
        loaded = True
        if mech.design_rank < 6:
            findings.append(Finding("problem", "design", mech.singular_design_message))
    except ParastiffError as exc:
        message = str(exc)
        if not any(f.message in message or message in f.message for f in findings if f.severity == "problem"):
            findings.append(Finding("problem", "load", message))
    problems = any(f.severity == "problem" for f in findings)
    return Diagnosis(source, tuple(findings), legs, candidate, loaded and not problems)


def _diagnose_foreign(path: Path, sidecar: str | Path | None, package_dirs: tuple[str, ...]) -> Diagnosis:
    """An SDF or MJCF file: what reading it chose (notes, loops, leg chains, platform), a skeleton without a sidecar, and whether it loads."""
    import importlib

    from .load import load_mechanism

    source = str(path)
    module = foreign_reader(path)
    assert module is not None
    try:
        description: ForeignDescription = importlib.import_module(f"{__package__}.{module}").read(path, tuple(package_dirs))
    except ParastiffError as exc:
        return Diagnosis(source, (Finding("problem", "file", str(exc)),))
    findings = [Finding("note", "file", note) for note in description.notes]
    if description.closures:
        findings.append(Finding("note", "loops", f"read as closures: {listed(c.name for c in description.closures)}"))
    legs: tuple[LegChain, ...] = ()
    candidate = description.platform
    try:
        tree = _tree_copy(description.robot)
        drop_foreign_elements(tree, keep=())
        legs, guessed = read_legs(build_pinocchio_model(tostring(tree, encoding="unicode"), source))
        candidate = candidate or guessed
    except ParastiffError:
        pass  # the load below says what is wrong
    if sidecar is None and is_readable_file(default_sidecar(path)):
        sidecar = default_sidecar(path)
    if sidecar is None:
        findings.append(
            Finding(
                "problem",
                "sidecar",
                f"the file states its loops but not its limbs' material and section (looked for {default_sidecar(path)}); "
                "the skeleton below is a start: set each limb's material and section",
            )
        )
        return Diagnosis(source, tuple(findings), legs, candidate, False, foreign_skeleton(description, path, candidate, legs))
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always", ModelRepairWarning)
            mech = load_mechanism(path, sidecar=sidecar, package_dirs=package_dirs)
        known = {f.message for f in findings}
        for w in caught:
            if issubclass(w.category, ModelRepairWarning):
                for note in str(w.message).removeprefix(f"{path}: ").split("; "):
                    if note not in known and not any(note in k for k in known):
                        findings.append(Finding("note", "file", note))
        _ = mech.home().stiffness_matrix  # what keeps the home pose from a stiffness (a leg's data), said as it is
        if mech.design_rank < 6:
            findings.append(Finding("problem", "design", mech.singular_design_message))
    except ParastiffError as exc:
        findings.append(Finding("problem", "load", str(exc)))
    return Diagnosis(source, tuple(findings), legs, candidate, not any(f.severity == "problem" for f in findings))


def foreign_skeleton(description: ForeignDescription, path: Path, candidate: str | None = None, legs: tuple[LegChain, ...] = ()) -> str:
    """A TOML sidecar for an SDF or MJCF file: a [[limb]] for every loop the file states, and for the leg that carries the platform.

    The closures and the platform come from the file (or, when it names no platform, the
    doctor's ``candidate``); the skeleton names them and leaves the elastic data to the user
    (steel and a 20 mm rod as placeholders; a crank's motor stiffness when no chain has a slide).
    """
    lines = [
        f"# parastiff sidecar written by `parastiff check` for {path.name}: the loops and the platform come from the file;",
        "# set each limb's material and section",
        "",
    ]
    platform = description.platform or candidate
    if description.platform is None:
        shown = f'"{candidate}"   # the link the legs end at: check' if candidate else '"..."   # the file names no platform body: name it'
        lines += ["[platform]", f"link = {shown}", ""]
    children = [(el.find("child"), el.get("type")) for el in description.robot.iter("joint")]
    carried = platform is not None and any(
        child is not None and child.get("link") == platform and kind != "floating" for child, kind in children
    )
    cranks = bool(legs) and not any("P" in leg.groups.split("-") for leg in legs)
    ends: list[str | None] = ([None] if carried else []) + [closure.name for closure in description.closures]
    for k, closure in enumerate(ends, start=1):
        lines += ["[[limb]]", f'name = "leg{k}"']
        if closure is None:
            lines += ["carries_platform = true       # the leg the platform hangs from in the tree"]
        else:
            lines += [f'closure = "{closure}"']
        if cranks:
            lines += ['actuator_stiffness = "50 Nm/rad"   # the crank\'s motor and gearbox: set yours']
        lines += [
            "young = 2.1e11                # [Pa] steel: set yours",
            "shear = 8.0e10                # [Pa] (a leg that carries a torque twists its rod)",
            "diameter = 0.02               # [m] solid rod: set yours (or area = ...)",
            "",
        ]
    return "\n".join(lines)


def _tree_copy(robot: Element) -> Element:
    copy = Element(robot.tag, robot.attrib)
    for child in robot:
        if isinstance(child.tag, str) and child.tag not in EXTENSION_TAGS:
            copy.append(child)
    return copy


def read_legs(model: pin.Model, tolerance: float | None = None) -> tuple[tuple[LegChain, ...], str | None]:
    """The chains from the base to every leaf joint, and a candidate platform link.

    ``tolerance`` [m] is the distance within which joint axes meet (default: 1e-6 x
    the largest joint-origin distance from the base origin).

    The candidate is the body on a floating joint, else the body with the most
    bodies rigidly attached to it at the end of one chain (the platform a CAD
    export hangs from one leg), else None. The base (a body fixed to the root, the
    legs' mounts bolted to it) is never the platform.
    """
    data = model.createData()
    pin.framesForwardKinematics(model, data, pin.neutral(model))
    children: dict[int, list[int]] = {j: [] for j in range(model.njoints)}
    for j in range(1, model.njoints):
        children[model.parents[j]].append(j)
    bodies: dict[int, list[pin.Frame]] = {j: [] for j in range(model.njoints)}
    for frame in model.frames:
        if frame.type == pin.FrameType.BODY:
            bodies[frame.parentJoint].append(frame)
    floating = [j for j in range(1, model.njoints) if model.joints[j].shortname() == "JointModelFreeFlyer"]
    if floating:
        candidate: str | None = bodies[floating[0]][0].name if bodies[floating[0]] else None
    else:  # the body with the most links bolted to it (fixed joints), at least three
        attached: dict[int, int] = {}
        for frame in model.frames:
            parent = model.frames[frame.parentFrame]
            if frame.type == pin.FrameType.FIXED_JOINT and parent.type == pin.FrameType.BODY and parent.parentJoint != 0:
                attached[frame.parentFrame] = attached.get(frame.parentFrame, 0) + 1
        best = max(attached, key=lambda f: attached[f], default=None)
        candidate = model.frames[best].name if best is not None and attached[best] >= 3 else None
        if candidate is None:
            candidate = _central_end(model, data, [j for j in range(1, model.njoints) if not children[j]], bodies)
    legs = []
    if tolerance is None:
        reach = max((float(np.linalg.norm(data.oMi[j].translation)) for j in range(1, model.njoints)), default=1e-3)
        tolerance = DEFAULT_AXIS_TOLERANCE * reach
    for leaf in [j for j in range(1, model.njoints) if not children[j] and j not in floating]:
        path = []
        j = leaf
        while j != 0:
            path.append(j)
            j = model.parents[j]
        path.reverse()
        if any(joint_kind(model, j) is None for j in path):
            continue
        groups = group_joints([joint_axis(model, data, j) for j in path], tolerance)
        end = bodies[leaf][-1] if bodies[leaf] else None
        if end is None:
            continue
        legs.append(
            LegChain(
                end_link=end.name,
                end_links=tuple(b.name for b in bodies[leaf]),
                joints=tuple(model.names[j] for j in path),
                groups="-".join(g.kind for g in groups),
                base_centre=groups[0].centre if groups[0].kind in ("U", "S") else None,
                tip_centre=groups[-1].centre if groups[-1].kind == "S" else None,
                miss=max((g.miss for g in groups if g.kind in ("2R", "3R")), default=0.0),
                tolerance=tolerance,
                end_point=data.oMf[model.getFrameId(end.name, pin.FrameType.BODY)].translation.copy(),
            )
        )
    return tuple(legs), candidate


def _central_end(model: pin.Model, data: pin.Data, leaves: list[int], bodies: dict[int, list[pin.Frame]]) -> str | None:
    """A chain-end body sitting amid the other chains' ends (a platform hung from one leg), or None.

    It must be nearer to the centroid of the other ends than half their mean distance
    from it; leg tips on a circle never are.
    """
    ends = [
        (bodies[j][-1].name, data.oMf[model.getFrameId(bodies[j][-1].name, pin.FrameType.BODY)].translation) for j in leaves if bodies[j]
    ]
    if len(ends) < 4:
        return None
    for name, point in ends:
        others = np.array([p for n, p in ends if n != name])
        centre = others.mean(axis=0)
        spread = float(np.linalg.norm(others - centre, axis=1).mean())
        if spread > 0 and float(np.linalg.norm(point - centre)) < 0.5 * spread:
            return name
    return None


def mechanism_finding(legs: tuple[LegChain, ...]) -> Finding | None:
    """One problem, in one line, when the chains are not legs of a US/UPS-like manipulator, else None.

    Two kinds: a chain of several prismatic joints in series (a Cartesian stage driving the
    platform, as a delta's model may carry it), and chains whose revolute joints all have
    parallel axes (planar arms: no U or S joint, so no leg a ball or U joint ends).
    """
    stages = [leg for leg in legs if leg.groups.split("-").count("P") > 1]
    planar = [leg for leg in legs if leg.miss == float("inf")]
    if not stages and len(planar) < 2:
        return None
    parts = []
    if stages:
        stage = stages[0]
        parts.append(
            f"the chain {', '.join(stage.joints[:4])} has {stage.groups.split('-').count('P')} prismatic joints in series "
            "(a Cartesian stage, not a leg)"
        )
    if planar:
        more = f" and {len(planar) - 1} more" if len(planar) > 1 else ""
        parts.append(f"the chains {', '.join(planar[0].joints[:4])}{more} have parallel revolute axes (planar arms: no U or S joint)")
    return Finding(
        "problem",
        "mechanism",
        "not a US/UPS mechanism: " + ", and ".join(parts) + "; a leg is a serial chain of revolute and prismatic joints "
        "with one actuated joint, ending at the platform in a ball or U joint",
    )


def _leg_findings(leg: LegChain) -> list[Finding]:
    """A note for a chain whose revolute axes miss each other: it loads as a general leg, analysed exactly."""
    if leg.miss == 0.0:
        return []
    if not np.isfinite(leg.miss):
        return [
            Finding(
                "note",
                f"joints {', '.join(leg.joints)}",
                f"revolute joints of the chain to {leg.end_link} have dependent axes (grouped {leg.groups})",
            )
        ]
    return [
        Finding(
            "note",
            f"joints {', '.join(leg.joints)}",
            f"revolute joints of the chain to {leg.end_link} miss each other by {leg.miss:.3g} m "
            f"(tolerance {leg.tolerance:.3g} m; grouped {leg.groups}): a general leg, analysed exactly from its joint twists; "
            f"to idealise them as U or S joints set axis_tolerance = {suggested_tolerance(leg.miss):.1g} [m] in the sidecar",
        )
    ]


def suggested_tolerance(miss: float) -> float:
    """An axis tolerance [m] with a margin over a measured miss: twice it, rounded up to one digit."""
    doubled = float(f"{2.0 * miss:.12g}")  # a round miss (5e-5) measured a few ulp either side suggests one tolerance
    exponent = np.floor(np.log10(doubled))
    return float(np.ceil(round(doubled / 10**exponent, 9)) * 10**exponent)


def _extension_findings(model: pin.Model, extension: ModelExtension, source: str) -> list[Finding]:
    out = []
    ordered = [f.name for f in model.frames if f.type == pin.FrameType.BODY]
    links = set(ordered)
    ext = extension
    platform = ext.platform
    if not platform.create and platform.link not in links:
        where = "[platform]" if ext.sidecar is not None else "<platform>"
        file, message = ext.missing_link_parts(source, where, "link", platform.link, ordered)
        out.append(Finding("problem", file, f"{message}; or create = true to add it"))
    closure_names = {c.name for c in ext.closures}
    for closure in ext.closures:
        for end, link in (("link1", closure.link1), ("link2", closure.link2)):
            if link not in links and not (platform.create and link == platform.link):
                out.append(Finding("problem", *ext.missing_link_parts(source, closure.label, end, link, ordered)))
    for limb in ext.limbs:
        if limb.closure is not None and limb.closure not in closure_names:
            out.append(Finding("problem", ext.defined_in(limb.label, source), limb.closure_reference(ext.closures)))
    return out


def sidecar_skeleton(legs: tuple[LegChain, ...], candidate: str | None, miss: float = 0.0) -> str:
    """A TOML sidecar for a tree with no extension, from its leg chains and platform candidate.

    ``miss`` [m]: the largest amount by which axes that should meet (CAD rounding) miss each other.
    """
    lines = ["# parastiff sidecar written by `parastiff check`: check every closure, then set each limb's material and section", ""]
    if miss > 0.0:
        lines += [
            f"axis_tolerance = {suggested_tolerance(miss):.1g}   # [m] joint axes miss each other by up to {miss:.2g} m (CAD rounding)",
            "",
        ]
    open_legs = [leg for leg in legs if candidate is None or candidate not in leg.end_links]
    carriers = [leg for leg in legs if candidate is not None and candidate in leg.end_links]
    lines += ["[platform]"]
    if candidate is None:
        tips = (
            np.array([leg.tip_centre if leg.tip_centre is not None else leg.end_point for leg in open_legs])
            if open_legs
            else np.zeros((1, 3))
        )
        centre = tips.mean(axis=0)
        lines += [
            'link = "platform"',
            "create = true                 # the URDF has no platform link",
            f"home_xyz = [{centre[0]:.6g}, {centre[1]:.6g}, {centre[2]:.6g}]   # the leg tips' centroid at q = 0 [m]",
            "home_rpy = [0.0, 0.0, 0.0]",
        ]
    else:
        lines += [f'link = "{candidate}"']
    lines += ["xyz = [0.0, 0.0, 0.0]           # reference point of D and W in the platform frame [m]", ""]
    for k, leg in enumerate(open_legs, start=1):
        name = f"leg{k}"
        lines += [f"# {name}: joints {', '.join(leg.joints)} ({leg.groups})"]
        if leg.base_centre is not None:
            a = leg.base_centre
            lines += [f"#   base joint centre A = [{a[0]:.6g}, {a[1]:.6g}, {a[2]:.6g}] m"]
        lines += ["[[closure]]", f'name = "{name}_closure"']
        if leg.tip_centre is not None:  # the leg holds its platform S: weld its end to the platform
            lines += ['type = "fixed"                # the leg already holds its platform S joint', f'link1 = "{leg.end_link}"']
        else:
            lines += [
                'type = "spherical"            # the platform S joint is this closure',
                f'link1 = "{leg.end_link}"',
                "xyz1 = [0.0, 0.0, 0.0]        # the S centre in link1's frame: check",
            ]
        lines += [f'link2 = "{candidate or "platform"}"', ""]
    for k in range(1, len(open_legs) + 1):
        lines += [
            "[[limb]]",
            f'name = "leg{k}"',
            f'closure = "leg{k}_closure"',
            "young = 2.1e11                # [Pa] steel: set yours",
            "diameter = 0.02               # [m] solid rod: set yours (or area = ...)",
            "",
        ]
    for leg in carriers:
        lines += [
            "[[limb]]",
            'name = "carrier"',
            "carries_platform = true       # the platform hangs from this leg in the tree",
            f"# joints {', '.join(leg.joints)}",
            "young = 2.1e11",
            "diameter = 0.02",
            "",
        ]
    return "\n".join(lines)
