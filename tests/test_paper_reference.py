"""The paper's five Table 2 cases on paper_6sps against an independent implementation."""

from __future__ import annotations

import numpy as np
import pytest

from parastiff.model.paper import TABLE2

from . import reference

# Both sides evaluate the same closed-form expressions in double precision; the
# parastiff path goes through Pinocchio frames and SVD null spaces, which costs a
# few hundred ulps at most. 1e-9 relative leaves a wide margin above that and is
# still far below any modelling difference (a 1e-6 m geometry error shows at 1e-5).
RTOL = 1e-9


def rel(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.linalg.norm(np.asarray(a) - np.asarray(b)) / np.linalg.norm(b))


@pytest.mark.parametrize("case", TABLE2, ids=lambda c: f"pose{c.number}")
def test_table2_case_matches_independent_implementation(paper_mech, case):
    ref = reference.analyse(case.pose, case.wrench)
    cfg = paper_mech.at(case.pose)
    res = cfg.analyze(case.wrench)
    assert rel(res.stiffness_matrix, ref["K"]) < RTOL
    assert rel(res.deflection, ref["D"]) < RTOL
    forces = np.array([limb.force for limb in res.limbs])
    assert rel(forces, ref["forces"]) < RTOL
    energies = np.array([limb.strain_energy for limb in res.limbs])
    assert rel(energies, ref["energy"]) < RTOL
    assert res.vwi == pytest.approx(ref["vwi"], rel=RTOL)
    assert rel([limb.length for limb in res.limbs], ref["lengths"]) < RTOL
    assert rel(np.array([limb.base_point for limb in res.limbs]), ref["A"]) < RTOL
    assert rel(np.array([limb.platform_point for limb in res.limbs]), ref["B"]) < RTOL


def test_pose1_is_pure_vertical_compression(paper_mech):
    # Pose 1 is symmetric: six equal compressive forces summing to the 1 N load,
    # f_i = -1 / (6 s_z). Exact up to rounding (1e-12).
    res = paper_mech.at(TABLE2[0].pose).analyze(TABLE2[0].wrench)
    s_z = 0.43 / res.limbs[0].length
    for limb in res.limbs:
        assert limb.force == pytest.approx(-1.0 / (6 * s_z), rel=1e-12)
    assert np.abs(res.deflection[[0, 1, 3, 4, 5]]).max() < 1e-12 * abs(res.deflection[2])
