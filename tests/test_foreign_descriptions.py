"""Robot descriptions as their authors publish them, loaded with a TOML sidecar and checked against an independent K.

``tests/data/third_party/`` holds two published files kept unchanged (MIT) and
descriptions written from scratch after the structure of unlicensed ones; each
folder's SOURCE.md says which. Every one is loaded with its sidecar, and its
stiffness at the home configuration is compared with one computed here without
any of parastiff's geometry code:

- joint axes from yourdfpy's forward kinematics of the author's file (q = 0);
- A_i: the least-squares point of the limb's base U (or S) axes; B_i: that of its
  tip S axes when the S is in the tree, else the closure point (the sidecar's
  ``xyz2`` on the platform at its home pose when given, else ``xyz1`` on the
  limb's last link at q = 0); P: the platform reference point (the platform
  link's frame, or the created platform's home pose, and the sidecar's ``xyz``);
- K = sum_i (E_i A_i / L_i) $_i $_i^T with $_i = (s_i; (B_i - P) x s_i),
  s_i = (B_i - A_i) / L_i, L_i = |B_i - A_i|  (paper eqs. 5, 8, 11).
"""

from __future__ import annotations

import io
import math
import re
import shutil
import tomllib
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import parastiff

from .conftest import require_module

DATA = Path(__file__).resolve().parent / "data" / "third_party"

K_RELATIVE = 1e-9
"""Largest |K - K_independent|_F / |K_independent|_F. Both sides chain the same
transforms in double precision and take the same least-squares joint centres, so
they differ by rounding (measured 2e-16 .. 4e-15); 1e-9 is far below anything a
wrong joint centre, point or modulus would give (a 1 um shift of one B_i changes
K by 1e-7 .. 1e-6 relative in these models)."""

POINT_TOLERANCE = 1e-9
"""[m] the home platform reference point against the independent P (rounding only)."""

OFFSET = [0.002, -0.001, 0.006, 0.002, -0.002, 0.003]
"""[m, rad] a small move from home that lengthens every leg (several files sit on the lower stroke limit at q = 0)."""

WRENCH = [10.0, -20.0, -300.0, 1.0, 2.0, -0.5]
"""(F [N]; M [N m]) at the platform reference point."""

MALFORMED_DECLARATION = re.compile(r"\A\s*<\?\s+xml\b[^>]*\?>")
"""``<? xml ...?>``: urdfdom accepts it, yourdfpy's (and every Python) XML parser refuses it."""


@dataclass(frozen=True)
class Description:
    """One description: the author's file, its sidecar and what loading it must give.

    Attributes:
        folder: its folder under tests/data/third_party.
        file: the author's file, relative to the folder.
        sidecar: the sidecar, relative to the folder.
        limb_type: the type of each of its six limbs.
        layout: "hanging" (the platform in the tree) or "floating".
        repairs: what the ModelRepairWarning must mention (empty: no warning).

    """

    folder: str
    file: str
    sidecar: str
    limb_type: str
    layout: str
    repairs: tuple[str, ...]

    @property
    def path(self) -> Path:
        """The author's file."""
        return DATA / self.folder / self.file

    @property
    def sidecar_path(self) -> Path:
        """Its sidecar."""
        return DATA / self.folder / self.sidecar


MLAYEK21 = Description(
    "mlayek21_stewart",
    "Stewart.urdf",
    "Stewart.parastiff.toml",
    "UPS",
    "hanging",
    ("36 <transmission>", "continuous joints read as revolute: Revolute_34"),
)
INGRAM_STYLE = Description(
    "ingram_style_legs",
    "six_leg_stand.urdf",
    "six_leg_stand.parastiff.toml",
    "UPS",
    "floating",
    ("malformed XML declaration", "1 <gazebo>", "6 <transmission>", "tilt6", "created the platform link 'deck'"),
)
FUSION = Description(
    "fusion_hexapod_hanging",
    "meshes/stewart.urdf",
    "meshes/stewart.parastiff.toml",
    "UPS",
    "hanging",
    ("continuous joints read as revolute: wrist1_roll",),
)
HANDWRITTEN = Description(
    "handwritten_legs_only",
    "sixleg.urdf",
    "sixleg.parastiff.toml",
    "UPS",
    "floating",
    ("leg6_swing, leg6_tilt", "created the platform link 'top_plate'", "assembled the loops"),
)
GENERATED = Description(
    "generated_legs_only",
    "loop_hexapod.urdf",
    "loop_hexapod.parastiff.toml",
    "SPS",
    "floating",
    ("2 <gazebo>", "1 <mimic>", "inertia ixy, ixz, iyz = 0", "created the platform link 'deck'"),
)
MILLIMETRES = Description("millimetre_6ups", "hexapod_mm.urdf", "hexapod_mm.parastiff.toml", "UPS", "floating", ("lengths read in mm",))
METRES = Description("millimetre_6ups", "hexapod_m.urdf", "hexapod_m.parastiff.toml", "UPS", "floating", ())

DESCRIPTIONS = {
    "mlayek21": MLAYEK21,
    "ingram_style": INGRAM_STYLE,
    "fusion_hanging": FUSION,
    "handwritten": HANDWRITTEN,
    "generated": GENERATED,
    "millimetres": MILLIMETRES,
    "metres": METRES,
}


@dataclass(frozen=True)
class Geometry:
    """The independent geometry at the home configuration, in metres.

    Attributes:
        base_points: A_i (6 x 3).
        platform_points: B_i (6 x 3).
        reference: P (3).
        rotation: the platform frame's orientation (3 x 3).
        axial_rigidity: E_i A_i [N] (6).

    """

    base_points: np.ndarray
    platform_points: np.ndarray
    reference: np.ndarray
    rotation: np.ndarray
    axial_rigidity: np.ndarray

    def stiffness(self) -> np.ndarray:
        """K = sum_i (E_i A_i / L_i) $_i $_i^T about P (6 x 6)."""
        legs = self.platform_points - self.base_points
        lengths = np.linalg.norm(legs, axis=1)
        s = legs / lengths[:, None]
        screws = np.hstack([s, np.cross(self.platform_points - self.reference, s)])
        return np.asarray((screws.T * (self.axial_rigidity / lengths)) @ screws)


def rpy_matrix(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """URDF roll-pitch-yaw: Rz(yaw) Ry(pitch) Rx(roll)."""
    cr, sr, cp, sp, cy, sy = math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch), math.cos(yaw), math.sin(yaw)
    rx = np.array([[1.0, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1.0, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1.0]])
    return rz @ ry @ rx


def least_squares_point(lines: list[tuple[np.ndarray, np.ndarray]]) -> np.ndarray:
    """The point nearest to every line (point, unit direction) in the least-squares sense."""
    a = np.zeros((3, 3))
    b = np.zeros(3)
    for point, direction in lines:
        p = np.eye(3) - np.outer(direction, direction)
        a += p
        b += p @ point
    return np.asarray(np.linalg.solve(a, b))


def yourdfpy_model(text: str) -> Any:
    """yourdfpy's model of URDF text at q = 0 (a malformed XML declaration, which it refuses, fixed first)."""
    yourdfpy = require_module("yourdfpy", "pip install parastiff[urdf]")
    text = MALFORMED_DECLARATION.sub('<?xml version="1.0"?>', text, count=1)
    return yourdfpy.URDF.load(
        io.BytesIO(text.encode("utf-8")),
        load_meshes=False,
        build_scene_graph=True,
        build_collision_scene_graph=False,
        load_collision_meshes=False,
    )


def independent_geometry(urdf_text: str, sidecar: dict[str, Any]) -> Geometry:
    """A_i, B_i, P and E_i A_i of a description from yourdfpy's FK of ``urdf_text`` and the sidecar (see the module docstring)."""
    urdf = yourdfpy_model(urdf_text)
    scale = 1e-3 if sidecar.get("unit", "m") == "mm" else 1.0  # the file's lengths, the sidecar's positions
    by_child = {j.child: j for j in urdf.robot.joints}

    def frame(link: str) -> np.ndarray:
        t = np.array(urdf.get_transform(link, urdf.base_link), dtype=float)
        t[:3, 3] *= scale
        return t

    def line(joint: Any) -> tuple[np.ndarray, np.ndarray]:
        t = frame(joint.child)  # the joint frame at q = 0
        direction = t[:3, :3] @ np.asarray(joint.axis, dtype=float)
        return t[:3, 3], direction / np.linalg.norm(direction)

    def movable_path(link: str) -> list[Any]:
        path = []
        while link in by_child:
            joint = by_child[link]
            if joint.type in ("revolute", "continuous", "prismatic"):
                path.insert(0, joint)
            link = joint.parent
        return path

    platform = sidecar["platform"]
    point = scale * np.asarray(platform.get("xyz", [0.0, 0.0, 0.0]), dtype=float)
    if platform.get("create", False):
        rotation = rpy_matrix(*platform.get("home_rpy", [0.0, 0.0, 0.0]))
        origin = scale * np.asarray(platform.get("home_xyz", [0.0, 0.0, 0.0]), dtype=float)
    else:
        t = frame(platform["link"])
        rotation, origin = t[:3, :3], t[:3, 3]
    closures = {c["name"]: c for c in sidecar.get("closure", [])}
    base, tip, rigidity = [], [], []
    for limb in sidecar["limb"]:
        closure = {} if limb.get("carries_platform", False) else closures[limb["closure"]]
        joints = movable_path(closure.get("link1", platform["link"]))
        kinds = [j.type for j in joints]
        k = kinds.index("prismatic")
        assert kinds.count("prismatic") == 1 and len(joints[:k]) in (2, 3) and len(joints[k + 1 :]) in (0, 3), kinds
        base.append(least_squares_point([line(j) for j in joints[:k]]))
        if joints[k + 1 :]:  # the platform S is in the tree
            tip.append(least_squares_point([line(j) for j in joints[k + 1 :]]))
        elif "xyz2" in closure:  # the point given on the platform
            assert closure["link2"] == platform["link"]
            tip.append(origin + rotation @ (scale * np.asarray(closure["xyz2"], dtype=float)))
        else:  # the point on the limb's last link, where it is at q = 0
            t = frame(closure["link1"])
            tip.append(t[:3, 3] + t[:3, :3] @ (scale * np.asarray(closure.get("xyz1", [0.0, 0.0, 0.0]), dtype=float)))
        area = math.pi * limb["diameter"] ** 2 / 4 if "diameter" in limb else limb["area"]  # SI in any unit
        rigidity.append(limb["young"] * area)
    return Geometry(np.array(base), np.array(tip), origin + rotation @ point, rotation, np.array(rigidity))


def read_toml(path: Path) -> dict[str, Any]:
    """The sidecar as the test reads it (its own reading, not parastiff's)."""
    return tomllib.loads(path.read_text(encoding="utf-8"))


@pytest.fixture(scope="module")
def mechanisms() -> dict[str, parastiff.Mechanism]:
    """Every description loaded with its sidecar, once (the repair warnings are checked in their own test)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", parastiff.ModelRepairWarning)
        return {key: parastiff.load(d.path, sidecar=d.sidecar_path) for key, d in DESCRIPTIONS.items()}


@pytest.fixture(scope="module")
def geometries() -> dict[str, Geometry]:
    """The independent geometry of every description."""
    return {key: independent_geometry(d.path.read_text(encoding="utf-8"), read_toml(d.sidecar_path)) for key, d in DESCRIPTIONS.items()}


def relative_difference(k: np.ndarray, reference: np.ndarray) -> float:
    """|k - reference|_F / |reference|_F."""
    return float(np.linalg.norm(k - reference) / np.linalg.norm(reference))


def _keys() -> list[Any]:
    """The descriptions' keys as test parameters."""
    return [pytest.param(key, id=key) for key in DESCRIPTIONS]


@pytest.mark.parametrize("key", _keys())
def test_loading_reports_what_was_changed(key):
    description = DESCRIPTIONS[key]
    if not description.repairs:
        with warnings.catch_warnings():
            warnings.simplefilter("error", parastiff.ModelRepairWarning)
            parastiff.load(description.path, sidecar=description.sidecar_path)
        return
    with pytest.warns(parastiff.ModelRepairWarning) as record:
        parastiff.load(description.path, sidecar=description.sidecar_path)
    message = " ".join(str(w.message) for w in record if issubclass(w.category, parastiff.ModelRepairWarning))
    for part in description.repairs:
        assert part in message, part


@pytest.mark.parametrize("key", _keys())
def test_limb_types_layout_and_mobility(mechanisms, key):
    mech, description = mechanisms[key], DESCRIPTIONS[key]
    assert [limb.type for limb in mech.limbs] == [description.limb_type] * 6
    assert mech.limb_names == tuple(f"leg{i}" for i in range(1, 7))
    assert mech.layout == description.layout
    assert mech.mobility == 6


@pytest.mark.parametrize("key", _keys())
def test_stiffness_at_home_equals_the_independent_one(mechanisms, geometries, key):
    mech, g = mechanisms[key], geometries[key]
    home = mech.home_pose
    assert np.linalg.norm(np.asarray(home.position) - g.reference) < POINT_TOLERANCE
    assert np.abs(rpy_matrix(*home.rpy) - g.rotation).max() < 1e-12  # rounding of rpy <-> matrix
    assert relative_difference(mech.home().stiffness_matrix, g.stiffness()) < K_RELATIVE


def test_unassembled_legs_close_at_the_sidecar_pose(mechanisms, geometries):
    # The file's legs stand vertical at q = 0; at the sidecar's home pose the loops
    # are closed by at() and K must be the one of A_i (yourdfpy, q = 0) and
    # B_i = P_home + R b_i (the sidecar), whatever configuration the loader assembled.
    mech, g = mechanisms["handwritten"], geometries["handwritten"]
    platform = read_toml(HANDWRITTEN.sidecar_path)["platform"]
    cfg = mech.at([*platform["home_xyz"], *platform["home_rpy"]])
    assert cfg.closure_residual() < 1e-10
    assert relative_difference(cfg.stiffness_matrix, g.stiffness()) < K_RELATIVE
    low, high = mech.length_limits
    assert np.all((cfg.limb_lengths() > low) & (cfg.limb_lengths() < high))


@pytest.mark.parametrize("key", _keys())
def test_analysis_near_home(mechanisms, key):
    mech = mechanisms[key]
    result = mech.at(mech.home_pose.as_vector() + np.array(OFFSET)).analyze(WRENCH)
    assert np.all(np.isfinite(result.deflection)) and np.linalg.norm(result.deflection) > 0


def test_millimetres_give_the_stiffness_of_the_same_model_in_metres(mechanisms):
    k_mm = mechanisms["millimetres"].home().stiffness_matrix
    k_m = mechanisms["metres"].home().stiffness_matrix
    # The two files hold the same decimal digits three places apart, so they differ
    # by the rounding of the conversion (1e-16 relative on each length).
    assert relative_difference(k_mm, k_m) < K_RELATIVE


def test_millimetres_without_the_unit_are_refused_with_a_hint(tmp_path):
    text = MILLIMETRES.sidecar_path.read_text(encoding="utf-8")
    side = tmp_path / "no_unit.parastiff.toml"
    side.write_text(re.sub(r'(?m)^unit = "mm"$', "", text), encoding="utf-8")
    with pytest.raises((parastiff.ModelTopologyError, parastiff.ModelFormatError), match="mm"):
        parastiff.load(MILLIMETRES.path, sidecar=side)


XACRO = DATA / "xacro_6ups"
XACRO_FILE = XACRO / "mypkg" / "urdf" / "hexapod.urdf.xacro"
XACRO_SIDECAR = XACRO / "mypkg" / "urdf" / "hexapod.parastiff.toml"


def xacro_expanded_by_hand(tmp_path: Path) -> str:
    """The xacro file expanded without parastiff: ``$(find mypkg)`` replaced by the copied package's path, then xacro."""
    import xacro

    package = tmp_path / "mypkg"
    shutil.copytree(XACRO / "mypkg", package)
    top = package / "urdf" / XACRO_FILE.name
    top.write_text(top.read_text(encoding="utf-8").replace("$(find mypkg)", str(package)), encoding="utf-8")
    return str(xacro.process_file(str(top)).toxml())


def test_xacro_package_description(tmp_path):
    xacro_expand = pytest.importorskip("parastiff.model.xacro_expand", reason="parastiff.model.xacro_expand.expand_xacro is not there yet")
    text = xacro_expand.expand_xacro(XACRO_FILE, [XACRO])
    uris = re.findall(r'filename="package://mypkg/([^"]+)"', text)
    assert uris and all((XACRO / "mypkg" / uri).is_file() for uri in uris), uris  # every mesh it names is in the package
    with warnings.catch_warnings():
        warnings.simplefilter("error", parastiff.ModelRepairWarning)  # nothing to repair in this one
        from_text = parastiff.load_mechanism_from_string(text, source=str(XACRO_FILE), sidecar=XACRO_SIDECAR)
        from_file = parastiff.load(XACRO_FILE, sidecar=XACRO_SIDECAR, package_dirs=[XACRO])
    g = independent_geometry(xacro_expanded_by_hand(tmp_path), read_toml(XACRO_SIDECAR))
    for mech in (from_text, from_file):
        assert [limb.type for limb in mech.limbs] == ["UPS"] * 6
        assert mech.layout == "hanging" and mech.mobility == 6
        assert np.linalg.norm(np.asarray(mech.home_pose.position) - g.reference) < POINT_TOLERANCE
        assert relative_difference(mech.home().stiffness_matrix, g.stiffness()) < K_RELATIVE
    result = from_file.at(from_file.home_pose.as_vector() + np.array(OFFSET)).analyze(WRENCH)
    assert np.all(np.isfinite(result.deflection))
