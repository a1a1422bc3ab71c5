"""Resultant and Groebner elimination give identical exact answers
(STYLE.md item 10: one test suite on every implementation).

For arc pairs of the paper's Lemma 1 systems (the branch factor of the
parallel-tangent equation (2) with d', d, and the friction boundaries
b d' -+ a d), the real roots of Res_s(F, g) and of the Groebner eliminant are
compared EXACTLY (as real algebraic numbers), and the Groebner basis's shape
form gives the paired s by exact back-substitution, checked by an exact zero
test of F(t, s).
"""
from fractions import Fraction as Fr

import pytest

from exactgrasp.algebra import poly as P
from exactgrasp.numbers import Real, poly_sign_at
from exactgrasp.parts import branch
from exactgrasp.parts.arcs import ArcGeom
from exactgrasp.parts.model import RationalArc

W = [1, 0, 1]


def ellipse_arc(a, b, sx=1, sy=1, shift=(0, 0)):
    """A quarter of the ellipse (x/a)^2 + (y/b)^2 = 1, mirrored by (sx, sy), shifted."""
    x0, y0 = Fr(shift[0]), Fr(shift[1])
    xn = [sx * a + x0, 0, -sx * a + x0]
    yn = [y0, 2 * sy * b, y0]
    return RationalArc.from_fractions(xn, W, yn, W, 0, 1)


PAIRS = [
    (ellipse_arc(3, 2), ellipse_arc(3, 2, -1, -1)),                     # the paper's ellipse, antipodal arcs
    (ellipse_arc(3, 2), ellipse_arc(1, 1, -1, -1)),                     # ellipse vs circle
    (ellipse_arc(5, 2), ellipse_arc(2, 3, -1, -1, shift=(1, Fr(1, 2)))),  # shifted, different shapes
    (RationalArc.from_fractions([0, 3, 0, -1], [1], [0, 0, 3, -1], [1], 0, 1), ellipse_arc(2, 1, -1, -1)),  # cubic
]
KINDS = ["dprime", "support", ("comb", 4, -1), ("comb", 4, 1), ("comb", 12, -5)]


def real_roots(f):
    return [] if f.is_zero() or f.degree() <= 0 else Real.roots(f)


def leading_in_s(h):
    """The leading coefficient of h in s (= y), as a polynomial in t."""
    d = h.to_dict()
    top = P.degree_y(h)
    deg = max(i for i, j in d if j == top)
    return P.fmpz_poly([int(d.get((i, top), 0)) for i in range(deg + 1)])


def substituted(poly, h1, h0):
    """h1(t)^d poly(t, -h0(t)/h1(t)) as a polynomial in t (d = deg_s poly):
    it vanishes at t exactly when poly(t, s) = 0 at the back-substituted s."""
    d = P.degree_y(poly)
    acc = P.fmpz_poly([])
    for (i, j), c in poly.to_dict().items():
        acc += int(c) * P.fmpz_poly([0] * int(i) + [1]) * (-h0) ** int(j) * h1 ** (d - int(j))
    return acc


@pytest.mark.parametrize("pair", range(len(PAIRS)))
@pytest.mark.parametrize("kind", KINDS, ids=str)
def test_resultant_and_groebner_agree(pair, kind):
    A = ArcGeom(PAIRS[pair][0], Fr(0), Fr(1), 1)
    B = ArcGeom(PAIRS[pair][1], Fr(0), Fr(1), 1)
    ka, kb = branch._key(A), branch._key(B)
    _par, facs, _tan, _sup, _dpr = branch._pair_system(ka, kb)
    g = branch._arc_system(ka, kb, kind)[1]
    checked = 0
    for F in facs:
        if (g % F).is_zero():
            continue
        R = P.resultant_y(F, g)
        G, back = P.groebner_eliminant(F, g)
        rr, rg = real_roots(R), real_roots(G)
        # every Groebner root is a resultant root ...
        assert all(any(x == y for y in rr) for x in rg)
        # ... and a resultant root that is not one is where both leading
        # coefficients in s vanish (no common finite solution there)
        for x in rr:
            if not any(x == y for y in rg):
                assert poly_sign_at(leading_in_s(F), x) == 0 and poly_sign_at(leading_in_s(g), x) == 0
        # shape position: exact back-substitution s = -h0(t)/h1(t)
        if back is not None:
            h1, h0 = back
            for t in rg:
                if poly_sign_at(h1, t) == 0:
                    continue
                assert poly_sign_at(substituted(F, h1, h0), t) == 0
                assert poly_sign_at(substituted(g, h1, h0), t) == 0
                checked += 1
    assert checked > 0 or not any(real_roots(P.resultant_y(F, g)) for F in facs if not (g % F).is_zero())
