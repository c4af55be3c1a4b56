"""Rotation matrices of N poses and the rates of their roll-pitch-yaw angles (plain numpy).

Orientation is URDF roll-pitch-yaw, R = Rz(yaw) Ry(pitch) Rx(roll) [rad].
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]


def rpy_matrices(rpy: Array) -> Array:
    """R = Rz(yaw) Ry(pitch) Rx(roll) for N x 3 angles [rad]; returns N x 3 x 3."""
    cr, sr = np.cos(rpy[:, 0]), np.sin(rpy[:, 0])
    cp, sp = np.cos(rpy[:, 1]), np.sin(rpy[:, 1])
    cy, sy = np.cos(rpy[:, 2]), np.sin(rpy[:, 2])
    r = np.empty((rpy.shape[0], 3, 3))
    r[:, 0, 0] = cy * cp
    r[:, 0, 1] = cy * sp * sr - sy * cr
    r[:, 0, 2] = cy * sp * cr + sy * sr
    r[:, 1, 0] = sy * cp
    r[:, 1, 1] = sy * sp * sr + cy * cr
    r[:, 1, 2] = sy * sp * cr - cy * sr
    r[:, 2, 0] = -sp
    r[:, 2, 1] = cp * sr
    r[:, 2, 2] = cp * cr
    return r


def rpy_rate_matrices(rpy: Array) -> Array:
    """E with omega = E d(roll, pitch, yaw)/dt (base-frame axes): N x 3 x 3.

    Columns: Rz(yaw) Ry(pitch) e_x, Rz(yaw) e_y, e_z.
    """
    cp, sp = np.cos(rpy[:, 1]), np.sin(rpy[:, 1])
    cy, sy = np.cos(rpy[:, 2]), np.sin(rpy[:, 2])
    e = np.zeros((rpy.shape[0], 3, 3))
    e[:, 0, 0], e[:, 1, 0], e[:, 2, 0] = cy * cp, sy * cp, -sp
    e[:, 0, 1], e[:, 1, 1] = -sy, cy
    e[:, 2, 2] = 1.0
    return e
