"""Natural frequencies and mode shapes: a closed form, legs' inertia by hand, and the mass matrix's properties."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np
import pytest

import parastiff
from parastiff.errors import InvalidInputError, SingularConfigurationError
from parastiff.payload import Payload
from parastiff.spatial import skew

from . import modal_cases
from .modal_cases import weightless

POSES = {
    "paper_6sps": [0.02, -0.015, 0.45, 0.04, -0.03, 0.08],
    "hexapod_6ups": [-0.01, 0.02, 0.41, -0.05, 0.02, -0.1],
}


@pytest.fixture(scope="module")
def cubic(tmp_path_factory: pytest.TempPathFactory) -> parastiff.Mechanism:
    return parastiff.load(modal_cases.cubic_xacro(tmp_path_factory.mktemp("cubic")))


def test_the_cubic_hexapod_has_its_six_frequencies_by_hand(cubic: parastiff.Mechanism) -> None:
    # Legs on the edges of a cube of side a, diagonal along z. About the cube centre an edge
    # along e_y at (a/2, 0, -a/2) has the line wrench (e_y; (a/2, 0, a/2)); the two edges of
    # each direction cancel each other's coupling, sum s s^T = 2 I, and sum m m^T =
    # a^2/2 (I + 1 1^T) in cube axes: 2 a^2 about the diagonal, a^2/2 across it. With a
    # rigid platform of mass m and inertia diag(I_h, I_h, I_v) about the cube centre
    # (massless legs): omega^2 = 2k/m (three times), k a^2 / (2 I_h) (twice), 2 k a^2 / I_v.
    # Two 6 x 6 eigenproblems in double precision: 1e-10 relative.
    mech = weightless(cubic)
    m, i_h, i_v = 5.0, 0.05, 0.08
    payload = Payload(m, modal_cases.cube_centre_in_platform(), np.diag([i_h, i_h, i_v]))
    k, a = modal_cases.leg_stiffness(), modal_cases.SIDE
    expected = np.sqrt(sorted([2 * k / m] * 3 + [k * a * a / (2 * i_h)] * 2 + [2 * k * a * a / i_v])) / (2 * np.pi)
    modes = mech.home().modes(payload=payload)
    np.testing.assert_allclose(modes.frequencies, expected, rtol=1e-10)
    shapes = np.array(modes.modal.mode_shapes)
    np.testing.assert_allclose(shapes @ np.array(modes.mass.matrix) @ shapes.T, np.eye(6), atol=1e-10)
    # Effective masses sum to the diagonal of M_x over the modes (Parseval on mass-normalised shapes).
    np.testing.assert_allclose(np.array(modes.modal.effective_masses).sum(axis=0), np.diag(modes.mass.matrix), rtol=1e-10)
    # Six equal legs share every translation mode's energy; each row sums to 1.
    np.testing.assert_allclose(np.array(modes.modal.leg_energy).sum(axis=1), 1.0, rtol=1e-12)


def leg_inertials(urdf_text: str, leg: str) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
    """(mass [kg], centre-of-mass z along the leg [m], transverse moment [kg m^2]) of the tube and the rod, read from the URDF."""
    root = ET.fromstring(urdf_text)
    out = []
    for part in ("tube", "rod"):
        link = root.find(f"link[@name='{leg}_{part}']")
        assert link is not None
        inertial = link.find("inertial")
        assert inertial is not None
        mass = float(inertial.find("mass").get("value"))  # type: ignore[union-attr]
        z = float(inertial.find("origin").get("xyz").split()[2])  # type: ignore[union-attr]
        ixx = float(inertial.find("inertia").get("ixx"))  # type: ignore[union-attr]
        out.append((mass, z, ixx))
    return out[0], out[1]


def mass_matrix_by_hand(mech: parastiff.Mechanism, pose: list[float]) -> np.ndarray:
    """M_x of the platform plate and the SPS legs' tubes and rods from rigid-body kinematics written here.

    An SPS leg's spin is idle; its bodies are cylinders about the leg axis, so the spin
    carries no energy coupled to the platform and the leg turns at omega = s x v_B / L
    (v_B = v + w x b the platform joint's velocity). The tube turns about A (T = (I_t +
    m z^2) |omega|^2 / 2); the rod slides with B and turns with the leg, its centre of
    mass at d = L0 - z from B (v_c = v_B + d s x omega).
    """
    cfg = mech.at(pose)
    p = np.array(cfg.reference_point)
    rotation = cfg.pose.rotation
    root = ET.fromstring(mech.urdf_text)
    plate = root.find("link[@name='platform']/inertial")
    assert plate is not None
    m_p = float(plate.find("mass").get("value"))  # type: ignore[union-attr]
    c_p = rotation @ np.array([float(v) for v in plate.find("origin").get("xyz").split()])  # type: ignore[union-attr]
    inertia = plate.find("inertia")
    assert inertia is not None
    i_p = np.diag([float(inertia.get(k)) for k in ("ixx", "iyy", "izz")])  # type: ignore[arg-type]
    jv = np.hstack([np.eye(3), -skew(c_p)])
    jw = np.hstack([np.zeros((3, 3)), np.eye(3)])
    total = m_p * jv.T @ jv + jw.T @ (rotation @ i_p @ rotation.T) @ jw
    for limb, kin in zip(mech.limbs, cfg.limbs, strict=True):
        (m_t, z_t, i_t), (m_r, z_r, i_r) = leg_inertials(mech.urdf_text or "", limb.name)
        leg = kin.platform_point - kin.base_point
        length = np.linalg.norm(leg)
        s = leg / length
        g = np.hstack([np.eye(3), -skew(kin.platform_point - p)])
        j_omega = skew(s) @ g / length
        j_rod = g + (limb.home_length - z_r) * skew(s) @ j_omega
        total += (i_t + m_t * z_t * z_t + i_r) * j_omega.T @ j_omega + m_r * j_rod.T @ j_rod
    return total


def test_the_legs_inertia_by_hand_and_by_pinocchio_agree_and_lower_the_frequencies() -> None:
    mech = parastiff.load("paper_6sps")
    pose = POSES["paper_6sps"]
    expected = mass_matrix_by_hand(mech, pose)
    cfg = mech.at(pose)
    got = np.array(cfg.mass_matrix().matrix)
    # Both are sums of a few rigid-body terms of size ~10 kg: 1e-10 of the largest entry.
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-10 * np.abs(expected).max())
    with_legs = cfg.modes().frequencies
    without = weightless(parastiff.load("paper_6sps"), keep_platform=True).at(pose).modes().frequencies
    assert (np.array(with_legs) < np.array(without)).all()


@pytest.mark.parametrize("name", ["paper_6sps", "hexapod_6ups", "hexapod_6ups_hanging", "spherical_3ups_3us", "mixed_5ups_1us"])
def test_the_mass_matrix_is_symmetric_positive_definite_and_gives_the_kinetic_energy(name: str) -> None:
    # M_x is the Schur complement of a Gram matrix: symmetric to rounding, positive definite
    # with a platform of mass; the total mass shows in its translation block's trace only
    # when the legs slide or turn with it, so the check is the platform alone as a bound from below.
    mech = parastiff.load(name)
    modes = mech.home().modes()
    m = np.array(modes.mass.matrix)
    np.testing.assert_allclose(m, m.T, atol=1e-12 * np.abs(m).max())
    assert np.linalg.eigvalsh(m)[0] > 0.0
    assert np.linalg.eigvalsh(m[:3, :3])[0] >= modes.mass.platform_mass * (1 - 1e-12)
    assert (np.diff(modes.frequencies) >= 0).all()


def test_the_spin_of_an_sps_leg_is_condensed_and_a_us_leg_stretches_virtually() -> None:
    sps = parastiff.load("paper_6sps").home().mass_matrix()
    assert (sps.closure_freedoms, sps.idle_freedoms) == (12, 6)
    spherical = parastiff.load("spherical_3ups_3us").home().mass_matrix()
    us = [limb for limb in spherical.limbs if limb.virtual_stretch]
    assert len(us) == 3 and all(limb.sliding == 0.0 and limb.turning > 0.0 for limb in us)
    assert spherical.closure_freedoms == 6


def test_a_payload_lowers_the_frequencies_and_gravity_uses_the_loaded_tangent_stiffness() -> None:
    cfg = parastiff.load("hexapod_6ups").home()
    payload = Payload(40.0, np.array([0.0, 0.0, 0.1]), np.diag([0.4, 0.4, 0.6]))
    bare, carried = cfg.modes().frequencies, cfg.modes(payload=payload).frequencies
    assert (np.array(carried) < np.array(bare)).all()
    loaded = cfg.modes(payload=payload, gravity=True)
    k_t = cfg.analyze_loaded(np.zeros(6), gravity=True, payload=payload).tangent_stiffness_symmetric
    np.testing.assert_allclose(loaded.modal.stiffness_matrix, k_t, rtol=0, atol=0)
    assert loaded.loaded and not np.allclose(loaded.frequencies, carried, rtol=1e-12, atol=0)


def test_a_massless_platform_is_refused_naming_its_links() -> None:
    mech = weightless(parastiff.load("hexapod_6ups"))
    with pytest.raises(SingularConfigurationError, match=r"links platform carry no mass"):
        mech.home().modes()
    # Massless legs are fine once a payload gives the platform its mass.
    assert np.isfinite(mech.home().modes(payload=Payload(3.0, inertia=np.diag([0.1, 0.1, 0.1]))).frequencies).all()


def test_the_dominant_motion_is_named() -> None:
    from parastiff.modes.modal import dominant_motion

    assert dominant_motion(np.array([1.0, 0, 0, 0, 0.5 / 0.2, 0]), 0.2) == "x translation + pitch"
    assert dominant_motion(np.array([0, 0, 0, 0, 0, 1.0]), 0.2) == "yaw"


BATCH_MODELS = ["paper_6sps", "hexapod_6ups", "spherical_3ups_3us", "mixed_5ups_1us", "machining_hexapod", "stewart_6_3", "stewart_3_3"]


@pytest.mark.parametrize("backend", ["numpy", "numba"])
@pytest.mark.parametrize("name", BATCH_MODELS)
def test_the_batched_frequencies_are_the_single_pose_ones(name: str, backend: str) -> None:
    # The same M_x from the same inertials by two codes (Pinocchio's CRBA on the closure null
    # space; products of exponentials per leg, in numpy or compiled), and the same K: measured
    # 1e-14, asserted 1e-10.
    if backend == "numba":
        pytest.importorskip("numba")
    mech = parastiff.load(name)
    rng = np.random.default_rng(7)
    poses = mech.home_pose.as_vector() + rng.uniform(-1.0, 1.0, (6, 6)) * np.array([0.02, 0.02, 0.02, 0.05, 0.05, 0.05])
    payload = Payload(7.0, np.array([0.01, 0.02, 0.05]), np.array([[0.2, 0.01, 0.0], [0.01, 0.3, 0.02], [0.0, 0.02, 0.25]]))
    batch = mech.frequencies_many(poses, payload=payload, backend=backend)
    assert batch.ok.sum() >= 4
    np.testing.assert_array_equal(batch.ok, batch.status == 0)
    for i in np.flatnonzero(batch.ok):
        cfg = mech.at(batch.poses[i])
        m_x = np.array(cfg.mass_matrix(payload).matrix)
        np.testing.assert_allclose(batch.mass_matrices[i], m_x, rtol=0, atol=1e-10 * np.abs(m_x).max())
        np.testing.assert_allclose(batch.frequencies[i], cfg.modes(payload=payload).frequencies, rtol=1e-10)
    assert np.isnan(batch.first[batch.status != 0]).all()


def _wide_workspace(name: str, seed: int) -> tuple[parastiff.Mechanism, np.ndarray, Payload]:
    """The model, 700 poses about home (the compiled kernel's parallel blocks) and a payload."""
    mech = parastiff.load(name)
    rng = np.random.default_rng(seed)
    poses = mech.home_pose.as_vector() + rng.uniform(-1.0, 1.0, (700, 6)) * np.array([0.03, 0.03, 0.03, 0.08, 0.08, 0.08])
    return mech, poses, Payload(4.0, np.array([0.0, 0.01, 0.04]))


@pytest.mark.parametrize("name", BATCH_MODELS)
def test_the_compiled_frequencies_are_the_numpy_ones_over_a_workspace(name: str) -> None:
    # 700 poses: the compiled kernel's parallel blocks; the same model by two codes (numpy's SVD
    # and eigh against scalar closed forms, Householder and QL): measured 1e-13, asserted 1e-10
    pytest.importorskip("numba")
    mech, poses, payload = _wide_workspace(name, 8)
    compiled = mech.frequencies_many(poses, payload=payload, backend="numba")
    reference = mech.frequencies_many(poses, payload=payload, backend="numpy")
    np.testing.assert_array_equal(compiled.status, reference.status)
    np.testing.assert_allclose(compiled.frequencies, reference.frequencies, rtol=1e-10)
    scale = np.nanmax(np.abs(reference.mass_matrices))
    np.testing.assert_allclose(compiled.mass_matrices, reference.mass_matrices, rtol=0, atol=1e-12 * scale)
    # the built-in legs take their closed form (modes/axisymmetric_legs.py); their chains, the
    # path of every other leg, against the same reference
    from parastiff.batch.kernels.compiled_modes import frequencies
    from parastiff.modes.batch import compiled_inputs

    ok = reference.ok
    inputs = compiled_inputs(mech, reference.poses[ok], reference.stiffness_matrices[ok], payload, closed_forms=False)
    omega_squared, masses, singular = frequencies(inputs, int(ok.sum()))
    assert not singular.any()
    np.testing.assert_allclose(masses, reference.mass_matrices[ok], rtol=0, atol=1e-12 * scale)
    np.testing.assert_allclose(np.sqrt(omega_squared) / (2.0 * np.pi), reference.frequencies[ok], rtol=1e-10)


@pytest.mark.parametrize("name", BATCH_MODELS)
def test_f1_alone_is_the_first_of_the_six(name: str) -> None:
    # the smallest omega^2 alone by Laguerre's iteration against all six by QL, on the same M_x
    # and K: 1e-15 measured, asserted 1e-12; the statuses equal (700 poses: the parallel blocks)
    pytest.importorskip("numba")
    from parastiff.modes.batch import first_frequencies_of_batch

    mech, poses, payload = _wide_workspace(name, 9)
    batch = mech.analyze_many(poses, np.zeros(6), stiffness=True)
    first, status = first_frequencies_of_batch(mech, batch, payload)
    every = mech.frequencies_many(poses, payload=payload)
    np.testing.assert_array_equal(status, every.status)
    np.testing.assert_allclose(first, every.first, rtol=1e-12)


@pytest.mark.parametrize("name", ["paper_6sps", "hexapod_6ups"])
def test_f1_alone_over_a_grid_starts_from_the_last_pose_and_its_serial_rows_are_the_parallel_ones(name: str) -> None:
    # A grid (x, y, yaw) about home: neighbouring poses, so Laguerre's iteration starts from the
    # last pose's smallest omega^2 (compiled_indices.tridiagonal_lowest); against all six by QL on
    # the same M_x and K, 1e-15 measured, asserted 1e-12. The warm start restarts at every
    # parallel block, so the serial path (300 poses) gives the parallel run's rows bit for bit.
    pytest.importorskip("numba")
    from parastiff.batch.kernels.compiled_modes import frequencies
    from parastiff.modes.batch import compiled_inputs

    mech = parastiff.load(name)
    x, y, yaw = np.meshgrid(np.linspace(-0.02, 0.02, 10), np.linspace(-0.02, 0.02, 10), np.linspace(-0.05, 0.05, 7), indexing="ij")
    poses = np.tile(mech.home_pose.as_vector(), (x.size, 1))
    poses[:, 0] += x.ravel()
    poses[:, 1] += y.ravel()
    poses[:, 5] += yaw.ravel()
    batch = mech.analyze_many(poses, np.zeros(6), stiffness=True)
    assert (np.asarray(batch.status) == 0).all()
    inputs = compiled_inputs(mech, poses, batch.stiffness_matrix)
    lowest, _, singular = frequencies(inputs, len(poses), lowest_only=True)
    every, _, _ = frequencies(inputs, len(poses))
    assert not singular.any()
    np.testing.assert_allclose(lowest[:, 0], every[:, 0], rtol=1e-12)
    head, _, _ = frequencies((inputs[0][:300], inputs[1][:300], *inputs[2:]), 300, lowest_only=True)
    np.testing.assert_array_equal(head[:, 0], lowest[:300, 0])


def test_a_pose_whose_reduced_matrix_has_a_zero_row_takes_the_scalar_reduction() -> None:
    # Massless legs (closed forms of zero mass) and a platform whose inertia is diagonal, at poses
    # without rotation: M_x = diag(m, m, m, I_1, I_2, I_3) exactly, so a diagonal K makes A =
    # L^-1 K L^-T exactly diagonal: every row to reduce is zero, the lanes' reduction flags the
    # pose, and the scalar one (which skips such rows) gives omega^2 = k_j / M_jj. Poses with a
    # coupled K share the groups of eight; all against scipy's generalized eigh (1e-12).
    pytest.importorskip("numba")
    from scipy.linalg import eigh

    from parastiff.batch.kernels.compiled_modes import frequencies
    from parastiff.modes.batch import compiled_inputs

    mech = parastiff.load("paper_6sps")
    poses = np.tile(mech.home_pose.as_vector(), (12, 1))
    poses[:, 0] += np.linspace(-0.01, 0.01, 12)
    poses[:, 3:] = 0.0
    rng = np.random.default_rng(3)
    diagonal = np.diag([1e8, 2e8, 3e8, 1e5, 2e5, 3e5])
    stiffness = np.array([diagonal if p % 4 == 3 else diagonal + 1e6 * (lambda c: c + c.T)(rng.normal(size=(6, 6))) for p in range(12)])
    inputs = list(compiled_inputs(mech, poses, stiffness))
    inputs[12] = np.tile([1.0, 0, 0, 0, 0, 0, 0, 0, 0], (inputs[12].shape[0], 1))  # massless legs by their closed form
    mass = np.diag([2.0, 2.0, 2.0, 0.3, 0.4, 0.5])
    inputs[13], inputs[14], inputs[15] = 2.0, np.zeros(3), np.array(mass[3:, 3:])
    every, masses, singular = frequencies(tuple(inputs), 12)
    lowest, _, _ = frequencies(tuple(inputs), 12, lowest_only=True)
    assert not singular.any()
    np.testing.assert_array_equal(masses, np.broadcast_to(mass, (12, 6, 6)))
    for p in range(12):
        reference = eigh(stiffness[p], mass, eigvals_only=True)
        np.testing.assert_allclose(every[p], reference, rtol=1e-12)
        np.testing.assert_allclose(lowest[p, 0], reference[0], rtol=1e-12)
    np.testing.assert_allclose(every[3], np.sort(np.diag(diagonal) / np.diag(mass)), rtol=1e-15)  # the diagonal's ratios


def test_a_massless_platform_is_singular_in_both_batches() -> None:
    pytest.importorskip("numba")
    mech = weightless(parastiff.load("hexapod_6ups"))
    poses = np.tile(mech.home_pose.as_vector(), (3, 1))
    for backend in ("numpy", "numba"):
        batch = mech.frequencies_many(poses, backend=backend)
        assert (batch.status == 2).all() and np.isnan(batch.frequencies).all()


def test_the_batch_marks_unreachable_poses_and_refuses_a_hanging_platform() -> None:
    mech = parastiff.load("hexapod_6ups")
    batch = mech.frequencies_many([[0.0, 0.0, 0.43, 0, 0, 0], [0.0, 0.0, 2.0, 0, 0, 0]])
    assert batch.status.tolist() == [0, 1] and np.isfinite(batch.first[0]) and np.isnan(batch.first[1])
    with pytest.raises(InvalidInputError, match="hangs from a limb"):
        parastiff.load("hexapod_6ups_hanging").frequencies_many([[0.0, 0.0, 0.43, 0, 0, 0]])


@pytest.mark.parametrize("name", ["hexapod_6ups", "stewart_3_3"])
def test_repeated_frequencies_get_the_same_shapes_whatever_basis_lapack_returns(name: str) -> None:
    # At the symmetric home pose modes 1-2 and 5-6 come in pairs (omega^2 equal to ~1e-15); LAPACK's
    # basis of such a plane follows the last digits of its arithmetic, which differ between CPUs.
    # The shapes reported are the coordinate axes' projections: any rotation of a pair's basis gives
    # them back to rounding (1e-12 of the largest entry: a 6 x 6 Gram-Schmidt), the names exactly.
    from parastiff.modes.modal import canonical_repeated_modes, generalized_modes

    modal = parastiff.load(name).home().modes().modal
    values, shapes = generalized_modes(modal.stiffness_matrix, modal.mass_matrix)
    assert abs(values[1] - values[0]) <= 1e-12 * values[1] and abs(values[5] - values[4]) <= 1e-12 * values[5]
    for angle in (0.3, 2.0, -1.1):
        c, s = np.cos(angle), np.sin(angle)
        turn = np.eye(6)
        turn[0:2, 0:2] = turn[4:6, 4:6] = [[c, -s], [s, c]]
        turned = canonical_repeated_modes(values, shapes @ turn, modal.mass_matrix)
        assert np.abs(turned - shapes).max() <= 1e-12 * np.abs(shapes).max()
    assert modal.dominant_motions[:2] == ("x translation", "y translation")
    assert np.abs(shapes.T @ modal.mass_matrix @ shapes - np.eye(6)).max() < 1e-12  # still M-orthonormal
    assert np.abs(shapes.T @ modal.stiffness_matrix @ shapes - np.diag(values)).max() < 1e-12 * values.max()  # still modes
    batch = canonical_repeated_modes(np.stack([values, values]), np.stack([shapes @ turn, shapes]), modal.mass_matrix)
    assert np.abs(batch - shapes).max() <= 1e-12 * np.abs(shapes).max()  # the same for a stack of configurations
