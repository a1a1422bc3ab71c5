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
    if not result.feasible and model != "zero" and gamma.steps() and result.reason.startswith("the map is a single"):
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
           "lower_bound": result.lower_bound}
    if not result.feasible:
        out["reason"] = result.reason
        out["proven"] = result.proven
    return out


def plan_text(name, result, model, reading, mu) -> str:
    lines = [f"part: {name}", model_line(model, reading, mu), f"search: {result.algorithm}"]
    if not result.feasible:
        lines.append(f"no plan: {result.reason}")
        return "\n".join(lines)
    lines.append(f"plan: {result.length} squeeze{'s' if result.length != 1 else ''}, "
                 f"{'optimal: ' + result.optimality if result.optimal else result.optimality}")
    lines.append("verified: every start (up to measure zero) ends at "
                 f"{result.final.degrees():.4f} deg = {result.final} modulo {result.period_deg:g} deg")
    lines.append("")
    lines.append("gripper angles (world frame; the first may be any angle):")
    for i, a in enumerate(result.actions, 1):
        lines.append(f"  {i:>3}  {a.degrees():10.4f} deg   {a}")
    return "\n".join(lines)


def _cmd_plan(args, out):
    model, reading, mu = check_model(args)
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
    progress.stage("plan search")
    if args.via_dual:
        result, m = _via_dual(hull, gamma, model, reading, mu, where, prog)
    else:
        m = build_map(hull, gamma, model, reading, mu, where)
        result = plan(m, progress=prog)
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
        r.algorithm += "; on the dual part at zero friction, verified on Gamma_d of the part"
    return r, gd


def register(sub):
    g = sub.add_parser("plan", help="a shortest sensorless plan (squeeze angles) that orients the part, verified",
                       description="Find a shortest list of gripper angles that orients the part from any unknown "
                                   "start (up to its symmetry), and verify it exactly.")
    g.add_argument("part", metavar="PART", help="part file (JSON) or built-in part name")
    g.add_argument("--model", choices=MODELS, default="zero", help="friction model (default: zero)")
    g.add_argument("--mu", metavar="MU", help=f"friction coefficient, {MU_HELP}")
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
    g.set_defaults(func=_cmd_plan)
