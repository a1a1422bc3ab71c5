"""Friction bounds of Theorem 3 and Figure 13 (paper section 3.3).

* ``alpha1``: the minimum fixed-point offset over all steps, the offset of a
  step [a, c) with fixed point b being min(b - a, c - b);
* ``alpha2``: the maximum step measure.  The paper writes "the measure of this
  step is simply |c - b|"; the measure of [a, c) is |c - a|, and exactgrasp
  implements |c - a| and keeps |c - b| available for comparison.  Statement
  2's proof needs F = S^1 at alpha >= alpha2.  What is true, for polygons:
  on a step [a, c) with fixed point b, the angle phi between p - q and the
  jaw normal (tan phi = |d'| / d) is at most the distance from theta to the
  end of the step on its side of b (going away from a step end phi grows at
  rate 1 on vertex-vertex events and only drops at kinks), so F = S^1 once
  alpha > max over the steps of max(b - a, c - b), the larger side of a step,
  the two equal when no step has a kink.  That side is
  below the measure |c - a|, so alpha >= alpha2 gives F = S^1 with room to
  spare; half the measure is *not* enough when b is off-centre (the triangle
  (0,0), (4,0), (1,3): half its largest step is 35.78 deg, its larger side
  45 deg, and F = S^1 exactly for alpha > 45 deg, i.e. mu > mu_disk = 1).
  |c - b| alone is not enough either (b - a may be the larger side).  For
  curved parts exactgrasp does not rely on this: F = S^1 exactly when mu >
  mu_disk, computed directly;
* ``mu1 = tan(alpha1)``, ``mu2 = tan(alpha2)`` (None when alpha2 >= pi/2);
* the critical friction of Figure 13: the threshold of mu below which no
  fixed point is frictional.  "A fixed point is frictional" has two readings, both
  implemented: ``"closure"`` (the paper's Figure 13: frictional as soon as the
  configurations on *either* side are, i.e. b in the closure of F; threshold
  min of the two side slopes |d'|/d) and ``"interior"`` (b in the open set F:
  both sides frictional; threshold the larger slope).  The paper states that
  for polygons the closure threshold equals tan(alpha1); exactgrasp checks it
  instead of assuming it;
* ``mu_disk``: the supremum of |d'| / d; F is all of S^1 exactly when
  mu > mu_disk (then the part behaves like a disk); at mu = mu_disk finitely
  many orientations are not frictional.

All values are exact (``Real``; rationals for rational polygons).
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from ..algebra import poly as P
from ..numbers import Orientation, Real, as_real, rational_between
from ..numbers.orientation import measure, measure_cmp
from ..parts import branch
from ..parts.hull import Hull
from .diameter import contact_events, ordered_pair
from .friction import contact_points, frictional_orientations
from . import circle_friction as _circ
from . import curve_friction as _curve
from .grasp import grasp_function
from .steps import StepRampFunction

__all__ = ["Bounds", "theorem3_bounds", "step_offsets", "tan_of", "slope_ratio", "mu_disk",
           "critical_friction", "fixed_points_frictional"]

HALF_PI = Orientation(0, 1)


def tan_of(a: Orientation):
    """tan of an angle in [0, pi/2) (exact); None for angles >= pi/2 (read
    as "no bound": infinite for mu1, "none" for mu2)."""
    if not a < HALF_PI:
        return None
    return as_real(a.y) / as_real(a.x) if not (isinstance(a.x, int) and isinstance(a.y, int)) else Fraction(a.y, a.x)


def _representative_steps(gamma: StepRampFunction):
    """The steps of Gamma, one per pair {step, step + pi} when Gamma is known
    to commute with the half turn (the pairs have equal offsets and measures,
    so comparing both would only meet exact ties)."""
    ps = gamma.pieces
    n = len(ps)
    if getattr(gamma, "_pi_periodic", False) and n % 2 == 0 and gamma._shift_plausible(n // 2):
        ps = ps[: n // 2]
    return [p for p in ps if p.kind == "step"]


def _step_triples(gamma: StepRampFunction):
    """Per representative step: ((a, c) measure, (x, y) offset, (b, c) right
    part) as pairs of orientations whose ccw measure is the value; the offset
    min(b - a, c - b) is chosen by comparison (no difference is built)."""
    out = []
    for p in _representative_steps(gamma):
        a, b, c = p.start, p.fixed, p.end
        if b == a or b == c:
            off = (a, a)
        else:
            off = (a, b) if measure_cmp(a, b, b, c) < 0 else (b, c)
        out.append(((a, c), off, (b, c)))
    return out


def _extreme(pairs, largest):
    best = pairs[0]
    for q in pairs[1:]:
        c = measure_cmp(q[0], q[1], best[0], best[1])
        if (c > 0) if largest else (c < 0):
            best = q
    return best


def _as_angle(pair):
    a, b = pair
    return Orientation(1, 0) if a is b else measure(a, b)


def step_offsets(gamma: StepRampFunction):
    """Per step: (measure c - a, offset min(b - a, c - b), c - b), exact
    Orientations (constructed; :func:`theorem3_bounds` compares first and
    builds only the extremes)."""
    return [(_as_angle(m), _as_angle(o), _as_angle(r)) for m, o, r in _step_triples(gamma)]


def slope_ratio(event, theta: Orientation):
    """|d'| / d = |D| / d of the event's configuration at theta (exact).

    On an arc the configuration is a function of the contact parameter, so
    the ratio is built in one elimination from the contact polynomials of
    :mod:`exactgrasp.parts.branch` (D and d in the arc parameter, or in the
    pair of parameters for two arcs), not by arithmetic on the contact
    coordinates (whose minimal polynomials would multiply)."""
    u, l = event.upper, event.lower
    if _curve.is_curve_partner_event(event):
        return _curve.slope_ratio(event, theta)
    if _circ.is_circle_event(event):
        r = _circ.slope_ratio(event, theta)
        return Fraction(r) if isinstance(r, int) else r
    if u.is_arc or l.is_arc:
        r = _arc_slope_ratio(event, theta)
    else:
        (px, py), (qx, qy) = contact_points(event, theta)
        nx, ny = theta.y, theta.x
        args = (px, py, qx, qy, nx, ny)
        D = lambda px, py, qx, qy, nx, ny: (px - qx) * ny - (py - qy) * nx  # noqa: E731
        d = lambda px, py, qx, qy, nx, ny: (px - qx) * nx + (py - qy) * ny  # noqa: E731
        if all(isinstance(v, (int, Fraction)) for v in args):
            r = abs(Fraction(D(*args)) / Fraction(d(*args)))
            return r
        r = Real.from_expression(D, args, den=d)
    r = abs(r)
    return r.to_fraction() if r.is_rational() else r


def _param(piece, th):
    lo, hi = ordered_pair(piece.t_start, piece.t_end)
    return piece.feature.param_at(th, lo, hi)


def _arc_slope_ratio(event, theta):
    u, l = event.upper, event.lower
    if u.is_arc and l.is_arc:
        A, B = u.feature, l.feature
        t, s_ = _param(u, theta), _param(l, theta.plus_pi())
        _, _, _, d, D = branch._pair_system(branch._key(A), branch._key(B))
        Dd = [(int(i), int(j), int(c)) for (i, j), c in D.to_dict().items()]
        dd = [(int(i), int(j), int(c)) for (i, j), c in d.to_dict().items()]

        def ev(terms):
            return lambda t, s: sum(c * t ** i * s ** j for i, j, c in terms)
        return Real.from_expression(ev(Dd), (t, s_), den=ev(dd))
    if u.is_arc:
        A, pt, t = u.feature, l.feature.point, _param(u, theta)
    else:
        A, pt, t = l.feature, u.feature.point, _param(l, theta.plus_pi())
    D = branch.point_poly(A, pt, "dprime")
    d = branch.point_poly(A, pt, "support")
    Dc, dc = [int(c) for c in D.coeffs()], [int(c) for c in d.coeffs()]
    if not isinstance(t, Real) or t.is_rational():
        tq = t.to_fraction() if isinstance(t, Real) else Fraction(t)
        return Real(Fraction(P.value_at(D, tq)) / P.value_at(d, tq))
    return Real.eval_rational_function(Dc, dc, t)


_RATIOS = {}


def _ratio_ball(e, theta, prec):
    """An arb ball of the slope ratio, or None where only the exact value is
    cheap to get (vertex pairs with rational data; rational-curve arcs)."""
    if _curve.is_curve_partner_event(e):
        return _curve.slope_ratio_ball(e, theta, prec)
    if _circ.is_circle_event(e):
        return _circ.slope_ratio_ball(e, theta, prec)
    return None


def _arb_key(v):
    """An exact arb point (a bound of a ball) as a Fraction, for comparisons."""
    man, exp = v.mid().man_exp()
    man, exp = int(man), int(exp)
    return Fraction(man * 2 ** exp) if exp >= 0 else Fraction(man, 2 ** -exp)


def _extreme_ratio(pairs, largest=True):
    """The exact max (or min) of the slope ratios at ``(event, theta)``
    pairs, deciding with balls first: only the candidates whose balls
    overlap the winner's are built exactly (ties built and compared)."""
    from ..numbers.real import Precision
    exact = {}
    alive = list(range(len(pairs)))
    for prec in (64, 256, 1024):
        balls = {}
        for i in alive:
            if i in exact:
                continue
            with Precision(prec + 32):
                b = _ratio_ball(*pairs[i], prec)
            if b is None:
                exact[i] = _ratio(*pairs[i])
            else:
                balls[i] = b
        bs = {i: (as_real(exact[i])._ball(prec) if i in exact else balls[i]) for i in alive}
        fin = [i for i in alive if bs[i].is_finite()]
        if not fin:
            continue
        # the winner's ball overlaps [bar, ...) (largest) or (..., bar]
        if largest:
            bar = max((bs[i].lower() for i in fin), key=_arb_key)
            alive = [i for i in alive if not (i in fin and bs[i].upper() < bar)]
        else:
            bar = min((bs[i].upper() for i in fin), key=_arb_key)
            alive = [i for i in alive if not (i in fin and bs[i].lower() > bar)]
        if len(alive) == 1:
            break
    vals = [exact[i] if i in exact else _ratio(*pairs[i]) for i in alive]
    best = vals[0]
    for v in vals[1:]:
        if (v > best) if largest else (v < best):
            best = v
    return best


def _ratio(e, theta):
    """slope_ratio, cached per (event, theta) object pair."""
    k = (id(e), id(theta))
    hit = _RATIOS.get(k)
    if hit is not None and hit[0] is e and hit[1] is theta:
        return hit[2]
    if len(_RATIOS) > 20000:
        _RATIOS.clear()
    v = slope_ratio(e, theta)
    _RATIOS[k] = (e, theta, v)
    return v


def _pi_partner_key(gamma, p):
    """The index of the step in its half-turn pair (same key for p and p + pi)."""
    ps = gamma.pieces
    n = len(ps)
    i = next(k for k, q in enumerate(ps) if q is p)  # identity: no exact piece comparisons
    if getattr(gamma, "_pi_periodic", False) and n % 2 == 0 and gamma._shift_plausible(n // 2):
        return i % (n // 2)
    return i


def _events_at(events, theta):
    """(event on the left of theta, event on the right of theta)."""
    left = right = None
    for i, e in enumerate(events):
        if e.start == theta:
            right = e
            left = events[i - 1]
            return left, right
    from ..numbers.orientation import ccw_between
    for e in events:
        if ccw_between(e.start, theta, e.end):
            return e, e
    raise ValueError("orientation not covered")  # pragma: no cover


READINGS = ("closure", "interior")


def critical_friction(hull: Hull, gamma: StepRampFunction | None = None, events=None, reading="closure"):
    """(mu_crit, per_fixed_point): the frictional threshold of the fixed
    points (Figure 13), in the given reading (module docstring).  In the
    "closure" reading no fixed point is in the closure of F for mu < mu_crit
    and some is for mu > mu_crit; at mu = mu_crit > 0 on a polygon the fixed
    point that attains it is in the closure of F (on its boundary: the slope
    ratio of a vertex pair is below its limit next to the fixed point).  In
    the "interior" reading no fixed point is in F iff mu <= mu_crit.
    Smooth fixed points (d' = 0 inside an arc contact) give 0: they are
    frictional for every mu > 0."""
    if reading not in READINGS:
        raise ValueError(f"reading must be one of {', '.join(READINGS)}, not {reading!r}")
    pick = min if reading == "closure" else max
    gamma = grasp_function(hull) if gamma is None else gamma
    events = contact_events(hull) if events is None else events
    per = []
    # the ratio at b + pi is the ratio at b (the jaws swap): solve one of each pair
    seen = {}
    for p in gamma.steps():
        b = p.fixed
        key = _pi_partner_key(gamma, p)
        if key in seen:
            per.append((b, seen[key]))
            continue
        l, r = _events_at(events, b)
        v = _extreme_ratio([(l, b), (r, b)], largest=pick is max) if l is not r else _ratio(l, b)
        seen[key] = v
        per.append((b, v))
    if not per:
        return None, per
    return min(v for _, v in per), per


def fixed_points_frictional(hull: Hull, mu, gamma=None, reading="closure"):
    """The fixed points of Gamma that are frictional at friction mu: in the
    closure of F ("closure", Figure 13) or in F itself ("interior")."""
    gamma = grasp_function(hull) if gamma is None else gamma
    F = frictional_orientations(hull, mu)
    test = F.closure_contains if reading == "closure" else F.contains
    return [b for b in gamma.fixed_points() if test(b)]


# ---------------------------------------------------------------- mu_disk

def _interior_candidates(e):
    """Values of |D| / d at the interior critical points of |D| / d on an
    arc event (a superset: the binary search below keeps the true one)."""
    u, l = e.upper, e.lower
    out = []
    if _curve.is_curve_partner_event(e):
        return _curve.critical_ratios(e)
    if u.is_arc and l.is_arc:
        A, B = u.feature, l.feature
        partner = branch.ArcPartner(B, l.t_start, l.t_end, same_direction=False, kind="dprime")
        lo, hi = ordered_pair(u.t_start, u.t_end)
        F = branch.branch_factor(A, partner, lo, hi)
        akey, bkey = branch._key(A), branch._key(B)
        _, _, _, d, D = branch._pair_system(akey, bkey)
        x, y = branch.P.BIVARIATE.gens()
        Dt, Ds, dt, ds = D.derivative("x"), D.derivative("y"), d.derivative("x"), d.derivative("y")
        J = (Dt * d - D * dt) * F.derivative("y") - (Ds * d - D * ds) * F.derivative("x")
        T3 = branch.TRIVARIATE
        z = T3.gens()[2]
        R1 = branch._lift3(F).resultant(branch._lift3(J), "y")          # in x
        R2 = branch._lift3(F).resultant(branch._lift3(D) - z * branch._lift3(d), "y")  # in x, z
        if R1.is_zero() or R2.is_zero():
            return out
        # factor by factor: a factor of R1 that also divides R2 (e.g. the
        # weight W's complex zeros) carries no constraint and is skipped
        _, facs = R1.factor()
        for f, _m in facs:
            if f.is_constant():
                continue
            R = f.resultant(R2, "x")  # in z
            if R.is_zero():
                continue
            coeffs = {}
            for (_i, _j, k), c in R.to_dict().items():
                coeffs[k] = coeffs.get(k, 0) + int(c)
            deg = max(coeffs, default=-1)
            poly = P.fmpz_poly([coeffs.get(k, 0) for k in range(deg + 1)])
            if not poly.is_zero() and poly.degree() > 0:
                out += [abs(r) for r in Real.roots(poly)]
        return out
    # one arc and one point: univariate
    if u.is_arc:
        A, pt = u.feature, l.feature.point
        lo, hi = ordered_pair(u.t_start, u.t_end)
    else:
        A, pt = l.feature, u.feature.point
        lo, hi = ordered_pair(l.t_start, l.t_end)
    D = branch.point_poly(A, pt, "dprime")
    d = branch.point_poly(A, pt, "support")
    J = D.derivative() * d - D * d.derivative()
    if J.is_zero():
        return out
    def outer(v, below):  # a rational bound of the exact end v on its outer side
        v = as_real(v)
        if v.is_rational():
            return v.to_fraction()
        a, b = v.isolating_interval()
        return a if below else b
    for it in P.real_roots_between(J, outer(lo, True), outer(hi, False)):  # only the event's range
        t = Real(it) if isinstance(it, Fraction) else Real._algebraic(*it)
        if not lo < t < hi:
            continue
        out.append(abs(Real.eval_rational_function([int(c) for c in D.coeffs()],
                                                    [int(c) for c in d.coeffs()], t)))
    return out


def mu_disk(hull: Hull, events=None):
    """sup over theta of |d'| / d: F = S^1 exactly when mu > mu_disk.

    Candidates are |D|/d at every event boundary and at interior critical
    points (roots of one eliminant per arc event); the supremum is the
    candidate c with F_mu = S^1 just above c and not at c (exact tests at
    rational mu between candidates: F_mu = S^1 exactly when mu > sup).
    Vertex pairs and circle events (:mod:`.circle_friction`: the interior
    extremum is added only when it lies in the event) give the supremum
    itself as the largest candidate, with no search."""
    events = contact_events(hull) if events is None else events
    # the configuration at theta + pi is the one at theta with the jaws
    # swapped (same |D| / d): events starting in [0, pi) give every candidate
    half = [e for e in events if e.start.half() == 0] or events
    if not any(e.upper.is_arc or e.lower.is_arc for e in events):
        # vertex pairs and circle events: the largest candidate is the
        # supremum; balls choose it, only the winners are built exactly
        pairs = []
        for e in half:
            pairs += [(e, e.start), (e, e.end)]
        exact = [as_real(c) for e in half if _circ.is_circle_event(e) for c in _circ.critical_ratios(e)]
        best = as_real(_extreme_ratio(pairs, largest=True))
        for c in exact:
            if c > best:
                best = c
        return best.to_fraction() if best.is_rational() else best
    # events whose candidates are values (or one-sided limits) of |D| / d on
    # the event: vertex pairs, circle events, a curve facing a circle or an
    # algebraic vertex; their largest candidate is chosen by balls and built
    # alone.  The other curve events add every candidate (a superset from
    # eliminations) and the search below finds the supremum among them.
    cands = set()
    pairs, exact, crit = [], [], []
    for e in half:
        if _curve.is_curve_partner_event(e):
            pairs += [(e, e.start), (e, e.end)]
            crit += _curve.critical_candidates(e)
        elif e.upper.is_arc or e.lower.is_arc:
            cands.add(as_real(_ratio(e, e.start)))
            # the limit at the event's end, with this event's contacts
            cands.add(as_real(_ratio(e, e.end)))
            cands.update(as_real(c) for c in _interior_candidates(e))
        else:
            pairs += [(e, e.start), (e, e.end)]
            if _circ.is_circle_event(e):
                # the exact interior extremum, only when it lies in the window
                exact += [as_real(c) for c in _circ.critical_ratios(e)]
    if pairs or exact or crit:
        best = as_real(_extreme_ratio(pairs, largest=True)) if pairs else None
        for c in exact:
            if best is None or c > best:
                best = c
        if crit:
            c = _curve.max_ratio(crit, floor=best)
            if c is not None and (best is None or as_real(c) > best):
                best = as_real(c)
        if not cands:
            return best.to_fraction() if best.is_rational() else best
        cands.add(best)
    cs = sorted(cands)

    def full_above(i):
        if i + 1 < len(cs):
            q = rational_between(cs[i], cs[i + 1])
        else:  # any rational above the largest candidate
            q = rational_between(cs[i], cs[i] + 1)
        if q <= 0:
            return False
        return frictional_orientations(hull, q, events).full
    lo, hi = 0, len(cs) - 1  # answer index in [lo, hi]; full_above(hi) is True
    while lo < hi:
        mid = (lo + hi) // 2
        if full_above(mid):
            hi = mid
        else:
            lo = mid + 1
    best = cs[lo]
    return best.to_fraction() if best.is_rational() else best


@dataclass(frozen=True)
class Bounds:
    """Theorem 3 quantities; angle fields are None for a part without steps."""

    alpha1: Orientation | None
    alpha2: Orientation | None
    alpha2_paper: Orientation | None   # max |c - b|, the paper's literal formula
    mu1: object
    mu2: object
    mu2_paper: object
    mu_critical: object                # closure reading (Figure 13)
    mu_critical_interior: object
    mu_disk: object

    def to_json(self):
        def ex(v):
            return None if v is None else str(v)

        def fl(v):  # display float; None beyond the float range (the exact string stays)
            if v is None:
                return None
            try:
                return float(v)
            except OverflowError:
                return None
        has_steps = self.alpha1 is not None
        return {
            "mu1": ex(self.mu1) if self.mu1 is not None else ("inf" if has_steps else None),
            "mu1_float": fl(self.mu1),
            "mu2": ex(self.mu2) if self.mu2 is not None else "none",
            "mu2_float": fl(self.mu2),
            "mu_disk": ex(self.mu_disk), "mu_disk_float": fl(self.mu_disk),
            "mu_critical": ex(self.mu_critical), "mu_critical_float": fl(self.mu_critical),
            "mu_critical_interior": ex(self.mu_critical_interior),
            "mu_critical_interior_float": fl(self.mu_critical_interior),
            "alpha1": ex(self.alpha1), "alpha1_deg": self.alpha1.degrees() if has_steps else None,
            "alpha2": ex(self.alpha2), "alpha2_deg": (self.alpha2.degrees() or 360.0) if has_steps else None,
            "mu2_paper_reading": ex(self.mu2_paper) if self.mu2_paper is not None else "none",
        }


def theorem3_bounds(hull: Hull, gamma: StepRampFunction | None = None) -> Bounds:
    """alpha1, alpha2, mu1, mu2, the critical friction and mu_disk, exactly.

    The extremes are chosen by comparing measures (angle balls, exact only
    on ties) over one step of each half-turn pair; only the three winning
    angles are built exactly."""
    gamma = grasp_function(hull) if gamma is None else gamma
    events = contact_events(hull)
    offs = _step_triples(gamma)
    if not offs:  # a disk-like part: F is everything for any mu > 0
        return Bounds(None, None, None, None, None, None, None, None, mu_disk(hull, events))
    a1 = _as_angle(_extreme([o for _, o, _ in offs], largest=False))
    a2 = _as_angle(_extreme([m for m, _, _ in offs], largest=True))
    a2p = _as_angle(_extreme([r for _, _, r in offs], largest=True))
    mc, _ = critical_friction(hull, gamma, events, "closure")
    mi, _ = critical_friction(hull, gamma, events, "interior")
    return Bounds(a1, a2, a2p, tan_of(a1), tan_of(a2), tan_of(a2p), mc, mi, mu_disk(hull, events))
