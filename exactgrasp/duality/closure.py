"""Predicates of the duality construction: is the paper's chain defined, does
it close, and does any zero-friction part have the given grasp function
(docs/duality.md states and proves the closure theorem).

All decisions are exact signs and equalities of polynomials in the input
direction vectors (STYLE.md: decide on input data).  With ``u, a, v`` a
step's start, fixed point and end as direction vectors, the paper's
parallelogram for the step exists iff ``u.a > 0`` and ``v.a > 0`` (angles
MLO = pi/2 - (a - u) and LMO = pi/2 - (v - a) positive), and by the law of
sines ``|OM| / |OL| = cos(a - u) / cos(v - a)``.  A ramp rotated about its
midpoint gives ``|OM| = |OL|``.  The chain closes after half a turn iff the
product of these ratios over the steps of a half turn is 1.
"""
from __future__ import annotations

from fractions import Fraction

from ..mechanics.steps import STEP, RAMP
from ..numbers import certified_sign
from ..numbers.real import as_real, ball_sign
from .stepramp import step_kind, INTERIOR, DECREASING, INCREASING

__all__ = ["dot", "ratio", "half_turn", "paper_defined", "paper_closes", "feasibility", "low_degree_vector"]


def dot(a, b):
    """Dot product of two orientations' direction vectors (exact)."""
    return a.x * b.x + a.y * b.y


class low_degree_vector:
    """A direction vector ``(x, y)`` of an orientation with the smallest
    degree: the integer vector of a rational orientation, else
    ``(+-1, +-slope)`` (or ``(0, +-1)``).  An algebraic orientation's own
    coordinates can each have a high degree (curved parts); its slope has
    the degree of the angle itself.  Scale-invariant predicates (signs of
    dot products, the closure product) give the same answers on it."""

    __slots__ = ("x", "y")

    def __init__(self, o):
        if o.is_rational():
            self.x, self.y = o.x, o.y
            return
        sx, k = o._key()
        if sx == 0:
            self.x, self.y = 0, k
        else:
            self.x, self.y = sx, (k if sx > 0 else -k)


def ratio(a, b):
    """a / b exactly, rational when possible."""
    if isinstance(a, (int, Fraction)) and isinstance(b, (int, Fraction)):
        q = Fraction(a) / Fraction(b)
        return q.numerator if q.denominator == 1 else q
    r = as_real(a) / as_real(b)
    if r.is_rational():
        q = r.to_fraction()
        return q.numerator if q.denominator == 1 else q
    return r


def half_turn(g, start: int = 0):
    """The n/2 pieces of one half turn beginning with piece ``start``."""
    ps = g.pieces
    n = len(ps)
    return [ps[(start + i) % n] for i in range(n // 2)]


def paper_defined(g):
    """(True, None) when every step's parallelogram exists, else (False,
    reason): a step whose fixed point is 90 degrees or more from one of its
    ends has no triangle OLM with the paper's angles."""
    for i, p in enumerate(half_turn(g)):
        if p.kind != STEP:
            continue
        A = low_degree_vector(p.fixed)
        for end, name in ((p.start, "start"), (p.end, "end")):
            # the sign by the certified filter on the lowest-degree vectors
            # (the sum of two products of algebraic coordinates is never built)
            E = low_degree_vector(end)
            if certified_sign(lambda ax, ay, bx, by: ax * bx + ay * by, E.x, E.y, A.x, A.y) <= 0:
                return False, (f"step {i} ([{p.start.degrees():.6g}, {p.start.degrees() + p.measure_degrees():.6g}) deg) "
                               f"has its fixed point {p.fixed.degrees():.6g} deg at 90 degrees or more from its {name}: "
                               "the paper's parallelogram does not exist")
    return True, None


def paper_closure_product(g):
    """(P, G, lam): the chain's scale after half a turn is P sqrt(G) times
    the first vertex's, and the ray it lands on is -lam times the first ray;
    P = prod over steps of (u.a)/(v.a), G = prod over ramps of |u|^2/|v|^2."""
    half = half_turn(g)
    V = low_degree_vector  # the condition is invariant under positive scalings of the rays
    pn, pd, gn, gd = [], [], [], []
    for p in half:
        u, v = V(p.start), V(p.end)
        if p.kind == RAMP:
            gn.append(dot(u, u))
            gd.append(dot(v, v))
        else:
            a = V(p.fixed)
            pn.append(dot(u, a))
            pd.append(dot(v, a))
    u0, um = V(half[0].start), V(half[-1].end)
    lam = ratio(-dot(um, u0), dot(u0, u0))
    return cancelled_quotient(pn, pd), cancelled_quotient(gn, gd), lam


def cancelled_quotient(nums, dens):
    """``prod(nums) / prod(dens)`` exactly, with equal factors of the two
    lists cancelled first (exact equality: different minimal polynomials
    tell two numbers apart at once) and the rest multiplied field by field
    (:mod:`exactgrasp.numbers.field`: products inside one field are
    polynomial arithmetic), so that numbers of different fields are
    multiplied -- by resultants -- only when nothing cancels.  On a
    mirror-symmetric part every step's factor ``(u.a)/(v.a)`` meets its
    mirror image's reciprocal: the product is 1 without any multiplication
    across fields (the paper's chain on the cubic arch over a wedge at
    mu = 1/4: 6.6 CPU s of resultants before).

    >>> from exactgrasp.numbers import Real
    >>> s, t = Real.sqrt(2), Real.sqrt(3)
    >>> cancelled_quotient([s, t, 3], [t, 6, s])
    Fraction(1, 2)
    """
    rest = list(dens)
    top = []
    for x in nums:
        for i, y in enumerate(rest):
            if x == y:
                del rest[i]
                break
        else:
            top.append(x)
    return ratio(_field_product(top), _field_product(rest))


def _field_product(xs):
    """The exact product of xs, rationals first, then each field's numbers
    together, then the fields' products."""
    from ..numbers.field import field_rep
    q = Fraction(1)
    groups = {}
    for x in xs:
        if isinstance(x, (int, Fraction)):
            q *= x
            continue
        rep = field_rep(x)
        if rep is None:
            q *= x.to_fraction()
            continue
        groups.setdefault(id(rep[0]), []).append(x)
    out = q.numerator if q.denominator == 1 else q
    for grp in sorted(groups.values(), key=len, reverse=True):
        acc = grp[0]
        for x in grp[1:]:
            acc = acc * x
        out = ratio(out * acc, 1) if not isinstance(out, (int, Fraction)) or out != 1 else ratio(acc, 1)
    return out


def _closure_ball_excludes_zero(g, precs=(64, 256)) -> bool:
    """Certified filter for :func:`paper_closes`: True when an arb ball of
    ``(P lam)^2 G - 1`` (the products of :func:`paper_closure_product`
    evaluated on balls of the coordinates) misses 0, so the chain certainly
    does not close; False when undecided (then the exact products decide).
    Saves building products of algebraic dot products on curved inputs."""
    half = half_turn(g)
    # one flat argument list (the coordinates of every direction involved)
    # and one expression over it, evaluated on balls by numbers.ball_sign
    terms, coords = [], []

    def idx(o):
        coords.extend((o.x, o.y))
        return len(coords) - 2

    for p in half:
        if p.kind == RAMP:
            terms.append(("G", idx(p.start), idx(p.end)))
        else:
            terms.append(("P", idx(p.start), idx(p.end), idx(p.fixed)))
    i0, im = idx(half[0].start), idx(half[-1].end)

    def value(*c):
        def bdot(i, j):
            return c[i] * c[j] + c[i + 1] * c[j + 1]
        P = G = c[i0] * 0 + 1
        for t in terms:
            if t[0] == "G":
                G = G * (bdot(t[1], t[1]) / bdot(t[2], t[2]))
            else:
                P = P * (bdot(t[1], t[3]) / bdot(t[2], t[3]))
        lam = -bdot(im, i0) / bdot(i0, i0)
        return (P * lam) ** 2 * G - 1

    return ball_sign(value, coords, precs) is not None


def paper_closes(g) -> bool:
    """Whether the paper's chain, as written, closes after half a turn:
    prod over the steps of a half turn of cos(a - u) / cos(v - a) = 1,
    decided exactly as (P lam)^2 G = 1 (see :func:`paper_closure_product`).
    False when the chain is not defined (:func:`paper_defined`)."""
    ok, _ = paper_defined(g)
    if not ok:
        return False
    if _closure_ball_excludes_zero(g):
        return False
    P, G, lam = paper_closure_product(g)
    return certified_sign(lambda P, G, lam: (P * lam) ** 2 * G - 1, P, G, lam) == 0


def feasibility(g):
    """The closure theorem (docs/duality.md): a valid step-ramp function is
    the zero-friction grasp function of some convex part iff

    1. every decreasing step (fixed point at its right end) is followed by a
       ramp and every increasing step (fixed point at its left end) follows a
       ramp, and
    2. it has an interior step (fixed point strictly inside), or both a
       decreasing and an increasing step.

    Returns (True, None) or (False, reason)."""
    ps = g.pieces
    n = len(ps)
    kinds = set()
    for i, p in enumerate(ps):
        if p.kind != STEP:
            continue
        k = step_kind(p)
        kinds.add(k)
        where = f"step [{p.start.degrees():.6g}, {p.start.degrees() + p.measure_degrees():.6g}) deg"
        if k == DECREASING and ps[(i + 1) % n].kind != RAMP:
            return False, (f"the {where} has its fixed point at its right end but is not followed by a ramp: "
                           "zero friction would carry orientations just left of it on past its end")
        if k == INCREASING and ps[(i - 1) % n].kind != RAMP:
            return False, (f"the {where} has its fixed point at its left end but does not follow a ramp: "
                           "zero friction would carry orientations just right of it back past its start")
    if INTERIOR in kinds or (DECREASING in kinds and INCREASING in kinds):
        return True, None
    which = "right" if DECREASING in kinds else "left"
    return False, (f"every step has its fixed point at its {which} end: the width would have to "
                   f"{'fall' if which == 'right' else 'rise'} across every step and stay constant on every ramp, "
                   "so it could not return to its value after half a turn (no zero-friction part exists)")
