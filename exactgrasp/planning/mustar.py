"""The exact critical friction mu* (paper, section 4: "there is a gap of
friction coefficients (mu_1, mu_2) ... can this gap be narrowed?"), where
it is reachable exactly; :mod:`exactgrasp.planning.critical` brackets it
otherwise.

* Deterministic friction (readings "path" and "literal"): mu* = mu_disk =
  sup |d'|/d.  Below it the complement of F has interior, so Gamma_d has a
  step, and a deterministic step-ramp map with a step is oriented by
  Algorithm A' (docs/planning.md); above it F is the whole circle and
  nothing turns.  At mu* itself F misses only the orientations where the
  supremum is attained (finitely many for a polygon: psi is linear on each
  contact event), so Gamma_d is the identity and no plan exists; where
  mu_disk is rational this is checked exactly.
* Non-deterministic "interval" reading: mu* = 0, and at mu = 0 a plan
  exists (zero friction); for every mu > 0 the outcome arcs of the starts
  just below each step end cover the step, so a squeeze leaves every
  orientation possible (docs/paper-claims.md, "Figure 11").
* Non-deterministic "wedge" reading, polygons: exact, from the preimage
  chain of :mod:`~exactgrasp.planning.wedge` (docs/critical.md): mu* is
  tan(alpha*) with theta + K alpha* = 0 for a fixed angle theta; no plan
  with a positive margin at mu* itself.  Other parts: the certified bracket
  of :func:`~exactgrasp.planning.critical.critical_friction_plan`.

Every exact answer is also checked on a ladder of rational mu below and
above it with the planner (verified plans, proven non-existence).  For the
deterministic model the ladder is a cross-check, not part of the proof
(Gamma_d has a step for every mu < mu_disk, decided exactly): its points
are the simplest rationals in windows below mu* (short data, so short
exact computations), and each plan runs under a CPU budget; a point whose
budget runs out is reported as "budget" (undecided), never as an answer.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum
from fractions import Fraction
from typing import NamedTuple

from ..mechanics import NondeterministicMap, deterministic_map, frictional_orientations, grasp_function
from ..mechanics.bounds import theorem3_bounds
from .planner import plan

__all__ = ["BRACKET_BUDGET_S", "CpuBudgetEntry", "LADDER_BUDGET_S", "LADDER_FALLBACK", "LADDER_FALLBACK_BUDGET_S", "LadderEntry", "LadderStatus", "MuStar", "exact_critical_friction", "ladder_mu"]

#: CPU seconds the planner gets at each point of the deterministic ladder (a cross-check, not the proof)
LADDER_BUDGET_S = 3.0
#: CPU seconds for the bisection of the wedge reading's bracket on parts the preimage chain does not cover
BRACKET_BUDGET_S = 6.0
#: when no ladder point finds a plan within its budget: one more point, lower (shorter plans), with this budget
LADDER_FALLBACK, LADDER_FALLBACK_BUDGET_S = Fraction(1, 4), 2.0


class LadderStatus(Enum):
    """The planner's answer at one ladder point."""
    PLAN = "plan"            # a verified plan
    NO_PLAN = "no plan"      # proven: no plan exists
    BUDGET = "budget"        # a search or CPU budget ran out: undecided


class LadderEntry(NamedTuple):
    """One point of the ladder: the planner at a rational mu."""
    mu: Fraction
    plan: bool               # a verified plan was found
    proven: bool             # no plan, proven
    squeezes: int | None     # the plan's length

    #: the CPU budget ran out (see :class:`CpuBudgetEntry`)
    cpu_budget = False

    @property
    def status(self) -> LadderStatus:
        return LadderStatus.PLAN if self.plan else LadderStatus.NO_PLAN if self.proven else LadderStatus.BUDGET

    def describe(self) -> str:
        if self.plan:
            return f"mu = {self.mu}: verified plan of {self.squeezes} squeezes"
        if self.proven:
            return f"mu = {self.mu}: proven: no plan"
        if self.cpu_budget:
            return f"mu = {self.mu}: budget (the CPU budget ran out; undecided)"
        return f"mu = {self.mu}: budget (no plan found within the search budget; undecided)"


class CpuBudgetEntry(LadderEntry):
    """A ladder point whose CPU budget ran out: plan and proven False."""
    __slots__ = ()
    cpu_budget = True


@dataclass
class MuStar:
    model: str
    reading: str
    mu_star: object | None            # exact (Fraction or Real), None when only bracketed
    side: str | None                  # "plan" or "no plan": which side mu* itself is on
    bracket: tuple | None             # (lo, hi) when only bracketed
    mu1: object
    mu2: object
    proof: dict
    ladder: list = field(default_factory=list)   # LadderEntry: the planner at rational mu
    wedge: object = None                         # the WedgeCritical of the wedge reading (polygons)


def _map(hull, gamma, mu, model, reading):
    F = frictional_orientations(hull, mu)
    return deterministic_map(gamma, F, reading) if model == "deterministic" else NondeterministicMap(gamma, F, reading)


def _as_fraction(v):
    if isinstance(v, (int, Fraction)):
        return Fraction(v)
    if hasattr(v, "is_rational") and v.is_rational():
        return Fraction(v.to_fraction())
    return None


def _float(v):
    return float(v) if v is not None else None


def ladder_mu(md, t) -> Fraction:
    """The ladder point for the fraction t of mu* = md: the simplest rational
    in [9t/10 md, t md] (short numerator and denominator, so F's ends and the
    plan's exact numbers stay small), strictly below md (checked exactly)."""
    t = Fraction(t)
    mdq = _as_fraction(md)
    if mdq is not None:
        lo, hi = mdq * t * Fraction(9, 10), mdq * t
    else:
        # a rational lower bound of md: its float rounded down a little, then checked exactly
        m = Fraction(float(md)) * (1 - Fraction(1, 10 ** 9))
        if not m < md:  # pragma: no cover - a float that far off would be a bug
            raise ValueError("ladder_mu: the float of mu_disk is not below it")
        lo, hi = m * t * Fraction(9, 10), m * t
    from ..numbers.rationals import simplest_between
    mu = simplest_between(lo, hi)
    if not (0 < mu and mu < md):  # pragma: no cover - the window lies in (0, md)
        raise ValueError("ladder_mu: the point is not in (0, mu*)")
    return mu


def _ladder_point(hull, gamma, mu, model, reading, max_levels, budget_s) -> LadderEntry:
    """The planner at one ladder point, in a child process under ``budget_s``
    CPU seconds (None: in process, no limit)."""
    def job():
        r = plan(_map(hull, gamma, mu, model, reading), max_levels=max_levels)
        return [bool(r.feasible and r.verified), bool(r.proven), len(r.actions) if r.feasible else None]
    if budget_s is None:
        ok, proven, k = job()
    else:
        from ..cpu_limit import call_with_cpu_limit
        out = call_with_cpu_limit(job, budget_s)
        if out is None:
            return CpuBudgetEntry(mu, False, False, None)
        ok, proven, k = out
    return LadderEntry(mu, ok, proven, k)


def exact_critical_friction(hull, model="deterministic", reading="path", ladder=(Fraction(1, 2), Fraction(3, 4)),
                            max_levels=400, ladder_budget_s: float | None = LADDER_BUDGET_S):
    """mu* for one model and reading (module docstring).

    ``ladder``: fractions t of mu* where the deterministic model's planner
    cross-checks the proof "below" (at :func:`ladder_mu`, the simplest
    rational in [9t/10 mu*, t mu*]); ``ladder_budget_s``: its CPU seconds per
    point (None: no limit)."""
    gamma = grasp_function(hull)
    b = theorem3_bounds(hull, gamma)
    mu1, mu2 = b.mu1, b.mu2
    md = b.mu_disk
    if model == "deterministic":
        mdq = _as_fraction(md)
        below = [ladder_mu(md, t) for t in ladder]
        steps = [_ladder_point(hull, gamma, mu, model, reading, max_levels, ladder_budget_s) for mu in below]
        if below and ladder_budget_s is not None and not any(e.plan for e in steps):
            mu = ladder_mu(md, LADDER_FALLBACK)
            if mu not in below:
                below.append(mu)
                steps.append(_ladder_point(hull, gamma, mu, model, reading, max_levels,
                                           min(ladder_budget_s, LADDER_FALLBACK_BUDGET_S)))
        at = None
        if mdq is not None:
            g = _map(hull, gamma, mdq, model, reading)
            at = len(g.pieces) == 1 and g.pieces[0].kind == "ramp"
            r = plan(g, max_levels=max_levels)
            steps.append(LadderEntry(mdq, bool(r.feasible), bool(r.proven), None))
        budget_note = ("" if ladder_budget_s is None else
                       f" (a cross-check, not part of the proof: the simplest rationals in [9t/10, t] mu* for "
                       f"t = {', '.join(str(Fraction(t)) for t in ladder)}, {ladder_budget_s:g} s CPU each; "
                       f"when none finds a plan, t = {LADDER_FALLBACK} with "
                       f"{min(ladder_budget_s, LADDER_FALLBACK_BUDGET_S):g} s)")
        proof = {
            "below": "for mu < mu_disk the set where |d'|/d > mu is open and non-empty, so Gamma_d has a step, and "
                     "Algorithm A' orients every deterministic step-ramp map with a step (docs/planning.md); "
                     f"checked on the ladder{budget_note}: " + "; ".join(e.describe() for e in steps[:len(below)]),
            "above": "for mu > mu_disk every orientation is frictional (F is the whole circle): Gamma_d is the "
                     "identity and no squeeze changes anything",
            "at": ("at mu = mu_disk F misses only the finitely many orientations where |d'|/d attains its supremum, "
                   "so Gamma_d is the identity: no plan" +
                   (" (checked exactly: Gamma_d at mu* is one full ramp)" if at else
                    "" if at is None else " (NOT confirmed: Gamma_d at mu* has a step)")),
        }
        side = "no plan" if at is not False else "plan"
        return MuStar(model, reading, md, side, None, mu1, mu2, proof, steps)
    if reading == "interval":
        steps = []
        for mu in (Fraction(1, 1000), Fraction(1, 10)):
            r = plan(_map(hull, gamma, mu, model, reading), max_levels=max_levels)
            steps.append(LadderEntry(mu, bool(r.feasible), bool(r.proven), None))
        r0 = plan(gamma, max_levels=max_levels)
        proof = {"below": "at mu = 0 (zero friction) Gamma has a plan (Goldberg's algorithm)"
                          + (f": {len(r0.actions)} squeezes, verified" if r0.feasible else ": NOT found"),
                 "above": "for every mu > 0, F contains a neighbourhood of every step end (a maximum of d), and "
                          "the outcome arcs [b, theta] of the starts theta there cover the step: one squeeze leaves "
                          "every orientation possible (docs/paper-claims.md, Figure 11); checked: "
                          + ", ".join(f"mu = {m}: {'proven no plan' if (not f and p) else 'plan?'}"
                                      for m, f, p, _ in steps),
                 "at": "mu* = 0 is on the plan side"}
        return MuStar(model, reading, Fraction(0), "plan", None, mu1, mu2, proof, steps)
    from .wedge import NotPolygonal, critical_wedge
    try:
        w = critical_wedge(hull, gamma)
    except (NotPolygonal, ValueError) as e:    # not a polygon, or mu* not isolated within the budgets
        from .critical import critical_friction_plan
        c = critical_friction_plan(hull, model, reading, gamma=gamma, max_levels=60,
                                   budget_s=None if ladder_budget_s is None else BRACKET_BUDGET_S)
        proof = {"below": f"a verified plan at mu = {c.lo}", "above": c.proof_hi,
                 "at": f"not decided exactly: the wedge preimage chain needs a polygon and isolates mu* within "
                       f"its budgets ({e}); mu* lies in the bracket"}
        return MuStar(model, reading, None, None, (c.lo, c.hi), mu1, mu2, proof, [])
    return _wedge_result(hull, gamma, w, model, reading, mu1, mu2, max_levels)


def _wedge_result(hull, gamma, w, model, reading, mu1, mu2, max_levels):
    """MuStar of the wedge reading from :func:`~exactgrasp.planning.wedge.critical_wedge`,
    with the planner's verified plan just below mu* and its stall just above on the ladder."""
    lo, hi = w.below.mu, w.above.mu
    steps = []
    r = plan(_map(hull, gamma, lo, model, reading), max_levels=max_levels)
    steps.append(LadderEntry(lo, bool(r.feasible and r.verified), bool(r.proven),
                             len(r.actions) if r.feasible else None))
    r2 = plan(_map(hull, gamma, hi, model, reading), max_levels=max_levels, margin=False)
    steps.append(LadderEntry(hi, bool(r2.feasible), bool(r2.proven or not w.above.plan), None))
    margin = ""
    if r.feasible and r.margin is not None and r.margin.ok:
        margin = f", margin {r.margin_deg:.3g} deg"
    if w.kind == "mu_disk":
        proof = {"below": f"the robust preimage chain finds plans up to mu_disk (at mu = {lo}: "
                          f"{w.below.squeezes} squeezes)",
                 "above": "for mu > mu_disk F is the whole circle and nothing ever rotates",
                 "at": "mu* = mu_disk"}
        return MuStar(model, reading, w.mu_star, "no plan", None, mu1, mu2, proof, steps, wedge=w)
    poly = " + ".join(f"{c}*t^{j}" for j, c in enumerate(w.polynomial) if c)
    proof = {
        "below": (f"the preimage chain (docs/critical.md) at mu = {lo} reaches the first squeeze's hull: a plan "
                  f"with positive margin of {w.below.squeezes} squeezes (the planner's verified plan: "
                  + (f"{len(r.actions)} squeezes{margin})" if r.feasible else "NOT found)")
                  + "; every comparison the chain makes is affine in alpha = atan(mu) and none changes sign "
                    "between atan(" + str(lo) + ") and alpha*, so the same chain holds there; more friction only "
                    "adds outcomes, so a plan at mu is a plan at every smaller mu"),
        "above": (f"the generous chain (closed preimage hulls, which contain every exact preimage) at mu = {hi} "
                  f"stalls below the first squeeze's hull: no plan at all, not even one acting on a set of "
                  f"measure zero; its comparisons keep their signs from alpha* to atan({hi}), and more friction "
                  f"only adds outcomes, so no plan for any mu > mu*"
                  + ("" if steps[1][1] is False else "; NOTE: the planner found a plan there")),
        "at": (f"alpha* = atan(mu*) is where the chain's critical comparison theta + {w.K} alpha = 0 changes "
               f"sign, theta = {w.theta}; mu* = tan(alpha*) is the root of {poly} in ({float(w.interval[0]):.12g}, "
               f"{float(w.interval[1]):.12g}); "
               + ("at mu* itself F changes shape (an arc of F reaches an event end), so which side mu* is on is "
                  "not decided by the continuity argument" if w.shape else
                  "at mu* itself there is no plan with a positive margin (F's shape is the same just above, its "
                  "ends move by the increase of alpha, so a plan with margin at mu* would survive a small increase "
                  "of mu)")
               + ("" if w.at is None else
                  ("; the generous chain at mu* does not exclude a plan on a set of measure zero" if w.at[1]
                   else "; the generous chain at mu* excludes every plan"))),
    }
    return MuStar(model, reading, w.mu_star, None if w.shape else "no plan", None, mu1, mu2, proof, steps, wedge=w)


def to_json(res: MuStar, part: str) -> dict:
    out = {"part": part, "model": res.model, "reading": res.reading,
           "mu_star": None if res.mu_star is None else str(res.mu_star),
           "mu_star_float": _float(res.mu_star), "mu_star_side": res.side, "exact": res.mu_star is not None,
           "mu1": None if res.mu1 is None else str(res.mu1), "mu2": None if res.mu2 is None else str(res.mu2),
           "proof": res.proof,
           "ladder": [{"mu": str(e.mu), "plan": bool(e.plan), "proven": bool(e.proven), "squeezes": e.squeezes,
                       "status": e.status.value, "cpu_budget": e.cpu_budget}
                      for e in res.ladder]}
    w = res.wedge
    if w is not None and w.kind == "interior":
        out["mu_star_polynomial"] = [str(c) for c in w.polynomial]
        out["mu_star_interval"] = [str(w.interval[0]), str(w.interval[1])]
        out["critical_comparison"] = {"theta": str(w.theta), "K": w.K}
        out["chain_below"] = {"mu": str(w.below.mu), "squeezes": w.below.squeezes,
                              "widths_deg": w.below.widths_deg(), "hull_deg": w.below.h1.degrees()}
        out["chain_above"] = {"mu": str(w.above.mu), "widths_deg": w.above.widths_deg(),
                              "hull_deg": w.above.h1.degrees() if w.above.h1 is not None else None}
    if res.bracket is not None:
        out["bracket"] = [str(res.bracket[0]), str(res.bracket[1])]
        out["bracket_float"] = [float(res.bracket[0]), _float(res.bracket[1])]
    return out
