"""Exact convex hull as a support envelope (floor 3).

The hull of points and convex arc pieces is represented by its *support
envelope*: the circle of orientations theta cut into pieces, each naming the
feature (a vertex or a convex arc piece) that touches the upper jaw at that
orientation (CONVENTIONS.md frame; paper section 1.1: only the convex hull
matters).  Between consecutive pieces the hull boundary has a segment when the
two support points differ (a bitangent, or a tangent from a point to an arc);
its end-points on arcs are real algebraic (tangency parameters).

Points use Andrew's monotone chain with exact orientation predicates.  Arcs
are inserted one by one: on the part of the circle where an arc's orientation
range overlaps a piece, the sign of (support of the arc - support of the
piece) is found from the roots of one polynomial (point vs arc: tangent lines
from the point) or of one resultant (arc vs arc: common tangents), sampled at
rational parameters in between.
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from math import gcd

from ..errors import DegeneratePartError, UnsupportedError
from ..numbers import Orientation, Real, certified_sign, rational_between
from ..numbers.real import as_real
from ..numbers.orientation import ccw_between, ccw_precedes
from .arcs import ArcGeom, convex_pieces
from .model import PartSpec
from . import branch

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


@dataclass(frozen=True, eq=False)
class SupportPiece:
    """Feature touching the upper jaw for theta in [start, end).

    For an arc piece, ``t_start``/``t_end`` are its parameters at ``start``
    and ``end``."""

    feature: object  # Vertex | ArcGeom
    start: Orientation
    end: Orientation
    t_start: object = None
    t_end: object = None

    @property
    def is_arc(self):
        return isinstance(self.feature, ArcGeom)

    def support_point_start(self):
        return self.feature.point if not self.is_arc else self.feature.point(self.t_start)

    def support_point_end(self):
        return self.feature.point if not self.is_arc else self.feature.point(self.t_end)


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
        kinds = "".join("A" if p.is_arc else "v" for p in self.pieces)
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


def _homogeneous(p):
    """Reduced integer (X, Y, Z), Z > 0, for a rational point."""
    if type(p[0]) is int and type(p[1]) is int:
        return (p[0], p[1], 1)
    x, y = p[0], p[1]
    if not isinstance(x, Fraction):
        x = Fraction(_q(x))
    if not isinstance(y, Fraction):
        y = Fraction(_q(y))
    Z = x.denominator * y.denominator // gcd(x.denominator, y.denominator)
    X, Y = x.numerator * (Z // x.denominator), y.numerator * (Z // y.denominator)
    return (X, Y, Z)


def _q(c):
    return c.to_fraction() if isinstance(c, Real) else c


def _det_sign(a, b, c):
    """Orientation of three homogeneous points (all Z > 0)."""
    (X1, Y1, Z1), (X2, Y2, Z2), (X3, Y3, Z3) = a, b, c
    v = X1 * (Y2 * Z3 - Y3 * Z2) - Y1 * (X2 * Z3 - X3 * Z2) + Z1 * (X2 * Y3 - X3 * Y2)
    return (v > 0) - (v < 0)


def _sort_h(hpts):
    """Exact lexicographic sort of homogeneous points by (x, y): sort by
    floats, then certify each adjacent pair exactly (a certified filter); fall
    back to an exact sort when a pair is out of order."""
    keyed = sorted(hpts, key=lambda h: (h[0] / h[2], h[1] / h[2]))
    for a, b in zip(keyed, keyed[1:]):
        cx = a[0] * b[2] - b[0] * a[2]
        if cx > 0 or (cx == 0 and a[1] * b[2] - b[1] * a[2] > 0):
            return sorted(hpts, key=lambda h: (Fraction(h[0], h[2]), Fraction(h[1], h[2])))
    return keyed


def rational_polygon_envelope(points):
    """Support envelope of the hull of rational points, entirely in integer
    arithmetic (the fast path for polygonal parts)."""
    hs = set()
    for p in points:
        X, Y, Z = _homogeneous(p)
        if Z != 1:
            g = gcd(gcd(X, Y), Z)
            if g != 1:
                X, Y, Z = X // g, Y // g, Z // g
        hs.add((X, Y, Z))
    hull = _monotone_chain(_sort_h(list(hs)), _det_sign)
    n = len(hull)
    th = []
    mk = Orientation._from_ints
    for i in range(n):
        X1, Y1, Z1 = hull[i]
        X2, Y2, Z2 = hull[(i + 1) % n]
        # edge direction (x2 - x1, y2 - y1) up to the positive factor 1/(Z1 Z2)
        ex, ey = X2 * Z1 - X1 * Z2, Y2 * Z1 - Y1 * Z2
        th.append(mk(-ex, ey))
    return [SupportPiece(Vertex.from_h(hull[i]), th[i], th[i - 1]) for i in range(n - 1, -1, -1)]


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
    if spec.arcs:
        return _circle_hull(spec, pts)
    geoms = []
    for arc in spec.curves:
        pieces, extra = convex_pieces(arc)
        geoms += pieces
        pts += [tuple(p) for p in extra]
    if geoms and any(isinstance(c, Real) and not c.is_rational() for p in pts for c in p):
        raise UnsupportedError("points with irrational coordinates together with curves are not supported yet")
    if not geoms and all(not isinstance(c, Real) or c.is_rational() for p in pts for c in p):
        # a strict hull: consecutive vertices differ, no merging needed
        return Hull(rational_polygon_envelope(pts), name=spec.name, spec=spec, is_polygon=True)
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


def _circle_hull(spec: PartSpec, pts) -> Hull:
    """Hull of points and circular arcs (parts/circles.py): the points and
    the arcs' end-points first, then each arc merged where it supports."""
    from .circles import insert_circle
    if spec.curves:
        raise UnsupportedError("circular 'arcs' together with rational 'curves' are not supported yet")
    for a in spec.arcs:
        pts += [a.frm, a.to]
    pts = [tuple(_simplify(c) for c in p) for p in pts]
    if not _spans_area(pts):
        # an arc's mid-normal contact point is in the hull: add one per arc
        for a in spec.arcs:
            pts.append(_circle_inner_point(a))
    env = polygon_envelope(point_hull(pts))
    env = _rotate_to_zero(env, range(len(env)))
    for a in spec.arcs:
        env = insert_circle(env, a)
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


def _simplify(c):
    if isinstance(c, Real) and c.is_rational():
        c = c.to_fraction()
    if isinstance(c, Fraction) and c.denominator == 1:
        return c.numerator
    return c


def _arc_piece(g: ArcGeom, start, end, t_start, t_end):
    return SupportPiece(g, start, end, t_start, t_end)


def _locate(env, theta):
    """Index of the piece holding theta.  Invariant: env[0] holds angle 0, so
    the starts of env[1:] increase in [0, 2 pi) order (binary search)."""
    lo, hi = 1, len(env)  # find the last i >= 1 with env[i].start <= theta
    if hi == 1 or theta < env[1].start:
        return 0
    while hi - lo > 1:
        mid = (lo + hi) // 2
        st = env[mid].start
        if st < theta or st == theta:
            lo = mid
        else:
            hi = mid
    p = env[lo]
    if not ccw_between(p.start, theta, p.end):
        return 0  # theta lies in the wrapping piece env[0]
    return lo


_ANGLE0 = Orientation(1, 0)


def _rotate_to_zero(env, candidates):
    """Rotate env so that the piece holding angle 0 comes first; it is one
    of ``candidates`` (indices) when the list changed there."""
    for k in candidates:
        p = env[k]
        if ccw_between(p.start, _ANGLE0, p.end):
            return env[k:] + env[:k]
    return env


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
    new = [q for rep in run for q in rep]
    if i0 + k <= n:
        out = env[:i0] + new + env[i0 + k:]
        touched = range(i0, i0 + len(new))
    else:  # the run wrapped past the end of the list
        r = (i0 + k) - n
        out = new + env[r:i0]
        touched = range(len(new))
    return _rotate_to_zero(out, touched) if any(j == 0 for j in range(i0, i0 + k)) or i0 + k > n else out


def _tsort(a, b):
    return (a, b) if a < b else (b, a)


def _support_difference_spec(g: ArcGeom, p: SupportPiece):
    if p.is_arc:
        return branch.ArcPartner(p.feature, p.t_start, p.t_end, same_direction=True, kind="support")
    return branch.PointPartner(p.feature.point, kind="support")


def _restrict(p: SupportPiece, s, e) -> SupportPiece:
    if not p.is_arc:
        return SupportPiece(p.feature, s, e)
    lo, hi = _tsort(p.t_start, p.t_end)
    ts = p.t_start if s == p.start else p.feature.param_at(s, lo, hi)
    te = p.t_end if e == p.end else p.feature.param_at(e, lo, hi)
    return SupportPiece(p.feature, s, e, ts, te)


def _overlap(s1, e1, s2, e2):
    """Intersection of the ccw arcs [s1, e1) and [s2, e2) when it is a single
    arc of positive measure (each arc is shorter than pi here), else (None, None)."""
    if ccw_between(s1, s2, e1):
        lo = s2
    elif ccw_between(s2, s1, e2):
        lo = s1
    else:
        return None, None
    # end: whichever of e1, e2 comes first after lo
    hi = e1 if _ccw_dist_lt(lo, e1, e2) else e2
    if hi == lo:
        return None, None
    return lo, hi


def _ccw_dist_lt(base, a, b):
    """ccw distance base->a <= base->b (a == base counts as a full turn);
    comparisons only."""
    if a == base:
        return False
    if b == base:
        return True
    return a == b or ccw_precedes(base, a, b)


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
    return out
