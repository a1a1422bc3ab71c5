"""Plots in the style of the paper's Figures 6 and 8: the part, the polygon
Q' and the GP part Q side by side (arcs bold, the centre O marked), and the
shared grasp function below.  Display only (floats); matplotlib with Agg."""
from __future__ import annotations

import math

__all__ = ["plot_dual", "plot_symmetral"]


def _circle_xy(c, th, scale):
    """The contact point of circle arc ``c`` at jaw orientation ``th``
    (radians), after the exact display ``scale`` (exactgrasp.display)."""
    if not scale.scaled:
        return c.point_float(th)
    from ..display import display_float

    cx, cy = scale.point(c.center)
    r = math.sqrt(display_float(c.r2 * scale.factor * scale.factor))
    return cx + r * math.sin(th), cy + r * math.cos(th)


def _boundary_xy(hull, k=48):
    from ..display import display_scale, scaled_arc_point

    scale = display_scale(hull)  # huge or tiny parts: drawn at an exact power-of-ten scale
    xs, ys = [], []
    for item in hull.boundary():
        if item[0] == "vertex":
            x, y = scale.point(item[1])
            xs.append(x)
            ys.append(y)
        elif item[0] == "circle":
            c = item[1]
            # the piece's theta range [start, end) runs clockwise: sample it
            a, b = item[2].radians(), item[3].radians()
            span = (b - a) % (2 * math.pi)
            for i in range(k, -1, -1):
                th = a + span * i / k
                x, y = _circle_xy(c, th, scale)
                xs.append(x)
                ys.append(y)
        else:
            _, g, ta, tb = item
            a, b = float(ta), float(tb)
            for i in range(k + 1):
                x, y = scaled_arc_point(g.arc, a + (b - a) * i / k, scale)
                xs.append(x)
                ys.append(y)
    return xs + xs[:1], ys + ys[:1]


def _steps_xy(gamma):
    xs, ys = [], []
    for p in gamma.pieces:
        s = p.start.degrees()
        e = s + p.measure_degrees()
        if p.kind == "ramp":
            xs += [s, e, None]
            ys += [s, e, None]
        else:
            f = p.fixed.degrees()
            while f < s - 1e-9:
                f += 360.0
            if f > e + 1e-9:
                f -= 360.0
            xs += [s, e, None]
            ys += [f, f, None]
    return xs, ys


def plot_dual(result, out, format="png", part_hull=None, title=None):
    """Write the figure for a :class:`~exactgrasp.duality.DualResult` to
    ``out`` (path or binary file object)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from ..parts.hull import convex_hull

    panels = (1 if part_hull is not None else 0) + 2
    fig = plt.figure(figsize=(4 * panels, 7.5))
    gs = fig.add_gridspec(2, panels, height_ratios=[1, 0.8])
    col = 0
    if part_hull is not None:
        ax = fig.add_subplot(gs[0, col])
        x, y = _boundary_xy(part_hull)
        ax.fill(x, y, color="0.85")
        ax.plot(x, y, color="k", lw=1)
        from ..display import display_scale

        unit = display_scale(part_hull)
        ax.set_title(f"part: {part_hull.name}" + (f"\n({unit.label()})" if unit.scaled else ""))
        ax.set_aspect("equal")
        col += 1
    ax = fig.add_subplot(gs[0, col])
    qp = result.chain.polygon_float() if result.chain is not None else []
    if qp:
        xs = [p[0] for p in qp] + [qp[0][0]]
        ys = [p[1] for p in qp] + [qp[0][1]]
        ax.plot(xs, ys, "k:", lw=1)
        ax.plot(xs, ys, "k.", ms=3)
    ax.plot([0], [0], "r+", ms=10)
    ax.set_title("Q' (ramps rotated into steps)" if result.construction != "arc-chain"
                 else "Q with its arcs straightened (chords)")
    ax.set_aspect("equal")
    col += 1
    ax = fig.add_subplot(gs[0, col])
    if result.part_spec is not None:
        hull = convex_hull(result.part_spec)
        for item in hull.boundary():
            if item[0] == "circle":
                pts = item[1].sample_float(32)
                ax.plot([p[0] for p in pts], [p[1] for p in pts], "k-", lw=3)
        x, y = _boundary_xy(hull)
        ax.plot(x, y, "k:", lw=1)
    ax.plot([0], [0], "r+", ms=10)
    ax.annotate("O", (0, 0), textcoords="offset points", xytext=(4, 4), color="r")
    ax.set_title(f"Q: GP part ({result.construction})")
    ax.set_aspect("equal")
    ax = fig.add_subplot(gs[1, :])
    x, y = _steps_xy(result.gamma)
    ax.plot(x, y, "k-", lw=2, label="input step-ramp function")
    if result.gamma_dual is not None:
        x, y = _steps_xy(result.gamma_dual)
        ax.plot(x, y, "c--", lw=1, label="zero-friction grasp function of Q (computed)")
    ax.set_xlim(0, 360)
    ax.set_xlabel("initial orientation (deg)")
    ax.set_ylabel("final orientation (deg)")
    ax.legend(loc="upper left", fontsize=8)
    ax.set_title("shared grasp function" + (" (verified exactly)" if result.verified else ""))
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(out, format=format)
    plt.close(fig)


def plot_symmetral(hull_a, hull_b, gamma, out, format="png", title=None):
    """Figure 6's first step: the part A, its central symmetral B = (A - A)/2
    (circular arcs bold, the centre of symmetry O marked) and their shared
    zero-friction grasp function.  Writes to ``out`` (path or binary file)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(8, 7.5))
    gs = fig.add_gridspec(2, 2, height_ratios=[1, 0.8])
    for col, (hull, label) in enumerate(((hull_a, f"A: {hull_a.name}"), (hull_b, "B = (A - A)/2"))):
        ax = fig.add_subplot(gs[0, col])
        x, y = _boundary_xy(hull)
        ax.fill(x, y, color="0.88")
        ax.plot(x, y, color="k", lw=1)
        from ..display import display_scale

        scale = display_scale(hull)
        for item in hull.boundary():
            if item[0] == "circle":
                c = item[1]
                a, b = item[2].radians(), item[3].radians()
                span = (b - a) % (2 * math.pi)
                pts = [_circle_xy(c, a + span * i / 32, scale) for i in range(33)]
                ax.plot([p[0] for p in pts], [p[1] for p in pts], "k-", lw=3)
        if col == 1:
            ax.plot([0], [0], "r+", ms=10)
            ax.annotate("O", (0, 0), textcoords="offset points", xytext=(4, 4), color="r")
        ax.set_title(label + (f" ({scale.label()})" if scale.scaled else ""))
        ax.set_aspect("equal")
    ax = fig.add_subplot(gs[1, :])
    x, y = _steps_xy(gamma)
    ax.plot(x, y, "k-", lw=2, label="zero-friction grasp function of A and of B (equal exactly)")
    ax.set_xlim(0, 360)
    ax.set_xlabel("initial orientation (deg)")
    ax.set_ylabel("final orientation (deg)")
    ax.legend(loc="upper left", fontsize=8)
    ax.set_title("shared grasp function")
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(out, format=format)
    plt.close(fig)
