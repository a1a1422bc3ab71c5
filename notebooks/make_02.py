#!/usr/bin/env python3
"""Generate notebooks/02-friction.ipynb (saved without outputs).

Usage: ``python notebooks/make_02.py`` (writes next to this script).  Edit the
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
# 02 — Friction, exactly

This notebook follows Rao & Goldberg, *Friction and Part Curvature in Parallel-Jaw Grasping*
(1994), sections 2, 3.1 and 3.3:

* **(a)** the frictional orientations $\mathcal F$ and the deterministic grasp map $\Gamma_d$ of
  the ellipse $a = 3$, $b = 2$ at $\mu = 1/4$ (**Figure 8**), in both readings of the paper's
  definition, and exactly where the two readings differ;
* **(b)** the ellipse condition $|2\mu ab/(a^2-b^2)| < 1$ of Figure 8, derived symbolically, and
  the threshold $5/12$ for the $3\times 2$ ellipse, computed exactly;
* **(c)** the rectangle of **Figure 11** at $\mu = 0.24$: the non-deterministic map $\Gamma_n$
  through its single-valued bounds $\Gamma_1 = \max\Gamma_n$, $\Gamma_2 = \min\Gamma_n$
  (**Figure 12**), every fixed point undisturbed, $\mu_1 = 1/2$;
* **(d)** the claim of **Figure 13**: for polygons, the friction below which no fixed point is
  frictional equals $\tan\alpha_1$.

**Friction, as the library implements it** (`docs/conventions.md`, "Friction"). A contact
configuration is *frictional* when the open segment joining the two contacts lies strictly inside
both friction cones of half-angle $\alpha = \arctan\mu$ (equations (3), (4)). With parallel jaws
both cones are about the jaw normal, so with $d$ the jaw distance and $D = d'$ the horizontal
offset of the contacts, the configuration is frictional iff $|D| < \mu\, d$. $\mathcal F$, the set
of frictional orientations, is **open**. Lemma 1: it is a finite union of intervals, bounded by
solutions of systems (5)/(6), i.e. zeros of $bD - a\,d$ and $bD + a\,d$ for $\mu = a/b$.

The paper defines $\Gamma_d$ (proof of Theorem 1) as "$\Gamma_d(x) = x$ on $\mathcal F$, $\Gamma(x)$
elsewhere". The library offers that formula as the **"literal"** reading, and as its default the
**"path"** reading: the part turns from $\theta$ towards $\Gamma(\theta)$ and wedges where its
rotation first meets $\mathcal F$. Section (a) shows, exactly, where they part.

**What is exact and what is display.** Orientations are `Orientation`s, exact directions
$(x, y)$ printed as `atan2(y, x)`; their coordinates are integers or real algebraic numbers.
Every assertion below compares exact objects with `==`, `<` or exact membership. Degrees,
`diameter_float` and all plots are display only.
""")

code(r"""
import io
import json
import math
from fractions import Fraction as Q

import matplotlib.pyplot as plt
from IPython.display import Image, display

from exactgrasp import (convex_hull, grasp_function, frictional_orientations, deterministic_map,
                        NondeterministicMap, theorem3_bounds, PartSpec, Orientation)
from exactgrasp import plotting
from exactgrasp.parts.builtin import load_builtin
from exactgrasp.parts.loader import loads_part
from exactgrasp.mechanics import contact_events
from exactgrasp.mechanics.bounds import mu_disk, critical_friction, fixed_points_frictional
from exactgrasp.numbers.orientation import ccw_between

HAVE_FRICTION_PLOTS = hasattr(plotting, "plot_friction_map") and hasattr(plotting, "plot_friction_cones")
print("exactgrasp.plotting friction plots:", "present" if HAVE_FRICTION_PLOTS else "absent (own cells below)")
""")

code(r"""
def deg(o):
    return f"{o.degrees():9.4f}"


def f_table(F):
    # the arcs of F: exact end points and their display values in degrees
    if F.full:
        print(f"F = all of S^1 (mu = {F.mu})")
        return
    print(f"F at mu = {F.mu}: {len(F.intervals)} open arcs")
    for a, b in F.intervals:
        s = a.degrees()
        print(f"  ({s:9.4f}, {s + (b - a).degrees():9.4f}) deg    exact ({a}, {b})")


def map_table(f, name):
    print(f"{name}: {len(f.steps())} steps, {len(f.ramps())} ramps")
    for p in f.pieces:
        s = p.start.degrees()
        e = s + p.measure_degrees()
        val = f"-> {deg(p.fixed)}   exact [{p.start}, {p.end}) -> {p.fixed}" if p.kind == "step" else \
              f"   {'identity':>9}   exact [{p.start}, {p.end})"
        print(f"  {p.kind:4} [{s:9.4f}, {e:9.4f}) {val}")


def _show_png(draw):
    buf = io.BytesIO()
    draw(buf)
    display(Image(buf.getvalue()))


def _own_map(ax, f, label, color):
    # display-only fallback: steps horizontal at the fixed point, ramps on the diagonal
    first = True
    for p in f.pieces:
        s = p.start.degrees()
        e = s + p.measure_degrees()
        if p.kind == "ramp":
            ys = (s, e)
        else:
            y = p.fixed.degrees()
            y += 360.0 * round((0.5 * (s + e) - y) / 360.0)
            ys = (y, y)
        ax.plot((s, e), ys, color=color, linewidth=2, label=label if first else None)
        first = False


def show_map(hull, gamma, F, maps, title=None):
    # the library's Figure 8/11/12 style plot if present, else a small matplotlib drawing
    if HAVE_FRICTION_PLOTS:
        _show_png(lambda buf: plotting.plot_friction_map(hull, gamma, F, maps, buf, format="png", title=title))
        return
    fig, ax = plt.subplots(figsize=(6, 6))
    if not F.full:
        for a, b in F.intervals:
            s = a.degrees()
            e = s + (b - a).degrees()
            for off in (0.0, -360.0):
                ax.axvspan(s + off, e + off, color="tab:orange", alpha=0.15, linewidth=0)
    else:
        ax.axvspan(0, 360, color="tab:orange", alpha=0.15, linewidth=0)
    ax.plot([0, 360], [0, 360], ":", color="grey")
    for (label, f), color in zip(maps.items(), ("tab:blue", "tab:red", "tab:green")):
        _own_map(ax, f, label, color)
    ax.set_xlim(0, 360)
    ax.set_xlabel("initial orientation (deg)")
    ax.set_ylabel("final orientation (deg, unwrapped)")
    ax.set_title(title or "")
    ax.legend()
    plt.show()
""")

# ---------------------------------------------------------------- (a)
md(r"""
## (a) The ellipse of Figure 8 at $\mu = 1/4$

The built-in part `ellipse-3x2` is $(x/3)^2 + (y/2)^2 = 1$, made of four rational quarter arcs.
Its zero-friction $\Gamma$ has two steps, each collapsing a half turn onto the orientation with
the minor axis between the jaws ($0^\circ$ and $180^\circ$). $\alpha = \arctan(1/4) = 14.04^\circ$.

$\mathcal F$ is computed by exact elimination on each contact event (Lemma 2: only the $O(n)$
events are solved). The library also records, per arc event, how many zeros of $bD - a\,d$ and
of $bD + a\,d$ it found (`boundary_counts`); Lemma 1 bounds each by $2\kappa^2 + \kappa - 1$,
here $\kappa = 2$ (conic arcs), so $9$.
""")

code(r"""
MU = Q(1, 4)
ell = convex_hull(load_builtin("ellipse-3x2"))
g_ell = grasp_function(ell)
F_ell = frictional_orientations(ell, MU)
map_table(g_ell, "Gamma (zero friction)")
f_table(F_ell)
print("boundary_counts (kind, kappa, #roots bD-ad, #roots bD+ad):", F_ell.boundary_counts)
assert all(nm <= 2 * k * k + k - 1 and npl <= 2 * k * k + k - 1 for _, k, nm, npl in F_ell.boundary_counts)

# The end points are rational directions: tan = 2/9 and tan = 2 (the closed form of (b) gives
# u_- = 2/9, u_+ = 2), although they come out of an elimination.
expected = [(Orientation(9, -2), Orientation(9, 2)), (Orientation(1, 2), Orientation(-1, 2)),
            (Orientation(-9, 2), Orientation(-9, -2)), (Orientation(-1, -2), Orientation(1, -2))]
assert len(F_ell.intervals) == 4
assert all(any(a == c and b == d for a, b in F_ell.intervals) for c, d in expected)
# F is open: no end point is frictional; the fixed points 0 and pi are (d' = 0 there)
assert not any(F_ell.contains(x) for ab in F_ell.intervals for x in ab)
assert F_ell.contains(Orientation(1, 0)) and F_ell.contains(Orientation(-1, 0))
print("F = (-atan(2/9), atan(2/9)) + (atan 2, pi - atan 2) + the same shifted by pi, exactly")
""")

md(r"""
Figure 3, at two orientations: on the left the segment joining the contacts lies inside both
friction cones (frictional), on the right it does not. The verdict in each title comes from the
exact `F.contains`, not from the drawing.
""")

code(r"""
if HAVE_FRICTION_PLOTS:
    for theta in (Orientation(10, 1), Orientation(5, 4)):   # 5.71 deg (in F) and 38.66 deg (not in F)
        print(f"theta = {theta} ({theta.degrees():.2f} deg): frictional = {F_ell.contains(theta)}")
        _show_png(lambda buf: plotting.plot_friction_cones(ell, theta, MU, buf, format="png", F=F_ell))
else:
    print("plot_friction_cones is not available; F.contains(5.71 deg) =", F_ell.contains(Orientation(10, 1)),
          ", F.contains(38.66 deg) =", F_ell.contains(Orientation(5, 4)))
assert F_ell.contains(Orientation(10, 1)) and not F_ell.contains(Orientation(5, 4))
""")

md(r"""
### $\Gamma_d$ in both readings

* **path** (the default): a start in $\mathcal F$ stays; a start outside turns towards
  $\Gamma(\theta)$ and wedges at the first point of $\overline{\mathcal F}$ on its way (or reaches
  $\Gamma(\theta)$).
* **literal**: the paper's formula, $\Gamma_d = \mathrm{id}$ on $\mathcal F$ and $\Gamma$
  elsewhere.

Both are identity ramps on the arcs of $\mathcal F$ (left-closed, right-open like every piece).
""")

code(r"""
gd_path = deterministic_map(g_ell, F_ell)               # reading "path" is the default
gd_lit = deterministic_map(g_ell, F_ell, "literal")
assert gd_path == deterministic_map(g_ell, F_ell, "path")
map_table(gd_path, "Gamma_d, path reading")
print()
map_table(gd_lit, "Gamma_d, literal reading")
show_map(ell, g_ell, F_ell, {"\u0393_d (path)": gd_path}, title="ellipse 3 x 2, \u03bc = 1/4: \u0393_d, path reading")
show_map(ell, g_ell, F_ell, {"\u0393_d (literal)": gd_lit}, title="ellipse 3 x 2, \u03bc = 1/4: \u0393_d, literal reading")
""")

md(r"""
### Exactly where the two readings differ

Take the common refinement of the two maps' pieces: on each cell both maps are a single step or a
single ramp, so "they differ on the cell" is one exact comparison. The cells where they differ,
merged, are **exactly the non-frictional gaps** $[b_i, a_{i+1})$ between consecutive arcs
$(a_i, b_i)$ of $\mathcal F$: closed at the right end $b_i$ of an arc, open at the next left
end $a_{i+1}$. On each gap $\Gamma$ is constant, equal to a fixed point $c$ of a step of $\Gamma$,
and

* the **literal** map sends the whole gap to $c$ — which lies **inside a frictional ramp**
  ($c \in \mathcal F$): to get there, the part would have to turn through the frictional arc
  around $c$ first;
* the **path** map sends it to the **boundary point of $\mathcal F$** it meets first:
  $b_i$ when the part turns clockwise (the gap lies above $c$), $a_{i+1}$ when it turns
  counter-clockwise.

Elsewhere — on $\mathcal F$ and at each left end $a_i$ — both are the identity.
""")

code(r"""
def breakpoints(*fs):
    pts = []
    for f in fs:
        for p in f.pieces:
            if not any(p.start == q for q in pts):
                pts.append(p.start)
    return sorted(pts)


def differ_cells(f1, f2):
    # merged cells [u, v) of the common refinement on which f1 and f2 differ (exact)
    pts = breakpoints(f1, f2)
    cells = []
    for u, v in zip(pts, pts[1:] + pts[:1]):
        p1, p2 = f1.piece_at(u), f2.piece_at(u)
        differ = p1.kind != p2.kind or (p1.kind == "step" and not p1.fixed == p2.fixed)
        if differ:
            if cells and cells[-1][1] == u:
                cells[-1] = (cells[-1][0], v)
            else:
                cells.append((u, v))
    if len(cells) > 1 and cells[-1][1] == cells[0][0]:
        cells[0] = (cells.pop()[0], cells[0][1])
    return cells


cells = differ_cells(gd_path, gd_lit)
arcs = list(F_ell.intervals)
gaps = [(arcs[i][1], arcs[(i + 1) % len(arcs)][0]) for i in range(len(arcs))]     # [b_i, a_{i+1})
print("cells where path and literal differ:")
for u, v in cells:
    print(f"  [{deg(u)}, {u.degrees() + (v - u).degrees():9.4f}) deg   exact [{u}, {v})")
assert len(cells) == len(gaps) and all(any(u == b and v == a for u, v in cells) for b, a in gaps)
print("== the non-frictional gaps [b_i, a_{i+1}) of F, exactly")

for (b, a) in gaps:
    c = g_ell(b)                                    # Gamma is constant on the gap ...
    assert g_ell.piece_at(b) is g_ell.piece_at(b + (a - b).halved())
    lit, path = gd_lit(b), gd_path(b)
    assert lit == c and F_ell.contains(c)           # literal: Gamma's fixed point, inside a frictional ramp
    assert gd_lit.piece_at(c).kind == "ramp"
    clockwise = ccw_between(c, b, c.plus_pi())      # the gap lies counter-clockwise of c: the part turns back
    assert path == (b if clockwise else a)          # path: the first point of closure(F) on the way
    assert not F_ell.contains(path) and gd_path(path) == path
    print(f"gap [{deg(b)}, {deg(a)}): Gamma = {deg(c)}; literal -> {deg(lit)} (in F); "
          f"path -> {deg(path)} = {'b_i' if clockwise else 'a_(i+1)'} "
          f"({'clockwise' if clockwise else 'counter-clockwise'} turn)")

# at the left ends a_i both readings are the identity (left-closed ramps); F itself: identity too
assert all(gd_path(a) == a and gd_lit(a) == a for a, _ in arcs)
""")

md(r"""
Two consequences for the paper's Theorem 1 ("$\Gamma_d$ is a step-ramp function"):

* the literal map's steps do **not** contain their value: the step $[12.53^\circ, 63.43^\circ)$ maps
  to $0^\circ$, outside it (section 1.1 defines a step as a maximal interval $I$ with
  $\exists b \in I\ \forall x \in I: \Gamma(x) = b$);
* the literal map is **not monotone**: just before the left end $a = 167.47^\circ$ of an arc it
  is $180^\circ$, at $a$ it is $a < 180^\circ$.

The path map has neither problem (checked on random parts by `proofs/check_friction.py`).
""")

code(r"""
step = gd_lit.piece_at(Orientation(2, 1))            # the literal step holding 26.57 deg
print(f"literal step [{deg(step.start)}, {deg(step.end)}) -> {deg(step.fixed)}")
assert step.kind == "step" and step.fixed == Orientation(1, 0)
assert not (ccw_between(step.start, step.fixed, step.end) or step.fixed == step.end)   # value outside the step's closure

a = next(lo for lo, _ in arcs if lo == Orientation(-9, 2))   # 167.47 deg, the left end of the arc around 180 deg
x1 = a + Orientation(1000, -1)                        # a - atan(1/1000) = a - 0.057 deg, a rational direction
assert x1 < a and not F_ell.contains(x1)
print(f"x1 = {deg(x1)} < a = {deg(a)}, literal Gamma_d(x1) = {deg(gd_lit(x1))} > literal Gamma_d(a) = {deg(gd_lit(a))}")
assert gd_lit(x1) == Orientation(-1, 0) and gd_lit(a) == a and gd_lit(a) < gd_lit(x1)
print(f"path: Gamma_d(x1) = {deg(gd_path(x1))} = a, Gamma_d(a) = {deg(gd_path(a))}: no step back")
assert gd_path(x1) == a and gd_path(a) == a
""")

# ---------------------------------------------------------------- (b)
md(r"""
## (b) The ellipse condition, symbolically, and the threshold $5/12$

Figure 8: "if (and only if) $|2\mu\, ab/(a^2-b^2)| < 1$ then there exists a step in $\Gamma_d$ and
the ellipse is orientable (otherwise $\Gamma_d$ is a single ramp and the ellipse behaves like a
disk)". For $a = 3$, $b = 2$ the threshold is $(a^2-b^2)/(2ab) = 5/12 = 0.41\overline{6}$ (the
figure says "for $\mu > 0.42$, a single ramp results").

`exactgrasp.closedforms.derive("ellipse")` runs the library's own elimination (equation (2), the
branch factor, $R = \mathrm{Res}_s(F, D - \mu d)$, its discriminant) with $a$, $b$, $\mu$ symbolic
and checks the result exactly against the library at rational instances.
""")

code(r"""
try:
    from exactgrasp import closedforms
except ImportError:
    closedforms = None

if closedforms is None:
    print("exactgrasp.closedforms is pending: the symbolic derivation is not available yet; "
          "the exact checks in the next cells stand on their own.")
else:
    import sympy as sp
    r = closedforms.derive("ellipse")
    print("assumptions:", r["assumptions"])
    print("threshold:  ", r["threshold"])
    print("condition:  ", r["condition"])
    print("\nderivation:")
    for line in r["derivation"]:
        print("  -", line)
    a_, b_ = sp.symbols("a b", positive=True)
    expr = r["_expr"]["mu_disk"]
    subs = {s: v for s in expr.free_symbols for name, v in (("a", 3), ("b", 2)) if s.name == name}
    assert expr.subs(subs) == sp.Rational(5, 12)
    print("\nchecked against the library:", sum(c["equal"] for c in r["checked"]), "of", len(r["checked"]),
          "exact comparisons agree")
    assert all(c["equal"] for c in r["checked"])
""")

md(r"""
Independently of the symbolic module: `mu_disk` (the friction at and above which
$\mathcal F = S^1$, the supremum of $|d'|/d$, found by exact elimination and exact tests
of $\mathcal F$) for several rational ellipses equals $(a^2-b^2)/(2ab)$ exactly.
""")

code(r"""
def ellipse(a, b):
    return convex_hull(loads_part(json.dumps({"name": f"ellipse {a} x {b}", "ellipse": {"a": str(a), "b": str(b)}})))


for a, b in [(Q(3), Q(2)), (Q(2), Q(1)), (Q(5), Q(3)), (Q(5, 2), Q(1)), (Q(7, 3), Q(2)), (Q(11, 10), Q(1))]:
    m = mu_disk(ellipse(a, b))
    closed = (a * a - b * b) / (2 * a * b)
    print(f"a = {str(a):5} b = {str(b):3}   mu_disk = {str(m):7}   (a^2 - b^2)/(2ab) = {closed}")
    assert m == closed

mu_star = mu_disk(ell)
assert mu_star == Q(5, 12)
""")

md(r"""
At $\mu = 5/12$ exactly, $\mathcal F$ is $S^1$ minus four points: the orientations
$\pm\arctan(2/3)$ and those $+\pi$, where the contact is at polar parameter $\pi/4$ on the ellipse
and $|d'|/d$ reaches its maximum $5/12$. Since $\mathcal F$ is open these four points are not in
it, but they are isolated: no interval is left for a step, and both readings of $\Gamma_d$ are a
single ramp. Just above, at $5/12 + 1/1000$, $\mathcal F = S^1$. Just below, steps exist.
""")

code(r"""
F_at = frictional_orientations(ell, mu_star)
f_table(F_at)
holes = [Orientation(3, 2), Orientation(-3, 2), Orientation(-3, -2), Orientation(3, -2)]   # atan2(+-2, +-3)
arcs_at = list(F_at.intervals)
assert not F_at.full and len(arcs_at) == 4
for i, (a, b) in enumerate(arcs_at):
    assert b == arcs_at[(i + 1) % 4][0]                 # each arc ends where the next begins ...
    assert any(b == h for h in holes)                   # ... at one of the four holes
assert all(not F_at.contains(h) for h in holes)
print("F at 5/12 = S^1 minus", [str(h) for h in holes])

F_above = frictional_orientations(ell, mu_star + Q(1, 1000))
F_below = frictional_orientations(ell, mu_star - Q(1, 1000))
assert F_above.full and not F_below.full
for reading in ("path", "literal"):
    at = deterministic_map(g_ell, F_at, reading)
    below = deterministic_map(g_ell, F_below, reading)
    assert len(at.pieces) == 1 and at.pieces[0].full and at.pieces[0].kind == "ramp"
    assert len(below.steps()) == 4
    print(f"{reading:7}: at 5/12 one full ramp; at 5/12 - 1/1000: {len(below.steps())} steps")
print("F at 5/12 + 1/1000: all of S^1 =", F_above.full)
""")

# ---------------------------------------------------------------- (c)
md(r"""
## (c) The rectangle of Figure 11 at $\mu = 0.24$

Figure 11 uses a rectangle at $\mu = 0.24$ ($\alpha = 13.5^\circ$; the paper rounds to $13^\circ$).
Here: the built-in $2\times 1$ rectangle. Under non-deterministic friction a start may end
anywhere its outcome set allows; Figure 12 replaces the multi-valued $\Gamma_n$ by its maximum
$\Gamma_1$ and minimum $\Gamma_2$. The library's default reading of $\Gamma_n$ is **"wedge"**: the
part may stop only at a point of $\overline{\mathcal F}$ on its way, or at $\Gamma(\theta)$.

$\mathcal F$ is four arcs of half-width $\alpha$ around the step **boundaries** (the orientations
with a diagonal vertical) — none around a fixed point. So every fixed point is undisturbed, and
Theorem 3 applies since $\mu = 0.24 < \mu_1 = \tan\alpha_1 = 1/2$ ($\alpha_1 = \arctan(1/2)$, the
smallest fixed-point offset).
""")

code(r"""
MU_R = Q("0.24")
assert MU_R == Q(6, 25)
rect = convex_hull(load_builtin("rectangle-2x1"))
g_rect = grasp_function(rect)
F_rect = frictional_orientations(rect, MU_R)
map_table(g_rect, "Gamma (zero friction)")
f_table(F_rect)
Gn = NondeterministicMap(g_rect, F_rect)               # reading "wedge" is the default
G1, G2 = Gn.upper, Gn.lower
map_table(G1, "Gamma_1 = max Gamma_n (wedge)")
map_table(G2, "Gamma_2 = min Gamma_n (wedge)")
show_map(rect, g_rect, F_rect, {"\u0393_1 = max \u0393_n": G1, "\u0393_2 = min \u0393_n": G2},
         title="rectangle 2 x 1, \u03bc = 0.24: \u0393_n (wedge reading), Figure 11(b)")
""")

code(r"""
# every fixed point of Gamma is non-frictional: not in F, not even in its closure
for b in g_rect.fixed_points():
    assert not F_rect.closure_contains(b)
    assert G1(b) == b and G2(b) == b and Gn.outcomes(b) == [(b, b)]
assert fixed_points_frictional(rect, MU_R, g_rect, reading="closure") == []
# each arc of F is centred on a step boundary (a diagonal vertical), with half-width alpha = atan(mu)
alpha = Orientation.atan(MU_R)
for (lo, hi), p in zip(sorted(F_rect.intervals), sorted(g_rect.pieces, key=lambda p: p.start)):
    assert lo == p.start - alpha and hi == p.start + alpha
B_rect = theorem3_bounds(rect)
print(json.dumps(B_rect.to_json(), indent=1))
assert B_rect.mu1 == Q(1, 2) and B_rect.alpha1 == Orientation(2, 1)
assert MU_R < B_rect.mu1
# the paper's reading "interval" gives the same Gamma_1 and Gamma_2 here
Gi = NondeterministicMap(g_rect, F_rect, "interval")
assert Gi.upper == G1 and Gi.lower == G2
print(f"mu = {MU_R} < mu1 = {B_rect.mu1}: every fixed point undisturbed, Theorem 3 gives a plan")
""")

# ---------------------------------------------------------------- (d)
md(r"""
## (d) Figure 13: is the critical friction of a polygon $\tan\alpha_1$?

Figure 13 derives the friction below which no fixed point of a polygon is frictional: at a fixed
point, the contact configurations just on either side have segments at angles $\phi_1, \phi_2$ to
the jaw normal; the fixed point is not frictional iff $\alpha < \min(\phi_1,\phi_2)$, and the
paper adds that $\phi_1, \phi_2$ "are also the distances of the fixed-point to the neighboring
end-points", so that this critical friction is $\tan\alpha_1 = \mu_1$ and the special condition of
Theorem 3 is redundant for polygons.

`critical_friction(..., reading="closure")` computes the paper's quantity exactly (the smaller of
the two side slopes $|d'|/d$, minimised over fixed points); the condition is strict, $\mu <
\mu_{crit}$: at $\mu_{crit}$ a fixed point is an end point of $\mathcal F$. For the built-in
triangle the claim holds:
""")

code(r"""
tri = convex_hull(load_builtin("triangle"))
g_tri = grasp_function(tri)
B_tri = theorem3_bounds(tri, g_tri)
a1 = B_tri.alpha1
tan_a1 = Q(a1.y, a1.x)                                  # alpha1 is a rational direction here
mc, per = critical_friction(tri, g_tri, reading="closure")
for b, v in per:
    print(f"fixed point {deg(b)} deg (exact {b}): min side slope |d'|/d = {v}")
print(f"mu_critical (closure) = {mc}, tan(alpha1) = {tan_a1} (alpha1 = {a1} = {a1.degrees():.4f} deg), mu1 = {B_tri.mu1}")
assert mc == tan_a1 == B_tri.mu1 == Q(7, 16)
assert B_tri.mu_critical == mc and B_tri.mu_critical_interior == Q(1, 2)
# strict: below mu_crit no fixed point is in the closure of F; at mu_crit some are
assert fixed_points_frictional(tri, mc - Q(1, 1000), g_tri) == []
assert fixed_points_frictional(tri, mc, g_tri) != []
""")

md(r"""
The equality needs the contact pair next to a fixed point to last all the way to the step's end.
When the contact switches to another vertex before that, $\phi$ is smaller than the fixed-point
offset, and the claim fails. A pentagon with rational vertices, exactly: its critical friction
is $18/191 \approx 0.094$ while $\mu_1 = 7/40 = 0.175$. At $\mu = 1/8 < \mu_1$ the fixed point
$\mathrm{atan2}(12, 17) = 35.22^\circ$ is the left end of an arc of $\mathcal F$: starts just after
it can wedge before reaching it. (An independent floating-point evaluation of the contacts agrees:
the segment just after the fixed point is $5.38^\circ$ from the jaw normal, while the step
continues for $23.6^\circ$.)
""")

code(r"""
pent = convex_hull(PartSpec("pentagon", points=((-6, Q(-15, 7)), (Q(-7, 2), -4), (4, -4), (Q(5, 2), 3), (Q(-7, 4), 6))))
g_pent = grasp_function(pent)
B_pent = theorem3_bounds(pent, g_pent)
print(f"mu_critical (closure) = {B_pent.mu_critical}, mu1 = tan(alpha1) = {B_pent.mu1} "
      f"(alpha1 = {B_pent.alpha1.degrees():.4f} deg)")
assert B_pent.mu_critical == Q(18, 191) and B_pent.mu1 == Q(7, 40) and B_pent.mu_critical < B_pent.mu1

mu = Q(1, 8)
F_pent = frictional_orientations(pent, mu)
b = Orientation(17, 12)
step = g_pent.piece_at(b)
assert step.kind == "step" and step.fixed == b
print(f"step [{deg(step.start)}, {deg(step.end)}) with fixed point {deg(b)}; offset "
      f"{min((b - step.start).degrees(), (step.end - b).degrees()):.4f} deg")
arc = next((lo, hi) for lo, hi in F_pent.intervals if lo == b)
print(f"at mu = {mu} (alpha = {math.degrees(math.atan(1 / 8)):.4f} deg < alpha1): F has the arc "
      f"({deg(arc[0])}, {deg(arc[1])}) = ({arc[0]}, {arc[1]}) starting at the fixed point")
assert mu < B_pent.mu1 and F_pent.closure_contains(b) and not F_pent.contains(b)
assert fixed_points_frictional(pent, mu, g_pent) != []
""")

md(r"""
## Summary

* (a) $\mathcal F$ of the $3\times 2$ ellipse at $\mu = 1/4$ is four open arcs with rational end
  directions ($\tan = 2/9$ and $2$); the two readings of $\Gamma_d$ differ exactly on the
  non-frictional gaps $[b_i, a_{i+1})$: literal sends them to $\Gamma$'s fixed point inside a
  frictional ramp, path wedges them at the boundary of $\mathcal F$ met first. The literal map is
  neither monotone nor made of steps that contain their value.
* (b) The ellipse threshold is $(a^2-b^2)/(2ab)$, $5/12$ for $(3, 2)$: at $5/12$,
  $\mathcal F = S^1$ minus four points and $\Gamma_d$ is one ramp; above, $\mathcal F = S^1$.
* (c) Figure 11's rectangle at $\mu = 0.24$: every fixed point undisturbed, $\mu_1 = 1/2$.
* (d) Figure 13: $\mu_{crit} = \tan\alpha_1 = 7/16$ for the triangle, but not for every polygon
  (a pentagon with $18/191 < 7/40$).

Lemma 1 and Theorem 1 on random parts: `python proofs/check_friction.py [SEED ...]`.
""")


def main():
    CELLS.write(Path(__file__).resolve().parent / "02-friction.ipynb")


if __name__ == "__main__":
    main()
