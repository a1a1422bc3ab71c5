"""Exact convex hulls (support envelopes) against hand-derived geometry."""
from __future__ import annotations

import itertools
import math
from fractions import Fraction as F

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from exactgrasp import DegeneratePartError, Orientation, PartSpec, RationalArc, Real, convex_hull

DEN = [1, 0, 1]  # 1 + t^2


def conic_arc(cx, cy, a, b, t0, t1, flip=False):
    """x = cx +- a (1 - t^2)/(1 + t^2), y = cy + 2 b t/(1 + t^2): the right half of the
    ellipse for t in [-1, 1] (the left half with flip=True)."""
    cx, cy, a, b = F(cx), F(cy), F(a), F(b)
    s = -1 if flip else 1
    xnum = [cx + s * a, 0, cx - s * a]
    ynum = [cy, 2 * b, cy]
    return RationalArc.from_fractions(xnum, DEN, ynum, DEN, t0, t1)


def item_ends(item):
    """(first point, last point) of a boundary item, counter-clockwise."""
    if item[0] == "vertex":
        return item[1], item[1]
    _, g, ta, tb = item
    return g.point(ta), g.point(tb)


def same_point(p, q):
    return p[0] == q[0] and p[1] == q[1]


def segments_of(hull):
    """Straight boundary segments: gaps between consecutive boundary items."""
    b = hull.boundary()
    segs = []
    for i, item in enumerate(b):
        _, end = item_ends(item)
        start_next, _ = item_ends(b[(i + 1) % len(b)])
        if not same_point(end, start_next):
            segs.append((end, start_next))
    return segs


def cross(o, a, b):
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def assert_envelope_contiguous(hull):
    ps = hull.pieces
    assert len(ps) >= 1
    for p, q in zip(ps, ps[1:] + ps[:1]):
        assert p.end == q.start
    # one turn: the starts increase cyclically exactly once
    descents = sum(1 for p, q in zip(ps, ps[1:] + ps[:1]) if not p.start < q.start)
    assert descents == 1 or len(ps) == 1


# ------------------------------------------------------------- polygons

def test_square_with_interior_and_collinear_points():
    pts = [(0, 0), (4, 0), (4, 4), (0, 4),           # corners
           (2, 0), (4, 1), (4, 3), (1, 4), (0, 2),   # on the edges
           (2, 2), (1, 3), (3, 1), (F(1, 2), F(7, 2)),  # inside
           (4, 4), (0, 0)]                            # duplicates
    h = convex_hull(PartSpec("sq", points=pts))
    assert h.is_polygon
    v = h.vertices()
    assert len(v) == 4
    assert set(v) == {(0, 0), (4, 0), (4, 4), (0, 4)}
    # counter-clockwise
    for i in range(4):
        assert cross(v[i], v[(i + 1) % 4], v[(i + 2) % 4]) > 0
    assert_envelope_contiguous(h)
    # vertex (4, 4) is the upper contact from theta = 0 (top edge flush) to 90 deg (right edge flush)?
    # At theta = 0 the top edge (0,4)-(4,4) is flush; rotating CCW lifts its right end:
    # (4, 4) touches the upper jaw on [0, 90 deg).
    piece = [p for p in h.pieces if p.feature.point == (4, 4)][0]
    assert piece.start == Orientation(1, 0) and piece.end == Orientation(0, 1)


def test_rational_triangle_with_fractions():
    pts = [(F(1, 3), F(-2, 7)), (F(5, 2), F(1, 9)), (F(-3, 4), F(11, 5)), (F(1, 2), F(1, 2))]
    h = convex_hull(PartSpec("tri", points=pts))
    v = h.vertices()
    # (1/2, 1/2) is inside: check by hand with the three edge cross products
    a, b, c = pts[:3]
    assert cross(a, b, pts[3]) > 0 and cross(b, c, pts[3]) > 0 and cross(c, a, pts[3]) > 0
    assert len(v) == 3 and set(v) == set(pts[:3])


def test_hexagon_with_irrational_vertices():
    s3 = Real.sqrt(3)
    hexagon = [(1, 0), (F(1, 2), s3 / 2), (F(-1, 2), s3 / 2), (-1, 0), (F(-1, 2), -s3 / 2), (F(1, 2), -s3 / 2)]
    inner = [(0, 0), (F(1, 2), 0), (0, s3 / 2)]  # the last lies on the top edge
    h = convex_hull(PartSpec("hex", points=hexagon + inner))
    v = h.vertices()
    assert len(v) == 6
    for p in hexagon:
        assert any(same_point(p, q) for q in v)
    assert_envelope_contiguous(h)


def test_polygon_envelope_flush_orientations():
    # triangle (0,0), (4,0), (1,3) ccw; the edge from v_i to v_i+1 = e is flush with the
    # upper jaw when its outward normal (e_y, -e_x) is rotated to (0, 1):
    # theta = 90 deg - atan2(-e_x, e_y), i.e. the direction (-e_x, e_y)
    h = convex_hull(PartSpec("tri", points=[(0, 0), (4, 0), (1, 3)]))
    flush = {Orientation(-4, 0), Orientation(3, 3), Orientation(1, -3)}
    assert {p.start for p in h.pieces} == flush
    # the apex (1, 3) is highest at theta = 0: it touches the upper jaw from the flush of its
    # outgoing side (1,3)->(0,0) (288.43 deg) to that of its incoming side (4,0)->(1,3) (45 deg)
    apex = [p for p in h.pieces if p.feature.point == (1, 3)][0]
    assert apex.start == Orientation(1, -3) and apex.end == Orientation(1, 1)


# ----------------------------------------------------------------- curves

def test_sector_hull_has_one_arc_and_three_vertices():
    arc = conic_arc(0, 0, 1, 1, F(-3, 17), F(3, 17))
    h = convex_hull(PartSpec("pie", points=[(0, 0)], curves=[arc]))
    assert not h.is_polygon
    b = h.boundary()
    arcs = [it for it in b if it[0] == "arc"]
    verts = [it[1] for it in b if it[0] == "vertex"]
    assert len(arcs) == 1
    # the arc end-points: t = +-3/17 gives ((1 - 9/289)/(1 + 9/289), (6/17)/(298/289)) = (140/149, 51/149)
    A, B = (F(140, 149), F(51, 149)), (F(140, 149), F(-51, 149))
    assert len(verts) == 3
    assert {tuple(v) for v in verts} == {(0, 0), A, B}
    _, g, ta, tb = arcs[0]
    assert (ta, tb) == (F(-3, 17), F(3, 17))  # counter-clockwise: from B up to A
    assert same_point(g.point(ta), B) and same_point(g.point(tb), A)
    # the straight sides are O-B and A-O, and only those
    segs = {(tuple(s), tuple(e)) for s, e in segments_of(h)}
    assert segs == {((0, 0), B), (A, (0, 0))}
    order = [it[1] if it[0] == "vertex" else "arc" for it in b]
    k = order.index((0, 0))
    assert order[k:] + order[:k] == [(0, 0), B, "arc", A]


def test_quarter_disk_arc_alone():
    # a lone quarter circle: its hull is the arc and the chord, area > 0
    h = convex_hull(PartSpec("q", curves=[conic_arc(0, 0, 1, 1, 0, 1)]))
    b = h.boundary()
    assert sum(1 for it in b if it[0] == "arc") >= 1
    verts = {tuple(it[1]) for it in b if it[0] == "vertex"}
    assert verts == {(1, 0), (0, 1)}


@pytest.mark.parametrize("l, r", [(2, 1), (3, F(1, 2)), (F(1, 3), F(5, 2))])
def test_stadium(l, r):
    l, r = F(l), F(r)
    right = conic_arc(l / 2, 0, r, r, -1, 1)
    left = conic_arc(-l / 2, 0, r, r, -1, 1, flip=True)
    h = convex_hull(PartSpec("stadium", curves=[right, left]))
    b = h.boundary()
    assert all(it[0] == "arc" for it in b)
    assert {it[1].arc for it in b} == {right, left}
    # the arcs of one semicircle are contiguous and cover t in [-1, 1]
    for arc in (right, left):
        ts = sorted((min(it[2], it[3]), max(it[2], it[3])) for it in b if it[1].arc == arc)
        assert ts[0][0] == -1 and ts[-1][1] == 1
        for (a0, a1), (b0, b1) in zip(ts, ts[1:]):
            assert a1 == b0
    # arcs alternate between the two semicircles only across the two segments
    segs = segments_of(h)
    assert len(segs) == 2
    top = ((l / 2, r), (-l / 2, r))       # ccw: the top runs right to left
    bottom = ((-l / 2, -r), (l / 2, -r))
    got = {(tuple(s), tuple(e)) for s, e in segs}
    assert got == {top, bottom}
    # consecutive items without a gap belong to the same semicircle
    for i, it in enumerate(b):
        nxt = b[(i + 1) % len(b)]
        if same_point(item_ends(it)[1], item_ends(nxt)[0]):
            assert it[1].arc == nxt[1].arc


@pytest.mark.parametrize("a, b", [(3, 2), (F(5, 2), F(1, 3)), (1, 4)])
def test_ellipse_hull_is_all_arcs(a, b):
    right = conic_arc(0, 0, a, b, -1, 1)
    left = conic_arc(0, 0, a, b, -1, 1, flip=True)
    h = convex_hull(PartSpec("ellipse", curves=[right, left]))
    assert not h.is_polygon
    assert all(p.is_arc for p in h.pieces)
    assert h.vertices() == []
    assert segments_of(h) == []
    assert_envelope_contiguous(h)
    # at theta = 0 the top of the ellipse, (0, b), touches the upper jaw
    top = [p for p in h.pieces if p.start == Orientation(1, 0)]
    assert len(top) == 1
    assert same_point(top[0].support_point_start(), (0, F(b)))


def test_tangents_from_an_outside_apex():
    # unit circle arc x = -(1 - t^2)/(1 + t^2), y = 2t/(1 + t^2), t in [-2, 2]: the angles
    # 180 -+ 2 atan(2) = [53.13, 306.87] deg, so it reaches past the tangency angle acos(1/3)
    arc = conic_arc(0, 0, 1, 1, -2, 2, flip=True)
    apex = (3, 0)
    h = convex_hull(PartSpec("cone", points=[apex], curves=[arc]))
    b = h.boundary()
    k = [i for i, it in enumerate(b) if it[0] == "vertex"]
    assert len(k) == 1 and tuple(b[k[0]][1]) == apex
    i = k[0]
    before, after = b[i - 1], b[(i + 1) % len(b)]
    assert before[0] == "arc" and after[0] == "arc"
    t_lower = item_ends(before)[1]   # the arc leaves the circle here towards the apex
    t_upper = item_ends(after)[0]    # and comes back here
    s2 = Real.sqrt(2)
    for p in (t_lower, t_upper):
        x, y = Real(p[0]), Real(p[1])
        assert x * x + y * y == 1                            # on the circle
        assert (x - apex[0]) * x + (y - apex[1]) * y == 0    # radius perpendicular to p - apex
        assert x == F(1, 3)                                  # 1 - 3x = 0
    assert t_lower[1] == -2 * s2 / 3 and t_upper[1] == 2 * s2 / 3
    # the rest of the boundary is the far arc, with no other segment
    assert len(segments_of(h)) == 2
    # the apex touches the upper jaw between the flush orientations of its two sides:
    # side apex -> T+ is e = (-8/3, 2 sqrt2/3), flush at (-e_x, e_y) ~ (4, sqrt2)
    piece = [p for p in h.pieces if not p.is_arc][0]
    assert piece.start == Orientation(4, s2)
    assert piece.end == Orientation(-4, s2)


def test_two_disks_external_tangents():
    # unit disk at (0,0) and radius-2 disk at (5,0): an external tangent with outward unit
    # normal n satisfies n.c1 + r1 = n.c2 + r2, so n.(5, 0) = -1: n = (-1/5, +-2 sqrt6/5);
    # the tangent points are c + r n: (-1/5, +-2 sqrt6/5) and (23/5, +-4 sqrt6/5)
    arcs = [conic_arc(0, 0, 1, 1, -1, 1), conic_arc(0, 0, 1, 1, -1, 1, flip=True),
            conic_arc(5, 0, 2, 2, -1, 1), conic_arc(5, 0, 2, 2, -1, 1, flip=True)]
    h = convex_hull(PartSpec("2disks", curves=arcs))
    assert all(p.is_arc for p in h.pieces)
    r6 = Real.sqrt(6)
    segs = segments_of(h)
    assert len(segs) == 2
    expected = {((F(-1, 5), -2 * r6 / 5), (F(23, 5), -4 * r6 / 5)),   # bottom, left to right (ccw)
                ((F(23, 5), 4 * r6 / 5), (F(-1, 5), 2 * r6 / 5))}     # top, right to left
    for s, e in segs:
        assert any(same_point(s, es) and same_point(e, ee) for es, ee in expected), (s, e)


def test_two_disks_vertical_offset():
    # unit disk at (0,0) and radius-3/2 disk at (0,-3): n.(0, -3) = r1 - r2 = -1/2, so n_y = 1/6,
    # n_x = +-sqrt35/6; tangent points (+-sqrt35/6, 1/6) and (+-sqrt35/4, -3 + 1/4)
    arcs = [conic_arc(0, 0, 1, 1, -1, 1), conic_arc(0, 0, 1, 1, -1, 1, flip=True),
            conic_arc(0, -3, F(3, 2), F(3, 2), -1, 1), conic_arc(0, -3, F(3, 2), F(3, 2), -1, 1, flip=True)]
    h = convex_hull(PartSpec("2disks", curves=arcs))
    r35 = Real.sqrt(35)
    expected = {((-r35 / 6, F(1, 6)), (-r35 / 4, F(-11, 4))),  # left side, going down (ccw)
                ((r35 / 4, F(-11, 4)), (r35 / 6, F(1, 6)))}    # right side, going up
    segs = segments_of(h)
    assert len(segs) == 2
    for s, e in segs:
        assert any(same_point(s, es) and same_point(e, ee) for es, ee in expected), (s, e)


def test_arc_inside_polygon_is_ignored():
    # a small circle strictly inside a square adds nothing
    arcs = [conic_arc(0, 0, F(1, 2), F(1, 2), -1, 1), conic_arc(0, 0, F(1, 2), F(1, 2), -1, 1, flip=True)]
    h = convex_hull(PartSpec("sq+disk", points=[(-1, -1), (1, -1), (1, 1), (-1, 1)], curves=arcs))
    assert h.is_polygon
    assert set(h.vertices()) == {(-1, -1), (1, -1), (1, 1), (-1, 1)}


# -------------------------------------------------------------- degenerate

@pytest.mark.parametrize("pts", [
    [],
    [(0, 0)],
    [(0, 0), (1, 1)],
    [(0, 0), (0, 0), (0, 0)],
    [(0, 0), (1, 1), (2, 2), (F(7, 2), F(7, 2))],
    [(1, 2), (1, 5), (1, -3)],
    [(0, 0), (Real.sqrt(2), Real.sqrt(2)), (1, 1)],
])
def test_degenerate_point_sets_raise(pts):
    with pytest.raises(DegeneratePartError):
        convex_hull(PartSpec("bad", points=pts))


def test_degenerate_straight_curve_raises():
    line = RationalArc.from_fractions([0, 1], [1], [0, 2], [1], 0, 3)  # (t, 2t)
    with pytest.raises(DegeneratePartError):
        convex_hull(PartSpec("line", curves=[line]))
    with pytest.raises(DegeneratePartError):
        convex_hull(PartSpec("line+pt", points=[(5, 10)], curves=[line]))


def test_arc_with_pole_is_rejected():
    with pytest.raises(ValueError):
        RationalArc.from_fractions([1], [0, 1], [0, 1], [1], -1, 1)  # x = 1/t, pole at 0
    with pytest.raises(ValueError):
        RationalArc.from_fractions([1], [1], [0, 1], [1], 1, 1)      # empty range


# ------------------------------------------- random point sets (hypothesis)

def brute_force_vertices(pts):
    """Strict extreme points: not inside or on the boundary of the hull of the others."""
    pts = list(set(pts))
    out = []
    for p in pts:
        others = [q for q in pts if q != p]
        inside = False
        for a, b in itertools.combinations(others, 2):  # on a segment between two others
            if cross(a, b, p) == 0 and min(a[0], b[0]) <= p[0] <= max(a[0], b[0]) and min(a[1], b[1]) <= p[1] <= max(a[1], b[1]):
                inside = True
                break
        if not inside:
            for a, b, c in itertools.combinations(others, 3):
                s1, s2, s3 = cross(a, b, p), cross(b, c, p), cross(c, a, p)
                if (s1 >= 0 and s2 >= 0 and s3 >= 0) or (s1 <= 0 and s2 <= 0 and s3 <= 0):
                    if cross(a, b, c) != 0:
                        inside = True
                        break
        if not inside:
            out.append(p)
    return out


coord = st.one_of(st.integers(-6, 6), st.fractions(min_value=-3, max_value=3, max_denominator=5))
point_sets = st.lists(st.tuples(coord, coord), min_size=3, max_size=9)


@settings(max_examples=40, deadline=None, derandomize=True, database=None, suppress_health_check=[HealthCheck.too_slow])
@given(point_sets)
def test_random_point_hull_matches_brute_force(pts):
    pts = [(F(x), F(y)) for x, y in pts]
    expected = brute_force_vertices(pts)
    if len(expected) < 3:
        with pytest.raises(DegeneratePartError):
            convex_hull(PartSpec("rnd", points=pts))
        return
    h = convex_hull(PartSpec("rnd", points=pts))
    v = [(F(x), F(y)) for x, y in h.vertices()]
    assert sorted(v) == sorted(expected)
    n = len(v)
    for i in range(n):  # strictly convex, counter-clockwise, turning once
        assert cross(v[i], v[(i + 1) % n], v[(i + 2) % n]) > 0
    turn = 0.0
    for i in range(n):
        e1 = (v[(i + 1) % n][0] - v[i][0], v[(i + 1) % n][1] - v[i][1])
        e2 = (v[(i + 2) % n][0] - v[(i + 1) % n][0], v[(i + 2) % n][1] - v[(i + 1) % n][1])
        turn += math.atan2(float(e1[0] * e2[1] - e1[1] * e2[0]), float(e1[0] * e2[0] + e1[1] * e2[1]))
    assert abs(turn - 2 * math.pi) < 1e-9
    assert_envelope_contiguous(h)
    # each vertex piece: at a direction strictly inside it the vertex is the unique highest
    # point; the height of (x, y) at theta = (c, s) is proportional to x s + y c
    for p in h.pieces:
        # start/end are integer directions (of any lengths): a positive combination lies
        # strictly inside the arc, which is shorter than pi (an exterior angle)
        c, s = p.start.x + p.end.x, p.start.y + p.end.y
        hv = lambda q: q[0] * s + q[1] * c  # noqa: E731
        top = (F(p.feature.x), F(p.feature.y))
        assert all(hv(top) > hv(q) for q in pts if q != top)
