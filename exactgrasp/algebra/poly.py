"""Univariate and bivariate integer polynomials on python-flint.

Polynomials are ``flint.fmpz_poly`` (univariate) or ``flint.fmpz_mpoly`` in a
fixed two-variable context (bivariate).  Rational input is brought to integer
form once (a common denominator) and stays there.

Real roots are isolated by flint's certified complex root finder
(``arb_fmpz_poly_complex_roots``: real roots come back with an imaginary part
that is *exactly* zero, which certifies that they are real) applied to each
irreducible factor, then turned into rational isolating intervals that are
checked by exact sign evaluation.  Refinement is exact bisection.
"""
from __future__ import annotations

from fractions import Fraction
from math import lcm

import flint

__all__ = [
    "fmpz_poly", "poly_from_fractions", "primitive", "sign_at", "value_at",
    "real_roots_irreducible", "real_roots", "real_roots_between", "real_roots_between_irreducible", "refine_interval", "irreducible_factors",
    "BIVARIATE", "to_bivariate", "from_bivariate_x", "resultant_y",
    "fq", "to_fraction", "arb_interval", "ROOT_BALLS", "subs_x", "degree_y", "canonical_interval",
    "fmpq_poly", "mpoly_context", "TRIVARIATE", "rational_poly", "clear_denominators",
]

fmpz_poly = flint.fmpz_poly
#: univariate polynomials over Q (the part-file parser's rational functions)
fmpq_poly = flint.fmpq_poly


def mpoly_context(names):
    """The integer multivariate polynomial ring in the variables ``names``
    (lex order), for eliminations outside this module."""
    return flint.fmpz_mpoly_ctx.get(tuple(names), "lex")


#: three variables (x, y, z), lex: the parts' pair systems with mu symbolic
TRIVARIATE = mpoly_context(("x", "y", "z"))

#: Two-variable context used by every bivariate computation: variables (x, y).
BIVARIATE = flint.fmpz_mpoly_ctx.get(("x", "y"), "lex")


def fq(q) -> flint.fmpq:
    """A Python rational (int or Fraction) as an ``fmpq``."""
    if isinstance(q, int):
        return flint.fmpq(q)
    return flint.fmpq(q.numerator, q.denominator)


def to_fraction(q) -> Fraction:
    """An ``fmpq``/``fmpz`` (or int) as a Fraction."""
    if isinstance(q, flint.fmpq):
        return Fraction(int(q.p), int(q.q))
    return Fraction(int(q))


def rational_poly(coeffs) -> fmpq_poly:
    """The polynomial over Q with the given coefficients (ints, Fractions,
    ``fmpq``; constant term first; an empty list is 0).

    >>> rational_poly([Fraction(1, 2), 0, 3]) * 2 == rational_poly([1, 0, 6])
    True
    """
    return fmpq_poly([c if isinstance(c, (int, flint.fmpq, flint.fmpz)) else fq(c) for c in coeffs])


def clear_denominators(p: fmpq_poly) -> fmpz_poly:
    """The integer polynomial d p, d the least common denominator of the
    coefficients of p (same roots, same signs).

    >>> clear_denominators(rational_poly([Fraction(1, 2), Fraction(-1, 3)]))
    (-2)*x + 3
    """
    d = p.denom()
    return fmpz_poly([int(c * d) for c in p.coeffs()])


def poly_from_fractions(coeffs) -> fmpz_poly:
    """Integer polynomial proportional (by a positive factor) to the given
    rational coefficients (constant term first)."""
    coeffs = [Fraction(c) for c in coeffs]
    den = 1
    for c in coeffs:
        den = lcm(den, c.denominator)
    return fmpz_poly([int(c * den) for c in coeffs])


def primitive(f: fmpz_poly) -> fmpz_poly:
    """f divided by its content, with a positive leading coefficient."""
    if f.is_zero():
        return f
    c = f.content()
    if f.leading_coefficient() < 0:
        c = -c
    return f if c == 1 else f / c


def value_at(f: fmpz_poly, q) -> Fraction:
    """Exact value of f at the rational q."""
    return to_fraction(f(fq(q)))


def sign_at(f: fmpz_poly, q) -> int:
    """Exact sign of f at the rational q."""
    v = f(fq(q))
    return (v > 0) - (v < 0)


def irreducible_factors(f: fmpz_poly):
    """The distinct irreducible factors of f (primitive, positive leading
    coefficient), constants dropped."""
    _, facs = f.factor()
    return [primitive(g) for g, _ in facs if g.degree() > 0]


def real_roots_irreducible(f: fmpz_poly):
    """Real roots of an irreducible f of degree >= 2 as sorted disjoint
    rational isolating intervals ``(lo, hi)``: f has exactly one real root in
    the open interval and f(lo) f(hi) < 0.  Intervals are coarsened to short
    dyadic end-points (small numbers keep later exact evaluation cheap)."""
    if f.degree() == 2:
        return _quadratic_roots(f)
    balls = []
    for z, _m in f.complex_roots():
        if not z.imag.is_zero():
            continue
        m, r = z.real.mid(), z.real.rad()
        mq = Fraction(*man_exp_to_pq(m))
        rq = Fraction(*man_exp_to_pq(r))
        balls.append((mq - rq, mq + rq, z.real))
    balls.sort(key=lambda b: b[0])
    res = []
    key = tuple(int(c) for c in f.coeffs())
    for i, (lo, hi, ball) in enumerate(balls):
        left = balls[i - 1][1] if i > 0 else None
        right = balls[i + 1][0] if i + 1 < len(balls) else None
        for k in (4, 16, 32, 64, 128, 256, None):
            if k is None:
                a, b = lo, hi
            else:
                s = 1 << k
                a = Fraction(_floor(lo * s), s)
                b = Fraction(-_floor(-hi * s), s)
            if a == b or (left is not None and a <= left) or (right is not None and b >= right):
                continue
            if sign_at(f, a) * sign_at(f, b) < 0:
                break
        else:  # pragma: no cover - certified balls always give an interval
            raise AssertionError("root isolation failed")
        res.append((a, b))
        if len(ROOT_BALLS) > 100000:
            ROOT_BALLS.clear()
        ROOT_BALLS[(key, a, b)] = ball
    return res


def canonical_interval(f: fmpz_poly, lo, hi):
    """The canonical isolating interval of the root x of the irreducible f
    (degree >= 2) that lies in the isolating interval (lo, hi): the dyadic
    cell ``(m / 2**k, (m + 1) / 2**k)``, ``m = floor(2**k x)``, for the
    smallest ``k >= 0`` such that the cell holds no other real root of f.
    It depends only on x (not on how x was isolated), so equal numbers
    print equal intervals; docs/number-grammar.md states the rule for other
    programs.  Only the two real roots next to x matter (a cell is an
    interval: a farther root in it would bring a neighbour along).

    >>> canonical_interval(fmpz_poly([-2, 0, 1]), 1, 2)   # sqrt(2); -sqrt(2) is far
    (Fraction(1, 1), Fraction(2, 1))
    >>> canonical_interval(fmpz_poly([-3, 0, 0, 1]), Fraction(7, 5), Fraction(3, 2))
    (Fraction(1, 1), Fraction(2, 1))
    """
    lo, hi = Fraction(lo), Fraction(hi)
    roots = real_roots_irreducible(f)
    me = None
    for i, (a, b) in enumerate(roots):
        u, v = max(lo, a), min(hi, b)
        if u < v and sign_at(f, u) * sign_at(f, v) < 0:
            me = i
            break
    if me is None:  # pragma: no cover - (lo, hi) isolates a real root of f
        raise ValueError("canonical_interval: (lo, hi) holds no real root of f")
    states = [[lo, hi, sign_at(f, lo)]]
    for j in (me - 1, me + 1):
        if 0 <= j < len(roots):
            a, b = roots[j]
            states.append([a, b, sign_at(f, a)])
    k = 0
    while True:
        s = 1 << k
        cells = [_dyadic_cell(f, st, s) for st in states]
        if all(c != cells[0] for c in cells[1:]):
            return Fraction(cells[0], s), Fraction(cells[0] + 1, s)
        k += 1


def _dyadic_cell(f, st, s: int) -> int:
    """floor(s x) for the root x of f isolated by ``st = [lo, hi, sign f(lo)]``
    (narrowed in place by exact bisection at grid points m / s)."""
    while True:
        lo, hi, slo = st
        a = _floor(lo * s)
        b = -_floor(-hi * s) - 1  # x < hi: floor(s x) <= ceil(s hi) - 1
        if a == b:
            return a
        c = Fraction(a + 1, s)  # lo < c < hi
        sc = sign_at(f, c)
        if sc != slo:
            st[1] = c
        else:
            st[0], st[2] = c, sc


def _quadratic_roots(f):
    """Isolating intervals of an irreducible quadratic a x^2 + b x + c (a > 0
    after making it primitive): (-b -+ sqrt(D)) / 2a with sqrt(D) between
    isqrt(D) and isqrt(D) + 1 (D is not a square, so the ends are not roots)."""
    from math import isqrt
    c, b, a = (int(v) for v in f.coeffs())
    if a < 0:
        a, b, c = -a, -b, -c
    D = b * b - 4 * a * c
    if D <= 0:
        return []
    s = isqrt(D)
    lo_minus, hi_minus = Fraction(-b - s - 1, 2 * a), Fraction(-b - s, 2 * a)
    lo_plus, hi_plus = Fraction(-b + s, 2 * a), Fraction(-b + s + 1, 2 * a)
    return [(lo_minus, hi_minus), (lo_plus, hi_plus)]


#: certified enclosures found by the root finder, keyed by (coefficients, lo, hi):
#: a number made from an isolating interval starts with a tight ball for free.
ROOT_BALLS = {}


def _floor(q: Fraction) -> int:
    return q.numerator // q.denominator


def man_exp_to_pq(x):
    man, exp = x.man_exp()
    man, exp = int(man), int(exp)
    if exp >= 0:
        return man << exp, 1
    return man, 1 << (-exp)


def real_roots(f: fmpz_poly):
    """All distinct real roots of a non-zero f, sorted, as a list of either
    ``Fraction`` (rational roots) or ``(g, lo, hi)`` with g irreducible of
    degree >= 2 and (lo, hi) isolating.  Sorting is exact."""
    rats, algs = [], []
    for g in irreducible_factors(f):
        if g.degree() == 1:
            c = g.coeffs()
            rats.append(Fraction(-int(c[0]), int(c[1])))
        else:
            for lo, hi in real_roots_irreducible(g):
                algs.append((g, lo, hi))
    items = [(r, r, r) for r in rats] + [(lo, hi, (g, lo, hi)) for g, lo, hi in algs]
    # Separate overlapping items by refinement, then sort by interval.
    items = _separate(items)
    items.sort(key=lambda it: it[0])
    return [it[2] for it in items]


def real_roots_between(f: fmpz_poly, lo, hi):
    """The distinct real roots of a non-zero f in the open interval (lo, hi)
    (rationals, lo < hi), sorted, in the form of :func:`real_roots`.

    Only the interval is searched (Descartes' rule of signs with bisection,
    exact integer arithmetic), so a high-degree f with few roots there costs
    a few polynomial compositions instead of all its complex roots."""
    lo, hi = Fraction(lo), Fraction(hi)
    rats, algs = [], []
    for g in irreducible_factors(f):
        if g.degree() == 1:
            c = g.coeffs()
            r = Fraction(-int(c[0]), int(c[1]))
            if lo < r < hi:
                rats.append(r)
        else:
            for a, b in _isolate_between(g, lo, hi):
                algs.append((g, a, b))
    items = [(r, r, r) for r in rats] + [(a, b, (g, a, b)) for g, a, b in algs]
    items = _separate(items)
    items.sort(key=lambda it: it[0])
    return [it[2] for it in items]


def real_roots_between_irreducible(g: fmpz_poly, lo, hi):
    """Isolating intervals of the roots of the irreducible g (degree >= 2)
    in the open interval (lo, hi), sorted (Descartes bisection on (lo, hi)
    only); the end-points are never roots (g has no rational root)."""
    return _isolate_between(g, Fraction(lo), Fraction(hi))


_SHIFT1 = fmpz_poly([1, 1])


def descartes_bound(g: fmpz_poly, n: int, a: Fraction, b: Fraction) -> int:
    """Sign variations of (1 + x)^n g(a + (b - a)/(1 + x)): an upper bound on
    the number of roots of g in (a, b), exact when it is 0 or 1."""
    q = flint.fmpq_poly([int(c) for c in g.coeffs()])(flint.fmpq_poly([fq(a), fq(b - a)])).numer()
    c = [int(v) for v in q.coeffs()]
    c += [0] * (n + 1 - len(c))
    h = fmpz_poly(c[::-1])(_SHIFT1)  # x^n q(1/x), then x -> x + 1
    var, last = 0, 0
    for v in h.coeffs():
        if v:
            sv = 1 if v > 0 else -1
            if last and sv != last:
                var += 1
            last = sv
    return var


def _isolate_between(g: fmpz_poly, lo: Fraction, hi: Fraction):
    """Isolating intervals (a, b), lo <= a < b <= hi, of the roots of the
    irreducible g (degree >= 2, so no rational root: g is non-zero at every
    end-point) in (lo, hi), sorted (Vincent-Collins-Akritas bisection)."""
    n = g.degree()
    out, todo = [], [(lo, hi)]
    while todo:
        a, b = todo.pop()
        v = descartes_bound(g, n, a, b)
        if v == 0:
            continue
        if v == 1:
            out.append((a, b))
            continue
        m = (a + b) / 2
        todo.append((m, b))
        todo.append((a, m))
    out.sort()
    return out


def _separate(items):
    changed = True
    items = list(items)
    while changed:
        changed = False
        items.sort(key=lambda it: it[0])
        for i in range(len(items) - 1):
            a, b = items[i], items[i + 1]
            if a[1] >= b[0] and not (a[0] == a[1] and b[0] == b[1]):
                items[i] = _halve(a)
                items[i + 1] = _halve(b)
                changed = True
    return items


def _halve(it):
    lo, hi, v = it
    if lo == hi:
        return it
    g, _, _ = v
    lo, hi = refine_interval(g, lo, hi, (hi - lo) / 4)
    return (lo, hi, (g, lo, hi))


def refine_interval(f: fmpz_poly, lo: Fraction, hi: Fraction, width: Fraction):
    """Shrink the isolating interval (lo, hi) of a simple root of the
    square-free f until it is narrower than ``width``.

    Newton's method in floating arb arithmetic proposes a point; an exact sign
    test on a small dyadic interval around it certifies the result (a
    certified filter).  When the proposal fails, exact bisection steps follow,
    so the answer is always exact.
    """
    slo = sign_at(f, lo)
    if hi - lo < width:
        return lo, hi
    df = f.derivative()
    tries = 0
    while hi - lo >= width:
        if tries < 3:
            tries += 1
            cand = _newton_guess(f, df, lo, hi, width)
            if cand is not None:
                # clip to the bracket: a root next to an end-point gives a
                # proposal that pokes out of (lo, hi); the clipped one is valid
                a, b = max(cand[0], lo), min(cand[1], hi)
                if lo <= a < b <= hi and (a, b) != (lo, hi):
                    sa, sb = sign_at(f, a), sign_at(f, b)
                    if sa != 0 and sb != 0 and sa != sb:
                        if sa == slo:
                            lo, hi = a, b
                            slo = sa
                            continue
        mid = (lo + hi) / 2
        s = sign_at(f, mid)
        if s == 0:  # a rational root: only for reducible f; shrink around it
            eps = (hi - lo) / 1024
            return mid - eps, mid + eps
        if s == slo:
            lo = mid
        else:
            hi = mid
    return lo, hi


def _newton_guess(f, df, lo, hi, width):
    """A dyadic interval of width about width/4 around an estimate of the
    root in (lo, hi), or None (a floating proposal, certified by the caller).

    Safeguarded Newton in arb midpoints: a bracket [a, b] is kept from the
    signs of f at the iterates, and a Newton step that leaves it is replaced
    by bisection, so a poor start (a wide isolating interval of a
    high-degree f) costs a few bisections, not a wandering iteration."""
    # -log2(width), from the exact rational (floats underflow for tiny widths)
    wbits = max(1, width.denominator.bit_length() - width.numerator.bit_length() + 1)
    bits = max(64, wbits + 64)
    old = flint.ctx.prec
    flint.ctx.prec = bits
    try:
        a, b = flint.arb(fq(lo)).mid(), flint.arb(fq(hi)).mid()
        sa = f(a).mid()
        sa = 1 if sa > 0 else (-1 if sa < 0 else 0)
        x = ((a + b) / 2).mid()
        tol = flint.arb(2) ** (-(wbits + 20))
        for _ in range(4 * bits):
            fx = f(x).mid()
            sx = 1 if fx > 0 else (-1 if fx < 0 else 0)
            if sx == 0:
                break
            if sx == sa:
                a = x
            else:
                b = x
            dx = df(x).mid()
            xn = None
            if not dx.is_zero():
                xn = (x - fx / dx).mid()
                if not (a < xn < b):
                    xn = None
            if xn is None:
                xn = ((a + b) / 2).mid()
            step = abs(xn - x)
            x = xn
            if step < tol or (b - a) < tol:
                break
        else:
            return None
        m = Fraction(*man_exp_to_pq(x))
    except (ValueError, ZeroDivisionError, OverflowError):
        return None
    finally:
        flint.ctx.prec = old
    if not lo <= m <= hi:
        return None
    k = wbits + 2
    s = 1 << k
    a = Fraction(_floor(m * s) - 1, s)
    b = Fraction(_floor(m * s) + 2, s)
    return a, b


def _tiny(step, bits):
    """|step| < 2**-bits (from the ball's midpoint; a proposal only)."""
    m = step.mid()
    if m.is_zero():
        return True
    man, exp = m.man_exp()
    return int(abs(int(man))).bit_length() + int(exp) < -bits


def arb_interval(lo: Fraction, hi: Fraction) -> flint.arb:
    """An arb ball containing the closed interval [lo, hi]."""
    a = flint.arb(fq(lo))
    if lo == hi:
        return a
    return a.union(flint.arb(fq(hi)))


def to_bivariate(f: fmpz_poly, var: str):
    """The univariate f as an element of BIVARIATE in the variable var."""
    gx, gy = BIVARIATE.gens()
    v = gx if var == "x" else gy
    acc = BIVARIATE.from_dict({})
    p = BIVARIATE.from_dict({(0, 0): 1})
    for c in f.coeffs():
        if c != 0:
            acc += int(c) * p
        p = p * v
    return acc


def from_bivariate_x(g) -> fmpz_poly:
    """A BIVARIATE element free of y, as a univariate polynomial in x."""
    d = g.to_dict()
    if not d:
        return fmpz_poly([])
    deg = max(k[0] for k in d)
    coeffs = [0] * (deg + 1)
    for (i, j), c in d.items():
        assert j == 0
        coeffs[i] = int(c)
    return fmpz_poly(coeffs)


def resultant_y(a, b) -> fmpz_poly:
    """Res_y(a, b) for a, b in BIVARIATE, as a univariate polynomial in x."""
    return from_bivariate_x(a.resultant(b, "y"))


def subs_x(g, q) -> fmpz_poly:
    """g(q, y) for rational q, as an integer polynomial in y (scaled by the
    positive factor den(q)^deg_x(g))."""
    q = Fraction(q)
    n, d = q.numerator, q.denominator
    terms = g.to_dict()
    if not terms:
        return fmpz_poly([])
    D = max(i for i, _ in terms)
    degy = max(j for _, j in terms)
    coeffs = [0] * (degy + 1)
    for (i, j), c in terms.items():
        coeffs[j] += int(c) * n ** i * d ** (D - i)
    return fmpz_poly(coeffs)


def degree_y(g) -> int:
    terms = g.to_dict()
    return max((j for _, j in terms), default=-1)


#: the two variables with y first: lex order eliminates y
_YX = flint.fmpz_mpoly_ctx.get(("y", "x"), "lex")


def groebner_eliminant(a, b):
    """Eliminate y from {a = 0, b = 0} (a, b in BIVARIATE) with a lex
    Groebner basis (y > x): returns ``(G, back)`` where G is the generator of
    the elimination ideal in Z[x] (an ``fmpz_poly``, zero if the ideal has
    none) and ``back`` is ``(h1, h0)`` when the basis is in shape position,
    ``y h1(x) + h0(x)``: then y = -h0(x)/h1(x) at every root where h1 != 0
    (exact back-substitution).  An independent route to ``resultant_y``."""
    def conv(p):
        return _YX.from_dict({(j, i): int(c) for (i, j), c in p.to_dict().items()})
    gb = flint.fmpz_mpoly_vec([conv(a), conv(b)], _YX).buchberger_naive()
    G, back = fmpz_poly([]), None
    for p in gb:
        d = p.to_dict()
        degy = max((k[0] for k in d), default=0)
        if degy == 0 and d:
            deg = max(k[1] for k in d)
            G = fmpz_poly([int(d.get((0, i), 0)) for i in range(deg + 1)])
        elif degy == 1 and back is None:
            d1 = {k[1]: int(c) for k, c in d.items() if k[0] == 1}
            d0 = {k[1]: int(c) for k, c in d.items() if k[0] == 0}
            h1 = fmpz_poly([d1.get(i, 0) for i in range(max(d1, default=0) + 1)])
            h0 = fmpz_poly([d0.get(i, 0) for i in range(max(d0, default=0) + 1)])
            back = (h1, h0)
    return G, back
