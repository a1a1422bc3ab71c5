"""The integer polygon path (homogeneous coordinates, a certified float
filter in the monotone chain, inlined event merge and slope runs) against the
general path on Fractions, on seeded random, near-degenerate, huge and tiny
rational polygons: the same hull, the same contact events, the same runs and
the same grasp function, exactly."""
from __future__ import annotations

import random
from fractions import Fraction as F

import pytest

from exactgrasp import PartSpec, convex_hull
from exactgrasp.mechanics import diameter as D
from exactgrasp.mechanics.grasp import grasp_from_runs
from exactgrasp.parts import hull as H


def general_hull(pts):
    """The hull through the Fraction path (point_hull + polygon_envelope);
    ``is_polygon=False`` sends events and runs through the general code too."""
    env = H.polygon_envelope(H.point_hull([(F(x), F(y)) for x, y in pts]))
    return H.Hull(env, is_polygon=False)


def brute_sign(o, a, b):
    v = (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    return (v > 0) - (v < 0)


def assert_same(pts):
    fast = convex_hull(PartSpec("p", points=tuple(pts)))
    slow = general_hull(pts)
    assert [tuple(map(F, v)) for v in fast.vertices()] == [tuple(map(F, v)) for v in slow.vertices()]
    for p, q in zip(fast.pieces, slow.pieces):
        assert p.start == q.start and p.end == q.end
    ef, es = D.contact_events(fast), D.contact_events(slow)
    assert len(ef) == len(es)
    for a, b in zip(ef, es):
        assert a.start == b.start and a.end == b.end
        assert a.upper.feature.point == b.upper.feature.point and a.lower.feature.point == b.lower.feature.point
    rf, rs = D.slope_runs(fast, ef), D.slope_runs(slow, es)
    assert len(rf) == len(rs)
    for a, b in zip(rf, rs):
        assert a[0] == b[0] and a[1] == b[1] and a[2] == b[2]
    assert grasp_from_runs(rf) == grasp_from_runs(rs)
    # strictly convex, counter-clockwise
    v = [tuple(map(F, p)) for p in fast.vertices()]
    n = len(v)
    assert all(brute_sign(v[i], v[(i + 1) % n], v[(i + 2) % n]) > 0 for i in range(n))
    return fast


@pytest.mark.parametrize("seed", range(12))
def test_random_rational_polygons(seed):
    rng = random.Random(seed)
    n = rng.choice([3, 4, 7, 20, 60])
    den = rng.choice([1, 7, 1000, 10 ** 12])
    pts = [(F(rng.randint(-10 * den, 10 * den), rng.randint(1, den)),
            F(rng.randint(-10 * den, 10 * den), rng.randint(1, den))) for _ in range(n)]
    pts += [(1, 0), (0, 1), (-1, -1)]  # never collinear
    assert_same(pts)


@pytest.mark.parametrize("seed", range(6))
def test_antipodal_and_symmetric_polygons(seed):
    """Point-symmetric polygons: every event boundary is shared by the upper
    and lower lists and d' vanishes on whole events (the equal-merge case)."""
    rng = random.Random(100 + seed)
    half = [(F(rng.randint(-50, 50), rng.randint(1, 9)), F(rng.randint(-50, 50), rng.randint(1, 9)))
            for _ in range(rng.randint(2, 12))]
    pts = half + [(-x, -y) for x, y in half] + [(3, 1), (-3, -1)]
    assert_same(pts)


def test_near_collinear_points_go_to_the_exact_determinant():
    """Points off a line by far less than a float can see, and points exactly
    on a line with coordinates floats cannot represent (1/3): the filter must
    leave these to the determinant."""
    tiny = F(1, 10 ** 40)
    pts = [(0, 0), (1, F(1, 3)), (2, F(2, 3)), (3, 1 + tiny), (4, F(4, 3)), (2, -5)]
    h = assert_same(pts)
    v = [tuple(map(F, p)) for p in h.vertices()]
    assert (F(3), 1 + tiny) in v            # just above the line: a vertex
    assert (F(1), F(1, 3)) not in v         # below the segment (0,0)-(3,1+tiny): interior
    assert (F(4), F(4, 3)) in v
    # exactly collinear triples are dropped (strict hull)
    h2 = assert_same([(0, 0), (F(1, 3), F(1, 7)), (F(2, 3), F(2, 7)), (1, F(3, 7)), (0, 1)])
    assert len(h2.vertices()) == 3


def test_float_cross_product_with_the_wrong_sign():
    """A triple whose float cross product is -2.8e-14 while the exact one is
    +9.9e-29 (found by a seeded search): p2 is a hull vertex, and a float
    decision would drop it."""
    p1 = (F(-724, 583), F(368, 411))
    p2 = (F(113, 13), F(-477, 121))
    p3 = (F(2418719, 53053), F(-69338899999999999999999999999968353, 3164700000000000000000000000000000))
    f = [tuple(float(c) for c in p) for p in (p1, p2, p3)]
    assert (f[1][0] - f[0][0]) * (f[2][1] - f[0][1]) - (f[1][1] - f[0][1]) * (f[2][0] - f[0][0]) < 0
    assert brute_sign(p1, p2, p3) > 0
    h = assert_same([p1, p2, p3, (0, 1000)])
    assert p2 in [tuple(map(F, v)) for v in h.vertices()]


@pytest.mark.parametrize("scale", [F(10) ** 400, F(10) ** 150, F(1, 10 ** 150), F(1, 10 ** 400)])
def test_huge_and_tiny_coordinates(scale):
    """Coordinates beyond the float range (overflow in X/Z, underflow to 0)
    and near its edges: the filter steps aside and the answer is exact."""
    rng = random.Random(7)
    pts = [(scale * rng.randint(-99, 99) / rng.randint(1, 9), scale * rng.randint(-99, 99) / rng.randint(1, 9))
           for _ in range(15)] + [(scale, 0), (0, scale), (-scale, -scale)]
    h = assert_same(pts)
    assert len(h.vertices()) >= 3


def test_mixed_scales_in_one_polygon():
    """One huge vertex and many tiny ones: the filter bound uses the largest
    coordinate, so the tiny triples are decided exactly."""
    pts = [(F(10) ** 50, 0), (0, 1), (-1, 0)] + [(F(k, 10 ** 30), F(k * k, 10 ** 60)) for k in range(-5, 6)]
    assert_same(pts)
