"""exactgrasp/algebra/norms.py: eliminants of algebraic generators, against
hand-derived minimal polynomials and high-precision values."""
from __future__ import annotations

import random
from fractions import Fraction as Q

import mpmath

from exactgrasp.algebra.norms import eliminant
from exactgrasp.numbers import Real, to_ball
from exactgrasp.numbers.real import minimal_polynomial_coefficients, root_of, roots_between
from exactgrasp.algebra import poly as P


def _coeffs(R):
    return [int(c) for c in R.coeffs()]


def test_sum_of_square_roots_by_hand():
    # (z - sqrt2 - sqrt3)(z - sqrt2 + sqrt3)(z + sqrt2 - sqrt3)(z + sqrt2 + sqrt3) = z^4 - 10 z^2 + 1
    assert _coeffs(eliminant(lambda z, a, b: z - a - b, [[-2, 0, 1], [-3, 0, 1]])) == [1, 0, -10, 0, 1]


def test_rational_generators_are_substitutions():
    # z - 2/3 * a with a = 3/4: 3*4 (z - 1/2) up to sign and scale
    R = eliminant(lambda z, q, a: z - q * a, [[-2, 3], [-3, 4]])
    assert R.degree() == 1 and Q(-int(R.coeffs()[0]), int(R.coeffs()[1])) == Q(1, 2)


def test_a_generator_that_cancels_at_a_conjugate_is_divided_out():
    """E = (a - 1) (z - a) with a a root of (a - 1)(a - 2) (not irreducible on
    purpose): the conjugate a = 1 makes E vanish for every z, so the plain
    resultant is 0; dividing out the content free of z keeps z - 1, z - 2."""
    R = eliminant(lambda z, a: (a - 1) * (z - a), [[2, -3, 1]])
    assert not R.is_zero()
    assert sorted(Real.roots(R)) == [Real(1), Real(2)]


def test_random_values_are_roots_of_their_eliminants():
    rnd = random.Random(7)
    for _ in range(10):
        k1, k2 = rnd.choice([2, 3, 5, 7]), rnd.choice([2, 3, 5, 6])
        u, v = Real.sqrt(k1), Real.sqrt(Real.sqrt(k2) + 1)
        c = [Q(rnd.randint(-9, 9), rnd.randint(1, 5)) for _ in range(3)]
        den = [rnd.randint(1, 5), rnd.randint(-3, 3)]

        def val(a, b, prec):
            q = [to_ball(x, prec) for x in c]
            return q[0] + q[1] * a * b + q[2] * b * b

        def build(z, a, b, q0, q1, q2):
            return (den[0] + den[1] * a * a) * z - (q0 + q1 * a * b + q2 * b * b)
        R = eliminant(build, [minimal_polynomial_coefficients(x) for x in (u, v, *c)])
        with mpmath.workdps(60):
            um = mpmath.sqrt(k1)
            vm = mpmath.sqrt(mpmath.sqrt(k2) + 1)
            target = (c[0].numerator / mpmath.mpf(c[0].denominator) + (c[1].numerator / mpmath.mpf(c[1].denominator)) * um * vm
                      + (c[2].numerator / mpmath.mpf(c[2].denominator)) * vm * vm) / (den[0] + den[1] * k1)
            x = root_of(R, lambda prec: val(to_ball(u, prec), to_ball(v, prec), prec) / (den[0] + den[1] * k1))
            assert abs(mpmath.mpf(to_ball(x, 300).mid().str(80, radius=False)) - target) < mpmath.mpf(10) ** -50


def test_roots_between_is_strict_and_exact():
    f = P.fmpz_poly([-2, 0, 1])  # +- sqrt(2)
    s2 = Real.sqrt(2)
    assert roots_between(f, -2, 2) == [-s2, s2]
    assert roots_between(f, s2, 2) == []
    assert roots_between(f, -s2, s2) == []


def test_interpolation_equals_the_bivariate_resultant():
    """The last resultant by evaluation and interpolation (generators of
    degree >= 6) equals flint's bivariate resultant up to a constant."""
    import exactgrasp.algebra.norms as N
    rnd = random.Random(3)
    old = N._INTERPOLATE_FROM
    try:
        for _ in range(20):
            m = [rnd.randint(-5, 5) for _ in range(rnd.randint(7, 10))]
            m[-1] = rnd.randint(1, 4)
            c0, c1, c2 = ([rnd.randint(-9, 9) for _ in range(4)] for _ in range(3))

            def build(z, g):
                return (c0[0] + c0[1] * g + c0[3] * g ** 3 + z * (c1[0] + c1[1] * g * g)
                        + z * z * (c2[0] + c2[2] * g))
            N._INTERPOLATE_FROM = 1000
            R1 = N.eliminant(build, [m])
            N._INTERPOLATE_FROM = 6
            R2 = N.eliminant(build, [m])
            a, b = int(R1.coeffs()[-1]), int(R2.coeffs()[-1])
            assert (R1 * b - R2 * a).is_zero()
    finally:
        N._INTERPOLATE_FROM = old
