"""Figure 6's first step: a part A and its central symmetral B = (A - A)/2
have the same width function, hence the same zero-friction grasp function
(paper, section 3.1: "we first construct a symmetric ... part B, with the
same grasp function").  The width of A in direction n is h_A(n) + h_A(-n),
and h_B(n) = (h_A(n) + h_{-A}(n))/2 = (h_A(n) + h_A(-n))/2, so 2 h_B is that
width.

Construction (exact, no floats): B is a Minkowski sum, so its boundary at
jaw orientation theta is half the difference of A's upper contact at theta
and A's lower contact (the contact at theta + pi).  The contact events of
A's exact hull (:func:`~exactgrasp.mechanics.diameter.contact_events`: the
envelope of orientations overlaid with itself turned by pi, each interval
naming its upper and lower feature) therefore list B's features in order:

=====================  ===================================================
upper - lower          feature of B on the event
=====================  ===================================================
vertex p - vertex q    the vertex (p - q)/2
circle (C, r) - q      the arc about (C - q)/2 of radius r/2
p - circle (C', r')    the arc about (p - C')/2 of radius r'/2
circle - circle        the arc about (C - C')/2 of radius (r + r')/2
curve c(t) - q         the rational curve (c(t) - q)/2
p - curve c(t)         the rational curve (p - c(t))/2
=====================  ===================================================

Each item is written whole, not cut to its event: every point (a - a')/2
with a, a' in A lies in B, so the arc (a - q)/2 over A's whole arc, or the
curve over its whole parameter range, is in B, and B -- the convex hull of
what the file lists -- is exactly the hull of these items.  So end-points
are averages of A's end-points, never tangency points: an arc (C, r) facing
a vertex q gives the arc from (F - q)/2 to (T - q)/2 for A's end-points F,
T.  Two circles facing each other give the arc over the common part of
their normal ranges; its end-points lie at a normal where one of the two
arcs ends, ``(E - C')/2 + (r'/r)(E - C)/2`` (one square root, ``r'/r``,
rational when the squared radii are in a square ratio).

A rational curve facing a circle (an offset curve) or another rational
curve (the Minkowski sum of two curves, in general not rationally
parametrisable) is not a part of points, curves and arcs; such parts get a
one-line refusal -- unless A is centrally symmetric about a rational point c
(an ellipse centred anywhere, a stadium), which is checked exactly; then B
is A translated by -c.  A rational curve that is a circle arc is recognised
exactly and rewritten as circular arcs first.
"""
from __future__ import annotations

import json
from fractions import Fraction


from ..errors import UnsupportedError
from ..mechanics.diameter import contact_events
from ..numbers import Real, as_real, certified_sign
from ..algebra.poly import poly_from_fractions
from ..numbers.real import simplify_number as _simp
from ..parts.expr import format_polynomial
from ..parts.arcs import ArcGeom
from ..parts.circles import CircleArc
from ..parts.envelope import overlap as _overlap
from ..parts.hull import Hull, Vertex, convex_hull
from ..parts.loader import loads_part
from ..parts.model import PartSpec, RationalArc
from ..parts import branch

__all__ = ["symmetral", "symmetral_dict", "symmetry_centre", "is_centrally_symmetric"]

_HALF = Fraction(1, 2)


def symmetral(part, name=None) -> PartSpec:
    """B = (A - A)/2 as a part (a :class:`PartSpec` read back through the
    ordinary loader from :func:`symmetral_dict`).

    >>> from exactgrasp.parts.loader import part_from_dict
    >>> from exactgrasp.mechanics.grasp import grasp_function
    >>> A = part_from_dict({"name": "D", "points": [[1, 0], [-1, 0]], "arcs": [
    ...     {"center": [0, 0], "from": [1, 0], "to": [0, 1]},
    ...     {"center": [0, 0], "from": [0, 1], "to": [-1, 0]}]})
    >>> B = symmetral(A)      # the half disk -> a stadium of radius 1/2
    >>> sorted({a.r2 for a in B.arcs}), grasp_function(B) == grasp_function(A)
    ([Fraction(1, 4)], True)
    """
    d = symmetral_dict(part, name)
    return loads_part(json.dumps(d), source=f"<{d['name']}>")


def symmetral_dict(part, name=None) -> dict:
    """B = (A - A)/2 as a part-file object (exact strings) for a part A
    (PartSpec or Hull) made of vertices, circular arcs and rational curves.

    Raises
    ------
    UnsupportedError
        When B is not a part of points, rational curves and circular arcs
        (a curve facing a circle or another curve on a part that is not
        centrally symmetric about a rational point), or a curve faces an
        irrational vertex (its translate would have irrational
        coefficients); the message is one line and says which.
    """
    hull = part if isinstance(part, Hull) else convex_hull(part)
    spec = hull.spec if hull.spec is not None else part
    base = name or f"{getattr(spec, 'name', None) or hull.name}-symmetral"
    events = contact_events(hull)
    curved = [e for e in events if _kind(e.upper.feature) + _kind(e.lower.feature) in ("AA", "AC", "CA")]
    if curved:
        c = symmetry_centre(hull, events)
        if c is not None:
            return _translated(spec, c, base)
        # rational curves that are circle arcs become "arcs" items (the same
        # point sets), after which a circle facing a circle is an arc of B
        circ = _circles_as_arcs(spec) if isinstance(spec, PartSpec) else None
        if circ is None:
            raise UnsupportedError(_refusal(curved[0]))
        return symmetral_dict(circ, base)
    points, arcs, curves = [], [], []
    seen = set()

    def add(kind, item):
        key = json.dumps(item, sort_keys=True)
        if key not in seen:
            seen.add(key)
            (points if kind == "p" else arcs if kind == "a" else curves).append(item)
    for e in events:
        U, L = e.upper.feature, e.lower.feature
        k = _kind(U) + _kind(L)
        if k == "VV":
            add("p", _pt(_half_diff(U.point, L.point)))
        elif k == "CV":
            q = L.point
            add("a", {"center": _pt(_half_diff(U.center, q)), "from": _pt(_half_diff(U.frm, q)),
                      "to": _pt(_half_diff(U.to, q))})
        elif k == "VC":
            p = U.point
            add("a", {"center": _pt(_half_diff(p, L.center)), "from": _pt(_half_diff(p, L.frm)),
                      "to": _pt(_half_diff(p, L.to))})
        elif k == "CC":
            add("a", _circle_circle(U, L))
        elif k == "AV":
            add("c", _curve_item(U.arc, L.point, +1))
        elif k == "VA":
            add("c", _curve_item(L.arc, U.point, -1))
        else:  # pragma: no cover - classified above
            raise AssertionError(k)
    out = {"name": base}
    if points:
        out["points"] = points
    if curves:
        out["curves"] = curves
    if arcs:
        out["arcs"] = arcs
    return out


# ------------------------------------------------------------ pieces of B

def _kind(f) -> str:
    if isinstance(f, Vertex):
        return "V"
    if isinstance(f, CircleArc):
        return "C"
    return "A"


def _lin(a, b, s=1):
    """a + s b, exactly (rational when it is)."""
    if isinstance(a, (int, Fraction)) and isinstance(b, (int, Fraction)):
        return a + s * b
    return _simp(as_real(a) + as_real(b) * s)


def _half(v):
    return v * _HALF if isinstance(v, (int, Fraction)) else _simp(as_real(v) * Real(_HALF))


def _half_diff(p, q):
    """(p - q)/2, exactly."""
    return tuple(_half(_lin(a, b, -1)) for a, b in zip(p, q))


def _pt(p):
    return [str(_simp(c)) for c in p]


def _circle_circle(U: CircleArc, L: CircleArc) -> dict:
    """The arc of B where circle U (upper) faces circle L (lower): centre
    (C - C')/2, radius (r + r')/2, over the common part of U's normal range
    and L's turned by pi."""
    a0, a1 = U.theta_range()
    b0, b1 = L.theta_range()
    lo, hi = _overlap(a0, a1, b0.plus_pi(), b1.plus_pi())
    if lo is None:  # pragma: no cover - the event lies in both ranges
        raise AssertionError("facing circles with disjoint normal ranges")
    C, D = U.center, L.center

    def ratio(num, den):
        s = certified_sign(lambda a, b: a - b, num, den)
        if s == 0:
            return 1
        return _simp(Real.sqrt(as_real(num) / as_real(den)))

    def point_at(theta):
        # theta is an end of U's range (U's own end-point E there) or of L's
        # range turned by pi (L's end-point E' there, with normal -n)
        for o, E in ((a0, U.to), (a1, U.frm)):
            if theta is o or theta == o:
                k = ratio(L.r2, U.r2)
                # (E - C')/2 + (r'/r)(E - C)/2
                return tuple(_simp((as_real(e) - as_real(d)) * Real(_HALF) + as_real(k) * (as_real(e) - as_real(c))
                                   * Real(_HALF)) for e, c, d in zip(E, C, D))
        for o, E in ((b0, L.to), (b1, L.frm)):
            if theta == o.plus_pi():
                k = ratio(U.r2, L.r2)
                # (C - E')/2 - (r/r')(E' - C')/2
                return tuple(_simp((as_real(c) - as_real(e)) * Real(_HALF) - as_real(k) * (as_real(e) - as_real(d))
                                   * Real(_HALF)) for e, c, d in zip(E, C, D))
        raise AssertionError("overlap end is no arc end")  # pragma: no cover
    # theta increasing runs clockwise on the part: 'from' is at hi, 'to' at lo
    return {"center": _pt(_half_diff(C, D)), "from": _pt(point_at(hi)), "to": _pt(point_at(lo))}


def _rational(v):
    if isinstance(v, (int, Fraction)):
        return Fraction(v)
    if isinstance(v, Real) and v.is_rational():
        return v.to_fraction()
    return None


def _curve_item(arc: RationalArc, q, sign) -> dict:
    """The whole rational curve sign (c(t) - q)/2 as a "curves" item --
    sign +1: the curve above a lower vertex q, -1: a vertex q above the
    curve, (q - c(t))/2; 2: the curve translated by -q."""
    qx, qy = _rational(q[0]), _rational(q[1])
    if qx is None or qy is None:
        raise UnsupportedError(f"the symmetral needs rational vertices where a vertex faces a rational curve; "
                               f"the vertex ({q[0]}, {q[1]}) is irrational")
    X, Y, W = (list(map(int, c)) for c in (arc.X, arc.Y, arc.W))
    n = max(len(X), len(Y), len(W))
    X, Y, W = (c + [0] * (n - len(c)) for c in (X, Y, W))
    xs = [sign * (x - qx * w) * _HALF for x, w in zip(X, W)]
    ys = [sign * (y - qy * w) * _HALF for y, w in zip(Y, W)]
    den = format_polynomial(W)
    return {"x": f"({format_polynomial(xs)})/({den})", "y": f"({format_polynomial(ys)})/({den})",
            "t": [str(arc.t0), str(arc.t1)]}


def _refusal(e) -> str:
    U, L = e.upper.feature, e.lower.feature
    what = {"AA": "a rational curve faces another rational curve",
            "AC": "a rational curve faces a circular arc", "CA": "a circular arc faces a rational curve"}
    why = {"AA": "their Minkowski sum is in general not rationally parametrisable",
           "AC": "their Minkowski sum is an offset curve", "CA": "their Minkowski sum is an offset curve"}
    k = _kind(U) + _kind(L)
    return (f"the symmetral (A - A)/2 is not a part of points, rational curves and circular arcs: at theta = "
            f"{e.start.degrees():.4f} deg {what[k]} across the part and {why[k]} (supported: polygons, "
            f"edges and circular arcs, curves facing vertices, and parts centrally symmetric about a rational "
            f"point)")


# ------------------------------------------------------------ circles written as curves

def _circle_of(arc: RationalArc):
    """(centre, r2) when the rational curve lies on a circle (rational centre
    and squared radius: a circle through three rational points has them),
    else None.  Exact: solve X^2 + Y^2 = 2a XW + 2b YW - k W^2 for (a, b, k)
    by Gaussian elimination over Q on the coefficients and check the identity;
    then r2 = a^2 + b^2 - k."""
    X, Y, W = (poly_from_fractions(list(c)) for c in (arc.X, arc.Y, arc.W))
    lhs = X * X + Y * Y
    cols = [X * W * 2, Y * W * 2, -(W * W)]
    n = max(f.degree() for f in [lhs] + cols) + 1
    rows = [[Fraction(int(f.coeffs()[i])) if i <= f.degree() else Fraction(0) for f in cols]
            + [Fraction(int(lhs.coeffs()[i])) if i <= lhs.degree() else Fraction(0)] for i in range(n)]
    sol = _solve3(rows)
    if sol is None:
        return None
    a, b, k = sol
    if not all(r[0] * a + r[1] * b + r[2] * k == r[3] for r in rows):
        return None
    r2 = a * a + b * b - k
    if r2 <= 0:
        return None
    return (_simp(a), _simp(b)), _simp(r2)


def _solve3(rows):
    """The unique solution of the 3-unknown linear system (augmented rows),
    or None when it has none or is not unique."""
    m = [list(r) for r in rows]
    piv = []
    r = 0
    for c in range(3):
        p = next((i for i in range(r, len(m)) if m[i][c] != 0), None)
        if p is None:
            return None
        m[r], m[p] = m[p], m[r]
        for i in range(len(m)):
            if i != r and m[i][c] != 0:
                f = m[i][c] / m[r][c]
                m[i] = [x - f * y for x, y in zip(m[i], m[r])]
        piv.append(r)
        r += 1
    if any(row[3] != 0 for row in m[3:]):
        return None
    return tuple(m[i][3] / m[i][i] for i in range(3))


def _circles_as_arcs(spec: PartSpec):
    """The spec with every rational curve that is a circle arc rewritten as
    "arcs" items over its convex pieces (each turns by at most 90 degrees,
    counter-clockwise from its first point to its last), or None when no
    curve is a circle arc."""
    from ..parts.arcs import convex_pieces
    from ..parts.circles import make_circle_arc
    curves, arcs, points, changed = [], list(spec.arcs), list(spec.points), False
    for arc in spec.curves:
        circ = _circle_of(arc)
        if circ is None:
            curves.append(arc)
            continue
        pieces, extra = convex_pieces(arc)
        if any(_rational(g.ta) is None or _rational(g.tb) is None for g in pieces):
            curves.append(arc)  # pragma: no cover - a circle has no inflection
            continue
        changed = True
        points += [tuple(p) for p in extra]
        for g in pieces:
            p0, p1 = g.point(g.ta), g.point(g.tb)
            frm, to = (p0, p1) if g.sigma > 0 else (p1, p0)
            arcs.append(make_circle_arc(circ[0], tuple(map(_simp, frm)), tuple(map(_simp, to))))
    if not changed:
        return None
    return PartSpec(spec.name, points=tuple(points), curves=tuple(curves), arcs=tuple(arcs), source=spec.source)


# ------------------------------------------------------------ central symmetry

def symmetry_centre(hull: Hull, events=None):
    """The rational point c about which the hull is centrally symmetric
    (A = 2c - A), or None (not symmetric, or only about an irrational point).

    Exact: the candidate comes from one event (the midpoint of two facing
    vertices or circle centres, or of two facing curve points at the
    event's start orientation); then every contact event must pair a feature
    with its reflection through c -- vertex with vertex (p + q = 2c), circle
    with circle (centres summing to 2c, equal radii), curve piece with curve
    piece (the support of the upper piece equals that of the lower piece
    reflected through c identically on the event: the contact polynomial of
    the pair vanishes on the branch, :func:`branch.sign_runs` gives sign 0).
    """
    events = contact_events(hull) if events is None else events
    c = None
    for e in events:
        c = _candidate(e)
        if c is not None:
            break
    if c is None:
        return None
    for e in events:
        if not _reflects(e, c):
            return None
    return c


def is_centrally_symmetric(part, about=(0, 0)) -> bool:
    """Is the part (PartSpec or Hull) centrally symmetric about ``about``?"""
    hull = part if isinstance(part, Hull) else convex_hull(part)
    c = tuple(Fraction(v) for v in about)
    return all(_reflects(e, c) for e in contact_events(hull))


def _candidate(e):
    U, L = e.upper.feature, e.lower.feature
    k = _kind(U) + _kind(L)
    if k == "VV":
        p, q = U.point, L.point
    elif k == "CC":
        p, q = U.center, L.center
    elif k == "AA":
        p = e.upper.feature.point(_param(e.upper, e.start))
        q = e.lower.feature.point(_param(e.lower, e.start.plus_pi()))
    else:
        return None
    m = [_rational(_lin(a, b)) for a, b in zip(p, q)]
    if m[0] is None or m[1] is None:
        return None
    return (m[0] * _HALF, m[1] * _HALF)


def _param(piece, theta):
    lo, hi = (piece.t_start, piece.t_end) if piece.t_start < piece.t_end else (piece.t_end, piece.t_start)
    if theta is piece.start or theta == piece.start:
        return piece.t_start
    return piece.feature.param_at(theta, lo, hi)


def _eq(a, b) -> bool:
    if isinstance(a, (int, Fraction)) and isinstance(b, (int, Fraction)):
        return a == b
    return certified_sign(lambda x, y: x - y, a, b) == 0


def _reflects(e, c) -> bool:
    U, L = e.upper.feature, e.lower.feature
    k = _kind(U) + _kind(L)
    two = (2 * c[0], 2 * c[1])
    if k == "VV":
        return all(_eq(_lin(a, b), t) for a, b, t in zip(U.point, L.point, two))
    if k == "CC":
        return (all(_eq(_lin(a, b), t) for a, b, t in zip(U.center, L.center, two))
                and _eq(U.r2, L.r2))
    if k == "AA":
        return _curves_reflect(e, c)
    return False


def _reflected_geom(g: ArcGeom, c) -> ArcGeom:
    """The convex piece g reflected through the rational point c: the curve
    2c - g(t) (same parameter range, same sense of turning)."""
    cx, cy = Fraction(c[0]), Fraction(c[1])
    from math import lcm
    D = lcm(cx.denominator, cy.denominator)
    ax, ay = int(2 * cx * D), int(2 * cy * D)
    X, Y, W = (list(map(int, v)) for v in (g.arc.X, g.arc.Y, g.arc.W))
    n = max(len(X), len(Y), len(W))
    X, Y, W = (v + [0] * (n - len(v)) for v in (X, Y, W))
    arc = RationalArc(tuple(ax * w - D * x for x, w in zip(X, W)), tuple(ay * w - D * y for y, w in zip(Y, W)),
                      tuple(D * w for w in W), g.arc.t0, g.arc.t1)
    return ArcGeom(arc, g.ta, g.tb, g.sigma)


def _curves_reflect(e, c) -> bool:
    up, lo = e.upper, e.lower
    A = up.feature
    t_from = _param(up, e.start)
    t_to = up.t_end if (e.end is up.end or e.end == up.end) else A.param_at(e.end, *sorted((up.t_start, up.t_end)))
    partner = branch.ArcPartner(_reflected_geom(lo.feature, c), lo.t_start, lo.t_end, same_direction=True,
                                kind="support")
    try:
        runs = branch.sign_runs(A, t_from, t_to, e.start, e.end, partner)
    except AssertionError:
        return False  # no paired parameter: the reflected piece does not face it
    return all(s == 0 for _, _, s in runs)


def _translated(spec: PartSpec, c, name) -> dict:
    """The part-file object of spec translated by -c (c rational)."""
    cx, cy = c

    def mv(p):
        return [str(_simp(_lin(p[0], cx, -1))), str(_simp(_lin(p[1], cy, -1)))]
    out = {"name": name}
    if spec.points:
        out["points"] = [mv(p) for p in spec.points]
    if spec.curves:
        out["curves"] = [_curve_item(a, (cx, cy), 2) for a in spec.curves]
    if spec.arcs:
        out["arcs"] = [{"center": mv(a.center), "from": mv(a.frm), "to": mv(a.to)} for a in spec.arcs]
    return out
