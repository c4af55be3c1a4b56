"""Numba kernel of the loaded batch (:mod:`parastiff.loads.batch_arrays`): statics, K_T and the legs' margins per pose (imported only with numba).

Per pose, with R from roll-pitch-yaw, r_i = R b_i, B_i = p + r_i, L_i, s_i, w_i = r_i x s_i,
$_i = (s_i; w_i):

1. stroke test (unreachable), k_i = n_i / (a_i + b_i L_i), K' = S K_e S = sum k_i $'_i $'_i^T
   ($'_i = S $_i, S = diag(1, 1, 1, 1/l, 1/l, 1/l), l the characteristic length) and its
   Cholesky factor (a non-positive pivot, or the condition bound tr(K') tr(K'^-1) at or
   above the limit: singular);
2. gravity: the platform's weight m g at c = R c_p and every leg's share of its own
   weight, F_i = mu_i (g - (g.s_i) s_i), mu_i = q_i / L_i + m_i [kg], at B_i;
   W_g = (m g + sum F_i; c x m g + sum r_i x F_i);
3. D = K_e^-1 (W + W_g) = S K'^-1 S (W + W_g) and t_i = k_i $_i . D (the elastic statics;
   rigid statics when the legs are six);
4. K_T = K_e + sum K_g,i(t_i) - G with, per leg (u = t / L),
   K_g = [[u (I - s s^T), -u ([r]x + s w^T)], [-u ([r]x + s w^T)^T, t (r s^T - (s.r) I) - u (r r^T - |r|^2 I + w w^T)]]
   and G = sum_j [F_j]x [r_j]x = sum_j (r_j F_j^T - (F_j.r_j) I) in the rotation block (the
   platform's weight at c among the F_j); the symmetric part of K_T not positive definite
   (its scaled Cholesky factor) marks the pose unstable;
5. each leg's P_cr = f(L) / L^2 (Chebyshev series of f over its stroke, NaN: unknown),
   F_y, and the safety factor min(P_cr / -t (t < 0), F_y / |t|).

Layout: that of :mod:`.primitives` (sub-blocks of ``SUB`` poses held
struct-of-arrays, the pose loading, K' accumulation and Cholesky shared with it), with
the segments below added; every stage is a loop over the SUB poses with a branch-free
body, vectorised across poses. Per leg, the first pass (1-2) keeps s, r, L, 1/L and k
in the leg's segments of ``ln``; the second (3-5) reads them, adds the leg's K_g and
writes its force and margin there. K_T's 36 entries are written only when asked for.
"""

from __future__ import annotations

import numba
import numpy as np

from .layout import C_BUCKLING_KNOWN, C_CHEB_SCALE, C_CHEB_SUM, C_DEGREE, C_M, C_Q, C_YIELD
from .primitives import (
    BLOCK,
    FAST_MATH,
    FLOAT_MAX,
    K_,
    N_SEG,
    P_,
    R_,
    SUB,
    U_,
    accumulate,
    accumulate_pair,
    add_joint_ranges,
    inverse_apply,
    inverse_factor,
    inverse_trace,
    leg_constants,
    lever_arm,
    load_poses,
    lower_triangle,
)
from .status import NONFINITE, OK, SINGULAR, UNREACHABLE, UNSTABLE

# Segments of the scratch vector beyond the unloaded kernel's (each SUB doubles long).
W_ = N_SEG  # W + W_g (6) [N, N m]
G_ = W_ + 6  # sum_j r_j F_j^T, row-major (9) [N m]
TL_ = G_ + 9  # K_g's force block, lower triangle row-major (6) [N/m]
TR_ = TL_ + 6  # K_g's upper-right block, row-major (9) [N/rad]
BR_ = TR_ + 9  # K_g's rotation block, row-major (9) [N m/rad]
D_ = BR_ + 9  # D (6) [m, rad]
ST_ = D_ + 6  # status code
B1_ = ST_ + 1  # Clenshaw's b_1, b_2 and x
B2_ = B1_ + 1
X_ = B2_ + 1
KT_ = X_ + 1  # K_T, row-major (36)
N_LOADED = KT_ + 36

# Segments of one leg in ``ln`` (LEG of them per leg).
LS_, LR_, LL_, LI_, LK_, LT_, LF_ = 0, 3, 6, 7, 8, 9, 10  # s (3), r (3), L, 1/L, k, t, safety factor
LEG = 11


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH, inline="always")
def _leg(s, p, bx, by, bz, ax, ay, az, rig, off, slope, lo, hi, q, m, gx, gy, gz):
    """One leg at pose p: s, r, L, 1/L, k, the stroke flag and its weight share F at B (step 1-2)."""
    rx, ry, rz, ux, uy, uz = lever_arm(s, p, bx, by, bz, ax, ay, az)
    length = np.sqrt(ux * ux + uy * uy + uz * uz)
    outside = 1.0 if (length < lo) | (length > hi) else 0.0
    inv = 1.0 / length
    sx, sy, sz = ux * inv, uy * inv, uz * inv
    k = rig / (off + slope * length)
    mu = q * inv + m
    gs = gx * sx + gy * sy + gz * sz
    fx, fy, fz = mu * (gx - gs * sx), mu * (gy - gs * sy), mu * (gz - gs * sz)
    return sx, sy, sz, rx, ry, rz, length, inv, k, outside, fx, fy, fz


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH, inline="always")
def _store_leg(lv, o, p, sx, sy, sz, rx, ry, rz, length, inv, k):
    """s, r, L, 1/L and k of pose p into the leg's segments, ``lv`` from segment o on."""
    lv[(o + LS_ + 0) * SUB + p], lv[(o + LS_ + 1) * SUB + p], lv[(o + LS_ + 2) * SUB + p] = sx, sy, sz
    lv[(o + LR_ + 0) * SUB + p], lv[(o + LR_ + 1) * SUB + p], lv[(o + LR_ + 2) * SUB + p] = rx, ry, rz
    lv[(o + LL_) * SUB + p], lv[(o + LI_) * SUB + p], lv[(o + LK_) * SUB + p] = length, inv, k


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH, inline="always")
def _add_weight(s, p, rx, ry, rz, fx, fy, fz):
    """W += (F; r x F) and G += r F^T at pose p."""
    s[(W_ + 0) * SUB + p] += fx
    s[(W_ + 1) * SUB + p] += fy
    s[(W_ + 2) * SUB + p] += fz
    s[(W_ + 3) * SUB + p] += ry * fz - rz * fy
    s[(W_ + 4) * SUB + p] += rz * fx - rx * fz
    s[(W_ + 5) * SUB + p] += rx * fy - ry * fx
    s[(G_ + 0) * SUB + p] += rx * fx
    s[(G_ + 1) * SUB + p] += rx * fy
    s[(G_ + 2) * SUB + p] += rx * fz
    s[(G_ + 3) * SUB + p] += ry * fx
    s[(G_ + 4) * SUB + p] += ry * fy
    s[(G_ + 5) * SUB + p] += ry * fz
    s[(G_ + 6) * SUB + p] += rz * fx
    s[(G_ + 7) * SUB + p] += rz * fy
    s[(G_ + 8) * SUB + p] += rz * fz


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH)
def _first_pass(s, ln, legs, i, pair, inv_l, gx, gy, gz):
    """Steps 1-2 of leg i (and i + 1 when ``pair``) for every pose of the sub-block."""
    bx, by, bz, ax, ay, az, rig, off, slope, lo, hi = leg_constants(legs, i)
    q, m = legs[i, C_Q], legs[i, C_M]
    lv = ln[LEG * i * SUB : LEG * (i + 1 + pair) * SUB]  # one array for both legs: one alias check, not three
    if not pair:
        for p in range(SUB):
            sx, sy, sz, rx, ry, rz, length, inv, k, outside, fx, fy, fz = _leg(
                s, p, bx, by, bz, ax, ay, az, rig, off, slope, lo, hi, q, m, gx, gy, gz
            )
            s[U_ * SUB + p] += outside
            wx, wy, wz = (ry * sz - rz * sy) * inv_l, (rz * sx - rx * sz) * inv_l, (rx * sy - ry * sx) * inv_l
            accumulate(s, p, sx, sy, sz, wx, wy, wz, k)
            _add_weight(s, p, rx, ry, rz, fx, fy, fz)
            _store_leg(lv, 0, p, sx, sy, sz, rx, ry, rz, length, inv, k)
        return
    bx2, by2, bz2, ax2, ay2, az2, rig2, off2, slope2, lo2, hi2 = leg_constants(legs, i + 1)
    q2, m2 = legs[i + 1, C_Q], legs[i + 1, C_M]
    for p in range(SUB):
        sx, sy, sz, rx, ry, rz, length, inv, k, outside, fx, fy, fz = _leg(
            s, p, bx, by, bz, ax, ay, az, rig, off, slope, lo, hi, q, m, gx, gy, gz
        )
        tx, ty, tz, ox, oy, oz, length2, inv2, k2, outside2, hx, hy, hz = _leg(
            s, p, bx2, by2, bz2, ax2, ay2, az2, rig2, off2, slope2, lo2, hi2, q2, m2, gx, gy, gz
        )
        s[U_ * SUB + p] += outside + outside2
        wx, wy, wz = (ry * sz - rz * sy) * inv_l, (rz * sx - rx * sz) * inv_l, (rx * sy - ry * sx) * inv_l
        vx, vy, vz = (oy * tz - oz * ty) * inv_l, (oz * tx - ox * tz) * inv_l, (ox * ty - oy * tx) * inv_l
        accumulate_pair(s, p, sx, sy, sz, wx, wy, wz, k, tx, ty, tz, vx, vy, vz, k2)
        _add_weight(s, p, rx, ry, rz, fx, fy, fz)
        _add_weight(s, p, ox, oy, oz, hx, hy, hz)
        _store_leg(lv, 0, p, sx, sy, sz, rx, ry, rz, length, inv, k)
        _store_leg(lv, LEG, p, tx, ty, tz, ox, oy, oz, length2, inv2, k2)


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH)
def _start(s, wrench, gravity, platform_mass, platform_com):
    """W, G (the platform's weight at c = R c_p and the external wrench) and K_g's segments zeroed."""
    wx, wy, wz, mx, my, mz = wrench[0], wrench[1], wrench[2], wrench[3], wrench[4], wrench[5]
    fx, fy, fz = platform_mass * gravity[0], platform_mass * gravity[1], platform_mass * gravity[2]
    px, py, pz = platform_com[0], platform_com[1], platform_com[2]
    for p in range(SUB):
        cx = s[(R_ + 0) * SUB + p] * px + s[(R_ + 1) * SUB + p] * py + s[(R_ + 2) * SUB + p] * pz
        cy = s[(R_ + 3) * SUB + p] * px + s[(R_ + 4) * SUB + p] * py + s[(R_ + 5) * SUB + p] * pz
        cz = s[(R_ + 6) * SUB + p] * px + s[(R_ + 7) * SUB + p] * py + s[(R_ + 8) * SUB + p] * pz
        s[(W_ + 0) * SUB + p] = wx + fx
        s[(W_ + 1) * SUB + p] = wy + fy
        s[(W_ + 2) * SUB + p] = wz + fz
        s[(W_ + 3) * SUB + p] = mx + (cy * fz - cz * fy)
        s[(W_ + 4) * SUB + p] = my + (cz * fx - cx * fz)
        s[(W_ + 5) * SUB + p] = mz + (cx * fy - cy * fx)
        s[(G_ + 0) * SUB + p] = cx * fx
        s[(G_ + 1) * SUB + p] = cx * fy
        s[(G_ + 2) * SUB + p] = cx * fz
        s[(G_ + 3) * SUB + p] = cy * fx
        s[(G_ + 4) * SUB + p] = cy * fy
        s[(G_ + 5) * SUB + p] = cy * fz
        s[(G_ + 6) * SUB + p] = cz * fx
        s[(G_ + 7) * SUB + p] = cz * fy
        s[(G_ + 8) * SUB + p] = cz * fz
    for j in range(TL_ * SUB, D_ * SUB):
        s[j] = 0.0


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH)
def _balance(s, inv_l, max_condition):
    """Step 1's factor and bound, step 3's D and the status so far, for every pose of the sub-block."""
    for p in range(SUB):
        a = lower_triangle(s, K_, p)
        bad, m = inverse_factor(a)
        trace = a[0] + a[2] + a[5] + a[9] + a[14] + a[20]
        bound = trace * inverse_trace(m)
        w3, w4, w5 = s[(W_ + 3) * SUB + p] * inv_l, s[(W_ + 4) * SUB + p] * inv_l, s[(W_ + 5) * SUB + p] * inv_l
        d0, d1, d2, d3, d4, d5 = inverse_apply(m, s[(W_ + 0) * SUB + p], s[(W_ + 1) * SUB + p], s[(W_ + 2) * SUB + p], w3, w4, w5)
        code = UNREACHABLE if s[U_ * SUB + p] > 0.0 else (SINGULAR if bad | (bound >= max_condition) else OK)
        s[ST_ * SUB + p] = code
        s[(D_ + 0) * SUB + p] = d0
        s[(D_ + 1) * SUB + p] = d1
        s[(D_ + 2) * SUB + p] = d2
        s[(D_ + 3) * SUB + p] = d3 * inv_l
        s[(D_ + 4) * SUB + p] = d4 * inv_l
        s[(D_ + 5) * SUB + p] = d5 * inv_l


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH)
def _second_pass(s, ln, i):
    """Step 3's force t and step 4's K_g of leg i for every pose of the sub-block."""
    lv = ln[LEG * i * SUB : LEG * (i + 1) * SUB]
    for p in range(SUB):
        sx, sy, sz = lv[(LS_ + 0) * SUB + p], lv[(LS_ + 1) * SUB + p], lv[(LS_ + 2) * SUB + p]
        rx, ry, rz = lv[(LR_ + 0) * SUB + p], lv[(LR_ + 1) * SUB + p], lv[(LR_ + 2) * SUB + p]
        wx, wy, wz = ry * sz - rz * sy, rz * sx - rx * sz, rx * sy - ry * sx
        d0, d1, d2 = s[(D_ + 0) * SUB + p], s[(D_ + 1) * SUB + p], s[(D_ + 2) * SUB + p]
        d3, d4, d5 = s[(D_ + 3) * SUB + p], s[(D_ + 4) * SUB + p], s[(D_ + 5) * SUB + p]
        t = lv[LK_ * SUB + p] * (sx * d0 + sy * d1 + sz * d2 + wx * d3 + wy * d4 + wz * d5)
        lv[LT_ * SUB + p] = t
        u = t * lv[LI_ * SUB + p]
        usx, usy, usz = u * sx, u * sy, u * sz
        urx, ury, urz = u * rx, u * ry, u * rz
        uwx, uwy, uwz = u * wx, u * wy, u * wz
        trx, tr_y, trz = t * rx, t * ry, t * rz
        diagonal = u * (rx * rx + ry * ry + rz * rz) - t * (sx * rx + sy * ry + sz * rz)
        # u (I - s s^T), lower triangle
        s[(TL_ + 0) * SUB + p] += u - usx * sx
        s[(TL_ + 1) * SUB + p] -= usy * sx
        s[(TL_ + 2) * SUB + p] += u - usy * sy
        s[(TL_ + 3) * SUB + p] -= usz * sx
        s[(TL_ + 4) * SUB + p] -= usz * sy
        s[(TL_ + 5) * SUB + p] += u - usz * sz
        # -u ([r]x + s w^T)
        s[(TR_ + 0) * SUB + p] -= usx * wx
        s[(TR_ + 1) * SUB + p] -= usx * wy - urz
        s[(TR_ + 2) * SUB + p] -= usx * wz + ury
        s[(TR_ + 3) * SUB + p] -= usy * wx + urz
        s[(TR_ + 4) * SUB + p] -= usy * wy
        s[(TR_ + 5) * SUB + p] -= usy * wz - urx
        s[(TR_ + 6) * SUB + p] -= usz * wx - ury
        s[(TR_ + 7) * SUB + p] -= usz * wy + urx
        s[(TR_ + 8) * SUB + p] -= usz * wz
        # t (r s^T - (s.r) I) - u (r r^T - |r|^2 I + w w^T)
        s[(BR_ + 0) * SUB + p] += trx * sx - urx * rx - uwx * wx + diagonal
        s[(BR_ + 1) * SUB + p] += trx * sy - urx * ry - uwx * wy
        s[(BR_ + 2) * SUB + p] += trx * sz - urx * rz - uwx * wz
        s[(BR_ + 3) * SUB + p] += tr_y * sx - ury * rx - uwy * wx
        s[(BR_ + 4) * SUB + p] += tr_y * sy - ury * ry - uwy * wy + diagonal
        s[(BR_ + 5) * SUB + p] += tr_y * sz - ury * rz - uwy * wz
        s[(BR_ + 6) * SUB + p] += trz * sx - urz * rx - uwz * wx
        s[(BR_ + 7) * SUB + p] += trz * sy - urz * ry - uwz * wy
        s[(BR_ + 8) * SUB + p] += trz * sz - urz * rz - uwz * wz + diagonal


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH)
def _margins(s, ln, legs, cheb, i):
    """Step 5 for leg i: f(L) by Clenshaw's recurrence (one pass per coefficient), then the safety factor."""
    c = legs[i]
    scale, total, strength = c[C_CHEB_SCALE], c[C_CHEB_SUM], c[C_YIELD]
    buckling_known, degree = c[C_BUCKLING_KNOWN] > 0.5, int(c[C_DEGREE])
    strength_known = not np.isnan(strength)
    lv = ln[LEG * i * SUB : LEG * (i + 1) * SUB]
    if not (buckling_known or strength_known):
        for p in range(SUB):
            lv[LF_ * SUB + p] = np.nan
        return
    for p in range(SUB if degree > 0 else 0):
        s[X_ * SUB + p] = (2.0 * lv[LL_ * SUB + p] - total) * scale
        s[B1_ * SUB + p] = 0.0
        s[B2_ * SUB + p] = 0.0
    for j in range(degree, 0, -1):
        coefficient = cheb[i, j]
        for p in range(SUB):
            b1 = s[B1_ * SUB + p]
            s[B1_ * SUB + p] = 2.0 * s[X_ * SUB + p] * b1 - s[B2_ * SUB + p] + coefficient
            s[B2_ * SUB + p] = b1
    c0 = cheb[i, 0] if buckling_known else 0.0
    for p in range(SUB):
        t = lv[LT_ * SUB + p]
        inv = lv[LI_ * SUB + p]
        f = (s[X_ * SUB + p] * s[B1_ * SUB + p] - s[B2_ * SUB + p] + c0) if degree > 0 else c0
        factor = (f * inv * inv) / -t if buckling_known & (t < 0.0) else np.inf
        by_strength = strength / abs(t)
        factor = by_strength if strength_known & (t != 0.0) & (by_strength < factor) else factor
        lv[LF_ * SUB + p] = factor


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH)
def _tangent(s, inv_l, want_k):
    """K_T = K_e + K_g - G (step 4), into the K_T segments when asked for, and the stability test."""
    l_char = 1.0 / inv_l
    l2 = l_char * l_char
    inv_l2 = inv_l * inv_l
    for p in range(SUB):
        a = lower_triangle(s, K_, p)  # K' = S K_e S
        tl = (
            s[(TL_ + 0) * SUB + p],
            s[(TL_ + 1) * SUB + p],
            s[(TL_ + 2) * SUB + p],
            s[(TL_ + 3) * SUB + p],
            s[(TL_ + 4) * SUB + p],
            s[(TL_ + 5) * SUB + p],
        )
        tr = (
            s[(TR_ + 0) * SUB + p],
            s[(TR_ + 1) * SUB + p],
            s[(TR_ + 2) * SUB + p],
            s[(TR_ + 3) * SUB + p],
            s[(TR_ + 4) * SUB + p],
            s[(TR_ + 5) * SUB + p],
            s[(TR_ + 6) * SUB + p],
            s[(TR_ + 7) * SUB + p],
            s[(TR_ + 8) * SUB + p],
        )
        g00, g01, g02 = s[(G_ + 0) * SUB + p], s[(G_ + 1) * SUB + p], s[(G_ + 2) * SUB + p]
        g10, g11, g12 = s[(G_ + 3) * SUB + p], s[(G_ + 4) * SUB + p], s[(G_ + 5) * SUB + p]
        g20, g21, g22 = s[(G_ + 6) * SUB + p], s[(G_ + 7) * SUB + p], s[(G_ + 8) * SUB + p]
        trace_g = g00 + g11 + g22
        # Rotation block of K_g - G (row-major).
        b00 = s[(BR_ + 0) * SUB + p] + trace_g - g00
        b01 = s[(BR_ + 1) * SUB + p] - g01
        b02 = s[(BR_ + 2) * SUB + p] - g02
        b10 = s[(BR_ + 3) * SUB + p] - g10
        b11 = s[(BR_ + 4) * SUB + p] + trace_g - g11
        b12 = s[(BR_ + 5) * SUB + p] - g12
        b20 = s[(BR_ + 6) * SUB + p] - g20
        b21 = s[(BR_ + 7) * SUB + p] - g21
        b22 = s[(BR_ + 8) * SUB + p] + trace_g - g22
        # Scaled symmetric part of K_T, lower triangle row-major: K' + S sym(K_g - G) S.
        sym = (
            a[0] + tl[0],
            a[1] + tl[1],
            a[2] + tl[2],
            a[3] + tl[3],
            a[4] + tl[4],
            a[5] + tl[5],
            a[6] + tr[0] * inv_l,
            a[7] + tr[3] * inv_l,
            a[8] + tr[6] * inv_l,
            a[9] + b00 * inv_l2,
            a[10] + tr[1] * inv_l,
            a[11] + tr[4] * inv_l,
            a[12] + tr[7] * inv_l,
            a[13] + 0.5 * (b10 + b01) * inv_l2,
            a[14] + b11 * inv_l2,
            a[15] + tr[2] * inv_l,
            a[16] + tr[5] * inv_l,
            a[17] + tr[8] * inv_l,
            a[18] + 0.5 * (b20 + b02) * inv_l2,
            a[19] + 0.5 * (b21 + b12) * inv_l2,
            a[20] + b22 * inv_l2,
        )
        unstable, _ = inverse_factor(sym)
        code = s[ST_ * SUB + p]
        s[ST_ * SUB + p] = UNSTABLE if unstable & (code == OK) else code
        if want_k:
            # K_e = S^-1 K' S^-1; the force block and the off-diagonal blocks of K_g are symmetric to each other.
            s[(KT_ + 0) * SUB + p] = a[0] + tl[0]
            s[(KT_ + 1) * SUB + p] = a[1] + tl[1]
            s[(KT_ + 2) * SUB + p] = a[3] + tl[3]
            s[(KT_ + 3) * SUB + p] = a[6] * l_char + tr[0]
            s[(KT_ + 4) * SUB + p] = a[10] * l_char + tr[1]
            s[(KT_ + 5) * SUB + p] = a[15] * l_char + tr[2]
            s[(KT_ + 6) * SUB + p] = a[1] + tl[1]
            s[(KT_ + 7) * SUB + p] = a[2] + tl[2]
            s[(KT_ + 8) * SUB + p] = a[4] + tl[4]
            s[(KT_ + 9) * SUB + p] = a[7] * l_char + tr[3]
            s[(KT_ + 10) * SUB + p] = a[11] * l_char + tr[4]
            s[(KT_ + 11) * SUB + p] = a[16] * l_char + tr[5]
            s[(KT_ + 12) * SUB + p] = a[3] + tl[3]
            s[(KT_ + 13) * SUB + p] = a[4] + tl[4]
            s[(KT_ + 14) * SUB + p] = a[5] + tl[5]
            s[(KT_ + 15) * SUB + p] = a[8] * l_char + tr[6]
            s[(KT_ + 16) * SUB + p] = a[12] * l_char + tr[7]
            s[(KT_ + 17) * SUB + p] = a[17] * l_char + tr[8]
            s[(KT_ + 18) * SUB + p] = a[6] * l_char + tr[0]
            s[(KT_ + 19) * SUB + p] = a[7] * l_char + tr[3]
            s[(KT_ + 20) * SUB + p] = a[8] * l_char + tr[6]
            s[(KT_ + 21) * SUB + p] = a[9] * l2 + b00
            s[(KT_ + 22) * SUB + p] = a[13] * l2 + b01
            s[(KT_ + 23) * SUB + p] = a[18] * l2 + b02
            s[(KT_ + 24) * SUB + p] = a[10] * l_char + tr[1]
            s[(KT_ + 25) * SUB + p] = a[11] * l_char + tr[4]
            s[(KT_ + 26) * SUB + p] = a[12] * l_char + tr[7]
            s[(KT_ + 27) * SUB + p] = a[13] * l2 + b10
            s[(KT_ + 28) * SUB + p] = a[14] * l2 + b11
            s[(KT_ + 29) * SUB + p] = a[19] * l2 + b12
            s[(KT_ + 30) * SUB + p] = a[15] * l_char + tr[2]
            s[(KT_ + 31) * SUB + p] = a[16] * l_char + tr[5]
            s[(KT_ + 32) * SUB + p] = a[17] * l_char + tr[8]
            s[(KT_ + 33) * SUB + p] = a[18] * l2 + b20
            s[(KT_ + 34) * SUB + p] = a[19] * l2 + b21
            s[(KT_ + 35) * SUB + p] = a[20] * l2 + b22


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH)
def _store(s, ln, first, m, n_limb, want_k, out_k, out_t, out_sf, out_d, status):
    """Poses first..first+m-1 into the outputs (NaN where unreachable, singular or not finite)."""
    for p in range(m):
        finite = True
        for j in range(6):
            finite &= abs(s[(P_ + j) * SUB + p]) <= FLOAT_MAX
        code = int(s[ST_ * SUB + p]) if finite else NONFINITE
        q = first + p
        status[q] = code
        if (code == OK) | (code == UNSTABLE):
            for j in range(6):
                out_d[q, j] = s[(D_ + j) * SUB + p]
            for i in range(n_limb):
                out_t[q, i] = ln[(LEG * i + LT_) * SUB + p]
                out_sf[q, i] = ln[(LEG * i + LF_) * SUB + p]
            if want_k:
                for a in range(6):
                    for b in range(6):
                        out_k[q, a, b] = s[(KT_ + 6 * a + b) * SUB + p]
        else:
            out_d[q] = np.nan
            out_t[q] = np.nan
            out_sf[q] = np.nan
            if want_k:
                out_k[q] = np.nan


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH)
def _body(
    poses, legs, cheb, inv_l, max_condition, wrench, gravity, platform_mass, platform_com, want_k, outputs, joints, ranges, start, stop
):
    """Poses start..stop-1, sub-block by sub-block (module docstring); ``outputs`` = (out_k, out_t, out_sf, out_d, status)."""
    out_k, out_t, out_sf, out_d, status = outputs
    n_limb = legs.shape[0]
    s = np.empty(N_LOADED * SUB)
    ln = np.empty(LEG * n_limb * SUB)
    gx, gy, gz = gravity[0], gravity[1], gravity[2]
    for first in range(start, stop, SUB):
        m = min(SUB, stop - first)
        load_poses(s, poses, first, m)
        _start(s, wrench, gravity, platform_mass, platform_com)
        for i in range(0, n_limb, 2):
            _first_pass(s, ln, legs, i, i + 1 < n_limb, inv_l, gx, gy, gz)
        if ranges > 0:  # the joint ranges on the directions s of the first pass: a pose outside is unreachable
            for i in range(n_limb):
                add_joint_ranges(s, ln[LEG * i * SUB : LEG * (i + 1) * SUB], joints, i, ranges > 1)
        _balance(s, inv_l, max_condition)
        for i in range(n_limb):
            _second_pass(s, ln, i)
            _margins(s, ln, legs, cheb, i)
        _tangent(s, inv_l, want_k)
        _store(s, ln, first, m, n_limb, want_k, out_k, out_t, out_sf, out_d, status)


@numba.njit(cache=True, nogil=True, parallel=True, error_model="numpy", fastmath=FAST_MATH)
def evaluate(
    poses, legs, cheb, inv_l, max_condition, wrench, gravity, platform_mass, platform_com, want_k, out_k, out_t, out_sf, out_d, status,
    joints, ranges,
):  # fmt: skip
    """Every pose of ``poses`` (N x 6), blocks of :data:`BLOCK` poses in parallel.

    ``legs``: the per-leg constants (n x ``N_LOADED_LEG``, the columns of :mod:`.layout`); ``cheb``: n x (degree + 1)
    Chebyshev coefficients of f [N m^2]; ``out_k`` is written only when ``want_k``; ``joints``,
    ``ranges``: the joint ranges as in :func:`.compiled.evaluate_range`.
    """
    n = poses.shape[0]
    blocks = (n + BLOCK - 1) // BLOCK
    for b in numba.prange(blocks):
        outputs = (out_k, out_t, out_sf, out_d, status)
        stop = min(n, (b + 1) * BLOCK)
        _body(
            poses,
            legs,
            cheb,
            inv_l,
            max_condition,
            wrench,
            gravity,
            platform_mass,
            platform_com,
            want_k,
            outputs,
            joints,
            ranges,
            b * BLOCK,
            stop,
        )
