"""Plots of parts, diameter functions and grasp functions (display only).

Everything here turns exact results into floats for drawing; no decision is
taken on a float.  Figures are drawn on the house style of
:mod:`exactgrasp.plotting.style` (matplotlib's Agg canvas, no pyplot).

* :func:`plot_grasp` -- the paper's Figure 2 (Rao & Goldberg 1994, section
  1.1): Gamma(theta) against theta on the left, with steps, ramps, the dotted
  45 degree line, fixed points and left-closed/right-open markers; the part at
  theta = 0 between the jaws on the right.
* :func:`plot_part` -- the part on the left, the diameter function d(theta)
  on the right with the contact-event boundaries and the local extrema.

The building blocks (:func:`draw_part`, :func:`draw_segments`,
:func:`gamma_axes`, :func:`gamma_segments`, :func:`part_outline`) are shared
with the friction, duality and explorer figures.

Angles follow docs/conventions.md: theta is the counter-clockwise rotation of the
part relative to the gripper, whose jaws are parallel to the x-axis.
"""
from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from matplotlib.collections import LineCollection
from matplotlib.lines import Line2D
from matplotlib.patches import Polygon, Rectangle

from ..numbers import ccw_between
from .style import (ARC, CONTACT, EVENT, GRID, INK, JAW, MAX, MIN, PART_EDGE, PART_FILL, RAMP, STEP, STYLE,
                    clean, degree_axis, figure_title, new_figure, save, vspans)

__all__ = ["plot_grasp", "plot_part", "part_outline", "gamma_segments", "Segment", "diameter_samples",
           "draw_part", "draw_segments", "draw_gamma", "gamma_axes", "span_degrees", "rotate_points"]


# ------------------------------------------------------------ geometry (floats)

def part_outline(hull, samples_per_arc: int | None = None):
    """The hull boundary as float points for drawing.

    ``samples_per_arc`` defaults to 120, fewer when the hull has many arc
    pieces (about 24,000 sampled points in all, at least 8 per arc), so the
    outline stays linear in the size of the part.

    Returns ``(outline, arcs, vertices, segments)``: ``outline`` is the closed
    counter-clockwise polyline (segments are straight, arcs sampled),
    ``arcs`` a list of sampled polylines, one per arc piece, ``vertices`` the
    hull vertices and ``segments`` the straight sides as point pairs.
    """
    from ..display import display_scale, scaled_arc_point, scaled_circle_points

    outline, arcs, vertices, ends = [], [], [], []
    items = hull.boundary()
    scale = display_scale(hull)  # exact power of ten when the coordinates would overflow a float
    if samples_per_arc is None:
        n_arcs = sum(1 for item in items if item[0] != "vertex")
        samples_per_arc = max(8, min(120, 24000 // max(1, n_arcs)))
    for item in items:
        if item[0] == "vertex":
            p = scale.point(item[1])
            outline.append(p)
            vertices.append(p)
            ends.append((p, p))
        elif item[0] == "circle":
            pts = scaled_circle_points(item[1], scale, samples_per_arc)
            outline.extend(pts)
            arcs.append(pts)
            ends.append((pts[0], pts[-1]))
        else:
            _, geom, t_from, t_to = item
            a, b = float(t_from), float(t_to)
            pts = [scaled_arc_point(geom.arc, a + (b - a) * k / samples_per_arc, scale)
                   for k in range(samples_per_arc + 1)]
            outline.extend(pts)
            arcs.append(pts)
            ends.append((pts[0], pts[-1]))
    xs = [p[0] for p in outline] or [0.0]
    ys = [p[1] for p in outline] or [0.0]
    tol = 1e-9 * max(1.0, max(xs) - min(xs), max(ys) - min(ys))
    segments = []
    for (_, a), (b, _) in zip(ends, ends[1:] + ends[:1]):
        if math.hypot(a[0] - b[0], a[1] - b[1]) > tol:
            segments.append((a, b))
    return outline, arcs, vertices, segments


def span_degrees(a, b, full=False):
    """(start, end) in degrees of the ccw arc [a, b) for drawing: end =
    start + measure, the measure taken from the two correctly rounded end
    degrees (the slow correctly rounded measure only when they coincide:
    the arc is then a hair long or a hair short of a full turn)."""
    s = a.degrees()
    if full:
        return s, s + 360.0
    m = (b.degrees() - s) % 360.0
    if m == 0.0:
        from ..numbers.orientation import display_measure_degrees

        m = display_measure_degrees(a, b)
    return s, s + m


def rotate_points(points, theta):
    c, s = math.cos(theta), math.sin(theta)
    return [(c * x - s * y, s * x + c * y) for x, y in points]


def gamma_segments(gamma):
    """Unwrapped display geometry of a step-ramp function over [0, 360] degrees.

    Returns a list of :class:`Segment` ``(kind, x0, x1, y0, y1, fixed,
    closed_start, open_end)`` with ``x`` the initial orientation and ``y`` the
    final one, in degrees.  Values are unwrapped so that Gamma is monotone: on
    a piece starting at ``s`` a step's value lies in ``(s - 180, s + 180]``
    (the part turns by less than half a turn; a zero-friction step holds its
    fixed point, so its value is in ``[s, s + 180]``, while a friction map's
    step may send its piece backwards, to a point before its start); the
    piece that wraps past 360 is drawn a second time shifted by -360.  ``fixed`` is
    the unwrapped fixed point of a step (None for a ramp).  Segments are
    clipped to [0, 360]; ``closed_start``/``open_end`` say whether the
    segment's ends are the piece's own (left-closed, right-open) ends rather
    than clipping points.
    """
    out = []
    for p in gamma.pieces:
        s, e = span_degrees(p.start, p.end, p.full)
        if p.kind == "step":
            # offset of the fixed point from the step's start, signed: more
            # than half a turn forward is backward.  The side is decided
            # exactly by a comparison (no difference of angles is built),
            # the size is a float difference (display only).
            if p.fixed == p.start:
                off = 0.0
            else:
                off = (p.fixed.degrees() - s) % 360.0
                if ccw_between(p.start.plus_pi(), p.fixed, p.start) and not p.fixed == p.start.plus_pi():
                    off = off - 360.0 if off > 0.0 else 0.0
                elif off == 0.0:  # forward by less than a float can show near a full turn
                    off = 360.0
            f = s + off
        else:
            f = None
        for shift in (0.0, -360.0):
            x0, x1 = s + shift, e + shift
            lo, hi = max(x0, 0.0), min(x1, 360.0)
            if hi <= lo:
                continue
            own_start, own_end = lo == x0 and not p.full, hi == x1 and not p.full
            if p.kind == "step":
                out.append(Segment("step", lo, hi, f + shift, f + shift, f + shift, own_start, own_end))
            else:
                out.append(Segment("ramp", lo, hi, lo, hi, None, own_start, own_end))
    out.sort(key=lambda r: r.x0)
    return out


class Segment(NamedTuple):
    """One drawn piece of Gamma (see :func:`gamma_segments`)."""

    kind: str
    x0: float
    x1: float
    y0: float
    y1: float
    fixed: float | None
    closed_start: bool
    open_end: bool


# ------------------------------------------------------------------ drawing



def gamma_axes(ax, ys):
    """Limits, degree ticks and grid of a Gamma-against-theta panel."""
    lo, hi = min(ys), max(ys)
    ax.set_xlim(0, 360)
    ax.set_ylim(min(lo, 0.0) - 12, max(hi, 360.0) + 12)
    degree_axis(ax.xaxis)
    degree_axis(ax.yaxis)
    ax.grid(True, which="major", color=GRID, linewidth=0.7)
    ax.grid(True, which="minor", color=GRID, linewidth=0.4, alpha=0.6)
    ax.set_axisbelow(True)




def draw_part(ax, hull, title="part at \u03b8 = 0\u00b0 between the jaws", jaws=True, theta=0.0):
    from ..display import display_scale

    scale = display_scale(hull)
    outline, arcs, vertices, segments = part_outline(hull)
    if theta:
        outline, vertices = rotate_points(outline, theta), rotate_points(vertices, theta)
        arcs = [rotate_points(a, theta) for a in arcs]
    xs = [p[0] for p in outline]
    ys = [p[1] for p in outline]
    xmin, xmax, ymin, ymax = min(xs), max(xs), min(ys), max(ys)
    size = max(xmax - xmin, ymax - ymin)
    # add_artist, not add_patch: the limits are set below, and computing a
    # patch's data limits walks every vertex through matplotlib's Bezier code
    ax.add_artist(Polygon(outline, closed=True, facecolor=PART_FILL, edgecolor=PART_EDGE,
                          linewidth=1.4, joinstyle="round", zorder=2))
    if arcs:
        ax.add_collection(LineCollection(arcs, colors=ARC, linewidths=2.2, capstyle="round", zorder=3))
    if vertices:
        ax.plot([p[0] for p in vertices], [p[1] for p in vertices], linestyle="none",
                marker="o", markersize=4.2 if len(vertices) <= 200 else 1.2, color=INK, zorder=4)
    # the part frame origin (the centre of rotation of theta)
    ax.plot([0], [0], marker="+", markersize=8, color=INK, alpha=0.55, zorder=4)
    pad = 0.18 * size
    thick = 0.07 * size
    if jaws:
        x0, x1 = xmin - pad, xmax + pad
        ax.add_patch(Rectangle((x0, ymax), x1 - x0, thick, facecolor=JAW, edgecolor="none", zorder=1))
        ax.add_patch(Rectangle((x0, ymin - thick), x1 - x0, thick, facecolor=JAW, edgecolor="none", zorder=1))
        ax.plot([x0, x1], [ymax, ymax], color=INK, linewidth=1.0, zorder=1.5)
        ax.plot([x0, x1], [ymin, ymin], color=INK, linewidth=1.0, zorder=1.5)
        tol = 1e-9 * max(1.0, size)
        for level in (ymax, ymin):
            touch = [p for p in outline if abs(p[1] - level) <= tol]
            if touch:
                tx = [p[0] for p in touch]
                ax.plot([min(tx), max(tx)], [level, level], color=CONTACT, linewidth=3,
                        solid_capstyle="round", zorder=5)
                ax.plot([min(tx), max(tx)], [level, level], linestyle="none", marker="o",
                        markersize=4.5, color=CONTACT, zorder=5)
        ax.annotate("", xy=(xmax + 0.6 * pad, ymax), xytext=(xmax + 0.6 * pad, ymin),
                    arrowprops=dict(arrowstyle="<->", color=INK, linewidth=0.8, shrinkA=0, shrinkB=0))
        ax.text(xmax + 0.75 * pad, (ymax + ymin) / 2, f"d = {ymax - ymin:.4g}{scale.unit()}", rotation=90,
                va="center", ha="left", fontsize=8.5, color=INK)
        ax.text(x0, ymax + thick * 1.3, "jaw", fontsize=8, color=JAW, va="bottom")
        ax.text(x0, ymin - thick * 1.3, "jaw", fontsize=8, color=JAW, va="top")
        ax.set_xlim(x0 - 0.05 * size, x1 + 0.35 * pad)
        ax.set_ylim(ymin - thick - 0.25 * size, ymax + thick + 0.25 * size)
    else:
        ax.set_xlim(xmin - pad, xmax + pad)
        ax.set_ylim(ymin - pad, ymax + pad)
    ax.set_aspect("equal", adjustable="box")
    ax.set_xticks([])
    ax.set_yticks([])
    for side in ("left", "bottom", "top", "right"):
        ax.spines[side].set_visible(False)
    ax.set_title(title)
    if scale.scaled:  # drawn at an exact power-of-ten scale (exactgrasp.display)
        ax.text(0.0, 0.99, scale.label(), transform=ax.transAxes, fontsize=8.5, color=INK, va="top", ha="left")
    handles = []
    if segments:
        handles.append(Line2D([], [], color=PART_EDGE, linewidth=1.4, label="segment"))
    if arcs:
        handles.append(Line2D([], [], color=ARC, linewidth=2.2, label="arc"))
    if vertices:
        handles.append(Line2D([], [], color=INK, marker="o", markersize=4.2, linestyle="none", label="vertex"))
    if jaws:
        handles.append(Line2D([], [], color=CONTACT, marker="o", markersize=4.5, linewidth=3, label="contact"))
    ax.legend(handles=handles, loc="lower center", ncol=len(handles), bbox_to_anchor=(0.5, -0.08),
              handlelength=1.6, columnspacing=1.2)


def draw_segments(ax, segs, step_color, ramp_color, linewidth=2.2, alpha=1.0, zorder=3, markers=True,
                   markersize=5.5, connectors=True):
    """Draw :func:`gamma_segments` output with one line collection per kind
    and one marker artist per marker kind (linear in the number of pieces);
    returns the y values drawn."""
    ys = []
    for kind, color in (("step", step_color), ("ramp", ramp_color)):
        lines = [((sg.x0, sg.y0), (sg.x1, sg.y1)) for sg in segs if sg.kind == kind]
        if lines:
            ax.add_collection(LineCollection(lines, colors=color, linewidths=linewidth, alpha=alpha,
                                             capstyle="butt", zorder=zorder))
    for sg in segs:
        ys += (sg.y0, sg.y1)
    if markers:
        # left-closed, right-open: filled dot at the left end, open at the right
        small = len(segs) > 200
        ms = markersize * (0.55 if small else 1.0)
        for kind, color in (("step", step_color), ("ramp", ramp_color)):
            opened = [(sg.x1, sg.y1) for sg in segs if sg.kind == kind and sg.open_end]
            closed = [(sg.x0, sg.y0) for sg in segs if sg.kind == kind and sg.closed_start]
            if opened:
                ax.plot([q[0] for q in opened], [q[1] for q in opened], marker="o", markersize=ms,
                        markerfacecolor="white", markeredgecolor=color, markeredgewidth=1.4 if not small else 0.7,
                        linestyle="none", zorder=zorder + 0.6, clip_on=False)
            if closed:
                ax.plot([q[0] for q in closed], [q[1] for q in closed], marker="o", markersize=ms, color=color,
                        linestyle="none", zorder=zorder + 0.7, clip_on=False)
    if connectors:
        # faint jump connectors make the monotone staircase easy to read
        jumps = [((a.x1, a.y1), (a.x1, b.y0)) for a, b in zip(segs, segs[1:])
                 if abs(a.x1 - b.x0) < 1e-9 and abs(a.y1 - b.y0) > 1e-9]
        if jumps:
            ax.add_collection(LineCollection(jumps, colors="#c7ccd4", linewidths=0.9, linestyles="--", zorder=0.5))
    return ys


def draw_gamma(ax, gamma):
    segs = gamma_segments(gamma)
    ax.plot([0, 360], [0, 360], linestyle=(0, (1.2, 2.2)), color=INK, linewidth=1.0, zorder=1,
            label="45\u00b0 line (\u0393(\u03b8) = \u03b8)")
    ys = [0.0, 360.0] + draw_segments(ax, segs, STEP, RAMP)
    fixed = set()
    for sg in segs:
        if sg.fixed is not None and sg.x0 - 1e-9 <= sg.fixed <= sg.x1 + 1e-9:
            fixed.add(round(sg.fixed, 9))
    fx = sorted(fixed)
    if fx:
        ax.plot(fx, fx, linestyle="none", marker="D", markersize=6.5 if len(fx) <= 200 else 3.0,
                markerfacecolor=MIN, markeredgecolor="white", markeredgewidth=0.9 if len(fx) <= 200 else 0.3,
                zorder=6, clip_on=False)
    gamma_axes(ax, ys)
    ax.set_xlabel("initial orientation \u03b8")
    ax.set_ylabel("final orientation \u0393(\u03b8)  (unwrapped)")
    kinds = {sg.kind for sg in segs}
    handles = []
    if "step" in kinds:
        handles.append(Line2D([], [], color=STEP, linewidth=2.2, label="step"))
    if "ramp" in kinds:
        handles.append(Line2D([], [], color=RAMP, linewidth=2.2, label="ramp"))
    handles.append(Line2D([], [], color=INK, linestyle=(0, (1.2, 2.2)), linewidth=1.0, label="45\u00b0 line"))
    if fx:
        handles.append(Line2D([], [], color=MIN, marker="D", markersize=6, markeredgecolor="white",
                              linestyle="none", label="fixed point"))
    if any(sg.closed_start or sg.open_end for sg in segs):
        handles += [
            Line2D([], [], color=INK, marker="o", markersize=5, linestyle="none", label="closed end"),
            Line2D([], [], color=INK, marker="o", markersize=5, markerfacecolor="white", linestyle="none",
                   label="open end"),
        ]
    ax.legend(handles=handles, loc="upper left", ncol=2, handlelength=1.6, columnspacing=1.0)








def _summary(gamma):
    steps = sum(1 for p in gamma.pieces if p.kind == "step")
    ramps = len(gamma.pieces) - steps
    per = gamma.period_degrees()
    per_s = "any rotation" if per == 0.0 else f"{per:g}\u00b0"
    return f"{steps} step{'s' if steps != 1 else ''}, {ramps} ramp{'s' if ramps != 1 else ''}, period {per_s}"


def plot_grasp(hull, gamma, path, title=None, format=None):
    """Draw a grasp function in the style of the paper's Figure 2.

    Parameters
    ----------
    hull : Hull
        The part's exact convex hull (drawn on the right at theta = 0).
    gamma : StepRampFunction
        Its grasp function (drawn on the left, unwrapped to be monotone).
    path : str, path-like or binary file
        Where to write the image; the format follows the file name's
        extension (png when it has none) unless ``format`` is given.
    title : str, optional
        Figure title; default names the part.

    References
    ----------
    Rao & Goldberg (1994), section 1.1 and Figure 2.
    """
    import matplotlib

    with matplotlib.rc_context(STYLE):
        fig = new_figure(10.5, 5.2)
        ax, axp = fig.subplots(1, 2, width_ratios=[1.2, 1.0])
        draw_gamma(ax, gamma)
        ax.set_title("zero-friction grasp function \u0393")
        ax.set_aspect("equal", adjustable="box")
        draw_part(axp, hull)
        name = getattr(hull, "name", "part")
        fig.suptitle(clean(title) if title is not None else figure_title(name, _summary(gamma)),
                     fontsize=12.5, fontweight="bold", color=INK)
        save(fig, path, format)


def _piece_points(piece, samples, scale=None):
    """Float points of one support piece (display): the vertex, or
    ``samples + 1`` points of the arc over the piece's parameter range, after
    the exact display ``scale`` (:mod:`exactgrasp.display`)."""
    from ..display import DisplayScale, scaled_arc_point, scaled_circle_points

    scale = scale or DisplayScale(0)
    if getattr(piece.feature, "is_circle", False):
        return np.array(scaled_circle_points(piece.feature, scale, samples))
    if not piece.is_arc:
        return np.array([scale.point(piece.feature.point)])
    a, b = float(piece.t_start), float(piece.t_end)
    arc = piece.feature.arc
    return np.array([scaled_arc_point(arc, a + (b - a) * k / samples, scale) for k in range(samples + 1)])


def diameter_samples(hull, degrees, events=None, samples_per_arc: int = 64):
    """d(theta) in floats at the given angles (degrees in [0, 360]), for
    plots only, by one sweep over the contact events.

    The angles are sorted, then each is matched to the contact event holding
    it by a single pass over the events (in increasing theta); on the event
    d = max y of the upper feature - min y of the lower feature of the part
    rotated by theta (one point for a vertex, ``samples_per_arc + 1`` points
    for an arc).  The cost is O(n + m log m) for n events and m angles, not
    the O(n m) of evaluating the whole part at every angle.
    """
    if events is None:
        from ..mechanics import contact_events

        events = contact_events(hull)
    from ..display import display_scale

    scale = display_scale(hull)  # d is drawn in the part outline's units
    q = np.asarray(degrees, dtype=float)
    out = np.empty(len(q))
    if not len(q):
        return out
    order = np.argsort(q, kind="stable")
    qs = q[order]
    starts = np.array([e.start.degrees() for e in events])
    # event k holds [starts[k], starts[k + 1]); before starts[0] (and from
    # the last start on) the last event, which wraps past 360
    idx = np.searchsorted(starts, qs, side="right") - 1
    idx[idx < 0] = len(events) - 1
    cache = {}

    def pts(piece):
        key = id(piece)
        got = cache.get(key)
        if got is None:
            got = cache[key] = _piece_points(piece, samples_per_arc, scale)
        return got

    vals = np.empty(len(qs))
    bounds = np.flatnonzero(np.diff(idx)) + 1
    for lo, hi in zip(np.r_[0, bounds], np.r_[bounds, len(qs)]):
        e = events[idx[lo]]
        th = np.radians(qs[lo:hi])
        sc = np.vstack((np.sin(th), np.cos(th)))  # y of a rotated point = x sin + y cos
        up = (pts(e.upper) @ sc).max(axis=0)
        down = (pts(e.lower) @ sc).min(axis=0)
        vals[lo:hi] = up - down
    out[order] = vals
    return out


def plot_part(hull, path, gamma=None, events=None, title=None, format=None, progress=None):
    """Draw a part and its diameter function d(theta) over [0, 360) degrees.

    The contact-event boundaries (where the feature touching a jaw changes)
    are faint vertical lines (ticks along the axis when there are many);
    local minima of d (the fixed points of the grasp function's steps) and
    local maxima (boundaries between pieces) are marked; ramps (d constant)
    are shaded.  ``gamma`` and ``events`` are computed from the hull when not
    given.  Linear in the size of the part: d is sampled on a fixed grid by
    :func:`diameter_samples`, and every family of marks is one artist.
    ``progress``, when given, is called with a short text before each stage.
    """
    import matplotlib

    from ..mechanics import contact_events, grasp_function

    say = progress or (lambda _text: None)
    if gamma is None:
        say("grasp function")
        gamma = grasp_function(hull)
    if events is None:
        say("contact events")
        events = contact_events(hull)
    say("drawing")
    with matplotlib.rc_context(STYLE):
        fig = new_figure(11.5, 4.9)
        axp, ax = fig.subplots(1, 2, width_ratios=[0.8, 1.35])
        draw_part(axp, hull, title="part as its file draws it (\u03b8 = 0\u00b0)", jaws=False)
        ramps = []
        for p in gamma.pieces:
            if p.kind == "ramp":
                s, e = span_degrees(p.start, p.end, p.full)
                for shift in (0.0, -360.0):
                    lo, hi = max(s + shift, 0.0), min(e + shift, 360.0)
                    if hi > lo:
                        ramps.append((lo, hi))
        vspans(ax, ramps, color=RAMP, alpha=0.08, zorder=0)
        ev_deg = [e.start.degrees() for e in events]
        many = len(ev_deg) > 360
        ax.add_collection(LineCollection([((x, 0.0), (x, 0.035 if many else 1.0)) for x in ev_deg],
                                         colors=EVENT, linewidths=0.3 if many else 0.7, alpha=0.55,
                                         zorder=0.5, transform=ax.get_xaxis_transform()), autolim=False)
        fixed = [p.fixed for p in gamma.pieces if p.kind == "step"]
        mins = sorted({round(f.degrees(), 9) for f in fixed})
        maxs = []
        pcs = gamma.pieces
        if len(pcs) > 1:
            # a piece start is a local maximum unless it is a fixed point; a
            # fixed point lies in the closure of its own step, so only the
            # piece itself and the one before it can have it (exact tests)
            for k, p in enumerate(pcs):
                prev = pcs[k - 1]
                if (p.kind == "step" and p.fixed == p.start) or (prev.kind == "step" and prev.fixed == p.start):
                    continue
                maxs.append(p.start.degrees())
        maxs = sorted(set(round(m, 9) for m in maxs))
        # both ends of the axis show the same orientation
        mins = mins + [360.0] if mins and mins[0] == 0.0 else mins
        maxs = maxs + [360.0] if maxs and maxs[0] == 0.0 else maxs
        # d on a fixed grid and at every extremum (so that the curve passes
        # through the marks), all in one sweep over the events
        say("sampling d(theta)")
        grid = 2881
        deg = sorted({360.0 * k / (grid - 1) for k in range(grid)} | set(mins) | set(maxs))
        d = diameter_samples(hull, deg, events)
        at = dict(zip(deg, d))
        ax.plot(deg, d, color=STEP, linewidth=2.0 if len(events) <= 2000 else 1.2, zorder=3)
        ms = 7 if len(mins) + len(maxs) <= 400 else 2.5
        if mins:
            ax.plot(mins, [at[m] for m in mins], linestyle="none", marker="v", markersize=ms,
                    color=MIN, markeredgecolor="white", markeredgewidth=0.8 if ms > 3 else 0.2, zorder=5,
                    clip_on=False)
        if maxs:
            ax.plot(maxs, [at[m] for m in maxs], linestyle="none", marker="^", markersize=ms,
                    color=MAX, markeredgecolor="white", markeredgewidth=0.8 if ms > 3 else 0.2, zorder=5,
                    clip_on=False)
        d = list(d)
        lo, hi = min(d), max(d)
        span = max(hi - lo, 1e-6 * max(1.0, hi))
        ax.set_ylim(lo - 0.12 * span, hi + 0.18 * span)
        ax.set_xlim(0, 360)
        degree_axis(ax.xaxis, 45, 15)
        ax.grid(True, axis="y", color=GRID, linewidth=0.7)
        ax.set_axisbelow(True)
        ax.set_xlabel("orientation \u03b8 of the part")
        from ..display import display_scale

        unit = display_scale(hull)
        ax.set_ylabel("jaw distance d(\u03b8)" + (f"  (units of $10^{{{-unit.exponent}}}$)" if unit.scaled else ""))
        ax.set_title("diameter function d (period 180\u00b0)")
        handles = [
            Line2D([], [], color=STEP, linewidth=2.0, label="d(\u03b8)"),
            Line2D([], [], color=EVENT, linewidth=0.8, label="contact event"),
            Line2D([], [], color=MIN, marker="v", markersize=7, linestyle="none", label="local min (stable)"),
            Line2D([], [], color=MAX, marker="^", markersize=7, linestyle="none", label="local max"),
        ]
        if ramps:
            handles.append(Rectangle((0, 0), 1, 1, color=RAMP, alpha=0.15, label="ramp (d constant)"))
        ax.legend(handles=handles, loc="upper center", ncol=len(handles), bbox_to_anchor=(0.5, -0.13),
                  handlelength=1.5, columnspacing=1.0, fontsize=8)
        name = getattr(hull, "name", "part")
        fig.suptitle(clean(title) if title is not None else figure_title(name, f"{len(events)} contact events, {_summary(gamma)}"),
                     fontsize=12.5, fontweight="bold", color=INK)
        say("writing the image")
        save(fig, path, format)


