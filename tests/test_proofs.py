"""proofs/check_propositions.py: it runs, passes, and can fail.

The script is run as a subprocess for a small set of seeds (it must exit 0 and
print one summary line per family and seed).  Then its checker is fed
deliberately wrong grasp functions, to show that it rejects them -- a check
that cannot fail checks nothing.
"""
from __future__ import annotations

import importlib.util
import os
import random
import re
import subprocess
import sys
from pathlib import Path


from exactgrasp import PartSpec, Piece, StepRampFunction, Orientation, convex_hull, grasp_function

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "proofs" / "check_propositions.py"
SEEDS = (0, 1)

P1 = re.compile(r"^Proposition 1: 40/40 polygons give step functions \(n from (\d+) to (\d+), (\d+) steps checked\) "
                r"\[seed (\d+),", re.M)
P2 = re.compile(r"^Proposition 2: 15/15 curved parts give step-ramp functions \((.*); (\d+) steps and (\d+) ramps "
                r"checked\) \[seed (\d+),", re.M)


def _load():
    spec = importlib.util.spec_from_file_location("check_propositions", SCRIPT)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_script_passes_on_seeds():
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(ROOT), env.get("PYTHONPATH")]))
    r = subprocess.run([sys.executable, str(SCRIPT), *map(str, SEEDS)], capture_output=True, text=True,
                       timeout=300, env=env, cwd=ROOT)
    assert r.returncode == 0, r.stdout + r.stderr
    p1, p2 = P1.findall(r.stdout), P2.findall(r.stdout)
    assert [int(m[3]) for m in p1] == list(SEEDS), r.stdout
    assert [int(m[3]) for m in p2] == list(SEEDS), r.stdout
    for lo, hi, steps, _ in p1:
        assert 3 <= int(lo) <= int(hi) and int(steps) >= 3 * 40
    for kinds, steps, ramps, _ in p2:
        assert "sector" in kinds and "ellipse" in kinds
        assert int(ramps) >= 2          # each seed has a true pie and a two-arc ramp
    assert r.stdout.rstrip().endswith("all checks passed")


def test_script_default_seed_is_zero():
    mod = _load()
    lines = []
    assert mod.run(0, n_polygons=2, n_curved=5, out=lines.append) == []
    assert "[seed 0," in lines[0] and lines[0].startswith("Proposition 1: 2/2 polygons")
    assert lines[1].startswith("Proposition 2: 5/5 curved parts")


# ------------------------------------------------------ the checker can fail

RECT = PartSpec("rectangle 2x1", points=((0, 0), (2, 0), (2, 1), (0, 1)))


def _check(gamma, spec=RECT, polygon=True):
    mod = _load()
    hull = convex_hull(spec)
    fails = []
    mod.check_part(spec, hull, gamma, polygon, random.Random(0), fails, "mutant")
    return fails


def test_checker_accepts_the_library_answer():
    assert _check(grasp_function(RECT)) == []


def test_checker_rejects_fixed_points_that_are_not_minima_of_d():
    g = grasp_function(RECT)
    bad = StepRampFunction([Piece("step", p.start, p.end, p.start) for p in g.pieces])
    fails = _check(bad)
    assert any("minimum of d" in f or "not above d" in f for f in fails), fails


def test_checker_rejects_a_ramp_in_a_polygon():
    g = grasp_function(RECT)
    p = g.pieces
    bad = StepRampFunction([Piece("ramp", p[0].start, p[0].end), *p[1:]])
    fails = _check(bad)
    assert any("polygon with 1 ramps" in f for f in fails), fails


def test_checker_rejects_a_function_without_the_pi_symmetry():
    b1, b2, b4 = Orientation(1, 2), Orientation(-1, 2), Orientation(1, -2)
    b3 = Orientation(-1, -3)          # moved from atan2(-2, -1): breaks Gamma(x + pi) = Gamma(x) + pi
    bad = StepRampFunction([
        Piece("step", b1, b2, Orientation(0, 1)), Piece("step", b2, b3, Orientation(-1, 0)),
        Piece("step", b3, b4, Orientation(0, -1)), Piece("step", b4, b1, Orientation(1, 0)),
    ])
    fails = _check(bad)
    assert any("Gamma(x + pi)" in f for f in fails), fails


def test_checker_rejects_a_fixed_point_outside_its_step():
    g = grasp_function(RECT)
    p = g.pieces
    bad = StepRampFunction([Piece("step", p[0].start, p[0].end, p[2].fixed), *p[1:]])
    fails = _check(bad)
    assert any("outside the closure" in f for f in fails), fails


def test_checker_rejects_a_step_on_a_ramp_of_the_pie():
    mod = _load()
    arc = mod.conic_arc(1, 1, u0=-mod.F(3, 17), u1=mod.F(3, 17))
    pie = PartSpec("pie", points=((0, 0),), curves=(arc,))
    g = grasp_function(pie)
    assert _check(g, pie, polygon=False) == []
    # replace the first ramp by a step onto its own start: d is constant there, so the
    # start is no strict minimum of d on the step
    ps = list(g.pieces)
    k = next(i for i, q in enumerate(ps) if q.kind == "ramp")
    ps[k] = Piece("step", ps[k].start, ps[k].end, ps[k].start)
    fails = _check(StepRampFunction(ps), pie, polygon=False)
    assert fails, "a step where d is constant went unnoticed"
