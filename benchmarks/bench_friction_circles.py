"""Friction on GP parts (circular arcs): hull, Gamma, F, Gamma_d and the
Theorem 3 bounds for random n-gons with about half the edges replaced by
outward circular arcs (rational centres on the perpendicular bisectors,
radius^2 rational, the radius usually irrational).

    python3 benchmarks/bench_friction_circles.py            # n = 10, 30, 100, 200
    python3 benchmarks/bench_friction_circles.py --quick    # n = 10, 30
    python3 benchmarks/bench_friction_circles.py --check    # also the 50-digit oracle on F

Wall-clock seconds per stage (one run each; the stages are exact, so a
repeat gives the same answer)."""
from __future__ import annotations

import argparse
import random
import sys
import time
from fractions import Fraction as Q
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))


def circle_polygon_gp(seed, n=50, p_arc=0.5, radius=1000):
    """n rational points on a circle (rational parametrisation) as a convex
    polygon, each edge replaced with probability p_arc by an outward arc
    through its end-points, centre M + s J(B - A) with s in [1, 8]."""
    rnd = random.Random(seed)
    ts = sorted({Q(rnd.randint(-10 ** 6, 10 ** 6), 10 ** 5) for _ in range(n)})
    pts = [(radius * (1 - t * t) / (1 + t * t), radius * 2 * t / (1 + t * t)) for t in ts]
    arcs, points = [], []
    for i in range(len(pts)):
        A, B = pts[i], pts[(i + 1) % len(pts)]
        points.append([str(A[0]), str(A[1])])
        if rnd.random() < p_arc:
            dx, dy = B[0] - A[0], B[1] - A[1]
            s = Q(rnd.randint(10, 80), 10)
            c = ((A[0] + B[0]) / 2 - s * dy, (A[1] + B[1]) / 2 + s * dx)
            arcs.append({"center": [str(c[0]), str(c[1])], "from": [str(A[0]), str(A[1])],
                         "to": [str(B[0]), str(B[1])]})
    return {"arcs": arcs, "points": points}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--check", action="store_true", help="also cross-check F with the 50-digit oracle")
    ap.add_argument("--seed", type=int, default=2)
    ap.add_argument("--mu", default="1/4")
    args = ap.parse_args(argv)
    from exactgrasp.mechanics import deterministic_map, frictional_orientations, grasp_function, theorem3_bounds
    from exactgrasp.mechanics.crosscheck import crosscheck_frictional
    from exactgrasp.parts.hull import convex_hull
    from exactgrasp.parts.loader import part_from_dict

    sizes = (10, 30) if args.quick else (10, 30, 100, 200)
    print(f"{'n':>5} {'pieces':>6} {'circles':>7} {'hull':>7} {'grasp':>7} {'F':>7} {'Gamma_d':>7} "
          f"{'bounds':>7} {'|F|':>4}  oracle")
    for n in sizes:
        spec = part_from_dict(circle_polygon_gp(args.seed, n=n))
        t0 = time.perf_counter()
        h = convex_hull(spec)
        t1 = time.perf_counter()
        g = grasp_function(h)
        t2 = time.perf_counter()
        F = frictional_orientations(h, args.mu)
        t3 = time.perf_counter()
        deterministic_map(g, F)
        t4 = time.perf_counter()
        theorem3_bounds(h)
        t5 = time.perf_counter()
        oracle = ""
        if args.check:
            rep = crosscheck_frictional(h, F, args.mu)
            oracle = f"{'ok' if rep.ok else 'DISAGREES'} ({rep.n_samples} samples)"
        nc = sum(1 for p in h.pieces if getattr(p.feature, "is_circle", False))
        print(f"{n:>5} {len(h.pieces):>6} {nc:>7} {t1 - t0:>7.2f} {t2 - t1:>7.2f} {t3 - t2:>7.2f} {t4 - t3:>7.2f} "
              f"{t5 - t4:>7.2f} {len(F):>4}  {oracle}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
