"""Floats for display that never overflow (plots and the human-readable text).

Every decision of exactgrasp is exact; floats appear only in what people look
at.  The number grammar of part files and options admits any exact rational
(``1e400`` is the integer 10**400), and a bare ``float()`` of such a number
raises OverflowError -- an internal error for an input the grammar allows.
This module is the one place where exact values become display floats:

* :func:`display_float` -- a float of any exact number, saturating to +-inf
  beyond the float range (tiny values become 0.0 or -0.0); for text such as
  ``mu = 1e400 = inf``, where the exact string is printed alongside.
* :class:`DisplayScale` -- for drawing a part: when its coordinates are
  outside a comfortable float range (beyond 10**100 or below 10**-100 in
  magnitude), they are multiplied *exactly* by a power of ten before the
  conversion, so a part with coordinates 1e400 is drawn at its true shape and
  the plot says "lengths in units of 10^400".  Grasp functions, F and plans are
  invariant under a uniform scaling, so the picture is the same one.
"""
from __future__ import annotations

import math
from fractions import Fraction

__all__ = ["display_float", "display_atan_degrees", "DisplayScale", "display_scale"]

#: parts whose largest coordinate magnitude lies in [10**-LIMIT, 10**LIMIT] are drawn unscaled
LIMIT = 100


def display_float(v) -> float:
    """``float(v)``, saturating: +-inf beyond the float range, never raising.

    >>> display_float(Fraction(1, 4)), display_float(10 ** 400), display_float(-10 ** 400)
    (0.25, inf, -inf)
    >>> display_float(Fraction(1, 10 ** 400))
    0.0
    """
    try:
        return float(v)
    except OverflowError:
        return math.inf if v > 0 else -math.inf


def display_atan_degrees(mu) -> float:
    """atan(mu) in degrees for display (90.0 when mu overflows a float).

    >>> display_atan_degrees(1), display_atan_degrees(10 ** 400)
    (45.0, 90.0)
    """
    return math.degrees(math.atan(display_float(mu)))


def _log10_abs(v) -> float | None:
    """floor(log10 |v|) for a rational (exactly), an estimate within one for
    an irrational number; None for zero."""
    if v == 0:
        return None
    if isinstance(v, int):
        v = Fraction(v)
    if isinstance(v, Fraction):
        # floor(log10 |v|) exactly: an estimate from the bit lengths, corrected
        q = abs(v)
        e = math.floor((q.numerator.bit_length() - q.denominator.bit_length()) * math.log10(2))
        while Fraction(10) ** e > q:
            e -= 1
        while Fraction(10) ** (e + 1) <= q:
            e += 1
        return float(e)
    f = abs(display_float(v))
    if f == 0.0:  # an algebraic number below the float range
        return -400.0
    return math.inf if math.isinf(f) else math.log10(f)


class DisplayScale:
    """Multiply exact coordinates by the exact factor ``10**exponent`` before
    turning them into floats (``exponent == 0``: unscaled)."""

    __slots__ = ("exponent", "factor")

    def __init__(self, exponent: int = 0):
        self.exponent = int(exponent)
        self.factor = Fraction(10) ** self.exponent

    @property
    def scaled(self) -> bool:
        return self.exponent != 0

    def __call__(self, v) -> float:
        """The display float of the exact coordinate ``v`` after scaling."""
        return display_float(v * self.factor if self.exponent else v)

    def point(self, p):
        return (self(p[0]), self(p[1]))

    def label(self) -> str:
        """What a scaled plot says (matplotlib mathtext): lengths are drawn in
        units of ``10**-exponent`` (empty when unscaled)."""
        return f"lengths in units of $10^{{{-self.exponent}}}$" if self.exponent else ""

    def unit(self) -> str:
        """A suffix for a length shown in the drawn units: ``" x 10^-e"`` in
        mathtext (empty when unscaled)."""
        return f" $\\times\\ 10^{{{-self.exponent}}}$" if self.exponent else ""

    def __repr__(self):
        return f"DisplayScale({self.exponent})"


def display_scale(hull) -> DisplayScale:
    """The scale at which ``hull`` is drawn: 1 when its coordinates are
    comfortable floats, otherwise the power of ten that brings its largest
    coordinate to about 1.

    The magnitude is read from the exact data of the boundary: vertices,
    circle centres, ends and radii, and the coefficients of rational arcs
    (numerator over the largest denominator coefficient: an estimate, which
    is all a display scale needs)."""
    logs = []

    def add(v):
        e = _log10_abs(v)
        if e is not None:
            logs.append(e)

    for item in hull.boundary():
        if item[0] == "vertex":
            add(item[1][0]), add(item[1][1])
        elif item[0] == "circle":
            c = item[1]
            for p in (c.center, c.frm, c.to):
                add(p[0]), add(p[1])
        else:
            arc = item[1].arc
            w = [e for e in (_log10_abs(c) for c in arc.W) if e is not None]
            wmax = max(w) if w else 0.0
            for c in tuple(arc.X) + tuple(arc.Y):
                e = _log10_abs(c)
                if e is not None:
                    logs.append(e - wmax)
    if not logs:
        return DisplayScale(0)
    top = max(logs)
    if -LIMIT <= top <= LIMIT:
        return DisplayScale(0)
    if math.isinf(top):  # pragma: no cover - only algebraic numbers beyond the float range
        top = 400.0
    return DisplayScale(-math.floor(top))


def scaled_circle_points(arc, scale: DisplayScale, k: int):
    """``k + 1`` display points along a :class:`~exactgrasp.parts.circles.CircleArc`
    from ``frm`` to ``to`` (counter-clockwise), after ``scale``."""
    if not scale.scaled:
        return arc.sample_float(k)
    cx, cy = scale.point(arc.center)
    fx, fy = scale.point(arc.frm)
    tx, ty = scale.point(arc.to)
    a0, a1 = math.atan2(fy - cy, fx - cx), math.atan2(ty - cy, tx - cx)
    if a1 <= a0:
        a1 += 2 * math.pi
    r = math.sqrt(display_float(arc.r2 * scale.factor * scale.factor))
    return [(cx + r * math.cos(a0 + (a1 - a0) * i / k), cy + r * math.sin(a0 + (a1 - a0) * i / k))
            for i in range(k + 1)]


def scaled_arc_point(arc, t: float, scale: DisplayScale):
    """The display point at float parameter ``t`` of a rational arc
    ``(X/W, Y/W)`` after ``scale`` (the denominator's coefficients are brought
    to about 1 separately, which leaves X/W unchanged)."""
    if not scale.scaled:
        return arc.point_float(t)
    w = [e for e in (_log10_abs(c) for c in arc.W) if e is not None]
    sw = Fraction(10) ** (-math.floor(max(w))) if w else Fraction(1)

    def h(coeffs, f):
        acc = 0.0
        for a in reversed(coeffs):
            acc = acc * t + display_float(a * f)
        return acc

    wt = h(arc.W, sw)
    return h(arc.X, sw * scale.factor) / wt, h(arc.Y, sw * scale.factor) / wt
