"""Transitional: the former shared module of the command line, split into
public modules -- :mod:`.options` (the parser and option checks),
:mod:`.progress` (the one progress display), :mod:`.analysis` (reading and
analysing the named part), :mod:`.output` (tables, JSON, plots, atomic
files) and :mod:`.interrupt` (Ctrl-C inside flint).

Nothing in exactgrasp imports this module; it maps the old names to the new
ones so that code written against it keeps working while it is moved over.
Import from the modules above instead."""
from __future__ import annotations

from .analysis import *  # noqa: F401,F403
from .interrupt import *  # noqa: F401,F403
from .options import *  # noqa: F401,F403
from .output import *  # noqa: F401,F403
from .progress import OutputAfterProgress, Progress  # noqa: F401
from . import analysis, interrupt, options, output, progress as _progress_module

CONES_TOLERANCE_DEG = options.CONES_TOLERANCE_DEG
MAX_DEGREES = options.MAX_DEGREES
MODELS = options.MODELS
PROG = options.PROG
READINGS = options.READINGS
TABLE_EXACT_WIDTH = output.TABLE_EXACT_WIDTH
ThetaArg = options.ThetaArg
UsageError = options.UsageError
_ArgError = options.ArgError
_MU_HELP = options.MU_HELP
_PIECES_NOTE = output.PIECES_NOTE
_Parser = options.Parser
_abbrev = output.abbrev
_abbrev_note = output.abbrev_note
_analyse = analysis.analyse
_atomic_write = output.atomic_write
_check_cones_robust = options.check_cones_robust
_check_model = options.check_model
_check_plot_target = options.check_plot_target
_check_writable = options.check_writable
_counts = output.counts_text
_exact = output.exact_text
_f_summary = output.f_summary
_friction = analysis.friction_set
_intervals_table = output.intervals_table
_json_text = output.json_text
_load = analysis.load
_model_line = output.model_line
_mu_text = output.mu_text
_named = analysis.named
_near_orientation = options.near_orientation
_parse_mu = options.parse_mu_option
_part_name = analysis.part_name
_period_text = output.period_text
_pieces_table = output.pieces_table
_plot_mu = output.plot_mu
_render = output.render
_sorted_intervals = output.sorted_intervals
_table = output.table
_table_body = output.table_body
parse_theta = options.parse_theta
progress = _progress_module.stage
progress_note = _progress_module.note
progress_update = _progress_module.update
run_interruptible = interrupt.run_interruptible
written_line = output.written_line


def __getattr__(name):  # PROGRESS lives in .progress, set per command
    if name == "PROGRESS":
        return _progress_module.PROGRESS
    raise AttributeError(name)
