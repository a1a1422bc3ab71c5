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
from ..parts.loader import loads_part
from .arcchain import arc_chain
from .chain import ConstructionFailed, corrected_chain, paper_chain
from .closure import feasibility, paper_closes, paper_defined
from .stepramp import validate

__all__ = ["DualResult", "dual", "coordinate_sizes", "breakpoint_degree", "MAX_BREAKPOINT_DEGREE", "PAPER",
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
    part_spec: object = None
    gamma_dual: StepRampFunction | None = None
    chain: object = None
    sizes: dict = field(default_factory=dict)
    timings: dict = field(default_factory=dict)

    @property
    def spec(self):
        return self.part_spec

    def to_part_file_json(self) -> str:
        """The dual part file's text (JSON)."""
        if self.part_json is None:
            raise ValueError("no dual part: " + (self.reason or "not feasible"))
        return json.dumps(self.part_json, indent=1) + "\n"


#: the largest algebraic degree of a breakpoint direction (its slope) that
#: dual() builds and verifies (the ellipse at rational mu has degree <= 2;
#: conic arcs facing a vertex can have degree 3 or 4 and are refused)
MAX_BREAKPOINT_DEGREE = 2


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
         verify_budget_s: float | None = 60) -> DualResult:
    """The GP part whose zero-friction grasp function is ``gamma``.

    Parameters
    ----------
    gamma : StepRampFunction
        Validated first (:func:`~exactgrasp.duality.stepramp.validate`).
    construction : None, "paper", "arc-chain" or "projection-chain"
        None: the paper's where it closes, else the arc-chain.  Forcing
        "paper" on an input where it does not close returns an unverified,
        infeasible-looking result with the reason.

    verify_budget_s : float or None
        CPU seconds allowed for the verification when the breakpoints are
        irrational (curved parts; their duals' coordinates can make it
        expensive).  It runs in a forked child; over budget, the result says
        so and hands out nothing.  None: no limit (in-process).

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
    if deg > MAX_BREAKPOINT_DEGREE:
        # the dual's coordinates live in Q(slope, sqrt(1 + slope^2)) per
        # breakpoint: degree 2 deg, and the verification combines two such
        # fields (degree (2 deg)^2): out of reach, say so instead of hanging
        res = DualResult(gamma=g, feasible=ok, reason=why, paper_reason="not decided: " + (
            f"breakpoints of degree {deg}"))
        res.timings["checks_s"] = time.perf_counter() - t0
        if ok:
            res.reason = (f"the breakpoints of this step-ramp function are algebraic of degree {deg} (over "
                          f"{MAX_BREAKPOINT_DEGREE} in this version): the dual's coordinates would have degree "
                          f"{2 * deg} and its exact verification is out of reach; no dual is handed out")
        return res
    pd, preason = paper_defined(g)
    closes = pd and paper_closes(g)
    res = DualResult(gamma=g, feasible=ok, reason=why, closes=closes, paper_defined=pd, paper_reason=preason)
    res.timings["checks_s"] = time.perf_counter() - t0
    if not ok:
        return res
    use = construction or (PAPER if closes else CORRECTED)
    if use == PAPER and not closes:
        res.feasible = True
        res.reason = "the paper's chain does not close on this input" if pd else preason
        res.construction = None
        return res
    t1 = time.perf_counter()
    try:
        chain = {PAPER: paper_chain, CORRECTED: arc_chain, PROJECTION: corrected_chain}[use](g)
    except ConstructionFailed as e:
        # the closure theorem says a dual exists, but the corrected
        # construction's search for a closing configuration came back empty
        # (a known limitation, docs/duality.md): say so, hand out nothing
        res.reason = (f"a dual exists (closure theorem) but the {use} construction found no closing "
                      f"configuration: {e}")
        res.timings["construct_s"] = time.perf_counter() - t1
        return res
    if not chain.closes():  # pragma: no cover
        raise DualVerificationError("the constructed chain does not close")
    res.chain = chain
    res.construction = chain.name
    res.part_json = chain.part_dict(name)
    res.timings["construct_s"] = time.perf_counter() - t1
    t2 = time.perf_counter()
    text = json.dumps(res.part_json)
    try:
        spec = loads_part(text, source=f"<dual of {source or 'input'}>")
    except LimitExceededError as e:
        # honest failure: the construction exists but its file is over the
        # loader's size limits (too many refined links); never hand it out
        res.part_json = None
        res.reason = f"the dual was built but its coordinates exceed the part-file limits: {e}"
        res.timings["verify_s"] = time.perf_counter() - t2
        return res
    if verify_budget_s is not None and deg > 1:
        # algebraic breakpoints: the verification's cost depends on the
        # fields the coordinates live in; run it under a CPU budget
        verdict = _verify_with_budget(spec, g, verify_budget_s)
        res.timings["verify_s"] = time.perf_counter() - t2
        if verdict is None:
            res.part_json = None
            res.reason = (f"the dual was built but its exact verification did not finish within the "
                          f"{verify_budget_s} s CPU budget (algebraic breakpoints of degree {deg}); no dual is "
                          "handed out")
            return res
        gd = g if verdict else None
    else:
        gd = grasp_function(spec)
        res.timings["verify_s"] = time.perf_counter() - t2
    res.part_spec, res.gamma_dual = spec, gd
    res.verified = gd is not None and gd == g
    res.sizes = coordinate_sizes(spec)
    if not res.verified:  # pragma: no cover - a bug: never hand it out
        raise DualVerificationError("the dual's grasp function differs from the input")
    return res


def _verify_with_budget(spec, g, budget_s):
    """True/False: the zero-friction grasp function of ``spec`` equals g;
    None when it did not finish within ``budget_s`` CPU seconds.  Computed
    in a forked child under RLIMIT_CPU (where fork is unavailable: in
    process, no limit)."""
    import os
    import signal
    try:
        import resource
        fork = os.fork
    except (ImportError, AttributeError):  # pragma: no cover - not POSIX
        return grasp_function(spec) == g
    r, w = os.pipe()
    pid = fork()
    if pid == 0:  # the child: one byte, then exit without cleanup
        try:
            os.close(r)
            lim = max(1, int(budget_s))
            resource.setrlimit(resource.RLIMIT_CPU, (lim, lim + 1))
            ok = grasp_function(spec) == g
            os.write(w, b"1" if ok else b"0")
        except BaseException:
            os.write(w, b"E")
        finally:
            os._exit(0)
    os.close(w)
    try:
        data = b""
        while True:
            chunk = os.read(r, 16)
            if not chunk:
                break
            data += chunk
    finally:
        os.close(r)
        try:
            os.kill(pid, signal.SIGKILL) if not data else None
        except ProcessLookupError:
            pass
        os.waitpid(pid, 0)
    if data == b"1":
        return True
    if data == b"0":
        return False
    if data == b"E":  # an error in the child: redo it here to raise it properly
        return grasp_function(spec) == g
    return None  # killed by the CPU limit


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
