"""The planner's front door: :func:`plan` (paper, section 3.2; docs/planning.md).

It picks the search for the map and states how exact the answer is:

* a monotone step function (polygons at zero friction): Algorithm A with
  its interval lower bound (:mod:`~exactgrasp.planning.intervals`), which
  proves the plan shortest (or proves that none exists);
* another monotone map (polygons and curved parts at zero friction, deterministic
  friction when Gamma_d is monotone): Algorithms A and A', the hull search
  over exact action classes (fast); for a step function with few pieces the
  plan is then certified (or shortened) by the complete exact-state search,
  which proves it optimal;
* a non-monotone map (the literal reading can give one): the hull argument
  (Algorithms A and A' assume Gamma monotone) is dropped and the search runs
  over exact states, every class of every node; complete for step functions;
* a non-deterministic map (set-valued Gamma_n): the hull search with the
  adversary's extremes Gamma_2 (lower end) and Gamma_1 (upper end) when both
  are monotone, else the exact-state search with the adversary taking every
  outcome: a *guaranteed* plan.

No plan is *proven* impossible only when squeezing maps every orientation to
a set holding all orientations (a disk; F the whole circle; the interval
reading, whose outcome arcs cover every step), or when the complete search
is exhausted.
Every plan returned has been verified by
:func:`~exactgrasp.planning.verify.verify_plan`.
"""
from __future__ import annotations

from dataclasses import dataclass, field

from ..errors import ExactGraspError
from ..numbers import Orientation
from .intervals import applies, interval_plan, ramp_lower_bound
from .search import search_hulls, search_states
from .status import NO_PLAN_TEXT, MarginKind, Method, NoPlanKind, PlanStatus
from .verify import as_action_map, verify_plan

__all__ = ["PlanResult", "plan", "NoPlanReason"]


class NoPlanReason:
    """The rendered texts of :class:`~exactgrasp.planning.status.NoPlanKind` (kept for callers that show them)."""

    DISK = NO_PLAN_TEXT[NoPlanKind.DISK]
    NO_STEP = NO_PLAN_TEXT[NoPlanKind.NO_STEP]
    EVERYTHING = NO_PLAN_TEXT[NoPlanKind.EVERYTHING]
    HULL_STALLS = NO_PLAN_TEXT[NoPlanKind.HULL_STALLS]
    STALLED = NO_PLAN_TEXT[NoPlanKind.STALLED]
    EXHAUSTED = NO_PLAN_TEXT[NoPlanKind.EXHAUSTED]
    BUDGET = NO_PLAN_TEXT[NoPlanKind.BUDGET]


_KIND_OF = {NO_PLAN_TEXT[k]: k for k in NO_PLAN_TEXT}


@dataclass
class PlanResult:
    """A plan and how exact it is (STYLE: results say how exact they are).

    ``actions``: gripper angles (world frame, exact Orientations) of the
    squeezes; ``final``: the orientation every start ends at, in [0, T);
    ``optimal``: proven shortest; ``verified``: checked by pushing every start
    through the exact map; ``feasible`` False comes with ``reason`` and
    ``proven`` (whether the non-existence is proven)."""

    feasible: bool
    actions: list = field(default_factory=list)
    final: Orientation | None = None
    period: Orientation | None = None
    period_deg: float = 0.0
    optimal: bool = False
    verified: bool = False
    algorithm: str = ""
    optimality: str = ""
    reason: str = ""
    proven: bool = False
    graph: object = None
    states: tuple = ()
    map: object = None
    lower_bound: int | None = None      # the proven minimum number of squeezes, when a certificate gives one
    widths_deg: tuple = ()              # Algorithm A's widths W_1, W_2, ... (display)
    margin: object = None               # MarginCertificate of the exact actions (None: margins not computed)
    typed_degrees: tuple = ()           # the printed decimal degrees (Fractions), safe within the margin
    typed_lower_deg: object = None      # certified lower bound (Fraction, degrees) of the typed plan's margin
    margin_note: str = ""               # how the margin was optimised (and how close to the best it is)
    best_margin_upper_deg: float | None = None  # proven: no plan of this length has a larger class margin
    proven_up_to: int | None = None     # no plan (with the asked margin) of at most this many squeezes, proven
    knife_edge_length: int | None = None  # a shorter plan exists only on class boundaries (margin 0); not printed
    open_plan: list | None = field(default=None, repr=False)  # a longer plan inside open classes, when one was found

    @property
    def status(self) -> PlanStatus:
        if self.feasible:
            return PlanStatus.FEASIBLE
        return PlanStatus.INFEASIBLE if self.proven else PlanStatus.UNDECIDED

    @property
    def kind(self) -> NoPlanKind:
        """Why there is no plan (NoPlanKind.NONE for a plan)."""
        if self.feasible:
            return NoPlanKind.NONE
        return _KIND_OF.get(self.reason, NoPlanKind.MARGIN if "margin" in self.reason else NoPlanKind.BUDGET)

    @property
    def length(self) -> int:
        return len(self.actions) if self.feasible else 0

    @property
    def actions_deg(self):
        """Degrees to type: the certified short decimals when margins were
        computed, else the exact actions' angles rounded to floats."""
        if self.typed_degrees:
            return [float(q) for q in self.typed_degrees]
        return [a.degrees() for a in self.actions]

    # ------------------------------------------------------------ margins
    @property
    def margin_kind(self):
        c = self.margin
        if c is None:
            return None
        if not c.ok:
            return MarginKind.ZERO
        if c.slack is None:
            return MarginKind.UNBOUNDED
        return MarginKind.EXACT if c.exact else MarginKind.LOWER_BOUND

    @property
    def margin_deg(self):
        return None if self.margin is None else (self.margin.margin_deg if self.margin.ok else 0.0)

    @property
    def margin_lower_deg(self):
        """A certified rational lower bound (degrees) of the margin of both
        the exact actions and the printed decimals."""
        if self.margin is None:
            return None
        lo = self.margin.lower_deg if self.margin.ok else 0
        if self.typed_lower_deg is not None:
            lo = min(lo, self.typed_lower_deg)
        return lo


def plan(m, max_nodes: int = 20000, max_levels: int | None = None, progress=None, method: str = "auto",
         certify_pieces: int = 12, certify_nodes: int = 4000, margin: bool = True) -> PlanResult:
    """A shortest sensorless plan for a grasp map.

    Parameters
    ----------
    m : StepRampFunction or NondeterministicMap
        Gamma (zero friction), Gamma_d (deterministic friction) or Gamma_n.
    max_nodes, max_levels : int
        Search budgets (exact-state search / hull search).
    progress : callable(level, nodes) or None
        Called as the search advances (the CLI draws a progress bar).
    method : "auto", "interval", "hulls" or "states"
        Force a search (tests compare them).  "auto" uses Algorithm A with
        its interval lower bound (:mod:`~exactgrasp.planning.intervals`)
        wherever that certificate applies (monotone step functions: polygons
        at zero friction), which proves the plan shortest.

    margin : bool
        Aim for margin (default): keep the shortest length, move the actions
        to the centres of their safe windows (for step functions: the class
        sequence with the largest margin, :mod:`~exactgrasp.planning.robust`),
        certify the margin and pick safe short decimals to print.

    Returns
    -------
    PlanResult

    Raises
    ------
    ValueError
        For an unknown ``method``.
    """
    r = _plan(m, max_nodes, max_levels, progress, method, certify_pieces, certify_nodes, verify=not margin)
    if margin and r.feasible:
        from .robust import add_margin
        add_margin(r)
        r = _avoid_knife_edge(r)
    return r


def _avoid_knife_edge(r: PlanResult) -> PlanResult:
    """A shortest plan that exists only on class boundaries has margin zero:
    it works for the exact angles alone (a knife edge, not a plan a robot
    can run).  When the search also found a longer plan inside open classes
    and that plan has a certified positive margin, return it instead, and
    say so: ``optimal`` False, ``knife_edge_length`` the shorter length."""
    from dataclasses import replace
    from .robust import add_margin
    longer = getattr(r, "open_plan", None)
    if longer is None or (r.margin is not None and r.margin.ok):
        return r
    ver = verify_plan(r.map, longer)
    if not ver.ok:  # pragma: no cover - the search verified it already
        return r
    r2 = replace(r, actions=list(longer), final=ver.final, states=ver.states, optimal=False,
                 margin=None, typed_degrees=(), typed_lower_deg=None, margin_note="", best_margin_upper_deg=None)
    add_margin(r2)
    if r2.margin is None or not r2.margin.ok:
        return r
    k, k2 = len(r.actions), len(r2.actions)
    r2.optimality = (f"shortest plan with a positive margin found: a {k}-squeeze plan exists, but it acts on class "
                     f"boundaries (margin 0: it works for the exact angles only); " + r.optimality)
    r2.margin_note = (f"the {k}-squeeze plan is a knife edge; this {k2}-squeeze plan has a certified margin"
                      + ("; " + r2.margin_note if r2.margin_note else ""))
    r2.knife_edge_length = k
    r2.open_plan = None
    return r2


def _plan(m, max_nodes, max_levels, progress, method, certify_pieces, certify_nodes, verify=True) -> PlanResult:
    method = Method.parse(method).value
    amap = as_action_map(m)
    if getattr(amap, "is_mu_range", False):   # one plan for every mu of a range (planning/mu_range.py)
        from .mu_range import range_result
        return range_result(amap, max_levels, progress)
    period_deg = 360.0 / amap.copies if amap.copies else 0.0
    base = dict(period=amap.period, period_deg=period_deg, map=amap)
    if amap.period is None:
        return PlanResult(False, reason=NoPlanReason.DISK, proven=True, algorithm="none", **base)
    if not amap.has_steps:
        return PlanResult(False, reason=NoPlanReason.NO_STEP, proven=True, algorithm="none", **base)
    use_hulls = method == "hulls" or (method == "auto" and amap.monotone)
    if amap.image_full().full:
        return PlanResult(False, reason=NoPlanReason.EVERYTHING, proven=True, algorithm="none", **base)
    exact_ok = amap.deterministic and not amap.has_ramps
    if method in ("auto", "interval") and not applies(amap):
        return _interval_result(amap, progress, base, verify)
    if method == "interval":
        raise ValueError(f"the interval certificate does not apply: {applies(amap)}")
    if use_hulls:
        out = _open_first(amap, lambda **kw: search_hulls(amap, max_levels=max_levels, progress=progress, **kw),
                          lambda L: search_hulls(amap, max_levels=L, progress=progress, open_only=False))
        if not amap.deterministic:
            algorithm = ("guaranteed-plan hull search against the friction adversary (Gamma_2 moves the lower end, "
                         "Gamma_1 the upper end)")
        else:
            algorithm = ("A (step function, hull search)" if not amap.has_ramps
                         else "A' (step-ramp function, hull search)")
        if exact_ok and (out.actions is None or len(out.actions) > 1) and len(amap.g.pieces) <= certify_pieces:
            # certify (or improve) with the complete exact-state search
            ex = search_states(amap, max_nodes=min(max_nodes, certify_nodes))
            if ex.complete and (ex.actions is not None or ex.exhausted):
                out = ex
                algorithm += "; certified by the exact-state search over every class"
    else:
        out = _open_first(amap, lambda **kw: search_states(amap, max_nodes=max_nodes, progress=progress, **kw),
                          lambda L: search_states(amap, max_nodes=max_nodes, progress=progress, open_only=False,
                                                  max_depth=L))
        if not amap.deterministic:
            algorithm = "exact-state search against the friction adversary (guaranteed plans)"
        else:
            algorithm = ("exact-state search (the map is not monotone: the hull argument of Algorithms A and A' "
                         "is dropped)" if not amap.monotone else "exact-state search")
    if out.actions is None:
        if out.complete and out.exhausted:
            return PlanResult(False, reason=NoPlanReason.EXHAUSTED, proven=True, algorithm=algorithm,
                              graph=out.graph, **base)
        why = NoPlanReason.HULL_STALLS if use_hulls and out.exhausted else NoPlanReason.BUDGET
        return PlanResult(False, reason=why, proven=False, algorithm=algorithm, graph=out.graph, **base)
    ver = verify_plan(amap, out.actions)
    if not ver.ok:  # pragma: no cover - a bug in a search: never print an unverified plan
        raise ExactGraspError(f"internal error: the plan found does not verify ({ver.reason})")
    lower = None
    if len(out.actions) > 1 and amap.deterministic and amap.has_ramps and amap.monotone:
        lower, _ = ramp_lower_bound(amap)
    n_act = len(out.actions)
    # classes with every boundary (piece starts, fixed points, ends of F): the exact-state search and the
    # non-deterministic hull search; the deterministic hull sweep uses piece starts only (complete without ramps)
    depth2_complete = (not use_hulls) or (not amap.deterministic) or (not amap.has_ramps)
    if n_act == 1:
        optimal, why = True, "proven: one squeeze (no squeeze at all leaves every orientation possible)"
    elif lower is not None and lower == n_act:
        optimal, why = True, OPTIMALITY_RAMPS
    elif out.complete:
        optimal, why = True, ("proven: breadth-first search over every exact action class (complete for step "
                              "functions, where an action on a class boundary acts like the open class below it)")
    elif n_act <= 3 and depth2_complete:
        # the search tried every class of the second squeeze on the one state the first leaves (up to
        # rotation), and whether a squeeze ends in one orientation depends only on its class
        optimal, why = True, OPTIMALITY_DEPTH2
        lower = n_act
    else:
        optimal = False
        why = ("not proven optimal: shortest found over the searched actions (class boundaries and one simplest "
               "rational angle per open class)")
        if depth2_complete and (lower is None or lower < 3):
            lower = 3
            why += ("; at least 3 squeezes are needed (proven: no 2-squeeze plan, every class of the second "
                    "squeeze searched)")
    if not optimal and lower is not None and "Algorithm A'" not in why and amap.deterministic and amap.has_ramps \
            and amap.monotone:
        why += f"; the proven lower bound is {lower} squeezes"
    res = PlanResult(True, actions=list(out.actions), final=ver.final, optimal=optimal, verified=True,
                     algorithm=algorithm, optimality=why, graph=out.graph, states=ver.states,
                     lower_bound=lower, **base)
    res.open_plan = getattr(out, "open_plan", None)
    return res


OPTIMALITY_INTERVAL = "proven by the interval lower bound (Algorithm A)"
OPTIMALITY_DEPTH2 = ("proven: no shorter plan (the first squeeze leaves one state up to rotation; every class of "
                     "the next squeeze was tried on it, and whether a squeeze ends in one orientation is the same "
                     "for every action of a class)")
OPTIMALITY_RAMPS = ("proven by the interval lower bound (Algorithm A'): the verified plan meets the lower bound on "
                    "the preimage widths")


def _open_first(amap, search, shorter):
    """Search acting inside open classes first (simple rational actions,
    positive margin; docs/planning.md, "Boundary actions"), and on class
    boundaries only when that is needed: for a step function boundaries are
    redundant (search.boundaries_redundant: the open search is the complete
    one); otherwise a plan of L squeezes found inside open classes is
    replaced only by a strictly shorter one that acts on boundaries (the
    full search up to L - 1 squeezes, skipped when the interval lower bound
    of Algorithm A' already says L), and without an open plan the full
    search runs as before."""
    from .search import boundaries_redundant
    if boundaries_redundant(amap):
        return search()
    out = search(open_only=True)
    if out.actions is None:
        return search(open_only=False)
    L = len(out.actions)
    if L <= 1:
        return out
    if amap.deterministic and amap.has_ramps and amap.monotone and ramp_lower_bound(amap)[0] == L:
        return out
    alt = shorter(L - 1)
    if alt.actions is not None and len(alt.actions) < L:
        alt.open_plan = list(out.actions)   # the longer plan inside open classes (robust.add_margin may need it)
        return alt
    return out


def _interval_result(amap, progress, base, verify=True) -> PlanResult:
    """Algorithm A with its certificate, as a PlanResult with a path graph."""
    import networkx as nx
    from ..numbers.orientation import display_measure_degrees
    from .search import edge_attrs
    algorithm = "A (step function: widest runs with shorter images, two-pointer sweep; interval lower bound)"
    r = interval_plan(amap, progress=progress)
    G = nx.DiGraph()
    G.add_node(0, label="S^1", depth=0, goal=False)
    if r.actions is None:
        G.graph["widths_deg"] = ", ".join(f"{w:.6f}" for w in r.widths_deg)
        return PlanResult(False, reason=NoPlanReason.STALLED, proven=True, algorithm=algorithm, graph=G, **base)
    for d, ((lo, hi), phi) in enumerate(zip(r.hulls, r.actions), 1):
        point = lo == hi
        G.add_node(d, label=f"{{{lo}}}" if point else f"[{lo}, {hi}]", depth=d, goal=d == len(r.actions),
                   measure_deg=0.0 if point else display_measure_degrees(lo, hi))
        cls = ("any", phi, phi, phi) if d == 1 else ("open", r.classes[d - 2][0], r.classes[d - 2][1], phi)
        G.add_edge(d - 1, d, **edge_attrs(cls, phi))
    G.graph["lower_bound"] = r.lower_bound
    G.graph["widths_deg"] = ", ".join(f"{w:.6f}" for w in r.widths_deg)
    if verify:
        ver = verify_plan(amap, r.actions)
        if not ver.ok:  # pragma: no cover - a bug: never print an unverified plan
            raise ExactGraspError(f"internal error: Algorithm A's plan does not verify ({ver.reason})")
    else:   # the margin step replaces the plan and verifies what it prints (robust.add_margin)
        from .verify import Verification
        ver = Verification(True, None, ())
    if len(r.actions) != r.lower_bound:  # pragma: no cover
        raise ExactGraspError("internal error: Algorithm A's plan does not meet its lower bound")
    return PlanResult(True, actions=list(r.actions), final=ver.final, optimal=True, verified=True,
                      algorithm=algorithm, optimality=OPTIMALITY_INTERVAL, graph=G, states=ver.states,
                      lower_bound=r.lower_bound, widths_deg=tuple(r.widths_deg), **base)
