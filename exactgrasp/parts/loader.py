"""Loading and validating part files (floor 3).

A part file is a JSON object (docs/conventions.md, "Part files").  The part
is the convex hull of everything the file lists; several geometry keys may be
combined.  Top-level keys:

``name``
    A non-empty string; defaults to the file's stem (``"part"`` without a file).
``description``
    Free text, ignored.
``polygon``: ``[[x, y], ...]``
    At least 3 points, not all collinear.
``points``: ``[[x, y], ...]``
    Extra points (any number, up to the limit).
``curves``: ``[{"x": X, "y": Y, "t": [T0, T1]}, ...]``
    Rational arcs: X, Y are rational functions of ``t`` with rational
    coefficients (:func:`~exactgrasp.parts.expr.parse_rational_function`),
    T0 < T1 rational, no pole on the closed range, not both constant.
``arcs``: ``[{"center": [X, Y], "from": [X0, Y0], "to": [X1, Y1]}, ...]``
    Circular arcs, counter-clockwise from "from" to "to" about "center",
    turning by less than 180 degrees, |from - center| = |to - center|
    exactly; coordinates are any exact numbers (also algebraic).
``ellipse``: ``{"a": A, "b": B}``
    Centred at the origin, semi-axis ``a`` on x and ``b`` on y (positive
    rationals); four quarter arcs.
``rectangle``: ``{"w": W, "h": H}``
    Centred at the origin, width on x (positive exact numbers).
``regular_polygon``: ``{"n": N, "r": R}``
    Vertices ``r (cos 2 pi k/n, sin 2 pi k/n)``, exact; n in 3, 4, 6, 8, 12.
``disk``: ``{"r": R}``
    Circle of radius ``r`` (positive rational) about the origin; four
    quarter arcs ``x = r(1-t^2)/(1+t^2), y = 2rt/(1+t^2)``, ``t`` in [0, 1],
    turned by multiples of 90 degrees so that they meet exactly.
``sector``: ``{"r": R, "t": T}``
    The arc ``x = r(1-u^2)/(1+u^2), y = 2ru/(1+u^2)``, ``u`` in [-T, T], and
    the apex (0, 0): a circular sector of angle ``4 atan(T)``; rational
    ``0 < T <= 1`` (at most a half disk, so that the hull is the sector).
``stadium``: ``{"r": R, "l": L}``
    Two semicircles of radius ``r`` centred at (-l/2, 0) and (l/2, 0), listed
    as curves only (the hull adds the straight sides); positive rationals.

Exact numbers are JSON integers or strings
(:func:`~exactgrasp.parts.expr.parse_number`).

Every problem raises :class:`~exactgrasp.errors.PartFileError` (or a
subclass) with a one-line message ``FILE: field 'F': problem``; sizes over a
limit raise :class:`~exactgrasp.errors.LimitExceededError`, a polygon without
area :class:`~exactgrasp.errors.DegeneratePartError`.  Limits: files up to
``MAX_FILE_BYTES`` (20 MiB), at most ``MAX_POINTS`` (100,000) points and
``MAX_CURVES`` (10,000) curves, and the expression limits of
:mod:`exactgrasp.parts.expr`.

>>> spec = part_from_dict({"name": "tri", "polygon": [[0, 0], [1, 0], ["1/2", "sqrt(3)/2"]]})
>>> spec.points[2][1] ** 2
Real(3/4)
"""
from __future__ import annotations

import json
import os
from fractions import Fraction
from pathlib import Path

from ..errors import DegeneratePartError, LimitExceededError, PartFileError
from ..numbers import Real, certified_sign
from ..numbers.real import simplify_number as _simplify
from .expr import ExprError, ExprLimitError, parse_number, parse_rational_function
from .circles import CircleArc, make_circle_arc
from .model import PartSpec, RationalArc

__all__ = [
    "load_part",
    "loads_part",
    "part_from_dict",
    "MAX_FILE_BYTES",
    "MAX_POINTS",
    "MAX_CURVES",
    "REGULAR_POLYGON_SIDES",
]

MAX_FILE_BYTES = 20 * 1024 * 1024
MAX_POINTS = 100_000
MAX_CURVES = 10_000
#: The n for which cos(2 pi / n) and sin(2 pi / n) are written with square roots here.
REGULAR_POLYGON_SIDES = (3, 4, 6, 8, 12)
_HALF = Fraction(1, 2)

_SHAPE_KEYS = {
    "ellipse": ("a", "b"),
    "rectangle": ("w", "h"),
    "regular_polygon": ("n", "r"),
    "disk": ("r",),
    "sector": ("r", "t"),
    "stadium": ("r", "l"),
}
_GEOMETRY_KEYS = ("polygon", "points", "curves", "arcs") + tuple(_SHAPE_KEYS)
_TOP_KEYS = ("name", "description") + _GEOMETRY_KEYS


# ------------------------------------------------------------ entry points

def load_part(path) -> PartSpec:
    """Read and validate the part file at ``path``; a ``.svg`` or ``.dxf``
    file is read as a drawing with one outline (:func:`exactgrasp.cad.load_drawing`).

    Raises
    ------
    PartFileError
        The file cannot be read, is not JSON, or is not a valid part.
    LimitExceededError
        The file is larger than ``MAX_FILE_BYTES`` or lists too much.
    DegeneratePartError
        A polygon whose points are all collinear.
    """
    source = str(path)
    if Path(source).suffix.lower() in (".svg", ".dxf"):  # a drawing: docs/cad-import.md
        from ..cad import load_drawing
        return load_drawing(path)
    try:
        size = os.stat(path).st_size
        if size > MAX_FILE_BYTES:
            raise LimitExceededError(f"file of {size} bytes is over the limit of {MAX_FILE_BYTES} bytes",
                                     file=source)
        with open(path, "rb") as fh:
            data = fh.read(MAX_FILE_BYTES + 1)
    except OSError as e:
        raise PartFileError(f"cannot read the file: {e.strerror or e}", file=source) from None
    if len(data) > MAX_FILE_BYTES:
        raise LimitExceededError(f"file is over the limit of {MAX_FILE_BYTES} bytes", file=source)
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        raise PartFileError(f"not UTF-8 text (byte {e.start})", file=source) from None
    return loads_part(text, source=source)


def loads_part(text: str, source=None) -> PartSpec:
    """Validate a part given as JSON text; ``source`` names it in errors."""
    if len(text) > MAX_FILE_BYTES:
        raise LimitExceededError(f"text is over the limit of {MAX_FILE_BYTES} characters", file=source)
    try:
        data = json.loads(text, object_pairs_hook=_no_duplicates, parse_constant=_no_constant)
    except json.JSONDecodeError as e:
        raise PartFileError(f"invalid JSON at line {e.lineno}, column {e.colno}: {e.msg}", file=source) from None
    except RecursionError:
        raise LimitExceededError("JSON nested too deeply (limit)", file=source) from None
    except _JSONValueError as e:
        raise PartFileError(str(e), file=source) from None
    except ValueError as e:  # Python's limit on the digits of an integer
        raise LimitExceededError(f"a JSON number is over the limit: {e}", file=source) from None
    return part_from_dict(data, source=source)


def part_from_dict(d, source=None) -> PartSpec:
    """Validate a part given as a decoded JSON object (a dict)."""
    ctx = _Ctx(source)
    if not isinstance(d, dict):
        raise ctx.error(f"the top level must be a JSON object, not {_json_type(d)}")
    for key in d:
        if key not in _TOP_KEYS:
            raise ctx.error(f"unknown key (expected one of {', '.join(_TOP_KEYS)})", key)
    if not any(k in d for k in _GEOMETRY_KEYS):
        raise ctx.error(f"no geometry: give at least one of {', '.join(_GEOMETRY_KEYS)}")
    name = _name(ctx, d)
    if "description" in d and not isinstance(d["description"], str):
        raise ctx.error("must be a string", "description")
    points, curves = [], []
    for key, value in d.items():
        if key in _GEOMETRY_KEYS:
            p, c = _READERS[key](ctx, value, key)
            points += p
            curves += c
            if len(points) > MAX_POINTS:
                raise ctx.limit(f"more than {MAX_POINTS} points in all (limit)", key)
            if len(curves) > MAX_CURVES:
                raise ctx.limit(f"more than {MAX_CURVES} curves in all (limit)", key)
    if not points and not curves:
        raise ctx.error("the part lists no points and no curves")
    circles = tuple(c for c in curves if isinstance(c, CircleArc))
    curves = [c for c in curves if not isinstance(c, CircleArc)]
    return PartSpec(name, points=tuple(points), curves=tuple(curves), arcs=circles, source=source)


# ---------------------------------------------------------------- context

class _Ctx:
    """The file being read; makes errors that name it."""

    def __init__(self, source):
        self.source = source

    def error(self, problem, field=None, cls=PartFileError):
        return cls(problem, file=self.source, field=field)

    def limit(self, problem, field=None):
        return self.error(problem, field, LimitExceededError)

    def from_expr(self, e: ExprError, field):
        return self.error(str(e), field, LimitExceededError if isinstance(e, ExprLimitError) else PartFileError)


class _JSONValueError(ValueError):
    pass


def _no_duplicates(pairs):
    out = {}
    for k, v in pairs:
        if k in out:
            raise _JSONValueError(f"duplicate key {k!r} in a JSON object")
        out[k] = v
    return out


def _no_constant(name):
    raise _JSONValueError(f"{name} is not valid JSON and not a finite exact number")


def _json_type(v) -> str:
    for t, s in ((bool, "a boolean"), (dict, "an object"), (list, "a list"), (str, "a string"),
                 (int, "an integer"), (float, "a float")):
        if isinstance(v, t):
            return s
    return "null" if v is None else type(v).__name__


def _name(ctx, d) -> str:
    if "name" not in d:
        return Path(ctx.source).stem if ctx.source else "part"
    name = d["name"]
    if not isinstance(name, str) or not name.strip():
        raise ctx.error("must be a non-empty string", "name")
    return name


# ------------------------------------------------------------ exact values

def _number(ctx, value, field):
    try:
        return parse_number(value)
    except ExprError as e:
        raise ctx.from_expr(e, field) from None


def _rational(ctx, value, field) -> Fraction:
    v = _number(ctx, value, field)
    if isinstance(v, Real):
        raise ctx.error(f"must be rational ({v} is irrational)", field)
    return Fraction(v)


def _positive(ctx, value, field, rational=False):
    v = _rational(ctx, value, field) if rational else _number(ctx, value, field)
    if not v > 0:
        raise ctx.error(f"must be positive, got {v}", field)
    return v


def _point(ctx, value, field):
    if not isinstance(value, list) or len(value) != 2:
        raise ctx.error(f"a point is a list [x, y] of two exact numbers, not {_json_type(value)}"
                        + (f" of length {len(value)}" if isinstance(value, list) else ""), field)
    return (_number(ctx, value[0], f"{field}[0]"), _number(ctx, value[1], f"{field}[1]"))


def _point_list(ctx, value, field):
    if not isinstance(value, list):
        raise ctx.error(f"must be a list of points [x, y], not {_json_type(value)}", field)
    if len(value) > MAX_POINTS:
        raise ctx.limit(f"{len(value)} points is over the limit of {MAX_POINTS}", field)
    return [_point(ctx, p, f"{field}[{i}]") for i, p in enumerate(value)]


# ----------------------------------------------------------------- readers

def _read_polygon(ctx, value, field):
    pts = _point_list(ctx, value, field)
    if len(pts) < 3:
        raise ctx.error(f"a polygon needs at least 3 points, got {len(pts)}", field, DegeneratePartError)
    if _all_collinear(pts):
        raise ctx.error(f"all {len(pts)} points are collinear: the polygon has zero area", field,
                        DegeneratePartError)
    return pts, []


def _read_points(ctx, value, field):
    return _point_list(ctx, value, field), []


def _cross_sign(a, b, c) -> int:
    """Exact sign of (b - a) x (c - a)."""
    return certified_sign(lambda ax, ay, bx, by, cx, cy: (bx - ax) * (cy - ay) - (by - ay) * (cx - ax),
                          a[0], a[1], b[0], b[1], c[0], c[1])


def _all_collinear(pts) -> bool:
    a = pts[0]
    b = next((p for p in pts[1:] if p[0] != a[0] or p[1] != a[1]), None)
    if b is None:
        return True
    return all(_cross_sign(a, b, c) == 0 for c in pts[1:])


def _read_curves(ctx, value, field):
    if not isinstance(value, list):
        raise ctx.error(f"must be a list of curves, not {_json_type(value)}", field)
    if len(value) > MAX_CURVES:
        raise ctx.limit(f"{len(value)} curves is over the limit of {MAX_CURVES}", field)
    return [], [_read_curve(ctx, c, f"{field}[{i}]") for i, c in enumerate(value)]


def _read_curve(ctx, c, field) -> RationalArc:
    _check_keys(ctx, c, field, ("x", "y", "t"))
    fx = _ratfunc(ctx, c["x"], f"{field}.x")
    fy = _ratfunc(ctx, c["y"], f"{field}.y")
    t = c["t"]
    if not isinstance(t, list) or len(t) != 2:
        raise ctx.error(f"a t-range is a list [T0, T1] of two exact numbers, not {_json_type(t)}"
                        + (f" of length {len(t)}" if isinstance(t, list) else ""), f"{field}.t")
    t0 = _rational(ctx, t[0], f"{field}.t[0]")
    t1 = _rational(ctx, t[1], f"{field}.t[1]")
    if not t0 < t1:
        raise ctx.error(f"empty t-range [{t0}, {t1}]: need T0 < T1", f"{field}.t")
    if all(len(p) == 1 for p in fx + fy):
        raise ctx.error("x and y are both constant: list a single point under 'points'", field)
    return _arc(ctx, fx, fy, t0, t1, field)


def _read_arcs(ctx, value, field):
    """Circular arcs: ``{"center": [X, Y], "from": [X0, Y0], "to": [X1, Y1]}``,
    counter-clockwise from "from" to "to", turning by less than 180 degrees,
    |from - center| = |to - center| exactly; exact (possibly algebraic)
    coordinates."""
    if not isinstance(value, list):
        raise ctx.error(f"must be a list of arcs, not {_json_type(value)}", field)
    if len(value) > MAX_CURVES:
        raise ctx.limit(f"{len(value)} arcs is over the limit of {MAX_CURVES}", field)
    out = []
    for i, a in enumerate(value):
        f = f"{field}[{i}]"
        _check_keys(ctx, a, f, ("center", "from", "to"))
        c = tuple(_simplify(v) for v in _point(ctx, a["center"], f"{f}.center"))
        p0 = tuple(_simplify(v) for v in _point(ctx, a["from"], f"{f}.from"))
        p1 = tuple(_simplify(v) for v in _point(ctx, a["to"], f"{f}.to"))
        try:
            out.append(make_circle_arc(c, p0, p1))
        except ValueError as e:
            raise ctx.error(str(e), f) from None
    return [], out


def _ratfunc(ctx, value, field):
    try:
        return parse_rational_function(value, "t")
    except ExprError as e:
        raise ctx.from_expr(e, field) from None


def _arc(ctx, fx, fy, t0, t1, field) -> RationalArc:
    try:
        return RationalArc.from_fractions(fx[0], fx[1], fy[0], fy[1], t0, t1)
    except ValueError as e:
        raise ctx.error(str(e), field) from None


def _check_keys(ctx, obj, field, keys):
    if not isinstance(obj, dict):
        raise ctx.error(f"must be an object with keys {', '.join(keys)}, not {_json_type(obj)}", field)
    for k in obj:
        if k not in keys:
            raise ctx.error(f"unknown key (expected {', '.join(keys)})", f"{field}.{k}")
    for k in keys:
        if k not in obj:
            raise ctx.error("missing", f"{field}.{k}")


# Conic arcs: x = cx + ux c(t) + vx s(t), y = cy + uy c(t) + vy s(t) with
# c = (1 - t^2)/(1 + t^2), s = 2t/(1 + t^2) (the point at angle 2 atan t).
_CONIC_DEN = [Fraction(1), Fraction(0), Fraction(1)]


def _conic_coord(c0, u, v):
    return [Fraction(c0 + u), Fraction(2 * v), Fraction(c0 - u)]


def _conic_arc(ctx, field, cx, cy, ux, vx, uy, vy, t0, t1) -> RationalArc:
    fx = (_conic_coord(cx, ux, vx), _CONIC_DEN)
    fy = (_conic_coord(cy, uy, vy), _CONIC_DEN)
    return _arc(ctx, fx, fy, t0, t1, field)


def _quarter_arcs(ctx, field, a, b):
    """Four quarter arcs of the ellipse (a cos, b sin), t in [0, 1], meeting
    exactly at (a, 0), (0, b), (-a, 0), (0, -b)."""
    frames = ((a, 0, 0, b), (0, -a, b, 0), (-a, 0, 0, -b), (0, a, -b, 0))
    return [_conic_arc(ctx, field, 0, 0, ux, vx, uy, vy, 0, 1) for ux, vx, uy, vy in frames]


def _read_ellipse(ctx, value, field):
    _check_keys(ctx, value, field, _SHAPE_KEYS["ellipse"])
    a = _positive(ctx, value["a"], f"{field}.a", rational=True)
    b = _positive(ctx, value["b"], f"{field}.b", rational=True)
    return [], _quarter_arcs(ctx, field, a, b)


def _read_disk(ctx, value, field):
    _check_keys(ctx, value, field, _SHAPE_KEYS["disk"])
    r = _positive(ctx, value["r"], f"{field}.r", rational=True)
    return [], _quarter_arcs(ctx, field, r, r)


def _read_sector(ctx, value, field):
    _check_keys(ctx, value, field, _SHAPE_KEYS["sector"])
    r = _positive(ctx, value["r"], f"{field}.r", rational=True)
    t = _positive(ctx, value["t"], f"{field}.t", rational=True)
    if t > 1:
        raise ctx.error(f"must be at most 1 (a sector of at most 180 degrees), got {t}", f"{field}.t")
    return [(0, 0)], [_conic_arc(ctx, field, 0, 0, r, 0, 0, r, -t, t)]


def _read_stadium(ctx, value, field):
    _check_keys(ctx, value, field, _SHAPE_KEYS["stadium"])
    r = _positive(ctx, value["r"], f"{field}.r", rational=True)
    half = _positive(ctx, value["l"], f"{field}.l", rational=True) / 2
    right = _conic_arc(ctx, field, half, 0, r, 0, 0, r, -1, 1)
    left = _conic_arc(ctx, field, -half, 0, -r, 0, 0, -r, -1, 1)
    return [], [right, left]


def _read_rectangle(ctx, value, field):
    _check_keys(ctx, value, field, _SHAPE_KEYS["rectangle"])
    w = _positive(ctx, value["w"], f"{field}.w")
    h = _positive(ctx, value["h"], f"{field}.h")
    x, y = _simplify(w * _HALF), _simplify(h * _HALF)
    return [(-x, -y), (x, -y), (x, y), (-x, y)], []


def _read_regular_polygon(ctx, value, field):
    _check_keys(ctx, value, field, _SHAPE_KEYS["regular_polygon"])
    n = _number(ctx, value["n"], f"{field}.n")
    if not isinstance(n, int) or n not in REGULAR_POLYGON_SIDES:
        raise ctx.error(f"n = {n} is not supported: exact regular polygons have n in "
                        f"{', '.join(map(str, REGULAR_POLYGON_SIDES))}", f"{field}.n")
    r = _positive(ctx, value["r"], f"{field}.r")
    pts = []
    for k in range(n):
        c, s = _cos_sin_degrees(360 * k // n)
        pts.append((_simplify(r * c), _simplify(r * s)))
    return pts, []


_COS_SIN_FIRST_QUADRANT = {
    0: (1, 0),
    30: (Real.sqrt(3) / 2, _HALF),
    45: (Real.sqrt(2) / 2, Real.sqrt(2) / 2),
    60: (_HALF, Real.sqrt(3) / 2),
}


def _cos_sin_degrees(deg: int):
    """Exact (cos, sin) of an integer number of degrees that is a multiple of
    30 or 45."""
    quarter, rest = divmod(deg % 360, 90)
    c, s = _COS_SIN_FIRST_QUADRANT[rest]
    for _ in range(quarter):
        c, s = -s, c
    return c, s


_READERS = {
    "polygon": _read_polygon,
    "points": _read_points,
    "curves": _read_curves,
    "arcs": _read_arcs,
    "ellipse": _read_ellipse,
    "rectangle": _read_rectangle,
    "regular_polygon": _read_regular_polygon,
    "disk": _read_disk,
    "sector": _read_sector,
    "stadium": _read_stadium,
}
