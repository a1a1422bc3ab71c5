"""The input of the duality construction: a valid step-ramp function (paper,
section 3.1, "Recall from Theorem 1 that the grasp map ... is a step-ramp
function").

A step-ramp function here is a :class:`~exactgrasp.mechanics.StepRampFunction`
that

* is not a single full ramp (there is nothing to construct: a disk),
* has period pi: piece ``i + n/2`` is piece ``i`` turned by pi (the jaws are
  symmetric, so every grasp function is; docs/conventions.md),
* has every step's fixed point in the closure of the step (Gamma is
  monotone), and
* is in canonical form: adjacent steps with the same fixed point (at their
  common end) and adjacent ramps are merged (they are the same function).

Sources: the Gamma_d of a part at a rational mu (:func:`gamma_d_of`), or the
pieces a ``grasp --json`` report lists (:func:`from_pieces_json`).
"""
from __future__ import annotations

import json

from ..numbers import Orientation
from ..numbers.orientation import ccw_between
from ..mechanics.steps import Piece, StepRampFunction, STEP, RAMP
from ..parts.expr import ExprError, parse_orientation
from .errors import NotMonotoneError, StepRampInputError

__all__ = ["canonical", "validate", "gamma_d_of", "from_pieces_json", "load_pieces", "step_kind",
           "INTERIOR", "DECREASING", "INCREASING"]

INTERIOR, DECREASING, INCREASING = "interior", "decreasing", "increasing"


def step_kind(p: Piece) -> str:
    """"decreasing" when the fixed point is the step's right end (d falls all
    the way), "increasing" when it is the left end, else "interior"."""
    if p.fixed == p.end:
        return DECREASING
    if p.fixed == p.start:
        return INCREASING
    return INTERIOR


def canonical(g: StepRampFunction) -> StepRampFunction:
    """Merge adjacent ramps, and adjacent steps whose common end is the fixed
    point of both (the same function, written once)."""
    ps = list(g.pieces)
    if len(ps) == 1:
        return g

    def joinable(a, b):
        if a.kind == RAMP and b.kind == RAMP:
            return True
        return a.kind == STEP and b.kind == STEP and a.fixed == b.fixed and a.end == a.fixed

    out = []
    for p in ps:
        if out and joinable(out[-1], p):
            q = out.pop()
            p = Piece(p.kind, q.start, p.end, q.fixed)
        out.append(p)
    if len(out) > 1 and joinable(out[-1], out[0]):
        q = out.pop()
        out[0] = Piece(out[0].kind, q.start, out[0].end, q.fixed)
    if len(out) == 1:
        if out[0].kind == RAMP:
            z = Orientation(1, 0)
            return StepRampFunction([Piece(RAMP, z, z, None, full=True)])
        raise StepRampInputError("a single step covering the whole circle is not periodic with period pi")
    if len(out) == len(ps):
        return g
    return StepRampFunction(out)


def validate(g: StepRampFunction, source=None) -> StepRampFunction:
    """The canonical form of g after the checks of the module docstring.

    Raises
    ------
    StepRampInputError
        One line naming the problem (and ``source``): a single full ramp, a
        step whose fixed point is not in its closure, not pi-periodic.
    """
    for i, p in enumerate(g.pieces):
        if p.kind == STEP and not p.full and not (p.fixed == p.end or ccw_between(p.start, p.fixed, p.end)):
            raise StepRampInputError(
                f"piece {i} (a step from {p.start.degrees():.6g} to {p.start.degrees() + p.measure_degrees():.6g} "
                f"deg) has its fixed point {p.fixed.degrees():.6g} deg outside its closure", file=source,
                field="pieces")
    c = canonical(g)
    ps = c.pieces
    if len(ps) == 1:
        raise StepRampInputError("a single full ramp (Gamma = identity, a disk): there is no step to build from",
                                 file=source, field="pieces")
    n = len(ps)
    if n % 2:
        raise StepRampInputError(f"{n} pieces cannot be periodic with period pi", file=source, field="pieces")
    m = n // 2
    for i in range(m):
        a, b = ps[i], ps[i + m]
        ok = (a.kind == b.kind and b.start == a.start.plus_pi() and b.end == a.end.plus_pi()
              and (a.fixed is None or b.fixed == a.fixed.plus_pi()))
        if not ok:
            raise StepRampInputError(f"not periodic with period pi: piece {i} turned by 180 deg is not piece {i + m}",
                                     file=source, field="pieces")
    return c


def gamma_d_of(spec_or_hull, mu, reading: str = "path") -> StepRampFunction:
    """Gamma_d of a part under deterministic friction at rational mu.

    Reading "path" (default) is always a step-ramp function; "literal" is
    refused with :class:`NotMonotoneError` naming the first piece whose fixed
    point lies outside its closure (the paper's formula is then not monotone).
    """
    from ..mechanics import frictional_orientations, deterministic_map, grasp_function
    from ..mechanics.friction import parse_mu
    from ..parts.hull import Hull, convex_hull
    hull = spec_or_hull if isinstance(spec_or_hull, Hull) else convex_hull(spec_or_hull)
    g = grasp_function(hull)
    F = frictional_orientations(hull, parse_mu(mu))
    gd = deterministic_map(g, F, reading)
    if reading == "literal":
        for i, p in enumerate(gd.pieces):
            if p.kind == STEP and not p.full and not (p.fixed == p.end or ccw_between(p.start, p.fixed, p.end)):
                raise NotMonotoneError(
                    f"Gamma_d in the literal reading is not a step-ramp function: piece {i} (step "
                    f"[{p.start.degrees():.6g}, {p.start.degrees() + p.measure_degrees():.6g}) deg) maps to "
                    f"{p.fixed.degrees():.6g} deg, outside the step; use --reading path")
    return gd


def from_half_turn(rows) -> StepRampFunction:
    """A step-ramp function of period pi from half a turn of pieces: rows
    ``(kind, start, end, fixed)`` of exact orientation strings (``fixed``
    None on a ramp), the other half the same pieces turned by pi (every grasp
    function has period pi).  Validated as :func:`from_pieces_json`.

    >>> g = from_half_turn([("ramp", "atan2(0, 1)", "atan2(1, 1)", None),
    ...                     ("step", "atan2(1, 1)", "atan2(0, -1)", "atan2(1, 0)")])
    >>> [(p.kind, round(p.start.degrees())) for p in g.pieces]
    [('ramp', 0), ('step', 45), ('ramp', 180), ('step', 225)]
    """
    def turned(text):
        return None if text is None else str(parse_orientation(text).plus_pi())
    half = [{"kind": k, "start": s, "end": e, "fixed": f} for k, s, e, f in rows]
    other = [{"kind": d["kind"], "start": turned(d["start"]), "end": turned(d["end"]), "fixed": turned(d["fixed"])}
             for d in half]
    return from_pieces_json({"pieces": half + other})


def from_pieces_json(obj, source=None) -> StepRampFunction:
    """A step-ramp function from the JSON object ``grasp --json`` writes
    (its "pieces": "kind", exact "start", "end", "fixed" strings), validated
    (:func:`validate`)."""
    def err(msg, field="pieces"):
        return StepRampInputError(msg, file=source, field=field)

    if isinstance(obj, dict) and "upper" in obj and "pieces" not in obj:
        raise err("a non-deterministic report (upper/lower) is not one step-ramp function", None)
    pieces = obj.get("pieces") if isinstance(obj, dict) else obj
    if not isinstance(pieces, list) or not pieces:
        raise err("must be a non-empty list of pieces")
    out = []
    for i, d in enumerate(pieces):
        f = f"pieces[{i}]"
        if not isinstance(d, dict):
            raise err("a piece is an object with kind, start, end, fixed", f)
        kind = d.get("kind")
        if kind not in (STEP, RAMP):
            raise err(f"kind must be 'step' or 'ramp', not {kind!r}", f"{f}.kind")
        try:
            s = parse_orientation(d.get("start"))
            e = parse_orientation(d.get("end"))
            fx = None if kind == RAMP else parse_orientation(d.get("fixed"))
        except ExprError as x:
            raise err(str(x), f) from None
        if kind == RAMP and d.get("fixed") is not None:
            raise err("a ramp has no fixed point (fixed must be null)", f"{f}.fixed")
        full = len(pieces) == 1 and s == e
        if s == e and not full:
            raise err("an empty piece (start = end)", f)
        out.append(Piece(kind, s, e, fx, full=full))
    try:
        g = StepRampFunction(out)
    except ValueError as x:
        raise err(f"the pieces do not form a function on the circle: {x} (they must cover it once, "
                  "without gaps or overlaps)") from None
    return validate(g, source)


def load_pieces(path) -> StepRampFunction:
    """Read a pieces file (``grasp --json`` output) from ``path``."""
    try:
        with open(path, encoding="utf-8") as fh:
            obj = json.load(fh)
    except OSError as e:
        raise StepRampInputError(f"cannot read: {e.strerror}", file=path) from None
    except ValueError as e:
        raise StepRampInputError(f"not valid JSON: {e}", file=path) from None
    return from_pieces_json(obj, path)
