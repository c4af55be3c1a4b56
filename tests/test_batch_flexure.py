"""The batched path on legs with flexure joints (batch/flexure.py, batch/kernels/compiled_flexure.py) against the single-pose path."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import parastiff
from parastiff.batch.kernels import status
from parastiff.errors import InvalidInputError
from parastiff.stiffness.legs import JointCompliance, LegModel, Segment, Spring

from .conftest import require_module

STEEL, STEEL_G = 2.1e11, 8.0e10
AGREEMENT = 1e-10
"""Both paths are exact (the same Euler-Bernoulli legs, rounding only): the single-pose path
by J^T C_tip J in a basis aligned with the leg, the batched one by the four uncoupled
parts in closed form; they meet to ~1e-14 (the spec asks 1e-10)."""

BASE = JointCompliance("base flexure", "base", axial=5e8, shear=3e7, bending=400.0, torsion=150.0)
PLATFORM = JointCompliance("platform flexure", "platform", axial=8e8, shear=2e7, bending=250.0, torsion=120.0)
TUBE = Segment.tube("tube", 0.05, 0.04, STEEL, shear=STEEL_G, length=0.2)
ROD = Segment.tube("rod", 0.03, 0.0, STEEL, shear=STEEL_G)
TIP = Segment.tube("tip", 0.03, 0.01, STEEL, shear=STEEL_G, length=0.05)
ACTUATOR = Spring("actuator", 1.2e8)
LEGS = {
    # every release pattern of the closed form: both ends stiff, free at A, free at B, free spin
    "flexures at both ends, tube, rod, tip piece and actuator": LegModel((BASE, TUBE, ROD, TIP, ACTUATOR, PLATFORM)),
    "flexures at both ends, a datasheet stiffness": LegModel((BASE, Spring("leg", 2e7), PLATFORM)),
    "a base flexure bending only (free spin), an ideal ball at the tip": LegModel(
        (JointCompliance("base flexure", "base", bending=400.0), ROD, ACTUATOR)
    ),
    "an ideal ball at the base, a flexure at the tip": LegModel((ROD, ACTUATOR, PLATFORM)),
    "a base flexure in torsion only (bending free at A)": LegModel(
        (JointCompliance("base flexure", "base", torsion=150.0), TUBE, ROD, PLATFORM)
    ),
    "fixed segments only, the rest of the leg rigid": LegModel(
        (BASE, TUBE, Segment.tube("neck", 0.03, 0.0, STEEL, shear=STEEL_G, length=0.1), PLATFORM)
    ),
    "a tip flexure bending only (free spin at B)": LegModel(
        (BASE, TUBE, ROD, JointCompliance("platform flexure", "platform", bending=250.0))
    ),
}
WRENCH = np.array([-30.0, 12.0, 400.0, 5.0, -8.0, 2.0])


def with_legs(mech: parastiff.Mechanism, leg: LegModel) -> parastiff.Mechanism:
    return dataclasses.replace(mech, limbs=tuple(dataclasses.replace(limb, leg=leg) for limb in mech.limbs))


def rel(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.abs(a - b).max() / np.abs(b).max())


@pytest.mark.parametrize("backend", ["numpy", "numba"])
@pytest.mark.parametrize("case", LEGS)
def test_batched_flexure_legs_agree_with_the_single_pose_path(case: str, backend: str) -> None:
    if backend == "numba":
        require_module("numba", "pip install parastiff[fast]")
    mech = with_legs(parastiff.load("paper_6sps"), LEGS[case])
    rng = np.random.default_rng(5)
    poses = mech.home_pose.as_vector() + rng.uniform(-1, 1, (12, 6)) * np.array([0.03, 0.03, 0.03, 0.2, 0.2, 0.2])
    out = mech.analyze_many(poses, WRENCH, backend=backend, stiffness=True, forces=True)
    assert (out.status == status.OK).sum() >= 10
    for i in np.flatnonzero(out.status == status.OK):
        cfg = mech.at(poses[i])
        ref = cfg.analyze(WRENCH)
        assert rel(out.stiffness_matrix[i], ref.stiffness_matrix) <= AGREEMENT
        assert rel(out.deflection[i], ref.deflection) <= AGREEMENT
        assert rel(out.forces[i], ref.forces) <= AGREEMENT
        assert abs(out.vwi[i] - ref.vwi) <= AGREEMENT * ref.vwi


def test_the_flexures_stiffen_the_batched_machine_beyond_its_axial_legs() -> None:
    # The same legs with the flexures' rotational stiffness left out are two-force legs:
    # K differs by a positive semi-definite part (bending and torsion), nonzero.
    flexure = with_legs(parastiff.load("paper_6sps"), LEGS["flexures at both ends, tube, rod, tip piece and actuator"])
    ideal_joints = LegModel(
        tuple(
            dataclasses.replace(c, bending=None, torsion=None) if isinstance(c, JointCompliance) else c
            for c in flexure.limbs[0].leg.components
        )
    )
    axial = with_legs(flexure, ideal_joints)
    pose = flexure.home_pose.as_vector()[None]
    extra = (
        flexure.analyze_many(pose, WRENCH, stiffness=True).stiffness_matrix[0]
        - axial.analyze_many(pose, WRENCH, stiffness=True).stiffness_matrix[0]
    )
    eigenvalues = np.linalg.eigvalsh(0.5 * (extra + extra.T))
    assert eigenvalues.min() >= -1e-9 * eigenvalues.max() and eigenvalues.max() > 0.0


def test_what_the_batched_flexure_path_cannot_take_is_refused_with_a_message() -> None:
    paper = parastiff.load("paper_6sps")
    bare = Segment("bar", young=STEEL, area=7e-4)  # no I: a flexure leg would bend it
    with pytest.raises(InvalidInputError, match="limb leg1: its flexure joints bend segment 'bar'; give it a section with I"):
        with_legs(paper, LegModel((BASE, bare, PLATFORM))).analyze_many([paper.home_pose.as_vector()], WRENCH)
    rigid = LegModel(
        (
            JointCompliance("base flexure", "base", bending=400.0, torsion=150.0),
            JointCompliance("platform flexure", "platform", bending=250.0, torsion=120.0),
        )
    )  # nothing gives way along the leg
    with pytest.raises(InvalidInputError, match="limb leg1: its components give no compliance along one of the screws"):
        with_legs(paper, rigid).analyze_many([paper.home_pose.as_vector()], WRENCH)
    with pytest.raises(InvalidInputError, match="limb leg1: its components give no compliance along one of the"):
        with_legs(paper, rigid).home().analyze(WRENCH)  # the single-pose path says the same
