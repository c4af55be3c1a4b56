"""Finite-difference checks of the limb Jacobians and of the deflection D."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from parastiff.spatial import Pose, rotation_vector_to_matrix

from .test_stiffness_layer import POSES


@pytest.mark.parametrize("name", list(POSES))
def test_limb_jacobian_matches_finite_differences(all_mechs, name):
    # Central differences with h = 1e-6 rad/m have truncation error ~h^2 = 1e-12
    # and rounding ~1e-16/h = 1e-10: agreement to 1e-8 shows the Jacobian is right.
    mech = all_mechs[name]
    cfg = mech.at(POSES[name][0])
    model = mech.model
    data = model.createData()
    h = 1e-6
    p0 = cfg.reference_point
    for limb in mech.limbs:
        jac = cfg.limb_jacobian(limb)
        for k, j in enumerate(limb.joint_ids):
            dv = np.zeros(model.nv)
            dv[model.joints[j].idx_v] = h
            ends = []
            for sign in (1, -1):
                q = pin.integrate(model, cfg.q, sign * dv)
                pin.framesForwardKinematics(model, data, q)
                ends.append(data.oMf[limb.end_frame_id].copy())
            v_b = (ends[0].translation - ends[1].translation) / (2 * h)
            w = pin.log3(ends[0].rotation @ ends[1].rotation.T) / (2 * h)
            b = cfg.limbs[mech.limbs.index(limb)].platform_point
            v_p = v_b + np.cross(w, p0 - b)  # move the reference point to P
            assert np.abs(jac[:3, k] - v_p).max() < 1e-8
            assert np.abs(jac[3:, k] - w).max() < 1e-8


# Full poses moved by D: only for 6-DOF mechanisms (D elongates fixed-length limbs, whose pose then is inconsistent)
@pytest.mark.parametrize("name", [n for n in POSES if n not in ("spherical_3ups_3us", "mixed_5ups_1us")])
def test_deflection_gives_leg_elongations_c_f(all_mechs, name):
    # Move the pose by +D and -D: each leg lengthens by C_i f_i to first order, and
    # the central difference cancels the second-order term, leaving ~|D|^2 relative
    # (|D| ~ 1e-6): 1e-8 relative shows D and the limb forces belong together.
    mech = all_mechs[name]
    cfg = mech.at(POSES[name][0])
    res = cfg.analyze([20.0, -10.0, -300.0, 4.0, 6.0, -3.0])
    d = res.deflection
    pose = cfg.pose
    lengths = []
    for sign in (1.0, -1.0):
        moved = Pose.from_matrix(rotation_vector_to_matrix(sign * d[3:]) @ pose.rotation, pose.translation + sign * d[:3])
        lengths.append(mech.at(moved).limb_lengths())
    elongation = (lengths[0] - lengths[1]) / 2
    expected = np.array([limb.compliance[0, 0] * limb.force for limb in res.limbs])
    assert np.abs(elongation - expected).max() < 1e-8 * np.abs(expected).max()


def test_spherical_mechanism_deflection_under_moment(all_mechs):
    # The 3-DOF spherical mechanism: a pure moment about C turns the platform and
    # loads the UPS legs; the translation comes only from the US legs' compliance.
    mech = all_mechs["spherical_3ups_3us"]
    cfg = mech.at({"roll": 0.1, "pitch": -0.15, "yaw": 0.2})
    res = cfg.analyze([0, 0, 0, 1, 0, 0])
    assert np.linalg.norm(res.deflection[3:]) > 0
    for limb in res.limbs:
        assert np.isfinite(limb.force)
