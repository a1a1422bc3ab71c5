"""One squeeze in a 2D rigid-body engine (pymunk), for the physics cross-check.

This module is the independent, *float* side of the cross-check: it never
decides a mathematical fact of the library.  It closes two jaws on a convex
polygon in pymunk (Chipmunk2D) and reads off the part's final angle.

Set-up (gripper frame of docs/simulation.md; lengths in units of the part's
radius R about its centroid, mass 1):

* the part: a dynamic convex polygon, friction coefficient 1, no gravity
  (a top view of the part lying on the table).  The table is modelled by
  viscous damping of every velocity (``space.damping``: the fraction of
  velocity left after one simulated second, 0.5 by default), i.e. a small
  support drag and no Coulomb support friction;
* the jaws: two wide boxes parallel to the x-axis, friction coefficient
  ``mu`` (pymunk multiplies the two shapes' coefficients, so the jaw-part
  friction is exactly ``mu``), rotation locked, held on the y-axis by groove
  joints, each driven toward the other at the constant speed ``speed`` (R
  per second) by a velocity servo whose force is capped at
  ``squeeze_force``: the jaws close at constant speed until the part resists
  with more than that force (it is wedged, or stable at a minimum of the
  diameter), then they keep squeezing with that force;
* stop: when the jaw gap has decreased by less than 1e-5 R while the drivers
  moved 0.01 R, and the part turns by less than 0.01 radian while the
  drivers move 1 R (|omega| < 0.01 speed / R).

The paper's assumption 6 (section 3) is quasi-static motion: inertial
forces negligible.  The closing speed is the knob: :func:`converged_squeeze`
halves it until the final angle stops changing (by ``convergence_deg``) and
reports every run, so convergence in closing speed is measured, not assumed.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

from ..errors import UnsupportedError

__all__ = ["PYMUNK_MISSING", "SqueezeSettings", "SqueezeRun", "ConvergedSqueeze", "require_pymunk",
           "squeeze", "converged_squeeze", "angle_difference_deg", "part_space", "add_jaw", "JAW_HALF_WIDTH",
           "JAW_THICKNESS"]

PYMUNK_MISSING = "pymunk is not installed: pip install 'exactgrasp[simulate]'"

JAW_HALF_WIDTH = 4.0   # R: the jaws are 8 part radii wide
JAW_THICKNESS = 0.5    # R
_JAW_MASS = 10.0        # part masses


def require_pymunk():
    """The pymunk module; a one-line :class:`UnsupportedError` when it is missing."""
    try:
        import pymunk
    except ImportError:
        raise UnsupportedError(PYMUNK_MISSING) from None
    return pymunk


@dataclass(frozen=True)
class SqueezeSettings:
    """Parameters of the simulated squeeze (lengths in part radii R, times in
    simulated seconds, mass of the part 1).

    Attributes
    ----------
    speed : float
        Closing speed of each jaw in the first (fastest) run.
    halvings : int
        At most this many further runs, each at half the previous speed.
    convergence_deg : float
        Converged when two successive runs end less than this far apart.
    dt : float
        Time step.
    iterations : int
        Constraint-solver iterations per step.
    damping : float
        Fraction of every velocity left after one second (support drag).
    squeeze_force : float
        Force cap of each jaw's velocity servo.
    margin : float
        Initial clearance between each jaw and the part.
    facet_deg : float
        Curved boundary pieces are sampled so that the tangent turns by about
        this much from one vertex to the next (see :mod:`.outline`).
    """

    speed: float = 0.02
    halvings: int = 3
    convergence_deg: float = 0.05
    dt: float = 1e-3
    iterations: int = 50
    damping: float = 1e-3
    squeeze_force: float = 500.0
    margin: float = 0.05
    facet_deg: float = 0.25

    def to_json(self) -> dict:
        return {k: getattr(self, k) for k in self.__dataclass_fields__}


@dataclass(frozen=True)
class SqueezeRun:
    """The outcome of one simulated squeeze at one closing speed.

    ``final_deg`` is the part's final orientation relative to the gripper
    (start + rotation of the body), in [0, 360).  ``stalled`` says the jaws
    stopped (else the time limit was hit), ``escaped`` that the part left the
    jaws (a numerical failure), ``contact_gap`` the final jaw gap minus the
    polygon's height at the final angle (about 0 when both jaws touch).
    ``frames`` (when recorded) are ``(t, x, y, angle_rad, gap)``: the time,
    the part's centroid (y measured from the midline between the jaws), its
    rotation since the start and the jaw gap.
    """

    speed: float
    final_deg: float
    rotation_deg: float
    time: float
    steps: int
    gap: float
    contact_gap: float
    stalled: bool
    escaped: bool
    frames: tuple = field(default=(), repr=False)

    def to_json(self) -> dict:
        return {"speed": self.speed, "final_deg": self.final_deg, "rotation_deg": self.rotation_deg,
                "time_s": self.time, "steps": self.steps, "gap": self.gap, "contact_gap": self.contact_gap,
                "stalled": self.stalled, "escaped": self.escaped}


@dataclass(frozen=True)
class ConvergedSqueeze:
    """Runs at decreasing closing speeds; ``final_deg`` is the slowest run's."""

    runs: tuple
    converged: bool
    change_deg: float | None   # |last - previous| (None with a single run)
    threshold_deg: float = 0.05

    @property
    def final_deg(self) -> float:
        return self.runs[-1].final_deg

    @property
    def last(self) -> SqueezeRun:
        return self.runs[-1]

    def to_json(self) -> dict:
        return {"converged": self.converged, "last_change_deg": self.change_deg,
                "threshold_deg": self.threshold_deg, "runs": [r.to_json() for r in self.runs]}


def angle_difference_deg(a: float, b: float) -> float:
    """The circular distance between two angles in degrees, in [0, 180].

    >>> angle_difference_deg(359.5, 0.25), angle_difference_deg(90, 270)
    (0.75, 180.0)
    """
    d = (a - b) % 360.0
    return min(d, 360.0 - d)


def _height(verts, angle):
    c, s = math.cos(angle), math.sin(angle)
    ys = [s * x + c * y for x, y in verts]
    return max(ys) - min(ys)


def part_space(verts, start_deg: float, iterations: int, damping: float):
    """A pymunk space (no gravity: the table is the plane of the space) with
    the part: the polygon ``verts`` (centred at its centroid, radius 1)
    turned to ``start_deg``, a unit-mass dynamic body.  Returns
    ``(pymunk, space, body, rot)``, ``rot`` the turned vertices."""
    pymunk = require_pymunk()
    th = math.radians(start_deg)
    c, s = math.cos(th), math.sin(th)
    rot = [(c * x - s * y, s * x + c * y) for x, y in verts]
    space = pymunk.Space()
    space.iterations = iterations
    space.collision_slop = 1e-4
    space.damping = damping
    space.gravity = (0.0, 0.0)
    body = pymunk.Body(1.0, pymunk.moment_for_poly(1.0, rot))
    shape = pymunk.Poly(body, rot, radius=0.0)
    shape.friction, shape.elasticity = 1.0, 0.0
    space.add(body, shape)
    return pymunk, space, body, rot


def add_jaw(pymunk, space, surface: float, sign: int, mu: float, force: float, reach: float):
    """One jaw, a wide box whose contact surface is the line y = surface,
    above the part (``sign`` 1) or below it (-1), with friction ``mu``; it
    slides on a vertical groove of half-length ``reach`` and is driven by a
    kinematic body through a pure velocity servo capped at ``force`` (set
    the driver's velocity to move it).  Returns ``(jaw, driver)``."""
    jaw = pymunk.Body(_JAW_MASS, float("inf"))
    jaw.position = (0.0, surface + sign * JAW_THICKNESS / 2)
    box = pymunk.Poly.create_box(jaw, (2 * JAW_HALF_WIDTH, JAW_THICKNESS))
    box.friction, box.elasticity = float(mu), 0.0
    driver = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
    driver.position = jaw.position
    servo = pymunk.PivotJoint(driver, jaw, (0.0, 0.0), (0.0, 0.0))
    servo.max_bias = 0.0          # a pure velocity servo ...
    servo.max_force = force       # ... with a force cap
    groove = pymunk.GrooveJoint(space.static_body, jaw, (0.0, -reach), (0.0, reach), (0.0, 0.0))
    space.add(jaw, box, driver, servo, groove)
    return jaw, driver


def squeeze(verts, start_deg: float, mu: float, speed: float, settings: SqueezeSettings = SqueezeSettings(),
            record_every: int | None = None) -> SqueezeRun:
    """Squeeze the convex polygon ``verts`` starting at orientation ``start_deg``.

    Parameters
    ----------
    verts : sequence of (float, float)
        Counter-clockwise vertices of the part as drawn in its file, centred
        at the centroid and scaled to radius 1 (:mod:`.outline` makes them).
    start_deg : float
        Initial orientation of the part relative to the gripper.
    mu : float
        Jaw-part friction coefficient.
    speed : float
        Closing speed of each jaw.
    record_every : int, optional
        Record a frame every this many steps (for animations).
    """
    pymunk, space, body, rot = part_space(verts, start_deg, settings.iterations, settings.damping)
    ys = [p[1] for p in rot]
    half = JAW_THICKNESS / 2
    jaws = []
    for sign, surface in ((1, max(ys) + settings.margin), (-1, min(ys) - settings.margin)):
        jaw, driver = add_jaw(pymunk, space, surface, sign, mu, settings.squeeze_force, 100.0)
        driver.velocity = (0.0, -sign * speed)
        jaws.append(jaw)
    top, bottom = jaws

    def gap():
        return (top.position.y - half) - (bottom.position.y + half)

    def frame():
        mid = (top.position.y + bottom.position.y) / 2
        return (t, body.position.x, body.position.y - mid, body.angle, gap())

    dt = settings.dt
    window = 0.01 / speed
    t_max = (max(ys) - min(ys) + 2 * settings.margin) / (2 * speed) * 3 + 2 * window
    check = max(1, int(window / dt / 20))
    hist = []   # (t, gap) every `check` steps
    frames = []
    t, n = 0.0, 0
    stalled = escaped = False
    while t < t_max:
        space.step(dt)
        t += dt
        n += 1
        if record_every and n % record_every == 1:
            frames.append(frame())
        if n % check:
            continue
        x, y = body.position
        if abs(x) > JAW_HALF_WIDTH - 1.0 or not (bottom.position.y < y < top.position.y):
            escaped = True
            break
        g = gap()
        hist.append((t, g))
        k = len(hist) - 1
        while k > 0 and hist[k][0] > t - window:
            k -= 1
        if t - hist[k][0] >= window and hist[k][1] - g < 1e-5 and abs(body.angular_velocity) < 1e-2 * speed:
            stalled = True
            break
    if record_every:
        frames.append(frame())
    angle = body.angle
    return SqueezeRun(speed=speed, final_deg=(start_deg + math.degrees(angle)) % 360.0,
                      rotation_deg=math.degrees(angle), time=t, steps=n, gap=gap(),
                      contact_gap=gap() - _height(rot, angle), stalled=stalled, escaped=escaped,
                      frames=tuple(frames))


def converged_squeeze(verts, start_deg: float, mu: float, settings: SqueezeSettings = SqueezeSettings(),
                      record_every: int | None = None, progress=None, threshold: float | None = None
                      ) -> ConvergedSqueeze:
    """Squeeze at ``settings.speed``, then at half that speed, and so on
    (at most ``settings.halvings`` times), until two successive final angles
    differ by less than ``threshold`` (default ``settings.convergence_deg``;
    :func:`~.replay.simulate` passes the facet angle for a sampled curved
    part, whose shallow facet minima make the result jitter by about that
    much).

    ``progress(run)`` is called after each run.  Frames are recorded for the
    runs when ``record_every`` is given (the last run's are the ones to show).
    """
    if threshold is None:
        threshold = settings.convergence_deg
    runs = []
    speed = settings.speed
    for k in range(settings.halvings + 1):
        run = squeeze(verts, start_deg, mu, speed, settings, record_every=record_every)
        runs.append(run)
        if progress is not None:
            progress(run)
        if len(runs) > 1 and not run.escaped and \
                angle_difference_deg(run.final_deg, runs[-2].final_deg) < threshold:
            break
        speed /= 2
    change = angle_difference_deg(runs[-1].final_deg, runs[-2].final_deg) if len(runs) > 1 else None
    converged = change is not None and change < threshold and not runs[-1].escaped and runs[-1].stalled
    return ConvergedSqueeze(tuple(runs), converged, change, threshold)


def with_overrides(settings: SqueezeSettings, **kw) -> SqueezeSettings:
    """``settings`` with the given fields replaced (None values ignored)."""
    return replace(settings, **{k: v for k, v in kw.items() if v is not None})
