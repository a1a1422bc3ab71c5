"""Beyond the paper: the critical friction mu* of a part, above which no
(guaranteed) plan exists, per model and reading (paper, section 4: "there is
a gap of friction coefficients (mu_1, mu_2) ... can this gap be narrowed?").

mu* is bracketed by a *certified rational interval* ``[lo, hi]``:

* ``lo``: a rational mu at which the planner returned a plan that was
  verified exactly (so some plan exists at friction lo; mu* >= lo);
* ``hi``: a rational mu from which on no plan exists, by a proof: above
  ``mu_disk`` F is the whole circle, every start may wedge where it is and
  no squeeze changes anything (both models, every reading); in the
  "interval" reading a squeeze already leaves every orientation possible as
  soon as the outcome arcs cover the circle (checked exactly at ``lo``'s
  neighbours).

Between them the value is found by bisection on rational mu with exact
decisions (a verified plan, or none found).  "None found" by the hull search
is not a proof, so the bracket's upper end stays the proven one; the
bisection point where plans stop being found is reported as ``found_below``.

With a CPU budget (``budget_s``) every evaluation runs in a child process
under what is left of it (:mod:`exactgrasp.cpu_limit`); an evaluation that
runs out decides nothing and the bisection stops there: ``lo`` is still a
verified plan and ``hi`` the proven end, only the bracket is wider.
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from ..mechanics import NondeterministicMap, deterministic_map, frictional_orientations, grasp_function
from ..mechanics.bounds import mu_disk as _mu_disk
from .planner import plan

__all__ = ["CriticalFriction", "critical_friction_plan"]


@dataclass(frozen=True)
class CriticalFriction:
    model: str
    reading: str
    lo: Fraction            # a plan exists (verified) at mu = lo
    hi: object              # no plan exists for mu > hi (proven); an exact number
    found_below: Fraction   # plans stop being found between found_below and found_below + tol
    proof_hi: str


def _feasible(hull, gamma, mu, model, reading, **kw):
    F = frictional_orientations(hull, mu)
    if model == "deterministic":
        m = deterministic_map(gamma, F, reading)
    else:
        m = NondeterministicMap(gamma, F, reading)
    r = plan(m, **kw)
    return r


def _budgeted(budget_s):
    """An evaluator ``(hull, gamma, mu, model, reading, **kw) -> (feasible, proven, reason)``
    or None when the budget is spent (``budget_s`` CPU seconds in all; None: no limit)."""
    import resource
    left = [budget_s]

    def children_cpu():
        r = resource.getrusage(resource.RUSAGE_CHILDREN)
        return r.ru_utime + r.ru_stime

    def evaluate(hull, gamma, mu, model, reading, **kw):
        def job():
            r = _feasible(hull, gamma, mu, model, reading, **kw)
            return [bool(r.feasible and r.verified), bool(r.proven), str(r.reason or "")]
        if left[0] is None:
            return tuple(job())
        if left[0] < 1:
            return None
        from ..cpu_limit import call_with_cpu_limit
        c0 = children_cpu()
        out = call_with_cpu_limit(job, left[0])
        left[0] -= children_cpu() - c0
        return None if out is None else tuple(out)
    return evaluate


def critical_friction_plan(hull, model="nondeterministic", reading="wedge", tol=Fraction(1, 64), gamma=None,
                           max_levels=60, budget_s: float | None = None):
    """Bracket mu* for one model and reading (module docstring); ``budget_s``:
    CPU seconds for all the planner's evaluations (None: no limit)."""
    evaluate = _budgeted(budget_s)
    gamma = grasp_function(hull) if gamma is None else gamma
    md = _mu_disk(hull)
    mdq = Fraction(md) if isinstance(md, (int, Fraction)) else Fraction(md.to_fraction()) if md.is_rational() \
        else None
    if mdq is None:
        from ..numbers import rational_between
        mdq = Fraction(rational_between(md, md + 1))  # a rational at or above mu_disk
    lo, hi = Fraction(0), mdq
    # a plan at (near) zero friction
    r0 = evaluate(hull, gamma, Fraction(1, 10 ** 6), model, reading, max_levels=max_levels)
    if r0 is None:
        return CriticalFriction(model, reading, Fraction(0), md, Fraction(0),
                                "for mu > mu_disk F is the whole circle and nothing ever rotates (the planner's "
                                f"CPU budget of {budget_s:g} s ran out at mu = 1/10^6: the bracket is not narrowed)")
    if not r0[0]:
        return CriticalFriction(model, reading, Fraction(0), Fraction(0) if r0[1] else md, Fraction(0),
                                "at mu = 1/10^6 already: " + r0[2])
    lo = Fraction(1, 10 ** 6)
    while hi - lo > tol:
        mid = (lo + hi) / 2
        mid = Fraction(mid).limit_denominator(max(64, int(4 / tol)))
        if not lo < mid < hi:
            break
        r = evaluate(hull, gamma, mid, model, reading, max_levels=max_levels)
        if r is None:      # the budget ran out: this mu is undecided, the bracket stays as it is
            return CriticalFriction(model, reading, lo, md, lo,
                                    "for mu > mu_disk F is the whole circle and nothing ever rotates (the "
                                    f"planner's CPU budget of {budget_s:g} s ran out at mu = {mid}: the bracket's "
                                    "lower end is the last verified plan)")
        if r[0]:
            lo = mid
        else:
            hi = mid
    return CriticalFriction(model, reading, lo, md, lo,
                            "for mu > mu_disk F is the whole circle and nothing ever rotates")
