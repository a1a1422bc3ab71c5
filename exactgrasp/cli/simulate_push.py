"""``exactgrasp simulate PART --start DEG --plan ... --kinds ...``: replay a
plan with push-grasps in the engine (docs/push-grasp.md).  Called from
:mod:`exactgrasp.cli.simulate` when ``--kinds`` is given."""
from __future__ import annotations


from . import progress
from .analysis import analyse, named, part_name
from .options import UsageError
from .output import json_text, table

KINDS = ("squeeze", "push-grasp")


def parse_kinds(text, n):
    kinds = [k.strip() for k in text.split(",")]
    bad = [k for k in kinds if k not in KINDS]
    if bad:
        raise UsageError(f"--kinds {text}: {bad[0]!r} is not an action kind (use squeeze or push-grasp)")
    if len(kinds) != n:
        raise UsageError(f"--kinds {text}: {len(kinds)} kinds for {n} actions of --plan (one kind per action)")
    return kinds


def mixed_text(r) -> str:
    lines = [f"part: {r.name}", f"start: {r.start_deg:.4f} deg (world)",
             "push-grasp: the upper jaw pushes until the part rests, then the lower jaw closes",
             f"simulated polygon: {r.polygon_kind}",
             f"agreement tolerance: {r.tolerance_deg:g} deg (a float cross-check, not an exact decision)", ""]
    rows = [[str(i), s.kind, f"{s.action_deg:.4f}", f"{s.relative_start_deg:.4f}",
             "" if s.after_push_deg is None else f"{s.after_push_deg:.4f}", f"{s.simulated_deg:.4f}",
             f"{s.predicted_deg:.4f}", f"{s.distance_deg:.4f}", "yes" if s.agrees else "no"]
            for i, s in enumerate(r.steps, 1)]
    lines.append(table(rows, ["step", "kind", "gripper deg", "rel. start", "after push", "simulated (world)",
                               "exact (world)", "distance", "agrees"],
                        [">", "<", ">", ">", ">", ">", ">", ">", "<"]))
    lines += ["", f"final orientation: {r.final_deg:.4f} deg (world)",
              "the simulation agrees with the exact maps at every step" if r.agrees else
              "the simulation DISAGREES with the exact maps at some step"]
    return "\n".join(lines)


def run_mixed(args, out, mu, start_deg, actions, settings, tol) -> int:
    from ..simulation.push_replay import simulate_mixed

    kinds = parse_kinds(args.kinds, len(actions))
    spec, hull, gamma = analyse(args.part)
    name = part_name(spec, hull)

    if args.quiet and progress.PROGRESS is not None:
        progress.PROGRESS.close()          # no stage reports either

    def report(i, step):
        if not args.quiet:
            progress.note(f"simulate: step {i + 1}/{len(actions)} ({step.kind}) -> {step.simulated_deg:.4f} deg")
    progress.stage("simulating the plan with push-grasps")
    where = getattr(spec, "source", None) or args.part
    r = named(where, lambda: simulate_mixed(hull, gamma, start_deg, [d for _, d in actions], kinds, mu,
                                                    tol, squeeze_settings=settings, name=name, progress=report))
    out.write(json_text(r.to_json()) if args.json else mixed_text(r) + "\n")
    return 0
