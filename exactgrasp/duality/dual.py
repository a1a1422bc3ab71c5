"""Friction/curvature duality (paper, Theorem 2 and section 3.1): from a
step-ramp function to a GP part with that zero-friction grasp function,
exactly, with its verification built in.

>>> from exactgrasp.parts.loader import load_part
>>> from exactgrasp.duality import dual, gamma_d_of
>>> import exactgrasp, os
>>> here = os.path.join(os.path.dirname(exactgrasp.__file__), "data", "ellipse-3x2.json")
>>> r = dual(gamma_d_of(load_part(here), "1/4"))
>>> r.feasible, r.verified, r.closes, r.construction
(True, True, True, 'paper')
"""
from __future__ import annotations

import json
import time
from dataclasses import dataclass, field

from ..mechanics.grasp import grasp_function
from ..mechanics.steps import StepRampFunction
from ..numbers import Real
from ..errors import LimitExceededError
from ..parts.hull import convex_hull
from ..parts.loader import loads_part
from .arcchain import arc_chain
from .chain import ConstructionFailed, corrected_chain, paper_chain
from .closure import feasibility, paper_closes, paper_defined
from .stepramp import validate

__all__ = ["DualResult", "dual", "coordinate_sizes", "breakpoint_degree", "DEFAULT_BUDGET_S", "PAPER",
           "CORRECTED", "PROJECTION", "CONSTRUCTIONS"]

#: the paper's chain, the default corrected construction, and the polygonal alternative
PAPER, CORRECTED, PROJECTION = "paper", "arc-chain", "projection-chain"
CONSTRUCTIONS = (PAPER, CORRECTED, PROJECTION)


@dataclass
class DualResult:
    """The outcome of :func:`dual`.

    Attributes
    ----------
    feasible : bool
        Whether any zero-friction part has the input as its grasp function
        (the closure theorem, docs/duality.md); ``reason`` says why not.
    closes : bool
        Whether the paper's chain of parallelograms, as written, closes.
    paper_defined : bool
        Whether the paper's parallelograms exist at all (every step's fixed
        point within 90 degrees of both ends); ``paper_reason`` otherwise.
    construction : str or None
        "paper", "arc-chain" (the default corrected one) or
        "projection-chain" (arcs only about O; on request).
    verified : bool
        The part file was written, read back by the ordinary loader, and its
        zero-friction grasp function (the general machinery) equals the input
        exactly.  Every result with ``feasible`` True has ``verified`` True.
    part_json : dict or None
        The dual as a part-file object (exact strings).
    part_spec : PartSpec or None
        That file read back.
    gamma : StepRampFunction
        The canonical input; ``gamma_dual`` is the dual's computed function.
    chain :
        The construction's half-turn chain (vertices, ramps), for plots.
    sizes : dict
        Coordinate sizes: max degree, max bits, counts.
    convex : bool or None
        The read-back file's exact hull keeps every listed corner as a
        vertex and every arc as a circular piece (the file is the GP part
        itself, nothing swallowed); None when no dual was built.
    """

    gamma: StepRampFunction
    feasible: bool
    reason: str | None = None
    closes: bool = False
    paper_defined: bool = False
    paper_reason: str | None = None
    construction: str | None = None
    verified: bool = False
    part_json: dict | None = None
    _spec: object = field(default=None, repr=False)
    gamma_dual: StepRampFunction | None = None
    chain: object = None
    sizes: dict = field(default_factory=dict)
    convex: bool | None = None
    timings: dict = field(default_factory=dict)

    @property
    def part_spec(self):
        """The dual's part file read back by the ordinary loader (read
        lazily when the dual was built and verified in a child process)."""
        if self._spec is None and self.part_json is not None:
            self._spec = loads_part(json.dumps(self.part_json), source=f"<dual {self.part_json.get('name', '')}>")
        return self._spec

    @part_spec.setter
    def part_spec(self, value):
        self._spec = value

    @property
    def spec(self):
        return self.part_spec

    def to_part_file_json(self) -> str:
        """The dual part file's text (JSON)."""
        if self.part_json is None:
            raise ValueError("no dual part: " + (self.reason or "not feasible"))
        return json.dumps(self.part_json, indent=1) + "\n"


#: default CPU seconds for building and verifying a dual with irrational breakpoints
DEFAULT_BUDGET_S = 120


def breakpoint_degree(g) -> int:
    """The largest algebraic degree of the slopes of g's breakpoints and
    fixed points (1 for rational directions)."""
    deg = 1
    for p in g.pieces:
        for o in (p.start, p.end, p.fixed):
            if o is None or o.is_rational():
                continue
            k = o._key()[1]
            if isinstance(k, Real):
                deg = max(deg, k.degree)
    return deg


class DualVerificationError(AssertionError):
    """Internal: a constructed dual failed its verification (a bug)."""


def dual(gamma: StepRampFunction, name: str = "dual", source=None, construction: str | None = None,
         verify_budget_s: float | None = DEFAULT_BUDGET_S) -> DualResult:
    """The GP part whose zero-friction grasp function is ``gamma``.

    Parameters
    ----------
    gamma : StepRampFunction
        Validated first (:func:`~exactgrasp.duality.stepramp.validate`).
    construction : None, "paper", "arc-chain" or "projection-chain"
        None: the paper's where it closes and the breakpoints have degree
        at most 2, else the arc-chain.  Forcing
        "paper" on an input where it does not close returns an unverified,
        infeasible-looking result with the reason.
    verify_budget_s : float or None
        CPU seconds allowed for building *and* verifying the dual when the
        breakpoints are irrational (curved parts and algebraic polygons: the
        cost of exact arithmetic grows with the degree of the fields their
        coordinates live in, docs/duality.md, "Sizes").  Both run in a forked
        child; over budget, the result says so in one line and hands out
        nothing (never an unverified part).  None: no limit (in-process).

    Raises
    ------
    StepRampInputError
        When gamma is not a valid step-ramp function.
    """
    if construction is not None and construction not in CONSTRUCTIONS:
        raise ValueError(f"construction must be one of {', '.join(CONSTRUCTIONS)}, not {construction!r}")
    t0 = time.perf_counter()
    g = validate(gamma, source)
    ok, why = feasibility(g)
    deg = breakpoint_degree(g)
    pd, preason = paper_defined(g)
    closes = pd and paper_closes(g)
    res = DualResult(gamma=g, feasible=ok, reason=why, closes=closes, paper_defined=pd, paper_reason=preason)
    res.timings["checks_s"] = time.perf_counter() - t0
    if not ok:
        return res
    # the paper's chain where it closes -- unless the breakpoints have degree
    # above 2: its vertices are products along the chain of numbers of many
    # fields (pairwise resultants), while the arc-chain keeps every
    # coordinate in one field (docs/duality.md, "Algebraic breakpoints")
    use = construction or (PAPER if closes and deg <= 2 else CORRECTED)
    if use == PAPER and not closes:
        res.feasible = True
        res.reason = "the paper's chain does not close on this input" if pd else preason
        res.construction = None
        return res
    if verify_budget_s is not None and deg > 1:
        # algebraic breakpoints: construction and verification under one CPU budget
        out = _in_child(lambda: _build_and_verify(g, use, name, source), verify_budget_s)
        if out is None:
            res.reason = (f"the dual's exact construction and verification did not finish within the "
                          f"{verify_budget_s:g} s CPU budget (breakpoints of algebraic degree {deg}); no dual is "
                          "handed out (raise the budget: --budget SECONDS)")
            res.timings["child_s"] = time.perf_counter() - t0
            return res
        kind, payload = out
    else:
        kind, payload = _build_and_verify(g, use, name, source)
    if kind == "failed":
        res.reason = payload["reason"]
        res.timings.update(payload["timings"])
        return res
    if kind == "error":  # pragma: no cover - an internal error in the child (a bug)
        raise DualVerificationError("building or verifying the dual failed: " + payload["reason"])
    res.construction = payload["construction"]
    res.part_json = payload["part_json"]
    res.sizes = payload["sizes"]
    res.timings.update(payload["timings"])
    res.verified = payload["verified"]
    res.convex = payload["convex"]
    if "spec" in payload:
        res.part_spec, res.gamma_dual, res.chain = payload["spec"], payload["gamma_dual"], payload["chain"]
    else:
        res.gamma_dual = g  # verified equal to g in the child (exact comparison of the read-back file)
    if not res.verified:  # pragma: no cover - a bug: never hand it out
        raise DualVerificationError("the dual's grasp function differs from the input")
    return res


def _build_and_verify(g, use, name, source, keep=True):
    """Build the dual with construction ``use``, write its part file, read
    it back with the ordinary loader and compute its zero-friction grasp
    function with the general machinery; ("ok", payload) with the exact
    verdict, or ("failed", payload) with the reason (construction found no
    configuration, or the file is over the loader's limits)."""
    timings = {}
    t1, c1 = time.perf_counter(), time.process_time()
    try:
        chain = {PAPER: paper_chain, CORRECTED: arc_chain, PROJECTION: corrected_chain}[use](g)
    except ConstructionFailed as e:
        # the closure theorem says a dual exists, but the corrected
        # construction's search for a closing configuration came back empty
        # (a known limitation, docs/duality.md): say so, hand out nothing
        timings["construct_s"] = time.perf_counter() - t1
        timings["cpu_s"] = time.process_time() - c1
        return "failed", {"reason": f"a dual exists (closure theorem) but the {use} construction found no closing "
                                    f"configuration: {e}", "timings": timings}
    if not chain.closes():  # pragma: no cover
        raise DualVerificationError("the constructed chain does not close")
    part_json = chain.part_dict(name)
    timings["construct_s"] = time.perf_counter() - t1
    t2 = time.perf_counter()
    text = json.dumps(part_json)
    try:
        spec = loads_part(text, source=f"<dual of {source or 'input'}>")
    except LimitExceededError as e:
        # honest failure: the construction exists but its file is over the
        # loader's size limits (too many refined links); never hand it out
        timings["verify_s"] = time.perf_counter() - t2
        timings["cpu_s"] = time.process_time() - c1
        return "failed", {"reason": f"the dual was built but its coordinates exceed the part-file limits: {e}",
                          "timings": timings}
    hull = convex_hull(spec)
    gd = grasp_function(hull)
    # the file describes the GP part itself: its hull keeps every corner and every arc
    items = hull.boundary()
    convex = (set(it[1] for it in items if it[0] == "vertex") == set(spec.points)
              and len(set(id(it[1]) for it in items if it[0] == "circle")) == len(spec.arcs))
    timings["verify_s"] = time.perf_counter() - t2
    timings["cpu_s"] = time.process_time() - c1  # construction and verification, CPU seconds
    payload = {"construction": chain.name, "part_json": part_json, "sizes": coordinate_sizes(spec),
               "timings": timings, "verified": gd == g, "convex": convex}
    if keep:
        payload.update(spec=spec, gamma_dual=gd, chain=chain)
    return "ok", payload


def _in_child(job, budget_s):
    """Run ``job()`` (returning ("ok" | "failed", payload)) in a forked child
    under RLIMIT_CPU = budget_s (:func:`exactgrasp.cpu_limit.call_with_cpu_limit`)
    and return its result without the exact objects (part_json, sizes,
    timings, verdict: plain data, sent back as JSON); None when the child ran
    out of CPU time."""
    from ..cpu_limit import ChildError, call_with_cpu_limit

    def plain():
        kind, payload = job()
        for k in ("spec", "gamma_dual", "chain"):
            payload.pop(k, None)
        return [kind, payload]
    try:
        out = call_with_cpu_limit(plain, budget_s)
    except ChildError as e:
        return "error", {"reason": str(e)}
    return None if out is None else tuple(out)


def _bits(c) -> tuple:
    if isinstance(c, Real) and not c.is_rational():
        f = c.minimal_polynomial
        return c.degree, max(abs(int(x)).bit_length() for x in f.coeffs())
    q = c.to_fraction() if isinstance(c, Real) else c
    from fractions import Fraction
    q = Fraction(q)
    return 1, max(abs(q.numerator).bit_length(), q.denominator.bit_length())


def coordinate_sizes(spec) -> dict:
    """Sizes of a part's exact coordinates: the largest algebraic degree and
    the largest bit size (of a rational, or of a minimal polynomial's
    coefficients), over all points and arc end-points."""
    coords = [c for p in spec.points for c in p]
    for a in spec.arcs:
        coords += list(a.frm) + list(a.to)
    sizes = [_bits(c) for c in coords]
    if not sizes:
        return {}
    return {"coordinates": len(sizes), "max_degree": max(d for d, _ in sizes),
            "max_bits": max(b for _, b in sizes),
            "mean_bits": round(sum(b for _, b in sizes) / len(sizes), 1),
            "points": len(spec.points), "arcs": len(spec.arcs)}
