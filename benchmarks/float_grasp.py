"""Plain float64 re-implementation of exactgrasp's polygon grasp pipeline.

For benchmarking only: it follows the exact pipeline step by step so the two
can be timed side by side and their outputs compared,

* ``point_hull``        -> Andrew's monotone chain (``exactgrasp.parts.hull.point_hull``)
* ``polygon_envelope``  -> edge normal angles ``atan2(e_y, -e_x)``, vertex i on
                           ``[theta_i, theta_{i-1})`` (``hull.polygon_envelope``)
* ``contact_events``    -> cyclic linear merge of the envelope with itself
                           shifted by pi (``mechanics.diameter.contact_events``)
* ``vv_runs``           -> sign of d' = cross(p - q, n) at both ends of an
                           event, zero crossing ``atan2(dx, dy)`` (``diameter._vv_runs``)
* ``slope_runs``        -> run merging, cyclic (``diameter.slope_runs``)
* ``grasp_from_runs``   -> steps/ramps from the runs (``mechanics.grasp.grasp_from_runs``)

Pure Python floats, no numpy.  Angles are radians in [0, 2 pi).  Where the
exact code tests equality of two orientations this code uses an absolute
tolerance ``EPS`` (radians); signs of d' within a relative ``EPS`` of zero
count as zero.  These tolerances make it a *sanity check*, not a decision
procedure: nothing here is certified.
"""
from __future__ import annotations

from math import atan2, cos, sin, pi

__all__ = ["grasp_float", "point_hull", "polygon_envelope", "contact_events",
           "slope_runs", "grasp_from_runs", "EPS"]

TWO_PI = 2.0 * pi
EPS = 1e-12


def _norm(a: float) -> float:
    """An angle in [0, 2 pi)."""
    if a < 0.0:
        a += TWO_PI
    if a >= TWO_PI:
        a -= TWO_PI
    return a


def _plus_pi(a: float) -> float:
    return a + pi if a < pi else a - pi


# ------------------------------------------------------------------ hull

def point_hull(points):
    """Strict convex hull, counter-clockwise (Andrew's monotone chain)."""
    pts = sorted(set(points))
    if len(pts) < 3:
        raise ValueError("need at least three points")

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0.0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0.0:
            upper.pop()
        upper.append(p)
    hull = lower[:-1] + upper[:-1]
    if len(hull) < 3:
        raise ValueError("zero area")
    return hull


def polygon_envelope(verts):
    """Pieces ``(start, end, vertex)`` in increasing theta: edge i is flush
    with the upper jaw at theta_i = atan2(e_y, -e_x); vertex i touches the
    upper jaw on [theta_i, theta_{i-1})."""
    n = len(verts)
    th = []
    for i in range(n):
        (ax, ay), (bx, by) = verts[i], verts[(i + 1) % n]
        th.append(_norm(atan2(by - ay, -(bx - ax))))
    return [(th[i], th[i - 1], verts[i]) for i in range(n - 1, -1, -1)]


# --------------------------------------------------------------- events

def _rotate_min(items):
    k = min(range(len(items)), key=lambda i: items[i][0])
    return items[k:] + items[:k]


def contact_events(pieces):
    """Events ``(start, end, upper_vertex, lower_vertex)`` in increasing
    theta covering S^1 once (linear merge of two cyclically sorted lists)."""
    up = _rotate_min([(p[0], p[2], 0) for p in pieces])
    lo = _rotate_min([(_plus_pi(p[0]), p[2], 1) for p in pieces])
    merged = []
    i = j = 0
    nu, nl = len(up), len(lo)
    while i < nu or j < nl:
        # exact: take the upper entry unless lo[j] < up[i]
        if j >= nl or (i < nu and not lo[j][0] < up[i][0] - EPS):
            merged.append(up[i]); i += 1
        else:
            merged.append(lo[j]); j += 1
    cur_u, cur_l = up[-1][1], lo[-1][1]
    events = []
    n = len(merged)
    k = 0
    while k < n:
        b = merged[k][0]
        while k < n and abs(merged[k][0] - b) <= EPS:
            if merged[k][2] == 0:
                cur_u = merged[k][1]
            else:
                cur_l = merged[k][1]
            k += 1
        nxt = merged[k][0] if k < n else merged[0][0]
        events.append((b, nxt, cur_u, cur_l))
    return events


def _sgn(v: float, scale: float) -> int:
    if v > EPS * scale:
        return 1
    if v < -EPS * scale:
        return -1
    return 0


def vv_runs(a, b, p, q):
    """Sign runs of d'(theta) = dx cos(theta) - dy sin(theta) on [a, b)."""
    dx, dy = p[0] - q[0], p[1] - q[1]
    scale = abs(dx) + abs(dy)
    sa = _sgn(dx * cos(a) - dy * sin(a), scale)
    sb = _sgn(dx * cos(b) - dy * sin(b), scale)
    if sa > 0 and sb < 0:
        star = _norm(atan2(dx, dy))
        return [(a, star, 1), (star, b, -1)]
    if sa <= 0:
        return [(a, b, -1)]
    return [(a, b, 1)]


def slope_runs(events):
    runs = []
    for (a, b, p, q) in events:
        for r in vv_runs(a, b, p, q):
            if abs(r[0] - r[1]) <= EPS:
                continue
            if runs and runs[-1][2] == r[2]:
                runs[-1] = (runs[-1][0], r[1], r[2])
            else:
                runs.append(r)
    if len(runs) > 1 and runs[0][2] == runs[-1][2]:
        last = runs.pop()
        runs[0] = (last[0], runs[0][1], last[2])
    return runs


# ---------------------------------------------------------------- steps

def grasp_from_runs(runs):
    """Pieces ``(kind, start, end, fixed)``, rotated so the smallest start
    comes first (as ``StepRampFunction`` does)."""
    if len(runs) == 1:
        s, e, sign = runs[0]
        return [("ramp", s, s, None)]
    pieces = []
    for s, e, sign in runs:
        if sign == 0:
            pieces.append(("ramp", s, e, None))
            continue
        target = e if sign < 0 else s
        if pieces and pieces[-1][0] == "step" and pieces[-1][3] == target:
            prev = pieces.pop()
            pieces.append(("step", prev[1], e, target))
        else:
            pieces.append(("step", s, e, target))
    if len(pieces) > 1 and pieces[0][0] == "step" and pieces[-1][0] == "step" and pieces[0][3] == pieces[-1][3]:
        last = pieces.pop()
        pieces[0] = ("step", last[1], pieces[0][2], last[3])
    k = min(range(len(pieces)), key=lambda i: pieces[i][1])
    return pieces[k:] + pieces[:k]


def grasp_float(points):
    """The whole pipeline on float points: list of ``(kind, start, end, fixed)``
    with angles in radians."""
    env = polygon_envelope(point_hull(points))
    return grasp_from_runs(slope_runs(contact_events(env)))
