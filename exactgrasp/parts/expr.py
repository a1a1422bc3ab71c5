"""Whitelisted parser for exact numbers and rational functions (floor 3).

Part files write exact numbers and curve coordinates as text.  The text is
read by a small tokenizer and a recursive-descent parser over a fixed
grammar; nothing is ever evaluated by Python (no ``eval``, no sympy parser).

Grammar (Python's precedence; ``**`` binds tighter than unary minus and is
right-associative, so ``-t**2`` is ``-(t**2)`` and ``2**3**2`` is ``2**9``)::

    expr   := term (("+" | "-") term)*
    term   := unary (("*" | "/") unary)*
    unary  := ("+" | "-")* power
    power  := atom ("**" unary)?            the exponent is an integer constant
    atom   := NUMBER | NAME | "(" expr ")"
            | "sqrt" "(" expr ")"
            | "root" "(" polynomial-in-x "," rational "," rational ")"
    NUMBER := 12 | 1.25 | .5 | 1e-3 | 2.5E+2  (a decimal is the exact rational it spells)

Powers are written ``**`` only; ``^`` is refused with a hint.  Negative
integer exponents are allowed (``t**-2`` is ``1/t**2``).

Exact numbers (:func:`parse_number`) may be irrational real algebraic
numbers: ``sqrt(x)`` of a non-negative number, and ``root(p, lo, hi)``, the
unique real root of the polynomial ``p`` in ``x`` (rational coefficients) in
the open interval ``(lo, hi)`` with rational end-points.  This is the form
``str(Real)`` writes, so ``parse_number(str(r)) == r``.

Rational functions (:func:`parse_rational_function`) use one variable
(``t`` by default) and rational coefficients; a constant sub-expression such
as ``sqrt(4)`` is fine, an irrational one such as ``sqrt(2)`` is refused
("curve coefficients must be rational").  Results are reduced (numerator and
denominator coprime, denominator monic).

Limits (checked before the work they guard; exceeding one raises
:class:`ExprLimitError`, whose message contains the word "limit"):

=============================  =========================================
``MAX_TEXT_LENGTH``            10,000 characters of expression text
``MAX_CANONICAL_TEXT_LENGTH``  1,200,000 characters for a number in the
                               canonical form the library prints, one
                               ``root(P, lo, hi)`` (optionally negated;
                               an ``atan2`` of two such numbers twice
                               that): its cost is bounded by
                               ``MAX_ROOT_DEGREE`` and ``MAX_BITS``, which
                               are checked, and every value the library
                               writes must read back (257 coefficients of
                               14,000 bits are about 1.08 million digits)
``MAX_LITERAL_DIGITS``         1,000 digits in one number literal (and in
                               a JSON integer)
``MAX_DECIMAL_EXPONENT``       ``|e| <= 1000`` in a literal like ``1e-3``
``MAX_DEPTH``                  100 levels of nesting (parentheses, function
                               arguments, exponents); no RecursionError
``MAX_EXPONENT``               ``|k| <= 256`` for ``** k``
``MAX_DEGREE``                 24, the degree of a curve's numerator and of
                               its denominator after reduction
``MAX_INTERMEDIATE_DEGREE``    256, any polynomial while a curve is built
``MAX_ROOT_DEGREE``            256, the polynomial of ``root(...)`` (the
                               library writes numbers of degree up to 90
                               in ``bounds``; it reads back what it writes)
``MAX_BITS``                   14,000 bits in any intermediate integer
                               (numerator, denominator, coefficient of a
                               curve or of a minimal polynomial)
``MAX_ALGEBRAIC_DEGREE``       64, the degree of the eliminant that one
                               operation on two irrational numbers needs
                               (``deg a * deg b``); a single number may
                               have degree up to ``MAX_ROOT_DEGREE``
``MAX_ALGEBRAIC_BITS``         16,384 bits, the predicted coefficient size
                               of that eliminant
=============================  =========================================

>>> parse_number("-3/2")
Fraction(-3, 2)
>>> parse_number("0.25")
Fraction(1, 4)
>>> str(parse_number("sqrt(2)/3"))
'sqrt(2)/3'
>>> parse_rational_function("3*(1-t**2)/(1+t**2)")
([Fraction(3, 1), Fraction(0, 1), Fraction(-3, 1)], [Fraction(1, 1), Fraction(0, 1), Fraction(1, 1)])
"""
from __future__ import annotations

import math
import re
from fractions import Fraction
from functools import lru_cache

from ..algebra.poly import fmpq_poly, fq
from ..numbers import Real
from ..numbers.field import field_degree, same_field

__all__ = [
    "ExprError",
    "ExprLimitError",
    "parse_number",
    "parse_rational_function",
    "parse_orientation",
    "format_polynomial",
    "MAX_TEXT_LENGTH",
    "MAX_CANONICAL_TEXT_LENGTH",
    "MAX_LITERAL_DIGITS",
    "MAX_DECIMAL_EXPONENT",
    "MAX_DEPTH",
    "MAX_EXPONENT",
    "MAX_DEGREE",
    "MAX_INTERMEDIATE_DEGREE",
    "MAX_ROOT_DEGREE",
    "MAX_BITS",
    "MAX_ALGEBRAIC_DEGREE",
    "MAX_ALGEBRAIC_BITS",
]

MAX_TEXT_LENGTH = 10_000
MAX_CANONICAL_TEXT_LENGTH = 1_200_000
#: one canonical algebraic number: ``root(P, lo, hi)`` with no parenthesis inside
_CANONICAL_ROOT = re.compile(r"\s*-?\s*root\([^()]*\)\s*")
MAX_LITERAL_DIGITS = 1000
MAX_DECIMAL_EXPONENT = 1000
MAX_DEPTH = 100
MAX_EXPONENT = 256
MAX_DEGREE = 24
MAX_INTERMEDIATE_DEGREE = 256
MAX_ROOT_DEGREE = 256
MAX_BITS = 14_000
MAX_ALGEBRAIC_DEGREE = 64
MAX_ALGEBRAIC_BITS = 16_384

_LITERAL_BOUND = 10 ** MAX_LITERAL_DIGITS  # the smallest integer with too many digits


class ExprError(ValueError):
    """Text that is not a valid exact number or rational function.

    ``reason`` is the problem without the quoted input.
    """

    def __init__(self, message, reason=None):
        super().__init__(message)
        self.reason = reason if reason is not None else message


class ExprLimitError(ExprError):
    """Input larger than one of the documented limits."""


class _Fail(Exception):
    """Internal: a problem found while parsing (wrapped into ExprError)."""

    def __init__(self, reason, limit=False):
        super().__init__(reason)
        self.reason, self.limit = reason, limit


def _limit(reason):
    return _Fail(reason, limit=True)


def _quote(text: str, width: int = 40) -> str:
    if len(text) > width:
        text = text[: width - 3] + "..."
    return repr(text)


# ---------------------------------------------------------------- tokenizer

_TOKEN_RE = re.compile(
    r"""
    (?P<ws>[ \t\r\n]+)
  | (?P<num>(?P<mant>[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE](?P<exp>[+-]?[0-9]+))?)
  | (?P<name>[A-Za-z_][A-Za-z0-9_]*)
  | (?P<op>\*\*|[-+*/(),])
    """,
    re.VERBOSE | re.ASCII,
)

_NOT_FINITE = {"inf", "infinity", "nan"}


def _literal(mant: str, exp: str | None, pos: int) -> Fraction:
    digits = mant.replace(".", "")
    if len(digits.lstrip("0")) > MAX_LITERAL_DIGITS:
        raise _limit(f"the number at position {pos} has more than {MAX_LITERAL_DIGITS} digits (limit)")
    whole, _, frac = mant.partition(".")
    value = Fraction(int(whole + frac or "0"), 10 ** len(frac))
    if exp is not None:
        e = exp.lstrip("+-").lstrip("0")
        if len(e) > 4 or int(e or "0") > MAX_DECIMAL_EXPONENT:
            raise _limit(f"the decimal exponent at position {pos} is over the limit of {MAX_DECIMAL_EXPONENT}")
        k = int(exp)
        value = value * 10 ** k if k >= 0 else value / 10 ** (-k)
    return value


def _tokenize(text: str):
    """List of (kind, value, pos); kind is 'num', 'name', an operator or 'end'."""
    tokens, pos, n = [], 0, len(text)
    while pos < n:
        m = _TOKEN_RE.match(text, pos)
        if m is None:
            ch = text[pos]
            if ch == "^":
                raise _Fail(f"'^' at position {pos} is not supported: write powers with **")
            raise _Fail(f"unexpected character {ch!r} at position {pos}")
        kind = m.lastgroup
        if kind == "num":
            tokens.append(("num", _literal(m.group("mant"), m.group("exp"), pos), pos))
        elif kind == "name":
            tokens.append(("name", m.group(), pos))
        elif kind == "op":
            tokens.append((m.group(), None, pos))
        pos = m.end()
    tokens.append(("end", None, n))
    return tokens


def _check_nesting(tokens):
    depth = 0
    for kind, _, pos in tokens:
        if kind == "(":
            depth += 1
            if depth > MAX_DEPTH:
                raise _limit(f"parentheses nested more than {MAX_DEPTH} deep (limit) at position {pos}")
        elif kind == ")":
            depth -= 1


# ------------------------------------------------------------ size helpers

def _qbits(q: Fraction) -> int:
    return max(q.numerator.bit_length(), q.denominator.bit_length())


def _too_many_digits(n: int) -> bool:
    """More than MAX_LITERAL_DIGITS decimal digits (without converting to text)."""
    return n.bit_length() > _LITERAL_BOUND.bit_length() or abs(n) >= _LITERAL_BOUND


def _check_qbits(q: Fraction) -> Fraction:
    if _qbits(q) > MAX_BITS:
        raise _limit(f"an intermediate number has more than {MAX_BITS} bits (limit)")
    return q


def _height(r: Real) -> int:
    return max(abs(int(c)).bit_length() for c in r.minimal_polynomial.coeffs())


def _exponent_value(v) -> int:
    if not isinstance(v, Fraction) or v.denominator != 1:
        raise _Fail(f"exponents must be integer constants, not {v}")
    k = v.numerator
    if abs(k) > MAX_EXPONENT:
        raise _limit(f"exponent {k} is over the limit of {MAX_EXPONENT}")
    return k


# ---------------------------------------------------------------- domains

class _NumberDomain:
    """Exact real numbers: Fraction, or Real when irrational."""

    what = "exact number"

    def const(self, q: Fraction):
        return q

    def name(self, name: str):
        if name.lower() in _NOT_FINITE:
            raise _Fail(f"{name!r} is not finite")
        raise _Fail(f"unknown name {name!r}")

    def from_number(self, v):
        return v

    # arithmetic ---------------------------------------------------------
    @staticmethod
    def _norm(v):
        if isinstance(v, Real):
            if v.is_rational():
                return _check_qbits(v.to_fraction())
            # one number may have the degree of a root() literal; operations
            # combining two are held to MAX_ALGEBRAIC_DEGREE (_check_binary)
            if v.degree > MAX_ROOT_DEGREE:
                raise _limit(f"an algebraic number of degree {v.degree} is over the limit of {MAX_ROOT_DEGREE}")
            if _height(v) > MAX_BITS:
                raise _limit(f"an algebraic number has a minimal polynomial with more than {MAX_BITS}-bit "
                             "coefficients (limit)")
            return v
        return _check_qbits(v)

    @staticmethod
    def _check_binary(a, b):
        """Refuse, before computing, an operation whose eliminant is too big."""
        ra, rb = isinstance(a, Real), isinstance(b, Real)
        if ra and rb and same_field(a, b):
            # one number field: polynomial arithmetic modulo its defining
            # polynomial, no eliminant (exactgrasp.numbers.field)
            if field_degree(a) > MAX_ALGEBRAIC_DEGREE:
                raise _limit(f"arithmetic in a number field of degree {field_degree(a)} is over the limit of "
                             f"{MAX_ALGEBRAIC_DEGREE}")
            return
        if ra and rb:
            da, db = a.degree, b.degree
            if da * db > MAX_ALGEBRAIC_DEGREE:
                raise _limit(f"combining algebraic numbers of degrees {da} and {db} needs degree {da * db}, "
                             f"over the limit of {MAX_ALGEBRAIC_DEGREE}")
            bits = db * _height(a) + da * _height(b) + da * db
            if bits > MAX_ALGEBRAIC_BITS:
                raise _limit(f"combining these algebraic numbers needs about {bits}-bit coefficients, "
                             f"over the limit of {MAX_ALGEBRAIC_BITS}")
        elif ra or rb:
            r, q = (a, b) if ra else (b, a)
            if _height(r) + r.degree * (_qbits(q) + 1) > MAX_BITS:
                raise _limit(f"an intermediate polynomial would have more than {MAX_BITS}-bit coefficients (limit)")

    def add(self, a, b):
        self._check_binary(a, b)
        return self._norm(a + b)

    def sub(self, a, b):
        self._check_binary(a, b)
        return self._norm(a - b)

    def mul(self, a, b):
        self._check_binary(a, b)
        return self._norm(a * b)

    def div(self, a, b):
        if b == 0:
            raise _Fail("division by zero")
        self._check_binary(a, b)
        return self._norm(a / b)

    def neg(self, a):
        return -a

    def pow(self, a, k: int):
        if a == 0 and k < 0:
            raise _Fail("division by zero (0 to a negative power)")
        if isinstance(a, Real):
            # a power stays in a's number field (polynomial arithmetic in it)
            # (its coefficients there grow like k times the height of a's
            # minimal polynomial)
            d, h = field_degree(a), _height(a)
            if d > MAX_ALGEBRAIC_DEGREE or abs(k) * (h + 1) > MAX_ALGEBRAIC_BITS:
                raise _limit(f"the power {k} of an algebraic number of degree {d} is over the size limits")
        elif abs(k) * _qbits(a) > MAX_BITS:
            raise _limit(f"the power {k} would have more than {MAX_BITS} bits (limit)")
        return self._norm(a ** k)

    def sqrt(self, a):
        if a < 0:
            raise _Fail(f"square root of a negative number ({a})")
        if isinstance(a, Real) and 2 * a.degree > MAX_ALGEBRAIC_DEGREE:
            raise _limit(f"sqrt of an algebraic number of degree {a.degree} is over the limit "
                         f"of {MAX_ALGEBRAIC_DEGREE}")
        return self._norm(Real.sqrt(a))


class _ExponentDomain(_NumberDomain):
    """Numbers inside an exponent: names are refused with a clear message."""

    def name(self, name: str):
        raise _Fail(f"exponents must be integer constants, not an expression in {name!r}")


class _RatFuncDomain:
    """Rational functions of one variable with rational coefficients, kept as
    a reduced pair (numerator, monic denominator) of ``fmpq_poly``."""

    def __init__(self, var: str, label: str):
        self.var, self.label = var, label

    def const(self, q: Fraction):
        return (fmpq_poly([fq(q)]), fmpq_poly([1]))

    def name(self, name: str):
        if name == self.var:
            return (fmpq_poly([0, 1]), fmpq_poly([1]))
        if name.lower() in _NOT_FINITE:
            raise _Fail(f"{name!r} is not finite")
        raise _Fail(f"unknown name {name!r} (the only variable here is {self.var})")

    def from_number(self, v):
        if isinstance(v, Real):
            raise _Fail(f"{self.label} coefficients must be rational ({v} is irrational)")
        return self.const(v)

    # helpers ------------------------------------------------------------
    @staticmethod
    def _bits(p) -> int:
        num = p.numer()
        b = max((abs(int(c)).bit_length() for c in num.coeffs()), default=0)
        return max(b, int(p.denom()).bit_length())

    @classmethod
    def _size(cls, f):
        n, d = f
        return max(n.degree(), d.degree(), 0), max(cls._bits(n), cls._bits(d))

    def _reduce(self, n, d):
        if n.is_zero():
            return (n, fmpq_poly([1]))
        g = n.gcd(d)
        if g.degree() > 0:
            n, _ = divmod(n, g)
            d, _ = divmod(d, g)
        lc = d.coeffs()[-1]
        if lc != 1:
            n, d = n / lc, d / lc
        f = (n, d)
        deg, bits = self._size(f)
        if deg > MAX_INTERMEDIATE_DEGREE:
            raise _limit(f"an intermediate polynomial has degree {deg}, over the limit of {MAX_INTERMEDIATE_DEGREE}")
        if bits > MAX_BITS:
            raise _limit(f"an intermediate polynomial has more than {MAX_BITS}-bit coefficients (limit)")
        return f

    def _check_product(self, f, g):
        (df, bf), (dg, bg) = self._size(f), self._size(g)
        if df + dg > 2 * MAX_INTERMEDIATE_DEGREE or bf + bg > 2 * MAX_BITS:
            raise _limit("an intermediate polynomial would be over the size limits")

    # arithmetic ---------------------------------------------------------
    def add(self, f, g):
        self._check_product(f, g)
        (a, b), (c, d) = f, g
        if b == d:
            return self._reduce(a + c, b)
        return self._reduce(a * d + c * b, b * d)

    def sub(self, f, g):
        return self.add(f, self.neg(g))

    def mul(self, f, g):
        self._check_product(f, g)
        return self._reduce(f[0] * g[0], f[1] * g[1])

    def div(self, f, g):
        if g[0].is_zero():
            raise _Fail("division by zero")
        self._check_product(f, g)
        return self._reduce(f[0] * g[1], f[1] * g[0])

    def neg(self, f):
        return (-f[0], f[1])

    def pow(self, f, k: int):
        n, d = f
        if k < 0:
            if n.is_zero():
                raise _Fail("division by zero (0 to a negative power)")
            n, d, k = d, n, -k
        deg, bits = self._size(f)
        if deg * k > MAX_INTERMEDIATE_DEGREE or (bits + deg + 1) * k > MAX_BITS:
            raise _limit(f"the power {k} would be over the size limits (degree {MAX_INTERMEDIATE_DEGREE}, "
                         f"{MAX_BITS} bits)")
        return self._reduce(n ** k, d ** k)

    def constant_value(self, f):
        """The Fraction value of a constant, or None."""
        n, d = f
        if n.degree() > 0 or d.degree() > 0:
            return None
        return _fmpq_to_fraction(n[0]) if not n.is_zero() else Fraction(0)

    def sqrt(self, f):
        q = self.constant_value(f)
        if q is None:
            raise _Fail(f"sqrt() of an expression in {self.var} is not a rational function")
        return self.from_number(_NumberDomain().sqrt(q))


def _fmpq_to_fraction(c) -> Fraction:
    return Fraction(int(c.p), int(c.q))


def _coeff_list(p) -> list:
    if p.is_zero():
        return [Fraction(0)]
    return [_fmpq_to_fraction(c) for c in p.coeffs()]


# ----------------------------------------------------------------- parser

class _Parser:
    """Recursive descent over the token list, computing in ``domain`` as it
    goes (no syntax tree, so long flat sums never recurse)."""

    def __init__(self, tokens, domain):
        self.tokens, self.i, self.dom, self.depth = tokens, 0, domain, 0

    # token helpers ------------------------------------------------------
    def peek(self):
        return self.tokens[self.i][0]

    def take(self):
        tok = self.tokens[self.i]
        self.i += 1
        return tok

    def expect(self, kind):
        tok = self.take()
        if tok[0] != kind:
            raise _Fail(f"expected {kind!r} at position {tok[2]}, found {_describe(tok)}")
        return tok

    def enter(self):
        self.depth += 1
        if self.depth > MAX_DEPTH:
            raise _limit(f"expression nested more than {MAX_DEPTH} deep (limit)")

    def leave(self):
        self.depth -= 1

    def in_domain(self, domain, parse):
        saved, self.dom = self.dom, domain
        try:
            return parse()
        finally:
            self.dom = saved

    # grammar ------------------------------------------------------------
    def parse(self):
        if self.peek() == "end":
            raise _Fail("empty expression")
        v = self.expr()
        if self.peek() != "end":
            raise _Fail(f"unexpected {_describe(self.tokens[self.i])}")
        return v

    def expr(self):
        v = self.term()
        while self.peek() in ("+", "-"):
            op = self.take()[0]
            w = self.term()
            v = self.dom.add(v, w) if op == "+" else self.dom.sub(v, w)
        return v

    def term(self):
        v = self.unary()
        while self.peek() in ("*", "/"):
            op = self.take()[0]
            w = self.unary()
            v = self.dom.mul(v, w) if op == "*" else self.dom.div(v, w)
        return v

    def unary(self):
        negative = False
        while self.peek() in ("+", "-"):
            negative ^= self.take()[0] == "-"
        v = self.power()
        return self.dom.neg(v) if negative else v

    def power(self):
        base = self.atom()
        if self.peek() != "**":
            return base
        self.take()
        self.enter()
        k = _exponent_value(self.in_domain(_ExponentDomain(), self.unary))
        self.leave()
        return self.dom.pow(base, k)

    def atom(self):
        kind, value, pos = self.take()
        if kind == "num":
            return self.dom.const(value)
        if kind == "name":
            if self.peek() == "(":
                return self.call(value, pos)
            return self.dom.name(value)
        if kind == "(":
            self.enter()
            v = self.expr()
            self.expect(")")
            self.leave()
            return v
        raise _Fail(f"unexpected {_describe((kind, value, pos))}")

    def call(self, name, pos):
        self.take()  # "("
        self.enter()
        if name == "sqrt":
            v = self.dom.sqrt(self.expr())
        elif name == "root":
            v = self.dom.from_number(self.root_args())
        else:
            raise _Fail(f"unknown function {name!r} at position {pos} (known: sqrt, root)")
        self.expect(")")
        self.leave()
        return v

    def root_args(self):
        poly = _RatFuncDomain("x", "root() polynomial")
        f = self.in_domain(poly, self.expr)
        if f[1].degree() > 0:
            raise _Fail("the first argument of root() must be a polynomial in x")
        coeffs = _coeff_list(f[0] / f[1][0])
        bounds = []
        for _ in range(2):
            self.expect(",")
            b = self.in_domain(_NumberDomain(), self.expr)
            if isinstance(b, Real):
                raise _Fail("the bounds of root() must be rational")
            bounds.append(b)
        return _make_root(coeffs, *bounds)


def _make_root(coeffs, lo, hi):
    if len(coeffs) - 1 > MAX_ROOT_DEGREE:
        raise _limit(f"root() polynomial of degree {len(coeffs) - 1} is over the limit of {MAX_ROOT_DEGREE}")
    if all(c == 0 for c in coeffs):
        raise _Fail("root() needs a non-zero polynomial")
    den = math.lcm(*(c.denominator for c in coeffs))
    ints = [int(c * den) for c in coeffs]
    if any(_too_many_digits(c) for c in ints):
        raise _limit(f"root() polynomial coefficients have more than {MAX_LITERAL_DIGITS} digits (limit)")
    if not lo < hi:
        raise _Fail(f"root() needs lo < hi, got ({lo}, {hi})")
    try:
        return _NumberDomain._norm(_root(tuple(ints), lo, hi))
    except ValueError as e:
        raise _Fail(str(e)) from None


@lru_cache(maxsize=4096)
def _root(ints, lo, hi):
    """One Real per root() literal: a number written in the basis of its
    field repeats its generator's literal (exactgrasp.numbers.field), and
    isolating the roots again would cost more than the field arithmetic."""
    return Real.root(list(ints), lo, hi)


def _describe(tok) -> str:
    kind, value, pos = tok
    if kind == "end":
        return "the end of the text"
    if kind == "num":
        return f"number {value} at position {pos}"
    if kind == "name":
        return f"{value!r} at position {pos}"
    return f"{kind!r} at position {pos}"


# ------------------------------------------------------------- public API

def _check_scalar(value, what: str):
    """Return the text to parse, or an exact int, or raise ExprError."""
    if isinstance(value, bool):
        raise ExprError(f"{str(value).lower()} is not {what}", "a JSON boolean is not a number")
    if isinstance(value, float):
        if not math.isfinite(value):
            raise ExprError(f"{value} is not finite", "not finite")
        text = repr(value)
        raise ExprError(f"JSON number {text} is not exact: write it as a string \"{text}\"",
                        "floats are not exact")
    if isinstance(value, int):
        if _too_many_digits(value):
            raise ExprLimitError(f"an integer with more than {MAX_LITERAL_DIGITS} digits is over the limit")
        return value
    if not isinstance(value, str):
        raise ExprError(f"expected {what} (a JSON integer or a string), got {type(value).__name__}")
    if len(value) > MAX_TEXT_LENGTH and not _long_canonical_ok(value):
        raise ExprLimitError(f"expression of {len(value)} characters is over the limit of {MAX_TEXT_LENGTH}")
    return value


def _long_canonical_ok(text: str, limit: int = MAX_CANONICAL_TEXT_LENGTH) -> bool:
    """A text over MAX_TEXT_LENGTH is still read when it is one canonical
    ``root(P, lo, hi)`` (what the library prints) within ``limit``."""
    return len(text) <= limit and _CANONICAL_ROOT.fullmatch(text) is not None


def _run(text: str, domain, what: str):
    try:
        tokens = _tokenize(text)
        _check_nesting(tokens)
        return _Parser(tokens, domain).parse()
    except _Fail as e:
        cls = ExprLimitError if e.limit else ExprError
        raise cls(f"{_quote(text)} is not {what}: {e.reason}", e.reason) from None
    except ZeroDivisionError:
        raise ExprError(f"{_quote(text)} is not {what}: division by zero", "division by zero") from None


def _simplest(q: Fraction):
    return q.numerator if q.denominator == 1 else q


def parse_number(value):
    """An exact number from a JSON value: an int, or a string of an exact
    expression (module docstring).  Fractions and Reals pass through.

    Returns an ``int`` for integers, a ``Fraction`` for other rationals and a
    :class:`~exactgrasp.numbers.Real` for irrational numbers.

    Raises
    ------
    ExprError
        JSON floats (write them as strings), booleans, non-numeric text,
        division by zero, sqrt of a negative number, ``root`` without exactly
        one root in its interval.
    ExprLimitError
        Any limit of the module docstring.

    >>> parse_number(7), parse_number("1e-3")
    (7, Fraction(1, 1000))
    >>> parse_number("root(x**3 - 3, 23/16, 3/2)") ** 3
    Real(3)
    """
    if isinstance(value, Real):
        return _simplest(value.to_fraction()) if value.is_rational() else value
    if isinstance(value, Fraction):
        return _simplest(value)
    text = _check_scalar(value, "an exact number")
    if isinstance(text, int):
        return text
    if len(text) > MAX_TEXT_LENGTH:   # a long canonical root: not kept in the cache
        return _parse_number_text.__wrapped__(text)
    return _parse_number_text(text)


@lru_cache(maxsize=1024)
def _parse_number_text(text: str):
    # Cached: part files repeat coordinates such as "sqrt(3)/2", and making
    # an irrational Real costs milliseconds.  Values are immutable.
    v = _run(text, _NumberDomain(), "an exact number")
    return _simplest(v) if isinstance(v, Fraction) else v


def parse_rational_function(text, var: str = "t"):
    """``(num, den)``: coefficient lists (Fractions, constant term first) of
    the reduced rational function of ``var`` that ``text`` spells; ``den`` is
    monic and not zero.  A JSON integer is a constant function.

    Raises
    ------
    ExprError
        Bad syntax, names other than ``var``, irrational coefficients
        ("curve coefficients must be rational"), division by zero.
    ExprLimitError
        Degree over ``MAX_DEGREE`` after reduction, or any other limit.

    >>> parse_rational_function("(2*t)/(1+t**2)")
    ([Fraction(0, 1), Fraction(2, 1)], [Fraction(1, 1), Fraction(0, 1), Fraction(1, 1)])
    """
    what = f"a rational function of {var}"
    value = _check_scalar(text, what)
    if isinstance(value, int):
        return [Fraction(value)], [Fraction(1)]
    n, d = _run(value, _RatFuncDomain(var, "curve"), what)
    for part, p in (("numerator", n), ("denominator", d)):
        if p.degree() > MAX_DEGREE:
            raise ExprLimitError(f"{_quote(value)}: the {part} has degree {p.degree()}, "
                                 f"over the limit of {MAX_DEGREE}")
    return _coeff_list(n), _coeff_list(d)


def _split_top_level(inner: str):
    """Split ``a, b`` at top-level commas (exact forms like root(...) have
    commas of their own)."""
    parts, depth, cur = [], 0, []
    for ch in inner:
        if ch in "([":
            depth += 1
        elif ch in ")]":
            depth -= 1
        if ch == "," and depth == 0:
            parts.append("".join(cur))
            cur = []
        else:
            cur.append(ch)
    parts.append("".join(cur))
    return [p.strip() for p in parts]


def parse_orientation(text: str):
    """Read back an exact orientation string ``atan2(Y, X)`` as written by
    :class:`exactgrasp.numbers.Orientation` (Y and X exact numbers, parsed by
    the same whitelist as :func:`parse_number`).

    >>> str(parse_orientation("atan2(1, sqrt(3))"))
    'atan2(1, sqrt(3))'
    >>> parse_orientation("atan2(2, 4)") == parse_orientation("atan2(1, 2)")
    True
    """
    from ..numbers import Orientation
    if not isinstance(text, str):
        raise ExprError("an orientation must be a string atan2(Y, X)")
    if len(text) > MAX_TEXT_LENGTH and len(text) > 2 * MAX_CANONICAL_TEXT_LENGTH + 32:
        raise ExprLimitError(f"orientation text longer than the limit of {MAX_TEXT_LENGTH} characters")
    t = text.strip()
    if not (t.startswith("atan2") and t[5:].lstrip().startswith("(") and t.endswith(")")):
        raise ExprError(f"{_quote(t)} is not an orientation atan2(Y, X)")
    inner = t[5:].lstrip()[1:-1]
    args = _split_top_level(inner)
    if len(args) != 2:
        raise ExprError(f"{_quote(t)}: atan2 takes two numbers, atan2(Y, X)")
    if len(text) > MAX_TEXT_LENGTH and not all(len(a) <= MAX_TEXT_LENGTH or _long_canonical_ok(a) for a in args):
        raise ExprLimitError(f"orientation text longer than the limit of {MAX_TEXT_LENGTH} characters")
    y, x = (parse_number(a) for a in args)
    try:
        return Orientation(x, y)
    except ValueError:
        raise ExprError("atan2(0, 0) is not an orientation") from None


def format_polynomial(coeffs, var: str = "t") -> str:
    """A polynomial with rational coefficients (constant term first) as text
    that :func:`parse_rational_function` reads back.

    >>> format_polynomial([Fraction(1, 2), 1, Fraction(-3, 2)])
    '-3/2*t**2 + t + 1/2'
    """
    terms = []
    for k in range(len(coeffs) - 1, -1, -1):
        c = Fraction(int(coeffs[k])) if not isinstance(coeffs[k], (int, Fraction)) else Fraction(coeffs[k])
        if c == 0:
            continue
        mono = "" if k == 0 else (var if k == 1 else f"{var}**{k}")
        a = abs(c)
        body = str(a) if not mono else (mono if a == 1 else f"{a}*{mono}")
        if not terms:
            terms.append(("-" if c < 0 else "") + body)
        else:
            terms.append(("- " if c < 0 else "+ ") + body)
    return " ".join(terms) if terms else "0"
