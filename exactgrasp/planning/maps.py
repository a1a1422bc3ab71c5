"""The maps a planner squeezes with, seen through one narrow interface.

:class:`DeterministicAction` wraps a single-valued step-ramp function
(zero friction: Gamma; deterministic friction: Gamma_d in either reading).
:class:`NondeterministicAction` wraps the set-valued Gamma_n (paper, section
3.3): the adversary may leave the part at any outcome.  Both give the period
T of symmetry (an exact rotation; ``copies`` = 2 pi / T), the piece starts
(where an action's class can change) and the image of a state.
"""
from __future__ import annotations

from ..mechanics.steps import RAMP, STEP, StepRampFunction
from ..numbers import Orientation
from ..numbers.orientation import kept_sum
from .state import State, image, image_full

__all__ = ["DeterministicAction", "NondeterministicAction", "is_monotone", "period_of"]

_ZERO = Orientation(1, 0)


def period_of(g: StepRampFunction):
    """(T, copies): the exact period rotation and 360 / period; (None, 0) for
    a single full ramp (every rotation is a symmetry: a disk)."""
    delta, deg = g.period()
    if delta is None:
        return None, 0
    k = round(360.0 / deg)
    return (delta if k > 1 else _ZERO), k


def is_monotone(g: StepRampFunction) -> bool:
    """Is g non-decreasing (lifted to the line, of degree one)?  Exact: the
    values met going once round (fixed points; ramp ends) must wrap past 0
    exactly once.  Zero-friction grasp functions are monotone; the literal
    deterministic reading can fail to be (a ramp of F covering a fixed point)."""
    vals = []
    for p in g.pieces:
        if p.kind == RAMP:
            if p.full:
                return True
            vals += [p.start, p.end]
        else:
            vals.append(p.fixed)
    descents = sum(1 for a, b in zip(vals, vals[1:] + vals[:1]) if b < a)
    return descents == 1


class DeterministicAction:
    """A single-valued map; ``g`` is the step-ramp function."""

    deterministic = True

    def __init__(self, g: StepRampFunction):
        self.g = self.g_lo = self.g_hi = g
        self.period, self.copies = period_of(g)
        self.has_ramps = any(p.kind == RAMP for p in g.pieces)
        # where an action's class can change: a feature crossing a piece start;
        # with ramps also a feature meeting a fixed point (what stays on a ramp
        # can merge with what a step collapses)
        starts = [p.start for p in g.pieces]
        if self.has_ramps:
            starts += [p.fixed for p in g.pieces if p.kind == STEP]
        self.starts = starts
        self.monotone = is_monotone(g)
        self.has_steps = any(p.kind == STEP for p in g.pieces)

    def image(self, state: State, phi: Orientation) -> State:
        return image(state, self.g, phi)

    def image_full(self) -> State:
        return image_full(self.g)

    def point_range(self, r: Orientation):
        """(least, largest) outcome of the relative start r."""
        v = self.g(r)
        return v, v

    def single(self, psi: Orientation, phi: Orientation) -> Orientation:
        """World orientation after squeezing world orientation psi at phi."""
        return kept_sum(self.g(psi - phi), phi)


class NondeterministicAction:
    """The set-valued Gamma_n of a :class:`~exactgrasp.mechanics.NondeterministicMap`:
    the image of a state is the union of every outcome of every start (the
    adversary picks any), kept as point masses and open arcs; the closed
    outcome arcs of the map are read as their interiors plus their end
    points (a closed arc of outcomes can hold mass at its ends)."""

    deterministic = False

    def __init__(self, nmap):
        self.nmap = nmap
        g = nmap.gamma
        self.g = g
        up, lo = nmap.upper, nmap.lower
        self.g_lo, self.g_hi = lo, up
        ks = [period_of(m) for m in (g, up, lo)]
        if any(k == 0 for _, k in ks):
            # a full ramp among Gamma_1, Gamma_2: F is everything (or Gamma is a disk)
            self.period, self.copies = None, 0
        else:
            from math import gcd
            k = gcd(gcd(ks[0][1], ks[1][1]), ks[2][1])
            self.copies = k
            self.period = next((T for T, kk in ks if kk == k), None)
            if self.period is None:
                self.period = _rotation(k)
        starts = [p.start for m in (g, up, lo) for p in m.pieces]
        starts += [p.fixed for m in (g, up, lo) for p in m.pieces if p.kind == STEP]
        starts += nmap.breakpoints()
        self.starts = starts
        self.monotone = is_monotone(up) and is_monotone(lo)
        self.has_ramps = True
        self.has_steps = bool(up.steps()) and bool(lo.steps())

    def point_range(self, r: Orientation):
        """(least, largest) outcome of the relative start r, exactly (Gamma_2
        and Gamma_1 as step-ramp functions take the value of the piece holding
        r, which can differ at an isolated boundary point of F)."""
        out = self.nmap.outcomes(r)
        return out[0][0], out[-1][1]

    def image(self, state: State, phi: Orientation) -> State:
        from ..numbers import Interval
        if state.full:
            return self.image_full_at(phi)
        pts, opens = [], []
        for p in state.points:
            for a, c in self.nmap.outcomes(p - phi):
                if a == c:
                    pts.append(kept_sum(a, phi))
                else:
                    pts += [kept_sum(a, phi), kept_sum(c, phi)]
                    opens.append((kept_sum(a, phi), kept_sum(c, phi)))
        for a, b in state.arcs:
            for lo, hi in self.nmap.outcomes_of_interval(Interval(a - phi, b - phi)):
                if lo == hi:
                    pts.append(kept_sum(lo, phi))
                else:
                    pts += [kept_sum(lo, phi), kept_sum(hi, phi)]
                    opens.append((kept_sum(lo, phi), kept_sum(hi, phi)))
        return State.make(pts, opens)

    def image_full_at(self, phi=_ZERO) -> State:
        """The image of every start: the two open half circles (the circle up
        to two points, measure zero) pushed through separately."""
        half = Orientation(-1, 0)
        return self.image(State((), ((kept_sum(_ZERO, phi), kept_sum(half, phi)), (kept_sum(half, phi), kept_sum(_ZERO, phi)))), phi)

    def image_full(self) -> State:
        return self.image_full_at(_ZERO)


def _rotation(k: int) -> Orientation:
    """2 pi / k for k in (2, 4) exactly; other k are found from the maps."""
    if k == 2:
        return Orientation(-1, 0)
    if k == 4:
        return Orientation(0, 1)
    raise ValueError(f"no exact rational rotation by 360/{k} degrees")
