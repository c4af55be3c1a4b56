"""FE cross-check of legs with flexure joints: zeroLength joint springs and segment beams against C_i = J^T C_tip J."""

from __future__ import annotations

import dataclasses

import pytest

import parastiff
from parastiff.errors import InvalidInputError
from parastiff.stiffness.legs import JointCompliance, LegModel, Segment, Spring

from .conftest import require_module

pytestmark = pytest.mark.slow  # OpenSees: slow by nature, outside the daily loop (-m 'not slow')

STEEL, STEEL_G = 2.1e11, 8.0e10
AGREEMENT = 1e-9
"""The FE model holds the analytic model's assumptions exactly (rigid platform, the same springs): rounding only."""

POSE = [0.02, -0.03, 0.45, 0.2, -0.1, 0.3]
WRENCH = [-30.0, 12.0, 400.0, 5.0, -8.0, 2.0]

BASE = JointCompliance("base flexure", "base", axial=5e8, shear=3e7, bending=400.0, torsion=150.0)
PLATFORM = JointCompliance("platform flexure", "platform", axial=8e8, shear=2e7, bending=250.0, torsion=120.0)
TUBE = Segment.tube("tube", 0.05, 0.04, STEEL, shear=STEEL_G, length=0.2)
ROD = Segment.tube("rod", 0.03, 0.0, STEEL, shear=STEEL_G)
LEGS = {
    "flexures at both ends, tube, rod and actuator": LegModel((BASE, TUBE, ROD, Spring("actuator", 1.2e8), PLATFORM)),
    "flexures at both ends, a datasheet stiffness": LegModel((BASE, Spring("leg", 2e7), PLATFORM)),
    "a flexure at the base bending only, an ideal ball at the tip": LegModel(
        (JointCompliance("base flexure", "base", bending=400.0), ROD, Spring("actuator", 1.2e8))
    ),
    "an ideal ball at the base, a flexure at the tip": LegModel((ROD, Spring("actuator", 1.2e8), PLATFORM)),
}


def with_legs(mech: parastiff.Mechanism, leg: LegModel) -> parastiff.Mechanism:
    return dataclasses.replace(mech, limbs=tuple(dataclasses.replace(limb, leg=leg) for limb in mech.limbs))


@pytest.mark.parametrize("case", LEGS)
@pytest.mark.parametrize("elements", [1, 3])
def test_fe_model_of_flexure_legs_agrees_with_the_analytic_model(case: str, elements: int) -> None:
    require_module("openseespy.opensees", "pip install parastiff[fe]")
    from parastiff.fe import FEOptions, compare

    cfg = with_legs(parastiff.load("paper_6sps"), LEGS[case]).at(POSE)
    comparison = compare(cfg, WRENCH, FEOptions(elements_per_limb=elements))
    assert comparison.max_error < AGREEMENT


def test_fe_refuses_what_it_cannot_model_exactly() -> None:
    require_module("openseespy.opensees", "pip install parastiff[fe]")
    from parastiff.fe import FEOptions, compare

    cardan = with_legs(parastiff.load("hexapod_6ups"), LEGS["flexures at both ends, tube, rod and actuator"])
    with pytest.raises(InvalidInputError, match="flexures at spherical joints"):
        compare(cardan.at([0.01, 0.02, 0.42, 0.1, 0.05, -0.2]), WRENCH)
    half = JointCompliance("base flexure", "base", axial=5e8, bending=400.0, torsion=150.0)
    cfg = with_legs(parastiff.load("paper_6sps"), LegModel((half, ROD, PLATFORM))).at(POSE)
    with pytest.raises(InvalidInputError, match="all compliant .* or all rigid"):
        compare(cfg, WRENCH)
    with pytest.raises(InvalidInputError, match="use element='beam'"):
        compare(
            with_legs(parastiff.load("paper_6sps"), LEGS["flexures at both ends, a datasheet stiffness"]).at(POSE),
            WRENCH,
            FEOptions("truss"),
        )
