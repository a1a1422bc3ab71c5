"""The friction commands of the CLI: ``frictional``, ``grasp
--model deterministic|nondeterministic``, ``bounds``, ``closedform``.

Exact strings are read back and compared exactly (as Orientations) with
values derived here by hand; degrees are display floats, compared within
1e-9.  Errors must be one line, exit status 2, no traceback and no file.
"""
from __future__ import annotations

import importlib.util
import json
import re
import sys
import types

import pytest

from exactgrasp import cli
from exactgrasp.cli import main

from support import PIECE_FIELDS, PNG_MAGIC, assert_one_line_error, run
from exactgrasp.mechanics import DETERMINISTIC_READINGS, NONDETERMINISTIC_READINGS
from exactgrasp.numbers import Orientation


INTERVAL_FIELDS = {"start_deg", "end_deg", "start", "end"}


def run_json(capsys, *argv):
    code, out, err = run(capsys, *argv, "--json")
    assert code == 0, err
    return json.loads(out)


def orientation(text):
    """Read back an exact "atan2(Y, X)" string (Y, X exact numbers)."""
    from exactgrasp.parts.expr import parse_orientation
    assert re.fullmatch(r"atan2\((.*)\)", text), text
    return parse_orientation(text)


def check_intervals(intervals):
    assert intervals
    for iv in intervals:
        assert set(iv) == INTERVAL_FIELDS
        assert 0 <= iv["start_deg"] < 360
        assert iv["start_deg"] < iv["end_deg"] <= iv["start_deg"] + 360
        assert abs(orientation(iv["start"]).degrees() - iv["start_deg"]) < 1e-9
        assert abs(orientation(iv["end"]).degrees() - iv["end_deg"] % 360) < 1e-9
    starts = [iv["start_deg"] for iv in intervals]
    assert starts == sorted(starts)


def check_pieces(fn):
    assert set(fn) == {"period_deg", "pieces"}
    pieces = fn["pieces"]
    assert pieces and 0 <= pieces[0]["start_deg"] < 360
    for p in pieces:
        assert set(p) == PIECE_FIELDS
    for a, b in zip(pieces, pieces[1:]):
        assert a["start_deg"] < b["start_deg"] and a["end"] == b["start"]


# The ellipse x = 3 cos t, y = 2 sin t (a = 3, b = 2) is symmetric, so its
# contacts are p and -p and the segment joining them is along p.  The outward
# normal at p is along (b cos t, a sin t), and the angle between p and the
# normal has tangent cross/dot = (a^2 - b^2) sin t cos t / (a b) = (5/12) sin 2t.
# Frictional at mu = 1/4 iff |sin 2t| < 3/5 iff |tan t| < 1/3 or |tan t| > 3.
# The normal's direction phi has tan phi = (a/b) tan t, so |tan phi| < 1/2 or
# |tan phi| > 9/2; the upper jaw's normal in the part frame at theta is
# (sin theta, cos theta), i.e. phi = 90 deg - theta, tan phi = cot theta.  So F
# is |tan theta| > 2 (around 90 and 270 deg) or |tan theta| < 2/9 (around 0 and
# 180 deg), and sup (5/12)|sin 2t| = 5/12 is mu_disk (the paper's Figure 8:
# "2 mu a b / (a^2 - b^2) < 1").
ELLIPSE_F = [
    (Orientation(1, 2), Orientation(-1, 2)),      # (63.43..., 116.56...)
    (Orientation(-9, 2), Orientation(-9, -2)),    # (167.47..., 192.52...)
    (Orientation(-1, -2), Orientation(1, -2)),    # (243.43..., 296.56...)
    (Orientation(9, -2), Orientation(9, 2)),      # (347.47..., 12.52... + 360)
]


# ------------------------------------------------------------ frictional

def test_frictional_ellipse_json(capsys):
    r = run_json(capsys, "frictional", "ellipse-3x2", "--mu", "1/4")
    assert set(r) == {"part", "mu", "model", "full", "intervals"}
    assert r["part"] == "ellipse-3x2" and r["mu"] == "1/4" and r["model"] == "frictional"
    assert r["full"] is False
    ivs = r["intervals"]
    assert len(ivs) == 4
    check_intervals(ivs)
    for iv, (a, b) in zip(ivs, ELLIPSE_F):
        assert orientation(iv["start"]) == a and orientation(iv["end"]) == b
    assert abs(ivs[0]["start_deg"] - 63.43494882292201) < 1e-9
    assert abs(ivs[0]["end_deg"] - 116.56505117707799) < 1e-9
    assert abs(ivs[3]["end_deg"] - (360 + 12.528807709151511)) < 1e-9


def test_frictional_mu_spellings_agree(capsys):
    a = run_json(capsys, "frictional", "ellipse-3x2", "--mu", "1/4")
    b = run_json(capsys, "frictional", "ellipse-3x2", "--mu", "0.25")
    assert a == b


def test_frictional_rectangle_exact(capsys):
    # vertex-vertex: F is the open arc of half-width atan(6/25) about atan2(2, 1)
    # (the diagonal vertical): tan(atan 2 -+ atan(6/25)) = 44/37 and 56/13
    r = run_json(capsys, "frictional", "rectangle-2x1", "--mu", "0.24")
    assert r["mu"] == "6/25"
    check_intervals(r["intervals"])
    assert [(iv["start"], iv["end"]) for iv in r["intervals"]] == [
        ("atan2(44, 37)", "atan2(56, 13)"), ("atan2(56, -13)", "atan2(44, -37)"),
        ("atan2(-44, -37)", "atan2(-56, -13)"), ("atan2(-56, 13)", "atan2(-44, 37)")]


def test_frictional_full_and_empty(capsys):
    r = run_json(capsys, "frictional", "disk", "--mu", "1/10")
    assert r["full"] is True
    r = run_json(capsys, "frictional", "rectangle-2x1", "--mu", "0")
    assert r["full"] is False and r["intervals"] == []
    # above mu_disk = 5/12 the ellipse is frictional everywhere; at it, not
    assert run_json(capsys, "frictional", "ellipse-3x2", "--mu", "0.4167")["full"] is True
    assert run_json(capsys, "frictional", "ellipse-3x2", "--mu", "5/12")["full"] is False


def test_frictional_table(capsys):
    code, out, err = run(capsys, "frictional", "ellipse-3x2", "--mu", "1/4")
    assert code == 0, err
    assert "part: ellipse-3x2" in out and "mu = 1/4" in out and "4 open intervals" in out
    rows = [ln for ln in out.splitlines() if re.match(r"\s*\d+\s+\d", ln)]
    assert len(rows) == 4 and "63.4349" in rows[0] and "116.5651" in rows[0]


def test_cones_exact_and_degrees(capsys):
    r = run_json(capsys, "frictional", "ellipse-3x2", "--mu", "1/4", "--cones", "90")
    assert r["cones"] == {"input": "90", "theta": "atan2(1, 0)", "theta_deg": 90.0, "exact_input": True,
                          "frictional": True}
    r = run_json(capsys, "frictional", "ellipse-3x2", "--mu", "1/4", "--cones", "atan2(1, 1)")
    assert r["cones"]["frictional"] is False and r["cones"]["exact_input"] is True
    # F is open: its boundary atan2(2, 1) is not frictional, a bit inside is
    r = run_json(capsys, "frictional", "ellipse-3x2", "--mu", "1/4", "--cones", "atan2(2, 1)")
    assert r["cones"]["frictional"] is False
    r = run_json(capsys, "frictional", "ellipse-3x2", "--mu", "1/4", "--cones", "atan2(2001, 1000)")
    assert r["cones"]["frictional"] is True
    # an exact string of the output is accepted as it is
    b = run_json(capsys, "frictional", "ellipse-3x2", "--mu", "1/4")["intervals"][0]["end"]
    r = run_json(capsys, "frictional", "ellipse-3x2", "--mu", "1/4", "--cones", b)
    assert r["cones"]["frictional"] is False and r["cones"]["theta"] == b
    # degrees with an irrational tangent: an exact stand-in, reported as such
    r = run_json(capsys, "frictional", "rectangle-2x1", "--mu", "0.24", "--cones", "60")
    assert r["cones"]["exact_input"] is False and r["cones"]["frictional"] is True
    assert abs(r["cones"]["theta_deg"] - 60) < 1e-9


def test_cones_refuses_degrees_at_a_boundary(capsys):
    code, out, err = run(capsys, "frictional", "ellipse-3x2", "--mu", "1/4", "--cones", "63.43494882292201")
    assert code == 2 and out == ""
    assert_one_line_error(err, "boundary of F", "atan2(Y, X)")


@pytest.mark.parametrize("theta, needle", [("abc", "--cones abc"), ("atan2(1)", "two numbers"),
                                           ("atan2(0, 0)", "not an orientation"), ("sqrt(2)", "rational")])
def test_cones_bad_theta(theta, needle, tmp_path, capsys):
    target = tmp_path / "c.png"
    code, out, err = run(capsys, "frictional", "ellipse-3x2", "--mu", "1/4", "--cones", theta, "--plot", str(target))
    assert code == 2 and out == ""
    assert_one_line_error(err, needle)
    assert not target.exists()


def test_frictional_plots(tmp_path, capsys):
    for argv in (["--cones", "atan2(1, 10)"], ["--cones", "45"], []):
        target = tmp_path / f"f{len(argv)}{argv[-1][:2] if argv else ''}.png"
        code, out, err = run(capsys, "frictional", "ellipse-3x2", "--mu", "1/4", *argv, "--plot", str(target))
        assert code == 0, err
        assert target.read_bytes().startswith(PNG_MAGIC)
        assert f"plot written to {target}" in out
    assert [p for p in tmp_path.iterdir() if p.name.endswith(".tmp")] == []


# ----------------------------------------------------------------- grasp

def test_readings_match_library():
    assert cli.READINGS["deterministic"] == DETERMINISTIC_READINGS
    assert cli.READINGS["nondeterministic"] == NONDETERMINISTIC_READINGS


def test_deterministic_path_vs_literal(capsys):
    path = run_json(capsys, "grasp", "ellipse-3x2", "--model", "deterministic", "--mu", "1/4")
    literal = run_json(capsys, "grasp", "ellipse-3x2", "--model", "deterministic", "--mu", "1/4",
                       "--reading", "literal")
    for r, reading in ((path, "path"), (literal, "literal")):
        assert set(r) == {"part", "model", "reading", "mu", "period_deg", "pieces"}
        assert (r["model"], r["reading"], r["mu"]) == ("deterministic", reading, "1/4")
        check_pieces({"period_deg": r["period_deg"], "pieces": r["pieces"]})
        assert r["period_deg"] == 180.0
    assert path["pieces"] != literal["pieces"]
    # the same pieces: steps between the arcs of F, ramps on them ...
    assert [(p["kind"], p["start"]) for p in path["pieces"]] == [(p["kind"], p["start"]) for p in literal["pieces"]]
    assert [p["kind"] for p in path["pieces"]] == ["step", "ramp"] * 4
    s_path, s_lit = path["pieces"][0], literal["pieces"][0]
    assert orientation(s_path["start"]) == Orientation(9, 2)
    # ... but on (12.5, 63.4) the part turning back to 0 wedges at F's boundary
    # atan2(2, 9) in the path reading, and ends at Gamma = 0 in the literal one
    assert orientation(s_path["fixed"]) == Orientation(9, 2)
    assert s_lit["fixed"] == "atan2(0, 1)" and s_lit["fixed_deg"] == 0.0


def test_deterministic_mu_zero_is_zero_friction(capsys):
    zero = run_json(capsys, "grasp", "pie-40")
    det = run_json(capsys, "grasp", "pie-40", "--model", "deterministic", "--mu", "0")
    assert det["pieces"] == zero["pieces"] and det["mu"] == "0"


@pytest.mark.parametrize("reading", [None, "wedge", "interval"])
def test_nondeterministic_rectangle(reading, capsys):
    extra = ["--reading", reading] if reading else []
    r = run_json(capsys, "grasp", "rectangle-2x1", "--model", "nondeterministic", "--mu", "0.24", *extra)
    assert set(r) == {"part", "model", "reading", "mu", "frictional", "upper", "lower"}
    assert (r["model"], r["reading"], r["mu"]) == ("nondeterministic", reading or "wedge", "6/25")
    check_intervals(r["frictional"])
    assert len(r["frictional"]) == 4
    for key in ("upper", "lower"):
        check_pieces(r[key])
        # Figure 11: every fixed point is undisturbed by friction at mu = 0.24
        assert {p["fixed"] for p in r[key]["pieces"] if p["kind"] == "step"} == {
            "atan2(1, 0)", "atan2(0, -1)", "atan2(-1, 0)", "atan2(0, 1)"}
    # Gamma_1 >= Gamma_2: the max leaves F's arcs on the way up at once
    up = [p for p in r["upper"]["pieces"] if p["kind"] == "step"][0]
    lo = [p for p in r["lower"]["pieces"] if p["kind"] == "step"][0]
    assert (up["start"], lo["start"]) == ("atan2(2, 1)", "atan2(56, 13)")


def test_nondeterministic_table(capsys):
    code, out, err = run(capsys, "grasp", "rectangle-2x1", "--model", "nondeterministic", "--mu", "0.24")
    assert code == 0, err
    assert "reading wedge" in out and "Gamma_1" in out and "Gamma_2" in out and "atan2(44, 37)" in out


@pytest.mark.parametrize("model, part, mu", [("deterministic", "ellipse-3x2", "1/4"),
                                             ("nondeterministic", "rectangle-2x1", "0.24")])
def test_friction_grasp_plot(model, part, mu, tmp_path, capsys):
    target = tmp_path / "map.png"
    code, out, err = run(capsys, "grasp", part, "--model", model, "--mu", mu, "--plot", str(target), "--json")
    assert code == 0, err
    assert json.loads(out)["model"] == model
    assert target.read_bytes().startswith(PNG_MAGIC)


@pytest.mark.parametrize("mu", ["abc", "-1", "inf", "sqrt(2)", "1/0"])
@pytest.mark.parametrize("argv", [["frictional", "ellipse-3x2"],
                                  ["grasp", "ellipse-3x2", "--model", "deterministic"],
                                  ["grasp", "ellipse-3x2", "--model", "nondeterministic"]])
def test_bad_mu(argv, mu, tmp_path, capsys):
    target = tmp_path / "never.png"
    code, out, err = run(capsys, *argv, "--mu", mu, "--plot", str(target))
    assert code == 2 and out == ""
    assert_one_line_error(err, f"--mu {mu}")
    assert not target.exists() and list(tmp_path.iterdir()) == []


def test_reading_must_fit_model(capsys):
    code, out, err = run(capsys, "grasp", "ellipse-3x2", "--model", "deterministic", "--mu", "1/4",
                         "--reading", "wedge")
    assert code == 2 and out == ""
    assert_one_line_error(err, "--reading wedge", "deterministic", "path, literal")
    code, out, err = run(capsys, "grasp", "ellipse-3x2", "--model", "nondeterministic", "--mu", "1/4",
                         "--reading", "path")
    assert code == 2
    assert_one_line_error(err, "--reading path", "wedge, interval")


def test_friction_model_needs_mu(tmp_path, capsys):
    target = tmp_path / "x.png"
    code, out, err = run(capsys, "grasp", "ellipse-3x2", "--model", "nondeterministic", "--plot", str(target))
    assert code == 2 and out == ""
    assert_one_line_error(err, "needs --mu")
    assert not target.exists()


# ---------------------------------------------------------------- bounds

def test_bounds_rectangle(capsys):
    r = run_json(capsys, "bounds", "rectangle-2x1")
    assert r["part"] == "rectangle-2x1"
    assert (r["mu1"], r["mu2"], r["mu_disk"]) == ("1/2", "none", "2")
    assert (r["mu1_float"], r["mu2_float"], r["mu_disk_float"]) == (0.5, None, 2.0)
    assert {"mu_critical", "mu_critical_float"} <= set(r)


def test_bounds_ellipse(capsys):
    r = run_json(capsys, "bounds", "ellipse-3x2")
    assert r["mu_disk"] == "5/12" and abs(r["mu_disk_float"] - 5 / 12) < 1e-15


def test_bounds_text(capsys):
    code, out, err = run(capsys, "bounds", "rectangle-2x1")
    assert code == 0, err
    assert "mu1 = tan(alpha1) = 1/2" in out and "mu_disk = 2" in out and "none" in out


# ------------------------------------------------------------ closedform

def test_closedform_missing_module(monkeypatch, capsys):
    monkeypatch.setitem(sys.modules, "exactgrasp.closedforms", None)  # import fails as if absent
    code, out, err = run(capsys, "closedform", "ellipse")
    assert code == 2 and out == ""
    assert_one_line_error(err, "closed forms are not available")


def test_closedform_prints_derivation(monkeypatch, capsys):
    fake = types.ModuleType("exactgrasp.closedforms")
    fake.FAMILIES = ("ellipse",)
    fake.derive = lambda family: {"condition": "mu < (a**2 - b**2)/(2*a*b)", "parameters": ["a", "b"]}
    monkeypatch.setitem(sys.modules, "exactgrasp.closedforms", fake)
    code, out, err = run(capsys, "closedform", "ellipse")
    assert code == 0, err
    assert "family: ellipse" in out and "condition: mu < (a**2 - b**2)/(2*a*b)" in out
    assert "parameters: a, b" in out
    r = run_json(capsys, "closedform", "ellipse")
    assert r["family"] == "ellipse" and r["parameters"] == ["a", "b"]
    code, out, err = run(capsys, "closedform", "teapot")
    assert code == 2
    assert_one_line_error(err, "teapot", "ellipse")


@pytest.mark.skipif(importlib.util.find_spec("exactgrasp.closedforms") is None,
                    reason="exactgrasp.closedforms not written yet")
def test_closedform_real_module(capsys):
    from exactgrasp import closedforms

    family = str(list(closedforms.FAMILIES)[0])
    code, out, err = run(capsys, "closedform", family)
    assert code == 0, err
    assert out.startswith(f"family: {family}\n")
    r = run_json(capsys, "closedform", family)
    assert r["family"] == family and not any(k.startswith("_") for k in r)


def test_frictional_check_reports_agreement(capsys):
    code = main(["frictional", "ellipse-3x2", "--mu", "1/4", "--check", "--json"])
    out = capsys.readouterr().out
    assert code == 0
    check = json.loads(out)["check"]
    assert check["ok"] is True and check["disagreements"] == []
    assert check["samples"] > 10 and check["lemma1_bound_checks"] > 0 and check["digits"] == 50
