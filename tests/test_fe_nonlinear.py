"""The exact equilibrium and K_T against an independent corotational FE model (OpenSees)."""

from __future__ import annotations

import json

import numpy as np
import pytest

import parastiff
from parastiff.cli.main import main
from parastiff.fe.nonlinear import PLATFORM_STIFFNESS_RATIO, compare_nonlinear
from tests.cases import EXPECTED_MOBILITY

pytestmark = pytest.mark.slow  # OpenSees: slow by nature, outside the daily loop (-m 'not slow')

pytest.importorskip("openseespy.opensees")

WRENCH = np.array([2e4, -1e4, -5e4, 800.0, 1500.0, -600.0])

TOLERANCE = 1e-6
"""The FE platform is 1e7 times stiffer than the legs (its compliance: 1e-7 of theirs), Newton
stops at 1e-13 m, and the FE tangent comes from central differences whose truncation is ~1e-9
(measured on the analytic side): 1e-6 leaves a margin for the condition of K (<= 100).
Measured: path 1.7e-9..3.4e-8, tangent 3.4e-8..4.6e-7."""


@pytest.mark.parametrize("name", sorted(EXPECTED_MOBILITY))
def test_the_fe_load_path_and_tangent_match_the_exact_equilibrium(name: str) -> None:
    assert PLATFORM_STIFFNESS_RATIO == 1e7
    cfg = parastiff.load(name).home()
    result = compare_nonlinear(cfg, WRENCH, steps=5)
    assert result.path_error.max() < TOLERANCE
    assert result.tangent_error < TOLERANCE
    # The path is not trivially linear: the exact deflection departs from proportionality.
    ratio = result.exact[-1] / result.exact[1]
    assert np.abs(ratio[:3] - 5.0).max() > 1e-9


def test_validate_nonlinear_prints_json_and_passes_its_tolerance(capsys) -> None:  # type: ignore[no-untyped-def]
    args = [
        "validate",
        "paper_6sps",
        "--nonlinear",
        "--steps",
        "4",
        "--wrench",
        "2e4,-1e4,-5e4,800,1500,-600",
        "--json",
        "--tolerance",
        "1e-6",
    ]
    assert main(args) == 0
    out = json.loads(capsys.readouterr().out)
    assert len(out["fe_deflection"]) == 5 and out["max_error"] < 1e-6


def test_validate_nonlinear_needs_a_load(capsys) -> None:  # type: ignore[no-untyped-def]
    assert main(["validate", "--nonlinear", "--wrench", "0,0,0,0,0,0"]) == 2
    assert "needs a non-zero --wrench" in capsys.readouterr().err
