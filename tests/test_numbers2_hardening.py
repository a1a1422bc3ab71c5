"""Regression tests for tiny parameter ranges, relative-precision balls,
the elimination-based zero test and Ctrl-C inside flint (issue items: hangs
in ``bounds``; Ctrl-C not honoured)."""
import json
import os
import signal
import subprocess
import sys
import time
from fractions import Fraction

import pytest
from hypothesis import given, settings, strategies as st

from exactgrasp.numbers import Real, certified_sign
from exactgrasp.numbers.real import expression_sign
from exactgrasp.parts.loader import part_from_dict
from exactgrasp.parts.hull import convex_hull
from exactgrasp.mechanics.bounds import theorem3_bounds
from exactgrasp.mechanics.friction import frictional_orientations

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def _cpu_limited(fn, limit):
    t = time.process_time()
    out = fn()
    assert time.process_time() - t < limit
    return out


def test_ball_is_relative_for_tiny_numbers():
    # sqrt(2) * 10^-1000: a 64-bit ball must have 64 correct bits, not an
    # absolute radius of 2^-64 (which contains 0 and defeats every filter)
    x = Real.sqrt(Fraction(2, 10 ** 2000))
    b = x._ball(64)
    assert not b.contains(0)
    assert b.rad() < b.mid() * 2.0 ** -60
    assert x.sign() == 1 and (-x).sign() == -1
    # a sign decided on balls for such numbers (1e-1000 scale)
    assert certified_sign(lambda a, b: a - b, x, Fraction(14142, 10 ** 1004)) == 1


@settings(max_examples=25, deadline=None)
@given(st.integers(2, 50), st.integers(2, 50), st.integers(-5, 5))
def test_expression_sign_agrees_with_exact_arithmetic(m, n, k):
    a, b = Real.sqrt(m), Real.sqrt(n)
    fn = lambda x, y: x * y - k * x + (x * x - m)  # noqa: E731
    want = (a * b - a * k).sign()
    assert expression_sign(fn, (a, b)) == want
    # exact zeros: (x y)^2 - m n == 0
    assert expression_sign(lambda x, y: (x * y) ** 2 - m * n, (a, b)) == 0


@pytest.mark.parametrize("curve", [
    {"x": "t", "y": "t**2", "t": [0, "1e-1000"]},
    {"x": "t", "y": "t**3", "t": [0, "1e-1000"]},
    {"x": "t", "y": "(1-t**2)*(2+t)/2", "t": [0, "1e-1000"]},
])
def test_bounds_on_tiny_parameter_range(curve):
    hull = convex_hull(part_from_dict({"curves": [curve]}))
    B = _cpu_limited(lambda: theorem3_bounds(hull), 20)
    js = B.to_json()
    assert js["mu_disk"] is not None
    md = B.mu_disk
    # mu_disk is the threshold of F = S^1 (exact friction tests around it)
    above = Fraction(md) * Fraction(1000001, 1000000) if isinstance(md, Fraction) else None
    if above is not None:
        assert frictional_orientations(hull, above).full
        assert not frictional_orientations(hull, Fraction(md) * Fraction(999999, 1000000)).full


def test_tiny_parabola_mu_disk_scales_like_two_over_epsilon():
    # for y = t^2 on [0, e] the sup of |d'|/d is 2/e + O(e) (the values at
    # e = 1e-3 and 1e-6 are 2000.003 and 2000000.000003); at e = 1e-1000 the
    # exact value must have the same leading term
    e = Fraction(1, 10 ** 1000)
    hull = convex_hull(part_from_dict({"curves": [{"x": "t", "y": "t**2", "t": [0, "1e-1000"]}]}))
    md = _cpu_limited(lambda: theorem3_bounds(hull).mu_disk, 20)
    assert abs(Fraction(md) * e - 2) < Fraction(1, 10 ** 900)


def test_ctrl_c_inside_flint(tmp_path):
    """SIGINT during a long computation (a long flint call) exits with status
    130 at once, with no traceback and no output file."""
    part = tmp_path / "long.json"
    part.write_text(json.dumps({"curves": [{"x": "t", "y": "t**24", "t": [0, "1e-1000"]}]}))
    out = tmp_path / "out.png"
    p = subprocess.Popen([sys.executable, "-m", "exactgrasp", "grasp", str(part), "--plot", str(out)],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=ROOT)
    time.sleep(1.0)
    assert p.poll() is None, "the command finished too early for the test"
    t = time.monotonic()
    p.send_signal(signal.SIGINT)
    stdout, stderr = p.communicate(timeout=30)
    assert time.monotonic() - t < 2.0
    assert p.returncode == 130
    assert b"Traceback" not in stderr
    assert not out.exists()
    assert not [f for f in os.listdir(tmp_path) if f.startswith("out")]


@settings(max_examples=40, deadline=None)
@given(st.integers(-30, 30), st.integers(-30, 30), st.integers(2, 40), st.integers(-6, 6))
def test_orientation_hash_equal_for_equal_orientations(x, y, m, k):
    # the same direction written with rational and with algebraic coordinates
    # (scaled by sqrt(m) > 0, or shifted by k sqrt(m) in both coordinates'
    # ratio-preserving way) hashes equal, and the fast hash never needs the
    # exact quotient
    from exactgrasp.numbers import Orientation
    if x == 0 and y == 0:
        return
    r = Real.sqrt(m)
    a = Orientation(x, y)
    b = Orientation(r * x, r * y)
    assert a == b and hash(a) == hash(b)
    c = Orientation(r + abs(k) + 1, (r + abs(k) + 1) * Fraction(y, abs(x) + 1))
    d = Orientation(abs(x) + 1, y)
    assert c == d and hash(c) == hash(d)
    assert {a: 1}.get(b) == 1
