"""DXF import (exactgrasp.cad.dxf): drawings written by ezdxf, read exactly
(numbers from the group-value text), chained into one outline, checked
against hand-derived part files (the same grasp function exactly)."""
import math
from fractions import Fraction as Q

import pytest

ezdxf = pytest.importorskip("ezdxf")

from exactgrasp.cad import import_drawing, load_drawing  # noqa: E402
from exactgrasp.cad.dxf import SNAP, bezier_pieces  # noqa: E402
from exactgrasp.errors import DrawingError  # noqa: E402
from exactgrasp.mechanics.grasp import grasp_function  # noqa: E402
from exactgrasp.parts.loader import part_from_dict  # noqa: E402


def dxf(tmp_path, build, name="d.dxf"):
    doc = ezdxf.new()
    build(doc.modelspace())
    p = tmp_path / name
    doc.saveas(p)
    return p


def same_gamma(path, hand: dict):
    got = grasp_function(load_drawing(path))
    assert got == grasp_function(part_from_dict(hand))
    return got


def arcs_of(path):
    return {(a.center, a.frm, a.to) for a in load_drawing(path).arcs}


# ----------------------------------------------------------------- entities

def test_lines_in_any_order_and_direction_chain_into_one_outline(tmp_path):
    def build(m):
        m.add_line((4, 3), (4, 0))
        m.add_line((0, 0), (4, 0))
        m.add_line((0, 3), (4, 3))
        m.add_line((0, 0), (0, 3))
    p = dxf(tmp_path, build)
    assert set(load_drawing(p).points) == {(0, 0), (4, 0), (4, 3), (0, 3)}
    same_gamma(p, {"rectangle": {"w": 4, "h": 3}})


def test_decimals_are_read_as_written(tmp_path):
    p = dxf(tmp_path, lambda m: m.add_lwpolyline([(0.1, 0), (1.3, 0.2), (0.7, 2.9)], close=True))
    assert set(load_drawing(p).points) == {(Q(1, 10), 0), (Q(13, 10), Q(1, 5)), (Q(7, 10), Q(29, 10))}


def test_arcs_at_exact_angles_make_a_stadium(tmp_path):
    def build(m):
        m.add_line((0, 0), (4, 0))
        m.add_arc((4, 1), 1, 270, 90)
        m.add_line((4, 2), (0, 2))
        m.add_arc((0, 1), 1, 90, 270)
    p = dxf(tmp_path, build)
    assert arcs_of(p) == {((4, 1), (4, 0), (5, 1)), ((4, 1), (5, 1), (4, 2)),
                          ((0, 1), (0, 2), (-1, 1)), ((0, 1), (-1, 1), (0, 0))}
    same_gamma(p, {"stadium": {"r": 1, "l": 4}})


def test_arc_at_30_degrees_is_exact(tmp_path):
    # the sector of the unit circle from 30 to 120 degrees, apex at the origin
    def build(m):
        m.add_arc((0, 0), 1, 30, 120)
        m.add_line((0, 0), (math.sqrt(3) / 2, 0.5))  # a CAD program writes floats...
        m.add_line((-0.5, math.sqrt(3) / 2), (0, 0))
    spec = load_drawing(dxf(tmp_path, build))
    # ...and the arc's exact-angle ends snap to them: the line ends are kept as written
    ends = {p for a in spec.arcs for p in (a.frm, a.to)}
    assert (Q(math.sqrt(3) / 2), Q(1, 2)) in ends or (Q("0.8660254037844386"), Q(1, 2)) in ends
    # exactly as written: the decimal text, not the binary float
    assert (Q("0.8660254037844386"), Q("0.5")) in ends
    for a in spec.arcs:  # the centre was moved onto the bisector: the ends are exactly on one circle
        assert a.r2 == (a.to[0] - a.center[0]) ** 2 + (a.to[1] - a.center[1]) ** 2
        assert abs(float(a.center[0])) < 1e-12 and abs(float(a.center[1])) < 1e-12


def test_arc_at_30_degrees_meeting_an_exact_neighbour_needs_no_snap(tmp_path):
    def build(m):
        m.add_arc((0, 0), 2, 0, 30)
        m.add_arc((0, 0), 2, 30, 180)
        m.add_line((-2, 0), (2, 0))
    spec = load_drawing(dxf(tmp_path, build))
    assert {a.center for a in spec.arcs} == {(0, 0)}
    same_gamma(dxf(tmp_path, build, "b.dxf"), {"points": [[-2, 0], [2, 0]], "arcs": [
        {"center": [0, 0], "from": [2, 0], "to": [0, 2]}, {"center": [0, 0], "from": [0, 2], "to": [-2, 0]}]})


def test_inexact_angles_meet_at_a_rational_point_of_the_circle(tmp_path):
    # two ARCs of one circle joined at 37 degrees (cos 37 is not exact): the joint becomes a rational
    # point of the circle within the tolerance, shared by both
    def build(m):
        m.add_arc((1, 2), 5, 0, 37)
        m.add_arc((1, 2), 5, 37, 360)
    spec = load_drawing(dxf(tmp_path, build))
    pts = [p for a in spec.arcs for p in (a.frm, a.to)]
    joint = [p for p in pts if abs(float(p[1]) - 2 - 5 * math.sin(math.radians(37))) < 1e-6]
    assert joint and len(set(joint)) == 1
    x, y = joint[0]
    assert isinstance(x, (int, Q)) and (x - 1) ** 2 + (y - 2) ** 2 == 25
    assert math.hypot(float(x) - 1 - 5 * math.cos(math.radians(37)), float(y) - 2 - 5 * math.sin(math.radians(37))) < 1e-9 * 7
    # a disk: Gamma is the identity, one ramp all round
    (piece,) = grasp_function(spec).pieces
    assert piece.kind == "ramp"


def test_circle(tmp_path):
    p = dxf(tmp_path, lambda m: m.add_circle((3, -1), 2))
    same_gamma(p, {"disk": {"r": 2}})


def test_lwpolyline_bulges(tmp_path):
    # bulge 1: a half circle; bulge 1/2 from (2, 0) to (2, 2): centre (5/4, 1), radius 5/4 (hand-derived:
    # centre = midpoint + (1/b - b)/4 * perp(p1 - p0))
    p = dxf(tmp_path, lambda m: m.add_lwpolyline([(0, 0, 0, 0, 0), (2, 0, 0, 0, 0.5), (2, 2, 0, 0, 0), (0, 2, 0, 0, 1)],
                                                 format="xyseb", close=True))
    arcs = arcs_of(p)
    assert ((Q(5, 4), 1), (2, 0), (2, 2)) in arcs
    assert {a[0] for a in arcs} == {(Q(5, 4), 1), (0, 1)}
    same_gamma(p, {"points": [[0, 0], [2, 0], [2, 2], [0, 2]], "arcs": [
        {"center": ["5/4", 1], "from": [2, 0], "to": [2, 2]},
        {"center": [0, 1], "from": [0, 2], "to": [-1, 1]}, {"center": [0, 1], "from": [-1, 1], "to": [0, 0]}]})


def test_negative_bulge_runs_clockwise(tmp_path):
    p = dxf(tmp_path, lambda m: m.add_lwpolyline([(0, 0, 0, 0, 0), (1, 3, 0, 0, 0), (2, 0, 0, 0, -1)], format="xyseb",
                                                 close=True))
    # clockwise from (2,0) to (0,0) about (1, 0): below the x-axis
    assert {a.center for a in load_drawing(p).arcs} == {(1, 0)}
    assert min(y for a in load_drawing(p).arcs for _, y in (a.frm, a.to)) == -1


def test_polyline_2d_with_bulge_equals_the_lwpolyline(tmp_path):
    pts = [(0, 0, 0, 0, 0), (2, 0, 0, 0, Q(1, 2)), (2, 2, 0, 0, 0), (0, 2, 0, 0, 1)]
    a = dxf(tmp_path, lambda m: m.add_lwpolyline([(x, y, 0, 0, float(b)) for x, y, _, _, b in pts], format="xyseb",
                                                 close=True), "a.dxf")

    def build(m):
        pl = m.add_polyline2d([(x, y) for x, y, *_ in pts], close=True)
        for v, (*_, b) in zip(pl.vertices, pts):
            v.dxf.bulge = float(b)
    b = dxf(tmp_path, build, "b.dxf")
    assert arcs_of(a) == arcs_of(b)
    assert grasp_function(load_drawing(a)) == grasp_function(load_drawing(b))


def test_full_ellipse(tmp_path):
    p = dxf(tmp_path, lambda m: m.add_ellipse((0, 0), (3, 0), 0.5, 0, 2 * math.pi))
    same_gamma(p, {"ellipse": {"a": 3, "b": Q(3, 2)}})


def test_half_ellipse_and_a_line(tmp_path):
    # parameters 0 and pi (written as floats) are the exact axis points
    def build(m):
        m.add_ellipse((0, 0), (0, 3), 0.5, 0, math.pi)  # major axis along y, minor 1.5
        m.add_line((0, -3), (0, 3))
    p = dxf(tmp_path, build)
    # u from (1, 0) to (-1, 0): (0, 3) -> (-3/2, 0) -> (0, -3), on x <= 0
    same_gamma(p, {"points": [[0, 3], [0, -3]], "curves": [
        {"x": "-3*t/(1+t**2)", "y": "3*(1-t**2)/(1+t**2)", "t": [0, 1]},
        {"x": "-3/2*(1-t**2)/(1+t**2)", "y": "-6*t/(1+t**2)", "t": [0, 1]}]})


def test_elliptic_arc_with_inexact_parameter_and_its_line(tmp_path):
    # an ELLIPSE arc ending at parameter 1 (radian): its end becomes a rational point of the ellipse,
    # and the line's end written within the tolerance moves there
    def build(m):
        e = m.add_ellipse((0, 0), (3, 0), 0.5, 0, 1.0)
        m.add_line(e.end_point, (0, 0))
        m.add_line((0, 0), (3, 0))
    spec = load_drawing(dxf(tmp_path, build))
    (curve_end,) = [p for p in spec.points if p not in {(0, 0), (3, 0)}]
    x, y = curve_end
    assert x * x / 9 + y * y / Q(9, 4) == 1
    assert math.hypot(float(x) - 3 * math.cos(1), float(y) - 1.5 * math.sin(1)) < 3 * SNAP


def test_spline_single_cubic_is_its_bezier(tmp_path):
    ctrl = [(0, 0), (1, 2), (3, 2), (4, 0)]

    def build(m):
        m.add_open_spline(ctrl, degree=3, knots=[0, 0, 0, 0, 1, 1, 1, 1])
        m.add_line((4, 0), (0, 0))
    p = dxf(tmp_path, build)
    # x = 3t + 3t^2 - 2t^3 ... by hand: x = 3(1-t)^2 t + 9(1-t) t^2 + 4 t^3 = 3t + 3t^2 - 2t^3, y = 6t - 6t^2
    same_gamma(p, {"points": [[0, 0], [4, 0]], "curves": [{"x": "3*t + 3*t**2 - 2*t**3", "y": "6*t - 6*t**2",
                                                            "t": [0, 1]}]})


def test_spline_pieces_by_knot_insertion(tmp_path):
    # clamped quadratic, knots 0 0 0 1 2 2 2: pieces [P0, P1, (P1+P2)/2] and [(P1+P2)/2, P2, P3]
    P = [(0, 0), (2, 4), (6, 4), (8, 0)]
    assert bezier_pieces(2, [0, 0, 0, 1, 2, 2, 2], P) == [
        ([(0, 0), (2, 4), (4, 4)], None), ([(4, 4), (6, 4), (8, 0)], None)]
    # a uniform (unclamped) cubic: the first piece's ends are (P0 + 4 P1 + P2)/6 and (P1 + 4 P2 + P3)/6
    U = [0, 1, 2, 3, 4, 5, 6, 7]
    ((pts, w),) = bezier_pieces(3, U[:8], [(0, 0), (6, 0), (6, 6), (0, 6)])
    assert pts[0] == (Q(5), Q(1)) and pts[-1] == (Q(5), Q(5)) and w is None

    def build(m):
        m.add_open_spline(P, degree=2, knots=[0, 0, 0, 1, 2, 2, 2])
        m.add_line((8, 0), (0, 0))
    same_gamma(dxf(tmp_path, build), {"points": [[0, 0], [8, 0]], "curves": [
        {"x": "4*t", "y": "8*t - 4*t**2", "t": [0, 1]}, {"x": "4 + 4*t", "y": "4 - 4*t**2", "t": [0, 1]}]})


def test_rational_spline(tmp_path):
    # weights 1, 1/2, 1 on (1,0), (1,1), (0,1): x = ((1-t)^2 + t(1-t)) / ((1-t)^2 + t(1-t) + t^2)
    def build(m):
        m.add_rational_spline([(1, 0), (1, 1), (0, 1)], [1, 0.5, 1], degree=2, knots=[0, 0, 0, 1, 1, 1])
        m.add_line((0, 1), (0, 0))
        m.add_line((0, 0), (1, 0))
    d = "(1-t)**2 + t*(1-t) + t**2"
    same_gamma(dxf(tmp_path, build), {"points": [[0, 0], [1, 0], [0, 1]], "curves": [
        {"x": f"((1-t)**2 + t*(1-t))/({d})", "y": f"(t*(1-t) + t**2)/({d})", "t": [0, 1]}]})


def test_svg_and_dxf_of_one_part_agree(tmp_path):
    svgp = tmp_path / "s.svg"
    svgp.write_text('<svg xmlns="http://www.w3.org/2000/svg"><path d="M0 0 L4 0 A 1 1 0 0 0 4 -2 L0 -2 Z"/></svg>',
                    encoding="utf-8")

    def build(m):
        m.add_line((0, 0), (4, 0))
        m.add_arc((4, 1), 1, 270, 90)
        m.add_line((4, 2), (0, 2))
        m.add_line((0, 2), (0, 0))
    assert grasp_function(load_drawing(svgp)) == grasp_function(load_drawing(dxf(tmp_path, build)))


# ----------------------------------------------------------- bad drawings

def _msg(p):
    with pytest.raises(DrawingError) as e:
        import_drawing(p)
    msg = str(e.value)
    assert "\n" not in msg and msg.startswith(str(p))
    return msg


def test_open_outline_names_the_entity(tmp_path):
    def build(m):
        m.add_line((0, 0), (4, 0))
        m.add_line((4, 0), (4, 3))
    msg = _msg(dxf(tmp_path, build))
    assert "open outline" in msg and "LINE #" in msg


def test_nearly_closed_written_points_do_not_snap(tmp_path):
    def build(m):
        m.add_line((0, 0), (4, 0))
        m.add_line((4, 0), (4, 3))
        m.add_line((4, 3), (1e-12, 0))
    assert "open outline" in _msg(dxf(tmp_path, build))


def test_unsupported_entity(tmp_path):
    def build(m):
        m.add_circle((0, 0), 1)
        m.add_text("hello")
    msg = _msg(dxf(tmp_path, build))
    assert "TEXT #2" in msg and "unsupported entity" in msg


def test_empty_drawing(tmp_path):
    assert "empty drawing" in _msg(dxf(tmp_path, lambda m: None))


def test_several_outlines_need_outline(tmp_path):
    def build(m):
        m.add_circle((0, 0), 1)
        m.add_circle((5, 0), 2)
    p = dxf(tmp_path, build)
    assert "2 outlines" in _msg(p)
    assert grasp_function(load_drawing(p, "largest")) == grasp_function(part_from_dict({"disk": {"r": 2}}))
    assert grasp_function(load_drawing(p, 1)) == grasp_function(part_from_dict({"disk": {"r": 1}}))


def test_self_intersecting_outlines(tmp_path):
    def bow(m):
        m.add_lwpolyline([(0, 0), (2, 2), (2, 0), (0, 2)], close=True)
    assert "self-intersecting" in _msg(dxf(tmp_path, bow, "a.dxf"))

    def three(m):  # three ends at one point
        m.add_line((0, 0), (1, 0))
        m.add_line((1, 0), (0, 1))
        m.add_line((0, 1), (0, 0))
        m.add_line((0, 0), (-1, -1))
        m.add_line((-1, -1), (-1, 0))
        m.add_line((-1, 0), (0, 0))
    assert "self-intersecting" in _msg(dxf(tmp_path, three, "b.dxf"))


def test_spline_of_fit_points_only(tmp_path):
    def build(m):
        m.add_spline([(0, 0), (1, 1), (2, 0)])
        m.add_line((2, 0), (0, 0))
    msg = _msg(dxf(tmp_path, build))
    assert "SPLINE #1" in msg and "fit points" in msg


def test_not_dxf(tmp_path):
    p = tmp_path / "x.dxf"
    p.write_text("hello\nworld\n", encoding="utf-8")
    with pytest.raises(DrawingError):
        import_drawing(p)


# ------------------------------------------------- seeded random families

def _float_crossings(verts, bulges, k=200):
    """Crossings of the polyline sampled from ezdxf's bulge geometry (floats)."""
    from ezdxf.math import bulge_to_arc

    pts, n = [], len(verts)
    for i in range(n):
        p0, p1, b = verts[i], verts[(i + 1) % n], bulges[i]
        if b == 0:
            pts.append(p0)
            continue
        c, a0, a1, r = bulge_to_arc(p0, p1, b)
        a1 += 2 * math.pi if a1 < a0 else 0
        pts += [(c.x + r * math.cos(a0 + (a1 - a0) * j / k), c.y + r * math.sin(a0 + (a1 - a0) * j / k))
                for j in range(k)]

    def cr(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    m, found = len(pts), 0
    for i in range(m):
        a, b = pts[i], pts[(i + 1) % m]
        for j in range(i + 2, m - (i == 0)):
            c, d = pts[j], pts[(j + 1) % m]
            found += cr(a, b, c) * cr(a, b, d) < 0 and cr(c, d, a) * cr(c, d, b) < 0
    return found


@pytest.mark.parametrize("seed", range(8))
def test_random_bulge_polylines_agree_with_ezdxf_geometry(tmp_path, seed):
    """Random convex polygons with random decimal bulges: every exact arc
    centre equals ezdxf's own float bulge geometry (an independent
    derivation), the arcs' ends are the written vertices, and the imported
    part is the one the part file lists (same Gamma)."""
    import random

    from ezdxf.math import bulge_to_arc

    rnd = random.Random(seed)
    n = rnd.randint(3, 7)
    angles = sorted(rnd.uniform(0, 2 * math.pi) for _ in range(n))
    scale = 10 ** rnd.randint(-3, 4)
    verts = [(round(scale * math.cos(a) * rnd.uniform(0.8, 1.2), 6), round(scale * math.sin(a) * rnd.uniform(0.8, 1.2), 6))
             for a in angles]
    bulges = [round(rnd.uniform(0.05, 0.6), 3) if rnd.random() < 0.6 else 0 for _ in range(n)]
    p = dxf(tmp_path, lambda m: m.add_lwpolyline([(x, y, 0, 0, b) for (x, y), b in zip(verts, bulges)],
                                                 format="xyseb", close=True))
    try:
        spec = load_drawing(p)
    except DrawingError as e:  # a bulge may bend an edge across another: then it must really cross
        assert "self-intersecting" in str(e)
        assert _float_crossings(verts, bulges) > 0, "refused, but ezdxf's own geometry does not cross"
        return
    exact_v = [(Q(repr(x)), Q(repr(y))) for x, y in verts]
    ends = set(spec.points) | {q for a in spec.arcs for q in (a.frm, a.to)}
    assert set(exact_v) <= ends  # the written vertices, exactly
    centres = {a.center for a in spec.arcs}
    for i, b in enumerate(bulges):
        if b == 0:
            continue
        c, _, _, r = bulge_to_arc(verts[i], verts[(i + 1) % n], b)
        (mine,) = [cc for cc in centres if math.hypot(float(cc[0]) - c.x, float(cc[1]) - c.y) <= 1e-9 * max(1, scale)]
        assert all(isinstance(v, Q) or isinstance(v, int) for v in mine)  # rational bulge: rational centre
    d = import_drawing(p)
    assert grasp_function(part_from_dict(d)) == grasp_function(spec)


@pytest.mark.parametrize("seed", range(4))
def test_random_splines_pass_through_ezdxf_points(tmp_path, seed):
    """Random clamped and unclamped splines of degree 2 and 3: the exact
    Bezier pieces pass through the points ezdxf's own B-spline evaluator
    computes (floats, to 1e-9)."""
    import random

    from ezdxf.math import BSpline

    rnd = random.Random(100 + seed)
    deg = rnd.choice([2, 3])
    k = rnd.randint(deg + 1, deg + 4)
    ctrl = [(rnd.randint(-50, 50) / 10, rnd.randint(-50, 50) / 10) for _ in range(k)]
    if seed % 2:
        knots = list(range(k + deg + 1))  # unclamped, uniform
    else:
        inner = sorted(rnd.randint(1, 9) for _ in range(k - deg - 1))
        knots = [0] * (deg + 1) + inner + [10] * (deg + 1)
    pieces = bezier_pieces(deg, knots, ctrl)
    spline = BSpline([(x, y, 0) for x, y in ctrl], order=deg + 1, knots=knots)
    spans = sorted({u for u in knots[deg:k + 1]})
    assert len(pieces) == len([1 for a, b in zip(spans, spans[1:]) if a < b])
    for (pts, w), (a, b) in zip(pieces, [(a, b) for a, b in zip(spans, spans[1:]) if a < b]):
        assert w is None
        for j in range(5):
            t = j / 4
            # de Casteljau on the exact pieces
            q = [tuple(map(float, pt)) for pt in pts]
            while len(q) > 1:
                q = [((1 - t) * q[i][0] + t * q[i + 1][0], (1 - t) * q[i][1] + t * q[i + 1][1]) for i in range(len(q) - 1)]
            ref = spline.point(a + (b - a) * t)
            assert math.hypot(q[0][0] - ref.x, q[0][1] - ref.y) < 1e-9


def test_elliptic_quarter_with_float_neighbours(tmp_path):
    # parameter pi/2 is the exact axis point (0, 1.5); ezdxf's float end point (1e-16, 1.5) written
    # for the line moves onto it
    def build(m):
        e = m.add_ellipse((0, 0), (3, 0), 0.5, 0, math.pi / 2)
        m.add_line(e.end_point, (0, 0))
        m.add_line((0, 0), e.start_point)
    p = dxf(tmp_path, build)
    assert abs(ezdxf.readfile(p).modelspace()[0].end_point.x) > 0  # the file holds the float
    spec = load_drawing(p)
    assert set(spec.points) == {(0, 0), (3, 0), (0, Q(3, 2))}
    same_gamma(p, {"points": [[0, 0]], "curves": [{"x": "3*(1-t**2)/(1+t**2)", "y": "3*t/(1+t**2)", "t": [0, 1]}]})


def test_mirrored_extrusion_is_read_exactly(tmp_path):
    # an ARC in the object coordinate system of extrusion (0, 0, -1): x is mirrored, the arc turns clockwise
    def build(m):
        m.add_arc((1, 0), 1, 0, 180, dxfattribs={"extrusion": (0, 0, -1)})
        m.add_line((-2, 0), (0, 0))
    spec = load_drawing(dxf(tmp_path, build))
    assert {a.center for a in spec.arcs} == {(-1, 0)}
    assert max(y for a in spec.arcs for _, y in (a.frm, a.to)) == 1
    # ezdxf's own OCS conversion agrees
    doc = ezdxf.readfile(tmp_path / "d.dxf")
    arc = doc.modelspace().query("ARC")[0]
    assert math.hypot(arc.start_point.x + 2, arc.start_point.y) < 1e-12 or math.hypot(arc.end_point.x + 2, arc.end_point.y) < 1e-12
