"""What a new user meets first: plots that scale, output that never crashes,
display floats that are right, statements that are true.

* Plots are linear in the part: ``show --plot`` and ``grasp --plot`` on a
  seeded random 10,000-gon finish within a time limit (subprocess), and the
  sampled diameter function agrees with a brute-force evaluation.
* A part name with a lone surrogate does not crash text output or plots.
* Display degrees are the exact angle rounded to the nearest double,
  checked against 60-digit mpmath.
* Long exact values are abbreviated in tables and whole in JSON.
* The bounds text states the critical friction correctly (strictly below;
  what holds at equality), checked against the library on random polygons,
  and the statement of bounds.py about alpha2 holds (and half the step
  measure is not enough).
"""
from __future__ import annotations

import json
import math
import os
import random
import subprocess
import sys
import time
from fractions import Fraction

import mpmath
import pytest

from exactgrasp import convex_hull, grasp_function
from exactgrasp.mechanics import contact_events, frictional_orientations
from exactgrasp.mechanics.bounds import fixed_points_frictional, tan_of, theorem3_bounds
from exactgrasp.numbers import Orientation, Real
from exactgrasp.parts.builtin import load_builtin
from exactgrasp.parts.expr import parse_orientation
from exactgrasp.parts.loader import part_from_dict

from support import PNG_MAGIC, run

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def random_circle_polygon(n, seed, radius=1000):
    """n distinct rational points on a circle (rational parametrisation),
    sorted by angle: every point is a hull vertex."""
    rng = random.Random(seed)
    pts = set()
    while len(pts) < n:
        t = Fraction(math.tan(rng.uniform(-math.pi, math.pi) / 2)).limit_denominator(10 ** 6)
        pts.add(((1 - t * t) / (1 + t * t) * radius, 2 * t / (1 + t * t) * radius))
    pts = sorted(pts, key=lambda p: math.atan2(p[1], p[0]))
    return {"name": f"random-{n}", "polygon": [[str(x), str(y)] for x, y in pts]}


def random_polygon(rng, k=None, box=30):
    k = k or rng.randint(3, 9)
    return {"name": "r", "polygon": [[rng.randint(-box, box), rng.randint(-box, box)] for _ in range(k)]}


def _cli(args, timeout, env=None):
    e = dict(os.environ, PYTHONPATH=ROOT, **(env or {}))
    return subprocess.run([sys.executable, "-m", "exactgrasp", *args], capture_output=True, timeout=timeout,
                          cwd=ROOT, env=e)


# ----------------------------------------------------------------- plots

@pytest.fixture(scope="module")
def big_polygon(tmp_path_factory):
    path = tmp_path_factory.mktemp("big") / "poly10000.json"
    path.write_text(json.dumps(random_circle_polygon(10_000, seed=8)))
    return path


@pytest.mark.parametrize("command", ["show", "grasp"])
def test_plot_of_a_10000_gon_finishes_in_seconds(command, big_polygon, tmp_path):
    # measured 4.5 s for each on the project machine (minutes before the
    # plots were made linear); the limit leaves room for a loaded machine
    out = tmp_path / "plot.png"
    t0 = time.monotonic()
    r = _cli([command, str(big_polygon), "--plot", str(out)], timeout=90, env={"EXACTGRASP_PROGRESS": "0"})
    elapsed = time.monotonic() - t0
    assert r.returncode == 0, r.stderr
    assert out.read_bytes()[:8] == PNG_MAGIC
    assert elapsed < 90
    # progress is reported on stderr, stage by stage; stdout has the result only
    err = r.stderr.decode()
    assert "exactgrasp: grasp function ..." in err and "exactgrasp: plotting" in err
    assert b"exactgrasp:" not in r.stdout


def test_diameter_samples_agree_with_brute_force():
    from exactgrasp.plotting import diameter_samples

    rng = random.Random(3)
    for k in range(6):
        spec = part_from_dict(random_polygon(rng, k=rng.randint(3, 40), box=10 ** rng.randint(1, 6)))
        hull = convex_hull(spec)
        pts = [(float(x), float(y)) for x, y in spec.points]
        degs = sorted(rng.uniform(0, 360) for _ in range(200)) + [0.0, 90.0, 359.999, 360.0]
        got = diameter_samples(hull, degs, contact_events(hull))
        for deg, d in zip(degs, got):
            s, c = math.sin(math.radians(deg)), math.cos(math.radians(deg))
            ys = [x * s + y * c for x, y in pts]
            assert d == pytest.approx(max(ys) - min(ys), rel=1e-9, abs=1e-9 * max(map(abs, ys)))


def test_diameter_samples_on_arcs():
    from exactgrasp.plotting import diameter_samples

    # the 3 x 2 ellipse: d(theta) = 2 sqrt(a^2 sin^2 + b^2 cos^2) exactly
    hull = convex_hull(load_builtin("ellipse-3x2"))
    degs = [k * 7.3 % 360 for k in range(60)]
    got = diameter_samples(hull, degs, samples_per_arc=400)
    for deg, d in zip(degs, got):
        t = math.radians(deg)
        assert d == pytest.approx(2 * math.sqrt(9 * math.sin(t) ** 2 + 4 * math.cos(t) ** 2), rel=1e-4)


def test_closure_flags_agree_with_closure_contains():
    from exactgrasp.plotting.friction import _closure_flags

    rng = random.Random(11)
    checked = 0
    for _ in range(8):
        hull = convex_hull(part_from_dict(random_polygon(rng)))
        gamma = grasp_function(hull)
        for mu in (Fraction(1, 10), Fraction(1, 3), Fraction(1)):
            F = frictional_orientations(hull, mu)
            pts = gamma.fixed_points() + [p.start for p in gamma.pieces]
            flags = _closure_flags(F, pts)
            assert [f for _, f in flags] == [F.closure_contains(b) for b in pts]
            checked += sum(f for _, f in flags)
    assert checked > 0  # some points are in the closure, so both answers occur


def test_gamma_segments_fixed_points_are_the_exact_ones():
    from exactgrasp.plotting import gamma_segments

    for name in ("pie-40", "rectangle-2x1", "triangle", "hexagon", "stadium"):
        gamma = grasp_function(convex_hull(load_builtin(name)))
        segs = [s for s in gamma_segments(gamma) if s.kind == "step"]
        fixed = sorted(b.degrees() for b in gamma.fixed_points())
        for s in segs:
            # the unwrapped fixed point is within half a turn of the step's start
            assert -180 < s.fixed - s.x0 <= 180 + 1e-9
            assert min(abs((s.fixed - f + 180) % 360 - 180) for f in fixed) < 1e-9


# ------------------------------------------------------ unencodable names

@pytest.mark.parametrize("argv", [["grasp"], ["show"], ["bounds"], ["frictional", "--mu", "1/4"],
                                  ["grasp", "--plot", "{tmp}/g.png"], ["show", "--plot", "{tmp}/s.png"],
                                  ["frictional", "--mu", "1", "--cones", "30", "--plot", "{tmp}/c.png"],
                                  ["grasp", "--model", "deterministic", "--mu", "1/4", "--plot", "{tmp}/d.png"]])
def test_lone_surrogate_name(argv, tmp_path):
    part = tmp_path / "sur.json"
    part.write_text('{"polygon": [[0,0],[1,0],[0,1]], "name": "\\ud800"}')
    args = [argv[0], str(part)] + [a.format(tmp=tmp_path) for a in argv[1:]]
    r = _cli(args, timeout=60, env={"PYTHONIOENCODING": "utf-8"})
    assert r.returncode == 0, r.stderr
    assert r.stdout.decode().splitlines()[0] == "part: \\ud800"
    if "--plot" in args:
        assert open(args[args.index("--plot") + 1], "rb").read(8) == PNG_MAGIC
    j = _cli([argv[0], str(part), "--json"] + [a for a in argv[1:3] if a.startswith(("1", "--mu"))], timeout=60)
    assert j.returncode == 0 and json.loads(j.stdout)["part"] == "\ud800"


def test_lone_surrogate_in_an_error_message(tmp_path):
    # an unknown key spelled with a lone surrogate: the one-line refusal
    # names it (escaped) instead of crashing the error output
    part = tmp_path / "badkey.json"
    part.write_text('{"polygon": [[0,0],[1,0],[0,1]], "\\ud800": 1}')
    r = _cli(["grasp", str(part)], timeout=60, env={"PYTHONIOENCODING": "utf-8"})
    assert r.returncode == 2
    err = r.stderr.decode()
    assert len(err.splitlines()) == 1 and err.startswith("exactgrasp: error: ") and "\\ud800" in err, err


# -------------------------------------------------------- display floats

class _Sqrt:
    """sqrt(k) for a case: the exact Real and its 60-digit mpmath value."""

    def __init__(self, k, sign=1):
        self.k, self.sign = k, sign

    def exact(self):
        return self.sign * Real.sqrt(self.k)

    def mp(self):
        return self.sign * mpmath.sqrt(self.k)


def _exact(v):
    return v.exact() if isinstance(v, _Sqrt) else v


def _mp(v):
    if isinstance(v, _Sqrt):
        return v.mp()
    q = Fraction(v)
    return mpmath.mpf(q.numerator) / q.denominator


def test_degrees_are_correctly_rounded():
    rng = random.Random(5)
    cases = [(1, _Sqrt(3)), (_Sqrt(3), 1), (_Sqrt(2), _Sqrt(6, -1)), (3, 4), (-5, 12), (_Sqrt(5), _Sqrt(7)),
             (10 ** 400, 1), (1, Fraction(-1, 10 ** 400)), (Fraction(1, 10 ** 309), Fraction(3, 10 ** 309))]
    for _ in range(300):
        cases.append((Fraction(rng.randint(-10 ** 9, 10 ** 9), rng.randint(1, 10 ** 6)),
                      Fraction(rng.randint(-10 ** 9, 10 ** 9), rng.randint(1, 10 ** 6))))
    for x, y in cases:
        with mpmath.workdps(60):
            a = mpmath.atan2(_mp(y), _mp(x))
            if a < 0:
                a += 2 * mpmath.pi
            want = float(a * 180 / mpmath.pi)
        got = Orientation(_exact(x), _exact(y)).degrees()
        assert 0.0 <= got < 360.0
        assert got == want or (want == 360.0 and got == math.nextafter(360.0, 0)), (x, y, got, want)


def test_end_degrees_are_correctly_rounded(capsys):
    """end_deg is the double nearest the exact unwrapped end (start + measure
    computed in floats is off by an ulp for about one arc in four)."""
    from exactgrasp.numbers.orientation import display_end_degrees

    rng = random.Random(19)

    def rnd():
        if rng.random() < 0.2:
            return _Sqrt(rng.randint(2, 30), rng.choice((1, -1)))
        return Fraction(rng.randint(-10 ** 9, 10 ** 9), rng.randint(1, 10 ** 4))

    checked = 0
    while checked < 400:
        xa, ya, xb, yb = rnd(), rnd(), rnd(), rnd()
        if _exact(xa) == 0 == _exact(ya) or _exact(xb) == 0 == _exact(yb):
            continue
        a, b = Orientation(_exact(xa), _exact(ya)), Orientation(_exact(xb), _exact(yb))
        with mpmath.workdps(60):
            def ang(x, y):
                v = mpmath.atan2(_mp(y), _mp(x))
                return v + 2 * mpmath.pi if v < 0 else v
            A, B = ang(xa, ya), ang(xb, yb)
            end = B if B > A else B + 2 * mpmath.pi
            want = float(end * 180 / mpmath.pi)
            want_full = float(A * 180 / mpmath.pi + 360)
        assert display_end_degrees(a, b) == want, (a, b)
        checked += 1
    assert display_end_degrees(a, a) == display_end_degrees(a, b, full=True) == want_full
    # and the JSON uses it
    code, out, err = run(capsys, "grasp", "pie-40", "--json")
    for p in json.loads(out)["pieces"]:
        s, e = (parse_orientation(p[k]) for k in ("start", "end"))
        assert p["end_deg"] == display_end_degrees(s, e)


def test_show_hexagon_stable_deg_is_exact(capsys):
    code, out, err = run(capsys, "show", "hexagon", "--json")
    assert code == 0, err
    assert json.loads(out)["stable_deg"] == [0.0, 60.0, 120.0, 180.0, 240.0, 300.0]
    code, out, err = run(capsys, "grasp", "hexagon", "--json")
    pieces = json.loads(out)["pieces"]
    # fixed points at multiples of 60, step ends at 30 + multiples of 60
    assert [p["fixed_deg"] for p in pieces] == [60.0, 120.0, 180.0, 240.0, 300.0, 0.0]
    assert [p["start_deg"] for p in pieces] == [30.0, 90.0, 150.0, 210.0, 270.0, 330.0]


def test_long_exact_values_are_abbreviated_in_tables_only(capsys, tmp_path):
    # a quartic bowl: F's ends are algebraic of degree 6 (the 3 x 2 ellipse's
    # ends, once long, now print canonically as short quadratic forms)
    bowl = tmp_path / "bowl.json"
    bowl.write_text(json.dumps({"curves": [{"x": "t", "y": "t**4", "t": [-1, 1]}], "points": [[-1, 1], [1, 1]]}))
    code, out, err = run(capsys, "frictional", str(bowl), "--mu", "1/5")
    assert code == 0, err
    rows = [line for line in out.splitlines() if line[:1].isdigit() or line.startswith(("#", "-"))]
    assert len(rows) == 8 and max(len(line) for line in rows) < 130  # not hundreds of characters wide
    assert "..." in out and "--json prints them whole" in out
    code, js, err = run(capsys, "frictional", str(bowl), "--mu", "1/5", "--json")
    ends = [iv[k] for iv in json.loads(js)["intervals"] for k in ("start", "end")]
    assert all("..." not in e for e in ends) and max(map(len, ends)) > 40
    from exactgrasp.parts.expr import parse_orientation
    assert all(parse_orientation(e) is not None for e in ends)  # whole, so readable back
    code, out, err = run(capsys, "grasp", "rectangle-2x1")
    assert "..." not in out  # short values stay whole


# ------------------------------------------------------------- commands

def test_closedform_help_lists_the_families(capsys):
    from exactgrasp import closedforms
    from exactgrasp.cli.closedform import FAMILY_HELP

    assert tuple(FAMILY_HELP) == tuple(closedforms.FAMILIES)
    code, out, err = run(capsys, "closedform", "-h")
    assert code == 0
    for fam in closedforms.FAMILIES:
        assert f"  {fam} " in out


def test_progress_reports_only_long_stages(monkeypatch):
    import io

    monkeypatch.delenv("EXACTGRASP_PROGRESS", raising=False)

    from exactgrasp.cli.progress import Progress

    buf = io.StringIO()
    with Progress(buf, delay=0.3, every=0.5) as p:
        p.stage("quick stage")
        time.sleep(0.05)
        p.stage("slow stage")
        time.sleep(1.3)
    lines = buf.getvalue().splitlines()
    assert "exactgrasp: quick stage ..." not in lines
    assert lines[0] == "exactgrasp: slow stage ..."
    assert any(line.startswith("exactgrasp: slow stage: still working (") for line in lines[1:])


def test_fast_commands_are_silent_on_stderr(capsys, monkeypatch):
    monkeypatch.delenv("EXACTGRASP_PROGRESS", raising=False)
    code, out, err = run(capsys, "grasp", "square")
    assert code == 0 and err == ""


def test_bench_backends_honours_help():
    r = subprocess.run([sys.executable, os.path.join(ROOT, "benchmarks", "bench_backends.py"), "-h"],
                       capture_output=True, timeout=60)
    assert r.returncode == 0
    assert b"--quick" in r.stdout and b"usage:" in r.stdout


# ------------------------------------------------------------- statements

def _crit_cases():
    rng = random.Random(7)
    specs = [load_builtin(n) for n in ("rectangle-2x1", "triangle", "square", "pie-40")]
    specs += [part_from_dict({"name": "t", "polygon": [[0, 0], [4, 0], [1, 3]]}),
              part_from_dict({"name": "p", "polygon": [[0, 0], [1, 2], [1, 3], [0, 1]]})]
    specs += [part_from_dict(random_polygon(rng)) for _ in range(6)]
    return specs


def test_critical_friction_statements():
    """The bounds text: no fixed point in cl F strictly below mu_critical,
    some above it, and (polygons) some at it; none in F itself up to and
    including mu_critical_interior, some above."""
    at_equality = 0
    for spec in _crit_cases():
        hull = convex_hull(spec)
        gamma = grasp_function(hull)
        b = theorem3_bounds(hull, gamma)
        for reading, m in (("closure", b.mu_critical), ("interior", b.mu_critical_interior)):
            if not isinstance(m, (int, Fraction)) or m == 0:
                continue
            below = fixed_points_frictional(hull, m * Fraction(99, 100), gamma, reading)
            at = fixed_points_frictional(hull, m, gamma, reading)
            above = fixed_points_frictional(hull, m * Fraction(101, 100), gamma, reading)
            assert below == [] and above != []
            if reading == "closure":
                assert at != [], spec.name  # at equality the fixed point is on the boundary of F
                at_equality += 1
            else:
                assert at == [], spec.name
    assert at_equality >= 8


def test_bounds_text_wording(capsys):
    code, out, err = run(capsys, "bounds", "rectangle-2x1")
    assert "exactly when mu <= it; " not in out
    assert "no fixed point is in the closure of F when mu is strictly below it" in out
    assert "no fixed point is in F itself exactly when mu <= it" in out
    # and what it says holds for the rectangle at mu = 1/2
    hull = convex_hull(load_builtin("rectangle-2x1"))
    assert fixed_points_frictional(hull, Fraction(1, 2)) != []
    assert fixed_points_frictional(hull, Fraction(1, 2), reading="interior") == []


def _larger_side(gamma):
    best = None
    for p in gamma.steps():
        left, right = p.fixed - p.start, p.end - p.fixed
        side = right if left < right else left
        best = side if best is None or best < side else best
    return best


def test_alpha2_statement_of_bounds_docstring():
    """bounds.py: for polygons F = S^1 once alpha exceeds the larger side
    max(b - a, c - b) of every step (so mu_disk <= tan of it, with equality
    for the triangle (0,0), (4,0), (1,3)), and that side is below alpha2;
    half the step measure is not enough."""
    tri = convex_hull(part_from_dict({"name": "t", "polygon": [[0, 0], [4, 0], [1, 3]]}))
    g = grasp_function(tri)
    b = theorem3_bounds(tri, g)
    side = _larger_side(g)
    assert b.mu_disk == 1 and tan_of(side) == 1                    # 45 degrees
    half = max(p.end - p.start for p in g.steps()).halved()
    assert round(half.degrees(), 2) == 35.78
    # a rational mu between tan(half the largest step) and mu_disk: F is not everything
    mid_q = Fraction((float(tan_of(half)) + 1) / 2).limit_denominator(10 ** 6)
    assert tan_of(half) < mid_q < 1
    assert not frictional_orientations(tri, mid_q).full
    assert frictional_orientations(tri, Fraction(1001, 1000)).full
    rng = random.Random(2)
    for _ in range(10):
        hull = convex_hull(part_from_dict(random_polygon(rng)))
        g = grasp_function(hull)
        b = theorem3_bounds(hull, g)
        side = _larger_side(g)
        assert side < b.alpha2 or side == b.alpha2
        t = tan_of(side)
        assert t is None or b.mu_disk <= t


# ------------------------------------------------- friction maps, linear

def _maps(gamma, F):
    from exactgrasp.mechanics import NondeterministicMap, deterministic_map

    out = [deterministic_map(gamma, F, r) for r in ("path", "literal")]
    for r in ("wedge", "interval"):
        n = NondeterministicMap(gamma, F, r)
        out += [n.upper, n.lower]
    return out


def test_friction_maps_with_the_index_equal_the_maps_without(monkeypatch):
    """The friction maps intersect each piece only with the arcs of F that
    the correctly rounded degree index keeps; the result must be the one of
    intersecting every arc (exact equality of the step-ramp functions)."""
    from exactgrasp.mechanics import friction_maps

    rng = random.Random(13)
    specs = [part_from_dict(random_circle_polygon(60, seed=4)), load_builtin("pie-40"),
             load_builtin("ellipse-3x2")]
    specs += [part_from_dict(random_polygon(rng, k=rng.randint(5, 12), box=10 ** 4)) for _ in range(4)]
    used = 0
    for spec in specs:
        hull = convex_hull(spec)
        gamma = grasp_function(hull)
        for mu in (Fraction(1, 500), Fraction(1, 20), Fraction(1, 4)):
            F = frictional_orientations(hull, mu)
            fast = _maps(gamma, F)
            used += not F.full and len(F.intervals) >= 8
            with monkeypatch.context() as m:
                m.setattr(friction_maps.FIndex, "candidates", lambda self, s, e, F=F: list(F.intervals))
                slow = _maps(gamma, F)
            assert fast == slow, (spec.name, mu)
    assert used >= 3  # the index was exercised


def test_friction_map_of_a_3000_gon_is_fast():
    from exactgrasp.mechanics import NondeterministicMap, deterministic_map

    hull = convex_hull(part_from_dict(random_circle_polygon(3000, seed=1)))
    gamma = grasp_function(hull)
    F = frictional_orientations(hull, Fraction(1, 5000))
    assert len(F.intervals) > 1000
    t0 = time.process_time()
    gd = deterministic_map(gamma, F, "path")
    n = NondeterministicMap(gamma, F, "wedge")
    n.upper, n.lower
    # 2 to 3 s of CPU here (was about 4 minutes: every piece against every arc of F)
    assert time.process_time() - t0 < 40
    assert len(gd.pieces) > len(gamma.pieces)


def test_fast_measure_equals_the_general_one(monkeypatch):
    """display_measure_degrees' arb fast path gives the same correctly
    rounded float as its general path (and gives up rather than guess)."""
    import exactgrasp.numbers.orientation as O

    rng = random.Random(17)
    os_ = [Orientation(rng.randint(-10 ** 9, 10 ** 9), rng.randint(-10 ** 9, 10 ** 9)) for _ in range(400)]
    os_ += [Orientation(Real.sqrt(rng.randint(2, 50)), rng.randint(-9, 9) or 1) for _ in range(40)]
    near = Orientation(10 ** 30, -1)  # a hair below a full turn from 0
    pairs = [(rng.choice(os_), rng.choice(os_)) for _ in range(800)]
    pairs += [(Orientation(1, 0), near), (near, Orientation(1, 0)), (os_[0], os_[0])]
    fast = [O.display_measure_degrees(a, b) for a, b in pairs]
    monkeypatch.setattr(O, "_measure_degrees_fast", lambda a, b: None)
    slow = [O.display_measure_degrees(a, b) for a, b in pairs]
    assert fast == slow
    assert all(0.0 <= v <= 360.0 for v in fast)
