"""``exactgrasp explore``: the page, tested in a real headless Chromium.

The page is written by the command line, loaded from file:// in the system's
Chromium (driven by playwright) with every network request routed to a
failure, and checked against the library: after moving the slider the
tables must hold exactly the strings the library's JSON documents hold
(computed here through the library: grasp_function, frictional_orientations,
deterministic_map, plan), the screenshot must not be blank, and no script
error, console error or network request may occur.  The embedded documents
must equal what ``grasp --json``, ``frictional --json`` and ``plan --json``
print.  Bad input gets one line and exit 2 and writes no page.
"""
from __future__ import annotations

import io
import json
import os
import random
import re
import shutil
from fractions import Fraction
from pathlib import Path

import pytest

from exactgrasp import convex_hull, grasp_function
from exactgrasp.cli.friction import frictional_report
from exactgrasp.cli.grasp import grasp_report
from exactgrasp.cli.plan import explain_infeasible, plan_report
from exactgrasp.mechanics import deterministic_map, frictional_orientations
from exactgrasp.parts.builtin import load_builtin
from exactgrasp.parts.loader import part_from_dict
from exactgrasp.planning import plan

from support import assert_one_line_error, run

CHROMIUM = os.environ.get("EXACTGRASP_CHROMIUM", "/usr/bin/chromium")
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync"]


# ------------------------------------------------------------------ helpers

def embedded(path) -> dict:
    text = Path(path).read_text(encoding="utf-8")
    m = re.search(r'<script type="application/json" id="explorer-data">(.*?)</script>', text, re.S)
    assert m, "the page has no embedded data"
    return json.loads(m.group(1))


def expected(hull, gamma, mu, reading="path", with_plan=True):
    """The documents for one mu, through the library (not through the page)."""
    name = hull.name
    F = frictional_orientations(hull, mu)
    if mu == 0:
        fn, model, r = gamma, "zero", None
        g = grasp_report(name, gamma)
    else:
        fn, model, r = deterministic_map(gamma, F, reading), "deterministic", reading
        g = grasp_report(name, fn, model, reading, mu)
    out = {"grasp": g, "frictional": frictional_report(name, F, mu)}
    if with_plan:
        out["plan"] = plan_report(name, explain_infeasible(plan(fn), model, gamma), model, r, None if mu == 0 else mu)
    return out


@pytest.fixture(scope="module")
def browser():
    sync_api = pytest.importorskip("playwright.sync_api")
    if not shutil.which(CHROMIUM) and not os.path.exists(CHROMIUM):
        pytest.skip(f"no Chromium at {CHROMIUM} (.ci/run installs Debian's chromium)")
    with sync_api.sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=ARGS)
        yield b
        b.close()


class Page:
    """A loaded page with its console errors, page errors and network requests recorded."""

    def __init__(self, browser, path, width=1400, height=1000):
        self.ctx = browser.new_context(viewport={"width": width, "height": height})
        self.errors, self.requests = [], []
        self.ctx.route("**/*", self._route)
        self.page = self.ctx.new_page()
        self.page.on("console", lambda m: self.errors.append(f"console {m.type}: {m.text}")
                     if m.type in ("error", "warning") else None)
        self.page.on("pageerror", lambda e: self.errors.append(f"page error: {e}"))
        self.page.on("requestfailed", lambda r: self.errors.append(f"request failed: {r.url}"))
        self.page.goto(Path(path).resolve().as_uri())
        self.page.wait_for_selector("#pieces tbody tr")

    def _route(self, route):
        url = route.request.url
        if url.startswith("file://"):
            route.continue_()
        else:
            self.requests.append(url)
            route.abort()

    def close(self):
        self.ctx.close()

    def set_mu(self, index):
        self.page.locator("#mu").fill(str(index))

    def cells(self, table, cls):
        return self.page.eval_on_selector_all(f"#{table} tbody tr td.{cls}", "tds => tds.map(td => td.textContent)")

    def check_tables(self, docs):
        g = docs["grasp"]["pieces"]
        assert self.cells("pieces", "start") == [p["start"] for p in g]
        assert self.cells("pieces", "end") == [p["end"] for p in g]
        assert self.cells("pieces", "fixed") == [p["fixed"] or "" for p in g]
        assert self.cells("pieces", "kind") == [p["kind"] for p in g]
        F = docs["frictional"]
        if F["full"]:
            assert self.page.locator("#frictional tbody tr.full").count() == 1
        else:
            assert self.cells("frictional", "start") == [iv["start"] for iv in F["intervals"]]
            assert self.cells("frictional", "end") == [iv["end"] for iv in F["intervals"]]
        if "plan" in docs:
            P = docs["plan"]
            assert self.cells("plan", "action") == (P["actions"] if P["feasible"] else [])
            if not P["feasible"]:
                assert P["reason"] in self.page.locator("#plan-note").text_content()


def write_page(capsys, tmp_path, part, *opts, name="page.html"):
    out = tmp_path / name
    code, o, e = run(capsys, "explore", str(part), *opts, "-o", str(out))
    assert code == 0, e
    assert out.exists() and "page written to" in o
    return out


def pixel_variance(png: bytes) -> float:
    from PIL import Image, ImageStat

    img = Image.open(io.BytesIO(png)).convert("L")
    return ImageStat.Stat(img).var[0]


# ------------------------------------------------------------------ browser tests

def test_triangle_page_slider_tables_and_plan(browser, tmp_path, capsys):
    mus = [Fraction(0), Fraction(1, 10), Fraction(1, 4), Fraction(1)]
    out = write_page(capsys, tmp_path, "triangle", "--mu", "1/4,0,0.1,1", "--plan")
    hull = convex_hull(load_builtin("triangle"))
    gamma = grasp_function(hull)
    pg = Page(browser, out)
    try:
        slider = pg.page.locator("input[type=range]#mu")
        assert slider.count() == 1
        assert slider.get_attribute("min") == "0" and slider.get_attribute("max") == str(len(mus) - 1)
        # the page opens at the first (smallest) mu: the zero-friction Gamma
        assert pg.page.locator("#mu-value").text_content() == "0"
        for i in [2, 1, 3, 0]:
            pg.set_mu(i)
            assert pg.page.locator("#mu-value").text_content() == str(mus[i])
            pg.check_tables(expected(hull, gamma, mus[i]))
        # the keyboard moves the slider too
        pg.page.locator("#mu").focus()
        pg.page.keyboard.press("ArrowRight")
        assert pg.page.locator("#mu-value").text_content() == "1/10"
        pg.check_tables(expected(hull, gamma, mus[1]))
        # a plan: stepping moves the label and highlights the squeeze's row
        pg.set_mu(2)
        pg.page.locator("#play").click()          # pause the animation
        label0 = pg.page.locator("#step-label").text_content()
        pg.page.locator("#next").click()
        label1 = pg.page.locator("#step-label").text_content()
        assert label0 != label1 and label1.startswith("squeeze 2 of")
        assert pg.page.locator("#plan tbody tr.current td.action").text_content() == \
            expected(hull, gamma, mus[2])["plan"]["actions"][1]
        assert pg.page.locator("#stages figure").count() == 5
        # the animation runs: two shots of the stages a moment apart differ
        pg.page.locator("#play").click()
        a = pg.page.locator("#stages").screenshot()
        pg.page.wait_for_timeout(500)
        b = pg.page.locator("#stages").screenshot()
        assert a != b
        shot = pg.page.screenshot(full_page=True)
        assert pixel_variance(shot) > 200, "the page looks blank"
        assert pg.errors == [] and pg.requests == []
    finally:
        pg.close()


def test_curved_part_and_literal_reading(browser, tmp_path, capsys):
    # an ellipse (a rational conic arc: algebraic breakpoints) under the literal reading
    mus = [Fraction(0), Fraction(1, 5), Fraction(1, 2)]
    out = write_page(capsys, tmp_path, "ellipse-3x2", "--mu", "0,1/5,1/2", "--reading", "literal")
    hull = convex_hull(load_builtin("ellipse-3x2"))
    gamma = grasp_function(hull)
    pg = Page(browser, out)
    try:
        for i in (1, 2, 0):
            pg.set_mu(i)
            assert pg.page.locator("#mu-value").text_content() == str(mus[i])
            pg.check_tables(expected(hull, gamma, mus[i], reading="literal", with_plan=False))
        pg.set_mu(1)
        assert "literal" in pg.page.locator("#pieces-title").text_content()
        assert "--plan" in pg.page.locator("#plan-note").text_content()
        shot = pg.page.screenshot()
        assert pixel_variance(shot) > 200
        assert pg.errors == [] and pg.requests == []
    finally:
        pg.close()


@pytest.mark.parametrize("seed", [3, 17])
def test_random_polygons(browser, tmp_path, capsys, seed):
    rng = random.Random(seed)
    box = 10 ** rng.randint(1, 4)
    spec = {"name": f"random-{seed}", "polygon": [[rng.randint(-box, box), rng.randint(-box, box)]
                                                  for _ in range(rng.randint(5, 9))]}
    part = tmp_path / "r.json"
    part.write_text(json.dumps(spec))
    out = write_page(capsys, tmp_path, part, "--mu", "0,1/7,3/5", "--plan")
    hull = convex_hull(part_from_dict(spec))
    gamma = grasp_function(hull)
    pg = Page(browser, out, width=900, height=800)   # the narrow layout too
    try:
        for i, mu in enumerate([Fraction(0), Fraction(1, 7), Fraction(3, 5)]):
            pg.set_mu(i)
            assert pg.page.locator("#mu-value").text_content() == str(mu)
            pg.check_tables(expected(hull, gamma, mu))
        assert pg.errors == [] and pg.requests == []
    finally:
        pg.close()


def test_disk_full_f_and_no_plan(browser, tmp_path, capsys):
    # a disk: Gamma is one full ramp, F is the whole circle at mu = 1/4, no plan exists
    out = write_page(capsys, tmp_path, "disk", "--mu", "0,1/4", "--plan")
    hull = convex_hull(load_builtin("disk"))
    gamma = grasp_function(hull)
    pg = Page(browser, out)
    try:
        for i, mu in enumerate([Fraction(0), Fraction(1, 4)]):
            pg.set_mu(i)
            docs = expected(hull, gamma, mu)
            assert not docs["plan"]["feasible"]
            pg.check_tables(docs)
        assert docs["frictional"]["full"]
        assert pg.page.locator("#play").is_disabled()
        assert pg.errors == [] and pg.requests == []
    finally:
        pg.close()


def test_hostile_part_name_stays_text(browser, tmp_path, capsys):
    # a name with markup and the template's own marker is shown as text, never run
    name = "</script><script>window.pwned=1</script> @@JS@@ <b>x</b>"
    part = tmp_path / "h.json"
    part.write_text(json.dumps({"name": name, "polygon": [[0, 0], [4, 0], [1, 3]]}))
    out = write_page(capsys, tmp_path, part, "--mu", "0,1/3")
    pg = Page(browser, out)
    try:
        assert pg.page.locator("#part-name").text_content() == name
        assert pg.page.evaluate("window.pwned") is None
        assert pg.errors == []
    finally:
        pg.close()


# ------------------------------------------------------------------ the page agrees with the CLI

def test_embedded_documents_are_the_cli_documents(tmp_path, capsys):
    out = write_page(capsys, tmp_path, "rectangle-2x1", "--mu", "0,1/4", "--plan")
    data = embedded(out)
    assert data["format"] == "exactgrasp-explorer/1" and data["part"] == "rectangle-2x1"
    assert [e["mu"] for e in data["entries"]] == ["0", "1/4"]
    cli = {
        ("0", "grasp"): ["grasp", "rectangle-2x1", "--json"],
        ("0", "frictional"): ["frictional", "rectangle-2x1", "--mu", "0", "--json"],
        ("0", "plan"): ["plan", "rectangle-2x1", "--json"],
        ("1/4", "grasp"): ["grasp", "rectangle-2x1", "--model", "deterministic", "--mu", "1/4", "--json"],
        ("1/4", "nondeterministic"): ["grasp", "rectangle-2x1", "--model", "nondeterministic", "--mu", "1/4",
                                      "--json"],
        ("1/4", "frictional"): ["frictional", "rectangle-2x1", "--mu", "1/4", "--json"],
        ("1/4", "plan"): ["plan", "rectangle-2x1", "--model", "deterministic", "--mu", "1/4", "--json"],
        ("0", "bounds"): ["bounds", "rectangle-2x1", "--json"],
    }
    by_mu = {e["mu"]: e["documents"] for e in data["entries"]}
    for (mu, doc), argv in cli.items():
        code, o, e = run(capsys, *argv)
        assert code == 0, e
        got = data["bounds"] if doc == "bounds" else by_mu[mu][doc]
        assert got == json.loads(o), (mu, doc)


def test_page_is_self_contained(tmp_path, capsys):
    out = write_page(capsys, tmp_path, "pie-40", "--mu", "0,1/4")
    text = out.read_text(encoding="utf-8")
    # no external resource of any kind: the only URL is the SVG namespace name
    assert set(re.findall(r"https?://[^\s\"'<>)]+", text)) == {"http://www.w3.org/2000/svg"}
    assert not re.search(r"<(link|img|iframe|object|embed)\b", text)
    assert not re.search(r"<script[^>]*\bsrc=", text)
    assert "default-src 'none'" in text  # the page's content security policy forbids fetching anything


def test_default_mu_list_and_progress(tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("EXACTGRASP_PROGRESS", "0")
    out = write_page(capsys, tmp_path, "square")
    data = embedded(out)
    assert [e["mu"] for e in data["entries"]] == ["0", "1/20", "1/10", "1/5", "1/4", "1/3", "1/2", "1"]


def test_progress_on_stderr(tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("EXACTGRASP_PROGRESS", "0")
    out = tmp_path / "p.html"
    code, o, e = run(capsys, "explore", "triangle", "--mu", "0,1/4", "--plan", "-o", str(out))
    assert code == 0
    assert "exactgrasp: mu = 1/4 (2/2): Gamma_d (reading path) ..." in e
    assert "exactgrasp: mu = 1/4 (2/2): plan search ..." in e
    assert "exactgrasp:" not in o


# ------------------------------------------------------------------ bad input

@pytest.mark.parametrize("opts, needles", [
    (["--mu", "0,,1/4"], ["--mu", "empty item"]),
    (["--mu=0,-1/4"], ["--mu", ">= 0"]),
    (["--mu", "abc"], ["--mu abc"]),
    (["--mu", "sqrt(2)"], ["--mu sqrt(2)"]),
    (["--mu", ""], ["--mu"]),
    (["--reading", "wedge"], ["--reading", "wedge"]),
])
def test_bad_options_one_line(tmp_path, capsys, opts, needles):
    out = tmp_path / "x.html"
    code, o, e = run(capsys, "explore", "triangle", *opts, "-o", str(out))
    assert code == 2
    if "--reading" in opts:  # argparse's own choice check: usage line, then one error line
        assert e.splitlines()[-1].startswith("exactgrasp") and all(n in e for n in needles)
    else:
        assert_one_line_error(e, *needles)
    assert not out.exists() and o == ""


def test_bad_part_and_bad_target(tmp_path, capsys):
    bad = tmp_path / "bad.json"
    bad.write_text('{"name": "b", "polygon": [[0, 0], [1, 0]]}')
    out = tmp_path / "x.html"
    code, o, e = run(capsys, "explore", str(bad), "-o", str(out))
    assert code == 2 and str(bad) in e and len(e.splitlines()) == 1
    assert not out.exists()
    code, o, e = run(capsys, "explore", "triangle", "-o", str(tmp_path / "x.png"))
    assert code == 2
    assert_one_line_error(e, "x.png", ".html")
    code, o, e = run(capsys, "explore", "triangle", "-o", str(tmp_path / "no-such-dir" / "x.html"))
    assert code == 2
    assert_one_line_error(e, "no-such-dir")
    assert list(tmp_path.iterdir()) == [bad]


def test_embedded_json_is_strict_and_script_safe():
    # JSON.parse refuses Infinity and NaN, and "</script>" must not end the element early
    from exactgrasp.plotting.explore import render_page

    text = render_page({"part": "a</script><b>&", "entries": [], "bounds": {"mu1_float": float("inf"),
                                                                          "x": [float("nan"), 1.5]}})
    m = re.search(r'<script type="application/json" id="explorer-data">(.*?)</script>', text, re.S)
    body = m.group(1)
    assert "<" not in body and ">" not in body and "&" not in body
    data = json.loads(body, parse_constant=lambda c: pytest.fail(f"non-standard JSON constant {c}"))
    assert data["part"] == "a</script><b>&" and data["bounds"] == {"mu1_float": None, "x": [None, 1.5]}
    assert data["format"] == "exactgrasp-explorer/1"
