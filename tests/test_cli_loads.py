"""parastiff analyze --gravity / --payload / --nonlinear: the keys, the numbers and the refusals."""

from __future__ import annotations

import json

import numpy as np
import pytest

import parastiff
from parastiff.cli.main import main
from parastiff.loads.statics import solve_gravity_statics
from parastiff.payload import Payload


def run_json(capsys, *args: str) -> dict:  # type: ignore[no-untyped-def]
    assert main(["analyze", *args, "--json"]) == 0
    return json.loads(capsys.readouterr().out)


def test_gravity_and_payload_add_the_static_load_and_the_exact_equilibrium(capsys) -> None:  # type: ignore[no-untyped-def]
    out = run_json(capsys, "paper_6sps", "--gravity", "--payload", "50,0,0,0.05", "--wrench", "1000,0,-5000,0,100,0")
    mech = parastiff.load("paper_6sps")
    static = solve_gravity_statics(mech.at(mech.home_pose), payload=Payload(50.0, np.array([0.0, 0.0, 0.05])))
    # The same computation through the CLI and JSON's 17 significant digits: equal to rounding of
    # the least-squares solve (1e-12 of the largest force).
    np.testing.assert_allclose(out["leg_forces"]["gravity"], static.limb_tensions, rtol=0, atol=1e-12 * np.abs(static.limb_tensions).max())
    assert out["gravity"]["moving_mass"] == pytest.approx(static.moving_mass, rel=1e-15)
    assert static.moving_mass > 50.0  # the payload and the model's own steel
    assert len(out["tangent_stiffness"]) == 6 and len(out["nonlinear_deflection"]) == 6
    assert 0.0 < out["linearity_error"] < 1e-3
    total = np.array(out["leg_forces"]["external"]) + np.array(out["leg_forces"]["gravity"])
    np.testing.assert_allclose(out["leg_forces"]["total"], total, rtol=1e-15, atol=0)


def test_the_default_analysis_stays_weightless(capsys) -> None:  # type: ignore[no-untyped-def]
    out = run_json(capsys)
    assert "gravity" not in out and "tangent_stiffness" not in out


def test_nonlinear_alone_gives_the_tangent_stiffness_without_gravity(capsys) -> None:  # type: ignore[no-untyped-def]
    out = run_json(capsys, "--nonlinear", "--wrench", "0,0,-1000,0,0,0")
    assert "gravity" not in out
    k, kt = np.array(out["stiffness_matrix"]), np.array(out["tangent_stiffness"])
    # 1 kN on legs of ~1e9 N/m: K_g / K_e ~ strain ~ 1e-6.
    assert 0.0 < np.abs(kt - k).max() / np.abs(k).max() < 1e-5


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--payload", "50,0,0,0"], "--payload weighs only under gravity"),
        (["--gravity", "0,0"], "--gravity needs 3 comma-separated numbers"),
        (["--gravity", "--payload", "-1,0,0,0"], "payload mass must be a positive finite number"),
        (["--gravity=0,0,nan"], "--gravity"),
    ],
)
def test_bad_load_options_are_one_line_errors(capsys, args, message) -> None:  # type: ignore[no-untyped-def]
    assert main(["analyze", *args]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1 and "Traceback" not in err
