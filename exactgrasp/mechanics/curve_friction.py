"""Friction where a rational curve faces a circle arc or an algebraic vertex
(paper section 2: eqs. (3)-(6), Lemma 1; section 3.3, Theorem 3).

On such a contact event one jaw touches a convex piece of a rational curve
``c(t) = (X, Y) / W`` and the other a *partner*: a circular arc of centre
``C`` and radius ``r`` (the contact is ``C -+ r n``), or a vertex ``C``
(``r = 0``), with ``C`` and ``r^2`` any exact real algebraic numbers.  With
``N = sigma (Ty, -Tx)`` the curve's outward normal direction (``n = N /
|N|``) and ``W > 0`` on the piece, the contact polynomials of
:mod:`exactgrasp.parts.branch` at the point ``C`` give, for either jaw
holding the curve (docs/conventions.md: ``D = cross(p - q, n)``, ``d = (p -
q).n``),

    W |N| D = Dp(t) = cross-term of c(t) - C,
    W |N| d = dp(t) + r W |N|,       dp(t) = W (c(t) - C).N:

the circle's radius enters only through ``d`` (its normal IS the jaw normal,
so ``cross(r n, n) = 0``), and it enters as ``r sqrt(H)``, ``H = W^2 (Tx^2 +
Ty^2)``.  For mu = a / b the boundaries of F (systems (5) and (6), absolute
value removed by keeping signs) are the zeros of

    b D -+ a d  ~  f(t) -+ a r sqrt(H(t)),     f = b Dp -+ a dp,

one polynomial ``f`` affine in ``C``.  Its sign at a parameter t is read
without building ``sqrt(H)``: where ``f`` has the sign of the radius term (or
is 0) that sign wins, otherwise the sign is ``sign(f) sign(f^2 - a^2 r^2
H)``.  Sign changes can happen only at real roots of ``G = f^2 - a^2 r^2 H``
(for a vertex, of ``f`` itself); with irrational ``C`` or ``r^2`` at the
roots of the *norm* of G: the product over all conjugates of the algebraic
data, one integer polynomial in t by resultants
(:func:`exactgrasp.algebra.norms.eliminant`).  The roots in the event's
parameter window are isolated exactly; those at which an arb ball of ``f -+
a r sqrt(H)`` certainly misses 0 are dropped (spurious conjugate roots, or
roots of the other sign of the square root), the rest are boundaries, and
the sign on each gap is decided at a rational parameter by certified signs.
A boundary's orientation is the curve's exact normal direction at the root,
``theta(t)`` (:meth:`ArcGeom.theta_at_exact`), as on every other curve
event.

Theorem 3 bounds on these events: ``|D| / d = |Dp| / (dp + r sqrt(H))`` at a
parameter t is built in one elimination, ``(Dp - z dp)^2 - r^2 H z^2 = 0``
over t, ``C`` and ``r^2`` (``Dp - z dp = 0`` for a vertex), its root picked
by balls.  The interior extrema of ``D / d`` along the curve are roots of
``H (2 J)^2 - r^2 (Dp H' - 2 Dp' H)^2`` with ``J = Dp' dp - Dp dp'`` (``J``
itself for a vertex), whose values are candidates for ``mu_disk``.

>>> from exactgrasp.parts.loader import part_from_dict
>>> from exactgrasp.parts.hull import convex_hull
>>> from exactgrasp.mechanics import frictional_orientations
>>> D = {"arcs": [{"center": [0, 0], "from": [0, -1], "to": [1, 0]},
...               {"center": [0, 0], "from": [1, 0], "to": [0, 1]}],
...      "curves": [{"x": "t**2 - 1", "y": "t", "t": [-1, 1]}]}
>>> h = convex_hull(part_from_dict(D))
>>> len(frictional_orientations(h, "1/7").intervals)
4
>>> from exactgrasp.mechanics import theorem3_bounds
>>> str(theorem3_bounds(h).mu_disk)     # 1 / (2 + sqrt(5)), at the parabola's ends
'-2 + sqrt(5)'

References
----------
Rao & Goldberg (1994), section 2, equations (3)-(6) and Lemma 1; section 3.3
(Theorem 3).
"""
from __future__ import annotations

from fractions import Fraction

from ..algebra.norms import eliminant
from ..numbers import Orientation, Real, as_real, certified_sign, rational_between, to_ball
from ..numbers.real import minimal_polynomial_coefficients, root_of, roots_between, simplify_number
from ..parts import branch
from ..parts.circles import CircleArc

__all__ = ["is_curve_partner_event", "CurveContact", "event_runs", "frictional_arcs", "strictly_frictional",
           "contact_points", "slope_ratio", "slope_ratio_ball", "critical_ratios", "critical_params", "critical_candidates", "max_ratio",
           "partner_of"]


# ------------------------------------------------------------ small helpers

def _is_rat(v) -> bool:
    return not isinstance(v, Real) or v.is_rational()


_minpoly = minimal_polynomial_coefficients


def _ints(f):
    return [int(c) for c in f.coeffs()] or [0]


def _horner(cs, x):
    acc = 0 * x
    for c in reversed(cs):
        acc = acc * x + c
    return acc


def _deriv(cs):
    return [k * cs[k] for k in range(1, len(cs))] or [0]


def _mul(a, b):
    out = [0] * (len(a) + len(b) - 1)
    for i, x in enumerate(a):
        if x:
            for j, y in enumerate(b):
                out[i + j] += x * y
    return out


def _sgn(v) -> int:
    return (v > 0) - (v < 0)


def partner_of(e):
    """(curve piece, partner feature, flip) of an event with one rational
    curve piece: flip is True when the curve is the lower contact."""
    if e.upper.is_arc:
        return e.upper, e.lower.feature, False
    return e.lower, e.upper.feature, True


def _partner_data(f):
    """(centre, r^2) of a partner: a circle arc, or a vertex (r^2 = 0)."""
    if f.__class__ is CircleArc:
        return f.center, f.r2
    return f.point, 0


def is_curve_partner_event(e) -> bool:
    """Does the event pair one rational curve piece with a circle arc or with
    a vertex of irrational coordinates (the events this module solves)?"""
    if e.upper.is_arc == e.lower.is_arc:
        return False
    _, f, _ = partner_of(e)
    if f.__class__ is CircleArc:
        return True
    x, y = f.point
    return not (_is_rat(x) and _is_rat(y))


# ------------------------------------------------------------ the contact

class CurveContact:
    """The sign of ``kD D + kd d`` along a curve piece A against a partner of
    centre ``center`` and squared radius ``r2`` (module docstring), as a
    function of A's parameter t: ``sign(f(t) + kd sqrt(r2 H(t)))`` with
    ``f = f0 + Cx f1 + Cy f2``.

    ``norm`` is a non-zero integer polynomial whose real roots include every
    zero of the contact function; :meth:`sign` is exact at any exact t;
    :meth:`may_vanish` is a ball filter (False proves t is not a zero)."""

    def __init__(self, A, center, r2, kD, kd):
        terms = branch.point_terms(A, ("comb", kD, kd))
        self.f = [_ints(g) for g in terms]
        W, Tx, Ty = _ints(A.W), _ints(A.Tx), _ints(A.Ty)
        self.H = _mul(_mul(W, W), [a + b for a, b in _pad(_mul(Tx, Tx), _mul(Ty, Ty))])
        self.cx, self.cy = center
        self.r2 = r2
        self.kd = kd
        self.circle = not (r2 == 0) and kd != 0
        self.norm = self._norm()

    # f(t) and G(t) = f^2 - kd^2 r2 H as expressions of (t, cx, cy, r2)
    def _f(self, t, cx, cy):
        f0, f1, f2 = self.f
        return _horner(f0, t) + cx * _horner(f1, t) + cy * _horner(f2, t)

    def _G(self, t, cx, cy, r2):
        v = self._f(t, cx, cy)
        return v * v - (self.kd * self.kd) * r2 * _horner(self.H, t)

    def _norm(self):
        if self.circle:
            R = eliminant(lambda t, cx, cy, r2: self._G(t, cx, cy, r2),
                          [_minpoly(self.cx), _minpoly(self.cy), _minpoly(self.r2)])
        else:
            R = eliminant(lambda t, cx, cy: self._f(t, cx, cy), [_minpoly(self.cx), _minpoly(self.cy)])
        return R

    def sign(self, t) -> int:
        """The exact sign of the contact function at the exact parameter t."""
        if _is_rat(t):
            q = t.to_fraction() if isinstance(t, Real) else Fraction(t)
            f0, f1, f2 = (_horner(c, q) for c in self.f)
            fs = certified_sign(lambda a, b, c, x, y: a + b * x + c * y, f0, f1, f2, self.cx, self.cy)
            if not self.circle:
                return fs
            if fs == _sgn(self.kd) or fs == 0:
                return _sgn(self.kd)
            h = _horner(self.H, q) * self.kd * self.kd
            g = certified_sign(lambda a, b, c, x, y, r2, h: (a + b * x + c * y) ** 2 - r2 * h,
                               f0, f1, f2, self.cx, self.cy, self.r2, h)
            return fs * g
        fs = certified_sign(self._f, t, self.cx, self.cy)
        if not self.circle:
            return fs
        if fs == _sgn(self.kd) or fs == 0:
            return _sgn(self.kd)
        return fs * certified_sign(self._G, t, self.cx, self.cy, self.r2)

    def may_vanish(self, t) -> bool:
        """False when arb balls prove the contact function non-zero at t."""
        for prec in (64, 128, 256):
            tb = to_ball(t, prec)
            v = self._f(tb, to_ball(self.cx, prec), to_ball(self.cy, prec))
            if self.circle:
                v = v + self.kd * (to_ball(self.r2, prec) * _horner(self.H, tb)).sqrt()
            if v.is_finite() and not v.contains(0):
                return False
        return True


def _pad(a, b):
    n = max(len(a), len(b))
    return zip(a + [0] * (n - len(a)), b + [0] * (n - len(b)))


_CONTACTS = {}


def _contact(A, center, r2, kD, kd) -> CurveContact:
    """CurveContact cached per (curve piece, partner data, kind)."""
    key = (id(A), id(center), id(r2), kD, kd)
    hit = _CONTACTS.get(key)
    if hit is not None and hit[0] is A and hit[1] is center and hit[2] is r2:
        return hit[3]
    if len(_CONTACTS) > 4096:
        _CONTACTS.clear()
    c = CurveContact(A, center, r2, kD, kd)
    _CONTACTS[key] = (A, center, r2, c)
    return c


def _window(e):
    """(A, t_from, t_to, lo, hi, flip, partner feature) of the event."""
    piece, f, flip = partner_of(e)
    A = piece.feature
    lo, hi = (piece.t_start, piece.t_end) if piece.t_start < piece.t_end else (piece.t_end, piece.t_start)
    th_s, th_e = (e.start.plus_pi(), e.end.plus_pi()) if flip else (e.start, e.end)
    t_from = piece.t_start if th_s == piece.start else A.param_at(th_s, lo, hi)
    t_to = piece.t_end if th_e == piece.end else A.param_at(th_e, lo, hi)
    return A, t_from, t_to, lo, hi, flip, f


def event_runs(e, kD, kd):
    """Sign runs ``(theta_start, theta_end, sign)`` of ``kD D + kd d`` over the
    event [e.start, e.end) in increasing theta, every zero a run boundary
    (touching zeros included: the sets built from them are open)."""
    A, t_from, t_to, _, _, flip, f = _window(e)
    center, r2 = _partner_data(f)
    cc = _contact(A, center, r2, kD, kd)
    a, b = (t_from, t_to) if t_from < t_to else (t_to, t_from)
    cands = [] if cc.norm.is_zero() else [r for r in roots_between(cc.norm, a, b) if cc.may_vanish(r)]
    bounds = [a] + cands + [b]
    gaps = [(s, t, cc.sign(rational_between(s, t))) for s, t in zip(bounds, bounds[1:])]

    def th(t):
        o = A.theta_at_exact(t)
        A.remember(o, t)
        return o.plus_pi() if flip else o

    runs = []
    for s, t, sg in gaps:
        ts = e.start if s == t_from else (e.end if s == t_to else th(s))
        tt = e.start if t == t_from else (e.end if t == t_to else th(t))
        runs.append((ts, tt, sg) if t_from < t_to else (tt, ts, sg))
    if not t_from < t_to:
        runs.reverse()
    return runs, len(cands)


def frictional_arcs(e, mu: Fraction, counts=None):
    """(minus, plus): the open arcs of the event where ``b D - a d < 0`` and
    where ``b D + a d > 0`` (mu = a / b), each in ccw order."""
    a, b = mu.numerator, mu.denominator
    rm, nm = event_runs(e, b, -a)
    rp, np_ = event_runs(e, b, a)
    if counts is not None:
        piece, f, _ = partner_of(e)
        kappa = max(piece.feature.arc.degree, 2 if f.__class__ is CircleArc else 1)
        counts.append((e.kind, kappa, nm, np_))
    return [(s, t) for s, t, sg in rm if sg < 0], [(s, t) for s, t, sg in rp if sg > 0]


def _param(e, theta):
    A, _, _, lo, hi, flip, f = _window(e)
    return A, A.param_at(theta.plus_pi() if flip else theta, lo, hi), f


def strictly_frictional(e, theta: Orientation, mu: Fraction) -> bool:
    """|D| < mu d at theta on the event's configuration (exact)."""
    a, b = mu.numerator, mu.denominator
    A, t, f = _param(e, theta)
    center, r2 = _partner_data(f)
    return _contact(A, center, r2, b, -a).sign(t) < 0 and _contact(A, center, r2, b, a).sign(t) > 0


def contact_points(e, theta: Orientation):
    """The exact upper and lower contact points at theta."""
    A, t, f = _param(e, theta)
    p = A.point(t)
    if f.__class__ is CircleArc:
        x, y = theta.x, theta.y
        inv = Real.sqrt(as_real(x * x + y * y)).inverse()
        nx, ny = as_real(y) * inv, as_real(x) * inv
        sgn = 1 if e.upper.feature is f else -1
        r = f.radius
        q = (simplify_number(f.center[0] + sgn * r * nx), simplify_number(f.center[1] + sgn * r * ny))
    else:
        q = f.point
    return (q, p) if e.upper.feature is f else (p, q)


# ------------------------------------------------------------ Theorem 3

def _Dd(A):
    """(Dp, dp): the point terms of D and d as triples of coefficient lists."""
    D = [_ints(g) for g in branch.point_terms(A, "dprime")]
    d = [_ints(g) for g in branch.point_terms(A, "support")]
    return D, d


def _aff(terms, t, cx, cy):
    return _horner(terms[0], t) + cx * _horner(terms[1], t) + cy * _horner(terms[2], t)


def _ratio_at_param(A, f, t):
    """|D| / d at the curve parameter t (exact), in one elimination."""
    center, r2 = _partner_data(f)
    cx, cy = center
    Dt, dt = _Dd(A)
    W, Tx, Ty = _ints(A.W), _ints(A.Tx), _ints(A.Ty)
    H = _mul(_mul(W, W), [a + b for a, b in _pad(_mul(Tx, Tx), _mul(Ty, Ty))])
    sD = certified_sign(lambda t, x, y: _aff(Dt, t, x, y), t, cx, cy)
    if sD == 0:
        return Fraction(0)
    circle = not r2 == 0
    if all(_is_rat(v) for v in (t, cx, cy, r2)) and not circle:
        q = [v.to_fraction() if isinstance(v, Real) else Fraction(v) for v in (t, cx, cy)]
        return abs(Fraction(_aff(Dt, *q)) / _aff(dt, *q))
    if circle:
        def build(z, t, x, y, r2):
            Dv, dv = _aff(Dt, t, x, y), _aff(dt, t, x, y)
            u = Dv - z * dv
            return u * u - r2 * _horner(H, t) * z * z
        R = eliminant(build, [_minpoly(t), _minpoly(cx), _minpoly(cy), _minpoly(r2)])
    else:
        R = eliminant(lambda z, t, x, y: _aff(Dt, t, x, y) - z * _aff(dt, t, x, y),
                      [_minpoly(t), _minpoly(cx), _minpoly(cy)])

    def ball(prec):
        tb, xb, yb = to_ball(t, prec), to_ball(cx, prec), to_ball(cy, prec)
        den = _aff(dt, tb, xb, yb)
        if circle:
            den = den + (to_ball(r2, prec) * _horner(H, tb)).sqrt()
        return _aff(Dt, tb, xb, yb) / den
    v = root_of(R, ball)
    v = abs(v)
    return v.to_fraction() if v.is_rational() else v


def _ratio_ball(A, f, t, prec):
    """An arb ball of |D| / d at the curve parameter t (a certified filter)."""
    center, r2 = _partner_data(f)
    Dt, dt = _Dd(A)
    tb, xb, yb = to_ball(t, prec), to_ball(center[0], prec), to_ball(center[1], prec)
    den = _aff(dt, tb, xb, yb)
    if not r2 == 0:
        W, Tx, Ty = _ints(A.W), _ints(A.Tx), _ints(A.Ty)
        H = _mul(_mul(W, W), [a + b for a, b in _pad(_mul(Tx, Tx), _mul(Ty, Ty))])
        den = den + (to_ball(r2, prec) * _horner(H, tb)).sqrt()
    return abs(_aff(Dt, tb, xb, yb)) / den


def slope_ratio(e, theta: Orientation):
    """|d'| / d = |D| / d of the event's configuration at theta (exact)."""
    A, t, f = _param(e, theta)
    return _ratio_at_param(A, f, t)


def slope_ratio_ball(e, theta: Orientation, prec: int):
    """An arb enclosure of :func:`slope_ratio` (the exact value is built only
    for the candidates the balls cannot exclude)."""
    A, t, f = _param(e, theta)
    return _ratio_ball(A, f, t, prec)


def max_ratio(cands, floor=None):
    """The exact largest |D| / d over candidates ``(A, partner, t)``, or None
    when every candidate is certainly below the exact ``floor``: balls at
    64, 256 and 1024 bits drop every candidate certainly below another (or
    below the floor); only the survivors (one, unless values tie) are built
    exactly."""
    alive = list(cands)
    for prec in (64, 256, 1024):
        if not alive or (len(alive) == 1 and floor is None):
            break
        balls = [_ratio_ball(A, f, t, prec) for A, f, t in alive]
        fin = [b for b in balls if b.is_finite()]
        if floor is not None:
            fin.append(to_ball(floor, prec))
        if not fin:
            continue
        bar = max(fin, key=lambda b: float(b.lower()))
        alive = [c for c, b in zip(alive, balls) if not (b.is_finite() and b.upper() < bar.lower())]
    vals = [_ratio_at_param(A, f, t) for A, f, t in alive]
    return max(vals, key=as_real) if vals else None


def critical_ratios(e):
    """[the largest |D| / d at the interior critical parameters of D / d on
    the event] (or []): every candidate is a value attained on the event, so
    only their maximum can be the supremum; balls pick it
    (:func:`max_ratio`) and only it is built exactly."""
    ts = critical_params(e)
    if not ts:
        return []
    A, _, _, _, _, _, f = _window(e)
    return [max_ratio([(A, f, t) for t in ts])]


def critical_candidates(e):
    """``(A, partner, t)`` for each interior critical parameter t of D / d on
    the event (the input of :func:`max_ratio`)."""
    A, _, _, _, _, _, f = _window(e)
    return [(A, f, t) for t in critical_params(e)]


def critical_params(e):
    """The curve parameters of the interior critical points of D / d on the
    event (a superset: roots of the norm of the critical polynomial)."""
    A, t_from, t_to, _, _, _, f = _window(e)
    center, r2 = _partner_data(f)
    cx, cy = center
    Dt, dt = _Dd(A)
    dD = [_deriv(c) for c in Dt]
    dd = [_deriv(c) for c in dt]
    W, Tx, Ty = _ints(A.W), _ints(A.Tx), _ints(A.Ty)
    H = _mul(_mul(W, W), [a + b for a, b in _pad(_mul(Tx, Tx), _mul(Ty, Ty))])
    dH = _deriv(H)
    circle = not r2 == 0

    def J(t, x, y):
        return _aff(dD, t, x, y) * _aff(dt, t, x, y) - _aff(Dt, t, x, y) * _aff(dd, t, x, y)
    if circle:
        def build(t, x, y, r2):
            j = J(t, x, y)
            k = _aff(Dt, t, x, y) * _horner(dH, t) - 2 * _aff(dD, t, x, y) * _horner(H, t)
            return 4 * _horner(H, t) * j * j - r2 * k * k
        R = eliminant(build, [_minpoly(cx), _minpoly(cy), _minpoly(r2)])
    else:
        R = eliminant(J, [_minpoly(cx), _minpoly(cy)])
    if R.is_zero():
        return []
    a, b = (t_from, t_to) if t_from < t_to else (t_to, t_from)
    return roots_between(R, a, b)
