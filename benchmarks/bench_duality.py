#!/usr/bin/env python3
"""Benchmark: the friction/curvature dual (Theorem 2, section 3.1) plus its
built-in verification, in CPU seconds.

Usage::

    python benchmarks/bench_duality.py [N ...] [--quick] [--plot FILE.png] [--only abcdef] [--budget S]

Positional N: the n of family (a) (default 10 30 100 300 1000).  ``--quick``
runs small sizes of every family (under a minute alone); ``--plot`` writes a
two-panel PNG (CPU time vs pieces, log-log with a slope-1 guide; max bits vs
pieces).

Families
--------
(a) Gamma_d of random n-gons near a 3 x 2 ellipse (vertices with
    denominator 4096) at mu = 1/10 (the headline family).  At mu = 1/10 these
    have few pieces (12-24, whatever n); one more row runs the largest at
    mu = 1/2, where F is everything (Gamma_d the identity, no dual to
    build): such rows say so.
(b) near-regular random n-gons (vertex k at angle 2 pi (k + 0.3 r)/n, radius
    1 + 0.05 r', coordinates with denominator 2^20) at mu = 1/1000 and
    mu = 0 (Gamma_d = the zero-friction grasp function).  The radius noise
    dominates for large n and leaves only a few dozen stable orientations, so
(b') repeats (b) with radius 1 + (0.05/n) r': about 3 n pieces.  A size is
    skipped when the previous one of its series took over 30 s CPU.
(c) synthetic pi-periodic step-ramp functions with N pieces per half turn:
    random kinds (interior step / decreasing step + ramp / ramp + increasing
    step), breakpoints and fixed points rational directions with components
    of about 2^24 (1e-7 rad resolution), validated by
    :func:`exactgrasp.duality.validate`.
(d) curved parts: ellipses 3 x 2 and 5 x 2 and a stadium at mu 1/10, 1/4.
(e) arc-chain against projection-chain (forced) on inputs of at most 10
    pieces (the projection-chain is slow on more).
(f) algebraic breakpoints (docs/duality.md): synthetic step-ramp functions with 3
    pieces per half turn whose every direction has slope q 2^(1/k), k = 2,
    4, 6, 10 (time against breakpoint degree; ``--quick``: 2 and 4); a closed
    part of six cubic Bezier arcs at mu = 1/4 (breakpoints of degree 5); a
    hexagon with coordinates in sqrt 2, 3, 5, 7 at mu = 1/10 (degree 4, in
    several fields).  Each dual runs in a child under ``--budget`` CPU
    seconds (default 120); "total s" then includes the child's CPU time, and
    a row over the budget says so.

Timing: ``time.process_time`` (CPU; the machine is shared, wall clock is
not a measure).  Gamma_d is timed on its own; ``dual()`` is timed as a
whole, and its split (checks / construction / verification -- the dual's
part file read back and its zero-friction grasp function computed by the
general machinery) is taken from ``DualResult.timings`` with the module's
clock switched to ``process_time`` for the call, so every column is CPU
time.  "pieces" counts the pieces of the canonical step-ramp function over
the full turn.  Sizes are ``DualResult.sizes`` (largest algebraic degree of
a coordinate; bits of a rational or of a minimal polynomial's coefficients);
"t_w bits" is the largest bit size of the arc-chain's rational support
distances at the breakpoints (``DualResult.chain.distances``).
Progress goes to stderr, the tables to stdout.
"""
from __future__ import annotations

import argparse
import importlib
import math
import random
import sys
import time
from contextlib import contextmanager
from fractions import Fraction as Q

from exactgrasp.duality import StepRampInputError, dual, gamma_d_of, validate
from exactgrasp.mechanics.steps import Piece, StepRampFunction
from exactgrasp.numbers import Orientation
from exactgrasp.numbers.orientation import ZERO, ccw_between
from exactgrasp.parts.loader import part_from_dict

_DUALMOD = importlib.import_module("exactgrasp.duality.dual")


# ------------------------------------------------------------------ inputs

def random_ngon(n, seed):
    """n points near a 3 x 2 ellipse, rational (denominator 4096)."""
    rnd = random.Random(seed)
    angs = sorted(rnd.random() * 2 * math.pi for _ in range(n))
    pts = [[str(Q(round(3 * math.cos(t) * 4096), 4096)), str(Q(round(2 * math.sin(t) * 4096), 4096))] for t in angs]
    return part_from_dict({"name": f"{n}-gon", "polygon": pts})


def near_regular_ngon(n, seed, jitter=0.05):
    """Vertex k at angle 2 pi (k + 0.3 r)/n and radius 1 + jitter r' (r, r'
    uniform in [0, 1)), coordinates rational with denominator 2^20."""
    rnd = random.Random(seed)
    d = 2 ** 20
    pts = []
    for k in range(n):
        t = 2 * math.pi * (k + 0.3 * rnd.random()) / n
        rad = 1 + jitter * rnd.random()
        pts.append([str(Q(round(rad * math.cos(t) * d), d)), str(Q(round(rad * math.sin(t) * d), d))])
    return part_from_dict({"name": f"near-regular {n}-gon", "polygon": pts})


def _direction(deg, den=2 ** 24):
    t = math.radians(deg)
    return Orientation(round(math.cos(t) * den), round(math.sin(t) * den))


def random_stepramp(npieces, seed):
    """A valid, feasible pi-periodic step-ramp function with exactly
    ``npieces`` pieces per half turn (``2 npieces`` over the full turn,
    canonical): random kinds, interior steps with a random interior fixed
    point, decreasing steps followed by a ramp, increasing steps preceded by
    one; no two ramps adjacent (they would merge)."""
    rnd = random.Random(seed)
    while True:
        cuts = sorted({round(rnd.uniform(0, 180), 6) for _ in range(npieces - 1)} - {0.0, 180.0})
        if len(cuts) == npieces - 1:
            break
    bounds = [ZERO] + [_direction(c) for c in cuts]
    if len(set(bounds)) != len(bounds):  # pragma: no cover - 1e-7 rad apart at least in practice
        raise RuntimeError("coinciding breakpoints")
    bounds.append(ZERO.plus_pi())
    degs = [0.0] + cuts + [180.0]
    # kinds: a list of groups covering the npieces intervals
    groups, i, prev_ramp_end = [], 0, False
    while i < npieces:
        left = npieces - i
        opts = ["int"]
        if left >= 2:
            opts.append("dec")          # step then ramp: ends with a ramp
            if not prev_ramp_end:
                opts.append("inc")      # ramp then step: must not follow a ramp
        k = rnd.choice(opts)
        groups.append(k)
        prev_ramp_end = k == "dec"
        i += 1 if k == "int" else 2
    # the half turn's end meets its start (turned by pi): no ramp-ramp there
    if groups[-1] == "dec" and groups[0] == "inc":
        groups[0] = "int"
        groups.insert(1, "int")
    if "int" not in groups:
        groups[-1:] = ["int"] * (2 if groups[-1] != "int" else 1)
    half, i = [], 0
    for k in groups:
        if k == "int":
            lo, hi = bounds[i], bounds[i + 1]
            while True:
                f = _direction(rnd.uniform(degs[i], degs[i + 1]))
                if ccw_between(lo, f, hi) and f != lo and f != hi:
                    break
            half.append(("step", lo, hi, f))
            i += 1
        elif k == "dec":
            a, m, b = bounds[i], bounds[i + 1], bounds[i + 2]
            half += [("step", a, m, m), ("ramp", m, b, None)]
            i += 2
        else:
            a, m, b = bounds[i], bounds[i + 1], bounds[i + 2]
            half += [("ramp", a, m, None), ("step", m, b, m)]
            i += 2
    pieces = [Piece(k, a, b, f) for k, a, b, f in half]
    pieces += [Piece(k, a.plus_pi(), b.plus_pi(), None if f is None else f.plus_pi()) for k, a, b, f in half]
    g = validate(StepRampFunction(pieces))
    if len(g.pieces) != 2 * len(half):  # pragma: no cover - the generator avoids merges
        raise RuntimeError(f"canonical form merged pieces: {len(g.pieces)} != {2 * len(half)}")
    return g


def algebraic_stepramp(npieces, k, seed):
    """:func:`random_stepramp` with every direction but 0 and 90 degrees
    moved to the slope ``q 2^(1/k)`` (q rational, within 1e-12 of the
    original slope), so that every breakpoint and fixed point has algebraic
    degree exactly k (x^k - 2 is irreducible); one field per input (its
    coordinates' fields then combine by resultants only inside it)."""
    from exactgrasp.numbers import Real
    g = random_stepramp(npieces, seed)
    n = len(g.pieces) // 2
    c = Real.root([-2] + [0] * (k - 1) + [1], 1, 2)
    c_f = 2 ** (1 / k)
    cache = {}

    def move(o):
        if o.x == 0 or o.y == 0:
            return o
        key = (o.x, o.y)
        if key not in cache:
            sx = 1 if o.x > 0 else -1
            q = Q(o.y / o.x / c_f).limit_denominator(10 ** 12)
            cache[key] = Orientation(sx, sx * (c * q))
        return cache[key]
    half = [(p.kind, move(p.start), move(p.end), None if p.fixed is None else move(p.fixed)) for p in g.pieces[:n]]
    ps = [Piece(kd, a, b, f) for kd, a, b, f in half]
    ps += [Piece(kd, a.plus_pi(), b.plus_pi(), None if f is None else f.plus_pi()) for kd, a, b, f in half]
    return validate(StepRampFunction(ps))


def six_arc_cubic_part():
    """A closed curve of six cubic Bezier arcs around a 3 x 2 ellipse
    (control points rational, jittered: no symmetry)."""
    rnd = random.Random(6)
    knots = []
    for i in range(6):
        t = 2 * math.pi * (i + 0.2 * rnd.random()) / 6
        knots.append((Q(round(3 * math.cos(t) * 8), 8), Q(round(2 * math.sin(t) * 8), 8)))
    curves = []
    for i in range(6):
        (x0, y0), (x3, y3) = knots[i], knots[(i + 1) % 6]
        # control points pushed outwards by a third of the chord's normal
        dx, dy = x3 - x0, y3 - y0
        nx, ny = dy / 4, -dx / 4
        x1, y1 = x0 + dx / 3 + nx, y0 + dy / 3 + ny
        x2, y2 = x0 + 2 * dx / 3 + nx, y0 + 2 * dy / 3 + ny
        X = f"({x0})*(1-t)**3 + 3*({x1})*t*(1-t)**2 + 3*({x2})*t**2*(1-t) + ({x3})*t**3"
        Y = f"({y0})*(1-t)**3 + 3*({y1})*t*(1-t)**2 + 3*({y2})*t**2*(1-t) + ({y3})*t**3"
        curves.append({"x": X, "y": Y, "t": [0, 1]})
    return {"name": "six cubic arcs", "curves": curves}


#: a hexagon whose coordinates use four different square roots
SQRT_HEXAGON = {"name": "sqrt hexagon", "points": [["sqrt(2)", 0], [1, "sqrt(3)"], ["-1", "sqrt(3)"], ["-sqrt(5)", 0],
                                                    [-1, "-sqrt(7)"], [1, "-sqrt(3)"]]}


def _steps_input(half_deg):
    """A step-ramp function from half-turn pieces given in degrees."""
    cache = {}

    def O(d):
        if d not in cache:
            cache[d] = ZERO if d == 0 else _direction(d, 2 ** 20)
        return cache[d]

    half = [(k, O(a), O(b) if b < 180 else ZERO.plus_pi(), None if f is None else O(f)) for k, a, b, f in half_deg]
    ps = [Piece(k, a, b, f) for k, a, b, f in half]
    ps += [Piece(k, a.plus_pi(), b.plus_pi(), None if f is None else f.plus_pi()) for k, a, b, f in half]
    return validate(StepRampFunction(ps))


# ------------------------------------------------------------------ timing

@contextmanager
def _cpu_clock():
    """dual() splits its time with ``time.perf_counter``; for the call, its
    module sees a ``time`` whose perf_counter is the CPU clock."""
    saved = _DUALMOD.time

    class _T:
        perf_counter = staticmethod(time.process_time)
        process_time = staticmethod(time.process_time)

    _DUALMOD.time = _T
    try:
        yield
    finally:
        _DUALMOD.time = saved


class Row:
    def __init__(self, family, n, label, mu):
        self.family, self.n, self.label, self.mu = family, n, label, mu
        self.pieces = 0
        self.construction = "-"
        self.t_gamma = self.t_construct = self.t_verify = self.t_checks = self.t_total = 0.0
        self.verified = None
        self.sizes = {}
        self.t_bits = None  # arc-chain: the largest bit size of its rational support distances t_w
        self.note = ""

    def cells(self):
        s = self.sizes
        return [self.family, self.label, "-" if self.n is None else str(self.n), "-" if self.mu is None else str(self.mu), str(self.pieces),
                self.construction, f"{self.t_gamma:.2f}", f"{self.t_construct:.2f}", f"{self.t_verify:.2f}",
                f"{self.t_total:.2f}", "-" if self.verified is None else str(self.verified),
                str(s.get("points", "-")), str(s.get("arcs", "-")), str(s.get("max_degree", "-")),
                str(s.get("max_bits", "-")), str(s.get("mean_bits", "-")),
                "-" if self.t_bits is None else str(self.t_bits), self.note]


HEAD = ["family", "input", "n", "mu", "pieces", "construction", "Gamma_d s", "construct s", "verify s", "total s",
        "verified", "points", "arcs", "max deg", "max bits", "mean bits", "t_w bits", "note"]


def run_case(family, n, label, mu, make, construction=None, budget=None):
    """make() -> the step-ramp function (timed as Gamma_d); then dual()."""
    row = Row(family, n, label, mu)
    print(f"[{family}] {label} mu={mu} ...", file=sys.stderr, flush=True)
    c0 = time.process_time()
    g = make()
    row.t_gamma = time.process_time() - c0
    if len(g.pieces) == 1 and g.pieces[0].kind == "ramp":
        row.pieces = 1
        row.note = "identity (F is everything): nothing to build"
        row.t_total = row.t_gamma
        return row
    row.pieces = len(g.pieces)
    c1 = time.process_time()
    try:
        with _cpu_clock():
            r = dual(g, construction=construction) if budget is None else dual(g, construction=construction,
                                                                                 verify_budget_s=budget)
    except StepRampInputError as e:
        row.t_total = row.t_gamma + time.process_time() - c1
        row.note = f"refused: {e}"
        return row
    t_dual = time.process_time() - c1
    row.pieces = len(r.gamma.pieces)
    tm = r.timings
    if "child_s" in tm or ("cpu_s" in tm and t_dual < tm["cpu_s"]):
        # built and verified in a forked child (irrational breakpoints): its own CPU clock
        t_dual += tm.get("cpu_s", 0.0)
    row.t_checks, row.t_construct, row.t_verify = tm.get("checks_s", 0.0), tm.get("construct_s", 0.0), tm.get(
        "verify_s", 0.0)
    row.t_total = row.t_gamma + t_dual
    row.construction = r.construction or "-"
    row.verified = r.verified
    row.sizes = r.sizes
    dist = getattr(r.chain, "distances", None)
    if r.construction == "arc-chain" and dist:
        row.t_bits = max(max(abs(Q(t).numerator).bit_length(), Q(t).denominator.bit_length()) for t in dist)
    if not r.feasible:
        row.note = f"no dual: {r.reason}"
    elif not r.verified:
        row.note = r.reason or "not verified"
    elif not r.closes:
        row.note = "paper's chain does not close"
    return row


# ------------------------------------------------------------------ output

def print_table(rows, title):
    print(f"\n### {title}\n")
    cells = [HEAD] + [r.cells() for r in rows]
    w = [max(len(c[i]) for c in cells[:]) if i < len(HEAD) - 1 else 0 for i in range(len(HEAD))]
    print("| " + " | ".join(h.ljust(w[i]) for i, h in enumerate(HEAD)) + " |")
    print("|" + "|".join("-" * (x + 2) if x else "---" for x in w) + "|")
    for c in cells[1:]:
        print("| " + " | ".join(x.ljust(w[i]) for i, x in enumerate(c)) + " |", flush=True)


def _slope(xs, ys):
    """Least-squares slope of log y against log x (None with < 2 points)."""
    pts = [(math.log(x), math.log(y)) for x, y in zip(xs, ys) if x > 0 and y > 0]
    if len(pts) < 2 or len({p[0] for p in pts}) < 2:
        return None
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    return sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx


def growth_summary(rows):
    tenth_q = Q(1, 10)
    print("\n### Growth\n")
    built = [r for r in rows if r.verified and r.family != "e"]
    groups = {}
    for r in built:
        key = r.mu if r.family in ("a", "b", "b'") else r.construction if r.family == "d" else None
        groups.setdefault((r.family, key), []).append(r)
    print("| family | mu / construction | rows | pieces | ms CPU per piece (dual, min-max) | log-log slope total CPU vs pieces "
          "| max bits (min-max) | slope max bits vs pieces | t_w bits (min-max) | max degree |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for (fam, mu), rs in sorted(groups.items(), key=lambda kv: (kv[0][0], str(kv[0][1]))):
        rs = sorted(rs, key=lambda r: r.pieces)
        per = [1000 * (r.t_total - r.t_gamma) / r.pieces for r in rs]
        # a slope needs a range of sizes (the curved parts have 4 or 8 pieces: none)
        st = sb = None
        if len({r.pieces for r in rs}) >= 3:
            st = _slope([r.pieces for r in rs], [r.t_total for r in rs])
            sb = _slope([r.pieces for r in rs], [r.sizes["max_bits"] for r in rs])
        bits = [r.sizes["max_bits"] for r in rs]
        tws = [r.t_bits for r in rs if r.t_bits is not None]
        tb = f"{min(tws)}-{max(tws)}" if tws else "-"
        print(f"| {fam} | {'-' if mu is None else mu} | {len(rs)} | {rs[0].pieces}-{rs[-1].pieces} | "
              f"{min(per):.1f}-{max(per):.1f} | {'-' if st is None else f'{st:.2f}'} | {min(bits)}-{max(bits)} | "
              f"{'-' if sb is None else f'{sb:.2f}'} | {tb} | {max(r.sizes['max_degree'] for r in rs)} |")
    # the polygon-derived and synthetic inputs (rational directions); the curved parts
    # (4 or 8 pieces, algebraic breakpoints) would only blur the slopes
    arc = [r for r in built if r.construction == "arc-chain" and r.family not in ("d", "f")]
    if arc:
        allb = sorted(arc, key=lambda r: r.pieces)
        st = sb = None
        if len({r.pieces for r in allb}) >= 3:
            st = _slope([r.pieces for r in allb], [r.t_total - r.t_gamma for r in allb])
            sb = _slope([r.pieces for r in allb], [r.sizes["max_bits"] for r in allb])
        fmt = lambda v: "-" if v is None else f"{v:.2f}"  # noqa: E731
        print(f"\nAll verified arc-chain rows of families a-c ({len(allb)} rows, {allb[0].pieces}-{allb[-1].pieces} "
              f"pieces, rational directions): dual CPU ~ pieces^{fmt(st)}, max bits ~ pieces^{fmt(sb)} (max bits "
              f"{min(r.sizes['max_bits'] for r in allb)}-{max(r.sizes['max_bits'] for r in allb)}, t_w bits "
              f"{min(r.t_bits for r in allb)}-{max(r.t_bits for r in allb)}); max degree "
              f"{max(r.sizes['max_degree'] for r in allb)}.")
    for r in rows:
        if r.family == "a" and r.n in (100, 1000) and r.mu == tenth_q:
            aim = 5 if r.n == 100 else 60
            ok = "meets" if r.t_total < aim else "MISSES"
            print(f"Aim: {r.n}-gon (family a, mu {r.mu}) in {r.t_total:.2f} s CPU (Gamma_d + dual + verification) "
                  f"-- {ok} the {aim} s aim ({r.pieces} pieces{'; ' + r.note if r.note else ''}).")
    pairs = {}
    for r in rows:
        if r.family == "e":
            pairs.setdefault(r.label, {})[r.construction] = r
    if pairs:
        print("\nArc-chain vs projection-chain (family e): CPU of dual() (construct + verify), max bits")
        for lab, d in pairs.items():
            a, p = d.get("arc-chain"), d.get("projection-chain")
            if a and p:
                ta, tp = a.t_total - a.t_gamma, p.t_total - p.t_gamma
                print(f"  {lab}: arc-chain {ta:.2f} s, {a.sizes.get('max_bits')} bits, degree "
                      f"{a.sizes.get('max_degree')}; projection-chain {tp:.2f} s, {p.sizes.get('max_bits')} bits, "
                      f"degree {p.sizes.get('max_degree')}; projection / arc-chain CPU {tp / ta if ta else float('inf'):.1f}x")


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    built = [r for r in rows if r.verified]
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 5))
    styles = {"a": ("o", "random n-gons, mu 1/10"), "b": ("s", "near-regular n-gons"),
              "b'": ("v", "near-regular n-gons, jitter 0.05/n"),
              "c": ("^", "synthetic step-ramp"), "d": ("D", "curved parts"), "e": ("x", "arc vs projection")}
    for fam, (mk, lab) in styles.items():
        if fam == "e":
            for cons, col in (("arc-chain", "C4"), ("projection-chain", "C5")):
                rs = [r for r in built if r.family == "e" and r.construction == cons]
                if rs:
                    a1.loglog([r.pieces for r in rs], [r.t_total for r in rs], mk, color=col, label=f"(e) {cons}")
            continue
        for cons in ("arc-chain", "paper"):
            rs = sorted((r for r in built if r.family == fam and r.construction == cons), key=lambda r: r.pieces)
            if not rs:
                continue
            lb = f"({fam}) {lab}" + (", paper's chain" if cons == "paper" else "")
            face = "none" if cons == "paper" else None
            kw = {"markerfacecolor": face} if face else {}
            a1.loglog([r.pieces for r in rs], [max(r.t_total, 1e-3) for r in rs], mk, label=lb, **kw)
            a2.semilogx([r.pieces for r in rs], [r.sizes["max_bits"] for r in rs], mk, label=lb, **kw)
    xs = [r.pieces for r in built]
    if xs:
        lo, hi = min(xs), max(xs)
        ref = max((r for r in built if r.family != "e"), key=lambda r: r.pieces, default=None)
        if ref is not None and ref.t_total > 0:
            k = ref.t_total / ref.pieces
            a1.loglog([lo, hi], [k * lo, k * hi], "k--", lw=1, label="slope 1 (through the largest row)")
    a1.set_xlabel("pieces of the step-ramp function (full turn)")
    a1.set_ylabel("CPU s (Gamma_d + dual + verification)")
    a1.set_title("time vs pieces")
    a1.legend(fontsize=7)
    a2.set_xlabel("pieces of the step-ramp function (full turn)")
    a2.set_ylabel("max bits of a coordinate")
    a2.set_title("coordinate size vs pieces (open markers: the paper's chain)")
    a2.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    print(f"\nwrote {path}", file=sys.stderr)


# ------------------------------------------------------------------ main

def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog="Families: (a) random n-gons at mu 1/10; (b) near-regular n-gons at mu "
                                        "1/1000 and 0; (c) synthetic step-ramp functions; (d) curved parts; "
                                        "(e) arc-chain vs projection-chain; (f) algebraic breakpoints: time against "
                                        "degree, a 6-arc cubic part, a hexagon in four square roots.")
    ap.add_argument("n", nargs="*", type=int, help="n of family (a) (default 10 30 100 300 1000)")
    ap.add_argument("--quick", action="store_true", help="small sizes of every family (under a minute)")
    ap.add_argument("--plot", metavar="FILE.png", help="two-panel plot: CPU vs pieces, max bits vs pieces")
    ap.add_argument("--budget", type=float, default=120, help="CPU s for one dual with irrational breakpoints "
                                                                   "(family f; default 120)")
    ap.add_argument("--only", default="abcdef", help="families to run, e.g. 'ac' (default all; b includes b')")
    args = ap.parse_args(argv)
    quick = args.quick
    na = args.n or ([10, 30, 100] if quick else [10, 30, 100, 300, 1000])
    nb = [10, 30, 100] if quick else [10, 30, 100, 300, 1000, 3000]
    nb2 = [10, 30] if quick else [10, 30, 100, 300, 1000]
    budget = 30  # CPU s: a size is skipped when the previous one of its series took longer
    nc = [10, 100] if quick else [10, 100, 300, 1000]
    tenth, milli = Q(1, 10), Q(1, 1000)
    rows = []

    def section(title, rs):
        rs = list(rs)
        rows.extend(rs)
        print_table(rs, title)

    t_start = time.process_time()
    if "a" in args.only:
        rs = [run_case("a", n, f"{n}-gon", tenth, lambda n=n: gamma_d_of(random_ngon(n, n), tenth)) for n in na]
        # at mu = 1/10 none of these is the identity; at mu = 1/2 the largest one is (shown for the row kind)
        half, nmax = Q(1, 2), max(na)
        rs.append(run_case("a", nmax, f"{nmax}-gon", half, lambda: gamma_d_of(random_ngon(nmax, nmax), half)))
        section("(a) Gamma_d of random n-gons near a 3 x 2 ellipse, mu = 1/10 (and the largest at mu = 1/2)", rs)
    if "b" in args.only:
        # (b) as specified (radius jitter 0.05), and (b') a jitter of 0.05/n, which keeps
        # the polygon near-regular and gives ~3 n pieces (b gives only a few dozen)
        for fam, jit, title in (("b", lambda n: 0.05, "radius 1 + 0.05 r"),
                                ("b'", lambda n: 0.05 / n, "radius 1 + (0.05/n) r")):
            rs = []
            for mu in (milli, Q(0)):
                prev = None
                for n in (nb if fam == "b" else nb2):
                    if prev is not None and prev.t_total > budget:
                        print(f"[{fam}] skipping n = {n} at mu {mu} (n = {prev.n} took {prev.t_total:.0f} s)",
                              file=sys.stderr)
                        rs.append(Row(fam, n, f"near-regular {n}-gon", mu))
                        rs[-1].note = f"skipped: n = {prev.n} took {prev.t_total:.0f} s CPU (> {budget} s)"
                        continue
                    prev = run_case(fam, n, f"near-regular {n}-gon", mu,
                                    lambda n=n, mu=mu: gamma_d_of(near_regular_ngon(n, n, jit(n)), mu))
                    rs.append(prev)
            section(f"({fam}) Gamma_d of near-regular random n-gons ({title}), mu = 1/1000 and 0", rs)
    if "c" in args.only:
        section("(c) synthetic step-ramp functions, N pieces per half turn (Gamma_d column: generation)",
                (run_case("c", N, f"step-ramp N={N}", None, lambda N=N: random_stepramp(N, N)) for N in nc))
    if "d" in args.only:
        curved = [("ellipse 3x2", {"name": "ellipse 3x2", "ellipse": {"a": 3, "b": 2}}),
                  ("ellipse 5x2", {"name": "ellipse 5x2", "ellipse": {"a": 5, "b": 2}}),
                  ("stadium r1 l2", {"name": "stadium", "stadium": {"r": 1, "l": 2}})]
        section("(d) curved parts: dual() as it chooses (the paper's chain where it closes), then the arc-chain "
                "forced",
                (run_case("d", None, lab, mu, lambda d=d, mu=mu: gamma_d_of(part_from_dict(d), mu), construction=c)
                 for lab, d in curved for mu in (tenth, Q(1, 4)) for c in (None, "arc-chain")))
    if "e" in args.only:
        quad = {"name": "A", "polygon": [[0, 0], [5, 0], [4, 3], [1, 2]]}
        small = [("steps 0-90->20, 90-180->150", lambda: _steps_input([("step", 0, 90, 20), ("step", 90, 180, 150)])),
                 ("quadrilateral A, mu 1/4", lambda: gamma_d_of(part_from_dict(quad), Q(1, 4))),
                 ("step-ramp N=3", lambda: random_stepramp(3, 3)),
                 ("step-ramp N=5", lambda: random_stepramp(5, 5)),
                 ("hull of 5 integer points, mu 1/10",
                  lambda: gamma_d_of(part_from_dict({"name": "P", "polygon": [[5, 8], [5, 5], [7, 9], [-3, -4],
                                                                               [7, 6]]}), tenth))]
        rs = []
        for lab, make in small:
            g = make()
            if len(g.pieces) > 10:
                print(f"[e] {lab}: {len(g.pieces)} pieces > 10, skipped", file=sys.stderr)
                continue
            for cons in ("arc-chain", "projection-chain"):
                rs.append(run_case("e", len(g.pieces), lab, None, make, construction=cons))
        section("(e) arc-chain vs projection-chain (forced), at most 10 pieces", rs)
    if "f" in args.only:
        degs = (2, 4) if quick else (2, 4, 6, 10)
        cases = [("f", k, f"step-ramp N=3, slopes in Q(2^(1/{k}))", None,
                  lambda k=k: algebraic_stepramp(3, k, 7)) for k in degs]
        cases.append(("f", None, "6-arc cubic Bezier part", Q(1, 4),
                      lambda: gamma_d_of(part_from_dict(six_arc_cubic_part()), Q(1, 4))))
        cases.append(("f", None, "hexagon in sqrt 2, 3, 5, 7", tenth,
                      lambda: gamma_d_of(part_from_dict(SQRT_HEXAGON), tenth)))
        rs = []
        for fam, n, lab, mu, make in cases:
            rs.append(run_case(fam, n, lab, mu, make, budget=args.budget))
            print("  row: " + " | ".join(rs[-1].cells()), file=sys.stderr, flush=True)
        section("(f) algebraic breakpoints (curved parts, square-root polygons): the 'n' column is the breakpoint "
                "degree", rs)
    growth_summary(rows)
    print(f"\nwhole run: {time.process_time() - t_start:.1f} s CPU")
    if args.plot:
        plot(rows, args.plot)
    return 0


if __name__ == "__main__":
    sys.exit(main())
