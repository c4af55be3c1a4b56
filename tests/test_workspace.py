"""Workspace grids, VWI maps and their files, Figure 7's claims, the CLI map command."""

from __future__ import annotations

import numpy as np
import pytest

from parastiff.batch.kernels import status
from parastiff.cli.main import main
from parastiff.errors import InvalidInputError
from parastiff.stiffness.indices import NORMALISED_WRENCH, VERTICAL_WRENCH
from parastiff.workspace import WorkspaceGrid, plane_grid, save_csv, save_npz, vwi_map
from parastiff.workspace.figure7 import figure7_maps

from .conftest import require_module

RTOL = 1e-10  # same agreement as the batched path against the single-pose path


def test_grid_slices_are_the_product_in_c_order():
    grid = WorkspaceGrid.product({"x": [0.0, 0.1], "yaw": [0.0, 0.2, 0.4]}, [0, 0, 0.43, 0, 0, 0])
    assert grid.shape == (2, 3) and grid.size == 6
    poses = grid.poses()
    np.testing.assert_array_equal(poses[:, 0], [0, 0, 0, 0.1, 0.1, 0.1])
    np.testing.assert_array_equal(poses[:, 5], [0, 0.2, 0.4] * 2)
    np.testing.assert_array_equal(grid.poses(2, 5), poses[2:5])
    assert list(grid.chunks(4)) == [(0, 4), (4, 6)]


@pytest.mark.parametrize(
    "plane, ranges, steps",
    [("xw", (0, 1, 0, 1), 3), ("xy", (1, 0, 0, 1), 3), ("xy", (0, 1, 0, 1), 1), ("xy", (0, 1, 0), 3)],
)
def test_bad_grid_raises(plane, ranges, steps):
    with pytest.raises(InvalidInputError):
        plane_grid(plane, np.zeros(6), ranges, steps)


def test_map_points_agree_with_single_pose_path(paper_mech):
    m = vwi_map(paper_mech, "xy", (-0.3, 0.3, -0.2, 0.2), steps=(13, 9), wrench=NORMALISED_WRENCH)
    assert m.vwi.shape == (9, 13)
    for j, i in [(0, 0), (4, 6), (8, 12), (2, 9)]:
        pose = [m.u[i], m.v[j], 0.43, 0, 0, 0]
        np.testing.assert_allclose(m.poses[j, i], pose, atol=1e-15)
        if m.status[j, i] == status.OK:
            assert m.vwi[j, i] == pytest.approx(paper_mech.at(pose).analyze(NORMALISED_WRENCH).vwi, rel=RTOL)
    assert 0 < m.reachable_fraction < 1, "a +-0.3 m square should reach past the strokes"


def test_files_hold_the_map(paper_mech, tmp_path):
    m = vwi_map(paper_mech, "roll-pitch", (-1, 1, -1, 1), steps=11)
    data = np.load(save_npz(m, tmp_path / "m.npz"))
    np.testing.assert_array_equal(data["vwi"], m.vwi)
    assert str(data["plane"]) == "roll-pitch"
    rows = np.genfromtxt(save_csv(m, tmp_path / "m.csv"), delimiter=",", skip_header=2)
    assert rows.shape == (121, 10)
    np.testing.assert_allclose(rows[:, 3], m.vwi.ravel(), rtol=1e-9)  # written with 10 significant digits


def test_figure7_claims(paper_mech):
    # The paper: under the vertical load the stiffness is best at the centre and
    # symmetrical (7a, 7c); under the normalised wrench the optimum moves away (7b, 7d).
    maps = figure7_maps(paper_mech, steps=41)
    for key in "ac":
        u, v, _ = maps[key].best()
        assert (u, v) == (0.0, 0.0)
        vwi = maps[key].vwi
        # the layout is symmetric about the x-z plane: VWI(x, y) = VWI(x, -y) and,
        # under a vertical load, VWI(roll, pitch) = VWI(-roll, pitch)
        mirrored = vwi[::-1, :] if key == "a" else vwi[:, ::-1]
        np.testing.assert_allclose(vwi, mirrored, rtol=1e-9, equal_nan=True)
    for key in "bd":
        u, v, _ = maps[key].best()
        assert np.hypot(u, v) > 0.05
    assert maps["a"].wrench.tolist() == VERTICAL_WRENCH.tolist()


def test_cli_map_writes_three_files(tmp_path, capsys):
    require_module("matplotlib", "pip install parastiff[plot]")
    out = tmp_path / "vwi"
    code = main(["map", "paper_6sps", "--plane", "xy", "--z", "0.43", "--range=-0.3,0.3", "--steps", "21", "--out", str(out)])
    assert code == 0
    for suffix in (".npz", ".csv", ".png"):
        assert (out.with_suffix(suffix)).stat().st_size > 0
    assert (out.with_suffix(".png")).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "best: x = 0 m, y = 0 m" in capsys.readouterr().out


def test_cli_map_orientation_plane_of_the_spherical_mechanism(tmp_path, capsys):
    code = main(
        ["map", "spherical_3ups_3us", "--plane", "roll-pitch", "--range", "0.3", "--steps", "7", "--out", str(tmp_path / "s"), "--no-png"]
    )
    assert code == 0
    data = np.load(tmp_path / "s.npz")
    np.testing.assert_allclose(data["poses"][..., :3], np.broadcast_to([0.0, 0.0, 0.35], (7, 7, 3)), atol=1e-12)


def test_cli_map_bad_range_is_one_line_error(capsys):
    assert main(["map", "--range", "1,2,3"]) == 2
    assert capsys.readouterr().err.strip().startswith("parastiff: error: --range")
