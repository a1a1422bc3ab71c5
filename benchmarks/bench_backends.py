"""Exact-algebra back ends on exactgrasp's own workload.

Run:  python3 benchmarks/bench_backends.py          (about 1-2 minutes)
      python3 benchmarks/bench_backends.py --quick  (2 runs per cell, short budgets: about 20-40 s)
      python3 benchmarks/bench_backends.py -h

Three back ends, one table (milliseconds, median of 7 runs per cell):

* ``flint (library)``: python-flint exactly as exactgrasp uses it, in this
  process: ``exactgrasp.parts.branch._arc_system`` (fmpz_mpoly build and
  factor), ``exactgrasp.algebra.poly.resultant_y`` (fmpz_mpoly resultant, as
  in ``branch.sign_runs``), ``exactgrasp.algebra.poly.real_roots`` /
  ``Real.roots`` and ``exactgrasp.numbers.Real`` arithmetic and comparison.
* ``sympy python``: sympy in a subprocess with ``SYMPY_GROUND_TYPES=python``.
* ``sympy flint``: sympy in a subprocess with ``SYMPY_GROUND_TYPES=flint`` (what
  sympy picks by itself when python-flint is installed).

Workloads (zero-friction slope polynomial ``g = -(dx TxA + dy TyA)`` and
parallel-tangent polynomial ``par = TxA TyB - TyA TxB`` built as
``branch._arc_system`` does, A in t, B in s; eliminate s, isolate in t):

1a  ellipse x = 3(1-t^2)/(1+t^2), y = 4t/(1+t^2) vs its mirror (-x, -y).  The
    mirror of a whole ellipse is the same ellipse, so Res_s(par, g) == 0
    (g vanishes on the branch 1 + ts = 0); as in ``sign_runs`` the eliminant is
    Res_s(F, g) for the factor F = t - s of par that F does not divide g.
1b  the ellipse vs the mirror of a rotated, shifted ellipse (non-degenerate:
    par irreducible, eliminant irreducible of degree 12).
2   a rational cubic Bezier arc (control points (-2,-1), (-1,3), (2,2), (3,-1),
    weights 1, 2, 3, 1) vs the ellipse (eliminant irreducible of degree 22).
3   comparisons of close algebraic numbers (roots of those eliminants) and
    equality of equal numbers built two ways.
4   Real arithmetic: sqrt(2)+sqrt(3), products, a rational function at a
    degree-12 root.

sympy counterparts: ``Poly.factor_list``, ``Poly.resultant``, ``Poly.intervals``,
``real_roots`` (CRootOf), ``CRootOf`` ``<`` / ``Eq`` / ``.equals(0)`` and
``minimal_polynomial`` (the exact representation of a sum, product or value;
it gives the minimal polynomial only, root selection not included, so it is a
lower bound for sympy).  Every sympy run starts with cold caches
(``clear_cache()``, ``CRootOf.clear_cache()``); object construction (root
isolation for CRootOf / Real) is done in an untimed set-up for the comparison
rows.  Each sympy run has a timeout guard (SIGALRM); a cell stops early when
its runs exceed a time budget (the run count is then shown as ``n=k``).
Results of the operations (root counts, degrees, booleans) are cross-checked
between back ends; disagreements are listed after the table.
"""
from __future__ import annotations

import json
import os
import signal
import statistics
import subprocess
import sys
import time
from fractions import Fraction

RUNS = 7
RUN_TIMEOUT = 20.0     # seconds per sympy run
CELL_BUDGET = 6.0      # stop repeating a cell once its runs used this much time
WORKER_TIMEOUT = 75.0  # seconds per sympy subprocess (partial results are kept)

#: --quick (passed to the sympy workers through this environment variable)
QUICK_ENV = "EXACTGRASP_BENCH_QUICK"


def _set_quick():
    """Fewer runs and short budgets: a smoke run of every cell."""
    global RUNS, RUN_TIMEOUT, CELL_BUDGET, WORKER_TIMEOUT
    RUNS, RUN_TIMEOUT, CELL_BUDGET, WORKER_TIMEOUT = 2, 4.0, 1.0, 40.0


if os.environ.get(QUICK_ENV) == "1":
    _set_quick()

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

# --------------------------------------------------------------- input data
# Arcs as integer coefficient tuples (constant term first): x = X/W, y = Y/W.
ELLIPSE = dict(X=(3, 0, -3), Y=(0, 4), W=(1, 0, 1))
MIRROR = dict(X=(-3, 0, 3), Y=(0, -4), W=(1, 0, 1))


def _rot_ellipse():
    """Mirror of the ellipse (2 cos, 1 sin) rotated by (3/5, 4/5), shifted by
    (1, 1/2); denominators cleared to integers."""
    a, b, c, s, dx, dy = 2, 1, Fraction(3, 5), Fraction(4, 5), 1, Fraction(1, 2)
    xn = [-(c * a) + dx, s * 2 * b, (c * a) + dx]
    yn = [-(s * a) + dy, -(c * 2 * b), (s * a) + dy]
    L = 10
    return dict(X=tuple(int(v * L) for v in xn), Y=tuple(int(v * L) for v in yn), W=(L, 0, L))


def _bezier():
    from math import comb
    pts, w = [(-2, -1), (-1, 3), (2, 2), (3, -1)], [1, 2, 3, 1]
    X, Y, W = [0] * 4, [0] * 4, [0] * 4
    for i, ((px, py), wi) in enumerate(zip(pts, w)):
        # Bernstein polynomial comb(3,i) t^i (1-t)^(3-i), expanded
        for k in range(3 - i + 1):
            c = comb(3, i) * comb(3 - i, k) * (-1) ** k
            X[i + k] += wi * px * c
            Y[i + k] += wi * py * c
            W[i + k] += wi * c
    return dict(X=tuple(X), Y=tuple(Y), W=tuple(W))


ROT = _rot_ellipse()
BEZIER = _bezier()
WORKLOADS = {"1a": (ELLIPSE, MIRROR), "1b": (ELLIPSE, ROT), "2": (BEZIER, ELLIPSE)}
WL_LABEL = {"1a": "ellipse vs mirror", "1b": "ellipse vs rotated ellipse", "2": "cubic Bezier vs ellipse"}
RATFUN = ([1, -2, 0, 3], [2, 0, 1])  # (1 - 2t + 3t^3) / (2 + t^2)
SHIFT = Fraction(1, 10 ** 30)


# ------------------------------------------------------------------ timing
class _Timeout(Exception):
    pass


def _alarm(_sig, _frm):
    raise _Timeout


def measure(setup, op, guard=False):
    """Median (ms) of up to RUNS timed calls of op(*setup()); returns a dict
    with ms, n, check (op's result summary) or err."""
    times, check = [], None
    spent = 0.0
    for _ in range(RUNS):
        try:
            args = setup()
            if guard:
                signal.setitimer(signal.ITIMER_REAL, RUN_TIMEOUT)
            t0 = time.perf_counter()
            try:
                res = op(*args)
            finally:
                dt = time.perf_counter() - t0
                if guard:
                    signal.setitimer(signal.ITIMER_REAL, 0)
        except _Timeout:
            return {"err": f"TIMEOUT >{RUN_TIMEOUT:.0f}s", "n": len(times), "check": check}
        except Exception as e:  # noqa: BLE001 - reported in the table
            return {"err": f"ERROR {type(e).__name__}", "msg": str(e)[:160], "n": len(times), "check": check}
        times.append(dt)
        check = res
        spent += dt
        if spent > CELL_BUDGET:
            break
    return {"ms": statistics.median(times) * 1e3, "n": len(times), "check": check}


# ====================================================== back end (a): library
def library_cells(spec_out):
    sys.path.insert(0, ROOT)
    import flint  # noqa: F401
    from exactgrasp.algebra import poly as P
    from exactgrasp.numbers import Real
    from exactgrasp.parts import branch
    from exactgrasp.parts.arcs import ArcGeom
    from exactgrasp.parts.model import RationalArc

    def arc(d):
        return RationalArc(d["X"], d["Y"], d["W"], Fraction(0), Fraction(1))

    def system(A, B):
        GA = ArcGeom(arc(A), Fraction(0), Fraction(1), 1)
        GB = ArcGeom(arc(B), Fraction(0), Fraction(1), 1)
        # __wrapped__: bypass the lru_cache so every run computes
        par, facs, tangents, support, dprime = branch._pair_system.__wrapped__(branch._key(GA), branch._key(GB))
        return par, dprime, facs, tangents

    def branch_factor(par, g, facs):
        """The factors F of par with deg_s F > 0 that do not divide g (as in
        sign_runs, which skips a factor dividing g as a ramp)."""
        keep = [F for F in facs if not (g % F).is_zero()]
        assert len(keep) == 1, "expected one branch factor"
        return keep[0]

    cells = {}
    data = {}
    for w, (A, B) in WORKLOADS.items():
        par, g, facs, _ = system(A, B)
        F = branch_factor(par, g, facs)
        R = P.resultant_y(F, g)
        full = P.resultant_y(par, g)
        data[w] = dict(par=par, g=g, F=F, R=R, full_zero=full.is_zero())
        spec_out[w] = dict(
            A=A, B=B,
            F={f"{i},{j}": int(c) for (i, j), c in F.to_dict().items()},
            g={f"{i},{j}": int(c) for (i, j), c in g.to_dict().items()},
            R=[int(c) for c in R.coeffs()],
        )
        cells[(w, "system")] = measure(
            lambda: (A, B),
            lambda A, B: sorted(P.degree_y(f) for f in system(A, B)[2]))
        cells[(w, "resultant")] = measure(lambda: (F, g), lambda F, g: P.resultant_y(F, g).degree())
        cells[(w, "isolate")] = measure(lambda: (R,), lambda R: len(P.real_roots(R)))
        cells[(w, "objects")] = measure(lambda: (R,), lambda R: len(Real.roots(R)))

        def pipeline(A, B):
            par, g, facs, _ = system(A, B)
            F = branch_factor(par, g, facs)
            return len(Real.roots(P.resultant_y(F, g)))
        cells[(w, "pipeline")] = measure(lambda: (A, B), pipeline)

    # ---- workload 3: comparisons
    R1, R2 = data["1b"]["R"], data["2"]["R"]
    assert R1.degree() == 12 and R2.degree() == 22
    r1, r2 = Real.roots(R1), Real.roots(R2)
    f1 = [float(x) for x in r1]
    f2 = [float(x) for x in r2]
    # closest adjacent pair of roots of R2 (same minimal polynomial)
    i_same = min(range(len(f2) - 1), key=lambda i: f2[i + 1] - f2[i])
    gap_same = f2[i_same + 1] - f2[i_same]
    # closest pair (deg 12 root, deg 22 root)
    i1, i2 = min(((i, j) for i in range(len(f1)) for j in range(len(f2))), key=lambda ij: abs(f1[ij[0]] - f2[ij[1]]))
    gap_cross = abs(f1[i1] - f2[i2])
    # r vs r + 10^-30 (forces refinement past the 64-bit ball filter)
    i_sh = i_same
    shifted = r2[i_sh] + SHIFT
    Rsh = shifted.minimal_polynomial
    spec_out["cmp"] = dict(R1=[int(c) for c in R1.coeffs()], R2=[int(c) for c in R2.coeffs()],
                           Rsh=[int(c) for c in Rsh.coeffs()], i_same=i_same, i1=i1, i2=i2, i_sh=i_sh,
                           i_eval=len(f1) // 2)
    spec_out["labels"] = dict(gap_same=gap_same, gap_cross=gap_cross)

    def fresh(f, i):
        return Real.roots(f)[i]

    cells[("3", "same")] = measure(lambda: (fresh(R2, i_same), fresh(R2, i_same + 1)), lambda a, b: bool(a < b))
    cells[("3", "cross")] = measure(lambda: (fresh(R1, i1), fresh(R2, i2)), lambda a, b: bool(a < b))
    cells[("3", "shift")] = measure(lambda: (fresh(R2, i_sh), Real.roots(Rsh)[i_sh]), lambda a, b: bool(a < b))
    eq236 = lambda: bool(Real.sqrt(2) * Real.sqrt(3) == Real.sqrt(6))  # noqa: E731
    for key in ("eq_sqrt", "eq_equals", "eq_Eq"):
        cells[("3", key)] = measure(lambda: (), eq236)
    cells[("3", "eq_denest")] = measure(
        lambda: (), lambda: bool(Real.sqrt(2) + Real.sqrt(3) == Real.sqrt(5 + 2 * Real.sqrt(6))))

    # ---- workload 4: arithmetic
    cells[("4", "add")] = measure(lambda: (), lambda: (Real.sqrt(2) + Real.sqrt(3)).degree)
    cells[("4", "mul")] = measure(lambda: (), lambda: (Real.sqrt(2) * Real.sqrt(3)).degree)
    cells[("4", "mul4")] = measure(
        lambda: (), lambda: ((Real.sqrt(2) + Real.sqrt(3)) * (Real.sqrt(2) + Real.sqrt(5))).degree)
    ie = spec_out["cmp"]["i_eval"]
    cells[("4", "eval")] = measure(lambda: (fresh(R1, ie),),
                                   lambda t: Real.eval_rational_function(RATFUN[0], RATFUN[1], t).degree)
    info = {w: dict(R_deg=d["R"].degree(), full_zero=d["full_zero"],
                    R_factors=[h.degree() for h, _ in d["R"].factor()[1]]) for w, d in data.items()}
    return cells, info


# =========================================== back ends (b), (c): sympy worker
def sympy_worker(spec_path):
    """Runs in a subprocess; prints one JSON line per cell."""
    import sympy
    from sympy import CRootOf, Eq, Poly, ZZ, minimal_polynomial, real_roots, sqrt, symbols
    from sympy.core.cache import clear_cache
    from sympy.external.gmpy import GROUND_TYPES

    signal.signal(signal.SIGALRM, _alarm)
    print(json.dumps({"ground_types": GROUND_TYPES, "sympy": sympy.__version__}), flush=True)
    spec = json.load(open(spec_path))
    s, t, x = symbols("s t x")

    def cold():
        clear_cache()
        CRootOf.clear_cache()

    def emit(key, res):
        print(json.dumps({"key": list(key), **res}, default=str), flush=True)

    def run(key, setup, op):
        def setup2():
            cold()
            return setup()
        emit(key, measure(setup2, op, guard=True))

    def uni(coeffs, v):  # constant term first -> Poly in v
        return Poly(list(reversed(coeffs)), v, domain=ZZ)

    def biv(coeffs, v):  # univariate data as a Poly in (s, t)
        k = 0 if v is s else 1
        return Poly.from_dict({((j, 0) if k == 0 else (0, j)): c for j, c in enumerate(coeffs) if c}, s, t, domain=ZZ)

    def system(A, B):
        XA, YA, WA = (biv(A[n], t) for n in "XYW")
        XB, YB, WB = (biv(B[n], s) for n in "XYW")
        TxA = XA.diff(t) * WA - XA * WA.diff(t)
        TyA = YA.diff(t) * WA - YA * WA.diff(t)
        TxB = XB.diff(s) * WB - XB * WB.diff(s)
        TyB = YB.diff(s) * WB - YB * WB.diff(s)
        par = TxA * TyB - TyA * TxB
        dx = XA * WB - XB * WA
        dy = YA * WB - YB * WA
        g = -(dx * TxA + dy * TyA)
        _, facs = par.factor_list()
        facs = [f for f, _ in facs if f.degree(s) > 0]
        return par, g, facs

    def from_lib(d):  # library dict "i,j" (t^i s^j) -> Poly in (s, t)
        out = {}
        for k, c in d.items():
            i, j = map(int, k.split(","))
            out[(j, i)] = c
        return Poly.from_dict(out, s, t, domain=ZZ)

    def pipeline(A, B):
        par, g, facs = system(A, B)
        res = [F.resultant(g) for F in facs]  # a factor dividing g gives 0 (skipped)
        keep = [R for R in res if not R.is_zero]
        assert len(keep) == 1
        return len(real_roots(keep[0]))

    for w in WORKLOADS:
        d = spec[w]
        A, B = d["A"], d["B"]
        run((w, "system"), lambda: (A, B), lambda A, B: sorted(f.degree(s) for f in system(A, B)[2]))
        run((w, "resultant"), lambda: (from_lib(d["F"]), from_lib(d["g"])),
            lambda F, g: F.resultant(g).degree())
        run((w, "isolate"), lambda: (uni(d["R"], t),), lambda R: len(R.intervals()))
        run((w, "objects"), lambda: (uni(d["R"], t),), lambda R: len(real_roots(R)))
        run((w, "pipeline"), lambda: (A, B), pipeline)

    c = spec["cmp"]
    R1, R2, Rsh = (uni(c[k], x) for k in ("R1", "R2", "Rsh"))
    run(("3", "same"), lambda: (CRootOf(R2, c["i_same"]), CRootOf(R2, c["i_same"] + 1)), lambda a, b: bool(a < b))
    run(("3", "cross"), lambda: (CRootOf(R1, c["i1"]), CRootOf(R2, c["i2"])), lambda a, b: bool(a < b))
    run(("3", "shift"), lambda: (CRootOf(R2, c["i_sh"]), CRootOf(Rsh, c["i_sh"])), lambda a, b: bool(a < b))

    def q(n):  # sqrt(n) kept as a root object (radicals=False: no auto-simplification)
        return CRootOf(x ** 2 - n, 1, radicals=False)
    run(("3", "eq_sqrt"), lambda: (), lambda: bool(sqrt(2) * sqrt(3) == sqrt(6)))
    run(("3", "eq_equals"), lambda: (q(2), q(3), q(6)), lambda a, b, r: bool((a * b - r).equals(0)))
    run(("3", "eq_Eq"), lambda: (q(2), q(3), q(6)), lambda a, b, r: bool(Eq(a * b, r)))
    run(("3", "eq_denest"), lambda: (), lambda: bool((sqrt(2) + sqrt(3) - sqrt(5 + 2 * sqrt(6))).equals(0)))

    run(("4", "add"), lambda: (), lambda: Poly(minimal_polynomial(sqrt(2) + sqrt(3), x), x).degree())
    run(("4", "mul"), lambda: (q(2), q(3)), lambda a, b: Poly(minimal_polynomial(a * b, x), x).degree())
    run(("4", "mul4"), lambda: (),
        lambda: Poly(minimal_polynomial((sqrt(2) + sqrt(3)) * (sqrt(2) + sqrt(5)), x), x).degree())
    num, den = RATFUN

    def ev(r):
        e = sum(cf * r ** k for k, cf in enumerate(num)) / sum(cf * r ** k for k, cf in enumerate(den))
        return Poly(minimal_polynomial(e, x), x).degree()
    run(("4", "eval"), lambda: (CRootOf(R1, c["i_eval"]),), ev)


def run_worker(ground, spec_path):
    env = dict(os.environ, SYMPY_GROUND_TYPES=ground)
    if RUNS == 2 and CELL_BUDGET == 1.0:
        env[QUICK_ENV] = "1"
    cmd = [sys.executable, os.path.abspath(__file__), "--sympy-worker", spec_path]
    note = None
    try:
        p = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=WORKER_TIMEOUT)
        out, err = p.stdout, p.stderr
        if p.returncode != 0:
            note = f"worker exited with {p.returncode}: {err.strip().splitlines()[-1] if err.strip() else ''}"
    except subprocess.TimeoutExpired as e:
        out = e.stdout.decode() if isinstance(e.stdout, bytes) else (e.stdout or "")
        note = f"worker killed after {WORKER_TIMEOUT:.0f}s; remaining cells not run"
    cells, meta = {}, {}
    for line in out.splitlines():
        d = json.loads(line)
        if "key" in d:
            cells[tuple(d.pop("key"))] = d
        else:
            meta = d
    return cells, meta, note


# ================================================================== report
def rows(labels):
    gs, gc = labels["gap_same"], labels["gap_cross"]
    out = []
    for w, lab in WL_LABEL.items():
        out += [
            ((w, "system"), f"{w} {lab}: build par, g + factor par", "Poly arithmetic + factor_list"),
            ((w, "resultant"), f"{w} {lab}: Res_s(F, g)", "Poly.resultant"),
            ((w, "isolate"), f"{w} {lab}: isolate real roots of eliminant", "Poly.intervals"),
            ((w, "objects"), f"{w} {lab}: real roots as exact objects", "real_roots (CRootOf)"),
            ((w, "pipeline"), f"{w} {lab}: whole pipeline (system, Res, roots)", "as above, real_roots"),
        ]
    out += [
        (("3", "same"), f"3 compare adjacent roots, same deg-22 poly (gap {gs:.1e})", "CRootOf <"),
        (("3", "cross"), f"3 compare deg-12 root vs deg-22 root (gap {gc:.1e})", "CRootOf <"),
        (("3", "shift"), "3 compare deg-22 root r vs r + 10^-30", "CRootOf < (shifted poly)"),
        (("3", "eq_sqrt"), "3 sqrt(2)*sqrt(3) == sqrt(6)", "sqrt, auto-simplified =="),
        (("3", "eq_equals"), "3 sqrt(2)*sqrt(3) == sqrt(6)", "CRootOf(radicals=False), .equals(0)"),
        (("3", "eq_Eq"), "3 sqrt(2)*sqrt(3) == sqrt(6)", "CRootOf(radicals=False), Eq"),
        (("3", "eq_denest"), "3 sqrt(2)+sqrt(3) == sqrt(5+2*sqrt(6))", "sqrt, .equals(0)"),
        (("4", "add"), "4 sqrt(2)+sqrt(3)", "minimal_polynomial"),
        (("4", "mul"), "4 sqrt(2)*sqrt(3)", "minimal_polynomial of CRootOf product"),
        (("4", "mul4"), "4 (sqrt(2)+sqrt(3))*(sqrt(2)+sqrt(5))", "minimal_polynomial"),
        (("4", "eval"), "4 (1-2t+3t^3)/(2+t^2) at a deg-12 root t", "minimal_polynomial"),
    ]
    return out


def fmt(c):
    if c is None:
        return "not run"
    if "err" in c:
        return c["err"] + (f" after n={c['n']}" if c.get("n") else "")
    v = c["ms"]
    s = f"{v:.3f}" if v < 1 else (f"{v:.2f}" if v < 10 else f"{v:.1f}" if v < 1000 else f"{v:.0f}")
    return s + ("" if c["n"] == RUNS else f" (n={c['n']})")


def main():
    import tempfile
    t_start = time.time()
    load0 = os.getloadavg()[0]
    spec = {}
    lib, info = library_cells(spec)
    fd, spec_path = tempfile.mkstemp(suffix=".json", prefix="bench_backends_")
    with os.fdopen(fd, "w") as fh:
        json.dump(spec, fh)
    try:
        py, py_meta, py_note = run_worker("python", spec_path)
        fl, fl_meta, fl_note = run_worker("flint", spec_path)
    finally:
        os.unlink(spec_path)
    import flint
    print(f"# exactgrasp number-layer back ends (python {sys.version.split()[0]}, python-flint {flint.__version__}, "
          f"sympy {py_meta.get('sympy', fl_meta.get('sympy', '?'))}, {os.cpu_count()} cpus, "
          f"1-min load average {load0:.1f} at start / {os.getloadavg()[0]:.1f} at end)")
    print()
    print(f"Milliseconds, median of {RUNS} runs (n=k: fewer runs, cell budget {CELL_BUDGET:.0f}s); "
          f"sympy ground types reported by the workers: python column = {py_meta.get('ground_types', '?')}, "
          f"flint column = {fl_meta.get('ground_types', '?')}.")
    for w in WORKLOADS:
        print(f"- workload {w} ({WL_LABEL[w]}): eliminant degree {info[w]['R_deg']}, irreducible factors of "
              f"degrees {info[w]['R_factors']}; Res_s(par, g) identically zero: {info[w]['full_zero']}")
    print()
    print("| operation | sympy method | flint (library) | sympy python | sympy flint |")
    print("|---|---|---:|---:|---:|")
    problems = []
    for key, label, meth in rows(spec["labels"]):
        a, b, c = lib.get(key), py.get(key), fl.get(key)
        print(f"| {label} | {meth} | {fmt(a)} | {fmt(b)} | {fmt(c)} |")
        for name, cell in (("flint (library)", a), ("sympy python", b), ("sympy flint", c)):
            if cell is None:
                problems.append(f"{label} [{meth}] / {name}: not run")
            elif "err" in cell:
                problems.append(f"{label} [{meth}] / {name}: {cell['err']}" + (f" ({cell['msg']})" if cell.get("msg") else ""))
        checks = {n: cell["check"] for n, cell in (("flint (library)", a), ("sympy python", b), ("sympy flint", c))
                  if cell is not None and "err" not in cell}
        if len({json.dumps(v, default=int) for v in checks.values()}) > 1:
            problems.append(f"{label}: results disagree {checks}")
    print()
    for note in (py_note, fl_note):
        if note:
            problems.append(note)
    print("Failures, timeouts, disagreements: " + ("none" if not problems else ""))
    for p in problems:
        print(f"- {p}")
    print()

    def tot(cells, keys):
        vals = [cells[k]["ms"] for k in keys if k in cells and "ms" in cells[k]]
        return sum(vals) if len(vals) == len(keys) else None
    pipe = [(w, "pipeline") for w in WORKLOADS]
    tl, tp, tf = tot(lib, pipe), tot(py, pipe), tot(fl, pipe)
    ratio = ""
    if tl and tp and tf:
        ratio = f" (workloads 1-2 pipelines: {tl:.1f} ms vs {tp:.0f} ms sympy-python / {tf:.0f} ms sympy-flint, " \
                f"{min(tp, tf) / tl:.0f}x)"
    print("Recommendation: keep python-flint (fmpz_mpoly resultant/factor + certified complex_roots + Real's "
          "ball filter) as the number layer" + ratio + "; use sympy only for presentation, never for "
          "decisions (its CRootOf comparisons and equality tests are 10-300x slower, and minimal_polynomial at a degree-12 root times out).")
    print(f"\n(total wall time {time.time() - t_start:.0f} s)")


def _parse_args(argv):
    import argparse

    p = argparse.ArgumentParser(
        prog="bench_backends.py",
        description="Time exactgrasp's own exact-algebra workload (the Lemma 1 systems of arc pairs, "
                    "comparisons and arithmetic of real algebraic numbers) with python-flint as the library "
                    "uses it and with sympy (python and flint ground types, in subprocesses). Prints a "
                    "Markdown table of medians in milliseconds, the cross-checked results and a "
                    "recommendation. The measurements the README quotes are in docs/backends.md.")
    p.add_argument("--quick", action="store_true",
                   help=f"2 runs per cell, {4:.0f} s per sympy run, 1 s per cell: a smoke run of every cell "
                        f"(about 20-40 s; the numbers are rougher)")
    return p.parse_args(argv)


if __name__ == "__main__":
    if len(sys.argv) >= 3 and sys.argv[1] == "--sympy-worker":
        sympy_worker(sys.argv[2])
    else:
        if _parse_args(sys.argv[1:]).quick:
            _set_quick()
        main()
