"""An independent floating-point cross-check of the frictional set F.

**Display / trust only.**  Nothing in the library may call this module to
decide anything: the exact answer is :func:`frictional_orientations` (exact
elimination on the contact events).  This module re-evaluates the friction
test of the paper's equations (3)/(4) for parallel jaws,

    |cross(p - q, n)| < mu * dot(p - q, n),    n = (sin theta, cos theta),

with mpmath at a chosen number of digits, at sample orientations next to and
between the boundaries of a computed F, and reports where the two disagree.
It shares no code with the elimination: the contact points p (maximising
``x sin + y cos``) and q (minimising it) are found from the hull's *features*
(vertex coordinates, and the polynomials ``X, Y, W`` of each arc, solved for
the parameter where the arc's tangent is perpendicular to n with
``mpmath.polyroots``), never from the hull's envelope pieces, the contact
events or the branch eliminants.  The only exact numbers it reads are the
hull's input data, mu, and the endpoints of F (converted to high-precision
floats).

It also checks every ``F.boundary_counts`` entry against the bound of the
proof of Lemma 1: at most ``2 kappa**2 + kappa - 1`` boundary solutions per
system ((5) and (6)) and event.

A disagreement means one of the two computations is wrong (or a sample fell
within the floating-point noise of a boundary: such samples are counted as
*inconclusive*, not as disagreements); it is evidence for a human, not an
input to any algorithm.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction

import mpmath

from ..numbers import Real, to_ball
from ..parts.arcs import ArcGeom
from ..parts.circles import CircleArc
from ..parts.hull import Hull, Vertex

__all__ = ["mp_diameter", "CrosscheckReport", "Disagreement", "crosscheck_frictional", "lemma1_bound"]


def lemma1_bound(kappa: int) -> int:
    """Lemma 1's bound on the solutions of one boundary system ((5) or (6))."""
    return 2 * kappa ** 2 + kappa - 1


@dataclass(frozen=True)
class Disagreement:
    """One failed check.  ``kind`` is "sample" (the mpmath friction test at
    ``theta_deg`` says ``got`` where F says ``expected``) or "lemma1" (a
    boundary count above the bound; ``detail`` names the entry)."""

    kind: str
    detail: str
    theta_deg: float | None = None
    expected: object = None
    got: object = None
    margin: float | None = None   # mu d - |D| at the sample (positive: frictional)


@dataclass
class CrosscheckReport:
    """What :func:`crosscheck_frictional` checked and what disagreed."""

    mu: Fraction
    digits: int
    n_samples: int = 0             # friction tests evaluated and compared
    n_inconclusive: int = 0        # samples at a flush edge or within the noise of a boundary
    n_bound_checks: int = 0        # Lemma 1 comparisons (two per boundary_counts entry)
    disagreements: list = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return not self.disagreements

    @property
    def n_checks(self) -> int:
        return self.n_samples + self.n_bound_checks

    def __repr__(self):
        return (f"CrosscheckReport(mu={self.mu}, digits={self.digits}, samples={self.n_samples}, "
                f"inconclusive={self.n_inconclusive}, bound_checks={self.n_bound_checks}, "
                f"disagreements={self.disagreements!r})")


# ------------------------------------------------------------ conversions

def _mpf(x, prec_bits):
    """An exact number (int, Fraction, Real) as an mpf at the current precision."""
    if isinstance(x, int):
        return mpmath.mpf(x)
    if isinstance(x, Fraction):
        return mpmath.mpf(x.numerator) / x.denominator
    if isinstance(x, Real) and x.is_rational():
        q = x.to_fraction()
        return mpmath.mpf(q.numerator) / q.denominator
    ball = to_ball(x, prec_bits)
    man, exp = ball.mid().man_exp()
    return mpmath.ldexp(mpmath.mpf(int(man)), int(exp))


def _angle(o, prec_bits):
    """An Orientation as an mpf angle in [0, 2 pi)."""
    a = mpmath.atan2(_mpf(o.y, prec_bits), _mpf(o.x, prec_bits))
    return a + 2 * mpmath.pi if a < 0 else a


class _Geometry:
    """The hull's features in mpmath: vertex points, arcs (X, Y, W, range)
    and circular arcs (centre, radius, end-points)."""

    def __init__(self, hull: Hull, prec_bits):
        self.points = []
        self.arcs = []
        self.circles = []
        seen = set()
        for piece in hull.pieces:
            f = piece.feature
            if isinstance(f, Vertex):
                self.points.append((_mpf(f.x, prec_bits), _mpf(f.y, prec_bits)))
            elif isinstance(f, ArcGeom):
                if id(f) in seen:
                    continue
                seen.add(id(f))
                X, Y, W = (list(map(int, c)) for c in (f.arc.X, f.arc.Y, f.arc.W))
                n = max(len(X), len(Y), len(W))
                X, Y, W = (c + [0] * (n - len(c)) for c in (X, Y, W))
                # tangent direction (X'W - XW', Y'W - YW') as coefficient lists
                Tx = _sub(_mul(_der(X), W), _mul(X, _der(W)))
                Ty = _sub(_mul(_der(Y), W), _mul(Y, _der(W)))
                ta, tb = _mpf(f.ta, prec_bits), _mpf(f.tb, prec_bits)
                self.arcs.append((X, Y, W, Tx, Ty, ta, tb))
                for t in (ta, tb):
                    self.points.append(self._at(X, Y, W, t))
            elif isinstance(f, CircleArc):
                if id(f) in seen:
                    continue
                seen.add(id(f))
                c = (_mpf(f.center[0], prec_bits), _mpf(f.center[1], prec_bits))
                a = (_mpf(f.frm[0], prec_bits) - c[0], _mpf(f.frm[1], prec_bits) - c[1])
                b = (_mpf(f.to[0], prec_bits) - c[0], _mpf(f.to[1], prec_bits) - c[1])
                self.circles.append((c, mpmath.sqrt(_mpf(f.r2, prec_bits)), a, b))
                self.points += [(c[0] + a[0], c[1] + a[1]), (c[0] + b[0], c[1] + b[1])]
            else:  # pragma: no cover
                raise TypeError(f"unknown hull feature {f!r}")

    @staticmethod
    def _at(X, Y, W, t):
        w = _ev(W, t)
        return _ev(X, t) / w, _ev(Y, t) / w

    def candidates(self, nx, ny):
        """Every point that can be extreme in direction n: the vertices, the
        arc end-points and the arc points whose tangent is perpendicular to n."""
        out = list(self.points)
        for X, Y, W, Tx, Ty, ta, tb in self.arcs:
            m = max(len(Tx), len(Ty))
            coeffs = [(Tx[k] if k < len(Tx) else 0) * nx + (Ty[k] if k < len(Ty) else 0) * ny for k in range(m)]
            for t in _real_roots(coeffs, ta, tb):
                out.append(self._at(X, Y, W, t))
        m = mpmath.sqrt(nx * nx + ny * ny)
        for (cx, cy), r, (ax, ay), (bx, by) in self.circles:
            # the arc (< 180 degrees, counter-clockwise from a to b) holds the
            # point of outward normal u iff u lies between a and b; both n
            # and -n (the candidates serve the maximum and the minimum)
            for ux, uy in ((nx, ny), (-nx, -ny)):
                if ax * uy - ay * ux >= 0 and ux * by - uy * bx >= 0:
                    out.append((cx + r * ux / m, cy + r * uy / m))
        return out


def mp_diameter(hull: Hull, digits: int = 50):
    """d(theta) as a function of an mpmath angle, computed from the hull's
    features in mpmath at the current precision (``mpmath.mp``; ``digits``
    sets the precision of the conversions): vertices, arc end-points, the
    arc points whose tangent is horizontal after rotation and the points of
    circular arcs whose normal is vertical.  An oracle for
    checks (proofs, notebooks), independent of the exact contact events; it
    never decides anything in the library."""
    geom = _Geometry(hull, int(digits * 3.33) + 40)

    def d(theta):
        s, c = mpmath.sin(theta), mpmath.cos(theta)
        ys = [x * s + y * c for x, y in geom.candidates(s, c)]
        return max(ys) - min(ys)
    return d


def _der(c):
    return [k * c[k] for k in range(1, len(c))] or [0]


def _mul(a, b):
    out = [0] * (len(a) + len(b) - 1)
    for i, x in enumerate(a):
        for j, y in enumerate(b):
            out[i + j] += x * y
    return out


def _sub(a, b):
    n = max(len(a), len(b))
    return [(a[k] if k < len(a) else 0) - (b[k] if k < len(b) else 0) for k in range(n)]


def _ev(c, t):
    acc = mpmath.mpf(0)
    for a in reversed(c):
        acc = acc * t + a
    return acc


def _real_roots(coeffs, lo, hi):
    """Real roots in [lo, hi] of sum coeffs[k] t^k (mpf coefficients,
    constant first): closed form up to degree 2, mpmath.polyroots above (with
    a sign-change scan and mpmath.findroot as the fallback)."""
    c = list(coeffs)
    scale = max((abs(v) for v in c), default=0)
    if scale == 0:
        return []
    tiny = scale * mpmath.mpf(10) ** (-(mpmath.mp.dps - 5))
    while c and abs(c[-1]) <= tiny:
        c.pop()
    if len(c) <= 1:
        return []
    if len(c) == 2:
        roots = [-c[0] / c[1]]
    elif len(c) == 3:
        a, b, k = c[2], c[1], c[0]
        disc = b * b - 4 * a * k
        if disc < -tiny * scale:
            roots = []
        else:
            r = mpmath.sqrt(max(disc, 0))
            q = -(b + r) / 2 if b >= 0 else -(b - r) / 2   # stable form
            roots = [q / a] + ([k / q] if q != 0 else [])
    else:
        roots = None
        hi_first = list(reversed(c))
        for steps, extra in ((100, 20), (500, 100), (3000, 400)):
            try:
                zs = mpmath.polyroots(hi_first, maxsteps=steps, extraprec=extra)
            except mpmath.libmp.libhyper.NoConvergence:
                continue
            tol = mpmath.mpf(10) ** (-(mpmath.mp.dps // 2))
            roots = [mpmath.re(z) for z in zs if abs(mpmath.im(z)) <= tol * max(1, abs(z))]
            break
        if roots is None:
            roots = _scan_roots(c, lo, hi)
    return [t for t in roots if lo <= t <= hi]


def _scan_roots(c, lo, hi, n=400):
    f = lambda t: _ev(c, t)  # noqa: E731
    out = []
    xs = [lo + (hi - lo) * k / n for k in range(n + 1)]
    for a, b in zip(xs, xs[1:]):
        fa, fb = f(a), f(b)
        if fa == 0:
            out.append(a)
        elif fa * fb < 0:
            out.append(mpmath.findroot(f, (a, b), solver="anderson"))
    return out


def _margin(geom: _Geometry, theta, mu, tie_tol):
    """mu d - |D| at theta for the upper and lower contacts (positive: strictly
    frictional), or None at a tie (an edge flush with a jaw: the contact is
    not a single point there, and the paper's test is not defined)."""
    nx, ny = mpmath.sin(theta), mpmath.cos(theta)
    pts = geom.candidates(nx, ny)
    hs = [x * nx + y * ny for x, y in pts]
    hmax, hmin = max(hs), min(hs)
    ups = [p for p, h in zip(pts, hs) if hmax - h <= tie_tol]
    los = [p for p, h in zip(pts, hs) if h - hmin <= tie_tol]
    if _spread(ups) > tie_tol or _spread(los) > tie_tol:
        return None
    (px, py), (qx, qy) = ups[0], los[0]
    vx, vy = px - qx, py - qy
    D = vx * ny - vy * nx
    d = vx * nx + vy * ny
    return mu * d - abs(D)


def _spread(points):
    x0, y0 = points[0]
    return max(max(abs(x - x0), abs(y - y0)) for x, y in points)


# ------------------------------------------------------------ the check

def crosscheck_frictional(hull: Hull, F, mu, digits: int = 50) -> CrosscheckReport:
    """Cross-check a computed frictional set ``F`` (of ``hull`` at friction
    ``mu``) with mpmath at ``digits`` digits.

    For a display / trust report only: never use the result to decide
    anything in the library (the exact F is the answer; this is an
    independent second opinion, see the module docstring).

    Samples: each interval endpoint +- 10**-(digits/3) radians, each
    interval's midpoint, seven evenly spaced points of each gap (for an empty
    or full F, the quarter points between consecutive hull breakpoints and
    their antipodes), and every orientation at which two hull points (vertices
    or arc ends) are vertically aligned.  Samples at a flush edge (the
    contact is not a point) or within the numerical noise of a boundary are
    counted as inconclusive.  The expected value of a
    sample is its membership in F (read from F's endpoints); the observed
    value is the friction-cone test (3)/(4) evaluated independently.  Every
    ``F.boundary_counts`` entry is compared with :func:`lemma1_bound`.
    """
    mu = Fraction(mu)
    report = CrosscheckReport(mu=mu, digits=digits)
    prec_bits = int(digits * 3.33) + 32
    with mpmath.workdps(digits + 10):
        mu_f = mpmath.mpf(mu.numerator) / mu.denominator
        two_pi = 2 * mpmath.pi
        eps = mpmath.mpf(10) ** (-mpmath.mpf(digits) / 3)
        noise = mpmath.mpf(10) ** (-int(digits * 0.75))
        tie_tol = mpmath.mpf(10) ** (-int(digits * 0.6))
        geom = _Geometry(hull, prec_bits)

        arcs = []  # (start, length) in radians
        if not F.full:
            for a, b in F.intervals:
                s, e = _angle(a, prec_bits), _angle(b, prec_bits)
                length = (e - s) % two_pi
                if length == 0:
                    length = two_pi  # a == b: the circle minus one point
                arcs.append((s, length))

        def in_F(theta):
            if F.full:
                return True
            for s, length in arcs:
                off = (theta - s) % two_pi
                if 0 < off < length:
                    return True
            return False

        samples = []  # (label, theta)
        if F.full or not arcs:
            brk = sorted({_angle(p.start, prec_bits) for p in hull.pieces}
                         | {(_angle(p.start, prec_bits) + mpmath.pi) % two_pi for p in hull.pieces})
            for i, x in enumerate(brk):
                y = brk[i + 1] if i + 1 < len(brk) else brk[0] + two_pi
                for k in (1, 2, 3):
                    samples.append((f"breakpoint {i} + {k}/4 of the way", x + (y - x) * k / 4))
        else:
            for k, (s, length) in enumerate(arcs):
                e = s + length
                samples.append((f"interval {k} midpoint", s + length / 2))
                if length > 4 * eps:
                    samples += [(f"interval {k} start + eps", s + eps), (f"interval {k} end - eps", e - eps)]
                samples += [(f"interval {k} start - eps", s - eps), (f"interval {k} end + eps", e + eps)]
                # the gap up to the next interval
                ns = arcs[(k + 1) % len(arcs)][0]
                gap = (ns - e) % two_pi
                if gap > 4 * eps:
                    samples += [(f"gap after interval {k}, {j}/8 of the way", e + gap * j / 8) for j in range(1, 8)]
        # where a pair of vertices is vertical (a candidate step end: ratio 0)
        for i, (px, py) in enumerate(geom.points):
            for qx, qy in geom.points[i + 1:]:
                if abs(px - qx) + abs(py - qy) > tie_tol:
                    star = mpmath.atan2(px - qx, py - qy)
                    samples += [("vertical vertex pair", star), ("vertical vertex pair", star + mpmath.pi)]

        for label, theta in samples:
            theta = theta % two_pi
            expected = in_F(theta)
            m = _margin(geom, theta, mu_f, tie_tol)
            if m is None or abs(m) <= noise:
                report.n_inconclusive += 1
                continue
            report.n_samples += 1
            got = m > 0
            if got != expected:
                report.disagreements.append(Disagreement(
                    "sample", label, float(mpmath.degrees(theta)), expected, got, float(m)))

    for entry in F.boundary_counts:
        kind, kappa, n_minus, n_plus = entry
        bound = lemma1_bound(kappa)
        for name, n in (("b D - a d", n_minus), ("b D + a d", n_plus)):
            report.n_bound_checks += 1
            if not 0 <= n <= bound:
                report.disagreements.append(Disagreement(
                    "lemma1", f"{kind} event, kappa={kappa}: {n} roots of {name} > {bound}",
                    expected=bound, got=n))
    return report
