"""Plans for an uncertain friction coefficient: one plan that orients the part
for *every* mu of a closed range [LO, HI] under deterministic friction
(beyond the paper; docs/planning.md, "Uncertain friction").

The set-valued map is :class:`~exactgrasp.mechanics.friction_range.FrictionRangeMap`:
for every mu in the range a start theta ends in the arc
``[Gamma_2(theta), Gamma_1(theta)]`` between its Gamma_d(HI) and Gamma_d(LO)
outcomes.  The hull of the orientations possible for *some* mu is pushed
through the plan with Gamma_2 (lower end) and Gamma_1 (upper end), as for
non-deterministic friction.  The plan is done when, at some squeeze, that
whole hull lies in one step of Gamma_d(HI) (a run of steps with one fixed
point): such a step lies in one step of Gamma_d(mu) for every mu <= HI
(docs/planning.md proves it), so for each mu the part ends at one
orientation, and squeezes after that keep it one.  The final orientation
may move with mu (a smooth part's stops are ends of F(mu), which move with
mu); ``final_range`` bounds it.

:func:`plan_mu_range` is the front door; :class:`MuRangeAction` is the map
the planner's searches, verification and margin certificate work on
(``g_collapse`` = Gamma_d(HI) tells them when the hull has collapsed for
every mu).
"""
from __future__ import annotations

from dataclasses import dataclass

from ..mechanics.friction_range import FrictionRangeMap, MuRange
from ..mechanics.steps import RAMP
from ..numbers import Orientation
from ..numbers.orientation import OrderKey
from .maps import NondeterministicAction
from .state import FULL, State

__all__ = ["MuRangeAction", "range_map", "plan_mu_range", "verify_range", "RangeVerification"]

_ZERO = Orientation(1, 0)


def range_map(hull, mu_range, reading: str = "path", gamma=None) -> FrictionRangeMap:
    """The set-valued map of a deterministic reading over ``mu_range`` (a
    :class:`~exactgrasp.mechanics.friction_range.MuRange`, ``"LO..HI"`` or
    a pair)."""
    from ..mechanics import frictional_orientations, grasp_function
    r = MuRange.of(mu_range)
    gamma = grasp_function(hull) if gamma is None else gamma
    F_lo = frictional_orientations(hull, r.lo)
    F_hi = F_lo if r.hi == r.lo else frictional_orientations(hull, r.hi)
    return FrictionRangeMap(gamma, F_lo, F_hi, r, reading)


class MuRangeAction(NondeterministicAction):
    """A :class:`FrictionRangeMap` as a planner map (module docstring)."""

    is_mu_range = True

    def __init__(self, rmap: FrictionRangeMap):
        super().__init__(rmap)
        self.rmap = rmap
        self.mu_range = rmap.mu_range
        self.g_collapse = rmap.gamma_hi
        self.g_bottom = rmap.gamma_lo
        # a class boundary also wherever the collapse test against Gamma_d(HI) changes
        self.starts = list(self.starts) + [p.start for p in self.g_collapse.pieces if not p.full]

    def collapses(self, lo: Orientation, hi: Orientation, hi_open: bool) -> bool:
        """Does the relative arc [lo, hi] lie in one run of steps of
        Gamma_d(HI) with one fixed point (``hi_open``: hi itself excluded)?"""
        from .margin import hull_collapses, piece_index
        g = self.g_collapse
        if len(g.pieces) == 1 and g.pieces[0].full:
            return False
        p_lo = g.piece_at(lo)
        p_hi = g._piece_left_of(hi) if (hi_open and not lo == hi) else g.piece_at(hi)
        return hull_collapses(g, p_lo, p_hi, piece_index(g, p_hi), lo, hi)

    def state_collapses(self, state: State, phi: Orientation) -> bool:
        """Does the squeeze at phi collapse the state, for every mu (some hull
        of one period's copy inside one step run of Gamma_d(HI))?"""
        from .search import hulls_of
        if state.full:
            return False
        for h in hulls_of(state, self.period, self.copies):
            if self.collapses(h.lo - phi, h.hi - phi, not h.hc):
                return True
        return False

    def verify_actions(self, actions, start: State = FULL):
        return verify_range(self, actions, start)


@dataclass(frozen=True)
class RangeVerification:
    """``ok``: for every mu in the range every start ends at one orientation
    modulo the period; ``collapsed_at``: the squeeze (1-based) whose image is
    one orientation for every mu; ``final``: the orientation when it is the
    same for every mu, else None; ``final_range``: (lo, hi), an exact arc
    holding every final orientation (every mu); ``states``: the orientations
    possible for some mu after each squeeze."""

    ok: bool
    final: Orientation | None
    states: tuple
    reason: str = ""
    collapsed_at: int | None = None
    final_range: tuple | None = None


def verify_range(amap: MuRangeAction, actions, start: State = FULL) -> RangeVerification:
    """Exact verification of a plan for every mu of the range (module
    docstring): the state of every orientation possible for some mu is
    pushed through the plan exactly; the plan orients when before some
    squeeze that state lies in one step run of Gamma_d(HI), or when it ends
    as one orientation modulo the period."""
    from .search import hulls_of
    from .verify import as_orientation
    if amap.period is None:
        return RangeVerification(False, None, (), "the map is a single full ramp: the part behaves like a disk")
    s = start
    states = []
    at = None
    for i, a in enumerate(actions):
        a = as_orientation(a)
        if at is None and i > 0 and amap.state_collapses(s, a):
            at = i + 1
        s = amap.image(s, a)
        states.append(s)
    k = max(amap.copies, 1)
    hs = [] if s.full else hulls_of(s, amap.period, amap.copies)
    rng = None
    if hs:
        h = min(hs, key=lambda hh: _Key(hh.length))
        rng = (h.lo, h.hi)
    if s.is_points() and len(s.points) == k:
        final = min(s.points)
        return RangeVerification(True, final, tuple(states), "", at or len(actions), (final, final))
    if at is not None:
        return RangeVerification(True, None, tuple(states), "", at, rng)
    return RangeVerification(False, None, tuple(states), "no squeeze puts every orientation possible for some mu "
                             "into one step of Gamma_d(HI)")


_Key = OrderKey   # numbers.orientation: ordered by < alone


def search_range(amap: MuRangeAction, max_levels: int | None = None, progress=None, open_only: bool = True):
    """Level-by-level search over the hulls of the orientations possible for
    some mu (Gamma_2 moves the lower end, Gamma_1 the upper end, as
    :func:`~exactgrasp.planning.search.hull_image`), non-dominated hulls
    only; a hull is a goal when some action class puts it into one step run
    of Gamma_d(HI).  Among the goal classes the widest open one is taken (its
    centre is then chosen by the margin step).  Sound, not complete."""
    import networkx as nx
    from ..numbers.orientation import display_measure_degrees
    from .nice import nice_direction
    from .search import (SearchOutcome, cheap_rep, edge_attrs, non_dominated, action_classes, hull_image,
                         hulls_of)
    T, k = amap.period, amap.copies
    G = nx.DiGraph()
    G.add_node(0, label="S^1", depth=0, goal=False)
    if T is None:
        return SearchOutcome(None, True, G, exhausted=True)
    first = amap.image_full()
    if first.full:
        return SearchOutcome(None, False, G, exhausted=True, levels=1)
    if first.is_points() and len(first.points) == max(k, 1):
        return SearchOutcome([_ZERO], False, G, levels=1)
    n = len(amap.g_lo.pieces) + len(amap.g_hi.pieces)
    max_levels = max_levels or (2 * n + 8)
    frontier = []
    for h in hulls_of(first, T, k):
        nid = G.number_of_nodes()
        G.add_node(nid, label=h.label(), depth=1, goal=False, measure_deg=h.length.degrees())
        G.add_edge(0, nid, **edge_attrs(("any", _ZERO, _ZERO, _ZERO), _ZERO))
        frontier.append((h, nid, [_ZERO]))
    seen = [h for h, _, _ in frontier]
    for level in range(1, max_levels + 1):
        if progress is not None:
            progress(level, G.number_of_nodes())
        goal = None
        cands = []
        for h, nid, acts in frontier:
            feats = [h.lo] if h.is_point() else [h.lo, h.hi]
            for cls in action_classes(feats, amap.starts, T, k, rep=cheap_rep):
                if open_only and cls[0] == "at":
                    continue
                phi = cls[3]
                if amap.collapses(h.lo - phi, h.hi - phi, not h.hc):
                    w = 0.0 if cls[0] == "at" else display_measure_degrees(cls[1], cls[2]) if not \
                        cls[1] == cls[2] else 360.0
                    if goal is None or w > goal[0]:
                        goal = (w, nid, acts, cls)
                    continue
                cands.append((hull_image(amap, h, phi), nid, acts + [phi], cls))
        if goal is not None:
            _, nid, acts, cls = goal
            phi = cls[3]
            if cls[0] == "open" and not cls[1] == cls[2]:
                nice = nice_direction(cls[1], cls[2])
                phi = nice
            nid2 = G.number_of_nodes()
            G.add_node(nid2, label="one orientation for every mu", depth=level + 1, goal=True, measure_deg=0.0)
            G.add_edge(nid, nid2, **edge_attrs((cls[0], cls[1], cls[2], phi), phi))
            return SearchOutcome(acts + [phi], False, G, levels=level)
        cands = [c for c in cands if not any(o.at_least_as_good(c[0]) for o in seen)]
        keep = non_dominated([c[0] for c in cands])
        if not keep:
            return SearchOutcome(None, False, G, exhausted=True, levels=level)
        nxt = []
        for h2 in keep:
            for c in cands:
                if c[0] is h2:
                    nid2 = G.number_of_nodes()
                    G.add_node(nid2, label=h2.label(), depth=level + 1, goal=False, measure_deg=h2.length.degrees())
                    G.add_edge(c[1], nid2, **edge_attrs(c[3], c[3][3]))
                    nxt.append((h2, nid2, c[2]))
                    break
        seen = non_dominated(seen + keep)
        frontier = nxt
    return SearchOutcome(None, False, G, levels=max_levels)


def range_result(amap: MuRangeAction, max_levels=None, progress=None):
    """The planner's answer for a friction range (a PlanResult; called by
    :func:`~exactgrasp.planning.plan`): no plan proven when Gamma_d(HI) has
    no step; refused (undecided) when the extreme maps are not monotone;
    else the range hull search, the plan verified for every mu
    (:func:`verify_range`) and, as a cross-check, by the ordinary exact
    verifier at mu = LO and mu = HI."""
    from ..errors import ExactGraspError
    from .planner import PlanResult
    from .status import NO_PLAN_TEXT, NoPlanKind
    from .verify import verify_plan
    period_deg = 360.0 / amap.copies if amap.copies else 0.0
    base = dict(period=amap.period, period_deg=period_deg, map=amap)
    algorithm = ("friction-range hull search: the hull of the orientations possible for some mu in the range "
                 "(Gamma_2 moves the lower end, Gamma_1 the upper end) until one step of Gamma_d(HI) holds it")
    if not amap.g_collapse.steps():
        return PlanResult(False, reason=NO_PLAN_TEXT[NoPlanKind.RANGE_TOP], proven=True, algorithm="none", **base)
    if amap.period is None:
        return PlanResult(False, reason=NO_PLAN_TEXT[NoPlanKind.DISK], proven=True, algorithm="none", **base)
    if not amap.monotone:
        return PlanResult(False, reason=NO_PLAN_TEXT[NoPlanKind.RANGE_LITERAL], proven=False, algorithm="none",
                          **base)
    out = search_range(amap, max_levels=max_levels, progress=progress, open_only=True)
    if out.actions is None:
        out2 = search_range(amap, max_levels=max_levels, progress=progress, open_only=False)
        if out2.actions is not None:
            out = out2
    if out.actions is None:
        if out.levels == 1 and out.exhausted:
            why = NO_PLAN_TEXT[NoPlanKind.RANGE_SPREAD]
        elif out.exhausted:
            why = NO_PLAN_TEXT[NoPlanKind.HULL_STALLS]
        else:
            why = NO_PLAN_TEXT[NoPlanKind.BUDGET]
        return PlanResult(False, reason=why, proven=False, algorithm=algorithm, graph=out.graph, **base)
    note = ""
    if len(out.actions) > 1:
        # the margin-aware search of the same length (actions near class middles); keep the larger margin
        from .margin import certify_margin
        alt = search_range_margin(amap, max_levels=len(out.actions) - 1)
        if alt.actions is not None and len(alt.actions) <= len(out.actions) and verify_range(amap, alt.actions).ok:
            c0, c1 = certify_margin(amap, out.actions), certify_margin(amap, alt.actions)
            better = c1.ok and (not c0.ok or c1.slack is None or (c0.slack is not None and c0.slack < c1.slack))
            if better or len(alt.actions) < len(out.actions):
                out = alt
                note = "plan from the margin-aware friction-range search (same length; not proven the largest margin)"
    ver = verify_range(amap, out.actions)
    if note:
        out.graph = _path_graph(amap, out.actions, ver)
    if not ver.ok:  # pragma: no cover - never print an unverified plan
        raise ExactGraspError(f"internal error: the friction-range plan does not verify ({ver.reason})")
    for g in (amap.g_bottom, amap.g_collapse):
        if not verify_plan(g, out.actions).ok:  # pragma: no cover - the range argument is a proof
            raise ExactGraspError("internal error: the friction-range plan fails at an end of the range")
    n_act = len(out.actions)
    optimal = n_act == 1
    why = ("proven: one squeeze" if optimal else
           "not proven optimal: shortest found by the friction-range hull search (one action per class)")
    return PlanResult(True, actions=list(out.actions), final=ver.final, optimal=optimal, verified=True,
                      algorithm=algorithm, optimality=why, graph=out.graph, states=ver.states, margin_note=note,
                      **base)


def plan_mu_range(hull, mu_range, reading: str = "path", gamma=None, **kw):
    """One plan for every mu of ``mu_range`` (deterministic friction, the
    given reading), with its certified margin: a
    :class:`~exactgrasp.planning.PlanResult` whose ``map`` is the
    :class:`MuRangeAction` (``map.mu_range``)."""
    from .planner import plan
    return plan(range_map(hull, mu_range, reading, gamma), **kw)


def final_range(result):
    """(lo, hi): an exact arc holding the final orientation of every mu (lo ==
    hi when it does not depend on mu), or None without a plan."""
    if not result.feasible:
        return None
    rv = verify_range(result.map, result.actions)
    return rv.final_range


def search_range_margin(amap: MuRangeAction, max_levels: int | None = None, width: int = 24, budget: int = 12000,
                        progress=None):
    """The range hull search aiming for margin (as
    :func:`~exactgrasp.planning.search.search_hulls_margin`): actions near the
    middle of *open* classes, each level keeping the Pareto front of (hull,
    least class width so far); the goal is the first level where some open
    class puts a hull into one step run of Gamma_d(HI), and of those the
    widest is returned.  Sound, not complete; None when none is found."""
    from .search import SearchOutcome, WKey, spread_actions, action_classes, hull_image, hulls_of, cheap_rep
    import networkx as nx
    T, k = amap.period, amap.copies
    G = nx.DiGraph()
    if T is None:
        return SearchOutcome(None, True, G, exhausted=True)
    first = amap.image_full()
    if first.full:
        return SearchOutcome(None, False, G, exhausted=True, levels=1)
    n = len(amap.g_lo.pieces) + len(amap.g_hi.pieces)
    max_levels = max_levels or (2 * n + 8)
    front = [(h, None, [_ZERO]) for h in hulls_of(first, T, k)]
    for level in range(1, max_levels + 1):
        if progress is not None:
            progress(level, len(front))
        cands, goals = [], []
        for h, w, acts in front:
            for cls in action_classes([h.lo, h.hi], amap.starts, T, k, rep=cheap_rep):
                if cls[0] != "open":
                    continue
                budget -= 3
                if budget < 0:
                    return SearchOutcome(None, False, G, levels=level)
                for phi, cw in spread_actions(cls[1], cls[2]):
                    w2 = cw if w is None or cw < w else w
                    if amap.collapses(h.lo - phi, h.hi - phi, not h.hc):
                        goals.append((w2, acts + [phi]))
                    else:
                        cands.append((hull_image(amap, h, phi), w2, acts + [phi]))
        if goals:
            best = max(goals, key=lambda gl: WKey(gl[0]))
            return SearchOutcome(best[1], False, G, levels=level)
        cands.sort(key=lambda c: WKey(c[1]), reverse=True)
        keep = []
        for c in cands:
            if any(o[0].at_least_as_good(c[0]) and not WKey(o[1]) < WKey(c[1]) for o in keep):
                continue
            keep.append(c)
        if len(keep) > width:
            step = (len(keep) - 1) / (width - 1)
            keep = [keep[round(j * step)] for j in range(width)]
        if not keep:
            return SearchOutcome(None, False, G, exhausted=True, levels=level)
        front = keep
    return SearchOutcome(None, False, G, levels=max_levels)


@dataclass(frozen=True)
class MarginAtMu:
    """The best certified margin found at one mu (deterministic friction):
    ``margin_lower_deg`` (a certified rational lower bound in degrees, for
    the exact actions and the printed decimals; 0 when only knife-edge plans
    were found), the plan's ``length``, the shortest length found, and the
    seconds it took."""

    mu: object
    feasible: bool
    length: int
    shortest: int
    margin_lower_deg: object
    seconds: float


def margin_against_mu(hull, mus, reading: str = "path", extra: int = 2, gamma=None, max_levels: int = 400,
                      progress=None):
    """For each mu (exact rationals): the best certified margin over the
    default plan and the margin frontier of lengths shortest .. shortest +
    ``extra`` (:func:`~exactgrasp.planning.robust.frontier`).  The curve the
    docs plot against mu up to mu* = mu_disk (docs/planning.md)."""
    import time
    from fractions import Fraction
    from ..mechanics import deterministic_map, frictional_orientations, grasp_function
    from .planner import plan
    from .robust import frontier
    from .verify import as_action_map
    gamma = grasp_function(hull) if gamma is None else gamma
    out = []
    for mu in mus:
        t0 = time.perf_counter()
        m = as_action_map(deterministic_map(gamma, frictional_orientations(hull, mu), reading))
        r = plan(m, max_levels=max_levels)
        if not r.feasible:
            out.append(MarginAtMu(mu, False, 0, 0, Fraction(0), time.perf_counter() - t0))
            continue
        best, blen = (r.margin_lower_deg or Fraction(0)), r.length
        if extra > 0 and m.monotone:
            for row in frontier(m, r.length, r.length + extra):
                low = min(row.certificate.lower_deg, row.typed_lower_deg) if row.certificate.ok else Fraction(0)
                if low > best:
                    best, blen = low, row.length
        out.append(MarginAtMu(mu, True, blen, r.length, Fraction(best), time.perf_counter() - t0))
        if progress is not None:
            progress(len(out), len(mus))
    return out


def _path_graph(amap, actions, ver):
    """The plan as a path graph: each node the hull of the orientations
    possible for some mu after that squeeze (exact labels)."""
    import networkx as nx
    from .search import edge_attrs, hulls_of
    G = nx.DiGraph()
    G.add_node(0, label="S^1", depth=0, goal=False)
    for d, (a, st) in enumerate(zip(actions, ver.states), 1):
        hs = [] if st.full else hulls_of(st, amap.period, amap.copies)
        label = "S^1" if not hs else hs[0].label()
        goal = ver.collapsed_at is not None and d >= ver.collapsed_at
        G.add_node(d, label=label, depth=d, goal=goal)
        G.add_edge(d - 1, d, **edge_attrs(("any", a, a, a) if d == 1 else ("at", a, a, a), a))
    return G
