"""F, Gamma_d / Gamma_n and the Theorem 3 bounds on parts with circular arcs
(the "arcs" part-file form; mechanics/circle_friction.py).

Independent references: the same circles as rational "curves" (computed by
the branch eliminations, not the circle quadratics), hand-derived closed
forms (disk, stadium), the 50-digit mpmath oracle of mechanics/crosscheck.py
(contacts from the input data only) and an mpmath sampling of |D| / d."""
from fractions import Fraction as Q
import json
import random

from hypothesis import HealthCheck, given, settings, strategies as st
import mpmath
import pytest

from exactgrasp.mechanics import (NondeterministicMap, deterministic_map, frictional_orientations,
                                  grasp_function, theorem3_bounds)
from exactgrasp.mechanics.crosscheck import _Geometry, crosscheck_frictional
from exactgrasp.numbers import Orientation, as_real, rational_between
from exactgrasp.parts.builtin import load_builtin
from exactgrasp.parts.circles import orientation_between
from exactgrasp.parts.hull import convex_hull, point_hull
from exactgrasp.parts.loader import part_from_dict

from support import run


def _hull(d):
    return convex_hull(part_from_dict(d))


def _same_F(F1, F2):
    return (F1.full == F2.full and len(F1) == len(F2)
            and all(a == c and b == d for (a, b), (c, d) in zip(F1, F2)))


def _s(v):
    return str(v)


# ------------------------------------------------------------ generators

def rational_radius_gp(seed, n_arcs=3, n_points=3):
    """(arcs form, curves form) of one part: circular arcs with rational
    centre, radius and end-points (end directions from the rational
    parametrisation of the circle) plus rational points."""
    rnd = random.Random(seed)
    arcs, curves = [], []
    for _ in range(n_arcs):
        cx, cy = Q(rnd.randint(-30, 30), 10), Q(rnd.randint(-30, 30), 10)
        r = Q(rnd.randint(3, 25), rnd.randint(2, 6))
        s = Q(rnd.randint(-20, 20), rnd.randint(1, 9))
        T = Q(rnd.randint(1, 9), 10)            # the arc turns by 2 atan(T)
        ux, uy = (1 - s * s) / (1 + s * s), 2 * s / (1 + s * s)
        vx, vy = (1 - T * T) / (1 + T * T), 2 * T / (1 + T * T)
        A = (cx + r * ux, cy + r * uy)
        B = (cx + r * (ux * vx - uy * vy), cy + r * (uy * vx + ux * vy))
        arcs.append({"center": [_s(cx), _s(cy)], "from": [_s(A[0]), _s(A[1])], "to": [_s(B[0]), _s(B[1])]})
        curves.append({"x": f"({cx}) + ({r})*(({ux})*(1-t**2) - ({uy})*2*t)/(1+t**2)",
                       "y": f"({cy}) + ({r})*(({uy})*(1-t**2) + ({ux})*2*t)/(1+t**2)", "t": [0, _s(T)]})
    pts = [[_s(Q(rnd.randint(-60, 60), 10)), _s(Q(rnd.randint(-60, 60), 10))] for _ in range(n_points)]
    return {"arcs": arcs, "points": pts}, {"curves": curves, "points": pts}


def bisector_gp(seed, n=8, p_arc=0.5, size=40):
    """A random convex polygon (hull of random integer points) with some
    edges replaced by outward circular arcs through their end-points, the
    centres rational on the perpendicular bisector (radius^2 rational, the
    radius usually irrational)."""
    rnd = random.Random(seed)
    while True:
        hull = point_hull(list({(rnd.randint(-size, size), rnd.randint(-size, size)) for _ in range(3 * n)}))
        if len(hull) >= 3:
            break
    hull = [tuple(Q(c) for c in p) for p in hull]
    m = len(hull)
    if sum(hull[i][0] * hull[(i + 1) % m][1] - hull[(i + 1) % m][0] * hull[i][1] for i in range(m)) < 0:
        hull.reverse()
    arcs, points = [], []
    for i in range(m):
        A, B = hull[i], hull[(i + 1) % m]
        points.append([_s(A[0]), _s(A[1])])
        if rnd.random() < p_arc:
            dx, dy = B[0] - A[0], B[1] - A[1]
            s = Q(rnd.randint(1, 40), 10)   # centre M + s J(B - A), on the inner side
            c = ((A[0] + B[0]) / 2 - s * dy, (A[1] + B[1]) / 2 + s * dx)
            arcs.append({"center": [_s(c[0]), _s(c[1])], "from": [_s(A[0]), _s(A[1])], "to": [_s(B[0]), _s(B[1])]})
    return {"arcs": arcs, "points": points}


def _quarters(r, cx=0, cy=0):
    P = [(r, 0), (0, r), (-r, 0), (0, -r)]
    return [{"center": [_s(cx), _s(cy)], "from": [_s(cx + P[i][0]), _s(cy + P[i][1])],
             "to": [_s(cx + P[(i + 1) % 4][0]), _s(cy + P[(i + 1) % 4][1])]} for i in range(4)]


STADIUM_ARCS = {"name": "stadium (arcs)", "arcs": [
    {"center": [1, 0], "from": [1, -1], "to": [2, 0]}, {"center": [1, 0], "from": [2, 0], "to": [1, 1]},
    {"center": [-1, 0], "from": [-1, 1], "to": [-2, 0]}, {"center": [-1, 0], "from": [-2, 0], "to": [-1, -1]}]}

ALGEBRAIC_GP = {"name": "algebraic GP", "arcs": [
    {"center": ["sqrt(2)/3", "1/5"], "from": ["sqrt(2)/3 + 1", "1/5"], "to": ["sqrt(2)/3", "6/5"]},
    {"center": [-1, 0], "from": [-2, 1], "to": [-2, -1]}],
    "points": [[0, -2], ["5/2", "-3/2"], [1, "-1/3"]]}


# ------------------------------------------------------------ (1) disk

@pytest.mark.parametrize("arcs", [
    _quarters(1),
    # radius sqrt(2), three arcs (one of 180 - epsilon is not allowed: 90 + 90 + 180 split 90/90)
    [{"center": [0, 0], "from": [1, -1], "to": [1, 1]}, {"center": [0, 0], "from": [1, 1], "to": [-1, 1]},
     {"center": [0, 0], "from": [-1, 1], "to": [-1, -1]}, {"center": [0, 0], "from": [-1, -1], "to": [1, -1]}],
    # an algebraic centre: the whole disk translated by (sqrt 3, 1/7)
    [{k: [f"{a[k][0]} + sqrt(3)", f"{a[k][1]} + 1/7"] for k in ("center", "from", "to")} for a in _quarters(2)],
])
def test_disk_every_orientation_is_frictional(arcs):
    # p - q = (r + r) n through the common centre: D = 0, d = 2r > 0, so
    # |D| < mu d for every mu > 0 and every theta; the built-in (rational
    # curve) disk agrees
    h = _hull({"arcs": arcs})
    ref = convex_hull(load_builtin("disk"))
    for mu in ("1/1000", "1/4", "3"):
        F = frictional_orientations(h, mu)
        assert F.full and _same_F(F, frictional_orientations(ref, mu))
    assert frictional_orientations(h, 0).is_empty()
    g = grasp_function(h)
    assert g.pieces[0].full and deterministic_map(g, frictional_orientations(h, "1/4")) == g
    b = theorem3_bounds(h)
    assert b.mu_disk == 0 and b.alpha1 is None and b.to_json() == theorem3_bounds(ref).to_json()


# ------------------------------------------------------------ (2) stadium

@pytest.mark.parametrize("mu", ["1/4", "1/10", "7/9", "1", "3/2", "123/100"])
def test_stadium_arcs_equal_rational_curves_exactly(mu):
    ha, hr = _hull(STADIUM_ARCS), convex_hull(load_builtin("stadium"))
    Fa, Fr = frictional_orientations(ha, mu), frictional_orientations(hr, mu)
    assert _same_F(Fa, Fr)
    ga, gr = grasp_function(ha), grasp_function(hr)
    assert ga == gr
    for reading in ("path", "literal"):
        assert deterministic_map(ga, Fa, reading) == deterministic_map(gr, Fr, reading)
    for reading in ("wedge", "interval"):
        na, nr = NondeterministicMap(ga, Fa, reading), NondeterministicMap(gr, Fr, reading)
        assert na.upper == nr.upper and na.lower == nr.lower


@pytest.mark.parametrize("mu", [Q(1, 4), Q(1, 10), Q(7, 9), Q(99, 100)])
def test_stadium_F_by_hand(mu):
    # on the semicircle pair p - q = w + 2 n with w = (2, 0), |w| = R = 2:
    # |D| / d = 2|sin psi| / (2 cos psi + 2) = tan(|psi| / 2), psi = theta - 90:
    # F = (90 - 2 atan mu, 90 + 2 atan mu) and its half-turn (the flat sides
    # are flush at 0 and 180, never frictional for mu < 1)
    F = frictional_orientations(_hull(STADIUM_ARCS), mu)
    lo = Orientation(2 * mu, 1 - mu * mu)           # 90 - 2 atan(mu): (sin 2a, cos 2a) ~ (2 mu, 1 - mu^2)
    hi = Orientation(-2 * mu, 1 - mu * mu)
    assert [(a, b) for a, b in F] == [(lo, hi), (lo.plus_pi(), hi.plus_pi())]


def test_stadium_bounds_equal_rational_curves():
    ja = theorem3_bounds(_hull(STADIUM_ARCS)).to_json()
    assert ja == theorem3_bounds(convex_hull(load_builtin("stadium"))).to_json()
    # sup tan(|psi|/2) over |psi| < 90 degrees: mu_disk = 1
    assert ja["mu_disk"] == "1"


# ------------------------------------------------------------ (3) algebraic centre, oracle

def _mp_ratio_sup(hull, n=20000, digits=30):
    """sup of |D| / d by mpmath sampling from the hull's input data (the
    crosscheck geometry: candidates from vertices, arc end-points, c +- r n)."""
    geom = _Geometry(hull, int(digits * 3.33) + 40)
    best = mpmath.mpf(0)
    with mpmath.workdps(digits):
        for k in range(n):
            th = 2 * mpmath.pi * (k + mpmath.mpf(1) / 3) / n
            nx, ny = mpmath.sin(th), mpmath.cos(th)
            pts = geom.candidates(nx, ny)
            hs = [x * nx + y * ny for x, y in pts]
            p, q = pts[hs.index(max(hs))], pts[hs.index(min(hs))]
            vx, vy = p[0] - q[0], p[1] - q[1]
            best = max(best, abs(vx * ny - vy * nx) / (vx * nx + vy * ny))
    return best


@pytest.mark.parametrize("mu", ["1/4", "1/10", "3/5", "2", "1/100"])
def test_algebraic_centre_against_the_50_digit_oracle(mu):
    h = _hull(ALGEBRAIC_GP)
    assert h.has_circles() and {"circle-circle", "circle-vertex", "vertex-circle"} <= {
        e.kind for e in __import__("exactgrasp.mechanics.diameter", fromlist=["x"]).contact_events(h)}
    F = frictional_orientations(h, mu)
    rep = crosscheck_frictional(h, F, mu)
    assert rep.ok and rep.n_samples >= 100, rep


def test_algebraic_centre_bounds_against_sampling():
    h = _hull(ALGEBRAIC_GP)
    b = theorem3_bounds(h)
    md = as_real(b.mu_disk)
    sampled = _mp_ratio_sup(h)
    # the exact supremum is above every sample and within the sampling error
    # (here it sits at a kink, a flush edge: |(D/d)'| = |R d - d^2 - D^2| / d^2
    # is about 2.4 there and the samples are 3.1e-4 rad apart)
    assert float(md) >= float(sampled) - 1e-20 and float(md) - float(sampled) < 1e-3
    # and F_mu = S^1 exactly for mu above it, not below (exact tests)
    above = rational_between(md, md + Q(1, 10 ** 6))
    below = rational_between(md - Q(1, 10 ** 6), md)
    assert frictional_orientations(h, above).full and not frictional_orientations(h, below).full
    # the critical friction (Figure 13, closure reading): the fixed points in
    # the closure of F appear exactly as mu passes it
    mc = as_real(b.mu_critical)
    from exactgrasp.mechanics import fixed_points_frictional
    assert fixed_points_frictional(h, rational_between(mc, mc + Q(1, 10 ** 6)))
    assert not fixed_points_frictional(h, rational_between(mc - Q(1, 10 ** 6), mc))


# ------------------------------------------------------------ (4) random GP parts

@pytest.mark.parametrize("seed", range(6))
def test_random_rational_radius_gp_equals_rational_curves(seed):
    arcs, curves = rational_radius_gp(seed)
    ha, hc = _hull(arcs), _hull(curves)
    assert ha.has_circles()
    ga, gc = grasp_function(ha), grasp_function(hc)
    assert ga == gc
    rnd = random.Random(100 + seed)
    for _ in range(2):
        mu = Q(rnd.randint(1, 40), rnd.randint(2, 40))
        Fa, Fc = frictional_orientations(ha, mu), frictional_orientations(hc, mu)
        assert _same_F(Fa, Fc), mu
        assert deterministic_map(ga, Fa) == deterministic_map(gc, Fc)
    assert theorem3_bounds(ha).to_json() == theorem3_bounds(hc).to_json()


@pytest.mark.parametrize("seed", range(10))
def test_random_bisector_gp_against_the_oracle(seed):
    rnd = random.Random(seed)
    h = _hull(bisector_gp(seed))
    mu = Q(rnd.randint(1, 30), rnd.randint(2, 40))
    F = frictional_orientations(h, mu)
    rep = crosscheck_frictional(h, F, mu)
    assert rep.ok and rep.n_samples > 50, rep
    # mu_disk: F is the whole circle just above it and not just below
    md = as_real(theorem3_bounds(h).mu_disk)
    assert frictional_orientations(h, rational_between(md, md + Q(1, 10 ** 8))).full
    if md > 0:
        assert not frictional_orientations(h, rational_between(md - Q(1, 10 ** 8), md)).full


def test_tiny_and_huge_circle_parts():
    # the same bisector part scaled by 10^-9 and 10^9: F is scale invariant
    base = bisector_gp(3)

    def scaled(k):
        def sc(p):
            return [_s(Q(p[0]) * k), _s(Q(p[1]) * k)]
        return {"arcs": [{key: sc(a[key]) for key in ("center", "from", "to")} for a in base["arcs"]],
                "points": [sc(p) for p in base["points"]]}
    Fs = [frictional_orientations(_hull(d), "2/7") for d in (base, scaled(Q(1, 10 ** 9)), scaled(10 ** 9))]
    assert _same_F(Fs[0], Fs[1]) and _same_F(Fs[0], Fs[2])


# ------------------------------------------------------------ (5) CLI

def test_cli_friction_bounds_grasp_plan_on_circle_parts(tmp_path, capsys):
    p = tmp_path / "gp.json"
    p.write_text(json.dumps(ALGEBRAIC_GP))
    code, out, err = run(capsys, "frictional", str(p), "--mu", "1/4", "--json")
    assert code == 0 and "Traceback" not in err, err
    F = frictional_orientations(_hull(ALGEBRAIC_GP), "1/4")
    assert [i["start"] for i in json.loads(out)["intervals"]] == [str(a) for a, _ in F]
    code, out, err = run(capsys, "bounds", str(p), "--json")
    assert code == 0 and "Traceback" not in err, err
    assert json.loads(out)["mu_disk"] == str(theorem3_bounds(_hull(ALGEBRAIC_GP)).mu_disk)
    code, out, err = run(capsys, "grasp", str(p), "--model", "deterministic", "--mu", "1/4", "--json")
    assert code == 0, err
    code, out, err = run(capsys, "plan", str(p), "--model", "deterministic", "--mu", "1/10", "--json")
    assert code == 0, err
    assert json.loads(out)["verified"]


def test_cli_check_covers_circle_arcs(tmp_path, capsys):
    p = tmp_path / "gp.json"
    p.write_text(json.dumps(ALGEBRAIC_GP))
    code, out, err = run(capsys, "frictional", str(p), "--mu", "3/5", "--check", "--json")
    assert code == 0, err
    check = json.loads(out)["check"]
    assert check["ok"] and check["samples"] > 100 and check["lemma1_bound_checks"] > 0


# ------------------------------------------------------------ simulate

def test_simulation_polygon_samples_circle_arcs():
    import math
    from exactgrasp.simulation.outline import simulation_polygon
    h = _hull(STADIUM_ARCS)
    sim = simulation_polygon(h, facet_deg=1.0)
    assert sim.kind == "sampled" and not sim.is_part
    # 180 degrees of normal per semicircle at 1 degree: 181 samples each
    assert 300 <= sim.n_vertices <= 370
    for x, y in sim.hull.vertices():
        x, y = float(x), float(y)
        # every vertex on the stadium's boundary: a semicircle about (+-1, 0)
        # of radius 1 (|x| >= 1) or a flat side y = +-1
        dist = abs(math.hypot(abs(x) - 1, y) - 1) if abs(x) >= 1 else abs(abs(y) - 1)
        assert dist < 1e-8, (x, y)


def test_cli_simulate_circle_part(tmp_path, capsys):
    pytest.importorskip("pymunk")
    p = tmp_path / "gp.json"
    p.write_text(json.dumps(ALGEBRAIC_GP))
    code, out, err = run(capsys, "simulate", str(p), "--start", "10", "--mu", "1/4", "--json", "--quiet")
    assert code == 0, err
    rep = json.loads(out)
    assert rep["polygon"]["kind"] == "sampled" and rep["converged"]


def test_mu_disk_at_an_interior_extremum_of_a_circle_event():
    # a random GP part (found by scanning seeds) whose sup |D| / d is reached
    # inside a circle-circle event, at w.n = -|w|^2 / R: mu_disk is then
    # |w| / sqrt(R^2 - |w|^2) (not an end value); the sup is smooth there, so
    # the mpmath sampling comes within the square of its step
    from exactgrasp.mechanics import circle_friction as C
    from exactgrasp.mechanics.diameter import contact_events
    h = _hull(bisector_gp(31, n=6, size=10))
    md = as_real(theorem3_bounds(h).mu_disk)
    interior = [as_real(c) for e in contact_events(h) if C.is_circle_event(e) for c in C.critical_ratios(e)]
    assert md in interior and not md.is_rational()
    sampled = _mp_ratio_sup(h)
    assert float(md) >= float(sampled) - 1e-20 and float(md) - float(sampled) < 1e-6
    assert frictional_orientations(h, rational_between(md, md + Q(1, 10 ** 9))).full
    assert not frictional_orientations(h, rational_between(md - Q(1, 10 ** 9), md)).full


def test_F_grows_with_mu_on_circle_parts():
    # |D| < mu d is monotone in mu: every arc of F at a smaller mu lies in
    # an arc of F at a larger one (exact containment)
    from exactgrasp.numbers.orientation import ccw_between, ccw_precedes
    h = _hull(bisector_gp(5))
    Fs = [frictional_orientations(h, mu) for mu in (Q(1, 20), Q(1, 7), Q(1, 3), Q(5, 6))]
    assert not Fs[0].is_empty() and sum(len(F) for F in Fs) > 4

    def inside(a, b, c, d):  # (a, b) within (c, d), counter-clockwise from c
        return (ccw_between(c, a, d) and (ccw_between(c, b, d) or b == d)
                and (b == d or ccw_precedes(c, a, b)))
    for small, big in zip(Fs, Fs[1:]):
        for a, b in small:
            assert big.full or any(inside(a, b, c, d) for c, d in big), (a, b)


@settings(max_examples=12, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 10 ** 6), n=st.integers(3, 9), p_arc=st.sampled_from([0.3, 0.6, 1.0]),
       num=st.integers(1, 60), den=st.integers(1, 60))
def test_hypothesis_gp_parts_F_against_the_oracle(seed, n, p_arc, num, den):
    mu = Q(num, den)
    h = _hull(bisector_gp(seed, n=n, p_arc=p_arc, size=30))
    F = frictional_orientations(h, mu)
    rep = crosscheck_frictional(h, F, mu)
    assert rep.ok, rep
    # Gamma_d (path reading) is the identity on F
    gd = deterministic_map(grasp_function(h), F)
    for a, b in list(F)[:3]:
        t = orientation_between(a, b)
        assert gd(t) == t


def test_circle_facing_a_rational_curve_is_computed_and_equals_its_twin(tmp_path, capsys):
    # the upper half of the ellipse (3 cos, 2 sin) faces the lower half of the
    # circle of radius 2 (mechanics/curve_friction.py); the same circle as a
    # rational curve goes through the arc-arc eliminations: equal exactly
    part = {"name": "mix", "curves": [{"x": "3*(1-t**2)/(1+t**2)", "y": "4*t/(1+t**2)", "t": [0, 1]},
                                      {"x": "-3*(1-t**2)/(1+t**2)", "y": "4*t/(1+t**2)", "t": [0, 1]}],
            "arcs": [{"center": [0, 0], "from": [-2, 0], "to": [0, -2]},
                     {"center": [0, 0], "from": [0, -2], "to": [2, 0]}]}
    twin = {"name": "mix", "curves": part["curves"] + [
        {"x": "2*(1-t**2)/(1+t**2)", "y": "-4*t/(1+t**2)", "t": [0, 1]},
        {"x": "-2*(1-t**2)/(1+t**2)", "y": "-4*t/(1+t**2)", "t": [0, 1]}]}
    p, q = tmp_path / "mix.json", tmp_path / "twin.json"
    p.write_text(json.dumps(part))
    q.write_text(json.dumps(twin))
    for argv in (("frictional", "--mu", "1/4", "--json"), ("bounds", "--json"),
                 ("grasp", "--model", "deterministic", "--mu", "1/4", "--json")):
        code, out, err = run(capsys, argv[0], str(p), *argv[1:])
        assert code == 0, err
        code, out2, err = run(capsys, argv[0], str(q), *argv[1:])
        assert code == 0, err
        a, b = json.loads(out), json.loads(out2)
        if argv[0] == "bounds":
            for k in ("mu1", "mu2", "mu_disk", "mu_critical", "mu_critical_interior"):
                assert (a[k] in (None, "none", "inf")) == (b[k] in (None, "none", "inf")), k
                if a[k] not in (None, "none", "inf"):
                    assert a[k + "_float"] == b[k + "_float"], k
        else:
            key = "intervals" if argv[0] == "frictional" else "pieces"
            assert len(a[key]) == len(b[key]) and a[key] and all(
                abs(x["start_deg"] - y["start_deg"]) < 1e-12 for x, y in zip(a[key], b[key]))
    ha, hb = _hull(part), _hull(twin)
    Fa, Fb = frictional_orientations(ha, "1/4"), frictional_orientations(hb, "1/4")
    assert [(a, b) for a, b in Fa] == [(a, b) for a, b in Fb]
