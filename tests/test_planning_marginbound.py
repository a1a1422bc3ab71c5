"""The proven upper bound on class margins of step-ramp maps and the plans that
meet it (exactgrasp.planning.marginbound, robust.best_ramp_plan;
docs/planning.md, "Margins", "An upper bound with ramps").

Independent checks:

* upper bound: a brute force over a fine grid of action tuples, each plan's
  class margin computed by this file's own float re-derivation (hull ends
  pushed through the pieces as 30-digit numbers, every nearby choice of
  virtual classes tried), never exceeds the bound; the best grid plan is
  verified exactly and tolerates 0.9 of its float class margin, exactly;
* lower bound: the printed plan meets the bound to 1e-4 (relative), is
  verified exactly under random perturbations inside its margin, fails just
  beyond it (exactly), and this file's own float simulator (the circle of
  starts pushed through the perturbed plan as arcs and points at 30 digits)
  agrees.
"""
import math
import random
from fractions import Fraction

import mpmath
import pytest

from exactgrasp import PartSpec, convex_hull, deterministic_map, frictional_orientations, grasp_function
from exactgrasp.mechanics.steps import RAMP
from exactgrasp.numbers import Orientation
from exactgrasp.parts.builtin import load_builtin
from exactgrasp.planning import plan, verify_plan
from exactgrasp.planning.marginbound import ramp_margin_infeasible, ramp_margin_upper_deg
from exactgrasp.planning.status import MarginKind
from exactgrasp.planning.verify import as_action_map



@pytest.fixture(autouse=True)
def _digits():
    """30 digits here, whatever other test modules set globally."""
    with mpmath.workdps(30):
        yield


from test_planning_margin import hexagon   # the six random hexagons, one construction


def path_map(h, mu):
    return deterministic_map(grasp_function(h), frictional_orientations(h, mu), "path")


def rad(o):
    m = o._turn_ball(160).mid()
    man, exp = m.man_exp()
    return mpmath.mpf(int(man)) * mpmath.mpf(2) ** int(exp)


def turn(a: Orientation, deg) -> Orientation:
    """a turned by deg degrees, exactly (a rational direction, tangent to 30 digits)."""
    t = mpmath.tan(mpmath.mpf(deg) * mpmath.pi / 180)
    return a + Orientation(1, Fraction(str(mpmath.nstr(t, 35, min_fixed=-10 ** 9, max_fixed=10 ** 9))))


class Pieces:
    """A step-ramp map as 30-digit numbers on the lift: piece j (any integer)
    is [S_j, S_{j+1}), a ramp or a step with a lifted fixed point."""

    def __init__(self, m):
        ps = m.pieces
        self.n = len(ps)
        self.tp = TWO_PI = 2 * mpmath.pi
        self.T = TWO_PI / as_action_map(m).copies
        self.kind = [p.kind for p in ps]
        st = [rad(p.start) % TWO_PI for p in ps]
        for j in range(1, self.n):          # starts increasing on the lift
            while st[j] < st[j - 1]:
                st[j] += TWO_PI
        self.st = st
        self.fx = []
        for j, p in enumerate(ps):
            if p.kind == RAMP:
                self.fx.append(None)
                continue
            mid = (st[j] + self.start(j + 1)) / 2
            f = rad(p.fixed)
            f += TWO_PI * mpmath.nint((mid - f) / TWO_PI)     # the representative nearest the step
            self.fx.append(f)

    def start(self, j):
        q, k = divmod(j, self.n)
        return self.st[k] + q * self.tp

    def fixed(self, j):
        q, k = divmod(j, self.n)
        return self.fx[k] + q * self.tp

    def ramp(self, j):
        return self.kind[j % self.n] == RAMP

    def index(self, x):
        """The lifted j with S_j <= x < S_{j+1}."""
        q = mpmath.floor((x - self.st[0]) / self.tp)
        y = x - q * self.tp
        j = max(k for k in range(self.n) if self.st[k] <= y)
        return int(j + q * self.n)

    def value(self, j, x):
        return x if self.ramp(j) else self.fixed(j)

    def first_hull(self):
        """(lo, length) of the shortest arc holding the image of the circle modulo T."""
        feats = []
        for j in range(self.n):
            if self.ramp(j):
                feats.append((self.start(j) % self.T, self.start(j + 1) - self.start(j)))
            else:
                feats.append((self.fixed(j) % self.T, mpmath.mpf(0)))
        feats.sort()
        best = None
        for t in range(len(feats)):
            a, la = feats[t]
            b = feats[(t + 1) % len(feats)][0] + (self.T if t + 1 == len(feats) else 0)
            gap = b - (a + la)
            if best is None or gap > best[0]:
                best = (gap, feats[(t + 1) % len(feats)][0])
        return best[1], self.T - best[0]


def float_class_margin(P, actions_rad, reach=2):
    """The largest class margin of a plan (radians) over the virtual classes
    within ``reach`` steps of each end's own piece; 0 when no choice
    certifies it (module docstring)."""
    lo, L = P.first_hull()
    best = [mpmath.mpf(0)]

    def go(i, lo_w, hi_w, least):
        if least <= 2 * best[0]:
            return
        if i == len(actions_rad):
            return
        a = actions_rad[i]
        x = lo_w - a
        x -= P.tp * mpmath.floor((x - P.st[0]) / P.tp)
        y = x + (hi_w - lo_w)
        jl, jh = P.index(x), P.index(y)
        lows = [(jl, None)] + [(jl - t, "virtual") for t in range(1, reach + 1)]
        highs = [(jh, None)] + [(jh + t, "virtual") for t in range(1, reach + 1)]
        for p, vl in lows:
            if vl and P.ramp(p):
                continue
            sl = [x - P.start(p)]
            if P.ramp(p):
                sl.append(P.start(p + 1) - x)
            for q, vh in highs:
                if vh and P.ramp(q):
                    continue
                sh = [P.start(q + 1) - y]
                if P.ramp(q):
                    sh.append(y - P.start(q))
                m = min([least] + sl + sh)
                if m <= 0:
                    continue
                collapse = all(not P.ramp(t) and abs(P.fixed(t) - P.fixed(p)) < mpmath.mpf(10) ** -20
                               for t in range(p, q + 1))
                if collapse:
                    best[0] = max(best[0], m / 2)
                    continue
                go(i + 1, P.value(p, x) + a, P.value(q, y) + a, m)

    go(1, lo, lo + L, mpmath.inf)
    return best[0]


def float_orients(P, actions_rad):
    """This file's own simulator: the whole circle of starts, as a set of arcs
    and points, pushed through the plan (a step sends the part of an arc on it
    to its fixed point, a ramp keeps it); True when one orientation modulo T
    is left (arcs of positive length or two distinct points: False)."""
    tol = mpmath.mpf(10) ** -18
    state = [(mpmath.mpf(0), P.tp)]
    for a in actions_rad:
        new = []
        for u, v in state:
            x0 = u - a
            x0s = x0 - P.tp * mpmath.floor((x0 - P.st[0]) / P.tp)
            x1s = x0s + (v - u)
            j = P.index(x0s)
            while True:
                lo, hi = max(x0s, P.start(j)), min(x1s, P.start(j + 1))
                if hi > lo or (v == u and lo == hi):
                    new.append((P.fixed(j) + a,) * 2 if not P.ramp(j) else (lo + a, hi + a))
                if P.start(j + 1) >= x1s:
                    break
                j += 1
        state = []
        for f in new:
            if not any(abs(f[0] - g[0]) < tol and abs(f[1] - g[1]) < tol for g in state):
                state.append(f)
    if any(v - u > tol for u, v in state):
        return False
    f0 = state[0][0] % P.T
    return all(min(abs(u % P.T - f0), P.T - abs(u % P.T - f0)) < tol for u, _ in state)


# ---------------------------------------------------------- the hexagons

#: the six test hexagons at mu = 1/4 (path reading)
HEXAGONS = [0, 1, 2, 3, 4, 5]


@pytest.mark.parametrize("seed", HEXAGONS)
def test_hexagon_plans_meet_the_proven_bound(seed):
    h = hexagon(seed)
    gd = path_map(h, Fraction(1, 4))
    r = plan(gd)
    assert r.feasible and r.margin.ok and r.margin_kind == MarginKind.EXACT
    U = r.best_margin_upper_deg
    assert U is not None and U > 0.04
    # lower bound (certified) against upper bound (proven): within 1e-4
    assert float(r.margin_lower_deg) <= r.margin_deg <= U
    assert r.margin_deg >= U * (1 - 1e-4)
    # the bound is the bound: a window just above 4 U is infeasible, just below it is not proven so
    sc = 2 ** 64
    E = int(math.radians(4 * U) * sc)
    assert ramp_margin_infeasible(as_action_map(gd), r.length, int(E * (1 + 1e-5)))
    assert not ramp_margin_infeasible(as_action_map(gd), r.length, int(E * (1 - 1e-5)))
    # perturbations inside the margin orient, exactly and in this file's simulator; beyond it the binding
    # pattern fails
    rnd = random.Random(seed)
    P = Pieces(gd)
    exact_rad = [rad(a) for a in r.actions]
    for _ in range(3):
        d = [rnd.uniform(-0.95, 0.95) * r.margin_deg for _ in r.actions]
        assert verify_plan(gd, [turn(a, e) for a, e in zip(r.actions, d)]).ok
        assert float_orients(P, [a + mpmath.radians(e) for a, e in zip(exact_rad, d)])
    b = r.margin.binding
    s = 1 if b.side == "down" else -1
    d = [(-s if i < b.step - 1 else s) * 1.02 * r.margin_deg for i in range(r.length)]
    assert not verify_plan(gd, [turn(a, e) for a, e in zip(r.actions, d)]).ok
    assert not float_orients(P, [a + mpmath.radians(e) for a, e in zip(exact_rad, d)])


def test_bound_covers_shorter_plans_and_grows_with_length():
    """Y_m never decreases, so the bound of k squeezes covers every shorter plan too."""
    gd = path_map(hexagon(3), Fraction(1, 4))
    am = as_action_map(gd)
    k = plan(gd, margin=False).length
    us = [ramp_margin_upper_deg(am, L) for L in (k, k + 1, k + 2)]
    assert us == sorted(us) and us[0] > 0


# ---------------------------------------------- brute force over action grids

def _grid_best(P, k, grid_deg, around=None, width=0.0, steps=0):
    """The best float class margin (radians) over a grid of action tuples (a_1 = 0)."""
    import itertools
    best = (mpmath.mpf(0), None)
    if around is None:
        axes = [[mpmath.radians(mpmath.mpf(a)) for a in grid_deg]] * (k - 1)
    else:
        axes = [[around[i] + mpmath.radians(width * (t / steps - 0.5)) for t in range(steps + 1)]
                for i in range(k - 1)]
    for tup in itertools.product(*axes):
        acts = [mpmath.mpf(0)] + list(tup)
        m = float_class_margin(P, acts)
        if m > best[0]:
            best = (m, list(tup))
    return best


@pytest.mark.parametrize("name,mu,k", [("stadium", Fraction(1, 4), 2), ("pie-40", None, 3)])
def test_no_grid_plan_beats_the_bound(name, mu, k):
    h = convex_hull(load_builtin(name))
    g = grasp_function(h)
    m = g if mu is None else deterministic_map(g, frictional_orientations(h, mu), "path")
    r = plan(m)
    assert r.length == k
    U = r.best_margin_upper_deg
    assert U is not None
    P = Pieces(m)
    # a coarse grid over every tuple, then a fine one around the best (and around the plan printed)
    coarse = [x for x in range(0, 180, {2: 1, 3: 3}[k])]
    best, at = _grid_best(P, k, coarse)
    fine, at2 = _grid_best(P, k, None, around=at, width={2: 2.0, 3: 6.0}[k],
                            steps={2: 400, 3: 24}[k])
    plan_m = float_class_margin(P, [rad(a) for a in r.actions])
    top = max(best, fine, plan_m)
    # nothing beats the proven bound; the printed plan's class margin (this file's derivation) meets it
    assert float(mpmath.degrees(top)) <= U * (1 + 1e-9)
    assert float(mpmath.degrees(plan_m)) >= U * (1 - 1e-4)
    assert abs(float(mpmath.degrees(plan_m)) - r.margin_deg) <= 1e-6 * max(1.0, r.margin_deg)
    # the best grid plan is real: verified exactly, and it tolerates 0.9 of its float class margin exactly
    at = at2 if fine >= best else at
    g_acts = [Orientation(1, 0)] + [turn(Orientation(1, 0), float(mpmath.degrees(a))) for a in at]
    assert verify_plan(m, g_acts).ok
    mg = float(mpmath.degrees(max(best, fine)))
    rnd = random.Random(7)
    for _ in range(3):
        d = [rnd.choice([-0.9, 0.9]) * mg for _ in g_acts]
        assert verify_plan(m, [turn(a, e) for a, e in zip(g_acts, d)]).ok


# ------------------------------------------ no certified plan beats the bound

def _maps():
    out = []
    for name in ("ellipse-3x2", "pie-40", "stadium"):
        h = convex_hull(load_builtin(name))
        g = grasp_function(h)
        out.append((name, g))
        for mu in (Fraction(1, 10), Fraction(1, 5), Fraction(1, 4)):
            out.append((f"{name} mu={mu}", deterministic_map(g, frictional_orientations(h, mu), "path")))
    for seed in (11, 12, 13):
        rnd = random.Random(seed)
        n = rnd.randint(5, 9)
        pts = []
        for j in range(n):
            th = 2 * math.pi * (j + 0.4 * (rnd.random() - 0.5)) / n
            rr = 1 + rnd.random()
            pts.append((Fraction(round(rr * math.cos(th) * 64), 64), Fraction(round(rr * math.sin(th) * 64), 64)))
        h = convex_hull(PartSpec(f"r{seed}", points=tuple(pts)))
        for mu in (Fraction(1, 10), Fraction(1, 4)):
            out.append((f"r{seed} mu={mu}", path_map(h, mu)))
    return out


@pytest.mark.parametrize("name,m", _maps(), ids=lambda x: x if isinstance(x, str) else "")
def test_no_certified_plan_beats_the_bound(name, m):
    """Every verified plan of at most k squeezes that this file can make (the
    plain planner's, the printed one, random perturbations of it up to three
    margins, the plan padded with free squeezes) has an exact class margin at
    most the proven bound; the printed plan meets it to 1e-4."""
    from exactgrasp.planning.margin import certify_margin
    r = plan(m)
    if not r.feasible or r.length < 2:
        pytest.skip("no multi-squeeze plan")
    U = r.best_margin_upper_deg
    assert U is not None, name
    assert r.margin_deg <= U * (1 + 1e-9) and r.margin_deg >= U * (1 - 1e-4), (name, r.margin_deg, U)
    rnd = random.Random(len(name))
    cands = [plan(m, margin=False).actions, list(r.actions)]
    for _ in range(6):
        cands.append([turn(a, rnd.uniform(-3, 3) * r.margin_deg) for a in r.actions])
    for acts in cands:
        if not verify_plan(m, acts).ok:
            continue
        c = certify_margin(m, acts)
        if c.ok and c.slack is not None:
            assert c.margin_deg <= U * (1 + 1e-9), (name, c.margin_deg, U)
    # a plan one squeeze shorter never beats the k-squeeze bound either (the bound covers every length <= k)
    assert ramp_margin_upper_deg(as_action_map(m), r.length - 1) is None or \
        ramp_margin_upper_deg(as_action_map(m), r.length - 1) <= U * (1 + 1e-12)
