"""What every numba kernel shares: the scratch layout, the stages, and the per-leg constants read from the table.

Layout: the poses of a call are processed in sub-blocks of ``SUB`` poses held
struct-of-arrays in one scratch vector ``s``: segment ``j`` of it, ``s[j * SUB :
(j + 1) * SUB]``, holds one scalar quantity (a pose coordinate, an entry of R, one
of the 21 entries of the lower triangle of K', ...) for every pose of the
sub-block. Every stage is a loop over the SUB poses with a branch-free body
(conditions are selects), so LLVM vectorises it across poses; its trip count and
all segment offsets are compile-time constants, which lets LLVM prove that the
segments do not overlap. Stages per sub-block (:mod:`.compiled` runs them in order):

1. gather the poses into segments (the tail of a short sub-block repeats its last pose);
2. sin/cos of the three angles (:func:`sincos`, a polynomial; angles beyond
   ``TRIG_RANGE`` are redone with ``np.sin``/``np.cos``) and R;
3. per pair of limbs (one pass over the K' segments for two limbs): B_i - A_i =
   p + R b_i - A_i, L_i, the stroke test, $'_i and K' += k_i $'_i $'_i^T on the
   21 lower entries; $'_i and k_i are kept only when the forces are asked for;
4. per pose: Cholesky factor L of K' (a non-positive pivot marks the pose
   singular; the pivot is replaced by 1 so that the arithmetic carries on),
   M = L^-1, the bound tr(K') |M|_F^2, D' = M^T M W', W'.D' and the status
   (NONFINITE for a pose with a NaN or infinite coordinate: the input is checked here,
   in the pass that reads it anyway, rather than in a pass of its own before);
5. copy to the outputs (D = S D', K = S^-1 K' S^-1, f_i = k_i $'_i . D').

A leg's constants come from one row of the table of :mod:`.layout` (:func:`leg_constants`).
"""

from __future__ import annotations

import numba
import numpy as np

from ..joint_ranges import (
    J_A1X,
    J_A2X,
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
from .layout import C_AX, C_AY, C_AZ, C_BX, C_BY, C_BZ, C_HI, C_LO, C_OFF, C_RIG, C_SLOPE
from .numba_backend import select_threading_layer
from .status import NONFINITE, OK, SINGULAR, UNDECIDED, UNREACHABLE

THREADING_LAYER = select_threading_layer()
"""The layer asked of numba before any kernel here compiles: "tbb", else "forksafe" (see :mod:`.numba_backend`)."""

BLOCK = 2048
"""Poses per task of the parallel loop (a multiple of SUB)."""

SUB = 128
"""Poses per struct-of-arrays sub-block: the vector loops run over these."""

FAST_MATH = {"contract", "arcp", "reassoc", "nsz"}
"""LLVM fast-math flags: fused multiply-add, reciprocals and reassociation allowed;
NaN and infinity semantics kept (the status logic tests for NaN)."""

# Segments of the scratch vector (each SUB doubles long).
P_ = 0  # x, y, z, roll, pitch, yaw [m, rad]
R_ = 6  # R row-major (9)
K_ = 15  # K' lower triangle, row-major: (r, c) with c <= r at K_ + r (r + 1) / 2 + c (21)
U_ = 36  # number of limbs outside their stroke
D_ = 37  # D' (6)
V_ = 43  # VWI [1/J]
C_ = 44  # condition bound
S_ = 45  # status code
N_SEG = 46

# sin/cos: x = k pi/2 + r, |r| <= pi/4 (Cody-Waite, pi/2 in three 33-bit parts, exact
# products for |k| < 2^20), then fdlibm's minimax polynomials on [-pi/4, pi/4].
TWO_OVER_PI = 6.36619772367581382433e-01
PIO2_1 = 1.57079632673412561417e00
PIO2_2 = 6.07710050630396597660e-11
PIO2_3 = 2.02226624871116645580e-21
S1, S2, S3 = -1.66666666666666324348e-01, 8.33333333332248946124e-03, -1.98412698298579493134e-04
S4, S5, S6 = 2.75573137070700676789e-06, -2.50507602534068634195e-08, 1.58969099521155010221e-10
C1, C2, C3 = 4.16666666666666019037e-02, -1.38888888888741095749e-03, 2.48015872894767294178e-05
C4, C5, C6 = -2.75573143513906633035e-07, 2.08757232129817482790e-09, -1.13596475577881948265e-11
FLOAT_MAX = 1.7976931348623157e308
"""Largest finite float64: |x| <= FLOAT_MAX is False exactly for NaN and infinities."""
TRIG_RANGE = 1.0e5
"""|angle| [rad] above which the polynomial sin/cos is replaced by np.sin/np.cos."""


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath={"contract"})
def sincos(x):
    """(sin x, cos x) to within ~1 ulp for |x| <= TRIG_RANGE, branch-free.

    Compiled without reassociation, which would merge the three parts of pi/2.
    """
    k = np.floor(x * TWO_OVER_PI + 0.5)
    r = ((x - k * PIO2_1) - k * PIO2_2) - k * PIO2_3
    z = r * r
    sn = r + (r * z) * (S1 + z * (S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)))))
    hz = 0.5 * z
    w = 1.0 - hz
    cs = w + (((1.0 - w) - hz) + (z * z) * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6))))))
    n = k - 4.0 * np.floor(k * 0.25)  # quadrant 0..3
    odd = (n == 1.0) | (n == 3.0)
    sv = cs if odd else sn
    cv = sn if odd else cs
    sv = -sv if n >= 2.0 else sv
    cv = -cv if (n == 1.0) | (n == 2.0) else cv
    return sv, cv


# arccos: fdlibm's e_acos.c (Sun Microsystems, 1993): R(z) = p(z) / q(z), the rational
# approximation of (asin(s) - s) / s^3 in s^2 = z on [0, 0.25].
PS0, PS1, PS2 = 1.66666666666666657415e-01, -3.25565818622400915405e-01, 2.01212532134862925881e-01
PS3, PS4, PS5 = -4.00555345006794114027e-02, 7.91534994289814532176e-04, 3.47933107596021167570e-05
QS1, QS2, QS3, QS4 = -2.40339491173441421878e00, 2.02094576023350569471e00, -6.88283971605453293030e-01, 7.70381505559019352791e-02
PIO2_HI, PIO2_LO = 1.57079632679489655800e00, 6.12323399573676603587e-17
PI = 3.14159265358979311600e00


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _asin_ratio(z):  # pragma: no cover - compiled
    """The rational R(z) = (asin(s) - s) / s^3 of fdlibm at z = s^2 <= 0.25."""
    p = z * (PS0 + z * (PS1 + z * (PS2 + z * (PS3 + z * (PS4 + z * PS5)))))
    return p / (1.0 + z * (QS1 + z * (QS2 + z * (QS3 + z * QS4))))


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def arccos(x):  # pragma: no cover - compiled
    """The arc cosine of x in [-1, 1] (the caller clamps) [rad], within 1 ulp of the C library's; no fast-math.

    fdlibm's three ranges: |x| <= 0.5 pi/2 - asin x; x > 0.5 2 asin(sqrt((1 - x) / 2)); x < -0.5
    pi - 2 asin(sqrt((1 + x) / 2)), each asin s = s + s^3 R(s^2). Without fdlibm's split of the
    square root into high and low words (1 ulp instead of < 1): 2.3 times faster than np.arccos
    in a compiled loop (5 ns against 12 on this project's AVX2 machine); 1 ulp at most from the C
    library's acos over 1.2 million points of [-1, 1], acos(1) = 0 and acos(-1) = pi exactly.
    """
    if x > 0.5:
        z = (1.0 - x) * 0.5
        s = np.sqrt(z)
        return 2.0 * (s + s * _asin_ratio(z))
    if x < -0.5:
        z = (1.0 + x) * 0.5
        s = np.sqrt(z)
        return PI - 2.0 * (s + (s * _asin_ratio(z) - PIO2_LO))
    return PIO2_HI - (x - (PIO2_LO - x * _asin_ratio(x * x)))


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH, inline="always")
def store_rotation(s, p, cr, sr, cp, sp, cy, sy):
    """R = Rz(yaw) Ry(pitch) Rx(roll) of pose p into the R segments."""
    s[(R_ + 0) * SUB + p] = cy * cp
    s[(R_ + 1) * SUB + p] = cy * sp * sr - sy * cr
    s[(R_ + 2) * SUB + p] = cy * sp * cr + sy * sr
    s[(R_ + 3) * SUB + p] = sy * cp
    s[(R_ + 4) * SUB + p] = sy * sp * sr + cy * cr
    s[(R_ + 5) * SUB + p] = sy * sp * cr - cy * sr
    s[(R_ + 6) * SUB + p] = -sp
    s[(R_ + 7) * SUB + p] = cp * sr
    s[(R_ + 8) * SUB + p] = cp * cr


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH, inline="always")
def leg_constants(legs, i):
    """Leg i's b (3), A (3), n, a, b of its stiffness and its allowed lengths lo, hi, from the table's row i."""
    c = legs[i]
    return c[C_BX], c[C_BY], c[C_BZ], c[C_AX], c[C_AY], c[C_AZ], c[C_RIG], c[C_OFF], c[C_SLOPE], c[C_LO], c[C_HI]


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH, inline="always")
def lever_arm(s, p, lx, ly, lz, ax, ay, az):
    """The lever r = R b and B - A = p + r - A at pose p (b = (lx, ly, lz) in the platform frame, A = (ax, ay, az)) [m]."""
    r00, r01, r02 = s[(R_ + 0) * SUB + p], s[(R_ + 1) * SUB + p], s[(R_ + 2) * SUB + p]
    r10, r11, r12 = s[(R_ + 3) * SUB + p], s[(R_ + 4) * SUB + p], s[(R_ + 5) * SUB + p]
    r20, r21, r22 = s[(R_ + 6) * SUB + p], s[(R_ + 7) * SUB + p], s[(R_ + 8) * SUB + p]
    bx = r00 * lx + r01 * ly + r02 * lz
    by = r10 * lx + r11 * ly + r12 * lz
    bz = r20 * lx + r21 * ly + r22 * lz
    return bx, by, bz, s[(P_ + 0) * SUB + p] + bx - ax, s[(P_ + 1) * SUB + p] + by - ay, s[(P_ + 2) * SUB + p] + bz - az


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH, inline="always")
def limb_line(s, p, lx, ly, lz, ax, ay, az, rig, off, slope, lo, hi, inv_l):
    """$'_i, k_i and the stroke flag (1.0 where L_i is outside [lo, hi]) of one limb at pose p.

    The limb's platform point is b = (lx, ly, lz) [m, platform frame] and its base
    point A = (ax, ay, az) [m]; k = rig / (off + slope L) [N/m], its components in series.
    """
    bx, by, bz, ux, uy, uz = lever_arm(s, p, lx, ly, lz, ax, ay, az)
    length = np.sqrt(ux * ux + uy * uy + uz * uz)
    outside = 1.0 if (length < lo) | (length > hi) else 0.0
    inv_length = 1.0 / length
    l0, l1, l2 = ux * inv_length, uy * inv_length, uz * inv_length
    l3 = (by * l2 - bz * l1) * inv_l
    l4 = (bz * l0 - bx * l2) * inv_l
    l5 = (bx * l1 - by * l0) * inv_l
    return l0, l1, l2, l3, l4, l5, rig / (off + slope * length), outside


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH, inline="always")
def store_line(lv, p, l0, l1, l2, l3, l4, l5, k):
    """$' and k of pose p into the seven segments of ``lv`` (kept for the forces)."""
    lv[p], lv[SUB + p], lv[2 * SUB + p] = l0, l1, l2
    lv[3 * SUB + p], lv[4 * SUB + p], lv[5 * SUB + p] = l3, l4, l5
    lv[6 * SUB + p] = k


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH, inline="always")
def accumulate(s, p, l0, l1, l2, l3, l4, l5, k):
    """K' += k $' $'^T at pose p (the 21 lower entries)."""
    k0, k1, k2, k3, k4, k5 = k * l0, k * l1, k * l2, k * l3, k * l4, k * l5
    s[(K_ + 0) * SUB + p] += k0 * l0
    s[(K_ + 1) * SUB + p] += k1 * l0
    s[(K_ + 2) * SUB + p] += k1 * l1
    s[(K_ + 3) * SUB + p] += k2 * l0
    s[(K_ + 4) * SUB + p] += k2 * l1
    s[(K_ + 5) * SUB + p] += k2 * l2
    s[(K_ + 6) * SUB + p] += k3 * l0
    s[(K_ + 7) * SUB + p] += k3 * l1
    s[(K_ + 8) * SUB + p] += k3 * l2
    s[(K_ + 9) * SUB + p] += k3 * l3
    s[(K_ + 10) * SUB + p] += k4 * l0
    s[(K_ + 11) * SUB + p] += k4 * l1
    s[(K_ + 12) * SUB + p] += k4 * l2
    s[(K_ + 13) * SUB + p] += k4 * l3
    s[(K_ + 14) * SUB + p] += k4 * l4
    s[(K_ + 15) * SUB + p] += k5 * l0
    s[(K_ + 16) * SUB + p] += k5 * l1
    s[(K_ + 17) * SUB + p] += k5 * l2
    s[(K_ + 18) * SUB + p] += k5 * l3
    s[(K_ + 19) * SUB + p] += k5 * l4
    s[(K_ + 20) * SUB + p] += k5 * l5


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH, inline="always")
def accumulate_pair(s, p, l0, l1, l2, l3, l4, l5, k, n0, n1, n2, n3, n4, n5, kn):
    """K' += k $' $'^T + kn $'' $''^T at pose p: one read-modify-write of each entry for two limbs."""
    k0, k1, k2, k3, k4, k5 = k * l0, k * l1, k * l2, k * l3, k * l4, k * l5
    j0, j1, j2, j3, j4, j5 = kn * n0, kn * n1, kn * n2, kn * n3, kn * n4, kn * n5
    s[(K_ + 0) * SUB + p] += k0 * l0 + j0 * n0
    s[(K_ + 1) * SUB + p] += k1 * l0 + j1 * n0
    s[(K_ + 2) * SUB + p] += k1 * l1 + j1 * n1
    s[(K_ + 3) * SUB + p] += k2 * l0 + j2 * n0
    s[(K_ + 4) * SUB + p] += k2 * l1 + j2 * n1
    s[(K_ + 5) * SUB + p] += k2 * l2 + j2 * n2
    s[(K_ + 6) * SUB + p] += k3 * l0 + j3 * n0
    s[(K_ + 7) * SUB + p] += k3 * l1 + j3 * n1
    s[(K_ + 8) * SUB + p] += k3 * l2 + j3 * n2
    s[(K_ + 9) * SUB + p] += k3 * l3 + j3 * n3
    s[(K_ + 10) * SUB + p] += k4 * l0 + j4 * n0
    s[(K_ + 11) * SUB + p] += k4 * l1 + j4 * n1
    s[(K_ + 12) * SUB + p] += k4 * l2 + j4 * n2
    s[(K_ + 13) * SUB + p] += k4 * l3 + j4 * n3
    s[(K_ + 14) * SUB + p] += k4 * l4 + j4 * n4
    s[(K_ + 15) * SUB + p] += k5 * l0 + j5 * n0
    s[(K_ + 16) * SUB + p] += k5 * l1 + j5 * n1
    s[(K_ + 17) * SUB + p] += k5 * l2 + j5 * n2
    s[(K_ + 18) * SUB + p] += k5 * l3 + j5 * n3
    s[(K_ + 19) * SUB + p] += k5 * l4 + j5 * n4
    s[(K_ + 20) * SUB + p] += k5 * l5 + j5 * n5


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH, inline="always")
def lower_triangle(s, seg, p):
    """The 21 lower entries (row-major) of the symmetric 6 x 6 held in segments seg..seg+20, at pose p."""
    return (
        s[(seg + 0) * SUB + p],
        s[(seg + 1) * SUB + p],
        s[(seg + 2) * SUB + p],
        s[(seg + 3) * SUB + p],
        s[(seg + 4) * SUB + p],
        s[(seg + 5) * SUB + p],
        s[(seg + 6) * SUB + p],
        s[(seg + 7) * SUB + p],
        s[(seg + 8) * SUB + p],
        s[(seg + 9) * SUB + p],
        s[(seg + 10) * SUB + p],
        s[(seg + 11) * SUB + p],
        s[(seg + 12) * SUB + p],
        s[(seg + 13) * SUB + p],
        s[(seg + 14) * SUB + p],
        s[(seg + 15) * SUB + p],
        s[(seg + 16) * SUB + p],
        s[(seg + 17) * SUB + p],
        s[(seg + 18) * SUB + p],
        s[(seg + 19) * SUB + p],
        s[(seg + 20) * SUB + p],
    )


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH, inline="always")
def inverse_factor(a):
    """M = L^-1 for the Cholesky factor L of a symmetric 6 x 6 (A = L L^T), branch-free.

    ``a`` holds A's 21 lower entries row-major; returns (bad, M's 21 lower entries
    row-major). bad: a pivot was not positive (it is replaced by 1 so that the
    arithmetic carries on). A caller that uses only ``bad`` leaves M to dead-code elimination.
    """
    a00 = a[0]
    a10, a11 = a[1], a[2]
    a20, a21, a22 = a[3], a[4], a[5]
    a30, a31, a32, a33 = a[6], a[7], a[8], a[9]
    a40, a41, a42, a43, a44 = a[10], a[11], a[12], a[13], a[14]
    a50, a51, a52, a53, a54, a55 = a[15], a[16], a[17], a[18], a[19], a[20]
    bad = False
    piv = a00
    bad = bad | (not piv > 0.0)
    g0 = 1.0 / np.sqrt(piv if piv > 0.0 else 1.0)
    l10 = a10 * g0
    l20 = a20 * g0
    l30 = a30 * g0
    l40 = a40 * g0
    l50 = a50 * g0
    piv = a11 - l10 * l10
    bad = bad | (not piv > 0.0)
    g1 = 1.0 / np.sqrt(piv if piv > 0.0 else 1.0)
    l21 = (a21 - l20 * l10) * g1
    l31 = (a31 - l30 * l10) * g1
    l41 = (a41 - l40 * l10) * g1
    l51 = (a51 - l50 * l10) * g1
    piv = a22 - l20 * l20 - l21 * l21
    bad = bad | (not piv > 0.0)
    g2 = 1.0 / np.sqrt(piv if piv > 0.0 else 1.0)
    l32 = (a32 - l30 * l20 - l31 * l21) * g2
    l42 = (a42 - l40 * l20 - l41 * l21) * g2
    l52 = (a52 - l50 * l20 - l51 * l21) * g2
    piv = a33 - l30 * l30 - l31 * l31 - l32 * l32
    bad = bad | (not piv > 0.0)
    g3 = 1.0 / np.sqrt(piv if piv > 0.0 else 1.0)
    l43 = (a43 - l40 * l30 - l41 * l31 - l42 * l32) * g3
    l53 = (a53 - l50 * l30 - l51 * l31 - l52 * l32) * g3
    piv = a44 - l40 * l40 - l41 * l41 - l42 * l42 - l43 * l43
    bad = bad | (not piv > 0.0)
    g4 = 1.0 / np.sqrt(piv if piv > 0.0 else 1.0)
    l54 = (a54 - l50 * l40 - l51 * l41 - l52 * l42 - l53 * l43) * g4
    piv = a55 - l50 * l50 - l51 * l51 - l52 * l52 - l53 * l53 - l54 * l54
    bad = bad | (not piv > 0.0)
    g5 = 1.0 / np.sqrt(piv if piv > 0.0 else 1.0)
    m10 = -(l10 * g0) * g1
    m20 = -(l20 * g0 + l21 * m10) * g2
    m30 = -(l30 * g0 + l31 * m10 + l32 * m20) * g3
    m40 = -(l40 * g0 + l41 * m10 + l42 * m20 + l43 * m30) * g4
    m50 = -(l50 * g0 + l51 * m10 + l52 * m20 + l53 * m30 + l54 * m40) * g5
    m21 = -(l21 * g1) * g2
    m31 = -(l31 * g1 + l32 * m21) * g3
    m41 = -(l41 * g1 + l42 * m21 + l43 * m31) * g4
    m51 = -(l51 * g1 + l52 * m21 + l53 * m31 + l54 * m41) * g5
    m32 = -(l32 * g2) * g3
    m42 = -(l42 * g2 + l43 * m32) * g4
    m52 = -(l52 * g2 + l53 * m32 + l54 * m42) * g5
    m43 = -(l43 * g3) * g4
    m53 = -(l53 * g3 + l54 * m43) * g5
    m54 = -(l54 * g4) * g5
    return bad, (g0, m10, g1, m20, m21, g2, m30, m31, m32, g3, m40, m41, m42, m43, g4, m50, m51, m52, m53, m54, g5)


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH, inline="always")
def inverse_trace(m):
    """tr(A^-1) = |M|_F^2 from M = L^-1's 21 lower entries (``inverse_factor``)."""
    return (
        m[0] * m[0]
        + m[1] * m[1]
        + m[3] * m[3]
        + m[6] * m[6]
        + m[10] * m[10]
        + m[15] * m[15]
        + m[2] * m[2]
        + m[4] * m[4]
        + m[7] * m[7]
        + m[11] * m[11]
        + m[16] * m[16]
        + m[5] * m[5]
        + m[8] * m[8]
        + m[12] * m[12]
        + m[17] * m[17]
        + m[9] * m[9]
        + m[13] * m[13]
        + m[18] * m[18]
        + m[14] * m[14]
        + m[19] * m[19]
        + m[20] * m[20]
    )


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH, inline="always")
def inverse_apply(m, w0, w1, w2, w3, w4, w5):
    """D = A^-1 w = M^T (M w) from M = L^-1's 21 lower entries (``inverse_factor``)."""
    g0, m10, g1, m20, m21, g2, m30, m31, m32, g3 = m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8], m[9]
    m40, m41, m42, m43, g4, m50, m51, m52, m53, m54, g5 = m[10], m[11], m[12], m[13], m[14], m[15], m[16], m[17], m[18], m[19], m[20]
    y0 = g0 * w0
    y1 = m10 * w0 + g1 * w1
    y2 = m20 * w0 + m21 * w1 + g2 * w2
    y3 = m30 * w0 + m31 * w1 + m32 * w2 + g3 * w3
    y4 = m40 * w0 + m41 * w1 + m42 * w2 + m43 * w3 + g4 * w4
    y5 = m50 * w0 + m51 * w1 + m52 * w2 + m53 * w3 + m54 * w4 + g5 * w5
    d0 = g0 * y0 + m10 * y1 + m20 * y2 + m30 * y3 + m40 * y4 + m50 * y5
    d1 = g1 * y1 + m21 * y2 + m31 * y3 + m41 * y4 + m51 * y5
    d2 = g2 * y2 + m32 * y3 + m42 * y4 + m52 * y5
    d3 = g3 * y3 + m43 * y4 + m53 * y5
    d4 = g4 * y4 + m54 * y5
    d5 = g5 * y5
    return d0, d1, d2, d3, d4, d5


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH)
def solve_block(s, w0, w1, w2, w3, w4, w5, max_condition):
    """Cholesky, bound, D', VWI and status of every pose of the sub-block (stage 4)."""
    for p in range(SUB):
        a = lower_triangle(s, K_, p)
        bad, m = inverse_factor(a)
        trace_inv = inverse_trace(m)
        trace = a[0] + a[2] + a[5] + a[9] + a[14] + a[20]
        d0, d1, d2, d3, d4, d5 = inverse_apply(m, w0, w1, w2, w3, w4, w5)
        work = w0 * d0 + w1 * d1 + w2 * d2 + w3 * d3 + w4 * d4 + w5 * d5
        bound = trace * trace_inv
        unreachable = s[U_ * SUB + p] > 0.0
        code = (
            UNREACHABLE
            if unreachable
            else (SINGULAR if bad else (OK if bound < max_condition else (SINGULAR if bound >= 36.0 * max_condition else UNDECIDED)))
        )
        solved = (code == OK) | (code == UNDECIDED)
        s[C_ * SUB + p] = np.nan if unreachable | bad else bound
        s[S_ * SUB + p] = code
        s[V_ * SUB + p] = (1.0 / work if work > 0.0 else np.inf) if solved else np.nan
        s[(D_ + 0) * SUB + p] = d0 if solved else np.nan
        s[(D_ + 1) * SUB + p] = d1 if solved else np.nan
        s[(D_ + 2) * SUB + p] = d2 if solved else np.nan
        s[(D_ + 3) * SUB + p] = d3 if solved else np.nan
        s[(D_ + 4) * SUB + p] = d4 if solved else np.nan
        s[(D_ + 5) * SUB + p] = d5 if solved else np.nan


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH)
def load_poses(s, poses, first, m):
    """Stages 1-2 for poses first..first+m-1: pose segments, R, and the K' and stroke segments zeroed."""
    for p in range(SUB):
        q = first + min(p, m - 1)
        for j in range(6):
            s[(P_ + j) * SUB + p] = poses[q, j]
    for p in range(SUB):
        sr, cr = sincos(s[(P_ + 3) * SUB + p])
        sp, cp = sincos(s[(P_ + 4) * SUB + p])
        sy, cy = sincos(s[(P_ + 5) * SUB + p])
        store_rotation(s, p, cr, sr, cp, sp, cy, sy)
    for p in range(m):
        roll, pitch, yaw = s[(P_ + 3) * SUB + p], s[(P_ + 4) * SUB + p], s[(P_ + 5) * SUB + p]
        if max(abs(roll), abs(pitch), abs(yaw)) > TRIG_RANGE:
            store_rotation(s, p, np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch), np.cos(yaw), np.sin(yaw))
    for j in range(K_ * SUB, (U_ + 1) * SUB):
        s[j] = 0.0


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH)
def store_outputs(s, ln, first, m, n_limb, inv_l, want_k, want_f, vwi, defl, kout, forces, cond, status):
    """Stage 5 for poses first..first+m-1 (after the NONFINITE check of their coordinates)."""
    l_char = 1.0 / inv_l
    for p in range(m):
        finite = True
        for j in range(6):
            finite &= abs(s[(P_ + j) * SUB + p]) <= FLOAT_MAX
        if not finite:
            s[S_ * SUB + p] = NONFINITE
    for p in range(m):
        q = first + p
        vwi[q] = s[V_ * SUB + p]
        cond[q] = s[C_ * SUB + p]
        status[q] = np.int8(s[S_ * SUB + p])
        for j in range(3):
            defl[q, j] = s[(D_ + j) * SUB + p]
            defl[q, j + 3] = s[(D_ + j + 3) * SUB + p] * inv_l
    if want_k:
        for p in range(m):
            q = first + p
            unreachable = s[U_ * SUB + p] > 0.0
            for r in range(6):
                for c in range(6):
                    e = r * (r + 1) // 2 + c if c <= r else c * (c + 1) // 2 + r
                    sc = (1.0 if r < 3 else l_char) * (1.0 if c < 3 else l_char)
                    kout[q, r, c] = np.nan if unreachable else s[(K_ + e) * SUB + p] * sc
    if want_f:
        for i in range(n_limb):
            o = 7 * i * SUB
            for p in range(m):
                t = 0.0
                for r in range(6):
                    t += ln[o + r * SUB + p] * s[(D_ + r) * SUB + p]
                forces[first + p, i] = ln[o + 6 * SUB + p] * t


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH)
def add_joint_ranges(s, lv, joints, i, angles):
    """Leg i's joint ranges for every pose of the sub-block, from its stored direction s = $'[0:3]: 1 into the stroke counter where one is left.

    The comparisons of :mod:`..joint_ranges` on the unit direction (every kernel keeps it in ``lv``): s.d0 >= cos(cone),
    s.(R d0') >= cos(cone'), and for the base joint's limits sin(low2) <= s s.a1 <= sin(high2),
    s.e > 0, tan(low1) s.e <= -s s.a2 <= tan(high1) s.e.
    """
    c = joints[i]
    d0x, d0y, d0z, cos_base = c[J_D0X], c[J_D0X + 1], c[J_D0X + 2], c[J_COS_BASE]
    dpx, dpy, dpz, cos_platform = c[J_DPX], c[J_DPX + 1], c[J_DPX + 2], c[J_COS_PLATFORM]
    sign = 1.0 if c[J_EX] * d0x + c[J_EX + 1] * d0y + c[J_EX + 2] * d0z >= 0.0 else -1.0
    a1x, a1y, a1z = sign * c[J_A1X], sign * c[J_A1X + 1], sign * c[J_A1X + 2]
    a2x, a2y, a2z = -sign * c[J_A2X], -sign * c[J_A2X + 1], -sign * c[J_A2X + 2]
    ex, ey, ez = sign * c[J_EX], sign * c[J_EX + 1], sign * c[J_EX + 2]
    s_low, s_high, t_low, t_high = c[J_SIN_LOW2], c[J_SIN_HIGH2], c[J_TAN_LOW1], c[J_TAN_HIGH1]
    if not angles:
        for p in range(SUB):
            l0, l1, l2 = lv[p], lv[SUB + p], lv[2 * SUB + p]
            rdx, rdy, rdz, _, _, _ = lever_arm(s, p, dpx, dpy, dpz, 0.0, 0.0, 0.0)  # R d0'
            bad = (l0 * d0x + l1 * d0y + l2 * d0z < cos_base) | (l0 * rdx + l1 * rdy + l2 * rdz < cos_platform)
            s[U_ * SUB + p] += 1.0 if bad else 0.0
        return
    for p in range(SUB):
        l0, l1, l2 = lv[p], lv[SUB + p], lv[2 * SUB + p]
        rdx, rdy, rdz, _, _, _ = lever_arm(s, p, dpx, dpy, dpz, 0.0, 0.0, 0.0)
        bad = (l0 * d0x + l1 * d0y + l2 * d0z < cos_base) | (l0 * rdx + l1 * rdy + l2 * rdz < cos_platform)
        turn, across, along = l0 * a1x + l1 * a1y + l2 * a1z, l0 * a2x + l1 * a2y + l2 * a2z, l0 * ex + l1 * ey + l2 * ez
        bad |= (turn < s_low) | (turn > s_high) | (along <= 0.0) | (across < t_low * along) | (across > t_high * along)
        s[U_ * SUB + p] += 1.0 if bad else 0.0
