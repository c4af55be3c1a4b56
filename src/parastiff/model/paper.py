"""Data of the reference paper (Tables 1-3), in SI units.

The paper: "Elastostatic Stiffness Analysis for the US/UPS Parallel Manipulators".

Table 2's angles alpha, beta, gamma are read as URDF roll, pitch, yaw (the paper
does not state its convention). Table 3 is kept for display beside parastiff's own
values only; see docs/paper-comparison.md for why it is not reproduced.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

TABLE1 = {
    "base_radius": 0.200,  # R [m]
    "platform_radius": 0.150,  # r [m]
    "diameter": 0.060,  # d [m]
    "young": 210e9,  # E [Pa]
    "shear": 80e9,  # G [Pa]
}
"""Table 1: physical and structural parameters of the 6-SPS (converted to SI)."""


@dataclass(frozen=True)
class PaperCase:
    """One column of Table 2: pose [m, rad] (x, y, z, roll, pitch, yaw) and wrench [N, N m]."""

    number: int
    pose: tuple[float, float, float, float, float, float]
    wrench: tuple[float, float, float, float, float, float]


_A = math.pi / 9
TABLE2 = (
    PaperCase(1, (0.0, 0.0, 0.43, 0.0, 0.0, 0.0), (0.0, 0.0, -1.0, 0.0, 0.0, 0.0)),
    PaperCase(2, (0.0, 0.0, 0.43, _A, _A, 0.0), (0.0, 0.0, -1.0, 0.0, 0.0, 0.0)),
    PaperCase(3, (0.0, 0.0, 0.43, 0.0, 0.0, _A), (1.0, 1.0, -1.0, 1.0, 1.0, 1.0)),
    PaperCase(4, (0.0, 0.0, 0.43, _A, _A, 0.0), (1.0, 1.0, -1.0, 1.0, 1.0, 1.0)),
    PaperCase(5, (-0.07, 0.06, 0.43, 0.0, 0.0, 0.0), (1.0, 1.0, -1.0, 1.0, 1.0, 1.0)),
)
"""Table 2: the five poses and loads of the comparison."""

TABLE3_THEORY_MM = {
    # pose: (dx [mm], dy [mm], dz [mm], dthx [rad], dthy [rad], dthz [rad]) as printed
    1: (-1.066e-17 * 1e-4, -3.272e-17 * 1e-4, -0.173e-5, 8.338e-18 * 1e-7, -4.254e-17 * 1e-7, 1.665e-16 * 1e-7),
    2: (-0.0012691e-4, 0.0091930e-4, -0.15982e-5, 0.014668e-7, -0.0014667e-7, -0.048271e-7),
    3: (0.63848e-4, 0.63894e-4, -0.17272e-5, 0.23141e-7, -0.22817e-7, 0.014194e-7),
    4: (0.752e-4, 0.585e-4, -0.239e-5, 0.0732e-7, -0.388e-7, -1.37e-7),
    5: (0.577e-4, 0.730e-4, -0.261e-5, 0.248e-7, -0.249e-7, 0.0431e-7),
}
"""Table 3, "theoretical model" rows, with the column scale factors applied (mm and rad)."""

TABLE3_FEA_MM = {
    1: (-0.199e-7 * 1e-4, 0.345e-7 * 1e-4, -0.175e-5, 0.212e-6 * 1e-7, 0.122e-6 * 1e-7, -0.551e-13 * 1e-7),
    2: (-0.0012843e-4, 0.0093202e-4, -0.16190e-5, 0.014880e-7, -0.0014839e-7, -0.048905e-7),
    3: (0.64688e-4, 0.64735e-4, -0.17499e-5, 0.23445e-7, -0.23117e-7, 0.014386e-7),
    4: (0.762e-4, 0.593e-4, -0.242e-5, 0.0742e-7, -0.393e-7, -1.39e-7),
    5: (0.585e-4, 0.739e-4, -0.264e-5, 0.251e-7, -0.253e-7, 0.0436e-7),
}
"""Table 3, "FEA results" rows (ANSYS), scale factors applied (mm and rad)."""
