"""Built-in models: up to date with the templates, loadable, closable, analysable."""

from __future__ import annotations

import numpy as np
import pytest

import parastiff
from parastiff.model.build import build_models, render_builtin, stale_models
from parastiff.model.builtin import builtin_models, models_dir

from .cases import POSES


def test_models_folder_is_up_to_date_with_xacro():
    stale = stale_models()
    assert stale == [], f"models/ is stale against xacro/ for {stale}: run `parastiff build`"


def test_every_builtin_model_is_listed_and_built():
    names = parastiff.builtin_names()
    assert {"paper_6sps", "hexapod_6ups", "stewart_6_3", "spherical_3ups_3us"} <= set(names)
    for name in names:
        assert (models_dir() / f"{name}.urdf").is_file()
    assert sorted(p.stem for p in models_dir().glob("*.urdf")) == sorted(names)


def test_build_writes_identical_files(tmp_path):
    written = build_models(["paper_6sps"], tmp_path)
    assert written == [tmp_path / "paper_6sps.urdf"]
    assert written[0].read_text() == (models_dir() / "paper_6sps.urdf").read_text()
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")], "temporary files left behind"


def test_paper_model_states_its_parameters():
    text = (models_dir() / "paper_6sps.urdf").read_text()
    assert "base_beta0:=100" in text and "platform_beta0:=100" in text
    model = {m.name: m for m in builtin_models()}["paper_6sps"]
    assert model.args["diameter"] == "0.06" and model.args["young"] == "2.1e11"


@pytest.mark.parametrize("name", list(POSES))
def test_every_model_loads_closes_and_analyses(all_mechs, name):
    mech = all_mechs[name]
    for pose in POSES[name]:
        cfg = mech.at(pose)
        assert cfg.closure_residual() < 1e-10  # the closure tolerance
        res = cfg.analyze([1, 2, -3, 0.1, 0.2, 0.3])
        assert np.all(np.isfinite(res.deflection))
        assert len(res.limbs) == len(mech.limbs)


def test_limb_types_and_layouts(all_mechs):
    assert [l.type for l in all_mechs["paper_6sps"].limbs] == ["SPS"] * 6
    assert [l.type for l in all_mechs["hexapod_6ups"].limbs] == ["UPS"] * 6
    assert [l.type for l in all_mechs["spherical_3ups_3us"].limbs] == ["US", "UPS"] * 3
    assert [l.type for l in all_mechs["mixed_5ups_1us"].limbs] == ["UPS"] * 5 + ["US"]
    assert all_mechs["hexapod_6ups"].layout == "floating"
    assert all_mechs["hexapod_6ups_hanging"].layout == "hanging"
    assert all_mechs["hexapod_6ups_hanging"].limbs[0].carries_platform


def test_both_layouts_give_the_same_stiffness(all_mechs):
    # Same geometry, two URDF trees: K must agree to rounding (1e-9 relative).
    pose = [0.01, 0.02, 0.42, 0.1, 0.05, -0.2]
    k1 = all_mechs["hexapod_6ups"].at(pose).stiffness_matrix
    k2 = all_mechs["hexapod_6ups_hanging"].at(pose).stiffness_matrix
    assert np.linalg.norm(k1 - k2) < 1e-9 * np.linalg.norm(k1)


def test_sps_and_ups_limbs_are_equally_stiff(all_mechs):
    # The paper's 6-SPS and the 6-UPS share geometry and rods: same K (1e-9).
    pose = [0.02, -0.01, 0.44, 0.1, 0.0, 0.1]
    k1 = all_mechs["paper_6sps"].at(pose).stiffness_matrix
    k2 = all_mechs["hexapod_6ups"].at(pose).stiffness_matrix
    assert np.linalg.norm(k1 - k2) < 1e-9 * np.linalg.norm(k1)


def test_spherical_mechanism_partial_pose(all_mechs):
    mech = all_mechs["spherical_3ups_3us"]
    cfg = mech.at({"roll": 0.1, "pitch": -0.15, "yaw": 0.2})
    # the US limbs meet at the reference point, which therefore cannot move
    assert np.allclose(cfg.pose.translation, mech.home_pose.translation, atol=1e-12)
    assert cfg.pose.rpy == pytest.approx((0.1, -0.15, 0.2), abs=1e-12)
    full = mech.at(cfg.pose.as_vector())  # a consistent full pose is accepted
    assert np.allclose(full.q, cfg.q, atol=1e-9)


def test_spherical_mechanism_inconsistent_pose_names_the_limb(all_mechs):
    with pytest.raises(parastiff.InconsistentPoseError, match=r"limb us1 \(US\)"):
        all_mechs["spherical_3ups_3us"].at([0.01, 0, 0.35, 0.1, 0, 0])


def test_too_few_coordinates_for_six_dof(all_mechs):
    with pytest.raises(parastiff.InvalidInputError, match="6 DOF"):
        all_mechs["paper_6sps"].at({"roll": 0.1})


@pytest.mark.parametrize("name", ["paper_6sps", "hexapod_6ups_hanging", "stewart_6_3", "spherical_3ups_3us", "mixed_5ups_1us"])
def test_forward_kinematics_inverts_the_inverse(all_mechs, name):
    mech = all_mechs[name]
    pose = POSES[name][0]
    cfg = mech.at(pose)
    lengths = {
        kin_name: length for kin_name, length, limb in zip(mech.limb_names, cfg.limb_lengths(), mech.limbs, strict=True) if limb.actuated
    }
    again = mech.forward(lengths)
    # Newton converges to 1e-13 m in leg length; the pose follows to ~1e-11.
    assert np.abs(again.pose.as_vector() - cfg.pose.as_vector()).max() < 1e-9


def test_rendered_models_are_deterministic():
    model = builtin_models()[0]
    assert render_builtin(model) == render_builtin(model)


@pytest.mark.parametrize("name", ["paper_6sps", "hexapod_6ups_hanging", "stewart_6_3"])
def test_newton_on_pinocchio_constraints_closes_from_a_perturbed_start(all_mechs, name):
    # The closed form is exact for the built-in limbs, so the Newton step on
    # Pinocchio's constraint residuals and Jacobians (used for limbs the closed form
    # does not cover) is exercised here from a start 0.05 rad/m off the solution.
    import pinocchio as pin

    from parastiff.kinematics.refine import newton_refine

    mech = all_mechs[name]
    cfg = mech.at(POSES[name][0])
    rng = np.random.default_rng(3)
    step = rng.uniform(-0.05, 0.05, mech.model.nv)
    if mech.free_flyer_id is not None:  # the platform pose is given: keep it
        iv = mech.model.joints[mech.free_flyer_id].idx_v
        step[iv : iv + 6] = 0.0
    start = pin.integrate(mech.model, cfg.q, step)
    solved = newton_refine(mech, start, cfg.pose.rotation, cfg.pose.translation)
    again = parastiff.kinematics.Configuration(mech, solved, cfg.pose)
    assert again.closure_residual() < 1e-10  # the closure tolerance
    # the limb geometry, and so K, is that of the closed-form configuration (1e-9 relative)
    assert np.linalg.norm(again.stiffness_matrix - cfg.stiffness_matrix) < 1e-9 * np.linalg.norm(cfg.stiffness_matrix)
