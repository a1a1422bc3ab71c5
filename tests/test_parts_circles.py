"""Circular arcs in part files ("arcs"): exact hull, contact events and the
grasp function, checked against the same circle as a rational "curves"
parametrisation and against translation invariance with algebraic centres."""
from fractions import Fraction as Q
import random

import pytest

from exactgrasp.errors import PartFileError
from exactgrasp.mechanics.grasp import grasp_function
from exactgrasp.parts.loader import part_from_dict


def _quarters(cx, cy, r):
    """The circle about (cx, cy) of rational radius r as four arcs, and as
    four rational quarter curves (x = r(1-t^2)/(1+t^2), y = 2rt/(1+t^2))."""
    P = [(r, 0), (0, r), (-r, 0), (0, -r)]
    arcs = [{"center": [str(cx), str(cy)], "from": [str(cx + P[i][0]), str(cy + P[i][1])],
             "to": [str(cx + P[(i + 1) % 4][0]), str(cy + P[(i + 1) % 4][1])]} for i in range(4)]
    c, s = f"{r}*(1-t**2)/(1+t**2)", f"{r}*2*t/(1+t**2)"
    curves = [{"x": f"({cx})+{c}", "y": f"({cy})+{s}", "t": [0, 1]},
              {"x": f"({cx})-{s}", "y": f"({cy})+{c}", "t": [0, 1]},
              {"x": f"({cx})-{c}", "y": f"({cy})-{s}", "t": [0, 1]},
              {"x": f"({cx})+{s}", "y": f"({cy})-{c}", "t": [0, 1]}]
    return arcs, curves


@pytest.mark.parametrize("seed", range(6))
def test_circle_arcs_equal_rational_curves(seed):
    rnd = random.Random(seed)
    cx, cy = Q(rnd.randint(-9, 9), rnd.randint(1, 5)), Q(rnd.randint(-9, 9), rnd.randint(1, 5))
    r = Q(rnd.randint(1, 6), rnd.randint(1, 3))
    pts = [[str(cx + Q(rnd.randint(-40, 40), 10)), str(cy + Q(rnd.randint(-40, 40), 10))] for _ in range(3)]
    arcs, curves = _quarters(cx, cy, r)
    # drop one quarter from each description: a genuinely partial circle
    k = rnd.randrange(4)
    arcs, curves = arcs[:k] + arcs[k + 1:], curves[:k] + curves[k + 1:]
    g1 = grasp_function(part_from_dict({"arcs": arcs, "points": pts}))
    g2 = grasp_function(part_from_dict({"curves": curves, "points": pts}))
    assert g1 == g2


def test_translation_by_algebraic_vector_keeps_the_grasp_function():
    # the grasp function does not depend on where the part is: shifting a
    # rational part with arcs by (sqrt 2, sqrt 3) must give the same function
    arcs, _ = _quarters(0, 0, 1)
    arcs = arcs[:3]
    pts = [["5/4", "-1/7"], ["1/2", "-5/3"]]
    base = grasp_function(part_from_dict({"arcs": arcs, "points": pts}))

    def sh(p):
        return [f"{p[0]} + sqrt(2)", f"{p[1]} + sqrt(3)"]

    moved = {"arcs": [{k: sh(a[k]) for k in ("center", "from", "to")} for a in arcs],
             "points": [sh(p) for p in pts]}
    assert grasp_function(part_from_dict(moved)) == base


def test_same_centre_arcs_give_ramps():
    # a disk as two half... four arcs about the origin: one full ramp; with a
    # point outside, the arcs facing each other about the same centre are ramps
    arcs, _ = _quarters(0, 0, 2)
    g = grasp_function(part_from_dict({"arcs": arcs}))
    assert len(g.pieces) == 1 and g.pieces[0].kind == "ramp"
    g = grasp_function(part_from_dict({"arcs": arcs, "points": [[3, 0], [-3, 0]]}))
    assert {p.kind for p in g.pieces} == {"step", "ramp"}


@pytest.mark.parametrize("arc, msg", [
    ({"center": [0, 0], "from": [1, 0], "to": [0, 2]}, "not on one circle"),
    ({"center": [0, 0], "from": [0, 1], "to": [1, 0]}, "counter-clockwise"),
    ({"center": [0, 0], "from": [1, 0], "to": [-1, 0]}, "less than 180"),
    ({"center": [0, 0], "from": [0, 0], "to": [0, 0]}, "radius is zero"),
    ({"center": [0, 0], "from": [1, 0]}, "missing"),
])
def test_bad_arcs_one_line_errors(arc, msg):
    with pytest.raises(PartFileError) as e:
        part_from_dict({"arcs": [arc], "points": [[5, 5]]}, source="bad.json")
    text = str(e.value)
    assert "\n" not in text and "bad.json" in text and "arcs[0]" in text and msg in text


def test_algebraic_radius_checked_exactly():
    # |from - c|^2 = 2 = |to - c|^2 with to = (0, sqrt 2): accepted; a radius off by
    # an irrational hair is rejected
    ok = {"center": [0, 0], "from": [1, 1], "to": [0, "sqrt(2)"]}
    part_from_dict({"arcs": [ok], "points": [[0, 0]]})
    bad = {"center": [0, 0], "from": [1, 1], "to": [0, "sqrt(2) + 1/10**6"]}
    with pytest.raises(PartFileError):
        part_from_dict({"arcs": [bad], "points": [[0, 0]]})


def test_circle_arcs_with_rational_curves_work(tmp_path, capsys):
    """Once refused; now a hull of circles, curves and edges (tests/test_parts_mixed.py)."""
    from support import run
    p = tmp_path / "mix.json"
    p.write_text('{"arcs": [{"center": [0,0], "from": [1,0], "to": [0,1]}], '
                 '"curves": [{"x": "t", "y": "t-2", "t": [0,1]}]}')
    code, out, err = run(capsys, "grasp", str(p))
    assert code == 0 and err == ""
