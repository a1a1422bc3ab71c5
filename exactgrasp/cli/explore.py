"""``exactgrasp explore``: one self-contained interactive page of a part.

For every friction coefficient of ``--mu`` the command computes the same
JSON documents the other commands print -- ``grasp --json`` (Gamma at mu = 0,
Gamma_d with the reading at mu > 0; Rao & Goldberg 1994, sections 1.1 and
3.3), ``frictional --json`` (F, section 2), ``grasp --model
nondeterministic --json`` (Gamma_n, section 3.3), ``bounds --json``
(Theorem 3) and, with ``--plan``, ``plan --json`` (sections 3.2, 3.3) -- and
embeds them in the page with the display geometry
(:mod:`exactgrasp.plotting.explore`).  docs/explorer.md describes the page.
"""
from __future__ import annotations

import os
from fractions import Fraction

from ..errors import ExactGraspError
from . import progress
from .analysis import analyse, friction_set, named, part_name
from .options import MU_HELP, READINGS, UsageError, check_writable, parse_mu_option
from .output import atomic_write

#: the friction coefficients of the slider when --mu is not given
DEFAULT_MUS = "0,1/20,1/10,1/5,1/4,1/3,1/2,1"


def parse_mu_list(text) -> list:
    """``--mu LIST``: comma-separated exact rationals >= 0, returned sorted
    without repeats (``0.25`` and ``1/4`` are the same coefficient)."""
    items = [t.strip() for t in str(text).split(",")]
    if not any(items):
        raise UsageError(f"--mu {text}: give a comma-separated list of friction coefficients such as 0,1/10,1/4")
    mus = set()
    for t in items:
        if not t:
            raise UsageError(f"--mu {text}: an empty item in the list (two commas in a row, or a comma at an end)")
        mus.add(parse_mu_option(t))
    if len(mus) > 64:
        raise UsageError(f"--mu {text}: at most 64 friction coefficients (the page precomputes every one)")
    return sorted(mus)


def explorer_data(spec, hull, gamma, mus, reading="path", with_plan=False, where=None, nreading="wedge") -> dict:
    """The page's data (docs/explorer.md, "Embedded data"): for each mu the
    command-line JSON documents and their display geometry."""
    from ..mechanics import NondeterministicMap, deterministic_map, theorem3_bounds
    from ..plotting import explore as page
    from .friction import bounds_report, frictional_report
    from .grasp import grasp_report, nondeterministic_report

    name = part_name(spec, hull)
    where = where or name
    progress.stage("Theorem 3 bounds")
    try:
        bounds = bounds_report(name, named(where, theorem3_bounds, hull, gamma))
    except ExactGraspError:  # the bounds are an extra on the page (shown when they exist)
        bounds = None
    progress.stage("display geometry of the part")
    data = {"part": name, "reading": reading, "nreading": nreading, "geometry": page.part_display(hull, gamma),
            "gamma0": page.map_display(gamma), "bounds": bounds, "entries": []}
    steps = len(gamma.steps())
    per = gamma.period_degrees()
    period = "any rotation" if per == 0.0 else f"{per:g}\u00b0"
    n, ramps = len(gamma.pieces), len(gamma.pieces) - steps
    data["summary"] = (f"{n} piece{'s' if n != 1 else ''} of \u0393 ({steps} step{'s' if steps != 1 else ''}, "
                       f"{ramps} ramp{'s' if ramps != 1 else ''}), "
                       f"period {period}; {len(mus)} friction coefficient{'s' if len(mus) != 1 else ''} "
                       f"precomputed")
    for k, mu in enumerate(mus, 1):
        label = f"mu = {mu} ({k}/{len(mus)})"
        F = friction_set(hull, mu, where)
        docs = {"frictional": frictional_report(name, F, mu)}
        display = {"F": page.f_display(F)}
        if mu == 0:
            fn, model, map_reading = gamma, "zero", None
            docs["grasp"] = grasp_report(name, gamma)
        else:
            progress.stage(f"{label}: Gamma_d (reading {reading})")
            fn = named(where, deterministic_map, gamma, F, reading)
            model, map_reading = "deterministic", reading
            docs["grasp"] = grasp_report(name, fn, model, reading, mu)
            progress.stage(f"{label}: Gamma_n (reading {nreading})")
            nmap = NondeterministicMap(gamma, F, nreading)
            upper, lower = named(where, lambda: nmap.upper), named(where, lambda: nmap.lower)
            docs["nondeterministic"] = nondeterministic_report(name, nmap, nreading, mu)
            display["nmap"] = {"upper": page.map_display(upper), "lower": page.map_display(lower)}
        display["map"] = page.map_display(fn)
        if with_plan:
            from ..planning import plan
            from .plan import explain_infeasible, plan_report

            progress.stage(f"{label}: plan search")
            result = explain_infeasible(plan(fn), model, gamma)
            docs["plan"] = plan_report(name, result, model, map_reading, None if mu == 0 else mu)
            progress.stage(f"{label}: plan traces")
            display["plan"] = page.plan_display(result)
        data["entries"].append({"mu": str(mu), "mu_float": float(mu), "friction": mu != 0,
                                "documents": docs, "display": display})
    return data


def _cmd_explore(args, out):
    mus = parse_mu_list(args.mu if args.mu is not None else DEFAULT_MUS)
    reading = args.reading or READINGS["deterministic"][0]
    if os.path.splitext(args.output)[1].lower() not in (".html", ".htm"):
        raise UsageError(f"{args.output}: explore writes an HTML page: give a file name ending in .html")
    check_writable(args.output)
    spec, hull, gamma = analyse(args.part)
    where = getattr(spec, "source", None) or args.part
    data = explorer_data(spec, hull, gamma, mus, reading, with_plan=args.plan, where=where)
    from ..plotting.explore import render_page

    progress.stage("writing the page")
    atomic_write(args.output, render_page(data))
    mus_text = ", ".join(str(Fraction(m)) for m in mus)
    out.write(f"page written to {args.output} (mu = {mus_text}{'; with plans' if args.plan else ''})\n")
    return 0


def register(sub):
    e = sub.add_parser("explore", help="write a self-contained interactive page of a part (open it in a browser)",
                       description="Write one self-contained HTML page (works offline) showing the part between "
                                   "the jaws, d(theta), Gamma, F, Gamma_d and Gamma_n with a slider over the "
                                   "friction coefficients, the plan animated squeeze by squeeze and tables of the "
                                   "exact values (the documents grasp/frictional/plan --json print).")
    e.add_argument("part", metavar="PART", help="part file (JSON) or built-in part name")
    e.add_argument("--mu", metavar="LIST", help=f"comma-separated friction coefficients for the slider, each "
                                                f"{MU_HELP} (default {DEFAULT_MUS})")
    e.add_argument("--plan", action="store_true", help="also compute a plan at every mu and animate it")
    e.add_argument("--reading", choices=READINGS["deterministic"],
                   help="reading of the deterministic model Gamma_d (default: path)")
    e.add_argument("-o", "--output", metavar="PAGE.html", required=True, help="the page to write")
    e.set_defaults(func=_cmd_explore)
