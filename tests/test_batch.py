"""The batched path against the single-pose Pinocchio path, and its masks."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

import parastiff
from parastiff.batch import analyze_many
from parastiff.batch.kernels import status
from parastiff.conventions import POSE_COORDINATES
from parastiff.errors import InvalidInputError, UnreachablePoseError

from .conftest import require_module

MODELS = sorted((Path(__file__).resolve().parents[1] / "models").glob("*.urdf"))
AGREEMENT = 1e-10
"""Relative agreement asked of the batched path: both paths are exact up to the
closure tolerance (1e-10 m absolute on ~0.4 m limbs gives ~1e-12 relative in
every limb direction and length) and rounding in a well-conditioned 6 x 6 solve."""
NUMBA_HINT = "pip install parastiff[fast]"
WRENCHES = ([0.0, 0.0, -1.0, 0.0, 0.0, 0.0], [1.0, 1.0, 1.0, 1.0, 1.0, 1.0] / np.sqrt(6.0), [120.0, -40.0, 900.0, 15.0, -7.0, 3.0])


def random_poses(mech: parastiff.Mechanism, n: int, seed: int) -> np.ndarray:
    """Poses around home: +-6 cm, +-0.25 rad."""
    rng = np.random.default_rng(seed)
    spread = np.array([0.06, 0.06, 0.06, 0.25, 0.25, 0.25])
    return mech.home_pose.as_vector() + rng.uniform(-1.0, 1.0, (n, 6)) * spread


def single(mech: parastiff.Mechanism, pose: np.ndarray, wrench):
    # as analyze_many's default: the best-conditioned 6 - mobility coordinates are solved, the others given
    solved = mech.batch_geometry.default_solved
    return mech.at({name: value for name, value in zip(POSE_COORDINATES, pose, strict=True) if name not in solved})


def rel(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


@pytest.fixture(scope="module", params=[p.stem for p in MODELS])
def model_mech(request) -> parastiff.Mechanism:
    return parastiff.load(MODELS[[p.stem for p in MODELS].index(request.param)])


@pytest.mark.parametrize("backend", ["numba", "numpy"])
def test_agrees_with_single_pose_path_on_every_model(model_mech, backend):
    if backend == "numba":
        require_module("numba", NUMBA_HINT)
    mech = model_mech
    poses = random_poses(mech, 12, seed=len(mech.name))
    for w in WRENCHES:
        batch = analyze_many(mech, poses, w, stiffness=True, forces=True, backend=backend)
        checked = 0
        for i, pose in enumerate(poses):
            try:
                cfg = single(mech, pose, w)
            except UnreachablePoseError:
                assert batch.status[i] == status.UNREACHABLE, f"pose {i} unreachable for the single path only"
                continue
            ref = cfg.analyze(w)
            assert batch.status[i] == status.OK, f"pose {i}: status {batch.status[i]}"
            np.testing.assert_allclose(batch.poses[i], cfg.pose.as_vector(), rtol=0, atol=1e-12)
            assert abs(batch.vwi[i] - ref.vwi) <= AGREEMENT * ref.vwi
            assert rel(batch.deflection[i], ref.deflection) <= AGREEMENT
            assert rel(batch.stiffness_matrix[i], ref.stiffness_matrix) <= AGREEMENT
            assert rel(batch.forces[i], np.array([limb.force for limb in ref.limbs])) <= AGREEMENT
            checked += 1
        assert checked >= 6, f"only {checked} reachable poses drawn for {mech.name}"


def test_backends_agree_on_a_large_batch(paper_mech):
    require_module("numba", NUMBA_HINT)
    rng = np.random.default_rng(3)
    poses = paper_mech.home_pose.as_vector() + rng.uniform(-1, 1, (20000, 6)) * [0.1, 0.1, 0.15, 0.4, 0.4, 0.4]
    a = analyze_many(paper_mech, poses, WRENCHES[2], backend="numba", forces=True)
    b = analyze_many(paper_mech, poses, WRENCHES[2], backend="numpy", forces=True)
    np.testing.assert_array_equal(a.status, b.status)
    assert 0 < a.ok.sum() < len(a), "the sample should hold reachable and unreachable poses"
    ok = a.ok
    # Cholesky vs eigen-decomposition of the same K: rounding only (cond ~ 1e2..1e4).
    np.testing.assert_allclose(a.vwi[ok], b.vwi[ok], rtol=1e-11)
    np.testing.assert_allclose(a.forces[ok], b.forces[ok], rtol=0, atol=1e-11 * np.abs(b.forces[ok]).max())


def test_stroke_limits_mark_poses_unreachable(paper_mech):
    # z = 0.70 m puts every limb above its 0.60 m maximum; z = 0.20 m below 0.30 m.
    poses = np.array([[0, 0, 0.43, 0, 0, 0], [0, 0, 0.70, 0, 0, 0], [0, 0, 0.20, 0, 0, 0]], dtype=float)
    res = paper_mech.analyze_many(poses, [0, 0, -1, 0, 0, 0])
    assert res.status.tolist() == [status.OK, status.UNREACHABLE, status.UNREACHABLE]
    assert np.isnan(res.vwi[1:]).all() and np.isfinite(res.vwi[0])


def test_fixed_length_limbs_without_solving_are_unreachable():
    mech = parastiff.load("spherical_3ups_3us")
    moved = mech.home_pose.as_vector() + [0.01, 0, 0, 0.1, 0, 0]
    assert analyze_many(mech, [moved], [0, 0, -1, 0, 0, 0], solve=()).status[0] == status.UNREACHABLE
    solved = analyze_many(mech, [moved], [0, 0, -1, 0, 0, 0])
    assert solved.status[0] == status.OK
    # the US limbs meet at the reference point, so it stays where it is at home
    np.testing.assert_allclose(solved.poses[0, :3], mech.home_pose.as_vector()[:3], atol=1e-12)


@pytest.mark.parametrize("backend", ["numba", "numpy"])
def test_singular_pose_is_masked(paper_mech, backend):
    if backend == "numba":
        require_module("numba", NUMBA_HINT)
    # With the strokes opened, a pure yaw of 90 deg is the classic singularity of
    # this Gough-Stewart layout: its scaled condition number is ~1.6e17.
    g = paper_mech.batch_geometry
    wide = dataclasses.replace(g, min_length=np.zeros(6), max_length=np.full(6, 10.0))
    poses = np.array([[0, 0, 0.43, 0, 0, np.pi / 2], [0, 0, 0.43, 0, 0, 0.3]])
    res = analyze_many(wide, poses, [0, 0, -1, 0, 0, 0], backend=backend)
    assert res.status.tolist() == [status.SINGULAR, status.OK]
    assert np.isnan(res.vwi[0]) and np.isfinite(res.vwi[1])


def test_undecided_condition_is_settled_exactly(paper_mech):
    require_module("numba", NUMBA_HINT)
    pose = np.array([[0.0, 0.0, 0.43, 0.0, 0.0, 0.0]])
    exact = analyze_many(paper_mech, pose, [0, 0, -1, 0, 0, 0], backend="numpy").condition_number[0]  # 22.49
    # A limit between the exact value and the kernel's upper bound forces the exact check.
    for limit, expected in ((exact * 1.5, status.OK), (exact * 0.9, status.SINGULAR)):
        res = analyze_many(paper_mech, pose, [0, 0, -1, 0, 0, 0], backend="numba", max_condition=limit)
        assert res.status[0] == expected
    assert abs(res.condition_number[0] - exact) <= 1e-12 * exact


@pytest.mark.parametrize(
    "poses, wrench",
    [
        (np.zeros((3, 5)), [0, 0, -1, 0, 0, 0]),
        ([[0, 0, np.nan, 0, 0, 0]], [0, 0, -1, 0, 0, 0]),
        (np.zeros((2, 6)), [0, 0, -1]),
        ("abc", [0, 0, -1, 0, 0, 0]),
    ],
)
def test_bad_input_raises(paper_mech, poses, wrench):
    with pytest.raises(InvalidInputError):
        analyze_many(paper_mech, poses, wrench)


@pytest.mark.parametrize("backend", ["numba", "numpy"])
@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_non_finite_pose_in_a_later_chunk_names_its_row(paper_mech, backend, bad):
    # Without coordinates to solve, the numba kernel finds NaN and infinity as it
    # reads the poses (no pass of its own); the row is counted over the whole call.
    if backend == "numba":
        require_module("numba", NUMBA_HINT)
    poses = np.tile(paper_mech.home_pose.as_vector(), (700, 1))
    poses[613, 4] = bad
    with pytest.raises(InvalidInputError, match="row 613 is"):
        analyze_many(paper_mech, poses, [0, 0, -1, 0, 0, 0], backend=backend, chunk_size=256)
    # huge but finite coordinates are evaluated (out of reach), not rejected; the kernel's
    # test is |x| <= the largest float (the numpy kernel's norm would overflow on it, a warning)
    huge = np.finfo(np.float64).max if backend == "numba" else 1e150
    poses[613, 4] = 0.0
    poses[5] = [huge, -huge, huge, 0.0, 0.0, 0.0]
    res = analyze_many(paper_mech, poses, [0, 0, -1, 0, 0, 0], backend=backend, chunk_size=256)
    assert res.status[5] == status.UNREACHABLE and (np.delete(res.status, 5) == status.OK).all()


def test_poses_are_neither_copied_nor_modified(paper_mech):
    # A C-contiguous float64 N x 6 array is used in place: the result's poses view it
    # read-only, and the caller's array keeps its values and its write flag.
    poses = random_poses(paper_mech, 300, seed=4)
    before = poses.copy()
    res = analyze_many(paper_mech, poses, [0, 0, -1, 0, 0, 0])
    assert np.shares_memory(res.poses, poses) and not res.poses.flags.writeable
    assert poses.flags.writeable
    np.testing.assert_array_equal(poses, before)
    # other layouts are copied, read-only input is accepted: the same numbers either way
    frozen = poses.copy()
    frozen.setflags(write=False)
    strided = np.zeros((300, 12))
    strided[:, ::2] = poses
    for variant in (np.asfortranarray(poses), strided[:, ::2], poses.tolist(), frozen):
        other = analyze_many(paper_mech, variant, [0, 0, -1, 0, 0, 0])
        assert not np.shares_memory(other.poses, poses)
        np.testing.assert_array_equal(other.poses, poses)
        np.testing.assert_array_equal(other.vwi, res.vwi)


def test_bad_options_raise(paper_mech):
    with pytest.raises(InvalidInputError, match="backend must be one of"):
        analyze_many(paper_mech, np.zeros((1, 6)), np.ones(6), backend="gpu")
    with pytest.raises(InvalidInputError, match="unknown pose coordinates"):
        analyze_many(paper_mech, np.zeros((1, 6)), np.ones(6), solve=("w",))


def test_progress_is_reported_per_chunk(paper_mech):
    calls = []
    poses = np.tile(paper_mech.home_pose.as_vector(), (10, 1))
    res = analyze_many(paper_mech, poses, np.ones(6), chunk_size=4, progress=lambda done, total: calls.append((done, total)))
    assert calls == [(4, 10), (8, 10), (10, 10)]
    assert res.ok.all() and not res.vwi.flags.writeable


def test_numba_kernel_odd_limb_count_large_angles_and_partial_blocks(paper_mech):
    # No bundled model has an odd number of limbs (the kernel then takes a single-limb
    # pass after the pairs) or angles beyond the kernel's polynomial sin/cos range
    # (redone with np.sin/np.cos); 7 limbs, whole turns added and 1 + 2 * 128 + 5
    # poses (a short last sub-block) cover them. Tolerance as in
    # test_backends_agree_on_a_large_batch: Cholesky vs eigen-decomposition, rounding only.
    require_module("numba", NUMBA_HINT)
    from parastiff.batch.kernels.numba_backend import evaluate_numba
    from parastiff.batch.kernels.numpy_reference import evaluate_numpy

    g = paper_mech.batch_geometry
    turn = np.array([[0.8, -0.6, 0.0], [0.6, 0.8, 0.0], [0.0, 0.0, 1.0]])
    seven = dataclasses.replace(
        g,
        base_points=np.r_[g.base_points, g.base_points[:1] @ turn.T],
        platform_points=np.r_[g.platform_points, g.platform_points[:1] @ turn.T],
        factors=np.r_[g.factors, [[1.3 * g.factors[0, 0], 0.05, 1.0]]],  # a stiffer rod with a spring in series
        segment_floor=np.r_[g.segment_floor, g.segment_floor[0]],
        min_length=np.r_[g.min_length, g.min_length[0]],
        max_length=np.r_[g.max_length, g.max_length[0]],
        fixed_length=np.r_[g.fixed_length, g.fixed_length[0]],
        joint_ranges=None,  # the kernel's layout is the point here, not the joints' ranges
    )
    poses = random_poses(paper_mech, 261, seed=9)
    poses[::3, 3:] += 2 * np.pi * np.array([1.0, -3.0, 40000.0])  # yaw beyond 1e5 rad every third pose
    poses[::7, 2] += 0.3  # every seventh pose above the strokes
    w = np.array(WRENCHES[2])
    exact = evaluate_numpy(seven, poses, w, want_stiffness=True, want_forces=True)
    for parallel in (False, True):
        out = evaluate_numba(seven, poses, w, want_stiffness=True, want_forces=True, parallel=parallel)
        np.testing.assert_array_equal(out["status"], exact["status"])
        ok = out["status"] == status.OK
        assert 0 < ok.sum() < len(poses)
        np.testing.assert_allclose(out["vwi"][ok], exact["vwi"][ok], rtol=1e-11)
        for key in ("deflection", "forces"):
            np.testing.assert_allclose(out[key][ok], exact[key][ok], rtol=0, atol=1e-11 * np.abs(exact[key][ok]).max())
            assert np.isnan(out[key][~ok]).all()
        reach = out["status"] != status.UNREACHABLE
        np.testing.assert_allclose(
            out["stiffness"][reach], exact["stiffness"][reach], rtol=0, atol=1e-12 * np.abs(exact["stiffness"][reach]).max()
        )
        assert np.isnan(out["stiffness"][~reach]).all()


def test_default_solved_coordinates_come_from_the_fixed_limbs_conditioning(all_mechs):
    # The spherical 3-UPS/3-US holds its centre with three US legs: its position (x, y, z)
    # is what they determine; the 5-DOF mix has one near-vertical US leg, which fixes z.
    assert all_mechs["spherical_3ups_3us"].batch_geometry.default_solved == ("x", "y", "z")
    assert all_mechs["mixed_5ups_1us"].batch_geometry.default_solved == ("z",)
    assert all_mechs["paper_6sps"].batch_geometry.default_solved == ()
    mech = all_mechs["mixed_5ups_1us"]
    pose = mech.home_pose.as_vector() + np.array([0.01, -0.01, 0.0, 0.05, -0.05, 0.1])
    res = mech.analyze_many([pose], [0, 0, -1, 0, 0, 0])
    expected = mech.at({"x": pose[0], "y": pose[1], "roll": pose[3], "pitch": pose[4], "yaw": pose[5]})
    assert res.status[0] == status.OK
    assert abs(res.poses[0, 2] - expected.pose.position[2]) < 1e-12  # z solved from the US leg, to rounding
