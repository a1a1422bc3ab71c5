"""Friction on contact events with a circular arc (paper section 2, eqs. (3)-(6);
the generalized-polygonal parts of section 3.1).

On an event whose upper feature is a circle arc of centre ``c`` and radius
``r`` (or a vertex ``c``, radius 0) and whose lower feature is a circle arc of
centre ``c'`` and radius ``r'`` (or a vertex), the contacts at the jaw
orientation theta are ``p = c + r n`` and ``q = c' - r' n`` with the upper
jaw's outward unit normal ``n = (sin theta, cos theta)``
(docs/conventions.md).  With ``w = c - c'`` and ``R = r + r' > 0``

    p - q = w + R n,     D = cross(p - q, n) = cross(w, n),     d = w.n + R:

the radii drop out of the slope ``D = d'`` and only shift the diameter.  For
mu = a / b the boundaries of F on the event (systems (5) and (6)) are the
zeros of

    b D - a d = gm.n - a R,     b D + a d = a R - gp.n,

with ``gm = (-b wy - a wx, b wx - a wy)`` and ``gp = (b wy - a wx,
-b wx - a wy)`` (``w`` turned by pi/2 -+ alpha and scaled by
``sqrt(a^2 + b^2)``).  So each boundary system is ``rho = g.n`` with
``rho = a R > 0``: in the direction-vector parametrisation a quadratic, whose
roots are the directions ``n ~ g + s k J g``, ``s = +-1``, ``J (x, y) =
(-y, x)``, ``k = sqrt(|g|^2 / rho^2 - 1)`` (``n.g / |n| = |g|^2 / (|g|
sqrt(1 + k^2)) = rho``): one square root per system, built only when
``|g| > rho``, with coordinates in the field of the input and ``k``; a
double root (``|g| = rho``) is a touching zero and stays a boundary (F is
open).  The signs between the roots come from the certified filter on the
input data (``sign(rho sqrt(N) - g.(y, x))`` for a direction ``(x, y)`` of
squared length ``N``, squared with sign conditions, never a float
decision).  Unlike a vertex pair, the boundary is not ``star +- alpha``: it
is ``star +- alpha +- asin(sin(alpha) R / |w|)``, which the quadratic gives
directly as a direction vector.

Slope ratios and the supremum of ``|D| / d`` (Theorem 3, ``mu_disk``): on
such an event ``(D / d)' = (R d - d^2 - D^2) / d^2 = -(|w|^2 + R w.n) / d^2``,
so ``D / d`` is extreme exactly where ``w.n = -|w|^2 / R`` (possible only
when ``|w| < R``), with ``|D| / d = |w| / sqrt(R^2 - |w|^2)`` there; the
supremum over the event's window is the larger of that value (when one of
the two critical directions lies in the window, decided exactly) and the
values at the window's ends.

Exact values are built only where they are output: the bounds choose their
extremes with arb balls (:func:`slope_ratio_ball`), and a ratio at a tangent
breakpoint of the hull is built from the generators of that tangent
direction (the radii and one square root, recorded by
:mod:`exactgrasp.parts.circles`) rather than from its two algebraic
coordinates.

Where a circle arc faces a rational "curves" arc in one event, ``b D -+ a
d`` carries the radius next to a rational function of the curve's
parameter: those events are solved in the curve's parameter by
:mod:`exactgrasp.mechanics.curve_friction` (the callers dispatch there
first); the functions here take circle-circle and circle-vertex events.

The stadium (semicircles of radius 1 about (+-1, 0)): on the semicircle pair
|D| / d = tan(|theta - 90 deg| / 2), so F = (90 - 2 atan mu, 90 + 2 atan mu)
and its half turn; at mu = 1/4 the ends have tan = 8/15:

>>> from exactgrasp.parts.loader import part_from_dict
>>> from exactgrasp.parts.hull import convex_hull
>>> from exactgrasp.mechanics import frictional_orientations
>>> def quarters(c, ends):  # consecutive quarter arcs about c
...     return [{"center": c, "from": p, "to": q} for p, q in zip(ends, ends[1:])]
>>> arcs = quarters([1, 0], [[1, -1], [2, 0], [1, 1]]) + quarters([-1, 0], [[-1, 1], [-2, 0], [-1, -1]])
>>> F = frictional_orientations(convex_hull(part_from_dict({"arcs": arcs})), "1/4")
>>> [(str(a), str(b)) for a, b in F][0]
('atan2(15, 8)', 'atan2(15, -8)')

References
----------
Rao & Goldberg (1994), section 2, equations (3)-(6), Lemmas 1 and 2;
section 3.1 (generalized-polygonal parts); section 3.3 (Theorem 3).
"""
from __future__ import annotations

from fractions import Fraction

from ..numbers import Orientation, Real, as_real, certified_sign
from ..numbers.real import simplify_number as _simplify, minimal_polynomial_coefficients, root_of
from ..algebra.norms import eliminant
from ..numbers.orientation import ccw_between
from ..parts.circles import CircleArc, orientation_between, support_sign, tangent_normal

__all__ = ["is_circle_event", "CircleEventData", "circle_data", "frictional_arcs", "strictly_frictional",
           "slope_ratio", "critical_ratios", "contact_points"]


def is_circle_event(e) -> bool:
    """Does the contact event have a circular-arc feature on either jaw?"""
    return e.upper.feature.__class__ is CircleArc or e.lower.feature.__class__ is CircleArc


def _sub(a, b):
    if isinstance(a, (int, Fraction)) and isinstance(b, (int, Fraction)):
        return _simplify(Fraction(a) - b)
    return _simplify(as_real(a) - as_real(b))


class CircleEventData:
    """``w = c - c'`` and ``R = r + r'`` of a circle event (module docstring):
    ``R2 = R**2`` exact, ``R`` built on first use."""

    __slots__ = ("w", "R2", "W2", "_R", "_radii")

    def __init__(self, w, R2, radii):
        self.w = w
        self.R2 = R2
        self.W2 = _simplify(w[0] * w[0] + w[1] * w[1])
        self._radii = radii
        self._R = None

    @property
    def R(self):
        if self._R is None:
            r = [f.radius for f in self._radii]
            self._R = _simplify(r[0] if len(r) == 1 else r[0] + r[1])
        return self._R


_DATA = {}

def _refuse_mixed(e):
    """Events with a rational curve belong to :mod:`.curve_friction` (a
    programming error here, not a user error)."""
    if e.upper.is_arc or e.lower.is_arc:
        raise TypeError("circle_friction takes circle-circle and circle-vertex events; a circle facing a "
                        "rational curve is solved by mechanics.curve_friction")


def circle_data(e) -> CircleEventData:
    """The event's ``w`` and ``R`` (cached per event object)."""
    hit = _DATA.get(id(e))
    if hit is not None and hit[0] is e:
        return hit[1]
    _refuse_mixed(e)
    u, l = e.upper.feature, e.lower.feature
    cu = u.center if u.__class__ is CircleArc else u.point
    cl = l.center if l.__class__ is CircleArc else l.point
    w = (_sub(cu[0], cl[0]), _sub(cu[1], cl[1]))
    circles = [f for f in (u, l) if f.__class__ is CircleArc]
    if len(circles) == 1:
        R2 = circles[0].r2
    else:
        r2u, r2l = circles[0].r2, circles[1].r2
        if certified_sign(lambda a, b: a - b, r2u, r2l) == 0:
            R2 = _simplify(4 * as_real(r2u))
        else:
            # (r + r')^2 = r^2 + r'^2 + 2 sqrt(r^2 r'^2): one square root
            R2 = _simplify(as_real(r2u) + as_real(r2l) + 2 * Real.sqrt(as_real(r2u) * as_real(r2l)))
    data = CircleEventData(w, R2, circles)
    if len(_DATA) > 50000:
        _DATA.clear()
    _DATA[id(e)] = (e, data)
    return data


def _forms(data: CircleEventData, mu: Fraction):
    """(rho**2, gm, gp) for mu = a / b (module docstring)."""
    a, b = mu.numerator, mu.denominator
    wx, wy = data.w
    gm = (_simplify(-b * wy - a * wx), _simplify(b * wx - a * wy))
    gp = (_simplify(b * wy - a * wx), _simplify(-b * wx - a * wy))
    return _simplify(a * a * data.R2), gm, gp


def _sign_rho_minus_gn(rho2, g, theta: Orientation) -> int:
    """sign(rho - g.n(theta)) for rho > 0 with rho**2 = rho2, n the unit
    normal: certified signs on the input numbers, nothing built."""
    return support_sign(1, rho2, g, theta)


def _roots(rho2, g):
    """The orientations where g.n = rho (rho > 0, rho**2 = rho2): 0, 1 or 2."""
    gx, gy = g
    G2 = _simplify(gx * gx + gy * gy)
    c = certified_sign(lambda a, b: a - b, G2, rho2)
    if c < 0:
        return []
    if c == 0:
        return [Orientation(gy, gx)]
    k2 = as_real(G2) / as_real(rho2) - 1
    k = _simplify(Real.sqrt(k2))
    out = []
    for s in (1, -1):
        nx, ny = _simplify(gx - s * k * gy), _simplify(gy + s * k * gx)
        out.append(Orientation(ny, nx))
    return out


def _runs(rho2, g, lo: Orientation, hi: Orientation):
    """Sign runs ``(s, e, sign(rho - g.n))`` on the ccw arc [lo, hi) (shorter
    than pi), with a cut at every root (touching roots included)."""
    if g[0] == 0 and g[1] == 0:
        return [(lo, hi, 1)]
    cuts = [t for t in _roots(rho2, g) if ccw_between(lo, t, hi) and not t == lo]
    if len(cuts) == 2 and not ccw_between(lo, cuts[0], cuts[1]):
        cuts.reverse()
    pts = [lo] + cuts + [hi]
    out = []
    for s, e in zip(pts, pts[1:]):
        if s == e:
            continue
        out.append((s, e, _sign_rho_minus_gn(rho2, g, orientation_between(s, e))))
    return out


def frictional_arcs(e, mu: Fraction, counts=None):
    """(minus, plus): the runs of ``b D - a d < 0`` and of ``b D + a d > 0`` on
    the event [e.start, e.end), as open arcs (a, b), each in ccw order."""
    data = circle_data(e)
    rho2, gm, gp = _forms(data, mu)
    rm = _runs(rho2, gm, e.start, e.end)
    rp = _runs(rho2, gp, e.start, e.end)
    if counts is not None:
        counts.append((e.kind, 2, len(rm) - 1, len(rp) - 1))
    # sign(b D - a d) = -sign(rho - gm.n);  sign(b D + a d) = sign(rho - gp.n)
    return [(s, t) for s, t, sg in rm if sg > 0], [(s, t) for s, t, sg in rp if sg > 0]


def strictly_frictional(e, theta: Orientation, mu: Fraction) -> bool:
    """|D| < mu d at theta on the event's configuration (exact)."""
    rho2, gm, gp = _forms(circle_data(e), mu)
    return _sign_rho_minus_gn(rho2, gm, theta) > 0 and _sign_rho_minus_gn(rho2, gp, theta) > 0


def slope_ratio(e, theta: Orientation):
    """|D| / d of the event's configuration at theta, exactly: ``|cross(w, u)|
    / (w.(y, x) + R |u|)`` for the direction ``u = (x, y)`` of theta."""
    data = circle_data(e)
    wx, wy = data.w
    x, y = theta.x, theta.y
    sD = certified_sign(lambda wx, wy, x, y: wx * x - wy * y, wx, wy, x, y)
    if sD == 0:
        return 0
    info = tangent_normal(theta) if not theta.is_rational() else None
    if info is not None:
        return _tangent_slope_ratio(data, info[0], info[1], sD)
    if not theta.is_rational():
        sx = certified_sign(lambda v: v, x)
        if sx != 0:
            return _slope_ratio_by_slope(e, data, theta, sx, sD)
    N = _simplify(as_real(x * x + y * y)) if not (isinstance(x, int) and isinstance(y, int)) else x * x + y * y
    sqN = _simplify(Real.sqrt(N))
    R = data.R
    num = lambda wx, wy, x, y, R, s: sD * (wx * x - wy * y)  # noqa: E731
    den = lambda wx, wy, x, y, R, s: wx * y + wy * x + R * s  # noqa: E731
    v = Real.from_expression(num, (wx, wy, x, y, R, sqN), den=den)
    return _simplify(v)


def _slope_ratio_by_slope(e, data, theta, sx, sD):
    """slope_ratio at an algebraic orientation, in one elimination over its
    slope ``s = y / x`` (one algebraic number instead of the two coordinates
    and the length ``sqrt(x^2 + y^2)``): with ``u = x (1, s)``, ``|D| / d =
    z`` is a root of ``(sD sx (wx - wy s) - z sx (wx s + wy))^2 - z^2 R^2 (1
    + s^2)``, picked by balls."""
    s = _simplify(as_real(theta.y) / as_real(theta.x))
    wx, wy = data.w

    def build(z, s, wx, wy, R2):
        u = sD * sx * (wx - wy * s) - z * sx * (wx * s + wy)
        return u * u - z * z * R2 * (1 + s * s)
    R = eliminant(build, [minimal_polynomial_coefficients(v) for v in (s, wx, wy, data.R2)])

    def ball(prec):
        return slope_ratio_ball(e, theta, prec)
    return _simplify(root_of(R, ball))


def _tangent_slope_ratio(data, t, flip, sD):
    """slope_ratio at a tangent orientation of the hull (parts/circles.py
    records how it was built): ``|cross(w_e, m)| / (w_e.m + R |m|)`` with
    the direction vector ``m = flip (rho w + s sq J w)``, ``|m| = |w|^2``
    (or ``m = flip sr w``, ``|m| = sr rho``), in one elimination over the
    radii, the one square root ``sq`` and the centres: far smaller than
    eliminating the orientation's two coordinates."""
    arcs = []
    for _, a in t.terms:
        if not any(a is b for b in arcs):
            arcs.append(a)
    for f in data._radii:
        if not any(f is b for b in arcs):
            arcs.append(f)
    radii = [a.radius for a in arcs]
    k = len(radii)
    rho_idx = [(c, next(i for i, a in enumerate(arcs) if a is b)) for c, b in t.terms]
    R_idx = [next(i for i, a in enumerate(arcs) if a is f) for f in data._radii]
    args = radii + [t.sq, t.w[0], t.w[1], data.w[0], data.w[1]]

    def parts(v):
        r, sq, hx, hy, ex, ey = v[:k], v[k], v[k + 1], v[k + 2], v[k + 3], v[k + 4]
        rho = sum(c * r[i] for c, i in rho_idx)
        if t.sgn == 0:
            mx, my, norm = t.sr * hx, t.sr * hy, t.sr * rho
        else:
            mx, my, norm = rho * hx - t.sgn * sq * hy, rho * hy + t.sgn * sq * hx, hx * hx + hy * hy
        R = sum(r[i] for i in R_idx)
        # m is the unit normal times |m|: D |m| = cross(w_e, m), d |m| = w_e.m + R |m|
        return flip * (ex * my - ey * mx), flip * (ex * mx + ey * my) + R * norm
    v = Real.from_expression(lambda *v: sD * parts(v)[0], args, den=lambda *v: parts(v)[1])
    return _simplify(v)


def critical_ratios(e):
    """The values ``|w| / sqrt(R^2 - |w|^2)`` of ``|D| / d`` at the critical
    directions ``w.n = -|w|^2 / R`` that lie inside the event's window
    [e.start, e.end) (a list of 0 or 1 value; module docstring)."""
    data = circle_data(e)
    W2, R2 = data.W2, data.R2
    if W2 == 0 or certified_sign(lambda a, b: a - b, W2, R2) >= 0:
        return []
    # critical: rho' = (-w).n with rho' = |w|^2 / R > 0, rho'^2 = |w|^4 / R^2
    rho2 = _simplify(as_real(W2) * as_real(W2) / as_real(R2))
    g = (_simplify(-data.w[0]), _simplify(-data.w[1]))
    for t in _roots(rho2, g):
        if ccw_between(e.start, t, e.end):
            return [_simplify(Real.sqrt(as_real(W2) / (as_real(R2) - as_real(W2))))]
    return []


def contact_points(e, theta: Orientation):
    """The exact upper and lower contact points at theta (``c + r n``,
    ``c' - r' n``; one square root for the unit normal)."""
    _refuse_mixed(e)
    x, y = theta.x, theta.y
    inv = Real.sqrt(as_real(x * x + y * y)).inverse()
    nx, ny = as_real(y) * inv, as_real(x) * inv

    def pt(f, sgn):
        if f.__class__ is not CircleArc:
            return f.point
        r = f.radius
        return (_simplify(f.center[0] + sgn * r * nx), _simplify(f.center[1] + sgn * r * ny))
    return pt(e.upper.feature, 1), pt(e.lower.feature, -1)


def slope_ratio_ball(e, theta: Orientation, prec: int):
    """An arb enclosure of :func:`slope_ratio` (a certified filter: the exact
    value is built only for the candidates the balls cannot exclude)."""
    from ..numbers import to_ball
    data = circle_data(e)
    wx, wy = (to_ball(v, prec) for v in data.w)
    x, y = to_ball(theta.x, prec), to_ball(theta.y, prec)
    R = sum((to_ball(f.r2, prec).sqrt() for f in data._radii), to_ball(0, prec))
    return abs(wx * x - wy * y) / (wx * y + wy * x + R * (x * x + y * y).sqrt())
