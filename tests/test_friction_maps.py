"""Grasp maps under friction (paper sections 1.3, 2 (Theorem 1), 3.3; docs/conventions.md).

Deterministic: "path" (the part wedges where its rotation toward Gamma(theta)
first meets F) and "literal" (the paper's proof of Theorem 1: Gamma_d = id on
F, Gamma off F).  Non-deterministic: "wedge" and "interval" readings with
Gamma_1 = max and Gamma_2 = min of the outcome set (Figure 12).

Words used below: on a step [a, c) of Gamma with fixed point b, the *up* part
[a, b) moves counter-clockwise to b, the *down* part (b, c) clockwise to b;
"unwrapped" comparisons measure angles along that motion, from theta (up) or
from b (down), so they never wrap around the circle.
"""
from __future__ import annotations

import math
from fractions import Fraction as Fr

import pytest

from support import assert_finishes
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from exactgrasp import DegeneratePartError, Orientation, PartSpec, convex_hull, grasp_function
from exactgrasp.mechanics import frictional_orientations
from exactgrasp.mechanics.friction_maps import NondeterministicMap, deterministic_map
from exactgrasp.mechanics.steps import RAMP, STEP, StepRampFunction
from exactgrasp.numbers import HALF_PI, PI, ZERO, Interval
from exactgrasp.numbers.orientation import ccw_between
from exactgrasp.parts.builtin import load_builtin

SETTINGS = settings(max_examples=40, deadline=None, derandomize=True, database=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])

_CACHE = {}


def part(name):
    """(hull, Gamma) of a built-in part, cached."""
    if name not in _CACHE:
        h = convex_hull(load_builtin(name))
        _CACHE[name] = (h, grasp_function(h))
    return _CACHE[name]


def polygon(*pts):
    h = convex_hull(PartSpec("p", points=tuple(pts)))
    return h, grasp_function(h)


def O(x, y):
    return Orientation(x, y)


def le(x, y):
    return not y < x


def off(base, v):
    """Counter-clockwise angle from base to v, in [0, 2 pi) (ZERO when equal)."""
    return ZERO if v == base else v - base


def in_closure(s, e, v):
    """v in the closure of the ccw arc [s, e)."""
    return ccw_between(s, v, e) or v == e


def step_misses_fixed_point(g: StepRampFunction):
    """Steps [s, e) -> v whose value v is not in the closure of [s, e)."""
    return [p for p in g.pieces if p.kind == STEP and not in_closure(p.start, p.end, p.fixed)]


def assert_valid(g: StepRampFunction):
    assert isinstance(g, StepRampFunction)
    ps = g.pieces
    if len(ps) == 1:
        assert ps[0].full
        return
    for p, q in zip(ps, ps[1:] + ps[:1]):
        assert p.end == q.start
    assert math.isclose(sum(p.measure_degrees() for p in ps), 360.0, abs_tol=1e-6)


def between(a, b):
    """An exact orientation strictly inside the ccw arc (a, b), a != b."""
    fa = a.radians()
    span = (b - a).radians()
    m = fa + span / 2
    c = O(round(math.cos(m) * 2 ** 24), round(math.sin(m) * 2 ** 24))
    if ccw_between(a, c, b) and not c == a:
        return c
    return Interval(a, b).midpoint()


def samples(F, *maps):
    """Every breakpoint of the maps and of F, and a point inside each gap
    between consecutive breakpoints (exact orientations)."""
    pts = []
    for g in maps:
        pts += [p.start for p in g.pieces]
        pts += [p.fixed for p in g.pieces if p.fixed is not None]
    for a, b in F.intervals:
        pts += [a, b]
    uniq = []
    for p in sorted(pts):
        if not uniq or not uniq[-1] == p:
            uniq.append(p)
    if uniq and uniq[0] == uniq[-1] and len(uniq) > 1:
        uniq.pop()
    out = list(uniq)
    if len(uniq) == 1:
        out.append(uniq[0].plus_pi())
    for i, a in enumerate(uniq):
        b = uniq[(i + 1) % len(uniq)]
        if not a == b:
            out.append(between(a, b))
    return out, uniq


def motion(g, theta):
    """("ramp"|"fixed"|"up"|"down", b) for theta under Gamma."""
    p = g.piece_at(theta)
    if p.kind == RAMP:
        return "ramp", theta
    b = p.fixed
    if theta == b:
        return "fixed", b
    up = (not b == p.start) and ccw_between(p.start, theta, b)
    return ("up" if up else "down"), b


BUILTINS = ["rectangle-2x1", "triangle", "square", "hexagon", "ellipse-3x2", "pie-40", "stadium", "disk"]
MUS = [Fr(1, 10), Fr(6, 25), Fr(1, 4), Fr(5, 12), Fr(1, 2), Fr(1), Fr(3)]


# ------------------------------------------------------------ deterministic

def mus_for(name):
    # the hexagon's sqrt(3) coordinates make every comparison algebraic: fewer mu
    return [Fr(1, 4), Fr(1)] if name == "hexagon" else MUS


@pytest.mark.parametrize("name", BUILTINS)
def test_deterministic_maps_are_valid_step_ramp_functions(name):
    h, g = part(name)
    for mu in mus_for(name):
        F = frictional_orientations(h, mu)
        for reading in ("path", "literal"):
            assert_valid(deterministic_map(g, F, reading))


@pytest.mark.parametrize("name", BUILTINS)
def test_path_steps_contain_their_fixed_point(name):
    h, g = part(name)
    for mu in mus_for(name):
        gd = deterministic_map(g, frictional_orientations(h, mu), "path")
        assert step_misses_fixed_point(gd) == [], (name, mu, gd)


def test_literal_step_misses_its_fixed_point_on_ellipse():
    # ellipse-3x2, mu = 1/4: F = {|tan| < 2/9} u {|tan| > 2} (test_friction.py).
    # Gamma has the step [270, 90) -> 0; its down part (0, 90) minus F is
    # [atan(2/9), atan 2) = [12.53.., 63.43..).  The literal map sends it to
    # Gamma = 0, but 0 lies inside the frictional ramp (-atan(2/9), atan(2/9)):
    # the step does not contain its fixed point, and 0 is not where anything
    # starting in that step can end (wedging happens at atan(2/9) first).
    h, g = part("ellipse-3x2")
    F = frictional_orientations(h, Fr(1, 4))
    lit = deterministic_map(g, F, "literal")
    path = deterministic_map(g, F, "path")
    s, e = O(9, 2), O(1, 2)                         # atan(2/9), atan(2)
    p = lit.piece_at(O(3, 1))                       # 18.4 deg, inside [s, e)
    assert (p.kind, p.start == s, p.end == e, p.fixed == ZERO) == (STEP, True, True, True)
    assert F.contains(ZERO) and lit(ZERO) == ZERO and lit.piece_at(ZERO).kind == RAMP
    assert not in_closure(p.start, p.end, p.fixed)
    bad = step_misses_fixed_point(lit)
    assert len(bad) == 4                            # all four steps, by symmetry
    # the path reading wedges at the first frictional orientation instead
    q = path.piece_at(O(3, 1))
    assert (q.kind, q.start == s, q.end == e, q.fixed == s) == (STEP, True, True, True)
    assert step_misses_fixed_point(path) == []


@pytest.mark.parametrize("name, mu", [("rectangle-2x1", Fr(6, 25)), ("pie-40", Fr(1, 4)), ("stadium", Fr(1, 4)),
                                      ("triangle", Fr(1, 4)), ("square", Fr(1, 2))])
def test_path_equals_literal(name, mu):
    # every F interval here surrounds a step end point and no fixed point is in cl(F)
    h, g = part(name)
    F = frictional_orientations(h, mu)
    assert deterministic_map(g, F, "path") == deterministic_map(g, F, "literal")


def test_rectangle_deterministic_by_hand():
    # F = (c - alpha, c + alpha) around the step ends c (test_friction.py);
    # no fixed point is near, so both readings are: ramps on F, steps between
    # them to the fixed point in the middle
    h, g = part("rectangle-2x1")
    mu = Fr(6, 25)
    a = Orientation.atan(mu)
    C = [O(1, 2), O(-1, 2), O(-1, -2), O(1, -2)]
    B = [HALF_PI, PI, -HALF_PI, ZERO]
    gd = deterministic_map(g, frictional_orientations(h, mu), "path")
    expect = []
    for k in range(4):
        expect.append((RAMP, C[k] - a, C[k] + a, None))
        expect.append((STEP, C[k] + a, C[(k + 1) % 4] - a, B[k]))
    got = [(p.kind, p.start, p.end, p.fixed) for p in gd.pieces]
    assert len(got) == 8
    for e in expect:
        assert any(e[0] == x[0] and e[1] == x[1] and e[2] == x[2] and (e[3] is None) == (x[3] is None)
                   and (e[3] is None or e[3] == x[3]) for x in got), e


# The paper's Theorem 1 proof (literal) and the path reading coincide exactly
# when no wedging can happen *on the way* to Gamma(theta).  Claim stated on
# the brief: "path == literal whenever no fixed point lies in the closure of
# F".  It is false: an F interval can sit in the middle of a half-step, away
# from fixed points and step ends (paper-claims counterexample (a)).  The
# smallest counterexample (3 vertices; every lattice triangle in [0,1]^2 is
# this one up to symmetry) is the right isosceles triangle at any 0 < mu < 1:

RIGHT = ((0, 0), (1, 0), (0, 1))


def test_path_vs_literal_counterexample_right_triangle():
    # O=(0,0), A=(1,0), B=(0,1).  Contact pairs (upper, lower): (B,O) on (0,45),
    # (A,O) on (45,90), (A,B) on (90,180), then the same swapped.  Fixed points
    # 45, 225 (hypotenuse flush), step ends 135, 315 (hypotenuse vertical):
    # Gamma = [135,315) -> 225, [315,135) -> 45.  B - O = (0,1) is vertical at
    # 0, so F contains (0, alpha) although 0 is neither a fixed point nor a
    # step end (the leg OA is flush there; B projects onto its end O).
    h, g = polygon(*RIGHT)
    mu = Fr(1, 2)
    a = Orientation.atan(mu)                        # Orientation(2, 1)
    F = frictional_orientations(h, mu)
    assert [str(p.fixed) for p in g.pieces] == ["atan2(-1, -1)", "atan2(1, 1)"]
    assert not any(F.closure_contains(b) for b in g.fixed_points())
    assert any(x == ZERO and y == a for x, y in F.intervals)
    path, lit = deterministic_map(g, F, "path"), deterministic_map(g, F, "literal")
    assert path != lit
    # theta = 350 deg is off F, on the up part of [315, 135) -> 45; rotating
    # up it meets F at 0 and wedges there; the literal formula says 45
    theta = O(round(math.cos(math.radians(350)) * 1000), round(math.sin(math.radians(350)) * 1000))
    assert not F.contains(theta)
    assert path(theta) == ZERO and lit(theta) == O(1, 1)
    # theta = 100 deg: down part of the same step, F = (90 - alpha, 90) is on the way
    theta = O(-1, 6)
    assert not F.contains(theta) and path(theta) == HALF_PI and lit(theta) == O(1, 1)


def test_path_vs_literal_counterexample_generic_triangle():
    # no right angle: P=(0,0), Q=(1,2), R=(0,1) (obtuse at R), mu = 3/2.
    # At 90 deg the edge PR is flush below, Q above; for theta just above 90
    # the pair is (Q, R) with Q - R = (1, 1): angle 45 deg, ratio 1 < 3/2, so
    # F contains (90, 45 + alpha) = (90, atan2(5, -1)) (Orientation(1,1) +
    # Orientation(2,3) = (-1, 5)); just below 90 the pair (Q, P) has ratio 2,
    # so 90 is not in F.  Fixed points (PQ flush) at atan2(2,-1) + k pi have
    # side ratios 2 and 3 > 3/2: not in cl(F).
    h, g = polygon((0, 0), (1, 2), (0, 1))
    mu = Fr(3, 2)
    F = frictional_orientations(h, mu)
    assert not any(F.closure_contains(b) for b in g.fixed_points())
    assert any(x == HALF_PI and y == O(-1, 5) for x, y in F.intervals)
    path, lit = deterministic_map(g, F, "path"), deterministic_map(g, F, "literal")
    assert path != lit
    # Gamma: [atan2(1,2), atan2(-1,-2)) -> atan2(2,-1) (116.57 deg), F around the
    # step end 26.57 ends at atan2(8, 1) (82.87).  theta = atan 11 (84.8) is off
    # F on the up part: it meets F at 90 (path), the literal formula says 116.57
    theta = O(1, 11)
    assert not F.contains(theta) and motion(g, theta) == ("up", O(-1, 2))
    assert path(theta) == HALF_PI and lit(theta) == O(-1, 2)
    # down part: F also holds (180 - alpha, 135) = (atan2(3,-2), atan2(1,-1));
    # theta = atan2(4, -5) (141.3) is off F and meets it at 135 on its way down
    theta = O(-5, 4)
    assert not F.contains(theta) and motion(g, theta) == ("down", O(-1, 2))
    assert any(x == O(-2, 3) and y == O(-1, 1) for x, y in F.intervals)
    assert path(theta) == O(-1, 1) and lit(theta) == O(-1, 2)


def _f_meets_open_arc(F, p, q):
    """Does the open F meet the open ccw arc (p, q)?"""
    if F.full:
        return True
    for r, s in F.intervals:
        if ccw_between(p, r, q) or (ccw_between(r, p, s) and not p == r):
            return True
    return False


def _every_interval_near_step_boundary(g, F):
    marks = [p.start for p in g.pieces] + list(g.fixed_points())
    return all(any(in_closure(a, b, m) for m in marks) for a, b in F.intervals)


coord = st.integers(0, 6)
mu_st = st.sampled_from([Fr(1, 10), Fr(1, 5), Fr(1, 4), Fr(1, 3), Fr(1, 2), Fr(2, 3), Fr(1), Fr(3, 2), Fr(2)])


def random_polygon(pts):
    try:
        h = convex_hull(PartSpec("random", points=tuple(pts)))
    except DegeneratePartError:
        assume(False)
    return h, grasp_function(h)


@SETTINGS
@given(pts=st.lists(st.tuples(coord, coord), min_size=3, max_size=6, unique=True), mu=mu_st)
def test_path_literal_characterisation_random_polygons(pts, mu):
    """Corrected claim: if no fixed point is in cl(F) and every F interval has a
    step boundary in its closure, path == literal.  Pointwise, always:
    path(theta) != literal(theta) iff theta is off F and F meets the open arc
    of motion from theta to Gamma(theta) (up to the left-closed convention
    at F's own boundary points, which are skipped)."""
    h, g = random_polygon(pts)
    F = frictional_orientations(h, mu)
    path, lit = deterministic_map(g, F, "path"), deterministic_map(g, F, "literal")
    assert step_misses_fixed_point(path) == []
    if not any(F.closure_contains(b) for b in g.fixed_points()) and _every_interval_near_step_boundary(g, F):
        assert path == lit
    f_ends = [x for ab in F.intervals for x in ab]
    pts_, _ = samples(F, g, path, lit)
    for th in pts_:
        if any(th == x for x in f_ends):
            continue
        kind, b = motion(g, th)
        if kind in ("ramp", "fixed") or F.contains(th):
            assert path(th) == lit(th) == (th if kind == "ramp" or F.contains(th) else b)
            continue
        p, q = (th, b) if kind == "up" else (b, th)
        assert (not path(th) == lit(th)) == _f_meets_open_arc(F, p, q), (th, kind)


# ------------------------------------------------------------ non-deterministic

def check_sandwich(g, F, N):
    """Gamma_2 <= Gamma_d <= Gamma_1 <= Gamma (unwrapped) at every sample, with
    Gamma_d the deterministic reading that matches N's: "path" for "wedge",
    "literal" for "interval" (the interval reading does not sandwich the path
    map: test_interval_reading_does_not_sandwich_path).  And the identities
    of the readings: wedge: Gamma_1 = Gamma on up parts and = path on down
    parts, Gamma_2 = path on up parts and = Gamma on down parts; interval: the
    same with literal."""
    det = deterministic_map(g, F, "path" if N.reading == "wedge" else "literal")
    gd = det
    up1, lo2 = N.upper, N.lower
    pts_, _ = samples(F, g, gd, up1, lo2)
    for th in pts_:
        kind, b = motion(g, th)
        v1, v2, vd = up1(th), lo2(th), gd(th)
        if kind in ("ramp", "fixed"):
            assert v1 == v2 == vd == b
            continue
        base, end = (th, b) if kind == "up" else (b, th)
        o1, o2, od, oe = off(base, v1), off(base, v2), off(base, vd), off(base, end)
        assert le(o2, od) and le(od, o1) and le(o1, oe), (th, kind)
        if kind == "up":
            assert v1 == b and v2 == det(th)
        else:
            assert v2 == b and v1 == det(th)


@pytest.mark.parametrize("name", BUILTINS)
@pytest.mark.parametrize("reading", ["wedge", "interval"])
def test_nondeterministic_sandwich_builtins(name, reading):
    h, g = part(name)
    for mu in ((Fr(1, 4),) if name == "hexagon" else (Fr(1, 4), Fr(1, 2), Fr(1))):
        F = frictional_orientations(h, mu)
        N = NondeterministicMap(g, F, reading)
        assert_valid(N.upper)
        assert_valid(N.lower)
        check_sandwich(g, F, N)


@SETTINGS
@given(pts=st.lists(st.tuples(coord, coord), min_size=3, max_size=6, unique=True), mu=mu_st,
       reading=st.sampled_from(["wedge", "interval"]))
def test_nondeterministic_sandwich_random_polygons(pts, mu, reading):
    h, g = random_polygon(pts)
    F = frictional_orientations(h, mu)
    check_sandwich(g, F, NondeterministicMap(g, F, reading))


@pytest.mark.parametrize("reading", ["wedge", "interval"])
def test_nondeterministic_full_F(reading):
    # Regression (found by this file, fixed in 3176b3e): with F = S^1 the maps
    # Gamma_1, Gamma_2 used to be the identity, but the outcome set is the
    # whole arc [theta, Gamma(theta)], so Gamma_1 = Gamma on up parts and
    # Gamma_2 = Gamma on down parts.
    # rectangle-2x1 at mu = 3 > mu_disk = 2: F = S^1.  theta = atan 4 (76 deg)
    # is on the up part of [atan2(2,1), atan2(2,-1)) -> 90; theta = 45 deg on
    # the down part of [atan2(-2,1), atan2(2,1)) -> 0.
    h, g = part("rectangle-2x1")
    F = frictional_orientations(h, 3)
    assert F.full
    N = NondeterministicMap(g, F, reading)
    up_th, down_th = O(1, 4), O(1, 1)
    assert same_arcs(N.outcomes(up_th), [(up_th, HALF_PI)])
    assert same_arcs(N.outcomes(down_th), [(ZERO, down_th)])
    assert N.lower(up_th) == up_th and N.upper(down_th) == down_th      # these hold
    assert N.upper(up_th) == HALF_PI                                    # was atan 4
    assert N.lower(down_th) == ZERO                                     # was 45 deg


def test_interval_reading_does_not_sandwich_path():
    # ellipse-3x2, mu = 1/4: a start theta in [atan(2/9), atan 2) is off F, so
    # in the paper's interval reading its only outcome is Gamma(theta) = 0;
    # the path map wedges it at atan(2/9) on the way, an outcome the interval
    # reading does not allow (the wedge reading does)
    h, g = part("ellipse-3x2")
    F = frictional_orientations(h, Fr(1, 4))
    th = O(3, 1)
    I, W = NondeterministicMap(g, F, "interval"), NondeterministicMap(g, F, "wedge")
    path = deterministic_map(g, F, "path")
    assert path(th) == O(9, 2)
    assert same_arcs(I.outcomes(th), [(ZERO, ZERO)]) and I.upper(th) == I.lower(th) == ZERO
    # wedge: anywhere on cl(F) on the way, [0, atan(2/9)], or Gamma(theta) = 0
    assert same_arcs(W.outcomes(th), [(ZERO, O(9, 2))]) and W.upper(th) == O(9, 2) and W.lower(th) == ZERO


def test_wedge_and_interval_share_gamma1_on_up_and_gamma2_on_down_parts():
    # both are Gamma there: on an up part the farthest outcome is Gamma(theta),
    # on a down part the lowest one is
    for name in ("ellipse-3x2", "pie-40", "rectangle-2x1"):
        h, g = part(name)
        F = frictional_orientations(h, Fr(1, 4))
        W, I = NondeterministicMap(g, F, "wedge"), NondeterministicMap(g, F, "interval")
        for th in samples(F, g, W.upper, W.lower, I.upper, I.lower)[0]:
            kind, b = motion(g, th)
            if kind == "up":
                assert W.upper(th) == I.upper(th) == b
            elif kind == "down":
                assert W.lower(th) == I.lower(th) == b


def test_rectangle_gamma1_gamma2_by_hand():
    # mu = 1/4, F = (c - a, c + a) around the step ends c.  Gamma_1 (max):
    # up parts go to b; on a down part (b, c) a start in F (i.e. in (c - a, c))
    # may stay, so Gamma_1 has the ramps [c - a, c).  Gamma_2 (min): up parts
    # (c, b) may wedge at once inside (c, c + a): ramps [c, c + a).  Both
    # readings agree here (no F interval strictly inside a half-step).
    h, g = part("rectangle-2x1")
    mu = Fr(1, 4)
    a = Orientation.atan(mu)
    C = [O(1, 2), O(-1, 2), O(-1, -2), O(1, -2)]
    B = [HALF_PI, PI, -HALF_PI, ZERO]
    F = frictional_orientations(h, mu)
    for reading in ("wedge", "interval"):
        N = NondeterministicMap(g, F, reading)
        up = [(p.kind, p.start, p.end, p.fixed) for p in N.upper.pieces]
        lo = [(p.kind, p.start, p.end, p.fixed) for p in N.lower.pieces]
        exp_up, exp_lo = [], []
        for k in range(4):
            n = (k + 1) % 4
            exp_up += [(STEP, C[k], C[n] - a, B[k]), (RAMP, C[n] - a, C[n], None)]
            exp_lo += [(RAMP, C[k], C[k] + a, None), (STEP, C[k] + a, C[n], B[k])]
        for got, exp in ((up, exp_up), (lo, exp_lo)):
            assert len(got) == 8
            for e in exp:
                assert any(e[0] == x[0] and e[1] == x[1] and e[2] == x[2]
                           and (e[3] is None or e[3] == x[3]) for x in got), (reading, e)


def same_arcs(got, exp):
    return len(got) == len(exp) and all(x == p and y == q for (x, y), (p, q) in zip(got, exp))


def test_rectangle_outcomes_exact():
    h, g = part("rectangle-2x1")
    mu = Fr(1, 4)
    a = Orientation.atan(mu)                 # Orientation(4, 1)
    c1, c2 = O(1, 2), O(-1, 2)
    F = frictional_orientations(h, mu)
    W, I = NondeterministicMap(g, F, "wedge"), NondeterministicMap(g, F, "interval")
    # theta = c1: in F, up part of [c1, c2) -> 90.  Wedge: stay anywhere on
    # cl(F) on the way ([c1, c1 + a]) or reach 90.  Interval: anywhere in [c1, 90].
    assert same_arcs(W.outcomes(c1), [(c1, c1 + a), (HALF_PI, HALF_PI)])
    assert same_arcs(I.outcomes(c1), [(c1, HALF_PI)])
    # theta = atan 10 (84.3 deg): off F, nothing frictional on the way: 90
    for N in (W, I):
        assert same_arcs(N.outcomes(O(1, 10)), [(HALF_PI, HALF_PI)])
        assert same_arcs(N.outcomes(HALF_PI), [(HALF_PI, HALF_PI)])
    # theta = atan2(11, -4) (110.0 deg): in F, down part towards 90
    th = O(-4, 11)
    assert F.contains(th)
    assert same_arcs(W.outcomes(th), [(HALF_PI, HALF_PI), (c2 - a, th)])
    assert same_arcs(I.outcomes(th), [(HALF_PI, th)])
    # theta = c2: a step end, start of [c2, c3) -> 180 (up part)
    assert same_arcs(W.outcomes(c2), [(c2, c2 + a), (PI, PI)])
    assert same_arcs(I.outcomes(c2), [(c2, PI)])


def test_outcomes_extremes_are_gamma1_gamma2():
    """max / min of outcomes(theta) are Gamma_1 / Gamma_2 at every sample that
    is not an endpoint of F (see the next test for those)."""
    for name in ("rectangle-2x1", "ellipse-3x2", "pie-40", "triangle"):
        h, g = part(name)
        for mu in (Fr(1, 4), Fr(1, 2)):
            F = frictional_orientations(h, mu)
            ends = [x for ab in F.intervals for x in ab]
            for reading in ("wedge", "interval"):
                N = NondeterministicMap(g, F, reading)
                for th in samples(F, g, N.upper, N.lower)[0]:
                    if any(th == x for x in ends):
                        continue
                    out = N.outcomes(th)
                    assert out[0][0] == N.lower(th), (name, mu, reading, th)
                    assert out[-1][1] == N.upper(th), (name, mu, reading, th)


def test_outcomes_vs_pieces_at_f_endpoints_left_closed_convention():
    # Measure-zero disagreement, pinned here so a change is noticed: F is open
    # but the pieces of Gamma_1 / Gamma_2 are left-closed, so at an endpoint
    # of F the single-valued maps take the value of the piece that starts
    # there, while outcomes() follows the definitions literally.
    h, g = part("rectangle-2x1")
    mu = Fr(1, 4)
    a = Orientation.atan(mu)
    c1 = O(1, 2)
    F = frictional_orientations(h, mu)
    W, I = NondeterministicMap(g, F, "wedge"), NondeterministicMap(g, F, "interval")
    th = c1 - a        # F's start, not in F, down part of [c4, c1) -> 0
    assert not F.contains(th)
    assert same_arcs(I.outcomes(th), [(ZERO, ZERO)]) and I.upper(th) == th     # interval: Gamma_1 != max
    assert same_arcs(W.outcomes(th), [(ZERO, ZERO), (th, th)]) and W.upper(th) == th
    th = c1 + a        # F's end, not in F, up part of [c1, c2) -> 90
    # wedge: Gamma_2 != min here
    assert same_arcs(W.outcomes(th), [(th, th), (HALF_PI, HALF_PI)]) and W.lower(th) == HALF_PI
    assert same_arcs(I.outcomes(th), [(HALF_PI, HALF_PI)]) and I.lower(th) == HALF_PI


_SLOW_SCRIPT = """
from fractions import Fraction as F
from exactgrasp import PartSpec, RationalArc, convex_hull, grasp_function
from exactgrasp.mechanics import frictional_orientations, deterministic_map
D = [1, 0, 1]
arcs = tuple(RationalArc.from_fractions([s * F(5, 2), 0, -s * F(5, 2)], D, [0, 1, 0], D, -1, 1) for s in (1, -1))
h = convex_hull(PartSpec("e", points=((F(3, 2), -3),), curves=arcs))
g = grasp_function(h)
Fs = frictional_orientations(h, F(1, 4))
print("ready", flush=True)
deterministic_map(g, Fs, "path")
"""


def test_deterministic_map_fast_on_algebraic_endpoints():
    assert_finishes(_SLOW_SCRIPT, 10, "deterministic_map")


def test_outcomes_of_interval_rectangle_by_hand():
    """rectangle-2x1 at mu = 0.24 (Figure 11).  Steps [-atan 2, atan 2) -> 0,
    [atan 2, 180 - atan 2) -> 90, ...; F = (atan2(44, 37), atan2(56, 13)),
    (atan2(56, -13), atan2(44, -37)) and their half-turn copies (hand
    derivation: atan 2 -+ atan(6/25)).  Starts in [atan 2, 180 - atan 2), one
    whole step:
      interval reading: frictional starts end anywhere between theta and 90,
      so the outcomes fill [atan 2, 180 - atan 2];
      wedge reading: only the closure of F on the way, or 90."""
    from exactgrasp.numbers import Interval, Orientation
    h = convex_hull(load_builtin("rectangle-2x1"))
    g = grasp_function(h)
    F = frictional_orientations(h, "0.24")
    step = Interval(Orientation(1, 2), Orientation(-1, 2))
    a, b = Orientation(37, 44), Orientation(13, 56)
    c, d = Orientation(-13, 56), Orientation(-37, 44)
    n_int = NondeterministicMap(g, F, "interval")
    assert n_int.outcomes_of_interval(step) == [(Orientation(1, 2), Orientation(-1, 2))]
    n_w = NondeterministicMap(g, F, "wedge")
    assert n_w.outcomes_of_interval(step) == [(Orientation(1, 2), b), (Orientation(0, 1), Orientation(0, 1)),
                                              (c, Orientation(-1, 2))]
    # [45, 135): the interval reading covers [0, 180] (down side of the 0-step
    # from F's start a, up and down sides of the 90-step, up side of the 180-step)
    wide = Interval(Orientation(1, 1), Orientation(-1, 1))
    assert n_int.outcomes_of_interval(wide) == [(Orientation(1, 0), Orientation(-1, 0))]
    got = n_w.outcomes_of_interval(wide)
    assert (a, b) in got and (c, d) in got and (Orientation(0, 1), Orientation(0, 1)) in got
    assert (Orientation(-1, 0), Orientation(-1, 0)) in got and (Orientation(1, 0), Orientation(1, 0)) in got
