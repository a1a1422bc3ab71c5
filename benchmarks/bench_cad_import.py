"""CAD import (exactgrasp.cad): time to read, chain, check and convert large drawings.

Run:  python3 benchmarks/bench_cad_import.py            (n = 200, 1000, 5000; about a minute)
      python3 benchmarks/bench_cad_import.py --quick    (n = 200, 1000)

Drawings, written by ezdxf (DXF) and by hand (SVG), n edges each, with
6-decimal coordinates (as CAD writes them):

* ``dxf lwpolyline``: one closed LWPOLYLINE of n vertices on a circle;
* ``dxf lines``: the same outline as n LINE entities (chained by exact ends);
* ``dxf bulges``: an LWPOLYLINE of n/4 vertices, every edge a bulge arc;
* ``dxf arcs``: n/4 ARC entities of one circle at inexact angles (every joint snapped);
* ``svg cubics``: one path of n/4 cubic Beziers.

Each row: wall time of ``import_drawing`` (median of 3), which includes the
exact simplicity check (sweep-and-prune boxes, then exact predicates).
"""
from __future__ import annotations

import argparse
import math
import os
import statistics
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

import ezdxf  # noqa: E402

from exactgrasp.cad import import_drawing  # noqa: E402


def _circle_pts(n, r=10.0):
    return [(round(r * math.cos(2 * math.pi * k / n), 6), round(r * math.sin(2 * math.pi * k / n), 6)) for k in range(n)]


def drawings(n, d):
    pts = _circle_pts(n)
    doc = ezdxf.new()
    doc.modelspace().add_lwpolyline(pts, close=True)
    doc.saveas(os.path.join(d, "lw.dxf"))
    doc = ezdxf.new()
    for k in range(n):
        doc.modelspace().add_line(pts[k], pts[(k + 1) % n])
    doc.saveas(os.path.join(d, "lines.dxf"))
    doc = ezdxf.new()
    q = _circle_pts(max(3, n // 4))
    doc.modelspace().add_lwpolyline([(x, y, 0, 0, 0.1) for x, y in q], format="xyseb", close=True)
    doc.saveas(os.path.join(d, "bulges.dxf"))
    doc = ezdxf.new()
    k = max(3, n // 4)
    for i in range(k):
        doc.modelspace().add_arc((0, 0), 10, 360 * i / k + 0.1, 360 * (i + 1) / k + 0.1)
    doc.saveas(os.path.join(d, "arcs.dxf"))
    path = []
    for i in range(k):
        a0, a1 = 2 * math.pi * i / k, 2 * math.pi * (i + 1) / k
        am, w = (a0 + a1) / 2, 0.3 * (a1 - a0)
        p0 = (round(10 * math.cos(a0), 4), round(10 * math.sin(a0), 4))
        p1 = (round(10 * math.cos(a1), 4), round(10 * math.sin(a1), 4))
        c1 = (round(11 * math.cos(am - w), 4), round(11 * math.sin(am - w), 4))
        c2 = (round(11 * math.cos(am + w), 4), round(11 * math.sin(am + w), 4))
        path.append(("M%s %s " % p0 if i == 0 else "") + "C%s %s %s %s %s %s" % (c1 + c2 + p1))
    with open(os.path.join(d, "cubics.svg"), "w") as fh:
        fh.write('<svg xmlns="http://www.w3.org/2000/svg"><path d="%s Z"/></svg>' % " ".join(path))
    return [("dxf lwpolyline", "lw.dxf", n), ("dxf lines", "lines.dxf", n), ("dxf bulges", "bulges.dxf", k),
            ("dxf arcs", "arcs.dxf", k), ("svg cubics", "cubics.svg", k)]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    sizes = (200, 1000) if args.quick else (200, 1000, 5000)
    print(f"{'drawing':<16} {'n':>6} {'edges':>6} {'median s':>9}")
    with tempfile.TemporaryDirectory() as d:
        for n in sizes:
            for name, f, edges in drawings(n, d):
                times = []
                for _ in range(3):
                    t = time.perf_counter()
                    import_drawing(os.path.join(d, f))
                    times.append(time.perf_counter() - t)
                print(f"{name:<16} {n:>6} {edges:>6} {statistics.median(times):>9.2f}", flush=True)


if __name__ == "__main__":
    main()
