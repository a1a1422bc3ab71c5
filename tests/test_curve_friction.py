"""Friction and bounds where a rational curve faces a circle arc or an
algebraic vertex (exactgrasp/mechanics/curve_friction.py), and circle arcs of
algebraic centre and radius next to anything.

Checked against
(1) a 60-digit mpmath oracle written here from the raw part-file data (the
    points, each curve's X, Y, W and range, each circle's centre, radius and
    end-points): the contacts at theta maximise and minimise x sin + y cos
    over those features (curve critical points from ``mpmath.polyroots`` of
    T(t).n), and the friction test (3)/(4) is ``mu d - |D| > 0``.  Every end
    of F must be a sign change of that margin at theta +- 1e-40 (so it is
    right to 40 digits) with F on the correct side, and on a grid of angles
    the margin's sign must agree with membership in F and change sign
    exactly as often as F has ends;
(2) the same part with each rational circle written as a rational curve
    (x = cx + r (1 - u^2)/(1 + u^2), y = cy + r 2u/(1 + u^2)), which goes
    through the arc-arc eliminations instead: F, Gamma_d and the bounds must
    be equal exactly;
(3) hand-derived values: on the D shape (the unit half disk x >= 0 and the
    parabola x = t^2 - 1, y = t) the circle-parabola event has D = (2t^3 -
    t)/s, d = (t^2 + 1)/s + 1, s = sqrt(1 + 4t^2), whose ratio peaks at the
    ends t = +-1: mu_disk = 1/(2 + sqrt(5)) = sqrt(5) - 2;
(4) properties: Gamma_d = theta on F, Gamma_d monotone (path reading), the
    non-deterministic outcome sets holding Gamma, Gamma_d, Gamma_1 and
    Gamma_2; mu1 < mu2; F = S^1 just above mu_disk and not just below;
    fixed points frictional exactly as mu passes the critical friction.
"""
from __future__ import annotations

import random
import time
from fractions import Fraction as Q

import mpmath
import pytest

from exactgrasp.mechanics import (NondeterministicMap, deterministic_map, fixed_points_frictional,
                                  frictional_orientations, grasp_function, theorem3_bounds)
from exactgrasp.mechanics.crosscheck import crosscheck_frictional
from exactgrasp.mechanics.curve_friction import CurveContact, is_curve_partner_event
from exactgrasp.mechanics.diameter import contact_events
from exactgrasp.numbers import Orientation, Real, as_real, ccw_between, rational_between, to_ball
from exactgrasp.parts.circles import orientation_between
from exactgrasp.parts.hull import convex_hull
from exactgrasp.parts.loader import part_from_dict

from support import run

# ------------------------------------------------------------ parts

QUARTERS = [{"center": [0, 0], "from": [0, -1], "to": [1, 0]}, {"center": [0, 0], "from": [1, 0], "to": [0, 1]}]
D_SHAPE = {"arcs": QUARTERS, "curves": [{"x": "t**2 - 1", "y": "t", "t": [-1, 1]}]}
# the unit circle's right half as rational curves (u in [-1, 0] and [0, 1])
CIRCLE_CURVES = [{"x": "(1 - t**2)/(1 + t**2)", "y": "2*t/(1 + t**2)", "t": [-1, 0]},
                 {"x": "(1 - t**2)/(1 + t**2)", "y": "2*t/(1 + t**2)", "t": [0, 1]}]
D_TWIN = {"curves": CIRCLE_CURVES + D_SHAPE["curves"]}
# a cubic Bezier arch from (0, 1) to (0, -1) through controls (-2, 1), (-1, -1)
BEZ = {"x": "3*t*(1-t)**2*(-2) + 3*t**2*(1-t)*(-1)",
       "y": "(1-t)**3 + 3*t*(1-t)**2 - 3*t**2*(1-t) - t**3", "t": [0, 1]}
BEZIER_CIRCLE = {"arcs": QUARTERS, "curves": [BEZ]}
BEZIER_TWIN = {"curves": CIRCLE_CURVES + [BEZ]}
SQRT_POLYGON_PARABOLA = {"points": [["sqrt(2)", "-1"], ["sqrt(2)", "1"], ["0", "sqrt(2)"]],
                         "curves": [{"x": "t**2 - 1", "y": "t", "t": [-1, 1]}]}
_C = ("sqrt(2)", "1/3")
ALG_CIRCLE_POLYGON = {"arcs": [{"center": list(_C), "from": ["sqrt(2)", "1/3 - sqrt(3)"],
                                "to": ["sqrt(2) + sqrt(3)", "1/3"]},
                               {"center": list(_C), "from": ["sqrt(2) + sqrt(3)", "1/3"],
                                "to": ["sqrt(2)", "1/3 + sqrt(3)"]}],
                      "points": [[-3, -2], [-2, 3], [1, 4]]}
ALG_CIRCLE_PARABOLA = {"arcs": ALG_CIRCLE_POLYGON["arcs"],
                       "curves": [{"x": "2*t**2 - 2", "y": "1/3 + 2*t", "t": [-1, 1]}]}

# a quartic bowl x = t^4 + t^2 - 2 facing a circle of centre (sqrt(3)/7, 1/5), radius sqrt(5)/2
_C3 = ("sqrt(3)/7", "1/5")
QUARTIC_ALG_CIRCLE = {"arcs": [{"center": list(_C3), "from": ["sqrt(3)/7", "1/5 - sqrt(5)/2"],
                                "to": ["sqrt(3)/7 + sqrt(5)/2", "1/5"]},
                               {"center": list(_C3), "from": ["sqrt(3)/7 + sqrt(5)/2", "1/5"],
                                "to": ["sqrt(3)/7", "1/5 + sqrt(5)/2"]}],
                      "curves": [{"x": "t**4 + t**2 - 2", "y": "1/5 + 6*t/5", "t": [-1, 1]}]}

NAMED = {"d-shape": D_SHAPE, "quartic-algebraic-circle": QUARTIC_ALG_CIRCLE, "bezier-circle": BEZIER_CIRCLE, "sqrt-polygon-parabola": SQRT_POLYGON_PARABOLA,
         "algebraic-circle-polygon": ALG_CIRCLE_POLYGON, "algebraic-circle-parabola": ALG_CIRCLE_PARABOLA}


def _hull(d):
    return convex_hull(part_from_dict(d))


def random_mixed(seed):
    """A seeded random part: a circle's right half (two quarter arcs) about
    (cx, cy), radius r -- rational, or with sqrt(2) in the centre, or radius
    sqrt(k) -- facing a convex parabola or cubic Bezier arch on the left,
    plus sometimes a vertex above or below."""
    R = random.Random(seed)

    def q(a, b, d=8):
        return Q(R.randint(a * d, b * d), d)
    kind = seed % 3
    cx, cy = q(0, 1), q(-1, 1)
    if kind == 0:
        r = q(1, 3)
        sx, sr = str(cx), str(r)
    elif kind == 1:
        r = q(1, 3)
        sx, sr = f"{cx} + sqrt(2)/4", str(r)
    else:
        k = R.choice([2, 3, 5, 7])
        sx, sr = str(cx), f"sqrt({k})"
    scy = str(cy)
    arcs = [{"center": [sx, scy], "from": [sx, f"{scy} - {sr}"], "to": [f"{sx} + {sr}", scy]},
            {"center": [sx, scy], "from": [f"{sx} + {sr}", scy], "to": [sx, f"{scy} + {sr}"]}]
    h, w = q(1, 2), q(1, 3)
    if R.random() < 0.5:
        curve = {"x": f"{w}*t**2 - {w}", "y": f"{cy} + {h}*t", "t": [-1, 1]}
    else:
        b1, b2, c1, c2 = q(1, 3), q(1, 3), q(0, 1), q(0, 1)
        x = f"3*t*(1-t)**2*(-{b1}) + 3*t**2*(1-t)*(-{b2})"
        y = f"{cy} + (1-t)**3*{h} + 3*t*(1-t)**2*{c1} - 3*t**2*(1-t)*{c2} - t**3*{h}"
        curve = {"x": x, "y": y, "t": [0, 1]}
    d = {"arcs": arcs, "curves": [curve]}
    if R.random() < 0.5:
        d["points"] = [[str(q(-1, 1)), str(cy + (3 if R.random() < 0.5 else -3))]]
    return d


def scaled(d, S):
    """The part d scaled by the rational S (every coordinate and curve
    expression multiplied, as part-file strings)."""
    def num(v):
        return f"{S}*({v})"
    out = {}
    if "arcs" in d:
        out["arcs"] = [{k: [num(a["center"][0]), num(a["center"][1])] if k == "center" else [num(a[k][0]), num(a[k][1])]
                        for k in ("center", "from", "to")} for a in d["arcs"]]
    if "curves" in d:
        out["curves"] = [{"x": num(c["x"]), "y": num(c["y"]), "t": c["t"]} for c in d["curves"]]
    if "points" in d:
        out["points"] = [[num(x), num(y)] for x, y in d["points"]]
    return out


# ------------------------------------------------------------ the oracle

def _mp(v, bits=400):
    """An exact input number as an mpf (rationals exactly, algebraic numbers
    through a 400-bit enclosure of the input value)."""
    if isinstance(v, Real) and v.is_rational():
        v = v.to_fraction()
    if isinstance(v, (int, Q)):
        v = Q(v)
        return mpmath.mpf(v.numerator) / v.denominator
    return mpmath.mpf(to_ball(v, bits).mid().str(120, radius=False))


class Oracle:
    """Contacts and the friction margin from the raw part data, in mpmath."""

    def __init__(self, d):
        with mpmath.workdps(110):  # the input data, well beyond the working precision
            self._setup(part_from_dict(d))

    def _setup(self, spec):
        self.points = [(_mp(x), _mp(y)) for x, y in spec.points]
        self.curves = []
        for arc in spec.curves:
            X, Y, W = ([int(c) for c in getattr(arc, k)] for k in ("X", "Y", "W"))
            n = max(len(X), len(Y), len(W))
            X, Y, W = (c + [0] * (n - len(c)) for c in (X, Y, W))
            Tx = _psub(_pmul(_pder(X), W), _pmul(X, _pder(W)))
            Ty = _psub(_pmul(_pder(Y), W), _pmul(Y, _pder(W)))
            self.curves.append((X, Y, W, Tx, Ty, _mp(arc.t0), _mp(arc.t1)))
            for t in (arc.t0, arc.t1):
                self.points.append(self._at(X, Y, W, _mp(t)))
        self.circles = []
        for a in spec.arcs:
            c = (_mp(a.center[0]), _mp(a.center[1]))
            f = (_mp(a.frm[0]) - c[0], _mp(a.frm[1]) - c[1])
            t = (_mp(a.to[0]) - c[0], _mp(a.to[1]) - c[1])
            self.circles.append((c, mpmath.sqrt(f[0] ** 2 + f[1] ** 2), f, t))
            self.points += [(c[0] + f[0], c[1] + f[1]), (c[0] + t[0], c[1] + t[1])]

    @staticmethod
    def _at(X, Y, W, t):
        w = _pev(W, t)
        return _pev(X, t) / w, _pev(Y, t) / w

    def _candidates(self, nx, ny):
        out = list(self.points)
        for X, Y, W, Tx, Ty, t0, t1 in self.curves:
            g = [a * nx + b * ny for a, b in zip(Tx, Ty)]
            while len(g) > 1 and g[-1] == 0:
                g.pop()
            if len(g) < 2:
                continue
            for z in mpmath.polyroots(list(reversed(g)), maxsteps=400, extraprec=400):
                if abs(mpmath.im(z)) < mpmath.mpf(10) ** (-mpmath.mp.dps // 2):
                    t = mpmath.re(z)
                    if t0 < t < t1:
                        out.append(self._at(X, Y, W, t))
        for (cx, cy), r, (fx, fy), (tx, ty) in self.circles:
            for ux, uy in ((nx, ny), (-nx, -ny)):
                if fx * uy - fy * ux >= 0 and ux * ty - uy * tx >= 0:
                    out.append((cx + r * ux, cy + r * uy))
        return out

    def margin(self, theta, mu):
        """mu d - |D| at the angle theta (positive: strictly frictional)."""
        nx, ny = mpmath.sin(theta), mpmath.cos(theta)
        pts = self._candidates(nx, ny)
        hs = [x * nx + y * ny for x, y in pts]
        p, q = pts[hs.index(max(hs))], pts[hs.index(min(hs))]
        vx, vy = p[0] - q[0], p[1] - q[1]
        return mu * (vx * nx + vy * ny) - abs(vx * ny - vy * nx)

    def ratio(self, theta):
        nx, ny = mpmath.sin(theta), mpmath.cos(theta)
        pts = self._candidates(nx, ny)
        hs = [x * nx + y * ny for x, y in pts]
        p, q = pts[hs.index(max(hs))], pts[hs.index(min(hs))]
        vx, vy = p[0] - q[0], p[1] - q[1]
        return abs(vx * ny - vy * nx) / (vx * nx + vy * ny)


def _pder(c):
    return [k * c[k] for k in range(1, len(c))] or [0]


def _pmul(a, b):
    out = [0] * (len(a) + len(b) - 1)
    for i, x in enumerate(a):
        for j, y in enumerate(b):
            out[i + j] += x * y
    return out


def _psub(a, b):
    n = max(len(a), len(b))
    return [(a[k] if k < len(a) else 0) - (b[k] if k < len(b) else 0) for k in range(n)]


def _pev(c, t):
    acc = mpmath.mpf(0)
    for v in reversed(c):
        acc = acc * t + v
    return acc


def _angle(o: Orientation):
    a = mpmath.atan2(_mp(o.y), _mp(o.x))
    return a + 2 * mpmath.pi if a < 0 else a


def assert_F_matches_oracle(d, F, mu, grid=720):
    """(1) of the module docstring."""
    orc = Oracle(d)
    muq = Q(mu)
    assert not F.full
    with mpmath.workdps(80):
        m = mpmath.mpf(muq.numerator) / muq.denominator
        eps = mpmath.mpf(10) ** -40
        for a, b in F.intervals:
            ta, tb = _angle(a), _angle(b)
            assert orc.margin(ta - eps, m) < 0 < orc.margin(ta + eps, m), ("start", a)
            assert orc.margin(tb - eps, m) > 0 > orc.margin(tb + eps, m), ("end", b)
    with mpmath.workdps(30):
        m = mpmath.mpf(muq.numerator) / muq.denominator
        ends = [float(_angle(x)) for ab in F.intervals for x in ab]
        signs = []
        for k in range(grid):
            th = 2 * mpmath.pi * (k + mpmath.mpf(1) / 7) / grid
            if min(abs(float(th) - e) % (2 * mpmath.pi) for e in ends) < 1e-9:
                continue
            s = orc.margin(th, m) > 0
            signs.append(s)
            o = Orientation(Q(mpmath.nstr(mpmath.cos(th), 25)), Q(mpmath.nstr(mpmath.sin(th), 25)))
            assert F.contains(o) == s, float(mpmath.degrees(th))
        # the grid may step over a narrow interval of F, never see one more
        changes = sum(1 for x, y in zip(signs, signs[1:] + signs[:1]) if x != y)
        assert changes <= 2 * len(F.intervals)
        # inside every interval of F and every gap between two of them
        arcs = list(F.intervals)
        for (a, b), (c, _) in zip(arcs, arcs[1:] + arcs[:1]):
            assert orc.margin(_angle(orientation_between(a, b)), m) > 0, (a, b)
            if not b == c:
                assert orc.margin(_angle(orientation_between(b, c)), m) < 0, (b, c)


# ------------------------------------------------------------ (3) by hand

def test_d_shape_mu_disk_by_hand():
    h = _hull(D_SHAPE)
    kinds = {e.kind for e in contact_events(h)}
    assert {"circle-arc", "arc-circle"} <= kinds
    b = theorem3_bounds(h)
    assert as_real(b.mu_disk) == Real.sqrt(5) - 2
    # the hand formula peaks at the ends t = +-1 of the circle-parabola event
    with mpmath.workdps(30):
        f = lambda t: abs(2 * t ** 3 - t) / (t * t + 1 + mpmath.sqrt(1 + 4 * t * t))  # noqa: E731
        assert max(f(mpmath.mpf(k) / 1000) for k in range(-1000, 1001)) == f(mpmath.mpf(1))
    assert b.mu2 is None and b.mu_critical == 0  # alpha2 = 90 degrees; the fixed points are smooth


@pytest.mark.parametrize("mu", ["1/20", "1/7", "1/5"])
def test_d_shape_F_ends_by_hand(mu):
    """On the circle-parabola event a boundary of F is a zero of |2t^3 - t| -
    mu (t^2 + 1 + sqrt(1 + 4 t^2)) (|D| = mu d, (3) of the module
    docstring), solved here numerically in the parabola's parameter t; its
    orientation is that of the parabola's outward normal (-1, 2t) for the
    upper jaw, theta = atan2(-1, 2t), and its half turn atan2(1, -2t)."""
    muq = Q(mu)
    F = frictional_orientations(_hull(D_SHAPE), muq)
    with mpmath.workdps(60):
        m = mpmath.mpf(muq.numerator) / muq.denominator

        def g(t):
            return abs(2 * t ** 3 - t) - m * (t * t + 1 + mpmath.sqrt(1 + 4 * t * t))
        hand = []
        ts = [mpmath.mpf(k) / 400 for k in range(-400, 401)]
        for u, v in zip(ts, ts[1:]):
            if g(u) * g(v) < 0:
                t = mpmath.findroot(g, (u, v), solver="anderson")
                hand += [mpmath.atan2(-1, 2 * t) % (2 * mpmath.pi), mpmath.atan2(1, -2 * t) % (2 * mpmath.pi)]
        ends = [_angle(x) for ab in F.intervals for x in ab]
        assert len(hand) >= 4
        for th in hand:
            assert min(abs(th - e) for e in ends) < mpmath.mpf(10) ** -40, float(mpmath.degrees(th))


# ------------------------------------------------------------ (2) rational twins

@pytest.mark.parametrize("part,twin", [(D_SHAPE, D_TWIN), (BEZIER_CIRCLE, BEZIER_TWIN)])
@pytest.mark.parametrize("mu", ["1/20", "1/9", "1/4"])
def test_circle_arcs_equal_their_rational_curves_exactly(part, twin, mu):
    ha, hc = _hull(part), _hull(twin)
    assert any(is_curve_partner_event(e) for e in contact_events(ha))
    ga, gc = grasp_function(ha), grasp_function(hc)
    assert ga == gc
    Fa, Fc = frictional_orientations(ha, mu), frictional_orientations(hc, mu)
    assert Fa.full == Fc.full and len(Fa.intervals) == len(Fc.intervals)
    assert all(a1 == a2 and b1 == b2 for (a1, b1), (a2, b2) in zip(Fa.intervals, Fc.intervals))
    assert deterministic_map(ga, Fa) == deterministic_map(gc, Fc)


@pytest.mark.parametrize("part,twin", [(D_SHAPE, D_TWIN), (BEZIER_CIRCLE, BEZIER_TWIN)])
def test_bounds_equal_their_rational_curves_exactly(part, twin):
    ba, bc = theorem3_bounds(_hull(part)), theorem3_bounds(_hull(twin))
    for k in ("mu1", "mu2", "mu_critical", "mu_critical_interior", "mu_disk"):
        va, vc = getattr(ba, k), getattr(bc, k)
        assert (va is None) == (vc is None), k
        if va is not None:
            assert as_real(va) == as_real(vc), k


# ------------------------------------------------------------ (1) the oracle

ORACLE_CASES = [("d-shape", "1/20"), ("d-shape", "1/7"), ("bezier-circle", "1/20"), ("bezier-circle", "1/10"),
                ("sqrt-polygon-parabola", "1/4"), ("sqrt-polygon-parabola", "1/10"),
                ("algebraic-circle-polygon", "1/4"), ("algebraic-circle-polygon", "1/10"),
                ("algebraic-circle-parabola", "1/4"), ("algebraic-circle-parabola", "1/10"),
                ("quartic-algebraic-circle", "1/10"), ("quartic-algebraic-circle", "1/4")]


@pytest.mark.parametrize("name,mu", ORACLE_CASES)
def test_F_ends_against_the_oracle(name, mu):
    d = NAMED[name]
    h = _hull(d)
    F = frictional_orientations(h, mu)
    assert_F_matches_oracle(d, F, mu)
    rep = crosscheck_frictional(h, F, mu)
    assert rep.ok, rep


def _oracle_sup(orc, n=720, zooms=4, k=40):
    """sup of |D| / d by oracle samples: a grid, then four zooms of 40
    samples around the best one (a kink's one-sided limit is approached
    too)."""
    with mpmath.workdps(30):
        step = 2 * mpmath.pi / n
        best_th = max((step * (i + mpmath.mpf(1) / 3) for i in range(n)), key=orc.ratio)
        for _ in range(zooms):
            lo = best_th - step
            step = 2 * step / k
            best_th = max((lo + step * i for i in range(k + 1)), key=orc.ratio)
        return orc.ratio(best_th)


@pytest.mark.parametrize("name", sorted(NAMED))
def test_bounds_against_the_oracle(name):
    d = NAMED[name]
    h = _hull(d)
    b = theorem3_bounds(h)
    md = as_real(b.mu_disk)
    orc = Oracle(d)
    sampled = _oracle_sup(orc)
    # the exact supremum is above every sample, and the zoomed samples reach it
    assert float(md) >= float(sampled) - 1e-20 and float(md) - float(sampled) < 1e-7
    above = rational_between(md, md + Q(1, 10 ** 8))
    below = rational_between(md - Q(1, 10 ** 8), md)
    assert frictional_orientations(h, above).full and not frictional_orientations(h, below).full
    if b.mu2 is not None:
        assert as_real(b.mu1) < as_real(b.mu2)
    else:
        assert not b.alpha2 < Orientation(0, 1)  # alpha2 >= 90 degrees
    mc = as_real(b.mu_critical)
    if mc > 0:
        assert fixed_points_frictional(h, rational_between(mc, mc + Q(1, 10 ** 6)))
        assert not fixed_points_frictional(h, rational_between(mc - Q(1, 10 ** 6), mc))


# ------------------------------------------------------------ (4) Gamma_d, Gamma_n

def _samples(n=360):
    return [Orientation(Q(round(1e6 * mpmath.cos(2 * mpmath.pi * (k + 0.37) / n))),
                        Q(round(1e6 * mpmath.sin(2 * mpmath.pi * (k + 0.37) / n)))) for k in range(n)]


def _in_arc(x, lo, hi):
    return x == lo or x == hi or (not lo == hi and ccw_between(lo, x, hi))


def assert_maps_consistent(h, mu, n=180):
    g = grasp_function(h)
    F = frictional_orientations(h, mu)
    gd = deterministic_map(g, F, "path")
    # Gamma_d = theta on F
    for a, b in F.intervals:
        th = orientation_between(a, b)
        assert gd(th) == th
    # Gamma_d is monotone: the ccw increments over one turn of starts add to one turn
    vals = [gd(t) for t in _samples(n)]
    total = 0.0
    for u, v in zip(vals, vals[1:] + vals[:1]):
        total += (v.degrees() - u.degrees()) % 360.0
    assert abs(total - 360.0) < 1e-6
    gn = NondeterministicMap(g, F, "wedge")
    for t in _samples(36):
        outs = gn.outcomes(t)
        for v in (g(t), gd(t), gn.upper(t), gn.lower(t)):
            assert any(_in_arc(v, lo, hi) for lo, hi in outs), (t, v)


@pytest.mark.parametrize("name", sorted(NAMED))
def test_gamma_d_and_gamma_n_properties(name):
    assert_maps_consistent(_hull(NAMED[name]), "1/10")


# ------------------------------------------------------------ seeded random parts

@pytest.mark.parametrize("seed", range(6))
def test_random_mixed_parts_against_the_oracle(seed):
    d = random_mixed(seed)
    h = _hull(d)
    assert any(is_curve_partner_event(e) for e in contact_events(h)), d
    rnd = random.Random(1000 + seed)
    mu = Q(rnd.randint(1, 12), 80)
    F = frictional_orientations(h, mu)
    if not F.full:
        assert_F_matches_oracle(d, F, mu, grid=360)
    assert_maps_consistent(h, mu, n=90)
    md = as_real(theorem3_bounds(h).mu_disk)
    assert frictional_orientations(h, rational_between(md, md + Q(1, 10 ** 8))).full
    assert not frictional_orientations(h, rational_between(md - Q(1, 10 ** 8), md)).full


@pytest.mark.parametrize("seed,S", [(0, Q(10 ** 6)), (1, Q(1, 10 ** 6)), (2, Q(10 ** 6)), (4, Q(1, 10 ** 6))])
def test_huge_and_tiny_mixed_parts(seed, S):
    """|D| / d is invariant under scaling: the ends of F of the part scaled by
    10^6 or 10^-6 agree with those of the part itself to 60 digits, its
    mu_disk is the same exact number, and the scaled F matches the oracle.
    (The ends are compared as 60-digit angles: exact equality of two
    algebraic orientations built from different data is decided by the
    number layer, and it is slow at these degrees.)"""
    d = random_mixed(seed)
    h, hs = _hull(d), _hull(scaled(d, S))
    mu = Q(1, 20)
    F, Fs = frictional_orientations(h, mu), frictional_orientations(hs, mu)
    assert len(F.intervals) == len(Fs.intervals) and F.full == Fs.full
    with mpmath.workdps(70):
        for (a, b), (c, e) in zip(F.intervals, Fs.intervals):
            assert abs(_angle(a) - _angle(c)) < mpmath.mpf(10) ** -60
            assert abs(_angle(b) - _angle(e)) < mpmath.mpf(10) ** -60
    assert as_real(theorem3_bounds(h).mu_disk) == as_real(theorem3_bounds(hs).mu_disk)
    if not Fs.full:
        assert_F_matches_oracle(scaled(d, S), Fs, mu, grid=120)


# ------------------------------------------------------------ the contact function

def test_contact_sign_on_the_d_shape_by_hand():
    """On the D shape's arc-circle event the contact function of b D - a d
    at the parabola point (s^2 - 1, s) is, up to the positive factor W |N|,
    (2s^3 - s) b - a (s^2 + 1) - a sqrt(1 + 4 s^2) ((3) of the module
    docstring); its exact sign at rational parameters matches."""
    h = _hull(D_SHAPE)
    e = next(e for e in contact_events(h) if e.kind == "arc-circle")
    A, f = e.upper.feature, e.lower.feature
    a, b = 1, 7
    cc = CurveContact(A, f.center, f.r2, b, -a)
    assert not cc.norm.is_zero()
    with mpmath.workdps(40):
        for k in range(-9, 10):
            t = Q(k, 10)
            s = _mp(A.point(t)[1])
            v = (2 * s ** 3 - s) * b - a * (s * s + 1) - a * mpmath.sqrt(1 + 4 * s * s)
            assert cc.sign(t) == (1 if v > 0 else -1), t


def test_algebraic_vertex_norm_by_hand():
    """The support difference (c(t) - P).n of the parabola (t^2 - 1, t)
    against P = (sqrt(2), 1) vanishes where P is on the tangent line at
    c(t): (t - 1)^2 = -sqrt(2), no real root; the norm multiplies in the
    conjugate (t - 1)^2 = sqrt(2), so its real roots are 1 -+ 2^(1/4), where
    the exact sign stays +1 (P is on the inner side of every tangent)."""
    from exactgrasp.parts.arcs import ArcGeom
    h = _hull(D_SHAPE)
    A = next(p.feature for p in h.pieces if isinstance(p.feature, ArcGeom))
    cc = CurveContact(A, (Real.sqrt(2), 1), 0, 0, 1)
    roots = Real.roots(cc.norm)
    q4 = Real.sqrt(Real.sqrt(2))
    assert roots == [1 - q4, 1 + q4]
    assert all(cc.sign(r) == 1 for r in roots)
    assert all(cc.sign(Q(k, 3)) == 1 for k in range(-6, 7))


# ------------------------------------------------------------ CLI and time budgets

@pytest.mark.parametrize("name", sorted(NAMED))
def test_cli_commands_run_and_are_fast(name, tmp_path, capsys):
    import json
    p = tmp_path / f"{name}.json"
    p.write_text(json.dumps(NAMED[name]))
    for argv in (["frictional", str(p), "--mu", "1/10", "--json"], ["bounds", str(p), "--json"],
                 ["grasp", str(p), "--model", "deterministic", "--mu", "1/10", "--json"],
                 ["grasp", str(p), "--model", "nondeterministic", "--mu", "1/10", "--json"]):
        t0 = time.process_time()
        code, out, err = run(capsys, *argv)
        dt = time.process_time() - t0
        assert code == 0, err
        assert json.loads(out)
        assert dt < 10.0, (argv, dt)


# ------------------------------------------------------------ more circles

def test_disk_of_a_circle_half_and_a_curve_half():
    """Half the unit circle as arcs, the other half as a rational curve: D = 0
    on every event (the contacts are diametrically opposite), so F is the
    whole circle for every mu > 0 and mu_disk = 0; the contact function's
    norm is identically 0 here (f = -+ a r sqrt(H) exactly), and its sign is
    still decided."""
    d = {"arcs": QUARTERS, "curves": [{"x": "-(1-t**2)/(1+t**2)", "y": "-2*t/(1+t**2)", "t": [-1, 1]}]}
    h = _hull(d)
    assert {"circle-arc", "arc-circle"} <= {e.kind for e in contact_events(h)}
    for mu in ("1/1000", "1/3", "5"):
        assert frictional_orientations(h, mu).full
    assert theorem3_bounds(h).mu_disk == 0


@pytest.mark.parametrize("name", ["algebraic-circle-polygon", "algebraic-circle-parabola"])
def test_circle_slope_ratios_at_algebraic_orientations_against_the_oracle(name):
    """|D| / d on circle events at the (algebraic) event ends, built exactly
    (mechanics/circle_friction.py: one elimination over the slope), equals
    the oracle's ratio just inside the event to 30 digits."""
    from exactgrasp.mechanics.bounds import slope_ratio
    d = NAMED[name]
    h = _hull(d)
    orc = Oracle(d)
    n = 0
    for e in contact_events(h):
        if "circle" not in e.kind or is_curve_partner_event(e):
            continue
        for th, side in ((e.start, 1), (e.end, -1)):
            if th.is_rational():
                continue
            v = as_real(slope_ratio(e, th))
            with mpmath.workdps(80):
                got = orc.ratio(_angle(th) + side * mpmath.mpf(10) ** -50)
                assert abs(_mp(v) - got) < mpmath.mpf(10) ** -30, (e, th)
            n += 1
    assert n >= 2
