"""The box-placement planner of the proof of Theorem 3 (paper, section 3.3),
implemented as the paper states it, then checked exactly.

Backward chaining over intervals: Theta_1 is the largest "step in the
non-shaded portion of Gamma_n" (an interval every start of which has the
single outcome b); Theta_{j+1} is the longest interval found by placing a
box of width |Theta_j| with its bottom-left corner at the start of a step or
ramp of Gamma_1 (the interval [u, v) from that start whose image under
Gamma_1 is shorter than |Theta_j|), or with its top-right corner at the end
of a step or ramp of Gamma_2 (the interval [v, w) ending there whose image
under Gamma_2 is shorter), until |Theta_N| >= T.  The plan squeezes so that
the current uncertainty lies in Theta_N, then in Theta_{N-1}, ...  The
paper's images use one map per placement; the true image of an interval
under Gamma_n is [Gamma_2(lo), Gamma_1(hi)] (docs/paper-claims.md), so
:func:`box_placement_plan` reports whether its plan survives exact
verification against every outcome.
"""
from __future__ import annotations

from dataclasses import dataclass

from ..mechanics.steps import RAMP
from ..numbers import Orientation
from ..numbers.orientation import ccw_between
from .maps import NondeterministicAction
from .verify import verify_plan

__all__ = ["BoxPlan", "box_placement_plan"]

_ZERO = Orientation(1, 0)


@dataclass
class BoxPlan:
    intervals: list            # Theta_1, Theta_2, ... as (start, end) relative arcs
    actions: list              # the plan (world gripper angles)
    complete: bool             # the chain reached |Theta_N| >= T
    verified: bool             # the plan orients the part against every outcome (exact)
    reason: str = ""


def _d(a, b):
    return _ZERO if a == b else b - a


def _lt(a: Orientation, b: Orientation) -> bool:
    return a < b


def _first_box(nmap):
    """Largest interval on which Gamma_1 and Gamma_2 are one step with the same fixed point."""
    best = None
    for p in nmap.upper.pieces:
        if p.kind == RAMP:
            continue
        for q in nmap.lower.pieces:
            if q.kind == RAMP or not q.fixed == p.fixed:
                continue
            s = p.start if ccw_between(q.start, p.start, q.end) else q.start
            e = p.end if ccw_between(q.start, p.end, q.end) or p.end == q.end else q.end
            if not (ccw_between(p.start, s, p.end) and ccw_between(q.start, s, q.end)):
                continue
            if s == e:
                continue
            if best is None or _lt(_d(best[0], best[1]), _d(s, e)):
                best = (s, e)
    return best


def _bottom_left(g, u, L):
    """Longest [u, v) with sup Gamma_1 - Gamma_1(u) < L (g = Gamma_1), scanning pieces from u."""
    base = g(u)
    ps = g.pieces
    i = ps.index(g.piece_at(u))
    v = u
    n = len(ps)
    for k in range(n):
        p = ps[(i + k) % n]
        if p.kind == RAMP:
            lim = base + L                       # v < base + L on a ramp
            if ccw_between(p.start if k else u, lim, p.end) and not lim == (p.start if k else u):
                return u, lim
            if not _lt(_d(base, _left_value(g, p.end)), L):
                return u, lim if ccw_between(u, lim, p.end) else p.end
            v = p.end
        else:
            if not _lt(_d(base, p.fixed), L):
                return u, v
            v = p.end
    return u, v


def _left_value(g, x):
    q = g._piece_left_of(x)
    return x if q.kind == RAMP else q.fixed


def _top_right(g, w, L):
    """Longest [v, w) with Gamma_2(w^-) - inf Gamma_2 < L (g = Gamma_2), scanning pieces back from w."""
    top = _left_value(g, w)
    ps = g.pieces
    i = ps.index(g._piece_left_of(w))
    v = w
    n = len(ps)
    for k in range(n):
        p = ps[(i - k) % n]
        if p.kind == RAMP:
            lim = top - L
            if ccw_between(p.start, lim, v) and not lim == p.start:
                return lim, w
            v = p.start
        else:
            if not _lt(_d(p.fixed, top), L):
                return v, w
            v = p.start
    return v, w


def box_placement_plan(nmap, max_boxes: int = 200) -> BoxPlan:
    """The paper's box placement for a non-deterministic map (module docstring)."""
    amap = NondeterministicAction(nmap)
    T, k = amap.period, amap.copies
    if T is None:
        return BoxPlan([], [], False, False, "F is the whole circle: no step")
    first = _first_box(nmap)
    if first is None:
        return BoxPlan([], [], False, False, "Gamma_n has no non-shaded step")
    boxes = [first]
    up, lo = nmap.upper, nmap.lower
    # the last box is the whole period: it can follow Theta_j when everything,
    # squeezed once, fits in Theta_j (its hull: the period minus the largest gap)
    from .search import hulls_of
    img_all = amap.image_full()
    all_len = None if img_all.full else min((h.length for h in hulls_of(img_all, T, k)), key=_Len)
    while True:
        s, e = boxes[-1]
        L = _d(s, e)
        if all_len is not None and _lt(all_len, L):
            break
        cand = []
        for p in up.pieces:
            cand.append(_bottom_left(up, p.start, L))
        for p in lo.pieces:
            cand.append(_top_right(lo, p.end, L))
        cand = [ab for ab in cand if k <= 1 or _lt(_d(*ab), T)]
        if not cand:
            return BoxPlan(boxes, [], False, False, "no box shorter than the period")
        best = max(cand, key=lambda ab: _Len(_d(*ab)))
        if not _lt(L, _d(*best)):
            return BoxPlan(boxes, [], False, False, "no longer box: the chain stalls below the period")
        boxes.append(best)
        if len(boxes) > max_boxes:
            return BoxPlan(boxes, [], False, False, "too many boxes")
    # forward: squeeze once (any angle), then put the uncertainty's hull at the
    # left end of Theta_{N-1}, ..., Theta_1 in turn
    actions = [_ZERO]
    state = img_all
    for j in range(len(boxes) - 1, -1, -1):
        hs = hulls_of(state, T, k)
        if not hs:
            break
        h = min(hs, key=lambda hh: _Len(hh.length))
        if h.is_point():
            break
        phi = h.lo - boxes[j][0]
        actions.append(phi)
        state = amap.image(state, phi)
    ver = verify_plan(amap, actions)
    return BoxPlan(boxes, actions, True, ver.ok, "" if ver.ok else ver.reason)


class _Len:
    __slots__ = ("o",)

    def __init__(self, o):
        self.o = o

    def __lt__(self, other):
        return self.o < other.o

    def __gt__(self, other):
        return other.o < self.o

    def __eq__(self, other):
        return self.o == other.o
