"""Friction on every part (docs/friction.md): hull, Gamma, F, Gamma_d, Gamma_n
and the Theorem 3 bounds on parts where a rational curve faces a circle arc
or an algebraic vertex, and circles of algebraic centre and radius.

    python3 benchmarks/bench_friction_every_part.py            # the named parts at mu = 1/20, 1/10, 1/4
    python3 benchmarks/bench_friction_every_part.py --quick    # mu = 1/10 only

Wall-clock seconds per stage (one run each, in one process; the stages are
exact, so a repeat gives the same answer)."""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

QUARTERS = [{"center": [0, 0], "from": [0, -1], "to": [1, 0]}, {"center": [0, 0], "from": [1, 0], "to": [0, 1]}]
_ALG = [{"center": ["sqrt(2)", "1/3"], "from": ["sqrt(2)", "1/3 - sqrt(3)"], "to": ["sqrt(2) + sqrt(3)", "1/3"]},
        {"center": ["sqrt(2)", "1/3"], "from": ["sqrt(2) + sqrt(3)", "1/3"], "to": ["sqrt(2)", "1/3 + sqrt(3)"]}]
_Q = [{"center": ["sqrt(3)/7", "1/5"], "from": ["sqrt(3)/7", "1/5 - sqrt(5)/2"], "to": ["sqrt(3)/7 + sqrt(5)/2", "1/5"]},
      {"center": ["sqrt(3)/7", "1/5"], "from": ["sqrt(3)/7 + sqrt(5)/2", "1/5"], "to": ["sqrt(3)/7", "1/5 + sqrt(5)/2"]}]
PARTS = {
    "D shape (half disk + parabola)": {"arcs": QUARTERS, "curves": [{"x": "t**2 - 1", "y": "t", "t": [-1, 1]}]},
    "cubic Bezier + half disk": {"arcs": QUARTERS, "curves": [
        {"x": "3*t*(1-t)**2*(-2) + 3*t**2*(1-t)*(-1)",
         "y": "(1-t)**3 + 3*t*(1-t)**2 - 3*t**2*(1-t) - t**3", "t": [0, 1]}]},
    "sqrt(2) polygon + parabola": {"points": [["sqrt(2)", "-1"], ["sqrt(2)", "1"], ["0", "sqrt(2)"]],
                                   "curves": [{"x": "t**2 - 1", "y": "t", "t": [-1, 1]}]},
    "circle (sqrt(2), 1/3), r = sqrt(3) + polygon": {"arcs": _ALG, "points": [[-3, -2], [-2, 3], [1, 4]]},
    "circle (sqrt(2), 1/3), r = sqrt(3) + parabola": {"arcs": _ALG, "curves": [
        {"x": "2*t**2 - 2", "y": "1/3 + 2*t", "t": [-1, 1]}]},
    "quartic bowl + circle (sqrt(3)/7, 1/5), r = sqrt(5)/2": {"arcs": _Q, "curves": [
        {"x": "t**4 + t**2 - 2", "y": "1/5 + 6*t/5", "t": [-1, 1]}]},
}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args(argv)
    from exactgrasp.mechanics import (NondeterministicMap, deterministic_map, frictional_orientations,
                                      grasp_function, theorem3_bounds)
    from exactgrasp.parts.hull import convex_hull
    from exactgrasp.parts.loader import part_from_dict
    mus = ["1/10"] if args.quick else ["1/20", "1/10", "1/4"]
    print("| part | hull | Gamma | mu | F (arcs) | Gamma_d | Gamma_n | bounds |")
    print("|---|---|---|---|---|---|---|---|")
    for name, d in PARTS.items():
        t = time.perf_counter()
        h = convex_hull(part_from_dict(d))
        t_hull = time.perf_counter() - t
        t = time.perf_counter()
        g = grasp_function(h)
        t_g = time.perf_counter() - t
        t = time.perf_counter()
        theorem3_bounds(h, g)
        t_b = time.perf_counter() - t
        for mu in mus:
            t = time.perf_counter()
            F = frictional_orientations(h, mu)
            t_f = time.perf_counter() - t
            t = time.perf_counter()
            deterministic_map(g, F)
            t_d = time.perf_counter() - t
            t = time.perf_counter()
            gn = NondeterministicMap(g, F)
            gn.upper, gn.lower  # noqa: B018 - build both maps
            t_n = time.perf_counter() - t
            arcs = "all" if F.full else str(len(F.intervals))
            print(f"| {name} | {t_hull:.2f} | {t_g:.2f} | {mu} | {t_f:.2f} ({arcs}) | {t_d:.2f} | {t_n:.2f} "
                  f"| {t_b:.2f} |", flush=True)


if __name__ == "__main__":
    main()
