"""Tests for part files: loading, validation, shorthands and built-in parts."""
import json
import time
from fractions import Fraction as F

import pytest

from exactgrasp.errors import DegeneratePartError, LimitExceededError, PartFileError
from exactgrasp.numbers import Real
from exactgrasp.parts import loader
from exactgrasp.parts.builtin import builtin_names, load_builtin, resolve_part
from exactgrasp.parts.loader import load_part, loads_part, part_from_dict
from exactgrasp.parts.model import PartSpec, RationalArc

TRIANGLE = [[0, 0], [1, 0], [0, 1]]


def write(tmp_path, content, name="part.json"):
    path = tmp_path / name
    if isinstance(content, (bytes, bytearray)):
        path.write_bytes(content)
    else:
        path.write_text(content if isinstance(content, str) else json.dumps(content))
    return path


def expect_error(path, cls=PartFileError, field=None, words=None):
    with pytest.raises(cls) as info:
        load_part(path)
    msg = str(info.value)
    assert str(path) in msg
    assert "\n" not in msg
    if field is not None:
        assert f"field '{field}'" in msg
        assert info.value.field == field
    if words is not None:
        assert words in msg
    return info.value


# --------------------------------------------------------------- good files

def test_polygon_file(tmp_path):
    path = write(tmp_path, {"name": "tri", "polygon": [[0, 0], ["3/2", 0], [1, "sqrt(3)"]]})
    spec = load_part(path)
    assert isinstance(spec, PartSpec)
    assert spec.name == "tri"
    assert spec.points == ((0, 0), (F(3, 2), 0), (1, Real.sqrt(3)))
    assert spec.curves == ()
    assert spec.source == str(path)


def test_name_defaults_to_stem(tmp_path):
    spec = load_part(write(tmp_path, {"polygon": TRIANGLE}, name="my-part.json"))
    assert spec.name == "my-part"
    assert part_from_dict({"polygon": TRIANGLE}).name == "part"


def test_curves_and_points(tmp_path):
    d = {"curves": [{"x": "3*(1-t**2)/(1+t**2)", "y": "(2*t)/(1+t**2)", "t": [0, "1/2"]},
                    {"x": "t", "y": 1, "t": ["-1", 1]}],
         "points": [[0, 0]], "description": "free text"}
    spec = load_part(write(tmp_path, d))
    assert spec.points == ((0, 0),)
    arc, seg = spec.curves
    assert isinstance(arc, RationalArc)
    assert arc.point(F(1, 3)) == (F(3) * (1 - F(1, 9)) / (1 + F(1, 9)), F(2, 3) / (1 + F(1, 9)))
    assert (arc.t0, arc.t1) == (0, F(1, 2))
    assert seg.point(F(-1, 2)) == (F(-1, 2), 1)


def test_geometry_keys_combine_in_order():
    spec = part_from_dict({"points": [[5, 5]], "polygon": TRIANGLE, "disk": {"r": 1}})
    assert spec.points == ((5, 5), (0, 0), (1, 0), (0, 1))
    assert len(spec.curves) == 4


def test_only_points_is_fine():
    assert part_from_dict({"points": TRIANGLE}).points == ((0, 0), (1, 0), (0, 1))


def test_utf8_bom_and_strings_with_spaces(tmp_path):
    text = '\ufeff{"polygon": [[" 0 ", "1 / 2"], [1, 0], [0, 1]]}'
    spec = load_part(write(tmp_path, text.encode("utf-8")))
    assert spec.points[0] == (0, F(1, 2))


# ---------------------------------------------------------------- shorthands

def _value(coeffs, t):
    return sum(F(c) * t ** k for k, c in enumerate(coeffs))


def _check_joined(arcs):
    for a, b in zip(arcs, arcs[1:] + arcs[:1]):
        assert a.point(a.t1) == b.point(b.t0)


SAMPLE_T = [F(0), F(1, 7), F(1, 3), F(1, 2), F(5, 6), F(1)]


@pytest.mark.parametrize("a, b", [(3, 2), ("1/2", "7/3"), (1, 1)])
def test_ellipse(a, b):
    spec = part_from_dict({"ellipse": {"a": a, "b": b}})
    a, b = F(a), F(b)
    assert spec.points == () and len(spec.curves) == 4
    for arc in spec.curves:
        for t in SAMPLE_T:
            x, y = arc.point(t)
            assert (x / a) ** 2 + (y / b) ** 2 == 1
    _check_joined(list(spec.curves))
    ends = {arc.point(arc.t0) for arc in spec.curves}
    assert ends == {(a, 0), (0, b), (-a, 0), (0, -b)}


def test_disk_arcs_join_exactly():
    spec = part_from_dict({"disk": {"r": "3/2"}})
    arcs = list(spec.curves)
    assert len(arcs) == 4
    _check_joined(arcs)
    for arc in arcs:
        for t in SAMPLE_T:
            x, y = arc.point(t)
            assert x * x + y * y == F(9, 4)
    # the four quarters cover the four quadrants in counter-clockwise order
    mids = [arc.point(F(1, 2)) for arc in arcs]
    assert [(x > 0, y > 0) for x, y in mids] == [(True, True), (False, True), (False, False), (True, False)]


@pytest.mark.parametrize("n", loader.REGULAR_POLYGON_SIDES)
@pytest.mark.parametrize("r", [1, "5/2", "sqrt(2)"])
def test_regular_polygon_exact(n, r):
    spec = part_from_dict({"regular_polygon": {"n": n, "r": r}})
    rr = Real(F(r)) if not str(r).startswith("sqrt") else Real.sqrt(2)
    pts = spec.points
    assert len(pts) == n and len(set(pts)) == n
    assert pts[0] == (rr, 0)
    side2 = None
    for (x, y), (u, v) in zip(pts, pts[1:] + pts[:1]):
        assert x * x + y * y == rr * rr
        d2 = (u - x) ** 2 + (v - y) ** 2
        side2 = d2 if side2 is None else side2
        assert d2 == side2
        assert x * v - y * u > 0  # counter-clockwise


def test_hexagon_builtin_vertices():
    pts = load_builtin("hexagon").points
    assert pts[1] == (F(1, 2), Real.sqrt(3) / 2)
    for x, y in pts:
        assert x * x + y * y == 1


def test_rectangle_and_square():
    spec = part_from_dict({"rectangle": {"w": 3, "h": "1/2"}})
    assert spec.points == ((F(-3, 2), F(-1, 4)), (F(3, 2), F(-1, 4)), (F(3, 2), F(1, 4)), (F(-3, 2), F(1, 4)))
    assert all(type(c) is not float for p in load_builtin("square").points for c in p)
    spec = part_from_dict({"rectangle": {"w": "sqrt(2)", "h": 2}})
    assert spec.points[2] == (Real.sqrt(2) / 2, 1)


def test_sector():
    spec = part_from_dict({"sector": {"r": 2, "t": "3/17"}})
    assert spec.points == ((0, 0),)
    (arc,) = spec.curves
    assert (arc.t0, arc.t1) == (F(-3, 17), F(3, 17))
    u = F(3, 17)
    assert arc.point(u) == (2 * (1 - u * u) / (1 + u * u), 4 * u / (1 + u * u))
    for t in (F(-3, 17), 0, F(1, 10), F(3, 17)):
        x, y = arc.point(t)
        assert x * x + y * y == 4
    assert arc.point(0) == (2, 0)


def test_stadium():
    spec = part_from_dict({"stadium": {"r": 1, "l": 2}})
    assert spec.points == ()
    right, left = spec.curves
    for arc, cx in ((right, 1), (left, -1)):
        for t in (F(-1), F(-1, 3), 0, F(1, 2), F(1)):
            x, y = arc.point(t)
            assert (x - cx) ** 2 + y ** 2 == 1
            assert (x - cx) * cx >= 0  # the outer half
    assert (right.point(-1), right.point(1)) == ((1, -1), (1, 1))
    assert (left.point(-1), left.point(1)) == ((-1, 1), (-1, -1))


# ------------------------------------------------------------------ errors

BAD_FILES = [
    # (content, error class, field, words)
    ('{"polygon": [[0,0],[1,0],[0,1]]', PartFileError, None, "invalid JSON at line 1, column"),
    ('{"polygon": [[0,0],\n [1,0] [0,1]]}', PartFileError, None, "line 2, column"),
    ("[1, 2]", PartFileError, None, "must be a JSON object"),
    ('"polygon"', PartFileError, None, "must be a JSON object"),
    ({"polygon": TRIANGLE, "colour": "red"}, PartFileError, "colour", "unknown key"),
    ({"name": "nothing"}, PartFileError, None, "no geometry"),
    ({"points": []}, PartFileError, None, "no points and no curves"),
    ('{"polygon": [[0,0],[1,0],[0,1]], "polygon": [[0,0],[1,0],[0,1]]}', PartFileError, None, "duplicate key"),
    ('{"polygon": [[0,0],[1,0],[0,NaN]]}', PartFileError, None, "NaN"),
    ({"name": 3, "polygon": TRIANGLE}, PartFileError, "name", "string"),
    ({"name": "", "polygon": TRIANGLE}, PartFileError, "name", "string"),
    ({"description": [], "polygon": TRIANGLE}, PartFileError, "description", "string"),
    # numbers
    ({"polygon": [[0, 0], [1, 0], ["abc", 1]]}, PartFileError, "polygon[2][0]", "'abc' is not an exact number"),
    ({"polygon": [[0, 0], [0.25, 0], [0, 1]]}, PartFileError, "polygon[1][0]", 'write it as a string "0.25"'),
    ({"polygon": [[0, 0], [1, 0], [0, "inf"]]}, PartFileError, "polygon[2][1]", "not finite"),
    ({"polygon": [[0, 0], [1, 0], [0, "NaN"]]}, PartFileError, "polygon[2][1]", "not finite"),
    ({"polygon": [[0, 0], [1, 0], [0, ""]]}, PartFileError, "polygon[2][1]", "empty expression"),
    ({"polygon": [[0, 0], [1, 0], [0, "1/0"]]}, PartFileError, "polygon[2][1]", "division by zero"),
    ({"polygon": [[0, 0], [1, 0], [0, "sqrt(-1)"]]}, PartFileError, "polygon[2][1]", "negative"),
    ({"polygon": [[0, 0], [1, 0], [0, True]]}, PartFileError, "polygon[2][1]", None),
    ({"polygon": [[0, 0], [1, 0], [0, None]]}, PartFileError, "polygon[2][1]", None),
    ({"polygon": [[0, 0], [1, 0], [1]]}, PartFileError, "polygon[2]", "list [x, y]"),
    ({"polygon": [[0, 0], [1, 0], {"x": 1}]}, PartFileError, "polygon[2]", "list [x, y]"),
    ({"polygon": "square"}, PartFileError, "polygon", "list of points"),
    ({"points": [[0, 0, 0]]}, PartFileError, "points[0]", "length 3"),
    # polygons
    ({"polygon": [[0, 0], [1, 1]]}, DegeneratePartError, "polygon", "at least 3 points"),
    ({"polygon": [[0, 0], [1, 1], [2, 2], ["-1/2", "-1/2"]]}, DegeneratePartError, "polygon", "collinear"),
    ({"polygon": [[1, 1], [1, 1], [1, 1]]}, DegeneratePartError, "polygon", "collinear"),
    ({"polygon": [[0, 0], [1, "sqrt(2)"], [3, "3*sqrt(2)"]]}, DegeneratePartError, "polygon", "collinear"),
    # curves
    ({"curves": {"x": "t"}}, PartFileError, "curves", "list of curves"),
    ({"curves": ["t"]}, PartFileError, "curves[0]", "object with keys x, y, t"),
    ({"curves": [{"x": "t", "y": "t", "t": [1, 0]}]}, PartFileError, "curves[0].t", "empty t-range"),
    ({"curves": [{"x": "t", "y": "t", "t": [1, 1]}]}, PartFileError, "curves[0].t", "empty t-range"),
    ({"curves": [{"x": "t", "y": "t", "t": [0]}]}, PartFileError, "curves[0].t", "two exact numbers"),
    ({"curves": [{"x": "t", "y": "t", "t": "0..1"}]}, PartFileError, "curves[0].t", "two exact numbers"),
    ({"curves": [{"x": "t", "y": "t", "t": [0, "abc"]}]}, PartFileError, "curves[0].t[1]", "not an exact number"),
    ({"curves": [{"x": "t", "y": "t", "t": [0, 0.5]}]}, PartFileError, "curves[0].t[1]", '"0.5"'),
    ({"curves": [{"x": "t", "y": "t", "t": [0, "sqrt(2)"]}]}, PartFileError, "curves[0].t[1]", "rational"),
    ({"curves": [{"x": "sin(t)", "y": "t", "t": [0, 1]}]}, PartFileError, "curves[0].x", "unknown function 'sin'"),
    ({"curves": [{"x": "t", "y": "s*t", "t": [0, 1]}]}, PartFileError, "curves[0].y", "unknown name 's'"),
    ({"curves": [{"x": "sqrt(2)*t", "y": "t", "t": [0, 1]}]}, PartFileError, "curves[0].x",
     "curve coefficients must be rational"),
    ({"curves": [{"x": "t^2", "y": "t", "t": [0, 1]}]}, PartFileError, "curves[0].x", "**"),
    ({"curves": [{"x": 0.5, "y": "t", "t": [0, 1]}]}, PartFileError, "curves[0].x", '"0.5"'),
    ({"curves": [{"x": "1/t", "y": "t", "t": [-1, 1]}]}, PartFileError, "curves[0]", "pole"),
    ({"curves": [{"x": "t", "y": "1/(t**2-1/4)", "t": [0, 1]}]}, PartFileError, "curves[0]", "pole"),
    ({"curves": [{"x": "t", "y": "1/(t-1)", "t": [0, 1]}]}, PartFileError, "curves[0]", "pole"),
    ({"curves": [{"x": "t", "y": "t", "t": [0, 1], "z": 0}]}, PartFileError, "curves[0].z", "unknown key"),
    ({"curves": [{"x": "t", "y": "t"}]}, PartFileError, "curves[0].t", "missing"),
    ({"curves": [{"x": 1, "y": "2/3", "t": [0, 1]}]}, PartFileError, "curves[0]", "both constant"),
    ({"curves": [{"x": "t**25", "y": "t", "t": [0, 1]}]}, LimitExceededError, "curves[0].x", "limit"),
    # shorthands
    ({"ellipse": {"a": -1, "b": 2}}, PartFileError, "ellipse.a", "positive"),
    ({"ellipse": {"a": 1, "b": 0}}, PartFileError, "ellipse.b", "positive"),
    ({"ellipse": {"a": "sqrt(2)", "b": 1}}, PartFileError, "ellipse.a", "rational"),
    ({"ellipse": {"a": 1}}, PartFileError, "ellipse.b", "missing"),
    ({"ellipse": {"a": 1, "b": 1, "c": 1}}, PartFileError, "ellipse.c", "unknown key"),
    ({"ellipse": [3, 2]}, PartFileError, "ellipse", "object with keys a, b"),
    ({"disk": {"r": 0}}, PartFileError, "disk.r", "positive"),
    ({"disk": {"r": "-1/2"}}, PartFileError, "disk.r", "positive"),
    ({"rectangle": {"w": "-1", "h": 1}}, PartFileError, "rectangle.w", "positive"),
    ({"rectangle": {"w": 1, "h": "1-sqrt(2)"}}, PartFileError, "rectangle.h", "positive"),
    ({"regular_polygon": {"n": 5, "r": 1}}, PartFileError, "regular_polygon.n", "3, 4, 6, 8, 12"),
    ({"regular_polygon": {"n": "7/2", "r": 1}}, PartFileError, "regular_polygon.n", "not supported"),
    ({"regular_polygon": {"n": 6, "r": -1}}, PartFileError, "regular_polygon.r", "positive"),
    ({"sector": {"r": 1, "t": 0}}, PartFileError, "sector.t", "positive"),
    ({"sector": {"r": 1, "t": 2}}, PartFileError, "sector.t", "at most 1"),
    ({"sector": {"r": 0, "t": "1/2"}}, PartFileError, "sector.r", "positive"),
    ({"stadium": {"r": 1, "l": 0}}, PartFileError, "stadium.l", "positive"),
    ({"stadium": {"r": -1, "l": 1}}, PartFileError, "stadium.r", "positive"),
]


@pytest.mark.parametrize("content, cls, field, words", BAD_FILES)
def test_bad_files(tmp_path, content, cls, field, words):
    expect_error(write(tmp_path, content), cls, field, words)


def test_json_error_position(tmp_path):
    err = expect_error(write(tmp_path, '{\n  "polygon": [[0, 0], [1, 0], [0, 1],]\n}'))
    assert "line 2, column" in str(err)


def test_missing_and_unreadable_files(tmp_path):
    expect_error(tmp_path / "nope.json", PartFileError, None, "cannot read")
    expect_error(tmp_path, PartFileError, None, "cannot read")  # a directory
    expect_error(write(tmp_path, b'{"name": "\xff"}'), PartFileError, None, "UTF-8")


def test_errors_without_a_file_name_the_field():
    with pytest.raises(PartFileError) as info:
        part_from_dict({"polygon": [[0, 0], [1, 0], ["abc", 1]]})
    assert str(info.value) == "field 'polygon[2][0]': 'abc' is not an exact number: unknown name 'abc'"
    with pytest.raises(PartFileError, match="^part.json: field 'polygon\\[2\\]\\[0\\]': 'abc' is not"):
        part_from_dict({"polygon": [[0, 0], [1, 0], ["abc", 1]]}, source="part.json")


def test_collinear_check_is_exact():
    # not collinear, but only by 10**-30: exact arithmetic sees it
    spec = part_from_dict({"polygon": [[0, 0], [1, 1], [2, "2 + 1e-30"]]})
    assert len(spec.points) == 3
    spec = part_from_dict({"polygon": [[0, 0], [1, "sqrt(2)"], [2, "2*sqrt(2) + 1e-20"]]})
    assert len(spec.points) == 3


# ------------------------------------------------------------------ limits

def _fast(fn):
    # CPU time of this process: a loaded machine (or a paused one) must not fail the test
    t = time.process_time()
    fn()
    assert time.process_time() - t < 1.0


def test_too_many_points(tmp_path):
    n = loader.MAX_POINTS + 1
    path = write(tmp_path, '{"points": [' + ",".join(["[0,0]"] * n) + "]}")
    _fast(lambda: expect_error(path, LimitExceededError, "points", "limit"))
    half = [[0, 0]] * (loader.MAX_POINTS // 2 + 1)
    with pytest.raises(LimitExceededError, match="in all"):
        part_from_dict({"points": half, "polygon": TRIANGLE + half})


def test_too_many_curves(tmp_path):
    curve = '{"x": "t", "y": "t", "t": [0, 1]}'
    path = write(tmp_path, '{"curves": [' + ",".join([curve] * (loader.MAX_CURVES + 1)) + "]}")
    _fast(lambda: expect_error(path, LimitExceededError, "curves", "limit"))


def test_file_too_large(tmp_path):
    path = tmp_path / "big.json"
    with open(path, "wb") as fh:
        fh.truncate(loader.MAX_FILE_BYTES + 1)  # sparse: nothing is read
    _fast(lambda: expect_error(path, LimitExceededError, None, "limit"))


def test_deeply_nested_json(tmp_path):
    path = write(tmp_path, '{"points": ' + "[" * 200_000 + "]" * 200_000 + "}")
    _fast(lambda: expect_error(path, LimitExceededError, None, "nested"))


def test_huge_numbers_in_files(tmp_path):
    digits = "9" * 10 ** 6
    for text in ('{"points": [[0, %s]]}' % digits, '{"points": [[0, "%s"]]}' % digits):
        path = write(tmp_path, text)
        _fast(lambda: expect_error(path, LimitExceededError, None, "limit"))
    path = write(tmp_path, '{"points": [[0, %s]]}' % ("9" * 1001))
    expect_error(path, LimitExceededError, "points[0][1]", "limit")
    path = write(tmp_path, '{"points": [[0, "%s"]]}' % ("(" * 5000 + "1" + ")" * 5000))
    _fast(lambda: expect_error(path, LimitExceededError, "points[0][1]", "limit"))


# ---------------------------------------------------------------- builtins

EXPECTED_BUILTINS = {"rectangle-2x1", "triangle", "square", "hexagon", "ellipse-3x2", "disk", "pie-40", "stadium"}


def test_builtin_names():
    names = builtin_names()
    assert EXPECTED_BUILTINS <= set(names)
    assert names == sorted(names)


@pytest.mark.parametrize("name", sorted(EXPECTED_BUILTINS))
def test_builtins_load(name):
    spec = load_builtin(name)
    assert spec.name.startswith(name)
    assert spec.points or spec.curves
    assert spec.source == f"builtin:{name}"


def test_builtin_contents():
    assert load_builtin("rectangle-2x1").points == ((0, 0), (2, 0), (2, 1), (0, 1))
    a, b, c = load_builtin("triangle").points
    sides = {(p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2 for p, q in ((a, b), (b, c), (c, a))}
    assert len(sides) == 3  # scalene
    pie = load_builtin("pie-40")
    assert pie.name == "pie-40"
    assert pie.points == ((0, 0),) and (pie.curves[0].t0, pie.curves[0].t1) == (F(-3, 17), F(3, 17))
    assert len(load_builtin("disk").curves) == 4
    assert len(load_builtin("stadium").curves) == 2
    x, y = load_builtin("ellipse-3x2").curves[0].point(F(1, 2))
    assert (x / 3) ** 2 + (y / 2) ** 2 == 1


def test_unknown_builtin():
    with pytest.raises(PartFileError, match="no-such-part"):
        load_builtin("no-such-part")


def test_resolve_part(tmp_path, monkeypatch):
    path = write(tmp_path, {"polygon": TRIANGLE}, name="disk")  # a file beats a built-in name
    assert resolve_part(path).points == ((0, 0), (1, 0), (0, 1))
    assert resolve_part(str(path)).name == "disk"
    monkeypatch.chdir(tmp_path / "..")
    assert resolve_part("hexagon") == load_builtin("hexagon")
    with pytest.raises(PartFileError) as info:
        resolve_part("definitely-not-a-part.json")
    assert "definitely-not-a-part.json" in str(info.value)
    assert "hexagon" in str(info.value)  # lists the built-ins


def test_loads_part_names_source():
    with pytest.raises(PartFileError, match="^mem: "):
        loads_part("{", source="mem")
