"""Exact geometry of one rational arc (floor 3): tangents, normals, splitting.

For ``c(t) = (X(t), Y(t)) / W(t)`` the tangent is proportional (by ``W^2 > 0``)
to ``T(t) = (X'W - XW', Y'W - YW')`` and the sign of the curvature is the sign
of ``Tx Ty' - Ty Tx'``.  A *convex piece* is a sub-range on which the
curvature has a constant non-zero sign and the tangent turns by at most 90
degrees (so no two of its points have parallel tangents, paper section 2).
``sigma = +1`` when increasing t runs counter-clockwise around the part
(the curve turns left), ``-1`` otherwise; the outward normal is
``sigma (Ty, -Tx)``.

Orientation convention (docs/conventions.md): the part rotated by theta touches the
upper jaw with outward normal ``n = (sin theta, cos theta)``, so the
orientation at which a normal ``(nx, ny)`` points up is ``atan2(nx, ny)``: for
an arc, ``theta(t) = atan2(sigma Ty, -sigma Tx)``.
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import flint

from ..algebra import poly as P
from ..errors import UnsupportedError
from ..numbers import Orientation, Real, poly_sign_at, rational_between
from .model import RationalArc

__all__ = ["ArcGeom", "convex_pieces"]


def _fz(c):
    return flint.fmpz_poly(list(c))


@dataclass(frozen=True, eq=False)
class ArcGeom:
    """A convex piece of a rational arc with its polynomial data."""

    arc: RationalArc
    ta: object  # exact start parameter (Fraction or Real)
    tb: object  # exact end parameter, ta < tb
    sigma: int

    def __post_init__(self):
        X, Y, W = _fz(self.arc.X), _fz(self.arc.Y), _fz(self.arc.W)
        Tx = X.derivative() * W - X * W.derivative()
        Ty = Y.derivative() * W - Y * W.derivative()
        object.__setattr__(self, "_p", (X, Y, W, Tx, Ty))

    # polynomial views
    @property
    def X(self):
        return self._p[0]

    @property
    def Y(self):
        return self._p[1]

    @property
    def W(self):
        return self._p[2]

    @property
    def Tx(self):
        return self._p[3]

    @property
    def Ty(self):
        return self._p[4]

    def theta_polys(self):
        """(cx, cy): theta(t) = atan2(cy(t), cx(t))."""
        s = self.sigma
        return (-self.Tx if s > 0 else self.Tx), (self.Ty if s > 0 else -self.Ty)

    def theta_at(self, t) -> Orientation:
        """The orientation at which the point c(t) touches the upper jaw."""
        cx, cy = self.theta_polys()
        return Orientation(_ev(cx, t), _ev(cy, t))

    def point(self, t):
        return self.arc.point(t)

    def theta_range(self):
        """(theta_start, theta_end, t_at_start, t_at_end) in increasing theta."""
        a, b = self.theta_at(self.ta), self.theta_at(self.tb)
        if self.sigma > 0:  # theta decreases as t increases
            return b, a, self.tb, self.ta
        return a, b, self.ta, self.tb

    def param_at(self, theta: Orientation, lo=None, hi=None):
        """The parameter t in [lo, hi] (default: the piece) with theta(t) == theta.

        The direction at t is parallel to theta exactly at the roots of one
        polynomial; on a piece turning at most 90 degrees a theta of its range
        has exactly one such root in [lo, hi], so no equality of algebraic
        angles has to be decided.  Results are cached per (theta, lo, hi)."""
        lo = self.ta if lo is None else lo
        hi = self.tb if hi is None else hi
        known = self.__dict__.get("_known")
        if known is not None:
            k = known.get(id(theta))
            if k is not None and k[0] is theta and lo <= k[1] <= hi:
                return k[1]
        cache = self.__dict__.setdefault("_param_cache", {})
        ck = (id(theta), id(lo), id(hi))
        hit = cache.get(ck)
        if hit is not None and hit[0] is theta and hit[1] is lo and hit[2] is hi:
            return hit[3]
        r = self._param_at(theta, lo, hi)
        if len(cache) > 4096:
            cache.clear()
        cache[ck] = (theta, lo, hi, r)
        return r

    def _param_at(self, theta, lo, hi):
        cx, cy = self.theta_polys()
        ux, uy = theta.x, theta.y
        if _rat(ux) and _rat(uy):
            ux, uy = Fraction(_q(ux)), Fraction(_q(uy))
            L = ux.denominator * uy.denominator
            f = cx * int(uy * L) - cy * int(ux * L)
        else:
            f = _eliminate_direction(cx, cy, ux, uy)
        if f.is_zero():  # pragma: no cover - a convex piece has a turning tangent
            raise AssertionError("tangent direction constant on a convex piece")
        cands = [r for r in Real.roots(f) if lo <= r <= hi]
        if len(cands) == 1:
            r = cands[0]
            return lo if r == lo else (hi if r == hi else r)
        for end in (lo, hi):  # pragma: no cover - defensive: several candidates
            if self.theta_at(end) == theta:
                return end
        for r in cands:  # pragma: no cover
            if self.theta_at(r) == theta:
                return r
        raise ValueError("orientation outside the arc's range")  # pragma: no cover

    def remember(self, theta: Orientation, t):
        """Record that theta(t) == theta (so param_at(theta) needs no solving)."""
        known = self.__dict__.setdefault("_known", {})
        if len(known) > 8192:
            known.clear()
        known[id(theta)] = (theta, t)

    def theta_at_exact(self, t) -> Orientation:
        """theta(t) with integer coordinates whenever the direction is rational.

        For algebraic t with minimal polynomial f the slope cy(t)/cx(t) is
        rational iff the remainders cy mod f and cx mod f are proportional
        (f divides cy - k cx): a remainder test, no new algebraic numbers."""
        if not (isinstance(t, Real) and not t.is_rational()):
            return self.theta_at(t)
        cx, cy = self.theta_polys()
        f = flint.fmpq_poly([int(c) for c in t.minimal_polynomial.coeffs()])
        rx = flint.fmpq_poly([int(c) for c in cx.coeffs()]) % f
        ry = flint.fmpq_poly([int(c) for c in cy.coeffs()]) % f
        if rx.is_zero():
            return Orientation(0, poly_sign_at(cy, t))
        k = None
        if ry.is_zero():
            k = Fraction(0)
        elif rx.degree() == ry.degree():
            q = ry.coeffs()[-1] / rx.coeffs()[-1]
            if (ry - rx * q).is_zero():
                k = Fraction(int(q.p), int(q.q))
        if k is None:
            return self.theta_at(t)
        sx = poly_sign_at(cx, t)
        return Orientation(sx * k.denominator, sx * k.numerator)

def _eliminate_direction(cx, cy, ux, uy):
    """A non-zero rational polynomial in t vanishing where (cx, cy)(t) is
    parallel to the algebraic direction (ux, uy)."""
    from ..numbers import as_real
    ux, uy = as_real(ux), as_real(uy)
    if ux.sign() == 0:
        return cx
    k = uy / ux  # slope: cross = cx*uy - cy*ux = ux (k cx - cy)
    if k.is_rational():
        q = k.to_fraction()
        return cx * q.numerator - cy * q.denominator
    x, y = P.BIVARIATE.gens()  # x = t, y = k
    kf = _in_y(k.minimal_polynomial)
    g = _in_x(cx) * y - _in_x(cy)
    return P.resultant_y(kf, g)


def _in_x(f):
    return P.to_bivariate(f, "x")


def _in_y(f):
    return P.to_bivariate(f, "y")


def _rat(v):
    return isinstance(v, (int, Fraction)) or (isinstance(v, Real) and v.is_rational())


def _q(v):
    return v.to_fraction() if isinstance(v, Real) else v


def _ev(f, t):
    """Exact value of the integer polynomial f at the exact t."""
    if isinstance(t, Real) and not t.is_rational():
        return Real.eval_poly([int(c) for c in f.coeffs()], t)
    t = _q(t)
    v = P.value_at(f, t)
    return v.numerator if v.denominator == 1 else v


def _roots_in(f, lo, hi):
    """Real roots of f strictly inside (lo, hi)."""
    if f.degree() <= 0:
        return []
    return [r for r in Real.roots(f) if lo < r < hi]


def convex_pieces(arc: RationalArc):
    """Split an arc into convex pieces (:class:`ArcGeom`) and report its
    straight parts.

    Returns ``(pieces, points)``: ``points`` are the exact points that must
    join the point set (the end-points of the arc and of straight pieces).
    Splits happen at inflections (roots of the curvature numerator), at
    singular points (``T = 0``) and at rational parameters that keep each
    piece's turning at most 90 degrees.
    """
    X, Y, W = _fz(arc.X), _fz(arc.Y), _fz(arc.W)
    Tx = X.derivative() * W - X * W.derivative()
    Ty = Y.derivative() * W - Y * W.derivative()
    t0, t1 = arc.t0, arc.t1
    points = [arc.point(t0), arc.point(t1)]
    if Tx.is_zero() and Ty.is_zero():
        return [], points[:1]
    sing = Tx.gcd(Ty)
    kappa = Tx * Ty.derivative() - Ty * Tx.derivative()
    if kappa.is_zero():  # a straight segment: its end-points are enough
        return [], points
    cuts = set()
    for r in _roots_in(kappa, t0, t1) + _roots_in(sing, t0, t1):
        cuts.add(r)
    for r in _roots_in(sing, t0, t1):
        if not r.is_rational():
            raise UnsupportedError("a curve with a singular point at an irrational parameter is not supported yet")
        points.append(arc.point(r))
    bounds = [Real(t0)] + sorted(cuts) + [Real(t1)]
    pieces = []
    for a, b in zip(bounds, bounds[1:]):
        tm = rational_between(a, b)
        s = poly_sign_at(kappa, tm)
        sigma = 1 if s > 0 else -1
        for lo, hi in _split_turning(Tx, Ty, _simp(a), _simp(b)):
            pieces.append(ArcGeom(arc, lo, hi, sigma))
    return pieces, points


def _simp(x):
    return x.to_fraction() if isinstance(x, Real) and x.is_rational() else x


def _split_turning(Tx, Ty, a, b, depth=0):
    """Sub-ranges of (a, b) on each of which the tangent turns <= 90 degrees."""
    ax, ay = _ev(Tx, a), _ev(Ty, a)
    ok = False
    if _rat(ax) and _rat(ay):
        ax, ay = Fraction(_q(ax)), Fraction(_q(ay))
        L = ax.denominator * ay.denominator
        dot = Tx * int(ax * L) + Ty * int(ay * L)
        ok = not _roots_in(dot, a, b) and poly_sign_at(dot, b) >= 0
    if ok:
        return [(a, b)]
    if depth > 60:  # pragma: no cover
        raise UnsupportedError("could not split a curve into convex pieces")
    m = rational_between(a, b)
    return _split_turning(Tx, Ty, a, m, depth + 1) + _split_turning(Tx, Ty, m, b, depth + 1)
