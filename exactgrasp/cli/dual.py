"""``exactgrasp dual``: the friction/curvature dual of a part or of a
step-ramp function (paper, Theorem 2, section 3.1; docs/duality.md)."""
from __future__ import annotations

import os

from . import analysis, output, progress
from .options import UsageError, check_plot_target, check_writable
from .analysis import load, named
from .output import atomic_write, json_text


def dual_report(res, source, mu=None, reading=None) -> dict:
    """The JSON object of ``dual --json``."""
    out = {"input": source, "feasible": res.feasible, "closes": res.closes,
           "paper_defined": res.paper_defined, "construction": res.construction,
           "verified": res.verified}
    if mu is not None:
        out["model"] = "deterministic"
        out["reading"] = reading
        out["mu"] = str(mu)
    if not res.feasible:
        out["reason"] = res.reason
    if not res.paper_defined:
        out["paper_reason"] = res.paper_reason
    out["pieces"] = res.gamma.to_json()["pieces"]
    out["period_deg"] = res.gamma.period_degrees()
    if res.gamma_dual is not None:
        out["dual_pieces"] = res.gamma_dual.to_json()["pieces"]
        out["pieces_equal"] = res.gamma_dual == res.gamma
    out["sizes"] = res.sizes
    out["timings_s"] = {k: round(v, 4) for k, v in res.timings.items()}
    return out


def _text(res, source, out_path):
    lines = [f"input: {source}", f"pieces: {len(res.gamma.pieces)} "
             f"({len(res.gamma.steps())} steps, {len(res.gamma.ramps())} ramps)"]
    lines.append("paper's chain: " + ("closes" if res.closes else
                                      ("does not close" if res.paper_defined else "not defined: " + res.paper_reason)))
    if not res.feasible:
        lines.append("no zero-friction part has this grasp function: " + res.reason)
        return "\n".join(lines) + "\n"
    lines.append(f"construction: {res.construction}; verified: {res.verified} "
                 f"(the dual's zero-friction grasp function equals the input exactly)")
    s = res.sizes
    lines.append(f"dual: {s['points']} points, {s['arcs']} arcs; coordinates: max degree {s['max_degree']}, "
                 f"max {s['max_bits']} bits")
    if out_path:
        lines.append(output.written_line("dual part", out_path))
    return "\n".join(lines) + "\n"


def _cmd_dual(args, out):
    from ..duality import dual, gamma_d_of, load_pieces
    from ..duality.dual import DEFAULT_BUDGET_S

    if args.part is None and args.from_grasp is None:
        raise UsageError("dual needs a PART (with --mu) or --from-grasp PIECES.json")
    if args.part is not None and args.from_grasp is not None:
        raise UsageError("give a PART (with --mu) or --from-grasp PIECES.json, not both")
    fmt = check_plot_target(args.plot) if args.plot else None
    if args.output:
        check_writable(args.output)
    hull = None
    mu = reading = None
    if args.part is not None:
        if args.mu is None:
            raise UsageError("dual PART needs --mu MU (the friction coefficient of Gamma_d)")
        from ..mechanics.friction import parse_mu
        from ..parts.hull import convex_hull
        try:
            mu = parse_mu(args.mu)
        except (ValueError, TypeError) as e:
            raise UsageError(f"--mu {args.mu}: {e}") from None
        reading = args.reading or "path"
        progress.stage(f"reading {args.part}")
        spec = load(args.part)
        where = getattr(spec, "source", None) or args.part
        progress.stage("convex hull")
        hull = named(where, convex_hull, spec)
        progress.stage(f"Gamma_d at mu = {mu} (reading {reading})")
        g = named(where, gamma_d_of, hull, mu, reading)
        if len(g.pieces) == 1:
            from ..errors import UnsupportedError
            raise UnsupportedError(f"{where}: Gamma_d at mu = {mu} is the identity (F is the whole circle: the part "
                                   "behaves like a disk), so there is no step to build a dual from")
        source = str(where)
        name = f"{spec.name}-dual"
        shown = spec.name
    else:
        if args.mu is not None or args.reading is not None:
            raise UsageError("--mu and --reading apply to a PART, not to --from-grasp")
        progress.stage(f"reading {args.from_grasp}")
        g = load_pieces(args.from_grasp)
        source = args.from_grasp
        name = "dual"
        shown = os.path.basename(str(source))
    if args.budget is not None and not args.budget > 0:
        raise UsageError(f"--budget {args.budget:g}: the CPU budget must be a positive number of seconds")
    progress.stage(f"the dual of {len(g.pieces)} pieces: construction and exact verification")
    res = dual(g, name=name, source=source, construction=args.construction,
               verify_budget_s=args.budget if args.budget is not None else DEFAULT_BUDGET_S)
    if res.feasible and res.part_json is None:
        from ..errors import UnsupportedError
        raise UnsupportedError(f"{source}: no dual produced: {res.reason}")
    data = None
    if args.plot and res.feasible:
        from ..plotting.duality import plot_dual
        data = output.render(plot_dual, res, format=fmt, part_hull=hull,
                             title=f"{shown}: dual" + (f" of \u0393_d at \u03bc = {mu}" if mu is not None else ""))
    if res.feasible and args.output:
        atomic_write(args.output, res.to_part_file_json())
    if data is not None:
        atomic_write(args.plot, data)
    if args.json:
        out.write(json_text(dual_report(res, source, mu, reading)))
    else:
        out.write(_text(res, source, args.output if res.feasible else None)
                  + (output.written_line("plot", args.plot) + "\n" if data is not None else ""))
    return 0


def symmetral_report(source, spec_b, hull_b, gamma_a, gamma_b, symmetric) -> dict:
    """The JSON object of ``symmetral --json``."""
    pieces = gamma_a.to_json()["pieces"]
    return {"input": source, "name": spec_b.name, "verified": gamma_a == gamma_b,
            "centrally_symmetric": symmetric,
            "points": len(spec_b.points), "curves": len(spec_b.curves), "arcs": len(spec_b.arcs),
            "hull_pieces": len(hull_b.pieces), "pieces": pieces, "period_deg": gamma_a.period_degrees()}


def _cmd_symmetral(args, out):
    from ..duality.symmetral import is_centrally_symmetric
    from ..mechanics.grasp import grasp_function
    from ..parts.hull import convex_hull

    fmt = check_plot_target(args.plot) if args.plot else None
    if args.output:
        check_writable(args.output)
    spec_a, hull_a, gamma_a = analysis.analyse(args.part)
    where = getattr(spec_a, "source", None) or args.part
    progress.stage("symmetral (A - A)/2")
    from ..duality.symmetral import symmetral_dict
    from ..parts.loader import loads_part
    import json
    data_b = named(where, symmetral_dict, hull_a)
    spec_b = loads_part(json.dumps(data_b), source=f"<symmetral of {where}>")
    hull_b = convex_hull(spec_b)
    progress.stage("grasp function of B")
    gamma_b = grasp_function(hull_b)
    symmetric = is_centrally_symmetric(hull_b)
    if gamma_a != gamma_b or not symmetric:  # pragma: no cover - a bug: never hand it out
        raise RuntimeError("the symmetral failed its verification")
    png = None
    if args.plot:
        from ..plotting.duality import plot_symmetral
        png = output.render(plot_symmetral, hull_a, hull_b, gamma_a, format=fmt,
                            title=f"Figure 6, first step: {spec_a.name} and (A - A)/2")
    if args.output:
        atomic_write(args.output, json.dumps(data_b, indent=1) + "\n")
    if png is not None:
        atomic_write(args.plot, png)
    if args.json:
        out.write(json_text(symmetral_report(str(where), spec_b, hull_b, gamma_a, gamma_b, symmetric)))
    else:
        out.write(f"input: {where}\n"
                  f"symmetral B = (A - A)/2: {len(spec_b.points)} points, {len(spec_b.curves)} curves, "
                  f"{len(spec_b.arcs)} circular arcs listed; hull of {len(hull_b.pieces)} pieces\n"
                  f"verified: B is centrally symmetric about the origin and its zero-friction grasp function "
                  f"equals A's exactly ({len(gamma_a.pieces)} pieces)\n"
                  + (output.written_line("symmetral part", args.output) + "\n" if args.output else "")
                  + (output.written_line("plot", args.plot) + "\n" if png is not None else ""))
    return 0


def register(sub):
    m = sub.add_parser("symmetral", help="the central symmetral (A - A)/2: same width, same grasp function",
                       description="Write the central symmetral B = (A - A)/2 of a part (polygons, edges and "
                                   "circular arcs, rational curves facing vertices, or centrally symmetric curved "
                                   "parts) as a part file, exactly; checks that B is centrally symmetric about the "
                                   "origin and that its zero-friction grasp function equals the part's (Figure 6, "
                                   "first step).")
    m.add_argument("part", metavar="PART", help="part file (JSON) or built-in part name")
    m.add_argument("-o", "--output", metavar="B.json", help="write the symmetral part file here")
    m.add_argument("--plot", metavar="FILE", help="plot A, B and the shared grasp function")
    m.add_argument("--json", action="store_true", help="print a JSON report")
    m.set_defaults(func=_cmd_symmetral)
    d = sub.add_parser("dual", help="the friction/curvature dual: a GP part with a given grasp function (Theorem 2)",
                       description="Build, exactly, a generalized-polygonal part (straight edges and circular arcs) "
                                   "whose zero-friction grasp function equals a part's deterministic-friction grasp "
                                   "map Gamma_d, or a given step-ramp function; the result is verified by computing "
                                   "its grasp function from the written part file.  When no zero-friction part can "
                                   "have the function, says why (exit 0, \"feasible\": false).")
    d.add_argument("part", metavar="PART", nargs="?", help="part file (JSON) or built-in part name")
    d.add_argument("--from-grasp", metavar="PIECES.json",
                   help="a step-ramp function as written by 'exactgrasp grasp --json' (exact strings read back)")
    d.add_argument("--mu", metavar="MU", help="friction coefficient of Gamma_d, an exact rational such as 1/4")
    d.add_argument("--reading", choices=("path", "literal"),
                   help="reading of deterministic friction (default path; literal only where it is monotone)")
    d.add_argument("--construction", choices=("paper", "arc-chain", "projection-chain"),
                   help="force a construction (default: the paper's chain where it closes, else arc-chain; "
                        "projection-chain: arcs only about O, polygonal links, slower)")
    d.add_argument("--budget", metavar="SECONDS", type=float,
                   help="CPU seconds for building and verifying a dual whose breakpoints are irrational "
                        "(curved parts, algebraic polygons; default 120); over it, one line and no file")
    d.add_argument("-o", "--output", metavar="DUAL.json", help="write the dual part file here")
    d.add_argument("--plot", metavar="FILE", help="plot the part, Q' and Q with the shared grasp function")
    d.add_argument("--json", action="store_true", help="print a JSON report")
    d.set_defaults(func=_cmd_dual)
