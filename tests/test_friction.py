"""The frictional set F (paper sections 1.2 and 2; docs/conventions.md "Friction").

Model (docs/conventions.md frame): at orientation theta the upper jaw normal in the
part frame is n = (sin theta, cos theta); the upper contact p maximises
x sin + y cos, the lower contact q minimises it, and the configuration is
frictional iff |cross(p - q, n)| < mu dot(p - q, n), i.e. the angle between
p - q and the jaw normal is below alpha = atan(mu).  F is open.

Facts used in the hand derivations below:
* for a vertex pair with p - q = (dx, dy) the segment is vertical (p on top)
  at theta* = Orientation(dy, dx) (= atan2(dx, dy)), and the angle between
  p - q and n is |theta - theta*|; so the pair is frictional exactly on
  (theta* - alpha, theta* + alpha), intersected with the orientations where
  that pair is the contact pair;
* Orientation.atan(mu) = Orientation(1, mu) is alpha, and orientations add
  as complex numbers: (x1, y1) + (x2, y2) = (x1 x2 - y1 y2, x1 y2 + y1 x2).

Every F computed here is also cross-checked independently with mpmath
(:func:`exactgrasp.mechanics.crosscheck.crosscheck_frictional`).
"""
from __future__ import annotations

from fractions import Fraction as Fr

import pytest

from support import assert_finishes
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from exactgrasp import DegeneratePartError, Orientation, PartSpec, RationalArc, Real, convex_hull
from exactgrasp.mechanics import frictional_orientations
from exactgrasp.mechanics.crosscheck import crosscheck_frictional, lemma1_bound
from exactgrasp.mechanics.friction import FrictionalSet
from exactgrasp.parts.builtin import load_builtin

SETTINGS = settings(max_examples=12, deadline=None, derandomize=True, database=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])

DEN = [1, 0, 1]
_HULLS = {}


def builtin(name):
    if name not in _HULLS:
        _HULLS[name] = convex_hull(load_builtin(name))
    return _HULLS[name]


def O(x, y):
    return Orientation(x, y)


def atan(mu):
    return Orientation.atan(Fr(mu))


def conic_arc(cx, cy, a, b, t0, t1, flip=False):
    """x = cx +- a (1 - t^2)/(1 + t^2), y = cy + 2 b t/(1 + t^2): the point
    at angle 2 atan t of the ellipse with semi-axes a, b centred at (cx, cy)."""
    cx, cy, a, b = Fr(cx), Fr(cy), Fr(a), Fr(b)
    s = -1 if flip else 1
    return RationalArc.from_fractions([cx + s * a, 0, cx - s * a], DEN, [cy, 2 * b, cy], DEN, t0, t1)


def intervals(F):
    return [(a, b) for a, b in F.intervals]


def assert_same_intervals(F, expected):
    """F's intervals equal the expected (start, end) pairs, in any order."""
    got = intervals(F)
    assert len(got) == len(expected), (F, expected)
    for a, b in expected:
        assert any(a == x and b == y for x, y in got), ((a, b), F)


def crosscheck_ok(hull, F, mu):
    rep = crosscheck_frictional(hull, F, mu)
    assert rep.ok, rep
    assert rep.n_samples > 0
    return rep


# ------------------------------------------------------------ ellipse-3x2

# For the ellipse (3 cos, 2 sin) the support is h(theta) = sqrt(9 sin^2 + 4 cos^2),
# d = 2h and |d'|/d = |h'|/h = 5 |t| / (9 t^2 + 4) with t = tan theta (the
# contacts are antipodal, so the ratio is that of one contact).  Its maximum
# is at |t| = 2/3 with value (10/3) / 8 = 5/12 = (a^2 - b^2) / (2ab).
# F = {ratio < mu}: for mu < 5/12 the roots of 9 mu t^2 - 5 t + 4 mu = 0,
# t = (5 +- sqrt(25 - 144 mu^2)) / (18 mu), bound it, so F misses a neighbourhood
# of the four orientations with |tan theta| = 2/3.

def ellipse_expected(t_small, t_large):
    """F = {|tan theta| < t_small} u {|tan theta| > t_large}, exactly, as intervals."""
    lo, hi = O(1, t_small), O(1, t_large)          # atan t_small, atan t_large
    return [(-lo, lo), (hi, O(-1, t_large)), (O(-1, t_small), O(-1, -t_small)), (O(-1, -t_large), -hi)]


@pytest.mark.parametrize("mu, t_small, t_large", [
    (Fr(1, 4), Fr(2, 9), Fr(2)),                  # 9t^2 - 20t + 4 = 0
    (Fr(2, 5), Fr(1, 2), Fr(8, 9)),               # 18t^2 - 25t + 8 = 0
])
def test_ellipse_below_critical_rational_roots(mu, t_small, t_large):
    F = frictional_orientations(builtin("ellipse-3x2"), mu)
    assert not F.full
    assert_same_intervals(F, ellipse_expected(t_small, t_large))
    crosscheck_ok(builtin("ellipse-3x2"), F, mu)


def test_ellipse_41_100_irrational_roots():
    # 25 - 144 (41/100)^2 = 7936/10000 = (16 sqrt(31) / 100)^2, 18 mu = 738/100
    mu = Fr(41, 100)
    s31 = Real.sqrt(31)
    t_small = (500 - 16 * s31) / 738
    t_large = (500 + 16 * s31) / 738
    F = frictional_orientations(builtin("ellipse-3x2"), mu)
    assert not F.full
    assert_same_intervals(F, ellipse_expected(t_small, t_large))
    crosscheck_ok(builtin("ellipse-3x2"), F, mu)


def test_ellipse_at_5_12_is_circle_minus_four_points():
    mu = Fr(5, 12)
    h = builtin("ellipse-3x2")
    F = frictional_orientations(h, mu)
    assert not F.full
    assert len(F.intervals) == 4
    # the four intervals abut: each ends where the next starts
    ivs = intervals(F)
    for (a, b), (c, d) in zip(ivs, ivs[1:] + ivs[:1]):
        assert b == c
    missing = [O(3, 2), O(-3, 2), O(-3, -2), O(3, -2)]    # |tan theta| = 2/3
    ends = [b for _, b in ivs]
    assert all(any(m == b for b in ends) for m in missing)
    for m in missing:
        assert not F.contains(m)
        assert F.closure_contains(m)
    for th in (O(1, 0), O(0, 1), O(1, 1), O(-1, 1), O(2, -7), O(300, 201), O(300, 199)):
        assert F.contains(th), th
    crosscheck_ok(h, F, mu)


@pytest.mark.parametrize("mu", [Fr(1, 4), Fr(2, 5), Fr(41, 100), Fr(5, 12) - Fr(1, 10 ** 6)])
def test_ellipse_not_full_below_5_12(mu):
    F = frictional_orientations(builtin("ellipse-3x2"), mu)
    assert not F.full
    assert not F.contains(O(3, 2))


@pytest.mark.parametrize("mu", [Fr(5, 12) + Fr(1, 1000), Fr(1, 2), Fr(3)])
def test_ellipse_full_above_5_12(mu):
    F = frictional_orientations(builtin("ellipse-3x2"), mu)
    assert F.full and F.intervals == ()
    crosscheck_ok(builtin("ellipse-3x2"), F, mu)


# ------------------------------------------------------------ rectangle-2x1

# Rectangle (0,0), (2,0), (2,1), (0,1).  For theta in (0, 90) the upper
# contact is (2, 1) and the lower (0, 0): p - q = (2, 1), vertical at
# c1 = Orientation(1, 2) = atan2(2, 1).  Likewise (90, 180): (2, 0) over (0, 1),
# p - q = (2, -1), c2 = Orientation(-1, 2) = atan2(2, -1); (180, 270): (0, 0)
# over (2, 1), c3 = Orientation(-1, -2); (270, 360): (0, 1) over (2, 0),
# c4 = Orientation(1, -2).  These c are the step end points.  The pair of
# c1 holds on (0, 90), so (c1 - alpha, c1 + alpha) fits while
# alpha < min(c1 - 0, 90 - c1) = atan(1/2): for mu < 1/2, F is the four arcs.

RECT_C = [O(1, 2), O(-1, 2), O(-1, -2), O(1, -2)]


@pytest.mark.parametrize("mu", [Fr(1, 100), Fr(1, 10), Fr(6, 25), Fr(1, 4), Fr(2, 5), Fr(49, 100)])
def test_rectangle_arcs_around_step_ends(mu):
    h = builtin("rectangle-2x1")
    F = frictional_orientations(h, mu)
    a = atan(mu)
    assert_same_intervals(F, [(c - a, c + a) for c in RECT_C])
    # Figure 11 (mu = 0.24): F stays away from the fixed points 0, 90, 180, 270
    for k in range(4):
        assert not F.closure_contains(Orientation.from_degrees_exact(90 * k))
    crosscheck_ok(h, F, mu)


def test_rectangle_at_half_arcs_abut_at_fixed_points_unjoined():
    # at mu = 1/2, c1 + alpha = atan2(2,1) + atan(1/2) = 90 deg exactly
    # (Orientation(1,2) + Orientation(2,1) = (0, 5)); at 90 both neighbouring
    # pairs are at angle exactly alpha: not strictly frictional, so 90 is not in F
    mu = Fr(1, 2)
    h = builtin("rectangle-2x1")
    F = frictional_orientations(h, mu)
    a = atan(mu)
    assert RECT_C[0] + a == O(0, 1)
    assert_same_intervals(F, [(c - a, c + a) for c in RECT_C])
    assert not F.contains(O(0, 1)) and F.closure_contains(O(0, 1))
    crosscheck_ok(h, F, mu)


@pytest.mark.parametrize("mu", [Fr(3, 5), Fr(1), Fr(19, 10)])
def test_rectangle_between_half_and_two_arcs_merge_over_short_side(mu):
    # 1/2 < mu < 2: the arcs of c1 and c2 overlap across 90 (where the pairs
    # are at angle atan(1/2) < alpha); 0 and 180 (angle atan 2) stay out
    h = builtin("rectangle-2x1")
    F = frictional_orientations(h, mu)
    a = atan(mu)
    assert_same_intervals(F, [(RECT_C[0] - a, RECT_C[1] + a), (RECT_C[2] - a, RECT_C[3] + a)])
    crosscheck_ok(h, F, mu)


def test_rectangle_at_two_and_above():
    h = builtin("rectangle-2x1")
    F = frictional_orientations(h, 2)       # circle minus {0, 180}
    assert_same_intervals(F, [(O(1, 0), O(-1, 0)), (O(-1, 0), O(1, 0))])
    assert frictional_orientations(h, Fr(2) + Fr(1, 10 ** 9)).full


# ------------------------------------------------------------ square

# Unit square centred at the origin: step ends at 45 + 90k (diagonals vertical),
# each diagonal pair holding on a 90-degree event around it, fixed points
# (flush edges) at 0, 90, 180, 270 with neighbouring pairs at angle 45.
SQUARE_C = [O(1, 1), O(-1, 1), O(-1, -1), O(1, -1)]


@pytest.mark.parametrize("mu", [Fr(1, 4), Fr(1, 2), Fr(99, 100)])
def test_square_below_one(mu):
    h = builtin("square")
    F = frictional_orientations(h, mu)
    a = atan(mu)
    assert_same_intervals(F, [(c - a, c + a) for c in SQUARE_C])
    crosscheck_ok(h, F, mu)


def test_square_at_one_and_above():
    h = builtin("square")
    F = frictional_orientations(h, 1)
    axes = [Orientation.from_degrees_exact(90 * k) for k in range(4)]
    assert_same_intervals(F, [(axes[k], axes[(k + 1) % 4]) for k in range(4)])
    assert frictional_orientations(h, Fr(1001, 1000)).full


def test_zero_friction_is_empty():
    for name in ("rectangle-2x1", "ellipse-3x2", "pie-40", "disk"):
        F = frictional_orientations(builtin(name), 0)
        assert F.is_empty() and not F.full


def test_disk_is_frictional_everywhere():
    # every contact pair of a disk is a diameter along n: |D| = 0 < mu d
    F = frictional_orientations(builtin("disk"), Fr(1, 100))
    assert F.full


# ------------------------------------------------------------ crosscheck

BUILTINS = ["rectangle-2x1", "triangle", "square", "hexagon", "ellipse-3x2", "disk", "pie-40", "stadium"]


@pytest.mark.parametrize("name", BUILTINS)
def test_crosscheck_builtins(name):
    h = builtin(name)
    for mu in (Fr(1, 10), Fr(1, 4), Fr(5, 12), Fr(1, 2), Fr(1), Fr(2)):
        crosscheck_ok(h, frictional_orientations(h, mu), mu)


def test_crosscheck_detects_a_wrong_set():
    h = builtin("rectangle-2x1")
    mu = Fr(1, 4)
    F = frictional_orientations(h, mu)
    (a, b), rest = F.intervals[0], F.intervals[1:]
    shifted = FrictionalSet([(a + O(1000, 1), b)] + list(rest), mu=mu)   # start moved by 0.057 deg
    rep = crosscheck_frictional(h, shifted, mu)
    assert not rep.ok
    assert any(d.kind == "sample" and d.expected is False and d.got is True for d in rep.disagreements)
    missing = FrictionalSet(F.intervals[1:], mu=mu)                     # one interval dropped
    assert not crosscheck_frictional(h, missing, mu).ok
    assert not crosscheck_frictional(h, FrictionalSet((), full=True, mu=mu), mu).ok


def test_crosscheck_detects_a_count_above_lemma1():
    h = builtin("ellipse-3x2")
    F = frictional_orientations(h, Fr(1, 4))
    bad = FrictionalSet(F.intervals, mu=F.mu, boundary_counts=[("arc-arc", 2, 10, 0)])
    rep = crosscheck_frictional(h, bad, Fr(1, 4))
    assert [d.kind for d in rep.disagreements] == ["lemma1"]


coord = st.one_of(st.integers(-6, 6), st.fractions(min_value=-4, max_value=4, max_denominator=4))
mus = st.fractions(min_value=Fr(1, 12), max_value=3, max_denominator=12)


@SETTINGS
@given(pts=st.lists(st.tuples(coord, coord), min_size=3, max_size=7, unique=True), mu=mus)
def test_crosscheck_random_polygons(pts, mu):
    try:
        h = convex_hull(PartSpec("random", points=tuple(pts)))
    except DegeneratePartError:
        assume(False)
    crosscheck_ok(h, frictional_orientations(h, mu), mu)


half_axes = st.fractions(min_value=Fr(1, 2), max_value=4, max_denominator=3)


@SETTINGS
@given(a=half_axes, b=half_axes, cx=st.fractions(-2, 2, max_denominator=2), flip=st.booleans(), mu=mus)
def test_crosscheck_random_ellipse_halves(a, b, cx, flip, mu):
    # the half ellipse (x - cx)^2/a^2 + y^2/b^2 <= 1 on one side of x = cx
    h = convex_hull(PartSpec("half", curves=(conic_arc(cx, 0, a, b, -1, 1, flip),)))
    crosscheck_ok(h, frictional_orientations(h, mu), mu)


@SETTINGS
@given(r=half_axes, t=st.fractions(Fr(1, 6), 1, max_denominator=6),
       apex=st.tuples(st.fractions(-3, 3, max_denominator=3), st.fractions(-3, 3, max_denominator=3)), mu=mus)
def test_crosscheck_random_sectors(r, t, apex, mu):
    # a circular arc of angle 4 atan t and an arbitrary apex: their hull
    h = convex_hull(PartSpec("sector", points=(apex,), curves=(conic_arc(0, 0, r, r, -t, t),)))
    crosscheck_ok(h, frictional_orientations(h, mu), mu)


# ------------------------------------------------------------ Lemma 1

def test_lemma1_bound_values():
    assert [lemma1_bound(k) for k in (1, 2, 3)] == [2, 9, 20]


def test_ellipse_boundary_counts_by_hand():
    # four arc-arc events (quarter arcs against their opposite quarters);
    # in each, one of b D - a d, b D + a d has the two roots |tan| = 2/9 and 2
    # (the sign of D = d' is fixed within a quadrant) and the other none
    F = frictional_orientations(builtin("ellipse-3x2"), Fr(1, 4))
    counts = F.boundary_counts
    assert len(counts) == 4
    for kind, kappa, n_minus, n_plus in counts:
        assert kind == "arc-arc" and kappa == 2
        assert sorted((n_minus, n_plus)) == [0, 2]
        assert max(n_minus, n_plus) <= lemma1_bound(kappa)


@pytest.mark.parametrize("name", BUILTINS)
def test_lemma1_bounds_hold_on_builtins(name):
    h = builtin(name)
    for mu in (Fr(1, 10), Fr(1, 4), Fr(5, 12), Fr(1), Fr(3)):
        F = frictional_orientations(h, mu)
        if h.is_polygon:
            assert F.boundary_counts == ()      # vertex-vertex events need no elimination
        for kind, kappa, n_minus, n_plus in F.boundary_counts:
            assert 0 <= n_minus <= lemma1_bound(kappa)
            assert 0 <= n_plus <= lemma1_bound(kappa)
        assert crosscheck_frictional(h, F, mu).n_bound_checks == 2 * len(F.boundary_counts)


# ------------------------------------------------------------ display

_REPR_SCRIPT = """
from fractions import Fraction as F
from exactgrasp import PartSpec, RationalArc, convex_hull
from exactgrasp.mechanics import frictional_orientations
D = [1, 0, 1]
arcs = tuple(RationalArc.from_fractions([s * F(5, 2), 0, -s * F(5, 2)], D, [0, 1, 0], D, -1, 1) for s in (1, -1))
h = convex_hull(PartSpec("e", points=((F(3, 2), -3),), curves=arcs))
Fs = frictional_orientations(h, F(1, 4))
print("ready", flush=True)
print(repr(Fs))
"""


def test_frictional_set_repr_is_fast():
    assert_finishes(_REPR_SCRIPT, 10, "repr(F)")
