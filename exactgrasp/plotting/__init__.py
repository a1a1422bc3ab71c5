"""Every exactgrasp figure, in one home and on one style (display only).

Exact results are turned into floats here for drawing and nowhere is a
decision taken on a float.  Every figure is drawn with matplotlib's
object-oriented API on its own Agg canvas (no pyplot, no window, no global
back-end switch) on the house style of :mod:`.style`.

Modules, one per concept:

* :mod:`.style` -- the palette, rc parameters, figure creation and saving;
* :mod:`.grasp` -- the part, d(theta) and the zero-friction grasp function
  Gamma (Rao & Goldberg 1994, section 1.1, Figure 2);
* :mod:`.friction` -- friction cones and friction grasp maps (section 2 and
  3, Figures 3, 8, 11 and 12);
* :mod:`.duality` -- the part, Q' and the dual GP part Q with the shared
  grasp function, and the central symmetral (section 4, Figures 6 and 8);
* :mod:`.planning` -- plan traces and the shrinking state (Figures 9, 10);
* :mod:`.simulation` -- a GIF of a simulated squeeze or plan;
* :mod:`.explore` -- the self-contained interactive explorer page.

The documented entry points are re-exported here
(``exactgrasp.plotting.plot_grasp``, ``plot_part``, ...).
"""
from __future__ import annotations

from .duality import plot_dual, plot_symmetral
from .friction import frictional_spans, plot_friction_cones, plot_friction_map
from .grasp import diameter_samples, gamma_segments, part_outline, plot_grasp, plot_part
from .planning import plot_plan, trace_starts
from .simulation import animate_gif
from .style import SUPPORTED_FORMATS

__all__ = ["plot_grasp", "plot_part", "plot_friction_cones", "plot_friction_map", "plot_dual", "plot_symmetral",
           "plot_plan", "trace_starts", "animate_gif", "part_outline", "gamma_segments", "frictional_spans",
           "diameter_samples", "SUPPORTED_FORMATS"]
