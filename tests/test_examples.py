"""The examples' numbers, checked against the independent reference implementation."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import pytest

import parastiff
from parastiff.model.paper import TABLE2

from . import reference

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def load_example(name: str):
    spec = importlib.util.spec_from_file_location(name, EXAMPLES / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_paper_table3_example_matches_reference():
    module = load_example("paper_table3")
    assert [row["pose"] for row in module.ROWS] == [1, 2, 3, 4, 5]
    for row, case in zip(module.ROWS, TABLE2, strict=True):
        expected = reference.analyse(case.pose, case.wrench)["D"] * module.TO_PAPER_UNITS
        # same quantity as tests/test_paper_reference.py, in mm: 1e-9 relative
        assert np.linalg.norm(row["parastiff"] - expected) < 1e-9 * np.linalg.norm(expected)
    assert "| 1 | paper, ANSYS |" in module.markdown()


def test_the_precision_hexapod_dynamics_example():
    # the figures of docs/dynamics.md: T(0) = I and P(0) = W^T K^-1 W (the static plant), checked at the lowest
    # frequency of the example's band against their static values (20 Hz, far below the first mode at 172 Hz: 2 %)
    module = load_example("precision_hexapod_dynamics")
    response, t, p = module.responses()
    assert response.natural_frequencies[0] == pytest.approx(171.8, abs=0.1)  # as docs/dynamics.md quotes it
    np.testing.assert_allclose(np.abs(np.diagonal(t[0])), 1.0, rtol=0.02)
    from parastiff.modes.plant import actuator_wrenches

    w = actuator_wrenches(parastiff.load("precision_hexapod").home())
    static = w.T @ np.linalg.solve(response.stiffness, w)
    np.testing.assert_allclose(np.abs(p[0]).diagonal(), np.abs(static.diagonal()), rtol=0.02)
    assert module.plant_png(t, p).startswith(b"\x89PNG")
