"""A GIF of a simulated squeeze or plan (display only).

Every action of the plan is drawn in the world frame, like the paper's
Figures 9 and 10: the jaws at the gripper angle phi, the part at its
simulated orientation, frame by frame from the slowest run of each squeeze;
the title gives the step, the gripper angle and the part's orientation, and
the last frames of every step name the exact predictions it agreed with.
Each frame is drawn once on matplotlib's Agg canvas and the frames are
joined into a GIF by pillow (which comes with matplotlib); matplotlib's
``FuncAnimation`` + ``PillowWriter`` does the same but draws every frame
twice, which made it twice as slow.
"""
from __future__ import annotations

import io
import math

from .style import CONTACT, JAW, PART_EDGE, PART_FILL, clean

__all__ = ["animate_gif"]

_FRAMES_PER_STEP = 24
_HOLD = 4          # frames repeating the end of each step


def _subsample(frames, n):
    if len(frames) <= n:
        return list(frames)
    return [frames[round(i * (len(frames) - 1) / (n - 1))] for i in range(n)]


def animate_gif(result, fps: int = 12) -> bytes:
    """The animation of a :class:`~.replay.SimulationResult` (simulated with
    ``record=True``) as GIF bytes."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from matplotlib.patches import Polygon

    verts = result.polygon.verts
    items = []   # (step index, frame, hold)
    for i, s in enumerate(result.steps):
        frames = _subsample(s.squeeze.last.frames, _FRAMES_PER_STEP)
        items += [(i, f, False) for f in frames]
        if frames:
            items += [(i, frames[-1], True)] * _HOLD
    if not items:
        raise ValueError("no frames were recorded: simulate with record=True")

    from PIL import Image

    fig = Figure(figsize=(5, 5.4), dpi=80)
    canvas = FigureCanvasAgg(fig)
    ax = fig.add_axes([0.02, 0.02, 0.96, 0.86])
    ax.set_aspect("equal")
    ax.set_xlim(-2.2, 2.2)
    ax.set_ylim(-2.2, 2.2)
    ax.axis("off")
    part = Polygon([(0, 0)] * 3, closed=True, facecolor=PART_FILL, edgecolor=PART_EDGE, lw=1.2)
    ax.add_patch(part)
    (jaw_hi,) = ax.plot([], [], color=JAW, lw=4, solid_capstyle="butt")
    (jaw_lo,) = ax.plot([], [], color=JAW, lw=4, solid_capstyle="butt")
    (mark,) = ax.plot([], [], color=CONTACT, lw=1.2)
    title = fig.suptitle("", fontsize=10)
    n = len(result.steps)
    mu = result.mu

    def draw(k):
        i, (t, x, y, angle, gap), hold = items[k]
        s = result.steps[i]
        phi = math.radians(s.action_deg)
        rel = math.radians(s.relative_start_deg) + angle     # part relative to the gripper
        world = phi + rel
        cp, sp = math.cos(phi), math.sin(phi)
        # the squeeze happens in the gripper frame, drawn rotated by phi with
        # the jaws' midline through the origin
        wx, wy = cp * x - sp * y, sp * x + cp * y
        c, s_ = math.cos(world), math.sin(world)
        part.set_xy([(c * a - s_ * b + wx, s_ * a + c * b + wy) for a, b in verts])
        for line, off in ((jaw_hi, gap / 2 + 0.015), (jaw_lo, -gap / 2 - 0.015)):
            ends = [(-2.0, off), (2.0, off)]
            line.set_data([cp * a - sp * b for a, b in ends], [sp * a + cp * b for a, b in ends])
        # a mark on the part: its x-axis as drawn in the file
        mark.set_data([wx, wx + 0.6 * c], [wy, wy + 0.6 * s_])
        head = f"step {i + 1}/{n}: gripper at {s.action_deg:.2f}\u00b0, part at {math.degrees(world) % 360:.2f}\u00b0"
        sub = f"{clean(result.name)}, \u03bc = {mu}"
        if hold:
            ok = [r for r in s.distance if s.distance[r] <= result.tolerance_deg]
            sub += "; agrees with: " + (", ".join(ok) if ok else "none")
        title.set_text(head + "\n" + sub)
        return part, jaw_hi, jaw_lo, mark, title

    images = []
    for k in range(len(items)):
        draw(k)
        canvas.draw()
        rgba = canvas.buffer_rgba()
        images.append(Image.frombuffer("RGBA", canvas.get_width_height(), rgba, "raw", "RGBA", 0, 1)
                      .convert("RGB").quantize(colors=32, method=Image.Quantize.FASTOCTREE))
    buf = io.BytesIO()
    images[0].save(buf, format="GIF", save_all=True, append_images=images[1:], duration=round(1000 / fps), loop=0)
    return buf.getvalue()
