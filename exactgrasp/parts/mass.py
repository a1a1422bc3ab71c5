"""The centre of mass of a part's region, uniform density, exactly (floor 3).

Push-grasps (paper, section 3, assumption 5: "both jaws make contact
simultaneously ... this can be relaxed by considering push-grasping [3] as
is done in [18]"; Fig. 9: squeezes orient the pie only up to 180 degrees,
"this ambiguity ... can be resolved with push-grasp actions") need the part's
centre of mass: a pushed part turns about it (Mason's rule; Brost 1988,
Goldberg 1993, the radius function).  The part is the convex hull of its
file (docs/conventions.md), so the region is the hull.

The moments come from Green's theorem on the hull boundary, walked
counter-clockwise (:meth:`~exactgrasp.parts.hull.Hull.boundary`)::

    2 A  = oint (x dy - y dx),   2 A cx = oint x^2 dy,   2 A cy = -oint y^2 dx.

* Segments (between consecutive boundary items) give exact polynomial
  expressions in the end points: rational or real algebraic (:class:`Real`).
* Rational arcs ``(X/W, Y/W)`` give integrals of rational functions of t.
  Each is split exactly (Hermite reduction) into a rational part, evaluated
  exactly at the end parameters, and a logarithmic part.  A polynomial curve
  (W constant) has no logarithmic part: its moments are exact.  Otherwise the
  logarithmic part is written, factor by factor of the square-free
  denominator over Q, as ``c * (log|D(b)| - log|D(a)|)`` (linear factors and
  the log half of quadratics) and ``c * (atan((2b+beta)/sqrt(delta)) -
  atan(...a...))`` (quadratics without real roots) with exact algebraic
  coefficients ``c``; higher-degree factors give a certified ball from their
  complex roots (arb).  A term whose value is exactly zero (``|D(b)| ==
  |D(a)|``) is dropped exactly, so symmetric parts keep exact coordinates.
* Circular arcs (parts/circles.py) give exact terms plus multiples of the arc
  angle Delta, which is transcendental (an angle whose cosine and sine are
  algebraic and that is not 0 is transcendental, Lindemann 1882): Delta is a
  certified ball.

So a coordinate is a :class:`LinearForm` ``q0 + sum q_k tau_k`` with exact
algebraic ``q`` and transcendental constants ``tau_k`` known as arb balls at
any precision.  Decisions never use a tolerance: :meth:`LinearForm.sign` is
exact when every ``q_k`` is exactly 0, and otherwise raises the ball
precision until the sign is certain (up to ``MAX_PREC`` bits, then
:class:`UndecidedSignError`).  With one transcendental (the pie's
``atan(3/17)``, one arc's angle) a nonzero form is never zero (Lindemann), so
the loop always ends.

The number kernels live in the number floor: :class:`LinearForm` and
:class:`Transcendental` in exactgrasp/numbers/forms.py, the certified
integral of a rational function (:func:`rational_integral`) in
exactgrasp/numbers/integrals.py; this module walks the hull and adds up.

References
----------
Rao & Goldberg 1994, section 3, assumption 5 and Figure 9; R. C. Brost,
Automatic grasp planning in the presence of uncertainty, IJRR 8(1), 1988;
K. Y. Goldberg, Orienting polygonal parts without sensors, Algorithmica
10(2), 1993 (radius function, push function); M. T. Mason, Mechanics and
planning of manipulator pushing operations, IJRR 5(3), 1986 (Mason's rule).
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from ..algebra.poly import rational_poly
from ..errors import UnsupportedError
from ..numbers import Real
from ..numbers.forms import (MAX_PREC, LinearForm, Transcendental, UndecidedSignError, exact_add as _add,
                             exact_div as _div, exact_is_zero as _is_zero, exact_mul as _mul, exact_neg as _neg,
                             exact_sign as _sgn)
from ..numbers.integrals import rational_integral
from ..numbers.real import pi_ball, simplify_number as _simp

__all__ = ["LinearForm", "Transcendental", "CentreOfMass", "centre_of_mass", "UndecidedSignError", "MAX_PREC",
           "rational_integral"]

# --------------------------------------------------------------- the centre

@dataclass(frozen=True)
class CentreOfMass:
    """The centre of mass ``(x, y)`` of a part's region as exact-or-certified
    :class:`LinearForm` coordinates, with the area ``area`` (a LinearForm).

    ``exact`` is ``(x, y)`` as exact numbers when both are exact, else None."""

    x: LinearForm
    y: LinearForm
    area: LinearForm
    twice_area: LinearForm
    moment_x: LinearForm     # 2 A cx
    moment_y: LinearForm     # 2 A cy

    @property
    def exact(self):
        if self.x.is_exact() and self.y.is_exact():
            return self.x.const, self.y.const
        return None

    def ball(self, prec: int = 64):
        return self.x.ball(prec), self.y.ball(prec)

    def floats(self):
        return float(self.x), float(self.y)

    def relative(self, px, py):
        """(p - c) scaled by 2A > 0: the pair of LinearForms ``(2A px - Mx,
        2A py - My)``, same direction as p - c (no division by the area, so
        signs stay linear in the transcendental constants)."""
        return self.twice_area.scale(px) - self.moment_x, self.twice_area.scale(py) - self.moment_y


def _seg(P, Q):
    (px, py), (qx, qy) = P, Q
    cross = _add(_mul(px, qy), _neg(_mul(py, qx)))
    sx = _add(_add(_mul(px, px), _mul(px, qx)), _mul(qx, qx))
    sy = _add(_add(_mul(py, py), _mul(py, qy)), _mul(qy, qy))
    ix2 = _div(_mul(_add(qy, _neg(py)), sx), 3)       # oint x^2 dy
    iy2 = _div(_mul(_add(qx, _neg(px)), sy), 3)       # oint y^2 dx
    return LinearForm(cross), LinearForm(ix2), LinearForm(_neg(iy2))


def _fz(cs):
    return rational_poly([int(c) for c in cs])


def _rational_arc(g, t_from, t_to):
    """Green's integrals along a rational arc piece, t_from -> t_to."""
    X, Y, W = _fz(g.arc.X), _fz(g.arc.Y), _fz(g.arc.W)
    dX, dY, dW = X.derivative(), Y.derivative(), W.derivative()
    a, b = t_from, t_to
    sign = 1
    if _sgn(_add(b, _neg(a))) < 0:
        a, b, sign = b, a, -1
    W2 = W * W
    W4 = W2 * W2
    i1 = rational_integral(X * dY - Y * dX, W2, a, b)
    i2 = rational_integral(X * X * (dY * W - Y * dW), W4, a, b)
    i3 = rational_integral(Y * Y * (dX * W - X * dW), W4, a, b).scale(-1)
    return i1.scale(sign), i2.scale(sign), i3.scale(sign)


def _unit(o):
    """(cos, sin) of an exact Orientation, exact (one square root)."""
    x, y = o.x, o.y
    n2 = _add(_mul(x, x), _mul(y, y))
    r = Real.sqrt(n2) if not isinstance(n2, Real) else n2.sqrt() if hasattr(n2, "sqrt") else Real.sqrt(n2)
    return _div(x, r), _div(y, r)


def _circle_arc(arc, th_start, th_end):
    """Green's integrals along a circle piece touching the upper jaw for theta in
    [th_start, th_end): position angle t = pi/2 - theta, counter-clockwise
    from t0 = pi/2 - th_end to t1 = pi/2 - th_start."""
    ox, oy = arc.center
    rho = _simp(arc.radius)
    # (cos t, sin t) = (sin theta, cos theta)
    ce, se = _unit(th_end)
    cs_, ss = _unit(th_start)
    C0, S0 = se, ce
    C1, S1 = ss, cs_

    def delta_ball(prec, a=th_start, b=th_end):
        v = b.angle_ball(prec) - a.angle_ball(prec)
        two_pi = 2 * pi_ball()
        # reduce into [0, 2 pi): the measure of the piece
        k = (v / two_pi).floor()
        return v - k * two_pi
    tau = Transcendental(("angle", str(arc.center), str(th_start), str(th_end)), delta_ball,
                         f"angle[{th_start},{th_end}]")
    D = LinearForm(0, {tau.key: (1, tau)})
    dS, dC = _add(S1, _neg(S0)), _add(C1, _neg(C0))
    r2 = _mul(rho, rho)
    # oint (x dy - y dx) = ox rho dS - oy rho dC + rho^2 Delta
    i1 = LinearForm(_add(_mul(_mul(ox, rho), dS), _neg(_mul(_mul(oy, rho), dC)))) + D.scale(r2)
    # oint x^2 dy = rho (ox^2 dS + 2 ox rho int cos^2 + rho^2 int cos^3)
    sc = _add(_mul(S1, C1), _neg(_mul(S0, C0)))
    cub_c = _add(_add(S1, _neg(_div(_mul(_mul(S1, S1), S1), 3))), _neg(_add(S0, _neg(_div(_mul(_mul(S0, S0), S0), 3)))))
    cos2 = D.scale(Fraction(1, 2)) + LinearForm(_div(sc, 2))
    i2 = (LinearForm(_mul(_mul(ox, ox), dS)) + cos2.scale(_mul(2, _mul(ox, rho))) + LinearForm(_mul(r2, cub_c))).scale(rho)
    # -oint y^2 dx = rho (oy^2 int sin + 2 oy rho int sin^2 + rho^2 int sin^3)
    sin2 = D.scale(Fraction(1, 2)) + LinearForm(_neg(_div(sc, 2)))
    cub_s = _add(_neg(_add(C1, _neg(_div(_mul(_mul(C1, C1), C1), 3)))), _add(C0, _neg(_div(_mul(_mul(C0, C0), C0), 3))))
    i3 = (LinearForm(_mul(_mul(oy, oy), _neg(dC))) + sin2.scale(_mul(2, _mul(oy, rho))) + LinearForm(_mul(r2, cub_s))).scale(rho)
    start_pt = (_add(ox, _mul(rho, C0)), _add(oy, _mul(rho, S0)))
    end_pt = (_add(ox, _mul(rho, C1)), _add(oy, _mul(rho, S1)))
    return (i1, i2, i3), start_pt, end_pt


def centre_of_mass(hull) -> CentreOfMass:
    """The centre of mass of the hull's region (uniform density).

    >>> from exactgrasp import PartSpec, convex_hull
    >>> c = centre_of_mass(convex_hull(PartSpec("t", points=((0, 0), (4, 0), (1, 3)))))
    >>> c.exact, c.area.exact_value()
    ((Fraction(5, 3), 1), 6)
    """
    items = hull.boundary()
    # each item: its contribution and its first / last boundary points
    contrib, firsts, lasts = [], [], []
    for it in items:
        if it[0] == "vertex":
            p = it[1]
            contrib.append(None)
            firsts.append(p)
            lasts.append(p)
        elif it[0] == "arc":
            g, tf, tt = it[1], it[2], it[3]
            contrib.append(_rational_arc(g, tf, tt))
            firsts.append(g.point(tf))
            lasts.append(g.point(tt))
        elif it[0] == "circle":
            arc, s, e = it[1], it[2], it[3]
            if s == e:
                raise UnsupportedError("centre of mass: a full circle piece (a disk): its centre is its centre of mass")
            vals, p0, p1 = _circle_arc(arc, s, e)
            contrib.append(vals)
            firsts.append(p0)
            lasts.append(p1)
        else:  # pragma: no cover
            raise UnsupportedError(f"centre of mass: unknown boundary item {it[0]!r}")
    A2, MX, MY = LinearForm(0), LinearForm(0), LinearForm(0)
    n = len(items)
    for i in range(n):
        if contrib[i] is not None:
            a, b, c = contrib[i]
            A2, MX, MY = A2 + a, MX + b, MY + c
        P, Q = lasts[i], firsts[(i + 1) % n]
        if not (_is_zero(_add(P[0], _neg(Q[0]))) and _is_zero(_add(P[1], _neg(Q[1])))):
            a, b, c = _seg(P, Q)
            A2, MX, MY = A2 + a, MX + b, MY + c
    if A2.sign() <= 0:
        raise UnsupportedError("centre of mass: the part has no area")
    if A2.is_exact():
        cx, cy = MX.scale(_div(1, A2.const)), MY.scale(_div(1, A2.const))
    else:
        # divide by a transcendental area: keep a ball-only form
        cx = _quotient(MX, A2, "cx")
        cy = _quotient(MY, A2, "cy")
    return CentreOfMass(cx, cy, A2.scale(Fraction(1, 2)), A2, MX, MY)


def _quotient(num: LinearForm, den: LinearForm, name) -> LinearForm:
    """num / den for a transcendental den: exact when num is an exact
    multiple q * den (an offset ellipse: moment = centre * area), else a
    ball-only form."""
    if num.is_exact() and _is_zero(num.const):
        return LinearForm(0)
    k = next(iter(den.terms))
    if k in num.terms:
        q = _div(num.terms[k][0], den.terms[k][0])
        rest = num - den.scale(q)
        if rest.is_exact() and _is_zero(rest.const):
            return LinearForm(q)
    tau = Transcendental(("quotient", name, id(num)), lambda prec: num.ball(prec) / den.ball(prec), name)
    return LinearForm(0, {tau.key: (1, tau)})
