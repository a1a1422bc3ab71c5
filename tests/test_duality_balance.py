"""exactgrasp.duality.balance and N5 in ``realise``: the exact width balance
at a given mu (docs/realise.md, "N5" and the Theorem).

The sums of least and largest shares are re-derived here from the pieces'
exact coordinates with mpmath at 50 digits (the table of docs/realise.md,
written out independently of the library); refusals by N5 must agree with
them, name the pieces with the offending shares, and never hit a
polygon's Gamma_d; the boundary family (the largest sum exactly 0) is
refused at the boundary and realised just inside it."""
from __future__ import annotations

import json
import random
from fractions import Fraction

import mpmath
import pytest

from exactgrasp.duality import from_half_turn
from exactgrasp.duality.balance import width_balance
from exactgrasp.duality.realise import Condition, check_conditions, realise, structure
from exactgrasp.duality.stepramp import gamma_d_of
from exactgrasp.parts.hull import convex_hull
from exactgrasp.parts.loader import loads_part


def _atan2(s):
    y, x = s[len("atan2("):-1].split(", ")
    return mpmath.atan2(mpmath.mpf(Fraction(y).numerator) / Fraction(y).denominator,
                        mpmath.mpf(Fraction(x).numerator) / Fraction(x).denominator)


def _meas(a, b):
    m = b - a
    while m <= 0:
        m += 2 * mpmath.pi
    return m


def mp_sums(pieces_json, mu):
    """(sum of least shares, sum of largest shares) over half a turn at 50
    digits, from the JSON pieces (rational directions), the table of
    docs/realise.md; +-inf where a psi of pi/2 would be needed."""
    with mpmath.workdps(50):
        ps = pieces_json
        n = len(ps)
        m = mpmath.mpf(mu.numerator) / mu.denominator
        a = mpmath.atan(m)

        def kind(p):
            if p["kind"] != "step":
                return None
            if p["fixed"] == p["end"]:
                return "dec"
            if p["fixed"] == p["start"]:
                return "inc"
            return "int"

        def P(ell):
            return mpmath.inf if a + ell >= mpmath.pi / 2 else mpmath.log(mpmath.cos(a) / mpmath.cos(a + ell))

        lo = hi = mpmath.mpf(0)
        for i in range(n // 2):
            p = ps[i]
            s, e = _atan2(p["start"]), _atan2(p["end"])
            ell = _meas(s, e)
            k = kind(p)
            if k is not None:
                b = _atan2(p["fixed"])
                lp = _meas(s, b) if k == "int" else (ell if k == "dec" else 0)
                lm = ell - lp
                if lp:
                    lo, hi = lo + m * lp, hi + P(lp)
                if lm:
                    lo, hi = lo - P(lm), hi - m * lm
                continue
            smooth_in = kind(ps[(i - 1) % n]) != "dec"
            smooth_out = kind(ps[(i + 1) % n]) != "inc"
            if smooth_in and smooth_out:
                lo, hi = lo - m * (ell - 2 * a), hi + m * (ell - 2 * a)
            elif smooth_out:
                lo += -m * (ell - 2 * a) if ell >= 2 * a else mpmath.log(mpmath.cos(a - ell) / mpmath.cos(a))
                hi += m * ell
            elif smooth_in:
                lo -= m * ell
                hi += m * (ell - 2 * a) if ell >= 2 * a else mpmath.log(mpmath.cos(a) / mpmath.cos(ell - a))
            else:
                lo, hi = lo - m * ell, hi + m * ell
        return lo, hi


_pieces = from_half_turn   # exactgrasp.duality: half a turn of pieces, the other half by pi


def _verified(res, g):
    assert res.feasible is True and res.verified and res.polygon is not None
    hull = convex_hull(loads_part(res.part_json(), source="<test witness>"))
    assert gamma_d_of(hull, res.mu, "path") == g


# ramp [0, 90 deg + atan(1/2)), increasing step [.., 180): ramps minus steps = 2 atan(1/2) exactly
BOUNDARY_INC = [("ramp", "atan2(0, 1)", "atan2(2, -1)", None), ("step", "atan2(2, -1)", "atan2(0, -1)", "atan2(2, -1)")]
BOUNDARY_DEC = [("ramp", "atan2(0, 1)", "atan2(2, -1)", None), ("step", "atan2(2, -1)", "atan2(0, -1)", "atan2(0, -1)")]


@pytest.mark.parametrize("rows,side", [(BOUNDARY_INC, "hi"), (BOUNDARY_DEC, "lo")])
def test_n5_with_equality_is_refused_and_just_inside_is_realised(rows, side):
    g = _pieces(rows)
    pj = g.to_json()["pieces"]
    assert check_conditions(g) is None                       # realisable at some mu (N1, N2, N4)
    half = Fraction(1, 2)
    lo, hi = mp_sums(pj, half)
    assert abs(hi if side == "hi" else lo) < mpmath.mpf(10) ** -45     # the boundary, to 50 digits
    bal = width_balance(*structure(g), half)
    assert (bal.hi_sign if side == "hi" else bal.lo_sign) == 0       # exactly 0: decided by the tie test
    res = realise(g, half)
    assert res.feasible is False and res.condition is Condition.N5_WIDTH_BALANCES
    assert res.pieces == (1, 3)                              # the steps: the one piece kind with that sign
    assert "exactly 0" in res.reason
    for mu in (Fraction(51, 100), Fraction(1)):              # beyond: refused
        r = realise(g, mu)
        assert r.condition is Condition.N5_WIDTH_BALANCES and "exactly" not in r.reason
    for mu in (Fraction(49, 100), Fraction(1, 5)):           # inside (slack 0.008 at 49/100): realised
        _verified(realise(g, mu), g)


def _synthetic(rng):
    """One half turn of alternating ramps and steps with random rational
    directions and step kinds, turned by 180 degrees for the other half."""
    k = rng.randint(1, 3)
    angs = set()
    while len(angs) < 2 * k:
        x, y = rng.randint(-12, 12), rng.randint(1, 12)
        angs.add(Fraction(x, y))
    # directions in (0, 180) by cotangent, sorted by angle; 0 starts the half turn
    dirs = [(1, 0)] + [(c.numerator, c.denominator) for c in sorted(angs, reverse=True)][: 2 * k - 1]
    rows = []
    fmt = lambda v: f"atan2({v[1]}, {v[0]})"  # noqa: E731
    for i in range(2 * k):
        a, b = dirs[i], dirs[i + 1] if i + 1 < 2 * k else (-1, 0)
        if i % 2 == 0:
            rows.append(("ramp", fmt(a), fmt(b), None))
        else:
            fixed = rng.choice([a, b, (a[0] * abs(b[1]) + b[0] * abs(a[1]), a[1] * abs(b[1]) + b[1] * abs(a[1]))])
            rows.append(("step", fmt(a), fmt(b), fmt(fixed)))
    return _pieces(rows)


def test_synthetic_functions_failing_only_n5_are_refused_with_the_mpmath_verdict():
    rng = random.Random(16)
    refused = accepted = boundary = 0
    for _ in range(120):
        g = _synthetic(rng)
        if check_conditions(g) is not None:                  # N1, N2 or N4 fails at every mu: not this test
            continue
        pj = g.to_json()["pieces"]
        for mu in (Fraction(1, 8), Fraction(1, 2), Fraction(1), Fraction(3)):
            bad = check_conditions(g, mu)
            if bad is not None and bad.condition is Condition.N3_SMOOTH_RAMP_WIDTH:
                continue
            lo, hi = mp_sums(pj, mu)
            eps = mpmath.mpf(10) ** -40
            if abs(lo) < eps or abs(hi) < eps:                   # a boundary hit: the exact sign must be 0
                bal = width_balance(*structure(g), mu)
                assert (bal.lo_sign if abs(lo) < eps else bal.hi_sign) == 0
                assert bad.condition is Condition.N5_WIDTH_BALANCES and "exactly 0" in bad.reason
                boundary += 1
                continue
            want_ok = lo < 0 < hi
            if want_ok:
                assert bad is None
                accepted += 1
                continue
            assert bad is not None and bad.condition is Condition.N5_WIDTH_BALANCES, (pj, mu, lo, hi)
            refused += 1
            # the named pieces are the ones whose least (largest) share is positive (negative)
            bal = width_balance(*structure(g), mu)
            half = [i for i in bad.pieces if i < len(g.pieces) // 2]
            assert half and set(half) == set(bal.culprits())
            assert ("least" in bad.reason) == (lo >= 0)
    assert refused >= 20 and accepted >= 20


@pytest.mark.parametrize("seed", [3, 4])
def test_polygons_always_meet_n5_with_the_mpmath_sums(seed):
    rng = random.Random(seed)
    for _ in range(6):
        pts = [[rng.randint(-20, 20), rng.randint(-20, 20)] for _ in range(rng.randint(3, 8))]
        try:
            hull = convex_hull(loads_part(json.dumps({"name": "r", "polygon": pts})))
        except Exception:  # collinear draws
            continue
        for mu in (Fraction(1, 10), Fraction(1, 2), Fraction(2)):
            g = gamma_d_of(hull, mu)
            if len(g.pieces) == 1:
                continue
            bal = width_balance(*structure(g), mu)
            assert bal.holds
            if all(p.start.is_rational() and (p.fixed is None or p.fixed.is_rational()) for p in g.pieces):
                lo, hi = mp_sums(g.to_json()["pieces"], mu)
                assert lo < 0 < hi
