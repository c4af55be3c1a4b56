"""Euler buckling of legs: closed forms for uniform columns and the stepped column's transcendental equation."""

from __future__ import annotations

import math

import pytest

from parastiff.loads.buckling import critical_load, euler_load

E, I, L = 2.1e11, math.pi * 0.03**4 / 64.0, 0.6


def test_a_uniform_pinned_column_buckles_at_eulers_load() -> None:
    # Cubic elements converge as h^4; Richardson on 16 and 32 elements leaves ~1e-9 (measured).
    assert critical_load([(L, E * I)]) == pytest.approx(euler_load(E, I, L), rel=1e-8)


def test_clamped_ends_give_four_times_eulers_load() -> None:
    assert critical_load([(L, E * I)], math.inf, math.inf) == pytest.approx(4.0 * euler_load(E, I, L), rel=1e-7)


def test_one_clamped_end_gives_the_propped_cantilever_load() -> None:
    # Clamped-pinned: P = (4.4934095 / L)^2 E I, 4.4934... the first root of tan(x) = x.
    root = 4.493409457909064
    assert critical_load([(L, E * I)], math.inf, 0.0) == pytest.approx(root**2 * E * I / L**2, rel=1e-7)


def test_a_stepped_pinned_column_meets_its_transcendental_equation() -> None:
    # Pinned at both ends, segments a (EI1) and b (EI2), k_i = sqrt(P / EI_i):
    # w1 = A sin(k1 x), w2 = B sin(k2 (L - x)); continuity of w and w' at x = a gives
    # k2 tan(k1 a) + k1 tan(k2 b) = 0. Its lowest root by bisection is the oracle.
    a, b = 0.35, 0.25
    ei1, ei2 = E * math.pi * (0.05**4 - 0.04**4) / 64.0, E * I

    def equation(p: float) -> float:
        k1, k2 = math.sqrt(p / ei1), math.sqrt(p / ei2)
        return k2 * math.sin(k1 * a) * math.cos(k2 * b) + k1 * math.sin(k2 * b) * math.cos(k1 * a)

    low, high = euler_load(1.0, min(ei1, ei2), a + b), euler_load(1.0, max(ei1, ei2), a + b)
    assert equation(low) * equation(high) < 0.0
    for _ in range(200):
        mid = 0.5 * (low + high)
        low, high = (mid, high) if equation(low) * equation(mid) > 0.0 else (low, mid)
    assert critical_load([(a, ei1), (b, ei2)]) == pytest.approx(0.5 * (low + high), rel=1e-7)


def test_end_springs_lie_between_pinned_and_clamped() -> None:
    pinned, clamped = critical_load([(L, E * I)]), critical_load([(L, E * I)], math.inf, math.inf)
    sprung = critical_load([(L, E * I)], 10 * E * I / L, 10 * E * I / L)
    assert pinned < sprung < clamped
