"""FE (OpenSeesPy) against the analytic model: with a rigid platform and ideal joints they must agree.

Tolerance AGREE = 1e-9 relative: both solve the same linear problem (two-force rods on
a rigid body), so the only difference is rounding in two different solvers; what we
measure is ~1e-12 at worst (a component ten times smaller than the vector's norm).
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

import parastiff
from parastiff.conventions import POSE_COORDINATES
from parastiff.model.paper import TABLE2
from parastiff.stiffness import analyze_limb_sets

AGREE = 1e-9
MODELS = sorted((Path(__file__).resolve().parents[1] / "models").glob("*.urdf"))


@pytest.mark.parametrize("case", TABLE2, ids=lambda c: f"pose{c.number}")
@pytest.mark.parametrize("variant", [{}, {"element": "truss"}, {"elements_per_limb": 3}], ids=["beam", "truss", "beam3"])
def test_paper_poses_agree(fe, paper_mech, case, variant):
    cfg = paper_mech.at(case.pose)
    check = fe.compare(cfg, case.wrench, fe.FEOptions(**variant))
    assert check.max_deflection_error < AGREE, check.as_dict()
    assert check.max_force_error < AGREE, check.as_dict()
    # the compared numbers are not trivially zero
    assert np.linalg.norm(check.fe_deflection[:3]) > 1e-10
    assert np.abs(check.fe_forces).max() > 0.1


def _random_poses(mech, rng, count):
    """``count`` reachable random poses near home (at most 20 draws each).

    For fewer than 6 DOF the first 6 - mobility coordinates are left to be solved;
    a draw whose solved coordinates cannot keep the fixed-length limbs' lengths
    is unreachable and drawn again.
    """
    home = mech.home_pose.as_vector()
    solved = 6 - mech.mobility
    found = 0
    for _ in range(20 * count):
        pose = home + np.concatenate([rng.uniform(-0.03, 0.03, 3), rng.uniform(-0.2, 0.2, 3)])
        request = pose if solved == 0 else dict(zip(POSE_COORDINATES[solved:], pose[solved:], strict=True))
        try:
            mech.at(request)
        except parastiff.UnreachablePoseError:
            continue
        yield request
        found += 1
        if found == count:
            return
    raise AssertionError(f"fewer than {count} reachable poses drawn for {mech.name}")


@pytest.mark.parametrize("path", MODELS, ids=lambda p: p.stem)
def test_random_poses_of_every_model_agree(fe, path):
    mech = parastiff.load(path)
    rng = np.random.default_rng(4)
    for pose in _random_poses(mech, rng, 3):
        cfg = mech.at(pose)
        wrench = rng.normal(size=6) * np.array([100, 100, 100, 10, 10, 10])
        # a truss cannot carry a flexure leg's moments (the FE model refuses it; tests/test_fe_flexure.py)
        # the element kind is that of ideal legs; offset Cardans are built their own way (tests/test_fe_general_legs.py)
        for element in fe.ELEMENT_KINDS if not any(limb.flexure for limb in mech.limbs) else ("beam",):
            check = fe.compare(cfg, wrench, fe.FEOptions(element=element))
            assert check.max_error < AGREE, (path.stem, pose, element, check.as_dict())


def test_wrong_analytic_input_is_caught(fe, paper_mech):
    """The home leg length used for C_i = L/EA at a tilted pose: the check must fail."""
    case = TABLE2[3]  # pose 4, tilted by pi/9 about x and y
    cfg = paper_mech.at(case.pose)

    def home_compliance(index):
        limb = paper_mech.limbs[index]
        return limb.home_length / (limb.rod.young * limb.rod.area)

    wrong_sets = [dataclasses.replace(s, compliances=np.array([[[home_compliance(i)]] for i in s.indices])) for s in cfg.limb_sets]
    wrong = analyze_limb_sets(wrong_sets, case.wrench, paper_mech.characteristic_length)
    check = fe.compare(cfg, case.wrench, analytic=wrong)
    lengths = cfg.limb_lengths()
    home = np.array([limb.home_length for limb in paper_mech.limbs])
    assert np.abs(lengths / home - 1).max() > 0.05  # the legs really differ from home at this pose
    assert not check.agrees(AGREE)
    assert check.max_deflection_error > 1e-3
    # and the same comparison with the right input passes
    assert fe.compare(cfg, case.wrench).agrees(AGREE)


def test_wrong_reference_point_is_caught(fe, paper_mech):
    """A deflection read about the base origin instead of the platform point differs."""
    case = TABLE2[2]
    cfg = paper_mech.at(case.pose)
    right = cfg.analyze(case.wrench)
    check = fe.compare(cfg, case.wrench)
    p = cfg.reference_point
    moved = right.deflection.copy()
    moved[:3] = right.deflection[:3] + np.cross(right.deflection[3:], -p)
    assert check.agrees(AGREE)
    errors, _ = fe.relative_errors(moved, check.fe_deflection, (1, 1, 1, 0.15, 0.15, 0.15))
    assert errors.max() > 1e-2
