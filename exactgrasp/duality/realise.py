"""The converse of Theorem 2 for polygons: which step-ramp functions are the
deterministic-friction grasp map Gamma_d(P, mu) of a polygon P at some
mu > 0 (paper, section 3.3 and the Discussion's open problems; proof in
docs/realise.md).

For a polygon, on each vertex-vertex contact event the angle psi between the
contact chord and the jaw normal is theta - theta*, theta* the orientation
where the chord is vertical; where an edge lies flush psi jumps down.  The
width is d = L cos psi (d'/d = -tan psi), F = {|psi| < alpha}, alpha =
atan(mu), and the part turns counter-clockwise where psi > 0.  From this
(docs/realise.md):

* N1: Gamma_d has a ramp (every local maximum of d has psi = 0, inside F);
* N2: ramps and steps alternate (each component of the complement of F is
  one step);
* N3: with mu given, a ramp whose both ends are smooth (the step before it
  is not "decreasing" and the step after it not "increasing") measures at
  least 2 alpha;
* N4: when no step has a part turning counter-clockwise (every step is
  "increasing", its fixed point its start), or none turning clockwise
  (every step "decreasing"), the ramps measure more than the steps in
  total (the width must return after half a turn: the integral of tan psi
  over a half turn is 0).

and, at a given mu, N5: the sums of the pieces' least and largest shares
of that integral straddle 0 strictly (decided exactly by
:mod:`exactgrasp.duality.balance`; :func:`balance_range` is the same in
floats, for the search's choices only).

The theorem of docs/realise.md: N1, N2, N4 are necessary and sufficient
with mu free, N1, N2, N3, N5 at a given mu, so every valid input is decided.
For inputs whose breakpoints are rational directions :func:`realise` then
searches a witness: a centrally symmetric polygon with small rational
vertices from a designed psi profile, verified by computing Gamma_d from the
written part file (the general machinery, independent of the construction).
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from enum import Enum
from fractions import Fraction

from ..errors import ExactGraspError
from ..mechanics.steps import STEP, RAMP, StepRampFunction
from ..numbers import Orientation
from ..numbers.orientation import measure_cmp
from .balance import width_balance
from .stepramp import DECREASING, INCREASING, INTERIOR, step_kind, validate

__all__ = ["Condition", "RealiseResult", "realise", "check_conditions", "structure", "balance_range",
           "SMALLEST_COUNTEREXAMPLE"]

HALF_PI = Orientation(0, 1)


class Condition(Enum):
    """The necessary conditions of docs/realise.md (and the scope limit)."""
    N1_HAS_RAMP = "N1"
    N2_ALTERNATE = "N2"
    N3_SMOOTH_RAMP_WIDTH = "N3"
    N4_WIDTH_RETURNS = "N4"
    N5_WIDTH_BALANCES = "N5"
    SCOPE_RATIONAL = "scope"


@dataclass
class RealiseResult:
    gamma: StepRampFunction
    feasible: bool | None           # decided: True (a witness, or the theorem when none was built) or False
    reason: str | None = None
    condition: Condition | None = None
    pieces: tuple = ()              # indices of the pieces named by the reason
    mu: Fraction | None = None
    polygon: list | None = None     # [[x, y], ...] exact Fractions
    verified: bool = False
    literal_too: bool = False       # the witness's literal-reading Gamma_d equals the input too
    tries: int = 0
    timings: dict = field(default_factory=dict)

    @property
    def decided_by(self) -> str | None:
        """"witness" (a verified polygon), "theorem" (the conditions hold,
        docs/realise.md, but no witness was built), "condition" (refused)."""
        if self.feasible is None:
            return None
        if self.feasible is False:
            return "condition"
        return "witness" if self.verified else "theorem"

    def part_json(self, name="realised") -> str:
        pts = [[_q(x), _q(y)] for x, y in self.polygon]
        return json.dumps({"name": name, "polygon": pts}, indent=1) + "\n"


def _q(v: Fraction) -> str:
    return str(v.numerator) if v.denominator == 1 else f"{v.numerator}/{v.denominator}"


# ------------------------------------------------------------ structure

def structure(g: StepRampFunction):
    """(pieces, kinds): the canonical pieces and, per step, its kind
    (interior / decreasing / increasing)."""
    ps = list(g.pieces)
    return ps, [step_kind(p) if p.kind == STEP else None for p in ps]


def _fail(g, cond, reason, pieces=()):
    return RealiseResult(g, False, reason, cond, tuple(pieces))


def _deg(p):
    return f"[{p.start.degrees():.6g}, {p.start.degrees() + p.measure_degrees():.6g}) deg"


def check_conditions(g: StepRampFunction, mu: Fraction | None = None):
    """The first violated necessary condition as a failed :class:`RealiseResult`,
    or None when N1-N4 hold (exact comparisons only)."""
    ps, kinds = structure(g)
    n = len(ps)
    ramps = [i for i, p in enumerate(ps) if p.kind == RAMP]
    if not ramps:
        return _fail(g, Condition.N1_HAS_RAMP,
                     "N1: no ramp; at mu > 0 the Gamma_d of a polygon has a ramp around every orientation where "
                     "its width is locally largest (psi = 0 there, inside F)", range(n))
    for i in range(n):
        j = (i + 1) % n
        if ps[i].kind == ps[j].kind:
            what = "steps" if ps[i].kind == STEP else "ramps"
            return _fail(g, Condition.N2_ALTERNATE,
                         f"N2: pieces {i} and {j} are adjacent {what} ({_deg(ps[i])}, {_deg(ps[j])}); for a polygon "
                         "at mu > 0 ramps and steps alternate (each component of the complement of F is one step)",
                         (i, j))
    if mu is not None:
        alpha = Orientation.atan(mu)
        two_alpha = alpha + alpha
        for i in ramps:
            before, after = kinds[(i - 1) % n], kinds[(i + 1) % n]
            if before != DECREASING and after != INCREASING:
                p = ps[i]
                # measure(p) < 2 alpha ?
                if measure_cmp(p.start, p.end, Orientation(1, 0), two_alpha) < 0:
                    return _fail(g, Condition.N3_SMOOTH_RAMP_WIDTH,
                                 f"N3: ramp {i} {_deg(p)} has smooth ends (psi = -alpha to +alpha) but measures less "
                                 f"than 2 atan(mu) = {2 * math.degrees(math.atan(mu)):.6g} deg", (i,))
    step_kinds = [k for k in kinds if k is not None]
    if all(k == INCREASING for k in step_kinds) or all(k == DECREASING for k in step_kinds):
        side = "increasing (fixed point at its start)" if step_kinds[0] == INCREASING else \
            "decreasing (fixed point at its end)"
        # total ramp measure > total step measure, i.e. ramp measure > pi per full turn
        tot = _total_ramp_degrees(ps)
        c = _compare_total(ps)
        if c <= 0:
            return _fail(g, Condition.N4_WIDTH_RETURNS,
                         f"N4: every step is {side}, so the width can return after half a turn only if the ramps "
                         f"measure more than the steps; they measure {tot:.6g} deg of 360", ramps)
    if mu is not None:
        bad = _check_n5(g, ps, kinds, mu)
        if bad is not None:
            return bad
    return None


def _check_n5(g, ps, kinds, mu):
    """N5 at mu, exactly (exactgrasp.duality.balance): None when it holds."""
    bal = width_balance(ps, kinds, mu)
    if bal.holds:
        return None
    n = len(ps)
    half = bal.culprits()
    named = sorted(set(half) | {i + n // 2 for i in half})
    low = bal.lo_sign is not None and bal.lo_sign >= 0
    sign = bal.lo_sign if low else bal.hi_sign
    tot = bal.total("lo" if low else "hi")
    value = "exactly 0" if sign == 0 else f"{tot.float_value():.6g}"
    if low:
        what = (f"even the least shares of the integral of tan psi over half a turn sum to {value} >= 0 (the width "
                "would fall for good); the pieces with a positive least share")
    else:
        what = (f"even the largest shares of the integral of tan psi over half a turn sum to {value} <= 0 (the width "
                "would grow for good); the pieces with a negative largest share")
    return _fail(g, Condition.N5_WIDTH_BALANCES,
                 f"N5: at mu = {mu} the width cannot return after half a turn: {what} are "
                 + ", ".join(f"{i} {_deg(ps[i])}" for i in named), named)


def _total_ramp_degrees(ps):
    return sum(p.measure_degrees() for p in ps if p.kind == RAMP)


def _compare_total(ps):
    """sign(ramp measure - step measure) over a full turn, exactly: the ramps'
    measure minus pi, as a sum of exact angles (rational directions only,
    else certified by measure_cmp on the half-turn sum)."""
    acc = Orientation(1, 0)
    ramps = [p for p in ps if p.kind == RAMP]
    half = ramps[: len(ramps) // 2]
    for p in half:
        acc = acc + (p.end - p.start)
    # half-turn ramp measure R/2 in [0, pi): compare with pi/2  (R > S iff R/2 > pi/2 per half turn)
    # acc is R/2 modulo 2 pi; R/2 < pi since the half turn also holds steps
    return measure_cmp(Orientation(1, 0), acc, Orientation(1, 0), HALF_PI) if not acc == HALF_PI else 0


# ------------------------------------------------------------ construction
#
# A centrally symmetric polygon is built from a psi profile over one half turn:
# events k with flush c_k (where the event starts) and post-jump value l_k
# (psi just after c_k); theta*_k = c_k - l_k.  Vertex k lies at angle
# pi/2 - theta*_k; the edge from vertex k-1 to vertex k has outward normal at
# angle pi/2 - c_k.  Breakpoints of the input are kept exactly: a smooth ramp
# end u (start) or v (end) fixes theta* = u + alpha or v - alpha (the vertex on
# an exact ray), a flush end or a fixed point fixes an edge normal exactly.

@dataclass
class _Ev:
    c: float                 # flush position (radians, unwrapped)
    l: float                 # psi just after c
    exact_c: Orientation | None = None
    exact_T: Orientation | None = None


class _Walk(Exception):
    pass


def _interval(constraints):
    """The m with A + B m <= 0 for every (A, B), as (lo, hi) (maybe empty)."""
    lo, hi = -math.inf, math.inf
    for A, B in constraints:
        if B > 0:
            hi = min(hi, -A / B)
        elif B < 0:
            lo = max(lo, -A / B)
        elif A > 0:
            return 1.0, 0.0
    return lo, hi


def _walk(x0, x1, lo, hi, entry, exit_, lam, out, margin, tight=False, nmin=1, lmax=None):
    """Events for one band segment [x0, x1) (floats), psi kept in [lo, hi].

    entry: ("cont", p0) (the previous event continues, psi = p0 at x0) or
    ("flush", C) (an exact flush at x0); exit_: ("cont", q1, T) (psi reaches
    q1 at x1 on an event with exact theta* T) or ("free",).  The segment is
    a rise from p0 to the hovering top m + L (smooth entry), K blocks of
    length L with post-jump value m, and a rise from m to q1 (smooth exit),
    so psi hovers in [m, m + L]; m is placed at ``lam`` in its feasible range."""
    length = x1 - x0
    margin = min(margin, length / 8)
    if tight:      # a smooth ramp of exactly 2 alpha (decided exactly by the caller): one event, no flush
        return
    E, X = entry[0] == "cont", exit_[0] == "cont"
    p0 = entry[1] if E else None
    q1 = exit_[1] if X else None
    if E and X and length - (q1 - p0) > 0:   # the teeth share only what the rise from p0 to q1 leaves
        margin = min(margin, (length - (q1 - p0)) / 4)
    if not E and X and lmax is None:  # one event from the exact flush to the smooth end, when it fits
        m = q1 - length
        if nmin <= 1 and lo + margin <= m:
            out.append(_Ev(x0, m, entry[1], exit_[2]))
            return
    kmin = max(1, nmin - 1)
    if lmax is not None:
        kmin = max(kmin, math.ceil(length / lmax))
    k0 = max(1, nmin - 1)
    for K in list(range(kmin, kmin + 400)) + list(range(k0, min(kmin, k0 + 400))):
        # L(m) = (length - [E](m - p0) - [X](q1 - m)) / K = (L_A + L_B m)
        L_A = (length + (p0 if E else 0.0) - (q1 if X else 0.0)) / K
        L_B = ((-1.0 if E else 0.0) + (1.0 if X else 0.0)) / K
        cons = [(lo + margin, -1.0),                                   # m >= lo + margin
                (L_A - (hi - margin), 1.0 + L_B),                      # m + L <= hi - margin
                (margin / 2 - L_A, -L_B)]                              # L >= margin / 2
        if X:
            cons.append((margin / 2 - q1, 1.0))                        # q1 - m >= margin / 2
        if E:
            cons.append((margin / 2 + p0 - L_A, -1.0 - L_B))           # m - p0 + L >= margin / 2
        m_lo, m_hi = _interval(cons)
        if not m_lo <= m_hi:
            continue
        m = m_lo + lam * (m_hi - m_lo)
        L = L_A + L_B * m
        pos = x0
        if E:
            pos += m - p0 + L
        else:
            out.append(_Ev(x0, m, entry[1], None))
            pos += L
        for _ in range(K - 1):
            out.append(_Ev(pos, m, None, None))
            pos += L
        if X:
            out.append(_Ev(pos, m, None, exit_[2]))
        return
    raise _Walk("no subdivision fits")


def _design(ps, kinds, alpha_o, lams, start_index, fine=None):
    """The float psi profile over one half turn starting at the ramp
    ps[start_index]; returns the events (cyclic).  ``fine`` (a fraction of
    alpha) caps the teeth's length and shrinks the margins kept from the
    bands' edges, so that the profile's share of each piece comes as close
    to its least or largest share (docs/realise.md, N5) as needed."""
    n = len(ps)
    m = n // 2
    a = math.atan2(alpha_o.y, alpha_o.x)
    base = ps[start_index].start.radians()

    def pos(o, ref):
        """o as an angle >= ref - tiny (unwrapped)."""
        x = o.radians()
        while x < ref - 1e-9:
            x += 2 * math.pi
        return x

    evs = []
    x = base
    margin = min(a, 0.3) * 0.08 * (1.0 if fine is None else min(1.0, fine / 0.25))
    lmax = None if fine is None else fine * a
    top = math.pi / 2 - 0.05
    for k in range(m):
        i = (start_index + k) % n
        p = ps[i]
        u, v = p.start, p.end
        xu, xv = x, pos(v, x)
        if p.kind == RAMP:
            before, after = kinds[(i - 1) % n], kinds[(i + 1) % n]
            entry = ("flush", u) if before == DECREASING else ("cont", -a)
            exit_ = ("free",) if after == INCREASING else ("cont", a, v - alpha_o)
            lo, hi = -a, a
            tight = entry[0] == "cont" and exit_[0] == "cont" and \
                measure_cmp(u, v, Orientation(1, 0), alpha_o + alpha_o) == 0
            _walk(xu, xv, lo, hi, entry, exit_, lams[2], evs, margin, tight, lmax=lmax)
        else:
            kind = kinds[i]
            b = p.fixed
            xb = pos(b, xu) if kind == INTERIOR else (xu if kind == INCREASING else xv)
            nxt = ps[(i + 1) % n]
            if kind in (INTERIOR, DECREASING):       # + region [u, b)
                _walk(xu, xb, a, top, ("cont", a), ("free",), lams[0], evs, margin, nmin=2, lmax=lmax)
            if kind in (INTERIOR, INCREASING):       # - region [b, v)
                _walk(xb, xv, -top, -a, ("flush", b), ("cont", -a, nxt.start + alpha_o), lams[1], evs, margin, nmin=2, lmax=lmax)
        x = xv
    return evs


def _log_mismatch(evs):
    """log of the width ratio after half a turn (0 when the polygon closes)."""
    s = 0.0
    n = len(evs)
    for k in range(n):
        e, f = evs[k], evs[(k + 1) % n]
        cf = f.c if k + 1 < n else f.c + math.pi
        r = cf - (e.c - e.l)
        s += math.log(math.cos(r) / math.cos(f.l))
    return s


def _balance(ps, kinds, alpha_o, start_index, fine=None):
    """Levels (plus, minus, ramp) in (0, 1) that make the float profile close
    (None when no bisection brackets a root)."""
    def f(lams):
        return _log_mismatch(_design(ps, kinds, alpha_o, lams, start_index, fine))

    for which in ((0, 1, 2) if fine is None or fine >= 0.25 else ()):     # one level type at a time
        for others in (0.5, 0.05, 0.95):
            lo, hi = [others] * 3, [others] * 3
            lo[which], hi[which] = 0.01, 0.99
            try:
                flo, fhi = f(lo), f(hi)
            except (_Walk, ValueError):
                continue
            if flo == fhi or (flo > 0) == (fhi > 0):
                continue
            for _ in range(80):
                c = list(lo)
                c[which] = (lo[which] + hi[which]) / 2
                fc = f(c)
                if (fc > 0) == (flo > 0):
                    lo, flo = c, fc
                else:
                    hi = c
            return lo
    # then one level for every piece: from all pieces at their lowest hovering (the
    # profile's total near the sum of least shares) to all at their highest
    # (near the sum of largest shares); the total is continuous in the level
    # (the subdivision does not depend on it), so it brackets 0 when the
    # subdivision is fine enough for N5's slack
    try:
        lo, hi = 0.0, 1.0
        flo, fhi = f([lo] * 3), f([hi] * 3)
    except (_Walk, ValueError):
        flo = fhi = None
    if flo is not None and flo != fhi and (flo > 0) != (fhi > 0):
        for _ in range(100):
            c = (lo + hi) / 2
            fc = f([c] * 3)
            if (fc > 0) == (flo > 0):
                lo, flo = c, fc
            else:
                hi = c
            if hi - lo < 1e-15:
                break
        return [lo] * 3
    return None


def _nice(v: float, den: int) -> Fraction:
    return Fraction(round(v * den), den)


def _dir(o: Orientation):
    return Fraction(o.x), Fraction(o.y)


def _polygon(evs, den):
    """Exact vertices for the float profile (half turn), then their negatives."""
    n = len(evs)
    # float radii by the recurrence r_{k+1} = r_k cos(r_k) / cos(l_{k+1})
    rad = [1.0]
    for k in range(n - 1):
        e, f = evs[k], evs[k + 1]
        r = f.c - (e.c - e.l)
        rad.append(rad[-1] * math.cos(r) / math.cos(f.l))
    pts = []
    for k, e in enumerate(evs):
        th = e.c - e.l
        phi = math.pi / 2 - th
        fx, fy = rad[k] * math.cos(phi), rad[k] * math.sin(phi)
        if e.exact_T is not None:
            wx, wy = _dir(HALF_PI - e.exact_T)
        if e.exact_c is not None and k > 0:
            nx, ny = _dir(HALF_PI - e.exact_c)
            px, py = pts[-1]
            if e.exact_T is not None:          # line through p_{k-1} with normal n, meets the ray t w
                t = (px * nx + py * ny) / (wx * nx + wy * ny)
                pts.append((t * wx, t * wy))
            else:                               # along the edge direction (n rotated by -90 deg)
                dx, dy = ny, -nx
                s = _nice(((fx - float(px)) * float(dx) + (fy - float(py)) * float(dy)) /
                          (float(dx) ** 2 + float(dy) ** 2), den)
                pts.append((px + s * dx, py + s * dy))
        elif e.exact_T is not None:
            t = _nice((fx * float(wx) + fy * float(wy)) / (float(wx) ** 2 + float(wy) ** 2), den)
            pts.append((t * wx, t * wy))
        else:
            pts.append((_nice(fx, den), _nice(fy, den)))
    return pts + [(-x, -y) for x, y in pts]


def balance_range(ps, kinds, a):
    """(inf, sup) of the integral of tan psi over half a turn over all psi
    profiles obeying the pieces at alpha = a (floats; docs/realise.md, "N5"):
    a polygon closes only if inf < 0 < sup."""
    n = len(ps)
    t = math.tan(a)

    def P(ell):  # the most a K+ part of measure ell can give: psi rising from alpha without a jump
        return math.inf if a + ell >= math.pi / 2 else math.log(math.cos(a) / math.cos(a + ell))

    lo = hi = 0.0
    for i in range(n // 2):
        p = ps[i]
        ell = math.radians(p.measure_degrees())
        if p.kind == STEP:
            k = kinds[i]
            if k == INTERIOR:
                lp = math.radians((p.fixed - p.start).degrees() % 360.0)
                parts = [(lp, 1), (ell - lp, -1)]
            else:
                parts = [(ell, 1 if k == DECREASING else -1)]
            for e, sgn in parts:
                if sgn > 0:
                    lo, hi = lo + t * e, hi + P(e)
                else:
                    lo, hi = lo - P(e), hi - t * e
            continue
        smooth_in = kinds[(i - 1) % n] != DECREASING
        smooth_out = kinds[(i + 1) % n] != INCREASING
        rise = max(ell - 2 * a, 0.0)
        if smooth_in and smooth_out:
            lo, hi = lo - t * rise, hi + t * rise
        elif smooth_out:      # flush entry, psi must reach +alpha at the end
            lo += -t * rise if ell >= 2 * a else math.log(math.cos(a - ell) / math.cos(a))
            hi += t * ell
        elif smooth_in:       # starts at -alpha, flush exit
            lo -= t * ell
            hi += t * rise if ell >= 2 * a else math.log(math.cos(a) / math.cos(ell - a))
        else:
            lo, hi = lo - t * ell, hi + t * ell
    return lo, hi


def _tight_mu(ps, kinds):
    """[tan(ell / 2)] for the narrowest smooth ramp (measure ell) when that is
    rational (its ends' directions differ by a Pythagorean angle): the mu at
    which that ramp is exactly one vertex pair, as it is in the Gamma_d of a
    polygon at its own rational mu; else []."""
    from math import isqrt
    n = len(ps)
    best = None
    for i, p in enumerate(ps[: n // 2]):
        if p.kind != RAMP or kinds[(i - 1) % n] == DECREASING or kinds[(i + 1) % n] == INCREASING:
            continue
        if not (p.start.is_rational() and p.end.is_rational()):
            return []
        w = p.end - p.start
        if best is None or measure_cmp(p.start, p.end, best[0].start, best[0].end) < 0:
            best = (p, w)
    if best is None:
        return []
    wx, wy = best[1].x, best[1].y
    r2 = wx * wx + wy * wy
    r = isqrt(r2)
    if r * r != r2 or r + wx <= 0:
        return []
    return [Fraction(wy, r + wx)]


def _choose_mu(ps, kinds):
    """A rational mu with 2 atan(mu) below every smooth ramp (N3) at which
    the width can balance (N5, float estimate): the search's choice only,
    the witness is verified exactly."""
    n = len(ps)
    bound = math.pi / 4
    for i, p in enumerate(ps):
        if p.kind == RAMP and kinds[(i - 1) % n] != DECREASING and kinds[(i + 1) % n] != INCREASING:
            bound = min(bound, math.radians(p.measure_degrees()) / 2)
    a = bound * 0.6
    for _ in range(60):
        lo, hi = balance_range(ps, kinds, a)
        if lo < 0 < hi and min(-lo, hi) > 1e-3 * (hi - lo if math.isfinite(hi - lo) else 1.0):
            break
        a *= 0.7
    t = math.tan(a * 0.7)
    for den in (1, 2, 4, 5, 8, 10, 16, 20, 32, 50, 100, 1000, 10 ** 4, 10 ** 6):
        q = Fraction(math.floor(t * den), den)
        if q > 0 and float(q) > t * 0.5:
            return q
    return Fraction(max(1, math.floor(t * 10 ** 9)), 10 ** 9)


#: the search's subdivisions: None (fewest teeth), then teeth of at most
#: this fraction of alpha (with margins shrunk alike)
_FINENESS = (None, 1.0, 0.5, 0.25, 0.12, 0.06, 0.03, 0.015)
#: the search's effort: events per half turn of one design, and vertices
#: verified in all (a search that spends them says so; it never refuses)
_MAX_EVENTS, _BUDGET = 6000, 60000


def realise(g: StepRampFunction, mu=None, source=None, progress=None) -> RealiseResult:
    """Decide the necessary conditions exactly, then construct and verify a
    witness polygon (docs/realise.md)."""
    import time
    from ..parts.loader import loads_part
    from ..parts.hull import convex_hull
    from .stepramp import gamma_d_of

    t0 = time.perf_counter()
    g = validate(g, source)
    mu = None if mu is None else Fraction(mu)
    if mu is not None and mu <= 0:
        raise ValueError("mu must be > 0 (mu = 0 is the zero-friction case, see 'dual')")
    bad = check_conditions(g, mu)
    if bad is not None:
        bad.mu = mu
        bad.timings = {"conditions": time.perf_counter() - t0}
        return bad
    ps, kinds = structure(g)
    irr = [i for i, p in enumerate(ps) if not (p.start.is_rational() and (p.fixed is None or p.fixed.is_rational()))]
    if irr:
        held = "N1-N5 hold at the given mu" if mu is not None else "N1, N2 and N4 hold"
        return RealiseResult(g, True, f"{held}, so a polygon exists (docs/realise.md, Theorem); no witness is built: "
                                      f"piece {irr[0]} has an algebraic (not rational-direction) breakpoint, outside "
                                      "the construction's scope", Condition.SCOPE_RATIONAL, (irr[0],), mu,
                             timings={"conditions": time.perf_counter() - t0})
    mus = [mu] if mu is not None else [_choose_mu(ps, kinds)]
    if mu is None:   # N3 and N5 (exact) at the candidates: the theorem promises them below some mu
        mus = _tight_mu(ps, kinds) + mus + [mus[0] / 2, mus[0] / 4, mus[0] / 16]
        mus = [m for k, m in enumerate(mus) if m not in mus[:k] and check_conditions(g, m) is None][:4]
    t1 = time.perf_counter()
    tries = spent = 0
    ramp_starts = [i for i, p in enumerate(ps) if p.kind == RAMP][: len(ps) // 4 + 1]
    for m in mus:
        alpha_o = Orientation.atan(m)
        for si in ramp_starts:
            for fine in _fineness(ps, kinds, alpha_o, si):
                if spent > _BUDGET:
                    break
                try:
                    if len(_design(ps, kinds, alpha_o, [0.5] * 3, si, fine)) > _MAX_EVENTS:
                        break                   # finer levels only grow
                    lams = _balance(ps, kinds, alpha_o, si, fine)
                    if lams is None:
                        continue
                    evs = _design(ps, kinds, alpha_o, lams, si, fine)
                except (_Walk, ValueError):
                    continue
                # the closing edge must not be an exact flush: rotate to a free one
                free = [k for k, e in enumerate(evs) if e.exact_c is None]
                if not free:
                    continue
                k0 = free[0]
                evs = evs[k0:] + [_Ev(e.c + math.pi, e.l, e.exact_c and e.exact_c.plus_pi(),
                                      e.exact_T and e.exact_T.plus_pi()) for e in evs[:k0]]
                for den in (10 ** 3, 10 ** 5, 10 ** 8):
                    tries += 1
                    if progress:
                        progress(f"realise: try {tries} (mu = {m}, {len(evs)} vertices per half turn, 1/{den} grid)")
                    pts = _polygon(evs, den)
                    spent += len(pts)
                    res = RealiseResult(g, True, mu=m, polygon=pts, tries=tries)
                    try:
                        hull = convex_hull(loads_part(res.part_json(), source="<witness>"))
                        ok = gamma_d_of(hull, m, "path") == g
                    except (ExactGraspError, ValueError):  # a degenerate candidate (collinear or repeated vertices): try the next
                        ok = False
                    if ok:
                        try:
                            res.literal_too = gamma_d_of(hull, m, "literal") == g
                        except (ExactGraspError, ValueError):
                            res.literal_too = False
                        res.verified = True
                        res.timings = {"conditions": t1 - t0, "construction_and_verification": time.perf_counter() - t1}
                        return res
    held = "N1-N5 hold at the given mu" if mu is not None else "N1, N2 and N4 hold"
    return RealiseResult(g, True, f"{held}, so a polygon exists (docs/realise.md, Theorem), but the construction "
                                  f"found no verified witness in {tries} tries", None, (), mu, tries=tries,
                         timings={"conditions": t1 - t0, "search": time.perf_counter() - t1})


def _fineness(ps, kinds, alpha_o, si, max_events=_MAX_EVENTS):
    """The subdivisions to try: the fixed ladder, then finer ones aimed at
    N5's slack: the profile's total at the lowest (highest) level tends to
    minus the sum of least (largest) shares about linearly in the teeth's
    length, so the next fineness is extrapolated from the last two."""
    yield from _FINENESS
    a = math.atan2(alpha_o.y, alpha_o.x)
    lo, hi = balance_range(ps, kinds, a)
    if not (lo < 0 < hi):
        return
    fine = _FINENESS[-1]
    for _ in range(4):
        try:
            f0 = _log_mismatch(_design(ps, kinds, alpha_o, [0.0] * 3, si, fine))
            f1 = _log_mismatch(_design(ps, kinds, alpha_o, [1.0] * 3, si, fine))
        except (_Walk, ValueError):
            return
        if f0 > 0 > f1:
            return                      # brackets already: the ladder's last level failed for another reason
        # f1 -> -hi and f0 -> -lo as fine -> 0, linearly
        need = 1.0
        if f1 >= 0:
            need = min(need, 0.5 * hi / max(f1 + hi, 1e-300))
        if f0 <= 0:
            need = min(need, 0.5 * -lo / max(-lo - f0, 1e-300))
        fine *= need
        n = len(_design(ps, kinds, alpha_o, [0.5] * 3, si, _FINENESS[-1])) * _FINENESS[-1] / fine
        if n > max_events:
            return
        yield fine


#: the smallest zero-friction grasp function that is Gamma_d of no polygon at
#: any mu > 0: one step per half turn (an ellipse's Gamma), refused by N1
SMALLEST_COUNTEREXAMPLE = {"pieces": [
    {"kind": "step", "start": "atan2(0, 1)", "end": "atan2(0, -1)", "fixed": "atan2(1, 0)"},
    {"kind": "step", "start": "atan2(0, -1)", "end": "atan2(0, 1)", "fixed": "atan2(-1, 0)"}]}
