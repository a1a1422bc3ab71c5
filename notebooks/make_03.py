#!/usr/bin/env python3
"""Generate notebooks/03-duality.ipynb (saved without outputs).

Usage: ``python notebooks/make_03.py`` (writes next to this script).  Edit the
cells here, not in the notebook, and re-run.
"""
from __future__ import annotations

from pathlib import Path

import sys

sys.path.insert(0, str(Path(__file__).resolve().parent))
from nbcells import Cells  # noqa: E402  (notebooks/nbcells.py: shared by the generators)

CELLS = Cells()
md, code = CELLS.md, CELLS.code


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
  interior step, or both a decreasing and an increasing one. Where it exists, the corrected
  construction builds it even when the paper's chain does not close.

The corrected construction used by default is the **arc-chain** (`docs/duality.md`, "The arc-chain
construction"): at every breakpoint $w$ of $\Gamma$ the support point lies on the ray of $w$ at a
*rational* distance $t_w$; a ramp becomes an arc about $O$ of radius $t_u = t_v$, and a step gets
its stable edge between a corner and a circular arc centred on a point of its breakpoint's ray. The
distances only have to satisfy one ratio window per step and come back to $t_0$ after half a turn,
which is possible exactly when the closure theorem says so. For rational input directions every
coordinate has degree at most 2 and the bit sizes do not grow with the number of pieces. (The
earlier polygonal "projection-chain" is still available with `construction="projection-chain"`.)

Sections: **(1)** Figure 8, the $3\times 2$ ellipse at $\mu = 1/4$; **(2)** Figure 1, one part at
$\mu = 0.1$ and $\mu = 0.5$; **(3)** Figure 6, quadrilateral $A \to$ symmetral $B \to$ dual;
**(4)** the closure result, including a real part with no zero-friction dual; **(5)** the arc-chain
on an input where the paper's chain does not close: which arcs are centred where.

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
from exactgrasp.plotting.duality import plot_dual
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
from exactgrasp.plotting.duality import plot_symmetral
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
gives no verified part, and the corrected construction (the arc-chain) closes exactly.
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
        show_dual(r, part, title=f"{name} at \u03bc = {MU6}: corrected construction ({r.construction})")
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
## (5) The arc-chain where the paper's chain does not close

The convex hull $P$ of five random integer points (a quadrilateral) at $\mu = 1/10$: its $\Gamma_d$ has interior
steps and ramps, and the paper's chain does not close (the product condition fails exactly). The
default construction is then the arc-chain. In the second plot every **ramp** is an arc about $O$
(blue); every other arc (orange) is centred on a point of its **breakpoint's ray** (centre: small dot,
joined to $O$ along the ray), tangent there to the ray's normal; black dots are corners. The cell
after it checks exactly that each orange centre lies on the ray of a breakpoint of $\Gamma_d$ and
prints the rational support distances $t_w$ at the half turn's breakpoints.

The same is shown for the purely synthetic $\Gamma$ with steps $[0^\circ, 90^\circ) \to 20^\circ$ and
$[90^\circ, 180^\circ) \to 150^\circ$ (and their turns by $\pi$), read from the JSON form that
`grasp --json` writes: no ramps, so no arc about $O$ at all.
""")

code(r"""
import math
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from exactgrasp.numbers import Orientation
from exactgrasp.duality import from_pieces_json


def show_boundary(r, title):
    # display only: the dual's boundary, arcs coloured by their centre
    spec = r.part_spec
    outline, _, _, _ = plotting.part_outline(convex_hull(spec))
    fig, ax = plt.subplots(figsize=(6, 6))
    ax.plot([p[0] for p in outline] + [outline[0][0]], [p[1] for p in outline] + [outline[0][1]], "k:", lw=1)
    for a in spec.arcs:
        pts = a.sample_float(48)
        about_O = a.center == (0, 0)
        ax.plot([p[0] for p in pts], [p[1] for p in pts], "-", lw=3, color="C0" if about_O else "C1")
        if not about_O:
            cx, cy = float(a.center[0]), float(a.center[1])
            reach = math.hypot(cx, cy) + math.sqrt(float(a.r2))    # out to the arc, along the ray
            s = reach / math.hypot(cx, cy)
            ax.plot([0, cx * s], [0, cy * s], "-", lw=0.6, color="C1", alpha=0.6)
            ax.plot([cx], [cy], "o", ms=3, color="C1")
    ax.plot([float(x) for x, _ in spec.points], [float(y) for _, y in spec.points], "k.", ms=6)
    ax.plot([0], [0], "r+", ms=12)
    ax.annotate("O", (0, 0), textcoords="offset points", xytext=(4, 4), color="r")
    ax.plot([], [], "-", lw=3, color="C0", label="arc about O (a ramp)")
    ax.plot([], [], "-", lw=3, color="C1", label="arc about a point of a breakpoint ray")
    ax.plot([], [], "k.", ms=6, label="corner")
    ax.legend(loc="lower left", fontsize=8)
    ax.set_aspect("equal")
    ax.set_title(title)
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    plt.close(fig)
    display(Image(buf.getvalue()))


t0 = time.perf_counter()
P5 = part_from_dict({"name": "P", "polygon": [[5, 8], [5, 5], [7, 9], [-3, -4], [7, 6]]})
gd5 = gamma_d_of(P5, Q(1, 10))
table(gd5, "Gamma_d of P at mu = 1/10")
r5 = dual(gd5, name="P-dual")
summary(r5)
check(r5, gd5)
assert not paper_closes(canonical(gd5)) and not r5.closes and r5.construction == CORRECTED == "arc-chain"
assert not dual(gd5, construction=PAPER).verified        # the paper's chain, as written, gives nothing
show_dual(r5, P5, title="P at \u03bc = 1/10: the paper's chain does not close; the arc-chain dual")
show_boundary(r5, "arc-chain dual of P: arcs about O vs arcs about ray points")

# the synthetic steps-only input, in the grasp --json form (exact atan2 strings)
def ori(deg):
    t = math.radians(deg)
    return f"atan2({round(math.sin(t) * 2 ** 20)}, {round(math.cos(t) * 2 ** 20)})"

half = [("step", 0, 90, 20), ("step", 90, 180, 150)]
pieces = [{"kind": k, "start": ori(a + turn), "end": ori(b + turn), "fixed": ori(f + turn)}
          for turn in (0, 180) for k, a, b, f in half]
gs = from_pieces_json({"pieces": pieces})
rs = dual(gs, name="steps-dual")
summary(rs)
assert rs.verified and not rs.closes and rs.construction == "arc-chain"
assert all(a.center != (0, 0) for a in rs.part_spec.arcs)   # no ramp, no arc about O
show_boundary(rs, "steps [0,90) -> 20, [90,180) -> 150: arc-chain dual")
print(f"cell time {time.perf_counter() - t0:.2f} s")
""")

code(r"""
for name, r in (("P at mu = 1/10", r5), ("steps-only", rs)):
    assert r.verified                                   # its own grasp function equals the input exactly
    print(name)
    print("  sizes:", r.sizes)
    # the rational support distances t_w at the half turn's breakpoints (last = first: closed)
    print("  distances t_w:", [str(t) for t in r.chain.distances])
    assert all(isinstance(t, (int, Q)) for t in r.chain.distances)
    assert r.chain.distances[-1] == r.chain.distances[0]
    rays = {p.start for p in r.gamma.pieces}
    off_O = [a for a in r.part_spec.arcs if a.center != (0, 0)]
    # every other arc's centre c lies on the ray of a breakpoint w: c = s (sin w, cos w), s > 0,
    # i.e. the orientation atan2(c_x, c_y) is a breakpoint (exact comparison of directions)
    assert all(Orientation(a.center[1], a.center[0]) in rays for a in off_O)
    print(f"  {len(r.part_spec.arcs) - len(off_O)} arcs about O ({len(r.gamma.ramps())} ramps), "
          f"{len(off_O)} arcs centred on breakpoint rays, {len(r.part_spec.points)} corners")
    assert len(r.part_spec.arcs) - len(off_O) == len(r.gamma.ramps())
""")

md(r"""
## The dual of a cubic Bezier cam under friction

A cam whose top is one cubic Bezier arc (control points $(-6, 0), (-16/3, 3), (-1, 3/2), (5, 0)$: no
symmetry) over three base vertices. At $\mu = 1/4$ its $\Gamma_d$ has breakpoints that are
**algebraic of degree 4** (the normal-line equation of a cubic meets the friction cone's edges in
quartic slopes); `dual` used to refuse such inputs. Now the arc-chain is built on the
breakpoint rays exactly as for polygons -- every support point is $t_w\,n(w)$ with $t_w$ rational and
$n(w)$ the input's own algebraic direction -- and the dual is verified from its written part file
(coordinates written as `root(...)` literals that the loader reads back). The construction and
verification run under a CPU budget; the time and the coordinate sizes are printed.
""")

code(r"""
cam = part_from_dict({"name": "cubic cam", "curves": [{
    "x": "-6*(1-t)**3 + 3*(-16/3)*t*(1-t)**2 + 3*(-1)*t**2*(1-t) + 5*t**3",
    "y": "3*3*t*(1-t)**2 + 3*(3/2)*t**2*(1-t)", "t": [0, 1]}],
    "points": [["5", "-1"], ["1", "-2"], ["-6", "-1"]]})
from exactgrasp.duality.dual import breakpoint_degree
g_cam = gamma_d_of(convex_hull(cam), "1/4")
print("breakpoint degree", breakpoint_degree(g_cam))
table(g_cam, "Gamma_d of the cam at mu = 1/4")
t0 = time.perf_counter()
r_cam = dual(g_cam, name="cam-dual")
print(f"dual + verification: {time.perf_counter() - t0:.1f} s wall, {r_cam.timings.get('cpu_s', 0):.1f} s CPU")
summary(r_cam)
spec_cam = check(r_cam, g_cam)
assert breakpoint_degree(g_cam) == 4 and r_cam.construction == CORRECTED and r_cam.convex
print("one coordinate of the dual:", r_cam.part_json["points"][0][0][:90], "...")
show_dual(r_cam, cam, title="cubic cam at mu = 1/4 and its verified zero-friction dual")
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
* The arc-chain: ramps become arcs about $O$, steps get arcs centred on their breakpoint rays; the
  support distances at the breakpoints are rational and the dual is verified exactly.
* A cubic Bezier cam under friction ($\mu = 1/4$, breakpoints of degree 4) has a verified dual too.

On random parts: `python proofs/check_duality.py`.
""")


def main():
    CELLS.write(Path(__file__).resolve().parent / "03-duality.ipynb")


if __name__ == "__main__":
    main()
