"""CLI vocabulary: values with a leading minus, the sweep's MODEL/--pose and their older spellings."""

from __future__ import annotations

import json

import numpy as np
import pytest

from parastiff.cli import main
from parastiff.cli.argparser import join_negative_values
from parastiff.cli.main import build_parser

SWEEP_AXIS = ("--axis", "x=-0.05:0.05:5", "--axis", "yaw=-0.2:0.2:3")


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


@pytest.mark.parametrize(
    ("argv", "joined"),
    [
        (["--range", "-0.3,0.3"], ["--range=-0.3,0.3"]),
        (["--x", "-0.05", "--y", "0.1"], ["--x=-0.05", "--y", "0.1"]),
        (["--pose", "-pi/9,0,0.43,0,0,0"], ["--pose=-pi/9,0,0.43,0,0,0"]),
        (["--range", "-.5"], ["--range=-.5"]),
        (["--range", "--steps", "3"], ["--range", "--steps", "3"]),  # an option, not a value: argparse reports it
        (["--steps", "-3"], ["--steps", "-3"]),  # not a number option: left to argparse
        (["--range=-0.3,0.3"], ["--range=-0.3,0.3"]),
        (["--", "--range", "-0.3"], ["--", "--range", "-0.3"]),
    ],
)
def test_join_negative_values(argv, joined):
    assert join_negative_values(argv, {"--range", "--x", "--y", "--pose"}) == joined


def test_map_range_with_a_leading_minus_as_a_separate_token(tmp_path, capsys):
    code, _, err = run(capsys, "map", "--range", "-0.3,0.2", "--steps", "5,3", "--out", str(tmp_path / "m"), "--no-png")
    assert code == 0, err
    data = np.load(tmp_path / "m.npz")
    # both axes run from -0.3 to 0.2 exactly (np.linspace keeps its end points); poses are (len(v), len(u), 6)
    assert data["poses"].shape == (3, 5, 6)
    assert data["poses"][0, 0, :2].tolist() == [-0.3, -0.3] and data["poses"][-1, -1, :2].tolist() == [0.2, 0.2]


def test_an_abbreviated_number_option_takes_a_leading_minus_too(tmp_path, capsys):
    code, _, err = run(capsys, "map", "--ran", "-0.3,0.2", "--steps", "5,3", "--out", str(tmp_path / "m"), "--no-png")
    assert code == 0, err
    assert np.load(tmp_path / "m.npz")["poses"][0, 0, :2].tolist() == [-0.3, -0.3]


def test_map_fixed_coordinate_with_a_leading_minus(tmp_path, capsys):
    code, _, err = run(
        capsys, "map", "--plane", "yz", "--x", "-0.05", "--range", "0.02", "--steps", "3", "--out", str(tmp_path / "m"), "--no-png"
    )
    assert code == 0, err
    poses = np.load(tmp_path / "m.npz")["poses"]
    assert np.all(poses[..., 0] == -0.05)  # the value given, stored as is


def test_analyze_pose_and_wrench_with_a_leading_minus(capsys):
    code, out, err = run(capsys, "analyze", "--pose", "-0.01,0,0.43,0,0,0", "--wrench", "-1,0,0,0,0,0", "--json")
    assert code == 0, err
    payload = json.loads(out)
    assert payload["pose"] == pytest.approx([-0.01, 0, 0.43, 0, 0, 0], abs=1e-15)  # closed loop reproduces the pose
    assert payload["wrench"] == [-1.0, 0.0, 0.0, 0.0, 0.0, 0.0]


def test_analyze_pose_in_pi_with_a_leading_minus(capsys):
    code, out, err = run(capsys, "analyze", "--pose", "0,0,0.43,-pi/18,0,0", "--json")
    assert code == 0, err
    assert json.loads(out)["pose"][3] == pytest.approx(-np.pi / 18, abs=1e-15)


def test_wrench_declared_once_with_one_default():
    parser = build_parser()
    subparsers = next(a for a in parser._actions if a.dest == "command").choices
    for name in ("analyze", "map", "sweep", "view", "validate"):
        (wrench,) = [a for a in subparsers[name]._actions if "--wrench" in a.option_strings]
        assert wrench.default == "0,0,-1,0,0,0" and "fx,fy,fz,mx,my,mz [N, N m]" in wrench.help


def test_sweep_help_shows_model_and_pose_not_the_older_spellings():
    subparsers = next(a for a in build_parser()._actions if a.dest == "command").choices
    text = subparsers["sweep"].format_help()
    assert "--pose POSE" in text and "[model]" in text
    assert "--model" not in text and "--at" not in text


def _sweep(capsys, *argv):
    code, out, err = run(capsys, "sweep", *argv, *SWEEP_AXIS, "--json")
    assert code == 0, err
    return json.loads(out)


def test_sweep_new_and_older_spellings_agree(capsys):
    new = _sweep(capsys, "paper_6sps", "--pose", "0,0,0.45,0,0,0")
    old = _sweep(capsys, "--model", "paper_6sps", "--at", "0,0,0.45,0,0,0")
    assert new == old
    assert new["model"] == "paper_6sps" and len(new["results"]) == 1
    result = new["results"][0]
    assert result["poses"] == 15 and result["reachable_fraction"] == 1.0
    assert result["worst_pose"][2] == 0.45  # the fixed z, copied into every pose


def test_sweep_pose_by_name_fills_the_rest_from_the_home_pose(capsys):
    by_name = _sweep(capsys, "--pose", "z=0.45")
    full = _sweep(capsys, "--pose", "0,0,0.45,0,0,0")  # paper_6sps home pose: 0, 0, 0.43, 0, 0, 0
    assert by_name == full


def test_sweep_pose_with_a_leading_minus(capsys):
    payload = _sweep(capsys, "--pose", "-0.01,0,0.43,0,0,0", "--wrench", "-1,0,0,0,0,0")
    assert payload["results"][0]["poses"] == 15


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["paper_6sps", "--model", "hexapod_6ups"], "give MODEL once"),
        (["--pose", "0,0,0.43,0,0,0", "--at", "0,0,0.44,0,0,0"], "give --pose once"),
        (["--at", "0,0,0.43"], "--at needs 6 comma-separated numbers"),
        (["--pose", "q=1"], "--pose: 'q=1' is not name=value"),
    ],
)
def test_sweep_option_errors_are_one_line(capsys, argv, message):
    code, _, err = run(capsys, "sweep", *argv, *SWEEP_AXIS)
    assert code == 2
    assert message in err and err.count("\n") == 1


def test_info_says_by_how_much_joint_axes_miss_and_that_they_were_idealised(tmp_path, capsys, ups_text):
    # leg1's U joint moved 2e-7 m along its second axis: within the default tolerance (1e-6 of the
    # mechanism's size), analysed as an ideal U; info names the miss (to rounding: 1e-12 m) and the tolerance.
    import json

    text = ups_text.replace(
        '<child link="leg1_tube"/>\n    <origin rpy="0 0 0" xyz="0 0 0"/>',
        '<child link="leg1_tube"/>\n    <origin rpy="0 0 0" xyz="0 0 2e-07"/>',
        1,
    )
    assert text != ups_text
    urdf = tmp_path / "near.urdf"
    urdf.write_text(text, encoding="utf-8")
    assert main(["info", str(urdf), "--json"]) == 0
    limbs = json.loads(capsys.readouterr().out)["limbs"]
    assert abs(limbs[0]["axis_miss"] - 2e-7) < 1e-12 and limbs[0]["axis_tolerance"] > 2e-7
    assert max(limb["axis_miss"] for limb in limbs[1:]) < 1e-12  # rounding of the file's numbers
    assert main(["info", str(urdf)]) == 0
    out = capsys.readouterr().out
    assert "joint axes: in 1 of 6 limbs the revolute axes of a U or S joint miss each other (most: leg1, 2e-07 m" in out
    assert main(["info", "paper_6sps"]) == 0
    assert "joint axes:" not in capsys.readouterr().out  # the built-in models' axes meet exactly
