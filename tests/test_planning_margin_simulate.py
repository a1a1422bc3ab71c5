"""Printed plans against physics: the degrees `exactgrasp plan` prints,
replayed through the pymunk squeeze that `exactgrasp simulate --plan` runs,
orient the part at every start of a 5-degree grid, also with every action
moved by +-margin/2 (docs/planning.md, "Margins"; docs/simulation.md).
Fast engine settings keep the run short; agreement is judged within 1 degree
(the simulation is a float cross-check, not a decision)."""
import importlib.util
import math
from fractions import Fraction

import pytest

from exactgrasp import convex_hull, grasp_function
from exactgrasp.numbers import Orientation
from exactgrasp.parts.builtin import load_builtin
from exactgrasp.planning import plan

needs_pymunk = pytest.mark.skipif(importlib.util.find_spec("pymunk") is None,
                                  reason="pymunk is not installed (pip install 'exactgrasp[simulate]')")


def _start(deg):
    t = Fraction(math.tan(math.radians(deg) / 2)).limit_denominator(10 ** 9)
    return Orientation(1 - t * t, 2 * t)


@needs_pymunk
def test_printed_plan_survives_pymunk_with_half_margin_errors(capsys):
    from exactgrasp.simulation.engine import SqueezeSettings
    from exactgrasp.simulation.replay import simulate
    from tests.support import run

    h = convex_hull(load_builtin("rectangle-2x1"))
    g = grasp_function(h)
    r = plan(g)
    assert r.margin.ok and r.margin_deg > 1
    m = r.margin_deg / 2
    # the CLI replays the printed degrees as given (one start, the real command)
    code, out, err = run(capsys, "simulate", "rectangle-2x1", "--start", "77",
                         "--plan", ",".join(repr(t) for t in r.actions_deg), "--halvings", "0", "--quiet")
    assert code == 0, err
    fast = SqueezeSettings(speed=0.2, halvings=0, dt=2e-3)
    final = r.final.degrees() % r.period_deg
    variants = [list(r.actions_deg), [a + m for a in r.actions_deg],
                [a + (m if i % 2 else -m) for i, a in enumerate(r.actions_deg)]]
    for k, acts in enumerate(variants):
        grid = range(0, 360, 5) if k == 0 else range(0, 360, 15)
        plan_acts = [(_start(a), a) for a in acts]
        for deg in grid:
            res = simulate(h, g, 0, _start(deg), float(deg), plan_acts, fast)
            got = res.steps[-1].simulated_deg % r.period_deg
            # the final orientation moves with the last action's error
            want = (final + (acts[-1] - r.actions_deg[-1])) % r.period_deg
            d = abs(got - want) % r.period_deg
            assert min(d, r.period_deg - d) < 1.0, (k, deg, got, want)
