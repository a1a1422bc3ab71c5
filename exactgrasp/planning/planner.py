"""The planner's front door: :func:`plan` (paper, section 3.2; docs/planning.md).

It picks the search for the map and states how exact the answer is:

* a monotone map (polygons and curved parts at zero friction, deterministic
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
from .search import search_hulls, search_states
from .verify import as_action_map, verify_plan

__all__ = ["PlanResult", "plan", "NoPlanReason"]


class NoPlanReason:
    DISK = "the map is a single full ramp: the part never rotates (it behaves like a disk) and cannot be oriented"
    NO_STEP = "the map has no step (friction too high: every orientation wedges), so no squeeze ever reduces the uncertainty"
    EVERYTHING = ("no plan exists: squeezing leaves every orientation possible (the outcomes of the starts cover "
                  "the whole circle), whatever the gripper angle, so no sequence of squeezes reduces the uncertainty")
    HULL_STALLS = ("no plan found: the hull search stalls (no squeeze shrinks the arc of possible orientations "
                   "any further); not a proof that none exists")
    EXHAUSTED = "no plan exists: every state reachable by squeezing was searched exactly and none is a single orientation"
    BUDGET = "no plan found within the search budget (the search was not exhaustive: undecided)"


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

    @property
    def length(self) -> int:
        return len(self.actions) if self.feasible else 0

    @property
    def actions_deg(self):
        return [a.degrees() for a in self.actions]


def plan(m, max_nodes: int = 20000, max_levels: int | None = None, progress=None, method: str = "auto",
         certify_pieces: int = 12, certify_nodes: int = 4000) -> PlanResult:
    """A shortest sensorless plan for a grasp map.

    Parameters
    ----------
    m : StepRampFunction or NondeterministicMap
        Gamma (zero friction), Gamma_d (deterministic friction) or Gamma_n.
    max_nodes, max_levels : int
        Search budgets (exact-state search / hull search).
    progress : callable(level, nodes) or None
        Called as the search advances (the CLI draws a progress bar).
    method : "auto", "hulls" or "states"
        Force a search (tests compare both).

    Returns
    -------
    PlanResult
    """
    amap = as_action_map(m)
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
    if use_hulls:
        out = search_hulls(amap, max_levels=max_levels, progress=progress)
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
        out = search_states(amap, max_nodes=max_nodes, progress=progress)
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
    if len(out.actions) == 1:
        optimal, why = True, "proven: one squeeze (no squeeze at all leaves every orientation possible)"
    elif out.complete:
        optimal, why = True, "proven: breadth-first search over every exact action class (complete for step functions)"
    else:
        optimal = False
        why = ("not proven optimal: shortest found over the searched actions (class boundaries and one simplest "
               "rational angle per open class)")
    return PlanResult(True, actions=list(out.actions), final=ver.final, optimal=optimal, verified=True,
                      algorithm=algorithm, optimality=why, graph=out.graph, states=ver.states, **base)
