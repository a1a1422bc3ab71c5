"""The arc-chain dual (exactgrasp/duality/arcchain.py, docs/duality.md):
every dual it returns checked against an independent 50-digit support-function
oracle (mpmath, straight from the part file's numbers, no hull or grasp code),
sizes that stay small as the number of pieces grows, and hypothesis properties
over random step-ramp functions including the awkward cases (steps of exactly
180 degrees, fixed points exactly 90 degrees from an end, tiny steps)."""
import json
import math
import random
from fractions import Fraction as Q

import mpmath
import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from exactgrasp.duality import StepRampInputError, dual, feasibility, gamma_d_of, validate
from exactgrasp.duality.arcchain import simplest_between
from exactgrasp.mechanics.steps import Piece, StepRampFunction
from exactgrasp.numbers import Orientation
from exactgrasp.parts.expr import parse_number
from exactgrasp.parts.loader import part_from_dict

mp = mpmath.mp


# ------------------------------------------------------------- generators

def _dir(deg, den=2 ** 24):
    t = math.radians(deg)
    return Orientation(round(math.cos(t) * den), round(math.sin(t) * den))


def synthetic(rnd, k, den=2 ** 24, kinds=("int", "int", "dec", "inc", "both")):
    """A valid pi-periodic step-ramp function with about k pieces per half
    turn on rational directions (breakpoints rounded to 1/den)."""
    cuts = sorted(rnd.sample(range(1, 180 * 1000), k - 1))
    bounds = [0] + [c / 1000 for c in cuts] + [180]
    half = []
    for lo, hi in zip(bounds, bounds[1:]):
        kind = rnd.choice(kinds) if hi - lo > 0.01 else "int"
        w = hi - lo
        if kind == "int":
            half.append(("step", lo, hi, lo + w * rnd.uniform(0.05, 0.95)))
        elif kind == "dec":
            m = lo + w * rnd.uniform(0.2, 0.8)
            half += [("step", lo, m, m), ("ramp", m, hi, None)]
        elif kind == "inc":
            m = lo + w * rnd.uniform(0.2, 0.8)
            half += [("ramp", lo, m, None), ("step", m, hi, m)]
        else:
            m1, m2 = lo + w * rnd.uniform(0.1, 0.45), lo + w * rnd.uniform(0.55, 0.9)
            half += [("step", lo, m1, m1), ("ramp", m1, m2, None), ("step", m2, hi, m2)]
    return validate(StepRampFunction(_both_halves(half, den)))


def _both_halves(half, den=2 ** 24):
    """The pieces of a half turn (degrees in [0, 180]) and the same pieces
    turned by pi.  The second half is built with Orientation.plus_pi, not
    from float degrees plus 180: (d + 180) - 180 != d in floats, and at fine
    roundings (den = 10**30) the two halves would then differ."""
    cache = {}

    def O(d):
        if d >= 180:
            return O(d - 180).plus_pi()
        if d not in cache:
            cache[d] = _dir(d, den)
        return cache[d]

    first = []
    for kind, lo, hi, f in half:
        s, e = O(lo), O(hi)
        fx = None if f is None else (s if f == lo else e if f == hi else O(f))
        first.append(Piece(kind, s, e, fx))
    turned = [Piece(p.kind, p.start.plus_pi(), p.end.plus_pi(), None if p.fixed is None else p.fixed.plus_pi())
              for p in first]
    return first + turned


def expected_feasible(g) -> bool:
    """The closure theorem's conditions read off the pieces, written out
    here independently of exactgrasp.duality.feasibility: every decreasing
    step (fixed point at its end) is followed by a ramp, every increasing
    step (fixed point at its start) follows one, and there is an interior
    step or both a decreasing and an increasing one."""
    ps = g.pieces
    kinds = set()
    for i, p in enumerate(ps):
        if p.kind != "step":
            continue
        if p.fixed == p.end:
            kinds.add("dec")
            if ps[(i + 1) % len(ps)].kind != "ramp":
                return False
        elif p.fixed == p.start:
            kinds.add("inc")
            if ps[i - 1].kind != "ramp":
                return False
        else:
            kinds.add("int")
    return "int" in kinds or {"dec", "inc"} <= kinds


# ---------------------------------------------------- the 50-digit oracle

def _mpf(s):
    """A part-file number string at 60 digits (read by the whitelisted parser)."""
    return _exact_to_mpf(parse_number(s))


def _exact_to_mpf(v):
    if isinstance(v, (int, Q)):
        q = Q(v)
        with mp.workdps(60):
            return mp.mpf(q.numerator) / q.denominator
    # an irrational Real: the midpoint of a ball of relative radius 2^-220
    b = v._ball(220)
    with mp.workdps(70):
        return mp.mpf(b.mid().str(70, radius=False))


def support_oracle(part_json, conv=None):
    """h(theta) of the part file's hull as a function of theta (mpmath):
    max over corners of p . n and over arcs of c . n + r where n lies in
    the arc's normal range, else its end-points (a convex body's support
    function is the max of its features' supports)."""
    num = conv or _mpf  # conv: for exact numbers instead of part-file strings
    corners = [(num(x), num(y)) for x, y in part_json["points"]]
    arcs = []
    for a in part_json["arcs"]:
        c = tuple(num(v) for v in a["center"])
        f = tuple(num(v) for v in a["from"])
        t = tuple(num(v) for v in a["to"])
        r = mp.sqrt((f[0] - c[0]) ** 2 + (f[1] - c[1]) ** 2)
        a0 = mp.atan2(f[1] - c[1], f[0] - c[0])
        a1 = mp.atan2(t[1] - c[1], t[0] - c[0])
        span = (a1 - a0) % (2 * mp.pi)
        arcs.append((c, r, a0, span, f, t))

    def h(theta):
        n = (mp.sin(theta), mp.cos(theta))
        best = max(p[0] * n[0] + p[1] * n[1] for p in corners) if corners else -mp.inf
        phi = mp.atan2(n[1], n[0])  # the normal's polar angle
        for c, r, a0, span, f, t in arcs:
            if (phi - a0) % (2 * mp.pi) <= span:
                v = c[0] * n[0] + c[1] * n[1] + r
            else:
                v = max(f[0] * n[0] + f[1] * n[1], t[0] * n[0] + t[1] * n[1])
            best = max(best, v)
        return best
    return h


def check_against_oracle(g, r, samples=5):
    """The dual's width 2h (centrally symmetric) is constant on every ramp,
    strictly decreasing towards each step's fixed point and increasing away
    from it -- the definition of the grasp function, checked at 50 digits."""
    assert r.verified
    check_support(g, support_oracle(r.part_json), samples)


def check_support(g, h, samples=5):
    """:func:`check_against_oracle` for a support function h (mpmath)."""
    with mp.workdps(50):
        for p in g.pieces[: len(g.pieces) // 2]:
            # angles of the exact end-points (the float ones are too coarse)
            u = mp.atan2(_exact_to_mpf(p.start.y), _exact_to_mpf(p.start.x))
            v = u + ((mp.atan2(_exact_to_mpf(p.end.y), _exact_to_mpf(p.end.x)) - u) % (2 * mp.pi))
            ts = [u + (v - u) * (i + 1) / (samples + 1) for i in range(samples)]
            hs = [h(t) for t in ts]
            # symmetry: h(theta + pi) = h(theta)
            assert abs(h(ts[0] + mp.pi) - hs[0]) < mp.mpf(10) ** -40
            if p.kind == "ramp":
                assert max(hs) - min(hs) < mp.mpf(10) ** -40 * max(hs)
                continue
            a = mp.atan2(_exact_to_mpf(p.fixed.y), _exact_to_mpf(p.fixed.x))
            a = u + ((a - u) % (2 * mp.pi))
            if p.fixed == p.end:
                a = v
            for (t1, h1), (t2, h2) in zip(zip(ts, hs), zip(ts[1:], hs[1:])):
                if t2 <= a:
                    assert h2 < h1, ("not falling towards the fixed point", p)
                elif t1 >= a:
                    assert h2 > h1, ("not rising away from the fixed point", p)


# ------------------------------------------------------------------ tests

def test_simplest_between_examples():
    assert simplest_between(Q(31, 100), Q(34, 100)) == Q(1, 3)
    assert simplest_between(Q(1), Q(1)) == 1
    assert simplest_between(Q(355, 113), Q(355, 113)) == Q(355, 113)
    assert simplest_between(Q(314, 100), Q(315, 100)) == Q(22, 7)


@given(st.fractions(min_value=Q(1, 500), max_value=100, max_denominator=500),
       st.fractions(min_value=0, max_value=1, max_denominator=500))
@settings(max_examples=200, deadline=None)
def test_simplest_between_is_simplest(lo, w):
    hi = lo + w
    s = simplest_between(lo, hi)
    assert lo <= s <= hi
    # no rational with a smaller denominator lies in [lo, hi]
    for d in range(1, s.denominator):
        k = math.ceil(lo * d)
        assert not Q(k, d) <= hi


def test_hand_made_needs_correction_and_oracle():
    # steps [0, 90) -> 20 and [90, 180) -> 150: cos 20/cos 70 * cos 60/cos 30 != 1
    ps = []
    O = {d: _dir(d) for d in (0, 20, 90, 150)}
    for turn in (False, True):
        f = (lambda o: o.plus_pi()) if turn else (lambda o: o)
        ps += [Piece("step", f(O[0]), f(O[90]), f(O[20])), Piece("step", f(O[90]), f(O[0].plus_pi()), f(O[150]))]
    g = validate(StepRampFunction(ps))
    r = dual(g)
    assert r.construction == "arc-chain" and not r.closes and r.verified
    assert all(isinstance(t, (int, Q)) for t in r.chain.distances) and r.chain.closes()
    check_against_oracle(g, r)


@pytest.mark.parametrize("seed", range(6))
def test_random_synthetic_against_oracle(seed):
    rnd = random.Random(seed)
    g = synthetic(rnd, rnd.randint(2, 9))
    r = dual(g, construction="arc-chain")
    assert r.feasible == expected_feasible(g)
    if r.feasible:
        check_against_oracle(g, r)
        assert r.sizes["max_degree"] <= 2  # rational directions: one square root


def test_sizes_do_not_grow_with_pieces():
    """Degree 2 and bounded bits for 4 to 60 pieces per half turn (the
    projection-chain's bits grew linearly with the number of links)."""
    bits = {}
    for k in (4, 20, 60):
        rnd = random.Random(k)
        g = synthetic(rnd, k, kinds=("int",))
        r = dual(g, construction="arc-chain")
        assert r.verified and r.sizes["max_degree"] <= 2
        bits[k] = r.sizes["max_bits"]
    # inputs have 24-bit directions: outputs stay within a fixed multiple
    assert max(bits.values()) < 260, bits
    assert bits[60] < 2 * bits[4] + 80, bits


@pytest.mark.parametrize("half", [
    [("step", 0, 180, 90)],                      # one step of exactly 180 deg, fixed point 90 deg from both ends
    [("step", 0, 180, 100)],                     # the paper's triangle does not exist (100 > 90)
    [("step", 0, 120, 30), ("step", 120, 180, 179.999)],
    [("step", 0, 0.001, 0.0005), ("step", 0.001, 180, 90)],   # a tiny step
    [("step", 0, 50, 50), ("ramp", 50, 80, None), ("step", 80, 110, 80), ("step", 110, 150, 150),
     ("ramp", 150, 180, None)],                  # only decreasing and increasing steps
    [("ramp", 0, 10, None), ("step", 10, 100, 10), ("step", 100, 175, 175), ("ramp", 175, 180, None)],
    [("step", 0, 170, 85), ("ramp", 170, 180, None)],  # an interior step between ramps
])
def test_awkward_inputs(half):
    g = validate(StepRampFunction(_both_halves(half)))
    r = dual(g, construction="arc-chain")
    assert r.feasible and r.verified, r.reason
    check_against_oracle(g, r)


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow], derandomize=True)
@given(seed=st.integers(0, 10 ** 6), k=st.integers(1, 7), den=st.sampled_from([2 ** 8, 2 ** 24, 10 ** 30]))
def test_property_feasible_iff_theorem_and_verified(seed, k, den):
    rnd = random.Random(seed)
    try:
        g = synthetic(rnd, k + 1, den=den)
    except (ValueError, StepRampInputError):
        # coarse rounding (den = 2**8 only) collapsed a tiny piece
        assert den == 2 ** 8
        return
    r = dual(g, construction="arc-chain")
    assert r.feasible == expected_feasible(g) == feasibility(g)[0]
    if r.feasible:
        assert r.verified and r.gamma_dual == g


def test_curved_input_and_paper_closing_input():
    # the 3 x 2 ellipse at mu = 1/4 (Figure 8): the paper's chain closes; the
    # arc-chain gives another verified dual of the same function
    e = part_from_dict({"ellipse": {"a": 3, "b": 2}})
    g = gamma_d_of(e, "1/4")
    r = dual(g, construction="arc-chain")
    assert r.verified and r.construction == "arc-chain"
    check_against_oracle(r.gamma, r)
    # an ellipse at mu = 1/10: irrational breakpoints
    g = gamma_d_of(part_from_dict({"ellipse": {"a": 5, "b": 2}}), "1/10")
    r = dual(g, construction="arc-chain")
    assert r.verified
    check_against_oracle(r.gamma, r, samples=3)


def test_dual_file_reads_back_and_every_arc_is_checked():
    rnd = random.Random(11)
    g = synthetic(rnd, 6)
    r = dual(g)
    text = r.to_part_file_json()
    spec = part_from_dict(json.loads(text))
    assert len(spec.arcs) == len(r.part_json["arcs"])
    # arcs about O are exactly the ramps (one per ramp)
    about_o = [a for a in spec.arcs if a.center == (0, 0)]
    assert len(about_o) == len(g.ramps())


@pytest.mark.parametrize("seed", [21, 22, 23])
def test_every_feature_of_the_dual_is_on_its_hull(seed):
    """The dual is convex as written: the exact hull of its part file keeps
    every corner as a vertex and every arc as a circular piece (nothing is
    swallowed), so the file describes the GP part itself, not a superset."""
    from exactgrasp.parts.hull import convex_hull
    g = synthetic(random.Random(seed), 5)
    r = dual(g, construction="arc-chain")
    assert r.verified
    items = convex_hull(r.part_spec).boundary()
    verts = [it[1] for it in items if it[0] == "vertex"]
    circles = [it[1] for it in items if it[0] == "circle"]
    assert len(verts) == len(r.part_spec.points) and set(verts) == set(r.part_spec.points)
    assert len(circles) == len(r.part_spec.arcs)


def test_high_degree_breakpoints_run_under_the_budget_not_refused():
    """A cubic-and-circle part whose Gamma_d has breakpoints of degree 5 is
    not refused by degree: the dual is built and verified in a child under
    the CPU budget (it used to need more than 1 CPU s; since the
    construction's checks keep cross-field differences as pairs it fits
    under a small budget).  A budget too small for an input (the degree-6
    synthetic row of benchmark family (f), about 9 CPU s) is said in one
    line (feasible, nothing handed out, never an unverified part)."""
    import sys
    from pathlib import Path
    sys.path.insert(0, str(Path(__file__).parent))
    from test_stress import random_part
    from test_duality_degree import _f_row
    from exactgrasp.duality.dual import breakpoint_degree
    g = gamma_d_of(part_from_dict(random_part(0)), "1/10")
    assert breakpoint_degree(g) == 5
    r = dual(g, verify_budget_s=60)
    assert r.feasible and r.verified and r.part_json is not None
    check_against_oracle(g, r, samples=3)
    g6 = _f_row("6")
    assert breakpoint_degree(g6) == 6
    r = dual(g6, verify_budget_s=1)
    assert r.feasible and not r.verified and r.part_json is None and r.part_spec is None
    assert "budget" in r.reason and "degree 6" in r.reason and "out of reach" not in r.reason


def test_ellipse_with_a_vertex_verified_within_a_small_budget():
    """An ellipse with an extra vertex: breakpoints of degree 2 in many
    different quadratic fields.  Its verification used to be out of reach
    (it ran into a 2 s CPU budget); the rational-slope filter of
    numbers.orientation.slope brings it under a second of CPU, and the
    dual is verified (also by the 50-digit oracle)."""
    part = part_from_dict({"ellipse": {"a": "7/3", "b": "6"}, "points": [["56/15", "4/7"]]})
    g = gamma_d_of(part, "2/5")
    r = dual(g, verify_budget_s=30)
    assert r.feasible and r.verified and r.convex and r.part_json is not None
    assert r.timings["cpu_s"] < 10
    check_against_oracle(g, r, samples=3)


def test_conic_arc_facing_a_vertex_degree_three_dual_verified():
    """docs/duality.md, "Sizes": a parabola arc facing a vertex at mu = 1/10
    has Gamma_d breakpoints of degree 3 (not 2 as for the ellipse); dual()
    builds the arc-chain dual and verifies it: the read-back file's
    zero-friction grasp function has exactly the input's breakpoints, and
    the dual's coordinates have degree 2k = 6 (one square root over the
    breakpoint slopes' field)."""
    from exactgrasp.duality.dual import breakpoint_degree
    part = part_from_dict({"curves": [{"x": "t", "y": "t**2/2 - 1", "t": [-1, 1]}], "points": [[-1, -1], [0, 1]]})
    g = gamma_d_of(part, "1/10")
    assert breakpoint_degree(g) == 3
    r = dual(g)
    assert r.feasible and r.verified and r.construction == "arc-chain" and not r.closes
    assert r.sizes["max_degree"] == 6
    # independent: the written file read back and its Gamma recomputed here
    from exactgrasp.mechanics.grasp import grasp_function
    back = grasp_function(part_from_dict(json.loads(r.to_part_file_json())))
    assert back == r.gamma
    assert set(p.start for p in back.pieces) == set(p.start for p in r.gamma.pieces)


def test_cli_dual_of_a_part_whose_gamma_d_is_the_identity(capsys):
    """At mu = 100 F is the whole circle: one line naming the part and the
    reason (not a complaint about a 'pieces' field the part file has not)."""
    from support import run
    code, o, e = run(capsys, "dual", "triangle", "--mu", "100")
    assert code == 2 and o == "" and len(e.strip().splitlines()) == 1
    assert "triangle" in e and "identity" in e and "pieces" not in e
