"""exactgrasp.duality.realise and ``exactgrasp realise``: the converse of
Theorem 2 for polygons (docs/realise.md).

Witnesses are checked here independently of the construction: the written
part file is loaded again and its Gamma_d is computed by the general
machinery (convex hull, contact events, F, the path map) and compared with
the input exactly, piece by piece."""
from __future__ import annotations

import json
import math
import random
from fractions import Fraction

import pytest

from exactgrasp.cli import main
from exactgrasp.duality import dual, from_half_turn, from_pieces_json
from exactgrasp.duality.realise import (Condition, SMALLEST_COUNTEREXAMPLE, balance_range, check_conditions, realise,
                                        structure)
from exactgrasp.duality.stepramp import gamma_d_of
from exactgrasp.parts.builtin import load_builtin as builtin_part
from exactgrasp.parts.hull import convex_hull
from exactgrasp.parts.loader import loads_part


_pieces = from_half_turn   # exactgrasp.duality: half a turn of pieces, the other half by pi


def _independent_check(res, g):
    assert res.feasible is True and res.verified
    hull = convex_hull(loads_part(res.part_json(), source="<test witness>"))
    gd = gamma_d_of(hull, res.mu, "path")
    assert gd == g
    assert [(p.kind, str(p.start), str(p.end), str(p.fixed)) for p in gd.pieces] == \
        [(p.kind, str(p.start), str(p.end), str(p.fixed)) for p in g.pieces]


def _random_hull(rng):
    while True:
        pts = [[rng.randint(-20, 20), rng.randint(-20, 20)] for _ in range(rng.randint(3, 8))]
        try:
            return convex_hull(loads_part(json.dumps({"name": "r", "polygon": pts})))
        except Exception:  # collinear draws
            continue


@pytest.mark.parametrize("seed", [1, 2, 3, 4])
def test_gamma_d_of_random_polygons_is_realised_and_verified(seed):
    # at several given mu: N1-N5 hold (decided exactly) and a witness is built and verified every time
    rng = random.Random(seed)
    tried = 0
    for _ in range(3):
        hull = _random_hull(rng)
        for mu in (Fraction(1, 10), Fraction(1, 3), Fraction(1), Fraction(5, 2)):
            g = gamma_d_of(hull, mu)
            if len(g.pieces) == 1:
                continue
            assert check_conditions(g, mu) is None     # a real polygon's Gamma_d meets N1-N5
            lo, hi = balance_range(*structure(g), math.atan(mu))
            assert lo < 0 < hi                         # N5 in floats too (its width does return)
            res = realise(g, mu)
            tried += 1
            assert res.mu == mu and res.decided_by == "witness"
            _independent_check(res, g)
    assert tried >= 6


@pytest.mark.parametrize("name,mu", [("triangle", "1/4"), ("rectangle-2x1", "1/2"), ("pie-40", "1/3"),
                                     ("square", "1/10")])
def test_builtin_parts_realised_at_their_mu_and_without(name, mu):
    g = gamma_d_of(convex_hull(builtin_part(name)), Fraction(mu))
    for given in (Fraction(mu), None):
        res = realise(g, given)
        _independent_check(res, g)
        bits = max(max(abs(v.numerator).bit_length(), v.denominator.bit_length()) for p in res.polygon for v in p)
        assert bits <= 64                                # small vertices (measured: at most 44 bits)


def test_smallest_counterexample_has_a_verified_dual_but_no_polygon():
    g = from_pieces_json(SMALLEST_COUNTEREXAMPLE)
    assert len(g.pieces) == 2                            # the fewest pieces a valid input can have
    d = dual(g)
    assert d.feasible and d.verified                     # a zero-friction grasp function
    res = realise(g)
    assert res.feasible is False and res.condition is Condition.N1_HAS_RAMP
    for mu in (Fraction(1, 100), Fraction(1), Fraction(50)):
        assert realise(g, mu).condition is Condition.N1_HAS_RAMP


def test_n2_adjacent_steps_with_a_dual():
    g = _pieces([("ramp", "atan2(0, 1)", "atan2(1, 2)", None),
                 ("step", "atan2(1, 2)", "atan2(1, 0)", "atan2(1, 1)"),
                 ("step", "atan2(1, 0)", "atan2(0, -1)", "atan2(1, -1)")])
    assert dual(g).verified                              # a zero-friction grasp function
    res = realise(g)
    assert res.feasible is False and res.condition is Condition.N2_ALTERNATE and res.pieces == (1, 2)


def test_n3_smooth_ramp_narrower_than_two_alpha():
    g = gamma_d_of(convex_hull(builtin_part("triangle")), Fraction(1, 4))
    # the triangle's ramps measure 2 atan(1/4) = 28.07 deg exactly (one vertex pair each): fine at 1/4,
    # too narrow at mu = 1 (2 atan(1) = 90 deg) and at any mu > 1/4
    assert realise(g, Fraction(1, 4)).feasible
    for mu in (Fraction(1), Fraction(26, 100)):
        res = realise(g, mu)
        assert res.feasible is False and res.condition is Condition.N3_SMOOTH_RAMP_WIDTH
    assert realise(g, Fraction(24, 100)).feasible is not False


def test_n4_one_sided_steps():
    # every step increasing, ramps 90 of 360 deg: refused; ramps 270 of 360: realised (and no
    # zero-friction part has it: Theorem 2 fails there, docs/duality.md)
    short = _pieces([("ramp", "atan2(0, 1)", "atan2(1, 1)", None),
                     ("step", "atan2(1, 1)", "atan2(0, -1)", "atan2(1, 1)")])
    res = realise(short)
    assert res.feasible is False and res.condition is Condition.N4_WIDTH_RETURNS
    dec = _pieces([("ramp", "atan2(0, 1)", "atan2(1, 1)", None),
                   ("step", "atan2(1, 1)", "atan2(0, -1)", "atan2(0, -1)")])
    assert realise(dec).condition is Condition.N4_WIDTH_RETURNS
    # exactly half ramps: refused too (the inequality is strict)
    half = _pieces([("ramp", "atan2(0, 1)", "atan2(1, 0)", None),
                    ("step", "atan2(1, 0)", "atan2(0, -1)", "atan2(1, 0)")])
    assert realise(half).condition is Condition.N4_WIDTH_RETURNS
    long = _pieces([("ramp", "atan2(0, 1)", "atan2(1, -1)", None),
                    ("step", "atan2(1, -1)", "atan2(0, -1)", "atan2(1, -1)")])
    res = realise(long)
    _independent_check(res, long)
    assert not dual(long).feasible


def test_four_pieces_with_an_interior_step_realised():
    g = _pieces([("ramp", "atan2(0, 1)", "atan2(1, 2)", None), ("step", "atan2(1, 2)", "atan2(0, -1)", "atan2(1, 0)")])
    for mu in (None, Fraction(1, 10)):
        _independent_check(realise(g, mu), g)


def test_one_sided_decreasing_realised():
    # every step decreasing, ramps 270 of 360 deg (N4 holds): the mirror image of the increasing case
    g = _pieces([("ramp", "atan2(0, 1)", "atan2(1, -1)", None), ("step", "atan2(1, -1)", "atan2(0, -1)", "atan2(0, -1)")])
    _independent_check(realise(g), g)


def test_scope_algebraic_breakpoints_are_decided_not_constructed():
    # the hexagon's Gamma_d has sqrt(3) breakpoints: N1-N5 are decided exactly (feasible, by the
    # theorem), no witness is built; at mu = 1/5 and with mu free
    for mu in (Fraction(1, 5), Fraction(1, 2)):
        g = gamma_d_of(convex_hull(builtin_part("hexagon")), mu)
        assert any(not p.start.is_rational() for p in g.pieces)
        for given in (mu, None):
            res = realise(g, given)
            assert res.feasible is True and res.decided_by == "theorem" and res.polygon is None
            assert res.condition is Condition.SCOPE_RATIONAL
    # and refused by N3 where the smooth ramps are too narrow
    g = gamma_d_of(convex_hull(builtin_part("hexagon")), Fraction(1, 5))
    assert realise(g, Fraction(3)).feasible is False


@pytest.fixture
def run(capsys):
    def _run(argv):
        rc = main(argv)
        c = capsys.readouterr()
        return rc, c.out, c.err
    return _run


def test_cli_realise_writes_a_witness_that_grasp_reads_back(tmp_path, run):
    pieces = tmp_path / "g.json"
    rc, text, _ = run(["grasp", "triangle", "--model", "deterministic", "--mu", "1/4", "--json"])
    assert rc == 0
    pieces.write_text(text)
    witness = tmp_path / "p.json"
    rc, text, err = run(["realise", str(pieces), "--mu", "1/4", "-o", str(witness), "--json"])
    assert rc == 0, err
    rep = json.loads(text)
    assert rep["feasible"] is True and rep["verified"] and rep["mu"] == "1/4"
    rc, text, _ = run(["grasp", str(witness), "--model", "deterministic", "--mu", "1/4", "--json"])
    back = json.loads(text)["pieces"]
    orig = json.loads(pieces.read_text())["pieces"]
    assert [(p["start"], p["end"], p["fixed"]) for p in back] == [(p["start"], p["end"], p["fixed"]) for p in orig]


def test_cli_realise_refusal_and_bad_input(tmp_path, run):
    ce = tmp_path / "ce.json"
    ce.write_text(json.dumps(SMALLEST_COUNTEREXAMPLE))
    out = tmp_path / "never.json"
    rc, text, _ = run(["realise", str(ce), "--json", "-o", str(out)])
    rep = json.loads(text)
    assert rc == 0 and rep["feasible"] is False and rep["condition"] == "N1" and rep["decided"]
    assert not out.exists()
    rc, _, err = run(["realise", str(tmp_path / "missing.json")])
    assert rc == 2 and err.count("\n") == 1 and "missing.json" in err
    bad = tmp_path / "bad.json"
    bad.write_text('{"pieces": [{"kind": "step", "start": "__import__(1)", "end": "atan2(0, 1)", "fixed": null}]}')
    rc, _, err = run(["realise", str(bad)])
    assert rc == 2 and err.count("\n") == 1
    rc, _, err = run(["realise", str(ce), "--mu", "0"])
    assert rc == 2 and "mu > 0" in err


def test_cli_realise_n5_refusal_names_the_pieces(tmp_path, run):
    # ramp [0, 90 + atan(1/2)) and an increasing step, turned by 180 deg: the largest shares sum to 0
    # exactly at mu = 1/2 (docs/realise.md, N5), realised at 1/5
    pieces = tmp_path / "n5.json"
    rows = [("ramp", "atan2(0, 1)", "atan2(2, -1)", None), ("step", "atan2(2, -1)", "atan2(0, -1)", "atan2(2, -1)")]
    pieces.write_text(json.dumps(_pieces(rows).to_json()))
    out = tmp_path / "never.json"
    rc, text, err = run(["realise", str(pieces), "--mu", "1/2", "--json", "-o", str(out)])
    assert rc == 0, err
    rep = json.loads(text)
    assert rep["feasible"] is False and rep["decided"] and rep["condition"] == "N5" and rep["pieces_named"] == [1, 3]
    assert "exactly 0" in rep["reason"] and not out.exists()
    rc, text, err = run(["realise", str(pieces), "--mu", "1/5", "--json", "-o", str(out)])
    rep = json.loads(text)
    assert rep["feasible"] is True and rep["decided_by"] == "witness" and rep["verified"] and out.exists()
    rc, text, _ = run(["realise", str(pieces), "--mu", "1/2"])
    assert rc == 0 and text.count("\n") == 2 and "no polygon at mu = 1/2: N5" in text


def test_cli_realise_plot(tmp_path, run):
    pieces = tmp_path / "g.json"
    rc, text, _ = run(["grasp", "rectangle-2x1", "--model", "deterministic", "--mu", "1/2", "--json"])
    pieces.write_text(text)
    png = tmp_path / "w.png"
    rc, _, err = run(["realise", str(pieces), "--plot", str(png)])
    assert rc == 0, err
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    ce = tmp_path / "ce.json"
    ce.write_text(json.dumps(SMALLEST_COUNTEREXAMPLE))
    never = tmp_path / "never.png"
    rc, _, _ = run(["realise", str(ce), "--plot", str(never)])
    assert rc == 0 and not never.exists()                 # nothing drawn for a refusal


def test_mu_free_tries_the_tight_mu_first():
    # in the Gamma_d of a polygon at its own rational mu every smooth ramp measures at least 2 atan(mu)
    # (N3), exactly that when it is one vertex pair; tan of half the narrowest is then mu itself.  realise
    # with mu free tries that mu first (a verified witness, not necessarily the same polygon)
    from exactgrasp.duality.realise import _tight_mu
    rng = random.Random(11)
    hits = 0
    for _ in range(6):
        hull = _random_hull(rng)
        mu = Fraction(rng.randint(1, 9), rng.randint(5, 20))
        g = gamma_d_of(hull, mu)
        if len(g.pieces) == 1:
            continue
        tight = _tight_mu(*structure(g))
        if tight:
            assert tight[0] >= mu
            hits += tight[0] == mu
        res = realise(g)
        _independent_check(res, g)
    assert hits >= 2
