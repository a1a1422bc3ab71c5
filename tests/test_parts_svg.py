"""SVG import (exactgrasp.cad.svg): every element and transform read exactly,
checked against hand-derived part files (the same grasp function exactly,
and the same exact points and arcs where the forms coincide)."""
from fractions import Fraction as Q

import pytest

pytest.importorskip("svgelements")

from exactgrasp.cad import import_drawing, load_drawing  # noqa: E402
from exactgrasp.errors import DrawingError  # noqa: E402
from exactgrasp.mechanics.grasp import grasp_function  # noqa: E402
from exactgrasp.numbers import Real  # noqa: E402
from exactgrasp.parts.loader import part_from_dict  # noqa: E402

HEAD = '<svg xmlns="http://www.w3.org/2000/svg" viewBox="-50 -50 100 100" width="400" height="400">'


def svg(tmp_path, body, name="d.svg", head=HEAD):
    p = tmp_path / name
    p.write_text(f"{head}\n{body}\n</svg>\n", encoding="utf-8")
    return p


def same_gamma(path, hand: dict, outline=None):
    got = grasp_function(load_drawing(path, outline))
    want = grasp_function(part_from_dict(hand))
    assert got == want
    return got


S3 = Real.sqrt(3)


# ------------------------------------------------------------------ shapes

def test_polygon_is_its_vertices_with_y_flipped(tmp_path):
    p = svg(tmp_path, '<polygon points="0,0 4,0 4,3"/>')
    spec = load_drawing(p)
    assert set(spec.points) == {(0, 0), (4, 0), (4, -3)}
    same_gamma(p, {"polygon": [[0, 0], [4, 0], [4, -3]]})


def test_decimals_are_read_as_written(tmp_path):
    p = svg(tmp_path, '<polygon points="0.1,0 1e-1,-.3 -2.5E-1,0.7"/>')
    spec = load_drawing(p)
    assert set(spec.points) == {(Q(1, 10), 0), (Q(1, 10), Q(3, 10)), (Q(-1, 4), Q(-7, 10))}


def test_closed_polyline(tmp_path):
    p = svg(tmp_path, '<polyline points="0 0 4 0 4 3 0 0"/>')
    same_gamma(p, {"polygon": [[0, 0], [4, 0], [4, -3]]})


def test_rect(tmp_path):
    p = svg(tmp_path, '<rect x="1" y="2" width="3" height="4"/>')
    assert set(load_drawing(p).points) == {(1, -2), (4, -2), (4, -6), (1, -6)}
    same_gamma(p, {"rectangle": {"w": 3, "h": 4}})


def test_rounded_rect_with_equal_radii_is_a_stadium(tmp_path):
    # width 4, height 2, corners of radius 1: two semicircles and two sides of length 2
    p = svg(tmp_path, '<rect x="-2" y="-1" width="4" height="2" rx="1"/>')
    d = import_drawing(p)
    assert "curves" not in d and len(d["arcs"]) == 4  # circular corners: the "arcs" form
    same_gamma(p, {"stadium": {"r": 1, "l": 2}})


def test_rounded_rect_with_unequal_radii_has_elliptic_corners(tmp_path):
    # rx = w/2, ry = h/2: the four corners make the whole 3 x 2 ellipse
    p = svg(tmp_path, '<rect x="-3" y="-2" width="6" height="4" rx="3" ry="2"/>')
    d = import_drawing(p)
    assert "arcs" not in d and len(d["curves"]) == 4
    same_gamma(p, {"ellipse": {"a": 3, "b": 2}})


def test_rounded_rect_corner_arcs_exactly(tmp_path):
    p = svg(tmp_path, '<rect x="0" y="0" width="10" height="6" rx="2"/>')
    spec = load_drawing(p)
    arcs = {(a.center, a.frm, a.to) for a in spec.arcs}
    # y flipped: the top-right corner of the screen is about (8, -2), from (10, -2) to (8, 0)
    assert ((8, -2), (10, -2), (8, 0)) in arcs
    assert ((2, -4), (0, -4), (2, -6)) in arcs
    same_gamma(p, {"polygon": [[2, 0], [8, 0], [10, -2], [10, -4], [8, -6], [2, -6], [0, -4], [0, -2]],
                   "arcs": [{"center": [8, -2], "from": [10, -2], "to": [8, 0]},
                            {"center": [2, -2], "from": [2, 0], "to": [0, -2]},
                            {"center": [2, -4], "from": [0, -4], "to": [2, -6]},
                            {"center": [8, -4], "from": [8, -6], "to": [10, -4]}]})


def test_circle_and_ellipse(tmp_path):
    same_gamma(svg(tmp_path, '<circle cx="1" cy="2" r="2"/>', "c.svg"), {"disk": {"r": 2}})
    same_gamma(svg(tmp_path, '<ellipse cx="0" cy="0" rx="3" ry="2"/>', "e.svg"), {"ellipse": {"a": 3, "b": 2}})


# -------------------------------------------------------------------- path

def test_path_lines_absolute_and_relative(tmp_path):
    hand = {"polygon": [[0, 0], [4, 0], [4, -3], [0, -3]]}
    for k, d in enumerate(["M0 0 L4 0 L4 3 L0 3 Z", "M0,0 H4 V3 H0 z", "m 0 0 l 4 0 v 3 h -4 z",
                           "M0 0 4 0 4 3 0 3Z", "m0 0 4 0 0 3 -4 0z", "M0 0 h4 v3 H0 V0"]):
        p = svg(tmp_path, f'<path d="{d}"/>', f"p{k}.svg")
        assert set(load_drawing(p).points) == {(0, 0), (4, 0), (4, -3), (0, -3)}, d
        same_gamma(p, hand)


def test_cubic_bezier(tmp_path):
    # (0,0) (0,-2) (4,-2) (4,0) after the flip: x = 12 t^2 - 8 t^3, y = 6 t^2 - 6 t
    hand = {"points": [[0, 0], [4, 0]], "curves": [{"x": "12*t**2 - 8*t**3", "y": "6*t**2 - 6*t", "t": [0, 1]}]}
    for k, d in enumerate(["M0 0 C 0 2 4 2 4 0 Z", "m0 0 c 0 2 4 2 4 0 z"]):
        p = svg(tmp_path, f'<path d="{d}"/>', f"c{k}.svg")
        assert import_drawing(p)["curves"] == [{"x": "-8*t**3 + 12*t**2", "y": "6*t**2 - 6*t", "t": [0, 1]}]
        same_gamma(p, hand)


def test_smooth_cubic_reflects_the_last_control_point(tmp_path):
    a = svg(tmp_path, '<path d="M0 0 C 1 3 3 3 4 0 S 7 -3 8 0 L 8 9 L 0 9 Z"/>', "s.svg")
    b = svg(tmp_path, '<path d="M0 0 C 1 3 3 3 4 0 C 5 -3 7 -3 8 0 L 8 9 L 0 9 Z"/>', "c.svg")
    assert import_drawing(a)["curves"] == import_drawing(b)["curves"]
    same_gamma(a, {k: v for k, v in import_drawing(b).items() if k != "name"})


def test_quadratic_and_smooth_quadratic(tmp_path):
    # (0,0) (2,-4) (4,0) after the flip: x = 4 t, y = 8 t^2 - 8 t
    hand = {"points": [[0, 0], [4, 0]], "curves": [{"x": "4*t", "y": "8*t**2 - 8*t", "t": [0, 1]}]}
    same_gamma(svg(tmp_path, '<path d="M0 0 Q 2 4 4 0 Z"/>', "q.svg"), hand)
    t = svg(tmp_path, '<path d="M0 0 Q 2 4 4 0 T 8 0 L 4 9 Z"/>', "t.svg")
    q = svg(tmp_path, '<path d="M0 0 Q 2 4 4 0 Q 6 -4 8 0 L 4 9 Z"/>', "q2.svg")
    assert import_drawing(t)["curves"] == import_drawing(q)["curves"]


def test_circular_arc_command(tmp_path):
    # from (2,0) to (0,0), radius 1, sweep 0: the half circle on the screen's top, y > 0 after the flip
    hand = {"points": [[0, 0], [2, 0]], "arcs": [{"center": [1, 0], "from": [2, 0], "to": [1, 1]},
                                                 {"center": [1, 0], "from": [1, 1], "to": [0, 0]}]}
    for k, d in enumerate(["M0 0 L2 0 A 1 1 0 0 0 0 0 Z", "M0 0 h2 a1 1 0 0 0 -2 0 z"]):
        p = svg(tmp_path, f'<path d="{d}"/>', f"a{k}.svg")
        spec = load_drawing(p)
        assert {(a.center, a.frm, a.to) for a in spec.arcs} == {((1, 0), (2, 0), (1, 1)), ((1, 0), (1, 1), (0, 0))}
        same_gamma(p, hand)


def test_large_arc_flag_and_compact_flags(tmp_path):
    # chord (0,0)-(6,0), r = 5: centre (3, 4) on screen, (3, -4) after the flip; the large arc runs below
    hand = {"points": [[0, 0], [6, 0]], "arcs": [
        {"center": [3, -4], "from": [0, 0], "to": [-2, -4]}, {"center": [3, -4], "from": [-2, -4], "to": [3, -9]},
        {"center": [3, -4], "from": [3, -9], "to": [8, -4]}, {"center": [3, -4], "from": [8, -4], "to": [6, 0]}]}
    for k, d in enumerate(["M0 0 A 5 5 0 1 0 6 0 Z", "M0 0A5 5 0 106 0Z"]):
        p = svg(tmp_path, f'<path d="{d}"/>', f"l{k}.svg")
        assert {a.center for a in load_drawing(p).arcs} == {(3, -4)}
        same_gamma(p, hand)
    # the small arc (large = 0) with the same sweep: centre (3, -4) on screen, (3, 4) after the flip
    small = load_drawing(svg(tmp_path, '<path d="M0 0 A 5 5 0 0 1 6 0 Z"/>', "s.svg"))
    assert {a.center for a in small.arcs} == {(3, -4)}


def test_arc_with_irrational_centre(tmp_path):
    # chord (0,0)-(2,0), r = 2: centre (1, sqrt 3) on the screen; exact via sqrt
    spec = load_drawing(svg(tmp_path, '<path d="M0 0 A 2 2 0 0 0 2 0 Z"/>'))
    assert {a.center for a in spec.arcs} == {(1, S3)}
    assert all(a.r2 == 4 for a in spec.arcs)


def test_elliptic_arc_command(tmp_path):
    # (3,0) to (-3,0) on the 3 x 2 ellipse, sweep 1: through (0, 2) on screen, (0, -2) after the flip
    hand = {"points": [[3, 0], [-3, 0]], "curves": [
        {"x": "3*(1-t**2)/(1+t**2)", "y": "-4*t/(1+t**2)", "t": [0, 1]},
        {"x": "-3*(1-t**2)/(1+t**2)", "y": "-4*t/(1+t**2)", "t": [0, 1]}]}
    same_gamma(svg(tmp_path, '<path d="M3 0 A 3 2 0 0 1 -3 0 Z"/>'), hand)
    # the x-axis rotation 90 turns the ellipse: semi-axis 3 along y
    hand90 = {"points": [[0, -3], [0, 3]], "curves": [
        {"x": "4*t/(1+t**2)", "y": "3*(1-t**2)/(1+t**2)", "t": [0, 1]},
        {"x": "4*t/(1+t**2)", "y": "-3*(1-t**2)/(1+t**2)", "t": [0, 1]}]}
    same_gamma(svg(tmp_path, '<path d="M0 3 A 3 2 90 0 1 0 -3 Z"/>', "r.svg"), hand90)


def test_too_small_radii_are_scaled_up(tmp_path):
    # radius 1 for a chord of 4: scaled to 2 (SVG's rule), a half circle about (2, 0)
    spec = load_drawing(svg(tmp_path, '<path d="M0 0 A 1 1 0 0 1 4 0 Z"/>'))
    assert {a.center for a in spec.arcs} == {(2, 0)} and all(a.r2 == 4 for a in spec.arcs)


# -------------------------------------------------------------- transforms

def _pts(p):
    return set(load_drawing(p).points)


def test_rotate_30_gives_sqrt3_over_2(tmp_path):
    p = svg(tmp_path, '<polygon points="2,0 0,2 -2,0" transform="rotate(30)"/>')
    # SVG rotate(30) turns (2, 0) to (sqrt 3, 1) on screen: (sqrt 3, -1) after the flip
    want = {(S3, -1), (-1, -S3), (-S3, 1)}
    assert _pts(p) == want
    same_gamma(p, {"polygon": [[str(x), str(y)] for x, y in want]})


def test_translate_scale_matrix_skew_and_groups(tmp_path):
    tri = '<polygon points="0,0 1,0 0,1"'
    cases = {
        'transform="translate(2 3)"': {(2, -3), (3, -3), (2, -4)},
        'transform="translate(2)"': {(2, 0), (3, 0), (2, -1)},
        'transform="scale(2, 0.5)"': {(0, 0), (2, 0), (0, Q(-1, 2))},
        'transform="scale(3)"': {(0, 0), (3, 0), (0, -3)},
        'transform="matrix(1 2 3 4 5 6)"': {(5, -6), (6, -8), (8, -10)},
        'transform="skewX(45)"': {(0, 0), (1, 0), (1, -1)},
        'transform="skewY(45)"': {(0, 0), (1, -1), (0, -1)},
        'transform="rotate(90 1 1)"': {(2, 0), (2, -1), (1, 0)},
        'transform="translate(1,1) scale(2)"': {(1, -1), (3, -1), (1, -3)},
    }
    for k, (attr, want) in enumerate(cases.items()):
        assert _pts(svg(tmp_path, f"{tri} {attr}/>", f"t{k}.svg")) == want, attr
    nested = svg(tmp_path, f'<g transform="translate(1,1)"><g transform="scale(2)">{tri}/></g></g>', "g.svg")
    assert _pts(nested) == {(1, -1), (3, -1), (1, -3)}


def test_viewbox_scaling_is_left_out(tmp_path):
    head = '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 10 10" width="100mm" height="250">'
    p = svg(tmp_path, '<rect x="1" y="2" width="3" height="4"/>', head=head)
    assert _pts(p) == {(1, -2), (4, -2), (4, -6), (1, -6)}


def test_circle_under_rotation_stays_a_circle_with_algebraic_centre(tmp_path):
    p = svg(tmp_path, '<circle cx="2" cy="0" r="1" transform="rotate(30)"/>')
    spec = load_drawing(p)
    assert {a.center for a in spec.arcs} == {(S3, -1)} and all(a.r2 == 1 for a in spec.arcs)
    same_gamma(p, {"disk": {"r": 1}})


def test_circle_under_unequal_scaling_is_an_ellipse(tmp_path):
    same_gamma(svg(tmp_path, '<circle cx="0" cy="0" r="1" transform="scale(3 2)"/>'), {"ellipse": {"a": 3, "b": 2}})


def test_mirror_keeps_the_arcs(tmp_path):
    a = load_drawing(svg(tmp_path, '<path d="M0 0 L2 0 A 1 1 0 0 0 0 0 Z" transform="scale(-1 1)"/>', "m.svg"))
    assert {a_.center for a_ in a.arcs} == {(-1, 0)}
    assert max(y for arc in a.arcs for _, y in (arc.frm, arc.to)) == 1


# ----------------------------------------------------------- bad drawings

@pytest.mark.parametrize("body, needles", [
    ('<path id="open" d="M0 0 L4 0 L4 3"/>', ['<path id="open">', "open path"]),
    ('<polyline points="0 0 4 0 4 3"/>', ["<polyline>", "open path"]),
    ('<line x1="0" y1="0" x2="1" y2="1"/>', ["<line>", "open path"]),
    ('<polygon id="bow" points="0,0 2,2 2,0 0,2"/>', ['<polygon id="bow">', "self-intersecting", "(1, -1)"]),
    ('<polygon id="touch" points="0,0 4,0 4,2 2,0 0,3"/>', ['<polygon id="touch">', "self-intersecting", "(2, 0)"]),
    ('<polygon id="flat" points="0,0 2,0 4,0"/>', ['<polygon id="flat">', "folds back"]),
    ('<text x="1" y="1">hi</text>', ["<text>", "unsupported element"]),
    ('<polygon id="r" points="0,0 1,0 0,1" transform="rotate(20)"/>', ['<polygon id="r">', "rotate(20)"]),
    ('<path id="c" d="M0 0 C 0 2 4 2 4 0 Z" transform="rotate(30)"/>', ['<path id="c">', "irrational"]),
    ('<path d="M0 0 L 4 x Z"/>', ["<path>", "cannot read"]),
    ('<rect x="0" y="0" width="3mm" height="4"/>', ["<rect>", "unit 'mm'"]),
    ('<polygon points="0,0 4,0 4,3"/><polygon points="10,0 14,0 14,3"/>', ["2 outlines", "--outline"]),
    ('', ["empty drawing"]),
])
def test_bad_drawings_name_the_element(tmp_path, body, needles):
    p = svg(tmp_path, body)
    with pytest.raises(DrawingError) as e:
        import_drawing(p)
    msg = str(e.value)
    assert "\n" not in msg and msg.startswith(str(p))
    for n in needles:
        assert n in msg, (n, msg)


def test_not_xml(tmp_path):
    p = tmp_path / "x.svg"
    p.write_text("<svg><path", encoding="utf-8")
    with pytest.raises(DrawingError, match="not a readable SVG"):
        import_drawing(p)


def test_outline_choice(tmp_path):
    p = svg(tmp_path, '<polygon points="0,0 4,0 4,3"/><path d="M10 0 h8 v6 h-8 z M11 1 h1 v1 h-1 z"/>')
    assert import_drawing(p, 1)["polygon"] == [[0, 0], [4, 0], [4, -3]]
    assert len(import_drawing(p, 3)["polygon"]) == 4
    assert import_drawing(p, "largest")["polygon"] == [[10, 0], [18, 0], [18, -6], [10, -6]]
    with pytest.raises(DrawingError, match="has 3 outlines"):
        import_drawing(p, 4)


def test_self_intersection_is_decided_exactly(tmp_path):
    # the parabola y = x^2/2 - 2x (after the flip) meets the closing line y = -3x/2 at x = 1 exactly:
    # a crossing a coarse sampling misses
    p = svg(tmp_path, '<path id="q" d="M0 0 Q 2 4 4 0 T 8 0 L 4 6 Z"/>')
    with pytest.raises(DrawingError, match=r'<path id="q">.*self-intersecting.*\(1, -1\.5\)'):
        import_drawing(p)
    # a cubic that loops
    loop = svg(tmp_path, '<path id="l" d="M0 0 C 6 6 -2 6 4 0 L 4 -3 L 0 -3 Z"/>', "l.svg")
    with pytest.raises(DrawingError, match=r'<path id="l">.*loops'):
        import_drawing(loop)
    # an inward half circle touching the opposite side at one point (tangent): a pinch
    pinch = svg(tmp_path, '<path id="t" d="M0 0 L0 2 L4 2 L4 0 A 2 2 0 0 1 0 0 Z"/>', "t.svg")
    with pytest.raises(DrawingError, match=r'<path id="t">.*self-intersecting.*\(2, -2\)'):
        import_drawing(pinch)
    # the same with radius 2.5 does not reach the side
    fine = svg(tmp_path, '<path d="M0 0 L0 2 L4 2 L4 0 A 2.5 2.5 0 0 1 0 0 Z"/>', "f.svg")
    assert len(import_drawing(fine)["arcs"]) == 1
    # tangent arcs of one rounded slot are fine; so is a circle inside a square (two outlines)
    ok = svg(tmp_path, '<path d="M0 0 L4 0 A 1 1 0 0 0 4 -2 L0 -2 A 1 1 0 0 0 0 0 Z"/>', "ok.svg")
    assert len(import_drawing(ok)["arcs"]) == 4


# ------------------------------------------------- seeded random families

def _random_path(rnd):
    """A random star-shaped closed path of L, Q, C and A segments (decimal text)."""
    import math

    n = rnd.randint(3, 6)
    angles = sorted(rnd.uniform(0, 2 * math.pi) for _ in range(n))
    pts = [(round(10 * math.cos(a) * rnd.uniform(0.7, 1.3), 3), round(10 * math.sin(a) * rnd.uniform(0.7, 1.3), 3))
           for a in angles]
    d = [f"M{pts[0][0]} {pts[0][1]}"]
    for i in range(n):
        (x0, y0), (x1, y1) = pts[i], pts[(i + 1) % n]
        mx, my = (x0 + x1) / 2, (y0 + y1) / 2
        # outward: away from the origin (the points run counter-clockwise in SVG numbers)
        ox, oy = round(mx * 1.2, 2), round(my * 1.2, 2)
        kind = rnd.choice("LQCAE")
        chord = math.hypot(x1 - x0, y1 - y0)
        if kind == "L":
            d.append(f"L{x1} {y1}")
        elif kind == "Q":
            d.append(f"Q{ox} {oy} {x1} {y1}")
        elif kind == "C":
            d.append(f"C{round(x0 * 0.3 + ox * 0.7, 2)} {round(y0 * 0.3 + oy * 0.7, 2)} "
                     f"{round(x1 * 0.3 + ox * 0.7, 2)} {round(y1 * 0.3 + oy * 0.7, 2)} {x1} {y1}")
        elif kind == "A":  # a circular arc bulging outwards (sweep 1 turns that way in SVG numbers)
            r = round(chord * rnd.uniform(0.6, 2.0), 2)
            d.append(f"A{r} {r} 0 0 0 {x1} {y1}")
        else:  # a half ellipse on a horizontal chord (an exact centre), then a line
            d.append(f"A{abs(round((x1 - x0) / 2, 4))} {round(rnd.uniform(0.5, 3), 2)} 0 0 {int(y0 < 0)} {x1} {y0}")
            d.append(f"L{x1} {y1}")
    return " ".join(d) + " Z"


def _crossings(pts):
    """Proper crossings of the closed float polyline pts (numpy, vectorised)."""
    import numpy as np

    P = np.array(pts)
    Q = np.roll(P, -1, axis=0)
    n, found = len(P), 0

    def cr(o, a, b):
        return (a[..., 0] - o[..., 0]) * (b[..., 1] - o[..., 1]) - (a[..., 1] - o[..., 1]) * (b[..., 0] - o[..., 0])
    for i in range(n):
        j = np.arange(i + 2, n - (i == 0))
        if len(j):
            a, b, c, d = P[i], Q[i], P[j], Q[j]
            found += int(np.sum((cr(a, b, c) * cr(a, b, d) < 0) & (cr(c, d, a) * cr(c, d, b) < 0)))
    return found


@pytest.mark.parametrize("seed", range(16))
def test_random_paths_agree_with_svgelements_geometry(tmp_path, seed):
    """Random closed paths under random exact transforms: every point that
    svgelements computes on its (float) reading of the path lies on the exact
    outline (y flipped), and the imported part file is the same part."""
    import random

    import numpy as np
    import svgelements

    from exactgrasp.cad import read_outlines

    rnd = random.Random(seed)
    d = _random_path(rnd)
    tf = f"translate({rnd.randint(-20, 20)} {rnd.randint(-20, 20)}) scale({rnd.choice(['1', '0.5', '3', '1.25'])}) " \
         f"rotate({90 * rnd.randint(0, 3)})"
    p = svg(tmp_path, f'<path d="{d}" transform="{tf}"/>', head='<svg xmlns="http://www.w3.org/2000/svg">')
    ref, dense_ref = [], []
    for el in svgelements.SVG.parse(str(p)).elements():
        if isinstance(el, svgelements.Path):
            for seg in el:
                if not isinstance(seg, (svgelements.Move, svgelements.Close)):
                    ref += [(seg.point(t).x, -seg.point(t).y) for t in np.linspace(0, 1, 9)]
                    dense_ref += [(seg.point(t).x, -seg.point(t).y) for t in np.linspace(0, 1, 300)[:-1]]
    try:
        (outline,) = read_outlines(p)
    except DrawingError as e:
        assert "self-intersecting" in str(e), str(e)
        assert _crossings(dense_ref) > 0, "refused, but svgelements' reading of the path does not cross itself"
        return
    dense = np.array([q for s in outline.segments for q in s.sample(400)])
    a, b = dense, np.roll(dense, -1, axis=0)
    ab = b - a
    for x, y in ref:  # distance to the polyline through the dense samples
        t = np.clip(((x - a[:, 0]) * ab[:, 0] + (y - a[:, 1]) * ab[:, 1]) / np.maximum((ab ** 2).sum(1), 1e-300), 0, 1)
        dist = np.min(np.hypot(a[:, 0] + t * ab[:, 0] - x, a[:, 1] + t * ab[:, 1] - y))
        assert dist < 1e-3, (x, y, dist, d, tf)
    # the part file's exact strings read back to the same part
    assert part_from_dict(import_drawing(p)) == load_drawing(p)


@pytest.mark.parametrize("d, crosses", [
    ("M0 0 A 2 2 0 0 0 2 0 C 1.5 1 0.5 -0.5 0 0 Z", True),     # an S-shaped cubic through the arc
    ("M0 0 A 2 2 0 0 0 2 0 C 1.5 1.5 0.5 -1.5 0 0 Z", True),
    ("M0 0 A 2 2 0 0 0 2 0 Q 1 0.4 0 0 Z", False),              # a quadratic inside the arc's lens
    ("M0 0 A 3 3 0 1 0 2 0 C 1.5 1 0.5 -0.5 0 0 Z", False),
])
def test_curves_against_arcs_with_square_root_centres_exactly(tmp_path, monkeypatch, d, crosses):
    """The arc's centre is (1, sqrt 3) (or with sqrt 8): decided by the norm
    A^2 - D B^2 of |P(t) - c|^2 - r^2, never by the float sampling (disabled
    here); svgelements' float reading agrees."""
    import numpy as np
    import svgelements

    from exactgrasp.cad import outline

    def no_floats(o):
        raise AssertionError("the float sampling was used")
    monkeypatch.setattr(outline, "_check_simple_float", no_floats)
    p = svg(tmp_path, f'<path id="x" d="{d}"/>', head='<svg xmlns="http://www.w3.org/2000/svg">')
    pts = []
    for el in svgelements.SVG.parse(str(p)).elements():
        if isinstance(el, svgelements.Path):
            for seg in el:
                if not isinstance(seg, (svgelements.Move, svgelements.Close)):
                    pts += [(seg.point(t).x, seg.point(t).y) for t in np.linspace(0, 1, 400)[:-1]]
    assert (_crossings(pts) > 0) == crosses
    if crosses:
        with pytest.raises(DrawingError, match="self-intersecting"):
            import_drawing(p)
    else:
        assert any("sqrt" in str(a["center"]) for a in import_drawing(p)["arcs"])


def test_largest_outline_by_an_accurate_area(tmp_path):
    # a disk of radius 1 (area pi) against a square of area pi - 3e-6: a sampled polygon of the
    # circle would lose more than that and pick the square
    p = svg(tmp_path, '<rect x="10" y="0" width="1.7724531023" height="1.7724531023"/><circle r="1"/>',
            head='<svg xmlns="http://www.w3.org/2000/svg">')
    assert "arcs" in import_drawing(p, "largest")
    from exactgrasp.cad import read_outlines
    from exactgrasp.cad.outline import outline_area
    sq, disk = read_outlines(p)
    assert abs(float(outline_area(disk)) - 3.141592653589793) < 1e-15
    assert float(outline_area(sq)) == pytest.approx(1.7724531023 ** 2, rel=1e-15)
