"""Tests for the whitelisted expression parser (exactgrasp.parts.expr)."""
import sys
import time
from fractions import Fraction as F

import pytest

from exactgrasp.numbers import Real
from exactgrasp.parts import expr
from exactgrasp.parts.expr import ExprError, ExprLimitError, parse_number, parse_rational_function

SQRT2, SQRT3 = Real.sqrt(2), Real.sqrt(3)


# ------------------------------------------------------------ exact numbers

@pytest.mark.parametrize("text, expected", [
    (7, 7),
    (-12, -12),
    ("3", 3),
    ("-3/2", F(-3, 2)),
    ("0.25", F(1, 4)),
    ("-1.5", F(-3, 2)),
    (".5", F(1, 2)),
    ("5.", 5),
    ("007", 7),
    ("1e-3", F(1, 1000)),
    ("2.5E+2", 250),
    ("  1 /  3 ", F(1, 3)),
    ("2*3+4", 10),
    ("2-3-4", -5),
    ("12/3/2", 2),
    ("-2**2", -4),
    ("(-2)**2", 4),
    ("2**3**2", 512),
    ("2**-2", F(1, 4)),
    ("(2/3)**-3", F(27, 8)),
    ("--3", 3),
    ("+-+3", -3),
    ("0**0", 1),
    ("sqrt(9/4)", F(3, 2)),
    ("sqrt(2)*sqrt(2)", 2),
    ("root(2*x - 1, 0, 1)", F(1, 2)),
])
def test_rational_values(text, expected):
    v = parse_number(text)
    assert v == expected
    assert not isinstance(v, Real)  # rationals come back as int / Fraction


def test_result_types():
    assert type(parse_number("4/2")) is int
    assert type(parse_number("0.25")) is F
    assert isinstance(parse_number("sqrt(2)"), Real)
    assert parse_number(F(6, 3)) == 2 and type(parse_number(F(6, 3))) is int
    assert parse_number(SQRT2) is SQRT2
    assert type(parse_number(Real(F(1, 2)))) is F


def test_irrational_values():
    assert parse_number("sqrt(2)/3") ** 2 == F(2, 9)
    assert parse_number("sqrt(2)/3") == SQRT2 / 3
    assert parse_number("1 - sqrt(3)/2") == 1 - SQRT3 / 2
    assert parse_number("(1+sqrt(2))**2") == 3 + 2 * SQRT2
    assert parse_number("1/(1+sqrt(2))") == SQRT2 - 1
    assert parse_number("sqrt(2)+sqrt(3)") == SQRT2 + SQRT3
    assert parse_number("sqrt(sqrt(2))") ** 4 == 2
    cube = parse_number("root(x**3 - 3, 1, 2)")
    assert cube ** 3 == 3 and 1 < cube < 2
    assert parse_number("root(x**2 - 2, -2, 0)") == -SQRT2
    assert parse_number("root(x**2/2 - 1, 0, 2)") == SQRT2  # rational coefficients are fine


@pytest.mark.parametrize("r", [
    SQRT2,
    Real.sqrt(F(3, 4)),
    1 - SQRT3 / 2,
    -2 * SQRT2 / 3,
    F(5, 3) + 7 * Real.sqrt(11) / 4,
    SQRT2 + SQRT3,
    Real.root([-3, 0, 0, 1], 1, 2),
    Real.root([1, -3, 0, 1], 0, 1),
    Real.root([1, -3, 0, 1], -2, -1),
    Real.root([-2, 0, 0, 0, 1], 0, 2),
    Real(F(-7, 3)),
])
def test_round_trip(r):
    back = parse_number(str(r))
    assert back == r
    assert str(back) == str(r)


@pytest.mark.parametrize("text, words", [
    ("abc", "unknown name 'abc'"),
    ("inf", "not finite"),
    ("-Infinity", "not finite"),
    ("NaN", "not finite"),
    ("", "empty expression"),
    ("   ", "empty expression"),
    ("1/0", "division by zero"),
    ("1/(1-1)", "division by zero"),
    ("(2-2)**-1", "division by zero"),
    ("sqrt(-2)", "square root of a negative number"),
    ("sqrt(1-sqrt(3))", "square root of a negative number"),
    ("2^3", "write powers with **"),
    ("1 2", "unexpected number 2"),
    ("2t", "unexpected 't'"),
    ("1.2.3", "unexpected"),
    ("3 +", "unexpected the end"),
    ("*3", "unexpected '*'"),
    ("()", "unexpected ')'"),
    ("(1", "expected ')'"),
    ("sqrt(2", "expected ')'"),
    ("sqrt()", "unexpected ')'"),
    ("sqrt", "unknown name 'sqrt'"),
    ("cos(1)", "unknown function 'cos'"),
    ("pi", "unknown name 'pi'"),
    ("t", "unknown name 't'"),
    ("2**sqrt(2)", "exponents must be integer constants"),
    ("2**(1/2)", "exponents must be integer constants"),
    ("2**t", "exponents must be integer constants"),
    ("root(x**2 - 2, 0, 1)", "0 real roots"),
    ("root(x**2 - 2, -2, 2)", "2 real roots"),
    ("root(x**2 - 2, 2, 1)", "lo < hi"),
    ("root(x**2 - 2, 1)", "expected ','"),
    ("root(x**2 - 2, sqrt(2), 3)", "must be rational"),
    ("root(1/x, 0, 1)", "must be a polynomial in x"),
    ("root(x - y, 0, 1)", "unknown name 'y'"),
    ("root(0*x, 0, 1)", "non-zero polynomial"),
    ("1 # 2", "unexpected character '#'"),
    ("\u0663", "unexpected character"),  # an Arabic-Indic digit is not an ASCII digit
    ("__import__(os)", "unknown function '__import__'"),
    ("__import__('os')", "unexpected character"),
    ("t.real", "unexpected"),
])
def test_bad_numbers(text, words):
    with pytest.raises(ExprError) as info:
        parse_number(text)
    assert words in str(info.value)
    assert "is not an exact number" in str(info.value)
    assert not isinstance(info.value, ExprLimitError)


def test_bad_json_values():
    with pytest.raises(ExprError, match='write it as a string "0.25"'):
        parse_number(0.25)
    with pytest.raises(ExprError, match='"1e-07"'):
        parse_number(1e-7)
    with pytest.raises(ExprError, match="not finite"):
        parse_number(float("inf"))
    with pytest.raises(ExprError, match="not finite"):
        parse_number(float("nan"))
    for bad in (True, False, None, [1, 2], {"a": 1}):
        with pytest.raises(ExprError):
            parse_number(bad)
    assert issubclass(ExprError, ValueError)


# ------------------------------------------------------------------ limits

def _refused_fast(fn, arg, cls=ExprLimitError):
    t = time.process_time()
    with pytest.raises(cls) as info:
        fn(arg)
    assert time.process_time() - t < 1.0
    assert "limit" in str(info.value)
    return info.value


def test_deep_parentheses_refused_fast():
    _refused_fast(parse_number, "(" * 10_000 + "1" + ")" * 10_000)
    _refused_fast(parse_number, "(" * 4999 + "1" + ")" * 4999)  # within the text length
    _refused_fast(parse_rational_function, "(" * 4999 + "t" + ")" * 4999)
    _refused_fast(parse_number, "sqrt(" * 200 + "2" + ")" * 200)
    assert parse_number("(" * expr.MAX_DEPTH + "1" + ")" * expr.MAX_DEPTH) == 1
    _refused_fast(parse_number, "(" * (expr.MAX_DEPTH + 1) + "1" + ")" * (expr.MAX_DEPTH + 1))


def test_huge_numbers_refused_fast():
    _refused_fast(parse_number, "9" * 10 ** 6)
    _refused_fast(parse_number, 10 ** (10 ** 6))
    _refused_fast(parse_number, "9" * (expr.MAX_LITERAL_DIGITS + 1))
    _refused_fast(parse_number, 10 ** expr.MAX_LITERAL_DIGITS)
    assert parse_number("9" * expr.MAX_LITERAL_DIGITS) == 10 ** expr.MAX_LITERAL_DIGITS - 1
    assert parse_number("0." + "0" * 998 + "1") == F(1, 10 ** 999)
    _refused_fast(parse_number, "1e1001")
    _refused_fast(parse_number, "1e99999999999999999999")


def test_long_text_refused():
    _refused_fast(parse_number, "1" + "+1" * 5000)
    assert parse_number("1" + "+1" * 4999) == 5000  # 9999 characters: a flat sum does not recurse


def test_exponent_and_size_limits():
    assert parse_number("2**64") == 2 ** 64
    assert parse_number("2**-64") == F(1, 2 ** 64)
    _refused_fast(parse_number, "2**65")
    _refused_fast(parse_number, "2**-65")
    _refused_fast(parse_number, "2**2**2**2**2")  # 2**65536
    _refused_fast(parse_number, "2**" * 3000 + "2")
    _refused_fast(parse_number, "((" + "9" * 1000 + ")**64)**64")
    _refused_fast(parse_number, "*".join(["9" * 1000] * 9))


def test_algebraic_limits():
    ok = "+".join(f"sqrt({p})" for p in (2, 3, 5, 7, 11, 13))  # degree 64
    assert parse_number(ok).degree == 64
    _refused_fast(parse_number, ok + "+sqrt(17)")
    _refused_fast(parse_number, "sqrt(" * 7 + "2" + ")" * 7)
    _refused_fast(parse_number, f"root(x**{expr.MAX_ROOT_DEGREE + 1} - 2, 1, 2)")
    assert parse_number(f"root(x**{expr.MAX_ROOT_DEGREE} - 2, 1, 2)") ** expr.MAX_ROOT_DEGREE == 2


def test_no_recursion_error_with_small_stack():
    """Nesting is bounded well below the interpreter's recursion limit."""
    old = sys.getrecursionlimit()
    sys.setrecursionlimit(max(old, 1000))
    try:
        for text in ("(" * 100 + "1" + ")" * 100, "-" * 9000 + "1", "1**" * 99 + "1",
                     "sqrt(" * 5 + "2" + ")" * 5):
            parse_number(text)
        parse_rational_function("(" * 100 + "t" + ")" * 100)
    finally:
        sys.setrecursionlimit(old)


# -------------------------------------------------------- rational functions

@pytest.mark.parametrize("text, num, den", [
    ("3*(1-t**2)/(1+t**2)", [3, 0, -3], [1, 0, 1]),
    ("(2*t)/(1+t**2)", [0, 2], [1, 0, 1]),
    ("t", [0, 1], [1]),
    ("0", [0], [1]),
    (5, [5], [1]),
    ("-t**2", [0, 0, -1], [1]),
    ("0.5*t - 1/3", [F(-1, 3), F(1, 2)], [1]),
    ("(t/2)/(1/3)", [0, F(3, 2)], [1]),
    ("1/(2*t+4)", [F(1, 2)], [2, 1]),
    ("t/t", [1], [1]),
    ("(1-t**2)/(1-t)", [1, 1], [1]),
    ("t**-2", [1], [0, 0, 1]),
    ("(1+t)**2 - 2*t", [1, 0, 1], [1]),
    ("t**30/t**10", [0] * 20 + [1], [1]),
    ("sqrt(4)*t", [0, 2], [1]),
    ("root(x**2 - 9, 0, 4)*t", [0, 3], [1]),
    ("1e-3*t", [0, F(1, 1000)], [1]),
    ("(1/(1/t))", [0, 1], [1]),
])
def test_rational_functions(text, num, den):
    assert parse_rational_function(text) == ([F(c) for c in num], [F(c) for c in den])


def test_rational_function_values():
    n, d = parse_rational_function("(t+1)**3/(t-2)**2 - 1/t + 3")

    def value(coeffs, t):
        return sum(c * t ** k for k, c in enumerate(coeffs))

    for t in (F(1, 3), F(5, 7), F(-9, 4), F(7)):
        assert value(n, t) / value(d, t) == (t + 1) ** 3 / (t - 2) ** 2 - 1 / t + 3
    assert d[-1] == 1  # monic denominator


def test_other_variable():
    assert parse_rational_function("x**2 - 2", var="x") == ([F(-2), F(0), F(1)], [F(1)])
    with pytest.raises(ExprError, match="unknown name 'x'"):
        parse_rational_function("x**2 - 2")


@pytest.mark.parametrize("text, words", [
    ("sqrt(2)*t", "curve coefficients must be rational"),
    ("t + root(x**3 - 3, 1, 2)", "curve coefficients must be rational"),
    ("t/sqrt(3)", "curve coefficients must be rational"),
    ("u + t", "unknown name 'u'"),
    ("sin(t)", "unknown function 'sin'"),
    ("sqrt(t)", "sqrt() of an expression in t"),
    ("sqrt(t**2)", "sqrt() of an expression in t"),
    ("(2*t)/(1+t^2)", "write powers with **"),
    ("1/(t-t)", "division by zero"),
    ("(t-t)**-2", "division by zero"),
    ("t**t", "exponents must be integer constants"),
    ("t**(1/2)", "exponents must be integer constants"),
    ("2t", "unexpected 't'"),
    ("", "empty expression"),
    ("inf*t", "not finite"),
])
def test_bad_rational_functions(text, words):
    with pytest.raises(ExprError) as info:
        parse_rational_function(text)
    assert words in str(info.value)
    assert not isinstance(info.value, ExprLimitError)


def test_rational_function_limits():
    assert len(parse_rational_function("t**24")[0]) == 25
    assert len(parse_rational_function("1/(1+t**24)")[1]) == 25
    for text in ("t**25", "1/(1+t**25)", "(1+t)**64", "((1+t)**8)**8", "t**65/t**60"):
        _refused_fast(parse_rational_function, text)
    _refused_fast(parse_rational_function, "*".join(["(t+1/3)"] * 200))
    _refused_fast(parse_rational_function, "+".join(f"1/(t+{k})" for k in range(1, 200)))
    _refused_fast(parse_rational_function, "((" + "9" * 1000 + "*t+1)**16)**4")
    _refused_fast(parse_rational_function, "t" * 10_001)
    # a big cancellation inside the limits is fine
    text = "(" + "*".join(["(t+1/3)"] * 60) + ")/(" + "*".join(["(t+1/3)"] * 59) + ")"
    assert parse_rational_function(text) == ([F(1, 3), F(1)], [F(1)])


def test_rational_function_rejects_floats():
    with pytest.raises(ExprError, match='"0.5"'):
        parse_rational_function(0.5)
    with pytest.raises(ExprError):
        parse_rational_function(True)


def test_orientation_strings_read_back_exactly():
    """Every exact angle the library writes reads back to the same angle."""
    from exactgrasp import convex_hull, frictional_orientations, grasp_function
    from exactgrasp.parts.builtin import load_builtin
    from exactgrasp.parts.expr import parse_orientation

    seen = 0
    for name, mu in (("pie-40", "1/4"), ("ellipse-3x2", "1/4"), ("hexagon", "1/5"), ("triangle", "1/3")):
        h = convex_hull(load_builtin(name))
        g = grasp_function(h)
        angles = [p.start for p in g.pieces] + [p.fixed for p in g.steps()]
        F = frictional_orientations(h, mu)
        angles += [a for iv in F.intervals for a in iv]
        for o in angles:
            back = parse_orientation(str(o))
            assert back == o
            seen += 1
    assert seen > 40


@pytest.mark.parametrize("bad", ["atan2(1)", "atan2(0, 0)", "atan(1, 2)", "atan2(1, abc)", "atan2(1, 2, 3)"])
def test_parse_orientation_rejects(bad):
    from exactgrasp.parts.expr import ExprError, parse_orientation
    with pytest.raises(ExprError):
        parse_orientation(bad)
