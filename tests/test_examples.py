"""The examples' numbers, checked against the independent reference implementation."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np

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
