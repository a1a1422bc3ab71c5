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
3. Best of 3 (time.perf_counter) for both, side by side, with the log-log
   growth exponent between consecutive n; cProfile of the exact pipeline at
   the largest n (top 15 by cumulative time, plus top 15 by own time).
4. Curved parts made of k rational arcs: an ellipse split into k arcs, a disk
   made of k overlapping circle arcs placed by rational (Pythagorean)
   rotations, and a mixed part (a regular-ish 2k-gon whose even corners are
   rounded by circle arcs and whose odd corners are sharp points).  Seconds
   per arc and growth.  Crashes are reported with the full traceback.
5. --quick: n <= 1000 and k <= 16 only (CI smoke, well under 60 s).

Caches: ``exactgrasp.parts.branch`` keeps an lru_cache of arc-pair
eliminations; it is cleared before every timed repetition so that "best of 3"
does not measure cache hits.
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


def best_of(fn, reps=3, min_sample=0.05, setup=clear_caches, max_single=None):
    """Best of ``reps`` samples of wall time (time.perf_counter, seconds per
    call); the CPU time (time.process_time) of each sample is kept as well,
    since on a loaded machine it is the steadier of the two.  Calls faster
    than ``min_sample`` are repeated inside a sample (same number each
    sample) and the sample divided by that count (an untimed warm-up call
    picks the count).  ``max_single``: stop after the first sample when it
    alone exceeds this many seconds.  Returns (best wall, result, wall
    samples, inner, best cpu)."""
    setup()
    t = time.perf_counter()
    result = fn()
    first = time.perf_counter() - t
    inner = 1
    if first < min_sample:
        inner = max(1, int(min_sample / max(first, 1e-7)))
    samples, cpus = [], []
    for _ in range(reps):
        t_acc = c_acc = 0.0
        gc.collect()  # start every sample from a clean heap (outside the timed window)
        for _ in range(inner):
            setup()
            c = time.process_time()
            t = time.perf_counter()
            result = fn()
            t_acc += time.perf_counter() - t
            c_acc += time.process_time() - c
        samples.append(t_acc / inner)
        cpus.append(c_acc / inner)
        if max_single is not None and samples[-1] > max_single:
            break
    return min(samples), result, samples, inner, min(cpus)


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


def bench_polygons(ns, seed, max_den, reps, allow_antipodal=False):
    rng = random.Random(seed)
    rows = []
    for n in ns:
        pts = circle_polygon(n, rng, max_den, allow_antipodal)
        fpts = [(float(x), float(y)) for x, y in pts]
        name = f"circle-{n}"
        te, g, se, ie, ce = best_of(lambda: exact_polygon(name, pts), reps)
        tf, fp, sf, i_f, cf = best_of(lambda: float_grasp.grasp_float(fpts), reps, setup=lambda: None)
        chk = compare(g, fp)
        rows.append({"n": n, "exact_s": te, "float_s": tf, "ratio": te / tf,
                     "exact_cpu_s": ce, "float_cpu_s": cf, "cpu_ratio": ce / cf if cf > 0 else None,
                     "exact_samples": se, "float_samples": sf, "exact_inner": ie, "float_inner": i_f,
                     "check": chk})
        print(f"  n={n:>6}: exact {te:.4g} s, float {tf:.4g} s, steps {chk['exact_steps']}/{chk['float_steps']}, "
              f"max err {chk['max_err_deg']!s} deg, {'OK' if chk['ok'] else 'MISMATCH'}", flush=True)
    ge = growth([r["n"] for r in rows], [r["exact_s"] for r in rows])
    gf = growth([r["n"] for r in rows], [r["float_s"] for r in rows])
    for r, a, b in zip(rows, ge, gf):
        r["exact_growth"], r["float_growth"] = a, b
    return rows


def print_polygon_table(rows):
    print()
    print("Polygons (random rational points on the unit circle; best of 3 wall-clock seconds per call)")
    print(f"{'n':>6} {'exact s':>10} {'float s':>10} {'exact/float':>11} {'exp exact':>9} {'exp float':>9} "
          f"{'cpu ratio':>9} {'steps':>6} {'max err deg':>11} {'check':>6}")
    for r in rows:
        c = r["check"]
        err = "-" if c["max_err_deg"] is None else f"{c['max_err_deg']:.1e}"
        cr = "-" if r.get("cpu_ratio") is None else f"{r['cpu_ratio']:.1f}"
        steps = f"{c['exact_steps']}" if c["exact_steps"] == c["float_steps"] else f"{c['exact_steps']}/{c['float_steps']}"
        print(f"{r['n']:>6} {r['exact_s']:>10.4g} {r['float_s']:>10.4g} {r['ratio']:>11.1f} "
              f"{_fmt_e(r['exact_growth']):>9} {_fmt_e(r['float_growth']):>9} {cr:>9} "
              f"{steps:>6} {err:>11} {'OK' if c['ok'] else 'FAIL':>6}")
    print("(exp = log-log slope against the previous row; O(n log n) shows as ~1.0-1.1;")
    print(" cpu ratio = best process_time ratio, steadier than wall time on a loaded machine;")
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
        s = time.perf_counter()
        v = f()
        return v, time.perf_counter() - s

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
    print(f"Stage breakdown at n={n} (single run each, seconds)")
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


def bench_curves(ks, reps, max_single):
    results = {}
    for fam, (maker, desc) in CURVE_FAMILIES.items():
        rows = []
        print(f"\n  {fam}: {desc}", flush=True)
        for k in ks:
            row = {"k": k}
            try:
                # building the RationalArcs (from_fractions) is part of the timed pipeline
                tb, g, samples, inner, tcpu = best_of(lambda: grasp_function(maker(k)), reps, max_single=max_single)
                ok, note = _curve_sanity(fam, k, g)
                row.update({"seconds": tb, "cpu_seconds": tcpu, "per_arc": tb / k, "samples": samples, "sanity_ok": ok,
                            "note": note, "pieces": len(g.pieces)})
                print(f"    k={k:>4}: {tb:.4g} s ({tb / k * 1e3:.2f} ms/arc, {len(samples)} sample(s)) "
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
    print("Curved parts (exact only; best of up to 3, caches cleared per run)")
    print(f"{'family':<8} {'k arcs':>6} {'seconds':>9} {'cpu s':>9} {'ms/arc':>8} {'exp':>6} {'pieces':>6}  sanity")
    for fam, rows in results.items():
        for r in rows:
            if r.get("seconds") is None:
                print(f"{fam:<8} {r['k']:>6} {'CRASH':>9} {'':>9} {'':>8} {'':>6} {'':>6}  {r.get('error')}")
                continue
            print(f"{fam:<8} {r['k']:>6} {r['seconds']:>9.4g} {r['cpu_seconds']:>9.4g} {r['per_arc'] * 1e3:>8.2f} "
                  f"{_fmt_e(r.get('growth')):>6} {r['pieces']:>6}  {'OK' if r['sanity_ok'] else 'FAIL'}: {r['note']}")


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
    rows = bench_polygons(ns, args.seed, args.max_den, reps=3, allow_antipodal=args.allow_antipodal)
    print_polygon_table(rows)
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

    out["filter_stats"] = dict(FILTER_STATS)
    out["total_seconds"] = time.perf_counter() - t_start
    big = [r for r in rows if r["n"] == 10000]
    if big:
        r = big[0]
        print(f"\nTarget 'exact within 3x of float at n=10000': wall ratio {r['ratio']:.1f}, "
              f"cpu ratio {r['cpu_ratio']:.1f} -> {'MET' if max(r['ratio'], r['cpu_ratio']) <= 3 else 'NOT MET'}")
        gr = r["exact_growth"]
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
