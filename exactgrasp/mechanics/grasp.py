"""The zero-friction grasp function Gamma (paper section 1.1, Propositions 1, 2).

Squeezing rotates the part so that the jaw distance d decreases: where
d' < 0 the orientation increases to the end of the run, where d' > 0 it
decreases to the run's start, and where d is constant (d' = 0 on an interval)
nothing moves (a ramp).  Runs are left-closed and right-open, so a local
maximum of d belongs to the step on its right (the paper's convention,
Figure 2).  Steps are the maximal unions of runs with the same final
orientation; their fixed points are the local minima of d and their ends the
local maxima.
"""
from __future__ import annotations

from ..parts.hull import Hull, convex_hull
from .diameter import slope_runs
from .steps import Piece, StepRampFunction, STEP, RAMP

__all__ = ["grasp_function", "grasp_from_runs"]


def grasp_function(part) -> StepRampFunction:
    """The exact zero-friction grasp function of a part (a PartSpec or Hull)."""
    with _no_gc():
        hull = part if isinstance(part, Hull) else convex_hull(part)
        return grasp_from_runs(slope_runs(hull))


class _no_gc:
    """Pause the cyclic garbage collector while building many small acyclic
    objects (it otherwise costs about a sixth of the polygon path); restores
    the previous state."""

    def __enter__(self):
        import gc
        self._was = gc.isenabled()
        gc.disable()

    def __exit__(self, *exc):
        import gc
        if self._was:
            gc.enable()
        return False


def grasp_from_runs(runs) -> StepRampFunction:
    """Step-ramp function from the sign runs of d' (see module docstring)."""
    if len(runs) == 1:
        s, e, sign = runs[0]
        if sign != 0:  # pragma: no cover - d is periodic, so it has extrema
            raise AssertionError("d' of one sign all around")
        return StepRampFunction([Piece(RAMP, s, s, None, full=True)])
    mk = Piece._fast
    pieces = []
    push = pieces.append
    new = Piece.__new__
    last = None  # the step in progress, if the previous piece is a step
    for s, e, sign in runs:
        if sign == 0:
            push(mk(RAMP, s, e))
            last = None
            continue
        target = e if sign < 0 else s
        if last is not None:
            f = last.fixed
            # consecutive runs share their boundary objects, so identity
            # settles the common case before the exact comparison
            if f is target or f == target:
                last.end = e
                continue
        p = new(Piece)
        p.kind, p.start, p.end, p.fixed, p.full = STEP, s, e, target, False
        push(p)
        last = p
    if len(pieces) > 1 and pieces[0].kind == STEP and pieces[-1].kind == STEP and pieces[0].fixed == pieces[-1].fixed:
        last = pieces.pop()
        pieces[0] = mk(STEP, last.start, pieces[0].end, last.fixed)
    if len(pieces) == 1:  # a single step all around cannot happen (period pi)
        raise AssertionError("single step covering the circle")  # pragma: no cover
    return StepRampFunction._trusted(pieces, pi_periodic=True)  # d(theta + pi) = d(theta)
