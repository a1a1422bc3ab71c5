"""The polygon code's constructions lifted to symbolic points (rectangle and
sector families): symbolic orientations (``Ang``), the structure taken from
the library's exact result at a rational sample with every predicate
re-asked symbolically (``lift``), and the Theorem 3 bounds of the lifted
pieces (Rao & Goldberg 1994, section 3.3)."""
from __future__ import annotations

import sympy as sp

from .symbolic import (ClosedFormError, decide_positive_symbols, library_number, pretty, record_check, same_number,
                       sym_expr, to_fraction)

__all__ = ["Ang", "ANG_ZERO", "ANG_HALF_PI", "ang_half", "ang_cmp", "ang_lt", "ang_eq", "ang_ccw_between",
           "SVertex", "SArc", "lift", "compare_gamma", "slope_ratio", "events_at", "rmax", "lifted_bounds",
           "BOUND_NAMES", "check_bounds", "bound_texts"]


class Ang:
    """A symbolic orientation atan2(y, x), as :class:`~exactgrasp.numbers.Orientation`."""

    __slots__ = ("x", "y")

    def __init__(self, x, y):
        self.x, self.y = sp.cancel(sym_expr(x)), sp.cancel(sym_expr(y))

    def plus_pi(self):
        return Ang(-self.x, -self.y)

    def __add__(self, o):
        a, b, c, d = self.x, self.y, o.x, o.y
        return Ang(a * c - b * d, a * d + b * c)

    def __sub__(self, o):
        a, b, c, d = self.x, self.y, o.x, o.y
        return Ang(a * c + b * d, b * c - a * d)

    def normalized(self, S):
        """The same angle with a primitive polynomial direction vector."""
        nx, dx = sp.fraction(sp.together(self.x))
        ny, dy = sp.fraction(sp.together(self.y))
        L = sp.lcm(dx, dy)
        X, Y = sp.cancel(self.x * L), sp.cancel(self.y * L)
        if S.sign(L, "denominator") < 0:
            X, Y = -X, -Y
        g = sp.gcd(X, Y)
        if g != 0 and g != 1:
            if S.sign(g, "common factor") < 0:
                g = -g
            X, Y = sp.cancel(X / g), sp.cancel(Y / g)
        return Ang(sp.factor(X), sp.factor(Y))

    def at(self, S):
        from ..numbers import Orientation
        return Orientation(to_fraction(S.at(self.x)), to_fraction(S.at(self.y)))

    def tan(self):
        return sp.factor(sp.cancel(self.y / self.x))

    def __str__(self):
        return f"atan2({self.y}, {self.x})"


ANG_ZERO = Ang(1, 0)


ANG_HALF_PI = Ang(0, 1)


def ang_half(a, S):
    sy = S.sign(a.y, "half-plane")
    return 0 if sy > 0 or (sy == 0 and S.sign(a.x, "half-plane") > 0) else 1


def ang_cmp(a, b, S):
    """Orientation._cmp: order of the representatives in [0, 2 pi)."""
    h1, h2 = ang_half(a, S), ang_half(b, S)
    if h1 != h2:
        return -1 if h1 < h2 else 1
    return -S.sign(a.x * b.y - a.y * b.x, "cyclic order")


def ang_lt(a, b, S):
    return ang_cmp(a, b, S) < 0


def ang_eq(a, b, S):
    return (S.sign(a.x * b.y - a.y * b.x, "equal orientations") == 0
            and S.sign(a.x * b.x + a.y * b.y, "equal orientations") > 0)


def ang_ccw_between(a, x, b, S):
    if ang_eq(a, b, S):
        return True
    if ang_lt(a, b, S):
        return not ang_lt(x, a, S) and ang_lt(x, b, S)
    return not ang_lt(x, a, S) or ang_lt(x, b, S)


class SVertex:
    def __init__(self, name, x, y):
        self.name, self.x, self.y = name, sym_expr(x), sym_expr(y)
        self.is_arc = False


class SArc:
    """A symbolic rational arc (X, Y)/W in the variable ``var`` on [ta, tb]."""

    def __init__(self, name, X, Y, W, var, ta, tb, S):
        self.name, self.X, self.Y, self.W, self.var = name, sp.expand(X), sp.expand(Y), sp.expand(W), var
        self.ta, self.tb = sym_expr(ta), sym_expr(tb)
        v = var
        self.Tx = sp.expand(sp.diff(X, v) * W - X * sp.diff(W, v))
        self.Ty = sp.expand(sp.diff(Y, v) * W - Y * sp.diff(W, v))
        kappa = sp.factor(self.Tx * sp.diff(self.Ty, v) - self.Ty * sp.diff(self.Tx, v))
        sg = decide_positive_symbols(kappa)
        if sg is None:
            from ..errors import UnsupportedError
            raise UnsupportedError(f"curvature sign of {kappa} is not constant under the assumptions")
        self.sigma = sg
        self.kappa = kappa
        self.is_arc = True

    def theta_at(self, tv):
        cx, cy = (-self.Tx, self.Ty) if self.sigma > 0 else (self.Tx, -self.Ty)
        return Ang(cx.subs(self.var, tv), cy.subs(self.var, tv))

    def point(self, tv):
        w = self.W.subs(self.var, tv)
        return sp.cancel(self.X.subs(self.var, tv) / w), sp.cancel(self.Y.subs(self.var, tv) / w)

    def dprime_vs_point(self, q):
        """branch.point_poly(A, q, "dprime") with symbolic coefficients."""
        dx = self.X - self.W * q.x
        dy = self.Y - self.W * q.y
        f = sp.expand(-(dx * self.Tx + dy * self.Ty))
        return f if self.sigma > 0 else -f


def lift(hull, vertices, arcs, S, der):
    """Re-derive the library's exact result at the sample with symbolic
    features: envelope, contact events, d' runs, Gamma.  Returns
    (pieces, events) with pieces (kind, start, end, fixed) and events
    (start, end, upper, lower) of symbolic objects."""
    from ..errors import UnsupportedError
    from ..mechanics.diameter import contact_events
    lib_pieces = hull.pieces
    feats = []  # per library piece: (symbolic feature, t_start, t_end)
    for p in lib_pieces:
        if p.is_arc:
            g = p.feature
            match = None
            for A in arcs:
                v = A.var
                lx, ly, lw = (sum(int(c) * v ** i for i, c in enumerate(cs)) for cs in (g.arc.X, g.arc.Y, g.arc.W))
                X, Y, W = (S.at(e) for e in (A.X, A.Y, A.W))
                if sp.expand(lx * W - X * lw) == 0 and sp.expand(ly * W - Y * lw) == 0 and A.sigma == g.sigma:
                    if not (S.at(A.ta) == library_number(g.ta) and S.at(A.tb) == library_number(g.tb)):
                        raise UnsupportedError(
                            f"at the sample the library splits {A.name} into convex pieces (piece [{g.ta}, {g.tb}]: "
                            f"it turns by more than 90 degrees); split arcs are not lifted")
                    match = A
            if match is None:
                raise ClosedFormError(f"library arc {g.arc} not among the symbolic arcs")

            def tsym(tv, A=match):
                for c in (A.ta, A.tb):
                    if S.at(c) == library_number(tv):
                        return c
                raise UnsupportedError("an envelope breakpoint inside an arc (a tangent from a point): "
                                       "not supported by the closed-form lift")
            feats.append((match, tsym(p.t_start), tsym(p.t_end)))
        else:
            pt = p.feature.point
            match = [V for V in vertices if S.at(V.x) == library_number(pt[0]) and S.at(V.y) == library_number(pt[1])]
            if len(match) != 1:
                raise ClosedFormError(f"library vertex {pt} not among the symbolic vertices")
            feats.append((match[0], None, None))
    n = len(feats)
    starts = []
    for k in range(n):
        cur, prev = feats[k], feats[k - 1]
        if cur[0].is_arc:
            st = cur[0].theta_at(cur[1])
        elif not prev[0].is_arc:
            ex_, ey_ = prev[0].x - cur[0].x, prev[0].y - cur[0].y
            st = Ang(-ex_, ey_)  # polygon_envelope: the edge to the next ccw vertex, atan2(e_y, -e_x)
        else:
            px, py = prev[0].point(prev[2])
            if sp.cancel(px - cur[0].x) != 0 or sp.cancel(py - cur[0].y) != 0:
                raise UnsupportedError("a vertex joined to an arc by a tangent segment: not supported")
            st = prev[0].theta_at(prev[2])  # a corner at the arc's end
        st = st.normalized(S)
        if not st.at(S) == lib_pieces[k].start:
            raise ClosedFormError(f"envelope breakpoint {st} != library {lib_pieces[k].start}")
        starts.append(st)
    for k in range(n):
        S.sign(starts[k].x * starts[(k + 1) % n].y - starts[k].y * starts[(k + 1) % n].x, "envelope order")
        A = feats[k][0]
        if A.is_arc:  # arcs.convex_pieces: one piece turns by at most 90 degrees
            t0, t1 = A.theta_at(feats[k][1]), A.theta_at(feats[k][2])
            if S.sign(t0.x * t1.x + t0.y * t1.y, "arc turning <= 90 degrees") < 0:  # pragma: no cover
                raise ClosedFormError("an arc piece turning by more than 90 degrees")
    names = [f[0].name for f in feats]
    der.append("envelope (library at the sample, increasing theta): " + ", ".join(
        f"{nm} from {st}" for nm, st in zip(names, starts)))
    # contact events
    idx = {id(p): k for k, p in enumerate(lib_pieces)}
    bps = [(starts[k], lib_pieces[k].start) for k in range(n)] + \
          [(starts[k].plus_pi(), lib_pieces[k].start.plus_pi()) for k in range(n)]
    events = []
    for e in contact_events(hull):
        cands = [sa for sa, la in bps if la == e.start]
        if not cands:  # pragma: no cover - every event starts at a (shifted) envelope breakpoint
            raise ClosedFormError(f"event start {e.start} is no envelope breakpoint")
        st = cands[0]
        for c in cands[1:]:
            if not ang_eq(c, st, S):  # pragma: no cover - _eq raises on a coincidence at the sample only
                raise ClosedFormError("event breakpoints coincide at the sample only")
        events.append([st, None, feats[idx[id(e.upper)]], feats[idx[id(e.lower)]]])
    for k, ev in enumerate(events):
        ev[1] = events[(k + 1) % len(events)][0]
        S.sign(ev[0].x * ev[1].y - ev[0].y * ev[1].x, "event order")
    # d' runs (diameter._event_runs)
    runs = []
    kinds = []
    for st, en, up, lo in events:
        U, L = up[0], lo[0]
        if not U.is_arc and not L.is_arc:
            dx, dy = U.x - L.x, U.y - L.y
            sa = S.sign(dx * st.x - dy * st.y, "d' at event start")
            sb = S.sign(dx * en.x - dy * en.y, "d' at event end")
            if sa > 0 and sb < 0:
                star = Ang(dy, dx).normalized(S)  # p - q vertical: atan2(dx, dy)
                rr = [(st, star, 1), (star, en, -1)]
            elif sa <= 0:
                rr = [(st, en, -1)]
            else:
                rr = [(st, en, 1)]
            kinds.append(f"{U.name}-{L.name}")
        elif U.is_arc != L.is_arc:
            A, q = (U, L) if U.is_arc else (L, U)
            f = A.dprime_vs_point(q)
            if f != 0:
                raise UnsupportedError(f"arc-vertex event with d' = {sp.factor(f)} not identically zero: root "
                                       f"tracking with parameters is not implemented")
            rr = [(st, en, 0)]
            kinds.append(f"{U.name}-{L.name} (d' = 0: {q.name} is the centre of {A.name})")
        else:
            raise UnsupportedError("arc-arc events are not lifted (use the elimination route, as for the ellipse)")
        runs += [r for r in rr if not ang_eq(r[0], r[1], S)]
    der.append(f"{len(events)} contact events: " + ", ".join(kinds) + "; d' sign on vertex-vertex events from "
               "dx*cos - dy*sin at both ends, split where p - q is vertical, atan2(dx, dy) (diameter._vv_runs)")
    merged = []
    for r in runs:
        if merged and merged[-1][2] == r[2]:
            merged[-1] = (merged[-1][0], r[1], r[2])
        else:
            merged.append(r)
    if len(merged) > 1 and merged[0][2] == merged[-1][2]:
        last = merged.pop()
        merged[0] = (last[0], merged[0][1], last[2])
    # grasp.grasp_from_runs
    pieces = []
    for s_, e_, sign in merged:
        if sign == 0:
            pieces.append(("ramp", s_, e_, None))
            continue
        target = e_ if sign < 0 else s_
        if pieces and pieces[-1][0] == "step" and ang_eq(pieces[-1][3], target, S):
            prev = pieces.pop()
            pieces.append(("step", prev[1], e_, target))
        else:
            pieces.append(("step", s_, e_, target))
    if len(pieces) > 1 and pieces[0][0] == "step" and pieces[-1][0] == "step" and ang_eq(pieces[0][3], pieces[-1][3], S):
        last = pieces.pop()
        pieces[0] = ("step", last[1], pieces[0][2], last[3])
    return pieces, events


def compare_gamma(pieces, gamma, S):
    """Exact piece-by-piece equality of the lifted Gamma at the sample with the library's."""
    lib = list(gamma.pieces)
    if len(lib) != len(pieces):
        return False
    for k in range(len(lib)):
        rot = lib[k:] + lib[:k]
        if all(p[0] == q.kind and p[1].at(S) == q.start and p[2].at(S) == q.end
               and ((p[3] is None and q.fixed is None) or (p[3] is not None and q.fixed is not None
                                                           and p[3].at(S) == q.fixed))
               for p, q in zip(pieces, rot)):
            return True
    return False


def slope_ratio(ev, th, S):
    """|D| / d of a symbolic event's configuration at th (bounds.slope_ratio)."""
    U, L = ev[2][0], ev[3][0]
    if U.is_arc or L.is_arc:
        return sp.Integer(0)  # only lifted when d' = 0 identically on the event
    dx, dy = U.x - L.x, U.y - L.y
    nx, ny = th.y, th.x
    D = dx * ny - dy * nx
    d = dx * nx + dy * ny
    if S.sign(d, "d > 0") <= 0:  # pragma: no cover
        raise ClosedFormError("non-positive jaw distance")
    sD = S.sign(D, "|D|")
    return sp.factor(sp.cancel(sD * D / d))


def events_at(events, b, S):
    for i, e in enumerate(events):
        if ang_eq(e[0], b, S):
            return events[i - 1], e
    for e in events:
        if ang_ccw_between(e[0], b, e[1], S):
            return e, e
    raise ClosedFormError("orientation not covered")  # pragma: no cover


def rmax(vals, S, pick_max=True):
    best = None
    for v in vals:
        if best is None:
            best = v
            continue
        sg = S.sign(v - best, "compare")
        if (sg > 0) if pick_max else (sg < 0):
            best = v
    return best


def lifted_bounds(pieces, events, S):
    """Theorem 3 quantities (bounds.theorem3_bounds) on the lifted Gamma."""
    steps = [p for p in pieces if p[0] == "step"]
    offs = []
    for _k, a, c, b in steps:
        meas = (c - a).normalized(S)
        left, right = (b - a).normalized(S), (c - b).normalized(S)
        off = left if ang_lt(left, right, S) else right
        if ang_eq(b, a, S) or ang_eq(b, c, S):
            off = ANG_ZERO
        offs.append((meas, off, right))
    a1 = a2 = a2p = None
    for meas, off, right in offs:
        if a1 is None or ang_lt(off, a1, S):
            a1 = off
        if a2 is None or ang_lt(a2, meas, S):
            a2 = meas
        if a2p is None or ang_lt(a2p, right, S):
            a2p = right

    def tan_of(x):
        return x.tan() if ang_lt(x, ANG_HALF_PI, S) else None
    per_closure, per_interior = [], []
    for _k, _a, _c, b in steps:
        l, r = events_at(events, b, S)
        rl, rr = slope_ratio(l, b, S), slope_ratio(r, b, S)
        per_closure.append(rmax([rl, rr], S, pick_max=False) if l is not r else rl)
        per_interior.append(rmax([rl, rr], S, pick_max=True) if l is not r else rl)
    cands = []
    for e in events:
        cands += [slope_ratio(e, e[0], S), slope_ratio(e, e[1], S)]
    return {
        "alpha1": a1, "alpha2": a2, "alpha2_paper": a2p,
        "mu1": tan_of(a1), "mu2": tan_of(a2), "mu2_paper": tan_of(a2p),
        "mu_critical": rmax(per_closure, S, pick_max=False),
        "mu_critical_interior": rmax(per_interior, S, pick_max=False),
        "mu_disk": rmax(cands, S, pick_max=True),
    }


BOUND_NAMES = ("mu1", "mu2", "mu2_paper", "mu_critical", "mu_critical_interior", "mu_disk")


def check_bounds(checked, label, instance, bounds_sym, subs, lib_bounds):
    for name in BOUND_NAMES:
        sym = bounds_sym[name]
        symv = None if sym is None else sp.Rational(sym.subs(subs))
        libv = getattr(lib_bounds, name)
        record_check(checked, f"{label} {name} = bounds.theorem3_bounds(...).{name}", instance, libv,
                     "none" if symv is None else symv, same_number(libv, symv))


def bound_texts(bnd, subs) -> dict:
    return {k: (str(v) if isinstance(v, Ang) else pretty(v, subs)) for k, v in bnd.items()}
