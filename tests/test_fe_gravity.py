"""The gravity statics (Pinocchio) against an independent OpenSees model carrying the legs' own weight."""

from __future__ import annotations

import json

import numpy as np
import pytest

import parastiff
from parastiff.cli.main import main
from parastiff.fe.gravity import GRAVITY_TOLERANCE, STIFFNESS_RATIO, compare_gravity, fe_gravity
from parastiff.payload import Payload
from tests.cases import EXPECTED_MOBILITY, POSES
from tests.statics_by_hand import symmetric_home_statics

pytestmark = pytest.mark.slow  # OpenSees: slow by nature, outside the daily loop (-m 'not slow')

pytest.importorskip("openseespy.opensees")

PAYLOAD = Payload(12.0, np.array([0.02, -0.01, 0.05]), np.diag([0.2, 0.3, 0.4]))


@pytest.mark.parametrize("name", sorted(EXPECTED_MOBILITY))
@pytest.mark.parametrize("payload", [None, PAYLOAD], ids=["own weight", "payload"])
def test_the_fe_model_with_self_weight_carries_the_statics_leg_forces(name: str, payload: Payload | None) -> None:
    # Every built-in model: its home pose (vertical and symmetric for the hexapods) and its
    # first tilted test pose. The rigid statics are determinate there, so both sides are
    # fixed by equilibrium alone and differ by the FE's rounding, c R eps with R = 100:
    # GRAVITY_TOLERANCE (fe/gravity.py: 1e-9, ten times the worst measured).
    assert STIFFNESS_RATIO == 1e2 and GRAVITY_TOLERANCE == 1e-9
    mech = parastiff.load(name)
    for cfg in (mech.home(), mech.at(POSES[name][0])):
        result = compare_gravity(cfg, payload=payload)
        assert result.analytic.statically_determinate
        assert result.max_error < GRAVITY_TOLERANCE, (result.tension_error, result.actuator_error, result.reaction_error)
        # The legs' own weight loads their joints sideways (the comparison is not of zeros).
        assert result.analytic.transverse_reactions.min() > 0.01 * result.scale
        # The spin restraints carry no load: rounding of the moment, against leg force times leg length.
        lengths = [lk.length for lk in cfg.limbs]
        assert result.fe.spin_moments.max() < GRAVITY_TOLERANCE * result.scale * max(lengths)


def test_the_fe_model_matches_the_hand_statics_at_the_symmetric_pose() -> None:
    # The FE alone against the hand solution of tests/statics_by_hand.py (paper model, home pose).
    mech = parastiff.load("paper_6sps")
    hand = symmetric_home_statics(mech)
    fe = fe_gravity(mech.home())
    np.testing.assert_allclose(fe.limb_tensions, hand.tension, rtol=GRAVITY_TOLERANCE)
    np.testing.assert_allclose(fe.actuator_forces, hand.actuator, rtol=GRAVITY_TOLERANCE)
    np.testing.assert_allclose(fe.transverse_reactions, hand.transverse, rtol=GRAVITY_TOLERANCE)


def test_the_fe_forces_do_not_depend_on_the_stiffness_ratio(monkeypatch: pytest.MonkeyPatch) -> None:
    # Determinate statics: the stiff parts' stiffness changes only the rounding (R = 1e2 against 1e4:
    # the larger ratio's rounding, c R eps <= 4e3 * 1e4 * 2.2e-16 ~ 1e-8, bounds the difference).
    import parastiff.fe.gravity as gravity

    cfg = parastiff.load("machining_hexapod").at(POSES["machining_hexapod"][0])
    low = fe_gravity(cfg, payload=PAYLOAD)
    monkeypatch.setattr(gravity, "STIFFNESS_RATIO", 1e4)
    high = fe_gravity(cfg, payload=PAYLOAD)
    scale = np.abs(low.joint_reactions).max()
    np.testing.assert_allclose(high.joint_reactions, low.joint_reactions, rtol=0, atol=1e-8 * scale)
    np.testing.assert_allclose(high.actuator_forces, low.actuator_forces, rtol=0, atol=1e-8 * scale)


def test_validate_gravity_prints_json_and_passes_its_tolerance(capsys: pytest.CaptureFixture[str]) -> None:
    pose = ",".join(str(v) for v in POSES["paper_6sps"][1])
    code = main(["validate", "paper_6sps", "--gravity", "--payload", "12,0.02,-0.01,0.05", "--pose", pose, "--json", "--tolerance", "1e-9"])
    out = json.loads(capsys.readouterr().out)
    assert code == 0
    assert out["max_error"] < 1e-9 and out["tolerance"] == GRAVITY_TOLERANCE
    assert len(out["fe"]["joint_reactions"]) == 6 and out["moving_mass"] > 12.0


def test_validate_gravity_text_report_and_a_sideways_gravity(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["validate", "hexapod_6ups", "--gravity", "2,0,-9.6", "--tolerance", "1e-9"]) == 0
    text = capsys.readouterr().out
    assert "gravity 2, 0, -9.6 m/s^2" in text and "transverse reaction" in text and text.count("leg") >= 6
    # A tolerance below the rounding fails the check (status 1), it prints the numbers all the same.
    assert main(["validate", "hexapod_6ups", "--gravity", "--tolerance", "0"]) == 1


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--gravity", "--modes"], "--nonlinear, --modes and --gravity are separate checks"),
        (["--gravity", "--nonlinear"], "--nonlinear, --modes and --gravity are separate checks"),
        (["--payload", "1,0,0,0"], "--payload is checked under gravity"),
        (["--gravity", "1,2"], "--gravity"),
        (["--gravity", "--payload", "1,2,3"], "--payload takes 4 or 10 numbers"),
        (["--gravity", "--paper"], "--gravity runs at one pose"),
    ],
)
def test_validate_gravity_refuses_bad_options_in_one_line(args: list[str], message: str, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["validate", "paper_6sps", *args]) == 2
    err = capsys.readouterr().err
    assert message in err and len(err.strip().splitlines()) == 1
