"""exactgrasp.closedforms: closed forms derived by the library's own formulas,
checked exactly against the exact library at rational instances."""
from __future__ import annotations

import random
import time
from fractions import Fraction

import pytest
import sympy as sp

from exactgrasp import convex_hull, theorem3_bounds
from exactgrasp.closedforms import FAMILIES, ClosedFormError, derive
from exactgrasp.errors import UnsupportedError
from exactgrasp.mechanics.bounds import mu_disk
from exactgrasp.parts.loader import part_from_dict

SEED = 20240611


def _rng(salt=0):
    """One seeded generator per test, so a failure replays."""
    return random.Random(SEED + salt)


def _rat(r, lo=1, hi=9, dens=(1, 2, 3, 4, 5, 7)):
    return Fraction(r.randint(lo * 7, hi * 7), r.choice(dens))


def _sym(q):
    return sp.Rational(q.numerator, q.denominator)


def _hull(d):
    return convex_hull(part_from_dict(dict(d, name="t")))


_CACHE = {}


def _derived(family):
    if family not in _CACHE:
        t0 = time.process_time()  # CPU time: robust to a loaded machine
        _CACHE[family] = derive(family)
        _CACHE[family + ":time"] = time.process_time() - t0
    return _CACHE[family]


# ------------------------------------------------------------------ the API

def test_families_and_result_keys():
    assert FAMILIES == ("ellipse", "rectangle", "sector")
    for fam in FAMILIES:
        r = _derived(fam)
        assert r["family"] == fam
        for key in ("parameters", "assumptions", "derivation", "condition", "threshold", "checked", "_expr"):
            assert key in r, (fam, key)
        assert isinstance(r["derivation"], list) and all(isinstance(x, str) for x in r["derivation"])
        assert r["checked"] and all(c["equal"] for c in r["checked"])
        # everything but _expr is plain data
        import json
        json.dumps({k: v for k, v in r.items() if k != "_expr"})


def test_bad_arguments():
    with pytest.raises(ValueError, match="ellipse, rectangle, sector"):
        derive("disk")
    with pytest.raises(ValueError, match="valid: check"):
        derive("ellipse", bogus=1)


def test_degenerate_and_unsupported_samples():
    with pytest.raises(ClosedFormError, match="degenerate sample"):
        derive("rectangle", samples=((1, 1),), check=False)
    with pytest.raises(UnsupportedError):  # the library splits the arc at T = 1/2
        derive("sector", samples=("1/2",), check=False)


def test_total_time_under_20_seconds():
    for fam in FAMILIES:
        _derived(fam)
    total = sum(_CACHE[f + ":time"] for f in FAMILIES)
    assert total < 20, total


# ------------------------------------------------------------------ ellipse

def test_ellipse_threshold_is_computed_form():
    r = _derived("ellipse")
    a, b, mu, _t, _s = r["_expr"]["symbols"]
    thr = r["_expr"]["mu_disk"]
    assert sp.simplify(thr - (a ** 2 - b ** 2) / (2 * a * b)) == 0
    assert r["threshold"] == "mu_disk = (a**2 - b**2)/(2*a*b)"


def test_ellipse_inequality_form_matches_paper():
    r = _derived("ellipse")
    a, b, mu, _t, _s = r["_expr"]["symbols"]
    cond = r["_expr"]["condition"]
    assert isinstance(cond, sp.StrictLessThan) and cond.rhs == 1
    assert sp.simplify(cond.lhs - sp.Abs(2 * mu * a * b / (a ** 2 - b ** 2))) == 0
    # and it is the threshold condition: mu < mu_disk  <=>  lhs < 1 (for a > b > 0, mu >= 0)
    assert sp.simplify(r["_expr"]["ratio"] * r["_expr"]["mu_disk"] - mu) == 0


def test_ellipse_derivation_states_what_was_dropped():
    text = "\n".join(_derived("ellipse")["derivation"])
    assert "branch factor F = -s + t" in text
    assert "W's complex zeros" in text
    assert "dropped: mu >= 0" in text
    assert "-1 + sqrt(2)" in text  # the double root at the threshold is real and on the arc


@pytest.mark.parametrize("ab,want", [((3, 2), Fraction(5, 12)), ((5, 3), Fraction(8, 15)), ((2, 1), Fraction(3, 4))])
def test_ellipse_known_instances(ab, want):
    r = _derived("ellipse")
    a, b = r["_expr"]["symbols"][:2]
    thr = r["_expr"]["mu_disk"].subs({a: ab[0], b: ab[1]})
    assert thr == _sym(want)
    assert mu_disk(_hull({"ellipse": {"a": ab[0], "b": ab[1]}})) == want


def test_ellipse_random_instances_agree_exactly_with_library():
    r = _derived("ellipse")
    a, b = r["_expr"]["symbols"][:2]
    rng = _rng(1)
    done = 0
    while done < 3:
        av, bv = _rat(rng), _rat(rng)
        if av == bv:
            continue
        if av < bv:
            av, bv = bv, av
        lib = mu_disk(_hull({"ellipse": {"a": str(av), "b": str(bv)}}))
        assert Fraction(lib) == Fraction(str(r["_expr"]["mu_disk"].subs({a: _sym(av), b: _sym(bv)}))), (av, bv)
        done += 1


def test_ellipse_swapped_axes_by_symmetry():
    # b > a: the ellipse turned by 90 degrees; mu_disk = |a^2 - b^2| / (2ab)
    r = _derived("ellipse")
    a, b = r["_expr"]["symbols"][:2]
    lib = mu_disk(_hull({"ellipse": {"a": 2, "b": 5}}))
    assert Fraction(lib) == Fraction(str(r["_expr"]["mu_disk"].subs({a: 5, b: 2})))


def test_ellipse_f_boundary_polynomial():
    r = _derived("ellipse")
    a, b, mu, _t, _s = r["_expr"]["symbols"]
    u = r["_expr"]["u"]
    Q = r["_expr"]["F_boundary"]
    assert sp.expand(Q - (a ** 2 * mu * u ** 2 - (a ** 2 - b ** 2) * u + b ** 2 * mu)) == 0


# ---------------------------------------------------------------- rectangle

def test_rectangle_closed_forms():
    r = _derived("rectangle")
    w, h = r["_expr"]["symbols"]
    first = r["_expr"]["cases"][0]
    assert sp.simplify(first["mu1"] - h / w) == 0
    assert sp.simplify(first["mu_disk"] - w / h) == 0
    assert first["mu2"] is None
    assert r["cases"][0]["region"] == "w > h > 0"
    assert r["cases"][1]["region"] == "h > w > 0"
    assert r["_expr"]["mu1"] == sp.Min(w / h, h / w)
    assert r["_expr"]["mu_disk"] == sp.Max(w / h, h / w)


def test_rectangle_random_instances_agree_exactly_with_theorem3_bounds():
    r = _derived("rectangle")
    w, h = r["_expr"]["symbols"]
    rng = _rng(2)
    cases = [(Fraction(2), Fraction(1)), (Fraction(1), Fraction(1))]
    while len(cases) < 6:
        wv, hv = _rat(rng), _rat(rng)
        if wv != hv:
            cases.append((wv, hv))
    for wv, hv in cases:
        lib = theorem3_bounds(_hull({"rectangle": {"w": str(wv), "h": str(hv)}}))
        subs = {w: _sym(wv), h: _sym(hv)}
        assert Fraction(lib.mu1) == Fraction(str(r["_expr"]["mu1"].subs(subs))), (wv, hv)
        assert Fraction(lib.mu_disk) == Fraction(str(r["_expr"]["mu_disk"].subs(subs))), (wv, hv)


def test_rectangle_2x1_builtin():
    from exactgrasp.parts.builtin import load_builtin
    lib = theorem3_bounds(convex_hull(load_builtin("rectangle-2x1")))
    r = _derived("rectangle")
    w, h = r["_expr"]["symbols"]
    assert lib.mu_disk == 2 == r["_expr"]["mu_disk"].subs({w: 2, h: 1})
    assert lib.mu1 == Fraction(1, 2) == r["_expr"]["mu1"].subs({w: 2, h: 1})


# ------------------------------------------------------------------- sector

def test_sector_mu1_closed_form_and_regions():
    r = _derived("sector")
    (T,) = r["_expr"]["symbols"]
    (reg1, b1), (reg2, b2) = r["_expr"]["cases"]
    assert reg1 == sp.Interval.open(0, 2 - sp.sqrt(3))
    assert reg2 == sp.Interval.open(2 - sp.sqrt(3), sp.sqrt(2) - 1)
    beta = 2 * sp.atan(T)
    assert sp.simplify(b1["mu1"] - sp.expand_trig(sp.tan(beta))) == 0
    assert sp.simplify(b2["mu1"] - sp.expand_trig(1 / sp.tan(2 * beta))) == 0
    assert b1["mu1"].subs(T, sp.Rational(3, 17)) == sp.Rational(51, 140)  # pie-40


def test_sector_random_instances_agree_exactly_with_library():
    r = _derived("sector")
    (T,) = r["_expr"]["symbols"]
    rng = _rng(3)
    ts = []
    for reg, _b in r["_expr"]["cases"]:
        lo, hi = float(reg.inf), float(reg.sup)
        while True:
            q = Fraction(rng.randint(1, 199), 200)
            if lo < q < hi:
                ts.append(q)
                break
    for tq in ts:
        lib = theorem3_bounds(_hull({"sector": {"r": 1, "t": str(tq)}}))
        (bnd,) = [b for reg, b in r["_expr"]["cases"] if _sym(tq) in reg]
        for name in ("mu1", "mu2", "mu_disk"):
            assert Fraction(getattr(lib, name)) == Fraction(str(bnd[name].subs(T, _sym(tq)))), (tq, name)
