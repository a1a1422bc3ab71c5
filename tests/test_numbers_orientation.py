"""Exact orientations on S^1, checked against hand-derived angle identities
and against mpmath.atan2 at 50 digits."""
from __future__ import annotations

from fractions import Fraction as F

import mpmath
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from exactgrasp.numbers import HALF_PI, PI, ZERO, Interval, Orientation, Real, ccw_between, to_ball


@pytest.fixture(autouse=True, scope="module")
def _mp_digits():
    """Work at 50 digits whatever other modules set."""
    with mpmath.workdps(50):
        yield


def two_pi():
    return 2 * mpmath.pi


def mp_angle(o: Orientation):
    """The angle of o in [0, 2 pi) at 50 digits, from its exact coordinates."""
    def mpv(v):
        if isinstance(v, Real):
            if v.is_rational():
                q = v.to_fraction()
                return mpmath.mpf(q.numerator) / q.denominator
            # a certified enclosure well past 50 digits
            return mpmath.mpf(to_ball(v, 220).mid().str(60, radius=False))
        q = F(v)
        return mpmath.mpf(q.numerator) / q.denominator
    a = mpmath.atan2(mpv(o.y), mpv(o.x))
    return a + two_pi() if a < 0 else a


def deg(d):
    return mpmath.mpf(d) * mpmath.pi / 180


S3 = Real.sqrt(3)


# ---------------------------------------------------------- exact identities

def test_atan_half_plus_atan_third_is_45_degrees():
    # (2 + i)(3 + i) = 5 + 5i
    assert Orientation(2, 1) + Orientation(3, 1) == Orientation(1, 1)
    assert Orientation.atan(F(1, 2)) + Orientation.atan(F(1, 3)) == Orientation(1, 1)
    # Machin: 4 atan(1/5) - atan(1/239) = pi/4
    assert Orientation.atan(F(1, 5)).times(4) - Orientation.atan(F(1, 239)) == Orientation(1, 1)


def test_halved_quarter_turn_is_45_degrees():
    assert HALF_PI.halved() == Orientation(1, 1)
    assert ZERO.halved() == ZERO
    assert PI.halved() == HALF_PI
    assert Orientation(0, -1).halved() == Orientation(-1, 1)  # 270 / 2 = 135
    assert Orientation(1, 1).halved().times(2) == Orientation(1, 1)
    # 60 degrees halved is 30 degrees = direction (sqrt3, 1)
    assert Orientation(1, S3).halved() == Orientation(S3, 1)
    # 315 degrees halved is 157.5 degrees (in [pi/2, pi))
    h = Orientation(1, -1).halved()
    assert HALF_PI < h < PI
    assert h.times(2) == Orientation(1, -1)
    assert abs(mp_angle(h) - deg("157.5")) < mpmath.mpf(10) ** -45


def test_times_three_of_60_degrees_is_pi():
    sixty = Orientation(1, S3)
    assert sixty.times(3) == PI
    assert sixty.times(2) == Orientation(-1, S3)
    assert sixty.times(6) == ZERO
    assert sixty.times(1) == sixty
    # (1 + i)^4 = -4
    assert Orientation(1, 1).times(4) == PI


def test_negation_and_plus_pi():
    a = Orientation(3, 4)
    assert -a == Orientation(3, -4)
    assert a.plus_pi() == Orientation(-3, -4)
    assert a.plus_pi() == a + PI
    assert -ZERO == ZERO and -PI == PI
    assert a - a == ZERO
    assert (Orientation(-4, 3) - a) == HALF_PI  # (-4 + 3i)/(3 + 4i) = i


def test_normalisation_and_equality():
    assert Orientation(2, 4) == Orientation(1, 2)
    assert Orientation(F(1, 2), F(1, 3)) == Orientation(3, 2)
    assert Orientation(F(1, 2), F(1, 3)).is_rational()
    assert Orientation(-2, 0) == PI
    assert Orientation(1, 2) != Orientation(-1, -2)
    assert Orientation(S3, S3) == Orientation(1, 1)
    assert Orientation(S3, 1) != Orientation(-S3, -1)
    assert Orientation(Real(2), Real(F(1, 2))) == Orientation(4, 1)
    with pytest.raises(ValueError):
        Orientation(0, 0)
    with pytest.raises(ValueError):
        Orientation(Real(0), S3 - S3)


def test_hash_equal_for_equal_rational_orientations():
    assert hash(Orientation(2, 4)) == hash(Orientation(1, 2))
    assert hash(Orientation(S3, S3)) == hash(Orientation(1, 1))
    assert hash(Orientation(-S3, 0)) == hash(PI)


def test_hash_equal_for_equal_orientations_with_irrational_coordinates():
    s2 = Real.sqrt(2)
    a, b = Orientation(2, 1), Orientation(2 * s2, s2)
    assert a == b
    assert hash(a) == hash(b)


def test_hash_consistent_after_halving_and_doubling():
    a = Orientation(2, 1)
    b = a.halved().times(2)  # ((sqrt5 + 2)^2 - 1, 2 (sqrt5 + 2)) = (8 + 4 sqrt5, 4 + 2 sqrt5)
    assert a == b
    assert b in {a}


def test_from_degrees_exact():
    assert Orientation.from_degrees_exact(0) == ZERO
    assert Orientation.from_degrees_exact(90) == HALF_PI
    assert Orientation.from_degrees_exact(180) == PI
    assert Orientation.from_degrees_exact(-90) == Orientation(0, -1)
    assert Orientation.from_degrees_exact(450) == HALF_PI
    assert Orientation.from_degrees_exact(45) is None


def test_degrees_display():
    assert Orientation(1, 1).degrees() == pytest.approx(45.0)
    assert Orientation(1, -1).degrees() == pytest.approx(315.0)
    assert PI.degrees() == pytest.approx(180.0)
    assert ZERO.degrees() == 0.0
    # a tiny negative angle stays in [0, 360)
    d = Orientation(10 ** 30, -1).degrees()
    assert 0.0 <= d < 360.0
    assert Orientation(1, S3).degrees() == pytest.approx(60.0)


# ------------------------------------------------------------------ order

def test_cyclic_order():
    angles = [ZERO, Orientation(10 ** 9, 1), Orientation(S3, 1), Orientation(1, 1), Orientation(1, S3),
              HALF_PI, Orientation(-1, S3), PI, Orientation(-1, -1), Orientation(0, -1),
              Orientation(1, -S3), Orientation(10 ** 9, -1)]
    for i, a in enumerate(angles):
        for j, b in enumerate(angles):
            assert (a < b) == (i < j), (a, b)
            assert (a == b) == (i == j)
    assert sorted(reversed(angles)) == angles


def test_ccw_between_and_interval():
    a, b = Orientation(1, -1), Orientation(1, 1)  # [-45, 45) across zero
    assert ccw_between(a, ZERO, b)
    assert ccw_between(a, a, b)
    assert not ccw_between(a, b, b)
    assert not ccw_between(a, PI, b)
    iv = Interval(a, b)
    assert iv.contains(ZERO) and not iv.contains(HALF_PI)
    assert iv.measure() == HALF_PI
    assert iv.midpoint() == ZERO
    assert Interval(ZERO, PI).midpoint() == HALF_PI
    assert Interval(HALF_PI, ZERO).midpoint() == Orientation(-1, -1)  # 90 -> 360: midpoint 225
    full = Interval(ZERO, ZERO, full=True)
    assert full.contains(PI)
    assert Interval(ZERO, Orientation(1, 1)).measure_lt(Interval(ZERO, HALF_PI))
    assert not Interval(ZERO, HALF_PI).measure_lt(Interval(PI, Orientation(0, -1)))
    with pytest.raises(ValueError):
        Interval(PI, PI)


# -------------------------------------------------- properties (hypothesis)

SETTINGS = settings(max_examples=20, deadline=None, derandomize=True, database=None,
                    suppress_health_check=[HealthCheck.too_slow])

small = st.integers(min_value=-60, max_value=60)
rational_orientation = st.tuples(small, small).filter(lambda p: p != (0, 0)).map(lambda p: Orientation(*p))


@st.composite
def quadratic_orientation(draw):
    """(a + b sqrt3, c + d sqrt3) or (a, b sqrt k) directions."""
    k = draw(st.sampled_from([2, 3, 5]))
    r = Real.sqrt(k)
    a, b, c, d = draw(st.tuples(small, small, small, small))
    x, y = a + b * r, c + d * r
    assume(x != 0 or y != 0)
    return Orientation(x, y)


orientation = st.one_of(rational_orientation, rational_orientation, quadratic_orientation())


@SETTINGS
@given(orientation, orientation)
def test_add_then_subtract(a, b):
    assert a + b - b == a
    assert (a - b) + b == a
    assert a + b == b + a
    assert -(-a) == a
    assert a.plus_pi().plus_pi() == a
    assert a + (-a) == ZERO


@SETTINGS
@given(orientation, orientation, orientation)
def test_addition_associative(a, b, c):
    assert (a + b) + c == a + (b + c)


@SETTINGS
@given(orientation)
def test_halved_doubles_back(a):
    h = a.halved()
    assert h.times(2) == a
    assert ZERO <= h < PI  # half of an angle in [0, 2 pi)
    assert abs(mp_angle(h) - mp_angle(a) / 2) < mpmath.mpf(10) ** -40


@SETTINGS
@given(orientation, orientation)
def test_order_matches_mpmath(a, b):
    ma, mb = mp_angle(a), mp_angle(b)
    if abs(ma - mb) < mpmath.mpf(10) ** -40:
        assert a == b
        assert not a < b and not b < a
    else:
        assert (a < b) == (ma < mb)
        assert (b < a) == (mb < ma)
        assert a != b
    # the sum is the sum of angles modulo 2 pi
    s = mp_angle(a + b)
    expected = mpmath.fmod(ma + mb, two_pi())
    gap = abs(s - expected)
    assert min(gap, two_pi() - gap) < mpmath.mpf(10) ** -40
    assert abs(a.degrees() - float(ma * 180 / mpmath.pi)) < 1e-9 or abs(abs(a.degrees() - float(ma * 180 / mpmath.pi)) - 360) < 1e-9


@SETTINGS
@given(rational_orientation, st.integers(min_value=1, max_value=7))
def test_times_matches_mpmath(a, k):
    got = mp_angle(a.times(k))
    expected = mpmath.fmod(k * mp_angle(a), two_pi())
    gap = abs(got - expected)
    assert min(gap, two_pi() - gap) < mpmath.mpf(10) ** -40


def test_equality_of_algebraic_orientations_uses_filters_then_keys():
    """Equal orientations given by different algebraic coordinates are equal
    (decided by their canonical slopes), opposite ones are unequal (decided by
    the dot-product filter), and hashing agrees with equality."""
    from exactgrasp.numbers import Orientation, Real

    r2, r3 = Real.sqrt(2), Real.sqrt(3)
    a = Orientation(r3, 1)
    b = Orientation(2 * r3, 2)          # same direction, other length
    c = Orientation(3, r3)              # also 30 degrees: (3, sqrt 3) = sqrt 3 (sqrt 3, 1)
    d = Orientation(-r3, -1)            # opposite
    assert a == b == c and hash(a) == hash(b) == hash(c)
    assert a != d and not (a == a.plus_pi())
    assert a.plus_pi() == d and hash(a.plus_pi()) == hash(d)
    assert not (a < b) and not (b < a)
    assert a < d and Orientation(r2, r2) < a.plus_pi()
    e = Orientation(r2 + r3, 1)
    f = Orientation(1, r3 - r2)         # (r2 + r3)(r3 - r2) = 1: the same slope as e's reciprocal
    assert Orientation(1, r2 + r3) != e and f == Orientation(1, 1 / (r2 + r3))


# ------------------------------------------------------------------ kept sums

def _quintic_orientation(seed: int) -> Orientation:
    """(1, r) for r a real root of a seeded random quintic x^5 + a x + b
    (degree 5, no symmetry): the slope degree of a curved part's breakpoint."""
    import random
    rng = random.Random(seed)
    while True:
        a, b = rng.randint(-9, 9), rng.randint(-9, 9)
        import flint
        roots = Real.roots(flint.fmpz_poly([b, a, 0, 0, 0, 1]))
        irr = [r for r in roots if not r.is_rational() and r.degree == 5]
        if irr:
            return Orientation(rng.choice([1, -1]), irr[0])


@pytest.mark.parametrize("seed", range(6))
def test_kept_sum_is_the_exact_sum_without_building_it(seed):
    """kept_sum of two degree-5 angles (product of degrees 25 > the bound,
    so the pair is kept, not built) equals the sum built exactly, orders
    like it against seeded rational directions and matches mpmath.atan2 at
    50 digits; a kept pair plus integer directions stays (constant, offset)."""
    from exactgrasp.numbers.orientation import _Difference, _product, kept_negation, kept_sum
    a, b = _quintic_orientation(seed), _quintic_orientation(seed + 100)
    s = kept_sum(a, b)
    assert type(s) is _Difference                      # kept, nothing built yet
    exact = _product(a, b, False)
    assert abs(s.degrees() - float(mpmath.degrees((mp_angle(a) + mp_angle(b)) % two_pi()))) < 1e-9
    for q in [Orientation(1, 0), Orientation(3, -7), Orientation(-2, 5), Orientation(0, -1)]:
        assert (s < q) == (exact < q) and (q < s) == (q < exact)
    assert s == exact and exact == s
    # adding integer directions only moves the integer offset: the constant is the same object
    q1, q2 = Orientation(2, 1), Orientation(-1, 4)
    t = kept_sum(kept_sum(s, q1), q2)
    assert type(t) is _Difference and t._a is s and t._b.is_rational()
    assert t == kept_sum(s, q1 + q2)
    assert t == _product(exact, q1 + q2, False)
    # ties decided termwise: (a + b) - b == a, (a + b) + (-a) == b, and a near miss is not equal
    assert s - b == a
    assert kept_sum(s, kept_negation(a)) == b
    assert not kept_sum(s, q1) == kept_sum(s, q2)
    assert not s - b == kept_sum(a, Orientation(10 ** 6, 1))


def test_kept_sum_builds_low_degree_sums():
    """Square-root data is built (one cheap product), as before kept sums."""
    from exactgrasp.numbers.orientation import _Difference, kept_sum
    a = Orientation(1, Real.sqrt(2))
    b = Orientation(Real.sqrt(3), 1)
    s = kept_sum(a, b)
    assert type(s) is not _Difference
    assert abs(s.degrees() - float(mpmath.degrees(mp_angle(a) + mp_angle(b)))) < 1e-9
