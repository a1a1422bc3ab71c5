"""The exact sign of ``mu * A + log B`` (floor 2: numbers, no geometry).

``A`` is an integer combination of ccw measures of arcs between exact
orientations (algebraic directions) and ``B`` a product of integer powers of
cosine ratios ``cos(ell + s alpha) / cos(alpha)`` with ``alpha = atan(mu)``,
``ell`` the measure of an arc and ``s = +-1``; ``mu > 0`` is rational.  Such
numbers are the shares of the width's logarithm over half a turn of a
polygon (the paper's Theorem 2 converse, docs/realise.md, "N5").

**Theorem.**  ``mu * A + log B = 0`` iff ``A = 0`` and ``B = 1``.

*Proof.*  ``z = e^{iA}`` is algebraic (a product of powers of
``(x + iy) / |x + iy|`` for algebraic directions ``(x, y)``, and of
``(1 + i mu) / |1 + i mu|``) and ``B`` is algebraic.  Suppose
``mu A + log B = 0`` with ``A != 0``; then ``B = e^{-mu A}``.  If ``z != 1``,
take the determination ``log z = iA``: ``e^{-mu A} = exp((i mu) log z) =
z^(i mu)``, and ``i mu`` is algebraic and not rational (not real), so by the
Gelfond-Schneider theorem it is transcendental: a contradiction.  If
``z = 1``, ``A = 2 pi k`` with an integer ``k != 0``, and ``e^{-mu A} =
exp((2 i k mu) log(-1))`` with ``log(-1) = i pi`` is transcendental by the
same theorem.  So ``A = 0`` and then ``log B = 0``.  QED

So the sign is decided by arb balls at rising precision (the loop ends
because a non-zero value is eventually separated from 0); only when a ball
contains 0 and the balls of ``A`` and ``log B`` both contain 0 are ``A = 0``
(the orientations' exact product) and ``B = 1`` (the exact product of the
squared ratios, rational for rational directions) tested exactly.  No sum of
algebraic numbers is built to compare.
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from .orientation import ZERO, Orientation, measure_ball
from .real import Real, as_real, working_precision

__all__ = ["Arc", "CosRatio", "LinearLog", "ZERO_LOG"]

_PRECS = tuple(64 << k for k in range(9))    # 64 .. 16384 bits


@dataclass(frozen=True)
class Arc:
    """``k`` times the ccw measure of ``[a, b)`` (in ``[0, 2 pi)``)."""
    k: int
    a: Orientation
    b: Orientation


@dataclass(frozen=True)
class CosRatio:
    """``(cos(ell + s alpha) / cos(alpha)) ** e`` with ``ell`` the ccw
    measure of ``[a, b)``; the caller guarantees the cosine is positive.
    Equal to ``(cos ell - s mu sin ell) ** e``."""
    e: int
    s: int
    a: Orientation
    b: Orientation


@dataclass(frozen=True)
class LinearLog:
    """The real number ``mu * sum(arcs) + log prod(cos_ratios)``."""
    mu: Fraction
    arcs: tuple = ()
    cos_ratios: tuple = ()

    def __add__(self, other: "LinearLog") -> "LinearLog":
        if self.mu != other.mu:
            raise ValueError("LinearLog: different mu")
        return LinearLog(self.mu, self.arcs + other.arcs, self.cos_ratios + other.cos_ratios)

    # ------------------------------------------------------------ balls
    def _balls(self, prec: int):
        """(value, A, log B) as arb balls, or None when an arc's measure
        straddles a multiple of 2 pi at this precision."""
        import flint
        with working_precision(prec + 32):
            A = flint.arb(0)
            logB = flint.arb(0)
            mu = flint.arb(flint.fmpq(self.mu.numerator, self.mu.denominator))
            cache = {}
            for arc in self.arcs:
                m = measure_ball(arc.a, arc.b, prec) if not arc.a == arc.b else flint.arb(0)
                if m is None:
                    return None
                A += arc.k * m
            for c in self.cos_ratios:
                key = (id(c.a), id(c.b))
                m = cache.get(key)
                if m is None:
                    m = measure_ball(c.a, c.b, prec) if not c.a == c.b else flint.arb(0)
                    if m is None:
                        return None
                    cache[key] = m
                f = m.cos() - c.s * mu * m.sin()
                if not f > 0:
                    return None
                logB += c.e * f.log()
            return mu * A + logB, A, logB

    def float_value(self) -> float:
        """The value as a float, for display only."""
        for prec in _PRECS[:4]:
            b = self._balls(prec)
            if b is not None:
                return float(b[0].mid())
        return float("nan")

    # ------------------------------------------------------------ exact
    def _angle_is_zero(self) -> bool:
        """A == 0, given that |A| < 2 pi: e^{iA} == 1 exactly."""
        acc = ZERO
        for arc in self.arcs:
            if arc.k and not arc.a == arc.b:
                acc = acc + (arc.b - arc.a).times(arc.k)
        return acc == ZERO

    def _product_is_one(self) -> bool:
        """prod (cos(ell + s alpha) / cos alpha)^(2e) == 1 exactly: each
        squared ratio is (wx - s mu wy)^2 / (wx^2 + wy^2), w the direction of
        the arc's measure (rational for rational directions)."""
        num, den = Fraction(1), Fraction(1)
        rat = True
        rnum, rden = Real(1), Real(1)
        for c in self.cos_ratios:
            if c.e == 0 or c.a == c.b:
                continue
            w = c.b - c.a
            wx, wy = w.x, w.y
            if isinstance(wx, int) and isinstance(wy, int) and rat:
                f = wx - c.s * self.mu * wy
                q = Fraction(f * f, wx * wx + wy * wy)
                if c.e > 0:
                    num *= q ** c.e
                else:
                    den *= q ** (-c.e)
                continue
            rat = False
            X, Y = as_real(wx), as_real(wy)
            f = X - self.mu * c.s * Y
            q = (f * f) / (X * X + Y * Y)
            if c.e > 0:
                rnum = rnum * q ** c.e
            else:
                rden = rden * q ** (-c.e)
        if rat:
            return num == den
        return rnum * num == rden * den

    def sign(self) -> int:
        """-1, 0 or 1, exactly (the module's theorem)."""
        if not self.arcs and not self.cos_ratios:
            return 0
        angle_zero = product_one = None      # the exact tests, run at most once each
        for prec in _PRECS:
            b = self._balls(prec)
            if b is None:
                continue
            v, A, logB = b
            if v > 0:
                return 1
            if v < 0:
                return -1
            if A.contains(0) and logB.contains(0):
                if angle_zero is None:
                    import flint
                    if not (A < 2 * flint.arb.pi() and A > -2 * flint.arb.pi()):
                        continue
                    angle_zero = self._angle_is_zero()
                if angle_zero and product_one is None:
                    product_one = self._product_is_one()
                if angle_zero and product_one:
                    return 0
        raise ArithmeticError("LinearLog.sign: not separated from 0 at 16384 bits")


ZERO_LOG = LinearLog(Fraction(1))
