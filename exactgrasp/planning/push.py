"""Sensorless plans mixing squeezes and push-grasps (docs/push-grasp.md).

The paper (Fig. 9) notes that squeezes orient the pie only up to 180
degrees (Gamma(theta + pi) = Gamma(theta) + pi: a squeeze cannot tell the
two jaws apart) and that push-grasps resolve it (section 3, assumption 5;
Goldberg 1993, Brost 1988).  A push-grasp at gripper angle phi takes world
orientation psi to ``phi + P(psi - phi)``, P the push function
(:mod:`~exactgrasp.mechanics.push`); a squeeze, ``phi + Gamma(psi - phi)``.
Over a full turn a squeeze map is its own lift (its pieces already cover 360
degrees; its period pi is one of its symmetries, not the plan's).

A mixed plan orients the part modulo the symmetries common to both maps:
``copies = gcd(copies of Gamma, copies of P)`` (1 for a part without
rotational symmetry, so 360 degrees).  The goal is a state of ``copies``
point masses that the rotation by 360/copies maps onto itself, checked
exactly.

Search: breadth first over exact states (:class:`~exactgrasp.planning.state.State`
up to rotation), with, at every node, one action per open action class of
each kind (:func:`~exactgrasp.planning.search.action_classes`: boundaries are
where a feature of the state crosses a breakpoint of the map).  Open classes
only: a plan never acts on a class boundary (a knife edge).  A push function
whose maxima are transcendental (the pie: the centre of mass involves
atan(3/17)) is applied exactly all the same: each bracketed maximum is
refined against the orientations the state presents (certified signs,
:meth:`~exactgrasp.mechanics.push.CriticalPoint.refine`) and replaced by an
exact proxy on the same side of each of them, so the image is the exact
image.  Every plan returned is verified by :func:`verify_mixed_plan`, exact
propagation from the whole circle, independent of the search.
"""
from __future__ import annotations

import enum
import math
from fractions import Fraction
from collections import deque
from dataclasses import dataclass, field
from math import gcd

from ..errors import ExactGraspError
from ..mechanics.push import PushFunction
from ..numbers import Orientation
from ..numbers.orientation import maybe_multiple_of_2pi, sums_equal
from ..numbers.real import pi_ball
from .maps import period_of
from .nice import nice_direction
from .search import action_classes
from .state import FULL, State, image, image_full
from .verify import as_action_map

__all__ = ["ActionKind", "PushGraspAction", "MixedPlanResult", "plan_push_grasp", "verify_mixed_plan",
           "MixedVerification", "push_period", "certified_margin", "MarginCertificate"]

_ZERO = Orientation(1, 0)


class ActionKind(enum.Enum):
    """What one action of a mixed plan does (JSON: ``action_kinds``)."""

    SQUEEZE = "squeeze"
    PUSH_GRASP = "push-grasp"


class PushGraspAction:
    """A push function seen through the planner's map interface: ``image``
    of a state at gripper angle phi, exact."""

    deterministic = True
    has_ramps = False

    def __init__(self, pf: PushFunction):
        if pf.identity:
            raise ExactGraspError("push-grasp: the radius function is constant (a disk about its centre of "
                                  "mass): a push never turns the part")
        if not pf.fixed_exact:
            raise ExactGraspError("push-grasp: a local minimum of the radius function is transcendental; "
                                  "planning needs exact fixed points")
        self.pf = pf
        self._default = [None if m.exact is not None else nice_direction(m.lo, m.hi) for m in pf.maxima]
        self.starts = [m.exact if m.exact is not None else p for m, p in zip(pf.maxima, self._default)]
        self._exact_g = pf.step_ramp() if pf.exact else None

    def step_function(self, proxies=None):
        """P as a step function (cached when its maxima are exact; else with
        these proxies for the bracketed maxima)."""
        if self._exact_g is not None:
            return self._exact_g
        return self.pf.step_ramp(proxies)

    def map_for(self, xs):
        """The exact step function equal to P on every orientation of xs
        (bracketed maxima replaced by refined proxies)."""
        if self._exact_g is not None:
            return self._exact_g
        proxies = []
        for m in self.pf.maxima:
            if m.exact is not None:
                proxies.append(None)
                continue
            r = m.refine(xs)
            proxies.append(r if isinstance(r, Orientation) else nice_direction(*r))
        return self.pf.step_ramp(proxies)

    def image(self, state: State, phi: Orientation) -> State:
        if state.full:
            return image_full(self.pf.step_ramp(self._default), phi)
        xs = [f - phi for f in state.feature_angles()]
        return image(state, self.map_for(xs), phi)

    def image_full(self) -> State:
        return image_full(self.pf.step_ramp(self._default))

    def single(self, psi: Orientation, phi: Orientation) -> Orientation:
        x = psi - phi
        return self.map_for([x])(x) + phi


def push_period(pf: PushFunction):
    """(T, copies) of the push function: exact from the step function when
    its maxima are exact; otherwise the symmetries of its exact fixed points
    that certified balls on the maxima do not refute (the goal test of a plan
    is exact in any case)."""
    if pf.exact:
        return period_of(pf.step_ramp())
    fx = pf.fixed_points()
    n = len(fx)
    for s in range(1, n + 1):
        if n % s:
            continue
        if s == n:
            return _ZERO, 1
        ok = all(sums_equal(fx[(i + s) % n], fx[0], fx[s], fx[i]) for i in range(n))
        if ok:
            base = fx[s].angle_ball(128) - fx[0].angle_ball(128)
            ok = all(maybe_multiple_of_2pi(pf.maxima[(i + s) % n].angle_ball(128) - pf.maxima[i].angle_ball(128)
                                           - base) for i in range(n))
        if ok:
            return fx[s] - fx[0], n // s
    return _ZERO, 1  # pragma: no cover


@dataclass(frozen=True)
class MixedVerification:
    ok: bool
    final: Orientation | None
    states: tuple
    reason: str = ""


def _is_goal(s: State, k: int, T: Orientation) -> bool:
    if not s.is_points() or len(s.points) != k:
        return False
    if k == 1:
        return True
    pts = sorted(s.points)
    return all((pts[i] + T) == pts[(i + 1) % k] for i in range(k))


def _mixed_period(sq, pa: PushGraspAction):
    Ts, ks = sq.period, sq.copies
    Tp, kp = push_period(pa.pf)
    if Ts is None:
        return Tp, kp
    k = gcd(ks, kp)
    if k == 1:
        return _ZERO, 1
    if k == ks:
        return Ts, k
    if k == kp:
        return Tp, k
    return Ts.times(ks // k), k


def verify_mixed_plan(squeeze_map, push, actions, kinds, start: State = FULL) -> MixedVerification:
    """Push every start through the mixed plan exactly; ``ok`` when the final
    state is one orientation modulo the common period."""
    sq = as_action_map(squeeze_map)
    pa = push if isinstance(push, PushGraspAction) else PushGraspAction(push)
    T, k = _mixed_period(sq, pa)
    s = start
    states = []
    for a, kind in zip(actions, kinds):
        m = sq if ActionKind(kind) is ActionKind.SQUEEZE else pa
        s = m.image(s, a)
        states.append(s)
    if _is_goal(s, k, T):
        return MixedVerification(True, min(s.points), tuple(states))
    why = ("every orientation is still possible" if s.full else
           f"{len(s.arcs)} arc(s) remain" if s.arcs else f"{len(s.points)} orientations remain ({k} copies)")
    return MixedVerification(False, None, tuple(states), why)


@dataclass
class MixedPlanResult:
    """A mixed plan and how exact it is (fields as PlanResult's, plus kinds)."""

    feasible: bool
    actions: list = field(default_factory=list)
    kinds: list = field(default_factory=list)
    final: Orientation | None = None
    period: Orientation | None = None
    period_deg: float = 360.0
    copies: int = 1
    optimal: bool = False
    verified: bool = False
    algorithm: str = ""
    optimality: str = ""
    reason: str = ""
    proven: bool = False
    states: tuple = ()
    nodes: int = 0
    margin: Fraction | None = None        # certified lower bound on the margin, degrees (exact rational)
    margin_reason: str = ""
    margin_per_action_deg: tuple = ()
    lower_bound: int | None = None        # proven: every plan has at least this many actions
    best_margin_upper_deg: float | None = None  # proven: no plan of this length has a larger class margin
    margin_note: str = ""
    typed_degrees: tuple = ()             # the printed decimals (Fractions), each within typed_tol of its action
    typed_tol: Fraction = Fraction(0)

    @property
    def length(self) -> int:
        return len(self.actions) if self.feasible else 0

    @property
    def actions_deg(self):
        """The printed degrees: short decimals inside the safe windows when
        the plan has them (:attr:`typed_degrees`), else the exact actions'
        floats."""
        if self.typed_degrees:
            return [float(q) for q in self.typed_degrees]
        return [a.degrees() for a in self.actions]

    @property
    def margin_lower_deg(self):
        """A certified lower bound of the printed decimals' margin (degrees,
        exact): the exact plan's margin minus how far a decimal may be from
        its exact action."""
        if self.margin is None:
            return None
        return max(Fraction(0), self.margin - self.typed_tol)

    @property
    def action_kinds(self):
        return [k.value for k in self.kinds]


def _open_reps(state, starts, T, k):
    return [c[3] for c in action_classes(state.feature_angles(), starts, T, k) if c[0] == "open"]


def plan_push_grasp(squeeze_map, push, max_nodes: int = 1500, max_levels: int = 12, progress=None,
                    allow_squeeze: bool = True, beam_width: int = 6, beam_levels: int = 60,
                    intervals: bool = True) -> MixedPlanResult:
    """A shortest plan (breadth first over exact states and open action
    classes of both kinds) that orients the part modulo its rotational
    symmetry with squeezes and push-grasps; verified exactly.

    Exact step functions (polygons with an exact centre of mass, zero
    friction) go to the mixed Algorithm A (``intervals``; proven shortest,
    with ``lower_bound``, and the largest class margin among the shortest
    plans by bisection, with ``best_margin_upper_deg``).  Otherwise (ramps,
    bracketed maxima, non-deterministic squeezes, or ``intervals=False``):

    When the breadth-first search passes ``max_nodes`` states, a beam search
    (``beam_width`` states per level, ranked by the float measure of the
    smallest arc holding them: a heuristic that only orders the search) looks
    for some plan; its plan is verified exactly like any other and reported
    as not proven optimal."""
    sq = as_action_map(squeeze_map)
    pa = push if isinstance(push, PushGraspAction) else PushGraspAction(push)
    T, k = _mixed_period(sq, pa)
    base = dict(period=T, period_deg=360.0 / k, copies=k)
    kinds_maps = [(ActionKind.PUSH_GRASP, pa, pa.starts)]
    if allow_squeeze:
        kinds_maps.insert(0, (ActionKind.SQUEEZE, sq, sq.starts))
    exact_classes = pa.pf.exact and all(not getattr(m, "has_ramps", False) and m.deterministic
                                        for _, m, _ in kinds_maps)
    if exact_classes and intervals:
        fast = _plan_by_intervals(sq, pa, kinds_maps, T, k, base, allow_squeeze, progress)
        if fast is not None:
            return fast
    ids = {}
    parent = {}
    queue = deque()
    found = None

    def add(state, depth, src, kind, phi):
        nonlocal found
        key = state.key()
        if key in ids:
            return
        nid = len(ids)
        ids[key] = nid
        parent[nid] = (src, kind, phi)
        if _is_goal(state, k, T):
            found = nid
            return
        queue.append((nid, state, depth))
    ids[FULL.key()] = 0
    parent[0] = None
    for kind, m, _ in kinds_maps:
        add(m.image(FULL, _ZERO), 1, 0, kind, _ZERO)
        if found is not None:
            break
    while found is None and queue:
        nid, s, depth = queue.popleft()
        if depth >= max_levels:
            continue
        if progress is not None:
            progress(depth, len(ids))
        for kind, m, starts in kinds_maps:
            for phi in _open_reps(s, starts, T, k):
                add(m.image(s, phi), depth + 1, nid, kind, phi)
                if found is not None:
                    break
            if found is not None:
                break
        if len(ids) > max_nodes:
            break
    algorithm = ("breadth-first search over exact states, one action per open class of each kind "
                 "(squeezes and push-grasps)" if allow_squeeze else
                 "breadth-first search over exact states, push-grasps only")
    beam_path = None
    if found is None and len(ids) > max_nodes and beam_width:
        beam_path = _beam_search(kinds_maps, T, k, beam_width, beam_levels, progress)
        if beam_path is not None:
            algorithm += (f"; over budget ({max_nodes} states): beam search (width {beam_width}, states ranked by "
                          f"the float measure of their hull, a heuristic only)")
    if found is None and beam_path is None:
        exhausted = not queue and len(ids) <= max_nodes
        return MixedPlanResult(False, algorithm=algorithm, proven=exhausted and exact_classes,
                               reason=("no plan exists among actions inside open classes (every reachable state "
                                       "searched exactly)" if exhausted and exact_classes else
                                       "no plan found within the search budget (not a proof)"), nodes=len(ids),
                               **base)
    acts, kinds = [], []
    if beam_path is not None:
        kinds = [kd for kd, _ in beam_path]
        acts = [phi for _, phi in beam_path]
    else:
        nid = found
        while parent[nid] is not None:
            src, kind, phi = parent[nid]
            acts.append(phi)
            kinds.append(kind)
            nid = src
        acts.reverse()
        kinds.reverse()
    ver = verify_mixed_plan(sq, pa, acts, kinds)
    if not ver.ok:  # pragma: no cover - never hand out an unverified plan
        raise ExactGraspError(f"internal error: the mixed plan does not verify ({ver.reason})")
    if len(acts) == 1:
        optimal, why = True, "proven: one action (no action leaves every orientation possible)"
    elif beam_path is not None:
        optimal, why = False, "not proven optimal: found by the beam search after the exact search ran over budget"
    elif exact_classes:
        optimal, why = True, ("proven among plans acting inside open classes: breadth-first search over every "
                              "open class of both kinds (complete for step functions)")
    else:
        optimal, why = False, ("not proven optimal: shortest found over one action per open class (a map with "
                               "ramps, or push maxima known by certified brackets, makes the classes approximate)")
    lower = len(acts) if optimal else None
    if not optimal:
        lb = _ramp_bound(sq, pa, k, allow_squeeze)
        if lb is not None and lb >= len(acts):
            optimal, lower = True, len(acts)
            why = ("proven by the interval lower bound over both kinds (Algorithm A' on certified enclosures): "
                   f"every plan has at least {lb} actions")
        elif lb is not None:
            lower = lb
            why += (f"; proven lower bound {lb} actions (Algorithm A' over both kinds, on certified enclosures)")
    # the actions towards the centres of their windows (same length, larger certified margin)
    acts, cert = centred_plan(sq, pa, acts, kinds)
    ver = verify_mixed_plan(sq, pa, acts, kinds)
    if not ver.ok:  # pragma: no cover - centred_plan keeps verified plans only
        raise ExactGraspError(f"internal error: the centred plan does not verify ({ver.reason})")
    from .robust import decimal_degrees
    margin = cert.lower_deg
    tol = min(Fraction(margin) / 100, Fraction(1, 2000)) if margin else Fraction(1, 2000)
    return MixedPlanResult(True, actions=acts, kinds=kinds, final=ver.final, optimal=optimal, verified=True,
                           algorithm=algorithm, optimality=why, states=ver.states, nodes=len(ids),
                           margin=margin, margin_reason=cert.reason,
                           margin_per_action_deg=cert.per_action_deg, lower_bound=lower,
                           typed_degrees=tuple(decimal_degrees(acts, tol)), typed_tol=tol, **base)


def _ramp_bound(sq, pa, k, allow_squeeze):
    """The mixed A' lower bound (:func:`~exactgrasp.planning.push_intervals.mixed_ramp_lower_bound`)
    for parts without rotational symmetry and deterministic squeezes, or None."""
    from .push_intervals import mixed_ramp_lower_bound, push_table, squeeze_table
    if k != 1 or not sq.deterministic or not getattr(sq, "monotone", False):
        return None
    tables = [push_table(pa.pf, 1)]
    if allow_squeeze:
        tables.append(squeeze_table(sq, 1))
    if any(t is None for t in tables):
        return None
    lb, _ = mixed_ramp_lower_bound(tables)
    return lb


def _plan_by_intervals(sq, pa, kinds_maps, T, k, base, allow_squeeze, progress):
    """The mixed Algorithm A (:mod:`~exactgrasp.planning.push_intervals`):
    the shortest plan, proven, then the largest class margin among the plans
    of that length (bisection, with its proven upper bound); None when the
    interval argument does not apply (the caller searches states)."""
    from .push_intervals import best_mixed_plan, mixed_applies, mixed_interval_plan
    from .robust import decimal_degrees
    maps = [(kind, m.g if kind is ActionKind.SQUEEZE else pa.step_function()) for kind, m, _ in kinds_maps]
    if mixed_applies(maps, k):
        return None
    algorithm = ("Algorithm A over squeezes and push-grasps (interval lower bound)" if allow_squeeze else
                 "Algorithm A over push-grasps (interval lower bound)")
    ia = mixed_interval_plan(maps, k, progress=progress)
    if ia.actions is None:
        return MixedPlanResult(False, algorithm=algorithm, proven=True,
                               reason="no plan exists: the widths of the interval argument stop growing below "
                                      "the hull of every first action's fixed points (proven)", **base)
    L = len(ia.actions)
    acts, kinds = list(ia.actions), list(ia.kinds)
    best = best_mixed_plan(maps, k, L) if L >= 2 else None
    upper, note = None, ""
    if best is not None:
        if verify_mixed_plan(sq, pa, best.actions, best.kinds).ok:
            acts, kinds = list(best.actions), list(best.kinds)
            upper = best.upper_deg
            note = (f"the largest class margin among all {L}-action plans is below {upper:.6f} deg (proven: no chain "
                    f"of class windows that wide); this plan's certified margin is below it by the bisection's "
                    f"relative step and the centring")
    ver = verify_mixed_plan(sq, pa, acts, kinds)
    if not ver.ok:  # pragma: no cover - never hand out an unverified plan
        raise ExactGraspError(f"internal error: the interval plan does not verify ({ver.reason})")
    cert = certified_margin(sq, pa, acts, kinds)
    lower, per, reason = cert.lower_deg, cert.per_action_deg, cert.reason
    if best is not None and acts == list(best.actions):
        cc = best.certificate
        if lower is None or cc.lower_deg > lower:
            lower, per, reason = cc.lower_deg, cc.per_action_deg, ""
    if L == 1:
        why = "proven: one action (no action leaves every orientation possible)"
    else:
        why = (f"proven by the interval lower bound (Algorithm A over squeezes and push-grasps): every plan has at "
               f"least {ia.lower_bound} actions")
    tol = min(Fraction(lower) / 100, Fraction(1, 2000)) if lower else Fraction(1, 2000)
    return MixedPlanResult(True, actions=acts, kinds=kinds, final=ver.final, optimal=True, verified=True,
                           algorithm=algorithm, optimality=why, states=ver.states, nodes=0,
                           margin=lower, margin_reason=reason, margin_per_action_deg=per,
                           lower_bound=ia.lower_bound, best_margin_upper_deg=upper, margin_note=note,
                           typed_degrees=tuple(decimal_degrees(acts, tol)), typed_tol=tol, **base)


def _hull_measure(state: State, T: Orientation, k: int) -> float:
    """Float measure (degrees) of the smallest arc holding one period's copy
    of the state, plus a small count of features: for ranking only."""
    if state.full:
        return 1e9
    per = 360.0 / k
    xs = sorted({round(f.degrees() % per, 9) for f in state.feature_angles()})
    if not xs:
        return 1e9
    gaps = [b - a for a, b in zip(xs, xs[1:])] + [xs[0] + per - xs[-1]]
    arcs = sum(1 for _ in state.arcs)
    return per - max(gaps) + 1e-3 * (len(state.points) + 10 * arcs)


def _beam_search(kinds_maps, T, k, width, levels, progress):
    level = []
    for kind, m, _ in kinds_maps:
        s = m.image(FULL, _ZERO)
        if _is_goal(s, k, T):
            return [(kind, _ZERO)]
        level.append((_hull_measure(s, T, k), s, [(kind, _ZERO)]))
    seen = {s.key() for _, s, _ in level}
    for depth in range(2, levels + 1):
        cand = []
        for _, s, path in level:
            for kind, m, starts in kinds_maps:
                for phi in _open_reps(s, starts, T, k):
                    t = m.image(s, phi)
                    if _is_goal(t, k, T):
                        return path + [(kind, phi)]
                    key = t.key()
                    if key in seen:
                        continue
                    seen.add(key)
                    cand.append((_hull_measure(t, T, k), t, path + [(kind, phi)]))
        if progress is not None:
            progress(depth, len(seen))
        if not cand:
            return None
        cand.sort(key=lambda c: c[0])
        level = cand[:width]
    return None


# ----------------------------------------------------------------- margins

@dataclass(frozen=True)
class MarginCertificate:
    """A certified lower bound on the margin of a mixed plan (docs/push-grasp.md,
    section 8): ``lower_deg`` (an exact rational number of degrees, or None
    with ``reason``) and the bound each action allows (``per_action_deg``,
    floats, the first action None: any error of it only rotates everything)."""

    lower_deg: Fraction | None
    per_action_deg: tuple = ()
    reason: str = ""


def _ball_deg(x):
    return x * 180 / pi_ball()


def _ccw_ball(a_ball, b_ball):
    """(b - a) reduced into [0, 2 pi) as a ball (a, b: angle balls, radians)."""
    two_pi = 2 * pi_ball()
    v = b_ball - a_ball
    k = math.floor(float(v.mid()) / float(two_pi.mid()))
    v = v - k * two_pi
    if v.upper() >= two_pi.lower():
        # straddles 2 pi: the true value may be just above 0; never overstate it
        v = v - two_pi
    return v


def _breakpoint_ball(x, prec):
    return x.angle_ball(prec)


def certified_margin(squeeze_map, push, actions, kinds, prec: int = 128) -> MarginCertificate:
    """A certified lower bound eps on the margin: every execution with
    |d_i| <= eps orients the part (docs/push-grasp.md, section 8).

    Sufficient condition, checked along the exact propagation.  After the
    first action the state is its exact points, each carried with the index
    j of the last action that moved it (its perturbed position is the exact
    one plus d_j).  At action i a point's relative orientation is then off by
    d_j - d_i, within 2 eps: if it lies inside its piece at a certified
    distance > 2 eps from both ends, it stays in that piece.  On a step it
    goes to the fixed point, carried by i; on a ramp it stays, still carried
    by j.  Two points that meet must be carried by the same index (otherwise
    an error would pull them apart).  The first action's error only rotates
    everything."""
    sq = as_action_map(squeeze_map)
    pa = push if isinstance(push, PushGraspAction) else PushGraspAction(push)
    if not sq.deterministic:
        return MarginCertificate(None, (), "a non-deterministic squeeze map: not certified by this argument")
    if not actions:
        return MarginCertificate(None, (), "no action")
    k0 = ActionKind(kinds[0])
    s1 = (sq if k0 is ActionKind.SQUEEZE else pa).image(FULL, actions[0])
    if s1.full or s1.arcs:
        return MarginCertificate(None, (None,), "the first action leaves arcs: not certified by this argument")
    pts = {p: 0 for p in s1.points}
    per = [None]
    best = None
    for i in range(1, len(actions)):
        phi, kind = actions[i], ActionKind(kinds[i])
        low = None
        nxt = []
        for p, tag in pts.items():
            rel = p - phi
            if kind is ActionKind.SQUEEZE:
                piece = sq.g.piece_at(rel)
                if piece.full:
                    nxt.append((p if piece.kind == "ramp" else piece.fixed + phi, tag if piece.kind == "ramp" else i))
                    continue
                lo_b, hi_b = piece.start.angle_ball(prec), piece.end.angle_ball(prec)
                out = (p, tag) if piece.kind == "ramp" else (piece.fixed + phi, i)
            else:
                mx = pa.pf.maxima
                proxies = _starts_of(pa, rel)
                piece = pa.step_function([None if m.exact is not None else pr
                                          for m, pr in zip(mx, proxies)]).piece_at(rel)
                t = next(t for t, pr in enumerate(proxies) if pr == piece.start)
                lo_b, hi_b = mx[t].angle_ball(prec), mx[(t + 1) % len(mx)].angle_ball(prec)
                out = (piece.fixed + phi, i)
            r_ball = rel.angle_ball(prec)
            d = min(float(_ccw_ball(lo_b, r_ball).lower()), float(_ccw_ball(r_ball, hi_b).lower()))
            low = d if low is None else min(low, d)
            nxt.append(out)
        pts = {}
        for p, tag in nxt:
            hit = next((q for q in pts if q == p), None)
            if hit is None:
                pts[p] = tag
            elif pts[hit] != tag:
                return MarginCertificate(None, tuple(per), f"action {i + 1} merges points moved by different "
                                                           f"errors: not certified by this argument")
        eps = max(0.0, low) / 2 if low is not None else None
        per.append(None if eps is None else math.degrees(eps))
        if eps is not None:
            best = eps if best is None else min(best, eps)
    if best is None:
        return MarginCertificate(None, tuple(per), "a single action: any error only rotates the result")
    deg = math.degrees(best)
    # a short rational below the certified bound (a ball's lower end, in floats rounded down)
    q = Fraction(math.floor(deg * 1e6 * (1 - 1e-9)), 10 ** 6)
    return MarginCertificate(max(q, Fraction(0)), tuple(per))


def decimal_string(q: Fraction) -> str:
    """A rational with a power-of-ten denominator as a short decimal string
    (the part-file grammar reads it back as the same rational)."""
    from decimal import Decimal
    return format(Decimal(q.numerator) / Decimal(q.denominator), "f")


def _starts_of(pa, rel):
    """Exact breakpoints standing for the maxima, each on the true maximum's side of rel."""
    out = []
    for m in pa.pf.maxima:
        if m.exact is not None:
            out.append(m.exact)
        else:
            r = m.refine([rel])
            out.append(r if isinstance(r, Orientation) else nice_direction(*r))
    return out


def _direction_near(rad: float, half_width: float) -> Orientation:
    """The simplest rational direction within half_width (radians) of rad."""
    def o(t):
        return Orientation(Fraction(math.cos(t)).limit_denominator(10 ** 12), Fraction(math.sin(t)).limit_denominator(10 ** 12))
    return nice_direction(o(rad - half_width), o(rad + half_width))


def centred_plan(squeeze_map, push, actions, kinds):
    """Move the actions towards the centres of their windows (docs/push-grasp.md,
    section 8): action i moves by delta inside the window that keeps every
    point in its piece, and every later action moves with it (a step map
    commutes with rotations, so the later states only rotate).  Each move is
    kept only when the plan still verifies and its certified margin grows.
    Returns (actions, MarginCertificate)."""
    sq = as_action_map(squeeze_map)
    pa = push if isinstance(push, PushGraspAction) else PushGraspAction(push)
    best = certified_margin(sq, pa, actions, kinds)
    if best.lower_deg is None:
        return list(actions), best
    acts = list(actions)
    for i in range(1, len(acts)):
        ver = verify_mixed_plan(sq, pa, acts[:i], kinds[:i])
        s = ver.states[-1]
        if s.full or s.arcs:
            break
        kind = ActionKind(kinds[i])
        lo_room, hi_room = None, None
        ok = True
        for p in s.points:
            rel = p - acts[i]
            if kind is ActionKind.SQUEEZE:
                piece = sq.g.piece_at(rel)
                if piece.kind != "step" or piece.full:
                    ok = False
                    break
                a_b, b_b = piece.start.angle_ball(64), piece.end.angle_ball(64)
            else:
                mx = pa.pf.maxima
                proxies = _starts_of(pa, rel)
                piece = pa.step_function([None if m.exact is not None else pr
                                          for m, pr in zip(mx, proxies)]).piece_at(rel)
                t = next(t for t, pr in enumerate(proxies) if pr == piece.start)
                a_b, b_b = mx[t].angle_ball(64), mx[(t + 1) % len(mx)].angle_ball(64)
            r_b = rel.angle_ball(64)
            dl, dh = float(_ccw_ball(a_b, r_b).mid()), float(_ccw_ball(r_b, b_b).mid())
            lo_room = dl if lo_room is None else min(lo_room, dl)
            hi_room = dh if hi_room is None else min(hi_room, dh)
        if not ok or lo_room is None:
            continue
        delta = (lo_room - hi_room) / 2          # phi + delta: rel - delta sits mid-window
        width = (lo_room + hi_room) / 2
        new_i = _direction_near(acts[i].radians() + delta, width / 8)
        shift = new_i - acts[i]
        cand = acts[:i] + [new_i] + [a + shift for a in acts[i + 1:]]
        if not verify_mixed_plan(sq, pa, cand, kinds).ok:
            continue
        cert = certified_margin(sq, pa, cand, kinds)
        if cert.lower_deg is not None and cert.lower_deg > best.lower_deg:
            acts, best = cand, cert
    return acts, best
