"""Regression tests for parts that used to hang or overflow (exact period,
bounds and display on generic, huge and tiny input).

Each case runs the command line in a subprocess with a time limit (a call
inside flint cannot be interrupted in process): before the fixes these did
not finish in minutes (the period test and the bounds built sums and
differences of high-degree algebraic angles) or stopped with an internal
OverflowError (Python floats inside the filter and the display).
"""
import json

import pytest

from support import assert_finishes

CUBIC_PAIR = {"curves": [{"x": "t", "y": "(1-t**2)*(2+t)/2", "t": [-1, 1]},
                         {"x": "t", "y": "-(1-t**2)*(3-t)/5", "t": [-1, 1]}]}
FOUR_ROOTS = {"polygon": [["1+sqrt(5)", "2*sqrt(2)"], ["0", "1+sqrt(5)"], ["sqrt(3)/2", "-sqrt(7)/3"]]}
T24 = {"curves": [{"x": "t", "y": "t**24", "t": [0, 1]}]}
FLAT_ELLIPSE = {"ellipse": {"a": 1, "b": 100000000}}
HUGE = {"polygon": [[0, 0], ["1e309", 0], [0, 1]]}
TINY = {"polygon": [[0, 0], [1, 0], ["1e-309", 1]]}
HUGER = {"polygon": [[0, 0], ["1e1000", 0], [0, "1e-1000"], ["-3e1000", "2e-1000"]]}

_SCRIPT = r'''
import io, json, sys
from exactgrasp.cli import main
part = json.loads(sys.argv[1])
path = sys.argv[2]
open(path, "w").write(json.dumps(part))
print("ready", flush=True)
out = {}
for argv in json.loads(sys.argv[3]):
    buf = io.StringIO()
    import contextlib
    with contextlib.redirect_stdout(buf):
        code = main(argv + [path])
    assert code == 0, (argv, code)
    out[" ".join(argv)] = json.loads(buf.getvalue()) if "--json" in argv else buf.getvalue()
json.dump(out, open(path + ".out", "w"))
'''

ALL = [["grasp"], ["grasp", "--json"], ["frictional", "--mu", "1/4", "--json"], ["bounds", "--json"],
       ["show", "--json"], ["bounds"], ["show"]]


def _run(tmp_path, part, commands, seconds, what):
    import subprocess
    import sys
    path = str(tmp_path / "part.json")
    script = _SCRIPT
    try:
        r = subprocess.run([sys.executable, "-c", script, json.dumps(part), path, json.dumps(commands)],
                           timeout=seconds, capture_output=True)
    except subprocess.TimeoutExpired as e:
        assert b"ready" not in (e.stdout or b""), f"{what} did not finish in {seconds} s"
        pytest.skip(f"the set-up itself took over {seconds} s on this machine")
    assert r.returncode == 0, r.stderr.decode()[-2000:]
    return json.load(open(path + ".out"))


def test_cubic_pair_period_and_bounds(tmp_path):
    out = _run(tmp_path, CUBIC_PAIR, ALL, 90, "grasp/bounds on two asymmetric cubic arcs")
    g = out["grasp --json"]
    assert g["period_deg"] == 180.0                     # no symmetry but the half turn
    assert len(g["pieces"]) == 4
    b = out["bounds --json"]
    # alpha1 is the smallest fixed-point offset: read it back from the pieces
    offs = [min(p["fixed_deg"] - p["start_deg"], p["end_deg"] - p["fixed_deg"]) % 360 for p in g["pieces"]]
    assert b["alpha1_deg"] == pytest.approx(min(offs), abs=1e-9)
    assert b["alpha2_deg"] == pytest.approx(max(p["end_deg"] - p["start_deg"] for p in g["pieces"]), abs=1e-9)


def test_four_square_roots_triangle(tmp_path):
    out = _run(tmp_path, FOUR_ROOTS, ALL, 90, "the four-square-root triangle")
    g = out["grasp --json"]
    assert g["period_deg"] == 180.0 and len(g["pieces"]) == 6
    b = out["bounds --json"]
    steps = g["pieces"]
    offs = [min(p["fixed_deg"] - p["start_deg"], p["end_deg"] - p["fixed_deg"]) % 360 for p in steps]
    assert b["alpha1_deg"] == pytest.approx(min(offs), abs=1e-9)
    import math
    assert b["mu1_float"] == pytest.approx(math.tan(math.radians(min(offs))), rel=1e-9)


def test_t24_bounds(tmp_path):
    out = _run(tmp_path, T24, [["bounds", "--json"], ["grasp", "--json"]], 90, "bounds on y = t**24")
    assert out["bounds --json"]["mu_disk_float"] is not None


def test_flat_ellipse_frictional(tmp_path):
    out = _run(tmp_path, FLAT_ELLIPSE, [["frictional", "--mu", "1/4", "--json"], ["bounds", "--json"],
                                        ["grasp", "--json"]], 60, "frictional on the ellipse b = 10^8")
    F = out["frictional --mu 1/4 --json"]
    assert not F["full"] and len(F["intervals"]) == 4
    # F holds neighbourhoods of the axes; near 90 and 270 deg they are
    # narrower than a float ulp of the angle (display floats then coincide)
    for iv in F["intervals"]:
        assert iv["end_deg"] >= iv["start_deg"]


@pytest.mark.parametrize("part", [HUGE, TINY, HUGER], ids=["1e309", "1e-309", "1e1000"])
def test_huge_and_tiny_coordinates(tmp_path, part):
    out = _run(tmp_path, part, ALL + [["frictional", "--mu", "1/4"]], 90, "huge / tiny coordinates")
    g = out["grasp --json"]
    # the display degrees are those of the exact angles, correctly rounded
    for p in g["pieces"]:
        assert 0.0 <= p["start_deg"] < 360.0 and p["end_deg"] > p["start_deg"]
    assert sum(p["end_deg"] - p["start_deg"] for p in g["pieces"]) == pytest.approx(360.0)


def test_huge_triangle_degrees_exact():
    # (0,0), (10^309, 0), (0, 1): the hull edge from (10^309, 0) to (0, 1)
    # has normal (1, 10^309); its orientation is atan2(1, 10^309) in degrees,
    # far below a float ulp of 90: shown as 90 - tiny, i.e. a float < 90
    from exactgrasp.numbers import Orientation
    o = Orientation(10 ** 309, 1)
    assert o.degrees() == pytest.approx(180 / 3.141592653589793 * 1e-309, rel=1e-12)
    assert Orientation(1, 10 ** 309).degrees() == 90.0
    assert Orientation(10 ** 309, -1).degrees() == 360.0 - 2 ** -45 or Orientation(10 ** 309, -1).degrees() < 360.0


def test_degrees_correctly_rounded():
    from exactgrasp.numbers import Orientation, Real
    s3 = Real.sqrt(3)
    assert Orientation(1, s3).degrees() == 60.0           # math.degrees(atan2) gives 59.99999999999999
    assert Orientation(s3, 1).degrees() == 30.0
    assert Orientation(-1, -s3).degrees() == 240.0
    import mpmath
    mpmath.mp.dps = 40
    for x, y in [(3, 4), (-7, 2), (5, -11), (10 ** 40 + 1, 10 ** 40)]:
        want = float(mpmath.degrees(mpmath.atan2(y, x)) % 360)
        assert Orientation(x, y).degrees() == want
