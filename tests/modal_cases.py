"""Mechanisms for the modal tests: a cubic hexapod with a closed form, and massless legs.

The cubic hexapod: its six legs lie on six edges of a cube of side a (the skew hexagon
that avoids two opposite vertices), the cube's diagonal along z, each leg the middle
part of its edge, from alpha a to beta a along it. About the cube centre, with
legs of equal axial stiffness k (derived in tests/test_modes_pose.py):

    K = diag(2k I_3, k a^2 / 2 (I + 1 1^T) in cube axes)
      = diag(2k, 2k, 2k, k a^2 / 2, k a^2 / 2, 2 k a^2) in the frame whose z is the diagonal.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin

import parastiff
from parastiff.model.builtin import xacro_dir

SIDE = 0.4
"""a [m]."""
ALPHA, BETA = 0.15, 0.85
DIAMETER, YOUNG = 0.02, 2.1e11


def cube_rotation() -> np.ndarray:
    """Q with Q (1, 1, 1)/sqrt(3) = e_z: cube axes to model axes."""
    n = np.ones(3) / np.sqrt(3.0)
    x = np.array([1.0, -1.0, 0.0]) / np.sqrt(2.0)
    return np.array([x, np.cross(n, x), n])


def cube_legs() -> tuple[np.ndarray, np.ndarray, float]:
    """Base points A_i, platform points B_i (model axes, cube centre at the origin) [m], and the platform height [m]."""
    h = SIDE / 2.0
    path = [(1, 1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1)]
    q = cube_rotation()
    base, tips = [], []
    for i in range(6):
        v1, v2 = np.array(path[i]) * h, np.array(path[(i + 1) % 6]) * h
        low, high = (v1, v2) if v1.sum() < v2.sum() else (v2, v1)
        base.append(q @ (low + ALPHA * (high - low)))
        tips.append(q @ (low + BETA * (high - low)))
    return np.array(base), np.array(tips), (BETA - ALPHA) * SIDE / np.sqrt(3.0)


def cubic_xacro(folder: Path) -> Path:
    """A xacro file of the cubic hexapod (base plane z = 0, platform frame at the platform joints' plane)."""
    base, tips, height = cube_legs()
    shift = -base[0, 2]
    length = (BETA - ALPHA) * SIDE
    macros = xacro_dir() / "macros"
    limbs = []
    for i in range(6):
        a, b = base[i] + [0, 0, shift], tips[i] + [0, 0, shift - height]
        limbs.append(
            f'<xacro:parastiff_limb name="leg{i + 1}" type="UPS" ax="${{{float(a[0])!r}}}" ay="${{{float(a[1])!r}}}" az="${{{float(a[2])!r}}}" '
            f'bx="${{{float(b[0])!r}}}" by="${{{float(b[1])!r}}}" bz="${{{float(b[2])!r}}}" px="${{0.0}}" py="${{0.0}}" pz="${{{float(height)!r}}}" '
            f'min_length="${{{float(0.7 * length)!r}}}" max_length="${{{float(1.3 * length)!r}}}" diameter="${{{DIAMETER}}}" '
            f'young="${{{YOUNG}}}" shear="${{8e10}}"/>'
        )
    text = (
        '<?xml version="1.0"?>\n<robot name="cubic_hexapod" xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
        f'<xacro:include filename="{macros / "bodies.xacro"}"/>\n<xacro:include filename="{macros / "limb.xacro"}"/>\n'
        f'<xacro:parastiff_base radius="${{0.2}}"/>\n<xacro:parastiff_platform radius="${{0.15}}" height="${{{float(height)!r}}}" layout="floating"/>\n'
        + "\n".join(limbs)
        + "\n</robot>\n"
    )
    path = folder / "cubic_hexapod.urdf.xacro"
    path.write_text(text)
    return path


def cube_centre_in_platform() -> np.ndarray:
    """The cube centre in the platform frame at home [m]."""
    base, _, height = cube_legs()
    return np.array([0.0, 0.0, -base[0, 2] - height])


def leg_stiffness() -> float:
    """k = E A / L of every leg [N/m]."""
    return YOUNG * np.pi * DIAMETER**2 / 4.0 / ((BETA - ALPHA) * SIDE)


def weightless(mech: parastiff.Mechanism, keep_platform: bool = False) -> parastiff.Mechanism:
    """``mech`` with every body's inertia taken away (the platform's kept when asked)."""
    platform_joint = mech.model.frames[mech.platform_frame_id].parentJoint
    for joint in range(1, mech.model.njoints):
        if not (keep_platform and joint == platform_joint):
            mech.model.inertias[joint] = pin.Inertia.Zero()
    return mech
