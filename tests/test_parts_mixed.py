"""Parts that mix circular "arcs", rational "curves" and straight edges
(parts/hull.py: circles inserted first, then curve pieces through
branch.CirclePartner; mechanics/diameter.py: a circle facing a curve has the
slope d' of its centre against the curve).

Checked against (1) hand-derived grasp functions, (2) the same part with each
circle written as a rational curve -- a circle with rational centre and
radius IS one, ``x = cx + r (1 - t^2)/(1 + t^2), y = cy + r 2t/(1 + t^2)`` --
which must give the very same breakpoints and fixed points, exactly, and (3)
a 50-digit mpmath oracle of d computed from the raw part-file data (points,
curves, circles), independent of the hull, events and eliminations, plus the
library's own mpmath oracle mechanics.crosscheck.mp_diameter, which now reads
circles.
"""
from __future__ import annotations

import json
import random
from fractions import Fraction as F

import mpmath
import pytest

from exactgrasp.mechanics.crosscheck import mp_diameter
from exactgrasp.mechanics.diameter import contact_events
from exactgrasp.mechanics.grasp import grasp_function
from exactgrasp.numbers import Orientation, Real
from exactgrasp.parts.circles import CircleArc
from exactgrasp.parts.hull import convex_hull
from exactgrasp.parts.loader import part_from_dict
from exactgrasp.parts.arcs import ArcGeom

mpmath.mp.dps = 50


# ------------------------------------------------------------ part makers

def _rot_expr(k, x, y):
    for _ in range(k):
        x, y = f"-({y})", x
    return x, y


def _rot(k, p):
    x, y = p
    for _ in range(k):
        x, y = -y, x
    return x, y


def circle_pair(c, r, u0, u1, k):
    """The arc of the circle about c, radius r, from angle 2 atan(u0) to
    2 atan(u1) turned by k quarter turns: as an "arcs" item and as a
    rational "curves" item (the same point set)."""
    def on(u):
        p = _rot(k, (r * (1 - u * u) / (1 + u * u), r * 2 * u / (1 + u * u)))
        return [str(c[0] + p[0]), str(c[1] + p[1])]
    arc = {"center": [str(c[0]), str(c[1])], "from": on(u0), "to": on(u1)}
    x, y = _rot_expr(k, f"{r}*(1-t**2)/(1+t**2)", f"2*{r}*t/(1+t**2)")
    curve = {"x": f"{c[0]} + {x}", "y": f"{c[1]} + {y}", "t": [str(u0), str(u1)]}
    return arc, curve


def random_mixed(seed):
    """A seeded random part: a quarter ellipse (rational curve), one to three
    circular arcs with rational centre and radius, some points; and its
    twin with every circle written as a rational curve."""
    R = random.Random(seed)

    def q(a, b, d=8):
        return F(R.randint(a * d, b * d), d)
    a, b = q(1, 4), q(1, 4)
    cx, cy = q(-2, 2), q(-2, 2)
    x, y = _rot_expr(R.randrange(4), f"{a}*(1-t**2)/(1+t**2)", f"2*{b}*t/(1+t**2)")
    ell = {"x": f"{cx} + {x}", "y": f"{cy} + {y}", "t": [0, 1]}
    arcs, curves = [], []
    for _ in range(R.randint(1, 3)):
        u0, u1 = sorted((q(-1, 1, 4), q(-1, 1, 4)))
        if u0 == u1 or (u0, u1) == (-1, 1):  # no empty arc, no half circle
            continue
        arc, curve = circle_pair((q(-3, 3), q(-3, 3)), q(1, 3, 4), u0, u1, R.randrange(4))
        arcs.append(arc)
        curves.append(curve)
    pts = [[str(q(-4, 4)), str(q(-4, 4))] for _ in range(R.randint(0, 3))]
    mixed = {"name": f"mixed{seed}", "curves": [ell], "arcs": arcs, "points": pts}
    twin = {"name": f"twin{seed}", "curves": [ell] + curves, "points": pts}
    return mixed, twin


def _fix_pairs(mixed, twin):
    if not mixed["arcs"]:  # keep at least one circle (the seeded draw may give none)
        arc, curve = circle_pair((F(1, 3), F(-5, 2)), F(3, 2), F(-1, 2), F(3, 4), 3)
        mixed["arcs"].append(arc)
        twin["curves"].append(curve)
    return mixed, twin


# ------------------------------------------------------------ raw oracle

def _mpq(s):
    q = F(s)
    return mpmath.mpf(q.numerator) / q.denominator


def raw_diameter(spec):
    """d(theta) from the raw spec in mpmath: support over the points, over
    each rational curve (its end-points and the roots of T.n) and over each
    circular arc (its end-points, and C + r n when n lies between them)."""
    pts = [tuple(_mpexact(c) for c in p) for p in spec.points]
    curves = []
    for arc in spec.curves:
        X, Y, W = ([int(c) for c in getattr(arc, k)] for k in ("X", "Y", "W"))
        curves.append((X, Y, W, _mpq(arc.t0), _mpq(arc.t1)))
    circles = []
    for a in spec.arcs:
        c = tuple(_mpexact(v) for v in a.center)
        f = tuple(_mpexact(v) - cc for v, cc in zip(a.frm, c))
        t = tuple(_mpexact(v) - cc for v, cc in zip(a.to, c))
        circles.append((c, mpmath.sqrt(f[0] ** 2 + f[1] ** 2), f, t))

    def ev(c, t):
        acc = mpmath.mpf(0)
        for v in reversed(c):
            acc = acc * t + v
        return acc

    def at(X, Y, W, t):
        w = ev(W, t)
        return ev(X, t) / w, ev(Y, t) / w

    def support(nx, ny):
        vals = [x * nx + y * ny for x, y in pts]
        for X, Y, W, t0, t1 in curves:
            ts = [t0, t1]
            # T(t) . n = 0 with T = (X'W - XW', Y'W - YW'), by sampling and bisection
            g = lambda t: (mpmath.diff(lambda s: at(X, Y, W, s)[0], t) * nx  # noqa: E731
                           + mpmath.diff(lambda s: at(X, Y, W, s)[1], t) * ny)
            K = 64
            xs = [t0 + (t1 - t0) * i / K for i in range(K + 1)]
            gs = [g(x) for x in xs]
            for (u, gu), (v, gv) in zip(zip(xs, gs), zip(xs[1:], gs[1:])):
                if gu * gv < 0:
                    ts.append(mpmath.findroot(g, (u, v), solver="anderson"))
            vals += [at(X, Y, W, t)[0] * nx + at(X, Y, W, t)[1] * ny for t in ts]
        for (cx, cy), r, (fx, fy), (tx, ty) in circles:
            vals += [(cx + fx) * nx + (cy + fy) * ny, (cx + tx) * nx + (cy + ty) * ny]
            if fx * ny - fy * nx >= 0 and nx * ty - ny * tx >= 0:
                vals.append(cx * nx + cy * ny + r)
        return max(vals)

    def d(theta):
        s, c = mpmath.sin(theta), mpmath.cos(theta)
        return support(s, c) + support(-s, -c)
    return d


def _rad(o: Orientation):
    """An exact orientation as a 50-digit angle."""
    return mpmath.atan2(_mpexact(o.y), _mpexact(o.x))


def _mpexact(v):
    if isinstance(v, Real) and not v.is_rational():
        return mpmath.mpf(v._ball(300).mid().str(100, radius=False))
    return _mpq(str(v.to_fraction() if isinstance(v, Real) else v))


def assert_grasp_matches_oracle(spec, g, d, eps=mpmath.mpf(10) ** -12):
    """Every step end is a strict local maximum of the oracle's d and every
    fixed point a strict local minimum (at +- eps); on each step d decreases
    to the fixed point and increases after it (sampled); ramps have d
    constant (50 digits)."""
    for p in g.pieces:
        if p.kind == "ramp":
            a = _rad(p.start)
            b = _rad(p.end)
            if b <= a:
                b += 2 * mpmath.pi
            vs = [d(a + (b - a) * k / 7) for k in range(1, 7)]
            assert max(vs) - min(vs) < mpmath.mpf(10) ** -40
            continue
        e = _rad(p.end)
        assert d(e - eps) < d(e) and d(e + eps) < d(e), ("step end not a local max", p)
        f = _rad(p.fixed)
        assert d(f - eps) > d(f) and d(f + eps) > d(f), ("fixed point not a local min", p)
        a, b = _rad(p.start), e
        if b <= a:
            b += 2 * mpmath.pi
        while f < a:
            f += 2 * mpmath.pi
        for lo, hi, sgn in ((a, f, -1), (f, b, 1)):
            if hi - lo < mpmath.mpf(10) ** -6:
                continue
            xs = [lo + (hi - lo) * (k + mpmath.mpf(1) / 3) / 5 for k in range(5)]
            vs = [d(x) for x in xs]
            assert all(sgn * (v - u) > 0 for u, v in zip(vs, vs[1:])), (p, sgn)


def assert_hull_matches_oracle(hull, d, n=48):
    mine = mp_diameter(hull)
    for k in range(n):
        th = mpmath.pi * 2 * (k + mpmath.mpf(1) / 7) / n
        assert abs(mine(th) - d(th)) < mpmath.mpf(10) ** -30, (k, mine(th), d(th))


def same_pieces(g1, g2):
    assert len(g1.pieces) == len(g2.pieces)
    for p, q in zip(g1.pieces, g2.pieces):
        assert p.kind == q.kind and p.start == q.start and p.end == q.end
        assert (p.fixed is None) == (q.fixed is None)
        if p.fixed is not None:
            assert p.fixed == q.fixed
    assert g1 == g2


# ------------------------------------------------------------ hand-derived

QE = {"x": "3*(1-t**2)/(1+t**2)", "y": "4*t/(1+t**2)", "t": [0, 1]}  # (3 cos, 2 sin), first quadrant


@pytest.mark.parametrize("c,r", [((0, 0), 1), ((F(7, 3), F(-5, 4)), F(5, 2))])
def test_half_disk_half_curve_half_circle(c, r):
    """A half disk (centre c, radius r, flat side down) whose first quarter is
    a rational curve and second quarter a circular arc.  Its width in the
    direction n = (sin theta, cos theta) is r + r |sin theta|, so d' > 0 on
    (0, 90), < 0 on (90, 180): steps [90, 270) -> 180 and [270, 90) -> 0,
    exactly at the rational directions (1, 0), (0, -1), ..."""
    cx, cy = c
    q1 = {"x": f"{cx} + {r}*(1-t**2)/(1+t**2)", "y": f"{cy} + 2*{r}*t/(1+t**2)", "t": [0, 1]}
    q2 = {"center": [str(cx), str(cy)], "from": [str(cx), str(cy + r)], "to": [str(cx - r), str(cy)]}
    spec = part_from_dict({"name": "D", "curves": [q1], "arcs": [q2]})
    h = convex_hull(spec)
    kinds = sorted(type(p.feature).__name__ for p in h.pieces)
    assert kinds == ["ArcGeom", "CircleArc", "Vertex", "Vertex"]
    g = grasp_function(h)
    got = [(p.kind, p.start, p.end, p.fixed) for p in g.pieces]
    want = [("step", Orientation(0, 1), Orientation(0, -1), Orientation(-1, 0)),
            ("step", Orientation(0, -1), Orientation(0, 1), Orientation(1, 0))]
    k = [w[1] for w in got].index(Orientation(0, 1))
    assert got[k:] + got[:k] == want
    d = raw_diameter(spec)
    assert abs(d(mpmath.mpf(1) / 3) - (r + r * mpmath.sin(mpmath.mpf(1) / 3)) * 1) < mpmath.mpf(10) ** -40
    assert_grasp_matches_oracle(spec, g, d)


def test_ellipse_quarter_circles_and_edges_by_hand():
    """The quarter ellipse (3 cos, 2 sin), the quarter circle of radius 2
    about O from (0, 2) to (-2, 0), a corner arc about (1, -1) of radius 1
    from (1, -2) to (2, -1), and the point (-1, -2).  Hand-derived: the hull
    has one ellipse piece, both circles, the vertices (-2, 0), (-1, -2),
    (3, 0); the bottom edge y = -2 and the edge (-2, 0)-(-1, -2) (normal
    (-2, -1)) are the flush minima at theta = 180 and atan2(2, 1), and the
    tangent from (-1, -2) to the corner circle (w = (2, 1), |w|^2 = 5, r =
    1: normals r w +- 2 J w = (0, 5), (4, -3)) gives the fixed point
    atan2(4, -3); the corner circle's 'to' end (2, -1) is where the edge to
    (3, 0) (slope 1) leaves it: a step end at theta = 135 deg."""
    spec = part_from_dict({"name": "mix", "curves": [QE],
                           "arcs": [{"center": [0, 0], "from": [0, 2], "to": [-2, 0]},
                                    {"center": [1, -1], "from": [1, -2], "to": [2, -1]}],
                           "points": [[-1, -2]]})
    h = convex_hull(spec)
    assert sorted(h.vertices()) == [(-2, 0), (-1, -2), (3, 0)]
    circles = [p for p in h.pieces if isinstance(p.feature, CircleArc)]
    assert len(circles) == 2
    corner = [p for p in circles if p.feature.center == (1, -1)][0]
    assert corner.start == Orientation(-3, 4) and corner.end == Orientation(-1, 0)
    g = grasp_function(h)
    fixed = {p.fixed for p in g.steps()}
    assert fixed == {Orientation(1, 2), Orientation(-3, 4), Orientation(-1, 0),
                     Orientation(-1, -2), Orientation(3, -4), Orientation(1, 0)}
    assert Orientation(-1, 1) in {p.end for p in g.steps()}
    d = raw_diameter(spec)
    assert_hull_matches_oracle(h, d)
    assert_grasp_matches_oracle(spec, g, d)
    # the same part with both circles written as rational curves
    _, c1 = circle_pair((0, 0), 2, 0, 1, 1)
    _, c2 = circle_pair((1, -1), 1, 0, 1, 3)
    twin = part_from_dict({"name": "twin", "curves": [QE, c1, c2], "points": [[-1, -2]]})
    same_pieces(g, grasp_function(twin))


def test_circle_and_curve_on_the_same_circle_coincide():
    """A circular arc and a rational curve that are the same quarter circle:
    the hull keeps one of them (the support difference is 0 there, G = 0)
    and the grasp function is that of the circle alone."""
    arc, curve = circle_pair((F(1, 2), 0), 2, 0, 1, 0)
    pts = [[0, -3], [-2, 0]]
    both = part_from_dict({"curves": [curve], "arcs": [arc], "points": pts})
    one = part_from_dict({"arcs": [arc], "points": pts})
    same_pieces(grasp_function(both), grasp_function(one))


def test_curve_inside_circle_leaves_no_trace():
    """A rational curve strictly inside the circular arc's disk side changes
    nothing."""
    arc = {"center": [0, 0], "from": [2, 0], "to": [0, 2]}
    inner = {"x": "(1-t**2)/(1+t**2)", "y": "2*t/(1+t**2)", "t": [0, 1]}  # radius 1
    pts = [[-1, -1], [1, -2]]
    a = part_from_dict({"arcs": [arc], "curves": [inner], "points": pts})
    b = part_from_dict({"arcs": [arc], "points": pts})
    h = convex_hull(a)
    assert not any(isinstance(p.feature, ArcGeom) for p in h.pieces)
    same_pieces(grasp_function(a), grasp_function(b))


# ------------------------------------------------------------ random

@pytest.mark.parametrize("seed", range(12))
def test_random_mixed_parts_equal_their_rational_twins_and_the_oracle(seed):
    mixed, twin = _fix_pairs(*random_mixed(seed))
    sm, st = part_from_dict(mixed), part_from_dict(twin)
    hm = convex_hull(sm)
    gm = grasp_function(hm)
    same_pieces(gm, grasp_function(st))
    if seed < 4:  # the oracle is slow-ish (mpmath derivatives); a few seeds
        d = raw_diameter(sm)
        assert_hull_matches_oracle(hm, d, n=24)
        assert_grasp_matches_oracle(sm, gm, d)


def test_random_mixed_parts_have_circle_curve_events():
    """The seeds above do exercise what is new: circle-vs-curve contact
    events (d' of the centre against the curve) and circle/curve
    neighbours on the hull (common tangents, CircleContact)."""
    facing = neighbours = 0
    for seed in range(12):
        h = convex_hull(part_from_dict(_fix_pairs(*random_mixed(seed))[0]))
        for e in contact_events(h):
            kinds = {type(e.upper.feature), type(e.lower.feature)}
            facing += kinds == {CircleArc, ArcGeom}
        ps = h.pieces
        for i in range(len(ps)):
            kinds = {type(ps[i - 1].feature), type(ps[i].feature)}
            neighbours += kinds == {CircleArc, ArcGeom}
    assert facing >= 3 and neighbours >= 1, (facing, neighbours)


# ------------------------------------------------------------ refusals

@pytest.mark.parametrize("arc", [
    # the arc about (sqrt(2)/4, 0) of radius 21/10 crosses the ellipse quarter
    {"center": ["sqrt(2)/4", 0], "from": ["sqrt(2)/4 + 21/10", 0], "to": ["sqrt(2)/4", "21/10"]},
    # radius sqrt(5) about (0, 1/3)
    {"center": [0, "1/3"], "from": ["sqrt(5)", "1/3"], "to": [0, "sqrt(5) + 1/3"]},
    # both irrational: centre (sqrt(3)/5, -1/7), radius sqrt(6)
    {"center": ["sqrt(3)/5", "-1/7"], "from": ["sqrt(3)/5 + sqrt(6)", "-1/7"], "to": ["sqrt(3)/5", "sqrt(6) - 1/7"]},
])
def test_irrational_circles_with_curves_against_the_oracle(arc):
    """A circle of irrational centre or radius crossing a rational curve: the
    common tangents come from the norm of G over the conjugates
    (branch.CircleContact); checked against the raw 50-digit oracle."""
    spec = part_from_dict({"arcs": [arc], "curves": [QE], "points": [[-3, -3]]})
    h = convex_hull(spec)
    kinds = [type(p.feature).__name__ for p in h.pieces]
    assert "CircleArc" in kinds and "ArcGeom" in kinds
    i = [k for k, p in enumerate(h.pieces) if isinstance(p.feature, CircleArc)][0]
    assert {type(h.pieces[i - 1].feature), type(h.pieces[(i + 1) % len(h.pieces)].feature)} & {ArcGeom}
    g = grasp_function(h)
    d = raw_diameter(spec)
    assert_hull_matches_oracle(h, d, n=24)
    assert_grasp_matches_oracle(spec, g, d)


def test_mixed_part_cli_grasp_and_show(tmp_path, capsys):
    from support import run
    p = tmp_path / "mix.json"
    arc, _ = circle_pair((0, 0), 2, 0, 1, 1)
    p.write_text(json.dumps({"name": "mix", "curves": [QE], "arcs": [arc], "points": [[0, -2]]}))
    code, out, err = run(capsys, "grasp", str(p), "--json")
    assert code == 0, err
    data = json.loads(out)
    assert data["pieces"]
    code, out, err = run(capsys, "show", str(p))
    assert code == 0 and "1 circular arc" in out and "1 arc piece" in out


def test_wide_arcs_facing_each_other_by_hand():
    """A lens: the arc about (0, -1) of radius 2 on top, the arc about
    (0, 1/2) of radius 1 below (each as a circular arc and, in the twin, as a
    rational curve).  Where both contacts are on the arcs, d = (C_up -
    C_low).n + 3 = 3 - (3/2) cos(theta): a local minimum at theta = 0 with d'
    = (3/2) sin(theta) RISING through 0 (the centres' offset is -3/2 < 0:
    unlike two vertices, d'' > 0 there).  Fixed points 0 and 180 exactly."""
    up_curve = {"x": "2*(1-t**2)/(1+t**2)", "y": "-1 + 4*t/(1+t**2)", "t": ["1/3", 3]}
    lo_arc = {"center": [0, "1/2"], "from": ["-3/5", "-3/10"], "to": ["3/5", "-3/10"]}
    lo_curve = {"x": "-(1-t**2)/(1+t**2)", "y": "1/2 - 2*t/(1+t**2)", "t": ["1/2", 2]}
    # an arc must turn by less than 180 degrees: the top one in two halves
    tops = [{"center": [0, -1], "from": ["8/5", "1/5"], "to": [0, 1]},
            {"center": [0, -1], "from": [0, 1], "to": ["-8/5", "1/5"]}]
    variants = [{"arcs": tops + [lo_arc]}, {"curves": [up_curve, lo_curve]},
                {"arcs": tops, "curves": [lo_curve]}, {"arcs": [lo_arc], "curves": [up_curve]}]
    gs = [grasp_function(part_from_dict(v)) for v in variants]
    for g in gs:
        assert {p.fixed for p in g.steps()} == {Orientation(1, 0), Orientation(-1, 0)}
        same_pieces(g, gs[0])
    spec = part_from_dict(variants[2])
    assert_grasp_matches_oracle(spec, gs[2], raw_diameter(spec))
