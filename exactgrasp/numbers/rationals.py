"""The simplest rational in an interval (floor 2: numbers, no geometry).

One algorithm for every "pick a short rational between two numbers" need of
the library (isolating intervals, class representatives, offsets of a dual's
links): the Stern-Brocot descent with galloping runs, i.e. the continued
fraction of the interval's ends, found by comparisons only.  The result is
the rational of smallest denominator in the interval (and, among those, of
smallest absolute numerator), a canonical choice.

>>> simplest_between(Fraction(31, 100), Fraction(34, 100))
Fraction(1, 3)
>>> simplest_between(Fraction(2), Fraction(3), closed=False)
Fraction(5, 2)
>>> simplest_between(Fraction(-7, 3), Fraction(-2, 1))
Fraction(-2, 1)
"""
from __future__ import annotations

from fractions import Fraction

__all__ = ["simplest_between", "simplest_by_comparison"]


def simplest_between(lo, hi, closed: bool = True) -> Fraction:
    """The rational with the smallest denominator in [lo, hi] (``closed``)
    or in (lo, hi), lo <= hi rationals (lo < hi when open)."""
    lo, hi = Fraction(lo), Fraction(hi)
    if lo > hi or (not closed and lo == hi):
        raise ValueError("simplest_between: an empty interval")
    # the same answer as the comparison descent (simplest_by_comparison) on these ends, computed from the
    # ends' continued fractions directly: O(log) integer divisions instead of O(log^2) comparisons
    if lo < 0 < hi or (closed and (lo == 0 or hi == 0)):
        return Fraction(0)
    if hi <= 0:
        return -_simplest_pos(-hi, -lo, closed)
    return _simplest_pos(lo, hi, closed)


def _simplest_pos(lo: Fraction, hi: Fraction, closed: bool) -> Fraction:
    """simplest_between for 0 <= lo <= hi (lo < hi when open; lo > 0 when
    closed): the continued-fraction recursion, unrolled.  With fl the integer
    part of lo: the smallest integer of the interval if there is one, else
    fl + 1/x with x the simplest rational of the reciprocal interval
    (1/(hi - fl), 1/(lo - fl)) (closed ends stay closed)."""
    # convergent matrix: the result is (p0 * x + p1) / (q0 * x + q1) for the x still to find; the ends
    # as integer pairs ln/ld, hn/hd (positive denominators; no gcd on the way)
    p0, q0, p1, q1 = 1, 0, 0, 1
    ln, ld, hn, hd = lo.numerator, lo.denominator, hi.numerator, hi.denominator
    while True:
        fl = ln // ld
        if closed and ln == fl * ld:
            xn, xd = fl, 1
            break
        c = (fl + 1) * hd
        if c < hn or (closed and c == hn):
            xn, xd = fl + 1, 1
            break
        # lo and hi lie in [fl, fl + 1] with no integer strictly inside (open) / inside (closed)
        an, bn = hn - fl * hd, ln - fl * ld          # hi - fl = an/hd, lo - fl = bn/ld
        p0, q0, p1, q1 = p0 * fl + p1, q0 * fl + q1, p0, q0
        if bn == 0:
            # open at lo: x in (hd/an, infinity); its simplest member is the least integer above hd/an
            xn, xd = hd // an + 1, 1
            break
        ln, ld, hn, hd = hd, an, ld, bn               # (1/(hi - fl), 1/(lo - fl))
    return Fraction(p0 * xn + p1 * xd, q0 * xn + q1 * xd)


def simplest_by_comparison(where) -> Fraction:
    """The simplest rational q with ``where(q) == 0``, for a ``where`` that
    is -1 below an interval, 0 on it and 1 above it (an interval of positive
    length or a rational point).  Only ``where`` is evaluated: exact
    comparisons with the interval's ends, which may be any exact numbers."""
    # the integer part first: 0, then signs, then galloping on |q|
    c0 = where(Fraction(0))
    if c0 == 0:
        return Fraction(0)
    sign = 1 if c0 < 0 else -1  # the interval lies above 0 (sign 1) or below

    def w(q):  # where() in the positive half-line after mirroring
        return where(sign * q) * sign
    # Stern-Brocot on (0, inf): bounds a = p/q below, b above (b = 1/0 at first)
    a, b = (0, 1), (1, 0)
    while True:
        m = (a[0] + b[0], a[1] + b[1])
        c = w(Fraction(*m))
        if c == 0:
            return sign * Fraction(*m)
        if c < 0:  # m below the interval: move a towards b as far as possible
            k = _gallop(lambda k: w(Fraction(a[0] + k * b[0], a[1] + k * b[1])) < 0)
            a = (a[0] + k * b[0], a[1] + k * b[1])
        else:
            k = _gallop(lambda k: w(Fraction(b[0] + k * a[0], b[1] + k * a[1])) > 0)
            b = (b[0] + k * a[0], b[1] + k * a[1])


def _gallop(ok) -> int:
    """The largest k >= 1 with ok(k), for ok monotone (true, then false) and
    ok(1) true."""
    k = 1
    while ok(2 * k):
        k *= 2
    lo, hi = k, 2 * k
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if ok(mid):
            lo = mid
        else:
            hi = mid
    return lo
