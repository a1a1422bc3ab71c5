"""Reading an SVG drawing exactly (floor 3; docs/cad-import.md).

svgelements (the ``import`` extra) gives the structure: the elements in
document order with their attributes as written, ``<use>`` copies, styles
and ``display: none``, and each element's chain of ``transform`` attributes.
Every number is then read from its own text (:func:`exactgrasp.cad.exact.decimal`),
never from svgelements' floats.

Read: ``path`` (M L H V C S Q T A Z, absolute and relative), ``polygon``,
``polyline``, ``rect`` (rounded corners too), ``circle``, ``ellipse``, and
``transform`` on elements and groups (matrix, translate, scale, rotate,
skewX, skewY).  Rotations and skews must be by multiples of 15 degrees (exact
cosines and sines: rotate(30) gives sqrt(3)/2); any other angle is refused.
Coordinates are the drawing's user units with y flipped (y up), so the part
looks as it does on screen; the viewBox-to-page scaling is left out (it does
not change the mechanics).

Segments: straight pieces become lines; circular arcs (``A`` with rx = ry, a
circle, rounded corners with rx = ry, under a transform that keeps circles
circles) the "arcs" form, with exact (possibly square-root) centres; other
elliptic arcs rational conics; quadratic and cubic Beziers polynomial
curves.  Curves need rational coefficients (the part-file "curves" form), so
a Bezier or an elliptic arc under a transform with irrational entries
(rotate(30)) is refused in one line.
"""
from __future__ import annotations

import re
from fractions import Fraction

from .exact import Affine, DECIMAL_RE, add, cos_sin_degrees, decimal, div, mul, neg, sq, sqrt, sub, tan_degrees
from .outline import Bezier, Circular, Conic, DrawingProblem, Line, Outline, same_point, sgn

__all__ = ["read_svg", "parse_path", "parse_transform"]

FLIP = Affine(1, 0, 0, -1, 0, 0)
_UNITS = {"": 1, "px": 1}
_LENGTH_RE = re.compile(r"\s*(" + DECIMAL_RE.pattern + r")\s*([a-z%]*)\s*")
_SKIP = {"SVG", "Group", "Title", "Desc", "Use", "Defs", "Style", "Pattern", "ClipPath", "Mask",
         "Marker", "Symbol", "Metadata", "Unknown", "Shape", "SVGElement", "SVGText", "TSpan"}


# ---------------------------------------------------------------- numbers

def _length(text, what):
    m = _LENGTH_RE.fullmatch(text or "")
    if not m:
        raise DrawingProblem(None, f"attribute {what}={text!r} is not a number")
    unit = m.group(2)
    if unit not in _UNITS:
        raise DrawingProblem(None, f"attribute {what}={text!r}: unit '{unit}' is not read "
                             f"(give user units, without a unit or in px)")
    return decimal(m.group(1)) * _UNITS[unit]


def _numbers(text, what):
    out = []
    pos = 0
    text = text or ""
    while True:
        m = re.compile(r"[\s,]*").match(text, pos)
        pos = m.end()
        if pos >= len(text):
            return out
        m = DECIMAL_RE.match(text, pos)
        if not m:
            raise DrawingProblem(None, f"{what}: cannot read a number at {text[pos:pos + 20]!r}")
        out.append(decimal(m.group()))
        pos = m.end()


# -------------------------------------------------------------- transforms

_TF_RE = re.compile(r"\s*,?\s*([a-zA-Z]+)\s*\(([^)]*)\)\s*")


def parse_transform(text: str) -> Affine:
    """The exact affine map of an SVG ``transform`` attribute.

    >>> parse_transform("translate(1 2) scale(3)").apply((1, 1))
    (Fraction(4, 1), Fraction(5, 1))
    """
    t = Affine()
    pos = 0
    text = text or ""
    while pos < len(text.rstrip()):
        m = _TF_RE.match(text, pos)
        if not m:
            raise DrawingProblem(None, f"transform: cannot read {text[pos:pos + 30]!r}")
        name, args = m.group(1), _numbers(m.group(2), f"transform {m.group(1)}")
        t = t @ _one_transform(name, args)
        pos = m.end()
    return t


def _one_transform(name, a) -> Affine:
    n = len(a)
    bad = DrawingProblem(None, f"transform {name}({', '.join(map(str, a))}): wrong number of arguments")
    if name == "matrix":
        if n != 6:
            raise bad
        return Affine(*a)
    if name == "translate":
        if n not in (1, 2):
            raise bad
        return Affine(1, 0, 0, 1, a[0], a[1] if n == 2 else 0)
    if name == "scale":
        if n not in (1, 2):
            raise bad
        return Affine(a[0], 0, 0, a[1] if n == 2 else a[0])
    if name == "rotate":
        if n not in (1, 3):
            raise bad
        try:
            return Affine.rotate(a[0], *(a[1:] if n == 3 else ()))
        except ValueError as e:
            raise DrawingProblem(None, f"transform {e}") from None
    if name in ("skewX", "skewY"):
        if n != 1:
            raise bad
        k = tan_degrees(a[0])
        if k is None:
            raise DrawingProblem(None, f"transform {name}({a[0]}): tan of {a[0]} degrees is not exact here "
                                 f"(only multiples of 15 degrees, not 90 + 180 k, are)")
        return Affine(1, 0, k, 1) if name == "skewX" else Affine(1, k, 0, 1)
    raise DrawingProblem(None, f"transform function {name!r} is not SVG")


# -------------------------------------------------------------------- path

_CMD_ARGS = {"M": 2, "L": 2, "H": 1, "V": 1, "C": 6, "S": 4, "Q": 4, "T": 2, "A": 7, "Z": 0}


def _path_tokens(d):
    """(command, [numbers]) groups; arc flags are single characters."""
    pos, n = 0, len(d)
    sep = re.compile(r"[\s,]*")
    out = []
    cmd = None
    while True:
        pos = sep.match(d, pos).end()
        if pos >= n:
            break
        ch = d[pos]
        if ch.upper() in _CMD_ARGS and ch.isalpha():
            cmd = ch
            pos += 1
            if ch.upper() == "Z":
                out.append((ch, []))
            continue
        if cmd is None or cmd.upper() == "Z":
            raise DrawingProblem(None, f"path data: expected a command at {d[pos:pos + 20]!r}")
        k = _CMD_ARGS[cmd.upper()]
        args = []
        for i in range(k):
            pos = sep.match(d, pos).end()
            if cmd.upper() == "A" and i in (3, 4):
                if pos < n and d[pos] in "01":
                    args.append(int(d[pos]))
                    pos += 1
                    continue
                raise DrawingProblem(None, f"path data: an arc flag must be 0 or 1 at {d[pos:pos + 20]!r}")
            m = DECIMAL_RE.match(d, pos)
            if not m:
                raise DrawingProblem(None, f"path data: command {cmd} needs {k} numbers, "
                                     f"cannot read {d[pos:pos + 20]!r}")
            args.append(decimal(m.group()))
            pos = m.end()
        out.append((cmd, args))
        if cmd == "M":
            cmd = "L"
        elif cmd == "m":
            cmd = "l"
    return out


def parse_path(d: str):
    """The subpaths of path data ``d`` in local coordinates: a list of
    ``(segments, closed)``, segments ``("L", p0, p1)``, ``("Q", p0, c, p1)``,
    ``("C", p0, c1, c2, p1)``, ``("A", p0, rx, ry, phi, large, sweep, p1)``."""
    subpaths = []
    cur = start = None
    segs = None
    last_c = last_q = None
    for cmd, a in _path_tokens(d or ""):
        up, rel = cmd.upper(), cmd.islower()
        if up != "M" and cur is None:
            raise DrawingProblem(None, "path data must begin with M")
        ox, oy = (cur if rel and cur is not None else (0, 0))

        def P(x, y):
            return (ox + x, oy + y)

        nc = nq = None
        if up == "M":
            if segs:
                subpaths.append((segs, False))
            cur = start = P(*a)
            segs = []
        elif up == "Z":
            if not same_point(cur, start):
                segs.append(("L", cur, start))
            if segs:
                subpaths.append((segs, True))
            segs = []
            cur = start
        elif up in ("L", "H", "V"):
            p = P(*a) if up == "L" else ((ox + a[0], cur[1]) if up == "H" else (cur[0], oy + a[0]))
            if rel and up == "H":
                p = (cur[0] + a[0], cur[1])
            if rel and up == "V":
                p = (cur[0], cur[1] + a[0])
            if not same_point(cur, p):
                segs.append(("L", cur, p))
            cur = p
        elif up in ("C", "S"):
            if up == "C":
                c1, c2, p = P(a[0], a[1]), P(a[2], a[3]), P(a[4], a[5])
            else:
                c1 = (2 * cur[0] - last_c[0], 2 * cur[1] - last_c[1]) if last_c else cur
                c2, p = P(a[0], a[1]), P(a[2], a[3])
            segs.append(("C", cur, c1, c2, p))
            cur, nc = p, c2
        elif up in ("Q", "T"):
            if up == "Q":
                c, p = P(a[0], a[1]), P(a[2], a[3])
            else:
                c = (2 * cur[0] - last_q[0], 2 * cur[1] - last_q[1]) if last_q else cur
                p = P(a[0], a[1])
            segs.append(("Q", cur, c, p))
            cur, nq = p, c
        elif up == "A":
            p = P(a[5], a[6])
            if not same_point(cur, p):
                rx, ry = abs(a[0]), abs(a[1])
                if rx == 0 or ry == 0:
                    segs.append(("L", cur, p))
                else:
                    segs.append(("A", cur, rx, ry, a[2], a[3], a[4], p))
            cur = p
        if segs is None:
            segs = []
        last_c, last_q = nc, nq
    if segs:
        subpaths.append((segs, False))
    return subpaths


# ------------------------------------------------------- local -> outline

def _bezier(points, T: Affine, where):
    pts = tuple(T.apply(p) for p in points)
    if not all(isinstance(v, (int, Fraction)) for p in pts for v in p):
        raise DrawingProblem(where, "a Bezier curve under a transform with irrational entries (such as "
                             "rotate(30)) has irrational coefficients: part-file curves need rational ones")
    if len(pts) == 2:
        return Line(pts[0], pts[1], where)
    return Bezier(pts, None, where)


def _conic(center, lin: Affine, u0, u1, ccw, full, where):
    """center + lin(u), u from u0 to u1 on the unit circle (local frame)."""
    if not lin.is_rational() or not all(isinstance(v, (int, Fraction)) for v in center):
        raise DrawingProblem(where, "an elliptic arc under a transform with irrational entries, or with an "
                             "irrational centre or radius, cannot be written as a rational curve")
    m = (lin.a, lin.c, lin.b, lin.d)
    return Conic(tuple(Fraction(v) for v in center), tuple(Fraction(v) for v in m),
                 tuple(Fraction(v) for v in u0), tuple(Fraction(v) for v in u1), ccw, full, where)


def _ellipse_segment(T: Affine, c, rx, ry, phi, u0, u1, ccw, full, p0, p1, where):
    """The arc c + R(phi) diag(rx, ry) u (local), u from u0 to u1, mapped by T."""
    if phi is None:
        rot = Affine()
    else:
        try:
            rot = Affine.rotate(phi)
        except ValueError:
            raise DrawingProblem(where, f"arc x-axis-rotation {phi}: only multiples of 15 degrees are read "
                                 f"exactly") from None
    L = Affine(T.a, T.b, T.c, T.d)
    lin = L @ rot @ Affine(rx, 0, 0, ry)
    C = T.apply(c)
    if sub(rx, ry) == 0 and L.is_similarity():
        P0 = T.apply(p0)
        P1 = T.apply(p1) if not full else P0
        return Circular(C, P0, P1, ccw == (sgn(L.det) > 0), full, where)
    return _conic(C, lin, u0, u1, ccw, full, where)


def _arc(seg, T: Affine, where):
    """SVG endpoint arc (SVG 1.1, appendix F.6.5) exactly."""
    _, p0, rx, ry, phi, large, sweep, p1 = seg
    circle = rx == ry
    if circle:
        phi = Fraction(0)
    cs = cos_sin_degrees(phi)
    if cs is None:
        raise DrawingProblem(where, f"arc x-axis-rotation {phi}: only multiples of 15 degrees are read exactly")
    co, si = cs
    hx, hy = div(sub(p0[0], p1[0]), 2), div(sub(p0[1], p1[1]), 2)
    x1 = add(mul(co, hx), mul(si, hy))
    y1 = add(mul(neg(si), hx), mul(co, hy))
    lam = add(div(sq(x1), sq(rx)), div(sq(y1), sq(ry)))
    if sgn(sub(lam, 1)) > 0:
        s = sqrt(lam)
        rx, ry = mul(rx, s), mul(ry, s)
        coef = 0
    else:
        num = sub(sub(mul(sq(rx), sq(ry)), mul(sq(rx), sq(y1))), mul(sq(ry), sq(x1)))
        den = add(mul(sq(rx), sq(y1)), mul(sq(ry), sq(x1)))
        coef = sqrt(div(num, den)) if sgn(num) > 0 else 0
        if large == sweep:
            coef = neg(coef)
    cxp = mul(coef, div(mul(rx, y1), ry))
    cyp = mul(coef, neg(div(mul(ry, x1), rx)))
    mx, my = div(add(p0[0], p1[0]), 2), div(add(p0[1], p1[1]), 2)
    c = (add(sub(mul(co, cxp), mul(si, cyp)), mx), add(add(mul(si, cxp), mul(co, cyp)), my))
    u0 = (div(sub(x1, cxp), rx), div(sub(y1, cyp), ry))
    u1 = (div(sub(neg(x1), cxp), rx), div(sub(neg(y1), cyp), ry))
    return _ellipse_segment(T, c, rx, ry, phi, u0, u1, bool(sweep), False, p0, p1, where)


def _outline_from_local(segs, T: Affine, where) -> Outline:
    out = []
    for s in segs:
        if s[0] == "L":
            out.append(Line(T.apply(s[1]), T.apply(s[2]), where))
        elif s[0] == "Q":
            out.append(_bezier(s[1:], T, where))
        elif s[0] == "C":
            out.append(_bezier(s[1:], T, where))
        else:
            out.append(_arc(s, T, where))
    return Outline(out, where)


def _closed(segs, closed, where):
    if not closed:
        if segs and same_point(segs[-1][-1], segs[0][1]):
            return segs
        raise DrawingProblem(where, "open path: the outline does not end where it starts (close it with Z)")
    return segs


# --------------------------------------------------------------- elements

def _attr(values, name, default=None, required=True, where=None):
    v = values.get(name)
    if v is None or v == "":
        if default is not None or not required:
            return default
        raise DrawingProblem(where, f"attribute {name} is missing")
    try:
        return _length(v, name)
    except DrawingProblem as e:
        raise DrawingProblem(where, e.problem) from None


def _rect(values, T, where):
    x, y = _attr(values, "x", 0), _attr(values, "y", 0)
    w, h = _attr(values, "width", where=where), _attr(values, "height", where=where)
    if w <= 0 or h <= 0:
        raise DrawingProblem(where, f"a rect of width {w} and height {h} has no area")
    rx = _attr(values, "rx", required=False)
    ry = _attr(values, "ry", required=False)
    if rx is None and ry is None:
        rx = ry = 0
    elif rx is None:
        rx = ry
    elif ry is None:
        ry = rx
    rx, ry = min(rx, w / 2), min(ry, h / 2)
    if rx == 0 or ry == 0:
        pts = [(x, y), (x + w, y), (x + w, y + h), (x, y + h)]
        segs = [("L", pts[i], pts[(i + 1) % 4]) for i in range(4)]
        return _outline_from_local(segs, T, where)
    pts = [(x + rx, y), (x + w - rx, y), (x + w, y + ry), (x + w, y + h - ry), (x + w - rx, y + h),
           (x + rx, y + h), (x, y + h - ry), (x, y + ry)]
    segs = []
    for i in range(0, 8, 2):
        a, b, c = pts[i], pts[i + 1], pts[(i + 2) % 8]
        if not same_point(a, b):
            segs.append(("L", a, b))
        segs.append(("A", b, rx, ry, 0, 0, 1, c))
    return _outline_from_local(segs, T, where)


def _round(values, T, where, circle):
    cx, cy = _attr(values, "cx", 0), _attr(values, "cy", 0)
    if circle:
        rx = ry = _attr(values, "r", where=where)
    else:
        rx, ry = _attr(values, "rx", where=where), _attr(values, "ry", where=where)
    if rx <= 0 or ry <= 0:
        raise DrawingProblem(where, "a radius must be positive")
    p = (cx + rx, cy)
    seg = _ellipse_segment(T, (cx, cy), rx, ry, None, (1, 0), (1, 0), True, True, p, p, where)
    return Outline([seg], where)


def _poly(values, T, where, closed):
    nums = _numbers(values.get("points", ""), "points")
    if len(nums) % 2:
        raise DrawingProblem(where, "points: an odd count of numbers")
    pts = [(nums[i], nums[i + 1]) for i in range(0, len(nums), 2)]
    if closed and pts and not same_point(pts[0], pts[-1]):
        pts.append(pts[0])
    segs = [("L", pts[i], pts[i + 1]) for i in range(len(pts) - 1) if not same_point(pts[i], pts[i + 1])]
    if not segs:
        raise DrawingProblem(where, "no segments")
    if not same_point(pts[-1], pts[0]):
        raise DrawingProblem(where, "open path: a polyline must end where it starts")
    return _outline_from_local(segs, T, where)


def _describe(values, tag, index):
    ident = values.get("id")
    return f"<{tag} id=\"{ident}\">" if ident else f"<{tag}> (element {index})"


def read_svg(path) -> list:
    """The closed outlines of the SVG file at ``path`` (a list of Outline).

    Raises DrawingProblem (element named) for anything it cannot read exactly."""
    try:
        import svgelements
    except ImportError:  # pragma: no cover - the extra is missing
        raise DrawingProblem(None, "reading SVG needs the 'import' extra: pip install 'exactgrasp[import]'") from None
    try:
        svg = svgelements.SVG.parse(str(path), reify=False)
    except Exception as e:  # svgelements raises XML and value errors of many types
        raise DrawingProblem(None, f"not a readable SVG file ({type(e).__name__}: {' '.join(str(e).split())[:120]})") from None
    prefix = svg.viewbox_transform or ""
    outlines = []
    index = 0
    for el in svg.elements():
        kind = type(el).__name__
        values = getattr(el, "values", {}) or {}
        tag = values.get("tag", kind.lower())
        if kind in _SKIP or tag in ("svg", "g", "defs", "title", "desc", "metadata", "style", "use"):
            continue
        index += 1
        where = _describe(values, tag, index)
        try:
            tf = values.get("transform") or ""
            if prefix:
                if not tf.startswith(prefix):
                    raise DrawingProblem(where, "cannot separate the viewBox scaling from the transform")
                tf = tf[len(prefix):]
            T = FLIP @ parse_transform(tf)
            if tag == "path":
                subs = parse_path(values.get("d", ""))
                for k, (segs, closed) in enumerate(subs):
                    w = where if len(subs) == 1 else f"{where} subpath {k + 1}"
                    outlines.append(_outline_from_local(_closed(segs, closed, w), T, w))
            elif tag == "rect":
                outlines.append(_rect(values, T, where))
            elif tag in ("circle", "ellipse"):
                outlines.append(_round(values, T, where, tag == "circle"))
            elif tag in ("polygon", "polyline"):
                outlines.append(_poly(values, T, where, tag == "polygon"))
            elif tag == "line":
                raise DrawingProblem(where, "open path: a line is not a closed outline")
            else:
                raise DrawingProblem(where, "unsupported element (read: path, polygon, polyline, rect, circle, "
                                     "ellipse)")
        except DrawingProblem as e:
            if e.where is None:
                raise DrawingProblem(where, e.problem) from None
            raise
        except ValueError as e:
            raise DrawingProblem(where, str(e)) from None
    return outlines
