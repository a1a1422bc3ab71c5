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

from .field import same_field
from .real import Real, ball_sign, certified_sign, as_real, ball_to_float, expression_sign, to_ball, working_precision, same_quadratic_field

__all__ = ["Orientation", "Interval", "ZERO", "PI", "HALF_PI", "ccw_between", "ccw_precedes", "ccw_sort_key", "OrderKey",
           "simplest_direction_between", "minus_turn",
           "arc_intersection", "display_measure_degrees", "display_end_degrees", "maybe_multiple_of_2pi", "measure_cmp", "measure",
           "sums_equal", "ball_direction_outside", "kept_sum", "kept_negation", "plain_rational"]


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


def _cross_ball_sign(ax, ay, bx, by):
    """The sign of the cross product when arb balls decide it (64, then 160
    bits), else None: the filter half of :func:`_cross`, for callers that have
    a cheaper exact test than the cross product when it is (probably) zero.
    The one counted filter (:func:`exactgrasp.numbers.real.ball_sign`)."""
    return ball_sign(_cross_expr, (ax, ay, bx, by), (64, 160))


def _cross_expr(a, b, c, d):
    return a * d - b * c


def _dot_expr(a, b, c, d):
    return a * c + b * d


def _dot_ball_negative(ax, ay, bx, by) -> bool:
    """True when arb balls show the dot product is negative (False: not shown)."""
    return ball_sign(_dot_expr, (ax, ay, bx, by), (64,)) == -1


def _dot(ax, ay, bx, by) -> int:
    if type(ax) is int and type(ay) is int and type(bx) is int and type(by) is int:
        v = ax * bx + ay * by
        return (v > 0) - (v < 0)
    return certified_sign(lambda a, b, c, d: a * c + b * d, ax, ay, bx, by)


def _slope(x, y):
    """y / x (x != 0) exactly: closed form in one quadratic field, else one
    elimination (:meth:`Real.from_expression`), never a chain of pairwise
    operations."""
    if _is_rat(x) or _is_rat(y) or same_quadratic_field([as_real(x), as_real(y)]) or same_field(x, y):
        return as_real(y) / as_real(x)
    return Real.from_expression(lambda a, b: b, (x, y), den=lambda a, b: a)


def _direction_of_key(key):
    """The canonical direction (:meth:`Orientation.direction`) from the
    key (sign of x, slope y/x) or (0, sign of y): no new elimination, at
    most the inverse of the slope (its minimal polynomial reversed)."""
    sx, t = key
    if sx == 0:
        return 0, t
    if isinstance(t, Fraction):
        return sx * t.denominator, sx * t.numerator
    sy = t.sign() * sx  # direction = |x| (sx, sx t)
    if t.is_rational():
        q = t.to_fraction()
        return sx * q.denominator, sx * q.numerator
    if abs(t) > 1:
        return sx, t if sx > 0 else -t
    u = t.inverse()  # direction = |y| (sy u, sy)
    return (u if sy > 0 else -u), sy


def _sum_x(ax, ay, bx, by):
    return ax * bx - ay * by


def _sum_y(ax, ay, bx, by):
    return ax * by + ay * bx


def _diff_x(ax, ay, bx, by):
    return ax * bx + ay * by


def _diff_y(ax, ay, bx, by):
    return ay * bx - ax * by


def _product(a, b, conjugate: bool):
    """a + b (or a - b) for orientations with an algebraic direction, built
    on their canonical directions: the signs of the product's coordinates
    from the certified filter and its slope in *one* elimination
    (:meth:`Real.from_expression`, at most two algebraic variables), so the
    result is born in canonical form.  Building the product's coordinates
    by pairwise arithmetic and dividing them later costs eliminations of
    the product of their (much higher) degrees."""
    fx, fy = (_diff_x, _diff_y) if conjugate else (_sum_x, _sum_y)
    args = a.direction() + b.direction()
    if all(_is_rat(v) for v in args):
        qs = [_rat(v) for v in args]
        return Orientation(fx(*qs), fy(*qs))
    sx, sy = certified_sign(fx, *args), certified_sign(fy, *args)
    if sx == 0 or sy == 0:
        return Orientation(sx, sy)
    t = Real.from_expression(fy, args, den=fx)
    if t.is_rational():
        return Orientation(sx, sx * t.to_fraction())
    o = Orientation(sx, t if sx > 0 else -t)
    o._canon = (sx, t)
    return o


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

    __slots__ = ("x", "y", "_canon", "_pi", "_deg", "_dir")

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
        if type(self) is _Difference or type(other) is _Difference:
            return _difference_cmp(self, other)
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
        c = _cross_ball_sign(self.x, self.y, other.x, other.y)
        if c is None:
            # same half-plane and the balls cannot separate them: equal
            # orientations are told by their canonical keys (one exact slope
            # each, cached) instead of an exact cross product of algebraic
            # coordinates, whose degree is the product of theirs; first the
            # cheap exact test of a rational ratio (antipodal edges of a
            # centrally symmetric part, vectors scaled by rationals)
            if _rational_multiple(self, other):
                return 0
            if self._key() == other._key():
                return 0
            c = _cross(self.x, self.y, other.x, other.y)
        return -c  # cross > 0: other is counter-clockwise of self, so self < other

    def __eq__(self, other):
        if self is other:
            return True
        if not isinstance(other, Orientation):
            return NotImplemented
        if type(self) is _Difference or type(other) is _Difference:
            return _difference_cmp(self, other) == 0
        ax, ay, bx, by = self.x, self.y, other.x, other.y
        if type(ax) is int and type(ay) is int and type(bx) is int and type(by) is int:
            return ax == bx and ay == by
        if _cross_ball_sign(ax, ay, bx, by) is not None:
            return False
        if _dot_ball_negative(ax, ay, bx, by):
            return False  # opposite directions (theta and theta + pi)
        if _rational_multiple(self, other):
            return True
        return self._key() == other._key()

    def __lt__(self, other):
        if not isinstance(other, Orientation):
            return NotImplemented
        return self._cmp(other) < 0

    def __hash__(self):
        return hash(self._key())

    def _key(self):
        """Canonical key: (sign of x, slope y/x) or (0, sign of y), computed
        once.  Equal orientations have equal keys and vice versa; a rational
        slope is a Fraction whatever the coordinates, so equal orientations
        hash equal (Real hashes a rational like the Fraction it equals)."""
        if self._canon is None:
            sx = _sgn(self.x)
            if sx == 0:
                self._canon = (0, _sgn(self.y))
            elif self.is_rational():
                self._canon = (sx, Fraction(self.y, self.x))
            else:
                k = slope(self.x, self.y)
                self._canon = (sx, k.to_fraction() if k.is_rational() else k)
        return self._canon

    def direction(self):
        """The canonical direction vector ``(X, Y)`` of this angle, one per
        angle (docs/number-grammar.md): the primitive integer vector when
        the slope is rational (``(3232, 433)``, ``(0, 1)``); otherwise the
        vector scaled by a positive number so that its coordinate of smaller
        modulus is +1 or -1 (the other coordinate is then irrational, of
        modulus above 1).  It is what :func:`str` prints, so equal
        orientations print equal strings however they were built.

        >>> Orientation(Real.sqrt(2), Real.sqrt(2)).direction()
        (1, 1)
        >>> [str(c) for c in Orientation(2 * Real.sqrt(3), 2).direction()]
        ['sqrt(3)', '1']
        >>> str(Orientation(Real.sqrt(6) / 2, Real.sqrt(2) / 2))
        'atan2(1, sqrt(3))'
        """
        d = getattr(self, "_dir", None)
        if d is None:
            d = self._dir = _direction_of_key(self._key())
        return d

    # ---------------------------------------------------------- arithmetic
    def __add__(self, other: "Orientation") -> "Orientation":
        if type(other) is _Difference:
            return kept_sum(self, other)
        a, b, c, d = self.x, self.y, other.x, other.y
        if type(a) is int and type(b) is int and type(c) is int and type(d) is int:
            return Orientation(a * c - b * d, a * d + b * c)
        return _product(self, other, False)

    def __sub__(self, other: "Orientation") -> "Orientation":
        if type(other) is _Difference:
            return _Difference(self, other)
        a, b, c, d = self.x, self.y, other.x, other.y
        if type(a) is int and type(b) is int and type(c) is int and type(d) is int:
            return Orientation(a * c + b * d, b * c - a * d)
        return _Difference(self, other)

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

    def angle_ball(self, prec: int = 64):
        """An arb ball containing a real number congruent to this angle
        modulo 2 pi (a certified enclosure for filters; not reduced to
        [0, 2 pi): use :func:`maybe_multiple_of_2pi` on differences).  Built
        from the coordinate balls by the well-conditioned one of atan(y/x)
        and atan(x/y), so it works for any exponent (no Python floats)."""
        import flint
        cache = self._angle_cache()
        b = cache.get(prec)
        if b is not None:
            return b
        p = prec
        while True:
            with working_precision(p + 16):
                X, Y = to_ball(self.x, p), to_ball(self.y, p)
                pi = flint.arb.pi()
                if abs(X) > abs(Y) and (X > 0 or X < 0):
                    b = (Y / X).atan() + (0 if X > 0 else pi)
                elif Y > 0 or Y < 0:
                    b = (pi / 2 if Y > 0 else -pi / 2) - (X / Y).atan()
                elif X > 0 or X < 0:
                    b = (Y / X).atan() + (0 if X > 0 else pi)
                else:
                    b = None
            if b is not None and b.is_finite():
                cache[prec] = b
                return b
            p *= 2

    def _angle_cache(self):
        c = _ANGLE_BALLS.get(id(self))
        if c is None or c[0] is not self:
            if len(_ANGLE_BALLS) > 50000:
                _ANGLE_BALLS.clear()
            c = (self, {})
            _ANGLE_BALLS[id(self)] = c
        return c[1]

    # ----------------------------------------------------------- display
    def _turn_ball(self, prec: int, scale=None):
        """An arb ball of the representative in [0, 2 pi) (times ``scale``)."""
        import flint
        b = self.angle_ball(prec)
        with working_precision(prec + 16):
            pi = flint.arb.pi()
            h = self.half()
            if h == 0 and b.mid() < -1:
                b = b + 2 * pi
            elif h == 1 and b.mid() < 1.5:
                b = b + 2 * pi
            if scale is not None:
                b = b * scale(pi)
        return b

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
        d = getattr(self, "_deg", None)
        if d is None:
            d = self._deg = _display_angle(self, True)
        return d

    def __str__(self):
        """``atan2(Y, X)`` of the canonical direction (:meth:`direction`)."""
        from .real import unlimited_int_str
        X, Y = self.direction()
        with unlimited_int_str():  # exact output has no digit limit
            return f"atan2({Y}, {X})"

    def __repr__(self):
        return f"Orientation({self.y!s} / {self.x!s}: {self.degrees():.6f} deg)"


class _Difference(Orientation):
    """``a - b`` for orientations with algebraic directions, kept as the pair
    (a, b): comparisons with other angles are decided as comparisons of ccw
    measures (angle balls first, ties by :func:`sums_equal`), so differences
    that are only compared (the lengths of the planner's hulls) are never
    built.  Reading ``x`` or ``y`` (or printing) builds the exact direction
    once (:func:`_product`)."""

    __slots__ = ("_a", "_b", "_xy", "_bound")

    def __init__(self, a: Orientation, b: Orientation):
        self._a, self._b, self._xy = a, b, None
        self._canon = self._pi = None
        self._bound = None

    def _force(self):
        if self._xy is None:
            o = _product(self._a, self._b, True)
            self._xy = (o.x, o.y)
            if o._canon is not None:
                self._canon = o._canon
        return self._xy

    @property
    def x(self):
        return self._force()[0]

    @property
    def y(self):
        return self._force()[1]

    def half(self) -> int:
        """0 when the angle a - b, the ccw measure of [b, a), is below pi."""
        a, b = self._a, self._b
        if a == b:
            return 0
        return 0 if measure_cmp(b, a, ZERO, PI) < 0 else 1

    def angle_ball(self, prec: int = 64):
        cache = self._angle_cache()
        b = cache.get(prec)
        if b is None:
            with working_precision(prec + 16):
                b = cache[prec] = self._a.angle_ball(prec) - self._b.angle_ball(prec)
        return b

    def degrees(self) -> float:
        """Float degrees in [0, 360) for display, from angle balls (the
        difference is not built)."""
        if self._xy is not None or self._a == self._b:
            return Orientation.degrees(self) if self._xy is not None else 0.0
        return display_measure_degrees(self._b, self._a)

    def __sub__(self, other: "Orientation") -> "Orientation":
        """(a - b) - c, still kept: ``a - (b + c)`` when b and c are integer
        directions (one Gaussian-integer product), else the nested pair."""
        if _cheap_pair(self, other):
            return Orientation.__sub__(self, other)     # low degree: built as before
        b = self._b
        if plain_rational(b) and plain_rational(other):
            return _kept(self._a, b + other)
        return _Difference(self, other)

    def __add__(self, other: "Orientation") -> "Orientation":
        """(a - b) + c, still kept (:func:`kept_sum`)."""
        return kept_sum(self, other)

    def is_rational(self) -> bool:
        return False if self._xy is None else Orientation.is_rational(self)


def plain_rational(o: Orientation) -> bool:
    """An integer direction that is not a kept pair (nothing is built to tell)."""
    return type(o) is not _Difference and type(o.x) is int and type(o.y) is int


def _kept(a: Orientation, b: Orientation) -> Orientation:
    """a - b kept as a pair, or built when both are integer directions."""
    if plain_rational(a) and plain_rational(b):
        return a - b
    if plain_rational(b) and b.x > 0 and b.y == 0:
        return a          # minus zero
    return _Difference(a, b)


def kept_negation(o: Orientation) -> Orientation:
    """-o without building anything: (a - b) -> (b - a); a plain direction
    (x, y) -> (x, -y), its canonical key negated (no new division)."""
    if type(o) is _Difference:
        return _Difference(o._b, o._a)
    if plain_rational(o):
        return Orientation._from_ints(o.x, -o.y)
    n = Orientation.__new__(Orientation)
    n.x, n.y, n._pi = o.x, -o.y, None
    k = o._canon
    n._canon = None if k is None else ((k[0], -k[1]) if k[0] != 0 else (0, -k[1]))
    if len(_NEGATIONS) > 50000:
        _NEGATIONS.clear()
    _NEGATIONS[id(n)] = (n, o)
    return n


#: kept negations (id -> (negation, source)), so that -o and o cancel as terms
_NEGATIONS = {}


#: build a sum or difference exactly when the product of the operands'
#: degree bounds is at most this (an elimination of that degree costs well
#: under a millisecond; the arch's breakpoints, degree 20, cost 10 s for a
#: sum of two of them), else keep the pair
KEEP_ABOVE_DEGREE = 16


def degree_bound(o: Orientation) -> int:
    """An upper bound on the algebraic degree of o's coordinates (1 for
    integer directions); for a kept pair the product of its terms' bounds
    (cached): nothing is built."""
    if type(o) is _Difference:
        if o._bound is None:
            o._bound = (_coords_degree(o._xy) if o._xy is not None
                        else min(10 ** 6, degree_bound(o._a) * degree_bound(o._b)))
        return o._bound
    return _coords_degree((o.x, o.y))


def _coords_degree(xy) -> int:
    d = 1
    for v in xy:
        if isinstance(v, Real):
            d = max(d, v.degree)
    return d


def _cheap_pair(a: Orientation, b: Orientation) -> bool:
    return degree_bound(a) * degree_bound(b) <= KEEP_ABOVE_DEGREE


def kept_sum(a: Orientation, b: Orientation) -> Orientation:
    """a + b for the planner's states, kept as the difference
    ``a - (-b)`` instead of built: a sum of two algebraic angles (a
    breakpoint of degree 20 plus an action that is itself a difference of
    breakpoints) costs an elimination whose degree is the product of
    theirs, while comparisons of the kept pair are decided on angle balls
    with exact ties settled termwise (:func:`measure_cmp`, :func:`sums_equal`).
    Integer directions are multiplied exactly; an algebraic constant plus an
    integer direction stays the pair (constant, integer offset), and adding
    more integer directions only updates the offset."""
    if plain_rational(a) and plain_rational(b):
        return a + b
    if _cheap_pair(a, b):
        # low degree (square-root data: regular polygons, translated parts): one
        # cheap product, cheaper than keeping the pair through every comparison
        return _product(a, b, False)
    if type(b) is _Difference and type(a) is not _Difference:
        a, b = b, a
    if type(a) is _Difference and plain_rational(b):
        if plain_rational(a._b):
            return _kept(a._a, a._b - b)        # (c - r) + q = c - (r - q)
        return _Difference(a, kept_negation(b))
    if plain_rational(b):
        return _kept(a, kept_negation(b))
    if plain_rational(a):
        return _kept(b, kept_negation(a))
    return _Difference(a, kept_negation(b))


def minus_turn(phi: Orientation, T: Orientation) -> Orientation:
    """phi - T, keeping a kept difference ``a - b`` flat as ``a - (b + T)``
    (b + T is b.plus_pi() for T = pi, a quarter turn by swapping coordinates
    for T = pi/2, else one exact sum), so that comparisons of the result are
    measure comparisons of plain orientations: their ties are settled
    termwise (:func:`sums_equal`) instead of by building nested
    differences."""
    if type(phi) is not _Difference:
        return phi - T
    b = phi._b
    if T == PI:
        bt = b.plus_pi()
    elif T == HALF_PI:
        bt = Orientation(-b.y, b.x) if type(b) is not _Difference else b + T
    else:
        bt = b + T
    return _Difference(phi._a, bt)


def _as_arc(o: Orientation):
    """(u, v): the angle o in [0, 2 pi) is the ccw measure of [u, v)."""
    if type(o) is _Difference:
        return o._b, o._a
    return ZERO, o


def _difference_cmp(p: Orientation, q: Orientation) -> int:
    """Compare two angles in [0, 2 pi), one of them a kept difference, as
    ccw measures (:func:`measure_cmp`): no difference is built."""
    return measure_cmp(*_as_arc(p), *_as_arc(q))


#: angle enclosures per orientation object (id -> (object, {prec: ball}));
#: Orientation has fixed __slots__, so the cache lives beside the class
_ANGLE_BALLS = {}


def ball_direction_outside(nx, ny, lo: "Orientation", hi: "Orientation", prec: int = 64) -> bool:
    """Is the direction (ny, nx) (x-coordinate ``ny``, y-coordinate ``nx``,
    both arb balls) certainly outside the ccw arc [lo, hi)?  A certified
    filter: False when undecided."""
    import flint
    two_pi = 2 * flint.arb.pi()

    def norm(b):
        if not b.is_finite():
            return None
        return b - two_pi * math.floor(float(b.mid()) / float(two_pi.mid()))
    a = norm(flint.arb.atan2(nx, ny) - lo.angle_ball(prec))
    span = norm(hi.angle_ball(prec) - lo.angle_ball(prec))
    if a is None or span is None:
        return False
    return bool(a > 0 and a < two_pi and span > 0 and span < two_pi and a > span)


def maybe_multiple_of_2pi(ball) -> bool:
    """False only when the arb ball certainly contains no integer multiple
    of 2 pi (so an angle difference enclosed by it is certainly not 0 mod
    2 pi); True when it might.  A certified filter: True proves nothing."""
    import flint
    if not ball.is_finite():
        return True
    q = ball / (2 * flint.arb.pi())
    # is there an integer k in the ball q?  When every point of q has the same
    # floor k, k is the only candidate; otherwise floor(lo) + 1 lies in q.
    k = q.floor().unique_fmpz()
    return True if k is None else bool(q.contains(k))


def _frac_bounds(b):
    from ..algebra.poly import man_exp_to_pq
    m, r = b.mid(), b.rad()
    mq = Fraction(*man_exp_to_pq(m))
    rq = Fraction(*man_exp_to_pq(r))
    return mq - rq, mq + rq


def _arb_of(v, prec):
    import flint

    if isinstance(v, int):
        return flint.arb(v)
    if isinstance(v, Fraction):
        return flint.arb(flint.fmpq(v.numerator, v.denominator))
    return v._ball(prec)


_CONSTS = {}


def _const(prec, which):
    """2 pi or 180 / pi as an arb ball at the current precision (cached)."""
    key = (prec, which)
    c = _CONSTS.get(key)
    if c is None:
        import flint

        pi = flint.arb.pi()
        c = _CONSTS[key] = 2 * pi if which == "2pi" else (180 / pi if which == "deg" else pi / 180)
    return c


_AXES = {(1, 0): 0, (0, 1): 90, (-1, 0): 180, (0, -1): 270, (1, 1): 45, (-1, 1): 135, (-1, -1): 225, (1, -1): 315}


def display_end_degrees(a: Orientation, b: Orientation, full: bool = False) -> float:
    """The unwrapped end of the ccw arc [a, b) in degrees, a float for
    display: a's angle in [0, 360) plus the arc's measure, computed as b's
    angle (plus 360 when the arc passes 0), correctly rounded, so that it is
    the double nearest the exact end (``a.degrees() + measure`` is off by an
    ulp for about one arc in four).  ``full`` (or a == b): a full turn."""
    if full or a == b:
        return _display_angle(a, True, 360)
    return _display_angle(b, True, 360 if b < a else 0)


def _display_angle(o, degrees: bool, offset: int = 0) -> float:
    """atan2(y, x) in [0, 360) degrees (or [0, 2 pi) radians) rounded to the
    nearest double, from arb balls of the exact coordinates: the precision
    doubles until both ends of the ball round to the same double.  Display
    only; nothing is decided with it."""
    import flint

    sx, sy = _sgn(o.x), _sgn(o.y)
    if sx == 0 or sy == 0 or (_is_rat(o.x) and _is_rat(o.y) and abs(_rat(o.x)) == abs(_rat(o.y))):
        k = _AXES[(sx, sy)] + offset
        return float(k) if degrees else math.radians(k)
    upper = (360.0 if degrees else 2 * math.pi) + offset
    lower_half = sy > 0
    prec = 64
    while True:
        with working_precision(prec + 24):
            a = flint.arb.atan2(_arb_of(o.y, prec), _arb_of(o.x, prec))
            if not lower_half:
                a = a + _const(prec + 24, "2pi")
            if degrees:
                a = a * _const(prec + 24, "deg") + offset
            elif offset:
                a = a + offset * _const(prec + 24, "rad")
            lo, hi = float(a.lower()), float(a.upper())
        if lo == hi or prec >= 4096:
            v = lo if lo == hi else float(a.mid())
            break
        prec *= 2
    if v >= upper:
        return math.nextafter(upper, 0.0)
    return max(v, float(offset) if degrees else math.radians(offset))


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


class OrderKey:
    """A sort key ordering orientations by ``<`` alone.  Inside tuple keys
    (``(level, OrderKey(o))``) Python compares elements with ``==`` before
    ``<``; this key has identity equality, so sorting never asks for an
    exact equality test it does not need.

    >>> keys = [OrderKey(Orientation(0, 1)), OrderKey(Orientation(1, 1)), OrderKey(Orientation(1, 0))]
    >>> [round(k.o.degrees()) for k in sorted(keys)]
    [0, 45, 90]
    """
    __slots__ = ("o",)

    def __init__(self, o):
        self.o = o

    def __lt__(self, other):
        return self.o < other.o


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


def _clamp_turn(v: float, full: float) -> float:
    return math.nextafter(full, 0.0) if v >= full else v


def _measure_degrees_fast(a: Orientation, b: Orientation):
    """The correctly rounded measure from the cached 64-bit angle balls, in
    plain arb arithmetic, when those balls settle it (nearly always); None
    otherwise (then the general path below refines)."""

    with working_precision(96):
        d = b.angle_ball(64) - a.angle_ball(64)
        two_pi = _const(96, "2pi")
        k = math.floor(float((d / two_pi).mid()))
        r = d - k * two_pi
        if not (r > 0 and r < two_pi):
            return None
        deg = r * _const(96, "deg")
        lo, hi = float(deg.lower()), float(deg.upper())
    if lo != hi:
        return None
    return _clamp_turn(lo, 360.0)


def display_measure_degrees(a: Orientation, b: Orientation) -> float:
    """Measure of the ccw arc [a, b) in degrees (360 when a == b), a float
    for display only: correctly rounded from angle balls (no exact
    difference of algebraic angles is built)."""
    if a is b:
        return 360.0
    fast = _measure_degrees_fast(a, b)
    if fast is not None:
        return fast
    import flint

    def ball(prec):
        with working_precision(prec + 16):
            pi = flint.arb.pi()
            d = b.angle_ball(prec) - a.angle_ball(prec)
            lo, hi = _frac_bounds(d / (2 * pi))
            k = lo.numerator // lo.denominator
            if k == hi.numerator // hi.denominator:   # d - 2 pi k in [0, 2 pi)
                return (d - 2 * pi * k) * (180 / pi)
            return flint.arb(0).union(flint.arb(360))  # straddles: refine
    for prec in (64, 256, 1024):
        if not maybe_multiple_of_2pi(b.angle_ball(prec) - a.angle_ball(prec)):
            return _clamp_turn(ball_to_float(ball), 360.0)
    if a == b:
        return 360.0
    return _clamp_turn(ball_to_float(ball), 360.0)


# ------------------------------------------------- measures by comparison

def measure_ball(a: Orientation, b: Orientation, prec: int):
    """An arb ball of the ccw measure of [a, b) in [0, 2 pi), or None when
    the ball of b - a straddles a multiple of 2 pi at this precision."""
    import flint
    with working_precision(prec + 16):
        pi2 = 2 * flint.arb.pi()
        d = b.angle_ball(prec) - a.angle_ball(prec)
        k = (d / pi2).floor().unique_fmpz()   # the same floor for every point of the ball
        if k is None:
            return None
        return d - pi2 * k


def sums_equal(a: Orientation, b: Orientation, c: Orientation, d: Orientation) -> bool:
    """a + b == c + d as angles, exactly: the direction vectors' complex
    products are parallel and point the same way.  Balls first; the exact
    test works on canonical directions: in closed form when they share one
    quadratic field, else by building the two sums canonically (one
    two-variable elimination each) and comparing their keys."""
    if (a is c and b is d) or (a is d and b is c):
        return True
    for prec in (64, 256):
        if not maybe_multiple_of_2pi(a.angle_ball(prec) + b.angle_ball(prec) - c.angle_ball(prec) - d.angle_ball(prec)):
            return False
    if any(type(o) is _Difference for o in (a, b, c, d)):
        # kept pairs: flatten to signed plain terms, cancel, decide the rest
        return _terms_vanish([(1, a), (1, b), (-1, c), (-1, d)])
    # termwise: a = c + s pi and b = d + t pi with s + t even (a copy of a
    # symmetric part's arc against its rotation by pi): keys only, no sum
    if _pairs_match(a, b, c, d) or _pairs_match(a, b, d, c):
        return True
    # canonical directions: positive multiples of the coordinates (so the
    # signs below are those of the true products), at most one irrational
    # coordinate each and, for angles of one quadratic field, no elimination
    args = a.direction() + b.direction() + c.direction() + d.direction()

    def prod(ax, ay, bx, by):
        return ax * bx - ay * by, ax * by + ay * bx

    def cross(ax, ay, bx, by, cx, cy, dx, dy):
        ux, uy = prod(ax, ay, bx, by)
        vx, vy = prod(cx, cy, dx, dy)
        return ux * vy - uy * vx

    def dot(ax, ay, bx, by, cx, cy, dx, dy):
        ux, uy = prod(ax, ay, bx, by)
        vx, vy = prod(cx, cy, dx, dy)
        return ux * vx + uy * vy
    if all(_is_rat(v) for v in args):
        qs = [_rat(v) for v in args]
        return cross(*qs) == 0 and dot(*qs) > 0
    if same_quadratic_field([as_real(v) for v in args]):
        # one field Q(sqrt D): the expressions in closed form, no elimination
        return expression_sign(cross, args) == 0 and certified_sign(dot, *args) > 0
    if a == c and b == d or a == d and b == c:
        return True
    # otherwise two eliminations in two variables (each sum born canonical,
    # then compared by its key: equal Reals share a minimal polynomial)
    # cost far less than one in four variables, whose eliminant has the
    # product of all four degrees
    return _product(a, b, False) == _product(c, d, False)


def _flatten(o: Orientation, sign: int, out: list):
    """Append the signed plain terms of o (kept pairs and kept negations
    unfolded; nothing is built)."""
    while True:
        if type(o) is _Difference:
            _flatten(o._a, sign, out)
            o, sign = o._b, -sign
            continue
        n = _NEGATIONS.get(id(o))
        if n is not None and n[0] is o:
            o, sign = n[1], -sign
            continue
        out.append((sign, o))
        return


def _terms_vanish(signed) -> bool:
    """Is the sum of the signed angles zero modulo 2 pi, exactly?  The
    angles are flattened into plain terms; identical terms of opposite
    signs cancel, integer directions are multiplied into one Gaussian
    integer; the at most four terms left are decided by :func:`sums_equal`
    on plain orientations (termwise tests, canonical directions), and only
    a longer remainder builds its sums."""
    terms = []
    for sg, o in signed:
        _flatten(o, sg, terms)
    rx, ry = 1, 0
    rest = []
    for sg, o in terms:
        if plain_rational(o):
            x, y = o.x, (o.y if sg > 0 else -o.y)
            rx, ry = rx * x - ry * y, rx * y + ry * x
            continue
        for i, (sg2, o2) in enumerate(rest):
            if sg2 == -sg and o2 is o:
                del rest[i]
                break
        else:
            rest.append((sg, o))
    g = gcd(rx, ry)
    rat = Orientation._from_ints(rx // g, ry // g)
    if not (rat.x > 0 and rat.y == 0):
        rest.append((1, rat))
    if not rest:
        return True
    if len(rest) == 1:
        return rest[0][1] == ZERO
    pos = [o for sg, o in rest if sg > 0]
    neg = [o for sg, o in rest if sg < 0]
    # sum(pos) == sum(neg); move terms so each side has at most two
    while len(pos) > 2 and len(neg) < 2:
        neg.append(kept_negation(pos.pop()))
    while len(neg) > 2 and len(pos) < 2:
        pos.append(kept_negation(neg.pop()))
    if len(pos) <= 2 and len(neg) <= 2:
        pos += [ZERO] * (2 - len(pos))
        neg += [ZERO] * (2 - len(neg))
        return sums_equal(pos[0], pos[1], neg[0], neg[1])
    # more than four algebraic terms: build the two sides (exact, slow; not met in the survey)
    acc_p, acc_n = pos[0], neg[0]
    for o in pos[1:]:
        acc_p = _product(acc_p, o, False)
    for o in neg[1:]:
        acc_n = _product(acc_n, o, False)
    return acc_p == acc_n


def _same_or_opposite(u: Orientation, v: Orientation):
    """1 if u == v, -1 if u == v + pi, None otherwise (or when a difference is
    involved): canonical keys and angle balls only, nothing is built."""
    if type(u) is _Difference or type(v) is _Difference:
        return None
    if u is v:
        return 1
    if u._pi is v:
        return -1
    for prec in (64, 256):
        bu, bv = u.angle_ball(prec), v.angle_ball(prec)
        with working_precision(prec + 16):
            same = maybe_multiple_of_2pi(bu - bv)
            opp = maybe_multiple_of_2pi(bu - bv + _const(prec + 16, "2pi") / 2)
        if not same and not opp:
            return None
        if same != opp:
            break
    else:
        return None
    ku, kv = u._key(), v._key()
    if ku[1] != kv[1]:
        return None
    if ku[0] == kv[0]:
        return 1
    return -1 if ku[0] == -kv[0] else None


def _pairs_match(a, b, c, d) -> bool:
    """a + b == c + d proven termwise: a = c (mod pi) and b = d (mod pi)
    with an even number of half turns (None of the tests builds a sum)."""
    s = _same_or_opposite(a, c)
    if s is None:
        return False
    t = _same_or_opposite(b, d)
    return t is not None and s == t


def measure_cmp(a: Orientation, b: Orientation, c: Orientation, d: Orientation) -> int:
    """Compare the ccw measures of [a, b) and [c, d) (each in [0, 2 pi),
    an arc with a == b measuring 0): -1, 0 or 1.  Decided on angle balls;
    a tie the balls cannot split is settled by :func:`sums_equal`
    (b - a == d - c iff b + c == d + a), never by building a difference."""
    m1 = m2 = None
    for prec in (64, 256, 1024):
        m1 = measure_ball(a, b, prec) if not a == b else _zero_ball()
        m2 = measure_ball(c, d, prec) if not c == d else _zero_ball()
        if m1 is None or m2 is None:
            continue
        if m1 < m2:
            return -1
        if m1 > m2:
            return 1
    if _measure_equal(a, b, c, d):
        return 0
    prec = 2048
    while True:
        m1 = measure_ball(a, b, prec) if not a == b else _zero_ball()
        m2 = measure_ball(c, d, prec) if not c == d else _zero_ball()
        if m1 is not None and m2 is not None:
            if m1 < m2:
                return -1
            if m1 > m2:
                return 1
        prec *= 2




def _normalised(o: Orientation):
    """A positive multiple of o's direction vector with at most one
    irrational coordinate: its canonical direction (cached on o)."""
    return o.direction()


def _measure_equal(a, b, c, d) -> bool:
    """Exact tie test of two measures by a test of sums (no difference is
    built)."""
    return sums_equal(b, c, d, a)  # b - a == d - c iff b + c == d + a


def _zero_ball():
    import flint
    return flint.arb(0)


def measure(a: Orientation, b: Orientation) -> Orientation:
    """The ccw measure of [a, b) as an exact Orientation (a construction,
    for values that are output).  Integer directions subtract exactly;
    otherwise the angle is rebuilt from its tangent cross(a, b) / dot(a, b),
    one elimination (:meth:`Real.from_expression`), with the signs of cross
    and dot from the certified filter."""
    if a.is_rational() and b.is_rational():
        return b - a
    args = _normalised(a) + _normalised(b)
    cross = lambda ax, ay, bx, by: ax * by - ay * bx  # noqa: E731
    dot = lambda ax, ay, bx, by: ax * bx + ay * by  # noqa: E731
    sc, sd = certified_sign(cross, *args), certified_sign(dot, *args)
    if sd == 0:
        return Orientation(0, sc)
    if sc == 0:
        return Orientation(sd, 0)
    # the tangent does not change when a vector is scaled: bring each to
    # (1, y/x) or (x/y, 1) first, so the elimination has two variables, not four
    t = Real.from_expression(cross, args, den=dot)
    t = t.to_fraction() if t.is_rational() else t
    return Orientation(sd, t * sd)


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


def simplest_slope_between(lo: "Orientation", hi: "Orientation", precisions=(64, 256)):
    """The simplest rational slope strictly between the slopes of ``lo`` and
    ``hi`` (both in the open first quadrant, ``lo`` clockwise of ``hi``), or
    None when balls cannot decide it (the caller then runs the exact
    comparison descent).

    Certified by two enclosures: with rational bounds ``l1 <= slope(lo) <= l2``
    and ``h1 <= slope(hi) <= h2``, the true interval (slope(lo), slope(hi)) lies
    between the narrow (l2, h1) and the wide (l1, h2).  "Simplest" (smallest
    denominator, then numerator) is a total order, so when the simplest of the
    wide interval is the simplest of the narrow one it is the simplest of every
    interval in between, the true one included.  No float decides anything.

    >>> from fractions import Fraction
    >>> simplest_slope_between(Orientation(10, 1), Orientation(10, 3))
    Fraction(1, 4)
    """
    from .rationals import simplest_between

    for prec in precisions:
        with working_precision(prec + 16):
            bl = to_ball(lo.y, prec) / to_ball(lo.x, prec)
            bh = to_ball(hi.y, prec) / to_ball(hi.x, prec)
            if not (bl.is_finite() and bh.is_finite()):
                continue
            l1, l2 = _frac_bounds(bl)
            h1, h2 = _frac_bounds(bh)
        if l2 >= h1 or l1 <= 0:
            continue
        wide = simplest_between(l1, h2, closed=False)
        narrow = simplest_between(l2, h1, closed=False)
        if wide == narrow:
            return wide
    return None


_CANDIDATES = ((1, 0), (0, 1), (-1, 0), (0, -1), (1, 1), (-1, 1), (-1, -1), (1, -1))


def _is_int_dir(o, x, y) -> bool:
    """o is exactly the integer direction (x, y) (reduced), known without arithmetic."""
    return type(o) is not _Difference and type(o.x) is int and type(o.y) is int and o.x == x and o.y == y


def simplest_direction_between(lo: "Orientation", hi: "Orientation", precisions=(64, 256)):
    """The simplest rational direction strictly inside the open ccw arc
    (lo, hi), as a primitive integer pair ``(x, y)``, decided on angle balls
    only, or None when the balls cannot decide it (the caller then runs the
    exact comparisons, planning/nice.py, which give the same answer).

    "Simplest" is that of :func:`exactgrasp.planning.nice.nice_direction`:
    the first of the axes (0, 90, 180, 270 degrees) and diagonals (45, 135,
    225, 315) inside the arc, else the direction whose slope, after the
    quarter turns that bring the arc into the first quadrant, is the
    simplest fraction inside (wide and narrow rational enclosures of the
    two slopes agreeing, as in :func:`simplest_slope_between`).  Nothing is
    constructed: an end kept as a difference of algebraic angles
    (``_Difference``, the planner's class boundaries) is only enclosed.

    >>> simplest_direction_between(Orientation(10, 1), Orientation(10, 3))
    (4, 1)
    >>> simplest_direction_between(Orientation(1, -1), Orientation(1, 1))
    (1, 0)
    """
    import flint
    from .rationals import simplest_between

    for prec in precisions:
        M = measure_ball(lo, hi, prec)
        if M is None or not M > 0:
            continue
        undecided = False
        for x, y in _CANDIDATES:
            if _is_int_dir(lo, x, y) or _is_int_dir(hi, x, y):
                continue                          # an end of the open arc
            m = measure_ball(lo, Orientation._from_ints(x, y), prec)
            if m is None:
                undecided = True
                break
            if m > 0 and m < M:
                return (x, y)
            if not m > M:
                undecided = True
                break
        if undecided:
            continue
        # the arc lies inside one open 45-degree sector: q quarter turns
        # bring lo into [0, 90) degrees; the slopes are tangents there
        with working_precision(prec + 16):
            pi = flint.arb.pi()
            axis = next((k for k, (x, y) in enumerate(_CANDIDATES[:4]) if _is_int_dir(lo, x, y)), None)
            if axis is not None:           # lo on an axis: q exact, lo's slope 0 after the turns
                q, a = axis, flint.arb(0)
            else:
                t = measure_ball(ZERO, lo, prec)
                if t is None:
                    continue
                q = (t / (pi / 2)).floor().unique_fmpz()
                if q is None:
                    continue
                q = int(q)
                a = t - q * (pi / 2)
            b = a + M
            if not (a >= 0 and b < pi / 2):
                continue
            bl, bh = a.tan(), b.tan()
            if not (bl.is_finite() and bh.is_finite()):
                continue
            l1, l2 = _frac_bounds(bl)
            h1, h2 = _frac_bounds(bh)
        if l2 >= h1 or l1 < 0:
            continue
        if l1 == 0 and not _is_int_dir(lo, *_quarters(1, 0, q)):
            continue
        wide = simplest_between(max(l1, Fraction(0)), h2, closed=False)
        narrow = simplest_between(l2, h1, closed=False)
        if wide == narrow:
            return _quarters(wide.denominator, wide.numerator, q)
    return None


def _quarters(x: int, y: int, q: int):
    """(x, y) turned by q quarter turns counter-clockwise."""
    for _ in range(q % 4):
        x, y = -y, x
    return (x, y)


def slope(x, y):
    """``y / x`` exactly (x != 0), the slope that keys an orientation: by
    the squares first when they have lower degree than the coordinates
    (``(y/x)^2 = y^2 / x^2``, then one square root and the sign), else by
    one division.  A point ``t n(w)`` at a rational distance t on the ray of
    an algebraic direction w has coordinates of degree 2k (a square root
    over the slope's field of degree k) but squares of degree k: the
    division of the squares eliminates over k * k instead of 2k * 2k.

    >>> s = Real.sqrt(Real.sqrt(2) + 3)           # |(1, sqrt(2) + ...)|-like
    >>> slope(Fraction(3, 5) / s, Fraction(3, 5) * (Real.sqrt(2) + 1) / s) == Real.sqrt(2) + 1
    True
    """
    from .real import square
    X, Y = as_real(x), as_real(y)
    if X.is_rational() or Y.is_rational() or same_quadratic_field([X, Y]) or same_field(X, Y):
        return _slope(X, Y)
    q = _rational_slope(X, Y)
    if q is not None:
        return Real(q)
    X2, Y2 = square(X), square(Y)
    if X2.degree < X.degree or Y2.degree < Y.degree:
        k = Real.sqrt(_slope(X2, Y2))
        return k if X.sign() * Y.sign() > 0 else -k
    return _slope(X, Y)


def _rational_multiple(a, b) -> bool:
    """True when b's direction vector is a positive rational multiple of
    a's, proven exactly (``b.x == q a.x`` and ``b.y == q a.y``: rational
    scalings and comparisons of minimal polynomials), q the simplest
    rational in a ball of the ratio of the larger coordinates; False proves
    nothing.  The antipodal edges of a centrally symmetric part, computed
    from their own end-points, are told equal this way without the slope
    of vectors whose coordinates lie in different fields."""
    from .real import Precision, arb_bounds
    if _canon_known(a) and _canon_known(b):
        return False  # the keys are there already: compare them
    ax, ay, bx, by = a.x, a.y, b.x, b.y
    prec = 128
    with Precision(prec + 32):
        A, B = to_ball(ax, prec), to_ball(bx, prec)
        if abs(A) < abs(to_ball(ay, prec)):
            ax, ay, bx, by = ay, ax, by, bx
            A, B = to_ball(ax, prec), to_ball(bx, prec)
        if A.contains(0):
            return False
        r = B / A
    if not r.is_finite() or not r > 0:
        return False
    lo, hi = arb_bounds(r)
    q = _simplest_in(lo, hi)
    if q <= 0 or q.denominator.bit_length() + abs(q.numerator).bit_length() > prec // 2:
        return False
    return as_real(ax) * q == as_real(bx) and as_real(ay) * q == as_real(by)


def _canon_known(o) -> bool:
    return o._canon is not None


def _rational_slope(X, Y):
    """The slope Y / X when it is a rational number that balls suggest and an
    exact check confirms (``X * q == Y``: a rational scaling and one
    comparison of minimal polynomials), else None.  Edge normals and arc-end
    normals of parts with algebraic coordinates are often rational directions
    whose coordinates have high degree; this avoids a division eliminating
    over the product of their degrees."""
    from .real import Precision, arb_bounds
    prec = 256
    with Precision(prec + 32):
        b = to_ball(Y, prec) / to_ball(X, prec)
    if not b.is_finite():
        return None
    lo, hi = arb_bounds(b)
    q = _simplest_in(lo, hi)
    if q.denominator.bit_length() + abs(q.numerator).bit_length() > prec // 2:
        return None  # no simple rational in a narrow ball: not a rational slope of that size
    if q != 0 and X * q == Y:
        return q
    return None


def _simplest_in(lo: Fraction, hi: Fraction) -> Fraction:
    """The rational with the smallest denominator in [lo, hi] (continued
    fractions; any signs)."""
    if lo <= 0 <= hi:
        return Fraction(0)
    if hi < 0:
        return -_simplest_in(-hi, -lo)
    fl = lo.numerator // lo.denominator
    if fl == lo or fl + 1 <= hi:
        return Fraction(fl if fl == lo else fl + 1)
    return fl + 1 / _simplest_in(1 / (hi - fl), 1 / (lo - fl))
