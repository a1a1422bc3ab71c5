"""numbers/integrals.py: certified integrals of rational functions, against
mpmath quadrature at 50 digits on a seeded random family (denominators
without real roots: products of positive quadratics, a quartic for the
complex-root path, a linear factor kept off the interval), and closed forms."""
import random
from fractions import Fraction

import mpmath
import pytest

from exactgrasp.algebra.poly import rational_poly
from exactgrasp.numbers import Real
from exactgrasp.numbers.integrals import rational_integral
from exactgrasp.numbers.real import pi_ball, to_ball, working_precision


def _mp(q):
    q = Fraction(q)
    return mpmath.mpf(q.numerator) / q.denominator


def _poly_mul(a, b):
    out = [Fraction(0)] * (len(a) + len(b) - 1)
    for i, x in enumerate(a):
        for j, y in enumerate(b):
            out[i + j] += x * y
    return out


def _family(seed):
    rng = random.Random(seed)
    D = [Fraction(1)]
    for _ in range(rng.randint(1, 2)):            # (t - u)^2 + v, v > 0
        u, v = Fraction(rng.randint(-9, 9), rng.randint(1, 5)), Fraction(rng.randint(1, 30), rng.randint(1, 7))
        D = _poly_mul(D, [u * u + v, -2 * u, 1])
    if rng.random() < 0.5:
        D = _poly_mul(D, [Fraction(rng.randint(1, 5)), 0, 0, 0, 1])   # t^4 + c: no real root
    if rng.random() < 0.5:
        D = _poly_mul(D, [Fraction(-7), 1])                           # t - 7, off [a, b] below
    N = [Fraction(rng.randint(-20, 20), rng.randint(1, 9)) for _ in range(rng.randint(1, len(D) + 1))]
    a = Fraction(rng.randint(-30, 0), rng.randint(1, 7))
    b = a + Fraction(rng.randint(1, 40), rng.randint(1, 7))
    b = min(b, Fraction(13, 2))
    return N, D, a, b


@pytest.mark.parametrize("seed", range(12))
def test_random_rational_integrals_against_mpmath(seed):
    N, D, a, b = _family(seed)
    v = rational_integral(rational_poly(N), rational_poly(D), a, b)
    with mpmath.workdps(50):
        f = lambda t: sum(_mp(c) * t ** i for i, c in enumerate(N)) / sum(_mp(c) * t ** i for i, c in enumerate(D))
        ref = mpmath.quad(f, [_mp(a), (_mp(a) + _mp(b)) / 2, _mp(b)])
        ball = v.ball(200)
        mid = mpmath.mpf(ball.mid().str(60, radius=False))
        rad = mpmath.mpf(ball.rad().str(10, radius=False))
        assert rad < mpmath.mpf(10) ** -40
        assert abs(mid - ref) <= rad + mpmath.mpf(10) ** -35 * max(1, abs(ref))


def test_closed_forms():
    # int_0^1 dt / (1 + t^2) = pi / 4, a transcendental term
    v = rational_integral(rational_poly([1]), rational_poly([1, 0, 1]), 0, 1)
    assert not v.is_exact()
    with working_precision(300):
        assert (v.ball(256) * 4 - pi_ball()).contains(0)
    # polynomial and odd integrands are exact
    assert rational_integral(rational_poly([0, 0, 3]), rational_poly([2]), 0, 2).exact_value() == 4
    odd = rational_integral(rational_poly([0, 2]), rational_poly([1, 0, 1]), -3, 3)
    assert odd.is_exact() and odd.exact_value() == 0
    # Hermite part only: int_0^1 2t / (1 + t^2)^2 dt = 1/2, exact
    h = rational_integral(rational_poly([0, 2]), rational_poly([1, 0, 2, 0, 1]), 0, 1)
    assert h.is_exact() and h.exact_value() == Fraction(1, 2)


def test_algebraic_end_points():
    # int_0^sqrt2 2t dt = 2, exact at an irrational end
    v = rational_integral(rational_poly([0, 2]), rational_poly([1]), 0, Real.sqrt(2))
    assert v.is_exact() and v.exact_value() == 2
    # int_1^sqrt2 dt / t = log(2) / 2
    w = rational_integral(rational_poly([1]), rational_poly([0, 1]), 1, Real.sqrt(2))
    with mpmath.workdps(40):
        assert abs(mpmath.mpf(w.ball(128).mid().str(40, radius=False)) - mpmath.log(2) / 2) < mpmath.mpf(10) ** -30
    assert (w.ball(128) - to_ball(Fraction(34657359, 10 ** 8))).contains(0) is False
