"""Sensorless plans: exact search, verification, nice actions (paper, section 3.2).

Values asserted come from the paper (Figure 9: 3 squeezes for the 20-degree
pie; the ellipse of Figure 8 needs 1 squeeze at zero friction; Chen and
Ierardi's bound 2n - 1), from independent searches (the hull search against
the exact-state search over every class, and against a brute force over a
grid of rational gripper angles), and from hand derivations (a 2 x 1
rectangle: two squeezes; the second at 45 degrees maps both fixed points of
the first to one).
"""
import itertools
import random
from fractions import Fraction

import pytest

from exactgrasp import Orientation, PartSpec, convex_hull, deterministic_map, frictional_orientations, grasp_function
from exactgrasp.parts.builtin import load_builtin
from exactgrasp.planning import (DeterministicAction, State, is_monotone, nice_direction, plan, search_hulls,
                                 search_states, verify_plan)
from exactgrasp.planning.state import image, image_full
from exactgrasp.numbers.orientation import ccw_between

O = Orientation


def gamma_of(name):
    return grasp_function(convex_hull(load_builtin(name)))


def random_polygon(rng, npts, box=40):
    while True:
        pts = {(rng.randint(-box, box), rng.randint(-box, box)) for _ in range(npts)}
        try:
            h = convex_hull(PartSpec("r", points=tuple(pts)))
        except Exception:
            continue
        if len(h.vertices()) >= 3:
            return h


# ------------------------------------------------------------ paper values

def test_rectangle_two_squeezes_by_hand():
    g = gamma_of("rectangle-2x1")
    r = plan(g)
    assert (r.length, r.optimal, r.verified) == (2, True, True)
    # one squeeze leaves the two fixed points 90 degrees apart (mod 180): not oriented
    assert not verify_plan(g, r.actions[:1]).ok
    # by hand: after a squeeze at 0 the part is at 0 or 90 (mod 180); a squeeze at 45 deg puts both
    # at relative -45 and 45, inside one step each ... the exact check decides
    assert verify_plan(g, [O(1, 0), O(1, 1)]).ok


def test_pie_20_degree_half_angle_three_squeezes():
    # Figure 9: the 40-degree pie (half angle 20 degrees) needs three squeezes
    r = plan(gamma_of("pie-40"))
    assert (r.length, r.verified) == (3, True)
    assert r.period_deg == 180.0


def test_ellipse_one_squeeze_at_zero_friction():
    r = plan(gamma_of("ellipse-3x2"))
    assert (r.length, r.optimal, r.verified) == (1, True, True)


@pytest.fixture(scope="module")
def ellipse():
    h = convex_hull(load_builtin("ellipse-3x2"))
    return h, grasp_function(h)


def test_ellipse_figure_10_readings(ellipse):
    """Figure 10 reports 3 grasps at mu = 0.25.  The literal reading (Gamma_d =
    id on F) gives 3; the path reading (wedging where the rotation meets F)
    needs 4 (shortest found; optimality not proven for step-ramp maps)."""
    h, g = ellipse
    F = frictional_orientations(h, Fraction(1, 4))
    path = deterministic_map(g, F, "path")
    lit = deterministic_map(g, F, "literal")
    assert is_monotone(path) and not is_monotone(lit)
    rp = plan(path)
    assert (rp.length, rp.verified) == (4, True)
    rl = plan(lit)
    assert (rl.length, rl.verified) == (3, True)
    assert "not monotone" in rl.algorithm
    # the exact-state search over every class finds no 2-squeeze plan among its actions
    assert len(search_states(DeterministicAction(lit), max_nodes=20000).actions) == 3


def test_no_plan_when_F_is_the_circle(ellipse):
    h, g = ellipse
    from exactgrasp import theorem3_bounds
    md = theorem3_bounds(h, g).mu_disk           # 2ab/(a^2-b^2)/2 ... F = S^1 above it
    mu = Fraction(md) + Fraction(1, 100) if isinstance(md, Fraction) else Fraction(1, 2)
    F = frictional_orientations(h, mu)
    assert F.full
    for reading in ("path", "literal"):
        r = plan(deterministic_map(g, F, reading))
        assert not r.feasible and r.proven and "disk" in r.reason


# ------------------------------------------------------- random polygons

@pytest.mark.parametrize("seed", range(12))
def test_random_polygons_bound_optimal_verified(seed):
    rng = random.Random(seed)
    h = random_polygon(rng, rng.randint(3, 9))
    g = grasp_function(h)
    n = len(h.vertices())
    r = plan(g, certify_pieces=64)           # certify with the complete exact-state search
    assert r.feasible and r.verified and r.optimal
    fast = plan(g, certify_pieces=0)          # the hull search alone (Algorithm A)
    assert fast.verified and fast.length == r.length
    assert r.length <= 2 * n - 1                   # Chen and Ierardi
    # the exact-state search (every class, no hull argument) finds the same length
    s = search_states(DeterministicAction(g), max_nodes=50000)
    assert s.complete and len(s.actions) == r.length
    assert verify_plan(g, s.actions).ok
    # every shorter prefix fails
    for j in range(r.length):
        assert not verify_plan(g, r.actions[:j]).ok


GRID = [O(q, p) for q, p in [(1, 0), (12, 1), (6, 1), (4, 1), (3, 1), (2, 1), (3, 2), (1, 1), (2, 3), (1, 2), (1, 3),
                             (1, 4), (1, 6), (1, 12), (0, 1), (-1, 12), (-1, 6), (-1, 4), (-1, 3), (-1, 2), (-2, 3),
                             (-1, 1), (-3, 2), (-2, 1), (-3, 1), (-4, 1), (-6, 1), (-12, 1)]]


@pytest.mark.parametrize("seed", range(4))
def test_brute_force_grid_never_beats_the_planner(seed):
    """Every action sequence over a grid of rational angles (0..180 deg, ~6.4
    deg apart; the first squeeze's angle does not matter) of length below the
    planner's fails; when the planner's length is small the grid often
    contains a plan of that length too."""
    rng = random.Random(100 + seed)
    h = random_polygon(rng, rng.randint(3, 6))
    g = grasp_function(h)
    r = plan(g)
    first = image_full(g)
    found = None
    for L in range(1, r.length + 1):
        for seq in itertools.product(GRID, repeat=L - 1):
            s = first
            for phi in seq:
                s = image(s, g, phi)
            if s.is_points() and len(s.points) == 2:
                found = L
                break
        if found:
            break
    assert found is None or found >= r.length


# --------------------------------------------------------- state algebra

def test_state_make_joins_and_absorbs():
    s = State.make([O(1, 1), O(0, 1)], [(O(1, 0), O(0, 1)), (O(-1, 1), O(-1, 0)), (O(0, 1), O(-1, 1))])
    # (0, 90) u (90, 135) u (135, 180) joined, measure zero apart: one arc; the point at 45 absorbed,
    # the point at 90 lies inside the joined arc
    assert s.points == () and s.arcs == ((O(1, 0), O(-1, 0)),)
    full = State.make([], [(O(1, 0), O(-1, 0)), (O(-1, 0), O(1, 0))])
    assert full.full


def test_state_key_is_rotation_invariant():
    g = gamma_of("triangle")
    s = image_full(g)
    for phi in (O(3, 1), O(-5, 7), O(1, -1)):
        assert s.rotated(phi).key() == s.key()
    # the plan's second squeeze merges fixed points: the shape changes, not only the position
    t = image(s, g, plan(g).actions[1])
    assert len(t.points) < len(s.points) and t.key() != s.key()


def test_nice_direction_inside_and_small():
    rng = random.Random(7)
    for _ in range(60):
        a = O(rng.randint(-50, 50) or 1, rng.randint(-50, 50))
        w = O(rng.randint(1, 400), rng.randint(1, 60))     # a width below 90 degrees
        b = a + w
        n = nice_direction(a, b)
        assert not n == a and ccw_between(a, n, b)
        assert abs(n.x) <= 401 and abs(n.y) <= 401


def test_verify_accepts_strings_and_rejects_disk():
    g = gamma_of("rectangle-2x1")
    assert verify_plan(g, ["atan2(0, 1)", "atan2(1, 1)"]).ok
    assert verify_plan(g, [0, 45]).ok
    disk = gamma_of("disk")
    v = verify_plan(disk, [0])
    assert not v.ok and "disk" in v.reason
    assert not plan(disk).feasible


def test_hull_search_is_exact_on_step_functions():
    for name in ("triangle", "hexagon", "square", "rectangle-2x1"):
        a = DeterministicAction(gamma_of(name))
        h, s = search_hulls(a), search_states(a)
        assert s.complete and len(h.actions) == len(s.actions)
