"""The planner's front door: :func:`plan` (paper, section 3.2; docs/planning.md).

It picks the search for the map and states how exact the answer is:

* a monotone step function (a polygon at zero friction): Algorithm A, the
  hull search over exact action classes: shortest plan, proven optimal;
* a monotone step-ramp function (curved parts; deterministic friction in
  either reading when Gamma_d is monotone): Algorithm A', the same hull search
  with one simplest rational action per open class; optimal when the length
  meets the exact lower bound of :func:`~exactgrasp.planning.search.hull_lower_bound`
  (the infimum over *every* action), which also proves that no plan exists
  when it stalls above zero;
* a non-monotone map (the literal reading can give one): the hull argument
  (Algorithms A and A' assume Gamma monotone) is dropped and the search runs
  over exact states, every class of every node; complete for step functions;
* a non-deterministic map (set-valued Gamma_n): the same exact-state search
  with the adversary taking every outcome (a *guaranteed* plan).

Every plan returned has been verified by
:func:`~exactgrasp.planning.verify.verify_plan`.
"""
from __future__ import annotations

from dataclasses import dataclass, field

from ..errors import ExactGraspError
from ..numbers import Orientation
from .search import hull_lower_bound, search_hulls, search_states
from .verify import as_action_map, verify_plan

__all__ = ["PlanResult", "plan", "NoPlanReason"]


class NoPlanReason:
    DISK = "the map is a single full ramp: the part never rotates (it behaves like a disk) and cannot be oriented"
    NO_STEP = "the map has no step (friction too high: every orientation wedges), so no squeeze ever reduces the uncertainty"
    STALLS = ("no plan exists: the exact lower bound on the uncertainty after each squeeze reaches a fixed point "
              "above zero")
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
    lower_bound: int | None = None
    graph: object = None
    states: tuple = ()
    map: object = None

    @property
    def length(self) -> int:
        return len(self.actions) if self.feasible else 0

    @property
    def actions_deg(self):
        return [a.degrees() for a in self.actions]


def plan(m, max_nodes: int = 20000, max_levels: int | None = None, progress=None, method: str = "auto") -> PlanResult:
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
    use_hulls = method == "hulls" or (method == "auto" and amap.deterministic and amap.monotone)
    lb = None
    if use_hulls:
        out = search_hulls(amap, max_levels=max_levels, progress=progress)
        lb, _ = hull_lower_bound(amap, max_levels=max_levels)
        algorithm = "A (step function, hull search)" if not amap.has_ramps else "A' (step-ramp function, hull search)"
    else:
        out = search_states(amap, max_nodes=max_nodes, progress=progress)
        if not amap.deterministic:
            algorithm = "exact-state search against the friction adversary (guaranteed plans)"
        else:
            algorithm = ("exact-state search (the map is not monotone: the hull argument of Algorithms A and A' "
                         "is dropped)" if not amap.monotone else "exact-state search")
        if amap.deterministic and amap.monotone:
            lb, _ = hull_lower_bound(amap, max_levels=max_levels)
    if out.actions is None:
        if use_hulls and lb is None:
            return PlanResult(False, reason=NoPlanReason.STALLS, proven=True, algorithm=algorithm, graph=out.graph,
                              **base)
        if out.complete and out.exhausted:
            return PlanResult(False, reason=NoPlanReason.EXHAUSTED, proven=True, algorithm=algorithm,
                              graph=out.graph, **base)
        return PlanResult(False, reason=NoPlanReason.BUDGET, proven=False, algorithm=algorithm, graph=out.graph,
                          lower_bound=lb, **base)
    ver = verify_plan(amap, out.actions)
    if not ver.ok:  # pragma: no cover - a bug in a search: never print an unverified plan
        raise ExactGraspError(f"internal error: the plan found does not verify ({ver.reason})")
    n = len(out.actions)
    if out.complete:
        optimal, why = True, "proven: breadth-first search over exact action classes (complete for step functions)"
    elif lb is not None and lb == n:
        optimal, why = True, "proven: the length meets the exact lower bound over all actions"
    else:
        optimal = False
        why = ("not proven: " + (f"the exact lower bound is {lb}" if lb else "no lower bound applies")
               + "; shortest among the searched class representatives")
    return PlanResult(True, actions=list(out.actions), final=ver.final, optimal=optimal, verified=True,
                      algorithm=algorithm, optimality=why, lower_bound=lb, graph=out.graph, states=ver.states,
                      **base)
