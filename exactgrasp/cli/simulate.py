"""``exactgrasp simulate``: the physics cross-check (a squeeze or a plan in a
2D rigid-body engine, beside the exact predictions of every friction model)."""
from __future__ import annotations

import os

from . import analysis, output, progress
from .options import UsageError, check_writable, parse_mu_option, parse_theta
from .analysis import analyse, part_name
from .output import atomic_write, json_text, table

_DESCRIPTION = (
    "Squeeze the part between two jaws in a 2D physics engine (pymunk; pip install 'exactgrasp[simulate]'), "
    "closing ever more slowly until the result stops changing, and print the final orientation beside the "
    "exact predictions: zero friction, deterministic friction in the readings path and literal, and the "
    "outcome sets of non-deterministic friction in the readings wedge and interval. With --plan the part is "
    "squeezed once per gripper angle (world frame; the part starts at world orientation --start). Agreement "
    "is judged within --tolerance degrees: the simulation is a float, physical cross-check, not a decision "
    "of the library.")


def _theta(flag, text):
    """(exact Orientation, degrees, exact?) for an angle option: a degree
    value that is not a multiple of 45 stands for a rational direction
    within 1e-10 degrees of it (cli.options.parse_theta)."""
    try:
        t = parse_theta(text)
    except UsageError as e:
        raise UsageError(str(e).replace("--cones", flag, 1)) from None
    deg = t.degrees if t.degrees is not None else t.theta.degrees()
    return t.theta, float(deg), t.exact


def _split_plan(text):
    """The angles of --plan: split at commas outside parentheses, so that
    exact angles such as atan2(1, -1) (the "actions" of ``plan --json``) can
    be given as they are."""
    out, depth, cur = [], 0, []
    for ch in text:
        if ch == "," and depth == 0:
            out.append("".join(cur))
            cur = []
            continue
        depth += (ch == "(") - (ch == ")")
        cur.append(ch)
    out.append("".join(cur))
    return out


def _positive(flag, text, kind=float, minimum=None):
    try:
        v = kind(text)
    except ValueError:
        raise UsageError(f"{flag} {text}: not a {'number' if kind is float else 'whole number'}") from None
    if not (v == v) or v in (float("inf"), float("-inf")):
        raise UsageError(f"{flag} {text}: not a finite number")
    if minimum is not None and v < minimum:
        raise UsageError(f"{flag} {text}: must be >= {minimum}")
    if minimum is None and not v > 0:
        raise UsageError(f"{flag} {text}: must be > 0")
    return v


def _settings(args):
    from ..simulation.engine import SqueezeSettings, with_overrides

    return with_overrides(
        SqueezeSettings(),
        speed=None if args.speed is None else _positive("--speed", args.speed),
        halvings=None if args.halvings is None else _positive("--halvings", args.halvings, int, 0),
        facet_deg=None if args.facet is None else _positive("--facet", args.facet))


def _fmt_point(o):
    return f"{o.degrees():.4f}"


def _fmt_set(arcs):
    from ..numbers.orientation import display_measure_degrees

    parts = []
    for lo, hi in arcs:
        if lo == hi:
            parts.append(f"{{{lo.degrees():.4f}}}")
        else:
            a = lo.degrees()
            parts.append(f"[{a:.4f}, {a + display_measure_degrees(lo, hi):.4f}]")
    return " \u222a ".join(parts)


def simulate_text(result) -> str:
    from ..simulation.predict import READINGS

    tol = result.tolerance_deg
    poly = result.polygon
    lines = [f"part: {result.name}", f"mu = {result.mu}" + ("" if result.mu.denominator == 1 else
                                                            f" = {float(result.mu):g}"),
             f"start: {result.start_deg:.4f} deg ({result.start})",
             {"part": "simulated polygon: the part itself",
              "rounded": "simulated polygon: the part with its irrational vertices rounded to rationals "
                         "(within about 1e-9)",
              "sampled": f"simulated polygon: {poly.n_vertices} exact points on the boundary (the tangent turns "
                         f"about {result.settings.facet_deg:g} deg from one to the next)"}[poly.kind],
             f"agreement tolerance: {tol:g} deg (a float cross-check, not an exact decision)"]
    for i, s in enumerate(result.steps, 1):
        lines += ["", f"step {i}/{len(result.steps)}: gripper at {s.action_deg:.4f} deg; part at "
                      f"{s.relative_start_deg:.4f} deg relative to the gripper"
                  + (f" (only {s.start_margin_deg:.3g} deg from a breakpoint of the exact maps: the "
                     f"outcome there is sensitive)" if s.start_margin_deg < tol else "")]
        rows = [[f"{r.speed:g}", f"{r.final_deg:.4f}", f"{r.time:.1f}", str(r.steps),
                 "stalled" if r.stalled else ("ESCAPED" if r.escaped else "time limit")] for r in s.squeeze.runs]
        lines.append(table(rows, ["jaw speed (R/s)", "final rel. deg", "sim. s", "steps", "end"],
                            [">", ">", ">", ">", "<"]))
        ch = s.squeeze.change_deg
        lines.append(("converged in closing speed: " if s.squeeze.converged else "NOT converged in closing speed: ")
                     + ("a single run" if ch is None else f"last halving changed the result by {ch:.4f} deg")
                     + f" (threshold {s.squeeze.threshold_deg:g})")
        lines.append(f"simulated final orientation (world): {s.simulated_deg:.4f} deg")
        rows = []
        for r, kind in READINGS:
            p = s.predicted[r]
            shown = _fmt_point(p) if kind == "point" else _fmt_set(p)
            row = [r, shown, f"{s.distance[r]:.4f}", "yes" if s.distance[r] <= tol else "no"]
            if s.polygon_distance is not None:
                row.append(f"{s.polygon_distance[r]:.4f}")
            rows.append(row)
        heads = ["reading", "predicted (deg, world)", "distance", "agrees"]
        if s.polygon_distance is not None:
            heads.append("distance to the simulated polygon's own prediction")
        lines += ["", table(rows, heads, ["<", "<", ">", "<", ">"][:len(heads)])]
    ok = result.agreeing()
    lines += ["", f"final orientation: {result.final_deg:.4f} deg (world)",
              "the simulation agrees with: " + (", ".join(ok) if ok else "no reading")
              + ("" if result.converged else " (NOT converged in closing speed)")]
    return "\n".join(lines)


def _cmd_simulate(args, out):
    mu = parse_mu_option(args.mu) if args.mu is not None else parse_mu_option("0")
    start, start_deg, start_exact = _theta("--start", args.start)
    actions = None
    if args.plan is not None:
        texts = _split_plan(args.plan)
        if not texts or any(not t.strip() for t in texts):
            raise UsageError(f"--plan {args.plan}: give gripper angles in degrees separated by commas, e.g. 0,45")
        actions = [_theta("--plan", t)[:2] for t in texts]
    settings = _settings(args)
    tol = 0.5 if args.tolerance is None else _positive("--tolerance", args.tolerance)
    if args.kinds is not None:  # a plan with push-grasps (cli/simulate_push.py)
        if actions is None:
            raise UsageError("--kinds needs --plan (one kind per action)")
        from .simulate_push import run_mixed
        return run_mixed(args, out, mu, start_deg, actions, settings, tol)
    if args.animate:
        if os.path.splitext(args.animate)[1].lower() != ".gif":
            raise UsageError(f"{args.animate}: --animate writes a GIF: give a file name ending in .gif")
        check_writable(args.animate)
    from ..simulation.engine import require_pymunk

    require_pymunk()
    if args.quiet and progress.PROGRESS is not None:
        progress.PROGRESS.close()          # no stage reports either
    spec, hull, gamma = analyse(args.part)
    name = part_name(spec, hull)
    from ..simulation import simulate

    n = len(actions) if actions else 1

    def on_run(i, run):
        if not args.quiet:
            progress.note(f"simulate: step {i + 1}/{n}: jaw speed {run.speed:g} R/s -> {run.final_deg:.4f} deg "
                          f"({run.steps} steps)")
        progress.stage(f"simulating step {i + 1}/{n} (the jaws close ever more slowly until the result "
                       f"stops changing)")

    progress.stage("exact predictions and the first squeeze")
    where = getattr(spec, "source", None) or args.part
    result = analysis.named(where, lambda: simulate(hull, gamma, mu, start, start_deg, actions, settings, tol,
                            record=bool(args.animate), progress=on_run, name=name))
    if args.json:
        report = result.to_json()
        # "start" is the exact orientation predicted from; a degree value
        # that is not a multiple of 45 has an irrational tangent, and a
        # rational direction within 1e-10 degrees stands in for it
        report["start_is_exact"] = start_exact
        text = json_text(report)
    else:
        text = simulate_text(result) + "\n"
    if args.animate:
        from ..plotting.simulation import animate_gif

        progress.stage("drawing the animation")
        atomic_write(args.animate, animate_gif(result))
        if not args.json:
            text += f"\n{output.written_line('animation', args.animate)}\n"
    out.write(text)
    return 0


def register(sub):
    s = sub.add_parser("simulate", help="squeeze the part in a 2D physics engine beside the exact predictions",
                       description=_DESCRIPTION)
    s.add_argument("part", metavar="PART", help="part file (JSON) or built-in part name")
    s.add_argument("--mu", metavar="MU", help="jaw-part friction coefficient, an exact rational >= 0 such as "
                                              "1/4 or 0.25 (default 0)")
    s.add_argument("--start", metavar="DEG", required=True,
                   help="initial orientation of the part in degrees (or exactly as atan2(Y, X)); with --plan, "
                        "its world orientation")
    s.add_argument("--plan", metavar="DEG,DEG,...",
                   help="gripper angles in the world frame, in degrees or exactly as atan2(Y, X) (as in the "
                        "\"actions\" of 'plan --json'), separated by commas: squeeze once per angle")
    s.add_argument("--kinds", metavar="KIND,KIND,...",
                   help="one action kind per --plan angle, squeeze or push-grasp (as \"action_kinds\" of "
                        "'plan --push-grasp --json'); zero friction")
    s.add_argument("--animate", metavar="FILE.gif", help="write a GIF of the trace (the part between the jaws)")
    s.add_argument("--json", action="store_true", help="print JSON instead of tables")
    s.add_argument("--tolerance", metavar="DEG", help="agreement tolerance in degrees (default 0.5)")
    s.add_argument("--speed", metavar="V", help="closing speed of each jaw in the first run, in part radii per "
                                                "second (default 0.02; halved until the result converges)")
    s.add_argument("--halvings", metavar="N", help="at most N halvings of the closing speed (default 3)")
    s.add_argument("--facet", metavar="DEG", help="sampling of curved boundaries: tangent turning per facet in "
                                                  "degrees (default 0.25)")
    s.add_argument("--quiet", action="store_true", help="no progress lines on stderr")
    s.set_defaults(func=_cmd_simulate)
