"""What commands print and write: tables of exact values (abbreviated, never
in JSON), summaries, JSON text, plots rendered to bytes, and files written
atomically (a temporary file renamed into place), with the one wording
``<what> written to <path>``."""
from __future__ import annotations

import io
import json
import os
import tempfile

from ..display import display_float
from ..errors import ExactGraspError
from . import progress

__all__ = ["written_line", "sorted_intervals", "period_text", "TABLE_EXACT_WIDTH", "abbrev", "abbrev_note",
           "table", "table_body", "mu_text", "model_line", "counts_text", "PIECES_NOTE", "pieces_table",
           "f_summary", "intervals_table", "render", "atomic_write", "json_text", "plot_mu", "exact_text"]


def written_line(what, path) -> str:
    """The one wording of every command for a file it wrote: ``"<what> written to <path>"``."""
    return f"{what} written to {path}"


def sorted_intervals(F):
    """F's JSON intervals in increasing start (the piece-list rule of
    docs/conventions.md), ordered by the exact start orientations."""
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


def period_text(gamma):
    per = gamma.period_degrees()
    return "every rotation (a disk)" if per == 0.0 else f"{per:g} deg"


#: exact values longer than this are abbreviated in tables (never in JSON)
TABLE_EXACT_WIDTH = 40


def abbrev(text, width=None) -> str:
    """An exact value for a table column: whole when short, otherwise its
    first characters and "..." (``--json`` prints every value whole)."""
    width = TABLE_EXACT_WIDTH if width is None else width
    text = str(text)
    if len(text) <= width:
        return text
    return text[: width - 3] + "..."


def abbrev_note(rows, columns) -> str:
    """The note under a table when some exact value was abbreviated."""
    if any(len(str(r[c])) > TABLE_EXACT_WIDTH for r in rows for c in columns):
        return (f"\n(exact values longer than {TABLE_EXACT_WIDTH} characters are abbreviated with '...'; "
                f"--json prints them whole)")
    return ""


def table(rows, headers, align, exact_columns=()):
    note = abbrev_note(rows, exact_columns)
    if note:
        rows = [[abbrev(c) if i in exact_columns else c for i, c in enumerate(r)] for r in rows]
    return table_body(rows, headers, align) + note


def table_body(rows, headers, align):
    widths = [max(len(h), *(len(r[i]) for r in rows)) if rows else len(h) for i, h in enumerate(headers)]

    def fmt(cells):
        out = []
        for c, w, a in zip(cells, widths, align):
            out.append(c.rjust(w) if a == ">" else c.ljust(w))
        return "  ".join(out).rstrip()

    lines = [fmt(headers), fmt(["-" * w for w in widths])]
    lines += [fmt(r) for r in rows]
    return "\n".join(lines)


def mu_text(mu) -> str:
    return str(mu) if mu.denominator == 1 else f"{mu} = {display_float(mu):g}"


def model_line(model, reading=None, mu=None) -> str:
    if model == "zero":
        return "model: zero friction"
    return f"model: {model} friction, reading {reading}, mu = {mu_text(mu)}"


def counts_text(gamma) -> str:
    steps = len(gamma.steps())
    ramps = len(gamma.ramps())
    return (f"{steps} step{'s' if steps != 1 else ''}, {ramps} ramp{'s' if ramps != 1 else ''}, "
            f"period {period_text(gamma)}")


PIECES_NOTE = "pieces are left-closed, right-open [start, end); angles in degrees (floats, for display) and exact"


def pieces_table(gamma) -> str:
    from ..numbers.orientation import display_end_degrees

    rows = []
    for i, p in enumerate(gamma.pieces, 1):
        s = p.start.degrees()
        e = display_end_degrees(p.start, p.end, p.full)
        rows.append([str(i), p.kind, f"{s:.4f}", f"{e:.4f}",
                     "-" if p.fixed is None else f"{p.fixed.degrees():.4f}",
                     str(p.start), "-" if p.fixed is None else str(p.fixed)])
    return table(rows, ["#", "kind", "start deg", "end deg", "fixed deg", "start (exact)", "fixed (exact)"],
                  [">", "<", ">", ">", ">", "<", "<"], exact_columns=(5, 6))


def f_summary(F) -> str:
    if F.full:
        return "F is the whole circle: every orientation is frictional (the part behaves like a disk)"
    if not F.intervals:
        return "F is empty: no orientation is frictional"
    n = len(F.intervals)
    total = sum(iv["end_deg"] - iv["start_deg"] for iv in F.to_json()["intervals"])
    return f"F: {n} open interval{'s' if n != 1 else ''} (start, end), {total:.4f} deg of 360"


def intervals_table(F) -> str:
    rows = []
    for i, iv in enumerate(sorted_intervals(F), 1):
        rows.append([str(i), f"{iv['start_deg']:.4f}", f"{iv['end_deg']:.4f}",
                     f"{iv['end_deg'] - iv['start_deg']:.4f}", iv["start"], iv["end"]])
    return table(rows, ["#", "start deg", "end deg", "measure", "start (exact)", "end (exact)"],
                  [">", ">", ">", ">", "<", "<"], exact_columns=(4, 5))


def render(plot_fn, *args, format="png", **kw) -> bytes:
    progress.stage("plotting")
    buf = io.BytesIO()
    if plot_fn.__name__ == "plot_part":
        kw.setdefault("progress", lambda text: progress.stage(f"plotting: {text}"))
    plot_fn(*args, buf, format=format, **kw)
    data = buf.getvalue()
    if not data:  # pragma: no cover - matplotlib always writes something
        raise RuntimeError("the plot came out empty")
    return data


def atomic_write(path, data):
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


def json_text(obj) -> str:
    return json.dumps(obj, indent=2) + "\n"


def plot_mu(mu) -> str:
    return str(mu) if mu.denominator == 1 else f"{mu} = {display_float(mu):g}"


def exact_text(v) -> str:
    return str(v)
