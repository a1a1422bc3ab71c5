"""Built-in example parts (floor 3), shipped as JSON in ``exactgrasp/data``.

>>> "hexagon" in builtin_names()
True
>>> len(load_builtin("hexagon").points)
6
"""
from __future__ import annotations

from importlib import resources
from pathlib import Path

from ..errors import PartFileError
from .loader import load_part, loads_part
from .model import PartSpec

__all__ = ["builtin_names", "builtin_bytes", "load_builtin", "resolve_part"]

_SUFFIX = ".json"


def _data_dir():
    return resources.files("exactgrasp").joinpath("data")


def builtin_names() -> list:
    """Sorted names of the built-in parts (file stems in ``exactgrasp/data``)."""
    return sorted(entry.name[: -len(_SUFFIX)] for entry in _data_dir().iterdir()
                  if entry.name.endswith(_SUFFIX) and entry.is_file())


def builtin_bytes(name: str) -> bytes:
    """The part file of the built-in part ``name``, as shipped (its bytes)."""
    if name not in builtin_names():
        raise PartFileError(f"not a built-in part (built-ins: {', '.join(builtin_names())})", file=name)
    return _data_dir().joinpath(name + _SUFFIX).read_bytes()


def load_builtin(name: str) -> PartSpec:
    """The built-in part ``name`` (see :func:`builtin_names`).

    Raises
    ------
    PartFileError
        ``name`` is not a built-in part.
    """
    if name not in builtin_names():
        raise PartFileError(f"no built-in part of this name (built-ins: {', '.join(builtin_names())})",
                            file=name)
    text = _data_dir().joinpath(name + _SUFFIX).read_text(encoding="utf-8")
    return loads_part(text, source=f"builtin:{name}")


def resolve_part(arg) -> PartSpec:
    """A part from a command-line argument: the file ``arg`` if it exists,
    otherwise the built-in part of that name.

    Raises
    ------
    PartFileError
        Neither a file nor a built-in name (or the file is invalid).
    """
    path = Path(arg)
    if path.is_file():
        return load_part(path)
    name = str(arg)
    if name in builtin_names():
        return load_builtin(name)
    raise PartFileError(f"no such file, and not a built-in part (built-ins: {', '.join(builtin_names())})",
                        file=name)
