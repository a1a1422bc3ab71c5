"""Figure 6's first step: a part A and its central symmetral B = (A - A)/2
have the same width function, hence the same grasp function (paper, section
3.1: "we first construct a symmetric ... part B, with the same grasp
function").  The width of A in direction n is h_A(n) + h_A(-n), and
h_B(n) = (h_A(n) + h_{-A}(n))/2 = (h_A(n) + h_A(-n))/2, so 2 h_B is that width.
"""
from __future__ import annotations

from fractions import Fraction

from ..errors import UnsupportedError
from ..parts.hull import convex_hull
from ..parts.model import PartSpec

__all__ = ["symmetral"]


def symmetral(spec: PartSpec, name=None) -> PartSpec:
    """B = (A - A)/2 for a polygonal part A (exact): the hull of all half
    differences of A's hull vertices (a Minkowski sum, by merging the two
    edge sequences).  Curved parts raise UnsupportedError."""
    hull = convex_hull(spec)
    if not hull.is_polygon:
        raise UnsupportedError("the symmetral of a curved part is not implemented (polygons only)")
    V = hull.vertices()  # counter-clockwise
    n = len(V)
    half = Fraction(1, 2)
    W = [(-x, -y) for x, y in V]
    # Minkowski sum of two convex polygons: start at the lowest vertices and
    # merge edges by angle (exact cross products)
    def low(P):
        return min(range(len(P)), key=lambda i: (P[i][1], P[i][0]))
    i0, j0 = low(V), low(W)
    out = []
    i = j = 0
    while i < n or j < n:
        a, b = V[(i0 + i) % n], W[(j0 + j) % n]
        out.append(((a[0] + b[0]) * half, (a[1] + b[1]) * half))
        ea = (V[(i0 + i + 1) % n][0] - a[0], V[(i0 + i + 1) % n][1] - a[1])
        eb = (W[(j0 + j + 1) % n][0] - b[0], W[(j0 + j + 1) % n][1] - b[1])
        c = ea[0] * eb[1] - ea[1] * eb[0]
        if j >= n or (i < n and c > 0):
            i += 1
        elif i >= n or c < 0:
            j += 1
        else:
            i += 1
            j += 1
    pts = tuple(tuple(int(c) if isinstance(c, Fraction) and c.denominator == 1 else c for c in p) for p in out)
    return PartSpec(name or f"{spec.name}-symmetral", points=pts)
