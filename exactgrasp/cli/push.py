"""``exactgrasp plan PART --push-grasp``: plans mixing squeezes and push-grasps
(docs/push-grasp.md).  Called from :mod:`exactgrasp.cli.plan`; kept apart so
that the squeeze planner's command stays as it is."""
from __future__ import annotations

from ..planning.push import decimal_string
from . import output, progress as progress_display
from .analysis import named
from .options import UsageError, check_plot_target
from .output import atomic_write, json_text, model_line


def push_plan_report(name, result, model, reading, mu, pf) -> dict:
    """The JSON of ``plan --push-grasp --json``: the fields of ``plan --json``
    plus ``action_kinds`` and the push function used."""
    out = {"part": name, "model": model, "reading": reading, "mu": None if mu is None else str(mu),
           "push_grasp": True, "pushing_jaw": "upper",
           "feasible": result.feasible, "length": result.length,
           "actions_deg": result.actions_deg, "actions": [str(a) for a in result.actions],
           "action_kinds": result.action_kinds,
           "final_deg": None if result.final is None else result.final.degrees(),
           "final": None if result.final is None else str(result.final),
           "period_deg": result.period_deg, "optimal": result.optimal, "verified": result.verified,
           "algorithm": result.algorithm, "optimality": result.optimality, "lower_bound": result.lower_bound,
           "margin": None if result.margin is None else decimal_string(result.margin),
           "margin_deg": None if result.margin is None else float(result.margin),
           "margin_kind": None if result.margin is None else "certified lower bound",
           "margin_reason": result.margin_reason or None,
           "margin_lower_deg": None if result.margin is None else decimal_string_floor(result.margin_lower_deg),
           "best_margin_upper_deg": result.best_margin_upper_deg,
           "margin_note": result.margin_note or None,
           "centre_of_mass": _com_json(pf.com),
           "push_function": pf.to_json()}
    if not result.feasible:
        out["reason"] = result.reason
        out["proven"] = result.proven
    return out


def decimal_string_floor(q, digits: int = 6) -> str:
    """The exact rational q rounded down to ``digits`` decimals, as a decimal
    string (a lower bound stays a lower bound)."""
    from fractions import Fraction
    scale = 10 ** digits
    return decimal_string(Fraction(q.numerator * scale // q.denominator, scale))


def _com_json(com):
    ex = com.exact
    x, y = com.floats()
    return {"x": x, "y": y, "exact": None if ex is None else [str(ex[0]), str(ex[1])],
            "certified": ex is None}


def _printed(result):
    """The printed degrees: the safe short decimals (exact strings)."""
    if result.typed_degrees:
        return [decimal_string(q) for q in result.typed_degrees]
    return [f"{a.degrees():.4f}" for a in result.actions]


def push_plan_text(name, result, model, reading, mu, pf) -> str:
    x, y = pf.com.floats()
    ex = pf.com.exact
    com = f"({ex[0]}, {ex[1]})" if ex is not None else f"({x:.12g}, {y:.12g}) (certified ball: not algebraic)"
    lines = [f"part: {name}", model_line(model, reading, mu) + " (squeezes)",
             "push-grasp: the upper jaw pushes; the part turns about its centre of mass to a local minimum "
             "of the radius function (Mason's rule), then the lower jaw closes without turning it",
             f"centre of mass: {com}", f"search: {result.algorithm}"]
    if not result.feasible:
        lines.append(f"no plan: {result.reason}")
        return "\n".join(lines)
    n_push = sum(1 for k in result.action_kinds if k == "push-grasp")
    lines.append(f"plan: {result.length} action{'s' if result.length != 1 else ''} ({n_push} push-grasp"
                 f"{'s' if n_push != 1 else ''}), "
                 f"{'optimal: ' + result.optimality if result.optimal else result.optimality}")
    lines.append("verified: every start (up to measure zero) ends at "
                 f"{result.final.degrees():.4f} deg = {result.final} modulo {result.period_deg:g} deg")
    if result.margin is not None:
        lines.append(f"margin: >= {decimal_string(result.margin)} deg (certified lower bound: every execution with each action "
                     f"off by at most this much orients the part)")
        if result.typed_degrees:
            lines.append(f"printed degrees: each within {decimal_string(result.typed_tol)} deg of its exact action, "
                         f"so typed in they keep a margin of >= {decimal_string_floor(result.margin_lower_deg)} deg")
        if result.best_margin_upper_deg is not None:
            lines.append(f"best margin: no {result.length}-action plan has a class margin of "
                         f"{result.best_margin_upper_deg:.6f} deg or more (proven upper bound)")
    else:
        lines.append(f"margin: not certified ({result.margin_reason})")
    lines.append("")
    lines.append("actions (world frame; the first may be at any angle):")
    per = list(result.margin_per_action_deg) + [None] * result.length
    for i, (a, k, deg) in enumerate(zip(result.actions, result.action_kinds, _printed(result)), 1):
        room = "" if per[i - 1] is None else f"   (its windows allow {per[i - 1]:.4f} deg)"
        lines.append(f"  {i:>3}  {k:<10}  {deg:>10} deg   {a}{room}")
    return "\n".join(lines)


def run_push_plan(args, out, spec, hull, m, name, model, reading, mu, progress=None) -> int:
    """Plan with squeezes (on the map ``m``) and push-grasps; print; return 0."""
    from ..mechanics.push import push_function
    from ..planning.push import plan_push_grasp

    for flag, attr in (("--via-dual", "via_dual"), ("--graph", "graph")):
        if getattr(args, attr, None):
            raise UsageError(f"{flag} is not available with --push-grasp")

    where = getattr(spec, "source", None) or args.part
    progress_display.stage("centre of mass and push function")
    pf = named(where, push_function, hull)
    progress_display.stage("mixed plan search")
    result = named(where, lambda: plan_push_grasp(m, pf, progress=progress))
    text = (json_text(push_plan_report(name, result, model, reading, mu, pf)) if args.json
            else push_plan_text(name, result, model, reading, mu, pf) + "\n")
    if getattr(args, "plot", None) and result.feasible:
        from ..plotting.push import plot_push_plan
        fmt = check_plot_target(args.plot)
        atomic_write(args.plot, output.render(plot_push_plan, hull, pf, result, format=fmt,
                                         title=f"{name}: {result.length}-action plan with push-grasps"))
        if not args.json:
            text += output.written_line("plot", args.plot) + "\n"
    out.write(text)
    return 0
