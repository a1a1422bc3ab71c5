"""Eliminating algebraic generators: norms and eliminants (floor 1, no geometry).

A polynomial ``E(z, g_1, ..., g_k)`` with integer coefficients, where each
``g_i`` stands for a real algebraic number with minimal polynomial ``m_i``,
is turned into one integer polynomial ``R(z)`` whose roots include every root
of ``z -> E(z, g_1, ..., g_k)`` at the true values: successive resultants

    R = Res_{g_k}( ... Res_{g_1}(E, m_1(g_1)) ..., m_k(g_k)),

i.e. the product of E over all conjugates of the generators (its *norm* over
the field they generate).  Roots that come from other conjugates are extra
candidates; callers decide among candidates by certified signs.

When some conjugate makes ``E`` vanish identically in ``z`` (for instance a
vertex whose conjugate lies on the line a curve's parametrisation traces),
the resultant is the zero polynomial; the factor free of ``z`` that causes it
(the content of E as a polynomial in z) is divided out first.  By Gauss's
lemma the primitive part keeps the factor that vanishes at the true value.

The caller writes ``E`` as a Python function of the generators
(``build(z, g_1, ..., g_k)``, using + - * and integers: Horner schemes of
integer coefficient lists work), so no caller handles flint objects.
"""
from __future__ import annotations

import flint

__all__ = ["eliminant"]


def _univariate_in(ctx, f, i):
    """The fmpz_poly (coefficient list) f as a polynomial in generator i of ctx."""
    n = ctx.nvars()
    d = {}
    for k, c in enumerate(f.coeffs() if hasattr(f, "coeffs") else f):
        c = int(c)
        if c:
            d[tuple(k if j == i else 0 for j in range(n))] = c
    return ctx.from_dict(d)


def _content_free_of_z(E, ctx):
    """E divided by the gcd of its coefficients as a polynomial in z (generator 0)."""
    by_z = {}
    for exps, c in E.to_dict().items():
        by_z.setdefault(exps[0], {})[(0,) + tuple(exps[1:])] = int(c)
    g = None
    for d in by_z.values():
        p = ctx.from_dict(d)
        g = p if g is None else g.gcd(p)
        if g.is_constant():
            return E
    if g is None or g.is_constant():
        return E
    q, r = divmod(E, g)
    assert r.is_zero()
    return q


def _degree(m) -> int:
    cs = [int(c) for c in (m.coeffs() if hasattr(m, "coeffs") else m)]
    while cs and cs[-1] == 0:
        cs.pop()
    return len(cs) - 1


#: minimal-polynomial degree from which the last resultant is computed by
#: evaluation and interpolation in z (univariate resultants) instead of one
#: bivariate resultant (measured: 4.7 s against 0.1 s for a degree-26
#: generator and a quadratic in z)
_INTERPOLATE_FROM = 6


def _last_by_interpolation(E, gi, m, ctx):
    """Res_g(E(z, g), m(g)) for E in z and the one generator g (index gi):
    ``N(z) = lc(m)^deg_g(E) prod_i E(z, alpha_i)`` (the roots alpha_i of m),
    evaluated at deg_z(E) deg(m) + 1 integers by univariate resultants and
    interpolated exactly (Newton's divided differences).  None when the
    interpolated polynomial is 0 (the caller then divides out the content)."""
    rows = {}
    for exps, c in E.to_dict().items():
        rows.setdefault(int(exps[0]), {})[int(exps[gi])] = int(c)
    degz = max(rows)
    degg = max(max(r) for r in rows.values())
    mp = flint.fmpz_poly([int(c) for c in (m.coeffs() if hasattr(m, "coeffs") else m)])
    lc = int(mp.coeffs()[-1])
    D = degz * mp.degree()
    polys = [(a, flint.fmpz_poly([r.get(j, 0) for j in range(max(r) + 1)])) for a, r in rows.items()]
    xs, ys = [], []
    for j in range(D + 1):
        z = j - D // 2
        fp = flint.fmpz_poly([])
        for a, pa in polys:
            fp += pa * (z ** a)
        if fp.is_zero():
            v = 0
        else:
            v = int(mp.resultant(fp)) * lc ** (degg - fp.degree())
        xs.append(z)
        ys.append(int(v))
    out = _newton_interpolate(xs, ys)
    if all(c == 0 for c in out):
        return None
    return flint.fmpz_poly(out)


def _newton_interpolate(xs, ys):
    """The integer coefficients (constant first) of the polynomial of degree
    <= len(xs) - 1 through the points (exact; the values come from an
    integer polynomial, so the result is integral)."""
    Fraction = flint.fmpq
    n = len(xs)
    dd = [Fraction(y) for y in ys]
    for lvl in range(1, n):
        for i in range(n - 1, lvl - 1, -1):
            dd[i] = (dd[i] - dd[i - 1]) / (xs[i] - xs[i - lvl])
    # expand sum dd[i] prod_{j < i} (z - x_j) by Horner from the top
    poly = [dd[n - 1]]
    for i in range(n - 2, -1, -1):
        # poly = poly * (z - x_i) + dd[i]
        nxt = [Fraction(0)] * (len(poly) + 1)
        for k, c in enumerate(poly):
            nxt[k + 1] += c
            nxt[k] -= c * xs[i]
        nxt[0] += dd[i]
        poly = nxt
    out = []
    for c in poly:
        assert c.q == 1
        out.append(int(c.p))
    while len(out) > 1 and out[-1] == 0:
        out.pop()
    return out


def eliminant(build, minpolys) -> flint.fmpz_poly:
    """The integer polynomial R(z) of the module docstring.

    ``build(z, *gens)`` returns E; ``minpolys[i]`` is the minimal polynomial
    (an ``fmpz_poly`` or an integer coefficient list, constant term first) of
    the algebraic number that ``gens[i]`` stands for.  The zero polynomial is
    returned only when E vanishes identically at every choice of conjugates.

    >>> # z = sqrt(2) + sqrt(3): E = z - a - b with a^2 = 2, b^2 = 3
    >>> R = eliminant(lambda z, a, b: z - a - b, [[-2, 0, 1], [-3, 0, 1]])
    >>> [int(c) for c in R.coeffs()]
    [1, 0, -10, 0, 1]
    """
    k = len(minpolys)
    names = ("z",) + tuple(f"g{i}" for i in range(k))
    ctx = flint.fmpz_mpoly_ctx.get(names, "lex")
    gens = ctx.gens()
    E = build(*gens)
    if not isinstance(E, flint.fmpz_mpoly):
        E = ctx.from_dict({(0,) * len(names): int(E)}) if E else ctx.from_dict({})
    # rational values first (linear minimal polynomials: a substitution),
    # then by increasing degree: the big resultants see fewer variables
    order = sorted(range(k), key=lambda i: _degree(minpolys[i]))
    for n_done, i in enumerate(order):
        m = minpolys[i]
        if n_done == k - 1 and _degree(m) >= _INTERPOLATE_FROM and not E.is_zero():
            R = _last_by_interpolation(E, i + 1, m, ctx)
            if R is not None:
                return R
        mp = _univariate_in(ctx, m, i + 1)
        R = E.resultant(mp, names[i + 1])
        if R.is_zero() and not E.is_zero():
            E = _content_free_of_z(E, ctx)
            R = E.resultant(mp, names[i + 1])
        E = R
    d = {}
    for exps, c in E.to_dict().items():
        d[exps[0]] = d.get(exps[0], 0) + int(c)
    if not d:
        return flint.fmpz_poly([])
    return flint.fmpz_poly([d.get(i, 0) for i in range(max(d) + 1)])
