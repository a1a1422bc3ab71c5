"""The ``exactgrasp`` command line (the top floor: parse, call, print, plot).

Sub-commands::

    exactgrasp grasp PART [--json] [--plot FILE.png] [--model MODEL] [--mu MU] [--reading READING]
    exactgrasp show PART [--plot FILE.png] [--json]
    exactgrasp demo [--out DIR]
    exactgrasp parts

``PART`` is a part file (JSON, CONVENTIONS.md "Part files") or the name of a
built-in part (``exactgrasp parts`` lists them).

Errors a user can cause (every :class:`~exactgrasp.errors.ExactGraspError`,
unreadable or unwritable files) become one line on stderr,
``exactgrasp: error: <message>``, and exit status 2; no traceback.  Output
files are written only after every computation has succeeded, each through
a temporary file in the target directory that is renamed into place, so a
failed run never leaves a partial or stale-looking file behind.  Ctrl-C
exits with status 130 without a message.

Exit status: 0 success, 1 internal error (a bug: please report it), 2 usage or
input error, 130 interrupted.
"""
from __future__ import annotations

import argparse
import io
import json
import os
import sys
import tempfile
from fractions import Fraction

from . import __version__
from .errors import ExactGraspError

__all__ = ["main", "build_parser", "grasp_report", "show_report", "MODELS", "READINGS"]

PROG = "exactgrasp"

#: friction models (CONVENTIONS.md, "Friction"); only "zero" is implemented
MODELS = ("zero", "deterministic", "nondeterministic")
#: readings of each model, default first
READINGS = {"zero": (), "deterministic": ("path", "literal"), "nondeterministic": ("wedge", "interval")}
_NOT_IMPLEMENTED_ISSUE = {"deterministic": 3, "nondeterministic": 3}

DEMO_PARTS = ("pie-40", "rectangle-2x1")
DEFAULT_DEMO_DIR = "exactgrasp-demo"


class UsageError(ExactGraspError):
    """A command-line option that is invalid or not available."""


# ------------------------------------------------------------------ parsing

class _Parser(argparse.ArgumentParser):
    """argparse that raises instead of exiting, so :func:`main` returns."""

    def error(self, message):
        raise _ArgError(self, message)


class _ArgError(Exception):
    def __init__(self, parser, message):
        super().__init__(message)
        self.parser = parser


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(prog=PROG, description="Exact mechanics of parallel-jaw grasping (Rao & Goldberg 1994).",
                epilog="PART is a part file (JSON) or a built-in part name; see 'exactgrasp parts'.")
    p.add_argument("--version", action="version", version=f"{PROG} {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True

    g = sub.add_parser("grasp", help="the grasp function Gamma of a part (steps, ramps, fixed points)",
                       description="Compute the exact grasp function of a part: its steps and ramps over one "
                                   "full turn, with every angle exact and in degrees.")
    g.add_argument("part", metavar="PART", help="part file (JSON) or built-in part name")
    g.add_argument("--json", action="store_true", help="print JSON (CONVENTIONS.md fields) instead of a table")
    g.add_argument("--plot", metavar="FILE", help="write a Figure-2-style plot (format from the extension, e.g. .png)")
    g.add_argument("--model", choices=MODELS, default="zero", help="friction model (default: zero)")
    g.add_argument("--mu", metavar="MU", help="friction coefficient, an exact rational such as 1/4 or 0.25 "
                                              "(ignored by the zero model)")
    g.add_argument("--reading", choices=sorted({r for rs in READINGS.values() for r in rs}),
                   help="reading of the friction model: deterministic: path (default) or literal; "
                        "nondeterministic: wedge (default) or interval")

    s = sub.add_parser("show", help="hull summary and diameter function d(theta) of a part",
                       description="Summarise a part's exact convex hull (vertices, arcs, contact events) and "
                                   "optionally plot it with its diameter function.")
    s.add_argument("part", metavar="PART", help="part file (JSON) or built-in part name")
    s.add_argument("--plot", metavar="FILE", help="write the part and d(theta) plot")
    s.add_argument("--json", action="store_true", help="print the summary as JSON")

    d = sub.add_parser("demo", help="analyse built-in example parts and write plots and JSON",
                       description="Analyse the built-in parts " + " and ".join(DEMO_PARTS) +
                                   ": print their grasp functions and write plots and JSON into a directory.")
    d.add_argument("--out", metavar="DIR", default=DEFAULT_DEMO_DIR,
                   help=f"output directory (default: ./{DEFAULT_DEMO_DIR}; created if missing)")

    sub.add_parser("parts", help="list the built-in part names", description="List the built-in part names.")
    return p


def _parse_mu(text):
    """mu as an exact non-negative rational ("1/4", "0.25" and "1e-3" are
    the rationals they spell; CONVENTIONS.md, "Friction")."""
    if text is None:
        return None
    from .parts.expr import ExprError, parse_number

    try:
        mu = parse_number(text.strip())
    except ExprError as e:
        raise UsageError(f"--mu {text}: {getattr(e, 'reason', e)}") from None
    if not isinstance(mu, (int, Fraction)):
        raise UsageError(f"--mu {text}: mu must be rational (an exact number such as 1/4 or 0.25)")
    if mu < 0:
        raise UsageError(f"--mu {text}: mu must be >= 0")
    return Fraction(mu)


def _check_model(args):
    model = args.model
    if args.reading is not None and args.reading not in READINGS[model]:
        if not READINGS[model]:
            raise UsageError(f"--reading does not apply to --model {model}")
        raise UsageError(f"--reading {args.reading} is not a reading of --model {model} "
                         f"(choose from {', '.join(READINGS[model])})")
    _parse_mu(args.mu)
    if model != "zero":
        raise UsageError(f"--model {model} is not implemented yet (issue {_NOT_IMPLEMENTED_ISSUE[model]})")


def _check_plot_target(path):
    """Fail before any computation when a plot cannot be written there."""
    from .plotting import SUPPORTED_FORMATS

    ext = os.path.splitext(path)[1].lstrip(".").lower()
    if ext and ext not in SUPPORTED_FORMATS:
        raise UsageError(f"{path}: unsupported plot format '.{ext}' (use one of "
                         + ", ".join("." + f for f in SUPPORTED_FORMATS) + ")")
    _check_writable(path)
    return ext or "png"


def _check_writable(path):
    if os.path.isdir(path):
        raise UsageError(f"{path}: is a directory")
    parent = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(parent):
        raise UsageError(f"{path}: directory {parent} does not exist")
    if not os.access(parent, os.W_OK):
        raise UsageError(f"{path}: directory {parent} is not writable")


# ------------------------------------------------------------- computations

def _load(part_arg):
    from .parts.builtin import resolve_part

    return resolve_part(part_arg)


def _analyse(part_arg):
    """(spec, hull, gamma) for a part argument."""
    from . import convex_hull, grasp_function

    spec = _load(part_arg)
    try:
        hull = convex_hull(spec)
        gamma = grasp_function(hull)
    except ExactGraspError as e:
        # name the part in the one-line message (the hull does not know its file)
        where = getattr(spec, "source", None) or part_arg
        if str(where) not in str(e):
            raise ExactGraspError(f"{where}: {e}") from e
        raise
    return spec, hull, gamma


def _part_name(spec, hull):
    return getattr(spec, "name", None) or getattr(hull, "name", None) or "part"


def grasp_report(name, gamma, model="zero") -> dict:
    """The JSON object of ``exactgrasp grasp --json``: CONVENTIONS.md's
    "period_deg" and "pieces", plus "part" and "model"."""
    out = {"part": name, "model": model}
    out.update(gamma.to_json())
    return out


def _exact(v) -> str:
    return str(v)


def _poly_expr(coeffs) -> str:
    """An integer polynomial (constant term first) in part-file syntax."""
    terms = []
    for k in range(len(coeffs) - 1, -1, -1):
        c = int(coeffs[k])
        if c == 0:
            continue
        mono = "" if k == 0 else ("t" if k == 1 else f"t**{k}")
        a = abs(c)
        body = str(a) if not mono else (mono if a == 1 else f"{a}*{mono}")
        if not terms:
            terms.append(("-" if c < 0 else "") + body)
        else:
            terms.append(("- " if c < 0 else "+ ") + body)
    return " ".join(terms) if terms else "0"


def _ratio_expr(num, den) -> str:
    n, d = _poly_expr(num), _poly_expr(den)
    if d == "1":
        return n
    return f"({n})/({d})"


def _measure_deg(start, end) -> float:
    if start == end:
        return 360.0
    return (end - start).degrees()


def show_report(name, hull, gamma, events) -> dict:
    """The JSON object of ``exactgrasp show --json``.

    Fields: "part"; "vertices" (counter-clockwise, each with exact "x", "y"
    strings and "x_float", "y_float"); "arcs" (counter-clockwise pieces of
    rational curves: "x", "y" as part-file expressions in t, exact
    "t_from"/"t_to" and their float end points "from"/"to"); "contact_events"
    (increasing theta: "kind" upper-lower such as "vertex-arc", then
    "start_deg", "end_deg", "start", "end" as for pieces); "stable_deg" and
    "stable" (the fixed points of the zero-friction steps, the local minima
    of d); "period_deg".
    """
    vertices, arcs = [], []
    for item in hull.boundary():
        if item[0] == "vertex":
            x, y = item[1]
            vertices.append({"x": _exact(x), "y": _exact(y), "x_float": float(x), "y_float": float(y)})
        else:
            _, geom, t_from, t_to = item
            a = geom.arc
            arcs.append({
                "x": _ratio_expr(a.X, a.W), "y": _ratio_expr(a.Y, a.W),
                "t_from": _exact(t_from), "t_to": _exact(t_to),
                "from": list(a.point_float(float(t_from))), "to": list(a.point_float(float(t_to))),
            })
    evs = []
    for e in events:
        s = e.start.degrees()
        evs.append({"kind": e.kind, "start_deg": s, "end_deg": s + _measure_deg(e.start, e.end),
                    "start": str(e.start), "end": str(e.end)})
    fixed = sorted({p.fixed for p in gamma.pieces if p.kind == "step"}, key=lambda o: o.degrees())
    return {
        "part": name,
        "vertices": vertices,
        "arcs": arcs,
        "contact_events": evs,
        "stable_deg": [f.degrees() for f in fixed],
        "stable": [str(f) for f in fixed],
        "period_deg": gamma.period_degrees(),
    }


# ---------------------------------------------------------------- printing

def _period_text(gamma):
    per = gamma.period_degrees()
    return "every rotation (a disk)" if per == 0.0 else f"{per:g} deg"


def _table(rows, headers, align):
    widths = [max(len(h), *(len(r[i]) for r in rows)) if rows else len(h) for i, h in enumerate(headers)]

    def fmt(cells):
        out = []
        for c, w, a in zip(cells, widths, align):
            out.append(c.rjust(w) if a == ">" else c.ljust(w))
        return "  ".join(out).rstrip()

    lines = [fmt(headers), fmt(["-" * w for w in widths])]
    lines += [fmt(r) for r in rows]
    return "\n".join(lines)


def grasp_text(name, gamma, model="zero") -> str:
    steps = len(gamma.steps())
    ramps = len(gamma.ramps())
    head = [f"part: {name}",
            f"model: {model} friction" if model == "zero" else f"model: {model}",
            f"{steps} step{'s' if steps != 1 else ''}, {ramps} ramp{'s' if ramps != 1 else ''}, "
            f"period {_period_text(gamma)}",
            "pieces are left-closed, right-open [start, end); angles in degrees (floats, for display) "
            "and exact"]
    rows = []
    for i, p in enumerate(gamma.pieces, 1):
        s = p.start.degrees()
        e = s + p.measure_degrees()
        rows.append([str(i), p.kind, f"{s:.4f}", f"{e:.4f}",
                     "-" if p.fixed is None else f"{p.fixed.degrees():.4f}",
                     str(p.start), "-" if p.fixed is None else str(p.fixed)])
    table = _table(rows, ["#", "kind", "start deg", "end deg", "fixed deg", "start (exact)", "fixed (exact)"],
                   [">", "<", ">", ">", ">", "<", "<"])
    return "\n".join(head) + "\n\n" + table


def show_text(report) -> str:
    lines = [f"part: {report['part']}"]
    v = report["vertices"]
    na = len(report["arcs"])
    lines.append(f"hull: {len(v)} vertices, {na} arc piece{'s' if na != 1 else ''} (counter-clockwise)")
    if v:
        lines.append("")
        lines.append(_table([[str(i), f"{p['x_float']:.6g}", f"{p['y_float']:.6g}", p["x"], p["y"]]
                             for i, p in enumerate(v, 1)],
                            ["vertex", "x", "y", "x (exact)", "y (exact)"], [">", ">", ">", "<", "<"]))
    if report["arcs"]:
        lines.append("")
        rows = []
        for i, a in enumerate(report["arcs"], 1):
            rows.append([str(i), f"({a['from'][0]:.4g}, {a['from'][1]:.4g})", f"({a['to'][0]:.4g}, {a['to'][1]:.4g})",
                         f"[{a['t_from']}, {a['t_to']}]", f"x = {a['x']},  y = {a['y']}"])
        lines.append(_table(rows, ["arc", "from", "to", "t range", "curve"], [">", "<", "<", "<", "<"]))
    ev = report["contact_events"]
    lines.append("")
    lines.append(f"contact events: {len(ev)} (upper jaw feature - lower jaw feature)")
    lines.append(_table([[str(i), e["kind"], f"{e['start_deg']:.4f}", f"{e['end_deg']:.4f}", e["start"]]
                         for i, e in enumerate(ev, 1)],
                        ["#", "kind", "start deg", "end deg", "start (exact)"], [">", "<", ">", ">", "<"]))
    lines.append("")
    st = ", ".join(f"{d:.4f}" for d in report["stable_deg"]) or "none (d is constant)"
    lines.append(f"stable orientations (local minima of d): {st} deg")
    return "\n".join(lines)


# ------------------------------------------------------------------ output

def _render(plot_fn, *args, format="png", **kw) -> bytes:
    buf = io.BytesIO()
    plot_fn(*args, buf, format=format, **kw)
    data = buf.getvalue()
    if not data:  # pragma: no cover - matplotlib always writes something
        raise RuntimeError("the plot came out empty")
    return data


def _atomic_write(path, data):
    """Write bytes or text to ``path`` through a temporary file in the same
    directory and an atomic rename; the temporary file is removed on failure."""
    if isinstance(data, str):
        data = data.encode("utf-8")
    path = os.fspath(path)
    d = os.path.dirname(os.path.abspath(path))
    try:
        fd, tmp = tempfile.mkstemp(dir=d, prefix="." + os.path.basename(path) + ".", suffix=".tmp")
    except OSError as e:
        raise ExactGraspError(f"cannot write {path}: {e.strerror or e}") from None
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    except BaseException as e:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        if isinstance(e, OSError):
            raise ExactGraspError(f"cannot write {path}: {e.strerror or e}") from None
        raise


def _json_text(obj) -> str:
    return json.dumps(obj, indent=2) + "\n"


# ---------------------------------------------------------------- commands

def _cmd_grasp(args, out):
    _check_model(args)
    fmt = _check_plot_target(args.plot) if args.plot else None
    spec, hull, gamma = _analyse(args.part)
    name = _part_name(spec, hull)
    text = _json_text(grasp_report(name, gamma, args.model)) if args.json else grasp_text(name, gamma, args.model) + "\n"
    if args.plot:
        from .plotting import plot_grasp

        data = _render(plot_grasp, hull, gamma, format=fmt)
        _atomic_write(args.plot, data)
        if not args.json:
            text += f"\nplot written to {args.plot}\n"
    out.write(text)
    return 0


def _cmd_show(args, out):
    from .mechanics import contact_events

    fmt = _check_plot_target(args.plot) if args.plot else None
    spec, hull, gamma = _analyse(args.part)
    events = contact_events(hull)
    name = _part_name(spec, hull)
    report = show_report(name, hull, gamma, events)
    text = _json_text(report) if args.json else show_text(report) + "\n"
    if args.plot:
        from .plotting import plot_part

        data = _render(plot_part, hull, format=fmt, gamma=gamma, events=events)
        _atomic_write(args.plot, data)
        if not args.json:
            text += f"\nplot written to {args.plot}\n"
    out.write(text)
    return 0


def _cmd_demo(args, out):
    from .mechanics import contact_events
    from .plotting import plot_grasp, plot_part

    outdir = args.out
    if os.path.exists(outdir) and not os.path.isdir(outdir):
        raise UsageError(f"{outdir}: exists and is not a directory")
    files = []  # (path, data), written only when everything is computed
    texts = []
    for part in DEMO_PARTS:
        spec, hull, gamma = _analyse(part)
        events = contact_events(hull)
        name = _part_name(spec, hull)
        texts.append(grasp_text(name, gamma))
        files.append((f"{part}-grasp.png", _render(plot_grasp, hull, gamma)))
        files.append((f"{part}-show.png", _render(plot_part, hull, gamma=gamma, events=events)))
        files.append((f"{part}-grasp.json", _json_text(grasp_report(name, gamma))))
        files.append((f"{part}-show.json", _json_text(show_report(name, hull, gamma, events))))
    os.makedirs(outdir, exist_ok=True)
    paths = []
    for fname, data in files:
        path = os.path.join(outdir, fname)
        _atomic_write(path, data)
        paths.append(path)
    sep = "\n\n" + "=" * 72 + "\n\n"
    out.write(sep.join(texts) + "\n\nwrote:\n" + "".join(f"  {p}\n" for p in paths))
    return 0


def _builtin_names():
    from .parts import builtin

    for attr in ("builtin_names", "names", "list_builtin", "list_parts", "available"):
        fn = getattr(builtin, attr, None)
        if callable(fn):
            return list(fn())
    for attr in ("BUILTIN_NAMES", "NAMES", "BUILTINS", "BUILTIN_PARTS"):
        v = getattr(builtin, attr, None)
        if v is not None:
            return list(v)
    raise ExactGraspError("the list of built-in parts is not available")  # pragma: no cover


def _cmd_parts(args, out):
    out.write("".join(f"{n}\n" for n in sorted(_builtin_names())))
    return 0


_COMMANDS = {"grasp": _cmd_grasp, "show": _cmd_show, "demo": _cmd_demo, "parts": _cmd_parts}


# -------------------------------------------------------------------- main

def _one_line(msg) -> str:
    return " ".join(str(msg).split()) or "unknown error"


def _os_error_text(e: OSError) -> str:
    if e.filename is not None and e.strerror:
        return f"{e.filename}: {e.strerror}"
    return str(e)


def main(argv=None) -> int:
    """Run the command line; returns the exit status (never raises SystemExit
    for errors it reports)."""
    err = sys.stderr
    parser = build_parser()
    try:
        try:
            args = parser.parse_args(argv)
        except _ArgError as e:
            e.parser.print_usage(err)
            err.write(f"{PROG}: error: {_one_line(e)}\n")
            return 2
        except SystemExit as e:  # --help, --version
            return int(e.code or 0) if not isinstance(e.code, str) else 2
        return _COMMANDS[args.command](args, sys.stdout)
    except KeyboardInterrupt:
        return 130
    except ExactGraspError as e:
        err.write(f"{PROG}: error: {_one_line(e)}\n")
        return 2
    except OSError as e:
        if isinstance(e, BrokenPipeError):
            try:
                devnull = os.open(os.devnull, os.O_WRONLY)
                os.dup2(devnull, sys.stdout.fileno())
            except (OSError, ValueError):
                pass
            return 141
        err.write(f"{PROG}: error: {_one_line(_os_error_text(e))}\n")
        return 2
    except RecursionError:
        err.write(f"{PROG}: error: the input is nested too deeply\n")
        return 2
    except Exception as e:  # a bug: say so in one line, traceback on request
        if os.environ.get("EXACTGRASP_DEBUG"):
            raise
        err.write(f"{PROG}: internal error (a bug; please report it, EXACTGRASP_DEBUG=1 shows the traceback): "
                  f"{type(e).__name__}: {_one_line(e)}\n")
        return 1


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
