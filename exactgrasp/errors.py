"""One exception tree for exactgrasp (STYLE.md, item 7).

Every error a user can cause is an :class:`ExactGraspError`; the CLI turns it
into one line and a non-zero exit.  Anything else reaching the user is a bug.
"""

__all__ = [
    "ExactGraspError",
    "PartFileError",
    "DegeneratePartError",
    "UnsupportedError",
    "LimitExceededError",
    "DrawingError",
]


class ExactGraspError(Exception):
    """Root of all exactgrasp errors."""


class PartFileError(ExactGraspError):
    """A part file (or part description) is malformed.

    The message names the file, the field and the problem, in one line.
    """

    def __init__(self, problem, *, file=None, field=None):
        self.file, self.field, self.problem = file, field, problem
        where = []
        if file is not None:
            where.append(str(file))
        if field is not None:
            where.append(f"field '{field}'")
        prefix = ": ".join(where)
        super().__init__(f"{prefix}: {problem}" if prefix else problem)


class DegeneratePartError(PartFileError):
    """The part has no interior (fewer than three non-collinear points, zero area)."""


class LimitExceededError(PartFileError):
    """An input is larger than a documented limit (degree, digits, counts)."""


class UnsupportedError(ExactGraspError):
    """A valid request that this version does not implement (said plainly)."""


class DrawingError(PartFileError):
    """A CAD drawing (SVG, DXF) that cannot be imported exactly; the message
    names the file, the element or entity, and the problem, in one line."""

    def __init__(self, problem, *, file=None, where=None):
        self.where = where
        super().__init__(f"{where}: {problem}" if where else problem, file=file)
