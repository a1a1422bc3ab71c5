"""Root isolation on an interval (Descartes bisection) and the safeguarded
Newton proposal of refine_interval, against the all-roots isolation and
exact sign tests."""
from __future__ import annotations

import random
from fractions import Fraction as F

import flint
import pytest

from exactgrasp.algebra import poly as P
from exactgrasp.numbers import Real


def as_reals(items):
    return [Real(x) if isinstance(x, F) else Real._algebraic(*x) for x in items]


@pytest.mark.parametrize("seed", range(4))
def test_roots_between_matches_all_roots(seed):
    rng = random.Random(seed)
    for _ in range(60):
        n = rng.randint(1, 14)
        f = flint.fmpz_poly([rng.randint(-20, 20) for _ in range(n + 1)])
        if rng.random() < 0.4:  # a rational root, maybe repeated
            f = f * flint.fmpz_poly([rng.randint(-5, 5), rng.randint(1, 4)]) ** rng.randint(1, 2)
        if f.is_zero() or f.degree() < 1:
            continue
        lo = F(rng.randint(-40, 40), rng.randint(1, 9))
        hi = lo + F(rng.randint(1, 40), rng.randint(1, 9))
        want = [r for r in Real.roots(f) if lo < r < hi]
        items = P.real_roots_between(f, lo, hi)
        got = as_reals(items)
        assert len(got) == len(want)
        assert all(a == b for a, b in zip(got, want))
        for it in items:  # isolating: one sign change, inside [lo, hi]
            if not isinstance(it, F):
                g, a, b = it
                assert lo <= a < b <= hi
                assert P.sign_at(g, a) * P.sign_at(g, b) < 0


def test_close_roots_and_a_root_at_the_end_point():
    """Mignotte-like close roots (x^2 - 2 (100 x - 1)^2 has two roots 1e-4
    apart near 0.01) and a rational root exactly at an end-point (excluded:
    the interval is open)."""
    f = flint.fmpz_poly([-2, 400, -20000 + 1])  # x^2 - 2 (100 x - 1)^2
    f = f * flint.fmpz_poly([-1, 2])             # and x = 1/2
    items = P.real_roots_between(f, 0, F(1, 2))
    assert len(items) == 2 and all(not isinstance(i, F) for i in items)
    assert items[0][2] <= items[1][1]           # disjoint, sorted
    assert P.real_roots_between(f, 0, F(1, 2) + F(1, 10 ** 9))[-1] == F(1, 2)


def test_degree_22_wide_interval_refines_exactly():
    """A high-degree polynomial whose root is isolated on a wide interval:
    the safeguarded Newton proposal (certified by exact signs) or bisection
    must shrink it to 2^-64 with the sign change kept."""
    rng = random.Random(5)
    for _ in range(10):
        f = flint.fmpz_poly([rng.randint(-10 ** 6, 10 ** 6) for _ in range(23)])
        for g in P.irreducible_factors(f):
            if g.degree() < 2:
                continue
            for _g, a, b in P.real_roots_between(g, -4, 4):
                w = F(1, 2 ** 64)
                lo, hi = P.refine_interval(g, a, b, w)
                assert a <= lo < hi <= b and hi - lo < w
                assert P.sign_at(g, lo) * P.sign_at(g, hi) < 0
