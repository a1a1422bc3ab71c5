"""A proven upper bound on the class margin of every k-squeeze plan of a
monotone deterministic step-ramp map (docs/planning.md, "Margins", "An upper
bound with ramps"; paper, section 3.2, Algorithm A').

The class-margin certificate (:mod:`~exactgrasp.planning.margin`) asks, at
every squeeze i >= 2, that the virtual hull ``[x, y]`` (relative to a_i) keep
a slack of 2 eps from its class boundaries: the lower end on a step class
``[S, S')`` at ``x >= S + 2 eps``, the upper end on a step class at
``y <= S' - 2 eps``, an end on a ramp class inside the ramp with 2 eps to
spare on both sides; the next virtual hull is ``[Gamma(x), Gamma(y)]`` (a
step moves an end to its fixed point, a ramp leaves it), and the last squeeze
collapses the hull into a run of steps with one fixed point.

*Levels with ramps.*  With E = 4 eps, let ``Y_1`` be the widest run of steps
with one fixed point, minus E, and ``Y_{m+1}`` the supremum of ``y - x`` over
*admissible* pairs (x an admissible lower end, y an admissible upper end,
``x <= y < x + T``) whose image ``Gamma(y) - Gamma(x)`` is at most ``Y_m``.
*Lemma.*  A virtual hull that m more squeezes can take to one point with
every slack at least E/2 has length at most ``Y_m``.  *Proof.* By induction
on m: such a hull, at its squeeze, is itself an admissible pair, and its
image is a virtual hull that m - 1 more squeezes collapse, so it is at most
``Y_{m-1}``; for m = 1 the hull must sit in a run of steps with one fixed
point, E/2 inside each end.  (Dropping conditions -- the inner slacks of a
ramp, and that a ramp class must be the ramp holding the real end -- only
enlarges the suprema.)  *Theorem.*  The hull after the first squeeze has a
length ``L_1`` independent of a_1; if ``L_1 > Y_{k-1}(E)`` no k-squeeze plan
has a class margin of E/4 or more.  For a step function ``Y_m`` is the step
functions' level ``X_m`` minus E, so the bound is the one the bisection of
:func:`~exactgrasp.planning.robust.best_step_plan` proves.

Every quantity is a certified integer enclosure (2^64 times radians,
:mod:`~exactgrasp.planning.intervals`); each supremum is over-estimated and
``L_1`` under-estimated, so "``L_1 > Y_{k-1}``" on the enclosures proves it
exactly; nothing is decided by a float.
"""
from __future__ import annotations

import math

from ..mechanics.steps import RAMP
from .intervals import ENCLOSURE_BITS, RampLift, hull_length_lo

__all__ = ["ramp_margin_infeasible", "ramp_margin_upper_deg", "MAX_PIECES"]

#: maps with more pieces per period than this are not bounded (the levels cost O(k N^2))
MAX_PIECES = 400


def _lift_of(amap):
    """The :class:`~exactgrasp.planning.intervals.RampLift` of a map (cached on the map), or None when the
    bound does not apply (not deterministic and monotone, no ramp, a full
    piece, the period does not divide the pieces, too many pieces)."""
    hit = getattr(amap, "_margin_ramp_lift", False)
    if hit is not False:
        return hit
    out = None
    ps = amap.g.pieces
    if (amap.deterministic and amap.monotone and amap.period is not None and amap.copies >= 1
            and any(p.kind == RAMP for p in ps) and not any(p.full for p in ps) and len(ps) % amap.copies == 0
            and len(ps) // amap.copies <= MAX_PIECES):
        try:
            out = RampLift(amap)
        except ValueError:
            out = None
    try:
        amap._margin_ramp_lift = out
    except AttributeError:  # pragma: no cover - a map without a __dict__
        pass
    return out


def _levels(lift, k: int, E: int):
    """Over-estimates (integers, 2^64 rad) of Y_1 .. Y_{k-1} for window E (module docstring)."""
    eh = E // 2                            # rounding E/2 down only weakens the slack conditions
    N, r = lift.N, lift.r
    s, f, ramp = lift.s, lift.f, lift.ramp
    T_hi = _period_hi(lift)
    neg = None
    # Y_1: runs of steps with one fixed point (exact equality of the fixed points)
    y1 = neg
    for p in range(r, r + N):
        if ramp(p):
            continue
        j = p
        F = lift.ps[p % lift.n].fixed
        while True:
            w = s(j + 1)[1] - s(p)[0] - 2 * eh
            y1 = w if y1 is None else max(y1, w)
            if j + 1 >= p + N - 1 or ramp(j + 1) or not lift.ps[(j + 1) % lift.n].fixed == F:
                break
            j += 1
    if y1 is None or y1 < 0:
        return []
    out = [min(y1, T_hi)]
    # a ramp class holds its end with E/2 to spare on both sides: it must be E wide (permissive: on the
    # enclosures); a step class may be virtual (the end beyond it), so any step qualifies
    ok_lo = {}
    ok_hi = {}
    for p in range(r, r + 3 * N):
        ok_lo[p] = not ramp(p) or s(p + 1)[1] - s(p)[0] >= 2 * eh
        ok_hi[p] = ok_lo[p]
    for _ in range(k - 2):
        X = out[-1]
        best = None
        for p in range(r, r + N):
            if not ok_lo[p]:
                continue
            rp = ramp(p)
            sp = s(p)
            g_p = s(p + 1)[1] - eh if rp else f(p)[1]        # the largest image of an admissible lower end
            for q in range(p, p + 2 * N):     # a class may lie up to a turn beyond its end (ccw slacks)
                rq = ramp(q)
                if q > p and (s(q)[0] if rq else f(q)[0]) - g_p > X:
                    # every upper end in q or beyond has an image at least Gamma(S_q) (Gamma is monotone):
                    # no later pair fits
                    break
                if not ok_hi[q]:
                    continue
                if not rp and not rq:
                    if p != q and f(q)[0] - f(p)[1] > X:
                        continue
                    w = s(q + 1)[1] - sp[0] - 2 * eh
                elif rp and not rq:
                    if p == q:
                        continue
                    xmin = max(sp[0] + eh, f(q)[0] - X)
                    if xmin > s(p + 1)[1] - eh:
                        continue
                    w = s(q + 1)[1] - eh - xmin
                elif not rp and rq:
                    ymax = min(s(q + 1)[1] - eh, f(p)[1] + X)
                    if ymax < s(q)[0] + eh:
                        continue
                    w = ymax - sp[0] - eh
                else:
                    w = min(X, s(q + 1)[1] - sp[0] - 2 * eh)
                if w < 0:
                    continue                  # no x <= y with both ends admissible
                if best is None or w > best:
                    best = w
        if best is None or best < 0:
            return out
        out.append(min(best, T_hi))
    return out


def _period_hi(lift):
    """An upper enclosure of the period T (2 pi / copies)."""
    copies = lift.n // lift.N
    return -((-lift.tp[1]) // copies)


def ramp_margin_infeasible(amap, k: int, E: int) -> bool:
    """True when it is proven that no k-squeeze plan has class windows all at
    least E (2^-64 rad units), i.e. a class margin of E/4 or more (module
    docstring); False when not proven.  None when the bound does not apply."""
    lift = _lift_of(amap)
    if lift is None or k < 2:
        return None
    L1 = hull_length_lo(amap, amap.image_full())
    if L1 is None or L1 <= 0:
        return None
    ys = _levels(lift, k, E)
    if len(ys) < k - 1:
        return True                       # a level is empty: not even one admissible hull
    return L1 > ys[k - 2]


def ramp_margin_upper_deg(amap, k: int, rel: float = 1e-6):
    """A proven upper bound (float degrees, rounded up) on the class margin
    of every k-squeeze plan of a monotone deterministic step-ramp map, by a
    bisection on E of :func:`ramp_margin_infeasible` (each E decided on the
    enclosures); None when the bound does not apply or proves nothing."""
    lift = _lift_of(amap)
    if lift is None or k < 2:
        return None
    if ramp_margin_infeasible(amap, k, 1):
        return 0.0                        # pragma: no cover - a shortest plan exists, so E = 0+ is feasible
    hi = max(lift.s(p + 1)[1] - lift.s(p)[0] for p in range(lift.r, lift.r + lift.N)) + 2
    if not ramp_margin_infeasible(amap, k, hi):
        return None
    lo = 1
    while hi - lo > max(1, int(lo * rel)):
        mid = (lo + hi) // 2 if hi < 8 * lo else int(math.isqrt(lo * hi))
        mid = min(max(mid, lo + 1), hi - 1)
        if ramp_margin_infeasible(amap, k, mid):
            hi = mid
        else:
            lo = mid
    # hi proven infeasible: no plan has class margin >= hi / 4 (rad * 2^-64); in degrees, rounded up
    return hi / 2.0 ** ENCLOSURE_BITS / 4 * 180 / math.pi * (1 + 1e-12)


# ------------------------------------------- plans that aim for the bound

def _float_levels(lift, k: int, E: float):
    """:func:`_levels` in float64 radians (a guide for :func:`ramp_margin_plan`; decides nothing)."""
    sc = 2.0 ** ENCLOSURE_BITS
    ys = _levels(lift, k, int(E * sc))
    return [y / sc for y in ys]


def ramp_margin_plan(amap, k: int, E: float):
    """Propose a k-squeeze plan whose class windows are all about E radians
    or more, by pushing the virtual hull forward through the levels of
    :func:`_levels`: at squeeze i the hull is placed in the pair of classes
    (lower end, upper end) whose image fits the level of the squeezes left,
    at the middle of the placements allowed.  Float64 throughout: the
    caller certifies and verifies the plan exactly (a plan proposed here is
    only printed when the exact certificate says it is better).  Returns
    (actions as radians, classes as piece-index pairs) or None."""
    from .margin import hull_ends
    lift = _lift_of(amap)
    if lift is None:
        return None
    sc = 2.0 ** ENCLOSURE_BITS
    ys = _float_levels(lift, k, E)
    if len(ys) < k - 1:
        return None
    n, N, r = lift.n, lift.N, lift.r
    S = {}

    def s(i):
        v = S.get(i)
        if v is None:
            lo, hi = lift.s(i)
            v = S[i] = (lo + hi) / 2 / sc
        return v

    def f(i):
        lo, hi = lift.f(i)
        return (lo + hi) / 2 / sc

    ramp = lift.ramp
    ends = hull_ends(amap, amap.image_full())
    if ends is None:
        return None
    lo_w = ends[0][0].angle_ball(64).mid()
    lo_w = float(lo_w)
    L = ends[1][0].degrees() - ends[0][0].degrees()
    L = math.radians(L % 360.0)
    hi_w = lo_w + L
    eh = E / 2
    acts, classes = [0.0], []
    for i in range(2, k + 1):
        m = k - i                              # squeezes left after this one
        Y = ys[m - 1] if m >= 1 else 0.0
        L = hi_w - lo_w
        best = None
        for p in range(r, r + n):
            rp = ramp(p)
            for q in range(p, p + N):
                rq = ramp(q)
                if m == 0:
                    if rp or rq or any(ramp(t) or not lift.ps[t % n].fixed == lift.ps[p % n].fixed
                                       for t in range(p, q + 1)):
                        continue
                xa, xb = s(p) + eh, (s(p + 1) - eh if rp else s(q + 1) - eh - L)
                if rq:
                    xa = max(xa, s(q) + eh - L)
                    xb = min(xb, s(q + 1) - eh - L)
                else:
                    xb = min(xb, s(q + 1) - eh - L)
                if m >= 1:
                    if not rp and not rq:
                        if f(q) - f(p) > Y:
                            continue
                    elif rp and not rq:
                        xa = max(xa, f(q) - Y)
                    elif not rp and rq:
                        xb = min(xb, f(p) + Y - L)
                    elif L > Y:
                        continue
                if xb < xa:
                    continue
                if best is None or xb - xa > best[0]:
                    best = (xb - xa, p, q, (xa + xb) / 2)
        if best is None:
            return None
        _, p, q, x = best
        a = lo_w - x
        acts.append(a)
        classes.append((p % n, q % n))
        lo_w = (x if ramp(p) else f(p)) + a
        hi_w = (x + L if ramp(q) else f(q)) + a
    return acts, classes
