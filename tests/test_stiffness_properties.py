"""Properties of the stiffness model on random valid hexapods, random reachable poses and random wrenches.

The designs are rendered from the xacro template (xacro/stewart_gough.urdf.xacro)
with random radii, joint spacings, heights and limb types; each property is
checked on examples hypothesis draws. With the environment variable CI set, the
examples are derandomized (the same on every run); the file runs in well under a
minute either way.
"""

from __future__ import annotations

import warnings
from functools import lru_cache

import numpy as np
import pytest

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, Phase, assume, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

import parastiff  # noqa: E402
from parastiff.model.build import render_template  # noqa: E402
from parastiff.model.builtin import xacro_dir  # noqa: E402
from parastiff.spatial import Pose, rpy_to_matrix  # noqa: E402

PHASES = (Phase.explicit, Phase.reuse, Phase.generate)  # no shrinking: a failure is reported as drawn, fast
settings.register_profile(
    "ci", derandomize=True, max_examples=20, deadline=None, suppress_health_check=[HealthCheck.too_slow], phases=PHASES
)
# One derandomized profile everywhere: the examples drawn follow the test's name, not the run, so every
# machine and every run checks the same designs (a failure found once is found again, on any machine).
settings.load_profile("ci")

SYMMETRY = 1e-12
"""Relative asymmetry of K allowed: K = J^T diag(k) J is symmetric up to rounding."""

BALANCE = 1e-9
"""Relative residual allowed in energy and force balances: solved with K well conditioned, rounding only."""

BATCH = 1e-10
"""Relative difference allowed between the batched and the single-pose analysis (the brief's 1e-10)."""

SCALED = 1e-9
"""Relative difference allowed between K of a scaled or moved design and the prediction: rounding through a closure solve."""

LIMB_TYPES = ("UPS", "SPS")


@st.composite
def designs(draw: st.DrawFn) -> tuple[tuple[str, str], ...]:
    """xacro arguments of a random hexapod that assembles (lengths [m], angles [deg])."""
    types = draw(st.sampled_from(LIMB_TYPES))
    args = {
        "limb_types": ",".join([types] * 6),
        "base_radius": f"{draw(st.floats(0.15, 0.3)):.4f}",
        "platform_radius": f"{draw(st.floats(0.08, 0.2)):.4f}",
        "base_beta0": f"{draw(st.floats(70.0, 110.0)):.2f}",
        "platform_beta0": f"{draw(st.floats(70.0, 110.0)):.2f}",
        "height": f"{draw(st.floats(0.3, 0.6)):.4f}",
        "diameter": f"{draw(st.floats(0.02, 0.08)):.4f}",
        "min_length": "0.05",
        "max_length": "3.0",
    }
    return tuple(sorted(args.items()))


@lru_cache(maxsize=64)
def urdf_text(design: tuple[tuple[str, str], ...], scale: float = 1.0) -> str:
    """The design's URDF, every length multiplied by ``scale``."""
    args = dict(design)
    if scale != 1.0:
        for key in ("base_radius", "platform_radius", "height", "min_length", "max_length"):
            args[key] = repr(float(args[key]) * scale)
    return render_template(xacro_dir() / "stewart_gough.urdf.xacro", args)


def mechanism(design: tuple[tuple[str, str], ...], scale: float = 1.0, base_motion: Pose | None = None) -> parastiff.Mechanism:
    """The design loaded; with ``base_motion``, under a new root link that places the base at that pose."""
    text = urdf_text(design, scale)
    if base_motion is not None:
        x, y, z, roll, pitch, yaw = (float(v) for v in base_motion.as_vector())
        root = (
            '<link name="world"/><joint name="world_to_base" type="fixed"><parent link="world"/><child link="base"/>'
            f'<origin xyz="{x!r} {y!r} {z!r}" rpy="{roll!r} {pitch!r} {yaw!r}"/></joint>'
        )
        start = text.index(">", text.index("<robot")) + 1
        text = text[:start] + root + text[start:]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", parastiff.ModelRepairWarning)
        return parastiff.load_mechanism_from_string(text, name="random")


offsets = st.tuples(
    *[st.floats(-0.02, 0.02)] * 3,
    *[st.floats(-0.05, 0.05)] * 3,
)
"""Pose offsets from the home pose [m, rad]."""

wrenches = st.tuples(*[st.floats(-100.0, 100.0)] * 6).filter(lambda w: float(np.linalg.norm(w)) > 1e-3)
"""Wrenches (F [N]; M [N m])."""


def analysed(mech: parastiff.Mechanism, pose: np.ndarray, wrench: np.ndarray) -> parastiff.StiffnessResult:
    """The analysis at ``pose``, or the example discarded when the pose is unreachable or singular."""
    try:
        return mech.at(pose).analyze(wrench)
    except (parastiff.UnreachablePoseError, parastiff.SingularConfigurationError, parastiff.ClosureFailedError):
        assume(False)
        raise AssertionError("unreachable") from None


def relative(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.max(np.abs(np.asarray(a) - np.asarray(b))) / max(float(np.max(np.abs(b))), 1e-300))


@given(designs(), offsets, wrenches)
def test_k_is_symmetric_positive_definite_and_balances_energy_and_forces(design, offset, wrench):
    mech = mechanism(design)
    pose = mech.home_pose.as_vector() + np.array(offset)
    w = np.array(wrench)
    res = analysed(mech, pose, w)
    k = res.stiffness_matrix
    assert relative(k, k.T) < SYMMETRY
    assert np.linalg.eigvalsh((k + k.T) / 2).min() > 0
    # W . D / 2 = sum of U_i (Clapeyron: the work of the load is the strain energy stored)
    work = float(w @ res.deflection) / 2
    energies = sum(limb.strain_energy for limb in res.limbs)
    assert abs(work - energies) <= BALANCE * abs(work)
    assert abs(res.strain_energy_total - energies) <= BALANCE * abs(work)
    # equilibrium: sum f_i $_i = W, $_i the unit line screw of limb i about the platform reference point
    reference = pose[:3]
    total = np.zeros(6)
    for limb in res.limbs:
        u = (limb.platform_point - limb.base_point) / np.linalg.norm(limb.platform_point - limb.base_point)
        total += limb.force * np.concatenate([u, np.cross(limb.platform_point - reference, u)])
    assert np.max(np.abs(total - w)) <= BALANCE * float(np.max(np.abs(w))) * 10


@pytest.mark.slow  # a long property run (the first property stays in the daily loop)
@given(designs(), st.lists(offsets, min_size=1, max_size=4), wrenches)
def test_the_batch_gives_the_single_pose_results(design, offset_list, wrench):
    mech = mechanism(design)
    poses = mech.home_pose.as_vector() + np.array(offset_list)
    w = np.array(wrench)
    singles = [analysed(mech, pose, w) for pose in poses]
    batch = mech.analyze_many(poses, w, stiffness=True, forces=True)
    assert (batch.status == 0).all()
    for i, single in enumerate(singles):
        assert relative(batch.stiffness_matrix[i], single.stiffness_matrix) < BATCH
        assert relative(batch.deflection[i], single.deflection) < BATCH
        assert abs(batch.vwi[i] - single.vwi) <= BATCH * abs(single.vwi)
        assert relative(batch.forces[i], single.forces) < BATCH


@pytest.mark.slow  # a long property run (the first property stays in the daily loop)
@given(designs(), offsets, st.sampled_from([0.5, 2.0, 5.0]))
def test_k_blocks_scale_as_s_to_the_minus_one_zero_and_one_with_the_lengths(design, offset, s):
    # lengths x s, the same section and modulus: k_i = E A / L scales as 1/s, the moment arm of $_i as s,
    # so K_tt ~ 1/s, K_tr ~ s^0, K_rr ~ s
    mech = mechanism(design)
    scaled = mechanism(design, scale=s)
    pose = mech.home_pose.as_vector() + np.array(offset)
    pose_s = np.concatenate([pose[:3] * s, pose[3:]])
    k = analysed(mech, pose, np.array([0, 0, -1.0, 0, 0, 0])).stiffness_matrix
    ks = analysed(scaled, pose_s, np.array([0, 0, -1.0, 0, 0, 0])).stiffness_matrix
    factor = np.block([[np.full((3, 3), 1 / s), np.ones((3, 3))], [np.ones((3, 3)), np.full((3, 3), s)]])
    assert relative(ks, k * factor) < SCALED


@pytest.mark.slow  # a long property run (the first property stays in the daily loop)
@given(designs(), offsets, st.tuples(*[st.floats(-1.0, 1.0)] * 3, *[st.floats(-np.pi, np.pi)] * 3))
def test_moving_the_whole_base_rigidly_moves_nothing_in_k_seen_from_the_moved_base(design, offset, motion):
    mech = mechanism(design)
    base = Pose.from_vector(motion)
    moved = mechanism(design, base_motion=base)
    pose = mech.home_pose.as_vector() + np.array(offset)
    local = Pose.from_vector(pose)
    rotation = rpy_to_matrix(motion[3:])
    in_world = Pose.from_matrix(rotation @ local.rotation, rotation @ local.translation + np.array(motion[:3]))
    k = analysed(mech, pose, np.array([0, 0, -1.0, 0, 0, 0])).stiffness_matrix
    k_world = analysed(moved, in_world.as_vector(), np.array([0, 0, -1.0, 0, 0, 0])).stiffness_matrix
    r6 = np.kron(np.eye(2), rotation)  # K expressed in world axes about the same reference point
    assert relative(r6.T @ k_world @ r6, k) < SCALED
