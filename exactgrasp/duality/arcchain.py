"""The arc-chain construction of a dual (paper, Theorem 2, section 3.1;
docs/duality.md, "The arc-chain construction").

For any valid step-ramp function that satisfies the closure theorem's
conditions this builds, in exact arithmetic and without any search, a
centrally symmetric GP part (straight edges and circular arcs) whose
zero-friction grasp function is the input.

Support-function view (the frame of docs/conventions.md: at jaw orientation
theta the upper jaw's outward normal is ``n(theta) = (sin theta, cos theta)``;
a centrally symmetric part has width ``2 h(theta)``, h its support function
about the centre O).  At every breakpoint w the support point is on the ray
of w at a distance ``t_w`` (h has a horizontal tangent there).  The
construction chooses the distances ``t_w`` as *rational* numbers, so every
support point ``t_w n(w)`` has coordinates in ``Q(|W|)`` (W the exact
direction vector of w), and joins consecutive breakpoints by:

* a **ramp** [u, v): the arc about O of radius ``t_u = t_v`` (h constant);
* an **interior step** [u, v) with fixed point a: a circular arc centred on
  the ray of u, tangent to the ray's normal there, with rational radius R,
  from ``P_u`` to the corner ``G`` at the normal q = u turned by a
  Pythagorean angle (rational cosine and sine), a short edge to the corner
  ``E1`` on the stable line of normal a (rational offset: ``h(a) = kappa
  |A|``), the stable edge to ``E2``, a short edge to the corner ``G'`` of
  the mirror-image arc centred on the ray of v.  An arc centred at
  ``(t_w - R) n(w)`` has ``h(theta) = (t_w - R) cos(theta - w) + R``:
  strictly monotone away from w, and by choosing R in [0, t_w) the value
  at a sweeps ``[t_w cos(a - w), t_w cos(a - q))``;
* a **decreasing step** [u, v) (fixed point v, a ramp follows): the arc
  centred on ray u to a corner G, a short edge to the corner E2 on the line
  of normal v through ``P_v``, then the edge of normal v onto the ramp's
  arc;
* an **increasing step** (fixed point u, a ramp precedes): the mirror image.

The distances only have to satisfy, per step, a ratio ``t_v / t_u`` in an
open window (interior: ``(cos(a - u)/cos(q' - a), cos(a - q)/cos(v - a))``,
decreasing: ``(cos(v - u), cos(v - q))``, increasing:
``(1/cos(q' - u), 1/cos(v - u))``; a cosine <= 0 removes that bound) and come back to ``t_0`` after half a turn.
The closure theorem's condition 2 is exactly that the windows' log-sum
contains 0.  The distances are planned in floats (a point of the product of
the windows, re-planned after every rounding), rounded to the simplest
rationals inside a margin, and every window condition is then decided
exactly (certified signs); the last step lands on ``t_0`` exactly.

Sizes: every coordinate lies in *one* number field -- the breakpoint field
``Q(gamma_w)``, ``gamma_w = sigma + sqrt(1 + sigma^2)`` for the slope sigma
of w (:func:`unit_normal`; quadratic for rational directions), or the
slope field of a fixed point -- and is written in that field's basis
(:func:`exactgrasp.numbers.field.field_text`); only edges join two fields.
The distances and offsets are simple rationals: neither degree nor bit
size grows with the number of pieces.
"""
from __future__ import annotations

import math
from fractions import Fraction

from ..mechanics.steps import RAMP
from ..numbers import Orientation, Real, certified_sign
from ..numbers.orientation import ccw_between
from ..numbers.rationals import simplest_between
from ..numbers.real import as_real, simplify_number as _q
from .chain import ConstructionFailed
from .closure import half_turn, low_degree_vector
from .stepramp import step_kind, INTERIOR, DECREASING, INCREASING

__all__ = ["ArcChain", "arc_chain", "pythagorean_between"]

NAME = "arc-chain"


# ------------------------------------------------------------- exact helpers

def _rat(v) -> bool:
    return isinstance(v, (int, Fraction))


def _add(a, b):
    return a + b if _rat(a) and _rat(b) else _q(as_real(a) + as_real(b))


def _sub(a, b):
    return a - b if _rat(a) and _rat(b) else _q(as_real(a) - as_real(b))


def _mul(a, b):
    if _rat(a) and _rat(b):
        return _q(Fraction(a) * Fraction(b))
    if (_rat(a) and a == 0) or (_rat(b) and b == 0):
        return 0
    return _q(as_real(a) * as_real(b))


def _div(a, b):
    if _rat(a) and _rat(b):
        return _q(Fraction(a) / Fraction(b))
    if _rat(a) and a == 0:
        return 0
    return _q(as_real(a) / as_real(b))


def _norm(o):
    """|W| exactly (rational when it is a perfect square)."""
    return _q(Real.sqrt(_add(_mul(o.x, o.x), _mul(o.y, o.y))))


def _ndot(p, o):
    """p . (the unnormalised normal (y, x) of orientation o)."""
    return _add(_mul(p[0], o.y), _mul(p[1], o.x))


def _scale(k, p):
    return (_mul(k, p[0]), _mul(k, p[1]))


def _padd(p, r):
    return (_add(p[0], r[0]), _add(p[1], r[1]))


class _Dir:
    """A rational unit normal: orientation o with jaw angle phi and unit
    normal ``n = (sin phi, cos phi)`` rational (a Pythagorean direction)."""

    __slots__ = ("o", "n", "rad")

    def __init__(self, o, n, rad):
        self.o, self.n, self.rad = o, n, rad


def pythagorean_between(phi: float, lo: Orientation, hi: Orientation, tol: float) -> _Dir:
    """A direction with a rational unit normal within about ``tol`` radians
    of the float angle phi and strictly inside the counter-clockwise arc
    (lo, hi) (decided exactly)."""
    flip = math.cos(phi) < 0
    base = phi - math.pi if flip else phi
    tan_half = math.tan(base / 2)
    den = max(4, int(4 / max(tol, 1e-300)))
    for _ in range(60):
        t = Fraction(tan_half).limit_denominator(den)
        p, s = t.numerator, t.denominator
        cx, sy = Fraction(s * s - p * p, s * s + p * p), Fraction(2 * p * s, s * s + p * p)
        if flip:
            cx, sy = -cx, -sy
        o = Orientation(cx, sy)
        if ccw_between(lo, o, hi) and not o == lo and not o == hi:
            return _Dir(o, (sy, cx), math.atan2(float(sy), float(cx)))
        den *= 4
    raise ConstructionFailed("no rational direction strictly inside a step")  # pragma: no cover


# ---------------------------------------------------------------- the chain

class ArcChain:
    """Half a turn of the dual's boundary in the order of increasing theta
    (clockwise around the part): ``features`` is a list of

    * ``("corner", P)`` -- a vertex, and
    * ``("arc", C, P, Q)`` -- the circular arc about C from P (smaller
      theta) to Q (larger theta);

    the second half is the first turned by pi (minus every point)."""

    name = NAME

    def __init__(self, features, distances):
        self.features = features
        #: the rational distances t_w at the half turn's breakpoints, in order
        self.distances = distances

    def closes(self) -> bool:
        """The last breakpoint's distance equals the first's (so the support
        point after half a turn is minus the first: exact, rational)."""
        return self.distances[-1] == self.distances[0]

    def _points(self):
        """Corners and arc end-points of the half turn, each once; the last
        one (minus the first) is left to the other half."""
        out = []
        for f in self.features:
            for P in ((f[1],) if f[0] == "corner" else (f[2], f[3])):
                if not out or out[-1] != P:
                    out.append(P)
        if len(out) > 1 and out[-1] == (_neg(out[0][0]), _neg(out[0][1])):
            out.pop()
        return out

    def polygon(self):
        """Corners and arc end-points in boundary order for the full turn
        (exact): the GP part with every arc replaced by its chord, a
        strictly convex polygon."""
        half = self._points()
        return half + [(_neg(x), _neg(y)) for x, y in half]

    def polygon_float(self):
        """:meth:`polygon` in floats (the plots' straight-edged Q')."""
        half = [(float(x), float(y)) for x, y in self._points()]
        return half + [(-x, -y) for x, y in half]

    def part_dict(self, name="dual"):
        """The GP part as a part-file object: corners under "points", arcs
        (counter-clockwise from the larger-theta end) under "arcs", both
        halves."""
        pts, arcs, seen = [], [], set()
        for sgn in (1, -1):
            for f in self.features:
                if f[0] == "corner":
                    x, y = f[1]
                    P = [_s(sgn, x), _s(sgn, y)]
                    if tuple(P) not in seen:  # the half turn's last corner is minus its first
                        seen.add(tuple(P))
                        pts.append(P)
                else:
                    _, c, p, q = f
                    arcs.append({"center": [_s(sgn, c[0]), _s(sgn, c[1])],
                                 "from": [_s(sgn, q[0]), _s(sgn, q[1])],
                                 "to": [_s(sgn, p[0]), _s(sgn, p[1])]})
        return {"name": name, "points": pts, "arcs": arcs}


def _neg(v):
    return -v if _rat(v) else _q(-as_real(v))


def _s(sgn, v) -> str:
    """A coordinate as written in the part file: in the basis of its number
    field (:func:`exactgrasp.numbers.field.field_text`), so that the
    read-back coordinates of one point, arc or step share a field."""
    from ..numbers.field import field_text
    return field_text(v if sgn > 0 else _neg(v))


# --------------------------------------------------------------- planning

def _angles(p):
    """Float (u, a, v) radians, u <= a <= v, unwrapped from u."""
    u = p.start.radians()
    v = u + math.radians(p.measure_degrees())
    k = step_kind(p)
    if k == DECREASING:
        return u, v, v
    if k == INCREASING:
        return u, u, v
    a = u + (p.fixed.radians() - u) % (2 * math.pi)
    return u, a, v


class _StepPlan:
    """Per step: the rational corner directions and the float window of
    ``log(t_v / t_u)``."""

    def __init__(self, p, frac):
        self.p = p
        self.kind = step_kind(p)
        u, a, v = _angles(p)
        # the corner normals q (falling side) and q' (rising side) are the
        # breakpoint normals turned by Pythagorean angles, so that the arcs'
        # corners stay in the breakpoint's field
        if self.kind == INTERIOR:
            d = min(a - u, v - a) * frac
            self.q = _Rot(a - d - u, d / 4)
            self.q2 = _Rot(v - a - d, d / 4, -1)
            cu, cv = math.cos(a - u), math.cos(v - a)
            cq, cq2 = math.cos(a - u - self.q.phi), math.cos(v + self.q2.phi - a)
            lo, hi = cu / cq2, (cq / cv if cv > 0 else math.inf)
        elif self.kind == DECREASING:
            d = (v - u) * frac
            self.q, self.q2 = _Rot(v - d - u, d / 4), None
            lo, hi = math.cos(v - u), math.cos(v - u - self.q.phi)
        else:
            d = (v - u) * frac
            self.q, self.q2 = None, _Rot(v - u - d, d / 4, -1)
            c = math.cos(v - u)
            lo, hi = 1 / math.cos(v + self.q2.phi - u), (1 / c if c > 0 else math.inf)
        self.l = math.log(lo) if lo > 0 else -math.inf
        self.h = math.log(hi) if hi < math.inf else math.inf


def _rad_from(self, u):
    """The direction's angle unwrapped to [u, u + 2 pi)."""
    return u + (self.rad - u) % (2 * math.pi)


_Dir.rad_from = _rad_from


def _finite(plans):
    """Windows with infinite ends clipped (any finite point inside will do)."""
    out = []
    for s in plans:
        l, h = s.l, s.h
        if l == -math.inf and h == math.inf:  # pragma: no cover - impossible for a step < pi
            l, h = -1.0, 1.0
        elif l == -math.inf:
            l = min(h, 0.0) - 3.0
        elif h == math.inf:
            h = max(l, 0.0) + 3.0
        out.append((l, h))
    return out


def _plan_distances(plans, t0=Fraction(1)):
    """Rational distances t_0, ..., t_m (one per breakpoint of the steps of
    half a turn, ramps contribute ratio 1) with log ratios inside the
    windows; the last equals t0.  Raises ConstructionFailed when the float
    windows do not contain a closing point (then refine the corners)."""
    win = _finite(plans)
    ts = [t0]
    m = len(plans)
    for j in range(m):
        rest = win[j:]
        need = math.log(float(t0)) - math.log(float(ts[-1]))
        lo_sum = sum(l for l, _ in rest)
        width = sum(h - l for l, h in rest)
        lam = (need - lo_sum) / width
        if not 0.0 < lam < 1.0:
            raise ConstructionFailed("the windows do not contain a closing point")
        if j == m - 1:
            ts.append(t0)
            break
        l, h = win[j]
        x = l + lam * (h - l)
        # the rounding must leave the remaining windows room to absorb it
        margin = min(lam, 1.0 - lam) * min(h - l, width - (h - l)) / 4
        tj = float(ts[-1])
        a, b = Fraction(tj * math.exp(x - margin)), Fraction(tj * math.exp(x + margin))
        ts.append(simplest_between(a, b))
    return ts


# ------------------------------------------------------------ exact pieces

def _positive(fn, *args) -> bool:
    return certified_sign(fn, *args) > 0


def _rot(n):
    """n'(theta) for the unit normal n = n(theta) = (sin, cos): (cos, -sin)."""
    return (n[1], -n[0])


_NORMALS: dict = {}


def unit_normal(o):
    """The unit normal ``n(w) = (W_y, W_x) / |W|`` of the breakpoint
    orientation o exactly, both coordinates in *one* number field (cached
    per orientation).  For an irrational slope sigma (W = (+-1, sigma), the
    input's own exact direction, :class:`~exactgrasp.duality.closure.low_degree_vector`)
    the field is ``Q(gamma)`` with ``gamma = sigma + sqrt(1 + sigma^2)``:
    then ``sigma = (gamma^2 - 1) / (2 gamma)`` and
    ``|W| = (gamma^2 + 1) / (2 gamma)``, so ``Q(gamma) = Q(sigma, |W|)`` and
    ``n(w) = ((gamma^2 - 1), +-2 gamma) / (gamma^2 + 1)``; the minimal
    polynomial of gamma is that of sigma with ``(y^2 - 1) / (2 y)``
    substituted (no resultant).  Rational directions keep ``Q(|W|)``, a
    quadratic field in closed form."""
    hit = _NORMALS.get(o)
    if hit is not None:
        return hit
    W = low_degree_vector(o)
    x, y = W.x, W.y
    if _rat(x) and _rat(y):
        nrm = _norm(W)
        n = (_div(y, nrm), _div(x, nrm))
    else:
        sx, sigma = x, y  # |sx| = 1, sigma irrational
        from ..numbers.field import unit_normal_field
        n = unit_normal_field(sigma, sx)
    _NORMALS[o] = n
    return n


class _Rot:
    """A rotation by an angle phi in (0, pi) with rational cosine and sine
    (a Pythagorean angle: ``tan(phi/2)`` rational), close to a target
    angle; ``sign`` -1 turns clockwise.  The rotated unit normal of a
    breakpoint stays in the breakpoint's field."""

    __slots__ = ("c", "s", "phi")

    def __init__(self, target: float, tol: float, sign: int = 1):
        den = max(4, int(4 / max(tol, 1e-300)))
        t = Fraction(math.tan(target / 2)).limit_denominator(den)
        if t <= 0:  # pragma: no cover - targets are positive
            t = Fraction(1, den)
        self.c = (1 - t * t) / (1 + t * t)
        self.s = sign * 2 * t / (1 + t * t)
        self.phi = sign * 2 * math.atan(float(t))

    def of(self, n):
        """The unit normal n = n(theta) turned to n(theta + phi)."""
        return (_add(_mul(self.c, n[0]), _mul(self.s, n[1])), _sub(_mul(self.c, n[1]), _mul(self.s, n[0])))


def _dotp(ax, ay, bx, by):
    return ax * bx + ay * by


def _pos_dot(P, Q) -> bool:
    return _dot_sign(P, Q) > 0


def _neg_dot(P, Q) -> bool:
    return _dot_sign(P, Q) < 0


class _Diff:
    """The vector ``P - Q`` of two points kept as the pair (never summed):
    P and Q often lie in different number fields, where the exact
    difference costs resultants (degree 200 for fields of degree 20 and
    10); its signs are decided by :func:`_dot_sign` from the four
    coordinates, through the certified filter."""

    __slots__ = ("p", "q")

    def __init__(self, p, q):
        self.p, self.q = p, q


def _psub(p, r):
    return _Diff(p, r)


def _dot_sign(D, V) -> int:
    """sign of ``D . V`` for a vector D (a point or a :class:`_Diff`) and a
    point V; a difference against a difference enters as its four
    coordinates."""
    if isinstance(D, _Diff) and isinstance(V, _Diff):
        return certified_sign(lambda px, py, qx, qy, rx, ry, sx, sy: (px - qx) * (rx - sx) + (py - qy) * (ry - sy),
                              D.p[0], D.p[1], D.q[0], D.q[1], V.p[0], V.p[1], V.q[0], V.q[1])
    if isinstance(V, _Diff):
        D, V = V, D
    if isinstance(D, _Diff):
        return certified_sign(lambda px, py, qx, qy, vx, vy: (px - qx) * vx + (py - qy) * vy,
                              D.p[0], D.p[1], D.q[0], D.q[1], V[0], V[1])
    return certified_sign(_dotp, D[0], D[1], V[0], V[1])


def _between(lo: float, hi: float) -> Fraction:
    if not lo < hi:
        raise ConstructionFailed("empty interval for a corner")
    return simplest_between(Fraction(lo), Fraction(hi))


def _side(t, n, rot, h_target, ang_w, ang_q, ang_x, dlt):
    """The arc about a point of the breakpoint ray (unit normal n, support
    t) through ``P = t n`` to the corner ``G = C + R n(q)``, q = w turned by
    ``rot``, with R rational such that G's support at the orientation x
    (the stable edge's normal or the far end) is in ``(h_target - 3 dlt/4,
    h_target - dlt/4)``: returns C, P, G (exact, in n's field) and the
    float ``G . n'(x)``."""
    tf = float(t)
    cx0 = math.cos(ang_x - ang_w)
    cq = math.cos(ang_x - ang_q)
    if not cq > cx0:
        raise ConstructionFailed("corner direction outside its step")
    lo = (h_target - 0.75 * dlt - tf * cx0) / (cq - cx0)
    hi = (h_target - 0.25 * dlt - tf * cx0) / (cq - cx0)
    lo, hi = max(lo, 0.0), min(hi, tf)
    R = _between(lo, hi)
    C = _scale(_sub(t, R), n)
    G = _padd(C, _scale(R, rot.of(n)))
    P = _scale(t, n)
    return C, P, G


def _perp_float(R, t, ang_w, ang_q, ang_x):
    """G . n'(x) in floats for G = (t - R) n(w) + R n(q)."""
    Rf, tf = float(R), float(t)
    return (tf - Rf) * math.sin(ang_w - ang_x) + Rf * math.sin(ang_q - ang_x)


def _interior(p, sp, tu, tv, feats):
    """Falling arc about a point of ray u (coordinates in u's field) to a
    corner G, an edge to the corner E1 on the stable line of normal a
    (``x . (A_y, A_x) = kappa |A|^2``, coordinates in the slope field of a),
    the stable edge to E2, an edge to the corner G' of the rising arc about
    a point of ray v (v's field).  Every coordinate lies in *one* field;
    only edges join two fields."""
    u, a, v = _angles(p)
    A = low_degree_vector(p.fixed)
    nu_, nv_ = unit_normal(p.start), unit_normal(p.end)
    qf, q2f = u + sp.q.phi, v + sp.q2.phi
    tuf, tvf = float(tu), float(tv)
    lo_h = max(tuf * math.cos(a - u), tvf * math.cos(v - a))
    hi_h = min(tuf * math.cos(a - qf), tvf * math.cos(q2f - a))
    if not lo_h < hi_h:
        raise ConstructionFailed("empty window for the stable edge")
    h = lo_h + (hi_h - lo_h) / 2
    # the corners' perpendicular offsets along the stable line (G . n'(a)),
    # at the radii that reach h exactly (floats, for the slack only)
    gp = (tuf - (h - tuf * math.cos(a - u)) / (math.cos(a - qf) - math.cos(a - u))) * math.sin(u - a) + \
         (h - tuf * math.cos(a - u)) / (math.cos(a - qf) - math.cos(a - u)) * math.sin(qf - a)
    gp2 = (tvf - (h - tvf * math.cos(v - a)) / (math.cos(q2f - a) - math.cos(v - a))) * math.sin(v - a) + \
          (h - tvf * math.cos(v - a)) / (math.cos(q2f - a) - math.cos(v - a)) * math.sin(q2f - a)
    dlt = min(abs(gp) * math.tan(a - qf), abs(gp2) * math.tan(q2f - a), gp * gp / h, gp2 * gp2 / h, hi_h - lo_h) / 16
    C, PU, G = _side(tu, nu_, sp.q, h, u, qf, a, dlt)
    C2, PV, G2 = _side(tv, nv_, sp.q2, h, v, q2f, a, dlt)
    Af = math.hypot(float(A.x), float(A.y))
    kappa = _between((h - dlt / 4) / Af, h / Af)  # h(a) = E . n(a) = kappa |A|
    e1 = _between(0.8 * gp / Af, 0.7 * gp / Af)  # E1 . n'(a) = e1 |A| < 0: before the foot
    e2 = _between(0.7 * gp2 / Af, 0.8 * gp2 / Af)
    if not (e1 < 0 < e2):
        raise ConstructionFailed("stable edge corners on the wrong side of the foot")
    Arot, Aperp = (A.y, A.x), (A.x, _neg(A.y))
    base = _scale(kappa, Arot)
    E1 = _padd(base, _scale(e1, Aperp))
    E2 = _padd(base, _scale(e2, Aperp))
    d1, d2 = _psub(E1, G), _psub(G2, E2)
    nq, nq2 = sp.q.of(nu_), sp.q2.of(nv_)
    ok = (_neg_dot(d1, nq) and _pos_dot(d1, Arot) and _neg_dot(G, d1) and _neg_dot(E1, d1)
          and _neg_dot(d2, Arot) and _pos_dot(d2, nq2) and _pos_dot(E2, d2) and _pos_dot(G2, d2))
    if not ok:
        raise ConstructionFailed("stable edge corners out of range")
    feats += [("arc", C, PU, G), ("corner", G), ("corner", E1), ("corner", E2), ("corner", G2), ("arc", C2, G2, PV)]


def _decreasing(p, sp, tu, tv, feats):
    """Arc about a point of ray u (u's field) to a corner G, an edge to the
    corner E2 on the line of normal v through ``P_v = t_v n(v)`` (v's
    field), the edge of normal v onto the ramp's arc."""
    u, _, v = _angles(p)
    nu_, nv_ = unit_normal(p.start), unit_normal(p.end)
    qf = u + sp.q.phi
    tuf, tvf = float(tu), float(tv)
    if not tuf * math.cos(v - u) < tvf < tuf * math.cos(v - qf):
        raise ConstructionFailed("decreasing step's ratio outside its window")
    R0 = (tvf - tuf * math.cos(v - u)) / (math.cos(v - qf) - math.cos(v - u))
    gp = _perp_float(R0, tu, u, qf, v)
    dlt = min(abs(gp) * math.tan(v - qf), gp * gp / tvf, tvf - tuf * math.cos(v - u)) / 16
    C, PU, G = _side(tu, nu_, sp.q, tvf, u, qf, v, dlt)
    e = _between(0.8 * gp, 0.7 * gp)
    nd = _rot(nv_)
    E2 = _padd(_scale(tv, nv_), _scale(e, nd))
    d = _psub(E2, G)
    nq = sp.q.of(nu_)
    if not (e < 0 and _neg_dot(d, nq) and _pos_dot(d, nv_) and _neg_dot(G, d) and _neg_dot(E2, d)):
        raise ConstructionFailed("decreasing step's corners out of range")
    feats += [("arc", C, PU, G), ("corner", G), ("corner", E2)]


def _increasing(p, sp, tu, tv, feats):
    """The mirror image of :func:`_decreasing`: the edge of normal u from the
    ramp's arc to the corner E1 (u's field), an edge to the corner G' of the
    arc about a point of ray v (v's field)."""
    u, _, v = _angles(p)
    nu_, nv_ = unit_normal(p.start), unit_normal(p.end)
    q2f = v + sp.q2.phi
    tuf, tvf = float(tu), float(tv)
    if not tvf * math.cos(v - u) < tuf < tvf * math.cos(q2f - u):
        raise ConstructionFailed("increasing step's ratio outside its window")
    R0 = (tuf - tvf * math.cos(v - u)) / (math.cos(q2f - u) - math.cos(v - u))
    gp = _perp_float(R0, tv, v, q2f, u)
    dlt = min(abs(gp) * math.tan(q2f - u), gp * gp / tuf, tuf - tvf * math.cos(v - u)) / 16
    C2, PV, G2 = _side(tv, nv_, sp.q2, tuf, v, q2f, u, dlt)
    e = _between(0.7 * gp, 0.8 * gp)
    nd = _rot(nu_)
    E1 = _padd(_scale(tu, nu_), _scale(e, nd))
    d = _psub(G2, E1)
    nq2 = sp.q2.of(nv_)
    if not (e > 0 and _neg_dot(d, nu_) and _pos_dot(d, nq2) and _pos_dot(E1, d) and _pos_dot(G2, d)):
        raise ConstructionFailed("increasing step's corners out of range")
    feats += [("corner", E1), ("corner", G2), ("arc", C2, G2, PV)]


def _ramp(p, t, feats):
    PU = _scale(t, unit_normal(p.start))
    PV = _scale(t, unit_normal(p.end))
    feats.append(("arc", (0, 0), PU, PV))


def arc_chain(g, max_refine: int = 6) -> ArcChain:
    """The arc-chain dual's half turn for a valid, feasible step-ramp
    function g (check :func:`~exactgrasp.duality.closure.feasibility`
    first).  Raises :class:`ConstructionFailed` only if the float plan does
    not survive the exact checks even after refining the corner directions
    ``max_refine`` times (not observed; the caller reports it)."""
    half = half_turn(g)
    frac = 1 / 16
    last = None
    for _ in range(max_refine):
        try:
            return _build(half, frac)
        except ConstructionFailed as e:
            last = e
            frac /= 8
    raise ConstructionFailed(str(last))


def _build(half, frac) -> ArcChain:
    steps = [p for p in half if p.kind != RAMP]
    plans = [_StepPlan(p, frac) for p in steps]
    ts = _plan_distances(plans)
    feats = []
    t = ts[0]
    k = 0
    dist = [t]
    for p in half:
        if p.kind == RAMP:
            _ramp(p, t, feats)
        else:
            tv = ts[k + 1]
            sp = plans[k]
            {INTERIOR: _interior, DECREASING: _decreasing, INCREASING: _increasing}[sp.kind](p, sp, t, tv, feats)
            t = tv
            k += 1
        dist.append(t)
    return ArcChain(_dedupe(feats), dist)


def _dedupe(feats):
    """Drop a corner listed twice in a row (the end of one step is the start
    of the next)."""
    out = []
    for f in feats:
        if out and f[0] == "corner" and out[-1][0] == "corner" and out[-1][1] == f[1]:
            continue
        out.append(f)
    return out
