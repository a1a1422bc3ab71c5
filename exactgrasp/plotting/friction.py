"""Friction figures (display only): friction cones and friction grasp maps.

* :func:`plot_friction_cones` -- the paper's Figure 3: the part at one
  orientation between the jaws, the friction cones at both contacts and the
  segment joining them; whether the configuration is frictional is decided
  exactly by the library (``F.contains``), never from the drawing.
* :func:`plot_friction_map` -- the paper's Figures 8 and 11: a friction grasp
  map (Gamma_d, or Gamma_1 and Gamma_2) over the zero-friction Gamma, with the
  frictional orientations F shaded and drawn as thick lines below the theta
  axis; the part on the right.

Rao & Goldberg (1994), sections 2 and 3.  Floats only for drawing.
"""
from __future__ import annotations

import math

from matplotlib.collections import LineCollection
from matplotlib.lines import Line2D
from matplotlib.patches import Rectangle, Wedge

from ..numbers import ccw_between
from .grasp import draw_part, draw_segments, gamma_axes, gamma_segments, part_outline, rotate_points, span_degrees
from .style import (BAND, CONE, FRIC, GAMMA0, GRID, INK, LOWER, MIN, RAMP, SEG_NO, SEG_OK, STEP, STYLE, UPPER,
                    clean, degree_axis, figure_title, mu_text, new_figure, save, vspans)

__all__ = ["plot_friction_map", "plot_friction_cones", "frictional_spans", "draw_f_strip"]


def frictional_spans(F):
    """The frictional set F as float spans ``(lo, hi)`` of [0, 360] degrees
    (display only), in increasing order; an arc across 0 degrees is split in
    two.  Each span is an *open* arc of F (clipping points at 0 and 360
    excepted)."""
    if F.full:
        return [(0.0, 360.0)]
    out = []
    for a, b in F.intervals:
        s, e = span_degrees(a, b, a == b)
        for shift in (0.0, -360.0):
            lo, hi = max(s + shift, 0.0), min(e + shift, 360.0)
            if hi > lo:
                out.append((lo, hi))
    return sorted(out)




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




def draw_f_strip(ax, F, theta_deg=None, label="F"):
    """The frictional orientations as thick lines on a strip below a theta
    axis (the paper's Figure 11(b)); open ends are hollow circles."""
    spans = frictional_spans(F)
    if spans:
        ax.add_collection(LineCollection([((lo, 0), (hi, 0)) for lo, hi in spans], colors=FRIC, linewidths=6,
                                         capstyle="butt", zorder=2))
    if not F.full:
        ends = [x for lo, hi in spans for x in (lo, hi) if 0.0 < x < 360.0]
        if ends:
            small = len(ends) > 200
            ax.plot(ends, [0] * len(ends), marker="o", markersize=2.5 if small else 5.5, markerfacecolor="white",
                    markeredgecolor=FRIC, markeredgewidth=0.6 if small else 1.4, linestyle="none", zorder=3)
    ax.axhline(0, color=GRID, linewidth=1.0, zorder=1)
    if theta_deg is not None:
        ax.plot([theta_deg], [0], marker="v", markersize=8, color=INK, linestyle="none", zorder=4,
                clip_on=False, transform=ax.transData)
        ha = "left" if theta_deg < 25 else ("right" if theta_deg > 335 else "center")
        ax.annotate(f"\u03b8 = {theta_deg:.4g}\u00b0", (theta_deg, 0), xytext=(0, 7), textcoords="offset points",
                    ha=ha, va="bottom", fontsize=8, color=INK)
    ax.set_xlim(0, 360)
    ax.set_ylim(-1, 1)
    ax.set_yticks([0])
    ax.set_yticklabels([label])
    ax.tick_params(axis="y", length=0, labelsize=9, labelcolor=FRIC)
    for side in ("left", "top", "right"):
        ax.spines[side].set_visible(False)
    degree_axis(ax.xaxis)


def _draw_map(ax, fn, step_color, ramp_color, linewidth=2.2, alpha=1.0, zorder=3, markers=True):
    """Draw one step-ramp function (unwrapped); returns its y values."""
    return draw_segments(ax, gamma_segments(fn), step_color, ramp_color, linewidth=linewidth, alpha=alpha,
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
    with matplotlib.rc_context(STYLE):
        fig = new_figure(11.5, 5.9)
        ax, axp = fig.subplots(1, 2, width_ratios=[1.35, 0.75])
        spans = frictional_spans(F)
        vspans(ax, spans, color=FRIC, alpha=0.10, zorder=0)
        ax.plot([0, 360], [0, 360], linestyle=(0, (1.2, 2.2)), color=INK, linewidth=1.0, zorder=1)
        ys = [0.0, 360.0]
        handles = []
        if items:
            g_segs = gamma_segments(gamma)
            if g_segs:
                ax.add_collection(LineCollection([((sg.x0, sg.y0), (sg.x1, sg.y1)) for sg in g_segs],
                                                 colors=GAMMA0, linewidths=1.8, linestyles=(0, (1.0, 1.8)),
                                                 zorder=1.5))
            for sg in g_segs:
                ys += (sg.y0, sg.y1)
            handles.append(Line2D([], [], color=GAMMA0, linewidth=1.8, linestyle=(0, (1.0, 1.8)),
                                  label="\u0393 (zero friction)"))
        if band and len(items) == 2:
            sa, sb = gamma_segments(items[0][1]), gamma_segments(items[1][1])
            xs = sorted({k * 0.05 for k in range(7201)} | {x for sg in sa + sb for x in (sg.x0, sg.x1)})
            hi_v = _values_at(sa, xs)
            lo_v = _values_at(sb, xs)
            ok = [(x, a, b) for x, a, b in zip(xs, hi_v, lo_v) if a is not None and b is not None]
            ax.fill_between([o[0] for o in ok], [min(o[1], o[2]) for o in ok], [max(o[1], o[2]) for o in ok],
                            color=BAND, alpha=0.45, linewidth=0, zorder=1.2)
            handles.append(Rectangle((0, 0), 1, 1, color=BAND, alpha=0.6, label="outcomes lie in between"))
        if len(items) == 1:
            label, fn = items[0]
            ys += _draw_map(ax, fn, STEP, RAMP)
            kinds = {p.kind for p in fn.pieces}
            if "step" in kinds:
                handles.append(Line2D([], [], color=STEP, linewidth=2.2, label=f"{label}: step"))
            if "ramp" in kinds:
                handles.append(Line2D([], [], color=RAMP, linewidth=2.2, label=f"{label}: ramp"))
        elif items:
            styles = [(UPPER, 4.4, 0.55, 3.0), (LOWER, 1.9, 1.0, 3.5)]
            for k, (label, fn) in enumerate(items):
                color, lw, alpha, z = styles[k % len(styles)]
                ys += _draw_map(ax, fn, color, color, linewidth=lw, alpha=alpha, zorder=z)
                handles.append(Line2D([], [], color=color, linewidth=lw, alpha=alpha, label=label))
        else:
            ys += _draw_map(ax, gamma, STEP, RAMP)
            handles.append(Line2D([], [], color=STEP, linewidth=2.2, label="\u0393 (zero friction): step"))
            if gamma.ramps():
                handles.append(Line2D([], [], color=RAMP, linewidth=2.2, label="\u0393 (zero friction): ramp"))
        # fixed points of Gamma: disturbed by friction or not (exact test)
        calm, shaken = [], []
        for b, disturbed in _closure_flags(F, gamma.fixed_points()):
            (shaken if disturbed else calm).append(b.degrees())
        for xs_, style in ((calm, dict(markerfacecolor=MIN, markeredgecolor="white")),
                           (shaken, dict(markerfacecolor="white", markeredgecolor=SEG_NO))):
            pts = sorted(set(round(v, 9) for v in xs_))
            pts = pts + [360.0] if pts and pts[0] == 0.0 else pts
            if pts:
                big = len(pts) > 200
                ax.plot(pts, pts, linestyle="none", marker="D", markersize=3.0 if big else 6.5,
                        markeredgewidth=0.4 if big else 1.2, zorder=6, clip_on=False, **style)
        handles.append(Line2D([], [], color=INK, linestyle=(0, (1.2, 2.2)), linewidth=1.0, label="45\u00b0 line"))
        handles.append(Rectangle((0, 0), 1, 1, color=FRIC, alpha=0.25, label="frictional orientations F"))
        if calm:
            handles.append(Line2D([], [], marker="D", markersize=6, markerfacecolor=MIN, markeredgecolor="white",
                                  linestyle="none", label="fixed point of \u0393, not frictional"))
        if shaken:
            handles.append(Line2D([], [], marker="D", markersize=6, markerfacecolor="white",
                                  markeredgecolor=SEG_NO, markeredgewidth=1.2, linestyle="none",
                                  label="fixed point of \u0393 in cl F"))
        handles += [
            Line2D([], [], color=INK, marker="o", markersize=5, linestyle="none", label="closed end"),
            Line2D([], [], color=INK, marker="o", markersize=5, markerfacecolor="white", linestyle="none",
                   label="open end"),
        ]
        gamma_axes(ax, ys)
        ax.set_aspect("equal", adjustable="box")
        ax.tick_params(axis="x", labelbottom=False)
        ax.set_ylabel("final orientation  (unwrapped)")
        ax.set_title(map_title if map_title is not None else
                     ("grasp map under friction" if items else "zero-friction \u0393 and the frictional set F"))
        ax.legend(handles=handles, loc="upper left", ncol=2, handlelength=1.6, columnspacing=1.0, fontsize=7.8)
        strip = ax.inset_axes([0.0, -0.085, 1.0, 0.06])
        draw_f_strip(strip, F)
        strip.set_xlabel("initial orientation \u03b8")
        draw_part(axp, hull)
        name = getattr(hull, "name", "part")
        mu = getattr(F, "mu", None)
        rest = f"\u03bc = {mu_text(mu)}" if mu is not None else "friction"
        fig.suptitle(clean(title) if title is not None else figure_title(name, rest), fontsize=12.5, fontweight="bold",
                     color=INK)
        save(fig, path, format)


def _flush(hull, th):
    """Does a straight side of the part rotated by th (radians) lie on a jaw?
    (Display only: it chooses a note, not a result.)"""
    outline, _, _, segments = part_outline(hull)
    ys = [p[1] for p in rotate_points(outline, th)]
    top, bottom = max(ys), min(ys)
    tol = 1e-9 * max(1.0, top - bottom)
    for a, b in segments:
        (_, ya), (_, yb) = rotate_points([a, b], th)
        if any(abs(ya - level) <= tol and abs(yb - level) <= tol for level in (top, bottom)):
            return True
    return False


def _event_at(events, theta):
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

    from ..mechanics import contact_events, frictional_orientations
    from ..mechanics.friction import contact_points, parse_mu

    mu = parse_mu(mu)
    if F is None:
        F = frictional_orientations(hull, mu)
    frictional = F.contains(theta)
    p, q = contact_points(_event_at(contact_events(hull), theta), theta)
    th = theta.radians()
    from ..display import display_atan_degrees, display_scale

    scale = display_scale(hull)
    (px, py), (qx, qy) = rotate_points([scale.point(p), scale.point(q)], th)
    alpha = display_atan_degrees(mu)
    name = getattr(hull, "name", "part")
    with matplotlib.rc_context(STYLE):
        fig = new_figure(7.8, 7.4)
        ax, strip = fig.subplots(2, 1, height_ratios=[1.0, 0.07])
        draw_part(ax, hull, title="friction cones of half-angle \u03b1 = atan(\u03bc) about the jaw normals, "
                                   "pointing into the part", theta=th)
        ax.title.set_fontsize(9.5)
        d = py - qy
        reach = 0.55 * d
        for (cx, cy), axis in (((px, py), 270.0), ((qx, qy), 90.0)):
            if alpha > 0:
                ax.add_patch(Wedge((cx, cy), reach, axis - alpha, axis + alpha, facecolor=CONE, alpha=0.32,
                                   edgecolor="none", zorder=6))
                ax.add_patch(Wedge((cx, cy), reach, axis - alpha, axis + alpha, facecolor="none",
                                   edgecolor="#b7791f", linewidth=1.0, zorder=6.1))
            ny = -1.0 if axis == 270.0 else 1.0
            ax.plot([cx, cx], [cy, cy + ny * reach * 1.08], color="#b7791f", linewidth=0.9,
                    linestyle=(0, (4, 3)), zorder=6.2)
        seg_color = SEG_OK if frictional else SEG_NO
        ax.plot([px, qx], [py, qy], color=seg_color, linewidth=2.4, zorder=7, solid_capstyle="round")
        ax.plot([px, qx], [py, qy], linestyle="none", marker="o", markersize=7, color=seg_color,
                markeredgecolor="white", markeredgewidth=1.0, zorder=8)
        phi = math.degrees(math.atan2(abs(px - qx), py - qy))
        note = (f"\u03b1 = atan(\u03bc) = {alpha:.3f}\u00b0 (cone half-angle)\n"
                f"segment to the jaw normal: \u03c6 = {phi:.3f}\u00b0")
        if _flush(hull, th):
            note += ("\nan edge lies flush on a jaw: the contacts shown are those of the\n"
                     "orientations just after \u03b8 (contact events are left-closed)")
        ax.text(0.02, 0.98, note, transform=ax.transAxes, ha="left", va="top", fontsize=8.5, color=INK)
        handles = [
            Rectangle((0, 0), 1, 1, facecolor=CONE, alpha=0.45, edgecolor="#b7791f", label="friction cone"),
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
        draw_f_strip(strip, F, theta.degrees())
        strip.set_xlabel(f"orientation \u03b8; thick: frictional orientations F at \u03bc = {mu_text(mu)}")
        verdict = ("frictional: the open segment joining the contacts lies inside both cones"
                   if frictional else "not frictional: the segment joining the contacts leaves the cones")
        head = f"{name}, \u03bc = {mu_text(mu)}, \u03b8 = {theta.degrees():.4f}\u00b0"
        if title is None:
            title, color = head + "\n" + verdict, (SEG_OK if frictional else SEG_NO)
        else:
            color = INK
        fig.suptitle(clean(title), fontsize=12, fontweight="bold", color=color)
        save(fig, path, format)

