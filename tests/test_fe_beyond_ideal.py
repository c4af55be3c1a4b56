"""FE model options beyond the analytic model's assumptions: compliant joints and a flexible platform."""

from __future__ import annotations

import pytest

from parastiff.model.paper import TABLE2

pytestmark = pytest.mark.slow  # OpenSees: slow by nature, outside the daily loop (-m 'not slow')

AGREE = 1e-9  # same linear problem in both models: rounding only (see test_fe_agreement)


@pytest.mark.parametrize("element", ["beam", "truss"])
@pytest.mark.parametrize("case", TABLE2, ids=lambda c: f"pose{c.number}")
def test_compliant_joints_match_series_springs(fe, paper_mech, case, element):
    """FE joint springs k_j equal the analytic model with C_i = L/EA + 2/k_j."""
    k_j = 2e9  # [N/m], comparable to the rod's EA/L ~ 1.3e9 N/m, so the effect is large
    cfg = paper_mech.at(case.pose)
    options = fe.FEOptions(element=element, joint_stiffness=k_j)
    check = fe.compare(cfg, case.wrench, options, analytic=fe.analytic_with_joint_compliance(cfg, case.wrench, k_j))
    assert check.max_error < AGREE, check.as_dict()
    ideal = fe.compare(cfg, case.wrench, options)
    assert ideal.max_deflection_error > 0.1  # and the ideal analytic model misses it


def test_joint_compliance_scales_pose1_as_predicted(fe, paper_mech):
    """At pose 1 all legs are alike: D grows by exactly (L/EA + 2/k_j) / (L/EA)."""
    cfg = paper_mech.at(TABLE2[0].pose)
    limb = paper_mech.limbs[0]
    rod = limb.rod.young * limb.rod.area / cfg.limb_lengths()[0]
    k_j = 100 * rod
    check = fe.compare(cfg, TABLE2[0].wrench, fe.FEOptions(joint_stiffness=k_j))
    ratio = check.fe_deflection[2] / check.analytic_deflection[2]
    assert ratio == pytest.approx(1 + 2 * rod / k_j, rel=1e-9)


@pytest.mark.parametrize("case", TABLE2, ids=lambda c: f"pose{c.number}")
def test_flexible_platform_keeps_limb_forces(fe, paper_mech, case):
    """Six two-force legs on one body are statically determinate: forces do not depend on the platform's stiffness."""
    cfg = paper_mech.at(case.pose)
    for platform in (fe.ShellPlatform(thickness=0.03), fe.FramePlatform(diameter=0.05)):
        check = fe.compare(cfg, case.wrench, fe.FEOptions(platform=platform))
        assert check.max_force_error < 1e-8, platform  # rounding in a larger, worse conditioned model
        assert check.max_deflection_error > 1e-2, platform  # but the deflection changes


@pytest.mark.parametrize("kind", ["shell", "frame"])
def test_stiff_flexible_platform_tends_to_rigid(fe, paper_mech, kind):
    """A platform a million times stiffer than steel gives the rigid-platform result.

    Tolerance 1e-3: a steel 30 mm plate changes pose-5 deflections by O(100) times the
    rigid value, so 1e6 times stiffer leaves O(1e-4).
    """
    case = TABLE2[4]
    cfg = paper_mech.at(case.pose)
    if kind == "shell":
        platform = fe.ShellPlatform(thickness=0.03, young=210e15)
    else:
        platform = fe.FramePlatform(diameter=0.05, young=210e15, shear=80e15)
    check = fe.compare(cfg, case.wrench, fe.FEOptions(platform=platform))
    assert check.max_deflection_error < 1e-3


def test_shell_mesh_is_converged_enough(fe, paper_mech):
    """Doubling the plate mesh changes pose-3 deflections by less than 5 % (pads catch different nodes)."""
    case = TABLE2[2]
    cfg = paper_mech.at(case.pose)
    coarse = fe.solve(cfg, case.wrench, fe.FEOptions(platform=fe.ShellPlatform(0.05)))
    fine = fe.solve(cfg, case.wrench, fe.FEOptions(platform=fe.ShellPlatform(0.05, rings=16, divisions=12)))
    errors, _ = fe.relative_errors(fine.deflection, coarse.deflection, (1, 1, 1, 0.15, 0.15, 0.15))
    assert errors.max() < 0.05


def test_flexible_platform_rejects_point_at_reference(fe, all_mechs):
    mech = all_mechs["spherical_3ups_3us"]
    cfg = mech.at(mech.home_pose)
    from parastiff import InvalidInputError

    with pytest.raises(InvalidInputError, match="frame platform"):
        fe.solve(cfg, [0, 0, -1, 0, 0, 0], fe.FEOptions(platform=fe.FramePlatform(0.03)))
