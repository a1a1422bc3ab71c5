"""Algorithm A with its interval lower bound: shortest plans for monotone
step functions, *proven* shortest (paper, section 3.2; Goldberg 1993,
"Orienting polygonal parts without sensors"; Chen and Ierardi;
docs/planning.md, "Why Algorithm A is optimal").

Setting: a monotone step function s (every piece a left-closed, right-open
step ``[S_i, S_{i+1})`` with fixed point ``F_i``; polygons at zero
friction), equivariant under its period T, N steps per period, adjacent
fixed points distinct.  On the lift to the line the fixed points increase
strictly and ``F_{i+N} = F_i + T``.

Widths: ``W_0 = 0+`` and ``W_{m+1}`` is the largest width ``S_{j+1} - S_i``
of a run of consecutive steps ``i..j`` (fewer than N) whose image is shorter
than ``W_m``: ``F_j - F_i < W_m`` (``F_j = F_i`` for ``W_0``).  A state fits
in a half-open arc of width ``W_m`` exactly when it can be oriented by m
squeezes (the lemma of docs/planning.md), so with ``L_1`` the length of the
hull of the fixed points (the state after any first squeeze), the shortest
plan has exactly ``1 + min{m : L_1 < W_m}`` squeezes: the plan below meets
the lower bound.  If the widths stall (``W_{m+1} = W_m``) below ``L_1``, no
plan exists, and that is proven too.

Every comparison ``F_j - F_i < S_b - S_a`` is decided first on certified
integer enclosures of the angles (arb balls scaled by 2^64 and rounded
outwards, so interval sums are exact integer arithmetic), and only when the
enclosures overlap exactly, as a comparison of ccw measures
(:func:`~exactgrasp.numbers.orientation.measure_cmp`: balls, then an equality
of angle *sums*); no difference of algebraic angles is built to compare.
A two-pointer sweep finds each level in O(N) comparisons, so the whole
search is O(N k) for a plan of k squeezes (O(n^2), below the paper's
O(n^2 log n)).
"""
from __future__ import annotations

from dataclasses import dataclass

from ..mechanics.steps import RAMP
from ..numbers import Orientation
from ..numbers.orientation import measure_cmp
from ..numbers.real import atan2_ball, pi_ball, working_precision
from .nice import nice_direction

__all__ = ["IntervalPlan", "interval_plan", "applies", "ramp_lower_bound"]

ENCLOSURE_BITS = 64
_ZERO = Orientation(1, 0)


def ball_bounds(b):
    """Integer bounds (lo, hi) with lo <= 2^P * b <= hi for an arb ball b."""
    s = b * (2 ** ENCLOSURE_BITS)
    m, e = s.lower().man_exp()
    lo = int(m) << int(e) if e >= 0 else int(m) >> int(-e)
    m, e = s.upper().man_exp()
    hi = int(m) << int(e) if e >= 0 else -((-int(m)) >> int(-e))
    return lo, hi


def angle_bounds(o: Orientation):
    """Certified integer bounds of 2^P times the angle of o in [0, 2 pi)."""
    with working_precision(ENCLOSURE_BITS + 64, exactly=True):
        if o.is_rational():
            b = atan2_ball(o.y, o.x)
        else:
            b = o.angle_ball(ENCLOSURE_BITS + 32)
        h = o.half()
        pi = pi_ball()
        if (h == 0 and b.mid() < -1) or (h == 1 and b.mid() < 1.5):
            b = b + 2 * pi
        lo, hi = ball_bounds(b)
    # the representative lies in its half: clamp (keeps the bounds certified)
    return lo, hi


def two_pi_bounds():
    with working_precision(ENCLOSURE_BITS + 64, exactly=True):
        return ball_bounds(2 * pi_ball())


def applies(amap) -> str:
    """'' when the interval certificate applies to this planner map, else the
    reason it does not (checked exactly)."""
    if not amap.deterministic:
        return "the map is not deterministic"
    g = amap.g
    if any(p.kind == RAMP for p in g.pieces):
        return "the map has ramps (Algorithm A' setting)"
    if not amap.monotone:
        return "the map is not monotone"
    if amap.period is None or amap.copies < 1:
        return "the map has no period"
    ps = g.pieces
    n = len(ps)
    if n % amap.copies:
        return "the period does not divide the pieces"
    if n > 1 and any(ps[i].fixed == ps[(i + 1) % n].fixed for i in range(n)):
        return "two adjacent steps share a fixed point"
    return ""


@dataclass
class IntervalPlan:
    """The result of Algorithm A with its certificate.

    ``actions``: the plan (world-frame gripper angles, exact; None when no plan
    exists); ``lower_bound``: the proven minimum number of squeezes (equal to
    the plan's length; None when none exists); ``widths``: the runs
    ``(i, j)`` realising ``W_1, W_2, ...`` (steps i..j-1); ``widths_deg``: their
    widths for display; ``hulls``: the hull (lo, hi) after each squeeze;
    ``classes``: for each squeeze after the first the open arc of actions that
    work as well (the class the action was chosen in)."""

    actions: list | None
    lower_bound: int | None
    widths: list
    widths_deg: list
    hull_deg: float
    hulls: list
    classes: list
    stalled: bool = False


class Lift:
    """Lifted starts and fixed points with certified integer enclosures."""

    def __init__(self, g):
        ps = g.pieces
        self.n = n = len(ps)
        self.s = [p.start for p in ps]
        self.f = [p.fixed for p in ps]
        tp = two_pi_bounds()
        self.tp = tp
        sb = [angle_bounds(o) for o in self.s]
        fb = [angle_bounds(o) for o in self.f]
        # wraps of the fixed points: one descent going round (monotone)
        c = 0
        for i in range(1, n):
            if self.f[i] < self.f[i - 1]:
                c += 1
            if c:
                fb[i] = (fb[i][0] + c * tp[0], fb[i][1] + c * tp[1])
        self.sb, self.fb = sb, fb
        # lifted enclosures over two turns (every index a search uses is below 2n)
        self.SL = [(lo + q * tp[0], hi + q * tp[1]) for q in range(3) for lo, hi in sb]
        self.FL = [(lo + q * tp[0], hi + q * tp[1]) for q in range(3) for lo, hi in fb]

    def start(self, i):
        return self.s[i % self.n]

    def fixed(self, i):
        return self.f[i % self.n]


_LIFTS = {}


def lift_of(g) -> Lift:
    """The :class:`Lift` of a step function, built once per function (Algorithm A and the
    margin-optimal class search of :mod:`~exactgrasp.planning.robust` share it)."""
    hit = _LIFTS.get(id(g))
    if hit is None or hit[0] is not g:
        if len(_LIFTS) > 16:
            _LIFTS.clear()
        hit = _LIFTS[id(g)] = (g, Lift(g))
    return hit[1]


def lt_differences(x, y, u, v, exact):
    """x - y < u - v for lifted enclosures (x, y, u, v: (lo, hi) pairs),
    i.e. x + v < u + y; ``exact()`` decides (-1/0/1 for x - y vs u - v) when
    the enclosures overlap."""
    llo, lhi = x[0] + v[0], x[1] + v[1]
    rlo, rhi = u[0] + y[0], u[1] + y[1]
    if lhi < rlo:
        return True
    if llo > rhi:
        return False
    return exact() < 0


def interval_plan(amap, progress=None) -> IntervalPlan:
    """Algorithm A and its lower bound on a map for which :func:`applies` is ''.

    Returns an :class:`IntervalPlan`; ``actions`` None with ``stalled`` True
    when the widths stop growing below the hull: no plan exists (proven)."""
    g = amap.g
    k = amap.copies
    lift = lift_of(g)
    n = lift.n
    N = n // k
    SL, FL, st, fx = lift.SL, lift.FL, lift.start, lift.fixed

    def img_lt_width(j, i, a, e):
        """F_j - F_i < S_e - S_a (lifted indices), i.e. F_j + S_a < S_e + F_i."""
        x, y, u, v = FL[j], FL[i], SL[e], SL[a]
        if x[1] + v[1] < u[0] + y[0]:
            return True
        if x[0] + v[0] > u[1] + y[1]:
            return False
        return measure_cmp(fx(i), fx(j), st(a), st(e)) < 0

    def width_lt(a, e, c, d):
        """S_e - S_a < S_d - S_c."""
        return lt_differences(SL[e], SL[a], SL[d], SL[c], lambda: measure_cmp(st(a), st(e), st(c), st(d)))

    def img_lt_img(j, i, b, a):
        return lt_differences(FL[j], FL[i], FL[b], FL[a], lambda: measure_cmp(fx(i), fx(j), fx(a), fx(b)))

    # the hull of the fixed points (any first squeeze): the shortest run of N of them
    hi0 = 0
    for i in range(1, N):
        if img_lt_img(i + N - 1, i, hi0 + N - 1, hi0):
            hi0 = i
    widths = []

    def fits(a, e):
        """The hull of the fixed points fits in the half-open width S_e - S_a."""
        return img_lt_width(hi0 + N - 1, hi0, a, e)

    if N == 1:
        m = 0
    else:
        # W_1: the widest step
        best = 0
        for i in range(1, N):
            if width_lt(best, best + 1, i, i + 1):
                best = i
        widths.append((best, best + 1))
        m = 1
        while not fits(*widths[-1]):
            a, e = widths[-1]
            bi, be = None, None
            j = 0
            for i in range(N):
                if j < i:
                    j = i
                while j + 1 <= i + N - 2 and img_lt_width(j + 1, i, a, e):
                    j += 1
                if bi is None or width_lt(bi, be, i, j + 1):
                    bi, be = i, j + 1
            if not width_lt(a, e, bi, be):
                return IntervalPlan(None, None, widths, _deg(lift, widths), _hull_deg(lift, hi0, N), [], [],
                                    stalled=True)
            widths.append((bi, be))
            m += 1
            if progress is not None:
                progress(m, m)
    # forward: the plan that meets the bound
    lo, hi = fx(hi0), fx(hi0 + N - 1)
    actions, hulls, classes = [_ZERO], [(lo, hi)], []
    for level in range(m, 0, -1):
        a, e = widths[level - 1]
        c_lo, c_hi = hi - st(e), lo - st(a)       # phi in (hi - S_e, lo - S_a]
        phi = nice_direction(c_lo, c_hi)
        lo = g.piece_at(lo - phi).fixed + phi
        hi = g.piece_at(hi - phi).fixed + phi
        actions.append(phi)
        hulls.append((lo, hi))
        classes.append((c_lo, c_hi))
    return IntervalPlan(actions, m + 1, widths, _deg(lift, widths), _hull_deg(lift, hi0, N), hulls, classes)


def _deg(lift, widths):
    from ..numbers.orientation import display_measure_degrees
    return [display_measure_degrees(lift.start(a), lift.start(e)) for a, e in widths]


def _hull_deg(lift, i, N):
    from ..numbers.orientation import display_measure_degrees
    if N == 1:
        return 0.0
    return display_measure_degrees(lift.fixed(i), lift.fixed(i + N - 1))


# ------------------------------------------------- step-ramp functions (A')

class RampLift:
    """Lifted piece starts and fixed points of a monotone step-ramp map with
    certified integer enclosures, anchored at a ramp so that a ramp's values
    are its own points (the value lift): :func:`ramp_lower_bound` and the
    margin bound of :mod:`~exactgrasp.planning.marginbound` use it.  Raises
    ValueError when the values do not lift consistently."""

    def __init__(self, amap):
        g = amap.g
        ps = g.pieces
        self.n = n = len(ps)
        self.N = n // amap.copies
        self.ps = ps
        self.tp = two_pi_bounds()
        self.sb = [angle_bounds(p.start) for p in ps]
        self.r = r = next(k for k, p in enumerate(ps) if p.kind == RAMP)
        fmult = {}
        prev_o = ps[(r + 1) % n].start
        prev_m = (r + 1) // n
        for k in range(r + 1, r + n):
            p = ps[k % n]
            if p.kind == RAMP:
                m = prev_m + (1 if p.start < prev_o else 0)
                if m != k // n:
                    raise ValueError("the value lift of a ramp does not match its domain")
                prev_o, prev_m = ps[(k + 1) % n].start, (k + 1) // n
            else:
                m = prev_m + (1 if p.fixed < prev_o else 0)
                fmult[k % n] = m - k // n
                prev_o, prev_m = p.fixed, m
        if prev_m + (1 if ps[r].start < prev_o else 0) != 1:
            raise ValueError("the map does not wrap exactly once")
        self.fmult = fmult
        self.fb = {k: angle_bounds(ps[k].fixed) for k in fmult}

    def s(self, i):
        q, k = divmod(i, self.n)
        lo, hi = self.sb[k]
        return lo + q * self.tp[0], hi + q * self.tp[1]

    def f(self, i):
        q, k = divmod(i, self.n)
        c = q + self.fmult[k]
        lo, hi = self.fb[k]
        return lo + c * self.tp[0], hi + c * self.tp[1]

    def ramp(self, i):
        return self.ps[i % self.n].kind == RAMP



def ramp_lower_bound(amap):
    """A proven lower bound on the length of every plan for a monotone
    step-ramp map with at least one ramp (Algorithm A' setting), or (None,
    reason).  The "only if" half of the lemma (docs/planning.md): a state
    oriented by m squeezes lies in a half-open arc of width at most ``W_m``,
    where ``W_{m+1}`` bounds the preimage widths of arcs of width ``W_m``
    (runs of pieces, the first and last possibly partial ramps).  Each
    ``W_m`` is over-estimated on certified integer enclosures, which only
    weakens the bound, so the bound is sound without exact tie-breaking.
    Returns ``(k, widths_hi)``: every plan has at least k squeezes."""
    if not amap.deterministic or not amap.monotone or amap.period is None or amap.copies < 1:
        return None, "the map is not a monotone deterministic map with a period"
    g = amap.g
    ps = g.pieces
    n = len(ps)
    if not any(p.kind == RAMP for p in ps):
        return None, "no ramp (use interval_plan)"
    if any(p.full for p in ps):
        return None, "a single full ramp"
    if n % amap.copies:
        return None, "the period does not divide the pieces"
    N = n // amap.copies
    try:
        lift = RampLift(amap)
    except ValueError as e:
        return None, str(e)
    r = lift.r
    start_lim, fixed_lim = lift.s, lift.f

    def kind(i):
        return ps[i % n].kind

    # the hull of the image of the whole circle (exact), enclosed
    L1lo = hull_length_lo(amap, amap.image_full())
    if L1lo is None:
        return None, "empty image"
    if L1lo <= 0:
        return 1, []
    Whi = max(start_lim(i + 1)[1] - start_lim(i)[0] for i in range(n) if kind(i) != RAMP)
    widths = [Whi]
    m = 1
    for _ in range(4 * n + 8):
        if L1lo <= Whi:
            return m + 1, widths
        best = Whi
        for i in range(r, r + n):
            for j in range(i, i + N):
                ki, kj = kind(i), kind(j)
                if ki != RAMP and kj != RAMP:
                    if not fixed_lim(j)[0] - fixed_lim(i)[1] < Whi:
                        continue
                    w = start_lim(j + 1)[1] - start_lim(i)[0]
                elif ki == RAMP and kj != RAMP:
                    x = max(start_lim(i)[0], fixed_lim(j)[0] - Whi)
                    if not x < start_lim(i + 1)[1]:
                        continue
                    w = start_lim(j + 1)[1] - x
                elif ki != RAMP and kj == RAMP:
                    if j == i or not fixed_lim(i)[1] + Whi > start_lim(j)[0]:
                        continue
                    w = min(start_lim(j + 1)[1], fixed_lim(i)[1] + Whi) - start_lim(i)[0]
                else:
                    w = Whi
                if j == i + N - 1:
                    # a whole period may fit in W_{m+1}: the hull certainly fits there
                    return m + 2, widths
                best = max(best, w)
        if best <= Whi:
            return None, "the widths stall (no plan exists)"
        Whi = best
        widths.append(Whi)
        m += 1
    return None, "no bound within the level budget"


def hull_length_lo(amap, state):
    """A certified lower bound of 2^64 times the hull length of a state (the
    shortest closed arc holding one period's copy); None for an empty state."""
    from .search import hulls_of
    return hulls_length_lo(hulls_of(state, amap.period, amap.copies))


def hulls_length_lo(hs):
    """A certified lower bound of 2^64 times the shortest length of the hulls
    ``hs`` (0 when one is a point); None for none."""
    if not hs:
        return None
    tp = two_pi_bounds()
    out = None
    for h in hs:
        if h.is_point():
            return 0
        lo, hi = angle_bounds(h.lo), angle_bounds(h.hi)
        wrap = 1 if h.hi < h.lo else 0
        v = hi[0] + wrap * tp[0] - lo[1]
        out = v if out is None else min(out, v)
    return out
