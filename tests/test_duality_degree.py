"""Duals of any breakpoint degree (docs/duality.md, "Algebraic breakpoints").

Seeded random families -- cubic and quartic Bezier arches over a polygonal
base, polygons with square-root coordinates, a circular arc next to a cubic
-- go through Gamma_d at rational mu and ``dual``: the closure theorem is
decided (checked against the conditions read off the pieces here), and
every feasible input gets a dual that is verified by the library (the
written file read back, its zero-friction Gamma recomputed) *and* by the
50-digit support-function oracle of tests/test_duality_arcchain.py (width
constant on ramps, falling towards and rising away from each fixed point),
which uses neither hull nor grasp code.
"""
import json
import random
from fractions import Fraction as Q
from math import comb

import pytest

from exactgrasp.duality import dual, feasibility, gamma_d_of, validate
from exactgrasp.duality.dual import breakpoint_degree
from exactgrasp.parts.hull import convex_hull
from exactgrasp.parts.loader import part_from_dict

from test_duality_arcchain import check_against_oracle, expected_feasible

#: CPU seconds for the dual's construction and verification (generous: the
#: measured CPU times are 1 to 10 s; the budget only guards against a hang)
BUDGET = 600


# ------------------------------------------------------------ the families

def bezier_part(seed: int, degree: int = 3) -> dict:
    """A Bezier arch of the given degree (control points small rationals,
    no symmetry) over three base vertices."""
    rng = random.Random(seed)
    xs = sorted(rng.sample(range(-6, 7), degree + 1))
    ctrl = ([(Q(xs[0]), Q(0))]
            + [(Q(x) + Q(rng.randint(-2, 2), 3), Q(rng.randint(1, 6), 2)) for x in xs[1:-1]]
            + [(Q(xs[-1]), Q(0))])
    X = " + ".join(f"{comb(degree, i)}*({ctrl[i][0]})*t**{i}*(1-t)**{degree - i}" for i in range(degree + 1))
    Y = " + ".join(f"{comb(degree, i)}*({ctrl[i][1]})*t**{i}*(1-t)**{degree - i}" for i in range(degree + 1))
    base = [[str(xs[-1]), str(Q(-rng.randint(1, 4), 2))], [str(Q(rng.randint(-2, 2), 2)), str(-rng.randint(2, 5))],
            [str(xs[0]), str(Q(-rng.randint(1, 4), 2))]]
    return {"name": f"bezier{degree}-{seed}", "curves": [{"x": X, "y": Y, "t": [0, 1]}], "points": base}


def sqrt_polygon(seed: int, roots=(2,)) -> dict:
    """A random convex-ish polygon whose x coordinates are a + b sqrt(D)."""
    import math
    rng = random.Random(seed)
    n = rng.randint(4, 6)
    pts = []
    for k in range(n):
        ang = 2 * math.pi * (k + rng.uniform(-0.2, 0.2)) / n
        r = rng.uniform(2, 4)
        D = rng.choice(roots)
        b = Q(rng.choice([-1, 1]), rng.randint(1, 3))
        a = Q(round((r * math.cos(ang) - float(b) * math.sqrt(D)) * 4), 4)
        pts.append([f"{a} + ({b})*sqrt({D})", str(Q(round(r * math.sin(ang) * 4), 4))])
    return {"name": f"sqrtpoly-{seed}", "points": pts}


def mixed_part(seed: int) -> dict:
    """Circular arcs and a cubic in one part, each facing only vertices (a
    circle arc facing a rational curve has no Gamma_d in this version): a
    flat cubic Bezier top (normals within about 25 degrees of vertical)
    over a bottom vertex, a circular left side about the origin facing a
    right vertex; control points jittered by the seed."""
    rng = random.Random(seed)
    j = lambda: Q(rng.randint(-3, 3), 12)  # noqa: E731
    y1, y2 = Q(5, 2) + j(), Q(5, 2) + j()
    return {"name": f"mixed-{seed}",
            "points": [[str(4 + j()), str(j())], [str(j()), str(-Q(7, 2) + j())]],
            "arcs": [{"center": ["0", "0"], "from": ["-2", "2"], "to": ["-2", "-2"]}],
            "curves": [{"x": "-2*(1-t)**3 + 3*t*(1-t)**2*(-1) + 3*t**2*(1-t)*(1) + 2*t**3",
                        "y": f"2*(1-t)**3 + 3*t*(1-t)**2*({y1}) + 3*t**2*(1-t)*({y2}) + 2*t**3", "t": [0, 1]}]}

def _gamma(d, mu):
    return validate(gamma_d_of(convex_hull(part_from_dict(d)), mu))


def _check_dual(g):
    r = dual(g, verify_budget_s=BUDGET)
    assert r.feasible == expected_feasible(g)
    assert r.feasible, r.reason
    assert r.verified and r.part_json is not None, r.reason
    assert r.convex  # the read-back hull keeps every corner and every arc
    # the file as written reads back with the ordinary loader
    back = part_from_dict(json.loads(r.to_part_file_json()))
    assert len(back.arcs) == r.sizes["arcs"]
    check_against_oracle(g, r, samples=4)
    return r


# ------------------------------------------------------------------ tests

# The dual cases below are the cheap members of their families (a few CPU
# seconds each); the expensive ones (quartic arches with breakpoints of
# degree 7, cubic ones of degree 5 with 8 or more pieces: minutes of CPU) run
# in proofs/check_duality.py and benchmarks/bench_duality.py, family (f).

@pytest.mark.parametrize("seed", [2])
def test_cubic_bezier_family_dual_verified(seed):
    """Cubic Bezier arches: breakpoints of degree 4 under friction (refused
    in earlier versions); the arc-chain dual is verified."""
    g = _gamma(bezier_part(seed, 3), "1/4")
    assert breakpoint_degree(g) == 4
    r = _check_dual(g)
    assert r.construction == "arc-chain"
    assert r.sizes["max_degree"] == 2 * 4  # one square root over the slopes' field


@pytest.mark.parametrize("seed", [1])
def test_square_root_polygons_dual_verified(seed):
    """Polygons with coordinates a + b sqrt(2): breakpoints in quadratic
    fields of many kinds (refused or over budget before)."""
    g = _gamma(sqrt_polygon(seed), "1/4")
    assert breakpoint_degree(g) == 2
    _check_dual(g)


@pytest.mark.parametrize("seed", [4])
def test_circular_arc_and_cubic_in_one_part_dual_verified(seed):
    """Arcs and a cubic in one part (each facing vertices): quadratic
    breakpoints from the circle's tangents, the cubic's own normals."""
    g = _gamma(mixed_part(seed), "1/4")
    assert breakpoint_degree(g) == 2
    _check_dual(g)


def test_closure_decided_on_curved_families_including_infeasible():
    """The closure theorem on curved and algebraic inputs over a range of
    mu: feasibility() agrees with the conditions read off the pieces, both
    answers occur, and where no dual exists dual() says so with the exact
    reason (nothing built, no budget spent)."""
    seen = {True: 0, False: 0}
    for make in (lambda s: bezier_part(s, 3), lambda s: bezier_part(s, 4), sqrt_polygon):
        for seed in range(6):
            for mu in ("1/4", "1"):
                g = gamma_d_of(convex_hull(part_from_dict(make(seed))), mu)
                if len(g.pieces) == 1:  # F is the whole circle: no step-ramp function to dualise
                    continue
                g = validate(g)
                ok, why = feasibility(g)
                assert ok == expected_feasible(g)
                seen[ok] += 1
                if not ok:
                    r = dual(g, verify_budget_s=1)
                    assert not r.feasible and r.reason == why and r.part_json is None
                    assert "fixed point" in why
    assert seen[True] > 0 and seen[False] > 0


def test_infeasible_quartic_has_exact_reason():
    """A quartic Bezier arch at mu = 1 whose Gamma_d (breakpoints of degree
    7) has only decreasing steps: no zero-friction part at all."""
    g = _gamma(bezier_part(1, 4), "1")
    assert breakpoint_degree(g) == 7
    r = dual(g)
    assert not r.feasible and "right end" in r.reason and not r.verified


def test_cli_budget_one_line_and_no_file(tmp_path, capsys, monkeypatch):
    """dual --budget: over the CPU budget one line (exit 2) and no file;
    a non-positive budget is a usage error.  The duals of these families
    now take about a second of CPU, so the forked child is given a job that
    never ends (it inherits the patched function) and must be stopped by
    RLIMIT_CPU."""
    import importlib
    from support import assert_one_line_error, run
    dual_module = importlib.import_module("exactgrasp.duality.dual")

    def forever(*args, **kwargs):
        x = 0
        while True:
            x += 1
    monkeypatch.setattr(dual_module, "_build_and_verify", forever)
    part = tmp_path / "cam.json"
    part.write_text(json.dumps(bezier_part(2, 3)))
    out = tmp_path / "d.json"
    code, o, e = run(capsys, "dual", str(part), "--mu", "1/4", "--budget", "0.5", "-o", str(out))
    assert code == 2 and o == "" and not out.exists()
    assert_one_line_error(e, "budget")
    code, o, e = run(capsys, "dual", str(part), "--mu", "1/4", "--budget", "0")
    assert code == 2 and "--budget" in e


# ------------------------------------------- the rows of benchmark family (f)

def _bench():
    import importlib.util
    from pathlib import Path
    path = Path(__file__).resolve().parent.parent / "benchmarks" / "bench_duality.py"
    spec = importlib.util.spec_from_file_location("bench_duality_f", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _f_row(name):
    B = _bench()
    if name == "cubic":
        return gamma_d_of(part_from_dict(B.six_arc_cubic_part()), Q(1, 4))
    if name == "hexagon":
        return gamma_d_of(part_from_dict(B.SQRT_HEXAGON), Q(1, 10))
    return B.algebraic_stepramp(3, int(name), 7)


def _assert_same_pieces(got, want):
    """Breakpoint by breakpoint: the same kinds, the same exact start and
    end orientations, the same exact fixed points."""
    assert len(got.pieces) == len(want.pieces)
    for a, b in zip(got.pieces, want.pieces):
        assert a.kind == b.kind and a.start == b.start and a.end == b.end
        assert (a.fixed is None) == (b.fixed is None)
        if a.fixed is not None:
            assert a.fixed == b.fixed


@pytest.mark.parametrize("name, degree", [("2", 2), ("4", 4), ("cubic", 5), ("hexagon", 4)])
def test_benchmark_family_f_rows_verified_breakpoint_by_breakpoint(name, degree):
    """The rows of benchmarks/README.md family (f) (the synthetic slopes in
    Q(2^(1/k)) for k = 2, 4; six cubic Bezier arcs at mu = 1/4; the hexagon
    in sqrt 2, 3, 5, 7 at mu = 1/10): the dual is built and verified, and
    the zero-friction Gamma of its part file -- read back here by the
    ordinary loader and recomputed by hull and grasp code, independently of
    the DualResult -- equals the input piece by piece; the 50-digit support
    oracle agrees.  Every coordinate of the file lies in one number field
    (the breakpoint fields of docs/duality.md), so each costs seconds."""
    from exactgrasp.mechanics.grasp import grasp_function
    from exactgrasp.parts.loader import loads_part
    g = validate(_f_row(name))
    assert breakpoint_degree(g) == degree
    r = dual(g, verify_budget_s=None)  # in process: r.gamma_dual is the recomputed function
    assert r.feasible and r.verified and r.convex, r.reason
    _assert_same_pieces(r.gamma_dual, g)
    back = loads_part(r.to_part_file_json(), source="<test>")
    _assert_same_pieces(validate(grasp_function(convex_hull(back))), g)
    check_against_oracle(g, r, samples=4)
    # coordinates in a breakpoint field: degree at most 2 k (k the slopes' degree)
    assert r.sizes["max_degree"] <= 2 * degree


def test_the_written_coordinates_share_fields():
    """The part file writes each coordinate in the basis of its number field
    (c0 + c1*G + ... + c_(n-1)*G**(n-1), G one root() literal), so numbers
    read back from one step share a field and combine without resultants."""
    from exactgrasp.numbers.field import same_field
    from exactgrasp.parts.expr import parse_number
    r = dual(validate(_f_row("4")), verify_budget_s=None)
    pts = r.part_json["points"]
    texts = [t for p in pts for t in p if "root(" in t]
    assert texts and all(t.count("root(") >= 1 for t in texts)
    shared = 0
    for x, y in pts:
        if "root(" in x and "root(" in y:
            shared += same_field(parse_number(x), parse_number(y))
    assert shared > 0


def test_symmetric_cubic_arch_closes_but_gets_the_arc_chain():
    """A symmetric cubic arch over a wedge at mu = 1/4 (breakpoints of
    degree 5, 16 pieces): the paper's chain closes (reported), but its
    vertices would be products across many fields (over the 120 s budget
    before); the default is then the arc-chain, verified in seconds."""
    arch = {"name": "arch", "curves": [{"x": "-2*(1-t)**3 - 3*(1-t)**2*t + 3*(1-t)*t**2 + 2*t**3",
                                        "y": "9*t*(1-t)", "t": [0, 1]}], "polygon": [[-2, 0], [0, -2], [2, 0]]}
    g = _gamma(arch, "1/4")
    assert breakpoint_degree(g) == 5 and len(g.pieces) == 16
    r = _check_dual(g)
    assert r.closes and r.construction == "arc-chain"


def _exact_part_dict(chain):
    """The chain's part file (both halves) with the exact numbers instead of
    their strings (the same features as ArcChain.part_dict)."""
    pts, arcs, seen = [], [], set()
    for sgn in (1, -1):
        s = (lambda v: v) if sgn > 0 else (lambda v: -v)
        for f in chain.features:
            if f[0] == "corner":
                P = (s(f[1][0]), s(f[1][1]))
                if P not in seen:
                    seen.add(P)
                    pts.append(P)
            else:
                _, c, p, q = f
                arcs.append({"center": [s(c[0]), s(c[1])], "from": [s(q[0]), s(q[1])], "to": [s(p[0]), s(p[1])]})
    return {"points": pts, "arcs": arcs}


def test_degree_ten_row_construction_fast_and_right_file_over_the_limits():
    """Benchmark family (f), slopes in Q(2^(1/10)) (breakpoints of degree 10,
    coordinates in fields of degree 20): the arc-chain construction used to
    run 217 CPU s (its exact checks summed numbers of two fields, degree-200
    resultants) and then found no configuration; keeping those differences
    as pairs under the certified filter, it is built at the first
    refinement in well under a second.  Its support function, evaluated at
    50 digits from the exact coordinates (no hull, no grasp code), is the
    input's: constant on ramps, falling towards and rising away from every
    fixed point.  ``dual`` still hands nothing out, and says why in one
    line: the written coordinates (19 copies of a 1432-character root()
    generator each) are over the part-file limits."""
    import time
    from exactgrasp.duality.arcchain import arc_chain
    from test_duality_arcchain import _exact_to_mpf, check_support, support_oracle
    g = validate(_f_row("10"))
    assert breakpoint_degree(g) == 10
    c0 = time.process_time()
    chain = arc_chain(g)
    assert time.process_time() - c0 < 20  # measured 0.14 CPU s
    assert chain.closes()
    check_support(g, support_oracle(_exact_part_dict(chain), conv=_exact_to_mpf), samples=4)
    r = dual(g, verify_budget_s=60)
    assert r.feasible and not r.verified and r.part_json is None and r.part_spec is None
    assert "part-file limits" in r.reason and "characters is over the limit" in r.reason
    assert r.timings["cpu_s"] < 20  # built and refused in the child in well under the budget
