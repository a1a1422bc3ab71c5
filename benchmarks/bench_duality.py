#!/usr/bin/env python3
"""Benchmark: the friction/curvature dual plus its verification, for the
Gamma_d of random n-gons at mu = 1/10 and for curved parts.

Prints, per part: pieces of Gamma_d, construction, time to build Gamma_d,
time of dual() split into checks / construction / verification (the dual's
own grasp function from its part file), and coordinate sizes (max degree and
bits).  Usage: python benchmarks/bench_duality.py [N ...] (default 10 30 100 300 1000).
"""
from __future__ import annotations

import math
import random
import sys
import time
from fractions import Fraction as Q

from exactgrasp.duality import dual, gamma_d_of
from exactgrasp.parts.loader import part_from_dict


def random_ngon(n, seed):
    """n points near an ellipse, rational, in general position."""
    rnd = random.Random(seed)
    angs = sorted(rnd.random() * 2 * math.pi for _ in range(n))
    pts = [[str(Q(round(3 * math.cos(t) * 4096), 4096)), str(Q(round(2 * math.sin(t) * 4096), 4096))] for t in angs]
    return part_from_dict({"name": f"{n}-gon", "polygon": pts})


def bench(part, mu):
    t0 = time.perf_counter()
    gd = gamma_d_of(part, mu)
    tg = time.perf_counter() - t0
    t1 = time.perf_counter()
    r = dual(gd)
    td = time.perf_counter() - t1
    s = r.sizes
    return (f"{part.name:>12}: {len(gd.pieces):5d} pieces  {r.construction or 'infeasible':>16}  "
            f"Gamma_d {tg:7.2f} s  dual {td:7.2f} s (construct {r.timings.get('construct_s', 0):.2f}, "
            f"verify {r.timings.get('verify_s', 0):.2f})  verified {r.verified}  "
            f"points {s.get('points', 0)} arcs {s.get('arcs', 0)} max degree {s.get('max_degree', '-')} "
            f"max bits {s.get('max_bits', '-')}")


def main(argv):
    ns = [int(a) for a in argv] or [10, 30, 100, 300, 1000]
    for n in ns:
        print(bench(random_ngon(n, n), Q(1, 10)), flush=True)
    for d in ({"name": "ellipse 3x2", "ellipse": {"a": 3, "b": 2}},
              {"name": "ellipse 5x2", "ellipse": {"a": 5, "b": 2}},
              {"name": "stadium", "stadium": {"r": 1, "l": 2}}):
        for mu in (Q(1, 10), Q(1, 4)):
            try:
                print(bench(part_from_dict(d), mu), f"mu {mu}", flush=True)
            except Exception as e:  # report and go on
                print(f"{d['name']} mu {mu}: {type(e).__name__}: {e}", flush=True)


if __name__ == "__main__":
    main(sys.argv[1:])
