"""Missing meshes never stop the viewer: primitives stand in for them, with one warning.

Models: copies of the built-in paper_6sps (written under tmp_path) whose visual
cylinders are replaced by meshes: ``package://nopkg/leg.stl`` (no such package),
a one-triangle STL in a package ``mypkg``, or a file that is no STL. Load case as
in tests/test_viewer_scene.py; no browser needed except for the command line.
"""

from __future__ import annotations

import math
import os
import re
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest

import parastiff
from parastiff.errors import VisualGeometryWarning
from parastiff.model.builtin import models_dir
from parastiff.viewer import VisualModel, build_scene, build_sweep
from parastiff.viewer.animation import animation_tracks
from parastiff.viewer.visual_primitives import DISC_MARGIN, DISC_THICKNESS, TUBE_TO_ROD, disc

from .conftest import require_module

POSE = [0.0, 0.0, 0.43, math.pi / 9, math.pi / 9, 0.0]
WRENCH = [1.0, 1.0, -1.0, 1.0, 1.0, 1.0]
GEOM_TOL = 1e-12  # [m] placements built from the same floats
PAPER_ROD_RADIUS = 0.03  # [m] the built-in's rod diameter is 0.06 m
CYLINDER = re.compile(r'<cylinder length="[^"]*" radius="[^"]*"/>')
TRIANGLE_STL = "solid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 0.01 0 0\n   vertex 0 0.01 0\n  endloop\n endfacet\nendsolid t\n"


def paper_copy(folder, mesh: str | None = "package://nopkg/leg.stl", count: int = 0, drop: tuple[str, ...] = (), model: str = "paper_6sps"):
    """``model``.urdf in ``folder``: its first ``count`` visual cylinders (all when 0) become ``<mesh filename=mesh/>``
    (none when ``mesh`` is None); the visuals of the links in ``drop`` are removed."""
    text = (models_dir() / f"{model}.urdf").read_text(encoding="utf-8")
    if mesh is not None:
        text = CYLINDER.sub(f'<mesh filename="{mesh}"/>', text, count=count)
    for link in drop:
        text = re.sub(rf'(<link name="{link}">)\s*<visual>.*?</visual>', r"\1", text, count=1, flags=re.S)
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / "paper_copy.urdf"
    path.write_text(text, encoding="utf-8")
    return path


def make_mesh_package(root, content: str = TRIANGLE_STL):
    meshes = root / "mypkg" / "meshes"
    meshes.mkdir(parents=True)
    (meshes / "leg.stl").write_text(content)
    return meshes / "leg.stl"


@pytest.fixture(scope="module")
def nomesh(tmp_path_factory):
    mech = parastiff.load(paper_copy(tmp_path_factory.mktemp("nomesh")))
    cfg = mech.at(POSE)
    res = cfg.analyze(WRENCH)
    with pytest.warns(VisualGeometryWarning) as record:
        scene = build_scene(cfg, res)
    return cfg, res, scene, record


def test_one_warning_names_the_missing_meshes(nomesh):
    *_, record = nomesh
    assert len(record) == 1
    message = str(record[0].message)
    assert message == (
        "paper_copy: 14 meshes not found ('package://nopkg/leg.stl'); primitives drawn for 6 limbs, the platform and the base; "
        "--package-dir DIR (package_dirs in Python) adds a folder to look for packages in"
    )


def test_every_limb_the_base_and_the_platform_are_drawn(nomesh):
    cfg, res, scene, _ = nomesh
    model = {obj.path.rsplit("/", 1)[1]: obj for obj in scene.objects if obj.kind == "model"}
    expected = {"parastiff_base_disc", "parastiff_platform_disc"} | {
        f"parastiff_{n}_{p}" for n in cfg.mechanism.limb_names for p in ("tube", "rod")
    }
    assert set(model) == expected
    for limb in res.limbs:
        arrow_color = scene.object(f"/parastiff/limb_forces/{limb.name}/shaft").color
        for piece in ("tube", "rod"):
            assert model[f"parastiff_{limb.name}_{piece}"].color == arrow_color  # coloured by the limb force
            assert model[f"parastiff_{limb.name}_{piece}"].limb == limb.name
    assert "/parastiff/ghost/parastiff_platform_disc" in scene.paths()  # the deflected platform too


def test_limb_cylinders_run_from_a_and_end_at_b(nomesh):
    cfg, res, scene, _ = nomesh
    for i, limb in enumerate(res.limbs):
        a, b = np.asarray(limb.base_point), np.asarray(limb.platform_point)
        s = (b - a) / limb.length
        half = 0.5 * float(cfg.mechanism.length_limits[1][i])  # half the longest length: 0.30 m
        tube = scene.object(f"/parastiff/model/parastiff_{limb.name}_tube").transform
        rod = scene.object(f"/parastiff/model/parastiff_{limb.name}_rod").transform
        # unit cylinders along +y from -1/2 to +1/2, scaled to (r, length, r)
        np.testing.assert_allclose(tube @ [0, -0.5, 0, 1], [*a, 1], atol=GEOM_TOL)
        np.testing.assert_allclose(rod @ [0, 0.5, 0, 1], [*b, 1], atol=GEOM_TOL)
        np.testing.assert_allclose(tube[:3, 1], min(half, limb.length) * s, atol=GEOM_TOL)
        np.testing.assert_allclose(rod[:3, 1], min(limb.length, max(half, limb.length - half)) * s, atol=GEOM_TOL)
        assert np.linalg.norm(rod[:3, 0]) == pytest.approx(PAPER_ROD_RADIUS, rel=1e-12)  # sqrt(A / pi) of the rod section
        assert np.linalg.norm(tube[:3, 2]) == pytest.approx(TUBE_TO_ROD * PAPER_ROD_RADIUS, rel=1e-12)


def test_discs_lie_on_the_joint_circles(nomesh):
    cfg, res, scene, _ = nomesh
    a = np.array([limb.base_point for limb in res.limbs])
    b = np.array([limb.platform_point for limb in res.limbs])
    base = scene.object("/parastiff/model/parastiff_base_disc")
    platform = scene.object("/parastiff/model/parastiff_platform_disc")
    for obj, points, outward in ((base, a, -1.0), (platform, b, 1.0)):
        thickness, radius, _ = obj.shape.size
        centre = points.mean(axis=0)
        assert radius == pytest.approx(DISC_MARGIN * np.linalg.norm(points - centre, axis=1).max(), rel=1e-12)
        assert thickness == pytest.approx(DISC_THICKNESS * radius, rel=1e-12)
        axis = obj.transform[:3, 1]  # the cylinder's +y: the disc's normal
        np.testing.assert_allclose(np.abs((points - centre) @ axis), 0.0, atol=1e-12)  # the joint centres lie in its plane
        np.testing.assert_allclose(obj.transform[:3, 3], centre + 0.5 * thickness * axis, atol=1e-12)  # one face on the joint plane
        base_to_platform = b.mean(axis=0) - a.mean(axis=0)
        assert outward * (axis @ base_to_platform) > 0  # the base below its joints, the platform above


def test_a_fixed_length_limb_is_one_strut_from_a_to_b(tmp_path):
    mech = parastiff.load(paper_copy(tmp_path, model="mixed_5ups_1us"))
    fixed = [limb for limb in mech.limbs if not limb.actuated]
    assert [limb.type for limb in fixed] == ["US"]
    with pytest.warns(VisualGeometryWarning):
        visuals = VisualModel(mech)
    names = {p.name for p in visuals.parts}
    assert f"parastiff_{fixed[0].name}_strut" in names and f"parastiff_{fixed[0].name}_tube" not in names
    cfg = mech.home()
    strut = visuals.placements(cfg)[f"parastiff_{fixed[0].name}_strut"]
    state = cfg.limbs[mech.limb_names.index(fixed[0].name)]
    np.testing.assert_allclose(strut @ [0, -0.5, 0, 1], [*state.base_point, 1], atol=GEOM_TOL)
    np.testing.assert_allclose(strut @ [0, 0.5, 0, 1], [*state.platform_point, 1], atol=GEOM_TOL)


def test_disc_of_points_in_a_plane():
    angles = np.linspace(0, 2 * np.pi, 6, endpoint=False)
    points = np.c_[0.2 * np.cos(angles), 0.2 * np.sin(angles), np.zeros(6)]
    shape, placement = disc(points, np.array([0.0, 0.0, 0.4]), 0.15)
    assert shape.size == pytest.approx((DISC_THICKNESS * 0.23, 0.23, 0.23), rel=1e-12)
    np.testing.assert_allclose(placement[:3, 1], [0, 0, -1], atol=1e-12)  # away from the point above
    np.testing.assert_allclose(placement[:3, 3], [0, 0, -0.5 * DISC_THICKNESS * 0.23], atol=1e-12)


def test_only_the_owners_that_lost_their_visuals_get_primitives(tmp_path):
    # leg1's tube mesh is missing; the base has no visual at all (no warning for that alone)
    mech = parastiff.load(paper_copy(tmp_path / "partial", count=3, drop=()))  # base, platform and leg1 tube become meshes
    with pytest.warns(VisualGeometryWarning, match="3 meshes not found.*primitives drawn for limb leg1, the platform and the base"):
        visuals = VisualModel(mech)
    assert {p.owner for p in visuals.parts if p.stand_in} == {"leg1", "platform", "fixed"}
    assert {p.name for p in visuals.parts if not p.stand_in} >= {"leg1_rod_0", "leg2_tube_0", "leg2_rod_0"}  # what it kept

    bare = parastiff.load(paper_copy(tmp_path / "bare", mesh=None, drop=("base", "leg3_tube", "leg3_rod")))
    with warnings.catch_warnings():
        warnings.simplefilter("error", VisualGeometryWarning)
        visuals = VisualModel(bare)
    assert visuals.warnings == ()
    assert {p.name for p in visuals.parts if p.stand_in} == {"parastiff_base_disc", "parastiff_leg3_tube", "parastiff_leg3_rod"}


def test_meshes_found_through_package_dirs_and_ros_package_path(tmp_path, monkeypatch):
    monkeypatch.delenv("ROS_PACKAGE_PATH", raising=False)
    mesh = make_mesh_package(tmp_path / "deps")
    mech = parastiff.load(paper_copy(tmp_path / "robot", mesh="package://mypkg/meshes/leg.stl"))
    with warnings.catch_warnings():
        warnings.simplefilter("error", VisualGeometryWarning)
        visuals = VisualModel(mech, package_dirs=[tmp_path / "deps"])
        monkeypatch.setenv("ROS_PACKAGE_PATH", str(tmp_path / "deps"))
        from_environment = VisualModel(mech)
    for found in (visuals, from_environment):
        assert found.warnings == () and not any(p.stand_in for p in found.parts) and len(found.parts) == 14
        assert {(p.shape.kind, p.shape.mesh_path) for p in found.parts} == {("mesh", str(mesh))}


def test_a_mesh_that_cannot_be_loaded_is_left_out(tmp_path):
    make_mesh_package(tmp_path / "deps", content="not an STL file\n")
    path = paper_copy(tmp_path / "robot", mesh="package://mypkg/meshes/leg.stl", count=1)  # the base only
    with pytest.warns(
        VisualGeometryWarning, match=r"1 mesh unreadable \('package://mypkg/meshes/leg.stl': .*\); primitives drawn for the base$"
    ):
        visuals = VisualModel(parastiff.load(path), package_dirs=[tmp_path / "deps"])
    assert [p.name for p in visuals.parts if p.stand_in] == ["parastiff_base_disc"]
    assert len([p for p in visuals.parts if not p.stand_in]) == 13  # every other visual kept


def test_a_model_without_a_file_is_drawn_as_primitives(paper_mech):
    # A mechanism loaded from text keeps its (normalised) URDF text: its own visuals are
    # drawn from it. Without a file and without that text, primitives stand in.
    text = (models_dir() / "paper_6sps.urdf").read_text(encoding="utf-8")
    mech = parastiff.load_mechanism_from_string(text, name="from_text")
    own = VisualModel(mech)
    assert own.warnings == () and [p.name for p in own.parts] == [p.name for p in VisualModel(paper_mech).parts]
    mech.urdf_text = None
    with pytest.warns(VisualGeometryWarning, match=r"^from_text: the visual geometry is not drawn: no URDF file to read it from"):
        visuals = VisualModel(mech)
    assert all(p.stand_in for p in visuals.parts) and len(visuals.parts) == 14
    given = VisualModel(mech, urdf_text=text)  # the text itself: its own visuals
    assert given.warnings == () and [p.name for p in given.parts] == [p.name for p in VisualModel(paper_mech).parts]


def test_sweep_with_primitives_keeps_one_set_of_objects(tmp_path):
    mech = parastiff.load(paper_copy(tmp_path))
    with pytest.warns(VisualGeometryWarning) as record:
        sweep = build_sweep(mech, [[0, 0, 0.40, 0, 0, 0], [0.02, 0, 0.45, 0.2, 0.1, 0], [0, 0, 0.5, 0, 0, 0]], WRENCH)
    assert len(record) == 1
    tracks = animation_tracks(sweep)
    lengths = [scale[1] for scale in tracks["/parastiff/model/parastiff_leg1_rod"]["scale"]]
    limb_lengths = [cfg.limbs[0].length for cfg in sweep.configurations]
    half = 0.5 * float(mech.length_limits[1][0])
    np.testing.assert_allclose(lengths, [min(L, max(half, L - half)) for L in limb_lengths], rtol=1e-12)


def run_view(*argv: str) -> subprocess.CompletedProcess[str]:
    """``parastiff view ARGV`` in a fresh interpreter (this checkout's parastiff), to read its real stderr."""
    src = Path(parastiff.__file__).resolve().parents[1]
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(src), os.environ.get("PYTHONPATH", "")])}
    code = "import sys; from parastiff.cli.main import main; sys.exit(main(sys.argv[1:]))"
    return subprocess.run([sys.executable, "-c", code, "view", *argv], capture_output=True, text=True, timeout=180, env=env)


def test_view_static_prints_one_warning_line(tmp_path):
    require_module("meshcat", "pip install parastiff[viewer]")
    model = paper_copy(tmp_path / "robot")
    out = tmp_path / "out.html"
    done = run_view(str(model), "--pose", "0,0,0.43,pi/9,pi/9,0", "--wrench", "1,1,-1,1,1,1", "--static", str(out))
    assert done.returncode == 0, done.stderr
    assert done.stderr.splitlines() == [
        "parastiff: warning: paper_copy: 14 meshes not found ('package://nopkg/leg.stl'); primitives drawn for 6 limbs, "
        "the platform and the base; --package-dir DIR (package_dirs in Python) adds a folder to look for packages in"
    ]
    assert "parastiff-legend" in out.read_text(encoding="utf-8") and f"wrote {out}" in done.stdout

    make_mesh_package(tmp_path / "deps")
    found = paper_copy(tmp_path / "found", mesh="package://mypkg/meshes/leg.stl")
    done = run_view(str(found), "--package-dir", str(tmp_path / "none"), "--package-dir", str(tmp_path / "deps"), "--static", str(out))
    assert done.returncode == 0 and done.stderr == ""
