"""A sweep's catalogue: the parts it runs over (docs/sweep.md).

Each CATALOGUE argument is one of:

* a generator spec ``random:FAMILY[:KEY=VALUE...]`` (:mod:`exactgrasp.sweep.families`);
* a folder: its files whose names end in one of :data:`PART_SUFFIXES`
  (part files, and drawings for the loader's drawing import), in name order;
* a glob such as ``parts/*.json`` or ``cad/**/*.dxf``: the files it matches;
* a file, or the name of a built-in part (``exactgrasp parts``).

Only the bytes are read here.  Parsing happens on the workers, through the
loader's own :func:`~exactgrasp.parts.builtin.resolve_part`, so a file the
loader refuses becomes an ``error`` row naming the problem, never a lost run.
"""
from __future__ import annotations

import glob
import os
from typing import NamedTuple

from ..errors import ExactGraspError

__all__ = ["Entry", "PART_SUFFIXES", "resolve_catalogue"]

#: the file names a folder contributes: part files and drawings
PART_SUFFIXES = (".json", ".dxf", ".svg")
#: larger files are not read whole (the loader refuses them anyway)
MAX_READ = 20 * 2 ** 20 + 1


class Entry(NamedTuple):
    """One part of a catalogue: ``label`` (the ``part`` column), the file
    name the loader sees, and the file's bytes."""

    label: str
    filename: str
    data: bytes


def _read(path) -> bytes:
    try:
        with open(path, "rb") as f:
            return f.read(MAX_READ)
    except OSError as e:
        raise ExactGraspError(f"{path}: {e.strerror or e}") from None


def _files(paths):
    return [Entry(p, os.path.basename(p), _read(p)) for p in paths]


def resolve_catalogue(args) -> list:
    """The entries of the CATALOGUE arguments, in order, without duplicates
    (a file named twice is run once)."""
    from ..parts.builtin import builtin_bytes, builtin_names
    from .families import parse_generator_spec, part_bytes

    out, seen = [], set()

    def add(entries):
        for e in entries:
            if e.label not in seen:
                seen.add(e.label)
                out.append(e)

    for arg in args:
        if arg.startswith("random:"):
            spec = parse_generator_spec(arg)
            add(Entry(spec.label(i), spec.label(i) + ".json", part_bytes(spec.part(i))) for i in range(spec.count))
        elif os.path.isdir(arg):
            names = sorted(f for f in os.listdir(arg) if f.lower().endswith(PART_SUFFIXES)
                           and os.path.isfile(os.path.join(arg, f)))
            if not names:
                raise ExactGraspError(f"{arg}: the folder has no part files (names ending in "
                                      + ", ".join(PART_SUFFIXES) + ")")
            add(_files(os.path.join(arg, f) for f in names))
        elif os.path.isfile(arg):
            add(_files([arg]))
        elif any(c in arg for c in "*?["):
            paths = sorted(p for p in glob.glob(arg, recursive=True) if os.path.isfile(p))
            if not paths:
                raise ExactGraspError(f"{arg}: the pattern matches no file")
            add(_files(paths))
        elif arg in builtin_names():
            add([Entry(arg, f"{arg}.json", builtin_bytes(arg))])
        else:
            raise ExactGraspError(f"{arg}: no such file or folder, no file matches it, and it is neither a "
                                  f"built-in part nor a generator spec (random:FAMILY:...)")
    return out
