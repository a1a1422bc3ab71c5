"""Exact geometry of one rational arc (floor 3): tangents, normals, splitting.

For ``c(t) = (X(t), Y(t)) / W(t)`` the tangent is proportional (by ``W^2 > 0``)
to ``T(t) = (X'W - XW', Y'W - YW')`` and the sign of the curvature is the sign
of ``Tx Ty' - Ty Tx'``.  A *convex piece* is a sub-range on which the
curvature has a constant non-zero sign and the tangent turns by at most 90
degrees (so no two of its points have parallel tangents, paper section 2).
``sigma = +1`` when increasing t runs counter-clockwise around the part
(the curve turns left), ``-1`` otherwise; the outward normal is
``sigma (Ty, -Tx)``.

Singular points (``T(t*) = 0``: cusps, stationary points) are the real roots
of ``g = gcd(Tx, Ty)``.  Pieces use the *reduced* tangent ``sign(g) T / g``,
which has no zero and, at a cusp ending the piece, equals the one-sided limit
of the unit tangent; the cusp point itself joins the hull's point set, so a
cusp on the hull is a vertex whose normal cone spans the gap between the
two one-sided normals.  Cut parameters (inflections, cusps) are exact:
rational or real algebraic; a piece's ends may be either, and every later
step (hull, events, friction) accepts both.  The hull of a curve that is not
convex is still made of its convex pieces (cut at these exact parameters,
then at the tangency parameters of bitangents and tangents from points,
found by the hull) and straight segments.

Orientation convention (docs/conventions.md): the part rotated by theta touches the
upper jaw with outward normal ``n = (sin theta, cos theta)``, so the
orientation at which a normal ``(nx, ny)`` points up is ``atan2(nx, ny)``: for
an arc, ``theta(t) = atan2(sigma Ty, -sigma Tx)``.
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from ..algebra import poly as P
from ..errors import UnsupportedError
from ..numbers import Orientation, Real, poly_sign_at, rational_between
from ..numbers.real import horner_ball
from .model import RationalArc

__all__ = ["ArcGeom", "convex_pieces"]


def _fz(c):
    return P.fmpz_poly(list(c))


@dataclass(frozen=True, eq=False)
class ArcGeom:
    """A convex piece of a rational arc with its polynomial data."""

    arc: RationalArc
    ta: object  # exact start parameter (Fraction or Real)
    tb: object  # exact end parameter, ta < tb
    sigma: int

    def __post_init__(self):
        X, Y, W = _fz(self.arc.X), _fz(self.arc.Y), _fz(self.arc.W)
        Tx, Ty = reduced_tangent(X, Y, W, self.ta, self.tb)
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
        """The orientation at which the point c(t) touches the upper jaw.

        For algebraic t it is built in canonical form: the sign of cx(t) and
        the slope cy(t) / cx(t) in one resultant, instead of the two
        coordinates (two resultants) whose slope would then need an
        elimination in two variables."""
        cx, cy = self.theta_polys()
        if isinstance(t, Real) and not t.is_rational():
            sx = poly_sign_at(cx, t)
            if sx == 0:
                return Orientation(0, poly_sign_at(cy, t))
            k = Real.eval_rational_function([int(c) for c in cy.coeffs()], [int(c) for c in cx.coeffs()], t)
            if k.is_rational():
                q = k.to_fraction()
                return Orientation(sx * q.denominator, sx * q.numerator)
            o = Orientation(sx, k if sx > 0 else -k)
            o._canon = (sx, k)
            return o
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
        if len(cands) > 1:
            # an algebraic theta: the eliminant also vanishes where the tangent
            # is parallel to a conjugate direction; exclude those by balls
            # (the true root is unique on a piece turning <= 90 degrees)
            cands = _exclude_by_balls(cx, cy, ux, uy, cands)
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
        f = P.fmpq_poly([int(c) for c in t.minimal_polynomial.coeffs()])
        rx = P.fmpq_poly([int(c) for c in cx.coeffs()]) % f
        ry = P.fmpq_poly([int(c) for c in cy.coeffs()]) % f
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

def _exclude_by_balls(cx, cy, ux, uy, cands):
    """The candidates t at which the direction (cx, cy)(t) is not certainly
    off the direction (ux, uy): cross product certainly non-zero or dot
    product certainly negative, in arb balls at increasing precision.  Stops
    as soon as one candidate is left (the caller knows one is the answer)."""
    from ..numbers import to_ball
    left = list(cands)
    for prec in (64, 256, 1024):
        bx, by = to_ball(ux, prec), to_ball(uy, prec)
        keep = []
        for r in left:
            rb = to_ball(r, prec)
            vx, vy = _horner(cx, rb), _horner(cy, rb)
            cr, dt = vx * by - vy * bx, vx * bx + vy * by
            if cr > 0 or cr < 0 or dt < 0:
                continue
            keep.append(r)
        left = keep
        if len(left) <= 1:
            break
    return left


def _horner(f, b):
    return horner_ball(f, b)


def tangent(X, Y, W):
    """``(X'W - XW', Y'W - YW')``: the velocity of ``(X, Y)/W`` times ``W^2``."""
    return X.derivative() * W - X * W.derivative(), Y.derivative() * W - Y * W.derivative()


def singular_factor(Tx, Ty):
    """The primitive gcd of the tangent's components: its real roots are the
    singular points (``T = 0``: cusps and stationary points) of the curve."""
    g = Tx.gcd(Ty)
    return g if g.degree() <= 0 else g / g.content()


def reduced_tangent(X, Y, W, ta, tb):
    """The tangent ``T`` divided by its singular factor ``g``, with the sign
    of ``g`` on the open range (ta, tb) (which holds no root of g): a
    polynomial direction field that points along increasing t on (ta, tb)
    and has no zero anywhere, so it extends continuously to the ends.

    At a singular end (a cusp, where ``T(t*) = 0``) its value is the limit
    of the unit tangent from inside the range: the cusp's one-sided tangent
    direction.  Dividing by ``g`` changes no sign inside the range (the
    factor is ``sign(g) g > 0`` there), and the curvature's sign is that of
    ``g^2`` times the reduced curvature.
    """
    Tx, Ty = tangent(X, Y, W)
    g = singular_factor(Tx, Ty)
    if g.degree() <= 0:
        return Tx, Ty
    Tx, Ty = Tx / g, Ty / g
    if poly_sign_at(g, rational_between(ta, tb)) < 0:
        Tx, Ty = -Tx, -Ty
    return Tx, Ty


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
    join the point set (the end-points of the arc and of straight pieces,
    and the singular points).  Splits happen at inflections (roots of the
    curvature numerator), at singular points (``T = 0``) and at rational
    parameters that keep each piece's turning at most 90 degrees.  Split
    parameters are exact: rational, or real algebraic (an inflection or a
    cusp at an irrational parameter); every later step accepts both.

    A cusp ends the pieces on either side of it; its point joins the point
    set, so on the hull it is a vertex whose normal cone spans the gap
    between the one-sided tangent directions (:func:`reduced_tangent`).
    """
    X, Y, W = _fz(arc.X), _fz(arc.Y), _fz(arc.W)
    Tx, Ty = tangent(X, Y, W)
    t0, t1 = arc.t0, arc.t1
    points = [arc.point(t0), arc.point(t1)]
    if Tx.is_zero() and Ty.is_zero():
        return [], points[:1]
    sing = singular_factor(Tx, Ty)
    kappa = Tx * Ty.derivative() - Ty * Tx.derivative()
    if kappa.is_zero():  # a straight segment (possibly retraced): its extreme points
        return [], points + [arc.point(r) for r in _roots_in(sing, t0, t1)]
    sroots = _roots_in(sing, t0, t1)
    cuts = set(_roots_in(kappa, t0, t1)) | set(sroots)
    points += [arc.point(_simp(r)) for r in sroots]
    bounds = [Real(t0)] + sorted(cuts) + [Real(t1)]
    if sing.degree() > 0:
        Tx, Ty = Tx / sing, Ty / sing
    pieces = []
    for a, b in zip(bounds, bounds[1:]):
        tm = rational_between(a, b)
        s = poly_sign_at(kappa, tm)
        sigma = 1 if s > 0 else -1
        sg = poly_sign_at(sing, tm) if sing.degree() > 0 else 1
        tx, ty = (Tx, Ty) if sg > 0 else (-Tx, -Ty)
        for lo, hi in _split_turning(tx, ty, _simp(a), _simp(b)):
            pieces.append(ArcGeom(arc, lo, hi, sigma))
    return pieces, points


def _simp(x):
    return x.to_fraction() if isinstance(x, Real) and x.is_rational() else x


def _split_turning(Tx, Ty, a, b, depth=0):
    """Sub-ranges of [a, b] on each of which the tangent (Tx, Ty), which has
    no zero on [a, b] and turns monotonically there, turns <= 90 degrees.

    The test uses a rational reference direction, the tangent at a rational
    end: the turning is <= 90 degrees iff the dot product with it has no
    sign change inside and is >= 0 at the other end.  A range with two
    irrational ends is first cut at a rational parameter."""
    ref, other = (a, b) if _rat(a) else ((b, a) if _rat(b) else (None, None))
    ok = False
    if ref is not None:
        rx, ry = Fraction(_q(_ev(Tx, ref))), Fraction(_q(_ev(Ty, ref)))
        L = rx.denominator * ry.denominator
        dot = Tx * int(rx * L) + Ty * int(ry * L)
        ok = not _roots_in(dot, a, b) and poly_sign_at(dot, other) >= 0
    if ok:
        return [(a, b)]
    if depth > 200:  # pragma: no cover - a non-singular tangent turns continuously
        raise UnsupportedError("could not split a curve into convex pieces")
    m = rational_between(a, b)
    return _split_turning(Tx, Ty, a, m, depth + 1) + _split_turning(Tx, Ty, m, b, depth + 1)
