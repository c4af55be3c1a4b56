"""Numba kernel of the joint-range check (:mod:`parastiff.batch.joint_ranges`): the poses whose joints leave their ranges.

Sub-blocks of ``SUB`` poses held struct-of-arrays, with the pose loading of
:mod:`.primitives` (the R of every pose), then per leg a branch-free loop over the poses:
u = p + R b - A, L = |u|; the base cone holds
when u.d0 >= cos(cone) L, the platform cone when u.(R d0') >= cos(cone') L; the base joint's
angles t2 = asin(s u.a1 / L) and t1 = atan2(-s u.a2, s u.e) lie in their limits (all within
(-pi/2, pi/2)) when sin(low2) L <= s u.a1 <= sin(high2) L, s u.e > 0 and tan(low1) s u.e <=
-s u.a2 <= tan(high1) s u.e. No transcendental function per leg, one sqrt.
"""

from __future__ import annotations

import numba
import numpy as np

from ..joint_ranges import (
    J_A1X,
    J_A2X,
    J_AX,
    J_BX,
    J_COS_BASE,
    J_COS_PLATFORM,
    J_D0X,
    J_DPX,
    J_EX,
    J_SIN_HIGH2,
    J_SIN_LOW2,
    J_TAN_HIGH1,
    J_TAN_LOW1,
)
from .primitives import BLOCK, FAST_MATH, N_SEG, SUB, U_, lever_arm, load_poses
from .status import UNREACHABLE


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH)
def _add_leg(s, c, angles):
    """Leg ``c`` (a row of the table) for every pose of the sub-block: 1 into the outside counter where a joint leaves its range."""
    bx, by, bz, ax, ay, az = c[J_BX], c[J_BX + 1], c[J_BX + 2], c[J_AX], c[J_AX + 1], c[J_AX + 2]
    d0x, d0y, d0z, cos_base = c[J_D0X], c[J_D0X + 1], c[J_D0X + 2], c[J_COS_BASE]
    dpx, dpy, dpz, cos_platform = c[J_DPX], c[J_DPX + 1], c[J_DPX + 2], c[J_COS_PLATFORM]
    e = (c[J_EX], c[J_EX + 1], c[J_EX + 2])
    sign = 1.0 if e[0] * d0x + e[1] * d0y + e[2] * d0z >= 0.0 else -1.0
    a1 = (sign * c[J_A1X], sign * c[J_A1X + 1], sign * c[J_A1X + 2])  # s a1: s u.a1 = L sin t2
    a2 = (-sign * c[J_A2X], -sign * c[J_A2X + 1], -sign * c[J_A2X + 2])  # -s a2: tan t1 = -s u.a2 / u.e
    ee = (sign * e[0], sign * e[1], sign * e[2])  # e itself
    tan_low, tan_high, sin_low, sin_high = c[J_TAN_LOW1], c[J_TAN_HIGH1], c[J_SIN_LOW2], c[J_SIN_HIGH2]
    for p in range(SUB):
        rbx, rby, rbz, ux, uy, uz = lever_arm(s, p, bx, by, bz, ax, ay, az)
        length = np.sqrt(ux * ux + uy * uy + uz * uz)
        rdx, rdy, rdz, _, _, _ = lever_arm(s, p, dpx, dpy, dpz, 0.0, 0.0, 0.0)  # R d0'
        bad = (ux * d0x + uy * d0y + uz * d0z < cos_base * length) | (ux * rdx + uy * rdy + uz * rdz < cos_platform * length)
        if angles:
            along = ux * ee[0] + uy * ee[1] + uz * ee[2]
            across = ux * a2[0] + uy * a2[1] + uz * a2[2]
            turn = ux * a1[0] + uy * a1[1] + uz * a1[2]
            bad |= (turn < sin_low * length) | (turn > sin_high * length) | (along <= 0.0)
            bad |= (across < tan_low * along) | (across > tan_high * along)
        s[U_ * SUB + p] += 1.0 if bad else 0.0


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH)
def mark_range(poses, joints, angles, status, marked, start, stop):
    """Poses start..stop-1 still reachable whose joints leave their ranges: status UNREACHABLE, ``marked`` True."""
    s = np.empty(N_SEG * SUB)
    for first in range(start, stop, SUB):
        m = min(SUB, stop - first)
        load_poses(s, poses, first, m)  # R of every pose, the counter zeroed
        for i in range(joints.shape[0]):
            _add_leg(s, joints[i], angles)
        for p in range(m):
            q = first + p
            if s[U_ * SUB + p] > 0.0 and status[q] != UNREACHABLE:
                status[q] = UNREACHABLE
                marked[q] = True


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH)
def serial(poses, joints, angles, status, marked):
    """Every pose on the calling thread."""
    mark_range(poses, joints, angles, status, marked, 0, poses.shape[0])


@numba.njit(cache=True, nogil=True, parallel=True, error_model="numpy", fastmath=FAST_MATH)
def parallel(poses, joints, angles, status, marked):
    """Every pose, blocks of BLOCK poses over numba's threads."""
    n = poses.shape[0]
    for b in numba.prange((n + BLOCK - 1) // BLOCK):
        mark_range(poses, joints, angles, status, marked, b * BLOCK, min(n, (b + 1) * BLOCK))
