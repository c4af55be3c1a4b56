"""Legs as they are built: components in series in the model files, their stiffness, their energy, their bad inputs."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest

import parastiff
from parastiff.batch.kernels import status
from parastiff.model.quantities import parse_quantity

MODELS = Path(__file__).resolve().parents[1] / "models"
MACHINING = (MODELS / "machining_hexapod.urdf").read_text(encoding="utf-8")
E, G = 210e9, 80e9
K_SCREW, K_BEARINGS, K_JOINT = 400e6, 750e6, 1000e6  # [N/m], the template's defaults
TUBE = (0.110, 0.090, 0.55)  # outer, inner diameter, length [m]
ROD = (0.060, 0.040)
POSE = [0.02, -0.01, 1.0, 0.05, -0.04, 0.1]


def tube_area(outer: float, inner: float) -> float:
    return math.pi * (outer**2 - inner**2) / 4.0


def by_hand(length: float) -> float:
    """Axial compliance [m/N] of one machining leg of length L: components in series (the sum of theirs)."""
    return 2 / K_JOINT + 1 / K_BEARINGS + 1 / K_SCREW + TUBE[2] / (E * tube_area(*TUBE[:2])) + (length - TUBE[2]) / (E * tube_area(*ROD))


@pytest.fixture(scope="module")
def machining() -> parastiff.Mechanism:
    return parastiff.load("machining_hexapod")


def test_series_springs_give_the_hand_computed_compliance_at_every_stroke(machining):
    # Sums of six terms of order 1e-9 m/N: equal to the last bits (1e-14).
    for pose in (POSE, machining.home_pose.as_vector()):
        cfg = machining.at(pose)
        (limbs,) = cfg.limb_sets
        expected = [by_hand(length) for length in cfg.limb_lengths()]
        np.testing.assert_allclose(limbs.compliances[:, 0, 0], expected, rtol=1e-14)


def test_component_energies_add_up_to_the_work_and_the_shares_to_one(machining):
    cfg = machining.at(POSE)
    for wrench in ([0, 0, -1e4, 0, 0, 0], [3e3, 0, 0, 0, 0, 0], [-30, 12, 400, 5, -8, 2]):
        result = cfg.analyze(wrench)
        energies = np.array([row.energy for row in result.breakdown])
        # One sum of 36 positive terms against W.D/2 from the solve: rounding only (1e-12).
        assert energies.sum() == pytest.approx(0.5 * result.work, rel=1e-12)
        assert sum(row.share for row in result.breakdown) == pytest.approx(1.0, rel=1e-12)
        assert len(result.breakdown) == 6 * 6
        for limb in result.limbs:  # per leg: U_i = f_i^2 C_i / 2 split over its components
            mine = sum(row.energy for row in result.breakdown if row.limb == limb.name)
            assert mine == pytest.approx(limb.strain_energy, rel=1e-12)
        assert sum(result.limb_shares().values()) == pytest.approx(1.0, rel=1e-12)
        shares = [row.share for row in result.weakest_links()]
        assert shares == sorted(shares, reverse=True)


def test_the_ball_screw_is_the_weak_link_of_the_machining_legs(machining):
    # U_k = f^2 c_k / 2 with one f per leg: the largest compliance dominates in every leg.
    result = machining.at(POSE).analyze([0, 0, -1e4, 0, 0, 0])
    weakest = result.weakest_links()[0]
    assert (weakest.component, weakest.kind) == ("ball_screw", "spring")


def test_datasheet_units_and_si_numbers_give_the_same_stiffness(machining):
    si = MACHINING
    for text, value in (("210 GPa", E), ("80 GPa", G), ("400 N/um", K_SCREW), ("750 N/um", K_BEARINGS), ("1000 N/um", K_JOINT)):
        si = si.replace(f'"{text}"', f'"{value!r}"')
    assert "N/um" not in si and "GPa" not in si
    a = machining.at(POSE).stiffness_matrix
    b = parastiff.load_mechanism_from_string(si).at(POSE).stiffness_matrix
    # Both parse to the same doubles (210 * 1e9 == 210e9, 400 * 1e6 == 4e8): equal to 1e-15 relative.
    assert np.abs(a - b).max() <= 1e-15 * np.abs(a).max()


@pytest.mark.parametrize(
    ("text", "dimension", "si"),
    [
        ("20 N/um", "stiffness", 2e7),
        ("20 N/µm", "stiffness", 2e7),
        ("3 kN/mm", "stiffness", 3e6),
        ("210 GPa", "modulus", 210e9),
        ("210000 N/mm^2", "modulus", 210e9),
        ("60 mm", "length", 0.06),
        ("5e2 N m/rad", "rotational stiffness", 500.0),
        ("2 Nm/mrad", "rotational stiffness", 2000.0),
        ("0.25", "length", 0.25),
    ],
)
def test_quantity_strings(text, dimension, si):
    assert parse_quantity(text, dimension, "x") == pytest.approx(si, rel=1e-15)


def test_a_direct_stiffness_in_both_file_forms(tmp_path, paper_mech):
    text = (MODELS / "paper_6sps.urdf").read_text(encoding="utf-8")
    direct = re.sub(r"<material [^>]*/>\s*<section [^>]*/>", '<stiffness axial="20 N/um"/>', text)
    mech = parastiff.load_mechanism_from_string(direct)
    cfg = mech.at([0.02, -0.03, 0.45, 0.2, -0.1, 0.3])
    (limbs,) = cfg.limb_sets
    j = limbs.wrench_systems[:, :, 0]
    # K = k sum s s^T with k = 2e7 N/m whatever the leg length: one product, rounding only.
    np.testing.assert_allclose(cfg.stiffness_matrix, 2e7 * j.T @ j, rtol=0, atol=1e-12 * 2e7)
    assert cfg.analyze([0, 0, -1, 0, 0, 0]).breakdown[0].component == "leg"


def _with_limb1(replacement: str) -> str:
    return re.sub(r"<material [^>]*/>\s*<section [^>]*/>", replacement, (MODELS / "paper_6sps.urdf").read_text(encoding="utf-8"), count=1)


@pytest.mark.parametrize(
    ("replacement", "message"),
    [
        (
            '<material young="2.1e11"/><section diameter="0.06"/><stiffness axial="2e7"/>',
            "gives <stiffness axial=.*and <material> \\+ <section>: give exactly one of",
        ),
        ("", "no elastic data: give exactly one of"),
        ('<stiffness axial="0"/>', "axial stiffness must be a positive finite number"),
        ('<stiffness axial="-2e7"/>', "axial stiffness must be a positive finite number"),
        ('<stiffness axial="20 N/parsec"/>', 'unknown unit "N/parsec"; units of stiffness: N/m'),
        ('<stiffness axial="20 mm"/>', 'must be a stiffness: "mm" is a unit of length'),
        ('<spring name="s" axial="2e7" colour="red"/>', "unknown field 'colour'; a spring reads name, axial"),
        ('<spring name="s" axial="-1"/>', "spring 's': axial stiffness must be a positive finite number"),
        ('<segment name="r" young="2.1e11" diameter="0.06"/>', "give exactly one of 'length'"),
        ('<segment name="r" variable="true" young="2.1e11" diameter="0.06" area="1e-3"/>', "give exactly one section"),
        ('<joint name="j" end="middle" axial="1e9"/>', "field 'end' must be base or platform"),
        ('<bolt name="b"/>', "unknown child element <bolt>"),
        (
            '<segment name="t" length="0.5" young="2.1e11" diameter="0.06"/><segment name="r" variable="true" young="2.1e11" diameter="0.04"/>',
            "segment 'r' would have no length left at the home pose",
        ),
        ('<segment name="t" length="0.5" young="2.1e11" diameter="0.06"/>', "fixed segments are 0.5 m long, the leg only"),
    ],
)
def test_bad_leg_data_is_refused_with_a_message(replacement, message):
    with pytest.raises((parastiff.ModelFormatError, parastiff.ModelTopologyError), match=message) as info:
        parastiff.load_mechanism_from_string(_with_limb1(replacement))
    assert "\n" not in str(info.value) and len(str(info.value)) < 400


def test_sidecar_components_and_their_errors(tmp_path, paper_mech):
    from parastiff.model.sidecar import extension_from_mapping

    limb = {
        "name": "leg1",
        "closure": "leg1_s",
        "component": [
            {"kind": "joint", "name": "j", "end": "base", "axial": "1000 N/um"},
            {"kind": "segment", "name": "rod", "variable": True, "young": "210 GPa", "outer_diameter": 0.06, "inner_diameter": 0.04},
            {"kind": "spring", "name": "screw", "axial": 4e8},
        ],
    }
    data = {"platform": {"link": "platform"}, "limb": [limb]}
    (spec,) = extension_from_mapping(data, "x.toml").limbs
    assert spec.form == "components" and [c.name for c in spec.leg.components] == ["j", "rod", "screw"]
    alpha, beta = spec.leg.axial_affine()
    assert alpha == pytest.approx(1 / 1e9 + 1 / 4e8, rel=1e-15) and beta == pytest.approx(1 / (E * tube_area(0.06, 0.04)), rel=1e-15)
    for change, message in (
        ({"stiffness": 2e7}, "gives a direct stiffness and a component list"),
        ({"young": 2e11}, "gives a direct stiffness|gives material \\+ section and a component list"),
        ({"component": [{"kind": "gear", "name": "g"}]}, 'unknown component kind "gear"'),
        ({"component": [{"kind": "spring", "name": "s", "axial": "3 GPa"}]}, 'must be a stiffness: "GPa" is a unit of modulus'),
    ):
        bad = {"platform": {"link": "platform"}, "limb": [{**limb, **change}]}
        with pytest.raises(parastiff.ModelFormatError, match=rf'\[\[limb\]\] name = "leg1": .*({message})'):
            extension_from_mapping(bad, "x.toml")


def test_a_pose_that_leaves_the_piston_rod_no_length_is_unreachable(machining):
    # A tube of 1.0 m leaves the rod no length below L = 1.0 m, inside the stroke 0.85-1.35 m.
    long_tube = MACHINING.replace('length="0.55"', 'length="1.0"')
    mech = parastiff.load_mechanism_from_string(long_tube)
    low = [0.0, 0.0, 0.90, 0.0, 0.0, 0.0]
    with pytest.raises(parastiff.UnreachablePoseError, match="leaves its segment 'piston_rod' no length"):
        mech.at(low)
    poses = np.array([low, mech.home_pose.as_vector()])
    for backend in ("numpy", "numba"):
        out = mech.analyze_many(poses, [0, 0, -1, 0, 0, 0], backend=backend)
        assert out.status.tolist() == [status.UNREACHABLE, status.OK]


def test_the_batched_path_agrees_with_the_single_pose_path_on_component_legs(machining):
    rng = np.random.default_rng(3)
    home = machining.home_pose.as_vector()
    poses = home + rng.uniform(-1, 1, (200, 6)) * np.array([0.05, 0.05, 0.15, 0.1, 0.1, 0.1])
    w = np.array([-30, 12, 400, 5, -8, 2.0])
    for backend in ("numpy", "numba"):
        out = machining.analyze_many(poses, w, backend=backend, stiffness=True)
        ok = out.status == status.OK
        assert ok.sum() > 100
        for i in np.flatnonzero(ok)[:40]:
            cfg = machining.at(poses[i])
            k = cfg.stiffness_matrix
            # Two evaluations of the same formulas (eigen/Cholesky solves): 1e-10 relative.
            assert np.abs(out.stiffness_matrix[i] - k).max() <= 1e-10 * np.abs(k).max()
            d = cfg.analyze(w).deflection
            assert np.abs(out.deflection[i] - d).max() <= 1e-10 * np.abs(d).max()


def test_a_flexure_joint_in_the_model_file_reaches_the_flexure_analysis():
    # bending stiffness read from the file (50 N m/mrad = 5e4 N m/rad): the leg leaves the two-force path.
    text = MACHINING.replace(
        '<joint axial="1000 N/um" end="base" name="base_joint"/>',
        '<joint axial="1000 N/um" end="base" name="base_joint" bending="50 Nm/mrad"/>',
        1,
    )
    mech = parastiff.load_mechanism_from_string(text)
    assert mech.limbs[0].flexure and mech.limbs[0].leg.joint("base").bending == pytest.approx(5e4, rel=1e-15)
    result = mech.home().analyze([0, 0, -1, 0, 0, 0])
    assert sum(row.share for row in result.breakdown) == pytest.approx(1.0, rel=1e-12)
    # a multi-screw leg: one row per component, f^T C_k f / 2 each
    assert [row.kind for row in result.breakdown if row.limb == "leg1"] == ["joint", "segment", "spring", "spring", "segment", "joint"]
    with pytest.raises(parastiff.InvalidInputError, match="flexure joints"):
        mech.analyze_many(np.array([mech.home_pose.as_vector()]), [0, 0, -1, 0, 0, 0])
