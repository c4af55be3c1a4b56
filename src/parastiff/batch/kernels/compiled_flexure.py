"""Numba-compiled kernel for mechanisms whose legs carry moments (flexure joints), imported only when numba is installed.

The layout and stages of :mod:`.primitives` (sub-blocks of ``SUB`` poses held
struct-of-arrays, the same pose loading, Cholesky solve, bound and outputs); only
stage 3 differs. Per limb and pose, on top of the axial term k_a $'_i $'_i^T, the leg's
bending and torsion stiffness (:mod:`..flexure`) enters K' as rank-one terms in a
frame (x, y, e) across and along the leg, y = e x x, r = R b_i:

    k_ff w_1 w_1^T + k_ff w_2 w_2^T + (k_s Q + k_t E) in the moment block,
    w_1 = (x; (r x x + rho y) / l),   w_2 = (y; (r x y - rho x) / l),

the LDL^T form of each bending plane's 2 x 2 stiffness [[k_ff, k_fm], [k_fm, k_mm]]:
rho = k_fm / k_ff, k_s = k_mm - k_fm^2 / k_ff (both ends stiff: k_ff = c_MM / det,
rho = -c_FM / c_MM, k_s = 1 / c_MM; free at B: k_ff = 1 / c_FF, rho = k_s = 0; free at
A: k_ff = 1 / (c_FF - 2 L c_FM + L^2 c_MM), rho = -L, k_s = 0: a force through A;
free at both: nothing), Q = I - E, E = e e^T, and the moment block scaled by 1/l^2 as
K' = S K S. x comes from e branch-free (Duff et al., "Building an orthonormal basis,
revisited", JCGT 6(1), 2017). The axial force stays f_i = k_a $'_i . D'.
"""

from __future__ import annotations

import numba
import numpy as np

from .layout import C_FLEXURE
from .primitives import (
    BLOCK,
    FAST_MATH,
    K_,
    N_SEG,
    P_,
    R_,
    SUB,
    U_,
    accumulate,
    accumulate_pair,
    add_joint_ranges,
    leg_constants,
    limb_line,
    load_poses,
    solve_block,
    store_line,
    store_outputs,
)


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH)
def add_flexure_leg(s, lv, legs, i, inv_l):
    """Leg i's axial, bending and torsion stiffness into K' for every pose of the sub-block; $' and k_a into ``lv``."""
    lx, ly, lz, ax, ay, az, rig, off, slope, lo, hi = leg_constants(legs, i)
    row = legs[i, C_FLEXURE:]
    f0, f1, f2, f3 = row[0], row[1], row[2], row[3]
    m0, m1, m2 = row[4], row[5], row[6]
    b0, b1 = row[7], row[8]
    t0, t1 = row[9], row[10]
    free_a, free_b, spin = row[11] > 0.5, row[12] > 0.5, row[13] > 0.5
    inv_l2 = inv_l * inv_l
    for p in range(SUB):
        l0, l1, l2, l3, l4, l5, k, outside = limb_line(s, p, lx, ly, lz, ax, ay, az, rig, off, slope, lo, hi, inv_l)
        s[U_ * SUB + p] += outside
        accumulate(s, p, l0, l1, l2, l3, l4, l5, k)
        store_line(lv, p, l0, l1, l2, l3, l4, l5, k)
        rx = s[(R_ + 0) * SUB + p] * lx + s[(R_ + 1) * SUB + p] * ly + s[(R_ + 2) * SUB + p] * lz
        ry = s[(R_ + 3) * SUB + p] * lx + s[(R_ + 4) * SUB + p] * ly + s[(R_ + 5) * SUB + p] * lz
        rz = s[(R_ + 6) * SUB + p] * lx + s[(R_ + 7) * SUB + p] * ly + s[(R_ + 8) * SUB + p] * lz
        length = l0 * (s[(P_ + 0) * SUB + p] + rx - ax) + l1 * (s[(P_ + 1) * SUB + p] + ry - ay) + l2 * (s[(P_ + 2) * SUB + p] + rz - az)
        # x across the leg (Duff et al.), y = e x x
        sign = 1.0 if l2 >= 0.0 else -1.0
        a = -1.0 / (sign + l2)
        bxy = l0 * l1 * a
        x0, x1, x2 = 1.0 + sign * l0 * l0 * a, sign * bxy, -sign * l0
        y0, y1, y2 = l1 * x2 - l2 * x1, l2 * x0 - l0 * x2, l0 * x1 - l1 * x0
        c_ff = f0 + length * (f1 + length * (f2 + length * f3))
        c_fm = m0 + length * (m1 + length * m2)
        c_mm = b0 + length * b1
        if free_a:
            k_ff = 0.0 if free_b else 1.0 / (c_ff - 2.0 * length * c_fm + length * length * c_mm)
            rho = 0.0 if free_b else -length
            k_s = 0.0
        elif free_b:
            k_ff, rho, k_s = 1.0 / c_ff, 0.0, 0.0
        else:
            k_s = 1.0 / c_mm
            k_ff = c_mm / (c_ff * c_mm - c_fm * c_fm)
            rho = -c_fm * k_s
        k_t = 0.0 if spin else 1.0 / (t0 + length * t1)
        w3 = (ry * x2 - rz * x1 + rho * y0) * inv_l
        w4 = (rz * x0 - rx * x2 + rho * y1) * inv_l
        w5 = (rx * x1 - ry * x0 + rho * y2) * inv_l
        v3 = (ry * y2 - rz * y1 - rho * x0) * inv_l
        v4 = (rz * y0 - rx * y2 - rho * x1) * inv_l
        v5 = (rx * y1 - ry * y0 - rho * x2) * inv_l
        accumulate_pair(s, p, x0, x1, x2, w3, w4, w5, k_ff, y0, y1, y2, v3, v4, v5, k_ff)
        d = k_s * inv_l2
        g = (k_t - k_s) * inv_l2
        s[(K_ + 9) * SUB + p] += d + g * l0 * l0
        s[(K_ + 13) * SUB + p] += g * l1 * l0
        s[(K_ + 14) * SUB + p] += d + g * l1 * l1
        s[(K_ + 18) * SUB + p] += g * l2 * l0
        s[(K_ + 19) * SUB + p] += g * l2 * l1
        s[(K_ + 20) * SUB + p] += d + g * l2 * l2


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH)
def evaluate_range(
    poses, legs, inv_l, w_scaled, max_condition, want_k, want_f, vwi, defl, kout, forces, cond, status, joints, ranges, start, stop
):  # fmt: skip
    """Evaluate poses start..stop-1 into the output arrays; ``legs`` with the flexure columns from ``C_FLEXURE`` on.

    ``joints``, ``ranges``: the joint ranges as in :func:`.compiled.evaluate_range`.
    """
    n_limb = legs.shape[0]
    s = np.empty(N_SEG * SUB)
    ln = np.empty(7 * n_limb * SUB)
    w0, w1, w2, w3, w4, w5 = w_scaled[0], w_scaled[1], w_scaled[2], w_scaled[3], w_scaled[4], w_scaled[5]
    for first in range(start, stop, SUB):
        m = min(SUB, stop - first)
        load_poses(s, poses, first, m)
        for i in range(n_limb):
            add_flexure_leg(s, ln[7 * i * SUB : (7 * i + 7) * SUB], legs, i, inv_l)
            if ranges > 0:
                add_joint_ranges(s, ln[7 * i * SUB : (7 * i + 7) * SUB], joints, i, ranges > 1)
        solve_block(s, w0, w1, w2, w3, w4, w5, max_condition)
        store_outputs(s, ln, first, m, n_limb, inv_l, want_k, want_f, vwi, defl, kout, forces, cond, status)


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH)
def serial(poses, legs, inv_l, w_scaled, max_condition, want_k, want_f, vwi, defl, kout, forces, cond, status, joints, ranges):
    """Evaluate every pose on the calling thread."""
    n = poses.shape[0]
    evaluate_range(poses, legs, inv_l, w_scaled, max_condition, want_k, want_f, vwi, defl, kout, forces, cond, status, joints, ranges, 0, n)


@numba.njit(cache=True, nogil=True, parallel=True, error_model="numpy", fastmath=FAST_MATH)
def parallel(poses, legs, inv_l, w_scaled, max_condition, want_k, want_f, vwi, defl, kout, forces, cond, status, joints, ranges):
    """Evaluate every pose, blocks of BLOCK poses spread over numba's threads."""
    n = poses.shape[0]
    for b in numba.prange((n + BLOCK - 1) // BLOCK):
        stop = min(n, (b + 1) * BLOCK)
        evaluate_range(
            poses, legs, inv_l, w_scaled, max_condition, want_k, want_f, vwi, defl, kout, forces, cond, status, joints, ranges, b * BLOCK, stop
        )  # fmt: skip
