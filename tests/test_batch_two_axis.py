"""Subproblem 2 (two intersecting axes turning a vector onto another) against brute force; its float paths against the numpy stacks."""

from __future__ import annotations

import dataclasses

import numpy as np
import pinocchio as pin

import parastiff
from parastiff.batch.two_axis import OneLimbSolver, TwoAxisSolver
from parastiff.kinematics.closed_form import FixedAxes
from parastiff.spatial import pose_features


def unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def random_axes(rng: np.random.Generator, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Pairs of unit axes at least ~17 degrees from parallel (|a1 x a2| > 0.3), like real U joints:
    nearly parallel axes lose digits as 1 / |a1 x a2| and would need a looser bound."""
    a1 = unit(rng.normal(size=(4 * n, 3)))
    a2 = unit(rng.normal(size=(4 * n, 3)))
    keep = np.linalg.norm(np.cross(a1, a2), axis=1) > 0.3
    return a1[keep][:n], a2[keep][:n]


def test_angles_reach_the_target_and_are_the_nearest_to_zero():
    # Random axes (orthogonal or not, not nearly parallel), random home vectors and targets made by turning
    # them through random angles in [-pi, pi]: the solver's angles must reach the
    # target (to 1e-12, rounding of a few rotations) and be no farther from (0, 0)
    # than the two exact solutions of the problem (the angles used, and the other branch).
    rng = np.random.default_rng(7)
    n = 400
    a1, a2 = random_axes(rng, n)
    p = unit(rng.normal(size=(n, 3)))
    angles = rng.uniform(-np.pi, np.pi, (n, 2))
    q = np.array([pin.exp3(a1[i] * angles[i, 0]) @ pin.exp3(a2[i] * angles[i, 1]) @ p[i] for i in range(n)])
    solver = TwoAxisSolver.of(a1, a2, p)
    t1, t2, ok = solver.solve(q)
    assert ok.all()
    reached = np.array([pin.exp3(a1[i] * t1[i]) @ pin.exp3(a2[i] * t2[i]) @ p[i] for i in range(n)])
    assert np.abs(reached - q).max() < 1e-12
    wrapped = (angles + np.pi) % (2 * np.pi) - np.pi
    assert np.all(t1 * t1 + t2 * t2 <= (wrapped * wrapped).sum(axis=1) + 1e-9)
    # Both code paths ran: stacks where every limb agrees on the branch, and stacks where some do not.
    home_side = (np.einsum("ni,ni->n", np.cross(a1, a2), q) * solver.home_branch) >= 0
    assert home_side.any() and (~home_side).any()


def test_one_limb_at_a_time_gives_the_same_angles_as_the_stack():
    # The single-branch path (every limb on its home side) and the two-branch path
    # (some limb not) must give the same angles for the same limb: to rounding, 1e-12 rad.
    rng = np.random.default_rng(11)
    n = 200
    a1, a2 = random_axes(rng, n)
    p = unit(rng.normal(size=(n, 3)))
    angles = rng.uniform(-2.5, 2.5, (n, 2))
    q = np.array([pin.exp3(a1[i] * angles[i, 0]) @ pin.exp3(a2[i] * angles[i, 1]) @ p[i] for i in range(n)])
    together = TwoAxisSolver.of(a1, a2, p).solve(q)
    for i in range(n):
        alone = TwoAxisSolver.of(a1[i : i + 1], a2[i : i + 1], p[i : i + 1]).solve(q[i : i + 1])
        assert abs(alone[0][0] - together[0][i]) < 1e-12 and abs(alone[1][0] - together[1][i]) < 1e-12


def test_unreachable_targets_are_flagged():
    # Parallel axes are refused. With a1 = z, a2 = x and p = x, turning about x leaves
    # p alone and turning about z keeps q.z = 0: the target z cannot be reached.
    z, x, y = np.array([[0.0, 0.0, 1.0]]), np.array([[1.0, 0.0, 0.0]]), np.array([[0.0, 1.0, 0.0]])
    assert not TwoAxisSolver.of(z, z, x).solve(y)[2][0]
    assert not TwoAxisSolver.of(z, x, x).solve(z)[2][0]
    assert TwoAxisSolver.of(z, x, x).solve(y)[2][0]


def test_gimbal_measure_from_the_middle_angle_equals_the_determinant_of_the_axes(paper_mech):
    # The S joints' |det(w1, w2, w3)| computed from q alone must equal the determinant
    # of their axes read from Pinocchio's joint twists, at random joint coordinates:
    # both are products of unit vectors, equal to rounding (1e-12).
    model, data = paper_mech.model, paper_mech.model.createData()
    spheres = paper_mech.revolute_spheres
    groups = [g for limb in paper_mech.limbs for g in limb.groups if g.kind == "S"]
    for _ in range(20):
        q = pin.randomConfiguration(model, -np.pi * np.ones(model.nq), np.pi * np.ones(model.nq))
        pin.computeJointJacobians(model, data, q)
        axes = [np.array([data.J[3:, model.joints[j].idx_v] for j in g.joint_ids]).T for g in groups]
        expected = np.abs([np.linalg.det(w) for w in axes])
        assert np.abs(spheres.measures(q) - expected).max() < 1e-12


def test_stacked_products_give_the_per_limb_polynomials_angles():
    # A small stack is solved by two dense products (_StackedSolver); the per-limb
    # polynomial evaluation (solve_per_limb) is the reference. Same formulas, another
    # summation order: equal to rounding (1e-12 rad), the same reachability mask,
    # on stacks that take the one-branch path and stacks that take the two-branch one.
    rng = np.random.default_rng(5)
    branches_seen = set()
    for _ in range(200):
        n = int(rng.integers(1, 9))
        a1, a2 = random_axes(rng, n)
        p = unit(rng.normal(size=(n, 3)))
        angles = rng.uniform(-2.5, 2.5, (n, 2))
        q = np.array([pin.exp3(a1[i] * angles[i, 0]) @ pin.exp3(a2[i] * angles[i, 1]) @ p[i] for i in range(n)])
        q[0] = unit(rng.normal(size=3)) if n > 1 else q[0]  # sometimes unreachable
        solver = TwoAxisSolver.of(a1, a2, p)
        assert solver.stacked is not None
        t1, t2, ok = solver.solve(q)
        g1, g2, gok = solver.solve_per_limb(q)
        assert (ok == gok).all()
        assert np.abs(t1 - g1)[ok].max() < 1e-12 and np.abs(t2 - g2)[ok].max() < 1e-12
        branches_seen.add(bool((np.einsum("ni,ni->n", np.cross(a1, a2), q) * solver.home_branch >= 0).all()))
    assert branches_seen == {True, False}


def test_rotations_about_fixed_axes_equal_pinocchio_exp3():
    # Rodrigues' formula for fixed axes (all at once) against Pinocchio's exp map, one
    # axis at a time: both exact, equal to rounding (1e-15, entries of size 1).
    rng = np.random.default_rng(3)
    axes = unit(rng.normal(size=(50, 3)))
    angles = rng.uniform(-np.pi, np.pi, 50)
    angles[:5] = [0.0, 1e-9, -1e-12, np.pi, -np.pi]
    ours = FixedAxes.of(axes).rotations(angles)
    theirs = np.array([pin.exp3(axis * angle) for axis, angle in zip(axes, angles, strict=True)])
    # numpy's sin/cos against the C library's in pin.exp3: 5.6e-16 here; numpy's SIMD kernels on
    # AVX-512 are accurate to a few ulp (4e-15 is ~20 ulp on entries of size 1)
    assert np.abs(ours - theirs).max() < 4e-15


ROUNDING = 1e-12
"""Same formulas in another summation order, on unit vectors and angles of size 1 [rad]."""


def test_one_limb_solver_gives_the_per_limb_polynomials_angles():
    # Limb by limb on floats against the per-limb numpy polynomials, on reachable
    # targets (both branches of gamma) and unreachable ones (a random unit target):
    # the same mask, the same angles to rounding.
    rng = np.random.default_rng(13)
    n = 300
    a1, a2 = random_axes(rng, n)
    p = unit(rng.normal(size=(n, 3)))
    angles = rng.uniform(-2.5, 2.5, (n, 2))
    q = np.array([pin.exp3(a1[i] * angles[i, 0]) @ pin.exp3(a2[i] * angles[i, 1]) @ p[i] for i in range(n)])
    q[::7] = unit(rng.normal(size=(len(q[::7]), 3)))
    solver = TwoAxisSolver.of(a1, a2, p)
    t1, t2, ok = solver.solve_per_limb(q)
    home_side = np.einsum("ni,ni->n", np.cross(a1, a2), q) * solver.home_branch >= 0
    assert home_side.any() and (~home_side).any() and not ok.all()
    for i in range(n):
        s1, s2, reached = OneLimbSolver.of(solver, i).solve(tuple(q[i].tolist()))
        assert reached == ok[i]
        if reached:
            assert abs(s1 - t1[i]) < ROUNDING and abs(s2 - t2[i]) < ROUNDING


def test_single_tip_gives_the_stacked_tip_spheres_coordinates():
    # The hanging layout's one tip S joint solved on floats against the stacked numpy
    # closed form (TipSpheres, used for several tips): every joint coordinate equal to
    # rounding at random poses around home.
    mech = parastiff.load("hexapod_6ups_hanging")
    start = mech.closed_form
    assert start.single_tip is not None and start.tips is not None
    stacked = dataclasses.replace(start, single_tip=None)
    rng = np.random.default_rng(17)
    home = mech.home_pose.as_vector()
    for _ in range(50):
        pose = home + np.concatenate([rng.uniform(-0.04, 0.04, 3), rng.uniform(-0.2, 0.2, 3)])
        features = pose_features(pose.tolist())
        rotation, position = features[4:].reshape(3, 3), features[1:4]
        _, legs, projected = start.pose_geometry(features)
        lengths = np.sqrt((legs * legs).sum(axis=1))
        ours = start.joint_coordinates(rotation, position, legs, lengths, projected)
        theirs = stacked.joint_coordinates(rotation, position, legs, lengths, projected)
        assert np.abs(ours[start.tips.q_index[0]]).max() > 1e-3  # the tip joints did turn
        assert np.abs(ours - theirs).max() < ROUNDING


def test_least_gimbal_measure_is_the_least_of_the_measures(paper_mech):
    # The gimbal check's least measure (on floats for a few S joints: the hanging
    # layout's one tip; by numpy for the paper's six) against numpy's measures at random
    # joint coordinates: the same cosines, equal to rounding.
    for mech in (paper_mech, parastiff.load("hexapod_6ups_hanging")):
        model = mech.model
        spheres = mech.revolute_spheres
        for _ in range(20):
            q = pin.randomConfiguration(model, -np.pi * np.ones(model.nq), np.pi * np.ones(model.nq))
            assert abs(spheres.least_measure(q) - spheres.measures(q).min()) < ROUNDING
