"""Typed plan status (STYLE: results say how exact they are, as OMPL's
``PlannerStatus``; docs/planning.md, "How exact the answer is").

:class:`PlanStatus` says whether a plan was found and how sure the answer
is; :class:`NoPlanKind` names why there is none.  The text shown to users is
rendered from these values at the edge (``NO_PLAN_TEXT``), never matched.
"""
from __future__ import annotations

from enum import Enum

__all__ = ["PlanStatus", "NoPlanKind", "NO_PLAN_TEXT", "MarginKind", "Method"]


class PlanStatus(str, Enum):
    """FEASIBLE: a verified plan; INFEASIBLE: no plan exists (proven);
    UNDECIDED: none found and non-existence not proven."""

    FEASIBLE = "feasible"
    INFEASIBLE = "infeasible"
    UNDECIDED = "undecided"


class NoPlanKind(str, Enum):
    NONE = "none"
    DISK = "disk"                    # a single full ramp: the part never turns
    NO_STEP = "no-step"              # friction too high: every orientation wedges
    EVERYTHING = "everything"        # a squeeze leaves every orientation possible
    STALLED = "widths-stall"         # Algorithm A's widths stop below the hull (proven)
    EXHAUSTED = "exhausted"          # the complete exact-state search found none (proven)
    HULL_STALLS = "hull-stalls"      # the hull search stalls (not a proof)
    BUDGET = "budget"                # search budget exhausted (undecided)
    MARGIN = "margin"                # no plan with the requested margin (within the stated length bound)
    RANGE_TOP = "range-top"          # friction range: no plan at mu = HI (HI >= mu_disk), so none for the range
    RANGE_SPREAD = "range-spread"    # friction range: the over-approximation leaves everything possible (undecided)
    RANGE_LITERAL = "range-literal"  # friction range, literal reading: the extreme maps are not monotone
    WEDGE_CHAIN = "wedge-chain"      # wedge reading, polygon: the generous preimage chain stalls (proven)


NO_PLAN_TEXT = {
    NoPlanKind.DISK: "the map is a single full ramp: the part never rotates (it behaves like a disk) and cannot be "
                     "oriented",
    NoPlanKind.NO_STEP: "the map has no step (friction too high: every orientation wedges), so no squeeze ever "
                        "reduces the uncertainty",
    NoPlanKind.EVERYTHING: "no plan exists: squeezing leaves every orientation possible (the outcomes of the starts "
                           "cover the whole circle), whatever the gripper angle, so no sequence of squeezes reduces "
                           "the uncertainty",
    NoPlanKind.HULL_STALLS: "no plan found: the hull search stalls (no squeeze shrinks the arc of possible "
                            "orientations any further); not a proof that none exists",
    NoPlanKind.STALLED: "no plan exists: the widths of Algorithm A stop growing below the hull of the fixed points "
                        "(proven by the interval lower bound)",
    NoPlanKind.EXHAUSTED: "no plan exists: every state reachable by squeezing was searched exactly and none is a "
                          "single orientation",
    NoPlanKind.BUDGET: "no plan found within the search budget (the search was not exhaustive: undecided)",
    NoPlanKind.RANGE_TOP: "no plan exists for the range: at mu = HI (>= mu_disk) Gamma_d has no step (every "
                          "orientation wedges), so no plan works at mu = HI",
    NoPlanKind.RANGE_SPREAD: "no plan found: one squeeze of the range's over-approximation leaves every orientation "
                             "possible for some mu; not a proof that no plan exists for every mu",
    NoPlanKind.WEDGE_CHAIN: "no plan exists: in the wedge reading the generous preimage chain (every arc of starts "
                            "surely landing in an arc of the previous width) stops growing below the hull of the "
                            "first squeeze's image, so no sequence of squeezes reaches one orientation (proven, "
                            "docs/critical.md)",
    NoPlanKind.RANGE_LITERAL: "no plan searched: under the literal reading the range's extreme maps Gamma_1 and "
                              "Gamma_2 are not monotone here (a start in F stays while its neighbours jump to the "
                              "fixed point), so the hull certificate behind range plans does not apply",
}


class MarginKind(str, Enum):
    """EXACT: the margin of the definition (a perturbation just beyond it
    fails, proven); LOWER_BOUND: a certified lower bound (the class margin);
    UNBOUNDED: one squeeze orients, every error is tolerated."""

    EXACT = "exact"
    LOWER_BOUND = "lower bound"
    UNBOUNDED = "unbounded"
    ZERO = "zero"


class Method(str, Enum):
    """The searches :func:`~exactgrasp.planning.plan` can be forced to use."""

    AUTO = "auto"
    INTERVAL = "interval"
    HULLS = "hulls"
    STATES = "states"

    @classmethod
    def parse(cls, value) -> "Method":
        try:
            return cls(value)
        except ValueError:
            raise ValueError(f"unknown planning method {value!r}: use one of "
                             f"{', '.join(m.value for m in cls)}") from None
