"""The mixed Algorithm A (exactgrasp/planning/push_intervals.py): shortest plans
of squeezes and push-grasps, proven shortest, and their class margins.

Independent checks:
- a brute force over *every* class sequence (open classes and class
  boundaries, both kinds) of the exact maps, breadth first with duplicate
  states merged, agrees with the planner's length on seeded random 4- to
  8-gons without symmetry (nothing shorter; a plan at that length);
- with squeezes only, the mixed recursion gives the squeeze planner's
  Algorithm A bound (a separate implementation);
- the vectorised levels equal the exact two-pointer sweep;
- an own float simulator (vertices, float centroid, Mason's rule for the
  push, the width's derivative for the squeeze, stepping and bisection)
  replays the printed decimals with random errors below the stated margin
  from a grid of starts, and exact propagation checks perturbed exact plans.
"""
import math
import random
from fractions import Fraction

import pytest

from exactgrasp import Orientation, PartSpec, convex_hull, grasp_function
from exactgrasp.mechanics.push import push_function
from exactgrasp.planning.intervals import interval_plan
from exactgrasp.planning.push import ActionKind, PushGraspAction, plan_push_grasp, verify_mixed_plan
from exactgrasp.planning.robust import angle_of_deg as _angle_of_deg
from exactgrasp.planning.push_intervals import (_Family, chain_actions, chain_certificate,
                                                mixed_applies, mixed_interval_plan, mixed_margin_chain)
from exactgrasp.planning.search import action_classes
from exactgrasp.planning.state import FULL
from exactgrasp.planning.verify import as_action_map

SEEDS = [(n, s) for n in range(4, 9) for s in (1, 2, 3)]


def random_polygon(n, seed):
    rnd = random.Random(1000 * n + seed)
    pts = []
    for k in range(n):
        a = 2 * math.pi * (k + rnd.random() * 0.8) / n
        rr = rnd.uniform(0.5, 1.5)
        pts.append((Fraction(round(rr * math.cos(a) * 1000), 1000), Fraction(round(rr * math.sin(a) * 1000), 1000)))
    return convex_hull(PartSpec(f"r{n}-{seed}", points=tuple(pts)))


def problem(h):
    g, pf = grasp_function(h), push_function(h)
    sq, pa = as_action_map(g), PushGraspAction(pf)
    return g, pf, sq, pa


# ------------------------------------------------------------ brute force

def brute_force_length(sq, pa, max_depth):
    """The least number of actions (<= max_depth) orienting the part modulo
    360, over every class (open arcs and their boundary points) of both kinds
    at every state, or None when there is none up to max_depth."""
    T = Orientation(1, 0)
    level = {}
    for m in (sq, pa):
        s = m.image(FULL, Orientation(1, 0))
        level[s.key()] = s
    for depth in range(1, max_depth + 1):
        if any(s.is_points() and len(s.points) == 1 for s in level.values()):
            return depth
        if depth == max_depth:
            return None
        nxt = {}
        for s in level.values():
            for m in (sq, pa):
                for c in action_classes(s.feature_angles(), m.starts, T, 1):
                    t = m.image(s, c[3])
                    nxt.setdefault(t.key(), t)
        level = nxt
    return None


@pytest.mark.parametrize("n,seed", SEEDS)
def test_brute_force_agrees_with_the_interval_bound(n, seed):
    h = random_polygon(n, seed)
    g, pf, sq, pa = problem(h)
    res = plan_push_grasp(g, pf)
    assert res.feasible and res.period_deg == 360.0 and "Algorithm A" in res.algorithm
    assert res.optimal and res.lower_bound == res.length
    L = res.length
    depth = min(L, 4)
    bf = brute_force_length(sq, pa, depth)
    if L <= 4:
        assert bf == L
    else:
        assert bf is None          # nothing of length <= 4 < L
    assert verify_mixed_plan(g, pf, res.actions, res.kinds).ok


def test_squeezes_only_match_the_squeeze_planner():
    for n, seed in SEEDS:
        h = random_polygon(n, seed)
        g = grasp_function(h)
        amap = as_action_map(g)
        ref = interval_plan(amap)
        mine = mixed_interval_plan([(ActionKind.SQUEEZE, amap.g)], amap.copies)
        assert mine.lower_bound == ref.lower_bound, (n, seed)


def test_vectorised_levels_equal_the_exact_sweep():
    for n, seed in SEEDS[::2]:
        h = random_polygon(n, seed)
        g, pf, sq, pa = problem(h)
        fam = _Family([(ActionKind.SQUEEZE, sq.g), (ActionKind.PUSH_GRASP, pa.step_function())], 1)
        w = fam.widest_step()
        for E in (None, _angle_of_deg(0.5), _angle_of_deg(3.0)):
            from exactgrasp.planning.intervals import angle_bounds
            eb = None if E is None else angle_bounds(E)
            cur = w
            for _ in range(4):
                a, b = fam.level(cur, E, eb), fam.level_exact(cur, E, eb)
                assert (a is None) == (b is None)
                if a is None:
                    break
                assert fam.width_cmp(a, b) == 0
                cur = a


def test_mixed_applies_refuses_ramps():
    from exactgrasp.parts.builtin import load_builtin
    h = convex_hull(load_builtin("pie-40"))
    g = grasp_function(h)
    assert "ramps" in mixed_applies([(ActionKind.SQUEEZE, as_action_map(g).g)], 1)


# ------------------------------------------------------------ margins

def test_knife_edge_certifies_zero():
    h = random_polygon(6, 1)
    g, pf, sq, pa = problem(h)
    fam = _Family([(ActionKind.SQUEEZE, sq.g), (ActionKind.PUSH_GRASP, pa.step_function())], 1)
    ia = mixed_interval_plan([(ActionKind.SQUEEZE, sq.g), (ActionKind.PUSH_GRASP, pa.step_function())], 1)
    acts, kinds = chain_actions(fam, ia.first, ia.runs, centre=True)
    good = chain_certificate(fam, ia.first, ia.runs, acts)
    assert good.lower_deg > 0
    # the second action on the closed end of its window: lo - S_a (lower end exactly on the class start)
    m0 = fam.maps[ia.first]
    hi0 = fam.hull(ia.first)
    b, a, e = ia.runs[0]
    edge = m0.fx(hi0) - fam.maps[b].st(a)
    bad = chain_certificate(fam, ia.first, ia.runs, [acts[0], edge] + acts[2:])
    assert bad.lower_deg == 0


@pytest.mark.parametrize("n,seed", SEEDS[::3])
def test_margin_below_its_proven_upper_bound(n, seed):
    h = random_polygon(n, seed)
    g, pf, sq, pa = problem(h)
    res = plan_push_grasp(g, pf)
    if res.length < 2:
        return
    assert res.margin is not None and res.best_margin_upper_deg is not None
    assert 0 < float(res.margin) <= res.best_margin_upper_deg
    assert float(res.margin) >= 0.995 * res.best_margin_upper_deg       # bisection and centring lose little
    fam = _Family([(ActionKind.SQUEEZE, sq.g), (ActionKind.PUSH_GRASP, pa.step_function())], 1)
    # the refutation re-checked at a window 1 % above the bound, and a chain at the certified margin
    assert mixed_margin_chain(fam, res.length, _angle_of_deg(4 * res.best_margin_upper_deg * 1.01)) is None
    assert mixed_margin_chain(fam, res.length, _angle_of_deg(4 * float(res.margin))) is not None
    # one action shorter is impossible at any margin (the interval bound)
    assert mixed_margin_chain(fam, res.length - 1, _angle_of_deg(1e-6)) is None


def _perturbed(actions, eps_deg, rnd):
    out = []
    for a in actions:
        t = a.radians() + math.radians(rnd.uniform(-eps_deg, eps_deg))
        out.append(Orientation(Fraction(math.cos(t)).limit_denominator(10 ** 12),
                               Fraction(math.sin(t)).limit_denominator(10 ** 12)))
    return out


@pytest.mark.parametrize("n,seed", SEEDS[1::3])
def test_perturbed_exact_plans_orient(n, seed):
    h = random_polygon(n, seed)
    g, pf, sq, pa = problem(h)
    res = plan_push_grasp(g, pf)
    eps = float(res.margin) * 0.999
    rnd = random.Random(seed)
    for _ in range(10):
        assert verify_mixed_plan(g, pf, _perturbed(res.actions, eps, rnd), res.kinds).ok


# ------------------------------------------------------ own float simulator

class FloatPart:
    """A polygon in floats: centroid by the shoelace formula; at orientation
    theta (the part rotated counter-clockwise by theta) a push turns it the
    way that lowers its highest point above the centroid (Mason's rule: the
    pushing force's moment, -dx, with dx the highest vertex's horizontal
    offset from the centroid) and a squeeze the way that lowers its width
    (the rate of the width is x_top - x_bottom); each runs until that rate
    changes sign (steps of 0.05 degrees, then bisection)."""

    def __init__(self, pts):
        A = cx = cy = 0.0
        for (x0, y0), (x1, y1) in zip(pts, pts[1:] + pts[:1]):
            w = x0 * y1 - x1 * y0
            A += w / 2
            cx += (x0 + x1) * w / 6
            cy += (y0 + y1) * w / 6
        self.c = (cx / A, cy / A)
        self.v = [(x - self.c[0], y - self.c[1]) for x, y in pts]

    def _rate(self, kind, t):
        c, s = math.cos(t), math.sin(t)
        rot = [(x * c - y * s, x * s + y * c) for x, y in self.v]
        top = max(rot, key=lambda p: p[1])
        if kind == "push-grasp":
            return top[0]
        bot = min(rot, key=lambda p: p[1])
        return top[0] - bot[0]

    def settle(self, kind, t):
        h = math.radians(0.05)
        r = self._rate(kind, t)
        if r == 0:
            return t
        sgn = 1.0 if r > 0 else -1.0
        for _ in range(8000):
            t2 = t - sgn * h
            r2 = self._rate(kind, t2)
            if r2 == 0:
                return t2
            if (r2 > 0) != (sgn > 0):
                a, b = t, t2
                for _ in range(60):
                    mid = (a + b) / 2
                    if (self._rate(kind, mid) > 0) == (sgn > 0):
                        a = mid
                    else:
                        b = mid
                return (a + b) / 2
            t = t2
        raise AssertionError("no rest found")

    def run(self, psi_deg, actions_deg, kinds):
        psi = math.radians(psi_deg)
        for phi, k in zip(actions_deg, kinds):
            psi = math.radians(phi) + self.settle(k, psi - math.radians(phi))
        return math.degrees(psi) % 360.0


def _dist(a, b):
    x = (a - b) % 360.0
    return min(x, 360.0 - x)


def _vertices(h):
    return [(float(item[1][0]), float(item[1][1])) for item in h.boundary() if item[0] == "vertex"]


def test_float_simulator_against_the_exact_push_function():
    """The simulator's push settles on the exact push function's fixed points."""
    h = random_polygon(7, 2)
    pf = push_function(h)
    part = FloatPart(_vertices(h))
    g = pf.step_ramp()
    for k in range(0, 360, 7):
        th = math.radians(k + 0.31)
        o = Orientation(Fraction(math.cos(th)).limit_denominator(10 ** 9), Fraction(math.sin(th)).limit_denominator(10 ** 9))
        want = g(o).degrees()
        got = math.degrees(part.settle("push-grasp", th)) % 360
        assert _dist(want, got) < 1e-6


@pytest.mark.parametrize("n,seed", SEEDS[::2])
def test_printed_plan_survives_errors_in_float_simulation(n, seed):
    """The printed decimals, each moved by a random error of at most 0.98 of
    the stated margin of the decimals (one error tuple per start), orient
    every start of a 7-degree grid to the exact final orientation moved by
    the last action's error."""
    h = random_polygon(n, seed)
    g, pf, sq, pa = problem(h)
    res = plan_push_grasp(g, pf)
    part = FloatPart(_vertices(h))
    eps = 0.98 * float(res.margin_lower_deg)
    rnd = random.Random(seed)
    final = res.final.degrees()
    for psi in range(0, 360, 7):
        d = [rnd.uniform(-eps, eps) for _ in res.actions_deg]
        acts = [a + e for a, e in zip(res.actions_deg, d)]
        typed_off = float(res.typed_degrees[-1]) - res.actions[-1].degrees()
        got = part.run(psi + 0.123, acts, res.action_kinds)
        assert _dist(got, final + d[-1] + typed_off) < 1e-5, (psi, got, final)


# ------------------------------------------- A' bound (ramps, bracketed maxima)

def test_ramp_bound_meets_the_exact_length_on_polygons():
    """The over-estimated A' bound (enclosures, ramps allowed) is a lower
    bound; on polygons it meets the exact interval length."""
    from exactgrasp.planning.push_intervals import mixed_ramp_lower_bound, push_table, squeeze_table
    for n, seed in SEEDS:
        h = random_polygon(n, seed)
        g, pf, sq, pa = problem(h)
        res = plan_push_grasp(g, pf)
        lb, _ = mixed_ramp_lower_bound([squeeze_table(sq, 1), push_table(pf, 1)])
        assert lb == res.length, (n, seed)


def test_pie_gets_a_proven_lower_bound():
    """The pie (a ramp in its squeeze map, two transcendental push maxima):
    4 actions found, not proven optimal, every plan has at least 3;
    consistent with a search over every class (boundaries from proxies of the
    bracketed maxima, so not itself a proof) finding no 2-action plan."""
    from exactgrasp.parts.builtin import load_builtin
    h = convex_hull(load_builtin("pie-40"))
    g, pf, sq, pa = problem(h)
    res = plan_push_grasp(g, pf)
    assert res.length == 4 and res.lower_bound == 3 and not res.optimal and "lower bound 3" in res.optimality
    assert brute_force_length(sq, pa, 2) is None


def test_cli_json_reports_bounds(capsys):
    import json
    from exactgrasp.cli import main
    assert main(["plan", "triangle", "--push-grasp", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["optimal"] and out["lower_bound"] == out["length"] == 3
    assert out["margin_deg"] <= out["best_margin_upper_deg"] and "largest class margin" in out["margin_note"]


def test_float_simulator_sees_errors_beyond_the_margin():
    """The replay above is not vacuous: errors of up to 3 times the margin
    send some grid starts elsewhere for this polygon's plan (the class margin
    is close to the plan's true margin)."""
    h = random_polygon(6, 1)
    g, pf, sq, pa = problem(h)
    res = plan_push_grasp(g, pf)
    part = FloatPart(_vertices(h))
    eps = 3 * float(res.margin_lower_deg)
    rnd = random.Random(1)
    final = res.final.degrees()
    typed_off = float(res.typed_degrees[-1]) - res.actions[-1].degrees()
    bad = 0
    for psi in range(0, 360, 7):
        d = [rnd.uniform(-eps, eps) for _ in res.actions_deg]
        got = part.run(psi + 0.123, [a + e for a, e in zip(res.actions_deg, d)], res.action_kinds)
        bad += _dist(got, final + d[-1] + typed_off) > 1e-5
    assert bad > 0
