"""The numba kernel of the natural frequencies of N poses (extra ``fast``): M_x and K phi = omega^2 M_x phi, one pass a pose.

The same model as the numpy path of :mod:`parastiff.modes.batch` (its reference), pose by
pose in scalar code:

- every leg's joint coordinates from the closed form (subproblem 2's per-limb polynomials
  of :class:`parastiff.batch.two_axis.TwoAxisSolver`, the change of length);
- the leg's joints as products of exponentials of their home screws, each body's spatial
  inertia carried by its placement, M_z the kinetic energy in the joint rates;
- the reflected mass at the platform joint: with J_B the tip's Jacobian (3 x c, c = 3 or 4
  columns) and J_B^+ = J_B^T (J_B J_B^T)^-1, h = [J_B^+, n]^T M_z [J_B^+, n] with n the null
  vector of J_B (c = 4: the generalised cross product of its rows), and M_B = h_vv - h_vy
  h_yv / h_yy, the idle freedom condensed where h_yy > 1e-12 tr(h) (the reference compares
  with h's largest eigenvalue: the two differ by at most c, far from any inertia);
- a leg with a closed form (:mod:`parastiff.modes.axisymmetric_legs`) skips its chain:
  M_B = m_t I + (m_s - m_t) u u^T + c w w^T, so G^T M_B G is m_t G^T G (summed over such legs
  first) plus rank-one terms on the lines (u; b x u) and (w; b x w);
- M_x = M_platform(R) + sum G_i^T M_B,i G_i (M_x = L L^T, Cholesky), a pose singular where
  the scaled M_x's eigenvalues spread beyond 1e12 (certainly not where tr(S M S) tr((S M S)^-1)
  < 1e12, which bounds their ratio; else by Householder and QL), and omega^2 the eigenvalues
  of L^-1 K L^-T (Householder and QL; the smallest alone by Laguerre's iteration for f1,
  started from the last pose's where Sturm's count finds that below the spectrum).

Limits: the legs of :func:`parastiff.modes.batch.frequencies_many` with three or four
joint-rate columns (every two-force leg of the built-in models); others take the numpy path.
"""

from __future__ import annotations

import numba
import numpy as np

from .compiled_indices import BLOCK, PARALLEL_FROM, squared_ql, tridiagonal_eigenvalues, tridiagonal_lowest, tridiagonalize
from .compiled_lanes import LANES, lane_workspace, reduce_lanes, take_lane
from .numba_backend import launch_guard

JOINT_COLUMNS = 21
"""A joint's row of the chain table: revolute flag, axis (3), point (3), source, mass, centre (3), inertia (9)."""

MAX_JOINTS = 4
"""Joint-rate columns of a leg the kernel takes (a virtual stretch counts as one)."""

INERTIA_TOLERANCE = 1e-12
"""As :data:`parastiff.modes.mass_matrix.INERTIA_TOLERANCE`."""


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _unit_pair(x, y):  # pragma: no cover - compiled
    """(cos t, sin t) of t = atan2(y, x) without the trigonometry: (1, 0) at the origin, as atan2(0, 0) = 0."""
    r = np.sqrt(x * x + y * y)
    if r == 0.0:
        return 1.0, 0.0
    return x / r, y / r


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _leg_angles(q, projections, polynomial, gamma_factor, home_branch, trig):  # pragma: no cover - compiled
    """The cosines and sines of (t1, t2) turning the leg's home direction onto the unit ``q`` into ``trig`` (2 x 2: row = angle).

    As TwoAxisSolver.solve_per_limb for one limb; each angle is atan2 of two numbers, so its
    cosine and sine are those numbers over their norm (no atan2, sin or cos but where the two
    branches are compared).
    """
    x = projections[0, 0] * q[0] + projections[0, 1] * q[1] + projections[0, 2] * q[2]
    y = projections[1, 0] * q[0] + projections[1, 1] * q[1] + projections[1, 2] * q[2]
    z = projections[2, 0] * q[0] + projections[2, 1] * q[1] + projections[2, 2] * q[2]
    u = projections[3, 0] * q[0] + projections[3, 1] * q[1] + projections[3, 2] * q[2]
    f0, f1, f2, f3, f4, f5, f6, f7 = 1.0, x, y, z, u, x * x, x * y, x * z

    def row(m, r):  # one row of a per-limb polynomial on the features
        return (
            m[r, 0] * f0 + m[r, 1] * f1 + m[r, 2] * f2 + m[r, 3] * f3
            + m[r, 4] * f4 + m[r, 5] * f5 + m[r, 6] * f6 + m[r, 7] * f7
        )  # fmt: skip

    v0, v1, v2, v3, v4 = row(polynomial, 0), row(polynomial, 1), row(polynomial, 2), row(polynomial, 3), row(polynomial, 4)
    g0, g1, g2, g3 = row(gamma_factor, 0), row(gamma_factor, 1), row(gamma_factor, 2), row(gamma_factor, 3)
    gamma = np.sqrt(max(v4, 0.0))
    g = gamma * home_branch
    if z * home_branch < 0.0:  # the branch nearer the home pose (the smaller pair of angles)
        a1 = np.arctan2(v1 + gamma * g1, v0 + gamma * g0)
        a2 = np.arctan2(v3 + gamma * g3, v2 + gamma * g2)
        b1 = np.arctan2(v1 - gamma * g1, v0 - gamma * g0)
        b2 = np.arctan2(v3 - gamma * g3, v2 - gamma * g2)
        g = -gamma if b1 * b1 + b2 * b2 < a1 * a1 + a2 * a2 else gamma
    trig[0, 0], trig[0, 1] = _unit_pair(v0 + g * g0, v1 + g * g1)
    trig[1, 0], trig[1, 1] = _unit_pair(v2 + g * g2, v3 + g * g3)


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _massive(chains):  # pragma: no cover - compiled
    """Which joints of which legs move a body with mass or inertia (n x :data:`MAX_JOINTS`)."""
    out = np.zeros(chains.shape[:2], dtype=np.bool_)
    for leg in range(chains.shape[0]):
        for k in range(chains.shape[1]):
            out[leg, k] = chains[leg, k, 8] != 0.0
            for q in range(12, JOINT_COLUMNS):
                out[leg, k] = out[leg, k] or chains[leg, k, q] != 0.0
    return out


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _scratch():  # pragma: no cover - compiled
    """The work arrays of :func:`_reflected_mass`, made once per call of the kernel."""
    three, four = (3, 3), (MAX_JOINTS, 3)
    return (
        np.empty(three), np.empty((MAX_JOINTS, 4)), np.empty(3), np.empty(four), np.empty(four),
        np.empty((3, MAX_JOINTS)), np.empty((3, MAX_JOINTS)), np.empty((3, MAX_JOINTS)), np.empty((MAX_JOINTS, MAX_JOINTS)),
        np.empty(three), np.empty(three), np.empty(3), np.empty(three), np.empty((MAX_JOINTS, 4)), np.empty((4, 4)),
    )  # fmt: skip


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _reflected_mass(chains, massive, leg, joints, virtual, trig, stretch, tip, axis, out, scratch):  # pragma: no cover - compiled
    """M_B (3 x 3) of one leg at one pose into ``out``: its kinetic energy with the idle freedom condensed.

    ``trig``: cos and sin of the closed form's two angles (:func:`_leg_angles`), ``stretch``
    the change of length [m], ``massive`` which joints' bodies have mass (:func:`_massive`),
    ``scratch``: :func:`_scratch`.
    """
    columns = joints + (1 if virtual else 0)
    rot, m_basis, shift, w_cols, v_cols, j_omega, j_tip, j_v, m_z, body, tmp, centre, jj_inv, basis, h = scratch
    for i in range(3):  # every column below is written before it is read: only the identity and M_z start set
        shift[i] = 0.0
        for j in range(3):
            rot[i, j] = 0.0
    for a in range(columns):
        for b in range(columns):
            m_z[a, b] = 0.0
    rot[0, 0], rot[1, 1], rot[2, 2] = 1.0, 1.0, 1.0
    for k in range(joints):
        source = int(chains[leg, k, 7])
        ax, ay, az = chains[leg, k, 1], chains[leg, k, 2], chains[leg, k, 3]
        if chains[leg, k, 0] > 0.5:  # revolute
            for i in range(3):
                w_cols[k, i] = rot[i, 0] * ax + rot[i, 1] * ay + rot[i, 2] * az
                v_cols[k, i] = rot[i, 0] * chains[leg, k, 4] + rot[i, 1] * chains[leg, k, 5] + rot[i, 2] * chains[leg, k, 6] + shift[i]
            if source <= 1:
                c, s = trig[source, 0], trig[source, 1]
            elif source == 2:
                c, s = np.cos(stretch), np.sin(stretch)
            else:
                c, s = 1.0, 0.0
            if s != 0.0 or c != 1.0:  # exp([a]x t) = c I + s [a]x + (1 - c) a a^T (at t = 0 the identity: nothing moves)
                v = 1.0 - c
                t00, t01, t02 = c + v * ax * ax, v * ax * ay - s * az, v * ax * az + s * ay
                t10, t11, t12 = v * ay * ax + s * az, c + v * ay * ay, v * ay * az - s * ax
                t20, t21, t22 = v * az * ax - s * ay, v * az * ay + s * ax, c + v * az * az
                px, py, pz = chains[leg, k, 4], chains[leg, k, 5], chains[leg, k, 6]
                for i in range(3):
                    r0, r1, r2 = rot[i, 0], rot[i, 1], rot[i, 2]
                    n0 = r0 * t00 + r1 * t10 + r2 * t20
                    n1 = r0 * t01 + r1 * t11 + r2 * t21
                    n2 = r0 * t02 + r1 * t12 + r2 * t22
                    shift[i] += (r0 * px + r1 * py + r2 * pz) - (n0 * px + n1 * py + n2 * pz)
                    rot[i, 0], rot[i, 1], rot[i, 2] = n0, n1, n2
            rx, ry, rz = tip[0] - v_cols[k, 0], tip[1] - v_cols[k, 1], tip[2] - v_cols[k, 2]
            wx, wy, wz = w_cols[k, 0], w_cols[k, 1], w_cols[k, 2]
            j_omega[0, k], j_omega[1, k], j_omega[2, k] = wx, wy, wz
            j_tip[0, k], j_tip[1, k], j_tip[2, k] = wy * rz - wz * ry, wz * rx - wx * rz, wx * ry - wy * rx
        else:
            for i in range(3):
                u = rot[i, 0] * ax + rot[i, 1] * ay + rot[i, 2] * az
                w_cols[k, i] = 0.0
                j_omega[i, k] = 0.0
                v_cols[k, i] = u
                shift[i] += u * (0.0 if source == 3 else stretch if source == 2 else np.arctan2(trig[source, 1], trig[source, 0]))
                j_tip[i, k] = u
        if not massive[leg, k]:  # a massless body adds nothing to M_z
            continue
        for i in range(3):
            centre[i] = rot[i, 0] * chains[leg, k, 9] + rot[i, 1] * chains[leg, k, 10] + rot[i, 2] * chains[leg, k, 11] + shift[i]
        for c in range(k + 1):
            if chains[leg, c, 0] > 0.5:
                rx, ry, rz = centre[0] - v_cols[c, 0], centre[1] - v_cols[c, 1], centre[2] - v_cols[c, 2]
                wx, wy, wz = w_cols[c, 0], w_cols[c, 1], w_cols[c, 2]
                j_v[0, c], j_v[1, c], j_v[2, c] = wy * rz - wz * ry, wz * rx - wx * rz, wx * ry - wy * rx
            else:
                j_v[0, c], j_v[1, c], j_v[2, c] = v_cols[c, 0], v_cols[c, 1], v_cols[c, 2]
        for c in range(k + 1, MAX_JOINTS):
            j_v[0, c], j_v[1, c], j_v[2, c] = 0.0, 0.0, 0.0
        for i in range(3):  # body = rot I rot^T
            for j in range(3):
                tmp[i, j] = rot[i, 0] * chains[leg, k, 12 + j] + rot[i, 1] * chains[leg, k, 15 + j] + rot[i, 2] * chains[leg, k, 18 + j]
        for i in range(3):
            for j in range(3):
                body[i, j] = tmp[i, 0] * rot[j, 0] + tmp[i, 1] * rot[j, 1] + tmp[i, 2] * rot[j, 2]
        mass = chains[leg, k, 8]
        for b in range(k + 1):
            for i in range(3):  # body w_b
                centre[i] = body[i, 0] * j_omega[0, b] + body[i, 1] * j_omega[1, b] + body[i, 2] * j_omega[2, b]
            for a in range(b + 1):
                linear = j_v[0, a] * j_v[0, b] + j_v[1, a] * j_v[1, b] + j_v[2, a] * j_v[2, b]
                angular = j_omega[0, a] * centre[0] + j_omega[1, a] * centre[1] + j_omega[2, a] * centre[2]
                m_z[a, b] += mass * linear + angular
                if a != b:
                    m_z[b, a] = m_z[a, b]
    if virtual:
        j_tip[0, joints], j_tip[1, joints], j_tip[2, joints] = axis[0], axis[1], axis[2]
    # particular solution J^+ = J^T (J J^T)^-1 (columns x 3) and, for four columns, the null vector
    s00, s01, s02, s11, s12, s22 = 0.0, 0.0, 0.0, 0.0, 0.0, 0.0  # J J^T, then its inverse (adjugate over determinant)
    for c in range(columns):
        x0, x1, x2 = j_tip[0, c], j_tip[1, c], j_tip[2, c]
        s00 += x0 * x0
        s01 += x0 * x1
        s02 += x0 * x2
        s11 += x1 * x1
        s12 += x1 * x2
        s22 += x2 * x2
    c00, c01, c02 = s11 * s22 - s12 * s12, s12 * s02 - s01 * s22, s01 * s12 - s11 * s02
    inv = 1.0 / (s00 * c00 + s01 * c01 + s02 * c02)
    c11, c12, c22 = s00 * s22 - s02 * s02, s02 * s01 - s00 * s12, s00 * s11 - s01 * s01
    jj_inv[0, 0], jj_inv[0, 1], jj_inv[0, 2] = c00 * inv, c01 * inv, c02 * inv
    jj_inv[1, 0], jj_inv[1, 1], jj_inv[1, 2] = c01 * inv, c11 * inv, c12 * inv
    jj_inv[2, 0], jj_inv[2, 1], jj_inv[2, 2] = c02 * inv, c12 * inv, c22 * inv
    for c in range(columns):
        for j in range(3):
            basis[c, j] = j_tip[0, c] * jj_inv[0, j] + j_tip[1, c] * jj_inv[1, j] + j_tip[2, c] * jj_inv[2, j]
    n_basis = 3
    if columns == 4:
        n_basis = 4
        norm = 0.0
        for c in range(4):
            a0 = 1 if c == 0 else 0  # the three columns other than c
            a1 = 2 if c <= 1 else 1
            a2 = 3 if c <= 2 else 2
            minor = (
                j_tip[0, a0] * (j_tip[1, a1] * j_tip[2, a2] - j_tip[1, a2] * j_tip[2, a1])
                - j_tip[0, a1] * (j_tip[1, a0] * j_tip[2, a2] - j_tip[1, a2] * j_tip[2, a0])
                + j_tip[0, a2] * (j_tip[1, a0] * j_tip[2, a1] - j_tip[1, a1] * j_tip[2, a0])
            )
            basis[c, 3] = minor if c % 2 == 0 else -minor
            norm += basis[c, 3] * basis[c, 3]
        norm = 1.0 / np.sqrt(norm)
        for c in range(4):
            basis[c, 3] *= norm
    for c in range(columns):  # M_z basis, then h = basis^T (M_z basis)
        for b in range(n_basis):
            total = 0.0
            for d in range(columns):
                total += m_z[c, d] * basis[d, b]
            m_basis[c, b] = total
    for a in range(n_basis):  # h is symmetric: its upper triangle, mirrored
        for b in range(a, n_basis):
            total = 0.0
            for c in range(columns):
                total += basis[c, a] * m_basis[c, b]
            h[a, b] = total
            h[b, a] = total
    for i in range(3):
        for j in range(3):
            out[i, j] = h[i, j]
    if n_basis == 4:
        trace = h[0, 0] + h[1, 1] + h[2, 2] + h[3, 3]
        if h[3, 3] > INERTIA_TOLERANCE * max(abs(trace), 1e-300):
            for i in range(3):
                scaled = h[i, 3] / h[3, 3]
                for j in range(3):
                    out[i, j] -= scaled * h[j, 3]


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _add_line(total, weight, u0, u1, u2, bx, by, bz):  # pragma: no cover - compiled
    """``total`` += weight l l^T, l = (u; b x u) the line of direction u through the platform point b (6 x 6, both triangles)."""
    line = (u0, u1, u2, by * u2 - bz * u1, bz * u0 - bx * u2, bx * u1 - by * u0)
    for i in range(6):
        scaled = weight * line[i]
        for j in range(6):
            total[i, j] += scaled * line[j]


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _add_closed_leg(row, axis, length, stretch, bx, by, bz, spread, total):  # pragma: no cover - compiled
    """G^T M_B G of a leg with a closed form (its ``row`` of :func:`parastiff.modes.axisymmetric_legs.closed_form_table`), G = [I, -[b]x].

    ``axis``: the unit leg direction u, ``length`` L [m], ``stretch`` L - L_home [m], (``bx``,
    ``by``, ``bz``) = b the platform joint from the reference point [m]. With M_B = m_t I +
    (m_s - m_t) u u^T + c w w^T (w = a1 x u, c = I_a (a1 . u)^2 / (L^2 |w|^4) for a Cardan
    joint, else 0), G^T M_B G = m_t G^T G + (m_s - m_t) l_u l_u^T + c l_w l_w^T with l_v = (v; b x v):
    the rank-one terms go into ``total``, m_t's sums (m_t, m_t b, m_t b b^T) into ``spread``
    (10) for :func:`_add_spread`.
    """
    transverse = (row[2] + stretch * (row[3] + stretch * row[4])) / (length * length)
    spread[0] += transverse
    spread[1] += transverse * bx
    spread[2] += transverse * by
    spread[3] += transverse * bz
    spread[4] += transverse * bx * bx
    spread[5] += transverse * bx * by
    spread[6] += transverse * bx * bz
    spread[7] += transverse * by * by
    spread[8] += transverse * by * bz
    spread[9] += transverse * bz * bz
    ux, uy, uz = axis[0], axis[1], axis[2]
    _add_line(total, row[1] - transverse, ux, uy, uz, bx, by, bz)
    if row[5] != 0.0:
        a1x, a1y, a1z = row[6], row[7], row[8]
        wx, wy, wz = a1y * uz - a1z * uy, a1z * ux - a1x * uz, a1x * uy - a1y * ux
        along = a1x * ux + a1y * uy + a1z * uz
        across = wx * wx + wy * wy + wz * wz
        _add_line(total, row[5] * along * along / (length * length * across * across), wx, wy, wz, bx, by, bz)


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _add_spread(spread, total):  # pragma: no cover - compiled
    """``total`` += sum m_t G^T G = [[m I, -[h]x], [[h]x, tr(S) I - S]] from ``spread`` = (m, h = sum m_t b, S = sum m_t b b^T) of :func:`_add_closed_leg`."""
    m, hx, hy, hz = spread[0], spread[1], spread[2], spread[3]
    sxx, sxy, sxz, syy, syz, szz = spread[4], spread[5], spread[6], spread[7], spread[8], spread[9]
    skew = ((0.0, -hz, hy), (hz, 0.0, -hx), (-hy, hx, 0.0))  # [h]x
    moment = ((syy + szz, -sxy, -sxz), (-sxy, sxx + szz, -syz), (-sxz, -syz, sxx + syy))  # tr(S) I - S
    for i in range(3):
        total[i, i] += m
        for j in range(3):
            total[i, 3 + j] -= skew[i][j]
            total[3 + i, j] += skew[i][j]
            total[3 + i, 3 + j] += moment[i][j]


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _platform_mass(roll, pitch, yaw, platform_mass, platform_first, platform_second, r, total):  # pragma: no cover - compiled
    """The platform's spatial inertia about P at the pose's rotation into ``total`` (6 x 6, overwritten) and R = Rz Ry Rx into ``r``.

    ``platform_mass`` [kg], ``platform_first`` its first moment (3, platform frame) [kg m],
    ``platform_second`` its second moment about P (3 x 3, platform frame) [kg m^2].
    """
    cr, sr, cp, sp, cy, sy = np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch), np.cos(yaw), np.sin(yaw)
    r[0, 0], r[0, 1], r[0, 2] = cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr
    r[1, 0], r[1, 1], r[1, 2] = sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr
    r[2, 0], r[2, 1], r[2, 2] = -sp, cp * sr, cp * cr
    hx = r[0, 0] * platform_first[0] + r[0, 1] * platform_first[1] + r[0, 2] * platform_first[2]
    hy = r[1, 0] * platform_first[0] + r[1, 1] * platform_first[1] + r[1, 2] * platform_first[2]
    hz = r[2, 0] * platform_first[0] + r[2, 1] * platform_first[1] + r[2, 2] * platform_first[2]
    for i in range(6):
        for j in range(6):
            total[i, j] = 0.0
    for i in range(3):
        total[i, i] = platform_mass
    total[0, 4], total[0, 5], total[1, 3], total[1, 5], total[2, 3], total[2, 4] = hz, -hy, -hz, hx, hy, -hx  # -[h]x
    total[4, 0], total[5, 0], total[3, 1], total[5, 1], total[3, 2], total[4, 2] = hz, -hy, -hz, hx, hy, -hx  # [h]x
    for i in range(3):
        for j in range(3):
            value = 0.0
            for k in range(3):
                for m in range(3):
                    value += r[i, k] * platform_second[k, m] * r[j, m]
            total[3 + i, 3 + j] = value


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _add_reflected_mass(m_b, bx, by, bz, total):  # pragma: no cover - compiled
    """``total`` += G^T M_B G, G = [I, -[b]x], of a leg's reflected mass ``m_b`` (3 x 3) at the platform point b = (``bx``, ``by``, ``bz``) [m]."""
    skew = ((0.0, -bz, by), (bz, 0.0, -bx), (-by, bx, 0.0))
    for i in range(3):
        for j in range(3):
            mb_skew = m_b[i, 0] * skew[0][j] + m_b[i, 1] * skew[1][j] + m_b[i, 2] * skew[2][j]  # M_B [b]x
            skew_mb = skew[i][0] * m_b[0, j] + skew[i][1] * m_b[1, j] + skew[i][2] * m_b[2, j]  # [b]x M_B
            total[i, j] += m_b[i, j]
            total[i, 3 + j] -= mb_skew
            total[3 + i, j] += skew_mb
    for i in range(3):
        for j in range(3):
            value = 0.0
            for k in range(3):
                value += skew[i][k] * (m_b[k, 0] * skew[0][j] + m_b[k, 1] * skew[1][j] + m_b[k, 2] * skew[2][j])
            total[3 + i, 3 + j] -= value


@numba.njit(cache=True, nogil=True, error_model="numpy")
def frequency_rows(
    poses, stiffness, base_points, local_points, home_lengths, projections, polynomial, gamma_factor, home_branch,
    chains, joint_counts, virtual, closed, platform_mass, platform_first, platform_second, length, lowest_only, omega_squared, masses, singular, start, stop,
):  # pragma: no cover - compiled  # fmt: skip
    """Rows ``start:stop``: M_x into ``masses``, omega^2 (ascending) into ``omega_squared``, True into ``singular`` where M_x is.

    ``lowest_only``: the smallest omega^2 alone, into the first column, by Laguerre's iteration
    (:func:`.compiled_indices.tridiagonal_lowest`, warm-started from the last pose's within a
    block; all six by QL where it does not converge), and no M_x into ``masses`` (it may hold no
    rows).
    """
    n_limb = base_points.shape[0]
    r = np.empty((3, 3))
    m_b = np.empty((3, 3))
    spread = np.empty(10)
    total = np.empty((6, 6))
    mass_x = np.empty((6, 6))
    scaled = np.empty((6, 6))
    lower = np.zeros((6, 6))
    inv_lower = np.zeros((6, 6))
    a = np.empty((6, 6))
    tmp = np.empty((6, 6))
    eig = np.empty(6)
    work = np.empty(6)
    trig = np.empty((2, 2))
    massive = _massive(chains)
    tip = np.empty(3)
    axis = np.empty(3)
    scratch = _scratch()
    s = np.array([1.0, 1.0, 1.0, 1.0 / length, 1.0 / length, 1.0 / length])
    guess = np.nan  # the last pose's smallest omega^2 (Laguerre's warm start)
    reduction = lane_workspace()  # eight poses' matrices, reduced together
    matrices = reduction[0]
    saved = np.empty((LANES, 6, 6))  # each lane's A, for a lane the lanes' reduction leaves to the scalar one
    ready = np.zeros(LANES, dtype=np.bool_)
    for group in range(start, stop, LANES):  # A of LANES poses, reduced together, then each pose's eigenvalues
        count = min(LANES, stop - group)
        for lane in range(LANES):
            ready[lane] = False
        for lane in range(count):
            p = group + lane
            _platform_mass(poses[p, 3], poses[p, 4], poses[p, 5], platform_mass, platform_first, platform_second, r, total)
            spread[:] = 0.0  # sums of m_t, m_t b (3) and m_t b b^T (6) over the legs with a closed form
            for leg in range(n_limb):
                for i in range(3):
                    tip[i] = poses[p, i] + r[i, 0] * local_points[leg, 0] + r[i, 1] * local_points[leg, 1] + r[i, 2] * local_points[leg, 2]
                    axis[i] = tip[i] - base_points[leg, i]
                size = np.sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2])
                for i in range(3):
                    axis[i] /= size
                stretch = size - home_lengths[leg]
                bx, by, bz = tip[0] - poses[p, 0], tip[1] - poses[p, 1], tip[2] - poses[p, 2]
                if closed[leg, 0] > 0.5:
                    _add_closed_leg(closed[leg], axis, size, stretch, bx, by, bz, spread, total)
                    continue
                _leg_angles(axis, projections[leg], polynomial[leg], gamma_factor[leg], home_branch[leg], trig)
                _reflected_mass(chains, massive, leg, joint_counts[leg], virtual[leg], trig, stretch, tip, axis, m_b, scratch)
                _add_reflected_mass(m_b, bx, by, bz, total)
            _add_spread(spread, total)
            for i in range(6):
                for j in range(6):
                    mass_x[i, j] = 0.5 * (total[i, j] + total[j, i])
            if not lowest_only:
                for i in range(6):
                    for j in range(6):
                        masses[p, i, j] = mass_x[i, j]
            singular[p] = True
            positive = True  # Cholesky M = L L^T (a failure: M is not positive definite, so singular)
            for j in range(6):
                d = mass_x[j, j]
                for k in range(j):
                    d -= lower[j, k] * lower[j, k]
                if not d > 0.0:
                    positive = False
                    break
                lower[j, j] = np.sqrt(d)
                for i in range(j + 1, 6):
                    v = mass_x[i, j]
                    for k in range(j):
                        v -= lower[i, k] * lower[j, k]
                    lower[i, j] = v / lower[j, j]
            if not positive:
                continue
            for j in range(6):  # L^-1 by forward substitution
                for i in range(6):
                    inv_lower[i, j] = 0.0
                inv_lower[j, j] = 1.0 / lower[j, j]
                for i in range(j + 1, 6):
                    v = 0.0
                    for k in range(j, i):
                        v -= lower[i, k] * inv_lower[k, j]
                    inv_lower[i, j] = v / lower[i, i]
            # regular where the scaled M's eigenvalues spread less than 1e12: certain where
            # 1 / tr((S M S)^-1) <= lambda_min and lambda_max <= tr(S M S) already keep it, else decided by the eigenvalues
            trace, inverse_trace = 0.0, 0.0
            for i in range(6):
                trace += mass_x[i, i] * s[i] * s[i]
                column = 0.0
                for row in range(i, 6):
                    column += inv_lower[row, i] * inv_lower[row, i]  # (M^-1)_ii = sum_r (L^-1)_ri^2
                inverse_trace += column / (s[i] * s[i])
            if not 1.0 > INERTIA_TOLERANCE * trace * inverse_trace:
                for i in range(6):
                    for j in range(6):
                        scaled[i, j] = mass_x[i, j] * s[i] * s[j]
                if not tridiagonal_eigenvalues(scaled, eig, work) or not eig[0] > INERTIA_TOLERANCE * eig[5]:
                    continue
            for i in range(6):  # K_sym into scaled (free from here on)
                for j in range(i + 1):
                    v = 0.5 * (stiffness[p, i, j] + stiffness[p, j, i])
                    scaled[i, j] = v
                    scaled[j, i] = v
            for i in range(6):  # A = L^-1 K_sym L^-T (L^-1 lower triangular; A symmetric: its lower triangle, mirrored)
                for j in range(6):
                    v = 0.0
                    for k in range(i + 1):
                        v += inv_lower[i, k] * scaled[k, j]
                    tmp[i, j] = v
            for i in range(6):
                for j in range(i + 1):
                    v = 0.0
                    for k in range(j + 1):
                        v += tmp[i, k] * inv_lower[j, k]
                    a[i, j] = v
                    a[j, i] = v
            for i in range(6):
                for j in range(6):
                    matrices[i, j, lane] = a[i, j]
                    saved[lane, i, j] = a[i, j]
            ready[lane] = True
        reduce_lanes(reduction, ready)
        for lane in range(count):
            p = group + lane
            if p % BLOCK == 0:  # the warm start restarts where a parallel block does: the serial path gives the same rows
                guess = np.nan
            if not ready[lane]:
                continue
            if not take_lane(reduction, lane, eig, work):  # a zero row: the scalar reduction, which skips it
                for i in range(6):
                    for j in range(6):
                        a[i, j] = saved[lane, i, j]
                tridiagonalize(a, eig, work)
            if lowest_only:
                converged, lowest = tridiagonal_lowest(eig, work, guess)
                guess = lowest if converged else np.nan
                if converged:
                    singular[p] = False
                    omega_squared[p, 0] = lowest
                    continue
            if not squared_ql(eig, work):
                continue
            singular[p] = False
            for i in range(6):
                omega_squared[p, i] = eig[i]


@numba.njit(cache=True, nogil=True, error_model="numpy")
def frequencies_serial(
    poses, stiffness, base_points, local_points, home_lengths, projections, polynomial, gamma_factor, home_branch, chains, joint_counts, virtual, closed, platform_mass, platform_first, platform_second, length, lowest_only, omega_squared, masses, singular,
):  # pragma: no cover - compiled  # fmt: skip
    """:func:`frequency_rows` of every pose on the calling thread."""
    frequency_rows(
        poses, stiffness, base_points, local_points, home_lengths, projections, polynomial, gamma_factor, home_branch, chains, joint_counts, virtual, closed, platform_mass, platform_first, platform_second, length, lowest_only, omega_squared, masses, singular, 0, poses.shape[0],
    )  # fmt: skip


@numba.njit(cache=True, nogil=True, parallel=True, error_model="numpy")
def frequencies_parallel(
    poses, stiffness, base_points, local_points, home_lengths, projections, polynomial, gamma_factor, home_branch, chains, joint_counts, virtual, closed, platform_mass, platform_first, platform_second, length, lowest_only, omega_squared, masses, singular,
):  # pragma: no cover - compiled  # fmt: skip
    """:func:`frequency_rows`, blocks of :data:`BLOCK` poses spread over numba's threads."""
    n = poses.shape[0]
    for b in numba.prange((n + BLOCK - 1) // BLOCK):
        frequency_rows(
            poses, stiffness, base_points, local_points, home_lengths, projections, polynomial, gamma_factor, home_branch, chains, joint_counts, virtual, closed, platform_mass, platform_first, platform_second, length, lowest_only, omega_squared, masses, singular, b * BLOCK, min(n, (b + 1) * BLOCK),
        )  # fmt: skip


def frequencies(
    inputs: tuple[np.ndarray | float, ...], n_pose: int, lowest_only: bool = False
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """omega^2 (N x 6 [rad^2/s^2], ascending; NaN where singular), M_x (N x 6 x 6) and the singular mask of ``n_pose`` poses.

    ``lowest_only``: the first column alone (the others NaN but where Laguerre's iteration did
    not converge and QL gave all six), and no M_x (an empty stack: 288 bytes a pose less to
    allocate and write).

    ``inputs``: poses, K, base points, the legs' points in the platform frame, home lengths,
    the two-axis solver's projections, polynomial, gamma factor and home branch, the chain
    table (n x :data:`MAX_JOINTS` x :data:`JOINT_COLUMNS`), joint counts, virtual-stretch
    flags, the legs' closed forms (n x 9, :mod:`parastiff.modes.axisymmetric_legs`; a row
    of zeros takes the leg by its chain), platform mass, first moment (3) and second moment about P (3 x 3, platform
    frame), characteristic length (:func:`parastiff.modes.batch.frequencies_many` builds them).
    """
    omega_squared = np.full((n_pose, 6), np.nan)
    masses = np.empty((0 if lowest_only else n_pose, 6, 6))
    singular = np.zeros(n_pose, dtype=np.bool_)
    args = (*inputs, bool(lowest_only), omega_squared, masses, singular)
    if n_pose >= PARALLEL_FROM:
        with launch_guard():
            frequencies_parallel(*args)
    else:
        frequencies_serial(*args)
    return omega_squared, masses, singular
