"""Nice exact action angles: the simplest rational direction inside an arc.

A decimal number of degrees is generally not an exact orientation (tan of
almost every rational number of degrees is irrational), so an action is
reported as a rational direction ``atan2(p, q)`` with small integers: a
multiple of 90 degrees or of 45 degrees when one lies in the arc, otherwise
the direction whose slope is the simplest fraction (smallest numerator and
denominator, Stern-Brocot tree) strictly inside the arc.  Every decision is an
exact comparison of orientations.

>>> from exactgrasp.numbers import Orientation
>>> str(nice_direction(Orientation(10, 1), Orientation(10, 3)))   # (5.7, 16.7) deg
'atan2(1, 4)'
>>> str(nice_direction(Orientation(1, -1), Orientation(1, 1)))     # contains 0 deg
'atan2(0, 1)'
"""
from __future__ import annotations

from ..numbers import Orientation
from ..numbers.orientation import ccw_between, simplest_direction_between, simplest_slope_between
from ..numbers.rationals import simplest_by_comparison

__all__ = ["nice_direction"]

_AXES = [(1, 0), (0, 1), (-1, 0), (0, -1)]
_DIAG = [(1, 1), (-1, 1), (-1, -1), (1, -1)]


def _inside(lo, x, hi):
    return not x == lo and ccw_between(lo, x, hi)


def nice_direction(lo: Orientation, hi: Orientation) -> Orientation:
    """The simplest rational direction strictly inside the open ccw arc (lo, hi)
    (lo == hi: the circle minus lo).  Angle balls decide first
    (:func:`~exactgrasp.numbers.orientation.simplest_direction_between`: the
    same answer, and an end kept as a difference of algebraic angles is never
    built); exact comparisons when they cannot."""
    if lo is not hi:
        fast = simplest_direction_between(lo, hi)
        if fast is not None:
            return Orientation._from_ints(*fast)
    for x, y in _AXES + _DIAG:
        o = Orientation(x, y)
        if _inside(lo, o, hi):
            return o
    # the arc lies inside one open 45-degree sector; rotate its quadrant to
    # the first one by quarter turns (exact integer swaps)
    q = 0
    while not (ccw_between(Orientation(1, 0), lo, Orientation(0, 1))):
        lo, hi = _quarter(lo, -1), _quarter(hi, -1)
        q += 1
    # slopes y/x in (0, inf): certified by balls when they decide it (the same
    # answer as the descent below, see simplest_slope_between) ...
    fast = simplest_slope_between(lo, hi)
    if fast is not None:
        o = Orientation(fast.denominator, fast.numerator)
        for _ in range(q):
            o = _quarter(o, 1)
        return o
    # ... else the Stern-Brocot descent of numbers.rationals on exact comparisons

    def where(t):
        """-1 if the direction of slope t is clockwise of the arc (at or
        below lo), 1 if counter-clockwise of it (at or above hi), 0 inside."""
        if t <= 0:
            return -1
        o = Orientation(t.denominator, t.numerator)
        if _inside(lo, o, hi):
            return 0
        return -1 if (o < lo or o == lo) else 1

    m = simplest_by_comparison(where)
    m = (m.numerator, m.denominator)
    o = Orientation(m[1], m[0])
    for _ in range(q):
        o = _quarter(o, 1)
    return o


def _quarter(o: Orientation, s: int) -> Orientation:
    """o rotated by s quarter turns (s = +1 or -1), exactly."""
    return Orientation(-o.y, o.x) if s > 0 else Orientation(o.y, -o.x)
