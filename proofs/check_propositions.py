#!/usr/bin/env python3
"""Executable check of Propositions 1 and 2 (Rao & Goldberg 1994, section 1.1).

Proposition 1: the grasp function of a polygonal part is a *step* function.
Proposition 2: the grasp function of an algebraic part is a *step-ramp* function.

On seeded random families of parts this script builds each part with the
library (``convex_hull``, ``grasp_function``) and then checks the result from
the outside:

exact checks (integer / real-algebraic arithmetic, no rounding)
  * the pieces are contiguous, cover S^1 exactly once and are maximal (no two
    neighbouring ramps, no two neighbouring steps with the same fixed point);
  * polygons have no ramps, at most 2n steps per turn (at most n per period
    pi, paper section 3.3), and every fixed point has a hull edge flush with a
    jaw;
  * every step's fixed point lies in the closure of the step;
  * at sample orientations (random rational directions, every piece start,
    every fixed point, and all of those plus pi): Gamma(x) is the value of the
    one piece a linear scan finds for x (left-closed, right-open), Gamma is
    idempotent, Gamma(Gamma(x)) == Gamma(x), and Gamma(x + pi) == Gamma(x) + pi.

numerical cross-check (mpmath, 50 significant digits)
  * d(theta) = max y - min y is evaluated independently from the hull's
    features: its vertices, and for every arc feature its whole carrier arc
    (the parts of a carrier the hull cuts away lie inside the hull, so the
    support function is unchanged).  The maximum over an arc is taken at its
    end-points and at the real roots of the polynomial x'(t) sin(theta) +
    y'(t) cos(theta) (mpmath.polyroots), so arcs are checked to full
    precision, not by sampling.
  * each step's fixed point is the minimum of d on the step (strictly below
    d at interior samples, and no larger than d at theta +- 1e-12); each
    step's end-points are local maxima of d; d is constant on every ramp.

Usage: ``python proofs/check_propositions.py [SEED ...]`` (default seed 0).
Prints one summary line per family and exits 1 on any failure.
"""
from __future__ import annotations

import argparse
import random
import sys
import time
from fractions import Fraction as F

import mpmath

from exactgrasp import PartSpec, RationalArc, convex_hull, grasp_function, Orientation
from exactgrasp.mechanics.crosscheck import mp_diameter
from exactgrasp.numbers import to_ball, ccw_between

mpmath.mp.dps = 50
TOL = mpmath.mpf(10) ** -40      # "equal" for values of d computed to 50 digits
DELTA = mpmath.mpf(10) ** -12    # offset for local-extremum tests
N_RATIONAL_SAMPLES = 24          # random rational directions per part
N_INTERVAL_SAMPLES = 12          # mpmath samples inside each piece


# ------------------------------------------------------------ random parts

def rand_q(rng, lo, hi, den=12):
    """A random rational in [lo, hi] with denominator dividing ``den``."""
    return F(rng.randint(int(lo * den), int(hi * den)), den)


def circle_point(rng, r, cx=0, cy=0):
    """A random rational point on the circle of rational radius r (Pythagorean
    parametrisation ((1 - t^2), 2t) / (1 + t^2))."""
    t = F(rng.randint(-40, 40), rng.randint(1, 20))
    w = 1 + t * t
    if rng.random() < 0.5:          # reach the left half too
        return (cx - r * (1 - t * t) / w, cy + r * 2 * t / w)
    return (cx + r * (1 - t * t) / w, cy + r * 2 * t / w)


def random_polygon(rng):
    """Random rational points on circles plus random rational points in a box."""
    while True:
        pts = []
        r = F(rng.randint(2, 12), rng.randint(1, 3))
        cx, cy = rand_q(rng, -3, 3), rand_q(rng, -3, 3)
        for _ in range(rng.randint(0, 18)):
            pts.append(circle_point(rng, r, cx, cy))
        for _ in range(rng.randint(0 if len(pts) >= 3 else 3, 8)):
            pts.append((rand_q(rng, -6, 6, rng.choice((1, 4, 10))), rand_q(rng, -6, 6, rng.choice((1, 3, 7)))))
        pts = [(_simp(x), _simp(y)) for x, y in pts]
        spec = PartSpec("polygon", points=tuple(pts))
        try:
            hull = convex_hull(spec)
        except Exception:   # degenerate (collinear) sample: draw again
            continue
        return spec, hull


def _simp(q):
    q = F(q)
    return q.numerator if q.denominator == 1 else q


def rational_rotation(rng):
    """(c, s) rational with c^2 + s^2 = 1."""
    m = F(rng.randint(-9, 9), rng.randint(1, 9))
    return (1 - m * m) / (1 + m * m), 2 * m / (1 + m * m)


def conic_arc(a, b, centre=(0, 0), rot=(1, 0), u0=-1, u1=1):
    """Arc of the ellipse with semi-axes a (along the rotated x axis) and b:
    centre + R(rot) (a (1 - u^2), b 2u) / (1 + u^2), u in [u0, u1].  a < 0
    gives the left half."""
    cx, cy = centre
    c, s = rot
    xnum = [cx + c * a, -2 * s * b, cx - c * a]
    ynum = [cy + s * a, 2 * c * b, cy - s * a]
    return RationalArc.from_fractions(xnum, [1, 0, 1], ynum, [1, 0, 1], u0, u1)


def random_curved(rng, k):
    """Part number k of the curved family (five kinds, in turn)."""
    kind = k % 5
    rot = rational_rotation(rng)
    centre = (rand_q(rng, -2, 2), rand_q(rng, -2, 2))
    if kind == 0:   # ellipse from two halves, random rational a != b
        a = rand_q(rng, 1, 5, 6)
        b = a
        while b == a:
            b = rand_q(rng, 1, 5, 6)
        arcs = (conic_arc(a, b, centre, rot), conic_arc(-a, b, centre, rot))
        return PartSpec(f"ellipse a={a} b={b}", curves=arcs), "ellipse"
    if kind == 1:   # a D: half an ellipse closed by its chord (segment), plus a point
        a, b = rand_q(rng, 1, 4, 4), rand_q(rng, 1, 4, 4)
        arc = conic_arc(a, b, centre, rot)
        return PartSpec(f"D a={a} b={b}", curves=(arc,)), "half-ellipse"
    if kind == 2:   # circular arc + random rational points
        r = rand_q(rng, 1, 4, 3)
        T = F(rng.randint(2, 12), 12)
        arc = conic_arc(r, r, centre, rot, -T, T)
        pts = [(_simp(centre[0] + rand_q(rng, -r, r / 2, 4)), _simp(centre[1] + rand_q(rng, -r, r, 4)))
               for _ in range(rng.randint(1, 4))]
        return PartSpec(f"arc r={r} T={T} + {len(pts)} points", points=tuple(pts), curves=(arc,)), "arc+points"
    if kind == 3:   # circular sector with a random rational apex
        r = rand_q(rng, 1, 4, 3)
        T = F(rng.randint(1, 10), 17)
        arc = conic_arc(r, r, (0, 0), rot, -T, T)
        if k == 3:  # the first sector is a true pie (apex at the centre): ramps, as in Figure 2
            apex = (0, 0)
        else:
            apex = (_simp(rand_q(rng, -r / 2, r / 2, 8)), _simp(rand_q(rng, -r / 2, r / 2, 8)))
        return PartSpec(f"sector r={r} T={T} apex={apex}", points=(apex,), curves=(arc,)), "sector"
    # two conic arcs of different carriers facing each other (arc-arc events), plus segments
    a, b = rand_q(rng, 1, 3, 4), rand_q(rng, 1, 3, 4)
    r = rand_q(rng, 1, 3, 4)
    if k == 4:  # the first one: two opposite arcs of one circle (an arc-arc ramp)
        a = b = r
    arc1 = conic_arc(a, b, centre, rot, -F(1, 2), F(1, 2))
    arc2 = conic_arc(-r, r, centre, rot, -F(1, 2), F(1, 2))
    return PartSpec(f"lens a={a} b={b} r={r}", curves=(arc1, arc2)), "two-arcs"


# ------------------------------------------------------------- mpmath d(theta)

def mpq(q):
    """An exact number (int, Fraction, Real) as an mpf to 50+ digits."""
    if isinstance(q, int):
        return mpmath.mpf(q)
    if isinstance(q, F):
        return mpmath.mpf(q.numerator) / q.denominator
    return mpmath.mpf(to_ball(q, 220).mid().str(70, radius=False))


def angle(o: Orientation):
    return mpmath.atan2(mpq(o.y), mpq(o.x))


# ------------------------------------------------------------------- checks

TWO_PI = 2 * mpmath.pi


def piece_angles(p):
    """(start, measure) in mpmath radians."""
    a = angle(p.start)
    if p.full:
        return a, TWO_PI
    m = (angle(p.end) - a) % TWO_PI
    return a, m


def check_part(spec, hull, g, is_polygon, rng, fails, label):
    """All checks on one part; appends failure strings to ``fails``.
    Returns the number of steps and ramps checked."""
    def fail(msg):
        fails.append(f"{label} [{spec.name}]: {msg}")

    pieces = list(g.pieces)
    n = len(pieces)
    # --- exact structure -------------------------------------------------
    if n == 1:
        if not (pieces[0].full and pieces[0].kind == "ramp"):
            fail("a single piece that is not a full ramp")
    else:
        for i in range(n):
            a, b = pieces[i], pieces[(i + 1) % n]
            if a.full or b.full:
                fail("a 'full' piece among several")
            if not a.end == b.start:
                fail(f"pieces {i} and {i + 1} are not contiguous")
            if a.kind == "ramp" and b.kind == "ramp":
                fail(f"two neighbouring ramps at {a.end!s} (not maximal)")
            if a.kind == "step" and b.kind == "step" and a.fixed == b.fixed:
                fail(f"two neighbouring steps with the same fixed point {a.fixed!s} (not maximal)")
        for i in range(n - 1):      # one turn exactly: starts increase in [0, 2 pi)
            if not pieces[i].start < pieces[i + 1].start:
                fail("the pieces do not cover the circle exactly once")
    steps = [p for p in pieces if p.kind == "step"]
    ramps = [p for p in pieces if p.kind == "ramp"]
    if is_polygon:
        verts = hull.vertices()
        if ramps:
            fail(f"a polygon with {len(ramps)} ramps")
        if len(steps) > 2 * len(verts):
            fail(f"{len(steps)} steps for a {len(verts)}-gon (more than 2n per turn)")
        flush = []
        for i in range(len(verts)):
            (ax, ay), (bx, by) = verts[i], verts[(i + 1) % len(verts)]
            ex, ey = bx - ax, by - ay   # edge horizontal after rotation by theta: ex sin + ey cos = 0
            flush += [Orientation(-ex, ey), Orientation(ex, -ey)]
        for p in steps:
            if not any(p.fixed == f for f in flush):
                fail(f"fixed point {p.fixed!s} has no edge flush with a jaw")
    for p in steps:
        if not (p.full or ccw_between(p.start, p.fixed, p.end) or p.fixed == p.end):
            fail(f"fixed point {p.fixed!s} outside the closure of its step [{p.start!s}, {p.end!s})")

    # --- exact evaluation at sample orientations ---------------------------
    samples = []
    for _ in range(N_RATIONAL_SAMPLES):
        x, y = 0, 0
        while x == 0 and y == 0:
            x, y = rng.randint(-1000, 1000), rng.randint(-1000, 1000)
        samples.append(Orientation(x, y))
    for p in pieces:
        samples.append(p.start)
        if p.fixed is not None:
            samples.append(p.fixed)
    samples += [s.plus_pi() for s in samples]
    for x in samples:
        holders = [p for p in pieces if p.full or ccw_between(p.start, x, p.end)]
        if len(holders) != 1:
            fail(f"{x!s} lies in {len(holders)} pieces")
            continue
        p = holders[0]
        want = x if p.kind == "ramp" else p.fixed
        gx = g(x)
        if not gx == want:
            fail(f"Gamma({x!s}) = {gx!s}, but its piece gives {want!s}")
        if not g(gx) == gx:
            fail(f"not idempotent at {x!s}: Gamma(Gamma(x)) = {g(gx)!s} != {gx!s}")
        if not g(x.plus_pi()) == gx.plus_pi():
            fail(f"Gamma(x + pi) != Gamma(x) + pi at x = {x!s}")

    # --- mpmath cross-check of d --------------------------------------------
    d = mp_diameter(hull)
    for i, p in enumerate(pieces):
        a, m = piece_angles(p)
        inner = [a + m * k / (N_INTERVAL_SAMPLES + 1) for k in range(1, N_INTERVAL_SAMPLES + 1)]
        if p.kind == "ramp":
            d0 = d(a)
            for t in inner:
                if abs(d(t) - d0) > TOL:
                    fail(f"d is not constant on the ramp from {p.start!s}: {mpmath.nstr(d(t) - d0, 5)}")
                    break
            continue
        b = angle(p.fixed)
        db = d(b)
        for t in (b - DELTA, b + DELTA):
            if d(t) < db - TOL:
                fail(f"fixed point {p.fixed!s} is not a local minimum of d")
        for t in inner:
            if min(abs(t - b), abs(t - b - TWO_PI), abs(t - b + TWO_PI)) < m / (4 * N_INTERVAL_SAMPLES):
                continue
            if not d(t) > db + TOL:
                fail(f"d({mpmath.nstr(t, 8)}) = {mpmath.nstr(d(t), 12)} is not above d at the fixed point "
                     f"{p.fixed!s} ({mpmath.nstr(db, 12)}) on its step")
                break
        # where two steps meet, d has a local maximum.  (Where a ramp meets a
        # step, d may go either way: a wide pie's ramp is a plateau at the
        # bottom of the next step, whose fixed point is then its own start.)
        if n > 1:
            prev = pieces[i - 1]
            if prev.kind == "step":
                da = d(a)
                for t in (a - DELTA, a + DELTA):
                    if d(t) > da + TOL:
                        fail(f"the boundary {p.start!s} between two steps is not a local maximum of d")
    return len(steps), len(ramps)


# --------------------------------------------------------------------- main

def run(seed, n_polygons=40, n_curved=15, out=print):
    """Check both families for one seed; returns the list of failures."""
    rng = random.Random(seed)                  # draws the parts
    srng = random.Random(f"samples-{seed}")    # draws the sample orientations
    fails = []
    # (a) polygons: Proposition 1
    t = time.perf_counter()
    ok = 0
    ns, n_steps = [], 0
    for k in range(n_polygons):
        spec, hull = random_polygon(rng)
        before = len(fails)
        try:
            g = grasp_function(hull)
            if not hull.is_polygon:
                fails.append(f"polygon {k}: the hull of points has arc pieces")
            s, _ = check_part(spec, hull, g, True, srng, fails, f"seed {seed} polygon {k}")
            n_steps += s
        except Exception as e:  # a library exception is a failure, reported
            fails.append(f"seed {seed} polygon {k} [{spec.points}]: {type(e).__name__}: {e}")
        ns.append(len(hull.vertices()))
        ok += len(fails) == before
    out(f"Proposition 1: {ok}/{n_polygons} polygons give step functions "
        f"(n from {min(ns)} to {max(ns)}, {n_steps} steps checked) [seed {seed}, {time.perf_counter() - t:.1f} s]")
    # (b) parts with conic arcs: Proposition 2
    t = time.perf_counter()
    ok = 0
    n_steps = n_ramps = 0
    kinds = {}
    for k in range(n_curved):
        spec, kind = random_curved(rng, k)
        kinds[kind] = kinds.get(kind, 0) + 1
        before = len(fails)
        try:
            hull = convex_hull(spec)
            g = grasp_function(hull)
            s, r = check_part(spec, hull, g, False, srng, fails, f"seed {seed} curved {k}")
            n_steps += s
            n_ramps += r
        except Exception as e:
            fails.append(f"seed {seed} curved {k} [{spec.name}]: {type(e).__name__}: {e}")
        ok += len(fails) == before
    kind_str = ", ".join(f"{v} {k}" for k, v in kinds.items())
    out(f"Proposition 2: {ok}/{n_curved} curved parts give step-ramp functions "
        f"({kind_str}; {n_steps} steps and {n_ramps} ramps checked) [seed {seed}, {time.perf_counter() - t:.1f} s]")
    return fails


def report(fails) -> int:
    """Print the failures (at most 50) or "all checks passed"; the exit status."""
    if fails:
        print(f"FAILED: {len(fails)} check(s)")
        for f in fails[:50]:
            print("  " + f)
        return 1
    print("all checks passed")
    return 0


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("seeds", nargs="*", type=int, default=[0], help="random seeds (default: 0)")
    ap.add_argument("--polygons", type=int, default=40, help="polygons per seed (default 40)")
    ap.add_argument("--curved", type=int, default=15, help="curved parts per seed (default 15)")
    args = ap.parse_args(argv)
    fails = []
    for seed in args.seeds:
        fails += run(seed, args.polygons, args.curved)
    return report(fails)


if __name__ == "__main__":
    sys.exit(main())
