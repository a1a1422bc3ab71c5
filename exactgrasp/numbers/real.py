"""Exact real algebraic numbers (floor 2: numbers, no geometry).

A :class:`Real` is either a rational (a ``Fraction``) or an algebraic number
given by its minimal polynomial (irreducible, primitive, in ``Z[x]``, degree
>= 2) and a rational open isolating interval (STYLE.md, item 5).  Equal numbers
have the same minimal polynomial, which gives exact ``==`` and ``hash``.

Decisions (sign, comparison, equality) go through one certified filter:
arb ball enclosures first, exact reasoning only when the balls cannot decide
(:data:`FILTER_STATS` counts both).  Arithmetic between algebraic numbers uses
resultants and picks the right root of the (factored) eliminant with balls;
arithmetic with rationals is a cheap change of variable.

Exact strings read back with :func:`exactgrasp.parts.expr.parse_number`:
rationals as ``"-3/2"``, quadratic irrationals in closed form with ``sqrt``,
others as ``"root(x**3 - 3*x + 1, 1, 2)"`` (minimal polynomial, then the
canonical dyadic isolating cell), one string per value
(docs/number-grammar.md).
"""
from __future__ import annotations

from fractions import Fraction
from functools import lru_cache
from math import gcd, isqrt

import flint

from ..algebra import elimination as E
from ..algebra import poly as P
from ..algebra.elimination import in_variable as _in_var, compose as _compose
from .rationals import simplest_between

__all__ = ["Real", "FILTER_STATS", "as_real", "is_exact_number", "simplify_number", "certified_sign", "expression_sign", "to_ball", "poly_sign_at",
           "rational_between", "ball_to_float", "working_precision", "elimination_cost",
           "horner_ball", "common_root_possible", "ball_sign", "pi_ball", "atan2_ball"]

#: Counts of decisions taken by the ball filter and by exact fallback.
FILTER_STATS = {"filter": 0, "exact": 0}

_RATIONAL_TYPES = (int, Fraction)


def simplify_number(v):
    """An exact number in its simplest type: an int when integral, else a
    Fraction when rational, else the irrational Real itself.

    >>> simplify_number(Real(Fraction(4, 2))), simplify_number(Fraction(1, 3))
    (2, Fraction(1, 3))
    """
    if isinstance(v, Real) and v.is_rational():
        v = v.to_fraction()
    if isinstance(v, Fraction) and v.denominator == 1:
        return v.numerator
    return v


def is_exact_number(x) -> bool:
    return isinstance(x, (int, Fraction, Real)) and not isinstance(x, bool)


def as_real(x) -> "Real":
    if isinstance(x, Real):
        return x
    return Real(x)


class Real:
    """An exact real algebraic number.

    >>> r = Real.sqrt(2)
    >>> r * r == 2
    True
    >>> (r + 1) > Fraction(12, 5)
    True
    >>> str(Real.sqrt(Fraction(3, 4)))
    'sqrt(3)/2'
    """

    __slots__ = ("_q", "_f", "_lo", "_hi", "_balls", "_hash", "_quad", "_fe")

    def __init__(self, value=0):
        self._quad = None
        self._fe = None
        if isinstance(value, Real):
            self._q, self._f, self._lo, self._hi = value._q, value._f, value._lo, value._hi
            self._fe = value._fe
        elif isinstance(value, _RATIONAL_TYPES) and not isinstance(value, bool):
            self._q = Fraction(value)
            self._f = self._lo = self._hi = None
        else:
            raise TypeError(f"Real() takes an int, Fraction or Real, not {type(value).__name__}")
        self._balls = {}
        self._hash = None

    # ----------------------------------------------------------- construction
    @classmethod
    def _algebraic(cls, f, lo, hi) -> "Real":
        """f irreducible primitive of degree >= 2, exactly one root in (lo, hi)."""
        r = cls.__new__(cls)
        r._q = None
        r._f, r._lo, r._hi = f, Fraction(lo), Fraction(hi)
        r._balls = {}
        r._hash = None
        r._quad = None
        r._fe = None  # (NumberField, polynomial) once known (numbers.field)
        ball = P.ROOT_BALLS.get((tuple(int(c) for c in f.coeffs()), r._lo, r._hi))
        if ball is not None:
            r._balls["root"] = ball
        return r

    @classmethod
    def root(cls, f, lo, hi) -> "Real":
        """The unique root of the integer polynomial ``f`` (an ``fmpz_poly`` or
        coefficient list, constant term first) in the open interval (lo, hi).

        Raises ValueError when f does not have exactly one distinct real root
        there (counted exactly).
        """
        if not isinstance(f, flint.fmpz_poly):
            f = P.poly_from_fractions(f)
        lo, hi = Fraction(lo), Fraction(hi)
        if f.is_zero() or not lo < hi:
            raise ValueError("root(): need a non-zero polynomial and lo < hi")
        found = []
        for it in P.real_roots(f):
            if isinstance(it, Fraction):
                if lo < it < hi:
                    found.append(Real(it))
            else:
                g, a, b = it
                x = cls._algebraic(g, a, b)
                if x._gt_q(lo) and x._lt_q(hi):
                    found.append(x)
        if len(found) != 1:
            raise ValueError(f"root(): the polynomial has {len(found)} real roots in ({lo}, {hi}), not exactly one")
        return found[0]

    @classmethod
    def roots(cls, f):
        """All distinct real roots of the non-zero integer polynomial f, increasing."""
        out = []
        for it in P.real_roots(f):
            out.append(Real(it) if isinstance(it, Fraction) else cls._algebraic(*it))
        return out

    @classmethod
    def sqrt(cls, x) -> "Real":
        """The non-negative square root of x >= 0."""
        x = as_real(x)
        if x.sign() < 0:
            raise ValueError("sqrt of a negative number")
        if x._q is not None:
            q = x._q
            n, d = q.numerator, q.denominator
            rn, rd = isqrt(n), isqrt(d)
            if rn * rn == n and rd * rd == d:
                return Real(Fraction(rn, rd))
            # sqrt(n / d) = sqrt(n d) / d: closed form, no factoring
            k, m = _squarefree_split(n * d)
            if m == 1:  # pragma: no cover - n d a square means n/d is one
                return Real(Fraction(k, d))
            return _from_quadratic(Fraction(0), Fraction(k, d), m)
        g = x._f
        coeffs = []
        for c in g.coeffs():
            coeffs += [int(c), 0]
        f = flint.fmpz_poly(coeffs[:-1])
        return cls._from_candidates(f, lambda prec: x._ball(prec).sqrt())

    # --------------------------------------------------------------- queries
    def is_rational(self) -> bool:
        return self._q is not None

    def to_fraction(self) -> Fraction:
        if self._q is None:
            raise ValueError(f"{self} is not rational")
        return self._q

    @property
    def minimal_polynomial(self):
        """Primitive minimal polynomial in Z[x] (an ``fmpz_poly``)."""
        if self._q is not None:
            return flint.fmpz_poly([-self._q.numerator, self._q.denominator])
        return self._f

    @property
    def degree(self) -> int:
        return 1 if self._q is not None else self._f.degree()

    def isolating_interval(self):
        if self._q is not None:
            return self._q, self._q
        return self._lo, self._hi

    def _ball(self, prec: int = 64) -> flint.arb:
        """An arb enclosure of relative radius below 2**-prec (relative to
        |self|, so tiny and huge numbers get as many correct bits as others;
        arb exponents are unbounded)."""
        b = self._balls.get(prec)
        if b is not None:
            return b
        rb = self._balls.get("root")
        if rb is not None and not rb.contains(0) and rb.rad() < _pow2(-prec) * abs(rb.mid()):
            self._balls[prec] = rb
            return rb
        if self._quad is not None:
            b = _quadratic_ball(self._quad, prec)
            if b is not None:
                # the ball also narrows the isolating interval (callers such
                # as rational_between read it after asking for a ball); the
                # root is irrational, so it lies strictly inside
                lo, hi = arb_bounds(b)
                if lo > self._lo:
                    self._lo = lo
                if hi < self._hi:
                    self._hi = hi
                self._balls[prec] = b
                return b
        with Precision(prec + 16):
            if self._q is not None:
                b = flint.arb(P.fq(self._q))
            else:
                self._exclude_zero()
                self._narrow_binades()
                width = Fraction(1, 1 << prec) * min(abs(self._lo), abs(self._hi))
                if self._hi - self._lo >= width:
                    self._lo, self._hi = P.refine_interval(self._f, self._lo, self._hi, width)
                b = P.arb_interval(self._lo, self._hi)
        self._balls[prec] = b
        return b

    def _exclude_zero(self):
        """Shrink the isolating interval so that its closure misses 0: an
        irreducible f of degree >= 2 has no root in (-r, r) for the Cauchy
        bound r = |a0| / (|a0| + max |a_i|) of its reciprocal, so one exact
        sign test at a power of two below r places the root (no bisection
        towards 0, which would take as many steps as the number has leading
        zero bits)."""
        lo, hi = self._lo, self._hi
        if lo > 0 or hi < 0:
            return
        cs = [abs(int(c)) for c in self._f.coeffs()]
        a0, rest = cs[0], max(cs[1:])
        r = Fraction(a0, a0 + rest)
        k = r.denominator.bit_length() - r.numerator.bit_length() + 1
        e = Fraction(1, 1 << k)  # 0 < e <= r: no root in [-e, e]
        f = self._f
        if lo < -e and P.sign_at(f, lo) != P.sign_at(f, -e):
            self._lo, self._hi = lo, -e
        else:
            self._lo, self._hi = max(lo, e), hi

    def _narrow_binades(self):
        """Geometric bisection while the interval (0 excluded) spans more
        than a factor 4: a few exact sign tests at powers of two bring it to
        one binade, where Newton refinement is quick."""
        f = self._f
        while True:
            lo, hi = self._lo, self._hi
            neg = hi < 0
            a, b = (-hi, -lo) if neg else (lo, hi)
            if b <= 4 * a:
                return
            ea = a.numerator.bit_length() - a.denominator.bit_length()
            eb = b.numerator.bit_length() - b.denominator.bit_length()
            m = (ea + eb) // 2
            c = Fraction(1 << m) if m >= 0 else Fraction(1, 1 << -m)
            if not a < c < b:
                return
            cc = -c if neg else c
            if P.sign_at(f, lo) != P.sign_at(f, cc):
                self._hi = cc
            else:
                self._lo = cc

    def __float__(self) -> float:
        """The nearest float (correctly rounded; OverflowError beyond the
        float range, like ``float(Fraction)``)."""
        if self._q is not None:
            return float(self._q)
        return ball_to_float(lambda prec: self._ball(prec))

    def sign(self) -> int:
        if self._q is not None:
            return (self._q > 0) - (self._q < 0)
        # An irreducible polynomial of degree >= 2 has no root 0.
        self._exclude_zero()
        return 1 if self._lo >= 0 else -1

    # ------------------------------------------------------- rational helpers
    def _lt_q(self, q: Fraction) -> bool:
        """self < q for rational q (exact, no loop)."""
        if self._q is not None:
            return self._q < q
        if q >= self._hi:
            return True
        if q <= self._lo:
            return False
        s_lo, s_q = P.sign_at(self._f, self._lo), P.sign_at(self._f, q)
        return s_lo != s_q  # the root lies in (lo, q)

    def _gt_q(self, q: Fraction) -> bool:
        if self._q is not None:
            return self._q > q
        return not self._lt_q(q)  # q is never the root (irreducible, deg >= 2)

    # ------------------------------------------------------------- compare
    def _cmp(self, other) -> int:
        """-1, 0, 1 for self <, ==, > other."""
        if isinstance(other, _RATIONAL_TYPES):
            other = Fraction(other)
            if self._q is not None:
                return (self._q > other) - (self._q < other)
            return -1 if self._lt_q(other) else 1
        if not isinstance(other, Real):
            return NotImplemented
        if other._q is not None:
            return self._cmp(other._q)
        if self._q is not None:
            return -other._cmp(self._q)
        # both algebraic
        for prec in (64,):
            a, b = self._ball(prec), other._ball(prec)
            if a < b:
                FILTER_STATS["filter"] += 1
                return -1
            if a > b:
                FILTER_STATS["filter"] += 1
                return 1
        FILTER_STATS["exact"] += 1
        if _field.equal(self, other):
            return 0  # one field, one polynomial
        if self._f == other._f:
            lo, hi = max(self._lo, other._lo), min(self._hi, other._hi)
            if lo < hi and P.sign_at(self._f, lo) * P.sign_at(self._f, hi) < 0:
                return 0
        prec = 128
        while True:
            a, b = self._ball(prec), other._ball(prec)
            if a < b:
                return -1
            if a > b:
                return 1
            prec *= 2

    def __eq__(self, other):
        if not isinstance(other, (Real, int, Fraction)) or isinstance(other, bool):
            return NotImplemented
        if isinstance(other, Real) and self._q is None and other._q is None and self._f != other._f:
            return False
        if not isinstance(other, Real) and self._q is None:
            return False
        if isinstance(other, Real):
            e = _field.equal(self, other)
            if e is not None:
                return e
        return self._cmp(other) == 0

    def __ne__(self, other):
        r = self.__eq__(other)
        return r if r is NotImplemented else not r

    def __lt__(self, other):
        c = self._cmp(other)
        return c if c is NotImplemented else c < 0

    def __le__(self, other):
        c = self._cmp(other)
        return c if c is NotImplemented else c <= 0

    def __gt__(self, other):
        c = self._cmp(other)
        return c if c is NotImplemented else c > 0

    def __ge__(self, other):
        c = self._cmp(other)
        return c if c is NotImplemented else c >= 0

    def __hash__(self):
        if self._hash is None:
            if self._q is not None:
                self._hash = hash(self._q)
            else:
                self._hash = hash(tuple(int(c) for c in self._f.coeffs()))
        return self._hash

    def __bool__(self):
        return self.sign() != 0

    # ------------------------------------------------------------ arithmetic
    @classmethod
    def _from_candidates(cls, R, ball_of_value) -> "Real":
        """The root of the non-zero integer polynomial R that the enclosures
        ``ball_of_value(prec)`` single out.  Irreducible factors that are
        certainly non-zero on the value's ball are dropped before any root
        isolation (a certified filter), so only the right factor's roots are
        isolated."""
        factors = []
        for g in P.irreducible_factors(R):
            factors.append(g)
        prec = 64
        while len(factors) > 1 and prec <= 4096:
            with Precision(prec + 32):
                target = ball_of_value(prec)
                keep = [g for g in factors if _horner_arb([int(c) for c in g.coeffs()], target).contains(0)]
            if keep:
                factors = keep
            prec *= 4
        cands = []
        for g in factors:
            if g.degree() == 1:
                c = g.coeffs()
                cands.append(Real(Fraction(-int(c[0]), int(c[1]))))
            else:
                cands += roots_in_window(g, ball_of_value)
        prec = 64
        while True:
            with Precision(prec + 32):
                target = ball_of_value(prec)
            hits = [c for c in cands if c._ball(prec).overlaps(target)]
            if len(hits) == 1:
                return hits[0]
            if not hits:  # pragma: no cover - would be a bug in an eliminant
                raise ArithmeticError("no root of the eliminant matches the value")
            cands = hits
            prec *= 2

    @classmethod
    def from_expression(cls, num, args, den=None) -> "Real":
        """The exact value of ``num(*args) / den(*args)`` for polynomial
        expressions ``num``, ``den`` (functions written with + - * and
        rational constants) of exact numbers, built in *one* elimination:
        ``den(x) z - num(x)`` with every distinct algebraic argument a
        variable x_i, eliminated by resultants with its minimal polynomial,
        leaves a polynomial in z; balls pick its root.  Chains of pairwise
        Real operations would instead multiply minimal polynomial degrees at
        every step (the cost the period and bounds code used to pay).

        >>> r2, r3 = Real.sqrt(2), Real.sqrt(3)
        >>> v = Real.from_expression(lambda a, b: a * b - 1, (r2, r3), den=lambda a, b: a + b)
        >>> v == (r2 * r3 - 1) / (r2 + r3)
        True
        """
        args = [as_real(a) for a in args]
        if den is None:
            den = lambda *v: 1  # noqa: E731
        if all(a._q is not None for a in args):
            q = [a._q for a in args]
            return Real(Fraction(num(*q)) / Fraction(den(*q)))
        R = _eliminant(num, args, den)
        if R.is_zero() or R.degree() < 1:
            # degenerate elimination (the denominator's leading part cancels):
            # pairwise exact arithmetic, slower but always defined
            return as_real(num(*args)) / as_real(den(*args))

        def ball(prec):
            bs = [to_ball(a, prec) for a in args]
            return num(*bs) / den(*bs)
        return cls._from_candidates(R, ball)

    def _shift(self, q: Fraction) -> "Real":
        """self + q, exactly: the minimal polynomial of x + q is f(x - q)."""
        if q == 0:
            return self
        # f(x - q): compose with a linear polynomial over Q, then clear denominators
        f = flint.fmpq_poly([int(c) for c in self._f.coeffs()])
        lin = flint.fmpq_poly([P.fq(-q), 1])
        g = fmpq_to_fmpz(f(lin))
        r = Real._algebraic(g, self._lo + q, self._hi + q)
        if self._quad is not None:
            a, b, D = self._quad
            r._quad = (a + q, b, D)
        K, h = _field.field_rep(self)
        r._fe = (K, h + P.fq(q))
        return r

    def _scale(self, q: Fraction) -> "Real":
        """self * q for rational q != 0: minimal polynomial f(x / q)."""
        if q == 1:
            return self
        # f(x / q) with q = n / d, times n^m: coefficient k is c_k d^k n^(m-k)
        # (integers only)
        q = Fraction(q)
        n, d = q.numerator, q.denominator
        cs = [int(c) for c in self._f.coeffs()]
        m = len(cs) - 1
        g = P.primitive(flint.fmpz_poly([c * d ** k * n ** (m - k) for k, c in enumerate(cs)]))
        lo, hi = self._lo * q, self._hi * q
        if q < 0:
            lo, hi = hi, lo
        r = Real._algebraic(g, lo, hi)
        if self._quad is not None:
            a, b, D = self._quad
            r._quad = (a * q, b * q, D)
        K, h = _field.field_rep(self)
        r._fe = (K, h * P.fq(q))
        return r

    def __neg__(self):
        if self._q is not None:
            return Real(-self._q)
        return self._scale(Fraction(-1))

    def __pos__(self):
        return self

    def __abs__(self):
        return -self if self.sign() < 0 else self

    def __add__(self, other):
        if isinstance(other, _RATIONAL_TYPES) and not isinstance(other, bool):
            other = Fraction(other)
            if self._q is not None:
                return Real(self._q + other)
            return self._shift(other)
        if not isinstance(other, Real):
            return NotImplemented
        if other._q is not None:
            return self + other._q
        if self._q is not None:
            return other._shift(self._q)
        quick = _quadratic_op(self, other, False)
        if quick is not None:
            return quick
        quick = _field.add(self, other)
        if quick is not None:
            return as_real(quick)
        # Res_y(f(y), g(x - y))
        x, y = P.BIVARIATE.gens()
        fy = _in_var(self._f, y)
        gxy = _compose(other._f, x - y)
        R = P.resultant_y(fy, gxy)
        return Real._from_candidates(R, lambda prec: self._ball(prec) + other._ball(prec))

    __radd__ = __add__

    def __sub__(self, other):
        if isinstance(other, (Real, int, Fraction)) and not isinstance(other, bool):
            return self + (-other)
        return NotImplemented

    def __rsub__(self, other):
        return (-self) + other

    def __mul__(self, other):
        if isinstance(other, _RATIONAL_TYPES) and not isinstance(other, bool):
            other = Fraction(other)
            if self._q is not None:
                return Real(self._q * other)
            if other == 0:
                return Real(0)
            return self._scale(other)
        if not isinstance(other, Real):
            return NotImplemented
        if other._q is not None:
            return self * other._q
        if self._q is not None:
            return other * self._q
        quick = _quadratic_op(self, other, True)
        if quick is not None:
            return quick
        quick = _field.mul(self, other)
        if quick is not None:
            return as_real(quick)
        # Res_y(f(y), y^m g(x / y))
        x, y = P.BIVARIATE.gens()
        fy = _in_var(self._f, y)
        m = other._f.degree()
        gh = P.BIVARIATE.from_dict({})
        for k, c in enumerate(other._f.coeffs()):
            if c != 0:
                gh += int(c) * x ** k * y ** (m - k)
        R = P.resultant_y(fy, gh)
        return Real._from_candidates(R, lambda prec: self._ball(prec) * other._ball(prec))

    __rmul__ = __mul__

    def inverse(self) -> "Real":
        if self._q is not None:
            if self._q == 0:
                raise ZeroDivisionError("division by zero")
            return Real(1 / self._q)
        # make 0 lie strictly outside the closed isolating interval
        self._exclude_zero()
        g = P.primitive(flint.fmpz_poly(list(reversed([int(c) for c in self._f.coeffs()]))))
        r = Real._algebraic(g, 1 / self._hi, 1 / self._lo)
        K, h = _field.field_rep(self)
        r._fe = (K, K.inverse_poly(h))
        return r

    def __truediv__(self, other):
        if isinstance(other, _RATIONAL_TYPES) and not isinstance(other, bool):
            if other == 0:
                raise ZeroDivisionError("division by zero")
            return self * (1 / Fraction(other))
        if not isinstance(other, Real):
            return NotImplemented
        return self * other.inverse()

    def __rtruediv__(self, other):
        return self.inverse() * other

    def __pow__(self, k):
        if not isinstance(k, int) or isinstance(k, bool):
            return NotImplemented
        if k < 0:
            return self.inverse() ** (-k)
        acc, base = Real(1), self
        while k:
            if k & 1:
                acc = acc * base
            k >>= 1
            if k:
                base = base * base
        return acc

    @classmethod
    def eval_poly(cls, coeffs, t: "Real") -> "Real":
        """Exact value at t of the polynomial with rational coefficients
        (constant term first), by one resultant."""
        return cls.eval_rational_function(coeffs, [1], t)

    @classmethod
    def eval_rational_function(cls, num, den, t: "Real") -> "Real":
        """Exact value of num(t)/den(t) (rational coefficients) at t; den(t) != 0."""
        num = [Fraction(c) for c in num]
        den = [Fraction(c) for c in den]
        if t._q is not None:
            return Real(_horner(num, t._q) / _horner(den, t._q))
        # bring to integer coefficients with one common factor for both
        from math import lcm
        L = 1
        for c in num + den:
            L = lcm(L, c.denominator)
        n = [int(c * L) for c in num]
        d = [int(c * L) for c in den]
        x, y = P.BIVARIATE.gens()
        ft = _in_var(t._f, y)
        Ny = _in_var(flint.fmpz_poly(n), y)
        Dy = _in_var(flint.fmpz_poly(d), y)
        R = P.resultant_y(ft, Dy * x - Ny)
        nball = lambda prec: _horner_arb(n, t._ball(prec))  # noqa: E731
        dball = lambda prec: _horner_arb(d, t._ball(prec))  # noqa: E731
        return cls._from_candidates(R, lambda prec: nball(prec) / dball(prec))

    # ------------------------------------------------------------- printing
    def __str__(self):
        with unlimited_int_str():
            return self._str()

    def _str(self):
        if self._q is not None:
            return str(self._q)
        if self._f.degree() == 2:
            return _quadratic_str(self)
        lo, hi = self._coarse_interval()
        return f"root({_poly_str(self._f)}, {lo}, {hi})"

    def _coarse_interval(self):
        """The canonical isolating interval (for printing): the shortest
        dyadic cell holding this root and no other real root of its minimal
        polynomial (:func:`exactgrasp.algebra.poly.canonical_interval`)."""
        return P.canonical_interval(self._f, self._lo, self._hi)

    def __repr__(self):
        return f"Real({str(self)!r})" if self._q is None else f"Real({self._q!s})"


# ---------------------------------------------------------------- helpers

class working_precision:
    """Run arb arithmetic at ``bits`` of working precision (python-flint's
    arithmetic uses the global ``flint.ctx.prec``; a filter that asks for
    more precision must raise it, or its balls stop shrinking).

    By default the precision is only raised (an enclosing context asking for
    more keeps it); ``exactly=True`` sets it to ``bits`` either way, for
    callers whose result (not only its certification) depends on the balls'
    width, such as a rational picked near a ball's midpoint.

    >>> with working_precision(200):
    ...     with working_precision(100):
    ...         a = current_precision()
    ...     with working_precision(100, exactly=True):
    ...         b = current_precision()
    >>> a, b
    (200, 100)
    """

    __slots__ = ("bits", "old", "exactly")

    def __init__(self, bits: int, exactly: bool = False):
        self.bits = bits
        self.exactly = exactly

    def __enter__(self):
        self.old = flint.ctx.prec
        if self.exactly or self.bits > self.old:
            flint.ctx.prec = self.bits
        return self

    def __exit__(self, *exc):
        flint.ctx.prec = self.old
        return False


class unlimited_int_str:
    """Exact output may need integers longer than Python's default 4300-digit
    str() limit; lift it while printing (input limits are enforced by the
    parser, not by this)."""

    def __enter__(self):
        import sys
        self._old = sys.get_int_max_str_digits()
        sys.set_int_max_str_digits(0)

    def __exit__(self, *exc):
        import sys
        sys.set_int_max_str_digits(self._old)
        return False


Precision = working_precision  # the one precision context (old private name)


def current_precision() -> int:
    """The working precision (bits) arb arithmetic runs at now."""
    return flint.ctx.prec


def pi_ball() -> flint.arb:
    """An arb ball of pi at the working precision (:class:`working_precision`).

    >>> with working_precision(64):
    ...     b = pi_ball()
    >>> b.contains(to_ball(Fraction(314159265358979, 10 ** 14))), b > 3
    (False, True)
    """
    return flint.arb.pi()


def atan2_ball(y, x) -> flint.arb:
    """An arb ball of atan2(y, x) in (-pi, pi] at the working precision;
    ``y``, ``x``: arb balls or exact numbers (:func:`to_ball`).

    >>> with working_precision(64):
    ...     b = atan2_ball(1, -1) * 4 / pi_ball()
    >>> b.contains(3), abs(b - 3) < to_ball(Fraction(1, 10 ** 15))
    (True, True)
    """
    if not isinstance(y, flint.arb):
        y = to_ball(y)
    if not isinstance(x, flint.arb):
        x = to_ball(x)
    return flint.arb.atan2(y, x)


def _horner(coeffs, q):
    acc = Fraction(0)
    for c in reversed(coeffs):
        acc = acc * q + c
    return acc


def _horner_arb(coeffs, b):
    acc = flint.arb(0)
    for c in reversed(coeffs):
        acc = acc * b + c
    return acc


def horner_ball(f, b):
    """An arb ball of the integer polynomial f (an ``fmpz_poly`` or a
    coefficient list, constant term first) at the ball b."""
    cs = f if isinstance(f, (list, tuple)) else [int(c) for c in f.coeffs()]
    return _horner_arb(cs, b)


def common_root_possible(r, Fc, gc, lo, hi) -> bool:
    """False only when, at t = r (an exact number), the polynomial
    F(r, s) = sum Fc[j](r) s^j certainly has no real root s in [lo, hi] at
    which g(r, s) = sum gc[j](r) s^j vanishes (Fc, gc: integer coefficient
    lists in t, by power of s).  Balls at 64, 128, 256 bits: roots of F(r, s)
    from arb's certified complex root finder, each dropped when certainly
    non-real, outside [lo, hi], or not a zero of g.  True proves nothing (a
    certified filter for pairing roots of an eliminant)."""
    with working_precision(flint.ctx.prec):
        for prec in (64, 128, 256):
            flint.ctx.prec = prec + 16
            tb = r._ball(prec) if isinstance(r, Real) else to_ball(r)
            slo, shi = to_ball(lo), to_ball(hi)
            fs = [_horner_list(c, tb) for c in Fc]
            if fs[-1].contains(0):
                continue  # the degree in s may drop at r: try a tighter ball
            try:
                roots = flint.arb_poly(fs).complex_roots()
            except (ValueError, ArithmeticError):
                continue
            gs = [flint.acb(_horner_list(c, tb)) for c in gc]
            for z in roots:
                if not z.imag.contains(0):
                    continue  # not real
                x = z.real
                if x < slo or x > shi:
                    continue  # off [lo, hi]
                acc = flint.acb(0)
                for c in reversed(gs):
                    acc = acc * z + c
                if acc.contains(0):
                    return True
            return False
        return True


def _horner_list(coeffs, b):
    acc = 0 * b
    for c in reversed(coeffs):
        acc = acc * b + c
    return acc


def _eliminant(num, args, den):
    """An integer polynomial R(z) (possibly 0 when the elimination
    degenerates) with num(*args) / den(*args) among its roots
    (:func:`exactgrasp.algebra.elimination.eliminate`): every distinct
    algebraic argument becomes one variable (equal arguments share it).
    ``args`` are Reals, at least one irrational; ``den`` None means 1."""
    alg, slots = [], []
    for a in args:
        if a._q is not None:
            slots.append(("q", a._q))
            continue
        for j, b in enumerate(alg):
            if b is a or (b._f == a._f and b._cmp(a) == 0):
                slots.append(("x", j))
                break
        else:
            alg.append(a)
            slots.append(("x", len(alg) - 1))
    return E.eliminate(num, den, slots, [a._f for a in alg])


def roots_in_window(g, ball_of_value):
    """[the root of the irreducible g (degree >= 2) that the value's balls
    enclose, with the ball as its isolating interval], or [] when g has no
    root there.  Descartes' rule on the window decides: 0 sign variations
    proves there is no root, 1 proves exactly one; more and the precision
    doubles (a few counts instead of isolating every root of g, which is
    slow for high degrees and for clustered roots)."""
    from ..algebra.poly import man_exp_to_pq, descartes_bound
    n = g.degree()
    prec = 64
    while True:
        with Precision(prec + 32):
            w = ball_of_value(prec)
        if w.is_finite():
            m = Fraction(*man_exp_to_pq(w.mid()))
            r = Fraction(*man_exp_to_pq(w.rad()))
            r = r + r / 4 + abs(m) / (1 << (prec + 8)) + Fraction(1, 1 << (4 * prec))
            lo, hi = m - r, m + r
            v = descartes_bound(g, n, lo, hi)
            if v == 0:
                return []
            if v == 1:
                return [Real._algebraic(g, lo, hi)]
        if prec > (1 << 16):  # pragma: no cover - balls always shrink to the value
            return [Real._algebraic(g, a, b) for a, b in P.real_roots_irreducible(g)]
        prec *= 2


def _quadratic_form(x: "Real"):
    """``(alpha, beta, D)`` with ``x = alpha + beta sqrt(D)`` (rationals,
    D > 1 a non-square integer) for an irrational x of degree 2, cached."""
    if x._quad is None:
        r, q, p = (int(c) for c in x._f.coeffs())
        D = q * q - 4 * p * r
        alpha = Fraction(-q, 2 * p)
        beta = Fraction(1, 2 * abs(p))
        if x._lt_q(alpha):
            beta = -beta
        x._quad = (alpha, beta, D)
    return x._quad


def arb_bounds(b):
    """Exact rational end-points (mid -+ rad) of an arb ball."""
    mm, me = b.mid().man_exp()
    rm, re_ = b.rad().man_exp()
    mid = Fraction(int(mm)) * (Fraction(2) ** int(me))
    rad = Fraction(int(rm)) * (Fraction(2) ** int(re_))
    return mid - rad, mid + rad


def _quadratic_ball(quad, prec: int):
    """An arb ball of ``a + b sqrt(D)`` of relative radius below 2**-prec,
    straight from the closed form (no root refinement), or None when
    cancellation would need more than a few rounds of extra precision."""
    a, b, D = quad
    wp = prec + 40
    for _ in range(4):
        with Precision(wp):
            v = flint.arb(P.fq(a)) + flint.arb(P.fq(b)) * flint.arb(D).sqrt()
            if not v.contains(0) and v.rad() < _pow2(-prec) * abs(v.mid()):
                return v
        wp *= 2
    return None


def same_quadratic_field(args):
    """True when every irrational argument is a quadratic irrational and all
    lie in one field Q(sqrt D) (products of their radicands are squares)."""
    D0 = None
    for a in args:
        if a._q is not None:
            continue
        if a._f.degree() != 2:
            return False
        D = _quadratic_form(a)[2]
        if D0 is None:
            D0 = D
        else:
            k = isqrt(D0 * D)
            if k * k != D0 * D:
                return False
    return True


def _from_quadratic(a: Fraction, b: Fraction, D: int) -> "Real":
    """The number ``a + b sqrt(D)`` (D > 1 a non-square integer), with its
    minimal polynomial ``x^2 - 2 a x + a^2 - b^2 D`` and an isolating
    interval from ``isqrt(D) < sqrt(D) < isqrt(D) + 1`` (the other root lies
    on the other side of a)."""
    if b == 0:
        return Real(a)
    g = P.primitive(P.poly_from_fractions([a * a - b * b * D, -2 * a, Fraction(1)]))
    s = isqrt(D)
    lo, hi = a + b * s, a + b * (s + 1)
    if b < 0:
        lo, hi = hi, lo
    r = Real._algebraic(g, lo, hi)
    r._quad = (a, b, D)
    return r


def _quadratic_op(x: "Real", y: "Real", multiply: bool):
    """x + y or x * y in closed form when both are quadratic irrationals of
    the same field (``D_x D_y`` a perfect square), else None.  Keeps the
    arithmetic of numbers such as ``a + b sqrt(D)`` rational (no resultant,
    no factoring)."""
    if x._f.degree() != 2 or y._f.degree() != 2:
        return None
    a1, b1, D1 = _quadratic_form(x)
    a2, b2, D2 = _quadratic_form(y)
    k = isqrt(D1 * D2)
    if k * k != D1 * D2:
        return None
    b2 = b2 * Fraction(k, D1)  # sqrt(D2) = (k / D1) sqrt(D1)
    if multiply:
        return _from_quadratic(a1 * a2 + b1 * b2 * D1, a1 * b2 + a2 * b1, D1)
    return _from_quadratic(a1 + a2, b1 + b2, D1)


def fmpq_to_fmpz(f: "flint.fmpq_poly") -> "flint.fmpz_poly":
    coeffs = [Fraction(int(c.p), int(c.q)) for c in f.coeffs()]
    return P.primitive(P.poly_from_fractions(coeffs))


def _poly_str(f) -> str:
    terms = []
    for k, c in reversed(list(enumerate(int(c) for c in f.coeffs()))):
        if c == 0:
            continue
        mono = "" if k == 0 else ("x" if k == 1 else f"x**{k}")
        if mono and abs(c) == 1:
            body = mono
        elif mono:
            body = f"{abs(c)}*{mono}"
        else:
            body = str(abs(c))
        sign = "-" if c < 0 else "+"
        terms.append((sign, body))
    out = ("-" if terms[0][0] == "-" else "") + terms[0][1]
    for s, b in terms[1:]:
        out += f" {s} {b}"
    return out


def _small_primes(limit: int = 10000):
    sieve = bytearray([1]) * limit
    sieve[0:2] = b"\x00\x00"
    for i in range(2, isqrt(limit) + 1):
        if sieve[i]:
            sieve[i * i::i] = bytearray(len(sieve[i * i::i]))
    return [i for i in range(limit) if sieve[i]]


_SMALL_PRIMES = _small_primes()
_PRIMORIAL = 1
for _p in _SMALL_PRIMES:
    _PRIMORIAL *= _p
del _p


@lru_cache(maxsize=4096)
def _squarefree_split(n: int):
    """n = k^2 * m with m free of the squares of the primes below 10^4 (and
    not a perfect square unless 1).  Only the primes dividing
    ``gcd(n, primorial)`` are tried, so a large n costs one gcd."""
    k, m = 1, n
    g = gcd(n, _PRIMORIAL)
    for p in _SMALL_PRIMES:
        if g == 1:
            break
        if g % p:
            continue
        g //= p
        pp = p * p
        while m % pp == 0:
            m //= pp
            k *= p
    r = isqrt(m)
    if r * r == m:
        k, m = k * r, 1
    return k, m


def _quadratic_str(x: Real) -> str:
    c0, c1, c2 = (int(c) for c in x._f.coeffs())
    disc = c1 * c1 - 4 * c2 * c0
    k, m = _squarefree_split(disc)
    centre = Fraction(-c1, 2 * c2)
    plus = x._gt_q(centre)
    # x = centre +- (k / (2 c2)) sqrt(m)
    coef = Fraction(k, 2 * c2)
    if not plus:
        coef = -coef
    rad = f"sqrt({m})"
    if coef == 1:
        srad = rad
    elif coef == -1:
        srad = f"-{rad}"
    elif coef.denominator == 1:
        srad = f"{coef.numerator}*{rad}"
    elif abs(coef.numerator) == 1:
        srad = ("-" if coef < 0 else "") + f"{rad}/{coef.denominator}"
    else:
        srad = f"{coef.numerator}*{rad}/{coef.denominator}"
    if centre == 0:
        return srad
    if srad.startswith("-"):
        return f"{centre} - {srad[1:]}"
    return f"{centre} + {srad}"


def to_ball(x, prec: int = 64) -> flint.arb:
    """An arb enclosure of an exact number (int, Fraction or Real); a float
    is taken as the dyadic rational it is (an exact, zero-radius ball).
    Rationals are rounded at the working precision, Reals to ``prec`` bits."""
    if isinstance(x, Real):
        return x._ball(prec)
    if isinstance(x, (int, float)):
        return flint.arb(x)
    return flint.arb(P.fq(x))


def certified_sign(fn, *args) -> int:
    """Exact sign of ``fn(*args)`` for a polynomial expression ``fn`` written
    with + - * only (STYLE.md, item 3: one filtered-predicate wrapper).

    Rational arguments are evaluated exactly at once.  Otherwise the
    expression is evaluated on arb balls; only when the ball contains 0 is it
    recomputed with exact :class:`Real` arithmetic.  ``FILTER_STATS`` counts
    which path decided.
    """
    if all(isinstance(a, _RATIONAL_TYPES) or (isinstance(a, Real) and a._q is not None) for a in args):
        v = fn(*[a._q if isinstance(a, Real) else a for a in args])
        return (v > 0) - (v < 0)
    s = ball_sign(fn, args, (64, 160, 640))
    if s is not None:
        return s
    FILTER_STATS["exact"] += 1
    return expression_sign(fn, args)


def ball_sign(fn, args, precs=(64, 160, 640)):
    """The certified-sign filter every predicate goes through: the sign of
    ``fn(*args)`` when its arb ball at one of the precisions ``precs`` (bits
    of the arguments' balls; the arithmetic runs 32 bits higher) misses 0,
    else None.  Counted in ``FILTER_STATS["filter"]``.

    >>> ball_sign(lambda a, b: a * a - b, (Real.sqrt(2), 3)), ball_sign(lambda a: a * a - 2, (Real.sqrt(2),))
    (-1, None)
    """
    for prec in precs:
        with Precision(prec + 32):
            v = fn(*[to_ball(a, prec) for a in args])
        if v > 0:
            FILTER_STATS["filter"] += 1
            return 1
        if v < 0:
            FILTER_STATS["filter"] += 1
            return -1
    return None


def elimination_cost(args) -> int:
    """Predicted work of the one-shot eliminant of an expression in the
    distinct irrational ``args`` (a cost model, measured in
    benchmarks/README.md "expression_sign"): the eliminant has degree
    D = prod deg_i and coefficients of about sum (D / deg_i) h_i bits (h_i
    the bit height of the i-th minimal polynomial); the resultants cost
    about D^2 times that.  Measured: 1e6 units take about 1 ms, 1e8 about
    1 to 5 s.  Pairwise arithmetic was slower on every measured generic
    case (a degree-64 sign: 22 s pairwise, 2 ms eliminated), but it can
    exploit structure (squares of lower degree); expression_sign eliminates
    whenever this cost is below ``_COSTLY_ELIMINATION`` or the degree at
    most 64, and otherwise tries more ball precision, then pairwise
    arithmetic."""
    seen, D = [], 1
    for a in args:
        if a._q is None and not any(a is b for b in seen):
            seen.append(a)
            D *= a._f.degree()
    bits = 0
    for a in seen:
        h = max(abs(int(c)).bit_length() for c in a._f.coeffs())
        bits += (D // a._f.degree()) * (h + 1)
    return D * D * max(bits, 1)


#: elimination_cost above which expression_sign first tries balls of more
#: precision, then (above the degree below) pairwise arithmetic
_COSTLY_ELIMINATION = 10 ** 7
#: eliminant degree up to which one elimination is always used
_ALWAYS_ELIMINATE_DEGREE = 64


def _elimination_degree(args) -> int:
    seen, D = [], 1
    for a in args:
        if a._q is None and not any(a is b for b in seen):
            seen.append(a)
            D *= a._f.degree()
    return D


def expression_sign(fn, args) -> int:
    """Exact sign of the polynomial expression ``fn(*args)`` (+ - * and
    rational constants) of exact numbers, without constructing its value.

    One elimination gives an integer polynomial R(z) with the value among
    its roots (:func:`_eliminant`).  If R(0) != 0 the value is not 0 and
    balls of increasing precision find its sign.  Otherwise R = z^k S with
    S(0) != 0; every root of S has modulus above the Cauchy bound
    r = |s0| / (|s0| + max |s_i|), so a ball of the value inside (-r, r)
    proves the value is 0, and a ball missing 0 gives its sign.  No root of
    R is isolated and no minimal polynomial is computed.

    >>> r2 = Real.sqrt(2)
    >>> expression_sign(lambda a, b: a * a - b, (r2, 2)), expression_sign(lambda a: a - 1, (r2,))
    (0, 1)
    """
    args = [as_real(a) for a in args]
    if all(a._q is not None for a in args):
        v = Fraction(fn(*[a._q for a in args]))
        return (v > 0) - (v < 0)
    if same_quadratic_field(args):
        # one field Q(sqrt D): the value in closed form (no elimination)
        return as_real(fn(*args)).sign()
    if _field.shares_fields(args):
        # arguments that share number fields (numbers.field): evaluated
        # pairwise, sums and products inside a field are polynomial
        # arithmetic and the value's sign is exact (no eliminant over the
        # product of the arguments' degrees)
        return as_real(fn(*args)).sign()
    cost = elimination_cost(args)
    if cost > _COSTLY_ELIMINATION:
        # a costly eliminant: a non-zero value is usually decided by balls
        # of a few thousand bits, far cheaper (a zero still needs the proof)
        for prec in (1280, 5120):
            with Precision(prec + 32):
                v = fn(*[to_ball(a, prec) for a in args])
            if v > 0:
                return 1
            if v < 0:
                return -1
        if _elimination_degree(args) > _ALWAYS_ELIMINATE_DEGREE:
            # predicted costly and of high degree: pairwise arithmetic,
            # whose minimal polynomials shrink when the expression has
            # structure the eliminant cannot see (squares of numbers whose
            # squares have lower degree: equal radii of arcs of a translated
            # part); slower on generic data (benchmarks/README.md)
            return as_real(fn(*args)).sign()
    R = _eliminant(fn, args, None)
    cs = [int(c) for c in R.coeffs()]
    k = 0
    while cs[k] == 0:
        k += 1
    bound = None
    if k > 0:
        rest = cs[k:]
        if len(rest) == 1:  # R = c z^k: the value is 0
            return 0
        a0, mx = abs(rest[0]), max(abs(c) for c in rest[1:])
        bound = flint.arb(P.fq(Fraction(a0, a0 + mx)))
    prec = 64
    while True:
        with Precision(prec + 32):
            v = fn(*[to_ball(a, prec) for a in args])
            if v > 0:
                return 1
            if v < 0:
                return -1
            if bound is not None and abs(v) < bound:
                return 0
        prec *= 2


def poly_sign_at(f, x) -> int:
    """Exact sign of the integer polynomial f (an ``fmpz_poly``) at the exact
    number x.  For algebraic x: zero iff the minimal polynomial divides f;
    otherwise ball evaluation at increasing precision decides (it must)."""
    if f.is_zero():
        return 0
    if not isinstance(x, Real):
        return P.sign_at(f, x)
    if x._q is not None:
        return P.sign_at(f, x._q)
    coeffs = [int(c) for c in f.coeffs()]
    prec = 64
    with Precision(prec + 32):
        b = _horner_arb(coeffs, x._ball(prec))
    if b > 0 or b < 0:
        FILTER_STATS["filter"] += 1
        return 1 if b > 0 else -1
    FILTER_STATS["exact"] += 1
    if (f % x._f).is_zero():
        return 0
    while True:
        prec *= 2
        with Precision(prec + 32):
            b = _horner_arb(coeffs, x._ball(prec))
        if b > 0:
            return 1
        if b < 0:
            return -1


def rational_between(a, b) -> Fraction:
    """A short rational strictly between the exact numbers a < b."""
    a, b = as_real(a), as_real(b)
    if not a < b:
        raise ValueError("rational_between(a, b) needs a < b")
    if a._q is not None and b._q is not None:
        return _simplest_between(a._q, b._q)
    # refine until the enclosures are disjoint, then pick between them
    prec = 16
    while True:
        ha = a._q if a._q is not None else _upper(a, prec)
        lb = b._q if b._q is not None else _lower(b, prec)
        if ha < lb:
            return _simplest_between(ha, lb) if (a._q is None or ha != a._q) and (b._q is None or lb != b._q) else _simplest_between(ha, lb)
        prec *= 2


def _upper(x: Real, prec) -> Fraction:
    x._ball(prec)
    return x._hi


def _lower(x: Real, prec) -> Fraction:
    x._ball(prec)
    return x._lo


def _simplest_between(a: Fraction, b: Fraction) -> Fraction:
    """The simplest rational strictly inside (a, b), a < b
    (:func:`exactgrasp.numbers.rationals.simplest_between`)."""
    return simplest_between(a, b, closed=False)


def _pow2(e: int):
    """2**e as an arb (exact, any exponent)."""
    return flint.arb(1).mul_2exp(e) if hasattr(flint.arb, "mul_2exp") else flint.arb(2) ** e


def ball_to_float(ball_at, max_prec: int = 1 << 16) -> float:
    """The float nearest to the real number enclosed by ``ball_at(prec)``
    (a function of the precision), for display: the precision grows until
    both ends of the ball round to the same float (float(Fraction) rounds
    correctly), so the result is the correctly rounded value.  Raises
    OverflowError beyond the float range; returns the midpoint's float if
    max_prec does not settle it (the value would be a float tie)."""
    from ..algebra.poly import man_exp_to_pq
    prec = 64
    while True:
        b = ball_at(prec)
        if b.is_finite():
            m = Fraction(*man_exp_to_pq(b.mid()))
            r = Fraction(*man_exp_to_pq(b.rad()))
            lo, hi = float(m - r), float(m + r)
            if lo == hi or prec >= max_prec:
                return lo if lo == hi else float(m)
        prec *= 2


def root_of(R, ball_of_value) -> Real:
    """The root of the non-zero integer polynomial ``R`` (an ``fmpz_poly``)
    that the enclosures ``ball_of_value(prec)`` (arb balls of a value known
    to be a root of R, at increasing precision) single out: the public face
    of :meth:`Real._from_candidates`, for values given by an eliminant
    (:func:`exactgrasp.algebra.norms.eliminant`).

    >>> from exactgrasp.algebra.norms import eliminant
    >>> R = eliminant(lambda z, a: z * z - a, [[-2, 0, 1]])   # z^4 = 2
    >>> v = root_of(R, lambda prec: to_ball(Real.sqrt(2), prec).sqrt())
    >>> v * v == Real.sqrt(2)
    True
    """
    return Real._from_candidates(R, ball_of_value)


def roots_between(f, lo, hi):
    """The distinct real roots of the non-zero integer polynomial ``f`` (an
    ``fmpz_poly``) strictly between the exact numbers lo < hi, increasing, as
    Reals: isolated in a rational interval around [lo, hi] only, then
    compared with lo and hi exactly.

    >>> roots_between(P.fmpz_poly([-2, 0, 1]), 0, 2) == [Real.sqrt(2)]
    True
    """
    lo, hi = as_real(lo), as_real(hi)
    qlo = lo._q if lo._q is not None else lo.isolating_interval()[0]
    qhi = hi._q if hi._q is not None else hi.isolating_interval()[1]
    out = []
    for it in P.real_roots_between(f, qlo, qhi):
        r = Real(it) if isinstance(it, Fraction) else Real._algebraic(*it)
        if lo < r < hi:
            out.append(r)
    return out


def minimal_polynomial_coefficients(v):
    """The primitive minimal polynomial of the exact number v as integer
    coefficients, constant term first: ``[-p, q]`` for a rational p/q (the
    input form of :func:`exactgrasp.algebra.norms.eliminant`).

    >>> minimal_polynomial_coefficients(Fraction(-2, 3)), minimal_polynomial_coefficients(Real.sqrt(2))
    ([2, 3], [-2, 0, 1])
    """
    v = as_real(v)
    if v._q is not None:
        return [-v._q.numerator, v._q.denominator]
    return [int(c) for c in v._f.coeffs()]


def square(x) -> "Real":
    """``x * x`` exactly, without a resultant: with ``f(x) = E(x^2) + x O(x^2)``
    the minimal polynomial of ``x^2`` divides ``E(z)^2 - z O(z)^2`` (Graeffe's
    step, degree deg f), whose right factor the balls pick.  Its degree can
    drop to half of ``x``'s (a point ``t n(w)`` on a unit-normal ray has
    coordinates of degree 2k whose squares have degree k), which the slope of
    an orientation uses (:func:`exactgrasp.numbers.orientation.slope`).

    >>> square(Real.sqrt(2) + 1) == 3 + 2 * Real.sqrt(2)
    True
    >>> square(Real.root([-2, 0, 0, 0, 1], 1, 2)) == Real.sqrt(2)
    True
    """
    x = as_real(x)
    if x._q is not None:
        return Real(x._q * x._q)
    if x._quad is not None:
        return x * x
    if x._fe is not None and x._fe[0].gen is not x:
        return x * x  # in its field: no Graeffe step (which would lose the field)
    cs = [int(c) for c in x._f.coeffs()]
    E, O = flint.fmpz_poly(cs[0::2]), flint.fmpz_poly(cs[1::2])
    z = flint.fmpz_poly([0, 1])
    return Real._from_candidates(E * E - z * O * O, lambda prec: x._ball(prec) * x._ball(prec))


from . import field as _field  # noqa: E402 - below Real (numbers.field builds on it)
