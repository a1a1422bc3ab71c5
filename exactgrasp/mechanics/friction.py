"""Frictional orientations F (paper section 2, Lemmas 1 and 2; eqs. (3)-(6)).

A contact configuration is frictional when the open segment joining the two
contacts lies strictly inside both friction cones (docs/conventions.md).  With
parallel jaws both cones are about the jaw normal n, so the two conditions
(3) and (4) coincide: with upper contact p, lower contact q,

    |D| < mu * d,   D = cross(p - q, n) (= d'),   d = (p - q) . n (= d > 0),

i.e. the angle between p - q and the jaw normal is below alpha = atan(mu).
For mu = a / b the interval boundaries are the zeros of ``b D - a d`` and
``b D + a d`` on each contact event (systems (5) and (6) with the absolute
value removed by keeping the sign of each side: no squaring).

* vertex-vertex: p - q is constant, so F is the open arc of half-width alpha
  around the orientation where p - q is vertical (exact: orientation sums);
* arc-vertex / vertex-arc: roots of one polynomial in the arc parameter;
* arc-arc: roots of Res_s(F_branch, b D -+ a d), F_branch the factor of the
  parallel-tangent equation (2) holding the contact pairs
  (:mod:`exactgrasp.parts.branch`, one elimination per event pair, cached);
* events with a circular arc (the "arcs" part-file form) and a vertex or
  another arc: one quadratic per boundary system in the direction vector,
  exact square roots (:mod:`exactgrasp.mechanics.circle_friction`);
* a rational curve facing a circular arc or a vertex of irrational
  coordinates: one polynomial in the curve parameter per boundary system,
  the norm of ``f -+ a r sqrt(H)`` over the algebraic data
  (:mod:`exactgrasp.mechanics.curve_friction`; docs/friction.md).

Only the O(n) contact events are solved (Lemma 2).  F is open; intervals that
abut at an event boundary are joined (the boundary configuration is then
frictional from both sides).
"""
from __future__ import annotations

from fractions import Fraction

from ..numbers import Orientation, certified_sign
from ..numbers.orientation import ccw_between, ccw_precedes, arc_intersection, display_end_degrees, display_measure_degrees
from ..parts.hull import Hull
from .diameter import contact_events, ContactEvent, ordered_pair, arc_event_runs
from . import circle_friction as _circ
from . import curve_friction as _curve

__all__ = ["FrictionalSet", "frictional_orientations", "parse_mu", "contact_points"]


def parse_mu(mu) -> Fraction:
    """mu as an exact non-negative rational."""
    q = Fraction(mu)
    if q < 0:
        raise ValueError("mu must be >= 0")
    return q


class FrictionalSet:
    """The set F of frictional orientations: finitely many disjoint open arcs
    ``(start, end)`` in increasing order of start in [0, 2 pi) (the last may
    wrap past 0), or the whole circle."""

    def __init__(self, intervals, full=False, mu=None, boundary_counts=()):
        self.intervals = tuple(intervals)
        self.full = full
        self.mu = mu
        #: per arc event: (kind, kappa, roots of b D - a d, roots of b D + a d)
        #: found inside the event (Lemma 1 bounds them by 2 kappa^2 + kappa - 1 each)
        self.boundary_counts = tuple(boundary_counts)

    def contains(self, theta: Orientation) -> bool:
        if self.full:
            return True
        for a, b in self.intervals:
            if ccw_between(a, theta, b) and not theta == a:
                return True
        return False

    def closure_contains(self, theta: Orientation) -> bool:
        if self.full:
            return True
        return any(ccw_between(a, theta, b) or theta == b for a, b in self.intervals)

    def is_empty(self) -> bool:
        return not self.full and not self.intervals

    def __len__(self):
        return len(self.intervals)

    def __iter__(self):
        return iter(self.intervals)

    def to_json(self):
        if self.full:
            return {"full": True, "intervals": [{"start_deg": 0.0, "end_deg": 360.0, "start": "atan2(0, 1)",
                                                 "end": "atan2(0, 1)"}]}
        out = []
        for a, b in self.intervals:
            s = a.degrees()
            out.append({"start_deg": s, "end_deg": display_end_degrees(a, b), "start": str(a), "end": str(b)})
        return {"full": False, "intervals": out}

    def __repr__(self):
        if self.full:
            return "FrictionalSet(all of S^1)"
        body = ", ".join(f"({a.degrees():.4f}, {a.degrees() + display_measure_degrees(a, b):.4f})"
                         for a, b in self.intervals)
        return f"FrictionalSet({body})"


# ------------------------------------------------------------ per event

def _vv_frictional(e: ContactEvent, alpha: Orientation):
    """Frictional sub-arcs of a vertex-vertex event: theta within alpha of the
    orientation where p - q is vertical."""
    hp, hq = e.upper.feature.h, e.lower.feature.h
    if hp is not None and hq is not None:
        dx, dy = hp[0] * hq[2] - hq[0] * hp[2], hp[1] * hq[2] - hq[1] * hp[2]
        star = Orientation._from_ints(dy, dx)
    else:
        (px, py), (qx, qy) = e.upper.feature.point, e.lower.feature.point
        star = Orientation(py - qy, px - qx)
    lo, hi = star - alpha, star + alpha
    return intersect_arcs(lo, hi, e.start, e.end)


def intersect_arcs(lo, hi, s, e):
    """Open arc (lo, hi) intersected with [s, e) (see arc_intersection)."""
    return arc_intersection(lo, hi, s, e)


def _arc_runs(e: ContactEvent, kind):
    """Sign runs of a contact polynomial on an arc event, keeping touching
    zeros as boundaries (F is open: a zero of |D| - mu d is never in F)."""
    return arc_event_runs(e, kind, merge_equal=False)


def _runs_where(runs, pred):
    return [(a, b) for a, b, s in runs if pred(s)]


def _intersect_lists(xs, ys, s):
    """Intersection of two sorted lists of open arcs lying inside one event
    that starts at s (no arc wraps past the event's end); comparisons only."""
    def before(a, b):  # position of a < position of b, counted from s
        return ccw_precedes(s, a, b)
    out = []
    for a1, b1 in xs:
        for a2, b2 in ys:
            a = a2 if before(a1, a2) else a1
            b = b1 if _end_before(s, b1, b2) else b2
            if before(a, b) or (b == s and not a == s):
                out.append((a, b))
    return out


def _end_before(s, b1, b2):
    """End b1 comes no later than end b2 (an end equal to s is a full turn)."""
    if b1 == b2 or b2 == s:
        return True
    if b1 == s:
        return False
    return ccw_precedes(s, b1, b2)


def _event_frictional(e: ContactEvent, mu: Fraction, alpha: Orientation, counts=None):
    if _curve.is_curve_partner_event(e):
        minus, plus = _curve.frictional_arcs(e, mu, counts)
        return _intersect_lists(minus, plus, e.start)
    if _circ.is_circle_event(e):
        minus, plus = _circ.frictional_arcs(e, mu, counts)
        return _intersect_lists(minus, plus, e.start)
    if not e.upper.is_arc and not e.lower.is_arc:
        return _vv_frictional(e, alpha)
    a, b = mu.numerator, mu.denominator
    minus = _arc_runs(e, ("comb", b, -a))   # b D - a d < 0
    plus = _arc_runs(e, ("comb", b, a))     # b D + a d > 0
    if counts is not None:
        kappa = max(p.feature.arc.degree for p in (e.upper, e.lower) if p.is_arc)
        counts.append((e.kind, kappa, len(minus) - 1, len(plus) - 1))
    return _intersect_lists(_runs_where(minus, lambda s: s < 0), _runs_where(plus, lambda s: s > 0), e.start)


def contact_points(e: ContactEvent, theta: Orientation):
    """Exact upper and lower contact points of the event at theta."""
    if _curve.is_curve_partner_event(e):
        return _curve.contact_points(e, theta)
    if _circ.is_circle_event(e):
        return _circ.contact_points(e, theta)

    def pt(piece, th):
        if not piece.is_arc:
            return piece.feature.point
        lo, hi = ordered_pair(piece.t_start, piece.t_end)
        return piece.feature.point(piece.feature.param_at(th, lo, hi))
    return pt(e.upper, theta), pt(e.lower, theta.plus_pi())


def _strict(e: ContactEvent, theta: Orientation, mu: Fraction) -> bool:
    """Is the event's configuration at theta strictly frictional (|D| < mu d)?"""
    if _curve.is_curve_partner_event(e):
        return _curve.strictly_frictional(e, theta, mu)
    if _circ.is_circle_event(e):
        return _circ.strictly_frictional(e, theta, mu)
    (px, py), (qx, qy) = contact_points(e, theta)
    a, b = mu.numerator, mu.denominator
    nx, ny = theta.y, theta.x
    D = lambda px, py, qx, qy, nx, ny: (px - qx) * ny - (py - qy) * nx  # noqa: E731
    d = lambda px, py, qx, qy, nx, ny: (px - qx) * nx + (py - qy) * ny  # noqa: E731
    args = (px, py, qx, qy, nx, ny)
    s1 = certified_sign(lambda *v: D(*v) * b - d(*v) * a, *args)
    s2 = certified_sign(lambda *v: D(*v) * b + d(*v) * a, *args)
    return s1 < 0 and s2 > 0


def frictional_orientations(hull: Hull, mu, events=None) -> FrictionalSet:
    """The exact set F of frictional orientations of a part at friction mu."""
    mu = parse_mu(mu)
    if mu == 0:
        return FrictionalSet((), mu=mu)
    alpha = Orientation.atan(mu)
    events = contact_events(hull) if events is None else events
    arcs = []  # (a, b, event at a, event at b)
    counts = []
    for e in events:
        for a, b in _event_frictional(e, mu, alpha, counts):
            arcs.append([a, b, e, e])

    def joins(left, right):
        # abutting arcs join when the configuration at the junction is
        # strictly frictional on both sides (never at a zero of |D| - mu d)
        th = left[1]
        return _strict(left[3], th, mu) and (right[2] is left[3] or _strict(right[2], th, mu))

    out = []
    for arc in arcs:
        if out and out[-1][1] == arc[0] and joins(out[-1], arc):
            out[-1] = [out[-1][0], arc[1], out[-1][2], arc[3]]
        else:
            out.append(arc)
    if len(out) > 1 and out[-1][1] == out[0][0] and joins(out[-1], out[0]):
        last = out.pop()
        out[0] = [last[0], out[0][1], last[2], out[0][3]]
    if len(out) == 1 and out[0][0] == out[0][1] and joins(out[0], out[0]):
        return FrictionalSet((), full=True, mu=mu, boundary_counts=counts)
    arcs = [(a, b) for a, b, _, _ in out]
    k = 0
    for i in range(1, len(arcs)):
        if arcs[i][0] < arcs[k][0]:
            k = i
    return FrictionalSet(arcs[k:] + arcs[:k], mu=mu, boundary_counts=counts)


