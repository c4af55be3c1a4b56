"""parastiff map --index: the registry of map indices, the loaded indices through the batch path, the default unchanged."""

from __future__ import annotations

import json

import numpy as np
import pytest

import parastiff
from parastiff.cli.main import main
from parastiff.errors import InvalidInputError
from parastiff.loads.batch import analyze_many_loaded
from parastiff.payload import Payload
from parastiff.workspace.map_indices import MAP_INDICES, map_index
from parastiff.workspace.maps import index_map

pytest.importorskip("numba")


def test_the_default_index_leaves_the_map_files_as_they_were(tmp_path) -> None:  # type: ignore[no-untyped-def]
    a, b = tmp_path / "a", tmp_path / "b"
    assert main(["map", "paper_6sps", "--steps", "9", "--no-png", "--out", str(a)]) == 0
    assert main(["map", "paper_6sps", "--steps", "9", "--no-png", "--index", "vwi", "--out", str(b)]) == 0
    assert (tmp_path / "a.csv").read_bytes() == (tmp_path / "b.csv").read_bytes()
    assert (tmp_path / "a.npz").read_bytes() == (tmp_path / "b.npz").read_bytes()


def test_the_safety_factor_map_is_the_loaded_batch(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    mech = parastiff.load("paper_6sps")
    payload = Payload(50.0, np.array([0.0, 0.0, 0.05]))
    wrench = np.array([0.0, 0.0, -2e4, 0.0, 0.0, 0.0])
    m = index_map(mech, "safety_factor", "xy", [-0.05, 0.05, -0.05, 0.05], 7, wrench, gravity=True, payload=payload)
    res = analyze_many_loaded(mech, m.poses.reshape(-1, 6), wrench, gravity=True, payload=payload, stiffness=True)
    np.testing.assert_array_equal(m.vwi.ravel(), res.safety_factor)  # the same numbers, reshaped
    out = tmp_path / "sf"
    args = ["map", "paper_6sps", "--index", "safety_factor", "--gravity", "--payload", "50,0,0,0.05", "--wrench", "0,0,-2e4,0,0,0"]
    assert main([*args, "--steps", "7", "--range", "0.05", "--no-png", "--out", str(out), "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["index"] == "safety_factor" and summary["best"]["safety_factor"] == pytest.approx(np.nanmax(m.vwi), rel=1e-12)
    assert "safety_factor [1]" in (tmp_path / "sf.csv").read_text()


def test_the_stiffness_change_is_of_the_order_of_the_leg_strain() -> None:
    # 80 kN down on the machining hexapod: leg strains ~3e-4; lambda_min changes by that order, downwards.
    mech = parastiff.load("machining_hexapod")
    m = index_map(mech, "stiffness_change", "xy", [-0.05, 0.05, -0.05, 0.05], 5, [0.0, 0.0, -8e4, 0.0, 0.0, 0.0], gravity=True)
    assert np.isfinite(m.vwi).all()
    assert (-1e-2 < m.vwi).all() and (m.vwi < 0.0).all()


def test_every_index_is_registered_in_one_place_and_a_bad_one_is_named() -> None:
    assert list(MAP_INDICES)[:4] == ["vwi", "safety_factor", "stiffness_change", "f1"]  # then tests/test_design.py's
    with pytest.raises(InvalidInputError, match="indices: vwi, safety_factor, stiffness_change, f1, min_translational_stiffness"):
        map_index("f2")


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--index", "nope"], "is not a map index"),
        (["--index", "safety_factor", "--payload", "5,0,0,0"], "--payload weighs only under gravity"),
        (["--gravity"], "--gravity and --payload load the loaded indices only"),
        (["--index", "f1", "--gravity"], "--index f1 takes --payload (its mass) but not --gravity"),
    ],
)
def test_bad_index_options_are_one_line_errors(tmp_path, capsys, args, message) -> None:  # type: ignore[no-untyped-def]
    assert main(["map", "paper_6sps", "--steps", "5", "--no-png", "--out", str(tmp_path / "m"), *args]) == 2
    assert message in capsys.readouterr().err


def test_the_first_frequency_map_is_the_single_pose_modes_with_the_payload() -> None:
    # f1 of a grid point against cfg.modes() at the same pose: the batched and single-pose mass
    # matrices and eigensolves, 1e-10 relative (their agreement is ~1e-14 measured).
    mech = parastiff.load("paper_6sps")
    payload = Payload(20.0, np.array([0.0, 0.0, 0.05]))
    m = index_map(mech, "f1", "xy", [-0.04, 0.04, -0.03, 0.03], (5, 4), payload=payload)
    j, i = 1, 3
    cfg = mech.at(np.asarray(m.poses[j, i]))
    expected = cfg.modes(payload=payload).frequencies[0]
    assert m.vwi[j, i] == pytest.approx(expected, rel=1e-10)
    assert np.isfinite(m.vwi).all()
