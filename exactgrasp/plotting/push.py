"""Plots for push-grasps (display only; docs/push-grasp.md): the radius function
about the centre of mass with its extrema, the push function, and the traces
of a plan mixing squeezes and push-grasps.  Every orientation drawn is
computed exactly by the library and only then turned into floats."""
from __future__ import annotations

import math

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from ..mechanics.push import outline_float, radius_float
from ..numbers import Orientation
from ..planning.push import ActionKind, PushGraspAction
from .planning import DPI, trace_starts

__all__ = ["plot_radius_push", "plot_push_plan", "trace_mixed"]


def plot_radius_push(hull, pf, path, title=None, format=None, samples=1441):
    """Two panels over [0, 360): r(theta) with its maxima (breakpoints of the
    push function, red) and minima (fixed points, green), and P(theta)."""
    fig = Figure(figsize=(8, 5.6), dpi=DPI, layout="constrained")
    FigureCanvasAgg(fig)
    ax, bx = fig.add_subplot(211), fig.add_subplot(212)
    th = [360.0 * k / (samples - 1) for k in range(samples)]
    r = radius_float(hull, pf.com, [math.radians(t) for t in th])
    ax.plot(th, r, color="#08519c", lw=1.4)
    for m in pf.maxima:
        ax.axvline(m.degrees(), color="#d62728", ls="--", lw=0.9)
    for f in pf.minima:
        ax.axvline(f.degrees(), color="#2ca02c", ls=":", lw=1.1)
    ax.set_xlim(0, 360)
    ax.set_xticks(range(0, 361, 45))
    ax.set_ylabel("r(theta)")
    ax.set_title("radius function about the centre of mass (upper jaw pushes): maxima red, minima green",
                 fontsize=9)
    pa = PushGraspAction(pf)
    vals = []
    for t in th:
        a = math.radians(t)
        from fractions import Fraction
        o = Orientation(Fraction(math.cos(a)).limit_denominator(10 ** 9), Fraction(math.sin(a)).limit_denominator(10 ** 9))
        vals.append(pa.single(o, Orientation(1, 0)).degrees())
    bx.plot(th, vals, ".", ms=1.5, color="#d95f02")
    bx.plot([0, 360], [0, 360], color="#bbbbbb", lw=0.8)
    bx.set_xlim(0, 360)
    bx.set_ylim(0, 360)
    bx.set_xticks(range(0, 361, 45))
    bx.set_yticks(range(0, 361, 90))
    bx.set_xlabel("orientation theta (deg)")
    bx.set_ylabel("P(theta) (deg)")
    bx.set_title("push function: steps over 360 deg onto the minima (period 360 without symmetry)", fontsize=9)
    fig.suptitle(title or f"{hull.name}: radius and push functions", fontsize=10)
    fig.savefig(path, dpi=DPI, format=format or "png", facecolor="white")


def trace_mixed(squeeze_map, pa: PushGraspAction, psi: Orientation, actions, kinds):
    """World orientations after each action of a mixed plan, exactly."""
    g = squeeze_map.g if hasattr(squeeze_map, "g") else squeeze_map
    seq = [psi]
    for phi, k in zip(actions, kinds):
        psi = (g(psi - phi) + phi) if ActionKind(k) is ActionKind.SQUEEZE else pa.single(psi, phi)
        seq.append(psi)
    return seq


def _rot(pts, th):
    c, s = math.cos(th), math.sin(th)
    return [(c * x - s * y, s * x + c * y) for x, y in pts]


def plot_push_plan(hull, pf, result, path, title=None, format=None, starts=None, squeeze_map=None):
    """Traces of a feasible mixed plan: one column per start (each start and
    its half turn, which squeezes alone cannot tell apart), one row per
    action; a push-grasp draws its pushing (upper) jaw thick and red."""
    if squeeze_map is None:
        from ..mechanics import grasp_function
        squeeze_map = grasp_function(hull)
    pa = PushGraspAction(pf)
    if starts is None:
        base = trace_starts((10, 70, 130))
        starts = []
        for o in base:
            starts += [o, o.plus_pi()]
    actions, kinds = list(result.actions), list(result.action_kinds)
    n, cols = len(actions), len(starts)
    fig = Figure(figsize=(1.7 * cols + 0.6, 1.75 * (n + 1) + 0.8), dpi=DPI, layout="constrained")
    FigureCanvasAgg(fig)
    gs = fig.add_gridspec(n + 1, cols)
    cx, cy = pf.com.floats()
    outline = [(x - cx, y - cy) for x, y in outline_float(hull, 120)]
    R = max(math.hypot(x, y) for x, y in outline) * 1.25
    for c, psi in enumerate(starts):
        seq = trace_mixed(squeeze_map, pa, psi, actions, kinds)
        for r in range(n + 1):
            ax = fig.add_subplot(gs[r, c])
            ax.set_aspect("equal")
            ax.set_xlim(-R, R)
            ax.set_ylim(-R, R)
            ax.set_xticks([])
            ax.set_yticks([])
            pts = _rot(outline, seq[r].radians())
            ax.fill([p[0] for p in pts], [p[1] for p in pts], color="#9ecae1", ec="#08519c", lw=1.0)
            ax.plot([0], [0], "k+", ms=5)
            if r > 0:
                phi = actions[r - 1].radians()
                nx, ny = -math.sin(phi), math.cos(phi)
                hs = [p[0] * nx + p[1] * ny for p in pts]
                tx, ty = math.cos(phi), math.sin(phi)
                push = kinds[r - 1] == "push-grasp"
                for hgt, upper in ((max(hs), True), (min(hs), False)):
                    px, py = nx * hgt, ny * hgt
                    ax.plot([px - tx * R, px + tx * R], [py - ty * R, py + ty * R],
                            color="#d62728" if (push and upper) else "k", lw=2.6 if (push and upper) else 1.4)
                ax.set_title(f"{'push' if push else 'squeeze'} {actions[r - 1].degrees():.1f}\u00b0\n"
                             f"\u2192 {seq[r].degrees():.2f}\u00b0", fontsize=7)
            else:
                ax.set_title(f"start {seq[0].degrees():.1f}\u00b0", fontsize=7)
    fig.suptitle(title or "plan with push-grasps", fontsize=10)
    fig.savefig(path, dpi=DPI, format=format or "png", facecolor="white")
