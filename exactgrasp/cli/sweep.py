"""``exactgrasp sweep``: CLI tasks over a catalogue of parts on a Dask cluster (docs/sweep.md)."""
from __future__ import annotations

from . import output, progress
from .options import UsageError, check_plot_target, parse_mu_option
from .output import json_text

#: the time limit of one task when --timeout is not given (seconds)
DEFAULT_TIMEOUT = 300.0


def _parse_list(text, what):
    items = [t.strip() for t in text.split(",")]
    if not text.strip() or any(not t for t in items):
        raise UsageError(f"--{what} {text}: give a comma-separated list without empty items")
    return items


def _parse_tasks(text):
    from ..sweep.tasks import TASKS

    tasks = _parse_list(text, "tasks")
    bad = [t for t in tasks if t not in TASKS]
    if bad:
        raise UsageError(f"--tasks {text}: unknown task {bad[0]!r} (tasks: {', '.join(TASKS)})")
    return list(dict.fromkeys(tasks))


def _parse_mus(text):
    mus = []
    for item in _parse_list(text, "mu"):
        mu = parse_mu_option(item)
        if mu not in mus:
            mus.append(mu)
    return mus


def _need_extra():
    missing = []
    for mod in ("dask", "distributed", "pyarrow"):
        try:
            __import__(mod)
        except ImportError:
            missing.append(mod)
    if missing:
        raise UsageError(f"exactgrasp sweep needs {', '.join(missing)}: install the sweep extra "
                         f"(pip install \".[sweep]\")")


def sweep_report(summary, out_path, n_parts, mus, tasks) -> dict:
    """The JSON of ``sweep --json``: what was asked, what was run, where it went."""
    return {"output": str(out_path), "parts": n_parts, "mu": [str(m) for m in mus], "tasks": list(tasks),
            "rows": n_parts * len(mus) * len(tasks), "skipped": summary.skipped, "duplicates": summary.duplicates,
            "ran": summary.done, "status": dict(summary.written), "files": summary.files,
            "seconds": round(summary.seconds, 3)}


def sweep_text(rep) -> str:
    st = rep["status"]
    lines = [f"sweep: {rep['parts']} part{'s' if rep['parts'] != 1 else ''} x {len(rep['mu'])} mu x "
             f"{len(rep['tasks'])} task{'s' if len(rep['tasks']) != 1 else ''} = {rep['rows']} rows "
             f"(mu: {', '.join(rep['mu'])}; tasks: {', '.join(rep['tasks'])})"]
    if rep["duplicates"]:
        lines.append(f"{rep['duplicates']} duplicate part{'s' if rep['duplicates'] != 1 else ''} (same file name "
                     f"and bytes as an earlier one) run once")
    if rep["skipped"]:
        lines.append(f"{rep['skipped']} rows already in {rep['output']}: skipped")
    if rep["ran"] == 0:
        lines.append(f"nothing to run: every row is in {rep['output']}")
        return "\n".join(lines)
    lines.append(f"ran {rep['ran']} rows in {rep['seconds']:.1f} s: {st['ok']} ok, {st['error']} error, "
                 f"{st['timeout']} timeout")
    files = f"{rep['files']} new file{'s' if rep['files'] != 1 else ''}"
    lines.append(output.written_line("rows", rep["output"]) + f" ({files})")
    return "\n".join(lines)


def _cmd_sweep(args, out):
    mus = _parse_mus(args.mu)
    tasks = _parse_tasks(args.tasks)
    if args.timeout is not None and not args.timeout > 0:
        raise UsageError(f"--timeout {args.timeout:g}: must be a positive number of seconds")
    if args.workers is not None and args.workers < 1:
        raise UsageError(f"--workers {args.workers}: must be at least 1")
    fmt = check_plot_target(args.plot) if args.plot else None
    _need_extra()
    from ..sweep.catalogue import resolve_catalogue
    from ..sweep.runner import run_sweep
    from ..sweep.store import ResultStore

    ResultStore(args.output)  # refuse a bad output path before any work
    progress.stage("reading the catalogue")
    entries = resolve_catalogue(args.catalogue)
    progress.stage("sweep")

    def on_progress(s):
        done = s.done
        progress.update(f"{done}/{s.total} rows ({s.written['error']} error, {s.written['timeout']} timeout)",
                        done / s.total if s.total else 1.0)

    timeout = DEFAULT_TIMEOUT if args.timeout is None else args.timeout
    summary = run_sweep(entries, mus, tasks, args.output, workers=args.workers, scheduler=args.scheduler,
                        timeout=timeout, on_progress=on_progress)
    rep = sweep_report(summary, args.output, len(entries) - summary.duplicates, mus, tasks)
    text = sweep_text(rep) + "\n"
    if args.plot:
        from ..sweep.plot import plot_sweep
        from ..sweep.store import read_rows

        progress.stage("plotting")
        import io
        buf = io.BytesIO()
        title = f"sweep: {rep['parts']} parts, \u03bc in {{{', '.join(rep['mu'])}}}"
        plot_sweep(read_rows(args.output), buf, title=title, format=fmt)
        output.atomic_write(args.plot, buf.getvalue())
        rep["plot"] = args.plot
        text += output.written_line("plot", args.plot) + "\n"
    out.write(json_text(rep) if args.json else text)
    return 0


def register(sub):
    from ..sweep.tasks import TASKS

    s = sub.add_parser("sweep", help="run tasks over a catalogue of parts on a Dask cluster, rows to Parquet",
                       description="Run grasp, frictional, bounds, plan and dual over every part of a catalogue "
                                   "and every mu, on a Dask cluster (local over all cores by default), writing "
                                   "one row per (part, mu, task) to a Parquet dataset as results finish. A rerun "
                                   "skips the rows already written. Needs the sweep extra (dask, distributed, "
                                   "pyarrow). See docs/sweep.md.")
    s.add_argument("catalogue", metavar="CATALOGUE", nargs="+",
                   help="a folder or glob of part files (and drawings), a part file or built-in name, or a "
                        "generator spec such as random:polygon:n=6:count=100:seed=1")
    s.add_argument("--mu", metavar="LIST", default="0",
                   help="comma-separated exact friction coefficients, e.g. 0,1/10,1/4 (default 0); at mu = 0 "
                        "grasp and plan are the zero-friction ones, above it the deterministic ones (reading path)")
    s.add_argument("--tasks", metavar="LIST", default=",".join(TASKS),
                   help=f"comma-separated tasks from {', '.join(TASKS)} (default: all)")
    s.add_argument("-o", "--output", metavar="OUT.parquet", required=True,
                   help="the dataset directory the rows go to (created; a rerun adds only missing rows)")
    where = s.add_mutually_exclusive_group()
    where.add_argument("--workers", metavar="N", type=int,
                       help="local cluster with N worker processes (default: one per core)")
    where.add_argument("--scheduler", metavar="ADDRESS",
                       help="run on an existing Dask cluster, e.g. tcp://10.0.0.5:8786 (its workers need exactgrasp)")
    s.add_argument("--timeout", metavar="S", type=float,
                   help=f"time limit of one task in seconds (default {DEFAULT_TIMEOUT:g}); a task over it is "
                        f"killed and gives a timeout row")
    s.add_argument("--plot", metavar="FILE", help="write summary plots of the whole dataset: plan-length "
                                                 "histogram, mu1/mu2 scatter (e.g. sweep.png)")
    s.add_argument("--json", action="store_true", help="print the summary as JSON")
    s.set_defaults(func=_cmd_sweep, in_process=True)
