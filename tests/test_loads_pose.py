"""The loaded response: tangent stiffness against the exact equilibrium, its skew part, energy, gravity."""

from __future__ import annotations

import numpy as np
import pytest

import parastiff
from parastiff.loads.equilibrium import solve_equilibrium
from parastiff.loads.pose import analyze_loaded, gravity_loads, two_force_legs
from parastiff.loads.statics import solve_gravity_statics
from parastiff.payload import Payload
from parastiff.spatial import matrix_to_rotation_vector, skew
from tests.cases import EXPECTED_MOBILITY

LOADED_POSES = {
    "paper_6sps": [0.02, -0.01, 0.45, 0.05, -0.03, 0.1],
    "hexapod_6ups": [0.02, -0.01, 0.45, 0.05, -0.03, 0.1],
    "hexapod_6ups_hanging": [0.01, 0.02, 0.44, -0.04, 0.03, -0.05],
    "stewart_6_3": [0.01, 0.01, 0.45, 0.03, 0.02, 0.05],
    "stewart_3_3": [0.01, -0.01, 0.44, 0.02, 0.03, -0.04],
}
# A load of the order of a machining hexapod's rated load on a 60 mm rod: leg strains ~1e-4.
WRENCH = np.array([2e4, -1e4, -5e4, 800.0, 1500.0, -600.0])


def configuration(name: str):  # type: ignore[no-untyped-def]
    """The model at its loaded pose above, or at home for the models with fewer DOF or their own geometry."""
    mech = parastiff.load(name)
    return mech.at(LOADED_POSES[name]) if name in LOADED_POSES else mech.home()


def pose_of(name: str) -> list[float]:
    return LOADED_POSES[name]


def twist_between(a, b) -> np.ndarray:  # type: ignore[no-untyped-def]
    return np.concatenate([b.position - a.position, matrix_to_rotation_vector(b.rotation @ a.rotation.T)])


@pytest.mark.parametrize("name", sorted(EXPECTED_MOBILITY))
def test_tangent_stiffness_is_the_derivative_of_the_exact_equilibrium(name: str) -> None:
    # Central differences dD/dW of the exact equilibrium, steps 1 % of |W| (forces) and 0.1 %
    # (moments, per metre): the truncation error measured is ~5e-10 and rounding ~1e-11,
    # so K_T^-1 and the difference quotient agree to 1e-6 of the identity.
    cfg = configuration(name)
    legs = two_force_legs(cfg)
    rotation, position = cfg.pose.rotation, np.array(cfg.reference_point)
    at = solve_equilibrium(legs, rotation, position, WRENCH)
    fd = np.zeros((6, 6))
    for j in range(6):
        h = 1e-2 * np.linalg.norm(WRENCH) * (1.0 if j < 3 else 0.1)
        dw = np.zeros(6)
        dw[j] = h
        plus = solve_equilibrium(legs, rotation, position, WRENCH + dw)
        minus = solve_equilibrium(legs, rotation, position, WRENCH - dw)
        fd[:, j] = twist_between(minus, plus) / (2.0 * h)
    assert np.abs(fd @ at.tangent_stiffness - np.eye(6)).max() < 1e-6


def test_the_skew_part_of_the_tangent_stiffness_is_half_the_moment() -> None:
    # Module docstring of loads/tangent.py: skew(K_T) = [[0, 0], [0, -[M]x / 2]] at equilibrium,
    # M the applied moment about P; a sum of products of numbers ~1e9: 1e-9 of |M|.
    cfg = parastiff.load("paper_6sps").at(pose_of("paper_6sps"))
    at = solve_equilibrium(two_force_legs(cfg), cfg.pose.rotation, np.array(cfg.reference_point), WRENCH)
    skew_part = 0.5 * (at.tangent_stiffness - at.tangent_stiffness.T)
    expected = np.zeros((6, 6))
    expected[3:, 3:] = -0.5 * skew(WRENCH[3:])
    np.testing.assert_allclose(skew_part, expected, rtol=0, atol=1e-9 * np.abs(WRENCH[3:]).max())


def test_a_pure_force_at_the_reference_point_gives_a_symmetric_tangent_stiffness() -> None:
    cfg = parastiff.load("hexapod_6ups").at(pose_of("hexapod_6ups"))
    force = np.concatenate([WRENCH[:3], np.zeros(3)])
    result = analyze_loaded(cfg, force)
    # Relative rounding of a 6 x 6 sum of terms ~1e9: 1e-12.
    assert result.tangent_asymmetry < 1e-12
    assert analyze_loaded(cfg, WRENCH).tangent_asymmetry > 1e-9


def test_the_work_of_the_load_equals_the_strain_energy() -> None:
    # Proportional loading lambda W, lambda in [0, 1], 400 steps, midpoint rule on the
    # incremental twists: O(h^2) ~ 1e-6 of the work for a path this smooth.
    cfg = parastiff.load("paper_6sps").at(pose_of("paper_6sps"))
    legs = two_force_legs(cfg)
    rotation, position = cfg.pose.rotation, np.array(cfg.reference_point)
    steps = 400
    states = [solve_equilibrium(legs, rotation, position, WRENCH * (i / steps)) for i in range(steps + 1)]
    work = sum(WRENCH * ((i + 0.5) / steps) @ twist_between(states[i], states[i + 1]) for i in range(steps))
    final = states[-1]
    stretch = np.linalg.norm(legs.platform_points(final.rotation, final.position) - legs.base_points, axis=1) - legs.rest_lengths
    energy = float(0.5 * (stretch**2 / legs.compliances).sum())
    assert work == pytest.approx(energy, rel=1e-6)


def test_the_linear_deflection_is_close_to_the_exact_one_at_small_strain() -> None:
    cfg = parastiff.load("paper_6sps").at(pose_of("paper_6sps"))
    result = analyze_loaded(cfg, WRENCH)
    np.testing.assert_allclose(result.linear_deflection, cfg.analyze(WRENCH).deflection, rtol=0, atol=0)
    # Leg strains ~1e-4 here: K_g / K_e and the change of geometry are of that order.
    assert 1e-6 < result.linearity_error < 1e-2


def test_gravity_adds_its_load_stiffness_and_the_sag() -> None:
    # A heavy payload whose centre of mass is 0.2 m above P: its weight's moment turns with the
    # platform (G = [F]x [r]x), which K_T includes; FD of the exact equilibrium checks it.
    cfg = parastiff.load("paper_6sps").at(pose_of("paper_6sps"))
    payload = Payload(500.0, np.array([0.02, 0.01, 0.2]))
    result = analyze_loaded(cfg, WRENCH, gravity=True, payload=payload)
    static = solve_gravity_statics(cfg, payload=payload)
    np.testing.assert_allclose(result.forces_gravity, static.limb_tensions, rtol=0, atol=0)
    k = cfg.stiffness_matrix
    np.testing.assert_allclose(k @ result.sag, static.equivalent_wrench, rtol=0, atol=1e-9 * np.abs(static.equivalent_wrench).max())
    legs, loads = two_force_legs(cfg), gravity_loads(cfg, static)
    rotation, position = cfg.pose.rotation, np.array(cfg.reference_point)
    fd = np.zeros((6, 6))
    for j in range(6):
        h = 1e-2 * np.linalg.norm(WRENCH) * (1.0 if j < 3 else 0.1)
        dw = np.zeros(6)
        dw[j] = h
        plus = solve_equilibrium(legs, rotation, position, WRENCH + dw, loads)
        minus = solve_equilibrium(legs, rotation, position, WRENCH - dw, loads)
        fd[:, j] = twist_between(minus, plus) / (2.0 * h)
    assert np.abs(fd @ result.tangent_stiffness - np.eye(6)).max() < 1e-6
    without_gravity = analyze_loaded(cfg, WRENCH)
    assert np.abs(result.tangent_stiffness - without_gravity.tangent_stiffness).max() > 1.0  # N m/rad: the weight's moment is felt
