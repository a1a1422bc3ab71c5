#!/usr/bin/env python3
"""Executable check of Lemma 1 and Theorem 1 (Rao & Goldberg 1994, section 2).

Lemma 1: for an algebraic part, the set F of frictional orientations is a
finite set of intervals; its boundaries are solutions of systems (5)/(6), at
most 2 kappa^2 + kappa - 1 per system.
Theorem 1: under deterministic friction the grasp map Gamma_d is a step-ramp
function.

On seeded random families of parts (convex polygons with rational vertices;
parts with conic arcs: ellipses from two rational halves, half-ellipses
closed by their chord, circular arcs plus points, circular sectors -- all with
random rational sizes and rational rotations) and a few random rational mu
each, the script builds F and Gamma_d with the library
(``frictional_orientations``, ``deterministic_map``) and checks them from the
outside, with the library's own exact predicates (``Orientation`` order and
equality, ``bounds.slope_ratio``) and none of its algorithms.

Must hold (a failure exits 1):

* Lemma 1 -- F is the whole circle or a finite tuple of non-empty open arcs,
  pairwise disjoint and once around S^1 in cyclic order; their number is at
  most what the per-event root counts allow; F is pi-symmetric.  Every solved
  system's root count (``FrictionalSet.boundary_counts``: roots of b D - a d
  and of b D + a d inside each arc event, mu = a/b) is at most
  2 kappa^2 + kappa - 1, with one entry per arc event.  Every endpoint of F
  inside a single contact event solves (5)/(6): |d'| / d = mu there, exactly.
* F is open and is what equations (3)-(4) say: no endpoint of an arc of F is
  in F or frictional (some contact configuration there has |d'| / d >= mu),
  and at every sample orientation ``F.contains(x)`` holds exactly when
  |d'| / d < mu for every contact configuration at x.
* Theorem 1, both readings -- Gamma_d is a valid ``StepRampFunction`` (the
  constructor accepts its pieces again; contiguous, once around, maximal: no
  two neighbouring ramps, no two neighbouring steps with one value), it is the
  identity on F, every step value is a fixed point of Gamma_d, and
  Gamma_d(x + pi) = Gamma_d(x) + pi.  "literal" reading: Gamma_d = Gamma off
  the closure of F.
* Theorem 1, "path" reading -- moreover every step's value lies in the
  closure of the step; Gamma_d is monotone: its values at the sorted samples
  go once around S^1 without stepping back (exactly one cyclic descent, i.e.
  the unwrapped values are non-decreasing); it is idempotent on the samples,
  Gamma_d(Gamma_d(x)) == Gamma_d(x); and it follows its rule: off F the part
  turns from x towards Gamma(x) (the shorter way) and stops at the first point
  of the closure of F on its way, with an arc of F just beyond, or at
  Gamma(x).  (At the left end a of an F arc the left-closed identity ramp
  [a, b) holds a even when the part would turn away from the arc: counted
  and printed, not a failure.)

Reported, not required (the paper's Theorem 1 asserts a step-ramp function
for its formula, Gamma_d = id on F and Gamma elsewhere; the formula need not
give one): for the "literal" reading, whether Gamma_d is monotone, whether it
is idempotent on samples, how many steps have their value outside the step's
closure (not steps in the sense of section 1.1), and at how many endpoints of
F Gamma_d differs from Gamma (the left-closed ramp again).

Samples per (part, mu): random rational directions, every piece start and
fixed point of Gamma (and of both Gamma_d where not float-close to those),
every endpoint of F, a rational point inside each arc of F and just beside
each endpoint and each piece start of Gamma, and all of these plus pi.  The
membership test against |d'| / d and the endpoint tests run on [0, pi) (the
pi-symmetry of F is checked separately).

Floats only propose: sample points (then verified exactly to lie where
wanted), a sort order (verified pair by pair), and candidates for equality
(two orientations whose float angles differ by more than 1e-9 rad -- far above
the error of the float conversion -- are taken as distinct; closer ones are
compared exactly).

Usage: ``python proofs/check_friction.py [SEED ...] [--polygons N]
[--curved M] [--mus K] [--workers W]`` (default seed 0; ``--workers`` runs
the seeds on a local Dask cluster, the ``sweep`` extra, with the same report).  Prints one summary line per check
family and seed, then "all checks passed" or the failures; exits 1 on a
failure of a must-hold check.
"""
from __future__ import annotations

import argparse
import bisect
import math
import os
import random
import sys
import time
from fractions import Fraction as Q

from exactgrasp import (PartSpec, convex_hull, grasp_function, frictional_orientations, deterministic_map,
                        Orientation, StepRampFunction, Interval)
from exactgrasp.mechanics import contact_events
from exactgrasp.mechanics.bounds import slope_ratio
from exactgrasp.numbers.orientation import ccw_between

if os.path.dirname(os.path.abspath(__file__)) not in sys.path:
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
# the random part generators of the Propositions 1-2 check (shared, not duplicated)
from check_propositions import random_polygon, conic_arc, rational_rotation, rand_q, report, _simp  # noqa: E402

N_RATIONAL_SAMPLES = 16


def lemma1_bound(kappa: int) -> int:
    """Lemma 1's bound on the solutions of one system (5) or (6)."""
    return 2 * kappa * kappa + kappa - 1


# ------------------------------------------------------------ random parts

def random_conic_part(rng, k):
    """Curved part number k: four kinds in turn (conic arcs, kappa = 2)."""
    kind = k % 4
    rot = rational_rotation(rng)
    centre = (rand_q(rng, -2, 2), rand_q(rng, -2, 2))
    if kind == 0:   # an ellipse from two rational halves, a != b
        a = rand_q(rng, 1, 5, 6)
        b = a
        while b == a:
            b = rand_q(rng, 1, 5, 6)
        return PartSpec(f"ellipse a={a} b={b} rot={rot}",
                        curves=(conic_arc(a, b, centre, rot), conic_arc(-a, b, centre, rot))), "ellipse"
    if kind == 1:   # half an ellipse closed by its chord
        a, b = rand_q(rng, 1, 4, 4), rand_q(rng, 1, 4, 4)
        return PartSpec(f"half-ellipse a={a} b={b} rot={rot}", curves=(conic_arc(a, b, centre, rot),)), "half-ellipse"
    if kind == 2:   # a circular arc plus random rational points
        r = rand_q(rng, 1, 4, 3)
        T = Q(rng.randint(2, 12), 12)
        pts = tuple((_simp(centre[0] + rand_q(rng, -r, r / 2, 4)), _simp(centre[1] + rand_q(rng, -r, r, 4)))
                    for _ in range(rng.randint(1, 4)))
        return PartSpec(f"arc r={r} T={T} rot={rot} + points {pts}", points=pts,
                        curves=(conic_arc(r, r, centre, rot, -T, T),)), "arc+points"
    # a circular sector (the first one a true pie: apex at the centre)
    r = rand_q(rng, 1, 4, 3)
    T = Q(rng.randint(1, 10), 17)
    apex = (0, 0) if k == 3 else (_simp(rand_q(rng, -r / 2, r / 2, 8)), _simp(rand_q(rng, -r / 2, r / 2, 8)))
    return PartSpec(f"sector r={r} T={T} rot={rot} apex={apex}", points=(apex,),
                    curves=(conic_arc(r, r, (0, 0), rot, -T, T),)), "sector"


def random_mus(rng, n):
    """n distinct random rational mu > 0, in turn from (0, 1/2], (0, 1] and
    (0, 3] (denominators up to 20, 12 and 4)."""
    out = []
    ranges = [(20, Q(1, 2)), (12, Q(1)), (4, Q(3))]
    while len(out) < n:
        dmax, hi = ranges[len(out) % 3]
        den = rng.randint(1, dmax)
        mu = Q(rng.randint(1, max(1, int(hi * den))), den)
        if mu not in out:
            out.append(mu)
    return out


# ------------------------------------------------------------ exact helpers
#
# Equal algebraic orientations that are distinct objects are costly to
# compare (the filtered predicates fall back to exact arithmetic exactly when
# the answer is "equal"), so the checker keeps one object per sample, tries
# identity before ``==``, and uses float angles only to *propose* candidates
# (nearest neighbours, sort order) that it then confirms or refutes exactly.

EPS_NEAR = 1e-9        # radians: "float-close", a candidate for exact equality
EPS_SIDE = 1e-7        # radians: offset of the rational points beside an endpoint


def same(x, y):
    return x is y or x == y


def ccw(a, x, b):
    """x in the counter-clockwise arc [a, b) (all of S^1 when a == b), as
    ``ccw_between`` but trying identity first."""
    if a is b or x is a:
        return True
    if x is b:
        return False
    return ccw_between(a, x, b)


def _inside_open(a, x, b):
    """x in the open counter-clockwise arc (a, b)."""
    return not same(x, a) and ccw(a, x, b)


def _open_arcs_meet(p, q, r, s):
    """Do the open counter-clockwise arcs (p, q) and (r, s) intersect?  (Two
    arcs meet iff one holds the other's start, or they start together.)"""
    return same(p, r) or _inside_open(p, r, q) or _inside_open(r, p, s)


def rational_at(angle):
    """A rational direction at a float angle (a proposal, to be verified)."""
    sc = 1 << 40
    return Orientation(int(round(math.cos(angle) * sc)), int(round(math.sin(angle) * sc)))


def rational_inside(a, b):
    """A rational direction strictly inside the open arc (a, b), proposed in
    floating point and verified exactly; the exact midpoint if that fails."""
    m = (b.radians() - a.radians()) % (2 * math.pi)
    for k in (2, 3, 5):
        o = rational_at(a.radians() + m / k)
        if _inside_open(a, o, b):
            return o
    return Interval(a, b).midpoint()


def rationals_beside(x):
    """Rational directions just before and just after x, verified exactly
    (x strictly inside the tiny arc between them); [] if that fails."""
    r = x.radians()
    lo, hi = rational_at(r - EPS_SIDE), rational_at(r + EPS_SIDE)
    return [lo, hi] if _inside_open(lo, x, hi) else []


class OSet:
    """A set of exact orientations: membership by identity, else by float
    proposal + exact ==."""

    def __init__(self, xs):
        self.items = sorted(((x.radians(), x) for x in xs), key=lambda t: t[0])
        self.keys = [k for k, _ in self.items]
        self.ids = {id(x) for _, x in self.items}

    def add(self, x):
        r = x.radians()
        i = bisect.bisect_left(self.keys, r)
        self.keys.insert(i, r)
        self.items.insert(i, (r, x))
        self.ids.add(id(x))

    def find(self, x):
        if id(x) in self.ids:
            return x
        r = x.radians()
        i = bisect.bisect_left(self.keys, r - EPS_NEAR)
        cands = []
        while i < len(self.items) and self.keys[i] <= r + EPS_NEAR:
            cands.append(self.items[i][1])
            i += 1
        if r < EPS_NEAR or r > 2 * math.pi - EPS_NEAR:   # near 0: look at the other end too
            cands += [y for k, y in self.items if k < EPS_NEAR or k > 2 * math.pi - EPS_NEAR]
        for y in cands:
            if same(x, y):
                return y
        return None

    def __contains__(self, x):
        return self.find(x) is not None


class Canon:
    """One object per exact value: ``canon(x)`` is the first registered
    orientation equal to x (registered in order of preference), or x itself,
    which is then registered.  Memoised by object (objects are kept alive)."""

    def __init__(self, preferred=()):
        self.set = OSet([])
        self.memo = {}
        for x in preferred:
            self(x)

    def __call__(self, x):
        hit = self.memo.get(id(x))
        if hit is not None:
            return hit[1]
        y = self.set.find(x)
        if y is None:
            y = x
            self.set.add(x)
        self.memo[id(x)] = (x, y)
        return y


def unique_sorted(xs):
    """The distinct orientations of xs in increasing [0, 2 pi) order, one
    object each (float order proposed, then every adjacent pair checked
    exactly; an exact sort if the proposal is wrong)."""
    out = []
    for x in sorted(xs, key=lambda o: o.radians()):
        if out and abs(out[-1].radians() - x.radians()) <= EPS_NEAR and same(out[-1], x):
            continue
        if out and abs(out[0].radians() + 2 * math.pi - x.radians()) <= EPS_NEAR and same(out[0], x):
            continue
        out.append(x)
    if all(out[i] < out[i + 1] for i in range(len(out) - 1)):
        return out
    ex = []
    for x in sorted(out):                   # exact fallback
        if not ex or not same(ex[-1], x):
            ex.append(x)
    return ex


def events_at(events, x):
    """The contact events whose closed arc [start, end] holds x."""
    return [e for e in events if ccw(e.start, x, e.end) or same(x, e.end)]


def frictional_exact(events, x, mu):
    """Equations (3)-(4) at x: every contact configuration at x has |d'|/d < mu."""
    return all(slope_ratio(e, x) < mu for e in events_at(events, x))


def cyclic_descents(vals):
    """The indices i (cyclically) with vals[i+1] < vals[i] in [0, 2 pi) order.
    Values read in the order of the sorted samples go once around S^1 without
    ever stepping back (non-decreasing unwrapped values, one turn in all) iff
    there is exactly one such descent: every forward step across 0 and every
    backward step not across 0 is a descent, and the forward crossings of 0
    outnumber the backward ones by the winding number."""
    n = len(vals)
    out = []
    for i in range(n):
        u, v = vals[i], vals[(i + 1) % n]
        if u is not v and v < u:
            out.append(i)
    return out


def step_back(vals, desc):
    """(i, i + 1) for the descent that steps back the least (for messages: the
    one descent of a monotone sequence is its wrap past 0, nearly a full turn)."""
    if not desc:
        return 0, 1 % len(vals)
    n = len(vals)
    i = min(desc, key=lambda k: (vals[k].radians() - vals[(k + 1) % n].radians()) % (2 * math.pi))
    return i, (i + 1) % n


class Evaluated:
    """A step-ramp function evaluated once on the samples (values cached)."""

    def __init__(self, f, samples, canon):
        self.f = f
        self.pieces = [f.piece_at(x) for x in samples]
        self.vals = [x if p.kind == "ramp" else canon(p.fixed) for x, p in zip(samples, self.pieces)]
        self.canon = canon
        self._at_fixed = {}

    def twice(self, i):
        """f(f(x_i)): the value of a ramp point is itself; a step's value b
        is evaluated once per step."""
        p = self.pieces[i]
        if p.kind == "ramp":
            return self.vals[i]
        k = id(p)
        if k not in self._at_fixed:
            self._at_fixed[k] = self.canon(self.f(p.fixed))
        return self._at_fixed[k]


# ------------------------------------------------------------------- checks

class Stats:
    def __init__(self):
        self.cases = self.lemma_ok = self.arcs = self.full = 0
        self.arc_events = self.systems_ok = self.max_minus = self.max_plus = 0
        self.kappas = set()
        self.endpoints = self.fsamples = self.open_ok = self.endpoint_roots = 0
        self.path_ok = self.lit_ok = self.samples = self.path_differs_gamma = self.path_left_closed = 0
        self.lit_monotone = self.lit_idem = self.lit_idem_fail_cases = 0
        self.lit_bad_steps = self.lit_bad_step_cases = self.lit_boundary_diff = 0
        self.examples = {}


def check_lemma1(events, F, stats, bad):
    """F is all of S^1 or finitely many disjoint open arcs in cyclic order,
    within the room the root counts allow, pi-symmetric; Lemma 1's bound."""
    ivs = list(F.intervals)
    if F.full and ivs:
        bad("F is all of S^1 but also lists arcs")
    for a, b in ivs:
        if same(a, b):
            bad(f"an empty (or full) arc ({a}, {b}) in F")
    n = len(ivs)
    if n > 1:
        for i in range(n):
            (a, b), (c, _) = ivs[i], ivs[(i + 1) % n]
            if not (_inside_open(a, b, c) or same(b, c)):
                bad(f"F arcs {i} and {(i + 1) % n} overlap or are out of order")
        if len(cyclic_descents([a for a, _ in ivs])) != 1:
            bad("the arcs of F do not go once around S^1 in order")
    # the root counts of Lemma 1
    arc_events = [e for e in events if e.upper.is_arc or e.lower.is_arc]
    counts = list(F.boundary_counts)
    if not F.mu == 0 and len(counts) != len(arc_events):
        bad(f"{len(counts)} boundary-count entries for {len(arc_events)} arc events")
    room = 2 * (len(events) - len(arc_events))      # a vertex-vertex event: at most 2 arcs
    for kind, kappa, nm, npl in counts:
        stats.arc_events += 1
        stats.kappas.add(kappa)
        stats.max_minus, stats.max_plus = max(stats.max_minus, nm), max(stats.max_plus, npl)
        if nm <= lemma1_bound(kappa) and npl <= lemma1_bound(kappa):
            stats.systems_ok += 1
        else:
            bad(f"{kind} event: {nm} and {npl} roots exceed Lemma 1's bound {lemma1_bound(kappa)} (kappa {kappa})")
        room += nm + npl + 1       # sign runs of b D - a d and of b D + a d: at most nm + npl + 1 overlaps
    if n > room:
        bad(f"{n} arcs in F, more than the {room} the root counts allow")
    # pi-symmetry: (a, b) in F iff (a + pi, b + pi) in F
    starts = OSet(a for a, _ in ivs)
    for a, b in ivs:
        c = starts.find(a.plus_pi())
        partner = next((bb for aa, bb in ivs if aa is c), None) if c is not None else None
        if partner is None or not same(partner, b.plus_pi()):
            bad(f"F is not pi-symmetric at the arc ({a}, {b})")
            break
    stats.arcs += n
    stats.full += bool(F.full)


def _valid_structure(gd, bad, what):
    try:
        if not StepRampFunction(list(gd.pieces)) == gd:
            bad(f"{what}: rebuilding from its pieces gives a different function")
    except ValueError as e:
        bad(f"{what}: the StepRampFunction constructor rejects its pieces: {e}")
    ps = list(gd.pieces)
    n = len(ps)
    if n == 1:
        if not ps[0].full:
            bad(f"{what}: a single piece that does not cover S^1")
        return
    for i in range(n):
        a, b = ps[i], ps[(i + 1) % n]
        if a.full or not same(a.end, b.start):
            bad(f"{what}: pieces {i} and {i + 1} are not contiguous")
        if a.kind == "ramp" and b.kind == "ramp":
            bad(f"{what}: two neighbouring ramps at {a.end} (not maximal)")
        if a.kind == "step" and b.kind == "step" and same(a.fixed, b.fixed):
            bad(f"{what}: neighbouring steps with one value {a.fixed} (not maximal)")
    if len(cyclic_descents([p.start for p in ps])) != 1:
        bad(f"{what}: the pieces do not cover S^1 exactly once")


def _in_closure_of_step(p):
    return p.full or ccw(p.start, p.fixed, p.end) or same(p.fixed, p.end)


def check_common(gd, E, samples, in_F, partner, bad, what):
    """Both readings: valid, maximal, identity on F, step values fixed, pi-periodic."""
    _valid_structure(gd, bad, what)
    for i, x in enumerate(samples):
        if in_F[i] and not same(E.vals[i], x):
            bad(f"{what}: Gamma_d({x}) = {E.vals[i]} != x on F")
    memo = {}
    for i, j in enumerate(partner):
        u, v = E.vals[i], E.vals[j]
        key = (id(u), id(v))
        if key not in memo:            # values repeat (one per step): compare each pair once
            memo[key] = (u, v, same(v, u.plus_pi()))
        if not memo[key][2]:
            bad(f"{what}: Gamma_d(x + pi) != Gamma_d(x) + pi at x = {samples[i]}")
            break
    for p in gd.steps():
        if not same(gd(p.fixed), p.fixed):
            bad(f"{what}: the step value {p.fixed} is not a fixed point of Gamma_d")


def check_path_rule(samples, partner, Eg, Ep, in_F, ivs, ends_a, ends_b, stats, bad):
    """Off F the part turns from x towards Gamma(x) (the shorter way) and
    stops at the first point of the closure of F on its way, with an arc of
    F just beyond it; or at Gamma(x) if it meets no F."""
    for i, x in enumerate(samples):
        if in_F[i]:
            continue
        b, y = Eg.vals[i], Ep.vals[i]
        if same(b, x):
            if not same(y, x):
                bad(f"path: Gamma({x}) = x but Gamma_d(x) = {y}")
            continue
        xpi = samples[partner[i]]       # x + pi
        if same(b, xpi):
            continue      # no shorter way (never happens for a grasp function)
        up = ccw(x, b, xpi)
        if same(y, x):      # wedged at once: x is an end of F with F just beyond, towards b
            if (up and x in ends_a) or (not up and x in ends_b):
                continue
            if x in ends_a:  # left-closed pieces: the ramp [a, b) of an F arc holds a whatever the direction
                stats.path_left_closed += 1
                continue
            bad(f"path: Gamma_d({x}) = x, but F does not lie just beyond x towards Gamma(x) = {b}")
            continue
        on_way = same(y, b) or (_inside_open(x, y, b) if up else _inside_open(b, y, x))
        if not on_way:
            bad(f"path: Gamma_d({x}) = {y} is not on the way from x to Gamma(x) = {b}")
            continue
        lo, hi = (x, y) if up else (y, x)
        if any(_open_arcs_meet(lo, hi, fa, fb) for fa, fb in ivs):
            bad(f"path: the way from {x} to Gamma_d(x) = {y} crosses F")
            continue
        if not same(y, b) and not ((up and y in ends_a) or (not up and y in ends_b)):
            bad(f"path: Gamma_d({x}) = {y} is neither Gamma(x) = {b} nor an end of F with F just beyond")


def _float_near(keys, r, eps=EPS_NEAR):
    i = bisect.bisect_left(keys, r - eps)
    if i < len(keys) and keys[i] <= r + eps:
        return True
    return (r < eps and keys and keys[-1] > 2 * math.pi - eps) or (r > 2 * math.pi - eps and keys and keys[0] < eps)


def _random_direction(rng):
    x = y = 0
    while x == 0 and y == 0:
        x, y = rng.randint(-1000, 1000), rng.randint(-1000, 1000)
    return Orientation(x, y)


def make_samples(g, gp, gl, F, rng, n_random=N_RATIONAL_SAMPLES):
    """Random rational directions; every piece start and fixed point of Gamma
    and of both Gamma_d; every endpoint of F; a rational point inside each arc
    of F and beside each endpoint and piece start; all of these plus pi.
    Returned sorted, one object each; sample i + n/2 is sample i plus pi."""
    ends = [a for a, _ in F.intervals] + [b for _, b in F.intervals]
    exact = ends + [x for p in g.pieces for x in (p.start, p.fixed) if x is not None]
    # the pieces of Gamma_d start at endpoints of F or of Gamma's pieces; take
    # the ones that are not float-close to those (comparing equal algebraic
    # numbers exactly is slow, and a rational sample sits beside each anyway)
    known = sorted(x.radians() for x in exact)
    for f in (gp, gl):
        for p in f.pieces:
            for x in (p.start, p.fixed):
                if x is not None and not _float_near(known, x.radians()):
                    exact.append(x)
    rational = [_random_direction(rng) for _ in range(n_random)]
    rational += [rational_inside(a, b) for a, b in F.intervals]
    for x in ends + [p.start for p in g.pieces]:
        rational += rationals_beside(x)
    half = unique_sorted([x if x.half() == 0 else x.plus_pi() for x in exact + rational])   # in [0, pi)
    return half + [x.plus_pi() for x in half]


def check_case(spec, hull, g, events, mu, rng, stats, fail, F=None, maps=None):
    """All checks for one (part, mu); returns True when every must-hold check
    passed.  F and maps = (path, literal) may be given to feed the checker
    deliberately wrong answers; by default they are the library's."""
    F = frictional_orientations(hull, mu, events) if F is None else F
    gp, gl = (deterministic_map(g, F, "path"), deterministic_map(g, F, "literal")) if maps is None else maps
    stats.cases += 1
    ok = {"lemma": True, "open": True, "path": True, "literal": True}

    def bad_in(key):
        def bad(msg):
            ok[key] = False
            fail(msg)
        return bad

    check_lemma1(events, F, stats, bad_in("lemma"))
    ivs = list(F.intervals)
    ends = [a for a, _ in ivs] + [b for _, b in ivs]
    ends_a, ends_b, ends_all = OSet(a for a, _ in ivs), OSet(b for _, b in ivs), OSet(ends)
    # --- F is open: no endpoint is frictional --------------------------------
    # (the endpoints in [pi, 2 pi) are those in [0, pi) plus pi, whose contact
    # configurations are the same with the jaws swapped: F is pi-symmetric)
    bad = bad_in("open")
    for x in ends:
        stats.endpoints += 1
        if F.contains(x):
            bad(f"the endpoint {x} of F is in F (F is not open)")
            continue
        if x.half() == 1:
            continue
        es = events_at(events, x)
        ratios = [slope_ratio(e, x) for e in es]
        if all(r < mu for r in ratios):
            bad(f"the endpoint {x} of F is frictional: |d'|/d < mu at every contact there")
        if len(es) == 1 and not ratios[0] == mu:
            bad_in("lemma")(f"the endpoint {x} of F inside one contact event does not solve (5)/(6): "
                            f"|d'|/d = {ratios[0]} != mu")
        if len(es) == 1:
            stats.endpoint_roots += 1
    # --- samples ---------------------------------------------------------------
    # one object per value (F's own endpoints first): later tests start with identity
    canon = Canon(ends)
    samples = [canon(x) for x in make_samples(g, gp, gl, F, rng)]
    stats.samples += len(samples)
    h = len(samples) // 2
    partner = [(i + h) % len(samples) for i in range(len(samples))]     # samples[partner[i]] = samples[i] + pi
    in_F = [F.contains(x) for x in samples]
    is_end = [x in ends_all for x in samples]
    # --- F == {|d'|/d < mu} at the samples in [0, pi) (endpoints done above) ----
    for i, x in enumerate(samples[:h]):
        if is_end[i]:
            continue
        stats.fsamples += 1
        want = frictional_exact(events, x, mu)
        if in_F[i] != want:
            bad(f"F.contains({x}) is {in_F[i]} but '|d'|/d < mu at every contact' is {want}")
    Eg, Ep, El = (Evaluated(f, samples, canon) for f in (g, gp, gl))
    # --- path reading: must hold ------------------------------------------------
    bad = bad_in("path")
    check_common(gp, Ep, samples, in_F, partner, bad, "path")
    for p in gp.steps():
        if not _in_closure_of_step(p):
            bad(f"path: the step [{p.start}, {p.end}) has its value {p.fixed} outside its closure")
    desc = cyclic_descents(Ep.vals)
    if len(desc) != 1:
        i, j = step_back(Ep.vals, desc)
        bad(f"path: not monotone ({len(desc)} cyclic descents; e.g. Gamma_d({samples[i]}) = {Ep.vals[i]}, "
            f"Gamma_d({samples[j]}) = {Ep.vals[j]})")
    for i, x in enumerate(samples):
        if not same(Ep.twice(i), Ep.vals[i]):
            bad(f"path: not idempotent at {x}: Gamma_d(Gamma_d(x)) = {Ep.twice(i)} != {Ep.vals[i]}")
        if not in_F[i] and not same(Ep.vals[i], Eg.vals[i]):
            stats.path_differs_gamma += 1
    check_path_rule(samples, partner, Eg, Ep, in_F, ivs, ends_a, ends_b, stats, bad)
    # --- literal reading: must hold -----------------------------------------------
    bad = bad_in("literal")
    check_common(gl, El, samples, in_F, partner, bad, "literal")
    for i, x in enumerate(samples):
        if not in_F[i] and not is_end[i] and not same(El.vals[i], Eg.vals[i]):
            bad(f"literal: Gamma_d({x}) = {El.vals[i]} but Gamma(x) = {Eg.vals[i]} off the closure of F")
    # --- literal reading: reported only --------------------------------------------
    ex = stats.examples
    desc = cyclic_descents(El.vals)
    stats.lit_monotone += len(desc) == 1
    if len(desc) != 1 and "monotone" not in ex:
        i, j = step_back(El.vals, desc)
        ex["monotone"] = (spec.name, mu, samples[i], El.vals[i], samples[j], El.vals[j])
    idem_fail = [samples[i] for i in range(len(samples)) if not same(El.twice(i), El.vals[i])]
    stats.lit_idem += len(samples) - len(idem_fail)
    stats.lit_idem_fail_cases += bool(idem_fail)
    if idem_fail and "idempotent" not in ex:
        ex["idempotent"] = (spec.name, mu, idem_fail[0])
    bad_steps = [p for p in gl.steps() if not _in_closure_of_step(p)]
    stats.lit_bad_steps += len(bad_steps)
    stats.lit_bad_step_cases += bool(bad_steps)
    if bad_steps and "step" not in ex:
        ex["step"] = (spec.name, mu, bad_steps[0])
    for i, x in enumerate(samples):
        if is_end[i] and not same(El.vals[i], Eg.vals[i]):
            stats.lit_boundary_diff += 1
            if "boundary" not in ex:
                ex["boundary"] = (spec.name, mu, x, El.vals[i], Eg.vals[i])
    stats.lemma_ok += ok["lemma"]
    stats.open_ok += ok["open"]
    stats.path_ok += ok["path"]
    stats.lit_ok += ok["literal"]
    return all(ok.values())


# --------------------------------------------------------------------- main

def run(seed, n_polygons=12, n_curved=8, n_mus=3, out=print):
    """All checks for one seed; returns the list of failures."""
    rng = random.Random(seed)                  # draws the parts and mu
    srng = random.Random(f"friction-samples-{seed}")
    fails = []
    st = Stats()
    t = time.perf_counter()
    kinds = {}
    parts = [("polygon", k) for k in range(n_polygons)] + [("curved", k) for k in range(n_curved)]
    for fam, k in parts:
        if fam == "polygon":
            spec, hull = random_polygon(rng)
            kind = "polygon"
        else:
            spec, kind = random_conic_part(rng, k)
            hull = None
        kinds[kind] = kinds.get(kind, 0) + 1
        mus = random_mus(rng, n_mus)
        label = f"seed {seed} {fam} {k} [{spec.name if fam == 'curved' else spec.points}]"
        try:
            hull = convex_hull(spec) if hull is None else hull
            g = grasp_function(hull)
            events = contact_events(hull)
        except Exception as e:  # a library exception is a failure, reported
            fails.append(f"{label}: {type(e).__name__}: {e}")
            continue
        for mu in mus:
            def fail(msg, _l=label, _m=mu):
                fails.append(f"{_l} mu={_m}: {msg}")
            try:
                check_case(spec, hull, g, events, mu, srng, st, fail)
            except Exception as e:
                fail(f"{type(e).__name__}: {e}")
    dt = time.perf_counter() - t
    tag = f"[seed {seed}, {dt:.1f} s]"
    n = st.cases
    kind_str = ", ".join(f"{v} {k}" for k, v in kinds.items())
    kap = ",".join(map(str, sorted(st.kappas))) or "-"
    bnd = ",".join(str(lemma1_bound(k)) for k in sorted(st.kappas)) or "-"
    out(f"Lemma 1: {st.lemma_ok}/{n} (part, mu) cases give F as a finite union of disjoint open arcs "
        f"({kind_str}; {n_mus} mu each; {st.arcs} arcs, {st.full} times all of S^1; pi-symmetric; "
        f"{st.endpoint_roots} endpoints inside a contact event, each with |d'|/d = mu exactly) {tag}")
    out(f"Lemma 1 root bound: {st.systems_ok}/{st.arc_events} arc events solve both systems within "
        f"2k^2+k-1 roots (kappa {kap}: bound {bnd}; most roots found {st.max_minus} for bD-ad, "
        f"{st.max_plus} for bD+ad) {tag}")
    out(f"F open: {st.open_ok}/{n} cases ({st.endpoints} endpoints, none frictional; F == {{|d'|/d < mu}} "
        f"at {st.fsamples} samples) {tag}")
    out(f"Theorem 1 (path): {st.path_ok}/{n} Gamma_d are step-ramp functions (valid, maximal, values in step "
        f"closures, monotone, idempotent, pi-periodic, identity on F, path rule; {st.samples} samples, "
        f"{st.path_differs_gamma} off F where Gamma_d != Gamma, {st.path_left_closed} left ends of F arcs held by "
        f"their left-closed ramp) {tag}")
    out(f"Theorem 1 (literal): {st.lit_ok}/{n} Gamma_d are valid piecewise maps (maximal, pi-periodic, identity "
        f"on F, equal to Gamma off the closure of F) {tag}")
    out(f"literal reading, reported only: monotone in {st.lit_monotone}/{n} cases; idempotent at "
        f"{st.lit_idem}/{st.samples} samples ({st.lit_idem_fail_cases} cases with a failure); "
        f"{st.lit_bad_steps} steps in {st.lit_bad_step_cases}/{n} cases valued outside their closure; "
        f"Gamma_d != Gamma at {st.lit_boundary_diff}/{st.endpoints} endpoints of F {tag}")
    ex = st.examples
    if "monotone" in ex:
        name, mu, x1, v1, x2, v2 = ex["monotone"]
        out(f"  e.g. literal not monotone: [{name}] mu={mu}: x1 = {x1} < x2 = {x2} "
            f"({x1.degrees():.4f} < {x2.degrees():.4f} deg) but Gamma_d(x1) = {v1} ({v1.degrees():.4f} deg) "
            f"> Gamma_d(x2) = {v2} ({v2.degrees():.4f} deg)")
    if "idempotent" in ex:
        name, mu, x = ex["idempotent"]
        out(f"  e.g. literal not idempotent: [{name}] mu={mu} at {x}")
    if "step" in ex:
        name, mu, p = ex["step"]
        out(f"  e.g. literal step outside its closure: [{name}] mu={mu}: [{p.start}, {p.end}) -> {p.fixed} "
            f"([{p.start.degrees():.4f}, {p.start.degrees() + p.measure_degrees():.4f}) -> "
            f"{p.fixed.degrees():.4f} deg)")
    if "boundary" in ex:
        name, mu, x, v, w = ex["boundary"]
        out(f"  e.g. literal at an endpoint of F: [{name}] mu={mu}: Gamma_d({x}) = {v} but Gamma = {w} "
            f"({x.degrees():.4f} deg)")
    return fails


def run_seed(job):
    """One seed's checks with its report lines collected (for --workers):
    ``job`` = (seed, polygons, curved, mus); returns (lines, failures)."""
    seed, n_polygons, n_curved, n_mus = job
    lines = []
    fails = run(seed, n_polygons, n_curved, n_mus, out=lines.append)
    return lines, fails


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("seeds", nargs="*", type=int, default=[0], help="random seeds (default: 0)")
    ap.add_argument("--polygons", type=int, default=12, help="polygons per seed (default 12)")
    ap.add_argument("--curved", type=int, default=8, help="curved parts per seed (default 8)")
    ap.add_argument("--mus", type=int, default=3, help="random rational mu per part (default 3)")
    ap.add_argument("--workers", type=int, default=None,
                    help="run the seeds on a local Dask cluster of N workers (exactgrasp.sweep; the sweep "
                         "extra); the same report, printed in seed order")
    args = ap.parse_args(argv)
    fails = []
    if args.workers:
        from exactgrasp.sweep.runner import map_on_cluster
        from exactgrasp.sweep.tasks import Status
        jobs = [(seed, args.polygons, args.curved, args.mus) for seed in args.seeds]
        done = {}
        for i, status, value in map_on_cluster(run_seed, jobs, workers=args.workers):
            if status == Status.OK.value:
                done[i] = value
            else:
                fails.append(f"seed {args.seeds[i]}: the cluster task ended with {status}: {value}")
        for i in sorted(done):
            lines, f = done[i]
            for line in lines:
                print(line)
            fails += f
        return report(fails)
    for seed in args.seeds:
        fails += run(seed, args.polygons, args.curved, args.mus)
    return report(fails)


if __name__ == "__main__":
    sys.exit(main())
