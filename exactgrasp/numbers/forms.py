"""Exact-or-certified linear forms in transcendental constants (floor 2:
numbers, no geometry).

A :class:`LinearForm` is ``q0 + sum q_k tau_k``: exact algebraic numbers
``q`` (int, Fraction, :class:`~exactgrasp.numbers.Real`) and transcendental
constants ``tau_k`` (:class:`Transcendental`) known only as certified arb
balls at any precision, such as the logarithms and arc tangents of the
centre-of-mass integrals of a part (exactgrasp/parts/mass.py; Rao & Goldberg
1994, section 3, assumption 5, push-grasps).  Decisions never use a
tolerance: :meth:`LinearForm.sign` is exact when no transcendental term is
left and otherwise raises the ball precision until the sign is certain, up
to :data:`MAX_PREC` bits, then raises :class:`UndecidedSignError`.  The
``exact_*`` helpers are exact arithmetic on mixed int / Fraction / Real
values that returns the simplest type (:func:`simplify_number`).
"""
from __future__ import annotations

from fractions import Fraction

import flint

from ..errors import UnsupportedError
from .real import Real, pi_ball, simplify_number, to_ball, working_precision  # noqa: F401 (pi_ball: the doctest)

__all__ = ["LinearForm", "Transcendental", "UndecidedSignError", "MAX_PREC", "exact_is_zero", "exact_sign",
           "exact_add", "exact_mul", "exact_neg", "exact_div"]

#: the largest ball precision (bits) a sign is tried at before giving up
MAX_PREC = 1 << 13


class UndecidedSignError(UnsupportedError):
    """A sign that certified balls could not decide up to MAX_PREC bits (a
    transcendental form that may be exactly zero)."""


# ----------------------------------------------------------- exact numbers

def exact_is_zero(v) -> bool:
    """Whether the exact number v (int, Fraction, Real) is 0, decided exactly."""
    if isinstance(v, Real):
        return v.sign() == 0
    return v == 0


def exact_sign(v) -> int:
    """The exact sign of an exact number."""
    if isinstance(v, Real):
        return v.sign()
    return (v > 0) - (v < 0)


def exact_mul(a, b):
    """a * b for exact numbers, in the simplest type (:func:`simplify_number`)."""
    if exact_is_zero(a) or exact_is_zero(b):
        return 0
    if isinstance(a, Real) or isinstance(b, Real):
        return simplify_number(Real(a) * Real(b) if not isinstance(a, Real) else a * (b if isinstance(b, Real) else Real(b)))
    return simplify_number(Fraction(a) * Fraction(b))


def exact_add(a, b):
    """a + b for exact numbers, in the simplest type.

    >>> exact_add(Fraction(1, 2), Fraction(1, 2)), exact_add(Real.sqrt(2), 0) == Real.sqrt(2)
    (1, True)
    """
    if exact_is_zero(a):
        return b
    if exact_is_zero(b):
        return a
    if isinstance(a, Real) or isinstance(b, Real):
        return simplify_number((a if isinstance(a, Real) else Real(a)) + (b if isinstance(b, Real) else Real(b)))
    return simplify_number(Fraction(a) + Fraction(b))


def exact_neg(a):
    """-a for an exact number."""
    return exact_mul(-1, a)


def exact_div(a, b):
    """a / b for exact numbers (b != 0), in the simplest type."""
    if isinstance(a, Real) or isinstance(b, Real):
        return simplify_number((a if isinstance(a, Real) else Real(a)) / (b if isinstance(b, Real) else Real(b)))
    return simplify_number(Fraction(a) / Fraction(b))


# -------------------------------------------------- transcendental constants

class Transcendental:
    """A real constant known only through certified balls: ``ball(prec)``
    returns an arb containing it.  ``key`` identifies it (equal keys are the
    same constant, so their coefficients may be added exactly)."""

    __slots__ = ("key", "_ball", "label")

    def __init__(self, key, ball, label):
        self.key, self._ball, self.label = key, ball, label

    def ball(self, prec: int) -> flint.arb:
        with working_precision(prec + 16, exactly=True):
            return self._ball(prec)

    def __repr__(self):
        return f"Transcendental({self.label})"


class LinearForm:
    """``const + sum coeff_k * tau_k``: exact algebraic ``const`` and
    coefficients, transcendental ``tau_k`` (:class:`Transcendental`).
    Immutable; exact when no coefficient is left.

    >>> pi = Transcendental(("pi",), lambda prec: pi_ball(), "pi")
    >>> f = LinearForm(Fraction(-22, 7), {pi.key: (1, pi)})     # pi - 22/7
    >>> f.sign(), (f - f).is_exact()
    (-1, True)
    """

    __slots__ = ("const", "terms")

    def __init__(self, const=0, terms=None):
        self.const = const
        self.terms = {k: v for k, v in (terms or {}).items() if not exact_is_zero(v[0])}

    @classmethod
    def of(cls, x) -> "LinearForm":
        return x if isinstance(x, LinearForm) else cls(x)

    def __add__(self, other):
        other = LinearForm.of(other)
        terms = dict(self.terms)
        for k, (c, t) in other.terms.items():
            if k in terms:
                terms[k] = (exact_add(terms[k][0], c), t)
            else:
                terms[k] = (c, t)
        return LinearForm(exact_add(self.const, other.const), terms)

    __radd__ = __add__

    def __neg__(self):
        return self.scale(-1)

    def __sub__(self, other):
        return self + (-LinearForm.of(other))

    def scale(self, q) -> "LinearForm":
        """q times the form, q exact."""
        return LinearForm(exact_mul(q, self.const), {k: (exact_mul(q, c), t) for k, (c, t) in self.terms.items()})

    def is_exact(self) -> bool:
        return not self.terms

    def exact_value(self):
        if self.terms:
            raise ValueError("the form has transcendental terms")
        return self.const

    def ball(self, prec: int = 64) -> flint.arb:
        with working_precision(prec + 16, exactly=True):
            acc = to_ball(self.const, prec)
            for c, t in self.terms.values():
                acc = acc + to_ball(c, prec) * t.ball(prec)
            return acc

    def sign(self) -> int:
        """The exact sign: exact arithmetic when there is no transcendental
        term, else certified balls at rising precision (never a tolerance)."""
        if not self.terms:
            return exact_sign(self.const)
        prec = 64
        while prec <= MAX_PREC:
            b = self.ball(prec)
            if b > 0:
                return 1
            if b < 0:
                return -1
            prec *= 2
        raise UndecidedSignError(f"the sign of {self} is not decided by balls of {MAX_PREC} bits "
                                 f"(it may be exactly zero: a relation between transcendental constants)")

    def __float__(self):
        return float(self.ball(80).mid())

    def __repr__(self):
        body = [str(self.const)] + [f"({c})*{t.label}" for c, t in self.terms.values()]
        return " + ".join(body)
