"""Exact real algebraic numbers: values checked against hand derivations and
against mpmath at 50 digits (never against the library's own output)."""
from __future__ import annotations

from fractions import Fraction as F

import flint
import mpmath
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from exactgrasp.numbers import FILTER_STATS, Real, certified_sign, poly_sign_at, rational_between


@pytest.fixture(autouse=True, scope="module")
def _mp_digits():
    """Work at 50 digits whatever other modules set."""
    with mpmath.workdps(50):
        yield


X = flint.fmpz_poly([0, 1])


def cbrt2():
    return Real.root([-2, 0, 0, 1], 1, 2)


# ------------------------------------------------------------ identities

def test_sqrt2_squared_is_two():
    s2 = Real.sqrt(2)
    assert s2 * s2 == 2
    assert (s2 * s2).is_rational() and (s2 * s2).to_fraction() == 2
    assert s2 ** 2 == 2


def test_square_of_sum_of_roots():
    s2, s3, s6 = Real.sqrt(2), Real.sqrt(3), Real.sqrt(6)
    # (sqrt2 + sqrt3)^2 = 2 + 3 + 2 sqrt6
    assert (s2 + s3) ** 2 == 5 + 2 * s6
    assert (s2 + s3) * (s2 + s3) - 2 * s6 == 5
    # (sqrt3 - sqrt2)(sqrt3 + sqrt2) = 1
    assert (s3 - s2) * (s3 + s2) == 1


def test_sqrt_of_perfect_squares_is_rational():
    assert Real.sqrt(F(9, 4)) == F(3, 2)
    assert Real.sqrt(F(9, 4)).is_rational()
    assert Real.sqrt(0) == 0
    assert Real.sqrt(8) == 2 * Real.sqrt(2)
    assert Real.sqrt(F(1, 2)) == Real.sqrt(2) / 2
    with pytest.raises(ValueError):
        Real.sqrt(-1)
    with pytest.raises(ValueError):
        Real.sqrt(-Real.sqrt(2))


def test_denested_square_root():
    # sqrt(3 + 2 sqrt2) = 1 + sqrt2 since (1 + sqrt2)^2 = 3 + 2 sqrt2
    s2 = Real.sqrt(2)
    assert Real.sqrt(3 + 2 * s2) == 1 + s2
    # sqrt(5 - 2 sqrt6) = sqrt3 - sqrt2
    assert Real.sqrt(5 - 2 * Real.sqrt(6)) == Real.sqrt(3) - Real.sqrt(2)
    # fourth root of 4 is sqrt 2
    assert Real.sqrt(Real.sqrt(4)) == s2
    assert Real.sqrt(s2) ** 4 == 2


def test_cube_root():
    c = cbrt2()
    assert c ** 3 == 2
    assert c * c * c == 2
    assert c.degree == 3
    # 2^(1/3) * 2^(2/3) = 2
    assert c * (c * c) == 2
    assert (c * c) / c == c
    with pytest.raises(ValueError):
        Real.root([-2, 0, 0, 1], 2, 3)  # no root in (2, 3)
    with pytest.raises(ValueError):
        Real.root([-2, 0, 1], -2, 2)  # two roots in (-2, 2)


def test_division_and_inverse():
    s2, s3 = Real.sqrt(2), Real.sqrt(3)
    assert 1 / s2 == s2 / 2
    assert s2 ** -2 == F(1, 2)
    assert s2 ** 0 == 1
    # 1 / (sqrt3 - sqrt2) = sqrt3 + sqrt2
    assert 1 / (s3 - s2) == s3 + s2
    with pytest.raises(ZeroDivisionError):
        (s2 - s2).inverse()
    with pytest.raises(ZeroDivisionError):
        s2 / 0


def test_inverse_when_isolating_interval_touches_zero():
    # the roots of 19x^2 + 336x + 16 are (-168 +- 4 sqrt1745)/19; the one near -0.0477 has
    # reciprocal a root of the reversed polynomial 16y^2 + 336y + 19: y = (-42 - sqrt1745)/4
    r = Real.roots(flint.fmpz_poly([16, 336, 19]))[1]
    assert r == (-168 + 4 * Real.sqrt(1745)) / 19
    assert 1 / r == (-42 - Real.sqrt(1745)) / 4


def test_constructor_rejects_inexact_values():
    for bad in (1.5, True, "2", None):
        with pytest.raises(TypeError):
            Real(bad)
    assert Real(Real.sqrt(2)) == Real.sqrt(2)


def test_negation_and_abs():
    s2 = Real.sqrt(2)
    assert -s2 < 0 < s2
    assert abs(-s2) == s2
    assert (-s2).sign() == -1 and s2.sign() == 1 and (s2 - s2).sign() == 0
    assert (s2 - s2) == 0
    assert not bool(s2 - s2) and bool(s2)


# -------------------------------------------------------------- ordering

def test_ordering_of_close_numbers():
    s2 = Real.sqrt(2)
    # convergents of sqrt2: 99^2 = 9801 > 2*70^2 = 9800 and 140^2 = 19600 < 2*99^2 = 19602
    assert F(140, 99) < s2 < F(99, 70)
    assert s2 > F(140, 99) and s2 < F(99, 70)
    assert not s2 < F(140, 99)
    # 665857/470832 is a convergent just above sqrt2 (665857^2 - 2*470832^2 = 1)
    assert 665857 ** 2 - 2 * 470832 ** 2 == 1
    assert s2 < F(665857, 470832)
    assert 1607521 ** 2 - 2 * 1136689 ** 2 == -1
    assert s2 > F(1607521, 1136689)


def test_ordering_of_algebraic_numbers():
    s2, s3, c = Real.sqrt(2), Real.sqrt(3), cbrt2()
    c3 = Real.root([-3, 0, 0, 1], 1, 2)
    # 2^(1/3) = 1.2599 < sqrt2 = 1.4142 < 3^(1/3) = 1.4422 < sqrt3
    assert c < s2 < c3 < s3
    assert c3 ** 6 == 9 and s2 ** 6 == 8
    # 2^(1/3) = 1.2599..., 5/4 < c < 63/50 (125/64 < 2 < 250047/125000)
    assert F(5, 4) < c < F(63, 50)
    # sqrt2 + sqrt3 = 3.1462... vs pi-ish rational 22/7 = 3.1428...
    assert s2 + s3 > F(22, 7)
    # sqrt(10) - 3 (0.16227766) vs 1/(sqrt(10) + 3) are equal
    s10 = Real.sqrt(10)
    assert s10 - 3 == 1 / (s10 + 3)
    # sqrt(2)+sqrt(3) vs sqrt(10): (s2+s3)^2 = 5 + 2 sqrt6 = 9.899 < 10
    assert s2 + s3 < s10
    # very close pair: sqrt(1000001) - 1000 vs 1/2000: s - 1000 = 1/(s + 1000) < 1/2000
    s = Real.sqrt(1000001)
    assert s - 1000 < F(1, 2000)
    assert s - 1000 > F(1, 2001)


def test_mixed_comparisons_with_python_numbers():
    s2 = Real.sqrt(2)
    assert s2 != 1 and s2 != F(3, 2)
    assert Real(F(3, 2)) == F(3, 2)
    assert Real(3) == 3
    assert 1 < s2 and F(3, 2) > s2
    assert sorted([s2, Real(1), Real.sqrt(3), Real(F(3, 2))]) == [1, s2, F(3, 2), Real.sqrt(3)]


# ---------------------------------------------------------- equality/hash

def test_equal_numbers_built_two_ways_are_equal_and_hash_equal():
    s2, s3, s6 = Real.sqrt(2), Real.sqrt(3), Real.sqrt(6)
    pairs = [
        (s2 * s3, s6),
        ((s2 + s3) ** 2, 5 + 2 * s6),
        (1 / s2, s2 / 2),
        (Real.sqrt(3 + 2 * s2), 1 + s2),
        (cbrt2(), Real.root([-2, 0, 0, 1], F(1, 2), F(3, 2))),
        (cbrt2(), Real.roots(X ** 3 - 2)[0]),
        (cbrt2() ** 2, Real.root([-4, 0, 0, 1], 1, 2)),
        (Real.sqrt(12), 2 * s3),
        (s2 - s2 + 1, Real(1)),
        ((s2 + 1) * (s2 - 1), Real(1)),
    ]
    for a, b in pairs:
        assert a == b, (a, b)
        assert not (a != b)
        assert hash(a) == hash(b), (a, b)
        assert len({a, b}) == 1
    # rationals hash like the Python numbers they equal
    assert hash(Real(F(3, 2))) == hash(F(3, 2))
    assert hash(s2 * s2) == hash(2)
    assert {s2 * s2: "x"}[2] == "x"


def test_conjugates_are_different():
    s2 = Real.sqrt(2)
    assert s2 != -s2
    assert (1 + s2) != (1 - s2)
    r = Real.roots(X ** 2 - 2)
    assert r == [-s2, s2]


# ---------------------------------------------------------------- roots

def test_roots_of_product_of_known_factors():
    f = (X ** 2 - 2) * (X ** 2 - 3) * (3 * X - 1) * (X ** 3 - 2) * (X + 5) ** 2 * (X ** 2 + 1)
    roots = Real.roots(f)
    s2, s3 = Real.sqrt(2), Real.sqrt(3)
    expected = [Real(-5), -s3, -s2, Real(F(1, 3)), cbrt2(), s2, s3]
    assert len(roots) == len(expected)
    for got, exp in zip(roots, expected):
        assert got == exp
    assert roots[0].is_rational() and roots[3].is_rational()
    # increasing
    assert all(a < b for a, b in zip(roots, roots[1:]))


def test_roots_of_polynomial_with_close_roots():
    # (x - 1/1000)(x - 1/1001)(x^2 - 1000001/1000000)
    f = (1000 * X - 1) * (1001 * X - 1) * (1000000 * X ** 2 - 1000001)
    roots = Real.roots(f)
    assert roots[1] == F(1, 1001) and roots[2] == F(1, 1000)
    assert roots[3] == Real.sqrt(F(1000001, 1000000))
    assert roots[0] == -Real.sqrt(F(1000001, 1000000))


def test_roots_of_chebyshev_like_cubic():
    # x^3 - 3x + 1 has roots 2 cos(2 pi k / 9) for k = 1, 2, 4
    f = X ** 3 - 3 * X + 1
    roots = Real.roots(f)
    assert len(roots) == 3
    vals = sorted(2 * mpmath.cos(2 * mpmath.pi * k / 9) for k in (1, 2, 4))
    for r, v in zip(roots, vals):
        assert abs(mpmath.mpf(float(r)) - v) < 1e-15
        assert r.minimal_polynomial == f
    # the sum of the roots is 0, the product is -1
    assert roots[0] + roots[1] + roots[2] == 0
    assert roots[0] * roots[1] * roots[2] == -1


def test_minimal_polynomial():
    s2, s3 = Real.sqrt(2), Real.sqrt(3)
    # sqrt2 + sqrt3 has minimal polynomial x^4 - 10 x^2 + 1
    assert (s2 + s3).minimal_polynomial == X ** 4 - 10 * X ** 2 + 1
    assert (s2 + s3).degree == 4
    assert Real(F(-3, 2)).minimal_polynomial == 2 * X + 3


# --------------------------------------------------------- filter stats

def test_filter_stats_count_exact_decision_for_equal_numbers():
    a = Real.sqrt(2) * Real.sqrt(3)
    b = Real.sqrt(6)
    before = dict(FILTER_STATS)
    assert a == b
    assert FILTER_STATS["exact"] > before["exact"]


def test_filter_stats_count_filter_decision_for_separated_numbers():
    a, b = Real.sqrt(2), Real.sqrt(3) - F(1, 4)  # 1.41421 vs 1.48205, same degree
    before = dict(FILTER_STATS)
    assert a < b
    assert FILTER_STATS["filter"] > before["filter"]


def test_certified_sign_exact_zero_and_nonzero():
    s2, s3 = Real.sqrt(2), Real.sqrt(3)
    before = dict(FILTER_STATS)
    # a*a - 2 at sqrt2 is exactly zero: the balls cannot decide
    assert certified_sign(lambda a, b: a * a - b, s2, 2) == 0
    assert FILTER_STATS["exact"] > before["exact"]
    assert certified_sign(lambda a, b: a * b - 2, s2, s3) == 1  # sqrt6 - 2 > 0
    assert certified_sign(lambda a, b: a - b, s2, s3) == -1
    assert certified_sign(lambda a, b: a * b, F(-1, 3), 3) == -1


def test_poly_sign_at():
    s2 = Real.sqrt(2)
    assert poly_sign_at(X ** 2 - 2, s2) == 0
    assert poly_sign_at((X ** 2 - 2) * (X + 7), s2) == 0
    assert poly_sign_at(X ** 2 - 3, s2) == -1
    assert poly_sign_at(X - 1, s2) == 1
    assert poly_sign_at(X ** 3 - 2, cbrt2()) == 0
    assert poly_sign_at(X ** 2 - 2, F(3, 2)) == 1
    assert poly_sign_at(flint.fmpz_poly([]), s2) == 0


def test_rational_between():
    s2, s3 = Real.sqrt(2), Real.sqrt(3)
    cases = [(F(140, 99), s2), (s2, F(99, 70)), (s2, s3), (F(1, 3), F(1, 2)),
             (s2, s2 + F(1, 10 ** 30)), (-s3, -s2)]
    for a, b in cases:
        q = rational_between(a, b)
        assert isinstance(q, F)
        assert a < q < b, (a, b, q)


# --------------------------------------------------- rational functions

def test_eval_rational_function_hand_values():
    s2, s3 = Real.sqrt(2), Real.sqrt(3)
    # (1 - t^2)/(1 + t^2) at t = sqrt2: (1 - 2)/(1 + 2) = -1/3
    v = Real.eval_rational_function([1, 0, -1], [1, 0, 1], s2)
    assert v == F(-1, 3) and v.is_rational()
    # 2t/(1 + t^2) at t = sqrt3: 2 sqrt3 / 4 = sqrt3/2
    assert Real.eval_rational_function([0, 2], [1, 0, 1], s3) == s3 / 2
    # 1 + 2t + 3t^2 at sqrt3: 10 + 2 sqrt3
    assert Real.eval_poly([1, 2, 3], s3) == 10 + 2 * s3
    # t^3 + t at 2^(1/3): 2 + 2^(1/3)
    c = cbrt2()
    assert Real.eval_poly([0, 1, 0, 1], c) == 2 + c
    # (t^2 + 1)/(t - 1) at t = 1 + sqrt2: (4 + 2 sqrt2)/sqrt2 = 2 sqrt2 + 2
    assert Real.eval_rational_function([1, 0, 1], [-1, 1], 1 + s2) == 2 * s2 + 2
    # rational coefficients and rational t
    assert Real.eval_rational_function([F(1, 2), F(1, 3)], [1, 1], Real(F(3, 5))) == (F(1, 2) + F(1, 5)) / F(8, 5)
    # tangent half-angle of 60 degrees: t = 1/sqrt3 gives the point (1/2, sqrt3/2)
    t = 1 / s3
    assert Real.eval_rational_function([1, 0, -1], [1, 0, 1], t) == F(1, 2)
    assert Real.eval_rational_function([0, 2], [1, 0, 1], t) == s3 / 2


# -------------------------------------------------------------- printing

def test_str_of_simple_numbers():
    assert str(Real(F(-3, 2))) == "-3/2"
    assert str(Real(7)) == "7"
    assert str(Real.sqrt(F(3, 4))) == "sqrt(3)/2"


STR_CASES = [
    lambda: Real.sqrt(2), lambda: -Real.sqrt(2), lambda: (1 + Real.sqrt(5)) / 2,
    lambda: Real.sqrt(3) / 2 - F(1, 3), lambda: 3 * Real.sqrt(F(7, 5)), lambda: cbrt2(),
    lambda: cbrt2() + Real.sqrt(2), lambda: -cbrt2() / 7, lambda: Real.sqrt(2) + Real.sqrt(3),
    lambda: Real(F(-22, 7)), lambda: Real.roots(X ** 3 - 3 * X + 1)[1],
    lambda: Real.sqrt(2 * 10007 ** 2),
]


@pytest.mark.parametrize("make", STR_CASES)
def test_str_reads_back(make):
    expr = pytest.importorskip("exactgrasp.parts.expr")
    x = make()
    y = expr.parse_number(str(x))
    assert isinstance(y, (Real, int, F))
    assert y == x, (str(x), y)


# ----------------------------------- random expressions against mpmath

LEAVES = {
    "s2": (lambda: Real.sqrt(2), lambda: mpmath.sqrt(2)),
    "s3": (lambda: Real.sqrt(3), lambda: mpmath.sqrt(3)),
    "s5": (lambda: Real.sqrt(5), lambda: mpmath.sqrt(5)),
    "c2": (cbrt2, lambda: mpmath.cbrt(2)),
}


def _leaf():
    rat = st.fractions(min_value=-5, max_value=5, max_denominator=7).map(lambda q: (Real(q), mpmath.mpf(q.numerator) / q.denominator, str(q)))
    sym = st.sampled_from(sorted(LEAVES)).map(lambda k: (LEAVES[k][0](), LEAVES[k][1](), k))
    return st.one_of(rat, sym)


def _combine(children):
    return st.tuples(st.sampled_from("+-*/"), children, children)


def _eval(tree):
    if len(tree) == 3 and isinstance(tree[0], Real):
        return tree[0], tree[1]
    op, a, b = tree
    (ra, ma), (rb, mb) = _eval(a), _eval(b)
    if op == "+":
        return ra + rb, ma + mb
    if op == "-":
        return ra - rb, ma - mb
    if op == "*":
        return ra * rb, ma * mb
    assume(abs(mb) > mpmath.mpf(10) ** -30)
    return ra / rb, ma / mb


def _depth_ok(tree, syms=None):
    """Keep the degrees small: at most two distinct irrational leaves."""
    syms = set() if syms is None else syms
    if len(tree) == 3 and isinstance(tree[0], Real):
        if not tree[0].is_rational():
            syms.add(tree[2])
        return syms
    _depth_ok(tree[1], syms)
    _depth_ok(tree[2], syms)
    return syms


EXPR = st.recursive(_leaf(), _combine, max_leaves=4)
SETTINGS = settings(max_examples=30, deadline=None, derandomize=True, database=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])


@SETTINGS
@given(EXPR)
def test_float_matches_mpmath(tree):
    assume(len(_depth_ok(tree)) <= 2)
    r, m = _eval(tree)
    v = float(r)
    assert abs(v - float(m)) <= 1e-14 * max(1.0, abs(float(m))), (tree, v, m)
    # sign decided exactly must agree with 50 digits when the value is not tiny
    if abs(m) > mpmath.mpf(10) ** -40:
        assert r.sign() == (1 if m > 0 else -1)
    else:
        assert r == 0


@SETTINGS
@given(EXPR, EXPR)
def test_comparisons_match_mpmath(t1, t2):
    assume(len(_depth_ok(t1) | _depth_ok(t2)) <= 2)
    (a, ma), (b, mb) = _eval(t1), _eval(t2)
    diff = ma - mb
    if abs(diff) > mpmath.mpf(10) ** -40:
        assert (a < b) == (diff < 0)
        assert (a > b) == (diff > 0)
        assert a != b
    else:
        assert a == b and hash(a) == hash(b)


@SETTINGS
@given(EXPR)
def test_str_round_trip_random(tree):
    expr = pytest.importorskip("exactgrasp.parts.expr")
    assume(len(_depth_ok(tree)) <= 2)
    r, _ = _eval(tree)
    assert expr.parse_number(str(r)) == r


@SETTINGS
@given(EXPR, EXPR)
def test_field_axioms(t1, t2):
    assume(len(_depth_ok(t1) | _depth_ok(t2)) <= 2)
    (a, _), (b, _) = _eval(t1), _eval(t2)
    assert a + b == b + a
    assert a + b - b == a
    assert (a - b) + b == a
    if b != 0:
        assert (a / b) * b == a


def test_expression_sign_eliminates_high_degree_products_quickly():
    """Four cubic irrationals (eliminant degree 81, once sent to pairwise
    arithmetic that took ~7 s): an exact zero and a tiny non-zero value are
    decided by the one-shot elimination, checked against mpmath."""
    import time

    import mpmath

    from exactgrasp.numbers.real import elimination_cost, expression_sign
    xs = [Real.root([-k, 0, 0, 1], 0, 3) for k in (2, 3, 5, 7)]  # cube roots
    zero = lambda a, b, c, d: (a * b) * (c * d) - (a * c) * (b * d)  # noqa: E731
    t = time.perf_counter()
    assert expression_sign(zero, xs) == 0
    mpmath.mp.dps = 60
    m = [mpmath.cbrt(k) for k in (2, 3, 5, 7)]
    near = lambda a, b, c, d: 10 * (a * b * c + a * d) - 13 * d - 10 * b  # noqa: E731
    ref = near(*m)
    assert abs(ref) > mpmath.mpf(10) ** -50
    assert expression_sign(near, xs) == (1 if ref > 0 else -1)
    assert time.perf_counter() - t < 5
    assert elimination_cost(xs) > 10 ** 4
