"""Sign of a contact polynomial along an arc (floor 3, predicates on input data).

Two questions share one mechanism: along a convex arc piece A, parametrised by
t, what is the sign of

* ``support(A) - support(partner)`` (hull construction: is the arc outside a
  point or another arc in that direction?), and
* ``d'(theta)`` (the diameter function's slope, paper section 1.1 / [16]),
  whose sign is ``cross(p - q, n)`` for upper contact p, lower contact q and
  upper normal n?

For a point partner the sign is that of one polynomial in t.  For an arc
partner B the contact on B is tied to t by parallel tangents,
``par(t, s) = Tx_A(t) Ty_B(s) - Ty_A(t) Tx_B(s) = 0`` (equation (2) of the
paper); the branch is the irreducible factor F of par that holds the actual
pairs, and sign changes can only happen at roots of ``Res_s(F, g)``.  Between
candidate roots the sign is read at a rational t, where the partner's
parameter s is an exactly isolated root.  When F divides g the sign is zero on
the whole interval (d constant: a ramp).

Signs are decided exactly (real algebraic numbers with a ball filter).
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from functools import lru_cache
from math import lcm


from ..algebra import poly as P
from ..numbers import Real, poly_sign_at, rational_between, Orientation, certified_sign
from ..numbers.real import common_root_possible, horner_ball

__all__ = ["PointPartner", "ArcPartner", "CirclePartner", "PointContact", "CircleContact", "sign_runs", "STATS"]

#: counters: eliminations actually computed and served from cache
STATS = {"eliminations": 0, "cache_hits": 0}


@dataclass(frozen=True)
class PointPartner:
    point: tuple
    kind: object  # "support" (d), "dprime" (D = d') or ("comb", kD, kd): kD D + kd d


@dataclass(frozen=True, eq=False)
class ArcPartner:
    geom: object  # ArcGeom
    s_start: object
    s_end: object
    same_direction: bool
    kind: object


@dataclass(frozen=True, eq=False)
class CirclePartner:
    """A circular arc (parts/circles.py) as the partner of a rational arc
    piece, for ``kind = "support"`` only: the sign of support(A) -
    support(circle), i.e. of ``(c(t) - C).n(t) - r`` (see
    :class:`CircleContact`; centre and squared radius exact, rational or
    real algebraic).  For the slope ``d'`` a circle behaves like a
    vertex at its centre (``cross(r n, n) = 0``): use a PointPartner there."""

    center: tuple
    r2: object


def _int_scaled(px, py):
    px, py = Fraction(px), Fraction(py)
    L = lcm(px.denominator, py.denominator)
    return int(px * L), int(py * L), L


def _is_rational(c) -> bool:
    return not isinstance(c, Real) or c.is_rational()


def _as_fraction(c) -> Fraction:
    return c.to_fraction() if isinstance(c, Real) else Fraction(c)


def point_poly(A, point, kind) -> P.fmpz_poly:
    """Univariate polynomial in t whose sign is the asked sign, for a point
    with rational coordinates (see :class:`PointContact` for any point)."""
    if not (_is_rational(point[0]) and _is_rational(point[1])):
        from ..errors import UnsupportedError
        raise UnsupportedError("this computation needs rational vertex coordinates on a part with curves")
    px, py, L = _int_scaled(_as_fraction(point[0]), _as_fraction(point[1]))
    dx = A.X * L - A.W * px   # L W (x(t) - px)
    dy = A.Y * L - A.W * py
    support = dx * A.Ty - dy * A.Tx       # (c - p) . n,  n = sigma (Ty, -Tx)
    dprime = -(dx * A.Tx + dy * A.Ty)     # cross(c - q, n) = -sigma ((c-q) . T)
    f = _combine(kind, support, dprime)
    return f if A.sigma > 0 else -f


def point_terms(A, kind):
    """``(f0, f1, f2)``, integer polynomials in t: for the point (px, py) the
    asked sign is that of ``f0 + px f1 + py f2`` (the contact polynomials are
    affine in the point's coordinates)."""
    X, Y, W, Tx, Ty = A.X, A.Y, A.W, A.Tx, A.Ty
    support = (X * Ty - Y * Tx, -(W * Ty), W * Tx)
    dprime = (-(X * Tx + Y * Ty), W * Tx, W * Ty)
    out = tuple(_combine(kind, a, b) for a, b in zip(support, dprime))
    return out if A.sigma > 0 else tuple(-f for f in out)


class PointContact:
    """The contact polynomial of an arc A and a point with exact (rational or
    real algebraic) coordinates, ``f(t) = f0 + px f1 + py f2``.

    ``norm`` is a non-zero integer polynomial whose real roots include every
    real root of f (or the zero polynomial exactly when f is identically
    zero): f itself for a rational point, else the product of f over the
    conjugates of the irrational coordinates, formed by resultants (for one
    irrational coordinate u with minimal polynomial m of degree k,
    ``sum_j m_j (-f0)^j f1^(k-j)``; for two, that polynomial in (t, v) with
    its factors free of t removed, then Res_v with the minimal polynomial of
    v).  Roots of the norm that are not roots of f are harmless extra
    candidates: :meth:`sign` at rational t decides exactly (certified filter,
    exact fallback).
    """

    def __init__(self, A, point, kind):
        terms = point_terms(A, kind)
        rats = [_as_fraction(c) for c in point if _is_rational(c)]
        L = lcm(*[q.denominator for q in rats]) if rats else 1
        f0, rest = terms[0] * L, []   # L f: the same sign
        for fk, c in zip(terms[1:], point):
            if _is_rational(c):
                q = _as_fraction(c) * L
                f0 = f0 + fk * int(q)
            else:
                rest.append((fk * L, c))
        self.f0, self.rest = f0, rest
        self.norm = _norm(f0, rest)

    def sign(self, t) -> int:
        if not self.rest:
            return poly_sign_at(self.f0, t)
        cs = [P.value_at(self.f0, t)] + [P.value_at(g, t) for g, _ in self.rest]
        vs = [v for _, v in self.rest]
        if len(vs) == 1:
            return certified_sign(lambda c0, c1, u: c0 + c1 * u, cs[0], cs[1], vs[0])
        return certified_sign(lambda c0, c1, c2, u, v: c0 + c1 * u + c2 * v, cs[0], cs[1], cs[2], vs[0], vs[1])


class CircleContact:
    """The sign of ``support(A) - support(circle)`` along a rational arc piece
    A at the orientation of its point c(t): ``(c(t) - C).n(t) - r`` for a
    circle of centre C and squared radius ``r2`` (exact: rational or real
    algebraic).

    With ``f = W (c - C).N`` (affine in C: ``f0 + Cx f1 + Cy f2``,
    :func:`point_terms`; ``W > 0`` on the arc, ``N`` the outward normal
    ``sigma (Ty, -Tx)``) the difference is ``(f - r W |N|)/(W |N|)``, so its
    sign is that of ``f - sqrt(r2 H)``, ``H = W^2 (Tx^2 + Ty^2) > 0``: -1
    where ``f <= 0``, else the sign of ``G = f^2 - r2 H``.  The sign can
    change only at real roots of ``G`` (where ``f = sqrt(r2 H)``): the
    parameters of the arc's tangent lines at distance r from C, i.e. the
    common tangents of arc and circle.  ``norm`` is an integer polynomial
    whose real roots include those of G: G itself (cleared of denominators)
    for rational C and r2, else the product of G over the conjugates of the
    irrational ones (resultants with their minimal polynomials; extra roots
    are harmless candidates: the sign is read between them).  A zero
    ``norm`` means the arc lies on the circle (G = 0: the sign is 0 where
    f > 0); that needs rational data."""

    def __init__(self, A, center, r2):
        f0, f1, f2 = point_terms(A, "support")
        H = (A.W * A.W) * (A.Tx * A.Tx + A.Ty * A.Ty)
        rats = [_as_fraction(c) for c in (center[0], center[1], r2) if _is_rational(c)]
        L = lcm(*[q.denominator for q in rats]) if rats else 1
        # F = L f = F0 + sum_k Fk c_k over the irrational coordinates c_k
        F0, alg = f0 * L, []
        for fk, c in ((f1, center[0]), (f2, center[1])):
            if _is_rational(c):
                F0 = F0 + fk * int(_as_fraction(c) * L)
            else:
                alg.append((fk * L, c))
        self.F0, self.alg, self.H = F0, alg, H
        # r2 L^2 H, with r2 = p/q rational (G scaled by q) or irrational
        if _is_rational(r2):
            q = _as_fraction(r2)
            self.q, self.rH, self.s = q.denominator, H * (q.numerator * L * L), None
        else:
            self.q, self.rH, self.s = 1, H * (L * L), r2
        self.norm = self._norm()

    def _norm(self):
        if not self.alg and self.s is None:
            return (self.F0 * self.F0) * self.q - self.rH
        names = ("t",) + tuple(f"u{k}" for k in range(len(self.alg))) + (("s",) if self.s is not None else ())
        ctx = P.mpoly_context(names)
        gens = ctx.gens()

        def lift(f):
            return ctx.from_dict({(i,) + (0,) * (len(names) - 1): int(c) for i, c in enumerate(f.coeffs()) if c})
        Fm = lift(self.F0)
        for k, (fk, _) in enumerate(self.alg):
            Fm = Fm + lift(fk) * gens[1 + k]
        G = Fm * Fm * self.q - lift(self.rH) * (gens[-1] if self.s is not None else 1)
        vals = [c for _, c in self.alg] + ([self.s] if self.s is not None else [])
        for k, v in enumerate(vals):
            var = names[1 + k]
            m = v.minimal_polynomial
            g = gens[1 + k]
            mp = ctx.from_dict({})
            for i, c in enumerate(m.coeffs()):
                if c:
                    mp = mp + g ** i * int(c)
            G = G.resultant(mp, var)
        d = {}
        for exps, c in G.to_dict().items():
            d[exps[0]] = int(c)
        if not d:  # pragma: no cover - impossible, see below
            # G vanishes identically for some conjugate data only if the curve
            # (rational coefficients, so Galois-invariant) lies on that circle,
            # hence on all conjugate circles; but a circle through three
            # rational points has a rational centre and squared radius
            from ..errors import UnsupportedError
            raise UnsupportedError("a rational curve on a circle of irrational centre or radius")
        return P.fmpz_poly([d.get(i, 0) for i in range(max(d) + 1)])

    def sign(self, t) -> int:
        if isinstance(t, Real):  # pragma: no cover - sign_runs samples at rationals
            raise TypeError("CircleContact.sign needs a rational parameter")
        c0 = P.value_at(self.F0, t)
        cs = [P.value_at(fk, t) for fk, _ in self.alg]
        vs = [v for _, v in self.alg]
        h = P.value_at(self.rH, t)
        k = len(cs)
        if k == 0:
            fsign = (c0 > 0) - (c0 < 0)
        else:
            fsign = certified_sign(lambda *a: a[0] + sum(a[1 + i] * a[1 + k + i] for i in range(k)), c0, *cs, *vs)
        if fsign <= 0:
            return -1
        if k == 0 and self.s is None:
            g = c0 * c0 * self.q - h
            return (g > 0) - (g < 0)
        s = self.s if self.s is not None else 1
        return certified_sign(lambda *a: (a[0] + sum(a[1 + i] * a[1 + k + i] for i in range(k))) ** 2 * self.q
                              - a[-2] * a[-1], c0, *cs, *vs, s, h)


def _hom_norm(f0, g, m):
    """sum_j m_j (-f0)^j g^(k-j): prod over the roots u_i of m of (f0 + u_i g),
    up to a non-zero constant (f0, g univariate or bivariate)."""
    cs = [int(c) for c in m.coeffs()]
    k = len(cs) - 1
    acc = None
    for j, mj in enumerate(cs):
        if mj == 0:
            continue
        term = (-f0) ** j * g ** (k - j) * mj
        acc = term if acc is None else acc + term
    return acc


def _norm(f0, rest):
    if not rest:
        return f0
    if len(rest) == 1:
        (g, u), = rest
        return _hom_norm(f0, g, u.minimal_polynomial)
    (g1, u), (g2, v) = rest
    y = P.BIVARIATE.gens()[1]
    H = _hom_norm(_bx(f0) + y * _bx(g2), _bx(g1), u.minimal_polynomial)
    if H.is_zero():
        return P.fmpz_poly([])
    # drop the factors free of t (they vanish identically at a conjugate of v)
    byx = {}
    for (i, j), c in H.to_dict().items():
        byx.setdefault(i, {})[j] = int(c)
    cont = None
    for d in byx.values():
        cy = P.fmpz_poly([d.get(j, 0) for j in range(max(d) + 1)])
        cont = cy if cont is None else cont.gcd(cy)
    if cont is not None and cont.degree() > 0:
        H = H / _by(cont)
    return P.resultant_y(H, _by(v.minimal_polynomial))


def _combine(kind, support, dprime):
    """kind "support" -> d, "dprime" -> D, ("comb", kD, kd) -> kD D + kd d."""
    if kind == "support":
        return support
    if kind == "dprime":
        return dprime
    _, kD, kd = kind
    return dprime * kD + support * kd


def _bx(f):
    return P.to_bivariate(f, "x")


def _by(f):
    return P.to_bivariate(f, "y")


@lru_cache(maxsize=None)
def _pair_system(akey, bkey):
    """For arcs A (x = t) and B (y = s): the parallel-tangent polynomial
    par (eq. (2)), its irreducible factors, the tangents, and the two contact
    polynomials D (= d', kind "dprime") and d (kind "support")."""
    A, B = _GEOMS[akey], _GEOMS[bkey]
    STATS["eliminations"] += 1
    XA, YA, WA, TxA, TyA = (_bx(f) for f in (A.X, A.Y, A.W, A.Tx, A.Ty))
    XB, YB, WB, TxB, TyB = (_by(f) for f in (B.X, B.Y, B.W, B.Tx, B.Ty))
    par = TxA * TyB - TyA * TxB
    dx = XA * WB - XB * WA
    dy = YA * WB - YB * WA
    support = dx * TyA - dy * TxA
    dprime = -(dx * TxA + dy * TyA)
    if A.sigma < 0:
        support, dprime = -support, -dprime
    _, facs = par.factor()
    facs = tuple(f for f, _ in facs if P.degree_y(f) > 0)
    return par, facs, (TxA, TyA, TxB, TyB), support, dprime


def _arc_system(akey, bkey, kind):
    """(par, g, factors, tangents) with g the contact polynomial of kind."""
    par, facs, tangents, support, dprime = _pair_system(akey, bkey)
    return par, _combine(kind, support, dprime), facs, tangents


_GEOMS = {}


def _key(geom):
    k = (geom.arc, str(geom.ta), str(geom.tb), geom.sigma)
    _GEOMS.setdefault(k, geom)
    return k


def _partner_s(A, partner: ArcPartner, t, system):
    """The partner parameter s paired with the rational t."""
    par, g, facs, (TxA, TyA, TxB, TyB) = system
    B = partner.geom
    lo, hi = partner.s_start, partner.s_end
    if hi < lo:
        lo, hi = hi, lo
    f = P.subs_x(par, t)
    want = 1 if partner.same_direction else -1
    txa, tya = P.value_at(A.Tx, t), P.value_at(A.Ty, t)
    L = lcm(txa.denominator, tya.denominator)
    dotp = B.Tx * int(txa * L) + B.Ty * int(tya * L)  # T_A(t) . T_B(s) as a poly in s
    sign_sigma = A.sigma * B.sigma
    found = []
    for r in Real.roots(f):
        if lo <= r <= hi and sign_sigma * poly_sign_at(dotp, r) == want:
            found.append(r)
    if len(found) != 1:  # pragma: no cover - injective Gauss maps make it unique
        raise AssertionError(f"expected one paired parameter, found {len(found)}")
    return found[0]


_BRANCH = {}


def branch_factor(A, partner: ArcPartner, lo, hi):
    """The irreducible factor of the parallel-tangent polynomial (2) that
    holds the contact pairs of A (t in (lo, hi)) and the partner arc: found by
    an exact zero test at one rational pair, then cached per pair of arcs."""
    akey, bkey = _key(A), _key(partner.geom)
    ck = (akey, bkey, partner.same_direction)
    F = _BRANCH.get(ck)
    if F is not None:
        STATS["cache_hits"] += 1
        return F
    system = _arc_system(akey, bkey, "support")
    facs = system[2]
    tm = rational_between(lo, hi)
    sm = _partner_s(A, partner, tm, system)
    for fac in facs:
        if poly_sign_at(P.subs_x(fac, tm), sm) == 0:
            F = fac
            break
    assert F is not None
    _BRANCH[ck] = F
    return F


#: three variables: x = t (arc A), y = s (arc B), z = mu (kept symbolic; used by
#: mechanics.bounds for the critical friction)
TRIVARIATE = P.TRIVARIATE
_ELIM = {}


def _lift3(g):
    return TRIVARIATE.from_dict({(i, j, 0): int(c) for (i, j), c in g.to_dict().items()})


def eliminant(akey, bkey, kind, F):
    """Res_s(F, g) for the contact polynomial g of ``kind``, in t, cached
    per (pair, kind, branch).

    For a friction kind ("comb", b, -+a) this is Res_s(F, b D -+ a d) for
    the given mu = a/b: a bivariate resultant is several times cheaper than
    one with mu symbolic followed by a substitution (measured: 0.03 against
    0.18 ms per sign on a cubic-conic pair), so a new mu costs one small
    resultant; the pair system and the branch factor are shared by all mu."""
    ck = (akey, bkey, kind, str(F))
    R = _ELIM.get(ck)
    if R is None:
        R = P.resultant_y(F, _arc_system(akey, bkey, kind)[1])
        _ELIM[ck] = R
        STATS["eliminations"] += 1
    else:
        STATS["cache_hits"] += 1
    return R


def _coeffs_in_y(g):
    """g(x, y) as the list, by power of y, of its coefficients (integer
    coefficient lists in x, constant term first)."""
    d = g.to_dict()
    degy = max((j for _, j in d), default=-1)
    out = [dict() for _ in range(degy + 1)]
    for (i, j), c in d.items():
        out[j][i] = int(c)
    return [[row.get(i, 0) for i in range(max(row, default=-1) + 1)] for row in out]


def _genuine(cands, F, g, partner):
    """Drop candidate roots t = r of Res_s(F, g) above which F(r, s) and
    g(r, s) have no common real root s on the partner arc.

    Pairing by ball arithmetic: the roots s of F(r, s) (balls, from the
    t-ball of r) that are certainly non-real, certainly off the partner's
    parameter range, or at which g(r, s) certainly does not vanish are
    excluded; a candidate with every root excluded is spurious, exactly.  A
    genuine root is never excluded (there g(r, s) = 0, so its ball holds 0),
    and every doubt keeps the candidate, which is harmless: the sign does not
    change there.  No Groebner basis: a few small ball evaluations per
    candidate, whatever the degrees."""
    lo, hi = partner.s_start, partner.s_end
    if hi < lo:
        lo, hi = hi, lo
    Fc, gc = _coeffs_in_y(F), _coeffs_in_y(g)
    if len(Fc) < 2:
        return list(cands)
    return [r for r in cands if _may_pair(r, Fc, gc, lo, hi)]


def _may_pair(r, Fc, gc, lo, hi):
    return common_root_possible(r, Fc, gc, lo, hi)


def _horner_ball(f, b):
    return horner_ball(f, b)


def _rational_below(x) -> Fraction:
    if isinstance(x, Real):
        return x.isolating_interval()[0]
    return Fraction(x)


def _rational_above(x) -> Fraction:
    if isinstance(x, Real):
        return x.isolating_interval()[1]
    return Fraction(x)


def _roots_between(f, lo, hi):
    """The real roots of the non-zero f strictly between the exact lo < hi,
    increasing: isolated in a rational interval around (lo, hi) only (not
    all complex roots of f), then compared with lo and hi exactly."""
    out = []
    for it in P.real_roots_between(f, _rational_below(lo), _rational_above(hi)):
        r = Real(it) if isinstance(it, Fraction) else Real._algebraic(*it)
        if lo < r < hi:
            out.append(r)
    return out


def sign_runs(A, t_from, t_to, th_from: Orientation, th_to: Orientation, partner, flip=False,
              merge_equal=True):
    """Runs ``(theta_start, theta_end, sign)`` covering [th_from, th_to) in
    increasing theta, where theta runs with A's parameter from t_from to t_to.

    ``flip``: A is the *lower* contact (its theta is the arc's plus pi).
    ``merge_equal=False`` keeps zeros at which the sign does not change (a
    touching zero) as run boundaries: open sets defined by a strict
    inequality exclude them.
    """
    lo, hi = (t_from, t_to) if t_from < t_to else (t_to, t_from)
    if isinstance(partner, PointPartner):
        pc = PointContact(A, partner.point, partner.kind)
        f = pc.norm
        if f.is_zero():
            return [(th_from, th_to, 0)]
        cands = _roots_between(f, lo, hi)
        signer = pc.sign
    elif isinstance(partner, CirclePartner):
        cc = CircleContact(A, partner.center, partner.r2)
        cands = _roots_between(cc.norm, lo, hi) if not cc.norm.is_zero() else []
        signer = cc.sign
    else:
        akey, bkey = _key(A), _key(partner.geom)
        system = _arc_system(akey, bkey, partner.kind)
        par, g, facs, _ = system
        F = branch_factor(A, partner, lo, hi)
        if (g % F).is_zero():
            return [(th_from, th_to, 0)]
        R = eliminant(akey, bkey, partner.kind, F)
        cands = _roots_between(R, lo, hi) if not R.is_zero() else []
        if cands:
            cands = _genuine(cands, F, g, partner)

        def signer(t):
            s = _partner_s(A, partner, t, system)
            return poly_sign_at(P.subs_x(g, t), s)
    bounds = [lo] + cands + [hi]
    gaps = []
    for a, b in zip(bounds, bounds[1:]):
        tr = rational_between(a, b)
        gaps.append((a, b, signer(tr)))
    merged = []
    for a, b, s in gaps:
        if merge_equal and merged and merged[-1][2] == s:
            merged[-1] = (merged[-1][0], b, s)
        else:
            merged.append((a, b, s))
    # to theta
    def th(t):
        o = A.theta_at_exact(t)
        A.remember(o, t)
        return o.plus_pi() if flip else o
    runs = []
    for a, b, s in merged:
        ta_th = th_from if a == t_from else (th_to if a == t_to else th(a))
        tb_th = th_from if b == t_from else (th_to if b == t_to else th(b))
        runs.append((ta_th, tb_th, s) if t_from < t_to else (tb_th, ta_th, s))
    if not t_from < t_to:
        runs.reverse()
    return runs
