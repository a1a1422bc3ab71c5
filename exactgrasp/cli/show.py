"""``exactgrasp show``: the exact hull, contact events and diameter function of a part."""
from __future__ import annotations

from . import output
from ..parts.expr import format_polynomial
from .options import check_plot_target
from .analysis import analyse, part_name
from .output import atomic_write, exact_text, json_text, table


def _ratio_expr(num, den) -> str:
    n, d = format_polynomial(num), format_polynomial(den)
    if d == "1":
        return n
    return f"({n})/({d})"


def show_report(name, hull, gamma, events) -> dict:
    """The JSON object of ``exactgrasp show --json``.

    Fields: "part"; "vertices" (counter-clockwise, each with exact "x", "y"
    strings and "x_float", "y_float"); "arcs" (counter-clockwise pieces of
    rational curves: "x", "y" as part-file expressions in t, exact
    "t_from"/"t_to" and their float end points "from"/"to"); "contact_events"
    (increasing theta: "kind" upper-lower such as "vertex-arc", then
    "start_deg", "end_deg", "start", "end" as for pieces); "stable_deg" and
    "stable" (the fixed points of the zero-friction steps, the local minima
    of d); "period_deg".
    """
    from ..numbers.orientation import display_end_degrees

    vertices, arcs, circles = [], [], []
    for item in hull.boundary():
        if item[0] == "vertex":
            x, y = item[1]
            vertices.append({"x": exact_text(x), "y": exact_text(y), "x_float": _float_or_none(x), "y_float": _float_or_none(y)})
        elif item[0] == "circle":
            c = item[1]
            circles.append({"center": [exact_text(v) for v in c.center], "from": [exact_text(v) for v in c.frm],
                            "to": [exact_text(v) for v in c.to], "radius_squared": exact_text(c.r2),
                            "from_float": [_float_or_none(v) for v in c.frm],
                            "to_float": [_float_or_none(v) for v in c.to]})
        else:
            _, geom, t_from, t_to = item
            a = geom.arc
            arcs.append({
                "x": _ratio_expr(a.X, a.W), "y": _ratio_expr(a.Y, a.W),
                "t_from": exact_text(t_from), "t_to": exact_text(t_to),
                "from": list(a.point_float(float(t_from))), "to": list(a.point_float(float(t_to))),
            })
    evs = []
    for e in events:
        s = e.start.degrees()
        evs.append({"kind": e.kind, "start_deg": s, "end_deg": display_end_degrees(e.start, e.end),
                    "start": str(e.start), "end": str(e.end)})
    fixed = sorted({p.fixed for p in gamma.pieces if p.kind == "step"}, key=lambda o: o.degrees())
    return {
        "part": name,
        "vertices": vertices,
        "arcs": arcs,
        "circles": circles,
        "contact_events": evs,
        "stable_deg": [f.degrees() for f in fixed],
        "stable": [str(f) for f in fixed],
        "period_deg": gamma.period_degrees(),
    }


def show_text(report) -> str:
    lines = [f"part: {report['part']}"]
    v = report["vertices"]
    na = len(report["arcs"])
    nc = len(report.get("circles", ()))
    lines.append(f"hull: {len(v)} vertices, {na} arc piece{'s' if na != 1 else ''}"
                 + (f", {nc} circular arc{'s' if nc != 1 else ''}" if nc else "") + " (counter-clockwise)")
    if v:
        lines.append("")
        lines.append(table([[str(i), _g(p['x_float']), _g(p['y_float']), p["x"], p["y"]]
                             for i, p in enumerate(v, 1)],
                            ["vertex", "x", "y", "x (exact)", "y (exact)"], [">", ">", ">", "<", "<"],
                            exact_columns=(3, 4)))
    if report["arcs"]:
        lines.append("")
        rows = []
        for i, a in enumerate(report["arcs"], 1):
            rows.append([str(i), f"({a['from'][0]:.4g}, {a['from'][1]:.4g})", f"({a['to'][0]:.4g}, {a['to'][1]:.4g})",
                         f"[{a['t_from']}, {a['t_to']}]", f"x = {a['x']},  y = {a['y']}"])
        lines.append(table(rows, ["arc", "from", "to", "t range", "curve"], [">", "<", "<", "<", "<"],
                            exact_columns=(3,)))
    if report.get("circles"):
        lines.append("")
        rows = [[str(i), f"({_g(c['from_float'][0])}, {_g(c['from_float'][1])})",
                 f"({_g(c['to_float'][0])}, {_g(c['to_float'][1])})",
                 f"({c['center'][0]}, {c['center'][1]})", c["radius_squared"]]
                for i, c in enumerate(report["circles"], 1)]
        lines.append(table(rows, ["circle arc", "from", "to", "centre (exact)", "radius^2 (exact)"],
                            [">", "<", "<", "<", "<"], exact_columns=(3, 4)))
    ev = report["contact_events"]
    lines.append("")
    lines.append(f"contact events: {len(ev)} (upper jaw feature - lower jaw feature)")
    lines.append(table([[str(i), e["kind"], f"{e['start_deg']:.4f}", f"{e['end_deg']:.4f}", e["start"]]
                         for i, e in enumerate(ev, 1)],
                        ["#", "kind", "start deg", "end deg", "start (exact)"], [">", "<", ">", ">", "<"],
                        exact_columns=(4,)))
    lines.append("")
    st = ", ".join(f"{d:.4f}" for d in report["stable_deg"]) or "none (d is constant)"
    lines.append(f"stable orientations (local minima of d): {st} deg")
    return "\n".join(lines)


def _cmd_show(args, out):
    from ..mechanics import contact_events

    fmt = check_plot_target(args.plot) if args.plot else None
    spec, hull, gamma = analyse(args.part)
    events = contact_events(hull)
    name = part_name(spec, hull)
    report = show_report(name, hull, gamma, events)
    text = json_text(report) if args.json else show_text(report) + "\n"
    if args.plot:
        from ..plotting import plot_part

        data = output.render(plot_part, hull, format=fmt, gamma=gamma, events=events)
        atomic_write(args.plot, data)
        if not args.json:
            text += f"\n{output.written_line('plot', args.plot)}\n"
    out.write(text)
    return 0


def register(sub):
    s = sub.add_parser("show", help="hull summary and diameter function d(theta) of a part",
                       description="Summarise a part's exact convex hull (vertices, arcs, contact events) and "
                                   "optionally plot it with its diameter function.")
    s.add_argument("part", metavar="PART", help="part file (JSON) or built-in part name")
    s.add_argument("--plot", metavar="FILE", help="write the part and d(theta) plot")
    s.add_argument("--json", action="store_true", help="print the summary as JSON")
    s.set_defaults(func=_cmd_show)


def _float_or_none(v):
    """The correctly rounded float of an exact coordinate; None beyond the
    float range (the exact string is always there)."""
    try:
        return float(v)
    except OverflowError:
        return None


def _g(v):
    return "(huge)" if v is None else f"{v:.6g}"
