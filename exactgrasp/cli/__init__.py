"""The ``exactgrasp`` command line (the top floor: parse, call, print, plot).

Sub-commands::

    exactgrasp grasp PART [--json] [--plot FILE.png] [--model MODEL] [--mu MU] [--reading READING]
    exactgrasp frictional PART --mu MU [--json] [--plot FILE.png] [--cones THETA]
    exactgrasp bounds PART [--json]
    exactgrasp closedform FAMILY [--json]
    exactgrasp show PART [--plot FILE.png] [--json]
    exactgrasp plan PART [--model MODEL] [--mu MU] [--reading R] [--json] [--plot F.png] [--graph FILE]
    exactgrasp sweep CATALOGUE... --mu LIST --tasks LIST -o OUT.parquet [--workers N | --scheduler ADDR]
    exactgrasp symmetral PART [-o B.json] [--plot F.png] [--json]
    exactgrasp dual PART --mu MU [-o DUAL.json] [--plot F.png] [--json]
    exactgrasp realise PIECES.json [--mu MU] [-o P.json] [--json]
    exactgrasp critical PART --model deterministic|nondeterministic [--reading R] [--json]
    exactgrasp demo [--out DIR]
    exactgrasp simulate PART [--mu MU] --start DEG [--plan DEG,DEG,...] [--animate F.gif] [--json]
    exactgrasp explore PART [--mu LIST] [--plan] [--reading R] -o PAGE.html
    exactgrasp import DRAWING -o PART.json [--outline N|largest]
    exactgrasp parts [--dump NAME [-o FILE]]

``PART`` is a part file (JSON, docs/conventions.md "Part files"), a drawing
(``.svg`` or ``.dxf`` with one outline, docs/cad-import.md) or the name of a
built-in part (``exactgrasp parts`` lists them).

Layout: one module per command group (``grasp``, ``friction``, ``closedform``,
``show``, ``demo``, ...), each with a ``register(subparsers)`` that adds its
sub-commands and sets ``func``; the shared pieces are public modules:
:mod:`.options` (the parser and option checks), :mod:`.progress` (the one
progress display), :mod:`.analysis` (reading and analysing the named part),
:mod:`.output` (tables, JSON, plots, atomic files) and :mod:`.interrupt`.  A new command group is a new module
listed in :data:`COMMAND_MODULES`.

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

import importlib
import os
import sys

from .. import __version__
from ..errors import ExactGraspError
from .options import ArgError, MODELS, PROG, Parser, READINGS, UsageError, parse_theta  # noqa: F401
from .friction import bounds_report, frictional_report
from .grasp import grasp_report, nondeterministic_report
from .show import show_report

__all__ = ["main", "build_parser", "grasp_report", "show_report", "frictional_report", "nondeterministic_report",
           "bounds_report", "parse_theta", "MODELS", "READINGS", "COMMAND_MODULES"]

#: the command-group modules, in the order their commands are listed by --help
COMMAND_MODULES = ("grasp", "friction", "closedform", "show", "plan", "simulate", "dual", "realise", "critical",
                   "explore", "importcmd", "sweep", "demo")


def build_parser():
    p = Parser(prog=PROG, description="Exact mechanics of parallel-jaw grasping (Rao & Goldberg 1994).",
               epilog="PART is a part file (JSON), a drawing (.svg, .dxf) or a built-in part name; see 'exactgrasp parts'.")
    p.add_argument("--version", action="version", version=f"{PROG} {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    for name in COMMAND_MODULES:
        importlib.import_module(f"{__name__}.{name}").register(sub)
    return p


def _one_line(msg) -> str:
    return " ".join(str(msg).split()) or "unknown error"


def _os_error_text(e: OSError) -> str:
    if e.filename is not None and e.strerror:
        return f"{e.filename}: {e.strerror}"
    return str(e)


class _SafeText:
    """A text stream whose ``write`` never fails on characters the stream's
    encoding cannot take (a part named with a lone surrogate, say): they are
    written as backslash escapes instead."""

    def __init__(self, stream):
        self.stream = stream

    def write(self, text):
        try:
            return self.stream.write(text)
        except UnicodeEncodeError:
            enc = getattr(self.stream, "encoding", None) or "utf-8"
            return self.stream.write(text.encode(enc, "backslashreplace").decode(enc))

    def __getattr__(self, name):
        return getattr(self.stream, name)


def _guarded(work, err) -> int:
    """``work()`` with main()'s error handling (used in the worker process of
    :func:`exactgrasp.cli.interrupt.run_interruptible`, where exceptions must
    become an exit status and one line, not a traceback)."""
    try:
        return work()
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


def main(argv=None) -> int:
    """Run the command line; returns the exit status (never raises SystemExit
    for errors it reports)."""
    err = _SafeText(sys.stderr)
    parser = build_parser()

    def run():
        try:
            args = parser.parse_args(argv)
        except ArgError as e:
            e.parser.print_usage(err)
            err.write(f"{PROG}: error: {_one_line(e)}\n")
            return 2
        except SystemExit as e:  # --help, --version
            return int(e.code or 0) if not isinstance(e.code, str) else 2
        from . import interrupt, progress

        def work():
            with progress.Progress(err) as progress.PROGRESS:
                try:
                    return args.func(args, progress.OutputAfterProgress(_SafeText(sys.stdout), progress.PROGRESS))
                finally:
                    progress.PROGRESS = None
        if argv is None and not getattr(args, "in_process", False):
            # the real command line: Ctrl-C must work inside flint too (a command
            # whose work runs elsewhere, like sweep, stays in process to clean up)
            return interrupt.run_interruptible(lambda: _guarded(work, err))
        return work()

    return _guarded(run, err)
