"""The spurious-root filter of arc-arc events (pairing by ball arithmetic):
hand-made systems whose common root is genuine, complex, or off the partner
arc; and a degree-7 part whose Groebner-based filter used to run for minutes
(its F checked against the independent mpmath cross-check)."""
from __future__ import annotations

from fractions import Fraction as F
from types import SimpleNamespace

from exactgrasp.algebra import poly as P
from exactgrasp.numbers import Real
from exactgrasp.parts import branch
from support import assert_finishes

X, Y = P.BIVARIATE.gens()  # x = t, y = s


def partner(lo, hi):
    return SimpleNamespace(s_start=lo, s_end=hi)


def test_genuine_root_kept_and_off_arc_root_dropped():
    # F = s^2 - t, g = s - 2: Res_s = 4 - t, common solution (4, 2)
    Fp, g = Y ** 2 - X, Y - 2
    R = P.resultant_y(Fp, g)
    cands = [r for r in Real.roots(R)]
    assert cands == [4]
    assert branch._genuine(cands, Fp, g, partner(0, 3)) == [4]
    assert branch._genuine(cands, Fp, g, partner(F(5, 2), 3)) == []   # s = 2 is off [5/2, 3]
    assert branch._genuine(cands, Fp, g, partner(-3, 0)) == []        # the other root s = -2 is not common


def test_complex_common_root_dropped():
    # F = s^2 + t, g = s^2 + 1: Res_s = (1 - t)^2, common roots s = +-i at t = 1
    Fp, g = Y ** 2 + X, Y ** 2 + 1
    assert branch._genuine([Real(1)], Fp, g, partner(-10, 10)) == []


def test_algebraic_candidate_genuine():
    # F = s^2 - 2 t, g = s - t: common solutions t = 0 and t = 2 (s = t); plus
    # an algebraic candidate t = sqrt(2) that is no common root (kept only if doubtful)
    Fp, g = Y ** 2 - 2 * X, Y - X
    r2 = Real.sqrt(2)
    out = branch._genuine([Real(2), r2], Fp, g, partner(-5, 5))
    assert out[0] == 2 and len(out) == 1


def test_degree_seven_polynomial_part_is_fast():
    """Two polynomial arcs of degree 7 (y = 1 - t^2 - t^7/49 over y = -(1 - t^2)/2
    + t^7/147): the Groebner basis of the old filter ran for minutes."""
    script = """
from fractions import Fraction as F
from exactgrasp import PartSpec, RationalArc, grasp_function, convex_hull
from exactgrasp.mechanics.friction import frictional_orientations
from exactgrasp.mechanics.crosscheck import crosscheck_frictional
up = [F(1), 0, F(-1), 0, 0, 0, 0, F(-1, 49)]
lo = [F(-1, 2), 0, F(1, 2), 0, 0, 0, 0, F(1, 147)]
spec = PartSpec("deg7", curves=(RationalArc.from_fractions([0, 1], [1], up, [1], -1, 1),
                                RationalArc.from_fractions([0, 1], [1], lo, [1], -1, 1)))
print("ready", flush=True)
h = convex_hull(spec)
grasp_function(h)
Fs = frictional_orientations(h, F(1, 4))
rep = crosscheck_frictional(h, Fs, F(1, 4), digits=30)
assert rep.ok and rep.n_samples > 10, rep
"""
    assert_finishes(script, 30, "grasp and frictional on a degree-7 part")
