"""parts/envelope: the support-envelope pieces shared by hull and circles,
below both (no import cycle).  That no module outside the number floor
imports python-flint is checked package-wide in tests/test_architecture.py."""
import ast
import pathlib

from exactgrasp.numbers import Orientation
from exactgrasp.parts.envelope import SupportPiece, locate, overlap, restrict, splice_run
from exactgrasp.parts.hull import Vertex, convex_hull
from exactgrasp.parts.loader import part_from_dict

PARTS = pathlib.Path(__file__).resolve().parents[1] / "exactgrasp" / "parts"


def _imports(path):
    tree = ast.parse(path.read_text())
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            mod = node.module or ""
            out.add(("." * node.level) + mod)
            out |= {("." * node.level) + (mod + "." if mod else "") + a.name for a in node.names}
    return out


def test_no_cycle_between_hull_and_circles():
    assert not any("hull" in m for m in _imports(PARTS / "circles.py"))
    env = _imports(PARTS / "envelope.py")
    assert not any("hull" in m or "circles" in m for m in env)


def test_locate_and_overlap_on_a_square_envelope():
    hull = convex_hull(part_from_dict({"polygon": [[0, 0], [2, 0], [2, 2], [0, 2]]}))
    env = list(hull.pieces)
    assert all(isinstance(p, SupportPiece) for p in env)
    for k, p in enumerate(env):
        mid = p.start + Orientation(100, 1)  # a hair past the start
        assert locate(env, mid) == k
    a, b = Orientation(1, 0), Orientation(0, 1)
    c, d = Orientation(1, 1), Orientation(-1, 1)
    lo, hi = overlap(a, b, c, d)
    assert lo == c and hi == b
    assert overlap(a, b, Orientation(-1, 0), Orientation(0, -1)) == (None, None)


def test_restrict_and_splice_keep_the_cyclic_order():
    v = [Vertex(0, 0), Vertex(1, 0), Vertex(1, 1)]
    o = [Orientation(1, 0), Orientation(0, 1), Orientation(-1, 0)]
    env = [SupportPiece(v[0], o[0], o[1]), SupportPiece(v[1], o[1], o[2]), SupportPiece(v[2], o[2], o[0])]
    half = restrict(env[1], o[1], Orientation(-1, 1))
    assert half.start == o[1] and half.end == Orientation(-1, 1) and half.feature is v[1]
    rest = restrict(env[1], Orientation(-1, 1), o[2])
    out = splice_run(env, 1, [[half, rest]])
    assert [p.start for p in out] == [o[0], o[1], Orientation(-1, 1), o[2]]
