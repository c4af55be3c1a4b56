"""The numba kernel of a mechanism with general legs: :mod:`.compiled`'s stages, offset Cardans and cranks by their closed forms.

An offset leg's row of the table holds, after the :data:`~.layout.N_LEG` constants, a flag
(1.0) and the :data:`~..offset_cardans.N_OFFSET` constants of :mod:`..offset_cardans`; its
wrench is (f; r x f), f the force of a unit slide force, with k its components at |A B|.
A pose where the closed form has no root or a joint leaves its limits is unreachable.
"""

from __future__ import annotations

import numba
import numpy as np

from ..crank_legs import K_A, K_C, K_HI, K_INV_THETA, K_LO, K_ROD, K_ROD_COMPLIANCE, K_V
from ..offset_cardans import O_A1, O_A2, O_B0, O_DHI, O_DLO, O_HI1, O_HI2, O_LO1, O_LO2, O_P1, O_P2, O_U
from .compiled import add_limb
from .layout import N_LEG
from .primitives import (
    BLOCK,
    FAST_MATH,
    N_SEG,
    P_,
    SUB,
    U_,
    accumulate,
    add_joint_ranges,
    leg_constants,
    lever_arm,
    load_poses,
    solve_block,
    store_line,
    store_outputs,
)

C_FLAG = N_LEG
"""1.0 in an offset leg's row, 2.0 in a crank-driven leg's (:mod:`..crank_legs`, its constants from :data:`C_OFFSET` on), 0.0 in the others'."""
C_OFFSET = N_LEG + 1
"""The first of an offset leg's constants."""


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH, inline="always")
def _turn(ax, ay, az, c, s, vx, vy, vz):
    """R(a, t) v (Rodrigues) with c = cos t, s = sin t."""
    d = (ax * vx + ay * vy + az * vz) * (1.0 - c)
    return (
        vx * c + (ay * vz - az * vy) * s + ax * d,
        vy * c + (az * vx - ax * vz) * s + ay * d,
        vz * c + (ax * vy - ay * vx) * s + az * d,
    )


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH)
def offset_line(s, p, row, lx, ly, lz, ax, ay, az, rig, off, slope, tolerance, inv_l):
    """$' = (f; (r x f) / l), k and the reach flag (1.0 when unreachable) of an offset leg at pose p; see :mod:`..offset_cardans`."""
    o = C_OFFSET
    a1x, a1y, a1z = row[o + O_A1], row[o + O_A1 + 1], row[o + O_A1 + 2]
    p1x, p1y, p1z = row[o + O_P1], row[o + O_P1 + 1], row[o + O_P1 + 2]
    a2x, a2y, a2z = row[o + O_A2], row[o + O_A2 + 1], row[o + O_A2 + 2]
    p2x, p2y, p2z = row[o + O_P2], row[o + O_P2 + 1], row[o + O_P2 + 2]
    ux, uy, uz = row[o + O_U], row[o + O_U + 1], row[o + O_U + 2]
    b0x, b0y, b0z = row[o + O_B0], row[o + O_B0 + 1], row[o + O_B0 + 2]
    rx, ry, rz, _, _, _ = lever_arm(s, p, lx, ly, lz, ax, ay, az)
    btx, bty, btz = s[(P_ + 0) * SUB + p] + rx, s[(P_ + 1) * SUB + p] + ry, s[(P_ + 2) * SUB + p] + rz
    vx, vy, vz = btx - p1x, bty - p1y, btz - p1z
    a12 = a2x * a1x + a2y * a1y + a2z * a1z
    a1v = a1x * vx + a1y * vy + a1z * vz
    alpha = a2x * vx + a2y * vy + a2z * vz - a12 * a1v
    beta = -(a2x * (a1y * vz - a1z * vy) + a2y * (a1z * vx - a1x * vz) + a2z * (a1x * vy - a1y * vx))
    gamma = a2x * (b0x - p1x) + a2y * (b0y - p1y) + a2z * (b0z - p1z) - a12 * a1v
    rho = np.sqrt(alpha * alpha + beta * beta)
    ratio = gamma / rho if rho > 0.0 else 2.0
    unreachable = 1.0 if (ratio > 1.0) | (ratio < -1.0) else 0.0
    ratio = min(max(ratio, -1.0), 1.0)
    # t1 = phi + sigma acos(ratio), phi = atan2(beta, alpha): the root nearest zero has the larger cosine,
    # cos t1 = (alpha ratio - sigma beta root) / rho, sin t1 = (beta ratio + sigma alpha root) / rho
    root1 = np.sqrt(1.0 - ratio * ratio)
    sigma = 1.0 if beta < 0.0 else -1.0
    inv_rho = 1.0 / rho if rho > 0.0 else 0.0
    c1 = (alpha * ratio - sigma * beta * root1) * inv_rho
    s1 = (beta * ratio + sigma * alpha * root1) * inv_rho
    t1 = np.arctan2(s1, c1)
    xx, xy, xz = _turn(a1x, a1y, a1z, c1, -s1, vx, vy, vz)
    xx, xy, xz = xx + p1x - p2x, xy + p1y - p2y, xz + p1z - p2z
    cx, cy, cz = b0x - p2x, b0y - p2y, b0z - p2z
    cu = cx * ux + cy * uy + cz * uz
    disc = cu * cu - (cx * cx + cy * cy + cz * cz) + (xx * xx + xy * xy + xz * xz)
    unreachable = 1.0 if disc < 0.0 else unreachable
    root = np.sqrt(max(disc, 0.0))
    d = -cu + (root if cu >= 0.0 else -root)
    yx, yy, yz = cx + d * ux, cy + d * uy, cz + d * uz
    ya, xa = a2x * yx + a2y * yy + a2z * yz, a2x * xx + a2y * xy + a2z * xz
    ypx, ypy, ypz = yx - a2x * ya, yy - a2y * ya, yz - a2z * ya
    xpx, xpy, xpz = xx - a2x * xa, xy - a2y * xa, xz - a2z * xa
    num = a2x * (ypy * xpz - ypz * xpy) + a2y * (ypz * xpx - ypx * xpz) + a2z * (ypx * xpy - ypy * xpx)
    den = ypx * xpx + ypy * xpy + ypz * xpz
    t2 = np.arctan2(num, den)
    h = np.sqrt(num * num + den * den)
    c2, s2 = (den / h, num / h) if h > 0.0 else (1.0, 0.0)
    outside = (t1 < row[o + O_LO1] - tolerance) | (t1 > row[o + O_HI1] + tolerance)
    outside |= (t2 < row[o + O_LO2] - tolerance) | (t2 > row[o + O_HI2] + tolerance)
    outside |= (d < row[o + O_DLO] - tolerance) | (d > row[o + O_DHI] + tolerance)
    unreachable = 1.0 if outside else unreachable
    # the joints now: a2' = R1 a2, p2' = R1 (p2 - p1) + p1, u' = R1 R2 u
    n2x, n2y, n2z = _turn(a1x, a1y, a1z, c1, s1, a2x, a2y, a2z)
    qx, qy, qz = _turn(a1x, a1y, a1z, c1, s1, p2x - p1x, p2y - p1y, p2z - p1z)
    wx, wy, wz = _turn(a2x, a2y, a2z, c2, s2, ux, uy, uz)
    wx, wy, wz = _turn(a1x, a1y, a1z, c1, s1, wx, wy, wz)
    # s ~ (a1 x (B - p1)) x (a2' x (B - p2'))
    m1x, m1y, m1z = a1y * vz - a1z * vy, a1z * vx - a1x * vz, a1x * vy - a1y * vx
    ex, ey, ez = vx - qx, vy - qy, vz - qz  # B - p2'
    m2x, m2y, m2z = n2y * ez - n2z * ey, n2z * ex - n2x * ez, n2x * ey - n2y * ex
    fx, fy, fz = m1y * m2z - m1z * m2y, m1z * m2x - m1x * m2z, m1x * m2y - m1y * m2x
    lx_, ly_, lz_ = btx - ax, bty - ay, btz - az
    sign = -1.0 if fx * lx_ + fy * ly_ + fz * lz_ < 0.0 else 1.0
    scale = sign / abs(fx * wx + fy * wy + fz * wz)
    fx, fy, fz = fx * scale, fy * scale, fz * scale
    length = np.sqrt(lx_ * lx_ + ly_ * ly_ + lz_ * lz_)
    if not (abs(fx) + abs(fy) + abs(fz) <= 1.7976931348623157e308):  # a leg singularity: no wrench, K singular
        fx, fy, fz = 0.0, 0.0, 0.0
    l3 = (ry * fz - rz * fy) * inv_l
    l4 = (rz * fx - rx * fz) * inv_l
    l5 = (rx * fy - ry * fx) * inv_l
    return fx, fy, fz, l3, l4, l5, rig / (off + slope * length), unreachable


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH)
def crank_line(s, p, row, lx, ly, lz, ax, ay, az, tolerance, inv_l):
    """$' = (e; (r x e) / l), k and the reach flag of a crank-driven leg (R-S-S) at pose p; see :mod:`..crank_legs`."""
    o = C_OFFSET
    a0, a1, a2 = row[o + K_A], row[o + K_A + 1], row[o + K_A + 2]
    c0, c1, c2 = row[o + K_C], row[o + K_C + 1], row[o + K_C + 2]
    v0, v1, v2 = row[o + K_V], row[o + K_V + 1], row[o + K_V + 2]
    rod = row[o + K_ROD]
    rx, ry, rz, _, _, _ = lever_arm(s, p, lx, ly, lz, ax, ay, az)
    bx, by, bz = s[(P_ + 0) * SUB + p] + rx, s[(P_ + 1) * SUB + p] + ry, s[(P_ + 2) * SUB + p] + rz
    av = a0 * v0 + a1 * v1 + a2 * v2
    g0, g1, g2 = av * a0, av * a1, av * a2  # v along a
    u0, u1, u2 = v0 - g0, v1 - g1, v2 - g2  # v across a
    w0, w1, w2 = a1 * u2 - a2 * u1, a2 * u0 - a0 * u2, a0 * u1 - a1 * u0
    q0, q1, q2 = bx - c0 - g0, by - c1 - g1, bz - c2 - g2
    big_a = 2.0 * (u0 * q0 + u1 * q1 + u2 * q2)
    big_b = 2.0 * (w0 * q0 + w1 * q1 + w2 * q2)
    big_c = (u0 * u0 + u1 * u1 + u2 * u2) + (q0 * q0 + q1 * q1 + q2 * q2) - rod * rod
    rho = np.sqrt(big_a * big_a + big_b * big_b)
    ratio = big_c / rho if rho > 0.0 else 2.0
    unreachable = 1.0 if (ratio > 1.0) | (ratio < -1.0) else 0.0
    ratio = min(max(ratio, -1.0), 1.0)
    root = np.sqrt(1.0 - ratio * ratio)
    sigma = 1.0 if big_b < 0.0 else -1.0
    inv_rho = 1.0 / rho if rho > 0.0 else 0.0
    ct = (big_a * ratio - sigma * big_b * root) * inv_rho
    st = (big_b * ratio + sigma * big_a * root) * inv_rho
    angle = np.arctan2(st, ct)
    if (angle < row[o + K_LO] - tolerance) | (angle > row[o + K_HI] + tolerance):
        unreachable = 1.0
    e0 = bx - (c0 + g0 + u0 * ct + w0 * st)
    e1 = by - (c1 + g1 + u1 * ct + w1 * st)
    e2 = bz - (c2 + g2 + u2 * ct + w2 * st)
    inv_length = 1.0 / np.sqrt(e0 * e0 + e1 * e1 + e2 * e2)
    e0, e1, e2 = e0 * inv_length, e1 * inv_length, e2 * inv_length
    d0, d1, d2 = bx - c0, by - c1, bz - c2
    moment = a0 * (d1 * e2 - d2 * e1) + a1 * (d2 * e0 - d0 * e2) + a2 * (d0 * e1 - d1 * e0)
    k = 1.0 / (moment * moment * row[o + K_INV_THETA] + row[o + K_ROD_COMPLIANCE])
    if not (abs(e0) + abs(e1) + abs(e2) + abs(k) <= 1.7976931348623157e308):  # no rod line: no wrench, K singular
        e0, e1, e2, k = 0.0, 0.0, 0.0, 0.0
    l3 = (ry * e2 - rz * e1) * inv_l
    l4 = (rz * e0 - rx * e2) * inv_l
    l5 = (rx * e1 - ry * e0) * inv_l
    return e0, e1, e2, l3, l4, l5, k, unreachable


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH)
def add_leg(s, lv, legs, i, inv_l, tolerance):
    """Leg i (offset or not) for every pose of the sub-block: K' += k $' $'^T, the reach counter, and $' and k into ``lv``."""
    row = legs[i]
    lx, ly, lz, ax, ay, az, rig, off, slope, _, _ = leg_constants(legs, i)
    if row[C_FLAG] > 1.5:  # a crank
        for p in range(SUB):
            l0, l1, l2, l3, l4, l5, k, outside = crank_line(s, p, row, lx, ly, lz, ax, ay, az, tolerance, inv_l)
            s[U_ * SUB + p] += outside
            accumulate(s, p, l0, l1, l2, l3, l4, l5, k)
            store_line(lv, p, l0, l1, l2, l3, l4, l5, k)
        return
    if row[C_FLAG] > 0.5:
        for p in range(SUB):
            l0, l1, l2, l3, l4, l5, k, outside = offset_line(s, p, row, lx, ly, lz, ax, ay, az, rig, off, slope, tolerance, inv_l)
            s[U_ * SUB + p] += outside
            accumulate(s, p, l0, l1, l2, l3, l4, l5, k)
            store_line(lv, p, l0, l1, l2, l3, l4, l5, k)
        return
    add_limb(s, lv, legs, i, inv_l)


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH)
def evaluate_range(
    poses, legs, inv_l, w_scaled, max_condition, want_k, want_f, vwi, defl, kout, forces, cond, status, joints, ranges, tolerance, start, stop
):  # fmt: skip
    """Evaluate poses start..stop-1 into the output arrays (as :func:`.compiled.evaluate_range`)."""
    n_limb = legs.shape[0]
    s = np.empty(N_SEG * SUB)
    ln = np.empty(7 * n_limb * SUB)
    w0, w1, w2, w3, w4, w5 = w_scaled[0], w_scaled[1], w_scaled[2], w_scaled[3], w_scaled[4], w_scaled[5]
    for first in range(start, stop, SUB):
        m = min(SUB, stop - first)
        load_poses(s, poses, first, m)
        for i in range(n_limb):
            add_leg(s, ln[7 * i * SUB : (7 * i + 7) * SUB], legs, i, inv_l, tolerance)
        if ranges > 0:
            for i in range(n_limb):
                if legs[i, C_FLAG] < 0.5:  # an offset leg's joints are checked on its angles above
                    add_joint_ranges(s, ln[7 * i * SUB : (7 * i + 7) * SUB], joints, i, ranges > 1)
        solve_block(s, w0, w1, w2, w3, w4, w5, max_condition)
        store_outputs(s, ln, first, m, n_limb, inv_l, want_k, want_f, vwi, defl, kout, forces, cond, status)


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH)
def serial(poses, legs, inv_l, w_scaled, max_condition, want_k, want_f, vwi, defl, kout, forces, cond, status, joints, ranges, tolerance):
    """Evaluate every pose on the calling thread."""
    n = poses.shape[0]
    evaluate_range(
        poses, legs, inv_l, w_scaled, max_condition, want_k, want_f, vwi, defl, kout, forces, cond, status, joints, ranges, tolerance, 0, n
    )  # fmt: skip


@numba.njit(cache=True, nogil=True, parallel=True, error_model="numpy", fastmath=FAST_MATH)
def parallel(poses, legs, inv_l, w_scaled, max_condition, want_k, want_f, vwi, defl, kout, forces, cond, status, joints, ranges, tolerance):
    """Evaluate every pose, blocks of BLOCK poses spread over numba's threads."""
    n = poses.shape[0]
    for b in numba.prange((n + BLOCK - 1) // BLOCK):
        stop = min(n, (b + 1) * BLOCK)
        evaluate_range(
            poses, legs, inv_l, w_scaled, max_condition, want_k, want_f, vwi, defl, kout, forces, cond, status, joints, ranges, tolerance,
            b * BLOCK, stop,
        )  # fmt: skip
