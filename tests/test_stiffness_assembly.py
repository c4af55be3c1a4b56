"""The stiffness layer on its own: symmetry, definiteness, energy balance, equilibrium."""

from __future__ import annotations

import ast
from pathlib import Path

import numpy as np
import pytest

import parastiff
from parastiff.screws import line_screws
from parastiff.spatial import line_wrench
from parastiff.stiffness import RodElasticity, axial_compliance, axial_strain_energy, limb_compliance
from parastiff.stiffness.assembly import _eigh

from .cases import POSES, WRENCHES

# Energy balance and equilibrium are identities of eqs. (11)-(13); in double
# precision with cond(K) ~ 1e2 they hold to ~1e-14, so 1e-10 relative is the
# issue's bound with margin.
IDENTITY_RTOL = 1e-10


def cases():
    for name, poses in POSES.items():
        for i, pose in enumerate(poses):
            for j, w in enumerate(WRENCHES):
                yield pytest.param(name, pose, w, id=f"{name}-pose{i}-w{j}")


@pytest.mark.parametrize(("name", "pose", "wrench"), list(cases()))
def test_identities(all_mechs, name, pose, wrench):
    cfg = all_mechs[name].at(pose)
    res = cfg.analyze(wrench)
    k = res.stiffness_matrix
    assert np.abs(k - k.T).max() <= 1e-12 * np.abs(k).max()
    assert np.linalg.eigvalsh(k).min() > 0
    # Energy balance: U_total = W.D/2 (Clapeyron)
    assert res.strain_energy_total == pytest.approx(0.5 * float(np.dot(wrench, res.deflection)), rel=IDENTITY_RTOL)
    # Equilibrium: sum_i J_i f_i = W (eq. 7); J_i of the limb sets (6 x n_i, n_i > 1 for flexure legs)
    systems = {index: s.wrench_systems[g] for s in cfg.limb_sets for g, index in enumerate(s.indices)}
    total = sum(systems[i] @ limb.wrench_magnitudes for i, limb in enumerate(res.limbs))
    assert np.linalg.norm(total - np.asarray(wrench)) <= IDENTITY_RTOL * np.linalg.norm(wrench)
    # K D = W
    assert np.linalg.norm(k @ res.deflection - np.asarray(wrench)) <= IDENTITY_RTOL * np.linalg.norm(wrench)
    assert res.vwi == pytest.approx(1.0 / float(np.dot(wrench, res.deflection)), rel=1e-12)


def test_axial_rod_compliance_is_L_over_EA():
    # The line wrench through A and B loads the rod axially only: eq. (5) exactly (1e-14 rounding).
    a, b, p = np.array([0.1, -0.2, 0.0]), np.array([0.15, 0.05, 0.43]), np.array([0.0, 0.02, 0.43])
    s = (b - a) / np.linalg.norm(b - a)
    rod = RodElasticity(young=2.1e11, area=2.8e-3)
    c = limb_compliance(line_wrench(s, b - p)[:, None], a, b, p, rod)
    assert c.shape == (1, 1)
    assert c[0, 0] == pytest.approx(axial_compliance(np.linalg.norm(b - a), 2.1e11, 2.8e-3), rel=1e-14)
    assert axial_strain_energy(2.0, 0.5, 2e11, 1e-3) == pytest.approx(4 * 0.5 / (2 * 2e11 * 1e-3), rel=1e-15)


def test_bending_compliance_matches_cantilever_formulas():
    # A transverse unit force at the tip of a cantilever: delta = L^3/(3EI);
    # a tip moment: theta = L/(EI); a torque: L/(GJ). Textbook values to 1e-12.
    a, b = np.zeros(3), np.array([0.0, 0.0, 0.5])
    rod = RodElasticity(young=2e11, area=1e-3, shear=8e10, second_moment=2e-8, torsion_constant=4e-8)
    basis = np.zeros((6, 3))
    basis[0, 0] = 1.0  # F_x at B (reference point = B)
    basis[4, 1] = 1.0  # M_y
    basis[5, 2] = 1.0  # M_z (torsion)
    c = limb_compliance(basis, a, b, b, rod)
    ei, length = 2e11 * 2e-8, 0.5
    assert c[0, 0] == pytest.approx(length**3 / (3 * ei), rel=1e-12)
    assert c[1, 1] == pytest.approx(length / ei, rel=1e-12)
    assert abs(c[0, 1]) == pytest.approx(length**2 / (2 * ei), rel=1e-12)
    assert c[2, 2] == pytest.approx(length / (8e10 * 4e-8), rel=1e-12)


def test_bending_without_section_moments_is_an_error():
    rod = RodElasticity(young=2e11, area=1e-3)
    basis = np.zeros((6, 1))
    basis[0, 0] = 1.0
    with pytest.raises(parastiff.InvalidInputError, match="bends the rod"):
        limb_compliance(basis, np.zeros(3), np.array([0, 0, 0.5]), np.array([0, 0, 0.5]), rod)


def test_stiffness_layer_does_not_import_pinocchio():
    root = Path(parastiff.__file__).parent
    for path in list((root / "stiffness").glob("*.py")) + [root / "screws.py", root / "spatial.py"]:
        tree = ast.parse(path.read_text())
        names = {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
        names |= {n.module or "" for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)}
        assert not any(n.startswith("pinocchio") for n in names), path


def test_results_are_read_only(paper_mech):
    res = paper_mech.at([0, 0, 0.43, 0, 0, 0]).analyze([0, 0, -1, 0, 0, 0])
    with pytest.raises(ValueError):
        res.deflection[0] = 1.0
    with pytest.raises(ValueError):
        res.stiffness_matrix[0, 0] = 1.0


def test_direct_eigendecomposition_equals_numpys():
    # solve_scaled calls the generalised ufunc behind np.linalg.eigh directly: the same
    # LAPACK call, so the same numbers to the bit; a NaN matrix still raises LinAlgError.
    rng = np.random.default_rng(4)
    for _ in range(20):
        a = rng.normal(size=(6, 6))
        k = a @ a.T
        values, vectors = _eigh(k)
        expected_values, expected_vectors = np.linalg.eigh(k)
        assert (values == expected_values).all() and (vectors == expected_vectors).all()
    with pytest.raises(np.linalg.LinAlgError), np.errstate(invalid="ignore"):
        _eigh(np.full((6, 6), np.nan))


def test_line_screws_against_numpy_cross():
    # (B - A; (B - P) x (B - A)) with gathered products against np.cross: equal to rounding (1e-15 m^2).
    rng = np.random.default_rng(8)
    for g in (1, 3, 6, 9):
        a, b, p = rng.normal(size=(g, 3)), rng.normal(size=(g, 3)), rng.normal(size=3)
        lines, length = line_screws(a, b, p)
        assert np.abs(lines[:, :3] - (b - a)).max() == 0.0
        assert np.abs(lines[:, 3:] - np.cross(b - p, b - a)).max() < 1e-15
        assert np.abs(length - np.linalg.norm(b - a, axis=1)).max() < 1e-15
