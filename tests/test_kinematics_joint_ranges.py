"""Joint ranges: a U joint's URDF limits and the cones of S joints, the same in ``at()`` and in the batch.

The built-in models set wide-angle ranges (xacro/models.toml: U joints +-60 deg, cones of 60 deg
at the base and 75 deg at the platform; the machining and precision hexapods their own), so the
platform turned upside down is refused everywhere.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import parastiff
from parastiff.batch.joint_ranges import base_angles, within
from parastiff.batch.kernels.status import OK, UNREACHABLE
from parastiff.errors import ModelFormatError, UnreachablePoseError

MIRRORED = {  # the platform below the base, or turned upside down (the 3- and 5-DOF models)
    "spherical_3ups_3us": {"roll": math.pi, "pitch": 0.0, "yaw": 0.0},
    "mixed_5ups_1us": {"x": 0.0, "y": 0.0, "roll": math.pi, "pitch": 0.0, "yaw": 0.0},
}


def mirrored(mech: parastiff.Mechanism) -> dict[str, float] | list[float]:
    if mech.name in MIRRORED:
        return MIRRORED[mech.name]
    home = mech.home_pose.as_vector()
    return [home[0], home[1], -home[2], 0.0, 0.0, 0.0]


@pytest.mark.parametrize("name", parastiff.builtin_names())
def test_the_mirrored_pose_of_every_built_in_model_is_refused_naming_a_joint(name):
    mech = parastiff.load(name)
    pose = mirrored(mech)
    with pytest.raises(
        UnreachablePoseError, match=r"limb \w+'s (base|platform) joint would turn [\d.]+ deg off its axis|joint \w+ would be at"
    ):
        mech.at(pose)
    if mech.mobility == 6:  # the batch: the same pose is unreachable, its numbers NaN
        batch = mech.analyze_many(np.array([pose, mech.home_pose.as_vector()]), [0, 0, -1, 0, 0, 0])
        assert batch.status.tolist() == [UNREACHABLE, OK]
        assert np.isnan(batch.vwi[0]) and np.isfinite(batch.vwi[1])
        if any(limb.general for limb in mech.limbs):  # offset Cardans: the loaded batch takes ideal joints only
            with pytest.raises(parastiff.InvalidInputError, match="the loaded batch needs two-force legs"):
                mech.analyze_many_loaded(np.array([pose]), [0, 0, -1, 0, 0, 0], stiffness=False)
            return
        loaded = mech.analyze_many_loaded(np.array([pose]), [0, 0, -1, 0, 0, 0], stiffness=False)
        assert loaded.status.tolist() == [UNREACHABLE]


SIXTY_DEGREES = 'lower="-1.0471975511965976" upper="1.0471975511965976"'


def tight_u_joints(degrees: float) -> parastiff.Mechanism:
    """hexapod_6ups with its U joints limited to +-degrees (its built-in +-60 deg binds only past the strokes)."""
    from parastiff.model.builtin import resolve_model

    text = resolve_model("hexapod_6ups").read_text(encoding="utf-8")
    assert text.count(SIXTY_DEGREES) == 12
    limit = math.radians(degrees)
    return parastiff.load_mechanism_from_string(text.replace(SIXTY_DEGREES, f'lower="{-limit!r}" upper="{limit!r}"'), name="tight_u")


def tight_flexure_cones(degrees: float) -> parastiff.Mechanism:
    """precision_hexapod (legs with flexure joints: the flexure kernel) with cones of ``degrees`` instead of 25 deg."""
    from parastiff.model.builtin import resolve_model

    text = resolve_model("precision_hexapod").read_text(encoding="utf-8")
    assert text.count('cone="25 deg"') == 12
    return parastiff.load_mechanism_from_string(text.replace('cone="25 deg"', f'cone="{degrees} deg"'), name="tight_flexure")


@pytest.mark.parametrize("name", ["paper_6sps", "hexapod_6ups", "machining_hexapod", "tight_flexure", "tight_u"])
def test_the_batch_and_at_agree_on_poses_either_side_of_the_ranges(name):
    # Random poses with angles up to 0.9 rad: some pass a cone or a U limit, some do not; a pose is
    # unreachable in the batch exactly when at() refuses it (for its strokes or its joints).
    makers = {"tight_u": lambda: tight_u_joints(15.0), "tight_flexure": lambda: tight_flexure_cones(3.0)}
    mech = makers[name]() if name in makers else parastiff.load(name)
    rng = np.random.default_rng(5)
    home = mech.home_pose.as_vector()
    scale = 0.2 if name == "tight_flexure" else 1.0  # its struts' short stroke
    poses = home + rng.uniform(-1.0, 1.0, (300, 6)) * np.array([0.05, 0.05, 0.05, 0.9, 0.9, 0.9]) * scale
    batch = mech.analyze_many(poses, [0, 0, -1, 0, 0, 0])  # the flexure kernel for tight_flexure
    joint_refusals = 0
    for pose, status in zip(poses, batch.status, strict=True):
        try:
            mech.at(pose)
            refused = False
        except UnreachablePoseError as exc:
            refused = True
            joint_refusals += "joint" in str(exc)
        assert refused == (status == UNREACHABLE), (pose, status)
    assert joint_refusals >= 10  # the sample reaches past the joints' ranges, not only the strokes


def test_the_u_angles_of_the_range_check_are_the_closed_forms_joint_coordinates():
    # base_angles (the batch's formula for a Cardan cross across the leg) against Pinocchio's q of the
    # U joints at poses at() accepts: the same angles to rounding (1e-12 rad).
    mech = parastiff.load("hexapod_6ups")
    ranges = mech.joint_ranges
    assert ranges is not None
    rng = np.random.default_rng(2)
    checked = 0
    for pose in mech.home_pose.as_vector() + rng.uniform(-1.0, 1.0, (40, 6)) * np.array([0.03, 0.03, 0.03, 0.4, 0.4, 0.4]):
        try:
            cfg = mech.at(pose)
        except UnreachablePoseError:
            continue
        legs = np.array([lk.platform_point - lk.base_point for lk in cfg.limbs])
        angles = base_angles(ranges, (legs / np.linalg.norm(legs, axis=1)[:, None])[None])[0]
        start = mech.closed_form
        q = np.asarray(cfg.q)
        np.testing.assert_allclose(angles, np.stack([q[start.q_index1], q[start.q_index2]], axis=1), rtol=0, atol=1e-12)
        checked += 1
    assert checked >= 30


def test_a_u_limit_names_the_joint_and_its_angle():
    mech = tight_u_joints(10.0)
    home = mech.home_pose.as_vector()
    mech.at(home + [0.02, 0.0, 0.0, 0.0, 0.0, 0.0])  # 2 cm: the legs tilt by less than 10 deg
    with pytest.raises(
        UnreachablePoseError, match=r"limb leg\d's joint leg\d_u[12] would be at -?[\d.]+ deg, outside its range \[-10, 10\] deg"
    ):
        mech.at(home + [0.15, 0.0, 0.0, 0.0, 0.0, 0.0])


def test_a_ranges_whole_turn_does_not_bind_and_a_range_holds_modulo_a_turn():
    low, high = np.array(0.0), np.array(2.0 * np.pi)
    assert within(np.array(-0.3), low, high)  # [0, 360] deg: -17 deg is 343 deg
    assert within(np.array(-0.3), np.array(-np.pi / 2), np.array(0.0))
    assert not within(np.array(-0.3), np.array(0.0), np.array(np.radians(300.0)))  # 343 deg is past 300
    assert within(np.array(-1.2), np.array(0.0), np.array(np.radians(300.0)))  # -69 deg is 291 deg
    assert within(np.array(1e-10), np.array(-np.inf), np.array(0.0))  # an unlimited side, the tolerance


def test_cones_from_a_sidecar_and_from_the_urdf_element(tmp_path, ups_text):
    import re

    text = re.sub(r' (base|platform)_cone="[^"]*"', "", ups_text)  # no range written: unlimited cones
    mech = parastiff.load_mechanism_from_string(text)
    assert mech.joint_ranges is not None and not np.isfinite(mech.joint_ranges.platform_cone).any()
    text = text.replace('<limb closure="leg1_s" name="leg1">', '<limb closure="leg1_s" name="leg1" platform_cone="0.2">', 1)
    mech = parastiff.load_mechanism_from_string(text)
    assert mech.joint_ranges.platform_cone[0] == 0.2 and not np.isfinite(mech.joint_ranges.platform_cone[1:]).any()
    with pytest.raises(
        UnreachablePoseError, match=r"limb leg1's platform joint would turn 1[\d.]+ deg off its axis, beyond its cone of 11.46 deg"
    ):
        mech.at(mech.home_pose.as_vector() + [0.0, 0.0, 0.0, 0.25, 0.0, 0.0])
    for bad, message in (
        ('platform_cone="200 deg"', r"platform_cone must be an angle in \(0, 180\] deg"),
        ('platform_cone="3 parsec"', "unit"),
    ):
        with pytest.raises(ModelFormatError, match=message):
            parastiff.load_mechanism_from_string(text.replace('platform_cone="0.2"', bad, 1))


def test_a_sidecar_states_cones_with_units(tmp_path):
    from parastiff.model.sidecar import read_sidecar

    side = tmp_path / "robot.parastiff.toml"
    side.write_text(
        '[platform]\nlink = "platform"\n[[closure]]\nname = "c"\nlink1 = "a"\nxyz1 = [0, 0, 0.4]\nlink2 = "platform"\n'
        '[[limb]]\nname = "leg1"\nclosure = "c"\nyoung = 2.1e11\ndiameter = 0.06\nbase_cone = "35 deg"\nplatform_cone = 0.5\n'
    )
    limb = read_sidecar(side).limbs[0]
    assert limb.base_cone == pytest.approx(math.radians(35.0), rel=1e-15) and limb.platform_cone == 0.5


@pytest.mark.parametrize("name", ["paper_6sps", "tight_u"])
def test_the_compiled_check_marks_the_poses_numpy_marks(name):
    # The numba kernel compares without asin or atan2 (cos, sin and tan of the limits), numpy with
    # the angles: the same poses, on 20 000 random poses either side of the ranges. Only a pose within
    # rounding (~1e-15 rad) of a limit could part them: about 2e-10 of a chance for this sample.
    from .conftest import require_module

    require_module("numba", "pip install parastiff[fast]")
    mech = tight_u_joints(15.0) if name == "tight_u" else parastiff.load(name)
    rng = np.random.default_rng(8)
    poses = mech.home_pose.as_vector() + rng.uniform(-1.0, 1.0, (20000, 6)) * np.array([0.05, 0.05, 0.05, 0.9, 0.9, 0.9])
    by_numpy = mech.analyze_many(poses, [0, 0, -1, 0, 0, 0], backend="numpy")
    by_numba = mech.analyze_many(poses, [0, 0, -1, 0, 0, 0], backend="numba")
    np.testing.assert_array_equal(by_numba.status, by_numpy.status)
    assert 2000 < int((by_numba.status == UNREACHABLE).sum()) < 19000
    assert np.isnan(by_numba.vwi[by_numba.status == UNREACHABLE]).all()


@pytest.mark.parametrize("name", ["paper_6sps", "tight_u"])
def test_the_loaded_batch_refuses_the_poses_the_stiffness_batch_refuses(name):
    # Each compiled kernel checks the ranges on the leg directions it holds: the loaded kernel and
    # the stiffness kernel mark the same poses unreachable.
    from .conftest import require_module

    require_module("numba", "pip install parastiff[fast]")
    mech = tight_u_joints(15.0) if name == "tight_u" else parastiff.load(name)
    rng = np.random.default_rng(4)
    poses = mech.home_pose.as_vector() + rng.uniform(-1.0, 1.0, (2000, 6)) * np.array([0.05, 0.05, 0.05, 0.9, 0.9, 0.9])
    stiffness = mech.analyze_many(poses, [0, 0, -1, 0, 0, 0])
    loaded = mech.analyze_many_loaded(poses, [0, 0, -1, 0, 0, 0], stiffness=False)
    np.testing.assert_array_equal(loaded.status == UNREACHABLE, stiffness.status == UNREACHABLE)
    assert 200 < int((loaded.status == UNREACHABLE).sum()) < 1900
