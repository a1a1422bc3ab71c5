"""The radius function and the push function (exactgrasp/mechanics/push.py):
the radius function against an mpmath oracle at 50 digits on seeded random
polygons, the push function against an independent descent on that oracle,
and its properties (extrema alternate, period 360 for asymmetric parts,
fixed points are local minima and breakpoints local maxima)."""
import math
import random
from fractions import Fraction

import mpmath
import pytest

from exactgrasp import Orientation, PartSpec, convex_hull
from exactgrasp.mechanics.push import push_function, radius_ball
from exactgrasp.parts.builtin import load_builtin
from exactgrasp.parts.mass import centre_of_mass



@pytest.fixture(autouse=True)
def _fifty_digits():
    """mpmath's precision is global and other test modules change it: 50 digits here."""
    with mpmath.workdps(50):
        yield


def random_polygon(seed, n=8, big=10 ** 4):
    rnd = random.Random(seed)
    pts = [(Fraction(rnd.randint(-big, big), rnd.randint(1, 97)), Fraction(rnd.randint(-big, big), rnd.randint(1, 97)))
           for _ in range(n)]
    return convex_hull(PartSpec(f"rand{seed}", points=tuple(pts)))


def mp_oracle(hull):
    """(vertices, centroid) in mpmath, the centroid by its own shoelace sum."""
    vs = [(mpmath.mpf(x.numerator) / x.denominator, mpmath.mpf(y.numerator) / y.denominator)
          for x, y in ((Fraction(a), Fraction(b)) for a, b in hull.vertices())]
    A = cx = cy = mpmath.mpf(0)
    for (x0, y0), (x1, y1) in zip(vs, vs[1:] + vs[:1]):
        w = x0 * y1 - x1 * y0
        A += w / 2
        cx += (x0 + x1) * w / 6
        cy += (y0 + y1) * w / 6
    return vs, (cx / A, cy / A)


def mp_radius(vs, c, th):
    """max over the vertices of (v - c) . (sin th, cos th): the support about c
    in the direction the rotation by th sends up (the upper jaw pushes)."""
    s, co = mpmath.sin(th), mpmath.cos(th)
    return max((x - c[0]) * s + (y - c[1]) * co for x, y in vs)


def _mid(ball):
    return mpmath.mpf(ball.mid().str(60, radius=False))


@pytest.mark.parametrize("seed", range(8))
def test_radius_function_against_mpmath(seed):
    h = random_polygon(seed)
    com = centre_of_mass(h)
    vs, c = mp_oracle(h)
    rnd = random.Random(100 + seed)
    for _ in range(12):
        o = Orientation(rnd.randint(-50, 50) or 1, rnd.randint(-50, 50))
        th = mpmath.atan2(o.y, o.x)
        ball = radius_ball(com, h, o, prec=200)
        ref = mp_radius(vs, c, th)
        assert abs(_mid(ball) - ref) < mpmath.mpf(10) ** -40 * (1 + abs(ref))


def _descend(vs, c, th, h=1e-4):
    """An independent push: walk downhill on the float radius function."""
    f = [(float(x - c[0]), float(y - c[1])) for x, y in vs]

    def r(t):
        return max(x * math.sin(t) + y * math.cos(t) for x, y in f)
    d = -1 if r(th - h) < r(th) else 1
    if r(th + d * h) >= r(th) and r(th - d * h) >= r(th):
        return th
    for _ in range(int(2 * math.pi / h) + 2):
        if r(th + d * h) >= r(th):
            return th
        th += d * h
    raise AssertionError("no minimum")


def _deg_dist(a, b):
    d = (a - b) % 360.0
    return min(d, 360.0 - d)


@pytest.mark.parametrize("seed", range(8))
def test_push_function_against_descent(seed):
    h = random_polygon(seed)
    pf = push_function(h)
    vs, c = mp_oracle(h)
    g = pf.step_ramp()
    rnd = random.Random(200 + seed)
    for _ in range(20):
        o = Orientation(rnd.randint(-60, 60) or 1, rnd.randint(-60, 60))
        # stay away from the breakpoints: a descent started next to a maximum may go either way
        if min(_deg_dist(o.degrees(), m.degrees()) for m in pf.maxima) < 0.05:
            continue
        end = math.degrees(_descend(vs, c, o.radians()))
        assert _deg_dist(end, g(o).degrees()) < 0.02


@pytest.mark.parametrize("seed", range(10))
def test_push_function_properties(seed):
    h = random_polygon(seed, n=7)
    pf = push_function(h)
    vs, c = mp_oracle(h)
    g = pf.step_ramp()
    # period 360: a random polygon has no rotational symmetry
    assert g.period_degrees() == 360.0
    # monotone lift: maxima and minima alternate counter-clockwise
    seq = []
    for m, f in zip(pf.maxima, pf.minima):
        seq += [m.degrees(), f.degrees()]
    k = seq.index(min(seq))
    seq = seq[k:] + seq[:k]
    assert all(a < b for a, b in zip(seq, seq[1:]))
    eps = mpmath.mpf(10) ** -12
    for f in pf.minima:
        th = mpmath.atan2(f.exact.y, f.exact.x)
        r0 = mp_radius(vs, c, th)
        assert mp_radius(vs, c, th - eps) > r0 and mp_radius(vs, c, th + eps) > r0   # a local minimum
        assert g(f.exact) == f.exact                                                  # a fixed point
    for m in pf.maxima:
        th = mpmath.atan2(m.exact.y, m.exact.x)
        r0 = mp_radius(vs, c, th)
        assert mp_radius(vs, c, th - eps) < r0 and mp_radius(vs, c, th + eps) < r0   # a local maximum
    # idempotent: pushing twice is pushing once
    for p in g.pieces:
        assert g(g(p.start)) == g(p.start)


def test_rectangle_by_hand():
    # 2 x 1: edges flat on the jaw are the minima; a corner straight above the centre the maxima
    pf = push_function(convex_hull(PartSpec("r", points=((0, 0), (2, 0), (2, 1), (0, 1)))))
    assert sorted(str(f.exact) for f in pf.minima) == sorted(
        ["atan2(0, 1)", "atan2(1, 0)", "atan2(0, -1)", "atan2(-1, 0)"])
    # corner (2, 1) - centre (1, 1/2) = (1, 1/2) points up at theta = atan2(1, 1/2)
    assert Orientation(1, 2) in [m.exact for m in pf.maxima]
    assert pf.step_ramp().period_degrees() == 180.0


def test_triangle_unstable_edge_is_not_a_minimum():
    # an obtuse triangle: the edge whose perpendicular foot from the centroid misses it is no rest
    h = convex_hull(PartSpec("t", points=((0, 0), (10, 0), (11, 1))))
    pf = push_function(h)
    assert len(pf.minima) == 2


def test_pie_push_function():
    h = convex_hull(load_builtin("pie-40"))
    pf = push_function(h)
    # minima: the arc's middle straight up (exactly 90 deg: c lies on the axis) and the two straight edges
    assert Orientation(0, 1) in [f.exact for f in pf.minima]
    assert all(f.exact is not None for f in pf.minima)
    # maxima: the apex over the centre (exactly 270 deg) and the two corners (transcendental: brackets)
    exact = [m for m in pf.maxima if m.exact is not None]
    assert [m.exact for m in exact] == [Orientation(0, -1)]
    a = 2 * mpmath.atan(mpmath.mpf(3) / 17)
    cx = 2 * mpmath.sin(a) / (3 * a)
    for m in pf.maxima:
        if m.exact is not None:
            continue
        # corners (cos a, +-sin a); straight above the centre at theta = atan2(wx, wy)
        cands = [mpmath.atan2(mpmath.cos(a) - cx, s * mpmath.sin(a)) for s in (1, -1)]
        got = _mid(m.angle_ball(200))
        assert min(abs(((got - t) + mpmath.pi) % (2 * mpmath.pi) - mpmath.pi) for t in cands) < mpmath.mpf(10) ** -40


def test_pie_side_tests_refine():
    pf = push_function(convex_hull(load_builtin("pie-40")))
    m = next(m for m in pf.maxima if m.exact is None)
    deg = m.degrees()

    def near(d):
        return Orientation(Fraction(math.cos(math.radians(d))), Fraction(math.sin(math.radians(d))))
    below, above = near(deg - 1e-6), near(deg + 1e-6)
    assert m.side(below) == -1 and m.side(above) == 1
    lo, hi = m.refine([below, above])
    assert lo == below and hi == above


def test_disk_is_neutral():
    pf = push_function(convex_hull(load_builtin("disk")))
    assert pf.identity
