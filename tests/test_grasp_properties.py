"""Properties of the grasp function on random parts (hypothesis, derandomised).

Random convex polygons are checked against an independent exact reference
written here from first principles (see ``reference_extrema``) and against
the diameter function evaluated with mpmath at 60 digits; random ellipses,
disks and sectors against their closed forms.
"""
from __future__ import annotations

from fractions import Fraction as F

import mpmath
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from exactgrasp import DegeneratePartError, Orientation, PartSpec, RationalArc, grasp_function
from exactgrasp.numbers import HALF_PI, PI, ZERO, Real, to_ball


@pytest.fixture(autouse=True, scope="module")
def _mp_digits():
    """Work at 60 digits whatever other modules set."""
    with mpmath.workdps(60):
        yield


DOWN = Orientation(0, -1)
DEN = [1, 0, 1]
EPS = mpmath.mpf(10) ** -20

SETTINGS = settings(max_examples=40, deadline=None, derandomize=True, database=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])


# ------------------------------------------------------------ references

def cross(o, a, b):
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def own_hull(points):
    """Strict convex hull, counter-clockwise (gift wrapping on exact Fractions)."""
    pts = sorted(set(points))
    if len(pts) < 3:
        return pts
    start = pts[0]
    hull, p = [], start
    while True:
        hull.append(p)
        q = None
        for r in pts:
            if r == p:
                continue
            if q is None:
                q = r
                continue
            c = cross(p, q, r)
            # r is to the right of p->q, or collinear and farther: wrap to r
            if c < 0 or (c == 0 and (r[0] - p[0]) ** 2 + (r[1] - p[1]) ** 2 > (q[0] - p[0]) ** 2 + (q[1] - p[1]) ** 2):
                q = r
        p = q
        if p == start:
            break
    return hull


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1]


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1])


def reference_extrema(v):
    """(minima, maxima) of d for the strictly convex ccw polygon v, exactly.

    Minima: an edge e = v[i+1] - v[i] flush with the upper jaw (at (-e_x, e_y)) is a
    local minimum iff, along e, the lower contact lies strictly inside the edge: the
    rotated x-coordinate is -(point . e), so the lowest vertex q (smallest q . n,
    n = (e_y, -e_x) the outward normal) must have v[i].e < q.e < v[i+1].e; if the lowest
    points form an edge, its projection must overlap the edge's in positive length.
    The same configuration recurs half a turn later.

    Maxima: with p on top and q at the bottom and p - q vertical (at (dy, dx) for
    p - q = (dx, dy)), d is locally |p - q| cos(theta - theta*), a strict maximum,
    iff p is the unique highest and q the unique lowest vertex there: the heights at
    that orientation are proportional to v . (p - q).
    """
    n = len(v)
    minima, maxima = set(), set()
    for i in range(n):
        a, b = v[i], v[(i + 1) % n]
        e = sub(b, a)
        nrm = (e[1], -e[0])
        low = min(dot(q, nrm) for q in v)
        lows = [q for q in v if dot(q, nrm) == low]
        lo_e, hi_e = dot(a, e), dot(b, e)
        if len(lows) == 1:
            ok = lo_e < dot(lows[0], e) < hi_e
        else:
            pe = sorted(dot(q, e) for q in lows)
            ok = max(lo_e, pe[0]) < min(hi_e, pe[-1])
        if ok:
            th = Orientation(-e[0], e[1])
            minima |= {th, th.plus_pi()}
    for p in v:
        for q in v:
            if p == q:
                continue
            u = sub(p, q)
            hs = [dot(r, u) for r in v]
            if hs.count(max(hs)) == 1 and hs.count(min(hs)) == 1 and dot(p, u) == max(hs) and dot(q, u) == min(hs):
                maxima.add(Orientation(u[1], u[0]))
    return minima, maxima


def mpq(q):
    q = F(q)
    return mpmath.mpf(q.numerator) / q.denominator


def mp_angle(o: Orientation):
    def mv(c):
        if isinstance(c, Real) and not c.is_rational():
            return mpmath.mpf(to_ball(c, 240).mid().str(70, radius=False))
        return mpq(c.to_fraction() if isinstance(c, Real) else c)
    return mpmath.atan2(mv(o.y), mv(o.x))


def d_mp(verts, theta):
    s, c = mpmath.sin(theta), mpmath.cos(theta)
    hs = [mpq(x) * s + mpq(y) * c for x, y in verts]
    return max(hs) - min(hs)


def pythagorean(t):
    """The rational unit vector at angle 2 atan(t)."""
    t = F(t)
    return ((1 - t * t) / (1 + t * t), 2 * t / (1 + t * t))


def wrap180(x):
    """x modulo 360 into (-180, 180]."""
    x = x % 360.0
    return x - 360.0 if x > 180.0 else x


def sample_thetas(g):
    """Rational sample orientations plus neighbours of every breakpoint, sorted."""
    out = {Orientation(*pythagorean(F(k, 7))) for k in range(-7, 8)}          # [-90, 90] deg
    out |= {Orientation(-x, y) for x, y in (pythagorean(F(k, 5)) for k in range(-5, 6))}  # the rest
    tiny = Orientation(10 ** 9, 1)
    for p in g.pieces:
        out |= {p.start, p.start - tiny, p.start + tiny}
        if p.fixed is not None:
            out |= {p.fixed, p.fixed - tiny, p.fixed + tiny}
    return sorted(out)


# ------------------------------------------------------------ strategies

coord = st.one_of(st.integers(-8, 8), st.fractions(min_value=-4, max_value=4, max_denominator=6))
random_points = st.lists(st.tuples(coord, coord), min_size=3, max_size=8)


@st.composite
def circle_points(draw):
    ts = draw(st.lists(st.fractions(min_value=-3, max_value=3, max_denominator=5), min_size=3, max_size=8, unique=True))
    r = draw(st.fractions(min_value=F(1, 2), max_value=4, max_denominator=3))
    cx, cy = draw(coord), draw(coord)
    return [(cx + r * x, cy + r * y) for x, y in map(pythagorean, ts)]


polygons = st.one_of(random_points, circle_points())


def polygon_or_skip(pts):
    pts = [(F(x), F(y)) for x, y in pts]
    v = own_hull(pts)
    area2 = sum(cross((0, 0), v[i], v[(i + 1) % len(v)]) for i in range(len(v)))
    if len(v) < 3 or area2 == 0:
        with pytest.raises(DegeneratePartError):
            grasp_function(PartSpec("deg", points=pts))
        assume(False)
    return pts, v


# ------------------------------------------------------------- polygons

@SETTINGS
@given(polygons)
def test_polygon_extrema_match_reference(pts):
    pts, v = polygon_or_skip(pts)
    g = grasp_function(PartSpec("poly", points=pts))
    minima, maxima = reference_extrema(v)
    assert all(p.kind == "step" for p in g.pieces)  # d is strictly concave on each event
    fixed = set(g.fixed_points())
    starts = {p.start for p in g.pieces}
    assert fixed == minima
    assert starts == maxima
    n_steps = len(g.steps())
    assert n_steps % 2 == 0 and 2 <= n_steps <= 2 * len(v)
    assert len(fixed) == n_steps  # one fixed point per step
    # every step contains its own fixed point
    for p in g.pieces:
        assert p.contains(p.fixed)


@SETTINGS
@given(polygons)
def test_polygon_extrema_against_mpmath(pts):
    pts, v = polygon_or_skip(pts)
    g = grasp_function(PartSpec("poly", points=pts))
    for p in g.pieces:
        b = mp_angle(p.fixed)
        d0 = d_mp(v, b)
        assert d_mp(v, b - EPS) > d0 and d_mp(v, b + EPS) > d0, ("fixed point is not a local min", p.fixed)
        m = mp_angle(p.start)
        d1 = d_mp(v, m)
        assert d_mp(v, m - EPS) < d1 and d_mp(v, m + EPS) < d1, ("boundary is not a local max", p.start)
        # the step's left end is higher than its fixed point
        assert d1 > d0


@SETTINGS
@given(polygons)
def test_gamma_monotone_idempotent_and_pi_periodic(pts):
    pts, v = polygon_or_skip(pts)
    g = grasp_function(PartSpec("poly", points=pts))
    thetas = sample_thetas(g)
    values = [g(t) for t in thetas]
    # unwrap: Gamma(theta) is within half a turn of theta (steps are at most pi long)
    lifts = [t.degrees() + wrap180(gv.degrees() - t.degrees()) for t, gv in zip(thetas, values)]
    for (t0, g0, l0), (t1, g1, l1) in zip(zip(thetas, values, lifts), zip(thetas[1:], values[1:], lifts[1:])):
        if g0 == g1:
            continue
        assert l1 > l0, ("Gamma decreases", t0, g0, t1, g1)
    # one full turn: the last lift is less than the first plus 360
    assert lifts[-1] <= lifts[0] + 360.0 + 1e-9
    for t, gv in zip(thetas, values):
        assert g(gv) == gv                      # idempotent
        assert g(t.plus_pi()) == gv.plus_pi()   # Gamma(theta + pi) = Gamma(theta) + pi
        assert gv in set(g.fixed_points()) or gv == t


@SETTINGS
@given(polygons)
def test_gamma_is_the_descent_of_d(pts):
    """Gamma(theta) is reached from theta by moving so that d decreases, with no local
    maximum strictly in between (checked at 60 digits at sample points)."""
    pts, v = polygon_or_skip(pts)
    g = grasp_function(PartSpec("poly", points=pts))
    minima, maxima = reference_extrema(v)
    for t in sample_thetas(g)[::3]:
        gv = g(t)
        a, b = mp_angle(t), mp_angle(gv)
        delta = (b - a + mpmath.pi) % (2 * mpmath.pi) - mpmath.pi  # signed, in [-pi, pi)
        if delta == 0:
            assert gv in minima
            continue
        # walk from theta to Gamma(theta): d must not increase
        steps = 12
        prev = d_mp(v, a)
        for k in range(1, steps + 1):
            cur = d_mp(v, a + delta * k / steps)
            assert cur <= prev + mpmath.mpf(10) ** -40
            prev = cur


# -------------------------------------------------------------- ellipses

def ellipse_arcs(a, b, cx, cy, c, s):
    """Ellipse with semi-axes a (along (c, s)) and b, centred at (cx, cy)."""
    arcs = []
    for sign in (1, -1):
        X = [sign, 0, -sign]           # +-(1 - t^2)
        Y = [0, 2, 0]                  # 2t
        W = [1, 0, 1]
        xn = [cx * w + c * a * xx - s * b * yy for xx, yy, w in zip(X, Y, W)]
        yn = [cy * w + s * a * xx + c * b * yy for xx, yy, w in zip(X, Y, W)]
        arcs.append(RationalArc.from_fractions(xn, DEN, yn, DEN, -1, 1))
    return arcs


pos = st.fractions(min_value=F(1, 4), max_value=6, max_denominator=7)


@settings(max_examples=15, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(pos, pos, coord, coord)
def test_random_ellipse_axis_aligned(a, b, cx, cy):
    assume(a != b)
    a, b = max(a, b), min(a, b)
    g = grasp_function(PartSpec("ell", curves=ellipse_arcs(a, b, F(cx), F(cy), 1, 0)))
    # d = 2 sqrt(a^2 sin^2 + b^2 cos^2): minima at 0, 180; maxima at 90, 270
    assert [(p.kind, p.start, p.end, p.fixed) for p in g.pieces] == [
        ("step", HALF_PI, DOWN, PI), ("step", DOWN, HALF_PI, ZERO)]
    assert g.period()[0] == PI


@settings(max_examples=8, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(pos, pos, st.fractions(min_value=F(-2), max_value=F(2), max_denominator=4))
def test_random_rotated_ellipse(a, b, t):
    assume(a != b and t != 0)
    a, b = max(a, b), min(a, b)
    c, s = pythagorean(t)
    phi = Orientation(c, s)
    g = grasp_function(PartSpec("ell", curves=ellipse_arcs(a, b, 0, 0, c, s)))
    # drawn rotated by phi: Gamma is the axis-aligned one conjugated by the rotation
    fixed = {ZERO - phi, PI - phi}
    bounds = {HALF_PI - phi, DOWN - phi}
    assert set(g.fixed_points()) == fixed
    assert {p.start for p in g.pieces} == bounds
    assert all(p.kind == "step" for p in g.pieces)


# ----------------------------------------------------------- disks, pies

@settings(max_examples=10, deadline=None, derandomize=True, database=None)
@given(pos, coord, coord)
def test_random_disk_is_one_ramp(r, cx, cy):
    g = grasp_function(PartSpec("disk", curves=ellipse_arcs(r, r, F(cx), F(cy), 1, 0)))
    assert len(g.pieces) == 1 and g.pieces[0].kind == "ramp" and g.pieces[0].full
    assert g.period() == (None, 0.0)


@settings(max_examples=10, deadline=None, derandomize=True, database=None)
@given(st.fractions(min_value=F(1, 50), max_value=F(2, 5), max_denominator=60))
def test_random_pie_sector(t):
    # unit-circle arc u in [-t, t] plus the apex: half-angle alpha = 2 atan(t) < 45 deg
    # (t < sqrt2 - 1), so every arc point stays above the apex while the arc is on top.
    # Ramps [90 -+ alpha) and [270 -+ alpha), exactly as long as the arc; fixed points at the
    # flat sides' flushes; maxima at 0 and 180 (the mirror axis).  See test_grasp.test_pie_sector.
    arc = RationalArc.from_fractions([1, 0, -1], DEN, [0, 2], DEN, -t, t)
    g = grasp_function(PartSpec("pie", points=[(0, 0)], curves=[arc]))
    A = Orientation(*pythagorean(t))
    Ax, Ay = A.x, A.y
    expected = [
        ("step", ZERO, HALF_PI - A, A),
        ("ramp", HALF_PI - A, HALF_PI + A, None),
        ("step", HALF_PI + A, PI, Orientation(-Ax, Ay)),
        ("step", PI, DOWN - A, A.plus_pi()),
        ("ramp", DOWN - A, DOWN + A, None),
        ("step", DOWN + A, ZERO, -A),
    ]
    got = [(p.kind, p.start, p.end, p.fixed) for p in g.pieces]
    assert got == expected
    for r in g.ramps():
        assert r.end - r.start == A - (-A)


# ---------------------------------------- curved parts against mpmath d

def _poly_mul(p, q):
    r = [mpmath.mpf(0)] * (len(p) + len(q) - 1)
    for i, a in enumerate(p):
        for j, b in enumerate(q):
            r[i + j] += a * b
    return r


def _poly_sub(p, q):
    n = max(len(p), len(q))
    p, q = p + [0] * (n - len(p)), q + [0] * (n - len(q))
    return [a - b for a, b in zip(p, q)]


def _poly_der(p):
    return [k * p[k] for k in range(1, len(p))] or [mpmath.mpf(0)]


def _poly_val(p, t):
    acc = mpmath.mpf(0)
    for c in reversed(p):
        acc = acc * t + c
    return acc


def d_curved(spec, theta):
    """max - min of the heights x sin + y cos over the points and arcs of spec (60 digits):
    on an arc X/W, Y/W the height H/W is extreme at the ends or where H'W - HW' = 0."""
    s, c = mpmath.sin(theta), mpmath.cos(theta)
    hs = [mpq(x) * s + mpq(y) * c for x, y in spec.points]
    for arc in spec.curves:
        n = max(len(arc.X), len(arc.Y), len(arc.W))
        X, Y, W = ([mpmath.mpf(v) for v in p] + [mpmath.mpf(0)] * (n - len(p)) for p in (arc.X, arc.Y, arc.W))
        H = [x * s + y * c for x, y in zip(X, Y)]
        num = _poly_sub(_poly_mul(_poly_der(H), W), _poly_mul(H, _poly_der(W)))
        while len(num) > 1 and abs(num[-1]) < mpmath.mpf(10) ** -50:
            num.pop()
        t0, t1 = mpq(arc.t0), mpq(arc.t1)
        ts = [t0, t1]
        if len(num) > 1:
            for r in mpmath.polyroots(list(reversed(num)), maxsteps=300, extraprec=300):
                if abs(mpmath.im(r)) < mpmath.mpf(10) ** -30 and t0 <= mpmath.re(r) <= t1:
                    ts.append(mpmath.re(r))
        hs += [_poly_val(H, t) / _poly_val(W, t) for t in ts]
    return max(hs) - min(hs)


def check_against_d(spec, samples=10):
    """Steps descend to their fixed point, ramps have constant d, step boundaries that
    follow a step are local maxima of d."""
    g = grasp_function(spec)
    tol = mpmath.mpf(10) ** -35
    eps = mpmath.mpf(10) ** -20
    d = lambda th: d_curved(spec, th)  # noqa: E731
    ps = g.pieces
    if len(ps) == 1:
        d0 = d(0)
        for k in range(1, 6):
            assert abs(d(2 * mpmath.pi * k / 6) - d0) < tol
        return g
    for i, p in enumerate(ps):
        a, b = mp_angle(p.start), mp_angle(p.end)
        meas = (b - a) % (2 * mpmath.pi)
        if p.kind == "ramp":
            d0 = d(a)
            for k in range(1, samples):
                assert abs(d(a + meas * k / samples) - d0) < tol, ("d not constant on a ramp", p.start)
            continue
        f = mp_angle(p.fixed)
        df = d(f)
        # from either end, d does not increase on the way to the fixed point
        to_f = (f - a) % (2 * mpmath.pi)
        vals = [d(a + to_f * k / samples) for k in range(samples + 1)]
        assert all(v1 <= v0 + tol for v0, v1 in zip(vals, vals[1:])), ("not descending to the fixed point", p.start)
        from_f = (b - f) % (2 * mpmath.pi)
        vals = [d(b - eps - from_f * k / samples) for k in range(samples + 1)]
        assert all(v1 <= v0 + tol for v0, v1 in zip(vals, vals[1:])), ("not descending to the fixed point", p.end)
        # a boundary between two steps is a local maximum; the fixed point a local minimum
        if ps[i - 1].kind == "step":
            da = d(a)
            assert d(a - eps) < da + tol and d(a + eps) < da + tol, ("boundary not a local max", p.start)
        assert d(f - eps) > df - tol and d(f + eps) > df - tol
    return g


CURVED_SETTINGS = settings(max_examples=8, deadline=None, derandomize=True, database=None,
                           suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])


@CURVED_SETTINGS
@given(st.fractions(min_value=F(1, 6), max_value=F(5, 2), max_denominator=6))
def test_random_sector_against_d(t):
    arc = RationalArc.from_fractions([1, 0, -1], DEN, [0, 2], DEN, -t, t)
    check_against_d(PartSpec("pie", points=[(0, 0)], curves=[arc]))


@CURVED_SETTINGS
@given(pos, pos, st.tuples(coord, coord))
def test_random_egg_against_d(a, b, apex):
    # an ellipse and a point outside it (tangents from the point; a vertex-arc hull)
    assume(a != b)
    x, y = F(apex[0]), F(apex[1])
    assume(x * x / (a * a) + y * y / (b * b) > 1)
    g = check_against_d(PartSpec("egg", points=[(x, y)], curves=ellipse_arcs(a, b, 0, 0, 1, 0)))
    assert len(g.steps()) % 2 == 0


@CURVED_SETTINGS
@given(pos, pos, st.tuples(coord, coord))
def test_random_two_disks_against_d(r1, r2, centre):
    cx, cy = F(centre[0]), F(centre[1])
    dist2 = cx * cx + cy * cy
    spec = PartSpec("2disks", curves=ellipse_arcs(r1, r1, 0, 0, 1, 0) + ellipse_arcs(r2, r2, cx, cy, 1, 0))
    g = check_against_d(spec)
    if dist2 <= (r1 - r2) ** 2:
        # one disk inside the other (possibly touching it): the hull is the big disk
        assert len(g.pieces) == 1 and g.pieces[0].kind == "ramp"
    elif r1 != r2:
        # both jaws on the bigger disk while the upper normal is within asin((r_big - r_small)/dist)
        # of the perpendicular to the centres: two ramps
        assert len(g.ramps()) == 2
    else:
        # equal radii: d = 2r + |projection of the centre offset|: no ramp, a step per half turn
        assert len(g.ramps()) == 0 and len(g.steps()) == 2
