"""Physics cross-check (a floor above mechanics): squeeze a part between two
jaws in a 2D rigid-body engine and set the outcome beside the exact
predictions of every friction model and reading.

The engine (pymunk, the optional extra ``exactgrasp[simulate]``) is imported
only when a squeeze is run; without it :func:`simulate` raises a one-line
:class:`~exactgrasp.errors.UnsupportedError`.  Everything simulated is float
and judged with a stated tolerance: the simulation is an independent physical
check of the library, never a decision of it (docs/simulation.md).

* :mod:`.outline` -- the polygon to simulate (a curved hull is sampled at
  rational points on its arcs);
* :mod:`.engine` -- one squeeze, and convergence in closing speed;
* :mod:`.predict` -- the exact predictions (zero friction, Gamma_d in the
  "path" and "literal" readings, the outcome sets of Gamma_n in the "wedge"
  and "interval" readings), for a squeeze or a plan;
* :mod:`.replay` -- a squeeze or plan, simulated and compared;
* the GIF of the trace is drawn by :mod:`exactgrasp.plotting.simulation`.
"""
from .engine import (PYMUNK_MISSING, SqueezeSettings, SqueezeRun, ConvergedSqueeze, require_pymunk, squeeze,
                     converged_squeeze, angle_difference_deg)
from .outline import SimPolygon, simulation_polygon
from .predict import READINGS, Predictor, distance_deg
from .replay import DEFAULT_TOLERANCE_DEG, SimulationResult, StepResult, simulate

__all__ = ["PYMUNK_MISSING", "SqueezeSettings", "SqueezeRun", "ConvergedSqueeze", "require_pymunk", "squeeze",
           "converged_squeeze", "angle_difference_deg", "SimPolygon", "simulation_polygon", "READINGS",
           "Predictor", "distance_deg", "DEFAULT_TOLERANCE_DEG", "SimulationResult", "StepResult", "simulate"]
