"""An independent, straight implementation of the paper's eqs. (2)-(17) for the 6-SPS.

It builds the attachment points from the semi-regular hexagon formula (Table 1,
beta0 = 100 deg for base and platform, as xacro/models.toml chooses) without any
of parastiff's code, so the tests compare two implementations that share nothing
but the geometry's definition.
"""

from __future__ import annotations

import math

import numpy as np

R_BASE = 0.200  # m (Table 1)
R_PLATFORM = 0.150  # m (Table 1)
BETA0_DEG = 100.0  # deg, parastiff's choice (the paper gives none)
DIAMETER = 0.060  # m (Table 1)
YOUNG = 210e9  # Pa (Table 1)
AREA = math.pi * DIAMETER**2 / 4


def base_points() -> np.ndarray:
    """A_1..A_6 in the base frame [m]; long sides A1A2, A3A4, A5A6."""
    out = []
    for i in range(6):
        angle = 120.0 * (i // 2) + (-0.5 if i % 2 == 0 else 0.5) * BETA0_DEG
        out.append([R_BASE * math.cos(math.radians(angle)), R_BASE * math.sin(math.radians(angle)), 0.0])
    return np.array(out)


def platform_points_local() -> np.ndarray:
    """B_1..B_6 in the platform frame [m]; long sides B2B3, B4B5, B6B1."""
    out = []
    for i in range(6):
        angle = -60.0 + 120.0 * ((i + 1) // 2) + (0.5 if i % 2 == 0 else -0.5) * BETA0_DEG
        out.append([R_PLATFORM * math.cos(math.radians(angle)), R_PLATFORM * math.sin(math.radians(angle)), 0.0])
    return np.array(out)


def rotation(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """Rz(yaw) Ry(pitch) Rx(roll)."""
    cx, sx, cy, sy, cz, sz = math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch), math.cos(yaw), math.sin(yaw)
    rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    return rz @ ry @ rx


def analyse(pose, wrench) -> dict[str, np.ndarray | float]:
    """Eqs. (2)-(17) at ``pose`` = (x, y, z, roll, pitch, yaw) under ``wrench``."""
    p = np.array(pose[:3], dtype=float)
    rot = rotation(*pose[3:])
    a = base_points()
    b = platform_points_local() @ rot.T  # b_i = P -> B_i in base axes
    legs = p + b - a
    lengths = np.linalg.norm(legs, axis=1)
    s = legs / lengths[:, None]
    screws = np.hstack([s, np.cross(b, s)])  # $_i = (s_i; b_i x s_i)
    k_limb = YOUNG * AREA / lengths  # K_i = C_i^-1 = E A / L_i  (eqs. 5, 6)
    k = (screws.T * k_limb) @ screws  # eq. (11)
    w = np.array(wrench, dtype=float)
    d = np.linalg.solve(k, w)  # eq. (12)
    f = k_limb * (screws @ d)  # eq. (13)
    energy = f**2 * lengths / (2 * YOUNG * AREA)  # eq. (2)
    return {
        "K": k,
        "D": d,
        "forces": f,
        "energy": energy,
        "lengths": lengths,
        "vwi": 1.0 / float(w @ d),  # eq. (17)
        "screws": screws,
        "A": a,
        "B": p + b,
    }
