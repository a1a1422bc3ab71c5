"""Theorem 3 bounds and the critical friction of Figure 13 (paper section 3.3).

alpha1 = min fixed-point offset min(b - a, c - b) over the steps [a, c) -> b,
alpha2 = max step measure c - a (exactgrasp's reading, see bounds.py),
mu_i = tan(alpha_i); the critical friction is the threshold below which no
fixed point is frictional, in the "closure" reading (b in cl F: one side is
enough, the paper's Figure 13) or the "interior" reading (b in F: both sides).
For a polygon the value at a fixed point b is the ratio |D|/d = tan(phi) of
the contact pair on each side of b (phi = angle between that pair's segment
and the jaw normal), taking the min (closure) or max (interior) of the two.
"""
from __future__ import annotations

from fractions import Fraction as Fr

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from exactgrasp import Orientation, PartSpec, convex_hull, grasp_function
from exactgrasp.mechanics import frictional_orientations
from exactgrasp.mechanics.bounds import critical_friction, fixed_points_frictional, theorem3_bounds
from exactgrasp.numbers import HALF_PI
from exactgrasp.parts.builtin import load_builtin

SETTINGS = settings(max_examples=15, deadline=None, derandomize=True, database=None,
                    suppress_health_check=[HealthCheck.too_slow])


def hull_of(name):
    return convex_hull(load_builtin(name))


def rect(w, h):
    return convex_hull(PartSpec("rect", points=((0, 0), (w, 0), (w, h), (0, h))))


# ------------------------------------------------------------ rectangle-2x1

def test_rectangle_2x1_theorem3():
    # steps [c4, c1) -> 0, [c1, c2) -> 90, ... with c1 = atan2(2, 1) = 63.43:
    # the 90 step has offsets 90 - c1 = atan(1/2) on both sides (the smallest),
    # the 0 step has measure 2 atan 2 = 126.87 > 90 deg (the largest)
    h = hull_of("rectangle-2x1")
    B = theorem3_bounds(h)
    assert B.alpha1 == Orientation(2, 1)              # atan(1/2)
    assert B.mu1 == Fr(1, 2)
    assert B.alpha2 == Orientation(-3, 4)             # 2 atan 2 = atan2(4, -3), 126.87 deg
    assert HALF_PI < B.alpha2
    assert B.mu2 is None                              # alpha2 >= 90 deg: no upper bound
    assert B.mu_critical == B.mu_critical_interior == Fr(1, 2)
    assert B.mu_disk == Fr(2)                         # the long edge flush: pairs at atan 2


def test_rectangle_figure_11_fixed_points_undisturbed():
    # mu = 0.24 (alpha = 13.5 deg): F is four arcs of half-width alpha around
    # the step ends, 26.57 deg away from the nearest fixed point
    h = hull_of("rectangle-2x1")
    for reading in ("closure", "interior"):
        assert fixed_points_frictional(h, Fr("0.24"), reading=reading) == []


@SETTINGS
@given(w=st.fractions(Fr(1, 4), 8, max_denominator=8), h=st.fractions(Fr(1, 4), 8, max_denominator=8))
def test_w_by_h_rectangles(w, h):
    # fixed points at the flush edges (0, 90, ...), step ends at the vertical
    # diagonals atan2(w, h) + k 90: offsets atan(w/h) and atan(h/w)
    R = rect(w, h)
    B = theorem3_bounds(R)
    assert B.mu1 == min(w / h, h / w)
    assert B.mu2 is None                              # the larger step spans 2 atan(max) >= 90
    # no kink inside a half-step: Figure 13's identity holds for rectangles
    assert B.mu_critical == B.mu1
    assert B.mu_critical_interior == B.mu1            # both sides of each fixed point are alike
    assert B.mu_disk == max(w / h, h / w)


# ------------------------------------------------------------ ellipse

def test_ellipse_3x2_mu_disk():
    # |d'|/d = 5|t| / (9 t^2 + 4), t = tan theta: maximum 5/12 at |t| = 2/3
    # (= (a^2 - b^2) / (2ab), the paper's Figure 8 condition |2 mu ab/(a^2-b^2)| < 1)
    B = theorem3_bounds(hull_of("ellipse-3x2"))
    assert B.mu_disk == Fr(5, 12)
    # the fixed points 0 and 180 are smooth (d' = 0 inside an arc contact):
    # frictional for every mu > 0
    assert B.mu_critical == 0 and B.mu_critical_interior == 0


# ------------------------------------------------------------ triangle

def test_triangle_critical_friction_by_hand():
    # Vertices A = (0,0), B = (4,0), C = (3/2, 3), area 6; all angles acute, so
    # each edge flush with a jaw is a fixed point (the opposite vertex v
    # projects inside it) and no other edge is ever flush (no kink).  On either
    # side of the fixed point of edge e the contact pair is v with one end u of
    # e, at angle phi from the jaw normal with
    #     tan(phi) = |(v - u) . e| / (|e| dist(v, e)) = |(v - u) . e| / (2 area) = |(v - u) . e| / 12:
    #   e = AB = (4, 0),       v = C:  (C - A).e = 6      -> 1/2,  (C - B).e = -10    -> 5/6
    #   e = BC = (-5/2, 3),    v = A:  (A - B).e = 10     -> 5/6,  (A - C).e = -21/4  -> 7/16
    #   e = CA = (-3/2, -3),   v = B:  (B - C).e = 21/4   -> 7/16, (B - A).e = -6     -> 1/2
    # closure reading, min per fixed point: 1/2, 7/16, 7/16 -> mu_critical = 7/16;
    # interior reading, max per fixed point: 5/6, 5/6, 1/2 -> mu_critical_interior = 1/2.
    # With no kink each phi is also the distance from the fixed point to the
    # step end on that side (the pair turns vertical there), so alpha1 is the
    # smallest phi and mu1 = 7/16.  (Each fixed point occurs twice: e on the
    # upper jaw and on the lower one.)
    h = hull_of("triangle")
    g = grasp_function(h)
    B = theorem3_bounds(h, g)
    assert B.mu_critical == B.mu1 == Fr(7, 16)
    assert B.mu_critical_interior == Fr(1, 2)
    _, per = critical_friction(h, g, reading="closure")
    assert sorted(v for _, v in per) == sorted([Fr(1, 2), Fr(7, 16), Fr(7, 16)] * 2)
    _, per = critical_friction(h, g, reading="interior")
    assert sorted(v for _, v in per) == sorted([Fr(5, 6), Fr(5, 6), Fr(1, 2)] * 2)
    # the largest step has offsets atan(5/6) and atan(1/2): tan(sum) = (4/3)/(7/12) = 16/7
    assert B.mu2 == Fr(16, 7)
    assert B.mu_disk == Fr(5, 6)


# ------------------------------------------------------------ critical friction

@pytest.mark.parametrize("name", ["rectangle-2x1", "triangle", "square", "pie-40"])
def test_critical_friction_thresholds(name):
    # (critical_friction's docstring used to say "iff mu <= mu_crit" for both
    # readings; corrected in 3176b3e after this test.)
    # closure reading: no fixed point in cl(F) exactly for mu < mu_crit (the
    # set of such mu is open: at mu_crit the side pair is at angle alpha, the
    # boundary of F, so b is in cl(F)).  Interior reading: b not in F exactly
    # for mu <= mu_crit_interior.
    h = hull_of(name)
    B = theorem3_bounds(h)
    mc, mi = B.mu_critical, B.mu_critical_interior
    eps = Fr(1, 10 ** 6)
    assert fixed_points_frictional(h, mc - eps, reading="closure") == []
    assert fixed_points_frictional(h, mc, reading="closure") != []
    assert fixed_points_frictional(h, mi, reading="interior") == []
    assert fixed_points_frictional(h, mi + eps, reading="interior") != []


def test_alpha_at_least_alpha2_makes_F_full_on_builtin_polygons():
    # Theorem 3 (2)'s proof: alpha >= alpha2 implies F = S^1 (with alpha2 the
    # step measure c - a: every configuration in a step is within (c - a)/2 of
    # vertical)
    for name in ("triangle", "hexagon"):
        h = hull_of(name)
        B = theorem3_bounds(h)
        assert B.mu2 is not None
        mu2 = B.mu2 if isinstance(B.mu2, Fr) else Fr(int(float(B.mu2) * 10 ** 9) + 1, 10 ** 9)
        assert frictional_orientations(h, mu2).full
