"""The closed-form reflected mass of legs axisymmetric about their line (modes/axisymmetric_legs.py).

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


def test_the_6sps_legs_qualify_and_the_6ups_ones_do_not():
    # an S joint at the base: its spin is idle and the cylinder and the piston, cylinders on the
    # leg's axis, sit beyond it; a U joint at the base turns the leg about its axis as it tilts
    sps = parastiff.load("paper_6sps").batch_inertia.kernel_tables
    ups = parastiff.load("hexapod_6ups").batch_inertia.kernel_tables
    assert sps is not None and ups is not None
    assert sps[-1].shape == (6, CLOSED_COLUMNS) and (sps[-1][:, 0] == 1.0).all()
    assert (ups[-1] == 0.0).all()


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


@pytest.mark.parametrize("payload", [None, Payload(6.0, np.array([0.01, -0.02, 0.05]))])
def test_the_closed_form_is_the_chains_reflected_mass(payload):
    # the same legs by two codes in one kernel (the formula of the module against the products of
    # exponentials with the spin condensed): measured 1e-15, asserted 1e-12 of M_x's largest entry
    # and 1e-12 relative on omega^2
    pytest.importorskip("numba")
    from parastiff.batch.kernels.compiled_modes import frequencies

    mech = parastiff.load("paper_6sps")
    stiff = mech.analyze_many(_workspace(mech, 700, 11), np.zeros(6), stiffness=True)
    assert (np.asarray(stiff.status) == 0).all()
    closed = frequencies(compiled_inputs(mech, stiff.poses, stiff.stiffness_matrix, payload), 700)
    chains = frequencies(compiled_inputs(mech, stiff.poses, stiff.stiffness_matrix, payload, closed_forms=False), 700)
    np.testing.assert_array_equal(closed[2], chains[2])
    assert not closed[2].any()
    np.testing.assert_allclose(closed[1], chains[1], rtol=0, atol=1e-12 * np.abs(chains[1]).max())
    np.testing.assert_allclose(closed[0], chains[0], rtol=1e-12)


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
