"""Centre of mass of a part's region (exactgrasp/parts/mass.py), against
independent derivations: the shoelace formula by hand, closed forms (a half
disk's 4r/(3 pi), a sector's 2 r sin(a)/(3 a), a parabola segment), and
mpmath at 50 digits."""
import json
import random
from fractions import Fraction

import flint
import mpmath
import pytest

from exactgrasp import PartSpec, Real, convex_hull
from exactgrasp.parts.builtin import load_builtin
from exactgrasp.parts.loader import loads_part
from exactgrasp.parts.mass import LinearForm, Transcendental, centre_of_mass, rational_integral



@pytest.fixture(autouse=True)
def _fifty_digits():
    """mpmath's precision is global and other test modules change it: 50 digits here."""
    with mpmath.workdps(50):
        yield


def _in_ball(ball, value, tol=mpmath.mpf(10) ** -45):
    """The certified ball is tight and within tol of the mpmath value."""
    mid = mpmath.mpf(ball.mid().str(60, radius=False))
    rad = mpmath.mpf(ball.rad().str(10, radius=False))
    return abs(mid - value) <= rad + tol and rad < tol


def com(spec):
    return centre_of_mass(convex_hull(spec))


def test_triangle_by_hand():
    # shoelace: 2A = 4*3 - 0 = 12; centroid = mean of the vertices
    c = com(PartSpec("t", points=((0, 0), (4, 0), (1, 3))))
    assert c.exact == (Fraction(5, 3), 1)
    assert c.area.exact_value() == 6


def test_rectangle_by_hand():
    c = com(PartSpec("r", points=((1, 2), (4, 2), (4, 7), (1, 7), (2, 3))))   # an inner point is ignored
    assert c.exact == (Fraction(5, 2), Fraction(9, 2))
    assert c.area.exact_value() == 15


def test_quadrilateral_shoelace_by_hand():
    # (0,0), (6,0), (4,4), (0,2): split into triangles (0,0),(6,0),(4,4) [area 12, centroid (10/3, 4/3)]
    # and (0,0),(4,4),(0,2) [area 4, centroid (4/3, 2)]: centroid = (12*(10/3) + 4*(4/3), 12*(4/3) + 4*2)/16
    c = com(PartSpec("q", points=((0, 0), (6, 0), (4, 4), (0, 2))))
    assert c.area.exact_value() == 16
    assert c.exact == (Fraction(40 + Fraction(16, 3), 16), Fraction(16 + 8, 16))


def test_algebraic_vertices():
    s2 = Real.sqrt(2)
    c = com(PartSpec("a", points=((0, 0), (s2, 0), (0, 1))))
    x, y = c.exact
    assert x == s2 / 3 and y == Fraction(1, 3)


@pytest.mark.parametrize("r", [1, 3, Fraction(5, 2)])
def test_half_disk_circular_arcs(r):
    d = {"name": "half", "arcs": [{"center": [0, 0], "from": [str(r), 0], "to": [0, str(r)]},
                                  {"center": [0, 0], "from": [0, str(r)], "to": [str(-r), 0]}]}
    c = com(loads_part(json.dumps(d)))
    assert c.x.is_exact() and c.x.const == 0           # the symmetry is exact
    r_mp = mpmath.mpf(r.numerator) / r.denominator if isinstance(r, Fraction) else mpmath.mpf(r)
    assert _in_ball(c.y.ball(200), 4 * r_mp / (3 * mpmath.pi))
    assert _in_ball(c.area.ball(200), mpmath.pi * r_mp ** 2 / 2)


def test_half_disk_rational_curve():
    d = {"name": "half", "curves": [{"x": "(1-t**2)/(1+t**2)", "y": "2*t/(1+t**2)", "t": [-1, 1]}]}
    c = com(loads_part(json.dumps(d)))
    assert c.y.is_exact() and c.y.const == 0
    assert _in_ball(c.x.ball(200), 4 / (3 * mpmath.pi))


def test_pie_sector_closed_form():
    c = com(load_builtin("pie-40"))
    assert c.y.is_exact() and c.y.const == 0
    a = 2 * mpmath.atan(mpmath.mpf(3) / 17)          # half angle of the sector
    assert _in_ball(c.x.ball(200), 2 * mpmath.sin(a) / (3 * a))
    assert _in_ball(c.area.ball(200), a)


def test_parabola_segment_closed_form():
    # between y = x^2 and the chord y = 2x on [0, 2]: A = 4/3, centroid (1, 8/5)
    d = {"name": "p", "curves": [{"x": "t", "y": "t**2", "t": [0, 2]}]}
    c = com(loads_part(json.dumps(d)))
    assert c.exact == (1, Fraction(8, 5))
    assert c.area.exact_value() == Fraction(4, 3)
    # symmetric segment under y = 1: centroid at 3/5 of the height
    d = {"name": "p", "curves": [{"x": "t", "y": "t**2", "t": [-1, 1]}]}
    assert com(loads_part(json.dumps(d))).exact == (0, Fraction(3, 5))


def test_offset_ellipse_exact_centre():
    d = {"name": "e", "ellipse": {"a": 3, "b": 2}}
    c = com(loads_part(json.dumps(d)))
    assert c.exact == (0, 0)
    assert _in_ball(c.area.ball(200), 6 * mpmath.pi)
    # shifted by (2, -1): the moments are the centre times the transcendental area, exactly
    d = {"name": "e", "curves": [{"x": "2+3*(1-t**2)/(1+t**2)", "y": "-1+4*t/(1+t**2)", "t": [-1, 1]},
                                 {"x": "2-3*(1-t**2)/(1+t**2)", "y": "-1-4*t/(1+t**2)", "t": [-1, 1]}]}
    assert com(loads_part(json.dumps(d))).exact == (2, -1)


@pytest.mark.parametrize("seed", range(6))
def test_random_polygons_against_mpmath_shoelace(seed):
    rnd = random.Random(seed)
    pts = [(Fraction(rnd.randint(-10 ** 6, 10 ** 6), rnd.randint(1, 999)),
            Fraction(rnd.randint(-10 ** 6, 10 ** 6), rnd.randint(1, 999))) for _ in range(9)]
    h = convex_hull(PartSpec("r", points=tuple(pts)))
    c = centre_of_mass(h)
    vs = [(mpmath.mpf(x.numerator) / x.denominator, mpmath.mpf(y.numerator) / y.denominator)
          for x, y in h.vertices()]
    A = cx = cy = mpmath.mpf(0)
    for (x0, y0), (x1, y1) in zip(vs, vs[1:] + vs[:1]):
        w = x0 * y1 - x1 * y0
        A += w / 2
        cx += (x0 + x1) * w / 6
        cy += (y0 + y1) * w / 6
    x, y = c.exact
    assert abs(mpmath.mpf(x.numerator) / x.denominator - cx / A) < mpmath.mpf(10) ** -40 * (1 + abs(cx / A))
    assert abs(mpmath.mpf(y.numerator) / y.denominator - cy / A) < mpmath.mpf(10) ** -40 * (1 + abs(cy / A))


def _q(cs):
    return flint.fmpq_poly([flint.fmpq(c) for c in cs])


@pytest.mark.parametrize("N,D,a,b,f", [
    ([1], [1, 0, 1], 0, 1, lambda t: 1 / (1 + t ** 2)),                 # pi/4
    ([0, 2], [1, 0, 1], 0, 1, lambda t: 2 * t / (1 + t ** 2)),          # log 2
    ([1], [0, 1], 1, 2, lambda t: 1 / t),                               # log 2 (a linear factor)
    ([1], [1, 0, 0, 1], 0, 1, lambda t: 1 / (1 + t ** 3)),              # log 2 / 3 + pi / (3 sqrt 3)
    ([3, 0, 1], [1, 0, 2, 0, 1], Fraction(-1, 3), 2, lambda t: (t ** 2 + 3) / (1 + t ** 2) ** 2),  # Hermite
    ([1, 1], [2, -3, 1], 3, 5, lambda t: (1 + t) / ((t - 1) * (t - 2))),  # two real poles outside
    ([1], [1, 0, 0, 0, 0, 1], 0, 1, lambda t: 1 / (1 + t ** 5)),        # quartic factor: the roots path
])
def test_rational_integral_against_mpmath(N, D, a, b, f):
    v = rational_integral(_q(N), _q(D), Fraction(a), Fraction(b))
    ref = mpmath.quad(f, [mpmath.mpf(a) if not isinstance(a, Fraction) else mpmath.mpf(a.numerator) / a.denominator,
                          b])
    assert _in_ball(v.ball(200), ref, tol=mpmath.mpf(10) ** -40)


def test_polynomial_integral_exact():
    v = rational_integral(_q([0, 0, 3]), _q([2]), Fraction(0), Fraction(2))   # int_0^2 3t^2/2 = 4
    assert v.is_exact() and v.const == 4


def test_symmetric_log_term_is_exactly_zero():
    v = rational_integral(_q([0, 2]), _q([1, 0, 1]), Fraction(-3), Fraction(3))   # odd integrand
    assert v.is_exact() and v.const == 0


def test_linear_form_sign_certified():
    at = rational_integral(_q([1]), _q([1, 0, 1]), Fraction(0), Fraction(3, 17))   # atan(3/17)
    assert not at.is_exact()
    assert (at - LinearForm(Fraction(3, 17))).sign() == -1        # atan x < x
    assert (at - LinearForm(Fraction(3, 17)) + LinearForm(Fraction(3 ** 3, 3 * 17 ** 3))).sign() == 1  # > x - x^3/3
    assert (at - at).is_exact() and (at - at).sign() == 0          # same constant: exact cancellation


def test_undecidable_sign_is_refused():
    from exactgrasp.parts import mass
    t = Transcendental(("zero",), lambda prec: flint.arb(0, flint.arb(2) ** (-prec)), "tiny")
    with pytest.raises(mass.UndecidedSignError):
        LinearForm(0, {t.key: (1, t)}).sign()
