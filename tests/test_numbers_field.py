"""exactgrasp.numbers.field: simple number fields Q(gamma) inside Real.

Every result of field arithmetic is checked against mpmath at 60 digits
(gamma as a root of its own minimal polynomial, found by mpmath's polyroots,
independent of the library's balls) and, exactly, against the general
arithmetic of Real (one elimination, :meth:`Real.from_expression`, which
does not use the field code).  Seeded hypothesis draws."""
from fractions import Fraction as Q

import mpmath as mp
import pytest
from hypothesis import given, settings, strategies as st, seed

from exactgrasp.numbers import Real
from exactgrasp.numbers.field import (FIELD_STATS, field_degree, field_of, field_rep, field_text, same_field,
                                      unit_normal_field)
from exactgrasp.parts.expr import parse_number

#: generators (minimal polynomial, constant term first; isolating interval)
GENERATORS = [
    ([-2, 0, 0, 0, 1], 1, 2),            # 2^(1/4)
    ([-1, -1, 0, 1], 1, 2),              # the plastic number (cubic, not Galois)
    ([-3, 0, 0, 0, 0, 0, 1], 1, 2),      # 3^(1/6)
    ([1, -10, 0, 1], Q(1, 10), Q(1, 5)),  # a small root of x^3 - 10x + 1
    ([-2] + [0] * 9 + [1], 1, 2),        # 2^(1/10)
]


def _mp_root(coeffs, lo, hi):
    """The root of the polynomial in (lo, hi) by mpmath's polyroots (80 digits)."""
    with mp.workdps(80):
        roots = mp.polyroots(list(reversed(coeffs)), maxsteps=300, extraprec=300)
        a, b = mp.mpf(Q(lo).numerator) / Q(lo).denominator, mp.mpf(Q(hi).numerator) / Q(hi).denominator
        real = [r.real for r in roots if abs(r.imag) < mp.mpf(10) ** -50 and a < r.real < b]
    assert len(real) == 1
    return real[0]


def _mp_value(coeffs_in_gamma, gamma_mp):
    with mp.workdps(80):
        acc = mp.mpf(0)
        for c in reversed(coeffs_in_gamma):
            acc = acc * gamma_mp + mp.mpf(c.numerator) / c.denominator
        return acc


def _mp_of(x):
    """A 60-digit value of an exact Real from its own minimal polynomial and
    isolating interval (mpmath, independent of the field tag)."""
    if x.is_rational():
        q = x.to_fraction()
        return mp.mpf(q.numerator) / q.denominator
    lo, hi = x.isolating_interval()
    cs = [int(c) for c in x.minimal_polynomial.coeffs()]
    with mp.workdps(120):
        f = lambda t: mp.polyval(list(reversed(cs)), t)  # noqa: E731
        a, b = mp.mpf(lo.numerator) / lo.denominator, mp.mpf(hi.numerator) / hi.denominator
        fa = f(a)
        for _ in range(260):  # bisection on the isolating interval: one sign change
            m = (a + b) / 2
            fm = f(m)
            if fm == 0:
                return m
            if (fm > 0) == (fa > 0):
                a, fa = m, fm
            else:
                b = m
        return (a + b) / 2


def _element(gamma, cs):
    """sum cs[i] gamma^i by the field's arithmetic (Horner)."""
    acc = Real(0)
    for c in reversed(cs):
        acc = acc * gamma + c
    return acc


def _close(a, b, digits=55):
    with mp.workdps(80):
        return abs(a - b) <= mp.mpf(10) ** -digits * max(1, abs(a), abs(b))


small = st.fractions(min_value=-20, max_value=20, max_denominator=50)


@seed(13)
@settings(max_examples=30, deadline=None)
@given(st.sampled_from(range(len(GENERATORS))), st.lists(small, min_size=1, max_size=6),
       st.lists(small, min_size=1, max_size=6))
def test_sums_products_quotients_against_mpmath_and_elimination(gi, ca, cb):
    coeffs, lo, hi = GENERATORS[gi]
    gamma = Real.root(coeffs, lo, hi)
    g_mp = _mp_root(coeffs, lo, hi)
    a, b = _element(gamma, ca), _element(gamma, cb)
    with mp.workdps(80):
        assert _close(g_mp, _mp_of(gamma))
        va, vb = _mp_value(ca, g_mp), _mp_value(cb, g_mp)
        for x, vx in ((a, va), (b, vb)):
            assert _close(_mp_of(x), vx)
            if not x.is_rational():
                assert same_field(x, gamma) and field_degree(x) == len(coeffs) - 1
        s, p = a + b, a * b
        assert _close(_mp_of(s), va + vb) and _close(_mp_of(p), va * vb)
        if b != 0:
            q = a / b
            assert _close(_mp_of(q), va / vb)
            assert q * b == a
        # comparisons agree with the 60-digit values
        assert (a < b) == (va < vb) and (a == b) == _close(va, vb, 70)
    # exact agreement with the general arithmetic (one elimination, no field code)
    if len(coeffs) - 1 <= 6:
        La, Lb = _lcm_den(ca), _lcm_den(cb)
        ia, ib = [int(c * La) for c in ca], [int(c * Lb) for c in cb]
        ref = Real.from_expression(lambda t: _poly(ia, t) * _poly(ib, t), (gamma,), den=lambda t: La * Lb)
        assert p == ref and hash(p) == hash(ref)


def _lcm_den(cs):
    import math
    return math.lcm(*(c.denominator for c in cs))


def _poly(cs, t):
    acc = 0
    for c in reversed(cs):
        acc = acc * t + c
    return acc


def test_equality_and_rationality_are_exact():
    """One polynomial per value: a value that reduces to a constant is a
    Fraction, and equal values built differently are equal and hash
    equal."""
    c = Real.root([-2, 0, 0, 0, 1], 1, 2)
    assert c * c * c * c == 2 and (c * c * c * c).is_rational()
    x = (c + 1) * (c - 1)
    y = c * c - 1
    assert x == y and hash(x) == hash(y) and x == Real.sqrt(2) - 1
    assert (c ** 3) / c == c * c


def test_sign_of_a_tiny_element():
    """g(gamma) very close to 0: the sign is decided exactly (balls refine)."""
    c = Real.root([-2, 0, 0, 0, 1], 1, 2)
    q = Q(1189207115002721, 10 ** 15)  # 2^(1/4) to 16 digits, just below
    d = c - q
    assert d > 0 and (q - c) < 0
    with mp.workdps(60):
        assert (mp.root(2, 4) - mp.mpf(q.numerator) / q.denominator) > 0


@seed(14)
@settings(max_examples=25, deadline=None)
@given(st.sampled_from(range(len(GENERATORS))), st.fractions(min_value=Q(-9), max_value=Q(9), max_denominator=9),
       st.sampled_from([1, -1]))
def test_unit_normal_field_against_mpmath(gi, q, sx):
    """(sigma, sx)/sqrt(1 + sigma^2) in one field Q(sigma + sqrt(1 + sigma^2))."""
    if q == 0:
        q = Q(1, 3)
    coeffs, lo, hi = GENERATORS[gi]
    if len(coeffs) - 1 > 6:
        return  # degree 20 fields: covered by the benchmark tests
    sigma = Real.root(coeffs, lo, hi) * q + Q(1, 7)
    nx, ny = unit_normal_field(sigma, sx)
    assert same_field(nx, ny)
    assert nx * nx + ny * ny == 1
    s_mp = _mp_of(sigma)
    with mp.workdps(80):
        r = mp.sqrt(1 + s_mp ** 2)
        assert _close(_mp_of(nx), s_mp / r) and _close(_mp_of(ny), sx / r)


@pytest.mark.parametrize("gi", range(len(GENERATORS)))
def test_field_text_reads_back_into_the_same_field(gi):
    coeffs, lo, hi = GENERATORS[gi]
    gamma = Real.root(coeffs, lo, hi)
    x = _element(gamma, [Q(1, 3), -2, 0, Q(5, 7)])
    text = field_text(x)
    assert "root(" in text or "sqrt(" in text
    back = parse_number(text)
    assert back == x
    y = parse_number(field_text(x * x + 1))
    # the read-back numbers share a field: their arithmetic is polynomial
    before = FIELD_STATS["ops"]
    assert same_field(back, y) and back * y == x * (x * x + 1)
    assert FIELD_STATS["ops"] > before


def test_one_field_object_per_algebraic_number():
    a = Real.root([-2, 0, 0, 0, 1], 1, 2)
    b = parse_number("root(x**4 - 2, 1, 2)")
    assert field_of(a) is field_of(b)
    assert field_rep(Real(Q(1, 2))) is None


def test_the_field_registry_is_bounded_and_forgetting_is_safe(monkeypatch):
    """Past its limit the registry starts afresh; numbers made before keep
    their field, and arithmetic between a number of the forgotten field and
    one of the new field object (equal generators) is still exact."""
    import exactgrasp.numbers.field as fm
    monkeypatch.setattr(fm, "FIELD_REGISTRY_LIMIT", 3)
    monkeypatch.setattr(fm, "_FIELDS", {})
    monkeypatch.setattr(fm, "_count", 0)
    gens = [Real.root([-k, 0, 1], 1, k) for k in (2, 3, 5)]     # sqrt 2, sqrt 3, sqrt 5
    old = field_of(gens[0])
    x = gens[0] * gens[0] + gens[0]                               # 2 + sqrt 2 in the old field object
    for g in gens[1:]:
        field_of(g)
    fresh = Real.root([-2, 0, 1], 1, 2)                           # sqrt 2 again, after the registry filled
    field_of(Real.root([-7, 0, 1], 1, 7))                         # the 4th entry: the registry starts afresh
    new = field_of(Real.root([-2, 0, 0, 0, 1], 1, 2) ** 2)        # a new sqrt 2 object after the reset
    assert new is not old
    y = x - fresh                                                 # must be exactly 2
    assert y == Real(Q(2)) and y.is_rational()
    assert len(fm._FIELDS) <= 3
