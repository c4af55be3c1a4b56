"""Foreign descriptions, made from the built-in models the way real files differ from parastiff's own.

Each test changes a built-in URDF the way a CAD export, a ROS package or a script
would (legs only, axes to CAD rounding, continuous joints, tags urdfdom or
parastiff do not read, loops open at q = 0, a design singular everywhere) and
checks that it loads with at most a sidecar and gives the stiffness of the
original, or is refused with a message that says why. The real public files are
in tests/test_foreign_descriptions.py.
"""

from __future__ import annotations

import contextlib
import json
import math
import re
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
import pytest

import parastiff
from parastiff.cli.main import main

# K of the same geometry loaded two ways: the same numbers through different
# Pinocchio trees and closures, rounding only (cond(K) ~ 1e2): 1e-9 relative.
SAME_K = 1e-9
POSE = [0.01, -0.02, 0.44, 0.05, -0.04, 0.1]


def relative(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.linalg.norm(a - b) / np.linalg.norm(b))


@pytest.fixture(scope="module")
def ups_k() -> np.ndarray:
    return parastiff.load("hexapod_6ups").at(POSE).stiffness_matrix


def extension_free(text: str) -> str:
    """The URDF tree alone: every parastiff element removed."""
    return re.sub(r"<loop_closure.*?</loop_closure>|<limb .*?</limb>|<platform [^>]*/>", "", text, flags=re.S)


def legs_only(text: str) -> str:
    """The URDF tree without the extension, the platform link and its floating joint: six legs on the base."""
    tree = extension_free(text)
    tree = re.sub(r'\s*<link name="platform">.*?</link>', "", tree, flags=re.S)
    return re.sub(r'\s*<joint name="platform_free" type="floating">.*?</joint>', "", tree, flags=re.S)


def sidecar_from(text: str, platform: str = 'link = "platform"', keep_xyz2: bool = True) -> str:
    """A sidecar with the closures and limbs of a built-in URDF's extension."""
    lines = ["[platform]", platform, ""]
    for name, link1, xyz1, link2, xyz2 in re.findall(
        r'<loop_closure name="([^"]+)" type="spherical">\s*<link1 link="([^"]+)" xyz="([^"]+)"/>\s*<link2 link="([^"]+)" xyz="([^"]+)"/>',
        text,
    ):
        lines += ["[[closure]]", f'name = "{name}"', f'link1 = "{link1}"', f"xyz1 = [{xyz1.replace(' ', ', ')}]", f'link2 = "{link2}"']
        if keep_xyz2:
            lines.append(f"xyz2 = [{xyz2.replace(' ', ', ')}]")
        lines.append("")
    for attributes in re.findall(r"<limb ([^>]*)>", text):
        fields = dict(re.findall(r'(\w+)="([^"]*)"', attributes))
        lines += ["[[limb]]", f'name = "{fields["name"]}"', f'closure = "{fields["closure"]}"', "young = 2.1e11", "shear = 8.0e10"]
        lines += ["diameter = 0.06", *(f'{key} = "{fields[key]}"' for key in ("base_cone", "platform_cone") if key in fields), ""]
    return "\n".join(lines)


def test_sidecar_helper_reads_six_closures_and_limbs(ups_text):
    sidecar = sidecar_from(ups_text)
    assert sidecar.count("[[closure]]") == 6 and sidecar.count("[[limb]]") == 6


# 3. Legs only: the platform link is created by the sidecar, the closure points on it are where the leg tips are.
def test_legs_only_with_a_created_platform_gives_the_original_stiffness(tmp_path, ups_text, ups_k):
    tree = legs_only(ups_text)
    urdf = tmp_path / "legs.urdf"
    urdf.write_text(tree)
    sidecar = sidecar_from(ups_text, platform='link = "top"\ncreate = true\nhome_xyz = [0.0, 0.0, 0.43]', keep_xyz2=False).replace(
        'link2 = "platform"', 'link2 = "top"'
    )
    (tmp_path / "legs.parastiff.toml").write_text(sidecar)
    with pytest.warns(parastiff.ModelRepairWarning, match="created the platform link 'top'"):
        mech = parastiff.load(urdf)
    assert mech.mobility == 6 and mech.layout == "floating"
    assert relative(mech.at(POSE).stiffness_matrix, ups_k) < SAME_K


# 2. Joint axes that meet only to CAD rounding.
def test_axes_that_miss_by_cad_rounding_meet_and_a_larger_miss_is_a_general_leg(ups_text, ups_k):
    # leg1's second U axis moved 2e-6 m off the first: within 1e-5 x the largest joint-origin
    # distance (~0.5 m), so still a U joint; the geometry moves by 2e-6 m, K by ~1e-5 relative.
    def shifted(offset: float) -> str:
        return ups_text.replace(
            '<child link="leg1_tube"/>\n    <origin rpy="0 0 0" xyz="0 0 0"/>',
            f'<child link="leg1_tube"/>\n    <origin rpy="0 0 0" xyz="0 0 {offset}"/>',
            1,
        )

    assert shifted(1.0) != ups_text  # the joint is where the test expects it
    near = parastiff.load_mechanism_from_string(shifted(2e-6))
    assert [limb.type for limb in near.limbs] == ["UPS"] * 6
    assert relative(near.at(POSE).stiffness_matrix, ups_k) < 1e-4
    with pytest.raises(
        parastiff.LimbTypeError, match=r"limb leg1: its joints form 2R-P-S, a general leg: its platform_cone is not checked"
    ):
        parastiff.load_mechanism_from_string(shifted(5e-5))
    uncone = shifted(5e-5).replace('platform_cone="75 deg"', 'platform_cone="180 deg"', 1)
    offset = parastiff.load_mechanism_from_string(uncone)  # beyond it: the exact path, no setting needed
    assert [limb.type for limb in offset.limbs] == ["2R-P-S"] + ["UPS"] * 5
    assert math.isclose(offset.info()["limbs"][0]["axis_miss"], 5e-5, rel_tol=1e-6)
    tolerant = shifted(5e-5).replace("</robot>", '<joint_axes tolerance="1e-4"/></robot>')
    assert [limb.type for limb in parastiff.load_mechanism_from_string(tolerant).limbs] == ["UPS"] * 6


# 5. continuous joints, and tags that play no part in stiffness.
def test_continuous_joints_and_foreign_tags_change_nothing(ups_text, ups_k):
    text = ups_text.replace('<joint name="leg2_u1" type="revolute">', '<joint name="leg2_u1" type="continuous">', 1)
    text = text.replace(
        "</robot>",
        '<transmission name="t"><type>SimpleTransmission</type></transmission><gazebo reference="base"><material>x</material></gazebo>'
        "<sensor_thing/></robot>",
    )
    text = text.replace('<joint name="leg3_u2" type="revolute">', '<joint name="leg3_u2" type="revolute">\n    <mimic joint="leg3_u1"/>', 1)
    with pytest.warns(parastiff.ModelRepairWarning) as record:
        mech = parastiff.load_mechanism_from_string(text)
    message = str(record[0].message)
    assert "continuous joints read as revolute: leg2_u1" in message
    assert "1 <gazebo>" in message and "1 <mimic>" in message and "1 <sensor_thing>" in message and "1 <transmission>" in message
    assert np.array_equal(mech.at(POSE).stiffness_matrix, parastiff.load_mechanism_from_string(ups_text).at(POSE).stiffness_matrix)


# 6. urdfdom's strictness: repaired with one warning, or one error that names the element; no C++ output.
def test_what_urdfdom_refuses_and_stiffness_does_not_use_is_filled_in(ups_text):
    text, dropped = re.subn(r'<limit effort="1e5" (lower="[^"]+" upper="[^"]+") velocity="10"/>', r"<limit \1/>", ups_text, count=1)
    assert dropped == 1
    text = text.replace(
        '<link name="leg1_rod">', '<link name="leg1_rod"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1"/></inertial>', 1
    )
    with pytest.warns(
        parastiff.ModelRepairWarning,
        match=r"filled in for Pinocchio's URDF reader .*link leg1_rod: inertia ixy, ixz, iyz = 0.*limit effort missing",
    ):
        mech = parastiff.load_mechanism_from_string(text)
    assert [limb.type for limb in mech.limbs] == ["UPS"] * 6


def test_cli_prints_one_warning_line_and_no_cpp_output(tmp_path, ups_text):
    urdf = tmp_path / "strict.urdf"
    urdf.write_text(
        ups_text.replace('<link name="leg1_rod">', '<link name="leg1_rod"><inertial><mass value="1"/><inertia ixx="1"/></inertial>', 1)
    )
    done = subprocess.run([sys.executable, "-m", "parastiff", "analyze", str(urdf), "--json"], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("parastiff: warning:") and "inertia ixy" in lines[0]


def test_a_urdf_pinocchio_cannot_read_is_one_error_naming_the_cause(tmp_path, ups_text):
    urdf = tmp_path / "broken.urdf"
    urdf.write_text(ups_text.replace('<joint name="leg2_u1" type="revolute">', '<joint name="leg2_u1" type="screw">', 1))
    done = subprocess.run([sys.executable, "-m", "parastiff", "info", str(urdf)], capture_output=True, text=True, timeout=120)
    assert done.returncode == 2
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("parastiff: error:") and "Pinocchio cannot read the URDF" in lines[0], done.stderr


# 4. Not assembled at q = 0: the loops are closed from the joint values the sidecar gives.
def test_assembly_from_the_sidecars_joint_values(tmp_path, ups_text, ups_k):
    urdf = tmp_path / "tree.urdf"
    urdf.write_text(extension_free(ups_text))
    sidecar = "[assembly]\nleg1_p = 0.02\nleg2_p = 0.02\n\n" + sidecar_from(ups_text, keep_xyz2=True)
    (tmp_path / "tree.parastiff.toml").write_text(sidecar)
    with pytest.warns(parastiff.ModelRepairWarning, match="assembled the loops"):
        mech = parastiff.load(urdf)
    assert mech.home().closure_residual() < 1e-10
    assert relative(mech.at(POSE).stiffness_matrix, ups_k) < SAME_K  # same geometry, another home


# 8. Millimetres: a limb longer than 20 m is refused with the hint.
def test_a_model_in_millimetres_is_refused_with_the_hint(ups_text):
    text = re.sub(r'xyz="([^"]+)"', lambda m: 'xyz="' + " ".join(f"{1000 * float(v):.12g}" for v in m.group(1).split()) + '"', ups_text)
    with pytest.raises(parastiff.ModelTopologyError, match=r'is the model written in millimetres\? then add unit = "mm"'):
        parastiff.load_mechanism_from_string(text)


def test_millimetres_with_unit_mm_give_the_same_stiffness(tmp_path, ups_text, ups_k):
    tree = extension_free(ups_text)
    tree = re.sub(r'xyz="([^"]+)"', lambda m: 'xyz="' + " ".join(f"{1000 * float(v):.17g}" for v in m.group(1).split()) + '"', tree)
    tree = re.sub(
        r'(<joint name="leg\d_p" type="prismatic">.*?<limit [^>]*?)lower="([^"]+)" upper="([^"]+)"',
        lambda m: f'{m.group(1)}lower="{1000 * float(m.group(2)):.17g}" upper="{1000 * float(m.group(3)):.17g}"',
        tree,
        flags=re.S,
    )
    urdf = tmp_path / "mm.urdf"
    urdf.write_text(tree)
    sidecar = sidecar_from(ups_text)
    sidecar = re.sub(
        r"(xyz[12] = )\[([^\]]+)\]",
        lambda m: m.group(1) + "[" + ", ".join(f"{1000 * float(v):.17g}" for v in m.group(2).split(",")) + "]",
        sidecar,
    )
    (tmp_path / "mm.parastiff.toml").write_text('unit = "mm"\n' + sidecar)
    with pytest.warns(parastiff.ModelRepairWarning, match="lengths read in mm"):
        mech = parastiff.load(urdf)
    assert relative(mech.at(POSE).stiffness_matrix, ups_k) < SAME_K
    assert mech.stroke("leg1") == pytest.approx(parastiff.load("hexapod_6ups").stroke("leg1"), rel=1e-12)


# 10. A design singular everywhere is reported as such, with its rank.
def test_a_design_singular_everywhere_is_reported_with_its_rank(tmp_path):
    from parastiff.model.build import render_template
    from parastiff.model.builtin import xacro_dir

    text = render_template(xacro_dir() / "stewart_gough.urdf.xacro", {"platform_radius": "0.0"})  # every leg through the centre
    mech = parastiff.load_mechanism_from_string(text, name="concurrent")
    assert mech.design_rank == 3 and mech.design_ranks == (3, 3)
    info = mech.info()
    assert info["singular_design"] is True and info["design_rank_home"] == 3
    message = "the limbs' wrench systems together have rank 3 at home and at most rank 3 < 6 over home and 20 random poses"
    assert info["singular_design_message"].startswith(message)
    with pytest.raises(parastiff.SingularConfigurationError, match=rf"the design is singular everywhere: {re.escape(message)}"):
        mech.home().analyze([0, 0, -1, 0, 0, 0])
    urdf = tmp_path / "concurrent.urdf"
    urdf.write_text(text)
    assert main(["info", str(urdf)]) == 0


# The tools: check and import.
def test_check_reports_a_legs_only_file_and_prints_a_sidecar_that_loads(tmp_path, capsys, ups_text):
    tree = legs_only(ups_text)
    urdf = tmp_path / "bare.urdf"
    urdf.write_text(tree)
    assert main(["check", str(urdf)]) == 1
    out = capsys.readouterr().out
    assert f"no sidecar (looked for {tmp_path / 'bare.parastiff.toml'})" in out
    skeleton = out.split("beside the file):\n\n", 1)[1].rsplit("\ndoes not load", 1)[0]
    assert skeleton.count("[[closure]]") == 6 and "create = true" in skeleton
    # The skeleton's closures sit at the leg ends' link origins; the real S centre is 0.4488 m up the rod.
    skeleton = skeleton.replace("xyz1 = [0.0, 0.0, 0.0]", "xyz1 = [0.0, 0.0, 0.44881770621585476]")
    (tmp_path / "bare.parastiff.toml").write_text(skeleton)
    assert main(["check", str(urdf)]) == 0
    assert "loads" in capsys.readouterr().out


def test_check_exit_status_2_when_the_file_cannot_be_read(tmp_path, capsys):
    missing = tmp_path / "none.urdf"
    assert main(["check", str(missing)]) == 2
    assert "cannot read model file" in capsys.readouterr().err


def test_import_writes_a_normalised_urdf_that_loads_to_the_same_stiffness(tmp_path, ups_text, ups_k):
    urdf = tmp_path / "tree.urdf"
    urdf.write_text(extension_free(ups_text).replace('type="revolute"', 'type="continuous"', 2))
    (tmp_path / "tree.parastiff.toml").write_text(sidecar_from(ups_text, keep_xyz2=False))
    out = tmp_path / "normalised.urdf"
    assert main(["import", str(urdf), "-o", str(out)]) == 0
    text = out.read_text()
    assert 'type="continuous"' not in text and "<loop_closure" in text and "xyz=" in text
    mech = parastiff.load(out)  # loads as it is: no sidecar, no warning
    assert relative(mech.at(POSE).stiffness_matrix, ups_k) < 1e-12


# Error messages speak the language of the file the user wrote.
def test_a_sidecar_mistake_is_quoted_as_toml(tmp_path, ups_text):
    urdf = tmp_path / "tree.urdf"
    urdf.write_text(extension_free(ups_text))
    (tmp_path / "tree.parastiff.toml").write_text(sidecar_from(ups_text).replace('closure = "leg6_s"', 'closure = "leg6_x"'))
    with pytest.raises(parastiff.ModelTopologyError, match=r'\[\[limb\]\] name = "leg6": closure = \'leg6_x\' is not a \[\[closure\]\]'):
        parastiff.load(urdf)


def test_no_extension_and_no_sidecar_names_the_sidecar_looked_for(tmp_path, ups_text):
    urdf = tmp_path / "robot.urdf"
    urdf.write_text(extension_free(ups_text))
    with pytest.raises(parastiff.ModelFormatError, match=re.escape(f"no sidecar (looked for {Path(tmp_path) / 'robot.parastiff.toml'})")):
        parastiff.load(urdf)


def test_unknown_sidecar_keys_are_refused_with_the_keys_read(tmp_path, ups_text):
    urdf = tmp_path / "tree.urdf"
    urdf.write_text(extension_free(ups_text))
    (tmp_path / "tree.parastiff.toml").write_text(sidecar_from(ups_text).replace('link = "platform"', 'link = "platform"\nlnk = "x"', 1))
    with pytest.raises(parastiff.ModelFormatError, match=r"\[platform\]: unknown key 'lnk'; keys read there: link, xyz, create"):
        parastiff.load(urdf)


# A mistake in a sidecar is reported against the sidecar: its table, its key, the nearest valid names.
def sidecar_with(tmp_path, old: str, new: str):
    folder = tmp_path / "mlayek21"
    source = Path(__file__).parent / "data" / "third_party" / "mlayek21_stewart"
    folder.mkdir()
    for name in ("Stewart.urdf", "Stewart.parastiff.toml"):
        (folder / name).write_text((source / name).read_text())
    sidecar = folder / "Stewart.parastiff.toml"
    text = sidecar.read_text()
    assert old in text
    sidecar.write_text(text.replace(old, new, 1))
    return folder / "Stewart.urdf", sidecar


@pytest.mark.parametrize(
    ("old", "new", "expected"),
    [
        (
            'link1 = "J1B_1"',
            'link1 = "J1B_1x"',
            "[[closure]] name = \"leg1_weld\": link1 = 'J1B_1x' is not a link of {urdf}; nearest: J1B_1, ",
        ),
        (
            'closure = "leg2_weld"',
            'closure = "leg2_wled"',
            "[[limb]] name = \"leg2\": closure = 'leg2_wled' is not a [[closure]] (nearest: leg2_weld, ",
        ),
    ],
)
def test_a_sidecar_mistake_names_the_sidecar_its_table_key_and_the_nearest_names(tmp_path, capsys, old, new, expected):
    from parastiff.cli import main

    urdf, sidecar = sidecar_with(tmp_path, old, new)
    line = f"{sidecar}: " + expected.format(urdf=urdf)
    with pytest.raises(parastiff.ModelTopologyError) as error:
        parastiff.load(urdf)
    assert str(error.value).startswith(line)
    assert main(["analyze", str(urdf)]) == 2
    err = [row for row in capsys.readouterr().err.strip().splitlines() if not row.startswith("parastiff: warning: ")]  # repair notes
    assert len(err) == 1 and err[0].startswith("parastiff: error: " + line)
    assert main(["check", str(urdf)]) == 1
    assert f"  problem: {line}" in capsys.readouterr().out


def test_the_base_is_never_guessed_as_the_platform(tmp_path, capsys):
    """Legs only (no platform link) on a base with mounts bolted to it: the guess is none, and the skeleton creates one."""
    from parastiff.cli import main

    source = Path(__file__).parent / "data" / "third_party" / "generated_legs_only" / "loop_hexapod.urdf"
    text = source.read_text()
    mounts = "".join(
        f'<link name="mount{i}"/><joint name="mount{i}_fixed" type="fixed"><parent link="base"/><child link="mount{i}"/>'
        f'<origin xyz="{0.1 * i} 0 0"/></joint>'
        for i in range(1, 7)
    )
    path = tmp_path / "mounted.urdf"
    path.write_text(text.replace("</robot>", mounts + "</robot>"))
    assert main(["check", str(path), "--json"]) == 1
    report = json.loads(capsys.readouterr().out)
    assert report["platform_candidate"] is None
    assert "create = true" in report["sidecar_skeleton"] and 'link2 = "base"' not in report["sidecar_skeleton"]


def test_check_reports_the_platform_the_sidecar_names(tmp_path, capsys):
    from parastiff.cli import main

    folder = Path(__file__).parent / "data" / "third_party" / "generated_legs_only"
    for name in ("loop_hexapod.urdf", "loop_hexapod.parastiff.toml"):
        (tmp_path / name).write_text((folder / name).read_text())
    main(["check", str(tmp_path / "loop_hexapod.urdf")])
    named = tomllib.loads((folder / "loop_hexapod.parastiff.toml").read_text())["platform"]["link"]
    assert capsys.readouterr().out.splitlines()[0].endswith(f"platform link: {named}")


def test_a_sidecar_in_millimetres_is_refused_naming_the_sidecar(tmp_path):
    urdf, sidecar = sidecar_with(tmp_path, 'link2 = "J1T1"\n', 'link2 = "J1T1"\nxyz1 = [0.0, 0.0, 300.0]\n')  # 0.3 m written in millimetres
    with pytest.raises(parastiff.ModelTopologyError) as error:
        parastiff.load(urdf)
    message = str(error.value)
    assert message.startswith(
        f'{sidecar}: [[closure]] name = "leg1_weld": xyz1 is 300 m from its link\'s origin, while the joints of {urdf}'
    )
    assert "is the sidecar written in millimetres?" in message


def test_unit_mm_on_a_model_in_metres_warns_that_it_scales_the_urdf_too(tmp_path):
    urdf, sidecar = sidecar_with(tmp_path, "axis_tolerance = 2e-6\n", 'unit = "mm"\naxis_tolerance = 2e-3\n')
    with pytest.warns(parastiff.ModelRepairWarning, match=r'unit = "mm" in .* scales the URDF too: its joints now lie within 0.000\d+ m'):
        with contextlib.suppress(parastiff.ParastiffError):  # the robot it describes is a thousand times too small
            parastiff.load(urdf)


def test_a_section_in_millimetres_is_refused_naming_the_sidecar_and_the_limb(tmp_path, capsys):
    from parastiff.cli import main

    urdf, sidecar = sidecar_with(tmp_path, "diameter = 0.01\n", "diameter = 10\n")  # 10 mm written as 10
    line = f'{sidecar}: [[limb]] name = "leg1": its section of 78.54 m^2 (a rod 10 m across) is larger than its leg, 0.2806 m long'
    with pytest.raises(parastiff.ModelTopologyError, match=re.escape(line)):
        parastiff.load(urdf)
    assert main(["check", str(urdf)]) == 1
    assert line in capsys.readouterr().out


FOREIGN = [
    "menagerie_stewart_platform/stewart_platform.xml",
    "rotary_drone_sdf/models/rotary_stewart/model.sdf",
    "mjcf_hanging_welds/hexapod_hanging_welds.xml",
    "hadiyd_stewart_sdf/stewart_sdf.sdf",
    "ingram_style_sdf/six_ram_stand.sdf",
    "mjcf_6ups_connect/hexapod_6ups_connect.xml",
    "mjcf_sps_unassembled/stewart_sps_unassembled.xml",
]


@pytest.mark.parametrize("name", FOREIGN)
def test_check_gives_sdf_and_mjcf_files_a_report_and_a_skeleton_that_loads(tmp_path, capsys, name):
    """Without a sidecar: the reader's notes, the loops it read, the leg chains, the platform, and a skeleton that loads as printed."""
    from parastiff.cli import main

    source = Path(__file__).parent / "data" / "third_party" / name
    folder = tmp_path / "model"
    shutil.copytree(source.parent, folder)
    for sidecar in folder.glob("*.parastiff.toml"):
        sidecar.unlink()
    path = folder / source.name
    assert main(["check", str(path), "--json"]) == 1
    report = json.loads(capsys.readouterr().out)
    assert report["platform_candidate"] and len(report["legs"]) == 6
    assert any(f["where"] == "loops" and f["message"].startswith("read as closures: ") for f in report["findings"])
    assert report["sidecar_skeleton"].count("[[limb]]") == 6
    path.with_name(path.name.rsplit(".", 1)[0] + ".parastiff.toml").write_text(report["sidecar_skeleton"])
    assert main(["check", str(path)]) == 0, capsys.readouterr().out
    assert capsys.readouterr().out.rstrip().endswith("loads")


def delta_urdf() -> str:
    """A delta (ours) as simulation models carry it: three planar arms of parallel hinges, the platform on an x-y-z stage."""
    links = ['<link name="world"/>', '<link name="base"/>', '<link name="px"/>', '<link name="py"/>', '<link name="platform"/>']
    slide = '<joint name="{0}" type="prismatic"><parent link="{1}"/><child link="{2}"/><axis xyz="{3}"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>'
    joints = [
        '<joint name="fix" type="fixed"><parent link="world"/><child link="base"/></joint>',
        slide.format("x", "base", "px", "1 0 0"),
        slide.format("y", "px", "py", "0 1 0"),
        slide.format("z", "py", "platform", "0 0 1"),
    ]
    hinge = '<joint name="{0}" type="revolute"><parent link="{1}"/><child link="{2}"/><origin xyz="{3}" rpy="0 0 {4}"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>'
    for i in range(1, 4):
        angle = 2 * math.pi * (i - 1) / 3
        links += [f'<link name="upper_{i}"/>', f'<link name="fore_{i}"/>', f'<link name="tip_{i}"/>']
        joints += [
            hinge.format(f"theta_{i}", "base", f"upper_{i}", f"{0.2 * math.cos(angle)} {0.2 * math.sin(angle)} 0", angle),
            hinge.format(f"beta_{i}", f"upper_{i}", f"fore_{i}", "0.2 0 0", 0),
            hinge.format(f"gamma_{i}", f"fore_{i}", f"tip_{i}", "0 0 0", 0),
        ]
    return '<?xml version="1.0"?>\n<robot name="delta">\n' + "\n".join(links + joints) + "\n</robot>\n"


def test_a_delta_is_refused_for_what_it_is_in_one_line(tmp_path, capsys):
    from parastiff.cli import main

    path = tmp_path / "delta.urdf"
    path.write_text(delta_urdf())
    assert main(["check", str(path), "--json"]) == 1  # a problem of the mechanism: read, not unreadable
    report = json.loads(capsys.readouterr().out)
    problems = [f for f in report["findings"] if f["severity"] == "problem"]
    assert [f["where"] for f in problems] == ["mechanism"] and report["sidecar_skeleton"] is None
    message = problems[0]["message"]
    assert message.startswith("not a US/UPS mechanism: the chain x, y, z has 3 prismatic joints in series (a Cartesian stage, not a leg), ")
    assert "the chains theta_1, beta_1, gamma_1 and 2 more have parallel revolute axes (planar arms: no U or S joint)" in message


def test_a_fusion_export_rounded_to_six_decimals_needs_no_axis_tolerance(tmp_path):
    """mlayek21's Fusion 360 export: axes 9.6e-7 m apart on a 0.39 m robot, within the default 1e-5 of its size."""
    urdf, _ = sidecar_with(tmp_path, "axis_tolerance = 2e-6\n", "")
    default = parastiff.load(urdf)
    stated = parastiff.load(Path(__file__).parent / "data" / "third_party" / "mlayek21_stewart" / "Stewart.urdf")
    assert [limb.type for limb in default.limbs] == [limb.type for limb in stated.limbs] and not any(limb.general for limb in default.limbs)
    assert max(limb["axis_miss"] for limb in default.info()["limbs"]) == pytest.approx(9.64e-7, rel=1e-2)
    assert np.array_equal(default.home().stiffness_matrix, stated.home().stiffness_matrix)  # the same joints, the same numbers
