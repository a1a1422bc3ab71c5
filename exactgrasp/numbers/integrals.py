"""Certified integrals of rational functions over Q (floor 2: numbers, no
geometry).

:func:`rational_integral` integrates ``N(t)/D(t)`` over ``[a, b]`` (``D``
without a zero there) into a :class:`~exactgrasp.numbers.forms.LinearForm`:
the polynomial and rational parts (Hermite reduction) exactly at the end
parameters, and the logarithmic part factor by factor of the square-free
denominator over Q: ``c (log|D(b)| - log|D(a)|)`` for linear factors and the
log half of quadratics, ``c (atan((2b + beta)/sqrt(delta)) - atan(...a...))``
for quadratics without real roots, with exact algebraic ``c``; a factor of
higher degree gives one transcendental constant whose ball sums over its
complex roots (arb's certified root finder).  A term that is exactly zero
(``|D(b)| == |D(a)|``) is dropped exactly.  The centre of mass of a part
(exactgrasp/parts/mass.py; Rao & Goldberg 1994, section 3, assumption 5)
integrates its rational arcs with it.
"""
from __future__ import annotations

from fractions import Fraction

import flint

from .forms import (LinearForm, Transcendental, exact_add, exact_div, exact_is_zero, exact_mul, exact_neg,
                    exact_sign)
from .real import Real, pi_ball, simplify_number, to_ball  # noqa: F401 (pi_ball: the doctest)

__all__ = ["rational_integral"]


def _fq_list(p):
    """Coefficient list (Fractions, constant first) of an fmpq/fmpz poly."""
    return [Fraction(int(c.p), int(c.q)) if hasattr(c, "q") else Fraction(int(c)) for c in p.coeffs()]


def _eval(p, t):
    """Exact value of the flint polynomial p at t (Fraction or Real)."""
    cs = _fq_list(flint.fmpq_poly(p))
    if isinstance(t, Real) and not t.is_rational():
        return simplify_number(Real.eval_poly(cs, t)) if cs else 0
    t = t.to_fraction() if isinstance(t, Real) else Fraction(t)
    acc = Fraction(0)
    for c in reversed(cs):
        acc = acc * t + c
    return simplify_number(acc)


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
    ``N``, ``D``: polynomials over Q (``fmpq_poly``, e.g. from
    :func:`exactgrasp.algebra.poly.rational_poly`); ``a``, ``b``: Fraction or
    Real.

    >>> from exactgrasp.algebra.poly import rational_poly
    >>> v = rational_integral(rational_poly([1]), rational_poly([1, 0, 1]), 0, 1)   # atan(1) = pi/4
    >>> (v.ball(100) * 4 - pi_ball()).contains(0), v.is_exact()
    (True, False)
    >>> rational_integral(rational_poly([0, 0, 3]), rational_poly([2]), 0, 2).exact_value()   # 3t^2/2 on [0, 2]
    4
    """
    N, D = flint.fmpq_poly(N), flint.fmpq_poly(D)
    if N.is_zero():
        return LinearForm(0)
    if D.degree() == 0:
        F = (N / D.coeffs()[0]).integral()
        return LinearForm(exact_add(_eval(F, b), exact_neg(_eval(F, a))))
    Qp, R = divmod(N, D)
    out = LinearForm(0)
    if not Qp.is_zero():
        F = Qp.integral()
        out = out + LinearForm(exact_add(_eval(F, b), exact_neg(_eval(F, a))))
    if R.is_zero():
        return out
    P, Q, A, S = _hermite(R, D)
    if not P.is_zero():
        out = out + LinearForm(exact_add(exact_div(_eval(P, b), _eval(Q, b)), exact_neg(exact_div(_eval(P, a), _eval(Q, a)))))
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
            va, vb = exact_add(a, -r), exact_add(b, -r)
            if exact_sign(va) * exact_sign(vb) > 0 and exact_is_zero(exact_add(vb, exact_neg(va)) if exact_sign(va) > 0 else exact_add(va, exact_neg(vb))):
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
                if not exact_is_zero(p) and not exact_is_zero(exact_add(Db, exact_neg(Da))):
                    tau = Transcendental(("logq",) + key0,
                                         lambda prec, Da=Da, Db=Db: _log_abs_ball(Db, prec) - _log_abs_ball(Da, prec),
                                         f"log({_poly_label(cs)})[{a},{b}]")
                    out = out + LinearForm(0, {tau.key: (p / 2, tau)})
                k = q - p * beta / 2
                if k != 0:
                    sd = Real.sqrt(delta)
                    coef = exact_div(2 * k, sd)
                    ua = exact_div(exact_add(exact_mul(2, a), beta), sd)
                    ub = exact_div(exact_add(exact_mul(2, b), beta), sd)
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
