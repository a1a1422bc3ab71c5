"""The part model (floor 3): exact points and rational arcs.

A part file lists points and rational curves; the *part* is the exact convex
hull of all of them (docs/conventions.md, "Part files").  This module holds the
input value types; :mod:`exactgrasp.parts.hull` builds the hull.

A rational arc is stored homogeneously: ``x(t) = X(t)/W(t)``, ``y(t) =
Y(t)/W(t)`` for ``t0 <= t <= t1`` with integer coefficient tuples (constant
term first) and ``W > 0`` on the closed range (checked exactly when the arc is
made).  One common denominator per arc keeps every later predicate a sign of
an integer polynomial.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from math import lcm

from ..algebra import poly as P
from ..numbers import Real

__all__ = ["RationalArc", "PartSpec", "Point"]

Point = tuple  # (x, y) with exact coordinates (int, Fraction or Real)


def _int_coeffs(f) -> tuple:
    return tuple(int(c) for c in f.coeffs())


@dataclass(frozen=True)
class RationalArc:
    """A rational parametric arc ``(X(t)/W(t), Y(t)/W(t))``, ``t0 <= t <= t1``.

    Build it with :meth:`from_fractions`, which clears denominators and
    checks exactly that the curve has no pole on the closed range.
    """

    X: tuple
    Y: tuple
    W: tuple
    t0: Fraction
    t1: Fraction

    @classmethod
    def from_fractions(cls, xnum, xden, ynum, yden, t0, t1) -> "RationalArc":
        """From x = xnum/xden, y = ynum/yden (rational coefficient lists,
        constant term first).  Raises ValueError on an empty range or a pole
        (a zero of a denominator) in [t0, t1]."""
        t0, t1 = Fraction(t0), Fraction(t1)
        if not t0 < t1:
            raise ValueError(f"empty t-range [{t0}, {t1}]")
        xn, xd = P.poly_from_fractions(xnum), P.poly_from_fractions(xden)
        yn, yd = P.poly_from_fractions(ynum), P.poly_from_fractions(yden)
        # the rational scalings of numerator and denominator must be kept in step
        sx = _scale(xnum, xden)
        sy = _scale(ynum, yden)
        for den, name in ((xd, "x"), (yd, "y")):
            if den.is_zero():
                raise ValueError(f"the denominator of {name}(t) is zero")
        # cancel common factors first: (t - 1)/(t - 1) has no pole
        gx, gy = xn.gcd(xd), yn.gcd(yd)
        if gx.degree() > 0:
            xn, xd = xn / gx, xd / gx
        if gy.degree() > 0:
            yn, yd = yn / gy, yd / gy
        for den, name in ((xd, "x"), (yd, "y")):
            if _has_root_in_closed(den, t0, t1):
                raise ValueError(f"{name}(t) has a pole in [{t0}, {t1}]")
        # x = (xn/xd) * sx, y = (yn/yd) * sy with rational sx, sy
        g = xd.gcd(yd)
        W = (xd * yd) / g
        X = xn * (W / xd)
        Y = yn * (W / yd)
        X = X * sx.numerator
        Y = Y * sy.numerator
        W_x = sx.denominator
        W_y = sy.denominator
        # bring the two rational scalings to one denominator
        L = lcm(W_x, W_y)
        X = X * (L // W_x)
        Y = Y * (L // W_y)
        W = W * L
        if P.sign_at(W, (t0 + t1) / 2) < 0:
            X, Y, W = -X, -Y, -W
        c = X.content().gcd(Y.content()).gcd(W.content()) if not X.is_zero() or not Y.is_zero() else W.content()
        c = int(c)
        if c > 1:
            X, Y, W = X / c, Y / c, W / c
        return cls(_int_coeffs(X), _int_coeffs(Y), _int_coeffs(W), t0, t1)

    # flint views (cheap to rebuild; the dataclass stays hashable)
    @property
    def Xp(self):
        return P.fmpz_poly(list(self.X))

    @property
    def Yp(self):
        return P.fmpz_poly(list(self.Y))

    @property
    def Wp(self):
        return P.fmpz_poly(list(self.W))

    def point(self, t):
        """The exact point at parameter t (rational t gives Fractions)."""
        if isinstance(t, Real) and not t.is_rational():
            w = list(self.W)
            return (Real.eval_rational_function(list(self.X), w, t),
                    Real.eval_rational_function(list(self.Y), w, t))
        t = t.to_fraction() if isinstance(t, Real) else Fraction(t)
        w = P.value_at(self.Wp, t)
        return (P.value_at(self.Xp, t) / w, P.value_at(self.Yp, t) / w)

    def point_float(self, t: float):
        def h(c):
            acc = 0.0
            for a in reversed(c):
                acc = acc * t + a
            return acc
        w = h(self.W)
        return h(self.X) / w, h(self.Y) / w

    @property
    def degree(self) -> int:
        return max(len(self.X), len(self.Y), len(self.W)) - 1


def _scale(num, den) -> Fraction:
    """The rational factor lost when num and den are each cleared to integers:
    (num/den) = (int(num)/int(den)) * factor."""
    num = [Fraction(c) for c in num]
    den = [Fraction(c) for c in den]
    ln = 1
    for c in num:
        ln = lcm(ln, c.denominator)
    ld = 1
    for c in den:
        ld = lcm(ld, c.denominator)
    return Fraction(ld, ln)


def _has_root_in_closed(f, a: Fraction, b: Fraction) -> bool:
    if f.degree() <= 0:
        return False
    for r in Real.roots(f):
        if a <= r <= b:
            return True
    return False


@dataclass(frozen=True)
class PartSpec:
    """What a part file lists: a name, exact points, rational arcs and
    circular arcs (:class:`~exactgrasp.parts.circles.CircleArc`).  The part
    itself is the convex hull of all of it."""

    name: str
    points: tuple = ()
    curves: tuple = ()
    arcs: tuple = ()
    source: str | None = field(default=None, compare=False)
