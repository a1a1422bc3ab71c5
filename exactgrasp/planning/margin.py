"""Certified margins of sensorless plans: how large an angle error a plan tolerates
(docs/planning.md, "Margins"; docs/conventions.md, "Plans"; paper, section 3.2).

A plan ``(a_1, ..., a_k)`` has *margin* eps when every executed plan
``(a_1 + d_1, ..., a_k + d_k)`` with ``|d_i| <= eps`` orients every start (up
to measure zero) to one orientation modulo the period.  The margin of a plan
is the supremum of such eps.

The certificate (proof in docs/planning.md, "Margins"): push the two ends of
the hull of the state through the plan (monotone maps) or every feature of
the state (other maps), each kept as ``c + a_s`` -- an exact constant plus
the action ``a_s`` of the squeeze that put it there (a step moves an end to
``fixed + a_i``; a ramp leaves it where it is).  At squeeze i an end sits at
relative orientation ``r = c + a_s - a_i``, which the errors move by
``d_s - d_i``, anything in ``[-2 eps, 2 eps]``.  Each end must keep its
*virtual class*: a lower hull end on a step piece ``[S, S')`` must stay at or
above S (moving up only shrinks the hull), an upper end below S', an end on
a ramp inside the ramp.  Each such condition is one exact *slack* (an arc
measure); when every slack is at least 2 eps and the final two ends have one
source, every executed plan orients.  So the *class margin* ``min slack / 2``
is a certified lower bound of the margin.  It is the margin itself when a
perturbation just beyond it fails; that is decided exactly by pushing the
hull ends through the plan with the binding error pattern and an
infinitesimal excess (a "germ": each relative orientation is an exact value
plus a sign).

Plans given as decimal degrees (what a user types) are certified the same
way on arb balls (:func:`certify_typed`): a rational number of degrees
against an algebraic orientation is compared by certified enclosures only
(never by a float tolerance); an enclosure that cannot decide counts as zero
slack, so the bound stays sound.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction

from ..mechanics.steps import RAMP
from ..numbers import Orientation
from ..numbers.orientation import OrderKey
from ..numbers.real import pi_ball, to_ball, working_precision

__all__ = ["Slack", "MarginCertificate", "certify_margin", "certify_typed", "hull_ends", "action_windows",
           "UNBOUNDED_DEG"]

_ZERO = Orientation(1, 0)
#: the margin reported for a plan whose first squeeze already orients (every error is tolerated)
UNBOUNDED_DEG = 180


@dataclass(frozen=True)
class Slack:
    """One class condition: at squeeze ``step`` (1-based), an end placed by
    squeeze ``src`` must not move ``side`` ("down": below the piece start
    ``bound``; "up": past the piece end) by more than ``slack`` (exact arc
    measure, an Orientation; a float ``slack_deg`` for display).  ``closed``:
    reaching the bound exactly is still allowed."""

    step: int
    src: int
    end: str
    side: str
    slack: Orientation | None
    slack_deg: float
    closed: bool
    piece: int


@dataclass
class MarginCertificate:
    """The certified margin of a plan (module docstring).

    ``slack``: the least slack (exact Orientation; the class margin is half
    its angle) or None when nothing constrains the plan (its first squeeze
    orients: every error is tolerated, ``margin_deg`` is ``UNBOUNDED_DEG``);
    ``exact``: True when a perturbation just beyond the margin was shown to
    fail (then the class margin is the margin), False when it is only a
    certified lower bound; ``lower_deg``: a certified rational lower bound
    of the margin in degrees; ``ok``: every slack is positive and the ends
    meet (False: the margin is zero, a knife-edge plan); ``slacks``: every
    condition; ``classes``: the virtual pieces (lo, hi) used at each squeeze."""

    ok: bool
    slack: Orientation | None
    margin_deg: float
    lower_deg: Fraction
    exact: bool
    slacks: list = field(default_factory=list)
    classes: list = field(default_factory=list)
    reason: str = ""
    binding: Slack | None = None

    @property
    def unbounded(self) -> bool:
        return self.ok and self.slack is None

    def exact_string(self) -> str:
        """The class margin exactly: half the angle of the least slack
        (``"atan2(Y, X)/2"``, radians), or the unbounded cap in degrees."""
        if not self.ok:
            return "0"
        if self.slack is None:
            return f"{UNBOUNDED_DEG} deg (unbounded)"
        return f"{self.slack}/2"


# ------------------------------------------------------------------ helpers

_INDEX = {}


def piece_index(g, p):
    hit = _INDEX.get(id(g))
    if hit is not None and hit[0] is g:
        return hit[1][id(p)]
    idx = {id(q): k for k, q in enumerate(g.pieces)}
    if len(_INDEX) > 256:
        _INDEX.clear()
    _INDEX[id(g)] = (g, idx)
    return idx[id(p)]


def _measure(a: Orientation, b: Orientation) -> Orientation:
    """ccw measure of [a, b) as an exact Orientation (0 when a == b)."""
    if a == b:
        return _ZERO
    if a.is_rational() and b.is_rational():
        return Orientation._from_ints(a.x * b.x + a.y * b.y, a.x * b.y - a.y * b.x)
    return b - a


def _period_eq(a: Orientation, b: Orientation, T, copies) -> bool:
    if a == b:
        return True
    if copies <= 1:
        return False
    from .search import reduce_mod
    return reduce_mod(a, T, copies) == reduce_mod(b, T, copies)


def hull_ends(amap, state):
    """The two ends of the hull of the state after the first squeeze at 0:
    ``((c_lo, kind_lo), (c_hi, kind_hi))`` with kinds "closed" (a point
    mass) or "open"; None when the state is one orientation modulo T."""
    from .search import hulls_of
    hs = hulls_of(state, amap.period, amap.copies)
    if not hs:
        return None
    h = min(hs, key=lambda hh: _Key(hh.length))
    if h.is_point():
        return None
    return (h.lo, "closed" if h.lc else "open"), (h.hi, "closed" if h.hc else "open")


def first_hull_ends(amap):
    """:func:`hull_ends` of the state after the first squeeze (computed once per map)."""
    hit = getattr(amap, "_first_hull_ends", False)
    if hit is False:
        hit = hull_ends(amap, amap.image_full())
        try:
            amap._first_hull_ends = hit
        except AttributeError:  # pragma: no cover - a map without a __dict__
            pass
    return hit


_Key = OrderKey   # numbers.orientation: ordered by < alone


def _breaks(amap, g):
    """Sorted breakpoints of a non-deterministic end map: its piece starts and
    the map's own breakpoints (the ends of F, where the outcome set of a
    single start can change)."""
    pts = [p.start for p in g.pieces] + list(amap.nmap.breakpoints())
    out = []
    for x in sorted(pts):
        if not out or not out[-1] == x:
            out.append(x)
    return out


_BREAKS = {}


def _cached_breaks(amap, g):
    hit = _BREAKS.get(id(g))
    if hit is None or hit[0] is not g:
        if len(_BREAKS) > 64:
            _BREAKS.clear()
        hit = _BREAKS[id(g)] = (g, _breaks(amap, g))
    return hit[1]


def _around(bs, r):
    """(b0, b1): consecutive breakpoints with b0 <= r < b1 (cyclic)."""
    keys = bs
    lo, hi = 0, len(keys)
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if keys[mid] < r or keys[mid] == r:
            lo = mid
        else:
            hi = mid
    if lo == 0 and r < keys[0]:
        return keys[-1], keys[0]
    return keys[lo], keys[(lo + 1) % len(keys)]


# ------------------------------------------------------------ exact tracking

class Tracker:
    """The two hull ends of a monotone map's state, pushed squeeze by squeeze
    (module docstring).  An end is ``(c, src, kind)``: its world orientation
    is ``c + a_src`` (src 0-based), kind "closed" (a point mass) or "open"."""

    def __init__(self, amap, first_action=_ZERO):
        self.amap = amap
        self.acts = [first_action]
        ends = first_hull_ends(amap)
        self.done = ends is None
        self.collapsed = self.done
        if ends is not None:
            self.lo = (ends[0][0], 0, ends[0][1])
            self.hi = (ends[1][0], 0, ends[1][1])
        self.used = []

    def point(self) -> bool:
        """The hull has collapsed to one point mass (robustly) and the map is
        deterministic: nothing can split it any more.  (Under
        non-deterministic friction a later squeeze can spread a point again,
        so the point is pushed on like any hull.)"""
        return self.collapsed and (self.amap.deterministic or _pointwise(self.amap))

    def look(self, a, cls=None, germ=None):
        """(slacks, new ends, classes) of squeezing at a, without moving on."""
        amap = self.amap
        i = len(self.acts)
        acts = self.acts
        out, new, cls_i, rel, pcs = [], [], [], [], []
        for tag, e, g in (("lo", self.lo, amap.g_lo), ("hi", self.hi, amap.g_hi)):
            c, s, kind = e
            r = c + acts[s] - a
            sg = 0
            if germ is not None:
                shift, sign_of = germ[0], germ[1]
                sg = sign_of(s, i)
                if sg > 0:
                    r = r + shift
                elif sg < 0:
                    r = r - shift
            if sg > 0:
                p = g.piece_at(r)
            elif sg < 0:
                p = g._piece_left_of(r)
            else:
                p = g._piece_left_of(r) if (kind == "open" and tag == "hi") else g.piece_at(r)
            k = piece_index(g, p)
            if cls is not None and germ is None:
                want = cls[0 if tag == "lo" else 1]
                if want != k:
                    q, want = _virtual_piece(g, want, p, r, tag, amap)
                    if q is None:
                        return None, None, None
                    p, k = q, want
            cls_i.append(k)
            rel.append(r)
            pcs.append(p)
            if germ is None:
                out += _slacks_of(amap, g, p, k, r, tag, kind, i, s, amap.deterministic)
            new.append(e if (p.kind == RAMP and not p.full) else (p.fixed, i, "closed"))
        if getattr(amap, "is_mu_range", False) and germ is None:
            # friction range: collapsed for every mu when the hull lies in one step run of Gamma_d(HI)
            # (docs/planning.md, "Uncertain friction"); the two-sided slacks keep each end in its piece of it
            new.append(amap.collapses(rel[0], rel[1], self.hi[2] == "open"))
        else:
            new.append(hull_collapses(amap.g_hi, pcs[0], pcs[1], cls_i[1], rel[0], rel[1]))
        return out, new, tuple(cls_i)

    def advance(self, a, new, cls_i):
        self.acts.append(a)
        if not self.done:
            self.lo, self.hi, col = new
            self.collapsed = (self.collapsed or col) if (self.amap.deterministic or _pointwise(self.amap)) else col
            self.used.append(cls_i)

    def final_ok(self, same=None) -> bool:
        """The hull collapsed to one point mass at some squeeze, robustly:
        both ends landed on steps whose run (on the lift) is steps with one
        fixed point, so the whole hull went to one orientation."""
        return self.collapsed


def _pointwise(amap) -> bool:
    """A map deterministic for each fixed value of its unknown (a friction
    range, :mod:`~exactgrasp.planning.mu_range`): once the hull has collapsed
    for every value it stays one orientation for each."""
    return getattr(amap, "is_mu_range", False)


def hull_collapses(g_hi, p_lo, p_hi, k_hi, r_lo, r_hi) -> bool:
    """Both ends land on steps and every piece of g_hi met going ccw from
    r_lo to r_hi (the hull, on the lift) is a step with the lower end's fixed
    point: the whole hull goes to that one orientation (for a
    non-deterministic map Gamma_2 <= Gamma_1 then pins Gamma_2 too)."""
    if p_lo.kind == RAMP or p_hi.kind == RAMP or p_lo.full or p_hi.full:
        return False
    F = p_lo.fixed
    if not p_hi.fixed == F:
        return False
    q = g_hi.piece_at(r_lo) if not g_hi is None else p_hi
    ps = g_hi.pieces
    n = len(ps)
    k = piece_index(g_hi, q)
    if k == k_hi and not (_measure(q.start, r_lo) < _measure(q.start, r_hi) or r_lo == r_hi):
        k_stop = None                     # the hull wraps round: a full turn of pieces
    else:
        k_stop = k_hi
    for step in range(n + 1):
        pc = ps[(k + step) % n]
        if pc.kind == RAMP or not pc.fixed == F:
            return False
        if k_stop is not None and (k + step) % n == k_stop:
            return True
    return False


def _track(amap, actions, classes=None, germ=None):
    """Push the hull ends through the plan (monotone maps).

    Returns (slacks, ok, reason, used_classes).  ``classes``: optional
    virtual pieces ``(i_lo, i_hi)`` per squeeze 2..k (piece indices) that the
    ends must keep; default: the pieces the ends are in.  ``germ``:
    ``(shift, sign_of)`` for the just-beyond check (:func:`_beyond_fails`):
    relative orientations move by ``sign_of(src, step) * shift`` plus an
    infinitesimal of that sign; no slack is computed then."""
    acts = list(actions)
    tr = Tracker(amap, acts[0])
    slacks = []
    for i in range(1, len(acts)):
        if tr.point():
            tr.acts.append(acts[i])
            continue
        cls = classes[i - 1] if classes is not None and i - 1 < len(classes) else None
        sl, new, cls_i = tr.look(acts[i], cls, germ)
        if sl is None:
            return slacks, False, f"squeeze {i + 1}: an end left its class", tr.used
        slacks += sl
        tr.advance(acts[i], new, cls_i)
    ok = tr.final_ok(None if germ is None else germ[2])
    reason = "" if ok else "the plan's final ends come from different squeezes (a knife edge)"
    return slacks, ok, reason, tr.used


def _virtual_piece(g, want, p, r, tag, amap):
    """The copy (modulo the period) of the virtual piece ``want`` nearest to r
    that may bound the end (:func:`_virtual_ok`), or (None, None).  Classes
    are given up to the period: the state has one copy per period."""
    n = len(g.pieces)
    copies = max(amap.copies, 1)
    N = n // copies if n % copies == 0 else n
    best = None
    for j in range(copies if N != n else 1):
        kk = (want + j * N) % n
        q = g.pieces[kk]
        if not _virtual_ok(q, p, r, tag, amap):
            continue
        m = _measure(q.start, r) if tag == "lo" else _measure(r, q.end)
        if best is None or m < best[0]:
            best = (m, q, kk)
    return (None, None) if best is None else (best[1], best[2])


def _virtual_ok(q, p, r, tag, amap):
    """May the end at relative r be bounded by the virtual step q instead of
    its own piece p?  The lower end needs q's start at or below r, the upper
    end q's end at or above r, on the lift: within less than a period (a hull
    and the run holding it are shorter than the period, so the ccw measure
    names the right lift); q must be a step (its image bounds the true one by
    monotonicity)."""
    if q.kind == RAMP:
        return False
    if amap.copies <= 1:
        return True
    m = _measure(q.start, r) if tag == "lo" else _measure(r, q.end)
    return m < amap.period


def _slacks_of(amap, g, p, k, r, tag, kind, i, s, det):
    out = []
    if not det:
        b0, b1 = _around(_cached_breaks(amap, g), r)
        d0 = _measure(b0, r)
        d1 = _measure(r, b1)
        out.append(_mk(i, s, tag, "down", d0, False, k))
        out.append(_mk(i, s, tag, "up", d1, False, k))
        return out
    if p.full:
        return out
    if p.kind == RAMP:
        out.append(_mk(i, s, tag, "down", _measure(p.start, r), kind == "closed" or tag == "lo", k))
        out.append(_mk(i, s, tag, "up", _measure(r, p.end), kind == "open" and tag == "hi", k))
    elif tag == "lo":
        out.append(_mk(i, s, tag, "down", _measure(p.start, r), True, k))
    else:
        out.append(_mk(i, s, tag, "up", _measure(r, p.end), kind == "open", k))
    return out


def _mk(i, s, tag, side, m, closed, k):
    return Slack(i + 1, s + 1, tag, side, m, 0.0 if m == _ZERO else m.degrees(), closed, k)


def _min_slack(slacks):
    best = None
    for sl in slacks:
        if best is None or sl.slack < best.slack:
            best = sl
    return best


def _lower_deg(o: Orientation, div: int = 2, digits: int = 6) -> Fraction:
    """A certified rational lower bound of angle(o)/div in degrees (o in [0, 2 pi))."""
    if o == _ZERO:
        return Fraction(0)
    b = o._turn_ball(96, scale=lambda pi: 180 / pi)
    lo = b.lower()
    m, e = lo.man_exp()
    q = Fraction(int(m)) * (Fraction(2) ** int(e))
    scale = 10 ** digits
    v = Fraction(int((q / div) * scale) - 1, scale)
    return max(v, Fraction(0))


def certify_margin(amap, actions, classes=None, check_exact: bool = True) -> MarginCertificate:
    """The certified margin of a plan with exact actions (Orientations).

    ``amap`` a planner map (:func:`~exactgrasp.planning.verify.as_action_map`).
    Monotone maps (zero friction, the path reading, monotone Gamma_1 and
    Gamma_2) track the two hull ends; other maps every feature of the state
    (:func:`_certify_states`), which gives a lower bound only."""
    from .verify import as_action_map
    amap = as_action_map(amap)
    acts = [a for a in actions]
    if amap.period is None:
        return MarginCertificate(False, None, 0.0, Fraction(0), False, reason="the map is a disk")
    if not amap.monotone:
        return _certify_states(amap, acts)
    slacks, ok, reason, used = _track(amap, acts, classes)
    return certificate_of(amap, acts, slacks, ok, reason, used, check_exact)


def certificate_of(amap, acts, slacks, ok, reason, used, check_exact: bool = True) -> MarginCertificate:
    """The certificate of a monotone map's plan from its tracked slacks
    (what :func:`_track` returns; :func:`~exactgrasp.planning.robust.centre_plan`
    collects the same slacks while it chooses the actions)."""
    if not ok:
        return MarginCertificate(False, _ZERO, 0.0, Fraction(0), True, slacks, used, reason)
    if not slacks:
        return MarginCertificate(True, None, float(UNBOUNDED_DEG), Fraction(UNBOUNDED_DEG), True, [], used)
    b = _min_slack(slacks)
    if b.slack == _ZERO or (not b.closed and b.slack == _ZERO):
        return MarginCertificate(False, _ZERO, 0.0, Fraction(0), True, slacks, used,
                                 f"squeeze {b.step}: the {b.end} end sits on a class boundary (a knife edge)", b)
    exact = False
    if check_exact and amap.deterministic:
        exact = _beyond_fails(amap, acts, b)
    return MarginCertificate(True, b.slack, b.slack_deg / 2, _lower_deg(b.slack), exact, slacks, used, "", b)


def _beyond_fails(amap, acts, b: Slack) -> bool:
    """Does the plan fail for errors just beyond the class margin in the
    binding pattern?  d_m = -sigma (eps + t) for squeezes m before the
    binding one, +sigma (eps + t) from it on, sigma = +1 when the binding end
    must not move down (then relative orientations of ends placed before and
    acted on from the binding squeeze on move by -(2 eps + 2t)); exact, with
    t an infinitesimal (a sign)."""
    step0 = b.step - 1                 # 0-based acting squeeze
    sigma = 1 if b.side == "down" else -1

    def sign_of(src, i):
        before_s = src < step0
        before_i = i < step0
        if before_s == before_i:
            return 0
        return -sigma                  # d_src - d_i = -sigma (2 eps + 2t)

    def same(s1, s2):
        return (s1 < step0) == (s2 < step0)

    _, ok, _, _ = _track(amap, acts, None, germ=(b.slack, sign_of, same))
    return not ok


def action_windows(cert: MarginCertificate, actions):
    """For each action, (down_deg, up_deg): how far it alone may move (the
    others as given) while every end keeps its class; None for no bound."""
    k = len(actions)
    down = [None] * k
    up = [None] * k
    for sl in cert.slacks:
        i, s = sl.step - 1, sl.src - 1
        # r = c + a_s - a_i: moving a_i up moves r down; moving a_s up moves r up
        if sl.side == "down":
            up[i] = sl.slack_deg if up[i] is None else min(up[i], sl.slack_deg)
            down[s] = sl.slack_deg if down[s] is None else min(down[s], sl.slack_deg)
        else:
            down[i] = sl.slack_deg if down[i] is None else min(down[i], sl.slack_deg)
            up[s] = sl.slack_deg if up[s] is None else min(up[s], sl.slack_deg)
    return list(zip(down, up))


# ---------------------------------------------------- non-monotone (states)

def _certify_states(amap, acts) -> MarginCertificate:
    """Lower bound of the margin for any map: every feature of the state
    (point masses, arc ends; a superset is kept: nothing is dropped) must
    keep its piece, two-sided; the final features must be point masses with
    one source and one orientation modulo T."""
    _R = RAMP
    if not amap.deterministic:
        # the propagation below follows single outcomes (p.fixed, ramps keep
        # their points): sound for deterministic maps only.  A non-deterministic
        # map with non-monotone extremes (the interval reading at some mu) gets
        # no certificate rather than a wrong one.
        return MarginCertificate(False, _ZERO, 0.0, Fraction(0), False,
                                 reason="no margin certificate for a non-deterministic map whose Gamma_1 or "
                                        "Gamma_2 is not monotone")
    T, copies = amap.period, amap.copies
    first = amap.image_full()
    if first.full:
        return MarginCertificate(False, _ZERO, 0.0, Fraction(0), False, reason="the first squeeze leaves every orientation")
    feats = [("p", x, 0) for x in first.points]
    arcs = [((a, 0), (b, 0)) for a, b in first.arcs]
    slacks = []
    g = amap.g
    det = amap.deterministic
    for i in range(1, len(acts)):
        pts_src = {(f[2]) for f in feats}
        if not arcs and len(pts_src) == 1 and _one_mod(feats, acts, T, copies):
            break
        a_i = acts[i]
        nf, na = [], []
        for _, c, s in feats:
            r = c + acts[s] - a_i
            p = g.piece_at(r)
            k = piece_index(g, p)
            slacks += _two_sided(amap, g, p, k, r, i, s, det, "point")
            if p.kind == _R:
                nf.append(("p", c, s))
            else:
                nf.append(("p", p.fixed, i))
        for (ca, sa), (cb, sb) in arcs:
            ra, rb = ca + acts[sa] - a_i, cb + acts[sb] - a_i
            pa, pb = g.piece_at(ra), g._piece_left_of(rb)
            ka, kb = piece_index(g, pa), piece_index(g, pb)
            slacks += _two_sided(amap, g, pa, ka, ra, i, sa, det, "arc start")
            slacks += _two_sided(amap, g, pb, kb, rb, i, sb, det, "arc end")
            n = len(g.pieces)
            kk = ka
            steps = 0
            while True:
                q = g.pieces[kk]
                lo_e = (ca, sa) if kk == ka else (q.start, i)
                hi_e = (cb, sb) if kk == kb else (q.end, i)
                if q.kind == _R:
                    na.append((lo_e, hi_e))
                else:
                    nf.append(("p", q.fixed, i))
                if kk == kb or steps > n:
                    break
                kk = (kk + 1) % n
                steps += 1
        # merge exact duplicates (same constant, same source)
        feats = []
        for f in nf:
            if not any(f[2] == h[2] and f[1] == h[1] for h in feats):
                feats.append(f)
        arcs = na
    if arcs:
        return MarginCertificate(False, _ZERO, 0.0, Fraction(0), False, slacks, [], "arcs remain")
    srcs = {f[2] for f in feats}
    if len(srcs) != 1 or not _one_mod(feats, acts, T, copies):
        return MarginCertificate(False, _ZERO, 0.0, Fraction(0), False, slacks, [],
                                 "the final orientations come from different squeezes (a knife edge)")
    if not slacks:
        return MarginCertificate(True, None, float(UNBOUNDED_DEG), Fraction(UNBOUNDED_DEG), False, [], [])
    b = _min_slack(slacks)
    if b.slack == _ZERO:
        return MarginCertificate(False, _ZERO, 0.0, Fraction(0), False, slacks, [],
                                 f"squeeze {b.step}: a {b.end} sits on a class boundary (a knife edge)", b)
    return MarginCertificate(True, b.slack, b.slack_deg / 2, _lower_deg(b.slack), False, slacks, [], "", b)


def _one_mod(feats, acts, T, copies):
    pos = [c + acts[s] for _, c, s in feats]
    return all(_period_eq(pos[0], p, T, copies) for p in pos[1:])


def _two_sided(amap, g, p, k, r, i, s, det, what):
    if not det:
        b0, b1 = _around(_cached_breaks(amap, g), r)
        return [_mk(i, s, what, "down", _measure(b0, r), False, k), _mk(i, s, what, "up", _measure(r, b1), False, k)]
    if p.full:
        return []
    return [_mk(i, s, what, "down", _measure(p.start, r), True, k), _mk(i, s, what, "up", _measure(r, p.end), False, k)]


# ------------------------------------------------------- typed (decimals)

def _deg_ball(q: Fraction, prec=128):
    """An arb ball of q degrees in radians."""
    with working_precision(prec, exactly=True):
        return to_ball(q) * pi_ball() / 180


def _ball_mod(x, prec=128):
    """x reduced to [0, 2 pi) (a ball; may straddle 0 when x is near 2 pi k)."""
    with working_precision(prec, exactly=True):
        tp = 2 * pi_ball()
        k = (x / tp).mid().floor()
        return x - tp * k


def _ang(o: Orientation, prec=128):
    return o._turn_ball(prec)


_BALLS = {}


def _sorted_balls(points, prec):
    """Angle balls in [0, 2 pi) of points sorted ccw from 0 (cached per list)."""
    key = (id(points), prec)
    hit = _BALLS.get(key)
    if hit is not None and hit[0] is points:
        return hit[1]
    if len(_BALLS) > 64:
        _BALLS.clear()
    bs = [_ang(p, prec) for p in points]
    _BALLS[key] = (points, bs)
    return bs


def _typed_locate(points, r, prec=128):
    """k with points[k] < r < points[k + 1] (cyclic; points sorted ccw
    from 0, Orientations, r a ball in about [0, 2 pi)), certified on balls
    by a binary search; None when r's ball meets one of them."""
    n = len(points)
    if n == 1:
        return 0
    bs = _sorted_balls(points, prec)
    lo, hi = 0, n            # find the last k with points[k] < r
    if r < bs[0]:
        return n - 1
    if not (r > bs[0]):
        return None
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if bs[mid] < r:
            lo = mid
        elif bs[mid] > r:
            hi = mid
        else:
            return None
    if lo + 1 < n and not (r < bs[lo + 1]):
        return None
    return lo


def _typed_piece(g, r, prec=128):
    """The index of the piece of g holding the ball r (certified), or None."""
    hit = _STARTS.get(id(g))
    if hit is None or hit[0] is not g:
        if len(_STARTS) > 64:
            _STARTS.clear()
        hit = _STARTS[id(g)] = (g, [p.start for p in g.pieces])
    return _typed_locate(hit[1], r, prec)


_STARTS = {}


def _typed_collapses(g_hi, p_lo, p_hi, k_hi, r_lo, r_hi, prec) -> bool:
    """:func:`hull_collapses` with the relative ends given as balls."""
    if p_lo.kind == RAMP or p_hi.kind == RAMP or p_lo.full or p_hi.full:
        return False
    F = p_lo.fixed
    if not p_hi.fixed == F:
        return False
    k = _typed_piece(g_hi, r_lo, prec)
    if k is None:
        return False
    ps = g_hi.pieces
    n = len(ps)
    q = ps[k]
    if k == k_hi:
        a = _ball_mod(r_lo - _ang(q.start, prec), prec)
        b = _ball_mod(r_hi - _ang(q.start, prec), prec)
        if not (a < b):
            return False                  # wraps round (or undecided): not a proof
    for step in range(n + 1):
        pc = ps[(k + step) % n]
        if pc.kind == RAMP or not pc.fixed == F:
            return False
        if (k + step) % n == k_hi:
            return True
    return False


def certify_typed(amap, degrees, prec: int = 128) -> MarginCertificate:
    """A certified lower bound of the margin of a plan given as exact decimal
    degrees (``Fraction``/``str``/int; the first may be anything), on arb
    balls only (module docstring).  Monotone deterministic or non-deterministic
    maps; the hull ends are tracked as for exact actions."""
    from .verify import as_action_map
    amap = as_action_map(amap)
    qs = [Fraction(str(d)) if not isinstance(d, Fraction) else d for d in degrees]
    if amap.period is None or not amap.monotone:
        return MarginCertificate(False, None, 0.0, Fraction(0), False,
                                 reason="typed plans are certified on monotone maps only")
    with working_precision(prec, exactly=True):
        return _typed(amap, qs, prec)


def _typed(amap, qs, prec):
    A = [_deg_ball(q, prec) for q in qs]
    first = amap.image_full()
    ends = hull_ends(amap, first)
    if ends is None:
        return MarginCertificate(True, None, float(UNBOUNDED_DEG), Fraction(UNBOUNDED_DEG), True)
    lo = (ends[0][0], 0, ends[0][1])
    hi = (ends[1][0], 0, ends[1][1])
    least = None
    det = amap.deterministic
    collapsed = False
    for i in range(1, len(qs)):
        if collapsed and (det or _pointwise(amap)):
            break
        new, rel, pcs = [], [], []
        for tag, e, g in (("lo", lo, amap.g_lo), ("hi", hi, amap.g_hi)):
            c, s, kind = e
            r = _ball_mod(_ang(c, prec) + A[s] - A[i], prec)
            k = _typed_piece(g, r, prec)
            if k is None:
                return MarginCertificate(False, Fraction(0), 0.0, Fraction(0), False,
                                         reason=f"squeeze {i + 1}: the {tag} end is not certified inside a piece")
            p = g.pieces[k]
            s0 = _ball_mod(r - _ang(p.start, prec), prec)
            s1 = _ball_mod(_ang(p.end, prec) - r, prec) if not p.full else None
            cands = []
            if not det:
                bs = _cached_breaks(amap, g)
                j = _typed_locate(bs, r, prec)
                if j is None:
                    return MarginCertificate(False, Fraction(0), 0.0, Fraction(0), False,
                                             reason=f"squeeze {i + 1}: the {tag} end is not certified inside a class")
                cands = [_ball_mod(r - _ang(bs[j], prec), prec), _ball_mod(_ang(bs[(j + 1) % len(bs)], prec) - r, prec)]
            elif p.kind == RAMP and not p.full:
                cands = [s0, s1]
            elif p.kind != RAMP:
                cands = [s0] if tag == "lo" else [s1]
            for v in cands:
                if not (v > 0):
                    return MarginCertificate(False, Fraction(0), 0.0, Fraction(0), False,
                                             reason=f"squeeze {i + 1}: no certified slack for the {tag} end")
                if least is None or v < least:
                    least = v
                elif not (v > least):
                    least = to_ball(min(float(v.lower()), float(least.lower())))
            rel.append(r)
            pcs.append((k, p))
            new.append(e if (p.kind == RAMP and not p.full) else (p.fixed, i, "closed"))
        lo, hi = new
        if _pointwise(amap):
            gc = amap.g_collapse
            kl, kh = _typed_piece(gc, rel[0], prec), _typed_piece(gc, rel[1], prec)
            collapsed = kl is not None and kh is not None and _typed_collapses(
                gc, gc.pieces[kl], gc.pieces[kh], kh, rel[0], rel[1], prec)
        else:
            collapsed = _typed_collapses(amap.g_hi, pcs[0][1], pcs[1][1], pcs[1][0], rel[0], rel[1], prec)
    if not collapsed:
        return MarginCertificate(False, Fraction(0), 0.0, Fraction(0), False,
                                 reason="the typed plan's hull does not collapse to one point (it does not orient robustly)")
    if least is None:
        return MarginCertificate(True, None, float(UNBOUNDED_DEG), Fraction(UNBOUNDED_DEG), False)
    half = least * 90 / pi_ball()           # degrees, halved
    lo_b = half.lower()
    m, e = lo_b.man_exp()
    q = Fraction(int(m)) * (Fraction(2) ** int(e))
    low = Fraction(int(q * 10 ** 6) - 1, 10 ** 6)
    low = max(low, Fraction(0))
    return MarginCertificate(low > 0, None, float(half.mid()), low, False)

