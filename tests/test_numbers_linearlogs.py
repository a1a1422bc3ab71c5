"""exactgrasp.numbers.linearlogs: the exact sign of mu * A + log B, checked
against independent 50-digit mpmath evaluations, with exact ties (A = 0 and
B = 1) for rational and algebraic directions and near-ties that only high
precision separates."""
from __future__ import annotations

import random
from fractions import Fraction

import mpmath
import pytest

from exactgrasp.numbers import Orientation, Real
from exactgrasp.numbers.linearlogs import Arc, CosRatio, LinearLog

mp = mpmath.mp


def _ang(o: Orientation):
    with mpmath.workdps(60):
        return mpmath.atan2(mpmath.mpf(float(o.y)) if not isinstance(o.y, (int, Fraction)) else mpmath.mpf(o.y),
                            mpmath.mpf(float(o.x)) if not isinstance(o.x, (int, Fraction)) else mpmath.mpf(o.x))


def _measure(a, b):
    m = _ang(b) - _ang(a)
    while m < 0:
        m += 2 * mpmath.pi
    while m >= 2 * mpmath.pi:
        m -= 2 * mpmath.pi
    return m


def _mp_value(v: LinearLog):
    """An independent evaluation at 50 digits (rational directions only)."""
    with mpmath.workdps(50):
        mu = mpmath.mpf(v.mu.numerator) / v.mu.denominator
        al = mpmath.atan(mu)
        A = sum(arc.k * _measure(arc.a, arc.b) for arc in v.arcs)
        logB = sum(c.e * mpmath.log(mpmath.cos(_measure(c.a, c.b) + c.s * al) / mpmath.cos(al)) for c in v.cos_ratios)
        return mu * A + logB


def _dir(rng):
    while True:
        x, y = rng.randint(-30, 30), rng.randint(-30, 30)
        if (x, y) != (0, 0):
            return Orientation(x, y)


@pytest.mark.parametrize("seed", range(6))
def test_sign_agrees_with_mpmath_on_random_forms(seed):
    rng = random.Random(seed)
    for _ in range(25):
        mu = Fraction(rng.randint(1, 20), rng.randint(1, 20))
        al = Orientation.atan(mu)
        arcs = tuple(Arc(rng.choice([-2, -1, 1, 2]), _dir(rng), _dir(rng)) for _ in range(rng.randint(0, 4)))
        coss = []
        for _ in range(rng.randint(0, 3)):
            a = _dir(rng)
            b = a + Orientation(rng.randint(1, 40), rng.randint(0, 40))       # an arc below 90 deg
            s = rng.choice([-1, 1])
            with mpmath.workdps(30):
                if mpmath.cos(_measure(a, b) + s * mpmath.atan(mpmath.mpf(mu.numerator) / mu.denominator)) <= 1e-6:
                    continue
            coss.append(CosRatio(rng.choice([-1, 1]), s, a, b))
        v = LinearLog(mu, arcs + ((Arc(rng.randint(-3, 3), Orientation(1, 0), al),) if rng.random() < 0.5 else ()),
                      tuple(coss))
        ref = _mp_value(v)
        if abs(ref) < mpmath.mpf(10) ** -40:
            continue
        assert v.sign() == (1 if ref > 0 else -1), (v, ref)
        assert v.float_value() == pytest.approx(float(ref), rel=1e-9, abs=1e-12)


def test_exact_tie_rational():
    mu = Fraction(1, 2)
    u, w, v = Orientation(1, 0), Orientation(3, 4), Orientation(-5, 12)
    # measure[u, v) - measure[u, w) - measure[w, v) = 0 and a cosine ratio against its inverse
    v0 = LinearLog(mu, (Arc(1, u, v), Arc(-1, u, w), Arc(-1, w, v)),
                   (CosRatio(1, 1, u, w), CosRatio(-1, 1, Orientation(2, 0), Orientation(6, 8))))
    assert v0.sign() == 0
    # pi/2 + atan(mu) - 2 atan(mu) - (pi/2 - atan(mu)) = 0: the N5 boundary of docs/realise.md
    al = Orientation.atan(mu)
    z = LinearLog(mu, (Arc(1, u, Orientation(-1, 2)), Arc(-1, Orientation(-1, 2), Orientation(-1, 0)),
                       Arc(-2, u, al)))
    assert z.sign() == 0


def test_exact_tie_algebraic_directions():
    mu = Fraction(1, 3)
    r3 = Real.sqrt(3)
    u, w, v = Orientation(r3, 1), Orientation(1, r3), Orientation(-1, r3)      # 30, 60, 120 degrees
    t = LinearLog(mu, (Arc(1, u, v), Arc(-1, u, w), Arc(-1, w, v)),
                  (CosRatio(1, -1, u, w), CosRatio(-1, -1, Orientation(1, 0), Orientation(r3, 1))))
    assert t.sign() == 0        # both arcs measure 30 degrees: the ratios cancel
    assert LinearLog(mu, (Arc(1, u, v), Arc(-1, u, w))).sign() == 1


def test_near_ties_need_precision():
    # A = 0 exactly but B = 1 + O(1e-30): only the logarithm is left, far below double precision
    mu = Fraction(1, 7)
    tiny = Orientation(10 ** 15, 1)                  # an arc of 1e-15 rad
    v = LinearLog(mu, (), (CosRatio(1, 1, Orientation(1, 0), tiny), CosRatio(1, -1, Orientation(1, 0), tiny)))
    # log(cos(t + a) cos(t - a) / cos^2 a) = log(1 - tan^2(a) tan^2(t)... ) < 0
    assert v.sign() == -1
    assert _mp_value(v) < 0
    # mu * ell against log(cos a / cos(a + ell)) for a tiny ell: the difference is
    # about -ell^2 / (2 cos^2 a), 1e-30, of the opposite sign to its terms' sum of squares
    w = LinearLog(mu, (Arc(1, Orientation(1, 0), tiny),), (CosRatio(1, 1, Orientation(1, 0), tiny),))
    ref = _mp_value(w)
    assert abs(ref) < 1e-29 and w.sign() == (1 if ref > 0 else -1)
