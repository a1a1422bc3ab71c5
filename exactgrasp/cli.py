"""The ``exactgrasp`` command line (the top floor: parse, call, print, plot).

Sub-commands::

    exactgrasp grasp PART [--json] [--plot FILE.png] [--model MODEL] [--mu MU] [--reading READING]
    exactgrasp frictional PART --mu MU [--json] [--plot FILE.png] [--cones THETA]
    exactgrasp bounds PART [--json]
    exactgrasp closedform FAMILY [--json]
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
from typing import NamedTuple

from . import __version__
from .errors import ExactGraspError

__all__ = ["main", "build_parser", "grasp_report", "show_report", "frictional_report", "nondeterministic_report",
           "bounds_report", "parse_theta", "MODELS", "READINGS"]

PROG = "exactgrasp"

#: friction models (CONVENTIONS.md, "Friction")
MODELS = ("zero", "deterministic", "nondeterministic")
#: readings of each model, default first (the library's DETERMINISTIC_READINGS
#: and NONDETERMINISTIC_READINGS; a test checks they agree)
READINGS = {"zero": (), "deterministic": ("path", "literal"), "nondeterministic": ("wedge", "interval")}
_MU_HELP = "an exact rational >= 0 such as 1/4 or 0.25"
#: a degree value closer than this to a boundary of F is refused (see parse_theta)
CONES_TOLERANCE_DEG = 1e-9

DEMO_PARTS = ("pie-40", "rectangle-2x1")
DEFAULT_DEMO_DIR = "exactgrasp-demo"
DEMO_FRICTION_PART = "ellipse-3x2"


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
    g.add_argument("--plot", metavar="FILE", help="write a plot: Figure 2 style for zero friction, Figures 8 and 11 "
                                                  "style (the map over Gamma, F shaded) for the friction models; "
                                                  "format from the extension, e.g. .png")
    g.add_argument("--model", choices=MODELS, default="zero",
                   help="friction model (default: zero); deterministic and nondeterministic need --mu")
    g.add_argument("--mu", metavar="MU", help=f"friction coefficient, {_MU_HELP} (ignored by the zero model)")
    g.add_argument("--reading", choices=sorted({r for rs in READINGS.values() for r in rs}),
                   help="reading of the friction model: deterministic: path (default) or literal; "
                        "nondeterministic: wedge (default) or interval")

    f = sub.add_parser("frictional", help="the frictional orientations F of a part at friction mu",
                       description="Compute the exact set F of frictional orientations: the orientations at which "
                                   "the open segment joining the two contacts lies strictly inside both friction "
                                   "cones of half-angle atan(mu) (the paper's equations (3) and (4)). F is a "
                                   "union of open intervals.")
    f.add_argument("part", metavar="PART", help="part file (JSON) or built-in part name")
    f.add_argument("--mu", metavar="MU", required=True, help=f"friction coefficient, {_MU_HELP}")
    f.add_argument("--json", action="store_true", help="print JSON (CONVENTIONS.md fields) instead of a table")
    f.add_argument("--cones", metavar="THETA",
                   help="also decide one orientation: exactly as atan2(Y, X), or in degrees (a number; exact "
                        "for multiples of 45, otherwise a nearby exact orientation is used and reported); "
                        "with --plot, draw its friction cones (Figure 3)")
    f.add_argument("--plot", metavar="FILE",
                   help="write a plot: with --cones the contact configuration and its friction cones, "
                        "otherwise F over the zero-friction grasp function")
    f.add_argument("--check", action="store_true",
                   help="cross-check F independently: evaluate the friction-cone test with 50-digit mpmath "
                        "on both sides of every end-point and inside every gap, and check the Lemma 1 root "
                        "bound of every solved system (a trust check; it never changes the exact answer)")

    b = sub.add_parser("bounds", help="the friction bounds of Theorem 3 (mu1, mu2, critical friction, mu_disk)",
                       description="Compute the exact friction bounds of Theorem 3 (section 3.3): mu1 = "
                                   "tan(alpha1), mu2 = tan(alpha2), the critical friction of Figure 13 and "
                                   "mu_disk, above which every orientation is frictional.")
    b.add_argument("part", metavar="PART", help="part file (JSON) or built-in part name")
    b.add_argument("--json", action="store_true", help="print JSON instead of text")

    c = sub.add_parser("closedform", help="derive the closed-form friction condition of a family of parts",
                       description="Derive closed-form conditions (exactgrasp.closedforms) for a family of parts.")
    c.add_argument("family", metavar="FAMILY", help="the family's name")
    c.add_argument("--json", action="store_true", help="print JSON instead of text")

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
    """(model, reading, mu) from the options, validated before any work:
    the reading must belong to the model (default: its first reading) and
    the friction models need --mu."""
    model = args.model
    if args.reading is not None and args.reading not in READINGS[model]:
        if not READINGS[model]:
            raise UsageError(f"--reading does not apply to --model {model}")
        raise UsageError(f"--reading {args.reading} is not a reading of --model {model} "
                         f"(choose from {', '.join(READINGS[model])})")
    mu = _parse_mu(args.mu)
    if model == "zero":
        return model, None, mu
    if mu is None:
        raise UsageError(f"--model {model} needs --mu MU, {_MU_HELP}")
    return model, args.reading or READINGS[model][0], mu


_EXACT_45 = ((1, 0), (1, 1), (0, 1), (-1, 1), (-1, 0), (-1, -1), (0, -1), (1, -1))


def _near_orientation(deg: float):
    """An exact rational direction within about 1e-10 degrees of ``deg``."""
    import math

    from .numbers import Orientation

    r = math.radians(deg)
    c, s = Fraction(math.cos(r)).limit_denominator(10 ** 6), Fraction(math.sin(r)).limit_denominator(10 ** 6)
    return Orientation(c, s)


class ThetaArg(NamedTuple):
    """An orientation given on the command line (:func:`parse_theta`)."""

    theta: "object"        # the exact Orientation decided on
    exact: bool            # is it exactly the orientation given?
    note: str | None       # what stood in for an inexact angle
    degrees: float | None  # the degree value given (None for atan2)


def parse_theta(text) -> ThetaArg:
    """An orientation from the command line: ``(theta, exact, note, degrees)``.

    ``atan2(Y, X)`` (Y, X exact numbers, e.g. the strings of the JSON output)
    is exact.  A number is an angle in degrees: exact when it is a multiple
    of 45 (the only rational degree values with a rational tangent), otherwise
    an exact rational direction within 1e-10 degrees stands in for it and
    ``exact`` is False; the caller then refuses angles within
    CONES_TOLERANCE_DEG of a boundary of F, where the stand-in could decide
    differently from the angle meant.
    """
    import re

    from .numbers import Orientation
    from .parts.expr import ExprError, parse_number, parse_orientation

    t = text.strip()
    if re.fullmatch(r"atan2\s*\((.*)\)", t, flags=re.S):
        try:
            return ThetaArg(parse_orientation(t), True, None, None)
        except ExprError as e:
            raise UsageError(f"--cones {text}: {getattr(e, 'reason', e)}") from None
    try:
        deg = parse_number(t)
    except ExprError as e:
        raise UsageError(f"--cones {text}: {getattr(e, 'reason', e)} (give degrees, such as 30, "
                         f"or an exact atan2(Y, X))") from None
    if not isinstance(deg, (int, Fraction)):
        raise UsageError(f"--cones {text}: give degrees as a rational number, or the orientation as atan2(Y, X)")
    deg = Fraction(deg)
    if (deg / 45).denominator == 1:
        x, y = _EXACT_45[int(deg / 45) % 8]
        return ThetaArg(Orientation(x, y), True, None, float(deg))
    theta = _near_orientation(float(deg))
    note = (f"{text} deg is not an exact orientation (its tangent is irrational); used the exact orientation "
            f"{theta}, within 1e-10 deg of it; give --cones 'atan2(Y, X)' to decide an exact orientation")
    return ThetaArg(theta, False, note, float(deg))


def _check_cones_robust(text, theta_deg, F):
    """For a degree value: its exact stand-in must be decided (exactly) like
    the stand-ins of its neighbours CONES_TOLERANCE_DEG away."""
    here = F.contains(_near_orientation(theta_deg))
    for d in (-CONES_TOLERANCE_DEG, CONES_TOLERANCE_DEG):
        if F.contains(_near_orientation(theta_deg + d)) != here:
            raise UsageError(f"--cones {text}: within {CONES_TOLERANCE_DEG:g} deg of a boundary of F; "
                             f"give the orientation exactly as atan2(Y, X) (the JSON of 'exactgrasp "
                             f"frictional' lists the boundaries)")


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


def _friction(hull, mu, where):
    """F at mu, with the part named in a one-line error."""
    from .mechanics import frictional_orientations

    return _named(where, frictional_orientations, hull, mu)


def _named(where, fn, *args):
    try:
        return fn(*args)
    except ExactGraspError as e:
        if str(where) not in str(e):
            raise ExactGraspError(f"{where}: {e}") from e
        raise


def grasp_report(name, gamma, model="zero", reading=None, mu=None) -> dict:
    """The JSON object of ``exactgrasp grasp --json``: CONVENTIONS.md's
    "period_deg" and "pieces", plus "part" and "model"; the deterministic
    model adds "reading" and "mu" (exact, e.g. "1/4")."""
    out = {"part": name, "model": model}
    if model != "zero":
        out["reading"] = reading
        out["mu"] = str(mu)
    out.update(gamma.to_json())
    return out


def nondeterministic_report(name, nmap, reading, mu) -> dict:
    """``grasp --model nondeterministic --json``: "part", "model", "reading",
    "mu"; "frictional" (the intervals of F, as in ``frictional --json``);
    "upper" (Gamma_1, the max of the outcomes) and "lower" (Gamma_2, the min),
    each with "period_deg" and "pieces"."""
    out = {"part": name, "model": "nondeterministic", "reading": reading, "mu": str(mu)}
    out.update(nmap.to_json())
    out["frictional"] = _sorted_intervals(nmap.F)
    return out


def _sorted_intervals(F):
    """F's JSON intervals in increasing start (the piece-list rule of
    CONVENTIONS.md), ordered by the exact start orientations."""
    items = F.to_json()["intervals"]
    if F.full or len(items) != len(F.intervals):
        return items
    order = sorted(range(len(items)), key=lambda i: _OrientationKey(F.intervals[i][0]))
    return [items[i] for i in order]


class _OrientationKey:
    __slots__ = ("o",)

    def __init__(self, o):
        self.o = o

    def __lt__(self, other):
        return self.o < other.o


def frictional_report(name, F, mu) -> dict:
    """``frictional --json``: "part", "mu", "model" ("frictional"), "full"
    (F is all of S^1) and "intervals": the open arcs of F in increasing
    "start_deg", each with "start_deg", "end_deg" (= start_deg + measure, so
    it may pass 360) and the exact "start", "end"."""
    return {"part": name, "mu": str(mu), "model": "frictional", "full": F.full, "intervals": _sorted_intervals(F)}


def bounds_report(name, bounds) -> dict:
    """``bounds --json``: "part" and the fields of ``Bounds.to_json()``."""
    out = {"part": name}
    out.update(bounds.to_json())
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


def _mu_text(mu) -> str:
    return str(mu) if mu.denominator == 1 else f"{mu} = {float(mu):g}"


def _model_line(model, reading=None, mu=None) -> str:
    if model == "zero":
        return "model: zero friction"
    return f"model: {model} friction, reading {reading}, mu = {_mu_text(mu)}"


def _counts(gamma) -> str:
    steps = len(gamma.steps())
    ramps = len(gamma.ramps())
    return (f"{steps} step{'s' if steps != 1 else ''}, {ramps} ramp{'s' if ramps != 1 else ''}, "
            f"period {_period_text(gamma)}")


_PIECES_NOTE = "pieces are left-closed, right-open [start, end); angles in degrees (floats, for display) and exact"


def grasp_text(name, gamma, model="zero", reading=None, mu=None) -> str:
    head = [f"part: {name}", _model_line(model, reading, mu), _counts(gamma), _PIECES_NOTE]
    return "\n".join(head) + "\n\n" + _pieces_table(gamma)


def _pieces_table(gamma) -> str:
    rows = []
    for i, p in enumerate(gamma.pieces, 1):
        s = p.start.degrees()
        e = s + p.measure_degrees()
        rows.append([str(i), p.kind, f"{s:.4f}", f"{e:.4f}",
                     "-" if p.fixed is None else f"{p.fixed.degrees():.4f}",
                     str(p.start), "-" if p.fixed is None else str(p.fixed)])
    return _table(rows, ["#", "kind", "start deg", "end deg", "fixed deg", "start (exact)", "fixed (exact)"],
                  [">", "<", ">", ">", ">", "<", "<"])


def _f_summary(F) -> str:
    if F.full:
        return "F is the whole circle: every orientation is frictional (the part behaves like a disk)"
    if not F.intervals:
        return "F is empty: no orientation is frictional"
    n = len(F.intervals)
    total = sum(iv["end_deg"] - iv["start_deg"] for iv in F.to_json()["intervals"])
    return f"F: {n} open interval{'s' if n != 1 else ''} (start, end), {total:.4f} deg of 360"


def _intervals_table(F) -> str:
    rows = []
    for i, iv in enumerate(_sorted_intervals(F), 1):
        rows.append([str(i), f"{iv['start_deg']:.4f}", f"{iv['end_deg']:.4f}",
                     f"{iv['end_deg'] - iv['start_deg']:.4f}", iv["start"], iv["end"]])
    return _table(rows, ["#", "start deg", "end deg", "measure", "start (exact)", "end (exact)"],
                  [">", ">", ">", ">", "<", "<"])


def frictional_text(name, F, mu) -> str:
    import math

    lines = [f"part: {name}",
             f"frictional orientations at mu = {_mu_text(mu)}; friction half-angle alpha = atan(mu) = "
             f"{math.degrees(math.atan(float(mu))):.4f} deg",
             _f_summary(F),
             "theta is in F when the open segment joining the contacts lies strictly inside both friction "
             "cones; angles in degrees (floats, for display) and exact"]
    if F.intervals and not F.full:
        lines += ["", _intervals_table(F)]
    return "\n".join(lines)


def nondeterministic_text(name, nmap, reading, mu) -> str:
    F = nmap.F
    parts = [f"part: {name}", _model_line("nondeterministic", reading, mu), _PIECES_NOTE, "",
             "frictional orientations " + _f_summary(F)]
    if F.intervals and not F.full:
        parts += ["", _intervals_table(F)]
    for label, fn in (("Gamma_1 = max of the outcomes (upper)", nmap.upper),
                      ("Gamma_2 = min of the outcomes (lower)", nmap.lower)):
        parts += ["", f"{label}: {_counts(fn)}", "", _pieces_table(fn)]
    return "\n".join(parts)


def _bound_value(report, key) -> str:
    v, f = report[key], report.get(key + "_float")
    if v is None:
        return "none"
    if f is None or v in ("inf", "none") or v == f"{f:g}":
        return v
    return f"{v} (= {f:.6g})"


def bounds_text(report) -> str:
    r = report
    lines = [f"part: {r['part']}",
             "friction bounds of Theorem 3 (Rao & Goldberg 1994, section 3.3), exact, floats for display"]
    if r.get("alpha1") is None:
        lines.append("Gamma has no step (every orientation is a ramp): Theorem 3 does not apply")
    else:
        lines += [
            f"  mu1 = tan(alpha1) = {_bound_value(r, 'mu1')}; alpha1 = {r['alpha1_deg']:.4f} deg, the smallest "
            f"fixed-point offset: when no fixed point is frictional, a plan orients the part for mu < mu1",
            f"  mu2 = tan(alpha2) = {_bound_value(r, 'mu2')}; alpha2 = {r['alpha2_deg']:.4f} deg, the largest "
            f"step measure: no plan is guaranteed for mu >= mu2"
            + (" (none: alpha2 >= 90 deg)" if r["mu2"] == "none" else ""),
            f"  critical friction (Figure 13): {_bound_value(r, 'mu_critical')}: no fixed point is in the closure "
            f"of F exactly when mu <= it; {_bound_value(r, 'mu_critical_interior')} for fixed points in F itself",
        ]
    lines.append(f"  mu_disk = {_bound_value(r, 'mu_disk')}: for mu above it every orientation is frictional "
                 f"and the part behaves like a disk")
    return "\n".join(lines)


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
    model, reading, mu = _check_model(args)
    fmt = _check_plot_target(args.plot) if args.plot else None
    spec, hull, gamma = _analyse(args.part)
    name = _part_name(spec, hull)
    where = getattr(spec, "source", None) or args.part
    data = None
    if model == "zero":
        text = _json_text(grasp_report(name, gamma)) if args.json else grasp_text(name, gamma) + "\n"
        if args.plot:
            from .plotting import plot_grasp

            data = _render(plot_grasp, hull, gamma, format=fmt)
    else:
        from .mechanics import NondeterministicMap, deterministic_map

        F = _friction(hull, mu, where)
        if model == "deterministic":
            gd = _named(where, deterministic_map, gamma, F, reading)
            text = (_json_text(grasp_report(name, gd, model, reading, mu)) if args.json
                    else grasp_text(name, gd, model, reading, mu) + "\n")
            maps = {f"$\\Gamma_d$ ({reading})": gd}
            map_title = "$\\Gamma_d$: grasp map under deterministic friction"
        else:
            nmap = NondeterministicMap(gamma, F, reading)
            upper, lower = _named(where, lambda: nmap.upper), _named(where, lambda: nmap.lower)
            text = (_json_text(nondeterministic_report(name, nmap, reading, mu)) if args.json
                    else nondeterministic_text(name, nmap, reading, mu) + "\n")
            maps = {"\u0393\u2081 = max of the outcomes": upper, "\u0393\u2082 = min of the outcomes": lower}
            map_title = "\u0393\u2099: non-deterministic friction, as \u0393\u2081 and \u0393\u2082"
        if args.plot:
            from .plotting import plot_friction_map

            title = f"{name}: {model} friction, \u03bc = {_plot_mu(mu)}, reading \u201c{reading}\u201d"
            data = _render(plot_friction_map, hull, gamma, F, maps, format=fmt, title=title, map_title=map_title)
    if data is not None:
        _atomic_write(args.plot, data)
        if not args.json:
            text += f"\nplot written to {args.plot}\n"
    out.write(text)
    return 0


def _plot_mu(mu) -> str:
    return str(mu) if mu.denominator == 1 else f"{mu} = {float(mu):g}"


def _cmd_frictional(args, out):
    mu = _parse_mu(args.mu)
    cones = parse_theta(args.cones) if args.cones is not None else None
    fmt = _check_plot_target(args.plot) if args.plot else None
    spec, hull, gamma = _analyse(args.part)
    name = _part_name(spec, hull)
    where = getattr(spec, "source", None) or args.part
    F = _friction(hull, mu, where)
    report = frictional_report(name, F, mu)
    text = frictional_text(name, F, mu) + "\n"
    if getattr(args, "check", False):
        from .mechanics.crosscheck import crosscheck_frictional

        rep = crosscheck_frictional(hull, F, mu)
        report["check"] = {"digits": rep.digits, "samples": rep.n_samples, "inconclusive": rep.n_inconclusive,
                           "lemma1_bound_checks": rep.n_bound_checks, "ok": rep.ok,
                           "disagreements": [str(d) for d in rep.disagreements]}
        text += (f"\ncross-check ({rep.digits}-digit mpmath, independent of the elimination): "
                 f"{rep.n_samples} samples, {rep.n_inconclusive} inconclusive, {rep.n_bound_checks} Lemma 1 "
                 f"bound checks: " + ("all agree" if rep.ok else f"{len(rep.disagreements)} DISAGREEMENTS: "
                                      + "; ".join(str(d) for d in rep.disagreements[:5])) + "\n")
    if cones is not None:
        theta, exact, note, asked_deg = cones
        if not exact:
            _check_cones_robust(args.cones, asked_deg, F)
        frictional = F.contains(theta)
        report["cones"] = {"input": args.cones, "theta": str(theta), "theta_deg": theta.degrees(),
                           "exact_input": exact, "frictional": frictional}
        text += (f"\nat theta = {theta.degrees():.6f} deg ({theta}): "
                 + ("frictional (the segment joining the contacts lies inside both friction cones)"
                    if frictional else "not frictional") + "\n")
        if note:
            text += f"note: {note}\n"
    data = None
    if args.plot:
        from .plotting import plot_friction_cones, plot_friction_map

        if cones is not None:
            data = _render(plot_friction_cones, hull, cones[0], mu, format=fmt, F=F)
        else:
            data = _render(plot_friction_map, hull, gamma, F, {}, format=fmt,
                           title=f"{name}: frictional orientations F at \u03bc = {_plot_mu(mu)}")
    if data is not None:
        _atomic_write(args.plot, data)
        if not args.json:
            text += f"\nplot written to {args.plot}\n"
    out.write(_json_text(report) if args.json else text)
    return 0


def _cmd_bounds(args, out):
    from .mechanics import theorem3_bounds

    spec, hull, gamma = _analyse(args.part)
    name = _part_name(spec, hull)
    where = getattr(spec, "source", None) or args.part
    report = bounds_report(name, _named(where, theorem3_bounds, hull, gamma))
    out.write(_json_text(report) if args.json else bounds_text(report) + "\n")
    return 0


def _cmd_closedform(args, out):
    import importlib

    try:
        closedforms = importlib.import_module(f"{__package__}.closedforms")
    except ModuleNotFoundError as e:
        if e.name != f"{__package__}.closedforms":
            raise  # a module it needs is missing: a bug, not a user error
        raise UsageError("closed forms are not available in this version (the module exactgrasp.closedforms "
                         "is missing)") from None
    families = getattr(closedforms, "FAMILIES", None)
    derive = getattr(closedforms, "derive", None)
    if families is None or not callable(derive):
        raise UsageError("closed forms are not available in this version (exactgrasp.closedforms has no "
                         "FAMILIES or derive)")
    names = [str(f) for f in families]
    if args.family not in names:
        raise UsageError(f"unknown family {args.family!r} (choose from {', '.join(names)})")
    result = derive(args.family)
    report = {"family": args.family}
    if isinstance(result, dict):  # "_" fields (sympy objects) are internal
        report.update({k: v for k, v in result.items() if not str(k).startswith("_")})
    else:
        report["result"] = result
    if args.json:
        out.write(json.dumps(report, indent=2, default=str) + "\n")
    else:
        out.write(closedform_text(report) + "\n")
    return 0


def closedform_text(report) -> str:
    """A derivation of ``exactgrasp.closedforms.derive`` for reading: the
    family, its parameters and assumptions, the threshold and condition, the
    results and per-region cases, the numbered derivation steps and a summary
    of the exact checks against the library.  Unknown fields are printed as
    "key: value" (nested fields indented); fields starting with "_" are
    internal and left out."""
    import textwrap

    lines = []
    width = 100

    def wrap(text, first, rest):
        return textwrap.wrap(str(text), width, initial_indent=first, subsequent_indent=rest,
                             break_long_words=False, break_on_hyphens=False) or [first.rstrip()]

    def put(key, value, indent):
        pad = "  " * indent
        label = str(key)
        if isinstance(value, dict):
            lines.append(f"{pad}{label}:")
            for k, v in value.items():
                put(k, v, indent + 1)
        elif isinstance(value, (list, tuple)):
            lines.append(f"{pad}{label}:")
            for v in value:
                if isinstance(v, (dict, list, tuple)):
                    put("-", v, indent + 1)
                else:
                    lines.extend(wrap(v, pad + "  - ", pad + "    "))
        else:
            lines.extend(wrap(value, f"{pad}{label}: ", pad + "    "))

    def instance(inst):
        if isinstance(inst, dict):
            return ", ".join(f"{k} = {v}" for k, v in inst.items())
        return str(inst)

    done = set()
    for key in ("family", "parameters", "assumptions", "threshold", "condition"):
        if key in report:
            v = report[key]
            put(key, ", ".join(map(str, v)) if key == "parameters" and isinstance(v, (list, tuple)) else v, 0)
            done.add(key)
    if isinstance(report.get("results"), dict):
        lines.append("")
        put("results", report["results"], 0)
        done.add("results")
    if isinstance(report.get("cases"), (list, tuple)):
        lines.append("")
        lines.append("cases:")
        for case in report["cases"]:
            if isinstance(case, dict) and "region" in case:
                lines.append(f"  where {case['region']}:")
                for k, v in case.items():
                    if k != "region":
                        put(k, v, 2)
            else:
                put("-", case, 1)
        done.add("cases")
    if isinstance(report.get("derivation"), (list, tuple)):
        lines.append("")
        lines.append("derivation:")
        for i, step in enumerate(report["derivation"], 1):
            lines.extend(wrap(step, f"  {i:2d}. ", "      "))
        done.add("derivation")
    checked = report.get("checked")
    if isinstance(checked, (list, tuple)) and all(isinstance(c, dict) for c in checked):
        ok = sum(1 for c in checked if c.get("equal") is True)
        lines.append("")
        lines.append(f"checked against the exact library at rational instances: {ok} of {len(checked)} equal")
        for c in checked:
            verdict = "equal" if c.get("equal") is True else "DIFFERENT"
            lines.extend(wrap(f"{c.get('quantity', '?')} at {instance(c.get('instance'))}: {verdict}",
                              "  - ", "    "))
        done.add("checked")
    rest = [k for k in report if k not in done and not str(k).startswith("_")]
    if rest:
        lines.append("")
        for k in rest:
            put(k, report[k], 0)
    return "\n".join(lines)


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
    # friction: the paper's Figure 8, the ellipse under deterministic friction
    from fractions import Fraction

    from .mechanics import deterministic_map
    from .plotting import plot_friction_map

    spec, hull, gamma = _analyse(DEMO_FRICTION_PART)
    name = _part_name(spec, hull)
    mu = Fraction(1, 4)
    F = _friction(hull, mu, DEMO_FRICTION_PART)
    gd = deterministic_map(gamma, F, "path")
    texts.append(grasp_text(name, gd, "deterministic", "path", mu))
    stem = f"{DEMO_FRICTION_PART}-deterministic-mu-1_4"
    title = f"{name}: deterministic friction, \u03bc = {_plot_mu(mu)}, reading \u201cpath\u201d (Figure 8)"
    files.append((f"{stem}.png", _render(plot_friction_map, hull, gamma, F, {"$\\Gamma_d$ (path)": gd},
                                         title=title,
                                         map_title="$\\Gamma_d$: grasp map under deterministic friction")))
    files.append((f"{stem}.json", _json_text(grasp_report(name, gd, "deterministic", "path", mu))))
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
    from .parts.builtin import builtin_names

    return builtin_names()


def _cmd_parts(args, out):
    out.write("".join(f"{n}\n" for n in sorted(_builtin_names())))
    return 0


_COMMANDS = {"grasp": _cmd_grasp, "frictional": _cmd_frictional, "bounds": _cmd_bounds,
             "closedform": _cmd_closedform, "show": _cmd_show, "demo": _cmd_demo, "parts": _cmd_parts}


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
