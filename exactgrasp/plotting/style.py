"""The house style of every exactgrasp figure (display only).

One palette, one set of matplotlib rc parameters and one way of making and
saving a figure, shared by the grasp, friction, duality, planning,
simulation and explorer figures.  Figures are drawn with matplotlib's Agg
canvas directly (``Figure`` + ``FigureCanvasAgg``: no pyplot, no window, no
global back-end switch), so plotting is safe in scripts, tests and servers.
The palette is colour-blind safe; the same colours are used by the explorer
page (:mod:`exactgrasp.plotting.explore`), so a step is the same blue
everywhere.
"""
from __future__ import annotations

import os
import textwrap

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.collections import PolyCollection
from matplotlib.figure import Figure
from matplotlib.ticker import MultipleLocator

__all__ = ["DPI", "STYLE", "PALETTE", "SUPPORTED_FORMATS", "new_figure", "degree_axis", "vspans", "save", "clean",
           "figure_title", "mu_text", "INK", "STEP", "RAMP", "PART_FILL", "PART_EDGE", "ARC", "JAW", "CONTACT",
           "GRID", "EVENT", "MIN", "MAX", "FRIC", "GAMMA0", "UPPER", "LOWER", "BAND", "CONE", "SEG_OK", "SEG_NO"]

DPI = 150

# a quiet palette (colour-blind safe)
INK = "#1f2933"
STEP = "#1f5fa8"
RAMP = "#d1495b"
PART_FILL = "#dbe7f3"
PART_EDGE = "#1f2933"
ARC = "#1f5fa8"
JAW = "#6b7280"
CONTACT = "#d1495b"
GRID = "#e5e7eb"
EVENT = "#9ca3af"
MIN = "#2a9d55"
MAX = "#e07a1f"

STYLE = {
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


FRIC = "#2a9d55"          # the frictional orientations F
GAMMA0 = "#8b95a3"        # the zero-friction Gamma under a friction map
UPPER = "#e07a1f"         # Gamma_1 = max of the outcomes
LOWER = "#1f5fa8"         # Gamma_2 = min of the outcomes
BAND = "#b9a7d6"          # the range of outcomes between Gamma_2 and Gamma_1
CONE = "#f2b134"
SEG_OK = "#2a9d55"
SEG_NO = "#d1495b"


def new_figure(width, height, dpi=None):
    """A constrained-layout figure on its own Agg canvas (no pyplot state)."""
    fig = Figure(figsize=(width, height), dpi=dpi or DPI, layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def degree_axis(axis, major=90, minor=45):
    """Degree ticks on an angle axis."""
    axis.set_major_locator(MultipleLocator(major))
    axis.set_minor_locator(MultipleLocator(minor))
    axis.set_major_formatter(lambda v, _pos: f"{v:g}\u00b0")


def vspans(ax, spans, color, alpha, zorder):
    """Vertical bands over x-ranges, as one collection (x in data, y over the
    whole axes)."""
    if spans:
        ax.add_collection(PolyCollection([[(lo, 0), (hi, 0), (hi, 1), (lo, 1)] for lo, hi in spans],
                                         facecolors=color, alpha=alpha, linewidths=0, zorder=zorder,
                                         transform=ax.get_xaxis_transform()), autolim=False)


def save(fig, path, format=None):
    """Write ``fig`` to a path (format from its extension, png without one)
    or a binary file (``format`` given)."""
    if format is None and isinstance(path, (str, os.PathLike)):
        ext = os.path.splitext(os.fspath(path))[1].lstrip(".").lower()
        format = ext or "png"
    fig.savefig(path, dpi=DPI, format=format, facecolor="white")


def clean(text):
    """Text that every font back end can take: characters that cannot be
    encoded (a lone surrogate in a part name, say) become backslash escapes."""
    return str(text).encode("utf-8", "backslashreplace").decode("utf-8")


def figure_title(name, rest):
    """``name: rest`` on one line, or the name wrapped over the rest when long."""
    name = clean(name)
    text = f"{name}: {rest}"
    if len(text) <= 72:
        return text
    return textwrap.fill(name, 90) + "\n" + rest


def mu_text(mu) -> str:
    """An exact friction coefficient for a title: ``1/4 = 0.25``."""
    from fractions import Fraction

    from ..display import display_float

    q = Fraction(mu)
    return str(q) if q.denominator == 1 else f"{q} = {display_float(q):g}"


#: the palette by role (the explorer page writes it into its style sheet)
PALETTE = {"ink": INK, "step": STEP, "ramp": RAMP, "part_fill": PART_FILL, "part_edge": PART_EDGE, "arc": ARC,
           "jaw": JAW, "contact": CONTACT, "grid": GRID, "event": EVENT, "min": MIN, "max": MAX, "fric": FRIC,
           "gamma0": GAMMA0, "upper": UPPER, "lower": LOWER, "band": BAND, "cone": CONE, "seg_ok": SEG_OK,
           "seg_no": SEG_NO}
