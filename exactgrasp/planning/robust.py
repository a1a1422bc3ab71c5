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
from ..numbers.real import pi_ball, to_ball, working_precision
from .margin import MarginCertificate, Tracker, certificate_of, certify_margin, certify_typed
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
        if self.typed is not None and self.typed.ok:
            base = max(base, self.typed.lower_deg)
        return base


def _ball_deg(o: Orientation, prec=128):
    return o._turn_ball(prec, scale=lambda pi: 180 / pi)


def _direction_near(theta_lo, theta_hi):
    """The simplest rational direction strictly between two angles given as
    arb balls in radians (the sub-arc is taken inside the balls' inner ends)."""
    with working_precision(160, exactly=True):
        a, b = theta_lo.upper(), theta_hi.lower()
        oa = _dir(a)
        ob = _dir(b)
    if oa == ob:
        return oa
    return nice_direction(oa, ob)


def _dir(x):
    """A rational direction at angle about x (an arb)."""
    c, s = x.cos(), x.sin()
    fc = Fraction(*_pq(c.mid()))
    fs = Fraction(*_pq(s.mid()))
    if fc == 0 and fs == 0:
        return _ZERO
    return Orientation(fc, fs)


def _pq(m):
    from ..algebra.poly import man_exp_to_pq
    return man_exp_to_pq(m)


def centre_plan(amap, actions, band: Fraction = Fraction(1, 100), classes=None, compare: bool = True):
    """Re-choose the actions 2..k of a verified plan at the centres of their
    class windows (module docstring).  Returns (actions, certificate,
    classes); falls back to the given actions when centring does not certify
    a larger margin (``compare``; without it, only when centring does not
    certify at all -- the given actions are mere references inside their
    classes, as for :func:`chain_plan`)."""
    base = certify_margin(amap, actions, classes, check_exact=False) if (compare or classes is None) else None
    if classes is None:
        classes = base.classes
    acts = list(actions)
    tr = Tracker(amap, acts[0])
    out = [acts[0]]
    slacks = []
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
            with working_precision(160, exactly=True):
                big = pi_ball()             # an unbounded side: at most pi/2 each way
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
        sl2, new2, cls2 = tr.look(phi, cls)
        if sl2 is None:
            phi, sl2, new2, cls2 = ref, sl, new, cls_i
        out.append(phi)
        slacks += sl2
        tr.advance(phi, new2, cls2)
    if amap.monotone and amap.period is not None:
        # the slacks of the chosen actions, collected above: the same tracking certify_margin does
        ok = tr.final_ok()
        reason = "" if ok else "the plan's final ends come from different squeezes (a knife edge)"
        cert = certificate_of(amap, out, slacks, ok, reason, tr.used)
    else:
        cert = certify_margin(amap, out, classes)
    if not cert.ok or (base is not None and base.ok and base.slack is not None and cert.slack is not None
                       and cert.slack < base.slack):
        return list(actions), certify_margin(amap, actions, classes), classes
    return out, cert, classes


def _rad(o: Orientation):
    return o._turn_ball(160)


def typed_degrees(actions, cert: MarginCertificate, max_digits: int = 12):
    """For each exact action the decimal number of degrees with the fewest
    digits within min(margin / 100, 0.0005) degrees of it (certified on balls):
    at most 3 decimals, more only when the margin is below 0.05 degrees.
    Returns (decimals, tol)."""
    tol = min(Fraction(cert.lower_deg) / 100, Fraction(1, 2000)) if cert.ok and cert.slack is not None \
        else Fraction(1, 2000)
    if cert.ok and cert.slack is None:
        tol = Fraction(1, 2)
    return decimal_degrees(actions, tol, max_digits), tol


def decimal_degrees(actions, tol: Fraction, max_digits: int = 12):
    """For each exact action (an Orientation) the decimal number of degrees
    in [0, 360) with the fewest digits that lies within ``tol`` degrees of it,
    certified on arb balls (never by a float comparison).  A plan with
    certified margin m printed this way keeps the margin m - tol: a
    perturbation e of a printed decimal is one of the exact action by at most
    e + tol."""
    out = []
    with working_precision(160, exactly=True):
        for a in actions:
            b = _ball_deg(a, 160)
            m = Fraction(*_pq(b.mid()))
            chosen = None
            for digits in range(0, max_digits + 1):
                scale = 10 ** digits
                q = Fraction(int(m * scale), scale)
                for cand in (q, q + Fraction(1, scale), q - Fraction(1, scale)):
                    err = abs(to_ball(cand) - b)
                    if err < to_ball(tol):
                        chosen = cand
                        break
                if chosen is not None:
                    break
            if chosen is None:
                chosen = Fraction(int(m * 10 ** max_digits), 10 ** max_digits)
            if chosen >= 360:
                chosen -= 360
            out.append(chosen)
    return out


def robust_plan(amap, actions, typed: bool = True) -> RobustPlan:
    """Centre a verified plan's actions and pick its safe printed decimals
    (``typed``: also certify the decimals on balls)."""
    acts, cert, classes = centre_plan(amap, actions)
    if not amap.monotone:
        acts, cert = _coordinate_centre(amap, acts, cert)
    degs, tol = typed_degrees(acts, cert)
    tc = certify_typed(amap, degs) if (typed and amap.monotone) else MarginCertificate(
        False, None, 0.0, Fraction(0), False, reason="typed plans are certified on monotone maps only")
    return RobustPlan(acts, cert, degs, tc, classes, tol)


#: maps with ramps: the margin-aware re-search is skipped when the plan is within this of the proven bound
RAMP_BOUND_REL = 1e-3
#: step functions with at most this many pieces get the margin-optimal class sequence (bisection)
STEP_BISECT_PIECES = 20000
#: maps with ramps: the margin-aware hull search runs for plans of at most this many squeezes, within this budget
MARGIN_SEARCH_MAX_LENGTH = 12
MARGIN_SEARCH_BUDGET = 8000


def _coordinate_centre(amap, acts, cert, passes: int = 3):
    """For maps that are not monotone (the feature-tracking certificate):
    move one action at a time to (a simple rational direction near) the
    middle of its own safe window, keeping a move only when the certified
    margin grows."""
    from .margin import action_windows
    from .verify import verify_plan
    acts = list(acts)
    for _ in range(passes):
        moved = False
        for i in range(len(acts)):
            if not cert.ok or cert.slack is None:
                return acts, cert
            dn, up = action_windows(cert, acts)[i]
            if dn is None or up is None:
                continue
            with working_precision(160, exactly=True):
                pi = pi_ball()
                centre = acts[i]._turn_ball(160) + (to_ball(up) - to_ball(dn)) / 2 * pi / 180
                w = (to_ball(up) + to_ball(dn)) * pi / 180
                phi = _direction_near(centre - w / 100, centre + w / 100)
            trial = acts[:i] + [phi] + acts[i + 1:]
            c2 = certify_margin(amap, trial)
            if c2.ok and c2.slack is not None and cert.slack < c2.slack and verify_plan(amap, trial).ok:
                acts, cert, moved = trial, c2, True
        if not moved:
            break
    return acts, cert


def add_margin(result):
    """Give a feasible PlanResult its margin (in place): centred actions,
    verified again exactly, the certificate, the safe decimals."""
    from .intervals import applies
    from .verify import verify_plan
    amap = result.map
    k = len(result.actions)
    rp = None
    step_fn = not applies(amap)
    if step_fn and k >= 2 and len(amap.g.pieces) <= STEP_BISECT_PIECES:
        out = best_step_plan(amap, k)
        if out is not None:
            acts, cls, elo, ehi = out
            a2, c2, _ = centre_plan(amap, acts, band=Fraction(1, 10 ** 9), classes=cls, compare=False)
            if c2.ok:
                degs, tol = typed_degrees(a2, c2)
                rp = RobustPlan(a2, c2, degs, None, cls, tol)
                result.best_margin_upper_deg = ehi / 4
                result.margin_note = (f"the largest class margin among all {k}-squeeze plans is below "
                                      f"{ehi / 4:.6f} deg (proven: no chain of class windows that wide); this "
                                      f"plan's is {c2.margin_deg:.6f} deg")
    elif step_fn and k >= 2:
        result.margin_note = (f"classes not optimised for margin (more than {STEP_BISECT_PIECES} pieces): Algorithm "
                              f"A's plan, centred")
    if rp is None:
        rp = robust_plan(amap, result.actions, typed=False)
    near_bound = False
    if k >= 2 and amap.deterministic and amap.monotone and amap.has_ramps:
        got = best_ramp_plan(amap, k)
        if got is not None:
            acts, cert, cls, U = got
            c1 = rp.certificate
            if acts is not None and (not c1.ok or (c1.slack is not None and c1.slack < cert.slack)):
                degs, tol = typed_degrees(acts, cert)
                rp = RobustPlan(acts, cert, degs, None, cls, tol)
            result.best_margin_upper_deg = U
            m = rp.certificate.margin_deg if rp.certificate.ok else 0.0
            near_bound = m >= U * (1 - RAMP_BOUND_REL)
            result.margin_note = (f"the largest class margin among all plans of at most {k} squeezes is below "
                                  f"{U:.6f} deg (proven: the levels with ramps); this plan's is {m:.6f} deg")
    if (not rp.certificate.ok or rp.certificate.slack is not None) and amap.monotone and amap.has_ramps \
            and not near_bound and not getattr(amap, "is_mu_range", False):
        # a knife edge or a small margin: the hull search acting only inside open classes
        from .search import search_hulls, search_hulls_margin
        alts = [search_hulls(amap, max_levels=k, open_only=True)]
        if k <= MARGIN_SEARCH_MAX_LENGTH:
            alts.append(search_hulls_margin(amap, max_levels=k, budget=MARGIN_SEARCH_BUDGET))
        for alt in alts:
            if alt.actions is None or len(alt.actions) > k or not verify_plan(amap, alt.actions).ok:
                continue
            rp2 = robust_plan(amap, alt.actions, typed=False)
            c1, c2 = rp.certificate, rp2.certificate
            if c2.ok and (not c1.ok or (c2.slack is None) or (c1.slack is not None and c1.slack < c2.slack)):
                rp = rp2
                note = "plan re-searched inside open action classes for a larger margin (same length"
                if result.best_margin_upper_deg is not None:
                    note += (f"; no plan of at most {k} squeezes has a class margin of "
                             f"{result.best_margin_upper_deg:.6f} deg or more, proven")
                else:
                    note += "; not proven the largest"
                result.margin_note = note + ")"
    ver = verify_plan(amap, rp.actions)
    if not ver.ok:  # pragma: no cover - centring keeps the classes; never print an unverified plan
        c = certify_margin(amap, result.actions)
        degs, tol = typed_degrees(result.actions, c)
        rp = RobustPlan(list(result.actions), c, degs, None, [], tol)
        ver = verify_plan(amap, rp.actions)
        result.margin_note = ""
        if not ver.ok:
            from ..errors import ExactGraspError
            raise ExactGraspError(f"internal error: the plan found does not verify ({ver.reason})")
    rp.typed = certify_typed(amap, rp.degrees) if amap.monotone else MarginCertificate(
        False, None, 0.0, Fraction(0), False, reason="typed plans are certified on monotone maps only")
    result.actions = list(rp.actions)
    result.final = ver.final
    result.states = ver.states
    result.margin = rp.certificate
    result.typed_degrees = tuple(rp.degrees)
    result.typed_lower_deg = rp.typed_lower_deg
    return result


# ------------------------------------------- step functions: best class margin

def angle_of_deg(deg: float) -> Orientation:
    """A rational direction at about ``deg`` degrees in [0, 180) (double-angle
    form of a rational tangent, so every value is exact)."""
    import math
    t = Fraction(math.tan(math.radians(deg) / 2)).limit_denominator(10 ** 12)
    return Orientation(1 - t * t, 2 * t)


def margin_chain(amap, k: int, E: Orientation):
    """Is there a k-squeeze plan whose class windows all have width >= E
    (class margin >= E/4) on a monotone step function (the setting of
    Algorithm A)?  Returns the runs ``[(a, e), ...]`` (steps a..e-1, lifted
    indices) for squeezes 2..k, or None.  Levels ``X_1`` (the widest step),
    ``X_{m+1}`` = the widest run whose image plus E fits in ``X_m``; feasible
    iff the hull of the fixed points plus E fits in ``X_{k-1}``
    (docs/planning.md, "Margins").  Every comparison exact (enclosures first)."""
    from ..numbers.orientation import measure_cmp
    from .intervals import angle_bounds, lift_of
    g = amap.g
    copies = amap.copies
    if k < 2:
        return None
    base = _chain_memo(amap)
    if base is None:
        return None
    lift, memo = base
    n = lift.n
    N = n // copies
    SL, FL, st, fx = lift.SL, lift.FL, lift.start, lift.fixed
    eb = angle_bounds(E)
    cache = {}

    def fxe(j):
        o = cache.get(j % n)
        if o is None:
            o = cache[j % n] = fx(j) + E
        return o

    def fits(j, i, a, e):
        """F_j - F_i + E <= S_e - S_a, i.e. F_j + S_a + E <= S_e + F_i."""
        x, y, u, v = FL[j], FL[i], SL[e], SL[a]
        if x[1] + v[1] + eb[1] < u[0] + y[0]:
            return True
        if x[0] + v[0] + eb[0] > u[1] + y[1]:
            return False
        return measure_cmp(fx(i), fxe(j), st(a), st(e)) <= 0

    def wider(a, e, c, d):
        """S_e - S_a < S_d - S_c."""
        lhs = (SL[e][0] + SL[c][0], SL[e][1] + SL[c][1])
        rhs = (SL[d][0] + SL[a][0], SL[d][1] + SL[a][1])
        if lhs[1] < rhs[0]:
            return True
        if lhs[0] > rhs[1]:
            return False
        return measure_cmp(st(a), st(e), st(c), st(d)) < 0

    hi0, best = memo["hi0"], memo["best"]
    levels = [(best, best + 1)]
    if N >= NUMPY_STEPS:
        flt = memo.get("float")
        if flt is None:
            flt = memo["float"] = _FloatLift(lift)
        flt.set_E(E)
        level = flt.level
    else:
        level = _exact_level
    for _ in range(k - 2):
        a, e = levels[-1]
        got = level(a, e, N, fits, wider)
        if got is None:
            return None
        levels.append(got)
    a, e = levels[-1]
    if not fits(hi0 + N - 1, hi0, a, e):
        return None
    return {"hull": hi0, "runs": levels[::-1], "N": N}


_CHAIN_BASE = {}
#: step functions with at least this many steps per period use numpy (the float filter and the guide);
#: smaller ones decide every comparison exactly in pure Python (no numpy import)
NUMPY_STEPS = 256


def _exact_level(a, e, N, fits, wider):
    """:meth:`_FloatLift.level` without floats: the two-pointer sweep of
    Algorithm A (the last fitting j never decreases as i grows), every
    comparison on the exact predicates; the earliest widest run wins."""
    bi = be = None
    j = -1
    for i in range(N):
        if j < i - 1:
            j = i - 1
        while j + 1 <= i + N - 2 and fits(j + 1, i, a, e):
            j += 1
        if j >= i and (bi is None or wider(bi, be, i, j + 1)):
            bi, be = i, j + 1
    return None if bi is None else (bi, be)


class _FloatLift:
    """The lifted piece starts and fixed points as float64 radians (midpoints
    of the certified enclosures, error below 1e-14), for a vectorised filter
    of :func:`margin_chain`'s levels: every comparison closer than ``TOL``
    is settled by the exact predicates instead, so the result is the exact
    one."""

    TOL = 1e-9

    def __init__(self, lift):
        import numpy as np
        from .intervals import ENCLOSURE_BITS
        sc = float(2 ** ENCLOSURE_BITS)
        self.np = np
        self.S = np.array([(lo + hi) / 2 / sc for lo, hi in lift.SL], dtype=float)
        self.F = np.array([(lo + hi) / 2 / sc for lo, hi in lift.FL], dtype=float)
        self.E = 0.0

    def set_E(self, E):
        from .intervals import ENCLOSURE_BITS, angle_bounds
        eb = angle_bounds(E)
        self.E = (eb[0] + eb[1]) / 2 / float(2 ** ENCLOSURE_BITS)

    def guide(self, k, N, hull, best, Es):
        """Which of the window widths ``Es`` (radians, a numpy array) admit a
        chain of :func:`margin_chain`, in float64 arithmetic for all of them
        at once: a *guide* for the bisection, which decides every width it
        reports by the exact :func:`margin_chain` (the floats only choose
        which widths to try).  Each level is one lookup in the staircase
        ``G(Y)`` = the widest run whose image is at most Y
        (:meth:`staircase`).  Returns a boolean array."""
        np, S, F = self.np, self.S, self.F
        img, wid = self.staircase(N)
        X = np.full(len(Es), S[best + 1] - S[best])
        for _ in range(k - 2):
            idx = np.searchsorted(img, X - Es, side="right") - 1
            X = np.where(idx >= 0, wid[np.maximum(idx, 0)], -np.inf)
        return F[hull + N - 1] - F[hull] + Es <= X

    def staircase(self, N, chunk: int = 256):
        """The upper staircase of the runs i..j (i < N, fewer than N steps):
        images ``F_j - F_i`` increasing and the widest ``S_{j+1} - S_i`` of
        the runs with at most that image (float64; built once, by chunks)."""
        st = getattr(self, "_stair", None)
        if st is not None and st[0] == N:
            return st[1], st[2]
        np, S, F = self.np, self.S, self.F
        imgs, wids = [], []
        d = np.arange(N - 1)
        for i0 in range(0, N, chunk):
            i = np.arange(i0, min(N, i0 + chunk))[:, None]
            j = i + d[None, :]
            im = (F[j] - F[i]).ravel()
            wd = (S[j + 1] - S[i]).ravel()
            o = np.argsort(im, kind="stable")
            im, wd = im[o], np.maximum.accumulate(wd[o])
            keep = np.ones(len(wd), dtype=bool)
            keep[1:] = wd[1:] > wd[:-1]           # where the running maximum first reaches each value
            imgs.append(im[keep])
            wids.append(wd[keep])
        im = np.concatenate(imgs)
        wd = np.concatenate(wids)
        o = np.argsort(im, kind="stable")
        im, wd = im[o], np.maximum.accumulate(wd[o])
        self._stair = (N, im, wd)
        return im, wd

    def level(self, a, e, N, fits, wider):
        """The widest run (i, j + 1) with F_j - F_i + E <= S_e - S_a (runs of
        fewer than N steps), or None: a two-pointer sweep done as one
        vectorised binary search, exact where the floats are close."""
        np, S, F, tol = self.np, self.S, self.F, self.TOL
        X = S[e] - S[a]
        i = np.arange(N)
        target = F[i] + X - self.E
        j = np.searchsorted(F, target, side="right") - 1
        j = np.minimum(j, i + N - 2)
        # uncertain: the next fixed point, or the chosen one, within tol of the target
        unsure = np.abs(F[np.clip(j, 0, len(F) - 1)] - target) < tol
        nxt = np.clip(j + 1, 0, len(F) - 1)
        unsure |= (j + 1 <= i + N - 2) & (np.abs(F[nxt] - target) < tol)
        jj = j.tolist()
        for t in np.nonzero(unsure)[0].tolist():
            # exact: the largest j in [t, t + N - 2] with fits(j, t)
            lo, hi = t - 1, t + N - 2          # fits(lo) is "true" by convention, find the last true
            while hi - lo > 0:
                mid = (lo + hi + 1) // 2
                if fits(mid, t, a, e):
                    lo = mid
                else:
                    hi = mid - 1
            jj[t] = lo
        j = np.array(jj)
        valid = j >= i
        if not valid.any():
            return None
        W = np.where(valid, S[np.clip(j + 1, 0, len(S) - 1)] - S[i], -np.inf)
        top = W.max()
        cands = np.nonzero(W >= top - tol)[0].tolist()
        bi = cands[0]
        for t in cands[1:]:
            if wider(bi, int(j[bi]) + 1, t, int(j[t]) + 1):
                bi = t
        return bi, int(j[bi]) + 1


def chain_plan(amap, chain):
    """A plan through the runs of :func:`margin_chain` (any action in each
    window), with the virtual classes (run start, run end) of every squeeze."""
    g = amap.g
    ps = g.pieces
    n = len(ps)
    N = chain["N"]
    hi0 = chain["hull"]
    lo, hi = ps[hi0 % n].fixed, ps[(hi0 + N - 1) % n].fixed
    acts, classes = [_ZERO], []
    for a, e in chain["runs"]:
        S_a, S_e = ps[a % n].start, ps[e % n].start
        c_lo, c_hi = hi - S_e, lo - S_a
        phi = _mid_direction(c_lo, c_hi) if not c_lo == c_hi else c_hi
        acts.append(phi)
        classes.append((a % n, (e - 1) % n))
        lo, hi = ps[a % n].fixed + phi, ps[(e - 1) % n].fixed + phi
    return acts, classes


def _mid_direction(lo: Orientation, hi: Orientation) -> Orientation:
    """A rational direction near the middle of the open ccw arc (lo, hi),
    checked inside it exactly (else the simplest one): a reference for
    :func:`centre_plan`, which re-chooses it."""
    from ..numbers.orientation import ccw_between
    with working_precision(160, exactly=True):
        a = lo._turn_ball(160)
        w = measure_ball(lo, hi)
        phi = _dir(a + w / 2)
    if not phi == lo and not phi == hi and ccw_between(lo, phi, hi):
        return phi
    return nice_direction(lo, hi)


def measure_ball(lo, hi):
    """The ccw measure of (lo, hi) as a ball in [0, 2 pi)."""
    d = hi._turn_ball(160) - lo._turn_ball(160)
    if d < 0:
        d = d + 2 * pi_ball()
    return d


def _chain_width_deg(amap, chain) -> float:
    """The least class window (degrees, display) of a chain of runs."""
    from ..numbers.orientation import display_measure_degrees
    ps = amap.g.pieces
    n = len(ps)
    N, hi0 = chain["N"], chain["hull"]
    L = (ps[hi0 % n].fixed, ps[(hi0 + N - 1) % n].fixed)
    out = 360.0
    for a, e in chain["runs"]:
        W = display_measure_degrees(ps[a % n].start, ps[e % n].start)
        img = 0.0 if L[0] == L[1] else display_measure_degrees(L[0], L[1])
        out = min(out, W - img)
        L = (ps[a % n].fixed, ps[(e - 1) % n].fixed)
    return out


def best_step_plan(amap, k: int, rel: float = 1e-5, iters: int = 40):
    """The k-squeeze plan with (nearly) the largest class margin on a monotone
    step function: bisection on the window width E, each E an exact rational
    direction decided exactly by :func:`margin_chain`.  Returns (actions,
    classes, E_lo_deg, E_hi_deg): the plan returned has class windows of at
    least E_lo (about), and no k-squeeze plan has class windows all >= E_hi
    (proven at the exact E tried); None when no chain was found."""
    import math
    from ..numbers.orientation import display_measure_degrees
    if k < 2:
        return None
    ps = amap.g.pieces
    lo_deg = 0.0
    hi_deg = min(180.0, max(display_measure_degrees(p.start, p.end) for p in ps) * 1.001 + 1e-9)
    best = None
    probe = False
    # a float64 guide brackets the best width first, for many widths at once; only the two exact calls
    # just outside its bracket decide anything (and the bisection below goes on when the guide was wrong)
    gb = _guide_bracket(amap, k, hi_deg, rel / 8)
    if gb is not None:
        for mid, want in ((gb[0] * (1 - rel / 4), True), (gb[1] * (1 + rel / 4), False)):
            if mid <= lo_deg or mid >= hi_deg:
                continue
            E = angle_of_deg(mid)
            ch = margin_chain(amap, k, E)
            if ch is not None:
                best = ch
                lo_deg = max(E.degrees(), min(_chain_width_deg(amap, ch) * (1 - 1e-9), hi_deg * (1 - 1e-12)))
            else:
                hi_deg = E.degrees()
            if (ch is not None) != want:
                break
    for _ in range(iters):
        if lo_deg > 0 and hi_deg / lo_deg < 1 + rel:
            break
        if probe:
            # the chain found is usually the best one: test just above its least window first (one call
            # then closes the bracket); a bisection step follows when it is not
            mid = lo_deg * (1 + rel / 2)
        else:
            mid = (lo_deg + hi_deg) / 2 if (lo_deg > 0 and hi_deg / lo_deg < 8) else \
                math.sqrt(max(lo_deg, hi_deg * 1e-9) * hi_deg)
        E = angle_of_deg(mid)
        ch = margin_chain(amap, k, E)
        if ch is not None:
            best = ch
            lo_deg = max(E.degrees(), min(_chain_width_deg(amap, ch) * (1 - 1e-9), hi_deg * (1 - 1e-12)))
            probe = not probe
        else:
            hi_deg = E.degrees()
            probe = False
    if best is None:
        return None
    acts, classes = chain_plan(amap, best)
    return acts, classes, lo_deg, hi_deg


def _guide_bracket(amap, k: int, hi_deg: float, rel: float, B: int = 48):
    """(lo_deg, hi_deg) with lo feasible and hi infeasible for the float64
    guide (:meth:`_FloatLift.guide`) and hi / lo < 1 + rel, or None.  Not a
    decision: :func:`best_step_plan` tests both ends exactly."""
    import math
    base = _chain_memo(amap)
    if base is None:
        return None
    lift, memo = base
    if lift.n // amap.copies < NUMPY_STEPS:
        return _small_guide_bracket(amap, k, hi_deg, rel, lift, memo)
    np_ = __import__("numpy")
    flt = memo.get("float")
    if flt is None:
        flt = memo["float"] = _FloatLift(lift)
    N = lift.n // amap.copies
    lo, hi = hi_deg * 1e-9, hi_deg
    grid = np_.geomspace(lo, hi, B)
    for _ in range(12):
        ok = flt.guide(k, N, memo["hi0"], memo["best"], np_.radians(grid))
        f = np_.nonzero(ok)[0]
        if len(f) == 0:
            return None
        t = int(f.max())
        if t == B - 1:
            return None
        lo, hi = float(grid[t]), float(grid[t + 1])
        if hi / lo < 1 + rel:
            return lo, hi
        grid = np_.linspace(lo, hi, B)
    return None


def _small_guide_bracket(amap, k, hi_deg, rel, lift, memo):
    """:func:`_guide_bracket` in pure Python (no numpy) for small step
    functions: the staircase as sorted lists, one width at a time."""
    import bisect
    import math
    from .intervals import ENCLOSURE_BITS
    sc = float(2 ** ENCLOSURE_BITS)
    S = [(lo + hi) / 2 / sc for lo, hi in lift.SL]
    F = [(lo + hi) / 2 / sc for lo, hi in lift.FL]
    N = lift.n // amap.copies
    st = memo.get("small-stair")
    if st is None:
        pairs = sorted((F[j] - F[i], S[j + 1] - S[i]) for i in range(N) for j in range(i, i + N - 1))
        img, wid, top = [], [], -math.inf
        for x, w in pairs:
            if w > top:
                top = w
                img.append(x)
                wid.append(w)
        st = memo["small-stair"] = (img, wid)
    img, wid = st
    hull = F[memo["hi0"] + N - 1] - F[memo["hi0"]]
    X0 = S[memo["best"] + 1] - S[memo["best"]]

    def ok(deg):
        E = math.radians(deg)
        X = X0
        for _ in range(k - 2):
            t = bisect.bisect_right(img, X - E) - 1
            if t < 0:
                return False
            X = wid[t]
        return hull + E <= X

    lo, hi = hi_deg * 1e-9, hi_deg
    if not ok(lo) or ok(hi):
        return None
    for _ in range(200):
        if hi / lo < 1 + rel:
            return lo, hi
        mid = math.sqrt(lo * hi) if hi / lo > 8 else (lo + hi) / 2
        if ok(mid):
            lo = mid
        else:
            hi = mid
    return None


def _chain_memo(amap):
    """(lift, memo) for :func:`margin_chain` with the hull of the fixed points
    (``memo["hi0"]``) and the widest step (``memo["best"]``) found exactly."""
    from ..numbers.orientation import measure_cmp
    from .intervals import lt_differences, lift_of
    g = amap.g
    base = _CHAIN_BASE.get(id(g))
    if base is None or base[0] is not g:
        if len(_CHAIN_BASE) > 16:
            _CHAIN_BASE.clear()
        base = _CHAIN_BASE[id(g)] = (g, lift_of(g), {})
    lift, memo = base[1], base[2]
    N = lift.n // amap.copies
    if N <= 1:
        return None
    if "hi0" not in memo:
        SL, FL, st, fx = lift.SL, lift.FL, lift.start, lift.fixed
        hi0 = 0
        for i in range(1, N):
            if lt_differences(FL[i + N - 1], FL[i], FL[hi0 + N - 1], FL[hi0],
                   lambda: measure_cmp(fx(i), fx(i + N - 1), fx(hi0), fx(hi0 + N - 1))):
                hi0 = i
        best = 0
        for i in range(1, N):
            if lt_differences(SL[best + 1], SL[best], SL[i + 1], SL[i],
                   lambda: measure_cmp(st(best), st(best + 1), st(i), st(i + 1))):
                best = i
        memo["hi0"], memo["best"] = hi0, best
    return lift, memo


# ------------------------------------------- step-ramp maps: towards the bound

def best_ramp_plan(amap, k: int, rel: float = 1e-4, iters: int = 24):
    """For a monotone deterministic step-ramp map: the proven upper bound
    ``U`` on the class margin of every plan of at most k squeezes
    (:func:`~exactgrasp.planning.marginbound.ramp_margin_upper_deg`) and the
    best plan the levels construct (:func:`~exactgrasp.planning.marginbound.ramp_margin_plan`),
    centred and certified exactly: a bisection on the window E in (0, 4 U]
    keeps the largest E whose proposed plan verifies and certifies a class
    margin of at least E / 4.  Returns (actions, certificate, classes, U) --
    actions None when no proposal certified -- or None when the bound does
    not apply."""
    import math
    from .marginbound import ramp_margin_plan, ramp_margin_upper_deg
    from .verify import verify_plan
    if k < 2:
        return None
    U = ramp_margin_upper_deg(amap, k)
    if U is None:
        return None
    best = None

    def attempt(e_deg):
        out = ramp_margin_plan(amap, k, math.radians(e_deg))
        if out is None:
            return None
        acts = [angle_of_deg(math.degrees(a) % 360.0) for a in out[0]]
        acts[0] = _ZERO
        cert = certify_margin(amap, acts, out[1], check_exact=False)
        if not cert.ok or cert.slack is None or not verify_plan(amap, acts).ok:
            return None
        return acts, cert, out[1]

    lo, hi = 0.0, 4 * U
    for t in range(iters):
        if lo > 0 and hi / lo < 1 + rel:
            break
        mid = hi * (1 - 1e-6) if t == 0 else ((lo + hi) / 2 if lo > 0 and hi / lo < 8 else
                                               math.sqrt(max(lo, hi * 1e-9) * hi))
        got = attempt(mid)
        if got is not None and got[1].margin_deg * 4 >= mid * (1 - 1e-9):
            lo = max(mid, got[1].margin_deg * 4)
            if best is None or best[1].slack < got[1].slack:
                best = got
        else:
            hi = mid
    if best is None:
        return None, None, None, U
    acts, cert, cls = best
    a2, c2, _ = centre_plan(amap, acts, band=Fraction(1, 10 ** 6), classes=cls)
    if c2.ok and c2.slack is not None and not (c2.slack < cert.slack) and verify_plan(amap, a2).ok:
        acts, cert = a2, c2
    else:
        cert = certify_margin(amap, acts, cls)
    acts, cert = _simplify(amap, acts, cert, cls)
    return acts, cert, cls, U


def _simplify(amap, acts, cert, cls, rel: float = 1e-6):
    """Each action 2..k replaced by the simplest rational direction within
    ``rel`` times the margin of it (short ``atan2`` forms), kept when the
    plan still verifies and certifies at least (1 - 10 rel) of the margin."""
    from .verify import verify_plan
    if not cert.ok or cert.slack is None:
        return acts, cert
    d = angle_of_deg(cert.margin_deg * rel)
    if d == _ZERO:
        return acts, cert
    new = [acts[0]] + [nice_direction(a - d, a + d) for a in acts[1:]]
    c = certify_margin(amap, new, cls)
    if c.ok and c.slack is not None and c.margin_deg >= cert.margin_deg * (1 - 10 * rel) and verify_plan(amap, new).ok:
        return new, c
    return acts, cert


# --------------------------------------------------- frontier and --margin

@dataclass
class FrontierRow:
    """The best plan found with ``length`` squeezes: its certified margin
    (``certificate``; ``margin_deg`` for display), the printed decimals, and
    ``upper_deg``: a proven bound (no plan of this length has a class margin
    of ``upper_deg`` or more; None when not bounded)."""

    length: int
    actions: list
    degrees: list
    certificate: MarginCertificate
    upper_deg: float | None
    typed_lower_deg: Fraction

    @property
    def margin_deg(self) -> float:
        c = self.certificate
        return c.margin_deg if c.ok else 0.0


def _row(amap, L, acts, classes, upper, band=Fraction(1, 10 ** 9)):
    from .verify import verify_plan
    a2, c2, _ = centre_plan(amap, acts, band=band, classes=classes)
    if not verify_plan(amap, a2).ok:  # pragma: no cover - centring keeps the classes
        a2, c2 = acts, certify_margin(amap, acts, classes)
    degs, tol = typed_degrees(a2, c2)
    typed = certify_typed(amap, degs) if amap.monotone else MarginCertificate(False, None, 0.0, Fraction(0), False)
    rp = RobustPlan(a2, c2, degs, typed, classes or [], tol)
    return FrontierRow(L, a2, degs, c2, upper, rp.typed_lower_deg)


def frontier(amap, min_length: int, max_length: int, progress=None):
    """The length-margin trade-off: for each length from ``min_length`` (the
    shortest plan's) to ``max_length``, the plan with the largest margin
    found (step functions: the best class sequence by bisection, with a
    proven upper bound; other monotone maps: the margin-aware hull search).
    For a deterministic map a plan that orients with fewer squeezes also
    orients with more, so the margins never decrease with the length."""
    from .intervals import applies
    from .search import search_hulls_margin
    from .verify import as_action_map
    amap = as_action_map(amap)
    rows = []
    if not amap.monotone:
        raise ValueError("frontiers are computed for monotone maps (zero friction, the path reading, "
                         "non-deterministic maps with monotone Gamma_1 and Gamma_2)")
    if not applies(amap):
        for L in range(max(min_length, 2), max_length + 1):
            if progress is not None:
                progress(L, len(rows))
            out = best_step_plan(amap, L)
            if out is None:
                continue
            acts, cls, elo, ehi = out
            rows.append(_row(amap, L, acts, cls, ehi / 4))
    else:
        found = {}
        search_hulls_margin(amap, max_length, frontier=found, progress=progress)
        from .planner import plan as _plan
        base = _plan(amap)                 # the default robust plan of the shortest length
        best = None
        for L in range(min_length, max_length + 1):
            cand = []
            upper = None
            if amap.deterministic:
                got = best_ramp_plan(amap, L)
                if got is not None:
                    upper = got[3]
                    if got[0] is not None:
                        degs, tol = typed_degrees(got[0], got[1])
                        typed = certify_typed(amap, degs)
                        rp = RobustPlan(got[0], got[1], degs, typed, got[2], tol)
                        cand.append(FrontierRow(L, got[0], degs, got[1], upper, rp.typed_lower_deg))
            if L in found:
                r = _row(amap, L, found[L], None, upper)
                cand.append(r)
            if base.feasible and base.length == L and base.margin is not None and base.margin.ok:
                cand.append(FrontierRow(L, list(base.actions), list(base.typed_degrees), base.margin, None,
                                        base.margin_lower_deg))
            if best is not None and amap.deterministic:
                cand.append(FrontierRow(L, best.actions + [_ZERO] * (L - best.length), best.degrees +
                                        [Fraction(0)] * (L - best.length), best.certificate, None,
                                        best.typed_lower_deg))
            if not cand:
                continue
            r = max(cand, key=lambda x: x.margin_deg)
            r.length = L
            r.upper_deg = upper
            rows.append(r)
            best = r
    # monotone in the length: a shorter plan padded with free squeezes (deterministic maps only: under
    # non-deterministic friction a further squeeze can spread a point again)
    out = []
    for r in rows:
        if out and out[-1].margin_deg > r.margin_deg and amap.deterministic:
            prev = out[-1]
            pad = r.length - len(prev.actions)
            r = FrontierRow(r.length, prev.actions + [_ZERO] * pad, prev.degrees + [Fraction(0)] * pad,
                            prev.certificate, r.upper_deg, prev.typed_lower_deg)
        out.append(r)
    return out


def plan_with_margin(amap, margin_deg: Fraction, min_length: int, max_length: int):
    """The shortest plan whose certified margin (for the exact actions and the
    printed decimals) is at least ``margin_deg``, searching lengths up to
    ``max_length``.  Returns (row or None, proven, why): proven "any" (no
    plan of any length has such a class margin), "bounded" (none of at most
    ``max_length`` squeezes), or "" (none found: undecided)."""
    from .intervals import applies
    from .verify import as_action_map
    amap = as_action_map(amap)
    margin_deg = Fraction(margin_deg)
    if not applies(amap):
        widest = max(p.end - p.start if False else _deg_measure(p) for p in amap.g.pieces)
        if margin_deg * 4 > Fraction(widest).limit_denominator(10 ** 12) + Fraction(1, 10 ** 9):
            return None, "any", (f"no plan of any length has a class margin of {margin_deg} deg: every class window "
                                f"lies inside the widest step ({widest:.6f} deg), so margins stay below "
                                f"{widest / 4:.6f} deg")
    rows = frontier(amap, min_length, max_length)
    for r in rows:
        if r.certificate.ok and min(r.certificate.lower_deg, r.typed_lower_deg) >= margin_deg:
            return r, "", ""
    bounded = (bool(rows) and rows[0].length == min_length
               and all(r.upper_deg is not None for r in rows) and len(rows) == max_length - min_length + 1)
    if bounded and all(r.upper_deg <= float(margin_deg) for r in rows):
        return None, "bounded", (f"no plan of at most {max_length} squeezes has a class margin of {margin_deg} deg "
                            f"(proven by the bisection's bounds); longer plans were not searched")
    return None, "", f"no plan of at most {max_length} squeezes with a certified margin of {margin_deg} deg was found"


def _deg_measure(p) -> float:
    from ..numbers.orientation import display_measure_degrees
    return display_measure_degrees(p.start, p.end)
