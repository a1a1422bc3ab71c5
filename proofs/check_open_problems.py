#!/usr/bin/env python3
"""Executable check of the converse of Theorem 2 for polygons
(docs/realise.md) and of the exact critical friction (docs/critical.md).

On seeded random families:

* random convex polygons with small integer vertices at random rational mu:
  their Gamma_d (path reading) must satisfy N1-N4 and be realised by
  ``realise`` both at their own mu and with mu left free; every witness is
  re-verified here from its written part file (loaded again, Gamma_d
  recomputed, compared exactly);
* random synthetic step-ramp functions (rational-direction breakpoints):
  ``realise`` must either refuse with a condition that the script re-checks
  independently from the pieces (N1: no ramp; N2: two adjacent pieces of the
  same kind; N4: every step's fixed point at the same end and the ramps
  measuring at most 180 of 360 degrees, by float measure with a 1e-9 guard),
  or return a witness that re-verifies;
* the N5-decided family: random alternating step-ramp functions (ramps and
  steps of random kinds, rational directions) that meet N1, N2 and N4, at
  given mu in {1/8, 1/2, 1, 3}: ``realise`` must refuse by N3 or N5 or say
  feasible (N1-N5 hold, the theorem of docs/realise.md) with a witness that
  re-verifies; every N5 verdict is re-checked against the float sums of
  least and largest shares (``balance_range``) wherever they are farther
  than 1e-9 from 0 (nearer: counted as a near tie, decided exactly only);
* random a x b rectangles: ``exact_critical_friction`` must give mu* = a/b
  (hand-derived: the diagonal at atan(a/b) from the jaw normal) with no plan
  at mu* and a verified plan at mu*/2;
* random polygons in the wedge reading (``--wedge N``): the exact mu* of the
  preimage chain (docs/critical.md); the planner, independently, must find a
  plan of the chain's length at the rational just below mu* and none just
  above; counted: how often mu* < mu1 (statement 1 of Theorem 3 fails
  there), with the counterexample of fewest vertices printed.

A failure exits 1, printed in full; "feasible, no witness" outcomes (the
conditions hold, so a polygon exists by the theorem, but the search built
none) are counted, not failures.

Usage: python proofs/check_open_problems.py [--seed S] [--polygons N] [--synthetic N] [--n5 N] [--rectangles N]
       [--wedge N]
"""
from __future__ import annotations

import argparse
import json
import math
import random
import sys
import time
from fractions import Fraction as Q

from exactgrasp.duality import from_pieces_json
from exactgrasp.duality.realise import Condition, balance_range, check_conditions, realise, structure
from exactgrasp.duality.stepramp import gamma_d_of, step_kind
from exactgrasp.errors import ExactGraspError
from exactgrasp.parts.hull import convex_hull
from exactgrasp.parts.loader import loads_part
from exactgrasp.planning.mustar import exact_critical_friction


def _reverify(res, g):
    hull = convex_hull(loads_part(res.part_json(), source="<witness>"))
    return gamma_d_of(hull, res.mu, "path") == g


def _dir(rng):
    while True:
        x, y = rng.randint(-9, 9), rng.randint(-9, 9)
        if (x, y) != (0, 0) and math.gcd(x, y) == 1:
            return x, y


def _synthetic(rng):
    """A random valid pi-periodic step-ramp function with rational-direction breakpoints."""
    k = rng.randint(2, 5)
    angs = sorted({math.atan2(y, x) % math.pi: (x, y) if math.atan2(y, x) >= 0 else (-x, -y)
                   for x, y in (_dir(rng) for _ in range(3 * k))}.items())
    if len(angs) < 2:
        return None
    cuts = [v for _, v in angs[: min(len(angs), 2 * k)]]
    pieces = []
    n = len(cuts)
    fmt = lambda v: f"atan2({v[1]}, {v[0]})"  # noqa: E731
    for i in range(n):
        a, b = cuts[i], cuts[(i + 1) % n] if i + 1 < n else (-cuts[0][0], -cuts[0][1])
        kind = rng.choice(["ramp", "step"])
        fixed = None
        if kind == "step":
            fixed = rng.choice([a, b, (a[0] + b[0], a[1] + b[1])])
        pieces.append({"kind": kind, "start": fmt(a), "end": fmt(b), "fixed": None if fixed is None else fmt(fixed)})
    neg = lambda s: None if s is None else "atan2({}, {})".format(*[-int(t) for t in s[6:-1].split(", ")])  # noqa
    pieces += [{"kind": p["kind"], "start": neg(p["start"]), "end": neg(p["end"]), "fixed": neg(p["fixed"])}
               for p in pieces]
    try:
        return from_pieces_json({"pieces": pieces})
    except ExactGraspError:
        return None


def _alternating(rng):
    """A random half turn of alternating ramps and steps (random step kinds,
    rational directions), turned by 180 degrees for the other half."""
    k = rng.randint(1, 3)
    cots = set()
    while len(cots) < 2 * k - 1:
        cots.add(Q(rng.randint(-12, 12), rng.randint(1, 12)))
    dirs = [(1, 0)] + [(c.numerator, c.denominator) for c in sorted(cots, reverse=True)] + [(-1, 0)]
    fmt = lambda v: f"atan2({v[1]}, {v[0]})"  # noqa: E731
    pieces = []
    for i in range(2 * k):
        a, b = dirs[i], dirs[i + 1]
        if i % 2 == 0:
            pieces.append({"kind": "ramp", "start": fmt(a), "end": fmt(b), "fixed": None})
        else:
            mid = (a[0] * abs(b[1]) + b[0] * abs(a[1]), a[1] * abs(b[1]) + b[1] * abs(a[1]))
            pieces.append({"kind": "step", "start": fmt(a), "end": fmt(b), "fixed": fmt(rng.choice([a, b, mid]))})
    neg = lambda s: None if s is None else "atan2({}, {})".format(*[-int(t) for t in s[6:-1].split(", ")])  # noqa
    pieces += [{"kind": p["kind"], "start": neg(p["start"]), "end": neg(p["end"]), "fixed": neg(p["fixed"])}
               for p in pieces]
    return from_pieces_json({"pieces": pieces})


def _expected_refusal(g):
    ps = list(g.pieces)
    n = len(ps)
    if not any(p.kind == "ramp" for p in ps):
        return Condition.N1_HAS_RAMP
    if any(ps[i].kind == ps[(i + 1) % n].kind for i in range(n)):
        return Condition.N2_ALTERNATE
    kinds = {step_kind(p) for p in ps if p.kind == "step"}
    ramps = sum(p.measure_degrees() for p in ps if p.kind == "ramp")
    if kinds in ({"increasing"}, {"decreasing"}) and ramps <= 180 + 1e-9:
        return Condition.N4_WIDTH_RETURNS if ramps < 180 - 1e-9 or abs(ramps - 180) <= 1e-9 else None
    return None


def _wedge(rng, n, fails, count):
    """mu* of the wedge reading on random polygons, cross-checked with the planner."""
    from exactgrasp.mechanics import NondeterministicMap, frictional_orientations, grasp_function
    from exactgrasp.mechanics.bounds import theorem3_bounds
    from exactgrasp.planning.planner import plan
    from exactgrasp.planning.wedge import critical_wedge
    smallest = None
    done = 0
    while done < n:
        pts = [[rng.randint(-12, 12), rng.randint(-12, 12)] for _ in range(rng.randint(3, 7))]
        try:
            hull = convex_hull(loads_part(json.dumps({"name": "r", "polygon": pts})))
        except ExactGraspError:
            continue
        if len(hull.pieces) < 3:
            continue
        done += 1
        try:
            w = critical_wedge(hull)
        except ValueError as e:
            count(f"wedge: not isolated ({type(e).__name__})")
            continue
        g = grasp_function(hull)
        for mu, want in ((w.below.mu, w.below.squeezes), (w.above.mu, None)):
            r = plan(NondeterministicMap(g, frictional_orientations(hull, mu), "wedge"), max_levels=200,
                     margin=False)
            got = len(r.actions) if r.feasible else None
            if got != want:
                fails.append(f"wedge {pts}: mu* = {w.mu_star}; at mu = {mu} the chain says {want}, the planner {got}")
        b = theorem3_bounds(hull)
        print(f"wedge {done}: {len(hull.pieces)} vertices, mu* = {w.mu_star} ({float(w.mu_star):.6g}), "
              f"mu1 = {b.mu1}", flush=True)
        if b.mu1 is not None and w.mu_star < b.mu1:
            count("wedge: mu* < mu1 (Theorem 3 (1) fails)")
            key = (len(hull.pieces), max(abs(c) for p in pts for c in p))
            if smallest is None or key < smallest[0]:
                smallest = (key, pts, w.mu_star, b.mu1)
        else:
            count("wedge: mu* >= mu1 or mu1 infinite")
    return smallest


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--polygons", type=int, default=20)
    ap.add_argument("--synthetic", type=int, default=60)
    ap.add_argument("--n5", type=int, default=40)
    ap.add_argument("--rectangles", type=int, default=4)
    ap.add_argument("--wedge", type=int, default=6)
    args = ap.parse_args(argv)
    rng = random.Random(args.seed)
    fails, counts = [], {}
    t0 = time.time()

    def count(k):
        counts[k] = counts.get(k, 0) + 1

    for _ in range(args.polygons):
        pts = [[rng.randint(-20, 20), rng.randint(-20, 20)] for _ in range(rng.randint(3, 9))]
        try:
            hull = convex_hull(loads_part(json.dumps({"name": "r", "polygon": pts})))
        except ExactGraspError:
            continue
        mu = Q(rng.randint(1, 12), rng.randint(4, 16))
        g = gamma_d_of(hull, mu)
        if len(g.pieces) == 1:
            count("polygon: identity")
            continue
        for given in (mu, None):
            res = realise(g, given)
            tag = "own mu" if given is not None else "free mu"
            if res.feasible is False:
                fails.append(f"polygon {pts} at mu = {mu} ({tag}) refused: {res.reason}")
            elif res.polygon is None:
                count(f"polygon, {tag}: feasible, no witness built")
            elif not _reverify(res, g):
                fails.append(f"polygon {pts} at mu = {mu} ({tag}): witness does not re-verify")
            else:
                count(f"polygon, {tag}: realised")
    for _ in range(args.synthetic):
        g = _synthetic(rng)
        if g is None or len(g.pieces) < 2:
            continue
        exp = _expected_refusal(g)
        res = realise(g)
        if res.feasible is False:
            if res.condition is not exp:
                fails.append(f"synthetic {g.to_json()['pieces']}: refused by {res.condition}, expected {exp}")
            count(f"synthetic: refused {res.condition.value}")
        elif exp is not None:
            fails.append(f"synthetic {g.to_json()['pieces']}: not refused, expected {exp}")
        elif res.polygon is None:
            count("synthetic: feasible (N1, N2, N4), no witness built")
        elif not _reverify(res, g):
            fails.append(f"synthetic {g.to_json()['pieces']}: witness does not re-verify")
        else:
            count("synthetic: realised")
    for _ in range(args.n5):
        g = _alternating(rng)
        if check_conditions(g) is not None:            # N1, N2 or N4: refused at every mu, counted above
            count("N5 family: refused at every mu (N4)")
            continue
        ps, kinds = structure(g)
        for mu in (Q(1, 8), Q(1, 2), Q(1), Q(3)):
            res = realise(g, mu)
            lo, hi = balance_range(ps, kinds, math.atan(mu))
            clear = min(abs(lo), abs(hi)) > 1e-9
            tag = f"alternating {g.to_json()['pieces']} at mu = {mu}"
            if res.feasible is False and res.condition is Condition.N3_SMOOTH_RAMP_WIDTH:
                count("N5 family: refused N3")
            elif res.feasible is False and res.condition is Condition.N5_WIDTH_BALANCES:
                if clear and lo < 0 < hi:
                    fails.append(f"{tag}: refused by N5 but the float sums are {lo}, {hi}")
                count("N5 family: refused N5" + ("" if clear else " (near tie, decided exactly)"))
            elif res.feasible is False:
                fails.append(f"{tag}: refused by {res.condition}: {res.reason}")
            elif clear and not lo < 0 < hi:
                fails.append(f"{tag}: not refused, but the float sums are {lo}, {hi}")
            elif res.polygon is None:
                count("N5 family: feasible (N1-N5), no witness built")
            elif not _reverify(res, g):
                fails.append(f"{tag}: witness does not re-verify")
            else:
                count("N5 family: realised at the given mu, verified")
    for _ in range(args.rectangles):
        b = Q(rng.randint(1, 9), rng.randint(1, 9))
        a = b * Q(rng.randint(11, 30), 10)
        hull = convex_hull(loads_part(json.dumps({"name": "r", "polygon": [[0, 0], [str(a), 0], [str(a), str(b)],
                                                                            [0, str(b)]]})))
        res = exact_critical_friction(hull, ladder=(Q(1, 2),))
        ok = res.mu_star == a / b and res.side == "no plan" and res.ladder[0][1] and res.ladder[-1][2]
        if not ok:
            fails.append(f"rectangle {a} x {b}: mu* = {res.mu_star}, ladder {res.ladder}")
        else:
            count("rectangle: mu* = a/b")
    smallest = _wedge(random.Random(args.seed), args.wedge, fails, count)   # its own stream: --wedge alone reproduces it
    for k in sorted(counts):
        print(f"{k}: {counts[k]}")
    if smallest is not None:
        print(f"wedge: smallest counterexample to Theorem 3 (1): {smallest[1]}, mu* = {smallest[2]} < mu1 = "
              f"{smallest[3]}")
    print(f"time: {time.time() - t0:.1f} s")
    for f in fails:
        print("FAIL:", f)
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main())
