"""Outlines read from drawings, and the part file they become (floor 3).

A drawing (:mod:`exactgrasp.cad.svg`, :mod:`exactgrasp.cad.dxf`) is read
into closed *outlines*: cyclic lists of segments with exact end points, in
the part's frame (y up).  Four kinds of segment, each becoming one part-file
form (docs/conventions.md, "Part files"; docs/cad-import.md):

- :class:`Line`: its end points become vertices (``"polygon"`` or ``"points"``);
- :class:`Circular`: an arc of a circle with exact (possibly algebraic)
  centre and ends; it becomes the ``"arcs"`` form, cut at the axis directions
  so that every piece turns by at most 90 degrees (the form needs less than 180);
- :class:`Conic`: an arc of the ellipse ``c + M (cos s, sin s)`` with
  rational ``c`` and ``M``; it becomes rational ``"curves"`` in the
  half-angle parameter ``t = tan(s/2)``, cut at the axis directions of ``s``
  (each piece has rational ``t`` in [0, 1]);
- :class:`Bezier`: a polynomial (or, with weights, rational) Bezier curve of
  degree at most 3 with rational control points: one ``"curves"`` entry on
  ``t`` in [0, 1].

The part is the convex hull of what an outline lists (the paper's grasp
mechanics depend only on the hull: Rao & Goldberg 1994, section 2), so a
non-convex outline gives the part its hull has.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction

from ..numbers import Real
from .exact import add, exact, mul, neg, sqrt, sub

__all__ = ["Line", "Circular", "Conic", "Bezier", "Outline", "part_dict", "check_simple",
           "outline_area", "DrawingProblem"]


class DrawingProblem(ValueError):
    """A problem with one element or entity: ``where`` names it."""

    def __init__(self, where, problem):
        self.where, self.problem = where, problem
        super().__init__(f"{where}: {problem}" if where else problem)


def sgn(v) -> int:
    if isinstance(v, Real):
        return v.sign()
    return (v > 0) - (v < 0)


def cross(a, b):
    return sub(mul(a[0], b[1]), mul(a[1], b[0]))


def dot(a, b):
    return add(mul(a[0], b[0]), mul(a[1], b[1]))


def vsub(p, q):
    return (sub(p[0], q[0]), sub(p[1], q[1]))


def same_point(p, q) -> bool:
    return sub(p[0], q[0]) == 0 and sub(p[1], q[1]) == 0


def to_float(v) -> float:
    return float(v)


# ------------------------------------------------------------- segments

class _Chord:
    """Segments stored by their end points ``p0`` and ``p1``: start and end."""

    @property
    def start(self):
        return self.p0

    @property
    def end(self):
        return self.p1


@dataclass(frozen=True)
class Line(_Chord):
    p0: tuple
    p1: tuple
    where: str = ""

    def reversed(self):
        return Line(self.p1, self.p0, self.where)

    def sample(self, k=1):
        return [tuple(map(to_float, self.p0)), tuple(map(to_float, self.p1))]


@dataclass(frozen=True)
class Circular(_Chord):
    """The arc of the circle about ``center`` from ``p0`` to ``p1``
    (``|p0 - center| = |p1 - center|`` exactly), counter-clockwise when
    ``ccw``; ``full`` for the whole circle (then ``p0 == p1``)."""

    center: tuple
    p0: tuple
    p1: tuple
    ccw: bool = True
    full: bool = False
    where: str = ""

    def reversed(self):
        return Circular(self.center, self.p1, self.p0, not self.ccw, self.full, self.where)

    def r2(self):
        d = vsub(self.p0, self.center)
        return add(mul(d[0], d[0]), mul(d[1], d[1]))

    def pieces(self):
        """``(center, from, to)`` of counter-clockwise pieces, each turning by
        less than 180 degrees (cut every 90 degrees from the start, so the
        cut points stay in the number field of the input)."""
        a, b = (self.p0, self.p1) if self.ccw else (self.p1, self.p0)
        c = self.center
        if self.full:  # start a whole circle of rational radius on the x-direction
            r = sqrt(self.r2())
            if not isinstance(r, Real):
                a = b = (add(c[0], r), c[1])
        out = []
        pts = [a] + [(add(c[0], d[0]), add(c[1], d[1])) for d in _turn_walk(vsub(a, c), vsub(b, c), self.full)] + [b]
        for i in range(len(pts) - 1):
            out.append((c, pts[i], pts[i + 1]))
        return out

    def sample(self, k=32):
        cx, cy = float(self.center[0]), float(self.center[1])
        a0 = math.atan2(float(self.p0[1]) - cy, float(self.p0[0]) - cx)
        a1 = math.atan2(float(self.p1[1]) - cy, float(self.p1[0]) - cx)
        r = math.hypot(float(self.p0[0]) - cx, float(self.p0[1]) - cy)
        if self.full:
            sweep = 2 * math.pi if self.ccw else -2 * math.pi
        elif self.ccw:
            sweep = (a1 - a0) % (2 * math.pi)
        else:
            sweep = -((a0 - a1) % (2 * math.pi))
        n = max(2, int(k * abs(sweep) / (math.pi / 2)) + 1)
        return [(cx + r * math.cos(a0 + sweep * i / n), cy + r * math.sin(a0 + sweep * i / n)) for i in range(n + 1)]


def _rot90(d):
    return (neg(d[1]), d[0])


def _turn_walk(d0, d1, full):
    """Cut points of the counter-clockwise turn from direction d0 to d1 (the
    whole turn when ``full``, then d0 = d1): d0 turned by 90, 180, 270
    degrees, as many as needed for every piece to turn by less than 180."""
    if sgn(d0[0]) == 0 and sgn(d0[1]) == 0:
        raise ValueError("an arc end is at the centre")
    if not full and _same_direction(d0, d1):
        raise ValueError("the arc has zero length")
    cuts = []
    d = d0
    while True:
        if not (full and not cuts) and sgn(cross(d, d1)) > 0:
            return cuts
        d = _rot90(d)
        if full and len(cuts) == 3:
            return cuts
        cuts.append(d)
        if not full and _same_direction(d, d1):
            cuts.pop()
            return cuts


def _same_direction(a, b) -> bool:
    return sgn(cross(a, b)) == 0 and sgn(dot(a, b)) > 0


@dataclass(frozen=True)
class Conic:
    """The arc ``center + M u`` of an ellipse, ``u`` on the unit circle from
    ``u0`` to ``u1`` (rational unit vectors), counter-clockwise in ``u`` when
    ``ccw``; ``m = (m11, m12, m21, m22)`` rational and invertible."""

    center: tuple
    m: tuple
    u0: tuple
    u1: tuple
    ccw: bool = True
    full: bool = False
    where: str = ""

    def at(self, u):
        m11, m12, m21, m22 = self.m
        return (self.center[0] + m11 * u[0] + m12 * u[1], self.center[1] + m21 * u[0] + m22 * u[1])

    @property
    def start(self):
        return self.at(self.u0)

    @property
    def end(self):
        return self.at(self.u1)

    def reversed(self):
        return Conic(self.center, self.m, self.u1, self.u0, not self.ccw, self.full, self.where)

    def pieces(self):
        """Part-file curves ``(xnum, ynum, den, t0, t1)`` (rational coefficient
        lists): each piece ``center + M (u_a c(t) + R u_a s(t))`` with
        ``c = (1 - t^2)/(1 + t^2)``, ``s = 2t/(1 + t^2)``, ``R`` the turn by
        90 degrees, ``t`` from 0 to tan(turn/2) (turn < 180 degrees)."""
        a, b = (self.u0, self.u1) if self.ccw else (self.u1, self.u0)
        bounds = [a] + _turn_walk(a, b, self.full) + [b]
        m11, m12, m21, m22 = self.m
        cx, cy = self.center
        out = []
        for ua, ub in zip(bounds, bounds[1:]):
            va = _rot90(ua)
            U = (m11 * ua[0] + m12 * ua[1], m21 * ua[0] + m22 * ua[1])
            V = (m11 * va[0] + m12 * va[1], m21 * va[0] + m22 * va[1])
            wx, wy = dot(ua, ub), cross(ua, ub)
            tb = Fraction(wy) / (1 + wx)
            out.append(([cx + U[0], 2 * V[0], cx - U[0]], [cy + U[1], 2 * V[1], cy - U[1]], [1, 0, 1], Fraction(0), tb))
        return out

    def sample(self, k=32):
        m11, m12, m21, m22 = (float(v) for v in self.m)
        a0 = math.atan2(float(self.u0[1]), float(self.u0[0]))
        a1 = math.atan2(float(self.u1[1]), float(self.u1[0]))
        if self.full:
            sweep = 2 * math.pi if self.ccw else -2 * math.pi
        elif self.ccw:
            sweep = (a1 - a0) % (2 * math.pi)
        else:
            sweep = -((a0 - a1) % (2 * math.pi))
        n = max(2, int(k * abs(sweep) / (math.pi / 2)) + 1)
        cx, cy = float(self.center[0]), float(self.center[1])
        out = []
        for i in range(n + 1):
            s = a0 + sweep * i / n
            out.append((cx + m11 * math.cos(s) + m12 * math.sin(s), cy + m21 * math.cos(s) + m22 * math.sin(s)))
        return out


@dataclass(frozen=True)
class Bezier:
    """A Bezier curve of degree 1 to 3, rational control points, optional
    positive rational weights (a rational Bezier curve), ``t`` in [0, 1]."""

    controls: tuple
    weights: tuple | None = None
    where: str = ""

    @property
    def start(self):
        return self.controls[0]

    @property
    def end(self):
        return self.controls[-1]

    def reversed(self):
        return Bezier(self.controls[::-1], None if self.weights is None else self.weights[::-1], self.where)

    def polynomials(self):
        """``(xnum, ynum, den)`` coefficient lists (constant term first)."""
        n = len(self.controls) - 1
        w = self.weights or (1,) * (n + 1)
        basis = [_bernstein(n, i) for i in range(n + 1)]
        xs = [Fraction(0)] * (n + 1)
        ys = [Fraction(0)] * (n + 1)
        ws = [Fraction(0)] * (n + 1)
        for i, (p, wi) in enumerate(zip(self.controls, w)):
            for j, c in enumerate(basis[i]):
                xs[j] += c * wi * p[0]
                ys[j] += c * wi * p[1]
                ws[j] += c * wi
        return xs, ys, ws

    def sample(self, k=32):
        xs, ys, ws = self.polynomials()
        out = []
        for i in range(k + 1):
            t = i / k
            h = lambda c: sum(float(a) * t ** j for j, a in enumerate(c))  # noqa: E731
            out.append((h(xs) / h(ws), h(ys) / h(ws)))
        return out


def _bernstein(n, i):
    """Coefficients of C(n, i) t^i (1 - t)^(n - i), constant term first."""
    out = [0] * (n + 1)
    for j in range(n - i + 1):
        out[i + j] = math.comb(n, i) * math.comb(n - i, j) * (-1) ** j
    return out


@dataclass
class Outline:
    """A closed chain of segments (each ``end`` is the next ``start``)."""

    segments: list
    where: str


# ------------------------------------------------------------- checks

def segments_cross(a, b, c, d) -> bool:
    """Exact: do the closed segments ab and cd meet?"""
    d1 = sgn(cross(vsub(b, a), vsub(c, a)))
    d2 = sgn(cross(vsub(b, a), vsub(d, a)))
    d3 = sgn(cross(vsub(d, c), vsub(a, c)))
    d4 = sgn(cross(vsub(d, c), vsub(b, c)))
    if d1 * d2 < 0 and d3 * d4 < 0:
        return True

    def on(p, q, r):  # r on the closed segment pq, given collinear
        return sgn(dot(vsub(r, p), vsub(r, q))) <= 0

    return ((d1 == 0 and on(a, b, c)) or (d2 == 0 and on(a, b, d)) or (d3 == 0 and on(c, d, a))
            or (d4 == 0 and on(c, d, b)))


def check_simple(outline: Outline):
    """Raise DrawingProblem when the outline crosses or touches itself, or
    encloses no area.  Exact: folds and the area of polygonal outlines here,
    meetings of pieces in :mod:`exactgrasp.cad.simple`."""
    segs = outline.segments
    n = len(segs)
    if all(isinstance(s, Line) for s in segs):
        if n < 3:
            raise DrawingProblem(outline.where, f"the outline has {n} edges: it encloses no area")
        for i in range(n):
            a, b = segs[i].start, segs[i].end
            # consecutive edges must not fold back
            c = segs[(i + 1) % n].end
            if sgn(cross(vsub(b, a), vsub(c, b))) == 0 and sgn(dot(vsub(b, a), vsub(c, b))) < 0:
                raise DrawingProblem(outline.where, f"the outline folds back on itself at "
                                     f"({_show(b[0])}, {_show(b[1])})")
    from .simple import check_simple as exact_check

    exact_check(outline, _check_simple_float)
    if all(isinstance(s, Line) for s in segs) and sgn(_exact_area2(segs)) == 0:
        raise DrawingProblem(outline.where, "the outline encloses no area")


def _exact_area2(segs):
    acc = 0
    for s in segs:
        acc = add(acc, cross(s.start, s.end))
    return acc


def _show(v) -> str:
    return str(exact(v)) if not isinstance(v, Real) else f"{float(v):.6g}"


def _polyline(outline):
    pts, owner = [], []
    for i, s in enumerate(outline.segments):
        sp = s.sample()
        pts.extend(sp[:-1])
        owner.extend([i] * (len(sp) - 1))
    return pts, owner


def _check_simple_float(outline):
    import numpy as np

    pts, owner = _polyline(outline)
    P = np.array(pts, dtype=float)
    Q = np.roll(P, -1, axis=0)
    n = len(P)
    scale = float(np.max(np.abs(P))) or 1.0
    eps = 1e-12 * scale * scale
    own = np.array(owner)
    for i in range(n):
        a, b = P[i], Q[i]
        j = np.arange(i + 2, n)
        if i == 0:
            j = j[j != n - 1]
        if len(j) == 0:
            continue
        c, d = P[j], Q[j]

        def cr(u, v):
            return u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]
        d1 = cr(b - a, c - a)
        d2 = cr(b - a, d - a)
        d3 = cr(d - c, a - c)
        d4 = cr(d - c, b - c)
        hit = (d1 * d2 < -eps) & (d3 * d4 < -eps)
        if hit.any():
            k = int(j[np.argmax(hit)])
            si, sk = outline.segments[own[i]], outline.segments[own[k]]
            raise DrawingProblem(outline.where, f"the outline is self-intersecting: {si.where or 'a segment'} "
                                 f"crosses {sk.where or 'a segment'} (near ({a[0]:.6g}, {a[1]:.6g}))")


def _mp(v):
    import mpmath

    if isinstance(v, (int, Fraction)):
        v = Fraction(v)
        return mpmath.mpf(v.numerator) / v.denominator
    from ..numbers import to_ball
    return mpmath.mpf(to_ball(v, 160).mid().str(45, radius=False))


def outline_area(outline):
    """The area the outline encloses (an mpmath number at 30 digits; for
    ranking outlines, never for the part): the sum of 1/2 (x dy - y dx) over
    its segments, in closed form for lines, circular and elliptic arcs
    (their sweep angles by atan2 at 30 digits), by exact integration for
    polynomial Beziers and by mpmath quadrature for weighted ones."""
    import mpmath

    with mpmath.workdps(30):
        acc = mpmath.mpf(0)
        for s in outline.segments:
            if isinstance(s, Line):
                acc += (_mp(s.p0[0]) * _mp(s.p1[1]) - _mp(s.p1[0]) * _mp(s.p0[1])) / 2
            elif isinstance(s, Circular):
                c = [_mp(v) for v in s.center]
                a = [_mp(v) - ci for v, ci in zip(s.p0, c)]
                b = [_mp(v) - ci for v, ci in zip(s.p1, c)]
                r2 = a[0] ** 2 + a[1] ** 2
                sweep = mpmath.atan2(a[0] * b[1] - a[1] * b[0], a[0] * b[0] + a[1] * b[1]) % (2 * mpmath.pi)
                if s.full:
                    sweep = 2 * mpmath.pi
                elif not s.ccw:
                    sweep = sweep - 2 * mpmath.pi if sweep > 0 else sweep
                # 1/2 int (c + r u) x (r u') = 1/2 [c x (p1 - p0) + r^2 sweep]
                acc += (c[0] * (b[1] - a[1]) - c[1] * (b[0] - a[0]) + r2 * sweep) / 2
            elif isinstance(s, Conic):
                c = [_mp(v) for v in s.center]
                m11, m12, m21, m22 = (_mp(v) for v in s.m)
                u0, u1 = [_mp(v) for v in s.u0], [_mp(v) for v in s.u1]
                sweep = mpmath.atan2(u0[0] * u1[1] - u0[1] * u1[0], u0[0] * u1[0] + u0[1] * u1[1]) % (2 * mpmath.pi)
                if s.full:
                    sweep = 2 * mpmath.pi
                if not s.ccw:
                    sweep = sweep - 2 * mpmath.pi if (sweep > 0 or s.full) else sweep
                d = (m11 * (u1[0] - u0[0]) + m12 * (u1[1] - u0[1]), m21 * (u1[0] - u0[0]) + m22 * (u1[1] - u0[1]))
                acc += (c[0] * d[1] - c[1] * d[0] + (m11 * m22 - m12 * m21) * sweep) / 2
            else:
                xs, ys, ws = s.polynomials()
                if all(w == 0 for w in ws[1:]):  # polynomial: integrate exactly
                    w0 = ws[0]
                    dx = [k * xs[k] for k in range(1, len(xs))]
                    dy = [k * ys[k] for k in range(1, len(ys))]
                    tot = Fraction(0)
                    for i, x in enumerate(xs):
                        for j, dyj in enumerate(dy):
                            tot += x * dyj / (i + j + 1)
                    for i, y in enumerate(ys):
                        for j, dxj in enumerate(dx):
                            tot -= y * dxj / (i + j + 1)
                    acc += _mp(tot / (2 * w0 * w0))
                else:
                    def h(c, t):
                        return sum(_mp(a) * t ** k for k, a in enumerate(c))

                    def dh(c, t):
                        return sum(k * _mp(a) * t ** (k - 1) for k, a in enumerate(c) if k)

                    def integrand(t):
                        w, dw = h(ws, t), dh(ws, t)
                        x, y = h(xs, t) / w, h(ys, t) / w
                        xp = (dh(xs, t) * w - h(xs, t) * dw) / (w * w)
                        yp = (dh(ys, t) * w - h(ys, t) * dw) / (w * w)
                        return (x * yp - y * xp) / 2
                    acc += mpmath.quad(integrand, [0, 1])
        return abs(acc)


# ----------------------------------------------------------- part file

def _num(v):
    v = exact(v)
    if isinstance(v, int):
        return v
    return str(v)


def _ratfunc(num, den) -> str:
    from ..parts.expr import format_polynomial

    n = format_polynomial([Fraction(c) for c in num])
    d = format_polynomial([Fraction(c) for c in den])
    return n if d == "1" else f"({n})/({d})"


def part_dict(outline: Outline, name: str, description: str) -> dict:
    """The part-file object (docs/conventions.md, "Part files") of one outline."""
    vertices, arcs, curves = [], [], []
    seen = set()
    only_lines = all(isinstance(s, Line) for s in outline.segments)
    for s in outline.segments:
        if isinstance(s, Line):
            for p in (s.start, s.end):
                key = (exact(p[0]), exact(p[1]))
                if key not in seen:
                    seen.add(key)
                    vertices.append([_num(p[0]), _num(p[1])])
        elif isinstance(s, Circular):
            for c, a, b in s.pieces():
                arcs.append({"center": [_num(c[0]), _num(c[1])], "from": [_num(a[0]), _num(a[1])],
                             "to": [_num(b[0]), _num(b[1])]})
        elif isinstance(s, Conic):
            for xn, yn, den, t0, t1 in s.pieces():
                curves.append({"x": _ratfunc(xn, den), "y": _ratfunc(yn, den), "t": [_num(t0), _num(t1)]})
        else:
            xn, yn, den = s.polynomials()
            curves.append({"x": _ratfunc(xn, den), "y": _ratfunc(yn, den), "t": [0, 1]})
    d = {"name": name, "description": description}
    if vertices:
        d["polygon" if only_lines else "points"] = vertices
    if arcs:
        d["arcs"] = arcs
    if curves:
        d["curves"] = curves
    return d
