"""K, W and D about another point: the screw transport, its frame invariance, and the centre of stiffness."""

from __future__ import annotations

import numpy as np
import pytest

import parastiff
from parastiff.spatial import skew
from parastiff.stiffness import (
    centre_of_stiffness,
    indices,
    move_compliance,
    move_stiffness,
    move_twist,
    move_wrench,
    residual_coupling,
    twist_transport,
)

from .cases import POSES, WRENCHES

# The transport is a product with a unit-triangular 6 x 6 matrix: a round trip or
# a comparison of two orders of the same sums is exact to a few ulps of the largest
# entry; 1e-14 relative leaves a factor ~50 over double precision's 2.2e-16.
ROUND_TRIP_RTOL = 1e-14
# Solving K D = W about two points compares two solves of matrices with scaled
# condition number ~1e2 (and ~1e4 unscaled for these blocks): 1e-12 relative.
SOLVE_RTOL = 1e-12
# The centre is the solution of a 3 x 3 system with tr(K_tt) I - K_tt (condition
# ~10 here); points ~0.1 m away from the origin are found to ~1e-17 m, 1e-12 m is the spec's bound.
CENTRE_ATOL = 1e-12


def random_stiffness(rng: np.random.Generator, translational: float = 1e8, rotational: float = 1e6) -> np.ndarray:
    """A symmetric positive definite K with blocks of the sizes of a hexapod's [N/m, N; N, N m/rad]."""
    scale = np.sqrt(np.array([translational] * 3 + [rotational] * 3))
    a = rng.normal(size=(6, 6))
    return (a @ a.T + 6 * np.eye(6)) * np.outer(scale, scale)


def rel(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.abs(a - b).max() / np.abs(b).max())


@pytest.mark.parametrize("seed", range(5))
def test_frame_invariance(seed):
    """D about Q of a wrench about Q is the transported D about P of the transported wrench; work and VWI agree."""
    rng = np.random.default_rng(seed)
    k_p = random_stiffness(rng)
    r = rng.normal(scale=0.2, size=3)
    w_q = rng.normal(size=6) * np.array([100.0, 100.0, 100.0, 10.0, 10.0, 10.0])
    k_q = move_stiffness(k_p, r)
    w_p = move_wrench(w_q, -r)
    d_p = np.linalg.solve(k_p, w_p)
    d_q = np.linalg.solve(k_q, w_q)
    assert rel(d_q, move_twist(d_p, r)) < SOLVE_RTOL
    assert float(w_q @ d_q) == pytest.approx(float(w_p @ d_p), rel=SOLVE_RTOL)  # the same strain energy x 2
    assert float(indices.vwi(k_q, w_q)) == pytest.approx(float(indices.vwi(k_p, w_p)), rel=SOLVE_RTOL)
    # the compliance moves the other way: C_Q = K_Q^-1
    assert rel(move_compliance(np.linalg.inv(k_p), r), np.linalg.inv(k_q)) < SOLVE_RTOL
    # K_Q stays symmetric positive definite
    assert np.array_equal(k_q, k_q.T) and np.linalg.eigvalsh(k_q).min() > 0


@pytest.mark.parametrize("seed", range(5))
def test_round_trip_and_composition(seed):
    rng = np.random.default_rng(seed)
    k = random_stiffness(rng)
    r1, r2 = rng.normal(scale=0.2, size=(2, 3))
    w, d = rng.normal(size=(2, 6))
    assert rel(move_stiffness(move_stiffness(k, r1), -r1), k) < ROUND_TRIP_RTOL
    assert rel(move_wrench(move_wrench(w, r1), -r1), w) < ROUND_TRIP_RTOL
    assert rel(move_twist(move_twist(d, r1), -r1), d) < ROUND_TRIP_RTOL
    assert rel(move_stiffness(move_stiffness(k, r1), r2), move_stiffness(k, r1 + r2)) < ROUND_TRIP_RTOL
    t = twist_transport(r1)
    assert rel(t @ move_twist(d, r1), d) < ROUND_TRIP_RTOL  # D_A = T D_B
    assert rel(t.T @ w, move_wrench(w, r1)) < ROUND_TRIP_RTOL  # W_B = T^T W_A


def test_hand_computed_transport():
    """Isotropic springs k [N/m], c [N m/rad] about A, seen from B = A + (0, 0, h)."""
    k, c, h = 2.0e7, 3.0e4, 0.1
    k_a = np.diag([k, k, k, c, c, c])
    k_b = move_stiffness(k_a, [0.0, 0.0, h])
    expected = np.zeros((6, 6))
    expected[:3, :3] = k * np.eye(3)
    # K_tr = K_tt [r]x: a displacement of B along x with A fixed is a rotation about y ...
    expected[:3, 3:] = k * np.array([[0.0, -h, 0.0], [h, 0.0, 0.0], [0.0, 0.0, 0.0]])
    expected[3:, :3] = expected[:3, 3:].T
    # ... and a rotation about x or y at B moves A by h: K_rr = c I + k h^2 diag(1, 1, 0)
    expected[3:, 3:] = np.diag([c + k * h * h, c + k * h * h, c])
    assert np.abs(k_b - expected).max() <= 1e-15 * k
    # A force of 1 N along x through A has the moment (A - B) x F = (0, -h, 0) about B.
    assert move_wrench([1.0, 0, 0, 0, 0, 0], [0.0, 0.0, h]) == pytest.approx([1.0, 0, 0, 0, -h, 0], abs=1e-17)
    # A rotation of 1 rad about x through A moves B by (1, 0, 0) x (0, 0, h) = (0, -h, 0).
    assert move_twist([0, 0, 0, 1.0, 0, 0], [0.0, 0.0, h]) == pytest.approx([0, -h, 0, 1.0, 0, 0], abs=1e-17)


@pytest.mark.parametrize("seed", range(5))
def test_centre_of_a_transported_block_diagonal_stiffness(seed):
    """K built by moving a block-diagonal K from the point C: its centre is C, with no coupling left."""
    rng = np.random.default_rng(seed)
    blocks = random_stiffness(rng)
    blocks[:3, 3:] = blocks[3:, :3] = 0.0
    c_from_a = rng.normal(scale=0.1, size=3)  # C - A [m]
    k_a = move_stiffness(blocks, -c_from_a)  # about A = C - (C - A)
    centre = centre_of_stiffness(k_a)
    assert np.abs(centre.offset - c_from_a).max() < CENTRE_ATOL
    assert centre.residual_coupling < 1e-12  # rounding of an exactly decoupled K
    assert residual_coupling(blocks) == 0.0


@pytest.mark.parametrize("seed", range(5))
def test_centre_definition_and_coupling_bound(seed):
    """About the centre the coupling block is symmetric; from any start point the same physical centre; 0 <= rho < 1."""
    rng = np.random.default_rng(seed)
    k = random_stiffness(rng)
    centre = centre_of_stiffness(k)
    k_c = move_stiffness(k, centre.offset)
    coupling = k_c[:3, 3:]
    assert np.abs(coupling - coupling.T).max() <= 1e-12 * np.abs(coupling).max()
    shift = rng.normal(scale=0.3, size=3)
    again = centre_of_stiffness(move_stiffness(k, shift))
    assert np.abs(shift + again.offset - centre.offset).max() < CENTRE_ATOL
    assert 0.0 < centre.residual_coupling < 1.0
    # rho bounds the drop of the rotational stiffness when the translations are free:
    # the Schur complement K_rr - K_rt K_tt^-1 K_tr >= (1 - rho^2) K_rr, with equality in one direction.
    a, b, d = k_c[:3, :3], k_c[:3, 3:], k_c[3:, 3:]
    schur = d - b.T @ np.linalg.solve(a, b)
    w, v = np.linalg.eigh(d)
    d_inv_sqrt = (v / np.sqrt(w)) @ v.T
    smallest = np.linalg.eigvalsh(d_inv_sqrt @ schur @ d_inv_sqrt).min()
    assert smallest == pytest.approx(1.0 - centre.residual_coupling**2, rel=1e-10)


def test_skew_part_of_a_translation():
    """The identity behind the closed form: K [r]x + [r]x K = [(tr(K) I - K) r]x for a symmetric K."""
    rng = np.random.default_rng(3)
    a = random_stiffness(rng)[:3, :3]
    r = rng.normal(size=3)
    lhs = a @ skew(r) + skew(r) @ a
    assert np.abs(lhs - skew((np.trace(a) * np.eye(3) - a) @ r)).max() <= 1e-14 * np.abs(lhs).max()


@pytest.mark.parametrize("pose", POSES["paper_6sps"])
@pytest.mark.parametrize("wrench", WRENCHES)
def test_configuration_about_a_point_matches_the_direct_analysis(paper_mech, pose, wrench):
    """cfg.analyze(W, about=q) equals the closed-form analysis whose line wrenches are taken about Q itself."""
    cfg = paper_mech.at(pose)
    local = [0.03, -0.02, 0.08]
    res = cfg.analyze(wrench, about=local)
    assert res.about is not None and res.about.label == "platform-frame point"
    assert np.array_equal(res.about.local, local)
    q = cfg.reference_point + paper_mech.at(pose).pose.rotation @ np.array(local)
    assert np.abs(res.about.position - q).max() < 1e-15
    direct = paper_mech.two_force_limbs.analyze(
        cfg._two_force_platform_points, res.about.position, wrench, paper_mech.characteristic_length
    )
    assert rel(res.stiffness_matrix, direct.stiffness_matrix) < SOLVE_RTOL
    assert rel(res.deflection, direct.deflection) < SOLVE_RTOL
    assert np.array_equal(res.wrench, np.asarray(wrench, dtype=float))
    assert res.vwi == pytest.approx(direct.vwi, rel=SOLVE_RTOL)
    assert res.condition_number == pytest.approx(direct.condition_number, rel=1e-10)
    assert rel(res.forces, direct.forces) < SOLVE_RTOL
    assert res.strain_energy_total == pytest.approx(0.5 * float(res.wrench @ res.deflection), rel=1e-10)


def test_about_a_link_and_the_default(paper_mech):
    cfg = paper_mech.at(POSES["paper_6sps"][1])
    res = cfg.analyze([0, 0, -1, 0, 0, 0], about="leg2_tube")
    assert res.about.label == "link leg2_tube"
    assert np.array_equal(res.about.position, cfg.frame_placement("leg2_tube").translation)
    assert res.as_dict()["about"]["base_frame"] == res.about.position.tolist()
    default = cfg.analyze([0, 0, -1, 0, 0, 0])
    assert default.about is None and "about" not in default.as_dict()
    platform = cfg.reference()
    assert platform.label == "platform reference point" and np.array_equal(platform.position, cfg.reference_point)
    same = cfg.analyze([0, 0, -1, 0, 0, 0], about=platform)
    assert rel(same.stiffness_matrix, default.stiffness_matrix) < ROUND_TRIP_RTOL


def test_centre_of_the_paper_model_at_home_is_on_the_axis(paper_mech):
    """By the model's three-fold symmetry about z at the home pose, the centre lies on the z axis."""
    cfg = paper_mech.at(paper_mech.home_pose)
    assert np.array_equal(cfg.pose.as_vector()[:2], [0.0, 0.0])
    centre = cfg.analyze([0, 0, -1, 0, 0, 0], about=[0.01, -0.02, 0.03]).centre_of_stiffness
    assert centre.point is not None
    assert np.abs(centre.point.position[:2]).max() < 1e-12
    assert np.abs(centre.point.local[:2]).max() < 1e-12
    assert 0.0 < centre.point.position[2] - cfg.reference_point[2] < 0.05  # 12.5 mm above the platform's point
    # the same physical centre from the default result (about P)
    from_p = cfg.analyze([0, 0, -1, 0, 0, 0]).centre_of_stiffness
    assert np.abs(cfg.reference_point + from_p.offset - centre.point.position).max() < CENTRE_ATOL


@pytest.mark.parametrize(
    ("about", "message"),
    [
        ([1.0, 2.0], "must have 3 components, got 2"),
        ([np.nan, 0.0, 0.0], "must be finite"),
        ([[0.0, 0.0, 0.1]], "flat sequence of 3 numbers"),
        ("no_such_link", "no link 'no_such_link' in paper_6sps; links: base, "),
    ],
)
def test_bad_about(paper_mech, about, message):
    cfg = paper_mech.at(paper_mech.home_pose)
    with pytest.raises(parastiff.InvalidInputError, match="about") as info:
        cfg.analyze([0, 0, -1, 0, 0, 0], about=about)
    assert message in str(info.value) and "\n" not in str(info.value)
