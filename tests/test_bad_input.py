"""Bad input: each fault raises its own error, with a message that names it."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest

import parastiff
from parastiff import load_mechanism_from_string


def test_malformed_xml(paper_text):
    with pytest.raises(parastiff.ModelFormatError, match="malformed XML"):
        load_mechanism_from_string(paper_text[:-30])


def test_entity_bomb_is_refused_without_expansion():
    bomb = (
        '<?xml version="1.0"?><!DOCTYPE lolz [<!ENTITY lol "lol">'
        + "".join(f'<!ENTITY lol{i} "{("&lol" + str(i - 1) + ";") * 10 if i else "&lol;" * 10}">' for i in range(1, 10))
        + ']><robot name="x"><link name="&lol9;"/></robot>'
    )
    with pytest.raises(parastiff.ModelFormatError, match="entity declarations are not allowed"):
        load_mechanism_from_string(bomb)


def test_external_entity_is_refused():
    xxe = '<?xml version="1.0"?><!DOCTYPE r [<!ENTITY x SYSTEM "file:///etc/passwd">]><robot name="x">&x;</robot>'
    with pytest.raises(parastiff.ModelFormatError, match="entity"):
        load_mechanism_from_string(xxe)


def test_closure_naming_a_missing_link(paper_text):
    text = paper_text.replace('<link1 link="leg3_rod"', '<link1 link="leg3_rodd"', 1)
    with pytest.raises(parastiff.ModelTopologyError, match=r"leg3_s.*link1.*'leg3_rodd'.*which is not in the URDF; nearest: leg3_rod, "):
        load_mechanism_from_string(text)
    far = paper_text.replace('<link1 link="leg3_rod"', '<link1 link="zz"', 1)
    with pytest.raises(parastiff.ModelTopologyError, match=r"'zz', which is not in the URDF; links: base, "):
        load_mechanism_from_string(far)  # nothing near: the model's links


def test_closure_points_that_do_not_coincide_are_assembled(paper_text):
    # One platform point moved by 1 cm: the loops are open at q = 0, so they are
    # assembled (the legs move until every closure meets, 1e-10 m; the platform stays
    # at its home pose, since the legs can close the loops on their own), and one
    # warning says so.
    text = re.sub(r'(<link2 link="platform" xyz=")([-\d.e]+)', lambda m: m.group(1) + str(float(m.group(2)) + 0.01), paper_text, count=1)
    with pytest.warns(parastiff.ModelRepairWarning, match=r"assembled the loops .*largest gap 0\.01"):
        mech = load_mechanism_from_string(text)
    assert mech.home().closure_residual() < 1e-10
    reference = load_mechanism_from_string(paper_text)
    assert np.abs(mech.home_pose.as_vector() - reference.home_pose.as_vector()).max() < 1e-12


def test_loops_that_cannot_be_assembled_are_refused_with_every_gap(all_mechs):
    # The spherical model's three US legs meet at the centre; lengthening us1's rod
    # point by 1 m asks |C - A1| = 1.4 m while |C - A2| = |C - A3| = 0.4 m with the
    # anchors 0.35 m apart: no configuration closes the loops.
    text = Path(all_mechs["spherical_3ups_3us"].source).read_text()
    match = re.search(r'(<loop_closure name="us1[^"]*"[^>]*>\s*<link1 link="[^"]+" xyz=")([^"]+)"', text)
    assert match is not None
    x, y, z = (float(v) for v in match.group(2).split())
    text = text[: match.start(2)] + f"{x} {y} {z + 1.0}" + text[match.end(2) :]
    with pytest.raises(parastiff.AssemblyError) as refused:
        load_mechanism_from_string(text)
    # The message lists every closure in file order with its gap where the iteration starts: us1_s is
    # 1 m open (its point moved by exactly 1 m along z from where it met its partner), every other one
    # is closed. Where a Newton iteration that does not converge ends differs between CPUs, so the
    # message leaves it out; this assertion is the whole list, which is the same on every machine.
    message = str(refused.value)
    listed = re.search(r"closure gaps \[m or rad\] at the assembly configuration: ([^)]*)\)", message)
    assert listed is not None, message
    assert listed.group(1) == "us1_s 1; ups1_s closed; us2_s closed; ups2_s closed; us3_s closed; ups3_s closed"
    assert "100 Newton steps did not close them" in message
    assert set(refused.value.gaps) == {"us1_s", "ups1_s", "us2_s", "ups2_s", "us3_s", "ups3_s"}


def test_a_leg_with_two_prismatic_joints_is_refused(ups_text):
    # Turn leg2's second U revolute into a slide: U-P-P-S has two prismatic joints and no single actuator.
    text = ups_text.replace('<joint name="leg2_u2" type="revolute">', '<joint name="leg2_u2" type="prismatic">', 1)
    with pytest.raises(parastiff.LimbTypeError, match=r"limb leg2: its joints form R-P-P-S with 2 prismatic joints \(leg2_u2, leg2_p\)"):
        load_mechanism_from_string(text)


def test_limb_naming_a_missing_closure(paper_text):
    text = paper_text.replace('closure="leg4_s"', 'closure="leg4_x"', 1)
    with pytest.raises(parastiff.ModelTopologyError, match=r"'leg4_x', which is not a <loop_closure>"):
        load_mechanism_from_string(text)


def test_pose_out_of_reach_names_limb_length_and_stroke(paper_mech):
    with pytest.raises(
        parastiff.UnreachablePoseError, match=r"limb leg1 \(SPS\) would need length 0\.90\d+ m, outside its stroke \[0\.3, 0\.6\] m"
    ):
        paper_mech.at([0, 0, 0.9, 0, 0, 0])


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_nan_or_infinite_pose_and_wrench(paper_mech, bad):
    with pytest.raises(parastiff.InvalidInputError, match="pose must be finite"):
        paper_mech.at([0, 0, bad, 0, 0, 0])
    cfg = paper_mech.at([0, 0, 0.43, 0, 0, 0])
    with pytest.raises(parastiff.InvalidInputError, match="wrench must be finite"):
        cfg.analyze([0, 0, bad, 0, 0, 0])


@pytest.mark.parametrize(
    ("old", "new", "what"),
    [
        ('young="210000000000.0"', 'young="-2.1e11"', "young"),
        ('young="210000000000.0"', 'young="0"', "young"),
        ('diameter="0.06"', 'diameter="0"', "diameter"),
        ('<section diameter="0.06"/>', '<section area="-1e-3"/>', "area"),
        ('young="210000000000.0"', 'young="nan"', "young"),
    ],
)
def test_non_positive_material_or_section(paper_text, old, new, what):
    text = paper_text.replace(old, new, 1)
    with pytest.raises(parastiff.ModelFormatError, match=rf'<limb name="leg1">.*{what} must be a positive finite number'):
        load_mechanism_from_string(text)


@pytest.mark.parametrize("wrench", [[0, 0, -1], [0, 0, -1, 0, 0, 0, 0]])
def test_wrench_of_the_wrong_length(paper_mech, wrench):
    cfg = paper_mech.at([0, 0, 0.43, 0, 0, 0])
    with pytest.raises(parastiff.InvalidInputError, match=f"wrench must have 6 components, got {len(wrench)}"):
        cfg.analyze(wrench)


def test_unknown_model_lists_builtins():
    with pytest.raises(parastiff.UnknownModelError, match="built-in models: paper_6sps"):
        parastiff.load("no_such_model")


def test_urdf_without_extension_and_without_sidecar(paper_text):
    text = re.sub(r"<loop_closure.*?</loop_closure>|<limb .*?</limb>|<platform [^>]*/>", "", paper_text, flags=re.S)
    with pytest.raises(parastiff.ModelFormatError, match="no <loop_closure>"):
        load_mechanism_from_string(text)


def test_singular_pose_is_reported_with_condition_number(all_mechs):
    # The 3-3 octahedral platform turned by 90 deg about the vertical is the classical
    # singularity: K loses rank and the analysis must refuse to invert it.
    mech = all_mechs["stewart_3_3"]
    with pytest.raises(parastiff.SingularConfigurationError, match="condition number"):
        mech.at([0, 0, 0.43, 0, 0, math.pi / 2]).analyze([0, 0, -1, 0, 0, 0])


def test_gimbal_lock_of_a_spherical_joint_is_detected(paper_mech):
    # Three revolute joints x-y-z model the base S joint; with the middle one at
    # 90 deg the first and third axes line up and the joint loses a rotation.
    from parastiff.kinematics import Configuration

    cfg = paper_mech.home()
    q = cfg.q.copy()
    model = paper_mech.model
    q[model.joints[model.getJointId("leg1_s2")].idx_q] = math.pi / 2
    locked = Configuration(paper_mech, q, cfg.pose)
    with pytest.raises(parastiff.SingularConfigurationError, match=r"limb leg1: its S joint \(leg1_s1, leg1_s2, leg1_s3\) has lost rank"):
        locked.analyze([0, 0, -1, 0, 0, 0])


def test_failed_build_writes_nothing(tmp_path, monkeypatch):
    from parastiff.model import build as build_module
    from parastiff.model.builtin import BuiltinModel

    broken = BuiltinModel("broken", "stewart_gough.urdf.xacro", "", {"limb_types": "UPS,UPS"})  # five limbs short
    monkeypatch.setattr(build_module, "builtin_models", lambda: (broken,))
    with pytest.raises(parastiff.BuildError, match="limb_types must list six limbs, got 2"):
        build_module.build_models(None, tmp_path)
    assert list(tmp_path.iterdir()) == []


def test_an_unknown_name_is_a_key_error_that_lists_the_names(paper_mech):
    # One error for every lookup by name: a ParastiffError (the CLI's one line) and a KeyError (a mapping's).
    result = paper_mech.home().analyze([0, 0, -1, 0, 0, 0])
    for lookup, kind in ((paper_mech.limb, "limb"), (result.limb, "limb"), (paper_mech.home().frame_placement, "frame")):
        with pytest.raises(parastiff.UnknownNameError) as refused:
            lookup("leg7")
        assert isinstance(refused.value, KeyError) and isinstance(refused.value, parastiff.ParastiffError)
        assert refused.value.name == "leg7" and str(refused.value).startswith(f"no {kind} 'leg7'; {kind}s: ")
        if kind == "limb":
            assert refused.value.available == ("leg1", "leg2", "leg3", "leg4", "leg5", "leg6")
        else:
            assert "platform" in refused.value.available


def test_the_public_errors_and_the_payload_are_exported():
    for name in ("Payload", "EquilibriumError", "MemoryLimitError", "ClusterError", "UnknownNameError"):
        assert name in parastiff.__all__ and getattr(parastiff, name).__name__ == name
    assert set(parastiff.errors.__all__) <= set(dir(parastiff.errors))
    assert "EquilibriumError" in parastiff.errors.__all__
