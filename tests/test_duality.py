"""Theorem 2 (friction/curvature duality), exactly: the paper's examples
(Figure 8: the 3 x 2 ellipse at mu = 1/4; Figure 6 on a quadrilateral), the
closure theorem of docs/duality.md on hand-made step-ramp functions, input
validation, and hypothesis properties over random rational polygons and mu."""
import json
import math
import os
import random
import subprocess
import sys
from fractions import Fraction as Q
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

import exactgrasp
from exactgrasp.duality import (CORRECTED, StepRampInputError, NotMonotoneError, dual, feasibility, from_pieces_json,
                                gamma_d_of, paper_closes, symmetral)
from exactgrasp.mechanics.grasp import grasp_function
from exactgrasp.mechanics.steps import Piece, StepRampFunction
from exactgrasp.numbers import Orientation
from exactgrasp.parts.hull import point_hull
from exactgrasp.parts.loader import load_part, loads_part, part_from_dict

from support import assert_one_line_error, run

DATA = Path(exactgrasp.__file__).parent / "data"
ROOT = Path(__file__).resolve().parent.parent


def _deg(d):
    """A rational direction within 1e-6 deg of d degrees (exact afterwards)."""
    t = math.radians(d)
    return Orientation(round(math.cos(t) * 2 ** 20), round(math.sin(t) * 2 ** 20))


def _periodic(half):
    """A pi-periodic StepRampFunction from half-turn pieces (kind, lo, hi, fixed) in degrees."""
    cache = {}

    def O(d):
        if d not in cache:
            cache[d] = _deg(d) if d < 180 else cache.setdefault(d - 180, _deg(d - 180)).plus_pi()
        return cache[d]

    ps = []
    for turn in (0, 180):
        for kind, lo, hi, f in half:
            ps.append(Piece(kind, O(lo + turn), O(hi + turn), None if f is None else O(f + turn)))
    return StepRampFunction(ps)


# ----------------------------------------------------------- Figure 1 / 8

def test_figure8_ellipse_dual_is_the_papers_and_verified():
    e = load_part(DATA / "ellipse-3x2.json")
    gd = gamma_d_of(e, "1/4")
    r = dual(gd)
    assert r.feasible and r.verified and r.closes and r.construction == "paper"
    # 4 steps and 4 ramps; the dual has 4 arcs about O and 8 vertices, rational
    assert len(gd.steps()) == 4 and len(gd.ramps()) == 4
    assert r.sizes["arcs"] == 4 and r.sizes["points"] == 8 and r.sizes["max_degree"] == 1
    # read back by the ordinary loader from the text, the same exact function
    spec = loads_part(r.to_part_file_json())
    assert grasp_function(spec) == gd
    # the arcs are about the origin with equal radii at both ends (checked by the loader)
    assert all(a.center == (0, 0) for a in spec.arcs)


def test_ellipse_paper_closure_by_hand():
    # Gamma_d of the 3 x 2 ellipse at mu = 1/4: an increasing step [u, v) (ratio
    # 1/cos(v - u)) and a decreasing step of the same length (ratio cos) per half
    # turn: the product is 1, so the paper's chain closes
    gd = gamma_d_of(load_part(DATA / "ellipse-3x2.json"), "1/4")
    inc = [p for p in gd.steps() if p.fixed == p.start]
    dec = [p for p in gd.steps() if p.fixed == p.end]
    assert len(inc) == 2 and len(dec) == 2
    assert abs(inc[0].measure_degrees() - dec[0].measure_degrees()) < 1e-9
    assert paper_closes(gd)


# ---------------------------------------------------------------- Figure 6

def test_figure6_quadrilateral_A_B_C_D():
    A = part_from_dict({"name": "A", "polygon": [[0, 0], [5, 0], [4, 3], [1, 2]]})
    B = symmetral(A)
    assert len(B.points) == 8  # a centrally symmetric octagon
    assert all((-x, -y) in set(B.points) for x, y in B.points)
    assert grasp_function(A) == grasp_function(B)
    gA, gB = gamma_d_of(A, "1/4"), gamma_d_of(B, "1/4")
    # the friction maps agree too (the same width function and the same F? not
    # in general: F depends on the contact geometry); the dual of A's map:
    r = dual(gA)
    assert r.feasible and r.verified
    # C = Q' (a polygon, strictly convex), D = Q with arcs
    qp = r.chain.polygon()
    assert len(point_hull(qp)) == len(qp)
    # every ramp is an arc about the centre O (the origin); the arc-chain's
    # other arcs are centred on the breakpoint rays, away from O
    about_O = [a for a in r.part_spec.arcs if a.center == (0, 0)]
    assert len(about_O) == len(gA.ramps())
    assert r.construction == "paper" or len(r.part_spec.arcs) > len(about_O)
    del gB


# ----------------------------------------------------- the closure theorem

def _exact_periodic(half):
    """Like _periodic, with exact Orientations given directly."""
    ps = [Piece(k, a, b, f) for k, a, b, f in half]
    ps += [Piece(k, a.plus_pi(), b.plus_pi(), None if f is None else f.plus_pi()) for k, a, b, f in half]
    return StepRampFunction(ps)


def test_paper_closes_iff_product_is_one():
    from exactgrasp.numbers.orientation import ZERO, HALF_PI, PI
    phi = Orientation(3, 1)  # about 18.4 deg, exact
    # symmetric steps [0, 2 phi) -> phi and [2 phi, pi) -> pi/2 + phi: each ratio is 1
    g = _exact_periodic([("step", ZERO, phi + phi, phi), ("step", phi + phi, PI, HALF_PI + phi)])
    assert paper_closes(g)
    r = dual(g)
    assert r.closes and r.construction == "paper" and r.verified
    # asymmetric but balanced: [0, 90) -> phi and [90, 180) -> pi - phi:
    # cos(phi)/cos(90 - phi) * cos(90 - phi)/cos(phi) = 1
    g = _exact_periodic([("step", ZERO, HALF_PI, phi), ("step", HALF_PI, PI, PI - phi)])
    assert paper_closes(g) is True
    assert dual(g).construction == "paper"
    # the same up to a rounding of the fixed point by 1e-6 deg: exactly not closing
    g = _periodic([("step", 0, 60, 30), ("step", 60, 180, 120)])
    assert not paper_closes(g)
    assert dual(g).verified
    # break the balance: cos 20/cos 70 * cos 60/cos 30 != 1
    g = _periodic([("step", 0, 90, 20), ("step", 90, 180, 150)])
    assert not paper_closes(g)
    r = dual(g)
    assert r.feasible and not r.closes and r.construction == CORRECTED and r.verified


def test_paper_undefined_for_wide_step_but_dual_exists():
    # one step per half turn with the fixed point 100 deg from its start: the
    # paper's triangle has a negative angle; the corrected chain still works
    g = _periodic([("step", 0, 180, 100)])
    r = dual(g)
    assert not r.paper_defined and "90 degrees" in r.paper_reason
    assert r.feasible and r.verified and r.construction == CORRECTED


def test_infeasible_all_increasing_steps():
    g = _periodic([("ramp", 0, 40, None), ("step", 40, 70, 40), ("ramp", 70, 120, None), ("step", 120, 180, 120)])
    ok, why = feasibility(g)
    assert not ok and "left end" in why
    r = dual(g)
    assert not r.feasible and not r.verified and r.part_json is None


def test_infeasible_local_condition():
    # a decreasing step followed by a step (not a ramp)
    g = _periodic([("step", 0, 50, 50), ("step", 50, 120, 80), ("ramp", 120, 150, None), ("step", 150, 180, 150)])
    ok, why = feasibility(g)
    assert not ok and "not followed by a ramp" in why


def test_feasible_decreasing_and_increasing_only():
    g = _periodic([("step", 0, 50, 50), ("ramp", 50, 80, None), ("step", 80, 110, 80), ("step", 110, 150, 150),
                   ("ramp", 150, 180, None)])
    # 110..150 -> 150 is decreasing after an increasing step 80..110: d rises then
    # falls: a local max at 110 is fine; feasible with one interior-free mix
    ok, _ = feasibility(g)
    assert ok
    r = dual(g)
    assert r.verified and r.construction == CORRECTED


def test_real_part_with_no_zero_friction_dual():
    # docs/duality.md's example: Theorem 2 fails here in the path reading
    A = part_from_dict({"polygon": [["-45/16", "21/8"], ["59/8", "-13/16"], ["-23/8", "-5/4"], ["11/4", "-17/8"]]})
    gd = gamma_d_of(A, "7/4")
    assert {p.fixed == p.start for p in gd.steps()} == {True}
    r = dual(gd)
    assert not r.feasible and "left end" in r.reason


# ---------------------------------------------------------------- inputs

def test_literal_reading_refused_when_not_monotone():
    e = load_part(DATA / "ellipse-3x2.json")
    with pytest.raises(NotMonotoneError) as x:
        gamma_d_of(e, "1/4", "literal")
    assert "piece 0" in str(x.value) and "\n" not in str(x.value)


def test_pieces_json_round_trip_and_errors(tmp_path):
    gd = gamma_d_of(load_part(DATA / "ellipse-3x2.json"), "1/4")
    obj = gd.to_json()
    assert from_pieces_json(json.loads(json.dumps(obj))) == gd
    bad = json.loads(json.dumps(obj))
    bad["pieces"][1]["end"] = bad["pieces"][2]["end"]  # overlaps the next piece
    with pytest.raises(StepRampInputError, match="cover"):
        from_pieces_json(bad, "x.json")
    full = {"pieces": [{"kind": "ramp", "start": "atan2(0, 1)", "end": "atan2(0, 1)", "fixed": None}]}
    with pytest.raises(StepRampInputError, match="single full ramp"):
        from_pieces_json(full)
    g = _periodic([("step", 0, 60, 30), ("step", 60, 180, 120)])
    obj = g.to_json()
    obj["pieces"][0]["fixed"] = "atan2(1, -1)"  # 135 deg, outside [0, 60)
    with pytest.raises(StepRampInputError, match="outside its closure"):
        from_pieces_json(obj)
    obj = g.to_json()
    obj["pieces"][3]["fixed"] = obj["pieces"][3]["start"]  # breaks the pi period
    with pytest.raises(StepRampInputError, match="period"):
        from_pieces_json(obj)


# ------------------------------------------------------------------- CLI

def test_cli_dual_part_and_from_grasp(tmp_path, capsys):
    out = tmp_path / "d.json"
    png = tmp_path / "d.png"
    code, o, e = run(capsys, "dual", str(DATA / "ellipse-3x2.json"), "--mu", "1/4", "-o", str(out), "--plot", str(png),
                     "--json")
    assert code == 0, e
    rep = json.loads(o)
    assert rep["verified"] and rep["closes"] and rep["construction"] == "paper" and rep["pieces_equal"]
    assert png.read_bytes()[:4] == b"\x89PNG"
    # the dual is a part file every command reads back
    code, o, e = run(capsys, "grasp", str(out), "--json")
    assert code == 0
    pieces = tmp_path / "p.json"
    code, o, e = run(capsys, "grasp", str(DATA / "ellipse-3x2.json"), "--model", "deterministic", "--mu", "1/4",
                     "--json")
    pieces.write_text(o)
    out2 = tmp_path / "d2.json"
    code, o, e = run(capsys, "dual", "--from-grasp", str(pieces), "-o", str(out2), "--json")
    assert code == 0 and json.loads(o)["verified"]
    assert json.loads(out2.read_text()) == json.loads(out.read_text()) | {"name": "dual"}


def test_cli_infeasible_exits_0_and_writes_nothing(tmp_path, capsys):
    g = _periodic([("ramp", 0, 40, None), ("step", 40, 70, 40), ("ramp", 70, 120, None), ("step", 120, 180, 120)])
    p = tmp_path / "g.json"
    p.write_text(json.dumps(g.to_json()))
    out = tmp_path / "d.json"
    code, o, e = run(capsys, "dual", "--from-grasp", str(p), "-o", str(out), "--json")
    rep = json.loads(o)
    assert code == 0 and rep["feasible"] is False and "left end" in rep["reason"]
    assert not out.exists()


def test_cli_bad_input_one_line(tmp_path, capsys):
    p = tmp_path / "g.json"
    p.write_text(json.dumps({"pieces": [{"kind": "ramp", "start": "atan2(0, 1)", "end": "atan2(0, 1)",
                                         "fixed": None}]}))
    code, o, e = run(capsys, "dual", "--from-grasp", str(p), "-o", str(tmp_path / "d.json"))
    assert code == 2 and len(e.splitlines()) == 1 and "g.json" in e and "single full ramp" in e
    code, o, e = run(capsys, "dual", str(DATA / "ellipse-3x2.json"), "--mu", "1/4", "--reading", "literal")
    assert code == 2 and len(e.splitlines()) == 1 and "literal" in e
    # neither a part nor --from-grasp, and both: two different one-line errors
    code, o, e = run(capsys, "dual")
    assert code == 2
    assert_one_line_error(e, "needs a PART")
    code, o, e = run(capsys, "dual", str(DATA / "ellipse-3x2.json"), "--mu", "1/4", "--from-grasp", str(p))
    assert code == 2
    assert_one_line_error(e, "not both")


# ------------------------------------------------------------- properties

def _random_polygon(seed, n):
    rnd = random.Random(seed)
    pts = []
    for _ in range(n):
        ang = rnd.random() * 2 * math.pi
        r = 1 + rnd.random() * 2
        sx = 1 + rnd.random() * 2
        pts.append([str(Q(round(r * sx * math.cos(ang) * 16), 16)), str(Q(round(r * math.sin(ang) * 16), 16))])
    return part_from_dict({"polygon": pts})


@settings(max_examples=10, deadline=None, suppress_health_check=[HealthCheck.too_slow], derandomize=True)
@given(seed=st.integers(0, 10 ** 6), n=st.integers(3, 6), mu=st.fractions(0, 2, max_denominator=8))
def test_property_random_polygons(seed, n, mu):
    part = _random_polygon(seed, n)
    gd = gamma_d_of(part, mu)
    if len(gd.pieces) == 1:  # F is everything: Gamma_d = identity (a disk; not an input of dual)
        with pytest.raises(StepRampInputError, match="single full ramp"):
            dual(gd)
        return
    r = dual(gd)
    ok, _ = feasibility(r.gamma)
    assert r.feasible == ok
    if not r.feasible:
        return
    assert r.verified and r.gamma_dual == r.gamma
    qp = r.chain.polygon()
    assert len(point_hull(qp)) == len(qp)  # Q' strictly convex
    if r.closes:
        assert r.construction == "paper"
        r2 = dual(gd, construction=CORRECTED)
        assert r2.verified
    else:
        assert r.construction == CORRECTED


@pytest.mark.parametrize("a, b, mu", [(4, 3, "1/4"), (2, 1, "1/10")])
def test_curved_parts(a, b, mu):
    part = part_from_dict({"ellipse": {"a": a, "b": b}})
    gd = gamma_d_of(part, mu)
    if len(gd.pieces) == 1:
        pytest.skip("Gamma_d is the identity here")
    r = dual(gd)
    assert r.feasible == feasibility(r.gamma)[0]
    if r.feasible:
        assert r.verified and r.gamma_dual == r.gamma


def test_proofs_script_small():
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(ROOT), env.get("PYTHONPATH")]))
    r = subprocess.run([sys.executable, str(ROOT / "proofs" / "check_duality.py"), "--polygons", "3", "--conics", "0",
                        "--synthetic", "6", "--cubic", "0", "--quartic", "0", "--sqrt", "0", "--mixed", "0",
                        "--seed", "3"], capture_output=True, text=True, timeout=300, env=env)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "failures: 0" in r.stdout and "polygons: 3 inputs" in r.stdout


def test_construction_failure_is_reported_not_an_internal_error(tmp_path, capsys, monkeypatch):
    """When the corrected construction finds no closing configuration (a known
    limitation), dual() says so and hands out nothing; the CLI refuses in one
    line (exit 2) and writes no file."""
    import importlib

    from exactgrasp.duality.chain import ConstructionFailed

    dual_mod = importlib.import_module("exactgrasp.duality.dual")  # the module (the package exports the function)

    g = _periodic([("step", 0, 90, 20), ("step", 90, 180, 150)])  # needs the corrected construction

    def fail(_g):
        raise ConstructionFailed("no closing configuration found")

    monkeypatch.setattr(dual_mod, "arc_chain", fail)
    r = dual(g)
    assert r.feasible and not r.verified and r.part_json is None and "closing configuration" in r.reason
    p = tmp_path / "g.json"
    p.write_text(json.dumps(g.to_json()))
    out = tmp_path / "d.json"
    code, o, e = run(capsys, "dual", "--from-grasp", str(p), "-o", str(out), "--json")
    assert code == 2 and o == "" and not out.exists()
    assert_one_line_error(e, "no dual produced")


def test_every_command_on_a_dual_part_answers_or_refuses_in_one_line(tmp_path, capsys):
    """A dual part file (circular arcs) through the other commands: show
    (text, JSON with its "circles", plot), grasp --plot, plan, F, the bounds,
    grasp under friction and simulate all answer (exit 0), never an internal
    error."""
    out = tmp_path / "d.json"
    code, _, e = run(capsys, "dual", str(DATA / "ellipse-3x2.json"), "--mu", "1/4", "-o", str(out))
    assert code == 0, e
    code, o, e = run(capsys, "show", str(out), "--json", "--plot", str(tmp_path / "s.png"))
    assert code == 0, e
    rep = json.loads(o)
    assert len(rep["circles"]) == 4 and all(c["center"] == ["0", "0"] for c in rep["circles"])
    code, o, e = run(capsys, "show", str(out))
    assert code == 0 and "4 circular arcs" in o
    code, o, e = run(capsys, "grasp", str(out), "--plot", str(tmp_path / "g.png"))
    assert code == 0, e
    code, o, e = run(capsys, "plan", str(out), "--json")
    assert code == 0 and json.loads(o)["verified"]
    for argv in (("frictional", str(out), "--mu", "1/10"), ("bounds", str(out)),
                 ("grasp", str(out), "--model", "deterministic", "--mu", "1/10")):
        code, o, e = run(capsys, *argv)
        assert code == 0 and o and "Traceback" not in e, (argv, e)
    code, o, e = run(capsys, "simulate", str(out), "--start", "10")
    if "pymunk is not installed" in e:
        assert code == 2
    else:
        assert code == 0 and "Traceback" not in e, e


def test_paper_closes_filter_agrees_with_the_exact_products(monkeypatch):
    """paper_closes decides non-closure with arb balls first; on random
    polygons, the ellipse (closes) and a conic-with-vertex input (degree-4
    breakpoints, where building the exact products took tens of seconds)
    the filtered answer equals the exact one, and on the conic the balls
    decide."""
    from exactgrasp.duality import closure, validate
    inputs = [gamma_d_of(_random_polygon(s, 3 + s % 4), Q(1, 10)) for s in range(6)]
    inputs.append(gamma_d_of(part_from_dict({"ellipse": {"a": 3, "b": 2}}), "1/4"))
    conic = gamma_d_of(part_from_dict({"ellipse": {"a": 9, "b": "3/2"}, "points": [["63/5", "1/7"]]}), "1/2")
    assert closure._closure_ball_excludes_zero(conic)
    fast = [closure.paper_closes(validate(g)) for g in inputs]
    assert fast[-1] and not all(fast)
    monkeypatch.setattr(closure, "_closure_ball_excludes_zero", lambda g: False)
    assert [closure.paper_closes(validate(g)) for g in inputs] == fast


@given(st.lists(st.tuples(st.integers(1, 9), st.sampled_from([2, 3, 5, 6])), min_size=1, max_size=5),
       st.randoms(use_true_random=False))
@settings(max_examples=30, deadline=None)
def test_cancelled_quotient_is_the_plain_quotient(terms, rnd):
    """closure.cancelled_quotient (equal factors cancelled, the rest
    multiplied field by field) equals prod(nums)/prod(dens) computed
    naively, on factors a + sqrt(D) shuffled into both lists."""
    from exactgrasp.duality.closure import cancelled_quotient
    from exactgrasp.numbers import Real
    xs = [a + Real.sqrt(D) for a, D in terms]
    nums = xs + [Q(2, 3)]
    dens = [x for x in xs if rnd.random() < 0.6] + [Q(5)]
    rnd.shuffle(dens)
    want = Q(1)
    for x in nums:
        want = want * x
    for x in dens:
        want = want / x
    assert cancelled_quotient(nums, dens) == want


def test_paper_closes_on_a_mirror_symmetric_cubic_arch_fast():
    """benchmarks/bench_every_command.py's cubic arch over a wedge at mu =
    1/4 (mirror-symmetric: breakpoints of degree 5 in many fields): the
    paper's chain closes -- decided exactly in well under a second (6.6 CPU
    s of resultants before the factors were cancelled) -- and the closure
    product, recomputed at 50 digits from the orientations, is 1."""
    import time
    import mpmath as mp
    from exactgrasp.duality import validate
    from exactgrasp.duality.closure import half_turn
    from exactgrasp.mechanics.steps import RAMP
    from exactgrasp.numbers import Real
    part = part_from_dict({"curves": [{"x": "-2*(1-t)**3 - 3*(1-t)**2*t + 3*(1-t)*t**2 + 2*t**3",
                                       "y": "9*t*(1-t)", "t": [0, 1]}], "polygon": [[-2, 0], [0, -2], [2, 0]]})
    g = validate(gamma_d_of(part, Q(1, 4)))
    c0 = time.process_time()
    assert paper_closes(g)
    assert time.process_time() - c0 < 2
    with mp.workdps(60):
        def num(v):  # 60 digits of an exact coordinate (a ball's midpoint for a Real)
            if isinstance(v, Real):
                return mp.mpf(v._ball(220).mid().str(70, radius=False))
            return mp.mpf(Q(v).numerator) / Q(v).denominator

        def vec(o):
            return [num(o.x), num(o.y)]

        def dot(a, b):
            return a[0] * b[0] + a[1] * b[1]
        half = half_turn(g)
        P = G = mp.mpf(1)
        for p in half:
            u, v = vec(p.start), vec(p.end)
            if p.kind == RAMP:
                G *= dot(u, u) / dot(v, v)
            else:
                a = vec(p.fixed)
                P *= dot(u, a) / dot(v, a)
        u0, um = vec(half[0].start), vec(half[-1].end)
        lam = -dot(um, u0) / dot(u0, u0)
        assert abs((P * lam) ** 2 * G - 1) < mp.mpf(10) ** -40
