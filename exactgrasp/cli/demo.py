"""``exactgrasp demo`` and ``exactgrasp parts``: the built-in examples."""
from __future__ import annotations

import os

from . import options, output
from .grasp import grasp_report, grasp_text
from .show import show_report
from .options import UsageError
from .analysis import analyse, friction_set, part_name
from .output import atomic_write, json_text, plot_mu


DEMO_PARTS = ("pie-40", "rectangle-2x1")


DEFAULT_DEMO_DIR = "exactgrasp-demo"


DEMO_FRICTION_PART = "ellipse-3x2"
DEMO_PLAN_PART = "pie-40"


def _cmd_demo(args, out):
    from ..mechanics import contact_events
    from ..plotting import plot_grasp, plot_part

    outdir = args.out
    if os.path.exists(outdir) and not os.path.isdir(outdir):
        raise UsageError(f"{outdir}: exists and is not a directory")
    files = []  # (path, data), written only when everything is computed
    texts = []
    for part in DEMO_PARTS:
        spec, hull, gamma = analyse(part)
        events = contact_events(hull)
        name = part_name(spec, hull)
        texts.append(grasp_text(name, gamma))
        if part == DEMO_PLAN_PART:  # a sensorless plan (section 3.2, Figure 9)
            from ..planning import plan
            from .plan import plan_report, plan_text

            result = plan(gamma)
            texts.append(plan_text(name, result, "zero", None, None))
            files.append((f"{part}-plan.json", json_text(plan_report(name, result, "zero", None, None))))
        files.append((f"{part}-grasp.png", output.render(plot_grasp, hull, gamma)))
        files.append((f"{part}-show.png", output.render(plot_part, hull, gamma=gamma, events=events)))
        files.append((f"{part}-grasp.json", json_text(grasp_report(name, gamma))))
        files.append((f"{part}-show.json", json_text(show_report(name, hull, gamma, events))))
    # friction: the paper's Figure 8, the ellipse under deterministic friction
    from fractions import Fraction

    from ..mechanics import deterministic_map
    from ..plotting import plot_friction_map

    spec, hull, gamma = analyse(DEMO_FRICTION_PART)
    name = part_name(spec, hull)
    mu = Fraction(1, 4)
    F = friction_set(hull, mu, DEMO_FRICTION_PART)
    gd = deterministic_map(gamma, F, "path")
    texts.append(grasp_text(name, gd, "deterministic", "path", mu))
    stem = f"{DEMO_FRICTION_PART}-deterministic-mu-1_4"
    title = f"{name}: deterministic friction, \u03bc = {plot_mu(mu)}, reading \u201cpath\u201d (Figure 8)"
    files.append((f"{stem}.png", output.render(plot_friction_map, hull, gamma, F, {"$\\Gamma_d$ (path)": gd},
                                               title=title,
                                         map_title="$\\Gamma_d$: grasp map under deterministic friction")))
    files.append((f"{stem}.json", json_text(grasp_report(name, gd, "deterministic", "path", mu))))
    # its friction/curvature dual (Theorem 2, Figure 8), verified
    from ..duality import dual
    from ..plotting.duality import plot_dual

    res = dual(gd, name=f"{name}-dual", source=DEMO_FRICTION_PART)
    texts.append(f"dual of {name} at mu = {plot_mu(mu)} (Theorem 2): construction {res.construction}, "
                 f"paper's chain closes: {res.closes}, verified: {res.verified} (the dual's zero-friction "
                 f"grasp function equals Gamma_d exactly); {res.sizes.get('points')} points, "
                 f"{res.sizes.get('arcs')} circular arcs")
    files.append((f"{stem}-dual.json", res.to_part_file_json()))
    files.append((f"{stem}-dual.png", output.render(plot_dual, res, part_hull=hull,
                                                    title=f"{name} at \u03bc = {plot_mu(mu)} and its dual")))
    os.makedirs(outdir, exist_ok=True)
    paths = []
    for fname, data in files:
        path = os.path.join(outdir, fname)
        atomic_write(path, data)
        paths.append(path)
    sep = "\n\n" + "=" * 72 + "\n\n"
    out.write(sep.join(texts) + "\n\n" + output.written_line(f"{len(paths)} files", outdir) + ":\n"
              + "".join(f"  {p}\n" for p in paths))
    return 0


def _builtin_names():
    from ..parts.builtin import builtin_names

    return builtin_names()


def _cmd_parts(args, out):
    if args.dump is None:
        if args.output is not None:
            raise UsageError("-o applies to --dump NAME")
        out.write("".join(f"{n}\n" for n in sorted(_builtin_names())))
        return 0
    from ..parts.builtin import builtin_bytes

    name = args.dump
    if name not in _builtin_names():
        raise UsageError(f"--dump {name}: not a built-in part (built-ins: {', '.join(sorted(_builtin_names()))})")
    data = builtin_bytes(name)
    if args.output == "-":
        out.write(data.decode("utf-8"))
        return 0
    path = args.output or f"{name}.json"
    if args.output is None and os.path.exists(path):
        raise UsageError(f"{path}: exists; give -o FILE to write the part elsewhere (or -o {path} to replace it)")
    options.check_writable(path)
    atomic_write(path, data)
    out.write(output.written_line("part file", path) + "\n")
    return 0


def register(sub):
    d = sub.add_parser("demo", help="analyse built-in example parts and write plots and JSON",
                       description="Analyse the built-in parts " + " and ".join(DEMO_PARTS) +
                                   ": print their grasp functions and write plots and JSON into a directory.")
    d.add_argument("--out", metavar="DIR", default=DEFAULT_DEMO_DIR,
                   help=f"output directory (default: ./{DEFAULT_DEMO_DIR}; created if missing)")
    d.set_defaults(func=_cmd_demo)
    p = sub.add_parser("parts", help="list the built-in part names, or write one as a part file (--dump NAME)",
                       description="List the built-in part names; with --dump NAME, write that built-in part as a "
                                   "part file to edit (docs/part-files.md).")
    p.add_argument("--dump", metavar="NAME", help="write the built-in part NAME as a part file (default ./NAME.json)")
    p.add_argument("-o", "--output", metavar="FILE", help="where --dump writes ('-' for standard output)")
    p.set_defaults(func=_cmd_parts)
