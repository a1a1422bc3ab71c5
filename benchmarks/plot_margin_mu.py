#!/usr/bin/env python3
"""The best certified margin of a plan against the friction coefficient mu,
from 0 up to the exact critical friction mu* (= mu_disk for deterministic
friction, docs/critical.md), for the paper's parts: the 3 x 2 ellipse, the
built-in triangle and the 2 x 1 rectangle (deterministic friction, path
reading).  At each rational mu: the default plan and the margin frontier of
the next two lengths (exactgrasp.planning.mu_range.margin_against_mu); the
margin is a certified rational lower bound for the printed plan.  Writes
docs/margin-vs-mu.png (and the numbers beside it, docs/margin-vs-mu.json) and
prints a table with the time of each point.

Usage: PYTHONPATH=. python benchmarks/plot_margin_mu.py [OUT.png] [--quick]"""
from __future__ import annotations

import json
import os
import sys
import time
from fractions import Fraction

from exactgrasp import convex_hull, grasp_function
from exactgrasp.mechanics.bounds import mu_disk
from exactgrasp.parts.builtin import resolve_part
from exactgrasp.planning.mu_range import margin_against_mu
from exactgrasp.plotting.planning import plot_margin_mu

PARTS = ("ellipse-3x2", "triangle", "rectangle-2x1")
#: fractions of mu* sampled (near mu* the plans grow long and the frontier slow)
FULL = tuple(Fraction(k, 20) for k in (1, 3, 5, 7, 9, 11, 13, 15, 17)) + (Fraction(9, 10),)
QUICK = (Fraction(1, 10), Fraction(1, 2), Fraction(4, 5))


def _exact(md):
    return Fraction(md) if not hasattr(md, "to_fraction") else Fraction(md.to_fraction())


def main(argv):
    quick = "--quick" in argv
    args = [a for a in argv if a != "--quick"]
    out = args[0] if args else "docs/margin-vs-mu.png"
    curves = {}
    t_all = time.perf_counter()
    for name in PARTS:
        hull = convex_hull(resolve_part(name))
        g = grasp_function(hull)
        md = mu_disk(hull)
        mdq = _exact(md)
        mus = [mdq * t for t in (QUICK if quick else FULL)]
        rows = margin_against_mu(hull, mus, gamma=g, extra=1 if quick else 2)
        curves[name] = (md, rows)
        print(f"{name}: mu* = mu_disk = {md}")
        print(f"  {'mu':>8} {'mu/mu*':>7} {'length':>6} {'shortest':>8} {'margin deg':>12} {'seconds':>8}")
        for r in rows:
            print(f"  {str(r.mu):>8} {float(r.mu / mdq):7.3f} {r.length:>6} {r.shortest:>8} "
                  f"{float(r.margin_lower_deg):12.6f} {r.seconds:8.2f}")
    plot_margin_mu(curves, out)
    with open(os.path.splitext(out)[0] + ".json", "w") as f:   # the numbers behind the plot
        json.dump({n: {"mu_star": str(md), "rows": [{"mu": str(r.mu), "length": r.length, "shortest": r.shortest,
                                                     "margin_lower_deg": str(r.margin_lower_deg),
                                                     "seconds": round(r.seconds, 2)} for r in rows]}
                   for n, (md, rows) in curves.items()}, f, indent=1)
    print(f"plot written to {out} ({time.perf_counter() - t_all:.1f} s in all)")


if __name__ == "__main__":
    main(sys.argv[1:])
