"""The scene the viewer would draw, read as data (no Meshcat, no browser).

Load case: paper_6sps at pose [0, 0, 0.43, pi/9, pi/9, 0] [m, rad] under
W = [1, 1, -1, 1, 1, 1] [N, N m], which puts some limbs in tension and others in
compression.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

import parastiff
from parastiff.errors import InvalidInputError
from parastiff.viewer import COMPRESSION, TENSION, ForceColormap, SceneOptions, build_scene, build_sweep, interpolate_poses
from parastiff.viewer.animation import animation_tracks, decompose
from parastiff.viewer.arrows import Arrow, ArrowStyle, rotation_from_y
from parastiff.viewer.colors import NEUTRAL, to_hex
from parastiff.viewer.scene import ghost_motion

POSE = [0.0, 0.0, 0.43, math.pi / 9, math.pi / 9, 0.0]
WRENCH = [1.0, 1.0, -1.0, 1.0, 1.0, 1.0]
RATIO_TOL = 1e-9  # arrow length / |f| is one number for every limb; only rounding separates them
GEOM_TOL = 1e-12  # [m] placements built from the same floats


@pytest.fixture(scope="module")
def case(paper_mech):
    cfg = paper_mech.at(POSE)
    res = cfg.analyze(WRENCH)
    return cfg, res, build_scene(cfg, res)


def test_load_case_has_both_signs(case):
    _, res, _ = case
    forces = [limb.force for limb in res.limbs]
    assert max(forces) > 1.0 and min(forces) < -1.0  # [N]: both signs, well away from zero


def test_object_names(case):
    cfg, res, scene = case
    paths = scene.paths()
    assert len(paths) == len(set(paths))
    for limb in res.limbs:
        assert f"/parastiff/model/{limb.name}_tube_0" in paths
        assert f"/parastiff/model/{limb.name}_rod_0" in paths
        assert f"/parastiff/limb_forces/{limb.name}/shaft" in paths
        assert f"/parastiff/limb_forces/{limb.name}/head" in paths
    for name in ("/parastiff/model/base_0", "/parastiff/model/platform_0", "/parastiff/wrench/force/shaft", "/parastiff/wrench/force/head"):
        assert name in paths
    # the moment arrow has a double head: a distinct style from the force arrows
    assert {"/parastiff/wrench/moment/shaft", "/parastiff/wrench/moment/head0", "/parastiff/wrench/moment/head1"} <= set(paths)
    assert "/parastiff/ghost/platform_0" in paths
    assert all(re.fullmatch(r"/parastiff/[a-z_]+/[A-Za-z0-9_/]+", p) for p in paths)


def test_limb_colours_follow_the_sign(case):
    _, res, scene = case
    f_max = max(abs(limb.force) for limb in res.limbs)
    for limb in res.limbs:
        for part in ("tube_0", "rod_0"):
            color = np.array(scene.object(f"/parastiff/model/{limb.name}_{part}").color)
            arrow_color = np.array(scene.object(f"/parastiff/limb_forces/{limb.name}/shaft").color)
            np.testing.assert_array_equal(color, arrow_color)
            target = np.array(TENSION if limb.force > 0 else COMPRESSION)
            weight = 0.35 + 0.65 * abs(limb.force) / f_max  # ForceColormap defaults
            np.testing.assert_allclose(color, np.array(NEUTRAL) + weight * (target - np.array(NEUTRAL)), atol=1e-15)
            if limb.force > 0:
                assert color[0] > color[2]  # red over blue
            else:
                assert color[2] > color[0]
    strongest = max(res.limbs, key=lambda limb: abs(limb.force))
    expected = TENSION if strongest.force > 0 else COMPRESSION
    assert scene.object(f"/parastiff/model/{strongest.name}_rod_0").color == pytest.approx(expected, abs=1e-15)


def test_arrow_lengths_proportional_to_forces(case):
    cfg, res, scene = case
    ratios = [scene.limb_arrows[limb.name].length / abs(limb.force) for limb in res.limbs]
    assert max(ratios) - min(ratios) <= RATIO_TOL * max(ratios)
    assert ratios[0] == pytest.approx(scene.force_scale, rel=RATIO_TOL)
    longest = max(arrow.length for arrow in scene.limb_arrows.values())
    mean_length = np.mean([limb.length for limb in res.limbs])
    assert longest == pytest.approx(0.5 * mean_length, rel=RATIO_TOL)  # the default target length [m]


def test_arrow_directions_and_points(case):
    cfg, res, scene = case
    total = np.zeros(3)
    for limb in res.limbs:
        arrow = scene.limb_arrows[limb.name]
        axis = (limb.platform_point - limb.base_point) / limb.length
        np.testing.assert_allclose(arrow.vector, limb.force * scene.force_scale * axis, atol=GEOM_TOL)
        # tension: tail at B, away from the limb; compression: tip at B, into it
        anchor = arrow.start if limb.force > 0 else arrow.tip
        np.testing.assert_allclose(anchor, limb.platform_point, atol=GEOM_TOL)
        total += arrow.vector
    # the arrows are f_i s_i: they add up to the external force (equilibrium), at the same scale
    np.testing.assert_allclose(total, np.array(WRENCH[:3]) * scene.force_scale, atol=1e-9 * scene.force_scale)
    np.testing.assert_allclose(scene.force_arrow.tip, cfg.reference_point, atol=GEOM_TOL)
    np.testing.assert_allclose(scene.force_arrow.vector, np.array(WRENCH[:3]) * scene.force_scale, atol=GEOM_TOL)
    np.testing.assert_allclose(scene.moment_arrow.start, cfg.reference_point, atol=GEOM_TOL)
    np.testing.assert_allclose(scene.moment_arrow.vector, np.array(WRENCH[3:]) * scene.moment_scale, atol=GEOM_TOL)
    assert scene.moment_scale == pytest.approx(scene.force_scale / cfg.mechanism.characteristic_length, rel=1e-15)


def test_arrow_parts_span_the_arrow():
    style = ArrowStyle(shaft_radius=0.01, head_radius=0.02, head_length=0.05, heads=2)
    arrow = Arrow(np.array([0.1, -0.2, 0.3]), np.array([0.3, 0.4, -1.2]), style)
    parts = arrow.parts()
    assert [name for name, _, _ in parts] == ["shaft", "head0", "head1"]
    # unit primitives along +y from -1/2 to +1/2: the parts' end points chain from start to tip
    ends = [(t @ [0, -0.5, 0, 1])[:3] for _, _, t in parts], [(t @ [0, 0.5, 0, 1])[:3] for _, _, t in parts]
    np.testing.assert_allclose(ends[0][0], arrow.start, atol=GEOM_TOL)
    for k in range(len(parts) - 1):
        np.testing.assert_allclose(ends[1][k], ends[0][k + 1], atol=GEOM_TOL)
    np.testing.assert_allclose(ends[1][-1], arrow.tip, atol=GEOM_TOL)
    radius = np.linalg.norm(parts[0][2][:3, 0])
    assert radius == pytest.approx(0.01, rel=1e-12)


@pytest.mark.parametrize("direction", [[0, 1, 0], [0, -1, 0], [1, 0, 0], [0.3, -0.2, 0.9], [0, -1, 1e-13]])
def test_rotation_from_y(direction):
    d = np.array(direction, dtype=float)
    d /= np.linalg.norm(d)
    r = rotation_from_y(d)
    np.testing.assert_allclose(r @ [0, 1, 0], d, atol=1e-12)
    np.testing.assert_allclose(r.T @ r, np.eye(3), atol=1e-12)
    assert np.linalg.det(r) == pytest.approx(1.0, abs=1e-12)


def test_ghost_is_the_magnified_deflection(case):
    cfg, res, scene = case
    factor = scene.deflection_scale
    ghost = scene.object("/parastiff/ghost/platform_0").transform
    model = scene.object("/parastiff/model/platform_0").transform
    motion = ghost @ np.linalg.inv(model)
    # the reference point moves by factor * dp [m]
    moved_reference = motion[:3, :3] @ cfg.reference_point + motion[:3, 3]
    np.testing.assert_allclose(moved_reference - cfg.reference_point, factor * res.deflection[:3], atol=1e-12)
    expected = ghost_motion(cfg.reference_point, res.deflection, factor)
    np.testing.assert_allclose(motion, expected, atol=1e-12)
    char = cfg.mechanism.characteristic_length
    moved = factor * (np.linalg.norm(res.deflection[:3]) + char * np.linalg.norm(res.deflection[3:]))
    assert moved == pytest.approx(0.3 * char, rel=1e-12)  # the default magnification rule


def test_options(case, paper_mech):
    cfg, res, _ = case
    scene = build_scene(cfg, res, SceneOptions(force_scale=0.01, deflection_scale=1000.0))
    for limb in res.limbs:
        assert scene.limb_arrows[limb.name].length == pytest.approx(0.01 * abs(limb.force), rel=RATIO_TOL)
    assert scene.deflection_scale == 1000.0
    assert "10 mm/N" in scene.legend() and "x 1000" in scene.legend()
    bare = build_scene(cfg, res, SceneOptions(ghost=False))
    assert not any(p.startswith("/parastiff/ghost/") for p in bare.paths())
    with pytest.raises(InvalidInputError):
        SceneOptions(force_scale=-1.0)
    with pytest.raises(InvalidInputError):
        SceneOptions(deflection_scale=float("nan"))


def test_pure_moment_and_zero_load(paper_mech):
    cfg = paper_mech.at(POSE)
    scene = build_scene(cfg, cfg.analyze([0, 0, 0, 0, 0, 1.0]))
    assert scene.force_arrow is None and not any(p.startswith("/parastiff/wrench/force") for p in scene.paths())
    assert scene.moment_arrow is not None
    unloaded = build_scene(cfg, cfg.analyze([0, 0, 0, 0, 0, 0]))
    assert unloaded.force_scale == 0.0 and unloaded.deflection_scale == 0.0
    assert not any(p.startswith(("/parastiff/limb_forces", "/parastiff/wrench", "/parastiff/ghost")) for p in unloaded.paths())
    for obj in unloaded.objects:
        if obj.limb is not None:
            assert obj.color == NEUTRAL


def test_colormap():
    cmap = ForceColormap()
    assert cmap.color(0.0, 5.0) == NEUTRAL
    assert cmap.color(5.0, 5.0) == pytest.approx(TENSION)
    assert cmap.color(-5.0, 5.0) == pytest.approx(COMPRESSION)
    assert cmap.intensity(1.0, 0.0) == 0.0
    assert to_hex((1.0, 0.5, 0.0)) == 0xFF8000


@pytest.mark.parametrize("name", parastiff.builtin_names())
def test_every_builtin_model_has_coloured_limbs(all_mechs, name):
    mech = all_mechs[name]
    cfg = mech.home()
    scene = build_scene(cfg, cfg.analyze([0.0, 0.0, -100.0, 0.0, 0.0, 0.0]))
    owners = {obj.limb for obj in scene.objects if obj.kind == "model"}
    assert owners - {None} == set(mech.limb_names)  # every limb has visual geometry of its own
    assert any(obj.kind == "model" and obj.limb is None and "platform" in obj.path for obj in scene.objects)


def test_sweep_frames(paper_mech):
    poses = interpolate_poses([0, 0, 0.40, 0, 0, 0], [0.02, 0, 0.45, 0.2, 0.1, 0], 5)
    sweep = build_sweep(paper_mech, list(poses), WRENCH)
    assert len(sweep.scenes) == 5
    paths = sweep.scenes[0].paths()
    assert all(scene.paths() == paths for scene in sweep.scenes)
    assert len({scene.force_scale for scene in sweep.scenes}) == 1
    f_max = max(abs(f) for res in sweep.results for f in (limb.force for limb in res.limbs))
    longest = max(a.length for scene in sweep.scenes for a in scene.limb_arrows.values())
    # one scale for the path: the largest force of any frame is drawn at most the default target length [m]
    assert longest <= 0.5 * max(np.mean([limb.length for limb in res.limbs]) for res in sweep.results) * (1 + 1e-12)
    assert longest == pytest.approx(f_max * sweep.scenes[0].force_scale, rel=RATIO_TOL)
    tracks = animation_tracks(sweep)
    leg1 = tracks["/parastiff/model/leg1_rod_0"]
    assert len(leg1["position"]) == 5 and len(leg1["material.color"]) == 5
    for k, scene in enumerate(sweep.scenes):
        obj = scene.object("/parastiff/limb_forces/leg2/shaft")
        position, quaternion, scale = decompose(obj.transform)
        assert tracks[obj.path]["scale"][k] == scale
        assert np.linalg.norm(quaternion) == pytest.approx(1.0, abs=1e-12)
    with pytest.raises(InvalidInputError):
        interpolate_poses([0, 0, 0.4, 0, 0, 0], [0, 0, 0.4, 0, 0, 0], 1)


def test_decompose_roundtrip():
    r = rotation_from_y([0.2, 0.5, -0.8])
    t = np.eye(4)
    t[:3, :3] = r @ np.diag([0.01, 0.3, 0.02])
    t[:3, 3] = [1, 2, 3]
    position, (x, y, z, w), scale = decompose(t)
    rebuilt = np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )
    np.testing.assert_allclose(rebuilt, r, atol=1e-12)
    np.testing.assert_allclose(scale, [0.01, 0.3, 0.02], rtol=1e-12)
    assert position == [1, 2, 3]


def test_core_does_not_import_the_viewer():
    import subprocess
    import sys

    code = (
        "import sys, parastiff; m = parastiff.load('paper_6sps'); m.at(m.home_pose).analyze([0,0,-1,0,0,0]); "
        "print([k for k in sys.modules if k.startswith(('parastiff.viewer', 'meshcat'))])"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, check=True)
    assert out.stdout.strip() == "[]"


def test_interpolate_named_coordinates():
    poses = interpolate_poses({"roll": 0.0, "pitch": 0.0}, {"pitch": -0.1, "roll": 0.2}, 3)
    assert poses == [{"pitch": 0.0, "roll": 0.0}, {"pitch": -0.05, "roll": 0.1}, {"pitch": -0.1, "roll": 0.2}]
    with pytest.raises(InvalidInputError, match="same form"):
        interpolate_poses({"roll": 0.0}, [0, 0, 0.4, 0, 0, 0], 3)
    with pytest.raises(InvalidInputError, match="same form"):
        interpolate_poses({"roll": 0.0}, {"pitch": 0.1}, 3)


def test_send_rejects_a_shape_it_cannot_draw():
    from .conftest import require_module

    require_module("meshcat", "pip install parastiff[viewer]")
    from parastiff.viewer.send import DRAWN_KINDS, meshcat_geometry
    from parastiff.viewer.visual_model import Shape

    for shape in (Shape("torus", (1.0, 0.1)), Shape("mesh", (1.0, 1.0, 1.0), "part.ply"), Shape("mesh", (1.0, 1.0, 1.0))):
        with pytest.raises(InvalidInputError) as caught:
            meshcat_geometry(shape)
        message = str(caught.value)
        assert "\n" not in message and repr(shape.kind) in message and all(kind in message for kind in DRAWN_KINDS)


# The viewer modules allowed to reach Meshcat (its package, its ZeroMQ transport, or the lazy
# importer in _deps.py): send.py draws everything; session.py launches the server process and
# connects the meshcat.Visualizer to it; meshcat_server.py is that process (Meshcat's bridge, bound
# to one address); _deps.py is the importer that gives the install hint.
MESHCAT_MODULES = {"send.py", "session.py", "meshcat_server.py", "_deps.py"}
MESHCAT_CALLS = {"set_object", "set_transform", "set_property", "set_animation", "static_html", "delete", "send", "at_frame"}


def test_only_send_talks_to_meshcat():
    import ast
    from pathlib import Path

    import parastiff.viewer

    touching, calling = set(), set()
    for path in sorted(Path(parastiff.viewer.__file__).parent.glob("*.py")):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                roots = {alias.name.split(".")[0] for alias in node.names}
            elif isinstance(node, ast.ImportFrom):
                roots = {str(node.module).split(".")[0]} if node.level == 0 else ({"meshcat"} if node.module == "_deps" else set())
            else:
                roots = set()
            if roots & {"meshcat", "zmq"}:
                touching.add(path.name)
            # a Meshcat method, called or passed on: vis.set_object(...), vis["/x"].set_transform(...), vis.static_html
            if isinstance(node, ast.Attribute) and node.attr in MESHCAT_CALLS:
                calling.add(path.name)
    assert "send.py" in touching and touching <= MESHCAT_MODULES, sorted(touching - MESHCAT_MODULES)
    assert calling == {"send.py"}, sorted(calling)


def test_limbs_coloured_by_their_share_of_the_strain_energy(case):
    # The limb with the largest share is drawn in the full weak-link colour, every other one
    # between grey and it in proportion to its share; the force arrows keep the force colours.
    from parastiff.viewer.colors import WEAK_LINK, EnergyColormap, mix

    cfg, res, by_force = case
    scene = build_scene(cfg, res, SceneOptions(color_by="energy"))
    shares = res.limb_shares()
    weakest = max(shares, key=shares.get)
    for obj in scene.objects:
        if obj.kind == "model" and obj.limb is not None:
            expected = mix(NEUTRAL, WEAK_LINK, shares[obj.limb] / shares[weakest])
            assert obj.color == pytest.approx(expected, abs=1e-15)
            if obj.limb == weakest:
                assert obj.color == pytest.approx(WEAK_LINK, abs=1e-15)
    arrows = [(o.path, o.color) for o in scene.objects if o.kind == "limb_force"]
    assert arrows == [(o.path, o.color) for o in by_force.objects if o.kind == "limb_force"]
    top = res.weakest_links()[0]
    assert f"largest share of the strain energy ({top.limb}" in scene.legend()
    assert EnergyColormap().color(float("nan"), 1.0) == NEUTRAL


def test_an_unknown_colouring_is_refused():
    with pytest.raises(InvalidInputError, match="color_by must be one of force, energy"):
        SceneOptions(color_by="stress")


def test_an_animated_mesh_keeps_its_own_scale():
    # A URDF mesh drawn with scale (0.001, 0.002, 0.003): the animation's scale track must carry
    # the same per-axis scale Meshcat is given when the scene is first drawn, not 1.
    from parastiff.viewer.animation import Sweep
    from parastiff.viewer.scene import Scene, SceneObject, placement
    from parastiff.viewer.visual_parts import Shape

    transform = np.eye(4)
    transform[:3, 3] = [0.1, 0.2, 0.3]
    mesh = SceneObject("/parastiff/model/part", Shape("mesh", (0.001, 0.002, 0.003), "part.stl"), (0.5, 0.5, 0.5), 1.0, transform, "model")
    scene = Scene((mesh,), {}, None, None, {}, 1.0, 1.0, 0.0)
    tracks = animation_tracks(Sweep((scene, scene), (), (), 10.0))
    assert tracks["/parastiff/model/part"]["scale"][0] == pytest.approx([0.001, 0.002, 0.003], rel=1e-15)
    assert placement(mesh)[:3, :3] == pytest.approx(np.diag([0.001, 0.002, 0.003]), rel=1e-15)


def test_the_camera_frames_a_tall_robot_and_keeps_the_default_for_a_small_one():
    """The camera keeps its direction and moves out with the farthest joint centre (a 2 m hexapod no longer has it inside)."""
    from parastiff.model.build import render_template
    from parastiff.model.builtin import xacro_dir
    from parastiff.viewer.scene import joint_points
    from parastiff.viewer.send import CAMERA_POSITION, FRAMED_RADIUS, camera_framing

    paper = parastiff.load("paper_6sps").home()
    height, position = camera_framing(joint_points(paper), float(paper.reference_point[2]))
    assert position == CAMERA_POSITION and height == pytest.approx(0.6 * 0.43, rel=1e-12)
    text = render_template(
        xacro_dir() / "stewart_gough.urdf.xacro",
        {"height": "2.0", "base_radius": "1.0", "platform_radius": "0.7", "min_length": "1.0", "max_length": "3.0"},
    )
    tall = parastiff.load_mechanism_from_string(text, name="tall").home()
    points = joint_points(tall)
    height, position = camera_framing(points, float(tall.reference_point[2]))
    farthest = float(np.linalg.norm(points - [0.0, 0.0, height], axis=1).max())
    scale = np.linalg.norm(position) / np.linalg.norm(CAMERA_POSITION)
    assert scale == pytest.approx(farthest / FRAMED_RADIUS, rel=1e-12) and scale > 3.0
    assert np.allclose(np.array(position) / np.linalg.norm(position), np.array(CAMERA_POSITION) / np.linalg.norm(CAMERA_POSITION))


def test_a_singular_design_is_drawn_unloaded_with_a_warning(tmp_path, capsys):
    """view draws a design singular everywhere (every leg through the platform centre) with no load, and says why."""
    from parastiff.cli import main
    from parastiff.model.build import render_template
    from parastiff.model.builtin import xacro_dir

    urdf = tmp_path / "concurrent.urdf"
    urdf.write_text(render_template(xacro_dir() / "stewart_gough.urdf.xacro", {"platform_radius": "0.0"}))
    out = tmp_path / "concurrent.html"
    assert main(["view", str(urdf), "--static", str(out)]) == 0
    err = capsys.readouterr().err
    assert "the design is singular everywhere" in err and err.rstrip().endswith("drawn without its load")
    assert out.stat().st_size > 10_000


def test_a_general_legs_arrow_is_the_force_it_transmits():
    """Offset Cardans: each arrow is the leg's transmitted force (along the line meeting its axes, not A B); they add up to the load."""
    from parastiff.viewer.scene import build_scene

    mech = parastiff.load("offset_cardan_hexapod")
    cfg = mech.at(mech.home_pose.as_vector() + [0.01, -0.02, 0.01, 0.05, 0.02, -0.03])
    result = cfg.analyze(WRENCH)
    scene = build_scene(cfg, result)
    total = np.zeros(3)
    for i, limb in enumerate(result.limbs):
        vector = scene.limb_arrows[limb.name].vector
        force = cfg.limbs[i].actuation_wrenches[:3, 0] * limb.force  # a unit slide force's wrench, times the slide's force
        np.testing.assert_allclose(vector, force * scene.force_scale, rtol=1e-12, atol=1e-15)
        axis = (limb.platform_point - limb.base_point) / limb.length
        assert np.linalg.norm(np.cross(vector / np.linalg.norm(vector), axis)) > 1e-4  # not along A B (8e-4 rad off with 20 mm offsets)
        total += vector
    np.testing.assert_allclose(total, np.array(WRENCH[:3]) * scene.force_scale, atol=1e-9 * scene.force_scale)
