"""The polygon the physics engine squeezes (paper, section 1.1: only the
convex hull matters).

A polygonal hull with rational vertices is simulated as it is.  A curved
hull is replaced by an inscribed polygon: each arc piece of the hull boundary
(:meth:`~exactgrasp.parts.hull.Hull.boundary`) is sampled at rational
parameters, so that every sample is an exact rational point *on* the curve,
chosen so that the tangent turns by about ``facet_deg`` from one sample to the
next; the polygon is the exact convex hull of the samples and the hull's
vertices.  A circular arc (the "arcs" part-file form) is sampled in floats
``facet_deg`` apart and rounded to rationals within about 1e-9 of the
circle (simulation is float anyway); the sampled polygon is still exact
once rounded, so its own grasp maps are exact.  Because it is an exact rational polygon, the library can compute
its own grasp maps exactly, which separates the engine's error from the
sampling error (docs/simulation.md).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction

from ..parts.hull import Hull, convex_hull
from ..parts.model import PartSpec

__all__ = ["SimPolygon", "simulation_polygon"]

_OVERSAMPLE = 4096
_DEN = 10 ** 9


@dataclass(frozen=True)
class SimPolygon:
    """The simulated polygon.

    ``hull`` is its exact hull (the part's own hull when ``is_part``), and
    ``verts`` its counter-clockwise float vertices centred at the centroid
    and divided by ``radius`` (the largest centroid-vertex distance), as the
    engine takes them; ``centroid`` and ``radius`` are in the units of the
    part's display scale (:func:`exactgrasp.display.display_scale`: the
    part's own units unless its coordinates pass 1e100 or 1e-100).  ``is_part`` says the polygon is the part itself (a
    polygon with rational vertices), so no sampling error arises; ``kind``
    is "part", "rounded" (a polygon whose irrational vertices were rounded to
    rationals within about 1e-9) or "sampled" (a curved hull).
    """

    hull: Hull
    verts: tuple
    radius: float
    centroid: tuple
    is_part: bool
    kind: str = "part"

    @property
    def n_vertices(self) -> int:
        return len(self.verts)


def _rational(v) -> Fraction:
    if isinstance(v, (int, Fraction)):
        return Fraction(v)
    return Fraction(float(v)).limit_denominator(_DEN)


def _arc_samples(geom, t_from, t_to, facet_deg):
    """Rational parameters strictly inside (or at rational ends of) the arc,
    about ``facet_deg`` of tangent turning apart."""
    a, b = float(t_from), float(t_to)
    arc = geom.arc
    dense = [arc.point_float(a + (b - a) * k / _OVERSAMPLE) for k in range(_OVERSAMPLE + 1)]
    chosen = [0]
    last, acc = None, 0.0
    step = math.radians(facet_deg)
    for k in range(1, _OVERSAMPLE + 1):
        p, q = dense[k - 1], dense[k]
        d = math.atan2(q[1] - p[1], q[0] - p[0])
        if last is not None:
            acc += abs((d - last + math.pi) % (2 * math.pi) - math.pi)
            if acc >= step:
                chosen.append(k - 1)
                acc = 0.0
        last = d
    chosen.append(_OVERSAMPLE)
    lo, hi = min(a, b), max(a, b)
    out = []
    for k in chosen:
        if k == 0 and isinstance(t_from, (int, Fraction)):
            t = Fraction(t_from)
        elif k == _OVERSAMPLE and isinstance(t_to, (int, Fraction)):
            t = Fraction(t_to)
        else:
            x = a + (b - a) * k / _OVERSAMPLE
            # keep irrational ends inside the piece: nudge inwards, then rationalise
            x = min(max(x, lo + 1e-9 * (hi - lo)), hi - 1e-9 * (hi - lo))
            t = Fraction(x).limit_denominator(_DEN)
            if not (lo <= float(t) <= hi):
                continue
        out.append(arc.point(t))
    return out


def _circle_samples(arc, start, end, facet_deg):
    """Float points of the circle arc's part on the hull (jaw orientations
    [start, end), contact ``centre + r n(theta)``), ``facet_deg`` apart in
    normal direction, end-points included.  Display grade: after rounding
    to rationals they lie within about 1e-9 of the circle, not exactly on it
    (a circle with an irrational radius has few rational points)."""
    a = start.radians()
    span = (end.radians() - a) % (2 * math.pi)
    k = max(2, math.ceil(math.degrees(span) / facet_deg))
    return [arc.point_float(a + span * i / k) for i in range(k + 1)]


def _centroid(pts):
    area = cx = cy = 0.0
    for (x0, y0), (x1, y1) in zip(pts, pts[1:] + pts[:1]):
        c = x0 * y1 - x1 * y0
        area += c
        cx += (x0 + x1) * c
        cy += (y0 + y1) * c
    return cx / (3 * area), cy / (3 * area)


def simulation_polygon(hull: Hull, facet_deg: float = 0.25) -> SimPolygon:
    """The polygon to simulate for ``hull`` (see the module docstring)."""
    items = hull.boundary()
    rational = all(item[0] == "vertex" and all(isinstance(c, (int, Fraction)) for c in item[1]) for item in items)
    if rational:
        poly = hull
    else:
        pts = []
        for item in items:
            if item[0] == "vertex":
                pts.append((_rational(item[1][0]), _rational(item[1][1])))
            elif item[0] == "circle":
                pts += [(_rational(x), _rational(y)) for x, y in _circle_samples(*item[1:], facet_deg)]
            else:
                _, geom, t_from, t_to = item
                pts += [(_rational(x), _rational(y)) for x, y in _arc_samples(geom, t_from, t_to, facet_deg)]
        poly = convex_hull(PartSpec(f"{hull.name} (sampled)", points=tuple(dict.fromkeys(pts))))
    # display-grade floats at an exact power-of-ten scale when the coordinates
    # are huge or tiny (exactgrasp.display; the engine divides by the radius anyway)
    from ..display import display_scale

    scale = display_scale(poly)
    fl = [scale.point(v) for v in poly.vertices()]
    cx, cy = _centroid(fl)
    radius = max(math.hypot(x - cx, y - cy) for x, y in fl)
    verts = tuple(((x - cx) / radius, (y - cy) / radius) for x, y in fl)
    kind = "part" if rational else ("rounded" if all(item[0] == "vertex" for item in items) else "sampled")
    return SimPolygon(hull=poly, verts=verts, radius=radius, centroid=(cx, cy), is_part=rational, kind=kind)
