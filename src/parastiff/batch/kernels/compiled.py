"""The numba kernel of two-force legs (extra ``fast``): the stages of :mod:`.primitives` over every pose.

Called by :func:`~.numba_backend.evaluate_numba` with the legs' table of
:mod:`.layout` (n x ``N_LEG``); ``serial`` runs on the calling thread, ``parallel``
spreads blocks of :data:`~.primitives.BLOCK` poses over numba's threads; both run
the one body :func:`evaluate_range`.
"""

from __future__ import annotations

import numba
import numpy as np

from .primitives import (
    BLOCK,
    FAST_MATH,
    N_SEG,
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
def add_limb(s, lv, legs, i, inv_l):
    """Leg i for every pose of the sub-block: K' += k $' $'^T, the stroke counter, and $' and k into ``lv``'s seven segments."""
    lx, ly, lz, ax, ay, az, rig, off, slope, lo, hi = leg_constants(legs, i)
    for p in range(SUB):
        l0, l1, l2, l3, l4, l5, k, outside = limb_line(s, p, lx, ly, lz, ax, ay, az, rig, off, slope, lo, hi, inv_l)
        s[U_ * SUB + p] += outside
        accumulate(s, p, l0, l1, l2, l3, l4, l5, k)
        store_line(lv, p, l0, l1, l2, l3, l4, l5, k)


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH)
def add_limb_pair(s, lv, legs, i, inv_l, store):
    """Legs i and i + 1 in one pass: half the read-modify-writes of the K' segments.

    With ``store``, $' and k of both go into ``lv`` (fourteen segments, leg i's first).
    """
    lx, ly, lz, ax, ay, az, rig, off, slope, lo, hi = leg_constants(legs, i)
    mx, my, mz, bx, by, bz, rig2, off2, slope2, lo2, hi2 = leg_constants(legs, i + 1)
    if not store:  # a loop of its own: a test inside it would keep LLVM from vectorising across poses
        for p in range(SUB):
            l0, l1, l2, l3, l4, l5, k, outside = limb_line(s, p, lx, ly, lz, ax, ay, az, rig, off, slope, lo, hi, inv_l)
            n0, n1, n2, n3, n4, n5, kn, outside2 = limb_line(s, p, mx, my, mz, bx, by, bz, rig2, off2, slope2, lo2, hi2, inv_l)
            s[U_ * SUB + p] += outside + outside2
            accumulate_pair(s, p, l0, l1, l2, l3, l4, l5, k, n0, n1, n2, n3, n4, n5, kn)
        return
    for p in range(SUB):
        l0, l1, l2, l3, l4, l5, k, outside = limb_line(s, p, lx, ly, lz, ax, ay, az, rig, off, slope, lo, hi, inv_l)
        n0, n1, n2, n3, n4, n5, kn, outside2 = limb_line(s, p, mx, my, mz, bx, by, bz, rig2, off2, slope2, lo2, hi2, inv_l)
        s[U_ * SUB + p] += outside + outside2
        accumulate_pair(s, p, l0, l1, l2, l3, l4, l5, k, n0, n1, n2, n3, n4, n5, kn)
        store_line(lv, p, l0, l1, l2, l3, l4, l5, k)
        store_line(lv, 7 * SUB + p, n0, n1, n2, n3, n4, n5, kn)


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FAST_MATH)
def evaluate_range(
    poses, legs, inv_l, w_scaled, max_condition, want_k, want_f, vwi, defl, kout, forces, cond, status, joints, ranges, start, stop
):  # fmt: skip
    """Evaluate poses start..stop-1 into the output arrays (see numba_backend's docstring).

    ``ranges``: 0 no joint ranges, 1 cones, 2 cones and the base joints' limits (``joints``:
    the table of :func:`..joint_ranges.joint_table`); a pose outside is unreachable.
    """
    n_limb = legs.shape[0]
    keep = want_f or ranges > 0  # the lines of every limb are kept for the forces or the joint ranges
    s = np.empty(N_SEG * SUB)
    ln = np.empty(7 * (n_limb if keep else 1) * SUB)  # $' and k per limb (only the current limb's when not kept)
    w0, w1, w2, w3, w4, w5 = w_scaled[0], w_scaled[1], w_scaled[2], w_scaled[3], w_scaled[4], w_scaled[5]
    for first in range(start, stop, SUB):
        m = min(SUB, stop - first)
        load_poses(s, poses, first, m)
        for i in range(0, n_limb - 1, 2):
            add_limb_pair(s, ln[7 * i * SUB : (7 * i + 14) * SUB], legs, i, inv_l, keep)  # not written when not kept
        if n_limb % 2 == 1:  # the last limb alone
            o = 7 * (n_limb - 1) * SUB if keep else 0
            add_limb(s, ln[o : o + 7 * SUB], legs, n_limb - 1, inv_l)
        if ranges > 0:
            for i in range(n_limb):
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
