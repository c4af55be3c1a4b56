"""Numba-compiled kernels behind :mod:`parastiff.batch.kernel_numba` (imported only when numba is installed)."""

from __future__ import annotations

import numba
import numpy as np

from .status import OK, SINGULAR, UNDECIDED, UNREACHABLE

BLOCK = 512
"""Poses per scratch block: the parallel loop runs over blocks of this size."""

FAST_MATH = {"contract", "arcp", "reassoc", "nsz"}
"""LLVM fast-math flags: fused multiply-add, reciprocals and reassociation allowed;
NaN and infinity semantics kept (the status logic tests for NaN)."""


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH)
def _body(  # type: ignore[no-untyped-def]
    poses, base, local, rigidity, lo, hi, inv_l, w_scaled, max_condition,
    want_k, want_f, vwi, defl, kout, forces, cond, status, start, stop,
):
    """Evaluate poses start..stop-1 into the output arrays (see kernel_numba's docstring)."""
    n_limb = base.shape[0]
    a = np.empty((6, 6))
    chol = np.empty((6, 6))
    inv = np.empty((6, 6))
    line = np.empty((n_limb, 6))
    k_limb = np.empty(n_limb)
    y = np.empty(6)
    d = np.empty(6)
    rdiag = np.empty(6)
    for q in range(start, stop):
        roll, pitch, yaw = poses[q, 3], poses[q, 4], poses[q, 5]
        cr, sr = np.cos(roll), np.sin(roll)
        cp, sp = np.cos(pitch), np.sin(pitch)
        cy, sy = np.cos(yaw), np.sin(yaw)
        r00, r01, r02 = cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr
        r10, r11, r12 = sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr
        r20, r21, r22 = -sp, cp * sr, cp * cr
        px, py, pz = poses[q, 0], poses[q, 1], poses[q, 2]
        for i in range(6):
            for j in range(6):
                a[i, j] = 0.0
        state = OK
        for i in range(n_limb):
            bx = r00 * local[i, 0] + r01 * local[i, 1] + r02 * local[i, 2]
            by = r10 * local[i, 0] + r11 * local[i, 1] + r12 * local[i, 2]
            bz = r20 * local[i, 0] + r21 * local[i, 1] + r22 * local[i, 2]
            ux, uy, uz = px + bx - base[i, 0], py + by - base[i, 1], pz + bz - base[i, 2]
            length = np.sqrt(ux * ux + uy * uy + uz * uz)
            if length < lo[i] or length > hi[i]:
                state = UNREACHABLE
            inv_length = 1.0 / length
            ux, uy, uz = ux * inv_length, uy * inv_length, uz * inv_length
            line[i, 0], line[i, 1], line[i, 2] = ux, uy, uz
            line[i, 3] = (by * uz - bz * uy) * inv_l
            line[i, 4] = (bz * ux - bx * uz) * inv_l
            line[i, 5] = (bx * uy - by * ux) * inv_l
            k = rigidity[i] * inv_length
            k_limb[i] = k
            for r in range(6):
                kr = k * line[i, r]
                for c in range(r + 1):
                    a[r, c] += kr * line[i, c]
        for r in range(6):
            for c in range(r):
                a[c, r] = a[r, c]
        if want_k:
            for r in range(6):
                for c in range(6):
                    sc = (1.0 if r < 3 else 1.0 / inv_l) * (1.0 if c < 3 else 1.0 / inv_l)
                    kout[q, r, c] = np.nan if state == UNREACHABLE else a[r, c] * sc
        if state == OK:
            for j in range(6):
                s = a[j, j]
                for k in range(j):
                    s -= chol[j, k] * chol[j, k]
                if not s > 0.0:
                    state = SINGULAR
                    break
                chol[j, j] = np.sqrt(s)
                rdiag[j] = 1.0 / chol[j, j]
                for i in range(j + 1, 6):
                    t = a[i, j]
                    for k in range(j):
                        t -= chol[i, k] * chol[j, k]
                    chol[i, j] = t * rdiag[j]
        if state == OK:
            trace = a[0, 0] + a[1, 1] + a[2, 2] + a[3, 3] + a[4, 4] + a[5, 5]
            trace_inv = 0.0
            for c in range(6):
                for i in range(c, 6):
                    t = 1.0 if i == c else 0.0
                    for k in range(c, i):
                        t -= chol[i, k] * inv[k, c]
                    inv[i, c] = t * rdiag[i]
                    trace_inv += inv[i, c] * inv[i, c]
            bound = trace * trace_inv
            cond[q] = bound
            if not bound < max_condition:
                state = SINGULAR if bound >= 36.0 * max_condition else UNDECIDED
        else:
            cond[q] = np.nan
        status[q] = state
        if state != OK and state != UNDECIDED:
            vwi[q] = np.nan
            for r in range(6):
                defl[q, r] = np.nan
            if want_f:
                for i in range(n_limb):
                    forces[q, i] = np.nan
            continue
        for i in range(6):
            t = w_scaled[i]
            for k in range(i):
                t -= chol[i, k] * y[k]
            y[i] = t * rdiag[i]
        for i in range(5, -1, -1):
            t = y[i]
            for k in range(i + 1, 6):
                t -= chol[k, i] * d[k]
            d[i] = t * rdiag[i]
        work = 0.0
        for i in range(6):
            work += w_scaled[i] * d[i]
            defl[q, i] = d[i] if i < 3 else d[i] * inv_l
        vwi[q] = 1.0 / work if work > 0.0 else np.inf
        if want_f:
            for i in range(n_limb):
                t = 0.0
                for r in range(6):
                    t += line[i, r] * d[r]
                forces[q, i] = k_limb[i] * t


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH)
def serial(  # type: ignore[no-untyped-def]
    poses, base, local, rigidity, lo, hi, inv_l, w_scaled, max_condition,
    want_k, want_f, vwi, defl, kout, forces, cond, status,
):
    """Evaluate every pose on the calling thread."""
    _body(
        poses, base, local, rigidity, lo, hi, inv_l, w_scaled, max_condition,
        want_k, want_f, vwi, defl, kout, forces, cond, status, 0, poses.shape[0],
    )


@numba.njit(cache=True, nogil=True, parallel=True, error_model="numpy", fastmath=FAST_MATH)
def parallel(  # type: ignore[no-untyped-def]
    poses, base, local, rigidity, lo, hi, inv_l, w_scaled, max_condition,
    want_k, want_f, vwi, defl, kout, forces, cond, status,
):
    """Evaluate every pose, blocks of BLOCK poses spread over numba's threads."""
    n = poses.shape[0]
    blocks = (n + BLOCK - 1) // BLOCK
    for b in numba.prange(blocks):
        stop = min(n, (b + 1) * BLOCK)
        _body(
            poses, base, local, rigidity, lo, hi, inv_l, w_scaled, max_condition,
            want_k, want_f, vwi, defl, kout, forces, cond, status, b * BLOCK, stop,
        )
