"""One plan for every mu of a range (exactgrasp.planning.mu_range,
exactgrasp.mechanics.friction_range; docs/planning.md, "Uncertain friction").

Independent checks: the ordinary exact verifier (and margin certificate) of
Gamma_d at rational mu inside the range, exact perturbed executions within
the margin, and a small float squeeze simulator written here (it integrates
the part's rotation on d(theta) and stops where |d'|/d < mu: the path
reading), which shares nothing with the library.
"""
from __future__ import annotations

import json
import math
import random
from fractions import Fraction

import mpmath
import pytest

from exactgrasp import PartSpec, convex_hull, deterministic_map, frictional_orientations, grasp_function
from exactgrasp.mechanics.friction_range import FrictionRangeMap, MuRange, MuRangeError
from exactgrasp.numbers import Orientation
from exactgrasp.numbers.orientation import ccw_between
from exactgrasp.parts.builtin import load_builtin
from exactgrasp.planning import plan, verify_plan
from exactgrasp.planning.margin import certify_margin
from exactgrasp.planning.mu_range import final_range, plan_mu_range, range_map
from exactgrasp.planning.status import NoPlanKind, PlanStatus

from support import assert_one_line_error, run

mpmath.mp.dps = 40


def turn(a: Orientation, deg) -> Orientation:
    """a turned by deg degrees, exactly by a rational direction (tangent to 30 digits)."""
    t = mpmath.tan(mpmath.mpf(deg) * mpmath.pi / 180)
    q = Fraction(str(mpmath.nstr(t, 45, min_fixed=-10 ** 9, max_fixed=10 ** 9)))
    return a + Orientation(1, q)


def builtin(name):
    h = convex_hull(load_builtin(name))
    return h, grasp_function(h)


def random_polygon(seed, n):
    rnd = random.Random(seed)
    pts = []
    for k in range(n):
        th = 2 * math.pi * (k + 0.4 * (rnd.random() - 0.5)) / n
        rr = Fraction(rnd.randint(70, 130), 100)
        pts.append((Fraction(round(float(rr) * math.cos(th) * 64), 64),
                    Fraction(round(float(rr) * 1.3 * math.sin(th) * 64), 64)))
    return convex_hull(PartSpec(f"poly{seed}", points=tuple(pts)))


def vertices_of(seed, n):
    """The same polygon's points as floats (for the float simulator)."""
    rnd = random.Random(seed)
    out = []
    for k in range(n):
        th = 2 * math.pi * (k + 0.4 * (rnd.random() - 0.5)) / n
        rr = Fraction(rnd.randint(70, 130), 100)
        out.append((round(float(rr) * math.cos(th) * 64) / 64, round(float(rr) * 1.3 * math.sin(th) * 64) / 64))
    return out


def inside(mu_lo, mu_hi, k=4):
    """k rational mu strictly inside (mu_lo, mu_hi), plus both ends."""
    return [mu_lo, mu_hi] + [mu_lo + (mu_hi - mu_lo) * Fraction(j, k + 1) for j in range(1, k + 1)]


# ------------------------------------------------------ float squeeze simulator

def _polygon_d(pts):
    def d_and_dd(th):
        s, c = math.sin(th), math.cos(th)
        ys = [x * s + y * c for x, y in pts]
        i, j = max(range(len(ys)), key=ys.__getitem__), min(range(len(ys)), key=ys.__getitem__)
        (x1, y1), (x2, y2) = pts[i], pts[j]
        return ys[i] - ys[j], (x1 - x2) * c - (y1 - y2) * s
    return d_and_dd


def _ellipse_d(a, b):
    def d_and_dd(th):
        s, c = math.sin(th), math.cos(th)
        r = math.sqrt(a * a * s * s + b * b * c * c)
        return 2 * r, 2 * (a * a - b * b) * s * c / r
    return d_and_dd


def float_squeeze(dfun, th, mu, h=math.radians(0.05)):
    """Relative orientation after one squeeze (path reading): turn the way d
    decreases until |d'|/d < mu (the part wedges) or d' changes sign (a
    minimum), each end found by bisection."""
    d, dd = dfun(th)
    if abs(dd) < mu * d:
        return th
    sgn = -1.0 if dd > 0 else 1.0
    for _ in range(int(2 * math.pi / h) + 2):
        nxt = th + sgn * h
        d2, dd2 = dfun(nxt)
        wedged = abs(dd2) < mu * d2
        passed = (dd2 > 0) != (dd > 0) or dd2 == 0
        if wedged or passed:
            a, b = th, nxt                          # a: still moving, b: stopped / past the minimum
            for _ in range(60):
                m = (a + b) / 2
                dm, ddm = dfun(m)
                if abs(ddm) < mu * dm or (ddm > 0) != (dd > 0) or ddm == 0:
                    b = m
                else:
                    a = m
            return b
        th = nxt
    raise AssertionError("the float squeeze did not stop")


def float_finals(dfun, actions_deg, mu, starts):
    out = []
    for psi in starts:
        for a in actions_deg:
            ph = math.radians(a)
            psi = ph + float_squeeze(dfun, psi - ph, mu)
        out.append(math.degrees(psi) % 180.0)
    return out


def spread_mod(vals, period=180.0):
    """Length of the shortest arc (mod period) holding every value."""
    v = sorted(x % period for x in vals)
    gaps = [v[i + 1] - v[i] for i in range(len(v) - 1)] + [v[0] + period - v[-1]]
    return period - max(gaps)


# ------------------------------------------------------------------- values

def test_mu_range_value_type():
    r = MuRange.parse("0.2..1/4")
    assert (r.lo, r.hi) == (Fraction(1, 5), Fraction(1, 4)) and str(r) == "1/5..1/4"
    assert r.strings() == ["1/5", "1/4"] and r.contains(Fraction(9, 40)) and not r.contains(Fraction(1, 3))
    assert MuRange.parse("1e-3 .. 0.5") == MuRange(Fraction(1, 1000), Fraction(1, 2))
    assert MuRange.of((0, "1/4")) == MuRange(Fraction(0), Fraction(1, 4))
    for bad in ("1/4..1/8", "a..b", "-1..2", "1/4", "..", "1/4..", "1/4...1/2", "1/0..1"):
        with pytest.raises(MuRangeError):
            MuRange.parse(bad)
    with pytest.raises(MuRangeError):
        MuRange.of((0.1, 0.2))          # floats are not exact friction coefficients


@pytest.mark.parametrize("name", ["ellipse-3x2", "triangle", "pie-40"])
def test_every_mu_outcome_lies_in_the_range_map(name):
    """The lemma behind the range map, checked exactly: Gamma_d(mu)(theta) for
    rational mu in [LO, HI] lies in the outcome arcs of the range map."""
    h, g = builtin(name)
    lo, hi = Fraction(1, 8), Fraction(1, 4)
    rm = range_map(h, (lo, hi), "path", g)
    rnd = random.Random(7)
    thetas = [Orientation(Fraction(rnd.randint(-60, 60), 37), Fraction(rnd.randint(-60, 60), 41)) for _ in range(40)]
    thetas = [t for t in thetas if not (t.x == 0 and t.y == 0)]
    for mu in inside(lo, hi, 3):
        gd = deterministic_map(g, frictional_orientations(h, mu), "path")
        for t in thetas:
            v = gd(t)
            arcs = rm.outcomes(t)
            assert any(v == a or v == c or (not a == c and ccw_between(a, v, c)) for a, c in arcs), (mu, t)


# --------------------------------------------------------------- range plans

def _check_plan_for_range(h, g, r, lo, hi, rnd, trials=2):
    assert r.feasible and r.verified and r.margin is not None and r.margin.ok
    fr = final_range(r)
    for mu in inside(lo, hi):
        gd = deterministic_map(g, frictional_orientations(h, mu), "path")
        v = verify_plan(gd, r.actions)
        assert v.ok, mu
        assert certify_margin(gd, r.actions).ok, mu
        # the final orientation at this mu lies in the reported final range (modulo the period)
        f = v.final.degrees() % r.period_deg
        a, b = fr[0].degrees() % r.period_deg, fr[1].degrees() % r.period_deg
        if a <= b:
            assert a - 1e-9 <= f <= b + 1e-9
        else:
            assert f >= a - 1e-9 or f <= b + 1e-9
        # executions with every action off by up to 0.9 of the certified margin orient, exactly
        if r.margin.slack is not None:
            for _ in range(trials):
                d = [rnd.uniform(-0.9, 0.9) * r.margin_deg for _ in r.actions]
                assert verify_plan(gd, [turn(x, e) for x, e in zip(r.actions, d)]).ok, (mu, d)


def test_ellipse_range_plan_every_mu():
    h, g = builtin("ellipse-3x2")
    lo, hi = Fraction(1, 5), Fraction(1, 4)
    r = plan_mu_range(h, (lo, hi), "path", gamma=g)
    assert r.length == 4 and r.map.mu_range == MuRange(lo, hi)
    _check_plan_for_range(h, g, r, lo, hi, random.Random(1))
    # a smooth part stops at ends of F(mu), which move with mu: the final orientation depends on mu
    fr = final_range(r)
    assert not fr[0] == fr[1] and r.final is None
    # independent floats: the printed degrees, random mu in the range, random starts
    rnd = random.Random(2)
    dfun = _ellipse_d(3.0, 2.0)
    for _ in range(3):
        mu = rnd.uniform(0.2, 0.25)
        fin = float_finals(dfun, r.actions_deg, mu, [rnd.uniform(0, 2 * math.pi) for _ in range(40)])
        assert spread_mod(fin) < 1e-3, (mu, spread_mod(fin))


def test_ellipse_from_zero_friction():
    """LO = 0 is allowed: zero friction is one end of the range (F(0) is empty)."""
    h, g = builtin("ellipse-3x2")
    r = plan_mu_range(h, (0, Fraction(1, 4)), "path", gamma=g)
    _check_plan_for_range(h, g, r, Fraction(0), Fraction(1, 4), random.Random(3), trials=1)
    assert verify_plan(g, r.actions).ok          # mu = 0 itself: the zero-friction Gamma


def test_degenerate_range_is_the_single_mu_plan():
    h, g = builtin("ellipse-3x2")
    q = Fraction(1, 4)
    r = plan_mu_range(h, (q, q), "path", gamma=g)
    gd = deterministic_map(g, frictional_orientations(h, q), "path")
    assert r.feasible and verify_plan(gd, r.actions).ok


@pytest.mark.parametrize("seed", range(6))
def test_random_polygons_range_plans(seed):
    """Seeded random polygons, ranges around 1/4: every plan found orients at
    both ends and inside (exact), within its margin (exact), and in the float
    simulator; polygons keep their final orientation for every mu here."""
    n = 4 + seed % 4
    h = random_polygon(seed, n)
    g = grasp_function(h)
    rnd = random.Random(100 + seed)
    lo = Fraction(rnd.randint(10, 20), 100)
    hi = lo + Fraction(rnd.randint(1, 8), 100)
    r = plan_mu_range(h, (lo, hi), "path", gamma=g)
    if not r.feasible:
        assert r.status == PlanStatus.UNDECIDED and r.kind in (NoPlanKind.HULL_STALLS, NoPlanKind.BUDGET,
                                                               NoPlanKind.RANGE_SPREAD)
        pytest.skip(f"no range plan found for seed {seed} (undecided, reported so)")
    _check_plan_for_range(h, g, r, lo, hi, rnd, trials=1)
    if r.margin_lower_deg > Fraction(1, 100):
        dfun = _polygon_d(vertices_of(seed, n))
        for _ in range(2):
            mu = rnd.uniform(float(lo), float(hi))
            fin = float_finals(dfun, r.actions_deg, mu, [rnd.uniform(0, 2 * math.pi) for _ in range(30)])
            assert spread_mod(fin) < 1e-3, (mu, spread_mod(fin))


def test_most_random_polygons_get_a_range_plan():
    found = 0
    for seed in range(6):
        n = 4 + seed % 4
        h = random_polygon(seed, n)
        rnd = random.Random(100 + seed)
        lo = Fraction(rnd.randint(10, 20), 100)
        hi = lo + Fraction(rnd.randint(1, 8), 100)
        found += plan_mu_range(h, (lo, hi), "path").feasible
    assert found >= 4


def test_triangle_same_final_for_every_mu():
    h, g = builtin("triangle")
    r = plan_mu_range(h, (Fraction(1, 5), Fraction(1, 4)), "path", gamma=g)
    assert r.feasible and r.final is not None
    for mu in inside(Fraction(1, 5), Fraction(1, 4), 2):
        v = verify_plan(deterministic_map(g, frictional_orientations(h, mu), "path"), r.actions)
        assert v.ok and v.final == r.final


# ------------------------------------------------------------------ no plan

def test_no_plan_when_hi_reaches_mu_disk():
    """mu_disk of the 3 x 2 ellipse is 5/12 (docs/critical.md): at mu = HI >= 5/12
    Gamma_d has no step, so no plan works at HI (proven); just below it plans exist."""
    h, g = builtin("ellipse-3x2")
    for top in (Fraction(5, 12), Fraction(1, 2)):
        r = plan_mu_range(h, (Fraction(1, 4), top), "path", gamma=g)
        assert not r.feasible and r.proven and r.status == PlanStatus.INFEASIBLE and r.kind == NoPlanKind.RANGE_TOP
        gd = deterministic_map(g, frictional_orientations(h, top), "path")
        assert not plan(gd).feasible


def test_wide_range_reported_honestly():
    """A range too wide for one plan: either a verified plan or a reason that
    says it is not a proof."""
    h, g = builtin("ellipse-3x2")
    r = plan_mu_range(h, (Fraction(1, 100), Fraction(2, 5)), "path", gamma=g)
    if r.feasible:
        _check_plan_for_range(h, g, r, Fraction(1, 100), Fraction(2, 5), random.Random(5), trials=1)
    else:
        assert not r.proven and "not a proof" in r.reason


def test_literal_reading_refused_when_not_monotone():
    h, g = builtin("ellipse-3x2")
    r = plan_mu_range(h, (Fraction(1, 5), Fraction(1, 4)), "literal", gamma=g)
    assert not r.feasible and not r.proven and r.kind == NoPlanKind.RANGE_LITERAL


# ---------------------------------------------------------------------- CLI

def test_cli_range_json(capsys):
    code, out, err = run(capsys, "plan", "ellipse-3x2", "--model", "deterministic", "--mu", "0.2..1/4", "--json")
    assert code == 0
    rep = json.loads(out)
    assert rep["mu_range"] == ["1/5", "1/4"] and rep["feasible"] and rep["length"] == 4
    for key in ("actions", "actions_deg", "margin", "margin_deg", "margin_lower_deg", "safe_windows_deg",
                "final", "final_deg", "period_deg", "optimal", "verified", "status", "final_range"):
        assert key in rep
    assert rep["final_depends_on_mu"] is True and rep["final"] is None
    code, out, _ = run(capsys, "plan", "ellipse-3x2", "--model", "deterministic", "--mu", "1/5..1/4")
    assert code == 0 and "every mu in [1/5, 1/4]" in out and "moves with mu" in out


def test_cli_range_no_plan(capsys):
    code, out, _ = run(capsys, "plan", "ellipse-3x2", "--model", "deterministic", "--mu", "1/4..1", "--json")
    rep = json.loads(out)
    assert code == 0 and not rep["feasible"] and rep["proven"] and rep["no_plan_kind"] == "range-top"


@pytest.mark.parametrize("mu, needle", [("1/4..1/8", "lower end is above"), ("a..b", "LO..HI"),
                                        ("1/4..1/2/3", "LO..HI")])
def test_cli_range_errors(capsys, mu, needle):
    code, out, err = run(capsys, "plan", "ellipse-3x2", "--model", "deterministic", "--mu", mu)
    assert code == 2 and out == ""
    assert_one_line_error(err, f"--mu {mu}", needle)


def test_cli_range_negative_and_wrong_model(capsys):
    code, out, err = run(capsys, "plan", "ellipse-3x2", "--model", "deterministic", "--mu=-1..2")
    assert code == 2 and out == ""
    assert_one_line_error(err, ">= 0")
    code, out, err = run(capsys, "plan", "ellipse-3x2", "--model", "nondeterministic", "--mu", "1/8..1/4")
    assert code == 2 and out == ""
    assert_one_line_error(err, "--model deterministic")
    code, out, err = run(capsys, "plan", "ellipse-3x2", "--model", "deterministic", "--mu", "1/8..1/4",
                         "--frontier")
    assert code == 2
    assert_one_line_error(err, "--frontier")


def test_literal_reading_where_monotone():
    """The built-in triangle's literal extreme maps are monotone on [1/5, 1/4]:
    the range plan verifies with the literal Gamma_d at every sampled mu."""
    h, g = builtin("triangle")
    lo, hi = Fraction(1, 5), Fraction(1, 4)
    r = plan_mu_range(h, (lo, hi), "literal", gamma=g)
    assert r.feasible and r.margin.ok
    for mu in inside(lo, hi, 3):
        gd = deterministic_map(g, frictional_orientations(h, mu), "literal")
        assert verify_plan(gd, r.actions).ok, mu
        assert verify_plan(gd, [turn(x, (-1) ** i * 0.9 * r.margin_deg) for i, x in enumerate(r.actions)]).ok, mu
