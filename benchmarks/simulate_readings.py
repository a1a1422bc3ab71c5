"""Which reading does a physics engine follow?  (docs/simulation.md)

Squeezes parts in pymunk (exactgrasp.simulation) from a grid of starts at
several friction coefficients and tallies, per reading, how often the
simulated final orientation agrees with the exact prediction (within the
tolerance), the largest distance where it agrees, and, where the readings
differ, which one the engine matched.  Starts closer than 1 degree to an
unstable breakpoint (a piece start of Gamma, an end of F) are skipped: there
an arbitrarily small error decides the outcome.

    python3 benchmarks/simulate_readings.py            # about 5-10 minutes
    python3 benchmarks/simulate_readings.py --quick    # polygons only, about 1 minute
"""
from __future__ import annotations

import argparse
import math
import os
import random
import sys
import time
from fractions import Fraction

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)

from exactgrasp import PartSpec, Orientation, convex_hull, grasp_function  # noqa: E402
from exactgrasp.parts.builtin import load_builtin  # noqa: E402
from exactgrasp.simulation import READINGS, SqueezeSettings, simulate  # noqa: E402
from exactgrasp.simulation.engine import angle_difference_deg  # noqa: E402
from exactgrasp.simulation.predict import Predictor  # noqa: E402


def random_polygon(seed: int):
    """A seeded random convex lattice polygon with 4 to 7 vertices."""
    rng = random.Random(seed)
    n = rng.randint(4, 7)
    pts = []
    for k in range(n):
        a = 2 * math.pi * (k + rng.random() * 0.8) / n
        r = rng.uniform(0.5, 1.5)
        pts.append((round(r * math.cos(a) * 20), round(r * math.sin(a) * 20)))
    return PartSpec(f"random-{seed}", points=tuple(pts))


def near(deg: float) -> Orientation:
    r = math.radians(deg)
    return Orientation(Fraction(math.cos(r)).limit_denominator(10 ** 6), Fraction(math.sin(r)).limit_denominator(10 ** 6))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    parts = [load_builtin("rectangle-2x1"), load_builtin("triangle")] + [random_polygon(s) for s in (1, 3, 4, 10)]
    if not args.quick:
        parts += [load_builtin("ellipse-3x2"), load_builtin("pie-40")]
    settings = SqueezeSettings()
    tol = 0.5
    print("| part | mu | starts | " + " | ".join(r for r, _ in READINGS)
          + " | path != literal: matched path / literal / neither | wedge set wider than a point: landed at its "
            "near end / elsewhere | max dist to path | converged | seconds |")
    print("|---" * (len(READINGS) + 8) + "|")
    for spec in parts:
        hull = convex_hull(spec)
        gamma = grasp_function(hull)
        step = 15.0 if not hull.is_polygon else 7.5
        for mu in (Fraction(0), Fraction(1, 4), Fraction(1, 2)):
            t0 = time.time()
            pred = Predictor(hull, gamma, mu)
            unstable = [p.start.degrees() for p in gamma.pieces if not p.full]
            if not pred.F.full:
                unstable += [x.degrees() for ab in pred.F.intervals for x in ab]
            counts = {r: 0 for r, _ in READINGS}
            differ = [0, 0, 0]
            wide = [0, 0]
            n = conv = 0
            worst = 0.0
            deg = 1.25
            while deg < 360:
                if min((angle_difference_deg(deg, u) for u in unstable), default=180) < 1.0:
                    deg += step
                    continue
                res = simulate(hull, gamma, mu, near(deg), deg, settings=settings, tolerance_deg=tol)
                s = res.steps[0]
                n += 1
                conv += res.converged
                worst = max(worst, s.distance["path"])
                for r, _ in READINGS:
                    counts[r] += s.distance[r] <= tol
                w = s.predicted["wedge"]
                if len(w) > 1 or not w[0][0] == w[0][1]:
                    # the near end of the wedge set is the path value (the first
                    # point of closure(F) met on the way, or theta itself in F)
                    wide[0 if s.distance["path"] <= tol else 1] += 1
                if not s.predicted["path"] == s.predicted["literal"]:
                    if s.distance["path"] <= tol:
                        differ[0] += 1
                    elif s.distance["literal"] <= tol:
                        differ[1] += 1
                    else:
                        differ[2] += 1
                        print(f"  {spec.name} mu={mu} start {deg}: sim {s.simulated_deg:.3f}, path "
                              f"{s.predicted['path'].degrees():.3f}, literal {s.predicted['literal'].degrees():.3f}",
                              file=sys.stderr)
                deg += step
            print(f"| {spec.name} | {mu} | {n} | " + " | ".join(f"{counts[r]}" for r, _ in READINGS)
                  + f" | {differ[0]} / {differ[1]} / {differ[2]} | {wide[0]} / {wide[1]} | {worst:.3f} | {conv}/{n} "
                    f"| {time.time() - t0:.1f} |",
                  flush=True)


if __name__ == "__main__":
    main()
