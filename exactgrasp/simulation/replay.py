"""Simulate a squeeze or a plan and set the result beside the exact predictions.

The simulated part is squeezed once per action of the plan (a single squeeze
is the plan with one action at 0 degrees).  Each squeeze is run at decreasing
closing speeds until its final angle stops changing (:mod:`.engine`), and its
final orientation is compared with each exact prediction of :mod:`.predict`:
it *agrees* with a reading when it lies within ``tolerance_deg`` of the
predicted orientation (or of the predicted outcome set).  The same is done
for the simulated polygon's own exact maps when the part had to be sampled
(:mod:`.outline`), which tells the engine's error from the sampling error.
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from ..numbers import Orientation
from .engine import ConvergedSqueeze, SqueezeSettings, angle_difference_deg, converged_squeeze
from .outline import SimPolygon, simulation_polygon
from .predict import READINGS, Predictor, arcs_json, distance_deg

__all__ = ["StepResult", "SimulationResult", "simulate"]

#: default agreement tolerance in degrees (docs/simulation.md: measured errors)
DEFAULT_TOLERANCE_DEG = 0.5


@dataclass(frozen=True)
class StepResult:
    """One action of a simulated plan: the gripper angle, the simulated
    squeeze, and per reading the exact prediction and its distance from the
    simulated final orientation (world frame)."""

    action: Orientation
    action_deg: float
    relative_start_deg: float
    squeeze: ConvergedSqueeze
    simulated_deg: float
    predicted: dict          # reading -> Orientation or list of arcs (part)
    distance: dict           # reading -> float degrees
    polygon_predicted: dict | None
    polygon_distance: dict | None
    start_margin_deg: float  # distance of the relative start from the nearest unstable breakpoint


@dataclass(frozen=True)
class SimulationResult:
    name: str
    mu: Fraction
    start: Orientation
    start_deg: float
    polygon: SimPolygon
    settings: SqueezeSettings
    tolerance_deg: float
    steps: tuple
    planned: bool

    @property
    def final_deg(self) -> float:
        return self.steps[-1].simulated_deg

    @property
    def converged(self) -> bool:
        return all(s.squeeze.converged for s in self.steps)

    def agrees(self, reading: str, polygon: bool = False) -> bool:
        """Does every step end within the tolerance of ``reading``'s prediction?"""
        key = "polygon_distance" if polygon else "distance"
        if polygon and self.polygon.is_part:
            key = "distance"
        return all(getattr(s, key)[reading] <= self.tolerance_deg for s in self.steps)

    def agreeing(self, polygon: bool = False):
        return [r for r, _ in READINGS if self.agrees(r, polygon)]

    def to_json(self) -> dict:
        tol = self.tolerance_deg

        def preds(pred, dist):
            out = {}
            for r, kind in READINGS:
                if kind == "point":
                    out[r] = {"value": str(pred[r]), "value_deg": pred[r].degrees()}
                else:
                    out[r] = {"arcs": arcs_json(pred[r])}
                out[r]["distance_deg"] = dist[r]
                out[r]["agrees"] = dist[r] <= tol
            return out

        steps = []
        for s in self.steps:
            steps.append({
                "action_deg": s.action_deg, "action": str(s.action),
                "relative_start_deg": s.relative_start_deg,
                "simulated_deg": s.simulated_deg,
                "simulated_relative_deg": s.squeeze.final_deg,
                "start_margin_deg": s.start_margin_deg,
                "speed_convergence": s.squeeze.to_json(),
                "predicted": preds(s.predicted, s.distance),
                "polygon_predicted": None if s.polygon_predicted is None
                else preds(s.polygon_predicted, s.polygon_distance),
            })
        return {
            "part": self.name, "mu": str(self.mu), "start": str(self.start), "start_deg": self.start_deg,
            "plan": [str(s.action) for s in self.steps] if self.planned else None,
            "plan_deg": [s.action_deg for s in self.steps] if self.planned else None,
            "final_deg": self.final_deg, "converged": self.converged, "tolerance_deg": tol,
            "agrees": {r: self.agrees(r) for r, _ in READINGS},
            "polygon_agrees": {r: self.agrees(r, polygon=True) for r, _ in READINGS},
            "polygon": {"vertices": self.polygon.n_vertices, "kind": self.polygon.kind,
                        "sampled": self.polygon.kind == "sampled",
                        "facet_deg": self.settings.facet_deg if self.polygon.kind == "sampled" else None},
            "settings": self.settings.to_json(),
            "steps": steps,
        }


def _unstable_points(pred: Predictor):
    """Where a small change of the start changes the outcome: piece starts of
    Gamma (diameter maxima and ramp ends) and ends of F."""
    pts = [p.start for p in pred.gamma.pieces if not p.full]
    if not pred.F.full:
        for a, b in pred.F.intervals:
            pts += [a, b]
    return [p.degrees() for p in pts]


#: the largest friction coefficient handed to the physics engine: beyond it every
#: contact sticks in the engine anyway, and larger exact mu (the grammar allows
#: 1e400) would overflow a float
ENGINE_MU_MAX = 1e6


def engine_mu(mu) -> float:
    """The engine's float friction coefficient for the exact ``mu``: its float,
    capped at :data:`ENGINE_MU_MAX` (the exact predictions use ``mu`` itself).

    >>> engine_mu(Fraction(1, 4)), engine_mu(10 ** 400)
    (0.25, 1000000.0)
    """
    from ..display import display_float

    return min(display_float(mu), ENGINE_MU_MAX)


def simulate(hull, gamma, mu, start: Orientation, start_deg: float, actions=None,
             settings: SqueezeSettings = SqueezeSettings(), tolerance_deg: float = DEFAULT_TOLERANCE_DEG,
             record: bool = False, progress=None, name=None) -> SimulationResult:
    """Simulate squeezing ``hull`` from the exact orientation ``start``
    (``start_deg``: the same in degrees, as simulated) through the plan
    ``actions`` (a list of ``(Orientation, degrees)`` gripper angles in the
    world frame; default: one squeeze at 0), and compare every step with
    the exact predictions at the exact friction coefficient ``mu``.

    ``progress(step_index, run)`` is called after every simulated run;
    ``record`` keeps the frames of the slowest run of every step (animations).
    """
    mu = Fraction(mu)
    planned = actions is not None
    if not planned:
        actions = [(Orientation(1, 0), 0.0)]
    poly = simulation_polygon(hull, settings.facet_deg)
    pred = Predictor(hull, gamma, mu)
    ppred = None if poly.is_part else Predictor(poly.hull, _grasp(poly.hull), mu)
    phis = [a for a, _ in actions]

    def chains(p):
        out = {}
        for r, kind in READINGS:
            out[r] = p.plan_points(r, start, phis) if kind == "point" else p.plan_sets(r, start, phis)
        return out

    part_chain = chains(pred)
    poly_chain = chains(ppred) if ppred is not None else None
    unstable = _unstable_points(pred)
    threshold = (max(settings.convergence_deg, settings.facet_deg) if poly.kind == "sampled"
                 else settings.convergence_deg)
    psi = start_deg % 360.0
    steps = []
    for i, (phi, phi_deg) in enumerate(actions):
        rel = (psi - phi_deg) % 360.0
        cb = (lambda run, i=i: progress(i, run)) if progress else None
        sq = converged_squeeze(poly.verts, rel, engine_mu(mu), settings, record_every=10 if record else None,
                               progress=cb, threshold=threshold)
        if record:   # keep the frames of the run that is shown only
            sq = ConvergedSqueeze(tuple(_no_frames(r) for r in sq.runs[:-1]) + (sq.runs[-1],), sq.converged,
                                  sq.change_deg, sq.threshold_deg)
        psi = (phi_deg + sq.final_deg) % 360.0
        predicted = {r: part_chain[r][i] for r, _ in READINGS}
        distance = {r: distance_deg(psi, predicted[r]) for r in predicted}
        if poly_chain is not None:
            ppredicted = {r: poly_chain[r][i] for r, _ in READINGS}
            pdistance = {r: distance_deg(psi, ppredicted[r]) for r in ppredicted}
        else:
            ppredicted = pdistance = None
        margin = min((angle_difference_deg(rel, u) for u in unstable), default=180.0)
        steps.append(StepResult(phi, phi_deg, rel, sq, psi, predicted, distance, ppredicted, pdistance, margin))
    return SimulationResult(name or hull.name, mu, start, start_deg, poly, settings, tolerance_deg, tuple(steps),
                            planned)


def _grasp(hull):
    from ..mechanics import grasp_function

    return grasp_function(hull)


def _no_frames(run):
    from dataclasses import replace

    return replace(run, frames=())
