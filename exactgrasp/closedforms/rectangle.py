"""The w x h rectangle family: its grasp function and the Theorem 3 bounds in
w and h (Rao & Goldberg 1994, section 3.3), lifted from the polygon code."""
from __future__ import annotations

import sympy as sp

from .symbolic import (ClosedFormError, Signs, cond_text, decide_positive_symbols, part_spec, pretty, record_check,
                       same_number)
from .lifting import SVertex, bound_texts, check_bounds, compare_gamma, lift, lifted_bounds

__all__ = ["derive_rectangle"]


def derive_rectangle(check=True, instances=(), samples=((2, 1), (1, 2))):
    from ..parts.hull import convex_hull
    from ..mechanics import grasp_function, theorem3_bounds
    w, h = sp.symbols("w h", positive=True)
    der, checked, cases, ex = [], [], [], {"symbols": (w, h)}
    verts = [SVertex("(-w/2,-h/2)", -w / 2, -h / 2), SVertex("(w/2,-h/2)", w / 2, -h / 2),
             SVertex("(w/2,h/2)", w / 2, h / 2), SVertex("(-w/2,h/2)", -w / 2, h / 2)]
    for wv, hv in samples:
        S = Signs({w: wv, h: hv}, decide_positive_symbols)
        hull = convex_hull(part_spec({"rectangle": {"w": str(wv), "h": str(hv)}}))
        cder = [f"sample (w, h) = ({wv}, {hv}): structure from the library's exact result"]
        pieces, events = lift(hull, verts, [], S, cder)
        gamma = grasp_function(hull)
        ok = compare_gamma(pieces, gamma, S)
        record_check(checked, "rectangle Gamma (lifted) = grasp.grasp_function", {"w": wv, "h": hv},
                     gamma, "; ".join(f"{k}[{a}, {c})" + (f"->{b}" if b is not None else "") for k, a, c, b in pieces), ok)
        cder.append("Gamma: " + "; ".join(f"{k} [{a}, {c})" + (f" fixed {b}" if b is not None else "")
                                         for k, a, c, b in pieces))
        bnd = lifted_bounds(pieces, events, S)
        conds = cond_text(S.conditions)
        cder.append(f"offsets min(b - a, c - b) and tan as cross/dot: alpha1 = {bnd['alpha1']}, "
                    f"mu1 = tan(alpha1) = {bnd['mu1']}; alpha2 = {bnd['alpha2']} (>= pi/2: mu2 none); "
                    f"mu_disk = max |D|/d at event ends = {bnd['mu_disk']}; mu_critical = {bnd['mu_critical']}")
        cder.append(f"{S.calls} sign predicates; those not implied by w, h > 0: {', '.join(conds) or 'none'}")
        region = (f"{conds[0]} > 0" if len(conds) == 1 and " > " in conds[0] and "0" not in conds[0]
                  else ", ".join(conds + ["w > 0", "h > 0"]))
        der += cder
        lib = theorem3_bounds(hull)
        check_bounds(checked, "rectangle", {"w": wv, "h": hv}, bnd, {w: wv, h: hv}, lib)
        cases.append({"region": region, "conditions": S.conditions, **bound_texts(bnd, S.sample),
                      "_bounds": bnd, "_S": S})
    # combine the two regions: w > h and h > w (90-degree symmetry); w = h by continuity
    for c in cases:
        b_ = c["_bounds"]
        gap = sp.factor(b_["mu_disk"] - b_["mu1"])
        facs = sp.factor_list(sp.numer(sp.together(gap)))[1] + sp.factor_list(sp.denom(sp.together(gap)))[1]
        conds = {sp.expand(g) for g in c["conditions"]}
        ok = (all(decide_positive_symbols(f) is not None or sp.expand(f) in conds or sp.expand(-f) in conds
                  for f, _m in facs) and c["_S"].at(gap) > 0)  # constant sign on the region, positive at the sample
        if not ok:  # pragma: no cover
            raise ClosedFormError(f"cannot order {b_['mu1']} and {b_['mu_disk']} on {c['region']}")
        der.append(f"on {c['region']}: mu_disk - mu1 = {pretty(gap, c['_S'].sample)} > 0, so mu1 = {c['mu1']} "
                   f"is the smaller of {{w/h, h/w}}")
    mu1 = sp.Min(*{c["_bounds"]["mu1"] for c in cases})
    mdisk = sp.Max(*{c["_bounds"]["mu_disk"] for c in cases})
    der.append(f"the two regions are exchanged by the 90-degree rotation (w <-> h), Gamma has the same "
               f"symbolic pieces on both; together: mu1 = {mu1}, mu_disk = {mdisk} for all w, h > 0 (at w = h "
               f"both cases give 1; checked on the square)")
    ex.update(mu1=mu1, mu_disk=mdisk, cases=[c["_bounds"] for c in cases])
    if check:
        extra = [(1, 1), (3, 5), (7, 2), ("5/2", "3/7")] + [tuple(p) for p in instances]
        for wv, hv in extra:
            wv, hv = sp.Rational(wv), sp.Rational(hv)
            lib = theorem3_bounds(convex_hull(part_spec({"rectangle": {"w": str(wv), "h": str(hv)}})))
            for name, e in (("mu1", mu1), ("mu_disk", mdisk)):
                v = e.subs({w: wv, h: hv})
                libv = getattr(lib, name)
                record_check(checked, f"rectangle {name} = theorem3_bounds(...).{name}", {"w": str(wv), "h": str(hv)},
                             libv, v, same_number(libv, v))
    first = cases[0]
    return {
        "family": "rectangle",
        "parameters": ["w", "h"],
        "assumptions": f"{first['region']} (the region derived at the sample {samples[0]}); "
                       + "; ".join(f"{c['region']} (sample {smp})" for c, smp in zip(cases[1:], samples[1:]))
                       + " (the 90-degree symmetry w <-> h); mu >= 0",
        "derivation": der,
        "threshold": f"mu1 = {first['mu1']}, mu_disk = {first['mu_disk']} ({first['region']}); in general "
                     f"mu1 = {mu1}, mu_disk = {mdisk}",
        "condition": f"{first['region']}: no fixed point is in the closure of F iff mu < {first['mu_critical']} "
                     f"(= mu1, Figure 13; at mu = {first['mu_critical']} the fixed points lie on the boundary of F), "
                     f"none is in F itself iff mu <= {first['mu_critical_interior']}; F = S^1 iff mu > "
                     f"{first['mu_disk']}",
        "results": {"mu1": str(mu1), "mu_disk": str(mdisk), "mu2": "none (alpha2 >= pi/2)",
                    "alpha1": str(first["alpha1"]), "alpha2": str(first["alpha2"])},
        "cases": [{k: v for k, v in c.items() if not k.startswith("_") and k != "conditions"} for c in cases],
        "checked": checked,
        "_expr": ex,
    }
