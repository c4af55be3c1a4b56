"""Gazebo SDF descriptions: read into a URDF tree and closures, loaded, and K at home checked against the files' own joint centres.

The expected stiffness is computed here from joint centres this test reads from
the SDF text with its own few lines of pose composition (SDF poses chained through
``relative_to``, ``attached_to`` and the default frames), never with parastiff's
reader:

    K = sum_i (E_i A_i / L_i) $_i $_i^T,  $_i = (s_i; (B_i - P) x s_i),
    s_i = (B_i - A_i) / L_i,  L_i = |B_i - A_i|      (paper eqs. 5, 8, 11)

with A_i the base joint centre, B_i the platform joint centre and P the platform
link origin, all in the frame of the URDF's root link.

Files: tests/data/sdf/ (ours: a 6-UPS in SDF 1.9 style, the same hexapod included
in a work cell, a 6-SPS in SDF 1.6 style with revolute2/universal joints and
revolute loop joints) and tests/data/third_party/ (a generator-made Stewart model
kept unchanged, MIT; files written from scratch after two unlicensed ones).
"""

from __future__ import annotations

import math
import shutil
import tomllib
import warnings
from pathlib import Path
from xml.etree.ElementTree import Element, fromstring, tostring

import numpy as np
import pinocchio as pin
import pytest

import parastiff
from parastiff.cli.main import main
from parastiff.errors import ModelFormatError, ModelRepairWarning
from parastiff.importing.sdf import read

from .reference import rotation

DATA = Path(__file__).resolve().parent / "data"
SDF = DATA / "sdf"
MODELS = SDF / "models"
THIRD = DATA / "third_party"
HEXAPOD = MODELS / "hexapod_6ups" / "model.sdf"
CELL = MODELS / "hexapod_cell" / "model.sdf"
SPS = SDF / "sps_gimbals.sdf"
HADIYD = THIRD / "hadiyd_stewart_sdf" / "stewart_sdf.sdf"
INGRAM = THIRD / "ingram_style_sdf" / "six_ram_stand.sdf"
ROTARY = THIRD / "rotary_drone_sdf" / "models" / "rotary_stewart" / "model.sdf"
DRONE = THIRD / "rotary_drone_sdf" / "models" / "drone_arm" / "model.sdf"

K_RELATIVE = 1e-9
"""|K - K_independent|_F / |K_independent|_F. Both sides chain the same SDF poses
in double precision (parastiff through its URDF and Pinocchio, the test directly),
so they differ by rounding only (measured below 1e-15); a 1 um error in one joint
centre changes K by about 1e-6 relative."""

ROUND_TRIP = 1e-12
"""|K(import -o x.urdf) - K(SDF)|_F / |K(SDF)|_F: the imported URDF holds the same
numbers printed to 17 digits, so only the last bits may differ."""


# -- the test's own SDF pose composition -----------------------------------------------------------


def pose_matrix(element: Element | None) -> np.ndarray:
    """A <pose> element as a 4x4 matrix (x y z roll pitch yaw, ``degrees``, or ``quat_xyzw``)."""
    out = np.eye(4)
    if element is None or not (element.text or "").strip():
        return out
    v = [float(t) for t in element.text.split()]
    if element.get("rotation_format") == "quat_xyzw":
        out[:3, :3] = pin.Quaternion(v[6], v[3], v[4], v[5]).normalized().matrix()
    else:
        angles = np.radians(v[3:]) if element.get("degrees") == "true" else v[3:]
        out[:3, :3] = rotation(*angles)
    out[:3, 3] = v[:3]
    return out


class ModelFrames:
    """Poses, in the model frame, of the links, frames and joints of one <model> (no nesting)."""

    def __init__(self, model: Element) -> None:
        self.defs: dict[str, tuple[str, np.ndarray]] = {}
        for el in model:
            pose = el.find("pose")
            relative_to = pose.get("relative_to") if pose is not None else None
            if el.tag == "link":
                self.defs[el.get("name")] = (relative_to or "__model__", pose_matrix(pose))
            elif el.tag == "frame":
                self.defs[el.get("name")] = (relative_to or el.get("attached_to") or "__model__", pose_matrix(pose))
            elif el.tag == "joint":  # default: the child link frame
                self.defs["joint:" + el.get("name")] = (relative_to or el.findtext("child").strip(), pose_matrix(pose))

    def __call__(self, name: str) -> np.ndarray:
        if name == "__model__":
            return np.eye(4)
        relative_to, pose = self.defs[name]
        return self(relative_to) @ pose


def model_of(path: Path) -> Element:
    """The <model> element of an SDF file (the malformed declaration some generators write dropped)."""
    text = path.read_text()
    return fromstring(text[text.index("<sdf") :]).find("model")


def expected_k(a: np.ndarray, b: np.ndarray, p: np.ndarray, young: float, diameter: float) -> np.ndarray:
    """K = sum (E A / L) $ $^T for joint centres ``a``, ``b`` (N x 3) and reference point ``p``."""
    legs = b - a
    lengths = np.linalg.norm(legs, axis=1)
    s = legs / lengths[:, None]
    screws = np.hstack([s, np.cross(b - p, s)])
    return (screws.T * (young * math.pi * diameter**2 / 4 / lengths)) @ screws


def point(matrix: np.ndarray, frame: np.ndarray | None = None) -> np.ndarray:
    """The origin of ``matrix``, seen from ``frame`` (default: the frame it is written in)."""
    return (matrix if frame is None else np.linalg.solve(frame, matrix))[:3, 3]


def world_axes(robot: Element) -> tuple[pin.Model, pin.Data, dict[str, np.ndarray]]:
    """Pinocchio's model of a URDF tree at q = 0, and every 1-DOF joint's axis in the root frame (its Jacobian column)."""
    model = pin.buildModelFromXML(tostring(robot, encoding="unicode"))
    data = model.createData()
    q = pin.neutral(model)
    pin.computeJointJacobians(model, data, q)
    pin.framesForwardKinematics(model, data, q)
    axes = {}
    for j in range(1, model.njoints):
        if model.joints[j].nv == 1:
            column = pin.getJointJacobian(model, data, j, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)[:, model.joints[j].idx_v]
            axes[model.names[j]] = column[3:] if np.linalg.norm(column[3:]) > 0 else column[:3]
    return model, data, axes


def relative(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.linalg.norm(a - b) / np.linalg.norm(b))


def load(path: Path, **kwargs: object) -> parastiff.Mechanism:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ModelRepairWarning)
        return parastiff.load(path, **kwargs)


def hexapod_geometry(frame: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A_i (universal joints leg{i}_u), B_i (ball joints leg{i}_s) and P (platform origin) of the hexapod, in ``frame``."""
    frames = ModelFrames(model_of(HEXAPOD))
    a = np.array([point(frames(f"joint:leg{i}_u"), frame) for i in range(1, 7)])
    b = np.array([point(frames(f"joint:leg{i}_s"), frame) for i in range(1, 7)])
    return a, b, point(frames("platform"), frame)


# -- files that load -------------------------------------------------------------------------------


def test_hexapod_sdf_1_9_gives_the_k_of_its_joint_centres():
    mech = load(HEXAPOD)
    assert [limb.type for limb in mech.limbs] == ["UPS"] * 6
    assert mech.layout == "hanging" and mech.mobility == 6
    a, b, p = hexapod_geometry(ModelFrames(model_of(HEXAPOD))("base"))
    assert relative(mech.home().stiffness_matrix, expected_k(a, b, p, 2.1e11, 0.06)) < K_RELATIVE
    # the same geometry as the built-in model it was written after
    assert relative(mech.home().stiffness_matrix, parastiff.load("hexapod_6ups").home().stiffness_matrix) < K_RELATIVE


def test_hexapod_reading_names_its_choices():
    description = read(HEXAPOD)
    assert description.platform == "platform"
    assert [c.name for c in description.closures] == [f"leg{i}_s" for i in range(2, 7)]
    assert all(
        c.type == "spherical" and c.link1 == c.name[:4] + "_rod" and c.link2 == "platform" and c.point2 is None
        for c in description.closures
    )
    notes = "\n".join(description.notes)
    assert "base: base (the model's canonical link" in notes
    assert "carried in the tree by joint leg1_s (give its limb carries_platform = true)" in notes
    assert "loop joints leg{2..6}_s read as spherical closures" in notes
    assert "ball joints leg1_s in the tree read as three revolute joints" in notes
    assert "universal/revolute2 joints leg{1..6}_u in the tree read as two revolute joints" in notes
    # the closure point is the ball joint's centre, in the rod's frame: 0.2488 m along the leg from the rod origin
    frames = ModelFrames(model_of(HEXAPOD))
    for closure in description.closures:
        expected = point(frames("joint:" + closure.name), frames(closure.link1))
        assert np.allclose(closure.point1, expected, rtol=0, atol=1e-12)


def test_nested_model_and_include_give_the_k_in_the_root_links_frame():
    """The cell: a nested stand, the hexapod included upside down under the stand's top frame, scoped names."""
    mech = load(CELL)
    assert [limb.type for limb in mech.limbs] == ["UPS"] * 6
    cell = model_of(CELL)
    stand = ModelFrames(cell.find("model"))
    include_pose = pose_matrix(cell.find("include/pose"))  # relative_to stand::top
    hex_in_column = np.linalg.solve(stand("column"), stand("top")) @ include_pose  # the root link is stand::column
    a, b, p = hexapod_geometry()
    to_column = lambda x: (hex_in_column[:3, :3] @ x.T).T + hex_in_column[:3, 3]  # noqa: E731
    expected = expected_k(to_column(a), to_column(b), to_column(p[None])[0], 2.1e11, 0.06)
    assert relative(mech.home().stiffness_matrix, expected) < K_RELATIVE
    assert np.allclose(mech.home_pose.position, to_column(p[None])[0], rtol=0, atol=1e-12)
    description = read(CELL)
    assert description.platform == "hex::platform"
    assert [c.name for c in description.closures] == [f"hex::leg{i}_s" for i in range(2, 7)]
    assert any(n.startswith("included model://hexapod_6ups (") for n in description.notes)
    assert "base: stand::column (fixed to the world by joint stand_fixed)" in description.notes


def test_sps_sdf_1_6_with_revolute_loop_joints_cut_at_welds():
    """Loop joints that are revolute: moved into the tree, each loop welded at a copy of the platform."""
    mech = load(SPS)
    assert [limb.type for limb in mech.limbs] == ["SPS"] * 6
    assert mech.layout == "floating" and mech.mobility == 6
    frames = ModelFrames(model_of(SPS))
    a = np.array([point(frames(f"joint:lower_tilt_{i}")) for i in range(1, 7)])
    b = np.array([point(frames(f"joint:upper_cross_{i}")) for i in range(1, 7)])
    assert relative(mech.home().stiffness_matrix, expected_k(a, b, point(frames("platform_link")), 7.0e10, 0.03)) < K_RELATIVE
    description = read(SPS)
    assert all(c.type == "fixed" and c.link1 == f"platform_link__cut_{c.name}" and c.link2 == "platform_link" for c in description.closures)
    assert all(c.point2 is None and c.rpy1 is None and c.rpy2 is None for c in description.closures)
    notes = "\n".join(description.notes)
    assert "platform: platform_link (no joint's child), on a floating joint platform_link__floating under the base" in notes
    assert "the revolute loop joints upper_yaw_{1..6} moved into the tree, their loops cut at welds" in notes


def test_sps_axes_in_the_model_frame_with_use_parent_model_frame():
    """SDF 1.6: ``use_parent_model_frame`` puts the yaw axes in the model frame (vertical), not in the tilted joint frame."""
    _, _, axes = world_axes(read(SPS).robot)
    for i in range(1, 7):
        assert np.allclose(axes[f"lower_yaw_{i}"], [0, 0, 1], rtol=0, atol=1e-14)
        assert np.allclose(axes[f"upper_yaw_{i}"], [0, 0, -1], rtol=0, atol=1e-14)  # walked from child to parent: reversed


def test_joints_from_the_world_make_a_world_link_the_base(tmp_path):
    """Joints from the world that are not one fixed joint: a new link "world" is the base, and the model pose counts."""
    text = HEXAPOD.read_text()
    start = text.index('<link name="base">')
    text = text[:start] + text[text.index("</link>", start) + len("</link>") :]
    text = text.replace(' attached_to="base"', "").replace("<parent>base</parent>", "<parent>world</parent>")
    (tmp_path / "world.sdf").write_text(text)
    shutil.copy(HEXAPOD.with_name("model.parastiff.toml"), tmp_path / "world.parastiff.toml")
    mech = load(tmp_path / "world.sdf")
    description = read(tmp_path / "world.sdf")
    assert description.notes[0] == "base: a new link 'world' (joints leg{1..6}_u start at the world)"
    model_pose = pose_matrix(model_of(HEXAPOD).find("pose"))  # 20 degrees of yaw, written with degrees="true"
    a, b, p = hexapod_geometry()
    move = lambda x: (model_pose[:3, :3] @ x.T).T + model_pose[:3, 3]  # noqa: E731
    assert relative(mech.home().stiffness_matrix, expected_k(move(a), move(b), move(p[None])[0], 2.1e11, 0.06)) < K_RELATIVE


@pytest.mark.parametrize("path", [HEXAPOD, CELL, SPS], ids=lambda p: p.parent.name if p.name == "model.sdf" else p.stem)
def test_import_round_trip_gives_the_same_k(path, tmp_path, capsys):
    out = tmp_path / "model.urdf"
    assert main(["import", str(path), "-o", str(out)]) == 0
    assert f"wrote {out}" in capsys.readouterr().out
    again = parastiff.load(out)
    assert relative(again.home().stiffness_matrix, load(path).home().stiffness_matrix) < ROUND_TRIP


def test_info_and_check_go_through_the_registry(capsys):
    assert main(["info", str(HEXAPOD)]) == 0
    out = capsys.readouterr().out
    assert "layout: platform carried by a limb; mobility: 6 DOF" in out and out.count(" UPS ") == 6
    assert main(["check", str(SPS)]) == 0
    assert capsys.readouterr().out.strip().endswith("loads")


# -- includes --------------------------------------------------------------------------------------


@pytest.mark.parametrize("variable", ["GZ_SIM_RESOURCE_PATH", "GAZEBO_MODEL_PATH", None])
def test_include_found_through_the_resource_path_or_package_dir(variable, tmp_path, monkeypatch):
    shutil.copytree(MODELS / "hexapod_6ups", tmp_path / "library" / "hexapod_6ups")
    shutil.copytree(MODELS / "hexapod_cell", tmp_path / "cells" / "hexapod_cell")
    cell = tmp_path / "cells" / "hexapod_cell" / "model.sdf"
    for name in ("GZ_SIM_RESOURCE_PATH", "IGN_GAZEBO_RESOURCE_PATH", "GAZEBO_MODEL_PATH"):
        monkeypatch.delenv(name, raising=False)
    if variable is None:
        mech = load(cell, package_dirs=[tmp_path / "library"])
    else:
        monkeypatch.setenv(variable, f"{tmp_path / 'elsewhere'}:{tmp_path / 'library'}")
        mech = load(cell)
    assert relative(mech.home().stiffness_matrix, load(CELL).home().stiffness_matrix) < ROUND_TRIP


def test_missing_include_is_refused_with_the_folders_searched(tmp_path, monkeypatch):
    for name in ("GZ_SIM_RESOURCE_PATH", "IGN_GAZEBO_RESOURCE_PATH", "GAZEBO_MODEL_PATH"):
        monkeypatch.delenv(name, raising=False)
    shutil.copytree(MODELS / "hexapod_cell", tmp_path / "hexapod_cell")
    with pytest.raises(ModelFormatError) as error:
        read(tmp_path / "hexapod_cell" / "model.sdf")
    message = str(error.value)
    assert "<include> in model 'hexapod_cell': no model folder 'hexapod_6ups' for <uri>model://hexapod_6ups</uri>" in message
    assert f"searched {tmp_path / 'hexapod_cell'}, {tmp_path}" in message
    assert "pass the folder that holds it with --package-dir, or set GZ_SIM_RESOURCE_PATH or GAZEBO_MODEL_PATH" in message
    assert "\n" not in message


# -- files that are not US/UPS mechanisms ----------------------------------------------------------


def test_generator_stewart_with_revolute2_without_axis2_loads_as_general_legs():
    """HadiYd's file: the base R + revolute2 and the top universal + R miss a common point by centimetres (tests/test_general_legs.py checks K)."""
    description = read(HADIYD)
    notes = "\n".join(description.notes)
    assert "joints piston{1..6}_bottom_pitch_joint, piston{1..6}_top_pitch_joint: axis2 0 0 1 (default)" in notes
    assert "joints top_ball{1..6}_joint: axis2 ignored" in notes
    assert "the revolute loop joints top_ball{1..6}_joint moved into the tree" in notes
    mech = load(HADIYD)
    assert [limb.type for limb in mech.limbs] == ["3R-P-3R"] * 6
    misses = [g.miss for g in mech.limbs[0].groups if g.kind == "3R"]
    assert np.allclose(misses, [0.075, 0.025], rtol=1e-9, atol=0)


def test_u_p_u_legs_with_skew_axes_load_as_general_legs():
    """Ingram-style: a U whose two revolutes are 0.05 m apart along the leg at each end, and revolute loop joints."""
    mech = load(INGRAM)
    assert [limb.type for limb in mech.limbs] == ["2R-P-2R"] * 6
    names = [j.name for g in mech.limbs[0].groups for j in g.joints]
    assert names[:3] == ["lower_gimbal1_joint", "ram1_lower_tilt_joint", "ram1_slide_joint"]
    assert math.isclose(mech.limbs[0].groups[0].miss, 0.05, rel_tol=1e-9)
    notes = read(INGRAM).notes
    assert notes[0] == "dropped the malformed XML declaration '<? xml version=\"1.0\" ?>'"


def test_rotary_stewart_is_read_as_crank_ball_ball_legs(capsys):
    """A crank and two balls (R-S-S) per leg (tests/test_general_legs.py checks K); the wrapper's sidecar gives no servo stiffness."""
    mech = load(ROTARY)
    assert [limb.type for limb in mech.limbs] == ["R-S-S"] * 6 and mech.layout == "hanging"
    assert [mech.model.names[limb.actuated_joint_id] for limb in mech.limbs] == [f"crank_joint_{i}" for i in range(1, 7)]
    assert main(["analyze", str(DRONE)]) == 2
    err = capsys.readouterr().err
    assert "its actuated joint 'rotary_stewart::crank_joint_1' is a revolute (a crank): give the actuator's stiffness" in err


def test_sdf_1_4_include_with_pose_axes_in_the_model_frame():
    """The drone wrapper: the included model turned by its <include> pose; SDF 1.4 axes in the (included) model frame."""
    model, data, axes = world_axes(read(DRONE).robot)
    include = pose_matrix(model_of(DRONE).find("include/pose"))  # the root link "body" is at the wrapper's origin
    rotary = model_of(ROTARY)
    links = {el.get("name"): pose_matrix(el.find("pose")) for el in rotary.findall("link")}  # SDF 1.4: in the model frame
    for joint in rotary.findall("joint"):
        name = joint.get("name")
        centre = include @ links[joint.findtext("child").strip()] @ pose_matrix(joint.find("pose"))  # in the child frame
        if joint.get("type") == "revolute":
            j = model.getJointId("rotary_stewart::" + name)
            assert np.allclose(data.oMi[j].translation, centre[:3, 3], rtol=0, atol=1e-12)
            axis = include[:3, :3] @ np.array([float(v) for v in joint.findtext("axis/xyz").split()])
            assert np.allclose(axes["rotary_stewart::" + name], axis, rtol=0, atol=1e-12)
        elif name.startswith("distal"):
            j = model.getJointId(f"rotary_stewart::{name}__x")
            assert np.allclose(data.oMi[j].translation, centre[:3, 3], rtol=0, atol=1e-12)
    closures = read(DRONE).closures
    assert [c.name for c in closures] == [f"rotary_stewart::platform_joint_{i}" for i in range(2, 7)]


# -- poses and refusals ----------------------------------------------------------------------------


MINIMAL = """<?xml version="1.0"?>
<sdf version="{version}">
  <model name="m">
    <link name="base"/>
    <link name="arm"><pose{pose_attributes}>{pose}</pose></link>
    <joint name="j1" type="{type}">
      <parent>base</parent>
      <child>arm</child>
      {joint}
    </joint>
  </model>
</sdf>
"""


def minimal(
    tmp_path: Path, version: str = "1.9", pose: str = "0 0 0 0 0 0", type: str = "revolute", joint: str = "", pose_attributes: str = ""
) -> Path:
    path = tmp_path / "m.sdf"
    path.write_text(MINIMAL.format(version=version, pose=pose, type=type, joint=joint, pose_attributes=pose_attributes))
    return path


@pytest.mark.parametrize("pitch", [math.pi / 2, -math.pi / 2, 1.5707963, 0.3])
def test_link_poses_survive_in_the_urdf_also_at_pitch_90_degrees(pitch, tmp_path):
    path = minimal(tmp_path, pose=f"0.1 0.2 0.3 0.4 {pitch!r} -0.2", joint="<pose>0.05 0 0 0 0 0</pose>")
    model = pin.buildModelFromXML(tostring(read(path).robot, encoding="unicode"))
    data = model.createData()
    pin.framesForwardKinematics(model, data, pin.neutral(model))
    arm = data.oMf[model.getBodyId("arm")]
    expected = pose_matrix(fromstring(f"<pose>0.1 0.2 0.3 0.4 {pitch!r} -0.2</pose>"))
    assert np.allclose(arm.homogeneous, expected, rtol=0, atol=1e-14)
    # the joint axis passes through the joint frame, 0.05 m along the arm's x axis from its origin
    joint = data.oMi[model.getJointId("j1")]
    assert np.allclose(joint.translation, (expected @ [0.05, 0, 0, 1])[:3], rtol=0, atol=1e-14)


def test_unknown_joint_type_is_refused(tmp_path):
    with pytest.raises(ModelFormatError) as error:
        read(minimal(tmp_path, type="screw"))
    assert str(error.value) == (
        f"{tmp_path / 'm.sdf'}: <joint name='j1'>: type 'screw' is not read; parastiff reads the joint types "
        "revolute, prismatic, continuous, ball, universal, revolute2, fixed"
    )


@pytest.mark.parametrize(
    ("pose", "attributes", "expected"),
    [
        ("0 0 abc 0 0 0", "", "<link name='arm'> <pose>: expected 6 numbers 'x y z roll pitch yaw', got '0 0 abc 0 0 0'"),
        ("0 0 0.1 0 0", "", "<link name='arm'> <pose>: expected 6 numbers 'x y z roll pitch yaw', got '0 0 0.1 0 0'"),
        ("0 0 0 0 0 1", ' rotation_format="quat_xyzw"', "expected 7 numbers 'x y z qx qy qz qw', got '0 0 0 0 0 1'"),
        ("0 0 0 0 0 0 0", ' rotation_format="quat_xyzw"', "the quaternion of '0 0 0 0 0 0 0' has zero length"),
        ("0 0 0 0 0 nan", "", "got '0 0 0 0 0 nan'"),
        (
            "0 0 0 0 0 0",
            ' relative_to="nowhere"',
            "<link name='arm'>: names frame 'nowhere', which is not in model 'm' (frames: arm, base, j1)",
        ),
        ("0 0 0 0 0 0", ' relative_to="arm"', "<link name='arm'>: its pose is relative to itself through arm -> arm"),
    ],
)
def test_bad_poses_are_refused_with_the_element_and_the_text(pose, attributes, expected, tmp_path):
    with pytest.raises(ModelFormatError) as error:
        read(minimal(tmp_path, pose=pose, pose_attributes=attributes))
    assert expected in str(error.value) and "\n" not in str(error.value)


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ('<sdf version="1.3"><model name="m"><link name="a"/></model></sdf>', "SDF version 1.3: parastiff reads SDF 1.4 and later"),
        ('<sdf><model name="m"><link name="a"/></model></sdf>', "<sdf version=''>: expected a version such as \"1.9\""),
        ('<robot name="r"/>', "the root element must be <sdf>, found <robot>"),
        ('<sdf version="1.9"><model name="m"/></sdf>', "<model name='m'>: the model has no links"),
        (
            '<sdf version="1.9"><model name="a"><link name="l"/></model><model name="b"><link name="l"/></model></sdf>',
            "expected one <model>",
        ),
        ('<!DOCTYPE s [<!ENTITY e "x">]><sdf version="1.9"/>', "entity declarations are not allowed"),
        ('<sdf version="1.9"><model name="m">', "malformed XML"),
        (
            '<sdf version="1.9"><model name="m"><link name="a"/><include><uri>https://fuel.gazebosim.org/x</uri></include></model></sdf>',
            "only model://, file:// and file paths are read (no network access)",
        ),
        (
            '<sdf version="1.9"><model name="m"><link name="a"/><link name="b"/>'
            '<joint name="j" type="revolute"><parent>a</parent><child>b</child><axis><xyz>0 0 0</xyz></axis></joint></model></sdf>',
            "<joint name='j'> <axis> <xyz>: the axis '0 0 0' has zero length",
        ),
        (
            '<sdf version="1.9"><model name="m"><link name="a"/><link name="b"/>'
            '<joint name="j" type="prismatic"><parent>a</parent><child>b</child><axis><limit><lower>low</lower></limit></axis></joint></model></sdf>',
            "<joint name='j'> <axis> <limit><lower>: expected 1 numbers 'a number', got 'low'",
        ),
    ],
)
def test_unreadable_files_are_refused_in_one_line(text, expected, tmp_path):
    path = tmp_path / "bad.sdf"
    path.write_text(text)
    with pytest.raises(ModelFormatError) as error:
        read(path)
    assert expected in str(error.value) and str(error.value).startswith(str(path)) and "\n" not in str(error.value)


def test_cli_error_is_one_line_with_exit_status_2(tmp_path, capsys):
    path = minimal(tmp_path, pose="0 0 abc 0 0 0")
    assert main(["info", str(path)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("parastiff: error: ") and "expected 6 numbers" in err and "\n" not in err


def test_sidecars_name_the_closures_the_reader_makes():
    """Every sidecar of an SDF here names only closures the SDF states (a typo would be a load error elsewhere)."""
    for path in (HEXAPOD, CELL, SPS, HADIYD, INGRAM, ROTARY, DRONE):
        sidecar = tomllib.loads(path.with_name(path.stem + ".parastiff.toml").read_text())
        closures = {c.name for c in read(path).closures}
        named = {limb["closure"] for limb in sidecar["limb"] if "closure" in limb}
        assert named == closures, path


@pytest.mark.parametrize(
    ("body", "platform", "where"),
    [
        (  # SDF 1.8+: the include's pose places its placement frame, here the platform
            '<model name="cell"><link name="floor"/><include><uri>model://hexapod_6ups</uri><name>hex</name>'
            "<placement_frame>platform</placement_frame><pose>1 2 3 0 0 0</pose></include>"
            '<joint name="mount" type="fixed"><parent>floor</parent><child>hex::base</child></joint></model>',
            "hex::platform",
            [1.0, 2.0, 3.0],
        ),
        (  # SDF 1.9: a merged include keeps the included names unscoped
            '<model name="cell"><include merge="true"><uri>model://hexapod_6ups</uri><pose>0 0 1 0 0 0</pose></include></model>',
            "platform",
            [0.0, 0.0, 0.43],
        ),
        (  # a world file with one model (included): read as that model
            '<world name="w"><include><uri>model://hexapod_6ups</uri><pose>0 0 1 0 0 0</pose></include></world>',
            "platform",
            [0.0, 0.0, 0.43],
        ),
    ],
)
def test_placement_frame_merge_and_world_files(body, platform, where, tmp_path):
    path = tmp_path / "cell.sdf"
    path.write_text(f'<sdf version="1.9">{body}</sdf>')
    description = read(path, (str(MODELS),))
    assert description.platform == platform
    model, data, _ = world_axes(description.robot)
    assert np.allclose(data.oMf[model.getBodyId(platform)].translation, where, rtol=0, atol=1e-12)
