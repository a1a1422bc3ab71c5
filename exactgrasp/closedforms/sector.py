"""The circular sector family of angle 4 atan(T), 0 < T <= 1: grasp function
and Theorem 3 bounds in T (Rao & Goldberg 1994, Figure 2, section 3.3)."""
from __future__ import annotations

import sympy as sp

from .symbolic import (Signs, component, cond_text, decide_positive_symbols, interval_text, part_spec, record_check,
                       same_number)
from .lifting import SArc, SVertex, bound_texts, check_bounds, compare_gamma, lift, lifted_bounds

__all__ = ["derive_sector"]


def derive_sector(check=True, instances=(), samples=("3/17", "3/10")):
    from ..parts.hull import convex_hull
    from ..mechanics import grasp_function, theorem3_bounds
    T = sp.Symbol("T", positive=True)
    u = sp.Symbol("u", real=True)
    der, checked, cases, ex = [], [], [], {"symbols": (T,)}
    c2, s2 = (1 - T ** 2) / (1 + T ** 2), 2 * T / (1 + T ** 2)
    verts = [SVertex("O", 0, 0), SVertex("P+", c2, s2), SVertex("P-", c2, -s2)]
    domain = sp.Interval.Lopen(0, 1)
    der.append("part: arc (1 - u^2, 2u)/(1 + u^2), u in [-T, T] (angle 4 atan T), apex O = (0, 0); "
               "P+- = ((1 - T^2), +-2T)/(1 + T^2); base assumption 0 < T <= 1 (the loader's)")
    for tv in samples:
        tq = sp.Rational(tv)
        S = Signs({T: tq}, decide_positive_symbols)
        arc = SArc("arc", 1 - u ** 2, 2 * u, 1 + u ** 2, u, -T, T, S)
        hull = convex_hull(part_spec({"sector": {"r": 1, "t": str(tq)}}))
        cder = [f"sample T = {tq}: structure from the library's exact result (sigma = {arc.sigma}, "
                f"curvature numerator {arc.kappa})"]
        pieces, events = lift(hull, verts, [arc], S, cder)
        gamma = grasp_function(hull)
        ok = compare_gamma(pieces, gamma, S)
        record_check(checked, "sector Gamma (lifted) = grasp.grasp_function", {"T": str(tq)}, gamma,
                     "; ".join(f"{k}[{a}, {c})" + (f"->{b}" if b is not None else "") for k, a, c, b in pieces), ok)
        cder.append("Gamma: " + "; ".join(f"{k} [{a}, {c})" + (f" fixed {b}" if b is not None else "")
                                         for k, a, c, b in pieces))
        bnd = lifted_bounds(pieces, events, S)
        region = domain
        for g in S.conditions:
            region = region & sp.solve_univariate_inequality(g > 0, T, relational=False, domain=domain)
        comp = component(region, tq)
        bt = bound_texts(bnd, S.sample)
        cder.append(f"alpha1 = {bt['alpha1']}: mu1 = {bt['mu1']}; alpha2 = {bt['alpha2']}: mu2 = {bt['mu2']}; "
                    f"mu_disk = {bt['mu_disk']}; mu_critical = {bt['mu_critical']} (closure), "
                    f"{bt['mu_critical_interior']} (interior)")
        beta = 2 * sp.atan(T)
        names = {"tan(beta)": sp.tan(beta), "cot(beta)": 1 / sp.tan(beta), "tan(2 beta)": sp.tan(2 * beta),
                 "cot(2 beta)": 1 / sp.tan(2 * beta)}
        meaning = []
        for k in ("mu1", "mu2", "mu_disk"):
            for nm, e in names.items():
                if bnd[k] is not None and sp.cancel(sp.expand_trig(e) - bnd[k]) == 0:
                    meaning.append(f"{k} = {nm}")
        cder.append(f"with beta = 2 atan T the half-angle: {', '.join(meaning)}")
        cder.append(f"{S.calls} sign predicates; conditions not implied by T > 0: "
                    f"{', '.join(cond_text(S.conditions))}; valid for {interval_text(comp, 'T')}")
        der += cder
        lib = theorem3_bounds(hull)
        check_bounds(checked, "sector", {"T": str(tq)}, bnd, {T: tq}, lib)
        cases.append({"region": interval_text(comp, "T"), "meaning": ", ".join(meaning), "_region": comp,
                      **bt, "_bounds": bnd})
    ex["cases"] = [(c["_region"], c["_bounds"]) for c in cases]
    # where two cases meet, their formulas agree (continuity), so the union is one closed form
    notes = []
    for c1, c2_ in zip(cases, cases[1:]):
        r1, r2 = c1["_region"], c2_["_region"]
        if r1.sup == r2.inf:
            x0 = r1.sup
            same = [k for k in ("mu1", "mu_disk", "mu2") if c1["_bounds"][k] is not None and c2_["_bounds"][k]
                    is not None and sp.simplify(c1["_bounds"][k].subs(T, x0) - c2_["_bounds"][k].subs(T, x0)) == 0]
            notes.append(f"at T = {x0} (the boundary between the two regions) the cases agree on {', '.join(same)}")
    der += notes
    if check:
        extra = ["1/4", "2/5", "1/10"] + [str(x) for x in instances]
        from ..parts.builtin import load_builtin
        pie = theorem3_bounds(convex_hull(load_builtin("pie-40")))
        pts = [("pie-40 (builtin)", sp.Rational(3, 17), pie)]
        for tv in extra:
            tq = sp.Rational(tv)
            pts.append((str(tq), tq, theorem3_bounds(convex_hull(part_spec({"sector": {"r": 1, "t": str(tq)}})))))
        for label, tq, lib in pts:
            hit = [c for c in cases if tq in c["_region"]]
            if not hit:
                continue
            bnd = hit[0]["_bounds"]
            for name in ("mu1", "mu2", "mu_disk"):
                v = None if bnd[name] is None else bnd[name].subs(T, tq)
                libv = getattr(lib, name)
                record_check(checked, f"sector {name} = theorem3_bounds(...).{name}", {"T": label}, libv, v,
                             same_number(libv, v))
    mu1s = "; ".join(f"mu1 = {c['mu1']} for {c['region']}" for c in cases)
    regions = " and ".join(c["region"] for c in cases)
    return {
        "family": "sector",
        "parameters": ["T"],
        "assumptions": f"0 < T <= 1 (unit sector of angle 4 atan T); derived for {regions} (the regions of the "
                       f"samples {', '.join(map(str, samples))}); mu >= 0",
        "derivation": der,
        "threshold": mu1s,
        "condition": "; ".join(f"{c['region']}: mu1 = {c['mu1']}, mu2 = {c['mu2']}, mu_disk = {c['mu_disk']} "
                               f"({c['meaning']})" for c in cases),
        "results": {"mu1": mu1s, "mu_disk": "; ".join(f"{c['mu_disk']} for {c['region']}" for c in cases),
                    "mu2": "; ".join(f"{c['mu2']} for {c['region']}" for c in cases)},
        "cases": [{k: v for k, v in c.items() if not k.startswith("_")} for c in cases],
        "checked": checked,
        "_expr": ex,
    }
