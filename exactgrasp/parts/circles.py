"""Circular arcs with exact, possibly algebraic, centre and end-points (floor 3).

A part file's ``"arcs"`` entry ``{"center": C, "from": F, "to": T}`` is the
arc of the circle about ``C`` through ``F`` and ``T``, counter-clockwise from
``F`` to ``T``, turning by less than 180 degrees, with ``|F - C| = |T - C|``
exactly (docs/conventions.md, "Part files").  Unlike a rational "curves"
parametrisation, the coordinates may be any exact real algebraic numbers: the
generalized-polygonal (GP) parts of the duality construction (paper, section
3.1) have circle arcs centred at the origin through algebraic vertices.

Why circle arcs are cheap: at the jaw orientation theta the upper jaw's
outward normal is ``n = (sin theta, cos theta)``; on the arc's normal range
the contact point is ``C + r n``, so its support is ``C.n + r`` and the sign
of the diameter's slope ``cross(p - q, n)`` equals ``cross(C - q, n)``
(``cross(r n, n) = 0``).  For the sign runs of ``d'`` an arc behaves exactly
like a vertex at its centre over its normal range, and two arcs with the same
centre facing each other give a ramp (``d`` constant).  Only the hull needs
more: where an arc meets a point or another arc the support functions are
compared through ``rho - w.n(theta)``, whose zeros are tangent directions (one
square root).
"""
from __future__ import annotations

import math
from fractions import Fraction

from ..numbers import Orientation, Real, as_real, certified_sign
from ..numbers.orientation import ball_direction_outside, ccw_between
from .envelope import SupportPiece, locate, overlap, restrict, splice_run

__all__ = ["CircleArc", "make_circle_arc", "insert_circle", "support_difference_runs"]


def _sq(c):
    return c * c


class CircleArc:
    """A circular arc feature: ``center``, ``frm`` and ``to`` exact points,
    ``r2`` the exact squared radius; counter-clockwise from ``frm`` to ``to``.

    On the hull it touches the upper jaw for theta in ``theta_range()``.
    Equality is by value (centre, end-points)."""

    __slots__ = ("center", "frm", "to", "r2", "_r", "_range")
    is_circle = True
    h = None  # no homogeneous integer coordinates (keeps polygon fast paths off)

    def __init__(self, center, frm, to, r2):
        self.center, self.frm, self.to, self.r2 = tuple(center), tuple(frm), tuple(to), r2
        self._r = None
        self._range = None

    @property
    def radius(self) -> Real:
        """The exact radius (a square root, built on first use)."""
        if self._r is None:
            self._r = Real.sqrt(self.r2)
        return self._r

    def theta_range(self):
        """``(start, end)``: the jaw orientations on which the arc's normal
        points up.  Normal direction ``(nx, ny)`` is theta = atan2(nx, ny);
        counter-clockwise normals run clockwise in theta, so the range is from
        the ``to`` normal to the ``from`` normal."""
        if self._range is None:
            (cx, cy), (fx, fy), (tx, ty) = self.center, self.frm, self.to
            self._range = (Orientation(ty - cy, tx - cx), Orientation(fy - cy, fx - cx))
        return self._range

    def point_float(self, theta: float):
        """The contact point at jaw orientation theta (radians), floats, for plots."""
        r = math.sqrt(float(self.r2))
        return (float(self.center[0]) + r * math.sin(theta), float(self.center[1]) + r * math.cos(theta))

    def sample_float(self, k: int = 64):
        """Points along the arc from ``frm`` to ``to`` (floats, for plots)."""
        cx, cy = float(self.center[0]), float(self.center[1])
        a0 = math.atan2(float(self.frm[1]) - cy, float(self.frm[0]) - cx)
        a1 = math.atan2(float(self.to[1]) - cy, float(self.to[0]) - cx)
        if a1 <= a0:
            a1 += 2 * math.pi
        r = math.sqrt(float(self.r2))
        return [(cx + r * math.cos(a0 + (a1 - a0) * i / k), cy + r * math.sin(a0 + (a1 - a0) * i / k))
                for i in range(k + 1)]

    def __eq__(self, other):
        if not isinstance(other, CircleArc):
            return NotImplemented
        return self.center == other.center and self.frm == other.frm and self.to == other.to

    def __hash__(self):
        return hash(("circle", self.center))

    def __repr__(self):
        return f"CircleArc(center={self.center}, from={self.frm}, to={self.to})"


def _sub(a, b):
    """a - b exactly, as a rational when it is one."""
    if isinstance(a, (int, Fraction)) and isinstance(b, (int, Fraction)):
        return a - b
    d = as_real(a) - as_real(b)
    return d.to_fraction() if d.is_rational() else d


def make_circle_arc(center, frm, to) -> CircleArc:
    """Check and build an arc.  Raises ValueError (one line) when the end-points
    are not at the same distance from the centre, the radius is zero, or the
    arc does not turn by strictly between 0 and 180 degrees counter-clockwise."""
    (cx, cy), (fx, fy), (tx, ty) = center, frm, to
    # decide |F - C|^2 = |T - C|^2 by one certified sign on the input
    # coordinates (no algebraic number is built unless they are equal)
    # coordinates relative to the centre first: one subtraction each, and a
    # translated part's differences are usually rational again, so the sign
    # needs no six-variable elimination (its degree is the product of six)
    ux, uy, vx, vy = _sub(fx, cx), _sub(fy, cy), _sub(tx, cx), _sub(ty, cy)
    same = certified_sign(lambda ux, uy, vx, vy: ux * ux + uy * uy - vx * vx - vy * vy, ux, uy, vx, vy)
    if same != 0:
        raise ValueError("|from - center| != |to - center|: the end-points are not on one circle about the centre")
    if fx == cx and fy == cy:
        raise ValueError("the radius is zero")
    r2f = _sq(fx - cx) + _sq(fy - cy)
    turn = certified_sign(lambda ax, ay, bx, by: ax * by - ay * bx, fx - cx, fy - cy, tx - cx, ty - cy)
    if turn <= 0:
        raise ValueError("the arc must turn counter-clockwise from 'from' to 'to' by more than 0 and less "
                         "than 180 degrees")
    r2 = r2f.to_fraction() if isinstance(r2f, Real) and r2f.is_rational() else r2f
    if isinstance(r2, Fraction) and r2.denominator == 1:
        r2 = r2.numerator
    return CircleArc(center, frm, to, r2)


# ------------------------------------------------------- support comparison

def _sign_rho_sqrtN_minus_L(sr, rho2, L, N) -> int:
    """sign(rho * sqrt(N) - L) for rho of sign ``sr`` with rho2 = rho**2, exact
    L and N > 0, with no square root: compare squares when the signs agree."""
    sl = _sgn(L)
    if sr >= 0 and sl <= 0:
        return 0 if sr == 0 and sl == 0 else 1
    if sr <= 0 and sl >= 0:
        return -1
    s = certified_sign(lambda a, b, c: a * b - c * c, rho2, N, L)
    return s if sr > 0 else -s


def _sgn(v) -> int:
    if isinstance(v, Real):
        return v.sign()
    return (v > 0) - (v < 0)


def support_sign(sr, rho2, w, theta: Orientation) -> int:
    """sign of rho - w.n(theta), n(theta) = (theta.y, theta.x)/|theta|:
    sign(rho |theta| - L), L = w.(theta.y, theta.x).  A ball filter on the
    inputs first; exact arithmetic (:func:`_sign_rho_sqrtN_minus_L`) only
    when it cannot decide (a zero, typically: an arc ending on a tangent)."""
    s = _f_sign_ball(sr, rho2, w, theta)
    if s is not None:
        return s
    L = w[0] * theta.y + w[1] * theta.x
    N = theta.x * theta.x + theta.y * theta.y
    return _sign_rho_sqrtN_minus_L(sr, rho2, L, N)


def _f_sign_ball(sr, rho2, w, theta):
    """The sign of rho |theta| - L from arb balls (64 and 160 bits), or None."""
    from ..numbers import to_ball
    for prec in (64, 160):
        r2, wx, wy = to_ball(rho2, prec), to_ball(w[0], prec), to_ball(w[1], prec)
        tx, ty = to_ball(theta.x, prec), to_ball(theta.y, prec)
        L = wx * ty + wy * tx
        rn = (r2 * (tx * tx + ty * ty)).sqrt() * sr  # rho |theta|
        v = rn - L
        if v > 0:
            return 1
        if v < 0:
            return -1
    return None


def _outside(nx, ny, window, prec=64) -> bool:
    """Is the direction with normal balls (nx, ny) (orientation (ny, nx))
    certainly outside the ccw arc [lo, hi) (a certified filter; False when
    undecided)?"""
    return ball_direction_outside(nx, ny, window[0], window[1], prec)


def _tangent_orientations(rho, sr, rho2, w, window=None):
    """The jaw orientations where rho = w.n exactly (0, 1 or 2 of them);
    ``rho`` is a function returning the exact rho (built only when needed).
    With ``window = (lo, hi)`` the roots that the balls place certainly
    outside [lo, hi) are not built (their callers drop them anyway)."""
    wx, wy = w
    W2 = wx * wx + wy * wy
    c = certified_sign(lambda a, b: a - b, W2, rho2)
    if c < 0:
        return []
    terms = getattr(rho, "terms", None)
    if c == 0:
        # n = sign(rho) w/|w|
        if sr == 0:
            return []
        o = Orientation(sr * wy, sr * wx)
        _record(o, terms, 0, 0, w, sr)
        return [o]
    sgns = (1, -1)
    if window is not None:
        from ..numbers.real import working_precision as Precision, to_ball
        with Precision(96):
            bw = (to_ball(wx, 64), to_ball(wy, 64))
            br = sr * to_ball(rho2, 64).sqrt()
            bq = (to_ball(W2, 64) - to_ball(rho2, 64)).sqrt()
            sgns = tuple(g for g in sgns if not _outside(br * bw[0] - g * bq * bw[1],
                                                         br * bw[1] + g * bq * bw[0], window))
        if not sgns:
            return []
    disc = W2 - rho2
    sq = Real.sqrt(disc)
    rho = rho()
    out = []
    for sgn in sgns:
        # n ~ rho w + sgn sq J w, J(x, y) = (-y, x)
        nx = rho * wx - sgn * sq * wy
        ny = rho * wy + sgn * sq * wx
        o = Orientation(ny, nx)
        _record(o, terms, sgn, sq, w, sr)
        out.append(o)
    return out


#: how each tangent orientation was built (``id -> (orientation, info)``),
#: so that later exact constructions at it can work in the generators
#: (radii, one square root) instead of its two algebraic coordinates
TANGENT_NORMALS = {}


def _record(o, terms, sgn, sq, w, sr):
    if terms is None:
        return
    if len(TANGENT_NORMALS) > 200000:
        TANGENT_NORMALS.clear()
    TANGENT_NORMALS[id(o)] = (o, TangentNormal(terms, sgn, sq, w, sr))


class TangentNormal:
    """A jaw normal built as a tangent direction: the direction vector
    ``(nx, ny) = rho w + sgn sq J w`` (``J (x, y) = (-y, x)``) of length
    ``|w|^2``, or, when ``sgn == 0``, ``sr w`` of length ``sr rho``;
    ``rho = sum(k * arc.radius for k, arc in terms)``."""

    __slots__ = ("terms", "sgn", "sq", "w", "sr")

    def __init__(self, terms, sgn, sq, w, sr):
        self.terms, self.sgn, self.sq, self.w, self.sr = terms, sgn, sq, w, sr


def tangent_normal(o: Orientation):
    """``(info, flip)`` when ``o`` (or ``o`` minus pi, flip -1) is a recorded
    tangent orientation, else None."""
    hit = TANGENT_NORMALS.get(id(o))
    if hit is not None and hit[0] is o:
        return hit[1], 1
    op = o._pi
    if op is not None:
        hit = TANGENT_NORMALS.get(id(op))
        if hit is not None and hit[0] is op:
            return hit[1], -1
    return None


def _rho_fn(value, terms):
    def rho():
        return value
    rho.terms = terms
    return rho


def orientation_between(a: Orientation, b: Orientation) -> Orientation:
    """A rational orientation strictly inside the counter-clockwise arc (a, b)
    (a != b), found in floats and certified exactly."""
    ra, rb = a.radians(), b.radians()
    span = (rb - ra) % (2 * math.pi)
    if span == 0.0:
        span = 2 * math.pi
    for k in range(20, 200, 20):
        m = ra + span / 2
        den = 1 << k
        o = Orientation(Fraction(round(math.cos(m) * den), den), Fraction(round(math.sin(m) * den), den))
        if ccw_between(a, o, b) and not o == a:
            return o
    # fall back to an exact bisector (a square root)
    return a + (b - a).halved()


def _single_run(sr, rho2, w, lo: Orientation, hi: Orientation):
    """The sign of f = rho - w.n on all of [lo, hi] when it has no zero
    there, decided without square roots, else None.

    On the circle of normals f = rho - |w| cos(angle(n, w)) is unimodal: its
    minimum rho - |w| is at n = w/|w|, its maximum rho + |w| at -w/|w|, and
    it is monotone in between.  An arc [lo, hi] shorter than pi holds at most
    one of the two.  If it holds neither, f is monotone there and keeps the
    common sign of its ends; if it holds the minimum, ends of sign -1 (f
    below them everywhere) or ends of sign +1 with rho - |w| > 0 decide it;
    the maximum likewise.  Any other case (a possible zero at an end,
    different end signs, an extremum of the other sign) goes to the exact
    tangents.  Only certified ball signs and exact comparisons of
    orientations: no algebraic number is built here."""
    # ends by the ball filter only: an end where f may vanish (an arc ending
    # on a tangent) goes to the exact path at once
    s_lo = _f_sign_ball(sr, rho2, w, lo)
    if s_lo is None:
        return None
    s_hi = _f_sign_ball(sr, rho2, w, hi)
    if s_hi != s_lo:
        return None
    wx, wy = w
    for o, at_min in ((Orientation(wy, wx), True), (Orientation(-wy, -wx), False)):
        if ccw_between(lo, o, hi) and not o == lo:
            if at_min == (s_lo < 0):
                return s_lo  # f stays on the far side of its ends
            # sign of the extremum rho -+ |w| must agree with the ends
            W2 = wx * wx + wy * wy
            c = certified_sign(lambda a, b: a - b, rho2, W2)  # sign(|rho| - |w|)
            if at_min and sr > 0 and c > 0:
                return 1
            if not at_min and sr < 0 and c > 0:
                return -1
            return None
    return s_lo


def support_difference_runs(rho, sr, rho2, w, lo: Orientation, hi: Orientation):
    """Sign runs ``(s, e, sign)`` of ``f(theta) = rho - w.n(theta)`` on the
    counter-clockwise arc [lo, hi) (shorter than pi); rho has sign ``sr`` and
    square ``rho2``; ``rho()`` returns it exactly (called only for tangents)."""
    if w[0] == 0 and w[1] == 0:
        return [(lo, hi, sr)]
    one = _single_run(sr, rho2, w, lo, hi)
    if one is not None:
        return [(lo, hi, one)]
    cuts = [t for t in _tangent_orientations(rho, sr, rho2, w, (lo, hi)) if ccw_between(lo, t, hi) and not t == lo]
    if len(cuts) == 2 and not ccw_between(lo, cuts[0], cuts[1]):
        cuts.reverse()
    pts = [lo] + cuts + [hi]
    runs = []
    for s, e in zip(pts, pts[1:]):
        if s == e:
            continue
        sign = support_sign(sr, rho2, w, orientation_between(s, e))
        if runs and runs[-1][2] == sign:
            runs[-1] = (runs[-1][0], e, sign)
        else:
            runs.append((s, e, sign))
    return runs


def _rho_w(arc: CircleArc, piece):
    """(rho(), sign of rho, rho**2, w) with support(arc) - support(piece
    feature) = rho - w.n."""
    f = piece.feature
    C = arc.center
    if isinstance(f, CircleArc):
        w = (f.center[0] - C[0], f.center[1] - C[1])
        sr = certified_sign(lambda a, b: a - b, arc.r2, f.r2)
        if sr == 0:
            return (lambda: 0), 0, 0, w
        rho = arc.radius - f.radius
        return _rho_fn(rho, ((1, arc), (-1, f))), sr, rho * rho, w
    p = f.point
    return _rho_fn(arc.radius, ((1, arc),)), 1, arc.r2, (p[0] - C[0], p[1] - C[1])


def insert_circle(env, arc: CircleArc):
    """Merge the circle arc into a support envelope (see
    :func:`exactgrasp.parts.hull.convex_hull`, pieces of
    :mod:`exactgrasp.parts.envelope`): where its support exceeds the
    current piece's, the arc touches the jaw."""
    a0, a1 = arc.theta_range()
    n = len(env)
    i0 = locate(env, a0)
    run = []
    k = 0
    while k < n:
        p = env[(i0 + k) % n]
        lo, hi = overlap(p.start, p.end, a0, a1)
        if lo is None:
            break
        rep = []
        if not lo == p.start:
            rep.append(restrict(p, p.start, lo))
        rho, sr, rho2, w = _rho_w(arc, p)
        for s, e, sign in support_difference_runs(rho, sr, rho2, w, lo, hi):
            rep.append(SupportPiece(arc, s, e) if sign > 0 else restrict(p, s, e))
        if not hi == p.end:
            rep.append(restrict(p, hi, p.end))
        run.append(rep)
        k += 1
    if not run:
        return env
    return splice_run(env, i0, run)
