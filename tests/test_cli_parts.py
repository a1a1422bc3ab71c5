"""``exactgrasp parts`` and ``parts --dump NAME`` (exactgrasp/cli/demo.py).

A dumped built-in part is a part file that loads back to the same part: its
grasp function equals the built-in's exactly (the dump is the shipped file,
byte for byte).  An existing file is never replaced without -o; unknown
names and a stray -o are one-line errors.  The ``notebooks`` and ``sweep``
extras are declared in pyproject.toml.
"""
from __future__ import annotations

import os
import tomllib

import pytest

from exactgrasp import convex_hull, grasp_function
from exactgrasp.parts.builtin import builtin_bytes, builtin_names, load_builtin
from exactgrasp.parts.loader import load_part

from support import assert_one_line_error, run

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


@pytest.mark.parametrize("name", builtin_names())
def test_dump_loads_back_to_the_same_part(capsys, tmp_path, monkeypatch, name):
    monkeypatch.chdir(tmp_path)
    code, out, err = run(capsys, "parts", "--dump", name)
    assert code == 0, err
    assert out == f"part file written to {name}.json\n"
    path = tmp_path / f"{name}.json"
    assert path.read_bytes() == builtin_bytes(name)
    spec = load_part(path)
    assert spec.name == load_builtin(name).name
    assert grasp_function(convex_hull(spec)) == grasp_function(convex_hull(load_builtin(name)))


def test_dump_refuses_to_replace_and_other_errors(capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "square.json").write_text("mine")
    code, out, err = run(capsys, "parts", "--dump", "square")
    assert code == 2 and out == ""
    assert_one_line_error(err, "square.json: exists", "-o")
    assert (tmp_path / "square.json").read_text() == "mine"
    code, out, err = run(capsys, "parts", "--dump", "square", "-o", "square.json")
    assert code == 0 and (tmp_path / "square.json").read_bytes() == builtin_bytes("square")
    code, out, err = run(capsys, "parts", "--dump", "nonesuch")
    assert code == 2
    assert_one_line_error(err, "--dump nonesuch: not a built-in part", "square")
    code, out, err = run(capsys, "parts", "-o", "x.json")
    assert code == 2
    assert_one_line_error(err, "-o applies to --dump")
    code, out, err = run(capsys, "parts", "--dump", "triangle", "-o", "-")
    assert code == 0 and out.encode() == builtin_bytes("triangle")
    code, out, err = run(capsys, "parts")
    assert code == 0 and out.split() == sorted(builtin_names())


def test_extras_declared():
    with open(os.path.join(ROOT, "pyproject.toml"), "rb") as f:
        extras = tomllib.load(f)["project"]["optional-dependencies"]
    assert any(d.startswith("jupyter") for d in extras["notebooks"])
    assert {d.split(">")[0] for d in extras["sweep"]} == {"dask", "distributed", "pyarrow"}
    # the sweep tests run on CI (which installs the test extra) on a real cluster
    assert {"dask", "distributed", "pyarrow"} <= {d.split(">")[0] for d in extras["test"]}
