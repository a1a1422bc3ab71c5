"""Elimination of algebraic variables (floor 1: integer polynomials).

The resultant constructions behind exact arithmetic on algebraic numbers
(:mod:`exactgrasp.numbers.real`): a polynomial expression in several
algebraic numbers x_i, each known by its minimal polynomial f_i, is brought
to one univariate integer polynomial R(z) that has the expression's value
among its roots, by eliminating every x_i from ``den(x) z - num(x)`` with a
resultant against f_i.  Nothing here knows which root is meant; the number
layer picks it with certified balls.
"""
from __future__ import annotations

import flint

from .poly import BIVARIATE, fq

__all__ = ["eliminate", "mpoly_to_z", "in_variable", "compose"]


def eliminate(num, den, slots, polys):
    """An integer polynomial R(z) (possibly 0 when the elimination
    degenerates) vanishing at num(v) / den(v) for every choice of roots
    v_i of ``polys[i]``: ``slots`` lists the expression's arguments, each
    ``("x", i)`` (the i-th algebraic variable) or ``("q", q)`` (a rational
    constant); ``num``/``den`` are functions written with + - * and rational
    constants (``den`` None means 1).

    >>> R = eliminate(lambda a, b: a + b, None, [("x", 0), ("x", 1)],
    ...               [flint.fmpz_poly([-2, 0, 1]), flint.fmpz_poly([-3, 0, 1])])
    >>> R   # sqrt(2) + sqrt(3) and its conjugates
    x^4 + (-10)*x^2 + 1
    """
    if den is None:
        den = lambda *v: 1  # noqa: E731
    names = tuple(f"x{i}" for i in range(len(polys))) + ("z",)
    ctx = flint.fmpq_mpoly_ctx.get(names, "lex")
    gens = ctx.gens()
    z = gens[-1]
    vals = [gens[v] if k == "x" else fq(v) for k, v in slots]
    expr = den(*vals) * z - num(*vals)
    if not isinstance(expr, flint.fmpq_mpoly):  # pragma: no cover - constants only
        expr = ctx.from_dict({}) + expr
    zctx = flint.fmpz_mpoly_ctx.get(names, "lex")
    E = mpoly_to_z(expr, zctx)
    for i, f in enumerate(polys):
        fi = zctx.from_dict({tuple(k if j == i else 0 for j in range(len(names))): int(c)
                             for k, c in enumerate(f.coeffs()) if c != 0})
        E = E.resultant(fi, names[i])
    d = E.to_dict()
    deg = max((k[-1] for k in d), default=-1)
    return flint.fmpz_poly([int(d.get(tuple([0] * (len(names) - 1) + [i]), 0)) for i in range(deg + 1)])


def mpoly_to_z(e, zctx):
    """An fmpq_mpoly as an fmpz_mpoly (times the positive common denominator)."""
    from math import lcm
    d = e.to_dict()
    L = 1
    for c in d.values():
        L = lcm(L, int(c.q))
    return zctx.from_dict({k: int(c.p) * (L // int(c.q)) for k, c in d.items()})


def in_variable(f, v):
    """The univariate integer polynomial f evaluated at v, a polynomial of
    the bivariate ring (x, y): f(v)."""
    acc = BIVARIATE.from_dict({})
    pw = BIVARIATE.from_dict({(0, 0): 1})
    for c in f.coeffs():
        if c != 0:
            acc += int(c) * pw
        pw = pw * v
    return acc


def compose(f, expr):
    """f(expr) for a univariate integer f and a bivariate polynomial expr."""
    acc = BIVARIATE.from_dict({})
    pw = BIVARIATE.from_dict({(0, 0): 1})
    for c in f.coeffs():
        if c != 0:
            acc += int(c) * pw
        pw = pw * expr
    return acc
