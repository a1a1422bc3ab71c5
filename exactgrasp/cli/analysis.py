"""Reading and analysing the part a command names, with the part named in every
one-line error (the hull and the friction code do not know its file)."""
from __future__ import annotations

from ..errors import ExactGraspError
from . import progress

__all__ = ["load", "analyse", "part_name", "friction_set", "named"]


def load(part_arg):
    from ..parts.builtin import resolve_part

    return resolve_part(part_arg)


def analyse(part_arg):
    """(spec, hull, gamma) for a part argument."""
    from .. import convex_hull, grasp_function

    progress.stage(f"reading {part_arg}")
    spec = load(part_arg)
    try:
        progress.stage("convex hull")
        hull = convex_hull(spec)
        progress.stage("grasp function")
        gamma = grasp_function(hull)
    except ExactGraspError as e:
        # name the part in the one-line message (the hull does not know its file)
        where = getattr(spec, "source", None) or part_arg
        if str(where) not in str(e):
            raise ExactGraspError(f"{where}: {e}") from e
        raise
    return spec, hull, gamma


def part_name(spec, hull):
    return getattr(spec, "name", None) or getattr(hull, "name", None) or "part"


def friction_set(hull, mu, where):
    """F at mu, with the part named in a one-line error."""
    from ..mechanics import frictional_orientations

    progress.stage(f"frictional orientations at mu = {mu}")
    return named(where, frictional_orientations, hull, mu)


def named(where, fn, *args):
    try:
        return fn(*args)
    except ExactGraspError as e:
        if str(where) not in str(e):
            raise ExactGraspError(f"{where}: {e}") from e
        raise
