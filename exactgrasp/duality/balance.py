"""N5, the width balances: at a given mu, the exact range of the integral of
tan psi over half a turn that a polygon with a given Gamma_d can have (the
converse of the paper's Theorem 2, docs/realise.md, "N5").

For a polygon psi (the angle between the contact chord and the jaw normal)
rises with slope 1 and only jumps down, and d'/d = -tan psi, so the width
returns after half a turn iff the integral of tan psi over it is 0.  Each
piece of Gamma_d bounds its share of that integral (the table of
docs/realise.md); every bound is ``mu * A + log B`` with ``A`` a sum of exact
angles and ``B`` a product of cosine ratios
(:class:`~exactgrasp.numbers.linearlogs.LinearLog`), or infinite.  The
pieces' shares are independent and each ranges over an interval whose
least end is never attained for the whole half turn, nor its largest
(docs/realise.md), so a polygon exists iff ``sum(least) < 0 < sum(largest)``,
decided exactly by :meth:`LinearLog.sign`.
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from ..mechanics.steps import RAMP, STEP
from ..numbers import HALF_PI, ZERO, Orientation
from ..numbers.linearlogs import Arc, CosRatio, LinearLog
from ..numbers.orientation import measure_cmp
from .stepramp import DECREASING, INCREASING, INTERIOR

__all__ = ["Share", "Balance", "piece_shares", "width_balance"]


@dataclass(frozen=True)
class Share:
    """One piece's share of the half-turn integral of tan psi: ``lo`` and
    ``hi`` are its infimum and supremum (``None``: minus / plus infinity)."""
    index: int
    lo: LinearLog | None
    hi: LinearLog | None


@dataclass(frozen=True)
class Balance:
    """The exact N5 verdict: ``lo_sign``, ``hi_sign`` the signs of the sums
    of least and largest shares (``None`` for an infinite sum), and the
    pieces that make it fail (empty when it holds)."""
    mu: Fraction
    shares: tuple
    lo_sign: int | None
    hi_sign: int | None

    @property
    def holds(self) -> bool:
        return (self.lo_sign is None or self.lo_sign < 0) and (self.hi_sign is None or self.hi_sign > 0)

    def total(self, which: str) -> LinearLog | None:
        acc = LinearLog(self.mu)
        for s in self.shares:
            t = s.lo if which == "lo" else s.hi
            if t is None:
                return None
            acc = acc + t
        return acc

    def culprits(self) -> tuple:
        """The pieces (indices over half a turn) whose least share is
        positive when the least sum is >= 0, or whose largest share is
        negative when the largest sum is <= 0 (exact signs)."""
        if self.lo_sign is not None and self.lo_sign >= 0:
            return tuple(s.index for s in self.shares if s.lo is not None and s.lo.sign() > 0)
        if self.hi_sign is not None and self.hi_sign <= 0:
            return tuple(s.index for s in self.shares if s.hi is not None and s.hi.sign() < 0)
        return ()


def _arcs(mu, *terms):
    return LinearLog(mu, tuple(Arc(k, a, b) for k, a, b in terms))


def _cos(mu, e, s, a, b):
    return LinearLog(mu, (), (CosRatio(e, s, a, b),))


def piece_shares(ps, kinds, mu: Fraction) -> list:
    """The :class:`Share` of every piece of the first half turn
    ``ps[: len(ps) // 2]`` at ``mu`` (docs/realise.md, the N5 table)."""
    n = len(ps)
    mu = Fraction(mu)
    al = Orientation.atan(mu)
    out = []

    def too_long(u, v):
        """alpha + ell >= pi / 2 for ell = measure [u, v): psi would reach pi / 2."""
        return measure_cmp(u, v, al, HALF_PI) >= 0

    def plus_part(u, b):     # psi starts at +alpha (smooth), stays in [alpha, pi/2)
        lo = _arcs(mu, (1, u, b))                                    # just over tan(alpha) ell
        hi = None if too_long(u, b) else _cos(mu, -1, 1, u, b)       # log(cos a / cos(a + ell)), attained
        return lo, hi

    def minus_part(b, v):    # psi ends at -alpha (smooth), stays in (-pi/2, -alpha]
        lo = None if too_long(b, v) else _cos(mu, 1, 1, b, v)        # -log(cos a / cos(a + ell)), attained
        hi = _arcs(mu, (-1, b, v))                                   # just under -tan(alpha) ell
        return lo, hi

    for i in range(n // 2):
        p = ps[i]
        u, v = p.start, p.end
        if p.kind == STEP:
            k = kinds[i]
            if k == INTERIOR:
                l1, h1 = plus_part(u, p.fixed)
                l2, h2 = minus_part(p.fixed, v)
                lo = None if l1 is None or l2 is None else l1 + l2
                hi = None if h1 is None or h2 is None else h1 + h2
            elif k == DECREASING:
                lo, hi = plus_part(u, v)
            else:
                lo, hi = minus_part(u, v)
            out.append(Share(i, lo, hi))
            continue
        smooth_in = kinds[(i - 1) % n] != DECREASING
        smooth_out = kinds[(i + 1) % n] != INCREASING
        # ell versus 2 alpha, exactly
        c2 = measure_cmp(u, v, ZERO, al + al)
        wide = (1, u, v), (-2, ZERO, al)            # ell - 2 alpha
        if smooth_in and smooth_out:                # psi from -alpha to +alpha
            lo, hi = _arcs(mu, (-1, u, v), (2, ZERO, al)), _arcs(mu, *wide)
        elif smooth_out:                            # flush start, psi reaches +alpha at the end
            lo = _arcs(mu, (-1, u, v), (2, ZERO, al)) if c2 >= 0 else _cos(mu, 1, -1, u, v)   # log(cos(a - ell)/cos a)
            hi = _arcs(mu, (1, u, v))
        elif smooth_in:                             # psi starts at -alpha, flush end
            lo = _arcs(mu, (-1, u, v))
            hi = _arcs(mu, *wide) if c2 >= 0 else _cos(mu, -1, -1, u, v)                      # log(cos a / cos(ell - a))
        else:
            lo, hi = _arcs(mu, (-1, u, v)), _arcs(mu, (1, u, v))
        out.append(Share(i, lo, hi))
    return out


def width_balance(ps, kinds, mu: Fraction) -> Balance:
    """N5 at ``mu``, decided exactly (see the module docstring)."""
    mu = Fraction(mu)
    shares = tuple(piece_shares(ps, kinds, mu))
    b = Balance(mu, shares, None, None)
    lo, hi = b.total("lo"), b.total("hi")
    return Balance(mu, shares, None if lo is None else lo.sign(), None if hi is None else hi.sign())
