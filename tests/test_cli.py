"""The command line: output fields (docs/conventions.md), plots, errors, demo.

Most tests call :func:`exactgrasp.cli.main` in process; a few run
``python -m exactgrasp`` as a subprocess to check the real entry point.
Degrees are display floats (compared within 1e-9); exact strings are
compared exactly.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from exactgrasp import cli

from support import PIECE_FIELDS, PNG_MAGIC, assert_one_line_error, run

ROOT = Path(__file__).resolve().parents[1]
BUILTINS = {"rectangle-2x1", "triangle", "square", "hexagon", "ellipse-3x2", "disk", "pie-40", "stadium"}


def run_subprocess(*argv):
    env = dict(os.environ)
    env["PYTHONPATH"] = str(ROOT) + os.pathsep + env.get("PYTHONPATH", "")
    return subprocess.run([sys.executable, "-m", "exactgrasp", *argv], capture_output=True, text=True,
                          cwd=ROOT, env=env, timeout=300)


def check_pieces(report):
    """The piece-list rules of docs/conventions.md, on floats."""
    pieces = report["pieces"]
    assert pieces
    assert 0 <= pieces[0]["start_deg"] < 360
    for p in pieces:
        assert set(p) == PIECE_FIELDS
        assert p["kind"] in ("step", "ramp")
        assert p["end_deg"] > p["start_deg"]
        if p["kind"] == "step":
            assert 0 <= p["fixed_deg"] < 360 and isinstance(p["fixed"], str)
        else:
            assert p["fixed_deg"] is None and p["fixed"] is None
    for a, b in zip(pieces, pieces[1:]):
        assert a["start_deg"] < b["start_deg"]
        assert abs(a["end_deg"] - b["start_deg"]) < 1e-9
        assert a["end"] == b["start"]
    if len(pieces) > 1:
        assert abs(pieces[-1]["end_deg"] - (pieces[0]["start_deg"] + 360)) < 1e-9


def no_temp_files(directory):
    return [f for f in os.listdir(directory) if f.endswith(".tmp")] == []


# --------------------------------------------------------------- grasp

def test_grasp_rectangle_json(capsys):
    code, out, err = run(capsys, "grasp", "rectangle-2x1", "--json")
    assert code == 0, err
    report = json.loads(out)
    assert set(report) == {"part", "model", "period_deg", "pieces"}
    assert report["part"] == "rectangle-2x1"
    assert report["model"] == "zero"
    assert abs(report["period_deg"] - 180) < 1e-9
    check_pieces(report)
    pieces = report["pieces"]
    assert [p["kind"] for p in pieces] == ["step"] * 4
    fixed = sorted(p["fixed_deg"] for p in pieces)
    for got, want in zip(fixed, [0, 90, 180, 270]):
        assert abs(got - want) < 1e-9
    assert {p["fixed"] for p in pieces} == {"atan2(0, 1)", "atan2(1, 0)", "atan2(0, -1)", "atan2(-1, 0)"}
    # each step is centred on its fixed point (the rectangle's symmetry)
    by_fixed = {p["fixed"]: p for p in pieces}
    assert by_fixed["atan2(1, 0)"]["start"] == "atan2(2, 1)"
    assert by_fixed["atan2(1, 0)"]["end"] == "atan2(2, -1)"
    assert by_fixed["atan2(0, 1)"]["start"] == "atan2(-2, 1)"


def test_grasp_table(capsys):
    code, out, err = run(capsys, "grasp", "rectangle-2x1")
    assert code == 0, err
    assert "rectangle-2x1" in out
    assert "4 steps, 0 ramps" in out
    assert "period 180 deg" in out
    assert "atan2(0, 1)" in out and "atan2(2, 1)" in out
    assert err == ""


def test_grasp_pie_has_ramps(capsys):
    code, out, err = run(capsys, "grasp", "pie-40", "--json")
    assert code == 0, err
    report = json.loads(out)
    check_pieces(report)
    assert report["part"].startswith("pie-40")
    kinds = [p["kind"] for p in report["pieces"]]
    assert "ramp" in kinds and "step" in kinds


def test_grasp_plot(tmp_path, capsys):
    target = tmp_path / "rect.png"
    code, out, err = run(capsys, "grasp", "rectangle-2x1", "--plot", str(target))
    assert code == 0, err
    data = target.read_bytes()
    assert data.startswith(PNG_MAGIC) and len(data) > 10_000
    assert str(target) in out
    assert no_temp_files(tmp_path)


def test_grasp_json_and_plot_keeps_stdout_json(tmp_path, capsys):
    target = tmp_path / "rect.png"
    code, out, err = run(capsys, "grasp", "rectangle-2x1", "--json", "--plot", str(target))
    assert code == 0, err
    json.loads(out)
    assert target.read_bytes().startswith(PNG_MAGIC)


def test_grasp_plot_other_format(tmp_path, capsys):
    target = tmp_path / "rect.svg"
    code, out, err = run(capsys, "grasp", "rectangle-2x1", "--plot", str(target))
    assert code == 0, err
    assert b"<svg" in target.read_bytes()[:2000]


# ----------------------------------------------------------- bad input

BAD_FILES = {
    "invalid-json": '{"name": "broken", "polygon": [[0, 0], [1, 0], [0, 1]',
    "abc-coordinate": '{"name": "abc", "polygon": [[0, 0], ["abc", 0], [0, 1]]}',
    "zero-area": '{"name": "flat", "polygon": [[0, 0], [1, 1], [2, 2], [3, 3]]}',
}


@pytest.mark.parametrize("case", sorted(BAD_FILES))
def test_bad_part_file(case, tmp_path, capsys):
    part = tmp_path / f"{case}-part.json"
    part.write_text(BAD_FILES[case])
    target = tmp_path / "out.png"
    code, out, err = run(capsys, "grasp", str(part), "--plot", str(target))
    assert code == 2
    assert out == ""
    assert_one_line_error(err, part.name)
    assert not target.exists()
    assert no_temp_files(tmp_path)


@pytest.mark.parametrize("case", sorted(BAD_FILES))
def test_bad_part_file_show(case, tmp_path, capsys):
    part = tmp_path / f"{case}-part.json"
    part.write_text(BAD_FILES[case])
    target = tmp_path / "show.png"
    code, out, err = run(capsys, "show", str(part), "--plot", str(target), "--json")
    assert code == 2
    assert_one_line_error(err, part.name)
    assert not target.exists()


def test_failed_run_keeps_existing_output(tmp_path, capsys):
    part = tmp_path / "flat.json"
    part.write_text(BAD_FILES["zero-area"])
    target = tmp_path / "out.png"
    target.write_bytes(b"old")
    code, _, err = run(capsys, "grasp", str(part), "--plot", str(target))
    assert code == 2
    assert target.read_bytes() == b"old"


def test_failure_while_plotting_writes_nothing(tmp_path, capsys, monkeypatch):
    from exactgrasp.errors import ExactGraspError

    def boom(*a, **k):
        raise ExactGraspError("plotting failed")

    monkeypatch.setattr(cli.output, "render", boom)
    target = tmp_path / "out.png"
    code, out, err = run(capsys, "grasp", "rectangle-2x1", "--plot", str(target))
    assert code == 2
    assert out == ""
    assert_one_line_error(err, "plotting failed")
    assert not target.exists()


def test_missing_file(tmp_path, capsys):
    missing = tmp_path / "no-such-part.json"
    code, out, err = run(capsys, "grasp", str(missing))
    assert code == 2
    assert_one_line_error(err, "no-such-part.json")


def test_unknown_builtin(capsys):
    code, out, err = run(capsys, "grasp", "no-such-builtin-part")
    assert code == 2
    assert_one_line_error(err, "no-such-builtin-part")


def test_unsupported_plot_format(tmp_path, capsys):
    target = tmp_path / "out.xyz"
    code, out, err = run(capsys, "grasp", "rectangle-2x1", "--plot", str(target))
    assert code == 2
    assert_one_line_error(err, "out.xyz")
    assert not target.exists()


def test_plot_into_missing_directory(tmp_path, capsys):
    target = tmp_path / "nowhere" / "out.png"
    code, out, err = run(capsys, "grasp", "rectangle-2x1", "--plot", str(target))
    assert code == 2
    assert_one_line_error(err, "does not exist")
    assert not target.parent.exists()


@pytest.mark.parametrize("model", ["deterministic", "nondeterministic"])
def test_friction_models_need_mu(model, capsys):
    code, out, err = run(capsys, "grasp", "rectangle-2x1", "--model", model)
    assert code == 2
    assert out == ""
    assert_one_line_error(err, "--mu")


@pytest.mark.parametrize("argv, needle", [
    (["--model", "deterministic", "--reading", "wedge"], "--reading wedge"),
    (["--reading", "path"], "--reading"),
    (["--model", "deterministic", "--mu", "abc"], "--mu abc"),
    (["--model", "nondeterministic", "--mu=-1/4"], "--mu -1/4"),
    (["--model", "deterministic", "--mu", "sqrt(2)"], "rational"),
])
def test_bad_friction_options(argv, needle, capsys):
    code, out, err = run(capsys, "grasp", "rectangle-2x1", *argv)
    assert code == 2
    assert_one_line_error(err, needle)


@pytest.mark.parametrize("argv, needle", [
    (["--mu", "0.25"], "--mu does not apply to --model zero"),
    (["--model", "zero", "--mu", "0"], "--mu does not apply to --model zero"),
    (["--reading", "path"], "--reading does not apply to --model zero"),
    (["--model", "zero", "--mu", "1", "--reading", "wedge"], "--mu and --reading do not apply to --model zero"),
])
def test_zero_model_refuses_mu_and_reading(argv, needle, capsys, tmp_path):
    # one rule for both options: the zero model has no friction coefficient
    # and no readings (docs/conventions.md, "Friction")
    plot = tmp_path / "g.png"
    code, out, err = run(capsys, "grasp", "rectangle-2x1", *argv, "--json", "--plot", str(plot))
    assert code == 2
    assert_one_line_error(err, needle)
    assert out == "" and not plot.exists()


def test_usage_error_exit_2(capsys):
    code, out, err = run(capsys, "grasp")
    assert code == 2
    assert "Traceback" not in err and "exactgrasp: error:" in err
    code, out, err = run(capsys, "grasp", "rectangle-2x1", "--model", "sticky")
    assert code == 2


def test_help_returns_0(capsys):
    code, out, err = run(capsys, "--help")
    assert code == 0
    assert "grasp" in out and "demo" in out


def test_keyboard_interrupt_is_quiet(capsys, monkeypatch):
    def interrupted(part):
        raise KeyboardInterrupt

    monkeypatch.setattr(cli.analysis, "load", interrupted)
    code, out, err = run(capsys, "grasp", "rectangle-2x1")
    assert code == 130
    assert out == "" and err == ""


# ---------------------------------------------------------------- show

def test_show_rectangle_json(tmp_path, capsys):
    target = tmp_path / "show.png"
    code, out, err = run(capsys, "show", "rectangle-2x1", "--plot", str(target), "--json")
    assert code == 0, err
    report = json.loads(out)
    assert report["part"] == "rectangle-2x1"
    assert len(report["vertices"]) == 4 and report["arcs"] == []
    assert {(v["x"], v["y"]) for v in report["vertices"]} == {("0", "0"), ("2", "0"), ("2", "1"), ("0", "1")}
    assert [e["kind"] for e in report["contact_events"]] == ["vertex-vertex"] * 4
    assert report["stable"] and all(isinstance(s, str) for s in report["stable"])
    assert target.read_bytes().startswith(PNG_MAGIC)


def test_show_pie_text(capsys):
    code, out, err = run(capsys, "show", "pie-40")
    assert code == 0, err
    assert "pie-40" in out
    assert "arc" in out and "contact events" in out
    assert "vertex-arc" in out or "arc-vertex" in out


# -------------------------------------------------------- demo, parts

def test_demo_writes_files(tmp_path, capsys):
    outdir = tmp_path / "demo"
    code, out, err = run(capsys, "demo", "--out", str(outdir))
    assert code == 0, err
    names = sorted(os.listdir(outdir))
    for part in ("pie-40", "rectangle-2x1"):
        for suffix in ("-grasp.png", "-show.png", "-grasp.json", "-show.json"):
            f = outdir / (part + suffix)
            assert f.name in names
            assert f.stat().st_size > 0
            assert str(f) in out
            if suffix.endswith(".png"):
                assert f.read_bytes().startswith(PNG_MAGIC)
    g = json.loads((outdir / "pie-40-grasp.json").read_text())
    assert g["part"].startswith("pie-40") and g["model"] == "zero"
    check_pieces(g)
    assert "rectangle-2x1" in out and "pie-40" in out
    # the plan (Figure 9: 3 squeezes, proven optimal, verified) and the Figure 8 dual
    p = json.loads((outdir / "pie-40-plan.json").read_text())
    assert p["feasible"] and p["verified"] and p["optimal"] and p["length"] == 3
    dual_file = outdir / "ellipse-3x2-deterministic-mu-1_4-dual.json"
    assert (outdir / "ellipse-3x2-deterministic-mu-1_4-dual.png").read_bytes().startswith(PNG_MAGIC)
    code, o, e = run(capsys, "grasp", str(dual_file), "--json")
    assert code == 0, e
    gd = json.loads((outdir / "ellipse-3x2-deterministic-mu-1_4.json").read_text())
    assert [q["start"] for q in json.loads(o)["pieces"]] == [q["start"] for q in gd["pieces"]]
    assert no_temp_files(outdir)


def test_parts_lists_builtins(capsys):
    code, out, err = run(capsys, "parts")
    assert code == 0, err
    assert BUILTINS <= set(out.split())


# ---------------------------------------------------------- subprocess

def test_subprocess_grasp_json():
    proc = run_subprocess("grasp", "rectangle-2x1", "--json")
    assert proc.returncode == 0, proc.stderr
    report = json.loads(proc.stdout)
    assert sorted(p["fixed_deg"] for p in report["pieces"]) == pytest.approx([0, 90, 180, 270], abs=1e-9)


def test_subprocess_bad_file(tmp_path):
    part = tmp_path / "bad.json"
    part.write_text(BAD_FILES["invalid-json"])
    target = tmp_path / "out.png"
    proc = run_subprocess("grasp", str(part), "--plot", str(target))
    assert proc.returncode == 2
    assert_one_line_error(proc.stderr, "bad.json")
    assert not target.exists()
