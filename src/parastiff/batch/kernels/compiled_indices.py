"""The numba kernels of the design and map indices (extra ``fast``): every index of K, and of the legs' lines, in one pass a pose.

- :func:`stiffness_table`: from K of every pose (N x 6 x 6 [SI]) the columns of
  :data:`STIFFNESS_COLUMNS`: the eigenvalues of K_tt and K_rr (ascending, cyclic Jacobi
  to convergence: each to its own relative precision), their ratios, the condition number
  of S K S (S scaling rotations by the characteristic length; Householder and QL) and the directional stiffness 1 / (K^-1)_jj (Gauss-Jordan
  with partial pivoting); a row of NaN where K holds a NaN or is singular.
- :func:`leg_table`: from the legs' joint centres and N poses, every leg's length |A_i B_i|
  [m], every joint's deflection from its neutral axis [rad] (the leg's direction at home in
  the frame of the body the joint sits on) and the smallest distance between two legs'
  segments of the listed pairs [m].

The numpy versions (:mod:`parastiff.workspace.map_indices`) are the reference; the tests
compare the two to rounding. No fast-math: the iterations stop on exact tests.
"""

from __future__ import annotations

import numba
import numpy as np

from .numba_backend import launch_guard

STIFFNESS_COLUMNS = 15
"""eig K_tt (3), eig K_rr (3), cond K_tt, cond K_rr, cond S K S, stiffness along x, y, z, rx, ry, rz."""

EPS = 2.220446049250313e-16
"""The float64 machine epsilon (numpy.finfo(float).eps)."""

BLOCK = 128
"""Poses per task of the parallel loops (a pose costs ~3 us: a task ~0.4 ms)."""

PARALLEL_FROM = 4 * BLOCK
"""Poses from which the kernels spread blocks over numba's threads."""

JACOBI_SWEEPS = 60
"""A bound on the cyclic Jacobi sweeps (a symmetric 6 x 6 converges in fewer than ten)."""


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _sort(values):  # pragma: no cover - compiled
    """Sort a short array in place, ascending (insertion)."""
    for i in range(1, values.shape[0]):
        v = values[i]
        j = i - 1
        while j >= 0 and values[j] > v:
            values[j + 1] = values[j]
            j -= 1
        values[j + 1] = v


@numba.njit(cache=True, nogil=True, error_model="numpy")
def symmetric_eigenvalues(a, out):  # pragma: no cover - compiled
    """The eigenvalues of the symmetric n x n ``a`` (overwritten) into ``out``, ascending (cyclic Jacobi)."""
    n = a.shape[0]
    for _ in range(JACOBI_SWEEPS):
        off = 0.0
        for i in range(n):
            for j in range(i + 1, n):
                off += abs(a[i, j])
        if off == 0.0:
            break
        for p in range(n - 1):
            for q in range(p + 1, n):
                apq = a[p, q]
                g = 100.0 * abs(apq)
                if abs(a[p, p]) + g == abs(a[p, p]) and abs(a[q, q]) + g == abs(a[q, q]):
                    a[p, q] = 0.0  # below the rounding of both diagonal entries: the classic exact stop
                    a[q, p] = 0.0
                    continue
                theta = (a[q, q] - a[p, p]) / (2.0 * apq)
                t = 1.0 / (abs(theta) + np.sqrt(theta * theta + 1.0))
                if theta < 0.0:
                    t = -t
                c = 1.0 / np.sqrt(t * t + 1.0)
                s = t * c
                for k in range(n):  # columns p, q
                    akp, akq = a[k, p], a[k, q]
                    a[k, p] = c * akp - s * akq
                    a[k, q] = s * akp + c * akq
                for k in range(n):  # rows p, q
                    apk, aqk = a[p, k], a[q, k]
                    a[p, k] = c * apk - s * aqk
                    a[q, k] = s * apk + c * aqk
                a[p, q] = 0.0
                a[q, p] = 0.0
    for i in range(n):
        out[i] = a[i, i]
    _sort(out)


@numba.njit(cache=True, nogil=True, error_model="numpy")
def tridiagonal_eigenvalues(a, d, e):  # pragma: no cover - compiled
    """The eigenvalues of the symmetric n x n ``a`` (overwritten) into ``d``, ascending; ``e`` an n workspace.

    Householder reduction to tridiagonal form, then the implicit QL iteration (eigenvalues
    only; Numerical Recipes' tred2 and tqli), each off-diagonal entry deflated once it is
    below the rounding of its two diagonal neighbours. Absolute error ~ eps |a|: for a
    condition number, not for a small eigenvalue wanted to full relative precision.
    Returns False if an eigenvalue took more than :data:`JACOBI_SWEEPS` iterations.
    """
    n = a.shape[0]
    for i in range(n - 1, 0, -1):
        last = i - 1
        h = 0.0
        if last > 0:
            scale = 0.0
            for k in range(last + 1):
                scale += abs(a[i, k])
            if scale == 0.0:
                e[i] = a[i, last]
            else:
                for k in range(last + 1):
                    a[i, k] /= scale
                    h += a[i, k] * a[i, k]
                f = a[i, last]
                g = -np.sqrt(h) if f >= 0.0 else np.sqrt(h)
                e[i] = scale * g
                h -= f * g
                a[i, last] = f - g
                f = 0.0
                for j in range(last + 1):
                    g = 0.0
                    for k in range(j + 1):
                        g += a[j, k] * a[i, k]
                    for k in range(j + 1, last + 1):
                        g += a[k, j] * a[i, k]
                    e[j] = g / h
                    f += e[j] * a[i, j]
                hh = f / (h + h)
                for j in range(last + 1):
                    f = a[i, j]
                    g = e[j] - hh * f
                    e[j] = g
                    for k in range(j + 1):
                        a[j, k] -= f * e[k] + g * a[i, k]
        else:
            e[i] = a[i, last]
    for i in range(n):
        d[i] = a[i, i]
    for i in range(1, n):
        e[i - 1] = e[i]
    e[n - 1] = 0.0
    eps = EPS
    for low in range(n):
        iterations = 0
        while True:
            m = low
            while m < n - 1:
                if abs(e[m]) <= eps * (abs(d[m]) + abs(d[m + 1])):
                    break
                m += 1
            if m == low:
                break
            iterations += 1
            if iterations > JACOBI_SWEEPS:
                return False
            g = (d[low + 1] - d[low]) / (2.0 * e[low])
            r = np.sqrt(g * g + 1.0)
            g = d[m] - d[low] + e[low] / (g + (r if g >= 0.0 else -r))
            s, c, p = 1.0, 1.0, 0.0
            i = m - 1
            deflated = False
            while i >= low:
                f = s * e[i]
                b = c * e[i]
                r = np.sqrt(f * f + g * g)
                e[i + 1] = r
                if r == 0.0:
                    d[i + 1] -= p
                    e[m] = 0.0
                    deflated = True
                    break
                s = f / r
                c = g / r
                g = d[i + 1] - p
                r = (d[i] - g) * s + 2.0 * c * b
                p = s * r
                d[i + 1] = g + p
                g = c * r - b
                i -= 1
            if deflated:
                continue
            d[low] -= p
            e[low] = g
            e[m] = 0.0
    _sort(d)
    return True


@numba.njit(cache=True, nogil=True, error_model="numpy")
def inverse_diagonal(k, m, out):  # pragma: no cover - compiled
    """The diagonal of the inverse of the 6 x 6 ``k`` (Gauss-Jordan, partial pivoting; ``m`` a 6 x 12 workspace) into ``out``; False if singular."""
    n = 6
    for i in range(n):
        for j in range(n):
            m[i, j] = k[i, j]
            m[i, n + j] = 1.0 if i == j else 0.0
    for col in range(n):
        pivot = col
        for r in range(col + 1, n):
            if abs(m[r, col]) > abs(m[pivot, col]):
                pivot = r
        if m[pivot, col] == 0.0:
            return False
        if pivot != col:
            for j in range(2 * n):
                m[col, j], m[pivot, j] = m[pivot, j], m[col, j]
        inv = 1.0 / m[col, col]
        for j in range(2 * n):
            m[col, j] *= inv
        for r in range(n):
            if r != col and m[r, col] != 0.0:
                f = m[r, col]
                for j in range(2 * n):
                    m[r, j] -= f * m[col, j]
    for i in range(n):
        out[i] = m[i, n + i]
    return True


@numba.njit(cache=True, nogil=True, error_model="numpy")
def stiffness_rows(k, length, out, start, stop):  # pragma: no cover - compiled
    """Rows ``start:stop`` of :func:`stiffness_table` into ``out``."""
    block = np.empty((3, 3))
    whole = np.empty((6, 6))
    eig3 = np.empty(3)
    eig6 = np.empty(6)
    diag = np.empty(6)
    work = np.empty((6, 12))
    work6 = np.empty(6)
    s = np.array([1.0, 1.0, 1.0, 1.0 / length, 1.0 / length, 1.0 / length])
    for p in range(start, stop):
        for c in range(STIFFNESS_COLUMNS):
            out[p, c] = np.nan
        finite = True
        for i in range(6):
            for j in range(6):
                if not np.isfinite(k[p, i, j]):
                    finite = False
        if not finite:
            continue
        for b in range(2):
            for i in range(3):
                for j in range(3):
                    block[i, j] = k[p, 3 * b + i, 3 * b + j]
            symmetric_eigenvalues(block, eig3)
            for i in range(3):
                out[p, 3 * b + i] = eig3[i]
            out[p, 6 + b] = eig3[2] / eig3[0]
        for i in range(6):
            for j in range(6):
                whole[i, j] = k[p, i, j] * s[i] * s[j]
        if tridiagonal_eigenvalues(whole, eig6, work6):
            largest, smallest = 0.0, np.inf
            for i in range(6):
                largest = max(largest, abs(eig6[i]))
                smallest = min(smallest, abs(eig6[i]))
            out[p, 8] = largest / smallest
        if inverse_diagonal(k[p], work, diag):
            for i in range(6):
                out[p, 9 + i] = 1.0 / diag[i]


@numba.njit(cache=True, nogil=True, error_model="numpy")
def stiffness_serial(k, length, out):  # pragma: no cover - compiled
    """:func:`stiffness_rows` of every pose on the calling thread."""
    stiffness_rows(k, length, out, 0, k.shape[0])


@numba.njit(cache=True, nogil=True, parallel=True, error_model="numpy")
def stiffness_parallel(k, length, out):  # pragma: no cover - compiled
    """:func:`stiffness_rows`, blocks of :data:`BLOCK` poses spread over numba's threads."""
    n = k.shape[0]
    for b in numba.prange((n + BLOCK - 1) // BLOCK):
        stiffness_rows(k, length, out, b * BLOCK, min(n, (b + 1) * BLOCK))


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _rotation(roll, pitch, yaw, r):  # pragma: no cover - compiled
    """R = Rz(yaw) Ry(pitch) Rx(roll) into ``r`` (as :func:`.rotations.rpy_matrices`)."""
    cr, sr = np.cos(roll), np.sin(roll)
    cp, sp = np.cos(pitch), np.sin(pitch)
    cy, sy = np.cos(yaw), np.sin(yaw)
    r[0, 0] = cy * cp
    r[0, 1] = cy * sp * sr - sy * cr
    r[0, 2] = cy * sp * cr + sy * sr
    r[1, 0] = sy * cp
    r[1, 1] = sy * sp * sr + cy * cr
    r[1, 2] = sy * sp * cr - cy * sr
    r[2, 0] = -sp
    r[2, 1] = cp * sr
    r[2, 2] = cp * cr


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _segment_distance(p0, p1, q0, q1):  # pragma: no cover - compiled
    """The distance between segments p0 p1 and q0 q1 (as :func:`parastiff.workspace.map_indices.segment_distances`)."""
    u = (p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2])
    v = (q1[0] - q0[0], q1[1] - q0[1], q1[2] - q0[2])
    w = (p0[0] - q0[0], p0[1] - q0[1], p0[2] - q0[2])
    a = u[0] * u[0] + u[1] * u[1] + u[2] * u[2]
    b = u[0] * v[0] + u[1] * v[1] + u[2] * v[2]
    c = v[0] * v[0] + v[1] * v[1] + v[2] * v[2]
    d = u[0] * w[0] + u[1] * w[1] + u[2] * w[2]
    e = v[0] * w[0] + v[1] * w[1] + v[2] * w[2]
    denominator = a * c - b * b
    s = (b * e - c * d) / denominator if denominator > 1e-14 * a * c else 0.0
    s = min(max(s, 0.0), 1.0)
    t = min(max((b * s + e) / c, 0.0), 1.0)
    s = min(max((b * t - d) / a, 0.0), 1.0)
    g0 = w[0] + s * u[0] - t * v[0]
    g1 = w[1] + s * u[1] - t * v[1]
    g2 = w[2] + s * u[2] - t * v[2]
    return np.sqrt(g0 * g0 + g1 * g1 + g2 * g2)


@numba.njit(cache=True, nogil=True, error_model="numpy")
def leg_rows(base_points, platform_points, home_pose, poses, pairs, lengths, angles, clearance, start, stop):  # pragma: no cover - compiled
    """Rows ``start:stop`` of :func:`leg_table` into ``lengths``, ``angles`` and ``clearance``."""
    n = base_points.shape[0]
    r = np.empty((3, 3))
    r0 = np.empty((3, 3))
    _rotation(home_pose[3], home_pose[4], home_pose[5], r0)
    d0 = np.empty((n, 3))  # every leg's direction at home, base axes
    local0 = np.empty((n, 3))  # and in the platform frame at home
    for i in range(n):
        norm = 0.0
        for a in range(3):
            tip = home_pose[a] + r0[a, 0] * platform_points[i, 0] + r0[a, 1] * platform_points[i, 1] + r0[a, 2] * platform_points[i, 2]
            d0[i, a] = tip - base_points[i, a]
            norm += d0[i, a] * d0[i, a]
        norm = np.sqrt(norm)
        for a in range(3):
            d0[i, a] /= norm
        for a in range(3):
            local0[i, a] = d0[i, 0] * r0[0, a] + d0[i, 1] * r0[1, a] + d0[i, 2] * r0[2, a]
    tips = np.empty((n, 3))
    for p in range(start, stop):
        _rotation(poses[p, 3], poses[p, 4], poses[p, 5], r)
        for i in range(n):
            for a in range(3):
                tips[i, a] = (
                    poses[p, a] + r[a, 0] * platform_points[i, 0] + r[a, 1] * platform_points[i, 1] + r[a, 2] * platform_points[i, 2]
                )
            dx, dy, dz = tips[i, 0] - base_points[i, 0], tips[i, 1] - base_points[i, 1], tips[i, 2] - base_points[i, 2]
            length = np.sqrt(dx * dx + dy * dy + dz * dz)
            lengths[p, i] = length
            dx, dy, dz = dx / length, dy / length, dz / length
            cos_base = dx * d0[i, 0] + dy * d0[i, 1] + dz * d0[i, 2]
            lx = dx * r[0, 0] + dy * r[1, 0] + dz * r[2, 0]
            ly = dx * r[0, 1] + dy * r[1, 1] + dz * r[2, 1]
            lz = dx * r[0, 2] + dy * r[1, 2] + dz * r[2, 2]
            cos_platform = lx * local0[i, 0] + ly * local0[i, 1] + lz * local0[i, 2]
            angles[p, i] = np.arccos(min(max(cos_base, -1.0), 1.0))
            angles[p, n + i] = np.arccos(min(max(cos_platform, -1.0), 1.0))
        clearance[p] = np.inf
        for k in range(pairs.shape[0]):
            i, j = pairs[k, 0], pairs[k, 1]
            gap = _segment_distance(base_points[i], tips[i], base_points[j], tips[j])
            if gap < clearance[p]:
                clearance[p] = gap


@numba.njit(cache=True, nogil=True, error_model="numpy")
def legs_serial(base_points, platform_points, home_pose, poses, pairs, lengths, angles, clearance):  # pragma: no cover - compiled
    """:func:`leg_rows` of every pose on the calling thread."""
    leg_rows(base_points, platform_points, home_pose, poses, pairs, lengths, angles, clearance, 0, poses.shape[0])


@numba.njit(cache=True, nogil=True, parallel=True, error_model="numpy")
def legs_parallel(base_points, platform_points, home_pose, poses, pairs, lengths, angles, clearance):  # pragma: no cover - compiled
    """:func:`leg_rows`, blocks of :data:`BLOCK` poses spread over numba's threads."""
    n = poses.shape[0]
    for b in numba.prange((n + BLOCK - 1) // BLOCK):
        leg_rows(base_points, platform_points, home_pose, poses, pairs, lengths, angles, clearance, b * BLOCK, min(n, (b + 1) * BLOCK))


def stiffness_table(k: np.ndarray, length: float) -> np.ndarray:
    """The :data:`STIFFNESS_COLUMNS` indices of every K (N x 6 x 6 [SI]) [SI]; ``length`` the characteristic length [m]."""
    k = np.ascontiguousarray(k, dtype=np.float64)
    out = np.empty((k.shape[0], STIFFNESS_COLUMNS))
    if k.shape[0] >= PARALLEL_FROM:
        with launch_guard():
            stiffness_parallel(k, float(length), out)
    else:
        stiffness_serial(k, float(length), out)
    return out


def leg_table(
    base_points: np.ndarray, platform_points: np.ndarray, home_pose: np.ndarray, poses: np.ndarray, pairs: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Leg lengths (N x n [m]), joint deflections (N x 2n [rad]: base joints, then platform joints), clearance (N [m]) of the legs ``pairs``."""
    arrays = [np.ascontiguousarray(a, dtype=np.float64) for a in (base_points, platform_points, home_pose, poses)]
    n_pose, n = arrays[3].shape[0], arrays[0].shape[0]
    lengths, angles, clearance = np.empty((n_pose, n)), np.empty((n_pose, 2 * n)), np.empty(n_pose)
    pairs = np.ascontiguousarray(pairs, dtype=np.intp).reshape(-1, 2)
    if n_pose >= PARALLEL_FROM:
        with launch_guard():
            legs_parallel(*arrays, pairs, lengths, angles, clearance)  # type: ignore[call-arg]  # numba's dispatcher
    else:
        legs_serial(*arrays, pairs, lengths, angles, clearance)  # type: ignore[call-arg]
    return lengths, angles, clearance
