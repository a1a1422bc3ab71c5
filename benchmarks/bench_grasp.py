#!/usr/bin/env python3
"""Benchmark: exact grasp function vs. a plain float64 implementation.

    python3 benchmarks/bench_grasp.py [--quick] [--json out.json] [--seed S]

1. Polygons: n random *rational* points on the unit circle (rational
   parametrisation ((1-u^2)/(1+u^2), 2u/(1+u^2)), u with denominator <= Q,
   distinct, so every point is a hull vertex), n = 10, 100, 1000, 3000, 10000.
   The exact pipeline gets Fractions (building the PartSpec is timed too);
   the float pipeline (benchmarks/float_grasp.py, the same algorithm in pure
   Python floats) gets the same points as floats.
2. Sanity check per polygon: the same number of steps/pieces and every
   breakpoint and fixed point within 1e-9 degrees (float vs exact).
3. CPU time (time.process_time) of both, in the same process, alternating
   exact and float runs (7 runs each, 5 with --quick; a run repeats the call
   until it lasts 50 ms and divides): median and spread [min-max] of each and
   of the per-run ratio exact/float, with the log-log growth exponent of the
   medians between consecutive n.  The exact pipeline pauses the cyclic
   garbage collector while it builds its objects; the float twin is run with
   the same pause (the stricter comparison) and, for reference, without it.
   cProfile of the exact pipeline at the largest n (top 15 by cumulative
   time, plus top 15 by own time).
4. Curved parts made of k rational arcs (CPU median [min-max] of 3 runs): an ellipse split into k arcs, a disk
   made of k overlapping circle arcs placed by rational (Pythagorean)
   rotations, and a mixed part (a regular-ish 2k-gon whose even corners are
   rounded by circle arcs and whose odd corners are sharp points).  Seconds
   per arc and growth.  Crashes are reported with the full traceback.
5. Degree scan: two polynomial arcs of degree d = 2..9 (--quick: d <= 5),
   grasp_function and frictional_orientations at mu = 1/4.
6. --quick: n <= 1000, k <= 16, d <= 5 only (CI smoke, well under 60 s).

Caches: ``exactgrasp.parts.branch`` keeps an lru_cache of arc-pair
eliminations; it is cleared before every timed run so that the runs do not
measure cache hits.
"""
from __future__ import annotations

import argparse
import cProfile
import gc
import io
import json
import math
import os
import platform
import pstats
import random
import statistics
import sys
import time
import traceback
from fractions import Fraction

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
for p in (ROOT, HERE):
    if p not in sys.path:
        sys.path.insert(0, p)

import float_grasp  # noqa: E402
from exactgrasp import PartSpec, RationalArc, grasp_function  # noqa: E402
from exactgrasp.parts import branch  # noqa: E402,F401  (loads the module whose caches are cleared)
from exactgrasp.parts.hull import point_hull, polygon_envelope, convex_hull  # noqa: E402
from exactgrasp.mechanics.diameter import contact_events, slope_runs  # noqa: E402
from exactgrasp.mechanics.grasp import grasp_from_runs  # noqa: E402
from exactgrasp.numbers.real import FILTER_STATS  # noqa: E402

TOL_DEG = 1e-9


# ================================================================ inputs

def pythagorean_point(phi: float, max_den: int):
    """A rational point on the unit circle near angle phi: u = tan(phi'/2)
    rounded to a rational with denominator <= max_den, phi' the angle within
    its quadrant (so u in [0, 1] and the sizes stay bounded), then an exact
    quarter-turn rotation back to phi's quadrant."""
    k = int(phi // (math.pi / 2)) % 4
    loc = phi - k * (math.pi / 2)
    u = Fraction(math.tan(loc / 2)).limit_denominator(max_den)
    a, b = u.numerator, u.denominator
    w = a * a + b * b
    x, y = Fraction(b * b - a * a, w), Fraction(2 * a * b, w)
    for _ in range(k):
        x, y = -y, x
    return x, y


def circle_polygon(n: int, rng: random.Random, max_den: int = 1000, allow_antipodal: bool = False):
    """n distinct rational points on the unit circle at random angles (all
    are hull vertices: distinct points on a circle are in convex position).

    Unless ``allow_antipodal``, no point's antipode is taken as well: with an
    antipodal pair d' vanishes exactly at a breakpoint (a degenerate event the
    exact code settles and floats do not), and the float sanity check is only
    meaningful in general position.  (The same u in quadrants k and k + 2
    gives such a pair, so without the rule they do occur at n = 10000.)"""
    seen, out = set(), []
    while len(out) < n:
        p = pythagorean_point(rng.random() * 2 * math.pi, max_den)
        if p in seen or (not allow_antipodal and (-p[0], -p[1]) in seen):
            continue
        seen.add(p)
        out.append(p)
    return out


def _chart_arc(cx, cy, r, c, s, tau):
    """Circle arc c + r * R(c, s) ((1-t^2), 2t)/(1+t^2), t in [-tau, tau],
    with the rational rotation R = [[c, -s], [s, c]] (c^2 + s^2 = 1)."""
    W = [1, 0, 1]
    X = [cx + r * c, -2 * r * s, cx - r * c]
    Y = [cy + r * s, 2 * r * c, cy - r * s]
    return RationalArc.from_fractions(X, W, Y, W, -tau, tau)


def ellipse_part(k: int, a=2, b=1, rot=(Fraction(3, 5), Fraction(4, 5))):
    """Ellipse with semi-axes a, b rotated by the Pythagorean rotation rot,
    split into k arcs: k/2 consecutive t-ranges of [-1, 1] per half (the
    other half is the point reflection)."""
    c, s = rot
    X = [a, 0, -a]
    Y = [0, 2 * b, 0]
    W = [1, 0, 1]
    Xr = [c * x - s * y for x, y in zip(X, Y)]
    Yr = [s * x + c * y for x, y in zip(X, Y)]
    h = k // 2
    arcs = []
    for sg in (1, -1):
        for j in range(h):
            t0 = Fraction(-1) + Fraction(2 * j, h)
            t1 = Fraction(-1) + Fraction(2 * (j + 1), h)
            arcs.append(RationalArc.from_fractions([sg * v for v in Xr], W, [sg * v for v in Yr], W, t0, t1))
    return PartSpec(f"ellipse-{k}", curves=tuple(arcs))


def disk_part(k: int):
    """The unit disk as k overlapping arcs of the unit circle, arc j centred
    near angle 2 pi j / k + 0.1 by a rational rotation (Pythagorean triple);
    each arc spans 1.2 * 2 pi / k, so neighbours overlap.  The rotations are
    rounded finely enough (denominators <= 64 k) that the overlap survives,
    which is checked here in floats (a gap would give a polygon-with-arcs,
    not a disk)."""
    tau = Fraction(math.tan(0.6 * math.pi / k)).limit_denominator(1000)
    rots = [pythagorean_point(2 * math.pi * j / k + 0.1, 64 * k) for j in range(k)]
    half = 2 * math.atan(float(tau))
    ang = sorted(math.atan2(float(s), float(c)) % (2 * math.pi) for c, s in rots)
    gaps = [(b - a) % (2 * math.pi) for a, b in zip(ang, ang[1:] + ang[:1])]
    if max(gaps) >= 2 * half - 1e-9:
        raise AssertionError(f"disk_part({k}): arcs leave a gap ({max(gaps):.4g} >= {2 * half:.4g} rad)")
    arcs = [_chart_arc(0, 0, 1, c, s, tau) for c, s in rots]
    return PartSpec(f"disk-{k}", curves=tuple(arcs))


def mixed_part(k: int, r=Fraction(1, 5)):
    """A regular-ish m = 2k-gon (rational corner centres on the unit circle):
    even corners rounded by a circle arc of radius r around the centre, odd
    corners sharp points at distance 6/5.  Expect 2k steps."""
    m = 2 * k
    tau = Fraction(math.tan(0.6 * math.pi / m)).limit_denominator(1000)
    pts, arcs = [], []
    for i in range(m):
        c, s = pythagorean_point(2 * math.pi * i / m + 0.05, 8 * m)  # fine enough: m distinct corners
        if i % 2 == 0:
            arcs.append(_chart_arc(c, s, r, c, s, tau))
        else:
            pts.append((c * Fraction(6, 5), s * Fraction(6, 5)))
    return PartSpec(f"mixed-{k}", points=tuple(pts), curves=tuple(arcs))


CURVE_FAMILIES = {
    "ellipse": (ellipse_part, "ellipse 2x1 rotated by atan2(4,3), split into k arcs"),
    "disk": (disk_part, "unit disk from k overlapping rotated circle arcs"),
    "mixed": (mixed_part, "2k-gon, k rounded corners (arcs) + k sharp corners"),
}


# ================================================================ timing

#: module-level memo dicts known to hold per-part results (cleared if present)
_MEMO_DICTS = ("_GEOMS", "_BRANCH", "_ELIM")


def find_caches():
    """(name, clear) for every functools.lru_cache in the loaded exactgrasp
    modules and for the known memo dicts.  Found afresh each time: the
    library is under active development and its caches move."""
    import functools
    out = []
    for modname, mod in sorted(sys.modules.items()):
        if not modname.startswith("exactgrasp") or mod is None:
            continue
        for attr, val in list(vars(mod).items()):
            if isinstance(val, functools._lru_cache_wrapper) and getattr(val, "__module__", modname) == modname:
                out.append((f"{modname}.{attr}()", val.cache_clear))
            elif attr in _MEMO_DICTS and isinstance(val, dict):
                out.append((f"{modname}.{attr}", val.clear))
    return out


def clear_caches():
    for _, clear in find_caches():
        clear()


def growth(xs, ts):
    """log-log slopes between consecutive sizes (None for the first)."""
    out = [None]
    for (x0, t0), (x1, t1) in zip(zip(xs, ts), zip(xs[1:], ts[1:])):
        if t0 and t1 and t0 > 0 and t1 > 0:
            out.append(math.log(t1 / t0) / math.log(x1 / x0))
        else:
            out.append(None)
    return out


def _fmt_e(v):
    return "   -" if v is None else f"{v:5.2f}"


# ================================================================ checks

def _cyc_deg(a: float, b: float) -> float:
    d = abs(a - b) % 360.0
    return min(d, 360.0 - d)


def compare(g_exact, f_pieces):
    """Compare exact StepRampFunction with float pieces; returns a dict."""
    ep = g_exact.pieces
    e_steps = sum(1 for p in ep if p.kind == "step")
    f_steps = sum(1 for p in f_pieces if p[0] == "step")
    res = {"exact_pieces": len(ep), "float_pieces": len(f_pieces),
           "exact_steps": e_steps, "float_steps": f_steps, "max_err_deg": None, "ok": False}
    if len(ep) != len(f_pieces) or e_steps != f_steps:
        return res
    worst = 0.0
    kinds_ok = True
    for p, q in zip(ep, f_pieces):
        kinds_ok &= (p.kind == q[0])
        worst = max(worst, _cyc_deg(p.start.degrees(), math.degrees(q[1])),
                    _cyc_deg(p.end.degrees(), math.degrees(q[2])))
        if p.fixed is not None and q[3] is not None:
            worst = max(worst, _cyc_deg(p.fixed.degrees(), math.degrees(q[3])))
    res["max_err_deg"] = worst
    res["ok"] = kinds_ok and worst <= TOL_DEG
    return res


# ================================================================ polygons

def exact_polygon(name, pts):
    return grasp_function(PartSpec(name, points=tuple(pts)))


def _cpu_sample(fn, inner, setup):
    """CPU and wall seconds per call over ``inner`` calls (setup untimed)."""
    c_acc = t_acc = 0.0
    result = None
    for _ in range(inner):
        setup()
        c = time.process_time()
        t = time.perf_counter()
        result = fn()
        t_acc += time.perf_counter() - t
        c_acc += time.process_time() - c
    return c_acc / inner, t_acc / inner, result


def _inner_for(fn, setup, min_sample=0.05):
    setup()
    c = time.process_time()
    fn()
    first = time.process_time() - c
    return max(1, int(min_sample / max(first, 1e-6))) if first < min_sample else 1


def paired_runs(fns, reps, setups=None):
    """Alternate the callables ``fns`` (name -> fn) ``reps`` times, one CPU
    sample each per round (gc.collect() before every sample, outside the
    timed window).  Returns name -> {"cpu": [...], "wall": [...], "result"}."""
    setups = setups or {}
    inner = {k: _inner_for(f, setups.get(k, lambda: None)) for k, f in fns.items()}
    out = {k: {"cpu": [], "wall": [], "inner": inner[k], "result": None} for k in fns}
    for _ in range(reps):
        for k, f in fns.items():
            gc.collect()
            c, w, res = _cpu_sample(f, inner[k], setups.get(k, lambda: None))
            out[k]["cpu"].append(c)
            out[k]["wall"].append(w)
            out[k]["result"] = res
    return out


def med(xs):
    return statistics.median(xs) if xs else None


def spread_str(xs, fmt="{:.4g}"):
    return f"{fmt.format(med(xs))} [{fmt.format(min(xs))}-{fmt.format(max(xs))}]"


def _ms3(v):
    """Seconds as milliseconds with three significant digits."""
    v *= 1e3
    return f"{v:.3g}" if v < 1000 else f"{v:.0f}"


def spread_ms(xs):
    return f"{_ms3(med(xs))} [{_ms3(min(xs))}-{_ms3(max(xs))}]"


def bench_polygons(ns, seed, max_den, reps, allow_antipodal=False):
    from exactgrasp.mechanics.grasp import _no_gc
    rng = random.Random(seed)
    rows = []
    for n in ns:
        pts = circle_polygon(n, rng, max_den, allow_antipodal)
        fpts = [(float(x), float(y)) for x, y in pts]
        name = f"circle-{n}"

        def float_paused():
            with _no_gc():
                return float_grasp.grasp_float(fpts)
        res = paired_runs({"exact": lambda: exact_polygon(name, pts), "float": float_paused,
                           "float_gc": lambda: float_grasp.grasp_float(fpts)}, reps,
                          setups={"exact": clear_caches})
        g, fp = res["exact"]["result"], res["float"]["result"]
        chk = compare(g, fp)
        ec, fc, fgc = res["exact"]["cpu"], res["float"]["cpu"], res["float_gc"]["cpu"]
        ratios = [a / b for a, b in zip(ec, fc)]
        ratios_gc = [a / b for a, b in zip(ec, fgc)]
        rows.append({"n": n, "exact_cpu": ec, "float_cpu": fc, "float_gc_cpu": fgc, "ratios": ratios,
                     "ratios_gc": ratios_gc, "exact_wall": res["exact"]["wall"], "float_wall": res["float"]["wall"],
                     "exact_s": med(ec), "float_s": med(fc), "ratio": med(ratios), "ratio_gc": med(ratios_gc),
                     "inner": {k: v["inner"] for k, v in res.items()}, "check": chk})
        print(f"  n={n:>6}: exact {med(ec):.4g} s, float {med(fc):.4g} s (CPU medians), ratio {med(ratios):.2f}, "
              f"steps {chk['exact_steps']}/{chk['float_steps']}, max err {chk['max_err_deg']!s} deg, "
              f"{'OK' if chk['ok'] else 'MISMATCH'}", flush=True)
    ge = growth([r["n"] for r in rows], [r["exact_s"] for r in rows])
    gf = growth([r["n"] for r in rows], [r["float_s"] for r in rows])
    for r, a, b in zip(rows, ge, gf):
        r["exact_growth"], r["float_growth"] = a, b
    return rows


def print_polygon_table(rows, reps):
    print()
    print(f"Polygons (random rational points on the unit circle): CPU milliseconds per call, median [min-max] of {reps} "
          "alternating runs; ratio = per-run exact/float, median [min-max]")
    print("| n | exact CPU ms | float CPU ms (gc paused) | exact / float | float CPU ms (gc on) | exact / float (gc on) "
          "| exp exact | exp float | steps | max err deg | check |")
    print("|---:|---|---|---|---|---|---:|---:|---:|---:|---|")
    for r in rows:
        c = r["check"]
        err = "-" if c["max_err_deg"] is None else f"{c['max_err_deg']:.1e}"
        steps = f"{c['exact_steps']}" if c["exact_steps"] == c["float_steps"] else f"{c['exact_steps']}/{c['float_steps']}"
        print(f"| {r['n']:,} | {spread_ms(r['exact_cpu'])} | {spread_ms(r['float_cpu'])} | "
              f"{spread_str(r['ratios'], '{:.2f}')} | {spread_ms(r['float_gc_cpu'])} | "
              f"{spread_str(r['ratios_gc'], '{:.2f}')} | {_fmt_e(r['exact_growth'])} | {_fmt_e(r['float_growth'])} | "
              f"{steps} | {err} | {'OK' if c['ok'] else 'FAIL'} |")
    print("(exp = log-log slope of the CPU medians against the previous row; O(n log n) shows as ~1.0-1.1;")
    print(" steps 'a/b' = exact/float when they differ; max err = worst breakpoint/fixed point gap, float vs exact)")


def stage_breakdown(n, seed, max_den, allow_antipodal=False):
    """One run per stage, exact and float, at size n (single runs, not best
    of 3).  The exact hull stage is whatever ``convex_hull`` does today (for
    polygons: the integer fast path ``rational_polygon_envelope`` when
    present); the general Fraction path ``point_hull`` + ``polygon_envelope``
    (the one parts with arcs still take) is timed for reference."""
    rng = random.Random(seed + 7919)
    pts = circle_polygon(n, rng, max_den, allow_antipodal)
    fpts = [(float(x), float(y)) for x, y in pts]
    out = {}

    def t(f):
        s = time.process_time()
        v = f()
        return v, time.process_time() - s

    spec, out["exact: PartSpec"] = t(lambda: PartSpec("s", points=tuple(pts)))
    hull, out["exact: convex_hull"] = t(lambda: convex_hull(spec))
    ev, out["exact: contact_events"] = t(lambda: contact_events(hull))
    runs, out["exact: slope_runs"] = t(lambda: slope_runs(hull, ev))
    _, out["exact: grasp_from_runs (+StepRampFunction)"] = t(lambda: grasp_from_runs(runs))
    pl = [tuple(p) for p in spec.points]
    hv, out["(ref) exact point_hull on Fractions"] = t(lambda: point_hull(pl))
    _, out["(ref) exact polygon_envelope on Fractions"] = t(lambda: polygon_envelope(hv))
    fh, out["float: point_hull"] = t(lambda: float_grasp.point_hull(fpts))
    fe, out["float: polygon_envelope"] = t(lambda: float_grasp.polygon_envelope(fh))
    fv, out["float: contact_events"] = t(lambda: float_grasp.contact_events(fe))
    fr, out["float: slope_runs"] = t(lambda: float_grasp.slope_runs(fv))
    _, out["float: grasp_from_runs"] = t(lambda: float_grasp.grasp_from_runs(fr))
    print()
    print(f"Stage breakdown at n={n} (single run each, CPU seconds)")
    for k, v in out.items():
        print(f"  {k:<45} {v:9.4f}")
    return out


def profile_exact(n, seed, max_den, top=15, allow_antipodal=False):
    rng = random.Random(seed + 104729)
    pts = circle_polygon(n, rng, max_den, allow_antipodal)
    prof = cProfile.Profile()
    prof.enable()
    exact_polygon(f"circle-{n}", pts)
    prof.disable()
    texts = {}
    for key in ("cumulative", "tottime"):
        s = io.StringIO()
        st = pstats.Stats(prof, stream=s)
        st.sort_stats(key).print_stats(top)
        texts[key] = _trim_pstats(s.getvalue())
    print()
    print(f"cProfile of the exact pipeline at n={n}: top {top} by cumulative time")
    print(texts["cumulative"])
    print(f"cProfile at n={n}: top {top} by own (tottime) time")
    print(texts["tottime"])
    return texts


def _trim_pstats(text):
    lines = text.splitlines()
    out = []
    started = False
    for ln in lines:
        if ln.strip().startswith("ncalls"):
            started = True
        if started or "function calls" in ln:
            out.append(ln.replace(ROOT + os.sep, ""))
    return "\n".join(out).rstrip() + "\n"


# ================================================================ curves

def _curve_sanity(fam, k, g):
    if fam == "ellipse":
        # major axis rotated by atan2(4, 3) = 53.13 deg: d is minimal when the
        # part is turned by -53.13 deg (jaws on the minor axis), i.e. at
        # 306.87 deg, and at 306.87 - 180 = 126.87 deg
        got = sorted(p.fixed.degrees() for p in g.pieces if p.kind == "step")
        want = sorted([126.86989764584402, 306.86989764584402])
        ok = len(got) == 2 and all(_cyc_deg(a, b) < 1e-9 for a, b in zip(got, want))
        return ok, f"{len(got)} steps, fixed {['%.6f' % v for v in got]} (expect 126.869898, 306.869898)"
    if fam == "disk":
        ok = len(g.pieces) == 1 and g.pieces[0].kind == "ramp" and g.pieces[0].full
        return ok, f"{len(g.pieces)} piece(s), {g.pieces[0].kind}{' (full circle)' if g.pieces[0].full else ''}"
    steps = sum(1 for p in g.pieces if p.kind == "step")
    return steps == 2 * k and len(g.pieces) == steps, f"{len(g.pieces)} pieces, {steps} steps (expect {2 * k} steps)"


def cpu_runs(fn, reps, max_single=None, setup=clear_caches):
    """CPU seconds per call of ``reps`` runs (caches cleared before each,
    calls under 50 ms repeated and divided); stops early after a run longer
    than ``max_single``.  Returns (samples, last result)."""
    inner = _inner_for(fn, setup)
    out, res = [], None
    for _ in range(reps):
        gc.collect()
        c, _w, res = _cpu_sample(fn, inner, setup)
        out.append(c)
        if max_single is not None and c > max_single:
            break
    return out, res


def bench_curves(ks, reps, max_single):
    results = {}
    for fam, (maker, desc) in CURVE_FAMILIES.items():
        rows = []
        print(f"\n  {fam}: {desc}", flush=True)
        for k in ks:
            row = {"k": k}
            try:
                # building the RationalArcs (from_fractions) is part of the timed pipeline
                samples, g = cpu_runs(lambda: grasp_function(maker(k)), reps, max_single=max_single)
                ok, note = _curve_sanity(fam, k, g)
                tb = med(samples)
                row.update({"seconds": tb, "cpu_samples": samples, "per_arc": tb / k, "sanity_ok": ok,
                            "note": note, "pieces": len(g.pieces)})
                print(f"    k={k:>4}: {tb:.4g} s CPU ({tb / k * 1e3:.2f} ms/arc, {len(samples)} run(s)) "
                      f"{'OK' if ok else 'SANITY FAIL'}: {note}", flush=True)
            except Exception as exc:  # report, do not fix
                tb_text = traceback.format_exc()
                row.update({"seconds": None, "error": repr(exc), "traceback": tb_text})
                print(f"    k={k:>4}: CRASH {exc!r}\n{tb_text}", flush=True)
            rows.append(row)
        ok_rows = [r for r in rows if r.get("seconds")]
        gr = growth([r["k"] for r in ok_rows], [r["seconds"] for r in ok_rows])
        for r, e in zip(ok_rows, gr):
            r["growth"] = e
        results[fam] = rows
    return results


def print_curve_table(results):
    print()
    print("Curved parts (exact only): CPU milliseconds per grasp_function call (building the arcs included), "
          "median [min-max], caches cleared per run")
    print("| family | k arcs | CPU ms | ms per arc | exp | pieces | sanity |")
    print("|---|---:|---|---:|---:|---:|---|")
    for fam, rows in results.items():
        for r in rows:
            if r.get("seconds") is None:
                print(f"| {fam} | {r['k']} | CRASH | | | | {r.get('error')} |")
                continue
            print(f"| {fam} | {r['k']} | {spread_ms(r['cpu_samples'])} | {r['per_arc'] * 1e3:.2f} | "
                  f"{_fmt_e(r.get('growth'))} | {r['pieces']} | {'OK' if r['sanity_ok'] else 'FAIL'}: {r['note']} |")


def degree_part(d):
    """Two polynomial arcs of degree d, no symmetry: y = 1 - t^2 - t^d/d^2
    over y = -(1 - t^2)/2 + t^d/(3 d^2), t in [-1, 1] (both convex)."""
    up = [Fraction(1), 0, Fraction(-1)] + [0] * (d - 2)
    lo = [Fraction(-1, 2), 0, Fraction(1, 2)] + [0] * (d - 2)
    up[d] -= Fraction(1, d * d)
    lo[d] += Fraction(1, 3 * d * d)
    return PartSpec(f"degree-{d}", curves=(RationalArc.from_fractions([0, 1], [1], up, [1], -1, 1),
                                           RationalArc.from_fractions([0, 1], [1], lo, [1], -1, 1)))


def bench_degree(ds, reps, max_single):
    """grasp_function and frictional_orientations(mu = 1/4) of degree_part(d)."""
    from exactgrasp.mechanics.friction import frictional_orientations
    rows = []
    print("\n  degree: two polynomial arcs of degree d", flush=True)
    for d in ds:
        row = {"d": d}
        try:
            sg, g = cpu_runs(lambda: grasp_function(degree_part(d)), reps, max_single=max_single)
            sf, Fs = cpu_runs(lambda: frictional_orientations(convex_hull(degree_part(d)), Fraction(1, 4)), reps,
                              max_single=max_single)
            row.update(grasp=sg, F=sf, pieces=len(g.pieces), nint=("full" if Fs.full else len(Fs.intervals)))
            print(f"    d={d}: grasp {med(sg):.4g} s, F {med(sf):.4g} s CPU", flush=True)
        except Exception as exc:  # report, do not fix
            row["error"] = repr(exc)
            print(f"    d={d}: CRASH {exc!r}", flush=True)
        rows.append(row)
        if row.get("F") and med(row["F"]) > 4 * max_single:
            print(f"    (stopping the degree scan: d={d} took {med(row['F']):.1f} s)", flush=True)
            break
    return rows


def print_degree_table(rows):
    print()
    print("Degree scan (two polynomial arcs of degree d): CPU milliseconds, median [min-max], caches cleared per run")
    print("| d | grasp_function CPU ms | frictional_orientations(mu = 1/4) CPU ms | pieces | F intervals |")
    print("|---:|---|---|---:|---:|")
    for r in rows:
        if "error" in r:
            print(f"| {r['d']} | CRASH {r['error']} | | | |")
            continue
        print(f"| {r['d']} | {spread_ms(r['grasp'])} | {spread_ms(r['F'])} | {r['pieces']} | {r['nint']} |")


# ================================================================ main

def _git_rev():
    import subprocess
    try:
        rev = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True,
                             text=True, timeout=10).stdout.strip()
        dirty = subprocess.run(["git", "-C", ROOT, "status", "--porcelain", "--", "exactgrasp"],
                               capture_output=True, text=True, timeout=10).stdout.strip()
        return rev + (" (exactgrasp/ has uncommitted changes)" if dirty else "")
    except Exception:  # not a checkout, no git
        return "unknown"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="n <= 1000 and k <= 16 only (CI smoke)")
    ap.add_argument("--json", metavar="OUT", help="write all results as JSON")
    ap.add_argument("--seed", type=int, default=20240601)
    ap.add_argument("--max-den", type=int, default=1000, help="max denominator of the circle parameter u")
    ap.add_argument("--allow-antipodal", action="store_true",
                    help="allow antipodal vertex pairs (degenerate events; the float check may then fail)")
    ap.add_argument("--no-curves", action="store_true")
    ap.add_argument("--no-profile", action="store_true")
    args = ap.parse_args(argv)

    t_start = time.perf_counter()
    ns = [10, 100, 1000] if args.quick else [10, 100, 1000, 3000, 10000]
    ks = [4, 16] if args.quick else [4, 16, 64, 256]
    import flint
    print(f"exactgrasp benchmark ({'quick' if args.quick else 'full'}), Python {platform.python_version()}, "
          f"python-flint {flint.__version__}, seed {args.seed}, u denominators <= {args.max_den}")
    rev = _git_rev()
    print(f"exactgrasp at git {rev}")
    try:
        load = os.getloadavg()
        print(f"load average {load[0]:.2f} {load[1]:.2f} {load[2]:.2f} on {os.cpu_count()} CPUs"
              + ("  (machine is busy: wall times are noisy, see the cpu columns)" if load[0] > (os.cpu_count() or 1) else ""))
    except OSError:
        load = None
    out = {"mode": "quick" if args.quick else "full", "seed": args.seed, "max_den": args.max_den,
           "python": platform.python_version(), "flint": flint.__version__, "git": rev,
           "loadavg_start": load, "allow_antipodal": args.allow_antipodal}

    caches = [name for name, _ in find_caches()]
    print("caches cleared before every timed call: " + (", ".join(caches) if caches else "none found"))
    out["caches_cleared"] = caches
    print("\nPolygons:", flush=True)
    reps = 5 if args.quick else 7
    rows = bench_polygons(ns, args.seed, args.max_den, reps=reps, allow_antipodal=args.allow_antipodal)
    print_polygon_table(rows, reps)
    out["polygons"] = rows
    out["polygon_checks_ok"] = all(r["check"]["ok"] for r in rows)

    out["stages"] = stage_breakdown(ns[-1], args.seed, args.max_den, args.allow_antipodal)
    if not args.no_profile:
        out["profile"] = profile_exact(ns[-1], args.seed, args.max_den, allow_antipodal=args.allow_antipodal)

    if not args.no_curves:
        print("\nCurved parts:", flush=True)
        curves = bench_curves(ks, reps=3, max_single=5.0 if args.quick else 20.0)
        print_curve_table(curves)
        out["curves"] = curves
        ds = [2, 3, 4, 5] if args.quick else [2, 3, 4, 5, 6, 7, 8, 9]
        deg = bench_degree(ds, reps=3, max_single=2.0 if args.quick else 10.0)
        print_degree_table(deg)
        out["degree"] = deg

    out["filter_stats"] = dict(FILTER_STATS)
    out["total_seconds"] = time.perf_counter() - t_start
    for r in rows:
        if r["n"] in (1000, 10000):
            print(f"Target 'exact within 2x of float at n={r['n']:,}' (CPU, per-run ratio): median {r['ratio']:.2f}, "
                  f"spread {min(r['ratios']):.2f}-{max(r['ratios']):.2f} "
                  f"-> {'MET' if r['ratio'] <= 2 else 'NOT MET'} (against the float twin with gc on: "
                  f"{r['ratio_gc']:.2f})")
    big = [r for r in rows if r["n"] == 10000]
    if big and big[0]["exact_growth"] is not None:
        gr = big[0]["exact_growth"]
        print(f"Target 'O(n log n)': exact growth exponent 3000 -> 10000 is {gr:.2f} "
              f"(n log n would give {math.log(10000 * math.log(10000) / (3000 * math.log(3000))) / math.log(10000 / 3000):.2f})")
    print(f"Polygon sanity checks: {'all OK' if out['polygon_checks_ok'] else 'MISMATCH (see table)'}")
    print(f"Total benchmark time {out['total_seconds']:.1f} s")
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(out, fh, indent=2, default=str)
        print(f"wrote {args.json}")
    return 0 if out["polygon_checks_ok"] else 1


if __name__ == "__main__":
    sys.exit(main())
