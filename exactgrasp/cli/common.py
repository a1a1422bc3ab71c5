"""Shared pieces of the command line: option checks, part loading, tables,
atomic output.  Every command module imports from here; nothing here imports a
command module."""
from __future__ import annotations

import argparse
import io
import json
import os
import sys
import tempfile
from fractions import Fraction
from typing import NamedTuple

from ..display import display_float
from ..errors import ExactGraspError


PROG = "exactgrasp"


#: friction models (docs/conventions.md, "Friction")
MODELS = ("zero", "deterministic", "nondeterministic")


#: readings of each model, default first (the library's DETERMINISTIC_READINGS
#: and NONDETERMINISTIC_READINGS; a test checks they agree)
READINGS = {"zero": (), "deterministic": ("path", "literal"), "nondeterministic": ("wedge", "interval")}


_MU_HELP = "an exact rational >= 0 such as 1/4 or 0.25"


#: a degree value closer than this to a boundary of F is refused (see parse_theta)
CONES_TOLERANCE_DEG = 1e-9
#: the largest degree value an angle option accepts (larger ones are typing errors, and their float
#: stand-ins lose all meaning)
MAX_DEGREES = 10 ** 6


class UsageError(ExactGraspError):
    """A command-line option that is invalid or not available."""


class _Parser(argparse.ArgumentParser):
    """argparse that raises instead of exiting, so :func:`main` returns."""

    def error(self, message):
        raise _ArgError(self, message)


class _ArgError(Exception):
    def __init__(self, parser, message):
        super().__init__(message)
        self.parser = parser


def _parse_mu(text):
    """mu as an exact non-negative rational ("1/4", "0.25" and "1e-3" are
    the rationals they spell; docs/conventions.md, "Friction")."""
    if text is None:
        return None
    from ..parts.expr import ExprError, parse_number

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
    the friction models need --mu.  The zero model has neither a friction
    coefficient nor readings, so it refuses both --mu and --reading (one
    rule for both options; a --mu given with the default model is most
    likely a forgotten --model)."""
    model = args.model
    if model == "zero":
        given = [f"--{o}" for o in ("mu", "reading") if getattr(args, o, None) is not None]
        if given:
            raise UsageError(f"{' and '.join(given)} {'does' if len(given) == 1 else 'do'} not apply to --model "
                             f"zero (zero friction has no friction coefficient and no readings); choose "
                             f"--model deterministic or nondeterministic")
        return model, None, None
    if args.reading is not None and args.reading not in READINGS[model]:
        raise UsageError(f"--reading {args.reading} is not a reading of --model {model} "
                         f"(choose from {', '.join(READINGS[model])})")
    mu = _parse_mu(args.mu)
    if mu is None:
        raise UsageError(f"--model {model} needs --mu MU, {_MU_HELP}")
    return model, args.reading or READINGS[model][0], mu


_EXACT_45 = ((1, 0), (1, 1), (0, 1), (-1, 1), (-1, 0), (-1, -1), (0, -1), (1, -1))


def _near_orientation(deg: float):
    """An exact rational direction within about 1e-10 degrees of ``deg``."""
    import math

    from ..numbers import Orientation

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

    from ..numbers import Orientation
    from ..parts.expr import ExprError, parse_number, parse_orientation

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
    if abs(deg) > MAX_DEGREES:
        raise UsageError(f"--cones {text}: an angle in degrees must lie between -{MAX_DEGREES} and {MAX_DEGREES} "
                         f"(or give the orientation exactly as atan2(Y, X))")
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
    from ..plotting import SUPPORTED_FORMATS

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


class Progress:
    """Progress of long work, on stderr, only when it is long: the one
    progress mechanism of every command.

    ``stage(text)`` names what is being done next.  A watcher thread prints
    ``exactgrasp: <text> ...`` once a stage has run for ``delay`` seconds
    and ``exactgrasp: <text>: still working (N s)`` every ``every`` seconds
    after that, so fast runs stay silent and slow ones are never mute (even
    while the main thread is inside one long call).

    ``update(detail, fraction=None)`` reports how far the current stage has
    got (``"level 7, 1234 states"``, ``"120/1000 tasks"``) without restarting
    its clock.  On a terminal the stage is then one live line, redrawn in place
    with a bar when ``fraction`` is known and ended with a newline before
    anything else is printed; elsewhere (a log, a pipe) the detail is added to
    the periodic lines.  ``EXACTGRASP_PROGRESS`` overrides ``delay`` (``0``
    reports every stage at once, ``off`` turns all progress off).  Use as a
    context manager; ``close()`` stops the thread.
    """

    #: width of the bar drawn on a terminal
    BAR = 30

    def __init__(self, stream=None, delay=1.0, every=5.0):
        import sys
        import threading

        env = os.environ.get("EXACTGRASP_PROGRESS")
        self.enabled = env != "off"
        if env not in (None, "", "off"):
            try:
                delay = float(env)
            except ValueError:
                pass
        self.stream = stream if stream is not None else sys.stderr
        try:
            self.live = bool(self.stream.isatty())
        except (AttributeError, ValueError, OSError):
            self.live = False
        self.delay, self.every = delay, every
        self._lock = threading.Lock()
        self._stage, self._since, self._said = None, 0.0, None
        self._detail, self._fraction, self._drawn = None, None, False
        self._stop = threading.Event()
        self._thread = None
        if self.enabled:
            self._thread = threading.Thread(target=self._watch, name="exactgrasp-progress", daemon=True)
            self._thread.start()

    def stage(self, text):
        import time

        now = time.monotonic()
        at_once = self.enabled and self.delay <= 0
        with self._lock:
            self._end_line()
            self._stage, self._since, self._said = text, now, (now if at_once else None)
            self._detail, self._fraction = None, None
        if at_once:
            self._say(f"{text} ...")

    __call__ = stage

    def update(self, detail, fraction=None):
        """How far the current stage has got (see the class docstring)."""
        with self._lock:
            self._detail = str(detail)
            self._fraction = None if fraction is None else min(1.0, max(0.0, float(fraction)))

    def _say(self, line):
        try:
            self.stream.write(f"{PROG}: {line}\n")
            self.stream.flush()
        except (OSError, ValueError):
            pass

    def _end_line(self):
        """End a live line (call with the lock held)."""
        if self._drawn:
            self._drawn = False
            try:
                self.stream.write("\n")
                self.stream.flush()
            except (OSError, ValueError):
                pass

    def _draw(self, stage, detail, fraction, elapsed):
        bar = ""
        if fraction is not None:
            n = int(round(fraction * self.BAR))
            bar = f"[{'#' * n}{'.' * (self.BAR - n)}] "
        try:
            self.stream.write(f"\r{PROG}: {stage}: {bar}{detail} ({elapsed:.0f} s)\x1b[K")
            self.stream.flush()
        except (OSError, ValueError):
            pass

    def _watch(self):
        import time

        while not self._stop.wait(0.2):
            with self._lock:
                stage, since, said, detail, fraction = (self._stage, self._since, self._said, self._detail,
                                                        self._fraction)
            if stage is None:
                continue
            now = time.monotonic()
            if now - since < self.delay:
                continue
            if detail is not None and self.live:
                with self._lock:
                    if self._stage != stage or self._since != since:
                        continue
                    self._drawn = True
                    self._said = now
                    self._draw(stage, detail, fraction, now - since)
                continue
            if said is None:
                line = f"{stage} ..." if detail is None else f"{stage}: {detail}"
            elif now - said >= self.every:
                line = (f"{stage}: still working ({now - since:.0f} s)" if detail is None
                        else f"{stage}: {detail} ({now - since:.0f} s)")
            else:
                continue
            with self._lock:
                if self._stage != stage or self._since != since:
                    continue
                self._said = now
            self._say(line)

    def note(self, text):
        """Print one progress line now (a finished step worth reporting, such
        as one simulation run); ``EXACTGRASP_PROGRESS=off`` silences it too."""
        if not self.enabled:
            return
        with self._lock:
            self._end_line()
        self._say(text)

    def finish(self):
        """No stage is running any more: end a live line (output follows)."""
        with self._lock:
            self._end_line()
            self._stage = None

    def close(self):
        self._stop.set()
        if self._thread is not None:
            self._thread.join(1.0)
        with self._lock:
            self._end_line()
            self._stage = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False


class OutputAfterProgress:
    """A command's output stream: the first write ends the progress display
    (a live line on a terminal) so that output never runs into it."""

    def __init__(self, stream, progress):
        self.stream, self.progress = stream, progress

    def write(self, text):
        if self.progress is not None:
            self.progress.finish()
            self.progress = None
        return self.stream.write(text)

    def __getattr__(self, name):
        return getattr(self.stream, name)


#: the progress reporter of the running command (set by :func:`exactgrasp.cli.main`)
PROGRESS = None


def progress(text):
    """Name the next stage of the running command (see :class:`Progress`)."""
    if PROGRESS is not None:
        PROGRESS.stage(text)


def progress_note(text):
    """Print one progress line of the running command now (see :meth:`Progress.note`)."""
    if PROGRESS is not None:
        PROGRESS.note(text)


def written_line(what, path) -> str:
    """The one wording of every command for a file it wrote: ``"<what> written to <path>"``."""
    return f"{what} written to {path}"


def progress_update(detail, fraction=None):
    """Say how far the running command's current stage has got (see :class:`Progress`)."""
    if PROGRESS is not None:
        PROGRESS.update(detail, fraction)


def _load(part_arg):
    from ..parts.builtin import resolve_part

    return resolve_part(part_arg)


def _analyse(part_arg):
    """(spec, hull, gamma) for a part argument."""
    from .. import convex_hull, grasp_function

    progress(f"reading {part_arg}")
    spec = _load(part_arg)
    try:
        progress("convex hull")
        hull = convex_hull(spec)
        progress("grasp function")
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
    from ..mechanics import frictional_orientations

    progress(f"frictional orientations at mu = {mu}")
    return _named(where, frictional_orientations, hull, mu)


def _named(where, fn, *args):
    try:
        return fn(*args)
    except ExactGraspError as e:
        if str(where) not in str(e):
            raise ExactGraspError(f"{where}: {e}") from e
        raise


def _exact(v) -> str:
    return str(v)


def _sorted_intervals(F):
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


def _period_text(gamma):
    per = gamma.period_degrees()
    return "every rotation (a disk)" if per == 0.0 else f"{per:g} deg"


#: exact values longer than this are abbreviated in tables (never in JSON)
TABLE_EXACT_WIDTH = 40


def _abbrev(text, width=None) -> str:
    """An exact value for a table column: whole when short, otherwise its
    first characters and "..." (``--json`` prints every value whole)."""
    width = TABLE_EXACT_WIDTH if width is None else width
    text = str(text)
    if len(text) <= width:
        return text
    return text[: width - 3] + "..."


def _abbrev_note(rows, columns) -> str:
    """The note under a table when some exact value was abbreviated."""
    if any(len(str(r[c])) > TABLE_EXACT_WIDTH for r in rows for c in columns):
        return (f"\n(exact values longer than {TABLE_EXACT_WIDTH} characters are abbreviated with '...'; "
                f"--json prints them whole)")
    return ""


def _table(rows, headers, align, exact_columns=()):
    note = _abbrev_note(rows, exact_columns)
    if note:
        rows = [[_abbrev(c) if i in exact_columns else c for i, c in enumerate(r)] for r in rows]
    return _table_body(rows, headers, align) + note


def _table_body(rows, headers, align):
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
    return str(mu) if mu.denominator == 1 else f"{mu} = {display_float(mu):g}"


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


def _pieces_table(gamma) -> str:
    from ..numbers.orientation import display_end_degrees

    rows = []
    for i, p in enumerate(gamma.pieces, 1):
        s = p.start.degrees()
        e = display_end_degrees(p.start, p.end, p.full)
        rows.append([str(i), p.kind, f"{s:.4f}", f"{e:.4f}",
                     "-" if p.fixed is None else f"{p.fixed.degrees():.4f}",
                     str(p.start), "-" if p.fixed is None else str(p.fixed)])
    return _table(rows, ["#", "kind", "start deg", "end deg", "fixed deg", "start (exact)", "fixed (exact)"],
                  [">", "<", ">", ">", ">", "<", "<"], exact_columns=(5, 6))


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
                  [">", ">", ">", ">", "<", "<"], exact_columns=(4, 5))


def _render(plot_fn, *args, format="png", **kw) -> bytes:
    progress("plotting")
    buf = io.BytesIO()
    if plot_fn.__name__ == "plot_part":
        kw.setdefault("progress", lambda text: progress(f"plotting: {text}"))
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


def _plot_mu(mu) -> str:
    return str(mu) if mu.denominator == 1 else f"{mu} = {display_float(mu):g}"


def run_interruptible(fn):
    """Run ``fn()`` (returning an exit status) so that Ctrl-C is honoured at
    once, even while the work is inside a long flint call (a C call that
    holds the GIL: no Python signal handler can run until it returns).

    On POSIX the work runs in a forked child with the default SIGINT action
    (the terminal's Ctrl-C, or a SIGINT sent to the parent, which passes it
    on, kills the child wherever it is); the parent only waits, so its
    KeyboardInterrupt arrives at once.  Then the child is killed and the
    status is 130 with no message and no traceback.  Output files are
    written by the child through :func:`_atomic_write` (a temporary file
    renamed into place), so an interrupted run leaves no output file.
    Elsewhere ``fn`` runs in-process."""
    import signal

    if not hasattr(os, "fork") or os.environ.get("EXACTGRASP_NO_FORK"):
        return fn()
    sys.stdout.flush()
    sys.stderr.flush()
    pid = os.fork()
    if pid == 0:  # the child: do the work, die at once on SIGINT
        status = 1
        try:
            signal.signal(signal.SIGINT, signal.SIG_DFL)
            status = fn()
        except SystemExit as e:
            status = e.code if isinstance(e.code, int) else (0 if e.code is None else 1)
        except BaseException:  # EXACTGRASP_DEBUG re-raises: show the traceback
            import traceback
            traceback.print_exc()
            status = 1
        finally:
            try:
                sys.stdout.flush()
                sys.stderr.flush()
            except BaseException:
                pass
            os._exit(status if isinstance(status, int) else 1)
    try:
        while True:
            try:
                _, st = os.waitpid(pid, 0)
                break
            except ChildProcessError:  # pragma: no cover
                return 1
    except KeyboardInterrupt:
        try:
            os.kill(pid, signal.SIGKILL)
            os.waitpid(pid, 0)
        except OSError:
            pass
        return 130
    if os.WIFSIGNALED(st):
        sig = os.WTERMSIG(st)
        return 130 if sig == signal.SIGINT else 128 + sig
    return os.WEXITSTATUS(st)
