"""Replaying a plan with push-grasps in the engine, beside the exact predictions.

Each action of the plan is run in pymunk from where the previous one left
the part: a squeeze by :func:`.engine.converged_squeeze`, a push-grasp by
:func:`.push_engine.push_grasp` (the upper jaw pushes, then the lower jaw
closes).  The exact prediction of every step comes from the library: the
zero-friction grasp function for squeezes, the push function
(:mod:`exactgrasp.mechanics.push`, applied exactly through
:class:`exactgrasp.planning.push.PushGraspAction`) for push-grasps.  The
simulation is judged within a tolerance (a float cross-check, never a
decision).  Zero friction only: a frictional squeeze beside a push-grasp is
not predicted here (say so, refuse in one line).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction

from ..errors import UnsupportedError
from ..numbers import Orientation
from .engine import SqueezeSettings, angle_difference_deg, converged_squeeze
from .outline import simulation_polygon
from .push_engine import PushSettings, push_grasp

__all__ = ["MixedStep", "MixedReplay", "simulate_mixed", "near_direction"]


def near_direction(deg: float) -> Orientation:
    """A rational direction within about 1e-9 degrees of ``deg`` (the exact
    start the library predicts from)."""
    a = math.radians(deg)
    return Orientation(Fraction(math.cos(a)).limit_denominator(10 ** 12),
                       Fraction(math.sin(a)).limit_denominator(10 ** 12))


@dataclass(frozen=True)
class MixedStep:
    kind: str
    action_deg: float
    relative_start_deg: float
    simulated_deg: float          # world, after the action
    after_push_deg: float | None  # world, after the push phase (push-grasps)
    predicted_deg: float          # world, exact prediction from the simulated start
    distance_deg: float
    agrees: bool

    def to_json(self) -> dict:
        return dict(self.__dict__)


@dataclass(frozen=True)
class MixedReplay:
    name: str
    start_deg: float
    steps: tuple
    tolerance_deg: float
    polygon_kind: str

    @property
    def final_deg(self):
        return self.steps[-1].simulated_deg if self.steps else self.start_deg

    @property
    def agrees(self) -> bool:
        return all(s.agrees for s in self.steps)

    def to_json(self) -> dict:
        return {"part": self.name, "start_deg": self.start_deg, "tolerance_deg": self.tolerance_deg,
                "simulated_polygon": self.polygon_kind, "final_deg": self.final_deg, "agrees": self.agrees,
                "steps": [s.to_json() for s in self.steps]}


def simulate_mixed(hull, gamma, start_deg: float, actions_deg, kinds, mu=0, tol: float = 0.5,
                   squeeze_settings: SqueezeSettings = SqueezeSettings(), push_settings: PushSettings = PushSettings(),
                   name="part", progress=None) -> MixedReplay:
    """Run the plan (world-frame gripper angles, one kind per action) from
    ``start_deg``; each step is predicted exactly from the *simulated* start
    of that step, so errors do not accumulate in the comparison."""
    if mu != 0:
        raise UnsupportedError("simulate with push-grasps: zero friction only (--mu 0); a frictional squeeze "
                               "beside a push-grasp is not predicted")
    from ..mechanics.push import push_function
    from ..planning.push import PushGraspAction
    poly = simulation_polygon(hull, squeeze_settings.facet_deg)
    pa = None
    psi = start_deg
    steps = []
    for i, (phi, kind) in enumerate(zip(actions_deg, kinds)):
        rel = (psi - phi) % 360.0
        exact_rel = near_direction(rel)
        if kind == "push-grasp":
            if pa is None:
                pa = PushGraspAction(push_function(hull))
            run = push_grasp(poly.verts, rel, float(mu), push_settings)
            out_rel, after_push = run.final_deg, (phi + run.push_deg) % 360.0
            pred = pa.single(exact_rel, Orientation(1, 0)).degrees()
        elif kind == "squeeze":
            run = converged_squeeze(poly.verts, rel, float(mu), squeeze_settings)
            out_rel, after_push = run.final_deg, None
            pred = gamma(exact_rel).degrees()
        else:
            raise UnsupportedError(f"action kind {kind!r}: use squeeze or push-grasp")
        sim = (phi + out_rel) % 360.0
        pred_w = (phi + pred) % 360.0
        dist = angle_difference_deg(sim, pred_w)
        steps.append(MixedStep(kind, phi, rel, sim, after_push, pred_w, dist, dist <= tol))
        if progress is not None:
            progress(i, steps[-1])
        psi = sim
    return MixedReplay(name, start_deg, tuple(steps), tol, poly.kind)
