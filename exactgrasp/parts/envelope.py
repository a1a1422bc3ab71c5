"""The support envelope's pieces and the list operations on them (floor 3:
parts), shared by the hull of polygons and rational arcs
(:mod:`exactgrasp.parts.hull`) and the insertion of circular arcs
(:mod:`exactgrasp.parts.circles`), which both build on this module and not on
each other.

A support envelope is the cyclic list of :class:`SupportPiece` objects, one
per feature touching the upper jaw on an orientation interval [start, end)
(Rao & Goldberg 1994, section 3: the diameter function is built from the
support function of the hull), starting with the piece that holds angle 0.
"""
from __future__ import annotations

from collections import namedtuple

from ..numbers import Orientation
from ..numbers.orientation import ccw_between, ccw_precedes
from .arcs import ArcGeom

__all__ = ["SupportPiece", "locate", "overlap", "restrict", "splice_run", "rotate_to_zero", "tsort", "ccw_dist_lt"]


class SupportPiece(namedtuple("_SupportPiece", "feature start end t_start t_end", defaults=(None, None))):
    """Feature touching the upper jaw for theta in [start, end).

    For an arc piece, ``t_start``/``t_end`` are its parameters at ``start``
    and ``end``.  Immutable (a tuple underneath, so that the n pieces of a
    polygon are cheap to make); equality and hashing are by identity, as
    pieces of different hulls are different pieces."""

    __slots__ = ()
    __eq__ = object.__eq__
    __ne__ = object.__ne__
    __hash__ = object.__hash__

    @property
    def is_arc(self):
        return isinstance(self[0], ArcGeom)

    def support_point_start(self):
        return self.feature.point if not self.is_arc else self.feature.point(self.t_start)

    def support_point_end(self):
        return self.feature.point if not self.is_arc else self.feature.point(self.t_end)


def locate(env, theta):
    """Index of the piece holding theta.  Invariant: env[0] holds angle 0, so
    the starts of env[1:] increase in [0, 2 pi) order (binary search)."""
    lo, hi = 1, len(env)  # find the last i >= 1 with env[i].start <= theta
    if hi == 1 or theta < env[1].start:
        return 0
    while hi - lo > 1:
        mid = (lo + hi) // 2
        st = env[mid].start
        if st < theta or st == theta:
            lo = mid
        else:
            hi = mid
    p = env[lo]
    if not ccw_between(p.start, theta, p.end):
        return 0  # theta lies in the wrapping piece env[0]
    return lo


_ANGLE0 = Orientation(1, 0)


def rotate_to_zero(env, candidates):
    """Rotate env so that the piece holding angle 0 comes first; it is one
    of ``candidates`` (indices) when the list changed there."""
    for k in candidates:
        p = env[k]
        if ccw_between(p.start, _ANGLE0, p.end):
            return env[k:] + env[:k]
    return env


def splice_run(env, i0, run):
    """Replace the ``len(run)`` envelope pieces from index ``i0`` on (cyclically)
    by the pieces of ``run`` (a list of replacement lists), keeping the
    envelope starting at orientation 0."""
    n, k = len(env), len(run)
    new = [q for rep in run for q in rep]
    if i0 + k <= n:
        out = env[:i0] + new + env[i0 + k:]
        touched = range(i0, i0 + len(new))
    else:  # the run wrapped past the end of the list
        r = (i0 + k) - n
        out = new + env[r:i0]
        touched = range(len(new))
    return rotate_to_zero(out, touched) if i0 == 0 or i0 + k > n else out


def tsort(a, b):
    return (a, b) if a < b else (b, a)


def restrict(p: SupportPiece, s, e) -> SupportPiece:
    if not p.is_arc:
        return SupportPiece(p.feature, s, e)
    lo, hi = tsort(p.t_start, p.t_end)
    ts = p.t_start if s == p.start else p.feature.param_at(s, lo, hi)
    te = p.t_end if e == p.end else p.feature.param_at(e, lo, hi)
    return SupportPiece(p.feature, s, e, ts, te)


def overlap(s1, e1, s2, e2):
    """Intersection of the ccw arcs [s1, e1) and [s2, e2) when it is a single
    arc of positive measure (each arc is shorter than pi here), else (None, None)."""
    if ccw_between(s1, s2, e1):
        lo = s2
    elif ccw_between(s2, s1, e2):
        lo = s1
    else:
        return None, None
    # end: whichever of e1, e2 comes first after lo
    hi = e1 if ccw_dist_lt(lo, e1, e2) else e2
    if hi == lo:
        return None, None
    return lo, hi


def ccw_dist_lt(base, a, b):
    """ccw distance base->a <= base->b (a == base counts as a full turn);
    comparisons only."""
    if a == base:
        return False
    if b == base:
        return True
    return a == b or ccw_precedes(base, a, b)
