"""Summary plots of a sweep (display only; docs/sweep.md).

Left: the distribution of plan lengths (``plan`` rows with a plan), one bar
group per mu -- the paper's plans have at most a handful of squeezes for
small polygons (section 3.2), and friction lengthens or forbids them
(section 3.3).  Right: the Theorem 3 bounds of every part (``bounds`` rows),
mu1 = tan(alpha1) against mu2 = tan(alpha2), with the diagonal: the gap
between the two is where Theorem 3 does not decide.  Values come from the
rows' ``result`` documents; floats are for display.
"""
from __future__ import annotations

import json
from collections import Counter

__all__ = ["plot_sweep", "sweep_statistics"]

_INK = "#1f2933"
_COLORS = ("#1f5fa8", "#d1495b", "#2a9d55", "#e07a1f", "#6b4c9a", "#3a8fb7", "#9c6644", "#555555")


def _frac_key(mu: str):
    from fractions import Fraction

    return Fraction(mu)


def sweep_statistics(rows) -> dict:
    """Plan lengths by mu ({mu: Counter(length)}), infeasible counts by mu,
    the (mu1, mu2) float pairs of the bounds rows (one per part), the mu1 of
    parts whose mu2 is "none" (alpha2 >= 90 deg), and the number of parts
    without a finite positive mu1 ("no_pair")."""
    lengths, none = {}, Counter()
    pairs, seen, no_pair, no_mu2 = [], set(), 0, []
    for r in rows:
        if r["status"] != "ok":
            continue
        doc = json.loads(r["result"])
        if r["task"] == "plan":
            if doc.get("feasible"):
                lengths.setdefault(r["mu"], Counter())[doc["length"]] += 1
            else:
                none[r["mu"]] += 1
        elif r["task"] == "bounds" and r["part"] not in seen:
            seen.add(r["part"])
            m1, m2 = doc.get("mu1_float"), doc.get("mu2_float")
            if m1 is not None and m1 > 0 and doc.get("mu2") == "none":
                no_mu2.append(m1)  # alpha2 >= 90 deg: statement 2 of Theorem 3 never applies
            elif m1 is None or m2 is None or m1 <= 0 or m2 <= 0:
                no_pair += 1
            else:
                pairs.append((m1, m2))
    return {"lengths": lengths, "infeasible": dict(none), "pairs": pairs, "no_mu2": no_mu2, "no_pair": no_pair}


def plot_sweep(rows, path, title="sweep", format=None):
    """Write the two summary panels for ``rows`` (dicts of a sweep's table)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    st = sweep_statistics(rows)
    fig = Figure(figsize=(12, 5), dpi=110)
    FigureCanvasAgg(fig)
    ax, bx = fig.subplots(1, 2)
    mus = sorted(set(st["lengths"]) | set(st["infeasible"]), key=_frac_key)
    all_lengths = sorted({k for c in st["lengths"].values() for k in c})
    if mus and all_lengths:
        width = 0.8 / len(mus)
        for i, mu in enumerate(mus):
            c = st["lengths"].get(mu, Counter())
            xs = [k - 0.4 + width * (i + 0.5) for k in all_lengths]
            label = f"\u03bc = {mu}" + (f" ({st['infeasible'][mu]} without a plan)" if st["infeasible"].get(mu) else "")
            ax.bar(xs, [c.get(k, 0) for k in all_lengths], width=width * 0.92, color=_COLORS[i % len(_COLORS)],
                   label=label)
        ax.set_xticks(all_lengths)
        ax.legend(frameon=False, fontsize=9)
    else:
        ax.text(0.5, 0.5, "no plan rows", ha="center", va="center", transform=ax.transAxes, color=_INK)
    ax.set_xlabel("plan length (squeezes)")
    ax.set_ylabel("parts")
    ax.set_title("plan lengths (zero friction at \u03bc = 0, deterministic \u201cpath\u201d otherwise)", fontsize=10)
    if st["pairs"] or st["no_mu2"]:
        xs, ys = zip(*st["pairs"]) if st["pairs"] else ((), ())
        pos = [v for v in tuple(xs) + tuple(ys) + tuple(st["no_mu2"]) if v > 0]
        lo, hi = (min(pos) / 1.5, max(pos) * 1.5) if pos else (0.1, 10.0)
        if xs:
            bx.scatter(xs, ys, s=14, color=_COLORS[0], alpha=0.7, edgecolors="none", label="one part")
        if st["no_mu2"]:  # no finite mu2: drawn on the top edge
            hi *= 1.6
            bx.scatter(st["no_mu2"], [hi / 1.15] * len(st["no_mu2"]), s=22, marker="^", facecolors="none",
                       edgecolors=_COLORS[1], linewidths=0.9,
                       label=f"\u03bc\u2082 none (\u03b1\u2082 \u2265 90\u00b0): {len(st['no_mu2'])} parts, at the top")
        bx.plot([lo, hi], [lo, hi], linestyle=":", color=_INK, linewidth=1, label="\u03bc\u2081 = \u03bc\u2082")
        bx.set_xscale("log")
        bx.set_yscale("log")
        bx.set_xlim(lo, hi)
        bx.set_ylim(lo, hi)
        bx.legend(frameon=False, fontsize=9, loc="upper left")
    else:
        bx.text(0.5, 0.5, "no bounds rows with finite \u03bc\u2081, \u03bc\u2082", ha="center", va="center",
                transform=bx.transAxes, color=_INK)
    note = f" ({st['no_pair']} parts without a finite positive \u03bc\u2081 left out)" if st["no_pair"] else ""
    bx.set_xlabel("\u03bc\u2081 = tan \u03b1\u2081 (a plan exists below it, Theorem 3)")
    bx.set_ylabel("\u03bc\u2082 = tan \u03b1\u2082 (no plan at or above it)")
    bx.set_title("Theorem 3 bounds per part" + note, fontsize=10)
    for a in (ax, bx):
        for side in ("top", "right"):
            a.spines[side].set_visible(False)
        a.grid(color="#e5e7eb", linewidth=0.6)
        a.set_axisbelow(True)
    fig.suptitle(title, fontsize=12.5, fontweight="bold", color=_INK)
    fig.tight_layout()
    fig.savefig(path, format=format)
