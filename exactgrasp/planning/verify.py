"""Exact plan verification (docs/planning.md, "What a plan guarantees").

The whole circle of starts is pushed through the plan on the exact map, as a
:class:`~exactgrasp.planning.state.State` (point masses and open arcs, up to
measure zero): the plan orients the part when what is left is one
orientation modulo the period T, i.e. exactly ``copies`` point masses and no
arc.  The check is independent of how the plan was found.
"""
from __future__ import annotations

from dataclasses import dataclass

from ..numbers import Orientation
from .maps import DeterministicAction, NondeterministicAction
from .state import FULL, State

__all__ = ["Verification", "verify_plan", "as_action_map"]


@dataclass(frozen=True)
class Verification:
    """``ok``: every start (up to measure zero) ends at ``final`` modulo the
    period; ``states``: the state after each squeeze (world frame)."""

    ok: bool
    final: Orientation | None
    states: tuple
    reason: str = ""


def as_action_map(m):
    """A planner map from a StepRampFunction, a NondeterministicMap or a map
    already wrapped."""
    if isinstance(m, (DeterministicAction, NondeterministicAction)):
        return m
    if getattr(m, "mu_range", None) is not None and hasattr(m, "outcomes_of_interval"):
        from .mu_range import MuRangeAction      # a friction range (docs/planning.md, "Uncertain friction")
        return MuRangeAction(m)
    if hasattr(m, "outcomes_of_interval"):
        return NondeterministicAction(m)
    return DeterministicAction(m)


def as_orientation(a):
    if isinstance(a, Orientation):
        return a
    from fractions import Fraction
    if isinstance(a, str):
        from ..parts.expr import parse_orientation
        return parse_orientation(a)
    q = Fraction(a)
    if (q / 45).denominator == 1:
        return [Orientation(1, 0), Orientation(1, 1), Orientation(0, 1), Orientation(-1, 1), Orientation(-1, 0),
                Orientation(-1, -1), Orientation(0, -1), Orientation(1, -1)][int(q / 45) % 8]
    raise ValueError(f"action {a!r}: give an exact Orientation or 'atan2(Y, X)' (a degree value is exact only "
                     f"for multiples of 45)")


def verify_plan(m, actions, start: State = FULL) -> Verification:
    """Push ``start`` (default: every orientation) through the squeezes at
    gripper angles ``actions`` (Orientations, 'atan2(Y, X)' strings, or
    multiples of 45 degrees) on the exact map ``m``.

    >>> from exactgrasp import PartSpec, grasp_function
    >>> g = grasp_function(PartSpec("2x1", points=((0, 0), (2, 0), (2, 1), (0, 1))))
    >>> verify_plan(g, ["atan2(0, 1)"]).ok       # a 2 x 1 rectangle: one squeeze leaves 2 orientations
    False
    >>> verify_plan(g, ["atan2(0, 1)", "atan2(1, 1)"]).ok
    True
    """
    amap = as_action_map(m)
    if getattr(amap, "is_mu_range", False):
        rv = amap.verify_actions(actions, start)
        return Verification(rv.ok, rv.final, rv.states, rv.reason)
    if amap.period is None:
        return Verification(False, None, (), "the map is a single full ramp: the part behaves like a disk")
    s = start
    states = []
    for a in actions:
        s = amap.image(s, as_orientation(a))
        states.append(s)
    k = max(amap.copies, 1)
    if s.is_points() and len(s.points) == k:
        final = min(s.points)
        return Verification(True, final, tuple(states))
    if s.full:
        why = "every orientation is still possible"
    elif s.arcs:
        why = f"{len(s.arcs)} arc(s) of orientations remain"
    else:
        why = f"{len(s.points)} orientations remain, not one modulo the period ({k} copies)"
    return Verification(False, None, tuple(states), why)
