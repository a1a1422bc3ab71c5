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
    python3 benchmarks/simulate_readings.py --plot docs/simulation-readings.png
        # only the figure: simulated final orientations over Gamma_d (path,
        # literal) for the 3 x 2 ellipse and random-4 at mu = 1/4, a few minutes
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


def _unwrapped(segments, x):
    for seg in segments:
        if seg.x0 <= x <= seg.x1:
            if seg.kind == "ramp":
                return x
            return seg.y0
    return None


def plot(path):
    """Simulated final orientation against the start, over the exact maps."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    from exactgrasp.plotting import gamma_segments

    cases = [(load_builtin("ellipse-3x2"), Fraction(1, 4), 7.5), (random_polygon(4), Fraction(1, 4), 5.0)]
    fig = Figure(figsize=(11, 5), dpi=110)
    FigureCanvasAgg(fig)
    settings = SqueezeSettings()
    for k, (spec, mu, step) in enumerate(cases):
        hull = convex_hull(spec)
        gamma = grasp_function(hull)
        pred = Predictor(hull, gamma, mu)
        ax = fig.add_subplot(1, 2, k + 1)
        for reading, style in (("literal", dict(color="#9ca3af", lw=5, alpha=0.6)),
                               ("path", dict(color="#1f5fa8", lw=1.6))):
            segs = gamma_segments(pred.maps[reading])
            first = True
            for seg in segs:
                ax.plot([seg.x0, seg.x1], [seg.y0, seg.y1], label=f"$\\Gamma_d$, {reading}" if first else None,
                        solid_capstyle="butt", **style)
                first = False
        segs = gamma_segments(pred.maps["path"])
        xs, ys = [], []
        deg = 1.25
        while deg < 360:
            res = simulate(hull, gamma, mu, near(deg), deg, settings=settings)
            y = _unwrapped(segs, deg)
            if y is not None:
                sim = res.steps[0].simulated_deg
                xs.append(deg)
                ys.append(y + ((sim - y + 180.0) % 360.0 - 180.0))
            print(f"  {spec.name} {deg:.2f} -> {res.steps[0].simulated_deg:.3f}", file=sys.stderr, flush=True)
            deg += step
        ax.plot(xs, ys, "o", ms=4, color="#d1495b", label="pymunk, final orientation")
        ax.plot([0, 360], [0, 360], ":", color="#9ca3af", lw=0.8)
        ax.set_xlim(0, 360)
        ax.set_xticks(range(0, 361, 45))
        ax.set_yticks(range(-90, 451, 45))
        ax.set_xlabel("start orientation (deg)")
        ax.set_ylabel("final orientation (deg)")
        ax.set_title(f"{spec.name}, \u03bc = {mu}")
        ax.grid(color="#e5e7eb", lw=0.6)
        ax.legend(loc="upper left", fontsize=8)
    fig.suptitle("The engine follows the path reading: it wedges where its rotation first meets F", fontsize=11)
    fig.savefig(path)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--plot", metavar="FILE")
    args = ap.parse_args()
    if args.plot:
        plot(args.plot)
        return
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
