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
from ..numbers.orientation import ccw_between, simplest_slope_between

__all__ = ["nice_direction"]

_AXES = [(1, 0), (0, 1), (-1, 0), (0, -1)]
_DIAG = [(1, 1), (-1, 1), (-1, -1), (1, -1)]


def _inside(lo, x, hi):
    return not x == lo and ccw_between(lo, x, hi)


def nice_direction(lo: Orientation, hi: Orientation) -> Orientation:
    """The simplest rational direction strictly inside the open ccw arc (lo, hi)
    (lo == hi: the circle minus lo)."""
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
    # ... else the Stern-Brocot descent with galloping runs on exact comparisons
    a, b = (0, 1), (1, 0)          # left bound p/q = 0/1, right bound 1/0 (as (p, q))

    def cmp(p, qq):
        """-1 if direction (qq, p) is clockwise of the arc (below lo), 1 if
        counter-clockwise of it (at or above hi), 0 if inside."""
        o = Orientation(qq, p)
        if _inside(lo, o, hi):
            return 0
        return -1 if (o < lo or o == lo) else 1

    while True:
        m = (a[0] + b[0], a[1] + b[1])
        c = cmp(*m)
        if c == 0:
            break
        if c < 0:      # too small: move the left bound right, by as many steps as possible
            k = _gallop(lambda k: cmp(a[0] + k * b[0], a[1] + k * b[1]) < 0)
            a = (a[0] + k * b[0], a[1] + k * b[1])
        else:
            k = _gallop(lambda k: cmp(b[0] + k * a[0], b[1] + k * a[1]) > 0)
            b = (b[0] + k * a[0], b[1] + k * a[1])
    o = Orientation(m[1], m[0])
    for _ in range(q):
        o = _quarter(o, 1)
    return o


def _gallop(ok):
    """Largest k >= 1 with ok(k) (ok is monotone: true then false)."""
    k = 1
    while ok(2 * k):
        k *= 2
    lo, hi = k, 2 * k  # ok(lo), not ok(hi)
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if ok(mid):
            lo = mid
        else:
            hi = mid
    return lo


def _quarter(o: Orientation, s: int) -> Orientation:
    """o rotated by s quarter turns (s = +1 or -1), exactly."""
    return Orientation(-o.y, o.x) if s > 0 else Orientation(o.y, -o.x)
