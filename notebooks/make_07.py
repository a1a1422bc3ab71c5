#!/usr/bin/env python3
"""Generate notebooks/07-open-problems.ipynb (saved without outputs).

Usage: ``python notebooks/make_07.py`` (writes next to this script).  Edit the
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
# 07 — The paper's open problems: the converse of Theorem 2 and the exact critical friction

Rao & Goldberg (1994) end with open problems. This notebook computes two of them with the package:

* **The converse of Theorem 2** (`exactgrasp realise`, `docs/realise.md`): given a step-ramp function
  $\Gamma$, is there a polygon $P$ and a friction coefficient $\mu > 0$ with $\Gamma = \Gamma_d(P, \mu)$
  (deterministic friction, reading "path")?
* **The exact critical friction $\mu^*$** (`exactgrasp critical`, `docs/critical.md`): Theorem 3 leaves a
  gap $(\mu_1, \mu_2)$ where it is unknown whether a guaranteed plan exists; for deterministic friction
  the answer is $\mu^* = \mu_{disk} = \sup |d'|/d$ (a plan for every $\mu < \mu^*$, none at or above it).

Sections: **(1)** the conditions N1-N5 and the counterexamples to the converse; **(2)** a realised
witness for a random polygon's $\Gamma_d$, drawn and checked breakpoint by breakpoint; **(3)** $\mu_1$,
$\mu^*$, $\mu_2$ for the paper's parts, the closed forms for rectangles and ellipses, and a plot against
the aspect ratio.

Every assertion compares exact objects (`==`); degrees, floats and plots are display only.
""")

code(r"""
import io
import json
import random
import time
from fractions import Fraction as Q

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from IPython.display import Image, display

from exactgrasp import convex_hull, grasp_function
from exactgrasp.duality import dual, from_half_turn, from_pieces_json, gamma_d_of
from exactgrasp.duality.realise import (Condition, SMALLEST_COUNTEREXAMPLE, check_conditions, realise,
                                        structure)
from exactgrasp.mechanics import frictional_orientations
from exactgrasp.mechanics.bounds import theorem3_bounds
from exactgrasp.parts.builtin import load_builtin
from exactgrasp.parts.loader import loads_part
from exactgrasp.planning.mustar import exact_critical_friction
from exactgrasp.plotting import plot_friction_map


def table(g, name):
    ps, kinds = structure(g)
    print(f"{name}: {len(g.steps())} steps, {len(g.ramps())} ramps")
    for i, (p, k) in enumerate(zip(ps, kinds)):
        s = p.start.degrees()
        val = f"-> {p.fixed.degrees():8.3f}" if p.kind == "step" else ""
        print(f"  {i:2}  [{s:8.3f}, {s + p.measure_degrees():8.3f}) {p.kind:4} {k or '':10} {val}")


half_turn = from_half_turn   # exactgrasp.duality: half a turn of pieces, the other half by pi
""")

# ---------------------------------------------------------------- (1) conditions
md(r"""
## (1) The converse of Theorem 2: necessary conditions

For a convex polygon at orientation $\theta$ let $\psi(\theta)$ be the signed angle between the contact
chord and the jaw normal. On a vertex-vertex contact $\psi$ rises with slope 1; where an edge lies flush
it jumps down; $d'/d = -\tan\psi$; the frictional set is $F = \{|\psi| < \arctan\mu\}$; and the width
returns after half a turn, so $\int_0^\pi \tan\psi = 0$. From this (`docs/realise.md`, with proofs):

* **N1 — there is a ramp.** At a maximum of the width $\psi = 0$, inside $F$: a ramp of $\Gamma_d$.
* **N2 — ramps and steps alternate.** Each component of the complement of $F$ is exactly one step, each
  component of $F$ one ramp: no two steps (or ramps) are adjacent.
* **N3 — smooth ramps are wide** (at a given $\mu$). A ramp whose ends are both smooth (the step before
  it is not *decreasing*, the step after it not *increasing*) measures at least $2\arctan\mu$.
* **N4 — the width returns.** If every step is increasing (fixed point at its start), or every step is
  decreasing, the ramps must measure more than the steps (more than $180^\circ$ of $360^\circ$).
* **N5 — the width balances** (at a given $\mu$). Each piece bounds its share of $\int_0^\pi \tan\psi$;
  the sum $L$ of the least shares and the sum $H$ of the largest must satisfy $L < 0 < H$ strictly. Each
  sum is $\mu A + \log B$ ($A$ exact angles, $B$ a product of cosine ratios), and it is $0$ only when
  $A = 0$ and $B = 1$ (Gelfond–Schneider), so balls decide it with an exact test on ties.

**Theorem** (converse of Theorem 2 for polygons, path reading): a valid step-ramp function is
$\Gamma_d(P, \mu)$ of some convex polygon at some $\mu > 0$ iff N1, N2 and N4 hold; at a given $\mu$ iff
N1, N2, N3 and N5 hold. The conditions are decided exactly; the witness is searched (rational-direction
breakpoints) and always verified.

### The smallest counterexample

By the closure theorem (`docs/duality.md`) a zero-friction grasp function never fails N4, and N3 holds at
small $\mu$; so the zero-friction grasp functions that no polygon has at any $\mu$ are exactly those failing
N1 or N2. The smallest has **2 pieces**: one step per half turn, $[0^\circ, 180^\circ) \to 90^\circ$ and
$[180^\circ, 360^\circ) \to 270^\circ$ — the grasp function of an ellipse. `dual` verifies a zero-friction
part for it; `realise` refuses it by N1, at every $\mu$.
""")

code(r"""
t0 = time.perf_counter()
ce = from_pieces_json(SMALLEST_COUNTEREXAMPLE)
table(ce, "the smallest counterexample")
d = dual(ce, name="ce-dual")
print("dual: feasible", d.feasible, " verified", d.verified, " construction", d.construction)
assert d.feasible and d.verified
spec = loads_part(d.to_part_file_json())
assert grasp_function(spec) == ce                         # the dual's zero-friction Gamma is the input, exactly
r = realise(ce)
print("realise: feasible", r.feasible, " condition", r.condition.value)
print("  reason:", r.reason)
assert r.feasible is False and r.condition is Condition.N1_HAS_RAMP
for mu in (Q(1, 100), Q(1, 4), Q(1), Q(50)):
    assert realise(ce, mu).condition is Condition.N1_HAS_RAMP  # refused at every mu tried, by the same proof
print(f"cell time {time.perf_counter() - t0:.2f} s")
""")

md(r"""
### The smallest counterexample with a ramp: 6 pieces

`ramp [0, atan 1/2)`, `step [atan 1/2, 90) -> 45`, `step [90, 180) -> 135`, and the same turned by
$180^\circ$. It has a verified zero-friction dual, but pieces 1 and 2 are adjacent steps: refused by N2.
(A 4-piece function with a ramp alternates, and if it has a dual its step is interior, so it is realised.)
""")

code(r"""
t0 = time.perf_counter()
six = half_turn([("ramp", "atan2(0, 1)", "atan2(1, 2)", None),
                 ("step", "atan2(1, 2)", "atan2(1, 0)", "atan2(1, 1)"),
                 ("step", "atan2(1, 0)", "atan2(0, -1)", "atan2(1, -1)")])
table(six, "the 6-piece counterexample")
d6 = dual(six, name="six-dual")
print("dual: feasible", d6.feasible, " verified", d6.verified, " construction", d6.construction)
assert d6.verified and grasp_function(loads_part(d6.to_part_file_json())) == six
r6 = realise(six)
print("realise: feasible", r6.feasible, " condition", r6.condition.value, " pieces named", r6.pieces)
print("  reason:", r6.reason)
assert r6.feasible is False and r6.condition is Condition.N2_ALTERNATE and r6.pieces == (1, 2)
print(f"cell time {time.perf_counter() - t0:.2f} s")
""")

md(r"""
### N3 and N4 on their own

N3 depends on $\mu$: the built-in triangle's ramps at $\mu = 1/4$ measure exactly $2\arctan(1/4)$ (one
vertex pair each), so its $\Gamma_d$ is realised at $\mu = 1/4$ but refused at $\mu = 1$. N4: a function
whose steps are all increasing and whose ramps measure only $90^\circ$ of $360^\circ$ is refused; with
ramps of $270^\circ$ (`ramp [0, 135)`, `step [135, 180) -> 135`) it is realised, although no zero-friction
part at all has that grasp function (`dual` refuses it): there Theorem 2 itself fails.
""")

code(r"""
t0 = time.perf_counter()
gtri = gamma_d_of(load_builtin("triangle"), Q(1, 4))
rt = realise(gtri, Q(1, 4))
assert rt.feasible and rt.verified
rt1 = realise(gtri, Q(1))
print("triangle's Gamma_d(1/4) at mu = 1/4: realised,", len(rt.polygon), "vertices;  at mu = 1:", rt1.condition.value)
print("  reason:", rt1.reason)
assert rt1.feasible is False and rt1.condition is Condition.N3_SMOOTH_RAMP_WIDTH

few = half_turn([("ramp", "atan2(0, 1)", "atan2(1, 1)", None),
                 ("step", "atan2(1, 1)", "atan2(0, -1)", "atan2(1, 1)")])     # ramps 90 of 360 degrees
r4 = realise(few)
print("increasing steps, ramps 90 deg:", r4.condition.value, "--", r4.reason)
assert r4.feasible is False and r4.condition is Condition.N4_WIDTH_RETURNS

many = half_turn([("ramp", "atan2(0, 1)", "atan2(1, -1)", None),
                  ("step", "atan2(1, -1)", "atan2(0, -1)", "atan2(1, -1)")])  # ramps 270 of 360 degrees
assert check_conditions(many) is None
rm = realise(many, Q(1, 4))
assert rm.feasible and rm.verified
assert gamma_d_of(convex_hull(loads_part(rm.part_json())), Q(1, 4)) == many
dm = dual(many)
print(f"increasing steps, ramps 270 deg: realised at mu = {rm.mu} by a polygon with {len(rm.polygon)} vertices;"
      f" zero-friction dual: feasible {dm.feasible} ({dm.reason})")
assert not dm.feasible
print(f"cell time {time.perf_counter() - t0:.2f} s")
""")

md(r"""
### N5 with equality

`ramp [0, 90° + atan(1/2))` with an increasing step up to $180^\circ$: the ramps minus the steps measure
exactly $2\arctan(1/2)$ per half turn, so at $\mu = 1/2$ the largest shares sum to exactly $0$ ($A = 0$, no
logarithm): refused by N5, naming the steps. Below $1/2$ it is realised, above refused.
""")

code(r"""
t0 = time.perf_counter()
edge = half_turn([("ramp", "atan2(0, 1)", "atan2(2, -1)", None),
                  ("step", "atan2(2, -1)", "atan2(0, -1)", "atan2(2, -1)")])
assert check_conditions(edge) is None                 # realisable at some mu
r5 = realise(edge, Q(1, 2))
print("at mu = 1/2:", r5.condition.value, "--", r5.reason)
assert r5.feasible is False and r5.condition is Condition.N5_WIDTH_BALANCES and "exactly 0" in r5.reason
assert realise(edge, Q(3, 5)).condition is Condition.N5_WIDTH_BALANCES
r25 = realise(edge, Q(2, 5))
assert r25.feasible and r25.verified
assert gamma_d_of(convex_hull(loads_part(r25.part_json())), Q(2, 5)) == edge
print(f"at mu = 2/5: realised by a polygon with {len(r25.polygon)} vertices, verified")
print(f"cell time {time.perf_counter() - t0:.2f} s")
""")

# ---------------------------------------------------------------- (2) witness
md(r"""
## (2) A realised witness

The convex hull of seven seeded random integer points, its $\Gamma_d$ at $\mu = 1/4$, and `realise` on that
function alone (it never sees the polygon). The witness is a centrally symmetric polygon with small rational
vertices — not the original part, but with the same $\Gamma_d$: its part file is loaded again and its
$\Gamma_d$ is computed by the general machinery (hull, contact events, $F$, the path map), then compared with
the input piece by piece.
""")

code(r"""
t0 = time.perf_counter()
MU = Q(1, 4)
rng = random.Random(2026)
while True:
    pts = [[rng.randint(-20, 20), rng.randint(-20, 20)] for _ in range(7)]
    try:
        P = convex_hull(loads_part(json.dumps({"name": "random", "polygon": pts})))
    except Exception:            # a collinear draw: draw again
        continue
    gP = gamma_d_of(P, MU)
    if len(gP.pieces) >= 6:
        break
print("random points (their convex hull is the part):", pts)
table(gP, f"Gamma_d of the random polygon at mu = {MU}")
assert check_conditions(gP, MU) is None          # a polygon's Gamma_d meets N1-N4
w = realise(gP, MU)
print(f"witness: {len(w.polygon)} vertices, mu = {w.mu}, verified {w.verified}, "
      f"literal reading too {w.literal_too}, tries {w.tries}")
print("vertices:", [(str(x), str(y)) for x, y in w.polygon])
assert w.feasible and w.verified and w.mu == MU
W = convex_hull(loads_part(w.part_json(name="witness"), source="<witness>"))
gW = gamma_d_of(W, MU)
print(f"cell time {time.perf_counter() - t0:.2f} s")
""")

code(r"""
def show_map(hull, mu, g, title):
    buf = io.BytesIO()
    plot_friction_map(hull, grasp_function(hull), frictional_orientations(hull, mu), {"\u0393_d": g}, buf,
                      format="png", title=title)
    display(Image(buf.getvalue()))


show_map(P, MU, gP, f"the random polygon and its \u0393_d at \u03bc = {MU}")
show_map(W, MU, gW, f"the realised witness: its \u0393_d at \u03bc = {MU} is the input")
""")

code(r"""
# the exact equality check, breakpoint by breakpoint (exact Orientation objects, then their exact strings)
assert len(gW.pieces) == len(gP.pieces)
print(f"{'':3} {'kind':4}  {'start (exact)':>28}  {'fixed (exact)':>28}  equal")
for i, (a, b) in enumerate(zip(gP.pieces, gW.pieces)):
    same = a.kind == b.kind and a.start == b.start and a.end == b.end and a.fixed == b.fixed
    assert same and (str(a.start), str(a.end), str(a.fixed)) == (str(b.start), str(b.end), str(b.fixed))
    print(f"{i:3} {a.kind:4}  {str(a.start):>28}  {str(a.fixed) if a.fixed is not None else '-':>28}  {same}")
assert gW == gP
print("Gamma_d(witness, 1/4) == Gamma_d(random polygon, 1/4): True")
""")

# ---------------------------------------------------------------- (3) mu*
md(r"""
## (3) The exact critical friction $\mu^*$

For deterministic friction (readings "path" and "literal") $\mu^* = \mu_{disk} = \sup|d'|/d$: below it
$\Gamma_d$ has a step and Algorithm A' orients the part (verified plans on a ladder below $\mu^*$); at and
above it every orientation is frictional, $\Gamma_d$ is the identity and no plan exists (`docs/critical.md`).
Theorem 3's $\mu_1$, $\mu_2$ come from `theorem3_bounds`: $\mu_1$ = "inf" means $\alpha_1 \ge 90^\circ$ (no
bound), $\mu_2$ = "none" means $\alpha_2 \ge 90^\circ$. For the regular hexagon
$\mu^* = \mu_1 = \sqrt3/3$ exactly: the gap closes at its lower end. For the ellipse $\mu_1$ is infinite
($\alpha_1 \ge 90^\circ$, a curved part) while $\mu^* = 5/12$: `docs/paper-claims.md` discusses what
Theorem 3's first statement does and does not say there.
""")

code(r"""
t0 = time.perf_counter()


def show(v, none):
    return none if v is None else str(v)


rows = {}
print(f"{'part':14} {'mu1':>12} {'mu*':>14} {'mu2':>12}   mu* (float)  side at mu*   ladder below mu*")
for name in ("rectangle-2x1", "ellipse-3x2", "triangle", "pie-40", "hexagon"):
    h = convex_hull(load_builtin(name))
    m = exact_critical_friction(h, ladder=(Q(1, 2),) if name == "ellipse-3x2" else (Q(1, 2), Q(7, 8)))
    rows[name] = m
    lad = ", ".join(f"{mu}: {k} squeezes" for mu, ok, _, k in m.ladder if ok)
    print(f"{name:14} {show(m.mu1, 'inf'):>12} {str(m.mu_star):>14} {show(m.mu2, 'none'):>12}   "
          f"{float(m.mu_star):10.6f}  {m.side:12}  {lad}")
    # a verified plan at every rung below mu*, none at mu* itself (when mu* is rational it is checked exactly)
    assert m.side == "no plan" and all(ok for mu, ok, _, _ in m.ladder if mu < m.mu_star)
assert rows["rectangle-2x1"].mu_star == 2 and rows["rectangle-2x1"].mu1 == Q(1, 2)
assert rows["ellipse-3x2"].mu_star == Q(5, 12)
assert rows["triangle"].mu_star == Q(5, 6) and rows["triangle"].mu1 == Q(7, 16) and rows["triangle"].mu2 == Q(16, 7)
assert rows["hexagon"].mu_star == rows["hexagon"].mu1      # the regular hexagon: the gap closes at mu1 exactly
print(f"cell time {time.perf_counter() - t0:.2f} s")
""")

md(r"""
### The wedge reading: $\mu^*$ exactly for polygons

Non-deterministic friction, reading "wedge": the preimage chain (`exactgrasp.planning.wedge`,
`docs/critical.md`) decides at each rational $\mu$ whether a guaranteed plan exists; every comparison it
makes is affine in $\alpha = \operatorname{atan}\mu$, so $\alpha^*$ solves one equation
$\theta + K\alpha = 0$ and $\mu^*$ is a root of a degree-$|K|$ polynomial. Where $\mu^* < \mu_1$,
Theorem 3's first statement fails (`docs/paper-claims.md`).
""")

code(r"""
from exactgrasp.planning.wedge import critical_wedge
from exactgrasp.numbers import Real

t0 = time.perf_counter()
parts = {"triangle": convex_hull(load_builtin("triangle")), "square": convex_hull(load_builtin("square")),
         "rectangle-2x1": convex_hull(load_builtin("rectangle-2x1")),
         "triangle (0,0),(2,0),(1,2)": convex_hull(loads_part(json.dumps({"name": "t", "polygon": [[0, 0], [2, 0], [1, 2]]})))}
wed = {}
for name, h in parts.items():
    w = critical_wedge(h)
    wed[name] = w
    mu1 = theorem3_bounds(h).mu1
    print(f"{name:28} mu* = {str(w.mu_star):22} = {float(w.mu_star):.6f}  (degree {abs(w.K)}; plan of "
          f"{w.below.squeezes} squeezes at mu = {w.below.mu}, none at {w.above.mu})  mu1 = {mu1}"
          + ("  <- Theorem 3 (1) fails" if mu1 is not None and w.mu_star < mu1 else ""))
assert wed["triangle"].mu_star == Q(38, 131) and wed["square"].mu_star == Real.sqrt(2) - 1
assert wed["rectangle-2x1"].mu_star == (Real.sqrt(5) - 1) / 2
assert wed["triangle (0,0),(2,0),(1,2)"].mu_star == Q(2, 11)
print(f"cell time {time.perf_counter() - t0:.2f} s")
""")

md(r"""
### Closed forms

* the $a \times b$ rectangle, $a > b$: the contact chord is a diagonal and $\tan\psi$ is largest, $a/b$, next to
  the orientation where the long edge lies flush: $\mu^* = a/b$;
* the $a \times b$ ellipse: $d = 2\sqrt{a^2\sin^2\theta + b^2\cos^2\theta}$, so
  $|d'|/d = (a^2-b^2)\,t/(a^2t^2+b^2)$ with $t = \tan\theta$, largest at $t = b/a$:
  $\mu^* = (a^2-b^2)/(2ab)$.

Checked against the library on a few $a, b$ (no ladder: only the exact value is compared here).
""")

code(r"""
t0 = time.perf_counter()


def rectangle(a, b):
    return convex_hull(loads_part(json.dumps({"name": "rect", "polygon": [[0, 0], [str(a), 0], [str(a), str(b)],
                                                                             [0, str(b)]]})))


def ellipse(a, b):
    return convex_hull(loads_part(json.dumps({"name": "ell", "ellipse": {"a": str(a), "b": str(b)}})))


for a, b in ((Q(2), Q(1)), (Q(3), Q(2)), (Q(7, 3), Q(5, 4)), (Q(11), Q(3)), (Q(5, 2), Q(9, 10))):
    mr = exact_critical_friction(rectangle(a, b), ladder=()).mu_star
    me = exact_critical_friction(ellipse(a, b), ladder=()).mu_star
    print(f"a = {str(a):5} b = {str(b):5}  rectangle mu* = {str(mr):8} (a/b = {a / b})   "
          f"ellipse mu* = {str(me):10} ((a^2-b^2)/(2ab) = {(a * a - b * b) / (2 * a * b)})")
    assert mr == a / b
    assert me == (a * a - b * b) / (2 * a * b)
print(f"cell time {time.perf_counter() - t0:.2f} s")
""")

md(r"""
### Against the aspect ratio

$\mu_1$, $\mu^*$, $\mu_2$ of $a \times 1$ rectangles and ellipses (the library's exact values, drawn as
floats). For the rectangle $\mu_1 = 1/a$ and $\mu^* = a = 1/\mu_1$, $\mu_2$ none; for the ellipse $\mu_1$
is infinite and $\mu_2$ none, so Theorem 3 says nothing, while $\mu^* = (a^2-1)/(2a)$. The same picture is
`docs/critical-aspect.png`.
""")

code(r"""
t0 = time.perf_counter()
ratios = [Q(k, 10) for k in range(11, 41, 3)]
fig, axes = plt.subplots(1, 2, figsize=(10, 4.2))
for ax, (fam, make) in zip(axes, (("rectangle", rectangle), ("ellipse", ellipse))):
    rows_f = []
    for a in ratios:
        h = make(a, 1)
        b = theorem3_bounds(h)
        ms = exact_critical_friction(h, ladder=()).mu_star
        assert ms == (a if fam == "rectangle" else (a * a - 1) / (2 * a))
        if fam == "rectangle":
            assert b.mu1 == 1 / a and b.mu2 is None
        else:
            assert b.mu1 is None and b.mu2 is None
        nan = float("nan")
        rows_f.append((float(a), nan if b.mu1 is None else float(b.mu1), float(ms),
                       nan if b.mu2 is None else float(b.mu2)))
    xs = [r[0] for r in rows_f]
    ax.plot(xs, [r[1] for r in rows_f], "o-", label="\u03bc1 (Theorem 3)" + ("; infinite here, not drawn" if fam == "ellipse" else ""))
    ax.plot(xs, [r[2] for r in rows_f], "s-", label="\u03bc* deterministic (exact)")
    ax.plot(xs, [r[3] for r in rows_f], "^-", label="\u03bc2 (Theorem 3; none here)")
    ax.set_title(f"a x 1 {fam}")
    ax.set_xlabel("aspect ratio a")
    ax.set_ylabel("\u03bc")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
fig.tight_layout()
buf = io.BytesIO()
fig.savefig(buf, format="png", dpi=100)
plt.close(fig)
display(Image(buf.getvalue()))
print(f"cell time {time.perf_counter() - t0:.2f} s")
""")

md(r"""
## Summary

* The converse of Theorem 2 holds for polygons exactly when N1, N2 and N4 hold; it fails for zero-friction
  grasp functions without a ramp (smallest: 2 pieces, an ellipse's $\Gamma$) or with adjacent steps (smallest
  with a ramp: 6 pieces). Both have verified duals and are refused with the violated condition.
* `realise` rebuilt a random polygon's $\Gamma_d$ at $\mu = 1/4$ from the function alone; the witness's
  $\Gamma_d$, computed from its part file, equals the input breakpoint by breakpoint.
* Deterministic $\mu^* = \mu_{disk}$: 2 for the $2 \times 1$ rectangle, $5/12$ for the $3 \times 2$ ellipse,
  $5/6$ for the triangle; $a/b$ and $(a^2-b^2)/(2ab)$ for the families.

On random families: `python proofs/check_open_problems.py`.
""")


def main():
    CELLS.write(Path(__file__).resolve().parent / "07-open-problems.ipynb")


if __name__ == "__main__":
    main()
