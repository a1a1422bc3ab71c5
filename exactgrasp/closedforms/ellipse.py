"""The ellipse family x^2/a^2 + y^2/b^2 = 1, a > b > 0: mu_disk and the
Figure 8 condition |2 mu a b / (a^2 - b^2)| < 1 (Rao & Goldberg 1994,
section 2, equations (2)-(6)), by the library's own elimination with a, b
and mu symbolic."""
from __future__ import annotations

from fractions import Fraction

import sympy as sp

from .symbolic import (ClosedFormError, decide_positive_symbols, from_mpoly, part_spec, proportional, record_check,
                       same_number, to_fraction)

__all__ = ["derive_ellipse"]


def derive_ellipse(check=True, instances=(), boundary=True):
    a, b = sp.symbols("a b", positive=True)
    mu = sp.Symbol("mu", nonnegative=True)
    t, s = sp.symbols("t s", real=True)
    c = sp.Symbol("c", positive=True)  # a = b + c encodes a > b

    def decide(f):
        """Sign of f under a > b > 0, mu >= 0 (substituting a = b + c)."""
        g = sp.factor(sp.expand(f.subs(a, b + c)))
        return decide_positive_symbols(g)

    der, checked, ex = [], [], {}
    # --- the arc pair (the library's first and third quarter arcs)
    XA, YA, WA = a * (1 - t ** 2), 2 * b * t, 1 + t ** 2
    XB, YB, WB = -a * (1 - s ** 2), -2 * b * s, 1 + s ** 2

    def tangent(X, Y, W, v):
        return (sp.expand(sp.diff(X, v) * W - X * sp.diff(W, v)),
                sp.expand(sp.diff(Y, v) * W - Y * sp.diff(W, v)))
    TxA, TyA = tangent(XA, YA, WA, t)
    TxB, TyB = tangent(XB, YB, WB, s)
    der.append(f"arcs: A(t) = ({XA}, {YA})/({WA}), t in [0, 1] (upper); B(s) = ({XB}, {YB})/({WB}) = -A(s) "
               f"(lower); tangents T_A = ({TxA}, {TyA}), T_B = ({TxB}, {TyB})")
    sig = []
    for Tx, Ty, v in ((TxA, TyA, t), (TxB, TyB, s)):
        kappa = sp.factor(Tx * sp.diff(Ty, v) - Ty * sp.diff(Tx, v))
        sg = decide(kappa)
        if sg is None:  # pragma: no cover
            raise ClosedFormError(f"curvature sign of {kappa} undecided")
        sig.append(sg)
    der.append(f"curvature numerator Tx Ty' - Ty Tx' = {sp.factor(TxA * sp.diff(TyA, t) - TyA * sp.diff(TxA, t))}"
               f" > 0 for a, b > 0: sigma = +1 on both arcs")
    sigma = sig[0]
    # --- equation (2) and its factors
    par = sp.expand(TxA * TyB - TyA * TxB)
    _c, pfacs = sp.factor_list(par, t, s)
    pfacs = [f for f, _m in pfacs if f.has(s)]
    der.append(f"par = TxA*TyB - TyA*TxB = {sp.factor(par)}: factors {', '.join(map(str, pfacs))}")
    # D and d exactly as branch._pair_system
    dx = sp.expand(XA * WB - XB * WA)
    dy = sp.expand(YA * WB - YB * WA)
    support = sp.expand(dx * TyA - dy * TxA)
    dprime = sp.expand(-(dx * TxA + dy * TyA))
    if sigma < 0:  # pragma: no cover - sigma is +1 here
        support, dprime = -support, -dprime
    # --- which factor is the branch: ask the library at a rational instance
    inst = {a: 3, b: 2}
    Fbr, lib_info = _ellipse_branch_from_library(inst, pfacs, (XA, YA, WA, XB, YB, WB), (support, dprime, par),
                                                 t, s, a, b, checked)
    other = [f for f in pfacs if f != Fbr]
    same_point = [f for f in other if sp.simplify((XB / WB).subs(s, sp.solve(f, s)[0]) - XA / WA) == 0
                  and sp.simplify((YB / WB).subs(s, sp.solve(f, s)[0]) - YA / WA) == 0]
    der.append(f"branch factor F = {Fbr}: at (a, b) = (3, 2) the library's branch_factor is {lib_info} "
               f"(proportional to F there)"
               + (f"; dropped {', '.join(map(str, other))}: it pairs A(t) with B(s) = A(t) itself (same point, "
                  f"same-direction tangent), not an antipodal contact" if same_point else
                  (f"; dropped {', '.join(map(str, other))}" if other else "")))
    # --- restrict D - mu d to the branch
    R = sp.expand(sp.resultant(Fbr, dprime - mu * support, s))
    rc, rfacs = sp.factor_list(R, t)
    G, dropped = None, []
    for f, m in rfacs:
        if not f.has(t):
            dropped.append((f, "free of t"))
        elif not f.has(mu) and sp.rem(sp.Poly(f, t), sp.Poly(WA, t)).is_zero:
            dropped.append((f, "= W(t): only the complex zeros t = +-i of the weight"))
        elif f.has(mu):
            G = f
        else:  # pragma: no cover
            dropped.append((f, "free of mu"))
    der.append(f"R(t, mu) = Res_s(F, D - mu d) = {rc} * " + " * ".join(f"({f})" for f, _ in rfacs)
               + "; dropped " + "; ".join(f"{f} ({why})" for f, why in dropped)
               + f"; kept G = {sp.factor(G.coeff(mu, 1))}*mu + ({sp.factor(G.coeff(mu, 0))})")
    Gp = sp.Poly(G, t)
    s_of_t = sp.solve(Fbr, s)[0]
    der.append(f"on the branch s = {s_of_t}: d = {sp.factor(support.subs(s, s_of_t))} > 0, "
               f"D = {sp.factor(dprime.subs(s, s_of_t))}")
    # --- the double-root condition: discriminant in t
    disc = sp.discriminant(Gp)
    dc, dfacs = sp.factor_list(disc.as_expr())
    kept, notes = [], []
    for f, m in dfacs:
        if not f.has(mu):
            Gab = sp.factor(G.subs(a, b))
            if f.subs(a, b) == 0 and sp.rem(sp.Poly(G.subs(a, b), t), sp.Poly(WA ** 2, t)).is_zero:
                notes.append(f"({f})^{m}: vanishes only at a = b, where G = {Gab}: its double roots are W's "
                             f"complex zeros t = +-i (dropped; a > b anyway)")
            else:
                notes.append(f"({f})^{m}: free of mu and non-zero for a > b > 0 (dropped)")
            continue
        roots = sp.solve(f, mu)
        good = [r for r in roots if decide(sp.factor(r)) == 1]
        bad = [r for r in roots if decide(sp.factor(r)) == -1]
        if len(good) + len(bad) != len(roots):  # pragma: no cover
            raise ClosedFormError(f"sign of a root of {f} in mu undecided under a > b > 0")
        if bad:
            notes.append(f"({f})^{m}: mu = {', '.join(str(sp.cancel(r)) for r in bad)} < 0 under a > b > 0 "
                         f"(dropped: mu >= 0)")
        if good:
            kept += good
            notes.append(f"({f})^{m}: kept, mu = {', '.join(str(sp.cancel(r)) for r in good)} > 0")
    der.append(f"disc_t(G) = {dc} * " + " * ".join(f"({f})^{m}" for f, m in dfacs))
    der += ["  " + n for n in notes]
    if len(kept) != 1:  # pragma: no cover
        raise ClosedFormError(f"expected one positive threshold, found {kept}")
    thr = sp.cancel(kept[0])
    # the double root at the threshold: real and on the arc
    Gt = sp.factor(G.subs(mu, thr))
    dbl = [r for r in sp.roots(sp.Poly(sp.numer(sp.together(Gt)), t)) if r.is_real]
    inside = [r for r in dbl if (r > 0) == True and (r < 1) == True]  # noqa: E712
    der.append(f"at mu = {thr}: G = {Gt}; double root t = {', '.join(map(str, inside))} in (0, 1) (real, on the "
               f"arc; the contact point at polar parameter pi/4)")
    # number of roots of D -+ mu d on the arc (0, 1): constant off the discriminant, since the end values
    # never vanish for mu > 0; counted at one sample on each side of the threshold
    Rp = sp.expand(sp.resultant(Fbr, dprime + mu * support, s))
    Gp_ = [f for f, _m in sp.factor_list(Rp, t)[1] if f.has(mu)][0]
    same_disc = sp.expand(sp.discriminant(sp.Poly(Gp_, t)).as_expr() - disc.as_expr()) == 0
    ends = [sp.factor(g.subs(t, v)) for g in (G, Gp_) for v in (0, 1)]
    if not all(decide(sp.factor(e / mu)) is not None for e in ends):  # pragma: no cover
        raise ClosedFormError(f"an end value of D -+ mu d may vanish: {ends}")
    smp = {a: 3, b: 2}
    m0 = thr.subs(smp)
    counts = {(name, side): _count_roots_01(g.subs(smp).subs(mu, m), t)
              for name, g in (("D - mu d", G), ("D + mu d", Gp_)) for side, m in (("below", m0 / 2), ("above", 2 * m0))}
    der.append(f"end values at t = 0, 1 of the two branch factors: {', '.join(map(str, ends))} (non-zero for "
               f"mu > 0); disc_t of the D + mu d factor {'equals' if same_disc else 'differs from'} that of G: the "
               f"number of zeros on the arc (0, 1) is constant on 0 < mu < mu_disk and on mu > mu_disk. Counted at "
               f"(a, b) = (3, 2), mu = mu_disk/2 and 2 mu_disk: D - mu d has {counts['D - mu d', 'below']} and "
               f"{counts['D - mu d', 'above']}, D + mu d has {counts['D + mu d', 'below']} and "
               f"{counts['D + mu d', 'above']}")
    if not (same_disc and counts["D - mu d", "above"] == 0 and counts["D + mu d", "above"] == 0
            and counts["D - mu d", "below"] > 0):  # pragma: no cover
        raise ClosedFormError(f"unexpected root counts {counts}")
    der.append("the other three arc-arc events are images of this one under the symmetries x -> -x, y -> -y "
               "(which preserve |D|/d): the same threshold")
    der.append("hence: for mu > mu_disk, |D| < mu d on the whole event (F = S^1, Gamma_d = identity, no step); "
               "for mu < mu_disk, D - mu d changes sign on the arc, so F misses an open interval on which "
               "Gamma_d = Gamma is constant: a step (Theorem 1); at mu = mu_disk F misses finitely many points "
               "only (no step)")
    # cross-check: the library's own mu_disk route (Lagrange + resultants)
    lag = _ellipse_lagrange(Fbr, dprime, support, t, s, mu)
    der.append("cross-check (bounds._interior_candidates): J = (D_t d - D d_t) F_s - (D_s d - D d_s) F_t; "
               "Res_s(F, J) factors " + ", ".join(f"{f}" for f in lag["R1"]) + "; per factor Res_t(f, R): "
               + "; ".join(f"{f}: {r}" for f, r in lag["per"]))
    # --- the inequality form, from the threshold
    ratio = sp.cancel(mu / thr)
    if decide(sp.factor(thr)) != 1:  # pragma: no cover
        raise ClosedFormError("threshold not positive")
    nonneg = decide(sp.factor(ratio / mu)) == 1
    lhs = sp.Abs(ratio) if nonneg else ratio
    cond_expr = sp.StrictLessThan(lhs, 1)
    der.append(f"mu < mu_disk <=> mu / mu_disk < 1 <=> {ratio} < 1 (mu_disk > 0); {ratio} >= 0 for mu >= 0, "
               f"a > b > 0, so this is |{ratio}| < 1 (the paper's Figure 8)")
    ex.update(mu_disk=thr, ratio=ratio, condition=cond_expr, G=G, discriminant=disc.as_expr(), branch=Fbr,
              par=par, D=dprime, d=support, R=R, symbols=(a, b, mu, t, s))
    results = {"mu_disk": f"{thr}", "step_condition": f"{ratio} < 1", "paper_form": f"|{ratio}| < 1"}
    # --- boundary of F in closed form
    if boundary:
        u = sp.Symbol("u", real=True)
        cx, cy = (-TxA, TyA) if sigma > 0 else (TxA, -TyA)
        Rb = sp.factor(sp.resultant(G, u * cx - cy, t))
        _c, bfacs = sp.factor_list(Rb, u)
        Q = [f for f, _m in bfacs if f.has(u) and f.has(mu)][0]
        Qp = sp.Poly(Q, u)
        qa, qb = Qp.coeff_monomial(u ** 2), Qp.coeff_monomial(u)
        qdisc = sp.factor(sp.discriminant(Qp))
        roots = [(-qb - sp.sqrt(qdisc)) / (2 * qa), (-qb + sp.sqrt(qdisc)) / (2 * qa)]
        if any(sp.simplify(Q.subs(u, r)) != 0 for r in roots):  # pragma: no cover
            raise ClosedFormError("F boundary roots do not solve the boundary polynomial")
        der.append(f"F boundary: theta(t) = atan2({cy}, {cx}); eliminating t from G and u*cx - cy "
                   f"(u = tan theta): Res_t = {Rb}; boundary tangents are the roots of {Q}: "
                   f"u = {', '.join(map(str, roots))}; real iff the discriminant {qdisc} >= 0: the same threshold")
        results["F_boundary"] = (f"tan(theta) = u_- or u_+, u_-+ = {', '.join(map(str, roots))} (and the images "
                                 f"under theta -> -theta, theta + pi)")
        results["F"] = ("for 0 < mu < mu_disk: F = (-atan u_-, atan u_-) + (atan u_+, pi - atan u_+) + the same "
                        "shifted by pi (checked exactly at (a, b) = (3, 2), mu = 1/4)")
        ex.update(F_boundary=Q, F_boundary_roots=roots, u=u)
    # --- exact checks against the library
    if check:
        cases = [(3, 2), (5, 3), (2, 1)] + [tuple(p) for p in instances]
        _ellipse_checks(cases, thr, a, b, checked, ex if boundary else None, mu)
    return {
        "family": "ellipse",
        "parameters": ["a", "b", "mu"],
        "assumptions": "a > b > 0, mu >= 0 (ellipse x^2/a^2 + y^2/b^2 = 1; for b > a swap a and b: mu_disk = "
                       "|a^2 - b^2|/(2ab))",
        "derivation": der,
        "threshold": f"mu_disk = {thr}",
        "condition": f"Gamma_d has a step iff {ratio} < 1, i.e. |{ratio}| < 1",
        "results": results,
        "checked": checked,
        "_expr": ex,
    }


def _count_roots_01(f, t):
    p = sp.Poly(f, t)
    return len([r for r in sp.Poly(p).real_roots() if 0 < r < 1])


def _ellipse_lagrange(F, D, d, t, s, mu):
    Dt, Ds, dt, ds = sp.diff(D, t), sp.diff(D, s), sp.diff(d, t), sp.diff(d, s)
    J = sp.expand((Dt * d - D * dt) * sp.diff(F, s) - (Ds * d - D * ds) * sp.diff(F, t))
    R1 = sp.resultant(F, J, s)
    R2 = sp.resultant(F, D - mu * d, s)
    facs = [f for f, _ in sp.factor_list(R1, t)[1] if f.has(t)]
    per = []
    for f in facs:
        r = sp.factor(sp.resultant(f, R2, t))
        per.append((f, r if r != 0 else "0 (divides R: W's complex zeros, skipped as in the library)"))
    return {"R1": facs, "per": per}


def _ellipse_branch_from_library(inst, pfacs, arcs, polys, t, s, a, b, checked):
    """The sympy factor of par that is the library's branch factor at ``inst``;
    also checks par, D and d against the library's _pair_system there."""
    from ..parts import branch
    from ..parts.hull import convex_hull
    from ..mechanics.diameter import contact_events, ordered_pair
    XA, YA, WA, XB, YB, WB = (sp.expand(e.subs(inst)) for e in arcs)
    hull = convex_hull(part_spec({"ellipse": {"a": inst[a], "b": inst[b]}}))

    def same_arc(geom, X, Y, W, v):
        lx, ly, lw = (sum(int(cf) * v ** i for i, cf in enumerate(c)) for c in (geom.arc.X, geom.arc.Y, geom.arc.W))
        return sp.expand(lx * W - X * lw) == 0 and sp.expand(ly * W - Y * lw) == 0
    for e in contact_events(hull):
        u, l = e.upper, e.lower
        if not (u.is_arc and l.is_arc):
            continue
        if not (same_arc(u.feature, XA, YA, WA, t) and same_arc(l.feature, XB, YB, WB, s)):
            continue
        partner = branch.ArcPartner(l.feature, l.t_start, l.t_end, same_direction=False, kind="dprime")
        lo, hi = ordered_pair(u.t_start, u.t_end)
        F = branch.branch_factor(u.feature, partner, lo, hi)
        par_l, _facs, _tg, sup_l, dpr_l = branch._pair_system(branch._key(u.feature), branch._key(l.feature))
        Fs = from_mpoly(F, (t, s))
        support, dprime, par = (sp.expand(p.subs(inst)) for p in polys)
        for name, lib, sym in (("par", par_l, par), ("d (support)", sup_l, support), ("D (dprime)", dpr_l, dprime)):
            k = proportional(from_mpoly(lib, (t, s)), sym)
            record_check(checked, f"ellipse {name} vs branch._pair_system", {"a": inst[a], "b": inst[b]},
                         from_mpoly(lib, (t, s)), sym, k is not None and k > 0)
        for f in pfacs:
            if proportional(Fs, f.subs(inst)) is not None:
                record_check(checked, "ellipse branch factor vs branch.branch_factor", {"a": inst[a], "b": inst[b]},
                             Fs, f.subs(inst), True)
                return f, str(Fs).replace("t", "x").replace("s", "y")
        raise ClosedFormError(f"no factor of par matches the library's branch factor {Fs}")
    raise ClosedFormError("the library's hull has no arc-arc event with this arc pair")  # pragma: no cover


def _ellipse_checks(cases, thr, a, b, checked, ex, mu):
    from ..parts.hull import convex_hull
    from ..mechanics.bounds import mu_disk
    from ..mechanics import frictional_orientations, deterministic_map, grasp_function
    from ..numbers import Orientation
    for av, bv in cases:
        av, bv = sp.Rational(av), sp.Rational(bv)
        hull = convex_hull(part_spec({"ellipse": {"a": str(av), "b": str(bv)}}))
        lib = mu_disk(hull)
        big, small = (av, bv) if av > bv else (bv, av)  # b > a: the ellipse turned by 90 degrees
        sym = thr.subs({a: big, b: small})
        record_check(checked, "mu_disk = bounds.mu_disk(convex_hull(part))", {"a": str(av), "b": str(bv)}, lib, sym,
                     same_number(lib, sym))
    # steps of Gamma_d just below, at and above the threshold; F boundary
    av, bv = sp.Integer(3), sp.Integer(2)
    hull = convex_hull(part_spec({"ellipse": {"a": 3, "b": 2}}))
    g = grasp_function(hull)
    m0 = to_fraction(thr.subs({a: av, b: bv}))
    for m, want in ((m0 - Fraction(1, 100), True), (m0, False), (m0 + Fraction(1, 100), False)):
        F = frictional_orientations(hull, m)
        for reading in ("path", "literal"):
            n = len(deterministic_map(g, F, reading).steps())
            record_check(checked, f"Gamma_d ({reading}) has a step (friction_maps.deterministic_map)",
                         {"a": 3, "b": 2, "mu": str(m)}, n, want, (n > 0) == want)
    if ex is not None:
        # (3, 2), mu = 1/4 (the paper's Figure 8): rational boundary tangents
        m = sp.Rational(1, 4)
        us = [r.subs({a: av, b: bv, mu: m}) for r in ex["F_boundary_roots"]]
        um, up = sorted(to_fraction(x) for x in us)
        want = [(Orientation(1, -um), Orientation(1, um)), (Orientation(1, up), Orientation(-1, up)),
                (Orientation(-1, um), Orientation(-1, -um)), (Orientation(-1, -up), Orientation(1, -up))]
        F = frictional_orientations(hull, to_fraction(m))
        got = list(F.intervals)
        ok = len(got) == len(want) and all(any(x == p and y == q for p, q in want) for x, y in got)
        record_check(checked, "F = friction.frictional_orientations (interval by interval)", {"a": 3, "b": 2, "mu": "1/4"},
                     [(str(x), str(y)) for x, y in got], f"u_- = {um}, u_+ = {up}: " + ", ".join(
                   f"({p}, {q})" for p, q in want), ok)
