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
* an **interior step** [u, v) with fixed point a: on the side where
  ``t cos(angle to a)`` is larger, the support point itself is a corner (the
  paper's straight edge); on the other side a circular arc centred on *its*
  breakpoint's ray, tangent to the ray's normal there, with radius R, followed
  by a corner at a rational normal q near a; the two meet along the stable
  edge of normal a.  An arc centred at ``(t_w - R) n(w)`` has
  ``h(theta) = (t_w - R) cos(theta - w) + R``: strictly monotone away from w,
  and by choosing R in [0, t_w) the value at a sweeps the whole interval
  ``[t_w cos(a - w), t_w cos(a - q))``.  R solves one linear equation and
  lies in ``Q(|U|, |V|)``;
* a **decreasing step** [u, v) (fixed point v, a ramp follows): the arc
  centred on ray u from the support point at u to a corner at a rational
  normal q, then the edge of normal v onto the ramp's arc;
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

Sizes: every coordinate lies in ``Q(|U|, |V|)`` for the step [u, v) it
belongs to (degree <= 4 for rational input directions), the distances are
simple rationals: neither degree nor bit size grows with the number of
pieces.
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
from .closure import dot, half_turn, low_degree_vector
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
    return str(v if sgn > 0 else _neg(v))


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
        if self.kind == INTERIOR:
            d = min(a - u, v - a) * frac
            self.q = pythagorean_between(a - d, p.start, p.fixed, d / 4)
            self.q2 = pythagorean_between(a + d, p.fixed, p.end, d / 4)
            cu, cv = math.cos(a - u), math.cos(v - a)
            cq, cq2 = math.cos(a - self.q.rad_from(u)), math.cos(self.q2.rad_from(u) - a)
            lo, hi = cu / cq2, (cq / cv if cv > 0 else math.inf)
        elif self.kind == DECREASING:
            d = (v - u) * frac
            self.q, self.q2 = pythagorean_between(v - d, p.start, p.end, d / 4), None
            lo, hi = math.cos(v - u), math.cos(v - self.q.rad_from(u))
        else:
            d = (v - u) * frac
            self.q, self.q2 = None, pythagorean_between(u + d, p.start, p.end, d / 4)
            c = math.cos(v - u)
            lo, hi = 1 / math.cos(self.q2.rad_from(u) - u), (1 / c if c > 0 else math.inf)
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


def _pick(lo: float, hi: float) -> Fraction:
    """The simplest rational in the middle half of the float interval
    (lo, hi) (a planning choice; every condition is then checked exactly)."""
    if not lo < hi:
        raise ConstructionFailed("empty interval for the stable edge's offset")
    w = hi - lo
    return simplest_between(Fraction(lo + w / 4), Fraction(hi - w / 4))


def _vecs(p):
    V = low_degree_vector
    return V(p.start), (None if p.fixed is None else V(p.fixed)), V(p.end)


def _rot(n):
    """n'(theta) for the unit normal n = n(theta) = (sin, cos): (cos, -sin)."""
    return (n[1], -n[0])


def _unit(o, norm):
    return (_div(o.y, norm), _div(o.x, norm))


def _interior(p, sp, tu, tv, feats):
    """Falling arc about a point of ray u, corner, stable edge of normal a on
    the line ``x . (A.y, A.x) = eta`` (eta rational: support ``h(a) = eta /
    |A|``), corner, rising arc about a point of ray v: coordinates in Q(|U|)
    and Q(|V|) respectively."""
    U, A, V = _vecs(p)
    nu_, nv_ = _norm(U), _norm(V)
    UA, VA = dot(U, A), dot(V, A)
    qA, q2A = _ndot(sp.q.n, A), _ndot(sp.q2.n, A)
    fu, fv = float(UA) / float(nu_), float(VA) / float(nv_)
    eta = _pick(max(float(tu) * fu, float(tv) * fv), min(float(tu) * float(qA), float(tv) * float(q2A)))
    # eta > t_u UA/|U|, eta > t_v VA/|V| (radii > 0); eta < t_u qA, t_v q2A (radii < t)
    if not (_positive(lambda e, n, t, d: e * n - t * d, eta, nu_, tu, UA)
            and _positive(lambda e, n, t, d: e * n - t * d, eta, nv_, tv, VA)
            and eta < tu * qA and eta < tv * q2A):
        raise ConstructionFailed("stable edge offset out of range")
    R = _div(_sub(_mul(eta, nu_), _mul(tu, UA)), _sub(_mul(qA, nu_), UA))
    C = _scale(_sub(tu, R), _unit(U, nu_))
    E1 = _padd(C, _scale(R, sp.q.n))
    R2 = _div(_sub(_mul(eta, nv_), _mul(tv, VA)), _sub(_mul(q2A, nv_), VA))
    C2 = _scale(_sub(tv, R2), _unit(V, nv_))
    E2 = _padd(C2, _scale(R2, sp.q2.n))
    PU = _scale(tu, _unit(U, nu_))
    PV = _scale(tv, _unit(V, nv_))
    feats += [("arc", C, PU, E1), ("corner", E1), ("corner", E2), ("arc", C2, E2, PV)]


def _edge_frame(p, r):
    """The step's end vectors and norms, n'(r), and the products with the
    rational unit normal r that the end steps use: |U| cos(r - u),
    |V| cos(v - r), |U| sin(r - u), |V| sin(v - r) (exact), and their
    unit-length floats for planning."""
    U, _, V = _vecs(p)
    nu_, nv_ = _norm(U), _norm(V)
    dr = _rot(r)
    rU, rV = _ndot(r, U), _ndot(r, V)
    sU, sV = -_ndot(dr, U), _ndot(dr, V)
    fl = (float(rU) / float(nu_), float(rV) / float(nv_), float(sU) / float(nu_), float(sV) / float(nv_))
    return U, V, nu_, nv_, dr, rU, rV, sU, sV, fl


def _decreasing(p, sp, tu, tv, feats):
    """Arc about a point of ray u up to the rational normal r, where its
    support is the rational eta; edge of normal r to the corner E2 on the
    line of normal v at t_v; edge of normal v onto the ramp's arc."""
    r = sp.q.n
    U, V, nu_, nv_, dr, rU, rV, sU, sV, (cru, cvr, sru, svr) = _edge_frame(p, r)
    t_u, t_v = float(tu), float(tv)
    emax = (t_v / svr + t_u * sru / (1 - cru)) / (cvr / svr + sru / (1 - cru))
    eta = _pick(max(t_u * cru, t_v / cvr), min(t_u, emax))
    # R = (eta - t_u cru)/(1 - cru) in [0, t_u); sigma = (t_v - eta cvr)/svr < 0;
    # the edge at r runs forward: sigma > -(t_u - R) sru
    ok = (_positive(lambda e, n, t, d: e * n - t * d, eta, nu_, tu, rU) and eta < tu
          and _positive(lambda e, d, t, n: e * d - t * n, eta, rV, tv, nv_)
          and _positive(lambda e, tu, tv, nu, nv, rU, rV, sU, sV:
                        (tv * nv - e * rV) * (nu - rU) + (tu - e) * sU * sV,
                        eta, tu, tv, nu_, nv_, rU, rV, sU, sV))
    if not ok:
        raise ConstructionFailed("decreasing step's offsets out of range")
    R = _div(_sub(_mul(eta, nu_), _mul(tu, rU)), _sub(nu_, rU))
    C = _scale(_sub(tu, R), _unit(U, nu_))
    E1 = _padd(C, _scale(R, r))
    sigma = _div(_sub(_mul(tv, nv_), _mul(eta, rV)), sV)
    E2 = _padd(_scale(eta, r), _scale(sigma, dr))
    PU = _scale(tu, _unit(U, nu_))
    feats += [("arc", C, PU, E1), ("corner", E2)]


def _increasing(p, sp, tu, tv, feats):
    """The mirror image of :func:`_decreasing`: edge of normal u from the
    ramp's arc to the corner E1, edge of normal r (rational) at the rational
    offset eta, arc about a point of ray v."""
    r = sp.q2.n
    U, V, nu_, nv_, dr, rU, rV, sU, sV, (cru, cvr, sru, svr) = _edge_frame(p, r)
    t_u, t_v = float(tu), float(tv)
    emax = (t_v * svr / (1 - cvr) + t_u / sru) / (svr / (1 - cvr) + cru / sru)
    eta = _pick(max(t_u / cru, t_v * cvr), min(t_v, emax))
    # sigma = (eta cru - t_u)/sru > 0; R' = (eta - t_v cvr)/(1 - cvr) in [0, t_v);
    # the edge at r runs forward: (t_v - R') svr > sigma
    ok = (_positive(lambda e, d, t, n: e * d - t * n, eta, rU, tu, nu_) and eta < tv
          and _positive(lambda e, n, t, d: e * n - t * d, eta, nv_, tv, rV)
          and _positive(lambda e, tu, tv, nu, nv, rU, rV, sU, sV:
                        (tv - e) * sV * sU - (e * rU - tu * nu) * (nv - rV),
                        eta, tu, tv, nu_, nv_, rU, rV, sU, sV))
    if not ok:
        raise ConstructionFailed("increasing step's offsets out of range")
    sigma = _div(_sub(_mul(eta, rU), _mul(tu, nu_)), sU)
    E1 = _padd(_scale(eta, r), _scale(sigma, dr))
    R2 = _div(_sub(_mul(eta, nv_), _mul(tv, rV)), _sub(nv_, rV))
    C2 = _scale(_sub(tv, R2), _unit(V, nv_))
    E2 = _padd(C2, _scale(R2, r))
    PV = _scale(tv, _unit(V, nv_))
    feats += [("corner", E1), ("arc", C2, E2, PV)]


def _ramp(p, t, feats):
    U, _, V = _vecs(p)
    PU = _scale(t, _unit(U, _norm(U)))
    PV = _scale(t, _unit(V, _norm(V)))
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
