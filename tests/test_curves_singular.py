"""Curves with cusps and with inflections at irrational parameters.

The hull of such a curve is made of convex pieces of it, cut at exact
(rational or real algebraic) parameters, the cusps that are extreme (vertices
whose normal cone spans the gap between the one-sided tangents) and straight
segments (bitangents, tangents from an end-point, chords).  The expectations
are derived by hand (docstrings) or checked against an mpmath oracle of the
RAW curve written here: the support function of a curve is the maximum of
``c(t) . n`` over its end-points and the roots of ``c'(t) . n`` (a cusp is a
root for every n), which shares nothing with the library's pieces, envelope
or events.
"""
from __future__ import annotations

from fractions import Fraction as F

import mpmath
import pytest
import sympy as sp
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from exactgrasp import Orientation, Real, convex_hull, grasp_function
from exactgrasp.mechanics.crosscheck import mp_diameter
from exactgrasp.parts.arcs import convex_pieces
from exactgrasp.parts.loader import part_from_dict
from exactgrasp.parts.model import PartSpec, RationalArc

from support import assert_one_line_error, run

SETTINGS = settings(max_examples=8, deadline=None, derandomize=True, database=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])

CUSP = {"curves": [{"x": "t**3", "y": "t**2", "t": [-1, 1]}]}
CUSP_HALF = {"curves": [{"x": "t**3", "y": "t**2", "t": [0, 1]}]}
QUARTIC = {"curves": [{"x": "t", "y": "t**4 - t**2", "t": [-2, 2]}]}
EGG = {"curves": [{"x": "(1-t**2)/(1+t**2)", "y": "3*t/(1+t**2) + t**3/5", "t": [-1, 1]}]}
# T = (t^2 - 2) (1, t): cusps at t = +-sqrt(2), the point (-4 sqrt(2)/3, -1)
CUSP_SQRT2 = {"curves": [{"x": "t**3/3 - 2*t", "y": "t**4/4 - t**2", "t": [-1, 2]}]}
# (u^3, u^2) with u = t^2 - 2: a cusp at the irrational t = sqrt(2), at the rational point (0, 0)
CUSP_SQRT2_RATIONAL_POINT = {"curves": [{"x": "(t**2-2)**3", "y": "(t**2-2)**2", "t": [1, 2]}]}

S2 = Real.sqrt(2)


def hull_of(d):
    return convex_hull(part_from_dict(d))


def vertex_set(h):
    return {tuple(p) for p in h.vertices()}


def polygon_grasp(verts):
    return grasp_function(convex_hull(PartSpec("polygon", points=tuple(verts))))


def same_grasp(g1, g2):
    assert len(g1.pieces) == len(g2.pieces)
    for p, q in zip(g1.pieces, g2.pieces):
        assert p.kind == q.kind and p.start == q.start and p.end == q.end
        assert (p.fixed is None) == (q.fixed is None)
        if p.fixed is not None:
            assert p.fixed == q.fixed


# --------------------------------------------------------------- the oracle

def _coeffs(arc, which):
    return [int(c) for c in getattr(arc, which)]


def _mp(c):
    """An exact input coordinate as an mpf (an algebraic one from a 300-bit ball)."""
    if isinstance(c, Real) and not c.is_rational():
        return mpmath.mpf(c._ball(300).mid().str(100, radius=False))
    q = F(c.to_fraction() if isinstance(c, Real) else c)
    return mpmath.mpf(q.numerator) / q.denominator


def raw_diameter(spec, dps=50):
    """d(theta) of the convex hull of the raw curves and points of a spec,
    in mpmath: support h(n) = max c(t).n over t0, t1 and the real roots of
    (X'W - XW') nx + (Y'W - YW') ny on [t0, t1]."""
    mpmath.mp.dps = dps
    curves = []
    for arc in spec.curves:
        t = sp.Symbol("t")
        X = sum(c * t ** k for k, c in enumerate(arc.X))
        Y = sum(c * t ** k for k, c in enumerate(arc.Y))
        W = sum(c * t ** k for k, c in enumerate(arc.W))
        Tx = sp.Poly(sp.expand(sp.diff(X, t) * W - X * sp.diff(W, t)), t).all_coeffs()
        Ty = sp.Poly(sp.expand(sp.diff(Y, t) * W - Y * sp.diff(W, t)), t).all_coeffs()
        n = max(len(Tx), len(Ty))
        Tx = [0] * (n - len(Tx)) + [int(c) for c in Tx]
        Ty = [0] * (n - len(Ty)) + [int(c) for c in Ty]
        curves.append((arc, Tx, Ty, mpmath.mpf(arc.t0.numerator) / arc.t0.denominator,
                       mpmath.mpf(arc.t1.numerator) / arc.t1.denominator))
    pts = [(_mp(p[0]), _mp(p[1])) for p in spec.points]

    def at(arc, t):
        w = mpmath.polyval(_coeffs(arc, "W")[::-1], t)
        return mpmath.polyval(_coeffs(arc, "X")[::-1], t) / w, mpmath.polyval(_coeffs(arc, "Y")[::-1], t) / w

    def support(nx, ny):
        best = None
        for x, y in pts:
            v = x * nx + y * ny
            best = v if best is None or v > best else best
        for arc, Tx, Ty, t0, t1 in curves:
            ts = [t0, t1]
            c = [a * nx + b * ny for a, b in zip(Tx, Ty)]
            while len(c) > 1 and abs(c[0]) < mpmath.mpf(10) ** (-dps + 5):
                c = c[1:]
            if len(c) > 1:
                for z in mpmath.polyroots(c, maxsteps=400, extraprec=400):
                    if abs(mpmath.im(z)) < mpmath.mpf(10) ** (-dps // 3) and t0 <= mpmath.re(z) <= t1:
                        ts.append(mpmath.re(z))
            for t in ts:
                x, y = at(arc, t)
                v = x * nx + y * ny
                best = v if best is None or v > best else best
        return best

    def d(theta):
        s, c = mpmath.sin(theta), mpmath.cos(theta)
        return support(s, c) + support(-s, -c)
    return d


def deg(theta_deg):
    q = F(theta_deg)
    return mpmath.mpf(q.numerator) / q.denominator * mpmath.pi / 180


def assert_hull_matches_raw(spec, h, n=72):
    """The hull's support envelope has the diameter function of the raw part."""
    raw, mine = raw_diameter(spec), mp_diameter(h)
    for k in range(n):
        th = deg(F(360 * k, n) + F(1, 7))
        assert abs(raw(th) - mine(th)) < mpmath.mpf(10) ** -35, (k, raw(th), mine(th))


def assert_grasp_matches_raw(spec, g, samples=6):
    """On each step d decreases from its start to its fixed point and
    increases from there to its end (sampled with the raw oracle)."""
    d = raw_diameter(spec)
    for p in g.steps():
        a, f = p.start.radians(), p.fixed.radians()
        b = p.end.radians()
        if b <= a:
            b += 2 * mpmath.pi
        if f < a:
            f += 2 * mpmath.pi
        a, f, b = mpmath.mpf(a), mpmath.mpf(f), mpmath.mpf(b)
        for lo, hi, sign in ((a, f, -1), (f, b, 1)):
            if hi - lo < mpmath.mpf(10) ** -6:
                continue
            xs = [lo + (hi - lo) * (k + mpmath.mpf(1) / 3) / samples for k in range(samples)]
            vs = [d(x) for x in xs]
            for u, v in zip(vs, vs[1:]):
                assert sign * (v - u) > -mpmath.mpf(10) ** -30, (p, sign, u, v)


# --------------------------------------------------------------- cusps

def test_cusp_on_full_range_is_the_triangle():
    """y = |x|^(2/3) >= |x| on [-1, 1]: the curve lies in the triangle
    (-1, 1), (0, 0), (1, 1), whose corners are on it; the cusp is the
    bottom vertex.  Its grasp function is the triangle's, exactly."""
    h = hull_of(CUSP)
    assert vertex_set(h) == {(-1, 1), (0, 0), (1, 1)}
    assert not h.arcs()
    same_grasp(grasp_function(h), polygon_grasp([(-1, 1), (0, 0), (1, 1)]))


def test_cusp_at_an_end_is_a_vertex_next_to_an_arc():
    """(t^3, t^2) on [0, 1] is concave above its chord y = x: the hull is the
    arc and the chord.  At the cusp (0, 0) the arc leaves vertically, so its
    outward normal there is (-1, 0) (theta = atan2(-1, 0)); the chord's
    outward normal is (1, -1) (theta = atan2(1, -1)); the arc's normal at
    (1, 1) is (-2, 3) (tangent (3, 2)).  The cusp vertex holds
    [atan2(1, -1), atan2(-1, 0)), the arc [atan2(-1, 0), atan2(-2, 3)),
    the vertex (1, 1) the rest."""
    h = hull_of(CUSP_HALF)
    got = [(p.feature.point if not p.is_arc else "arc", p.start, p.end) for p in h.pieces]
    want = [((0, 0), Orientation(-1, 1), Orientation(0, -1)),
            ("arc", Orientation(0, -1), Orientation(3, -2)),
            ((1, 1), Orientation(3, -2), Orientation(-1, 1))]
    k = [g[0] for g in got].index((0, 0))
    assert got[k:] + got[:k] == want
    arc = h.arcs()[0]
    assert {arc.t_start, arc.t_end} == {0, 1}
    g = grasp_function(h)
    # the chord flush with a jaw (theta = 135 and 315 deg) are the stable orientations
    assert sorted(str(p.fixed) for p in g.steps()) == sorted([str(Orientation(-1, 1)), str(Orientation(1, -1))])
    assert_hull_matches_raw(part_from_dict(CUSP_HALF), h)
    assert_grasp_matches_raw(part_from_dict(CUSP_HALF), g)


def test_convex_pieces_split_at_the_cusp_with_one_sided_tangents():
    """T = (3t^2, 2t) = t (3t, 2): the pieces end at t = 0 and the
    direction there is the one-sided limit of T/|T|: (0, -1) from the left,
    (0, 1) from the right."""
    arc = part_from_dict(CUSP).curves[0]
    pieces, pts = convex_pieces(arc)
    assert (0, 0) in [tuple(p) for p in pts]
    left = [g for g in pieces if g.tb == 0]
    right = [g for g in pieces if g.ta == 0]
    assert len(left) == 1 and len(right) == 1
    assert (left[0].Tx(0), left[0].Ty(0)) == (0, -2)
    assert (right[0].Tx(0), right[0].Ty(0)) == (0, 2)


def test_cusp_at_sqrt2_with_an_algebraic_cusp_point():
    """x = t^3/3 - 2t, y = t^4/4 - t^2: T = (t^2 - 2)(1, t), so the cusp is
    at t = sqrt(2), at (-4 sqrt(2)/3, -1).  On [-1, 2]: at t = -1 the point
    (5/3, -3/4), at t = 2 the point (-4/3, 0).  The branch t in [-1, 0] is
    convex and on the hull (its tangent at t = 0 is horizontal, flush with
    the chord from (0, 0) to (-4/3, 0), so (0, 0) is no vertex); the branches
    next to the cusp curve inwards, so the cusp is joined to (-4/3, 0) and
    to (5/3, -3/4) by segments."""
    spec = part_from_dict(CUSP_SQRT2)
    h = convex_hull(spec)
    assert vertex_set(h) == {(F(-4, 3), 0), (-4 * S2 / 3, -1), (F(5, 3), F(-3, 4))}
    (arc,) = h.arcs()
    assert {arc.t_start, arc.t_end} == {-1, 0}
    g = grasp_function(h)
    assert_hull_matches_raw(spec, h)
    assert_grasp_matches_raw(spec, g)


def test_cusp_at_sqrt2_range_without_arcs_is_a_triangle_with_sqrt_vertex():
    """On [0, 2] both branches curve inwards: the triangle (0, 0),
    (-4 sqrt(2)/3, -1), (-4/3, 0); its grasp function is the polygon's."""
    d = {"curves": [{"x": "t**3/3 - 2*t", "y": "t**4/4 - t**2", "t": [0, 2]}]}
    h = hull_of(d)
    verts = [(0, 0), (-4 * S2 / 3, -1), (F(-4, 3), 0)]
    assert vertex_set(h) == set(verts) and not h.arcs()
    same_grasp(grasp_function(h), polygon_grasp(verts))


def test_cusp_at_irrational_parameter_rational_point():
    """(u^3, u^2), u = t^2 - 2 in [-1, 2] for t in [1, 2]: the cusp at
    t = sqrt(2) is the origin; as for (t^3, t^2) the curve lies in the
    triangle (-1, 1), (0, 0), (8, 4) (x^(2/3) >= x/2 on [0, 8])."""
    h = hull_of(CUSP_SQRT2_RATIONAL_POINT)
    verts = [(-1, 1), (0, 0), (8, 4)]
    assert vertex_set(h) == set(verts) and not h.arcs()
    same_grasp(grasp_function(h), polygon_grasp(verts))


def test_ramphoid_cusp():
    """(t^2, t^4 + t^5): T = t (2, 4t^2 + 5t^3), both branches leave the cusp
    along +x, y = x^2 -+ x^(5/2); checked against the raw oracle."""
    spec = part_from_dict({"curves": [{"x": "t**2", "y": "t**4 + t**5", "t": ["-1/2", "1/2"]}]})
    h = convex_hull(spec)
    assert (0, 0) in vertex_set(h)
    assert_hull_matches_raw(spec, h)
    assert_grasp_matches_raw(spec, grasp_function(h))


# --------------------------------------------------------------- inflections at irrational parameters

def test_quartic_hull_bitangent_and_chord():
    """y = t^4 - t^2 on [-2, 2]: y'' = 12 t^2 - 2 changes sign at
    +-1/sqrt(6).  The lower hull is the convex envelope of the graph: the
    graph for |t| >= 1/sqrt(2) and the bitangent y = -1/4 touching at
    t = +-1/sqrt(2) (y' = 4t^3 - 2t = 0 there, y = 1/4 - 1/2); the top is the
    chord y = 12 between (-2, 12) and (2, 12)."""
    h = hull_of(QUARTIC)
    assert vertex_set(h) == {(-2, 12), (2, 12)}
    ranges = sorted(tuple(sorted((p.t_start, p.t_end))) for p in h.arcs())
    ends = sorted({t for r in ranges for t in r})
    assert ends[0] == -2 and ends[-1] == 2
    assert -S2 / 2 in ends and S2 / 2 in ends
    # the arcs cover exactly [-2, -1/sqrt 2] and [1/sqrt 2, 2]
    covered = sum((b - a for a, b in ranges), Real(0))
    assert covered == 4 - S2
    # the bitangent: both ends at height -1/4, the flush orientation 0 (upper jaw: theta = pi)
    flat = [p for p in h.pieces if p.start == Orientation(-1, 0) or p.end == Orientation(-1, 0)]
    assert {tuple(p.feature.point(p.t_start if p.start == Orientation(-1, 0) else p.t_end)) for p in flat} \
        == {(-S2 / 2, F(-1, 4)), (S2 / 2, F(-1, 4))}
    assert_hull_matches_raw(part_from_dict(QUARTIC), h)


def test_quartic_grasp_breakpoints():
    """The steps of y = t^4 - t^2 on [-2, 2].  d' = 0 where p - q is along
    the normal: with p the vertex (2, 12) on the upper jaw and q = (t, y(t))
    on the left arc, the normal line at q passes through p when
    (p - q) . (1, y'(t)) = 0:  f(t) = -4 t^7 + 6 t^5 + 46 t^3 - 25 t + 2 = 0
    (by hand: 2 - t + (12 - t^4 + t^2)(4 t^3 - 2 t)).  Its roots on the
    left arc [-2, -1/sqrt 2] are t1 in (-2, -1.99) (a local minimum: the
    fixed point at about 87.94 deg) and t2 in (-0.76, -0.75) (a local
    maximum: a step boundary at about 12.69 deg), at theta = atan2(2 - t,
    12 - y(t)).  theta = 0 and 180 deg (both edges flush) are fixed points,
    90 deg (the two top vertices vertical) a boundary; the rest by the
    mirror x -> -x (theta -> 180 deg - theta)."""
    g = grasp_function(hull_of(QUARTIC))
    f = [2, -25, 0, 46, 0, 6, 0, -4]
    t1 = Real.root(f, F(-2), F(-199, 100))
    t2 = Real.root(f, F(-76, 100), F(-75, 100))

    def theta(t):
        return Orientation(12 - (t ** 4 - t ** 2), 2 - t)  # n = (sin, cos) along p - q

    def mirror(o):
        return Orientation(-o.x, o.y)

    fixed1, bound1 = theta(t1), theta(t2)
    assert [p.kind for p in g.pieces] == ["step"] * 6
    starts = [p.start for p in g.pieces]
    fixeds = [p.fixed for p in g.pieces]
    want_starts = [bound1, Orientation(0, 1), mirror(bound1),
                   bound1.plus_pi(), Orientation(0, -1), mirror(bound1).plus_pi()]
    want_fixed = [fixed1, mirror(fixed1), Orientation(-1, 0),
                  fixed1.plus_pi(), mirror(fixed1).plus_pi(), Orientation(1, 0)]
    k = starts.index(bound1)
    assert starts[k:] + starts[:k] == want_starts
    assert fixeds[k:] + fixeds[:k] == want_fixed
    assert abs(fixed1.degrees() - 87.9371639475) < 1e-9


def test_egg_hull():
    """x = (1-t^2)/(1+t^2), y = 3t/(1+t^2) + t^3/5 on [-1, 1] runs from
    (0, -17/10) through (1, 0) to (0, 17/10).  Its curvature changes sign at
    irrational parameters near the ends, so the hull is: the chord x = 0,
    the tangents from the end-points to the curve, and the convex arc
    between the two tangency parameters.  The tangency parameter t_b is a
    root of the numerator of cross(c(t) - (0, 17/10), c'(t)) (derived here
    with sympy) and lies between 0 and the inflection."""
    spec = part_from_dict(EGG)
    h = convex_hull(spec)
    assert vertex_set(h) == {(0, F(-17, 10)), (0, F(17, 10))}
    ts = sorted({t for p in h.arcs() for t in (p.t_start, p.t_end)})
    assert len(ts) == 3 and ts[1] == 0
    ta, tb = ts[0], ts[2]
    t = sp.Symbol("t")
    x = (1 - t ** 2) / (1 + t ** 2)
    y = 3 * t / (1 + t ** 2) + t ** 3 / 5
    for tt, py in ((tb, sp.Rational(17, 10)), (ta, sp.Rational(-17, 10))):
        num = sp.numer(sp.together(x * sp.diff(y, t) - (y - py) * sp.diff(x, t)))
        fz = [int(c) for c in reversed(sp.Poly(sp.expand(num), t).all_coeffs())]
        from exactgrasp.algebra import poly as P
        assert tt.minimal_polynomial is not None
        assert (P.poly_from_fractions(fz) % tt.minimal_polynomial).is_zero()
    # the inflection (a sign change of the curvature numerator) lies beyond t_b
    k = sp.numer(sp.together(sp.diff(x, t) * sp.diff(y, t, 2) - sp.diff(y, t) * sp.diff(x, t, 2)))
    kp = [int(c) for c in reversed(sp.Poly(sp.expand(k), t).all_coeffs())]
    from exactgrasp.algebra import poly as P
    infl = [r for r in Real.roots(P.poly_from_fractions(kp)) if 0 < r < 1]
    assert len(infl) == 1 and tb < infl[0]
    assert -infl[0] < ta  # by the symmetry t -> -t, (x, y) -> (x, -y)
    assert_hull_matches_raw(spec, h)
    assert_grasp_matches_raw(spec, grasp_function(h))


# --------------------------------------------------------------- a seeded asymmetric family

coef = st.fractions(min_value=-3, max_value=3, max_denominator=4)


@SETTINGS
@given(a=coef, b=coef, c=coef, lo=st.fractions(min_value=-2, max_value=-F(1, 2), max_denominator=4),
       hi=st.fractions(min_value=F(1, 2), max_value=2, max_denominator=4))
def test_random_quartic_graphs_against_the_oracle(a, b, c, lo, hi):
    """y = t^4 + a t^3 + b t^2 + c t on [lo, hi] (inflections where
    12 t^2 + 6 a t + 2 b = 0, generically irrational) with the point (0, 5):
    the hull and the grasp function against the raw 50-digit oracle."""
    arc = RationalArc.from_fractions([0, 1], [1], [0, c, b, a, 1], [1], lo, hi)
    spec = PartSpec("quartic", points=((0, 5),), curves=(arc,))
    h = convex_hull(spec)
    assert_hull_matches_raw(spec, h, n=36)
    assert_grasp_matches_raw(spec, grasp_function(h), samples=4)


@SETTINGS
@given(r=st.fractions(min_value=-1, max_value=1, max_denominator=3), k=st.sampled_from([2, 3, 5]),
       p=st.fractions(min_value=-2, max_value=2, max_denominator=3), q=st.fractions(min_value=-2, max_value=2, max_denominator=3))
def test_random_cusps_against_the_oracle(r, k, p, q):
    """Curves with T = (t - r)(t^2 - k) (1 + p t, t + q) (cusps at the rational
    r and at +-sqrt(k), both on [-3, 3]): the hull and the grasp function
    against the raw oracle.  (p q = 1 makes the two factors proportional: a
    straight segment, refused as degenerate.)"""
    assume(p * q != 1)
    t = sp.Symbol("t")
    g = (t - sp.Rational(r.numerator, r.denominator)) * (t ** 2 - k)
    xs = sp.integrate(sp.expand(g * (1 + sp.Rational(p.numerator, p.denominator) * t)), t)
    ys = sp.integrate(sp.expand(g * (t + sp.Rational(q.numerator, q.denominator))), t)
    xc = [F(str(c)) for c in reversed(sp.Poly(xs, t).all_coeffs())]
    yc = [F(str(c)) for c in reversed(sp.Poly(ys, t).all_coeffs())]
    arc = RationalArc.from_fractions(xc, [1], yc, [1], -3, 3)
    spec = PartSpec("cusps", curves=(arc,))
    h = convex_hull(spec)
    assert_hull_matches_raw(spec, h, n=36)
    assert_grasp_matches_raw(spec, grasp_function(h), samples=4)


@SETTINGS
@given(r=st.fractions(min_value=-1, max_value=1, max_denominator=3),
       a=st.fractions(min_value=F(1, 2), max_value=3, max_denominator=4),
       b=st.fractions(min_value=-2, max_value=2, max_denominator=4).filter(lambda b: b != 0),
       h1=st.fractions(min_value=F(1, 4), max_value=1, max_denominator=4),
       h2=st.fractions(min_value=F(1, 4), max_value=1, max_denominator=4))
def test_random_ramphoid_cusps_against_the_oracle(r, a, b, h1, h2):
    """x = u^2, y = a u^4 + b u^5 with u = t - r on [r - h1, r + h2]:
    a ramphoid cusp at the rational t = r, whose outer branch is on the hull
    next to the cusp vertex; the hull's cusp vertex is the point (0, 0)."""
    t = sp.Symbol("t")
    u = t - sp.Rational(r.numerator, r.denominator)
    xs = sp.expand(u ** 2)
    ys = sp.expand(sp.Rational(a.numerator, a.denominator) * u ** 4 + sp.Rational(b.numerator, b.denominator) * u ** 5)
    xc = [F(str(c)) for c in reversed(sp.Poly(xs, t).all_coeffs())]
    yc = [F(str(c)) for c in reversed(sp.Poly(ys, t).all_coeffs())]
    arc = RationalArc.from_fractions(xc, [1], yc, [1], r - h1, r + h2)
    spec = PartSpec("ramphoid", curves=(arc,))
    h = convex_hull(spec)
    assert (0, 0) in vertex_set(h)
    assert any(p.is_arc and r in (p.t_start, p.t_end) for p in h.pieces)
    assert_hull_matches_raw(spec, h, n=36)
    assert_grasp_matches_raw(spec, grasp_function(h), samples=4)


# --------------------------------------------------------------- the command line

@pytest.mark.parametrize("part", [CUSP, CUSP_HALF, QUARTIC, EGG, CUSP_SQRT2_RATIONAL_POINT, CUSP_SQRT2],
                         ids=["cusp", "cusp-half", "quartic", "egg", "cusp-sqrt2-rational-point", "cusp-sqrt2"])
def test_cli_commands_do_not_crash(tmp_path, capsys, part):
    """grasp (table and JSON), frictional, show and bounds finish without an
    internal error.  ``bounds`` needs rational vertices on a part with
    curves: for the cusp at (-4 sqrt(2)/3, -1) it refuses in one line."""
    import json
    path = tmp_path / "part.json"
    path.write_text(json.dumps(part))
    for argv in (["grasp", str(path)], ["grasp", str(path), "--json"],
                 ["frictional", str(path), "--mu", "1/4"], ["show", str(path)], ["bounds", str(path)]):
        code, out, err = run(capsys, *argv)
        assert code == 0, (argv, err)
        assert out


def test_bounds_with_an_irrational_cusp_vertex():
    """The cusp at (-4 sqrt(2)/3, -1) is a vertex of irrational coordinates
    next to the curve's pieces (mechanics/curve_friction.py): mu_disk is
    exact, F is the whole circle just above it and not just below."""
    from exactgrasp.mechanics import frictional_orientations, theorem3_bounds
    from exactgrasp.numbers import as_real, rational_between
    from exactgrasp.parts.loader import part_from_dict
    h = convex_hull(part_from_dict(CUSP_SQRT2))
    md = as_real(theorem3_bounds(h).mu_disk)
    assert md.degree == 2  # in Q(sqrt(2)), as the cusp
    assert frictional_orientations(h, rational_between(md, md + F(1, 10 ** 8))).full
    assert not frictional_orientations(h, rational_between(md - F(1, 10 ** 8), md)).full


def test_irrational_point_with_a_curve():
    """The half disk x = (1-t^2)/(1+t^2), y = 2t/(1+t^2), t in [-1, 1], with
    the point (sqrt(2), 0): the two tangents from the point touch the circle
    at 45 degrees, (1/sqrt 2, +-1/sqrt 2), i.e. at t = +-tan(pi/8) =
    +-(sqrt(2) - 1); the half circle from there to its ends (0, +-1) and
    the chord x = 0 close the hull."""
    arc = RationalArc.from_fractions([1, 0, -1], [1, 0, 1], [0, 2], [1, 0, 1], -1, 1)
    spec = PartSpec("drop", points=((S2, 0),), curves=(arc,))
    h = convex_hull(spec)
    assert vertex_set(h) == {(S2, 0), (0, 1), (0, -1)}
    ts = {t for p in h.arcs() for t in (p.t_start, p.t_end)}
    assert S2 - 1 in ts and 1 - S2 in ts and -1 in ts and 1 in ts
    assert_hull_matches_raw(spec, h)
    assert_grasp_matches_raw(spec, grasp_function(h))


# --------------------------------------------------------------- speed on generic rational arcs

def test_envelope_breakpoints_are_shared_objects():
    """Consecutive envelope pieces share their breakpoint object, so the
    events' ``start == piece.start`` tests are identity tests."""
    for d in (QUARTIC, EGG, CUSP_SQRT2):
        ps = hull_of(d).pieces
        assert all(p.end is q.start for p, q in zip(ps, ps[1:] + ps[:1]))


def test_degree_four_rational_arc_is_fast():
    """x = (2 - 4/3 t + 4/3 t^2 - 1/2 t^3)/(1 + t^2/2), y = (-1 + 2t + t^2 +
    5/2 t^3 - t^4)/(1 + t^2/2) on [-3/4, 1]: event boundaries at algebraic
    orientations whose direction eliminant has conjugate roots on the piece.
    This took about 1.4 s of CPU (exact comparisons of algebraic
    orientations); the ball filter on the candidates and the shared
    breakpoints make it about 0.04 s (budget: 0.5 s CPU)."""
    import time
    arc = RationalArc.from_fractions([2, F(-4, 3), F(4, 3), F(-1, 2)], [1, 0, F(1, 2)],
                                     [-1, 2, 1, F(5, 2), -1], [1, 0, F(1, 2)], F(-3, 4), 1)
    spec = PartSpec("quartic-arc", curves=(arc,))
    t = time.process_time()
    h = convex_hull(spec)
    g = grasp_function(h)
    assert time.process_time() - t < 0.5
    assert_hull_matches_raw(spec, h, n=36)
    assert_grasp_matches_raw(spec, g, samples=4)
