"""The physics cross-check: squeezes in pymunk against the exact predictions.

The engine is independent of the library (a float rigid-body simulation), so
agreement within a tolerance is the test; the tolerances are the measured
errors of docs/simulation.md: 0.05 degrees for polygons with rational
vertices (simulated as they are), 0.5 degrees for curved parts (simulated as
inscribed polygons).  Starts are at least a few degrees from every unstable
breakpoint.  Hand-derived values: a squeezed rectangle ends with a side flat
on a jaw (fixed points at multiples of 90 degrees); a start inside F does not
move.
"""
from __future__ import annotations

import importlib.util
import json
import math
import random
import sys
from fractions import Fraction

import pytest

from exactgrasp import Orientation, PartSpec, convex_hull, grasp_function
from exactgrasp.cli.analysis import analyse as _analyse
from exactgrasp.cli.options import near_orientation as _near_orientation
from exactgrasp.simulation import (PYMUNK_MISSING, SqueezeSettings, converged_squeeze, distance_deg, simulate,
                                   simulation_polygon, squeeze)
from exactgrasp.simulation.engine import angle_difference_deg

from support import assert_one_line_error, run

needs_pymunk = pytest.mark.skipif(importlib.util.find_spec("pymunk") is None,
                                  reason="pymunk is not installed (pip install 'exactgrasp[simulate]')")

POLYGON_TOL = 0.05
CURVED_TOL = 0.5


def random_polygon(seed: int):
    """A seeded random convex lattice polygon (4 to 7 points; the same
    generator as benchmarks/simulate_readings.py)."""
    rng = random.Random(seed)
    n = rng.randint(4, 7)
    pts = []
    for k in range(n):
        a = 2 * math.pi * (k + rng.random() * 0.8) / n
        r = rng.uniform(0.5, 1.5)
        pts.append((round(r * math.cos(a) * 20), round(r * math.sin(a) * 20)))
    return PartSpec(f"random-{seed}", points=tuple(pts))


def _part(name_or_seed):
    if isinstance(name_or_seed, int):
        hull = convex_hull(random_polygon(name_or_seed))
        return hull, grasp_function(hull)
    _, hull, gamma = _analyse(name_or_seed)
    return hull, gamma


def _sim(part, mu, start_deg, tol, actions=None, **kw):
    hull, gamma = _part(part)
    settings = SqueezeSettings(**kw)
    return simulate(hull, gamma, Fraction(mu), _near_orientation(start_deg), start_deg, actions, settings, tol)


# ----------------------------------------------------------------- zero friction
@needs_pymunk
@pytest.mark.parametrize("part, start, hand", [
    ("rectangle-2x1", 20.0, Orientation(1, 0)),    # lies down on its long side
    ("rectangle-2x1", 70.0, Orientation(0, 1)),    # stands on its short side
    ("triangle", 40.0, None),
    ("triangle", 100.0, None),
    (1, 200.0, None),                              # a random quadrilateral-to-heptagon
])
def test_zero_friction_polygons_agree_with_gamma(part, start, hand):
    res = _sim(part, 0, start, POLYGON_TOL, halvings=1)
    s = res.steps[0]
    assert res.converged
    assert s.start_margin_deg > 2
    if hand is not None:
        assert s.predicted["zero"] == hand
    assert s.distance["zero"] <= POLYGON_TOL, (s.simulated_deg, s.predicted["zero"].degrees())
    assert res.agreeing() == ["zero", "path", "literal", "wedge", "interval"]   # all coincide at mu = 0
    assert abs(s.squeeze.last.contact_gap) < 1e-3                              # both jaws touch


# ----------------------------------------------------------------- friction
@needs_pymunk
def test_start_inside_F_stays():
    res = _sim("triangle", "1/4", 40.0, POLYGON_TOL, halvings=1)
    s = res.steps[0]
    hull, gamma = _part("triangle")
    assert s.predicted["path"] == _near_orientation(40.0)         # in F: Gamma_d(theta) = theta
    assert s.predicted["zero"] == gamma(_near_orientation(40.0))
    assert angle_difference_deg(s.simulated_deg, 40.0) <= POLYGON_TOL
    assert not res.agrees("zero")                                  # zero friction would turn it by 10 deg
    assert res.agrees("path") and res.agrees("literal") and res.agrees("wedge") and res.agrees("interval")


@needs_pymunk
@pytest.mark.parametrize("seed, mu, start", [(1, "1/4", 45.5), (4, "1/4", 6.5)])
def test_engine_follows_the_path_reading_on_random_polygons(seed, mu, start):
    """Starts outside F whose rotation toward Gamma(theta) crosses F: the
    readings differ by over 10 degrees, and the engine wedges at the first
    point of F on the way (the path reading; the near end of the wedge
    outcome set), not at Gamma(theta) (literal, interval)."""
    res = _sim(seed, mu, start, POLYGON_TOL, halvings=2)
    s = res.steps[0]
    assert res.converged
    assert distance_deg(s.predicted["path"].degrees(), s.predicted["literal"]) > 10
    assert s.distance["path"] <= POLYGON_TOL
    assert s.distance["wedge"] == 0.0 or s.distance["wedge"] <= POLYGON_TOL
    assert s.distance["literal"] > 10 and s.distance["interval"] > 10 and s.distance["zero"] > 10
    assert res.agreeing() == ["path", "wedge"]


@needs_pymunk
def test_ellipse_zero_friction_and_path_reading():
    """The 3 x 2 ellipse from 20 degrees: at mu = 0 it turns to lie flat (0);
    at mu = 1/4 it wedges where F begins, at atan2(...) = 12.53 degrees (the
    path reading), not at 0 (literal; interval, since 20 is not in F)."""
    zero = _sim("ellipse-3x2", 0, 20.0, CURVED_TOL)
    assert zero.converged and zero.agrees("zero")
    assert zero.steps[0].predicted["zero"] == Orientation(1, 0)
    fr = _sim("ellipse-3x2", "1/4", 20.0, CURVED_TOL)
    s = fr.steps[0]
    assert fr.converged
    assert abs(s.predicted["path"].degrees() - 12.5288) < 1e-3
    assert s.predicted["literal"] == Orientation(1, 0)
    assert fr.agreeing() == ["path", "wedge"]
    assert s.polygon_distance["path"] <= CURVED_TOL        # the simulated polygon's own exact prediction


@needs_pymunk
def test_convergence_in_closing_speed():
    """Slower closing no longer changes the result: starting 8 times faster
    than the default, the halvings converge, and one more run at half the
    last speed lands within the threshold again (an independent re-run)."""
    hull, gamma = _part(1)
    poly = simulation_polygon(hull)
    settings = SqueezeSettings(speed=0.16, halvings=5)
    cs = converged_squeeze(poly.verts, 45.5, 0.25, settings)
    assert cs.converged and len(cs.runs) >= 2
    assert all(r.stalled and not r.escaped for r in cs.runs)
    again = squeeze(poly.verts, 45.5, 0.25, cs.last.speed / 2, settings)
    assert angle_difference_deg(again.final_deg, cs.final_deg) < settings.convergence_deg
    speeds = [r.speed for r in cs.runs]
    assert speeds == [0.16 / 2 ** k for k in range(len(speeds))]


# ----------------------------------------------------------------- plans
@needs_pymunk
def test_plan_replay_rectangle():
    """Rectangle from 70 degrees, gripper at 0 then 135: it stands on its
    short side (90), then at -45 relative to the gripper it lies flat on the
    gripper: 135."""
    acts = [(Orientation(1, 0), 0.0), (Orientation(-1, 1), 135.0)]
    res = _sim("rectangle-2x1", 0, 70.0, POLYGON_TOL, acts, halvings=1)
    assert [s.predicted["zero"] for s in res.steps] == [Orientation(0, 1), Orientation(-1, 1)]
    assert res.agrees("zero")
    assert angle_difference_deg(res.final_deg, 135.0) <= POLYGON_TOL
    assert angle_difference_deg(res.steps[1].relative_start_deg, 315.0) <= POLYGON_TOL


@needs_pymunk
def test_plan_replay_with_friction_sets():
    """Triangle at mu = 1/4 from 40 (inside F), gripper at 0 then 30: the
    part stays at 40, then turns to lie flat on the gripper (30).  The
    non-deterministic outcome sets are pushed through the whole plan; the
    first is F's closure on the way plus Gamma(40), and the simulated part
    lies in every one."""
    acts = [(Orientation(1, 0), 0.0), (_near_orientation(30.0), 30.0)]
    res = _sim("triangle", "1/4", 40.0, POLYGON_TOL, acts, halvings=1)
    first = res.steps[0].predicted["wedge"]
    hull, gamma = _part("triangle")
    assert first[-1] == (gamma(_near_orientation(40.0)),) * 2
    assert res.agrees("path") and res.agrees("wedge") and res.agrees("interval")
    assert angle_difference_deg(res.final_deg, 30.0) <= POLYGON_TOL


@needs_pymunk
def test_planner_plan_orients_the_simulated_part():
    """The planner's verified plan for pie-40 (zero friction), replayed in
    the engine from unrelated starts: every start ends at the plan's final
    orientation modulo the period (180 degrees), and every step agrees with
    the exact chain."""
    from exactgrasp.planning import plan

    hull, gamma = _part("pie-40")
    result = plan(gamma)
    assert result.verified
    acts = [(a, a.degrees()) for a in result.actions]
    final = result.final.degrees()
    for start in (10.0, 100.0, 230.0):
        res = simulate(hull, gamma, Fraction(0), _near_orientation(start), start, acts,
                       SqueezeSettings(halvings=1), CURVED_TOL)
        assert res.agrees("zero")
        assert res.steps[-1].predicted["zero"] in (result.final, result.final.plus_pi())
        assert angle_difference_deg(res.final_deg % 180.0, final % 180.0) <= CURVED_TOL


# ----------------------------------------------------------------- pieces
def test_sampled_polygon_is_exactly_on_the_ellipse():
    _, hull, _ = _analyse("ellipse-3x2")
    poly = simulation_polygon(hull, facet_deg=1.0)
    assert not poly.is_part and poly.kind == "sampled"
    vs = poly.hull.vertices()
    assert all(isinstance(x, Fraction) or isinstance(x, int) for v in vs for x in v)
    assert all(Fraction(x) ** 2 / 9 + Fraction(y) ** 2 / 4 == 1 for x, y in vs)
    assert 300 <= len(vs) <= 420          # about 360 / 1 degree of tangent turning
    turns = []
    n = len(poly.verts)
    for i in range(n):
        (ax, ay), (bx, by), (cx, cy) = poly.verts[i - 1], poly.verts[i], poly.verts[(i + 1) % n]
        turns.append(math.degrees(math.atan2((bx - ax) * (cy - by) - (by - ay) * (cx - bx),
                                             (bx - ax) * (cx - bx) + (by - ay) * (cy - by))))
    assert all(0 < t < 1.2 for t in turns)            # convex, counter-clockwise, about 1 degree each
    assert abs(sum(turns) - 360) < 1e-6


def test_rational_polygon_is_simulated_as_is():
    _, hull, _ = _analyse("triangle")
    poly = simulation_polygon(hull)
    assert poly.is_part and poly.hull is hull and poly.n_vertices == 3
    assert max(math.hypot(x, y) for x, y in poly.verts) == pytest.approx(1.0)


def test_distance_to_points_and_wrapping_arcs():
    a, b = Orientation(1, -1), Orientation(1, 1)          # the closed arc [315, 45] through 0
    assert distance_deg(0.0, [(a, b)]) == 0.0
    assert distance_deg(50.0, [(a, b)]) == pytest.approx(5.0)
    assert distance_deg(300.0, [(a, b)]) == pytest.approx(15.0)
    assert distance_deg(359.0, Orientation(1, 0)) == pytest.approx(1.0)
    assert distance_deg(180.0, [(b, b)]) == pytest.approx(135.0)


# ----------------------------------------------------------------- CLI
@needs_pymunk
def test_cli_json(capsys, monkeypatch):
    monkeypatch.setenv("EXACTGRASP_PROGRESS", "30")  # the run lines are progress: on, but no stage lines
    code, out, err = run(capsys, "simulate", "triangle", "--mu", "1/4", "--start", "40", "--json",
                         "--halvings", "1")
    assert code == 0, err
    j = json.loads(out)
    assert j["part"] == "triangle" and j["mu"] == "1/4" and j["plan"] is None
    assert j["start_is_exact"] is False and j["start_deg"] == 40.0
    s = j["steps"][0]
    assert s["predicted"]["path"]["value"] == j["start"]           # a start in F stays put, exactly
    assert j["agrees"] == {"zero": False, "path": True, "literal": True, "wedge": True, "interval": True}
    assert s["speed_convergence"]["converged"] and j["converged"]
    assert len(s["speed_convergence"]["runs"]) == 2
    assert j["polygon"] == {"vertices": 3, "kind": "part", "sampled": False, "facet_deg": None}
    assert "exactgrasp: simulate: step 1/1: jaw speed 0.02 R/s" in err   # progress on stderr (the shared Progress)


@needs_pymunk
def test_cli_text_and_animation(capsys, tmp_path):
    gif = tmp_path / "trace.gif"
    code, out, err = run(capsys, "simulate", "triangle", "--mu", "1/4", "--start", "40", "--plan", "0,atan2(4, 7)",
                         "--animate", str(gif), "--halvings", "1", "--quiet")
    assert code == 0, err
    assert err == ""
    assert "step 2/2: gripper at 29.7449 deg" in out                 # atan2(4, 7), exact angles as plan --json gives
    assert "the simulation agrees with: path, literal, wedge, interval" in out
    data = gif.read_bytes()
    assert data[:6] in (b"GIF89a", b"GIF87a")
    from PIL import Image

    with Image.open(gif) as im:
        assert im.n_frames > 20


@pytest.mark.parametrize("args, needles", [
    (["--start", "40", "--mu", "-1"], ["--mu -1", ">= 0"]),
    (["--start", "40", "--mu", "x"], ["--mu x"]),
    (["--start", "forty"], ["--start forty"]),
    (["--start", "40", "--plan", "0,,30"], ["--plan 0,,30"]),
    (["--start", "40", "--plan", "0,abc"], ["--plan abc"]),
    (["--start", "40", "--plan", "0,atan2(1,"], ["--plan atan2(1,"]),
    (["--start", "40", "--speed", "0"], ["--speed 0", "> 0"]),
    (["--start", "40", "--halvings", "-1"], ["--halvings -1"]),
    (["--start", "40", "--tolerance", "nan"], ["--tolerance nan"]),
    (["--start", "40", "--animate", "out.png"], ["out.png", ".gif"]),
    (["--start", "40", "--animate", "/nonexistent-dir/x.gif"], ["/nonexistent-dir/x.gif", "does not exist"]),
])
def test_cli_errors(capsys, tmp_path, args, needles):
    code, out, err = run(capsys, "simulate", "triangle", *args)
    assert code == 2 and out == ""
    assert_one_line_error(err, *needles)


@needs_pymunk          # without pymunk that error comes first (before any work)
def test_cli_unknown_part(capsys):
    code, out, err = run(capsys, "simulate", "no-such-part", "--start", "10")
    assert code == 2
    assert_one_line_error(err, "no-such-part")


def test_cli_without_pymunk(capsys, monkeypatch, tmp_path):
    monkeypatch.setitem(sys.modules, "pymunk", None)     # import pymunk now raises ImportError
    gif = tmp_path / "x.gif"
    code, out, err = run(capsys, "simulate", "triangle", "--start", "40", "--animate", str(gif))
    assert code == 2 and out == ""
    assert_one_line_error(err, PYMUNK_MISSING)
    assert not gif.exists()
