"""``exactgrasp plan``: a shortest sensorless plan, verified exactly (sections 3.2, 3.3).

Gripper angles are world-frame rotations of the jaws; squeezing at phi takes
world orientation psi to phi + Gamma(psi - phi) (docs/planning.md).
"""
from __future__ import annotations

from . import output, progress
from .options import MODELS, MU_HELP, READINGS, UsageError, check_model, check_plot_target, check_writable
from .analysis import analyse, friction_set, named, part_name
from .output import atomic_write, json_text, model_line


def _search_progress(level, nodes):
    """The planner's progress callback: the shared progress display (exactgrasp.cli.progress.Progress)."""
    progress.update(f"level {level}, {nodes} states")


#: --graph formats by file extension (networkx writers; exact labels as text)
GRAPH_FORMATS = {".graphml": "GraphML", ".gexf": "GEXF", ".gml": "GML", ".json": "node-link JSON"}


def _graph_format(path):
    import os

    ext = os.path.splitext(path)[1].lower()
    if ext not in GRAPH_FORMATS:
        raise UsageError(f"{path}: unsupported graph format '{ext or '(no extension)'}' (use one of "
                         + ", ".join(f"{e} ({n})" for e, n in GRAPH_FORMATS.items()) + ")")
    return ext


def _graph_bytes(graph, ext) -> bytes:
    import io
    import json

    import networkx as nx

    if ext == ".json":
        return (json.dumps(nx.node_link_data(graph, edges="edges"), indent=1, default=str) + "\n").encode()
    if ext == ".gml":  # GML keeps "label" for the node id: the state's exact label goes to "state"
        graph = graph.copy()
        for _, d in graph.nodes(data=True):
            if "label" in d:
                d["state"] = d.pop("label")
    buf = io.BytesIO()
    {".graphml": nx.write_graphml, ".gexf": nx.write_gexf, ".gml": nx.write_gml}[ext](graph, buf)
    return buf.getvalue()


def build_map(hull, gamma, model, reading, mu, where):
    """The map planned on: Gamma, Gamma_d or Gamma_n."""
    if model == "zero":
        return gamma
    from ..mechanics import NondeterministicMap, deterministic_map

    F = friction_set(hull, mu, where)
    if model == "deterministic":
        return named(where, deterministic_map, gamma, F, reading)
    return NondeterministicMap(gamma, F, reading)


def explain_infeasible(result, model, gamma):
    """The result, its reason said in the user's terms when friction makes
    the map a single ramp (shared by ``plan`` and ``explore``)."""
    from ..planning.status import NoPlanKind

    if not result.feasible and model != "zero" and gamma.steps() and result.kind == NoPlanKind.DISK:
        result.reason = ("friction too high: every orientation is frictional, so the map has no step (a single "
                         "ramp: the part wedges wherever it starts, like a disk) and no squeeze reduces the "
                         "uncertainty")
    return result


def plan_report(name, result, model, reading, mu) -> dict:
    """The JSON of ``plan --json`` (fields of docs/planning.md)."""
    out = {"part": name, "model": model, "reading": reading, "mu": None if mu is None else str(mu),
           "feasible": result.feasible, "length": result.length,
           "actions_deg": result.actions_deg, "actions": [str(a) for a in result.actions],
           "final_deg": None if result.final is None else result.final.degrees(),
           "final": None if result.final is None else str(result.final),
           "period_deg": result.period_deg, "optimal": result.optimal, "verified": result.verified,
           "algorithm": result.algorithm, "optimality": result.optimality,
           "lower_bound": result.lower_bound, "status": result.status.value}
    out.update(margin_fields(result))
    if getattr(result, "knife_edge_length", None) is not None:
        out["knife_edge_length"] = result.knife_edge_length
    if not result.feasible:
        out["reason"] = result.reason
        out["proven"] = result.proven
        out["no_plan_kind"] = result.kind.value
        if getattr(result, "proven_up_to", None) is not None:
            out["proven_up_to_length"] = result.proven_up_to
    return out


def margin_fields(result) -> dict:
    """The margin part of ``plan --json`` (docs/planning.md, "Margins")."""
    if not result.feasible or result.margin is None:
        return {"margin": None, "margin_deg": None, "margin_kind": None, "margin_lower_deg": None,
                "safe_windows_deg": None, "margin_note": None, "best_margin_upper_deg": None}
    from ..planning.margin import action_windows
    c = result.margin
    wins = []
    for a, (dn, up) in zip(result.actions, action_windows(c, result.actions)):
        d = a.degrees()
        wins.append([None if dn is None else d - dn, None if up is None else d + up])
    low = result.margin_lower_deg
    return {"margin": c.exact_string(), "margin_deg": result.margin_deg, "margin_kind": result.margin_kind.value,
            "margin_lower_deg": _dec(low), "safe_windows_deg": wins,
            "margin_note": result.margin_note or None, "best_margin_upper_deg": result.best_margin_upper_deg}


def _dec(q) -> str:
    """A Fraction lower bound as a decimal string that is not above it."""
    from fractions import Fraction
    q = Fraction(q)
    if q.denominator == 1:
        return str(q.numerator)
    s = f"{int(q * 10 ** 6) / 10 ** 6:.6f}".rstrip("0").rstrip(".")
    while Fraction(s) > q:       # pragma: no cover - the truncation is never above q
        s = str(Fraction(s) - Fraction(1, 10 ** 6))
    return s


def plan_text(name, result, model, reading, mu) -> str:
    lines = [f"part: {name}", model_line(model, reading, mu), f"search: {result.algorithm}"]
    if not result.feasible:
        lines.append(f"no plan: {result.reason}")
        return "\n".join(lines)
    lines.append(f"plan: {result.length} squeeze{'s' if result.length != 1 else ''}, "
                 f"{'optimal: ' + result.optimality if result.optimal else result.optimality}")
    if result.final is not None:
        lines.append("verified: every start (up to measure zero) ends at "
                     f"{result.final.degrees():.4f} deg = {result.final} modulo {result.period_deg:g} deg")
    else:
        lines.append("verified")
    mf = margin_fields(result)
    if mf["margin"] is not None:
        kind = mf["margin_kind"]
        what = {"exact": "exact (a perturbation just beyond it fails)",
                "lower bound": "a certified lower bound", "unbounded": "one squeeze orients from any start",
                "zero": "zero: a knife-edge plan"}[kind]
        lines.append(f"margin: {result.margin_deg:.4f} deg = {mf['margin']}, {what}; every squeeze may be off by "
                     f"up to {mf['margin_lower_deg']} deg (certified, also for the printed degrees)")
        if result.margin_note:
            lines.append(f"margin search: {result.margin_note}")
    lines.append("")
    lines.append("gripper angles (world frame; turning all of them by one angle turns the result), each with its safe window "
                 "(the others as printed):")
    wins = mf["safe_windows_deg"] or [[None, None]] * len(result.actions)
    for i, (a, t, w) in enumerate(zip(result.actions, result.actions_deg, wins), 1):
        win = "any" if w[0] is None and w[1] is None else \
            f"[{'-inf' if w[0] is None else f'{w[0]:.3f}'}, {'inf' if w[1] is None else f'{w[1]:.3f}'}]"
        lines.append(f"  {i:>3}  {_deg_text(t):>10} deg   {str(a):<28} safe: {win}")
    return "\n".join(lines)


def _deg_text(t) -> str:
    s = repr(float(t))
    return s[:-2] if s.endswith(".0") else s


def _margin_arg(text):
    """--margin DEG: an exact non-negative rational number of degrees (a
    decimal or p/q, parsed by Fraction on a whitelisted text, never evaluated)."""
    import re
    from fractions import Fraction
    if text is None:
        return None
    t = text.strip()
    if not re.fullmatch(r"\d+(\.\d+)?(/\d+)?", t):
        raise UsageError(f"--margin {text!r}: give a non-negative number of degrees such as 2.5 or 5/2")
    q = Fraction(t)
    if q <= 0:
        raise UsageError(f"--margin {text!r}: the margin must be positive")
    return q


def _mu_range_arg(args):
    """``--mu LO..HI`` (a friction range, docs/planning.md "Uncertain friction"): the MuRange, checked
    before any work, or None for a single mu."""
    text = getattr(args, "mu", None)
    if text is None or ".." not in text:
        return None
    from ..mechanics.friction_range import MuRange, MuRangeError
    try:
        rng = MuRange.parse(text)
    except MuRangeError as e:
        raise UsageError(f"--mu {text}: {str(e).split(': ', 1)[-1]}") from None
    if args.model != "deterministic":
        raise UsageError(f"--mu {text}: a friction range needs --model deterministic (reading path or literal)")
    for opt, given in (("--via-dual", args.via_dual), ("--push-grasp", getattr(args, "push_grasp", False)),
                       ("--frontier", args.frontier), ("--margin", getattr(args, "margin", None) is not None),
                       ("--plot", args.plot)):
        if given:
            raise UsageError(f"--mu {text}: {opt} is not available with a friction range (give one mu)")
    return rng


def _cmd_plan(args, out):
    rng = _mu_range_arg(args)
    if rng is not None:
        return _cmd_plan_range(args, out, rng)
    model, reading, mu = check_model(args)
    target = _margin_arg(getattr(args, "margin", None))
    if args.max_length is not None and args.max_length < 1:
        raise UsageError(f"--max-length {args.max_length}: give a positive number of squeezes")
    if args.frontier and target is not None:
        raise UsageError("--frontier and --margin: give one of them")
    fmt = check_plot_target(args.plot) if args.plot else None
    gfmt = None
    if args.graph:
        gfmt = _graph_format(args.graph)
        check_writable(args.graph)
    spec, hull, gamma = analyse(args.part)
    name = part_name(spec, hull)
    where = getattr(spec, "source", None) or args.part
    from ..planning import plan

    prog = _search_progress
    if getattr(args, "push_grasp", False):  # push-grasps mixed with squeezes (cli/push.py, docs/push-grasp.md)
        from .push import run_push_plan
        return run_push_plan(args, out, spec, hull, build_map(hull, gamma, model, reading, mu, where), name, model,
                             reading, mu, progress=prog)
    if args.via_dual:
        progress.stage("plan search")
        result, m = _via_dual(hull, gamma, model, reading, mu, where, prog)
    else:
        m = build_map(hull, gamma, model, reading, mu, where)
        progress.stage("plan search")
        result = plan(m, progress=prog)
        if not result.feasible and model == "nondeterministic" and reading == "wedge":
            from ..planning.wedge import prove_no_plan
            result = prove_no_plan(result, hull, mu)
    if args.frontier:
        return _frontier(args, out, name, hull, m, result, model, reading, mu, fmt, prog)
    if target is not None and result.feasible:
        result = _with_target(m, result, target, args.max_length)
    result = explain_infeasible(result, model, gamma)
    text = (json_text(plan_report(name, result, model, reading, mu)) if args.json
            else plan_text(name, result, model, reading, mu) + "\n")
    files = []
    if args.plot and result.feasible:
        from ..plotting.planning import plot_plan

        title = f"{name}: {result.length}-squeeze plan, {model} friction" + ("" if model == "zero" else
                                                                            f", \u03bc = {mu}, reading {reading}")
        files.append((args.plot, output.render(plot_plan, hull, result, format=fmt, title=title), "plot"))
    if args.graph:
        files.append((args.graph, _graph_bytes(result.graph, gfmt), "plan-search graph"))
    for path, data, what in files:
        atomic_write(path, data)
        if not args.json:
            text += output.written_line(what, path) + "\n"
    if args.plot and not result.feasible and not args.json:
        text += "no plot: there is no plan to draw\n"
    out.write(text)
    return 0


def _cmd_plan_range(args, out, rng):
    """``plan PART --model deterministic --mu LO..HI``: one plan for every mu of the range."""
    import argparse
    from ..planning.mu_range import final_range, range_map
    model, reading, _ = check_model(argparse.Namespace(**{**vars(args), "mu": str(rng.lo)}))
    gfmt = None
    if args.graph:
        gfmt = _graph_format(args.graph)
        check_writable(args.graph)
    spec, hull, gamma = analyse(args.part)
    name = part_name(spec, hull)
    where = getattr(spec, "source", None) or args.part
    from ..mechanics.friction_range import FrictionRangeMap
    from ..planning import plan
    F_lo = friction_set(hull, rng.lo, where)
    F_hi = F_lo if rng.hi == rng.lo else friction_set(hull, rng.hi, where)
    m = FrictionRangeMap(gamma, F_lo, F_hi, rng, reading)
    progress.stage("plan search (friction range)")
    result = plan(m, progress=_search_progress)
    fr = final_range(result)
    rep = plan_report(name, result, model, reading, None)
    rep["mu_range"] = rng.strings()
    rep["final_range"] = None if fr is None else [str(fr[0]), str(fr[1])]
    rep["final_range_deg"] = None if fr is None else [fr[0].degrees(), fr[1].degrees()]
    rep["final_depends_on_mu"] = None if fr is None else not fr[0] == fr[1]
    if args.json:
        text = json_text(rep)
    else:
        text = _range_text(name, result, reading, rng, fr) + "\n"
    if args.graph:
        atomic_write(args.graph, _graph_bytes(result.graph, gfmt))
        if not args.json:
            text += output.written_line("plan-search graph", args.graph) + "\n"
    out.write(text)
    return 0


def _range_text(name, result, reading, rng, fr) -> str:
    lines = [f"part: {name}", f"model: deterministic friction, reading {reading}, every mu in [{rng.lo}, {rng.hi}]",
             f"search: {result.algorithm}"]
    if not result.feasible:
        lines.append(f"no plan: {result.reason}")
        return "\n".join(lines)
    body = plan_text(name, result, "deterministic", reading, rng.lo).split("\n")
    lines.append(body[3])
    if fr[0] == fr[1]:
        lines.append(f"verified for every mu in the range: every start ends at {fr[0].degrees():.4f} deg = {fr[0]} "
                     f"modulo {result.period_deg:g} deg, whatever mu")
    else:
        lines.append(f"verified for every mu in the range: for each mu every start ends at one orientation modulo "
                     f"{result.period_deg:g} deg; it moves with mu within [{fr[0].degrees():.4f}, "
                     f"{fr[1].degrees():.4f}] deg")
    lines += body[5:]
    return "\n".join(lines)


def _with_target(m, result, target, max_length):
    """The shortest plan with a certified margin >= target (plan --margin)."""
    from ..planning.planner import PlanResult
    from ..planning.robust import plan_with_margin
    from ..planning.verify import verify_plan
    if result.margin is not None and result.margin.ok and result.margin_lower_deg >= target:
        result.margin_note = (result.margin_note + "; " if result.margin_note else "") + \
            f"the shortest plan already has a margin of at least {target} deg"
        return result
    amap = result.map
    if not amap.monotone:
        raise UsageError("--margin needs a monotone map (zero friction, the path reading, or wedge/interval with "
                         "monotone extremes); the literal reading is not monotone here")
    L = max_length or result.length + 10
    row, proven, why = plan_with_margin(amap, target, result.length, L)
    if row is None:
        r = PlanResult(False, reason=why, proven=proven == "any", algorithm=result.algorithm + "; margin search",
                       period=result.period, period_deg=result.period_deg, map=amap)
        r.proven_up_to = L if proven == "bounded" else None
        return r
    ver = verify_plan(amap, row.actions)
    if not ver.ok:  # pragma: no cover - never print an unverified plan
        raise UsageError("internal error: the margin plan does not verify")
    return PlanResult(True, actions=list(row.actions), final=ver.final, optimal=False, verified=True,
                      algorithm=result.algorithm + "; margin search over lengths",
                      optimality=(f"the shortest found with a certified margin >= {target} deg (the shortest plan "
                                  f"of all has {result.length} squeezes)"),
                      states=ver.states, period=result.period, period_deg=result.period_deg, map=amap,
                      margin=row.certificate, typed_degrees=tuple(row.degrees), typed_lower_deg=row.typed_lower_deg,
                      best_margin_upper_deg=row.upper_deg, lower_bound=result.lower_bound,
                      margin_note=f"target margin {target} deg")


def frontier_report(name, rows, model, reading, mu, shortest) -> dict:
    out = {"part": name, "model": model, "reading": reading, "mu": None if mu is None else str(mu),
           "shortest": shortest, "frontier": []}
    for r in rows:
        c = r.certificate
        kind = ("zero" if not c.ok else "unbounded" if c.slack is None else "exact" if c.exact else "lower bound")
        out["frontier"].append({"length": r.length, "margin": c.exact_string(), "margin_deg": r.margin_deg,
                                "margin_kind": kind,
                                "margin_lower_deg": _dec(min(c.lower_deg, r.typed_lower_deg) if c.ok else 0),
                                "upper_deg": r.upper_deg, "actions_deg": [float(q) for q in r.degrees],
                                "actions": [str(a) for a in r.actions]})
    return out


def _frontier(args, out, name, hull, m, result, model, reading, mu, fmt, prog):
    from ..planning.robust import frontier
    if not result.feasible:
        out.write(json_text(frontier_report(name, [], model, reading, mu, None)) if args.json
                  else f"part: {name}\nno plan: {result.reason}\n")
        return 0
    amap = result.map
    if not amap.monotone:
        raise UsageError("--frontier needs a monotone map (zero friction, the path reading, or wedge/interval with "
                         "monotone extremes)")
    L = args.max_length or result.length + 6
    if L < result.length:
        raise UsageError(f"--max-length {L}: the shortest plan has {result.length} squeezes")
    progress.stage("margin frontier")
    rows = frontier(amap, result.length, L, progress=prog)
    rep = frontier_report(name, rows, model, reading, mu, result.length)
    if args.json:
        text = json_text(rep)
    else:
        lines = [f"part: {name}", model_line(model, reading, mu),
                 "length-margin trade-off (best margin found per length; 'below' = proven bound on every plan of "
                 "that length):", f"  {'length':>6}  {'margin deg':>12}  {'kind':<12} {'below':>10}  actions (deg)"]
        for e in rep["frontier"]:
            up = "" if e["upper_deg"] is None else f"{e['upper_deg']:.4f}"
            lines.append(f"  {e['length']:>6}  {e['margin_deg']:>12.4f}  {e['margin_kind']:<12} {up:>10}  "
                         + ", ".join(_deg_text(t) for t in e["actions_deg"]))
        text = "\n".join(lines) + "\n"
    if args.plot:
        from ..plotting.planning import plot_frontier
        atomic_write(args.plot, output.render(plot_frontier, rep, format=fmt,
                                              title=f"{name}: margin against plan length"))
        if not args.json:
            text += output.written_line("plot", args.plot) + "\n"
    out.write(text)
    return 0


def _via_dual(hull, gamma, model, reading, mu, where, prog):
    if model != "deterministic":
        raise UsageError("--via-dual applies to --model deterministic (the dual part has the same map at zero friction)")
    from ..mechanics import deterministic_map
    from ..planning import plan
    from .. import convex_hull, grasp_function

    from ..duality import dual_part

    dual = dual_part(hull, mu, reading)
    g_dual = grasp_function(convex_hull(dual))
    r = plan(g_dual, progress=prog)
    gd = deterministic_map(gamma, friction_set(hull, mu, where), reading)
    if r.feasible:
        # the dual part's plan must orient the original part under friction too
        from ..planning import verify_plan
        v = verify_plan(gd, r.actions)
        r.verified = v.ok
        if v.ok:
            r.final = v.final
            # the margin is certified on the map the part is squeezed with, Gamma_d
            from ..planning.margin import certify_margin, certify_typed
            r.margin = certify_margin(gd, r.actions)
            if r.typed_degrees:
                t = certify_typed(gd, r.typed_degrees)
                r.typed_lower_deg = t.lower_deg if t.ok else 0
        else:
            r.margin = None
        r.algorithm += "; on the dual part at zero friction, verified on Gamma_d of the part"
    return r, gd


def register(sub):
    g = sub.add_parser("plan", help="a shortest sensorless plan (squeeze angles) that orients the part, verified",
                       description="Find a shortest list of gripper angles that orients the part from any unknown "
                                   "start (up to its symmetry), and verify it exactly.")
    g.add_argument("part", metavar="PART", help="part file (JSON) or built-in part name")
    g.add_argument("--model", choices=MODELS, default="zero", help="friction model (default: zero)")
    g.add_argument("--mu", metavar="MU", help=f"friction coefficient, {MU_HELP}; or a range LO..HI (deterministic "
                                              "model): one plan for every mu in [LO, HI]")
    g.add_argument("--reading", choices=sorted({r for rs in READINGS.values() for r in rs}),
                   help="deterministic: path (default) or literal; nondeterministic: wedge (default) or interval")
    g.add_argument("--via-dual", action="store_true",
                   help="plan on the dual part under zero friction (deterministic model; needs exactgrasp.duality)")
    g.add_argument("--push-grasp", action="store_true",
                   help="mix push-grasps with squeezes: orient modulo the part's rotational symmetry (360 deg "
                        "when it has none); docs/push-grasp.md")
    g.add_argument("--json", action="store_true", help="print JSON instead of text")
    g.add_argument("--plot", metavar="FILE", help="write the plan's traces and shrinking states (e.g. plan.png)")
    g.add_argument("--graph", metavar="FILE", help="write the plan-search graph (exact labels), format by extension: "
                                                   + ", ".join(f"{e} ({n})" for e, n in GRAPH_FORMATS.items()))
    g.add_argument("--margin", metavar="DEG",
                   help="the shortest plan whose certified margin (every squeeze off by up to DEG degrees) is at "
                        "least DEG, or feasible: false with the reason")
    g.add_argument("--frontier", action="store_true",
                   help="the length-margin trade-off: the best margin for each length (table, JSON, --plot)")
    g.add_argument("--max-length", type=int, metavar="L",
                   help="longest plan searched by --margin and --frontier (default: shortest + 10 / + 6)")
    g.set_defaults(func=_cmd_plan)
