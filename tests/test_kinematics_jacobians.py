"""Finite-difference checks of the limb Jacobians and of the deflection D."""

from __future__ import annotations

import dataclasses

import numpy as np
import pinocchio as pin
import pytest

from parastiff.spatial import Pose, rotation_vector_to_matrix
from parastiff.stiffness import analyze_limb_sets

from .cases import POSES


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
    # eq. 8, J_i^T D = C_i f_i, along the leg's line wrench $_i = J_i c_i (J_i = $_i for a two-force leg;
    # a flexure leg's J_i, 6 x n_i, holds $_i in its span): dL_i = $_i^T D = c_i^T C_i f_i
    systems = {index: s.wrench_systems[g] for s in cfg.limb_sets for g, index in enumerate(s.indices)}
    expected = []
    for i, limb in enumerate(res.limbs):
        axis = (limb.platform_point - limb.base_point) / limb.length
        line = np.concatenate([axis, np.cross(limb.platform_point - cfg.reference_point, axis)])
        c, *_ = np.linalg.lstsq(systems[i], line, rcond=None)
        assert np.abs(systems[i] @ c - line).max() < 1e-12  # the line wrench is one of the leg's wrenches
        expected.append(c @ limb.compliance @ limb.wrench_magnitudes)
    expected = np.array(expected)
    assert np.abs(elongation - expected).max() < 1e-8 * np.abs(expected).max()


def test_spherical_mechanism_deflection_under_moment(all_mechs):
    # The 3-DOF spherical mechanism: the US legs meet at the centre C (the reference
    # point), so their line wrenches have no moment about C. A pure moment M about C
    # is then held by the UPS legs alone, the US legs take the UPS legs' net force,
    # every force is statically determined, and the translation comes only from the
    # US legs' compliance: it scales with it and ignores the UPS legs'. Identities of
    # eqs. (8)-(13) in double precision with cond(K) ~ 1e2: 1e-10 relative.
    mech = all_mechs["spherical_3ups_3us"]
    cfg = mech.at({"roll": 0.1, "pitch": -0.15, "yaw": 0.2})
    moment = np.array([0.0, 0.0, 0.0, 1.0, 0.0, 0.0])
    res = cfg.analyze(moment)
    wrenches = [kin.wrench_system[:, 0] for kin in cfg.limbs]
    ups = [i for i, limb in enumerate(mech.limbs) if limb.type == "UPS"]
    us = [i for i, limb in enumerate(mech.limbs) if limb.type == "US"]
    for i in us:
        assert np.abs(wrenches[i][3:]).max() < 1e-12  # a US line passes through C
    held = sum(res.limbs[i].force * wrenches[i] for i in ups)
    assert np.abs(held[3:] - moment[3:]).max() < 1e-10
    assert np.abs(sum(res.limbs[i].force * wrenches[i] for i in range(6))[:3]).max() < 1e-10

    def scaled(factor_us, factor_ups):
        sets = []
        for s in cfg.limb_sets:
            factors = np.array([factor_us if mech.limbs[i].type == "US" else factor_ups for i in s.indices])
            sets.append(dataclasses.replace(s, compliances=s.compliances * factors[:, None, None]))
        return analyze_limb_sets(sets, moment, mech.characteristic_length)

    translation = res.deflection[:3]
    assert np.linalg.norm(translation) > 0
    doubled_us, doubled_ups = scaled(2.0, 1.0), scaled(1.0, 2.0)
    assert np.abs(doubled_us.deflection[:3] - 2.0 * translation).max() < 1e-10 * np.abs(translation).max()
    assert np.abs(doubled_ups.deflection[:3] - translation).max() < 1e-10 * np.abs(translation).max()
    forces = np.array([limb.force for limb in res.limbs])
    for other in (doubled_us, doubled_ups):
        assert np.abs(np.array([limb.force for limb in other.limbs]) - forces).max() < 1e-10 * np.abs(forces).max()
