"""One push-grasp in the 2D rigid-body engine (pymunk), for the physics cross-check.

The float side of the push-grasp check (docs/push-grasp.md): it never
decides anything in the library.  Set-up as :mod:`.engine` (top view, no
gravity, the table as viscous damping of every velocity, lengths in part
radii R about the centroid, the body's centre of mass at the polygon's
centroid: uniform density), with the push-grasp convention of
docs/conventions.md:

1. **push**: only the *upper* jaw moves, down (-y), at ``speed``; the lower
   jaw waits out of reach.  The part is pushed along the table and turns
   about its centre of mass.  The phase ends when the part has turned by
   less than ``settle_deg`` while the jaw moved ``settle_travel`` R (it
   rests against the jaw at a local minimum of the radius function), or
   after ``max_travel`` R;
2. **close**: the upper jaw stops; the lower jaw comes up at ``speed`` until
   it stalls against the part.

What the engine cannot do: it has no Coulomb friction with the table (the
support is viscous drag, uniform over the body, so the pressure centre is
the centroid: the case of Mason's rule, not every support distribution);
curved parts are inscribed polygons (:mod:`.outline`), whose facets make
shallow extra minima of r near a circular arc's minimum; a start within
about ``settle_deg`` of a maximum of r may sit there (an unstable
equilibrium is a rest in floats); and in step 2 the closing jaw may turn
the part (the model assumes it does not): the run reports the turn
(``close_turn_deg``) instead of hiding it.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from .engine import JAW_HALF_WIDTH, JAW_THICKNESS, add_jaw, part_space

__all__ = ["PushSettings", "PushRun", "push_grasp"]


@dataclass(frozen=True)
class PushSettings:
    """Parameters of a simulated push-grasp (R, simulated seconds, mass 1)."""

    speed: float = 0.2
    dt: float = 1e-3
    iterations: int = 40
    damping: float = 1e-3
    force: float = 500.0
    margin: float = 0.05
    settle_deg: float = 0.01
    settle_travel: float = 0.5
    max_travel: float = 30.0
    close_gap: float = 3.0      # the lower jaw starts this far below the part

    def to_json(self) -> dict:
        return {k: getattr(self, k) for k in self.__dataclass_fields__}


@dataclass(frozen=True)
class PushRun:
    """``push_deg``: orientation after the push (relative to the gripper, in
    [0, 360)); ``final_deg``: after the lower jaw closed; ``settled``: the
    push phase ended by its rest test (not by ``max_travel``)."""

    start_deg: float
    push_deg: float
    final_deg: float
    close_turn_deg: float
    travel: float
    settled: bool
    escaped: bool

    def to_json(self) -> dict:
        return dict(self.__dict__)


def push_grasp(verts, start_deg: float, mu: float, settings: PushSettings = PushSettings(),
               close: bool = True) -> PushRun:
    """Push the convex polygon ``verts`` (centred at its centroid, radius 1)
    with the upper jaw from orientation ``start_deg``, then close the lower jaw."""
    pymunk, space, body, rot = part_space(verts, start_deg, settings.iterations, settings.damping)
    ys = [p[1] for p in rot]
    half = JAW_THICKNESS / 2
    jaws, drivers = [], []
    for sign, surface in ((1, max(ys) + settings.margin), (-1, min(ys) - settings.close_gap)):
        jaw, driver = add_jaw(pymunk, space, surface, sign, mu, settings.force, 1000.0)
        jaws.append(jaw)
        drivers.append(driver)
    top, bottom = jaws
    drivers[0].velocity = (0.0, -settings.speed)
    dt, v = settings.dt, settings.speed
    check = max(1, int(0.01 / v / dt))
    hist = []   # (travel, angle)
    travel, settled, escaped = 0.0, False, False
    n = 0
    while travel < settings.max_travel:
        space.step(dt)
        n += 1
        travel += v * dt
        if n % check:
            continue
        if abs(body.position.x) > JAW_HALF_WIDTH - 1.0:
            escaped = True
            break
        hist.append((travel, body.angle))
        k = len(hist) - 1
        while k > 0 and hist[k][0] > travel - settings.settle_travel:
            k -= 1
        if travel - hist[k][0] >= settings.settle_travel and \
                abs(math.degrees(body.angle - hist[k][1])) < settings.settle_deg and travel > settings.margin + 0.1:
            settled = True
            break
    push_angle = body.angle
    push_deg = (start_deg + math.degrees(push_angle)) % 360.0
    final_deg = push_deg
    if close and not escaped:
        drivers[0].velocity = (0.0, 0.0)
        drivers[1].velocity = (0.0, v)
        last_gap, still = None, 0
        for m in range(int((settings.close_gap + 2 * settings.margin + 4) / v / dt)):
            space.step(dt)
            if m % check:
                continue
            gap = (top.position.y - half) - (bottom.position.y + half)
            if last_gap is not None and last_gap - gap < 1e-6 and abs(body.angular_velocity) < 1e-3:
                still += 1
                if still > 20:
                    break
            else:
                still = 0
            last_gap = gap
        final_deg = (start_deg + math.degrees(body.angle)) % 360.0
    return PushRun(start_deg=start_deg, push_deg=push_deg, final_deg=final_deg,
                   close_turn_deg=math.degrees(body.angle - push_angle), travel=travel, settled=settled,
                   escaped=escaped)
