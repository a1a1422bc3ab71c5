"""Seeded random families of parts, as part-file documents (docs/sweep.md).

These are the families the executable checks of proofs/ draw from
(Rao & Goldberg 1994: Propositions 1 and 2 of section 1.1 on polygons and
curved parts, Theorem 3 of section 3.3 on small random polygons), written as
part-file dicts (docs/conventions.md, "Part files") so that a sweep can hash
their bytes, send them to any Dask worker and load them with the ordinary
loader.  Part ``i`` of a family depends only on the family, its parameters,
the seed and ``i`` (never on ``count``), so a larger count extends a
catalogue and a rerun produces the same bytes.

A generator spec is ``random:FAMILY[:KEY=VALUE...]``, for example
``random:polygon:n=6:count=100:seed=1``.  Keys: ``count`` (number of parts,
default 10), ``seed`` (default 0), ``scale`` (an exact number multiplying every
coordinate, e.g. ``1e400`` or ``1e-300``: huge and tiny parts), and the
family's own keys:

``polygon``  (n=6, box=20) the hull of ``n`` random integer points in
             ``[-box, box]^2`` (proofs/check_theorem3.py); redrawn when all
             points are collinear.
``circle``   (n=12, r=1000) ``n`` distinct rational points on the circle of
             radius ``r`` (Pythagorean parametrisation): every point is a hull
             vertex, no symmetry.
``mixed``    rational points on a random circle plus points in a box
             (proofs/check_propositions.py, Proposition 1).
``curved``   five kinds in turn: an ellipse from two rational halves, half an
             ellipse closed by its chord, a circular arc plus points, a
             circular sector (a true pie for part 3), two facing conic arcs
             (proofs/check_propositions.py, Proposition 2).
"""
from __future__ import annotations

import json
import random
from fractions import Fraction as F

from ..errors import ExactGraspError

__all__ = ["FAMILIES", "GeneratorSpec", "parse_generator_spec", "family_part", "SpecError"]


class SpecError(ExactGraspError):
    """A generator spec that cannot be read."""


def _q(x) -> str:
    x = F(x)
    return str(x.numerator) if x.denominator == 1 else f"{x.numerator}/{x.denominator}"


def _rand_q(rng, lo, hi, den=12):
    return F(rng.randint(int(lo * den), int(hi * den)), den)


def _collinear(pts) -> bool:
    a = pts[0]
    b = next((p for p in pts if p != a), None)
    if b is None:
        return True
    return all((b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]) == 0 for p in pts)


def _polygon(rng, n=6, box=20):
    n, box = int(n), int(box)
    if n < 3 or box < 1:
        raise SpecError("random:polygon: needs n >= 3 and box >= 1")
    while True:
        pts = [(rng.randint(-box, box), rng.randint(-box, box)) for _ in range(n)]
        if not _collinear(pts):
            return {"points": [[x, y] for x, y in pts]}


def _circle_point(rng, r, cx=0, cy=0, spread=40):
    t = F(rng.randint(-spread, spread), rng.randint(1, 20))
    w = 1 + t * t
    sx = -1 if rng.random() < 0.5 else 1
    return (cx + sx * r * (1 - t * t) / w, cy + r * 2 * t / w)


def _circle(rng, n=12, r=1000):
    n, r = int(n), F(r)
    if n < 3 or r <= 0:
        raise SpecError("random:circle: needs n >= 3 and r > 0")
    pts = set()
    while len(pts) < n:
        pts.add(_circle_point(rng, r, spread=10 ** 6))
    return {"points": [[_q(x), _q(y)] for x, y in sorted(pts)]}


def _mixed(rng):
    while True:
        pts = []
        r = F(rng.randint(2, 12), rng.randint(1, 3))
        cx, cy = _rand_q(rng, -3, 3), _rand_q(rng, -3, 3)
        for _ in range(rng.randint(0, 18)):
            pts.append(_circle_point(rng, r, cx, cy))
        for _ in range(rng.randint(0 if len(pts) >= 3 else 3, 8)):
            pts.append((_rand_q(rng, -6, 6, rng.choice((1, 4, 10))), _rand_q(rng, -6, 6, rng.choice((1, 3, 7)))))
        if not _collinear(pts):
            return {"points": [[_q(x), _q(y)] for x, y in pts]}


def _rotation(rng):
    m = F(rng.randint(-9, 9), rng.randint(1, 9))
    return (1 - m * m) / (1 + m * m), 2 * m / (1 + m * m)


def _conic_curve(a, b, centre=(0, 0), rot=(1, 0), u0=-1, u1=1):
    """Arc of the ellipse with semi-axes a, b: centre + R(rot) (a (1 - u^2), b 2u) / (1 + u^2)."""
    cx, cy = centre
    c, s = rot
    x = [cx + c * a, -2 * s * b, cx - c * a]
    y = [cy + s * a, 2 * c * b, cy - s * a]

    def f(k):
        return f"(({_q(k[0])}) + ({_q(k[1])})*t + ({_q(k[2])})*t**2)/(1 + t**2)"
    return {"x": f(x), "y": f(y), "t": [_q(u0), _q(u1)]}


def _curved(rng, index):
    kind = index % 5
    rot = _rotation(rng)
    centre = (_rand_q(rng, -2, 2), _rand_q(rng, -2, 2))
    if kind == 0:
        a = _rand_q(rng, 1, 5, 6)
        b = a
        while b == a:
            b = _rand_q(rng, 1, 5, 6)
        return {"curves": [_conic_curve(a, b, centre, rot), _conic_curve(-a, b, centre, rot)]}
    if kind == 1:
        a, b = _rand_q(rng, 1, 4, 4), _rand_q(rng, 1, 4, 4)
        return {"curves": [_conic_curve(a, b, centre, rot)]}
    if kind == 2:
        r = _rand_q(rng, 1, 4, 3)
        T = F(rng.randint(2, 12), 12)
        pts = [(centre[0] + _rand_q(rng, -r, r / 2, 4), centre[1] + _rand_q(rng, -r, r, 4))
               for _ in range(rng.randint(1, 4))]
        return {"curves": [_conic_curve(r, r, centre, rot, -T, T)], "points": [[_q(x), _q(y)] for x, y in pts]}
    if kind == 3:
        r = _rand_q(rng, 1, 4, 3)
        T = F(rng.randint(1, 10), 17)
        apex = (0, 0) if index == 3 else (_rand_q(rng, -r / 2, r / 2, 8), _rand_q(rng, -r / 2, r / 2, 8))
        return {"curves": [_conic_curve(r, r, (0, 0), rot, -T, T)], "points": [[_q(apex[0]), _q(apex[1])]]}
    a, b = _rand_q(rng, 1, 3, 4), _rand_q(rng, 1, 3, 4)
    r = _rand_q(rng, 1, 3, 4)
    if index == 4:
        a = b = r
    return {"curves": [_conic_curve(a, b, centre, rot, F(-1, 2), F(1, 2)),
                       _conic_curve(-r, r, centre, rot, F(-1, 2), F(1, 2))]}


#: family name -> (generator(rng, index, **params), its own parameter names)
FAMILIES = {
    "polygon": (lambda rng, i, **k: _polygon(rng, **k), ("n", "box")),
    "circle": (lambda rng, i, **k: _circle(rng, **k), ("n", "r")),
    "mixed": (lambda rng, i, **k: _mixed(rng), ()),
    "curved": (lambda rng, i, **k: _curved(rng, i), ()),
}


class GeneratorSpec:
    """A parsed ``random:FAMILY:KEY=VALUE...`` spec (immutable)."""

    __slots__ = ("family", "params", "count", "seed", "scale", "text")

    def __init__(self, family, params, count, seed, scale, text):
        self.family, self.params, self.count, self.seed, self.scale, self.text = \
            family, dict(params), count, seed, scale, text

    def label(self, index: int) -> str:
        extra = "".join(f"-{k}{v}" for k, v in sorted(self.params.items()))
        sc = "" if self.scale == 1 else f"-x{_q(self.scale)}".replace("/", "_")
        return f"{self.family}{extra}{sc}-s{self.seed}-{index:05d}"

    def part(self, index: int) -> dict:
        return family_part(self.family, index, self.seed, self.params, self.scale, self.label(index))

    def __iter__(self):
        return (self.part(i) for i in range(self.count))

    def __repr__(self):
        return f"GeneratorSpec({self.text!r})"


def family_part(family, index, seed=0, params=None, scale=1, name=None) -> dict:
    """Part ``index`` of ``family`` (a part-file dict), from an RNG seeded by
    the family, its parameters, ``seed`` and ``index`` only.

    >>> family_part("polygon", 0, seed=1) == family_part("polygon", 0, seed=1)
    True
    >>> sorted(family_part("curved", 3, name="c"))
    ['curves', 'name', 'points']
    """
    try:
        gen, _ = FAMILIES[family]
    except KeyError:
        raise SpecError(f"unknown family '{family}' (families: {', '.join(FAMILIES)})") from None
    params = dict(params or {})
    key = f"exactgrasp-family:{family}:{sorted(params.items())}:{seed}:{index}"
    doc = gen(random.Random(key), index, **params)
    scale = F(scale)
    if scale != 1:
        doc = _scaled(doc, scale)
    out = {"name": name or f"{family}-{index}"}
    out.update(doc)
    return out


def _scaled(doc, s):
    out = {}
    if "points" in doc:
        out["points"] = [[_q(F(x) * s), _q(F(y) * s)] for x, y in doc["points"]]
    if "curves" in doc:
        out["curves"] = [{"x": f"({c['x']})*{_q(s)}", "y": f"({c['y']})*{_q(s)}", "t": c["t"]} for c in doc["curves"]]
    return out


def parse_generator_spec(text: str) -> GeneratorSpec:
    """Read ``random:FAMILY[:KEY=VALUE...]`` (keys: count, seed, scale and the family's own).

    >>> s = parse_generator_spec("random:polygon:n=5:count=3:seed=7")
    >>> s.family, s.params, s.count, s.seed
    ('polygon', {'n': 5}, 3, 7)
    """
    from ..parts.expr import ExprError, parse_number

    parts = text.split(":")
    if len(parts) < 2 or parts[0] != "random" or not parts[1]:
        raise SpecError(f"{text}: a generator spec is random:FAMILY[:KEY=VALUE...] "
                        f"(families: {', '.join(FAMILIES)})")
    family = parts[1]
    if family not in FAMILIES:
        raise SpecError(f"{text}: unknown family '{family}' (families: {', '.join(FAMILIES)})")
    own = FAMILIES[family][1]
    params, count, seed, scale = {}, 10, 0, F(1)
    for item in parts[2:]:
        key, eq, value = item.partition("=")
        if not eq or not value:
            raise SpecError(f"{text}: '{item}' is not KEY=VALUE")
        if key == "scale":
            try:
                scale = parse_number(value)
            except ExprError as e:
                raise SpecError(f"{text}: scale={value}: {getattr(e, 'reason', e)}") from None
            if not isinstance(scale, (int, F)) or scale <= 0:
                raise SpecError(f"{text}: scale must be a positive rational")
            scale = F(scale)
            continue
        if key not in ("count", "seed") + own:
            raise SpecError(f"{text}: unknown key '{key}' (keys: count, seed, scale"
                            + "".join(", " + k for k in own) + ")")
        try:
            v = int(value)
        except ValueError:
            raise SpecError(f"{text}: {key}={value} must be an integer") from None
        if key == "count":
            if not 0 <= v <= 10 ** 7:
                raise SpecError(f"{text}: count must be between 0 and 10000000")
            count = v
        elif key == "seed":
            seed = v
        else:
            if not 1 <= v <= 10 ** 6:
                raise SpecError(f"{text}: {key} must be between 1 and 1000000")
            params[key] = v
    return GeneratorSpec(family, params, count, seed, scale, text)


def part_bytes(doc: dict) -> bytes:
    """The canonical bytes of a generated part file (what a sweep hashes)."""
    return (json.dumps(doc, sort_keys=True, indent=1) + "\n").encode()
