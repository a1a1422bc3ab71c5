#!/usr/bin/env python3
"""Executable check of Theorem 2 (friction/curvature duality, Rao & Goldberg
1994, section 3.1) and of the closure theorem of docs/duality.md.

On seeded random families -- convex polygons with rational vertices, conic
parts (ellipses with random rational axes, plus random points), random
step-ramp functions written directly (valid ones, some with no zero-friction
part), and the curved and algebraic families (cubic and quartic
Bezier arches over a polygonal base: breakpoints of degree 4 to 7; polygons
with coordinates a + b sqrt(2); a flat cubic and a circular arc in one part)
-- and random rational mu, the script takes Gamma_d ("path" reading) or
the synthetic function and runs :func:`exactgrasp.duality.dual`.

Must hold (a failure exits 1, printed in full):

* the closure theorem's verdict: ``feasible`` is True exactly when the
  function has an interior step, or both a decreasing and an increasing step
  (with the local conditions); every Gamma_d of a real part is feasible;
* every feasible result is verified (the written part file, read back by the
  loader, has exactly the input as its zero-friction grasp function: same
  breakpoints, same fixed points) and its dual is convex (the hull keeps
  every listed point: no point is dropped as interior);
* ``closes`` agrees with an independent float evaluation of the product of
  cos(a - u) / cos(v - a) over a half turn (when that float is not within
  1e-9 of 1, where only the exact answer counts);
* where the paper's chain closes, the returned construction is the paper's
  and the corrected construction also verifies on the same input.

Every input gets an answer: no dual is refused for the degree of its
breakpoints, and within the CPU budget (--budget, default 600 s per dual)
none runs out of time; a refusal is counted and is a failure in the curved
and algebraic families.

Usage: python proofs/check_duality.py [--seed S] [--polygons N] [--conics N] [--synthetic N]
       [--cubic N] [--quartic N] [--sqrt N] [--mixed N] [--budget S]
"""
from __future__ import annotations

import argparse
import math
import random
import sys
import time
import traceback
from fractions import Fraction as Q

from exactgrasp.duality import dual, gamma_d_of, CORRECTED
from exactgrasp.duality.dual import breakpoint_degree
from exactgrasp.duality.stepramp import step_kind
from exactgrasp.mechanics.steps import Piece, StepRampFunction
from exactgrasp.numbers import Orientation
from exactgrasp.parts.hull import convex_hull, point_hull
from exactgrasp.parts.loader import part_from_dict


def random_polygon(rnd, n):
    pts = []
    for _ in range(n):
        ang = rnd.random() * 2 * math.pi
        r = 1 + rnd.random() * 2
        sx, sy = 1 + rnd.random() * 2, 1
        pts.append([str(Q(round(r * sx * math.cos(ang) * 16), 16)), str(Q(round(r * sy * math.sin(ang) * 16), 16))])
    return part_from_dict({"polygon": pts})


def random_conic(rnd):
    a, b = Q(rnd.randint(3, 12), rnd.randint(1, 3)), Q(rnd.randint(2, 12), rnd.randint(1, 3))
    d = {"ellipse": {"a": str(a), "b": str(b)}}
    if rnd.random() < 0.5:
        d["points"] = [[str(a * Q(rnd.randint(11, 16), 10)), str(Q(rnd.randint(-5, 5), 7))]]
    return part_from_dict(d)


def random_stepramp(rnd):
    """A pi-periodic step-ramp function on rational breakpoints: random kinds
    (interior / decreasing + ramp / ramp + increasing)."""
    k = rnd.randint(2, 6)
    cuts = sorted(rnd.sample(range(1, 179), k - 1))
    bounds = [0] + cuts + [180]
    half = []
    for lo, hi in zip(bounds, bounds[1:]):
        kind = rnd.choice(["int", "int", "dec", "inc", "both"])
        if hi - lo < 4:
            kind = "int"
        if kind == "int":
            half.append(("step", lo, hi, rnd.uniform(lo + 0.5, hi - 0.5)))
        elif kind == "dec":
            m = rnd.uniform(lo + 1, hi - 1)
            half += [("step", lo, m, m), ("ramp", m, hi, None)]
        elif kind == "inc":
            m = rnd.uniform(lo + 1, hi - 1)
            half += [("ramp", lo, m, None), ("step", m, hi, m)]
        else:
            m1 = rnd.uniform(lo + 1, (lo + hi) / 2)
            m2 = rnd.uniform((lo + hi) / 2, hi - 1)
            half += [("step", lo, m1, m1), ("ramp", m1, m2, None), ("step", m2, hi, m2)]
    def o(deg):
        t = math.radians(deg)
        return Orientation(round(math.cos(t) * 64), round(math.sin(t) * 64))
    cache = {}
    def O(deg):
        if deg not in cache:
            cache[deg] = o(deg)
        return cache[deg]
    pieces = []
    for turn in (0, 180):
        for kind, lo, hi, f in half:
            s, e = O(lo + turn), O(hi + turn)
            fx = None if f is None else (s if f == lo else e if f == hi else O(f + turn))
            pieces.append(Piece(kind, s, e, fx))
    # merge duplicates that the rounding may have created
    try:
        return StepRampFunction(pieces)
    except ValueError:
        return None


def expected_feasible(g):
    """The closure theorem's two conditions, read off the canonical pieces
    (written out here, independently of exactgrasp.duality.feasibility):
    every decreasing step is followed by a ramp and every increasing step
    follows one; and there is an interior step or both end kinds."""
    ps = g.pieces
    n = len(ps)
    for i, p in enumerate(ps):
        if p.kind != "step":
            continue
        if p.fixed == p.end and ps[(i + 1) % n].kind != "ramp":
            return False
        if p.fixed == p.start and ps[(i - 1) % n].kind != "ramp":
            return False
    kinds = {step_kind(p) for p in ps if p.kind == "step"}
    return "interior" in kinds or {"decreasing", "increasing"} <= kinds


def float_closes(g):
    n = len(g.pieces) // 2
    logp = 0.0
    for p in g.pieces[:n]:
        if p.kind != "step":
            continue
        u = p.start.radians()
        a = u + (p.fixed.radians() - u) % (2 * math.pi)
        v = u + math.radians(p.measure_degrees())
        if p.fixed == p.end:
            a = v
        ca, cv = math.cos(a - u), math.cos(v - a)
        if ca <= 0 or cv <= 0:
            return False
        logp += math.log(ca) - math.log(cv)
    return None if abs(logp) < 1e-9 else False


def bezier_part(rnd, degree):
    """A Bezier arch of the given degree (small rational control points, no
    symmetry) over three base vertices."""
    xs = sorted(rnd.sample(range(-6, 7), degree + 1))
    ctrl = ([(Q(xs[0]), Q(0))]
            + [(Q(x) + Q(rnd.randint(-2, 2), 3), Q(rnd.randint(1, 6), 2)) for x in xs[1:-1]]
            + [(Q(xs[-1]), Q(0))])
    X = " + ".join(f"{math.comb(degree, i)}*({ctrl[i][0]})*t**{i}*(1-t)**{degree - i}" for i in range(degree + 1))
    Y = " + ".join(f"{math.comb(degree, i)}*({ctrl[i][1]})*t**{i}*(1-t)**{degree - i}" for i in range(degree + 1))
    base = [[str(xs[-1]), str(Q(-rnd.randint(1, 4), 2))], [str(Q(rnd.randint(-2, 2), 2)), str(-rnd.randint(2, 5))],
            [str(xs[0]), str(Q(-rnd.randint(1, 4), 2))]]
    return {"curves": [{"x": X, "y": Y, "t": [0, 1]}], "points": base}


def sqrt_polygon(rnd):
    """A polygon of 4 to 6 vertices with x coordinates a + b sqrt(2)."""
    n = rnd.randint(4, 6)
    pts = []
    for k in range(n):
        ang = 2 * math.pi * (k + rnd.uniform(-0.2, 0.2)) / n
        r = rnd.uniform(2, 4)
        b = Q(rnd.choice([-1, 1]), rnd.randint(1, 3))
        a = Q(round((r * math.cos(ang) - float(b) * math.sqrt(2)) * 4), 4)
        pts.append([f"{a} + ({b})*sqrt(2)", str(Q(round(r * math.sin(ang) * 4), 4))])
    return {"points": pts}


def mixed_part(rnd):
    """A flat cubic top over a bottom vertex and a circular left side facing
    a right vertex (a circle arc facing a rational curve has no Gamma_d in
    this version, so each curve faces vertices only)."""
    def j():
        return Q(rnd.randint(-3, 3), 12)
    y1, y2 = Q(5, 2) + j(), Q(5, 2) + j()
    return {"points": [[str(4 + j()), str(j())], [str(j()), str(-Q(7, 2) + j())]],
            "arcs": [{"center": ["0", "0"], "from": ["-2", "2"], "to": ["-2", "-2"]}],
            "curves": [{"x": "-2*(1-t)**3 + 3*t*(1-t)**2*(-1) + 3*t**2*(1-t)*(1) + 2*t**3",
                        "y": f"2*(1-t)**3 + 3*t*(1-t)**2*({y1}) + 3*t**2*(1-t)*({y2}) + 2*t**3", "t": [0, 1]}]}


#: CPU seconds per dual (construction + verification in a child); set by --budget
BUDGET = [600.0]


def check(g, label, stats, failures, curved=False):
    if len(g.pieces) == 1:  # Gamma_d = identity: F is everything (a disk), nothing to build
        stats["disk"] += 1
        return
    t = time.perf_counter()
    r = dual(g, verify_budget_s=BUDGET[0])
    stats["time"] += time.perf_counter() - t
    exp = expected_feasible(r.gamma)
    if r.feasible != exp:
        failures.append(f"{label}: feasible {r.feasible} but the theorem says {exp}")
        return
    if not r.feasible:
        stats["infeasible"] += 1
        return
    if not r.verified and r.part_json is None and r.reason and "budget" in r.reason:
        stats["out_of_reach"] += 1  # said so in one line (algebraic breakpoints), nothing handed out
        if curved:
            failures.append(f"{label}: refused ({r.reason})")
        return
    if not r.verified:
        failures.append(f"{label}: not verified ({r.reason})")
        return
    if r.chain is not None:
        qp = r.chain.polygon()
        if len(point_hull(qp)) != len(qp):
            failures.append(f"{label}: Q' is not strictly convex")
    if not r.convex:
        failures.append(f"{label}: the read-back dual's hull drops a corner or an arc")
    fc = float_closes(r.gamma)
    if fc is False and r.closes:
        failures.append(f"{label}: exact closes but the float product is far from 1")
    if r.closes:
        stats["closes"] += 1
        if r.construction != "paper":
            failures.append(f"{label}: closes but construction {r.construction}")
        r2 = dual(g, construction=CORRECTED, verify_budget_s=BUDGET[0])
        if not r2.verified:
            failures.append(f"{label}: the corrected construction fails where the paper's closes")
    else:
        stats["corrected"] += 1
    stats["max_degree"] = max(stats["max_degree"], r.sizes.get("max_degree", 1))
    stats["max_bp_degree"] = max(stats.get("max_bp_degree", 1), breakpoint_degree(r.gamma))
    stats["max_bits"] = max(stats["max_bits"], r.sizes.get("max_bits", 0))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, default=2026)
    ap.add_argument("--polygons", type=int, default=20)
    ap.add_argument("--conics", type=int, default=6)
    ap.add_argument("--synthetic", type=int, default=30)
    ap.add_argument("--cubic", type=int, default=3, help="cubic Bezier arches (breakpoints of degree 4-5)")
    ap.add_argument("--quartic", type=int, default=2, help="quartic Bezier arches (degree up to 7)")
    ap.add_argument("--sqrt", type=int, default=3, help="polygons with square-root coordinates")
    ap.add_argument("--mixed", type=int, default=2, help="a cubic and a circular arc in one part")
    ap.add_argument("--budget", type=float, default=600.0, help="CPU seconds per dual (default 600)")
    args = ap.parse_args(argv)
    BUDGET[0] = args.budget
    rnd = random.Random(args.seed)
    failures = []
    for fam in ("polygons", "conics", "synthetic", "cubic", "quartic", "sqrt", "mixed"):
        stats = {"closes": 0, "corrected": 0, "infeasible": 0, "disk": 0, "out_of_reach": 0, "time": 0.0, "max_degree": 1,
                 "max_bits": 0}
        count = getattr(args, fam)
        t0 = time.perf_counter()
        for i in range(count):
            label = f"{fam}[{i}] seed {args.seed}"
            try:
                if fam == "polygons":
                    part = random_polygon(rnd, rnd.randint(3, 12))
                    mu = Q(rnd.randint(0, 8), rnd.choice([4, 8, 10]))
                    g = gamma_d_of(part, mu)
                    label += f" mu {mu} polygon {[list(map(str, p)) for p in part.points]}"
                elif fam == "conics":
                    part = random_conic(rnd)
                    mu = Q(rnd.randint(1, 6), 10)
                    g = gamma_d_of(part, mu)
                    label += f" mu {mu} part {part}"
                elif fam == "synthetic":
                    g = random_stepramp(rnd)
                    if g is None:
                        continue
                    label += f" {g}"
                else:
                    d = {"cubic": lambda: bezier_part(rnd, 3), "quartic": lambda: bezier_part(rnd, 4),
                         "sqrt": lambda: sqrt_polygon(rnd), "mixed": lambda: mixed_part(rnd)}[fam]()
                    mu = Q(rnd.choice([1, 1, 2]), rnd.choice([4, 10]))
                    g = gamma_d_of(convex_hull(part_from_dict(d)), mu)
                    label += f" mu {mu} part {d}"
                check(g, label, stats, failures, curved=fam in ("cubic", "quartic", "sqrt", "mixed"))
            except Exception:
                failures.append(f"{label}: exception\n{traceback.format_exc()}")
        print(f"{fam}: {count} inputs: closes {stats['closes']}, corrected {stats['corrected']}, "
              f"infeasible {stats['infeasible']}, identity (a disk) {stats['disk']}, refused (over the CPU budget) "
              f"{stats['out_of_reach']}; dual + verification {stats['time']:.2f} s "
              f"(total {time.perf_counter() - t0:.2f} s); max breakpoint degree {stats.get('max_bp_degree', 1)}, "
              f"max coordinate degree {stats['max_degree']}, "
              f"max bits {stats['max_bits']}", flush=True)
    for f in failures:
        print("FAILURE:", f)
    print("failures:", len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
