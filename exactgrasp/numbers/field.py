"""Simple number fields Q(gamma) and their elements (floor 2: numbers, no
geometry).

A :class:`NumberField` is ``Q(gamma)`` for one irrational :class:`Real`
gamma of degree n with monic minimal polynomial p; its elements are the
polynomials of degree < n in gamma with rational coefficients (an
``fmpq_poly`` reduced modulo p).  Sums, products and inverses of elements of
one field are polynomial arithmetic modulo p -- no resultant, no factoring
-- where the general arithmetic of :class:`Real` eliminates over the product
of the two degrees.  Every element is still a full :class:`Real` (minimal
polynomial, isolating interval, exact ``==`` and ``hash``): its minimal
polynomial is that of the n x n matrix of multiplication by it (flint's
``minpoly``), and its root is singled out by a ball of ``g(gamma)``.  The
representation is unique (1, gamma, ..., gamma^(n-1) is a basis), so two
elements of one field are equal exactly when their polynomials are, and an
element is rational exactly when its polynomial is constant.

Every irrational Real is the generator of its own field
(:func:`field_of`, one field object per algebraic number), so a Real and the
numbers built from it by field operations share a field; numbers of
different fields combine by the general arithmetic of :class:`Real`.
:func:`field_text` writes an element in the basis of its field, as an
expression of the number grammar (docs/number-grammar.md) that reads back
into the same field (:func:`exactgrasp.parts.expr.parse_number`).

>>> from fractions import Fraction
>>> c = Real.root([-2, 0, 0, 0, 1], 1, 2)        # 2^(1/4)
>>> s = c * c                                    # sqrt(2), in Q(c)
>>> s == Real.sqrt(2), same_field(s, c)
(True, True)
>>> x = (s + c) / (1 + c * s)
>>> x * (1 + c * s) == s + c, x.degree
(True, 4)
"""
from __future__ import annotations

from fractions import Fraction

import flint

from .real import Real, working_precision

__all__ = ["NumberField", "field_of", "field_rep", "field_degree", "same_field", "unit_normal_field", "field_text", "FIELD_STATS"]

#: counts of operations done in a field, and of elements made (minimal polynomials)
FIELD_STATS = {"ops": 0, "elements": 0}

_X = flint.fmpq_poly([0, 1])


class NumberField:
    """``Q(gamma)``: ``gen`` the Real gamma (degree ``n`` >= 2), ``p`` its
    monic minimal polynomial (``fmpq_poly``).  Made by :func:`field_of`
    (one object per gamma)."""

    __slots__ = ("gen", "p", "n", "_inv_x")

    def __init__(self, gen: Real):
        f = gen.minimal_polynomial
        cs = [int(c) for c in f.coeffs()]
        lead = cs[-1]
        self.gen = gen
        self.p = flint.fmpq_poly(cs) / lead
        self.n = len(cs) - 1
        self._inv_x = None

    # ----------------------------------------------------------- arithmetic
    def reduce(self, g):
        return g % self.p if g.degree() >= self.n else g

    def inverse_poly(self, g):
        """g^-1 modulo p (g != 0 modulo p)."""
        d, s, _t = g.xgcd(self.p)  # s g + t p = d, a non-zero constant (p irreducible)
        return self.reduce(s / d[0]) if d.degree() == 0 else self.reduce(s * (1 / d))

    def element(self, g):
        """The number ``g(gamma)``: a Fraction when g is constant, else a Real
        tagged with this field (minimal polynomial from the multiplication
        matrix, the root picked by balls)."""
        from .real import fmpq_to_fmpz, roots_in_window
        g = self.reduce(g)
        FIELD_STATS["ops"] += 1
        if g.degree() <= 0:
            c = g[0] if g.degree() == 0 else 0
            return Fraction(int(c.p), int(c.q)) if c != 0 else Fraction(0)
        FIELD_STATS["elements"] += 1
        n = self.n
        cols = []
        col = g
        for _ in range(n):
            cols.append([col[i] for i in range(n)])
            col = self.reduce(col * _X)
        m = flint.fmpq_mat(n, n, [cols[j][i] for i in range(n) for j in range(n)])
        f = fmpq_to_fmpz(m.minpoly())
        found = roots_in_window(f, lambda prec: self.ball(g, prec))
        if len(found) != 1:  # pragma: no cover - the value is a root of its minimal polynomial
            raise ArithmeticError("field element: no root of the minimal polynomial matches its ball")
        r = found[0]
        r._fe = (self, g)
        return r

    def ball(self, g, prec: int):
        """An arb ball of ``g(gamma)`` (gamma's ball at prec bits, arithmetic
        32 bits higher)."""
        with working_precision(prec + 32):
            b = self.gen._ball(prec + 16)
            acc = flint.arb(0)
            for i in range(g.degree(), -1, -1):
                c = g[i]
                acc = acc * b + flint.arb(c.p) / c.q
            return acc

    def __repr__(self):
        return f"NumberField(Q({self.gen}))"


#: minimal polynomial coefficients -> the fields of its roots made so far.
#: Bounded: past FIELD_REGISTRY_LIMIT entries it starts afresh (a long sweep
#: must not grow without end).  Forgetting is safe: numbers keep their own
#: field objects, and numbers of two different field objects -- even of equal
#: generators -- simply use the general arithmetic of exactgrasp.numbers.real.
_FIELDS: dict = {}
FIELD_REGISTRY_LIMIT = 20000
_count = 0


def field_of(x: Real) -> NumberField:
    """The field object ``Q(x)`` of an irrational Real x (one per algebraic
    number: an equal Real gets the same object)."""
    key = tuple(int(c) for c in x.minimal_polynomial.coeffs())
    for K in _FIELDS.get(key, ()):
        if K.gen is x or K.gen == x:
            return K
    global _count
    if _count >= FIELD_REGISTRY_LIMIT:
        _FIELDS.clear()
        _count = 0
    K = NumberField(x)
    x._fe = (K, _X)
    _FIELDS.setdefault(key, []).append(K)
    _count += 1
    return K


def field_rep(x):
    """``(K, g)`` with ``x = g(gen K)`` for an irrational Real x: its field
    tag, or its own field with ``g = X``; None for rationals."""
    if not isinstance(x, Real) or x.is_rational():
        return None
    fe = x._fe
    if fe is not None:
        return fe
    K = field_of(x)
    if x._fe is None:
        x._fe = (K, _X)
    return x._fe


def field_degree(x) -> int:
    """The degree of the field object an irrational Real x is tagged with
    (its own degree when it is the generator); 1 for rationals."""
    rep = field_rep(x)
    return 1 if rep is None else rep[0].n


def same_field(a, b) -> bool:
    """True when a and b are irrational elements of one field object (their
    sums and products cost polynomial arithmetic only)."""
    ra, rb = field_rep(a), field_rep(b)
    return ra is not None and rb is not None and ra[0] is rb[0]


def field_text(x) -> str:
    """x written in the basis of its field: ``c0 + c1*G + c2*G**2 + ...`` with
    G the canonical string of the field's generator; rationals and
    generators as ``str``.  Reads back (number grammar) into the same field.

    >>> c = Real.root([-2, 0, 0, 0, 1], 1, 2)
    >>> field_text(3 * c ** 3 - Fraction(1, 2))
    '-1/2 + 3*root(x**4 - 2, 1, 2)**3'
    """
    rep = field_rep(x)
    if rep is None:
        return str(x)
    K, g = rep
    if g == _X:
        return str(K.gen)
    G = str(K.gen)
    if not G.startswith("root("):
        G = f"({G})"
    terms = []
    for i in range(g.degree() + 1):
        c = g[i]
        if c == 0:
            continue
        q = Fraction(int(c.p), int(c.q))
        mono = "" if i == 0 else (G if i == 1 else f"{G}**{i}")
        if not mono:
            body = str(abs(q))
        elif abs(q) == 1:
            body = mono
        else:
            body = f"{abs(q)}*{mono}"
        terms.append(("-" if q < 0 else "+", body))
    out = ("-" if terms[0][0] == "-" else "") + terms[0][1]
    for sgn, body in terms[1:]:
        out += f" {sgn} {body}"
    return out


# ------------------------------------------------------------ Real hooks

def add(a: Real, b: Real):
    """a + b when both are irrational elements of one field, else None."""
    ra, rb = field_rep(a), field_rep(b)
    if ra is None or rb is None or ra[0] is not rb[0]:
        return None
    return ra[0].element(ra[1] + rb[1])


def mul(a: Real, b: Real):
    ra, rb = field_rep(a), field_rep(b)
    if ra is None or rb is None or ra[0] is not rb[0]:
        return None
    return ra[0].element(ra[1] * rb[1])


def inverse_rep(a: Real):
    """The field tag of 1/a, or None when a has none yet."""
    fe = a._fe
    if fe is None:
        return None
    K, g = fe
    return (K, K.inverse_poly(g))


def shares_fields(args) -> bool:
    """True when some two distinct irrational arguments are tagged with one
    field object (then pairwise evaluation keeps them in it)."""
    seen, fields = [], set()
    for a in args:
        if isinstance(a, Real) and a._q is None and not any(a is b for b in seen):
            seen.append(a)
            if a._fe is not None:
                if id(a._fe[0]) in fields:
                    return True
                fields.add(id(a._fe[0]))
    return False


def equal(a: Real, b: Real):
    """a == b decided by the polynomials when both lie in one field; None
    otherwise."""
    ra, rb = a._fe, b._fe
    if ra is None or rb is None or ra[0] is not rb[0]:
        return None
    return ra[1] == rb[1]


# ------------------------------------------------- unit normals of a slope

def unit_normal_field(sigma: Real, sx: int):
    """``(sigma, sx) / sqrt(1 + sigma^2)`` (``sx`` = +-1, sigma irrational):
    the unit normal of the direction ``(sx, sigma)``, both coordinates in
    the one field ``Q(gamma)``, ``gamma = sigma + sqrt(1 + sigma^2)``.
    From ``(gamma - sigma)^2 = 1 + sigma^2``: ``sigma = (gamma^2 - 1) /
    (2 gamma)`` and ``sqrt(1 + sigma^2) = (gamma^2 + 1) / (2 gamma)``, so the
    unit normal is ``((gamma^2 - 1), 2 sx gamma) / (gamma^2 + 1)``.  gamma's
    minimal polynomial divides ``sum c_i (y^2 - 1)^i (2 y)^(k - i)`` (sigma's
    ``sum c_i x^i`` with x replaced; no resultant).

    >>> s = Real.sqrt(2)
    >>> nx, ny = unit_normal_field(s, 1)
    >>> nx * nx + ny * ny == 1, nx == s / Real.sqrt(3), same_field(nx, ny)
    (True, True, True)
    """
    from .real import root_of
    cs = [int(c) for c in sigma.minimal_polynomial.coeffs()]
    k = len(cs) - 1
    y2m1 = flint.fmpz_poly([-1, 0, 1])
    two_y = flint.fmpz_poly([0, 2])
    P = flint.fmpz_poly([0])
    for i, c in enumerate(cs):
        if c:
            P += c * y2m1 ** i * two_y ** (k - i)

    def ball(prec):
        with working_precision(prec + 32):
            b = sigma._ball(prec + 16)
            return b + (1 + b * b).sqrt()
    gamma = root_of(P, ball)
    if gamma.is_rational():  # pragma: no cover - sigma irrational
        raise ArithmeticError("gamma is rational")
    K, X = field_rep(gamma)
    inv = K.inverse_poly(X * X + 1)
    return K.element((X * X - 1) * inv), K.element(2 * sx * X * inv)
