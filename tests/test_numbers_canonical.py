"""Canonical printed forms (docs/number-grammar.md): one string per exact
value, whatever way the value was built, read back to the same value; equal
angles print equal strings across commands (a dual and its source)."""
import json
import os
import subprocess
import sys
from fractions import Fraction

import mpmath
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from exactgrasp.numbers import Orientation, Real
from exactgrasp.parts.expr import parse_number, parse_orientation
from support import assert_finishes

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SETTINGS = settings(max_examples=25, deadline=None, derandomize=True,
                    suppress_health_check=[HealthCheck.too_slow])

small = st.integers(-9, 9)
nonzero = small.filter(lambda v: v != 0)
radicand = st.sampled_from([2, 3, 5, 6, 7, 10, 13])


def _positive_scales():
    """Positive exact numbers of several kinds, to scale direction vectors by."""
    return [Real(Fraction(3, 7)), Real.sqrt(2), Real.sqrt(3) + 1, Real.root([-2, 0, 0, 1], 1, 2),
            Real.root([-1, -1, 0, 1], 1, 2) * Real.sqrt(5)]


# ------------------------------------------------------------ orientations

def test_issue_example_prints_the_integer_direction():
    s = Real.sqrt(10633313)
    o = Orientation(3232 * s / 10633313, 433 * s / 10633313)
    assert str(o) == "atan2(433, 3232)"
    assert str(Orientation(Fraction(3232, 7), Fraction(433, 7))) == "atan2(433, 3232)"


@SETTINGS
@given(x=small, y=small, k=st.integers(0, 4))
def test_rational_direction_scaled_by_any_positive_number(x, y, k):
    if x == 0 and y == 0:
        return
    g = Real(1) if k == 0 else _positive_scales()[k]
    a, b = Orientation(x, y), Orientation(g * x, g * y)
    assert a == b and str(a) == str(b)
    X, Y = b.direction()
    assert type(X) is int and type(Y) is int
    from math import gcd
    assert gcd(X, Y) == 1 and (X * y - Y * x) == 0 and X * x + Y * y > 0


@SETTINGS
@given(p=nonzero, q=nonzero, r=nonzero, D=radicand, k=st.integers(0, 4))
def test_algebraic_direction_scaled_by_any_positive_number(p, q, r, D, k):
    """(p, q + r sqrt D) times a positive number, with its coordinates built
    two ways, prints one string; the smaller-modulus coordinate is +-1."""
    sD = Real.sqrt(D)
    x, y = Real(p), q + r * sD
    g = _positive_scales()[k]
    a = Orientation(x, y)
    b = Orientation(x * g, y * g)
    c = Orientation(x * g * g, (y * g) * g)
    assert str(a) == str(b) == str(c)
    X, Y = a.direction()
    assert (abs(X) == 1) != (abs(Y) == 1)  # irrational slope: exactly one is +-1
    small_coord = X if abs(X) == 1 else Y
    other = Y if abs(X) == 1 else X
    assert abs(other) > 1 and isinstance(small_coord, int)
    # the direction is a positive multiple of (x, y): compare with mpmath
    mpmath.mp.dps = 50
    t = mpmath.atan2(mpmath.mpf(q) + r * mpmath.sqrt(D), p)
    T = mpmath.atan2(mpmath.mpf(float(Y)) if isinstance(Y, int) else _mp(Y), X if isinstance(X, int) else _mp(X))
    assert abs(t - T) < mpmath.mpf(10) ** -12


def _mp(v: Real):
    lo, hi = v.isolating_interval()
    v._ball(200)
    lo, hi = v.isolating_interval()
    return (mpmath.mpf(lo.numerator) / lo.denominator + mpmath.mpf(hi.numerator) / hi.denominator) / 2


@SETTINGS
@given(a=st.tuples(nonzero, nonzero), b=st.tuples(small, nonzero), D=radicand)
def test_sums_and_differences_print_like_direct_constructions(a, b, D):
    """(u + v) - v and u + (v - v) equal u: the strings agree."""
    sD = Real.sqrt(D)
    u = Orientation(a[0] + sD, Real(a[1]))
    v = Orientation(Real(b[0]), b[1] * sD + 1)
    w = (u + v) - v
    assert w == u and str(w) == str(u)
    assert str(u - u) == "atan2(0, 1)"
    assert hash(w) == hash(u)


@SETTINGS
@given(x=st.tuples(nonzero, nonzero), D=radicand, k=st.integers(0, 4))
def test_orientation_round_trip(x, D, k):
    o = Orientation(x[0] * _positive_scales()[k], x[1] + Real.sqrt(D))
    back = parse_orientation(str(o))
    assert back == o and str(back) == str(o)


def test_documented_examples():
    assert str(Orientation(Real.sqrt(6) / 2, Real.sqrt(2) / 2)) == "atan2(1, sqrt(3))"
    assert str(Orientation(1, Real.sqrt(3))) == "atan2(sqrt(3), 1)"
    assert str(Orientation(-Real.sqrt(2), -Real.sqrt(2))) == "atan2(-1, -1)"
    assert str(Orientation(0, Real.sqrt(2))) == "atan2(1, 0)"


# --------------------------------------------------------------- numbers

def _canonical_cell_by_definition(coeffs, value):
    """The dyadic cell of docs/number-grammar.md computed independently with
    mpmath: all real roots at 60 digits, smallest k >= 0 whose cell around
    the value holds no other real root."""
    mpmath.mp.dps = 60
    roots = sorted(float(0) + r.real for r in mpmath.polyroots(list(reversed(coeffs)), maxsteps=400, extraprec=400)
                   if abs(r.imag) < mpmath.mpf(10) ** -40)
    x = min(roots, key=lambda r: abs(r - value))
    k = 0
    while True:
        m = int(mpmath.floor(x * 2 ** k))
        if all(int(mpmath.floor(r * 2 ** k)) != m for r in roots if r is not x):
            return Fraction(m, 2 ** k), Fraction(m + 1, 2 ** k)
        k += 1


@pytest.mark.parametrize("coeffs, lo, hi", [
    ([-3, 0, 0, 1], Fraction(1442, 1000), Fraction(1443, 1000)),          # cube root of 3
    ([1, -3, 0, 1], Fraction(1, 3), Fraction(2, 5)),                      # 2 cos(4 pi / 9) region
    ([-1, 110, -2100, 10000], None, 1),                                    # clustered roots near 1/10
    ([-1, 110, -2100, 10000], None, 2),
    ([-2, 0, 0, 0, 0, 10 ** 30], Fraction(0), Fraction(1)),               # tiny
    ([-(10 ** 40), 0, 0, 1], Fraction(21544346900318), Fraction(21544346900319)),  # huge
    ([1, -1000, 0, 1], Fraction(1, 1000), Fraction(2, 1000)),             # a root near 1/1000
])
def test_root_interval_is_the_canonical_dyadic_cell(coeffs, lo, hi):
    import flint
    x = Real.root(coeffs, lo, hi) if lo is not None else Real.roots(flint.fmpz_poly(coeffs))[hi]
    text = str(x)
    assert text.startswith("root(")
    mpmath.mp.dps = 60
    value = mpmath.mpf(float(x))
    cell = _canonical_cell_by_definition(coeffs, value)
    assert text.endswith(f", {cell[0]}, {cell[1]})"), (text, cell)
    assert parse_number(text) == x


def test_equal_numbers_built_differently_print_equal():
    c = Real.root([-3, 0, 0, 1], 1, 2)
    ways = [c, Real.root([-3, 0, 0, 1], Fraction(14, 10), Fraction(15, 10)),
            Real.from_expression(lambda a: a * a * a * a / 3, (c,)),
            (c * c) * c / c / c,
            Real.root([-9, 0, 0, 0, 0, 0, 1], 0, 3) ** 2 / Real.root([-3, 0, 0, 1], 1, 2)]
    texts = {str(w) for w in ways}
    assert len(texts) == 1, texts
    s2 = Real.sqrt(2)
    quad = [s2 / 2, 1 / s2, Real.sqrt(Fraction(1, 2)), Real.root([-1, 0, 2], 0, 1), (s2 + 1) - 1 - s2 / 2]
    assert {str(q) for q in quad} == {"sqrt(2)/2"}


@SETTINGS
@given(c=st.lists(st.integers(-20, 20), min_size=4, max_size=6), k=st.integers(0, 5))
def test_number_round_trip_and_reprint(c, k):
    import flint
    f = flint.fmpz_poly(c)
    if f.degree() < 1:
        return
    roots = Real.roots(f)
    for x in roots:
        y = x + Fraction(k, 3)
        back = parse_number(str(y))
        assert back == y and str(back) == str(y)


# -------------------------------------------------------- across commands

def _cli(*argv):
    env = dict(os.environ, PYTHONPATH=ROOT)
    r = subprocess.run([sys.executable, "-m", "exactgrasp", *argv], capture_output=True, text=True, env=env,
                       timeout=600)
    assert r.returncode == 0, r.stderr
    return r.stdout


def test_dual_of_rational_heptagon_prints_its_source_strings(tmp_path):
    """The dual of a rational 7-gon under friction: the JSON strings of the
    dual's grasp function equal those of Gamma_d, in the dual command and in
    'grasp' run on the written dual file."""
    part = tmp_path / "p7.json"
    part.write_text(json.dumps({"polygon": [[0, 0], [5, -1], [9, 2], [10, 6], [7, 10], [2, 9], [-2, 4]]}))
    out = tmp_path / "dual.json"
    d = json.loads(_cli("dual", str(part), "--mu", "1/4", "--json", "-o", str(out)))
    assert d["feasible"] and d["verified"]

    def key(ps):
        return [(p["kind"], p["start"], p["end"], p["fixed"]) for p in ps]
    assert key(d["pieces"]) == key(d["dual_pieces"])
    g = json.loads(_cli("grasp", str(out), "--json"))
    assert key(g["pieces"]) == key(d["pieces"])
    # the integer directions, not scaled square roots
    assert all("sqrt" not in s for p in key(g["pieces"]) for s in p[1:] if s)


# ------------------------------------------------------------- time budgets

REGULAR = '{"regular_polygon": {"n": 12, "r": "sqrt(2)"}}'


@pytest.mark.parametrize("command", ["grasp", "plan"])
def test_irrational_regular_polygon_is_fast_and_prints_like_r_2(tmp_path, command):
    p1, p2 = tmp_path / "a.json", tmp_path / "b.json"
    p1.write_text(REGULAR)
    p2.write_text('{"regular_polygon": {"n": 12, "r": 2}}')
    script = (f"import sys; sys.path.insert(0, {ROOT!r}); from exactgrasp.cli import main; print('ready', flush=True); "
              f"sys.exit(main([{command!r}, {str(p1)!r}, '--json']))")
    assert_finishes(script, 10, f"{command} on a 12-gon of radius sqrt(2)")
    a, b = json.loads(_cli(command, str(p1), "--json")), json.loads(_cli(command, str(p2), "--json"))
    if command == "grasp":
        assert [(p["start"], p["fixed"]) for p in a["pieces"]] == [(p["start"], p["fixed"]) for p in b["pieces"]]
        assert a["pieces"][1]["start"] == "atan2(1, sqrt(3))"


CURVED = {
    "quartic": {"curves": [{"x": "t", "y": "t**4 - t**2", "t": [-2, 2]}]},
    "bowl": {"curves": [{"x": "t", "y": "t**4", "t": [-1, 1]}], "points": [[-1, 1], [1, 1]]},
    "arch": {"curves": [{"x": "-2*(1-t)**3 - 3*(1-t)**2*t + 3*(1-t)*t**2 + 2*t**3", "y": "9*t*(1-t)", "t": [0, 1]}],
             "polygon": [[-2, 0], [0, -2], [2, 0]]},
    "translated": {"polygon": [["sqrt(2)", "1/3"], ["3+sqrt(2)", "1/3"], ["2+sqrt(2)", "2+sqrt(3)"],
                               ["sqrt(2)", "1+sqrt(3)"]]},
}


@pytest.mark.parametrize("name, argv, budget", [
    ("quartic", ["grasp"], 10), ("quartic", ["plan"], 10),
    ("bowl", ["plan"], 10), ("bowl", ["plan", "--model", "deterministic", "--mu", "1/4"], 10),
    ("arch", ["grasp"], 10), ("arch", ["plan"], 10),
    ("translated", ["grasp"], 10), ("translated", ["plan", "--model", "deterministic", "--mu", "1/4"], 10),
    ("quartic", ["plan", "--model", "deterministic", "--mu", "1/4"], 60),
])
def test_curved_and_translated_parts_within_budget(tmp_path, name, argv, budget):
    p = tmp_path / f"{name}.json"
    p.write_text(json.dumps(CURVED[name]))
    script = (f"import sys; sys.path.insert(0, {ROOT!r}); from exactgrasp.cli import main; print('ready', flush=True); "
              f"sys.exit(main({[argv[0], str(p)] + argv[1:]!r}))")
    assert_finishes(script, budget, f"{' '.join(argv)} on the {name} part")
