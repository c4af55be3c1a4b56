"""Shared fixtures and the rule for optional parts.

A test that needs an optional part (OpenSeesPy, Chromium, Dask...) calls
``require(...)``: on a developer's machine without it the test is skipped with
the reason; under CI (``CI`` set in the environment) it fails instead, because CI
installs everything and a skip there would hide a missing install step.

The suite passes on every machine (CONTRIBUTING.md): CPUs differ (AVX2 or AVX-512,
OpenBLAS core types), so the last digits of a computation differ between them. Where it
bites here:
- an iteration that does not converge ends somewhere else on another CPU: assert what the
  input fixes (tests/test_bad_input.py, the loops that cannot be assembled), never the iterate;
- a symmetric model's legs, a symmetric grid's worst points, a symmetric pose's repeated
  frequencies tie to a few ulp: the code breaks ties by file or grid order or by the
  coordinate axes, and the tests assert that rule, never LAPACK's pick;
- numba kernels compiled for one CPU, or loaded from the cache, may differ in the last
  digit from another process's: compare across processes with a stated tolerance, not ==;
- hypothesis runs derandomized (tests/test_stiffness_properties.py): the same examples everywhere.
"""

from __future__ import annotations

import importlib
import os
import shutil
import tempfile

import pytest

import parastiff
from parastiff.model.builtin import models_dir

# Hypothesis keeps its files (example database, constants cache) in ./.hypothesis unless told
# otherwise: a folder of the run's own, so that no test writes into the checkout.
os.environ.setdefault("HYPOTHESIS_STORAGE_DIRECTORY", tempfile.mkdtemp(prefix="parastiff-hypothesis-"))


def require_module(name: str, hint: str) -> object:
    """Import ``name`` or skip (fail under CI) with ``hint``."""
    try:
        return importlib.import_module(name)
    except Exception as exc:  # ImportError, or RuntimeError from a binary wheel without its libraries
        message = f"{name} is not usable here ({exc}); {hint}"
        if os.environ.get("CI"):
            pytest.fail(message)
        pytest.skip(message)


def require_program(name: str, hint: str) -> str:
    """Path of program ``name`` or skip (fail under CI) with ``hint``."""
    path = shutil.which(name)
    if path is None:
        message = f"{name} is not installed; {hint}"
        if os.environ.get("CI"):
            pytest.fail(message)
        pytest.skip(message)
    return path


def python_stacks(pid: int) -> str:
    """Every thread's Python stack of process ``pid`` (py-spy, from the test extra), for the message of a test that timed out."""
    import subprocess
    import sys
    from pathlib import Path

    spy = Path(sys.executable).with_name("py-spy")
    if not spy.exists():
        return "(py-spy is not installed: no stacks)"
    done = subprocess.run([str(spy), "dump", "--pid", str(pid)], capture_output=True, text=True, timeout=60)
    return (done.stdout + done.stderr).strip()


@pytest.fixture(scope="session")
def paper_text() -> str:
    """The built-in paper 6-SPS's URDF text."""
    return (models_dir() / "paper_6sps.urdf").read_text()


@pytest.fixture(scope="session")
def ups_text() -> str:
    """The built-in 6-UPS hexapod's URDF text."""
    return (models_dir() / "hexapod_6ups.urdf").read_text()


@pytest.fixture(scope="session")
def fe():
    """The FE cross-check package (OpenSeesPy underneath)."""
    require_module("openseespy.opensees", "install it with `pip install parastiff[fe]` and Debian's libblas3 liblapack3")
    from parastiff import fe

    return fe


@pytest.fixture
def meshcat():
    """The meshcat module (the viewer's optional dependency)."""
    return require_module("meshcat", "pip install parastiff[viewer]")


@pytest.fixture(scope="session")
def paper_mech() -> parastiff.Mechanism:
    """The built-in paper 6-SPS."""
    return parastiff.load("paper_6sps")


@pytest.fixture(scope="session")
def all_mechs() -> dict[str, parastiff.Mechanism]:
    """Every built-in model, loaded once."""
    return {name: parastiff.load(name) for name in parastiff.builtin_names()}
