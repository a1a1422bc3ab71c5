"""Grasp maps under Coulomb friction (paper sections 1.3, 2 (Theorem 1), 3.3).

Every reading of docs/conventions.md is built from the zero-friction grasp
function Gamma and the frictional set F by walking each step of Gamma along
the path the part actually rotates on: on the *up* part ``[a, b)`` of a step
with fixed point b the orientation increases towards b, on the *down* part
``(b, c)`` it decreases towards b.  Ramps of Gamma do not move.

* deterministic, ``"path"`` (default): the part wedges where its rotation
  first meets F: at theta itself on F, else at the first boundary point of F
  on the way, else at Gamma(theta).
* deterministic, ``"literal"``: the paper's formula, Gamma_d = id on F and
  Gamma off F (proof of Theorem 1).
* non-deterministic, ``"interval"`` (the paper's words): a start in F ends
  anywhere in the closed arc between theta and Gamma(theta); off F at
  Gamma(theta).
* non-deterministic, ``"wedge"`` (default): from every start the part may
  stop at any point of the closure of F on its way, or at Gamma(theta).

The single-valued Gamma_1 = max and Gamma_2 = min of the outcome set (paper,
Figure 12) are step-ramp functions; pieces are left-closed and right-open,
so at an isolated boundary point the value is that of the piece holding it.
"""
from __future__ import annotations

from ..numbers import Orientation, Interval
from ..numbers.orientation import ccw_between, ccw_sort_key, display_measure_degrees
from .steps import Piece, StepRampFunction, STEP, RAMP
from .friction import FrictionalSet, intersect_arcs

__all__ = ["deterministic_map", "NondeterministicMap", "DETERMINISTIC_READINGS",
           "NONDETERMINISTIC_READINGS"]

DETERMINISTIC_READINGS = ("path", "literal")
NONDETERMINISTIC_READINGS = ("wedge", "interval")

IDENTITY_RULE = "id"
ZERO_ORIENTATION = Orientation(1, 0)
PI_ORIENTATION = Orientation(-1, 0)


def f_arcs_in(F: FrictionalSet, s: Orientation, e: Orientation, index=None):
    """F intersected with [s, e) as sorted open arcs (a, b) (a may equal s).

    With ``index`` (an :class:`FIndex` of F) only the arcs of F that may
    meet [s, e) are intersected (exactly); the others are excluded by their
    correctly rounded degree spans, which is what keeps a whole map linear
    in the number of pieces and arcs instead of their product."""
    if F.full:
        return [(s, e)]
    out = []
    for lo, hi in (F.intervals if index is None else index.candidates(s, e)):
        out += intersect_arcs(lo, hi, s, e)
    out.sort(key=lambda ab: key_from(s)(ab[0]))
    return out


class FIndex:
    """The arcs of F sorted on the unwrapped degree line (each also shifted
    by -360 and +360), for finding the arcs that may meet an interval.

    A certified filter: ``Orientation.degrees`` is the exact angle rounded to
    the nearest double (error below 1e-13 degrees), so an arc whose span
    misses the interval's span by more than ``_SLACK`` degrees certainly
    misses the interval; every arc kept is intersected exactly."""

    _SLACK = 1e-9

    def __init__(self, F: FrictionalSet):
        import bisect

        self._bisect = bisect
        items = []
        for lo, hi in F.intervals:
            a = lo.degrees()
            m = 360.0 if lo == hi else self._measure(lo, hi)
            for shift in (-360.0, 0.0, 360.0):
                items.append((a + shift, a + m + shift, lo, hi))
        items.sort(key=lambda it: it[0])
        self.starts = [it[0] for it in items]
        # F's arcs are disjoint, so sorted by start they are sorted by end
        self.ends = [it[1] for it in items]
        self.arcs = [(it[2], it[3]) for it in items]

    @staticmethod
    def _measure(a, b):
        """The measure of [a, b) in degrees from the two correctly rounded
        ends (within 1e-12 of the exact one); when the ends round alike the
        arc is a hair long or short of a full turn: ask the slow measure."""
        m = (b.degrees() - a.degrees()) % 360.0
        return m if m != 0.0 else display_measure_degrees(a, b)

    def candidates(self, s: Orientation, e: Orientation):
        a = s.degrees()
        b = a + (360.0 if s == e else self._measure(s, e))
        i = self._bisect.bisect_left(self.ends, a - self._SLACK)
        j = self._bisect.bisect_right(self.starts, b + self._SLACK)
        seen, out = set(), []
        for k in range(i, j):
            key = id(self.arcs[k][0])
            if key not in seen:  # the same arc through two shifted copies
                seen.add(key)
                out.append(self.arcs[k])
        return out


def key_from(base):
    return ccw_sort_key(base)


def gamma_segments(gamma: StepRampFunction):
    """Yield (kind, s, e, b): kind "up" (increasing to b), "down" (decreasing
    to b) or "ramp"; each a left-closed right-open arc [s, e)."""
    for p in gamma.pieces:
        if p.kind == RAMP:
            yield ("ramp", p.start, p.end, None, p.full)
            continue
        b = p.fixed
        if not b == p.start:
            yield ("up", p.start, b, b, False)
        if not b == p.end:
            yield ("down", b, p.end, b, False)


def walk_rule(kind, s, e, b, arcs, rule):
    """Pieces (start, end, value) for one segment; value is an Orientation or
    IDENTITY_RULE.  ``rule(kind, gap_start, gap_end, prev_f_end, next_f_start)`` gives the
    value of a non-frictional gap."""
    out = []
    cur = s
    prev_end = None
    for (fa, fb) in arcs:
        if not fa == cur:
            out.append((cur, fa, rule(kind, cur, fa, prev_end, fa, b)))
        out.append((fa, fb, IDENTITY_RULE))
        cur, prev_end = fb, fb
    if not cur == e:
        out.append((cur, e, rule(kind, cur, e, prev_end, None, b)))
    return out


def rule_path(kind, g0, g1, prev_f_end, next_f_start, b):
    if kind == "up":
        return next_f_start if next_f_start is not None else b
    return prev_f_end if prev_f_end is not None else b


def rule_gamma(kind, g0, g1, prev_f_end, next_f_start, b):
    return b


def _build(gamma: StepRampFunction, F: FrictionalSet, choose):
    """Assemble a step-ramp function; ``choose(kind)`` returns the gap rule
    and whether F is an identity ramp on that kind of segment."""
    pieces = []
    index = None if F.full or len(F.intervals) < 8 else FIndex(F)
    for kind, s, e, b, full in gamma_segments(gamma):
        if kind == "ramp":
            if full:
                return gamma
            pieces.append((s, e, IDENTITY_RULE))
            continue
        rule, f_is_id = choose(kind)
        arcs = f_arcs_in(F, s, e, index) if f_is_id else []
        pieces += walk_rule(kind, s, e, b, arcs, rule)
    return assemble(pieces)


def assemble(pieces):
    merged = []
    for s, e, v in pieces:
        if s == e:
            continue
        if merged and _same(merged[-1][2], v) and merged[-1][1] == s:
            merged[-1] = (merged[-1][0], e, v)
        else:
            merged.append((s, e, v))
    if len(merged) > 1 and _same(merged[0][2], merged[-1][2]):
        last = merged.pop()
        merged[0] = (last[0], merged[0][1], last[2])
    if len(merged) == 1:
        s, e, v = merged[0]
        if v is IDENTITY_RULE:
            zero = Orientation(1, 0)
            return StepRampFunction([Piece(RAMP, zero, zero, None, full=True)])
    out = [Piece(RAMP, s, e) if v is IDENTITY_RULE else Piece(STEP, s, e, v) for s, e, v in merged]
    # F and Gamma commute with the half turn (the jaws swap), so does the map
    return StepRampFunction(out, pi_periodic=True)


def _same(u, v):
    if u is IDENTITY_RULE or v is IDENTITY_RULE:
        return u is v
    return u == v


def deterministic_map(gamma: StepRampFunction, F: FrictionalSet, reading: str = "path") -> StepRampFunction:
    """Gamma_d under deterministic friction, in the "path" or "literal" reading."""
    if reading not in DETERMINISTIC_READINGS:
        raise ValueError(f"reading must be one of {', '.join(DETERMINISTIC_READINGS)}, not {reading!r}")
    rule = rule_path if reading == "path" else rule_gamma
    return _build(gamma, F, lambda kind: (rule, True))


class NondeterministicMap:
    """Gamma_n: the set-valued grasp map under non-deterministic friction."""

    def __init__(self, gamma: StepRampFunction, F: FrictionalSet, reading: str = "wedge"):
        if reading not in NONDETERMINISTIC_READINGS:
            raise ValueError(f"reading must be one of {', '.join(NONDETERMINISTIC_READINGS)}, not {reading!r}")
        self.gamma, self.F, self.reading = gamma, F, reading
        self._upper = self._lower = None

    @property
    def upper(self) -> StepRampFunction:
        """Gamma_1 = max of the outcomes (paper, Figure 12)."""
        if self._upper is None:
            self._upper = self._single(maximum=True)
        return self._upper

    @property
    def lower(self) -> StepRampFunction:
        """Gamma_2 = min of the outcomes."""
        if self._lower is None:
            self._lower = self._single(maximum=False)
        return self._lower

    def _single(self, maximum: bool):
        if self.reading == "interval":
            # on F the outcomes are the whole arc [theta, Gamma(theta)]: the max
            # on an up segment is Gamma, on a down segment theta (and the other
            # way round for the min); off F only Gamma(theta)
            def choose(kind):
                moving_to_max = (kind == "up") == maximum
                return rule_gamma, not moving_to_max
        else:
            # wedge: outcomes are closure(F) on the way plus Gamma(theta): the
            # far end is Gamma(theta), the near end is the first wedge point
            def choose(kind):
                moving_to_max = (kind == "up") == maximum
                return (rule_gamma, False) if moving_to_max else (rule_path, True)
        return _build(self.gamma, self.F, choose)

    def breakpoints(self):
        """Where the outcome set of a single start can change besides the
        pieces of Gamma_1 and Gamma_2: the ends of the arcs of F."""
        return [] if self.F.full else [x for a, b in self.F.intervals for x in (a, b)]

    def outcomes(self, theta: Orientation):
        """The outcome set of a start theta: a list of closed arcs (lo, hi),
        counter-clockwise from lo to hi (a point is (x, x))."""
        g = self.gamma
        p = g.piece_at(theta)
        if p.kind == RAMP:
            return [(theta, theta)]
        b = p.fixed
        if theta == b:
            return [(b, b)]
        up = ccw_between(p.start, theta, b) if not b == p.start else False
        lo, hi = (theta, b) if up else (b, theta)
        if self.reading == "interval":
            if self.F.contains(theta):
                return [(lo, hi)]
            return [(b, b)]
        # wedge: closure(F) on the closed path plus b
        out = []
        if self.F.full:
            return [(lo, hi)]
        for fa, fb in self.F.intervals:
            for a, c in closed_intersection(fa, fb, lo, hi):
                out.append((a, c))
        out.append((b, b))
        return union_sorted(out, lo)

    def outcomes_of_interval(self, interval: Interval):
        """Closure of the union of the outcome sets of all starts in the
        interval ``[start, end)``: a list of closed arcs (lo, hi) (a point is
        (x, x)), in counter-clockwise order from the interval's start.  The
        paper's image of an interval is the smallest arc containing them."""
        if interval.full:
            half = PI_ORIENTATION
            return union_sorted(self.outcomes_of_interval(Interval(ZERO_ORIENTATION, half))
                                 + self.outcomes_of_interval(Interval(half, ZERO_ORIENTATION)), ZERO_ORIENTATION)
        s, e = interval.start, interval.end
        F = self.F
        cuts = {s}
        for p in self.gamma.pieces:
            for x in (p.start, p.fixed):
                if x is not None and interval.contains(x):
                    cuts.add(x)
        if not F.full:
            for fa, fb in F.intervals:
                for x in (fa, fb):
                    if interval.contains(x):
                        cuts.add(x)
        key = key_from(s)
        pts = sorted(cuts, key=key)
        arcs = []
        for i, x in enumerate(pts):
            y = pts[i + 1] if i + 1 < len(pts) else e
            arcs += self.outcomes(x)                 # the breakpoint itself
            arcs += self._open_outcomes(x, y)         # the open sub-interval (x, y)
        return union_sorted(arcs, s)

    def _open_outcomes(self, x, y):
        """Closure of the outcomes of the starts in the open arc (x, y), on
        which neither Gamma's structure nor membership in F changes."""
        p = self.gamma.piece_at(x)
        if p.kind == RAMP:
            return [(x, y)]
        b = p.fixed
        in_f = self.F.full or self.F.contains(x) or any(fa == x for fa, _ in self.F.intervals)
        up = not b == p.start and ccw_between(p.start, x, b)
        lo, hi = (x, b) if up else (b, y)
        if self.reading == "interval":
            return [(lo, hi)] if in_f else [(b, b)]
        if self.F.full:
            return [(lo, hi)]
        out = [(b, b)]
        for fa, fb in self.F.intervals:
            out += closed_intersection(fa, fb, lo, hi)
        return out

    def to_json(self):
        return {"frictional": self.F.to_json()["intervals"], "upper": self.upper.to_json(),
                "lower": self.lower.to_json()}


def closed_intersection(fa, fb, lo, hi):
    """closure((fa, fb)) intersected with the closed arc [lo, hi]."""
    res = []
    if lo == hi:
        if ccw_between(fa, lo, fb) or lo == fb:
            res.append((lo, lo))
        return res
    for a, c in intersect_arcs(fa, fb, lo, hi):
        res.append((a, c))
    if fb == lo:
        res.append((lo, lo))
    if ccw_between(fa, hi, fb) or hi == fb or hi == fa:
        if not any(c == hi for _, c in res):
            res.append((hi, hi) if not ccw_between(fa, hi, fb) or hi == fa else (hi, hi))
    return res


def union_sorted(arcs, base):
    """Union of closed arcs, as disjoint arcs in counter-clockwise order from
    base (an arc reaching round to the first one is joined with it)."""
    key = key_from(base)
    arcs = sorted(arcs, key=lambda ac: key(ac[0]))
    out = []
    for a, c in arcs:
        if out and (out[-1][1] == a or _inside(out[-1], a, base)):
            if not _inside(out[-1], c, base):
                out[-1] = (out[-1][0], c)
        else:
            out.append((a, c))
    if len(out) > 1 and _inside(out[-1], out[0][0], base):
        last = out.pop()
        first = out.pop(0)
        end = first[1] if not _inside(last, first[1], base) else last[1]
        out.insert(0, (last[0], end))
    return out


def _inside(arc, x, base):
    a, c = arc
    return x == a or x == c or (not a == c and ccw_between(a, x, c))
