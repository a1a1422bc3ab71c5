"""Closed-form friction conditions for parametric part families.

A part family whose coefficients carry symbols (an ellipse with semi-axes
``a > b > 0``, a ``w x h`` rectangle, a circular sector whose quarter-angle
tangent is ``T``) is run through the *same* formulas as the exact library,
with sympy as the symbolic layer (exact decisions inside the library stay on
python-flint):

* **ellipse** -- the elimination machinery of
  :mod:`exactgrasp.parts.branch` and :func:`exactgrasp.mechanics.bounds.mu_disk`
  with ``a``, ``b`` and ``mu`` symbolic: tangents ``T = (X'W - XW', Y'W -
  YW')``, the parallel-tangent polynomial ``par = TxA TyB - TyA TxB``
  (equation (2)), its branch factor (chosen by comparing with the library's
  ``branch_factor`` at a rational instance), ``D`` (d') and ``d`` as in
  ``branch._pair_system``, ``R(t, mu) = Res_s(F, D - mu d)`` and the
  discriminant of ``R`` in ``t``.  The paper's Figure 8 condition
  ``|2 mu a b / (a^2 - b^2)| < 1`` comes out of the computation.
* **rectangle**, **sector** -- the polygon code's constructions (edge
  orientation ``atan2(e_y, -e_x)``, vertex-pair orientation ``atan2(dx, dy)``,
  arc orientation ``atan2(sigma Ty, -sigma Tx)``, offsets as orientation
  differences, ``tan`` of an angle as cross / dot) applied to symbolic
  points.  The combinatorial structure is taken from the library's exact
  result at a rational sample; every predicate the library decides there is
  re-asked symbolically, and the result is valid wherever none of those
  predicates changes sign (the region is reported).

Every result is compared *exactly* with the library at rational instances
(the ``"checked"`` list); a disagreement raises :class:`ClosedFormError`.

>>> r = derive("ellipse", check=False)
>>> r["threshold"]
'mu_disk = (a**2 - b**2)/(2*a*b)'
>>> r["condition"]
'Gamma_d has a step iff 2*a*b*mu/(a**2 - b**2) < 1, i.e. |2*a*b*mu/(a**2 - b**2)| < 1'

References
----------
Rao & Goldberg (1994), section 2 (equations (2)-(6), frictional set F),
section 3.3 (Theorem 3: ``mu1 = tan(alpha1)``, ``mu2 = tan(alpha2)``) and
Figure 8 (the ellipse condition).
"""
from __future__ import annotations

from fractions import Fraction

import sympy as sp

from .errors import ExactGraspError


def _expr(x):
    """A sympy expression from a sympy object or an exact Python number (never
    from text: closed forms are built from the library's own data)."""
    if isinstance(x, sp.Basic):
        return x
    if isinstance(x, bool):
        raise TypeError("not a number")
    if isinstance(x, int):
        return sp.Integer(x)
    if isinstance(x, Fraction):
        return sp.Rational(x.numerator, x.denominator)
    raise TypeError(f"closed forms take sympy expressions or exact rationals, not {type(x).__name__}")

__all__ = ["FAMILIES", "derive", "ClosedFormError"]

FAMILIES = ("ellipse", "rectangle", "sector")


class ClosedFormError(ExactGraspError):
    """A symbolic derivation disagreed with the exact library, or a sample
    is degenerate (a predicate vanishes at the sample but not identically)."""


def derive(family: str, **opts) -> dict:
    """Derive closed-form friction conditions for a parametric part family.

    Parameters
    ----------
    family : str
        One of :data:`FAMILIES`.
    **opts
        ``check`` (bool, default True): compare with the exact library at
        rational instances.  ``instances``: extra parameter values to check
        (ellipse: ``(a, b)`` pairs; rectangle: ``(w, h)`` pairs; sector:
        ``T`` values).  Rectangle: ``samples`` (default ``((2, 1), (1, 2))``).
        Sector: ``samples`` (default ``("3/17", "3/10")``).  Ellipse:
        ``boundary`` (bool, default True): also the boundary of F.

    Returns
    -------
    dict
        ``family``, ``parameters``, ``assumptions``, ``derivation`` (list of
        short strings), ``condition``, ``threshold``, ``results`` (name ->
        closed form as text), ``cases`` (rectangle, sector: per region),
        ``checked`` (exact comparisons with the library) and ``_expr`` (the
        sympy expressions; not JSON-serialisable).

    Raises
    ------
    ValueError
        Unknown family or option.
    ClosedFormError
        A check against the library failed or a sample is degenerate.
    """
    if family not in FAMILIES:
        raise ValueError(f"family must be one of {', '.join(FAMILIES)}, not {family!r}")
    allowed = _OPTIONS[family]
    bad = sorted(set(opts) - set(allowed))
    if bad:
        raise ValueError(f"unknown option(s) {', '.join(bad)} for {family!r} (valid: {', '.join(allowed)})")
    return _DERIVERS[family](**opts)


# ====================================================================== helpers

def _frac(v) -> Fraction:
    """A sympy (or Python) rational as a Fraction."""
    v = sp.Rational(v)
    return Fraction(int(v.p), int(v.q))


def _lib_num(v):
    """A library number (int, Fraction, Real) as a sympy Rational when rational."""
    from .numbers import Real
    if isinstance(v, Real):
        if not v.is_rational():
            return None
        v = v.to_fraction()
    v = Fraction(v)
    return sp.Rational(v.numerator, v.denominator)


def _same_number(lib, sym) -> bool:
    """Exact equality of a library value and a sympy rational."""
    if lib is None or sym is None:
        return lib is None and sym is None
    q = _lib_num(lib)
    return q is not None and sp.Rational(sym) == q


def _from_mpoly(f, gens):
    """A python-flint fmpz_mpoly as a sympy expression in ``gens``."""
    out = sp.Integer(0)
    for exps, c in f.to_dict().items():
        term = sp.Integer(int(c))
        for g, e in zip(gens, exps):
            term *= g ** int(e)
        out += term
    return sp.expand(out)


def _proportional(e1, e2):
    """The constant c with e1 = c e2 (None if the two are not proportional)."""
    if e2 == 0:
        return None
    q = sp.cancel(_expr(e1) / e2)
    return q if q.is_number and q != 0 else None


def _pretty(e, subs) -> str:
    """A rational function as text, its denominator written positive at ``subs``
    (2*T/(1 - T**2) rather than -2*T/((T - 1)*(T + 1)))."""
    if e is None:
        return "none"
    num, den = sp.fraction(sp.cancel(_expr(e)))
    if den.subs(subs) < 0:
        num, den = -num, -den
    n, d = sp.factor_terms(sp.expand(num)), sp.factor_terms(sp.expand(den))
    if d == 1:
        return str(n)
    ns = f"({n})" if isinstance(n, sp.Add) else str(n)
    ds = str(d) if (d.is_Symbol or d.is_Integer) else f"({d})"
    return f"{ns}/{ds}"


def _bound_texts(bnd, subs) -> dict:
    return {k: (str(v) if isinstance(v, _Ang) else _pretty(v, subs)) for k, v in bnd.items()}


def _interval_text(iv, var) -> str:
    lo = f"{iv.left} {'<' if iv.left_open else '<='} "
    hi = f" {'<' if iv.right_open else '<='} {iv.right}"
    return f"{lo}{var}{hi}"


def _check(checked, what, instance, library, closed, equal):
    checked.append({"quantity": what, "instance": instance, "library": str(library),
                    "closed_form": str(closed), "equal": bool(equal)})
    if not equal:
        raise ClosedFormError(f"{what} at {instance}: library {library} != closed form {closed}")


def _spec(d):
    from .parts.loader import part_from_dict
    return part_from_dict(dict(d, name=d.get("name", "closedform-instance")))


# ===================================================== sign predicates (recorded)

class _Signs:
    """Exact sign predicates on expressions in the parameters.

    Each sign is decided at a rational sample (where the library computed
    the structure); every factor whose sign is not implied by the base
    assumptions is recorded as a validity condition ``f > 0`` (a sufficient
    condition for the same decision elsewhere).  A predicate that vanishes at
    the sample but not identically makes the sample degenerate."""

    def __init__(self, sample, decide):
        self.sample = {k: sp.Rational(v) for k, v in sample.items()}
        self.decide = decide
        self.conditions = []
        self._seen = set()
        self.calls = 0

    def at(self, e):
        return _expr(e).subs(self.sample)

    def sign(self, expr, why="") -> int:
        self.calls += 1
        e = sp.cancel(sp.together(_expr(expr)))
        if e == 0:
            return 0
        v = self.at(e)
        if v == 0:
            raise ClosedFormError(f"degenerate sample {self.sample}: {e} vanishes there but not identically"
                                  + (f" ({why})" if why else ""))
        s = 1 if v > 0 else -1
        for part in sp.fraction(e):
            if not part.free_symbols:
                continue
            _, facs = sp.factor_list(part)
            for f, _m in facs:
                known = self.decide(f)
                fv = self.at(f)
                if known is not None:
                    if known * fv <= 0:  # pragma: no cover - the sample violates the assumptions
                        raise ClosedFormError(f"sample {self.sample} violates the assumptions ({f})")
                    continue
                g = f if fv > 0 else -f
                key = sp.expand(g)
                if key not in self._seen:
                    self._seen.add(key)
                    self.conditions.append(g)
        return s


def _decide_positive_symbols(f):
    """Sign of f when implied by its symbols being positive (None if not)."""
    if f.is_positive:
        return 1
    if f.is_negative:
        return -1
    return None


# ============================================= symbolic orientations (atan2(y, x))

class _Ang:
    """A symbolic orientation atan2(y, x), as :class:`~exactgrasp.numbers.Orientation`."""

    __slots__ = ("x", "y")

    def __init__(self, x, y):
        self.x, self.y = sp.cancel(_expr(x)), sp.cancel(_expr(y))

    def plus_pi(self):
        return _Ang(-self.x, -self.y)

    def __add__(self, o):
        a, b, c, d = self.x, self.y, o.x, o.y
        return _Ang(a * c - b * d, a * d + b * c)

    def __sub__(self, o):
        a, b, c, d = self.x, self.y, o.x, o.y
        return _Ang(a * c + b * d, b * c - a * d)

    def normalized(self, S):
        """The same angle with a primitive polynomial direction vector."""
        nx, dx = sp.fraction(sp.together(self.x))
        ny, dy = sp.fraction(sp.together(self.y))
        L = sp.lcm(dx, dy)
        X, Y = sp.cancel(self.x * L), sp.cancel(self.y * L)
        if S.sign(L, "denominator") < 0:
            X, Y = -X, -Y
        g = sp.gcd(X, Y)
        if g != 0 and g != 1:
            if S.sign(g, "common factor") < 0:
                g = -g
            X, Y = sp.cancel(X / g), sp.cancel(Y / g)
        return _Ang(sp.factor(X), sp.factor(Y))

    def at(self, S):
        from .numbers import Orientation
        return Orientation(_frac(S.at(self.x)), _frac(S.at(self.y)))

    def tan(self):
        return sp.factor(sp.cancel(self.y / self.x))

    def __str__(self):
        return f"atan2({self.y}, {self.x})"


_ZERO = _Ang(1, 0)
_HALF_PI = _Ang(0, 1)


def _half(a, S):
    sy = S.sign(a.y, "half-plane")
    return 0 if sy > 0 or (sy == 0 and S.sign(a.x, "half-plane") > 0) else 1


def _cmp(a, b, S):
    """Orientation._cmp: order of the representatives in [0, 2 pi)."""
    h1, h2 = _half(a, S), _half(b, S)
    if h1 != h2:
        return -1 if h1 < h2 else 1
    return -S.sign(a.x * b.y - a.y * b.x, "cyclic order")


def _lt(a, b, S):
    return _cmp(a, b, S) < 0


def _eq(a, b, S):
    return (S.sign(a.x * b.y - a.y * b.x, "equal orientations") == 0
            and S.sign(a.x * b.x + a.y * b.y, "equal orientations") > 0)


def _ccw_between(a, x, b, S):
    if _eq(a, b, S):
        return True
    if _lt(a, b, S):
        return not _lt(x, a, S) and _lt(x, b, S)
    return not _lt(x, a, S) or _lt(x, b, S)


# ===================================================================== ellipse

def _derive_ellipse(check=True, instances=(), boundary=True):
    a, b = sp.symbols("a b", positive=True)
    mu = sp.Symbol("mu", nonnegative=True)
    t, s = sp.symbols("t s", real=True)
    c = sp.Symbol("c", positive=True)  # a = b + c encodes a > b

    def decide(f):
        """Sign of f under a > b > 0, mu >= 0 (substituting a = b + c)."""
        g = sp.factor(sp.expand(f.subs(a, b + c)))
        return _decide_positive_symbols(g)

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
    from .parts import branch
    from .parts.hull import convex_hull
    from .mechanics.diameter import contact_events, _sorted
    XA, YA, WA, XB, YB, WB = (sp.expand(e.subs(inst)) for e in arcs)
    hull = convex_hull(_spec({"ellipse": {"a": inst[a], "b": inst[b]}}))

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
        lo, hi = _sorted(u.t_start, u.t_end)
        F = branch.branch_factor(u.feature, partner, lo, hi)
        par_l, _facs, _tg, sup_l, dpr_l = branch._pair_system(branch._key(u.feature), branch._key(l.feature))
        Fs = _from_mpoly(F, (t, s))
        support, dprime, par = (sp.expand(p.subs(inst)) for p in polys)
        for name, lib, sym in (("par", par_l, par), ("d (support)", sup_l, support), ("D (dprime)", dpr_l, dprime)):
            k = _proportional(_from_mpoly(lib, (t, s)), sym)
            _check(checked, f"ellipse {name} vs branch._pair_system", {"a": inst[a], "b": inst[b]},
                   _from_mpoly(lib, (t, s)), sym, k is not None and k > 0)
        for f in pfacs:
            if _proportional(Fs, f.subs(inst)) is not None:
                _check(checked, "ellipse branch factor vs branch.branch_factor", {"a": inst[a], "b": inst[b]},
                       Fs, f.subs(inst), True)
                return f, str(Fs).replace("t", "x").replace("s", "y")
        raise ClosedFormError(f"no factor of par matches the library's branch factor {Fs}")
    raise ClosedFormError("the library's hull has no arc-arc event with this arc pair")  # pragma: no cover


def _ellipse_checks(cases, thr, a, b, checked, ex, mu):
    from .parts.hull import convex_hull
    from .mechanics.bounds import mu_disk
    from .mechanics import frictional_orientations, deterministic_map, grasp_function
    from .numbers import Orientation
    for av, bv in cases:
        av, bv = sp.Rational(av), sp.Rational(bv)
        hull = convex_hull(_spec({"ellipse": {"a": str(av), "b": str(bv)}}))
        lib = mu_disk(hull)
        big, small = (av, bv) if av > bv else (bv, av)  # b > a: the ellipse turned by 90 degrees
        sym = thr.subs({a: big, b: small})
        _check(checked, "mu_disk = bounds.mu_disk(convex_hull(part))", {"a": str(av), "b": str(bv)}, lib, sym,
               _same_number(lib, sym))
    # steps of Gamma_d just below, at and above the threshold; F boundary
    av, bv = sp.Integer(3), sp.Integer(2)
    hull = convex_hull(_spec({"ellipse": {"a": 3, "b": 2}}))
    g = grasp_function(hull)
    m0 = _frac(thr.subs({a: av, b: bv}))
    for m, want in ((m0 - Fraction(1, 100), True), (m0, False), (m0 + Fraction(1, 100), False)):
        F = frictional_orientations(hull, m)
        for reading in ("path", "literal"):
            n = len(deterministic_map(g, F, reading).steps())
            _check(checked, f"Gamma_d ({reading}) has a step (friction_maps.deterministic_map)",
                   {"a": 3, "b": 2, "mu": str(m)}, n, want, (n > 0) == want)
    if ex is not None:
        # (3, 2), mu = 1/4 (the paper's Figure 8): rational boundary tangents
        m = sp.Rational(1, 4)
        us = [r.subs({a: av, b: bv, mu: m}) for r in ex["F_boundary_roots"]]
        um, up = sorted(_frac(x) for x in us)
        want = [(Orientation(1, -um), Orientation(1, um)), (Orientation(1, up), Orientation(-1, up)),
                (Orientation(-1, um), Orientation(-1, -um)), (Orientation(-1, -up), Orientation(1, -up))]
        F = frictional_orientations(hull, _frac(m))
        got = list(F.intervals)
        ok = len(got) == len(want) and all(any(x == p and y == q for p, q in want) for x, y in got)
        _check(checked, "F = friction.frictional_orientations (interval by interval)", {"a": 3, "b": 2, "mu": "1/4"},
               [(str(x), str(y)) for x, y in got], f"u_- = {um}, u_+ = {up}: " + ", ".join(
                   f"({p}, {q})" for p, q in want), ok)


# ======================================================== lifting the polygon code

class _SVertex:
    def __init__(self, name, x, y):
        self.name, self.x, self.y = name, _expr(x), _expr(y)
        self.is_arc = False


class _SArc:
    """A symbolic rational arc (X, Y)/W in the variable ``var`` on [ta, tb]."""

    def __init__(self, name, X, Y, W, var, ta, tb, S):
        self.name, self.X, self.Y, self.W, self.var = name, sp.expand(X), sp.expand(Y), sp.expand(W), var
        self.ta, self.tb = _expr(ta), _expr(tb)
        v = var
        self.Tx = sp.expand(sp.diff(X, v) * W - X * sp.diff(W, v))
        self.Ty = sp.expand(sp.diff(Y, v) * W - Y * sp.diff(W, v))
        kappa = sp.factor(self.Tx * sp.diff(self.Ty, v) - self.Ty * sp.diff(self.Tx, v))
        sg = _decide_positive_symbols(kappa)
        if sg is None:
            from .errors import UnsupportedError
            raise UnsupportedError(f"curvature sign of {kappa} is not constant under the assumptions")
        self.sigma = sg
        self.kappa = kappa
        self.is_arc = True

    def theta_at(self, tv):
        cx, cy = (-self.Tx, self.Ty) if self.sigma > 0 else (self.Tx, -self.Ty)
        return _Ang(cx.subs(self.var, tv), cy.subs(self.var, tv))

    def point(self, tv):
        w = self.W.subs(self.var, tv)
        return sp.cancel(self.X.subs(self.var, tv) / w), sp.cancel(self.Y.subs(self.var, tv) / w)

    def dprime_vs_point(self, q):
        """branch.point_poly(A, q, "dprime") with symbolic coefficients."""
        dx = self.X - self.W * q.x
        dy = self.Y - self.W * q.y
        f = sp.expand(-(dx * self.Tx + dy * self.Ty))
        return f if self.sigma > 0 else -f


def _lift(hull, vertices, arcs, S, der):
    """Re-derive the library's exact result at the sample with symbolic
    features: envelope, contact events, d' runs, Gamma.  Returns
    (pieces, events) with pieces (kind, start, end, fixed) and events
    (start, end, upper, lower) of symbolic objects."""
    from .errors import UnsupportedError
    from .mechanics.diameter import contact_events
    lib_pieces = hull.pieces
    feats = []  # per library piece: (symbolic feature, t_start, t_end)
    for p in lib_pieces:
        if p.is_arc:
            g = p.feature
            match = None
            for A in arcs:
                v = A.var
                lx, ly, lw = (sum(int(c) * v ** i for i, c in enumerate(cs)) for cs in (g.arc.X, g.arc.Y, g.arc.W))
                X, Y, W = (S.at(e) for e in (A.X, A.Y, A.W))
                if sp.expand(lx * W - X * lw) == 0 and sp.expand(ly * W - Y * lw) == 0 and A.sigma == g.sigma:
                    if not (S.at(A.ta) == _lib_num(g.ta) and S.at(A.tb) == _lib_num(g.tb)):
                        raise UnsupportedError(
                            f"at the sample the library splits {A.name} into convex pieces (piece [{g.ta}, {g.tb}]: "
                            f"it turns by more than 90 degrees); split arcs are not lifted")
                    match = A
            if match is None:
                raise ClosedFormError(f"library arc {g.arc} not among the symbolic arcs")

            def tsym(tv, A=match):
                for c in (A.ta, A.tb):
                    if S.at(c) == _lib_num(tv):
                        return c
                raise UnsupportedError("an envelope breakpoint inside an arc (a tangent from a point): "
                                       "not supported by the closed-form lift")
            feats.append((match, tsym(p.t_start), tsym(p.t_end)))
        else:
            pt = p.feature.point
            match = [V for V in vertices if S.at(V.x) == _lib_num(pt[0]) and S.at(V.y) == _lib_num(pt[1])]
            if len(match) != 1:
                raise ClosedFormError(f"library vertex {pt} not among the symbolic vertices")
            feats.append((match[0], None, None))
    n = len(feats)
    starts = []
    for k in range(n):
        cur, prev = feats[k], feats[k - 1]
        if cur[0].is_arc:
            st = cur[0].theta_at(cur[1])
        elif not prev[0].is_arc:
            ex_, ey_ = prev[0].x - cur[0].x, prev[0].y - cur[0].y
            st = _Ang(-ex_, ey_)  # polygon_envelope: the edge to the next ccw vertex, atan2(e_y, -e_x)
        else:
            px, py = prev[0].point(prev[2])
            if sp.cancel(px - cur[0].x) != 0 or sp.cancel(py - cur[0].y) != 0:
                raise UnsupportedError("a vertex joined to an arc by a tangent segment: not supported")
            st = prev[0].theta_at(prev[2])  # a corner at the arc's end
        st = st.normalized(S)
        if not st.at(S) == lib_pieces[k].start:
            raise ClosedFormError(f"envelope breakpoint {st} != library {lib_pieces[k].start}")
        starts.append(st)
    for k in range(n):
        S.sign(starts[k].x * starts[(k + 1) % n].y - starts[k].y * starts[(k + 1) % n].x, "envelope order")
        A = feats[k][0]
        if A.is_arc:  # arcs.convex_pieces: one piece turns by at most 90 degrees
            t0, t1 = A.theta_at(feats[k][1]), A.theta_at(feats[k][2])
            if S.sign(t0.x * t1.x + t0.y * t1.y, "arc turning <= 90 degrees") < 0:  # pragma: no cover
                raise ClosedFormError("an arc piece turning by more than 90 degrees")
    names = [f[0].name for f in feats]
    der.append("envelope (library at the sample, increasing theta): " + ", ".join(
        f"{nm} from {st}" for nm, st in zip(names, starts)))
    # contact events
    idx = {id(p): k for k, p in enumerate(lib_pieces)}
    bps = [(starts[k], lib_pieces[k].start) for k in range(n)] + \
          [(starts[k].plus_pi(), lib_pieces[k].start.plus_pi()) for k in range(n)]
    events = []
    for e in contact_events(hull):
        cands = [sa for sa, la in bps if la == e.start]
        if not cands:  # pragma: no cover - every event starts at a (shifted) envelope breakpoint
            raise ClosedFormError(f"event start {e.start} is no envelope breakpoint")
        st = cands[0]
        for c in cands[1:]:
            if not _eq(c, st, S):  # pragma: no cover - _eq raises on a coincidence at the sample only
                raise ClosedFormError("event breakpoints coincide at the sample only")
        events.append([st, None, feats[idx[id(e.upper)]], feats[idx[id(e.lower)]]])
    for k, ev in enumerate(events):
        ev[1] = events[(k + 1) % len(events)][0]
        S.sign(ev[0].x * ev[1].y - ev[0].y * ev[1].x, "event order")
    # d' runs (diameter._event_runs)
    runs = []
    kinds = []
    for st, en, up, lo in events:
        U, L = up[0], lo[0]
        if not U.is_arc and not L.is_arc:
            dx, dy = U.x - L.x, U.y - L.y
            sa = S.sign(dx * st.x - dy * st.y, "d' at event start")
            sb = S.sign(dx * en.x - dy * en.y, "d' at event end")
            if sa > 0 and sb < 0:
                star = _Ang(dy, dx).normalized(S)  # p - q vertical: atan2(dx, dy)
                rr = [(st, star, 1), (star, en, -1)]
            elif sa <= 0:
                rr = [(st, en, -1)]
            else:
                rr = [(st, en, 1)]
            kinds.append(f"{U.name}-{L.name}")
        elif U.is_arc != L.is_arc:
            A, q = (U, L) if U.is_arc else (L, U)
            f = A.dprime_vs_point(q)
            if f != 0:
                raise UnsupportedError(f"arc-vertex event with d' = {sp.factor(f)} not identically zero: root "
                                       f"tracking with parameters is not implemented")
            rr = [(st, en, 0)]
            kinds.append(f"{U.name}-{L.name} (d' = 0: {q.name} is the centre of {A.name})")
        else:
            raise UnsupportedError("arc-arc events are not lifted (use the elimination route, as for the ellipse)")
        runs += [r for r in rr if not _eq(r[0], r[1], S)]
    der.append(f"{len(events)} contact events: " + ", ".join(kinds) + "; d' sign on vertex-vertex events from "
               "dx*cos - dy*sin at both ends, split where p - q is vertical, atan2(dx, dy) (diameter._vv_runs)")
    merged = []
    for r in runs:
        if merged and merged[-1][2] == r[2]:
            merged[-1] = (merged[-1][0], r[1], r[2])
        else:
            merged.append(r)
    if len(merged) > 1 and merged[0][2] == merged[-1][2]:
        last = merged.pop()
        merged[0] = (last[0], merged[0][1], last[2])
    # grasp.grasp_from_runs
    pieces = []
    for s_, e_, sign in merged:
        if sign == 0:
            pieces.append(("ramp", s_, e_, None))
            continue
        target = e_ if sign < 0 else s_
        if pieces and pieces[-1][0] == "step" and _eq(pieces[-1][3], target, S):
            prev = pieces.pop()
            pieces.append(("step", prev[1], e_, target))
        else:
            pieces.append(("step", s_, e_, target))
    if len(pieces) > 1 and pieces[0][0] == "step" and pieces[-1][0] == "step" and _eq(pieces[0][3], pieces[-1][3], S):
        last = pieces.pop()
        pieces[0] = ("step", last[1], pieces[0][2], last[3])
    return pieces, events


def _compare_gamma(pieces, gamma, S):
    """Exact piece-by-piece equality of the lifted Gamma at the sample with the library's."""
    lib = list(gamma.pieces)
    if len(lib) != len(pieces):
        return False
    for k in range(len(lib)):
        rot = lib[k:] + lib[:k]
        if all(p[0] == q.kind and p[1].at(S) == q.start and p[2].at(S) == q.end
               and ((p[3] is None and q.fixed is None) or (p[3] is not None and q.fixed is not None
                                                           and p[3].at(S) == q.fixed))
               for p, q in zip(pieces, rot)):
            return True
    return False


def _slope_ratio(ev, th, S):
    """|D| / d of a symbolic event's configuration at th (bounds.slope_ratio)."""
    U, L = ev[2][0], ev[3][0]
    if U.is_arc or L.is_arc:
        return sp.Integer(0)  # only lifted when d' = 0 identically on the event
    dx, dy = U.x - L.x, U.y - L.y
    nx, ny = th.y, th.x
    D = dx * ny - dy * nx
    d = dx * nx + dy * ny
    if S.sign(d, "d > 0") <= 0:  # pragma: no cover
        raise ClosedFormError("non-positive jaw distance")
    sD = S.sign(D, "|D|")
    return sp.factor(sp.cancel(sD * D / d))


def _events_at(events, b, S):
    for i, e in enumerate(events):
        if _eq(e[0], b, S):
            return events[i - 1], e
    for e in events:
        if _ccw_between(e[0], b, e[1], S):
            return e, e
    raise ClosedFormError("orientation not covered")  # pragma: no cover


def _rmax(vals, S, pick_max=True):
    best = None
    for v in vals:
        if best is None:
            best = v
            continue
        sg = S.sign(v - best, "compare")
        if (sg > 0) if pick_max else (sg < 0):
            best = v
    return best


def _lifted_bounds(pieces, events, S):
    """Theorem 3 quantities (bounds.theorem3_bounds) on the lifted Gamma."""
    steps = [p for p in pieces if p[0] == "step"]
    offs = []
    for _k, a, c, b in steps:
        meas = (c - a).normalized(S)
        left, right = (b - a).normalized(S), (c - b).normalized(S)
        off = left if _lt(left, right, S) else right
        if _eq(b, a, S) or _eq(b, c, S):
            off = _ZERO
        offs.append((meas, off, right))
    a1 = a2 = a2p = None
    for meas, off, right in offs:
        if a1 is None or _lt(off, a1, S):
            a1 = off
        if a2 is None or _lt(a2, meas, S):
            a2 = meas
        if a2p is None or _lt(a2p, right, S):
            a2p = right

    def tan_of(x):
        return x.tan() if _lt(x, _HALF_PI, S) else None
    per_closure, per_interior = [], []
    for _k, _a, _c, b in steps:
        l, r = _events_at(events, b, S)
        rl, rr = _slope_ratio(l, b, S), _slope_ratio(r, b, S)
        per_closure.append(_rmax([rl, rr], S, pick_max=False) if l is not r else rl)
        per_interior.append(_rmax([rl, rr], S, pick_max=True) if l is not r else rl)
    cands = []
    for e in events:
        cands += [_slope_ratio(e, e[0], S), _slope_ratio(e, e[1], S)]
    return {
        "alpha1": a1, "alpha2": a2, "alpha2_paper": a2p,
        "mu1": tan_of(a1), "mu2": tan_of(a2), "mu2_paper": tan_of(a2p),
        "mu_critical": _rmax(per_closure, S, pick_max=False),
        "mu_critical_interior": _rmax(per_interior, S, pick_max=False),
        "mu_disk": _rmax(cands, S, pick_max=True),
    }


_BOUND_NAMES = ("mu1", "mu2", "mu2_paper", "mu_critical", "mu_critical_interior", "mu_disk")


def _check_bounds(checked, label, instance, bounds_sym, subs, lib_bounds):
    for name in _BOUND_NAMES:
        sym = bounds_sym[name]
        symv = None if sym is None else sp.Rational(sym.subs(subs))
        libv = getattr(lib_bounds, name)
        _check(checked, f"{label} {name} = bounds.theorem3_bounds(...).{name}", instance, libv,
               "none" if symv is None else symv, _same_number(libv, symv))


def _cond_text(conds):
    out = []
    for g in conds:
        fs = sorted(g.free_symbols, key=str)
        if len(fs) == 2 and sp.expand(g - (fs[0] - fs[1])) == 0:
            out.append(f"{fs[0]} > {fs[1]}")
        elif len(fs) == 2 and sp.expand(g - (fs[1] - fs[0])) == 0:
            out.append(f"{fs[1]} > {fs[0]}")
        else:
            out.append(f"{sp.expand(g)} > 0")
    return out


# =================================================================== rectangle

def _derive_rectangle(check=True, instances=(), samples=((2, 1), (1, 2))):
    from .parts.hull import convex_hull
    from .mechanics import grasp_function, theorem3_bounds
    w, h = sp.symbols("w h", positive=True)
    der, checked, cases, ex = [], [], [], {"symbols": (w, h)}
    verts = [_SVertex("(-w/2,-h/2)", -w / 2, -h / 2), _SVertex("(w/2,-h/2)", w / 2, -h / 2),
             _SVertex("(w/2,h/2)", w / 2, h / 2), _SVertex("(-w/2,h/2)", -w / 2, h / 2)]
    for wv, hv in samples:
        S = _Signs({w: wv, h: hv}, _decide_positive_symbols)
        hull = convex_hull(_spec({"rectangle": {"w": str(wv), "h": str(hv)}}))
        cder = [f"sample (w, h) = ({wv}, {hv}): structure from the library's exact result"]
        pieces, events = _lift(hull, verts, [], S, cder)
        gamma = grasp_function(hull)
        ok = _compare_gamma(pieces, gamma, S)
        _check(checked, "rectangle Gamma (lifted) = grasp.grasp_function", {"w": wv, "h": hv},
               gamma, "; ".join(f"{k}[{a}, {c})" + (f"->{b}" if b is not None else "") for k, a, c, b in pieces), ok)
        cder.append("Gamma: " + "; ".join(f"{k} [{a}, {c})" + (f" fixed {b}" if b is not None else "")
                                         for k, a, c, b in pieces))
        bnd = _lifted_bounds(pieces, events, S)
        conds = _cond_text(S.conditions)
        cder.append(f"offsets min(b - a, c - b) and tan as cross/dot: alpha1 = {bnd['alpha1']}, "
                    f"mu1 = tan(alpha1) = {bnd['mu1']}; alpha2 = {bnd['alpha2']} (>= pi/2: mu2 none); "
                    f"mu_disk = max |D|/d at event ends = {bnd['mu_disk']}; mu_critical = {bnd['mu_critical']}")
        cder.append(f"{S.calls} sign predicates; those not implied by w, h > 0: {', '.join(conds) or 'none'}")
        region = (f"{conds[0]} > 0" if len(conds) == 1 and " > " in conds[0] and "0" not in conds[0]
                  else ", ".join(conds + ["w > 0", "h > 0"]))
        der += cder
        lib = theorem3_bounds(hull)
        _check_bounds(checked, "rectangle", {"w": wv, "h": hv}, bnd, {w: wv, h: hv}, lib)
        cases.append({"region": region, "conditions": S.conditions, **_bound_texts(bnd, S.sample),
                      "_bounds": bnd, "_S": S})
    # combine the two regions: w > h and h > w (90-degree symmetry); w = h by continuity
    for c in cases:
        b_ = c["_bounds"]
        gap = sp.factor(b_["mu_disk"] - b_["mu1"])
        facs = sp.factor_list(sp.numer(sp.together(gap)))[1] + sp.factor_list(sp.denom(sp.together(gap)))[1]
        conds = {sp.expand(g) for g in c["conditions"]}
        ok = (all(_decide_positive_symbols(f) is not None or sp.expand(f) in conds or sp.expand(-f) in conds
                  for f, _m in facs) and c["_S"].at(gap) > 0)  # constant sign on the region, positive at the sample
        if not ok:  # pragma: no cover
            raise ClosedFormError(f"cannot order {b_['mu1']} and {b_['mu_disk']} on {c['region']}")
        der.append(f"on {c['region']}: mu_disk - mu1 = {_pretty(gap, c['_S'].sample)} > 0, so mu1 = {c['mu1']} "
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
            lib = theorem3_bounds(convex_hull(_spec({"rectangle": {"w": str(wv), "h": str(hv)}})))
            for name, e in (("mu1", mu1), ("mu_disk", mdisk)):
                v = e.subs({w: wv, h: hv})
                libv = getattr(lib, name)
                _check(checked, f"rectangle {name} = theorem3_bounds(...).{name}", {"w": str(wv), "h": str(hv)},
                       libv, v, _same_number(libv, v))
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


# ====================================================================== sector

def _derive_sector(check=True, instances=(), samples=("3/17", "3/10")):
    from .parts.hull import convex_hull
    from .mechanics import grasp_function, theorem3_bounds
    T = sp.Symbol("T", positive=True)
    u = sp.Symbol("u", real=True)
    der, checked, cases, ex = [], [], [], {"symbols": (T,)}
    c2, s2 = (1 - T ** 2) / (1 + T ** 2), 2 * T / (1 + T ** 2)
    verts = [_SVertex("O", 0, 0), _SVertex("P+", c2, s2), _SVertex("P-", c2, -s2)]
    domain = sp.Interval.Lopen(0, 1)
    der.append("part: arc (1 - u^2, 2u)/(1 + u^2), u in [-T, T] (angle 4 atan T), apex O = (0, 0); "
               "P+- = ((1 - T^2), +-2T)/(1 + T^2); base assumption 0 < T <= 1 (the loader's)")
    for tv in samples:
        tq = sp.Rational(tv)
        S = _Signs({T: tq}, _decide_positive_symbols)
        arc = _SArc("arc", 1 - u ** 2, 2 * u, 1 + u ** 2, u, -T, T, S)
        hull = convex_hull(_spec({"sector": {"r": 1, "t": str(tq)}}))
        cder = [f"sample T = {tq}: structure from the library's exact result (sigma = {arc.sigma}, "
                f"curvature numerator {arc.kappa})"]
        pieces, events = _lift(hull, verts, [arc], S, cder)
        gamma = grasp_function(hull)
        ok = _compare_gamma(pieces, gamma, S)
        _check(checked, "sector Gamma (lifted) = grasp.grasp_function", {"T": str(tq)}, gamma,
               "; ".join(f"{k}[{a}, {c})" + (f"->{b}" if b is not None else "") for k, a, c, b in pieces), ok)
        cder.append("Gamma: " + "; ".join(f"{k} [{a}, {c})" + (f" fixed {b}" if b is not None else "")
                                         for k, a, c, b in pieces))
        bnd = _lifted_bounds(pieces, events, S)
        region = domain
        for g in S.conditions:
            region = region & sp.solve_univariate_inequality(g > 0, T, relational=False, domain=domain)
        comp = _component(region, tq)
        bt = _bound_texts(bnd, S.sample)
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
                    f"{', '.join(_cond_text(S.conditions))}; valid for {_interval_text(comp, 'T')}")
        der += cder
        lib = theorem3_bounds(hull)
        _check_bounds(checked, "sector", {"T": str(tq)}, bnd, {T: tq}, lib)
        cases.append({"region": _interval_text(comp, "T"), "meaning": ", ".join(meaning), "_region": comp,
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
        from .parts.builtin import load_builtin
        pie = theorem3_bounds(convex_hull(load_builtin("pie-40")))
        pts = [("pie-40 (builtin)", sp.Rational(3, 17), pie)]
        for tv in extra:
            tq = sp.Rational(tv)
            pts.append((str(tq), tq, theorem3_bounds(convex_hull(_spec({"sector": {"r": 1, "t": str(tq)}})))))
        for label, tq, lib in pts:
            hit = [c for c in cases if tq in c["_region"]]
            if not hit:
                continue
            bnd = hit[0]["_bounds"]
            for name in ("mu1", "mu2", "mu_disk"):
                v = None if bnd[name] is None else bnd[name].subs(T, tq)
                libv = getattr(lib, name)
                _check(checked, f"sector {name} = theorem3_bounds(...).{name}", {"T": label}, libv, v,
                       _same_number(libv, v))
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


def _component(region, x):
    """The connected component of a union of intervals that contains x."""
    parts = region.args if isinstance(region, sp.Union) else (region,)
    for p in parts:
        if x in p:
            return p
    raise ClosedFormError(f"sample {x} outside its own validity region {region}")  # pragma: no cover


_DERIVERS = {"ellipse": _derive_ellipse, "rectangle": _derive_rectangle, "sector": _derive_sector}
_OPTIONS = {"ellipse": ("check", "instances", "boundary"),
            "rectangle": ("check", "instances", "samples"),
            "sector": ("check", "instances", "samples")}
