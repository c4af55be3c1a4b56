"""Gravity statics of the closed loops (Pinocchio) against the stiffness layer's limb forces and by hand."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import parastiff
from parastiff.errors import EquilibriumError, InvalidInputError
from parastiff.loads.statics import _least_energy, solve_gravity_statics
from parastiff.payload import Payload
from tests.statics_by_hand import symmetric_home_statics

POSES = [
    [0.0, 0.0, 0.43, 0.0, 0.0, 0.0],
    [0.03, -0.02, 0.45, 0.05, -0.04, 0.1],
]


def weightless(mech: parastiff.Mechanism) -> parastiff.Mechanism:
    """The mechanism with every body's mass taken away (the built-in models give every drawn part its steel)."""
    for joint in range(1, mech.model.njoints):
        mech.model.inertias[joint] = pin.Inertia.Zero()
    return mech


def weight_wrench(cfg, payload: Payload, gravity: np.ndarray) -> np.ndarray:  # type: ignore[no-untyped-def]
    """The payload's weight about the reference point, composed here from the platform frame's placement."""
    placement = cfg.frame_placement("platform")
    centre = placement.rotation @ payload.centre_of_mass + placement.translation
    force = payload.mass * gravity
    return np.concatenate([force, np.cross(centre - cfg.reference_point, force)])


@pytest.mark.parametrize("name", ["paper_6sps", "hexapod_6ups", "stewart_6_3", "hexapod_6ups_hanging"])
@pytest.mark.parametrize("pose", POSES)
def test_a_payload_on_massless_legs_loads_them_as_the_stiffness_model_says(name: str, pose: list[float]) -> None:
    # Massless legs are two-force members: rigid statics gives t = J^-1 W, the limb forces
    # of the stiffness layer for the weight wrench. Two solves of 6 x 6 systems: 1e-9 relative.
    mech = weightless(parastiff.load(name))
    cfg = mech.at(pose)
    payload = Payload(12.0, np.array([0.02, -0.01, 0.05]), np.diag([0.2, 0.3, 0.4]))
    load = solve_gravity_statics(cfg, payload=payload)
    wrench = weight_wrench(cfg, payload, np.array([0.0, 0.0, -9.81]))
    expected = cfg.analyze(wrench).forces
    assert load.statically_determinate
    np.testing.assert_allclose(load.weight_wrench, wrench, rtol=0, atol=1e-12 * np.abs(wrench).max())
    np.testing.assert_allclose(load.limb_tensions, expected, rtol=0, atol=1e-9 * np.abs(expected).max())
    np.testing.assert_allclose(load.actuator_forces, expected, rtol=0, atol=1e-9 * np.abs(expected).max())
    np.testing.assert_allclose(load.equivalent_wrench, wrench, rtol=0, atol=1e-9 * np.abs(wrench).max())
    assert np.abs(load.transverse_reactions).max() < 1e-9 * np.abs(expected).max()
    assert load.moving_mass == pytest.approx(12.0, abs=1e-12)


def test_the_spherical_model_with_us_limbs() -> None:
    # Its 18 closure rows have rank 18 at the home pose (measured), so rigid statics decides
    # the split; it must be the stiffness model's, US limbs included.
    mech = weightless(parastiff.load("spherical_3ups_3us"))
    cfg = mech.home()
    payload = Payload(5.0, np.array([0.03, 0.01, 0.02]))
    load = solve_gravity_statics(cfg, payload=payload)
    expected = cfg.analyze(weight_wrench(cfg, payload, np.array([0.0, 0.0, -9.81]))).forces
    assert load.statically_determinate
    assert np.isnan(load.actuator_forces[0]) and mech.limbs[0].type == "US"
    np.testing.assert_allclose(load.limb_tensions, expected, rtol=0, atol=1e-9 * np.abs(expected).max())


def test_the_elastic_split_of_an_indeterminate_load_is_menabreas() -> None:
    # Two springs in parallel holding P: t1 + t2 = P leaves one force open; least
    # complementary energy gives t1 = P c2 / (c1 + c2), by hand.
    load, c1, c2 = 100.0, 2e-8, 6e-8
    system = np.array([[1.0, 1.0]])  # unknowns x = (t1, t2)
    particular = np.linalg.lstsq(system, [load], rcond=None)[0]
    null_space = np.array([[1.0], [-1.0]]) / np.sqrt(2.0)
    x = _least_energy(particular, null_space, np.eye(2), np.zeros(2), np.array([c1, c2]))
    np.testing.assert_allclose(x, [load * c2 / (c1 + c2), load * c1 / (c1 + c2)], rtol=1e-14)


def test_any_gravity_vector_scales_the_load() -> None:
    cfg = weightless(parastiff.load("paper_6sps")).at(POSES[1])
    payload = Payload(3.0)
    down = solve_gravity_statics(cfg, payload=payload)
    sideways = solve_gravity_statics(cfg, gravity=[9.81, 0.0, 0.0], payload=payload)
    expected = cfg.analyze(weight_wrench(cfg, payload, np.array([9.81, 0.0, 0.0]))).forces
    np.testing.assert_allclose(sideways.limb_tensions, expected, rtol=0, atol=1e-9 * np.abs(expected).max())
    assert not np.allclose(down.limb_tensions, sideways.limb_tensions)


def test_a_leg_whose_centre_of_mass_is_off_its_spin_axis_has_no_equilibrium() -> None:
    # An SPS leg spins freely about its own axis: a weight off that axis drives the spin.
    mech = parastiff.load("paper_6sps")
    rod = mech.model.getJointId("leg1_p")
    mech.model.inertias[rod] = pin.Inertia(1.0, np.array([0.05, 0.0, 0.0]), np.eye(3) * 1e-3)
    with pytest.raises(EquilibriumError, match="no static equilibrium with the actuators locked"):
        solve_gravity_statics(mech.at(POSES[1]))


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("1,2,3", "--payload takes 4 or 10 numbers"),
        ("0,0,0,0", "payload mass must be a positive finite number"),
        ("1,0,0,nan", "--payload must be finite numbers"),
        ("1,0,0,x", "--payload must be numbers"),
        ("1,0,0,0,1,1,3,0,0,0", "payload inertia is not physical"),
        ("1,0,0,0,-1,1,1,0,0,0", "payload inertia is not physical"),
    ],
)
def test_bad_payloads_are_refused(text: str, message: str) -> None:
    with pytest.raises(InvalidInputError, match=message):
        Payload.parse(text)


def test_payload_text_round_trip() -> None:
    p = Payload.parse("2.5, 0.1, 0, -0.2, 0.3, 0.4, 0.5, 0.01, 0.02, 0.03")
    assert p.mass == 2.5
    np.testing.assert_array_equal(p.centre_of_mass, [0.1, 0.0, -0.2])
    np.testing.assert_array_equal(p.inertia, [[0.3, 0.01, 0.02], [0.01, 0.4, 0.03], [0.02, 0.03, 0.5]])


@pytest.mark.parametrize("name", ["paper_6sps", "hexapod_6ups"])
def test_the_weight_of_platform_and_legs_at_a_symmetric_pose_matches_statics_by_hand(name: str) -> None:
    # tests/statics_by_hand.py derives each leg's tension, actuator force and transverse reaction
    # at the home pose of a symmetric hexapod from the URDF's masses. Two solves: 1e-9.
    mech = parastiff.load(name)
    hand = symmetric_home_statics(mech)
    load = solve_gravity_statics(mech.home())
    assert load.moving_mass == pytest.approx(hand.moving_mass, rel=1e-12)
    np.testing.assert_allclose(load.limb_tensions, hand.tension, rtol=1e-9)
    np.testing.assert_allclose(load.actuator_forces, hand.actuator, rtol=1e-9)
    np.testing.assert_allclose(load.transverse_reactions, hand.transverse, rtol=1e-9)


def test_the_hanging_layout_carries_the_same_weight_as_the_floating_one() -> None:
    # The same machine (hexapod_6ups and its hanging twin share every joint and body): the
    # carrier limb's reaction comes from the platform body's balance instead of a closure.
    # Two different trees and solves: 1e-11 of the largest force.
    pose = [0.02, -0.01, 0.45, 0.05, -0.03, 0.1]
    payload = Payload(7.0, np.array([0.01, 0.02, 0.03]))
    floating = solve_gravity_statics(parastiff.load("hexapod_6ups").at(pose), payload=payload)
    hanging = solve_gravity_statics(parastiff.load("hexapod_6ups_hanging").at(pose), payload=payload)
    scale = np.abs(floating.limb_tensions).max()
    np.testing.assert_allclose(hanging.limb_tensions, floating.limb_tensions, rtol=0, atol=1e-11 * scale)
    np.testing.assert_allclose(hanging.actuator_forces, floating.actuator_forces, rtol=0, atol=1e-11 * scale)
    np.testing.assert_allclose(hanging.joint_reactions, floating.joint_reactions, rtol=0, atol=1e-11 * scale)
    assert hanging.moving_mass == pytest.approx(floating.moving_mass, rel=1e-14)
