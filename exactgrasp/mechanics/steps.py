"""The step-ramp function value type (paper, section 1.1).

A :class:`StepRampFunction` partitions S^1 into finitely many left-closed,
right-open pieces: *steps* ``[a, c)`` on which Gamma is the constant fixed
point ``b``, and *ramps* ``[u, v)`` on which Gamma is the identity.  Pieces are
kept in counter-clockwise order, contiguous, covering one full turn
(docs/conventions.md, "Frames and angles").  Equality is exact, piece by
piece.
"""
from __future__ import annotations


from ..numbers import Orientation, Interval, ZERO, PI
from ..numbers.orientation import ccw_between, display_end_degrees, display_measure_degrees, maybe_multiple_of_2pi

__all__ = ["Piece", "StepRampFunction", "STEP", "RAMP"]

STEP, RAMP = "step", "ramp"


class Piece:
    """One step or ramp ``[start, end)``; ``fixed`` is the step's fixed point
    (None for a ramp).  ``full`` marks a single piece covering all of S^1.
    Immutable by convention (``__slots__``, no setters are used)."""

    __slots__ = ("kind", "start", "end", "fixed", "full")

    def __init__(self, kind, start, end, fixed=None, full=False):
        if kind not in (STEP, RAMP):
            raise ValueError(f"kind must be 'step' or 'ramp', not {kind!r}")
        if (kind == STEP) != (fixed is not None):
            raise ValueError("a step has a fixed point and a ramp has none")
        self.kind, self.start, self.end, self.fixed, self.full = kind, start, end, fixed, full

    @classmethod
    def _fast(cls, kind, start, end, fixed=None):
        """Unchecked constructor for internal use on the hot path."""
        p = cls.__new__(cls)
        p.kind, p.start, p.end, p.fixed, p.full = kind, start, end, fixed, False
        return p

    def __repr__(self):
        return f"Piece({self.kind}, {self.start!r}, {self.end!r}, {self.fixed!r})"

    @property
    def interval(self) -> Interval:
        return Interval(self.start, self.end, full=self.full)

    def contains(self, theta: Orientation) -> bool:
        return self.full or ccw_between(self.start, theta, self.end)

    def __eq__(self, other):
        return (isinstance(other, Piece) and self.kind == other.kind and self.full == other.full
                and self.start == other.start and self.end == other.end and self.fixed == other.fixed)

    def __hash__(self):
        return hash((self.kind, self.start, self.end))

    def measure_degrees(self) -> float:
        """The measure in degrees (a float, for display)."""
        if self.full:
            return 360.0
        return display_measure_degrees(self.start, self.end)


class StepRampFunction:
    """An exact step-ramp function S^1 -> S^1.

    Parameters
    ----------
    pieces : sequence of Piece
        Contiguous counter-clockwise pieces covering one full turn.  They are
        re-ordered so that the first piece has the smallest start in [0, 2 pi).
    pi_periodic : bool
        The caller knows that the function commutes with the half turn
        (Gamma(theta + pi) = Gamma(theta) + pi, as every grasp map of a part
        does: swapping the jaws changes nothing).  The period is then sought
        among the divisors of pi only, and pi itself needs no exact proof
        (a ball check still guards against misuse).

    Raises
    ------
    ValueError
        If the pieces are not contiguous or do not cover the circle once.
    """

    __slots__ = ("pieces", "_period", "_pi_periodic")

    @classmethod
    def _trusted(cls, pieces, pi_periodic=False):
        """Internal constructor for pieces already known to be contiguous and
        to cover the circle once; only rotates them to the canonical start.
        ``pi_periodic``: as in the constructor."""
        pieces = list(pieces)
        # the starts increase cyclically, with one descent: at the smallest
        # start.  Look at the two usual places first.
        n = len(pieces)
        if n < 2 or pieces[0].start < pieces[-1].start:
            k = 0
        elif pieces[1].start < pieces[0].start:
            k = 1
        else:
            k = 0
            for i in range(1, n):
                if pieces[i].start < pieces[k].start:
                    k = i
        self = cls.__new__(cls)
        self.pieces = tuple(pieces[k:] + pieces[:k])
        self._period = None
        self._pi_periodic = pi_periodic
        return self

    def __init__(self, pieces, pi_periodic=False):
        pieces = list(pieces)
        if not pieces:
            raise ValueError("a step-ramp function needs at least one piece")
        if len(pieces) == 1:
            if not pieces[0].full:
                raise ValueError("a single piece must cover the full circle")
        else:
            for a, b in zip(pieces, pieces[1:] + pieces[:1]):
                if a.full or not a.end == b.start:
                    raise ValueError("pieces are not contiguous")
            k = min(range(len(pieces)), key=lambda i: pieces[i].start)
            pieces = pieces[k:] + pieces[:k]
            # one turn exactly: starts strictly increasing after rotation
            for a, b in zip(pieces, pieces[1:]):
                if not a.start < b.start:
                    raise ValueError("pieces do not cover the circle exactly once")
        self.pieces = tuple(pieces)
        self._period = None
        self._pi_periodic = pi_periodic

    # ------------------------------------------------------------ queries
    def piece_at(self, theta: Orientation) -> Piece:
        """The piece containing theta (binary search on the sorted starts)."""
        ps = self.pieces
        if len(ps) == 1:
            return ps[0]
        lo, hi = 0, len(ps)  # find last piece with start <= theta
        while hi - lo > 1:
            mid = (lo + hi) // 2
            if ps[mid].start < theta or ps[mid].start == theta:
                lo = mid
            else:
                hi = mid
        if lo == 0 and theta < ps[0].start:
            return ps[-1]
        return ps[lo]

    def __call__(self, theta: Orientation) -> Orientation:
        p = self.piece_at(theta)
        return theta if p.kind == RAMP else p.fixed

    def steps(self):
        return [p for p in self.pieces if p.kind == STEP]

    def ramps(self):
        return [p for p in self.pieces if p.kind == RAMP]

    def fixed_points(self):
        return [p.fixed for p in self.pieces if p.kind == STEP]

    def image(self, interval: Interval) -> Interval | None:
        """The image of ``[start, end)`` under Gamma: the smallest closed arc
        containing Gamma of every point (paper, section 3: the convex hull of
        the image set).  Returned as an Interval [lo, hi) whose closure is the
        image; ``None`` when the image is a single point (returned as
        ``Interval`` is impossible then) -- use :meth:`image_endpoints`."""
        lo, hi = self.image_endpoints(interval)
        if lo == hi:
            return None
        return Interval(lo, hi)

    def image_endpoints(self, interval: Interval):
        """(Gamma(start), sup of Gamma on the interval) for a monotone Gamma."""
        if interval.full:
            raise ValueError("the image of the full circle is the full circle")
        lo = self(interval.start)
        # the supremum: Gamma is non-decreasing, so look at the piece holding
        # the end from the left
        p = self._piece_left_of(interval.end)
        hi = interval.end if p.kind == RAMP else p.fixed
        return lo, hi

    def _piece_left_of(self, theta: Orientation) -> Piece:
        p = self.piece_at(theta)
        if not p.full and p.start == theta:
            i = self.pieces.index(p)
            return self.pieces[i - 1]
        return p

    def period(self):
        """(shift, count): the smallest rotation T = 2 pi * shift / count with
        Gamma(theta + T) = Gamma(theta) + T, as an exact Orientation ``T`` and
        its value in degrees.  A single full ramp (a disk) returns (None, 0.0):
        every rotation is a symmetry."""
        if self._period is None:
            self._period = self._compute_period()
        return self._period

    def _compute_period(self):
        """The smallest symmetry shift, decided by comparisons only.

        A shift by s pieces is a symmetry when every piece moved by
        ``delta = start[s] - start[0]`` is the piece s further on.  Each
        condition ``start[i+s] - start[i] == start[s] - start[0]`` is first
        tested on angle balls (a certified filter: a ball that excludes every
        multiple of 2 pi refutes it); only a shift that survives the filter
        is confirmed exactly, as an equality of angle *sums*
        (``start[i+s] + start[0] == start[s] + start[i]``), so differences
        of algebraic angles are never built for rejected candidates.  A
        function built with ``pi_periodic=True`` (every grasp map: d(theta +
        pi) = d(theta), paper section 1.1) has a period dividing pi: only
        divisors of n/2 are tried, and the half-turn itself needs no proof."""
        ps = self.pieces
        n = len(ps)
        if n == 1:
            return None, 0.0
        half = None
        if self._pi_periodic and n % 2 == 0 and self._shift_plausible(n // 2):
            half = n // 2
        for s in range(1, n + 1):
            if n % s:
                continue
            if s == n:
                return ZERO, 360.0
            if half is not None and half % s:
                continue
            if s == half:
                return PI, 180.0
            if self._shift_plausible(s) and self._shift_exact(s):
                return ps[s].start - ps[0].start, 360.0 * s / n
        raise AssertionError("unreachable")  # pragma: no cover

    def _points(self, i):
        p = self.pieces[i]
        return (p.start, p.end) if p.fixed is None else (p.start, p.end, p.fixed)

    def _shift_plausible(self, s) -> bool:
        """The shift by s pieces survives the ball filter (64 bits)."""
        ps = self.pieces
        n = len(ps)
        if any(ps[i].kind != ps[(i + s) % n].kind for i in range(n)):
            return False
        base = ps[s].start.angle_ball() - ps[0].start.angle_ball()
        for i in range(n):
            for a, b in zip(self._points(i), self._points((i + s) % n)):
                if not maybe_multiple_of_2pi(b.angle_ball() - a.angle_ball() - base):
                    return False
        return True

    def _shift_exact(self, s) -> bool:
        """Exact confirmation of a plausible shift: b - a == c - d as the
        equality of the angle sums b + d and c + a."""
        ps = self.pieces
        n = len(ps)
        c, d = ps[s].start, ps[0].start
        for i in range(n):
            for a, b in zip(self._points(i), self._points((i + s) % n)):
                if (a is d and b is c):
                    continue
                if not (b + d) == (c + a):
                    return False
        return True

    def period_degrees(self) -> float:
        return self.period()[1]

    # ----------------------------------------------------------- equality
    def __eq__(self, other):
        if not isinstance(other, StepRampFunction):
            return NotImplemented
        return len(self.pieces) == len(other.pieces) and all(a == b for a, b in zip(self.pieces, other.pieces))

    def __hash__(self):
        return hash(len(self.pieces))

    def __len__(self):
        return len(self.pieces)

    def __repr__(self):
        body = ", ".join(
            f"{p.kind}[{p.start.degrees():.3f},{p.start.degrees() + p.measure_degrees():.3f})"
            + (f"->{p.fixed.degrees():.3f}" if p.fixed is not None else "")
            for p in self.pieces)
        return f"StepRampFunction({body})"

    # ------------------------------------------------------------- output
    def to_json(self) -> dict:
        """The fields of docs/conventions.md: "period_deg" and "pieces"."""
        out = []
        for p in self.pieces:
            s = p.start.degrees()
            out.append({
                "kind": p.kind,
                "start_deg": s,
                "end_deg": display_end_degrees(p.start, p.end, p.full),
                "fixed_deg": None if p.fixed is None else p.fixed.degrees(),
                "start": str(p.start),
                "end": str(p.end),
                "fixed": None if p.fixed is None else str(p.fixed),
            })
        return {"period_deg": self.period_degrees(), "pieces": out}
