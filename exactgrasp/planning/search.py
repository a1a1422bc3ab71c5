"""Shortest sensorless plans by breadth-first search over exact states
(paper, section 3.2: Algorithms A and A'; docs/planning.md).

Nodes of the plan-search graph are states (sets of orientations the part may
be in, :class:`~exactgrasp.planning.state.State`, up to rotation); an edge is
a *class* of gripper angles that act alike on a node.  For a state with
features f (point masses, arc ends) and a map with piece starts t, the result
of an action phi changes combinatorially only where some f - phi crosses
some t, i.e. at phi = f - t: the class boundaries are exact differences of
breakpoints.  Each boundary is a class of its own (an end landing exactly on
a left-closed piece start), and so is each open arc between consecutive
boundaries, represented by its simplest rational direction
(:func:`~exactgrasp.planning.nice.nice_direction`).

Two searches:

* :func:`search_states` -- every class of every node, exact states.  For a
  step function (no ramps) the image of a state is the same, up to rotation,
  for every action of a class, so the search is complete and its first goal
  is a shortest plan (Algorithm A's setting; monotonicity is not used, so it
  also decides non-monotone maps).
* :func:`search_hulls` -- for a *monotone* map the smallest arc holding one
  period's copy of the state (its hull, with the kind of each end: a point
  mass or an open end) decides everything that matters: the hull of an image
  is the image of the hull's ends, and a state whose hull fits in a rotation
  of another's is at least as good.  Each level keeps only the
  non-dominated hulls (Algorithm A / A'): O(n) classes per hull, O(log n) per
  image, at most about 2n levels for polygons.

The hull search is sound (every plan it returns is verified exactly) but it
is not a proof of optimality: a state whose arc is longer than half the
period can hide a larger gap inside, and inside one class of a step-ramp map
the image still slides with phi (a ramp moves nothing).  The planner claims
optimality from the complete exact-state search, or, for monotone step
functions, from the interval lower bound of
:mod:`~exactgrasp.planning.intervals`.
"""
from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import networkx as nx

from ..mechanics.steps import RAMP
from ..numbers import Orientation
from ..numbers.orientation import ccw_between, display_measure_degrees, kept_sum, minus_turn, plain_rational as _plain_rational, OrderKey
from .nice import nice_direction
from .state import FULL, State

__all__ = ["Hull", "action_classes", "boundaries_redundant", "search_states",
           "search_hulls", "hulls_of", "hull_image", "SearchOutcome"]

_ZERO = Orientation(1, 0)


@dataclass
class SearchOutcome:
    """What a search found: the world-frame actions of a shortest plan found
    (None if none), whether the search proves there is none, the graph."""

    actions: list | None
    complete: bool           # every class was searched: the answer is exact
    graph: nx.DiGraph
    exhausted: bool = False  # the reachable graph was searched to the end without a goal
    levels: int = 0


# ----------------------------------------------------------------- classes

def reduce_mod(phi: Orientation, T: Orientation, copies: int) -> Orientation:
    """phi modulo the period T, in [0, T)."""
    if copies <= 1:
        return phi
    for _ in range(copies + 1):
        if phi < T:
            return phi
        phi = minus_turn(phi, T)
    return phi  # pragma: no cover


def _sorted_unique(xs):
    xs = sorted(xs)
    out = []
    for x in xs:
        if not out or not out[-1] == x:
            out.append(x)
    return out


def action_classes(feature_angles, starts, T: Orientation, copies: int, rep=None):
    """The classes of actions phi in [0, T) for a state with these feature
    angles, as ``(kind, lo, hi, phi)``: kind "at" (the single action phi =
    lo = hi, a boundary f - t) or "open" (the open arc (lo, hi), phi its
    simplest rational direction, or ``rep(lo, hi)`` when given)."""
    rep = nice_direction if rep is None else rep
    feats = _sorted_unique(reduce_mod(f, T, copies) for f in feature_angles)
    bnd = _sorted_unique(reduce_mod(f - t, T, copies) for f in feats for t in starts)
    if not bnd:
        return [("open", _ZERO, _ZERO, _ZERO)]
    out = []
    m = len(bnd)
    for i, b in enumerate(bnd):
        out.append(("at", b, b, b))
        nxt = bnd[i + 1] if i + 1 < m else (bnd[0] + T if copies > 1 else bnd[0])
        if m == 1 and copies <= 1:
            out.append(("open", b, b, nice_direction(b, b)))
        else:
            out.append(("open", b, nxt, rep(b, nxt)))
    return out


def _is_goal(state: State, copies: int) -> bool:
    return state.is_points() and len(state.points) == max(copies, 1)


# ------------------------------------------------------------ exact states

def boundaries_redundant(amap) -> bool:
    """Are the "at" classes (actions exactly on a class boundary) redundant?

    True for a step function (deterministic, no ramps): every state after
    the first squeeze is a set of point masses, and since each piece is
    left-closed (``piece_at`` is right-continuous), a point p with
    p - phi0 = t (a piece start) goes where it goes for phi slightly below
    phi0; so the image at a boundary phi0 is the image of the open class
    just below phi0, which is the same for every action of that class up to
    rotation.  Searching open classes only is then complete, and every
    action is a simple rational direction instead of an algebraic
    difference of breakpoints (of high degree on curved parts)."""
    return amap.deterministic and not amap.has_ramps


def search_states(amap, max_nodes: int = 20000, progress=None, open_only: bool | None = None,
                  max_depth: int | None = None) -> SearchOutcome:
    """Breadth-first search over exact states, every class of every node.

    ``amap`` is a :class:`~exactgrasp.planning.maps.DeterministicAction` or
    :class:`~exactgrasp.planning.maps.NondeterministicAction`.  The result's
    ``complete`` is True when the map is a step function (deterministic, no
    ramps) and the search ran to a goal or to exhaustion within ``max_nodes``.

    ``open_only``: act only inside open classes (None: exactly when the
    boundary classes are redundant, :func:`boundaries_redundant`, which
    keeps the search complete).  ``max_depth``: look for plans of at most
    this many squeezes (then stop, not complete)."""
    if open_only is None:
        open_only = boundaries_redundant(amap)
    G = nx.DiGraph()
    T, k = amap.period, amap.copies
    if T is None:
        G.add_node(0, label="S^1", depth=0, goal=False)
        return SearchOutcome(None, True, G, exhausted=True)
    exact_classes = amap.deterministic and not amap.has_ramps
    ids = {_StateKey(FULL.key()): 0}
    G.add_node(0, label=FULL.label(), depth=0, goal=False, points=0, arcs=0)
    first = amap.image_full()
    parent = {0: None}
    world = {0: FULL}
    queue = deque()

    def add(state, depth, src, cls, phi):
        key = _StateKey(state.key())
        if key in ids:
            nid = ids[key]
            G.add_edge(src, nid, **edge_attrs(cls, phi))
            return nid, False
        nid = len(ids)
        ids[key] = nid
        goal = _is_goal(state, k)
        G.add_node(nid, label=state.label(), depth=depth, goal=goal, points=len(state.points), arcs=len(state.arcs))
        G.add_edge(src, nid, **edge_attrs(cls, phi))
        parent[nid] = (src, phi)
        world[nid] = state
        queue.append((nid, depth))
        return nid, goal

    nid, goal = add(first, 1, 0, ("any", _ZERO, _ZERO, _ZERO), _ZERO)
    if goal:
        return SearchOutcome(_path(parent, nid), True, G, levels=1)
    if first.full:
        return SearchOutcome(None, exact_classes, G, exhausted=True, levels=1)
    while queue:
        src, depth = queue.popleft()
        if progress is not None:
            progress(depth, len(ids))
        if max_depth is not None and depth >= max_depth:
            return SearchOutcome(None, False, G, levels=depth)
        s = world[src]
        for cls in action_classes(s.feature_angles(), amap.starts, T, k):
            if open_only and cls[0] == "at":
                continue
            phi = cls[3]
            t = amap.image(s, phi)
            nid, goal = add(t, depth + 1, src, cls, phi)
            if goal:
                return SearchOutcome(_path(parent, nid), exact_classes, G, levels=depth + 1)
        if len(ids) > max_nodes:
            return SearchOutcome(None, False, G, levels=depth)
    return SearchOutcome(None, exact_classes, G, exhausted=True)


class _StateKey:
    """A state's rotation key for the search's table: hashed by the correctly
    rounded degrees of its lengths and gaps (a function of the exact values,
    so equal keys hash equal, and no difference of algebraic angles is built
    to hash it), compared exactly."""

    __slots__ = ("key", "_h")

    def __init__(self, key):
        self.key = key
        self._h = hash(tuple(_sig(v) for v in key))

    def __hash__(self):
        return self._h

    def __eq__(self, other):
        return self._h == other._h and self.key == other.key


def _sig(v):
    if isinstance(v, tuple):
        return tuple(_sig(u) for u in v)
    if isinstance(v, Orientation):
        return v.degrees()
    return v


def edge_attrs(cls, phi):
    kind, lo, hi, _ = cls
    return {"action": str(phi), "action_deg": phi.degrees(), "class": kind,
            "class_lo": str(lo), "class_hi": str(hi)}


def _path(parent, nid):
    acts = []
    while parent[nid] is not None:
        src, phi = parent[nid]
        acts.append(phi)
        nid = src
    return acts[::-1]


# ------------------------------------------------------------------ hulls

def cheap_rep(lo: Orientation, hi: Orientation) -> Orientation:
    """Some direction strictly inside the open ccw arc (lo, hi): the sum of the
    two direction vectors for arcs below 180 degrees (a positive combination
    lies inside the cone), else the simplest one."""
    if ccw_between(lo, hi, lo.plus_pi()) and not hi == lo.plus_pi() and not hi == lo:
        if lo.is_rational() and hi.is_rational():
            # scale to comparable lengths so the sum is near the bisector (display only)
            return Orientation._from_ints(lo.x + hi.x, lo.y + hi.y)
    return nice_direction(lo, hi)


class Hull:
    """One period's copy of a state reduced to its smallest arc: from ``lo``
    counter-clockwise to ``hi``, ``lc``/``hc`` whether the end is a point mass
    (closed) or an open end.  ``lo == hi`` with both closed is a single point."""

    __slots__ = ("lo", "hi", "lc", "hc", "_len")

    def __init__(self, lo, hi, lc, hc):
        self.lo, self.hi, self.lc, self.hc = lo, hi, lc, hc
        self._len = None

    @property
    def length(self) -> Orientation:
        if self._len is None:
            self._len = _ZERO if self.lo == self.hi else _sub(self.hi, self.lo)
        return self._len

    def is_point(self):
        return self.lo == self.hi

    def at_least_as_good(self, other: "Hull") -> bool:
        """self fits inside a rotation of other."""
        a, b = self.length, other.length
        if a == b:
            return (not self.lc or other.lc) and (not self.hc or other.hc)
        return a < b

    def to_state(self, T, copies) -> State:
        pts, arcs = [], []
        for j in range(max(copies, 1)):
            sh = T.times(j) if copies > 1 else _ZERO
            lo, hi = self.lo + sh, self.hi + sh
            if self.is_point():
                pts.append(lo)
                continue
            arcs.append((lo, hi))
            if self.lc:
                pts.append(lo)
            if self.hc:
                pts.append(hi)
        return State.make(pts, arcs)

    def label(self):
        if self.is_point():
            return f"{{{self.lo}}}"
        return f"{'[' if self.lc else '('}{self.lo}, {self.hi}{']' if self.hc else ')'}"

    def __repr__(self):
        return (f"Hull({'[' if self.lc else '('}{self.lo.degrees():.4f}, "
                f"{self.lo.degrees() + self.length.degrees():.4f}{']' if self.hc else ')'})")


def hulls_of(state: State, T, copies):
    """The non-dominated hulls of a T-invariant state: complements of its
    largest gaps between consecutive features."""
    f = state.features()
    m = len(f)
    per = m // max(copies, 1)
    if per == 0:
        return []
    starts = [t[1] for t in f]
    ends = [t[1] if t[0] == "p" else t[2] for t in f]
    closed_s = [t[0] == "p" for t in f]
    if per == 1:
        i = 0
        if f[0][0] == "p":
            return [Hull(starts[0], starts[0], True, True)]
        return [Hull(starts[0], ends[0], False, False)]
    gaps = []
    for i in range(m):
        j = (i + 1) % m
        gaps.append(_ZERO if ends[i] == starts[j] else starts[j] - ends[i])
    best = max(range(m), key=lambda i: _Key(gaps[i]))
    top = gaps[best]
    out = []
    for i in range(m):
        if gaps[i] == top:
            j = (i + 1) % m
            last = (i + per) % m
            out.append(Hull(starts[j], ends[last], closed_s[j], closed_s[last]))
    return non_dominated(out)


_Key = OrderKey   # numbers.orientation: ordered by < alone


def non_dominated(hulls):
    out = []
    for h in hulls:
        if any(o.at_least_as_good(h) for o in out):
            continue
        out = [o for o in out if not h.at_least_as_good(o)]
        out.append(h)
    return out


def hull_image(amap, h: Hull, phi: Orientation) -> Hull:
    """The hull of the image of a hull state under a monotone map.  For a
    non-deterministic map the lower end moves by Gamma_2 (the least outcome)
    and the upper end by Gamma_1 (the largest), so the result is the hull of
    every outcome the adversary can choose; a point mass at an end is moved
    by its exact outcome range (``amap.point_range``)."""
    g, g_hi = amap.g_lo, amap.g_hi
    rlo = h.lo - phi
    if h.is_point():
        v, w = amap.point_range(rlo)
        if v == w:
            u = kept_sum(v, phi)
            return Hull(u, u, True, True)
        return Hull(kept_sum(v, phi), kept_sum(w, phi), True, True)
    if h.lc:
        lo, lc = amap.point_range(rlo)[0], True
        if g.piece_at(rlo).kind == RAMP and lo == rlo:
            lc = True
    else:
        p = g.piece_at(rlo)
        lo, lc = (rlo, False) if p.kind == RAMP else (p.fixed, True)
    rhi = h.hi - phi
    if h.hc:
        hi, hc = amap.point_range(rhi)[1], True
    else:
        q = g_hi._piece_left_of(rhi)
        hi, hc = (rhi, False) if q.kind == RAMP else (q.fixed, True)
    if lo == hi:
        u = kept_sum(lo, phi)
        return Hull(u, u, True, True)
    return Hull(kept_sum(lo, phi), kept_sum(hi, phi), lc, hc)


def _sub(a: Orientation, b: Orientation) -> Orientation:
    """a - b; integer directions on the fast path (no re-validation), a kept
    pair otherwise (nothing is built)."""
    if not (_plain_rational(a) and _plain_rational(b)):
        return a - b
    ax, ay, bx, by = a.x, a.y, b.x, b.y
    if type(ax) is int and type(ay) is int and type(bx) is int and type(by) is int:
        return Orientation._from_ints(ax * bx + ay * by, ay * bx - ax * by)
    return a - b


def _add(a: Orientation, b: Orientation) -> Orientation:
    if not (_plain_rational(a) and _plain_rational(b)):
        return kept_sum(a, b)
    ax, ay, bx, by = a.x, a.y, b.x, b.y
    if type(ax) is int and type(ay) is int and type(bx) is int and type(by) is int:
        return Orientation._from_ints(ax * bx - ay * by, ax * by + ay * bx)
    return a + b


def _rotation_point(vals):
    """Index of the smallest value of a list that is a rotation of a sorted list."""
    lo, hi = 0, len(vals) - 1
    if not vals[hi] < vals[lo]:
        return 0
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if vals[lo] < vals[mid]:
            lo = mid
        else:
            hi = mid
    return hi


def _det_candidates(g, h: Hull, T, copies, open_only=False):
    """(class, image hull) for every action class of a hull under a
    deterministic monotone map, by one sweep over the gripper angle: for an end
    e, phi = e - t_i runs through the piece starts t_i in decreasing order, so
    each end's boundaries come sorted (a rotation found by bisection) and the
    piece holding e - phi is known without a search (i at the boundary, i - 1
    after it).  A ramp leaves a point where it is, a step moves it to
    fixed + phi: no other arithmetic."""
    ps = g.pieces
    n = len(ps)
    ends = [("lo", h.lo)] if h.is_point() else [("lo", h.lo), ("hi", h.hi)]
    lists = {}
    for tag, e in ends:
        vals = [_sub(e, p.start) for p in reversed(ps)]          # increasing cyclically; index j <-> piece n-1-j
        r = _rotation_point(vals)
        lists[tag] = [(vals[(r + j) % n], n - 1 - ((r + j) % n)) for j in range(n)]
    # merge the sorted lists into groups of equal phi
    groups = []
    ia = {tag: 0 for tag in lists}
    while True:
        best = None
        for tag, lst in lists.items():
            if ia[tag] < n:
                v = lst[ia[tag]][0]
                if best is None or v < best:
                    best = v
        if best is None:
            break
        grp = {}
        for tag, lst in lists.items():
            if ia[tag] < n and lst[ia[tag]][0] == best:
                grp[tag] = lst[ia[tag]][1]
                ia[tag] += 1
        groups.append((best, grp))
    cur = {tag: (lst[-1][1] - 1) % n for tag, lst in lists.items()}
    m = len(groups)
    point = h.is_point()
    best = []            # non-dominated (length, lc, hc, cls, pieces) of this hull's classes
    diff_cache = {}

    def consider(cls, il, ih, phi):
        if point:
            out_pairs.append((cls, _img_point(ps[il], h.lo, phi)))
            return
        pl, ph = ps[il], ps[ih]
        if pl.kind != RAMP and ph.kind != RAMP:
            key = (il, ih)
            L = diff_cache.get(key)
            if L is None:
                L = diff_cache[key] = _ZERO if pl.fixed == ph.fixed else _sub(ph.fixed, pl.fixed)
            lc = hc = True
        else:
            hh = _img_hull(pl, ph, h, phi)
            L, lc, hc = hh.length, hh.lc, hh.hc
        for b in best:
            if _tuple_good(b[0], b[1], b[2], L, lc, hc):
                return
        best[:] = [b for b in best if not _tuple_good(L, lc, hc, b[0], b[1], b[2])]
        best.append((L, lc, hc, cls, il, ih, phi))

    out_pairs = []
    for gi, (phi, grp) in enumerate(groups):
        at = {tag: grp.get(tag, cur[tag]) for tag in lists}
        in_period = copies <= 1 or phi < T
        if in_period and not open_only:
            if point:
                consider(("at", phi, phi, phi), at["lo"], None, phi)
            else:
                left_hi = (grp["hi"] - 1) % n if "hi" in grp else cur["hi"]
                consider(("at", phi, phi, phi), at["lo"], at["hi"] if h.hc else left_hi, phi)
        for tag, i in grp.items():
            cur[tag] = (i - 1) % n
        if in_period:
            nxt = groups[gi + 1][0] if gi + 1 < m else groups[0][0]
            rep = cheap_rep(phi, nxt)
            cls = ("open", phi, nxt, rep)
            consider(cls, cur["lo"], None if point else cur["hi"], rep)
    if point:
        return out_pairs
    return [(b[3], _img_hull(ps[b[4]], ps[b[5]], h, b[6])) for b in best]


def _tuple_good(a, alc, ahc, b, blc, bhc):
    """(a, alc, ahc) fits inside a rotation of (b, blc, bhc) (Hull.at_least_as_good)."""
    if a == b:
        return (not alc or blc) and (not ahc or bhc)
    return a < b


def _img_point(p, e, phi):
    v = e if p.kind == RAMP else _add(p.fixed, phi)
    return Hull(v, v, True, True)


def _img_hull(pl, ph, h, phi):
    if pl.kind == RAMP:
        lo, lc = h.lo, h.lc
    else:
        lo, lc = _add(pl.fixed, phi), True
    if ph.kind == RAMP:
        hi, hc = h.hi, h.hc
    else:
        hi, hc = _add(ph.fixed, phi), True
    if lo == hi:
        return Hull(lo, lo, True, True)
    return Hull(lo, hi, lc, hc)


def search_hulls(amap, max_levels: int | None = None, progress=None, open_only: bool | None = None) -> SearchOutcome:
    """Level-by-level search over non-dominated hulls (monotone maps only).

    Returns the actions of the shortest plan among the classes' actions; for
    a step function the classes are exact and the plan is optimal.
    ``open_only``: act only inside open classes (never on a class boundary),
    the search for plans with a positive margin (docs/planning.md, "Margins");
    for a step function this loses nothing (:func:`boundaries_redundant`;
    None, the default: open classes only exactly then).
    Plans of at most ``max_levels`` squeezes are looked for."""
    if not amap.monotone:
        raise ValueError("search_hulls needs a monotone map")
    if open_only is None:
        open_only = boundaries_redundant(amap)
    g, T, k = amap.g_lo, amap.period, amap.copies
    G = nx.DiGraph()
    G.add_node(0, label="S^1", depth=0, goal=False)
    if T is None:
        return SearchOutcome(None, True, G, exhausted=True)
    # the hull search is fast but not a proof of optimality (module docstring)
    exact_classes = False
    first = amap.image_full()
    if first.full:
        return SearchOutcome(None, True, G, exhausted=True, levels=1)
    n = len(g.pieces)
    max_levels = max_levels or (4 * n + 8)
    frontier = []
    for h in hulls_of(first, T, k):
        nid = G.number_of_nodes()
        G.add_node(nid, label=h.label(), depth=1, goal=h.is_point(), measure_deg=h.length.degrees())
        G.add_edge(0, nid, **edge_attrs(("any", _ZERO, _ZERO, _ZERO), _ZERO))
        frontier.append((h, nid, [_ZERO]))
    seen = [h for h, _, _ in frontier]
    for level in range(1, max_levels + 1):
        frontier_by_id = {nid: h for h, nid, _ in frontier}
        for h, nid, acts in frontier:
            if h.is_point():
                return SearchOutcome(acts, exact_classes, G, levels=level)
        if level == max_levels:
            break
        if progress is not None:
            progress(level, G.number_of_nodes())
        cands = []
        for h, nid, acts in frontier:
            if amap.deterministic:
                pairs = _det_candidates(g, h, T, k, open_only)
            else:
                feats = [h.lo] if h.is_point() else [h.lo, h.hi]
                pairs = [(cls, hull_image(amap, h, cls[3]))
                         for cls in action_classes(feats, amap.starts, T, k, rep=cheap_rep)
                         if not (open_only and cls[0] == "at")]
            for cls, h2 in pairs:
                if any(o.at_least_as_good(h2) for o in seen):
                    continue
                cands.append((h2, nid, acts + [cls[3]], cls))
        keep = non_dominated([c[0] for c in cands])
        # the kept ones act with the simplest rational angle of their class when
        # that is as good (always for step functions: the image only rotates)
        for i, c in enumerate(cands):
            if c[3][0] != "open" or not any(c[0] is h2 for h2 in keep):
                continue
            phi = nice_direction(c[3][1], c[3][2])
            h3 = hull_image(amap, frontier_by_id[c[1]], phi)
            if h3.at_least_as_good(c[0]):
                keep = [h3 if h2 is c[0] else h2 for h2 in keep]
                cands[i] = (h3, c[1], c[2][:-1] + [phi], (c[3][0], c[3][1], c[3][2], phi))
        if not keep:
            return SearchOutcome(None, exact_classes, G, exhausted=True, levels=level)
        nxt = []
        for h2 in keep:
            for c in cands:
                if c[0] is h2:
                    nid2 = G.number_of_nodes()
                    G.add_node(nid2, label=h2.label(), depth=level + 1, goal=h2.is_point(),
                               measure_deg=h2.length.degrees())
                    G.add_edge(c[1], nid2, **edge_attrs(c[3], c[3][3]))
                    nxt.append((h2, nid2, c[2]))
                    break
        seen = non_dominated(seen + keep)
        frontier = nxt
    return SearchOutcome(None, False, G, levels=max_levels)


def search_hulls_margin(amap, max_levels: int, width: int = 32, progress=None, frontier: dict | None = None,
                        budget: int = 20000):
    """The hull search aiming for margin (monotone maps; docs/planning.md,
    "Margins"): every action is near the middle of an *open* class, and each
    level keeps the Pareto front of (hull, least class width so far) -- a
    hull that fits in a rotation of another and has a wider least class
    dominates it -- capped at ``width`` entries (the widest first).  Stops at
    the first level with a point hull and returns the plan with the widest
    least class there.  Sound (the plan is verified and its margin certified
    by the caller) but not complete: a lower bound on the best margin.
    ``budget``: at most this many hull images in all (then it stops with
    what it has)."""
    if not amap.monotone:
        raise ValueError("search_hulls_margin needs a monotone map")
    T, k = amap.period, amap.copies
    G = nx.DiGraph()
    if T is None:
        return SearchOutcome(None, True, G, exhausted=True)
    first = amap.image_full()
    if first.full:
        return SearchOutcome(None, True, G, exhausted=True, levels=1)
    top = None                    # "infinitely wide": no class bounds the plan yet
    front = [(h, top, [_ZERO]) for h in hulls_of(first, T, k)]
    for level in range(1, max_levels + 1):
        done = [f for f in front if f[0].is_point()]
        if done:
            best = max(done, key=lambda f: WKey(f[1]))
            if frontier is None:
                return SearchOutcome(best[2], False, G, levels=level)
            frontier[level] = best[2]
            front = [f for f in front if not f[0].is_point()]
            if not front:
                return SearchOutcome(best[2], False, G, levels=level)
        if level == max_levels:
            break
        if progress is not None:
            progress(level, len(front))
        cands = []
        for h, w, acts in front:
            feats = [h.lo, h.hi]
            for cls in action_classes(feats, amap.starts, T, k, rep=cheap_rep):
                if cls[0] != "open":
                    continue
                budget -= 3
                if budget < 0:
                    return SearchOutcome(None, False, G, levels=level)
                for phi, cw in spread_actions(cls[1], cls[2]):
                    h2 = hull_image(amap, h, phi)
                    w2 = cw if w is None or cw < w else w
                    cands.append((h2, w2, acts + [phi]))
        # Pareto front: drop a candidate when another fits inside it and is at least as wide
        cands.sort(key=lambda c: WKey(c[1]), reverse=True)
        keep = []
        for c in cands:
            if any(o[0].at_least_as_good(c[0]) and not WKey(o[1]) < WKey(c[1]) for o in keep):
                continue
            keep.append(c)
        if len(keep) > width:       # keep the extremes and an even spread between them
            step = (len(keep) - 1) / (width - 1)
            keep = [keep[round(j * step)] for j in range(width)]
        if not keep:
            return SearchOutcome(None, False, G, exhausted=True, levels=level)
        front = keep
    return SearchOutcome(None, False, G, levels=max_levels)


def spread_actions(lo: Orientation, hi: Orientation):
    """Actions inside the open class (lo, hi), each with twice its distance
    to the nearer class end (the width of the centred window it leaves, in
    degrees, for ranking only): the simplest rational direction of the class and the simplest
    ones on either side of it (small integers, so that sums of actions stay
    small along a plan)."""
    m = nice_direction(lo, hi)
    out = [(m, _twice_nearer(lo, m, hi))]
    for a, b in ((lo, m), (m, hi)):
        if not a == b:
            q = nice_direction(a, b)
            if not (q == lo or q == hi):
                out.append((q, _twice_nearer(lo, q, hi)))
    return out


def _twice_nearer(lo, phi, hi) -> float:
    """Twice the distance from phi to the nearer end of (lo, hi), in degrees,
    each distance correctly rounded from angle enclosures
    (:func:`~exactgrasp.numbers.orientation.display_measure_degrees`: a
    function of the exact values, so equal widths rank equal).  It only
    ranks the beam of :func:`search_hulls_margin`, a heuristic: the plan
    chosen is verified and its margin certified exactly afterwards, so no
    difference of algebraic angles is built (or tied exactly) here."""
    return 2 * min(display_measure_degrees(lo, phi), display_measure_degrees(phi, hi))


class WKey:
    """Order of class widths, None standing for unbounded."""

    __slots__ = ("o",)

    def __init__(self, o):
        self.o = o

    def __lt__(self, other):
        if self.o is None:
            return False
        if other.o is None:
            return True
        return self.o < other.o
