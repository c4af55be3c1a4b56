"""The compliance FRF G(w) = (K - w^2 M + j w C)^-1: closed forms, direct inversion, modal superposition, passivity."""

from __future__ import annotations

import json
import math
import warnings
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import parastiff
from parastiff.cli.main import main
from parastiff.errors import InvalidInputError
from parastiff.importing.load import load_mechanism_from_string
from parastiff.modes.frf import frequency_response
from parastiff.payload import Payload

RELATIVE = 1e-10
"""Both sides solve the same 6 x 6 complex systems in double precision from matrices that agree
to rounding; away from the resonances K - w^2 M is conditioned to ~1e3, so 1e-10 leaves a margin."""

YOUNG, DIAMETER = 2.1e11, 0.06  # the paper's Table 1 (paper_6sps)
FREQUENCIES = np.geomspace(10.0, 5000.0, 60)
PAYLOAD = Payload(20.0, np.array([0.0, 0.0, 0.05]))


def own_line_matrices(cfg: parastiff.Configuration, damping: float) -> tuple[np.ndarray, np.ndarray]:
    """K = sum E A / L $ $^T and C = sum c $ $^T of SPS legs (the paper's eq. 11 and its viscous twin), test's own numpy."""
    p = np.asarray(cfg.reference_point)
    k, c = np.zeros((6, 6)), np.zeros((6, 6))
    for lk in cfg.limbs:
        a, b = np.asarray(lk.base_point), np.asarray(lk.platform_point)
        length = float(np.linalg.norm(b - a))
        s = (b - a) / length
        line = np.concatenate([s, np.cross(b - p, s)])
        k += YOUNG * math.pi * DIAMETER**2 / 4 / length * np.outer(line, line)
        c += damping * np.outer(line, line)
    return k, c


def own_rigid_mass(cfg: parastiff.Configuration, payload: Payload) -> np.ndarray:
    """The platform body's and the payload's spatial inertia about P in base axes, from the model's inertial (massless legs)."""
    mech = cfg.mechanism
    model = mech.model
    data = model.createData()
    pin.forwardKinematics(model, data, np.asarray(cfg.q))
    joint = model.frames[mech.platform_frame_id].parentJoint
    body = model.inertias[joint]
    placement = data.oMi[joint]
    frame = data.oMi[joint] * model.frames[mech.platform_frame_id].placement
    parts = [(body.mass, placement.act(body.lever), placement.rotation @ body.inertia @ placement.rotation.T)]
    parts.append((payload.mass, frame.act(payload.centre_of_mass), frame.rotation @ payload.inertia @ frame.rotation.T))
    p = np.asarray(cfg.reference_point)
    m = np.zeros((6, 6))
    for mass, centre, inertia in parts:
        r = np.array(
            [[0, -(centre - p)[2], (centre - p)[1]], [(centre - p)[2], 0, -(centre - p)[0]], [-(centre - p)[1], (centre - p)[0], 0]]
        )
        m[:3, :3] += mass * np.eye(3)
        m[:3, 3:] += -mass * r
        m[3:, :3] += mass * r
        m[3:, 3:] += inertia + mass * r.T @ r
    return m


def test_direct_inversion_with_the_tests_own_k_c_and_rigid_m():
    mech = parastiff.load("paper_6sps")
    cfg = mech.at(mech.home_pose.as_vector() + [0.02, -0.01, 0.01, 0.05, -0.03, 0.1])
    response = frequency_response(cfg, FREQUENCIES, 3000.0, PAYLOAD, leg_inertia=False)
    k, c = own_line_matrices(cfg, 3000.0)
    m = own_rigid_mass(cfg, PAYLOAD)
    assert np.linalg.norm(response.mass - m) < 1e-12 * np.linalg.norm(m)
    for f, g in zip(FREQUENCIES, response.compliance, strict=True):
        w = 2 * math.pi * f
        expected = np.linalg.inv(k - w**2 * m + 1j * w * c)
        assert np.linalg.norm(g - expected) < RELATIVE * np.linalg.norm(expected)


def test_proportional_damping_is_modal_superposition_and_its_ratios_are_exact():
    """At home every leg of paper_6sps has the same E A / L, so C = (c / k) K: modes decouple exactly."""
    mech = parastiff.load("paper_6sps")
    cfg = mech.home()
    c = 5000.0
    response = frequency_response(cfg, FREQUENCIES, c, PAYLOAD)
    modes = cfg.modes(payload=PAYLOAD)
    omega = 2 * math.pi * np.asarray(modes.frequencies)
    assert np.allclose(response.natural_frequencies, modes.frequencies, rtol=1e-12, atol=0)
    shapes = np.asarray(modes.modal.mode_shapes).T  # columns phi_r, mass-normalised
    length = float(np.linalg.norm(np.subtract(cfg.limbs[0].platform_point, cfg.limbs[0].base_point)))
    beta = c / (YOUNG * math.pi * DIAMETER**2 / 4 / length)
    assert np.allclose(response.damping_ratios, beta * omega / 2, rtol=1e-9, atol=0)
    for f, g in zip(FREQUENCIES, response.compliance, strict=True):
        w = 2 * math.pi * f
        superposed = sum(np.outer(shapes[:, r], shapes[:, r]) / (omega[r] ** 2 - w**2 + 1j * w * beta * omega[r] ** 2) for r in range(6))
        assert np.linalg.norm(g - superposed) < 1e-9 * np.linalg.norm(superposed)


def test_the_vertical_axis_at_home_is_a_one_degree_of_freedom_system():
    mech = parastiff.load("paper_6sps")
    cfg = mech.home()
    response = frequency_response(cfg, FREQUENCIES, 2000.0, PAYLOAD)
    k, m, c = response.stiffness[2, 2], response.mass[2, 2], response.damping[2, 2]
    for f, g in zip(FREQUENCIES, response.compliance, strict=True):
        w = 2 * math.pi * f
        assert g[2, 2] == pytest.approx(1.0 / (k - w**2 * m + 1j * w * c), rel=RELATIVE)
        assert np.abs(np.delete(g[2], 2)).max() < 1e-9 * abs(g[2, 2])  # z couples to nothing at home (the hexagon's symmetry)


def test_the_legs_do_no_negative_work_the_mobility_is_passive():
    mech = parastiff.load("hexapod_6ups")
    cfg = mech.at(mech.home_pose.as_vector() + [0.03, 0.02, -0.02, 0.1, 0.05, -0.2])
    response = frequency_response(cfg, np.geomspace(1.0, 1e4, 400), [1000, 2000, 3000, 4000, 5000, 6000], PAYLOAD)
    diagonal = np.diagonal(response.compliance, axis1=1, axis2=2)
    # Re(j w G_jj) = -w Im(G_jj) >= 0: the power a harmonic force puts in is never negative
    assert (-diagonal.imag >= -1e-15 * np.abs(diagonal)).all()
    assert (response.damping_ratios > 0).all()


def test_the_command_line_prints_the_stable_json_and_refuses_bad_frequencies(tmp_path, capsys):
    assert main(["frf", "paper_6sps", "--damping", "2000", "--freq", "10:1000:7", "--json", "--out", str(tmp_path / "g")]) == 0
    out = json.loads(capsys.readouterr().out)
    assert np.array(out["compliance_re"]).shape == (7, 6, 6) and np.array(out["compliance_im"]).shape == (7, 6, 6)
    assert out["frequencies"][0] == pytest.approx(10.0) and out["frequencies"][-1] == pytest.approx(1000.0)
    modes = parastiff.load("paper_6sps").home().modes()
    assert np.allclose(out["modes"]["frequencies"], modes.frequencies, rtol=1e-12)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["g.csv", "g.png"]
    for args, message in (
        (["--freq", "10:1"], "--freq must be F0:F1:N"),
        (["--freq", "100:10:5"], "--freq F1 must not be below F0"),
        (["--freq", "0:10:5"], "--freq needs 0 < F0 <= F1"),
        (["--damping", "1,2"], "leg damping must be 6 finite numbers >= 0"),
    ):
        assert main(["frf", "paper_6sps", *args]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and message in err[0]


MODELS = Path(__file__).parents[1] / "models"
INGRAM = Path(__file__).parent / "data" / "third_party" / "ingram_style_sdf"


def test_the_models_damping_is_read_from_either_file_form_and_used_unless_overridden(tmp_path):
    text = (MODELS / "paper_6sps.urdf").read_text(encoding="utf-8").replace("  </limb>", '    <damping axial="1.5 kNs/m"/>\n  </limb>')
    mech = load_mechanism_from_string(text)
    assert [limb.damping for limb in mech.limbs] == [1500.0] * 6
    cfg = mech.home()
    by_model = frequency_response(cfg, FREQUENCIES)
    given = frequency_response(cfg, FREQUENCIES, 1500.0)
    assert np.array_equal(by_model.compliance, given.compliance) and by_model.leg_damping.tolist() == [1500.0] * 6
    assert not np.array_equal(frequency_response(cfg, FREQUENCIES, 0.0).compliance, given.compliance)
    # the sidecar's key, and the normalised URDF keeps it
    for name in ("six_ram_stand.sdf", "six_ram_stand.parastiff.toml", "SOURCE.md"):
        (tmp_path / name).write_bytes((INGRAM / name).read_bytes())
    sidecar = tmp_path / "six_ram_stand.parastiff.toml"
    sidecar.write_text(
        sidecar.read_text(encoding="utf-8").replace("diameter = 0.05\n", 'diameter = 0.05\ndamping = "250 Ns/m"\n'), encoding="utf-8"
    )
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ingram = parastiff.load(tmp_path / "six_ram_stand.sdf")
    assert [limb.damping for limb in ingram.limbs] == [250.0] * 6
    assert main(["import", str(tmp_path / "six_ram_stand.sdf"), "-o", str(tmp_path / "normalised.urdf")]) == 0
    assert [limb.damping for limb in parastiff.load(tmp_path / "normalised.urdf").limbs] == [250.0] * 6


HADIYD = Path(__file__).parent / "data" / "third_party" / "hadiyd_stewart_sdf" / "stewart_sdf.sdf"


def test_a_prismatic_joints_damping_in_a_public_sdf_is_its_legs_axial_damping(tmp_path):
    # HadiYd/stewart_platform_learning: every piston's <axis><dynamics><damping>3</damping> (SDFormat: N s/m on a
    # prismatic axis), through the SDF's URDF (<dynamics damping>) and Pinocchio's model.damping
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        mech = parastiff.load(HADIYD)
    assert [limb.damping for limb in mech.limbs] == [3.0] * 6
    text = (MODELS / "paper_6sps.urdf").read_text(encoding="utf-8")
    damped = text.replace('type="prismatic">', 'type="prismatic">\n    <dynamics damping="40"/>')
    assert damped.count("<dynamics") == 6
    assert [limb.damping for limb in load_mechanism_from_string(damped).limbs] == [40.0] * 6
    first = damped.replace("  </limb>", '    <damping axial="7"/>\n  </limb>', 1)  # a limb's own damping comes first
    assert [limb.damping for limb in load_mechanism_from_string(first).limbs] == [7.0] + [40.0] * 5


@pytest.mark.parametrize(
    ("damping", "message"),
    [('<damping axial="-3"/>', "must be a finite damping >= 0"), ('<damping axial="3" lateral="1"/>', "its one attribute axial")],
)
def test_a_bad_damping_is_refused_naming_the_element(damping, message):
    text = (MODELS / "paper_6sps.urdf").read_text(encoding="utf-8").replace("  </limb>", f"    {damping}\n  </limb>", 1)
    with pytest.raises(parastiff.ModelFormatError, match=message):
        load_mechanism_from_string(text)


def test_the_state_space_gives_the_plant_and_g_and_the_static_plant_is_each_legs_compliance(tmp_path):
    from parastiff.modes.plant import actuator_plant, state_space

    mech = parastiff.load("paper_6sps")
    cfg = mech.at(mech.home_pose.as_vector() + [0.02, -0.01, 0.01, 0.05, -0.03, 0.1])
    response = frequency_response(cfg, FREQUENCIES, 2500.0, PAYLOAD)
    plant = actuator_plant(cfg, response)
    system = state_space(cfg, response)
    through = system.response(FREQUENCIES)
    assert np.abs(through[:, :6, :6] - plant).max() < 1e-9 * np.abs(plant).max()
    assert np.abs(through[:, 6:, 6:] - response.compliance).max() < 1e-9 * np.abs(response.compliance).max()
    # at rest K = W diag(k) W^T with W square, so W^T K^-1 W = diag(1/k): every actuator sees its own leg alone
    static = actuator_plant(cfg, frequency_response(cfg, [0.0], 2500.0, PAYLOAD))[0]
    compliances = [float(limb_set.compliances[i, 0, 0]) for limb_set in cfg.limb_sets for i in range(len(limb_set.indices))]
    assert np.allclose(static.real, np.diag(compliances), rtol=0, atol=1e-9 * max(compliances)) and np.abs(static.imag).max() == 0.0
    saved = np.load(system.save(tmp_path / "ss.npz"))
    assert saved["A"].shape == (12, 12) and saved["B"].shape == (12, 12) and saved["C"].shape == (12, 12)
    assert list(saved["inputs"][:2]) == ["actuator_1", "actuator_2"] and list(saved["outputs"][-1:]) == ["rz"]


def test_transmissibility_is_one_at_rest_and_the_vertical_axis_is_the_textbook_isolator():
    from parastiff.modes.plant import transmissibility

    mech = parastiff.load("paper_6sps")
    cfg = mech.home()
    low = frequency_response(cfg, [1e-3], 2000.0, PAYLOAD)
    assert np.abs(transmissibility(low)[0] - np.eye(6)).max() < 1e-9
    response = frequency_response(cfg, FREQUENCIES, 2000.0, PAYLOAD)
    t = transmissibility(response)
    k, m, c = response.stiffness[2, 2], response.mass[2, 2], response.damping[2, 2]
    for f, row in zip(FREQUENCIES, t, strict=True):
        w = 2 * math.pi * f
        assert row[2, 2] == pytest.approx((k + 1j * w * c) / (k - w**2 * m + 1j * w * c), rel=RELATIVE)


def test_modal_damping_ratios_add_exactly_to_each_modes_ratio():
    # C_m = M Phi diag(2 zeta omega) Phi^T M is diagonal in the mass-normalised modes: Phi^T C_m Phi = diag(2 zeta omega),
    # so each mode's ratio grows by exactly its zeta (to rounding, 1e-9 of the ratio)
    cfg = parastiff.load("hexapod_6ups").at([0.01, -0.02, 0.44, 0.02, -0.01, 0.03])
    zeta = np.array([0.01, 0.02, 0.03, 0.04, 0.05, 0.06])
    plain = frequency_response(cfg, FREQUENCIES, 200.0)
    added = frequency_response(cfg, FREQUENCIES, 200.0, modal_damping=zeta)
    np.testing.assert_allclose(added.damping_ratios - plain.damping_ratios, zeta, rtol=1e-9)
    alone = frequency_response(cfg, FREQUENCIES, 0.0, modal_damping=0.02)  # undamped legs: the classic modal FRF
    np.testing.assert_allclose(alone.damping_ratios, 0.02, rtol=1e-9)
    with pytest.raises(InvalidInputError, match="one or six finite numbers"):
        frequency_response(cfg, FREQUENCIES, 0.0, modal_damping=[0.1, 0.2])
    assert main(["frf", "hexapod_6ups", "--modal-damping", "0.02", "--freq", "10:1000:5", "--json"]) == 0


def test_a_flexure_strut_is_damped_and_driven_along_its_line():
    # the precision hexapod's legs transmit several wrenches (flexure joints): C = sum c_i l_i l_i^T and W's columns
    # are the struts' own unit lines A_i -> B_i about P, built here from the configuration's joint centres
    from parastiff.modes.frf import damping_matrix
    from parastiff.modes.plant import actuator_wrenches

    cfg = parastiff.load("precision_hexapod").at([0.002, -0.001, 0.2, 0.01, 0.0, -0.02])
    p = np.asarray(cfg.reference_point)
    lines = []
    for limb in cfg.limbs:
        s = (limb.platform_point - limb.base_point) / np.linalg.norm(limb.platform_point - limb.base_point)
        lines.append(np.r_[s, np.cross(limb.platform_point - p, s)])
    lines = np.array(lines)
    c = np.linspace(100.0, 350.0, 6)
    np.testing.assert_allclose(damping_matrix(cfg, c), (lines.T * c) @ lines, rtol=0, atol=1e-12 * c.max())
    np.testing.assert_allclose(actuator_wrenches(cfg), lines.T, rtol=0, atol=1e-15)
    response = frequency_response(cfg, np.geomspace(20.0, 2000.0, 200), c)
    assert (-np.diagonal(response.compliance, axis1=1, axis2=2).imag >= 0.0).all()  # passive


def test_the_damping_of_the_legs_revolute_joints_enters_through_their_rates():
    # hexapod_6ups with every U joint's two revolutes damped (URDF <dynamics damping="0.8"> [N m s/rad]): C_q = V^T D V
    # against the test's own joint rates, central differences of the closed loop's joint angles along each unit twist
    # (the pose moved by exp(+-eps [w]) and +-eps v): the UPS legs have no idle freedom, so the map is exact; 1e-6
    # relative (the differences' eps^2 error)
    from scipy.spatial.transform import Rotation

    from parastiff.kinematics.joints import joint_kind
    from parastiff.modes.frf import joint_damping_matrix
    from parastiff.modes.mass_matrix import mass_matrix

    text = (MODELS / "hexapod_6ups.urdf").read_text(encoding="utf-8")
    damped = text.replace('type="revolute">', 'type="revolute">\n    <dynamics damping="0.8"/>')
    mech = load_mechanism_from_string(damped)
    pose = np.asarray(mech.home_pose.as_vector()) + np.array([0.01, -0.02, 0.01, 0.03, -0.02, 0.04])
    cfg = mech.at(pose)
    model = mech.model
    revolute = [model.joints[j].idx_q for limb in mech.limbs for j in limb.joint_ids if joint_kind(model, j) == "R"]
    assert len(revolute) == 12 and np.allclose(
        model.damping[[model.joints[j].idx_v for limb in mech.limbs for j in limb.joint_ids if joint_kind(model, j) == "R"]], 0.8
    )
    eps = 1e-6
    rates = np.zeros((len(revolute), 6))
    r0 = Rotation.from_euler("xyz", pose[3:])  # URDF rpy: R = Rz(yaw) Ry(pitch) Rx(roll)
    for j in range(6):
        q = []
        for sign in (1.0, -1.0):
            twist = np.zeros(6)
            twist[j] = sign * eps
            moved = np.concatenate([pose[:3] + twist[:3], (Rotation.from_rotvec(twist[3:]) * r0).as_euler("xyz")])
            q.append(np.array(mech.at(moved).q)[revolute])
        rates[:, j] = (q[0] - q[1]) / (2 * eps)
    own = 0.8 * rates.T @ rates
    ours = joint_damping_matrix(cfg, mass_matrix(cfg).joint_rates)
    np.testing.assert_allclose(ours, own, rtol=0, atol=1e-6 * np.abs(own).max())
    response = frequency_response(cfg, FREQUENCIES, 0.0)
    np.testing.assert_allclose(response.damping, ours, rtol=0, atol=1e-12 * np.abs(own).max())  # the FRF's whole C
    with pytest.raises(InvalidInputError, match="frf_peak takes the legs' axial damping only"):
        from parastiff.modes.frf_batch import compliance_peaks

        compliance_peaks(mech, pose[None], np.array([10.0]), 100.0)
