"""The compiled tables of the map and design indices (batch/kernels/compiled_indices.py) against their numpy references.

Both compute the same quantities by different algorithms (cyclic Jacobi, Householder and
QL, Gauss-Jordan against LAPACK's eigvalsh and inv), so they agree to rounding, not bit
for bit: eigenvalues of a symmetric matrix to ~1e-15 of its norm (Weyl), a smallest
eigenvalue and the quantities made from it to that absolute error over its size.
"""

from __future__ import annotations

import numpy as np
import pytest

import parastiff
from parastiff.batch import analyze_many
from parastiff.workspace.map_indices import clearance_pairs, leg_table_numpy, stiffness_table_numpy

pytest.importorskip("numba")
from parastiff.batch.kernels.compiled_indices import (  # noqa: E402
    block_eigenvalues,
    inverse_diagonal_cholesky,
    leg_table,
    stiffness_table,
    symmetric_eigenvalues,
    tridiagonal_eigenvalues,
    tridiagonal_extremes,
    tridiagonal_lowest,
    tridiagonalize,
)

MODELS = ["paper_6sps", "hexapod_6ups", "stewart_3_3", "stewart_6_3", "machining_hexapod", "spherical_3ups_3us", "mixed_5ups_1us"]


def workspace(mech, n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    spread = np.array([0.02, 0.02, 0.02, 0.05, 0.05, 0.05])
    return np.asarray(mech.home_pose.as_vector()) + rng.uniform(-1.0, 1.0, (n, 6)) * spread


@pytest.mark.parametrize("name", MODELS)
def test_the_stiffness_table_is_numpys_to_rounding(name):
    mech = parastiff.load(name)
    record = mech.batch_geometry
    k = np.asarray(analyze_many(record, workspace(mech, 700, 3), np.zeros(6), stiffness=True).stiffness_matrix)  # 700: the parallel path
    compiled, reference = stiffness_table(k, record.characteristic_length), stiffness_table_numpy(k, record.characteristic_length)
    assert np.array_equal(np.isnan(compiled), np.isnan(reference))
    # eigenvalues, ratios, directional stiffness: relative 1e-11 (the smallest eigenvalue's rounding over its size, conditions here < 1e3)
    np.testing.assert_allclose(compiled, reference, rtol=1e-11)
    first = stiffness_table(k[:100], record.characteristic_length)  # and the serial path gives the same rows
    np.testing.assert_array_equal(first, compiled[:100])


def test_degenerate_and_missing_stiffness_rows():
    rng = np.random.default_rng(5)
    q, _ = np.linalg.qr(rng.normal(size=(6, 6)))
    repeated = (q * np.array([2e8, 2e8, 2e8, 3e5, 3e5, 3e5])) @ q.T
    diagonal = np.diag([1e8, 2e8, 3e8, 1e4, 2e4, 3e4])
    singular = np.zeros((6, 6))
    singular[:5, :5] = np.eye(5) * 1e6
    missing = np.full((6, 6), np.nan)
    k = np.stack([0.5 * (repeated + repeated.T), diagonal, singular, missing])
    table = stiffness_table(k, 0.2)
    reference = stiffness_table_numpy(k[:2], 0.2)
    np.testing.assert_allclose(table[:2], reference, rtol=1e-11)
    np.testing.assert_allclose(table[1, :6], [1e8, 2e8, 3e8, 1e4, 2e4, 3e4], rtol=1e-15)  # a diagonal K: exact
    assert np.isnan(table[2, 9:]).all() and np.isinf(table[2, 8])  # singular: no directional stiffness, condition infinite
    assert np.isnan(table[3]).all()


def test_the_symmetric_eigensolvers_against_lapack_over_random_spectra():
    rng = np.random.default_rng(11)
    for trial in range(300):
        n = 6 if trial % 2 else 3
        q, _ = np.linalg.qr(rng.normal(size=(n, n)))
        spectrum = np.sort(10 ** rng.uniform(-6, 6, n)) * rng.choice([-1.0, 1.0], n)
        a = (q * spectrum) @ q.T
        a = 0.5 * (a + a.T)
        reference = np.linalg.eigvalsh(a)
        ql, work = np.empty(n), np.empty(n)
        assert tridiagonal_eigenvalues(a.copy(), ql, work)
        scale = np.abs(reference).max()
        # both backward stable: every eigenvalue within a few eps of the norm (Weyl's bound)
        assert np.abs(ql - reference).max() <= 1e-14 * scale
        if n == 3:  # the Jacobi solver is the 3 x 3 blocks'
            jacobi = np.empty(3)
            symmetric_eigenvalues(a.copy(), jacobi)
            assert np.abs(jacobi - reference).max() <= 1e-14 * scale


def test_the_extreme_eigenvalues_by_laguerre_against_lapack_with_clusters_and_signs():
    # Laguerre's iteration from Gershgorin's bounds (the condition of S K S, and f1 alone): both
    # extremes within a few eps of the norm, as QL's (backward stable recurrence: 2e-15
    # measured, asserted 1e-14), over spread spectra, equal pairs and triples (linear convergence
    # there, still within the step bound for these) and indefinite matrices; it never reports a
    # converged value it did not reach
    rng = np.random.default_rng(12)
    d, e = np.empty(6), np.empty(6)
    steps_needed = []
    for trial in range(600):
        q, _ = np.linalg.qr(rng.normal(size=(6, 6)))
        spectrum = 10 ** rng.uniform(0, 4, 6) * (rng.choice([-1.0, 1.0], 6) if trial % 5 == 0 else 1.0)
        if trial % 3 == 1:
            spectrum[1] = spectrum[0]  # a pair
        if trial % 7 == 2:
            spectrum[3:] = spectrum[3]  # a triple
        a = (q * spectrum) @ q.T
        a = 0.5 * (a + a.T)
        reference = np.linalg.eigvalsh(a)
        tridiagonalize(a.copy(), d, e)
        converged, smallest, largest = tridiagonal_extremes(d, e)
        steps_needed.append(converged)
        if converged:
            scale = np.abs(reference).max()
            assert abs(smallest - reference[0]) <= 1e-14 * scale and abs(largest - reference[-1]) <= 1e-14 * scale
    assert np.mean(steps_needed) > 0.99  # the rare cluster beyond the bound goes to QL


def test_a_warm_start_finds_the_same_extremes_and_falls_back_where_its_point_is_inside():
    # A neighbouring pose's extremes as guesses: near ones (the point WARM_MARGIN outside them is
    # outside the spectrum: Sturm's count), far ones, ones inside the spectrum (the count refuses
    # them: Gershgorin's bounds instead) and NaN. Every start converges to the same root within the
    # stop's 4 eps (1e-14 of the norm asserted, as for the cold start; 2e-15 measured).
    from parastiff.batch.kernels.compiled_indices import _outside_spectrum

    rng = np.random.default_rng(21)
    d, e = np.empty(6), np.empty(6)
    for trial in range(300):
        q, _ = np.linalg.qr(rng.normal(size=(6, 6)))
        spectrum = 10 ** rng.uniform(0, 4, 6) * (rng.choice([-1.0, 1.0], 6) if trial % 5 == 0 else 1.0)
        if trial % 3 == 1:
            spectrum[1] = spectrum[0] * (1.0 + 1e-3 * rng.uniform())  # a close pair: slow from afar
        a = (q * spectrum) @ q.T
        reference = np.linalg.eigvalsh(0.5 * (a + a.T))
        tridiagonalize(0.5 * (a + a.T), d, e)
        scale = np.abs(reference).max()
        for x in rng.uniform(reference[0] - 0.1 * scale, reference[-1] + 0.1 * scale, 8):  # Sturm's count against LAPACK
            if min(abs(x - reference)) > 1e-9 * scale:
                assert _outside_spectrum(d, e, x, True) == (x < reference[0])
                assert _outside_spectrum(d, e, x, False) == (x > reference[-1])
        spread = reference[-1] - reference[0]
        for low_guess, high_guess in (
            (reference[0] * (1 + 1e-3), reference[-1] * (1 - 1e-3)),  # a neighbour's: just inside, moved out by the margin
            (reference[0] + 0.5 * spread, reference[-1] - 0.5 * spread),  # deep inside: refused
            (reference[0] - 3.0 * spread, reference[-1] + 3.0 * spread),  # beyond Gershgorin's bounds: refused
            (np.nan, np.nan),
        ):
            converged, smallest, largest = tridiagonal_extremes(d, e, low_guess, high_guess)
            lowest_converged, lowest = tridiagonal_lowest(d, e, low_guess)
            assert converged and lowest_converged
            assert abs(smallest - reference[0]) <= 1e-14 * scale and abs(largest - reference[-1]) <= 1e-14 * scale
            assert abs(lowest - reference[0]) <= 1e-14 * scale


def test_the_reduction_in_lanes_is_the_scalar_one_bit_for_bit_and_flags_a_zero_row():
    # The same IEEE operations in the same order, no fast-math: every lane's d and e equal the
    # scalar reduction's exactly, whatever the SIMD width; a lane whose row to reduce is zero
    # (an exact zero coupling, two diagonal blocks) is flagged for the scalar code, which skips it.
    from parastiff.batch.kernels.compiled_indices import BLOCK
    from parastiff.batch.kernels.compiled_lanes import LANES, lane_workspace, tridiagonalize_lanes

    assert BLOCK % LANES == 0  # a parallel block is whole groups of lanes: serial and parallel rows group alike

    rng = np.random.default_rng(5)
    lanes, d_lanes, e_lanes, *work, degenerate = lane_workspace()
    d, e = np.empty(6), np.empty(6)
    flagged = 0
    for trial in range(40):
        batch = rng.normal(size=(LANES, 6, 6)) * 10 ** rng.uniform(-3, 6, (LANES, 1, 1))
        batch = batch + batch.transpose(0, 2, 1)
        if trial % 4 == 0:
            batch[trial % LANES, 5, :5] = batch[trial % LANES, :5, 5] = 0.0  # the last row reduces nothing
        if trial % 4 == 1:
            batch[trial % LANES, 3:, :3] = batch[trial % LANES, :3, 3:] = 0.0  # two 3 x 3 blocks: row 3 comes to its turn zero
        lanes[:] = batch.transpose(1, 2, 0)
        tridiagonalize_lanes(lanes, d_lanes, e_lanes, *work, degenerate)
        for lane in range(LANES):
            tridiagonalize(batch[lane].copy(), d, e)
            zero_row = trial % 4 in (0, 1) and lane == trial % LANES
            assert degenerate[lane] == zero_row
            flagged += int(degenerate[lane])
            if not zero_row:
                np.testing.assert_array_equal(d_lanes[:, lane], d)
                np.testing.assert_array_equal(e_lanes[:, lane], e)
    assert flagged == 20


def test_the_compiled_arc_cosine_is_the_c_librarys_to_one_ulp():
    # fdlibm's rational approximation in its three ranges (primitives.arccos, the joint angles of
    # the legs' table) against the C library's acos through math.acos (scalar, the same on every
    # x86 machine; numpy's arccos may take SVML's 4-ulp kernels on AVX-512): 1 ulp apart at most
    # measured, 2 asserted (ours within 1 ulp, a C library's own rounding up to 1 more), dense near
    # 1 where a joint's small deflections are; the ends exact.
    import math

    import numba

    from parastiff.batch.kernels.primitives import arccos

    @numba.njit(cache=False)
    def every(x, out):
        for i in range(x.size):
            out[i] = arccos(x[i])

    rng = np.random.default_rng(8)
    x = np.concatenate([rng.uniform(-1.0, 1.0, 100_000), 1.0 - 10 ** rng.uniform(-16, -1, 100_000), [-1.0, -0.5, 0.0, 0.5, 1.0]])
    x = np.concatenate([x, np.nextafter(0.5, 1.0) * np.array([1.0, -1.0]), np.nextafter(0.5, 0.0) * np.array([1.0, -1.0])])
    ours = np.empty_like(x)
    every(x, ours)
    reference = np.array([math.acos(v) for v in x.tolist()])
    assert np.all(np.abs(ours - reference) <= 2.0 * np.spacing(reference))
    assert ours[x == 1.0][0] == 0.0 and ours[x == -1.0][0] == np.pi


def test_the_extremes_refuse_entries_beyond_their_range():
    d, e = np.array([1e45, 2e45, 3e45]), np.array([1e88, 1e88, 0.0])
    converged, _, _ = tridiagonal_extremes(d, e)
    assert not converged  # p holds sixth powers: beyond ~1e40 the caller takes QL


def test_the_directional_stiffness_by_cholesky_and_by_gauss_jordan_where_k_is_not_positive_definite():
    # Cholesky's (K^-1)_jj against numpy's inverse over random positive definite K (condition up
    # to 1e6: both within ~eps times the condition of the truth, 8e-12 measured, asserted 1e-9);
    # an indefinite K goes to Gauss-Jordan
    rng = np.random.default_rng(8)
    lower, column, out = np.zeros((6, 6)), np.empty(6), np.empty(6)
    for _ in range(100):
        q, _ = np.linalg.qr(rng.normal(size=(6, 6)))
        k = (q * 10 ** rng.uniform(0, 6, 6)) @ q.T
        k = 0.5 * (k + k.T)
        assert inverse_diagonal_cholesky(k, lower, column, out)
        np.testing.assert_allclose(out, np.diag(np.linalg.inv(k)), rtol=1e-9)
    indefinite = np.diag([1e8, -2e8, 3e8, 1e4, 2e4, 3e4])
    assert not inverse_diagonal_cholesky(indefinite, lower, column, out)
    table = stiffness_table(indefinite[None], 0.2)
    np.testing.assert_allclose(table[0, 9:], 1.0 / np.diag(np.linalg.inv(indefinite)), rtol=1e-15)  # a diagonal: exact


def test_the_interleaved_block_eigenvalues_are_each_blocks_own_jacobi():
    # the two blocks' rotations run interleaved (for the processor to overlap them); a block
    # that has converged is left as it is, so each block's eigenvalues are its lone run's, bit for bit
    rng = np.random.default_rng(3)
    for trial in range(200):
        q, _ = np.linalg.qr(rng.normal(size=(6, 6)))
        spectrum = 10 ** rng.uniform(-3, 9, 6)
        if trial % 4 == 0:
            spectrum[1] = spectrum[0]  # a repeated pair, as a symmetric platform's K at home
        k = (q * spectrum) @ q.T
        k = 0.5 * (k + k.T)
        if trial % 5 == 0:
            k[3:, 3:] = np.diag(np.diag(k[3:, 3:]))  # one block already diagonal: it converges at once, the other not
        both, alone = np.empty(6), np.empty(3)
        block_eigenvalues(k, both)
        for b in range(2):
            symmetric_eigenvalues(k[3 * b : 3 * b + 3, 3 * b : 3 * b + 3].copy(), alone)
            np.testing.assert_array_equal(both[3 * b : 3 * b + 3], alone)


@pytest.mark.parametrize("name", MODELS)
def test_the_leg_table_is_numpys_to_rounding(name):
    mech = parastiff.load(name)
    record = mech.batch_geometry
    poses = workspace(mech, 600, 4)
    pairs = clearance_pairs(record)
    lengths, angles, clearance = leg_table(record.base_points, record.platform_points, record.home_pose, poses, pairs)
    ref_lengths, ref_angles, ref_clearance = leg_table_numpy(record, poses, pairs)
    np.testing.assert_allclose(lengths, ref_lengths, rtol=1e-14)
    # an angle from arccos: d(angle) = d(cos) / sin(angle), so rounding of 1e-16 in the cosine is 1e-8 rad near 0
    np.testing.assert_allclose(np.degrees(angles), ref_angles, rtol=0, atol=1e-6)
    np.testing.assert_allclose(clearance, ref_clearance, rtol=1e-12)
