"""benchmarks/bench_duality.py stays runnable: its synthetic step-ramp
generator gives valid, feasible, canonical inputs with exactly the asked
number of pieces, and a small run prints verified rows and an identity row."""
import importlib.util
import io
import sys
from contextlib import redirect_stderr, redirect_stdout
from pathlib import Path

import pytest

from exactgrasp.duality import canonical, dual, feasibility, validate
from exactgrasp.duality.stepramp import step_kind

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def bench():
    spec = importlib.util.spec_from_file_location("bench_duality", ROOT / "benchmarks" / "bench_duality.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.mark.parametrize("n", [2, 3, 7, 40])
def test_random_stepramp_is_valid_with_n_pieces_per_half_turn(bench, n):
    for seed in range(3):
        g = bench.random_stepramp(n, 100 * n + seed)
        assert len(g.pieces) == 2 * n
        assert canonical(g) == g and validate(g) == g      # nothing merges, pi-periodic
        ok, why = feasibility(g)
        assert ok, why
        kinds = [p.kind if p.kind == "ramp" else step_kind(p) for p in g.pieces]
        for i, k in enumerate(kinds):   # the local condition, read off directly
            if k == "decreasing":
                assert kinds[(i + 1) % len(kinds)] == "ramp"
            if k == "increasing":
                assert kinds[i - 1] == "ramp"
            if k == "ramp":
                assert kinds[(i + 1) % len(kinds)] != "ramp"


def _run(bench, argv):
    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        assert bench.main(argv) == 0
    return out.getvalue()


def test_small_run_prints_verified_rows(bench):
    text = _run(bench, ["--only", "e"])
    rows = [line for line in text.splitlines() if line.startswith("| e ")]
    assert len(rows) == 8            # four small inputs, two constructions each
    assert all("| True " in r for r in rows)
    assert sum("| projection-chain " in r for r in rows) == 4 and sum("| arc-chain " in r for r in rows) == 4
    assert "### Growth" in text and "projection / arc-chain CPU" in text


def test_identity_row_and_aim(bench):
    # the 1000-gon near the 3 x 2 ellipse: a dual at mu = 1/10, the identity at mu = 1/2
    text = _run(bench, ["1000", "--only", "a"])
    rows = [line for line in text.splitlines() if line.startswith("| a ") and "-gon" in line]
    assert len(rows) == 2
    assert "| True " in rows[0] and "identity (F is everything)" in rows[1]
    assert "Aim: 1000-gon" in text


def test_cpu_clock_is_restored(bench):
    mod = sys.modules["exactgrasp.duality.dual"]
    before = mod.time
    with bench._cpu_clock():
        assert mod.time is not before
    assert mod.time is before
    # the split of a dual's timings is then CPU time, and it is all there
    g = bench.random_stepramp(3, 1)
    with bench._cpu_clock():
        r = dual(g)
    assert r.verified and set(r.timings) == {"checks_s", "construct_s", "verify_s", "cpu_s"}
