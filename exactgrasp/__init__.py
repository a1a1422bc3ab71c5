"""exactgrasp: the mechanics of parallel-jaw grasping, computed exactly.

Implements Rao & Goldberg, *Friction and Part Curvature in Parallel-Jaw
Grasping* (1994) in exact arithmetic.  Floors, from the ground up:
``algebra`` (polynomials, python-flint), ``numbers`` (real algebraic numbers,
orientations), ``parts`` (parser, part model, exact convex hull),
``mechanics`` (contact events, diameter function, grasp functions), then the
CLI and plots.

>>> from exactgrasp import PartSpec, grasp_function
>>> g = grasp_function(PartSpec("2x1", points=((0, 0), (2, 0), (2, 1), (0, 1))))
>>> [str(p.start) for p in g.steps()]
['atan2(2, 1)', 'atan2(2, -1)', 'atan2(-2, -1)', 'atan2(-2, 1)']
"""
from .errors import ExactGraspError, PartFileError, DegeneratePartError, UnsupportedError, LimitExceededError
from .numbers import Real, Orientation, Interval
from .parts.model import PartSpec, RationalArc
from .parts.hull import Hull, convex_hull
from .mechanics import StepRampFunction, Piece, grasp_function, contact_events, slope_runs
from .mechanics import (FrictionalSet, frictional_orientations, deterministic_map, NondeterministicMap,
                        Bounds, theorem3_bounds)

__version__ = "0.1.0"

__all__ = [
    "ExactGraspError", "PartFileError", "DegeneratePartError", "UnsupportedError", "LimitExceededError",
    "Real", "Orientation", "Interval", "PartSpec", "RationalArc", "Hull", "convex_hull",
    "StepRampFunction", "Piece", "grasp_function", "contact_events", "slope_runs",
    "FrictionalSet", "frictional_orientations", "deterministic_map", "NondeterministicMap",
    "Bounds", "theorem3_bounds",
]
