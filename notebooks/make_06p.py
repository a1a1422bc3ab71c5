#!/usr/bin/env python3
"""Generate notebooks/06p-push-grasp.ipynb (saved without outputs).

Usage: ``python notebooks/make_06p.py``.  Edit the cells here, not in the notebook
(tests/test_notebooks.py checks that the notebook matches this script).
"""
from __future__ import annotations

from pathlib import Path

import sys

sys.path.insert(0, str(Path(__file__).resolve().parent))
from nbcells import Cells  # noqa: E402  (notebooks/nbcells.py: shared by the generators)

CELLS = Cells()
md, code = CELLS.md, CELLS.code


md(r"""
# 06p — Push-grasps: the pie oriented modulo 360 degrees

Rao & Goldberg 1994, Figure 9: *"For the class of squeeze actions, we can only orient this part up to 180
degrees symmetry ... This ambiguity in final orientation can be resolved with push-grasp actions."*
A push-grasp (section 3, assumption 5; Brost 1988, Goldberg 1993): the **upper** jaw pushes first, the part
turns about its centre of mass the way that decreases its *radius function* (Mason's rule) until a local
minimum, then the lower jaw closes without turning it (docs/push-grasp.md).
""")
code(r"""
import mpmath
from exactgrasp import convex_hull, grasp_function
from exactgrasp.parts.builtin import load_builtin
from exactgrasp.parts.mass import centre_of_mass
from exactgrasp.mechanics.push import push_function
from exactgrasp.planning import plan
from exactgrasp.planning.push import plan_push_grasp, verify_mixed_plan, ActionKind
from exactgrasp.plotting.push import plot_radius_push, plot_push_plan
from IPython.display import Image
pie = convex_hull(load_builtin("pie-40"))
""")
md(r"""
## The centre of mass, exactly where it is algebraic, certified where it is not

The pie's arc is the rational curve $((1-u^2)/(1+u^2), 2u/(1+u^2))$, $|u| \le 3/17$: its area is the half
angle $a = 2\,\mathrm{atan}(3/17)$, transcendental. Green's theorem splits each moment into an exact part and
exact multiples of $\mathrm{atan}$ terms: $c_y = 0$ comes out exactly, $c_x = 2\sin a / (3a)$ as a certified ball.
""")
code(r"""
c = centre_of_mass(pie)
print("c_y exact:", c.y.is_exact(), c.y.const)
mpmath.mp.dps = 50
a = 2 * mpmath.atan(mpmath.mpf(3) / 17)
print("c_x ball (200 bits):", c.x.ball(200).str(40))
print("closed form 2 sin(a)/(3a):", mpmath.nstr(2 * mpmath.sin(a) / (3 * a), 40))
assert abs(mpmath.mpf(c.x.ball(200).mid().str(60, radius=False)) - 2 * mpmath.sin(a) / (3 * a)) < mpmath.mpf(10) ** -45
""")
md(r"""
## The radius function and the push function

Local maxima of $r$ are the push function's breakpoints (a corner straight above the centre of mass; the
two corners' are transcendental and known by exact brackets refined on demand), local minima its fixed points
(the two straight edges flat on the jaw, and the middle of the arc: exactly 90 degrees by symmetry).
""")
code(r"""
pf = push_function(pie)
for m, f in zip(pf.maxima, pf.minima):
    print(f"step from {m.degrees():9.4f} deg ({'exact ' + str(m.exact) if m.exact else 'bracketed'}) "
          f"-> fixed point {f.degrees():9.4f} deg = {f.exact}")
plot_radius_push(pie, pf, "pie-radius-push.png", title="pie-40: radius and push functions")
Image("pie-radius-push.png")
""")
md(r"""
## Squeezes alone: modulo 180 degrees only

Every squeeze map commutes with the half turn, so a start and its half turn stay 180 degrees apart.
""")
code(r"""
g = grasp_function(pie)
r = plan(g)
print("squeeze plan:", [f"{d:.3f}" for d in r.actions_deg], "period", r.period_deg)
ver = verify_mixed_plan(g, pf, r.actions, [ActionKind.SQUEEZE] * r.length)
print("read modulo 360, it leaves", [f"{p.degrees():.4f}" for p in ver.states[-1].points])
assert r.period_deg == 180.0 and not ver.ok and len(ver.states[-1].points) == 2
""")
md(r"""
## Mixed plan: oriented modulo 360 degrees, verified exactly
""")
code(r"""
res = plan_push_grasp(g, pf)
for a, k in zip(res.actions, res.action_kinds):
    print(f"{k:<10} {a.degrees():10.4f} deg  {a}")
print("final:", res.final, f"{res.final.degrees():.4f} deg modulo {res.period_deg} deg; verified", res.verified)
print("certified margin: >=", float(res.margin), "deg (every action may be off by that much)")
assert res.verified and res.period_deg == 360.0 and "push-grasp" in res.action_kinds and res.margin > 0
plot_push_plan(pie, pf, res, "pie-push-plan.png", title="pie-40: squeezes and push-grasps, modulo 360 deg")
Image("pie-push-plan.png")
""")

if __name__ == "__main__":
    CELLS.write(Path(__file__).resolve().parent / "06p-push-grasp.ipynb")
