#!/usr/bin/env python3
"""Planning time: random rational n-gons at zero friction (n = 10 .. 1000) and
curved parts with friction; growth against the paper's O(n^2 log n).

Polygons: n rational points on the unit circle at jittered, roughly equal
angles (exactly convex and rational, with many stable edges).  Timed:
plan(Gamma) (Algorithm A with its interval lower bound, which includes the
exact verification of the plan), then verify_plan again separately; with
--hulls also the older forward hull search (plan(..., method="hulls")) for
comparison.

With --margin: the robust planner (the default of plan(): the margin-optimal
class sequence, centred actions, certified margin and safe decimals) against
plain planning (plan(..., margin=False)) on the same n-gons, n = 10 .. 10000
(--max-n).  With --part-feeder GITDIR (a clone of BerkeleyAutomation/part-feeder,
e.g. the mirror the `fetch` tool makes): its squeeze planner is run on the
same polygons (its own engine.py, extracted from the clone and imported, never
copied here), and the margins of its printed plans are measured by our
certifier (certify_typed: arb balls, exact pieces) beside ours.

Usage: python benchmarks/bench_planning.py [--max-n 1000] [--margin] [--part-feeder GITDIR]
"""
import argparse
import math
import random
import sys
import time
from fractions import Fraction
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from exactgrasp import PartSpec, convex_hull, deterministic_map, frictional_orientations, grasp_function  # noqa
from exactgrasp.parts.builtin import load_builtin  # noqa
from exactgrasp.planning import plan, verify_plan  # noqa


def ngon(n, seed=0):
    """A random near-regular n-gon: n rational points on the unit circle at
    jittered, roughly equal angles (most edges are stable: many steps)."""
    rng = random.Random(seed)
    ts = set()
    for k in range(n):
        th = 2 * math.pi * (k + 0.3 * (rng.random() - 0.5)) / n
        ts.add(Fraction(math.tan(th / 2 - math.pi / 2 + 1e-3)).limit_denominator(10 ** 7))
    pts = [((1 - t * t) / (1 + t * t), 2 * t / (1 + t * t)) for t in ts]
    return convex_hull(PartSpec(f"{n}-gon", points=tuple(pts)))


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--max-n", type=int, default=1000)
    ap.add_argument("--hulls", action="store_true", help="also time the forward hull search")
    ap.add_argument("--margin", action="store_true", help="robust planning against plain planning")
    ap.add_argument("--part-feeder", metavar="GITDIR", help="compare margins with part-feeder's plans")
    ap.add_argument("--only", choices=["plain", "margin", "peer"], help="run one table only")
    a = ap.parse_args(argv)
    if a.margin or a.only == "margin":
        bench_margin(a.max_n)
    if a.part_feeder:
        bench_part_feeder(a.part_feeder)
    if a.only in ("margin", "peer") or (a.only is None and (a.margin or a.part_feeder)):
        return
    rows = []
    for n in (10, 30, 100, 300, 1000):
        if n > a.max_n:
            break
        h = ngon(n)
        g = grasp_function(h)
        t0 = time.perf_counter()
        r = plan(g)
        t1 = time.perf_counter()
        v = verify_plan(g, r.actions)
        t2 = time.perf_counter()
        rows.append((n, len(g.pieces), r.length, t1 - t0, t2 - t1, v.ok))
        print(f"{n:5d}-gon: {len(g.pieces):5d} pieces, plan length {r.length:3d} (lower bound {r.lower_bound}), "
              f"plan {t1 - t0:8.3f} s, verify {t2 - t1:7.3f} s, verified {v.ok}, optimal proven {r.optimal}",
              flush=True)
        if a.hulls:
            t3 = time.perf_counter()
            rh = plan(g, method="hulls", certify_pieces=0)
            print(f"        hull search: length {rh.length}, {time.perf_counter() - t3:8.3f} s", flush=True)
    if len(rows) > 1:
        (n0, _, _, t0, _, _), (n1, _, _, t1, _, _) = rows[0], rows[-1]
        k = math.log(t1 / t0) / math.log(n1 / n0) if t0 > 0 else float("nan")
        print(f"growth exponent of plan time from n = {n0} to {n1}: {k:.2f} (n^2 log n would be ~2.1-2.3; the plan length grows like n)")
    for name, mu in (("ellipse-3x2", Fraction(1, 4)), ("pie-40", Fraction(1, 4)), ("stadium", Fraction(1, 5))):
        h = convex_hull(load_builtin(name))
        g = grasp_function(h)
        t0 = time.perf_counter()
        gd = deterministic_map(g, frictional_orientations(h, mu), "path")
        t1 = time.perf_counter()
        r = plan(gd)
        t2 = time.perf_counter()
        print(f"{name} at mu = {mu} (path): map {t1 - t0:.3f} s, plan {t2 - t1:.3f} s, length {r.length}, "
              f"verified {r.verified}")


def bench_margin(max_n):
    """Robust (default) against plain planning on near-regular n-gons."""
    print("robust planning (margin-optimal classes, centred, certified) against plain planning:", flush=True)
    # one-time costs (module imports, constant balls) paid once on a small part, outside the timings
    g0 = grasp_function(ngon(12, seed=99))
    plan(g0, margin=False)
    plan(g0)
    for n in (10, 30, 100, 300, 1000, 3000, 10000):
        if n > max_n:
            break
        h = ngon(n)
        g = grasp_function(h)
        t0, c0 = time.perf_counter(), time.process_time()
        r0 = plan(g, margin=False)
        t1, c1 = time.perf_counter(), time.process_time()
        r = plan(g)
        t2, c2 = time.perf_counter(), time.process_time()
        print(f"{n:6d}-gon: {len(g.pieces):6d} pieces, length {r.length:4d} (plain {r0.length}), plain "
              f"{t1 - t0:8.3f} s, robust {t2 - t1:8.3f} s ({(t2 - t1) / max(t1 - t0, 1e-9):5.1f}x; CPU "
              f"{c1 - c0:.3f} s against {c2 - c1:.3f} s, {(c2 - c1) / max(c1 - c0, 1e-9):4.2f}x), margin "
              f"{r.margin_deg:.6f} deg ({r.margin_kind.value}), best below {r.best_margin_upper_deg}, "
              f"printed >= {float(r.margin_lower_deg):.6f}", flush=True)


def _peer_engine(gitdir):
    """part-feeder's engine.py, extracted from the clone into a temporary
    module (read and run, not copied into this project)."""
    import importlib.util
    import subprocess
    import tempfile
    src = subprocess.run(["git", "--git-dir", str(Path(gitdir) / ".git") if (Path(gitdir) / ".git").exists()
                          else str(gitdir), "show", "HEAD:part_feeder/engine.py"],
                         capture_output=True, check=True).stdout
    d = tempfile.mkdtemp()
    path = Path(d) / "pf_engine.py"
    path.write_bytes(src)
    spec = importlib.util.spec_from_file_location("pf_engine", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _peer_plan(eng, pts):
    """part-feeder's squeeze plan (radians) for integer points, as its web page computes it."""
    import contextlib
    import io
    import numpy as np
    p = eng.scale_and_center_polygon(np.array(pts))
    ch = eng.convex_hull(p)
    with contextlib.redirect_stdout(io.StringIO()):
        b = eng.generate_bounded_piecewise_func(eng.make_diameter_function(ch), period=np.pi)
        mx, mn = eng.find_bounded_extrema(b, period=np.pi, domain=(0, 2 * np.pi))
        sq = eng.generate_transfer_from_extrema(mn, mx)
        iv = eng.generate_intervals(sq, default_T=np.pi)
        return [tuple(int(v) for v in q) for q in ch.tolist()], list(eng.generate_plan(iv))


def bench_part_feeder(gitdir):
    from exactgrasp.planning.margin import certify_typed
    eng = _peer_engine(gitdir)
    polys = [[(-42, -41), (48, -41), (39, 25), (-34, 59)]]
    rng = random.Random(7)
    while len(polys) < 8:
        n = rng.randint(4, 7)
        pts = [(round(60 * math.cos(2 * math.pi * (k + 0.4 * rng.random()) / n) * (0.7 + 0.6 * rng.random())),
                round(60 * math.sin(2 * math.pi * (k + 0.4 * rng.random()) / n) * (0.7 + 0.6 * rng.random())))
               for k in range(n)]
        polys.append(pts)
    print("margins of printed squeeze plans, measured by exactgrasp's certifier (degrees):")
    print(f"  {'polygon (as part-feeder scales it)':<46} {'len ours/peer':>13} {'ours exact':>11} {'ours printed':>12} "
          f"{'peer (floats)':>13} {'best below':>10}")
    for pts in polys:
        try:
            hull_pts, prad = _peer_plan(eng, pts)
        except Exception as e:  # the peer's float code can fail on a polygon: a row, not a crash
            print(f"  {str(pts):<46} part-feeder failed: {type(e).__name__}: {e}")
            continue
        h = convex_hull(PartSpec("pf", points=tuple(hull_pts)))
        g = grasp_function(h)
        r = plan(g)
        peer = certify_typed(g, [Fraction(math.degrees(x)) for x in prad])
        pm = f"{peer.margin_deg:.6f}" if peer.ok else f"0 ({peer.reason[:30]})"
        label = str(hull_pts)
        if len(label) > 46:
            label = label[:43] + "..."
        up = "" if r.best_margin_upper_deg is None else f"{r.best_margin_upper_deg:.6f}"
        print(f"  {label:<46} {r.length:>6}/{len(prad):<6} {r.margin_deg:>11.6f} {float(r.margin_lower_deg):>12.6f} "
              f"{pm:>13} {up:>10}", flush=True)


if __name__ == "__main__":
    main()
