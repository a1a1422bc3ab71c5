"""The friction/curvature duality (paper, Theorem 2, section 3.1), exact,
closed and verified.  A floor above :mod:`exactgrasp.mechanics`: nothing
below imports it.

* :func:`dual` -- step-ramp function -> :class:`DualResult` (a GP part whose
  zero-friction grasp function is the input, verified by the general
  machinery, or the exact reason none exists).
* :func:`gamma_d_of`, :func:`from_pieces_json`, :func:`from_half_turn`, :func:`load_pieces` -- inputs.
* :func:`feasibility`, :func:`paper_closes`, :func:`paper_defined` -- the
  closure theorem's predicates (docs/duality.md).
* :func:`symmetral` -- Figure 6's first step, A -> (A - A)/2.
"""
from .closure import feasibility, paper_closes, paper_defined
from .dual import DualResult, dual, coordinate_sizes, PAPER, CORRECTED
from .errors import NotMonotoneError, StepRampInputError
from .stepramp import canonical, from_half_turn, from_pieces_json, gamma_d_of, load_pieces, validate
from .symmetral import symmetral

__all__ = ["dual", "DualResult", "coordinate_sizes", "PAPER", "CORRECTED", "feasibility", "paper_closes",
           "paper_defined", "gamma_d_of", "from_half_turn", "from_pieces_json", "load_pieces", "validate", "canonical",
           "symmetral", "StepRampInputError", "NotMonotoneError"]


def dual_part(part, mu, reading: str = "path"):
    """The verified dual GP part (a PartSpec, read back from its file) of a
    part's Gamma_d at rational mu: the part to plan on at zero friction.
    Raises ExactGraspError with the exact reason when no dual exists."""
    from ..errors import ExactGraspError
    r = dual(gamma_d_of(part, mu, reading), name=f"{getattr(part, 'name', 'part')}-dual")
    if not (r.feasible and r.verified):
        raise ExactGraspError(f"no verified dual: {r.reason}")
    return r.part_spec


__all__.append("dual_part")
