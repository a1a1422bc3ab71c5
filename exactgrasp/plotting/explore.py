"""The explorer page: one self-contained interactive HTML file (display only).

The page shows a part between the jaws, its diameter function d(theta), the
grasp function Gamma (Rao & Goldberg 1994, section 1.1, Figure 2), the
frictional orientations F (section 2), the friction grasp maps Gamma_d and
Gamma_n (section 3, Figures 8 and 11) and a plan run squeeze by squeeze
(sections 3.2 and 3.3, Figures 9 and 10), with a slider over precomputed
friction coefficients.  docs/explorer.md describes the page and its contract.

The page is a *consumer* of the library's JSON documents: every exact value
it shows (the tables) is read from the documents the command line prints
(``grasp --json``, ``frictional --json``, ``plan --json``, ...), embedded
verbatim, so page and command line cannot disagree.  Beside them the page
carries display geometry in floats (the outline, d(theta) samples, the
unwrapped segments of every map as :func:`~exactgrasp.plotting.grasp.gamma_segments`
draws them, plan traces computed exactly and then rounded); no decision is
taken on those floats.  Everything (style, script, data) is inline: the page
loads nothing from the network and works from a file.
"""
from __future__ import annotations

import html
import json
import math
import re

from .friction import frictional_spans
from .grasp import diameter_samples, gamma_segments, part_outline
from .planning import trace_orientations, trace_starts
from .style import PALETTE, clean

__all__ = ["FORMAT", "part_display", "map_display", "plan_display", "render_page"]

#: the "format" field of the embedded data (docs/explorer.md)
FORMAT = "exactgrasp-explorer/1"

_DIGITS = 6


def _r(v: float) -> float:
    """A float for display, to 6 significant digits (keeps the page small)."""
    return float(f"{float(v):.{_DIGITS}g}")


def _pts(points):
    return [[_r(x), _r(y)] for x, y in points]


def part_display(hull, gamma, samples: int = 721) -> dict:
    """The part's display geometry: its outline (closed, counter-clockwise),
    arcs and vertices as float points, d(theta) sampled at ``samples``
    equally spaced angles of [0, 360] and at the fixed points of Gamma's
    steps (the local minima of d), and the ramp spans (d constant)."""
    outline, arcs, vertices, _ = part_outline(hull, samples_per_arc=None if len(hull.boundary()) > 60 else 48)
    step = max(1, len(outline) // 6000)
    outline = outline[::step]
    grid = [360.0 * k / (samples - 1) for k in range(samples)]
    fixed = sorted({b.degrees() for b in gamma.fixed_points()})
    # arcs sampled finely: d of a disk is flat on the page, not the ripple of a 64-gon
    fine = 512 if sum(1 for item in hull.boundary() if item[0] != "vertex") <= 200 else 64
    d = diameter_samples(hull, grid, samples_per_arc=fine)
    dmin = diameter_samples(hull, fixed, samples_per_arc=fine) if fixed else []
    ramps = []
    for sg in gamma_segments(gamma):
        if sg.kind == "ramp":
            ramps.append([_r(sg.x0), _r(sg.x1)])
    return {
        "outline": _pts(outline),
        "arcs": [_pts(a[::max(1, len(a) // 48)] + [a[-1]]) for a in arcs[:400]],
        "vertices": _pts(vertices[:2000]),
        "d": {"theta": [_r(t) for t in grid], "value": [_r(v) for v in d]},
        "d_min": {"theta": [_r(t) for t in fixed], "value": [_r(v) for v in dmin]},
        "ramps": ramps,
    }


def map_display(fn) -> dict:
    """A step-ramp function as drawn: unwrapped segments
    ``[kind, x0, x1, y0, y1, closed_start, open_end]`` (kind 0 a step, 1 a
    ramp; degrees, see :func:`~exactgrasp.plotting.grasp.gamma_segments`)
    and the fixed points of its steps that lie on the drawn range."""
    segs = gamma_segments(fn)
    fixed = sorted({_r(sg.fixed) for sg in segs
                    if sg.fixed is not None and sg.x0 - 1e-9 <= sg.fixed <= sg.x1 + 1e-9})
    return {"segments": [[0 if sg.kind == "step" else 1, _r(sg.x0), _r(sg.x1), _r(sg.y0), _r(sg.y1),
                          bool(sg.closed_start), bool(sg.open_end)] for sg in segs],
            "fixed": fixed}


def f_display(F) -> list:
    """The open arcs of F as float spans of [0, 360] (display)."""
    return [[_r(lo), _r(hi)] for lo, hi in frictional_spans(F)]


def plan_display(result, starts=None) -> dict:
    """A feasible plan as drawn: the world orientation (degrees) of the part
    after each squeeze for a few exact starts (computed exactly through the
    plan's map, then rounded), and the state -- the set of possible
    orientations -- after each squeeze as float arcs and points."""
    if result is None or not result.feasible:
        return {}
    starts = trace_starts() if starts is None else starts
    actions = list(result.actions)
    traces = [[_r(o.degrees()) for o in trace_orientations(result.map, psi, actions)] for psi in starts]
    states = []
    for s in result.states:
        if getattr(s, "full", False):
            states.append({"arcs": [[0.0, 360.0]], "points": []})
            continue
        arcs = []
        for a, b in s.arcs:
            x0 = a.degrees()
            w = (b.degrees() - x0) % 360.0 or 360.0
            arcs.append([_r(x0), _r(w)])
        states.append({"arcs": arcs, "points": [_r(p.degrees()) for p in s.points]})
    return {"traces": traces, "states": states}


def _finite(obj):
    """``obj`` with every non-finite float (a display field of a huge part,
    say) as None: JSON has no infinity, and the browser's parser refuses it."""
    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    if isinstance(obj, dict):
        return {k: _finite(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_finite(v) for v in obj]
    return obj


def _json_for_script(obj) -> str:
    """JSON that is safe inside a ``<script>`` element (no ``<``, ``>`` or
    ``&`` characters: they are written as JSON escapes)."""
    text = json.dumps(_finite(obj), ensure_ascii=True, separators=(",", ":"), allow_nan=False)
    return text.replace("<", "\\u003c").replace(">", "\\u003e").replace("&", "\\u0026")


def render_page(data: dict) -> str:
    """The HTML page for the explorer ``data`` (docs/explorer.md, "Embedded
    data"): one string, every resource inline."""
    data = dict(data)
    data.setdefault("format", FORMAT)
    data.setdefault("palette", PALETTE)
    title = html.escape(clean(f"{data.get('part', 'part')} \u2014 exactgrasp explorer"))
    root = ";".join(f"--{role.replace('_', '-')}:{colour}" for role, colour in PALETTE.items())
    parts = {"TITLE": title, "ROOT": root, "CSS": _CSS, "DATA": _json_for_script(data), "JS": _JS}
    # one pass over the template: text put in (a part name in the data, say) is never scanned again
    return re.sub(r"@@([A-Z]+)@@", lambda m: parts[m.group(1)], _HTML)


_HTML = """<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<meta http-equiv="Content-Security-Policy" content="default-src 'none'; style-src 'unsafe-inline'; script-src 'unsafe-inline'; img-src data:">
<title>@@TITLE@@</title>
<style>:root{@@ROOT@@}
@@CSS@@</style>
</head>
<body>
<header>
  <div class="brand">exactgrasp <span>explorer</span></div>
  <h1 id="part-name"></h1>
  <p id="summary" class="summary"></p>
</header>
<section class="controls card">
  <label for="mu" class="mu-label">friction coefficient&nbsp;&mu; =&nbsp;<output id="mu-value"></output></label>
  <input type="range" id="mu" min="0" max="0" step="1" value="0" aria-label="friction coefficient">
  <div id="mu-ticks" class="ticks"></div>
  <div id="stats" class="stats"></div>
</section>
<main>
  <section class="card stage-card">
    <h2>The plan, squeeze by squeeze <small id="plan-caption"></small></h2>
    <div id="stages" class="stages"></div>
    <div class="player">
      <button id="play" type="button">&#9654; play</button>
      <button id="prev" type="button">&#8592; step</button>
      <button id="next" type="button">step &#8594;</button>
      <span id="step-label" class="step-label"></span>
    </div>
    <svg id="states" class="plot" role="img" aria-label="possible orientations after each squeeze"></svg>
  </section>
  <section class="card">
    <h2 id="map-title">Grasp function</h2>
    <svg id="map" class="plot square" role="img" aria-label="grasp map"></svg>
    <svg id="fstrip" class="plot strip" role="img" aria-label="frictional orientations"></svg>
    <div id="map-legend" class="legend"></div>
  </section>
  <section class="card">
    <h2 id="nmap-title">Non-deterministic friction &Gamma;<sub>n</sub></h2>
    <svg id="nmap" class="plot square" role="img" aria-label="non-deterministic grasp map"></svg>
    <div id="nmap-legend" class="legend"></div>
  </section>
  <section class="card wide">
    <h2>The part and its diameter function d(&theta;)</h2>
    <div class="row">
      <svg id="part" class="plot part" role="img" aria-label="the part between the jaws at theta = 0"></svg>
      <svg id="diameter" class="plot" role="img" aria-label="diameter function"></svg>
    </div>
    <div id="d-legend" class="legend"></div>
  </section>
  <section class="card wide tables">
    <div>
      <h2 id="pieces-title">Pieces</h2>
      <div class="scroll"><table id="pieces"><thead><tr><th>#</th><th>kind</th><th>start&deg;</th><th>end&deg;</th><th>fixed&deg;</th><th>start (exact)</th><th>end (exact)</th><th>fixed point (exact)</th></tr></thead><tbody></tbody></table></div>
    </div>
    <div>
      <h2 id="frictional-title">Frictional orientations F</h2>
      <div class="scroll"><table id="frictional"><thead><tr><th>#</th><th>start&deg;</th><th>end&deg;</th><th>start (exact)</th><th>end (exact)</th></tr></thead><tbody></tbody></table></div>
      <h2 id="plan-title">Plan</h2>
      <div class="scroll"><table id="plan"><thead><tr><th>squeeze</th><th>gripper&deg;</th><th>gripper angle (exact)</th></tr></thead><tbody></tbody></table></div>
      <p id="plan-note" class="note"></p>
    </div>
  </section>
</main>
<footer>Exact values from the exactgrasp library (Rao &amp; Goldberg 1994, <i>Friction and Part Curvature in Parallel-Jaw Grasping</i>); drawings in floats, for display. Angles in degrees, counter-clockwise; jaws parallel to the x-axis at &theta; = 0.</footer>
<script type="application/json" id="explorer-data">@@DATA@@</script>
<script>
@@JS@@
</script>
</body>
</html>
"""

_CSS = r"""
*{box-sizing:border-box}
body{margin:0;font:14px/1.45 system-ui,-apple-system,"Segoe UI",Roboto,"DejaVu Sans",sans-serif;color:var(--ink);background:#f4f6f9}
header{padding:22px 32px 8px}
.brand{font-size:12px;letter-spacing:.12em;text-transform:uppercase;color:#6b7280;font-weight:600}
.brand span{color:var(--step)}
h1{margin:2px 0 2px;font-size:26px;font-weight:700}
.summary{margin:0;color:#4b5563}
h2{font-size:15px;margin:0 0 8px;font-weight:650}
h2 small{font-weight:400;color:#6b7280;font-size:12.5px;margin-left:6px}
main{display:grid;grid-template-columns:1fr 1fr;gap:16px;padding:0 32px 24px;max-width:1500px}
.card{background:#fff;border-radius:12px;box-shadow:0 1px 2px rgba(16,24,40,.06),0 1px 3px rgba(16,24,40,.08);padding:16px 18px}
.wide{grid-column:1/-1}
.stage-card{grid-column:1/-1}
.controls{max-width:1436px;margin:10px 32px 16px;display:grid;grid-template-columns:auto 1fr;gap:6px 18px;align-items:center}
.mu-label{font-size:16px;font-weight:600;white-space:nowrap}
#mu-value{font-family:ui-monospace,"DejaVu Sans Mono",monospace;color:var(--step);font-size:18px}
#mu{width:100%;accent-color:var(--step)}
.ticks{grid-column:2;display:flex;justify-content:space-between;font:12px ui-monospace,"DejaVu Sans Mono",monospace;color:#6b7280;margin-top:-6px}
.ticks span{cursor:pointer}
.ticks span.on{color:var(--step);font-weight:700}
.stats{grid-column:1/-1;display:flex;flex-wrap:wrap;gap:10px;margin-top:6px}
.stat{background:#f4f6f9;border-radius:8px;padding:6px 12px;min-width:110px}
.stat b{display:block;font-size:17px}
.stat span{font-size:11.5px;color:#6b7280;letter-spacing:.02em}
svg.plot{width:100%;height:auto;display:block;overflow:visible}
svg text{font-family:system-ui,"DejaVu Sans",sans-serif}
.row{display:grid;grid-template-columns:minmax(220px,1fr) 2.2fr;gap:16px;align-items:center}
.stages{display:grid;grid-template-columns:repeat(auto-fit,minmax(150px,1fr));gap:8px}
.stages figure{margin:0;background:#fafbfc;border-radius:10px;padding:4px 4px 2px;text-align:center}
.stages svg.plot{overflow:hidden}
.stages figcaption{font-size:12px;color:#4b5563;font-variant-numeric:tabular-nums}
.player{display:flex;gap:8px;align-items:center;margin:10px 0 4px}
button{font:inherit;border:1px solid #d0d5dd;background:#fff;border-radius:8px;padding:4px 12px;cursor:pointer;color:var(--ink)}
button:hover{background:#f4f6f9}
button:disabled{opacity:.4;cursor:default}
.step-label{color:#4b5563;font-variant-numeric:tabular-nums}
.legend{display:flex;flex-wrap:wrap;gap:4px 14px;font-size:12px;color:#374151;margin-top:6px}
.legend i{display:inline-block;width:18px;height:0;border-top:3px solid;vertical-align:middle;margin-right:5px}
.legend i.band{height:10px;border:0;opacity:.5}
.legend i.dot{width:9px;height:9px;border-radius:50%;border:0}
.legend i.dia{width:8px;height:8px;border:0;transform:rotate(45deg)}
.tables{display:grid;grid-template-columns:1.5fr 1fr;gap:20px}
.scroll{max-height:420px;overflow:auto;border:1px solid #eef0f3;border-radius:8px;margin-bottom:12px}
table{border-collapse:collapse;width:100%;font-size:12.5px}
th{position:sticky;top:0;background:#f9fafb;text-align:left;font-weight:600;color:#4b5563;padding:5px 8px;border-bottom:1px solid #e5e7eb}
td{padding:4px 8px;border-bottom:1px solid #f1f3f5;vertical-align:top}
td.num{text-align:right;font-variant-numeric:tabular-nums;white-space:nowrap}
td.exact,td.start,td.end,td.fixed,td.action{font-family:ui-monospace,"DejaVu Sans Mono",monospace;font-size:11.5px;word-break:break-all}
tr.step td.kind{color:var(--step);font-weight:600}
tr.ramp td.kind{color:var(--ramp);font-weight:600}
tr.current td{background:#eef4fb}
.note{color:#4b5563;font-size:12.5px;margin:4px 0}
footer{padding:0 32px 28px;color:#6b7280;font-size:12px}
@media (max-width:900px){main,.tables,.row{grid-template-columns:1fr}main{padding:0 12px}.controls{margin:10px 12px}}
"""

_JS = r"""
"use strict";
(function () {
const D = JSON.parse(document.getElementById("explorer-data").textContent);
const C = D.palette;
const NS = "http://www.w3.org/2000/svg";
const $ = (id) => document.getElementById(id);
const E = D.entries;
const G = D.geometry;

function el(tag, attrs, parent) {
  const e = document.createElementNS(NS, tag);
  for (const k in attrs) e.setAttribute(k, attrs[k]);
  if (parent) parent.appendChild(e);
  return e;
}
function txt(tag, attrs, text, parent) { const e = el(tag, attrs, parent); e.textContent = text; return e; }
function clear(svg) { while (svg.firstChild) svg.removeChild(svg.firstChild); }
function fmt(v, n) { return (v === null || v === undefined) ? "" : Number(v).toFixed(n === undefined ? 4 : n); }
function period(deg) { return deg === 0 ? "any rotation" : (+deg.toFixed(4)) + "\u00b0"; }
function mod360(x) { return ((x % 360) + 360) % 360; }
function html(tag, text, cls) { const e = document.createElement(tag); if (text !== undefined) e.textContent = text; if (cls) e.className = cls; return e; }

/* ------------------------------------------------------------- axes */
function frame(svg, w, h, m, xr, yr) {
  svg.setAttribute("viewBox", `0 0 ${w} ${h}`);
  const X = (x) => m.l + (x - xr[0]) / (xr[1] - xr[0]) * (w - m.l - m.r);
  const Y = (y) => h - m.b - (y - yr[0]) / (yr[1] - yr[0]) * (h - m.t - m.b);
  return { X, Y, w, h, m, xr, yr };
}
function degreeGrid(svg, f, yticks, ylabel, xlabel) {
  const g = el("g", {}, svg);
  for (let x = 0; x <= 360; x += 45) {
    el("line", { x1: f.X(x), x2: f.X(x), y1: f.Y(f.yr[0]), y2: f.Y(f.yr[1]), stroke: C.grid, "stroke-width": x % 90 ? 0.5 : 0.9 }, g);
    if (x % 90 === 0) txt("text", { x: f.X(x), y: f.Y(f.yr[0]) + 15, "text-anchor": "middle", "font-size": 11, fill: "#374151" }, x + "\u00b0", g);
  }
  for (const y of yticks) {
    el("line", { x1: f.X(0), x2: f.X(360), y1: f.Y(y.v), y2: f.Y(y.v), stroke: C.grid, "stroke-width": y.major ? 0.9 : 0.5 }, g);
    if (y.label !== undefined) txt("text", { x: f.X(0) - 6, y: f.Y(y.v) + 4, "text-anchor": "end", "font-size": 11, fill: "#374151" }, y.label, g);
  }
  el("line", { x1: f.X(0), x2: f.X(360), y1: f.Y(f.yr[0]), y2: f.Y(f.yr[0]), stroke: "#4b5563", "stroke-width": 0.9 }, g);
  el("line", { x1: f.X(0), x2: f.X(0), y1: f.Y(f.yr[0]), y2: f.Y(f.yr[1]), stroke: "#4b5563", "stroke-width": 0.9 }, g);
  if (xlabel) txt("text", { x: (f.X(0) + f.X(360)) / 2, y: f.h - 4, "text-anchor": "middle", "font-size": 12, fill: C.ink }, xlabel, g);
  if (ylabel) txt("text", { x: 12, y: (f.Y(f.yr[0]) + f.Y(f.yr[1])) / 2, "text-anchor": "middle", "font-size": 12, fill: C.ink, transform: `rotate(-90 12 ${(f.Y(f.yr[0]) + f.Y(f.yr[1])) / 2})` }, ylabel, g);
}
function bands(svg, f, spans, colour, opacity) {
  for (const s of spans) el("rect", { x: f.X(s[0]), width: Math.max(0.5, f.X(s[1]) - f.X(s[0])), y: f.Y(f.yr[1]), height: f.Y(f.yr[0]) - f.Y(f.yr[1]), fill: colour, opacity: opacity }, svg);
}

/* ------------------------------------------------------------- maps */
function mapRange(maps) {
  let lo = 0, hi = 360;
  for (const m of maps) for (const s of m.segments) { lo = Math.min(lo, s[3], s[4]); hi = Math.max(hi, s[3], s[4]); }
  return [lo - 12, hi + 12];
}
function yticks(yr) {
  const t = [];
  for (let y = Math.ceil(yr[0] / 45) * 45; y <= yr[1]; y += 45) t.push({ v: y, major: y % 90 === 0, label: y % 90 === 0 ? y + "\u00b0" : undefined });
  return t;
}
function drawSegments(svg, f, m, colours, opts) {
  opts = opts || {};
  const g = el("g", {}, svg);
  const lw = opts.width || 2.4;
  const segs = m.segments;
  if (opts.connectors !== false) {
    for (let i = 0; i + 1 < segs.length; i++) {
      const a = segs[i], b = segs[i + 1];
      if (Math.abs(a[2] - b[1]) < 1e-9 && Math.abs(a[4] - b[3]) > 1e-9)
        el("line", { x1: f.X(a[2]), x2: f.X(a[2]), y1: f.Y(a[4]), y2: f.Y(b[3]), stroke: "#c7ccd4", "stroke-width": 0.9, "stroke-dasharray": "3 3" }, g);
    }
  }
  for (const s of segs) {
    const col = colours[s[0]];
    el("line", { x1: f.X(s[1]), x2: f.X(s[2]), y1: f.Y(s[3]), y2: f.Y(s[4]), stroke: col, "stroke-width": lw, opacity: opts.opacity || 1, "stroke-dasharray": opts.dash || "none" }, g);
  }
  if (opts.markers !== false && segs.length <= 400) {
    const r = segs.length > 120 ? 2.2 : 3.6;
    for (const s of segs) {
      const col = colours[s[0]];
      if (s[6]) el("circle", { cx: f.X(s[2]), cy: f.Y(s[4]), r: r, fill: "#fff", stroke: col, "stroke-width": 1.5 }, g);
      if (s[5]) el("circle", { cx: f.X(s[1]), cy: f.Y(s[3]), r: r, fill: col }, g);
    }
  }
  if (opts.fixed !== false) {
    const r = m.fixed.length > 120 ? 2.5 : 4.6;
    for (const x of m.fixed) el("rect", { x: f.X(x) - r, y: f.Y(x) - r, width: 2 * r, height: 2 * r, fill: C.min, stroke: "#fff", "stroke-width": 1, transform: `rotate(45 ${f.X(x)} ${f.Y(x)})` }, g);
  }
  return g;
}
function valuesAt(segs, xs) {
  const out = []; let k = 0; const n = segs.length;
  for (const x of xs) {
    while (k < n && !(x < segs[k][2] || (x === segs[k][2] && x === 360))) k++;
    if (k < n && segs[k][1] <= x) out.push(segs[k][0] === 0 ? segs[k][3] : x); else out.push(null);
  }
  return out;
}
function diagonal(svg, f) {
  el("line", { x1: f.X(0), y1: f.Y(0), x2: f.X(360), y2: f.Y(360), stroke: C.ink, "stroke-width": 1, "stroke-dasharray": "1.5 3" }, svg);
}
function legend(div, items) {
  div.innerHTML = "";
  for (const it of items) {
    const s = html("span");
    const i = html("i", undefined, it.cls || "");
    if (it.cls === "band" || it.cls === "dot" || it.cls === "dia") i.style.background = it.colour; else i.style.borderTopColor = it.colour;
    if (it.dash) i.style.borderTopStyle = "dotted";
    s.appendChild(i); s.appendChild(document.createTextNode(it.label)); div.appendChild(s);
  }
}

function drawMap(entry) {
  const svg = $("map"); clear(svg);
  const main = entry.display.map;
  const maps = [main]; if (entry.friction) maps.push(D.gamma0);
  const f = frame(svg, 420, 420, { l: 46, r: 10, t: 8, b: 34 }, [0, 360], mapRange(maps));
  bands(svg, f, entry.display.F, C.fric, 0.11);
  degreeGrid(svg, f, yticks(f.yr), "final orientation (unwrapped)", "initial orientation \u03b8");
  diagonal(svg, f);
  if (entry.friction) drawSegments(svg, f, D.gamma0, [C.gamma0, C.gamma0], { width: 1.8, dash: "1.5 3", markers: false, connectors: false, fixed: false });
  drawSegments(svg, f, main, [C.step, C.ramp]);
  const name = entry.friction ? "\u0393_d" : "\u0393";
  $("map-title").textContent = entry.friction ? `Deterministic friction \u0393_d (reading \u201c${D.reading}\u201d) at \u03bc = ${entry.mu}` : "Zero-friction grasp function \u0393";
  const items = [{ colour: C.step, label: name + ": step" }, { colour: C.ramp, label: name + ": ramp" }, { colour: C.min, label: "fixed point", cls: "dia" }, { colour: C.fric, label: "frictional orientations F", cls: "band" }];
  if (entry.friction) items.splice(2, 0, { colour: C.gamma0, label: "\u0393 (zero friction)", dash: true });
  legend($("map-legend"), items);
  // F strip
  const s = $("fstrip"); clear(s);
  const g = frame(s, 420, 34, { l: 46, r: 10, t: 6, b: 10 }, [0, 360], [-1, 1]);
  el("line", { x1: g.X(0), x2: g.X(360), y1: g.Y(0), y2: g.Y(0), stroke: C.grid, "stroke-width": 1.2 }, s);
  txt("text", { x: g.X(0) - 8, y: g.Y(0) + 4, "text-anchor": "end", "font-size": 12, fill: C.fric, "font-weight": 600 }, "F", s);
  for (const sp of entry.display.F) {
    el("line", { x1: g.X(sp[0]), x2: g.X(sp[1]), y1: g.Y(0), y2: g.Y(0), stroke: C.fric, "stroke-width": 7 }, s);
    for (const x of sp) if (x > 0 && x < 360) el("circle", { cx: g.X(x), cy: g.Y(0), r: 3.6, fill: "#fff", stroke: C.fric, "stroke-width": 1.5 }, s);
  }
  if (!entry.display.F.length) txt("text", { x: g.X(180), y: g.Y(0) - 5, "text-anchor": "middle", "font-size": 11, fill: "#6b7280" }, entry.friction ? "F is empty" : "no friction: F is empty", s);
}

function drawNmap(entry) {
  const svg = $("nmap"); clear(svg);
  const n = entry.display.nmap;
  if (!n) {
    const f = frame(svg, 420, 420, { l: 46, r: 10, t: 8, b: 34 }, [0, 360], [-12, 372]);
    degreeGrid(svg, f, yticks(f.yr), "final orientation (unwrapped)", "initial orientation \u03b8");
    diagonal(svg, f);
    drawSegments(svg, f, D.gamma0, [C.step, C.ramp]);
    txt("text", { x: f.X(180), y: f.Y(330), "text-anchor": "middle", "font-size": 13, fill: "#4b5563" }, "at \u03bc = 0 every model is \u0393", svg);
    $("nmap-title").textContent = "Non-deterministic friction \u0393_n";
    legend($("nmap-legend"), [{ colour: C.step, label: "\u0393: step" }, { colour: C.ramp, label: "\u0393: ramp" }]);
    return;
  }
  const f = frame(svg, 420, 420, { l: 46, r: 10, t: 8, b: 34 }, [0, 360], mapRange([n.upper, n.lower, D.gamma0]));
  bands(svg, f, entry.display.F, C.fric, 0.11);
  degreeGrid(svg, f, yticks(f.yr), "final orientation (unwrapped)", "initial orientation \u03b8");
  const xs = []; for (let k = 0; k <= 1440; k++) xs.push(k / 4);
  const hi = valuesAt(n.upper.segments, xs), lo = valuesAt(n.lower.segments, xs);
  let path = "", back = [];
  const flush = () => { if (back.length) { path += back.reverse().join(" ") + " Z "; back = []; } };
  for (let i = 0; i < xs.length; i++) {
    if (hi[i] === null || lo[i] === null) { flush(); continue; }
    const a = Math.max(hi[i], lo[i]), b = Math.min(hi[i], lo[i]);
    path += (back.length ? "L" : "M") + f.X(xs[i]).toFixed(1) + "," + f.Y(a).toFixed(1) + " ";
    back.push("L" + f.X(xs[i]).toFixed(1) + "," + f.Y(b).toFixed(1));
  }
  flush();
  if (path) el("path", { d: path, fill: C.band, opacity: 0.45, stroke: "none" }, svg);
  diagonal(svg, f);
  drawSegments(svg, f, D.gamma0, [C.gamma0, C.gamma0], { width: 1.6, dash: "1.5 3", markers: false, connectors: false, fixed: false });
  drawSegments(svg, f, n.upper, [C.upper, C.upper], { width: 4, opacity: 0.6, markers: false, fixed: false });
  drawSegments(svg, f, n.lower, [C.lower, C.lower], { width: 1.9, markers: false, fixed: false });
  $("nmap-title").textContent = `Non-deterministic friction \u0393_n (reading \u201c${D.nreading}\u201d) at \u03bc = ${entry.mu}`;
  legend($("nmap-legend"), [{ colour: C.upper, label: "\u0393\u2081 = max of the outcomes" }, { colour: C.lower, label: "\u0393\u2082 = min of the outcomes" },
    { colour: C.band, label: "outcomes lie in between", cls: "band" }, { colour: C.gamma0, label: "\u0393 (zero friction)", dash: true }, { colour: C.fric, label: "F", cls: "band" }]);
}

/* ------------------------------------------------------------- part, d */
const OUT = G.outline;
// the part's centre (the mean of its outline points) and its radius about it:
// the stages keep the part in the middle while it turns
const CEN = [0, 0]; for (const p of OUT) { CEN[0] += p[0] / OUT.length; CEN[1] += p[1] / OUT.length; }
let RADIUS = 0;
for (const p of OUT) { RADIUS = Math.max(RADIUS, Math.hypot(p[0] - CEN[0], p[1] - CEN[1])); }
RADIUS = RADIUS || 1;
function rot(pts, deg) {
  const t = deg * Math.PI / 180, c = Math.cos(t), s = Math.sin(t);
  return pts.map((p) => [c * p[0] - s * p[1], s * p[0] + c * p[1]]);
}
function poly(pts, f) { return pts.map((p) => f.X(p[0]).toFixed(2) + "," + f.Y(p[1]).toFixed(2)).join(" "); }

function drawPart() {
  const svg = $("part"); clear(svg);
  let xmin = Infinity, xmax = -Infinity, ymin = Infinity, ymax = -Infinity;
  for (const p of OUT) { xmin = Math.min(xmin, p[0]); xmax = Math.max(xmax, p[0]); ymin = Math.min(ymin, p[1]); ymax = Math.max(ymax, p[1]); }
  const half = Math.max(xmax - xmin, ymax - ymin) / 2 || 1, mx = (xmin + xmax) / 2, my = (ymin + ymax) / 2;
  const R = half * 1.45, th = 0.1 * half;
  const f = frame(svg, 300, 300, { l: 4, r: 4, t: 4, b: 4 }, [mx - R, mx + R], [my - R, my + R]);
  const xl = mx - R * 0.92, xr = mx + R * 0.92;
  el("rect", { x: f.X(xl), y: f.Y(ymax + th), width: f.X(xr) - f.X(xl), height: f.Y(ymax) - f.Y(ymax + th), fill: C.jaw }, svg);
  el("rect", { x: f.X(xl), y: f.Y(ymin), width: f.X(xr) - f.X(xl), height: f.Y(ymin - th) - f.Y(ymin), fill: C.jaw }, svg);
  el("polygon", { points: poly(OUT, f), fill: C.part_fill, stroke: C.part_edge, "stroke-width": 1.4, "stroke-linejoin": "round" }, svg);
  for (const a of G.arcs) el("polyline", { points: poly(a, f), fill: "none", stroke: C.arc, "stroke-width": 2.6, "stroke-linecap": "round" }, svg);
  if (G.vertices.length <= 200) for (const v of G.vertices) el("circle", { cx: f.X(v[0]), cy: f.Y(v[1]), r: 2.6, fill: C.ink }, svg);
  if (Math.abs(mx) <= R && Math.abs(my) <= R)  // the part frame's origin: the centre of rotation of theta
    el("path", { d: `M${f.X(0) - 6},${f.Y(0)}h12M${f.X(0)},${f.Y(0) - 6}v12`, stroke: C.ink, "stroke-width": 1, opacity: 0.6 }, svg);
  txt("text", { x: f.X(xl) + 4, y: f.Y(ymax + th) - 4, "font-size": 11, fill: C.jaw }, "jaw", svg);
  txt("text", { x: f.X(xl) + 4, y: f.Y(ymin - th) + 13, "font-size": 11, fill: C.jaw }, "jaw", svg);
  const d = ymax - ymin, ax = f.X(xmax) + 0.1 * (f.X(xr) - f.X(xmax));
  el("path", { d: `M${ax},${f.Y(ymax)}V${f.Y(ymin)}M${ax - 3},${f.Y(ymax) + 5}L${ax},${f.Y(ymax)}L${ax + 3},${f.Y(ymax) + 5}M${ax - 3},${f.Y(ymin) - 5}L${ax},${f.Y(ymin)}L${ax + 3},${f.Y(ymin) - 5}`, stroke: C.ink, fill: "none", "stroke-width": 0.9 }, svg);
  const ly = (f.Y(ymax) + f.Y(ymin)) / 2;
  txt("text", { x: ax + 13, y: ly, "font-size": 11, fill: C.ink, "text-anchor": "middle", transform: `rotate(90 ${ax + 13} ${ly})` }, "d = " + (+d.toPrecision(4)), svg);
  txt("text", { x: f.w / 2, y: f.h - 2, "text-anchor": "middle", "font-size": 11, fill: "#4b5563" }, "at \u03b8 = 0\u00b0 between the jaws", svg);
}

function drawDiameter(entry) {
  const svg = $("diameter"); clear(svg);
  const th = G.d.theta, v = G.d.value;
  let lo = Math.min.apply(null, v), hi = Math.max.apply(null, v);
  // a flat d (a disk) is drawn flat: the window is at least 5% of d
  const span = Math.max(hi - lo, 0.05 * Math.abs(hi), 1e-300);
  const yr = [lo - 0.12 * span, hi + 0.15 * span];
  const f = frame(svg, 640, 280, { l: 54, r: 10, t: 8, b: 34 }, [0, 360], yr);
  bands(svg, f, G.ramps, C.ramp, 0.08);
  bands(svg, f, entry.display.F, C.fric, 0.12);
  const ticks = []; const stepv = niceStep(yr[1] - yr[0]);
  for (let y = Math.ceil(yr[0] / stepv) * stepv; y <= yr[1]; y += stepv) ticks.push({ v: y, major: true, label: +y.toPrecision(4) + "" });
  degreeGrid(svg, f, ticks, "jaw distance d(\u03b8)", "orientation \u03b8 of the part");
  el("polyline", { points: th.map((t, i) => f.X(t).toFixed(2) + "," + f.Y(v[i]).toFixed(2)).join(" "), fill: "none", stroke: C.step, "stroke-width": 2 }, svg);
  const m = G.d_min;
  if (m.theta.length <= 400) for (let i = 0; i < m.theta.length; i++) {
    const x = f.X(m.theta[i]), y = f.Y(m.value[i]);
    el("path", { d: `M${x - 5},${y - 4}L${x + 5},${y - 4}L${x},${y + 5}Z`, fill: C.min, stroke: "#fff", "stroke-width": 0.8 }, svg);
  }
  legend($("d-legend"), [{ colour: C.step, label: "d(\u03b8), period 180\u00b0" }, { colour: C.min, label: "local minimum (fixed point of \u0393)", cls: "dot" },
    { colour: C.ramp, label: "ramp (d constant)", cls: "band" }, { colour: C.fric, label: "frictional orientations F at this \u03bc", cls: "band" }]);
}
function niceStep(r) { const p = Math.pow(10, Math.floor(Math.log10(r / 4))); const q = r / 4 / p; return (q < 1.5 ? 1 : q < 3.5 ? 2 : q < 7.5 ? 5 : 10) * p; }

/* ------------------------------------------------------------- tables */
function fillTable(id, rows) {
  const tb = $(id).tBodies[0]; tb.innerHTML = "";
  for (const r of rows) tb.appendChild(r);
}
function row(cells, cls) {
  const tr = html("tr", undefined, cls || "");
  for (const c of cells) { const td = html("td", c[0] === null || c[0] === undefined ? "" : String(c[0]), c[1] || ""); tr.appendChild(td); }
  return tr;
}
function tables(entry) {
  const g = entry.documents.grasp;
  fillTable("pieces", g.pieces.map((p, i) => row([[i + 1, "num"], [p.kind, "kind"], [fmt(p.start_deg), "num"], [fmt(p.end_deg), "num"], [fmt(p.fixed_deg), "num"],
    [p.start, "start"], [p.end, "end"], [p.fixed === null ? "" : p.fixed, "fixed"]], p.kind)));
  $("pieces-title").textContent = (entry.friction ? `Pieces of \u0393_d (reading \u201c${g.reading}\u201d) at \u03bc = ${g.mu}` : "Pieces of \u0393 (zero friction)") + ` \u2014 ${g.pieces.length} piece${g.pieces.length === 1 ? "" : "s"}, period ${period(g.period_deg)}`;
  const F = entry.documents.frictional;
  if (F.full) fillTable("frictional", [row([["all", "num"], ["0", "num"], ["360", "num"], ["the whole circle", "start"], ["", "end"]], "full")]);
  else if (!F.intervals.length) fillTable("frictional", [row([["none", "num"], ["", "num"], ["", "num"], [F.mu === "0" ? "no friction: F is empty" : "F is empty", "note"], ["", ""]], "empty")]);
  else fillTable("frictional", F.intervals.map((iv, i) => row([[i + 1, "num"], [fmt(iv.start_deg), "num"], [fmt(iv.end_deg), "num"], [iv.start, "start"], [iv.end, "end"]])));
  $("frictional-title").textContent = `Frictional orientations F at \u03bc = ${F.mu}` + (F.full ? " \u2014 all of S\u00b9" : ` \u2014 ${F.intervals.length} open arc${F.intervals.length === 1 ? "" : "s"}`);
  const P = entry.documents.plan;
  if (!P) { fillTable("plan", []); $("plan-note").textContent = "No plan was computed (run explore with --plan)."; $("plan-title").textContent = "Plan"; return; }
  if (!P.feasible) {
    fillTable("plan", []);
    $("plan-note").textContent = "No plan: " + P.reason;
  } else {
    fillTable("plan", P.actions.map((a, i) => row([[i + 1, "num"], [fmt(P.actions_deg[i]), "num action-deg"], [a, "action"]])));
    $("plan-note").textContent = `Every start (up to measure zero) ends at ${fmt(P.final_deg)}\u00b0 = ${P.final} modulo ${P.period_deg}\u00b0; ${P.optimal ? "optimal: " : ""}${P.optimality}` + (P.verified ? "; verified exactly." : ".");
  }
  $("plan-title").textContent = P.feasible ? `Plan at \u03bc = ${entry.mu}: ${P.length} squeeze${P.length === 1 ? "" : "s"} (${P.model}${P.reading ? ", " + P.reading : ""})` : `Plan at \u03bc = ${entry.mu}`;
}
function stats(entry) {
  const div = $("stats"); div.innerHTML = "";
  const g = entry.documents.grasp, F = entry.documents.frictional, P = entry.documents.plan;
  const steps = g.pieces.filter((p) => p.kind === "step").length;
  let meas = 0; for (const s of entry.display.F) meas += s[1] - s[0];
  const cards = [[steps, "steps"], [g.pieces.length - steps, "ramps"], [period(g.period_deg), "period"], [(F.full ? 100 : meas / 3.6).toFixed(1) + "%", "frictional"]];
  if (P) cards.push([P.feasible ? P.length : "none", "plan squeezes"]);
  if (D.bounds && D.bounds.mu1 !== undefined && D.bounds.mu1 !== null) cards.push([D.bounds.mu1, "\u03bc\u2081 (Thm 3)"]);
  if (D.bounds && D.bounds.mu2 !== undefined && D.bounds.mu2 !== null) cards.push([D.bounds.mu2, "\u03bc\u2082 (Thm 3)"]);
  for (const c of cards) { const s = html("div", undefined, "stat"); s.appendChild(html("b", String(c[0]))); s.appendChild(html("span", c[1])); div.appendChild(s); }
}

/* ------------------------------------------------------------- plan animation */
const anim = { entry: null, step: 0, t: 0, playing: false, last: 0, svgs: [] };
const STEP_MS = 1900;
function delta(a, b) { let d = mod360(b - a); if (d > 180) d -= 360; return d; }
function extent(pts, phi) {
  const t = phi * Math.PI / 180, nx = -Math.sin(t), ny = Math.cos(t);
  let lo = Infinity, hi = -Infinity; for (const p of pts) { const h = p[0] * nx + p[1] * ny; lo = Math.min(lo, h); hi = Math.max(hi, h); }
  return [lo, hi];
}
function setupStages(entry) {
  const box = $("stages"); box.innerHTML = ""; anim.svgs = [];
  const pd = entry.display.plan, P = entry.documents.plan;
  const ok = P && P.feasible && pd && pd.traces;
  $("play").disabled = $("prev").disabled = $("next").disabled = !ok;
  if (!ok) {
    const p = html("p", P ? (P.feasible ? "" : "No plan at this \u03bc: " + P.reason) : "Run explore with --plan to see a plan animated here.", "note");
    box.appendChild(p); clear($("states")); $("states").style.display = "none";
    $("step-label").textContent = ""; $("plan-caption").textContent = "";
    return false;
  }
  $("states").style.display = "";
  $("plan-caption").textContent = `${P.length} squeeze${P.length === 1 ? "" : "s"} orient every start (world frame; the jaws turn to each gripper angle and close)`;
  for (let k = 0; k < pd.traces.length; k++) {
    const fig = html("figure"); const svg = el("svg", { class: "plot", role: "img" }); fig.appendChild(svg);
    const cap = html("figcaption"); fig.appendChild(cap); box.appendChild(fig); anim.svgs.push({ svg, cap, k });
  }
  return true;
}
function drawStage(o, entry, step, t) {
  const pd = entry.display.plan, P = entry.documents.plan, tr = pd.traces[o.k];
  const svg = o.svg; clear(svg);
  const R = RADIUS * 1.3;
  const f = frame(svg, 200, 200, { l: 2, r: 2, t: 2, b: 2 }, [-R, R], [-R, R]);
  el("circle", { cx: f.X(0), cy: f.Y(0), r: f.X(RADIUS * 1.02) - f.X(0), fill: "none", stroke: "#eceff3", "stroke-width": 1 }, svg);
  let psi, phi = null, gap = 0;
  const n = P.actions_deg.length;
  if (step >= n) { psi = tr[n]; phi = P.actions_deg[n - 1]; t = 1; }
  else {
    phi = P.actions_deg[step];
    const a = tr[step], b = tr[step + 1];
    const u = Math.min(1, Math.max(0, (t - 0.3) / 0.55));
    const ease = u * u * (3 - 2 * u);
    psi = a + delta(a, b) * ease;
    gap = t < 0.3 ? (1 - t / 0.3) : 0;
  }
  const c = rot([CEN], psi)[0];
  const pts = rot(OUT, psi).map((p) => [p[0] - c[0], p[1] - c[1]]);
  const th = phi * Math.PI / 180, cx = Math.cos(th), cy = Math.sin(th), nx = -cy, ny = cx;
  const e = extent(pts, phi);
  const open = gap * 0.55 * RADIUS;
  for (const [h, sgn] of [[e[1] + open, 1], [e[0] - open, -1]]) {
    const w = 0.07 * RADIUS;
    const L = RADIUS * 1.25, a0 = [nx * h - cx * L, ny * h - cy * L], a1 = [nx * h + cx * L, ny * h + cy * L];
    const b0 = [a0[0] + nx * w * sgn, a0[1] + ny * w * sgn], b1 = [a1[0] + nx * w * sgn, a1[1] + ny * w * sgn];
    el("polygon", { points: poly([a0, a1, b1, b0], f), fill: C.jaw }, svg);
  }
  el("polygon", { points: poly(pts, f), fill: C.part_fill, stroke: C.part_edge, "stroke-width": 1.2, "stroke-linejoin": "round" }, svg);
  // a mark: the part's own x-axis, so its orientation can be read
  const m = rot([[0, 0], [RADIUS * 0.55, 0]], psi).map((p) => [p[0] - c[0], p[1] - c[1]]);
  el("line", { x1: f.X(m[0][0]), y1: f.Y(m[0][1]), x2: f.X(m[1][0]), y2: f.Y(m[1][1]), stroke: C.contact, "stroke-width": 1.6, "stroke-linecap": "round" }, svg);
  el("circle", { cx: f.X(m[0][0]), cy: f.Y(m[0][1]), r: 1.8, fill: C.ink }, svg);
  o.cap.textContent = step >= n ? `end: ${fmt(mod360(tr[n]), 2)}\u00b0` : `start ${fmt(mod360(tr[0]), 2)}\u00b0 \u2192 ${fmt(mod360(psi), 2)}\u00b0`;
}
function drawStates(entry, step) {
  const svg = $("states"); clear(svg);
  const pd = entry.display.plan, P = entry.documents.plan, n = pd.states.length;
  const h = 26 + 22 * (n + 1);
  const f = frame(svg, 900, h, { l: 92, r: 12, t: 6, b: 26 }, [0, 360], [-(n + 0.6), 0.6]);
  degreeGrid(svg, f, [], "", "");
  const label = (j) => j === 0 ? "any start" : `after ${j}`;
  for (let j = 0; j <= n; j++) {
    const y = f.Y(-j), on = j === Math.min(step + (anim.t > 0.85 ? 1 : 0), n);
    if (on) el("rect", { x: f.X(0), y: y - 10, width: f.X(360) - f.X(0), height: 20, fill: "#eef4fb" }, svg);
    txt("text", { x: f.X(0) - 8, y: y + 4, "text-anchor": "end", "font-size": 11.5, fill: on ? C.step : "#4b5563", "font-weight": on ? 700 : 400 }, label(j), svg);
    if (j === 0) { el("line", { x1: f.X(0), x2: f.X(360), y1: y, y2: y, stroke: C.upper, "stroke-width": 7, opacity: 0.85 }, svg); continue; }
    const s = pd.states[j - 1];
    for (const a of s.arcs) {
      const x0 = a[0], w = a[1];
      for (const [p, q] of [[x0, Math.min(x0 + w, 360)], [0, Math.max(0, x0 + w - 360)]]) if (q > p) el("line", { x1: f.X(p), x2: f.X(q), y1: y, y2: y, stroke: C.upper, "stroke-width": 7, opacity: 0.85 }, svg);
    }
    for (const p of s.points) el("circle", { cx: f.X(p), cy: y, r: 4.2, fill: C.fric, stroke: "#fff", "stroke-width": 1 }, svg);
  }
  txt("text", { x: (f.X(0) + f.X(360)) / 2, y: h - 2, "text-anchor": "middle", "font-size": 11.5, fill: "#4b5563" }, "possible world orientations of the part (bars: arcs of starts, dots: single orientations)", svg);
  const lab = $("step-label");
  const k = Math.min(step, P.actions_deg.length);
  lab.textContent = k >= P.actions_deg.length ? `done: every start ends at ${fmt(P.final_deg)}\u00b0 (mod ${P.period_deg}\u00b0)` : `squeeze ${k + 1} of ${P.actions_deg.length}: gripper at ${fmt(P.actions_deg[k])}\u00b0 = ${P.actions[k]}`;
  for (const tr of $("plan").tBodies[0].rows) tr.classList.remove("current");
  const r = $("plan").tBodies[0].rows[k]; if (r) r.classList.add("current");
}
function render() {
  const e = anim.entry; if (!e || !anim.svgs.length) return;
  for (const o of anim.svgs) drawStage(o, e, anim.step, anim.t);
  drawStates(e, anim.step);
}
function tick(now) {
  if (!anim.playing) return;
  const dt = anim.last ? now - anim.last : 0; anim.last = now;
  anim.t += dt / STEP_MS;
  const n = anim.entry.documents.plan.actions_deg.length;
  if (anim.t >= 1) { anim.t = 0; anim.step++; if (anim.step > n) { anim.step = 0; } }
  render();
  requestAnimationFrame(tick);
}
function play(on) {
  anim.playing = on; anim.last = 0; $("play").innerHTML = on ? "&#10074;&#10074; pause" : "&#9654; play";
  if (on) requestAnimationFrame(tick);
}
$("play").addEventListener("click", () => play(!anim.playing));
$("next").addEventListener("click", () => { play(false); const n = anim.entry.documents.plan.actions_deg.length; anim.step = Math.min(n, anim.step + (anim.t > 0 ? 1 : 1)); anim.t = 0; render(); });
$("prev").addEventListener("click", () => { play(false); anim.step = Math.max(0, anim.step - 1); anim.t = 0; render(); });

/* ------------------------------------------------------------- the slider */
function show(i) {
  const e = E[i];
  $("mu-value").textContent = e.mu;
  $("mu").setAttribute("aria-valuetext", "mu = " + e.mu);
  for (const s of $("mu-ticks").children) s.classList.toggle("on", +s.dataset.index === i);
  drawMap(e); drawNmap(e); drawDiameter(e); tables(e); stats(e);
  const was = anim.playing; play(false);
  anim.entry = e; anim.step = 0; anim.t = 0;
  if (setupStages(e)) { render(); if (was || !anim.started) { anim.started = true; play(!window.matchMedia || !window.matchMedia("(prefers-reduced-motion: reduce)").matches); } }
}
function init() {
  $("part-name").textContent = D.part;
  document.title = D.part + " \u2014 exactgrasp explorer";
  const g0 = E[0].documents.grasp;
  $("summary").textContent = D.summary || "";
  const s = $("mu");
  s.max = String(E.length - 1);
  const ticks = $("mu-ticks");
  E.forEach((e, i) => { const t = html("span", e.mu); t.dataset.index = i; t.addEventListener("click", () => { s.value = String(i); show(i); }); ticks.appendChild(t); });
  s.addEventListener("input", () => show(+s.value));
  s.addEventListener("change", () => show(+s.value));
  drawPart();
  show(+s.value || 0);
}
init();
})();
"""
