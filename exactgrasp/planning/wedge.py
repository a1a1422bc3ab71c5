"""Guaranteed plans in the non-deterministic "wedge" reading, decided
exactly for polygons by the *preimage chain* (paper, section 3.3, the proof
of Theorem 3: boxes whose images fit the next box; docs/critical.md).

In the wedge reading (docs/conventions.md) a start theta of a step
[a, c) with fixed point b may stop at any point of cl(F) on its way to b, or
at b.  The least and largest outcomes Gamma_2 <= Gamma_1 are monotone, and
a start x has every outcome in an arc [p, q] exactly when Gamma_2(x) >= p
and Gamma_1(x) <= q, so the starts that surely land in [p, q] form the arc
[x2(p), x1(q)] with x2, x1 the generalised inverses: the *preimage* of the
arc.  Since a squeeze may be applied at any gripper angle, only widths
matter, and a plan exists when the chain

    l_0 = widest arc of starts all ending at one fixed point,
    l_{k+1} = W(l_k) = sup over placements p of |preimage([p, p + l_k])|

exceeds the hull h1 of the first squeeze's image cl(F) + {fixed points}
(modulo the period).  It stalls -- no plan -- when W(l) <= l below h1.

Two versions are computed with exact angles (:class:`~exactgrasp.numbers.Orientation`):

* *robust* (plans with a positive margin, the project's plans): an arc of
  width below l_k is reachable; W is the left limit, so each step is a sup
  of preimages of slightly shorter arcs; a plan exists when h1 < l_k.
* *generous* (every plan, also on a set of measure zero): the closed hulls
  [x2^-(p), x1^+(q)] contain every exact preimage, so if this chain stalls
  below h1 no plan at all exists.

For a polygon every end of F is a fixed angle (an edge flush with a jaw)
or star +- alpha (alpha = atan mu) of a vertex-vertex contact, so every
length in the chain is Theta + K alpha with Theta a fixed angle and K an
integer: every comparison the computation makes is affine in alpha.  The
computation records each comparison with K != 0 (:class:`Record`); on the
alpha-interval where none of them changes sign the whole computation, and
so its verdict, is the same (:func:`region`).  This is what decides mu*
exactly (:mod:`exactgrasp.planning.mustar`).
"""
from __future__ import annotations

from bisect import bisect_left
from dataclasses import dataclass, field
from fractions import Fraction

from ..mechanics import frictional_orientations, grasp_function
from ..mechanics.diameter import contact_events
from ..mechanics.steps import RAMP
from ..numbers import Orientation
from ..numbers.orientation import OrderKey
from .maps import period_of

__all__ = ["LA", "WedgeChain", "wedge_chain", "Record", "region", "NotPolygonal", "prove_no_plan"]

_ZERO = Orientation(1, 0)


class NotPolygonal(ValueError):
    """The chain needs vertex-vertex contact events only (a polygon) and
    rational-direction breakpoints."""


# ------------------------------------------------------------ tagged lifted angles

class _Recorder:
    def __init__(self):
        self.records = []


_REC: list = []   # a stack of active recorders


class Record:
    """One comparison the chain made whose outcome depends on alpha: the two
    sides ``a`` and ``b`` (:class:`LA`) at the alpha of the run and the sign
    of a - b there; ``diff`` = a - b (built only when asked for)."""

    __slots__ = ("a", "b", "sign", "_diff", "shape")

    def __init__(self, a, b, sign, shape=False):
        self.a, self.b, self.sign, self._diff = a, b, sign, None
        self.shape = shape      # one of the comparisons that fix F's shape (star -+ alpha against an event end)

    @property
    def diff(self) -> "LA":
        if self._diff is None:
            self._diff = self.a - self.b
        return self._diff

    @property
    def k(self) -> int:
        return self.a.k - self.b.k

    def degrees(self) -> float:
        """a - b in degrees from the two correctly rounded sides (error below 1e-12 degrees)."""
        return self.a.degrees() - self.b.degrees()


def _o_add(a: Orientation, b: Orientation) -> Orientation:
    ax, ay, bx, by = a.x, a.y, b.x, b.y
    if type(ax) is int and type(ay) is int and type(bx) is int and type(by) is int:
        return Orientation._from_ints(ax * bx - ay * by, ax * by + ay * bx)
    return a + b


def _o_neg(a: Orientation) -> Orientation:
    if type(a.x) is int and type(a.y) is int:
        return Orientation._from_ints(a.x, -a.y)
    return -a


class LA:
    """A lifted angle o + 2 pi w (o an exact Orientation read in [0, 2 pi)),
    tagged with its alpha coefficient k: the value is Theta + k alpha with
    Theta independent of mu.  Comparisons are exact; those whose two sides
    have different k are recorded (they may change with mu)."""

    __slots__ = ("o", "w", "k", "_d")

    def __init__(self, o: Orientation, w: int = 0, k: int = 0):
        self.o, self.w, self.k, self._d = o, w, k, None

    def __add__(self, other: "LA") -> "LA":
        if other.o == _ZERO:
            return LA(self.o, self.w + other.w, self.k + other.k)
        s = _o_add(self.o, other.o)
        carry = 1 if s < self.o else 0
        return LA(s, self.w + other.w + carry, self.k + other.k)

    def __neg__(self) -> "LA":
        if self.o == _ZERO:
            return LA(_ZERO, -self.w, -self.k)
        return LA(_o_neg(self.o), -self.w - 1, -self.k)

    def __sub__(self, other: "LA") -> "LA":
        return self + (-other)

    def cmp(self, other: "LA") -> int:
        if self.w != other.w:
            c = -1 if self.w < other.w else 1
        else:
            c = self.o._cmp(other.o)
        if self.k != other.k and _REC:
            _REC[-1].records.append(Record(self, other, c))
        return c

    def __lt__(self, other):
        return self.cmp(other) < 0

    def __le__(self, other):
        return self.cmp(other) <= 0

    def __gt__(self, other):
        return self.cmp(other) > 0

    def __ge__(self, other):
        return self.cmp(other) >= 0

    def same(self, other) -> bool:
        return self.cmp(other) == 0

    def ball(self, prec: int = 128):
        """An arb ball of the real value."""
        from ..numbers.real import pi_ball, to_ball, working_precision
        with working_precision(prec + 16):
            b = self.o._turn_ball(prec) if not self.o == _ZERO else to_ball(0, prec)
            return b + 2 * pi_ball() * self.w

    def degrees(self) -> float:
        d = self._d
        if d is None:
            d = self._d = (self.o.degrees() if not self.o == _ZERO else 0.0) + 360.0 * self.w
        return d

    def __repr__(self):
        return f"LA({self.degrees():.6f} deg, k={self.k})"


def _signed(o: Orientation, k: int = 0) -> LA:
    """o as a lifted angle in (-pi, pi]."""
    if o.half() == 1 and not o == Orientation(-1, 0):
        return LA(o, -1, k)
    return LA(o, 0, k)


# ------------------------------------------------------------ the chain

@dataclass
class WedgeChain:
    """The preimage chain at one friction mu (module docstring)."""
    mu: Fraction
    robust: bool
    plan: bool                 # robust: a plan with positive margin exists; generous: some plan may exist
    squeezes: int | None       # the length of the shortest plan (robust chain), when plan
    widths: list               # l_0, l_1, ... (LA)
    h1: LA | None              # hull of the first squeeze's image (None: it is everything)
    reason: str
    records: list = field(default_factory=list, repr=False)
    period: LA | None = None
    undecided: bool = False    # the level budget ran out (near mu* the chain grows by tiny steps)

    def widths_deg(self):
        return [w.degrees() for w in self.widths]


class _Staircase:
    """The completed graph of a monotone lifted map (Gamma_2 or Gamma_1) over
    three periods, as a polyline whose heights never decrease; inverses by
    bisection on the heights."""

    def __init__(self, pts, T: LA):
        self.x = [p[0] for p in pts]
        self.y = [p[1] for p in pts]
        self.T = T

    def _find_first(self, y):
        lo, hi = 0, len(self.y)
        while lo < hi:
            m = (lo + hi) // 2
            if self.y[m] < y:
                lo = m + 1
            else:
                hi = m
        return lo

    def _find_last(self, y):
        lo, hi = 0, len(self.y)
        while lo < hi:
            m = (lo + hi) // 2
            if y < self.y[m]:
                hi = m
            else:
                lo = m + 1
        return lo - 1

    def lo(self, y: LA) -> LA:
        """x^-(y): the smallest x with (x, y) on the completed graph."""
        i = self._find_first(y)
        if self.y[i].same(y):
            return self.x[i]
        # the segment (i-1, i) crosses height y: vertical or diagonal (x = y on a ramp)
        if self.x[i - 1].same(self.x[i]):
            return self.x[i]
        return y

    def hi(self, y: LA) -> LA:
        """x^+(y): the largest x with (x, y) on the completed graph."""
        j = self._find_last(y)
        if self.y[j].same(y):
            return self.x[j]
        if self.x[j].same(self.x[j + 1]):
            return self.x[j]
        return y


def _lift_after(o: Orientation, base: LA, k: int) -> LA:
    """The lift of o (with tag k) in [base, base + 2 pi)."""
    v = LA(o, 0, k)
    d = v - base
    return base + LA(d.o, 0, k - base.k)


class _Setup:
    """Gamma's steps over one period and F's tagged closed arcs, lifted."""

    def __init__(self, hull, mu: Fraction, gamma=None):
        self.mu = Fraction(mu)
        g = grasp_function(hull) if gamma is None else gamma
        if any(p.kind == RAMP for p in g.pieces):
            raise NotPolygonal("the wedge chain needs a step function Gamma (a polygon)")
        Tor, copies = period_of(g)
        if Tor is None or copies < 2:
            raise NotPolygonal("the wedge chain needs a period of at most 180 degrees")
        self.T = LA(Tor, 0, 0)
        events = contact_events(hull)
        if any(e.upper.is_arc or e.lower.is_arc or e.kind != "vertex-vertex" for e in events):
            raise NotPolygonal("the wedge chain handles polygons (vertex-vertex contact events) only")
        alpha = Orientation.atan(self.mu)
        self.alpha = alpha
        self.events = events
        bounds = {e.start for e in events}
        stars = []
        for e in events:
            (px, py), (qx, qy) = e.upper.feature.point, e.lower.feature.point
            stars.append(Orientation(py - qy, px - qx))
        self.stars = stars
        # alpha-dependence of F's shape: every clipping comparison (module docstring)
        self.shape_records = []
        F = frictional_orientations(hull, self.mu)
        if F.full:
            self.F_full = True
            return
        self.F_full = False
        tagged = []
        starset = set(stars)
        for lo, hi in F.intervals:
            kl = 0 if lo in bounds else -1
            kh = 0 if hi in bounds else 1
            if kl == -1 and _o_add(lo, alpha) not in starset:
                raise NotPolygonal("an end of F is neither a breakpoint nor star - alpha")
            if kh == 1 and (hi - alpha) not in starset:
                raise NotPolygonal("an end of F is neither a breakpoint nor star + alpha")
            tagged.append((lo, kl, hi, kh))
        n = len(g.pieces) // copies
        ps = g.pieces[:n]
        a0 = LA(ps[0].start, 0, 0)
        steps = []
        for i, p in enumerate(ps):
            a = _lift_after(p.start, a0, 0)
            b = _lift_after(p.fixed, a, 0)
            c = _lift_after(p.end, a, 0)
            if c.same(a):
                c = a + LA(_ZERO, 1, 0)
            steps.append((a, b, c))
        self.steps = steps
        self.a0 = a0
        # closed arcs of cl(F), lifted near the window [a0 - T, a0 + 2T]
        arcs = []
        seen = []
        for lo, kl, hi, kh in tagged:
            lo_l = _lift_after(lo, a0, kl)
            hi_l = _lift_after(hi, lo_l, kh)
            while not lo_l < a0 + self.T:
                lo_l, hi_l = lo_l - self.T, hi_l - self.T
            if any(lo_l.same(x) for x in seen):
                continue
            seen.append(lo_l)
            for j in range(-2, 5):
                shift = LA(_ZERO, 0, 0)
                for _ in range(abs(j)):
                    shift = shift + self.T if j > 0 else shift - self.T
                arcs.append((lo_l + shift, hi_l + shift))
        self.arcs = arcs

    def clip(self, lo: LA, hi: LA):
        """cl(F) within the closed arc [lo, hi], as sorted closed arcs."""
        out = []
        for s, e in self.arcs:
            if e < lo or hi < s:
                continue
            s2 = lo if s < lo else s
            e2 = hi if hi < e else e
            out.append((s2, e2))
        out.sort(key=lambda se: (se[0].w, _Key(se[0].o)))
        return out


_Key = OrderKey   # numbers.orientation: ordered by < alone


def _staircases(S: _Setup):
    """The completed graphs of Gamma_2 and Gamma_1 over three periods, and
    the gaps of cl(F) + {fixed points} within one period."""
    T = S.T
    g2, g1, gaps = [], [], []
    for rep in (-1, 0, 1, 2):
        shift = LA(_ZERO, 0, 0)
        for _ in range(abs(rep)):
            shift = shift + T if rep > 0 else shift - T
        for (a, b, c) in S.steps:
            a, b, c = a + shift, b + shift, c + shift
            up = S.clip(a, b)
            down = S.clip(b, c)
            # Gamma_2: ramps on cl(F) in [a, b], constant to the next F start, then b until c
            first = up[0][0] if up else b
            g2.append((a, first))
            for i, (s, e) in enumerate(up):
                g2.append((s, s))
                g2.append((e, e))
                nxt = up[i + 1][0] if i + 1 < len(up) else b
                g2.append((e, nxt))
            g2.append((c, b))
            # Gamma_1: b on [a, first F start in [b, c]), ramps on cl(F), constant at the last F end
            g1.append((a, b))
            prev = b
            for s, e in down:
                g1.append((s, prev))
                g1.append((s, s))
                g1.append((e, e))
                prev = e
            g1.append((c, prev))
            if rep == 0:
                pts = [(s, e) for s, e in up] + [(b, b)] + [(s, e) for s, e in down]
                pts.sort(key=lambda se: (se[0].w, _Key(se[0].o)))
                cur = a
                for s, e in pts:
                    if cur < s:
                        gaps.append(s - cur)
                    if cur < e:
                        cur = e
                if cur < c:
                    gaps.append(c - cur)
    return _Staircase(_dedupe(g2), T), _Staircase(_dedupe(g1), T), gaps


def _dedupe(pts):
    out = []
    for p in pts:
        if out and out[-1][0].same(p[0]) and out[-1][1].same(p[1]):
            continue
        out.append(p)
    return out


def wedge_chain(hull, mu, robust: bool = True, gamma=None, max_levels: int = 20000) -> WedgeChain:
    """The preimage chain at friction ``mu`` (rational): whether a guaranteed
    plan exists in the wedge reading (module docstring), with every
    alpha-dependent comparison recorded."""
    mu = Fraction(mu)
    rec = _Recorder()
    _REC.append(rec)
    try:
        S = _Setup(hull, mu, gamma)
        if S.F_full:
            return WedgeChain(mu, robust, False, None, [], None, "F is the whole circle: nothing turns")
        out = _run(S, robust, max_levels)
    finally:
        _REC.pop()
    out.records = _shape_records(S) + rec.records
    out.period = S.T
    return out


def _shape_records(S: _Setup):
    """The clipping comparisons that fix F's shape on each vertex-vertex event:
    star - alpha against the event's start, star + alpha against its end, and
    whether the arc of half-width alpha meets the event at all."""
    out = []
    A = LA(S.alpha, 0, 1)
    zero = LA(_ZERO, 0, 0)
    for e, star in zip(S.events, S.stars):
        for d in (_signed(star - e.start), _signed(e.end - star)):
            for v in (d - A, d + A):
                out.append(Record(v, zero, v.cmp(zero), shape=True))
    return out


def _run(S: _Setup, robust: bool, max_levels: int) -> WedgeChain:
    g2, g1, gaps = _staircases(S)
    T = S.T
    zero = LA(_ZERO, 0, 0)
    if not gaps:
        return WedgeChain(S.mu, robust, False, None, [], None,
                          "cl(F) and the fixed points cover the circle: one squeeze leaves everything possible")
    G = gaps[0]
    for x in gaps[1:]:
        if G < x:
            G = x
    h1 = T - G
    # heights where the inverses change form, over one period of placements
    y_lo, y_hi = S.steps[0][0], S.steps[0][0] + T
    V2 = [y for y in _uniq(g2.y) if not y < y_lo and y < y_hi]
    V1 = _uniq(g1.y)
    # level 0: the widest open arc of starts that all end at one fixed point
    l0 = None
    for (a, b, c) in S.steps:
        w = g1.hi(b) - g2.lo(b)
        if l0 is None or l0 < w:
            l0 = w
    widths = [l0]

    def fits(l):
        return h1 < l if robust else not l < h1

    if fits(l0):
        return WedgeChain(S.mu, robust, True, 2, widths, h1, "the first squeeze's image fits the last preimage")
    for level in range(1, max_levels + 1):
        l = widths[-1]
        best = None
        cands = list(V2)
        for v in V1:
            p = v - l
            # bring p into [y_lo, y_hi)
            while p < y_lo:
                p = p + T
            while not p < y_hi:
                p = p - T
            cands.append(p)
        for p in cands:
            q = p + l
            if robust:
                w1 = g1.lo(q) - g2.lo(p)
                w2 = g1.hi(q) - g2.hi(p)
                w = w2 if w1 < w2 else w1
            else:
                w = g1.hi(q) - g2.lo(p)
            if best is None or best < w:
                best = w
        if not l < best:
            return WedgeChain(S.mu, robust, False, None, widths, h1,
                              f"the preimage chain stalls at level {level}: no arc of width "
                              f"{l.degrees():.6f} deg has a wider preimage, and the first image needs "
                              f"{h1.degrees():.6f} deg")
        widths.append(best)
        if fits(best):
            return WedgeChain(S.mu, robust, True, level + 2, widths, h1,
                              f"the preimage chain reaches the first image's hull after {level + 1} levels")
    return WedgeChain(S.mu, robust, False, None, widths, h1, "level budget exhausted (undecided)", undecided=True)


def _uniq(ys):
    out = []
    for y in ys:
        if not out or not out[-1].same(y):
            out.append(y)
    return out


# ------------------------------------------------------------ regions in alpha

def _flip(rec: Record, alpha_ball, prec=128):
    """The alpha at which a recorded comparison changes sign (a ball), or None."""
    from ..numbers.real import working_precision
    K = rec.k
    if K == 0:
        return None
    with working_precision(prec + 16):
        d0 = rec.a.ball(prec) - rec.b.ball(prec)
        return alpha_ball - d0 / K


_SLACK_DEG = 1e-7   # far above the 1e-12 degree error of the float filter


def region(chain: WedgeChain, prec: int = 128):
    """(below, above, rec_below, rec_above): balls of the nearest alphas
    below and above atan(mu) where a recorded comparison changes sign (None:
    0 or pi/2), with the comparisons.  On the open alpha-interval between
    them every recorded comparison keeps its sign (each is affine in
    alpha), so the chain -- and its verdict -- is the same.

    A certified filter first: each flip in degrees from the correctly
    rounded sides (error below 1e-12 degrees); only the flips within
    ``_SLACK_DEG`` of the nearest ones are enclosed in arb balls."""
    import math
    from ..numbers.real import pi_ball, to_ball, working_precision
    a0d = math.degrees(math.atan(chain.mu))
    ups, downs = [], []
    seen = set()
    for r in chain.records:
        K = r.k
        if K == 0:
            continue
        key = (id(r.a), id(r.b))
        if key in seen:
            continue
        seen.add(key)
        if r.sign == 0:
            raise ValueError("a comparison is tied at this mu: it is a breakpoint; choose another mu")
        f = a0d - r.degrees() / K
        if f > a0d - _SLACK_DEG and f < 90 + _SLACK_DEG:
            ups.append((f, r))
        if f < a0d + _SLACK_DEG and f > -_SLACK_DEG:
            downs.append((f, r))
    with working_precision(prec + 16):
        a0 = to_ball(chain.mu, prec).atan()
        half_pi = pi_ball() / 2

        def pick(cands, above):
            if not cands:
                return None, None
            # flips within the slack of mu itself are decided by balls; of the others, only those
            # within the slack of the nearest can be the nearest
            far = [f for f, _ in cands if abs(f - a0d) > _SLACK_DEG]
            best_f = (min(far) if above else max(far)) if far else a0d
            near = [r for f, r in cands if abs(f - best_f) <= _SLACK_DEG or abs(f - a0d) <= _SLACK_DEG]
            best = rb = None
            for r in near:
                f = _flip(r, a0, prec)
                if not (f > a0 or f < a0):
                    raise ValueError("cannot separate a breakpoint from mu at this precision")
                if above and f > a0 and f < half_pi and (best is None or f < best):
                    best, rb = f, r
                if not above and f < a0 and f > 0 and (best is None or f > best):
                    best, rb = f, r
            return best, rb

        above, ra = pick(ups, True)
        below, rb = pick(downs, False)
        return below, above, rb, ra


# ------------------------------------------------------------ mu* exactly

@dataclass
class WedgeCritical:
    """mu* of the wedge reading (docs/critical.md, "The wedge reading").

    ``mu_star`` exact (Fraction or :class:`~exactgrasp.numbers.Real`), the
    root of ``polynomial`` (integer coefficients of t = tan alpha, constant
    first) in its isolating interval; ``K`` and ``theta``: the critical
    comparison is theta + K alpha = 0 (theta a fixed angle, an exact
    Orientation modulo 2 pi); ``below``: the robust chain at a rational mu
    just below (a plan, the same on [its lower region end, mu*)); ``above``:
    the generous chain at a rational mu just above (no plan at all, the same
    on (mu*, its upper region end]); ``at``: (robust, generous) verdicts at
    mu* itself when mu* is rational; ``evaluations``: chains computed."""
    mu_star: object
    K: int
    theta: Orientation
    polynomial: list
    interval: tuple
    below: WedgeChain
    above: WedgeChain
    above_robust: WedgeChain
    at: tuple | None
    evaluations: int
    kind: str = "interior"       # "interior" (0 < mu* < mu_disk), "mu_disk", "zero"
    shape: bool = False          # the critical comparison is one of F's shape comparisons


def _q_of_arf(x) -> Fraction:
    m, e = x.man_exp()
    m, e = int(m), int(e)
    return Fraction(m * 2 ** e) if e >= 0 else Fraction(m, 2 ** -e)


def _simplest_between(x: Fraction, y: Fraction) -> Fraction:
    """The rational of smallest denominator strictly between x < y (Stern-Brocot)."""
    import math
    fl = math.floor(x)
    if fl + 1 < y:
        return Fraction(fl + 1)
    if x == fl:
        if fl + 1 < y:
            return Fraction(fl + 1)
    # x and y share the integer part fl (or y = fl + 1)
    r = _simplest_between(1 / (y - fl), 1 / (x - fl)) if x > fl else None
    if r is None:  # x == fl: 1/(y - fl) < z
        n = math.floor(1 / (y - fl)) + 1
        return fl + Fraction(1, n)
    return fl + 1 / r


def _tan_bounds(a_ball):
    """Rational bounds (lo, hi) of tan of a ball of angles."""
    t = a_ball.tan()
    return _q_of_arf(t.lower()), _q_of_arf(t.upper())


def _theta(rec: Record, mu: Fraction) -> Orientation:
    return rec.diff.o - Orientation.atan(mu).times(rec.k)


def _same_flip(r1: Record, mu1, f1, r2: Record, mu2, f2) -> bool:
    """Do two recorded comparisons change sign at the same alpha?  Exact:
    K2 theta1 == K1 theta2 modulo 2 pi, and the balls closer than
    2 pi / |K1 K2| (the only other solutions)."""
    from ..numbers.real import pi_ball
    k1, k2 = r1.k, r2.k
    if not _theta(r1, mu1).times(k2) == _theta(r2, mu2).times(k1):
        return False
    gap = abs(f1 - f2)
    return bool(gap < 2 * pi_ball() / abs(k1 * k2))


def _tan_polynomial(theta: Orientation, K: int):
    """Integer coefficients (constant first) of the polynomial in t = tan alpha
    whose roots include every alpha with K alpha = -theta (mod pi)."""
    from math import comb
    v = -theta if K > 0 else theta
    if not v.is_rational():
        raise NotPolygonal("the critical angle has irrational direction data")
    vx, vy = v.x, v.y
    k = abs(K)
    s = [0, 1, 0, -1]
    return [comb(k, j) * (vx * s[j % 4] - vy * s[(j + 1) % 4]) for j in range(k + 1)]


def critical_wedge(hull, gamma=None, progress=None, max_evals: int = 80, max_levels: int = 500) -> WedgeCritical:
    """The exact mu* of the wedge reading for a polygon (docs/critical.md):
    bisection over the alpha-regions on which the robust chain's computation
    is constant, until the region with a plan and the region without one
    share their boundary; that boundary is theta + K alpha = 0."""
    from ..mechanics.bounds import mu_disk as _mu_disk
    from ..numbers import Real
    from ..numbers.real import to_ball, working_precision
    gamma = grasp_function(hull) if gamma is None else gamma
    md = _mu_disk(hull)
    prec = 160
    with working_precision(prec + 16):
        a_md = to_ball(md, prec).atan()
    lo = hi = None      # (mu, chain, flip ball, record)
    evals = 0
    mdq = md if isinstance(md, Fraction) else (md.to_fraction() if hasattr(md, "is_rational") and md.is_rational()
                                               else None)
    tie = slow = None
    while evals < max_evals:
        with working_precision(prec + 16):
            L = lo[2] if lo is not None else to_ball(0, prec)
            U = hi[2] if hi is not None else a_md
            if lo is None and hi is None:
                x, y = Fraction(0), _tan_bounds(a_md)[0] / 64
                mu = _simplest_between(y / 2, y)
            else:
                x = _tan_bounds(L)[1] if lo is not None else Fraction(0)
                y = _tan_bounds(U)[0]
                if not x < y:
                    raise ValueError("internal: empty window between regions")
                if tie is not None:      # the last pick was a breakpoint: move off it
                    x = tie
                if slow is not None and x < slow < y:   # a chain there was too long (just below mu*): go lower,
                    y = (x + slow) / 2                     # halving the distance each time
                mu = _simplest_between(x, y) if (y - x) * 1000 > y else _simplest_between((3 * x + y) / 4,
                                                                                         (x + 3 * y) / 4)
        tie = None
        evals += 1
        if progress is not None:
            progress(evals, float(mu))
        c = wedge_chain(hull, mu, robust=True, gamma=gamma, max_levels=max_levels)
        if c.undecided:
            slow = mu
            continue
        try:
            below, above, rb, ra = region(c, prec)
        except ValueError:
            tie = mu
            continue
        if c.plan:
            lo = (mu, c, above if above is not None else a_md, ra)
            if ra is None or not (above < a_md):
                return _finish_disk(hull, gamma, md, mdq, lo, evals)
        else:
            if rb is None:
                raise ValueError("no plan at small friction: mu* = 0 (not handled by the wedge chain)")
            hi = (mu, c, below, rb)
        if lo is not None and hi is not None and _same_flip(lo[3], lo[0], lo[2], hi[3], hi[0], hi[2]):
            break
    else:
        raise ValueError("mu* not isolated within the evaluation budget")
    rec = lo[3]
    K = rec.k
    theta = _theta(rec, lo[0])
    poly = _tan_polynomial(theta, K)
    with working_precision(prec + 16):
        tl, th = _tan_bounds(lo[2])
    root = Real.root(poly, tl - Fraction(1, 10 ** 40), th + Fraction(1, 10 ** 40))
    mu_star = root.to_fraction() if root.is_rational() else root
    gen = wedge_chain(hull, hi[0], robust=False, gamma=gamma)
    if gen.plan:
        raise ValueError("internal: the generous chain finds a plan above mu*")
    gb, _, grb, _ = region(gen, prec)
    if grb is None or not _same_flip(grb, hi[0], gb, rec, lo[0], lo[2]):
        raise ValueError("internal: the generous chain's region above mu* does not reach down to mu*")
    at = None
    if isinstance(mu_star, Fraction):
        at = (wedge_chain(hull, mu_star, robust=True, gamma=gamma).plan,
              wedge_chain(hull, mu_star, robust=False, gamma=gamma).plan)
    interval = root.isolating_interval()
    return WedgeCritical(mu_star, K, theta, poly, interval, lo[1], gen, hi[1], at, evals + 3, shape=rec.shape)


def _finish_disk(hull, gamma, md, mdq, lo, evals):
    """A plan up to mu_disk: mu* = mu_disk (above it F is the whole circle)."""
    above = wedge_chain(hull, mdq, robust=False, gamma=gamma) if mdq is not None else None
    return WedgeCritical(md, 0, _ZERO, [], (), lo[1], above, above, None, evals, kind="mu_disk")


def prove_no_plan(result, hull, mu):
    """A planner's undecided "no plan found" in the wedge reading, made a
    proof where the generous chain stalls (polygons with rational-direction
    breakpoints); any other result is returned unchanged.  Where the robust
    chain says a plan exists the result stays undecided (the planner's search
    missed it)."""
    from dataclasses import replace
    from .status import NO_PLAN_TEXT, NoPlanKind
    if result.feasible or result.proven:
        return result
    try:
        ch = wedge_chain(hull, Fraction(mu), robust=False)
    except NotPolygonal:
        return result
    if ch.plan or ch.undecided:
        return result
    return replace(result, reason=NO_PLAN_TEXT[NoPlanKind.WEDGE_CHAIN], proven=True,
                   algorithm=(result.algorithm + "; " if result.algorithm else "") + "wedge preimage chain")
