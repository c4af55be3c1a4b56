"""FE cross-check of offset Cardans and cranks: stiff links with ideal releases, extrapolated to rigid links."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest

import parastiff

from .conftest import require_module

pytestmark = pytest.mark.slow  # OpenSees: slow by nature, outside the daily loop (-m 'not slow')

THIRD = Path(__file__).parent / "data" / "third_party"
ROTARY = THIRD / "rotary_drone_sdf" / "models" / "rotary_stewart" / "model.sdf"
HADIYD = THIRD / "hadiyd_stewart_sdf" / "stewart_sdf.sdf"

AGREEMENT = 1e-9
"""Largest relative error of deflection and leg forces: the FE model holds the analytic model's
assumptions (rigid links, ideal joints, the actuator's stiffness) once its links' stiffness is
extrapolated to infinity; what is left is Richardson's O(1/s^3) and rounding, measured at most
2e-10 over the poses below."""

STEPS = (
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.003, 0.002, -0.002, 0.0, -0.02, 0.03],
    [-0.004, 0.003, 0.0, 0.01, 0.02, -0.04],
    [0.002, -0.004, 0.003, -0.02, 0.01, 0.0],
    [0.0, 0.0, 0.004, 0.03, -0.01, 0.02],
)


def load_quietly(path: Path | str) -> parastiff.Mechanism:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return parastiff.load(path)


@pytest.mark.parametrize(
    ("name", "wrench"),
    [("offset_cardan_hexapod", [10.0, -20.0, -100.0, 2.0, 1.0, -3.0]), ("rotary", [1.0, -2.0, -10.0, 0.01, 0.005, -0.01])],
)
def test_fe_model_of_general_legs_agrees_with_the_analytic_model_at_five_poses(name, wrench):
    require_module("openseespy.opensees", "pip install parastiff[fe]")
    from parastiff.fe import compare

    mech = load_quietly(ROTARY) if name == "rotary" else parastiff.load(name)
    for step in STEPS:
        comparison = compare(mech.at(mech.home_pose.as_vector() + np.asarray(step)), wrench)
        assert comparison.max_error < AGREEMENT, (step, comparison.max_error)


def test_one_solve_converges_as_one_over_the_links_stiffness():
    """What the extrapolation rests on: a single solve's gap to the analytic result halves when the links
    stiffen twice (first order in their compliance), so three solves remove the first two orders."""
    require_module("openseespy.opensees", "pip install parastiff[fe]")
    from parastiff.fe.geometry import FEGeometry
    from parastiff.fe.options import FEOptions
    from parastiff.fe.solve import _solve_once

    mech = parastiff.load("offset_cardan_hexapod")
    cfg = mech.at(mech.home_pose.as_vector() + np.asarray(STEPS[1]))
    wrench = np.array([10.0, -20.0, -100.0, 2.0, 1.0, -3.0])
    exact = np.asarray(cfg.analyze(wrench).deflection)
    geometry = FEGeometry.from_configuration(cfg)
    gaps = [np.linalg.norm(_solve_once(geometry, wrench, FEOptions(), s)[0] - exact) for s in (1e3, 2e3)]
    assert gaps[0] > 1e3 * AGREEMENT * np.linalg.norm(exact)  # a single solve is far from rigid links
    assert gaps[0] / gaps[1] == pytest.approx(2.0, rel=1e-2)


def test_the_fe_check_refuses_other_general_legs_and_joint_springs_by_name():
    require_module("openseespy.opensees", "pip install parastiff[fe]")
    from parastiff.fe import FEOptions, compare

    hadiyd = load_quietly(HADIYD)
    cfg = hadiyd.at(hadiyd.home_pose.as_vector() + [0, 0, 0.3, 0, 0, 0])
    with pytest.raises(parastiff.InvalidInputError, match=r"offset Cardans \(2R-P-S\) and cranks \(R-S-S\); limb leg1 is 3R-P-3R"):
        compare(cfg, [0, 0, -100, 0, 0, 0])
    offset = parastiff.load("offset_cardan_hexapod").home()
    with pytest.raises(parastiff.InvalidInputError, match=r"joint springs of the FE options apply to legs whose joint axes meet"):
        compare(offset, [0, 0, -100, 0, 0, 0], FEOptions(joint_stiffness=1e8))
    from parastiff.fe.modal import compare_modes
    from parastiff.fe.nonlinear import compare_nonlinear

    with pytest.raises(parastiff.InvalidInputError, match=r"the FE nonlinear check needs two-force legs"):
        compare_nonlinear(offset, np.array([0, 0, -1e4, 0, 0, 0.0]))
    with pytest.raises(parastiff.InvalidInputError, match=r"the FE modal check needs two-force legs"):
        compare_modes(offset)
    with pytest.raises(parastiff.InvalidInputError, match=r"gravity on general legs \(leg1, leg2, leg3 and 3 more\) is not modelled"):
        from parastiff.fe.gravity import compare_gravity

        compare_gravity(offset)
