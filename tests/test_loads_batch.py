"""The loaded batch: closed-form statics with the legs' masses, K_T and the margins against the single-pose (Pinocchio) path."""

from __future__ import annotations

import dataclasses

import numpy as np
import pinocchio as pin
import pytest

import parastiff
from parastiff.batch.kernels.status import OK, UNREACHABLE
from parastiff.errors import InvalidInputError
from parastiff.loads.batch import analyze_many_loaded, loaded_geometry
from parastiff.loads.batch_arrays import UNSTABLE, LoadedGeometry
from parastiff.loads.pose import analyze_loaded
from parastiff.payload import Payload

pytest.importorskip("numba")

MODELS = [
    "paper_6sps",
    "hexapod_6ups",
    "hexapod_6ups_hanging",
    "stewart_6_3",
    "stewart_3_3",
    "mixed_5ups_1us",
    "machining_hexapod",
    "spherical_3ups_3us",
]
WRENCH = np.array([2e4, -1e4, -5e4, 800.0, 1500.0, -600.0])
PAYLOAD = Payload(20.0, np.array([0.01, 0.02, 0.05]), np.diag([0.3, 0.4, 0.5]))
OFFSETS = np.array([[0.0, 0.0, 0.0, 0.0, 0.0, 0.0], [0.01, -0.01, 0.01, 0.03, -0.02, 0.04], [-0.02, 0.015, -0.01, -0.04, 0.03, -0.05]])


def relative(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.abs(a - b).max() / np.abs(b).max())


@pytest.mark.parametrize("name", MODELS)
def test_the_batch_agrees_with_the_single_pose_path(name: str) -> None:
    # The same formulas; the statics by two routes (closed form here, Pinocchio's closures there):
    # measured 1e-13 at worst, asserted 1e-10 (the task's bound).
    mech = parastiff.load(name)
    res = analyze_many_loaded(mech, mech.home_pose.as_vector() + OFFSETS, WRENCH, gravity=True, payload=PAYLOAD, stiffness=True)
    assert (res.status == OK).all()
    for p in range(len(res)):
        one = analyze_loaded(mech.at(res.poses[p]), WRENCH, gravity=True, payload=PAYLOAD)
        assert relative(res.forces[p], one.forces_total) < 1e-10
        assert relative(res.tangent_stiffness[p], one.tangent_stiffness_commanded) < 1e-10
        expected = np.array([np.nan if lim.safety_factor is None else lim.safety_factor for lim in one.limits])
        np.testing.assert_allclose(res.safety_factors[p], expected, rtol=1e-10, atol=0)
        assert res.safety_factor[p] == pytest.approx(one.safety_factor, rel=1e-10)


@pytest.mark.parametrize("name", ["paper_6sps", "hexapod_6ups_hanging", "spherical_3ups_3us"])
def test_gravity_alone_through_the_legs_masses(name: str) -> None:
    # No external wrench: only the legs' own weight and the platform's; the closed-form leg
    # shares mu = (q + m L) / L against Pinocchio's closures (1e-10 of the largest force).
    mech = parastiff.load(name)
    poses = mech.home_pose.as_vector() + OFFSETS
    res = analyze_many_loaded(mech, poses, np.zeros(6), gravity=[1.0, -2.0, -9.5], stiffness=True)
    for p in range(len(res)):
        one = analyze_loaded(mech.at(res.poses[p]), np.zeros(6), gravity=[1.0, -2.0, -9.5])
        assert relative(res.forces[p], one.forces_gravity) < 1e-10
        assert relative(res.deflection[p], one.sag) < 1e-9  # K^-1 W_g of two assemblies of K


def test_weightless_and_unreachable_poses() -> None:
    mech = parastiff.load("paper_6sps")
    poses = np.vstack([mech.home_pose.as_vector(), [0.0, 0.0, 0.9, 0.0, 0.0, 0.0]])
    res = analyze_many_loaded(mech, poses, WRENCH, gravity=None, stiffness=True)
    assert res.status.tolist() == [OK, UNREACHABLE]
    assert np.isnan(res.tangent_stiffness[1]).all() and np.isnan(res.safety_factors[1]).all()
    one = analyze_loaded(mech.home(), WRENCH)
    assert relative(res.forces[0], one.forces_external) < 1e-10


def test_a_load_past_the_limit_point_is_unstable_not_a_number() -> None:
    # A compression of the order of E A (far past yield, a geometric statement): the geometric
    # stiffness -|t|/L cancels the elastic E A/L sideways and K_T's symmetric part loses definiteness.
    mech = parastiff.load("paper_6sps")
    res = analyze_many_loaded(mech, mech.home_pose.as_vector()[None], [0.0, 0.0, -5e10, 0.0, 0.0, 0.0], gravity=None, stiffness=True)
    assert res.status[0] == UNSTABLE and res.over_limit[0]


def test_a_leg_link_off_its_axis_is_refused() -> None:
    mech = parastiff.load("hexapod_6ups")
    rod = mech.model.getJointId("leg2_p")
    mech.model.inertias[rod] = pin.Inertia(1.0, np.array([0.05, 0.0, 0.1]), np.eye(3) * 1e-3)
    with pytest.raises(InvalidInputError, match="limb leg2 has its centre of mass off the leg axis"):
        loaded_geometry(mech)


def test_nan_poses_are_refused_with_their_row() -> None:
    mech = parastiff.load("paper_6sps")
    poses = np.tile(mech.home_pose.as_vector(), (3, 1))
    poses[2, 4] = np.inf
    with pytest.raises(InvalidInputError, match="row 2"):
        analyze_many_loaded(mech, poses, stiffness=True)


def test_without_the_tangent_stiffness_the_rest_is_the_same() -> None:
    # K_T left out: the same kernel, the same arithmetic for the rest (bit for bit).
    mech = parastiff.load("machining_hexapod")
    poses = mech.home_pose.as_vector() + OFFSETS
    full = analyze_many_loaded(mech, poses, WRENCH, payload=PAYLOAD, stiffness=True)
    lean = analyze_many_loaded(mech, poses, WRENCH, payload=PAYLOAD, stiffness=False)
    assert lean.tangent_stiffness is None
    for name in ("status", "forces", "safety_factors", "deflection"):
        np.testing.assert_array_equal(getattr(lean, name), getattr(full, name))


def _split_first_leg(loaded: LoadedGeometry) -> LoadedGeometry:
    """Leg 0 as two legs in parallel, each of half its stiffness, mass, strength and buckling load (7 legs)."""

    def twice(values: np.ndarray, half: bool = False) -> np.ndarray:
        out = np.concatenate([values, values[:1]])
        if half:
            out[0], out[-1] = 0.5 * out[0], 0.5 * out[-1]
        return out

    g = loaded.geometry
    factors = twice(g.factors)
    factors[[0, -1], 0] *= 0.5  # k = n / (a + b L): n halved
    geometry = dataclasses.replace(
        g,
        base_points=twice(g.base_points),
        platform_points=twice(g.platform_points),
        factors=factors,
        min_length=twice(g.min_length),
        max_length=twice(g.max_length),
        fixed_length=twice(g.fixed_length),
        segment_floor=None if g.segment_floor is None else twice(g.segment_floor),
        limb_names=(*g.limb_names, "split") if g.limb_names else (),
        joint_ranges=None,  # the poses are near home: within every joint's range
    )
    return dataclasses.replace(
        loaded,
        geometry=geometry,
        leg_first_moment=twice(loaded.leg_first_moment, half=True),
        leg_mass=twice(loaded.leg_mass, half=True),
        buckling=twice(loaded.buckling, half=True),
        buckling_low=twice(loaded.buckling_low),
        buckling_high=twice(loaded.buckling_high),
        yield_forces=twice(loaded.yield_forces, half=True),
    )


def test_an_odd_number_of_legs() -> None:
    # The kernel takes the legs in pairs and an odd one alone: leg 0 split into two halves in
    # parallel carries the same loads (half the force each, the same safety factor). The same
    # sums in another order: measured 6e-16 of the largest entry (8e-15 on the safety factors), asserted 1e-12.
    mech = parastiff.load("machining_hexapod")
    loaded = loaded_geometry(mech, payload=PAYLOAD)
    poses = mech.home_pose.as_vector() + OFFSETS
    six = analyze_many_loaded(loaded, poses, WRENCH, stiffness=True)
    seven = analyze_many_loaded(_split_first_leg(loaded), poses, WRENCH, stiffness=True)
    assert (six.status == OK).all() and (seven.status == OK).all()
    assert relative(seven.tangent_stiffness, six.tangent_stiffness) < 1e-12
    assert relative(seven.deflection, six.deflection) < 1e-12
    assert relative(seven.forces[:, :6] + np.c_[seven.forces[:, 6], np.zeros((3, 5))], six.forces) < 1e-12
    np.testing.assert_allclose(seven.safety_factors[:, [0, 6]], six.safety_factors[:, [0, 0]], rtol=1e-12, atol=0)
    np.testing.assert_allclose(seven.safety_factors[:, 1:6], six.safety_factors[:, 1:6], rtol=1e-12, atol=0)


def test_the_mechanism_offers_the_loaded_batch_and_its_ok_mask() -> None:
    # Mechanism.analyze_many_loaded is the function on the same inputs: the same numbers, bit for bit
    # (one kernel, one process); ok is status 0, as StiffnessBatchResult.ok.
    mech = parastiff.load("paper_6sps")
    poses = np.vstack([mech.home_pose.as_vector() + OFFSETS, [0.0, 0.0, 0.9, 0.0, 0.0, 0.0]])
    by_method = mech.analyze_many_loaded(poses, WRENCH, gravity=True, payload=PAYLOAD, stiffness=True)
    by_function = analyze_many_loaded(mech, poses, WRENCH, gravity=True, payload=PAYLOAD, stiffness=True)
    np.testing.assert_array_equal(by_method.forces, by_function.forces)
    assert by_method.ok.tolist() == [True, True, True, False] and (by_method.ok == (by_method.status == OK)).all()
