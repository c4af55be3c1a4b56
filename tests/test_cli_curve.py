"""parastiff curve: the CSV holds the API's numbers, both files are written, bad options are refused."""

from __future__ import annotations

import csv

import numpy as np
import pytest

import parastiff
from parastiff.cli.main import main

WRENCH = "2e5,0,-5e5,0,0,0"


def test_the_curve_files_hold_the_exact_and_linear_deflections(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    base = tmp_path / "curve"
    assert main(["curve", "paper_6sps", "--wrench", WRENCH, "--scale", "0:4:9", "--out", str(base)]) == 0
    assert "wrote" in capsys.readouterr().out
    assert base.with_suffix(".png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    rows = list(csv.DictReader(base.with_suffix(".csv").open()))
    assert len(rows) == 9 and float(rows[0]["scale"]) == 0.0
    mech = parastiff.load("paper_6sps")
    cfg = mech.at(mech.home_pose)
    w = np.array([2e5, 0, -5e5, 0, 0, 0])
    exact = cfg.analyze_loaded(w * 2.5, gravity=None).nonlinear_deflection
    row = rows[5]  # lambda = 2.5
    # The curve reaches lambda = 2.5 from lambda = 2 and analyze_loaded from the unloaded pose:
    # two Newton runs to the same root, equal to its rounding (1e-12 of the deflection).
    got = np.array([float(row[f"exact_{c}"]) for c in ("dx", "dy", "dz", "rx", "ry", "rz")])
    np.testing.assert_allclose(got, exact, rtol=0, atol=1e-12 * np.abs(exact).max())
    linear = np.array([float(row[f"linear_{c}"]) for c in ("dx", "dy", "dz", "rx", "ry", "rz")])
    expected = np.linalg.solve(cfg.stiffness_matrix, w * 2.5)
    # Two solves of the same system in another order: rounding, 1e-14 of the largest component.
    np.testing.assert_allclose(linear, expected, rtol=0, atol=1e-14 * np.abs(expected).max())


@pytest.mark.parametrize(
    ("scale", "message"),
    [
        ("0:10", "--scale must be START:STOP:COUNT"),
        ("0:10:1", "COUNT must be from 2 to"),
        ("5:1:10", "STOP must not be below START"),
        ("0:10:x", "COUNT must be a whole number"),
    ],
)
def test_bad_scales_are_refused_in_one_line(tmp_path, capsys, scale, message) -> None:  # type: ignore[no-untyped-def]
    assert main(["curve", "--scale", scale, "--out", str(tmp_path / "c")]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1
    assert not list(tmp_path.iterdir())


def _json_limit(capsys, wrench: str, tmp_path) -> dict | None:  # type: ignore[no-untyped-def]
    import json

    assert main(["curve", "paper_6sps", "--wrench", wrench, "--json", "--no-png", "--out", str(tmp_path / "c")]) == 0
    captured = capsys.readouterr()
    assert captured.err == ""  # no numpy warning, nothing else, reaches the user
    return json.loads(captured.out)["limit"]


def test_the_exact_path_stops_at_the_first_limit_and_names_it(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    # paper_6sps: steel rods of 60 mm (A = 2.83e-3 m^2, yield 355 MPa: F_y = 1.004e6 N), stroke [0.3, 0.6] m.
    assert _json_limit(capsys, "0,0,-1e3,0,0,0", tmp_path) is None  # 10 kN at most: far from every limit
    yielded = _json_limit(capsys, "0,0,-1e6,0,0,0", tmp_path)
    assert yielded is not None and yielded["kind"] == "yield" and yielded["limb"] == "leg1"
    # The path stops at the first sample whose leg force passes F_y: the one before it carries less.
    mech = parastiff.load("paper_6sps")
    curve = mech.home().load_deflection_curve([0, 0, -1e6, 0, 0, 0], np.linspace(0, 10, 50))
    stop = int(np.flatnonzero(curve.scales == curve.limit)[0])
    assert np.isnan(curve.nonlinear[stop:]).all() and np.isfinite(curve.nonlinear[:stop]).all()
    assert np.abs(curve.tensions[stop - 1]).max() < 1.0042e6 < 1.0 / 0.975 * np.abs(curve.tensions[stop - 1]).max() * 1.2
    # Beyond any material: the legs' lengths leave their stroke first; past floating point, no equilibrium.
    assert _json_limit(capsys, "0,0,-1e14,0,0,0", tmp_path)["kind"] == "length"
    assert _json_limit(capsys, "0,0,-1e300,0,0,0", tmp_path)["kind"] == "equilibrium"


def test_a_first_load_no_configuration_carries_is_one_line_and_exit_2(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    code = main(["curve", "paper_6sps", "--wrench", "0,0,-1e10,0,0,0", "--scale", "1:2:3", "--out", str(tmp_path / "c")])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1
    assert "no configuration carries the first load of the path" in err and "leg leg1" in err
    assert not (tmp_path / "c.csv").exists()


@pytest.mark.parametrize(
    "command",
    [
        ["analyze", "paper_6sps", "--wrench", "1e300,1e300,1e300,1e300,1e300,1e300", "--json"],
        ["analyze", "paper_6sps", "--wrench", "0,0,-1e308,0,0,0"],
        ["analyze", "paper_6sps", "--wrench", "1e-320,0,0,0,0,0", "--json"],
        ["curve", "paper_6sps", "--wrench", "0,0,-1e300,0,0,0", "--json", "--no-png"],
        ["curve", "paper_6sps", "--wrench", "0,0,-1e14,0,0,0", "--no-png"],
    ],
    ids=["analyze-1e300", "analyze-1e308-text", "analyze-subnormal", "curve-1e300", "curve-1e14"],
)
def test_extreme_loads_print_no_numpy_warning(command, tmp_path) -> None:  # type: ignore[no-untyped-def]
    # A real process: in-process, pytest would collect a warning before it reached stderr.
    import subprocess
    import sys

    if command[0] == "curve":
        command = [*command, "--out", str(tmp_path / "c")]
    done = subprocess.run([sys.executable, "-m", "parastiff", *command], capture_output=True, text=True, timeout=300, check=False)
    assert done.returncode == 0, done.stderr
    assert done.stderr == ""
