"""Exact import of CAD drawings (SVG, DXF) as parts (docs/cad-import.md).

:func:`import_drawing` reads a drawing into the part-file object of one
closed outline (docs/conventions.md, "Part files"); :func:`load_drawing`
validates it into a :class:`~exactgrasp.parts.model.PartSpec`, as
:func:`~exactgrasp.parts.loader.load_part` does for a JSON file.  The
readers live in :mod:`exactgrasp.cad.svg` and :mod:`exactgrasp.cad.dxf`;
the outline model and the conversion in :mod:`exactgrasp.cad.outline`.

Every problem is a :class:`~exactgrasp.errors.DrawingError`: one line naming
the file and the element or entity.
"""
from __future__ import annotations

import os
from pathlib import Path

from ..errors import DrawingError, LimitExceededError

__all__ = ["DRAWING_SUFFIXES", "is_drawing", "import_drawing", "load_drawing", "read_outlines", "MAX_DRAWING_BYTES"]

#: file suffixes read as drawings (case-insensitive)
DRAWING_SUFFIXES = (".svg", ".dxf")
MAX_DRAWING_BYTES = 20 * 1024 * 1024
#: two outlines whose areas are this close (relative) are a tie for ``largest``
LARGEST_TIE = 1e-9


def is_drawing(path) -> bool:
    return Path(str(path)).suffix.lower() in DRAWING_SUFFIXES


def read_outlines(path) -> list:
    """The closed outlines of a drawing, in the order the file lists them."""
    from .outline import DrawingProblem

    source = str(path)
    try:
        size = os.stat(path).st_size
    except OSError as e:
        raise DrawingError(f"cannot read the file: {e.strerror or e}", file=source) from None
    if size > MAX_DRAWING_BYTES:
        raise LimitExceededError(f"file of {size} bytes is over the limit of {MAX_DRAWING_BYTES} bytes", file=source)
    suffix = Path(source).suffix.lower()
    try:
        if suffix == ".svg":
            from .svg import read_svg
            outlines = read_svg(path)
        elif suffix == ".dxf":
            from .dxf import read_dxf
            outlines = read_dxf(path)
        else:
            raise DrawingProblem(None, f"not a drawing (read: {', '.join(DRAWING_SUFFIXES)})")
        if not outlines:
            raise DrawingProblem(None, "empty drawing: no closed outline")
        from .outline import check_simple
        for o in outlines:
            check_simple(o)
    except DrawingProblem as e:
        raise DrawingError(e.problem, file=source, where=e.where) from None
    except RecursionError:
        raise DrawingError("the drawing is nested too deeply", file=source) from None
    return outlines


def import_drawing(path, outline=None) -> dict:
    """The part-file object of one closed outline of the drawing at ``path``.

    ``outline``: None (the drawing must have exactly one outline), an int
    N >= 1 (the N-th outline in file order) or ``"largest"`` (the one of
    largest area, computed to 30 digits by
    :func:`~exactgrasp.cad.outline.outline_area`; areas within a relative
    ``LARGEST_TIE`` of each other are a tie, refused).
    """
    from .outline import outline_area, part_dict

    source = str(path)
    outlines = read_outlines(path)
    n = len(outlines)
    if outline is None:
        if n > 1:
            names = "; ".join(o.where for o in outlines[:4]) + ("; ..." if n > 4 else "")
            raise DrawingError(f"{n} outlines ({names}): choose one with 'exactgrasp import --outline N' "
                               f"(1 to {n}) or '--outline largest'", file=source)
        k = 0
    elif outline == "largest":
        areas = sorted(((outline_area(o), i) for i, o in enumerate(outlines)), reverse=True)
        if n > 1 and areas[0][0] - areas[1][0] <= LARGEST_TIE * areas[0][0]:
            raise DrawingError(f"--outline largest: {outlines[areas[0][1]].where} and {outlines[areas[1][1]].where} "
                               f"have the same area (to {LARGEST_TIE:g}); choose one with --outline N", file=source)
        k = areas[0][1]
    else:
        if not isinstance(outline, int) or not 1 <= outline <= n:
            raise DrawingError(f"--outline {outline}: the drawing has {n} outline{'s' if n > 1 else ''} "
                               f"(1 to {n})", file=source)
        k = outline - 1
    o = outlines[k]
    desc = f"imported from {Path(source).name}: {o.where}" + (f" (outline {k + 1} of {n})" if n > 1 else "")
    return part_dict(o, Path(source).stem, desc)


def load_drawing(path, outline=None):
    """The validated part (PartSpec) of a drawing's outline."""
    from ..parts.loader import part_from_dict

    return part_from_dict(import_drawing(path, outline), source=str(path))
