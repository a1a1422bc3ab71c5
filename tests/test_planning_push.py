"""Plans mixing squeezes and push-grasps (exactgrasp/planning/push.py): the pie
of Figure 9 oriented modulo 360 degrees (squeezes alone orient it only up to
180), random asymmetric polygons oriented modulo 360, each plan verified by
exact propagation and replayed on a grid of starts by an independent float
model (descents of the diameter and radius functions on the outline)."""
import json
import math
import random
from fractions import Fraction

import numpy as np
import pytest

from exactgrasp import Orientation, PartSpec, convex_hull, grasp_function
from exactgrasp.mechanics.push import push_function
from exactgrasp.parts.builtin import load_builtin
from exactgrasp.planning import plan
from exactgrasp.planning.push import ActionKind, PushGraspAction, plan_push_grasp, verify_mixed_plan
from exactgrasp.planning.state import State


def outline(hull, per_arc=2000):
    pts = []
    for item in hull.boundary():
        if item[0] == "vertex":
            pts.append((float(item[1][0]), float(item[1][1])))
        else:
            _, g, t0, t1 = item
            a, b = float(t0), float(t1)
            pts += [g.arc.point_float(a + (b - a) * k / per_arc) for k in range(per_arc + 1)]
    return pts


def float_model(hull):
    """Independent float squeeze (descent of the diameter d) and push
    (descent of the radius r about the float centroid) on outline samples."""
    pts = outline(hull)
    A = cx = cy = 0.0
    for (x0, y0), (x1, y1) in zip(pts, pts[1:] + pts[:1]):
        w = x0 * y1 - x1 * y0
        A += w / 2
        cx += (x0 + x1) * w / 6
        cy += (y0 + y1) * w / 6
    cx, cy = cx / A, cy / A
    X = np.array([x - cx for x, _ in pts])
    Y = np.array([y - cy for _, y in pts])

    def r(t):
        return float(np.max(X * math.sin(t) + Y * math.cos(t)))

    def d(t):
        ys = X * math.sin(t) + Y * math.cos(t)
        return float(ys.max() - ys.min())

    def descend(f, th):
        """Monotone descent with steps of at most 0.005 rad (it cannot jump a
        basin unless it starts within that of a maximum), down to 1e-8 rad."""
        h = 1e-6
        f0 = f(th)
        if f(th + h) < f0:
            sgn = 1
        elif f(th - h) < f0:
            sgn = -1
        else:
            return th
        step, cur = h, f0
        while step > 1e-9:
            for d in (sgn, -sgn):          # an overshoot past the minimum comes back
                v = f(th + d * step)
                if v < cur:
                    th, cur, sgn = th + d * step, v, d
                    step = min(step * 2, 0.005)
                    break
            else:
                step /= 2
        return th

    def run(psi_deg, actions, kinds):
        psi = math.radians(psi_deg)
        for phi, k in zip(actions, kinds):
            f = d if k == "squeeze" else r
            psi = math.radians(phi) + descend(f, psi - math.radians(phi))
        return math.degrees(psi) % 360.0
    return run


def _dist(a, b):
    x = (a - b) % 360.0
    return min(x, 360.0 - x)


def _grid_check(hull, result, step=5, tol=0.2):
    run = float_model(hull)
    acts = result.actions_deg
    final = result.final.degrees()
    bad = [psi for psi in range(0, 360, step)
           if _dist(run(psi + 0.37, acts, result.action_kinds), final) > tol]
    return bad


def _exact_grid(sq, pa, result, step=5):
    """Single starts through the exact maps (rational directions near the grid)."""
    out = []
    for k in range(0, 360, step):
        a = math.radians(k + 0.37)
        psi = Orientation(Fraction(math.cos(a)).limit_denominator(10 ** 9), Fraction(math.sin(a)).limit_denominator(10 ** 9))
        for phi, kind in zip(result.actions, result.kinds):
            psi = (sq.g(psi - phi) + phi) if kind is ActionKind.SQUEEZE else pa.single(psi, phi)
        out.append(psi)
    return out


def test_pie_oriented_modulo_360():
    h = convex_hull(load_builtin("pie-40"))
    g = grasp_function(h)
    # squeezes alone: period 180, as the paper's Figure 9 says
    r_sq = plan(g)
    assert r_sq.feasible and r_sq.period_deg == 180.0
    pf = push_function(h)
    res = plan_push_grasp(g, pf)
    assert res.feasible and res.verified and res.period_deg == 360.0 and res.copies == 1
    assert ActionKind.PUSH_GRASP in res.kinds
    assert len(res.action_kinds) == res.length
    ver = verify_mixed_plan(g, pf, res.actions, res.kinds)
    assert ver.ok and ver.final == res.final
    # exact single starts, a grid of them, all end at the one final orientation
    from exactgrasp.planning.verify import as_action_map
    ends = _exact_grid(as_action_map(g), PushGraspAction(pf), res)
    assert all(e == res.final for e in ends)
    # the independent float model agrees on every grid start
    assert _grid_check(h, res) == []


def test_squeezes_alone_leave_the_pie_two_orientations():
    h = convex_hull(load_builtin("pie-40"))
    g = grasp_function(h)
    r_sq = plan(g)
    # the squeeze plan, read modulo 360, leaves psi and psi + 180 apart
    ver = verify_mixed_plan(g, push_function(h), r_sq.actions, [ActionKind.SQUEEZE] * r_sq.length)
    assert not ver.ok and len(ver.states[-1].points) == 2


def test_push_grasps_alone_orient_a_triangle():
    h = convex_hull(PartSpec("t", points=((0, 0), (4, 0), (1, 3))))
    res = plan_push_grasp(grasp_function(h), push_function(h), allow_squeeze=False)
    assert res.feasible and set(res.kinds) == {ActionKind.PUSH_GRASP} and res.period_deg == 360.0
    assert _grid_check(h, res) == []


def _random_polygon(seed, n):
    rnd = random.Random(seed)
    pts = []
    for k in range(n):
        a = 2 * math.pi * (k + rnd.random() * 0.8) / n
        rr = rnd.uniform(0.5, 1.5)
        pts.append((Fraction(round(rr * math.cos(a) * 1000), 1000), Fraction(round(rr * math.sin(a) * 1000), 1000)))
    return convex_hull(PartSpec(f"r{seed}", points=tuple(pts)))


@pytest.mark.parametrize("seed", range(6))
def test_random_asymmetric_polygons_modulo_360(seed):
    h = _random_polygon(seed, 5 + seed % 3)
    g = grasp_function(h)
    pf = push_function(h)
    res = plan_push_grasp(g, pf)
    assert res.feasible and res.verified and res.period_deg == 360.0
    assert res.optimal       # step functions with exact classes: the search is complete over open classes
    from exactgrasp.planning.verify import as_action_map
    assert all(e == res.final for e in _exact_grid(as_action_map(g), PushGraspAction(pf), res))
    assert _grid_check(h, res) == []


def test_square_keeps_its_symmetry():
    h = convex_hull(PartSpec("sq", points=((0, 0), (1, 0), (1, 1), (0, 1))))
    res = plan_push_grasp(grasp_function(h), push_function(h))
    assert res.feasible and res.copies == 4 and res.period_deg == 90.0


def test_disk_is_refused():
    from exactgrasp.errors import ExactGraspError
    h = convex_hull(load_builtin("disk"))
    with pytest.raises(ExactGraspError):
        plan_push_grasp(grasp_function(h), push_function(h))


def test_cli_push_grasp_json(capsys):
    from exactgrasp.cli import main
    assert main(["plan", "pie-40", "--push-grasp", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["period_deg"] == 360.0 and out["verified"] and out["feasible"]
    assert len(out["action_kinds"]) == out["length"] == len(out["actions"])
    assert set(out["action_kinds"]) <= {"squeeze", "push-grasp"} and "push-grasp" in out["action_kinds"]
    assert out["pushing_jaw"] == "upper"
    assert out["centre_of_mass"]["exact"] is None and out["centre_of_mass"]["certified"]


def test_cli_push_grasp_text(capsys):
    from exactgrasp.cli import main
    assert main(["plan", "triangle", "--push-grasp"]) == 0
    text = capsys.readouterr().out
    assert "push-grasp" in text and "modulo 360 deg" in text and "centre of mass: (11/6, 1)" in text


def test_beam_fallback_finds_a_verified_plan():
    # a near-regular 10-gon: long plans; a tiny exact budget forces the beam search
    rnd = random.Random(10)
    pts = []
    for k in range(10):
        a = 2 * math.pi * (k + rnd.random() * 0.8) / 10
        rr = 1 + 0.05 * rnd.random()
        pts.append((Fraction(round(rr * math.cos(a) * 10 ** 6), 10 ** 6), Fraction(round(rr * math.sin(a) * 10 ** 6), 10 ** 6)))
    h = convex_hull(PartSpec("p10", points=tuple(pts)))
    g, pf = grasp_function(h), push_function(h)
    res = plan_push_grasp(g, pf, max_nodes=30, intervals=False)
    assert res.feasible and res.verified and "beam" in res.algorithm
    # the beam's plan is optimal only when the A' bound (enclosures) meets its length
    assert res.lower_bound is not None and res.optimal == (res.lower_bound == res.length)
    assert not res.optimal or "Algorithm A'" in res.optimality
    assert verify_mixed_plan(g, pf, res.actions, res.kinds).ok
    assert _grid_check(h, res) == []
    # the mixed Algorithm A: proven shortest, never longer than the beam's plan
    best = plan_push_grasp(g, pf)
    assert best.optimal and best.lower_bound == best.length <= res.length and "Algorithm A" in best.algorithm
    assert _grid_check(h, best) == []


def _perturbed(actions, eps_deg, rnd):
    out = []
    for a in actions:
        t = a.radians() + math.radians(rnd.uniform(-eps_deg, eps_deg))
        out.append(Orientation(Fraction(math.cos(t)).limit_denominator(10 ** 12),
                               Fraction(math.sin(t)).limit_denominator(10 ** 12)))
    return out


@pytest.mark.parametrize("part", ["pie-40", "triangle", "rectangle-2x1"])
def test_certified_margin_survives_perturbations(part):
    h = convex_hull(load_builtin(part))
    g, pf = grasp_function(h), push_function(h)
    res = plan_push_grasp(g, pf)
    assert res.margin is not None and res.margin > 0
    eps = float(res.margin) * (1 - 1e-6)
    rnd = random.Random(7)
    for _ in range(25):
        acts = _perturbed(res.actions, eps, rnd)
        assert verify_mixed_plan(g, pf, acts, res.kinds).ok


def test_margin_in_json(capsys):
    from exactgrasp.cli import main
    assert main(["plan", "pie-40", "--push-grasp", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["margin_kind"] == "certified lower bound" and Fraction(out["margin"]) > 0
    assert abs(float(Fraction(out["margin"])) - out["margin_deg"]) < 1e-12


def test_knife_edge_action_has_no_margin():
    from exactgrasp.planning.push import certified_margin
    h = convex_hull(PartSpec("t", points=((0, 0), (4, 0), (1, 3))))
    g, pf = grasp_function(h), push_function(h)
    res = plan_push_grasp(g, pf)
    p = res.states[0].points[0]
    edge = p - pf.maxima[0].exact           # a point of the first state lands exactly on a breakpoint
    cert = certified_margin(g, pf, [res.actions[0], edge], [ActionKind.PUSH_GRASP, ActionKind.PUSH_GRASP])
    assert cert.lower_deg == 0


@pytest.mark.parametrize("argv,needle", [
    (["plan", "disk", "--push-grasp"], "disk: push-grasp: the radius function is constant"),
    (["plan", "pie-40", "--push-grasp", "--via-dual"], "--via-dual is not available with --push-grasp"),
])
def test_cli_push_grasp_errors(capsys, argv, needle):
    from exactgrasp.cli import main
    assert main(argv) == 2
    cap = capsys.readouterr()
    err = cap.err.strip().splitlines()
    assert cap.out == "" and len(err) == 1 and needle in err[0]


def test_cli_push_grasp_nondeterministic_squeezes(capsys):
    from exactgrasp.cli import main
    assert main(["plan", "rectangle-2x1", "--push-grasp", "--model", "nondeterministic", "--mu", "1/10",
                 "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["feasible"] and out["verified"] and out["model"] == "nondeterministic"


def test_printed_decimals_are_safe():
    """The printed degrees are short decimals within the stated tolerance of
    the exact actions (checked at 50 digits with mpmath, independently of the
    ball certificate), the stated margin of the decimals is the exact margin
    minus that tolerance, and the independent float model orients the pie from
    every grid start with every printed action moved by +-0.9 of it."""
    import mpmath
    h = convex_hull(load_builtin("pie-40"))
    g, pf = grasp_function(h), push_function(h)
    res = plan_push_grasp(g, pf)
    assert res.typed_degrees and len(res.typed_degrees) == res.length
    def mp(v):  # the pie's actions are rational directions
        v = Fraction(v)
        return mpmath.mpf(v.numerator) / v.denominator
    with mpmath.workdps(50):
        for q, a in zip(res.typed_degrees, res.actions):
            assert (q * 1000).denominator == 1                       # at most 3 decimals
            exact = mpmath.degrees(mpmath.atan2(mp(a.y), mp(a.x)))
            gap = abs(((mp(q) - exact) + 180) % 360 - 180)
            assert gap <= mp(res.typed_tol)
    assert res.margin_lower_deg == res.margin - res.typed_tol > 0
    run = float_model(h)
    m = 0.9 * float(res.margin_lower_deg)
    final = res.final.degrees()
    for signs in ((1, 1, 1, 1), (-1, -1, -1, -1), (1, -1, 1, -1), (-1, 1, -1, 1))[: 2 ** res.length]:
        acts = [d + s * m for d, s in zip(res.actions_deg, signs)]
        bad = [psi for psi in range(0, 360, 10)
               if _dist(run(psi + 0.37, acts, res.action_kinds), final) > 0.2 + m]
        assert bad == [], (signs, bad)
