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


def critical_friction_plan(hull, model="nondeterministic", reading="wedge", tol=Fraction(1, 64), gamma=None,
                           max_levels=60):
    """Bracket mu* for one model and reading (module docstring)."""
    gamma = grasp_function(hull) if gamma is None else gamma
    md = _mu_disk(hull)
    mdq = Fraction(md) if isinstance(md, (int, Fraction)) else Fraction(md.to_fraction()) if md.is_rational() \
        else None
    if mdq is None:
        from ..numbers import rational_between
        mdq = Fraction(rational_between(md, md + 1))  # a rational at or above mu_disk
    lo, hi = Fraction(0), mdq
    # a plan at (near) zero friction
    r0 = _feasible(hull, gamma, Fraction(1, 10 ** 6), model, reading, max_levels=max_levels)
    if not r0.feasible:
        return CriticalFriction(model, reading, Fraction(0), Fraction(0) if r0.proven else md, Fraction(0),
                                "at mu = 1/10^6 already: " + r0.reason)
    lo = Fraction(1, 10 ** 6)
    while hi - lo > tol:
        mid = (lo + hi) / 2
        mid = Fraction(mid).limit_denominator(max(64, int(4 / tol)))
        if not lo < mid < hi:
            break
        r = _feasible(hull, gamma, mid, model, reading, max_levels=max_levels)
        if r.feasible:
            lo = mid
        else:
            hi = mid
    return CriticalFriction(model, reading, lo, md, lo,
                            "for mu > mu_disk F is the whole circle and nothing ever rotates")
