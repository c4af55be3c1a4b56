"""parastiff modes and parastiff view --mode."""

from __future__ import annotations

import json

import numpy as np
import pytest

import parastiff
from parastiff.cli.main import main
from parastiff.payload import Payload


def test_modes_json_has_the_frequencies_shapes_and_effective_masses(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["modes", "hexapod_6ups", "--pose", "0.01,0,0.44,0.02,0,0.03", "--payload", "20,0,0,0.05", "--json"]) == 0
    payload = json.loads(capsys.readouterr().out)
    cfg = parastiff.load("hexapod_6ups").at([0.01, 0, 0.44, 0.02, 0, 0.03])
    expected = cfg.modes(payload=Payload(20.0, np.array([0.0, 0.0, 0.05])))
    # The same computation printed through JSON's shortest round-trip floats: equal.
    assert payload["frequencies"] == expected.frequencies.tolist()
    assert np.array(payload["mode_shapes"]).shape == (6, 6) and np.array(payload["effective_masses"]).shape == (6, 6)
    assert payload["frequencies"] == sorted(payload["frequencies"])
    assert set(payload["leg_energy"]) == {f"leg{i}" for i in range(1, 7)}


def test_modes_table_and_gravity(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["modes", "paper_6sps"]) == 0
    out = capsys.readouterr().out
    assert "6 idle freedoms condensed" in out and "x translation" in out and "effective modal mass" in out
    assert main(["modes", "hexapod_6ups", "--payload", "20,0,0,0.05", "--gravity"]) == 0
    assert "loaded tangent stiffness" in capsys.readouterr().out
    assert main(["modes", "hexapod_6ups", "--payload", "20,0,0"]) == 2
    assert "--payload takes 4 or 10 numbers" in capsys.readouterr().err


def test_view_mode_writes_a_static_animation_and_prints_the_scale(tmp_path, capsys: pytest.CaptureFixture[str]) -> None:  # type: ignore[no-untyped-def]
    pytest.importorskip("meshcat")
    out = tmp_path / "mode.html"
    assert main(["view", "paper_6sps", "--mode", "2", "--frames", "8", "--static", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "mode 2:" in printed and "shape drawn x" in printed and "largest platform joint displacement 15 mm" in printed
    assert out.stat().st_size > 10000
    assert main(["view", "paper_6sps", "--mode", "7", "--static", str(tmp_path / "x.html")]) == 2
    assert "--mode must be 1 to 6" in capsys.readouterr().err


def test_a_mode_animation_swings_the_platform_along_the_shape() -> None:
    from parastiff.viewer.mode_animation import mode_factor, mode_poses

    cfg = parastiff.load("hexapod_6ups").home()
    shape = cfg.modes().modal.mode_shapes[0]
    factor = mode_factor(cfg, shape, 0.01)
    poses = mode_poses(cfg, shape, factor, 8)
    # Frame 2 of 8 is the quarter period: the full swing, sin = 1; its translation is factor * dp.
    np.testing.assert_allclose(poses[2, :3] - poses[0, :3], factor * shape[:3], atol=1e-15)
    np.testing.assert_allclose(poses[0], cfg.pose.as_vector(), atol=1e-15)
