#!/usr/bin/env python3
"""Time ``realise`` on the Gamma_d of a polygon with many vertices (about 50
pieces) and ``exact_critical_friction`` on a 20-gon (deterministic, and the
wedge reading's exact mu* with its ladder).

Usage: PYTHONPATH=. python benchmarks/bench_realise.py"""
from __future__ import annotations

import json
import math
import time
from fractions import Fraction

from exactgrasp.duality.balance import width_balance
from exactgrasp.duality.realise import realise, structure
from exactgrasp.duality.stepramp import gamma_d_of
from exactgrasp.parts.hull import convex_hull
from exactgrasp.parts.loader import loads_part
from exactgrasp.planning.mustar import exact_critical_friction


def polygon(n, seed=1):
    import random
    rng = random.Random(seed)
    pts = []
    for k in range(n):
        t = 2 * math.pi * (k + rng.random() * 0.5) / n
        r = 1 + 0.3 * rng.random()
        pts.append([str(Fraction(round(1000 * r * math.cos(t)), 1000)), str(Fraction(round(1000 * r * math.sin(t)), 1000))])
    return convex_hull(loads_part(json.dumps({"name": f"{n}-gon", "polygon": pts})))


def main():
    for n, mu in ((25, Fraction(1, 20)), (40, Fraction(1, 40)), (40, Fraction(1, 10)), (60, Fraction(1, 60))):
        h = polygon(n)
        g = gamma_d_of(h, mu)
        for given in (mu, None):
            t = time.perf_counter()
            r = realise(g, given)
            print(f"realise: {n}-gon at mu = {mu}, {'given' if given else 'free'}: {len(g.pieces)} pieces, "
                  f"decided by {r.decided_by}, {len(r.polygon or [])} vertices (mu = {r.mu}), "
                  f"{time.perf_counter() - t:.2f} s")
    # N5 alone, exactly, on a 60-piece function (the width balance of every piece)
    g = gamma_d_of(polygon(60), Fraction(1, 60))
    ps, kinds = structure(g)
    for mu in (Fraction(1, 60), Fraction(1, 2), Fraction(3)):
        t = time.perf_counter()
        b = width_balance(ps, kinds, mu)
        print(f"N5: {len(ps)} pieces at mu = {mu}: holds {b.holds}, {time.perf_counter() - t:.3f} s")
    h = polygon(20)
    t = time.perf_counter()
    c = exact_critical_friction(h)
    print(f"critical: 20-gon deterministic: mu* = {float(c.mu_star):.6g}, {time.perf_counter() - t:.2f} s")
    for n in (8, 20):
        h = polygon(n)
        t, cpu = time.perf_counter(), time.process_time()
        c = exact_critical_friction(h, "nondeterministic", "wedge")
        print(f"critical: {n}-gon wedge: mu* = {float(c.mu_star):.6g} (degree {c.wedge.K if c.wedge.K > 0 else -c.wedge.K}, "
              f"{c.wedge.evaluations} chains, plan of {c.wedge.below.squeezes} squeezes just below), "
              f"{time.perf_counter() - t:.2f} s wall, {time.process_time() - cpu:.2f} s CPU")


if __name__ == "__main__":
    main()
