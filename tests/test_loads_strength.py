"""Buckling and strength of the legs: Euler loads from the leg model, the yield force, the safety factor, file forms, reports."""

from __future__ import annotations

import json
import math
import re

import numpy as np
import pytest

import parastiff
from parastiff.cli.main import main
from parastiff.loads.buckling import critical_load, euler_load
from parastiff.loads.pose import analyze_loaded
from parastiff.loads.strength import buckling_load, column, leg_limit, safety_factor, yield_force
from parastiff.model.sidecar import extension_from_mapping
from parastiff.stiffness.legs import JointCompliance, LegModel, Segment, Spring

E, D, SIGMA_Y = 2.1e11, 0.06, 355e6
I_ROD = math.pi * D**4 / 64.0
A_ROD = math.pi * D**2 / 4.0


def rod() -> LegModel:
    return LegModel.uniform_rod(E, A_ROD, 8e10, I_ROD, 2 * I_ROD, D, yield_strength=SIGMA_Y)


def telescopic(bending: float | None = None) -> LegModel:
    parts: list = [
        Segment.tube("tube", 0.11, 0.09, E, length=0.55, yield_strength=SIGMA_Y),
        Spring("screw", 4e8),
        Segment.tube("rod", 0.06, 0.04, E, yield_strength=SIGMA_Y),
    ]
    if bending is not None:
        parts = [JointCompliance("a", "base", bending=bending), *parts, JointCompliance("b", "platform", bending=bending)]
    return LegModel(tuple(parts))


def test_a_uniform_rod_between_ideal_joints_gets_eulers_closed_form() -> None:
    # Exactly pi^2 E I / L^2 (the same formula evaluated), and yield at sigma_y A.
    assert buckling_load(rod(), 0.5) == euler_load(E, I_ROD, 0.5)
    assert yield_force(rod()) == pytest.approx(SIGMA_Y * A_ROD, rel=1e-15)


def test_a_tube_and_rod_leg_is_a_stepped_column() -> None:
    # The pieces in order, the variable rod the rest of the leg; the load is critical_load's.
    pieces = column(telescopic(), 1.1)
    assert pieces is not None and [p[0] for p in pieces] == pytest.approx([0.55, 0.55], rel=1e-15)
    expected = critical_load(pieces)
    assert buckling_load(telescopic(), 1.1) == pytest.approx(expected, rel=1e-15)
    # Between the Euler loads of a column all rod and all tube (tests/test_loads_buckling.py checks the stepped column itself).
    tube_ei, rod_ei = pieces[0][1], pieces[1][1]
    assert euler_load(1.0, rod_ei, 1.1) < expected < euler_load(1.0, tube_ei, 1.1)
    # Yield: the weaker section (the rod, 60/40 mm) at 355 MPa.
    assert yield_force(telescopic()) == pytest.approx(SIGMA_Y * math.pi * (0.06**2 - 0.04**2) / 4.0, rel=1e-15)


def test_flexure_bending_stiffness_acts_as_end_springs() -> None:
    pinned = buckling_load(telescopic(), 1.1)
    sprung = buckling_load(telescopic(bending=5e4), 1.1)
    pieces = column(telescopic(), 1.1)
    assert pieces is not None
    assert sprung == pytest.approx(critical_load(pieces, 5e4, 5e4), rel=1e-15)
    assert pinned is not None and sprung is not None and pinned < sprung < critical_load(pieces, math.inf, math.inf)


def test_the_buckling_curve_over_the_stroke() -> None:
    # Closed form for the rod: the same pi^2 E I / L^2 to rounding; the stepped leg's interpolant
    # within 1e-9 of the FE column at lengths between the nodes (measured 2e-10).
    from parastiff.loads.buckling_curve import buckling_curve

    curve = buckling_curve(rod(), 0.3, 0.6)
    assert curve is not None and curve.coefficients.size == 1
    assert curve(0.45) == pytest.approx(euler_load(E, I_ROD, 0.45), rel=1e-15)
    stepped = buckling_curve(telescopic(), 0.85, 1.35)
    assert stepped is not None
    for length in np.linspace(0.85, 1.35, 23):
        assert stepped(length) == pytest.approx(buckling_load(telescopic(), length), rel=1e-9)
    assert buckling_curve(LegModel.direct(1e8), 0.3, 0.6) is None


def test_a_leg_given_by_its_stiffness_has_no_known_limit() -> None:
    direct = LegModel.direct(2e8)
    assert buckling_load(direct, 0.5) is None and yield_force(direct) is None
    limit = leg_limit(direct, 0.5, -1e4)
    assert limit.safety_factor is None and limit.state == "unknown"
    # A rod without its second moment (given by area alone): yield known, buckling unknown.
    area_only = LegModel((Segment("rod", young=E, area=A_ROD, yield_strength=SIGMA_Y),))
    assert buckling_load(area_only, 0.5) is None
    assert leg_limit(area_only, 0.5, -1e4).governing == "yield"


def test_the_safety_factor_is_the_smaller_limit_and_a_leg_over_it_is_said_so() -> None:
    assert safety_factor(-100.0, 1000.0, 5000.0) == (10.0, "buckling")
    assert safety_factor(100.0, 1000.0, 5000.0) == (50.0, "yield")  # no buckling in tension
    assert safety_factor(0.0, 1000.0, 5000.0) == (math.inf, None)
    assert safety_factor(-100.0, None, None) == (None, None)
    p_cr = euler_load(E, I_ROD, 3.0)  # a slender 3 m rod buckles before it yields
    buckled = leg_limit(rod(), 3.0, -1.5 * p_cr)
    assert buckled.over_limit and buckled.state == "buckled"
    yielded = leg_limit(rod(), 0.5, 2.0 * SIGMA_Y * A_ROD)
    assert yielded.state == "yielded" and yielded.as_dict()["state"] == "yielded"
    assert yielded.stress == pytest.approx(2.0 * SIGMA_Y, rel=1e-15)


def test_the_yield_strength_in_both_file_forms_and_as_a_quantity(tmp_path) -> None:  # type: ignore[no-untyped-def]
    paper = parastiff.load("paper_6sps")
    assert paper.limbs[0].leg.components[0].yield_strength == 355e6  # the built-in steel, chosen (S355)
    text = paper.urdf_text.replace('yield_strength="355 MPa"', 'yield_strength="0.5 GPa"')
    mech = parastiff.load_mechanism_from_string(text)
    assert mech.limbs[0].leg.components[0].yield_strength == pytest.approx(5e8, rel=1e-15)
    machining = parastiff.load("machining_hexapod")
    assert [c.yield_strength for c in machining.limbs[0].leg.components if isinstance(c, Segment)] == [355e6, 355e6]
    # The sidecar: a key of the limb (material + section) and of a segment component.
    limb = {"name": "leg1", "closure": "c1", "young": 2.1e11, "diameter": 0.06, "yield_strength": "355 MPa"}
    segment = {"kind": "segment", "name": "rod", "variable": True, "young": 2.1e11, "diameter": 0.06, "yield_strength": 3.55e8}
    ext = extension_from_mapping(
        {
            "platform": {"link": "platform"},
            "closure": [
                {"name": "c1", "link1": "a", "xyz1": [0, 0, 0], "link2": "b"},
                {"name": "c2", "link1": "a", "xyz1": [0, 0, 0], "link2": "b"},
            ],
            "limb": [limb, {"name": "leg2", "closure": "c2", "component": [segment]}],
        },
        "test.toml",
    )
    assert [lb.leg.components[0].yield_strength for lb in ext.limbs] == [355e6, 355e6]


@pytest.mark.parametrize(
    ("replacement", "message"),
    [
        ('yield_strength="-3 MPa"', "yield_strength must be a positive finite number"),
        ('yield_strength="3 mm"', "'yield_strength' must be a stress"),
    ],
)
def test_a_bad_yield_strength_is_refused(replacement: str, message: str) -> None:
    text = parastiff.load("paper_6sps").urdf_text.replace('yield_strength="355 MPa"', replacement)
    with pytest.raises(parastiff.ParastiffError, match=message):
        parastiff.load_mechanism_from_string(text)


def test_the_loaded_analysis_reports_the_limits_under_the_total_forces() -> None:
    cfg = parastiff.load("machining_hexapod").at([0.02, -0.01, 0.97, 0.03, -0.02, 0.05])
    loaded = analyze_loaded(cfg, [2e4, -1e4, -8e4, 800.0, 1500.0, -600.0], gravity=True)
    for lim, limb, force in zip(loaded.limits, cfg.mechanism.limbs, loaded.forces_total, strict=True):
        assert lim.force == force
        # Read from the leg's curve over its stroke (interpolant checked to 1e-8 when built, measured 2e-10).
        assert lim.buckling_load == pytest.approx(buckling_load(limb.leg, lim.length), rel=1e-8)
        assert lim.safety_factor == min(
            (lim.buckling_load / -force if force < 0 else math.inf),
            lim.yield_force / abs(force),  # type: ignore[operator]
        )
    assert loaded.safety_factor == min(lim.safety_factor for lim in loaded.limits)  # type: ignore[type-var]
    assert not loaded.over_limit
    # K_T at the commanded pose differs from K_T at the equilibrium by the order of the leg strain (~1e-4 here).
    diff = np.abs(loaded.tangent_stiffness_commanded - loaded.tangent_stiffness).max() / np.abs(loaded.tangent_stiffness).max()
    strain = np.abs(loaded.forces_total).max() / (E * math.pi * (0.06**2 - 0.04**2) / 4.0)
    assert 0.0 < diff < 10.0 * strain


def test_a_leg_over_its_limit_is_reported_in_words(capsys) -> None:  # type: ignore[no-untyped-def]
    # 5 MN down on the paper model: ~1 MN per leg, the rods' yield force at 355 MPa.
    assert main(["analyze", "paper_6sps", "--wrench", "0,0,-6e6,0,0,0", "--nonlinear"]) == 0
    text = capsys.readouterr().out
    assert "OVER LIMIT: yielded" in text and "legs over their limit: leg1" in text
    assert main(["analyze", "paper_6sps", "--wrench", "0,0,-6e6,0,0,0", "--nonlinear", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert [lim["state"] for lim in out["leg_limits"]] == ["yielded"] * 6
    assert out["over_limit"] == [f"leg{i}" for i in range(1, 7)]
    assert len(out["tangent_stiffness_commanded"]) == 6


def test_a_leg_without_data_is_reported_unknown(capsys) -> None:  # type: ignore[no-untyped-def]
    text = re.sub(r"<material [^>]*/>\s*<section [^>]*/>", '<stiffness axial="3e8"/>', parastiff.load("paper_6sps").urdf_text)
    loaded = analyze_loaded(parastiff.load_mechanism_from_string(text).home(), [0, 0, -1e4, 0, 0, 0])
    assert loaded.safety_factor is None and {lim.state for lim in loaded.limits} == {"unknown"}
