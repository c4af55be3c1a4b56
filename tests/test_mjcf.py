"""MuJoCo MJCF files: loaded with their sidecar and checked against an independent K, Pinocchio's MJCF reader, and every refusal.

The files (tests/data/third_party/, each folder's SOURCE.md says where from):

- ``menagerie_stewart_platform``: mujoco_menagerie's Stewart platform (MIT), 6-UPS,
  eight bodies under ``<worldbody>``, a free platform, ``<weld site1 site2>``;
- ``mjcf_6ups_connect``: ours, the geometry of models/hexapod_6ups.urdf with
  ``<connect>`` by bodies and by sites, default classes in an included file,
  euler angles in degrees;
- ``mjcf_hanging_welds``: ours, after a hand-converted MJCF: the plate hung from
  leg 1, ``<weld body1 body2 relpose>`` that miss the drawn geometry by millimetres.

K is computed here from joint centres read off the file with a small pose
composition of its own (``pos`` with ``quat`` or ``euler``), nothing of parastiff's:
A_i the least-squares point of the base U axes (or the body origin both hinges go
through), B_i that of the tip S axes or the closure point, P the platform
reference point, and K = sum_i (E_i A_i / L_i) $_i $_i^T with
$_i = (s_i; (B_i - P) x s_i), s_i = (B_i - A_i) / L_i (paper eqs. 5, 8, 11).
"""

from __future__ import annotations

import math
import re
import shutil
import tomllib
import warnings
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

import parastiff
from parastiff.cli.main import main
from parastiff.errors import ModelFormatError, ModelRepairWarning, ModelTopologyError
from parastiff.importing.load import foreign_reader
from parastiff.importing.mjcf import read

from .reference import rotation

DATA = Path(__file__).resolve().parent / "data" / "third_party"
MENAGERIE = DATA / "menagerie_stewart_platform" / "stewart_platform.xml"
OWN = DATA / "mjcf_6ups_connect" / "hexapod_6ups_connect.xml"
HANGING = DATA / "mjcf_hanging_welds" / "hexapod_hanging_welds.xml"
UNASSEMBLED = DATA / "mjcf_sps_unassembled" / "stewart_sps_unassembled.xml"

K_RELATIVE = 1e-9
"""|K - K_independent|_F / |K_independent|_F: both sides chain the same rotations and
translations in double precision (measured 1.4e-16 .. 4.1e-16); a 1 um error in one
joint centre changes K by about 1e-7 relative in these models."""

SAME_K = 1e-12
"""A normalised URDF written and read back: the same numbers printed to 17 digits."""

PLACEMENT = 1e-9
"""[m, rad] joint frames at qpos0 from parastiff's URDF against Pinocchio's MJCF reader."""


# --- an MJCF pose composition of the test's own: pos with quat or euler, classes left to the caller ---


def quaternion(w: float, x: float, y: float, z: float) -> np.ndarray:
    w, x, y, z = np.array([w, x, y, z]) / math.sqrt(w * w + x * x + y * y + z * z)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def turn(axis: str, angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return {
        "x": np.array([[1, 0, 0], [0, c, -s], [0, s, c]]),
        "y": np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]]),
        "z": np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]),
    }[axis]


def numbers(element: ET.Element, key: str, default: str) -> np.ndarray:
    return np.array([float(v) for v in element.get(key, default).split()])


def local_pose(element: ET.Element, degrees: bool, sequence: str) -> np.ndarray:
    pose = np.eye(4)
    pose[:3, 3] = numbers(element, "pos", "0 0 0")
    if element.get("quat"):
        pose[:3, :3] = quaternion(*numbers(element, "quat", "1 0 0 0"))
    elif element.get("euler"):
        angles = numbers(element, "euler", "0 0 0") * (math.pi / 180.0 if degrees else 1.0)
        for letter, angle in zip(sequence, angles, strict=True):  # lower case: about the moving axes
            pose[:3, :3] = pose[:3, :3] @ turn(letter, angle) if letter.islower() else turn(letter.lower(), angle) @ pose[:3, :3]
    return pose


def world_frames(path: Path) -> tuple[dict[str, np.ndarray], dict[str, tuple[np.ndarray, np.ndarray]], dict[str, np.ndarray]]:
    """Bodies' and sites' world poses and hinge axis lines (point, direction) at qpos0, as the file writes them."""
    root = ET.parse(path).getroot()
    compiler = root.find("compiler")
    degrees = compiler is None or compiler.get("angle", "degree") == "degree"
    sequence = "xyz" if compiler is None else compiler.get("eulerseq", "xyz")
    bodies, joints, sites = {}, {}, {}

    def walk(element: ET.Element, frame: np.ndarray) -> None:
        for body in element.findall("body"):
            pose = frame @ local_pose(body, degrees, sequence)
            bodies[body.get("name")] = pose
            for joint in body.findall("joint"):
                point = pose @ np.append(numbers(joint, "pos", "0 0 0"), 1.0)
                direction = pose[:3, :3] @ numbers(joint, "axis", "0 0 1")
                joints[joint.get("name")] = (point[:3], direction / np.linalg.norm(direction))
            for site in body.findall("site"):
                sites[site.get("name")] = pose @ local_pose(site, degrees, sequence)
            walk(body, pose)

    walk(root.find("worldbody"), np.eye(4))
    return bodies, joints, sites


def meeting_point(lines: list[tuple[np.ndarray, np.ndarray]]) -> np.ndarray:
    """The point nearest (least squares) to the lines (point, unit direction)."""
    a = sum(np.eye(3) - np.outer(d, d) for _, d in lines)
    b = sum((np.eye(3) - np.outer(d, d)) @ p for p, d in lines)
    return np.linalg.solve(a, b)


def stiffness(a: np.ndarray, b: np.ndarray, p: np.ndarray, ea: np.ndarray) -> np.ndarray:
    """K = sum_i (E_i A_i / L_i) $_i $_i^T, $_i = (s_i; (B_i - P) x s_i)."""
    legs = b - a
    lengths = np.linalg.norm(legs, axis=1)
    s = legs / lengths[:, None]
    screws = np.hstack([s, np.cross(b - p, s)])
    return (screws.T * (ea / lengths)) @ screws


def axial_rigidity(sidecar: Path) -> np.ndarray:
    """E_i A_i [N] of the sidecar's limbs, in their order (solid circles)."""
    limbs = tomllib.loads(sidecar.read_text())["limb"]
    return np.array([limb["young"] * math.pi * limb["diameter"] ** 2 / 4.0 for limb in limbs])


def relative(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.linalg.norm(a - b) / np.linalg.norm(b))


def load_quietly(path: Path, **kwargs: object) -> parastiff.Mechanism:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ModelRepairWarning)
        return parastiff.load(path, **kwargs)  # type: ignore[arg-type]


# --- the three files ---


def test_menagerie_loads_and_its_k_at_home_matches_the_joint_centres_of_the_file():
    mech = load_quietly(MENAGERIE)
    assert mech.layout == "floating" and [limb.type for limb in mech.limbs] == ["UPS"] * 6
    bodies, joints, _ = world_frames(MENAGERIE)
    a = np.array([meeting_point([joints[f"joint_c2_{i}"], joints[f"joint_lb_{i}"]]) for i in range(1, 7)])
    b = np.array(
        [meeting_point([joints[f"joint_c1_{6 + i}"], joints[f"joint_c2_{6 + i}"], joints[f"joint_c1_{12 + i}"]]) for i in range(1, 7)]
    )
    p = bodies["upper"][:3, 3]  # the sidecar's [platform] xyz is 0
    expected = stiffness(a, b, p, axial_rigidity(MENAGERIE.with_suffix(".parastiff.toml")))
    assert np.allclose(mech.home_pose.position, p, atol=1e-12, rtol=0)
    assert relative(mech.home().stiffness_matrix, expected) < K_RELATIVE


def test_menagerie_joint_frames_at_qpos0_equal_pinocchios_mjcf_reader_once_the_worldbody_is_wrapped(tmp_path):
    pin = pytest.importorskip("pinocchio")
    # Pinocchio 4.1 reads only the first body under <worldbody> (here "base": nq = 0);
    # one jointless root body around them all is the documented way round it.
    text = MENAGERIE.read_text()
    wrapped = tmp_path / "wrapped.xml"
    wrapped.write_text(
        text.replace("<worldbody>", '<worldbody><body name="pinocchio_root">', 1).replace("</worldbody>", "</body></worldbody>", 1)
    )
    theirs = pin.buildModelAndConstraintsFromMJCF(str(wrapped))[0]
    qpos0 = next(item.data() for item in theirs.referenceConfigurations if item.key() == "qpos0")
    their_data = theirs.createData()
    pin.forwardKinematics(theirs, their_data, qpos0)
    ours = pin.buildModelFromXML(ET.tostring(read(MENAGERIE).robot, encoding="unicode"))
    our_data = ours.createData()
    pin.forwardKinematics(ours, our_data, pin.neutral(ours))
    assert theirs.njoints == ours.njoints == 38  # 36 leg joints, the free joint, the universe
    for j in range(1, theirs.njoints):
        mine = our_data.oMi[ours.getJointId(theirs.names[j])]
        theirs_j = their_data.oMi[j]
        assert np.linalg.norm(mine.translation - theirs_j.translation) < PLACEMENT, theirs.names[j]
        assert np.linalg.norm(pin.log3(theirs_j.rotation.T @ mine.rotation)) < PLACEMENT, theirs.names[j]


def test_every_body_under_worldbody_is_kept():
    robot = read(MENAGERIE).robot
    under_world = [j.find("child").get("link") for j in robot.findall("joint") if j.find("parent").get("link") == "world"]
    assert under_world == ["base", *(f"cardan1_{i}" for i in range(1, 7)), "upper"]
    assert [j.get("type") for j in robot.findall("joint") if j.get("name") == "upper_joint"] == ["floating"]


def test_own_connect_file_gives_the_k_of_its_joint_centres_and_of_the_builtin_hexapod():
    mech = load_quietly(OWN)
    bodies, _, sites = world_frames(OWN)
    a = np.array([bodies[f"leg{i}_cylinder"][:3, 3] for i in range(1, 7)])  # both hinges go through the body origin
    root = ET.parse(OWN).getroot()
    b = []
    for connect in root.find("equality"):
        if connect.get("site1"):
            b.append(sites[connect.get("site1")][:3, 3])
        else:
            b.append((bodies[connect.get("body1")] @ np.append(numbers(connect, "anchor", "0 0 0"), 1.0))[:3])
    p = bodies["platform"][:3, 3]
    expected = stiffness(a, np.array(b), p, axial_rigidity(OWN.with_suffix(".parastiff.toml")))
    assert relative(mech.home().stiffness_matrix, expected) < K_RELATIVE
    assert relative(mech.home().stiffness_matrix, parastiff.load("hexapod_6ups").home().stiffness_matrix) < K_RELATIVE


def test_an_sps_written_with_vertical_legs_is_assembled_to_its_platform_and_k_is_that_of_its_joint_centres():
    # Structure of anonymouseea/Stewart-mujoco (SOURCE.md): ball + slide legs standing vertical at
    # qpos0, the platform a second root body on a free joint. The free body holds its pose; the legs
    # tilt to reach it, so K follows the ball centres and the platform's sites as the file writes them.
    with pytest.warns(ModelRepairWarning, match=r"assembled the loops from the author's configuration \(largest gap 0\.102"):
        mech = parastiff.load(UNASSEMBLED)
    assert mech.layout == "floating" and [limb.type for limb in mech.limbs] == ["SPS"] * 6
    bodies, _, sites = world_frames(UNASSEMBLED)
    a = np.array([bodies[f"tui_{i}"][:3, 3] for i in range(1, 7)])  # a ball joint sits at its body's origin
    b = np.array([sites[f"shangjia_{i}_tip"][:3, 3] for i in range(1, 7)])
    p = bodies["shangjia"][:3, 3]
    expected = stiffness(a, b, p, axial_rigidity(UNASSEMBLED.with_suffix(".parastiff.toml")))
    assert np.allclose(mech.home_pose.position, p, atol=1e-12, rtol=0)
    assert relative(mech.home().stiffness_matrix, expected) < K_RELATIVE


def test_hanging_welds_are_assembled_and_k_follows_the_relposes_as_written():
    with pytest.warns(ModelRepairWarning, match=r"assembled the loops from the author's configuration \(largest gap 0\.005"):
        mech = parastiff.load(HANGING)
    assert mech.layout == "hanging"
    bodies, _, _ = world_frames(HANGING)
    root = ET.parse(HANGING).getroot()
    a = np.array([bodies[f"yoke{i}"][:3, 3] for i in range(1, 7)])  # both U hinges at the yoke origin
    # B_i in the plate frame: the knuckle origin (all three S hinges go through it);
    # leg 1 from the tree, legs 2-6 from their weld: relpose = the plate's pose in the knuckle (identity quaternions)
    local = [np.linalg.solve(bodies["plate"], bodies["knuckle1"][:, 3])[:3]]
    local += [-numbers(weld, "relpose", "")[:3] for weld in root.find("equality")]
    reference = np.array([0.0, 0.0, -0.035])  # the sidecar's [platform] xyz
    r = rotation(*mech.home_pose.rpy)
    p = np.array(mech.home_pose.position)
    b = p + (np.array(local) - reference) @ r.T
    expected = stiffness(a, b, p, axial_rigidity(HANGING.with_suffix(".parastiff.toml")))
    assert relative(mech.home().stiffness_matrix, expected) < K_RELATIVE
    drawn = np.array([bodies[f"knuckle{i}"][:3, 3] for i in range(1, 7)])
    assert 0.001 < np.max(np.linalg.norm(b - drawn, axis=1)) < 0.01  # the loops moved by millimetres


@pytest.mark.parametrize("path", [MENAGERIE, OWN, HANGING, UNASSEMBLED], ids=lambda p: p.parent.name)
def test_import_writes_a_urdf_that_loads_to_the_same_k(tmp_path, path):
    out = tmp_path / "model.urdf"
    assert main(["import", str(path), "-o", str(out)]) == 0
    again = parastiff.load(out)
    assert relative(again.home().stiffness_matrix, load_quietly(path).home().stiffness_matrix) < SAME_K


@pytest.mark.parametrize("path", [MENAGERIE, OWN, HANGING, UNASSEMBLED], ids=lambda p: p.parent.name)
def test_info_and_check_read_the_file(capsys, path):
    assert main(["info", str(path)]) == 0
    out = capsys.readouterr().out
    assert "mobility: 6 DOF" in out and out.count("SPS" if path == UNASSEMBLED else "UPS") == 6
    assert main(["check", str(path)]) == 0
    assert "loads" in capsys.readouterr().out


# --- what the reader reads, on variants of our 6-UPS ---


@pytest.fixture
def own(tmp_path):
    """Write a variant of the 6-UPS file (with its included defaults and sidecar) and return its path."""
    for name in ("hexapod_defaults.xml", "hexapod_6ups_connect.parastiff.toml"):
        shutil.copy(OWN.parent / name, tmp_path / name)

    def write(text: str, name: str = "hexapod_6ups_connect.xml") -> Path:
        path = tmp_path / name
        path.write_text(text)
        if name != OWN.name:
            shutil.copy(OWN.with_suffix(".parastiff.toml"), path.with_name(path.name.removesuffix(".xml") + ".parastiff.toml"))
        return path

    return write


@pytest.fixture(scope="module")
def builtin_k() -> np.ndarray:
    return parastiff.load("hexapod_6ups").home().stiffness_matrix


LEG_BODY = re.compile(r'(<body name="leg\d_cylinder" childclass="leg" pos="[^"]+") euler="([^"]+)"')


def leg_rotation(euler: str) -> np.ndarray:
    yaw, pitch, roll = (math.radians(float(v)) for v in euler.split())
    return turn("z", yaw) @ turn("y", pitch) @ turn("x", roll)


def quaternion_of(r: np.ndarray) -> list[float]:
    w = math.sqrt(max(0.0, 1.0 + r[0, 0] + r[1, 1] + r[2, 2])) / 2.0
    return [w, (r[2, 1] - r[1, 2]) / (4 * w), (r[0, 2] - r[2, 0]) / (4 * w), (r[1, 0] - r[0, 1]) / (4 * w)]


def text_of(values: object) -> str:
    return " ".join(repr(float(v)) for v in values)  # type: ignore[attr-defined]


def orientation(kind: str, r: np.ndarray) -> str:
    """The leg body's rotation ``r`` written as attribute ``kind``."""
    if kind == "quat":
        return f'quat="{text_of(quaternion_of(r))}"'
    if kind == "axisangle":
        w, x, y, z = quaternion_of(r)
        angle = 2 * math.acos(w)
        return f'axisangle="{text_of([x, y, z, math.degrees(angle)])}"'
    if kind == "xyaxes":
        return f'xyaxes="{text_of([*r[:, 0], *(r[:, 1] * 2.0 + r[:, 0] * 0.3)])}"'
    if kind == "zaxis":  # turns the U about the leg, which moves neither A nor B
        return f'zaxis="{text_of(r[:, 2])}"'
    roll = math.atan2(r[2, 1], r[2, 2])
    pitch = math.atan2(-r[2, 0], math.hypot(r[0, 0], r[1, 0]))
    yaw = math.atan2(r[1, 0], r[0, 0])
    return f'euler="{text_of([math.degrees(roll), math.degrees(pitch), math.degrees(yaw)])}"'  # with eulerseq="XYZ": URDF's rpy


@pytest.mark.parametrize("kind", ["quat", "axisangle", "xyaxes", "zaxis", "euler XYZ"])
def test_every_orientation_attribute_gives_the_same_k(own, builtin_k, kind):
    text = OWN.read_text()
    text = LEG_BODY.sub(lambda m: f"{m.group(1)} {orientation(kind, leg_rotation(m.group(2)))}", text)
    if kind == "euler XYZ":
        text = text.replace('<compiler eulerseq="zyx"/>', '<compiler eulerseq="XYZ"/>')
    assert relative(load_quietly(own(text)).home().stiffness_matrix, builtin_k) < K_RELATIVE


def test_radians_read_as_radians(own, builtin_k):
    def in_radians(m: re.Match[str]) -> str:
        yaw, pitch, roll = (math.radians(float(v)) for v in m.group(2).split())
        return f'{m.group(1)} euler="{yaw!r} {pitch!r} {roll!r}"'

    text = LEG_BODY.sub(in_radians, OWN.read_text()).replace('<compiler eulerseq="zyx"/>', '<compiler eulerseq="zyx" angle="radian"/>')
    mech = load_quietly(own(text))
    assert relative(mech.home().stiffness_matrix, builtin_k) < K_RELATIVE
    # the included hinge range "-180 180" is now read in radians
    assert read(own(text)).robot.find("joint[@name='leg1_u1']/limit").get("upper") == "180"


def test_ball_joints_make_an_sps_with_the_papers_k(own):
    text = OWN.read_text()
    for i in range(1, 7):
        text = text.replace(
            f'<joint name="leg{i}_u1" class="cardan_x"/>\n      <joint name="leg{i}_u2" class="cardan_y"/>',
            f'<joint name="leg{i}_s" type="ball"/>',
        )
    with pytest.warns(ModelRepairWarning, match="ball joints read as three revolute joints about x, y, z: leg1_s, leg2_s"):
        mech = parastiff.load(own(text))
    assert [limb.type for limb in mech.limbs] == ["SPS"] * 6
    assert relative(mech.home().stiffness_matrix, parastiff.load("paper_6sps").home().stiffness_matrix) < K_RELATIVE


def test_frames_childclass_and_an_include_from_a_package_dir(own, builtin_k, tmp_path):
    text = OWN.read_text()
    # the legs inside a <frame> lifted by 0.1 m, each leg 0.1 m lower: nothing moves
    text = text.replace("    <!-- leg 1:", '    <frame pos="0 0 0.1" childclass="leg">\n    <!-- leg 1:', 1)
    text = text.replace('\n    <body name="platform"', '\n    </frame>\n    <body name="platform"', 1)
    text = re.sub(r'(<body name="leg\d_cylinder" childclass="leg" pos="\S+ \S+) 0.0"', r'\1 -0.1"', text)
    library = tmp_path / "library"
    library.mkdir()
    shutil.move(tmp_path / "hexapod_defaults.xml", library / "hexapod_defaults.xml")
    path = own(text)
    with pytest.raises(ModelFormatError, match=r'<include file="hexapod_defaults.xml">: no such file \(searched '):
        read(path)
    mech = load_quietly(path, package_dirs=[library])
    assert relative(mech.home().stiffness_matrix, builtin_k) < K_RELATIVE


def test_ref_and_limited_shift_and_drop_the_limits_but_not_the_geometry(own, builtin_k):
    text = OWN.read_text().replace('<joint name="leg1_p" class="actuated"/>', '<joint name="leg1_p" class="actuated" ref="0.05"/>')
    text = text.replace('<joint name="leg2_p" class="actuated"/>', '<joint name="leg2_p" class="actuated" limited="false"/>')
    text = text.replace('<joint name="leg3_u1" class="cardan_x"/>', '<joint name="leg3_u1" class="cardan_x" ref="90"/>')
    with pytest.warns(ModelRepairWarning, match="joint values counted from ref .*: leg1_p, leg3_u1"):
        mech = parastiff.load(own(text))
    assert relative(mech.home().stiffness_matrix, builtin_k) < K_RELATIVE
    assert mech.stroke("leg1") == pytest.approx([0.30 - 0.05, 0.60 - 0.05], abs=1e-12)
    assert mech.stroke("leg2")[1] > 1e3  # unlimited
    limit = read(own(text)).robot.find("joint[@name='leg3_u1']/limit")
    assert float(limit.get("lower")) == pytest.approx(-1.5 * math.pi) and float(limit.get("upper")) == pytest.approx(0.5 * math.pi)


def test_welds_without_relpose_hold_the_qpos0_pose(tmp_path):
    path = tmp_path / "welds.xml"
    path.write_text(re.sub(r' relpose="[^"]+"', "", HANGING.read_text()))
    shutil.copy(HANGING.with_suffix(".parastiff.toml"), tmp_path / "welds.parastiff.toml")
    closures = read(path).closures
    assert [(c.type, c.point2, c.rpy2) for c in closures] == [("fixed", None, None)] * 5  # left to the assembly (q = 0: qpos0)
    with warnings.catch_warnings():
        warnings.simplefilter("error", ModelRepairWarning)  # assembled as written: nothing to repair, no note of assembly
        warnings.filterwarnings("ignore", "(?s).*ignored \\(no part in stiffness\\)", ModelRepairWarning)
        mech = parastiff.load(path)
    bodies, _, _ = world_frames(path)
    a = np.array([bodies[f"yoke{i}"][:3, 3] for i in range(1, 7)])
    b = np.array([bodies[f"knuckle{i}"][:3, 3] for i in range(1, 7)])
    p = bodies["plate"][:3, 3] + np.array([0.0, 0.0, -0.035])
    assert np.allclose(mech.home_pose.position, p, atol=1e-12, rtol=0)
    assert relative(mech.home().stiffness_matrix, stiffness(a, b, p, axial_rigidity(HANGING.with_suffix(".parastiff.toml")))) < K_RELATIVE


def test_a_weld_with_torquescale_zero_holds_no_rotation(tmp_path):
    path = tmp_path / "welds.xml"
    path.write_text(HANGING.read_text().replace('<weld body1="knuckle2"', '<weld torquescale="0" body1="knuckle2"'))
    first = read(path).closures[0]
    assert (first.type, first.rpy1, first.rpy2) == ("spherical", None, None)
    assert first.point2 == (0.0, 0.0, 0.0)  # the weld point: anchor 0 in the plate, relpose's position in knuckle2


def test_geoms_become_visuals_and_what_stiffness_ignores_is_noted():
    description = read(OWN)
    rod = description.robot.find("link[@name='leg1_rod']")
    cylinder = rod.find("visual/geometry/cylinder")
    assert cylinder.get("radius") == "0.029999999999999999" and float(cylinder.get("length")) == pytest.approx(0.22440885310792738)
    assert "ignored (no part in stiffness): <actuator>, <light> (1)" in description.notes[-1]
    notes = "; ".join(read(MENAGERIE).notes)
    assert "8 bodies directly under <worldbody>" in notes and "the free body 'upper' is the platform" in notes
    assert "mesh geoms (44)" in notes and "<sensor>" in notes


def test_an_xml_file_goes_to_the_reader_its_root_element_names(tmp_path):
    urdf = tmp_path / "robot.xml"
    urdf.write_text('<?xml version="1.0"?>\n<!-- a URDF -->\n<robot name="r"><link name="base"/></robot>\n')
    mjcf = tmp_path / "model.xml"
    mjcf.write_text('<?xml version="1.0"?>\n<!-- <robot> in a comment -->\n<mujoco model="m"/>\n')
    assert foreign_reader(urdf) is None
    assert foreign_reader(mjcf) == "mjcf"
    assert foreign_reader(tmp_path / "any.mjcf") == "mjcf"
    assert foreign_reader(tmp_path / "missing.xml") is None


def test_inactive_and_other_equality_constraints_are_left_out_with_a_note(own):
    text = OWN.read_text().replace(
        "  </equality>",
        '    <joint joint1="leg1_p" joint2="leg2_p"/>\n    <connect name="spare" body1="leg1_rod" anchor="0 0 0" active="false"/>\n  </equality>',
    )
    notes = read(own(text)).notes
    assert "inactive equality constraints left out: spare" in notes
    assert "equality constraints other than connect and weld ignored: 1 <joint>" in notes


# --- refusals: each names the element, the attribute and what is accepted ---

REFUSALS = [
    (
        ('site1="leg4_tip"', 'site1="leg4_top"'),
        ModelFormatError,
        r"<connect name=\"leg4_s\"> site1 names site 'leg4_top', which is not in the file; sites: leg4_tip, ",
    ),
    (
        ('body1="leg1_rod"', 'body1="leg1_rood"'),
        ModelFormatError,
        r"<connect name=\"leg1_s\"> body1 names body 'leg1_rood', which is not in the file; bodies: world, base, ",
    ),
    (
        ('class="cardan_x"/>', 'class="cardan_x" type="screw"/>'),
        ModelFormatError,
        r"<joint name=\"leg1_u1\"> in body 'leg1_cylinder': type 'screw' is not a joint type; expected one of hinge, slide, ball, free",
    ),
    (
        ('class="cardan_y"/>', 'class="cardan_z"/>'),
        ModelFormatError,
        r"<joint name=\"leg1_u2\"> class='cardan_z': no such <default> class; classes: main, leg, cardan_x, ",
    ),
    (
        ('childclass="leg" pos', 'childclass="legs" pos'),
        ModelFormatError,
        r"<body name=\"leg1_cylinder\"> childclass='legs': no such <default> class",
    ),
    (
        ('<freejoint name="platform_free"/>', '<freejoint name="platform_free"/>\n      <body name="box"><freejoint name="loose"/></body>'),
        ModelTopologyError,
        r"<joint name=\"loose\"> in body 'box': a free joint must be in a body directly under <worldbody>",
    ),
    (
        ('<body name="base">', '<body name="cargo"><freejoint/></body>\n    <body name="base">'),
        ModelTopologyError,
        r"two free bodies, 'cargo' and 'platform': the platform is the one free body",
    ),
    (
        ('<freejoint name="platform_free"/>', '<freejoint name="platform_free"/><joint name="extra"/>'),
        ModelTopologyError,
        r"a body with a free joint can have no other joint",
    ),
    (
        ('<light pos="0 0 2" dir="0 0 -1"/>', '<joint name="stray"/>'),
        ModelFormatError,
        r"<joint name=\"stray\"> is directly in <worldbody>; the world body takes no joints",
    ),
    (
        ('<body name="platform" pos="0 0 0.43">', '<body name="platform" pos="0 0.43">'),
        ModelFormatError,
        r"<body name=\"platform\"> pos='0 0.43': expected 3 finite numbers",
    ),
    (
        ('<body name="platform" pos="0 0 0.43">', '<body name="platform" pos="0 0 0.43" quat="1 0 0 0" euler="0 0 0">'),
        ModelFormatError,
        r"<body name=\"platform\">: give at most one of quat, axisangle, euler, xyaxes, zaxis; found quat, euler",
    ),
    (
        ('<body name="platform" pos="0 0 0.43">', '<body name="platform" pos="0 0 0.43" quat="0 0 0 0">'),
        ModelFormatError,
        r"<body name=\"platform\"> quat: a zero quaternion is no rotation",
    ),
    (('<body name="base">', '<body name="leg1_rod">'), ModelFormatError, r"two bodies are called 'leg1_rod'"),
    (
        ('<body name="base">', '<replicate count="2"><geom size="0.1"/></replicate>\n    <body name="base">'),
        ModelFormatError,
        r"<replicate> generates bodies, which this reader does not expand",
    ),
    (
        ('anchor="0.0 0.0 0.44881770621585476"/>\n    <connect name="leg2_s"', '/>\n    <connect name="leg2_s"'),
        ModelFormatError,
        r"<connect name=\"leg1_s\">: a connect by bodies needs anchor",
    ),
    (('site2="platform_b4"', ""), ModelFormatError, r"<connect name=\"leg4_s\">: site1 given without site2"),
    (
        ('site1="leg4_tip"', 'site1="leg4_tip" body1="leg4_rod"'),
        ModelFormatError,
        r"<connect name=\"leg4_s\">: give body1 \(and body2\) or site1 and site2, not both",
    ),
    (('<connect name="leg2_s"', '<connect name="leg1_s"'), ModelFormatError, r"equality constraints share the names leg1_s"),
    (
        ('<compiler eulerseq="zyx"/>', '<compiler eulerseq="zyw"/>'),
        ModelFormatError,
        r"<compiler eulerseq=\"zyw\">: expected 3 letters from x, y, z, X, Y, Z",
    ),
    (
        ('<compiler eulerseq="zyx"/>', '<compiler eulerseq="zyx" angle="grad"/>'),
        ModelFormatError,
        r"<compiler angle=\"grad\">: expected \"degree\" or \"radian\"",
    ),
    (
        ('<compiler eulerseq="zyx"/>', '<compiler eulerseq="zyx" coordinate="global"/>'),
        ModelFormatError,
        r"<compiler coordinate=\"global\">: only \"local\" coordinates are read",
    ),
    (
        ('<compiler eulerseq="zyx"/>', '<compiler eulerseq="zyx" autolimits="false"/>'),
        ModelFormatError,
        r"<joint name=\"leg1_u1\"> in body 'leg1_cylinder': a range without limited=\"true\" while <compiler autolimits=\"false\">",
    ),
    (
        ('class="actuated"/>', 'class="actuated" range="0.2 0.1"/>'),
        ModelFormatError,
        r"<joint name=\"leg1_p\"> in body 'leg1_rod' range='0.2 0.1': the lower limit exceeds the upper",
    ),
    (
        ('class="actuated"/>', 'class="actuated" axis="0 0 0"/>'),
        ModelFormatError,
        r"<joint name=\"leg1_p\"> in body 'leg1_rod' axis: a zero vector has no direction",
    ),
    (
        ('<include file="hexapod_defaults.xml"/>', '<include file="hexapod_defaults.xml"/><include file="./hexapod_defaults.xml"/>'),
        ModelFormatError,
        r"<include file=\"./hexapod_defaults.xml\"> includes .* a second time \(MuJoCo includes a file at most once\)",
    ),
    (
        ('<mujoco model="hexapod_6ups_connect">', '<!DOCTYPE m [<!ENTITY e "x">]>\n<mujoco model="hexapod_6ups_connect">'),
        ModelFormatError,
        r"entity declarations are not allowed in a model file",
    ),
    (("</mujoco>", ""), ModelFormatError, r"malformed XML: no element found"),
]


@pytest.mark.parametrize(("change", "error", "message"), REFUSALS, ids=[m[:40] for _, _, m in REFUSALS])
def test_refusals_name_what_is_wrong(own, change, error, message):
    old, new = change
    text = OWN.read_text()
    assert old in text
    path = own(text.replace(old, new, 1))
    with pytest.raises(error, match=message):
        load_quietly(path)
    assert main(["info", str(path)]) == 2  # one line on stderr, no traceback


def test_a_file_whose_root_is_not_mujoco_is_refused(tmp_path):
    path = tmp_path / "robot.mjcf"
    path.write_text('<robot name="r"/>')
    with pytest.raises(ModelFormatError, match=r"robot.mjcf: the root element of an MJCF file must be <mujoco>, found <robot>"):
        read(path)


def test_without_a_sidecar_the_missing_limb_data_is_named(tmp_path):
    path = tmp_path / "hexapod.xml"
    shutil.copy(OWN, path)
    shutil.copy(OWN.with_name("hexapod_defaults.xml"), tmp_path / "hexapod_defaults.xml")
    with pytest.raises(ModelFormatError, match="the file states its loops but not its limbs' material and section: give a sidecar"):
        load_quietly(path)


RSS = """<mujoco model="rss">
  <!-- A 6-RSS head in the style of an onshape-to-robot export: a yaw hinge under the base,
       a motor hinge (R), a ball at the crank (S) and connects at the rod tops (S);
       the head hangs from leg 6 by a ball; joint classes in the second <default> block. -->
  <compiler angle="radian"/>
  <default><default class="robot"><geom contype="0"/></default></default>
  <default><default class="motor"><joint damping="0.1"/><default class="chosen"><joint range="-1 1"/></default></default></default>
  <default><equality solref="0.002 1"/></default>
  <worldbody><body name="foot" childclass="robot"><body name="turntable"><joint name="yaw" class="chosen"/>
{legs}
  </body></body></worldbody>
  <equality>{connects}</equality>
</mujoco>"""


def rss_leg(i: int) -> str:
    angle = math.radians(60 * i)
    c, s = math.cos(angle), math.sin(angle)
    head = (
        f'<body name="head" pos="{-0.03 * c!r} {-0.03 * s!r} 0.085"><joint name="head_ball" type="ball" class="chosen"/></body>'
        if i == 6
        else ""
    )
    return (
        f'<body name="crank{i}" pos="{0.04 * c!r} {0.04 * s!r} 0.07" axisangle="0 0 1 {angle!r}"><joint name="motor{i}" class="chosen" axis="1 0 0"/>'
        f'<body name="rod{i}" pos="0 0.04 0"><joint name="ball{i}" type="ball" class="chosen"/>{head}</body></body>'
    )


def test_an_rss_head_on_a_shared_yaw_joint_is_refused_naming_it(tmp_path):
    path = tmp_path / "rss.xml"
    path.write_text(
        RSS.format(
            legs="\n".join(rss_leg(i) for i in range(1, 7)),
            connects="".join(f'<connect body1="rod{i}" body2="head" anchor="0 0 0.085"/>' for i in range(1, 6)),
        )
    )
    sidecar = ['[platform]\nlink = "head"\n\n[[limb]]\nname = "leg6"\ncarries_platform = true\nyoung = 2e11\ndiameter = 0.004\n']
    sidecar += [f'[[limb]]\nname = "leg{i}"\nclosure = "connect{i}"\nyoung = 2e11\ndiameter = 0.004\n' for i in range(1, 6)]
    path.with_name("rss.parastiff.toml").write_text("\n".join(sidecar))
    description = read(path)  # the joint classes of the second <default> block are found
    assert [c.link1 for c in description.closures] == [f"rod{i}" for i in range(1, 6)]
    with pytest.raises(ModelTopologyError, match=r"joint 'yaw' is on the paths of both limbs 'leg6' and 'leg1'"):
        load_quietly(path)  # one yaw joint turns every crank: no leg is a serial chain of its own


def test_inertials_are_read_so_that_gravity_weighs_what_the_file_says():
    # Every <inertial> of the file becomes its link's URDF inertial: the moving mass under
    # gravity is the sum of the file's masses (read here with ElementTree), to rounding.
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ModelRepairWarning)
        mech = parastiff.load(UNASSEMBLED)
    masses = [float(el.get("mass")) for el in ET.parse(UNASSEMBLED).getroot().iter("inertial")]
    load = mech.home().analyze_loaded([0.0, 0.0, 0.0, 0.0, 0.0, 0.0], gravity=True).gravity
    assert load is not None
    assert load.moving_mass == pytest.approx(sum(masses), rel=1e-14)
    # The platform's weight acts at its body origin (its inertial pos is 0 0 0) straight down.
    np.testing.assert_allclose(load.weight_wrench, [0, 0, -9.81 * 3.0, 0, 0, 0], rtol=0, atol=1e-12)


def test_bodies_without_inertial_are_named_as_weightless():
    # Menagerie's model leaves the masses to MuJoCo's geoms (inertiafromgeom): the reader says so.
    with pytest.warns(ModelRepairWarning, match=r"37 of the 37 moving bodies have no <inertial> and weigh nothing here"):
        parastiff.load(MENAGERIE)
