#!/usr/bin/env python3
"""Generate notebooks/03-duality.ipynb (saved without outputs).

Usage: ``python notebooks/make_03.py`` (writes next to this script).  Edit the
cells here, not in the notebook, and re-run.
"""
from __future__ import annotations

from pathlib import Path

import nbformat
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

CELLS = []


def md(text):
    CELLS.append(new_markdown_cell(text.strip("\n")))


def code(text):
    CELLS.append(new_code_cell(text.strip("\n")))


# ---------------------------------------------------------------- intro
md(r"""
# 03 — Friction and curvature: the duality (Figures 1, 6, 8)

Rao & Goldberg, *Friction and Part Curvature in Parallel-Jaw Grasping* (1994), **section 3.1**,
Theorem 2: *every part under deterministic Coulomb friction has the grasp function of some
curved (generalized-polygonal, GP) part under zero friction*. The proof is a construction: rotate
each ramp of the step-ramp function $\Gamma_d$ into a step about its midpoint, build one
parallelogram per step (Figure 7), take the outer edges as a polygon $Q'$, and turn the edges that
came from ramps into circular arcs about the common centre $O$.

`exactgrasp.duality` runs that construction in exact arithmetic and **verifies** every dual it
returns: the dual part file is read back by the ordinary loader and its zero-friction grasp
function, computed by the general machinery, is compared with the input exactly. The page
`docs/duality.md` states what the construction needs and proves the **closure theorem**:

* the paper's chain of parallelograms closes after half a turn iff
  $\prod_{\text{steps}} \cos(a-u)/\cos(v-a) = 1$ (Proposition 1) — the paper checks only the angle sum;
* a zero-friction part with grasp function $\Gamma$ exists iff (local) every decreasing step is
  followed by a ramp and every increasing step follows a ramp, and (global) $\Gamma$ has an
  interior step, or both a decreasing and an increasing one. Where it exists, a corrected
  construction ("projection-chain") builds it even when the paper's chain does not close.

Sections: **(1)** Figure 8, the $3\times 2$ ellipse at $\mu = 1/4$; **(2)** Figure 1, one part at
$\mu = 0.1$ and $\mu = 0.5$; **(3)** Figure 6, quadrilateral $A \to$ symmetral $B \to$ dual;
**(4)** the closure result, including a real part with no zero-friction dual.

All assertions compare exact objects (`==`); degrees and plots are display only. Angles are jaw
orientations as in `docs/conventions.md`.
""")

code(r"""
import io
import time
from fractions import Fraction as Q

from IPython.display import Image, display

from exactgrasp import convex_hull, grasp_function
from exactgrasp.parts.builtin import load_builtin
from exactgrasp.parts.loader import loads_part, part_from_dict
from exactgrasp.duality import (CORRECTED, PAPER, canonical, dual, feasibility, gamma_d_of, paper_closes,
                                symmetral)
from exactgrasp.duality.closure import paper_closure_product
from exactgrasp.duality.plot import plot_dual
from exactgrasp import plotting


def show_dual(result, part=None, title=None):
    buf = io.BytesIO()
    plot_dual(result, buf, format="png", part_hull=None if part is None else convex_hull(part), title=title)
    display(Image(buf.getvalue()))


def show_part(part, title=None):
    buf = io.BytesIO()
    plotting.plot_part(convex_hull(part), buf, title=title, format="png")
    display(Image(buf.getvalue()))


def kind(p):
    if p.kind == "ramp":
        return "ramp"
    return "increasing step" if p.fixed == p.start else "decreasing step" if p.fixed == p.end else "interior step"


def table(g, name):
    print(f"{name}: {len(g.steps())} steps, {len(g.ramps())} ramps")
    for p in g.pieces:
        s = p.start.degrees()
        val = f"-> {p.fixed.degrees():8.3f}" if p.kind == "step" else ""
        print(f"  [{s:8.3f}, {s + p.measure_degrees():8.3f}) {kind(p):16} {val}")


def summary(r):
    print(f"feasible {r.feasible}  verified {r.verified}  paper's chain closes {r.closes}  "
          f"construction {r.construction}")
    print("sizes", r.sizes)


def check(r, gd):
    # the dual's zero-friction grasp function, recomputed here from its part file, is Gamma_d exactly
    assert r.feasible and r.verified
    spec = loads_part(r.to_part_file_json())
    assert r.gamma == canonical(gd)
    assert grasp_function(spec) == r.gamma == r.gamma_dual
    return spec
""")

# ---------------------------------------------------------------- Figure 8
md(r"""
## (1) Figure 8: the $3\times 2$ ellipse at $\mu = 1/4$

$\Gamma_d$ (path reading, the default) has an increasing and a decreasing step of equal length per
half turn, so the product condition holds and the **paper's** chain closes: the dual is a GP part with
8 rational vertices and 4 arcs about $O$.
""")

code(r"""
t0 = time.perf_counter()
ell = load_builtin("ellipse-3x2")
gd8 = gamma_d_of(ell, "1/4")
table(gd8, "Gamma_d of the 3 x 2 ellipse at mu = 1/4")
r8 = dual(gd8, name="ellipse-dual")
summary(r8)
spec8 = check(r8, gd8)
assert grasp_function(spec8) == gd8                     # exact equality with Gamma_d itself
assert r8.closes and r8.construction == PAPER
assert all(a.center == (0, 0) for a in spec8.arcs)
print("dual part file:", r8.to_part_file_json()[:400], "...")
show_dual(r8, ell, title="Figure 8: ellipse 3 x 2 at \u03bc = 1/4 and its zero-friction dual")
print(f"cell time {time.perf_counter() - t0:.2f} s")
""")

# ---------------------------------------------------------------- Figure 1
md(r"""
## (2) Figure 1: one part, two frictions, two duals

The paper's Figure 1 shows a part at $\mu = 0.1$ dual to one GP part and at $\mu = 0.5$ dual to
another. The ellipse cannot serve at $\mu = 0.5$: above its threshold $5/12$ every orientation is
frictional and $\Gamma_d$ is the identity (a single full ramp, which no part realises: `dual` refuses it).
We use the quadrilateral of the tests, $(0,0), (5,0), (4,3), (1,2)$.
""")

code(r"""
t0 = time.perf_counter()
A = part_from_dict({"name": "A", "polygon": [[0, 0], [5, 0], [4, 3], [1, 2]]})
print("the ellipse at mu = 1/2: Gamma_d has", len(gamma_d_of(ell, "1/2").pieces), "piece (the identity)")
assert len(gamma_d_of(ell, "1/2").pieces) == 1
fig1 = {}
for mu in (Q(1, 10), Q(1, 2)):
    gd = gamma_d_of(A, mu)
    table(gd, f"Gamma_d of A at mu = {mu}")
    r = dual(gd, name=f"A-dual-mu-{mu}".replace("/", "_"))
    summary(r)
    check(r, gd)
    fig1[mu] = (gd, r)
    show_dual(r, A, title=f"Figure 1: quadrilateral A at \u03bc = {mu} and its zero-friction dual")
# two different frictions, two different grasp maps, two different duals
assert fig1[Q(1, 10)][0] != fig1[Q(1, 2)][0]
print(f"cell time {time.perf_counter() - t0:.2f} s")
""")

# ---------------------------------------------------------------- Figure 6
md(r"""
## (3) Figure 6: $A \to B \to C \to D$

$B = (A - A)/2$, the central symmetral, is a centrally symmetric octagon with the **same width
function**, hence the same zero-friction grasp function. $C$ is the polygon $Q'$ (ramps rotated
into steps) and $D$ the GP part with arcs about $O$; $D$'s zero-friction grasp function is $A$'s
$\Gamma_d$ — and $B$'s too, as the paper says ("of A (or B)"): a configuration is frictional iff
$|d'| < \mu\, d$ (`docs/conventions.md`, section 2), which depends on the width function only, so
$A$ and $B$ have the same $\mathcal F$ and the same $\Gamma_d$ (asserted below).
""")

code(r"""
t0 = time.perf_counter()
MU6 = Q(1, 4)
B = symmetral(A)
print("B:", [tuple(str(c) for c in p) for p in B.points])
assert len(B.points) == 8 and all((-x, -y) in set(B.points) for x, y in B.points)
assert grasp_function(A) == grasp_function(B)           # same grasp function, exactly
show_part(B, title="B = (A - A)/2")
gA = gamma_d_of(A, MU6)
assert gA == gamma_d_of(B, MU6)                        # same friction map, exactly
print(f"Gamma_d(A) == Gamma_d(B) at mu = {MU6}: True")
r6 = dual(gA, name="A-dual")
summary(r6)
check(r6, gA)
show_dual(r6, A, title=f"Figure 6: A, C = Q', D = Q at \u03bc = {MU6}")
print(f"cell time {time.perf_counter() - t0:.2f} s")
""")

md(r"""
### Figure 6's first step on a GP part

The symmetral of a part made of straight edges and circular arcs is again a GP part: each pair of
features facing each other across the part (vertex or arc above, vertex or arc below) gives one
vertex or arc of $B$, with end-points that are averages of $A$'s (`docs/duality.md`). A half disk
with one corner cut off: $B$ is centrally symmetric, has $A$'s grasp function exactly, and the dual
of that function (zero friction: $\Gamma_d = \Gamma$) realises it once more.
""")

code(r"""
t0 = time.perf_counter()
from exactgrasp.duality.plot import plot_symmetral
from exactgrasp.duality.symmetral import is_centrally_symmetric
A6 = part_from_dict({"name": "cut half disk", "points": [[1, 0], [-1, 0], ["1/2", "-1/2"]], "arcs": [
    {"center": [0, 0], "from": [1, 0], "to": [0, 1]}, {"center": [0, 0], "from": [0, 1], "to": [-1, 0]}]})
B6 = symmetral(A6)
print("B:", len(B6.points), "points,", len(B6.arcs), "arcs:",
      sorted({(str(a.center), str(a.r2)) for a in B6.arcs}))
g6 = grasp_function(A6)
assert grasp_function(B6) == g6 and is_centrally_symmetric(B6)
buf = io.BytesIO()
plot_symmetral(convex_hull(A6), convex_hull(B6), g6, buf, format="png", title="A (GP) and B = (A - A)/2")
display(Image(buf.getvalue()))
r6gp = dual(g6, name="D")
summary(r6gp)
check(r6gp, g6)
print(f"cell time {time.perf_counter() - t0:.2f} s")
""")

# ---------------------------------------------------------------- closure
md(r"""
## (4) The closure result

**The paper's chain.** With $P = \prod_{\text{steps}} (u\cdot a)/(v\cdot a)$,
$G = \prod_{\text{ramps}} |u|^2/|v|^2$ and $\lambda$ the factor with
$\mathrm{dir}(u_0+\pi) = -\lambda\,\mathrm{dir}(u_0)$, the chain closes iff $(P\lambda)^2 G = 1$,
decided exactly by `paper_closes`. On the built-in triangle at $\mu = 1/4$ it holds and `dual`
uses the paper's construction; on the quadrilateral $A$ it fails: forcing the paper's construction
gives no verified part, and the corrected construction closes exactly.
""")

code(r"""
t0 = time.perf_counter()
tri = load_builtin("triangle")
for name, part in (("triangle", tri), ("quadrilateral A", A)):
    gd = gamma_d_of(part, MU6)
    P, G, lam = paper_closure_product(canonical(gd))
    val = (float(P) * float(lam)) ** 2 * float(G)        # display only; the decision is paper_closes
    closes = paper_closes(canonical(gd))
    print(f"{name}: (P lam)^2 G ~ {val:.12g}; paper's chain closes: {closes}")
    r = dual(gd)
    summary(r)
    check(r, gd)
    assert r.closes == closes and r.construction == (PAPER if closes else CORRECTED)
    if closes:
        assert dual(gd, construction=CORRECTED).verified   # the corrected one works here too
        show_dual(r, part, title=f"{name} at \u03bc = {MU6}: the paper's chain closes")
    else:
        forced = dual(gd, construction=PAPER)
        print("  forcing the paper's construction: verified", forced.verified, "--", forced.reason)
        assert not forced.verified
        show_dual(r, part, title=f"{name} at \u03bc = {MU6}: corrected construction")
print(f"cell time {time.perf_counter() - t0:.2f} s")
""")

md(r"""
**No dual at all.** In the path reading, $\Gamma_d$ of the quadrilateral
$(-45/16, 21/8), (59/8, -13/16), (-23/8, -5/4), (11/4, -17/8)$ at $\mu = 7/4$ has only
**increasing** steps, so the global condition fails: no zero-friction part, curved or not, has this
grasp function, and Theorem 2 fails for this part (`docs/duality.md`, "What this says about Theorem 2").
""")

code(r"""
t0 = time.perf_counter()
X = part_from_dict({"name": "X", "polygon": [["-45/16", "21/8"], ["59/8", "-13/16"], ["-23/8", "-5/4"],
                                              ["11/4", "-17/8"]]})
gdx = gamma_d_of(X, "7/4")
table(gdx, "Gamma_d of X at mu = 7/4")
assert all(p.fixed == p.start for p in gdx.steps())      # every step is increasing
ok, why = feasibility(canonical(gdx))
rx = dual(gdx)
print("feasible:", rx.feasible)
print("reason:", rx.reason)
assert not ok and not rx.feasible and not rx.verified and rx.part_json is None
assert rx.reason == why and "left end" in why
print(f"cell time {time.perf_counter() - t0:.2f} s")
""")

md(r"""
## Summary

* Figure 8: the ellipse's dual is the paper's GP part (8 rational vertices, 4 arcs), verified exactly.
* Figure 1: one part at $\mu = 0.1$ and $0.5$ has two different duals, both verified.
* Figure 6: $A$ and its symmetral $B$ share their grasp function exactly; $D$ realises $A$'s $\Gamma_d$;
  the same for a GP part (its symmetral is a GP part) at zero friction.
* Closure: the paper's chain closes iff the product condition holds (triangle: yes; $A$: no, corrected
  construction); a dual exists iff the local and global conditions hold, and the quadrilateral above
  at $\mu = 7/4$ has none.

On random parts: `python proofs/check_duality.py`.
""")


def main():
    nb = new_notebook(cells=CELLS, metadata={
        "kernelspec": {"display_name": "Python 3", "language": "python", "name": "python3"},
        "language_info": {"name": "python"},
    })
    out = Path(__file__).resolve().parent / "03-duality.ipynb"
    nbformat.write(nb, out)
    print(f"wrote {out} ({len(CELLS)} cells)")


if __name__ == "__main__":
    main()
