"""``exactgrasp critical``: the exact critical friction mu* of a part
(:mod:`exactgrasp.planning.mustar`)."""
from __future__ import annotations

from . import progress
from .analysis import analyse, named, part_name
from .options import UsageError
from .output import json_text

_READINGS = {"deterministic": ("path", "literal"), "nondeterministic": ("wedge", "interval")}


def _cmd_critical(args, out):
    from ..planning.mustar import exact_critical_friction, to_json

    reading = args.reading or _READINGS[args.model][0]
    if reading not in _READINGS[args.model]:
        raise UsageError(f"--reading {reading} is not a reading of the {args.model} model "
                         f"({', '.join(_READINGS[args.model])})")
    spec, hull, gamma = analyse(args.part)
    where = getattr(spec, "source", None) or args.part
    progress.stage("critical friction")
    res = named(where, exact_critical_friction, hull, args.model, reading)
    rep = to_json(res, part_name(spec, hull))
    if args.json:
        out.write(json_text(rep))
        return 0
    lines = [f"part: {rep['part']}; model {args.model}, reading {reading}"]
    if rep["exact"]:
        lines.append(f"mu* = {rep['mu_star']} (= {rep['mu_star_float']:.6g}); at mu* itself: {rep['mu_star_side']}")
    else:
        lines.append(f"mu* not decided exactly: in [{rep['bracket'][0]}, {rep['bracket'][1]}]")
    lines.append(f"mu1 = {rep['mu1']}, mu2 = {rep['mu2']}")
    for k in ("below", "above", "at"):
        lines.append(f"  {k}: {rep['proof'][k]}")
    out.write("\n".join(lines) + "\n")
    return 0


def register(sub):
    c = sub.add_parser("critical", help="the exact critical friction mu* (plans below, none above)",
                       description="The exact friction coefficient mu* such that a guaranteed plan exists for "
                                   "every mu < mu* and none for mu > mu*, with how each side is proven; exact for "
                                   "deterministic friction (mu* = mu_disk), the interval reading (mu* = 0) and the "
                                   "wedge reading on polygons (the preimage chain, docs/critical.md); a certified "
                                   "bracket for the wedge reading on curved parts.")
    c.add_argument("part", metavar="PART", help="part file (JSON) or built-in part name")
    c.add_argument("--model", choices=("deterministic", "nondeterministic"), required=True)
    c.add_argument("--reading", choices=("path", "literal", "wedge", "interval"))
    c.add_argument("--json", action="store_true", help="print a JSON report")
    c.set_defaults(func=_cmd_critical)
