"""Pinocchio's frame placements checked by an independent URDF library (yourdfpy)."""

from __future__ import annotations

import numpy as np
import pytest

from parastiff.model.builtin import models_dir

from .cases import POSES
from .conftest import require_module


@pytest.mark.parametrize("name", ["paper_6sps", "hexapod_6ups_hanging", "spherical_3ups_3us"])
def test_yourdfpy_agrees_with_pinocchio_at_a_closed_configuration(all_mechs, name):
    yourdfpy = require_module("yourdfpy", "pip install parastiff[urdf]")
    mech = all_mechs[name]
    cfg = mech.at(POSES[name][0])
    urdf = yourdfpy.URDF.load(str(models_dir() / f"{name}.urdf"), load_meshes=False, build_scene_graph=True)
    model = mech.model
    joint_values = {}
    for j in range(1, model.njoints):
        if model.joints[j].nq == 1:
            joint_values[model.names[j]] = float(cfg.q[model.joints[j].idx_q])
    urdf.update_cfg({k: v for k, v in joint_values.items() if k in urdf.actuated_joint_names})
    # Both evaluate the same chain of transforms in
    # double precision, so 1e-12 m on every limb's rod origin.
    for limb in mech.limbs:
        for link in (f"{limb.name}_rod", f"{limb.name}_tube"):
            t_urdf = urdf.get_transform(link, "base")
            t_pin = cfg.frame_placement(link)
            assert np.abs(t_urdf[:3, 3] - t_pin.translation).max() < 1e-12, link
            assert np.abs(t_urdf[:3, :3] - t_pin.rotation).max() < 1e-12, link
