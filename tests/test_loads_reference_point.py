"""A loaded K_T about another point: the conservative congruence transformation against the exact equilibrium."""

from __future__ import annotations

import json

import numpy as np
import pytest

import parastiff
from parastiff.cli.main import main
from parastiff.loads.equilibrium import PointLoads, residual_and_tangent, solve_equilibrium
from parastiff.loads.pose import gravity_loads, two_force_legs
from parastiff.loads.statics import solve_gravity_statics
from parastiff.loads.tangent import asymmetry, elastic_stiffness, geometric_stiffness, load_stiffness
from parastiff.spatial import matrix_to_rotation_vector, rotation_vector_to_matrix
from parastiff.stiffness import move_tangent_stiffness, twist_transport

WRENCH = np.array([2e4, -1e4, -5e4, 800.0, 1500.0, -600.0])
CASES = [
    ("paper_6sps", [0.02, -0.03, 0.45, 0.2, -0.1, 0.3], [0.05, 0.1, 0.2]),
    ("machining_hexapod", [0.02, -0.01, 1.0, 0.05, -0.04, 0.1], [-0.1, 0.05, 0.3]),
]

FD_STEP = 1e-2
"""Central-difference step: 1 % of |W| (moments per metre of the characteristic length), as for K_T at P."""

FD_TOLERANCE = 1e-6
"""|C_FD K_T - I|_max: the central differences' truncation is O(step^2 x strain) ~ 1e-9 (docs/loads.md), Newton stops at
1e-12 of the load; 1e-6 leaves the condition of K (<= 100) and the rounding of dD over 2 h room, as at P."""


def loaded_at(cfg: parastiff.Configuration, local: np.ndarray, wrench: np.ndarray, start=None):  # type: ignore[no-untyped-def]
    """The exact equilibrium (about P) with gravity and W = (F; M) applied at the platform point Q = P + R local.

    The load at Q is a point force F at Q (PointLoads) and the pure moment M fixed in base axes.
    """
    legs = two_force_legs(cfg)
    weight = gravity_loads(cfg, solve_gravity_statics(cfg))
    loads = PointLoads(np.vstack([weight.forces, wrench[None, :3]]), np.vstack([weight.local_points, local[None]]))
    moment = np.concatenate([np.zeros(3), wrench[3:]])
    eq = solve_equilibrium(legs, cfg.pose.rotation, np.array(cfg.reference_point), moment, loads, start=start)
    return eq, legs, weight


def state_of_q(eq, local: np.ndarray) -> tuple[np.ndarray, np.ndarray]:  # type: ignore[no-untyped-def]
    """(Q [m], R) at an equilibrium."""
    return eq.position + eq.rotation @ local, eq.rotation


@pytest.mark.parametrize(("name", "pose", "about"), CASES)
def test_the_moved_tangent_matches_central_differences_with_the_load_at_the_other_point(
    name: str, pose: list[float], about: list[float]
) -> None:
    cfg = parastiff.load(name).at(pose)
    local = np.array(about)
    eq, legs, weight = loaded_at(cfg, local, WRENCH)
    r = eq.rotation @ local
    # K_T about P at that equilibrium for the same load applied at P: W_P = (F; M + r x F).
    w_p = np.concatenate([WRENCH[:3], WRENCH[3:] + np.cross(r, WRENCH[:3])])
    residual, k_p, _ = residual_and_tangent(legs, eq.rotation, eq.position, w_p, weight)
    assert np.abs(residual).max() < 1e-9 * np.abs(WRENCH).max()
    k_q = move_tangent_stiffness(k_p, r, WRENCH[:3])
    length = cfg.mechanism.characteristic_length
    size = float(np.linalg.norm(WRENCH[:3])) + float(np.linalg.norm(WRENCH[3:])) / length
    compliance = np.zeros((6, 6))
    q0, _ = state_of_q(eq, local)
    for j in range(6):
        h = FD_STEP * size * (1.0 if j < 3 else length)
        dw = np.zeros(6)
        dw[j] = h
        plus = loaded_at(cfg, local, WRENCH + dw, start=(eq.rotation, eq.position))[0]
        minus = loaded_at(cfg, local, WRENCH - dw, start=(eq.rotation, eq.position))[0]
        (qp, rp), (qm, rm) = state_of_q(plus, local), state_of_q(minus, local)
        compliance[:, j] = np.concatenate([qp - qm, matrix_to_rotation_vector(rp @ rm.T)]) / (2.0 * h)
    assert np.abs(compliance @ k_q - np.eye(6)).max() < FD_TOLERANCE
    # The plain congruence misses the turning lever of F: off by far more than the tolerance.
    t = twist_transport(r)
    assert np.abs(compliance @ (t.T @ k_p @ t) - np.eye(6)).max() > 100 * FD_TOLERANCE
    # analyze_loaded about Q solves that equilibrium with the levers taken from Q: the same K_T and Q's motion.
    loaded = cfg.analyze_loaded(WRENCH, gravity=True, about=about)
    scale = np.abs(k_q).max()
    np.testing.assert_allclose(loaded.tangent_stiffness, k_q, rtol=0, atol=1e-9 * scale)
    np.testing.assert_allclose(loaded.nonlinear_deflection[:3], q0 - cfg.reference(about).position, rtol=0, atol=1e-12)
    np.testing.assert_allclose(loaded.nonlinear_deflection[3:], eq.displacement[3:], rtol=0, atol=1e-12)


def random_legs(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Six legs (A, B [m], k [N/m], t [N]) around a platform at z = 0.5."""
    base = np.c_[rng.uniform(-0.5, 0.5, (6, 2)), np.zeros(6)]
    tips = np.c_[rng.uniform(-0.3, 0.3, (6, 2)), 0.5 + rng.uniform(-0.05, 0.05, 6)]
    return base, tips, rng.uniform(1e7, 1e8, 6), rng.uniform(-2e4, 2e4, 6)


def loaded_tangent(base, tips, point, k, t, force, lever):  # type: ignore[no-untyped-def]
    """K_e + K_g - G about ``point`` with a weight ``force`` at ``point + lever``."""
    return elastic_stiffness(base, tips, point, k) + geometric_stiffness(base, tips, point, t) - load_stiffness(force, lever)


def test_moving_the_tangent_composes_and_returns() -> None:
    # P -> Q1 -> Q2 is P -> Q2 (the force moves along), and P -> Q -> P is the identity: the extra term is
    # linear in the lever, -G(F, r1) - G(F, r2 - r1) = -G(F, r2). Rounding only: 1e-12 of |K|.
    rng = np.random.default_rng(3)
    base, tips, k, t = random_legs(rng)
    p = np.array([0.0, 0.0, 0.5])
    kt = loaded_tangent(base, tips, p, k, t, np.array([0.0, 0.0, -500.0]), np.array([0.01, 0.02, 0.03]))
    force, r1, r2 = rng.normal(size=3) * 1e4, rng.normal(size=3) * 0.2, rng.normal(size=3) * 0.2
    scale = np.abs(kt).max()
    direct = move_tangent_stiffness(kt, r2, force)
    np.testing.assert_allclose(
        move_tangent_stiffness(move_tangent_stiffness(kt, r1, force), r2 - r1, force), direct, rtol=0, atol=1e-12 * scale
    )
    np.testing.assert_allclose(move_tangent_stiffness(direct, -r2, force), kt, rtol=0, atol=1e-12 * scale)
    # Without a force it is the congruence of the unloaded K.
    tt = twist_transport(r1)
    np.testing.assert_allclose(move_tangent_stiffness(kt, r1, np.zeros(3)), tt.T @ kt @ tt, rtol=0, atol=1e-12 * scale)


def test_the_moved_tangent_is_the_legs_tangent_about_the_other_point_and_frame_invariant() -> None:
    # For any leg forces t, K_e + K_g - G computed with the levers taken from Q (the weight's lever from Q too)
    # is the move of the one about P with F = sum t s - weight, the force the platform's restoring wrench
    # carries (the derivation in move_tangent_stiffness needs only that force, not the moments' balance).
    # Turning the base frame by a rotation S turns every vector, K -> blkdiag(S, S) K blkdiag(S, S)^T, on both
    # sides of the move. Rounding only: 1e-12 of |K|.
    rng = np.random.default_rng(5)
    base, tips, k, t = random_legs(rng)
    p, r = np.array([0.0, 0.0, 0.5]), np.array([0.05, -0.1, 0.15])
    weight, lever = np.array([0.0, 0.0, -800.0]), np.array([0.02, 0.01, -0.03])
    axes = (tips - base) / np.linalg.norm(tips - base, axis=1)[:, None]
    force = axes.T @ t - weight
    k_p = loaded_tangent(base, tips, p, k, t, weight, lever)
    k_q = loaded_tangent(base, tips, p + r, k, t, weight, lever - r)
    moved = move_tangent_stiffness(k_p, r, force)
    scale = np.abs(k_p).max()
    np.testing.assert_allclose(moved, k_q, rtol=0, atol=1e-12 * scale)
    plain = twist_transport(r).T @ k_p @ twist_transport(r)
    assert np.abs(plain - k_q).max() > 1e-6 * scale  # the plain congruence is off by [F]x [r]x
    s = rotation_vector_to_matrix(np.array([0.3, -0.5, 0.8]))
    big = np.kron(np.eye(2), s)
    turned = loaded_tangent(base @ s.T, tips @ s.T, s @ p, k, t, s @ weight, s @ lever)
    np.testing.assert_allclose(turned, big @ k_p @ big.T, rtol=0, atol=1e-12 * scale)
    np.testing.assert_allclose(move_tangent_stiffness(turned, s @ r, s @ force), big @ moved @ big.T, rtol=0, atol=1e-12 * scale)


def test_a_pure_force_at_the_other_point_leaves_its_tangent_symmetric() -> None:
    # A pure force at Q: the legs hold no moment about Q, so K_T about Q is symmetric (its skew part is -[M_Q]x / 2),
    # while about P the same load has the moment r x F and an asymmetric K_T. Rounding: 1e-12.
    cfg = parastiff.load("paper_6sps").at(CASES[0][1])
    force = np.array([2e4, -1e4, -5e4, 0.0, 0.0, 0.0])
    about_q = cfg.analyze_loaded(force, about=[0.05, 0.1, 0.2])
    assert about_q.tangent_asymmetry < 1e-12
    assert asymmetry(about_q.tangent_stiffness_commanded) < 1e-12
    r = cfg.reference([0.05, 0.1, 0.2]).offset
    about_p = cfg.analyze_loaded(np.concatenate([force[:3], np.cross(r, force[:3])]))
    assert about_p.tangent_asymmetry > 1e-8


def test_analyze_about_a_point_with_gravity_and_nonlinear_prints_json_and_text(capsys: pytest.CaptureFixture[str]) -> None:
    pose = ",".join(str(v) for v in CASES[0][1])
    wrench = ",".join(str(v) for v in WRENCH)
    args = ["analyze", "paper_6sps", "--pose", pose, "--wrench", wrench, "--about", "0.05,0.1,0.2", "--gravity", "--nonlinear"]
    assert main([*args, "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    loaded = parastiff.load("paper_6sps").at(CASES[0][1]).analyze_loaded(WRENCH, gravity=True, about=[0.05, 0.1, 0.2])
    np.testing.assert_allclose(out["tangent_stiffness"], loaded.tangent_stiffness, rtol=1e-12, atol=0)
    np.testing.assert_allclose(out["nonlinear_deflection"], loaded.nonlinear_deflection, rtol=1e-12, atol=0)
    assert out["about"]["platform_frame"] == [0.05, 0.1, 0.2]
    np.testing.assert_allclose(out["gravity"]["weight_wrench"], loaded.weight_wrenches[0], rtol=1e-12)  # type: ignore[index]
    assert main(args) == 0
    text = capsys.readouterr().out
    assert (
        "tangent stiffness K_T (SI, about that point" in text
        and "weight of platform and payload (F [N]; M [N m], about that point)" in text
    )
    # A link's name works too (the platform's own frame: the reference point, so the same K_T as without --about).
    assert main(["analyze", "paper_6sps", "--pose", pose, "--wrench", wrench, "--about", "platform", "--gravity", "--json"]) == 0
    linked = json.loads(capsys.readouterr().out)
    plain = parastiff.load("paper_6sps").at(CASES[0][1]).analyze_loaded(WRENCH, gravity=True)
    np.testing.assert_allclose(
        linked["tangent_stiffness"], plain.tangent_stiffness, rtol=0, atol=1e-9 * np.abs(plain.tangent_stiffness).max()
    )
