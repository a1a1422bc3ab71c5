"""One progress mechanism for every command (exactgrasp/cli/progress.py, Progress).

* ``update`` on a terminal draws one live line with a bar, redrawn in place
  and ended with a newline before the command's output (output never runs
  into it); on a pipe it adds the detail to the periodic lines;
* ``EXACTGRASP_PROGRESS=off`` silences every kind of progress, the planner's
  and the simulator's included (they used to write to stderr on their own);
* ``dual`` names its stages (it was silent for 30 s on a 1000-gon);
* one wording, "<what> written to <path>", for every file a command writes;
* ``plan --graph`` picks its format by extension and refuses others up front.
"""
from __future__ import annotations

import io
import json
import time
import xml.dom.minidom

import networkx as nx
import pytest

from exactgrasp.cli import progress
from exactgrasp.cli.progress import OutputAfterProgress, Progress

from support import assert_one_line_error, run


class _TTY(io.StringIO):
    def isatty(self):
        return True


def test_live_bar_on_a_terminal_ends_before_output(monkeypatch):
    monkeypatch.delenv("EXACTGRASP_PROGRESS", raising=False)
    err, out = _TTY(), io.StringIO()
    with Progress(err, delay=0.0, every=0.5) as p:
        p.stage("sweep")
        for k in range(4):
            p.update(f"{k}/4 rows", k / 4)
            time.sleep(0.3)
        OutputAfterProgress(out, p).write("result\n")
        drawn = err.getvalue()
    assert "\rexactgrasp: sweep: [" in drawn and "/4 rows" in drawn
    assert "#" * 15 + "." * 15 in drawn or "#" * 8 in drawn   # a bar that fills
    assert drawn.endswith("\n")                              # ended before the output
    assert out.getvalue() == "result\n"


def test_update_on_a_pipe_is_periodic_lines(monkeypatch):
    monkeypatch.delenv("EXACTGRASP_PROGRESS", raising=False)
    buf = io.StringIO()
    with Progress(buf, delay=0.3, every=0.5) as p:
        p.stage("plan search")
        p.update("level 3, 40 states")
        time.sleep(1.0)
    lines = buf.getvalue().splitlines()
    assert lines[0] == "exactgrasp: plan search: level 3, 40 states"
    assert "\r" not in buf.getvalue()


def test_off_silences_everything(monkeypatch):
    monkeypatch.setenv("EXACTGRASP_PROGRESS", "off")
    buf = _TTY()
    with Progress(buf, delay=0.0) as p:
        p.stage("x")
        p.update("1/2", 0.5)
        p.note("simulate: step 1/1")
        time.sleep(0.3)
    assert buf.getvalue() == ""


def test_plan_progress_goes_through_the_shared_display(capsys, monkeypatch):
    monkeypatch.setenv("EXACTGRASP_PROGRESS", "off")
    code, out, err = run(capsys, "plan", "hexagon", "--model", "deterministic", "--mu", "1/10")
    assert code == 0 and err == ""
    seen = []
    monkeypatch.setattr(progress, "update", lambda detail, fraction=None: seen.append(detail))
    from exactgrasp.cli.plan import _search_progress
    _search_progress(2, 17)
    assert seen == ["level 2, 17 states"]


def test_dual_names_its_stages(capsys, monkeypatch):
    monkeypatch.setenv("EXACTGRASP_PROGRESS", "0")
    code, out, err = run(capsys, "dual", "triangle", "--mu", "1/4")
    assert code == 0
    for stage in ("reading triangle", "convex hull", "Gamma_d at mu = 1/4", "construction and exact verification"):
        assert stage in err, err


def test_one_wording_for_written_files(capsys, tmp_path):
    png = tmp_path / "p.png"
    for argv in (["grasp", "square"], ["show", "square"], ["frictional", "square", "--mu", "1/4"],
                 ["plan", "square"], ["dual", "triangle", "--mu", "1/4"], ["symmetral", "triangle"]):
        code, out, err = run(capsys, *argv, "--plot", str(png))
        assert code == 0, (argv, err)
        assert f"plot written to {png}" in out, (argv, out)
    code, out, err = run(capsys, "dual", "triangle", "--mu", "1/4", "-o", str(tmp_path / "d.json"))
    assert f"dual part written to {tmp_path / 'd.json'}" in out
    code, out, err = run(capsys, "demo", "--out", str(tmp_path / "demo"))
    assert code == 0 and f"files written to {tmp_path / 'demo'}:" in out


@pytest.mark.parametrize("ext", [".graphml", ".gexf", ".gml", ".json"])
def test_graph_format_by_extension(capsys, tmp_path, ext):
    path = tmp_path / f"g{ext}"
    code, out, err = run(capsys, "plan", "triangle", "--graph", str(path))
    assert code == 0, err
    assert f"plan-search graph written to {path}" in out
    data = path.read_text()
    if ext == ".graphml":
        g = nx.read_graphml(path)
    elif ext == ".gexf":
        g = nx.read_gexf(path)
    elif ext == ".gml":
        g = nx.read_gml(path)
    else:
        g = nx.node_link_graph(json.loads(data), edges="edges")
    assert g.number_of_nodes() >= 2 and g.number_of_edges() >= 1
    key = "state" if ext == ".gml" else "label"   # GML keeps "label" for the node id
    labels = {str(d.get(key)) for _, d in g.nodes(data=True)}
    assert "S^1" in labels, labels
    if ext == ".graphml":
        xml.dom.minidom.parseString(data)


def test_graph_unknown_extension_refused_before_work(capsys, tmp_path):
    code, out, err = run(capsys, "plan", "triangle", "--graph", str(tmp_path / "g.dot"))
    assert code == 2 and out == ""
    assert_one_line_error(err, "g.dot: unsupported graph format '.dot'", ".graphml")
    assert not (tmp_path / "g.dot").exists()
