"""ruff and mypy, as configured in pyproject.toml, are clean on the code."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _tool(name: str) -> str:
    path = Path(sys.executable).with_name(name)
    if not path.exists():
        pytest.fail(f"{name} is not installed in this environment; pip install -e '.[test]'")
    return str(path)


CHECKED = ["src", "tests", "benchmarks", "examples", "scripts"]


def test_ruff_is_clean():
    out = subprocess.run([_tool("ruff"), "check", *CHECKED], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stdout[-3000:]


def test_ruff_format_leaves_the_code_as_it_is():
    out = subprocess.run([_tool("ruff"), "format", "--check", *CHECKED], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stdout[-3000:]


@pytest.mark.slow  # mypy: 20+ s with a cold cache
def test_mypy_is_clean():
    out = subprocess.run([_tool("mypy"), "src/parastiff"], cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stdout[-3000:]
