"""``exactgrasp frictional`` and ``exactgrasp bounds``: F (section 2) and the Theorem 3 bounds (section 3.3)."""
from __future__ import annotations

from . import output
from .options import MU_HELP, check_cones_robust, check_plot_target, parse_mu_option, parse_theta
from .analysis import analyse, friction_set, named, part_name
from .output import atomic_write, f_summary, intervals_table, json_text, mu_text, plot_mu, sorted_intervals


def frictional_report(name, F, mu) -> dict:
    """``frictional --json``: "part", "mu", "model" ("frictional"), "full"
    (F is all of S^1) and "intervals": the open arcs of F in increasing
    "start_deg", each with "start_deg", "end_deg" (= start_deg + measure, so
    it may pass 360) and the exact "start", "end"."""
    return {"part": name, "mu": str(mu), "model": "frictional", "full": F.full, "intervals": sorted_intervals(F)}


def bounds_report(name, bounds) -> dict:
    """``bounds --json``: "part" and the fields of ``Bounds.to_json()``."""
    out = {"part": name}
    out.update(bounds.to_json())
    return out


def frictional_text(name, F, mu) -> str:
    from ..display import display_atan_degrees

    lines = [f"part: {name}",
             f"frictional orientations at mu = {mu_text(mu)}; friction half-angle alpha = atan(mu) = "
             f"{display_atan_degrees(mu):.4f} deg",
             f_summary(F),
             "theta is in F when the open segment joining the contacts lies strictly inside both friction "
             "cones; angles in degrees (floats, for display) and exact"]
    if F.intervals and not F.full:
        lines += ["", intervals_table(F)]
    return "\n".join(lines)


def _bound_value(report, key) -> str:
    v, f = report[key], report.get(key + "_float")
    if v is None:
        return "none"
    if f is None or v in ("inf", "none") or v == f"{f:g}":
        return v
    return f"{v} (= {f:.6g})"


def bounds_text(report) -> str:
    r = report
    lines = [f"part: {r['part']}",
             "friction bounds of Theorem 3 (Rao & Goldberg 1994, section 3.3), exact, floats for display"]
    if r.get("alpha1") is None:
        lines.append("Gamma has no step (every orientation is a ramp): Theorem 3 does not apply")
    else:
        lines += [
            f"  mu1 = tan(alpha1) = {_bound_value(r, 'mu1')}; alpha1 = {r['alpha1_deg']:.4f} deg, the smallest "
            f"fixed-point offset: when no fixed point is frictional, a plan orients the part for mu < mu1",
            f"  mu2 = tan(alpha2) = {_bound_value(r, 'mu2')}; alpha2 = {r['alpha2_deg']:.4f} deg, the largest "
            f"step measure: no plan is guaranteed for mu >= mu2"
            + (" (none: alpha2 >= 90 deg)" if r["mu2"] == "none" else ""),
            f"  critical friction (Figure 13): {_bound_value(r, 'mu_critical')}: no fixed point is in the closure "
            f"of F when mu is strictly below it, some fixed point is when mu is above it"
            + (" (for a polygon also at mu equal to it: the fixed point is then on the boundary of F)"
               if r["mu_critical"] not in (None, "0") else ""),
            f"  critical friction, interior reading: {_bound_value(r, 'mu_critical_interior')}: no fixed point is in "
            f"F itself exactly when mu <= it",
        ]
    lines.append(f"  mu_disk = {_bound_value(r, 'mu_disk')}: for mu above it every orientation is frictional "
                 f"and the part behaves like a disk")
    return "\n".join(lines)


def _cmd_frictional(args, out):
    mu = parse_mu_option(args.mu)
    cones = parse_theta(args.cones) if args.cones is not None else None
    fmt = check_plot_target(args.plot) if args.plot else None
    spec, hull, gamma = analyse(args.part)
    name = part_name(spec, hull)
    where = getattr(spec, "source", None) or args.part
    F = friction_set(hull, mu, where)
    report = frictional_report(name, F, mu)
    text = frictional_text(name, F, mu) + "\n"
    if getattr(args, "check", False):
        from ..mechanics.crosscheck import crosscheck_frictional

        rep = crosscheck_frictional(hull, F, mu)
        report["check"] = {"digits": rep.digits, "samples": rep.n_samples, "inconclusive": rep.n_inconclusive,
                           "lemma1_bound_checks": rep.n_bound_checks, "ok": rep.ok,
                           "disagreements": [str(d) for d in rep.disagreements]}
        text += (f"\ncross-check ({rep.digits}-digit mpmath, independent of the elimination): "
                 f"{rep.n_samples} samples, {rep.n_inconclusive} inconclusive, {rep.n_bound_checks} Lemma 1 "
                 f"bound checks: " + ("all agree" if rep.ok else f"{len(rep.disagreements)} DISAGREEMENTS: "
                                      + "; ".join(str(d) for d in rep.disagreements[:5])) + "\n")
    if cones is not None:
        theta, exact, note, asked_deg = cones
        if not exact:
            check_cones_robust(args.cones, asked_deg, F)
        frictional = F.contains(theta)
        report["cones"] = {"input": args.cones, "theta": str(theta), "theta_deg": theta.degrees(),
                           "exact_input": exact, "frictional": frictional}
        text += (f"\nat theta = {theta.degrees():.6f} deg ({theta}): "
                 + ("frictional (the segment joining the contacts lies inside both friction cones)"
                    if frictional else "not frictional") + "\n")
        if note:
            text += f"note: {note}\n"
    data = None
    if args.plot:
        from ..plotting import plot_friction_cones, plot_friction_map

        if cones is not None:
            data = output.render(plot_friction_cones, hull, cones[0], mu, format=fmt, F=F)
        else:
            data = output.render(plot_friction_map, hull, gamma, F, {}, format=fmt,
                                 title=f"{name}: frictional orientations F at \u03bc = {plot_mu(mu)}")
    if data is not None:
        atomic_write(args.plot, data)
        if not args.json:
            text += f"\n{output.written_line('plot', args.plot)}\n"
    out.write(json_text(report) if args.json else text)
    return 0


def _cmd_bounds(args, out):
    from ..mechanics import theorem3_bounds

    spec, hull, gamma = analyse(args.part)
    name = part_name(spec, hull)
    where = getattr(spec, "source", None) or args.part
    report = bounds_report(name, named(where, theorem3_bounds, hull, gamma))
    out.write(json_text(report) if args.json else bounds_text(report) + "\n")
    return 0


def register(sub):
    f = sub.add_parser("frictional", help="the frictional orientations F of a part at friction mu",
                       description="Compute the exact set F of frictional orientations: the orientations at which "
                                   "the open segment joining the two contacts lies strictly inside both friction "
                                   "cones of half-angle atan(mu) (the paper's equations (3) and (4)). F is a "
                                   "union of open intervals.")
    f.add_argument("part", metavar="PART", help="part file (JSON) or built-in part name")
    f.add_argument("--mu", metavar="MU", required=True, help=f"friction coefficient, {MU_HELP}")
    f.add_argument("--json", action="store_true", help="print JSON (docs/conventions.md fields) instead of a table")
    f.add_argument("--cones", metavar="THETA",
                   help="also decide one orientation: exactly as atan2(Y, X), or in degrees (a number; exact "
                        "for multiples of 45, otherwise a nearby exact orientation is used and reported); "
                        "with --plot, draw its friction cones (Figure 3)")
    f.add_argument("--plot", metavar="FILE",
                   help="write a plot: with --cones the contact configuration and its friction cones, "
                        "otherwise F over the zero-friction grasp function")
    f.add_argument("--check", action="store_true",
                   help="cross-check F independently: evaluate the friction-cone test with 50-digit mpmath "
                        "on both sides of every end-point and inside every gap, and check the Lemma 1 root "
                        "bound of every solved system (a trust check; it never changes the exact answer)")
    f.set_defaults(func=_cmd_frictional)

    b = sub.add_parser("bounds", help="the friction bounds of Theorem 3 (mu1, mu2, critical friction, mu_disk)",
                       description="Compute the exact friction bounds of Theorem 3 (section 3.3): mu1 = "
                                   "tan(alpha1), mu2 = tan(alpha2), the critical friction of Figure 13 and "
                                   "mu_disk, above which every orientation is frictional.")
    b.add_argument("part", metavar="PART", help="part file (JSON) or built-in part name")
    b.add_argument("--json", action="store_true", help="print JSON instead of text")
    b.set_defaults(func=_cmd_bounds)
