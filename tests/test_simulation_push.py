"""Push-grasps in the physics engine (exactgrasp/simulation/push_engine.py,
push_replay.py): the pie of Figure 9 pushed from a grid of starts lands where
the exact push function says, within the project's simulation tolerance
(0.5 degrees; the simulation never decides anything), and a plan with
push-grasps replays step by step."""
import json

import pytest

pytest.importorskip("pymunk")

from exactgrasp import Orientation, convex_hull, grasp_function  # noqa: E402
from exactgrasp.mechanics.push import push_function  # noqa: E402
from exactgrasp.parts.builtin import load_builtin  # noqa: E402
from exactgrasp.planning.push import PushGraspAction, plan_push_grasp  # noqa: E402
from exactgrasp.simulation.engine import angle_difference_deg  # noqa: E402
from exactgrasp.simulation.outline import simulation_polygon  # noqa: E402
from exactgrasp.simulation.push_engine import push_grasp  # noqa: E402
from exactgrasp.simulation.push_replay import near_direction, simulate_mixed  # noqa: E402

TOL = 0.5


@pytest.fixture(scope="module")
def pie():
    h = convex_hull(load_builtin("pie-40"))
    return h, push_function(h)


def test_pie_push_grid(pie):
    h, pf = pie
    pa = PushGraspAction(pf)
    poly = simulation_polygon(h)
    maxima = [m.degrees() for m in pf.maxima]
    checked = 0
    for k in range(36):
        start = 10 * k + 3.7
        if min(angle_difference_deg(start, m) for m in maxima) < TOL:
            continue                      # next to an unstable equilibrium the outcome is sensitive
        run = push_grasp(poly.verts, start, 0.0)
        assert run.settled and not run.escaped
        exact = pa.single(near_direction(start), Orientation(1, 0)).degrees()
        assert angle_difference_deg(run.push_deg, exact) <= TOL, (start, run.push_deg, exact)
        assert angle_difference_deg(run.final_deg, exact) <= TOL   # the closing jaw does not turn it
        checked += 1
    assert checked >= 30


def test_pie_plan_replays(pie):
    h, pf = pie
    g = grasp_function(h)
    res = plan_push_grasp(g, pf)
    for start in (0.0, 77.0, 180.0, 257.0):
        r = simulate_mixed(h, g, start, res.actions_deg, res.action_kinds)
        assert r.agrees, [s.to_json() for s in r.steps]
        assert angle_difference_deg(r.final_deg, res.final.degrees()) <= TOL


def test_cli_simulate_kinds(capsys):
    from exactgrasp.cli import main
    assert main(["simulate", "pie-40", "--start", "77", "--plan", "0,90", "--kinds", "push-grasp,squeeze",
                 "--json", "--quiet"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert [s["kind"] for s in out["steps"]] == ["push-grasp", "squeeze"] and out["agrees"]


@pytest.mark.parametrize("argv,needle", [
    (["--plan", "0,90", "--kinds", "push-grasp"], "1 kinds for 2 actions"),
    (["--plan", "0", "--kinds", "poke"], "not an action kind"),
    (["--kinds", "squeeze"], "--kinds needs --plan"),
    (["--plan", "0", "--kinds", "push-grasp", "--mu", "1/4"], "zero friction only"),
])
def test_cli_simulate_kinds_errors(capsys, argv, needle):
    from exactgrasp.cli import main
    assert main(["simulate", "pie-40", "--start", "77", "--quiet"] + argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and needle in err[0]
