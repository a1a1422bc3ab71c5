"""Exact orientations on S^1 (floor 2: numbers, no geometry).

An :class:`Orientation` is an angle kept as a direction vector ``(x, y)``,
``(x, y) != (0, 0)``, up to positive scaling: the angle is ``atan2(y, x)``.
Coordinates are exact numbers (int, Fraction or :class:`~exactgrasp.numbers.Real`),
so the angle is never rounded.  Sums and differences of angles are products of
the direction vectors as complex numbers; for rational directions these are
Gaussian integers and every operation stays in integer arithmetic.

Angles are compared in the cyclic order of [0, 2 pi) (``angle_key`` order);
intervals of S^1 are counter-clockwise from ``start`` to ``end``.  Angles
follow docs/conventions.md: the counter-clockwise rotation of the part.
"""
from __future__ import annotations

import math
from fractions import Fraction
from functools import total_ordering
from math import gcd

from .real import Real, certified_sign, as_real

__all__ = ["Orientation", "Interval", "ZERO", "PI", "HALF_PI", "ccw_between", "ccw_precedes", "ccw_sort_key",
           "arc_intersection", "display_measure_degrees"]


def _is_rat(v) -> bool:
    return isinstance(v, (int, Fraction)) or (isinstance(v, Real) and v.is_rational())


def _rat(v):
    return v.to_fraction() if isinstance(v, Real) else v


def _sgn(v) -> int:
    if isinstance(v, Real):
        return v.sign()
    return (v > 0) - (v < 0)


def _cross(ax, ay, bx, by) -> int:
    if type(ax) is int and type(ay) is int and type(bx) is int and type(by) is int:
        v = ax * by - ay * bx
        return (v > 0) - (v < 0)
    return certified_sign(lambda a, b, c, d: a * d - b * c, ax, ay, bx, by)


def _dot(ax, ay, bx, by) -> int:
    if type(ax) is int and type(ay) is int and type(bx) is int and type(by) is int:
        v = ax * bx + ay * by
        return (v > 0) - (v < 0)
    return certified_sign(lambda a, b, c, d: a * c + b * d, ax, ay, bx, by)


@total_ordering
class Orientation:
    """An exact angle, ``atan2(y, x)``.

    Ordering (``<``) is that of the representative in [0, 2 pi).

    >>> a = Orientation(3, 4); b = Orientation(-4, 3)
    >>> b - a == Orientation(0, 1)          # they differ by exactly 90 degrees
    True
    >>> round((a + b).degrees(), 6)
    196.260205
    >>> str(Orientation(2, 0)), str(Orientation.atan(Fraction(1, 4)))
    ('atan2(0, 1)', 'atan2(1, 4)')
    """

    __slots__ = ("x", "y", "_canon", "_pi")

    def __init__(self, x, y):
        if _is_rat(x) and _is_rat(y):
            x, y = _rat(x), _rat(y)
            if isinstance(x, Fraction) or isinstance(y, Fraction):
                fx, fy = Fraction(x), Fraction(y)
                den = fx.denominator * fy.denominator // gcd(fx.denominator, fy.denominator)
                x, y = int(fx * den), int(fy * den)
            g = gcd(x, y)
            if g == 0:
                raise ValueError("Orientation of the zero vector")
            if g != 1:
                x, y = x // g, y // g
        else:
            if _sgn(x) == 0 and _sgn(y) == 0:
                raise ValueError("Orientation of the zero vector")
            if _is_rat(x):
                x = _rat(x)
            if _is_rat(y):
                y = _rat(y)
        self.x, self.y = x, y
        self._canon = None
        self._pi = None

    # ------------------------------------------------------------- makers
    @classmethod
    def atan(cls, mu) -> "Orientation":
        """atan(mu) for an exact mu (the friction half-angle alpha)."""
        return cls(1, mu)

    @classmethod
    def from_degrees_exact(cls, k: int) -> "Orientation":
        """Multiples of 90 degrees exactly."""
        return [ZERO, HALF_PI, PI, -HALF_PI][(k // 90) % 4] if k % 90 == 0 else None

    # ------------------------------------------------------------ queries
    def is_rational(self) -> bool:
        return type(self.x) is int and type(self.y) is int

    def half(self) -> int:
        """0 when the angle is in [0, pi), 1 when in [pi, 2 pi)."""
        sy = _sgn(self.y)
        if sy > 0 or (sy == 0 and _sgn(self.x) > 0):
            return 0
        return 1

    @classmethod
    def _from_ints(cls, x: int, y: int) -> "Orientation":
        """Fast constructor for integer directions (not both zero)."""
        o = cls.__new__(cls)
        g = gcd(x, y)
        if g != 1:
            x, y = x // g, y // g
        o.x, o.y, o._canon, o._pi = x, y, None, None
        return o

    def _cmp(self, other: "Orientation") -> int:
        if self is other:
            return 0
        ax, ay, bx, by = self.x, self.y, other.x, other.y
        if type(ax) is int and type(ay) is int and type(bx) is int and type(by) is int:
            h1 = 0 if (ay > 0 or (ay == 0 and ax > 0)) else 1
            h2 = 0 if (by > 0 or (by == 0 and bx > 0)) else 1
            if h1 != h2:
                return -1 if h1 < h2 else 1
            v = ax * by - ay * bx
            return (v < 0) - (v > 0)
        h1, h2 = self.half(), other.half()
        if h1 != h2:
            return -1 if h1 < h2 else 1
        c = _cross(self.x, self.y, other.x, other.y)
        return -c  # cross > 0: other is counter-clockwise of self, so self < other

    def __eq__(self, other):
        if self is other:
            return True
        if not isinstance(other, Orientation):
            return NotImplemented
        ax, ay, bx, by = self.x, self.y, other.x, other.y
        if type(ax) is int and type(ay) is int and type(bx) is int and type(by) is int:
            return ax == bx and ay == by
        return _cross(self.x, self.y, other.x, other.y) == 0 and _dot(self.x, self.y, other.x, other.y) > 0

    def __lt__(self, other):
        if not isinstance(other, Orientation):
            return NotImplemented
        return self._cmp(other) < 0

    def __hash__(self):
        # canonical key: (sign of x, slope y/x) or (0, sign of y); a rational
        # slope is a Fraction whatever the coordinates, so equal orientations
        # hash equal (Real hashes a rational like the Fraction it equals)
        if self._canon is None:
            sx = _sgn(self.x)
            if sx == 0:
                self._canon = (0, _sgn(self.y))
            elif self.is_rational():
                self._canon = (sx, Fraction(self.y, self.x))
            else:
                k = as_real(self.y) / as_real(self.x)
                self._canon = (sx, k.to_fraction() if k.is_rational() else k)
        return hash(self._canon)

    # ---------------------------------------------------------- arithmetic
    def __add__(self, other: "Orientation") -> "Orientation":
        a, b, c, d = self.x, self.y, other.x, other.y
        return Orientation(a * c - b * d, a * d + b * c)

    def __sub__(self, other: "Orientation") -> "Orientation":
        a, b, c, d = self.x, self.y, other.x, other.y
        return Orientation(a * c + b * d, b * c - a * d)

    def __neg__(self) -> "Orientation":
        return Orientation(self.x, -self.y)

    def simplified(self) -> "Orientation":
        """The same angle with integer coordinates when its direction is
        rational (an algebraic computation; cheap for rational input)."""
        if self.is_rational():
            return self
        sx = _sgn(self.x)
        if sx == 0:
            return Orientation(0, _sgn(self.y))
        k = as_real(self.y) / as_real(self.x)
        if not k.is_rational():
            return self
        q = k.to_fraction()
        return Orientation(sx * q.denominator, sx * q.numerator)

    def plus_pi(self) -> "Orientation":
        """The opposite angle; cached both ways, so that
        ``o.plus_pi().plus_pi() is o`` (identity lets caches keyed on objects
        survive the upper/lower jaw flip)."""
        if self._pi is not None:
            return self._pi
        x, y = self.x, self.y
        if type(x) is int and type(y) is int:  # already reduced
            o = Orientation.__new__(Orientation)
            o.x, o.y, o._canon = -x, -y, None
        else:
            o = Orientation(-x, -y)
        o._pi = self
        self._pi = o
        return o

    def halved(self) -> "Orientation":
        """The angle phi/2 where phi is this angle's representative in [0, 2 pi)."""
        x, y = as_real(self.x), as_real(self.y)
        r = Real.sqrt(x * x + y * y)
        if self.half() == 0:
            return Orientation(r + x, y) if _sgn(self.y) != 0 else Orientation(1, 0)
        if _sgn(self.y) == 0:
            return Orientation(0, 1)
        return Orientation(-(r + x), -y)

    def times(self, k: int) -> "Orientation":
        """k times this angle (any integer k)."""
        if k == 0:
            return ZERO
        if k < 0:
            return (-self).times(-k)
        acc = self
        for _ in range(k - 1):
            acc = acc + self
        return acc

    # ----------------------------------------------------------- display
    def radians(self) -> float:
        """Float radians in [0, 2 pi), for display only (correctly rounded,
        like :meth:`degrees`)."""
        return _display_angle(self, False)

    def degrees(self) -> float:
        """Float degrees in [0, 360), for display only: the exact angle
        rounded to the nearest double (so atan2(sqrt(3), 1) is 60.0, not
        59.99999999999999), for coordinates of any size.  An angle a hair
        below 360 that would round to 360.0 is shown as the largest double
        below 360, so that the order of angles is kept."""
        return _display_angle(self, True)

    def __str__(self):
        return f"atan2({self.y}, {self.x})"

    def __repr__(self):
        return f"Orientation({self.y!s} / {self.x!s}: {self.degrees():.6f} deg)"


def _arb_of(v, prec):
    import flint

    if isinstance(v, int):
        return flint.arb(v)
    if isinstance(v, Fraction):
        return flint.arb(flint.fmpq(v.numerator, v.denominator))
    return v._ball(prec)


_AXES = {(1, 0): 0, (0, 1): 90, (-1, 0): 180, (0, -1): 270, (1, 1): 45, (-1, 1): 135, (-1, -1): 225, (1, -1): 315}


def _display_angle(o, degrees: bool) -> float:
    """atan2(y, x) in [0, 360) degrees (or [0, 2 pi) radians) rounded to the
    nearest double, from arb balls of the exact coordinates: the precision
    doubles until both ends of the ball round to the same double.  Display
    only; nothing is decided with it."""
    import flint

    sx, sy = _sgn(o.x), _sgn(o.y)
    if sx == 0 or sy == 0 or (_is_rat(o.x) and _is_rat(o.y) and abs(_rat(o.x)) == abs(_rat(o.y))):
        k = _AXES[(sx, sy)]
        return float(k) if degrees else math.radians(k)
    upper = 360.0 if degrees else 2 * math.pi
    lower_half = sy > 0
    old = flint.ctx.prec
    prec = 64
    try:
        while True:
            flint.ctx.prec = prec + 24
            a = flint.arb.atan2(_arb_of(o.y, prec), _arb_of(o.x, prec))
            if not lower_half:
                a = a + 2 * flint.arb.pi()
            if degrees:
                a = a * 180 / flint.arb.pi()
            lo, hi = float(a.lower()), float(a.upper())
            if lo == hi or prec >= 4096:
                v = lo if lo == hi else float(a.mid())
                break
            prec *= 2
    finally:
        flint.ctx.prec = old
    if v >= upper:
        return math.nextafter(upper, 0.0)
    return max(v, 0.0)


ZERO = Orientation(1, 0)
HALF_PI = Orientation(0, 1)
PI = Orientation(-1, 0)


def ccw_between(a: Orientation, x: Orientation, b: Orientation) -> bool:
    """True when x lies in the counter-clockwise half-open arc [a, b).
    For a == b the arc is the whole circle."""
    if a == b:
        return True
    if a < b:
        return not (x < a) and x < b
    return not (x < a) or x < b


def ccw_precedes(base: Orientation, a: Orientation, b: Orientation) -> bool:
    """a comes strictly before b counter-clockwise from base (base is at
    position 0, every position in [0, 2 pi)).  Comparisons only: no new
    numbers are constructed."""
    return not b == base and not a == b and ccw_between(base, a, b)


def ccw_sort_key(base: Orientation):
    """A sort key ordering orientations counter-clockwise from base."""
    from functools import cmp_to_key
    return cmp_to_key(lambda a, b: -1 if ccw_precedes(base, a, b) else (1 if ccw_precedes(base, b, a) else 0))


def arc_intersection(lo: Orientation, hi: Orientation, s: Orientation, e: Orientation):
    """The open arc (lo, hi) intersected with the half-open arc [s, e) (both
    proper arcs), as a list of at most two arcs (a, b) in counter-clockwise
    order from s.  Decided by comparisons only."""
    out = []

    def first_end(a):  # the first of hi, e met going counter-clockwise from a
        return hi if (hi == e or ccw_between(a, hi, e)) else e
    if not s == lo and ccw_between(lo, s, hi):      # s lies inside (lo, hi)
        b = first_end(s)
        out.append((s, b))
    if ccw_between(s, lo, e):                        # lo lies in [s, e)
        b = first_end(lo)
        if not lo == b:
            out.append((lo, b))
    return out


def display_measure_degrees(a: Orientation, b: Orientation) -> float:
    """Measure of the ccw arc [a, b) in degrees, in floats, for display only
    (an exact difference of algebraic angles is costly and not needed here)."""
    d = (b.degrees() - a.degrees()) % 360.0
    if d == 0.0 and not a == b:
        return (b - a).degrees() or 360.0
    return d


class Interval:
    """A counter-clockwise arc ``[start, end)`` of S^1 (``start == end`` with
    ``full=True`` is the whole circle)."""

    __slots__ = ("start", "end", "full")

    def __init__(self, start: Orientation, end: Orientation, full: bool = False):
        self.start, self.end, self.full = start, end, full
        if start == end and not full:
            raise ValueError("empty interval")

    def measure(self) -> Orientation:
        """The measure as an angle in (0, 2 pi) (undefined for the full circle)."""
        return self.end - self.start

    def contains(self, x: Orientation) -> bool:
        return self.full or ccw_between(self.start, x, self.end)

    def measure_lt(self, other: "Interval") -> bool:
        """|self| < |other|, exactly."""
        if self.full:
            return False
        if other.full:
            return True
        return self.measure() < other.measure()

    def midpoint(self) -> Orientation:
        if self.full:
            return self.start.plus_pi()
        return self.start + self.measure().halved()

    def __eq__(self, other):
        return isinstance(other, Interval) and self.full == other.full and self.start == other.start and self.end == other.end

    def __hash__(self):
        return hash((self.start, self.end, self.full))

    def __repr__(self):
        return f"Interval([{self.start.degrees():.4f}, {self.end.degrees():.4f}) deg)"
