"""FE options, error measure and the optional-dependency error (no FE run needed)."""

from __future__ import annotations

import sys

import numpy as np
import pytest

from parastiff import InvalidInputError, OptionalDependencyError
from parastiff.fe import FEOptions, FramePlatform, ShellPlatform, relative_errors
from parastiff.fe.engine import opensees

pytestmark = pytest.mark.slow  # OpenSees: slow by nature, outside the daily loop (-m 'not slow')


def test_options_reject_bad_values():
    with pytest.raises(InvalidInputError, match="beam, truss"):
        FEOptions(element="shell")
    with pytest.raises(InvalidInputError, match="truss limb is one bar"):
        FEOptions(element="truss", elements_per_limb=2)
    with pytest.raises(InvalidInputError, match="elements per limb"):
        FEOptions(elements_per_limb=0)
    with pytest.raises(InvalidInputError, match="thickness"):
        ShellPlatform(thickness=-0.01)
    with pytest.raises(InvalidInputError, match="diameter"):
        FramePlatform(diameter=float("nan"))
    with pytest.raises(InvalidInputError, match="joint stiffness"):
        FEOptions(joint_stiffness=0.0)


def test_ideal_flag_and_description():
    assert FEOptions().ideal
    assert not FEOptions(joint_stiffness=1e9).ideal
    assert not FEOptions(platform=ShellPlatform(0.02)).ideal
    assert "shell plate h=20 mm" in FEOptions(platform=ShellPlatform(0.02)).describe()


def test_relative_errors_use_norm_for_near_zero_components():
    analytic = np.array([1e-20, 0.0, -2.0])
    fe = np.array([3e-20, 1e-18, -2.002])
    errors, near_zero = relative_errors(analytic, fe)
    assert near_zero.tolist() == [True, True, False]
    assert errors[2] == pytest.approx(1e-3, rel=1e-9)  # own magnitude
    assert errors[0] == pytest.approx(2e-20 / 2.0, rel=1e-9)  # against the norm, not 200 %
    assert errors[1] == pytest.approx(1e-18 / 2.0, rel=1e-9)


def test_relative_errors_weights_make_rotations_comparable():
    analytic = np.array([0, 0, 1e-9, 1e-9, 0, 0])
    fe = analytic * 1.01
    errors, near_zero = relative_errors(analytic, fe, (1, 1, 1, 0.15, 0.15, 0.15))
    assert not near_zero[3] and near_zero[0]
    assert errors[2] == pytest.approx(0.01) and errors[3] == pytest.approx(0.01)


def test_zero_reference_vector():
    errors, _ = relative_errors(np.zeros(3), np.array([0.0, 1.0, 0.0]))
    assert errors.tolist() == [0.0, np.inf, 0.0]


def test_missing_opensees_raises_with_install_hint(monkeypatch):
    monkeypatch.setitem(sys.modules, "openseespy.opensees", None)  # makes `import openseespy.opensees` raise ImportError
    with pytest.raises(OptionalDependencyError, match=r"pip install parastiff\[fe\].*libblas3 liblapack3"):
        opensees()
