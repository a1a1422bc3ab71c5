"""Errors of the duality floor (a branch of the one exception tree)."""
from ..errors import ExactGraspError, PartFileError

__all__ = ["StepRampInputError", "NotMonotoneError"]


class StepRampInputError(PartFileError):
    """The input is not a valid step-ramp function (one line: file, field, problem)."""


class NotMonotoneError(ExactGraspError):
    """Gamma_d in the "literal" reading is not a step-ramp function (not monotone)."""
