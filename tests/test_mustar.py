"""exactgrasp.planning.mustar and ``exactgrasp critical``: the exact
critical friction mu*, checked against hand-derived closed forms and the
planner's ladder (verified plans below, proven non-existence at mu*)."""
from __future__ import annotations

import json
import random
from fractions import Fraction

import pytest

from exactgrasp.cli import main
from exactgrasp.parts.hull import convex_hull
from exactgrasp.parts.builtin import load_builtin
from exactgrasp.parts.loader import loads_part
from exactgrasp.planning.mustar import exact_critical_friction, to_json


def _hull(spec):
    spec = dict(spec, name="x")
    return convex_hull(loads_part(json.dumps(spec)))


def _q(v):
    return str(v)


@pytest.mark.parametrize("seed", [0, 1])
def test_rectangle_family_mu_star_is_the_aspect_ratio(seed):
    # a x b rectangle, a > b: the contact chord is a diagonal; |d'|/d = tan psi is largest, a/b, just
    # before and after the long edge lies flush (the diagonal at atan(a/b) from the jaw normal), so
    # mu_disk = a/b; below it Gamma_d keeps a step (Algorithm A'), at and above it it is the identity
    rng = random.Random(seed)
    b = Fraction(rng.randint(1, 9), rng.randint(1, 9))
    a = b * Fraction(rng.randint(11, 30), 10)
    res = exact_critical_friction(_hull({"polygon": [[0, 0], [_q(a), 0], [_q(a), _q(b)], [0, _q(b)]]}))
    assert res.mu_star == a / b and res.side == "no plan"
    found = [(mu, ok) for mu, ok, _, _ in res.ladder[:-1]]
    assert all(ok for _, ok in found)                       # verified plans below mu*
    assert res.ladder[-1][0] == a / b and res.ladder[-1][1] is False and res.ladder[-1][2] is True


def test_ellipse_mu_star_closed_form():
    # d = 2 sqrt(a^2 sin^2 + b^2 cos^2): |d'|/d = (a^2 - b^2) t / (a^2 t^2 + b^2), t = tan theta, largest at
    # t = b/a: (a^2 - b^2) / (2 a b); for the 3 x 2 ellipse 5/12
    res = exact_critical_friction(_hull({"ellipse": {"a": 3, "b": 2}}), ladder=(Fraction(1, 2),))
    assert Fraction(res.mu_star) == Fraction(5, 12) and res.side == "no plan"
    assert res.ladder[0][1]


def test_builtin_triangle_and_interval_reading():
    h = convex_hull(load_builtin("triangle"))
    res = exact_critical_friction(h, "deterministic", "path", ladder=(Fraction(1, 2),))
    assert res.mu_star == Fraction(5, 6) and res.mu1 == Fraction(7, 16)
    res = exact_critical_friction(h, "nondeterministic", "interval")
    assert res.mu_star == 0 and res.side == "plan"
    assert all((not ok) and proven for _, ok, proven, _ in res.ladder)


def test_cli_critical_json(capsys):
    rc = main(["critical", "rectangle-2x1", "--model", "deterministic", "--json"])
    rep = json.loads(capsys.readouterr().out)
    assert rc == 0 and rep["mu_star"] == "2" and rep["mu_star_float"] == 2.0 and rep["mu1"] == "1/2"
    assert rep["mu_star_side"] == "no plan" and set(rep["proof"]) == {"below", "above", "at"}
    rc = main(["critical", "rectangle-2x1", "--model", "deterministic", "--reading", "wedge"])
    assert rc == 2 and capsys.readouterr().err.count("\n") == 1


def test_cli_critical_wedge_triangle_json(capsys):
    # the wedge reading on a polygon is exact: the built-in triangle's mu* = 38/131 = tan(m3 - m2)
    # (tests/test_wedge.py derives it from the step measures and checks it with the planner)
    rc = main(["critical", "triangle", "--model", "nondeterministic", "--reading", "wedge", "--json"])
    rep = json.loads(capsys.readouterr().out)
    assert rc == 0 and rep["exact"] is True and rep["mu_star"] == "38/131" and rep["mu_star_side"] == "no plan"
    assert rep["mu_star_polynomial"] == ["-38", "131"] and rep["mu1"] == "7/16"
    assert rep["chain_below"]["squeezes"] == 7 and rep["ladder"][0]["plan"] is True
    assert rep["ladder"][0]["squeezes"] == 7 and rep["ladder"][1]["plan"] is False
    assert Fraction(rep["chain_below"]["mu"]) < Fraction(38, 131) < Fraction(rep["chain_above"]["mu"])
    assert rep["chain_above"]["widths_deg"][-1] < rep["chain_above"]["hull_deg"]


def test_wedge_on_a_curved_part_is_a_bracket():
    res = exact_critical_friction(_hull({"ellipse": {"a": 3, "b": 2}}), "nondeterministic", "wedge")
    assert res.mu_star is None and res.bracket is not None and "needs a polygon" in res.proof["at"]


def test_ladder_points_are_simplest_rationals_below_mu_star():
    # the 12-gon with r = sqrt(2): mu_disk = tan 15 deg = 2 - sqrt(3) (irrational); ladder_mu(md, t) is the
    # simplest rational in [9t/10, t] md, checked here by brute force over denominators
    import math
    from exactgrasp.planning.mustar import ladder_mu
    from exactgrasp.mechanics.bounds import theorem3_bounds
    h = _hull({"regular_polygon": {"n": 12, "r": "sqrt(2)"}})
    md = theorem3_bounds(h).mu_disk
    x = 2 - math.sqrt(3)
    assert abs(float(md) - x) < 1e-15
    for t in (Fraction(1, 2), Fraction(3, 4), Fraction(1, 4)):
        mu = ladder_mu(md, t)
        assert 0 < mu < md and float(t) * 0.9 * x <= mu <= float(t) * x
        for q in range(1, mu.denominator):          # no smaller denominator in the window
            assert not any(float(t) * 0.9 * x <= Fraction(p, q) <= float(t) * x
                           for p in range(math.floor(q * x * float(t) * 0.9), math.ceil(q * x * float(t)) + 1))
    assert ladder_mu(Fraction(3), Fraction(1, 2)) == Fraction(3, 2)


def test_deterministic_ladder_reports_budget_not_an_answer():
    # a CPU budget of 1 s cannot plan at the ladder points of the quartic y = t^4 - t^2 (several seconds each,
    # benchmarks/README.md): the entries say "budget" and the proof says so; the exact mu* is unaffected
    from exactgrasp.planning.mustar import LadderStatus
    h = _hull({"curves": [{"x": "t", "y": "t**4 - t**2", "t": [-2, 2]}]})
    res = exact_critical_friction(h, "deterministic", "path", ladder=(Fraction(3, 4),), ladder_budget_s=1)
    assert res.side == "no plan" and abs(float(res.mu_star) - 2.0924502890997503) < 1e-12
    assert res.ladder and all(e.status in (LadderStatus.BUDGET, LadderStatus.PLAN) for e in res.ladder)
    assert any(e.status is LadderStatus.BUDGET and e.cpu_budget for e in res.ladder)
    rep = to_json(res, "quartic")
    for e in rep["ladder"]:
        assert e["status"] in ("budget", "plan")
        if e["status"] == "budget":
            assert e["cpu_budget"] is True and "CPU budget ran out" in rep["proof"]["below"]
