"""The radius function and the push function of a part (floor 4).

Push-grasp (paper, section 3, assumption 5 relaxed "by considering
push-grasping [3] as is done in [18]"; Fig. 9: push-grasps resolve the 180
degree ambiguity of squeezes).  Conventions (docs/conventions.md,
"Push-grasp"; derivation in docs/push-grasp.md):

* The **upper** jaw pushes: it moves down (-y) and meets the part first, at
  the part's highest point, which is the feature of the support envelope at
  theta (:class:`~exactgrasp.parts.hull.SupportPiece`).  The lower jaw then
  closes without turning the part.
* The radius function about the centre of mass c is the support distance in
  the pushing direction: ``r(theta) = max_p (p - c) . n(theta)`` with
  ``n(theta) = (sin theta, cos theta)`` (the part-frame direction that the
  rotation by theta sends up).
* At contact point p, ``r'(theta) = dx(theta)``, the x-offset of the rotated
  contact from the rotated centre of mass.  The jaw's force (0, -F) at an
  offset dx > 0 turns the part clockwise (theta decreases), and conversely:
  the part turns the way that decreases r (Mason's rule: the pushing
  direction is the contact normal, so the two friction-cone edges are
  symmetric about it and can never outvote it; the sense of rotation is that
  of the normal's moment about c, whatever the pusher friction).  It stops at
  a local minimum of r (Goldberg 1993).

So the push map is a step function: steps ``[M_i, M_{i+1})`` (consecutive
local maxima of r, left-closed) onto the local minimum between them.  Its
period is that of r (2 pi for a part without rotational symmetry).

Exactness.  Every decision is the sign of ``dx`` at an exact orientation,
i.e. of a :class:`~exactgrasp.parts.mass.LinearForm` in the centre of mass
(certified by :meth:`LinearForm.sign`).  Minima at polygon edges are exact
edge normals; maxima (a vertex straight above c) are exact when c is exact
(polygons, polynomial curves), and otherwise (a transcendental c: the pie's
circular arc) they are *bracketed*: an open arc (lo, hi) of exact
orientations with a certified side test, refined on demand against any
exact orientation (:meth:`CriticalPoint.side`).

References
----------
Rao & Goldberg 1994, section 3, assumption 5, Figure 9; Goldberg 1993
(radius and push functions); Brost 1988 (push-grasp); Mason 1986 (Mason's
rule).
"""
from __future__ import annotations

import math
from fractions import Fraction

from ..errors import UnsupportedError
from ..numbers import Orientation, Real
from ..numbers.orientation import ccw_between
from ..algebra.poly import clear_denominators, fq, rational_poly
from ..numbers.real import atan2_ball, rational_between, to_ball, working_precision
from ..parts.mass import CentreOfMass, LinearForm, centre_of_mass
from .steps import Piece, StepRampFunction, STEP, RAMP

__all__ = ["CriticalPoint", "PushFunction", "push_function", "radius_ball", "radius_float", "outline_float"]


def _inside(lo, x, hi):
    """x in the open ccw arc (lo, hi)."""
    return not x == lo and not x == hi and ccw_between(lo, x, hi)


def _dx_form(w, theta: Orientation) -> LinearForm:
    """(R(theta) w)_x scaled by |theta| > 0: w_x cos - w_y sin."""
    wx, wy = w
    return wx.scale(theta.x) - wy.scale(theta.y)


class CriticalPoint:
    """A local extremum of r: ``kind`` "max" or "min"; ``exact`` an
    Orientation, or None with an exact open bracket ``(lo, hi)`` and the
    contact's centred vector ``w`` (LinearForms) deciding sides."""

    __slots__ = ("kind", "exact", "lo", "hi", "w")

    def __init__(self, kind, exact=None, lo=None, hi=None, w=None):
        self.kind, self.exact, self.lo, self.hi, self.w = kind, exact, lo, hi, w

    def side(self, theta: Orientation) -> int:
        """-1 / 0 / +1: theta before / at / after the point, for theta in the
        bracket (exact comparisons, then a certified sign of dx)."""
        if self.exact is not None:
            if theta == self.exact:
                return 0
            raise ValueError("side() of an exact point: compare orientations")
        s = _dx_form(self.w, theta).sign()
        return -s if self.kind == "max" else s

    def angle_ball(self, prec=64):
        """Certified angle (radians, arb) for display and tests."""
        if self.exact is not None:
            return self.exact.angle_ball(prec)
        wx, wy = self.w[0].ball(prec), self.w[1].ball(prec)
        if self.kind == "min":
            wx, wy = -wx, -wy
        with working_precision(prec + 16, exactly=True):
            return atan2_ball(wx, wy)

    def degrees(self) -> float:
        v = float(self.angle_ball(80).mid()) * 180 / math.pi
        return v % 360.0

    def refine(self, xs):
        """An exact open arc (lo, hi) holding the point and no x of ``xs``
        (or the exact Orientation equal to the point when some x is)."""
        if self.exact is not None:
            return self.exact
        lo, hi = self.lo, self.hi
        for x in xs:
            if _inside(lo, x, hi):
                s = self.side(x)
                if s == 0:
                    return x
                if s < 0:
                    lo = x
                else:
                    hi = x
        return lo, hi

    def __repr__(self):
        tag = str(self.exact) if self.exact is not None else f"in ({self.lo}, {self.hi})"
        return f"CriticalPoint({self.kind}, {tag}, ~{self.degrees():.6f} deg)"


class PushFunction:
    """The push map: steps ``[maxima[i], maxima[i+1])`` onto ``minima[i]``
    (cyclic, counter-clockwise).  ``identity`` when r is constant (a disk
    about its centre: every orientation is neutral)."""

    def __init__(self, maxima, minima, com: CentreOfMass, identity=False):
        self.maxima, self.minima, self.com, self.identity = tuple(maxima), tuple(minima), com, identity

    def __len__(self):
        return len(self.maxima)

    @property
    def exact(self) -> bool:
        return all(m.exact is not None for m in self.maxima + self.minima)

    @property
    def fixed_exact(self) -> bool:
        return all(m.exact is not None for m in self.minima)

    def fixed_points(self):
        return [m.exact for m in self.minima]

    def step_ramp(self, proxies=None) -> StepRampFunction:
        """The map as the library's step-ramp value type (period 2 pi, not
        assumed pi-periodic).  Bracketed maxima need ``proxies``: exact
        breakpoints, one per maximum, on the same side of every orientation
        the caller will apply the map to (see :meth:`CriticalPoint.refine`)."""
        if self.identity:
            return StepRampFunction([Piece(RAMP, Orientation(1, 0), Orientation(1, 0), full=True)])
        if not self.fixed_exact:
            raise UnsupportedError("push function: a local minimum of the radius function is transcendental "
                                   "(the centre of mass is not exact and lies off every symmetry axis)")
        starts = []
        for i, m in enumerate(self.maxima):
            if m.exact is not None:
                starts.append(m.exact)
            elif proxies is None or proxies[i] is None:
                raise UnsupportedError("push function: transcendental breakpoints need proxies")
            else:
                starts.append(proxies[i])
        n = len(starts)
        if n == 1:
            return StepRampFunction([Piece(STEP, starts[0], starts[0], self.minima[0].exact, full=True)])
        pieces = [Piece(STEP, starts[i], starts[(i + 1) % n], self.minima[i].exact) for i in range(n)]
        return StepRampFunction(pieces, pi_periodic=False)

    def to_json(self) -> dict:
        return {"kind": "push-grasp", "pushing_jaw": "upper",
                "pieces": [{"kind": "step", "start_deg": m.degrees(),
                            "start": str(m.exact) if m.exact is not None else None,
                            "start_bracket": None if m.exact is not None else [str(m.lo), str(m.hi)],
                            "fixed_deg": f.degrees(), "fixed": str(f.exact) if f.exact is not None else None}
                           for m, f in zip(self.maxima, self.minima)]}

    def __repr__(self):
        return "PushFunction(" + ", ".join(f"[{m.degrees():.4f}->{f.degrees():.4f}]"
                                          for m, f in zip(self.maxima, self.minima)) + ")"


# ------------------------------------------------------------ construction

def _vec_exact(w):
    return w[0].is_exact() and w[1].is_exact()


def _orientation(x, y):
    return Orientation(x, y)


class _Lazy:
    """The centred vector w = (2A p - M) of a point, built only when a ball
    filter cannot decide (polygon moments can have huge denominators)."""

    __slots__ = ("com", "P", "_w", "_balls")

    def __init__(self, com, P, balls):
        self.com, self.P, self._w, self._balls = com, P, None, balls

    @property
    def w(self):
        if self._w is None:
            self._w = self.com.relative(*self.P)
        return self._w

    def exact_direction(self, kind):
        """The exact direction of the critical point (max: w straight up, min:
        straight down) for a rational centre of mass and point, in integers
        (one common denominator, one integer gcd), or None."""
        ints = self._balls.get("ints")
        if ints is None:
            ints = self._balls["ints"] = _integer_moments(self.com)
        if ints is False or not all(isinstance(v, (int, Fraction)) for v in self.P):
            return None
        a, mx, my = ints
        X, Y = Fraction(self.P[0]), Fraction(self.P[1])
        Z = X.denominator * Y.denominator // math.gcd(X.denominator, Y.denominator)
        wx = a * int(X * Z) - mx * Z
        wy = a * int(Y * Z) - my * Z
        if kind == "min":
            wx, wy = -wx, -wy
        g = math.gcd(wx, wy)
        o = Orientation.__new__(Orientation)
        o.x, o.y, o._canon, o._pi = wy // g, wx // g, None, None
        return o


    def dx_sign(self, theta: Orientation) -> int:
        """sign of (R(theta)(P - c))_x: arb balls first (64, 256 bits), then exact."""
        from ..numbers.real import to_ball
        for prec in (64, 256):
            cb = self._balls.get(prec)
            if cb is None:
                cb = self._balls[prec] = self.com.ball(prec)
            with working_precision(prec + 16, exactly=True):
                v = ((to_ball(self.P[0], prec) - cb[0]) * to_ball(theta.x, prec)
                     - (to_ball(self.P[1], prec) - cb[1]) * to_ball(theta.y, prec))
            if v > 0:
                return 1
            if v < 0:
                return -1
        return _dx_form(self.w, theta).sign()


def _integer_moments(com):
    """(2A, M_x, M_y) times their common denominator, as integers, or False."""
    vals = (com.twice_area, com.moment_x, com.moment_y)
    if not all(v.is_exact() and isinstance(v.const, (int, Fraction)) for v in vals):
        return False
    qs = [Fraction(v.const) for v in vals]
    D = 1
    for q in qs:
        D = D * q.denominator // math.gcd(D, q.denominator)
    return tuple(int(q * D) for q in qs)

def _sinusoid_piece(lz: "_Lazy", s: Orientation, e: Orientation):
    """Sub-intervals of a piece on which dx = (R(theta) w)_x (vertex or circle
    centre, w = its point minus c): list of (sign, junction-after) with one
    junction at most."""
    ex = lz.com.exact
    if ex is not None and _zero(_sub(lz.P[0], ex[0])) and _zero(_sub(lz.P[1], ex[1])):
        return [(0, None)]
    ds = lz.dx_sign(s)
    de = lz.dx_sign(e)
    if ds > 0 and de < 0:
        ex = lz.exact_direction("max")
        return [(1, CriticalPoint("max", exact=ex) if ex is not None else _crit("max", lz.w, s, e)), (-1, None)]
    if ds < 0 and de > 0:
        ex = lz.exact_direction("min")
        return [(-1, CriticalPoint("min", exact=ex) if ex is not None else _crit("min", lz.w, s, e)), (1, None)]
    if ds == 0 and de == 0:  # pragma: no cover - a piece of measure pi
        raise UnsupportedError("radius function: a contact piece spans half a turn")
    return [((ds if ds != 0 else de), None)]


def _sub(a, b):
    if isinstance(a, Real) or isinstance(b, Real):
        return (a if isinstance(a, Real) else Real(a)) - (b if isinstance(b, Real) else Real(b))
    return a - b


def _zero(v):
    return v.sign() == 0 if isinstance(v, Real) else v == 0


def _crit(kind, w, s, e):
    if _vec_exact(w):
        wx, wy = w[0].const, w[1].const
        ex = Orientation(wy, wx) if kind == "max" else Orientation(_neg(wy), _neg(wx))
        return CriticalPoint(kind, exact=ex)
    # one coordinate exactly zero: the direction is exact from one sign
    for i in (0, 1):
        if w[i].is_exact() and _zero(w[i].const):
            sg = w[1 - i].sign() * (1 if kind == "max" else -1)
            ex = Orientation(sg, 0) if i == 0 else Orientation(0, sg)
            return CriticalPoint(kind, exact=ex)
    return CriticalPoint(kind, lo=s, hi=e, w=w)


def _neg(v):
    return -v


def _curve_piece(com: CentreOfMass, piece):
    """Sub-intervals of a rational-arc piece: critical parameters where c lies
    on the normal, (X - cx W)(X'W - XW') + (Y - cy W)(Y'W - YW') = 0, found
    exactly when that polynomial factors out of its transcendental parts."""
    g = piece.feature
    X, Y, W = (rational_poly([int(c) for c in cs]) for cs in (g.arc.X, g.arc.Y, g.arc.W))
    dX, dY, dW = X.derivative(), Y.derivative(), W.derivative()
    ux, uy = dX * W - X * dW, dY * W - Y * dW
    g0, g1, g2 = X * ux + Y * uy, W * ux, W * uy
    A2, MX, MY = com.twice_area, com.moment_x, com.moment_y
    # G = 2A g0 - Mx g1 - My g2, component by component
    comps = {}

    def put(key, coef, poly):
        if not _is_rational(coef):
            raise UnsupportedError("radius function on a curve with an irrational centre of mass: not supported")
        q = _to_frac(coef)
        if q == 0:
            return
        comps[key] = comps.get(key, rational_poly([])) + poly * fq(q)
    for form, poly, sg in ((A2, g0, 1), (MX, g1, -1), (MY, g2, -1)):
        put(None, form.const * sg, poly)
        for k, (c, _) in form.terms.items():
            put(k, c * sg, poly)
    comps = {k: v for k, v in comps.items() if not v.is_zero()}
    ts, te = piece.t_start, piece.t_end
    if not comps:
        return [(0, None)]
    polys = list(comps.values())
    gcd = polys[0]
    for p in polys[1:]:
        gcd = gcd.gcd(p)
    for p in polys:
        co = p / gcd if not gcd.is_zero() else p
        if co.degree() > 0:
            raise UnsupportedError("radius function: a critical point on a curve depends on the transcendental "
                                   "centre of mass (not supported)")
    lo_t, hi_t = (ts, te) if ts < te else (te, ts)
    roots = []
    if gcd.degree() > 0:
        num = clear_denominators(gcd)
        for r in Real.roots(num):
            if lo_t < r < hi_t:
                roots.append(r)
    roots.sort()
    if ts > te:
        roots.reverse()
    # samples between consecutive parameters, in the piece's theta order
    params = [ts] + roots + [te]
    out = []
    for i in range(len(params) - 1):
        a, b = params[i], params[i + 1]
        t = rational_between(a, b) if a < b else rational_between(b, a)
        th = g.theta_at(t)
        w = com.relative(*g.point(t))
        s = _dx_form(w, th).sign()
        out.append([s, None])
    for i, r in enumerate(roots):
        th = g.theta_at_exact(r)
        before, after = out[i][0], out[i + 1][0]
        if before > 0 > after:
            out[i][1] = CriticalPoint("max", exact=th)
        elif before < 0 < after:
            out[i][1] = CriticalPoint("min", exact=th)
        else:
            out[i][1] = ("touch", th)
    # merge touching zeros (no sign change)
    merged = []
    for s, j in out:
        if merged and isinstance(merged[-1][1], tuple):
            merged[-1] = [s, j]
        else:
            merged.append([s, j])
    return [tuple(x) for x in merged]




def _is_rational(v):
    return not isinstance(v, Real) or v.is_rational()


def _to_frac(v):
    if isinstance(v, Real):
        return v.to_fraction()
    return Fraction(v)


def push_function(hull, com: CentreOfMass | None = None) -> PushFunction:
    """The push map of the hull (the upper jaw pushes; Mason's rule).

    >>> from exactgrasp import PartSpec, convex_hull
    >>> f = push_function(convex_hull(PartSpec("2x1", points=((0, 0), (2, 0), (2, 1), (0, 1)))))
    >>> [str(m.exact) for m in f.maxima][:2]    # a corner straight above the centre (first max: ~63.4 deg)
    ['atan2(2, 1)', 'atan2(2, -1)']
    >>> [str(m.exact) for m in f.minima]        # the four edges, flat on the jaw
    ['atan2(1, 0)', 'atan2(0, -1)', 'atan2(-1, 0)', 'atan2(0, 1)']
    """
    com = centre_of_mass(hull) if com is None else com
    balls = {}     # the centre of mass as balls, per precision (shared by the filters)
    seq = []       # (sign, junction after), in theta order
    pieces = hull.pieces
    for p in pieces:
        f = p.feature
        if p.is_arc:
            sub = _curve_piece(com, p)
        elif getattr(f, "is_circle", False):
            sub = _sinusoid_piece(_Lazy(com, f.center, balls), p.start, p.end)
        else:
            sub = _sinusoid_piece(_Lazy(com, f.point, balls), p.start, p.end)
        for k, (s, j) in enumerate(sub):
            seq.append((s, j if k < len(sub) - 1 else ("end", p.end)))
    if all(s == 0 for s, _ in seq):
        return PushFunction((), (), com, identity=True)
    if any(s == 0 for s, _ in seq):
        raise UnsupportedError("radius function: constant on part of the circle (an arc centred at the centre "
                               "of mass): neutral push-grasps are not supported")
    maxima, minima = [], []
    n = len(seq)
    for i in range(n):
        s, j = seq[i]
        s2 = seq[(i + 1) % n][0]
        if isinstance(j, CriticalPoint):
            (maxima if j.kind == "max" else minima).append(j)
            continue
        if isinstance(j, tuple) and j[0] == "end":
            if s < 0 < s2:
                minima.append(CriticalPoint("min", exact=j[1]))
            elif s > 0 > s2:
                maxima.append(CriticalPoint("max", exact=j[1]))
    if not maxima or len(maxima) != len(minima):
        raise AssertionError("radius function: maxima and minima do not alternate")  # pragma: no cover
    # order: the minimum after each maximum, maxima sorted by their position
    order = [("max", m) for m in maxima] + [("min", m) for m in minima]
    order.sort(key=lambda km: _sort_key(km[1]))
    # rotate so that a maximum comes first
    k = next(i for i, (kind, _) in enumerate(order) if kind == "max")
    order = order[k:] + order[:k]
    mx = [m for kind, m in order if kind == "max"]
    mn = [m for kind, m in order if kind == "min"]
    if any(order[i][0] == order[(i + 1) % len(order)][0] for i in range(len(order))):
        raise AssertionError("radius function: extrema do not alternate")  # pragma: no cover
    return PushFunction(mx, mn, com)


class _SortKey:
    """Cyclic order of critical points: exact ones by their orientation,
    bracketed ones by their bracket (brackets hold no other critical point)."""

    __slots__ = ("o", "m")

    def __init__(self, m):
        self.m = m
        self.o = m.exact if m.exact is not None else m.lo

    def __lt__(self, other):
        if self.o == other.o:
            # an exact point equal to a bracket's lo comes first
            return self.m.exact is not None and other.m.exact is None
        return self.o < other.o


def _sort_key(m):
    return _SortKey(m)


# ------------------------------------------------------------ evaluation

def radius_ball(com: CentreOfMass, hull, theta: Orientation, prec: int = 128):
    """r(theta) as a certified arb ball: max over the hull of (p - c).n(theta)
    (the support point's piece is found exactly).  Vertices and circle pieces
    only (rational-arc contact points are algebraic: left to the float)."""
    p = _piece_at(hull, theta)
    f = p.feature
    with working_precision(prec + 16, exactly=True):
        nx, ny = to_ball(theta.y, prec), to_ball(theta.x, prec)
        norm = (nx * nx + ny * ny).sqrt()
        if p.is_arc:
            t = f.param_at(theta)
            P = f.point(t)
            base = to_ball(P[0], prec) * nx + to_ball(P[1], prec) * ny
        elif getattr(f, "is_circle", False):
            base = (to_ball(f.center[0], prec) * nx + to_ball(f.center[1], prec) * ny) + to_ball(f.radius, prec) * norm
        else:
            base = to_ball(f.point[0], prec) * nx + to_ball(f.point[1], prec) * ny
        cx, cy = com.ball(prec)
        return (base - cx * nx - cy * ny) / norm


def _piece_at(hull, theta):
    ps = hull.pieces
    for p in ps:
        if p.start == theta or _inside(p.start, theta, p.end) or (len(ps) == 1):
            return p
    return ps[-1]


def outline_float(hull, samples: int = 400):
    """Float boundary points (vertices, and samples along arc pieces), for plots."""
    pts = []
    for item in hull.boundary():
        if item[0] == "vertex":
            pts.append((float(item[1][0]), float(item[1][1])))
        elif item[0] == "circle":
            pts += item[1].sample_float(samples)
        else:
            _, geom, t0, t1 = item
            a, b = float(t0), float(t1)
            pts += [geom.arc.point_float(a + (b - a) * k / samples) for k in range(samples + 1)]
    return pts


def radius_float(hull, com: CentreOfMass, thetas_rad, samples: int = 400):
    """r at float angles (radians) from sampled boundary points: for plots only."""
    pts = outline_float(hull, samples)
    cx, cy = com.floats()
    out = []
    for th in thetas_rad:
        s, c = math.sin(th), math.cos(th)
        out.append(max((x - cx) * s + (y - cy) * c for x, y in pts))
    return out
