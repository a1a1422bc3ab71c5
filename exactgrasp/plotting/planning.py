"""Plots of a plan (display only): traces like the paper's Figures 9 and 10 --
the part between the jaws after each squeeze for several initial
orientations -- and the state (the set of possible orientations) shrinking
step by step.  Every orientation drawn is computed exactly by the library
(the starts are simple rational directions near the degrees shown) and only
then turned into floats.
"""
from __future__ import annotations

import math

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from ..numbers import Orientation
from ..planning.nice import nice_direction
from .style import PART_EDGE, PART_FILL, clean

__all__ = ["plot_plan", "trace_starts", "trace_orientations", "plot_frontier"]

DPI = 110


def _outline(hull, samples=60):
    from ..plotting import part_outline  # one float conversion for every plot (exactgrasp.display)

    return part_outline(hull, samples)[0]


def _rot(pts, th):
    c, s = math.cos(th), math.sin(th)
    return [(c * x - s * y, s * x + c * y) for x, y in pts]


def trace_starts(degrees=(0, 30, 60, 75, 135)):
    """Exact starts near the given degrees (Figure 10 uses 0, 30, 60, 75, 135):
    the simplest rational direction within a quarter degree."""
    out = []
    for d in degrees:
        lo, hi = math.radians(d - 0.25), math.radians(d + 0.25)
        from fractions import Fraction
        a = Orientation(Fraction(math.cos(lo)).limit_denominator(10 ** 6), Fraction(math.sin(lo)).limit_denominator(10 ** 6))
        b = Orientation(Fraction(math.cos(hi)).limit_denominator(10 ** 6), Fraction(math.sin(hi)).limit_denominator(10 ** 6))
        out.append(nice_direction(a, b))
    return out


def trace_orientations(amap, psi, actions):
    """World orientations after each squeeze (deterministic maps; for a
    non-deterministic map the adversary's Gamma_1 = max outcome)."""
    g = amap.g if amap.deterministic else amap.nmap.upper
    seq = [psi]
    for phi in actions:
        psi = g(psi - phi) + phi
        seq.append(psi)
    return seq


def plot_plan(hull, result, path, title=None, format=None, starts=None):
    """Draw a feasible :class:`~exactgrasp.planning.PlanResult`: one column
    per initial orientation, one row per squeeze (the jaws drawn at the
    gripper angle), and below it the state after each squeeze on [0, 360)."""
    amap = result.map
    actions = list(result.actions)
    starts = trace_starts() if starts is None else starts
    n = len(actions)
    cols = len(starts)
    fig = Figure(figsize=(1.9 * cols + 0.6, 1.75 * (n + 1) + 0.4 * (n + 1) + 0.8), dpi=DPI, layout="constrained")
    FigureCanvasAgg(fig)
    gs = fig.add_gridspec(2, 1, height_ratios=[1.75 * (n + 1), 0.45 * (n + 1) + 0.5])
    top = gs[0].subgridspec(n + 1, cols)
    outline = _outline(hull)
    R = max(math.hypot(x, y) for x, y in outline) * 1.25
    for c, psi in enumerate(starts):
        seq = trace_orientations(amap, psi, actions)
        for r in range(n + 1):
            ax = fig.add_subplot(top[r, c])
            ax.set_aspect("equal")
            ax.set_xlim(-R, R)
            ax.set_ylim(-R, R)
            ax.set_xticks([])
            ax.set_yticks([])
            th = seq[r].radians()
            pts = _rot(outline, th)
            ax.fill([p[0] for p in pts], [p[1] for p in pts], color=PART_FILL, ec=PART_EDGE, lw=1.0)
            if r > 0:
                phi = actions[r - 1].radians()
                # jaws: lines at angle phi touching the part (support in the jaw normal direction)
                nx, ny = -math.sin(phi), math.cos(phi)
                hs = [p[0] * nx + p[1] * ny for p in pts]
                tx, ty = math.cos(phi), math.sin(phi)
                for hgt in (max(hs), min(hs)):
                    cx, cy = nx * hgt, ny * hgt
                    ax.plot([cx - tx * R, cx + tx * R], [cy - ty * R, cy + ty * R], color="k", lw=1.6)
                ax.set_title(f"squeeze {r} at {actions[r - 1].degrees():.2f}\u00b0\n\u2192 {seq[r].degrees():.2f}\u00b0",
                             fontsize=7)
            else:
                ax.set_title(f"start {seq[0].degrees():.2f}\u00b0", fontsize=7)
    ax = fig.add_subplot(gs[1])
    states = list(result.states)
    for j, s in enumerate(states, 1):
        y = -j
        for a, b in s.arcs:
            x0 = a.degrees()
            w = (b.degrees() - x0) % 360.0 or 360.0
            for seg0, seg1 in ((x0, min(x0 + w, 360.0)), (0.0, max(0.0, x0 + w - 360.0))):
                if seg1 > seg0:
                    ax.plot([seg0, seg1], [y, y], color="#d95f02", lw=5, solid_capstyle="butt")
        ax.plot([p.degrees() for p in s.points], [y] * len(s.points), "o", color="#1b9e77", ms=4)
    ax.set_xlim(0, 360)
    ax.set_ylim(-len(states) - 0.7, -0.3)
    ax.set_yticks([-j for j in range(1, len(states) + 1)])
    ax.set_yticklabels([f"after {j}" for j in range(1, len(states) + 1)], fontsize=7)
    ax.set_xticks(range(0, 361, 45))
    ax.set_xlabel("world orientation of the part (deg): possible orientations after each squeeze "
                  "(dots: single orientations, bars: arcs)", fontsize=8)
    fig.suptitle(clean(title or "plan"), fontsize=10, fontweight="bold")
    fig.savefig(path, dpi=DPI, format=format or "png", facecolor="white")


def plot_frontier(report, path, title=None, format=None):
    """The length-margin trade-off of ``plan --frontier`` (the JSON report):
    the best certified margin per plan length, and the proven upper bounds
    where the search gives them (display only)."""
    rows = report["frontier"]
    fig = Figure(figsize=(6.0, 3.6), dpi=DPI)
    FigureCanvasAgg(fig)
    ax = fig.add_subplot(1, 1, 1)
    xs = [r["length"] for r in rows]
    ax.plot(xs, [r["margin_deg"] for r in rows], "o-", color="#1f77b4", label="certified margin of the plan found")
    ub = [(r["length"], r["upper_deg"]) for r in rows if r["upper_deg"] is not None]
    if ub:
        ax.plot([u[0] for u in ub], [u[1] for u in ub], "v--", color="#d62728", label="proven bound (every plan)")
    ax.set_xlabel("squeezes")
    ax.set_ylabel("margin (degrees)")
    ax.set_xticks(xs)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    if title:
        ax.set_title(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, format=format)


def plot_margin_mu(curves, path, title=None, format=None):
    """The best certified margin against mu (display only): ``curves`` maps a
    part name to ``(mu_star, rows)`` with rows of
    :class:`~exactgrasp.planning.mu_range.MarginAtMu`; each part is drawn
    against mu / mu* with its exact mu* in the legend and marked at 1."""
    fig = Figure(figsize=(7.0, 3.9), dpi=DPI)
    FigureCanvasAgg(fig)
    ax = fig.add_subplot(1, 1, 1)
    marks = ["o-", "s-", "^-", "D-"]
    knife = False
    for j, (name, (mu_star, rows)) in enumerate(curves.items()):
        ms = float(mu_star)
        xs = [float(r.mu) / ms for r in rows] + [1.0]
        ys = [float(r.margin_lower_deg) for r in rows] + [0.0]
        line = ax.plot(xs, ys, marks[j % len(marks)], ms=4, label=f"{name}: \u03bc* = {mu_star}")[0]
        zs = [float(r.mu) / ms for r in rows if r.feasible and r.margin_lower_deg == 0]
        if zs:     # a plan was found, but no certified margin (only knife-edge plans): not a margin of zero
            ax.plot(zs, [0.0] * len(zs), "x", ms=7, color=line.get_color(),
                    label=None if knife else "plans found, no margin certified")
            knife = True
    ax.axvline(1.0, color="#6b7280", lw=0.8, ls="--")
    ax.text(1.0, ax.get_ylim()[1] * 0.95, " \u03bc* (exact, no plan)", fontsize=8, color="#374151", va="top")
    ax.set_xlabel("\u03bc / \u03bc*   (\u03bc* = \u03bc_disk: above it every orientation wedges)")
    ax.set_ylabel("best certified margin (degrees)")
    ax.set_xlim(0, 1.08)
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(clean(title or "Best certified margin against friction (deterministic, path reading)"),
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(path, format=format)
