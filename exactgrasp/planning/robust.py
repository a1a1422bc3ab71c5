"""Plans that aim for margin: the actions moved to the centres of their safe
windows, and short decimal degrees that are themselves safe
(docs/planning.md, "Margins"; :mod:`~exactgrasp.planning.margin`).

:func:`centre_plan` keeps a verified plan's classes (the virtual piece of each
hull end at each squeeze) and moves each action, in turn, to (a simple
rational direction near) the centre of the window its class conditions leave
it, given the actions already chosen.  For a step function every end is
placed by the squeeze just before, so the conditions of squeeze i involve
only ``a_{i-1} - a_i``: the windows are independent and centring each one
maximises the class margin of the class sequence.  :func:`typed_degrees`
then picks, for each action, the decimal with the fewest digits (at most 3
where the margin allows) within 1 % of the margin of that action; the typed
plan is certified on balls (:func:`~exactgrasp.planning.margin.certify_typed`).
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from ..numbers import Orientation
from .margin import MarginCertificate, Tracker, certify_margin, certify_typed
from .nice import nice_direction

__all__ = ["RobustPlan", "centre_plan", "typed_degrees", "robust_plan"]

_ZERO = Orientation(1, 0)


@dataclass
class RobustPlan:
    actions: list                 # exact Orientations
    certificate: MarginCertificate
    degrees: list                 # Fractions: the printed decimal degrees
    typed: MarginCertificate      # certificate of the printed decimals (balls; monotone maps)
    classes: list
    tol: Fraction = Fraction(0)   # each printed decimal is within tol degrees of its exact action (certified)

    @property
    def typed_lower_deg(self) -> Fraction:
        """A certified lower bound of the printed decimals' margin: the ball
        certificate where there is one, and in any case the exact plan's
        bound minus tol (a perturbation of the decimals by e is one of the
        exact actions by at most e + tol)."""
        c = self.certificate
        base = max(Fraction(0), c.lower_deg - self.tol) if c.ok else Fraction(0)
        if self.typed.ok:
            base = max(base, self.typed.lower_deg)
        return base


def _ball_deg(o: Orientation, prec=128):
    return o._turn_ball(prec, scale=lambda pi: 180 / pi)


def _direction_near(theta_lo, theta_hi):
    """The simplest rational direction strictly between two angles given as
    arb balls in radians (the sub-arc is taken inside the balls' inner ends)."""
    import flint
    old = flint.ctx.prec
    flint.ctx.prec = 160
    try:
        a, b = theta_lo.upper(), theta_hi.lower()
        oa = _dir(a)
        ob = _dir(b)
    finally:
        flint.ctx.prec = old
    if oa == ob:
        return oa
    return nice_direction(oa, ob)


def _dir(x):
    """A rational direction at angle about x (an arb)."""
    import flint
    c, s = flint.arb(x).cos(), flint.arb(x).sin()
    fc = Fraction(*_pq(c.mid()))
    fs = Fraction(*_pq(s.mid()))
    if fc == 0 and fs == 0:
        return _ZERO
    return Orientation(fc, fs)


def _pq(m):
    from ..algebra.poly import _man_exp_to_pq
    return _man_exp_to_pq(m)


def centre_plan(amap, actions, band: Fraction = Fraction(1, 100)):
    """Re-choose the actions 2..k of a verified plan at the centres of their
    class windows (module docstring).  Returns (actions, certificate,
    classes); falls back to the given actions when centring does not certify
    a larger margin."""
    import flint
    base = certify_margin(amap, actions, check_exact=False)
    classes = base.classes
    acts = list(actions)
    tr = Tracker(amap, acts[0])
    out = [acts[0]]
    for i in range(1, len(acts)):
        if tr.point():
            out.append(_ZERO)
            tr.acts.append(_ZERO)
            continue
        # reference: the given plan's relative step from the previous action
        ref = out[i - 1] + (acts[i] - acts[i - 1])
        cls = classes[i - 1] if i - 1 < len(classes) else None
        sl, new, cls_i = tr.look(ref, cls)
        if sl is None:
            sl, new, cls_i = tr.look(acts[i], cls)
            ref = acts[i]
            if sl is None:
                return list(actions), certify_margin(amap, actions), classes
        up = [s.slack for s in sl if s.step == i + 1 and s.side == "down"]       # a may increase by these
        down = [s.slack for s in sl if s.step == i + 1 and s.side == "up"]       # a may decrease by these
        phi = ref
        if up or down:
            old = flint.ctx.prec
            flint.ctx.prec = 160
            try:
                big = flint.arb.pi()             # an unbounded side: at most pi/2 each way
                u = min((_rad(x) for x in up), key=lambda b: b.mid(), default=big / 2)
                d = min((_rad(x) for x in down), key=lambda b: b.mid(), default=big / 2)
                if up and not down:
                    d = u                        # one-sided: move by the window, keep the slack
                if down and not up:
                    u = d
                w = u + d
                centre = ref._turn_ball(160) + (u - d) / 2
                lo, hi = centre - w * float(band), centre + w * float(band)
                if w > 0:
                    phi = _direction_near(lo, hi)
            finally:
                flint.ctx.prec = old
        sl2, new2, cls2 = tr.look(phi, cls)
        if sl2 is None:
            phi, new2, cls2 = ref, new, cls_i
        out.append(phi)
        tr.advance(phi, new2, cls2)
    cert = certify_margin(amap, out, classes)
    if not cert.ok or (base.ok and base.slack is not None and cert.slack is not None and cert.slack < base.slack):
        return list(actions), certify_margin(amap, actions, classes), classes
    return out, cert, classes


def _rad(o: Orientation):
    return o._turn_ball(160)


def typed_degrees(actions, cert: MarginCertificate, max_digits: int = 12):
    """For each exact action the decimal number of degrees with the fewest
    digits (0 to 3, more only when the margin is below about 0.05 degrees)
    within 1/100 of the margin of it (certified on balls)."""
    import flint
    tol = Fraction(cert.lower_deg) / 100 if cert.ok and cert.slack is not None else Fraction(1, 2000)
    if cert.ok and cert.slack is None:
        tol = Fraction(1, 2)
    out = []
    old = flint.ctx.prec
    flint.ctx.prec = 160
    try:
        for a in actions:
            b = _ball_deg(a, 160)
            m = Fraction(*_pq(b.mid()))
            chosen = None
            for digits in range(0, max_digits + 1):
                scale = 10 ** digits
                q = Fraction(int(m * scale), scale)
                for cand in (q, q + Fraction(1, scale), q - Fraction(1, scale)):
                    err = abs(flint.arb(flint.fmpq(cand.numerator, cand.denominator)) - b)
                    if err < flint.arb(flint.fmpq(tol.numerator, tol.denominator)):
                        chosen = cand
                        break
                if chosen is not None:
                    break
            if chosen is None:
                chosen = Fraction(int(m * 10 ** max_digits), 10 ** max_digits)
            if chosen >= 360:
                chosen -= 360
            out.append(chosen)
    finally:
        flint.ctx.prec = old
    return out, tol


def robust_plan(amap, actions) -> RobustPlan:
    """Centre a verified plan's actions and pick its safe printed decimals."""
    acts, cert, classes = centre_plan(amap, actions)
    degs, tol = typed_degrees(acts, cert)
    typed = certify_typed(amap, degs) if amap.monotone else MarginCertificate(
        False, None, 0.0, Fraction(0), False, reason="typed plans are certified on monotone maps only")
    return RobustPlan(acts, cert, degs, typed, classes, tol)


def add_margin(result):
    """Give a feasible PlanResult its margin (in place): centred actions,
    verified again exactly, the certificate, the safe decimals."""
    from .verify import verify_plan
    amap = result.map
    rp = robust_plan(amap, result.actions)
    if (not rp.certificate.ok or rp.certificate.slack is not None) and amap.monotone and amap.has_ramps:
        # a knife edge or a small margin: the hull search acting only inside open classes
        from .search import search_hulls
        alt = search_hulls(amap, max_levels=len(result.actions), open_only=True)
        if alt.actions is not None and len(alt.actions) <= len(result.actions) and verify_plan(amap, alt.actions).ok:
            rp2 = robust_plan(amap, alt.actions)
            c1, c2 = rp.certificate, rp2.certificate
            if c2.ok and (not c1.ok or (c2.slack is None) or (c1.slack is not None and c1.slack < c2.slack)):
                rp = rp2
                result.margin_note = "plan re-searched inside open action classes for a larger margin (same length)"
    ver = verify_plan(amap, rp.actions)
    if not ver.ok:  # pragma: no cover - centring keeps the classes; never print an unverified plan
        rp = RobustPlan(list(result.actions), certify_margin(amap, result.actions), [], None, [], Fraction(0))
        degs, tol = typed_degrees(rp.actions, rp.certificate)
        rp = RobustPlan(rp.actions, rp.certificate, degs, certify_typed(amap, degs) if amap.monotone else
                        MarginCertificate(False, None, 0.0, Fraction(0), False), [], tol)
        ver = verify_plan(amap, rp.actions)
    result.actions = list(rp.actions)
    result.final = ver.final
    result.states = ver.states
    result.margin = rp.certificate
    result.typed_degrees = tuple(rp.degrees)
    result.typed_lower_deg = rp.typed_lower_deg
    return result
