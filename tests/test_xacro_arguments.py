"""xacro arguments from Python (``load(..., xacro_args=...)``) and from every command that takes a model (``--xacro-arg``)."""

from __future__ import annotations

import tomllib
from pathlib import Path

import numpy as np
import pytest

import parastiff
from parastiff.cli import main

ROOT = Path(__file__).resolve().parents[1]
TEMPLATE = ROOT / "xacro" / "stewart_gough.urdf.xacro"


def builtin_args(name: str) -> dict[str, str]:
    return tomllib.loads((ROOT / "xacro" / "models.toml").read_text())[name]["args"]


def test_the_template_with_a_built_in_models_arguments_is_that_model():
    """The same arguments through xacro_args give the K of the model `parastiff build` wrote, to rounding of its printed digits."""
    mech = parastiff.load(TEMPLATE, xacro_args=builtin_args("hexapod_6ups"))
    built = parastiff.load("hexapod_6ups")
    pose = built.home_pose.as_vector() + [0.01, -0.02, 0.01, 0.05, 0.02, -0.03]
    k, k_built = mech.at(pose).stiffness_matrix, built.at(pose).stiffness_matrix
    assert np.linalg.norm(k - k_built) / np.linalg.norm(k_built) < 1e-12  # the same xacro run, the same numbers


def test_numbers_are_passed_as_xacro_writes_them():
    mech = parastiff.load(TEMPLATE, xacro_args={"height": 0.5, "limb_types": "SPS,SPS,SPS,SPS,SPS,SPS"})
    assert mech.home_pose.position[2] == 0.5 and [limb.type for limb in mech.limbs] == ["SPS"] * 6


@pytest.mark.parametrize(
    ("xacro_args", "message"),
    [
        (["height:=0.5"], "xacro_args must be a mapping of argument names to values"),
        ({"1height": "0.5"}, "an argument name must be an identifier"),
        ({"height": True}, "height must be a string or a number"),
    ],
)
def test_bad_xacro_arguments_are_refused(xacro_args, message):
    with pytest.raises(parastiff.InvalidInputError, match=message):
        parastiff.load(TEMPLATE, xacro_args=xacro_args)


def test_xacro_arguments_for_a_file_that_is_not_xacro_are_refused():
    with pytest.raises(
        parastiff.InvalidInputError, match=r"hexapod_6ups\.urdf: xacro arguments \(height\) given, but the file is not a \.xacro file"
    ):
        parastiff.load(ROOT / "models" / "hexapod_6ups.urdf", xacro_args={"height": "0.5"})


def test_every_command_that_takes_a_model_takes_xacro_arguments(capsys):
    assert main(["info", str(TEMPLATE), "--xacro-arg", "height:=0.5", "--xacro-arg", "platform_beta0:=90", "--json"]) == 0
    assert '"home_pose": [\n    0.0,\n    0.0,\n    0.5,' in capsys.readouterr().out
    assert main(["check", str(TEMPLATE), "--xacro-arg", "height:=0.5"]) == 0
    assert capsys.readouterr().out.rstrip().endswith("loads")
    assert main(["analyze", str(TEMPLATE), "--xacro-arg", "height:=0.5", "--json"]) == 0
    capsys.readouterr()


def test_a_bad_xacro_argument_on_the_command_line_is_one_line(capsys):
    with pytest.raises(SystemExit) as done:
        main(["info", str(TEMPLATE), "--xacro-arg", "height=0.5"])
    assert done.value.code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["parastiff info: error: argument --xacro-arg: expected NAME:=VALUE, got 'height=0.5'"]
