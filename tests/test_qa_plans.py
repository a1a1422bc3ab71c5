"""QA: plans replayed by hand and an independent exact search for the shortest plan.

The replay pushes exact rational starts through the printed plan with the
library's grasp function only (psi -> phi + Gamma(psi - phi)); the search is
a separate breadth-first search over point-mass states written here, not the
planner's, on step functions of seeded random rational polygons.
"""
import json
import math
import random
from fractions import Fraction as Q

import pytest

from exactgrasp import convex_hull, grasp_function
from exactgrasp.numbers import Orientation
from exactgrasp.numbers.orientation import ccw_between
from exactgrasp.parts.expr import parse_orientation
from exactgrasp.parts.loader import part_from_dict
from exactgrasp.planning import plan

from support import run


def random_polygon(seed):
    r = random.Random(seed)
    n = r.randint(3, 9)
    angs = sorted(r.uniform(0, 2 * math.pi) for _ in range(n))
    return [[str(Q(round(r.uniform(0.5, 1) * math.cos(a) * 997), 997)),
             str(Q(round(r.uniform(0.5, 1) * math.sin(a) * 991), 991))] for a in angs]


def canon(o):  # modulo 180 degrees
    return o if o.half() == 0 else o.plus_pi()


def rational_inside(a, b):
    da, span = a.degrees(), (b.degrees() - a.degrees()) % 360 or 180.0
    m = math.radians(da + span / 2)
    for den in (10**3, 10**6, 10**9, 10**12):
        o = Orientation(Q(math.cos(m)).limit_denominator(den), Q(math.sin(m)).limit_denominator(den))
        if o != a and o != b and ccw_between(a, o, b):
            return o
    raise AssertionError("no rational direction found")


def shortest_plan_length(g, bound):
    """Shortest plan length of a step function with period 180 (None if > bound)."""
    state = frozenset(canon(p.fixed) for p in g.pieces if p.kind == "step")
    if len(state) == 1:
        return 1
    level, seen = {state}, {state}
    starts = [p.start for p in g.pieces]
    for length in range(2, bound + 1):
        nxt = set()
        for st in level:
            cuts = sorted({canon(p - s) for p in st for s in starts}, key=lambda o: o.degrees())
            acts = cuts + [rational_inside(cuts[i], cuts[(i + 1) % len(cuts)] if len(cuts) > 1 else
                                           cuts[0].plus_pi()) for i in range(len(cuts))]
            for phi in acts:
                ns = frozenset(canon(phi + g(p - phi)) for p in st)
                if len(ns) == 1:
                    return length
                if ns not in seen:
                    seen.add(ns)
                    nxt.add(ns)
        level = nxt
    return None


@pytest.mark.parametrize("seed", [0, 1, 3, 6, 7, 8, 10, 11, 16, 20])
def test_plan_of_random_polygon_replays_and_is_shortest(capsys, tmp_path, seed):
    part = {"name": f"qa{seed}", "polygon": random_polygon(seed)}
    f = tmp_path / "p.json"
    f.write_text(json.dumps(part))
    code, out, err = run(capsys, "plan", str(f), "--json")
    assert code == 0, err
    d = json.loads(out)
    hull = convex_hull(part_from_dict(part))
    g = grasp_function(hull)
    assert d["feasible"] and d["verified"] and d["period_deg"] == 180.0
    n = len(hull.vertices())
    assert 1 <= d["length"] <= 2 * n - 1
    # replay the printed exact strings by hand on exact rational starts
    acts = [parse_orientation(a) for a in d["actions"]]
    final = parse_orientation(d["final"])
    rng = random.Random(seed)
    for _ in range(60):
        psi = Orientation(rng.randint(-10**9, 10**9), rng.randint(-10**9, 10**9))
        for phi in acts:
            psi = phi + g(psi - phi)
        assert canon(psi) == canon(final)
    # an independent exact search agrees on the shortest length
    if all(p.kind == "step" for p in g.pieces) and len(g.pieces) <= 8:
        assert shortest_plan_length(g, d["length"]) == d["length"]
        assert d["optimal"] is True
