"""Plans under deterministic and non-deterministic friction; Theorem 3 checks.

Values: the rectangle of Figure 11 at mu = 0.24 (the paper: a guaranteed plan
exists) decided under both readings; statement 2 at mu >= mu2 (F is the whole
circle); the interval reading's outcome arcs [theta, Gamma(theta)] of the
frictional starts beside each step end cover the step, so a squeeze leaves
every orientation possible (derived by hand: for a start theta just below a
step end c, the outcomes are [b, theta], and theta -> c).
"""
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import pytest

from exactgrasp import NondeterministicMap, convex_hull, frictional_orientations, grasp_function, theorem3_bounds
from exactgrasp.parts.builtin import load_builtin
from exactgrasp.planning import NondeterministicAction, plan, verify_plan
from exactgrasp.planning.critical import critical_friction_plan

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def rect():
    h = convex_hull(load_builtin("rectangle-2x1"))
    return h, grasp_function(h)


def nmap(h, g, mu, reading):
    return NondeterministicMap(g, frictional_orientations(h, Fraction(mu)), reading)


def test_figure_11_rectangle_at_024(rect):
    h, g = rect
    w = plan(nmap(h, g, "0.24", "wedge"))
    assert w.feasible and w.verified and w.length == 3
    # independent check: push every start through with the adversary taking every outcome
    v = verify_plan(NondeterministicAction(nmap(h, g, "0.24", "wedge")), w.actions)
    assert v.ok and len(v.states[-1].points) == 2
    i = plan(nmap(h, g, "0.24", "interval"))
    assert not i.feasible and i.proven and "every orientation possible" in i.reason


def test_interval_reading_keeps_everything(rect):
    h, g = rect
    a = NondeterministicAction(nmap(h, g, "1/100", "interval"))
    assert a.image_full().full


def test_statement_2_at_mu2():
    h = convex_hull(load_builtin("triangle"))
    g = grasp_function(h)
    b = theorem3_bounds(h, g)
    for reading in ("wedge", "interval"):
        r = plan(nmap(h, g, Fraction(b.mu2), reading))
        assert not r.feasible and r.proven


def test_wedge_plan_is_guaranteed_against_every_outcome(rect):
    h, g = rect
    nm = nmap(h, g, "1/10", "wedge")
    r = plan(nm)
    # removing the last squeeze leaves more than one orientation possible
    assert not verify_plan(nm, r.actions[:-1]).ok
    # the deterministic path reading at the same mu is never harder than the adversary
    from exactgrasp import deterministic_map
    d = plan(deterministic_map(g, frictional_orientations(h, Fraction(1, 10)), "path"))
    assert d.length <= r.length


def test_critical_friction_brackets(rect):
    h, g = rect
    c = critical_friction_plan(h, "nondeterministic", "wedge", tol=Fraction(1, 8), gamma=g)
    assert c.lo >= Fraction(1, 2) and c.hi == 2      # mu_disk of the 2 x 1 rectangle is 2 (F = S^1 above)
    r = plan(nmap(h, g, c.lo, "wedge"))
    assert r.feasible and r.verified
    ci = critical_friction_plan(h, "nondeterministic", "interval", gamma=g)
    assert ci.lo == 0 and ci.hi == 0


def test_check_theorem3_script_runs():
    r = subprocess.run([sys.executable, str(ROOT / "proofs" / "check_theorem3.py"), "--count", "2", "--tol", "1/4"],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    assert "Theorem 3 (wedge): statement 1" in r.stdout
    assert "Theorem 3 (interval): statement 1 holds 0" in r.stdout


def test_box_placement_as_the_paper_states_it():
    """The proof's box placement (Gamma_1 for bottom-left, Gamma_2 for top-right
    placements): without friction it reproduces Algorithm A's plans; under the
    wedge reading its plan does not survive exact verification against every
    outcome (its images use one map per placement), while the planner's
    guaranteed plan does."""
    from exactgrasp.mechanics.friction import FrictionalSet
    from exactgrasp.planning.boxes import box_placement_plan
    for name, n in (("rectangle-2x1", 2), ("triangle", 3), ("pie-40", 3)):
        h = convex_hull(load_builtin(name))
        g = grasp_function(h)
        b = box_placement_plan(NondeterministicMap(g, FrictionalSet([]), "wedge"))
        assert b.complete and b.verified and len(b.actions) == n == plan(g).length
    h = convex_hull(load_builtin("rectangle-2x1"))
    g = grasp_function(h)
    nm = nmap(h, g, "1/10", "wedge")
    b = box_placement_plan(nm)
    assert b.complete and not b.verified
    assert plan(nm).verified
    bi = box_placement_plan(nmap(h, g, "1/10", "interval"))
    assert not bi.complete
