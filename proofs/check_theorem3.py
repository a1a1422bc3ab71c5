#!/usr/bin/env python3
"""Executable check of Theorem 3 (Rao & Goldberg 1994, section 3.3) under both
non-deterministic readings, with the critical friction mu* against mu1, mu2.

On seeded random rational polygons, for each reading ("wedge", "interval"):

* Statement 1 -- if no fixed point of Gamma is frictional and mu < mu1, a
  guaranteed plan exists.  Tried at mu = mu1 / 2 and mu = 9 mu1 / 10 (exact
  rationals).  Outcome per case: "holds" (a plan was found and verified
  exactly against every outcome of the adversary), "fails" (no plan, with a
  proof: every squeeze leaves every orientation possible), or "undecided"
  (none found, no proof).
* Statement 2 -- if mu >= mu2, no guaranteed plan exists.  Tried at mu = mu2
  when mu2 is finite: "holds" with a proof (F is the whole circle, or the
  image of everything is everything), "fails" (a verified plan), "undecided".
* mu*: a certified bracket [lo, hi] (a verified plan at lo; no plan above hi,
  proven), against mu1 and mu2.

Must hold (exit 1 otherwise): every plan verifies; no case is both proven
infeasible and given a plan.  The summary says which statements hold.

Usage: python proofs/check_theorem3.py [--seed S] [--count N] [--workers N]

With --workers N the polygons are checked on a local Dask cluster of N workers
(exactgrasp.sweep.runner.map_on_cluster; the sweep extra), one forked child per
polygon; the output is the same.
"""
from __future__ import annotations

import argparse
import random
import sys
import time
from fractions import Fraction
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from exactgrasp import (NondeterministicMap, PartSpec, convex_hull, frictional_orientations,  # noqa: E402
                        grasp_function, theorem3_bounds)
from exactgrasp.mechanics.bounds import fixed_points_frictional  # noqa: E402
from exactgrasp.planning import plan, verify_plan  # noqa: E402
from exactgrasp.planning.critical import critical_friction_plan  # noqa: E402


def random_polygon(rng, box=20):
    """The points of a random polygon: 3 to 6 integer points in [-box, box]^2
    with at least 3 hull vertices."""
    while True:
        pts = {(rng.randint(-box, box), rng.randint(-box, box)) for _ in range(rng.randint(3, 6))}
        try:
            h = convex_hull(PartSpec("r", points=tuple(pts)))
        except Exception:
            continue
        if len(h.vertices()) >= 3:
            return tuple(pts)


def decide(hull, gamma, mu, reading):
    """("plan", length) / ("none", proven: bool) at friction mu."""
    F = frictional_orientations(hull, mu)
    nm = NondeterministicMap(gamma, F, reading)
    r = plan(nm, max_levels=80)
    if r.feasible:
        if not verify_plan(nm, r.actions).ok:
            raise SystemExit(f"FAIL: a plan at mu = {mu} ({reading}) does not verify")
        return "plan", r.length
    return "none", r.proven


def check_polygon(item):
    """The checks for one polygon (``item = (i, points)``): the tally of the
    two statements per reading and the lines to print (a pure function of the
    polygon, so it can run on a Dask worker)."""
    i, pts, tol = item
    h = convex_hull(PartSpec("r", points=tuple(pts)))
    g = grasp_function(h)
    b = theorem3_bounds(h, g)
    tally = {r: {"s1": {"holds": 0, "fails": 0, "undecided": 0}, "s2": {"holds": 0, "fails": 0, "undecided": 0}}
             for r in ("wedge", "interval")}
    lines = []
    for reading in ("wedge", "interval"):
        if b.mu1 is not None:
            for mu in (Fraction(b.mu1) / 2, Fraction(b.mu1) * 9 / 10):
                if fixed_points_frictional(h, mu, g):
                    continue
                kind, v = decide(h, g, mu, reading)
                tally[reading]["s1"]["holds" if kind == "plan" else ("fails" if v else "undecided")] += 1
        if b.mu2 is not None:
            kind, v = decide(h, g, Fraction(b.mu2), reading)
            tally[reading]["s2"]["fails" if kind == "plan" else ("holds" if v else "undecided")] += 1
        c = critical_friction_plan(h, "nondeterministic", reading, tol=Fraction(tol), gamma=g)
        mu1, mu2 = b.mu1, b.mu2
        lines.append(f"polygon {i} (n = {len(h.vertices())}), {reading:8s}: mu* in [{float(c.lo):.4f}, "
                     f"{float(c.hi):.4f}] (a verified plan at mu = {c.lo}; none for mu > {c.hi}: {c.proof_hi}); "
                     f"mu1 = {mu1} = {'inf' if mu1 is None else f'{float(mu1):.4f}'}, mu2 = {mu2}")
    return tally, lines


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--count", type=int, default=6)
    ap.add_argument("--tol", default="1/16")
    ap.add_argument("--workers", type=int, default=None,
                    help="check the polygons on a local Dask cluster of N workers (exactgrasp.sweep; "
                         "the sweep extra), each polygon in a forked child")
    a = ap.parse_args(argv)
    rng = random.Random(a.seed)
    tally = {r: {"s1": {"holds": 0, "fails": 0, "undecided": 0}, "s2": {"holds": 0, "fails": 0, "undecided": 0}}
             for r in ("wedge", "interval")}
    t0 = time.time()
    items = [(i, random_polygon(rng), a.tol) for i in range(a.count)]
    results = {}
    if a.workers:
        from exactgrasp.sweep.runner import map_on_cluster

        for i, status, value in map_on_cluster(check_polygon, items, workers=a.workers):
            if status != "ok":
                raise SystemExit(f"FAIL: polygon {i}: {value}")
            results[i] = value
    else:
        results = {item[0]: check_polygon(item) for item in items}
    for i in range(a.count):
        t, lines = results[i]
        for line in lines:
            print(line)
        for reading in t:
            for st in t[reading]:
                for k, v in t[reading][st].items():
                    tally[reading][st][k] += v
    for reading in ("wedge", "interval"):
        s1, s2 = tally[reading]["s1"], tally[reading]["s2"]
        print(f"Theorem 3 ({reading}): statement 1 holds {s1['holds']}, fails {s1['fails']}, undecided "
              f"{s1['undecided']}; statement 2 holds {s2['holds']}, fails {s2['fails']}, undecided "
              f"{s2['undecided']} [seed {a.seed}, {time.time() - t0:.1f} s]")
    return 0


if __name__ == "__main__":
    sys.exit(main())
