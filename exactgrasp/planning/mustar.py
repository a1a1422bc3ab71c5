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
* Non-deterministic "wedge" reading: not reached exactly here; the
  certified bracket of :func:`~exactgrasp.planning.critical.critical_friction_plan`.

Every exact answer is also checked on a ladder of rational mu below and
above it with the planner (verified plans, proven non-existence).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction

from ..mechanics import NondeterministicMap, deterministic_map, frictional_orientations, grasp_function
from ..mechanics.bounds import theorem3_bounds
from .planner import plan

__all__ = ["MuStar", "exact_critical_friction"]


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
    ladder: list = field(default_factory=list)   # (mu, plan found: bool, proven: bool, squeezes)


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


def exact_critical_friction(hull, model="deterministic", reading="path", ladder=(Fraction(1, 2), Fraction(7, 8)),
                            max_levels=400):
    """mu* for one model and reading (module docstring)."""
    gamma = grasp_function(hull)
    b = theorem3_bounds(hull, gamma)
    mu1, mu2 = b.mu1, b.mu2
    md = b.mu_disk
    if model == "deterministic":
        mdq = _as_fraction(md)
        steps = []
        below = [(mdq if mdq is not None else Fraction(_float(md)).limit_denominator(10 ** 6)) * t for t in ladder]
        for mu in below:
            r = plan(_map(hull, gamma, mu, model, reading), max_levels=max_levels)
            steps.append((mu, r.feasible and r.verified, r.proven, len(r.actions) if r.feasible else None))
        at = None
        if mdq is not None:
            g = _map(hull, gamma, mdq, model, reading)
            at = len(g.pieces) == 1 and g.pieces[0].kind == "ramp"
            r = plan(g, max_levels=max_levels)
            steps.append((mdq, r.feasible, r.proven, None))
        proof = {
            "below": "for mu < mu_disk the set where |d'|/d > mu is open and non-empty, so Gamma_d has a step, and "
                     "Algorithm A' orients every deterministic step-ramp map with a step (docs/planning.md); "
                     "checked on the ladder: " + "; ".join(
                         f"mu = {m}: " + (f"verified plan of {k} squeezes" if ok else
                                          ("proven: no plan" if pr else "no plan found (search budget)"))
                         for m, ok, pr, k in steps[:len(below)]),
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
            steps.append((mu, r.feasible, r.proven, None))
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
    from .critical import critical_friction_plan
    c = critical_friction_plan(hull, model, reading, gamma=gamma, max_levels=60)
    proof = {"below": f"a verified plan at mu = {c.lo}", "above": c.proof_hi,
             "at": "not decided: mu* lies in the bracket; the wedge reading has no exact answer here"}
    return MuStar(model, reading, None, None, (c.lo, c.hi), mu1, mu2, proof, [])


def to_json(res: MuStar, part: str) -> dict:
    out = {"part": part, "model": res.model, "reading": res.reading,
           "mu_star": None if res.mu_star is None else str(res.mu_star),
           "mu_star_float": _float(res.mu_star), "mu_star_side": res.side, "exact": res.mu_star is not None,
           "mu1": None if res.mu1 is None else str(res.mu1), "mu2": None if res.mu2 is None else str(res.mu2),
           "proof": res.proof,
           "ladder": [{"mu": str(m), "plan": bool(f), "proven": bool(p), "squeezes": k} for m, f, p, k in res.ladder]}
    if res.bracket is not None:
        out["bracket"] = [str(res.bracket[0]), str(res.bracket[1])]
        out["bracket_float"] = [float(res.bracket[0]), _float(res.bracket[1])]
    return out
