"""Algorithm A over squeezes and push-grasps: shortest mixed plans, *proven*
shortest, and the largest class margin among them (docs/push-grasp.md,
section 5; Goldberg 1993, "Orienting polygonal parts without sensors", who
plans push-grasps with the same interval argument; Rao & Goldberg 1994,
section 3, assumption 5).

Setting: a finite list of monotone step functions, each equivariant under
the common period T = 2 pi / copies (a squeeze map over the full turn, whose
own period pi is a symmetry, and a push function): every piece a
left-closed, right-open step ``[S_i, S_(i+1))`` holding its fixed point
``F_i``, adjacent fixed points distinct.  An action of kind K at angle phi is
``x -> phi + K(x - phi)``: a non-decreasing degree-one map of the line that
commutes with T, whichever kind.  Algorithm A's interval lemma uses nothing
else, so it holds for the mixed family with the widths

    W_1 = the widest step of any kind,
    W_(m+1) = the widest run i..j (fewer than N steps) of *any* kind whose
              image is shorter than W_m: F_j - F_i < W_m,

and a first action of kind A leaves the hull L_A of A's fixed points.  With
``m* = min {m : L_A < W_m for some kind A}`` the shortest plan has exactly
``1 + m*`` actions; if the widths stop growing below every L_A, no plan
exists.  The proof (docs/push-grasp.md, "Why the mixed Algorithm A is
optimal") covers every action, on class boundaries too.

:func:`mixed_margin_chain` is the same recursion with every image enlarged by
the class window E (class margin E/4), the mixed form of
:func:`~exactgrasp.planning.robust.margin_chain`; bisection on E gives the
plan of largest class margin among the shortest plans and a proven upper
bound.  Every comparison of two lifted differences is decided on certified
integer enclosures first and exactly
(:func:`~exactgrasp.numbers.orientation.measure_cmp`) when they overlap.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from fractions import Fraction

from ..mechanics.steps import RAMP
from ..numbers import Orientation
from ..numbers.orientation import measure_cmp
from ..numbers.real import pi_ball
from .intervals import Lift, angle_bounds
from .nice import nice_direction
from .robust import angle_of_deg

__all__ = ["mixed_applies", "MixedIntervalPlan", "mixed_interval_plan", "mixed_margin_chain",
           "chain_actions", "chain_certificate", "ChainCertificate", "best_mixed_plan"]

_ZERO = Orientation(1, 0)


def mixed_applies(maps, copies: int) -> str:
    """'' when the mixed interval argument applies to these step functions
    (``maps``: (kind, StepRampFunction) pairs), else the reason it does not
    (each condition checked exactly)."""
    for kind, g in maps:
        ps = g.pieces
        n = len(ps)
        name = getattr(kind, "value", str(kind))
        if any(p.kind == RAMP for p in ps):
            return f"the {name} map has ramps"
        if n == 1 and ps[0].full:
            continue
        if copies < 1 or n % copies:
            return f"the period does not divide the {name} map's pieces"
        if n > 1 and any(ps[i].fixed == ps[(i + 1) % n].fixed for i in range(n)):
            return f"two adjacent steps of the {name} map share a fixed point"
        if any(not (ps[i - 1].start < ps[i].start) for i in range(1, n)):
            return f"the {name} map's pieces are not in counter-clockwise order"
        if any(not p.contains(p.fixed) for p in ps):
            return f"a fixed point of the {name} map lies outside its step (the map is not monotone)"
    return ""


class _Map:
    """One kind's lifted starts and fixed points (certified enclosures)."""

    def __init__(self, kind, g, copies):
        self.kind, self.g = kind, g
        ps = g.pieces
        self.single = len(ps) == 1 and ps[0].full
        self.n = len(ps)
        self.N = 1 if self.single else self.n // copies
        if not self.single:
            import numpy as np
            from .intervals import ENCLOSURE_BITS
            self.lift = Lift(g)
            self.SL, self.FL = self.lift.SL, self.lift.FL
            sc = float(2 ** ENCLOSURE_BITS)
            # float64 radians of the lifted values (enclosure midpoints, error below 1e-14): a filter only
            self.S = np.array([(lo + hi) / 2 / sc for lo, hi in self.SL], dtype=float)
            self.F = np.array([(lo + hi) / 2 / sc for lo, hi in self.FL], dtype=float)

    def st(self, i):
        return self.lift.start(i)

    def fx(self, i):
        return self.lift.fixed(i)


def _cmp(x, y, u, v, exact):
    """Compare x - y with u - v for lifted enclosures ((lo, hi) pairs); the
    exact comparison (``exact()``: -1/0/1) only when the enclosures overlap."""
    llo, lhi = x[0] + v[0], x[1] + v[1]
    rlo, rhi = u[0] + y[0], u[1] + y[1]
    if lhi < rlo:
        return -1
    if llo > rhi:
        return 1
    return exact()


class _Family:
    """The maps of one plan problem and the exact predicates on their lifts."""

    def __init__(self, maps, copies):
        self.maps = [_Map(k, g, copies) for k, g in maps]
        self.copies = copies
        self._hull = {}

    def width_cmp(self, w1, w2):
        """Compare two half-open widths (b, a, e): S_e - S_a of map b."""
        b1, a1, e1 = w1
        b2, a2, e2 = w2
        m1, m2 = self.maps[b1], self.maps[b2]
        return _cmp(m1.SL[e1], m1.SL[a1], m2.SL[e2], m2.SL[a2],
                    lambda: measure_cmp(m1.st(a1), m1.st(e1), m2.st(a2), m2.st(e2)))

    def image_cmp(self, b, j, i, w, E=None, eb=None):
        """Compare F_j - F_i (+ E) of map b with the width w."""
        m = self.maps[b]
        c, a, e = w
        mw = self.maps[c]
        x = m.FL[j] if E is None else (m.FL[j][0] + eb[0], m.FL[j][1] + eb[1])
        if E is None and j == i:
            return -1
        return _cmp(x, m.FL[i], mw.SL[e], mw.SL[a],
                    lambda: measure_cmp(m.fx(i), m.fx(j) if E is None else m.fx(j) + E, mw.st(a), mw.st(e)))

    def hull(self, b):
        """(i, L) with the hull of map b's fixed points the run i..i+N-1."""
        if b in self._hull:
            return self._hull[b]
        m = self.maps[b]
        N = m.N
        hi0 = 0
        for i in range(1, N):
            if _cmp(m.FL[i + N - 1], m.FL[i], m.FL[hi0 + N - 1], m.FL[hi0],
                    lambda: measure_cmp(m.fx(i), m.fx(i + N - 1), m.fx(hi0), m.fx(hi0 + N - 1))) < 0:
                hi0 = i
        self._hull[b] = hi0
        return hi0

    def hull_fits(self, b, w, E=None, eb=None) -> bool:
        """The first-action hull of map b fits the width w (< W; with E: + E <= W)."""
        m = self.maps[b]
        if m.single:
            return True
        hi0 = self.hull(b)
        c = self.image_cmp(b, hi0 + m.N - 1, hi0, w, E, eb)
        return c < 0 if E is None else c <= 0

    def widest_step(self):
        best = None
        for b, m in enumerate(self.maps):
            if m.single:
                continue
            for i in range(m.N):
                w = (b, i, i + 1)
                if best is None or self.width_cmp(best, w) < 0:
                    best = w
        return best

    #: float comparisons closer than this (radians) are settled by the exact predicates
    TOL = 1e-9

    def level(self, w, E=None, eb=None):
        """The widest run of any kind whose image is below w (E: whose image
        plus E is at most w), or None: per map one vectorised binary search on
        the float lift, every comparison closer than ``TOL`` decided by the
        exact predicate instead, so the answer is :meth:`level_exact`'s."""
        import numpy as np
        tol = self.TOL
        c, a, e = w
        mw = self.maps[c]
        X = mw.S[e] - mw.S[a]
        Ef = 0.0 if E is None else (eb[0] + eb[1]) / 2 / float(2 ** 64)
        best = None
        for b, m in enumerate(self.maps):
            if m.single:
                continue
            N, F, S = m.N, m.F, m.S

            def ok(j, i):
                cc = self.image_cmp(b, j, i, w, E, eb)
                return cc < 0 if E is None else cc <= 0
            i = np.arange(N)
            target = F[i] + X - Ef
            j = np.searchsorted(F, target, side="left" if E is None else "right") - 1
            j = np.minimum(j, i + N - 2)
            unsure = np.abs(F[np.clip(j, 0, len(F) - 1)] - target) < tol
            nxt = np.clip(j + 1, 0, len(F) - 1)
            unsure |= (j + 1 <= i + N - 2) & (np.abs(F[nxt] - target) < tol)
            jj = j.tolist()
            for t in np.nonzero(unsure)[0].tolist():
                lo, hi = t - 1, t + N - 2           # the last j in [t, t + N - 2] with ok(j, t); t - 1: none
                while hi > lo:
                    mid = (lo + hi + 1) // 2
                    if ok(mid, t):
                        lo = mid
                    else:
                        hi = mid - 1
                jj[t] = lo
            j = np.array(jj)
            valid = j >= i
            if not valid.any():
                continue
            Wd = np.where(valid, S[np.clip(j + 1, 0, len(S) - 1)] - S[i], -np.inf)
            top = Wd.max()
            for t in np.nonzero(Wd >= top - tol)[0].tolist():
                cand = (b, t, int(j[t]) + 1)
                if best is None or self.width_cmp(best, cand) < 0:
                    best = cand
        return best

    def level_exact(self, w, E=None, eb=None):
        """:meth:`level` by a two-pointer sweep per map on the exact
        predicates alone (the reference the tests compare with)."""
        best = None
        for b, m in enumerate(self.maps):
            if m.single:
                continue
            N = m.N

            def ok(j, i):
                c = self.image_cmp(b, j, i, w, E, eb)
                return c < 0 if E is None else c <= 0
            j = 0
            for i in range(N):
                if j < i:
                    j = i
                if not ok(i, i):
                    continue
                while j + 1 <= i + N - 2 and ok(j + 1, i):
                    j += 1
                cand = (b, i, j + 1)
                if best is None or self.width_cmp(best, cand) < 0:
                    best = cand
        return best


@dataclass
class MixedIntervalPlan:
    """The mixed Algorithm A's result: ``actions``/``kinds`` (None when no
    plan exists), ``lower_bound`` (the proven minimum number of actions,
    equal to the plan's length), ``widths`` ((map, a, e) runs realising W_1,
    W_2, ...), ``first`` (the index of the first action's map), ``stalled``
    (no plan exists: proven), ``runs``: the run used by each action after the
    first (its class window is (hi - S_e, lo - S_a])."""

    actions: list | None
    kinds: list | None
    lower_bound: int | None
    widths: list = field(default_factory=list)
    first: int | None = None
    stalled: bool = False
    runs: list = field(default_factory=list)


def mixed_interval_plan(maps, copies: int, progress=None) -> MixedIntervalPlan:
    """The mixed Algorithm A on step functions for which :func:`mixed_applies`
    is '' (``maps``: (kind, StepRampFunction) pairs)."""
    fam = _Family(maps, copies)
    for b, m in enumerate(fam.maps):
        if m.N == 1:
            return MixedIntervalPlan([_ZERO], [m.kind], 1, [], b)
    widths = [fam.widest_step()]
    while True:
        w = widths[-1]
        first = next((b for b in range(len(fam.maps)) if fam.hull_fits(b, w)), None)
        if first is not None:
            break
        nxt = fam.level(w)
        if nxt is None or fam.width_cmp(w, nxt) >= 0:
            return MixedIntervalPlan(None, None, None, widths, stalled=True)
        widths.append(nxt)
        if progress is not None:
            progress(len(widths), len(widths))
    runs = widths[::-1]
    acts, kinds = chain_actions(fam, first, runs, centre=False)
    return MixedIntervalPlan(acts, kinds, len(widths) + 1, widths, first, False, runs)


def chain_actions(fam, first, runs, centre=True):
    """A plan through the chain: the first action of map ``first`` at 0, then
    for each run (b, a, e) an action in its window (hi - S_e, lo - S_a] of
    the virtual hull [lo, hi] (the run's end fixed points, moved by the
    previous action): its centre (a simple rational direction within 0.05 % of
    the window of the exact centre) or the simplest direction inside."""
    m0 = fam.maps[first]
    acts, kinds = [_ZERO], [m0.kind]
    if m0.single:
        return acts, kinds
    hi0 = fam.hull(first)
    lo, hi = m0.fx(hi0), m0.fx(hi0 + m0.N - 1)
    for b, a, e in runs:
        m = fam.maps[b]
        c_lo, c_hi = hi - m.st(e), lo - m.st(a)
        phi = _centre(c_lo, c_hi) if centre else None
        if phi is None:
            phi = nice_direction(c_lo, c_hi) if not c_lo == c_hi else c_hi
        acts.append(phi)
        kinds.append(m.kind)
        lo, hi = m.fx(a) + phi, m.fx(e - 1) + phi
    return acts, kinds


def _centre(c_lo: Orientation, c_hi: Orientation):
    """A rational direction within 0.05 % of the window of the centre of the ccw
    arc (c_lo, c_hi), inside it (checked exactly); None if the arc is too thin
    for floats."""
    from ..numbers.orientation import ccw_between
    a = float(c_lo.angle_ball(128).mid())
    w = float(_ccw(c_lo.angle_ball(128), c_hi.angle_ball(128)).mid())
    if not w > 1e-9:
        return None
    mid, band = a + w / 2, w / 2000

    def o(t):
        return Orientation(Fraction(math.cos(t)).limit_denominator(10 ** 12),
                           Fraction(math.sin(t)).limit_denominator(10 ** 12))
    phi = nice_direction(o(mid - band), o(mid + band))
    return phi if ccw_between(c_lo, phi, c_hi) and not phi == c_lo else None


def _ccw(a_ball, b_ball):
    """(b - a) reduced into [0, 2 pi) as a ball; a ball that straddles 2 pi
    (the true value may be just above 0) is returned straddling 0, so that
    its lower end never overstates a small measure."""
    two_pi = 2 * pi_ball()
    v = b_ball - a_ball
    k = math.floor(float(v.mid()) / float(two_pi.mid()))
    v = v - k * two_pi
    if v.upper() >= two_pi.lower():
        v = v - two_pi
    return v


# ------------------------------------------------------------- margins

def mixed_margin_chain(fam: _Family, k: int, E: Orientation):
    """Is there a k-action plan whose class windows all have width >= E
    (class margin >= E/4)?  Levels X_1 = the widest step of any kind,
    X_(m+1) = the widest run of any kind whose image plus E fits in X_m;
    feasible iff some first kind's hull plus E fits in X_(k-1).  Returns
    (first, runs) or None."""
    if k < 2:
        return None
    eb = angle_bounds(E)
    levels = [fam.widest_step()]
    if levels[0] is None:
        return None
    for _ in range(k - 2):
        nxt = fam.level(levels[-1], E, eb)
        if nxt is None:
            return None
        levels.append(nxt)
    w = levels[-1]
    first = next((b for b in range(len(fam.maps)) if fam.hull_fits(b, w, E, eb)), None)
    if first is None:
        return None
    return first, levels[::-1]


@dataclass(frozen=True)
class ChainCertificate:
    """The class margin of a chain plan: ``lower_deg`` (an exact rational
    number of degrees, a certified lower bound of half the least slack),
    ``per_action_deg`` (floats; the first action None)."""

    lower_deg: Fraction
    per_action_deg: tuple


def chain_certificate(fam: _Family, first, runs, actions, prec: int = 128) -> ChainCertificate:
    """The virtual-class certificate (docs/planning.md, "Margins"; its lemma
    needs only monotone equivariant maps, so it holds for mixed plans) on the
    classes of the chain: at action i >= 2 the virtual hull [lo, hi] (the end
    fixed points of the previous run, moved by the previous action) seen
    from a_i must lie in the run [S_a, S_e) of its class; the slacks are
    ``S_a -> lo - a_i`` and ``hi - a_i -> S_e`` (exact orientations, measured
    on 128-bit balls, lower ends), the bound half the least, rounded down to
    10^-6 degrees.  The last run is one step: the virtual hull collapses."""
    m0 = fam.maps[first]
    hi0 = fam.hull(first)
    lo, hi = m0.fx(hi0), m0.fx(hi0 + m0.N - 1)
    per = [None]
    best = None
    for (b, a, e), phi in zip(runs, actions[1:]):
        m = fam.maps[b]
        sa, se = m.st(a).angle_ball(prec), m.st(e).angle_ball(prec)
        s1 = _ccw(sa, (lo - phi).angle_ball(prec))
        s2 = _ccw((hi - phi).angle_ball(prec), se)
        h = _ccw(lo.angle_ball(prec), hi.angle_ball(prec)) if not lo == hi else None
        # s1 + h + s2 = W (mod 2 pi) holds exactly; the hull lies in the run in
        # order iff it holds without a wrap (the two cases are 2 pi apart)
        tot = s1 + s2 + (h if h is not None else 0) - _ccw(sa, se)
        d = min(float(s1.lower()), float(s2.lower())) if abs(float(tot.mid())) < 1 else 0.0
        eps = max(0.0, d) / 2
        per.append(math.degrees(eps))
        best = eps if best is None else min(best, eps)
        lo, hi = m.fx(a) + phi, m.fx(e - 1) + phi
    if best is None:
        return ChainCertificate(Fraction(0), tuple(per))
    deg = math.degrees(best)
    q = Fraction(math.floor(deg * 1e6 * (1 - 1e-9)), 10 ** 6)
    return ChainCertificate(max(q, Fraction(0)), tuple(per))


@dataclass
class BestMixedPlan:
    """The plan of (nearly) largest class margin among the k-action plans:
    ``actions``/``kinds`` (centred in their windows), its certificate, and
    ``upper_deg``: proven, no k-action plan has a class margin of
    ``upper_deg`` or more (E_hi/4 for the exact E_hi the bisection refuted;
    a float rounded up)."""

    actions: list
    kinds: list
    certificate: ChainCertificate
    upper_deg: float | None
    first: int
    runs: list


def best_mixed_plan(maps, copies: int, k: int, rel: float = 1e-5, iters: int = 40) -> BestMixedPlan | None:
    """Bisection on the class window E (each E an exact rational direction,
    decided exactly by :func:`mixed_margin_chain`); None when no chain was
    found (k < 2, or every E tried too wide)."""
    if k < 2:
        return None
    fam = _Family(maps, copies)
    w1 = fam.widest_step()
    if w1 is None:
        return None
    mw = fam.maps[w1[0]]
    # no class window is wider than the widest step (the last action puts a hull in one step)
    w1_deg = float((_ccw(mw.st(w1[1]).angle_ball(128), mw.st(w1[2]).angle_ball(128)) * 180 / pi_ball()).upper())
    lo_deg = 0.0
    hi_deg = w1_deg * (1 + 1e-9)
    hi_E = None
    best = None
    for _ in range(iters):
        if lo_deg > 0 and hi_deg / lo_deg < 1 + rel:
            break
        mid = (lo_deg + hi_deg) / 2 if (lo_deg > 0 and hi_deg / lo_deg < 8) else \
            math.sqrt(max(lo_deg, hi_deg * 1e-9) * hi_deg)
        E = angle_of_deg(mid)
        ch = mixed_margin_chain(fam, k, E)
        Ed = E.degrees()
        if ch is not None:
            best = ch
            lo_deg = max(lo_deg, Ed)
        else:
            if hi_E is None or Ed < hi_deg:
                hi_deg, hi_E = Ed, E
    if best is None:
        return None
    first, runs = best
    acts, kinds = chain_actions(fam, first, runs, centre=True)
    cert = chain_certificate(fam, first, runs, acts)
    if hi_E is not None:
        up = float((_ccw(_ZERO.angle_ball(128), hi_E.angle_ball(128)) * 45 / pi_ball()).upper())  # E/4 in degrees
    else:
        up = hi_deg / 4
    upper = math.nextafter(up, math.inf)
    return BestMixedPlan(acts, kinds, cert, upper, first, runs)


# ------------------------------------- step-ramp maps and bracketed maxima (A')

class _Table:
    """One kind's pieces as certified integer enclosures of the lifted
    angles (2^64 rad): ``S[i]`` for every start, ``F[i]`` for the steps'
    fixed points (lifted into their own piece), ``ramp[i]``; ``n`` pieces over
    the full turn, ``N`` per period, ``L1`` a lower bound of the hull of the
    image of the circle."""

    def __init__(self, sb, fb, ramp, copies, L1):
        from .intervals import two_pi_bounds
        tp = two_pi_bounds()
        n = len(sb)
        S, c = [], 0
        for k, b in enumerate(sb):
            if k and b[1] < sb[k - 1][0]:
                c += 1
            elif k and not b[0] > sb[k - 1][1]:
                raise ValueError("overlapping start enclosures")
            S.append((b[0] + c * tp[0], b[1] + c * tp[1]))
        if c > 1:
            raise ValueError("the starts wrap more than once")
        F = {}
        for k, f in fb.items():
            # the lift of F_k in [S_k, S_k + 2 pi): F_k lies in its own piece, shorter than a turn
            q = 0
            while f[1] + q * tp[1] < S[k][0] - 2 ** 24:
                q += 1
            F[k] = (f[0] + q * tp[0], f[1] + q * tp[1])
        self.n, self.N, self.tp, self.ramp, self.L1 = n, n // copies, tp, ramp, L1
        self._S, self._F = S, F

    def start_at(self, i):
        q, k = divmod(i, self.n)
        b = self._S[k]
        return b[0] + q * self.tp[0], b[1] + q * self.tp[1]

    def fixed_at(self, i):
        q, k = divmod(i, self.n)
        b = self._F[k]
        return b[0] + q * self.tp[0], b[1] + q * self.tp[1]

    def is_ramp(self, i):
        return self.ramp[i % self.n]


def _ball_int_bounds(ball):
    from .intervals import ball_bounds
    from ..numbers.real import working_precision
    with working_precision(160, exactly=True):
        two_pi = 2 * pi_ball()
        if float(ball.mid()) < 0:
            ball = ball + two_pi
        return ball_bounds(ball)


def squeeze_table(amap, copies: int):
    """The squeeze map's table (exact breakpoints; ramps allowed), or None."""
    from .search import hulls_of
    g = amap.g
    ps = g.pieces
    if any(p.full for p in ps) or len(ps) % copies:
        return None
    if any(p.kind != RAMP and not p.contains(p.fixed) for p in ps):
        return None
    sb = [angle_bounds(p.start) for p in ps]
    fb = {k: angle_bounds(p.fixed) for k, p in enumerate(ps) if p.kind != RAMP}
    T = Orientation(1, 0) if copies == 1 else None
    if T is None:
        return None
    L1 = _hull_lo(hulls_of(amap.image_full(), T, 1))
    try:
        return _Table(sb, fb, [p.kind == RAMP for p in ps], copies, L1)
    except ValueError:
        return None


def push_table(pf, copies: int, prec: int = 128):
    """The push function's table: maxima from certified balls (exact or
    bracketed), minima exact; None if its enclosures overlap."""
    if len(pf.maxima) < 2 or len(pf.maxima) % copies:
        return None
    sb = [_ball_int_bounds(m.angle_ball(prec)) for m in pf.maxima]
    fx = pf.fixed_points()
    fb = {k: angle_bounds(o) for k, o in enumerate(fx)}
    try:
        t = _Table(sb, fb, [False] * len(sb), copies, 0)
    except ValueError:
        return None
    N = t.N
    t.L1 = min(t.fixed_at(i + N - 1)[0] - t.fixed_at(i)[1] for i in range(N))
    return t


def _hull_lo(hs):
    from .intervals import hulls_length_lo
    return hulls_length_lo(hs)


def mixed_ramp_lower_bound(tables, max_levels: int = 200):
    """A proven lower bound on the length of every mixed plan when some map
    has ramps or bracketed breakpoints (Algorithm A' of docs/planning.md over
    several kinds): each width ``W_(m+1)`` is over-estimated on the upper
    ends of certified enclosures as the widest preimage of an arc of width
    ``W_m`` under any kind's pieces (runs whose first and last pieces may be
    partial ramps), which only weakens the bound.  Every plan has at least
    ``1 + min {m : min_K L_K <= W_m}`` actions.  Returns (k, reason)."""
    tables = [t for t in tables if t is not None]
    if not tables or any(t.L1 is None for t in tables):
        return None, "no table"
    L1 = min(t.L1 for t in tables)
    if L1 <= 0:
        return 1, ""
    Whi = None
    for t in tables:
        for i in range(t.n):
            if not t.is_ramp(i):
                w = t.start_at(i + 1)[1] - t.start_at(i)[0]
                Whi = w if Whi is None else max(Whi, w)
    if Whi is None:
        return None, "no step"
    m = 1
    for _ in range(max_levels):
        if L1 <= Whi:
            return m + 1, ""
        best = Whi
        for t in tables:
            N = t.N
            for i in range(t.n):
                for j in range(i, i + N):
                    ri, rj = t.is_ramp(i), t.is_ramp(j)
                    if not ri and not rj:
                        if not t.fixed_at(j)[0] - t.fixed_at(i)[1] < Whi:
                            continue
                        w = t.start_at(j + 1)[1] - t.start_at(i)[0]
                    elif ri and not rj:
                        x = max(t.start_at(i)[0], t.fixed_at(j)[0] - Whi)
                        if not x < t.start_at(i + 1)[1]:
                            continue
                        w = t.start_at(j + 1)[1] - x
                    elif not ri and rj:
                        if j == i or not t.fixed_at(i)[1] + Whi > t.start_at(j)[0]:
                            continue
                        w = min(t.start_at(j + 1)[1], t.fixed_at(i)[1] + Whi) - t.start_at(i)[0]
                    else:
                        w = Whi
                    if j == i + N - 1:
                        return m + 2, ""          # a whole period may fit at the next level
                    best = max(best, w)
        if best <= Whi:
            return None, "the over-estimated widths stall"
        Whi = best
        m += 1
    return None, "no bound within the level budget"
