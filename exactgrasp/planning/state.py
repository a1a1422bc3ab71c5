"""Exact states of a sensorless plan: the sets of orientations a part may be in
(paper, section 3.2; the plan semantics of docs/planning.md).

A :class:`State` is a subset of S^1 in the *world* frame, kept exactly as
finitely many *point masses* (orientations a positive measure of starts has
been collapsed onto) and *open arcs* (a spread of starts, e.g. what a ramp
leaves in place).  Sets are equal up to measure zero: an arc's own end points
carry no mass, so a point is kept only where it is not inside an open arc.
Every state a plan meets is invariant under the period T of the map (a map
commutes with the rotation by T), so it is stored over the whole circle.

Squeezing with gripper angle ``phi`` takes world orientation psi to
``phi + Gamma(psi - phi)`` (docs/planning.md); :func:`image` applies it to a
whole state with left-closed, right-open pieces, exactly (comparisons of
orientations; sums and differences of direction vectors only).
"""
from __future__ import annotations

from ..mechanics.steps import RAMP, StepRampFunction
from ..numbers import Orientation
from ..numbers.orientation import ccw_between, kept_sum

__all__ = ["State", "FULL", "image", "image_full"]

_ZERO = Orientation(1, 0)


def _strictly_inside(a, x, b):
    """x in the open ccw arc (a, b) (a == b: the circle minus a)."""
    return not x == a and ccw_between(a, x, b)


class State:
    """A set of orientations: ``points`` (tuple of Orientation) and ``arcs``
    (tuple of open arcs ``(a, b)``, counter-clockwise), or the full circle.

    Build with :meth:`make`, which normalises: arcs that overlap or touch are
    joined, points inside an arc are dropped, everything is sorted
    counter-clockwise from 0.

    >>> s = State.make([Orientation(1, 1)], [(Orientation(1, 0), Orientation(0, 1))])
    >>> s.points, len(s.arcs)        # the point at 45 deg lies inside the arc
    ((), 1)
    """

    __slots__ = ("points", "arcs", "full", "_key")

    def __init__(self, points=(), arcs=(), full=False):
        self.points, self.arcs, self.full = tuple(points), tuple(arcs), full
        self._key = None

    @classmethod
    def make(cls, points, arcs) -> "State":
        arcs = _join_arcs(list(arcs))
        if arcs == "full":
            return FULL
        if arcs:
            points = [p for p in points if not any(_strictly_inside(a, p, b) for a, b in arcs)]
        pts = []
        for p in sorted(points):            # exact order; equal points end up adjacent
            if not pts or not pts[-1] == p:
                pts.append(p)
        return cls(pts, arcs)

    # --------------------------------------------------------------- queries
    def is_points(self) -> bool:
        return not self.full and not self.arcs

    def features(self):
        """Counter-clockwise list of ("p", x) and ("a", a, b) from 0."""
        if self.full:
            return []
        f = [("p", p) for p in self.points] + [("a", a, b) for a, b in self.arcs]
        f.sort(key=lambda t: t[1])
        return f

    def feature_angles(self):
        """Every point and arc end: the orientations where an action's class can change."""
        out = list(self.points)
        for a, b in self.arcs:
            out += [a, b]
        return out

    def rotated(self, phi: Orientation) -> "State":
        if self.full:
            return self
        return State.make([kept_sum(p, phi) for p in self.points], [(kept_sum(a, phi), kept_sum(b, phi)) for a, b in self.arcs])

    def key(self):
        """A hashable key equal for states that differ by a rotation (the
        planner's nodes are states up to rotation: where the part ends up
        does not matter, only how uncertain it is).  The sequence of gaps
        between consecutive features, smallest rotation first; exact."""
        if self._key is None:
            self._key = _rotation_key(self)
        return self._key

    def __eq__(self, other):
        return isinstance(other, State) and self.full == other.full and self.points == other.points \
            and self.arcs == other.arcs

    def __hash__(self):
        return hash((self.full, len(self.points), len(self.arcs)))

    def __repr__(self):
        if self.full:
            return "State(full circle)"
        body = [f"{p.degrees():.4f}" for p in self.points]
        body += [f"({a.degrees():.4f}, {a.degrees() + ((b.degrees() - a.degrees()) % 360):.4f})"
                 for a, b in self.arcs]
        return "State(" + ", ".join(body) + ")"

    def label(self) -> str:
        """An exact one-line description (points and open arcs, atan2 strings)."""
        if self.full:
            return "S^1"
        parts = [str(p) for p in self.points] + [f"({a}, {b})" for a, b in self.arcs]
        return "{" + "; ".join(parts) + "}"


FULL = State(full=True)


def _join_arcs(arcs):
    """Union of open arcs, joining arcs that overlap or touch (touching open
    arcs differ from their union by one point: measure zero).  Returns a list
    of disjoint arcs sorted by start, or "full".  Arcs are cut at 0 and
    merged as intervals of [0, 2 pi) (``_TOP`` stands for 2 pi)."""
    if not arcs:
        return []
    line = []
    for a, b in arcs:
        if a == b:
            return "full"
        if b == _ZERO:
            line.append((a, _TOP))
        elif b < a:                        # crosses 0
            line.append((a, _TOP))
            line.append((_ZERO, b))
        else:
            line.append((a, b))
    line.sort(key=lambda ab: ab[0])
    out = []
    for a, b in line:
        if out and not _end_lt(out[-1][1], a):     # a <= previous end: overlap or touch
            if _end_lt(out[-1][1], b):
                out[-1] = (out[-1][0], b)
            continue
        out.append((a, b))
    if len(out) > 1 and out[-1][1] is _TOP and out[0][0] == _ZERO:
        la, _ = out.pop()
        out[0] = (la, out[0][1])
    if len(out) == 1 and out[0][0] == _ZERO and out[0][1] is _TOP:
        return "full"
    return [(a, _ZERO if b is _TOP else b) for a, b in out]


_TOP = object()


def _end_lt(e, x):
    """end e < orientation-or-end x on the line [0, 2 pi]."""
    if e is _TOP:
        return False
    if x is _TOP:
        return True
    return e < x


def _rotation_key(s: State):
    if s.full:
        return ("full",)
    f = s.features()
    n = len(f)
    if n == 0:
        return ("empty",)
    starts = [t[1] for t in f]
    ends = [t[1] if t[0] == "p" else t[2] for t in f]
    items = []
    for i in range(n):
        j = (i + 1) % n
        length = (ends[i] - starts[i]) if f[i][0] == "a" else None
        gap = starts[j] - ends[i] if n > 1 else None
        items.append((f[i][0], length, gap))
    best = None
    for r in range(n):
        cand = tuple(items[r:] + items[:r])
        if best is None or _tuple_lt(cand, best):
            best = cand
    return best


def _tuple_lt(a, b):
    for x, y in zip(a, b):
        if x == y:
            continue
        return _item_lt(x, y)
    return False


def _item_lt(x, y):
    for u, v in zip(x, y):
        if u == v:
            continue
        if u is None:
            return True
        if v is None:
            return False
        return u < v
    return False


# ----------------------------------------------------------------- images

def _pieces_over(g: StepRampFunction, ra: Orientation, rb: Orientation):
    """The pieces meeting the open relative arc (ra, rb) in positive measure,
    in counter-clockwise order (a piece meets it iff it contains some point
    just after ra, ..., just before rb)."""
    ps = g.pieces
    if len(ps) == 1:
        return [ps[0]]
    p = g.piece_at(ra)
    i = ps.index(p)
    out = [p]
    n = len(ps)
    # walk on while the next piece's start lies strictly inside (ra, rb)
    for k in range(1, n + 1):
        q = ps[(i + k) % n]
        if _strictly_inside(ra, q.start, rb):
            out.append(q)
        else:
            break
    return out


def image(state: State, g: StepRampFunction, phi: Orientation) -> State:
    """The image of a world-frame state under the squeeze at gripper angle
    phi: psi -> phi + g(psi - phi), applied to point masses exactly and to
    open arcs up to measure zero (a step met by an arc gives its fixed point,
    a ramp the part of the arc on it)."""
    if state.full:
        return image_full(g, phi)
    pts, arcs = [], []
    for p in state.points:
        pts.append(kept_sum(g(p - phi), phi))
    for a, b in state.arcs:
        ra, rb = a - phi, b - phi
        over = _pieces_over(g, ra, rb)
        last = len(over) - 1
        for k, q in enumerate(over):
            if q.kind == RAMP:
                if q.full:
                    arcs.append((a, b))
                    continue
                lo = a if k == 0 else kept_sum(q.start, phi)
                hi = b if k == last else kept_sum(q.end, phi)
                if not lo == hi:
                    arcs.append((lo, hi))
            else:
                pts.append(kept_sum(q.fixed, phi))
    return State.make(pts, arcs)


def image_full(g: StepRampFunction, phi: Orientation = _ZERO) -> State:
    """The image of the whole circle: every fixed point and every ramp, rotated by phi."""
    pts, arcs = [], []
    for q in g.pieces:
        if q.kind == RAMP:
            if q.full:
                return FULL
            arcs.append((kept_sum(q.start, phi), kept_sum(q.end, phi)))
        else:
            pts.append(kept_sum(q.fixed, phi))
    return State.make(pts, arcs)
