"""Exact convex hull as a support envelope (floor 3).

The hull of points and convex arc pieces is represented by its *support
envelope*: the circle of orientations theta cut into pieces, each naming the
feature (a vertex or a convex arc piece) that touches the upper jaw at that
orientation (docs/conventions.md frame; paper section 1.1: only the convex hull
matters).  Between consecutive pieces the hull boundary has a segment when the
two support points differ (a bitangent, or a tangent from a point to an arc);
its end-points on arcs are real algebraic (tangency parameters).

Points use Andrew's monotone chain with exact orientation predicates.  Arcs
are inserted one by one: on the part of the circle where an arc's orientation
range overlaps a piece, the sign of (support of the arc - support of the
piece) is found from the roots of one polynomial (point vs arc: tangent lines
from the point) or of one resultant (arc vs arc: common tangents), sampled at
rational parameters in between.  Points may have real algebraic
coordinates (a cusp at an irrational parameter, or an input point such as
``sqrt(2)``): the point-vs-arc polynomial then has algebraic coefficients,
and its candidate roots come from its norm (:class:`branch.PointContact`).
Arc pieces may end at algebraic parameters (inflections, cusps).

Circular arcs (parts/circles.py) are inserted before the rational pieces, so
a circle is only ever compared with vertices and circles (tangent
directions, one square root), and a rational piece with a circle through
:class:`branch.CircleContact` (the common tangents of curve and circle: one
polynomial, or its norm when the centre or radius is irrational).  The
envelope is the pointwise maximum of the support functions, so the order of
insertion does not change it.
"""
from __future__ import annotations

from fractions import Fraction
from math import gcd

from ..errors import DegeneratePartError
from ..numbers import Orientation, Real, certified_sign, rational_between
from ..numbers.real import simplify_number as _simplify
from ..numbers.real import as_real
from .arcs import ArcGeom, convex_pieces
from .model import PartSpec
from . import branch
from .envelope import SupportPiece, splice_run, tsort as _tsort
from .envelope import locate as _locate, overlap as _overlap, restrict as _restrict, rotate_to_zero as _rotate_to_zero

__all__ = ["Vertex", "SupportPiece", "Hull", "convex_hull", "point_hull"]


class Vertex:
    """A hull vertex: an exact point.

    Rational points also carry homogeneous integer coordinates ``h = (X, Y,
    Z)``, ``Z > 0``, point = (X/Z, Y/Z): every predicate on them is a sign of
    an integer polynomial, with no Fraction arithmetic on the hot path.
    """

    __slots__ = ("_x", "_y", "h")

    def __init__(self, x, y, h=None):
        self._x, self._y, self.h = x, y, h

    @classmethod
    def from_h(cls, h):
        return cls(None, None, h)

    @property
    def x(self):
        if self._x is None:
            X, Y, Z = self.h
            self._x = _simplify(Fraction(X, Z))
        return self._x

    @property
    def y(self):
        if self._y is None:
            X, Y, Z = self.h
            self._y = _simplify(Fraction(Y, Z))
        return self._y

    @property
    def point(self):
        return (self.x, self.y)

    def __eq__(self, other):
        if not isinstance(other, Vertex):
            return NotImplemented
        if self.h is not None and other.h is not None:
            return self.h == other.h  # canonical (reduced) homogeneous triples
        return self.point == other.point

    def __hash__(self):
        return hash(self.point)

    def __repr__(self):
        return f"Vertex({self.x}, {self.y})"


class Hull:
    """The convex hull of a part as a cyclic support envelope.

    ``pieces`` are in increasing theta, contiguous, covering S^1 once.
    """

    def __init__(self, pieces, name="part", spec=None, is_polygon=None):
        self.pieces = tuple(pieces)
        self.name = name
        self.spec = spec
        self.is_polygon = all(not p.is_arc for p in self.pieces) if is_polygon is None else is_polygon

    def vertices(self):
        """Hull vertices in counter-clockwise order (pieces run clockwise)."""
        return [p.feature.point for p in reversed(self.pieces)
                if not p.is_arc and not getattr(p.feature, "is_circle", False)]

    def arcs(self):
        return [p for p in self.pieces if p.is_arc]

    def has_circles(self) -> bool:
        """Does the hull have circular-arc pieces (the "arcs" part-file form)?"""
        return any(getattr(p.feature, "is_circle", False) for p in self.pieces)

    def boundary(self):
        """Counter-clockwise boundary items: ('vertex', p) and
        ('arc', ArcGeom, t_from, t_to) (t_from -> t_to runs counter-clockwise)."""
        out = []
        for p in reversed(self.pieces):
            if p.is_arc:
                out.append(("arc", p.feature, p.t_end, p.t_start))
            elif getattr(p.feature, "is_circle", False):
                out.append(("circle", p.feature, p.start, p.end))
            else:
                out.append(("vertex", p.feature.point))
        return out

    def __repr__(self):
        kinds = "".join("A" if p.is_arc else ("C" if getattr(p.feature, "is_circle", False) else "v")
                        for p in self.pieces)
        return f"Hull({self.name!r}, {len(self.pieces)} pieces: {kinds})"


# ----------------------------------------------------------------- points

def _cross3(o, a, b):
    return certified_sign(lambda ox, oy, ax, ay, bx, by: (ax - ox) * (by - oy) - (ay - oy) * (bx - ox),
                          o[0], o[1], a[0], a[1], b[0], b[1])


def _cross3_int(o, a, b):
    v = (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    return (v > 0) - (v < 0)


def _monotone_chain(pts, cross):
    """Andrew's monotone chain on lexicographically sorted points with the
    exact orientation predicate ``cross``: the strict hull, counter-clockwise.
    Raises DegeneratePartError when the points span no area."""
    if len(pts) < 3:
        raise DegeneratePartError("the part needs at least three non-collinear points")
    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    hull = lower[:-1] + upper[:-1]
    if len(hull) < 3:
        raise DegeneratePartError("the part has zero area (all points are collinear)")
    return hull


def point_hull(points):
    """Strict convex hull (no collinear points) of exact points,
    counter-clockwise.  Raises DegeneratePartError when the points span no
    area."""
    pts = sorted(set(points))
    cross = _cross3_int if all(type(c) is int for p in pts for c in p) else _cross3
    return _monotone_chain(pts, cross)


def _sort_h(hpts):
    """Exact lexicographic sort of homogeneous points by (x, y): sort by
    floats, then certify each adjacent pair exactly (a certified filter); fall
    back to an exact sort when a pair is out of order or a coordinate does
    not fit a float."""
    try:
        keyed = sorted(hpts, key=lambda h: (h[0] / h[2], h[1] / h[2]))
    except OverflowError:
        keyed = None
    if keyed:
        X1, Y1, Z1 = keyed[0]
        for X2, Y2, Z2 in keyed:
            cx = X1 * Z2 - X2 * Z1
            if cx > 0 or (cx == 0 and Y1 * Z2 - Y2 * Z1 > 0):
                break
            X1, Y1, Z1 = X2, Y2, Z2
        else:
            return keyed
    return sorted(hpts, key=lambda h: (Fraction(h[0], h[2]), Fraction(h[1], h[2])))


def _homogeneous_set(points):
    """The distinct rational points as reduced integer triples (X, Y, Z),
    Z > 0, or None when a coordinate is not rational.  For reduced fractions
    x = a/b, y = c/d the triple (a (d/g), c (b/g), b d/g), g = gcd(b, d), is
    already reduced: a prime dividing Z misses one of X, Y."""
    hs = set()
    add = hs.add
    for p in points:
        x, y = p
        tx, ty = type(x), type(y)
        if tx is int and ty is int:
            add((x, y, 1))
            continue
        if tx is not Fraction:
            x = _rational_or_none(x)
            if x is None:
                return None
        if ty is not Fraction:
            y = _rational_or_none(y)
            if y is None:
                return None
        a, b = x.numerator, x.denominator
        c, d = y.numerator, y.denominator
        if b == d:
            add((a, c, b))
        else:
            g = gcd(b, d)
            if g == 1:
                add((a * d, c * b, b * d))
            else:
                add((a * (d // g), c * (b // g), b // g * d))
    return hs


def _rational_or_none(c):
    if type(c) is int:
        return Fraction(c)
    if isinstance(c, Fraction):
        return c
    if isinstance(c, Real) and c.is_rational():
        return c.to_fraction()
    if isinstance(c, int):  # bool and other int subclasses
        return Fraction(int(c))
    return None


def _homogeneous_chain(pts):
    """Andrew's monotone chain on sorted homogeneous points (all Z > 0): the
    strict hull, counter-clockwise.

    Each orientation test is the sign of the integer determinant
    ``|X Y Z|`` of three points, decided first by a certified float filter:
    with coordinates rounded to floats (|error| <= u M, u = 2^-53, M the
    largest coordinate) the float cross product is within 48 u M^2 < 1e-14
    M^2 of the exact one, so a float value beyond that bound has the exact
    sign; within it the determinant decides.  The filter is used only when
    1e-100 <= M <= 1e100 (no overflow; underflow errors negligible)."""
    n = len(pts)
    if n < 3:
        raise DegeneratePartError("the part needs at least three non-collinear points")
    try:
        fx = [X / Z for X, Y, Z in pts]
        fy = [Y / Z for X, Y, Z in pts]
        M = max(max(fx), -min(fx), max(fy), -min(fy))
    except OverflowError:
        M = 0.0
    if not 1e-100 <= M <= 1e100:
        fx = [0.0] * n
        fy = fx
        eps = float("inf")  # every test goes to the determinant
    else:
        eps = 1e-14 * M * M
    chains = []
    for seq in (range(n), range(n - 1, -1, -1)):
        out = []
        pop, push = out.pop, out.append
        for k in seq:
            x3, y3 = fx[k], fy[k]
            while len(out) >= 2:
                i, j = out[-2], out[-1]
                x1, y1 = fx[i], fy[i]
                v = (fx[j] - x1) * (y3 - y1) - (fy[j] - y1) * (x3 - x1)
                if v > eps:
                    break
                if v >= -eps:
                    (X1, Y1, Z1), (X2, Y2, Z2), (X3, Y3, Z3) = pts[i], pts[j], pts[k]
                    if X1 * (Y2 * Z3 - Y3 * Z2) - Y1 * (X2 * Z3 - X3 * Z2) + Z1 * (X2 * Y3 - X3 * Y2) > 0:
                        break
                pop()
            push(k)
        chains.append(out)
    hull = [pts[i] for i in chains[0][:-1] + chains[1][:-1]]
    if len(hull) < 3:
        raise DegeneratePartError("the part has zero area (all points are collinear)")
    return hull


def rational_polygon_envelope(points):
    """Support envelope of the hull of rational points, entirely in integer
    arithmetic (the fast path for polygonal parts)."""
    hs = _homogeneous_set(points)
    if hs is None:
        raise ValueError("rational_polygon_envelope needs rational coordinates")
    return _envelope_from_h(hs)


def _envelope_from_h(hs):
    hull = _homogeneous_chain(_sort_h(list(hs)))
    # th[i]: normal of the edge hull[i-1] -> hull[i], atan2(e_y, -e_x) with e
    # up to the positive factor 1/(Z1 Z2)
    # (reduced integer directions, as Orientation._from_ints makes them)
    th = []
    push = th.append
    onew, O = Orientation.__new__, Orientation
    X1, Y1, Z1 = hull[-1]
    for X2, Y2, Z2 in hull:
        x, y = X1 * Z2 - X2 * Z1, Y2 * Z1 - Y1 * Z2
        g = gcd(x, y)
        o = onew(O)
        if g == 1:
            o.x, o.y = x, y
        else:
            o.x, o.y = x // g, y // g
        o._canon = o._pi = None
        push(o)
        X1, Y1, Z1 = X2, Y2, Z2
    th.append(th[0])
    new, SP, V, vnew = tuple.__new__, SupportPiece, Vertex, Vertex.__new__
    out = []
    push = out.append
    for i in range(len(hull) - 1, -1, -1):
        v = vnew(V)
        v._x = v._y = None
        v.h = hull[i]
        # vertex i touches the upper jaw from its outgoing edge's normal to
        # its incoming edge's
        push(new(SP, (v, th[i + 1], th[i], None, None)))
    return out


def polygon_envelope(verts):
    """Support envelope of a convex polygon given counter-clockwise.

    Edge i = v[i+1] - v[i] is flush with the upper jaw at theta_i =
    atan2(e_y, -e_x); vertex i touches the upper jaw on [theta_i, theta_{i-1}).
    """
    n = len(verts)
    th = []
    for i in range(n):
        (ax, ay), (bx, by) = verts[i], verts[(i + 1) % n]
        th.append(Orientation(-(bx - ax), by - ay))
    pieces = [SupportPiece(Vertex(*verts[i]), th[i], th[i - 1]) for i in range(n - 1, -1, -1)]
    return pieces


# ---------------------------------------------------------------- curves

def convex_hull(spec: PartSpec) -> Hull:
    """The exact convex hull of everything a part file lists."""
    pts = [tuple(p) for p in spec.points]
    geoms = []
    for arc in spec.curves:
        pieces, extra = convex_pieces(arc)
        geoms += pieces
        pts += [tuple(p) for p in extra]
    if spec.arcs:
        return _circle_hull(spec, pts, geoms)
    if not geoms:
        hs = _homogeneous_set(pts)
        if hs is not None:
            # a strict hull: consecutive vertices differ, no merging needed
            return Hull(_envelope_from_h(hs), name=spec.name, spec=spec, is_polygon=True)
    pts = [tuple(_simplify(c) for c in p) for p in pts]
    if geoms and not _spans_area(pts):
        # points on the arcs are in the hull: a sample per piece gives a start
        for g in geoms:
            pts.append(tuple(_simplify(c) for c in g.point(rational_between(g.ta, g.tb))))
    env = polygon_envelope(point_hull(pts))
    env = _rotate_to_zero(env, range(len(env)))
    for g in geoms:
        env = _insert_arc(env, g)
    env = _merge(env)
    return Hull(env, name=spec.name, spec=spec)


def _circle_hull(spec: PartSpec, pts, geoms=()) -> Hull:
    """Hull of points, circular arcs (parts/circles.py) and convex pieces of
    rational curves: the points (with the arcs' end-points) first, then each
    circle merged where it supports (against vertices and circles only), then
    each rational piece (against vertices, circles -- through
    :class:`branch.CirclePartner`, the common tangents of a curve and a
    circle -- and earlier pieces).  The envelope is the pointwise maximum of
    the support functions, so the order of insertion does not matter; putting
    circles first means a circle never has to be compared with a curve
    piece already in the envelope."""
    from .circles import insert_circle
    for a in spec.arcs:
        pts += [a.frm, a.to]
    pts = [tuple(_simplify(c) for c in p) for p in pts]
    if not _spans_area(pts):
        # an arc's mid-normal contact point is in the hull: add one per arc
        for a in spec.arcs:
            pts.append(_circle_inner_point(a))
        for g in geoms:
            pts.append(tuple(_simplify(c) for c in g.point(rational_between(g.ta, g.tb))))
    env = polygon_envelope(point_hull(pts))
    env = _rotate_to_zero(env, range(len(env)))
    for a in spec.arcs:
        env = insert_circle(env, a)
    for g in geoms:
        env = _insert_arc(env, g)
    env = _merge(env)
    return Hull(env, name=spec.name, spec=spec, is_polygon=False)


def _circle_inner_point(a):
    """The arc's middle point ``C + r w/|w|``, ``w = (F - C) + (T - C)`` (the
    arc turns by less than 180 degrees, so w != 0): exact, one square root."""
    (fx, fy), (tx, ty), (cx, cy) = a.frm, a.to, a.center
    wx, wy = fx + tx - 2 * cx, fy + ty - 2 * cy
    k = Real.sqrt(as_real(a.r2) / as_real(wx * wx + wy * wy))
    return (_simplify(cx + k * wx), _simplify(cy + k * wy))


def _spans_area(pts) -> bool:
    pts = list(set(pts))
    if len(pts) < 3:
        return False
    o, a = pts[0], pts[1]
    return any(_cross3(o, a, b) != 0 for b in pts[2:])


def _arc_piece(g: ArcGeom, start, end, t_start, t_end):
    return SupportPiece(g, start, end, t_start, t_end)


def _split_piece(g, p, a0, a1, ta0, ta1):
    """Pieces replacing the envelope piece p where the arc piece g (theta
    range [a0, a1)) overlaps it."""
    lo, hi = _overlap(p.start, p.end, a0, a1)
    if lo is None:
        return None
    out = []
    if not lo == p.start:
        out.append(_restrict(p, p.start, lo))
    # on the overlap: sign of support(g) - support(p.feature)
    tlo = ta0 if lo == a0 else g.param_at(lo)
    thi = ta1 if hi == a1 else g.param_at(hi)
    runs = branch.sign_runs(g, tlo, thi, lo, hi, _support_difference_spec(g, p))
    for (s, e, sign) in runs:
        if sign > 0:
            out.append(_arc_piece(g, s, e, g.param_at(s, *_tsort(tlo, thi)) if not s == lo else tlo,
                                  g.param_at(e, *_tsort(tlo, thi)) if not e == hi else thi))
        else:
            out.append(_restrict(p, s, e))
    if not hi == p.end:
        out.append(_restrict(p, hi, p.end))
    return out


def _insert_arc(env, g: ArcGeom):
    """Merge the arc piece g into the envelope: locate the pieces its
    orientation range overlaps by binary search, split only those."""
    a0, a1, ta0, ta1 = g.theta_range()
    n = len(env)
    i0 = _locate(env, a0)
    run = []
    k = 0
    while k < n:
        rep = _split_piece(g, env[(i0 + k) % n], a0, a1, ta0, ta1)
        if rep is None:
            break
        run.append(rep)
        k += 1
    if not run:
        return env
    return splice_run(env, i0, run)


def _support_difference_spec(g: ArcGeom, p: SupportPiece):
    if p.is_arc:
        return branch.ArcPartner(p.feature, p.t_start, p.t_end, same_direction=True, kind="support")
    f = p.feature
    if getattr(f, "is_circle", False):
        return branch.CirclePartner(f.center, f.r2)
    return branch.PointPartner(f.point, kind="support")


def _same_feature(a: SupportPiece, b: SupportPiece) -> bool:
    """The same arc piece (by identity) or equal vertices (by value)."""
    return a.feature is b.feature or (not a.is_arc and not b.is_arc and a.feature == b.feature)


def _merge(env):
    """Join consecutive pieces of the same feature (also across the end of the
    list); drop zero-measure pieces."""
    out = []
    for p in env:
        if p.start == p.end:
            continue
        if out and _same_feature(out[-1], p) and out[-1].end == p.start:
            q = out.pop()
            p = SupportPiece(p.feature, q.start, p.end, q.t_start, p.t_end)
        out.append(p)
    if len(out) > 1 and _same_feature(out[0], out[-1]) and out[-1].end == out[0].start:
        q = out.pop()
        out[0] = SupportPiece(q.feature, q.start, out[0].end, q.t_start, out[0].t_end)
    return _share_breakpoints(out)


def _share_breakpoints(env):
    """One object per breakpoint: each piece's start becomes the very object
    that ends the previous piece (they are equal: the envelope is
    contiguous), preferring the one with integer coordinates.  Later tests of
    the form ``event.start == piece.start`` are then identity tests, never
    exact comparisons of equal algebraic orientations."""
    n = len(env)
    if n < 2:
        return env
    shared = []
    for i in range(n):
        a, b = env[i - 1].end, env[i].start
        shared.append(a if (a is b or a.is_rational() or not b.is_rational()) else b)
    out = []
    for i, p in enumerate(env):
        s, e = shared[i], shared[(i + 1) % n]
        out.append(p if (p.start is s and p.end is e) else p._replace(start=s, end=e))
    return out
