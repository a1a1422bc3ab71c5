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

import flint

from ..errors import UnsupportedError
from ..numbers import Real
from ..numbers.real import to_ball

__all__ = ["LinearForm", "Transcendental", "CentreOfMass", "centre_of_mass", "UndecidedSignError", "MAX_PREC",
           "rational_integral"]

#: the largest ball precision (bits) a sign is tried at before giving up
MAX_PREC = 1 << 13


class UndecidedSignError(UnsupportedError):
    """A sign that certified balls could not decide up to MAX_PREC bits (a
    transcendental form that may be exactly zero)."""


# ----------------------------------------------------------- exact numbers

def _is_zero(v) -> bool:
    if isinstance(v, Real):
        return v.sign() == 0
    return v == 0


def _sgn(v) -> int:
    if isinstance(v, Real):
        return v.sign()
    return (v > 0) - (v < 0)


def _simp(v):
    if isinstance(v, Real) and v.is_rational():
        q = v.to_fraction()
        return q.numerator if q.denominator == 1 else q
    if isinstance(v, Fraction) and v.denominator == 1:
        return v.numerator
    return v


def _mul(a, b):
    if _is_zero(a) or _is_zero(b):
        return 0
    if isinstance(a, Real) or isinstance(b, Real):
        return _simp(Real(a) * Real(b) if not isinstance(a, Real) else a * (b if isinstance(b, Real) else Real(b)))
    return _simp(Fraction(a) * Fraction(b))


def _add(a, b):
    if _is_zero(a):
        return b
    if _is_zero(b):
        return a
    if isinstance(a, Real) or isinstance(b, Real):
        return _simp((a if isinstance(a, Real) else Real(a)) + (b if isinstance(b, Real) else Real(b)))
    return _simp(Fraction(a) + Fraction(b))


def _neg(a):
    return _mul(-1, a)


def _div(a, b):
    if isinstance(a, Real) or isinstance(b, Real):
        return _simp((a if isinstance(a, Real) else Real(a)) / (b if isinstance(b, Real) else Real(b)))
    return _simp(Fraction(a) / Fraction(b))


# -------------------------------------------------- transcendental constants

class Transcendental:
    """A real constant known only through certified balls: ``ball(prec)``
    returns an arb containing it.  ``key`` identifies it (equal keys are the
    same constant, so their coefficients may be added exactly)."""

    __slots__ = ("key", "_ball", "label")

    def __init__(self, key, ball, label):
        self.key, self._ball, self.label = key, ball, label

    def ball(self, prec: int) -> flint.arb:
        old = flint.ctx.prec
        flint.ctx.prec = prec + 16
        try:
            return self._ball(prec)
        finally:
            flint.ctx.prec = old

    def __repr__(self):
        return f"Transcendental({self.label})"


class LinearForm:
    """``const + sum coeff_k * tau_k``: exact algebraic ``const`` and
    coefficients, transcendental ``tau_k`` (:class:`Transcendental`).
    Immutable; exact when no coefficient is left."""

    __slots__ = ("const", "terms")

    def __init__(self, const=0, terms=None):
        self.const = const
        self.terms = {k: v for k, v in (terms or {}).items() if not _is_zero(v[0])}

    @classmethod
    def of(cls, x) -> "LinearForm":
        return x if isinstance(x, LinearForm) else cls(x)

    def __add__(self, other):
        other = LinearForm.of(other)
        terms = dict(self.terms)
        for k, (c, t) in other.terms.items():
            if k in terms:
                terms[k] = (_add(terms[k][0], c), t)
            else:
                terms[k] = (c, t)
        return LinearForm(_add(self.const, other.const), terms)

    __radd__ = __add__

    def __neg__(self):
        return self.scale(-1)

    def __sub__(self, other):
        return self + (-LinearForm.of(other))

    def scale(self, q) -> "LinearForm":
        """q times the form, q exact."""
        return LinearForm(_mul(q, self.const), {k: (_mul(q, c), t) for k, (c, t) in self.terms.items()})

    def is_exact(self) -> bool:
        return not self.terms

    def exact_value(self):
        if self.terms:
            raise ValueError("the form has transcendental terms")
        return self.const

    def ball(self, prec: int = 64) -> flint.arb:
        old = flint.ctx.prec
        flint.ctx.prec = prec + 16
        try:
            acc = to_ball(self.const, prec)
            for c, t in self.terms.values():
                acc = acc + to_ball(c, prec) * t.ball(prec)
            return acc
        finally:
            flint.ctx.prec = old

    def sign(self) -> int:
        """The exact sign: exact arithmetic when there is no transcendental
        term, else certified balls at rising precision (never a tolerance)."""
        if not self.terms:
            return _sgn(self.const)
        prec = 64
        while prec <= MAX_PREC:
            b = self.ball(prec)
            if b > 0:
                return 1
            if b < 0:
                return -1
            prec *= 2
        raise UndecidedSignError(f"the sign of {self} is not decided by balls of {MAX_PREC} bits "
                                 f"(it may be exactly zero: a relation between transcendental constants)")

    def __float__(self):
        return float(self.ball(80).mid())

    def __repr__(self):
        body = [str(self.const)] + [f"({c})*{t.label}" for c, t in self.terms.values()]
        return " + ".join(body)


# ---------------------------------------------------- integrals of t-functions

def _fq_list(p):
    """Coefficient list (Fractions, constant first) of an fmpq/fmpz poly."""
    return [Fraction(int(c.p), int(c.q)) if hasattr(c, "q") else Fraction(int(c)) for c in p.coeffs()]


def _eval(p, t):
    """Exact value of the flint polynomial p at t (Fraction or Real)."""
    cs = _fq_list(flint.fmpq_poly(p))
    if isinstance(t, Real) and not t.is_rational():
        return _simp(Real.eval_poly(cs, t)) if cs else 0
    t = t.to_fraction() if isinstance(t, Real) else Fraction(t)
    acc = Fraction(0)
    for c in reversed(cs):
        acc = acc * t + c
    return _simp(acc)


def _arb_poly_at(cs, b):
    acc = flint.arb(0)
    for c in reversed(cs):
        acc = acc * b + flint.arb(flint.fmpq(c.numerator, c.denominator))
    return acc


def _hermite(N, D):
    """Hermite reduction of N/D (fmpq_poly, deg N < deg D): (P, Q, A, S) with
    N/D = (P/Q)' + A/S, S square-free, deg A < deg S."""
    import sympy
    t = sympy.Symbol("t")
    from sympy.integrals.rationaltools import ratint_ratpart

    def sp(p):
        return sympy.Poly([sympy.Rational(c.numerator, c.denominator) for c in reversed(_fq_list(p))] or [0], t,
                          domain="QQ")
    rp, rem = ratint_ratpart(sp(N), sp(D), t)

    def back(e):
        num, den = sympy.fraction(sympy.together(e))
        pn, pd = sympy.Poly(num, t, domain="QQ"), sympy.Poly(den, t, domain="QQ")
        to = lambda q: flint.fmpq_poly([flint.fmpq(int(sympy.numer(c)), int(sympy.denom(c)))
                                        for c in reversed(q.all_coeffs())])
        return to(pn), to(pd)
    P, Q = back(rp)
    A, S = back(rem)
    return P, Q, A, S


def _atan_ball(v, prec):
    return to_ball(v, prec).atan()


def _log_abs_ball(v, prec):
    return abs(to_ball(v, prec)).log()


def rational_integral(N, D, a, b, tag="") -> LinearForm:
    """The integral of N(t)/D(t) over [a, b] (D without zero on [a, b]) as a
    :class:`LinearForm`: exact rational part, logarithmic part as
    transcendental terms with exact coefficients (see the module docstring).
    ``N``, ``D``: fmpq_poly; ``a``, ``b``: Fraction or Real."""
    N, D = flint.fmpq_poly(N), flint.fmpq_poly(D)
    if N.is_zero():
        return LinearForm(0)
    if D.degree() == 0:
        F = (N / D.coeffs()[0]).integral()
        return LinearForm(_add(_eval(F, b), _neg(_eval(F, a))))
    Qp, R = divmod(N, D)
    out = LinearForm(0)
    if not Qp.is_zero():
        F = Qp.integral()
        out = out + LinearForm(_add(_eval(F, b), _neg(_eval(F, a))))
    if R.is_zero():
        return out
    P, Q, A, S = _hermite(R, D)
    if not P.is_zero():
        out = out + LinearForm(_add(_div(_eval(P, b), _eval(Q, b)), _neg(_div(_eval(P, a), _eval(Q, a)))))
    if A.is_zero():
        return out
    # partial fractions of A/S over the irreducible factors of S
    c0, facs = S.factor()
    for f, m in facs:
        f = flint.fmpq_poly(f)
        f = f / f.leading_coefficient()
        cof = S / (S.leading_coefficient() * f)
        # A_j = A * cof^{-1} mod f, divided by lc(S)
        g, s, _ = cof.xgcd(f)
        Aj = (A * s) % f
        Aj = Aj / S.leading_coefficient() / g.coeffs()[0]
        if Aj.is_zero():
            continue
        key0 = (tuple(_fq_list(f)), _key_num(a), _key_num(b))
        if f.degree() == 1:
            r = -f.coeffs()[0]
            r = Fraction(int(r.p), int(r.q))
            c = Fraction(int(Aj.coeffs()[0].p), int(Aj.coeffs()[0].q))
            va, vb = _add(a, -r), _add(b, -r)
            if _sgn(va) * _sgn(vb) > 0 and _is_zero(_add(vb, _neg(va)) if _sgn(va) > 0 else _add(va, _neg(vb))):
                continue
            tau = Transcendental(("log",) + key0, lambda prec, va=va, vb=vb: _log_abs_ball(vb, prec) - _log_abs_ball(va, prec),
                                 f"log|t-{r}|[{a},{b}]")
            out = out + LinearForm(0, {tau.key: (c, tau)})
            continue
        if f.degree() == 2:
            cs = _fq_list(f)
            beta, gam = cs[1], cs[0]
            delta = 4 * gam - beta * beta
            if delta > 0:
                ajs = _fq_list(Aj) + [Fraction(0)] * 2
                q, p = ajs[0], ajs[1]
                Da, Db = _eval(f, a), _eval(f, b)
                if not _is_zero(p) and not _is_zero(_add(Db, _neg(Da))):
                    tau = Transcendental(("logq",) + key0,
                                         lambda prec, Da=Da, Db=Db: _log_abs_ball(Db, prec) - _log_abs_ball(Da, prec),
                                         f"log({_poly_label(cs)})[{a},{b}]")
                    out = out + LinearForm(0, {tau.key: (p / 2, tau)})
                k = q - p * beta / 2
                if k != 0:
                    sd = Real.sqrt(delta)
                    coef = _div(2 * k, sd)
                    ua = _div(_add(_mul(2, a), beta), sd)
                    ub = _div(_add(_mul(2, b), beta), sd)
                    tau = Transcendental(("atan",) + key0,
                                         lambda prec, ua=ua, ub=ub: _atan_ball(ub, prec) - _atan_ball(ua, prec),
                                         f"atan[{_poly_label(cs)}]({a},{b})")
                    out = out + LinearForm(0, {tau.key: (coef, tau)})
                continue
        tau = Transcendental(("roots",) + key0 + (tuple(_fq_list(Aj)),),
                             lambda prec, f=f, Aj=Aj, a=a, b=b: _roots_log_ball(f, Aj, a, b, prec),
                             f"logsum[{_poly_label(_fq_list(f))}]({a},{b})")
        out = out + LinearForm(0, {tau.key: (1, tau)})
    return out


def _key_num(v):
    return v.to_fraction() if isinstance(v, Real) and v.is_rational() else (str(v) if isinstance(v, Real) else Fraction(v))


def _poly_label(cs):
    return " + ".join(f"{c}*t^{i}" for i, c in enumerate(cs) if c)


def _roots_log_ball(f, Aj, a, b, prec):
    """Re sum over the complex roots z of f of Aj(z)/f'(z) (log(b - z) - log(a - z)):
    the log part of the integral of Aj/f over [a, b] (f has no root on [a, b];
    t - z never crosses the branch cut there, so the difference is continuous)."""
    df = f.derivative()
    A, B = flint.acb(to_ball(a, prec)), flint.acb(to_ball(b, prec))
    acc = flint.acb(0)
    ac, dc = _fq_list(Aj), _fq_list(df)
    for z, _ in f.complex_roots():
        def at(cs):
            v = flint.acb(0)
            for c in reversed(cs):
                v = v * z + flint.acb(flint.fmpq(c.numerator, c.denominator))
            return v
        acc += at(ac) / at(dc) * ((B - z).log() - (A - z).log())
    return acc.real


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
    return flint.fmpq_poly([flint.fmpq(int(c)) for c in cs])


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
        two_pi = 2 * flint.arb.pi()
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
