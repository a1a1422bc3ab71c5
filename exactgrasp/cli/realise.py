"""``exactgrasp realise``: the converse of Theorem 2 for polygons -- a
polygon P and a rational mu > 0 with Gamma_d(P, mu) equal to a given
step-ramp function, or the first necessary condition it violates
(docs/realise.md)."""
from __future__ import annotations

from . import output, progress
from .options import UsageError, check_plot_target, check_writable, parse_mu_option
from .output import atomic_write, json_text


def realise_report(res, source) -> dict:
    """The JSON object of ``realise --json``."""
    out = {"input": source, "feasible": res.feasible, "model": "deterministic", "reading": "path",
           "decided": res.feasible is not None, "decided_by": res.decided_by}
    if res.feasible and res.polygon is None:
        out.update({"verified": False, "witness": None, "reason": res.reason})
        if res.mu is not None:
            out["mu"] = str(res.mu)
    elif res.feasible:
        out.update({"mu": str(res.mu), "verified": res.verified, "literal_reading_too": res.literal_too,
                    "vertices": len(res.polygon),
                    "polygon": [[str(x), str(y)] for x, y in res.polygon],
                    "max_bits": max(max(abs(v.numerator).bit_length(), v.denominator.bit_length())
                                    for p in res.polygon for v in p)})
    else:
        out["reason"] = res.reason
        out["condition"] = res.condition.value if res.condition is not None else None
        out["pieces_named"] = list(res.pieces)
        if res.mu is not None:
            out["mu"] = str(res.mu)
    out["pieces"] = res.gamma.to_json()["pieces"]
    out["tries"] = res.tries
    out["timings_s"] = {k: round(v, 4) for k, v in res.timings.items()}
    return out


def _cmd_realise(args, out):
    from ..duality import load_pieces
    from ..duality.realise import realise

    fmt = check_plot_target(args.plot) if args.plot else None
    if args.output:
        check_writable(args.output)
    mu = parse_mu_option(args.mu)
    if mu is not None and mu == 0:
        raise UsageError("--mu 0: realise asks for mu > 0 (at mu = 0 use 'exactgrasp dual --from-grasp')")
    g = load_pieces(args.pieces)
    res = realise(g, mu, source=args.pieces, progress=progress.stage)
    png = None
    if args.plot and res.polygon is not None:
        from ..parts.hull import convex_hull
        from ..parts.loader import loads_part
        from ..mechanics import frictional_orientations, grasp_function
        from ..plotting import plot_friction_map
        hull = convex_hull(loads_part(res.part_json(name="realised"), source="<witness>"))
        png = output.render(plot_friction_map, hull, grasp_function(hull), frictional_orientations(hull, res.mu),
                             {"\u0393_d": res.gamma}, format=fmt,
                             title=f"realised: the witness's \u0393_d at \u03bc = {res.mu} is the input")
    if res.polygon is not None and args.output:
        atomic_write(args.output, res.part_json(name="realised"))
    if png is not None:
        atomic_write(args.plot, png)
    if args.json:
        out.write(json_text(realise_report(res, args.pieces)))
        return 0
    lines = [f"input: {args.pieces}: {len(res.gamma.pieces)} pieces ({len(res.gamma.steps())} steps, "
             f"{len(res.gamma.ramps())} ramps)"]
    if res.feasible and res.polygon is None:
        lines.append("realisable, no witness built: " + res.reason)
    elif res.feasible:
        lines.append(f"realised: a centrally symmetric polygon with {len(res.polygon)} rational vertices at "
                     f"mu = {res.mu}; verified: its Gamma_d (reading path) equals the input exactly"
                     + ("; so does the literal reading's" if res.literal_too else ""))
        if args.output:
            lines.append(f"polygon written to {args.output}")
    elif res.feasible is False:
        lines.append("no polygon at " + (f"mu = {res.mu}" if res.mu is not None else "any mu > 0") + ": " + res.reason)
    else:
        lines.append("undecided: " + res.reason)
    out.write("\n".join(lines) + "\n")
    return 0


def register(sub):
    r = sub.add_parser("realise", help="a polygon whose Gamma_d is a given step-ramp function (converse of Theorem 2)",
                       description="Find a polygon P and a rational mu > 0 with Gamma_d(P, mu) (deterministic "
                                   "friction, reading path) equal to the given step-ramp function exactly, verified "
                                   "by computing Gamma_d from the written part file; or say which necessary "
                                   "condition fails (\"feasible\": false), docs/realise.md.")
    r.add_argument("pieces", metavar="PIECES.json", help="a step-ramp function as 'exactgrasp grasp --json' writes it")
    r.add_argument("--mu", metavar="MU", help="the friction coefficient to realise it at (default: chosen)")
    r.add_argument("-o", "--output", metavar="P.json", help="write the witness polygon here")
    r.add_argument("--plot", metavar="FILE", help="draw the witness polygon with its Gamma_d (the input)")
    r.add_argument("--json", action="store_true", help="print a JSON report")
    r.set_defaults(func=_cmd_realise)
