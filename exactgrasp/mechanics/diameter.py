"""Contact events and the diameter function (paper section 1.1; [16]).

The part rotated by theta touches the upper jaw at the feature of the support
envelope holding theta and the lower jaw at the one holding theta + pi.
Overlaying the envelope with itself shifted by pi gives the O(n) *contact
events*: orientation intervals with a fixed (upper, lower) pair of features,
vertex-vertex, arc-vertex, vertex-arc or arc-arc (Lemma 2's event pairs).

On each event the diameter ``d(theta) = max y - min y`` has slope
``d'(theta) = cross(p - q, n)`` (p, q the upper and lower contact, n the
upper normal): the horizontal offset between the contacts in the gripper
frame.  Its sign pattern decides the grasp function.  For two vertices d' is
a decreasing sinusoid (d'' = -d), so one comparison at each end settles it;
arcs go through :mod:`exactgrasp.parts.branch`.  A circular arc of centre C
contributes C + r n, and cross(r n, n) = 0: against a vertex or another
circle d' is the sinusoid cross(C - q, n) (which may rise through 0), and
against a rational arc it is the arc's slope against the point C.
"""
from __future__ import annotations

import math
from math import gcd
from collections import namedtuple

from ..numbers import Orientation, certified_sign
from ..parts.hull import Hull, SupportPiece, Vertex
from ..parts import branch
from ..parts.circles import CircleArc

__all__ = ["ContactEvent", "contact_events", "slope_runs", "diameter_float", "event_kind", "arc_event_runs"]


class ContactEvent(namedtuple("_ContactEvent", "start end upper lower")):
    """Upper and lower contact features on theta in [start, end).  Immutable
    (a tuple underneath: a polygon has O(n) of them); equality is identity."""

    __slots__ = ()
    __eq__ = object.__eq__
    __ne__ = object.__ne__
    __hash__ = object.__hash__

    def __repr__(self):
        return f"ContactEvent({self.kind}, [{self.start.degrees():.4f}, {self.end.degrees():.4f}))"

    @property
    def kind(self) -> str:
        return event_kind(self.upper, self.lower)


def event_kind(u, l) -> str:
    """The event kind: "vertex", "arc" (a rational curve piece) or "circle" (a circular arc),
    upper then lower, e.g. "circle-vertex"."""
    def name(p):
        return "arc" if p.is_arc else ("circle" if p.feature.__class__ is CircleArc else "vertex")
    return name(u) + "-" + name(l)


def _rotate_min(pieces):
    """Rotate a cyclically sorted list to start at its smallest key: the
    only descent of the sequence."""
    n = len(pieces)
    for i in range(1, n):
        if pieces[i][0] < pieces[i - 1][0]:
            return pieces[i:] + pieces[:i]
    return pieces


def contact_events(hull: Hull):
    """The contact events of a hull, in increasing theta from the smallest
    breakpoint in [0, 2 pi), covering S^1 once (a linear merge)."""
    if hull.is_polygon and _integer_directions(hull.pieces):
        return _integer_contact_events(hull.pieces)
    up = _rotate_min([(p.start, p, "u") for p in hull.pieces])
    lo = _rotate_min([(p.start.plus_pi(), p, "l") for p in hull.pieces])
    # linear merge of two cyclically sorted lists (both now start at their
    # minimum); one exact comparison per breakpoint
    nu, nl = len(up), len(lo)
    cur_u, cur_l = up[-1][1], lo[-1][1]
    starts, uppers, lowers = [], [], []
    i = j = 0
    while i < nu or j < nl:
        if i < nu and j < nl:
            c = up[i][0]._cmp(lo[j][0])
        else:
            c = -1 if i < nu else 1
        if c <= 0:
            b = up[i][0]
            cur_u = up[i][1]
            i += 1
            if c == 0:
                cur_l = lo[j][1]
                j += 1
        else:
            b = lo[j][0]
            cur_l = lo[j][1]
            j += 1
        starts.append(b)
        uppers.append(cur_u)
        lowers.append(cur_l)
    n = len(starts)
    return [ContactEvent(starts[k], starts[k + 1] if k + 1 < n else starts[0], uppers[k], lowers[k])
            for k in range(n)]


def _integer_directions(pieces) -> bool:
    for p in pieces:
        o = p.start
        if type(o.x) is not int or type(o.y) is not int:
            return False
    return True


def _integer_contact_events(pieces):
    """contact_events when every breakpoint has integer coordinates (rational
    polygons): the same merge with the cyclic comparison inlined.  An angle
    and the same angle plus pi lie in opposite halves [0, pi), [pi, 2 pi);
    within a half, a < b exactly when cross(a, b) > 0."""
    n = len(pieces)
    ups = [p.start for p in pieces]
    hu = [0 if (o.y > 0 or (o.y == 0 and o.x > 0)) else 1 for o in ups]
    lows = [o.plus_pi() for o in ups]
    # the smallest angle: the first piece of half 0 after one of half 1
    # (pieces are cyclically increasing); for the shifted list, half 1 after 0
    iu = il = 0
    for k in range(n):
        if hu[k - 1] == 1 and hu[k] == 0:
            iu = k
        elif hu[k - 1] == 0 and hu[k] == 1:
            il = k
    U, HU, PU = ups[iu:] + ups[:iu], hu[iu:] + hu[:iu], pieces[iu:] + pieces[:iu]
    L, PL = lows[il:] + lows[:il], pieces[il:] + pieces[:il]
    HL = [1 - h for h in hu[il:] + hu[:il]]
    cur_u, cur_l = PU[-1], PL[-1]
    starts, uppers, lowers = [], [], []
    ps, pu, pl = starts.append, uppers.append, lowers.append
    i = j = 0
    while i < n and j < n:
        h1 = HU[i]
        if h1 != HL[j]:
            c = -1 if h1 == 0 else 1
        else:
            a, b = U[i], L[j]
            v = a.x * b.y - a.y * b.x
            c = (v < 0) - (v > 0)
        if c <= 0:
            ps(U[i])
            cur_u = PU[i]
            i += 1
            if c == 0:
                cur_l = PL[j]
                j += 1
        else:
            ps(L[j])
            cur_l = PL[j]
            j += 1
        pu(cur_u)
        pl(cur_l)
    while i < n:
        ps(U[i])
        cur_u = PU[i]
        i += 1
        pu(cur_u)
        pl(cur_l)
    while j < n:
        ps(L[j])
        cur_l = PL[j]
        j += 1
        pu(cur_u)
        pl(cur_l)
    m = len(starts)
    new, CE = tuple.__new__, ContactEvent
    ends = starts[1:]
    ends.append(starts[0])
    return [new(CE, t) for t in zip(starts, ends, uppers, lowers)] if m else []


def _vv_runs(e: ContactEvent):
    hp, hq = e.upper.feature.h, e.lower.feature.h
    if hp is not None and hq is not None:
        # p - q up to the positive factor 1/(Zp Zq)
        dx, dy = hp[0] * hq[2] - hq[0] * hp[2], hp[1] * hq[2] - hq[1] * hp[2]
    else:
        (px, py), (qx, qy) = e.upper.feature.point, e.lower.feature.point
        dx, dy = px - qx, py - qy
    a, b = e.start, e.end
    # D(theta) = cross(p - q, n) with n = (theta.y, theta.x): dx*theta.x - dy*theta.y
    if type(dx) is int and type(dy) is int and type(a.x) is int and type(b.x) is int:
        va = dx * a.x - dy * a.y
        vb = dx * b.x - dy * b.y
        sa, sb = (va > 0) - (va < 0), (vb > 0) - (vb < 0)
    else:
        f = lambda dx, dy, tx, ty: dx * tx - dy * ty  # noqa: E731
        sa = certified_sign(f, dx, dy, a.x, a.y)
        sb = certified_sign(f, dx, dy, b.x, b.y)
    return _vv_pieces(a, b, sa, sb, dx, dy)


def _vv_pieces(a, b, sa, sb, dx, dy):
    """Runs of d' on a vertex-vertex event [a, b) from the signs (or signed
    values) of d' at its ends: d' is a decreasing sinusoid (d'' = -d), so it
    changes sign at most once, at the orientation where p - q = (dx, dy) is
    vertical (a local maximum of d)."""
    if sa > 0 and sb < 0:
        star = Orientation._from_ints(dy, dx) if type(dx) is int and type(dy) is int else Orientation(dy, dx)
        return ((a, star, 1), (star, b, -1))
    if sa <= 0:
        return ((a, b, -1),)
    return ((a, b, 1),)


def _event_runs(e: ContactEvent):
    u, l = e.upper, e.lower
    if u.feature.__class__ is Vertex and l.feature.__class__ is Vertex:
        return _vv_runs(e)
    if u.feature.__class__ is CircleArc or l.feature.__class__ is CircleArc:
        if u.is_arc or l.is_arc:
            # a circle facing a rational arc: d' is that of the circle's centre
            # against the arc (cross(r n, n) = 0), a point-vs-arc sign run
            return arc_event_runs(e, "dprime")
        return circle_event_runs(e)
    return arc_event_runs(e, "dprime")


def _centre_or_point(f):
    return f.center if f.__class__ is CircleArc else f.point


def circle_event_runs(e: ContactEvent):
    """Runs of d' on an event with a circular arc (parts/circles.py): the
    contact on an arc of centre C is C + r n, and cross(r n, n) = 0, so d' is
    the sinusoid cross(C - q, n) of the centres (or centre and vertex) -- not
    necessarily falling through its zero as for two vertices
    (:func:`_sinusoid_runs`); two arcs with the same centre give d' = 0 (a
    ramp)."""
    if e.upper.feature.__class__ is not CircleArc and e.lower.feature.__class__ is not CircleArc:
        raise TypeError("circle_event_runs needs an event with a circular arc")
    (px, py), (qx, qy) = _centre_or_point(e.upper.feature), _centre_or_point(e.lower.feature)
    dx, dy = px - qx, py - qy
    a, b = e.start, e.end
    if dx == 0 and dy == 0:
        return ((a, b, 0),)
    return _sinusoid_runs(a, b, dx, dy)


def _sinusoid_runs(a, b, dx, dy):
    """Sign runs of ``D(theta) = cross((dx, dy), n(theta)) = dx theta.x - dy
    theta.y`` on the event [a, b) (shorter than pi), with no assumption on
    its slope.  For two vertices D is decreasing where it vanishes (D' = -d
    < 0, :func:`_vv_pieces`); with a circle the offset between the centres
    (or centre and vertex) is ``d - r``, which may be negative (a wide arc
    whose centre lies beyond the opposite contact), and D may then rise
    through 0.  Its zeros are the two orientations at which (dx, dy) is
    vertical, pi apart, so at most one lies inside the event; the sign of
    each side is read at a rational orientation inside it (exact)."""
    from ..numbers.orientation import ccw_between
    from ..parts.circles import orientation_between
    zs = (Orientation(dy, dx), Orientation(-dy, -dx))
    cuts = [z for z in zs if ccw_between(a, z, b) and not z == a and not z == b]
    pts = [a] + cuts + [b]
    f = lambda dx, dy, tx, ty: dx * tx - dy * ty  # noqa: E731
    runs = []
    for s, t in zip(pts, pts[1:]):
        m = orientation_between(s, t)
        sign = certified_sign(f, dx, dy, m.x, m.y)
        if runs and runs[-1][2] == sign:
            runs[-1] = (runs[-1][0], t, sign)
        else:
            runs.append((s, t, sign))
    return tuple(runs)


def _point_partner(f, kind):
    """The partner of an arc in an event: a vertex, or a circular arc, which
    for the slope d' (kind "dprime") is its centre: the contact ``C +- r n``
    gives ``cross(+-r n, n) = 0``.  Other kinds (the support d, friction
    combinations) depend on r and are refused here for circles."""
    if f.__class__ is CircleArc:
        if kind != "dprime":
            from ..errors import UnsupportedError
            raise UnsupportedError("this computation is not supported on events where a circular arc faces a "
                                   "rational curve (the zero-friction grasp function is)")
        return branch.PointPartner(f.center, kind=kind)
    return branch.PointPartner(f.point, kind=kind)


def arc_event_runs(e: ContactEvent, kind, merge_equal=True):
    """Sign runs, over the event, of the contact polynomial ``kind`` (see
    :mod:`exactgrasp.parts.branch`) for an event with at least one arc:
    driven by the upper arc's parameter, else by the lower arc's.  The
    partner of an arc may be a vertex or, for ``kind = "dprime"``, a
    circular arc (its centre)."""
    u, l = e.upper, e.lower
    if u.is_arc:
        A = u.feature
        lo, hi = ordered_pair(u.t_start, u.t_end)
        t_from = u.t_start if e.start == u.start else A.param_at(e.start, lo, hi)
        t_to = u.t_end if e.end == u.end else A.param_at(e.end, lo, hi)
        if l.is_arc:
            partner = branch.ArcPartner(l.feature, l.t_start, l.t_end, same_direction=False, kind=kind)
        else:
            partner = _point_partner(l.feature, kind)
        return branch.sign_runs(A, t_from, t_to, e.start, e.end, partner, merge_equal=merge_equal)
    # upper vertex, lower arc: drive by the lower arc's parameter
    B = l.feature
    lo, hi = ordered_pair(l.t_start, l.t_end)
    s_from = l.t_start if e.start.plus_pi() == l.start else B.param_at(e.start.plus_pi(), lo, hi)
    s_to = l.t_end if e.end.plus_pi() == l.end else B.param_at(e.end.plus_pi(), lo, hi)
    partner = _point_partner(u.feature, kind)
    return branch.sign_runs(B, s_from, s_to, e.start, e.end, partner, flip=True, merge_equal=merge_equal)


def ordered_pair(a, b):
    return (a, b) if a < b else (b, a)


def slope_runs(hull: Hull, events=None):
    """The sign of d'(theta) as maximal runs ``(start, end, sign)`` covering
    S^1 in increasing theta (sign in {-1, 0, 1}; 0 means d is constant)."""
    events = contact_events(hull) if events is None else events
    if hull.is_polygon and all(p.feature.h is not None for p in hull.pieces):
        runs = _integer_polygon_runs(events)
    else:
        runs = []
        for e in events:
            for r in _event_runs(e):
                if r[0] == r[1]:
                    continue
                if runs and runs[-1][2] == r[2]:
                    runs[-1] = (runs[-1][0], r[1], r[2])
                else:
                    runs.append(r)
    if len(runs) > 1 and runs[0][2] == runs[-1][2]:
        last = runs.pop()
        runs[0] = (last[0], runs[0][1], last[2])
    return runs


def _integer_polygon_runs(events):
    """slope_runs for a polygon with rational vertices: the two integer cross
    products per event (as in _vv_runs, _vv_pieces inlined), runs merged on
    the fly."""
    starts, signs = [], []
    ps, pg = starts.append, signs.append
    last = 2  # sign of the run in progress (2: none yet)
    onew, O = Orientation.__new__, Orientation
    for e in events:
        a, b, u, l = e
        X1, Y1, Z1 = u.feature.h
        X2, Y2, Z2 = l.feature.h
        dx, dy = X1 * Z2 - X2 * Z1, Y1 * Z2 - Y2 * Z1
        # d' = cross(p - q, n) at both ends, up to the factor 1/(Z1 Z2) > 0
        if dx * a.x - dy * a.y > 0:
            if dx * b.x - dy * b.y < 0:
                # one sign change, where p - q is vertical: a local maximum of d
                g = gcd(dx, dy)
                star = onew(O)
                if g == 1:
                    star.x, star.y = dy, dx
                else:
                    star.x, star.y = dy // g, dx // g
                star._canon = star._pi = None
                if last != 1:
                    ps(a)
                    pg(1)
                ps(star)
                pg(-1)
                last = -1
            elif last != 1:
                ps(a)
                pg(1)
                last = 1
        elif last != -1:
            ps(a)
            pg(-1)
            last = -1
    if not starts:
        return []
    ends = starts[1:]
    ends.append(events[-1].end)
    return list(zip(starts, ends, signs))


# ------------------------------------------------------------ display only

def diameter_float(hull: Hull, thetas, samples_per_arc: int = 400):
    """d(theta) in floats at the given angles (radians), for plots only."""
    pts = []
    for item in hull.boundary():
        if item[0] == "vertex":
            pts.append((float(item[1][0]), float(item[1][1])))
        elif item[0] == "circle":
            pts += item[1].sample_float(samples_per_arc)
        else:
            _, g, ta, tb = item
            a, b = float(ta), float(tb)
            for k in range(samples_per_arc + 1):
                pts.append(g.arc.point_float(a + (b - a) * k / samples_per_arc))
    out = []
    for th in thetas:
        s, c = math.sin(th), math.cos(th)
        ys = [x * s + y * c for x, y in pts]
        out.append(max(ys) - min(ys))
    return out
