"""``exactgrasp closedform``: closed-form friction conditions derived with symbolic parameters."""
from __future__ import annotations

import json

from .options import UsageError
from . import progress

#: the families of :mod:`exactgrasp.closedforms` with a line each for ``-h``
#: (listed here so that building the parser does not import sympy; a test
#: checks the names against ``closedforms.FAMILIES``)
FAMILY_HELP = {
    "ellipse": "x^2/a^2 + y^2/b^2 = 1, a > b > 0: mu_disk and the Figure 8 condition |2 mu a b/(a^2 - b^2)| < 1",
    "rectangle": "a w x h rectangle: its grasp function and the Theorem 3 bounds in w and h",
    "sector": "a circular sector of angle 4 atan(T), 0 < T <= 1: grasp function and bounds in T "
              "(about 10 s: symbolic work, then exact checks)",
}


def _cmd_closedform(args, out):
    import importlib

    try:
        closedforms = importlib.import_module("exactgrasp.closedforms")
    except ModuleNotFoundError as e:
        if e.name != "exactgrasp.closedforms":
            raise  # a module it needs is missing: a bug, not a user error
        raise UsageError("closed forms are not available in this version (the module exactgrasp.closedforms "
                         "is missing)") from None
    families = getattr(closedforms, "FAMILIES", None)
    derive = getattr(closedforms, "derive", None)
    if families is None or not callable(derive):
        raise UsageError("closed forms are not available in this version (exactgrasp.closedforms has no "
                         "FAMILIES or derive)")
    names = [str(f) for f in families]
    if args.family not in names:
        raise UsageError(f"unknown family {args.family!r} (choose from {', '.join(names)})")
    progress.stage(f"deriving the closed forms of the {args.family} family (symbolic elimination, then exact checks "
                   f"against the library at rational instances)")
    result = derive(args.family)
    report = {"family": args.family}
    if isinstance(result, dict):  # "_" fields (sympy objects) are internal
        report.update({k: v for k, v in result.items() if not str(k).startswith("_")})
    else:
        report["result"] = result
    if args.json:
        out.write(json.dumps(report, indent=2, default=str) + "\n")
    else:
        out.write(closedform_text(report) + "\n")
    return 0


def closedform_text(report) -> str:
    """A derivation of ``exactgrasp.closedforms.derive`` for reading: the
    family, its parameters and assumptions, the threshold and condition, the
    results and per-region cases, the numbered derivation steps and a summary
    of the exact checks against the library.  Unknown fields are printed as
    "key: value" (nested fields indented); fields starting with "_" are
    internal and left out."""
    import textwrap

    lines = []
    width = 100

    def wrap(text, first, rest):
        return textwrap.wrap(str(text), width, initial_indent=first, subsequent_indent=rest,
                             break_long_words=False, break_on_hyphens=False) or [first.rstrip()]

    def put(key, value, indent):
        pad = "  " * indent
        label = str(key)
        if isinstance(value, dict):
            lines.append(f"{pad}{label}:")
            for k, v in value.items():
                put(k, v, indent + 1)
        elif isinstance(value, (list, tuple)):
            lines.append(f"{pad}{label}:")
            for v in value:
                if isinstance(v, (dict, list, tuple)):
                    put("-", v, indent + 1)
                else:
                    lines.extend(wrap(v, pad + "  - ", pad + "    "))
        else:
            lines.extend(wrap(value, f"{pad}{label}: ", pad + "    "))

    def instance(inst):
        if isinstance(inst, dict):
            return ", ".join(f"{k} = {v}" for k, v in inst.items())
        return str(inst)

    done = set()
    for key in ("family", "parameters", "assumptions", "threshold", "condition"):
        if key in report:
            v = report[key]
            put(key, ", ".join(map(str, v)) if key == "parameters" and isinstance(v, (list, tuple)) else v, 0)
            done.add(key)
    if isinstance(report.get("results"), dict):
        lines.append("")
        put("results", report["results"], 0)
        done.add("results")
    if isinstance(report.get("cases"), (list, tuple)):
        lines.append("")
        lines.append("cases:")
        for case in report["cases"]:
            if isinstance(case, dict) and "region" in case:
                lines.append(f"  where {case['region']}:")
                for k, v in case.items():
                    if k != "region":
                        put(k, v, 2)
            else:
                put("-", case, 1)
        done.add("cases")
    if isinstance(report.get("derivation"), (list, tuple)):
        lines.append("")
        lines.append("derivation:")
        for i, step in enumerate(report["derivation"], 1):
            lines.extend(wrap(step, f"  {i:2d}. ", "      "))
        done.add("derivation")
    checked = report.get("checked")
    if isinstance(checked, (list, tuple)) and all(isinstance(c, dict) for c in checked):
        ok = sum(1 for c in checked if c.get("equal") is True)
        lines.append("")
        lines.append(f"checked against the exact library at rational instances: {ok} of {len(checked)} equal")
        for c in checked:
            verdict = "equal" if c.get("equal") is True else "DIFFERENT"
            lines.extend(wrap(f"{c.get('quantity', '?')} at {instance(c.get('instance'))}: {verdict}",
                              "  - ", "    "))
        done.add("checked")
    rest = [k for k in report if k not in done and not str(k).startswith("_")]
    if rest:
        lines.append("")
        for k in rest:
            put(k, report[k], 0)
    return "\n".join(lines)


def register(sub):
    import argparse
    import textwrap

    families = "\n".join(textwrap.fill(text, 78, initial_indent=f"  {name:10s} ", subsequent_indent=" " * 13)
                         for name, text in FAMILY_HELP.items())
    c = sub.add_parser("closedform", help="derive the closed-form friction condition of a family of parts "
                                          f"({', '.join(FAMILY_HELP)})",
                       description=textwrap.fill(
                           "Derive closed-form conditions (exactgrasp.closedforms) for a family of parts, with "
                           "symbolic parameters, and check them exactly against the library at rational "
                           "instances.", 78) + "\n\nfamilies:\n" + families,
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    c.add_argument("family", metavar="FAMILY", help=f"the family's name: {', '.join(FAMILY_HELP)}")
    c.add_argument("--json", action="store_true", help="print JSON instead of text")
    c.set_defaults(func=_cmd_closedform)
