"""Algorithm A with its interval lower bound (exactgrasp.planning.intervals).

The certificate is cross-checked against an independent proof: the complete
breadth-first search over exact states (every action class of every node,
no hull or width argument), on seeded random rational polygons of up to 12
pieces, symmetric ones (ties that the integer enclosures cannot split, so the
exact fallback decides) and tiny/huge/near-degenerate ones.  The two must
agree on every length; every plan is verified and every shorter prefix of it
fails.
"""
import random
from fractions import Fraction

import pytest

from exactgrasp import Orientation, PartSpec, convex_hull, deterministic_map, frictional_orientations, grasp_function
from exactgrasp.mechanics.steps import STEP, Piece, StepRampFunction
from exactgrasp.parts.builtin import load_builtin
from exactgrasp.planning import DeterministicAction, plan, search_states, verify_plan
from exactgrasp.planning.intervals import applies, hull_length_lo, interval_plan, ramp_lower_bound
from exactgrasp.planning.planner import OPTIMALITY_INTERVAL

O = Orientation


def random_polygon(rng, npts, box=40, scale=1):
    while True:
        pts = {(Fraction(rng.randint(-box, box), scale), Fraction(rng.randint(-box, box), scale))
               for _ in range(npts)}
        try:
            h = convex_hull(PartSpec("r", points=tuple(pts)))
        except Exception:
            continue
        if len(h.vertices()) >= 3:
            return h


def _cross_check(g, max_pieces=12):
    a = DeterministicAction(g)
    assert applies(a) == ""
    r = plan(g)
    assert r.feasible and r.verified and r.optimal and r.optimality == OPTIMALITY_INTERVAL
    assert r.lower_bound == r.length
    ir = interval_plan(a)
    assert ir.lower_bound == len(ir.actions) == r.length
    # widths grow strictly (the lemma) and the hull of the fixed points fits only the last
    assert all(x < y for x, y in zip(ir.widths_deg, ir.widths_deg[1:]))
    for j in range(r.length):
        assert not verify_plan(g, r.actions[:j]).ok
    if len(g.pieces) <= max_pieces:
        s = search_states(a, max_nodes=60000)
        assert s.complete and s.actions is not None
        assert len(s.actions) == r.length, (len(s.actions), r.length)
    return r


@pytest.mark.parametrize("seed", range(40))
def test_interval_bound_agrees_with_exact_state_search(seed):
    rng = random.Random(1000 + seed)
    box = rng.choice([3, 10, 40, 1000])
    scale = rng.choice([1, 7, 10 ** 9])            # tiny parts as well
    h = random_polygon(rng, rng.randint(4, 10), box=box, scale=scale)
    g = grasp_function(h)
    r = _cross_check(g)
    assert r.length <= 2 * len(h.vertices()) - 1          # Chen and Ierardi


@pytest.mark.parametrize("name", ["triangle", "square", "hexagon", "rectangle-2x1"])
def test_builtin_polygons_and_symmetric_ties(name):
    _cross_check(grasp_function(convex_hull(load_builtin(name))))


def test_near_degenerate_sliver_and_regularish_polygon():
    # a sliver: one vertex a hair off an edge (tiny steps next to huge ones)
    h = convex_hull(PartSpec("sliver", points=((0, 0), (10 ** 6, 0), (10 ** 6, 1), (Fraction(1, 10 ** 6), 1),
                                               (Fraction(1, 2), Fraction(1, 10 ** 9) + 1))))
    _cross_check(grasp_function(h))
    # an exactly centrally symmetric octagon: equal widths everywhere (exact fallback)
    pts = ((3, 0), (2, 2), (0, 3), (-2, 2), (-3, 0), (-2, -2), (0, -3), (2, -2))
    _cross_check(grasp_function(convex_hull(PartSpec("oct", points=pts))))


def test_larger_polygons_meet_the_bound():
    """Beyond the exact-state search: plan length = lower bound, verified."""
    rng = random.Random(5)
    for npts in (20, 40):
        h = random_polygon(rng, npts, box=200)
        g = grasp_function(h)
        r = plan(g)
        assert r.optimal and r.lower_bound == r.length and r.verified
        assert not verify_plan(g, r.actions[:-1]).ok


def test_certificate_scope():
    """The certificate is claimed only where its lemma holds: monotone step
    functions.  With ramps (curved parts) or a non-monotone map it says why
    not, and the planner does not claim optimality from it."""
    pie = grasp_function(convex_hull(load_builtin("pie-40")))
    assert "ramps" in applies(DeterministicAction(pie))
    r = plan(pie)
    assert r.optimality != OPTIMALITY_INTERVAL
    assert r.optimal and "Algorithm A'" in r.optimality and r.lower_bound == r.length == 3   # Figure 9
    h = convex_hull(load_builtin("ellipse-3x2"))
    lit = deterministic_map(grasp_function(h), frictional_orientations(h, Fraction(1, 4)), "literal")
    assert applies(DeterministicAction(lit)) != ""
    with pytest.raises(ValueError):
        plan(pie, method="interval")


def test_hand_made_step_function():
    """A monotone step function by hand (period 180 degrees, 3 steps per
    period): steps [0, 30), [30, 100), [100, 180) with fixed points 10, 60,
    140 (rational directions within 0.0001 deg of those angles).  The fixed
    points' gaps are 50, 80, 50, so their hull is 100 deg.  W_1 = the widest
    step, 80 deg: the hull does not fit.  Runs with an image below 80 deg:
    {0, 1} (image 50, width 100) and {2, 0'} (image 50, width 110); {1, 2}
    has image 80, not below.  W_2 = 110 > 100: three squeezes, and no
    two-squeeze plan exists."""
    def d(deg):   # a rational direction within 0.01 deg of deg (exact tan bound)
        import math
        t = Fraction(math.tan(math.radians(deg))).limit_denominator(10 ** 6)
        return O(1, t) if -90 < deg < 90 else O(-1, -t)
    pieces = []
    for base, sign in ((0, 1), (180, -1)):
        def w(x):
            return d(x) if base == 0 else O(-d(x).x, -d(x).y)
        pieces += [Piece(STEP, w(0), w(30), fixed=w(10)), Piece(STEP, w(30), w(100), fixed=w(60)),
                   Piece(STEP, w(100), w(180), fixed=w(140))]
    g = StepRampFunction(pieces, pi_periodic=True)
    a = DeterministicAction(g)
    assert a.copies == 2 and applies(a) == ""
    ir = interval_plan(a)
    assert [round(x) for x in ir.widths_deg] == [80, 110] and round(ir.hull_deg) == 100
    assert ir.lower_bound == 3
    s = search_states(a, max_nodes=60000)
    assert s.complete and len(s.actions) == 3
    assert verify_plan(g, ir.actions).ok


# ----------------------------------------------------- step-ramp maps (A')

def _friction_maps():
    out = []
    for name, mu in (("pie-40", 0), ("pie-40", Fraction(1, 4)), ("ellipse-3x2", Fraction(1, 4)),
                     ("ellipse-3x2", Fraction(1, 10)), ("stadium", Fraction(1, 5)), ("triangle", Fraction(1, 10)),
                     ("rectangle-2x1", Fraction(1, 5)), ("hexagon", Fraction(1, 10))):
        h = convex_hull(load_builtin(name))
        g = grasp_function(h)
        out.append((f"{name}@{mu}", g if mu == 0 else deterministic_map(g, frictional_orientations(h, mu), "path")))
    rng = random.Random(77)
    for k in range(6):
        h = random_polygon(rng, rng.randint(4, 7), box=30)
        g = grasp_function(h)
        mu = Fraction(rng.randint(1, 6), 20)
        out.append((f"random{k}@{mu}", deterministic_map(g, frictional_orientations(h, mu), "path")))
    return out


FRICTION_MAPS = _friction_maps()


@pytest.mark.parametrize("name,m", FRICTION_MAPS, ids=[n for n, _ in FRICTION_MAPS])
def test_ramp_lower_bound_is_sound(name, m):
    """The A' lower bound never exceeds the length of any plan found by two
    other searches (the hull search and the exact-state search over every
    class), nor does a brute force over a grid of rational angles find a
    shorter plan; where the verified plan meets it, optimality is claimed."""
    a = DeterministicAction(m)
    if not a.has_ramps or not a.monotone or not a.has_steps:
        pytest.skip("no ramp / not monotone")
    lb, widths = ramp_lower_bound(a)
    r = plan(m)
    if not r.feasible:
        return
    assert lb is not None and lb <= r.length
    assert r.optimal == (r.length == 1 or lb == r.length)
    if lb == r.length and r.length > 1:
        assert "Algorithm A'" in r.optimality and r.lower_bound == lb
    # the lemma on the states the plan passes through: after squeeze j the
    # state is oriented by k - j more, so its hull is at most W_{k-j}
    k = r.length
    # (a width past the list is "a whole period may fit": no constraint)
    for j in range(1, k):
        if k - j - 1 < len(widths):
            assert hull_length_lo(a, r.states[j - 1]) <= widths[k - j - 1], (name, j)
    if not all(p.start.is_rational() for p in m.pieces) and len(m.pieces) > 6:
        return      # algebraic breakpoints: the brute forces below are slow there
    s = search_states(a, max_nodes=300)
    if s.actions is not None:
        assert verify_plan(m, s.actions).ok and lb <= len(s.actions)
    grid = [O(q, p) for q, p in ((1, 0), (4, 1), (2, 1), (1, 1), (1, 2), (1, 4), (0, 1), (-1, 4), (-1, 2), (-1, 1),
                                 (-2, 1), (-4, 1))]
    first = a.image_full()
    import itertools
    for L in range(2, lb):
        for seq in itertools.product(grid, repeat=L - 1):
            st = first
            for phi in seq:
                st = a.image(st, phi)
            assert not (st.is_points() and len(st.points) == a.copies), (name, L, seq)
