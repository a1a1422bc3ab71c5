"""`exactgrasp plan` margin output: JSON fields, text windows, --margin, --frontier,
and one-line refusals of bad options (docs/planning.md, "Margins")."""
import json
from fractions import Fraction

from exactgrasp import convex_hull, grasp_function
from exactgrasp.parts.builtin import load_builtin
from exactgrasp.parts.expr import parse_orientation
from exactgrasp.planning import verify_plan
from exactgrasp.planning.margin import certify_margin, certify_typed
from tests.support import assert_one_line_error, run


def test_plan_json_has_certified_margin_fields(capsys):
    code, out, err = run(capsys, "plan", "rectangle-2x1", "--json")
    assert code == 0, err
    d = json.loads(out)
    assert d["status"] == "feasible" and d["margin_kind"] == "exact"
    g = grasp_function(convex_hull(load_builtin("rectangle-2x1")))
    acts = [parse_orientation(a) for a in d["actions"]]
    c = certify_margin(g, acts)
    # independent re-certification of what was printed: exact string, float and bound agree
    assert d["margin"] == c.exact_string() and abs(d["margin_deg"] - c.margin_deg) < 1e-12
    low = Fraction(d["margin_lower_deg"])
    assert 0 < low <= Fraction(c.margin_deg) and certify_typed(g, [Fraction(str(t)) for t in d["actions_deg"]]).lower_deg >= low
    assert len(d["safe_windows_deg"]) == d["length"]
    for (lo, hi), t in zip(d["safe_windows_deg"], d["actions_deg"]):
        assert lo is None or lo < t < hi


def test_plan_text_prints_margin_and_windows(capsys):
    code, out, err = run(capsys, "plan", "pie-40")
    assert code == 0, err
    assert "margin: 2.4840 deg" in out and "exact" in out and out.count("safe: [") == 3


def test_plan_margin_target(capsys):
    code, out, err = run(capsys, "plan", "pie-40", "--margin", "5", "--json")
    assert code == 0, err
    d = json.loads(out)
    assert d["feasible"] and d["length"] == 4 and Fraction(d["margin_lower_deg"]) >= 5
    g = grasp_function(convex_hull(load_builtin("pie-40")))
    assert verify_plan(g, [parse_orientation(a) for a in d["actions"]]).ok
    code, out, err = run(capsys, "plan", "triangle", "--margin", "10", "--max-length", "6", "--json")
    d = json.loads(out)
    assert not d["feasible"] and d["status"] == "undecided" and d["proven_up_to_length"] == 6
    assert d["no_plan_kind"] == "margin"


def test_plan_frontier_json_and_plot(capsys, tmp_path):
    png = tmp_path / "f.png"
    code, out, err = run(capsys, "plan", "rectangle-2x1", "--frontier", "--max-length", "4", "--json", "--plot", str(png))
    assert code == 0, err
    d = json.loads(out)
    rows = d["frontier"]
    assert [r["length"] for r in rows] == [2, 3, 4] and d["shortest"] == 2
    ms = [r["margin_deg"] for r in rows]
    assert ms == sorted(ms) and all(r["upper_deg"] >= r["margin_deg"] for r in rows)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_bad_margin_options_are_one_line_errors(capsys):
    for argv, needle in ((["--margin", "abc"], "--margin"), (["--margin", "0"], "positive"),
                         (["--max-length", "0", "--frontier"], "--max-length"),
                         (["--margin", "1", "--frontier"], "one of them")):
        code, out, err = run(capsys, "plan", "pie-40", *argv)
        assert code == 2 and out == ""
        assert_one_line_error(err, needle)
