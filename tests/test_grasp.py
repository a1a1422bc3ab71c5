"""The zero-friction grasp function of hand-analysed parts.

Every expected orientation is derived by hand in the comments, in the frame
of docs/conventions.md: the part is rotated counter-clockwise by theta, the height
of its point (x, y) is then x sin(theta) + y cos(theta), d(theta) is the
spread of heights, fixed points are the local minima of d and step
boundaries the local maxima; steps are left-closed, right-open.

Two facts used throughout (both follow from the height formula):
* the edge e = v[i+1] - v[i] of a counter-clockwise polygon has outward normal
  (e_y, -e_x); it is flush with the upper jaw when that normal is rotated to
  (0, 1), i.e. at theta = Orientation(-e_x, e_y);
* a segment p - q = (dx, dy) is vertical with p on top at theta =
  Orientation(dy, dx) (rotated x: dx cos - dy sin = 0, rotated y > 0).
"""
from __future__ import annotations

import math
import re
from fractions import Fraction as F

import pytest

from exactgrasp import Orientation, PartSpec, RationalArc, Real, convex_hull, grasp_function
from exactgrasp.mechanics import slope_runs
from exactgrasp.numbers import HALF_PI, PI, ZERO, Interval

DOWN = Orientation(0, -1)
DEN = [1, 0, 1]


def conic_arc(cx, cy, a, b, t0, t1, flip=False):
    """x = cx +- a (1 - t^2)/(1 + t^2), y = cy + 2 b t/(1 + t^2)."""
    cx, cy, a, b = F(cx), F(cy), F(a), F(b)
    s = -1 if flip else 1
    return RationalArc.from_fractions([cx + s * a, 0, cx - s * a], DEN, [cy, 2 * b, cy], DEN, t0, t1)


def ellipse(a, b, cx=0, cy=0):
    return [conic_arc(cx, cy, a, b, -1, 1), conic_arc(cx, cy, a, b, -1, 1, flip=True)]


def pieces_of(g):
    return [(p.kind, p.start, p.end, p.fixed) for p in g.pieces]


def assert_pieces(g, expected):
    """expected: (kind, start, end, fixed) in increasing start from the first start in [0, 2 pi)."""
    got = pieces_of(g)
    assert len(got) == len(expected), (g, expected)
    for (k, s, e, f), (K, S, E, Fx) in zip(got, expected):
        assert k == K
        assert s == S, (s, S)
        assert e == E, (e, E)
        if Fx is None:
            assert f is None
        else:
            assert f == Fx, (f, Fx)


def just_before(o: Orientation) -> Orientation:
    return o - Orientation(10 ** 12, 1)


def just_after(o: Orientation) -> Orientation:
    return o + Orientation(10 ** 12, 1)


# ------------------------------------------------------------ rectangles

@pytest.mark.parametrize("w, h", [(2, 1), (1, 3), (F(5, 2), F(2, 7)), (7, 6)])
@pytest.mark.parametrize("origin", [(0, 0), (F(-1, 3), 5)])
def test_rectangle(w, h, origin):
    w, h = F(w), F(h)
    ox, oy = origin
    pts = [(ox, oy), (ox + w, oy), (ox + w, oy + h), (ox, oy + h), (ox + w / 2, oy + h / 3)]
    g = grasp_function(PartSpec("rect", points=pts))
    # On [0, 90 deg]: d = w sin + h cos, d' = w cos - h sin = 0 at tan(theta) = w/h, a maximum
    # (the diagonal (w, h) is vertical there: Orientation(dy, dx) = (h, w)).  By the
    # symmetries of the rectangle the maxima are theta = +-atan2(w, h) and pi -+ atan2(w, h);
    # the minima (an edge flush) are 0, 90, 180, 270 deg.
    m = Orientation(h, w)
    b1, b2, b3, b4 = m, Orientation(-h, w), Orientation(-h, -w), Orientation(h, -w)
    assert_pieces(g, [
        ("step", b1, b2, HALF_PI),
        ("step", b2, b3, PI),
        ("step", b3, b4, DOWN),
        ("step", b4, b1, ZERO),
    ])
    # left-closed: the maximum belongs to the step on its right
    assert g(b1) == HALF_PI and g(just_before(b1)) == ZERO and g(just_after(b1)) == HALF_PI
    # 45 deg lies before the boundary atan2(w, h) exactly when w > h
    assert g(ZERO) == ZERO and g(Orientation(1, 1)) == (ZERO if w > h else HALF_PI)
    T, deg = g.period()
    assert deg == 180.0 and T == PI


def test_square_period_is_90():
    g = grasp_function(PartSpec("sq", points=[(0, 0), (3, 0), (3, 3), (0, 3)]))
    d = Orientation(1, 1)  # the diagonal is vertical at 45 deg
    assert_pieces(g, [
        ("step", d, Orientation(-1, 1), HALF_PI),
        ("step", Orientation(-1, 1), Orientation(-1, -1), PI),
        ("step", Orientation(-1, -1), Orientation(1, -1), DOWN),
        ("step", Orientation(1, -1), d, ZERO),
    ])
    T, deg = g.period()
    assert T == HALF_PI and deg == 90.0


def test_rotated_rectangle():
    # the 2 x 1 rectangle drawn rotated by phi = atan2(4, 3) (rotation (3/5, 4/5)):
    # rotating it by theta is rotating the original by theta + phi, so every orientation
    # of the original result moves by -phi
    c, s = F(3, 5), F(4, 5)
    rect = [(0, 0), (2, 0), (2, 1), (0, 1)]
    pts = [(c * x - s * y, s * x + c * y) for x, y in rect]
    g0 = grasp_function(PartSpec("r", points=rect))
    g = grasp_function(PartSpec("r-rot", points=pts))
    phi = Orientation(3, 4)
    shifted = sorted(((p.start - phi, p.end - phi, p.fixed - phi) for p in g0.pieces), key=lambda q: _K(q[0]))
    assert_pieces(g, [("step", a, b, f) for a, b, f in shifted])


class _K:
    def __init__(self, o):
        self.o = o

    def __lt__(self, other):
        return self.o < other.o


# -------------------------------------------------------------- triangles

def test_acute_scalene_triangle():
    # (0,0), (4,0), (1,3): all angles acute (dot products 4, 12, 6 > 0), so each edge flush is
    # a minimum (the opposite vertex projects inside the edge).
    # edges e0 = (4,0), e1 = (-3,3), e2 = (-1,-3) are flush with the upper jaw at
    # (-e_x, e_y) = (-4,0) = 180, (3,3) = 45, (1,-3) = 288.43 deg, and with the lower jaw
    # half a turn later: 0, 225, 108.43 deg.
    # Maxima, one between consecutive minima, where the contact pair is vertical:
    #   (0, 45):      top (1,3), bottom (0,0): p - q = (1,3)  -> (3, 1)   = 18.43 deg
    #   (45, 108.43): top (4,0), bottom (0,0): p - q = (4,0)  -> (0, 4)   = 90 deg
    #   (108.43, 180): top (4,0), bottom (1,3): p - q = (3,-3) -> (-3, 3) = 135 deg
    # and the same plus 180 deg.
    g = grasp_function(PartSpec("tri", points=[(0, 0), (4, 0), (1, 3)]))
    a, b, c = Orientation(3, 1), HALF_PI, Orientation(-1, 1)
    assert_pieces(g, [
        ("step", a, b, Orientation(1, 1)),
        ("step", b, c, Orientation(-1, 3)),
        ("step", c, a.plus_pi(), PI),
        ("step", a.plus_pi(), DOWN, Orientation(-1, -1)),
        ("step", DOWN, c.plus_pi(), Orientation(1, -3)),
        ("step", c.plus_pi(), a, ZERO),
    ])
    assert g.period()[1] == 180.0
    assert sorted(g.fixed_points()) == sorted([ZERO, Orientation(1, 1), Orientation(-1, 3), PI,
                                               Orientation(-1, -1), Orientation(1, -3)])


def test_obtuse_triangle_has_only_the_long_edge_as_fixed_point():
    # (0,0), (6,0), (1,1): obtuse at (1,1) ((-1,-1).(5,-1) = -4 < 0).  Only the edge opposite
    # the obtuse angle, (0,0)-(6,0), has the opposite vertex projecting inside it, so the
    # fixed points are its flushes: 0 (lower jaw) and 180 (upper jaw).  The other edges:
    # (1,1) onto (6,0)->(1,1): parameter (-6,0).(-5,1)/26 = 30/26 > 1; (6,0) onto
    # (1,1)->(0,0): (5,-1).(-1,-1)/2 = -2 < 0: outside.  The one maximum per half turn is
    # where the longest chord (the base, length 6) is vertical: 90 and 270 deg.
    g = grasp_function(PartSpec("obtuse", points=[(0, 0), (6, 0), (1, 1)]))
    assert_pieces(g, [("step", HALF_PI, DOWN, PI), ("step", DOWN, HALF_PI, ZERO)])


def test_right_triangle_leg_flush_is_not_a_fixed_point():
    # (0,0), (2,0), (0,1): at a leg flush the opposite vertex projects onto the right-angle
    # corner; d is strictly monotone through it (e.g. at 0: d = cos - 2 sin for theta < 0 and
    # cos for theta > 0, both decreasing).  The hypotenuse e = (-2, 1) is flush with the upper
    # jaw at (2, 1) = 26.57 deg (the corner projects inside it); the maxima are where the
    # hypotenuse (2,-1) is vertical: (-1, 2) = 116.57 deg and (1, -2) = 296.57 deg.
    g = grasp_function(PartSpec("right", points=[(0, 0), (2, 0), (0, 1)]))
    assert_pieces(g, [("step", Orientation(-1, 2), Orientation(1, -2), Orientation(-2, -1)),
                      ("step", Orientation(1, -2), Orientation(-1, 2), Orientation(2, 1))])


# ------------------------------------------------------------ hexagon

def test_regular_hexagon_period_60():
    # vertices (cos 60k, sin 60k): the edge (1,0) -> (1/2, sqrt3/2), e = (-1/2, sqrt3/2), is flush
    # with the upper jaw at (1/2, sqrt3/2) = 60 deg; the six edges give minima at 60 k deg (each
    # edge flush at the top has its parallel partner flush at the bottom).  The maxima are where
    # a long diagonal is vertical: the diagonal (2, 0) at (0, 2) = 90 deg, hence 30 + 60 k deg.
    # So one step per 60 degrees: 6 steps per turn, [30 + 60k, 90 + 60k) -> 60 + 60k.
    s3 = Real.sqrt(3)
    pts = [(1, 0), (F(1, 2), s3 / 2), (F(-1, 2), s3 / 2), (-1, 0), (F(-1, 2), -s3 / 2), (F(1, 2), -s3 / 2)]
    g = grasp_function(PartSpec("hex", points=pts))
    sixty = Orientation(1, s3)
    bounds = [Orientation(s3, 1) + sixty.times(k) if k else Orientation(s3, 1) for k in range(6)]
    fixed = [sixty.times(k + 1) for k in range(6)]
    assert bounds[1] == HALF_PI and fixed[5] == ZERO
    assert_pieces(g, [("step", bounds[k], bounds[(k + 1) % 6], fixed[k]) for k in range(6)])
    T, deg = g.period()
    assert T == sixty and deg == 60.0
    assert len(g.steps()) == 6


# ------------------------------------------------------------ curved parts

def disk_arcs():
    # x = (1 - t^2)/(1 + t^2), y = 2t/(1 + t^2) for t in [0, 1] is the first quarter; the
    # others are its rotations by 90 deg: (x, y) -> (-y, x)
    q = ([1, 0, -1], [0, 2])
    arcs = []
    xs, ys = q
    for _ in range(4):
        arcs.append(RationalArc.from_fractions(xs, DEN, ys, DEN, 0, 1))
        xs, ys = [-c for c in ys], xs
    return arcs


def test_disk_is_one_full_ramp():
    g = grasp_function(PartSpec("disk", curves=disk_arcs()))
    assert len(g.pieces) == 1
    p = g.pieces[0]
    assert p.kind == "ramp" and p.full and p.fixed is None
    assert g.period() == (None, 0.0)
    for th in (ZERO, Orientation(3, 4), Orientation(-1, -7), Orientation(1, Real.sqrt(2))):
        assert g(th) == th
    js = g.to_json()
    assert js["period_deg"] == 0.0 and len(js["pieces"]) == 1
    piece = js["pieces"][0]
    assert piece["kind"] == "ramp" and piece["fixed_deg"] is None
    assert 0.0 <= piece["start_deg"] < 360.0
    assert piece["end_deg"] == pytest.approx(piece["start_deg"] + 360.0)


def test_offset_disk_is_one_full_ramp():
    # a disk of radius 5/2 centred at (7, -3): translation does not change d
    arcs = ellipse(F(5, 2), F(5, 2), 7, -3)
    g = grasp_function(PartSpec("disk2", curves=arcs))
    assert len(g.pieces) == 1 and g.pieces[0].kind == "ramp" and g.period() == (None, 0.0)


def test_pie_sector():
    # arc of the unit circle for u in [-3/17, 3/17] plus the apex (0, 0).  The end-points are
    # (140, +-51)/149 (140^2 + 51^2 = 149^2), so the half-angle alpha = atan2(51, 140) ~ 20.02 deg.
    # The arc point at angle phi touches the upper jaw at theta = 90 deg - phi, with the apex
    # at the bottom and d = 1 (the radius) constant: a ramp [90 - alpha, 90 + alpha); the arc
    # on the lower jaw gives [270 - alpha, 270 + alpha).
    #   90 - alpha = (0,1) - (140,51) = (51, 140);   90 + alpha = (0,1) + (140,51) = (-51, 140)
    # Minima: the flat sides.  O->B, B = (140,-51)/149, is flush with the upper jaw at
    # (-140, -51) (200.02 deg); A->O at (140, -51) (339.98 deg); plus half a turn: 159.98 and
    # 20.02 deg.  The far point from side OA is B, which projects inside OA (2 alpha < 90).
    # Maxima: d(theta) = d(-theta) by the mirror symmetry, so 0 and 180 are critical, and
    # d(0) = 102/149 > d(20.02 deg) = sin(2 alpha) = 2*140*51/149^2 = 14280/22201: maxima.
    arc = conic_arc(0, 0, 1, 1, F(-3, 17), F(3, 17))
    g = grasp_function(PartSpec("pie", points=[(0, 0)], curves=[arc]))
    A = Orientation(140, 51)
    r1 = (HALF_PI - A, HALF_PI + A)
    r2 = (DOWN - A, DOWN + A)
    assert r1 == (Orientation(51, 140), Orientation(-51, 140))
    assert_pieces(g, [
        ("step", ZERO, r1[0], A),
        ("ramp", r1[0], r1[1], None),
        ("step", r1[1], PI, Orientation(-140, 51)),
        ("step", PI, r2[0], Orientation(-140, -51)),
        ("ramp", r2[0], r2[1], None),
        ("step", r2[1], ZERO, Orientation(140, -51)),
    ])
    ramps = g.ramps()
    assert len(ramps) == 2
    span = Orientation(140, 51) - Orientation(140, -51)  # the arc's angular span, 2 alpha
    assert span == Orientation(140 ** 2 - 51 ** 2, 2 * 140 * 51)
    for r, centre in zip(ramps, (HALF_PI, DOWN)):
        assert r.end - r.start == span
        assert Interval(r.start, r.end).midpoint() == centre
        assert g(centre) == centre
    assert g.period()[1] == 180.0


@pytest.mark.parametrize("a, b", [(3, 2), (F(7, 3), F(1, 2))])
def test_ellipse(a, b):
    # d(theta) = 2 sqrt(a^2 sin^2 + b^2 cos^2): minimum 2b at 0, 180, maximum 2a at 90, 270
    g = grasp_function(PartSpec("ellipse", curves=ellipse(a, b)))
    assert_pieces(g, [("step", HALF_PI, DOWN, PI), ("step", DOWN, HALF_PI, ZERO)])
    assert g(HALF_PI) == PI and g(just_before(HALF_PI)) == ZERO
    T, deg = g.period()
    assert T == PI and deg == 180.0


def test_tall_ellipse():
    # a < b: the roles of 0 and 90 swap
    g = grasp_function(PartSpec("tall", curves=ellipse(2, 3)))
    assert_pieces(g, [("step", ZERO, PI, HALF_PI), ("step", PI, ZERO, DOWN)])


def test_two_disks_hull():
    # unit disk at (0,0) and radius-2 disk at (5,0).  The upper jaw touches the big disk while
    # the upper normal (sin, cos) has a part-frame x-component > -1/5 (the external tangents
    # have n.(c2 - c1) = r1 - r2, n_x = -1/5), the lower jaw while sin < 1/5.  So for
    # |sin theta| < 1/5 both jaws touch the big disk: d = 4, constant -> ramps around 0 and
    # 180 of half-width asin(1/5): ends (2 sqrt6, +-1) (cos = sqrt24/5).  For sin > 1/5,
    # d = 5 sin + 3 increases up to 90 deg (a maximum), so Gamma takes it back to the ramp end.
    s6 = Real.sqrt(6)
    g = grasp_function(PartSpec("2disks", curves=ellipse(1, 1) + ellipse(2, 2, 5, 0)))
    e1, e2 = Orientation(2 * s6, 1), Orientation(-2 * s6, 1)
    assert_pieces(g, [
        ("step", e1, HALF_PI, e1),
        ("step", HALF_PI, e2, e2),
        ("ramp", e2, -e2, None),
        ("step", -e2, DOWN, -e2),
        ("step", DOWN, -e1, -e1),
        ("ramp", -e1, e1, None),
    ])


# ------------------------------------------------------------------ slope

def test_slope_runs_rectangle():
    # 2 x 1 rectangle: d' = 2 cos - sin on [0, 90): positive before atan2(2, 1), negative after
    runs = slope_runs(convex_hull(PartSpec("r", points=[(0, 0), (2, 0), (2, 1), (0, 1)])))
    signs = [r[2] for r in runs]
    assert len(runs) == 8 and set(signs) == {1, -1}
    assert all(a != b for a, b in zip(signs, signs[1:] + signs[:1]))
    ups = [r[0] for r in runs if r[2] > 0]
    assert sorted(ups) == [ZERO, HALF_PI, PI, DOWN]


# ------------------------------------------------------------ image

def test_image_endpoints_rectangle():
    g = grasp_function(PartSpec("r", points=[(0, 0), (2, 0), (2, 1), (0, 1)]))
    # [10 deg-ish, 100 deg-ish) covers the step boundary at atan2(2, 1) = 63.4 deg:
    # image from Gamma(start) = 0 to the fixed point of the step holding the end, 90
    lo, hi = g.image_endpoints(Interval(Orientation(6, 1), Orientation(-1, 6)))
    assert lo == ZERO and hi == HALF_PI
    # an interval ending exactly at a boundary: its supremum is the left step's fixed point
    lo, hi = g.image_endpoints(Interval(Orientation(6, 1), Orientation(1, 2)))
    assert lo == ZERO and hi == ZERO


# ------------------------------------------------------------ value type

def test_step_ramp_function_validation():
    from exactgrasp import Piece, StepRampFunction
    a, b, c = ZERO, Orientation(1, 1), PI
    with pytest.raises(ValueError):
        Piece("slope", a, b)
    with pytest.raises(ValueError):
        Piece("step", a, b)            # a step needs a fixed point
    with pytest.raises(ValueError):
        Piece("ramp", a, b, a)         # a ramp has none
    with pytest.raises(ValueError):
        StepRampFunction([])
    with pytest.raises(ValueError):    # gap between b and c
        StepRampFunction([Piece("step", a, b, a), Piece("step", c, a, c)])
    with pytest.raises(ValueError):    # a single piece must be full
        StepRampFunction([Piece("ramp", a, b)])
    g = StepRampFunction([Piece("step", b, c, HALF_PI), Piece("ramp", c, a), Piece("step", a, b, a)])
    assert g.pieces[0].start == ZERO   # re-ordered from the smallest start
    assert g(Orientation(1, 2)) == HALF_PI and g(Orientation(-1, -1)) == Orientation(-1, -1)
    assert g(Orientation(3, 1)) == ZERO
    assert g == StepRampFunction([Piece("step", a, b, a), Piece("step", b, c, HALF_PI), Piece("ramp", c, a)])
    assert g.period() == (ZERO, 360.0)


# ------------------------------------------------------------------ JSON

def _split_atan2(text):
    m = re.fullmatch(r"atan2\((.*)\)", text)
    assert m, text
    body, depth = m.group(1), 0
    for i, ch in enumerate(body):
        depth += ch == "("
        depth -= ch == ")"
        if ch == "," and depth == 0:
            return body[:i].strip(), body[i + 1:].strip()
    raise AssertionError(text)


JSON_PARTS = {
    "rect": lambda: PartSpec("rect", points=[(0, 0), (5, 0), (5, 2), (0, 2)]),
    "tri": lambda: PartSpec("tri", points=[(0, 0), (4, 0), (1, 3)]),
    "hex": lambda: PartSpec("hex", points=[(1, 0), (F(1, 2), Real.sqrt(3) / 2), (F(-1, 2), Real.sqrt(3) / 2),
                                           (-1, 0), (F(-1, 2), -Real.sqrt(3) / 2), (F(1, 2), -Real.sqrt(3) / 2)]),
    "pie": lambda: PartSpec("pie", points=[(0, 0)], curves=[conic_arc(0, 0, 1, 1, F(-3, 17), F(3, 17))]),
    "ellipse": lambda: PartSpec("ellipse", curves=ellipse(3, 2)),
    "2disks": lambda: PartSpec("2disks", curves=ellipse(1, 1) + ellipse(2, 2, 5, 0)),
}


@pytest.mark.parametrize("name", sorted(JSON_PARTS))
def test_to_json_conventions(name):
    g = grasp_function(JSON_PARTS[name]())
    js = g.to_json()
    assert set(js) >= {"period_deg", "pieces"}
    ps = js["pieces"]
    assert len(ps) == len(g.pieces)
    keys = {"kind", "start_deg", "end_deg", "fixed_deg", "start", "end", "fixed"}
    starts = [p["start_deg"] for p in ps]
    assert 0.0 <= starts[0] < 360.0
    assert all(a < b for a, b in zip(starts, starts[1:]))
    assert starts[-1] < 360.0
    total = 0.0
    for p, piece in zip(ps, g.pieces):
        assert set(p) >= keys
        assert p["kind"] in ("step", "ramp") and p["kind"] == piece.kind
        # the floats are the exact angles in degrees, taken modulo 360
        assert p["start_deg"] == pytest.approx(math.degrees(math.atan2(float(piece.start.y), float(piece.start.x))) % 360.0, abs=1e-9)
        measure = (math.degrees(math.atan2(float(piece.end.y), float(piece.end.x))) - p["start_deg"]) % 360.0
        assert p["end_deg"] == pytest.approx(p["start_deg"] + measure, abs=1e-9)
        total += p["end_deg"] - p["start_deg"]
        if p["kind"] == "step":
            assert 0.0 <= p["fixed_deg"] < 360.0
            assert p["fixed"] is not None
        else:
            assert p["fixed_deg"] is None and p["fixed"] is None
    # pieces are contiguous and cover one turn
    for a, b in zip(ps, ps[1:]):
        assert a["end_deg"] == pytest.approx(b["start_deg"], abs=1e-9)
    assert ps[-1]["end_deg"] == pytest.approx(ps[0]["start_deg"] + 360.0, abs=1e-9)
    assert total == pytest.approx(360.0)
    assert js["period_deg"] == pytest.approx(g.period()[1])


@pytest.mark.parametrize("name", sorted(JSON_PARTS))
def test_to_json_exact_strings_read_back(name):
    expr = pytest.importorskip("exactgrasp.parts.expr")
    g = grasp_function(JSON_PARTS[name]())
    for p, piece in zip(g.to_json()["pieces"], g.pieces):
        for key, exact in (("start", piece.start), ("end", piece.end), ("fixed", piece.fixed)):
            if exact is None:
                continue
            ys, xs = _split_atan2(p[key])
            back = Orientation(expr.parse_number(xs), expr.parse_number(ys))
            assert back == exact, (p[key], exact)


# -------------------------------------------------- more symmetric parts

def test_equilateral_triangle_period_60():
    # vertices at angles 0, 120, 240 on the unit circle.  The side from (-1/2, sqrt3/2) to
    # (-1/2, -sqrt3/2), e = (0, -sqrt3), is flush with the upper jaw at (-e_x, e_y) ~ 270 deg;
    # by the 120-degree symmetry and the half-turn, minima at 30 + 60k deg.  A side is the
    # longest chord: it is vertical (a maximum) at 0 deg (the side x = -1/2 itself) and every
    # 60 deg after.  So 6 steps [60k, 60k + 60) -> 30 + 60k.
    s3 = Real.sqrt(3)
    g = grasp_function(PartSpec("equilateral", points=[(1, 0), (F(-1, 2), s3 / 2), (F(-1, 2), -s3 / 2)]))
    sixty = Orientation(1, s3)
    thirty = Orientation(s3, 1)
    bounds = [ZERO] + [sixty.times(k) for k in range(1, 6)]
    assert_pieces(g, [("step", bounds[k], bounds[(k + 1) % 6], thirty + bounds[k]) for k in range(6)])
    T, deg = g.period()
    assert T == sixty and deg == 60.0


# ---------------------------------------------------------- diameter_float

def test_diameter_float_closed_forms():
    from exactgrasp.mechanics import diameter_float
    thetas = [k * 0.37 for k in range(18)]
    rect = convex_hull(PartSpec("r", points=[(0, 0), (3, 0), (3, 2), (0, 2)]))
    got = diameter_float(rect, thetas)
    for th, d in zip(thetas, got):
        assert d == pytest.approx(3 * abs(math.sin(th)) + 2 * abs(math.cos(th)), abs=1e-12)
    ell = convex_hull(PartSpec("e", curves=ellipse(3, 2)))
    got = diameter_float(ell, thetas)
    for th, d in zip(thetas, got):
        exact = 2 * math.sqrt(9 * math.sin(th) ** 2 + 4 * math.cos(th) ** 2)
        assert d == pytest.approx(exact, rel=1e-4)
        assert d <= exact + 1e-12  # sampled boundary points are inside the part


# ------------------------------------------------------- image (pie)

def test_image_endpoints_with_ramps():
    arc = conic_arc(0, 0, 1, 1, F(-3, 17), F(3, 17))
    g = grasp_function(PartSpec("pie", points=[(0, 0)], curves=[arc]))
    # inside the ramp [70, 110) deg Gamma is the identity
    lo, hi = g.image_endpoints(Interval(Orientation(1, 3), HALF_PI))
    assert lo == Orientation(1, 3) and hi == HALF_PI
    # from the step [0, 70) (-> alpha = (140, 51)) into the ramp: from alpha to the end
    lo, hi = g.image_endpoints(Interval(Orientation(10, 1), HALF_PI))
    assert lo == Orientation(140, 51) and hi == HALF_PI
    assert g.image(Interval(Orientation(10, 1), Orientation(3, 1))) is None  # one step: a point


# ------------------------------------------------- JSON near 360 degrees

def test_to_json_breakpoint_just_below_360():
    # the square (0,0), (a,b), (a-b, a+b), (-b, a) with a = 10^20, b = a + 1: its diagonal
    # (a-b, a+b) = (-1, 2*10^20 + 1) is vertical (a maximum, a step start) at
    # Orientation(dy, dx) = (2*10^20 + 1, -1), i.e. 2 pi - 5e-21 rad: the LAST piece's start
    a = 10 ** 20
    b = a + 1
    g = grasp_function(PartSpec("sq", points=[(0, 0), (a, b), (a - b, a + b), (-b, a)]))
    assert g.pieces[-1].start == Orientation(2 * a + 1, -1)
    starts = [p["start_deg"] for p in g.to_json()["pieces"]]
    assert all(x < y for x, y in zip(starts, starts[1:])), starts
