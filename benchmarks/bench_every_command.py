"""Survey: every documented input family through every command, timed.

The aim ("curvature everywhere"): no documented input may be
pathologically slow; the aim is every command under 10 s on each family.
This script writes each family's part file to a temporary directory, runs
``python -m exactgrasp COMMAND PART ... --json`` in a fresh subprocess (one
process per cell, so caches do not carry over), with a per-cell timeout,
and prints a markdown table of CPU times (``T/O`` past the CPU limit;
``exit N`` for a refusal, which is a legitimate answer for some cells, e.g.
``symmetral`` on a part it does not cover).  It also reports the longest
exact form (a JSON string value holding ``root(``, ``atan2(`` or
``sqrt(``) each cell printed, because every printed exact value must parse
back within the part/expression limits (exactgrasp/parts/expr.py).

    python3 benchmarks/bench_every_command.py                 # all cells, CPU limit 60 s each
    python3 benchmarks/bench_every_command.py --timeout 20 --only arch --commands plan-det-path
    python3 benchmarks/bench_every_command.py --json OUT.json --forms FORMS.json

The families are the documented ones (docs/part-files.md, benchmarks/README.md):
regular polygons with r = sqrt(2), a part translated by an algebraic
vector, a cubic Bezier arch over a wedge, a quartic bowl, the quartic
y = t^4 - t^2, a half ellipse with a square-root vertex, a D shape (a
circle's half facing a parabola) and mixed circular arcs with a cubic.
``PARTS`` and ``COMMANDS`` below are imported by
tests/test_bench_every_command.py.
"""
from __future__ import annotations

import argparse
import json
import os
import resource
import signal
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

_QUARTERS = [{"center": [0, 0], "from": [0, -1], "to": [1, 0]}, {"center": [0, 0], "from": [1, 0], "to": [0, 1]}]

PARTS = {
    "12-gon r=sqrt(2)": {"regular_polygon": {"n": 12, "r": "sqrt(2)"}},
    "8-gon r=sqrt(2)": {"regular_polygon": {"n": 8, "r": "sqrt(2)"}},
    "translated quad": {"polygon": [["sqrt(2)", "1/3"], ["3+sqrt(2)", "1/3"], ["2+sqrt(2)", "2+sqrt(3)"],
                                    ["sqrt(2)", "1+sqrt(3)"]]},
    "arch over wedge": {"curves": [{"x": "-2*(1-t)**3 - 3*(1-t)**2*t + 3*(1-t)*t**2 + 2*t**3",
                                    "y": "9*t*(1-t)", "t": [0, 1]}],
                        "polygon": [[-2, 0], [0, -2], [2, 0]]},
    "quartic bowl": {"curves": [{"x": "t", "y": "t**4", "t": [-1, 1]}], "points": [[-1, 1], [1, 1]]},
    "quartic t^4-t^2": {"curves": [{"x": "t", "y": "t**4 - t**2", "t": [-2, 2]}]},
    "half ellipse sqrt vertex": {"curves": [{"x": "3*(1 - t**2)/(1 + t**2)", "y": "4*t/(1 + t**2)", "t": [-1, 1]}],
                                 "points": [["-sqrt(2)", "0"]]},
    "D shape (circle/parabola)": {"arcs": _QUARTERS, "curves": [{"x": "t**2 - 1", "y": "t", "t": [-1, 1]}]},
    "mixed arcs + cubic": {"points": [["4", "0"], ["0", "-7/2"]],
                           "arcs": [{"center": ["0", "0"], "from": ["-2", "2"], "to": ["-2", "-2"]}],
                           "curves": [{"x": "-2*(1-t)**3 + 3*t*(1-t)**2*(-1) + 3*t**2*(1-t)*(1) + 2*t**3",
                                       "y": "2*(1-t)**3 + 3*t*(1-t)**2*(5/2) + 3*t**2*(1-t)*(7/3) + 2*t**3",
                                       "t": [0, 1]}]},
}

MU = "1/4"

#: name -> argv after the part (``--json`` is appended)
COMMANDS = {
    "grasp": ["grasp"],
    "frictional": ["frictional", "--mu", MU],
    "bounds": ["bounds"],
    "plan-zero": ["plan"],
    "plan-det-path": ["plan", "--model", "deterministic", "--mu", MU],
    "plan-det-literal": ["plan", "--model", "deterministic", "--mu", MU, "--reading", "literal"],
    "plan-nondet": ["plan", "--model", "nondeterministic", "--mu", MU],
    "dual": ["dual", "--mu", MU, "--budget", "50"],
    "symmetral": ["symmetral"],
    "critical": ["critical", "--model", "deterministic"],
    "critical-wedge": ["critical", "--model", "nondeterministic", "--reading", "wedge"],
}

_MARKERS = ("root(", "atan2(", "sqrt(")


def exact_forms(obj):
    """Every JSON string value in ``obj`` that holds an exact form."""
    if isinstance(obj, str):
        if any(m in obj for m in _MARKERS):
            yield obj
    elif isinstance(obj, dict):
        for v in obj.values():
            yield from exact_forms(v)
    elif isinstance(obj, list):
        for v in obj:
            yield from exact_forms(v)


def _children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run_cell(part_path, argv, timeout, tmp, root=ROOT):
    """(CPU seconds, status, stdout) of one command in a fresh interpreter.

    The time is the CPU time of the command's processes (user + system,
    ``getrusage(RUSAGE_CHILDREN)``), not wall time: the machine this runs
    on may be shared, and CPU time does not depend on its load.  The
    timeout is a CPU limit (``RLIMIT_CPU``, inherited by the worker process
    the CLI starts), with a wall-clock backstop of 60 times it (the whole process group
    is ended then)."""
    cmd = [sys.executable, "-m", "exactgrasp", argv[0], part_path] + argv[1:] + ["--json"]
    if argv[0] == "symmetral":
        cmd += ["-o", os.path.join(tmp, "sym.json")]
    if argv[0] == "dual":
        cmd += ["-o", os.path.join(tmp, "dual.json")]
    env = dict(os.environ, PYTHONPATH=root)
    lim = max(1, int(timeout + 0.999))

    def limit():
        # the soft limit only: a command with its own CPU budget (dual --budget) may still set its own
        resource.setrlimit(resource.RLIMIT_CPU, (lim, resource.getrlimit(resource.RLIMIT_CPU)[1]))
    c0 = _children_cpu()
    # a session of its own, so that a timeout ends the CLI's worker process too
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env, cwd=tmp,
                            preexec_fn=limit, start_new_session=True)
    try:
        out, err = proc.communicate(timeout=60 * timeout)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.communicate()
        return _children_cpu() - c0, "T/O", ""
    p = subprocess.CompletedProcess(cmd, proc.returncode, out, err)
    dt = _children_cpu() - c0
    if dt >= timeout or p.returncode in (-signal.SIGXCPU, -signal.SIGKILL, 128 + signal.SIGXCPU):
        return dt, "T/O", ""
    if p.returncode != 0:
        line = (p.stderr.strip().splitlines() or [""])[-1]
        return dt, f"exit {p.returncode}: {line[:100]}", p.stdout
    return dt, "ok", p.stdout


def survey(parts, commands, timeout, progress=print, root=ROOT):
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for pname in parts:
            path = os.path.join(tmp, "part.json")
            with open(path, "w") as f:
                json.dump(PARTS[pname], f)
            for cname in commands:
                dt, status, out = run_cell(path, COMMANDS[cname], timeout, tmp, root)
                forms = []
                if status == "ok":
                    try:
                        forms = list(exact_forms(json.loads(out)))
                    except ValueError:
                        status = "bad JSON"
                longest = max(forms, key=len) if forms else ""
                rows.append({"part": pname, "command": cname, "seconds": round(dt, 2), "status": status,
                             "longest_form_chars": len(longest), "longest_form": longest})
                progress(f"  {pname:28s} {cname:17s} {dt:7.2f} s  {status[:60]}  (longest form {len(longest)})")
    return rows


def table(rows, parts, commands, timeout):
    head = "| part | " + " | ".join(commands) + " |"
    out = [head, "|---" * (len(commands) + 1) + "|"]
    cell = {(r["part"], r["command"]): r for r in rows}
    for p in parts:
        vals = []
        for c in commands:
            r = cell.get((p, c))
            if r is None:
                vals.append("")
            elif r["status"] == "ok":
                vals.append(f"{r['seconds']:.1f}")
            elif r["status"] == "T/O":
                vals.append(f"T/O (>{timeout:g})")
            else:
                vals.append(f"{r['seconds']:.1f} ({r['status'].split(':')[0]})")
        out.append(f"| {p} | " + " | ".join(vals) + " |")
    return "\n".join(out)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--timeout", type=float, default=60.0, help="CPU seconds per cell (default 60)")
    ap.add_argument("--only", nargs="*", help="substrings of part names to run")
    ap.add_argument("--commands", nargs="*", help="command names to run (default all)")
    ap.add_argument("--json", help="write the rows (with the longest forms) here")
    ap.add_argument("--root", default=ROOT, help="the exactgrasp checkout to time (default: this one)")
    a = ap.parse_args(argv)
    parts = [p for p in PARTS if not a.only or any(s in p for s in a.only)]
    commands = [c for c in COMMANDS if not a.commands or c in a.commands]
    t0 = time.perf_counter()
    rows = survey(parts, commands, a.timeout, root=a.root)
    print()
    print(table(rows, parts, commands, a.timeout))
    print(f"\nCPU seconds per cell (fresh process each, start-up about 0.5 s included); CPU limit {a.timeout:g} s; "
          f"total {time.perf_counter() - t0:.0f} s; longest printed exact form "
          f"{max((r['longest_form_chars'] for r in rows), default=0)} characters")
    if a.json:
        with open(a.json, "w") as f:
            json.dump(rows, f, indent=1)


if __name__ == "__main__":
    main()
