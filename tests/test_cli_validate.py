"""``parastiff validate``: the comparison report, its JSON and its exit status."""

from __future__ import annotations

import json

import pytest

from parastiff.cli.main import main

from .conftest import require_module

pytestmark = pytest.mark.slow  # OpenSees: slow by nature, outside the daily loop (-m 'not slow')


@pytest.fixture(autouse=True)
def _fe():
    require_module("openseespy.opensees", "install it with `pip install parastiff[fe]` and Debian's libblas3 liblapack3")


def test_paper_table(capsys):
    assert main(["validate", "--paper"]) == 0
    out = capsys.readouterr().out
    for number in range(1, 6):
        assert f"pose {number}:" in out
    assert out.count("paper: FEA (ANSYS)") == 5 and out.count("limb forces [N]") == 5
    assert "dx [mm]" in out


def test_paper_json_agrees_to_1e9():
    import contextlib
    import io

    buffer = io.StringIO()
    with contextlib.redirect_stdout(buffer):
        assert main(["validate", "--paper", "--json", "--element", "truss"]) == 0
    payload = json.loads(buffer.getvalue())
    assert len(payload["cases"]) == 5 and len(payload["paper_table3"]) == 5
    assert payload["max_relative_error"] < 1e-9  # ideal FE model: rounding only
    assert payload["paper_table3"][0]["relative_error"][0] is None  # near-zero in the paper: a dash, not a number


def test_one_pose_and_tolerance_exit_status(capsys):
    args = ["validate", "hexapod_6ups", "--pose", "0.01,0,0.42,0.1,0,pi/9", "--wrench", "10,0,-100,0,5,0"]
    assert main([*args, "--tolerance", "1e-9"]) == 0
    assert main([*args, "--platform", "frame", "--tolerance", "1e-2"]) == 1  # a flexible platform is far from the ideal model
    assert "beam frame d=50 mm" in capsys.readouterr().out


def test_spherical_model_orientation_only(capsys):
    assert main(["validate", "spherical_3ups_3us", "--pose", "roll=0.1,pitch=0,yaw=0.2", "--tolerance", "1e-9"]) == 0


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["validate", "--paper", "hexapod_6ups"], "--paper runs on paper_6sps"),
        (["validate", "--paper", "--pose", "0,0,0.4,0,0,0"], "Table 2 poses"),
        (["validate", "--effects"], "--effects needs --paper"),
        (["validate", "--element", "truss", "--elements-per-limb", "2"], "truss limb is one bar"),
        (["validate", "--platform", "shell", "--thickness", "-1"], "thickness"),
    ],
)
def test_bad_options_exit_2(capsys, argv, message):
    assert main(argv) == 2
    assert message in capsys.readouterr().err


def test_no_opensees_banner_reaches_stderr_at_exit():
    # OpenSees prints "Process 0 Terminating" from C++ when the process ends; nothing of
    # it may reach the terminal: a real validate run in a fresh process leaves stderr empty.
    require_module("openseespy.opensees", "pip install parastiff[fe] (and Debian's libblas3 liblapack3)")
    import subprocess
    import sys

    done = subprocess.run(
        [sys.executable, "-m", "parastiff", "validate", "--pose", "0,0,0.43,0,0,0"], capture_output=True, text=True, timeout=120
    )
    assert done.returncode == 0
    assert done.stderr == ""
