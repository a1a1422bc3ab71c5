"""Command-line options: the parser, the checks every command makes before any
work (friction model and mu, orientations, output paths), and the error a
user's option causes (:class:`UsageError`).  Conventions: docs/conventions.md."""
from __future__ import annotations

import argparse
import os
from fractions import Fraction
from typing import NamedTuple

from ..errors import ExactGraspError

__all__ = ["PROG", "MODELS", "READINGS", "MU_HELP", "CONES_TOLERANCE_DEG", "MAX_DEGREES", "UsageError",
           "Parser", "ArgError", "parse_mu_option", "check_model", "near_orientation", "ThetaArg",
           "parse_theta", "check_cones_robust", "check_plot_target", "check_writable"]


PROG = "exactgrasp"


#: friction models (docs/conventions.md, "Friction")
MODELS = ("zero", "deterministic", "nondeterministic")


#: readings of each model, default first (the library's DETERMINISTIC_READINGS
#: and NONDETERMINISTIC_READINGS; a test checks they agree)
READINGS = {"zero": (), "deterministic": ("path", "literal"), "nondeterministic": ("wedge", "interval")}


MU_HELP = "an exact rational >= 0 such as 1/4 or 0.25"


#: a degree value closer than this to a boundary of F is refused (see parse_theta)
CONES_TOLERANCE_DEG = 1e-9


#: the largest degree value an angle option accepts (larger ones are typing errors, and their float
#: stand-ins lose all meaning)
MAX_DEGREES = 10 ** 6


class UsageError(ExactGraspError):
    """A command-line option that is invalid or not available."""


class Parser(argparse.ArgumentParser):
    """argparse that raises instead of exiting, so :func:`main` returns."""

    def error(self, message):
        raise ArgError(self, message)


class ArgError(Exception):
    def __init__(self, parser, message):
        super().__init__(message)
        self.parser = parser


def parse_mu_option(text):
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


def check_model(args):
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
    mu = parse_mu_option(args.mu)
    if mu is None:
        raise UsageError(f"--model {model} needs --mu MU, {MU_HELP}")
    return model, args.reading or READINGS[model][0], mu


_EXACT_45 = ((1, 0), (1, 1), (0, 1), (-1, 1), (-1, 0), (-1, -1), (0, -1), (1, -1))


def near_orientation(deg: float):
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
    theta = near_orientation(float(deg))
    note = (f"{text} deg is not an exact orientation (its tangent is irrational); used the exact orientation "
            f"{theta}, within 1e-10 deg of it; give --cones 'atan2(Y, X)' to decide an exact orientation")
    return ThetaArg(theta, False, note, float(deg))


def check_cones_robust(text, theta_deg, F):
    """For a degree value: its exact stand-in must be decided (exactly) like
    the stand-ins of its neighbours CONES_TOLERANCE_DEG away."""
    here = F.contains(near_orientation(theta_deg))
    for d in (-CONES_TOLERANCE_DEG, CONES_TOLERANCE_DEG):
        if F.contains(near_orientation(theta_deg + d)) != here:
            raise UsageError(f"--cones {text}: within {CONES_TOLERANCE_DEG:g} deg of a boundary of F; "
                             f"give the orientation exactly as atan2(Y, X) (the JSON of 'exactgrasp "
                             f"frictional' lists the boundaries)")


def check_plot_target(path):
    """Fail before any computation when a plot cannot be written there."""
    from ..plotting import SUPPORTED_FORMATS

    ext = os.path.splitext(path)[1].lstrip(".").lower()
    if ext and ext not in SUPPORTED_FORMATS:
        raise UsageError(f"{path}: unsupported plot format '.{ext}' (use one of "
                         + ", ".join("." + f for f in SUPPORTED_FORMATS) + ")")
    check_writable(path)
    return ext or "png"


def check_writable(path):
    if os.path.isdir(path):
        raise UsageError(f"{path}: is a directory")
    parent = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(parent):
        raise UsageError(f"{path}: directory {parent} does not exist")
    if not os.access(parent, os.W_OK):
        raise UsageError(f"{path}: directory {parent} is not writable")
