"""Householder's reduction of :data:`LANES` symmetric 6 x 6 matrices at once (extra ``fast``): the same operations as :func:`.compiled_indices.tridiagonalize`, lane by lane.

The matrices are stored lane-last (6 x 6 x :data:`LANES`), so that every step of the reduction is
one loop over the lanes that the compiler turns into SIMD instructions: 0.20 us a matrix against
0.33 for the scalar reduction one matrix after another, on this project's 2-core AVX2 machine
(2000 random matrices). Every lane's numbers are the scalar reduction's bit for bit (the same
IEEE operations in the same order, no fast-math), but where a row to be reduced is zero: the
scalar code skips that step, the lanes divide by zero. Such a lane is reported ``degenerate``
and its caller reduces it again by :func:`.compiled_indices.tridiagonalize`.
"""

from __future__ import annotations

import numba
import numpy as np

LANES = 8
"""Matrices reduced at once (eight doubles: one AVX-512 register, two AVX2 ones); divides :data:`.compiled_indices.BLOCK`."""


@numba.njit(cache=True, nogil=True, error_model="numpy")
def tridiagonalize_lanes(a, d, e, h, scale, f, g, hh, degenerate):  # pragma: no cover - compiled
    """The 6 x 6 x :data:`LANES` ``a`` (overwritten; lane l is the symmetric a[:, :, l]) to tridiagonal form: d (6 x LANES) its diagonals, e their squared off-diagonals (e[5] = 0).

    Lane by lane Numerical Recipes' tred2 (eigenvalues only) as :func:`.compiled_indices.tridiagonalize`;
    ``h``, ``scale``, ``f``, ``g``, ``hh``: LANES workspaces; ``degenerate[l]`` True where lane l
    met a zero row (its d and e are then not the reduction's).
    """
    n = a.shape[0]
    for lane in range(LANES):
        degenerate[lane] = False
    for i in range(n - 1, 0, -1):
        last = i - 1
        if last > 0:
            for lane in range(LANES):
                scale[lane] = 0.0
                h[lane] = 0.0
            for k in range(last + 1):
                for lane in range(LANES):
                    scale[lane] += abs(a[i, k, lane])
            for lane in range(LANES):
                if scale[lane] == 0.0:
                    degenerate[lane] = True
            for k in range(last + 1):
                for lane in range(LANES):
                    a[i, k, lane] /= scale[lane]
                    h[lane] += a[i, k, lane] * a[i, k, lane]
            for lane in range(LANES):
                ff = a[i, last, lane]
                root = np.sqrt(h[lane])
                gg = -root if ff >= 0.0 else root
                e[i, lane] = scale[lane] * gg
                h[lane] -= ff * gg
                a[i, last, lane] = ff - gg
                f[lane] = 0.0
            for j in range(last + 1):
                for lane in range(LANES):
                    g[lane] = 0.0
                for k in range(j + 1):
                    for lane in range(LANES):
                        g[lane] += a[j, k, lane] * a[i, k, lane]
                for k in range(j + 1, last + 1):
                    for lane in range(LANES):
                        g[lane] += a[k, j, lane] * a[i, k, lane]
                for lane in range(LANES):
                    e[j, lane] = g[lane] / h[lane]
                    f[lane] += e[j, lane] * a[i, j, lane]
            for lane in range(LANES):
                hh[lane] = f[lane] / (h[lane] + h[lane])
            for j in range(last + 1):
                for lane in range(LANES):
                    ff = a[i, j, lane]
                    gg = e[j, lane] - hh[lane] * ff
                    e[j, lane] = gg
                    f[lane] = ff
                    g[lane] = gg
                for k in range(j + 1):
                    for lane in range(LANES):
                        a[j, k, lane] -= f[lane] * e[k, lane] + g[lane] * a[i, k, lane]
        else:
            for lane in range(LANES):
                e[i, lane] = a[i, last, lane]
    for i in range(n):
        for lane in range(LANES):
            d[i, lane] = a[i, i, lane]
    for i in range(1, n):
        for lane in range(LANES):
            e[i - 1, lane] = e[i, lane] * e[i, lane]
    for lane in range(LANES):
        e[n - 1, lane] = 0.0


@numba.njit(cache=True, nogil=True, error_model="numpy")
def lane_workspace():  # pragma: no cover - compiled
    """The arrays of :func:`reduce_lanes`: the matrices a (6 x 6 x LANES, a pose's matrix into a[:, :, lane]), d, e (6 x LANES), five LANES workspaces and the degenerate flags."""
    return (
        np.empty((6, 6, LANES)), np.empty((6, LANES)), np.empty((6, LANES)),
        np.empty(LANES), np.empty(LANES), np.empty(LANES), np.empty(LANES), np.empty(LANES), np.empty(LANES, dtype=np.bool_),
    )  # fmt: skip


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def reduce_lanes(work, ready):  # pragma: no cover - compiled
    """:func:`tridiagonalize_lanes` of the matrices in ``work`` (:func:`lane_workspace`); a lane not ``ready`` (no pose's matrix) reduces the identity."""
    a = work[0]
    for lane in range(LANES):
        if not ready[lane]:
            for i in range(6):
                for j in range(6):
                    a[i, j, lane] = 1.0 if i == j else 0.0
    tridiagonalize_lanes(*work)


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def take_lane(work, lane, d, e):  # pragma: no cover - compiled
    """Lane ``lane``'s diagonal and squared off-diagonal after :func:`reduce_lanes` into ``d`` and ``e`` (6); False where the lane is degenerate (the caller reduces it by the scalar code)."""
    if work[8][lane]:
        return False
    for i in range(6):
        d[i] = work[1][i, lane]
        e[i] = work[2][i, lane]
    return True
