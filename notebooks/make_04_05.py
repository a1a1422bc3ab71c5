#!/usr/bin/env python3
"""Generate notebooks/04-plans.ipynb and 05-nondeterministic.ipynb (saved without outputs).

Usage: ``python notebooks/make_04_05.py``.  Edit the cells here, not in the notebooks.
"""
from __future__ import annotations

from pathlib import Path

import nbformat
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook


def build(cells):
    return new_notebook(cells=cells, metadata={
        "kernelspec": {"display_name": "Python 3", "language": "python", "name": "python3"},
        "language_info": {"name": "python"}})


def md(cells, text):
    cells.append(new_markdown_cell(text.strip("\n")))


def code(cells, text):
    cells.append(new_code_cell(text.strip("\n")))


# ------------------------------------------------------------------ 04
A = []
md(A, r"""
# 04 — Sensorless plans (Figures 9 and 10)

Rao & Goldberg 1994, section 3.2. A *plan* is a list of gripper angles $\phi_1, \dots, \phi_k$; squeezing
at $\phi$ takes world orientation $\psi$ to $\phi + \Gamma(\psi - \phi)$. It *orients* the part when every
start (up to measure zero) ends at one orientation modulo the period of $\Gamma$ (docs/planning.md).
Every plan below is verified by pushing the whole circle of starts through the exact map.
""")
code(A, r"""
from fractions import Fraction
from exactgrasp import convex_hull, grasp_function, frictional_orientations, deterministic_map
from exactgrasp.parts.builtin import load_builtin
from exactgrasp.planning import plan, verify_plan
from exactgrasp.plotting.planning import plot_plan
from IPython.display import Image
""")
md(A, r"""
## Figure 9: the pie with half angle 20 degrees needs three squeezes
""")
code(A, r"""
pie = convex_hull(load_builtin("pie-40"))
r = plan(grasp_function(pie))
print(r.length, [f"{a.degrees():.3f}" for a in r.actions], [str(a) for a in r.actions])
print("final", r.final, f"{r.final.degrees():.4f} deg, modulo {r.period_deg} deg; verified", r.verified)
assert r.length == 3 and r.verified
plot_plan(pie, r, "fig9-pie-plan.png", title="pie, half angle 20 deg: 3 squeezes")
Image("fig9-pie-plan.png")
""")
md(A, r"""
## Figure 10: the 3 x 2 ellipse, zero friction and mu = 0.25

At zero friction one squeeze suffices. At $\mu = 1/4$ the paper reports three squeezes: that is what the
**literal** reading of $\Gamma_d$ gives (its map is not monotone, so the planner drops the hull argument of
Algorithms A/A' and searches exact states). The **path** reading needs four.
""")
code(A, r"""
ell = convex_hull(load_builtin("ellipse-3x2")); g = grasp_function(ell)
r0 = plan(g); assert r0.length == 1 and r0.verified
F = frictional_orientations(ell, Fraction(1, 4))
lit = plan(deterministic_map(g, F, "literal")); path = plan(deterministic_map(g, F, "path"))
for name, r in (("zero", r0), ("literal", lit), ("path", path)):
    print(f"{name:8s} length {r.length}  actions {[str(a) for a in r.actions]}  verified {r.verified}  ({r.algorithm})")
assert (lit.length, path.length) == (3, 4)
# a plan is an exact object: replay it independently
assert verify_plan(deterministic_map(g, F, "literal"), lit.actions).ok
plot_plan(ell, lit, "fig10-ellipse-plan.png", title="ellipse 3 x 2, mu = 1/4, literal reading: 3 squeezes")
Image("fig10-ellipse-plan.png")
""")
md(A, r"""
## Against brute force

On a small random polygon every sequence of gripper angles on a grid of rational directions is tried; none
shorter than the planner's plan orients the part, and the planner's length is proven optimal by the complete
exact-state search.
""")
code(A, r"""
import itertools, random
from exactgrasp import PartSpec, Orientation as O
from exactgrasp.planning.state import image, image_full
rng = random.Random(3)
h = convex_hull(PartSpec("r", points=tuple((rng.randint(-9, 9), rng.randint(-9, 9)) for _ in range(5))))
g = grasp_function(h); r = plan(g)
grid = [O(q, p) for q in range(-4, 5) for p in range(0, 5) if (q, p) != (0, 0)]
best = None
for L in range(1, r.length + 1):
    for seq in itertools.product(grid, repeat=L - 1):
        s = image_full(g)
        for phi in seq:
            s = image(s, g, phi)
        if s.is_points() and len(s.points) == 2:
            best = L; break
    if best: break
print("planner", r.length, "optimal:", r.optimal, "| grid brute force", best)
assert best is None or best >= r.length
""")

# ------------------------------------------------------------------ 05
B = []
md(B, r"""
# 05 — Non-deterministic friction: guaranteed plans, Theorem 3, and mu*

Rao & Goldberg 1994, section 3.3, Figures 11-13. Under non-deterministic friction a squeeze may leave the
part at any outcome the model allows; a *guaranteed* plan works whatever the adversary chooses. Two
readings: **wedge** (the part stops only where it can stay: in the closure of F on its way, or at
$\Gamma(\theta)$) and **interval** (the paper's words: anywhere between $\theta$ and $\Gamma(\theta)$ for
$\theta \in F$).
""")
code(B, r"""
from fractions import Fraction
from exactgrasp import convex_hull, grasp_function, frictional_orientations, NondeterministicMap, theorem3_bounds
from exactgrasp.parts.builtin import load_builtin
from exactgrasp.planning import plan, verify_plan, NondeterministicAction
from exactgrasp.planning.critical import critical_friction_plan
rect = convex_hull(load_builtin("rectangle-2x1")); g = grasp_function(rect)
b = theorem3_bounds(rect, g)
print("mu1 =", b.mu1, " mu2 =", b.mu2, " mu2 (paper's |c - b|) =", b.mu2_paper, " mu_disk =", b.mu_disk)
""")
md(B, r"""
## Figure 11: the rectangle at mu = 0.24 — decided under each reading
""")
code(B, r"""
F = frictional_orientations(rect, Fraction(6, 25))
for reading in ("wedge", "interval"):
    r = plan(NondeterministicMap(g, F, reading))
    print(reading, r.feasible, r.length, [str(a) for a in r.actions], r.reason)
w = plan(NondeterministicMap(g, F, "wedge")); assert w.feasible and w.length == 3 and w.verified
i = plan(NondeterministicMap(g, F, "interval")); assert not i.feasible and i.proven
""")
md(B, r"""
In the interval reading a start $\theta\in F$ just below a step end may stop anywhere between the fixed point
and $\theta$: these arcs cover each step, so after one squeeze every orientation is still possible:
""")
code(B, r"""
a = NondeterministicAction(NondeterministicMap(g, frictional_orientations(rect, Fraction(1, 100)), "interval"))
print(a.image_full()); assert a.image_full().full
""")
md(B, r"""
## Figure 12: the adversary's extremes Gamma_1 (max) and Gamma_2 (min)

The guaranteed planner moves the lower end of the arc of possible orientations by $\Gamma_2$ and the upper
end by $\Gamma_1$. The paper's proof uses $\Gamma_1$ alone for bottom-left box placements, which
under-estimates the image where $\Gamma_2 < \Gamma_1$ (docs/paper-claims.md).
""")
code(B, r"""
nm = NondeterministicMap(g, F, "wedge")
print("Gamma_1:", nm.upper); print("Gamma_2:", nm.lower)
v = verify_plan(nm, w.actions)
for j, s in enumerate(v.states, 1):
    print(f"after squeeze {j}: {s}")
""")
md(B, r"""
## Figure 13 and the gap (mu1, mu2): the critical friction mu*

A certified bracket: a verified plan at the lower end, no plan above the upper end (proven: F is the whole
circle).
""")
code(B, r"""
rows = []
for name in ("rectangle-2x1", "triangle"):
    h = convex_hull(load_builtin(name)); gg = grasp_function(h); bb = theorem3_bounds(h, gg)
    for reading in ("wedge", "interval"):
        c = critical_friction_plan(h, "nondeterministic", reading, tol=Fraction(1, 16), gamma=gg)
        rows.append((name, reading, c.lo, c.hi, bb.mu1, bb.mu2))
        print(f"{name:14s} {reading:8s} mu* in [{float(c.lo):.4f}, {float(c.hi):.4f}]   mu1 = {bb.mu1}, mu2 = {bb.mu2}")
assert all(lo == 0 for n, r, lo, hi, *_ in rows if r == "interval")
""")
code(B, r"""
from matplotlib.figure import Figure
from matplotlib.backends.backend_agg import FigureCanvasAgg
from IPython.display import Image
fig = Figure(figsize=(7, 2.6)); FigureCanvasAgg(fig); ax = fig.add_subplot(111)
for k, (name, reading, lo, hi, mu1, mu2) in enumerate(rows):
    ax.plot([float(lo), float(hi)], [k, k], lw=6, color="#d95f02" if reading == "wedge" else "#7570b3")
    ax.plot([float(lo)], [k], "k|", ms=14)
    if mu1 is not None: ax.plot([float(mu1)], [k], "g^", label="mu1" if k == 0 else None)
ax.set_yticks(range(len(rows))); ax.set_yticklabels([f"{n} ({r})" for n, r, *_ in rows], fontsize=8)
ax.set_xlabel("mu: bar = certified bracket of mu* (verified plan at its left end; none above its right end)")
ax.legend(); fig.tight_layout(); fig.savefig("mu-star.png", dpi=100)
Image("mu-star.png")
""")

if __name__ == "__main__":
    here = Path(__file__).resolve().parent
    nbformat.write(build(A), here / "04-plans.ipynb")
    nbformat.write(build(B), here / "05-nondeterministic.ipynb")
    print("wrote 04-plans.ipynb, 05-nondeterministic.ipynb")
