"""Duality figures in the style of the paper's Figures 6 and 8 (display only).

* :func:`plot_dual` -- the part, the polygon Q' (its ramps rotated into
  steps) and the GP part Q side by side (arcs bold, the centre O marked), and
  the shared grasp function below: the input Gamma (steps blue, ramps red)
  with the dual's own computed zero-friction grasp function over it.
* :func:`plot_symmetral` -- Figure 6's first step: the part A, its central
  symmetral B = (A - A)/2 and their shared grasp function.

Rao & Goldberg (1994), section 4.  Drawn on the house style of
:mod:`exactgrasp.plotting.style` with matplotlib's object-oriented API (no
pyplot, no global back-end switch); floats only for drawing.
"""
from __future__ import annotations

from matplotlib.collections import LineCollection
from matplotlib.lines import Line2D

from .grasp import draw_gamma, draw_part, gamma_segments
from .style import GAMMA0, INK, PART_EDGE, SEG_NO, STYLE, clean, figure_title, new_figure, save

__all__ = ["plot_dual", "plot_symmetral"]


def _mark_centre(ax):
    ax.plot([0], [0], marker="+", markersize=11, markeredgewidth=1.6, color=SEG_NO, zorder=8)
    ax.annotate("O", (0, 0), textcoords="offset points", xytext=(5, 5), color=SEG_NO, fontsize=9, zorder=8)


def _draw_polygon(ax, points, title):
    """Q': a closed dotted polygon with its vertices (no arcs)."""
    if points:
        xs = [p[0] for p in points] + [points[0][0]]
        ys = [p[1] for p in points] + [points[0][1]]
        ax.fill(xs, ys, color="#eef2f7", zorder=1)
        ax.plot(xs, ys, color=PART_EDGE, linewidth=1.2, linestyle=(0, (1.5, 1.5)), zorder=2)
        ax.plot(xs[:-1], ys[:-1], linestyle="none", marker="o", markersize=3.2 if len(points) <= 200 else 1.0,
                color=INK, zorder=3)
        span = max(max(xs) - min(xs), max(ys) - min(ys)) or 1.0
        ax.set_xlim(min(xs) - 0.12 * span, max(xs) + 0.12 * span)
        ax.set_ylim(min(ys) - 0.12 * span, max(ys) + 0.12 * span)
    ax.set_aspect("equal", adjustable="box")
    ax.set_xticks([])
    ax.set_yticks([])
    for side in ("left", "bottom", "top", "right"):
        ax.spines[side].set_visible(False)
    ax.set_title(title)


def _overlay(ax, fn, label):
    """A second grasp function drawn thin and dashed over the first one (the
    dual's computed function over the input: equal exactly when verified)."""
    segs = gamma_segments(fn)
    if segs:
        ax.add_collection(LineCollection([((s.x0, s.y0), (s.x1, s.y1)) for s in segs], colors=GAMMA0,
                                         linewidths=1.1, linestyles=(0, (3.0, 2.0)), zorder=4))
    leg = ax.get_legend()
    handles = list(leg.legend_handles) if leg is not None else []
    if leg is not None:
        leg.remove()
    handles.append(Line2D([], [], color=GAMMA0, linewidth=1.1, linestyle=(0, (3.0, 2.0)), label=label))
    ax.legend(handles=handles, loc="upper left", ncol=2, handlelength=1.8, columnspacing=1.0, fontsize=7.8)


def plot_dual(result, out, format="png", part_hull=None, title=None):
    """Write the figure for a :class:`~exactgrasp.duality.DualResult` to
    ``out`` (path or binary file object).

    ``part_hull`` (the part whose Gamma_d the input is) is drawn on the left
    when given; ``title`` defaults to the part's name and the construction.
    """
    import matplotlib

    from ..parts.hull import convex_hull

    panels = (1 if part_hull is not None else 0) + 2
    with matplotlib.rc_context(STYLE):
        fig = new_figure(3.9 * panels + 0.6, 8.2)
        gs = fig.add_gridspec(2, panels, height_ratios=[1.0, 1.05])
        col = 0
        if part_hull is not None:
            draw_part(fig.add_subplot(gs[0, col]), part_hull, title="the part", jaws=False)
            col += 1
        qp = result.chain.polygon_float() if result.chain is not None else []
        ax = fig.add_subplot(gs[0, col])
        _draw_polygon(ax, qp, "Q' (ramps rotated into steps)" if result.construction != "arc-chain"
                      else "Q with its arcs straightened (chords)")
        _mark_centre(ax)
        col += 1
        ax = fig.add_subplot(gs[0, col])
        if result.part_spec is not None:
            draw_part(ax, convex_hull(result.part_spec), title=f"Q: the GP part ({result.construction})", jaws=False)
        else:
            _draw_polygon(ax, [], f"Q: the GP part ({result.construction})")
        _mark_centre(ax)
        ax = fig.add_subplot(gs[1, :])
        draw_gamma(ax, result.gamma)
        if result.gamma_dual is not None:
            _overlay(ax, result.gamma_dual, "zero-friction \u0393 of Q (computed)")
        ax.set_title("shared grasp function" + (" (verified exactly)" if result.verified else ""))
        if title is None:
            name = getattr(part_hull, "name", None) or getattr(result.part_spec, "name", None) or "dual"
            title = figure_title(name, f"dual GP part ({result.construction})")
        fig.suptitle(clean(title), fontsize=12.5, fontweight="bold", color=INK)
        save(fig, out, format)


def plot_symmetral(hull_a, hull_b, gamma, out, format="png", title=None):
    """Figure 6's first step: the part A, its central symmetral B = (A - A)/2
    (circular arcs bold, the centre of symmetry O marked) and their shared
    zero-friction grasp function.  Writes to ``out`` (path or binary file)."""
    import matplotlib

    with matplotlib.rc_context(STYLE):
        fig = new_figure(9.0, 8.6)
        gs = fig.add_gridspec(2, 2, height_ratios=[1.0, 1.1])
        draw_part(fig.add_subplot(gs[0, 0]), hull_a, title=f"A: {clean(hull_a.name)}", jaws=False)
        ax = fig.add_subplot(gs[0, 1])
        draw_part(ax, hull_b, title="B = (A \u2212 A)/2", jaws=False)
        _mark_centre(ax)
        ax = fig.add_subplot(gs[1, :])
        draw_gamma(ax, gamma)
        ax.set_title("the grasp function of A and of B (equal exactly)")
        fig.suptitle(clean(title) if title is not None else figure_title(hull_a.name, "central symmetral"),
                     fontsize=12.5, fontweight="bold", color=INK)
        save(fig, out, format)
