#!/usr/bin/env python3
"""Generate notebooks/06-robust-plans.ipynb (saved without outputs).

Usage: ``python notebooks/make_06.py``.  Edit the cells here, not in the notebook.
"""
from __future__ import annotations

from pathlib import Path

import sys

sys.path.insert(0, str(Path(__file__).resolve().parent))
from nbcells import Cells  # noqa: E402  (notebooks/nbcells.py: shared by the generators)

CELLS = Cells()
md, code = CELLS.md, CELLS.code


md(r"""
# 06 — Robust plans: certified margins

Rao & Goldberg 1994, section 3.2, Figures 9 and 10, revisited with a real gripper in mind: every squeeze
angle comes with an error. A plan $(a_1, \dots, a_k)$ has *margin* $\varepsilon$ when every executed plan
$(a_1 + d_1, \dots, a_k + d_k)$ with $|d_i| \le \varepsilon$ orients every start, up to measure zero, to one
orientation modulo the period (docs/conventions.md, "Margins"). exactgrasp certifies the margin of every
plan it prints, exactly, and prints short decimal degrees that keep it (docs/planning.md, "Margins").
""")
code(r"""
from fractions import Fraction
import mpmath
from exactgrasp import convex_hull, grasp_function, frictional_orientations, deterministic_map
from exactgrasp.numbers import Orientation
from exactgrasp.parts.builtin import load_builtin
from exactgrasp.planning import plan, verify_plan
from exactgrasp.planning.margin import certify_margin, certify_typed, action_windows
from exactgrasp.planning.robust import frontier
from exactgrasp.plotting.planning import plot_plan
from IPython.display import Image


def turn(a, deg):
    '''a turned by deg degrees, exactly (a rational direction with a 40-digit tangent)'''
    mpmath.mp.dps = 50
    t = mpmath.tan(mpmath.mpf(deg) * mpmath.pi / 180)
    return a + Orientation(1, Fraction(mpmath.nstr(t, 45, min_fixed=-10**9, max_fixed=10**9)))
""")
md(r"""
## Figure 9 with margins: the pie with half angle 20 degrees

Three squeezes, as in the paper. The margin is exact: a perturbation just beyond it fails (checked
exactly by the certifier), and every squeeze may be off by that much, all at once, in any direction.
Each action also has a *safe window*: how far it alone may move while the others stay as printed.
""")
code(r"""
pie = convex_hull(load_builtin("pie-40"))
g = grasp_function(pie)
r = plan(g)
print(f"{r.length} squeezes, margin {r.margin_deg:.4f} deg = {r.margin.exact_string()} ({r.margin_kind.value})")
print("printed degrees:", r.actions_deg, " exact:", [str(a) for a in r.actions])
for a, t, (dn, up) in zip(r.actions, r.actions_deg, action_windows(r.margin, r.actions)):
    lo = "-inf" if dn is None else f"{a.degrees() - dn:.3f}"
    hi = "inf" if up is None else f"{a.degrees() + up:.3f}"
    print(f"  {t:>8} deg   safe window [{lo}, {hi}]")
assert r.length == 3 and r.margin_kind.value == "exact" and r.margin_deg > 2.4
typed = certify_typed(g, r.typed_degrees)
print("the printed decimals, certified on balls: margin >=", float(typed.lower_deg), "deg")
plot_plan(pie, r, "fig9-pie-robust.png", title=f"pie: 3 squeezes, margin {r.margin_deg:.2f} deg")
Image("fig9-pie-robust.png")
""")
md(r"""
## A knife-edge plan fails under a 1e-9 degree error

A search that also acts *on* class boundaries (the exact-state search over every class, as the planner
did before it acted inside open classes first) finds a plan whose squeeze puts an end of the hull of
possible orientations exactly on a piece start of the grasp function. It orients only for exact angles.
Turning one of its actions by $10^{-9}$ degrees (exactly, as a rational direction) leaves an arc of
orientations; the robust plan does not notice.
""")
code(r"""
from exactgrasp.planning.search import search_hulls, search_states
from exactgrasp.planning.verify import as_action_map
old = search_states(as_action_map(g), open_only=False)
c = certify_margin(g, old.actions)
print("old plan:", [f"{a.degrees():.6f}" for a in old.actions], "->", c.reason)
fails = []
for i in range(len(old.actions)):
    for s in (1, -1):
        v = verify_plan(g, old.actions[:i] + [turn(old.actions[i], s * 1e-9)] + old.actions[i + 1:])
        print(f"  action {i + 1} {'+' if s > 0 else '-'}1e-9 deg: orients = {v.ok}  {v.reason}")
        fails.append(not v.ok)
        w = verify_plan(g, r.actions[:i] + [turn(r.actions[i], s * 1e-9)] + r.actions[i + 1:])
        print(f"  robust plan, same error:   orients = {w.ok}")
        assert w.ok
assert any(fails)
""")
md(r"""
## Inside and just beyond the margin

The binding condition of the pie's plan belongs to its second squeeze. Errors in the binding pattern
($-\varepsilon$ before that squeeze, $+\varepsilon$ from it on) at 0.97 of the margin still orient; at 1.05
of it an arc of starts is left behind. Both are decided by exact verification.
""")
code(r"""
b = r.margin.binding
print("binding:", b.step, b.end, b.side, f"slack {b.slack_deg:.4f} deg")
sgn = 1 if b.side == "down" else -1
for scale in (0.97, 1.05):
    m = r.margin_deg * scale
    d = [-sgn * m if i < b.step - 1 else sgn * m for i in range(r.length)]
    v = verify_plan(g, [turn(a, e) for a, e in zip(r.actions, d)])
    print(f"  {scale:.2f} x margin: orients = {v.ok}  {v.reason}")
    assert v.ok is (scale < 1)
""")
md(r"""
## Figure 10 with margins: the 3 x 2 ellipse at mu = 1/4 (path reading)

The shortest plan has 4 squeezes (proven by the interval lower bound). The hull search's first plan
relied on exact coincidences (its margin is zero); the planner re-searches inside open classes and centres
the actions.
""")
code(r"""
ell = convex_hull(load_builtin("ellipse-3x2"))
ge = grasp_function(ell)
gd = deterministic_map(ge, frictional_orientations(ell, Fraction(1, 4)), "path")
old = search_hulls(as_action_map(gd), open_only=False)     # acting on class boundaries too
re = plan(gd)
print("old:", [f"{a.degrees():.3f}" for a in old.actions], "margin ok:", certify_margin(gd, old.actions).ok)
print("new:", re.actions_deg, f"margin {re.margin_deg:.4f} deg ({re.margin_kind.value}); optimal length: {re.optimal}")
assert re.length == 4 and re.margin_deg > 5
""")
md(r"""
## Frontiers: margin against plan length

A longer plan can tolerate more error. For each length, the best margin found; for polygons at zero
friction (step functions) also a proven bound: no plan of that length has a larger class margin.
""")
code(r"""
from exactgrasp.planning.verify import as_action_map
from matplotlib.figure import Figure
from matplotlib.backends.backend_agg import FigureCanvasAgg

parts = {
    "pie-40 (zero)": as_action_map(g),
    "rectangle-2x1 (zero)": as_action_map(grasp_function(convex_hull(load_builtin("rectangle-2x1")))),
    "triangle (zero)": as_action_map(grasp_function(convex_hull(load_builtin("triangle")))),
    "ellipse-3x2 (mu = 1/4, path)": as_action_map(gd),
}
fig = Figure(figsize=(7, 3.6)); FigureCanvasAgg(fig); ax = fig.add_subplot(111)
for label, am in parts.items():
    k = plan(am, margin=False).length
    rows = frontier(am, k, k + 4)
    print(label, [(x.length, round(x.margin_deg, 3), None if x.upper_deg is None else round(x.upper_deg, 3))
                  for x in rows])
    ms = [x.margin_deg for x in rows]
    assert all(a <= b + 1e-12 for a, b in zip(ms, ms[1:]))      # never worse with more squeezes
    ax.plot([x.length for x in rows], ms, "o-", label=label)
    ub = [(x.length, x.upper_deg) for x in rows if x.upper_deg is not None]
    if ub:
        ax.plot([u[0] for u in ub], [u[1] for u in ub], "k:", lw=0.8)
ax.set_xlabel("squeezes"); ax.set_ylabel("margin (degrees)"); ax.grid(alpha=0.3); ax.legend(fontsize=8)
ax.set_title("length-margin trade-off (dotted: proven bounds)", fontsize=10)
fig.tight_layout(); fig.savefig("frontiers.png", dpi=100)
Image("frontiers.png")
""")
md(r"""
## What the margins say

* Every printed plan has a certified margin; the planner never makes a plan longer to get one.
* For polygons at zero friction the class sequence is chosen for margin, and the printed bound says how
  close to the best it is (here within $10^{-5}$ relative).
* Friction and curved parts (monotone deterministic maps with ramps): the levels with ramps prove an
  upper bound on the class margin of every plan of that length, and the plans built from the same levels
  meet it (docs/planning.md, "An upper bound with ramps"); the frontier shows how much one more squeeze
  buys. Non-deterministic margins are certified lower bounds only.
""")

md(r"""
## Uncertain friction: one plan for every $\mu$ in a range

The friction coefficient of a real gripper is known only roughly. `plan --model deterministic --mu LO..HI`
looks for one plan that orients the part for *every* $\mu \in [LO, HI]$, with a margin against angle errors
that holds for every such $\mu$ (docs/planning.md, "Uncertain friction"). For each start the stop moves
monotonically with $\mu$, so every outcome lies between the $\Gamma_d(HI)$ and $\Gamma_d(LO)$ outcomes; the
hull of what is possible for *some* $\mu$ is pushed through the plan until one step of $\Gamma_d(HI)$ holds
it, which then collapses it for every $\mu$. On the smooth ellipse the final orientation moves with $\mu$
(every stop is an end of $F(\mu)$); the plan still orients for each $\mu$. Below: the plan, and the ordinary
exact verifier at several rational $\mu$ of the range.
""")
code(r"""
from exactgrasp.planning.mu_range import plan_mu_range, final_range
lo, hi = Fraction(1, 5), Fraction(1, 4)
rr = plan_mu_range(ell, (lo, hi), "path", gamma=ge)
fr = final_range(rr)
print(rr.length, "squeezes:", rr.actions_deg, "margin", rr.margin_lower_deg, "deg (certified, every mu)")
print("final orientation moves with mu within", round(fr[0].degrees(), 3), "..", round(fr[1].degrees(), 3), "deg")
for mu in [lo, Fraction(21, 100), Fraction(9, 40), Fraction(6, 25), hi]:
    gmu = deterministic_map(ge, frictional_orientations(ell, mu), "path")
    v = verify_plan(gmu, rr.actions)
    assert v.ok
    print(f"mu = {mu}: verified, every start ends at {v.final.degrees():.4f} deg")
""")
md(r"""
## The margin falls to zero at the exact $\mu^*$

For deterministic friction $\mu^* = \mu_{disk}$ (docs/critical.md): above it every orientation wedges and no plan
exists. The best certified margin found at each $\mu$ (the default plan and the margin frontier of the next
length) falls towards 0 as $\mu \to \mu^*$. A few points here; `benchmarks/plot_margin_mu.py` draws the full
curves of docs/margin-vs-mu.png.
""")
code(r"""
from exactgrasp.mechanics.bounds import mu_disk
from exactgrasp.planning.mu_range import margin_against_mu
from exactgrasp.plotting.planning import plot_margin_mu
curves = {}
for name in ("ellipse-3x2", "rectangle-2x1"):
    hp = convex_hull(load_builtin(name))
    ms = mu_disk(hp)
    msq = Fraction(str(ms))
    rows = margin_against_mu(hp, [msq * t for t in (Fraction(1, 10), Fraction(1, 2), Fraction(3, 4))], extra=1)
    curves[name] = (ms, rows)
    print(name, "mu* =", ms, [(str(r.mu), r.length, float(r.margin_lower_deg)) for r in rows])
plot_margin_mu(curves, "margin-vs-mu.png")
Image("margin-vs-mu.png")
""")

if __name__ == "__main__":
    CELLS.write(Path(__file__).resolve().parent / "06-robust-plans.ipynb")
