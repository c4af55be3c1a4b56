"""The CLI, called as main([...])."""

from __future__ import annotations

import json

import numpy as np
import pytest

from parastiff.cli import main
from parastiff.model.paper import TABLE2

from . import reference


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_analyze_json_defaults_to_paper_pose1(capsys):
    code, out, err = run(capsys, "analyze", "--json")
    assert code == 0 and err == ""
    payload = json.loads(out)
    for key in ("stiffness_matrix", "deflection", "limbs", "strain_energy_total", "vwi", "pose", "wrench"):
        assert key in payload
    assert payload["pose"] == pytest.approx(list(TABLE2[0].pose), abs=1e-15)
    assert payload["wrench"] == list(TABLE2[0].wrench)
    ref = reference.analyse(TABLE2[0].pose, TABLE2[0].wrench)
    assert np.allclose(payload["deflection"], ref["D"], rtol=0, atol=1e-9 * np.abs(ref["D"]).max())
    assert np.array(payload["stiffness_matrix"]).shape == (6, 6)
    limb = payload["limbs"][0]
    assert set(limb) >= {"name", "type", "length", "force", "strain_energy", "base_point", "platform_point"}
    assert limb["type"] == "SPS"


def test_analyze_text_report_in_mm(capsys):
    code, out, _ = run(capsys, "analyze", "paper_6sps", "--pose", "0,0,0.43,pi/9,pi/9,0", "--wrench", "1,1,-1,1,1,1", "--unit", "mm")
    assert code == 0
    assert "x, y, z = 0, 0, 430 mm" in out
    assert "VWI" in out and "leg6" in out and "strain energy total" in out
    ref = reference.analyse(TABLE2[3].pose, TABLE2[3].wrench)
    assert f"{ref['D'][0] * 1000: .6e}" in out  # dx printed in mm


def test_info_lists_limbs_and_mobility(capsys):
    code, out, _ = run(capsys, "info", "spherical_3ups_3us")
    assert code == 0
    assert "mobility: 3 DOF" in out
    assert "us1      US" in out and "ups1     UPS" in out


def test_info_json(capsys):
    code, out, _ = run(capsys, "info", "hexapod_6ups_hanging", "--json")
    info = json.loads(out)
    assert info["layout"] == "hanging" and info["mobility"] == 6 and len(info["limbs"]) == 6


def test_build_to_a_folder(capsys, tmp_path):
    code, out, _ = run(capsys, "build", "stewart_6_3", "--out", str(tmp_path))
    assert code == 0 and (tmp_path / "stewart_6_3.urdf").is_file()
    assert "wrote" in out


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["analyze", "--pose", "0,0,0.9,0,0,0"], "outside its stroke"),
        (["analyze", "--wrench", "1,2,3"], "--wrench needs 6 comma-separated numbers, got 3"),
        (["analyze", "--pose", "0,0,nan,0,0,0"], "not finite"),
        (["analyze", "nope_model"], "no model file and no built-in model named 'nope_model'"),
        (["analyze", "--pose", "roll=0.1"], "6 DOF"),
    ],
)
def test_errors_are_one_line_and_exit_2(capsys, argv, message):
    code, _, err = run(capsys, *argv)
    assert code == 2
    assert message in err
    assert err.count("\n") == 1 and "Traceback" not in err


def test_usage_error_is_one_line(capsys):
    with pytest.raises(SystemExit) as info:
        main(["analyze", "--unit", "km"])
    assert info.value.code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "invalid choice" in err
