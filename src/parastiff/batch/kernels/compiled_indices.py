"""The numba kernels of the design and map indices (extra ``fast``): every index of K, and of the legs' lines, in one pass a pose.

- :func:`stiffness_table`: from K of every pose (N x 6 x 6 [SI]) the columns of
  :data:`STIFFNESS_COLUMNS`: the eigenvalues of K_tt and K_rr (ascending, cyclic Jacobi
  to convergence: each to its own relative precision), their ratios, the condition number
  of S K S (S scaling rotations by the characteristic length; Householder, eight poses at a time in SIMD lanes (:mod:`.compiled_lanes`), then its extreme eigenvalues by Laguerre's iteration from the last pose's (:data:`WARM_MARGIN`), QL where K is not positive definite) and the directional stiffness 1 / (K^-1)_jj (Cholesky,
  Gauss-Jordan with partial pivoting where K is not positive definite); a row of NaN where K holds a NaN or is singular.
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

from .compiled_lanes import LANES, lane_workspace, reduce_lanes, take_lane
from .numba_backend import launch_guard
from .primitives import arccos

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


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _jacobi_rotation(app, aqq, apq, arp, arq):  # pragma: no cover - compiled
    """One Jacobi rotation zeroing a_pq of a symmetric 3 x 3 (r the third index): new (a_pp, a_qq, a_pq, a_rp, a_rq).

    Numerical Recipes' update (a_pp - t a_pq, a_qq + t a_pq; a_rp, a_rq by tau = s / (1 + c));
    an a_pq below the rounding of both diagonal entries is set to zero without rotating (the
    classic exact stop).
    """
    g = 100.0 * abs(apq)
    if abs(app) + g == abs(app) and abs(aqq) + g == abs(aqq):
        return app, aqq, 0.0, arp, arq
    theta = (aqq - app) / (2.0 * apq)
    t = 1.0 / (abs(theta) + np.sqrt(theta * theta + 1.0))
    if theta < 0.0:
        t = -t
    c = 1.0 / np.sqrt(t * t + 1.0)
    s = t * c
    tau = s / (1.0 + c)
    return app - t * apq, aqq + t * apq, 0.0, arp - s * (arq + tau * arp), arq + s * (arp - tau * arq)


@numba.njit(cache=True, nogil=True, error_model="numpy")
def symmetric_eigenvalues(a, out):  # pragma: no cover - compiled
    """The eigenvalues of the symmetric 3 x 3 ``a`` (read, upper triangle) into ``out``, ascending (cyclic Jacobi).

    The six entries are kept in registers; sweeps of the three rotations until every
    off-diagonal entry is zero (each to its own relative precision, :func:`_jacobi_rotation`).
    """
    a00, a01, a02, a11, a12, a22 = a[0, 0], a[0, 1], a[0, 2], a[1, 1], a[1, 2], a[2, 2]
    for _ in range(JACOBI_SWEEPS):
        if a01 == 0.0 and a02 == 0.0 and a12 == 0.0:
            break
        a00, a11, a01, a02, a12 = _jacobi_rotation(a00, a11, a01, a02, a12)
        a00, a22, a02, a01, a12 = _jacobi_rotation(a00, a22, a02, a01, a12)
        a11, a22, a12, a01, a02 = _jacobi_rotation(a11, a22, a12, a01, a02)
    out[0], out[1], out[2] = a00, a11, a22
    _sort(out)


@numba.njit(cache=True, nogil=True, error_model="numpy")
def block_eigenvalues(k, out):  # pragma: no cover - compiled
    """The eigenvalues of K_tt and of K_rr (the diagonal 3 x 3 blocks of the 6 x 6 ``k``) into ``out`` (6: each block's ascending).

    :func:`symmetric_eigenvalues` of both blocks with their rotations interleaved: the two
    chains of square roots and divisions are independent, so the processor overlaps them.
    A block that has converged rotates no more (a zero a_pq is a rotation's exact no-op), so
    each block's numbers are those of its own Jacobi run.
    """
    a00, a01, a02, a11, a12, a22 = k[0, 0], k[0, 1], k[0, 2], k[1, 1], k[1, 2], k[2, 2]
    b00, b01, b02, b11, b12, b22 = k[3, 3], k[3, 4], k[3, 5], k[4, 4], k[4, 5], k[5, 5]
    for _ in range(JACOBI_SWEEPS):
        if a01 == 0.0 and a02 == 0.0 and a12 == 0.0 and b01 == 0.0 and b02 == 0.0 and b12 == 0.0:
            break
        a00, a11, a01, a02, a12 = _jacobi_rotation(a00, a11, a01, a02, a12)
        b00, b11, b01, b02, b12 = _jacobi_rotation(b00, b11, b01, b02, b12)
        a00, a22, a02, a01, a12 = _jacobi_rotation(a00, a22, a02, a01, a12)
        b00, b22, b02, b01, b12 = _jacobi_rotation(b00, b22, b02, b01, b12)
        a11, a22, a12, a01, a02 = _jacobi_rotation(a11, a22, a12, a01, a02)
        b11, b22, b12, b01, b02 = _jacobi_rotation(b11, b22, b12, b01, b02)
    out[0], out[1], out[2] = a00, a11, a22
    out[3], out[4], out[5] = b00, b11, b22
    _sort(out[:3])
    _sort(out[3:])


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _eigenvalues2(a, b, c):  # pragma: no cover - compiled
    """The eigenvalues of [[a, b], [b, c]] (LAPACK's dlae2: the larger in size first, the other from the determinant)."""
    sm, df, tb = a + c, abs(a - c), abs(b + b)
    larger, smaller = (a, c) if abs(a) > abs(c) else (c, a)
    if df > tb:
        rt = df * np.sqrt(1.0 + (tb / df) ** 2)
    elif df < tb:
        rt = tb * np.sqrt(1.0 + (df / tb) ** 2)
    else:
        rt = tb * np.sqrt(2.0)
    if sm == 0.0:
        return 0.5 * rt, -0.5 * rt
    rt1 = 0.5 * (sm - rt) if sm < 0.0 else 0.5 * (sm + rt)
    return rt1, (larger / rt1) * smaller - (b / rt1) * b


@numba.njit(cache=True, nogil=True, error_model="numpy")
def tridiagonal_eigenvalues(a, d, e):  # pragma: no cover - compiled
    """The eigenvalues of the symmetric n x n ``a`` (overwritten) into ``d``, ascending; ``e`` an n workspace.

    :func:`tridiagonalize`, then :func:`squared_ql`. Absolute error ~ eps |a|: for a condition
    number, not for a small eigenvalue wanted to full relative precision. Returns False if an
    eigenvalue took more than :data:`JACOBI_SWEEPS` iterations. The squares keep the range for
    |a| between ~1e-150 and ~1e150 (the SI entries of a stiffness or a scaled mass matrix).
    """
    tridiagonalize(a, d, e)
    return squared_ql(d, e)


@numba.njit(cache=True, nogil=True, error_model="numpy")
def tridiagonalize(a, d, e):  # pragma: no cover - compiled
    """The symmetric n x n ``a`` (overwritten) to tridiagonal form: its diagonal into ``d``, its squared off-diagonal into ``e`` (e[n-1] = 0).

    Householder reduction (Numerical Recipes' tred2, eigenvalues only).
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
        e[i - 1] = e[i] * e[i]  # the root-free iteration works on the squared off-diagonal
    e[n - 1] = 0.0


@numba.njit(cache=True, nogil=True, error_model="numpy")
def squared_ql(d, e):  # pragma: no cover - compiled
    """The eigenvalues of the tridiagonal (``d``, squared off-diagonal ``e``) into ``d``, ascending (``e`` overwritten).

    The root-free implicit QL iteration of Pal, Walker and Kahan on the squared off-diagonal
    (as LAPACK's dsterf: no square root in the inner loop), an off-diagonal entry deflated once
    its square is below eps^2 |d_m d_m+1|, a last 2 x 2 block in closed form. Returns False if
    an eigenvalue took more than :data:`JACOBI_SWEEPS` iterations.
    """
    n = d.shape[0]
    eps2 = EPS * EPS
    low, iterations = 0, 0
    while low < n:
        m = low
        while m < n - 1:
            if abs(e[m]) <= eps2 * abs(d[m] * d[m + 1]):
                e[m] = 0.0
                break
            m += 1
        if m == low:  # d[low] is an eigenvalue
            low += 1
            iterations = 0
            continue
        if m == low + 1:  # a 2 x 2 block left: its eigenvalues in closed form
            d[low], d[low + 1] = _eigenvalues2(d[low], np.sqrt(e[low]), d[low + 1])
            e[low] = 0.0
            low += 2
            iterations = 0
            continue
        iterations += 1
        if iterations > JACOBI_SWEEPS:
            return False
        p = d[low]  # the shift: the eigenvalue of the leading 2 x 2 nearer d[low]
        root = np.sqrt(e[low])
        sigma = (d[low + 1] - p) / (2.0 * root)
        r = np.sqrt(sigma * sigma + 1.0)
        sigma = p - root / (sigma + (r if sigma >= 0.0 else -r))
        c, s = 1.0, 0.0
        gamma = d[m] - sigma
        p = gamma * gamma
        for i in range(m - 1, low - 1, -1):
            bb = e[i]
            r = p + bb
            if i != m - 1:
                e[i + 1] = s * r
            old_c = c
            c = p / r
            s = bb / r
            old_gamma = gamma
            alpha = d[i]
            gamma = c * (alpha - sigma) - s * old_gamma
            d[i + 1] = old_gamma + (alpha - gamma)
            p = gamma * gamma / c if c != 0.0 else old_c * bb
        e[low] = s * p
        d[low] = sigma + gamma
    _sort(d)
    return True


LAGUERRE_STEPS = 40
"""A bound on Laguerre's steps to an extreme eigenvalue (6 to 8 from Gershgorin's bounds for the
stiffness and frequency matrices of the built-in models; a cluster of equal eigenvalues slows it
to linear convergence, and beyond the bound the caller takes QL)."""

LAGUERRE_RANGE = 1e40
"""Gershgorin's bounds beyond which (or, in size, below whose inverse) the iteration is not tried:
the characteristic polynomial of a 6 x 6 holds sixth powers of them."""


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _laguerre_step(d, e, x):  # pragma: no cover - compiled
    """Laguerre's step at x for p(x) = det(T - x I) of the tridiagonal (``d``, squared off-diagonal ``e``): the next iterate is x - step.

    p, p' and p'' by the three-term recurrence p_k = (d_k - x) p_k-1 - e_k-1 p_k-2; zero at a root.
    """
    n = d.shape[0]
    p0, p1 = 1.0, d[0] - x
    dp0, dp1 = 0.0, -1.0
    ddp0, ddp1 = 0.0, 0.0
    for k in range(1, n):
        t, b = d[k] - x, e[k - 1]
        p2 = t * p1 - b * p0
        dp2 = t * dp1 - p1 - b * dp0
        ddp2 = t * ddp1 - 2.0 * dp1 - b * ddp0
        p0, p1, dp0, dp1, ddp0, ddp1 = p1, p2, dp1, dp2, ddp1, ddp2
    if p1 == 0.0:
        return 0.0
    g = dp1 / p1
    h = g * g - ddp1 / p1
    q = (n - 1) * (n * h - g * g)
    root = np.sqrt(q) if q > 0.0 else 0.0
    denominator = g - root if g < 0.0 else g + root  # the larger in size
    return n / denominator if denominator != 0.0 else 0.0


WARM_MARGIN = 1e-3
"""How far outside a neighbouring pose's extreme eigenvalue (relative) a warm start of Laguerre's iteration is tried
(:func:`tridiagonal_extremes`); from a point checked outside the spectrum the iteration converges as from Gershgorin's bound.
On a design's workspace grid (1000 poses, steps of 4 mm and 0.01 rad) f1's omega^2 moves by 1.5e-4 of itself from a
pose to the next (median; 2.6e-4 at the 90th percentile): from Gershgorin's bound 7.8 steps on average, from 2e-2
out 4.2, from 1e-3 out 3.1 (95 % of the poses; where omega^2 moved more, as where the grid's rows jump, Sturm's
count sends the chain back to Gershgorin's bound)."""


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _gershgorin_bounds(d, e):  # pragma: no cover - compiled
    """Gershgorin's lower and upper bounds on the eigenvalues of the tridiagonal (``d``, squared off-diagonal ``e``)."""
    n = d.shape[0]
    low, high = np.inf, -np.inf
    for i in range(n):
        radius = (np.sqrt(e[i]) if i < n - 1 else 0.0) + (np.sqrt(e[i - 1]) if i > 0 else 0.0)
        low = min(low, d[i] - radius)
        high = max(high, d[i] + radius)
    return low, high


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _outside_spectrum(d, e, x, below):  # pragma: no cover - compiled
    """Whether x is below (``below``) or above every eigenvalue of the tridiagonal: Sturm's count of T - x I = L D L^T.

    The pivots q_k = (d_k - x) - e_k-1 / q_k-1 are all positive exactly where x is below the
    spectrum, all negative where above (Sylvester's law of inertia); a zero pivot counts as not.
    """
    sign = 1.0 if below else -1.0
    q = d[0] - x
    if not sign * q > 0.0:
        return False
    for k in range(1, d.shape[0]):
        q = (d[k] - x) - e[k - 1] / q
        if not sign * q > 0.0:
            return False
    return True


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _warm_start(d, e, bound, guess, below):  # pragma: no cover - compiled
    """Where Laguerre's iteration starts: ``guess`` moved :data:`WARM_MARGIN` outwards where that is outside the spectrum, else Gershgorin's ``bound``."""
    if not np.isfinite(guess):
        return bound
    x = guess - WARM_MARGIN * abs(guess) if below else guess + WARM_MARGIN * abs(guess)
    if (x > bound if below else x < bound) and _outside_spectrum(d, e, x, below):
        return x
    return bound


@numba.njit(cache=True, nogil=True, error_model="numpy")
def tridiagonal_extremes(d, e, low_guess=np.nan, high_guess=np.nan):  # pragma: no cover - compiled
    """The smallest and the largest eigenvalue of the tridiagonal (``d``, squared off-diagonal ``e``, as :func:`tridiagonalize` leaves them; read only).

    Returns (converged, smallest, largest). Laguerre's iteration on p(x) = det(T - x I) from
    Gershgorin's lower and upper bounds: p has only real roots, so from outside them the iterates
    move monotonically to the nearest root, cubically once near it (Wilkinson, The Algebraic
    Eigenvalue Problem, 7.10). Each chain stops where its step no longer moves it inwards or is
    below 4 eps of it; the two are interleaved (independent, so the processor overlaps them).
    The error is that of the recurrence, backward stable: ~eps |T|, as QL's. Not converged
    after :data:`LAGUERRE_STEPS` steps, or where a bound is beyond :data:`LAGUERRE_RANGE`.

    ``low_guess``, ``high_guess`` (a neighbouring pose's extremes, NaN for none): a chain starts
    :data:`WARM_MARGIN` outside its guess instead where Sturm's count finds that point outside
    the spectrum (fewer steps where the guess is near: a close pair of eigenvalues slows the
    iteration from afar). The result is the same root to within the stop's 4 eps.
    """
    low, high = _gershgorin_bounds(d, e)
    size = max(abs(low), abs(high))
    if not (1.0 / LAGUERRE_RANGE < size < LAGUERRE_RANGE):
        return False, np.nan, np.nan
    low = _warm_start(d, e, low, low_guess, True)
    high = _warm_start(d, e, high, high_guess, False)
    rising, falling = True, True
    for _ in range(LAGUERRE_STEPS):
        if rising:
            step = low - _laguerre_step(d, e, low)
            if not step > low:
                rising = False
            else:
                rising = step - low > 4.0 * EPS * abs(step)
                low = step
        if falling:
            step = high - _laguerre_step(d, e, high)
            if not step < high:
                falling = False
            else:
                falling = high - step > 4.0 * EPS * abs(step)
                high = step
        if not (rising or falling):
            return True, low, high
    return False, low, high


@numba.njit(cache=True, nogil=True, error_model="numpy")
def tridiagonal_lowest(d, e, guess=np.nan):  # pragma: no cover - compiled
    """The smallest eigenvalue of the tridiagonal alone: :func:`tridiagonal_extremes`'s rising chain (``guess``: its ``low_guess``).

    Returns (converged, smallest).
    """
    low, high = _gershgorin_bounds(d, e)
    size = max(abs(low), abs(high))
    if not (1.0 / LAGUERRE_RANGE < size < LAGUERRE_RANGE):
        return False, np.nan
    low = _warm_start(d, e, low, guess, True)
    for _ in range(LAGUERRE_STEPS):
        step = low - _laguerre_step(d, e, low)
        if not step > low:
            return True, low
        if not step - low > 4.0 * EPS * abs(step):
            return True, step
        low = step
    return False, low


@numba.njit(cache=True, nogil=True, error_model="numpy")
def inverse_diagonal_cholesky(k, lower, column, out):  # pragma: no cover - compiled
    """The diagonal of the inverse of the 6 x 6 ``k`` by Cholesky into ``out``; False where ``k`` is not positive definite.

    K = L L^T, then (K^-1)_cc = sum_r (L^-1)_rc^2, each column of L^-1 by forward
    substitution (``lower`` 6 x 6 and ``column`` 6 workspaces): a third of Gauss-Jordan's work.
    """
    n = 6
    for j in range(n):
        d = k[j, j]
        for m in range(j):
            d -= lower[j, m] * lower[j, m]
        if not d > 0.0:
            return False
        lower[j, j] = np.sqrt(d)
        for i in range(j + 1, n):
            v = k[i, j]
            for m in range(j):
                v -= lower[i, m] * lower[j, m]
            lower[i, j] = v / lower[j, j]
    for c in range(n):
        column[c] = 1.0 / lower[c, c]
        total = column[c] * column[c]
        for r in range(c + 1, n):
            v = 0.0
            for m in range(c, r):
                v -= lower[r, m] * column[m]
            column[r] = v / lower[r, r]
            total += column[r] * column[r]
        out[c] = total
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
    whole = np.empty((6, 6))
    eig_blocks = np.empty(6)
    eig6 = np.empty(6)
    diag = np.empty(6)
    work = np.empty((6, 12))
    work6 = np.empty(6)
    lower = np.zeros((6, 6))
    column = np.empty(6)
    s = np.array([1.0, 1.0, 1.0, 1.0 / length, 1.0 / length, 1.0 / length])
    low_guess, high_guess = np.nan, np.nan  # the last pose's extremes of S K S (a warm start)
    reduction = lane_workspace()  # eight poses' matrices, reduced together
    matrices = reduction[0]
    ready = np.zeros(LANES, dtype=np.bool_)
    for group in range(start, stop, LANES):  # S K S of LANES poses, reduced together, then each pose's extremes
        count = min(LANES, stop - group)
        for lane in range(LANES):
            ready[lane] = False
        for lane in range(count):
            p = group + lane
            for c in range(STIFFNESS_COLUMNS):
                out[p, c] = np.nan
            finite = True
            for i in range(6):
                for j in range(6):
                    if not np.isfinite(k[p, i, j]):
                        finite = False
            if not finite:
                continue
            block_eigenvalues(k[p], eig_blocks)
            for i in range(6):
                out[p, i] = eig_blocks[i]
            out[p, 6] = eig_blocks[2] / eig_blocks[0]
            out[p, 7] = eig_blocks[5] / eig_blocks[3]
            for i in range(6):
                for j in range(6):
                    matrices[i, j, lane] = k[p, i, j] * s[i] * s[j]
            ready[lane] = True
            if inverse_diagonal_cholesky(k[p], lower, column, diag) or inverse_diagonal(k[p], work, diag):
                for i in range(6):
                    out[p, 9 + i] = 1.0 / diag[i]
        reduce_lanes(reduction, ready)
        for lane in range(count):
            p = group + lane
            if p % BLOCK == 0:  # the warm start restarts where a parallel block does: the serial path gives the same rows
                low_guess, high_guess = np.nan, np.nan
            if not ready[lane]:
                continue
            if not take_lane(reduction, lane, eig6, work6):  # a zero row: the scalar reduction, which skips it
                for i in range(6):
                    for j in range(6):
                        whole[i, j] = k[p, i, j] * s[i] * s[j]
                tridiagonalize(whole, eig6, work6)
            converged, smallest, largest = tridiagonal_extremes(eig6, work6, low_guess, high_guess)
            low_guess, high_guess = (smallest, largest) if converged else (np.nan, np.nan)
            if converged and smallest > 0.0:  # positive definite: the extremes are the sizes'
                out[p, 8] = largest / smallest
            elif squared_ql(eig6, work6):
                largest, smallest = 0.0, np.inf
                for i in range(6):
                    largest = max(largest, abs(eig6[i]))
                    smallest = min(smallest, abs(eig6[i]))
                out[p, 8] = largest / smallest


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


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _segment_distance_squared(u, a, v, c, w):  # pragma: no cover - compiled
    """The squared distance between segments p0 + s u and q0 + t v (s, t in [0, 1]) with a = u.u, c = v.v, w = p0 - q0.

    The square of :func:`parastiff.workspace.map_indices.segment_distances`; a leg's span and its square,
    and a pair's w, are computed once (a leg is in several pairs, its base in every pose).
    """
    b = u[0] * v[0] + u[1] * v[1] + u[2] * v[2]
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
    return g0 * g0 + g1 * g1 + g2 * g2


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
    spans = np.empty((n, 3))  # A_i -> B_i at the pose
    squares = np.empty(n)  # |A_i B_i|^2
    offsets = np.empty((pairs.shape[0], 3))  # A_i - A_j of each pair
    for k in range(pairs.shape[0]):
        for a in range(3):
            offsets[k, a] = base_points[pairs[k, 0], a] - base_points[pairs[k, 1], a]
    for p in range(start, stop):
        _rotation(poses[p, 3], poses[p, 4], poses[p, 5], r)
        for i in range(n):
            for a in range(3):
                tips[i, a] = (
                    poses[p, a] + r[a, 0] * platform_points[i, 0] + r[a, 1] * platform_points[i, 1] + r[a, 2] * platform_points[i, 2]
                )
            dx, dy, dz = tips[i, 0] - base_points[i, 0], tips[i, 1] - base_points[i, 1], tips[i, 2] - base_points[i, 2]
            spans[i, 0], spans[i, 1], spans[i, 2] = dx, dy, dz
            squares[i] = dx * dx + dy * dy + dz * dz
            length = np.sqrt(squares[i])
            lengths[p, i] = length
            dx, dy, dz = dx / length, dy / length, dz / length
            cos_base = dx * d0[i, 0] + dy * d0[i, 1] + dz * d0[i, 2]
            lx = dx * r[0, 0] + dy * r[1, 0] + dz * r[2, 0]
            ly = dx * r[0, 1] + dy * r[1, 1] + dz * r[2, 1]
            lz = dx * r[0, 2] + dy * r[1, 2] + dz * r[2, 2]
            cos_platform = lx * local0[i, 0] + ly * local0[i, 1] + lz * local0[i, 2]
            angles[p, i] = arccos(min(max(cos_base, -1.0), 1.0))
            angles[p, n + i] = arccos(min(max(cos_platform, -1.0), 1.0))
        closest = np.inf  # the smallest squared distance: its square root is the smallest distance (sqrt is monotonic, correctly rounded)
        for k in range(pairs.shape[0]):
            i, j = pairs[k, 0], pairs[k, 1]
            gap = _segment_distance_squared(spans[i], squares[i], spans[j], squares[j], offsets[k])
            if gap < closest:
                closest = gap
        clearance[p] = np.sqrt(closest)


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
