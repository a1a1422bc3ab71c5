"""Deterministic friction with an uncertain coefficient: every mu of a closed
range ``[LO, HI]`` at once (beyond the paper; its section 3.3 handles an
unknown *outcome*, this module an unknown *mu*; docs/planning.md,
"Uncertain friction").

F(mu) = {theta : |d'|/d < mu} grows with mu.  In both deterministic readings a
start theta on a step of Gamma (fixed point b) ends at a point of the path
from theta to b, and that point moves from b towards theta as mu grows:

* "path": the stop is the first point of G(mu) on the way, G(mu) being F(mu)
  with the ends of its arcs that the part meets first (docs/planning.md
  proves G(mu) <= G(mu') for mu <= mu');
* "literal": the stop is theta when theta is in F(mu), else b; once theta is
  in F it stays in F.

So for every mu in ``[LO, HI]`` the outcome of theta lies in the closed arc
between Gamma_d(HI)(theta) (nearest theta) and Gamma_d(LO)(theta) (nearest
b).  :class:`FrictionRangeMap` is that set-valued map, with the interface of
:class:`~exactgrasp.mechanics.friction_maps.NondeterministicMap`: Gamma_1
(``upper``, the largest outcome) is Gamma_d(LO) where the part turns
counter-clockwise (the *up* part of a step) and Gamma_d(HI) where it turns
clockwise; Gamma_2 (``lower``) the other way round.  A plan guaranteed
against it orients the part for every mu in the range: a sound
over-approximation, not an exact one.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from fractions import Fraction

from ..errors import ExactGraspError
from ..numbers import Interval, Orientation
from .friction import FrictionalSet
from .friction_maps import (IDENTITY_RULE, DETERMINISTIC_READINGS, PI_ORIENTATION, ZERO_ORIENTATION, FIndex, assemble,
                            f_arcs_in, key_from, closed_intersection, rule_gamma, rule_path, gamma_segments,
                            union_sorted, walk_rule,
                            deterministic_map)
from .steps import RAMP, StepRampFunction

__all__ = ["MuRange", "MuRangeError", "FrictionRangeMap", "range_extremes"]


class MuRangeError(ExactGraspError):
    """A friction range that is not ``LO..HI`` with exact rationals 0 <= LO <= HI."""


_NUM = r"\d+(?:\.\d+)?(?:[eE][+-]?\d{1,4})?(?:/\d+)?"


@dataclass(frozen=True)
class MuRange:
    """The closed range ``[lo, hi]`` of friction coefficients (exact
    rationals, 0 <= lo <= hi).  ``str`` is ``"LO..HI"`` with each end in its
    canonical form (``1/4``, ``0``).

    >>> MuRange.parse("0.2..1/4")
    MuRange(lo=Fraction(1, 5), hi=Fraction(1, 4))
    >>> str(MuRange.parse("1/5 .. 0.25")), MuRange.parse("1/5..1/4").contains(Fraction(9, 40))
    ('1/5..1/4', True)
    """

    lo: Fraction
    hi: Fraction

    def __post_init__(self):
        lo, hi = Fraction(self.lo), Fraction(self.hi)
        if lo < 0:
            raise MuRangeError(f"friction range {lo}..{hi}: mu must be >= 0")
        if hi < lo:
            raise MuRangeError(f"friction range {lo}..{hi}: the lower end is above the upper end")
        object.__setattr__(self, "lo", lo)
        object.__setattr__(self, "hi", hi)

    @classmethod
    def parse(cls, text: str) -> "MuRange":
        """``"LO..HI"``: two exact non-negative rationals (``1/4``, ``0.25``,
        ``1e-3``), read by a whitelist (never evaluated)."""
        t = str(text).strip()
        m = re.fullmatch(rf"\s*({_NUM})\s*\.\.\s*({_NUM})\s*", t)
        if m is None:
            if re.fullmatch(r".*-\s*\d.*", t) and ".." in t:
                raise MuRangeError(f"friction range {text!r}: mu must be >= 0")
            raise MuRangeError(f"friction range {text!r}: give LO..HI with exact rationals 0 <= LO <= HI, "
                               f"such as 1/5..1/4 or 0.2..0.25")
        try:
            lo, hi = (Fraction(g) for g in m.groups())
        except ZeroDivisionError:
            raise MuRangeError(f"friction range {text!r}: division by zero") from None
        return cls(lo, hi)

    @classmethod
    def of(cls, value) -> "MuRange":
        """A MuRange from a MuRange, a ``"LO..HI"`` string or a pair (lo, hi)."""
        if isinstance(value, MuRange):
            return value
        if isinstance(value, str):
            return cls.parse(value)
        try:
            lo, hi = value
        except (TypeError, ValueError):
            raise MuRangeError(f"friction range {value!r}: give (LO, HI) or 'LO..HI'") from None
        for v in (lo, hi):
            if isinstance(v, float) or isinstance(v, bool) or not isinstance(v, (int, Fraction, str)):
                raise MuRangeError(f"friction range {value!r}: the ends must be exact (int, Fraction or a "
                                   f"string such as '1/4'), not {type(v).__name__}")
        try:
            return cls(Fraction(lo), Fraction(hi))
        except (ValueError, ZeroDivisionError):
            raise MuRangeError(f"friction range {value!r}: the ends must be exact rationals") from None

    def contains(self, mu) -> bool:
        return self.lo <= Fraction(mu) <= self.hi

    def __str__(self):
        return f"{self.lo}..{self.hi}"

    def strings(self):
        """[LO, HI] as exact strings (the JSON ``mu_range``)."""
        return [str(self.lo), str(self.hi)]


def _build_split(gamma: StepRampFunction, F_up: FrictionalSet, F_down: FrictionalSet, rule):
    """The deterministic map of one reading (``rule``) built with F_up on the
    up parts of the steps and F_down on the down parts (ramps: identity)."""
    idx = {}

    def index(F):
        if F.full or len(F.intervals) < 8:
            return None
        if id(F) not in idx:
            idx[id(F)] = FIndex(F)
        return idx[id(F)]

    pieces = []
    for kind, s, e, b, full in gamma_segments(gamma):
        if kind == "ramp":
            if full:
                return gamma
            pieces.append((s, e, IDENTITY_RULE))
            continue
        F = F_up if kind == "up" else F_down
        arcs = f_arcs_in(F, s, e, index(F))
        pieces += walk_rule(kind, s, e, b, arcs, rule)
    return assemble(pieces)


def range_extremes(gamma: StepRampFunction, F_lo: FrictionalSet, F_hi: FrictionalSet, reading: str = "path"):
    """(Gamma_1, Gamma_2): the largest and the least outcome over the range
    (module docstring), as step-ramp functions."""
    if reading not in DETERMINISTIC_READINGS:
        raise ValueError(f"reading must be one of {', '.join(DETERMINISTIC_READINGS)}, not {reading!r}")
    rule = rule_path if reading == "path" else rule_gamma
    return _build_split(gamma, F_lo, F_hi, rule), _build_split(gamma, F_hi, F_lo, rule)


class FrictionRangeMap:
    """The set-valued map of a deterministic reading over a friction range
    (module docstring): the outcomes of a start theta are the closed arc
    ``[Gamma_2(theta), Gamma_1(theta)]``.  ``deterministic_at(F)`` gives the
    ordinary Gamma_d at one mu (F = F(mu))."""

    def __init__(self, gamma: StepRampFunction, F_lo: FrictionalSet, F_hi: FrictionalSet, mu_range: MuRange,
                 reading: str = "path"):
        self.gamma, self.F_lo, self.F_hi = gamma, F_lo, F_hi
        self.mu_range = MuRange.of(mu_range)
        self.reading = reading
        self.upper, self.lower = range_extremes(gamma, F_lo, F_hi, reading)
        self._g_lo = self._g_hi = None
        # the frictional set whose ends are breakpoints (the larger one; see breakpoints())
        self.F = F_hi

    def deterministic_at(self, F: FrictionalSet) -> StepRampFunction:
        return deterministic_map(self.gamma, F, self.reading)

    @property
    def gamma_lo(self) -> StepRampFunction:
        """Gamma_d at mu = LO."""
        if self._g_lo is None:
            self._g_lo = self.deterministic_at(self.F_lo)
        return self._g_lo

    @property
    def gamma_hi(self) -> StepRampFunction:
        """Gamma_d at mu = HI."""
        if self._g_hi is None:
            self._g_hi = self.gamma_lo if self.F_hi is self.F_lo else self.deterministic_at(self.F_hi)
        return self._g_hi

    def breakpoints(self):
        """Where the outcome set of a single start, or the step of
        Gamma_d(HI) holding it, can change: the ends of the arcs of F(LO) and
        of F(HI) and the piece starts of Gamma_d(HI) (the pieces of Gamma_1
        and Gamma_2 are the planner's other breakpoints)."""
        out = []
        for F in (self.F_lo, self.F_hi):
            if not F.full:
                for a, b in F.intervals:
                    out += [a, b]
        out += [p.start for p in self.gamma_hi.pieces if not p.full]
        return out

    def outcomes(self, theta: Orientation):
        """The outcomes of a start, as closed arcs counter-clockwise from
        Gamma_2(theta) (a point is ``(x, x)``).

        * "literal": exactly the two points Gamma_d(LO)(theta) and
          Gamma_d(HI)(theta) (the start stays, or goes to Gamma(theta));
        * "path": the arc ``[Gamma_2(theta), Gamma_1(theta)]`` cut down to
          the closure of F(HI) and its two ends (a stop is always a point of
          closure(F(mu)) or Gamma(theta), and Gamma(theta) is an end when it
          can be reached)."""
        lo, hi = self.lower(theta), self.upper(theta)
        return self._cut(lo, hi, [(lo, lo), (hi, hi)])

    def _cut(self, lo, hi, ends):
        """The arc [lo, hi] as the reading allows it: "literal" only ``ends``,
        "path" the arc meeting the closure of F(HI) plus ``ends``."""
        if lo == hi:
            return [(lo, lo)]
        if self.reading == "literal":
            return union_sorted(list(ends), lo)
        F = self.F_hi
        if F.full:
            return [(lo, hi)]
        arcs = list(ends)
        for fa, fb in F.intervals:
            arcs += closed_intersection(fa, fb, lo, hi)
        return union_sorted(arcs, lo)

    def outcomes_of_interval(self, interval: Interval):
        """Closure of the union of the outcomes of the starts in
        ``[start, end)``, as closed arcs in counter-clockwise order from the
        start: cut at every piece start of Gamma_1 and Gamma_2; between two
        cuts each is one step (a constant) or one ramp (the identity), so the
        outcome arcs [Gamma_2, Gamma_1] of the open sub-interval (x, y) sweep
        the arc from (Gamma_2's value or x) to (Gamma_1's value or y), which
        is then cut down as in :meth:`outcomes`."""
        if interval.full:
            half = PI_ORIENTATION
            return union_sorted(self.outcomes_of_interval(Interval(ZERO_ORIENTATION, half))
                                 + self.outcomes_of_interval(Interval(half, ZERO_ORIENTATION)), ZERO_ORIENTATION)
        s, e = interval.start, interval.end
        cuts = [s]
        for g in (self.upper, self.lower):
            for p in g.pieces:
                if not p.full and interval.contains(p.start) and not any(p.start == c for c in cuts):
                    cuts.append(p.start)
        key = key_from(s)
        cuts.sort(key=key)
        arcs = []
        for i, x in enumerate(cuts):
            y = cuts[i + 1] if i + 1 < len(cuts) else e
            arcs += self.outcomes(x)
            p1, p2 = self.upper.piece_at(x), self.lower.piece_at(x)
            lo = x if p2.kind == RAMP else p2.fixed
            hi = y if p1.kind == RAMP else p1.fixed
            if self.reading == "literal":
                # each start stays (a ramp of Gamma_2 or Gamma_1: the open arc itself) or goes to a fixed point
                parts = [(lo, lo) if p2.kind != RAMP else (x, y), (hi, hi) if p1.kind != RAMP else (x, y)]
                arcs += parts
            else:
                arcs += self._cut(lo, hi, [(lo, lo), (hi, hi)])
        return union_sorted(arcs, s)

    def to_json(self):
        return {"mu_range": self.mu_range.strings(), "upper": self.upper.to_json(), "lower": self.lower.to_json()}
