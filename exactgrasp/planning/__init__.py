"""Sensorless plans (floor 5, above mechanics): a short list of squeeze
angles that orients a part from any unknown start, with an exact proof
(paper, sections 3.2 and 3.3; docs/planning.md).

>>> from exactgrasp import PartSpec, grasp_function
>>> g = grasp_function(PartSpec("2x1", points=((0, 0), (2, 0), (2, 1), (0, 1))))
>>> r = plan(g)
>>> r.length, r.optimal, r.verified
(2, True, True)
>>> r.margin_kind.value, round(r.margin_deg, 4)     # every squeeze may be off by this much
('exact', 9.2175)
"""
from .state import State, FULL, image, image_full
from .maps import DeterministicAction, NondeterministicAction, is_monotone, period_of
from .search import action_classes, search_states, search_hulls, Hull
from .verify import Verification, verify_plan
from .nice import nice_direction
from .intervals import IntervalPlan, interval_plan
from .planner import PlanResult, plan
from .margin import MarginCertificate, certify_margin, certify_typed
from .status import PlanStatus, NoPlanKind, MarginKind
from .mu_range import MuRangeAction, plan_mu_range, range_map, verify_range
from ..mechanics.friction_range import MuRange

__all__ = ["State", "FULL", "image", "image_full", "DeterministicAction", "NondeterministicAction",
           "is_monotone", "period_of", "action_classes", "search_states", "search_hulls",
           "Hull", "Verification", "verify_plan", "nice_direction", "PlanResult", "plan",
           "IntervalPlan", "interval_plan", "MarginCertificate", "certify_margin", "certify_typed",
           "PlanStatus", "NoPlanKind", "MarginKind", "MuRange", "MuRangeAction", "plan_mu_range", "range_map",
           "verify_range"]
