#!/usr/bin/env python3
"""Planning time: random rational n-gons at zero friction (n = 10 .. 1000) and
curved parts with friction; growth against the paper's O(n^2 log n).

Polygons: n rational points on the unit circle at jittered, roughly equal
angles (exactly convex and rational, with many stable edges).  Timed: plan(Gamma) (hull
search; the exact-state certification is skipped above 24 pieces), then
verify_plan separately.

Usage: python benchmarks/bench_planning.py [--max-n 1000]
"""
import argparse
import math
import random
import sys
import time
from fractions import Fraction
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from exactgrasp import PartSpec, convex_hull, deterministic_map, frictional_orientations, grasp_function  # noqa
from exactgrasp.parts.builtin import load_builtin  # noqa
from exactgrasp.planning import plan, verify_plan  # noqa


def ngon(n, seed=0):
    """A random near-regular n-gon: n rational points on the unit circle at
    jittered, roughly equal angles (most edges are stable: many steps)."""
    rng = random.Random(seed)
    ts = set()
    for k in range(n):
        th = 2 * math.pi * (k + 0.3 * (rng.random() - 0.5)) / n
        ts.add(Fraction(math.tan(th / 2 - math.pi / 2 + 1e-3)).limit_denominator(10 ** 7))
    pts = [((1 - t * t) / (1 + t * t), 2 * t / (1 + t * t)) for t in ts]
    return convex_hull(PartSpec(f"{n}-gon", points=tuple(pts)))


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--max-n", type=int, default=1000)
    a = ap.parse_args(argv)
    rows = []
    for n in (10, 30, 100, 300, 1000):
        if n > a.max_n:
            break
        h = ngon(n)
        g = grasp_function(h)
        t0 = time.perf_counter()
        r = plan(g)
        t1 = time.perf_counter()
        v = verify_plan(g, r.actions)
        t2 = time.perf_counter()
        rows.append((n, len(g.pieces), r.length, t1 - t0, t2 - t1, v.ok))
        print(f"{n:5d}-gon: {len(g.pieces):5d} pieces, plan length {r.length:3d}, plan {t1 - t0:8.3f} s, "
              f"verify {t2 - t1:7.3f} s, verified {v.ok}, optimal proven {r.optimal}", flush=True)
    if len(rows) > 1:
        (n0, _, _, t0, _, _), (n1, _, _, t1, _, _) = rows[0], rows[-1]
        k = math.log(t1 / t0) / math.log(n1 / n0) if t0 > 0 else float("nan")
        print(f"growth exponent of plan time from n = {n0} to {n1}: {k:.2f} (n^2 log n would be ~2.1-2.3)")
    for name, mu in (("ellipse-3x2", Fraction(1, 4)), ("pie-40", Fraction(1, 4)), ("stadium", Fraction(1, 5))):
        h = convex_hull(load_builtin(name))
        g = grasp_function(h)
        t0 = time.perf_counter()
        gd = deterministic_map(g, frictional_orientations(h, mu), "path")
        t1 = time.perf_counter()
        r = plan(gd)
        t2 = time.perf_counter()
        print(f"{name} at mu = {mu} (path): map {t1 - t0:.3f} s, plan {t2 - t1:.3f} s, length {r.length}, "
              f"verified {r.verified}")


if __name__ == "__main__":
    main()
