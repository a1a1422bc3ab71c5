"""numbers/forms.py: exact-or-certified linear forms in transcendental
constants; signs decided exactly or by certified balls (never a tolerance),
exact cancellation of equal constants, and the refusal of an undecidable sign."""
from fractions import Fraction

import pytest

from exactgrasp.numbers import Real
from exactgrasp.numbers.forms import (LinearForm, Transcendental, UndecidedSignError, exact_add, exact_div,
                                      exact_mul, exact_sign)
from exactgrasp.numbers.real import pi_ball, to_ball

PI = Transcendental(("pi",), lambda prec: pi_ball(), "pi")


def test_signs_against_known_bounds_of_pi():
    pi = LinearForm(0, {PI.key: (1, PI)})
    assert (pi - LinearForm(Fraction(355, 113))).sign() == -1     # 355/113 = 3.14159292... > pi
    assert (pi - LinearForm(Fraction(333, 106))).sign() == 1      # 333/106 = 3.14150943... < pi
    s2pi = pi.scale(Real.sqrt(2))                                  # sqrt2 pi = 4.44288...
    assert (s2pi - LinearForm(Fraction(4442, 1000))).sign() == 1 and (s2pi - LinearForm(Fraction(4443, 1000))).sign() == -1
    assert (pi - pi).is_exact() and (pi - pi).sign() == 0
    assert LinearForm(Real.sqrt(2)).sign() == 1 and LinearForm(0).sign() == 0


def test_exact_helpers_return_the_simplest_type():
    assert exact_add(Fraction(1, 3), Fraction(2, 3)) == 1 and type(exact_add(Fraction(1, 3), Fraction(2, 3))) is int
    r = exact_mul(Real.sqrt(2), Real.sqrt(2))
    assert r == 2 and type(r) is int
    assert exact_div(Real.sqrt(8), Real.sqrt(2)) == 2
    assert exact_sign(Real.sqrt(2) - Fraction(99, 70)) == -1 and exact_sign(Real.sqrt(2) - Fraction(140, 99)) == 1


def test_undecidable_sign_is_refused():
    # a ball around 0 of radius 2^-prec at every precision: never decided
    tiny = Transcendental(("zero",), lambda prec: to_ball(Fraction(-1, 2 ** prec)).union(to_ball(Fraction(1, 2 ** prec))),
                          "tiny")
    with pytest.raises(UndecidedSignError):
        LinearForm(0, {tiny.key: (1, tiny)}).sign()
