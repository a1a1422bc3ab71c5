"""exactgrasp.planning.wedge: the preimage chain of the wedge reading,
checked against a hand derivation (the square), against the exact planner
(seeded random polygons: the same verdict and the same shortest length) and
its mu* against a bisection with the planner at rationals on either side."""
from __future__ import annotations

import json
import math
import random
from fractions import Fraction

import pytest

from exactgrasp.mechanics import NondeterministicMap, frictional_orientations, grasp_function
from exactgrasp.mechanics.bounds import mu_disk
from exactgrasp.numbers import Real
from exactgrasp.parts.builtin import load_builtin
from exactgrasp.parts.hull import convex_hull
from exactgrasp.parts.loader import loads_part
from exactgrasp.planning.planner import plan
from exactgrasp.planning.wedge import NotPolygonal, critical_wedge, region, wedge_chain


def _poly(pts):
    return convex_hull(loads_part(json.dumps({"name": "x", "polygon": [[str(x), str(y)] for x, y in pts]})))


def _planner(h, mu, levels=300):
    F = frictional_orientations(h, mu)
    return plan(NondeterministicMap(grasp_function(h), F, "wedge"), max_levels=levels, margin=False)


SQUARE = [(0, 0), (1, 0), (1, 1), (0, 1)]


@pytest.mark.parametrize("mu", [Fraction(1, 4), Fraction(1, 3), Fraction(2, 5), Fraction(1, 2), Fraction(3, 4)])
def test_square_chain_by_hand(mu):
    # The unit square (period 90 deg, one step [-45, 45) with fixed point 0 per period): F is
    # (45 - a, 45 + a) around each step end (a = atan mu), so the first image cl(F) + {0} has gaps of
    # 45 - a on both sides of 0 and hull h1 = 45 + a; the starts that surely end at 0 are
    # (-45 + a, 45 - a): l0 = 90 - 2a.  For 45 < l < 90 the best preimage gains 90 - a - l in all
    # (docs/critical.md), so W(l) = 90 - a; for 45 - a <= l <= 45 it is l + 45 - a.
    a = math.degrees(math.atan(mu))
    c = wedge_chain(_poly(SQUARE), mu)
    assert c.h1.degrees() == pytest.approx(45 + a, abs=1e-9)
    # the hand chain: l0, then W(l) = l + 45 - a for l <= 45 and 90 - a for 45 < l < 90, until the
    # width passes h1 (a plan: one squeeze for the first image, one per width) or stops growing
    want, squeezes = [90 - 2 * a], None
    while True:
        if want[-1] > 45 + a + 1e-9:
            squeezes = len(want) + 1
            break
        nxt = want[-1] + 45 - a if want[-1] <= 45 else 90 - a
        if nxt <= want[-1] + 1e-9:
            break
        want.append(nxt)
    assert c.widths_deg() == pytest.approx(want, abs=1e-9)
    assert c.plan is (squeezes is not None) and c.squeezes == squeezes
    g = wedge_chain(_poly(SQUARE), mu, robust=False)
    assert g.plan is c.plan
    r = _planner(_poly(SQUARE), mu)
    assert r.feasible is c.plan and (not r.feasible or len(r.actions) == squeezes)


def test_square_mu_star_is_tan_22_5_degrees():
    # by the hand chain above: a plan exactly when 90 - a > 45 + a, i.e. a < 22.5 deg
    w = critical_wedge(_poly(SQUARE))
    assert isinstance(w.mu_star, Real) and w.mu_star == Real.sqrt(2) - 1
    assert w.below.plan and not w.above.plan and w.K in (2, -2)


def test_triangle_mu_star_is_38_131_and_the_planner_agrees():
    # the built-in triangle (0,0), (4,0), (3/2,3): steps of measure m1, m2, m3 with tan = 2, 6/5 and
    # 16/7 (= mu2); the critical comparison is alpha = m3 - m2, so
    # mu* = (16/7 - 6/5) / (1 + 16/7 * 6/5) = 38/131
    h = convex_hull(load_builtin("triangle"))
    t3, t2 = Fraction(16, 7), Fraction(6, 5)
    hand = (t3 - t2) / (1 + t3 * t2)
    w = critical_wedge(h)
    assert w.mu_star == hand == Fraction(38, 131)
    assert w.at == (False, True)    # no plan with margin at mu* (a measure-zero plan is not excluded)
    # bisection with the exact planner (independent of the chain) at rationals on either side
    below, above = Fraction(289, 1000), Fraction(291, 1000)
    assert below < hand < above
    r = _planner(h, below)
    assert r.feasible and r.verified and len(r.actions) == 7
    r = _planner(h, above)
    assert not r.feasible
    assert not wedge_chain(h, above, robust=False).plan        # the proof of no plan
    assert wedge_chain(h, below).plan and wedge_chain(h, below).squeezes == 7


def test_rectangle_2x1_mu_star_golden():
    # mu* = tan(atan(2)/2) = (sqrt 5 - 1)/2 for the 2 x 1 rectangle; the planner finds a plan just
    # below and none just above
    h = convex_hull(load_builtin("rectangle-2x1"))
    w = critical_wedge(h)
    assert w.mu_star == (Real.sqrt(5) - 1) / 2
    assert _planner(h, Fraction(61, 100)).feasible and not _planner(h, Fraction(63, 100)).feasible


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_chain_matches_the_planner_on_random_polygons(seed):
    rng = random.Random(seed)
    done = 0
    while done < 3:
        pts = [(rng.randint(-20, 20), rng.randint(-20, 20)) for _ in range(rng.randint(3, 6))]
        try:
            h = _poly(pts)
        except Exception:
            continue
        if len(h.pieces) < 3:
            continue
        done += 1
        md = Fraction(float(mu_disk(h))).limit_denominator(100)
        for mu in (md * rng.randint(5, 40) / 100, md * rng.randint(40, 95) / 100):
            c = wedge_chain(h, mu)
            g = wedge_chain(h, mu, robust=False)
            r = _planner(h, mu)
            assert c.plan == g.plan == r.feasible, (pts, mu)
            if c.plan:
                assert len(r.actions) == c.squeezes, (pts, mu)


def test_region_is_where_the_verdict_holds():
    # the alpha-region of a chain: evaluations inside it give the same widths' structure and verdict
    h = convex_hull(load_builtin("triangle"))
    c = wedge_chain(h, Fraction(1, 5))
    lo, hi, _, _ = region(c)
    tl, th = float(lo.mid().tan()), float(hi.mid().tan())
    assert tl < 0.2 < th
    inner = Fraction(th).limit_denominator(1000)
    inner = inner if inner < Fraction(th) else inner - Fraction(1, 1000)
    c2 = wedge_chain(h, inner)
    assert c2.plan == c.plan and c2.squeezes == c.squeezes


def test_curved_parts_are_refused():
    with pytest.raises(NotPolygonal):
        wedge_chain(convex_hull(load_builtin("ellipse-3x2")), Fraction(1, 10))


def test_smallest_theorem3_counterexample():
    # docs/paper-claims.md: the triangle (0,0), (2,0), (1,2) at mu = 1/3 < mu1 = mu_critical = 1/2, no
    # fixed point frictional, and no guaranteed plan in the wedge reading (the generous chain stalls:
    # 26.565, 45 and again 45 deg, below the first image's hull of 161.565 deg); mu* = 2/11
    from exactgrasp.mechanics.bounds import fixed_points_frictional, theorem3_bounds
    h = _poly([(0, 0), (2, 0), (1, 2)])
    b = theorem3_bounds(h)
    assert b.mu1 == Fraction(1, 2) and b.mu_critical == Fraction(1, 2)
    mu = Fraction(1, 3)
    assert fixed_points_frictional(h, mu) == []
    g = wedge_chain(h, mu, robust=False)
    assert not g.plan and g.widths_deg() == pytest.approx([math.degrees(math.atan(0.5)), 45.0], abs=1e-9)
    assert g.h1.degrees() == pytest.approx(161.56505117707798, abs=1e-9)
    assert not _planner(h, mu).feasible
    w = critical_wedge(h)
    assert w.mu_star == Fraction(2, 11)
    r = _planner(h, Fraction(1, 6))
    assert r.feasible and len(r.actions) == wedge_chain(h, Fraction(1, 6)).squeezes == 6


def test_plan_proves_no_wedge_plan_by_the_chain(tmp_path, capsys):
    """`plan` in the wedge reading: where its hull search stalls, the generous
    chain turns "not a proof" into a proof (the triangle (0,0),(2,0),(1,2),
    mu* = 2/11: no plan at 1/5 and 1/3, a plan at 1/6; at mu* itself it stays
    undecided)."""
    from support import run
    part = tmp_path / "tri.json"
    part.write_text(json.dumps({"name": "tri212", "points": [[0, 0], [2, 0], [1, 2]]}))
    want = {"1/3": ("infeasible", "wedge-chain"), "1/5": ("infeasible", "wedge-chain"),
            "2/11": ("undecided", "hull-stalls"), "1/6": ("feasible", "none")}
    for mu, (status, kind) in want.items():
        code, out, _ = run(capsys, "plan", str(part), "--model", "nondeterministic", "--mu", mu, "--json")
        d = json.loads(out)
        assert code == 0 and d["status"] == status, (mu, d["status"])
        if status != "feasible":
            assert d["no_plan_kind"] == kind and d["proven"] == (status == "infeasible")
        else:
            assert d["verified"] and d["length"] == 6
