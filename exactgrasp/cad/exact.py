"""Exact numbers for drawings (floor 3): decimal text, exact arithmetic that
stays rational when it can, exact sines and cosines, affine maps.

A drawing's numbers are read from their text (an SVG token, a DXF group
value), never from a parser's float: ``"0.1"`` is 1/10 (docs/cad-import.md).
Angles are exact only where their cosine and sine are: integer multiples of
15 degrees (values in Q(sqrt 2, sqrt 3)); every other angle is said to be
inexact and the caller decides (SVG refuses it, DXF snaps end points).

>>> decimal("1.25e-1")
Fraction(1, 8)
>>> cos_sin_degrees(Fraction(30))
(Real('sqrt(3)/2'), Fraction(1, 2))
>>> Affine.rotate(Fraction(90)).apply((1, 0))
(0, 1)
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from fractions import Fraction

from ..numbers import Real, as_real
from ..numbers.real import simplify_number

__all__ = ["decimal", "DECIMAL_RE", "exact", "add", "sub", "mul", "div", "neg", "sq", "sqrt",
           "cos_sin_degrees", "tan_degrees", "Affine", "MAX_DIGITS", "MAX_EXPONENT"]

#: a decimal number as SVG and DXF write it (sign, digits, point, exponent)
DECIMAL_RE = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?")
MAX_DIGITS = 1000
MAX_EXPONENT = 1000


def decimal(text: str) -> Fraction:
    """The exact rational a decimal literal spells; ValueError otherwise
    (also for more than ``MAX_DIGITS`` digits or an exponent over
    ``MAX_EXPONENT``, which would be a way to make huge numbers)."""
    t = text.strip()
    if not DECIMAL_RE.fullmatch(t):
        raise ValueError(f"{text!r} is not a decimal number")
    mant, _, exp = t.replace("E", "e").partition("e")
    if sum(c.isdigit() for c in mant) > MAX_DIGITS or (exp and abs(int(exp)) > MAX_EXPONENT):
        raise ValueError(f"{text[:40]!r}: too many digits or too large an exponent (limit)")
    return Fraction(t)


def exact(v):
    """``v`` in its simplest exact type (int, Fraction or irrational Real)."""
    return simplify_number(v)


def _rat(v) -> bool:
    return isinstance(v, (int, Fraction))


def add(a, b):
    return a + b if _rat(a) and _rat(b) else exact(as_real(a) + as_real(b))


def sub(a, b):
    return a - b if _rat(a) and _rat(b) else exact(as_real(a) - as_real(b))


def mul(a, b):
    if _rat(a) and _rat(b):
        return a * b
    if (_rat(a) and a == 0) or (_rat(b) and b == 0):
        return 0
    return exact(as_real(a) * as_real(b))


def div(a, b):
    if _rat(a) and _rat(b):
        return Fraction(a) / Fraction(b)
    return exact(as_real(a) / as_real(b))


def neg(a):
    return -a if _rat(a) else exact(-as_real(a))


def sq(a):
    return mul(a, a)


def sqrt(a):
    return exact(Real.sqrt(a))


def _first_quadrant():
    s2, s3, s6 = Real.sqrt(2), Real.sqrt(3), Real.sqrt(6)
    c15 = exact((s6 + s2) / 4)
    s15 = exact((s6 - s2) / 4)
    return {0: (1, 0), 15: (c15, s15), 30: (exact(s3 / 2), Fraction(1, 2)),
            45: (exact(s2 / 2), exact(s2 / 2)), 60: (Fraction(1, 2), exact(s3 / 2)), 75: (s15, c15)}


_TABLE = None


def cos_sin_degrees(deg: Fraction):
    """Exact ``(cos, sin)`` of ``deg`` degrees when it is an integer multiple
    of 15, else ``None``."""
    global _TABLE
    deg = Fraction(deg)
    if deg.denominator != 1 or deg.numerator % 15:
        return None
    if _TABLE is None:
        _TABLE = _first_quadrant()
    quarter, rest = divmod(deg.numerator % 360, 90)
    c, s = _TABLE[rest]
    for _ in range(quarter):
        c, s = neg(s), c
    return c, s


def tan_degrees(deg: Fraction):
    """Exact tan of a multiple of 15 degrees (not 90 + 180 k), else None."""
    cs = cos_sin_degrees(deg)
    if cs is None or cs[0] == 0:
        return None
    return div(cs[1], cs[0])


@dataclass(frozen=True)
class Affine:
    """The exact affine map ``(x, y) -> (a x + c y + e, b x + d y + f)``
    (SVG's ``matrix(a b c d e f)``)."""

    a: object = 1
    b: object = 0
    c: object = 0
    d: object = 1
    e: object = 0
    f: object = 0

    @classmethod
    def rotate(cls, deg, cx=0, cy=0):
        cs = cos_sin_degrees(deg)
        if cs is None:
            raise ValueError(f"rotate({deg}): the cosine of {deg} degrees is not exact here "
                             f"(only multiples of 15 degrees are)")
        c, s = cs
        r = cls(c, s, neg(s), c)
        if cx or cy:
            return cls(1, 0, 0, 1, cx, cy) @ r @ cls(1, 0, 0, 1, neg(cx), neg(cy))
        return r

    def __matmul__(self, o: "Affine") -> "Affine":
        """self after o."""
        return Affine(add(mul(self.a, o.a), mul(self.c, o.b)), add(mul(self.b, o.a), mul(self.d, o.b)),
                      add(mul(self.a, o.c), mul(self.c, o.d)), add(mul(self.b, o.c), mul(self.d, o.d)),
                      add(add(mul(self.a, o.e), mul(self.c, o.f)), self.e),
                      add(add(mul(self.b, o.e), mul(self.d, o.f)), self.f))

    def apply(self, p):
        x, y = p
        return (add(add(mul(self.a, x), mul(self.c, y)), self.e), add(add(mul(self.b, x), mul(self.d, y)), self.f))

    def linear(self, v):
        x, y = v
        return (add(mul(self.a, x), mul(self.c, y)), add(mul(self.b, x), mul(self.d, y)))

    @property
    def det(self):
        return sub(mul(self.a, self.d), mul(self.b, self.c))

    def is_rational(self) -> bool:
        return all(_rat(v) for v in (self.a, self.b, self.c, self.d, self.e, self.f))

    def is_similarity(self) -> bool:
        """Circles go to circles: the columns are orthogonal and of equal length."""
        return (sub(add(sq(self.a), sq(self.b)), add(sq(self.c), sq(self.d))) == 0
                and add(mul(self.a, self.c), mul(self.b, self.d)) == 0)
