"""The margin-optimal class sequence of step functions (exactgrasp.planning.robust,
docs/planning.md, "Margins"): the bisection (with its float64 guide and the
exact decisions at the two ends of its bracket) against an independent
brute-force dynamic programme over every class sequence, at 40 digits.

For a monotone step function a k-squeeze plan's classes are runs of steps
r_2, ..., r_k (the last a single step); the window of squeeze i is the run's
width minus the length of the hull before it (L_1, the hull of the fixed
points, then the image of r_{i-1}), and the centred plan's class margin is a
quarter of the least window.  h_k(L) = max over single steps s of W(s) - L,
h_m(L) = max over runs r of min(W(r) - L, h_{m+1}(img r)); the best class
margin of all k-squeeze plans is h_2(L_1) / 4.
"""
import math
import random
from fractions import Fraction

import mpmath
import pytest

from exactgrasp import PartSpec, convex_hull, grasp_function
from exactgrasp.planning import plan
from exactgrasp.planning.robust import best_step_plan
from exactgrasp.planning.verify import as_action_map

mpmath.mp.dps = 40


def _deg(o):
    m = o._turn_ball(200, scale=lambda pi: 180 / pi).mid()
    man, exp = m.man_exp()
    return mpmath.mpf(int(man)) * mpmath.mpf(2) ** int(exp)


def brute_best_class_margin(g, k):
    """h_2(L_1) / 4 (module docstring), in degrees, at 40 digits."""
    amap = as_action_map(g)
    ps = g.pieces
    n = len(ps)
    N = n // amap.copies
    S = [_deg(p.start) for p in ps]
    F = [_deg(p.fixed) for p in ps]
    # lift: starts increase, fixed points increase (one wrap each)
    SL, FL = [], []
    for q in range(3):
        for i in range(n):
            SL.append(S[i] + 360 * q)
    for i in range(1, n):
        if S[i] < S[i - 1]:
            for q in range(3):
                for j in range(i, n):
                    SL[q * n + j] += 360
            break
    c = 0
    fl = []
    for i in range(n):
        if i and F[i] < F[i - 1]:
            c += 1
        fl.append(F[i] + 360 * c)
    FL = [x + 360 * q for q in range(3) for x in fl]
    runs = [(i, j) for i in range(N) for j in range(i, i + N - 1)]
    W = {r: SL[r[1] + 1] - SL[r[0]] for r in runs}
    img = {r: FL[r[1]] - FL[r[0]] for r in runs}
    L1 = min(FL[i + N - 1] - FL[i] for i in range(N))

    def h(m, L):
        if m == k:
            return max(W[r] - L for r in runs if r[0] == r[1])
        return max(min(W[r] - L, memo[m + 1][r]) for r in runs)

    memo = {}
    for m in range(k, 2, -1):
        memo[m] = {r: h(m, img[r]) for r in runs}
    return h(2, L1) / 4


def polygon(seed, n):
    rnd = random.Random(seed)
    pts = []
    for j in range(n):
        th = 2 * math.pi * (j + 0.4 * (rnd.random() - 0.5)) / n
        rr = 1 + rnd.random()
        pts.append((Fraction(round(rr * math.cos(th) * 100), 100), Fraction(round(rr * math.sin(th) * 100), 100)))
    return convex_hull(PartSpec(f"p{seed}", points=tuple(pts)))


@pytest.mark.parametrize("seed,n", [(1, 5), (2, 6), (3, 7), (4, 8), (5, 9), (6, 11), (7, 13), (8, 16)])
def test_bisection_meets_the_brute_force_best(seed, n):
    g = grasp_function(polygon(seed, n))
    r = plan(g)
    if not r.feasible or r.length < 2:
        pytest.skip("no multi-squeeze plan")
    best = brute_best_class_margin(g, r.length)
    assert best > 0
    # proven upper bound: at or above the true best; the plan: within the bisection's 1e-5 of it
    assert r.best_margin_upper_deg >= float(best) * (1 - 1e-12)
    assert r.margin_deg <= float(best) * (1 + 1e-12)
    assert r.margin_deg >= float(best) * (1 - 3e-5)
    assert r.best_margin_upper_deg <= float(best) * (1 + 3e-5)


def test_bracket_is_tight_on_a_near_regular_100_gon():
    """The float guide brackets the best width; the two exact calls at its ends
    close the bracket to 1e-5 (relative)."""
    import sys
    from pathlib import Path
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
    from bench_planning import ngon
    g = grasp_function(ngon(100))
    k = plan(g, margin=False).length
    acts, cls, lo, hi = best_step_plan(as_action_map(g), k)
    assert 0 < lo < hi and hi / lo < 1 + 1e-5
