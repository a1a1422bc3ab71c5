"""Reading a DXF drawing exactly (floor 3; docs/cad-import.md).

ezdxf (the ``import`` extra) gives the structure: its tag loader splits the
file into (group code, value text) pairs.  Every number is read from that
text (:func:`exactgrasp.cad.exact.decimal`): ``0.1`` is 1/10.

Read, in the ENTITIES section (model space): LINE; ARC and CIRCLE;
LWPOLYLINE and 2D POLYLINE with bulges (a bulge b = tan(angle/4) is a
circular arc whose centre is rational when b is); ELLIPSE; SPLINE of degree
at most 3 given by control points (and weights), cut into exact Bezier
pieces by knot insertion in rational arithmetic.  Anything else is refused.

The entities are chained into closed outlines by their exact end points.
Two kinds of end are not exact as written, because CAD computes them from an
angle (an ARC's start and end angles; an ELLIPSE's start and end parameters,
in radians):

- such an end *snaps* to the exact end of a neighbour lying within
  ``SNAP`` (1e-9 of the drawing's size, the largest absolute coordinate but at
  least 1); an ARC whose snapped ends are then not exactly on its circle has
  its centre moved (exactly, to the nearest point of the perpendicular
  bisector of its ends), by at most ``CENTRE_MOVE`` (1e-6 of the size);
- an end with no exact neighbour within ``SNAP`` becomes a rational point of
  its own circle (rational radius) or ellipse, within ``SNAP`` of the float
  end; ends of other entities within ``SNAP`` of it then snap to it, an
  ELLIPSE end moving a written neighbour's end onto the ellipse (a rational
  point of an ellipse rarely has the short decimals CAD writes).

Angles that are integer multiples of 15 degrees (and ellipse parameters 0)
are exact and need no snapping.
"""
from __future__ import annotations

import io
import math
from fractions import Fraction

from .exact import add, cos_sin_degrees, decimal, div, exact, mul, neg, sq, sub
from .outline import Bezier, Circular, Conic, DrawingProblem, Line, Outline, same_point

__all__ = ["read_dxf", "SNAP", "CENTRE_MOVE", "bezier_pieces"]

SNAP = 1e-9
CENTRE_MOVE = 1e-6
MAX_ENTITIES = 100_000


# ------------------------------------------------------------------ tags

def _tags(path):
    try:
        from ezdxf.lldxf.tagger import ascii_tags_loader
    except ImportError:  # pragma: no cover - the extra is missing
        raise DrawingProblem(None, "reading DXF needs the 'import' extra: pip install 'exactgrasp[import]'") from None
    with open(path, "rb") as fh:
        data = fh.read()
    if data.startswith(b"AutoCAD Binary DXF"):
        raise DrawingProblem(None, "binary DXF is not read (save the drawing as ASCII DXF)")
    text = data.decode("utf-8", errors="replace")
    try:
        return list(ascii_tags_loader(io.StringIO(text)))
    except Exception as e:  # ezdxf raises DXFStructureError and value errors
        raise DrawingProblem(None, f"not a readable DXF file ({type(e).__name__}: {' '.join(str(e).split())[:120]})") from None


def _entities(tags):
    """(type, [(code, text)], index) of the ENTITIES section, in file order."""
    out = []
    i, n = 0, len(tags)
    while i < n:
        if tags[i].code == 0 and tags[i].value == "SECTION" and i + 1 < n and tags[i + 1].value == "ENTITIES":
            i += 2
            cur = None
            while i < n and not (tags[i].code == 0 and tags[i].value == "ENDSEC"):
                t = tags[i]
                if t.code == 0:
                    cur = (t.value, [])
                    out.append(cur)
                    if len(out) > MAX_ENTITIES:
                        raise DrawingProblem(None, f"more than {MAX_ENTITIES} entities (limit)")
                elif cur is not None:
                    cur[1].append((t.code, t.value))
                i += 1
            break
        i += 1
    return out


class _Ent:
    def __init__(self, kind, tags, index):
        self.kind, self.tags, self.index = kind, tags, index
        handle = next((v for c, v in tags if c == 5), None)
        self.where = f"{kind} #{index}" + (f" (handle {handle})" if handle else "")

    def all(self, code):
        return [v for c, v in self.tags if c == code]

    def num(self, code, default=None):
        vals = self.all(code)
        if not vals:
            if default is None:
                raise DrawingProblem(self.where, f"group code {code} is missing")
            return Fraction(default)
        try:
            return decimal(vals[0])
        except ValueError as e:
            raise DrawingProblem(self.where, f"group code {code}: {e}") from None

    def int(self, code, default=0):
        vals = self.all(code)
        try:
            return int(vals[0]) if vals else default
        except ValueError:
            raise DrawingProblem(self.where, f"group code {code}: {vals[0]!r} is not an integer") from None

    def point(self, code):
        x, y = self.num(code), self.num(code + 10)
        if self.all(code + 20) and self.num(code + 20) != 0:
            raise DrawingProblem(self.where, "not in the xy plane (z is not 0)")
        return (x, y)

    def ocs_sign(self) -> int:
        """+1 for extrusion (0, 0, 1), -1 for (0, 0, -1) (x mirrored); others refused."""
        ex, ey, ez = self.num(210, 0), self.num(220, 0), self.num(230, 1)
        if ex == 0 and ey == 0 and ez != 0:
            return 1 if ez > 0 else -1
        raise DrawingProblem(self.where, "extrusion direction is not along z (a 3D entity)")


# ------------------------------------------------------------- proto ends

class _End:
    """An end of an entity: exact (``value``) or to be made exact (``approx``,
    its float point, on ``curve``); ``angle`` for ends computed from an angle
    (they may snap), ``movable`` for ELLIPSE ends (they stay on the ellipse)."""

    def __init__(self, value=None, approx=None, curve=None, movable=False, angle=False):
        self.value, self.approx, self.curve, self.movable = value, approx, curve, movable
        self.angle = angle or value is None  # computed from an angle: may snap

    def float(self):
        if self.value is not None:
            return (float(self.value[0]), float(self.value[1]))
        return self.approx


class _CircleCurve:
    def __init__(self, c, r):
        self.c, self.r = c, r

    def rational_point(self, approx, tol):
        cx, cy = float(self.c[0]), float(self.c[1])
        s = math.atan2(approx[1] - cy, approx[0] - cx)
        u = _rational_unit(s, tol / max(float(self.r), 1e-300))
        return (self.c[0] + self.r * u[0], self.c[1] + self.r * u[1])

    def contains(self, p) -> bool:
        return add(sq(sub(p[0], self.c[0])), sq(sub(p[1], self.c[1]))) == sq(self.r)


class _EllipseCurve:
    def __init__(self, c, m):
        self.c, self.m = c, m  # m = (m11, m12, m21, m22)

    def unit(self, p):
        m11, m12, m21, m22 = self.m
        det = m11 * m22 - m12 * m21
        dx, dy = Fraction(p[0]) - self.c[0], Fraction(p[1]) - self.c[1]
        return ((m22 * dx - m12 * dy) / det, (-m21 * dx + m11 * dy) / det)

    def contains(self, p) -> bool:
        if not all(isinstance(v, (int, Fraction)) for v in p):
            return False
        u = self.unit(p)
        return u[0] * u[0] + u[1] * u[1] == 1

    def rational_point(self, approx, tol):
        m11, m12, m21, m22 = (float(v) for v in self.m)
        det = m11 * m22 - m12 * m21
        dx, dy = approx[0] - float(self.c[0]), approx[1] - float(self.c[1])
        s = math.atan2(-m21 * dx + m11 * dy, m22 * dx - m12 * dy) if det > 0 else \
            math.atan2(-(-m21 * dx + m11 * dy), -(m22 * dx - m12 * dy))
        scale = max(abs(m11), abs(m12), abs(m21), abs(m22), 1e-300)
        u = _rational_unit(s, tol / scale)
        return (self.c[0] + self.m[0] * u[0] + self.m[1] * u[1], self.c[1] + self.m[2] * u[0] + self.m[3] * u[1])


def _rational_unit(s, tol):
    """A rational unit vector within tol of (cos s, sin s), small denominators first."""
    target = (math.cos(s), math.sin(s))
    flip = abs(s) > math.pi / 2
    half = math.tan((s - math.pi) / 2 if flip else s / 2)
    for d in (10 ** k for k in range(1, 17)):
        t = Fraction(half).limit_denominator(d)
        den = 1 + t * t
        u = ((1 - t * t) / den, 2 * t / den)
        if flip:
            u = (-u[0], -u[1])
        if math.hypot(float(u[0]) - target[0], float(u[1]) - target[1]) <= tol / 4:
            return u
    t = Fraction(half)
    den = 1 + t * t
    u = ((1 - t * t) / den, 2 * t / den)
    return (-u[0], -u[1]) if flip else u


# ------------------------------------------------------------ entities

def _angle_end(center, r, deg, curve):
    cs = cos_sin_degrees(deg)
    if cs is not None:
        return _End(value=(add(center[0], mul(r, cs[0])), add(center[1], mul(r, cs[1]))), curve=curve, angle=True)
    a = math.radians(float(deg))
    return _End(approx=(float(center[0]) + float(r) * math.cos(a), float(center[1]) + float(r) * math.sin(a)),
                curve=curve)


class _Proto:
    """An entity piece before its ends are exact: kind, data, ends."""

    def __init__(self, kind, ent, ends, data):
        self.kind, self.ent, self.ends, self.data = kind, ent, ends, data


def _line(e):
    p0, p1 = e.point(10), e.point(11)
    if same_point(p0, p1):
        return []
    return [_Proto("line", e, [_End(p0), _End(p1)], None)]


def _circle(e, arc):
    sgn_ocs = e.ocs_sign()
    c = e.point(10)
    c = (sgn_ocs * c[0], c[1])
    r = e.num(40)
    if r <= 0:
        raise DrawingProblem(e.where, f"radius {r} is not positive")
    if not arc:
        p = (c[0] + r, c[1])
        return [_Proto("full-circle", e, [_End(p), _End(p)], (c, r))]
    a0, a1 = e.num(50), e.num(51)
    if (a1 - a0) % 360 == 0:
        p = (c[0] + r, c[1])
        return [_Proto("full-circle", e, [_End(p), _End(p)], (c, r))]
    if sgn_ocs < 0:  # mirrored: the angles run the other way about the mirrored centre
        a0, a1 = 180 - a1, 180 - a0
    curve = _CircleCurve(c, r)
    return [_Proto("arc", e, [_angle_end(c, r, a0, curve), _angle_end(c, r, a1, curve)], (c, r))]


def _bulge_arc(e, p0, p1, b):
    """The circular arc from p0 to p1 of bulge b (counter-clockwise when b > 0)."""
    vx, vy = p1[0] - p0[0], p1[1] - p0[1]
    k = (1 / b - b) / 4
    c = ((p0[0] + p1[0]) / 2 - k * vy, (p0[1] + p1[1]) / 2 + k * vx)
    return _Proto("bulge", e, [_End(p0), _End(p1)], (c, b > 0))


def _vertices_to_protos(e, verts, closed):
    """verts: [(point, bulge)]; segments between consecutive vertices."""
    out = []
    n = len(verts)
    if n < 2:
        raise DrawingProblem(e.where, "a polyline needs at least 2 vertices")
    for i in range(n if closed else n - 1):
        (p0, b), (p1, _) = verts[i], verts[(i + 1) % n]
        if same_point(p0, p1):
            continue
        out.append(_bulge_arc(e, p0, p1, b) if b != 0 else _Proto("line", e, [_End(p0), _End(p1)], None))
    return out


def _lwpolyline(e):
    s = e.ocs_sign()
    verts = []
    cur = None
    for code, v in e.tags:
        if code == 10:
            cur = [decimal(v), None, Fraction(0)]
            verts.append(cur)
        elif code == 20 and cur is not None:
            cur[1] = decimal(v)
        elif code == 42 and cur is not None:
            cur[2] = decimal(v)
    if any(v[1] is None for v in verts):
        raise DrawingProblem(e.where, "a vertex lacks its y (group code 20)")
    pts = [((s * x, y), s * b) for x, y, b in verts]
    return _vertices_to_protos(e, pts, bool(e.int(70) & 1))


def _polyline(e, vertices):
    flags = e.int(70)
    if flags & (2 | 4 | 8 | 16 | 64):
        raise DrawingProblem(e.where, "a 3D, mesh, or curve-fit POLYLINE is not read (only 2D polylines)")
    s = e.ocs_sign()
    pts = []
    for v in vertices:
        if v.int(70) & (1 | 8 | 16):
            raise DrawingProblem(v.where, "a curve-fit or spline-frame vertex is not read")
        p = v.point(10)
        pts.append(((s * p[0], p[1]), s * v.num(42, 0)))
    return _vertices_to_protos(e, pts, bool(flags & 1))


def _ellipse(e):
    c = e.point(10)
    maj = e.point(11)
    ratio = e.num(40)
    if not 0 < ratio <= 1 or (maj[0] == 0 and maj[1] == 0):
        raise DrawingProblem(e.where, "a degenerate ellipse (ratio not in (0, 1] or a zero axis)")
    s = e.ocs_sign()
    minor = (-ratio * maj[1] * s, ratio * maj[0] * s)
    m = (maj[0], minor[0], maj[1], minor[1])
    curve = _EllipseCurve(c, m)
    p0, p1 = float(e.num(41, 0)), float(e.num(42, 2 * math.pi))
    sweep = (p1 - p0) % (2 * math.pi)
    if sweep <= SNAP or 2 * math.pi - sweep <= SNAP:
        p = _at(curve, (1, 0))
        return [_Proto("full-ellipse", e, [_End(p), _End(p)], (curve,))]
    ends = []
    for p in (p0, p1):
        q = p / (math.pi / 2)
        if p == 0 or abs(q - round(q)) <= SNAP:
            u = ((1, 0), (0, 1), (-1, 0), (0, -1))[round(q) % 4]
            ends.append(_End(_at(curve, u), curve=curve, movable=True, angle=True))
        else:
            cx, cy = float(c[0]), float(c[1])
            ends.append(_End(approx=(cx + float(m[0]) * math.cos(p) + float(m[1]) * math.sin(p),
                                     cy + float(m[2]) * math.cos(p) + float(m[3]) * math.sin(p)),
                             curve=curve, movable=True))
    return [_Proto("ellipse", e, ends, (curve,))]


def _at(curve, u):
    m = curve.m
    return (curve.c[0] + m[0] * u[0] + m[1] * u[1], curve.c[1] + m[2] * u[0] + m[3] * u[1])


def bezier_pieces(degree, knots, ctrl, weights=None):
    """Exact Bezier pieces of a B-spline (rational arithmetic, Boehm's knot
    insertion): a list of (controls, weights or None), one per non-empty
    knot span of the domain [knots[p], knots[n + 1]]."""
    p = degree
    U = [Fraction(k) for k in knots]
    w = [Fraction(x) for x in weights] if weights else [Fraction(1)] * len(ctrl)
    P = [(Fraction(x) * wi, Fraction(y) * wi, wi) for (x, y), wi in zip(ctrl, w)]
    n = len(P) - 1
    a, b = U[p], U[n + 1]
    distinct = sorted({u for u in U if a <= u <= b})
    for u in distinct:
        while sum(1 for k in U if k == u) < p:
            k = max(i for i in range(len(U) - 1) if U[i] <= u < U[i + 1]) if u < U[-1] else None
            if k is None:
                break
            s = sum(1 for x in U if x == u)
            Q = []
            for i in range(len(P) + 1):
                if i <= k - p:
                    Q.append(P[i])
                elif i >= k - s + 1:
                    Q.append(P[i - 1])
                else:
                    al = (u - U[i]) / (U[i + p] - U[i])
                    Q.append(tuple(al * P[i][j] + (1 - al) * P[i - 1][j] for j in range(3)))
            P = Q
            U = U[:k + 1] + [u] + U[k + 1:]
    n = len(P) - 1
    out = []
    for i in range(p, n + 1):
        if U[i] < U[i + 1] and a <= U[i] and U[i + 1] <= b:
            seg = P[i - p:i + 1]
            ws = [q[2] for q in seg]
            pts = [(q[0] / q[2], q[1] / q[2]) for q in seg]
            out.append((pts, None if all(x == ws[0] for x in ws) else ws))
    return out


def _spline(e):
    degree = e.int(71)
    if not 1 <= degree <= 3:
        raise DrawingProblem(e.where, f"degree {degree} is not read (degree 1 to 3)")
    knots = [decimal(v) for v in e.all(40)]
    weights = [decimal(v) for v in e.all(41)]
    xs, ys = [decimal(v) for v in e.all(10)], [decimal(v) for v in e.all(20)]
    if not xs:
        raise DrawingProblem(e.where, "a SPLINE given by fit points only is not read (its control points are "
                             "not in the file; save it with control points)")
    if len(xs) != len(ys):
        raise DrawingProblem(e.where, "control points lack coordinates")
    if any(v != 0 for v in (decimal(v) for v in e.all(30))):
        raise DrawingProblem(e.where, "not in the xy plane (z is not 0)")
    ctrl = list(zip(xs, ys))
    if len(knots) != len(ctrl) + degree + 1:
        raise DrawingProblem(e.where, f"{len(knots)} knots for {len(ctrl)} control points of degree {degree} "
                             f"(need {len(ctrl) + degree + 1})")
    if any(b < a for a, b in zip(knots, knots[1:])):
        raise DrawingProblem(e.where, "the knots decrease")
    if weights and (len(weights) != len(ctrl) or any(x <= 0 for x in weights)):
        raise DrawingProblem(e.where, "the weights must be positive, one per control point")
    out = []
    for pts, ws in bezier_pieces(degree, knots, ctrl, weights or None):
        if same_point(pts[0], pts[-1]) and all(same_point(q, pts[0]) for q in pts):
            continue
        out.append(_Proto("bezier", e, [_End(pts[0]), _End(pts[-1])], (tuple(pts), None if ws is None else tuple(ws))))
    if not out:
        raise DrawingProblem(e.where, "the spline is a single point")
    return out


# --------------------------------------------------------------- snapping

def _snap(protos, scale):
    tol = SNAP * scale
    pool = {}  # exact point (simplest types) -> (point, its floats)
    grid = {}  # float cell of side tol -> keys: points within tol are in neighbouring cells

    def cell(f):
        return (math.floor(f[0] / tol), math.floor(f[1] / tol))

    def near(f):
        found = []
        cx, cy = cell(f)
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for k in grid.get((cx + dx, cy + dy), ()):
                    q, qf = pool[k]
                    if math.hypot(qf[0] - f[0], qf[1] - f[1]) <= tol:
                        found.append(q)
        return found

    def add_pool(q):
        k = (exact(q[0]), exact(q[1]))
        if k not in pool:
            qf = (float(q[0]), float(q[1]))
            pool[k] = (q, qf)
            grid.setdefault(cell(qf), []).append(k)

    count = {}
    for pr in protos:
        for end in pr.ends:
            if end.value is not None:
                add_pool(end.value)
                key = (exact(end.value[0]), exact(end.value[1]))
                count[key] = count.get(key, 0) + 1
    moved = {}
    for pr in protos:
        for end in pr.ends:
            if not end.angle:
                continue  # written as coordinates: exact as written
            f = end.float()
            if end.value is not None:  # an exact angle end
                if count[(exact(end.value[0]), exact(end.value[1]))] > 1:
                    continue  # it meets a neighbour exactly
                cands = [q for q in near(f) if not same_point(q, end.value)]
                if not cands:
                    continue
            else:
                cands = near(f)
            if end.movable:  # an ELLIPSE end: it must stay on the ellipse
                on = [q for q in cands if end.curve.contains(q)]
                if len(on) == 1:
                    end.value = on[0]
                    continue
                q = end.value if end.value is not None else end.curve.rational_point(f, tol)
                for old in cands:
                    moved[(exact(old[0]), exact(old[1]))] = q
                end.value = q
                add_pool(q)
                continue
            if len(cands) > 1:
                raise DrawingProblem(pr.ent.where, f"an end near ({f[0]:.9g}, {f[1]:.9g}) is within the snapping "
                                     f"tolerance of {len(cands)} different points")
            if cands:
                end.value = cands[0]
            else:
                end.value = end.curve.rational_point(f, tol)
                add_pool(end.value)
    if moved:
        for pr in protos:
            for end in pr.ends:
                key = (exact(end.value[0]), exact(end.value[1]))
                if key in moved:
                    end.value = moved[key]


def _segment(pr, scale):
    e = pr.ent
    (p0, p1) = (pr.ends[0].value, pr.ends[1].value)
    if pr.kind == "line":
        return Line(p0, p1, e.where)
    if pr.kind == "full-circle":
        c, r = pr.data
        return Circular(c, p0, p0, True, True, e.where)
    if pr.kind == "bulge":
        c, ccw = pr.data
        return Circular(c, p0, p1, ccw, False, e.where)
    if pr.kind == "arc":
        c, r = pr.data
        if same_point(p0, p1):
            raise DrawingProblem(e.where, "the arc's ends snapped to one point")
        d0 = add(sq(sub(p0[0], c[0])), sq(sub(p0[1], c[1])))
        d1 = add(sq(sub(p1[0], c[0])), sq(sub(p1[1], c[1])))
        if sub(d0, d1) != 0:
            c = _refit_centre(c, p0, p1)
            shift = math.hypot(float(sub(c[0], pr.data[0][0])), float(sub(c[1], pr.data[0][1])))
            if shift > CENTRE_MOVE * scale:
                raise DrawingProblem(e.where, f"its snapped ends are not on one circle about its centre "
                                     f"(the centre would move by {shift:.3g})")
        return Circular(c, p0, p1, True, False, e.where)
    curve = pr.data[0]
    if pr.kind == "full-ellipse":
        return Conic(curve.c, curve.m, (1, 0), (1, 0), True, True, e.where)
    if pr.kind == "ellipse":
        if not all(curve.contains(p) for p in (p0, p1)):
            raise DrawingProblem(e.where, "an end is not on the ellipse")
        return Conic(curve.c, curve.m, curve.unit(p0), curve.unit(p1), True, False, e.where)
    pts, ws = pr.data
    if len(pts) == 2:
        return Line(p0, p1, e.where)
    return Bezier(pts, ws, e.where)


def _refit_centre(c, p0, p1):
    """The point of the perpendicular bisector of p0 p1 nearest c (exact)."""
    mx, my = div(add(p0[0], p1[0]), 2), div(add(p0[1], p1[1]), 2)
    nx, ny = neg(sub(p1[1], p0[1])), sub(p1[0], p0[0])  # direction of the bisector
    k = div(add(mul(sub(c[0], mx), nx), mul(sub(c[1], my), ny)), add(sq(nx), sq(ny)))
    return (add(mx, mul(k, nx)), add(my, mul(k, ny)))


# ---------------------------------------------------------------- chaining

def _chain(segments):
    """Closed outlines from segments by exact end points."""
    ends = {}
    for i, s in enumerate(segments):
        for side, p in ((0, s.start), (1, s.end)):
            ends.setdefault((exact(p[0]), exact(p[1])), []).append((i, side))
    for key, lst in ends.items():
        if len(lst) == 1:
            s = segments[lst[0][0]]
            raise DrawingProblem(s.where, f"open outline: its end at ({_fmt(key[0])}, {_fmt(key[1])}) meets "
                                 f"no other entity exactly (snapping moves only ends computed from angles)")
        if len(lst) > 2:
            names = ", ".join(sorted({segments[i].where for i, _ in lst}))
            raise DrawingProblem(names, f"self-intersecting outline: {len(lst)} ends meet at "
                                 f"({_fmt(key[0])}, {_fmt(key[1])})")
    used = [False] * len(segments)
    outlines = []
    for i0 in range(len(segments)):
        if used[i0]:
            continue
        chain = [segments[i0]]
        used[i0] = True
        first = segments[i0].start
        cur = segments[i0].end
        while not same_point(cur, first):
            key = (exact(cur[0]), exact(cur[1]))
            nxt = [(i, side) for i, side in ends[key] if not used[i]]
            i, side = nxt[0]
            used[i] = True
            s = segments[i] if side == 0 else segments[i].reversed()
            chain.append(s)
            cur = s.end
        names = []
        for s in chain:
            if s.where not in names:
                names.append(s.where)
        where = "outline of " + ", ".join(names[:3]) + (f" and {len(names) - 3} more" if len(names) > 3 else "")
        outlines.append(Outline(chain, where))
    return outlines


def _fmt(v):
    return str(v) if isinstance(v, (int, Fraction)) else f"{float(v):.9g}"


# -------------------------------------------------------------------- read

def read_dxf(path) -> list:
    """The closed outlines of the DXF file at ``path`` (a list of Outline)."""
    raw = _entities(_tags(path))
    ents = [_Ent(k, t, i + 1) for i, (k, t) in enumerate(raw)]
    protos = []
    i = 0
    while i < len(ents):
        e = ents[i]
        i += 1
        if any(c == 67 and v.strip() == "1" for c, v in e.tags):
            continue  # paper space
        try:
            if e.kind == "LINE":
                protos += _line(e)
            elif e.kind in ("ARC", "CIRCLE"):
                protos += _circle(e, e.kind == "ARC")
            elif e.kind == "LWPOLYLINE":
                protos += _lwpolyline(e)
            elif e.kind == "POLYLINE":
                verts = []
                while i < len(ents) and ents[i].kind == "VERTEX":
                    verts.append(ents[i])
                    i += 1
                if i < len(ents) and ents[i].kind == "SEQEND":
                    i += 1
                protos += _polyline(e, verts)
            elif e.kind == "ELLIPSE":
                protos += _ellipse(e)
            elif e.kind == "SPLINE":
                protos += _spline(e)
            else:
                raise DrawingProblem(e.where, "unsupported entity (read: LINE, ARC, CIRCLE, LWPOLYLINE, POLYLINE, "
                                     "ELLIPSE, SPLINE)")
        except ValueError as err:
            if isinstance(err, DrawingProblem):
                raise
            raise DrawingProblem(e.where, str(err)) from None
    if not protos:
        return []
    coords = [abs(v) for pr in protos for end in pr.ends for v in end.float()]
    scale = max([1.0] + coords)
    _snap(protos, scale)
    return _chain([_segment(pr, scale) for pr in protos])
