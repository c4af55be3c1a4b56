"""The leg model's records and its axial compliance in series (hand-computed values)."""

from __future__ import annotations

import math

import pytest

from parastiff.errors import InvalidInputError
from parastiff.stiffness.legs import JointCompliance, LegModel, Segment, Spring

STEEL = 2.1e11


def telescopic_leg() -> LegModel:
    tube = Segment.tube("tube", 0.05, 0.04, STEEL, length=0.30)
    rod = Segment.tube("rod", 0.03, 0.0, STEEL)
    return LegModel((JointCompliance("base joint", "base", axial=5e8), tube, rod, Spring("ball screw", 1.5e8)))


def test_series_compliance_is_the_sum_of_the_components_and_affine_in_the_length() -> None:
    leg = telescopic_leg()
    length = 0.75
    a_tube = math.pi * (0.05**2 - 0.04**2) / 4.0
    a_rod = math.pi * 0.03**2 / 4.0
    by_hand = 1 / 5e8 + 0.30 / (STEEL * a_tube) + 0.45 / (STEEL * a_rod) + 1 / 1.5e8
    alpha, beta = leg.axial_affine()
    # Sums of four terms of order 1e-9 m/N: equal to the last few bits.
    assert alpha + beta * length == pytest.approx(by_hand, rel=1e-14)
    assert sum(leg.axial_compliances(length)) == pytest.approx(by_hand, rel=1e-14)
    assert leg.segment_lengths(length) == pytest.approx((0.30, 0.45), abs=1e-15)


def test_the_paper_rod_and_a_direct_stiffness() -> None:
    rod = LegModel.uniform_rod(STEEL, 1e-3)
    assert rod.axial_affine() == (0.0, 1.0 / (STEEL * 1e-3))
    assert LegModel.direct(2e7).axial_affine() == (1.0 / 2e7, 0.0)


@pytest.mark.parametrize(
    ("build", "message"),
    [
        (lambda: Spring("s", 0.0), "spring 's': axial stiffness must be a positive finite number"),
        (lambda: Spring("s", -1.0), "must be a positive finite number"),
        (lambda: Segment.tube("t", 0.02, 0.03, STEEL), "inner diameter must be 0 or more and below"),
        (lambda: LegModel((Segment("a", STEEL, 1e-4), Segment("b", STEEL, 1e-4))), "at most one variable segment"),
        (lambda: LegModel((Spring("a", 1e8), Spring("a", 1e8))), "repeated: a"),
        (lambda: JointCompliance("j", "middle"), "end must be one of base, platform"),
    ],
)
def test_bad_components_are_refused_with_a_message(build, message) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(InvalidInputError, match=message):
        build()


def test_fixed_segments_longer_than_the_leg_are_refused() -> None:
    with pytest.raises(InvalidInputError, match="fixed segments are 0.3 m long, the leg only 0.25 m; segment 'rod'"):
        telescopic_leg().segment_lengths(0.25, "leg3")
