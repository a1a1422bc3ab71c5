"""Is an outline simple?  An exact decision (floor 3; docs/cad-import.md).

An imported outline must be one closed curve that does not cross or touch
itself.  Its pieces are lines, circular arcs (each turning by less than 180
degrees) and rational curves (Beziers, conic pieces: the part-file forms).
Two pieces that are not neighbours must not meet; two neighbours only at
their common end; a cubic must not loop.

The decision is exact.  A certified filter goes first: arb enclosures of
every piece (boxes of the curve over sub-ranges of t) that are disjoint
settle most pairs.  The rest are solved exactly: a line or a circle against
a rational curve by the real roots of one integer polynomial in t; two
rational curves by the roots of the two resultants (in t and in s) and an
exact comparison of the candidate points; lines and circles with each other
by a quadratic equation with exact (possibly algebraic) coefficients; a curve
against a circle with a square-root centre by the norm of its equation.  Only
a curve against a circle with other irrational data, and pieces lying on one
another's curve, fall back to a dense float sampling (docs/cad-import.md).
"""
from __future__ import annotations

from fractions import Fraction

from ..algebra import poly as P
from ..numbers import Real, certified_sign, to_ball
from ..numbers.real import horner_ball
from ..parts.model import RationalArc
from .exact import add, div, mul, neg, sq, sub
from .outline import Bezier, Circular, Conic, DrawingProblem, Line, sgn

__all__ = ["check_simple", "pieces_of"]


class _Fallback(Exception):
    """The exact test does not apply to this pair: use the float sampling."""


# ---------------------------------------------------------------- pieces

class _Seg:
    kind = "line"

    def __init__(self, a, b, where):
        self.a, self.b, self.where = a, b, where

    def ends(self):
        return self.a, self.b

    def rational(self):
        return all(isinstance(v, (int, Fraction)) for p in (self.a, self.b) for v in p)


class _Arc:
    kind = "arc"

    def __init__(self, c, f, t, where):
        self.c, self.f, self.t, self.where = c, f, t, where
        d = (sub(f[0], c[0]), sub(f[1], c[1]))
        self.r2 = add(sq(d[0]), sq(d[1]))

    def ends(self):
        return self.f, self.t

    def rational(self):
        return all(isinstance(v, (int, Fraction)) for v in (self.c[0], self.c[1], self.r2))

    def contains(self, p) -> bool:
        """p (on the circle) in the closed arc (less than 180 degrees)."""
        c = self.c
        return (certified_sign(lambda fx, fy, px, py, cx, cy: (fx - cx) * (py - cy) - (fy - cy) * (px - cx),
                               self.f[0], self.f[1], p[0], p[1], c[0], c[1]) >= 0
                and certified_sign(lambda tx, ty, px, py, cx, cy: (px - cx) * (ty - cy) - (py - cy) * (tx - cx),
                                   self.t[0], self.t[1], p[0], p[1], c[0], c[1]) >= 0)


class _Curve:
    kind = "curve"

    def __init__(self, arc: RationalArc, where, controls=None):
        self.arc, self.where, self.controls = arc, where, controls

    def ends(self):
        return self.arc.point(self.arc.t0), self.arc.point(self.arc.t1)

    def rational(self):
        return True


def pieces_of(outline):
    """The outline as a cyclic list of pieces, in order."""
    out = []
    for s in outline.segments:
        if isinstance(s, Line):
            out.append(_Seg(s.start, s.end, s.where))
        elif isinstance(s, Circular):
            pcs = s.pieces()
            if not s.ccw:  # keep the order of the outline
                pcs = pcs[::-1]
            for c, f, t in pcs:
                out.append(_Arc(c, f, t, s.where))
        elif isinstance(s, Conic):
            pcs = s.pieces()
            if not s.ccw:
                pcs = pcs[::-1]
            for xn, yn, den, t0, t1 in pcs:
                out.append(_Curve(RationalArc.from_fractions(xn, den, yn, den, t0, t1), s.where))
        elif isinstance(s, Bezier):
            xs, ys, ws = s.polynomials()
            out.append(_Curve(RationalArc.from_fractions(xs, ws, ys, ws, 0, 1), s.where,
                              s.controls if s.weights is None else None))
    return out


# --------------------------------------------------------------- filter

def _ball_box(pts):
    xs = [to_ball(p[0]) for p in pts]
    ys = [to_ball(p[1]) for p in pts]
    return (min(float(x.lower()) for x in xs), max(float(x.upper()) for x in xs),
            min(float(y.lower()) for y in ys), max(float(y.upper()) for y in ys))


def _boxes(p, k=8):
    """Certified boxes (floats rounded outwards a little) covering the piece."""
    if p.kind == "line":
        return [_ball_box([p.a, p.b])]
    if p.kind == "arc":
        r = to_ball(p.r2).sqrt()
        cx, cy = to_ball(p.c[0]), to_ball(p.c[1])
        box = _ball_box([p.f, p.t])
        # the arc lies in the box of its ends and the circle's extreme points it passes
        lo_x, hi_x, lo_y, hi_y = box
        for ex, ey in ((1, 0), (0, 1), (-1, 0), (0, -1)):
            pt = (cx + ex * r, cy + ey * r)
            lo_x = min(lo_x, float(pt[0].lower())) if ex == -1 and _passes(p, ex, ey) else lo_x
            hi_x = max(hi_x, float(pt[0].upper())) if ex == 1 and _passes(p, ex, ey) else hi_x
            lo_y = min(lo_y, float(pt[1].lower())) if ey == -1 and _passes(p, ex, ey) else lo_y
            hi_y = max(hi_y, float(pt[1].upper())) if ey == 1 and _passes(p, ex, ey) else hi_y
        return [(lo_x, hi_x, lo_y, hi_y)]
    a = p.arc
    out = []
    for i in range(k):
        lo = a.t0 + (a.t1 - a.t0) * Fraction(i, k)
        hi = a.t0 + (a.t1 - a.t0) * Fraction(i + 1, k)
        t = P.arb_interval(lo, hi)
        w = horner_ball(a.W, t)
        x, y = horner_ball(a.X, t) / w, horner_ball(a.Y, t) / w
        out.append((float(x.lower()), float(x.upper()), float(y.lower()), float(y.upper())))
    return out


def _passes(arc, ex, ey) -> bool:
    """Does the arc pass the circle's extreme point in direction (ex, ey)?"""
    c = arc.c
    return (certified_sign(lambda fx, fy, cx, cy: (fx - cx) * ey - (fy - cy) * ex, arc.f[0], arc.f[1], c[0], c[1]) >= 0
            and certified_sign(lambda tx, ty, cx, cy: ex * (ty - cy) - ey * (tx - cx), arc.t[0], arc.t[1], c[0], c[1]) >= 0)


def _boxes_meet(b1, b2) -> bool:
    margin = 1e-12 * max([1.0] + [abs(v) for box in b1 + b2 for v in box])
    for a in b1:
        for b in b2:
            if a[0] <= b[1] + margin and b[0] <= a[1] + margin and a[2] <= b[3] + margin and b[2] <= a[3] + margin:
                return True
    return False


# ----------------------------------------------------------- exact meets

def _points_equal(p, q) -> bool:
    return sub(p[0], q[0]) == 0 and sub(p[1], q[1]) == 0


def _meets(p, q, shared):
    """Exact points where pieces p and q meet, other than the points in ``shared``;
    returns one such point or None."""
    kinds = {p.kind, q.kind}
    if kinds == {"line"}:
        return _line_line(p, q, shared)
    if "curve" not in kinds:
        if p.kind == "line":
            return _line_arc(p, q, shared)
        if q.kind == "line":
            return _line_arc(q, p, shared)
        return _arc_arc(p, q, shared)
    if p.kind != "curve":
        p, q = q, p
    if q.kind == "curve":
        return _curve_curve(p, q, shared)
    if not q.rational():
        if q.kind == "arc":
            return _curve_quadratic_circle(p, q, shared)
        raise _Fallback
    return _curve_implicit(p, q, shared)


def _other(pt, shared):
    return None if any(_points_equal(pt, s) for s in shared) else pt


def _line_line(p, q, shared):
    from .outline import segments_cross, cross, dot, vsub

    a, b, c, d = p.a, p.b, q.a, q.b
    if not shared:
        if not segments_cross(a, b, c, d):
            return None
        den = cross(vsub(b, a), vsub(d, c))
        if sgn(den) == 0:  # collinear and overlapping: an end of one lies on the other
            return next(e for e in (c, d, a, b) if _on_segment(e, (a, b) if e in (c, d) else (c, d)))
        k = div(cross(vsub(c, a), vsub(d, c)), den)
        return (add(a[0], mul(k, sub(b[0], a[0]))), add(a[1], mul(k, sub(b[1], a[1]))))
    # neighbours: they meet beyond the common end only when collinear and overlapping
    if sgn(cross(vsub(b, a), vsub(d, c))) != 0:
        return None
    for s in shared:
        pa = b if _points_equal(a, s) else a
        qa = d if _points_equal(c, s) else c
        if sgn(dot(vsub(pa, s), vsub(qa, s))) > 0 and sgn(cross(vsub(pa, s), vsub(qa, s))) == 0:
            return s
    return None


def _on_segment(e, seg) -> bool:
    from .outline import cross, dot, vsub

    a, b = seg
    return sgn(cross(vsub(b, a), vsub(e, a))) == 0 and sgn(dot(vsub(e, a), vsub(e, b))) <= 0


def _line_arc(seg, arc, shared):
    a, b, c = seg.a, seg.b, arc.c
    dx, dy = sub(b[0], a[0]), sub(b[1], a[1])
    ex, ey = sub(a[0], c[0]), sub(a[1], c[1])
    qa = add(sq(dx), sq(dy))
    qb = mul(2, add(mul(dx, ex), mul(dy, ey)))
    qc = sub(add(sq(ex), sq(ey)), arc.r2)
    for s in _quadratic_roots(qa, qb, qc):
        if sgn(s) < 0 or sgn(sub(s, 1)) > 0:
            continue
        pt = (add(a[0], mul(s, dx)), add(a[1], mul(s, dy)))
        if arc.contains(pt) and _other(pt, shared) is not None:
            return pt
    return None


def _quadratic_roots(a, b, c):
    if sgn(a) == 0:
        return [] if sgn(b) == 0 else [div(neg(c), b)]
    disc = sub(sq(b), mul(4, mul(a, c)))
    s = sgn(disc)
    if s < 0:
        return []
    if s == 0:
        return [div(neg(b), mul(2, a))]
    r = Real.sqrt(disc)
    r = r.to_fraction() if r.is_rational() else r
    return [div(sub(neg(b), r), mul(2, a)), div(add(neg(b), r), mul(2, a))]


def _arc_arc(p, q, shared):
    if _points_equal(p.c, q.c):
        if sub(p.r2, q.r2) != 0:
            return None
        # one circle: they overlap when an end of one lies inside the other (other than a shared end)
        for x, y in ((p, q), (q, p)):
            for e in x.ends():
                if y.contains(e) and not _points_equal(e, y.f) and not _points_equal(e, y.t):
                    return e
        if _points_equal(p.f, q.f) and _points_equal(p.t, q.t):
            return p.f
        for e in p.ends():  # ends in common, other than the shared ones
            if any(_points_equal(e, g) for g in q.ends()) and _other(e, shared) is not None:
                return e
        return None
    # the radical line: 2 (c2 - c1) . x = |c2|^2 - r2^2 - |c1|^2 + r1^2
    nx, ny = sub(q.c[0], p.c[0]), sub(q.c[1], p.c[1])
    k = div(sub(add(sub(add(sq(q.c[0]), sq(q.c[1])), q.r2), p.r2), add(sq(p.c[0]), sq(p.c[1]))), 2)
    n2 = add(sq(nx), sq(ny))
    base = (div(mul(k, nx), n2), div(mul(k, ny), n2))  # a point of the line
    a, b = base, (sub(base[0], ny), add(base[1], nx))
    dx, dy = neg(ny), nx
    ex, ey = sub(a[0], p.c[0]), sub(a[1], p.c[1])
    for s in _quadratic_roots(add(sq(dx), sq(dy)), mul(2, add(mul(dx, ex), mul(dy, ey))),
                              sub(add(sq(ex), sq(ey)), p.r2)):
        pt = (add(a[0], mul(s, dx)), add(a[1], mul(s, dy)))
        if p.contains(pt) and q.contains(pt) and _other(pt, shared) is not None:
            return pt
    del b
    return None


def _roots_in(f, lo, hi):
    """The distinct real roots of f in the closed [lo, hi] (Fractions or Reals)."""
    if f.is_zero():
        raise _Fallback
    if f.degree() <= 0:
        return []
    out = [lo] if P.value_at(f, lo) == 0 else []
    for it in P.real_roots_between(f, lo, hi):
        # an isolated root: (g, a, b) with g irreducible, as Real.roots builds them
        out.append(it if isinstance(it, Fraction) else Real._algebraic(*it))
    if P.value_at(f, hi) == 0:
        out.append(hi)
    return out


def _curve_implicit(cv, other, shared):
    """A rational curve against a line or circle with rational data."""
    a = cv.arc
    X, Y, W = a.Xp, a.Yp, a.Wp
    if other.kind == "line":
        (ax, ay), (bx, by) = other.a, other.b
        f = _scaled([(bx - ax, Y), (-(by - ay), X), ((by - ay) * ax - (bx - ax) * ay, W)])
    else:
        cx, cy = other.c
        U = _scaled([(1, X), (-cx, W)])
        V = _scaled([(1, Y), (-cy, W)])
        den_u, den_v = _den([1, cx]), _den([1, cy])
        den = den_u * den_v
        f = U * U * (den_v * den_v) + V * V * (den_u * den_u) - _scaled([(Fraction(other.r2) * den * den, W * W)])
    for t in _roots_in(f, a.t0, a.t1):
        pt = a.point(t)
        if other.kind == "line":
            (ax, ay), (bx, by) = other.a, other.b
            s = certified_sign(lambda px, py, ax, ay, bx, by: (px - ax) * (bx - ax) + (py - ay) * (by - ay),
                               *pt, ax, ay, bx, by)
            e = certified_sign(lambda px, py, ax, ay, bx, by: (px - bx) * (bx - ax) + (py - by) * (by - ay),
                               *pt, ax, ay, bx, by)
            inside = s >= 0 and e <= 0
        else:
            inside = other.contains(pt)
        if inside and _other(pt, shared) is not None:
            return pt
    return None


def _quadratic_parts(values):
    """``(D, [(a, b), ...])`` with each value = a + b sqrt(D) (rationals a, b),
    when all the values lie in one field Q(sqrt D); else None."""
    from math import isqrt

    D, out = None, []
    for v in values:
        if isinstance(v, (int, Fraction)):
            out.append((Fraction(v), Fraction(0)))
            continue
        f = v.minimal_polynomial
        if f.degree() != 2:
            return None
        r, q, p = (int(c) for c in f.coeffs())
        d = q * q - 4 * p * r  # v = -q/2p +- sqrt(d)/2|p|
        alpha, beta = Fraction(-q, 2 * p), Fraction(1, 2 * abs(p))
        if v < alpha:
            beta = -beta
        if D is None:
            D = d
        k = isqrt(D * d)
        if k * k != D * d:
            return None
        out.append((alpha, beta * Fraction(k, D)))  # sqrt(d) = (k / D) sqrt(D)
    return D, out


def _curve_quadratic_circle(cv, arc, shared):
    """A rational curve against a circle whose centre and squared radius lie
    in one quadratic field Q(sqrt D): |P(t) - c|^2 - r^2 = A(t) + sqrt(D) B(t),
    so every meeting is a root of the integer polynomial A^2 - D B^2, checked
    exactly."""
    parts = _quadratic_parts([arc.c[0], arc.c[1], arc.r2])
    if parts is None:
        raise _Fallback
    D, ((a1, b1), (a2, b2), (a3, b3)) = parts
    a = cv.arc
    X, Y, W = (P.rational_poly(list(f)) for f in (a.X, a.Y, a.W))
    q = P.fq
    U, V = X - W * q(a1), Y - W * q(a2)
    A = U * U + V * V + W * W * q(b1 * b1 * D + b2 * b2 * D - a3)
    B = W * U * q(-2 * b1) + W * V * q(-2 * b2) - W * W * q(b3)
    f = (A * A - B * B * D).numer()
    c = arc.c
    for t in _roots_in(f, a.t0, a.t1):
        pt = a.point(t)
        on = certified_sign(lambda px, py, cx, cy, r2: (px - cx) * (px - cx) + (py - cy) * (py - cy) - r2,
                            pt[0], pt[1], c[0], c[1], arc.r2)
        if on == 0 and arc.contains(pt) and _other(pt, shared) is not None:
            return pt
    return None


def _den(coeffs):
    from math import lcm
    d = 1
    for c in coeffs:
        d = lcm(d, Fraction(c).denominator)
    return d


def _scaled(terms):
    """sum c_i * f_i (rational c_i, integer polynomials f_i) times the lcm of the denominators."""
    d = _den([c for c, _ in terms])
    acc = P.poly_from_fractions([])  # the zero integer polynomial
    for c, f in terms:
        c = Fraction(c) * d
        acc += int(c) * f
    return acc


def _curve_curve(p, q, shared):
    a, b = p.arc, q.arc
    ta = _eliminate(a, b)  # in t, the parameter of a
    sb = _eliminate(b, a)
    tr = _roots_in(ta, a.t0, a.t1)
    if not tr:
        return None
    sr = _roots_in(sb, b.t0, b.t1)
    pts_b = [b.point(s) for s in sr]
    for t in tr:
        pt = a.point(t)
        for qb in pts_b:
            if _points_equal(pt, qb) and _other(pt, shared) is not None:
                return pt
    return None


def _eliminate(a, b):
    """Res_s(Xa(t) Wb(s) - Xb(s) Wa(t), Ya(t) Wb(s) - Yb(s) Wa(t)) in t."""
    Xa, Ya, Wa = (P.to_bivariate(f, "x") for f in (a.Xp, a.Yp, a.Wp))
    Xb, Yb, Wb = (P.to_bivariate(f, "y") for f in (b.Xp, b.Yp, b.Wp))
    return P.resultant_y(Xa * Wb - Xb * Wa, Ya * Wb - Yb * Wa)


def _convex_controls(ctrl) -> bool:
    """A Bezier curve whose control polygon is a strictly convex polygon is
    convex and turns by less than 360 degrees: it does not loop."""
    if ctrl is None:
        return False
    n = len(ctrl)
    signs = set()
    for i in range(n):
        a, b, c = ctrl[i], ctrl[(i + 1) % n], ctrl[(i + 2) % n]
        signs.add(sgn((b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0])))
    return signs in ({1}, {-1})


def _self_loop(cv):
    """A point where a cubic crosses itself (t != s), or None."""
    a = cv.arc
    if a.degree < 3 or _convex_controls(cv.controls):
        return None
    gx, gy = P.BIVARIATE.gens()
    Xt, Yt, Wt = (P.to_bivariate(f, "x") for f in (a.Xp, a.Yp, a.Wp))
    Xs, Ys, Ws = (P.to_bivariate(f, "y") for f in (a.Xp, a.Yp, a.Wp))
    d = gx - gy
    A, B = Xt * Ws - Xs * Wt, Yt * Ws - Ys * Wt
    qa, ra = divmod(A, d)
    qb, rb = divmod(B, d)
    assert ra == 0 and rb == 0
    f = P.resultant_y(qa, qb)
    if f.is_zero():
        raise _Fallback
    roots = _roots_in(f, a.t0, a.t1)
    for i, t in enumerate(roots):
        for s in roots[i + 1:]:
            if _points_equal(a.point(t), a.point(s)):
                return a.point(t)
    return None


# ------------------------------------------------------------------ check

def _candidate_pairs(boxes):
    """Pairs (i, j), i < j, whose certified boxes meet: sweep and prune on x."""
    outer = []
    for i, bs in enumerate(boxes):
        outer.append((min(b[0] for b in bs), max(b[1] for b in bs), min(b[2] for b in bs), max(b[3] for b in bs), i))
    size = max([1.0] + [abs(v) for o in outer for v in o[:4]])
    margin = 1e-12 * size
    order = sorted(outer)
    active = []
    for lo_x, hi_x, lo_y, hi_y, i in order:
        active = [a for a in active if a[1] + margin >= lo_x]
        for a in active:
            if a[2] <= hi_y + margin and lo_y <= a[3] + margin and _boxes_meet(boxes[a[4]], boxes[i]):
                yield (min(a[4], i), max(a[4], i))
        active.append((lo_x, hi_x, lo_y, hi_y, i))


def check_simple(outline, float_check):
    """Raise DrawingProblem when the outline meets itself (exactly decided;
    ``float_check(outline)`` for the rare pairs the exact tests leave)."""
    pieces = pieces_of(outline)
    n = len(pieces)
    boxes = [_boxes(p) for p in pieces]
    fallback = False
    for p in pieces:
        if p.kind == "curve":
            try:
                hit = _self_loop(p)
            except _Fallback:
                fallback, hit = True, None
            if hit is not None:
                raise DrawingProblem(outline.where, f"the outline is self-intersecting: {p.where} loops "
                                     f"(crosses itself near ({float(hit[0]):.6g}, {float(hit[1]):.6g}))")
    for i, j in sorted(_candidate_pairs(boxes)):
        p, q = pieces[i], pieces[j]
        shared = []
        if j == i + 1 or (i == 0 and j == n - 1):  # neighbours: their common end(s)
            shared = [e for e in p.ends() if any(_points_equal(e, g) for g in q.ends())]
        try:
            hit = _meets(p, q, shared)
        except _Fallback:
            fallback, hit = True, None
        if hit is not None:
            if p.where != q.where:
                what = f"{p.where} meets {q.where}"
            else:
                what = f"{p.where} meets itself: pieces {i + 1} and {j + 1} of the outline meet"
            raise DrawingProblem(outline.where, f"the outline is self-intersecting: {what} at "
                                 f"({float(hit[0]):.6g}, {float(hit[1]):.6g})")
    if fallback:
        float_check(outline)
