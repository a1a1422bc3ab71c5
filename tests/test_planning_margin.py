"""Certified margins (exactgrasp.planning.margin / robust; docs/planning.md, "Margins").

Every check here is independent of the certificate it tests:

* exact: the perturbed plan (each action turned by an exact rational
  direction within the margin) is pushed through the exact map by
  verify_plan, which knows nothing about margins;
* numerical: an independent float simulation at 40 digits (mpmath) of the
  plan on a grid of starts, with the pieces' angles as numbers only;
* just beyond a margin claimed exact, the binding error pattern at 1.05 times
  the margin must fail (exactly, and numerically).
"""
import math
import random
from fractions import Fraction

import mpmath
import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from exactgrasp import PartSpec, convex_hull, deterministic_map, frictional_orientations, grasp_function
from exactgrasp.mechanics import NondeterministicMap
from exactgrasp.mechanics.steps import RAMP
from exactgrasp.numbers import Orientation
from exactgrasp.parts.builtin import load_builtin
from exactgrasp.planning import plan, verify_plan
from exactgrasp.planning.margin import certify_margin, certify_typed
from exactgrasp.planning.status import MarginKind, NoPlanKind, PlanStatus
from exactgrasp.planning.verify import as_action_map

mpmath.mp.dps = 40


def gamma_of(name):
    h = convex_hull(load_builtin(name))
    return h, grasp_function(h)


def path_map(h, g, mu, reading="path"):
    return deterministic_map(g, frictional_orientations(h, mu), reading)


def turn(a: Orientation, deg) -> Orientation:
    """a turned by deg degrees, exactly by a rational direction (tangent to 30 digits)."""
    t = mpmath.tan(mpmath.mpf(deg) * mpmath.pi / 180)
    q = Fraction(str(mpmath.nstr(t, 45, min_fixed=-10 ** 9, max_fixed=10 ** 9)))
    return a + Orientation(1, q)


def binding_pattern(cert, k, scale):
    """The error pattern of the binding condition: -s m before its squeeze, +s m from it on."""
    b = cert.binding
    s = 1 if b.side == "down" else -1
    m = cert.margin_deg * scale
    return [-s * m if i < b.step - 1 else s * m for i in range(k)]


# ------------------------------------------------------- independent floats

def _deg(o):
    m = o._turn_ball(200, scale=lambda pi: 180 / pi).mid()
    man, exp = m.man_exp()
    return mpmath.mpf(int(man)) * mpmath.mpf(2) ** int(exp)


class FloatMap:
    """A step-ramp function as 40-digit numbers: left-closed pieces by start."""

    def __init__(self, g):
        self.p = [(_deg(p.start), p.kind, None if p.kind == RAMP else _deg(p.fixed)) for p in g.pieces]
        self.period = 360 / as_action_map(g).copies

    def __call__(self, x):
        x = x % 360
        best = self.p[-1]
        for piece in self.p:
            if piece[0] <= x:
                best = piece
        return x if best[1] == RAMP else best[2]


def float_orients(fm, actions_deg, starts=720):
    """Do all starts of a grid (shifted off any boundary) end at one orientation mod the period?"""
    finals = []
    for j in range(starts):
        psi = mpmath.mpf(360) * (j + mpmath.mpf("0.5123")) / starts
        for a in actions_deg:
            psi = (a + fm(psi - a)) % 360
        finals.append(psi % fm.period)
    f0 = finals[0]
    return all(min(abs(f - f0), fm.period - abs(f - f0)) < mpmath.mpf(10) ** -25 for f in finals)


# ------------------------------------------------------------ knife edges

def test_old_pie_plan_is_a_knife_edge_and_the_new_one_is_not():
    from exactgrasp.planning.search import search_states
    from exactgrasp.planning.verify import as_action_map
    h, g = gamma_of("pie-40")
    # the exact-state search acting on class boundaries too (the planner's search before it acted inside
    # open classes first: docs/planning.md, "Boundary actions")
    old = search_states(as_action_map(g), open_only=False)
    c = certify_margin(g, old.actions)
    assert not c.ok and "knife edge" in c.reason
    # the planner's own plan, before any centring, is no knife edge now: its actions lie in open classes
    assert certify_margin(g, plan(g, margin=False).actions).ok
    # a 1e-9 degree error on one squeeze breaks the old plan, exactly
    assert not all(verify_plan(g, old.actions[:i] + [turn(old.actions[i], s * 1e-9)] + old.actions[i + 1:]).ok
                   for i in range(len(old.actions)) for s in (1, -1))
    new = plan(g)
    assert new.length == 3 and new.optimal
    assert new.margin_kind == MarginKind.EXACT and new.margin_deg > 2.4
    for s in (1, -1):
        assert verify_plan(g, new.actions[:-1] + [turn(new.actions[-1], s * 1e-9)]).ok


def test_pie_margin_inside_and_just_beyond():
    h, g = gamma_of("pie-40")
    r = plan(g)
    fm = FloatMap(g)
    exact_deg = [_deg(a) for a in r.actions]
    for scale, ok in ((0.97, True), (1.05, False)):
        d = binding_pattern(r.margin, r.length, scale)
        # (just beyond, an arc of about 2 * 0.05 * margin of starts is left: a fine grid meets it)
        assert float_orients(fm, [a + e for a, e in zip(exact_deg, d)], starts=2880) is ok
        assert verify_plan(g, [turn(a, e) for a, e in zip(r.actions, d)]).ok is ok
    # the printed decimals with every action moved by +-margin/2 (alternating: the worst relative errors)
    m = r.margin_deg / 2
    for sgn in (1, -1):
        typed = [mpmath.mpf(Fraction(q).numerator) / Fraction(q).denominator + sgn * (-1) ** i * m
                 for i, q in enumerate(r.typed_degrees)]
        assert float_orients(fm, typed)


def test_ellipse_path_mu_quarter_is_robust():
    h, g = gamma_of("ellipse-3x2")
    gd = path_map(h, g, Fraction(1, 4))
    from exactgrasp.planning.search import search_hulls
    from exactgrasp.planning.verify import as_action_map
    old = search_hulls(as_action_map(gd), open_only=False)   # the search acting on class boundaries too
    assert not certify_margin(gd, old.actions).ok          # the earlier planner's knife edge
    # the planner acts inside open classes first (docs/planning.md, "Boundary actions"): no knife edge
    assert certify_margin(gd, plan(gd, margin=False).actions).ok
    r = plan(gd)
    assert r.length == 4 == r.lower_bound and r.optimal
    assert r.margin_deg > 5 and r.margin_kind == MarginKind.EXACT
    fm = FloatMap(gd)
    exact_deg = [_deg(a) for a in r.actions]
    for scale, ok in ((0.97, True), (1.05, False)):
        d = binding_pattern(r.margin, r.length, scale)
        assert float_orients(fm, [a + e for a, e in zip(exact_deg, d)], starts=2880) is ok
        assert verify_plan(gd, [turn(a, e) for a, e in zip(r.actions, d)]).ok is ok
    # moving the second action by 1e-20 rad broke the old plan; the new one shrugs off a degree
    for s in (1, -1):
        assert verify_plan(gd, [r.actions[0], turn(r.actions[1], s), *r.actions[2:]]).ok


def hexagon(seed):
    rnd = random.Random(seed)
    pts = []
    for k in range(6):
        th = 2 * math.pi * (k + 0.35 * (rnd.random() - 0.5)) / 6
        rr = Fraction(rnd.randint(80, 120), 100)
        pts.append((round(rr * Fraction(math.cos(th)).limit_denominator(50), 3),
                    round(rr * Fraction(math.sin(th)).limit_denominator(50), 3)))
    return convex_hull(PartSpec(f"hex{seed}", points=tuple((Fraction(x), Fraction(y)) for x, y in pts)))


@pytest.mark.parametrize("seed", range(6))
def test_random_hexagons_mu_quarter_have_certified_margins(seed):
    """The shortest plans at mu = 1/4 (path) often creep by almost a whole step
    per squeeze, so their margins can be tiny, but they are certified and
    positive (the earlier planner's were zero: a point mass on an end of F),
    and an error of half the margin on the first action is tolerated, exactly."""
    h = hexagon(seed)
    g = grasp_function(h)
    gd = path_map(h, g, Fraction(1, 4))
    r = plan(gd)
    assert r.feasible and r.margin.ok and r.margin_deg > 0
    for s in (1, -1):
        acts = [turn(r.actions[0], s * r.margin_deg / 2)] + r.actions[1:]
        assert verify_plan(gd, acts).ok


@pytest.mark.parametrize("seed", [1, 4])
def test_random_hexagons_frontier_buys_margin(seed):
    """Two more squeezes give these hexagons margins of a twentieth of a degree
    or more (plan --frontier / --margin), verified exactly."""
    from exactgrasp.planning.robust import frontier
    h = hexagon(seed)
    g = grasp_function(h)
    gd = path_map(h, g, Fraction(1, 4))
    k = plan(gd).length
    rows = frontier(gd, k, k + 2)
    assert [x.length for x in rows] == [k, k + 1, k + 2]
    assert rows[-1].margin_deg > 0.05 and rows[-1].certificate.ok
    assert verify_plan(gd, rows[-1].actions).ok
    ms = [x.margin_deg for x in rows]
    assert ms == sorted(ms)


# -------------------------------------------------------------- properties

def _random_polygon(rnd, n):
    pts = []
    for _ in range(n):
        ang = rnd.random() * 2 * math.pi
        rad = 1 + rnd.random() * 2
        pts.append((Fraction(round(rad * 1.7 * math.cos(ang) * 64), 64), Fraction(round(rad * math.sin(ang) * 64), 64)))
    return convex_hull(PartSpec("rand", points=tuple(pts)))


def _check_inside_and_beyond(m, r, rnd, trials=3):
    """Random error tuples inside 0.9 of the margin orient (exact); just beyond
    a margin claimed exact, the binding pattern fails (exact)."""
    assert r.margin.ok
    if r.margin.slack is None:
        return
    for _ in range(trials):
        d = [rnd.uniform(-0.9, 0.9) * r.margin_deg for _ in r.actions]
        assert verify_plan(m, [turn(a, e) for a, e in zip(r.actions, d)]).ok
    d = binding_pattern(r.margin, r.length, 0.9)
    assert verify_plan(m, [turn(a, e) for a, e in zip(r.actions, d)]).ok
    if r.margin_kind == MarginKind.EXACT:
        d = binding_pattern(r.margin, r.length, 1.05)
        assert not verify_plan(m, [turn(a, e) for a, e in zip(r.actions, d)]).ok


@settings(max_examples=8, deadline=None, suppress_health_check=[HealthCheck.too_slow], derandomize=True)
@given(seed=st.integers(0, 10 ** 6), n=st.integers(3, 8))
def test_property_random_polygons_zero_friction(seed, n):
    rnd = random.Random(seed)
    h = _random_polygon(rnd, n)
    g = grasp_function(h)
    r = plan(g)
    if not r.feasible:
        return
    _check_inside_and_beyond(g, r, rnd)
    # the printed decimals are certified on balls, at least as well as stated
    t = certify_typed(g, r.typed_degrees)
    assert t.ok and t.lower_deg >= r.margin_lower_deg


@settings(max_examples=6, deadline=None, suppress_health_check=[HealthCheck.too_slow], derandomize=True)
@given(seed=st.integers(0, 10 ** 6), mu=st.sampled_from([Fraction(1, 10), Fraction(1, 5), Fraction(1, 4)]))
def test_property_friction_and_curves(seed, mu):
    rnd = random.Random(seed)
    if seed % 2:        # curved parts: an ellipse, a circular sector, a stadium
        h = convex_hull(load_builtin(rnd.choice(["ellipse-3x2", "pie-40", "stadium"])))
    else:
        h = _random_polygon(rnd, rnd.randint(3, 6))
    g = grasp_function(h)
    gd = path_map(h, g, mu)
    r = plan(gd)
    if not r.feasible:
        return
    _check_inside_and_beyond(gd, r, rnd, trials=2)


def test_nondeterministic_wedge_margin_holds():
    h, g = gamma_of("rectangle-2x1")
    nm = NondeterministicMap(g, frictional_orientations(h, Fraction(1, 4)), "wedge")
    r = plan(nm)
    assert r.feasible and r.margin.ok and r.margin_kind == MarginKind.LOWER_BOUND and r.margin_deg > 1
    rnd = random.Random(3)
    for _ in range(3):
        d = [rnd.uniform(-0.95, 0.95) * r.margin_deg for _ in r.actions]
        assert verify_plan(nm, [turn(a, e) for a, e in zip(r.actions, d)]).ok


def test_literal_reading_margin_is_a_lower_bound_that_holds():
    h, g = gamma_of("ellipse-3x2")
    gl = path_map(h, g, Fraction(1, 4), "literal")
    r = plan(gl)
    assert r.feasible and r.margin.ok and r.margin_kind == MarginKind.LOWER_BOUND
    for s in (1, -1):
        d = [s * (-1) ** i * 0.9 * r.margin_deg for i in range(r.length)]
        assert verify_plan(gl, [turn(a, e) for a, e in zip(r.actions, d)]).ok


def test_step_function_margin_is_near_the_proven_best():
    """pf4 (part-feeder's example 4-gon): the bisection's bound proves no
    4-squeeze plan has a class margin above the upper bound; ours is within 1 %."""
    h = convex_hull(PartSpec("pf4", points=((-42, -41), (48, -41), (39, 25), (-34, 59))))
    g = grasp_function(h)
    r = plan(g)
    assert r.length == 4 and r.margin_kind == MarginKind.EXACT
    assert r.best_margin_upper_deg is not None and r.margin_deg <= r.best_margin_upper_deg
    assert r.margin_deg >= 0.99 * r.best_margin_upper_deg
    assert r.margin_deg > 5.0       # part-feeder's float planner keeps about 5.1 degrees here


def test_typed_decimals_of_a_knife_edge_are_refused():
    from exactgrasp.planning.search import search_states
    from exactgrasp.planning.verify import as_action_map
    h, g = gamma_of("pie-40")
    old = search_states(as_action_map(g), open_only=False)     # a plan acting on class boundaries
    degs = [Fraction(round(a.degrees(), 4)).limit_denominator(10 ** 4) for a in old.actions]
    assert not certify_typed(g, degs).ok


def test_one_squeeze_plans_have_unbounded_margin():
    h, g = gamma_of("hexagon")
    r = plan(g)
    assert r.length == 1 and r.margin_kind == MarginKind.UNBOUNDED


# ----------------------------------------------------------------- status

def test_plan_status_is_typed():
    h, g = gamma_of("disk")
    r = plan(g)
    assert r.status == PlanStatus.INFEASIBLE and r.kind == NoPlanKind.DISK
    h, g = gamma_of("rectangle-2x1")
    r = plan(g)
    assert r.status == PlanStatus.FEASIBLE and r.kind == NoPlanKind.NONE


def test_unknown_method_is_rejected():
    h, g = gamma_of("rectangle-2x1")
    with pytest.raises(ValueError, match="auto, interval, hulls, states"):
        plan(g, method="bfs")


# ------------------------------------------------------ optimality proofs

@pytest.mark.parametrize("case", ["literal", "wedge"])
def test_three_squeeze_plans_are_proven_optimal(case):
    """The 3 x 2 ellipse at mu = 1/4 (literal reading) and Figure 11's rectangle
    at mu = 0.24 (wedge): 3 squeezes, proven shortest because every class of
    the second squeeze was tried on the single state the first leaves.  Cross
    check: 400 sampled second actions (exact rational directions) never orient."""
    if case == "literal":
        h, g = gamma_of("ellipse-3x2")
        m = path_map(h, g, Fraction(1, 4), "literal")
    else:
        h, g = gamma_of("rectangle-2x1")
        m = NondeterministicMap(g, frictional_orientations(h, Fraction(6, 25)), "wedge")
    r = plan(m)
    assert r.length == 3 and r.optimal and r.lower_bound == 3 and "no shorter plan" in r.optimality
    rnd = random.Random(5)
    zero = Orientation(1, 0)
    for _ in range(400):
        phi = turn(zero, rnd.uniform(0, 180))
        assert not verify_plan(m, [zero, phi]).ok


def test_nondeterministic_certificate_follows_a_point_through_later_squeezes():
    """Under non-deterministic friction a squeeze after the hull collapsed can
    spread the point again; the certificate must push it on (sound: whenever it
    certifies a padded plan, exact verification agrees)."""
    h, g = gamma_of("rectangle-2x1")
    nm = NondeterministicMap(g, frictional_orientations(h, Fraction(1, 4)), "wedge")
    r = plan(nm)
    zero = Orientation(1, 0)
    seen_fail = False
    for k in range(24):
        extra = r.actions + [turn(zero, 7.5 * k + 0.3)]
        c = certify_margin(nm, extra)
        v = verify_plan(nm, extra)
        if c.ok:
            assert v.ok
        seen_fail |= not v.ok
    assert seen_fail          # some extra squeeze does spread the point: the case is exercised


def test_no_certificate_for_non_monotone_nondeterministic_maps():
    """The state-tracking certificate follows single outcomes, so it must not
    certify a non-deterministic map whose extremes are not monotone (the
    interval reading gives such maps: seed 19 at mu = 1/2 below)."""
    import random as _random
    from exactgrasp.mechanics import grasp_function, frictional_orientations
    from exactgrasp.mechanics.friction_maps import NondeterministicMap
    from exactgrasp.parts import PartSpec, convex_hull
    from exactgrasp.planning.maps import NondeterministicAction
    from exactgrasp.planning.margin import certify_margin
    from exactgrasp.numbers import Orientation
    rnd = _random.Random(19)
    n = rnd.randint(3, 7)
    pts = tuple((Fraction(rnd.randint(-50, 50)), Fraction(rnd.randint(-50, 50))) for _ in range(n))
    h = convex_hull(PartSpec("r19", points=pts))
    nm = NondeterministicMap(grasp_function(h), frictional_orientations(h, Fraction(1, 2)), "interval")
    a = NondeterministicAction(nm)
    assert a.period is not None and not a.monotone
    acts = [Orientation.from_degrees(0) if hasattr(Orientation, "from_degrees") else Orientation(1, 0),
            Orientation(1, 1), Orientation(0, 1)]
    cert = certify_margin(a, acts)
    assert not cert.ok and "not monotone" in cert.reason
