"""Stiffness indices checked against the analysis they summarise and against their definitions."""

from __future__ import annotations

import numpy as np
import pytest

from parastiff.errors import InvalidInputError
from parastiff.stiffness import indices
from parastiff.stiffness.assembly import scaled_condition_number

RTOL = 1e-10
"""Indices are closed-form functions of a well-conditioned K (cond ~ 20): rounding only."""
POSE = [0.02, -0.01, 0.44, 0.05, -0.08, 0.1]


@pytest.fixture(scope="module")
def result(paper_mech):
    return paper_mech.at(POSE).analyze([0, 0, -1, 0, 0, 0])


def test_vwi_matches_analysis_and_paper_wrenches(paper_mech, result):
    k = result.stiffness_matrix
    assert indices.vwi(k, [0, 0, -1, 0, 0, 0]) == pytest.approx(result.vwi, rel=RTOL)
    ref = paper_mech.at(POSE).analyze(indices.NORMALISED_WRENCH)
    assert indices.vwi(k) == pytest.approx(ref.vwi, rel=RTOL)
    np.testing.assert_allclose(indices.NORMALISED_WRENCH, 0.4082, atol=5e-5)


def test_directional_stiffness_is_load_over_deflection(paper_mech, result):
    k = result.stiffness_matrix
    u = np.array([0.3, -0.5, 0.8])
    u /= np.linalg.norm(u)
    under_force = paper_mech.at(POSE).analyze(np.concatenate([u, np.zeros(3)]))
    assert indices.translational_stiffness(k, u) == pytest.approx(1.0 / (u @ under_force.deflection[:3]), rel=RTOL)
    under_moment = paper_mech.at(POSE).analyze(np.concatenate([np.zeros(3), u]))
    assert indices.rotational_stiffness(k, u) == pytest.approx(1.0 / (u @ under_moment.deflection[3:]), rel=RTOL)


def test_range_and_ellipsoids_bound_every_direction(result):
    k = result.stiffness_matrix
    rng = np.random.default_rng(1)
    dirs = rng.normal(size=(200, 3))
    rg = indices.stiffness_range(k)
    kt = np.array([indices.translational_stiffness(k, d) for d in dirs])
    kr = np.array([indices.rotational_stiffness(k, d) for d in dirs])
    assert np.all(kt >= rg.translation_min * (1 - RTOL)) and np.all(kt <= rg.translation_max * (1 + RTOL))
    assert np.all(kr >= rg.rotation_min * (1 - RTOL)) and np.all(kr <= rg.rotation_max * (1 + RTOL))
    trans, rot = indices.compliance_ellipsoids(k)
    c = np.linalg.inv(k)
    for ell, block in ((trans, c[:3, :3]), (rot, c[3:, 3:])):
        for j in range(3):  # a unit load along an axis deflects along it by the semi-axis
            np.testing.assert_allclose(block @ ell.axes[:, j], ell.semi_axes[j] * ell.axes[:, j], rtol=0, atol=RTOL * ell.semi_axes[-1])
        reach = np.linalg.norm(dirs / np.linalg.norm(dirs, axis=1, keepdims=True) @ block, axis=1)
        assert np.all(reach <= ell.semi_axes[-1] * (1 + RTOL)) and np.all(reach >= ell.semi_axes[0] * (1 - RTOL))
    assert rg.translation_min == pytest.approx(1.0 / trans.semi_axes[-1], rel=RTOL)


def test_block_eigenvalues_show_the_threefold_symmetry(paper_mech):
    # At the home pose the layout has a threefold axis along z: K_tt and K_rr have
    # equal x and y stiffness, so two eigenvalues of each block coincide.
    k = paper_mech.at(paper_mech.home_pose).analyze([0, 0, -1, 0, 0, 0]).stiffness_matrix
    t, r = indices.block_eigenvalues(k)
    assert k[0, 0] == pytest.approx(k[1, 1], rel=1e-9) and k[3, 3] == pytest.approx(k[4, 4], rel=1e-9)
    for eig, kxx, kzz in ((t, k[0, 0], k[2, 2]), (r, k[3, 3], k[5, 5])):
        assert np.sum(np.isclose(eig, kxx, rtol=1e-9)) == 2  # the x-y pair
        assert np.sum(np.isclose(eig, kzz, rtol=1e-9)) == 1  # the z axis


def test_condition_number_depends_on_the_unit_of_length_unless_scaled(paper_mech, result):
    k = result.stiffness_matrix
    l = paper_mech.characteristic_length
    # The same K written in N/mm, N, N mm/rad: D in (mm; rad), W in (N; N mm).
    to_mm = np.diag([1e-3, 1e-3, 1e-3, 1.0, 1.0, 1.0])
    w_to_mm = np.diag([1.0, 1.0, 1.0, 1e3, 1e3, 1e3])
    k_mm = w_to_mm @ k @ to_mm
    raw_si, raw_mm = indices.condition_number(k), indices.condition_number(k_mm)
    assert raw_mm / raw_si > 10 or raw_si / raw_mm > 10, "raw condition numbers should differ between unit systems"
    scaled = indices.condition_number(k, l)
    assert scaled == pytest.approx(scaled_condition_number(k, l), rel=RTOL)
    assert indices.condition_number(k_mm, l * 1e3) == pytest.approx(scaled, rel=1e-8)
    assert indices.determinant(k_mm) == pytest.approx(indices.determinant(k), rel=1e-8)


def test_indices_work_on_stacks(paper_mech):
    poses = np.array([POSE, paper_mech.home_pose.as_vector()])
    batch = paper_mech.analyze_many(poses, [0, 0, -1, 0, 0, 0], stiffness=True)
    np.testing.assert_allclose(indices.vwi(batch.stiffness_matrix, [0, 0, -1, 0, 0, 0]), batch.vwi, rtol=RTOL)
    assert indices.translational_stiffness(batch.stiffness_matrix, [0, 0, 1]).shape == (2,)
    assert indices.compliance_ellipsoids(batch.stiffness_matrix)[0].axes.shape == (2, 3, 3)
    s = indices.summary(batch.stiffness_matrix[0], characteristic_length=paper_mech.characteristic_length)
    single = paper_mech.at(POSE).analyze([0, 0, -1, 0, 0, 0])
    assert s.condition_number_scaled == pytest.approx(single.condition_number, rel=1e-9)


def test_bad_input_raises(result):
    with pytest.raises(InvalidInputError, match="6 x 6"):
        indices.vwi(np.eye(5), np.ones(6))
    with pytest.raises(InvalidInputError, match="non-zero"):
        indices.translational_stiffness(result.stiffness_matrix, [0, 0, 0])
    with pytest.raises(InvalidInputError, match="3 components"):
        indices.rotational_stiffness(result.stiffness_matrix, [1, 0])
