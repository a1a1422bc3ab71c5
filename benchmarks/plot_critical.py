#!/usr/bin/env python3
"""Plot mu1, mu* (deterministic, exact) and mu2 against the aspect ratio a/b
for a x b rectangles and ellipses (docs/critical.md), from the library's
exact values; writes docs/critical-aspect.png.

Usage: PYTHONPATH=. python benchmarks/plot_critical.py [OUT.png]"""
from __future__ import annotations

import json
import sys
from fractions import Fraction

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from exactgrasp.mechanics.bounds import theorem3_bounds  # noqa: E402
from exactgrasp.parts.hull import convex_hull  # noqa: E402
from exactgrasp.parts.loader import loads_part  # noqa: E402
from exactgrasp.planning.mustar import exact_critical_friction  # noqa: E402


def _f(v):
    try:
        return float(v)
    except (TypeError, ValueError, OverflowError):
        return float("nan")


def main(out="docs/critical-aspect.png"):
    ratios = [Fraction(k, 10) for k in range(11, 41, 3)]
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2))
    for ax, fam in zip(axes, ("rectangle", "ellipse")):
        rows = []
        for r in ratios:
            spec = ({"polygon": [[0, 0], [str(r), 0], [str(r), 1], [0, 1]]} if fam == "rectangle"
                    else {"ellipse": {"a": str(r), "b": 1}})
            hull = convex_hull(loads_part(json.dumps(dict(spec, name=fam))))
            b = theorem3_bounds(hull)
            ms = exact_critical_friction(hull, ladder=()).mu_star
            rows.append((float(r), _f(b.mu1), _f(ms), _f(b.mu2)))
            print(fam, r, "mu1", b.mu1, "mu*", ms, "mu2", b.mu2)
        xs = [x for x, *_ in rows]
        ax.plot(xs, [m for _, m, _, _ in rows], "o-", label="mu1 (Theorem 3)")
        ax.plot(xs, [m for _, _, m, _ in rows], "s-", label="mu* deterministic (exact)")
        ax.plot(xs, [m for *_, m in rows], "^-", label="mu2 (Theorem 3)")
        ax.set_title(f"a x 1 {fam}")
        ax.set_xlabel("aspect ratio a")
        ax.set_ylabel("mu")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main(*sys.argv[1:])
