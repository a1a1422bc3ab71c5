"""The central symmetral B = (A - A)/2 of generalized-polygonal parts
(straight edges and circular arcs), of rational curves facing vertices and
of centrally symmetric curved parts (duality/symmetral.py; Figure 6's first
step).  B has A's width function, so its zero-friction grasp function must
be A's exactly (same breakpoints, same fixed points), and B must be
centrally symmetric about the origin.

Hand-derived shapes: the half disk of radius 1 has support h(n) = 1 for
n_y >= 0 and |n_x| below, so h_B = (1 + |n_x|)/2: the Minkowski half-sum
of the unit disk and the segment [-1, 1] x {0}, i.e. the stadium of radius
1/2 with centres (+-1/2, 0); the Reuleaux triangle of width 1 has constant
width, so B is the disk of radius 1/2 about O; a stadium (or an ellipse)
centred anywhere is its own symmetral moved to O.
"""
from __future__ import annotations

import json
import random
from fractions import Fraction as F

import mpmath
import pytest

from exactgrasp.duality import symmetral
from exactgrasp.duality.symmetral import is_centrally_symmetric, symmetral_dict, symmetry_centre
from exactgrasp.errors import UnsupportedError
from exactgrasp.mechanics.crosscheck import mp_diameter
from exactgrasp.mechanics.grasp import grasp_function
from exactgrasp.numbers import Orientation, Real
from exactgrasp.parts.circles import CircleArc
from exactgrasp.parts.hull import convex_hull
from exactgrasp.parts.loader import part_from_dict
from exactgrasp.parts.arcs import ArcGeom

mpmath.mp.dps = 50


def check(A, oracle=False):
    """B = symmetral(A): same grasp function exactly, symmetric about O,
    and (optionally) the same width d at 50 digits (mpmath oracle)."""
    B = symmetral(A)
    hA, hB = convex_hull(A), convex_hull(B)
    gA, gB = grasp_function(hA), grasp_function(hB)
    assert gA == gB
    for p, q in zip(gA.pieces, gB.pieces):
        assert p.start == q.start and p.end == q.end and p.fixed == q.fixed
    assert is_centrally_symmetric(hB)
    if oracle:
        dA, dB = mp_diameter(hA), mp_diameter(hB)
        for k in range(36):
            th = mpmath.pi * (k + mpmath.mpf(1) / 3) / 18
            assert abs(dA(th) - dB(th)) < mpmath.mpf(10) ** -40, k
    return B, hB


def circle_pieces(h):
    return [p for p in h.pieces if isinstance(p.feature, CircleArc)]


# ------------------------------------------------------------ hand-derived

def test_half_disk_gives_the_stadium_of_radius_one_half():
    A = part_from_dict({"name": "half-disk", "arcs": [
        {"center": [0, 0], "from": [1, 0], "to": [0, 1]},
        {"center": [0, 0], "from": [0, 1], "to": [-1, 0]}]})
    B, hB = check(A, oracle=True)
    assert B.points == () and B.curves == ()
    # two semicircles of radius 1/2 about (1/2, 0) (normals with n_x >= 0:
    # theta in [0, 180)) and (-1/2, 0) (theta in [180, 360)); the straight
    # sides y = +-1/2 are bitangents (no vertex)
    cs = circle_pieces(hB)
    assert len(cs) == len(hB.pieces)
    assert {p.feature.center for p in cs} == {(F(1, 2), 0), (F(-1, 2), 0)}
    assert {p.feature.r2 for p in cs} == {F(1, 4)}
    right = sorted((p for p in cs if p.feature.center == (F(1, 2), 0)), key=lambda p: p.start.degrees())
    assert right[0].start == Orientation(1, 0) and right[-1].end == Orientation(-1, 0)
    assert all(a.end == b.start for a, b in zip(right, right[1:]))
    # and it is the built-in stadium r = 1/2, l = 1 (rational curves): same grasp function
    stadium = part_from_dict({"stadium": {"r": "1/2", "l": 1}})
    assert grasp_function(stadium) == grasp_function(A)


def test_reuleaux_triangle_gives_the_disk_of_radius_one_half():
    """Constant width 1: d is constant, the grasp function one full ramp,
    and B the disk of radius 1/2 about O (algebraic end-points sqrt(3)/4)."""
    h3 = "sqrt(3)/2"
    A = part_from_dict({"name": "reuleaux", "points": [[0, 0], [1, 0], ["1/2", h3]], "arcs": [
        {"center": [0, 0], "from": [1, 0], "to": ["1/2", h3]},
        {"center": [1, 0], "from": ["1/2", h3], "to": [0, 0]},
        {"center": ["1/2", h3], "from": [0, 0], "to": [1, 0]}]})
    B, hB = check(A)
    g = grasp_function(A)
    assert len(g.pieces) == 1 and g.pieces[0].kind == "ramp"
    assert {p.feature.center for p in hB.pieces} == {(0, 0)}
    assert {p.feature.r2 for p in hB.pieces} == {F(1, 4)}
    assert any(isinstance(c, Real) and not c.is_rational() for a in B.arcs for c in a.frm)


def test_stadium_like_gp_part_off_centre_is_moved_to_the_origin():
    """Two semicircles of radius 1 about (0, 1) and (3, 1): B is the same
    stadium about O (semicircle centres (+-3/2, 0))."""
    A = part_from_dict({"name": "gp-stadium", "arcs": [
        {"center": [3, 1], "from": [3, 0], "to": [4, 1]}, {"center": [3, 1], "from": [4, 1], "to": [3, 2]},
        {"center": [0, 1], "from": [0, 2], "to": [-1, 1]}, {"center": [0, 1], "from": [-1, 1], "to": [0, 0]}]})
    B, hB = check(A, oracle=True)
    assert {p.feature.center for p in circle_pieces(hB)} == {(F(3, 2), 0), (F(-3, 2), 0)}
    assert {p.feature.r2 for p in circle_pieces(hB)} == {1}
    assert symmetry_centre(convex_hull(A)) == (F(3, 2), 1)


def test_facing_circles_of_different_radii():
    """An arc of radius sqrt(2) about O facing (across the part) an arc of
    radius 1 about (1/2, 0): on the common normal range theta in [0, 45] B
    has the arc about (-1/4, 0) of radius (sqrt(2) + 1)/2, whose ends are at
    normals where one of the two arcs ends: (1, 1) - ((1/2, 0) - n/sqrt(2)...)
    -- exact square roots, checked by the loader's exact radius test."""
    A = part_from_dict({"name": "two-circles", "points": [[-1, 0]], "arcs": [
        {"center": [0, 0], "from": [1, 1], "to": [-1, 1]},
        {"center": ["1/2", 0], "from": ["-1/2", 0], "to": ["1/2", -1]}]})
    B, hB = check(A, oracle=True)
    r2 = (3 + 2 * Real.sqrt(2)) / 4  # ((sqrt(2) + 1)/2)^2
    mid = [a for a in B.arcs if a.center == (F(-1, 4), 0)]
    assert mid and all(a.r2 == r2 for a in mid)
    assert any(p.feature.center in ((F(-1, 4), 0), (F(1, 4), 0)) for p in circle_pieces(hB))


def test_ramps_survive_the_symmetral():
    """Concentric facing arcs give a ramp (d constant); B keeps it: an arc
    about O of radius 1 (on the upper side) and radius 2 (below), both
    about the origin, plus two vertices."""
    A = part_from_dict({"name": "ramp", "points": [[-3, 0], [3, 0]], "arcs": [
        {"center": [0, 0], "from": [1, 0], "to": [0, 1]},
        {"center": [0, 0], "from": [0, -2], "to": [2, 0]},
        {"center": [0, 0], "from": [-2, 0], "to": [0, -2]}]})
    g = grasp_function(A)
    B, hB = check(A, oracle=True)
    assert g.ramps() == grasp_function(B).ramps()


def test_rational_curves_facing_vertices():
    """A circular sector (rational curve + apex) and a quarter ellipse with
    edges: every curve faces a vertex, so B lists translated half curves."""
    for A in (part_from_dict({"name": "sector", "sector": {"r": 2, "t": "1/2"}}),
              part_from_dict({"name": "qe", "points": [[0, 0]],
                              "curves": [{"x": "3*(1-t**2)/(1+t**2)", "y": "4*t/(1+t**2)", "t": [0, 1]}]})):
        B, hB = check(A, oracle=True)
        assert B.curves and any(isinstance(p.feature, ArcGeom) for p in hB.pieces)


def test_quarter_ellipse_by_hand():
    """The quarter ellipse (3 cos, 2 sin) with the corner (0, 0): the
    ellipse faces the corner, so B holds (e(t) - 0)/2 and its reflection, and
    the edges' pairs give the vertices +-(3/2, -1)."""
    A = part_from_dict({"name": "qe", "points": [[0, 0]],
                        "curves": [{"x": "3*(1-t**2)/(1+t**2)", "y": "4*t/(1+t**2)", "t": [0, 1]}]})
    d = symmetral_dict(A)
    assert sorted(map(tuple, d["points"])) == [("-3/2", "1"), ("3/2", "-1")]
    got = {(c["x"], c["y"]) for c in d["curves"]}
    assert got == {("(-3/2*t**2 + 3/2)/(t**2 + 1)", "(2*t)/(t**2 + 1)"),
                   ("(3/2*t**2 - 3/2)/(t**2 + 1)", "(-2*t)/(t**2 + 1)")}


@pytest.mark.parametrize("c", [(F(1, 3), F(-2)), (F(-7, 5), F(11, 4))])
def test_ellipse_centred_anywhere_is_translated_to_the_origin(c):
    cx, cy = c
    q = [("", "3*(1-t**2)/(1+t**2)", "", "4*t/(1+t**2)"), ("-", "3*(1-t**2)/(1+t**2)", "-", "4*t/(1+t**2)"),
         ("-", "6*t/(1+t**2)", "", "2*(1-t**2)/(1+t**2)"), ("", "6*t/(1+t**2)", "-", "2*(1-t**2)/(1+t**2)")]
    curves = [{"x": f"{cx} {sx or '+'} {x}", "y": f"{cy} {sy or '+'} {y}", "t": [0, 1]} for sx, x, sy, y in q]
    A = part_from_dict({"name": "ell", "curves": curves})
    assert symmetry_centre(convex_hull(A)) == c
    B, hB = check(A)
    E = part_from_dict({"ellipse": {"a": 3, "b": 2}})
    assert grasp_function(E) == grasp_function(B)


def test_polygon_symmetral_is_idempotent_and_symmetric():
    R = random.Random(3)
    for _ in range(5):
        pts = [[str(F(R.randint(-99, 99), R.randint(1, 9))), str(F(R.randint(-99, 99), R.randint(1, 9)))]
               for _ in range(12)]
        A = part_from_dict({"points": pts})
        B, hB = check(A)
        BB = symmetral(B)
        assert set(convex_hull(BB).vertices()) == set(hB.vertices())


# ------------------------------------------------------------ random GP parts

def random_gp(seed):
    """Random points and circular arcs with rational centres, radii and end
    points (rational points on circles: r ((1 - u^2)/(1 + u^2), 2u/(1 + u^2))
    turned by quarter turns)."""
    R = random.Random(seed)

    def q(a, b, d=8):
        return F(R.randint(a * d, b * d), d)
    arcs = []
    for _ in range(R.randint(1, 4)):
        c, r = (q(-3, 3), q(-3, 3)), q(1, 3, 4)
        u0, u1 = sorted((q(-1, 1, 4), q(-1, 1, 4)))
        if u0 == u1 or (u0, u1) == (-1, 1):  # no empty arc, no half circle
            continue
        k = R.randrange(4)

        def on(u):
            x, y = r * (1 - u * u) / (1 + u * u), r * 2 * u / (1 + u * u)
            for _ in range(k):
                x, y = -y, x
            return [str(c[0] + x), str(c[1] + y)]
        arcs.append({"center": [str(c[0]), str(c[1])], "from": on(u0), "to": on(u1)})
    pts = [[str(q(-4, 4)), str(q(-4, 4))] for _ in range(R.randint(0, 4))]
    if not arcs:  # the draw may give none: keep one circle
        arcs.append({"center": ["1/3", "-1/2"], "from": ["4/3", "-1/2"], "to": ["-4/15", "3/10"]})
    if len(pts) < 2:
        pts += [["-5", "-5"], ["5", "-4"]]
    return {"name": f"gp{seed}", "arcs": arcs, "points": pts}


@pytest.mark.parametrize("seed", range(16))
def test_random_gp_parts(seed):
    A = part_from_dict(random_gp(seed))
    check(A, oracle=seed < 6)


def test_random_gp_parts_exercise_circle_pairs():
    """The random family does contain circle-vertex and circle-circle pairs."""
    from exactgrasp.mechanics.diameter import contact_events
    kinds = set()
    for seed in range(16):
        for e in contact_events(convex_hull(part_from_dict(random_gp(seed)))):
            kinds.add((type(e.upper.feature).__name__, type(e.lower.feature).__name__))
    assert ("CircleArc", "CircleArc") in kinds and ("CircleArc", "Vertex") in kinds and ("Vertex", "CircleArc") in kinds


# ------------------------------------------------------------ refusals and CLI

QE = {"x": "3*(1-t**2)/(1+t**2)", "y": "4*t/(1+t**2)", "t": [0, 1]}


def test_curve_facing_circle_is_refused():
    A = part_from_dict({"curves": [QE], "arcs": [{"center": [0, 0], "from": [-2, 0], "to": [0, -2]}]})
    with pytest.raises(UnsupportedError, match="rational curve faces a circular arc.*offset curve"):
        symmetral(A)


def test_curve_facing_another_curve_is_refused():
    A = part_from_dict({"curves": [QE, {"x": "-(1-t**2)/(1+t**2)", "y": "-4*t/(1+t**2)", "t": [0, 1]}]})
    assert symmetry_centre(convex_hull(A)) is None
    with pytest.raises(UnsupportedError, match="faces another rational curve"):
        symmetral(A)


def test_cli_symmetral(tmp_path, capsys):
    from support import PNG_MAGIC, assert_one_line_error, run
    a = tmp_path / "a.json"
    a.write_text(json.dumps(random_gp(2)))
    out_b, png = tmp_path / "b.json", tmp_path / "b.png"
    code, out, err = run(capsys, "symmetral", str(a), "-o", str(out_b), "--plot", str(png), "--json")
    assert code == 0, err
    rep = json.loads(out)
    assert rep["verified"] and rep["centrally_symmetric"]
    assert png.read_bytes().startswith(PNG_MAGIC)
    # the written file is a part file every command reads
    code, out, err = run(capsys, "grasp", str(out_b), "--json")
    from exactgrasp.duality import from_pieces_json
    assert code == 0
    assert from_pieces_json(json.loads(out)) == from_pieces_json(rep)  # exact, not string, equality
    assert from_pieces_json(rep) == grasp_function(part_from_dict(random_gp(2)))
    # refusal: one line, exit 2, nothing written
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"curves": [QE], "arcs": [{"center": [0, 0], "from": [-2, 0], "to": [0, -2]}]}))
    out_c = tmp_path / "c.json"
    code, out, err = run(capsys, "symmetral", str(bad), "-o", str(out_c))
    assert code == 2 and out == "" and not out_c.exists()
    assert_one_line_error(err, "bad.json", "offset curve")


# ------------------------------------------------------------ Figure 6 on a GP part

def test_figure6_chain_on_a_gp_part_at_zero_friction():
    """A -> B -> C -> D for a GP part (the half disk with a corner cut by an
    edge): B = (A - A)/2 has A's grasp function; the dual of that function
    (C = Q', D = Q, built and verified by duality.dual from the function
    alone) has it too.  At zero friction Gamma_d is the grasp function
    itself, which needs no F (F on circular arcs is not used here)."""
    from exactgrasp.duality import dual
    A = part_from_dict({"name": "cut-half-disk", "points": [[1, 0], [-1, 0], ["1/2", "-1/2"]], "arcs": [
        {"center": [0, 0], "from": [1, 0], "to": [0, 1]},
        {"center": [0, 0], "from": [0, 1], "to": [-1, 0]}]})
    B, hB = check(A, oracle=True)
    g = grasp_function(A)
    r = dual(g, name="D")
    assert r.feasible and r.verified
    assert grasp_function(r.part_spec) == grasp_function(B) == g


def test_rational_curves_that_are_circles_become_arcs():
    """A lens of two circle arcs written as rational curves, facing each
    other (not centrally symmetric): each curve is recognised exactly as a
    circle arc (centre (0, -1), r^2 = 4 and centre (0, 1/2), r^2 = 1), so the
    facing pair gives B's arc about ((0, -1) - (0, 1/2))/2 = (0, -3/4) of
    radius (2 + 1)/2."""
    from exactgrasp.duality.symmetral import _circle_of
    up = {"x": "2*(1-t**2)/(1+t**2)", "y": "-1 + 4*t/(1+t**2)", "t": ["1/3", 3]}
    lo = {"x": "-(1-t**2)/(1+t**2)", "y": "1/2 - 2*t/(1+t**2)", "t": ["1/2", 2]}
    A = part_from_dict({"name": "lens", "curves": [up, lo]})
    assert [_circle_of(a) for a in A.curves] == [((0, -1), 4), ((0, F(1, 2)), 1)]
    assert _circle_of(part_from_dict({"curves": [QE]}).curves[0]) is None  # an ellipse is no circle
    assert symmetry_centre(convex_hull(A)) is None
    B, hB = check(A, oracle=True)
    assert B.curves == ()
    assert any(a.center == (0, F(-3, 4)) and a.r2 == F(9, 4) for a in B.arcs)
    assert any(p.feature.center == (0, F(-3, 4)) for p in circle_pieces(hB))
