"""Plots of parts, diameter functions and grasp functions (display only).

Everything here turns exact results into floats for drawing; no decision is
taken on a float.  Figures are drawn with matplotlib's Agg canvas directly
(no pyplot, no window, no global backend switch), so the module is safe in
scripts, tests and servers.

* :func:`plot_grasp` -- the paper's Figure 2 (Rao & Goldberg 1994, section
  1.1): Gamma(theta) against theta on the left, with steps, ramps, the dotted
  45 degree line, fixed points and left-closed/right-open markers; the part at
  theta = 0 between the jaws on the right.
* :func:`plot_part` -- the part on the left, the diameter function d(theta)
  on the right with the contact-event boundaries and the local extrema.
* :func:`plot_friction_cones` -- the paper's Figure 3: the part at one
  orientation between the jaws, the friction cones at both contacts and the
  segment joining them; whether the configuration is frictional is decided
  exactly by the library (``F.contains``), never from the drawing.
* :func:`plot_friction_map` -- the paper's Figures 8 and 11: a friction grasp
  map (Gamma_d, or Gamma_1 and Gamma_2) over the zero-friction Gamma, with the
  frictional orientations F shaded and drawn as thick lines below the theta
  axis; the part on the right.

Angles follow docs/conventions.md: theta is the counter-clockwise rotation of the
part relative to the gripper, whose jaws are parallel to the x-axis.
"""
from __future__ import annotations

import math
import os
import textwrap
from typing import NamedTuple

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.collections import LineCollection, PolyCollection
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Polygon, Rectangle, Wedge
from matplotlib.ticker import MultipleLocator

from .numbers import ccw_between

__all__ = ["plot_grasp", "plot_part", "plot_friction_cones", "plot_friction_map", "part_outline",
           "gamma_segments", "frictional_spans", "diameter_samples", "SUPPORTED_FORMATS"]

DPI = 150

# a quiet palette (colour-blind safe)
_INK = "#1f2933"
_STEP = "#1f5fa8"
_RAMP = "#d1495b"
_PART_FILL = "#dbe7f3"
_PART_EDGE = "#1f2933"
_ARC = "#1f5fa8"
_JAW = "#6b7280"
_CONTACT = "#d1495b"
_GRID = "#e5e7eb"
_EVENT = "#9ca3af"
_MIN = "#2a9d55"
_MAX = "#e07a1f"

_STYLE = {
    "font.size": 9.5,
    "axes.titlesize": 11,
    "axes.labelsize": 10,
    "axes.edgecolor": "#4b5563",
    "axes.linewidth": 0.8,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "xtick.color": "#374151",
    "ytick.color": "#374151",
    "xtick.direction": "out",
    "ytick.direction": "out",
    "legend.frameon": False,
    "legend.fontsize": 8.5,
}

SUPPORTED_FORMATS = tuple(sorted(FigureCanvasAgg(Figure()).get_supported_filetypes()))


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
    from .display import display_scale, scaled_arc_point, scaled_circle_points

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


def _span(a, b, full=False):
    """(start, end) in degrees of the ccw arc [a, b) for drawing: end =
    start + measure, the measure taken from the two correctly rounded end
    degrees (the slow correctly rounded measure only when they coincide:
    the arc is then a hair long or a hair short of a full turn)."""
    s = a.degrees()
    if full:
        return s, s + 360.0
    m = (b.degrees() - s) % 360.0
    if m == 0.0:
        from .numbers.orientation import display_measure_degrees

        m = display_measure_degrees(a, b)
    return s, s + m


def _rotate(points, theta):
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
        s, e = _span(p.start, p.end, p.full)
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

def _new_figure(width, height):
    fig = Figure(figsize=(width, height), dpi=DPI, layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def _gamma_axes(ax, ys):
    """Limits, degree ticks and grid of a Gamma-against-theta panel."""
    lo, hi = min(ys), max(ys)
    ax.set_xlim(0, 360)
    ax.set_ylim(min(lo, 0.0) - 12, max(hi, 360.0) + 12)
    _degree_axis(ax.xaxis)
    _degree_axis(ax.yaxis)
    ax.grid(True, which="major", color=_GRID, linewidth=0.7)
    ax.grid(True, which="minor", color=_GRID, linewidth=0.4, alpha=0.6)
    ax.set_axisbelow(True)


def _degree_axis(axis, major=90, minor=45):
    axis.set_major_locator(MultipleLocator(major))
    axis.set_minor_locator(MultipleLocator(minor))
    axis.set_major_formatter(lambda v, _pos: f"{v:g}\u00b0")


def _draw_part(ax, hull, title="part at \u03b8 = 0\u00b0 between the jaws", jaws=True, theta=0.0):
    from .display import display_scale

    scale = display_scale(hull)
    outline, arcs, vertices, segments = part_outline(hull)
    if theta:
        outline, vertices = _rotate(outline, theta), _rotate(vertices, theta)
        arcs = [_rotate(a, theta) for a in arcs]
    xs = [p[0] for p in outline]
    ys = [p[1] for p in outline]
    xmin, xmax, ymin, ymax = min(xs), max(xs), min(ys), max(ys)
    size = max(xmax - xmin, ymax - ymin)
    # add_artist, not add_patch: the limits are set below, and computing a
    # patch's data limits walks every vertex through matplotlib's Bezier code
    ax.add_artist(Polygon(outline, closed=True, facecolor=_PART_FILL, edgecolor=_PART_EDGE,
                          linewidth=1.4, joinstyle="round", zorder=2))
    if arcs:
        ax.add_collection(LineCollection(arcs, colors=_ARC, linewidths=2.2, capstyle="round", zorder=3))
    if vertices:
        ax.plot([p[0] for p in vertices], [p[1] for p in vertices], linestyle="none",
                marker="o", markersize=4.2 if len(vertices) <= 200 else 1.2, color=_INK, zorder=4)
    # the part frame origin (the centre of rotation of theta)
    ax.plot([0], [0], marker="+", markersize=8, color=_INK, alpha=0.55, zorder=4)
    pad = 0.18 * size
    thick = 0.07 * size
    if jaws:
        x0, x1 = xmin - pad, xmax + pad
        ax.add_patch(Rectangle((x0, ymax), x1 - x0, thick, facecolor=_JAW, edgecolor="none", zorder=1))
        ax.add_patch(Rectangle((x0, ymin - thick), x1 - x0, thick, facecolor=_JAW, edgecolor="none", zorder=1))
        ax.plot([x0, x1], [ymax, ymax], color=_INK, linewidth=1.0, zorder=1.5)
        ax.plot([x0, x1], [ymin, ymin], color=_INK, linewidth=1.0, zorder=1.5)
        tol = 1e-9 * max(1.0, size)
        for level in (ymax, ymin):
            touch = [p for p in outline if abs(p[1] - level) <= tol]
            if touch:
                tx = [p[0] for p in touch]
                ax.plot([min(tx), max(tx)], [level, level], color=_CONTACT, linewidth=3,
                        solid_capstyle="round", zorder=5)
                ax.plot([min(tx), max(tx)], [level, level], linestyle="none", marker="o",
                        markersize=4.5, color=_CONTACT, zorder=5)
        ax.annotate("", xy=(xmax + 0.6 * pad, ymax), xytext=(xmax + 0.6 * pad, ymin),
                    arrowprops=dict(arrowstyle="<->", color=_INK, linewidth=0.8, shrinkA=0, shrinkB=0))
        ax.text(xmax + 0.75 * pad, (ymax + ymin) / 2, f"d = {ymax - ymin:.4g}{scale.unit()}", rotation=90,
                va="center", ha="left", fontsize=8.5, color=_INK)
        ax.text(x0, ymax + thick * 1.3, "jaw", fontsize=8, color=_JAW, va="bottom")
        ax.text(x0, ymin - thick * 1.3, "jaw", fontsize=8, color=_JAW, va="top")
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
        ax.text(0.0, 0.99, scale.label(), transform=ax.transAxes, fontsize=8.5, color=_INK, va="top", ha="left")
    handles = []
    if segments:
        handles.append(Line2D([], [], color=_PART_EDGE, linewidth=1.4, label="segment"))
    if arcs:
        handles.append(Line2D([], [], color=_ARC, linewidth=2.2, label="arc"))
    if vertices:
        handles.append(Line2D([], [], color=_INK, marker="o", markersize=4.2, linestyle="none", label="vertex"))
    if jaws:
        handles.append(Line2D([], [], color=_CONTACT, marker="o", markersize=4.5, linewidth=3, label="contact"))
    ax.legend(handles=handles, loc="lower center", ncol=len(handles), bbox_to_anchor=(0.5, -0.08),
              handlelength=1.6, columnspacing=1.2)


def _draw_segments(ax, segs, step_color, ramp_color, linewidth=2.2, alpha=1.0, zorder=3, markers=True,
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


def _draw_gamma(ax, gamma):
    segs = gamma_segments(gamma)
    ax.plot([0, 360], [0, 360], linestyle=(0, (1.2, 2.2)), color=_INK, linewidth=1.0, zorder=1,
            label="45\u00b0 line (\u0393(\u03b8) = \u03b8)")
    ys = [0.0, 360.0] + _draw_segments(ax, segs, _STEP, _RAMP)
    fixed = set()
    for sg in segs:
        if sg.fixed is not None and sg.x0 - 1e-9 <= sg.fixed <= sg.x1 + 1e-9:
            fixed.add(round(sg.fixed, 9))
    fx = sorted(fixed)
    if fx:
        ax.plot(fx, fx, linestyle="none", marker="D", markersize=6.5 if len(fx) <= 200 else 3.0,
                markerfacecolor=_MIN, markeredgecolor="white", markeredgewidth=0.9 if len(fx) <= 200 else 0.3,
                zorder=6, clip_on=False)
    _gamma_axes(ax, ys)
    ax.set_xlabel("initial orientation \u03b8")
    ax.set_ylabel("final orientation \u0393(\u03b8)  (unwrapped)")
    kinds = {sg.kind for sg in segs}
    handles = []
    if "step" in kinds:
        handles.append(Line2D([], [], color=_STEP, linewidth=2.2, label="step"))
    if "ramp" in kinds:
        handles.append(Line2D([], [], color=_RAMP, linewidth=2.2, label="ramp"))
    handles.append(Line2D([], [], color=_INK, linestyle=(0, (1.2, 2.2)), linewidth=1.0, label="45\u00b0 line"))
    if fx:
        handles.append(Line2D([], [], color=_MIN, marker="D", markersize=6, markeredgecolor="white",
                              linestyle="none", label="fixed point"))
    if any(sg.closed_start or sg.open_end for sg in segs):
        handles += [
            Line2D([], [], color=_INK, marker="o", markersize=5, linestyle="none", label="closed end"),
            Line2D([], [], color=_INK, marker="o", markersize=5, markerfacecolor="white", linestyle="none",
                   label="open end"),
        ]
    ax.legend(handles=handles, loc="upper left", ncol=2, handlelength=1.6, columnspacing=1.0)


def _save(fig, path, format=None):
    if format is None and isinstance(path, (str, os.PathLike)):
        ext = os.path.splitext(os.fspath(path))[1].lstrip(".").lower()
        format = ext or "png"
    fig.savefig(path, dpi=DPI, format=format, facecolor="white")


def _clean(text):
    """Text that every font back end can take: characters that cannot be
    encoded (a lone surrogate in a part name, say) become backslash escapes."""
    return str(text).encode("utf-8", "backslashreplace").decode("utf-8")


def _title(name, rest):
    name = _clean(name)
    text = f"{name}: {rest}"
    if len(text) <= 72:
        return text
    return textwrap.fill(name, 90) + "\n" + rest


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

    with matplotlib.rc_context(_STYLE):
        fig = _new_figure(10.5, 5.2)
        ax, axp = fig.subplots(1, 2, width_ratios=[1.2, 1.0])
        _draw_gamma(ax, gamma)
        ax.set_title("zero-friction grasp function \u0393")
        ax.set_aspect("equal", adjustable="box")
        _draw_part(axp, hull)
        name = getattr(hull, "name", "part")
        fig.suptitle(_clean(title) if title is not None else _title(name, _summary(gamma)),
                     fontsize=12.5, fontweight="bold", color=_INK)
        _save(fig, path, format)


def _piece_points(piece, samples, scale=None):
    """Float points of one support piece (display): the vertex, or
    ``samples + 1`` points of the arc over the piece's parameter range, after
    the exact display ``scale`` (:mod:`exactgrasp.display`)."""
    from .display import DisplayScale, scaled_arc_point, scaled_circle_points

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
        from .mechanics import contact_events

        events = contact_events(hull)
    from .display import display_scale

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

    from .mechanics import contact_events, grasp_function

    say = progress or (lambda _text: None)
    if gamma is None:
        say("grasp function")
        gamma = grasp_function(hull)
    if events is None:
        say("contact events")
        events = contact_events(hull)
    say("drawing")
    with matplotlib.rc_context(_STYLE):
        fig = _new_figure(11.5, 4.9)
        axp, ax = fig.subplots(1, 2, width_ratios=[0.8, 1.35])
        _draw_part(axp, hull, title="part as its file draws it (\u03b8 = 0\u00b0)", jaws=False)
        ramps = []
        for p in gamma.pieces:
            if p.kind == "ramp":
                s, e = _span(p.start, p.end, p.full)
                for shift in (0.0, -360.0):
                    lo, hi = max(s + shift, 0.0), min(e + shift, 360.0)
                    if hi > lo:
                        ramps.append((lo, hi))
        _vspans(ax, ramps, color=_RAMP, alpha=0.08, zorder=0)
        ev_deg = [e.start.degrees() for e in events]
        many = len(ev_deg) > 360
        ax.add_collection(LineCollection([((x, 0.0), (x, 0.035 if many else 1.0)) for x in ev_deg],
                                         colors=_EVENT, linewidths=0.3 if many else 0.7, alpha=0.55,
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
        ax.plot(deg, d, color=_STEP, linewidth=2.0 if len(events) <= 2000 else 1.2, zorder=3)
        ms = 7 if len(mins) + len(maxs) <= 400 else 2.5
        if mins:
            ax.plot(mins, [at[m] for m in mins], linestyle="none", marker="v", markersize=ms,
                    color=_MIN, markeredgecolor="white", markeredgewidth=0.8 if ms > 3 else 0.2, zorder=5,
                    clip_on=False)
        if maxs:
            ax.plot(maxs, [at[m] for m in maxs], linestyle="none", marker="^", markersize=ms,
                    color=_MAX, markeredgecolor="white", markeredgewidth=0.8 if ms > 3 else 0.2, zorder=5,
                    clip_on=False)
        d = list(d)
        lo, hi = min(d), max(d)
        span = max(hi - lo, 1e-6 * max(1.0, hi))
        ax.set_ylim(lo - 0.12 * span, hi + 0.18 * span)
        ax.set_xlim(0, 360)
        _degree_axis(ax.xaxis, 45, 15)
        ax.grid(True, axis="y", color=_GRID, linewidth=0.7)
        ax.set_axisbelow(True)
        ax.set_xlabel("orientation \u03b8 of the part")
        from .display import display_scale

        unit = display_scale(hull)
        ax.set_ylabel("jaw distance d(\u03b8)" + (f"  (units of $10^{{{-unit.exponent}}}$)" if unit.scaled else ""))
        ax.set_title("diameter function d (period 180\u00b0)")
        handles = [
            Line2D([], [], color=_STEP, linewidth=2.0, label="d(\u03b8)"),
            Line2D([], [], color=_EVENT, linewidth=0.8, label="contact event"),
            Line2D([], [], color=_MIN, marker="v", markersize=7, linestyle="none", label="local min (stable)"),
            Line2D([], [], color=_MAX, marker="^", markersize=7, linestyle="none", label="local max"),
        ]
        if ramps:
            handles.append(Rectangle((0, 0), 1, 1, color=_RAMP, alpha=0.15, label="ramp (d constant)"))
        ax.legend(handles=handles, loc="upper center", ncol=len(handles), bbox_to_anchor=(0.5, -0.13),
                  handlelength=1.5, columnspacing=1.0, fontsize=8)
        name = getattr(hull, "name", "part")
        fig.suptitle(_clean(title) if title is not None else _title(name, f"{len(events)} contact events, {_summary(gamma)}"),
                     fontsize=12.5, fontweight="bold", color=_INK)
        say("writing the image")
        _save(fig, path, format)


# ------------------------------------------------------------------ friction

_FRIC = "#2a9d55"          # the frictional orientations F
_GAMMA0 = "#8b95a3"        # the zero-friction Gamma under a friction map
_UPPER = "#e07a1f"         # Gamma_1 = max of the outcomes
_LOWER = "#1f5fa8"         # Gamma_2 = min of the outcomes
_BAND = "#b9a7d6"          # the range of outcomes between Gamma_2 and Gamma_1
_CONE = "#f2b134"
_SEG_OK = "#2a9d55"
_SEG_NO = "#d1495b"


def frictional_spans(F):
    """The frictional set F as float spans ``(lo, hi)`` of [0, 360] degrees
    (display only), in increasing order; an arc across 0 degrees is split in
    two.  Each span is an *open* arc of F (clipping points at 0 and 360
    excepted)."""
    if F.full:
        return [(0.0, 360.0)]
    out = []
    for a, b in F.intervals:
        s, e = _span(a, b, a == b)
        for shift in (0.0, -360.0):
            lo, hi = max(s + shift, 0.0), min(e + shift, 360.0)
            if hi > lo:
                out.append((lo, hi))
    return sorted(out)


def _vspans(ax, spans, color, alpha, zorder):
    """Vertical bands over x-ranges, as one collection (x in data, y over the
    whole axes)."""
    if spans:
        ax.add_collection(PolyCollection([[(lo, 0), (hi, 0), (hi, 1), (lo, 1)] for lo, hi in spans],
                                         facecolors=color, alpha=alpha, linewidths=0, zorder=zorder,
                                         transform=ax.get_xaxis_transform()), autolim=False)


def _closure_flags(F, points):
    """``(b, F.closure_contains(b))`` for every b, decided exactly; floats
    only choose which few intervals of F to test (the neighbours of b in the
    order of their float starts), so the cost is O((n + m) log m), not the
    O(n m) of asking ``closure_contains`` point by point.  Display only."""
    import bisect

    if F.full or not F.intervals:
        return [(b, bool(F.full)) for b in points]
    ivs = sorted(F.intervals, key=lambda ab: ab[0].degrees())
    starts = [a.degrees() for a, _ in ivs]
    m = len(ivs)
    out = []
    for b in points:
        i = bisect.bisect_right(starts, b.degrees())
        cands = {(i + d) % m for d in (-2, -1, 0, 1)} if m > 4 else range(m)
        out.append((b, any(ccw_between(ivs[k][0], b, ivs[k][1]) or b == ivs[k][1] for k in cands)))
    return out


def _mu_text(mu) -> str:
    from fractions import Fraction

    from .display import display_float

    q = Fraction(mu)
    return str(q) if q.denominator == 1 else f"{q} = {display_float(q):g}"


def _draw_f_strip(ax, F, theta_deg=None, label="F"):
    """The frictional orientations as thick lines on a strip below a theta
    axis (the paper's Figure 11(b)); open ends are hollow circles."""
    spans = frictional_spans(F)
    if spans:
        ax.add_collection(LineCollection([((lo, 0), (hi, 0)) for lo, hi in spans], colors=_FRIC, linewidths=6,
                                         capstyle="butt", zorder=2))
    if not F.full:
        ends = [x for lo, hi in spans for x in (lo, hi) if 0.0 < x < 360.0]
        if ends:
            small = len(ends) > 200
            ax.plot(ends, [0] * len(ends), marker="o", markersize=2.5 if small else 5.5, markerfacecolor="white",
                    markeredgecolor=_FRIC, markeredgewidth=0.6 if small else 1.4, linestyle="none", zorder=3)
    ax.axhline(0, color=_GRID, linewidth=1.0, zorder=1)
    if theta_deg is not None:
        ax.plot([theta_deg], [0], marker="v", markersize=8, color=_INK, linestyle="none", zorder=4,
                clip_on=False, transform=ax.transData)
        ha = "left" if theta_deg < 25 else ("right" if theta_deg > 335 else "center")
        ax.annotate(f"\u03b8 = {theta_deg:.4g}\u00b0", (theta_deg, 0), xytext=(0, 7), textcoords="offset points",
                    ha=ha, va="bottom", fontsize=8, color=_INK)
    ax.set_xlim(0, 360)
    ax.set_ylim(-1, 1)
    ax.set_yticks([0])
    ax.set_yticklabels([label])
    ax.tick_params(axis="y", length=0, labelsize=9, labelcolor=_FRIC)
    for side in ("left", "top", "right"):
        ax.spines[side].set_visible(False)
    _degree_axis(ax.xaxis)


def _draw_map(ax, fn, step_color, ramp_color, linewidth=2.2, alpha=1.0, zorder=3, markers=True):
    """Draw one step-ramp function (unwrapped); returns its y values."""
    return _draw_segments(ax, gamma_segments(fn), step_color, ramp_color, linewidth=linewidth, alpha=alpha,
                          zorder=zorder, markers=markers, markersize=5)


def _values_at(segs, xs):
    """The unwrapped values of :func:`gamma_segments` output at the sorted
    abscissae ``xs`` (display), by one sweep; None where no segment holds x."""
    out, k, n = [], 0, len(segs)
    for x in xs:
        while k < n and not (x < segs[k].x1 or (x == segs[k].x1 == 360.0)):
            k += 1
        j = k
        # segments are sorted by x0 and do not overlap: the first one not
        # ending before x holds x when it starts at or before x
        if j < n and segs[j].x0 <= x:
            sg = segs[j]
            out.append(sg.y0 if sg.kind == "step" else x)
        else:
            out.append(None)
    return out


def plot_friction_map(hull, gamma, F, maps, path, title=None, format=None, band=None, map_title=None):
    """Draw friction grasp maps in the style of the paper's Figures 8, 11, 12.

    Parameters
    ----------
    hull : Hull
        The part (drawn on the right at theta = 0 between the jaws).
    gamma : StepRampFunction
        The zero-friction grasp function, drawn dotted in grey.
    F : FrictionalSet
        The frictional orientations: shaded as vertical bands and drawn as
        thick lines on a strip below the theta axis (Figure 11(b)).
    maps : dict[str, StepRampFunction]
        Label -> map.  One map (Gamma_d) is drawn like Figure 2 (steps blue,
        ramps red); two maps (Gamma_1, Gamma_2, in that order) are drawn in
        orange and blue.  An empty dict draws Gamma itself over F.
    path : str, path-like or binary file
        Where to write the image (format from the extension unless given).
    band : bool, optional
        Shade the range between two maps (the outcomes of the
        non-deterministic map lie between Gamma_2 and Gamma_1); default: when
        exactly two maps are given.
    title, map_title : str, optional
        Figure title and the title over the maps.

    The fixed points of Gamma are marked on the 45 degree line: filled when
    they are not in the closure of F, hollow red when friction can disturb
    them (Theorem 3); both decided exactly with ``F.closure_contains``.

    References
    ----------
    Rao & Goldberg (1994), sections 2 and 3.3, Figures 8, 11 and 12.
    """
    import matplotlib

    items = list(maps.items())
    if band is None:
        band = len(items) == 2
    with matplotlib.rc_context(_STYLE):
        fig = _new_figure(11.5, 5.9)
        ax, axp = fig.subplots(1, 2, width_ratios=[1.35, 0.75])
        spans = frictional_spans(F)
        _vspans(ax, spans, color=_FRIC, alpha=0.10, zorder=0)
        ax.plot([0, 360], [0, 360], linestyle=(0, (1.2, 2.2)), color=_INK, linewidth=1.0, zorder=1)
        ys = [0.0, 360.0]
        handles = []
        if items:
            g_segs = gamma_segments(gamma)
            if g_segs:
                ax.add_collection(LineCollection([((sg.x0, sg.y0), (sg.x1, sg.y1)) for sg in g_segs],
                                                 colors=_GAMMA0, linewidths=1.8, linestyles=(0, (1.0, 1.8)),
                                                 zorder=1.5))
            for sg in g_segs:
                ys += (sg.y0, sg.y1)
            handles.append(Line2D([], [], color=_GAMMA0, linewidth=1.8, linestyle=(0, (1.0, 1.8)),
                                  label="\u0393 (zero friction)"))
        if band and len(items) == 2:
            sa, sb = gamma_segments(items[0][1]), gamma_segments(items[1][1])
            xs = sorted({k * 0.05 for k in range(7201)} | {x for sg in sa + sb for x in (sg.x0, sg.x1)})
            hi_v = _values_at(sa, xs)
            lo_v = _values_at(sb, xs)
            ok = [(x, a, b) for x, a, b in zip(xs, hi_v, lo_v) if a is not None and b is not None]
            ax.fill_between([o[0] for o in ok], [min(o[1], o[2]) for o in ok], [max(o[1], o[2]) for o in ok],
                            color=_BAND, alpha=0.45, linewidth=0, zorder=1.2)
            handles.append(Rectangle((0, 0), 1, 1, color=_BAND, alpha=0.6, label="outcomes lie in between"))
        if len(items) == 1:
            label, fn = items[0]
            ys += _draw_map(ax, fn, _STEP, _RAMP)
            kinds = {p.kind for p in fn.pieces}
            if "step" in kinds:
                handles.append(Line2D([], [], color=_STEP, linewidth=2.2, label=f"{label}: step"))
            if "ramp" in kinds:
                handles.append(Line2D([], [], color=_RAMP, linewidth=2.2, label=f"{label}: ramp"))
        elif items:
            styles = [(_UPPER, 4.4, 0.55, 3.0), (_LOWER, 1.9, 1.0, 3.5)]
            for k, (label, fn) in enumerate(items):
                color, lw, alpha, z = styles[k % len(styles)]
                ys += _draw_map(ax, fn, color, color, linewidth=lw, alpha=alpha, zorder=z)
                handles.append(Line2D([], [], color=color, linewidth=lw, alpha=alpha, label=label))
        else:
            ys += _draw_map(ax, gamma, _STEP, _RAMP)
            handles.append(Line2D([], [], color=_STEP, linewidth=2.2, label="\u0393 (zero friction): step"))
            if gamma.ramps():
                handles.append(Line2D([], [], color=_RAMP, linewidth=2.2, label="\u0393 (zero friction): ramp"))
        # fixed points of Gamma: disturbed by friction or not (exact test)
        calm, shaken = [], []
        for b, disturbed in _closure_flags(F, gamma.fixed_points()):
            (shaken if disturbed else calm).append(b.degrees())
        for xs_, style in ((calm, dict(markerfacecolor=_MIN, markeredgecolor="white")),
                           (shaken, dict(markerfacecolor="white", markeredgecolor=_SEG_NO))):
            pts = sorted(set(round(v, 9) for v in xs_))
            pts = pts + [360.0] if pts and pts[0] == 0.0 else pts
            if pts:
                big = len(pts) > 200
                ax.plot(pts, pts, linestyle="none", marker="D", markersize=3.0 if big else 6.5,
                        markeredgewidth=0.4 if big else 1.2, zorder=6, clip_on=False, **style)
        handles.append(Line2D([], [], color=_INK, linestyle=(0, (1.2, 2.2)), linewidth=1.0, label="45\u00b0 line"))
        handles.append(Rectangle((0, 0), 1, 1, color=_FRIC, alpha=0.25, label="frictional orientations F"))
        if calm:
            handles.append(Line2D([], [], marker="D", markersize=6, markerfacecolor=_MIN, markeredgecolor="white",
                                  linestyle="none", label="fixed point of \u0393, not frictional"))
        if shaken:
            handles.append(Line2D([], [], marker="D", markersize=6, markerfacecolor="white",
                                  markeredgecolor=_SEG_NO, markeredgewidth=1.2, linestyle="none",
                                  label="fixed point of \u0393 in cl F"))
        handles += [
            Line2D([], [], color=_INK, marker="o", markersize=5, linestyle="none", label="closed end"),
            Line2D([], [], color=_INK, marker="o", markersize=5, markerfacecolor="white", linestyle="none",
                   label="open end"),
        ]
        _gamma_axes(ax, ys)
        ax.set_aspect("equal", adjustable="box")
        ax.tick_params(axis="x", labelbottom=False)
        ax.set_ylabel("final orientation  (unwrapped)")
        ax.set_title(map_title if map_title is not None else
                     ("grasp map under friction" if items else "zero-friction \u0393 and the frictional set F"))
        ax.legend(handles=handles, loc="upper left", ncol=2, handlelength=1.6, columnspacing=1.0, fontsize=7.8)
        strip = ax.inset_axes([0.0, -0.085, 1.0, 0.06])
        _draw_f_strip(strip, F)
        strip.set_xlabel("initial orientation \u03b8")
        _draw_part(axp, hull)
        name = getattr(hull, "name", "part")
        mu = getattr(F, "mu", None)
        rest = f"\u03bc = {_mu_text(mu)}" if mu is not None else "friction"
        fig.suptitle(_clean(title) if title is not None else _title(name, rest), fontsize=12.5, fontweight="bold",
                     color=_INK)
        _save(fig, path, format)


def _flush(hull, th):
    """Does a straight side of the part rotated by th (radians) lie on a jaw?
    (Display only: it chooses a note, not a result.)"""
    outline, _, _, segments = part_outline(hull)
    ys = [p[1] for p in _rotate(outline, th)]
    top, bottom = max(ys), min(ys)
    tol = 1e-9 * max(1.0, top - bottom)
    for a, b in segments:
        (_, ya), (_, yb) = _rotate([a, b], th)
        if any(abs(ya - level) <= tol and abs(yb - level) <= tol for level in (top, bottom)):
            return True
    return False


def _event_at(events, theta):
    from .numbers import ccw_between

    for e in events:
        if ccw_between(e.start, theta, e.end):
            return e
    return events[0]  # pragma: no cover - events cover S^1


def plot_friction_cones(hull, theta, mu, path, title=None, format=None, F=None):
    """Draw a contact configuration with its friction cones (the paper's
    Figure 3).

    The part rotated by ``theta`` sits between the jaws; at both contacts a
    shaded wedge of half-angle alpha = atan(mu) about the jaw normal points
    into the part, and the segment joining the contacts is drawn.  The title
    says whether the configuration is frictional, decided exactly with
    ``F.contains(theta)`` (F = :func:`~exactgrasp.mechanics.frictional_orientations`),
    never from the drawing.  A strip below shows F over [0, 360) degrees with
    theta marked.

    Parameters
    ----------
    hull : Hull
    theta : Orientation
        The exact orientation of the part.
    mu : Fraction, int or str
        The friction coefficient, an exact rational >= 0.
    path : str, path-like or binary file
    F : FrictionalSet, optional
        F at this mu when already computed.

    References
    ----------
    Rao & Goldberg (1994), section 2, Figure 3 and equations (3), (4).
    """
    import matplotlib

    from .mechanics import contact_events, frictional_orientations
    from .mechanics.friction import _contact_points, parse_mu

    mu = parse_mu(mu)
    if F is None:
        F = frictional_orientations(hull, mu)
    frictional = F.contains(theta)
    p, q = _contact_points(_event_at(contact_events(hull), theta), theta)
    th = theta.radians()
    from .display import display_atan_degrees, display_scale

    scale = display_scale(hull)
    (px, py), (qx, qy) = _rotate([scale.point(p), scale.point(q)], th)
    alpha = display_atan_degrees(mu)
    name = getattr(hull, "name", "part")
    with matplotlib.rc_context(_STYLE):
        fig = _new_figure(7.8, 7.4)
        ax, strip = fig.subplots(2, 1, height_ratios=[1.0, 0.07])
        _draw_part(ax, hull, title="friction cones of half-angle \u03b1 = atan(\u03bc) about the jaw normals, "
                                   "pointing into the part", theta=th)
        ax.title.set_fontsize(9.5)
        d = py - qy
        reach = 0.55 * d
        for (cx, cy), axis in (((px, py), 270.0), ((qx, qy), 90.0)):
            if alpha > 0:
                ax.add_patch(Wedge((cx, cy), reach, axis - alpha, axis + alpha, facecolor=_CONE, alpha=0.32,
                                   edgecolor="none", zorder=6))
                ax.add_patch(Wedge((cx, cy), reach, axis - alpha, axis + alpha, facecolor="none",
                                   edgecolor="#b7791f", linewidth=1.0, zorder=6.1))
            ny = -1.0 if axis == 270.0 else 1.0
            ax.plot([cx, cx], [cy, cy + ny * reach * 1.08], color="#b7791f", linewidth=0.9,
                    linestyle=(0, (4, 3)), zorder=6.2)
        seg_color = _SEG_OK if frictional else _SEG_NO
        ax.plot([px, qx], [py, qy], color=seg_color, linewidth=2.4, zorder=7, solid_capstyle="round")
        ax.plot([px, qx], [py, qy], linestyle="none", marker="o", markersize=7, color=seg_color,
                markeredgecolor="white", markeredgewidth=1.0, zorder=8)
        phi = math.degrees(math.atan2(abs(px - qx), py - qy))
        note = (f"\u03b1 = atan(\u03bc) = {alpha:.3f}\u00b0 (cone half-angle)\n"
                f"segment to the jaw normal: \u03c6 = {phi:.3f}\u00b0")
        if _flush(hull, th):
            note += ("\nan edge lies flush on a jaw: the contacts shown are those of the\n"
                     "orientations just after \u03b8 (contact events are left-closed)")
        ax.text(0.02, 0.98, note, transform=ax.transAxes, ha="left", va="top", fontsize=8.5, color=_INK)
        handles = [
            Rectangle((0, 0), 1, 1, facecolor=_CONE, alpha=0.45, edgecolor="#b7791f", label="friction cone"),
            Line2D([], [], color=seg_color, linewidth=2.4, marker="o", markersize=6,
                   label="segment joining the contacts"),
            Line2D([], [], color="#b7791f", linewidth=0.9, linestyle=(0, (4, 3)), label="jaw normal"),
        ]
        leg = ax.get_legend()
        if leg is not None:  # the part's own legend, less its jaw contacts (drawn over here)
            extra = [h for h in leg.legend_handles if h.get_label() != "contact"]
            for h in extra:
                if h.get_label() == "segment":
                    h.set_label("straight side")
            leg.remove()
            handles = extra + handles
        ax.legend(handles=handles, loc="lower center", ncol=3, bbox_to_anchor=(0.5, -0.01), handlelength=1.6,
                  columnspacing=1.0, fontsize=8)
        _draw_f_strip(strip, F, theta.degrees())
        strip.set_xlabel(f"orientation \u03b8; thick: frictional orientations F at \u03bc = {_mu_text(mu)}")
        verdict = ("frictional: the open segment joining the contacts lies inside both cones"
                   if frictional else "not frictional: the segment joining the contacts leaves the cones")
        head = f"{name}, \u03bc = {_mu_text(mu)}, \u03b8 = {theta.degrees():.4f}\u00b0"
        if title is None:
            title, color = head + "\n" + verdict, (_SEG_OK if frictional else _SEG_NO)
        else:
            color = _INK
        fig.suptitle(_clean(title), fontsize=12, fontweight="bold", color=color)
        _save(fig, path, format)
