"""Display floats never overflow (exactgrasp/display.py).

The number grammar admits any exact rational, so ``--mu 1e400`` and part
coordinates of ``1e400`` (the integer 10**400) are valid inputs; they used to
end in an internal error (OverflowError, exit 1) wherever a float was made
for display.  Checked here:

* ``display_float`` saturates, ``display_atan_degrees`` reaches 90 degrees;
* ``display_scale`` leaves ordinary parts unscaled (the plots of every part
  file people use are unchanged) and brings huge and tiny parts to about 1;
* the scaled outline of a 10**400 triangle is the outline of the same
  triangle at size 1 (the scaling is exact, so the floats agree to rounding);
* every command with ``--plot`` on such parts, and ``frictional`` and
  ``simulate`` at ``--mu 1e400``, exit 0 and write a PNG; ``simulate``
  squeezes a 10**±400 triangle exactly like the unit one.
"""
from __future__ import annotations

import json
import math
from fractions import Fraction

import pytest

from exactgrasp import convex_hull
from exactgrasp.display import DisplayScale, display_atan_degrees, display_float, display_scale
from exactgrasp.parts.builtin import load_builtin
from exactgrasp.parts.loader import part_from_dict
from exactgrasp.plotting import diameter_samples, part_outline

from support import PNG_MAGIC, run


def test_display_float_saturates():
    assert display_float(10 ** 400) == math.inf
    assert display_float(-10 ** 400) == -math.inf
    assert display_float(Fraction(1, 10 ** 400)) == 0.0
    assert display_float(Fraction(10 ** 400 + 1, 2)) == math.inf
    assert display_float(Fraction(1, 3)) == 1 / 3
    assert display_atan_degrees(10 ** 400) == 90.0
    assert display_atan_degrees(Fraction(1)) == 45.0


def test_ordinary_parts_are_not_scaled():
    for name in ("square", "pie-40", "ellipse-3x2", "stadium", "disk", "hexagon"):
        assert display_scale(convex_hull(load_builtin(name))).exponent == 0, name


@pytest.mark.parametrize("exp", [400, -400, 150, -150])
def test_huge_and_tiny_parts_drawn_at_true_shape(exp):
    big = convex_hull(part_from_dict({"name": "t", "polygon": [[0, 0], [f"3e{exp}", 0], [f"1e{exp}", f"2e{exp}"]]}))
    unit = convex_hull(part_from_dict({"name": "t", "polygon": [[0, 0], [3, 0], [1, 2]]}))
    sc = display_scale(big)
    assert sc.exponent == -exp, sc
    # the exact factor brings the part to size 1 exactly here: same floats as the unit triangle
    got = sorted(part_outline(big)[2])
    want = sorted(part_outline(unit)[2])
    assert got == pytest.approx(want, rel=1e-15, abs=0)
    # d(theta) in the same drawn units
    d_big = diameter_samples(big, [0.0, 30.0, 90.0])
    d_unit = diameter_samples(unit, [0.0, 30.0, 90.0])
    assert list(d_big) == pytest.approx(list(d_unit), rel=1e-12)


def test_scale_of_circle_arcs_and_rational_curves():
    disk = {"name": "bigdisk", "disk": {"r": "1e400"}}
    hull = convex_hull(part_from_dict(disk))
    sc = display_scale(hull)
    assert sc.exponent == -400
    pts = part_outline(hull)[0]
    assert all(math.isfinite(x) and math.isfinite(y) for x, y in pts)
    assert max(math.hypot(x, y) for x, y in pts) == pytest.approx(1.0, rel=1e-9)
    ell = convex_hull(part_from_dict({"name": "bigell", "ellipse": {"a": "3e300", "b": "2e300"}}))
    assert display_scale(ell).exponent in (-300, -301)
    pts = part_outline(ell)[0]
    xs = [p[0] for p in pts]
    ys = [p[1] for p in pts]
    f = 10.0 ** display_scale(ell).exponent * 1e300
    assert max(xs) == pytest.approx(3 * f, rel=1e-6) and max(ys) == pytest.approx(2 * f, rel=1e-6)


def test_display_scale_label():
    assert DisplayScale(0).label() == "" and DisplayScale(0).unit() == ""
    assert "10^{400}" in DisplayScale(-400).label()


@pytest.fixture
def huge_part(tmp_path):
    p = tmp_path / "huge.json"
    p.write_text(json.dumps({"name": "huge", "polygon": [["0", "0"], ["3e400", "0"], ["1e400", "2e400"]]}))
    return str(p)


@pytest.mark.parametrize("argv", [
    ["grasp", "{part}"], ["grasp", "{part}", "--model", "deterministic", "--mu", "1/3"],
    ["show", "{part}"], ["frictional", "{part}", "--mu", "1/4"],
    ["frictional", "{part}", "--mu", "1/4", "--cones", "10"], ["plan", "{part}"],
    ["plan", "{part}", "--model", "nondeterministic", "--mu", "1/10"], ["symmetral", "{part}"],
    ["dual", "{part}", "--mu", "1/4"]])
def test_plots_of_huge_parts(capsys, tmp_path, huge_part, argv):
    out = tmp_path / "p.png"
    code, stdout, err = run(capsys, *[a.format(part=huge_part) for a in argv], "--plot", str(out))
    assert code == 0, err
    assert out.read_bytes().startswith(PNG_MAGIC)


def test_frictional_mu_1e400(capsys, tmp_path):
    code, out, err = run(capsys, "frictional", "square", "--mu", "1e400")
    assert code == 0, err
    assert "alpha = atan(mu) = 90.0000 deg" in out
    assert "F is the whole circle" in out
    code, out, err = run(capsys, "frictional", "square", "--mu", "1e400+1/2", "--plot", str(tmp_path / "f.png"))
    assert code == 0, err
    code, out, err = run(capsys, "frictional", "square", "--mu", "1e400", "--json")
    assert json.loads(out)["mu"] == str(10 ** 400)


def test_simulate_mu_1e400(capsys):
    pytest.importorskip("pymunk")
    from exactgrasp.simulation.replay import ENGINE_MU_MAX, engine_mu

    assert engine_mu(10 ** 400) == ENGINE_MU_MAX
    code, out, err = run(capsys, "simulate", "square", "--mu", "1e400", "--start", "10", "--json")
    assert code == 0, err
    doc = json.loads(out)
    assert doc["mu"] == str(10 ** 400)


@pytest.mark.parametrize("exp", ["e400", "e-400"])
def test_simulate_huge_and_tiny_parts_like_the_unit_part(capsys, tmp_path, exp):
    """simulate scales a huge or tiny part exactly before the engine sees it:
    the 10**±400 triangle squeezes exactly like the unit one (same floats)."""
    pytest.importorskip("pymunk")
    results = []
    for name, pts in (("unit", [[0, 0], [3, 0], [1, 2]]),
                      ("scaled", [[0, 0], [f"3{exp}", 0], [f"1{exp}", f"2{exp}"]])):
        p = tmp_path / f"{name}.json"
        p.write_text(json.dumps({"name": "t", "polygon": pts}))
        code, out, err = run(capsys, "simulate", str(p), "--mu", "1/4", "--start", "40", "--json", "--halvings", "1")
        assert code == 0, err
        results.append(json.loads(out))
    a, b = results
    assert a["final_deg"] == b["final_deg"]
    assert a["agrees"] == b["agrees"]
    assert a["steps"][0]["predicted"] == b["steps"][0]["predicted"]
