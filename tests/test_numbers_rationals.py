"""The one simplest-rational algorithm (exactgrasp.numbers.rationals),
checked against a brute-force search over denominators."""
import math
from fractions import Fraction

from hypothesis import given, settings
from hypothesis import strategies as st

from exactgrasp.numbers import Real, rational_between
from exactgrasp.numbers.rationals import simplest_between, simplest_by_comparison


def _brute(lo, hi, closed):
    d = 1
    while True:
        n = math.floor(lo * d) if closed else math.floor(lo * d) + 1
        for m in (n, n + 1):
            q = Fraction(m, d)
            if (lo <= q <= hi) if closed else (lo < q < hi):
                cands = [Fraction(k, d) for k in range(m - 2, m + 3)
                         if ((lo <= Fraction(k, d) <= hi) if closed else (lo < Fraction(k, d) < hi))]
                return min(cands, key=lambda c: (abs(c.numerator), c))
        d += 1


fracs = st.fractions(min_value=-50, max_value=50, max_denominator=400)


@settings(max_examples=200, deadline=None, derandomize=True)
@given(a=fracs, w=st.fractions(min_value=Fraction(1, 10 ** 4), max_value=3, max_denominator=10 ** 4),
       closed=st.booleans())
def test_smallest_denominator_then_smallest_numerator(a, w, closed):
    b = a + w
    q = simplest_between(a, b, closed=closed)
    assert (a <= q <= b) if closed else (a < q < b)
    assert q == _brute(a, b, closed)


def test_closed_ends_and_examples():
    assert simplest_between(Fraction(2), Fraction(3)) == 2
    assert simplest_between(Fraction(2), Fraction(3), closed=False) == Fraction(5, 2)
    assert simplest_between(Fraction(-1, 3), Fraction(1, 3)) == 0
    assert simplest_between(Fraction(355, 113), Fraction(22, 7)) == Fraction(22, 7)
    assert simplest_between(Fraction(10 ** 30 + 1, 10 ** 30), Fraction(10 ** 30 + 2, 10 ** 30)) > 1


def test_irrational_ends_by_comparison():
    lo, hi = Real.sqrt(2), Real.sqrt(3)
    q = simplest_by_comparison(lambda x: -1 if x <= lo else (1 if x >= hi else 0))
    assert q == Fraction(3, 2)
    # a narrow window around pi's convergent 355/113 (by mpmath-free bounds)
    r = rational_between(Real.root([-2, 0, 0, 1], 1, 2), Real.root([-2, 0, 0, 1], 1, 2) + Fraction(1, 10 ** 6))
    c = Real.root([-2, 0, 0, 1], 1, 2)
    assert c < r < c + Fraction(1, 10 ** 6)
    assert r.denominator < 10 ** 4  # the simplest one: a continued-fraction convergent


big = st.fractions(min_value=-10 ** 12, max_value=10 ** 12, max_denominator=10 ** 15)


@settings(max_examples=300, deadline=None, derandomize=True)
@given(a=big, b=big, closed=st.booleans(), snap=st.sampled_from(["none", "lo", "hi", "both", "near"]))
def test_continued_fraction_equals_comparison_descent(a, b, closed, snap):
    """simplest_between computes from the ends' continued fractions; the
    comparison descent (simplest_by_comparison, the definition by the
    Stern-Brocot tree) must give the same rational on every interval,
    with integer ends, huge ends and tiny widths."""
    lo, hi = min(a, b), max(a, b)
    if snap in ("lo", "both"):
        lo = Fraction(math.floor(lo))
    if snap in ("hi", "both"):
        hi = Fraction(math.ceil(hi))
    if snap == "near":
        hi = lo + Fraction(1, 10 ** 20)
    if not closed and lo == hi:
        hi = lo + 1
    ref = simplest_by_comparison(lambda q: -1 if (q < lo if closed else q <= lo) else
                                 (1 if (q > hi if closed else q >= hi) else 0))
    assert simplest_between(lo, hi, closed=closed) == ref
