"""Exact predictions to set beside a simulated squeeze or plan.

For a part (its zero-friction grasp function Gamma and, at mu > 0, its set F
of frictional orientations) and an exact start, this module computes, with
the library's exact maps and no float decision:

* ``zero``: Gamma(theta) (paper, section 1.1);
* ``path`` and ``literal``: the deterministic map Gamma_d in each reading
  (section 1.3 and the proof of Theorem 1; readings as in docs/conventions.md,
  section 2);
* ``wedge`` and ``interval``: the outcome set of the non-deterministic map
  Gamma_n (section 3.3), a list of closed arcs.

A plan (gripper angles phi_1..phi_k in the world frame) is replayed exactly:
action phi squeezes at relative orientation psi - phi and leaves the part at
phi + Gamma(psi - phi); for the non-deterministic readings the whole outcome
set is pushed through every action.

The comparison with a simulated angle (:func:`distance_deg`) is a float
measurement with a stated tolerance; it takes no decision of the library.
"""
from __future__ import annotations

from ..mechanics import NondeterministicMap, deterministic_map, frictional_orientations
from ..mechanics.friction_maps import union_sorted
from ..numbers import Interval, Orientation
from ..numbers.orientation import display_measure_degrees

__all__ = ["READINGS", "Predictor", "distance_deg", "arcs_json"]

#: what is predicted, in report order: (name, kind) with kind "point" or "set"
READINGS = (("zero", "point"), ("path", "point"), ("literal", "point"), ("wedge", "set"), ("interval", "set"))

_ZERO = Orientation(1, 0)


class Predictor:
    """The exact maps of one part at one friction coefficient.

    Parameters
    ----------
    hull : Hull
    gamma : StepRampFunction
        The zero-friction grasp function of ``hull``.
    mu : Fraction
        The exact friction coefficient (0 makes every reading the zero map).
    """

    def __init__(self, hull, gamma, mu):
        self.gamma, self.mu = gamma, mu
        self.F = frictional_orientations(hull, mu)
        self.maps = {"zero": gamma, "path": deterministic_map(gamma, self.F, "path"),
                     "literal": deterministic_map(gamma, self.F, "literal")}
        self.sets = {"wedge": NondeterministicMap(gamma, self.F, "wedge"),
                     "interval": NondeterministicMap(gamma, self.F, "interval")}

    def point(self, reading, theta: Orientation) -> Orientation:
        return self.maps[reading](theta)

    def outcomes(self, reading, theta: Orientation):
        return self.sets[reading].outcomes(theta)

    def plan_points(self, reading, psi: Orientation, actions):
        """World orientations after each action, exactly (a list, one per action)."""
        g = self.maps[reading]
        out = []
        for phi in actions:
            psi = phi + g(psi - phi)
            out.append(psi)
        return out

    def plan_sets(self, reading, psi: Orientation, actions):
        """Outcome sets (lists of closed arcs (lo, hi), world frame) after each action."""
        nmap = self.sets[reading]
        state = [(psi, psi)]
        out = []
        for phi in actions:
            arcs = []
            for lo, hi in state:
                rl, rh = lo - phi, hi - phi
                if lo == hi:
                    rel = nmap.outcomes(rl)
                else:
                    rel = nmap.outcomes_of_interval(Interval(rl, rh)) + nmap.outcomes(rh)
                arcs += [(phi + a, phi + b) for a, b in rel]
            state = union_sorted(arcs, _ZERO)
            out.append(state)
        return out

    def breakpoints(self):
        """The orientations where a prediction changes: starts and fixed points
        of Gamma's pieces and the ends of the intervals of F."""
        pts = []
        for p in self.gamma.pieces:
            if not p.full:
                pts.append(p.start)
            if p.fixed is not None:
                pts.append(p.fixed)
        if not self.F.full:
            for a, b in self.F.intervals:
                pts += [a, b]
        return pts


def _deg_diff(a: float, b: float) -> float:
    d = (a - b) % 360.0
    return min(d, 360.0 - d)


def distance_deg(sim_deg: float, predicted) -> float:
    """Circular distance in degrees (a float, for the tolerance check) from
    a simulated angle to a predicted Orientation or list of closed arcs.

    >>> from exactgrasp import Orientation
    >>> arc = [(Orientation(1, -1), Orientation(1, 1))]      # [315, 45] through 0
    >>> distance_deg(10.0, arc), round(distance_deg(50.0, arc), 9), distance_deg(90.0, Orientation(0, 1))
    (0.0, 5.0, 0.0)
    """
    if isinstance(predicted, Orientation):
        return _deg_diff(sim_deg, predicted.degrees())
    best = 180.0
    for lo, hi in predicted:
        lo_deg = lo.degrees()
        width = 0.0 if lo == hi else display_measure_degrees(lo, hi)
        if (sim_deg - lo_deg) % 360.0 <= width:
            return 0.0
        best = min(best, _deg_diff(sim_deg, lo_deg), _deg_diff(sim_deg, lo_deg + width))
    return best


def arcs_json(arcs):
    """Closed arcs as JSON: ``lo``/``hi`` exact, ``lo_deg``/``hi_deg`` floats
    (``hi_deg`` = ``lo_deg`` + measure, so it may pass 360)."""
    out = []
    for lo, hi in arcs:
        lo_deg = lo.degrees()
        width = 0.0 if lo == hi else display_measure_degrees(lo, hi)
        out.append({"lo": str(lo), "hi": str(hi), "lo_deg": lo_deg, "hi_deg": lo_deg + width})
    return out
