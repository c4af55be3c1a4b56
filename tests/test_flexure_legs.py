"""Legs with flexure joints: closed forms derived by hand, reduction to the two-force leg, energy balance, full rank.

Hand derivations (leg along e = z from A = 0 to B = l e, P = B, rod E, I, A, G, J):

- a flexure at A of bending stiffness k_b turns the leg as a rigid body by
  theta = M_A / k_b, with M_A = l F under a transverse force F at B: the tip moves
  theta l = F l^2 / k_b; the rod, a cantilever, adds F l^3 / (3 E I); a shear
  stiffness k_s of the joint adds F / k_s: v = F (l^2/k_b + l^3/(3EI) + 1/k_s);
- along the leg: the segments, springs and joints' axial compliances in series;
- a moment M across the leg at B turns it by M (1/k_bA + l/(EI) + 1/k_bB); F at B
  turns it by F (l/k_bA + l^2/(2EI)) (Maxwell-Betti: the same coefficient gives the
  tip displacement under M); a torque T about the leg by T (1/k_tA + l/(GJ) + 1/k_tB).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import parastiff
from parastiff.errors import InvalidInputError
from parastiff.kinematics.flexure_limbs import flexure_limb_sets
from parastiff.stiffness.flexure_legs import (
    LegJoints,
    component_compliances,
    joint_rotations,
    leg_compliance,
    tip_compliance,
    wrench_system,
)
from parastiff.stiffness.legs import JointCompliance, LegModel, Segment, Spring

STEEL, STEEL_G = 2.1e11, 8.0e10
CLOSED_FORM = 1e-12
"""Closed forms of a few terms each, evaluated in double precision: equal to rounding (relative)."""

LENGTH = 0.4
A = np.zeros(3)
B = np.array([0.0, 0.0, LENGTH])
Z = np.array([0.0, 0.0, 1.0])
ROD = Segment.tube("rod", 0.01, 0.0, STEEL, shear=STEEL_G)
EI = STEEL * ROD.second_moment
GJ = STEEL_G * ROD.torsion_constant
EA = STEEL * ROD.area
U_AXES = np.array([[1.0, 0.0], [0.0, 1.0], [0.0, 0.0]])  # a U joint's axes, across the leg


def rel(a, b) -> float:
    return float(np.abs(np.asarray(a) - np.asarray(b)).max() / np.abs(np.asarray(b)).max())


def wrench_and_compliance(leg, joints, reference=B):
    j = np.hstack(wrench_system(leg, joints, Z))
    return j, leg_compliance(leg, j, A, B, reference, joints)


def compliance_of(j, c):
    """The 6 x 6 compliance about P seen by the wrenches J transmits: J C^-1 J^T inverted on its span."""
    k = j @ np.linalg.inv(c) @ j.T
    return k


def test_a_cantilever_with_a_flexure_at_its_base_and_an_ideal_ball_at_its_tip() -> None:
    kb, ks, ka, k_spring = 300.0, 4e6, 6e8, 2e8
    leg = LegModel((JointCompliance("flexure", "base", axial=ka, shear=ks, bending=kb, torsion=50.0), ROD, Spring("screw", k_spring)))
    joints = LegJoints.ideal(A, B, B, U_AXES, np.eye(3), actuated=True)
    j, c = wrench_and_compliance(leg, joints)
    assert j.shape == (6, 3)  # three forces through B
    assert np.abs(j[3:]).max() < 1e-15
    force_compliance = np.linalg.inv((j @ np.linalg.inv(c) @ j.T)[:3, :3])
    transverse = LENGTH**2 / kb + LENGTH**3 / (3 * EI) + 1 / ks
    axial = LENGTH / EA + 1 / ka + 1 / k_spring
    assert rel(force_compliance, np.diag([transverse, transverse, axial])) < CLOSED_FORM


def test_a_leg_with_flexures_at_both_ends_has_the_hand_derived_tip_compliance() -> None:
    kba, kta, kbb, ktb = 300.0, 80.0, 150.0, 40.0
    leg = LegModel(
        (
            JointCompliance("base flexure", "base", bending=kba, torsion=kta),
            ROD,
            JointCompliance("tip flexure", "platform", bending=kbb, torsion=ktb),
        )
    )
    joints = LegJoints.ideal(A, B, B, np.eye(3), np.eye(3), actuated=True)
    j, c = wrench_and_compliance(leg, joints)
    assert j.shape == (6, 6)
    by_hand = np.zeros((6, 6))
    transverse = LENGTH**2 / kba + LENGTH**3 / (3 * EI)
    turn = 1 / kba + LENGTH / EI + 1 / kbb
    coupling = LENGTH / kba + LENGTH**2 / (2 * EI)  # rotation about y under F_x, and x-displacement under M_y
    by_hand[0, 0] = by_hand[1, 1] = transverse
    by_hand[2, 2] = LENGTH / EA
    by_hand[3, 3] = by_hand[4, 4] = turn
    by_hand[5, 5] = 1 / kta + LENGTH / GJ + 1 / ktb
    by_hand[0, 4] = by_hand[4, 0] = coupling
    by_hand[1, 3] = by_hand[3, 1] = -coupling
    found = np.linalg.inv(j @ np.linalg.inv(c) @ j.T)
    assert rel(found, by_hand) < CLOSED_FORM
    assert rel(tip_compliance(leg, A, B, B, joints), by_hand) < CLOSED_FORM


def test_the_tip_compliance_moves_with_the_reference_point_by_congruence() -> None:
    leg = LegModel(
        (JointCompliance("b", "base", bending=300.0, torsion=80.0), ROD, JointCompliance("p", "platform", bending=150.0, torsion=40.0))
    )
    p = np.array([0.1, -0.2, 0.5])
    at_b = tip_compliance(leg, A, B, B, LegJoints.ideal(A, B, B, np.eye(3), np.eye(3), True))
    at_p = tip_compliance(leg, A, B, p, LegJoints.ideal(A, B, p, np.eye(3), np.eye(3), True))
    x = np.eye(6)  # w_B = X w_P: M_B = M_P + (P - B) x F
    r = p - B
    x[3:, :3] = np.array([[0, -r[2], r[1]], [r[2], 0, -r[0]], [-r[1], r[0], 0]])
    assert rel(at_p, x.T @ at_b @ x) < CLOSED_FORM


def test_a_u_flexure_at_the_base_is_rigid_in_torsion_and_a_ball_given_bending_alone_twists_freely() -> None:
    # U across the leg: its constrained rotation is the leg axis, so torsion sees the tip flexure and the rod only.
    leg = LegModel((JointCompliance("b", "base", bending=300.0), ROD, JointCompliance("p", "platform", bending=150.0, torsion=40.0)))
    joints = LegJoints.ideal(A, B, B, U_AXES, np.eye(3), True)
    j, c = wrench_and_compliance(leg, joints)
    assert j.shape == (6, 6)
    assert np.linalg.inv(j @ np.linalg.inv(c) @ j.T)[5, 5] == pytest.approx(LENGTH / GJ + 1 / 40.0, rel=CLOSED_FORM)
    # A ball joint with bending stiffness alone keeps its spin about the leg: five screws, none with a torque about the leg.
    ball = LegModel((JointCompliance("b", "base", bending=300.0), ROD, JointCompliance("p", "platform", bending=150.0, torsion=40.0)))
    j5, _ = wrench_and_compliance(ball, LegJoints.ideal(A, B, B, np.eye(3), np.eye(3), True))
    assert j5.shape == (6, 5)
    assert np.abs(j5[5]).max() < 1e-14


def test_joint_stiffness_on_tilted_axes_is_restricted_to_the_joint_rotations() -> None:
    tilt = 0.3
    q = np.array([[1.0, 0.0], [0.0, np.cos(tilt)], [0.0, np.sin(tilt)]])
    kb, kt = 200.0, 50.0
    rotation, free = joint_rotations(JointCompliance("j", "base", bending=kb, torsion=kt), Z, q)
    assert free.shape == (2, 0)
    # K_q = diag(k_b, k_b cos^2 + k_t sin^2) on the two unit axes.
    k_q = np.diag([kb, kb * np.cos(tilt) ** 2 + kt * np.sin(tilt) ** 2])
    assert rel(rotation, q @ np.linalg.inv(k_q) @ q.T) < CLOSED_FORM


def test_ideal_ends_reduce_exactly_to_the_axial_leg_whatever_the_bending_data() -> None:
    tube = Segment.tube("tube", 0.05, 0.04, STEEL, length=0.15)
    rod = Segment("rod", young=STEEL, area=2e-4)  # no I, G or J: a two-force leg never needs them
    leg = LegModel((JointCompliance("base", "base", axial=5e8, shear=1e7), tube, rod, Spring("screw", 1.5e8)))
    p = np.array([0.05, 0.02, 0.5])
    joints = LegJoints.ideal(A, B, p, U_AXES, np.eye(3), True)
    j, c = wrench_and_compliance(leg, joints, reference=p)
    alpha, beta = leg.axial_affine()
    assert j.shape == (6, 1)
    # The line wrench, from the null space of the free twists (an eigendecomposition: a few ulp).
    assert rel(j[:3, 0], Z) < 1e-13 and rel(j[3:, 0], np.cross(B - p, Z)) < 1e-13
    assert c[0, 0] == pytest.approx(alpha + beta * LENGTH, rel=CLOSED_FORM)


def test_missing_section_data_of_a_bent_segment_is_refused() -> None:
    leg = LegModel((JointCompliance("b", "base", bending=300.0), Segment("rod", young=STEEL, area=2e-4)))
    with pytest.raises(InvalidInputError, match="bend segment 'rod'; give it a section with I"):
        wrench_and_compliance(leg, LegJoints.ideal(A, B, B, U_AXES, np.eye(3), True))
    # A U joint with one axis along the leg (z, x) blocks rotations about y: a rigid leg given by its axial
    # stiffness alone then has nothing that gives way under a force along x at B.
    rigid = LegModel((JointCompliance("b", "base", bending=300.0, torsion=100.0), Spring("leg", 2e7)))
    along_and_across = np.array([[0.0, 1.0], [0.0, 0.0], [1.0, 0.0]])
    with pytest.raises(InvalidInputError, match="no compliance along one of the 3 screws"):
        wrench_and_compliance(rigid, LegJoints.ideal(A, B, B, along_and_across, np.eye(3), True))
    j, _ = wrench_and_compliance(rigid, LegJoints.ideal(A, B, B, U_AXES, np.eye(3), True))  # across the leg: it bends
    assert j.shape == (6, 3)


# --- machines -------------------------------------------------------------------------------------------------

POSE = [0.01, 0.02, 0.42, 0.1, 0.05, -0.2]
WRENCH = [-30.0, 12.0, 400.0, 5.0, -8.0, 2.0]


def with_legs(mech: parastiff.Mechanism, leg: LegModel) -> parastiff.Mechanism:
    return dataclasses.replace(mech, limbs=tuple(dataclasses.replace(limb, leg=leg) for limb in mech.limbs))


def flexure_leg() -> LegModel:
    rod = Segment.tube("rod", 0.03, 0.0, STEEL, shear=STEEL_G)
    return LegModel(
        (
            JointCompliance("base flexure", "base", shear=3e7, bending=400.0, torsion=150.0),
            Segment.tube("tube", 0.05, 0.04, STEEL, shear=STEEL_G, length=0.2),
            rod,
            Spring("actuator", 1.2e8),
            JointCompliance("platform flexure", "platform", axial=8e8, bending=250.0, torsion=120.0),
        )
    )


def test_a_machine_without_flexures_through_the_flexure_path_equals_the_two_force_analysis() -> None:
    mech = parastiff.load("hexapod_6ups")
    rod = mech.limbs[0].rod
    legged = with_legs(mech, LegModel.uniform_rod(rod.young, rod.area))
    cfg = legged.at(POSE)
    batch = legged.limb_batches[0]
    bk = cfg._batches[0]
    sets = flexure_limb_sets(batch, bk.twists, bk.base_points, bk.platform_points, cfg.reference_point)
    k = sum(s.stiffness() for s in sets)
    assert rel(k, mech.at(POSE).stiffness_matrix) < CLOSED_FORM


def test_energy_of_every_component_sums_to_half_the_work_of_the_wrench() -> None:
    mech = with_legs(parastiff.load("hexapod_6ups"), flexure_leg())
    cfg = mech.at(POSE)
    result = cfg.analyze(WRENCH)
    sets = cfg.limb_sets
    assert [s.wrench_systems.shape[2] for s in sets] == [6]
    total = 0.0
    for limb_set, limbs in zip(sets, result.limb_sets, strict=True):
        for g, i in enumerate(limb_set.indices):
            limb = mech.limbs[i]
            kin = cfg.limbs[i]
            from parastiff.kinematics.flexure_limbs import leg_joints

            joints = leg_joints(limb, kin.twists, mech.limb_batches[0].actuated_column, True)
            _, parts = component_compliances(
                limb.leg, limb_set.wrench_systems[g], kin.base_point, kin.platform_point, cfg.reference_point, joints
            )
            f = limbs.wrench_magnitudes[g]
            energies = 0.5 * np.einsum("n,knm,m->k", f, parts, f)
            assert energies.sum() == pytest.approx(limbs.strain_energies[g], rel=1e-12)
            total += energies.sum()
    work = 0.5 * float(np.dot(WRENCH, result.deflection))
    # U = W^T D / 2: a sum of 36 energies of mixed size, equal to 1e-10.
    assert total == pytest.approx(work, rel=1e-10)
    assert result.strain_energy_total == pytest.approx(work, rel=1e-10)


def test_flexures_hold_the_directions_no_actuator_holds() -> None:
    from parastiff.model.build import render_template
    from parastiff.model.builtin import xacro_dir

    text = render_template(xacro_dir() / "stewart_gough.urdf.xacro", {"platform_radius": "0.0"})  # every leg through the centre
    mech = parastiff.load_mechanism_from_string(text, name="concurrent")
    with pytest.raises(parastiff.SingularConfigurationError):
        mech.home().analyze(WRENCH)
    flexible = with_legs(mech, flexure_leg())
    k = flexible.home().stiffness_matrix
    assert np.linalg.matrix_rank(k, tol=1e-9 * np.abs(k).max()) == 6
    result = flexible.home().analyze(WRENCH)
    assert np.isfinite(result.deflection).all() and result.condition_number < 1e12
    # The rotations are held by the joints alone: twice the rotational stiffness halves the rotation.
    stiffer = LegModel(
        tuple(
            dataclasses.replace(c, bending=2 * c.bending, torsion=2 * c.torsion) if isinstance(c, JointCompliance) else c
            for c in flexure_leg().components
        )
    )
    moment = [0, 0, 0, 1.0, -2.0, 0.5]
    soft = flexible.home().analyze(moment).deflection[3:]
    hard = with_legs(mech, stiffer).home().analyze(moment).deflection[3:]
    # Not exactly half: the rods' bending and torsion (l/EI, l/GJ about 1 % of 1/k_b, 1/k_t here) stay in series.
    assert rel(hard, soft / 2) < 0.02
    assert rel(hard, soft / 2) > 1e-4


def test_the_spherical_and_mixed_models_with_flexures_have_full_rank_stiffness() -> None:
    from tests.cases import POSES

    for name in ("spherical_3ups_3us", "mixed_5ups_1us"):
        mech = with_legs(parastiff.load(name), flexure_leg())
        cfg = mech.at(POSES[name][0])
        assert all(s.wrench_systems.shape[2] == 6 for s in cfg.limb_sets)
        k = cfg.stiffness_matrix
        assert np.linalg.eigvalsh(k)[0] > 0
        assert np.isfinite(cfg.analyze(WRENCH).deflection).all()


def test_the_batched_analysis_refuses_flexures_at_u_joints_with_a_message() -> None:
    mech = with_legs(parastiff.load("hexapod_6ups"), flexure_leg())
    with pytest.raises(InvalidInputError, match=r"limb leg1 \(UPS\): .* flexure joints at spherical joints \(SPS, SS\) only"):
        mech.analyze_many([POSE], WRENCH)


def test_the_components_of_flexure_legs_share_the_energy_and_the_strut_is_the_weak_link() -> None:
    # A multi-screw leg's component k stores f^T C_k f / 2 with sum_k C_k = C_i: the rows
    # of every leg add up to its U_i, all rows to W.D/2 (1e-12: rounding of sums of ~20 terms).
    mech = parastiff.load("precision_hexapod")
    for wrench in ([0.0, 0.0, -100.0, 0.0, 0.0, 0.0], [100.0, 0.0, 0.0, 0.0, 0.0, 0.0], [-30.0, 12.0, 400.0, 5.0, -8.0, 2.0]):
        result = mech.at([0.008, -0.006, 0.21, 0.05, -0.03, 0.08]).analyze(wrench)
        rows = result.breakdown
        assert [row.kind for row in rows[:3]] == ["joint", "spring", "joint"]  # one row per component, not per leg
        assert sum(row.share for row in rows) == pytest.approx(1.0, rel=1e-12)
        for limb in result.limbs:
            assert sum(row.energy for row in rows if row.limb == limb.name) == pytest.approx(limb.strain_energy, rel=1e-12)
        assert result.weakest_links()[0].component == "strut"
    # a spring stores N^2 / (2 k) of the leg's axial force N alone (1e-12: rounding); the flexures
    # store their axial share and their bending and shear, so the strut's share of U is a little
    # below its share of the axial compliance, 1/20 / (1/20 + 2/94) [um/N]
    home = mech.home().analyze([0.0, 0.0, -100.0, 0.0, 0.0, 0.0])
    strut = sum(row.energy for row in home.breakdown if row.component == "strut")
    assert strut == pytest.approx(sum(limb.force**2 / (2 * 20e6) for limb in home.limbs), rel=1e-12)
    assert 0.999 * (1 / 20) / (1 / 20 + 2 / 94) < strut / home.strain_energy_total < (1 / 20) / (1 / 20 + 2 / 94)
