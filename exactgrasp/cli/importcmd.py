"""``exactgrasp import``: a CAD drawing (SVG, DXF) as an exact part file
(docs/cad-import.md).

Every command also reads a ``.svg`` or ``.dxf`` drawing wherever it takes a
PART (the drawing must have one outline there; ``import --outline`` picks one
of several)."""
from __future__ import annotations

from . import progress
from .options import UsageError, check_writable
from .output import atomic_write, json_text


def _outline_arg(text):
    if text is None or text == "largest":
        return text
    try:
        n = int(text)
    except ValueError:
        n = 0
    if n < 1 or str(n) != text.strip():
        raise UsageError(f"--outline {text}: give a number N >= 1 or 'largest'")
    return n


def _cmd_import(args, out):
    from ..cad import import_drawing, is_drawing
    from ..parts.loader import part_from_dict

    outline = _outline_arg(args.outline)
    if not is_drawing(args.drawing):
        raise UsageError(f"{args.drawing}: not a drawing (import reads .svg and .dxf files)")
    check_writable(args.output)
    progress.stage(f"reading {args.drawing}")
    part = import_drawing(args.drawing, outline)
    progress.stage("checking the part")
    part_from_dict(part, source=args.drawing)  # the file written is a valid part
    atomic_write(args.output, json_text(part))
    counts = [f"{len(part.get('polygon', part.get('points', [])))} vertices"]
    if "arcs" in part:
        counts.append(f"{len(part['arcs'])} circular arcs")
    if "curves" in part:
        counts.append(f"{len(part['curves'])} curves")
    out.write(f"{args.output}: {part['description']}; {', '.join(counts)}\n")
    return 0


def register(sub):
    p = sub.add_parser("import", help="a CAD drawing (SVG, DXF) as an exact part file",
                       description="Read one closed outline of an SVG or DXF drawing exactly (numbers as written) "
                                   "and write it as a part file (docs/cad-import.md).")
    p.add_argument("drawing", metavar="DRAWING", help="an .svg or .dxf file")
    p.add_argument("-o", "--output", metavar="PART.json", required=True, help="the part file to write")
    p.add_argument("--outline", metavar="N|largest",
                   help="which closed outline, when the drawing has several: N (1 = first in the file) or 'largest'")
    p.set_defaults(func=_cmd_import)
