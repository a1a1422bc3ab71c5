"""The survey's inputs (benchmarks/bench_every_command.py) as tests.

Each documented input family is planned on at zero friction and under
deterministic friction (mu = 1/4, path reading) with a CPU-time limit that
is generous for CI on 2 cores (60 s; the real time is printed, see
benchmarks/README.md for the table).  Every plan is verified exactly by the
planner; here it is also replayed by an independent float simulation of the
squeezes written in this file: starts on a seeded random grid, each squeeze
psi -> phi + g(psi - phi) evaluated from the pieces' float angles (a start
within 1e-6 degrees of a breakpoint is skipped: the measure-zero set the
exact plan may treat either way), and every start must end at the plan's
final orientation modulo the period.

The printed forms must read back: the longest exact forms these commands
print are parsed again (exactgrasp/parts/expr.py) and compared exactly.
"""
from __future__ import annotations

import importlib.util
import json
import os
import random
import time

import pytest

from exactgrasp.cli.analysis import analyse
from exactgrasp.cli.plan import build_map
from exactgrasp.cli.options import parse_mu_option
from exactgrasp.mechanics.steps import RAMP
from exactgrasp.planning import plan
from exactgrasp.planning.verify import as_action_map

from support import run

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
_spec = importlib.util.spec_from_file_location("bench_every_command",
                                               os.path.join(ROOT, "benchmarks", "bench_every_command.py"))
bench = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(bench)

CPU_LIMIT = 60.0


def _float_replay(amap, actions_deg, final_deg, period_deg, n=720, seed=13):
    """Push seeded random starts through the squeezes in floats; return the
    number of starts checked (each must end at final modulo the period; with
    final None, all at one orientation).  Pieces are left-closed: a value
    within 1e-9 degrees below a piece start is read as on it (the point
    masses a step collapses onto a breakpoint sit exactly there); a random
    start within 1e-6 degrees of a breakpoint at the first squeeze is
    skipped."""
    ps = amap.g.pieces
    starts = [p.start.degrees() for p in ps]
    kinds = [p.kind for p in ps]
    fixed = [None if p.kind == RAMP else p.fixed.degrees() for p in ps]

    def g(x):
        x %= 360.0
        if x > 360.0 - 1e-9:
            x = 0.0
        best, bi = -1.0, len(ps) - 1          # the last piece wraps past 0
        for i, s in enumerate(starts):
            if s <= x + 1e-9 and s > best:
                best, bi = s, i
        near = min(min(abs(x - s), 360 - abs(x - s)) for s in starts)
        return (x if kinds[bi] == RAMP else fixed[bi]), near

    rng = random.Random(seed)
    checked = 0
    for _ in range(n):
        psi = rng.uniform(0, 360)
        if g(psi - actions_deg[0])[1] < 1e-6:
            continue
        for phi in actions_deg:
            psi = (g(psi - phi)[0] + phi) % 360.0
        if final_deg is None:
            final_deg = psi
        d = (psi - final_deg) % period_deg
        assert min(d, period_deg - d) < 1e-6, (psi, final_deg, period_deg)
        checked += 1
    return checked


CASES = [(p, m) for p in bench.PARTS for m in ("zero", "deterministic")]

@pytest.mark.parametrize("part, model", CASES)
def test_plan_within_cpu_limit_and_replayed_in_floats(tmp_path, part, model):
    path = tmp_path / "part.json"
    path.write_text(json.dumps(bench.PARTS[part]))
    t0 = time.process_time()
    spec, hull, gamma = analyse(str(path))
    mu = None if model == "zero" else parse_mu_option(bench.MU)
    m = build_map(hull, gamma, model, None if model == "zero" else "path", mu, str(path))
    r = plan(m)
    cpu = time.process_time() - t0
    print(f"{part}, {model}: {cpu:.2f} s CPU, feasible {r.feasible}, {r.length} squeezes")
    assert cpu < CPU_LIMIT
    if not r.feasible:
        # no plan is a legitimate answer only with its reason (e.g. friction above mu_disk)
        assert r.reason
        return
    assert r.verified
    # no knife edges: every plan has a certified positive margin (the creeping plans the
    # open-class search found under friction -- 12-gon, half ellipse, mixed part -- had
    # margin 0 before the levels with ramps)
    assert r.margin is not None and r.margin.ok and r.margin_deg > 0, (part, model, r.margin_deg)
    amap = as_action_map(m)
    period = r.period_deg or 360.0
    # the exact actions, and the printed decimals (safe within the certified margin)
    exact = [a.degrees() for a in r.actions]
    assert _float_replay(amap, exact, r.final.degrees(), period) > 600
    if r.typed_degrees:
        # the printed decimals move the final orientation by their rounding: all starts agree on one
        assert _float_replay(amap, [float(q) for q in r.typed_degrees], None, period) > 600
    if r.margin_deg != float("inf"):
        # every action moved by up to 0.9 of the certified margin, seeded: still one orientation
        rng = random.Random(7)
        eps = 0.9 * r.margin_deg
        moved = [x + rng.uniform(-eps, eps) for x in exact]
        assert _float_replay(amap, moved, None, period) > 600


#: the non-deterministic cells brought under the 10 s aim by kept sums
#: (benchmarks/README.md: arch 12.0 -> 0.8 s, t^4 - t^2 > 20 -> 4.3 s, mixed 10.1 -> 8.2 s CPU)
NONDET_CASES = ["arch over wedge", "quartic t^4-t^2", "mixed arcs + cubic"]


@pytest.mark.parametrize("part", NONDET_CASES)
def test_guaranteed_plan_within_cpu_limit(tmp_path, part):
    """``plan --model nondeterministic --mu 1/4`` (the hull search against
    the friction adversary) within the CI limit; a plan found is verified
    exactly against every outcome and has a certified positive margin, no
    plan comes with its reason."""
    path = tmp_path / "part.json"
    path.write_text(json.dumps(bench.PARTS[part]))
    t0 = time.process_time()
    spec, hull, gamma = analyse(str(path))
    m = build_map(hull, gamma, "nondeterministic", "wedge", parse_mu_option(bench.MU), str(path))
    r = plan(m)
    cpu = time.process_time() - t0
    print(f"{part}, nondeterministic: {cpu:.2f} s CPU, feasible {r.feasible}, {r.length} squeezes")
    assert cpu < CPU_LIMIT
    if not r.feasible:
        assert r.reason
        return
    assert r.verified
    assert r.margin is not None and r.margin.ok and r.margin_deg > 0


def test_open_class_actions_are_simple_rational_directions_on_the_arch():
    """The arch over a wedge at mu = 1/4 (more than 10 minutes
    before): every action is a small integer direction (inside an open
    class, never on a high-degree class boundary), the plan meets the
    interval lower bound of Algorithm A' and has a positive margin."""
    spec, hull, gamma = analyse(_write(bench.PARTS["arch over wedge"]))
    m = build_map(hull, gamma, "deterministic", "path", parse_mu_option("1/4"), "arch")
    t0 = time.process_time()
    r = plan(m)
    print(f"arch over wedge, deterministic 1/4: {time.process_time() - t0:.2f} s CPU")
    assert r.feasible and r.optimal and r.length == r.lower_bound == 7
    assert all(a.is_rational() and max(abs(a.x), abs(a.y)) < 10 ** 5 for a in r.actions)
    assert r.margin is not None and r.margin.ok and r.margin_lower_deg > 0


def _write(d):
    import tempfile
    f = tempfile.NamedTemporaryFile("w", suffix=".json", delete=False)
    json.dump(d, f)
    f.close()
    return f.name


def _closes_at_end(s: str, start: int) -> bool:
    """The parenthesis opened at s[start] closes at the last character."""
    depth = 0
    for i in range(start, len(s)):
        depth += {"(": 1, ")": -1}.get(s[i], 0)
        if depth == 0:
            return i == len(s) - 1
    return False


@pytest.mark.parametrize("part", ["quartic t^4-t^2", "quartic bowl", "mixed arcs + cubic"])
@pytest.mark.parametrize("command", [["bounds"], ["frictional", "--mu", "1/4"], ["grasp"], ["plan"]])
def test_printed_exact_forms_read_back(tmp_path, capsys, part, command):
    """Every exact form a command prints parses back to the same value
    (Orientation or Real; exact equality), however long."""
    from exactgrasp.parts.expr import parse_number, parse_orientation
    path = tmp_path / "part.json"
    path.write_text(json.dumps(bench.PARTS[part]))
    code, out, err = run(capsys, command[0], str(path), *command[1:], "--json")
    assert code == 0, err
    forms = list(bench.exact_forms(json.loads(out)))
    assert forms
    checked = 0
    for s in sorted(forms, key=len)[-5:]:
        if s.startswith("atan2(") and _closes_at_end(s, 5):
            o = parse_orientation(s)
            assert str(o) == s
            checked += 1
        elif s.startswith(("root(", "-root(")) and _closes_at_end(s, s.index("(")):
            v = parse_number(s)
            assert str(v) == s
            checked += 1
    assert checked


def test_long_canonical_root_reads_back_and_limits_stay():
    """A canonical root(...) longer than MAX_TEXT_LENGTH (the library can
    print one: degree up to MAX_ROOT_DEGREE, MAX_BITS per coefficient) reads
    back; other long texts still hit the limit."""
    from exactgrasp.numbers import Orientation
    from exactgrasp.parts.expr import (MAX_TEXT_LENGTH, ExprLimitError, parse_number,
                                       parse_orientation)
    rng = random.Random(3)
    P = " + ".join(f"{rng.randint(10 ** 300, 10 ** 301)}*x**{k}" for k in range(1, 41)) + f" - {10 ** 300}"
    r = parse_number(f"root({P}, 0, 1)")
    s = str(r)
    assert len(s) > MAX_TEXT_LENGTH
    assert parse_number(s) == r and str(parse_number(s)) == s
    o = Orientation(1, r)
    assert parse_orientation(str(o)) == o
    with pytest.raises(ExprLimitError):
        parse_number("1+" * 6000 + "1")
    with pytest.raises(ExprLimitError):
        parse_number("(" + s + ")")


def test_simplest_direction_by_balls_matches_the_exact_descent():
    """numbers.orientation.simplest_direction_between (balls only) gives the
    answer of nice_direction's exact comparisons whenever it answers, on
    seeded random rational arcs and on kept differences of algebraic angles."""
    import exactgrasp.planning.nice as nice
    from exactgrasp.numbers import Orientation, Real
    from exactgrasp.numbers.orientation import simplest_direction_between

    def exact(lo, hi):
        orig = nice.simplest_direction_between
        nice.simplest_direction_between = lambda a, b: None
        try:
            return nice.nice_direction(lo, hi)
        finally:
            nice.simplest_direction_between = orig
    rng = random.Random(5)
    answered = 0
    alg = [Orientation(1, Real.sqrt(2)), Orientation(Real.sqrt(3), -1), Orientation(-2, Real.sqrt(5) - 1),
           Orientation(0, 1), Orientation(1, 0), Orientation(-1, 1)]
    pairs = []
    for _ in range(400):
        pairs.append((Orientation(rng.randint(-40, 40) or 1, rng.randint(-40, 40)),
                      Orientation(rng.randint(-40, 40) or 1, rng.randint(-40, 40))))
    for a in alg:
        for b in alg:
            if not a == b:
                pairs.append((a - b, b))
                pairs.append((b, a - b))
                pairs.append((a, b))
    for lo, hi in pairs:
        if lo == hi:
            continue
        f = simplest_direction_between(lo, hi)
        if f is None:
            continue
        answered += 1
        e = exact(lo, hi)
        assert (e.x, e.y) == f, (lo, hi)
    assert answered > 0.9 * len(pairs)


def test_a_knife_edge_shortest_plan_gives_way_to_a_robust_one():
    """The half ellipse with a sqrt(2) vertex at mu = 1/4: the only 12-squeeze
    plan found acts on class boundaries (margin 0).  The default plan is then
    the longer open-class plan with a certified positive margin, not claimed
    optimal, with knife_edge_length = 12; it survives random errors of 0.9
    times its margin in an independent float replay."""
    spec, hull, gamma = analyse(_write(bench.PARTS["half ellipse sqrt vertex"]))
    m = build_map(hull, gamma, "deterministic", "path", parse_mu_option("1/4"), "half ellipse")
    r = plan(m)
    assert r.feasible and r.verified and not r.optimal
    assert r.knife_edge_length == 12 and r.length > 12
    assert r.margin.ok and r.margin_deg > 0.5
    assert "knife edge" in r.margin_note and "class boundaries" in r.optimality
    amap = as_action_map(m)
    rng = random.Random(3)
    exact = [a.degrees() for a in r.actions]
    for _ in range(3):
        moved = [x + rng.uniform(-0.9 * r.margin_deg, 0.9 * r.margin_deg) for x in exact]
        assert _float_replay(amap, moved, None, r.period_deg or 360.0) > 600
    # and without margins the shortest (knife-edge) plan is what plan(margin=False) returns
    r0 = plan(m, margin=False)
    assert r0.length == 12


# --- critical --model deterministic on every family (the survey's aim: under 10 s; CI limit 60 s) ---

def _num(s) -> float:
    """A coordinate of the survey's part files as a float (the test's own constants)."""
    import sympy
    return float(sympy.sympify(str(s)))


def _boundary_points(d) -> "list[tuple[float, float]]":
    """Dense float samples of a survey part's outline, read from its JSON by
    this test (independent of exactgrasp's loader): vertices, curve samples
    and arc samples; the part is their convex hull."""
    import math

    import sympy
    pts = []
    if "regular_polygon" in d:
        n, r = d["regular_polygon"]["n"], _num(d["regular_polygon"]["r"])
        pts += [(r * math.cos(2 * math.pi * k / n), r * math.sin(2 * math.pi * k / n)) for k in range(n)]
    for key in ("polygon", "points"):
        pts += [(_num(x), _num(y)) for x, y in d.get(key, [])]
    t = sympy.Symbol("t")
    for c in d.get("curves", []):
        fx = sympy.lambdify(t, sympy.sympify(c["x"]), "math")
        fy = sympy.lambdify(t, sympy.sympify(c["y"]), "math")
        t0, t1 = (_num(v) for v in c["t"])
        pts += [(fx(t0 + (t1 - t0) * i / 3000), fy(t0 + (t1 - t0) * i / 3000)) for i in range(3001)]
    for a in d.get("arcs", []):
        cx, cy = (_num(v) for v in a["center"])
        fx, fy = (_num(v) - c for v, c in zip(a["from"], (cx, cy)))
        tx, ty = (_num(v) - c for v, c in zip(a["to"], (cx, cy)))
        r, a0 = math.hypot(fx, fy), math.atan2(fy, fx)
        sweep = (math.atan2(ty, tx) - a0) % (2 * math.pi)          # counter-clockwise from "from" to "to"
        pts += [(cx + r * math.cos(a0 + sweep * i / 1500), cy + r * math.sin(a0 + sweep * i / 1500))
                for i in range(1501)]
    return pts


def _float_mu_disk(d) -> float:
    """sup |d'|/d of the width function, in floats: d(theta) = the spread of
    the outline's projections on (cos theta, sin theta), d' by central
    differences on a fine grid (one-sided limits at a polygon's kinks are
    approached from the grid)."""
    import numpy as np
    P = np.array(_boundary_points(d))
    h = 1e-5
    best = 0.0
    for chunk in np.array_split(np.linspace(0, np.pi, 18000, endpoint=False), 12):
        def width(th):
            proj = np.cos(th)[:, None] * P[:, 0] + np.sin(th)[:, None] * P[:, 1]
            return proj.max(axis=1) - proj.min(axis=1)
        w0, wp, wm = width(chunk), width(chunk + h), width(chunk - h)
        best = max(best, float(np.max(np.maximum(np.abs(wp - w0), np.abs(w0 - wm)) / h / w0)))
    return best


@pytest.mark.parametrize("part", list(bench.PARTS))
def test_critical_deterministic_within_cpu_limit_equals_bounds_mu_disk(tmp_path, part):
    """``critical PART --model deterministic`` (fresh process) on every survey
    family: within the CPU limit (the aim is 10 s, the table in
    benchmarks/README.md), mu* printed exactly as ``bounds --json`` prints
    mu_disk (another command, another process), and equal to sup |d'|/d of
    the outline in floats (an oracle written here: projections of dense
    samples).  The ladder is a cross-check: every point is a verified plan or
    "budget", never a proven "no plan" below mu*, and at least one point is
    decided on the polygons and on the parts where plans are short."""
    path = tmp_path / "part.json"
    path.write_text(json.dumps(bench.PARTS[part]))
    dt, status, out = bench.run_cell(str(path), bench.COMMANDS["critical"], CPU_LIMIT, str(tmp_path))
    print(f"critical {part}: {dt:.2f} s CPU")
    assert status == "ok", status
    rep = json.loads(out)
    _, status_b, out_b = bench.run_cell(str(path), bench.COMMANDS["bounds"], CPU_LIMIT, str(tmp_path))
    assert status_b == "ok", status_b
    bounds = json.loads(out_b)
    assert rep["exact"] is True and rep["mu_star"] == bounds["mu_disk"]
    assert rep["mu_star_side"] == "no plan"
    oracle = _float_mu_disk(bench.PARTS[part])
    assert abs(rep["mu_star_float"] - oracle) < 2e-3 * max(1.0, oracle), (rep["mu_star_float"], oracle)
    from fractions import Fraction
    below = [e for e in rep["ladder"] if Fraction(e["mu"]) < Fraction(rep["mu_star_float"]) * (1 - Fraction(1, 10 ** 6))]
    assert below
    for e in below:
        assert e["status"] in ("plan", "budget"), e
        assert (e["status"] == "plan") == e["plan"] and (e["squeezes"] is not None) == e["plan"]
        assert Fraction(e["mu"]).denominator < 100                    # simple rational points
    if part in ("12-gon r=sqrt(2)", "8-gon r=sqrt(2)", "translated quad", "quartic bowl", "mixed arcs + cubic"):
        assert any(e["status"] == "plan" for e in below)


@pytest.mark.parametrize("part", ["half ellipse sqrt vertex", "D shape (circle/parabola)", "mixed arcs + cubic"])
def test_critical_wedge_on_curved_parts_returns_its_bracket_within_cpu_limit(tmp_path, part):
    """``critical --model nondeterministic --reading wedge`` on curved parts
    (more than 60 s before; the bisection now has a CPU budget): the
    certified bracket, its upper end the exact mu_disk of ``bounds --json``,
    its lower end a rational below it (a verified plan there)."""
    from fractions import Fraction
    path = tmp_path / "part.json"
    path.write_text(json.dumps(bench.PARTS[part]))
    dt, status, out = bench.run_cell(str(path), bench.COMMANDS["critical-wedge"], CPU_LIMIT, str(tmp_path))
    print(f"critical-wedge {part}: {dt:.2f} s CPU")
    assert status == "ok", status
    rep = json.loads(out)
    _, _, out_b = bench.run_cell(str(path), bench.COMMANDS["bounds"], CPU_LIMIT, str(tmp_path))
    assert rep["exact"] is False and rep["mu_star"] is None
    lo, hi = rep["bracket"]
    assert hi == json.loads(out_b)["mu_disk"]
    assert 0 <= Fraction(lo) < rep["bracket_float"][1]
    assert rep["proof"]["below"].startswith("a verified plan at mu = " + lo)
