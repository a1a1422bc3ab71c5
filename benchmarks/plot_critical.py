#!/usr/bin/env python3
"""Plot mu1, mu* (deterministic and wedge reading, exact) and mu2 against
the aspect ratio a/b for a x b rectangles and ellipses, and the same values
for the paper's parts (docs/critical.md), from the library's exact values;
writes docs/critical-aspect.png.  The ellipse's wedge mu* is only
bracketed (curved part): drawn as a bar.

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


def _wedge(hull):
    """(value, lo, hi) of the wedge reading's mu*: exact for polygons, a bracket otherwise."""
    r = exact_critical_friction(hull, "nondeterministic", "wedge")
    if r.mu_star is not None:
        v = _f(r.mu_star)
        return v, v, v
    lo, hi = (_f(x) for x in r.bracket)
    return float("nan"), lo, hi


def main(out="docs/critical-aspect.png"):
    from exactgrasp.parts.builtin import load_builtin
    ratios = [Fraction(k, 10) for k in range(11, 41, 3)]
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.4))
    for ax, fam in zip(axes, ("rectangle", "ellipse")):
        rows = []
        for r in ratios:
            spec = ({"polygon": [[0, 0], [str(r), 0], [str(r), 1], [0, 1]]} if fam == "rectangle"
                    else {"ellipse": {"a": str(r), "b": 1}})
            hull = convex_hull(loads_part(json.dumps(dict(spec, name=fam))))
            b = theorem3_bounds(hull)
            ms = exact_critical_friction(hull, ladder=()).mu_star
            wv, wlo, whi = _wedge(hull) if fam == "rectangle" else (float("nan"),) * 3
            rows.append((float(r), _f(b.mu1), _f(ms), _f(b.mu2), wv))
            print(fam, r, "mu1", b.mu1, "mu*", ms, "mu* wedge", wv, "mu2", b.mu2)
        xs = [row[0] for row in rows]
        ax.plot(xs, [row[1] for row in rows], "o-", label="mu1 (Theorem 3)")
        ax.plot(xs, [row[2] for row in rows], "s-", label="mu* deterministic (exact)")
        ax.plot(xs, [row[3] for row in rows], "^-", label="mu2 (Theorem 3)")
        if fam == "rectangle":
            ax.plot(xs, [row[4] for row in rows], "D-", label="mu* wedge reading (exact)")
        ax.set_title(f"a x 1 {fam}" + ("" if fam == "rectangle" else " (wedge mu*: curved, not exact)"))
        ax.set_xlabel("aspect ratio a")
        ax.set_ylabel("mu")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    ax = axes[2]
    names = ["rectangle-2x1", "square", "triangle", "ellipse-3x2", "pie-40"]
    for i, name in enumerate(names):
        hull = convex_hull(load_builtin(name))
        b = theorem3_bounds(hull)
        det = exact_critical_friction(hull, ladder=()).mu_star
        wv, wlo, whi = _wedge(hull)
        print(name, "mu1", b.mu1, "mu* det", det, "mu* wedge", wv, (wlo, whi), "mu2", b.mu2)
        ax.plot([i], [_f(b.mu1)], "o", color="C0", label="mu1" if i == 0 else None)
        ax.plot([i], [_f(det)], "s", color="C1", label="mu* deterministic" if i == 0 else None)
        ax.plot([i], [_f(b.mu2)], "^", color="C2", label="mu2" if i == 0 else None)
        if wv == wv:
            ax.plot([i], [wv], "D", color="C3", label="mu* wedge (exact)" if i == 0 else None)
        else:
            ax.plot([i, i], [wlo, whi], "-", color="C3", lw=4, alpha=0.5,
                    label="mu* wedge (bracket)" if name == "ellipse-3x2" else None)
    ax.set_xticks(range(len(names)))
    ax.set_xticklabels(names, rotation=20, fontsize=8)
    ax.set_ylim(0, 2.5)
    ax.set_title("the paper's parts (mu2 > 2.5 off the chart)")
    ax.set_ylabel("mu")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main(*sys.argv[1:])
