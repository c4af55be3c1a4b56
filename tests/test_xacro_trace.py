"""A template's traced run replayed for new arguments (parastiff.model.xacro_trace) against the real xacro's output.

The oracle is xacro itself: a replay must be the text xacro writes for the same arguments,
character for character (the replay computes the same operations on the same floats in the
same order, so nothing but an exact match is right).
"""

from __future__ import annotations

import random
from pathlib import Path

import numpy as np
import pytest

from parastiff.model.build import render_template
from parastiff.model.builtin import xacro_dir
from parastiff.model.xacro_trace import TemplateReplay, trace_template
from parastiff.synthesis import read_spec
from parastiff.synthesis.candidates import CandidateCache

SPS = "SPS,SPS,SPS,SPS,SPS,SPS"


def replay_of(template: Path, arguments: dict[str, str], free: list[str]) -> TemplateReplay:
    replay = trace_template(template, arguments, free, robot_name="candidate")
    assert isinstance(replay, TemplateReplay), replay
    replay.verify = 0  # the test compares every replay itself
    return replay


@pytest.mark.parametrize(
    ("template", "fixed", "ranges"),
    [
        (
            "stewart_gough.urdf.xacro",
            {"limb_types": SPS, "base_cone": "60", "platform_cone": "75"},
            {"height": (0.3, 0.6), "platform_radius": (0.08, 0.2), "platform_beta0": (10.0, 110.0)},
        ),
        (
            "stewart_gough.urdf.xacro",
            {"limb_types": "UPS,UPS,UPS,UPS,UPS,UPS"},
            {"cardan_offset": (0.0, 0.03), "base_cone": (30.0, 80.0), "diameter": (0.02, 0.08), "phase": (-20.0, 20.0)},
        ),
        ("precision_hexapod.urdf.xacro", {}, {"base_radius": (0.15, 0.25), "height": (0.15, 0.25), "diameter": (0.01, 0.03)}),
        ("spherical_3ups_3us.urdf.xacro", {}, {}),
    ],
)
def test_a_replay_is_xacros_text_for_random_arguments(template, fixed, ranges):
    path = xacro_dir() / template
    if not ranges:  # this template's own numeric arguments, each within +-20 % of its default
        import re

        text = path.read_text(encoding="utf-8")
        defaults = dict(re.findall(r'<xacro:arg name="(\w+)" default="([-0-9.eE]+)"', text))
        ranges = {k: (0.8 * float(v), 1.2 * float(v)) for k, v in defaults.items() if float(v) > 0}
        assert len(ranges) >= 3
    rng = random.Random(7)

    def draw() -> dict[str, str]:
        return {**fixed, **{k: repr(rng.uniform(lo, hi)) for k, (lo, hi) in ranges.items()}}

    replay = replay_of(path, draw(), sorted(ranges))
    replayed = 0
    for _ in range(12):
        arguments = draw()
        got = replay.render(arguments, robot_name="candidate")
        if got is None:  # only where a comparison of the template comes out otherwise than in the traced run
            assert replay.values(arguments) is None
            continue
        assert got == render_template(path, arguments, robot_name="candidate")
        replayed += 1
    assert replayed >= 6


def write_template(folder: Path, body: str) -> Path:
    path = folder / "t.urdf.xacro"
    path.write_text(
        '<?xml version="1.0"?>\n<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
        '  <xacro:arg name="h" default="0.4"/>\n  <xacro:property name="h" value="$(arg h)"/>\n'
        f"{body}\n</robot>\n",
        encoding="utf-8",
    )
    return path


def test_a_branch_on_a_free_argument_is_replayed_on_its_side_and_refused_beyond(tmp_path):
    path = write_template(
        tmp_path,
        '  <link name="a"><inertial><mass value="${2 * h if h &gt; 0.5 else h / 3}"/></inertial></link>\n'
        '  <xacro:if value="${h &lt;= 0.5}"><link name="short"/></xacro:if>\n'
        '  <link name="b"><visual><origin xyz="$(arg h) ${min(h, 0.45)} ${python.abs(-h) ** 2}"/></visual></link>',
    )
    replay = replay_of(path, {"h": "0.4"}, ["h"])
    for value in ("0.3", "0.41", "0.5"):  # the same side of h > 0.5 (and of min's comparison for 0.3, 0.41)
        expected = render_template(path, {"h": value}, robot_name="candidate")
        got = replay.render({"h": value}, robot_name="candidate")
        assert got in (expected, None)
        if value != "0.5":  # min(h, 0.45) compares h with 0.45: 0.5 is beyond it
            assert got == expected
    assert replay.render({"h": "0.7"}, robot_name="candidate") is None  # the other branch: xacro renders it


def test_a_conversion_the_trace_cannot_follow_is_named(tmp_path):
    path = write_template(tmp_path, '  <link name="a"><inertial><mass value="${int(h * 10)}"/></inertial></link>')
    reason = trace_template(path, {"h": "0.4"}, ["h"])
    assert reason == "int() of a free argument"


def test_text_made_of_a_traced_number_is_caught_by_the_check_against_xacro(tmp_path):
    # len(str(h)) reads the token's text, which the trace cannot see: the first replay's check against xacro finds it
    path = write_template(tmp_path, '  <link name="a"><inertial><mass value="${len(str(h))}"/></inertial></link>')
    replay = trace_template(path, {"h": "0.4"}, ["h"])
    assert isinstance(replay, TemplateReplay)
    assert replay.render({"h": "0.25"}) is None and replay.disabled is not None


def test_the_design_cache_runs_xacro_only_to_trace_and_to_check():
    spec = read_spec(
        {
            "template": "stewart_gough",
            "args": {"limb_types": SPS},
            "variables": {"height": [0.35, 0.5], "platform_radius": [0.1, 0.18]},
            "workspace": {"z": [-0.01, 0.01, 3]},
            "objective": {"maximize": "min_translational_stiffness"},
        }
    )
    cache = CandidateCache(spec)
    plain = CandidateCache(spec, replay=False)
    for k in range(6):
        values = {"height": 0.36 + 0.02 * k, "platform_radius": 0.11 + 0.01 * k}
        assert cache.candidate(values).urdf == plain.candidate(values).urdf
    assert isinstance(cache.replay, TemplateReplay)
    assert (cache.renders, cache.xacro_runs, cache.replay.verify) == (6, 0, 0)  # replays, the first two checked against xacro
    assert plain.xacro_runs == 6
    # and a replayed text, parsed by the C parser once the trace's markup passed the hardened parse,
    # loads as the same mechanism as the file parsed the hardened way: the same record, bit for bit
    from parastiff.importing import load_mechanism_from_string

    last = cache.candidate(values)
    hardened = load_mechanism_from_string(last.urdf, source="stewart_gough", name="candidate")
    for field in ("base_points", "platform_points", "home_pose", "min_length", "max_length"):
        np.testing.assert_array_equal(getattr(last.mechanism.batch_geometry, field), getattr(hardened.batch_geometry, field))


def test_an_already_parsed_text_still_has_its_numbers_checked():
    # the parsed element skips the parse, not the check of the numbers urdfdom reads
    from xml.etree import ElementTree

    from parastiff.errors import ModelFormatError
    from parastiff.importing import load_mechanism_from_string

    text = render_template(xacro_dir() / "stewart_gough.urdf.xacro", {"limb_types": SPS}).replace(
        '<origin rpy="0 0 0" xyz="0 0 0.43"/>', '<origin rpy="0 0 0" xyz="0 inf 0.43"/>', 1
    )
    assert 'xyz="0 inf 0.43"' in text
    with pytest.raises(ModelFormatError, match="the numbers must be finite"):
        load_mechanism_from_string(text, source="inf.urdf", parsed=ElementTree.fromstring(text))
