"""Stress family: seeded random parts of up to 8 rational arcs of degree up
to 3 (with and without extra points) through grasp, frictional, bounds and
show, each part in a subprocess with a time limit: no crash, no hang, and
agreement with the 50-digit mpmath cross-check
(:mod:`exactgrasp.mechanics.crosscheck`).

Every part comes from :func:`random_part` (one seed replays one part).  The
default run checks a few seeds; ``EXACTGRASP_STRESS=N`` checks N seeds.
A clean one-line refusal of a curve that cannot be split into convex pieces
yet ("could not split", a singular point at an irrational parameter) is
accepted as a refusal, not counted as a crash.
"""
import json
import os
import random
import subprocess
import sys
from fractions import Fraction

import pytest

N_SEEDS = int(os.environ.get("EXACTGRASP_STRESS", "6"))
LIMIT = 60.0   # seconds per part, all commands (machine shared: generous)


def random_part(seed: int) -> dict:
    """A random part file: 1 to 8 rational arcs of degree <= 3 (polynomial
    cubics/quadratics or rational circle arcs), optionally a few points."""
    rng = random.Random(seed)

    def q(lo, hi, den=6):
        return Fraction(rng.randint(lo * den, hi * den), den)
    curves = []
    for _ in range(rng.randint(1, 8)):
        kind = rng.choice(["poly", "poly", "circle"])
        cx, cy = q(-3, 3), q(-3, 3)
        if kind == "circle":
            r = q(1, 3)
            a = q(-2, 1)
            b = a + q(1, 2)
            curves.append({"x": f"{cx} + {r}*(1-t**2)/(1+t**2)", "y": f"{cy} + 2*{r}*t/(1+t**2)",
                           "t": [str(a), str(b)]})
        else:
            deg = rng.randint(2, 3)
            xs = [cx, q(-2, 2)] + [q(-1, 1) for _ in range(deg - 1)]
            ys = [cy, q(-2, 2)] + [q(-1, 1) for _ in range(deg - 1)]
            if xs[1] == 0 and ys[1] == 0:
                xs[1] = Fraction(1)
            X = " + ".join(f"({c})*t**{k}" for k, c in enumerate(xs))
            Y = " + ".join(f"({c})*t**{k}" for k, c in enumerate(ys))
            a = q(-1, 0)
            curves.append({"x": X, "y": Y, "t": [str(a), str(a + q(1, 2))]})
    part = {"name": f"stress-{seed}", "curves": curves}
    if rng.random() < 0.5:
        part["points"] = [[str(q(-4, 4)), str(q(-4, 4))] for _ in range(rng.randint(1, 4))]
    return part


_SCRIPT = r'''
import json, sys, io, contextlib
from fractions import Fraction
from exactgrasp.errors import ExactGraspError
from exactgrasp.parts.loader import part_from_dict
from exactgrasp.parts.hull import convex_hull
from exactgrasp.mechanics.grasp import grasp_function
from exactgrasp.mechanics.friction import frictional_orientations
from exactgrasp.mechanics.bounds import theorem3_bounds
from exactgrasp.mechanics.crosscheck import crosscheck_frictional, mp_diameter
import mpmath
part = json.loads(sys.argv[1])
print("ready", flush=True)
try:
    spec = part_from_dict(part)
    hull = convex_hull(spec)
except ExactGraspError as e:
    msg = str(e)
    assert "\n" not in msg
    print(json.dumps({"refused": msg}))
    sys.exit(0)
g = grasp_function(hull)
js = g.to_json()
per = g.period_degrees()
mu = Fraction(1, 4)
F = frictional_orientations(hull, mu)
F.to_json()
rep = crosscheck_frictional(hull, F, mu, digits=50)
assert rep.ok, rep
B = theorem3_bounds(hull, g)
B.to_json()
# the fixed points are local minima of d and the step ends local maxima (50 digits)
mpmath.mp.dps = 50
d = mp_diameter(hull)
rad = lambda o: mpmath.mpf(o.angle_ball(200).mid().str(60, radius=False))
for p in g.steps():
    b, a, c = rad(p.fixed), rad(p.start), rad(p.end)
    assert d(b) <= d(a) + mpmath.mpf(10) ** -30 and d(b) <= d(c) + mpmath.mpf(10) ** -30
print(json.dumps({"pieces": len(g.pieces), "period": per, "F": len(F.intervals), "samples": rep.n_samples}))
'''


def _run_part(part, seconds=LIMIT):
    try:
        r = subprocess.run([sys.executable, "-c", _SCRIPT, json.dumps(part)], timeout=seconds,
                           capture_output=True)
    except subprocess.TimeoutExpired as e:
        assert b"ready" not in (e.stdout or b""), f"part {part['name']} did not finish in {seconds} s: {part}"
        pytest.skip("the set-up itself was too slow on this machine")
    assert r.returncode == 0, f"{part['name']}: {r.stderr.decode()[-3000:]}\n{json.dumps(part)}"
    return json.loads(r.stdout.decode().splitlines()[-1])


def _acceptable_refusal(msg):
    return "could not split" in msg or "singular point" in msg


@pytest.mark.parametrize("seed", range(N_SEEDS))
def test_random_curved_part(seed):
    out = _run_part(random_part(seed))
    if "refused" in out:
        assert _acceptable_refusal(out["refused"]), out
        return
    assert out["pieces"] >= 1
    assert out["period"] in (0.0, 360.0) or 360.0 % out["period"] == 0


def test_random_parts_cli(tmp_path):
    """A few CLI calls on random parts: exit 0 (or a clean one-line refusal, exit 2)."""
    for seed in (100, 101):
        path = tmp_path / f"p{seed}.json"
        path.write_text(json.dumps(random_part(seed)))
        for argv in (["grasp", "--json"], ["frictional", "--mu", "1/3", "--json"], ["bounds", "--json"],
                     ["show", "--json"]):
            try:
                r = subprocess.run([sys.executable, "-m", "exactgrasp", *argv, str(path)], timeout=LIMIT,
                                   capture_output=True)
            except subprocess.TimeoutExpired:
                pytest.fail(f"{argv} on seed {seed} did not finish in {LIMIT} s")
            err = r.stderr.decode()
            if r.returncode == 2:
                assert len(err.splitlines()) == 1 and _acceptable_refusal(err), err
                break
            assert r.returncode == 0, (argv, seed, err)
            json.loads(r.stdout.decode())
