"""The batched dynamic compliance (modes/frf_batch.py) and the map and design index frf_peak.

The oracle: the test's own G = (K - w^2 M + j w C)^-1 from the single-pose K and M
(Pinocchio's CRBA on the closure's null space), its own C from the legs' unit lines, its own
frequency set (the band and the natural frequencies of eig(K, M) inside it).
"""

from __future__ import annotations

import json

import numpy as np
import pytest

import parastiff
from parastiff.cli.main import main
from parastiff.errors import InvalidInputError
from parastiff.modes.frf import frequency_response
from parastiff.modes.frf_batch import compliance_peaks
from parastiff.payload import Payload
from parastiff.synthesis import read_spec

DAMPING = 300.0  # N s/m, every leg: modal damping ratios of 1e-3 to 1e-2 on paper_6sps
PAYLOAD = Payload(5.0, np.array([0.0, 0.01, 0.04]))


def poses_of(mech, n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return np.asarray(mech.home_pose.as_vector()) + rng.uniform(-1.0, 1.0, (n, 6)) * np.array([0.02, 0.02, 0.02, 0.05, 0.05, 0.05])


def own_peak(cfg, frequencies: np.ndarray) -> tuple[float, np.ndarray]:
    k = np.array(cfg.stiffness_matrix)
    m = np.array(cfg.mass_matrix(PAYLOAD).matrix)
    c = np.zeros((6, 6))
    for limb_set in cfg.limb_sets:  # every leg's unit line about P, as its stiffness enters K
        for line in limb_set.wrench_systems[:, :, 0]:
            s = line[:3] / np.linalg.norm(line[:3])
            moment = line[3:] / np.linalg.norm(line[:3])
            c += DAMPING * np.outer(np.r_[s, moment], np.r_[s, moment])
    squared = np.linalg.eigvals(np.linalg.solve(m, k)).real
    natural = np.sort(np.sqrt(squared)) / (2.0 * np.pi)
    grid = np.concatenate([frequencies, natural[(natural >= frequencies.min()) & (natural <= frequencies.max())]])
    worst = 0.0
    for f in grid:
        w = 2.0 * np.pi * f
        g = np.linalg.inv(k - w * w * m + 1j * w * c)
        worst = max(worst, np.linalg.svd(g[:3, :3], compute_uv=False)[0])
    return worst, natural


def test_the_batched_peak_is_the_tests_own_over_the_same_frequencies():
    mech = parastiff.load("paper_6sps")
    poses = poses_of(mech, 5, 1)
    band = np.geomspace(100.0, 5000.0, 40)
    peaks, status = compliance_peaks(mech, poses, band, DAMPING, PAYLOAD)
    assert (status == 0).all()
    for pose, peak in zip(poses, peaks, strict=True):
        expected, natural = own_peak(mech.at(pose), band)
        assert natural[0] > 100.0 and natural[-1] < 5000.0  # every resonance inside the band
        # the same G by two codes (batched M against Pinocchio's, 1e-14) amplified at resonance by 1/(2 zeta) < 500: 1e-9
        assert peak == pytest.approx(expected, rel=1e-9)


def test_the_peak_at_the_natural_frequencies_misses_a_dense_search_by_order_zeta_squared():
    mech = parastiff.load("paper_6sps")
    pose = poses_of(mech, 1, 2)
    coarse = np.geomspace(100.0, 5000.0, 20)
    heavy = 2e4  # N s/m: damping ratios of 2e-2 to 1e-1, so that zeta^2 is not lost in rounding
    peak = compliance_peaks(mech, pose, coarse, heavy, PAYLOAD)[0][0]
    response = frequency_response(mech.at(pose[0]), coarse, heavy, PAYLOAD)
    zeta = float(np.max(response.damping_ratios))
    assert 0.02 < zeta < 0.2
    dense = np.concatenate([np.linspace(f * (1 - 0.05), f * (1 + 0.05), 4001) for f in response.natural_frequencies])
    truth = compliance_peaks(mech, pose, np.sort(np.concatenate([coarse, dense])), heavy, PAYLOAD)[0][0]
    assert peak <= truth * (1 + 1e-12)  # a subset of the frequencies can only find less
    assert peak >= truth * (1 - 4 * zeta**2)  # a 1-DOF's peak is 1 / sqrt(1 - zeta^2) of its value at w_n


def test_a_band_of_one_frequency_is_the_compliance_there():
    mech = parastiff.load("paper_6sps")
    pose = poses_of(mech, 1, 3)
    peak = compliance_peaks(mech, pose, np.array([37.0]), DAMPING, PAYLOAD)[0][0]
    g = frequency_response(mech.at(pose[0]), [37.0], DAMPING, PAYLOAD).compliance[0]
    assert peak == pytest.approx(np.linalg.svd(g[:3, :3], compute_uv=False)[0], rel=1e-10)


def test_an_undamped_model_is_refused_naming_the_remedy():
    mech = parastiff.load("paper_6sps")
    with pytest.raises(InvalidInputError, match=r"no leg is damped.*--damping"):
        compliance_peaks(mech, poses_of(mech, 2, 4), np.array([10.0, 100.0]))


def test_the_map_of_frf_peak_from_the_command_line(tmp_path, capsys):
    out = tmp_path / "peak"
    args = ["map", "paper_6sps", "--index", "frf_peak", "--damping", "300", "--band", "100:5000:30", "--steps", "3", "--range", "0.02"]
    assert main([*args, "--no-png", "--out", str(out), "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["index"] == "frf_peak"
    values = np.load(tmp_path / "peak.npz")["frf_peak"]
    assert summary["best"]["frf_peak"] == pytest.approx(np.nanmin(values), rel=1e-12)  # the best pose: the smallest peak
    assert main(["map", "paper_6sps", "--index", "frf_peak", "--steps", "3", "--no-png", "--out", str(out)]) == 2
    assert "no leg is damped" in capsys.readouterr().err
    assert main(["map", "paper_6sps", "--band", "1:10:3", "--steps", "3", "--no-png", "--out", str(out)]) == 2
    assert "--index frf_peak's" in capsys.readouterr().err


def test_a_design_spec_takes_frf_peak_with_its_band_and_damping():
    base = {
        "template": "stewart_gough",
        "args": {"limb_types": "SPS,SPS,SPS,SPS,SPS,SPS"},
        "variables": {"height": [0.35, 0.5]},
        "workspace": {"poses": "home"},
        "objective": {"minimize": "frf_peak"},
        "load": {"band": [5.0, 500.0, 50], "damping": 300.0},
    }
    spec = read_spec(base)
    assert spec.band == (5.0, 500.0, 50) and spec.damping == 300.0
    for bad, message in (
        ({"band": [5.0, 1.0, 3]}, "band needs 0 < F0 <= F1"),
        ({"damping": -1.0}, "damping must be >= 0"),
        ({"x": 1}, "'x' is unknown"),
    ):
        with pytest.raises(InvalidInputError, match=message):
            read_spec({**base, "load": bad})


@pytest.mark.parametrize("name", ["paper_6sps", "hexapod_6ups", "stewart_3_3", "spherical_3ups_3us"])
def test_the_frf_is_modal_superposition_on_openseess_eigenvectors(name):
    # The FE model's six eigenvectors at P (Truss legs, the platform's and payload's lumped masses) are
    # a complete basis: G = Phi (Omega^2 - w^2 + j w Phi^T C Phi)^-1 Phi^T is exact for any C. Measured
    # 1e-13 to 9e-13 over 300 frequencies through every resonance; asserted 1e-6 (the bound).
    pytest.importorskip("openseespy")
    from parastiff.fe.frf import compare_frf

    mech = parastiff.load(name)
    unequal = DAMPING * np.linspace(0.5, 2.0, len(mech.limbs))  # C not proportional to K
    # home: the symmetric pose, whose repeated pairs OpenSees returns as shapes that are not M-orthogonal
    configurations = [mech.home()] if mech.mobility < 6 else [mech.home(), mech.at(poses_of(mech, 1, 6)[0])]
    for cfg in configurations:
        check = compare_frf(cfg, np.geomspace(10.0, 5000.0, 300), unequal, PAYLOAD)
        assert check.error < 1e-6


def test_the_frf_command_reports_the_fe_check(capsys):
    pytest.importorskip("openseespy")
    assert main(["frf", "paper_6sps", "--damping", "300", "--freq", "100:3000:50", "--fe", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["fe"]["max_relative_error"] < 1e-6 and out["fe"]["legs"] == "massless"


def test_openseess_newmark_transient_converges_to_the_exact_response_at_second_order():
    # From rest under F sin(w t) near the first modes (600 Hz; paper_6sps's lowest are 876 Hz at home), OpenSees's
    # average-acceleration Newmark against the exact solution x_p + e^{At}(x0 - x_p(0)): its error is the integrator's
    # alone, a quarter each time dt halves (measured 4.01, 4.00), down to 1.1e-3 at 1600 steps of 6.25 us
    pytest.importorskip("openseespy")
    from parastiff.fe.transient import compare_transient

    cfg = parastiff.load("paper_6sps").at(poses_of(parastiff.load("paper_6sps"), 1, 9)[0])
    check = compare_transient(cfg, [1000.0, 500.0, 2000.0, 5.0, 0.0, 0.0], 600.0, 0.01, (400, 800, 1600), 2000.0, PAYLOAD)
    assert all(abs(r - 4.0) < 0.2 for r in check.ratios), check.ratios
    assert check.errors[-1] < 5e-3
