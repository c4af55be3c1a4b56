"""Wrench systems computed numerically from Pinocchio Jacobians."""

from __future__ import annotations

import numpy as np
import pytest

from parastiff.spatial import line_wrench

from .cases import EXPECTED_MOBILITY, POSES


@pytest.mark.parametrize("name", list(POSES))
def test_us_ups_wrench_is_the_leg_line(all_mechs, name):
    # The null space of the joint twists, normalised, must be (s; b x s) to
    # rounding: twists are O(1), SVD errors O(1e-16), so 1e-12 absolute.
    mech = all_mechs[name]
    for pose in POSES[name] + [mech.home_pose.as_vector()]:
        cfg = mech.at(pose)
        p = cfg.reference_point
        for limb, kin in zip(mech.limbs, cfg.limbs, strict=True):
            s = (kin.platform_point - kin.base_point) / kin.length
            expected = line_wrench(s, kin.platform_point - p)
            system = kin.wrench_system
            assert system.shape == (6, 1), limb.name
            assert np.abs(system[:, 0] - expected).max() < 1e-12, limb.name
            if limb.actuated:
                assert kin.constraint_wrenches.shape[1] == 0 and kin.actuation_wrenches.shape[1] == 1
            else:
                assert kin.constraint_wrenches.shape[1] == 1 and kin.actuation_wrenches.shape[1] == 0
            # reciprocity: no work on the passive twists; work on the actuated one
            twists = kin.twists
            if limb.actuated:
                k = list(limb.joint_ids).index(limb.actuated_joint_id)
                assert abs(float(system[:, 0] @ twists[:, k])) == pytest.approx(1.0, rel=1e-12)
                twists = np.delete(twists, k, axis=1)
            assert np.abs(system.T @ twists).max() < 1e-12


@pytest.mark.parametrize("name", list(EXPECTED_MOBILITY))
def test_mobility(all_mechs, name):
    assert all_mechs[name].mobility == EXPECTED_MOBILITY[name]
