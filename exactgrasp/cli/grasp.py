"""``exactgrasp grasp``: the grasp function under each friction model (section 1.1, 3.3)."""
from __future__ import annotations

from . import output, progress
from .options import MODELS, MU_HELP, READINGS, check_model, check_plot_target
from .analysis import analyse, friction_set, named, part_name
from .output import (PIECES_NOTE, atomic_write, counts_text, f_summary, intervals_table, json_text,
                     model_line, pieces_table, plot_mu, sorted_intervals)


def grasp_report(name, gamma, model="zero", reading=None, mu=None) -> dict:
    """The JSON object of ``exactgrasp grasp --json``: docs/conventions.md's
    "period_deg" and "pieces", plus "part" and "model"; the deterministic
    model adds "reading" and "mu" (exact, e.g. "1/4")."""
    out = {"part": name, "model": model}
    if model != "zero":
        out["reading"] = reading
        out["mu"] = str(mu)
    out.update(gamma.to_json())
    return out


def nondeterministic_report(name, nmap, reading, mu) -> dict:
    """``grasp --model nondeterministic --json``: "part", "model", "reading",
    "mu"; "frictional" (the intervals of F, as in ``frictional --json``);
    "upper" (Gamma_1, the max of the outcomes) and "lower" (Gamma_2, the min),
    each with "period_deg" and "pieces"."""
    out = {"part": name, "model": "nondeterministic", "reading": reading, "mu": str(mu)}
    out.update(nmap.to_json())
    out["frictional"] = sorted_intervals(nmap.F)
    return out


def grasp_text(name, gamma, model="zero", reading=None, mu=None) -> str:
    head = [f"part: {name}", model_line(model, reading, mu), counts_text(gamma), PIECES_NOTE]
    return "\n".join(head) + "\n\n" + pieces_table(gamma)


def nondeterministic_text(name, nmap, reading, mu) -> str:
    F = nmap.F
    parts = [f"part: {name}", model_line("nondeterministic", reading, mu), PIECES_NOTE, "",
             "frictional orientations " + f_summary(F)]
    if F.intervals and not F.full:
        parts += ["", intervals_table(F)]
    for label, fn in (("Gamma_1 = max of the outcomes (upper)", nmap.upper),
                      ("Gamma_2 = min of the outcomes (lower)", nmap.lower)):
        parts += ["", f"{label}: {counts_text(fn)}", "", pieces_table(fn)]
    return "\n".join(parts)


def _cmd_grasp(args, out):
    model, reading, mu = check_model(args)
    fmt = check_plot_target(args.plot) if args.plot else None
    spec, hull, gamma = analyse(args.part)
    name = part_name(spec, hull)
    where = getattr(spec, "source", None) or args.part
    data = None
    if model == "zero":
        progress.stage("formatting the output")
        text = json_text(grasp_report(name, gamma)) if args.json else grasp_text(name, gamma) + "\n"
        if args.plot:
            from ..plotting import plot_grasp

            data = output.render(plot_grasp, hull, gamma, format=fmt)
    else:
        from ..mechanics import NondeterministicMap, deterministic_map

        F = friction_set(hull, mu, where)
        progress.stage(f"the {model} grasp map (reading {reading})")
        if model == "deterministic":
            gd = named(where, deterministic_map, gamma, F, reading)
            progress.stage("formatting the output")
            text = (json_text(grasp_report(name, gd, model, reading, mu)) if args.json
                    else grasp_text(name, gd, model, reading, mu) + "\n")
            maps = {f"$\\Gamma_d$ ({reading})": gd}
            map_title = "$\\Gamma_d$: grasp map under deterministic friction"
        else:
            nmap = NondeterministicMap(gamma, F, reading)
            upper, lower = named(where, lambda: nmap.upper), named(where, lambda: nmap.lower)
            progress.stage("formatting the output")
            text = (json_text(nondeterministic_report(name, nmap, reading, mu)) if args.json
                    else nondeterministic_text(name, nmap, reading, mu) + "\n")
            maps = {"\u0393\u2081 = max of the outcomes": upper, "\u0393\u2082 = min of the outcomes": lower}
            map_title = "\u0393\u2099: non-deterministic friction, as \u0393\u2081 and \u0393\u2082"
        if args.plot:
            from ..plotting import plot_friction_map

            title = f"{name}: {model} friction, \u03bc = {plot_mu(mu)}, reading \u201c{reading}\u201d"
            data = output.render(plot_friction_map, hull, gamma, F, maps, format=fmt, title=title, map_title=map_title)
    if data is not None:
        atomic_write(args.plot, data)
        if not args.json:
            text += f"\n{output.written_line('plot', args.plot)}\n"
    out.write(text)
    return 0


def register(sub):
    g = sub.add_parser("grasp", help="the grasp function Gamma of a part (steps, ramps, fixed points)",
                       description="Compute the exact grasp function of a part: its steps and ramps over one "
                                   "full turn, with every angle exact and in degrees.")
    g.add_argument("part", metavar="PART", help="part file (JSON) or built-in part name")
    g.add_argument("--json", action="store_true", help="print JSON (docs/conventions.md fields) instead of a table")
    g.add_argument("--plot", metavar="FILE", help="write a plot: Figure 2 style for zero friction, Figures 8 and 11 "
                                                  "style (the map over Gamma, F shaded) for the friction models; "
                                                  "format from the extension, e.g. .png")
    g.add_argument("--model", choices=MODELS, default="zero",
                   help="friction model (default: zero); deterministic and nondeterministic need --mu")
    g.add_argument("--mu", metavar="MU", help=f"friction coefficient, {MU_HELP}; needed by the deterministic and nondeterministic "
                        f"models, refused by the zero model (which has no friction)")
    g.add_argument("--reading", choices=sorted({r for rs in READINGS.values() for r in rs}),
                   help="reading of the friction model: deterministic: path (default) or literal; "
                        "nondeterministic: wedge (default) or interval; the zero model has none")
    g.set_defaults(func=_cmd_grasp)
