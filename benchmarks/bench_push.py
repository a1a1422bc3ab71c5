#!/usr/bin/env python3
"""Push-grasp timings: centre of mass, push function and mixed plans.

Polygons: the near-regular rational n-gons of bench_planning.py (n = 10 ..
10,000): centre of mass (exact rationals) and push function, CPU time
(median of 3).  Curved parts: the built-in pie (transcendental centre of
mass), ellipse and stadium.  Mixed plans (squeezes and push-grasps, with the
certified margin and centring) for the pie and random pentagons to
octagons, and for the n-gons up to --plan-max-n (the exact search stops at
1500 states and falls back to the beam search: plans are verified either way).

Mixed plans of near-regular n-gons (--plan-ngons, default 10,30,100): the
mixed Algorithm A (proven shortest, best class margin with its proven upper
bound) and, up to --states-max-n (default 30), the exact-state search with
its beam fallback that preceded it (``intervals=False``), side by side.

Usage: python benchmarks/bench_push.py [--max-n 10000] [--plan-max-n 10]
           [--plan-ngons 10,30,100] [--states-max-n 30]
"""
import argparse
import math
import random
import sys
import time
from fractions import Fraction
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_planning import ngon  # noqa: E402
from exactgrasp import PartSpec, convex_hull, grasp_function  # noqa: E402
from exactgrasp.mechanics.push import push_function  # noqa: E402
from exactgrasp.parts.builtin import load_builtin  # noqa: E402
from exactgrasp.parts.mass import centre_of_mass  # noqa: E402
from exactgrasp.planning.push import plan_push_grasp  # noqa: E402


def cpu(fn, reps=3):
    ts = []
    out = None
    for _ in range(reps):
        t = time.process_time()
        out = fn()
        ts.append(time.process_time() - t)
    ts.sort()
    return ts[len(ts) // 2], out


def polygon(seed, n):
    rnd = random.Random(seed)
    pts = []
    for k in range(n):
        a = 2 * math.pi * (k + rnd.random() * 0.8) / n
        rr = rnd.uniform(0.5, 1.5)
        pts.append((Fraction(round(rr * math.cos(a) * 1000), 1000), Fraction(round(rr * math.sin(a) * 1000), 1000)))
    return convex_hull(PartSpec(f"r{seed}", points=tuple(pts)))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--max-n", type=int, default=10000)
    ap.add_argument("--plan-max-n", type=int, default=10)
    ap.add_argument("--plan-ngons", default="10,30,100")
    ap.add_argument("--states-max-n", type=int, default=30)
    a = ap.parse_args()
    ngon_plans([int(x) for x in a.plan_ngons.split(",") if x], a.states_max_n)
    print("centre of mass and push function (CPU s, median of 3)")
    print(f"{'part':>14} {'pieces':>7} {'com':>9} {'push':>9} {'steps':>6}")
    n = 10
    while n <= a.max_n:
        h = ngon(n)
        tc, c = cpu(lambda: centre_of_mass(h))
        tp, pf = cpu(lambda: push_function(h, c))
        print(f"{n:>12}-gon {len(h.pieces):>7} {tc:9.4f} {tp:9.4f} {len(pf):>6}")
        n *= 10
    for name in ("pie-40", "ellipse-3x2", "stadium"):
        h = convex_hull(load_builtin(name))
        tc, c = cpu(lambda: centre_of_mass(h), 1)
        tp, pf = cpu(lambda: push_function(h, c), 1)
        print(f"{name:>14} {len(h.pieces):>7} {tc:9.4f} {tp:9.4f} {len(pf):>6}")
    print()
    print("mixed plans (wall s; length; certified margin in degrees)")
    cases = [("pie-40", convex_hull(load_builtin("pie-40")))]
    cases += [(f"random {k}-gon", polygon(k, k)) for k in range(5, 9)]
    n = 10
    while n <= a.plan_max_n:
        cases.append((f"near-regular {n}-gon", ngon(n)))
        n *= 10
    for name, h in cases:
        g, pf = grasp_function(h), push_function(h)
        t = time.perf_counter()
        r = plan_push_grasp(g, pf)
        dt = time.perf_counter() - t
        m = "-" if r.margin is None else f"{float(r.margin):.4f}"
        print(f"{name:>22}: {dt:7.2f} s, {r.length:>3} actions ({sum(k == 'push-grasp' for k in r.action_kinds)} push), "
              f"margin {m}, lower bound {r.lower_bound}, {'optimal' if r.optimal else 'not proven optimal'}, {r.nodes} states")


def ngon_plans(ns, states_max_n):
    """plan --push-grasp on near-regular n-gons: the mixed Algorithm A, and
    the exact-state search (with its beam fallback) for n <= states_max_n."""
    print("mixed plans of near-regular n-gons (wall s, including the push function and the margin)")
    for n in ns:
        h = ngon(n)
        runs = [("Algorithm A", True)] + ([("state search", False)] if n <= states_max_n else [])
        for label, iv in runs:
            t = time.perf_counter()
            g, pf = grasp_function(h), push_function(h)
            r = plan_push_grasp(g, pf, intervals=iv)
            dt = time.perf_counter() - t
            m = "-" if r.margin is None else f"{float(r.margin):.6f}"
            up = "-" if r.best_margin_upper_deg is None else f"{r.best_margin_upper_deg:.6f}"
            print(f"{n:>5}-gon {label:>13}: {dt:8.2f} s, {r.length:>4} actions "
                  f"({sum(k == 'push-grasp' for k in r.action_kinds)} push), lower bound {r.lower_bound}, "
                  f"margin >= {m} deg, best below {up}, {'optimal' if r.optimal else 'not proven optimal'}",
                  flush=True)
    print()


if __name__ == "__main__":
    main()
