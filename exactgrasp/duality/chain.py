"""Constructions of the duality (paper, section 3.1, Figure 7): the chain of
vertices on the rays of a step-ramp function's breakpoints, the polygon Q'
and the GP part Q.

Frame: at jaw orientation theta (direction vector ``(x, y)``), the upper jaw's
outward normal is the part-frame direction ``(y, x)``; the vertex that touches
the upper jaw at a breakpoint theta lies on that ray from the centre O (the
origin).  Every vertex is ``F sqrt(G) (y, x)`` with F, G in the field of the
breakpoint directions (:class:`Scale`): links of the chain multiply F by a
ratio of dot products, a ramp (equal radii, an arc about O) multiplies G by
``|u|^2 / |v|^2``.  No number's degree grows with the number of ramps.

A *link* goes from the vertex on ray p to the vertex on ray q along the line
with normal r: ``V_q . r = V_p . r``, so ``s_q = s_p (p.r) / (q.r)``.  The
paper's parallelogram edge for a step [u, v) with fixed point a is the link
(u, v, a).  The corrected construction (docs/duality.md) splits a step into
links on intermediate rays: on the falling side (u to a) each link's normal is
its landing ray (the foot of the perpendicular from O is its end), on the
rising side its starting ray (the foot is its start), and one link with
normal a crosses a.  These edges have their foot outside or at an end, so they
change the length ratio without changing Gamma.
"""
from __future__ import annotations

import math
from fractions import Fraction

from ..mechanics.steps import RAMP, STEP
from ..numbers import Orientation, Real
from ..numbers.orientation import ccw_between
from ..numbers.real import as_real, simplify_number as _simplify
from .closure import dot, ratio, half_turn
from .stepramp import step_kind, INTERIOR, DECREASING, INCREASING

__all__ = ["Scale", "ChainVertex", "Chain", "paper_chain", "corrected_chain", "ConstructionFailed"]


class ConstructionFailed(Exception):
    """Internal: a planned configuration did not work out; try another."""


class Scale:
    """``F * sqrt(G)`` with F > 0, G > 0 in the field of the input directions."""

    __slots__ = ("F", "G")

    def __init__(self, F, G=1):
        self.F, self.G = F, G

    def times(self, c) -> "Scale":
        return Scale(_mul(self.F, c), self.G)

    def times_sqrt(self, g) -> "Scale":
        return Scale(self.F, _mul(self.G, g))

    def exact(self):
        """The exact value (a rational, or a Real with one square root)."""
        v = _mul(_mul(self.F, self.F), self.G)
        if isinstance(v, Real):
            return Real.sqrt(v)
        r = Real.sqrt(v)
        return r.to_fraction() if r.is_rational() else r

    def __float__(self):
        return float(self.F) * math.sqrt(float(self.G))


def _mul(a, b):
    if isinstance(a, (int, Fraction)) and isinstance(b, (int, Fraction)):
        q = Fraction(a) * Fraction(b)
        return q.numerator if q.denominator == 1 else q
    r = as_real(a) * as_real(b)
    if r.is_rational():
        q = r.to_fraction()
        return q.numerator if q.denominator == 1 else q
    return r


class ChainVertex:
    """A vertex ``scale * (ray.y, ray.x)`` on the ray of jaw orientation ``ray``."""

    __slots__ = ("scale", "ray", "_xy")

    def __init__(self, scale: Scale, ray: Orientation):
        self.scale, self.ray, self._xy = scale, ray, None

    def exact(self):
        if self._xy is None:
            k = self.scale.exact()
            self._xy = (_simplify(k * self.ray.y) if self.ray.y != 0 else 0,
                        _simplify(k * self.ray.x) if self.ray.x != 0 else 0)
        return self._xy

    def float(self):
        k = float(self.scale) / 1.0
        return (k * float(self.ray.y), k * float(self.ray.x))


class Chain:
    """Half a turn of vertices (first on the start ray, last on the ray
    turned by pi) and the indices ``i`` of ramps (an arc about O from vertex
    i to vertex i + 1)."""

    def __init__(self, vertices, ramps, name):
        self.vertices, self.ramps, self.name = vertices, ramps, name

    def closes(self) -> bool:
        """Whether the last vertex is exactly minus the first."""
        a, b = self.vertices[0], self.vertices[-1]
        lam = ratio(-dot(b.ray, a.ray), dot(a.ray, a.ray))
        # s_b * lam = s_a  <=>  (F_b lam)^2 G_b = F_a^2 G_a
        from ..numbers import certified_sign
        return certified_sign(lambda Fb, Gb, Fa, Ga, l: (Fb * l) ** 2 * Gb - Fa * Fa * Ga,
                              b.scale.F, b.scale.G, a.scale.F, a.scale.G, lam) == 0

    def polygon(self):
        """Q' (ramps as straight edges) counter-clockwise? The chain runs
        clockwise around the part (theta increasing); returns vertices in the
        chain order for the full turn (exact coordinates)."""
        half = [v.exact() for v in self.vertices[:-1]]
        return half + [(-x, -y) for x, y in half]

    def polygon_float(self):
        half = [v.float() for v in self.vertices[:-1]]
        return half + [(-x, -y) for x, y in half]

    def part_dict(self, name="dual"):
        """The GP part Q as a part-file object: every vertex under "points",
        every ramp (and its opposite) as a circular arc about the origin."""
        h = len(self.vertices) - 1
        pts = self.polygon()
        arcs = []
        for i in self.ramps:
            for sgn in (1, -1):
                a, b = self.vertices[i].exact(), self.vertices[i + 1].exact()
                if sgn < 0:
                    a, b = (-a[0], -a[1]), (-b[0], -b[1])
                # theta increasing runs clockwise: counter-clockwise from b to a
                arcs.append({"center": [0, 0], "from": [str(b[0]), str(b[1])], "to": [str(a[0]), str(a[1])]})
        del h
        return {"name": name, "points": [[str(x), str(y)] for x, y in pts], "arcs": arcs}


# ------------------------------------------------------------ the paper's

def paper_chain(g) -> Chain:
    """The paper's chain of parallelograms (Figure 7), vertex on the start ray
    of piece 0 with scale 1 (the vertical first diagonal).  Call only when
    :func:`~exactgrasp.duality.closure.paper_defined` holds; the chain need not
    close."""
    half = half_turn(g)
    s = Scale(1, 1)
    verts = [ChainVertex(s, half[0].start)]
    ramps = []
    for p in half:
        u, v = p.start, p.end
        if p.kind == RAMP:
            ramps.append(len(verts) - 1)
            s = s.times_sqrt(ratio(dot(u, u), dot(v, v)))
        else:
            s = s.times(ratio(dot(u, p.fixed), dot(v, p.fixed)))
        verts.append(ChainVertex(s, v))
    return Chain(verts, ramps, "paper")


# ------------------------------------------------------- the corrected one

_LIMIT = math.radians(89.0)


def _angles(p):
    """Float (u, a, v) with u <= a <= v (radians), for planning only."""
    u = p.start.radians()
    m = math.radians(p.measure_degrees())
    if p.kind == RAMP:
        return u, None, u + m
    k = step_kind(p)
    if k == DECREASING:
        return u, u + m, u + m
    if k == INCREASING:
        return u, u, u + m
    a = u + (p.fixed.radians() - u) % (2 * math.pi)
    return u, a, u + m


def _min_links(span):
    return max(1, math.ceil(span / _LIMIT - 1e-12)) if span > 0 else 0


def _step_ratio(p, nd, ni):
    """Float radius ratio |V_v| / |V_u| of a step split into nd falling and ni
    rising links."""
    u, a, v = _angles(p)
    k = step_kind(p)
    if k == DECREASING:
        return math.cos((v - u) / nd) ** nd
    if k == INCREASING:
        return 1.0 / math.cos((v - u) / ni) ** ni
    return math.cos((a - u) / nd) ** nd / math.cos((v - a) / ni) ** ni


def _tilt_range(p, nd, ni):
    """(low, high) radius ratios of the absorbing step: its first falling
    link tilted from pure (high) to merged with the next (low)."""
    u, a, v = _angles(p)
    k = step_kind(p)
    span = (v - u) if k == DECREASING else (a - u)
    d = span / nd
    if nd < 2 or 2 * d >= _LIMIT:
        return None
    rise = 1.0 if k == DECREASING else math.cos((v - a) / ni) ** ni
    hi = math.cos(d) ** nd / rise
    lo = math.cos(2 * d) * math.cos(d) ** (nd - 2) / rise
    return lo, hi


def _rational_direction(phi, lo: Orientation, hi: Orientation, tol, bits=8):
    """A small rational direction within ``tol`` radians of the float angle
    phi (so that later rays keep their order) and strictly inside the
    counter-clockwise arc (lo, hi)."""
    b0 = max(bits, int(math.log2(4.0 / max(tol, 1e-300))) + 1)
    for b in range(b0, b0 + 200, 4):
        den = 1 << b
        c, s = math.cos(phi), math.sin(phi)
        o = Orientation(round(c * den), round(s * den))
        if abs(math.atan2(float(o.y), float(o.x)) - math.atan2(s, c)) > tol:
            continue
        if ccw_between(lo, o, hi) and not o == lo:
            return o
    raise ConstructionFailed("no rational direction found")  # pragma: no cover


def _step_links(p, nd, ni):
    """Exact links (p, q, r) of a step split into nd falling and ni rising
    links (intermediate rays rational, strictly increasing)."""
    u, a, v = _angles(p)
    k = step_kind(p)
    U, V = p.start, p.end
    A = p.fixed
    rays = [U]
    kinds = []
    if k == DECREASING:
        for i in range(1, nd):
            rays.append(_rational_direction(u + (v - u) * i / nd, rays[-1], V, (v - u) / nd / 4))
        rays.append(V)
        kinds = ["fall"] * nd
    elif k == INCREASING:
        for i in range(1, ni):
            rays.append(_rational_direction(u + (v - u) * i / ni, rays[-1], V, (v - u) / ni / 4))
        rays.append(V)
        kinds = ["rise"] * ni
    else:
        for i in range(1, nd):
            rays.append(_rational_direction(u + (a - u) * i / nd, rays[-1], A, (a - u) / nd / 4))
        kinds = ["fall"] * (nd - 1) + ["cross"]
        first_inc = True
        for i in range(1, ni):
            lo = A if first_inc else rays[-1]
            first_inc = False
            rays.append(_rational_direction(a + (v - a) * i / ni, lo, V, (v - a) / ni / 4))
        rays.append(V)
        kinds += ["rise"] * (ni - 1)
    links = []
    for (P, Qr), kind in zip(zip(rays, rays[1:]), kinds):
        r = Qr if kind == "fall" else (P if kind == "rise" else A)
        links.append((P, Qr, r))
    return links


def _propagate(s, links, verts):
    for P, Qr, r in links:
        s = s.times(ratio(dot(P, r), dot(Qr, r)))
        verts.append(ChainVertex(s, Qr))
    return s


_LEVELS = (1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64, 96, 128)


def _absorber_fit(p, target):
    """(nd, ni) for the absorbing step whose tilt range contains the float
    radius ratio ``target``, or None."""
    u, a, v = _angles(p)
    k = step_kind(p)
    nis = [0] if k == DECREASING else sorted({max(_min_links(v - a), L) for L in _LEVELS})
    for ni in nis:
        nd = 2
        while nd < 2000:
            rng = _tilt_range(p, nd, ni)
            if rng is not None:
                lo, hi = rng
                if lo * (1 + 1e-9) < target < hi * (1 - 1e-9):
                    return nd, ni
                if lo * (1 + 1e-9) >= target:
                    break  # larger nd only raises the range further
            nd += 1
    return None


def _window_width(p):
    u, a, v = _angles(p)
    if step_kind(p) == DECREASING:
        return -math.log(math.cos(min(v - u, _LIMIT)))
    return min(-math.log(math.cos(min(v - a, _LIMIT))), -math.log(math.cos(min(a - u, _LIMIT))))


def _plan(half, absorber):
    """Float plans: per-piece (nd, ni) -- falling and rising link counts --
    and the absorber's (nd, ni) whose tilt range contains the radius ratio
    that closes the chain.  Greedy: start from the paper's links (or the
    fewest links under 90 degrees) and double the links of the side that
    pulls the log of the product of radius ratios furthest out of the
    absorber's window, until it falls inside.  Yields plans, simplest first."""
    p = half[absorber]
    u, a, v = _angles(p)
    if step_kind(p) == DECREASING:
        B0 = -math.log(math.cos(min(v - u, _LIMIT)))
        A, B = 0.05 * B0, 0.5 * B0
    else:
        A = 0.5 * math.log(math.cos(min(v - a, _LIMIT)))
        B = -0.5 * math.log(math.cos(min(a - u, _LIMIT)))
    items = []  # [sign, span, count, piece index, side]
    for j, q in enumerate(half):
        if q.kind == RAMP or j == absorber:
            continue
        qu, qa, qv = _angles(q)
        if qa > qu:
            items.append([-1, qa - qu, _min_links(qa - qu), j, 0])
        if qv > qa:
            items.append([1, qv - qa, _min_links(qv - qa), j, 1])

    def contrib(it):
        sgn, span, k = it[0], it[1], it[2]
        return sgn * -k * math.log(math.cos(span / k))

    for _ in range(400):
        total = sum(contrib(it) for it in items)
        if A < total < B:
            cfg = [None if q.kind == RAMP else [0, 0] for q in half]
            for it in items:
                cfg[it[3]][it[4]] = it[2]
            fit = _absorber_fit(p, math.exp(-total))
            if fit is not None:
                cfg[absorber] = fit
                yield [tuple(c) if c is not None else None for c in cfg]
                return
            # the absorber cannot reach this ratio: aim closer to 1
            A, B = A / 2, B / 2
            continue
        want = -1 if total <= A else 1
        cands = [it for it in items if it[0] == want and it[2] < 1 << 14]
        if not cands:
            return
        worst = max(cands, key=lambda it: abs(contrib(it)))
        worst[2] *= 2


def corrected_chain(g, max_tries=6) -> Chain:
    """The corrected construction (docs/duality.md): refine steps into links
    whose feet fall outside them so that the chain closes exactly; one
    absorbing step (interior, else decreasing) has its first link tilted to
    land exactly on the vertex that closes the chain.  Raises
    ConstructionFailed when no plan is found (a bug if the theorem says a
    dual exists; reported as such)."""
    n2 = len(g.pieces) // 2
    base = half_turn(g)
    # absorbers: interior steps first, then decreasing ones
    cands = [i for i, p in enumerate(base) if p.kind == STEP and step_kind(p) == INTERIOR]
    cands += [i for i, p in enumerate(base) if p.kind == STEP and step_kind(p) == DECREASING]
    # widest absorbing window first: the others then need the fewest links
    # (every link adds bits to the coordinates)
    cands = sorted(cands, key=lambda i: -_window_width(base[i]))[:4] + cands
    if not cands:
        raise ConstructionFailed("no interior or decreasing step to absorb the closure")
    for idx in cands[:12]:
        start = (idx + 1) % n2
        half = half_turn(g, start)
        absorber = n2 - 1
        tries = 0
        for cfg in _plan(half, absorber):
            tries += 1
            if tries > max_tries:
                break
            try:
                return _build(half, cfg, absorber)
            except ConstructionFailed:
                continue
    raise ConstructionFailed("no closing configuration found")


def _build(half, cfg, absorber) -> Chain:
    s = Scale(1, 1)
    u0 = half[0].start
    verts = [ChainVertex(s, u0)]
    ramps = []
    for j, p in enumerate(half):
        if p.kind == RAMP:
            ramps.append(len(verts) - 1)
            s = s.times_sqrt(ratio(dot(p.start, p.start), dot(p.end, p.end)))
            verts.append(ChainVertex(s, p.end))
            continue
        nd, ni = cfg[j]
        links = _step_links(p, nd, ni)
        if j != absorber:
            s = _propagate(s, links, verts)
            continue
        # the absorber: the last vertex must be minus the first
        um = p.end
        lam = ratio(-dot(um, u0), dot(u0, u0))
        target = Scale(ratio(1, lam), 1)  # s_m = s_0 / lam, s_0 = 1
        rest = 1
        for P, Qr, r in links[1:]:
            rest = _mul(rest, ratio(dot(P, r), dot(Qr, r)))
        s1 = Scale(ratio(target.F, rest), target.G)
        # validity of the tilted first link (float check; the exact check is
        # the verification of the whole dual)
        B = verts[-1].float()
        t1 = float(s1)
        P1 = links[0][1]
        V1 = (t1 * float(P1.y), t1 * float(P1.x))
        if not _tilt_ok(B, V1, links):
            raise ConstructionFailed("tilted link out of range")
        verts.append(ChainVertex(s1, P1))
        _propagate(s1, links[1:], verts)
    return Chain(verts, ramps, "projection-chain")


def _tilt_ok(B, V1, links):
    """Float sanity check: the tilted link's normal lies between its landing
    ray and the next link's normal (strictly, with a margin)."""
    ex, ey = V1[0] - B[0], V1[1] - B[1]
    # jaw orientation of the edge's outward normal (clockwise traversal):
    # theta = atan2(e_y, -e_x) as in polygon_envelope, with the chain running
    # clockwise around the part
    th = math.atan2(-ey, ex)
    lo = links[0][1].radians()
    hi = links[1][2].radians()
    span = (hi - lo) % (2 * math.pi)
    off = (th - lo) % (2 * math.pi)
    return 1e-12 < off < span - 1e-12 or abs(off) < 1e-15
