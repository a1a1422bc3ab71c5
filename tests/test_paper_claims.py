"""Two claims of Rao & Goldberg (1994), tested rather than assumed.

(a) Section 2: "frictional intervals are always in the neighborhood of a step
    fixed-point or end-point" -- read as: the closure of every interval of F
    contains a fixed point or a step boundary of Gamma.
(b) Figure 13: for polygons, phi1, phi2 (the angles, from the jaw normal, of
    the contact pairs next to a fixed point) "are also the distances of the
    fixed-point to the neighboring end-points", so "all fixed points
    non-frictional" is the same as alpha < alpha1, i.e.
    critical_friction(reading="closure") == tan(alpha1) == mu1.

Both fail, for the same reason: an edge can be flush with a jaw without
being a fixed point (the opposite contact projects outside it: a *kink* of
the diameter function, where d' jumps up by the edge length but keeps its
sign).  A kink inside a half-step makes the step end farther from the fixed
point than phi (so mu_critical < mu1), and if the pair just before or after
the kink is nearly vertical it carries a frictional interval of its own,
far from every fixed point and step end.  See docs/paper-claims.md.

Search order for "smallest": fewest vertices, then smallest max coordinate
(polygons translated to touch both axes), then smallest coordinate sum, then
the sorted vertex list.  Kinks and side slopes are computed here from the
vertices, independently of the library's contact events.
"""
from __future__ import annotations

import itertools
import random
from fractions import Fraction as Fr

import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from exactgrasp import DegeneratePartError, Orientation, PartSpec, convex_hull, grasp_function
from exactgrasp.mechanics import frictional_orientations
from exactgrasp.mechanics.bounds import fixed_points_frictional, theorem3_bounds
from exactgrasp.numbers import HALF_PI, PI, ZERO
from exactgrasp.numbers.orientation import ccw_between
from exactgrasp.parts.builtin import load_builtin

SETTINGS = settings(max_examples=40, deadline=None, derandomize=True, database=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])

O = Orientation
MU_GRID = [Fr(1, 4), Fr(1, 2), Fr(3, 4), Fr(1), Fr(3, 2), Fr(2), Fr(3)]


# ------------------------------------------------------------ helpers

def polygon(pts):
    h = convex_hull(PartSpec("p", points=tuple(pts)))
    return h, grasp_function(h)


def in_closure(a, b, x):
    """x in the closure of the open ccw arc (a, b)."""
    return ccw_between(a, x, b) or x == b


def claim_a_violations(g, F):
    """F intervals whose closure holds no fixed point and no step boundary."""
    if F.full:
        return []
    marks = list(g.fixed_points()) + [p.start for p in g.pieces]
    return [(a, b) for a, b in F.intervals if not any(in_closure(a, b, m) for m in marks)]


def kinks(verts):
    """Orientations at which an edge is flush with a jaw (ccw vertices): the
    edge e = v[i+1] - v[i] is flush with the upper jaw at Orientation(-e_x, e_y)
    and with the lower jaw half a turn later."""
    out = []
    n = len(verts)
    for i in range(n):
        (ax, ay), (bx, by) = verts[i], verts[(i + 1) % n]
        t = O(-(bx - ax), by - ay)
        out += [t, t.plus_pi()]
    return out


def contacts(verts, theta):
    """(upper, lower) vertices at a non-flush theta: max / min of x sin + y cos
    (n = (sin, cos) is proportional to (theta.y, theta.x))."""
    h = [(x * theta.y + y * theta.x, (x, y)) for x, y in verts]
    return max(h)[1], min(h)[1]


def side_slope(verts, b, toward):
    """|D| / d at b for the contact pair on the side of b toward ``toward``
    (the pair just next to b), with exact rationals."""
    # a rational orientation strictly between b and the nearest kink/toward
    ks = [k for k in kinks(verts) + [toward] if not k == b]
    if ccw_between(b, toward, b.plus_pi()) or toward == b.plus_pi():      # toward is ccw of b
        near = min(ks, key=lambda k: k - b)
        probe = b + _tiny_fraction(near - b)
    else:
        near = min(ks, key=lambda k: b - k)
        probe = b - _tiny_fraction(b - near)
    p, q = contacts(verts, probe)
    dx, dy = p[0] - q[0], p[1] - q[1]
    D = dx * b.x - dy * b.y            # cross(p - q, n) up to the positive |n| scale
    d = dx * b.y + dy * b.x
    return abs(Fr(D)) / Fr(d)


def _tiny_fraction(angle):
    """An exact rational orientation strictly between 0 and the given angle (< pi)."""
    k = 1
    while True:
        t = O(1, Fr(1, 10 ** k))
        if t < angle:
            return t
        k += 1


def half_steps(g):
    """(fixed point b, other end of the half-step, offset) for both sides of
    every step [a, c) -> b."""
    out = []
    for p in g.steps():
        b = p.fixed
        out.append((b, p.start, b - p.start))
        out.append((b, p.end, p.end - b))
    return out


def strictly_inside(x, y, k):
    """k strictly inside the ccw arc from x to y."""
    return ccw_between(x, k, y) and not k == x


def degenerate(verts):
    """Some vertex projects exactly onto an end-point of an edge (a right
    angle, or a flush edge whose neighbour pair is exactly vertical)."""
    n = len(verts)
    for i in range(n):
        u, w = verts[i], verts[(i + 1) % n]
        for x in verts:
            if x in (u, w):
                continue
            for s, t in ((u, w), (w, u)):
                if (x[0] - s[0]) * (t[0] - s[0]) + (x[1] - s[1]) * (t[1] - s[1]) == 0:
                    return True
    return False


def lattice_polygons(n, N):
    """Convex lattice n-gons in [0, N]^2 touching both axes, in search order."""
    pts = [(x, y) for x in range(N + 1) for y in range(N + 1)]
    found = []
    for combo in itertools.combinations(pts, n):
        if min(x for x, _ in combo) or min(y for _, y in combo):
            continue
        try:
            h, g = polygon(combo)
        except DegeneratePartError:
            continue
        if len(h.pieces) != n:
            continue
        v = h.vertices()
        found.append(((max(max(x, y) for x, y in v), sum(x + y for x, y in v), sorted(v)), v, h, g))
    found.sort(key=lambda r: r[0])
    return found


def fails_a(h, g):
    """The first mu of MU_GRID at which claim (a) fails, or None."""
    for mu in MU_GRID:
        if claim_a_violations(g, frictional_orientations(h, mu)):
            return mu
    return None


def fails_b(h, g):
    B = theorem3_bounds(h, g)
    return B.mu_critical != B.mu1


# ------------------------------------------------------------ (a)

@pytest.mark.parametrize("name", ["rectangle-2x1", "triangle", "square", "hexagon", "ellipse-3x2", "pie-40",
                                  "stadium"])
def test_claim_a_holds_on_builtins(name):
    h = convex_hull(load_builtin(name))
    g = grasp_function(h)
    for mu in ([Fr(1, 4), Fr(1)] if name == "hexagon" else MU_GRID):
        assert claim_a_violations(g, frictional_orientations(h, mu)) == []


RIGHT = ((0, 0), (1, 0), (0, 1))                 # the smallest counterexample to (a) and (b)
OBTUSE = ((0, 0), (0, 1), (1, 2))                # the smallest without a right angle
PARALLELOGRAM = ((0, 0), (1, 2), (1, 3), (0, 1))  # the smallest generic one to (b) with finite mu1


def test_claim_a_smallest_counterexample_right_triangle():
    # O = (0,0), A = (1,0), B = (0,1).  Pairs (upper, lower): (B,O) on (0,45),
    # (A,O) on (45,90), (A,B) on (90,180), swapped on (180,360).  Fixed points
    # 45, 225 (hypotenuse flush); step ends 135, 315 (hypotenuse vertical).
    # B - O = (0,1) is vertical at 0 and A - O = (1,0) at 90, both at kinks
    # (a leg flush, the opposite vertex projecting onto its end O): F holds
    # (0, alpha) and (90 - alpha, 90), far from 45 and from 135, 315.
    h, g = polygon(RIGHT)
    mu = Fr(1, 2)
    a = O.atan(mu)                                 # Orientation(2, 1)
    F = frictional_orientations(h, mu)
    assert [p.fixed for p in g.pieces] == [O(-1, -1), O(1, 1)]
    assert [p.start for p in g.pieces] == [O(-1, 1), O(1, -1)]
    expected = [(ZERO, a), (HALF_PI - a, HALF_PI), (O(-1, 1) - a, O(-1, 1) + a),
                (PI, PI + a), (-HALF_PI - a, -HALF_PI), (O(1, -1) - a, O(1, -1) + a)]
    assert len(F.intervals) == 6
    for x, y in expected:
        assert any(x == s and y == e for s, e in F.intervals), (x, y)
    bad = claim_a_violations(g, F)
    assert len(bad) == 4
    for x, y in bad:
        assert any(in_closure(x, y, k) for k in kinks(h.vertices()))
    # the same for every 0 < mu < 1; at mu = 1 the interval (0, 45) reaches the fixed point
    assert claim_a_violations(g, frictional_orientations(h, Fr(99, 100)))
    assert claim_a_violations(g, frictional_orientations(h, 1)) == []


def test_claim_a_generic_counterexample_obtuse_triangle():
    # P = (0,0), R = (0,1), Q = (1,2): angle 135 deg at R, no right angle.
    # At 90 deg the edge PR is flush below (Q projects to y = 2, outside it);
    # just above 90 the pair is (Q, R), Q - R = (1,1), 45 deg from vertical:
    # F holds (90, 45 deg + alpha) once mu > 1, while the pair (Q, P) just
    # below 90 has ratio 2, so 90 is an end of F.  Likewise at 135 (edge RQ
    # flush below): (180 - alpha, 135) from the pair (P, R).  Fixed points
    # atan2(2,-1) = 116.57 (side ratios 3, 2) and +180; step ends 26.57, 206.57.
    h, g = polygon(OBTUSE)
    mu = Fr(3, 2)
    a = O.atan(mu)                                 # Orientation(2, 3)
    F = frictional_orientations(h, mu)
    bad = claim_a_violations(g, F)
    expected = [(HALF_PI, O(1, 1) + a), (PI - a, O(-1, 1))]
    expected += [(x.plus_pi(), y.plus_pi()) for x, y in expected]
    assert O(1, 1) + a == O(-1, 5) and PI - a == O(-2, 3)
    assert len(bad) == 4
    for x, y in expected:
        assert any(x == s and y == e for s, e in bad), (x, y)
    # exactly for 1 < mu <= 2 (at 2 the pair (Q, P) reaches ratio 2 but 90 is
    # still not strictly frictional; above 2 the interval joins the one
    # around the step end 26.57)
    assert fails_at(h, g) == (False, True, True, False)


def fails_at(h, g):
    return tuple(bool(claim_a_violations(g, frictional_orientations(h, mu)))
                 for mu in (Fr(1), Fr(101, 100), Fr(2), Fr(201, 100)))


def test_claim_a_search_smallest():
    # exhaustive over lattice triangles in [0,1]^2 and [0,2]^2 in search order
    first = first_generic = None
    for N in (1, 2):
        for key, v, h, g in lattice_polygons(3, N):
            mu = fails_a(h, g)
            if mu is None:
                continue
            if first is None:
                first = (sorted(v), mu)
            if first_generic is None and not degenerate(v):
                first_generic = (sorted(v), mu)
    assert first == (sorted(RIGHT), Fr(1, 4))
    assert first_generic == (sorted(OBTUSE), Fr(3, 2))


# ------------------------------------------------------------ (b)

def test_claim_b_holds_without_kinks():
    # every flush edge a fixed point: Figure 13's identity holds
    for name in ("rectangle-2x1", "triangle", "square"):
        h = convex_hull(load_builtin(name))
        B = theorem3_bounds(h)
        assert B.mu_critical == B.mu1, name


def test_claim_b_smallest_counterexample_right_triangle():
    # the fixed point 45 (hypotenuse flush below, O on top): the pairs (O, A)
    # and (O, B) are at phi = 45 deg on both sides, so mu_critical = 1 in both
    # readings.  But the step ends are where the hypotenuse is vertical, 90
    # deg away: at 45 + 45 = 90 the pair (A, O) is vertical exactly where the
    # leg OB turns flush (a kink), d' jumps from 0 up to |OB| > 0 and d keeps
    # increasing with the pair (A, B).  So alpha1 = 90 deg: mu1 = tan 90 = inf
    # (None), and for every alpha in [45, 90) deg the fixed points are
    # frictional although alpha < alpha1.
    h, g = polygon(RIGHT)
    B = theorem3_bounds(h, g)
    assert B.alpha1 == HALF_PI and B.mu1 is None
    assert B.mu_critical == 1 and B.mu_critical_interior == 1
    assert fixed_points_frictional(h, 1, g, "closure") == [O(-1, -1), O(1, 1)]
    assert fixed_points_frictional(h, 2, g, "interior") == [O(-1, -1), O(1, 1)]   # alpha = 63.4 < 90
    for b, toward, off in half_steps(g):
        assert side_slope(h.vertices(), b, toward) == 1
        assert O.atan(1) < off                        # phi = 45 < offset = 90


def test_claim_b_generic_counterexample_obtuse_triangle():
    # fixed point atan2(2,-1) (edge PQ flush above R): the side pairs are
    # (R, Q) with R - Q = (-1,-1) and (R, P) with R - P = (0, 1); against the
    # edge direction (1,2)/sqrt 5 at distance 1/sqrt 5: tan phi = 3 and 2.
    # Both half-steps contain a kink (edges PR, RQ flush at 90 and 135), and
    # the step ends (PQ vertical) are 90 deg away on both sides.
    h, g = polygon(OBTUSE)
    B = theorem3_bounds(h, g)
    assert B.alpha1 == HALF_PI and B.mu1 is None
    assert B.mu_critical == 2 and B.mu_critical_interior == 3
    assert sorted(side_slope(h.vertices(), b, t) for b, t, _ in half_steps(g)) == [2, 2, 3, 3]


def test_claim_b_generic_counterexample_with_finite_mu1():
    # The parallelogram (0,0), (1,2), (1,3), (0,1): long edges along (1,2) at
    # distance 1/sqrt 5 overlapping in projection (a fixed point at
    # atan2(2,-1) and +180), short vertical edges x = 0, x = 1 whose
    # projections do not overlap (kinks at 90 and 270).  Side pairs:
    # (1,3) - (0,0) = (1,3): (1,3).(1,2)/sqrt 5 = 7/sqrt 5 -> tan phi = 7, no kink
    # on that side: offset atan 7 = 81.87 deg;  (0,1) - (1,2) = (-1,-1):
    # 3/sqrt 5 -> tan phi = 3, but the kink at 90 pushes the step end to
    # 180 - 81.87 = 98.13 deg.  mu1 = 7, mu_critical = 3 (closure); the
    # interior reading takes the larger side: 7 (equal to mu1 here by accident
    # of the other side having no kink).
    h, g = polygon(PARALLELOGRAM)
    B = theorem3_bounds(h, g)
    assert B.mu1 == 7 and B.alpha1 == O(1, 7)
    assert B.mu_critical == 3 and B.mu_critical_interior == 7
    # alpha = atan 3 < alpha1 = atan 7, yet the fixed points are in cl(F)
    assert len(fixed_points_frictional(h, 3, g, "closure")) == 2
    assert fixed_points_frictional(h, Fr(299, 100), g, "closure") == []
    # and at mu = 5 (alpha = 78.7 < 81.9 deg) even the 3-side is inside F
    F = frictional_orientations(h, 5)
    assert all(F.closure_contains(b) for b in g.fixed_points())


def test_claim_b_search_smallest():
    # No triangle can be a finite-mu1 counterexample: a triangle has a kink
    # only when it is right or obtuse, and then its only fixed edge is the
    # longest one, whose step ends (that edge vertical) are 90 deg away.
    first = first_generic = first_finite = None
    for n, Ns in ((3, (1, 2)), (4, (2, 3))):
        for N in Ns:
            for key, v, h, g in lattice_polygons(n, N):
                if not fails_b(h, g):
                    continue
                if first is None:
                    first = sorted(v)
                if first_generic is None and not degenerate(v):
                    first_generic = sorted(v)
                if first_finite is None and not degenerate(v) and theorem3_bounds(h, g).mu1 is not None:
                    first_finite = sorted(v)
    assert first == sorted(RIGHT)
    assert first_generic == sorted(OBTUSE)
    assert first_finite == sorted(PARALLELOGRAM)


# ------------------------------------------------------------ what holds instead

coord = st.integers(0, 7)


def random_polygon(pts):
    try:
        h, g = polygon(pts)
    except DegeneratePartError:
        assume(False)
    return h, g


@SETTINGS
@given(pts=st.lists(st.tuples(coord, coord), min_size=3, max_size=7, unique=True))
def test_phi_at_most_offset_with_equality_iff_no_kink(pts):
    """For every half-step of a polygon: phi (the angle of the pair next to the
    fixed point) <= the distance to the step end, with equality exactly when
    no edge turns flush strictly inside the half-step.  Hence always
    mu_critical (closure) <= mu1, with equality iff the smallest phi sits on
    a kink-free half-step."""
    h, g = random_polygon(pts)
    v = h.vertices()
    ks = kinks(v)
    best_phi = best_off = None
    for b, toward, off in half_steps(g):
        phi = O.atan(side_slope(v, b, toward))
        lo, hi = (toward, b) if ccw_between(toward, b, toward.plus_pi()) else (b, toward)
        kink_inside = any(strictly_inside(lo, hi, k) for k in ks)
        assert not off < phi
        assert (phi == off) == (not kink_inside), (v, b, toward)
        best_phi = phi if best_phi is None or phi < best_phi else best_phi
        best_off = off if best_off is None or off < best_off else best_off
    B = theorem3_bounds(h, g)
    assert O.atan(B.mu_critical) == best_phi
    assert (B.mu1 is None) == (not best_off < HALF_PI)
    if B.mu1 is not None:
        assert B.mu_critical <= B.mu1


@SETTINGS
@given(pts=st.lists(st.tuples(coord, coord), min_size=3, max_size=7, unique=True),
       mu=st.sampled_from(MU_GRID))
def test_every_f_interval_touches_fixed_point_step_end_or_kink(pts, mu):
    """Corrected (a) for polygons: on a vertex-vertex contact event the angle
    to the jaw normal is |theta - theta*|, minimal at the vertical orientation
    theta* (a step end when inside the event) or at an end of the event (a
    flush edge).  So the closure of every F interval holds a fixed point, a
    step end or a flush-edge orientation; and every violation of (a) holds a
    flush edge that is not a fixed point."""
    h, g = random_polygon(pts)
    F = frictional_orientations(h, mu)
    if F.full:
        return
    ks = kinks(h.vertices())
    marks = list(g.fixed_points()) + [p.start for p in g.pieces]
    for a, b in F.intervals:
        assert any(in_closure(a, b, m) for m in marks + ks)
    for a, b in claim_a_violations(g, F):
        assert any(in_closure(a, b, k) and not any(k == f for f in g.fixed_points()) for k in ks)


def test_seeded_random_rational_polygons():
    """Seeded search over random rational polygons of growing size: (a) and (b)
    fail on a good share of them, and the corrected statements hold on all."""
    rng = random.Random(19940501)
    counts = {"polygons": 0, "a": 0, "b": 0}
    for size in range(3, 9):
        for _ in range(12):
            den = rng.randint(1, 4)
            pts = {(Fr(rng.randint(-3 * den, 3 * den), den), Fr(rng.randint(-3 * den, 3 * den), den))
                   for _ in range(size)}
            try:
                h, g = polygon(pts)
            except DegeneratePartError:
                continue
            counts["polygons"] += 1
            v = h.vertices()
            B = theorem3_bounds(h, g)
            if B.mu_critical != B.mu1:
                counts["b"] += 1
                assert B.mu1 is None or B.mu_critical < B.mu1
            for mu in (Fr(1, 4), Fr(1)):
                F = frictional_orientations(h, mu)
                if claim_a_violations(g, F):
                    counts["a"] += 1
                    ks = kinks(v)
                    for a, b in claim_a_violations(g, F):
                        assert any(in_closure(a, b, k) for k in ks)
                    break
    assert counts["polygons"] > 50
    assert counts["a"] > 0 and counts["b"] > 0


# ------------------------------------------------------------ (a) on a curved part

def test_claim_a_curved_counterexample_interior_minimum():
    # A second way (a) fails, only for curved parts: on an arc contact event
    # |d'|/d need not be monotone, and an interior local minimum below mu
    # carries its own frictional interval, with no fixed point, step end or
    # flush edge anywhere near.  Ellipse with semi-axes 5/2, 1/2 plus the point
    # (3/2, -3): on the event [0, 36.25 deg) (upper contact on the arc, lower
    # the point) d' < 0 throughout and |d'|/d dips to about 0.114 near 14 deg;
    # at mu = 1/4 this gives F's interval (4.52.., 29.10..) deg.  The step is
    # [307.77, 90) -> 36.25 (the bitangent segment from the point flush below).
    DEN = [1, 0, 1]
    from exactgrasp import RationalArc
    a, b = Fr(5, 2), Fr(1, 2)
    arcs = tuple(RationalArc.from_fractions([s * a, 0, -s * a], DEN, [0, 2 * b, 0], DEN, -1, 1) for s in (1, -1))
    h = convex_hull(PartSpec("ellipse+point", points=((Fr(3, 2), -3),), curves=arcs))
    g = grasp_function(h)
    F = frictional_orientations(h, Fr(1, 4))
    bad = claim_a_violations(g, F)
    assert len(bad) == 2                           # the interval and its antipode
    lo, hi = bad[0]
    assert abs(lo.degrees() - 4.521525504259501) < 1e-9 and abs(hi.degrees() - 29.09545026610508) < 1e-9
    from exactgrasp.mechanics.diameter import contact_events
    events = contact_events(h)
    for x, y in bad:
        assert not any(in_closure(x, y, e.start) for e in events)     # no flush edge either
        e = next(e for e in events if ccw_between(e.start, x, e.end))
        assert e.kind in ("arc-vertex", "vertex-arc") and ccw_between(e.start, y, e.end)
