"""A URDF without extension elements, completed by a TOML sidecar."""

from __future__ import annotations

import re

import numpy as np
import pytest

import parastiff
from parastiff import load
from parastiff.model.builtin import models_dir


def _sidecar_for(text: str) -> str:
    lines = ["[platform]", 'link = "platform"', "xyz = [0.0, 0.0, 0.0]", ""]
    for m in re.finditer(
        r'<loop_closure name="(\w+)" type="spherical">\s*<link1 link="(\w+)" xyz="([^"]+)"/>\s*<link2 link="(\w+)" xyz="([^"]+)"/>', text
    ):
        name, l1, x1, l2, x2 = m.groups()
        lines += [
            "[[closure]]",
            f'name = "{name}"',
            f'link1 = "{l1}"',
            f"xyz1 = [{', '.join(x1.split())}]",
            f'link2 = "{l2}"',
            f"xyz2 = [{', '.join(x2.split())}]",
            "",
        ]
        limb = name.rsplit("_", 1)[0]
        lines += ["[[limb]]", f'name = "{limb}"', f'closure = "{name}"', "young = 2.1e11", "shear = 8.0e10", "diameter = 0.06", ""]
    return "\n".join(lines)


def test_sidecar_gives_the_same_stiffness(tmp_path, paper_mech):
    text = (models_dir() / "paper_6sps.urdf").read_text()
    plain = re.sub(r"<loop_closure.*?</loop_closure>|<limb .*?</limb>|<platform [^>]*/>", "", text, flags=re.S)
    urdf = tmp_path / "someone_elses.urdf"
    urdf.write_text(plain)
    (tmp_path / "someone_elses.parastiff.toml").write_text(_sidecar_for(text))
    mech = load(urdf)  # the sidecar beside the URDF is found by name
    pose = [0.01, -0.02, 0.44, 0.1, -0.05, 0.2]
    k_sidecar = mech.at(pose).stiffness_matrix
    k_builtin = paper_mech.at(pose).stiffness_matrix
    assert np.linalg.norm(k_sidecar - k_builtin) < 1e-12 * np.linalg.norm(k_builtin)


def test_sidecar_errors_name_the_key(tmp_path):
    text = (models_dir() / "paper_6sps.urdf").read_text()
    plain = re.sub(r"<loop_closure.*?</loop_closure>|<limb .*?</limb>|<platform [^>]*/>", "", text, flags=re.S)
    urdf = tmp_path / "m.urdf"
    urdf.write_text(plain)
    side = tmp_path / "m.toml"
    side.write_text('[platform]\nlink = "platform"\n[[limb]]\nname = "leg1"\nclosure = "c"\nyoung = 2e11\n')
    with pytest.raises(parastiff.ModelFormatError, match=r'\[\[limb\]\] name = "leg1": give exactly one of \'diameter\''):
        load(urdf, sidecar=side)
    side.write_text("[platform\n")
    with pytest.raises(parastiff.ModelFormatError, match="malformed TOML"):
        load(urdf, sidecar=side)


def test_extension_and_sidecar_together_is_an_error(tmp_path):
    side = tmp_path / "x.toml"
    side.write_text('[platform]\nlink = "platform"\n')
    with pytest.raises(parastiff.ModelFormatError, match="use one of them"):
        parastiff.load("paper_6sps", sidecar=side)
