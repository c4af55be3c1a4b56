"""General serial legs: offset Cardan axes, slides off the joint centres, any chain of revolute and prismatic joints.

The oracle here takes from parastiff only the closed configuration q and which joints form
each leg; everything else is the test's own: every joint's twist from Pinocchio's joint
Jacobians of the mechanism's model at q (``computeJointJacobians``, moved to the platform
reference point by the test), the wrenches reciprocal to the passive twists from numpy's SVD,
the actuation wrench scaled so that its reciprocal product with the actuator's twist is 1,
the points A and B as least-squares points of the leg's end axes, and, for legs that also
transmit constraint wrenches, the Euler-Bernoulli energy of the rod from A to B integrated
by Gauss-Legendre quadrature. A second, physical check: the actuation wrench is the gradient
of the actuator's coordinate with respect to the platform pose, by central differences of
the inverse kinematics.
"""

from __future__ import annotations

import math
import warnings
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import parastiff
from parastiff.errors import ModelRepairWarning
from parastiff.importing.load import load_mechanism_from_string

THIRD = Path(__file__).parent / "data" / "third_party"
HADIYD = THIRD / "hadiyd_stewart_sdf" / "stewart_sdf.sdf"
INGRAM = THIRD / "ingram_style_sdf" / "six_ram_stand.sdf"
MODELS = Path(__file__).parents[1] / "models"

# Moving a U axis opens the loops of the built-in model; the importer closes them again and says so.
pytestmark = pytest.mark.filterwarnings("ignore::parastiff.errors.ModelRepairWarning")

K_RELATIVE = 1e-9
"""|K - K_oracle|_F / |K_oracle|_F. Both sides start from the same q and Pinocchio's joint
placements in double precision and differ in how they compute null spaces (eigh of P P^T
against an SVD) and sums: rounding, measured at most 7.2e-15 over the 13 poses below."""

GRADIENT_RELATIVE = 1e-6
"""|w - grad q_a| / |w| with central differences of step 1e-5 [m, rad]: the truncation error is
h^2/6 times the third derivative, ~1e-10 relative for legs of ~1 m, and the inverse kinematics
closes to 1e-12 m, which divided by 2h gives ~1e-7: 1e-6 leaves a margin of ten."""


def load_quietly(path: Path) -> parastiff.Mechanism:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ModelRepairWarning)
        return parastiff.load(path)


def relative(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.linalg.norm(a - b) / np.linalg.norm(b))


def offset_hexapod(offset: float) -> str:
    """The built-in 6-UPS hexapod with every leg's second U axis moved ``offset`` [m] along the leg: an offset Cardan, 2R-P-S."""
    text = (
        (MODELS / "hexapod_6ups.urdf").read_text().replace('platform_cone="75 deg"', 'platform_cone="180 deg"')
    )  # no cone on a general leg
    for i in range(1, 7):
        old = f'<child link="leg{i}_tube"/>\n    <origin rpy="0 0 0" xyz="0 0 0"/>'
        assert old in text
        text = text.replace(old, f'<child link="leg{i}_tube"/>\n    <origin rpy="0 0 0" xyz="0 0 {offset}"/>', 1)
    return text


# -- the test's own screws ------------------------------------------------------------------------


def least_squares_point(directions: np.ndarray, points: np.ndarray) -> np.ndarray:
    """The point nearest (least squares) to the lines through ``points`` along unit ``directions`` (k x 3)."""
    projectors = np.eye(3)[None] - directions[:, :, None] * directions[:, None, :]
    return np.linalg.solve(projectors.sum(axis=0), np.einsum("kij,kj->i", projectors, points))


def twists_about(model: pin.Model, q: np.ndarray, reference: np.ndarray) -> np.ndarray:
    """Every joint's twist (v; w) about ``reference`` in base axes at q (6 x nv), from Pinocchio's joint Jacobians."""
    data = model.createData()
    pin.computeJointJacobians(model, data, q)
    twists = data.J.copy()  # spatial: the velocity of the point at the base origin
    twists[:3] += np.cross(twists[3:].T, reference).T
    return twists


def joint_lines(model: pin.Model, q: np.ndarray, names: list[str]) -> tuple[np.ndarray, np.ndarray]:
    """The unit axes and origins (k x 3) of the named 1-DOF joints at q, in the base frame."""
    data = model.createData()
    pin.forwardKinematics(model, data, q)
    directions, origins = [], []
    for name in names:
        j = model.getJointId(name)
        local = (
            np.asarray(model.joints[j].extract().axis)
            if "Unaligned" in model.joints[j].shortname()
            else np.eye(3)["XYZ".index(model.joints[j].shortname()[-1])]
        )
        directions.append(data.oMi[j].rotation @ local)
        origins.append(data.oMi[j].translation.copy())
    return np.array(directions), np.array(origins)


def rod_compliance(
    wrenches: np.ndarray, a: np.ndarray, b: np.ndarray, reference: np.ndarray, young: float, shear: float, d: float
) -> np.ndarray:
    """C = d^2 U / df^2 of a round rod from A to B loaded at B by the wrenches' columns (6 x n, about ``reference``)."""
    length = float(np.linalg.norm(b - a))
    e = (b - a) / length
    area, second, polar = math.pi * d**2 / 4, math.pi * d**4 / 64, math.pi * d**4 / 32
    forces = wrenches[:3].T
    at_b = wrenches[3:].T + np.cross(reference - b, forces)
    nodes, weights = np.polynomial.legendre.leggauss(3)
    c = np.zeros((wrenches.shape[1],) * 2)
    for node, weight in zip(nodes, weights, strict=True):
        x = 0.5 * length * (node + 1.0)  # distance from B towards A
        moments = at_b + np.cross(x * e, forces)  # about the section at B - x e
        axial, torsion = forces @ e, moments @ e
        bending = moments - np.outer(torsion, e)
        density = (
            np.outer(axial, axial) / (young * area) + np.outer(torsion, torsion) / (shear * polar) + bending @ bending.T / (young * second)
        )
        c += 0.5 * length * weight * density
    return c


def closed_state(mech: parastiff.Mechanism, cfg: parastiff.Configuration) -> tuple[pin.Model, np.ndarray, pin.Data, np.ndarray, np.ndarray]:
    """The model, q, frames placed at q, the reference point P and every joint's twist about P (the oracles' start)."""
    model, q = mech.model, np.asarray(cfg.q)
    data = model.createData()
    pin.framesForwardKinematics(model, data, q)
    reference = cfg.reference_point
    return model, q, data, reference, twists_about(model, q, reference)


def oracle_k(mech: parastiff.Mechanism, cfg: parastiff.Configuration, young: float, shear: float | None, d: float) -> np.ndarray:
    """K of a mechanism of general prismatic legs at ``cfg`` (see the module's docstring)."""
    model, q, data, reference, twists = closed_state(mech, cfg)
    k = np.zeros((6, 6))
    for limb in mech.limbs:
        names = [model.names[j] for j in limb.joint_ids]
        kinds = ["P" if "JointModelP" in model.joints[j].shortname() else "R" for j in limb.joint_ids]
        slide = kinds.index("P")
        columns = [model.joints[j].idx_v for j in limb.joint_ids]
        leg_twists = twists[:, columns]
        home_directions, home_origins = joint_lines(model, pin.neutral(model), names)
        a = least_squares_point(home_directions[:slide], home_origins[:slide])
        if limb.spherical_closure:
            closure = mech.extension.closures[limb.closure_index]
            b = data.oMf[model.getBodyId(closure.link1)].act(np.array(closure.point1))
            # a rotation w about B moves P at w x (P - B)
            rotations = np.vstack([np.array([np.cross(axis, reference - b) for axis in np.eye(3)]).T, np.eye(3)])
            leg_twists = np.hstack([leg_twists, rotations])
        else:
            tip = least_squares_point(home_directions[slide + 1 :], home_origins[slide + 1 :])
            last = limb.joint_ids[-1]
            home_data = model.createData()
            pin.forwardKinematics(model, home_data, pin.neutral(model))
            b = data.oMi[last].act(home_data.oMi[last].actInv(tip))
        actuator = leg_twists[:, slide]
        passive = np.delete(leg_twists, slide, axis=1)
        _, s, vt = np.linalg.svd(passive.T)
        rank = int((s > 1e-9 * s[0]).sum())
        null = vt[rank:].T  # wrenches reciprocal to every passive twist
        w = null @ (null.T @ actuator)
        w = w / abs(w @ actuator)
        if w[:3] @ (b - a) < 0:
            w = -w
        length = float(np.linalg.norm(b - a))
        if null.shape[1] == 1:
            area = math.pi * d**2 / 4 if d else limb.rod.area  # the file's section, or the one the test's sidecar gives
            k += (young * area / length) * np.outer(w, w)
            continue
        _, _, vt_c = np.linalg.svd((null.T @ actuator)[None, :])
        constraints = null @ vt_c[1:].T
        j = np.hstack([constraints, w[:, None]])
        assert shear is not None
        k += j @ np.linalg.solve(rod_compliance(j, a, b, reference, young, shear, d), j.T)
    return 0.5 * (k + k.T)


def actuator_gradients(mech: parastiff.Mechanism, cfg: parastiff.Configuration, h: float = 1e-5) -> np.ndarray:
    """d q_a / d(pose) of every limb's actuated joint (n x 6), by central differences of the inverse kinematics.

    The pose moves by a translation of P and a rotation about base axes through P, so the
    gradient pairs with twists (v_P; w) as a wrench (F; M about P) does.
    """
    columns = [mech.model.joints[limb.actuated_joint_id].idx_q for limb in mech.limbs]
    rotation, position = cfg.pose.rotation, cfg.reference_point
    gradients = np.zeros((len(mech.limbs), 6))
    for k in range(6):
        moved = []
        for sign in (1.0, -1.0):
            step = np.zeros(6)
            step[k] = sign * h
            moved.append(np.asarray(mech.at(parastiff.Pose.from_matrix(pin.exp3(step[3:]) @ rotation, position + step[:3])).q)[columns])
        gradients[:, k] = (moved[0] - moved[1]) / (2 * h)
    return gradients


def assert_actuation_wrenches_are_gradients(cfg: parastiff.Configuration, gradients: np.ndarray) -> None:
    for i, lk in enumerate(cfg.limbs):
        w = lk.actuation_wrenches[:, 0]
        sign = 1.0 if gradients[i] @ w > 0 else -1.0  # the joint's axis may point either way along the leg
        assert np.linalg.norm(sign * gradients[i] - w) < GRADIENT_RELATIVE * np.linalg.norm(w)


def poses_around(mech: parastiff.Mechanism, lift: float = 0.0) -> list[np.ndarray]:
    home = mech.home_pose.as_vector() + np.array([0.0, 0.0, lift, 0.0, 0.0, 0.0])
    steps = [
        np.zeros(6),
        [0.02, 0.0, 0.0, 0.0, 0.0, 0.0],
        [0.0, -0.015, 0.02, 0.04, 0.0, 0.0],
        [0.01, 0.01, -0.01, 0.0, -0.03, 0.05],
        [-0.02, 0.015, 0.0, 0.02, 0.03, -0.06],
    ]
    return [home + np.asarray(step) for step in steps]


# -- the public files -----------------------------------------------------------------------------


def test_hadiyd_3r_p_3r_legs_load_as_published_and_give_the_oracle_k_at_five_poses():
    """HadiYd's Gazebo model: revolutes that miss a common point by 0.075 m (base) and 0.025 m (top); no axis_tolerance."""
    mech = load_quietly(HADIYD)
    assert [limb.type for limb in mech.limbs] == ["3R-P-3R"] * 6
    assert all(limb.general for limb in mech.limbs) and mech.mobility == 6
    info = {limb["name"]: limb for limb in mech.info()["limbs"]}
    assert info["leg1"]["general"] and math.isclose(info["leg1"]["axis_miss"], 0.075, rel_tol=1e-9)
    for pose in poses_around(mech, lift=0.3):  # the file's slides start at 0.1 m: home itself is out of stroke
        cfg = mech.at(pose)
        assert cfg.closure_residual() < 1e-10
        assert relative(cfg.stiffness_matrix, oracle_k(mech, cfg, 2.1e11, None, 0.05)) < K_RELATIVE


def test_ingram_style_2r_p_2r_legs_carry_a_torque_and_give_the_oracle_k():
    """Ingram-style U-P-U legs with 0.05 m between the two axes of each U: five freedoms, so one constraint wrench each."""
    mech = load_quietly(INGRAM)
    assert [limb.type for limb in mech.limbs] == ["2R-P-2R"] * 6
    assert mech.mobility == 3  # six torques about the legs' axes lock the platform's rotations (rigid joints)
    home = mech.home_pose.as_vector()
    for x, y, z in [(0.0, 0.0, 0.0), (0.03, 0.0, 0.0), (0.0, -0.02, 0.03), (0.02, 0.02, -0.02), (-0.03, 0.01, 0.05)]:
        cfg = mech.at({"x": home[0] + x, "y": home[1] + y, "z": home[2] + z})
        assert cfg.closure_residual() < 1e-10
        assert relative(cfg.stiffness_matrix, oracle_k(mech, cfg, 2.1e11, 8.1e10, 0.05)) < K_RELATIVE
    with pytest.raises(parastiff.InconsistentPoseError, match=r"six_ram_stand has 3 DOF and this pose violates its legs' constraints"):
        mech.at(home + [0.0, 0.0, 0.0, 0.05, 0.0, 0.0])


def test_offset_cardan_hexapod_gives_the_oracle_k():
    mech = load_mechanism_from_string(offset_hexapod(0.01))
    assert [limb.type for limb in mech.limbs] == ["2R-P-S"] * 6
    for pose in poses_around(mech):
        cfg = mech.at(pose)
        assert relative(cfg.stiffness_matrix, oracle_k(mech, cfg, mech.limbs[0].rod.young, None, 0.0)) < K_RELATIVE


@pytest.mark.parametrize("path", [HADIYD, "offset"])
def test_the_actuation_wrench_is_the_gradient_of_the_actuator_coordinate(path):
    mech = load_mechanism_from_string(offset_hexapod(0.01)) if path == "offset" else load_quietly(path)
    pose = poses_around(mech, lift=0.0 if path == "offset" else 0.3)[3]
    cfg = mech.at(pose)
    assert_actuation_wrenches_are_gradients(cfg, actuator_gradients(mech, cfg))


def test_offset_cardans_tend_to_the_ideal_joint_k_linearly():
    """K of offset Cardans (0.4 to 3.2 cm) against the ideal UPS: the gap halves with the offset, to within 1 %."""
    ideal = parastiff.load("hexapod_6ups")
    pose = ideal.home_pose.as_vector() + [0.01, -0.02, 0.03, 0.05, -0.03, 0.1]
    k0 = ideal.at(pose).stiffness_matrix
    gaps = [relative(load_mechanism_from_string(offset_hexapod(e)).at(pose).stiffness_matrix, k0) for e in (0.032, 0.016, 0.008, 0.004)]
    ratios = np.array(gaps[:-1]) / np.array(gaps[1:])
    # first order: the ratios tend to 2 with a second-order term that halves too (measured 2.036, 2.018, 2.009)
    assert np.all(np.abs(ratios - 2.0) < 0.05) and np.all(np.diff(np.abs(ratios - 2.0)) < 0), ratios
    assert 0.5 * 0.004 < gaps[-1] < 2 * 0.004  # about one per cent of K per centimetre on 0.5 m legs


def test_a_miss_of_cad_rounding_is_idealised_and_a_larger_one_is_a_general_leg(ups_text):
    """Default tolerance 1e-5 of the size: a Fusion 360 export's 2.5e-6 is rounding; 1e-4 of the size is a real offset."""
    reach = 0.6  # the largest joint-origin distance of the built-in hexapod, about
    rounded = load_mechanism_from_string(offset_hexapod(2.5e-6 * reach))
    assert [limb.type for limb in rounded.limbs] == ["UPS"] * 6
    offset = load_mechanism_from_string(offset_hexapod(1e-4 * reach))
    assert [limb.type for limb in offset.limbs] == ["2R-P-S"] * 6
    tolerant = load_mechanism_from_string(offset_hexapod(1e-4 * reach).replace("</robot>", '<joint_axes tolerance="1e-3"/></robot>'))
    assert [limb.type for limb in tolerant.limbs] == ["UPS"] * 6  # the user's choice to idealise


def test_a_general_slide_outside_its_stroke_names_the_joint():
    mech = load_quietly(HADIYD)
    with pytest.raises(
        parastiff.UnreachablePoseError,
        match=r"stewart_sdf: limb leg1's prismatic joint piston1_prismatic_joint would be at 0 m, outside its stroke \[0\.1, 1\.4588\] m",
    ):
        mech.at(mech.home_pose.as_vector())


BATCH_RELATIVE = 1e-10
"""|K_batch - K_pose|_F / |K_pose|_F (and the same of the leg forces) for offset Cardans: the batch's closed
form against Newton's method on Pinocchio's closures (closed to 1e-12 m); measured at most 5.5e-12
over 200 poses, near-singular ones included."""


def assert_batch_agrees(mech: parastiff.Mechanism, poses: np.ndarray, wrench: list[float], backend: str, force_relative: float) -> int:
    """analyze_many against mech.at(pose).analyze, pose by pose: the same unreachable poses, K and forces within the tolerances; the reached count."""
    batch = mech.analyze_many(poses, wrench, stiffness=True, forces=True, backend=backend)
    reached = 0
    for i, pose in enumerate(poses):
        try:
            single = mech.at(pose).analyze(wrench)
        except parastiff.UnreachablePoseError:
            assert batch.status[i] == 1, i  # UNREACHABLE: a slide or crank past its limits, no root of the closed form
            continue
        assert batch.status[i] == 0, i
        reached += 1
        assert relative(batch.stiffness_matrix[i], single.stiffness_matrix) < BATCH_RELATIVE
        assert relative(batch.forces[i], np.array([limb.force for limb in single.limbs])) < force_relative
    return reached


@pytest.mark.parametrize("backend", ["numpy", "numba"])
def test_offset_cardans_in_the_batch_agree_with_the_pose_by_pose_analysis(backend):
    if backend == "numba":
        pytest.importorskip("numba")
    mech = load_mechanism_from_string(offset_hexapod(0.01))
    rng = np.random.default_rng(1)
    poses = mech.home_pose.as_vector() + rng.uniform(-1, 1, (120, 6)) * [0.15, 0.15, 0.15, 0.6, 0.6, 0.6]
    reached = assert_batch_agrees(mech, poses, [10.0, -20.0, -100.0, 1.0, 2.0, 3.0], backend, BATCH_RELATIVE)
    assert 30 < reached < 110  # both kinds of pose were met


def test_the_batch_refuses_other_general_legs_and_the_loaded_batch_offset_cardans_by_name():
    mech = load_quietly(HADIYD)
    poses = np.tile(mech.home_pose.as_vector() + [0, 0, 0.3, 0, 0, 0], (3, 1))
    with pytest.raises(
        parastiff.InvalidInputError,
        match=r", offset Cardans \(2R-P-S\) and cranks \(R-S-S\); limb leg1 is 3R-P-3R: analyse it pose by pose",
    ):
        mech.analyze_many(poses, [0, 0, -100, 0, 0, 0])
    offset = load_mechanism_from_string(offset_hexapod(0.01))
    with pytest.raises(
        parastiff.InvalidInputError,
        match=r"the loaded batch needs two-force legs; limbs leg1, leg2, leg3 and 3 more are general legs \(offset Cardans or cranks",
    ):
        offset.analyze_many_loaded(np.tile(offset.home_pose.as_vector(), (2, 1)), stiffness=False)


def test_a_leg_with_one_revolute_at_its_base_is_a_five_freedom_leg(ups_text):
    """R-P-S (leg2's U reduced to one revolute): the leg adds a constraint force; the mechanism has five freedoms."""
    text = ups_text.replace('<joint name="leg2_u2" type="revolute">', '<joint name="leg2_u2" type="fixed">', 1)
    mech = load_mechanism_from_string(text.replace('platform_cone="75 deg"', 'platform_cone="180 deg"'))
    assert [limb.type for limb in mech.limbs] == ["UPS", "R-P-S", "UPS", "UPS", "UPS", "UPS"] and mech.mobility == 5
    home = mech.home_pose.as_vector()
    cfg = mech.at({"x": home[0] + 0.01, "y": home[1], "z": home[2], "pitch": 0.0, "yaw": 0.01})
    assert cfg.closure_residual() < 1e-10 and abs(cfg.pose.rpy[0]) > 1e-4  # roll solved: the R-P-S leg ties it to x
    with pytest.raises(parastiff.InconsistentPoseError):
        mech.at(home + [0.01, 0, 0, 0, 0, 0])


def test_info_says_which_legs_are_general(capsys):
    from parastiff.cli import main

    assert main(["info", str(HADIYD)]) == 0
    out = capsys.readouterr().out
    assert "general legs: 6 of 6 limbs (3R-P-3R) analysed exactly from their joint twists" in out
    assert "largest axis miss: leg1, 0.075 m" in out


def test_check_notes_a_general_leg_and_the_file_loads(tmp_path, capsys):
    from parastiff.cli import main

    path = tmp_path / "offset_hexapod.urdf"
    path.write_text(offset_hexapod(0.01))
    assert main(["check", str(path)]) == 0
    out = capsys.readouterr().out
    assert "miss each other by 0.01 m" in out and "a general leg, analysed exactly from its joint twists" in out
    assert "set axis_tolerance = 0.02 [m]" in out and "problem" not in out


def test_menagerie_stewart_platform_loads_without_axis_tolerance_as_general_legs(tmp_path):
    """mujoco_menagerie's Stewart platform: the spin hinge 0.5 mm off the top cardan's centre, a U-P-3R leg as modelled."""
    folder = THIRD / "menagerie_stewart_platform"
    (tmp_path / "stewart_platform.xml").write_text((folder / "stewart_platform.xml").read_text())
    sidecar = (folder / "stewart_platform.parastiff.toml").read_text()
    assert "axis_tolerance = 1e-3\n" in sidecar
    (tmp_path / "stewart_platform.parastiff.toml").write_text(sidecar.replace("axis_tolerance = 1e-3\n", ""))
    mech = load_quietly(tmp_path / "stewart_platform.xml")
    assert [limb.type for limb in mech.limbs] == ["U-P-3R"] * 6 and mech.mobility == 6
    assert math.isclose(mech.limbs[0].groups[-1].miss, 5e-4, rel_tol=0.01)
    idealised = load_quietly(folder / "stewart_platform.xml")  # the published sidecar's choice: UPS
    for pose in poses_around(mech):
        cfg = mech.at(pose)
        assert relative(cfg.stiffness_matrix, oracle_k(mech, cfg, 2.1e11, None, 0.04)) < K_RELATIVE
        assert relative(cfg.stiffness_matrix, idealised.at(pose).stiffness_matrix) < 1e-3  # 0.5 mm on 0.93 m legs: measured 4.1e-4


ROTARY = THIRD / "rotary_drone_sdf" / "models" / "rotary_stewart" / "model.sdf"


def oracle_crank_k(mech: parastiff.Mechanism, cfg: parastiff.Configuration, young: float, d: float, servo: float) -> np.ndarray:
    """K of R-S-S legs: each rod's line wrench through its two ball centres, scaled to a unit crank torque,
    with the compliance of the servo and of the rod carried through the crank: 1/k_theta + (L / E A) |w_F|^2."""
    model, q, data, reference, twists = closed_state(mech, cfg)
    k = np.zeros((6, 6))
    for limb in mech.limbs:
        names = [model.names[j] for j in limb.joint_ids]
        directions, origins = joint_lines(model, q, names)
        lower = least_squares_point(directions[1:4], origins[1:4])  # the ball after the crank
        if limb.spherical_closure:
            closure = mech.extension.closures[limb.closure_index]
            upper = data.oMf[model.getBodyId(closure.link1)].act(np.array(closure.point1))
        else:  # the carrier: its upper ball in the tree
            upper = least_squares_point(directions[4:7], origins[4:7])
        length = float(np.linalg.norm(upper - lower))
        e = (upper - lower) / length
        line = np.concatenate([e, np.cross(upper - reference, e)])
        crank = twists[:, model.joints[model.getJointId(names[0])].idx_v]
        w = line / abs(line @ crank)
        compliance = 1.0 / servo + length / (young * math.pi * d**2 / 4) * float(w[:3] @ w[:3])
        k += np.outer(w, w) / compliance
    return 0.5 * (k + k.T)


def test_rotary_stewart_rss_legs_give_the_oracle_k_at_five_poses():
    """A 6-RSS after ArchiRob's Gazebo model: cranks on servos of 50 N m/rad, steel rods 8 mm across (its sidecar)."""
    mech = load_quietly(ROTARY)
    assert [limb.type for limb in mech.limbs] == ["R-S-S"] * 6 and mech.mobility == 6
    home = mech.home_pose.as_vector()
    for step in (
        [0, 0, 0, 0, 0, 0],
        [0.005, 0, 0, 0, 0, 0],
        [0, -0.004, 0.003, 0.02, 0, 0],
        [0.003, 0.002, -0.002, 0, -0.02, 0.03],
        [-0.004, 0.003, 0, 0.01, 0.02, -0.04],
    ):
        cfg = mech.at(home + np.asarray(step))
        assert cfg.closure_residual() < 1e-10
        assert relative(cfg.stiffness_matrix, oracle_crank_k(mech, cfg, 2.1e11, 0.008, 50.0)) < K_RELATIVE


def test_the_loaded_batch_refuses_cranks_by_name():
    mech = load_quietly(ROTARY)
    with pytest.raises(
        parastiff.InvalidInputError, match=r"the loaded batch needs two-force legs; limbs leg1, leg2, leg3 and 3 more are general legs"
    ):
        mech.analyze_many_loaded(np.tile(mech.home_pose.as_vector(), (2, 1)), stiffness=False)


def test_the_crank_wrench_is_the_gradient_of_the_crank_angle():
    mech = load_quietly(ROTARY)
    cfg = mech.at(mech.home_pose.as_vector() + [0.003, 0.002, -0.002, 0.0, -0.02, 0.03])
    assert_actuation_wrenches_are_gradients(cfg, actuator_gradients(mech, cfg))


def test_a_crank_needs_its_servo_stiffness_and_a_named_actuator_must_be_in_the_leg(tmp_path):
    folder = ROTARY.parent
    for name in ("model.sdf", "model.config"):
        (tmp_path / name).write_text((folder / name).read_text())
    sidecar = (folder / "model.parastiff.toml").read_text()
    (tmp_path / "model.parastiff.toml").write_text(sidecar.replace('actuator_stiffness = "50 Nm/rad"\n', "", 1))
    with pytest.raises(
        parastiff.ModelTopologyError,
        match=r"limb leg1: its actuated joint 'crank_joint_1' is a revolute \(a crank\): give the actuator's stiffness",
    ):
        load_quietly(tmp_path / "model.sdf")
    (tmp_path / "model.parastiff.toml").write_text(
        sidecar.replace('actuator_stiffness = "50 Nm/rad"\n', 'actuator_stiffness = "50 Nm/rad"\nactuated = "crank_joint_7"\n', 1)
    )
    with pytest.raises(parastiff.LimbTypeError, match=r"limb leg1: actuated = 'crank_joint_7' is not one of its joints \(crank_joint_1, "):
        load_quietly(tmp_path / "model.sdf")
    (tmp_path / "model.parastiff.toml").write_text(
        sidecar.replace('actuator_stiffness = "50 Nm/rad"\n', 'actuator_stiffness = "50 N/m"\n', 1)
    )
    with pytest.raises(parastiff.ModelFormatError, match=r"actuator_stiffness"):
        load_quietly(tmp_path / "model.sdf")


def test_a_slide_off_the_line_of_its_joint_centres_makes_a_general_leg():
    """leg1's slide moved 0.5 mm across itself (as duccuongvu/stewart_control's MJCF, a derivative of menagerie's, has it)."""
    text = (MODELS / "hexapod_6ups.urdf").read_text().replace('platform_cone="75 deg"', 'platform_cone="180 deg"')
    slide = '<joint name="leg1_p" type="prismatic">\n    <parent link="leg1_tube"/>\n    <child link="leg1_rod"/>\n    <origin rpy="0 0 0" xyz="0 0 0"/>'
    assert slide in text
    mech = load_mechanism_from_string(text.replace(slide, slide.replace('xyz="0 0 0"', 'xyz="0.0005 0 0"'), 1))
    assert [limb.type for limb in mech.limbs] == ["U-P-S"] + ["UPS"] * 5
    ideal = parastiff.load("hexapod_6ups")
    for pose in poses_around(mech):
        cfg = mech.at(pose)
        assert relative(cfg.stiffness_matrix, oracle_k(mech, cfg, mech.limbs[0].rod.young, None, 0.0)) < K_RELATIVE
        assert relative(cfg.stiffness_matrix, ideal.at(pose).stiffness_matrix) < 1e-6  # 0.5 mm: measured 2.4e-7


def test_the_modes_of_offset_cardans_tend_to_the_ideal_ones_linearly():
    """Natural frequencies (K of the general legs, M_x from Pinocchio's tree): the gap is first order in the offset."""
    ideal = parastiff.load("hexapod_6ups")
    pose = ideal.home_pose.as_vector() + [0.01, -0.02, 0.03, 0.05, -0.03, 0.1]
    f0 = ideal.at(pose).modes().frequencies
    gaps = [
        float(np.max(np.abs(load_mechanism_from_string(offset_hexapod(e)).at(pose).modes().frequencies / f0 - 1))) for e in (1e-2, 1e-3)
    ]
    assert 4e-3 < gaps[0] < 9e-3  # measured 6.1e-3 at 1 cm
    assert abs(gaps[0] / gaps[1] - 10.0) < 0.2  # measured 10.06


def test_a_home_pose_outside_the_strokes_is_flagged_and_the_refusal_asks_for_a_pose(capsys):
    """HadiYd's slides start at 0.1 m: its zero configuration is out of every stroke."""
    from parastiff.cli import main

    mech = load_quietly(HADIYD)
    assert mech.home_outside_strokes == tuple(f"leg{i}" for i in range(1, 7))
    assert parastiff.load("paper_6sps").home_outside_strokes == ()
    assert main(["info", str(HADIYD)]) == 0
    assert "home pose: outside the strokes of leg1, leg2, leg3, leg4 and 2 more" in capsys.readouterr().out
    assert main(["analyze", str(HADIYD)]) == 2
    err = capsys.readouterr().err.strip().splitlines()[-1]
    assert err.endswith("that is the model's home pose (its zero configuration): give a pose inside the strokes with --pose")
    assert main(["analyze", str(HADIYD), "--pose", "0,0,2.3,0,0,0"]) == 0


@pytest.mark.parametrize("backend", ["numpy", "numba"])
def test_cranks_in_the_batch_agree_with_the_pose_by_pose_analysis(backend):
    """The 6-RSS in closed form (the crank angle, the rod's line, k through the crank) against Newton on its closures."""
    if backend == "numba":
        pytest.importorskip("numba")
    mech = load_quietly(ROTARY)
    rng = np.random.default_rng(2)
    poses = mech.home_pose.as_vector() + rng.uniform(-1, 1, (100, 6)) * [0.06, 0.06, 0.06, 0.5, 0.5, 0.5]
    # the forces carry K^-1: at a condition number of 1.7e5 (a crank near its dead point) 1.1e-9 was measured
    reached = assert_batch_agrees(mech, poses, [1.0, -2.0, -10.0, 0.1, 0.2, 0.3], backend, 1e-8)
    assert 30 < reached < 95


@pytest.mark.parametrize("name", ["offset_cardan_hexapod", str(ROTARY)])
def test_the_inspector_takes_offset_cardans_and_cranks(name):
    """Its slider ranges come from the batch (the general legs' closed forms); their lengths have no limit of their own."""
    from parastiff.inspector.service import Inspector

    mech = load_quietly(Path(name)) if name.endswith(".sdf") else parastiff.load(name)
    ranges = Inspector(mech, name).describe()["ranges"]
    home = mech.home_pose.as_vector()
    for k, coordinate in enumerate(("x", "y", "z", "roll", "pitch", "yaw")):
        low, high = ranges[coordinate]
        assert np.isfinite([low, high]).all() and low < home[k] < high, (coordinate, low, high)
