"""proofs/check_friction.py: it runs, passes, and can fail.

The script is run as a subprocess for seed 0 (it must exit 0 and print one
summary line per check family).  Then its checker is fed deliberately wrong
answers -- a frictional set for another mu, a literal map passed off as the
path map, inflated root counts, overlapping arcs -- to show that the checks
that must hold can fail.
"""
from __future__ import annotations

import importlib.util
import os
import random
import re
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import pytest

from exactgrasp import convex_hull, grasp_function, frictional_orientations, deterministic_map, FrictionalSet
from exactgrasp.mechanics import contact_events
from exactgrasp.parts.builtin import load_builtin

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "proofs" / "check_friction.py"

LINES = {
    "lemma": re.compile(r"^Lemma 1: (\d+)/(\d+) \(part, mu\) cases give F as a finite union of disjoint open arcs "
                        r"\((.*?); (\d+) mu each; (\d+) arcs, (\d+) times all of S\^1; pi-symmetric; (\d+) endpoints",
                        re.M),
    "bound": re.compile(r"^Lemma 1 root bound: (\d+)/(\d+) arc events solve both systems within 2k\^2\+k-1 roots "
                        r"\(kappa 2: bound 9; most roots found (\d+) for bD-ad, (\d+) for bD\+ad\)", re.M),
    "open": re.compile(r"^F open: (\d+)/(\d+) cases \((\d+) endpoints, none frictional; F == \{\|d'\|/d < mu\} "
                       r"at (\d+) samples\)", re.M),
    "path": re.compile(r"^Theorem 1 \(path\): (\d+)/(\d+) Gamma_d are step-ramp functions \(.*?; (\d+) samples", re.M),
    "literal": re.compile(r"^Theorem 1 \(literal\): (\d+)/(\d+) Gamma_d are valid piecewise maps", re.M),
    "report": re.compile(r"^literal reading, reported only: monotone in (\d+)/(\d+) cases; idempotent at (\d+)/(\d+) "
                         r"samples \((\d+) cases with a failure\); (\d+) steps in (\d+)/(\d+) cases valued outside "
                         r"their closure; Gamma_d != Gamma at (\d+)/(\d+) endpoints of F", re.M),
}


def _load():
    spec = importlib.util.spec_from_file_location("check_friction", SCRIPT)
    mod = importlib.util.module_from_spec(spec)
    sys.path.insert(0, str(SCRIPT.parent))
    try:
        spec.loader.exec_module(mod)
    finally:
        sys.path.remove(str(SCRIPT.parent))
    return mod


def test_script_passes_on_seed_0():
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(ROOT), env.get("PYTHONPATH")]))
    r = subprocess.run([sys.executable, str(SCRIPT), "0"], capture_output=True, text=True, timeout=300, env=env,
                       cwd=ROOT)
    out = r.stdout
    assert r.returncode == 0, out + r.stderr
    assert out.rstrip().endswith("all checks passed"), out
    m = {k: rx.findall(out) for k, rx in LINES.items()}
    for k, found in m.items():
        assert len(found) == 1, (k, out)
    ok, n, kinds, mus, arcs, full, roots = m["lemma"][0]
    assert ok == n and int(n) == 60 and int(mus) == 3, out
    for kind in ("polygon", "ellipse", "half-ellipse", "arc+points", "sector"):
        assert kind in kinds
    assert int(arcs) > 0 and 0 < int(full) < int(n) and int(roots) > 0, out
    ok, n, nm, npl = m["bound"][0]
    assert ok == n and int(n) > 0 and max(int(nm), int(npl)) <= 9
    ok, n, ends, fsamples = m["open"][0]
    assert ok == n and int(ends) > 0 and int(fsamples) > 0
    ok, n, samples = m["path"][0]
    assert ok == n and int(samples) > 0
    ok, n = m["literal"][0]
    assert ok == n
    mono, n, idem, samp, _, bad_steps, bad_cases, _, diff, ends2 = m["report"][0]
    # the paper's formula is not monotone, and has steps valued outside themselves, on this seed
    assert int(mono) < int(n) and int(bad_steps) > 0 and int(bad_cases) > 0
    assert int(samp) == int(samples) and int(ends2) == int(ends)


# ------------------------------------------------------ the checker can fail

MU = Fraction(1, 4)


@pytest.fixture(scope="module")
def ellipse():
    mod = _load()
    spec = load_builtin("ellipse-3x2")
    hull = convex_hull(spec)
    g = grasp_function(hull)
    events = contact_events(hull)
    F = frictional_orientations(hull, MU, events)
    return mod, spec, hull, g, events, F


def _run(ellipse, F=None, maps=None, mu=MU):
    mod, spec, hull, g, events, F0 = ellipse
    F = F0 if F is None else F
    fails = []
    st = mod.Stats()
    ok = mod.check_case(spec, hull, g, events, mu, random.Random(0), st, fails.append, F=F, maps=maps)
    return ok, fails, st


def test_checker_accepts_the_library_answer(ellipse):
    ok, fails, st = _run(ellipse)
    assert ok and fails == []
    assert st.lemma_ok == st.open_ok == st.path_ok == st.lit_ok == 1
    # and reports the literal reading's oddities on the Figure 8 ellipse
    assert st.lit_monotone == 0 and st.lit_bad_steps == 4


def test_checker_rejects_F_of_another_mu(ellipse):
    mod, spec, hull, g, events, _ = ellipse
    F = frictional_orientations(hull, Fraction(1, 3), events)
    ok, fails, _ = _run(ellipse, F=F, maps=(deterministic_map(g, F, "path"), deterministic_map(g, F, "literal")))
    assert not ok
    assert any("does not solve (5)/(6)" in f for f in fails)
    assert any("F.contains" in f for f in fails)


def test_checker_rejects_literal_passed_as_path(ellipse):
    mod, spec, hull, g, events, F = ellipse
    gl = deterministic_map(g, F, "literal")
    ok, fails, _ = _run(ellipse, maps=(gl, gl))
    assert not ok
    assert any(f.startswith("path: not monotone") for f in fails)
    assert any("outside its closure" in f for f in fails)
    assert any("crosses F" in f for f in fails)


def test_checker_rejects_path_passed_as_literal(ellipse):
    mod, spec, hull, g, events, F = ellipse
    gp = deterministic_map(g, F, "path")
    ok, fails, _ = _run(ellipse, maps=(gp, gp))
    assert not ok
    assert any(f.startswith("literal:") and "off the closure of F" in f for f in fails)


def test_checker_rejects_too_many_roots(ellipse):
    mod, spec, hull, g, events, F = ellipse
    counts = list(F.boundary_counts)
    counts[0] = (counts[0][0], counts[0][1], 10, 0)        # kappa 2 allows 9
    bad = FrictionalSet(F.intervals, full=F.full, mu=F.mu, boundary_counts=counts)
    ok, fails, st = _run(ellipse, F=bad)
    assert not ok and st.lemma_ok == 0
    assert any("exceed Lemma 1's bound 9" in f for f in fails)


def test_checker_rejects_overlapping_or_asymmetric_arcs(ellipse):
    mod, spec, hull, g, events, F = ellipse
    (a0, b0), (a1, b1) = F.intervals[0], F.intervals[1]
    bad = FrictionalSet([(a0, a1 + (b0 - a0)), (a1, b1)] + list(F.intervals[2:]), mu=F.mu,
                        boundary_counts=F.boundary_counts)
    ok, fails, _ = _run(ellipse, F=bad, maps=(deterministic_map(g, F, "path"), deterministic_map(g, F, "literal")))
    assert not ok
    assert any("overlap or are out of order" in f for f in fails)
    assert any("not pi-symmetric" in f for f in fails)
