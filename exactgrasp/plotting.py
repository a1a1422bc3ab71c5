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

Angles follow CONVENTIONS.md: theta is the counter-clockwise rotation of the
part relative to the gripper, whose jaws are parallel to the x-axis.
"""
from __future__ import annotations

import math
import os
import textwrap
from typing import NamedTuple

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Polygon, Rectangle
from matplotlib.ticker import MultipleLocator

__all__ = ["plot_grasp", "plot_part", "part_outline", "gamma_segments", "SUPPORTED_FORMATS"]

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

def part_outline(hull, samples_per_arc: int = 120):
    """The hull boundary as float points for drawing.

    Returns ``(outline, arcs, vertices, segments)``: ``outline`` is the closed
    counter-clockwise polyline (segments are straight, arcs sampled),
    ``arcs`` a list of sampled polylines, one per arc piece, ``vertices`` the
    hull vertices and ``segments`` the straight sides as point pairs.
    """
    outline, arcs, vertices, ends = [], [], [], []
    for item in hull.boundary():
        if item[0] == "vertex":
            p = (float(item[1][0]), float(item[1][1]))
            outline.append(p)
            vertices.append(p)
            ends.append((p, p))
        else:
            _, geom, t_from, t_to = item
            a, b = float(t_from), float(t_to)
            pts = [geom.arc.point_float(a + (b - a) * k / samples_per_arc) for k in range(samples_per_arc + 1)]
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


def _rotate(points, theta):
    c, s = math.cos(theta), math.sin(theta)
    return [(c * x - s * y, s * x + c * y) for x, y in points]


def gamma_segments(gamma):
    """Unwrapped display geometry of a step-ramp function over [0, 360] degrees.

    Returns a list of :class:`Segment` ``(kind, x0, x1, y0, y1, fixed,
    closed_start, open_end)`` with ``x`` the initial orientation and ``y`` the
    final one, in degrees.  Values are unwrapped so that Gamma is monotone: on
    a piece starting at ``s`` the value lies in ``[s, s + 360)``; the piece
    that wraps past 360 is drawn a second time shifted by -360.  ``fixed`` is
    the unwrapped fixed point of a step (None for a ramp).  Segments are
    clipped to [0, 360]; ``closed_start``/``open_end`` say whether the
    segment's ends are the piece's own (left-closed, right-open) ends rather
    than clipping points.
    """
    out = []
    for p in gamma.pieces:
        s = p.start.degrees()
        e = s + p.measure_degrees()
        if p.kind == "step":
            # offset of the fixed point inside the step, from exact arithmetic
            off = 0.0 if p.fixed == p.start else (p.fixed - p.start).degrees()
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


def _degree_axis(axis, major=90, minor=45):
    axis.set_major_locator(MultipleLocator(major))
    axis.set_minor_locator(MultipleLocator(minor))
    axis.set_major_formatter(lambda v, _pos: f"{v:g}\u00b0")


def _draw_part(ax, hull, title="part at \u03b8 = 0\u00b0 between the jaws", jaws=True, theta=0.0):
    outline, arcs, vertices, segments = part_outline(hull)
    if theta:
        outline, vertices = _rotate(outline, theta), _rotate(vertices, theta)
        arcs = [_rotate(a, theta) for a in arcs]
    xs = [p[0] for p in outline]
    ys = [p[1] for p in outline]
    xmin, xmax, ymin, ymax = min(xs), max(xs), min(ys), max(ys)
    size = max(xmax - xmin, ymax - ymin)
    ax.add_patch(Polygon(outline, closed=True, facecolor=_PART_FILL, edgecolor=_PART_EDGE,
                         linewidth=1.4, joinstyle="round", zorder=2))
    for a in arcs:
        ax.plot([p[0] for p in a], [p[1] for p in a], color=_ARC, linewidth=2.2,
                solid_capstyle="round", zorder=3)
    if vertices:
        ax.plot([p[0] for p in vertices], [p[1] for p in vertices], linestyle="none",
                marker="o", markersize=4.2, color=_INK, zorder=4)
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
        ax.text(xmax + 0.75 * pad, (ymax + ymin) / 2, f"d = {ymax - ymin:.4g}", rotation=90,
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


def _draw_gamma(ax, gamma):
    segs = gamma_segments(gamma)
    ax.plot([0, 360], [0, 360], linestyle=(0, (1.2, 2.2)), color=_INK, linewidth=1.0, zorder=1,
            label="45\u00b0 line (\u0393(\u03b8) = \u03b8)")
    ys = [0.0, 360.0]
    fixed = set()
    for sg in segs:
        color = _STEP if sg.kind == "step" else _RAMP
        ax.plot([sg.x0, sg.x1], [sg.y0, sg.y1], color=color, linewidth=2.2, solid_capstyle="butt", zorder=3)
        ys += [sg.y0, sg.y1]
        if sg.fixed is not None and sg.x0 - 1e-9 <= sg.fixed <= sg.x1 + 1e-9:
            fixed.add(round(sg.fixed, 9))
    # left-closed, right-open: filled dot at the left end, open at the right
    for sg in segs:
        color = _STEP if sg.kind == "step" else _RAMP
        if sg.open_end:
            ax.plot([sg.x1], [sg.y1], marker="o", markersize=5.5, markerfacecolor="white", markeredgecolor=color,
                    markeredgewidth=1.4, linestyle="none", zorder=4, clip_on=False)
        if sg.closed_start:
            ax.plot([sg.x0], [sg.y0], marker="o", markersize=5.5, color=color, linestyle="none", zorder=5,
                    clip_on=False)
    # faint jump connectors make the monotone staircase easy to read
    for a, b in zip(segs, segs[1:]):
        if abs(a.x1 - b.x0) < 1e-9 and abs(a.y1 - b.y0) > 1e-9:
            ax.plot([a.x1, a.x1], [a.y1, b.y0], color="#c7ccd4", linewidth=0.9, linestyle="--", zorder=0.5)
    fx = sorted(fixed)
    if fx:
        ax.plot(fx, fx, linestyle="none", marker="D", markersize=6.5, markerfacecolor=_MIN,
                markeredgecolor="white", markeredgewidth=0.9, zorder=6, clip_on=False)
    lo, hi = min(ys), max(ys)
    ax.set_xlim(0, 360)
    ax.set_ylim(min(lo, 0.0) - 12, max(hi, 360.0) + 12)
    _degree_axis(ax.xaxis)
    _degree_axis(ax.yaxis)
    ax.grid(True, which="major", color=_GRID, linewidth=0.7)
    ax.grid(True, which="minor", color=_GRID, linewidth=0.4, alpha=0.6)
    ax.set_axisbelow(True)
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


def _title(name, rest):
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
        fig.suptitle(title if title is not None else _title(name, _summary(gamma)),
                     fontsize=12.5, fontweight="bold", color=_INK)
        _save(fig, path, format)


def plot_part(hull, path, gamma=None, events=None, title=None, format=None):
    """Draw a part and its diameter function d(theta) over [0, 360) degrees.

    The contact-event boundaries (where the feature touching a jaw changes)
    are faint vertical lines; local minima of d (the fixed points of the grasp
    function's steps) and local maxima (boundaries between pieces) are
    marked; ramps (d constant) are shaded.  ``gamma`` and ``events`` are
    computed from the hull when not given.
    """
    import matplotlib

    from .mechanics import contact_events, diameter_float, grasp_function

    if gamma is None:
        gamma = grasp_function(hull)
    if events is None:
        events = contact_events(hull)
    n = 1441
    thetas = [2 * math.pi * k / (n - 1) for k in range(n)]
    d = diameter_float(hull, thetas)
    deg = [math.degrees(t) for t in thetas]

    def d_at(deg_value):
        return diameter_float(hull, [math.radians(deg_value)])[0]

    with matplotlib.rc_context(_STYLE):
        fig = _new_figure(11.5, 4.9)
        axp, ax = fig.subplots(1, 2, width_ratios=[0.8, 1.35])
        _draw_part(axp, hull, title="part as its file draws it (\u03b8 = 0\u00b0)", jaws=False)
        for p in gamma.pieces:
            if p.kind == "ramp":
                s = p.start.degrees()
                e = s + p.measure_degrees()
                for shift in (0.0, -360.0):
                    lo, hi = max(s + shift, 0.0), min(e + shift, 360.0)
                    if hi > lo:
                        ax.axvspan(lo, hi, color=_RAMP, alpha=0.08, linewidth=0, zorder=0)
        for i, e in enumerate(events):
            ax.axvline(e.start.degrees(), color=_EVENT, linewidth=0.7, alpha=0.55, zorder=0.5,
                       linestyle="-")
        ax.plot(deg, d, color=_STEP, linewidth=2.0, zorder=3)
        fixed = [p.fixed for p in gamma.pieces if p.kind == "step"]
        mins = sorted({round(f.degrees(), 9) for f in fixed})
        maxs = []
        if len(gamma.pieces) > 1:
            for p in gamma.pieces:
                if any(p.start == f for f in fixed):
                    continue
                maxs.append(p.start.degrees())
        maxs = sorted(set(round(m, 9) for m in maxs))
        # both ends of the axis show the same orientation
        mins = mins + [360.0] if mins and mins[0] == 0.0 else mins
        maxs = maxs + [360.0] if maxs and maxs[0] == 0.0 else maxs
        if mins:
            ax.plot(mins, [d_at(m) for m in mins], linestyle="none", marker="v", markersize=7,
                    color=_MIN, markeredgecolor="white", markeredgewidth=0.8, zorder=5, clip_on=False)
        if maxs:
            ax.plot(maxs, [d_at(m) for m in maxs], linestyle="none", marker="^", markersize=7,
                    color=_MAX, markeredgecolor="white", markeredgewidth=0.8, zorder=5, clip_on=False)
        lo, hi = min(d), max(d)
        span = max(hi - lo, 1e-6 * max(1.0, hi))
        ax.set_ylim(lo - 0.12 * span, hi + 0.18 * span)
        ax.set_xlim(0, 360)
        _degree_axis(ax.xaxis, 45, 15)
        ax.grid(True, axis="y", color=_GRID, linewidth=0.7)
        ax.set_axisbelow(True)
        ax.set_xlabel("orientation \u03b8 of the part")
        ax.set_ylabel("jaw distance d(\u03b8)")
        ax.set_title("diameter function d (period 180\u00b0)")
        handles = [
            Line2D([], [], color=_STEP, linewidth=2.0, label="d(\u03b8)"),
            Line2D([], [], color=_EVENT, linewidth=0.8, label="contact event"),
            Line2D([], [], color=_MIN, marker="v", markersize=7, linestyle="none", label="local min (stable)"),
            Line2D([], [], color=_MAX, marker="^", markersize=7, linestyle="none", label="local max"),
        ]
        if any(p.kind == "ramp" for p in gamma.pieces):
            handles.append(Rectangle((0, 0), 1, 1, color=_RAMP, alpha=0.15, label="ramp (d constant)"))
        ax.legend(handles=handles, loc="upper center", ncol=len(handles), bbox_to_anchor=(0.5, -0.13),
                  handlelength=1.5, columnspacing=1.0, fontsize=8)
        name = getattr(hull, "name", "part")
        fig.suptitle(title if title is not None else _title(name, f"{len(events)} contact events, {_summary(gamma)}"),
                     fontsize=12.5, fontweight="bold", color=_INK)
        _save(fig, path, format)
