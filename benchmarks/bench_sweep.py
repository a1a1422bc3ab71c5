#!/usr/bin/env python3
"""exactgrasp sweep against a shell loop of CLI calls doing the same work.

The catalogue is a seeded random family written to a folder of part files;
the work is every (part, mu, task).  The shell loop is one bash script of
``python -m exactgrasp TASK PART ... --json > /dev/null`` lines (run one after
another, as a loop in a shell does: an interpreter start per task); the sweep
is ``exactgrasp sweep FOLDER ... --workers N`` (a local Dask cluster, the
library imported once per worker, a forked child per task).  Both wall times
include everything (the sweep's cluster start-up too).

Usage: python benchmarks/bench_sweep.py [--count 30] [--workers 2] [--mu 0,1/4] [--tasks grasp,bounds,plan]
"""
from __future__ import annotations

import argparse
import os
import shlex
import subprocess
import sys
import tempfile
import time
from fractions import Fraction
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from exactgrasp.sweep.families import parse_generator_spec, part_bytes  # noqa: E402
from exactgrasp.sweep.tasks import task_argv  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--spec", default="random:polygon:n=8:seed=1")
    ap.add_argument("--count", type=int, default=30)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--mu", default="0,1/4")
    ap.add_argument("--tasks", default="grasp,bounds,plan")
    a = ap.parse_args(argv)
    spec = parse_generator_spec(f"{a.spec}:count={a.count}")
    mus = [Fraction(m) for m in a.mu.split(",")]
    tasks = a.tasks.split(",")
    env = dict(os.environ, PYTHONPATH=str(ROOT), EXACTGRASP_PROGRESS="off")
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp) / "parts"
        folder.mkdir()
        for i in range(spec.count):
            (folder / f"{spec.label(i)}.json").write_bytes(part_bytes(spec.part(i)))
        lines = ["set -e"]
        for f in sorted(folder.iterdir()):
            for mu in mus:
                for t in tasks:
                    lines.append(" ".join(shlex.quote(x) for x in
                                          [sys.executable, "-m", "exactgrasp", *task_argv(t, str(f), mu)])
                                 + " > /dev/null")
        script = Path(tmp) / "loop.sh"
        script.write_text("\n".join(lines) + "\n")
        n = len(lines) - 1
        t0 = time.perf_counter()
        subprocess.run(["bash", str(script)], check=True, env=env)
        t_loop = time.perf_counter() - t0
        t0 = time.perf_counter()
        r = subprocess.run([sys.executable, "-m", "exactgrasp", "sweep", str(folder), "--mu", a.mu, "--tasks", a.tasks,
                            "-o", str(Path(tmp) / "out.parquet"), "--workers", str(a.workers)],
                           check=True, env=env, capture_output=True, text=True)
        t_sweep = time.perf_counter() - t0
    print(f"{spec.count} parts x {len(mus)} mu x {len(tasks)} tasks = {n} CLI calls")
    print(f"shell loop of CLI calls: {t_loop:.1f} s ({t_loop / n * 1000:.0f} ms per call)")
    print(f"exactgrasp sweep --workers {a.workers}: {t_sweep:.1f} s (cluster start-up included)")
    print(f"speed-up: {t_loop / t_sweep:.1f}x")
    print(r.stdout.strip().splitlines()[-2])


if __name__ == "__main__":
    main()
