"""``exactgrasp plan``: JSON fields, no-plan reasons, plots, graphs, errors."""
import json

import networkx as nx
import pytest

from support import PNG_MAGIC, assert_one_line_error, run

from exactgrasp.parts.expr import parse_orientation
from exactgrasp.planning import verify_plan
from exactgrasp import convex_hull, grasp_function
from exactgrasp.parts.builtin import load_builtin

FIELDS = {"feasible", "length", "actions_deg", "actions", "final_deg", "final", "period_deg", "optimal", "verified",
          "model", "reading"}


def test_plan_json_pie(capsys):
    code, out, err = run(capsys, "plan", "pie-40", "--json")
    assert code == 0, err
    d = json.loads(out)
    assert FIELDS <= set(d)
    assert d["feasible"] and d["length"] == 3 and d["verified"]
    assert d["model"] == "zero" and d["period_deg"] == 180.0
    # the exact actions read back and verify independently of the CLI
    g = grasp_function(convex_hull(load_builtin("pie-40")))
    acts = [parse_orientation(a) for a in d["actions"]]
    v = verify_plan(g, acts)
    assert v.ok and str(v.final) == d["final"]
    # the printed degrees are short decimals within 1/100 of the margin of the exact actions
    tol = float(d["margin_lower_deg"]) / 100 + 1e-9
    assert all(abs(t - a.degrees()) <= tol for t, a in zip(d["actions_deg"], acts))
    assert all(len(repr(t).split(".")[1]) <= 3 for t in d["actions_deg"])


def test_plan_friction_readings(capsys):
    code, out, _ = run(capsys, "plan", "ellipse-3x2", "--model", "deterministic", "--mu", "1/4", "--json")
    d = json.loads(out)
    assert (d["length"], d["verified"], d["reading"]) == (4, True, "path")
    code, out, _ = run(capsys, "plan", "ellipse-3x2", "--model", "deterministic", "--mu", "0.25", "--reading",
                       "literal", "--json")
    d = json.loads(out)
    assert (d["length"], d["verified"], d["reading"]) == (3, True, "literal")


def test_no_plan_reasons(capsys):
    code, out, _ = run(capsys, "plan", "disk", "--json")
    d = json.loads(out)
    assert code == 0 and d["feasible"] is False and "disk" in d["reason"] and d["length"] == 0
    code, out, _ = run(capsys, "plan", "ellipse-3x2", "--model", "deterministic", "--mu", "1/2")
    assert code == 0 and "friction too high" in out


def test_plot_and_graph(capsys, tmp_path):
    png, gml = tmp_path / "p.png", tmp_path / "g.graphml"
    code, out, err = run(capsys, "plan", "triangle", "--plot", str(png), "--graph", str(gml))
    assert code == 0, err
    assert png.read_bytes()[:8] == PNG_MAGIC
    G = nx.read_graphml(gml)
    assert G.number_of_nodes() >= 2
    labels = nx.get_node_attributes(G, "label")
    assert "S^1" in labels.values()
    assert any("atan2" in v for v in labels.values())


def test_errors_are_one_line(capsys, tmp_path):
    code, _, err = run(capsys, "plan", "pie-40", "--model", "deterministic")
    assert code == 2
    assert_one_line_error(err, "--mu")
    code, _, err = run(capsys, "plan", "pie-40", "--plot", str(tmp_path / "nodir" / "x.png"))
    assert code == 2
    assert_one_line_error(err, "does not exist")
    assert not (tmp_path / "nodir").exists()


def test_via_dual_same_length_and_verified(capsys):
    """Planning on the dual GP part at zero friction gives the same length as
    planning on Gamma_d, and a verified plan."""
    code, out, _ = run(capsys, "plan", "ellipse-3x2", "--model", "deterministic", "--mu", "1/4", "--json")
    direct = json.loads(out)
    code, out, _ = run(capsys, "plan", "ellipse-3x2", "--model", "deterministic", "--mu", "1/4", "--json",
                       "--via-dual")
    dual = json.loads(out)
    assert code == 0 and dual["length"] == direct["length"] and dual["verified"]
