"""The closed-form reflected mass of legs axisymmetric about their line (modes/axisymmetric_legs.py): free spins and Cardans.

Which legs qualify, and the compiled frequencies with the closed form against the same kernel
with every leg by its chain (products of exponentials) and against the numpy path.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

import parastiff
from parastiff.modes.axisymmetric_legs import CLOSED_COLUMNS, closed_form_row
from parastiff.modes.batch import compiled_inputs
from parastiff.payload import Payload


def _workspace(mech: parastiff.Mechanism, count: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return mech.home_pose.as_vector() + rng.uniform(-1.0, 1.0, (count, 6)) * np.array([0.03, 0.03, 0.03, 0.08, 0.08, 0.08])


@pytest.mark.parametrize("name", ["paper_6sps", "hexapod_6ups", "spherical_3ups_3us", "machining_hexapod"])
def test_the_built_in_legs_qualify(name):
    # an S joint at the base (its spin idle) or a Cardan joint (two crossed axes, the second
    # across the leg, the cross without mass), and the cylinder and the piston, cylinders on the
    # leg's axis, beyond them; a constant-length US leg as well (its stretch virtual)
    inertia = parastiff.load(name).batch_inertia
    tables = inertia.kernel_tables
    assert tables is not None and tables[-1].shape == (len(inertia.legs), CLOSED_COLUMNS)
    assert (tables[-1][:, 0] == 1.0).all()
    spins = np.array([3 in leg.source for leg in inertia.legs])
    np.testing.assert_array_equal(tables[-1][:, 5] == 0.0, spins)  # the axial moment counts where no spin takes it


def test_a_leg_off_the_shape_takes_its_chain():
    inertia = parastiff.load("paper_6sps").batch_inertia
    leg, a, u, length = inertia.legs[0], inertia.base_points[0], inertia.home_directions[0], float(inertia.home_lengths[0])
    assert closed_form_row(leg, a, u, length) is not None
    massive = int(np.flatnonzero(leg.masses > 0)[0])
    lopsided = leg.inertias.copy()
    lopsided[massive] += 1e-6 * np.diag([1.0, 0.0, 0.0]) + 1e-6 * np.diag([0.0, 0.0, 1.0])  # no longer axisymmetric about u
    off_axis = leg.centres.copy()
    off_axis[massive] += 1e-6 * np.cross(u, [1.0, 0.0, 0.0]) / np.linalg.norm(np.cross(u, [1.0, 0.0, 0.0]))
    early = leg.masses.copy()
    early[0] = 0.5  # a body with mass before the spin turns with the base joint, not with the leg
    for changed in (replace(leg, inertias=lopsided), replace(leg, centres=off_axis), replace(leg, masses=early)):
        assert closed_form_row(changed, a, u, length) is None
    cardan = parastiff.load("hexapod_6ups").batch_inertia  # a Cardan leg: its cross with mass, or its second axis along the leg
    leg, a, u, length = cardan.legs[0], cardan.base_points[0], cardan.home_directions[0], float(cardan.home_lengths[0])
    assert closed_form_row(leg, a, u, length) is not None
    heavy_cross = leg.masses.copy()
    heavy_cross[0] = 0.2
    tilted = leg.axes.copy()
    tilted[1] = (tilted[1] + 1e-6 * u) / np.linalg.norm(tilted[1] + 1e-6 * u)
    for changed in (replace(leg, masses=heavy_cross), replace(leg, axes=tilted)):
        assert closed_form_row(changed, a, u, length) is None


@pytest.mark.parametrize(
    ("name", "payload"),
    [
        ("paper_6sps", None),
        ("paper_6sps", Payload(6.0, np.array([0.01, -0.02, 0.05]))),
        ("hexapod_6ups", Payload(6.0, np.array([0.01, -0.02, 0.05]))),
        ("spherical_3ups_3us", None),
    ],
)
def test_the_closed_form_is_the_chains_reflected_mass(name, payload):
    # the same legs by two codes in one kernel (the formula of the module against the products of
    # exponentials, the spin condensed): measured 1e-15, asserted 1e-12 of M_x's largest entry
    # and 1e-12 relative on omega^2; without the Cardan's axial term M_x moves by ~2e-5, so the
    # comparison sees it
    pytest.importorskip("numba")
    from parastiff.batch.kernels.compiled_modes import frequencies

    mech = parastiff.load(name)
    stiff = mech.analyze_many(_workspace(mech, 700, 11), np.zeros(6), stiffness=True)
    ok = np.asarray(stiff.status) == 0
    assert ok.sum() > 600
    poses, k = np.asarray(stiff.poses)[ok], np.asarray(stiff.stiffness_matrix)[ok]
    inputs = compiled_inputs(mech, poses, k, payload)
    closed = frequencies(inputs, len(poses))
    chains = frequencies(compiled_inputs(mech, poses, k, payload, closed_forms=False), len(poses))
    np.testing.assert_array_equal(closed[2], chains[2])
    assert not closed[2].any()
    scale = np.abs(chains[1]).max()
    np.testing.assert_allclose(closed[1], chains[1], rtol=0, atol=1e-12 * scale)
    np.testing.assert_allclose(closed[0], chains[0], rtol=1e-12)
    if name == "hexapod_6ups":  # its legs tilt across their first axes over this workspace
        at = 1 + len(mech.batch_inertia.kernel_tables)  # the closed forms: the last of the tables, after the poses and K
        untwisted = inputs[at].copy()
        untwisted[:, 5] = 0.0
        without = frequencies((*inputs[:at], untwisted, *inputs[at + 1 :]), len(poses))
        assert np.abs(without[1] - chains[1]).max() > 1e-6 * scale


def test_the_design_templates_sps_legs_qualify():
    # the built-in stewart_gough template with S joints at the base (the design benchmark's legs)
    from parastiff.synthesis import read_spec
    from parastiff.synthesis.candidates import CandidateCache

    spec = read_spec(
        {
            "template": "stewart_gough",
            "args": {"limb_types": "SPS,SPS,SPS,SPS,SPS,SPS"},
            "variables": {"height": [0.35, 0.5]},
            "workspace": {"poses": "home"},
            "objective": {"maximize": "f1"},
        }
    )
    mech = CandidateCache(spec).candidate({"height": 0.43}).mechanism
    tables = mech.batch_inertia.kernel_tables
    assert tables is not None and (tables[-1][:, 0] == 1.0).all()
    poses = _workspace(mech, 40, 12)
    compiled, reference = mech.frequencies_many(poses, backend="numba"), mech.frequencies_many(poses, backend="numpy")
    np.testing.assert_array_equal(compiled.status, reference.status)
    np.testing.assert_allclose(compiled.frequencies, reference.frequencies, rtol=1e-10)
