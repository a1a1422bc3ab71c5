"""Mechanics (floor 4): contact events, diameter function, grasp functions."""
from .steps import Piece, StepRampFunction, STEP, RAMP
from .diameter import ContactEvent, contact_events, slope_runs, diameter_float
from .grasp import grasp_function, grasp_from_runs

__all__ = ["Piece", "StepRampFunction", "STEP", "RAMP", "ContactEvent", "contact_events",
           "slope_runs", "diameter_float", "grasp_function", "grasp_from_runs"]
from .friction import FrictionalSet, frictional_orientations
from .friction_maps import deterministic_map, NondeterministicMap, DETERMINISTIC_READINGS, NONDETERMINISTIC_READINGS
from .bounds import Bounds, theorem3_bounds, critical_friction, mu_disk, fixed_points_frictional

__all__ += ["FrictionalSet", "frictional_orientations", "deterministic_map", "NondeterministicMap",
            "DETERMINISTIC_READINGS", "NONDETERMINISTIC_READINGS", "Bounds", "theorem3_bounds",
            "critical_friction", "mu_disk", "fixed_points_frictional"]
