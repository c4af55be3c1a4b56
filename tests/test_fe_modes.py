"""The natural frequencies against an OpenSees modal analysis (eigen -fullGenLapack), and parastiff validate --modes."""

from __future__ import annotations

import json

import numpy as np
import pytest

import parastiff
from parastiff.cli.main import main
from parastiff.fe.modal import PENALTY, compare_modes, fe_modes
from parastiff.payload import Payload

from . import modal_cases

pytestmark = pytest.mark.slow  # OpenSees: slow by nature, outside the daily loop (-m 'not slow')

pytest.importorskip("openseespy.opensees")

NAMES = ["paper_6sps", "hexapod_6ups", "hexapod_6ups_hanging", "spherical_3ups_3us", "mixed_5ups_1us", "machining_hexapod"]
OFFSET = np.array([0.01, 0.005, 0.01, 0.02, -0.03, 0.04])

LEG_TOLERANCE = 10.0 / PENALTY
"""With leg inertia: the joints' penalty springs (PENALTY times the stiffest leg) in series with the legs
lower the FE frequencies by ~k / (2 k_penalty) = 5e-7 (measured 4e-8 to 9e-7 on these models); the dense
solver's rounding stays below 1e-7 at this ratio. Ten times the penalty's share, 1e-5."""


def pose_of(mech: parastiff.Mechanism) -> parastiff.Configuration:
    return mech.at(mech.home_pose.as_vector() + OFFSET) if mech.mobility == 6 else mech.home()


@pytest.mark.parametrize("name", NAMES)
def test_the_fe_modes_agree_with_massless_legs_to_rounding_and_with_leg_inertia_within_the_penalty(name: str) -> None:
    # Massless legs: trusses of stiffness k_i and the platform as point masses on rigid links:
    # the same K and M_x, two 6 x 6 eigenproblems: 1e-8 asked, 1e-14 measured.
    cfg = pose_of(parastiff.load(name))
    result = compare_modes(cfg)
    assert result.massless_error < 1e-8
    assert result.error < LEG_TOLERANCE
    assert result.idle_modes == sum(1 for limb in cfg.mechanism.limbs if limb.groups[0].kind == "S")
    # The leg inertia lowers every frequency here by far more than either tolerance.
    assert (result.analytic < 0.9 * result.massless_analytic).all()


def test_the_cubic_hexapod_in_the_fe_model_has_the_frequencies_by_hand(tmp_path) -> None:  # type: ignore[no-untyped-def]
    mech = modal_cases.weightless(parastiff.load(modal_cases.cubic_xacro(tmp_path)))
    m, i_h, i_v = 5.0, 0.05, 0.08
    payload = Payload(m, modal_cases.cube_centre_in_platform(), np.diag([i_h, i_h, i_v]))
    k, a = modal_cases.leg_stiffness(), modal_cases.SIDE
    expected = np.sqrt(sorted([2 * k / m] * 3 + [k * a * a / (2 * i_h)] * 2 + [2 * k * a * a / i_v])) / (2 * np.pi)
    np.testing.assert_allclose(fe_modes(mech.home(), payload, leg_masses=False).frequencies, expected, rtol=1e-8)


def test_validate_modes_prints_both_comparisons_and_json(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["validate", "paper_6sps", "--modes", "--tolerance", "1e-5"]) == 0
    out = capsys.readouterr().out
    assert "massless legs" in out and "first bending" in out and "6 free leg spins" in out
    assert main(["validate", "hexapod_6ups", "--modes", "--json"]) == 0
    payload = json.loads(capsys.readouterr().out)
    assert payload["massless_legs"]["max_relative_error"] < 1e-8
    assert len(payload["with_leg_inertia"]["fe"]) == 6
    assert main(["validate", "hexapod_6ups", "--modes", "--nonlinear"]) == 2
    assert "give one of them" in capsys.readouterr().err


def test_validate_modes_takes_a_payload_with_its_inertia(capsys: pytest.CaptureFixture[str]) -> None:
    # A payload with an offset centre of mass and a full inertia: both models carry it (the FE one
    # as point masses on rigid links), the same tolerances as without it, and it lowers f1.
    args = ["validate", "paper_6sps", "--modes", "--json"]
    assert main([*args, "--payload", "20,0.01,0,0.05,0.2,0.3,0.4,0.01,0,0"]) == 0
    loaded = json.loads(capsys.readouterr().out)
    assert loaded["massless_legs"]["max_relative_error"] < 1e-8
    assert loaded["with_leg_inertia"]["max_relative_error"] < LEG_TOLERANCE
    assert main(args) == 0
    bare = json.loads(capsys.readouterr().out)
    assert loaded["with_leg_inertia"]["analytic"][0] < 0.9 * bare["with_leg_inertia"]["analytic"][0]
