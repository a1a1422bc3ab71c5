"""Mechanics (floor 4): contact events, diameter function, grasp functions."""
from .steps import Piece, StepRampFunction, STEP, RAMP
from .diameter import ContactEvent, contact_events, slope_runs, diameter_float
from .grasp import grasp_function, grasp_from_runs

__all__ = ["Piece", "StepRampFunction", "STEP", "RAMP", "ContactEvent", "contact_events",
           "slope_runs", "diameter_float", "grasp_function", "grasp_from_runs"]
