"""Shared symbolic pieces of the closed forms: sympy expressions from exact
numbers, comparison with the library's exact values, recorded checks, sign
predicates decided for positive symbols, text of conditions and intervals."""
from __future__ import annotations

from fractions import Fraction

import sympy as sp

from ..errors import ExactGraspError

__all__ = ["sym_expr", "ClosedFormError", "to_fraction", "library_number", "same_number", "from_mpoly",
           "proportional", "pretty", "interval_text", "record_check", "part_spec", "Signs",
           "decide_positive_symbols", "component", "cond_text"]


def sym_expr(x):
    """A sympy expression from a sympy object or an exact Python number (never
    from text: closed forms are built from the library's own data)."""
    if isinstance(x, sp.Basic):
        return x
    if isinstance(x, bool):
        raise TypeError("not a number")
    if isinstance(x, int):
        return sp.Integer(x)
    if isinstance(x, Fraction):
        return sp.Rational(x.numerator, x.denominator)
    raise TypeError(f"closed forms take sympy expressions or exact rationals, not {type(x).__name__}")


class ClosedFormError(ExactGraspError):
    """A symbolic derivation disagreed with the exact library, or a sample
    is degenerate (a predicate vanishes at the sample but not identically)."""


def to_fraction(v) -> Fraction:
    """A sympy (or Python) rational as a Fraction."""
    v = sp.Rational(v)
    return Fraction(int(v.p), int(v.q))


def library_number(v):
    """A library number (int, Fraction, Real) as a sympy Rational when rational."""
    from ..numbers import Real
    if isinstance(v, Real):
        if not v.is_rational():
            return None
        v = v.to_fraction()
    v = Fraction(v)
    return sp.Rational(v.numerator, v.denominator)


def same_number(lib, sym) -> bool:
    """Exact equality of a library value and a sympy rational."""
    if lib is None or sym is None:
        return lib is None and sym is None
    q = library_number(lib)
    return q is not None and sp.Rational(sym) == q


def from_mpoly(f, gens):
    """A python-flint fmpz_mpoly as a sympy expression in ``gens``."""
    out = sp.Integer(0)
    for exps, c in f.to_dict().items():
        term = sp.Integer(int(c))
        for g, e in zip(gens, exps):
            term *= g ** int(e)
        out += term
    return sp.expand(out)


def proportional(e1, e2):
    """The constant c with e1 = c e2 (None if the two are not proportional)."""
    if e2 == 0:
        return None
    q = sp.cancel(sym_expr(e1) / e2)
    return q if q.is_number and q != 0 else None


def pretty(e, subs) -> str:
    """A rational function as text, its denominator written positive at ``subs``
    (2*T/(1 - T**2) rather than -2*T/((T - 1)*(T + 1)))."""
    if e is None:
        return "none"
    num, den = sp.fraction(sp.cancel(sym_expr(e)))
    if den.subs(subs) < 0:
        num, den = -num, -den
    n, d = sp.factor_terms(sp.expand(num)), sp.factor_terms(sp.expand(den))
    if d == 1:
        return str(n)
    ns = f"({n})" if isinstance(n, sp.Add) else str(n)
    ds = str(d) if (d.is_Symbol or d.is_Integer) else f"({d})"
    return f"{ns}/{ds}"


def interval_text(iv, var) -> str:
    lo = f"{iv.left} {'<' if iv.left_open else '<='} "
    hi = f" {'<' if iv.right_open else '<='} {iv.right}"
    return f"{lo}{var}{hi}"


def record_check(checked, what, instance, library, closed, equal):
    checked.append({"quantity": what, "instance": instance, "library": str(library),
                    "closed_form": str(closed), "equal": bool(equal)})
    if not equal:
        raise ClosedFormError(f"{what} at {instance}: library {library} != closed form {closed}")


def part_spec(d):
    from ..parts.loader import part_from_dict
    return part_from_dict(dict(d, name=d.get("name", "closedform-instance")))


class Signs:
    """Exact sign predicates on expressions in the parameters.

    Each sign is decided at a rational sample (where the library computed
    the structure); every factor whose sign is not implied by the base
    assumptions is recorded as a validity condition ``f > 0`` (a sufficient
    condition for the same decision elsewhere).  A predicate that vanishes at
    the sample but not identically makes the sample degenerate."""

    def __init__(self, sample, decide):
        self.sample = {k: sp.Rational(v) for k, v in sample.items()}
        self.decide = decide
        self.conditions = []
        self._seen = set()
        self.calls = 0

    def at(self, e):
        return sym_expr(e).subs(self.sample)

    def sign(self, expr, why="") -> int:
        self.calls += 1
        e = sp.cancel(sp.together(sym_expr(expr)))
        if e == 0:
            return 0
        v = self.at(e)
        if v == 0:
            raise ClosedFormError(f"degenerate sample {self.sample}: {e} vanishes there but not identically"
                                  + (f" ({why})" if why else ""))
        s = 1 if v > 0 else -1
        for part in sp.fraction(e):
            if not part.free_symbols:
                continue
            _, facs = sp.factor_list(part)
            for f, _m in facs:
                known = self.decide(f)
                fv = self.at(f)
                if known is not None:
                    if known * fv <= 0:  # pragma: no cover - the sample violates the assumptions
                        raise ClosedFormError(f"sample {self.sample} violates the assumptions ({f})")
                    continue
                g = f if fv > 0 else -f
                key = sp.expand(g)
                if key not in self._seen:
                    self._seen.add(key)
                    self.conditions.append(g)
        return s


def decide_positive_symbols(f):
    """Sign of f when implied by its symbols being positive (None if not)."""
    if f.is_positive:
        return 1
    if f.is_negative:
        return -1
    return None


def component(region, x):
    """The connected component of a union of intervals that contains x."""
    parts = region.args if isinstance(region, sp.Union) else (region,)
    for p in parts:
        if x in p:
            return p
    raise ClosedFormError(f"sample {x} outside its own validity region {region}")  # pragma: no cover


def cond_text(conds):
    out = []
    for g in conds:
        fs = sorted(g.free_symbols, key=str)
        if len(fs) == 2 and sp.expand(g - (fs[0] - fs[1])) == 0:
            out.append(f"{fs[0]} > {fs[1]}")
        elif len(fs) == 2 and sp.expand(g - (fs[1] - fs[0])) == 0:
            out.append(f"{fs[1]} > {fs[0]}")
        else:
            out.append(f"{sp.expand(g)} > 0")
    return out
