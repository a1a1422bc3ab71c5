"""Fuzz the part-file reader (hypothesis): arbitrary JSON-ish values and
mutated valid part files go through :func:`exactgrasp.parts.loader.loads_part`
and through ``exactgrasp grasp FILE``.  No input may reach a traceback or an
internal error; every refusal is exactly one line naming the file, the field
and the problem (``FILE: field 'F': problem``), with exit status 2.
"""
from __future__ import annotations

import json
import re
from fractions import Fraction

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from exactgrasp.errors import ExactGraspError, PartFileError
from exactgrasp.parts.loader import loads_part

from support import assert_one_line_error, run

SETTINGS = settings(max_examples=120, deadline=None, derandomize=True, database=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])

VALID = [
    {"name": "tri", "polygon": [[0, 0], [1, 0], ["1/2", "sqrt(3)/2"]]},
    {"polygon": [[0, 0], [4, 0], ["3/2", 3]], "points": [[1, 1]]},
    {"name": "D", "curves": [{"x": "(1 - t**2)/(1 + t**2)", "y": "2*t/(1 + t**2)", "t": [-1, 1]}],
     "points": [[0, 0]]},
    {"ellipse": {"a": 3, "b": "2"}},
    {"rectangle": {"w": "2", "h": 1}},
    {"regular_polygon": {"n": 6, "r": 1}},
    {"disk": {"r": "1/2"}},
    {"sector": {"r": 1, "t": "3/17"}},
    {"stadium": {"r": 1, "l": 2}},
]

TOKENS = ["0", "1", "-1", "1/2", "0.25", "1e-3", "t", "x", "sqrt(2)", "root(x**2 - 2, 1, 2)", "(", ")", "+", "-",
          "*", "/", "**", "^", ",", "inf", "nan", "sqrt(", "root(", "1e999", "10**64", "t**-2", " ", "\u00e9",
          "\ud800", "9" * 30]

numberish = st.one_of(
    st.integers(min_value=-10 ** 6, max_value=10 ** 6),
    st.floats(allow_nan=True, allow_infinity=True),
    st.booleans(), st.none(),
    st.lists(st.sampled_from(TOKENS), max_size=8).map("".join),
    st.text(max_size=12),
)
jsonish = st.recursive(numberish, lambda kids: st.one_of(
    st.lists(kids, max_size=5),
    st.dictionaries(st.sampled_from(["name", "polygon", "points", "curves", "ellipse", "rectangle", "disk",
                                     "sector", "stadium", "regular_polygon", "x", "y", "t", "a", "b", "r", "n",
                                     "w", "h", "l", "description", "zzz"]), kids, max_size=5)), max_leaves=20)

ONE_LINE = re.compile(r"^exactgrasp: error: [^\n]+$")


def _check_refusal(e: ExactGraspError, source):
    msg = str(e)
    assert "\n" not in msg and msg.strip() == msg and msg, repr(msg)
    assert msg.startswith(f"{source}: "), msg
    if isinstance(e, PartFileError) and getattr(e, "field", None) is not None:
        assert f"field '{e.field}'" in msg or f'field "{e.field}"' in msg, msg


def _load(text, source="fuzz.json"):
    try:
        return loads_part(text, source=source)
    except ExactGraspError as e:
        _check_refusal(e, source)
        return None


@SETTINGS
@given(jsonish)
def test_arbitrary_json_values(value):
    _load(json.dumps(value))


@SETTINGS
@given(st.dictionaries(st.sampled_from(["name", "polygon", "points", "curves", "ellipse", "disk", "sector"]),
                       jsonish, min_size=1, max_size=3))
def test_arbitrary_part_like_objects(value):
    _load(json.dumps(value))


@SETTINGS
@given(st.text(max_size=60))
def test_arbitrary_text(text):
    _load(text)


def _paths(obj, prefix=()):
    yield prefix
    if isinstance(obj, dict):
        for k, v in obj.items():
            yield from _paths(v, prefix + (k,))
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            yield from _paths(v, prefix + (i,))


def _replace(obj, path, new):
    if not path:
        return new
    obj = json.loads(json.dumps(obj))
    cur = obj
    for p in path[:-1]:
        cur = cur[p]
    cur[path[-1]] = new
    return obj


@st.composite
def mutated(draw):
    base = draw(st.sampled_from(VALID))
    paths = list(_paths(base))
    path = draw(st.sampled_from(paths))
    new = draw(jsonish)
    return base, path, _replace(base, path, new)


@SETTINGS
@given(mutated())
def test_mutated_valid_part_files(case):
    _base, path, obj = case
    _load(json.dumps(obj))


@settings(max_examples=60, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(case=mutated())
def test_mutated_files_through_the_command_line(case, tmp_path_factory, capsys):
    _base, path, obj = case
    f = tmp_path_factory.mktemp("fuzz") / "part.json"
    f.write_text(json.dumps(obj))
    try:
        spec = loads_part(json.dumps(obj), source=str(f))
    except ExactGraspError:
        spec = None
    if spec is not None and (spec.curves or any(not isinstance(c, (int, Fraction)) for p in spec.points
                                                for c in p)):
        return  # valid curved or irrational parts: their run time is not the reader's business
    code, out, err = run(capsys, "grasp", str(f))
    assert code in (0, 2), err
    if code == 2:
        assert_one_line_error(err, str(f))
        assert out == ""
    else:
        assert err == "" and out.startswith("part: ")


@pytest.mark.parametrize("text, field", [
    ('{"polygon": [[0, 0], [1, 0], [0, "1/0"]]}', "polygon[2][1]"),
    ('{"polygon": [[0, 0], [1, 0], [0, 1.5]]}', "polygon[2][1]"),
    ('{"curves": [{"x": "t", "y": "t^2", "t": [0, 1]}]}', "curves[0].y"),
    ('{"curves": [{"x": "t", "y": "t", "t": [1, 0]}]}', "curves[0].t"),
    ('{"ellipse": {"a": 1}}', "ellipse.b"),
    ('{"disk": {"r": "sqrt(2)"}}', "disk.r"),
    ('{"polygon": [[0, 0], [1, 0], ["root(x**2 - 2, 2, 3)", 1]]}', "polygon[2][0]"),
    ('{"name": 3, "polygon": [[0, 0], [1, 0], [0, 1]]}', "name"),
])
def test_refusals_name_file_field_and_problem(text, field, tmp_path, capsys):
    f = tmp_path / "bad.json"
    f.write_text(text)
    code, out, err = run(capsys, "grasp", str(f))
    assert code == 2
    assert_one_line_error(err, str(f), f"field '{field}'")
