"""QA pass over the command line: defects found by trying the README as a new user."""
import os
import subprocess
import sys

import pytest

from support import assert_one_line_error, run


# --------------------------------------------------------------- huge degree values
# cli/common.py parse_theta: float(Fraction(10**400)) raises OverflowError, which
# reaches main() as an internal error (exit 1) instead of a one-line usage error.
@pytest.mark.parametrize("argv", [
    ("frictional", "rectangle-2x1", "--mu", "1/4", "--cones", "1e400"),
    ("simulate", "rectangle-2x1", "--start", "1e400"),
])
def test_huge_degree_value_is_a_one_line_usage_error(capsys, argv):
    code, out, err = run(capsys, *argv)
    assert code == 2, err
    assert_one_line_error(err, "1e400")
    assert out == ""


# --------------------------------------------------------------- progress stage names
def test_plan_names_its_search_stage_on_stderr():
    """`plan` reported every second of a long search as "grasp function: still
    working", because the search never named its own stage."""
    env = dict(os.environ, EXACTGRASP_PROGRESS="0")
    r = subprocess.run([sys.executable, "-m", "exactgrasp", "plan", "rectangle-2x1"], capture_output=True,
                       text=True, env=env, timeout=120)
    assert r.returncode == 0, r.stderr
    stages = [line for line in r.stderr.splitlines() if line.startswith("exactgrasp: ")]
    assert stages and "plan" in stages[-1], stages
    assert "grasp function" not in stages[-1]


# --------------------------------------------------------------- documented JSON fields
PLAN_FIELDS = {"part", "model", "reading", "mu", "feasible", "length", "actions_deg", "actions", "final_deg",
               "final", "period_deg", "optimal", "verified", "algorithm", "optimality", "lower_bound", "status",
               "margin", "margin_deg", "margin_kind", "margin_lower_deg", "safe_windows_deg", "margin_note",
               "best_margin_upper_deg"}


@pytest.mark.parametrize("argv,feasible", [(("plan", "pie-40"), True), (("plan", "disk"), False)])
def test_plan_json_fields_are_the_documented_ones(capsys, argv, feasible):
    import json
    code, out, err = run(capsys, *argv, "--json")
    assert code == 0, err
    d = json.loads(out)
    want = PLAN_FIELDS | (set() if feasible else {"reason", "proven", "no_plan_kind"})
    assert set(d) == want
    assert d["feasible"] is feasible
    assert (d["final"] is None) is (not feasible)


def test_bounds_json_infinite_mu1_float_is_null(capsys):
    """README: mu1 = "inf" when alpha1 >= 90 degrees, with mu1_float null (JSON has no Infinity)."""
    import json
    code, out, err = run(capsys, "bounds", "ellipse-3x2", "--json")
    assert code == 0, err
    d = json.loads(out)
    assert d["mu1"] == "inf" and d["mu1_float"] is None
    assert d["mu2"] == "none" and d["mu2_float"] is None


def test_irrational_point_with_a_curve(capsys, tmp_path):
    """README Limits: irrational points may be combined with curves."""
    import json
    f = tmp_path / "d.json"
    f.write_text(json.dumps({"curves": [{"x": "(1 - t**2)/(1 + t**2)", "y": "2*t/(1 + t**2)", "t": [-1, 1]}],
                             "points": [["-1/2", "sqrt(2)"]]}))
    code, out, err = run(capsys, "show", str(f), "--json")
    assert code == 0, err
    d = json.loads(out)
    assert [(v["x"], v["y"]) for v in d["vertices"]] == [("0", "-1"), ("-1/2", "sqrt(2)")]
    assert d["arcs"] and all(a["x"] == "(-t**2 + 1)/(t**2 + 1)" for a in d["arcs"])
